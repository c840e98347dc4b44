/* trajlab: WGS-84 geodetic coordinates (Savinov 2007, section 1.3,
 * (1.20)-(1.21); LAB 4, (3.70)).
 *
 * Pure functions: no I/O, no globals, no allocation.
 */
#include "geodetic.h"

#include <math.h>

#include "constants.h"
#include "frames.h"

#define GEOD_TOL 1e-13
#define GEOD_MAXIT 30

/* (1.21) e^2 = 2 alpha - alpha^2, alpha the flattening (L464, [corr]). */
double tl_wgs84_e2(void)
{
    return TL_WGS84_F * (2.0 - TL_WGS84_F);
}

double tl_wgs84_b(void)
{
    return TL_WGS84_A * (1.0 - TL_WGS84_F);
}

/* (1.21) N = a / sqrt(1 - e^2 sin^2 phi). */
double tl_wgs84_n(double lat)
{
    double s = sin(lat);
    return TL_WGS84_A / sqrt(1.0 - tl_wgs84_e2() * s * s);
}

/* ---------------------------------------------------------------------
 * tl_geodetic_to_xyz: (1.20) X = (N+H) cos phi cos lambda,
 *   Y = (N+H) cos phi sin lambda, Z = [(1-e^2) N + H] sin phi.
 *
 * Given:    lat  geodetic latitude phi_e, rad
 *           lon  longitude lambda_e, rad (east positive)
 *           h    height H above the WGS-84 ellipsoid, m
 * Returned: xyz  Earth-fixed Cartesian coordinates, m
 * Reference: Savinov (2007) (1.20)-(1.21), L456-L464.
 * ------------------------------------------------------------------ */
void tl_geodetic_to_xyz(double lat, double lon, double h, double xyz[3])
{
    double n = tl_wgs84_n(lat), c = cos(lat);
    xyz[0] = (n + h) * c * cos(lon);
    xyz[1] = (n + h) * c * sin(lon);
    xyz[2] = ((1.0 - tl_wgs84_e2()) * n + h) * sin(lat);
}

/* Height above the ellipsoid of a point at distance p from the axis and
 * Z from the equator, given its geodetic latitude: the projection of the
 * point on the normal, p cos phi + Z sin phi = N + H - e^2 N sin^2 phi,
 * which is well conditioned at every latitude. */
static double height_of(double p, double z, double lat)
{
    double s = sin(lat), c = cos(lat);
    return p * c + z * s - TL_WGS84_A * sqrt(1.0 - tl_wgs84_e2() * s * s);
}

/* ---------------------------------------------------------------------
 * tl_xyz_to_geodetic: inverse of (1.20), accurate method.
 *
 * Given:    xyz  Earth-fixed Cartesian coordinates, m
 * Returned: lat  geodetic latitude, rad;  lon  longitude, rad, (-pi, pi]
 *           h    height above the ellipsoid, m
 * Status:   TL_OK, TL_EINVAL (non-finite input), TL_ENOCONV (see below).
 * Notes:
 *   1) Bowring's iteration on the parametric latitude beta,
 *      tg beta = (1 - f) tg phi, phi = atg((Z + e'^2 b sin^3 beta) /
 *      (p - e^2 a cos^3 beta)), started from beta = atg(Z / ((1 - f) p));
 *      one or two iterations reach 1e-13 rad at heights from -1 km up
 *      (Bowring, Survey Review 23, 1976).
 *   2) On the axis (p = 0) phi = +-pi/2 and H = |Z| - b exactly; at the
 *      centre phi = 0, lambda = 0, H = -a (the geodetic latitude is
 *      undefined there).
 * Reference: Savinov (2007) (1.20)-(1.21).
 * ------------------------------------------------------------------ */
tl_status tl_xyz_to_geodetic(const double xyz[3], double *lat, double *lon,
                             double *h)
{
    const double a = TL_WGS84_A, b = tl_wgs84_b(), e2 = tl_wgs84_e2();
    const double ep2 = e2 / (1.0 - e2);
    if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]))
        return TL_EINVAL;
    double p = hypot(xyz[0], xyz[1]), z = xyz[2];
    *lon = (p > 0.0) ? atan2(xyz[1], xyz[0]) : 0.0;
    if (p == 0.0) {
        *lat = (z > 0.0) ? TL_PI / 2 : (z < 0.0 ? -TL_PI / 2 : 0.0);
        *h = (z != 0.0) ? fabs(z) - b : -a;
        return TL_OK;
    }
    double beta = atan2(z, (1.0 - TL_WGS84_F) * p), phi = 0.0;
    for (int k = 0; k < GEOD_MAXIT; k++) {
        double sb = sin(beta), cb = cos(beta);
        double phin = atan2(z + ep2 * b * sb * sb * sb, p - e2 * a * cb * cb * cb);
        double d = phin - phi;
        phi = phin;
        beta = atan2((1.0 - TL_WGS84_F) * sin(phi), cos(phi));
        if (k > 0 && fabs(d) < GEOD_TOL) {
            *lat = phi;
            *h = height_of(p, z, phi);
            return TL_OK;
        }
    }
    *lat = phi;
    *h = height_of(p, z, phi);
    return TL_ENOCONV;
}

/* One relaxed step of (3.70) for the latitude and the height, as printed
 * (the Z row of (1.20) gives phi, the equatorial row gives H), or its
 * mirror image near the poles (the equatorial row gives phi, the Z row
 * gives H).  See note 2 of tl_xyz_to_geodetic_book. */
