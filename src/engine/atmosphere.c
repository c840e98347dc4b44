/* trajlab: exponential atmosphere and aerodynamic helpers
 * (Savinov 2007, (1.64), (1.26), L502).
 *
 * Pure functions: no I/O, no globals.
 */
#include "atmosphere.h"

#include <math.h>

#include "constants.h"

/* ---------------------------------------------------------------------
 * tl_atm_density: (1.64) rho = rho0 exp(-h/h_n).
 *
 * Given:    h  height above the surface, m (any real; below 0 the model
 *              extrapolates)
 * Returned: (function value) air density, kg/m^3
 * Notes:    rho0 = 1.225 kg/m^3, h_n = 7100 m (L851); the formula itself is
 *           lost in the OCR and confirmed by Appendix B and L3218.
 * Reference: Savinov (2007) (1.64), L851.
 * ------------------------------------------------------------------ */
double tl_atm_density(double h)
{
    return TL_RHO0 * exp(-h / TL_ATM_HN);
}

/* ---------------------------------------------------------------------
 * tl_dynamic_pressure: q = rho V_a^2 / 2 of (1.26).
 *
 * Given:    rho  air density, kg/m^3;  v  air speed V_a, m/s
 * Returned: (function value) dynamic pressure q, Pa
 * Reference: Savinov (2007) (1.26), L498-L500.
 * ------------------------------------------------------------------ */
double tl_dynamic_pressure(double rho, double v)
{
    return 0.5 * rho * v * v;
}

/* ---------------------------------------------------------------------
 * tl_speed_of_sound: a = 20.0463 sqrt(T).
 *
 * Given:    T  absolute air temperature, K, > 0
 * Returned: (function value) speed of sound, m/s; NaN for T <= 0 or NaN
 * Reference: Savinov (2007) L502.
 * ------------------------------------------------------------------ */
double tl_speed_of_sound(double T)
{
    if (!(T > 0.0))
        return NAN;
    return TL_SOUND_K * sqrt(T);
}

/* Mach number M = V_a / a (L502). */
double tl_mach(double v, double T)
{
    return v / tl_speed_of_sound(T);
}
