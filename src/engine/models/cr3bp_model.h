/* cr3bp_model: the restricted circular three-body problem of section 2.7
 * (Savinov 2007, L1905-L1966), shared by `libration` (task 2.26) and
 * `threebody`.
 *
 * Frame. The rotating frame OXYZ with its origin at the barycentre O of
 * the two primaries and omega = [0; 0; omega] (L1905-L1925). The primaries
 * rest on the X axis: the Earth (the book's m3) at X3 = -d m2/(m2 + m3),
 * the Moon (m2) at X2 = +d m3/(m2 + m3), so the Moon moves towards +Y in
 * the inertial frame and L4 (Y > 0) leads it by 60 deg.
 *
 * The equations as corrected in the inventory [corr]:
 *   (2.80) X'' = -mu2 (X - X2)/rho2^3 - mu3 (X - X3)/rho3^3 + w^2 X + 2 w Y'
 *          Y'' = -mu2 Y/rho2^3 - mu3 Y/rho3^3 + w^2 Y - 2 w X'
 *          Z'' = -Z (mu2/rho2^3 + mu3/rho3^3)          (no w^2 Z term)
 *   (2.81) U = -(mu2/rho2 + mu3/rho3) - w^2 (X^2 + Y^2)/2 (no Z^2 term)
 *   (2.82) X'' = -dU/dX + 2 w Y', Y'' = -dU/dY - 2 w X', Z'' = -dU/dZ
 *   (2.84) V^2 = -2U + C, i.e. C = V^2 + 2U (the book's sign: C < 0 for
 *          bound motion; the usual Jacobi constant is -C); the motion is
 *          confined to 2U <= C, bounded by the zero-velocity surface 2U = C.
 *   (2.85) the libration points: dU/dX = dU/dY = dU/dZ = 0 (so Z = 0).
 * mu2 = gamma m2, mu3 = gamma m3. omega is taken as given (task 2.26: the
 * sidereal month), not from Kepler's third law: with the task's data
 * omega^2 d^3 = 4.024e14 differs from mu2 + mu3 = 4.035e14 by 0.3 %
 * (inventory PART 3 row 19), so the triangular points lie at
 * (mu2 + mu3)^(1/3)/omega^(2/3) = 384 748 km from both bodies, not at d.
 *
 * All values SI: m, s, rad/s, m^3/s^2.
 */
#ifndef TL_CR3BP_MODEL_H
#define TL_CR3BP_MODEL_H

#include "status.h"

typedef struct tl_cr3bp {
    double mu_moon;  /* gamma m2, m^3/s^2 */
    double mu_earth; /* gamma m3, m^3/s^2 */
    double omega;    /* angular rate of the frame, rad/s */
    double d;        /* distance |m2 m3|, m */
    double x_moon;   /* X2 = d mu3/(mu2 + mu3) */
    double x_earth;  /* X3 = -d mu2/(mu2 + mu3) */
} tl_cr3bp;

/* Fills m from the primaries' parameters (all > 0). */
void tl_cr3bp_init(tl_cr3bp *m, double mu_moon, double mu_earth, double omega, double d);

/* Distances rho2 (from the Moon) and rho3 (from the Earth) of r[3]. */
void tl_cr3bp_distances(const tl_cr3bp *m, const double *r, double *rho_moon,
                        double *rho_earth);

/* (2.81): U at r[3] (m^2/s^2). */
double tl_cr3bp_potential(const tl_cr3bp *m, const double *r);

/* The gradient dU/dX, dU/dY, dU/dZ of (2.81) at r[3] into g[3] (m/s^2). */
void tl_cr3bp_gradient(const tl_cr3bp *m, const double *r, double *g);

/* (2.80): the acceleration a[3] in the rotating frame for the state
 * y = (X, Y, Z, X', Y', Z'). */
void tl_cr3bp_accel(const tl_cr3bp *m, const double *y, double *a);

/* (2.80) as a first-order system for the ODE layer; user is a const
 * tl_cr3bp. Returns 0, or 1 (recoverable) at a primary's centre. */
int tl_cr3bp_rhs(double t, const double *y, double *ydot, void *user);

/* (2.84): C = V^2 + 2U for the state y[6] (m^2/s^2). */
double tl_cr3bp_jacobi(const tl_cr3bp *m, const double *y);

/* The five libration points (2.85). L1 between the bodies, L2 beyond the
 * Moon, L3 beyond the Earth (the book's Fig. 2.12, L1957-L1964), L4 at
 * Y > 0 and L5 at Y < 0. */
enum { TL_L1 = 0, TL_L2, TL_L3, TL_L4, TL_L5, TL_NLIB };

/* The solution of one point by one method. */
typedef struct tl_libration {
    double x, y;      /* m, rotating frame */
    long iterations;  /* 0 for a closed form */
    double residual;  /* max |dU/dX|, |dU/dY| at (x, y), m/s^2 */
} tl_libration;

/* The collinear point k (TL_L1..TL_L3) by Newton's method on
 * dU/dX(X, 0) = 0 with the analytic derivative, from the Hill-sphere
 * guess, until |dX| <= tol (m) or max_iter iterations (TL_ENOCONV). */
tl_status tl_cr3bp_collinear_newton(const tl_cr3bp *m, int k, double tol, long max_iter,
                                    tl_libration *out, tl_error *err);

/* The collinear point k by the book's relaxation (task 2.26's hint)
 *   x(k+1) = (1 - alpha) x(k) + alpha f(x(k)),
 * with the fixed-point forms f solved for the distance to the nearer
 * body (cr3bp_model.c says which and why they converge). TL_ENOCONV when
 * |dx| > tol after max_iter steps, or when an iterate leaves the interval
 * of the point (the iteration diverged). */
tl_status tl_cr3bp_collinear_relax(const tl_cr3bp *m, int k, double alpha, double tol,
                                   long max_iter, tl_libration *out, tl_error *err);

/* The triangular point k (TL_L4, TL_L5) from the equilateral geometry:
 * equal distances (mu2 + mu3)^(1/3)/omega^(2/3) from both bodies, which is
 * what (2.85) gives for Y != 0 (0 iterations). */
void tl_cr3bp_triangular(const tl_cr3bp *m, int k, tl_libration *out);

/* The triangular point k solved from (2.85) as a 2-D system by KINSOL
 * (nlsolve.h) from the equilateral triangle of side d. */
tl_status tl_cr3bp_triangular_newton(const tl_cr3bp *m, int k, long max_iter,
                                     tl_libration *out, tl_error *err);

/* The triangular points (2.85) exist where their distance from both
 * bodies, rho = ((mu2 + mu3)/omega^2)^(1/3), reaches half their distance
 * d: omega^2 d^3/(mu2 + mu3) <= 8 (1 for a Kepler orbit, (2.47)). TL_EINVAL
 * naming the parameters (period in s, d in m) otherwise. */
tl_status tl_cr3bp_check(double mu_moon, double mu_earth, double period, double d,
                         tl_error *err);

#endif
