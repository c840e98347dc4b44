/* trajlab: two-body problem and conics (Savinov 2007, sections 2.1-2.3).
 *
 * Pure functions: no I/O, no globals, no allocation.  Functions that
 * return a double take physically valid arguments (r > 0, mu > 0, p > 0,
 * e >= 0); outside their domain the IEEE result (NaN or infinity) is
 * returned, as noted per function.  The two state-vector conversions
 * validate and report through tl_error.
 */
#include "conics.h"

#include <math.h>

#include "constants.h"
#include "vecmat.h"

/* Thresholds below which the node or the perigee is undefined: relative
 * to |C| (sin i) and to mu (e). */
#define CONIC_EPS_INCL 1e-13
#define CONIC_EPS_ECC 1e-13

/* (2.2) h = V^2/2 - mu/r. */
double tl_energy(double r, double v, double mu)
{
    return 0.5 * v * v - mu / r;
}

/* (2.4), (2.8) C = r V cos theta, theta the local flight-path angle. */
double tl_area_constant(double r, double v, double theta)
{
    return r * v * cos(theta);
}

/* (2.17) nu = V^2 r / mu. */
double tl_nu(double r, double v, double mu)
{
    return v * v * r / mu;
}

/* ---------------------------------------------------------------------
 * tl_conic_from_rvtheta: (2.15)-(2.18)
 *   p = r nu cos^2 theta,  e = sqrt(1 - 2 nu cos^2 theta + nu^2 cos^2 theta).
 *
 * Given:    r      radius, m, > 0;  v  speed, m/s
 *           theta  flight-path angle from the local horizon, rad
 *           mu     gravitational parameter, m^3/s^2
 * Returned: p      focal parameter, m;  e  eccentricity
 * Notes:    equivalent to p = C^2/mu, e = sqrt(1 + 2 h C^2/mu^2) (2.15);
 *           the radicand is clipped at 0 against rounding for circular
 *           orbits.
 * Reference: Savinov (2007) (2.15)-(2.18), L1102-L1122.
 * ------------------------------------------------------------------ */
void tl_conic_from_rvtheta(double r, double v, double theta, double mu,
                           double *p, double *e)
{
    double nu = tl_nu(r, v, mu), c2 = cos(theta) * cos(theta);
    double e2 = 1.0 - 2.0 * nu * c2 + nu * nu * c2;
    *p = r * nu * c2;
    *e = sqrt(e2 > 0.0 ? e2 : 0.0);
}

/* (2.16) r = p / (1 + e cos eta); negative or infinite beyond the
 * asymptotes of a hyperbola. */
double tl_conic_radius(double p, double e, double eta)
{
    return p / (1.0 + e * cos(eta));
}

/* (2.20) r_pi = p / (1 + e). */
double tl_periapsis(double p, double e)
{
    return p / (1.0 + e);
}

/* (2.21) r_a = p / (1 - e); INFINITY for e >= 1 (no apogee). */
double tl_apoapsis(double p, double e)
{
    return e < 1.0 ? p / (1.0 - e) : INFINITY;
}

/* (2.24), (2.36) a = (r_a + r_pi)/2 = p / (1 - e^2); INFINITY for e >= 1. */
double tl_ellipse_a(double p, double e)
{
    return e < 1.0 ? p / (1.0 - e * e) : INFINITY;
}

/* (2.25) b = a sqrt(1 - e^2). */
double tl_ellipse_b(double a, double e)
{
    return a * sqrt(1.0 - e * e);
}

/* (2.26) e = (r_a - r_pi)/(r_a + r_pi), p = 2 r_a r_pi/(r_a + r_pi) [corr]. */
void tl_ellipse_from_apsides(double r_a, double r_pi, double *e, double *p)
{
    *e = (r_a - r_pi) / (r_a + r_pi);
    *p = 2.0 * r_a * r_pi / (r_a + r_pi);
}

/* (2.22) V_cr = sqrt(mu / r). */
double tl_v_circular(double r, double mu)
{
    return sqrt(mu / r);
}

/* (2.23) V_par = sqrt(2 mu / r) = sqrt(2) V_cr. */
double tl_v_parabolic(double r, double mu)
{
    return sqrt(2.0 * mu / r);
}

/* V^2 = mu (2/r - 1/a): (2.2) with h = -mu/(2a); NaN beyond r = 2a. */
double tl_v_visviva(double r, double a, double mu)
{
    return sqrt(mu * (2.0 / r - 1.0 / a));
}

/* (2.38)-(2.39) [corr]: V_a = V_cr(r_a) sqrt(2 r_pi/(r_a + r_pi)),
 * V_pi = V_cr(r_pi) sqrt(2 r_a/(r_a + r_pi)). */
void tl_v_apsides(double r_a, double r_pi, double mu, double *v_a, double *v_pi)
{
    double s = r_a + r_pi;
    *v_a = tl_v_circular(r_a, mu) * sqrt(2.0 * r_pi / s);
    *v_pi = tl_v_circular(r_pi, mu) * sqrt(2.0 * r_a / s);
}

