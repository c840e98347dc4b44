/* trajlab: the book's constants, in SI units, in one place.
 *
 * Every constant used by the engine is defined here and nowhere else.
 * Sources are the lines of Savinov (2007) as read in the seed inventory.
 */
#ifndef TL_CONSTANTS_H
#define TL_CONSTANTS_H

#define TL_PI 3.14159265358979323846
#define TL_TWO_PI (2.0 * TL_PI)
#define TL_SQRT2 1.41421356237309504880
#define TL_DEG2RAD (TL_PI / 180.0)
#define TL_RAD2DEG (180.0 / TL_PI)
#define TL_HOUR_S 3600.0
#define TL_DAY_S 86400.0

/* Earth, central field (1.18): mu = fM = 3.986e14 m^3/s^2 (L439). */
#define TL_MU_EARTH 3.986e14
/* Mean radius of the spherical Earth, R_З = 6371 km (L435 prints 6371.11;
 * the labs and Appendix B use 6371e3). */
#define TL_R_EARTH 6371.0e3
/* Earth rotation rate omega_e (1.3), L217. */
#define TL_OMEGA_EARTH 7.292115e-5
/* Standard gravity g0 (L433). */
#define TL_G0 9.81

/* WGS-84 ellipsoid (L449-L450): semi-major axis and flattening. */
#define TL_WGS84_A 6378137.0
#define TL_WGS84_F (1.0 / 298.257563)

/* Ellipsoid gravity model (1.22), L472, SI units. */
#define TL_GRAV_MU0 3.9860243e14
#define TL_GRAV_MU2 (-1.7562911e25)
#define TL_GRAV_MU4 1.5482768e36

/* Exponential atmosphere (1.64): rho = rho0 exp(-h/h_n), L851. */
#define TL_RHO0 1.225
#define TL_ATM_HN 7100.0

/* Moon (L4174-L4176). */
#define TL_MU_MOON 4902.65e9
#define TL_R_MOON 1736.7e3

/* Task 2.26 (L1972-L1974): the Earth-Moon system of the restricted
 * circular three-body problem (section 2.7). gamma m_Moon as the task
 * prints it (the lunar constants above are those of L4174); gamma m_Earth
 * is TL_MU_EARTH; omega = 2 pi/(86400 * 27.3217) rad/s, the sidereal
 * month; |m2 m3| = 384400 km. */
#define TL_TASK226_MU_MOON 4.903e12
#define TL_SIDEREAL_MONTH_DAYS 27.3217
#define TL_EARTH_MOON_D 384400.0e3

/* Julian date of J2000.0 and days per Julian century (1.14)-(1.15). */
#define TL_JD_J2000 2451545.0
#define TL_DAYS_PER_CENTURY 36525.0

/* Task 1.4 step 4 (L392): S = S0 + omega_c t; omega_c is not defined in the
 * text, read as the ratio of sidereal to solar (UT1) time (IAU 1982). */
#define TL_SIDEREAL_RATIO 1.00273790935

/* Speed of sound a = 20.0463 sqrt(T) m/s, T in K (L502). */
#define TL_SOUND_K 20.0463

/* Chapter 4: stagnation-point heating (4.28), f_k = k sqrt(rho/r_n) V^3.25
 * in W/m^2 with SI inputs (L3128-L3130; the lab's constants L3232). */
#define TL_FK_COEF 2.6e-5
#define TL_FK_EXP 3.25
/* Stefan-Boltzmann constant of (4.30), W/(m^2 K^4) (L3140). */
#define TL_STEFAN_BOLTZMANN 5.67e-8

/* LAB 1 (L769): tolerances of the orbit insertion, Δh = 5 km and
 * Δθ_m = 5 deg (m and rad). */
#define TL_LAB1_TOL_H 5e3
#define TL_LAB1_TOL_THM (5.0 * TL_DEG2RAD)

/* Speed of light c of the pseudoranges (3.76) D = c t_d (L2774), m/s. */
#define TL_C_LIGHT 299792458.0
#endif
