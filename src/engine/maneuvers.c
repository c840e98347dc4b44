/* trajlab: impulsive manoeuvres (Savinov 2007, sections 2.5-2.6).
 *
 * Pure functions: no I/O, no globals, no allocation. The optima and the
 * thresholds are roots of analytic derivatives (or of cost differences)
 * found by bisection inside a bracket that the function checks first, so
 * every search is bounded (ROOT_MAX_ITER halvings) and cannot wander.
 */
#include "maneuvers.h"

#include <math.h>
#include <stddef.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"

/* Bisection: at most ROOT_MAX_ITER halvings, to a bracket of ROOT_REL_TOL
 * relative (55 halvings take [2, 100] to 3e-15). */
#define ROOT_MAX_ITER 200
#define ROOT_REL_TOL 1e-15
/* The bracket of the Hohmann maximum and of the two thresholds, r̄ in
 * [2, 100]: d(2.59)/dr̄ > 0 at 2 and < 0 at 100; the bi-parabolic limit is
 * dearer than Hohmann at 2 and cheaper at 100. */
#define RBAR_BRACKET_LO 2.0
#define RBAR_BRACKET_HI 100.0
/* Scan of (2.60) - (2.59) over (1, r̄_a) for the first change of sign, in
 * CROSS_SCAN geometric steps; the last point stops this short of r̄_a,
 * where the two costs meet (both are the Hohmann cost to r̄_a). */
#define CROSS_SCAN 4000
#define CROSS_END_GAP 1e-9
/* Scan of (2.64) over [0, Δi] before the root of (2.65) is bracketed. */
#define SPLIT_SCAN 360

typedef double (*scalar_fn)(double x, const void *ctx);

/* A root of f in [a, b], f(a) and f(b) of opposite signs (or one zero).
 * TL_EINVAL if they are not, TL_ENOCONV if the halvings run out. */
