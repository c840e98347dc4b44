/* cr3bp_model: the restricted circular three-body problem, section 2.7
 * (2.80)-(2.85). See cr3bp_model.h for the frame and the corrections.
 *
 * The book's relaxation for the collinear points (task 2.26's hint). On
 * the X axis (Y = 0) the condition dU/dX = 0 of (2.85) is solved for the
 * distance s to the nearer body, which the nearer body's term alone fixes:
 *   L1 (X3 < X < X2):  s = sqrt(mu2/(mu3/(X - X3)^2 - w^2 X)),   f = X2 - s
 *   L2 (X > X2):       s = sqrt(mu2/(w^2 X - mu3/(X - X3)^2)),   f = X2 + s
 *   L3 (X < X3):       s = sqrt(mu3/(-w^2 X - mu2/(X2 - X)^2)),  f = X3 - s
 * Their slopes at the roots are about -1.5 w^2 s^3/mu2 = -0.42 (L1),
 * -0.59 (L2), and -0.5 w^2 s^3/mu3 = -0.5 (L3), so x = (1 - a) x + a f(x)
 * contracts for every a in (0, 1) (the factor 1 - a (1 - f') stays in
 * (-1, 1) up to a = 1.26 for L2); a = 1/(1 - f'), about 0.7, is the
 * fastest. The iteration stops when |f(x) - x| <= tol, which bounds the
 * error by about tol/(1 - f') whatever a is.
 */
#include "cr3bp_model.h"

#include <math.h>
#include <stddef.h>

#include "constants.h"
#include "nlsolve.h"

void tl_cr3bp_init(tl_cr3bp *m, double mu_moon, double mu_earth, double omega, double d)
{
    double mu = mu_moon + mu_earth;
    m->mu_moon = mu_moon;
    m->mu_earth = mu_earth;
    m->omega = omega;
    m->d = d;
    m->x_moon = d * mu_earth / mu;
    m->x_earth = -d * mu_moon / mu;
}

tl_status tl_cr3bp_check(double mu_moon, double mu_earth, double period, double d,
                         tl_error *err)
{
    double w = TL_TWO_PI / period, k = w * w * d * d * d / (mu_moon + mu_earth);
    if (!(k <= 8.0))
        return tl_error_set(err, TL_EINVAL,
                            "period = %g d with d = %g km, mu_moon = %g and mu_earth = %g m³/s²: "
                            "ω² d³/(γm2 + γm3) = %g exceeds 8, the frame turns so fast that no "
                            "point is at rest at equal distances from both bodies (L4, L5 do "
                            "not exist); a real pair has 1 (Kepler's third law): lengthen "
                            "period or shorten d",
                            period / 86400.0, d / 1e3, mu_moon, mu_earth, k);
    return TL_OK;
}

void tl_cr3bp_distances(const tl_cr3bp *m, const double *r, double *rho_moon,
                        double *rho_earth)
{
    double yz = r[1] * r[1] + r[2] * r[2];
    double dm = r[0] - m->x_moon, de = r[0] - m->x_earth;
    *rho_moon = sqrt(dm * dm + yz);
    *rho_earth = sqrt(de * de + yz);
}

/* (2.81) */
double tl_cr3bp_potential(const tl_cr3bp *m, const double *r)
{
    double r2, r3;
    tl_cr3bp_distances(m, r, &r2, &r3);
    double w2 = m->omega * m->omega;
    return -(m->mu_moon / r2 + m->mu_earth / r3) - 0.5 * w2 * (r[0] * r[0] + r[1] * r[1]);
}

/* The gradient of (2.81): dU/dX = mu2 (X - X2)/rho2^3 + mu3 (X - X3)/rho3^3
 * - w^2 X, and so on. */
void tl_cr3bp_gradient(const tl_cr3bp *m, const double *r, double *g)
{
    double r2, r3;
    tl_cr3bp_distances(m, r, &r2, &r3);
    double k2 = m->mu_moon / (r2 * r2 * r2), k3 = m->mu_earth / (r3 * r3 * r3);
    double w2 = m->omega * m->omega;
    g[0] = k2 * (r[0] - m->x_moon) + k3 * (r[0] - m->x_earth) - w2 * r[0];
    g[1] = (k2 + k3) * r[1] - w2 * r[1];
    g[2] = (k2 + k3) * r[2];
}