/* (2.40) V_a = sqrt(mu/p)(1 - e), V_pi = sqrt(mu/p)(1 + e). */
void tl_v_apsides_pe(double p, double e, double mu, double *v_a, double *v_pi)
{
    double k = sqrt(mu / p);
    *v_a = k * (1.0 - e);
    *v_pi = k * (1.0 + e);
}

/* (2.48) tg theta = e sin eta / (1 + e cos eta), theta in (-pi/2, pi/2). */
double tl_flight_path_angle(double e, double eta)
{
    return atan2(e * sin(eta), 1.0 + e * cos(eta));
}

/* (2.49) [corr] V_r = sqrt(mu/p) e sin eta, V_t = sqrt(mu/p)(1 + e cos eta). */
void tl_v_radial_transverse(double p, double e, double eta, double mu,
                            double *v_r, double *v_t)
{
    double k = sqrt(mu / p);
    *v_r = k * e * sin(eta);
    *v_t = k * (1.0 + e * cos(eta));
}

/* (2.29) V^2 - 2 mu/r = V_inf^2 = 2 h; NaN for a bound orbit (h < 0). */
double tl_v_infinity(double h)
{
    return h >= 0.0 ? sqrt(2.0 * h) : NAN;
}

/* (2.32) a = p / (e^2 - 1), the book's positive semi-axis, e > 1. */
double tl_hyperbola_a(double p, double e)
{
    return p / (e * e - 1.0);
}

/* (2.33) r_pi = a (e - 1). */
double tl_hyperbola_rp(double a, double e)
{
    return a * (e - 1.0);
}

/* (2.34) e = sqrt(1 + (b/a)^2), so b = a sqrt(e^2 - 1); b is also the
 * impact parameter d, and C = d V_inf (L1230-L1232). */
double tl_hyperbola_b(double a, double e)
{
    return a * sqrt(e * e - 1.0);
}

void tl_conic_from_apsis_speeds(double v_a, double v_pi, double mu, double *p, double *e)
{
    double s = 0.5 * (v_a + v_pi); /* (2.40): V_a + V_pi = 2 sqrt(mu/p) */
    *p = mu / (s * s);
    *e = (v_pi - v_a) / (v_pi + v_a);
}

double tl_effective_radius(double R, double v_inf, double mu)
{
    return R * sqrt(1.0 + 2.0 * mu / (R * v_inf * v_inf)); /* task 2.7 */
}

double tl_synodic_period(double T, double T_e)
{
    double d = fabs(1.0 / T - 1.0 / T_e); /* section 2.4, task 2.12 */
    return d > 0.0 ? 1.0 / d : INFINITY;
}

double tl_arc_angle_above(double p, double e, double r_c)
{
    if (!(e > 0.0 && e < 1.0))
        return NAN;
    double c = (p / r_c - 1.0) / e; /* (2.16): cos eta_c */
    if (!(c > -1.0 && c < 1.0))
        return NAN;
    return 2.0 * (TL_PI - acos(c));
}

/* Unit vectors of the orbit plane in the absolute frame, from section 2.4
 * (L1392-L1432): the node direction P (x_w), Q = C/|C| x P, and the
 * direction at the argument of latitude u. */
static void plane_axes(double raan, double incl, double P[3], double Q[3])
{
    double cO = cos(raan), sO = sin(raan), ci = cos(incl), si = sin(incl);
    tl_vset(cO, sO, 0.0, P);
    tl_vset(-sO * ci, cO * ci, si, Q);
}

/* ---------------------------------------------------------------------
 * tl_elements_to_state: elements (section 2.3) -> (r, V), absolute frame.
 *
 * Given:    el   p (m), e, i, Omega, omega, eta (rad)
 *           mu   gravitational parameter, m^3/s^2
 * Returned: r    position, m;  v  velocity, m/s (absolute geocentric
 *                equatorial frame)
 *           err  message on failure (may be NULL)
 * Status:   TL_OK, TL_EINVAL (see conics.h).
 * Notes:    r = (p/(1 + e cos eta)) (P cos u + Q sin u), u = omega + eta,
 *           V = V_r e_r + V_t e_u with V_r, V_t from (2.49), where
 *           P = (cos Omega, sin Omega, 0), Q = (-sin Omega cos i,
 *           cos Omega cos i, sin i): the transposes of A_abs->p and
 *           A_p->o of section 2.4 applied to the orbit-plane vector
 *           (r cos u, r sin u, 0), (2.50).
 * Reference: Savinov (2007) (2.16), (2.49), (2.50), L1392-L1420.
 * ------------------------------------------------------------------ */
