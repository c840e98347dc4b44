/* trajlab: navigation-satellite constellations (sections 3.7-3.8, task
 * 3.11): the GLONASS slots, their circular orbits propagated to
 * Earth-fixed positions with the ground-track formula (2.52), and the
 * elevation of a satellite over a user's horizon (3.72).
 *
 * Angles in rad, lengths in m, times in s.
 */
#ifndef TL_CONSTELLATION_H
#define TL_CONSTELLATION_H

#include <stddef.h>

/* The most satellites a constellation here has. */
#define TL_NAV_MAX_SATS 24

/* One satellite on a circular orbit. */
typedef struct tl_nav_sat {
    int slot;       /* орбитальная точка 1..24 (section 3.8 numbering) */
    int plane;      /* орбитальная плоскость 1..3 */
    int glonass_no; /* номер ГЛОНАСС of table 3.2, 0 when none */
    double radius;  /* orbit radius, m */
    double incl;    /* inclination, rad */
    double raan;    /* longitude of the ascending node Ω, rad */
    double u0;      /* argument of latitude at t = 0, rad */
} tl_nav_sat;

/* The constellations offered (the values of the problems' choice). */
typedef enum tl_nav_constellation {
    TL_NAV_FULL = 0,     /* the full 24 slots of section 3.8 */
    TL_NAV_2007 = 1,     /* table 3.2: the 10 satellites «в системе» */
    TL_NAV_2007_ALL = 2, /* table 3.2: all 13, with the 3 being commissioned */
    TL_NAV_ONE = 3       /* slot 1 alone: one satellite's visibility zone */
} tl_nav_constellation;

/* Fills out[] (room for TL_NAV_MAX_SATS) with the satellites of
 * constellation which; returns their count (0 for an unknown value). */
size_t tl_nav_constellation_sats(int which, tl_nav_sat *out);

/* (2.52) Earth-fixed coordinates of a point of an orbit at radius r and
 * argument of latitude u, for inclination incl and the angle
 * delta = S + omega_e t - Omega between the Greenwich meridian and the
 * node (S the sidereal angle at t = 0). Shared with the ground track. */
void tl_orbit_earth_fixed(double r, double u, double incl, double delta, double xyz[3]);

/* Earth-fixed position of satellite s at time t on its circular orbit:
 * u = u0 + n t with n = sqrt(mu / r^3) (the mean motion: E = M = eta on a
 * circle), delta = theta0 + omega_e t - Omega, then (2.52). */
void tl_nav_sat_position(const tl_nav_sat *s, double theta0, double t, double xyz[3]);

/* The orbit period 2 pi / n of s, s. */
double tl_nav_sat_period(const tl_nav_sat *s);

/* (3.72) Elevation of a satellite at sat[] over the horizon of a user at
 * p[] (both Earth-fixed): the angle between the line of sight and the
 * plane normal to the user's geocentric radius, in [-pi/2, pi/2]. */
double tl_nav_elevation(const double p[3], const double sat[3]);

/* Azimuth (from north, clockwise through east, [0, 2 pi)) and elevation
 * (3.72) of sat[] seen from p[], in the topocentric frame (1.4) of p's
 * geocentric latitude and longitude. */
void tl_nav_azel(const double p[3], const double sat[3], double *az, double *el);

/* The largest central angle between a user on a sphere of radius rp and
 * the sub-satellite point of a satellite at radius r for which the
 * elevation exceeds mask: psi = arccos(rp cos(mask) / r) - mask (the
 * visibility zone of section 3.7). 0 when r <= rp. */
double tl_nav_zone_angle(double rp, double r, double mask);

#endif