/* (2.80), in its form (2.82) */
void tl_cr3bp_accel(const tl_cr3bp *m, const double *y, double *a)
{
    double g[3];
    tl_cr3bp_gradient(m, y, g);
    a[0] = -g[0] + 2.0 * m->omega * y[4];
    a[1] = -g[1] - 2.0 * m->omega * y[3];
    a[2] = -g[2];
}

int tl_cr3bp_rhs(double t, const double *y, double *ydot, void *user)
{
    (void)t;
    const tl_cr3bp *m = user;
    double r2, r3;
    tl_cr3bp_distances(m, y, &r2, &r3);
    if (!(r2 > 0) || !(r3 > 0))
        return 1;
    ydot[0] = y[3];
    ydot[1] = y[4];
    ydot[2] = y[5];
    tl_cr3bp_accel(m, y, ydot + 3);
    return 0;
}

/* (2.84) */
double tl_cr3bp_jacobi(const tl_cr3bp *m, const double *y)
{
    double v2 = y[3] * y[3] + y[4] * y[4] + y[5] * y[5];
    return v2 + 2.0 * tl_cr3bp_potential(m, y);
}

static double residual_at(const tl_cr3bp *m, double x, double y)
{
    double r[3] = {x, y, 0}, g[3];
    tl_cr3bp_gradient(m, r, g);
    return fmax(fabs(g[0]), fabs(g[1]));
}

/* The interval (lo, hi) of the X axis holding the collinear point k and a
 * first guess from the Hill sphere radius d (mu2/(3 mu3))^(1/3). */
static void collinear_bracket(const tl_cr3bp *m, int k, double *lo, double *hi, double *x0)
{
    double h = m->d * cbrt(m->mu_moon / (3.0 * m->mu_earth));
    double far = 10.0 * m->d;
    if (k == TL_L1) {
        *lo = m->x_earth;
        *hi = m->x_moon;
        *x0 = m->x_moon - h;
    } else if (k == TL_L2) {
        *lo = m->x_moon;
        *hi = far;
        *x0 = m->x_moon + h;
    } else {
        *lo = -far;
        *hi = m->x_earth;
        *x0 = m->x_earth - m->d;
    }
}

static void solved(const tl_cr3bp *m, double x, long it, tl_libration *out)
{
    out->x = x;
    out->y = 0.0;
    out->iterations = it;
    out->residual = residual_at(m, x, 0.0);
}

/* Newton on dU/dX(X, 0) = 0; d/dX of the gradient on the axis is
 * -2 mu2/|X - X2|^3 - 2 mu3/|X - X3|^3 - w^2 < 0, so the root in each
 * interval is unique; a step leaving the interval is halved towards it. */
tl_status tl_cr3bp_collinear_newton(const tl_cr3bp *m, int k, double tol, long max_iter,
                                    tl_libration *out, tl_error *err)
{
    double lo, hi, x;
    collinear_bracket(m, k, &lo, &hi, &x);
    double w2 = m->omega * m->omega;
    for (long it = 1; it <= max_iter; it++) {
        double r[3] = {x, 0, 0}, g[3];
        tl_cr3bp_gradient(m, r, g);
        double a2 = fabs(x - m->x_moon), a3 = fabs(x - m->x_earth);
        double dg = -2.0 * m->mu_moon / (a2 * a2 * a2) - 2.0 * m->mu_earth / (a3 * a3 * a3) - w2;
        double dx = -g[0] / dg, xn = x + dx;
        if (xn <= lo)
            xn = 0.5 * (x + lo);
        if (xn >= hi)
            xn = 0.5 * (x + hi);
        dx = xn - x;
        x = xn;
        if (fabs(dx) <= tol) {
            solved(m, x, it, out);
            return TL_OK;
        }
    }
    solved(m, x, max_iter, out);
    return tl_error_set(err, TL_ENOCONV, "L%d: Newton did not converge in %ld iterations",
                        k + 1, max_iter);
}

/* The fixed-point form f of the collinear point k (see the file's
 * head); 0 when x is outside the interval or the root's argument is not
 * positive, i.e. the iteration has left the point's domain. */
