/* trajlab: the two-body problem and its conics (sections 2.1-2.3,
 * (2.2)-(2.49)): integrals of motion, conic parameters, apsides, speeds,
 * and orbital elements <-> state vector.  The period and Kepler's
 * equation are in kepler.h.
 *
 * SI units: m, m/s, s, mu in m^3/s^2; angles in rad.  The flight-path
 * angle theta is measured from the local horizon (the book's theta_m).
 */
#ifndef TL_CONICS_H
#define TL_CONICS_H

#include "status.h"

/* Orbital elements (section 2.3).  For an equatorial orbit (i = 0 or pi)
 * the node is undefined and raan = 0; for a circular one (e = 0) the
 * perigee is undefined and argp = 0, eta is then the argument of latitude. */
typedef struct tl_elements {
    double p;    /* focal parameter, m, > 0 */
    double e;    /* eccentricity, >= 0 */
    double i;    /* inclination, [0, pi] */
    double raan; /* longitude of the ascending node Omega, [0, 2 pi) */
    double argp; /* argument of perigee omega, [0, 2 pi) */
    double eta;  /* true anomaly, [0, 2 pi) */
} tl_elements;

/* (2.2) energy constant h = V^2/2 - mu/r, J/kg. */
double tl_energy(double r, double v, double mu);

/* (2.4)/(2.8) area constant C = r V cos theta, m^2/s. */
double tl_area_constant(double r, double v, double theta);

/* (2.17) dimensionless speed nu = V^2 r / mu. */
double tl_nu(double r, double v, double mu);

/* (2.15)-(2.18) p and e from r, V and the flight-path angle theta. */
void tl_conic_from_rvtheta(double r, double v, double theta, double mu,
                           double *p, double *e);

/* (2.16) r = p / (1 + e cos eta). */
double tl_conic_radius(double p, double e, double eta);

/* (2.20) perigee radius r_pi = p / (1 + e). */
double tl_periapsis(double p, double e);

/* (2.21) apogee radius r_a = p / (1 - e) (ellipse); INFINITY for e >= 1. */
double tl_apoapsis(double p, double e);

/* (2.24)/(2.36) semi-major axis of an ellipse a = p / (1 - e^2), e < 1. */
double tl_ellipse_a(double p, double e);

/* (2.25) semi-minor axis b = a sqrt(1 - e^2). */
double tl_ellipse_b(double a, double e);

/* (2.26) e and p from the apsides r_a >= r_pi > 0. */
void tl_ellipse_from_apsides(double r_a, double r_pi, double *e, double *p);

/* (2.22) circular speed sqrt(mu/r); (2.23) parabolic speed sqrt(2 mu/r). */
double tl_v_circular(double r, double mu);
double tl_v_parabolic(double r, double mu);

/* Vis-viva V = sqrt(mu (2/r - 1/a)) (from (2.2) with h = -mu/(2a)). */
double tl_v_visviva(double r, double a, double mu);

/* (2.38)-(2.39) speeds at the apogee and perigee from the apsides. */
void tl_v_apsides(double r_a, double r_pi, double mu, double *v_a, double *v_pi);

/* (2.40) the same from p and e: V_a = sqrt(mu/p)(1 - e), V_pi = sqrt(mu/p)(1 + e). */
void tl_v_apsides_pe(double p, double e, double mu, double *v_a, double *v_pi);

/* (2.48) flight-path angle tg theta = e sin eta / (1 + e cos eta). */
double tl_flight_path_angle(double e, double eta);

/* (2.49) radial and transverse velocity V_r = sqrt(mu/p) e sin eta,
 * V_t = sqrt(mu/p) (1 + e cos eta). */
void tl_v_radial_transverse(double p, double e, double eta, double mu,
                            double *v_r, double *v_t);

/* Hyperbola (2.29)-(2.35), e > 1, with the book's positive a:
 * (2.29) V_inf = sqrt(2 h) (NaN for h < 0); (2.32) a = p / (e^2 - 1);
 * (2.33) r_pi = a (e - 1); (2.34) b = a sqrt(e^2 - 1); C = b V_inf (L1232). */
double tl_v_infinity(double h);
double tl_hyperbola_a(double p, double e);
double tl_hyperbola_rp(double a, double e);
double tl_hyperbola_b(double a, double e);

/* (2.40) inverted: p and e from the apsis speeds 0 < V_a <= V_pi:
 * sqrt(mu/p) = (V_a + V_pi)/2, e = (V_pi - V_a)/(V_pi + V_a). */
void tl_conic_from_apsis_speeds(double v_a, double v_pi, double mu, double *p, double *e);

/* Task 2.7 (L1248): the effective radius of a planet of radius R for the
 * excess speed V_inf, the impact parameter d = b of (2.34) whose
 * hyperbola has r_pi = R: from C = d V_inf (L1232), (2.2) and (2.4) at
 * the perigee, r_eff = R sqrt(1 + 2 mu/(R V_inf^2)). */
double tl_effective_radius(double R, double v_inf, double mu);

/* Synodic period (section 2.4, L1377-L1379; task 2.12): the time between
 * two passes over the same meridian, 1/|1/T - 1/T_e| for an equatorial
 * prograde orbit of period T over a body rotating with the period T_e;
 * INFINITY when T = T_e (a stationary satellite). */
double tl_synodic_period(double T, double T_e);

/* The central angle of the arc of the conic (p, e) above the radius r_c
 * (task 2.5): from (2.16) the conic crosses r_c at eta = +-eta_c, and the
 * arc through the apocentre spans 2 (pi - eta_c). NAN when the conic does
 * not cross r_c going up and down again (r_c outside (r_pi, r_a), or an
 * open conic). */
double tl_arc_angle_above(double p, double e, double r_c);

/* Elements -> state vector (r, V) in the absolute (inertial) frame.
 * TL_EINVAL for p <= 0, e < 0, i outside [0, pi], mu <= 0, or a point
 * beyond the asymptote (1 + e cos eta <= 0). */
tl_status tl_elements_to_state(const tl_elements *el, double mu, double r[3],
                               double v[3], tl_error *err);

/* State vector -> elements.  TL_EINVAL for mu <= 0 or non-finite input,
 * TL_EINFEASIBLE for r = 0 or rectilinear motion (r x V = 0). */
tl_status tl_state_to_elements(const double r[3], const double v[3], double mu,
                               tl_elements *el, tl_error *err);

#endif
