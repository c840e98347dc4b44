/* trajlab: gravity models (Savinov 2007, section 1.3, (1.18)-(1.25), (1.54)).
 *
 * Pure functions: no I/O, no globals, no allocation.
 */
#include "gravity.h"

#include <math.h>

#include "constants.h"
#include "vecmat.h"

tl_gravity_field tl_gravity_field_book(void)
{
    tl_gravity_field f = {TL_GRAV_MU0, TL_GRAV_MU2, TL_GRAV_MU4};
    return f;
}

/* ---------------------------------------------------------------------
 * tl_grav_central: (1.18) g = -(mu / r^2) e_r.
 *
 * Given:    r   position from the attracting centre, m (any inertial or
 *               Earth-fixed frame), r != 0;  mu  m^3/s^2
 * Returned: g   gravitational acceleration, m/s^2, same frame (may alias r)
 * Reference: Savinov (2007) (1.18), L437-L439.
 * ------------------------------------------------------------------ */
void tl_grav_central(const double r[3], double mu, double g[3])
{
    double rn = tl_vnorm(r);
    tl_vscale(-mu / (rn * rn * rn), r, g);
}

/* (1.18) magnitude mu / r^2, m/s^2. */
double tl_grav_central_mag(double r, double mu)
{
    return mu / (r * r);
}

/* (1.19) Pi = -mu / r, J/kg (L443). */
double tl_grav_central_potential(double r, double mu)
{
    return -mu / r;
}

/* ---------------------------------------------------------------------
 * tl_grav_height: (1.54) g = g0 (R / (R + h))^2.
 *
 * Given:    h  height above the spherical Earth (R = 6371 km), m, > -R
 * Returned: (function value) gravity, m/s^2 (g0 = 9.81 at h = 0)
 * Reference: Savinov (2007) (1.54), L706.
 * ------------------------------------------------------------------ */
double tl_grav_height(double h)
{
    double k = TL_R_EARTH / (TL_R_EARTH + h);
    return TL_G0 * k * k;
}

/* ---------------------------------------------------------------------
 * tl_grav_ellipsoid: (1.22)
 *   g_r = -mu0/r^2 + (3 mu2/(2 r^4)) (1 - 5 s^2)
 *         - (5 mu4/(8 r^6)) (63 s^4 - 42 s^2 + 3)
 *   g_w = (3 mu2/r^4) s - (5 mu4/(2 r^6)) (3 s - 7 s^3),   s = sin phi.
 *
 * Given:    f        field coefficients (tl_gravity_field_book() for the book)
 *           r        geocentric radius, m, > 0
 *           sin_lat  sine of the geocentric latitude phi
 * Returned: g_r      component along the radius vector, m/s^2
 *           g_omega  component along the Earth's axis (north), m/s^2
 * Notes:
 *   1) The two components are along r/|r| and e_z, which are not
 *      orthogonal: g = g_r r/|r| + g_omega e_z, as in (1.37).
 *   2) The sign of the mu2 term in g_r is the inventory's correction (the
 *      OCR prints -3 mu2/(2 r^4)...).  With this sign g = -grad Pi of
 *      (1.23); tests/test_atmosphere_gravity.c checks it by numerical
 *      differentiation.
 * Reference: Savinov (2007) (1.22), L468-L472.
 * ------------------------------------------------------------------ */
void tl_grav_ellipsoid(const tl_gravity_field *f, double r, double sin_lat,
                       double *g_r, double *g_omega)
{
    double s = sin_lat, s2 = s * s, r2 = r * r, r4 = r2 * r2, r6 = r4 * r2;
    *g_r = -f->mu0 / r2 + 1.5 * f->mu2 / r4 * (1.0 - 5.0 * s2)
         - 0.625 * f->mu4 / r6 * ((63.0 * s2 - 42.0) * s2 + 3.0);
    *g_omega = 3.0 * f->mu2 / r4 * s - 2.5 * f->mu4 / r6 * (3.0 - 7.0 * s2) * s;
}

/* ---------------------------------------------------------------------
 * tl_grav_potential: (1.23) Pi = -mu0/r - (mu2/r^3) P2 - (mu4/r^5) P4,
 *   P2 = (3 s^2 - 1)/2,  P4 = (35 s^4 - 30 s^2 + 3)/8,  s = sin phi.
 *
 * Given:    f, r (m), sin_lat as for tl_grav_ellipsoid
 * Returned: (function value) potential, J/kg (g = -grad Pi)
 * Reference: Savinov (2007) (1.23), L476-L478.
 * ------------------------------------------------------------------ */
double tl_grav_potential(const tl_gravity_field *f, double r, double sin_lat)
{
    double s2 = sin_lat * sin_lat, r3 = r * r * r, r5 = r3 * r * r;
    double p2 = 0.5 * (3.0 * s2 - 1.0);
    double p4 = 0.125 * ((35.0 * s2 - 30.0) * s2 + 3.0);
    return -f->mu0 / r - f->mu2 / r3 * p2 - f->mu4 / r5 * p4;
}

/* (1.22) in vector form g = g_r r/|r| + g_omega e_z (cf. (1.37)),
 * r != 0 in an Earth-centred frame with z along the axis, m; g in m/s^2
 * (may alias r). */
void tl_grav_ellipsoid_vec(const tl_gravity_field *f, const double r[3],
                           double g[3])
{
    double rn = tl_vnorm(r), gr, gw;
    tl_grav_ellipsoid(f, rn, r[2] / rn, &gr, &gw);
    tl_vscale(gr / rn, r, g);
    g[2] += gw;
}

/* ---------------------------------------------------------------------
 * tl_grav_rotating: (1.24) g'_r = g_r + omega^2 r, g'_w = g_w - omega^2 r s.
 *
 * Given:    f, r (m), sin_lat as for tl_grav_ellipsoid; omega rate, rad/s
 * Returned: g_r, g_omega  gravity plus centrifugal acceleration omega^2 (x, y, 0),
 *                         in the same (r/|r|, e_z) decomposition, m/s^2
 * Reference: Savinov (2007) (1.24), L482.
 * ------------------------------------------------------------------ */
void tl_grav_rotating(const tl_gravity_field *f, double omega, double r,
                      double sin_lat, double *g_r, double *g_omega)
{
    double w2 = omega * omega;
    tl_grav_ellipsoid(f, r, sin_lat, g_r, g_omega);
    *g_r += w2 * r;
    *g_omega -= w2 * r * sin_lat;
}

/* ---------------------------------------------------------------------
 * tl_coriolis: (1.25) w_k = 2 (omega_e x V_rel), omega_e = [0; 0; omega].
 *
 * Given:    omega  rotation rate of the frame, rad/s;  v_rel  velocity
 *                  relative to the rotating frame, m/s
 * Returned: w      Coriolis acceleration 2 omega x V = 2 omega [-v_y; v_x; 0],
 *                  m/s^2 (may alias v_rel).  The equation of motion in the
 *                  rotating frame has -w: 2 omega [v_y; -v_x; 0] (1.39).
 * Reference: Savinov (2007) (1.25), L488-L490; (1.39).
 * ------------------------------------------------------------------ */
void tl_coriolis(double omega, const double v_rel[3], double w[3])
{
    const double om[3] = {0.0, 0.0, omega};
    tl_vcross(om, v_rel, w);
    tl_vscale(2.0, w, w);
}