tl_status tl_elements_to_state(const tl_elements *el, double mu, double r[3],
                               double v[3], tl_error *err)
{
    if (!(el->p > 0.0) || !isfinite(el->p))
        return tl_error_set(err, TL_EINVAL, "focal parameter p = %g m must be > 0", el->p);
    if (!(el->e >= 0.0) || !isfinite(el->e))
        return tl_error_set(err, TL_EINVAL, "eccentricity e = %g must be >= 0", el->e);
    if (!(el->i >= 0.0 && el->i <= TL_PI))
        return tl_error_set(err, TL_EINVAL,
                            "inclination i = %g rad is outside [0, pi]", el->i);
    if (!(mu > 0.0))
        return tl_error_set(err, TL_EINVAL, "mu = %g m^3/s^2 must be > 0", mu);
    if (!isfinite(el->raan) || !isfinite(el->argp) || !isfinite(el->eta))
        return tl_error_set(err, TL_EINVAL, "the angles Omega, omega, eta must be finite");
    double den = 1.0 + el->e * cos(el->eta);
    if (!(den > 0.0))
        return tl_error_set(err, TL_EINVAL,
                            "true anomaly eta = %g rad is beyond the asymptote of the "
                            "hyperbola e = %g (1 + e cos eta must be > 0)", el->eta, el->e);
    double P[3], Q[3], er[3], eu[3], vr, vt;
    double u = el->argp + el->eta, rn = el->p / den;
    plane_axes(el->raan, el->i, P, Q);
    tl_vscale(cos(u), P, er);
    tl_vaxpy(er, sin(u), Q, er);
    tl_vscale(-sin(u), P, eu);
    tl_vaxpy(eu, cos(u), Q, eu);
    tl_v_radial_transverse(el->p, el->e, el->eta, mu, &vr, &vt);
    tl_vscale(rn, er, r);
    tl_vscale(vr, er, v);
    tl_vaxpy(v, vt, eu, v);
    return TL_OK;
}

static double wrap_2pi(double a)
{
    double w = fmod(a, TL_TWO_PI);
    if (w < 0.0)
        w += TL_TWO_PI;
    return w >= TL_TWO_PI ? 0.0 : w;
}

/* ---------------------------------------------------------------------
 * tl_state_to_elements: (r, V) -> elements, by the integrals of 2.1.
 *
 * Given:    r, v  position (m) and velocity (m/s), inertial frame
 *           mu    gravitational parameter, m^3/s^2
 * Returned: el    elements (ranges in conics.h);  err  message on failure
 * Status:   TL_OK, TL_EINVAL, TL_EINFEASIBLE (see conics.h).
 * Notes:
 *   1) C = r x V (2.3), p = C^2/mu (2.15); the Laplace vector
 *      f = V x C - mu r/r from (2.9)-(2.10) points to the perigee and
 *      e = |f|/mu (2.15); cos i = C_z/|C|; the node lies along e_z x C.
 *   2) Equatorial orbits (sin i < 1e-13): Omega = 0, the node axis is x.
 *      Circular orbits (e < 1e-13): omega = 0, eta = u.
 * Reference: Savinov (2007) (2.3), (2.9)-(2.15), section 2.3.
 * ------------------------------------------------------------------ */
tl_status tl_state_to_elements(const double r[3], const double v[3], double mu,
                               tl_elements *el, tl_error *err)
{
    for (int k = 0; k < 3; k++)
        if (!isfinite(r[k]) || !isfinite(v[k]))
            return tl_error_set(err, TL_EINVAL, "the state vector must be finite");
    if (!(mu > 0.0))
        return tl_error_set(err, TL_EINVAL, "mu = %g m^3/s^2 must be > 0", mu);
    double rn = tl_vnorm(r), C[3], f[3], ru[3];
    if (!(rn > 0.0))
        return tl_error_set(err, TL_EINFEASIBLE, "the position is at the attracting centre");
    tl_vcross(r, v, C);
    double cn = tl_vnorm(C);
    if (!(cn > 1e-14 * rn * tl_vnorm(v)))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "rectilinear motion (r x V = 0): the orbit plane is undefined");
    tl_vcross(v, C, f);
    tl_vscale(1.0 / rn, r, ru);
    tl_vaxpy(f, -mu, ru, f);
    el->p = cn * cn / mu;
    el->e = tl_vnorm(f) / mu;
    el->i = acos(fmax(-1.0, fmin(1.0, C[2] / cn)));
    double sini = hypot(C[0], C[1]) / cn;
    el->raan = sini > CONIC_EPS_INCL ? wrap_2pi(atan2(C[0], -C[1])) : 0.0;
    double P[3], Q[3];
    plane_axes(el->raan, el->i, P, Q);
    double u = atan2(tl_vdot(r, Q), tl_vdot(r, P));
    el->argp = el->e > CONIC_EPS_ECC ? wrap_2pi(atan2(tl_vdot(f, Q), tl_vdot(f, P))) : 0.0;
    el->eta = wrap_2pi(u - el->argp);
    return TL_OK;
}
