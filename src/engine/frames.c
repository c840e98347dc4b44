/* trajlab: coordinate systems and transformations (Savinov 2007,
 * section 1.2, (1.3)-(1.12); section 2.4, (2.54)).
 *
 * Pure functions: no I/O, no globals, no allocation.  See frames.h for
 * the direction convention of the matrices.
 */
#include "frames.h"

#include <math.h>

#include "vecmat.h"

/* ---------------------------------------------------------------------
 * tl_rel2abs: (1.3) A = [[cos t, -sin t, 0], [sin t, cos t, 0], [0, 0, 1]].
 *
 * Given:    theta  Greenwich sidereal angle omega_e S, rad (see
 *                  tl_sidereal_angle in sidereal.h)
 * Returned: A      Earth-fixed (relative) -> absolute geocentric matrix
 * Reference: Savinov (2007) (1.3), L215-L217.
 * ------------------------------------------------------------------ */
void tl_rel2abs(double theta, double A[3][3])
{
    tl_rz(-theta, A); /* Rz(-theta) of (1.1) is exactly (1.3) */
}

/* ---------------------------------------------------------------------
 * tl_topo2geo: (1.4)
 *   A_m2 = [[-cos l sin f, cos l cos f, -sin l],
 *           [-sin l sin f, sin l cos f,  cos l],
 *           [ cos f,       sin f,        0    ]]
 *
 * Given:    lat  latitude phi of the origin, rad;  lon  longitude lambda, rad
 * Returned: A    topocentric (x north, y up, z east) -> Earth-fixed
 * Notes:    the columns are the north, up and east unit vectors.  With the
 *           geocentric latitude, "up" is the radial direction (the book's
 *           spherical Earth); pass the geodetic latitude for the normal to
 *           the ellipsoid.
 * Reference: Savinov (2007) (1.4), L240.
 * ------------------------------------------------------------------ */
void tl_topo2geo(double lat, double lon, double A[3][3])
{
    double sf = sin(lat), cf = cos(lat), sl = sin(lon), cl = cos(lon);
    A[0][0] = -cl * sf; A[0][1] = cl * cf; A[0][2] = -sl;
    A[1][0] = -sl * sf; A[1][1] = sl * cf; A[1][2] = cl;
    A[2][0] = cf;       A[2][1] = sf;      A[2][2] = 0.0;
}

/* ---------------------------------------------------------------------
 * tl_topo2geo_pos: (1.4) r2 = r_P + A_m2 r_m,
 *   r_P = [r_p cos l cos f; r_p sin l cos f; r_p sin f]   (L244).
 *
 * Given:    r_p       geocentric radius of the origin P, m
 *           lat, lon  geocentric latitude and longitude of P, rad
 *           r_m       position in the topocentric frame at P, m
 * Returned: r2        Earth-fixed geocentric position, m (may alias r_m)
 * Reference: Savinov (2007) (1.4), L240-L244.
 * ------------------------------------------------------------------ */
void tl_topo2geo_pos(double r_p, double lat, double lon, const double r_m[3],
                     double r2[3])
{
    double A[3][3], rp[3], w[3];
    tl_topo2geo(lat, lon, A);
    tl_vset(r_p * cos(lon) * cos(lat), r_p * sin(lon) * cos(lat), r_p * sin(lat), rp);
    tl_mxv(A, r_m, w);
    tl_vadd(rp, w, r2);
}

/* A_cm of (1.5): launch frame -> topocentric,
 * [[cos psi, 0, -sin psi], [0, 1, 0], [sin psi, 0, cos psi]] = Ry(psi) of
 * (1.1).  Its first column (cos psi, 0, sin psi) is the launch x axis in
 * north-up-east components: the azimuth psi counts from north to east. */
static void launch2topo(double psi, double A[3][3])
{
    tl_ry(psi, A);
}

/* ---------------------------------------------------------------------
 * tl_launch2geo: (1.5) A_cz = A_m2 A_cm.
 *
 * Given:    lat, lon  latitude and longitude of the launch point, rad
 *           psi       launch azimuth, rad, from north towards east
 * Returned: A         launch frame (x downrange, y up, z right) -> Earth-fixed
 * Reference: Savinov (2007) (1.5), L254.
 * ------------------------------------------------------------------ */
void tl_launch2geo(double lat, double lon, double psi, double A[3][3])
{
    double Am2[3][3], Acm[3][3];
    tl_topo2geo(lat, lon, Am2);
    launch2topo(psi, Acm);
    tl_mxm(Am2, Acm, A);
}

/* ---------------------------------------------------------------------
 * tl_ilaunch2abs: (1.6), i.e. (1.5) with lambda replaced by
 * delta = lambda + omega_e S.
 *
 * Given:    lat, lon  launch point, rad;  psi  launch azimuth, rad
 *           theta     Greenwich sidereal angle omega_e S at launch, rad
 * Returned: A         initial-launch (inertial) -> absolute geocentric
 * Notes:    the OCR of (1.6) is garbled; the product equals the
 *           inventory's corrected rows (tests/test_frames.c checks this).
 * Reference: Savinov (2007) (1.6), L260-L262.
 * ------------------------------------------------------------------ */
void tl_ilaunch2abs(double lat, double lon, double psi, double theta,
                    double A[3][3])
{
    tl_launch2geo(lat, lon + theta, psi, A);
}