static tl_status bisect(scalar_fn f, const void *ctx, double a, double b, double *x,
                        int *iterations)
{
    double fa = f(a, ctx), fb = f(b, ctx);
    int it = 0;
    if (iterations)
        *iterations = 0;
    if (!(isfinite(fa) && isfinite(fb)) || (fa > 0) == (fb > 0)) {
        if (fa == 0 || fb == 0) {
            *x = fa == 0 ? a : b;
            return TL_OK;
        }
        return TL_EINVAL;
    }
    while (it < ROOT_MAX_ITER) {
        double m = 0.5 * (a + b), fm = f(m, ctx);
        it++;
        if (fm == 0 || b - a <= ROOT_REL_TOL * fmax(1.0, fabs(m))) {
            a = b = m;
            break;
        }
        if ((fm > 0) == (fa > 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    *x = 0.5 * (a + b);
    if (iterations)
        *iterations = it;
    return a == b ? TL_OK : TL_ENOCONV;
}

/* (2.39) the speed at the pericentre/apocentre r1 of an ellipse whose
 * other apse is r2: V = V_кр(r1) sqrt(2 r2/(r1 + r2)). */
static double apse_speed(double r1, double r2, double mu)
{
    return tl_v_circular(r1, mu) * sqrt(2.0 * r2 / (r1 + r2));
}

/* ---------------------------------------------------------------------
 * tl_coaxial_transfer_dv: (2.55)-(2.56)
 *   ΔV1 = V_кр(r_πн) [sqrt(2 r_aк/(r_πн + r_aк)) - sqrt(2 r_aн/(r_πн + r_aн))]
 *   ΔV2 = V_кр(r_aк) [sqrt(2 r_πк/(r_aк + r_πк)) - sqrt(2 r_πн/(r_aк + r_πн))]
 * Given:    the apsides of the initial (n) and final (k) orbits, m, > 0
 * Returned: dv1, dv2 (m/s, signed), the signed sum.
 * Reference: Savinov (2007) (2.55)-(2.56), L1549-L1564, Fig. 2.8.
 * ------------------------------------------------------------------ */
double tl_coaxial_transfer_dv(double r_pi_n, double r_a_n, double r_pi_k, double r_a_k,
                              double mu, double *dv1, double *dv2)
{
    if (!(r_pi_n > 0 && r_a_n > 0 && r_pi_k > 0 && r_a_k > 0 && mu > 0))
        return NAN;
    double d1 = apse_speed(r_pi_n, r_a_k, mu) - apse_speed(r_pi_n, r_a_n, mu);
    double d2 = apse_speed(r_a_k, r_pi_k, mu) - apse_speed(r_a_k, r_pi_n, mu);
    if (dv1)
        *dv1 = d1;
    if (dv2)
        *dv2 = d2;
    return d1 + d2;
}

/* (2.57): (2.55)-(2.56) with r_πн = r_aн = r_n, r_πк = r_aк = r_k. */
double tl_hohmann_dv(double r_n, double r_k, double mu, double *dv1, double *dv2)
{
    double d1, d2;
    if (!isfinite(tl_coaxial_transfer_dv(r_n, r_n, r_k, r_k, mu, &d1, &d2)))
        return NAN;
    if (dv1)
        *dv1 = fabs(d1);
    if (dv2)
        *dv2 = fabs(d2);
    return fabs(d1) + fabs(d2);
}

/* (2.59) Δu_Σ = sqrt(2 r̄/(1 + r̄)) - 1 + (1/sqrt r̄)(1 - sqrt(2/(1 + r̄))). */
double tl_hohmann_du(double rbar)
{
    if (!(rbar > 0))
        return NAN;
    return sqrt(2.0 * rbar / (1.0 + rbar)) - 1.0
           + (1.0 - sqrt(2.0 / (1.0 + rbar))) / sqrt(rbar);
}

/* d(2.59)/dr̄: (2.59) is √2 (r̄ - 1)/sqrt(r̄ (r̄ + 1)) + 1/sqrt r̄ - 1. */
double tl_hohmann_du_deriv(double rbar)
{
    if (!(rbar > 0))
        return NAN;
    double q = rbar * (rbar + 1.0);
    return TL_SQRT2 * (3.0 * rbar + 1.0) / (2.0 * q * sqrt(q))
           - 1.0 / (2.0 * rbar * sqrt(rbar));
}

/* L1586: (2.59) -> √2 - 1 as r̄ -> ∞. */
double tl_hohmann_du_limit(void)
{
    return TL_SQRT2 - 1.0;
}

/* (2.60) Δu_Σ = sqrt(2 r̄_a/(1 + r̄_a)) - 1
 *             + (1/sqrt r̄_a)(sqrt(2 r̄/(r̄ + r̄_a)) - sqrt(2/(1 + r̄_a)))
 *             + (1/sqrt r̄)(sqrt(2 r̄_a/(r̄ + r̄_a)) - 1). */
double tl_bielliptic_du(double rbar, double rbar_a)
{
    if (!(rbar > 0) || !(rbar_a >= rbar))
        return NAN;
    double a = rbar_a, r = rbar;
    return sqrt(2.0 * a / (1.0 + a)) - 1.0
           + (sqrt(2.0 * r / (r + a)) - sqrt(2.0 / (1.0 + a))) / sqrt(a)
           + (sqrt(2.0 * a / (r + a)) - 1.0) / sqrt(r);
}

/* ∂(2.60)/∂r̄_a, term by term of (2.60) written as
 * √2 sqrt(a/(1+a)) + sqrt(2r)/sqrt(a(r+a)) - √2/sqrt(a(1+a))
 * + sqrt(2/r) sqrt(a/(r+a)) - 1 - 1/sqrt r. */
double tl_bielliptic_du_deriv_a(double rbar, double rbar_a)
{
    if (!(rbar > 0) || !(rbar_a > 0))
        return NAN;
    double a = rbar_a, r = rbar;
    double q1 = a * (1.0 + a), qr = a * (r + a);
    double t1 = TL_SQRT2 / (2.0 * sqrt(a) * pow(1.0 + a, 1.5));
    double t2 = -sqrt(2.0 * r) * (r + 2.0 * a) / (2.0 * qr * sqrt(qr));
    double t3 = TL_SQRT2 * (1.0 + 2.0 * a) / (2.0 * q1 * sqrt(q1));
    double t4 = sqrt(2.0 * r) / (2.0 * sqrt(a) * pow(r + a, 1.5));
    return t1 + t2 + t3 + t4;
}

/* (2.60) as r̄_a -> ∞: √2 - 1 + (√2 - 1)/sqrt r̄. */
double tl_bielliptic_du_inf(double rbar)
{
    if (!(rbar > 0))
        return NAN;
    return (TL_SQRT2 - 1.0) * (1.0 + 1.0 / sqrt(rbar));
}

/* (2.60) dimensional, from (2.39) and (2.22): out along (r_n, r_a), at r_a
 * onto (r_k, r_a), at r_k onto the circle. */
double tl_bielliptic_dv(double r_n, double r_k, double r_a, double mu, double dv[3])
{
    if (!(r_n > 0 && r_k > 0 && mu > 0) || !(r_a >= r_k) || !(r_a >= r_n))
        return NAN;
    double d[3] = {
        fabs(apse_speed(r_n, r_a, mu) - tl_v_circular(r_n, mu)),
        fabs(apse_speed(r_a, r_k, mu) - apse_speed(r_a, r_n, mu)),
        fabs(apse_speed(r_k, r_a, mu) - tl_v_circular(r_k, mu)),
    };
    if (dv)
        for (int k = 0; k < 3; k++)
            dv[k] = d[k];
    return d[0] + d[1] + d[2];
}

/* (2.47) half the period of the half-ellipse with apsides r_n, r_k (L1594). */
double tl_hohmann_time(double r_n, double r_k, double mu)
{
    return 0.5 * tl_period(0.5 * (r_n + r_k), mu);
}

double tl_bielliptic_time(double r_n, double r_k, double r_a, double mu)
{
    return tl_hohmann_time(r_n, r_a, mu) + tl_hohmann_time(r_a, r_k, mu);
}

static double hohmann_deriv_fn(double x, const void *ctx)
{
    (void)ctx;
    return tl_hohmann_du_deriv(x);
}

tl_status tl_hohmann_du_max(double *rbar, double *du)
{
    tl_status st = bisect(hohmann_deriv_fn, NULL, RBAR_BRACKET_LO, RBAR_BRACKET_HI, rbar,
                          NULL);
    *du = tl_hohmann_du(*rbar);
    return st == TL_OK ? TL_OK : TL_ENOCONV;
}

/* (2.60) with r̄_a -> ∞ minus (2.59): > 0 where Hohmann is cheaper. */
static double inf_minus_hohmann(double x, const void *ctx)
{
    (void)ctx;
    return tl_bielliptic_du_inf(x) - tl_hohmann_du(x);
}

tl_status tl_bielliptic_inf_threshold(double *rbar)
{
    tl_status st = bisect(inf_minus_hohmann, NULL, RBAR_BRACKET_LO, RBAR_BRACKET_HI, rbar,
                          NULL);
    return st == TL_OK ? TL_OK : TL_ENOCONV;
}

/* ∂(2.60)/∂r̄_a at r̄_a = r̄: a bi-elliptic apocentre just beyond the final
 * orbit saves against Hohmann where this is negative. */
static double deriv_at_hohmann(double x, const void *ctx)
{
    (void)ctx;
    return tl_bielliptic_du_deriv_a(x, x);
}

tl_status tl_bielliptic_any_threshold(double *rbar)
{
    tl_status st = bisect(deriv_at_hohmann, NULL, RBAR_BRACKET_LO, RBAR_BRACKET_HI, rbar,
                          NULL);
    return st == TL_OK ? TL_OK : TL_ENOCONV;
}

/* (2.60) - (2.59) at r̄ = x for the r̄_a in ctx. */
static double bielliptic_minus_hohmann(double x, const void *ctx)
{
    double rbar_a = *(const double *)ctx;
    return tl_bielliptic_du(x, rbar_a) - tl_hohmann_du(x);
}

tl_status tl_bielliptic_crossing(double rbar_a, double *rbar)
{
    *rbar = NAN;
    if (!(rbar_a > 1) || !isfinite(rbar_a))
        return TL_EINFEASIBLE;
    double hi_end = rbar_a * (1.0 - CROSS_END_GAP);
    double lo = pow(rbar_a, 1.0 / CROSS_SCAN);
    double d_lo = bielliptic_minus_hohmann(lo, &rbar_a);
    for (int k = 2; k <= CROSS_SCAN; k++) {
        double hi = k < CROSS_SCAN ? pow(rbar_a, (double)k / CROSS_SCAN) : hi_end;
        double d_hi = bielliptic_minus_hohmann(hi, &rbar_a);
        if (d_lo > 0 && d_hi <= 0) {
            tl_status st = bisect(bielliptic_minus_hohmann, &rbar_a, lo, hi, rbar, NULL);
            return st == TL_OK ? TL_OK : TL_ENOCONV;
        }
        lo = hi;
        d_lo = d_hi;
    }
    return TL_EINFEASIBLE;
}

/* The constants of (2.64) for r̄: A1 - B1 cos Δi1 and A2 - B2 cos(Δi1 - Δi). */
typedef struct split_coef {
    double a1, b1, a2, b2, rbar;
} split_coef;

static split_coef split_coef_of(double rbar)
{
    split_coef c;
    c.rbar = rbar;
    c.a1 = (1.0 + 3.0 * rbar) / (1.0 + rbar);
    c.b1 = 2.0 * sqrt(2.0 * rbar / (1.0 + rbar));
    c.a2 = (3.0 + rbar) / (1.0 + rbar);
    c.b2 = 2.0 * sqrt(2.0 / (1.0 + rbar));
    return c;
}

/* sqrt(A - B cos x), the radicand clipped at 0 against rounding (it is 0
 * only for A = B, r̄ = 1, at x = 0). */
static double law_of_cosines(double a, double b, double x)
{
    double q = a - b * cos(x);
    return sqrt(q > 0 ? q : 0);
}

/* d sqrt(A - B cos x)/dx = B sin x / (2 sqrt(A - B cos x)); 0 at a zero
 * radicand (x = 0, where sin x = 0 too). */
static double law_of_cosines_deriv(double a, double b, double x)
{
    double s = law_of_cosines(a, b, x);
    return s > 0 ? b * sin(x) / (2.0 * s) : 0.0;
}

/* (2.64) Δu_Σ = sqrt(A1 - B1 cos Δi1) + (1/sqrt r̄) sqrt(A2 - B2 cos(Δi1 - Δi)),
 * A1 = (1 + 3 r̄)/(1 + r̄), B1 = 2 sqrt(2 r̄/(1 + r̄)),
 * A2 = (3 + r̄)/(1 + r̄),  B2 = 2 sqrt(2/(1 + r̄)). L1787. */
double tl_noncoplanar_du(double rbar, double di, double di1, double *du1, double *du2)
{
    if (!(rbar > 0))
        return NAN;
    split_coef c = split_coef_of(rbar);
    double u1 = law_of_cosines(c.a1, c.b1, di1);
    double u2 = law_of_cosines(c.a2, c.b2, di1 - di) / sqrt(rbar);
    if (du1)
        *du1 = u1;
    if (du2)
        *du2 = u2;
    return u1 + u2;
}

/* (2.65) ∂Δu_Σ/∂Δi1 of (2.64). */
double tl_noncoplanar_du_deriv(double rbar, double di, double di1)
{
    if (!(rbar > 0))
        return NAN;
    split_coef c = split_coef_of(rbar);
    return law_of_cosines_deriv(c.a1, c.b1, di1)
           + law_of_cosines_deriv(c.a2, c.b2, di1 - di) / sqrt(rbar);
}

/* L1781: ΔV1 = sqrt(V_кр^2(r_н) + V_π^2 - 2 V_кр(r_н) V_π cos Δi1),
 *        ΔV2 = sqrt(V_a^2 + V_кр^2(r_к) - 2 V_a V_кр(r_к) cos(Δi - Δi1)),
 * V_π, V_a the speeds of the transfer half-ellipse at r_н and r_к (the OCR
 * prints V_кр(r_н) in ΔV2; the circular speed there is V_кр(r_к)). */
double tl_noncoplanar_dv(double r_n, double r_k, double di, double di1, double mu,
                         double *dv1, double *dv2)
{
    if (!(r_n > 0 && r_k > 0 && mu > 0))
        return NAN;
    double vc_n = tl_v_circular(r_n, mu), vc_k = tl_v_circular(r_k, mu);
    double vp = apse_speed(r_n, r_k, mu), va = apse_speed(r_k, r_n, mu);
    double d1 = law_of_cosines(vc_n * vc_n + vp * vp, 2.0 * vc_n * vp, di1);
    double d2 = law_of_cosines(va * va + vc_k * vc_k, 2.0 * va * vc_k, di - di1);
    if (dv1)
        *dv1 = d1;
    if (dv2)
        *dv2 = d2;
    return d1 + d2;
}

typedef struct split_ctx {
    double rbar, di;
} split_ctx;

static double split_deriv_fn(double x, const void *ctx)
{
    const split_ctx *s = ctx;
    return tl_noncoplanar_du_deriv(s->rbar, s->di, x);
}

/* The scan point of least (2.64) over [0, di], SPLIT_SCAN steps. */
static int split_scan_min(double rbar, double di)
{
    int best = 0;
    double fbest = INFINITY;
    for (int k = 0; k <= SPLIT_SCAN; k++) {
        double f = tl_noncoplanar_du(rbar, di, di * k / SPLIT_SCAN, NULL, NULL);
        if (f < fbest) {
            fbest = f;
            best = k;
        }
    }
    return best;
}

tl_status tl_noncoplanar_best_split(double rbar, double di, double *di1, double *du,
                                    int *interior, int *iterations)
{
    if (!(rbar > 0) || !(di >= 0 && di <= TL_PI))
        return TL_EINVAL;
    *interior = 0;
    if (iterations)
        *iterations = 0;
    int k = split_scan_min(rbar, di);
    double x = di * k / SPLIT_SCAN;
    double lo = di * (k > 0 ? k - 1 : 0) / SPLIT_SCAN;
    double hi = di * (k < SPLIT_SCAN ? k + 1 : SPLIT_SCAN) / SPLIT_SCAN;
    split_ctx ctx = {rbar, di};
    if (di > 0 && split_deriv_fn(lo, &ctx) < 0 && split_deriv_fn(hi, &ctx) > 0) {
        double root;
        if (bisect(split_deriv_fn, &ctx, lo, hi, &root, iterations) != TL_OK)
            return TL_ENOCONV;
        /* the root is the minimum in the bracket unless a kink at an end
         * (r̄ near 1, x = 0) is lower still */
        if (tl_noncoplanar_du(rbar, di, root, NULL, NULL)
            <= tl_noncoplanar_du(rbar, di, x, NULL, NULL)) {
            x = root;
            *interior = 1;
        }
    }
    *di1 = x;
    *du = tl_noncoplanar_du(rbar, di, x, NULL, NULL);
    return TL_OK;
}

/* Task 2.22 (L1801-L1803, L1809): along (r_n, r_a); at r_a, from V_a of
 * that ellipse to V_a of (r_k, r_a) turned by di (the law of cosines); at
 * r_k, from its pericentre speed down to the circle. */
double tl_threeimpulse_dv(double r_n, double r_k, double r_a, double di, double mu,
                          double dv[3])
{
    if (!(r_n > 0 && r_k > 0 && mu > 0) || !(r_a >= r_k) || !(r_a >= r_n))
        return NAN;
    double va1 = apse_speed(r_a, r_n, mu), va2 = apse_speed(r_a, r_k, mu);
    double d[3] = {
        fabs(apse_speed(r_n, r_a, mu) - tl_v_circular(r_n, mu)),
        law_of_cosines(va1 * va1 + va2 * va2, 2.0 * va1 * va2, di),
        fabs(apse_speed(r_k, r_a, mu) - tl_v_circular(r_k, mu)),
    };
    if (dv)
        for (int k = 0; k < 3; k++)
            dv[k] = d[k];
    return d[0] + d[1] + d[2];
}

/* Task 2.23: the orbit normal of (2.50) in the absolute frame is
 * n = (sin Ω sin i, -cos Ω sin i, cos i); n1·n2 gives the formula. The
 * cosine is clipped to [-1, 1] against rounding. */
double tl_plane_angle(double raan1, double i1, double raan2, double i2)
{
    double c = cos(i1) * cos(i2) + sin(i1) * sin(i2) * cos(raan1 - raan2);
    return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

/* Task 2.19: the pericentre speed of the hyperbola sqrt(V_∞^2 + 2 mu/r)
 * (from (2.2), h = V_∞^2/2) less the circular speed (2.22). */
double tl_capture_dv(double r, double v_inf, double mu)
{
    if (!(r > 0 && mu > 0))
        return NAN;
    return sqrt(v_inf * v_inf + 2.0 * mu / r) - tl_v_circular(r, mu);
}

/* Task 2.19: dΔV/d(mu/r) = 1/sqrt(V_∞^2 + 2 mu/r) - 1/(2 sqrt(mu/r)) = 0
 * gives mu/r = V_∞^2/2. */
double tl_capture_best_radius(double v_inf, double mu)
{
    if (!(v_inf > 0 && mu > 0))
        return NAN;
    return 2.0 * mu / (v_inf * v_inf);
}
