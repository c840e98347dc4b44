/* trajlab: Kepler's equation and the anomalies (Savinov 2007, section 2.3).
 *
 * Pure functions: no I/O, no globals, no allocation.  Angles in rad,
 * times in s, lengths in m, mu in m^3/s^2.  See kepler.h for the API.
 */
#include "kepler.h"

#include <math.h>

#include "constants.h"

#define KEPLER_NEWTON_TOL 1e-12
#define KEPLER_NEWTON_MAXIT 100
#define KEPLER_BOOK_TOL 1e-3
#define KEPLER_BOOK_MAXIT 100000

static int valid_ecc(double e)
{
    return e >= 0.0 && e < 1.0; /* false for NaN too */
}

/* Danby's starter E0 = M + 0.85 e sign(sin M), good for all 0 <= e < 1
 * (Danby, Fundamentals of Celestial Mechanics, 1988, 6.6). */
static double danby_start(double M, double e)
{
    return M + (sin(M) >= 0.0 ? 0.85 : -0.85) * e;
}

/* Safeguarded Newton for f(E) = E - e sin E - M, M in [-pi, pi].
 * f is increasing (f' = 1 - e cos E >= 1 - e > 0) and the root lies in
 * [M - e, M + e]; a Newton step leaving the bracket is replaced by
 * bisection, so any start converges. */
static tl_status newton(double M, double e, double E0, double *E, int *iter)
{
    double lo = M - e, hi = M + e, x = E0;
    if (!(x >= lo && x <= hi)) /* also catches NaN */
        x = danby_start(M, e);
    if (x < lo) x = lo;
    if (x > hi) x = hi;
    for (int k = 1; k <= KEPLER_NEWTON_MAXIT; k++) {
        double f = x - e * sin(x) - M;
        if (f > 0.0) hi = x; else lo = x;
        double xn = x - f / (1.0 - e * cos(x));
        if (!(xn >= lo && xn <= hi))
            xn = 0.5 * (lo + hi);
        double dx = xn - x;
        x = xn;
        if (fabs(dx) < KEPLER_NEWTON_TOL || lo == hi) {
            *E = x;
            *iter = k;
            return TL_OK;
        }
    }
    *E = x;
    *iter = KEPLER_NEWTON_MAXIT;
    return TL_ENOCONV;
}

/* ---------------------------------------------------------------------
 * tl_kepler_solve: (2.45) Kepler's equation M = E - e sin E.
 *
 * Given:
 *   M          mean anomaly n (t - t_pi), rad, any real value
 *   e          eccentricity, 0 <= e < 1
 *   E_guess    starting value of E, rad (pass M if none)
 *   method     TL_KEPLER_NEWTON (|dE| < 1e-12) or TL_KEPLER_BOOK
 *              (the fixed-point iteration of LAB 2, |dE| < 1e-3)
 * Returned:
 *   E          eccentric anomaly, rad, same number of turns as M
 *   iterations number of iterations made (may be NULL)
 * Status:
 *   TL_OK, TL_EINVAL (e outside [0, 1), M or E_guess not finite, E NULL),
 *   TL_ENOCONV (iteration limit reached; *E holds the last iterate).
 * Notes:
 *   1) Newton works on M reduced to [-pi, pi] and restores the turns, so
 *      the residual is at rounding level for any M.  It is safeguarded by
 *      the bracket [M - e, M + e]; a start outside it, or exactly equal
 *      to M (the "no guess" value), is replaced by Danby's starter
 *      M + 0.85 e sign(sin M).
 *   2) The book method stops on the step size, not on the error: with the
 *      contraction factor q = e |cos E| its error can reach
 *      1e-3 q / (1 - q) (about 0.1 rad for e = 0.99 near perigee).
 * Reference: Savinov (2007) (2.45), LAB 2 step 2.1 (form (2.46)).
 * ------------------------------------------------------------------ */
tl_status tl_kepler_solve(double M, double e, double E_guess,
                          tl_kepler_method method, double *E, int *iterations)
{
    int it = 0;
    tl_status st;
    if (!E || !valid_ecc(e) || !isfinite(M) || !isfinite(E_guess))
        return TL_EINVAL;
    if (method == TL_KEPLER_BOOK) {
        st = tl_kepler_book_step(M, e, 0.0, E_guess, KEPLER_BOOK_TOL, E, &it);
    } else if (method == TL_KEPLER_NEWTON) {
        double turns = TL_TWO_PI * round(M / TL_TWO_PI);
        double Mr = M - turns;
        double g = (E_guess == M) ? danby_start(Mr, e) : E_guess - turns;
        st = newton(Mr, e, g, E, &it);
        *E += turns;
    } else {
        return TL_EINVAL;
    }
    if (iterations)
        *iterations = it;
    return st;
}