static int fixed_point(const tl_cr3bp *m, int k, double x, double *f)
{
    double w2 = m->omega * m->omega, q;
    if (k == TL_L1) {
        if (!(x > m->x_earth && x < m->x_moon))
            return 0;
        q = m->mu_earth / ((x - m->x_earth) * (x - m->x_earth)) - w2 * x;
        if (!(q > 0))
            return 0;
        *f = m->x_moon - sqrt(m->mu_moon / q);
    } else if (k == TL_L2) {
        if (!(x > m->x_moon))
            return 0;
        q = w2 * x - m->mu_earth / ((x - m->x_earth) * (x - m->x_earth));
        if (!(q > 0))
            return 0;
        *f = m->x_moon + sqrt(m->mu_moon / q);
    } else {
        if (!(x < m->x_earth))
            return 0;
        q = -w2 * x - m->mu_moon / ((m->x_moon - x) * (m->x_moon - x));
        if (!(q > 0))
            return 0;
        *f = m->x_earth - sqrt(m->mu_earth / q);
    }
    return isfinite(*f);
}

tl_status tl_cr3bp_collinear_relax(const tl_cr3bp *m, int k, double alpha, double tol,
                                   long max_iter, tl_libration *out, tl_error *err)
{
    double lo, hi, x, f;
    collinear_bracket(m, k, &lo, &hi, &x);
    for (long it = 0; it < max_iter; it++) {
        if (!fixed_point(m, k, x, &f)) {
            solved(m, x, it, out);
            return tl_error_set(err, TL_ENOCONV,
                                "L%d: the relaxation with α = %g diverged (left the point's "
                                "interval at iteration %ld)",
                                k + 1, alpha, it);
        }
        if (fabs(f - x) <= tol) {
            solved(m, f, it + 1, out);
            return TL_OK;
        }
        x = (1.0 - alpha) * x + alpha * f;
    }
    solved(m, x, max_iter, out);
    return tl_error_set(err, TL_ENOCONV,
                        "L%d: the relaxation with α = %g did not converge in %ld iterations",
                        k + 1, alpha, max_iter);
}

void tl_cr3bp_triangular(const tl_cr3bp *m, int k, tl_libration *out)
{
    /* (2.85) with Y != 0: dU/dY = 0 gives mu2/rho2^3 + mu3/rho3^3 = w^2,
     * then dU/dX = 0 gives rho2 = rho3 = rho with rho^3 = (mu2 + mu3)/w^2 */
    double rho = cbrt((m->mu_moon + m->mu_earth) / (m->omega * m->omega));
    double half = 0.5 * m->d;
    double xm = m->x_earth + half;
    double ym = sqrt(rho * rho - half * half);
    out->x = xm;
    out->y = k == TL_L4 ? ym : -ym;
    out->iterations = 0;
    out->residual = residual_at(m, out->x, out->y);
}

typedef struct tri_ctx {
    const tl_cr3bp *m;
} tri_ctx;

static int tri_f(const double *x, double *F, void *user)
{
    const tri_ctx *c = user;
    double r[3] = {x[0], x[1], 0}, g[3];
    tl_cr3bp_gradient(c->m, r, g);
    F[0] = g[0];
    F[1] = g[1];
    return 0;
}

tl_status tl_cr3bp_triangular_newton(const tl_cr3bp *m, int k, long max_iter,
                                     tl_libration *out, tl_error *err)
{
    tri_ctx c = {m};
    double x[2] = {m->x_earth + 0.5 * m->d, (k == TL_L4 ? 1.0 : -1.0) * m->d * sqrt(3.0) / 2};
    double xs[2] = {1.0 / m->d, 1.0 / m->d};
    double fs = m->d * m->d / m->mu_earth; /* ||F|| in units of mu3/d^2 */
    double fsc[2] = {fs, fs};
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    o.method = TL_NL_KINSOL;
    o.fnormtol = 1e-14;
    o.scsteptol = 1e-15;
    o.max_iter = max_iter;
    o.xscale = xs;
    o.fscale = fsc;
    tl_nl_problem p = {2, tri_f, &c};
    tl_nl_report rep;
    tl_status st = tl_nl_solve(&p, x, &o, &rep, err);
    out->x = x[0];
    out->y = x[1];
    out->iterations = rep.iterations;
    out->residual = residual_at(m, x[0], x[1]);
    return st;
}