static void book_step(double p, double z, double gamma, int polar, double n,
                      double *phi, double *hh)
{
    const double e2 = tl_wgs84_e2();
    double arg, target;
    if (!polar) {
        arg = z / ((1.0 - e2) * n + *hh);
        arg = arg > 1.0 ? 1.0 : (arg < -1.0 ? -1.0 : arg);
        target = asin(arg);
    } else {
        arg = p / (n + *hh);
        arg = arg > 1.0 ? 1.0 : (arg < 0.0 ? 0.0 : arg);
        target = copysign(acos(arg), z);
    }
    *phi = gamma * target + (1.0 - gamma) * *phi;
    if (!polar)
        *hh = p / cos(*phi) - n;
    else
        *hh = z / sin(*phi) - (1.0 - e2) * n;
}

/* ---------------------------------------------------------------------
 * tl_xyz_to_geodetic_book: (3.70) relaxed fixed-point iteration, LAB 4.
 *
 *   N^(k)   = gamma a / sqrt(1 - e^2 sin^2 phi^(k-1)) + (1 - gamma) N^(k-1)
 *   phi^(k) = gamma arcsin(Z / ((1 - e^2) N^(k) + H^(k-1))) + (1 - gamma) phi^(k-1)
 *   H^(k)   = sqrt(X^2 + Y^2) / cos phi^(k) - N^(k)
 *
 * Given:    xyz       Earth-fixed Cartesian coordinates, m (|xyz| > 0)
 *           gamma     relaxation factor, 0 < gamma <= 1 (book: 0.1)
 *           tol_lat   stop when |phi^(k) - phi^(k-1)| < tol_lat, rad, > 0
 *           tol_h     ... and |H^(k) - H^(k-1)| < tol_h, m, > 0
 *           max_iter  iteration limit, >= 1
 * Returned: lat, lon, h  geodetic latitude (rad), longitude (rad), height (m)
 *           iterations   iterations made (may be NULL)
 * Status:   TL_OK, TL_EINVAL (bad argument), TL_ENOCONV (max_iter reached;
 *           the outputs hold the last iterate).
 * Notes:
 *   1) Start as the book: H^(0) = |r| - R (R = 6371 km), phi^(0) the
 *      geocentric latitude, lambda from (2.54) (it is not iterated);
 *      N^(0) = N(phi^(0)) (the book gives no N^(0)).  The book's
 *      H = Y/(cos phi sin lambda) - N, singular for sin lambda = 0, is
 *      used as sqrt(X^2 + Y^2)/cos phi - N, the same row of (1.20).
 *   2) Stability: linearised, one step multiplies the latitude error by
 *      1 - gamma / cos^2 phi, so the printed iteration converges only for
 *      cos^2 phi > gamma/2, |phi| < 77.1 deg for gamma = 0.1, and diverges
 *      (oscillates) nearer the poles.  For |phi^(0)| > 45 deg the mirror
 *      form is used, with the rows of (1.20) exchanged:
 *        phi^(k) = gamma sign(Z) arccos(sqrt(X^2+Y^2) / (N^(k) + H^(k-1)))
 *                  + (1 - gamma) phi^(k-1),
 *        H^(k)   = Z / sin phi^(k) - (1 - e^2) N^(k),
 *      whose factor 1 - gamma / sin^2 phi is stable for |phi| > 12.9 deg.
 *   3) The arcsin (arccos) argument is clipped to its domain: with the
 *      book's start H^(0) = |r| - 6371 km the argument can exceed 1 in
 *      the first steps.
 *   4) The step test is not an error bound: with gamma = 0.1 the error
 *      shrinks by about 1 - gamma a step (the N relaxation), so it is
 *      about 10 times the last step.
 * Reference: Savinov (2007) (3.70), LAB 4 (L2593-L2607); (1.20)-(1.21).
 * ------------------------------------------------------------------ */
tl_status tl_xyz_to_geodetic_book(const double xyz[3], double gamma,
                                  double tol_lat, double tol_h, int max_iter,
                                  double *lat, double *lon, double *h,
                                  int *iterations)
{
    if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]) ||
        !(gamma > 0.0 && gamma <= 1.0) || !(tol_lat > 0.0) || !(tol_h > 0.0) ||
        max_iter < 1)
        return TL_EINVAL;
    double r = sqrt(xyz[0] * xyz[0] + xyz[1] * xyz[1] + xyz[2] * xyz[2]);
    if (!(r > 0.0))
        return TL_EINVAL;
    double p = hypot(xyz[0], xyz[1]), z = xyz[2];
    double phi, hh = r - TL_R_EARTH;
    tl_latlon_from_xyz(xyz, &phi, lon); /* (2.54) */
    int polar = fabs(phi) > TL_PI / 4;
    double n = tl_wgs84_n(phi);
    for (int k = 1; k <= max_iter; k++) {
        double phi0 = phi, h0 = hh;
        n = gamma * tl_wgs84_n(phi) + (1.0 - gamma) * n;
        book_step(p, z, gamma, polar, n, &phi, &hh);
        if (fabs(phi - phi0) < tol_lat && fabs(hh - h0) < tol_h) {
            *lat = phi;
            *h = hh;
            if (iterations)
                *iterations = k;
            return TL_OK;
        }
    }
    *lat = phi;
    *h = hh;
    if (iterations)
        *iterations = max_iter;
    return TL_ENOCONV;
}
