/* trajlab: the exponential atmosphere (1.64), dynamic pressure and the
 * speed of sound (section 1.3, (1.26), L502).  SI units. */
#ifndef TL_ATMOSPHERE_H
#define TL_ATMOSPHERE_H

/* (1.64) rho(h) = rho0 exp(-h/h_n), kg/m^3, h the height in m. */
double tl_atm_density(double h);

/* (1.26) dynamic pressure q = rho V^2 / 2, Pa. */
double tl_dynamic_pressure(double rho, double v);

/* Speed of sound a = 20.0463 sqrt(T), m/s, T in K (> 0; NaN otherwise). */
double tl_speed_of_sound(double T);

/* Mach number M = V / a(T) (L502); NaN for T <= 0. */
double tl_mach(double v, double T);

#endif