/* ---------------------------------------------------------------------
 * tl_kepler_book_step: the book's fixed-point iteration, form (2.46).
 *
 * Given:
 *   n_t      n (t - t0), rad: mean motion times the time since the epoch
 *   e        eccentricity, 0 <= e < 1
 *   E0       eccentric anomaly at the epoch t0, rad
 *   E_guess  starting value E^(0), rad (LAB 2 uses E_{k-1})
 *   tol      step tolerance, rad, > 0 (LAB 2: 0.001)
 * Returned:
 *   E          the first iterate with |E^(s) - E^(s-1)| < tol, rad
 *   iterations number of iterations s made (may be NULL)
 * Status:
 *   TL_OK, TL_EINVAL (e outside [0, 1), tol <= 0, non-finite input or
 *   E NULL), TL_ENOCONV after 100000 iterations (*E: the last iterate).
 * Notes:
 *   E^(s) = n t + e (sin E^(s-1) - sin E0) + E0 is a contraction with
 *   factor at most e < 1, so it always converges (L1497-L1504).
 * Reference: Savinov (2007) (2.46), LAB 2 step 2.1 (L1495-L1504).
 * ------------------------------------------------------------------ */
tl_status tl_kepler_book_step(double n_t, double e, double E0, double E_guess,
                              double tol, double *E, int *iterations)
{
    if (!E || !valid_ecc(e) || !(tol > 0.0) || !isfinite(n_t) ||
        !isfinite(E0) || !isfinite(E_guess) || !isfinite(tol))
        return TL_EINVAL;
    double c = n_t - e * sin(E0) + E0, x = E_guess;
    for (int s = 1; s <= KEPLER_BOOK_MAXIT; s++) {
        double xn = c + e * sin(x);
        double dx = xn - x;
        x = xn;
        if (fabs(dx) < tol) {
            *E = x;
            if (iterations)
                *iterations = s;
            return TL_OK;
        }
    }
    *E = x;
    if (iterations)
        *iterations = KEPLER_BOOK_MAXIT;
    return TL_ENOCONV;
}

/* Half-angle conversion shared by both directions of (2.42):
 * tg(y/2) = k tg(x/2) with k = sn/cs.  The quadrant of y/2 equals the one
 * of x/2, so y/2 = x/2 + d with |d| < pi/2; writing y = x + 2d keeps y
 * continuous in x and with the same number of whole turns. */
static double half_angle_map(double x, double sn, double cs)
{
    double h = 0.5 * x;
    double a = atan2(sn * sin(h), cs * cos(h));
    double d = remainder(a - h, TL_TWO_PI);
    return x + 2.0 * d;
}

/* ---------------------------------------------------------------------
 * tl_true_from_eccentric: (2.42) tg(eta/2) = sqrt((1+e)/(1-e)) tg(E/2).
 *
 * Given:    E  eccentric anomaly, rad, any real value
 *           e  eccentricity, 0 <= e < 1
 * Returned: (function value) true anomaly eta, rad, continuous in E:
 *           f(E + 2 pi k) = f(E) + 2 pi k, and eta = E at E = j pi.
 * Notes:    the result agrees with (2.43) cos eta = (cos E - e)/(1 - e cos E),
 *           sin eta = sqrt(1 - e^2) sin E/(1 - e cos E).  For e outside
 *           [0, 1) the result is NaN: callers validate e first.
 * Reference: Savinov (2007) (2.42), (2.43).
 * ------------------------------------------------------------------ */
double tl_true_from_eccentric(double E, double e)
{
    if (!valid_ecc(e))
        return NAN;
    return half_angle_map(E, sqrt(1.0 + e), sqrt(1.0 - e));
}

/* ---------------------------------------------------------------------
 * tl_eccentric_from_true: (2.42) inverted, tg(E/2) = sqrt((1-e)/(1+e)) tg(eta/2).
 *
 * Given:    eta  true anomaly, rad, any real value
 *           e    eccentricity, 0 <= e < 1
 * Returned: (function value) eccentric anomaly E, rad, continuous in eta
 *           with the same number of whole turns; NaN for e outside [0, 1).
 * Reference: Savinov (2007) (2.42).
 * ------------------------------------------------------------------ */
double tl_eccentric_from_true(double eta, double e)
{
    if (!valid_ecc(e))
        return NAN;
    return half_angle_map(eta, sqrt(1.0 - e), sqrt(1.0 + e));
}

/* ---------------------------------------------------------------------
 * tl_period: (2.47) T = 2 pi a^(3/2) / sqrt(mu).
 *
 * Given:    a   semi-major axis, m, > 0;  mu  gravitational parameter, m^3/s^2, > 0
 * Returned: (function value) period, s; NaN if a <= 0 or mu <= 0.
 * Reference: Savinov (2007) (2.47).
 * ------------------------------------------------------------------ */
double tl_period(double a, double mu)
{
    if (!(a > 0.0) || !(mu > 0.0))
        return NAN;
    return TL_TWO_PI * sqrt(a * a * a / mu);
}

/* ---------------------------------------------------------------------
 * tl_mean_motion: n = sqrt(mu / a^3), the factor of (2.45).
 *
 * Given:    a   semi-major axis, m, > 0;  mu  gravitational parameter, m^3/s^2, > 0
 * Returned: (function value) mean motion, rad/s; NaN if a <= 0 or mu <= 0.
 * Reference: Savinov (2007) (2.45), (2.47).
 * ------------------------------------------------------------------ */
double tl_mean_motion(double a, double mu)
{
    if (!(a > 0.0) || !(mu > 0.0))
        return NAN;
    return sqrt(mu / (a * a * a));
}