/* ---------------------------------------------------------------------
 * tl_ilaunch2body: (1.7)-(1.8) A = A_gamma A_vartheta A_psi with
 *   A_psi = Ry(psi) (yaw about y0), A_vartheta = Rz(vartheta) (pitch about
 *   z'), A_gamma = Rx(gamma) (roll about x), the matrices of (1.1).
 *
 * Given:    psi  yaw, vartheta  pitch, gamma  roll, rad
 * Returned: A    initial-launch -> body frame matrix
 * Notes:    row 1 is (cos v cos p, sin v, -cos v sin p) (inventory [corr]).
 * Reference: Savinov (2007) (1.7), (1.8), L274-L296.
 * ------------------------------------------------------------------ */
void tl_ilaunch2body(double psi, double vartheta, double gamma, double A[3][3])
{
    double Ap[3][3], Av[3][3], Ag[3][3];
    tl_ry(psi, Ap);
    tl_rz(vartheta, Av);
    tl_rx(gamma, Ag);
    tl_mxm(Av, Ap, A);
    tl_mxm(Ag, A, A);
}

/* ---------------------------------------------------------------------
 * tl_vel2body: (1.12) A = A_alpha A_beta
 *   = [[cos a cos b, sin a, -cos a sin b], [-sin a cos b, cos a, sin a sin b],
 *      [sin b, 0, cos b]],  A_alpha = Rz(alpha), A_beta = Ry(beta).
 *
 * Given:    alpha  angle of attack, rad;  beta  sideslip, rad
 * Returned: A      velocity frame -> body frame matrix
 * Reference: Savinov (2007) (1.12), L348.
 * ------------------------------------------------------------------ */
void tl_vel2body(double alpha, double beta, double A[3][3])
{
    double Aa[3][3], Ab[3][3];
    tl_rz(alpha, Aa);
    tl_ry(beta, Ab);
    tl_mxm(Aa, Ab, A);
}

/* ---------------------------------------------------------------------
 * tl_euler_rates_to_omega: (1.10) [corr]
 *   omega_x = dgamma + dpsi sin v
 *   omega_y = dpsi cos v cos gamma + dv sin gamma
 *   omega_z = dv cos gamma - dpsi cos v sin gamma
 *
 * Given:    vartheta  pitch v, rad;  gamma  roll, rad
 *           rates     (dpsi/dt, dv/dt, dgamma/dt), rad/s
 * Returned: omega     body angular velocity (omega_x, omega_y, omega_z),
 *                     rad/s, in body axes (may alias rates)
 * Reference: Savinov (2007) (1.9)-(1.10), L301-L309.
 * ------------------------------------------------------------------ */
void tl_euler_rates_to_omega(double vartheta, double gamma, const double rates[3],
                             double omega[3])
{
    double sv = sin(vartheta), cv = cos(vartheta), sg = sin(gamma), cg = cos(gamma);
    double dp = rates[0], dv = rates[1], dg = rates[2];
    tl_vset(dg + dp * sv, dp * cv * cg + dv * sg, dv * cg - dp * cv * sg, omega);
}

/* ---------------------------------------------------------------------
 * tl_omega_to_euler_rates: (1.11)
 *   dpsi = (omega_y cos gamma - omega_z sin gamma) / cos v
 *   dv   = omega_y sin gamma + omega_z cos gamma
 *   dgamma = omega_x - (omega_y cos gamma - omega_z sin gamma) tg v
 *
 * Given:    vartheta, gamma  pitch and roll, rad;  omega  body rate, rad/s
 * Returned: rates  (dpsi/dt, dv/dt, dgamma/dt), rad/s (may alias omega)
 * Status:   TL_OK; TL_EINFEASIBLE for |cos v| < 1e-12 (rates undefined,
 *           rates untouched).
 * Reference: Savinov (2007) (1.11), L313-L317.
 * ------------------------------------------------------------------ */
tl_status tl_omega_to_euler_rates(double vartheta, double gamma,
                                  const double omega[3], double rates[3])
{
    double cv = cos(vartheta), sg = sin(gamma), cg = cos(gamma);
    if (!(fabs(cv) >= 1e-12))
        return TL_EINFEASIBLE;
    double k = omega[1] * cg - omega[2] * sg;
    tl_vset(k / cv, omega[1] * sg + omega[2] * cg, omega[0] - k * tan(vartheta), rates);
    return TL_OK;
}

/* ---------------------------------------------------------------------
 * tl_latlon_from_xyz: (2.54) phi = atg(Z / sqrt(X^2 + Y^2)),
 *   lambda = atg(Y/X) (X > 0), pi + atg(Y/X) (X < 0, Y > 0),
 *   -pi + atg(Y/X) (X < 0, Y < 0): that is, lambda = atan2(Y, X).
 *
 * Given:    xyz  position, Earth-fixed frame, m (any length unit)
 * Returned: lat  geocentric latitude, rad, [-pi/2, pi/2]
 *           lon  longitude, rad, (-pi, pi] (also defined for X = 0)
 * Reference: Savinov (2007) (2.54), L1512-L1514.
 * ------------------------------------------------------------------ */
void tl_latlon_from_xyz(const double xyz[3], double *lat, double *lon)
{
    *lat = atan2(xyz[2], hypot(xyz[0], xyz[1]));
    *lon = atan2(xyz[1], xyz[0]);
}
