/* trajlab: WGS-84 geodetic coordinates (section 1.3, (1.20)-(1.21), and
 * the relaxed iteration (3.70) of LAB 4).
 *
 * Lengths in m, angles in rad; latitude phi in [-pi/2, pi/2], longitude
 * lambda in (-pi, pi] (east positive), H the height above the ellipsoid.
 * Cartesian coordinates are in the Earth-fixed (relative) frame.
 */
#ifndef TL_GEODETIC_H
#define TL_GEODETIC_H

#include "status.h"

/* (1.21) The squared eccentricity e^2 = 2f - f^2 and the semi-minor axis
 * b = a (1 - f) of WGS-84. */
double tl_wgs84_e2(void);
double tl_wgs84_b(void);

/* (1.21) Radius of curvature in the prime vertical N(phi). */
double tl_wgs84_n(double lat);

/* (1.20) geodetic (lat, lon, H) -> Earth-fixed Cartesian xyz. */
void tl_geodetic_to_xyz(double lat, double lon, double h, double xyz[3]);

/* Earth-fixed Cartesian -> geodetic, iterated to |d lat| < 1e-13 rad.
 * TL_EINVAL for non-finite input, TL_ENOCONV if 30 iterations do not
 * suffice (possible only within ~50 km of the Earth's centre). */
tl_status tl_xyz_to_geodetic(const double xyz[3], double *lat, double *lon,
                             double *h);

/* (3.70) The book's relaxed fixed-point iteration (LAB 4), relaxation
 * gamma in (0, 1] (the book: 0.1), to |d lat| < tol_lat (rad) and
 * |d H| < tol_h (m), at most max_iter iterations.  *iterations (may be
 * NULL) receives the count.  TL_EINVAL for bad arguments, TL_ENOCONV when
 * max_iter is reached (the outputs then hold the last iterate).
 * As printed, (3.70) diverges above |phi| = 77 deg for gamma = 0.1; above
 * 45 deg the mirror form (rows of (1.20) exchanged) is used, see
 * geodetic.c.  About 100-250 iterations for tol_lat = 1e-14. */
tl_status tl_xyz_to_geodetic_book(const double xyz[3], double gamma,
                                  double tol_lat, double tol_h, int max_iter,
                                  double *lat, double *lon, double *h,
                                  int *iterations);

#endif
