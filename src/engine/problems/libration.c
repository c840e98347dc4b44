/* libration: the libration points of the Earth-Moon system, section 2.7
 * and task 2.26 (L1953-L1976), with the model of cr3bp_model.h.
 *
 *   (2.85) dU/dX = dU/dY = dU/dZ = 0 with U of (2.81) [corr: no Z^2]
 *   (2.84) C = V^2 + 2U, so C = 2U(L) at a point at rest
 *
 * Methods:
 *   - accurate: Newton on dU/dX(X, 0) = 0 for L1-L3 (analytic derivative),
 *     KINSOL on the 2-D system (2.85) for L4, L5 from the equilateral
 *     triangle of side d;
 *   - book: the relaxation x(k+1) = (1 - a) x(k) + a f(x(k)) of task
 *     2.26's hint for L1-L3 (the fixed-point forms in cr3bp_model.c), and
 *     the equilateral geometry for L4, L5 (0 iterations: (2.85) with
 *     Y != 0 gives equal distances (mu2 + mu3)^(1/3)/omega^(2/3)).
 * Both are always run; the chosen one gives the points, the other the
 * comparison (its iterations and the largest difference). A relaxation
 * that does not converge (a bad alpha) makes a book run fail with the
 * reason, and is reported as not converged by an accurate run.
 *
 * Points: L1 between the bodies near the Moon, L2 beyond the Moon, L3
 * beyond the Earth (Fig. 2.12, L1957-L1964); L4 at Y > 0 (leading the
 * Moon), L5 at Y < 0. The zero-velocity curves 2U = C_L1, C_L2, C_L3 in
 * the plane Z = 0 are traced by marching squares on a 301 x 301 grid over
 * |X|, |Y| <= 1.5 d, the segments joined into polylines, the polylines
 * separated by rows of NaN (gaps for the figures).
 *
 * The book's distances (L1961-L1964) |m2L1| = 58 000 km, |m2L2| = 65 000
 * km, |m3L3| = 380 000 km, |m3O| = 4 660 km are matched to the precision
 * printed (two significant digits) for L1, L2 and L3; the barycentre
 * offset from the task's data is d mu2/(mu2 + mu3) = 4 671 km, 11 km more
 * than the book (its 4 660 km matches mu2/mu3 = 0.01227 instead of the
 * task's 0.01230).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "constants.h"
#include "models/cr3bp_model.h"
#include "problem.h"

enum { P_MU_MOON, P_MU_EARTH, P_PERIOD, P_D, P_ALPHA, P_TOL, P_MAXIT, NP };

#define MAX_ITER 100000
#define GRID 301     /* contour grid points per side */
#define GRID_HALF 1.5 /* the grid spans |X|, |Y| <= 1.5 d */

static const tl_param_def params[NP] = {
    [P_MU_MOON] = {"mu_moon", "gravitational parameter of the Moon", "γm2", "m³/s²", 1.0,
                   TL_TASK226_MU_MOON, 0, 1e16, TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_MU_EARTH] = {"mu_earth", "gravitational parameter of the Earth", "γm3", "m³/s²", 1.0,
                    TL_MU_EARTH, 0, 1e17, TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_PERIOD] = {"period", "period of the frame's rotation, ω = 2π/T (the sidereal month)",
                  "T", "d", TL_DAY_S, TL_SIDEREAL_MONTH_DAYS, 1, 1000, TL_P_KEY, NULL,
                  "a period from a day up to 1000 days"},
    [P_D] = {"d", "distance between the Earth and the Moon", "|m2m3|", "km", 1e3,
             TL_EARTH_MOON_D / 1e3, 1e4, 1e7, TL_P_KEY, NULL},
    [P_ALPHA] = {"alpha", "relaxation coefficient of the book's iteration", "α", "", 1.0, 0.7,
                 0, 2, TL_P_MIN_OPEN | TL_P_MAX_OPEN, NULL,
                 "the book takes α in (0, 1); up to 2 is allowed to see the iteration "
                 "diverge"},
    [P_TOL] = {"tol", "tolerance on X of the iterations", "ε", "m", 1.0, 1e-6, 1e-6, 1e6,
               0, NULL, "below a micrometre the iterations meet the rounding of X (6e-8 m)"},
    [P_MAXIT] = {"max_iter", "iteration limit of each point", "k_max", "", 1.0, 1000, 1,
                 MAX_ITER, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
};

#define CJ(nm, lab) {nm, lab, "km²/s²", 1e6, TL_VAL_NUMBER}
#define POINT_OUTPUTS(n)                                                                   \
    TL_OUT_KM("l" #n "_x", "L" #n ": X"), TL_OUT_KM("l" #n "_y", "L" #n ": Y"),                          \
        TL_OUT_KM("l" #n "_rho_moon", "L" #n ": distance from the Moon |m2L" #n "|"),              \
        TL_OUT_KM("l" #n "_rho_earth", "L" #n ": distance from the Earth |m3L" #n "|"),            \
        CJ("l" #n "_c", "L" #n ": Jacobi constant C = 2U (2.84)"),                         \
        TL_OUT_PURE("l" #n "_iter", "L" #n ": iterations")
enum { PO_X, PO_Y, PO_RHO_MOON, PO_RHO_EARTH, PO_C, PO_ITER, NPO };
enum {
    O_POINTS = 0,
    O_BARY = NPO * TL_NLIB,
    O_EARTH_X,
    O_MOON_X,
    O_ZERO,
    O_OMEGA,
    O_KEPLER,
    O_RHO_TRI,
    O_ITER_OTHER,
    O_RELAX_OK,
    O_DIFF,
    O_RESID,
    NO
};
static const tl_output_def outputs[NO] = {
    POINT_OUTPUTS(1), POINT_OUTPUTS(2), POINT_OUTPUTS(3), POINT_OUTPUTS(4), POINT_OUTPUTS(5),
    [O_BARY] = TL_OUT_KM("bary_earth", "distance from the Earth to the barycentre |m3O|"),
    [O_EARTH_X] = TL_OUT_KM("earth_x", "the Earth: X3 = -d γm2/(γm2 + γm3)"),
    [O_MOON_X] = TL_OUT_KM("moon_x", "the Moon: X2 = d γm3/(γm2 + γm3)"),
    [O_ZERO] = TL_OUT_KM("bodies_y", "the bodies: Y"),
    [O_OMEGA] = {"omega", "angular rate of the frame ω", "rad/s", 1.0, TL_VAL_NUMBER},
    [O_KEPLER] = TL_OUT_PURE("kepler_ratio", "ω² d³/(γm2 + γm3) (1 for a Keplerian circle)"),
    [O_RHO_TRI] = TL_OUT_KM("rho_triangular", "side of the triangles of L4, L5 ((γm2 + γm3)/ω²)^(1/3)"),
    [O_ITER_OTHER] = TL_OUT_PURE("iter_other", "iterations of the other method, L1-L5 together"),
    [O_RELAX_OK] = {"relax_converged", "the book's relaxation converged", "", 1.0, TL_VAL_BOOL},
    [O_DIFF] = {"method_diff", "largest difference between the two methods", "m", 1.0,
                TL_VAL_NUMBER},
    [O_RESID] = {"residual", "largest residual acceleration |∂U/∂X|, |∂U/∂Y| at the points",
                 "m/s²", 1.0, TL_VAL_NUMBER},
};

static const tl_column point_cols[] = {
    {"point", "libration point L_i", "", 1.0},
    {"x", "X", "km", 1e3},
    {"y", "Y", "km", 1e3},
    {"rho_moon", "distance from the Moon", "km", 1e3},
    {"rho_earth", "distance from the Earth", "km", 1e3},
    {"c", "Jacobi constant C (2.84)", "km²/s²", 1e6},
    {"iter", "iterations", "", 1.0},
};
enum { K_PT, K_X, K_Y, K_RM, K_RE, K_C, K_IT, NKP };

static const tl_column curve_cols[] = {
    {"x", "X", "km", 1e3},
    {"y", "Y", "km", 1e3},
};

enum { S_POINTS, S_ZVC1, S_ZVC2, S_ZVC3, NS };
static const tl_series_def series_defs[NS] = {
    [S_POINTS] = {"points", "the libration points L1-L5", point_cols, NKP},
    [S_ZVC1] = {"zvc_l1", "zero-velocity curve 2U = C of L1", curve_cols, 2},
    [S_ZVC2] = {"zvc_l2", "zero-velocity curve 2U = C of L2", curve_cols, 2},
    [S_ZVC3] = {"zvc_l3", "zero-velocity curve 2U = C of L3", curve_cols, 2},
};

/* All five points by one method (TL_METHOD_ACCURATE or TL_METHOD_BOOK). */
static tl_status solve_all(const tl_cr3bp *m, const double *si, tl_method method,
                           tl_libration *pts, tl_error *err)
{
    long maxit = (long)si[P_MAXIT];
    for (int k = TL_L1; k <= TL_L3; k++) {
        tl_status st = method == TL_METHOD_BOOK
                           ? tl_cr3bp_collinear_relax(m, k, si[P_ALPHA], si[P_TOL], maxit,
                                                      &pts[k], err)
                           : tl_cr3bp_collinear_newton(m, k, si[P_TOL], maxit, &pts[k], err);
        if (st != TL_OK)
            return st;
    }
    for (int k = TL_L4; k <= TL_L5; k++) {
        if (method == TL_METHOD_BOOK) {
            tl_cr3bp_triangular(m, k, &pts[k]);
        } else {
            tl_status st = tl_cr3bp_triangular_newton(m, k, maxit, &pts[k], err);
            if (st != TL_OK)
                return st;
        }
    }
    return TL_OK;
}

static double point_c(const tl_cr3bp *m, const tl_libration *p)
{
    double y[6] = {p->x, p->y, 0, 0, 0, 0};
    return tl_cr3bp_jacobi(m, y); /* (2.84) with V = 0 */
}

static tl_status report_points(const tl_cr3bp *m, const tl_libration *pts, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_POINTS]);
    if (!s)
        return res->status;
    double resid = 0;
    for (int k = 0; k < TL_NLIB; k++) {
        double r[3] = {pts[k].x, pts[k].y, 0}, rm, re;
        tl_cr3bp_distances(m, r, &rm, &re);
        double row[NKP] = {k + 1, r[0], r[1], rm, re, point_c(m, &pts[k]),
                           (double)pts[k].iterations};
        for (int j = 0; j < NPO; j++)
            tl_result_set(res, (size_t)(O_POINTS + NPO * k + j), row[K_X + j]);
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
        resid = fmax(resid, pts[k].residual);
    }
    tl_result_set(res, O_RESID, resid);
    return TL_OK;
}

/* ---- zero-velocity curves by marching squares ---- */

typedef struct contour {
    int nx;            /* grid points per side */
    double x0, h;      /* grid: x0 + i h, the same for Y */
    double *v;         /* 2U - C at the grid points */
    int32_t (*seg)[2]; /* the two edges of each segment */
    int32_t (*at)[2];  /* the (up to) two segments at each edge, -1 none */
    uint8_t *used;
    int32_t nseg;
} contour;

#define NONE (-1)

static int32_t edge_h(const contour *c, int i, int j) { return j * (c->nx - 1) + i; }
static int32_t edge_v(const contour *c, int i, int j)
{
    return c->nx * (c->nx - 1) + j * c->nx + i;
}

static void link_segment(contour *c, int32_t ea, int32_t eb)
{
    int32_t s = c->nseg++;
    c->seg[s][0] = ea;
    c->seg[s][1] = eb;
    int32_t e[2] = {ea, eb};
    for (int k = 0; k < 2; k++)
        c->at[e[k]][c->at[e[k]][0] == NONE ? 0 : 1] = s;
}

/* The segments of cell (i, j): the edges where 2U - C changes sign, a
 * saddle cell resolved by the value at its centre. */
static void cell_segments(contour *c, int i, int j)
{
    int n = c->nx;
    double v0 = c->v[j * n + i], v1 = c->v[j * n + i + 1];
    double v2 = c->v[(j + 1) * n + i + 1], v3 = c->v[(j + 1) * n + i];
    int b0 = v0 < 0, b1 = v1 < 0, b2 = v2 < 0, b3 = v3 < 0;
    int32_t bottom = edge_h(c, i, j), top = edge_h(c, i, j + 1);
    int32_t left = edge_v(c, i, j), right = edge_v(c, i + 1, j);
    int32_t cut[4];
    int nc = 0;
    if (b0 != b1) cut[nc++] = bottom;
    if (b1 != b2) cut[nc++] = right;
    if (b2 != b3) cut[nc++] = top;
    if (b3 != b0) cut[nc++] = left;
    if (nc == 2) {
        link_segment(c, cut[0], cut[1]);
    } else if (nc == 4) {
        int centre = 0.25 * (v0 + v1 + v2 + v3) < 0;
        if (centre == b0) {
            link_segment(c, bottom, right);
            link_segment(c, top, left);
        } else {
            link_segment(c, left, bottom);
            link_segment(c, right, top);
        }
    }
}

/* The crossing point on edge e, by linear interpolation. */
static void edge_point(const contour *c, int32_t e, double *xy)
{
    int n = c->nx;
    int32_t nh = n * (n - 1);
    int i, j, i2, j2;
    if (e < nh) {
        j = e / (n - 1);
        i = e % (n - 1);
        i2 = i + 1;
        j2 = j;
    } else {
        j = (e - nh) / n;
        i = (e - nh) % n;
        i2 = i;
        j2 = j + 1;
    }
    double va = c->v[j * n + i], vb = c->v[j2 * n + i2];
    double t = va / (va - vb);
    xy[0] = c->x0 + c->h * (i + t * (i2 - i));
    xy[1] = c->x0 + c->h * (j + t * (j2 - j));
}

static int32_t next_segment(const contour *c, int32_t e, int32_t s)
{
    return c->at[e][0] == s ? c->at[e][1] : c->at[e][0];
}

static int32_t far_edge(const contour *c, int32_t s, int32_t e)
{
    return c->seg[s][0] == e ? c->seg[s][1] : c->seg[s][0];
}

static tl_status emit_point(const contour *c, int32_t e, tl_series *s)
{
    double xy[2];
    edge_point(c, e, xy);
    return tl_series_append(s, xy);
}

/* One polyline through segment s: back to its free end (or once round a
 * closed curve), then forward, ended by a NaN row. */
static tl_status trace(contour *c, int32_t s0, tl_series *s)
{
    int32_t cur = s0, e = c->seg[s0][0];
    for (int32_t k = 0; k < c->nseg; k++) {
        int32_t nx = next_segment(c, e, cur);
        if (nx == NONE || nx == s0)
            break;
        e = far_edge(c, nx, e);
        cur = nx;
    }
    /* cur's edge e is the start; walk forward */
    if (emit_point(c, e, s) != TL_OK)
        return TL_ENOMEM;
    for (int32_t k = 0; k <= c->nseg; k++) {
        c->used[cur] = 1;
        e = far_edge(c, cur, e);
        if (emit_point(c, e, s) != TL_OK)
            return TL_ENOMEM;
        int32_t nx = next_segment(c, e, cur);
        if (nx == NONE || c->used[nx])
            break;
        cur = nx;
    }
    double gap[2] = {NAN, NAN};
    return tl_series_append(s, gap);
}

static tl_status zero_velocity_curve(const tl_cr3bp *m, contour *c, double level,
                                     tl_series *s)
{
    int n = c->nx;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double r[3] = {c->x0 + c->h * i, c->x0 + c->h * j, 0};
            c->v[j * n + i] = 2.0 * tl_cr3bp_potential(m, r) - level; /* (2.84), V = 0 */
        }
    size_t nedges = 2 * (size_t)n * (size_t)(n - 1);
    for (size_t e = 0; e < nedges; e++)
        c->at[e][0] = c->at[e][1] = NONE;
    c->nseg = 0;
    for (int j = 0; j + 1 < n; j++)
        for (int i = 0; i + 1 < n; i++)
            cell_segments(c, i, j);
    for (int32_t k = 0; k < c->nseg; k++)
        c->used[k] = 0;
    for (int32_t k = 0; k < c->nseg; k++)
        if (!c->used[k] && trace(c, k, s) != TL_OK)
            return TL_ENOMEM;
    return TL_OK;
}

static tl_status curves(const tl_cr3bp *m, const tl_libration *pts, tl_result *res)
{
    contour c = {.nx = GRID, .x0 = -GRID_HALF * m->d, .h = 2.0 * GRID_HALF * m->d / (GRID - 1)};
    size_t n = GRID, nedges = 2 * n * (n - 1), ncells = (n - 1) * (n - 1);
    c.v = malloc(n * n * sizeof *c.v);
    c.at = malloc(nedges * sizeof *c.at);
    c.seg = malloc(2 * ncells * sizeof *c.seg);
    c.used = malloc(2 * ncells);
    tl_status st = c.v && c.at && c.seg && c.used ? TL_OK : TL_ENOMEM;
    for (int k = TL_L1; k <= TL_L3 && st == TL_OK; k++) {
        tl_series *s = tl_result_new_series(res, &series_defs[S_ZVC1 + k]);
        st = s ? zero_velocity_curve(m, &c, point_c(m, &pts[k]), s) : res->status;
    }
    free(c.v);
    free(c.at);
    free(c.seg);
    free(c.used);
    if (st == TL_ENOMEM)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return st;
}

static double max_diff(const tl_libration *a, const tl_libration *b)
{
    double d = 0;
    for (int k = 0; k < TL_NLIB; k++)
        d = fmax(d, hypot(a[k].x - b[k].x, a[k].y - b[k].y));
    return d;
}

static long total_iterations(const tl_libration *p)
{
    long n = 0;
    for (int k = 0; k < TL_NLIB; k++)
        n += p[k].iterations;
    return n;
}

static void report_model(const tl_cr3bp *m, tl_result *res)
{
    tl_libration tri;
    tl_cr3bp_triangular(m, TL_L4, &tri);
    double rm, re, r[3] = {tri.x, tri.y, 0};
    tl_cr3bp_distances(m, r, &rm, &re);
    tl_result_set(res, O_BARY, -m->x_earth);
    tl_result_set(res, O_EARTH_X, m->x_earth);
    tl_result_set(res, O_MOON_X, m->x_moon);
    tl_result_set(res, O_ZERO, 0.0);
    tl_result_set(res, O_OMEGA, m->omega);
    tl_result_set(res, O_KEPLER,
                  m->omega * m->omega * m->d * m->d * m->d / (m->mu_moon + m->mu_earth));
    tl_result_set(res, O_RHO_TRI, rm);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_cr3bp m;
    tl_cr3bp_init(&m, si[P_MU_MOON], si[P_MU_EARTH], TL_TWO_PI / si[P_PERIOD], si[P_D]);
    tl_method me = opts->method == TL_METHOD_BOOK ? TL_METHOD_BOOK : TL_METHOD_ACCURATE;
    tl_method other = me == TL_METHOD_BOOK ? TL_METHOD_ACCURATE : TL_METHOD_BOOK;
    res->method = me == TL_METHOD_BOOK
                      ? "book: relaxation x = (1 - α) x + α f(x) for L1-L3, the "
                        "equilateral geometry for L4, L5"
                      : "accurate: Newton on ∂U/∂X = 0 for L1-L3, KINSOL on (2.85) for L4, L5";
    tl_libration pts[TL_NLIB], cmp[TL_NLIB];
    tl_error err;
    tl_status st = solve_all(&m, si, me, pts, &err);
    if (st != TL_OK)
        return tl_result_fail_error(res, &err);
    tl_error err2;
    int other_ok = solve_all(&m, si, other, cmp, &err2) == TL_OK;
    report_model(&m, res);
    tl_result_set_bool(res, O_RELAX_OK, me == TL_METHOD_BOOK || other_ok);
    if (other_ok) {
        tl_result_set(res, O_ITER_OTHER, (double)total_iterations(cmp));
        tl_result_set(res, O_DIFF, max_diff(pts, cmp));
    }
    st = report_points(&m, pts, res);
    if (st != TL_OK)
        return st;
    return curves(&m, pts, res);
}

#define MARK(n) {"l" #n "_x", "L" #n, "l" #n "_y", NULL, NULL, 0}
static const tl_figure_def figures[] = {
    {.id = "points",
     .title = "Libration points and zero-velocity curves 2U = C",
     .kind = TL_FIG_ORBIT,
     .xlabel = "X",
     .ylabel = "Y",
     .ncurves = 3,
     .curves = {{"zvc_l1", "x", "y", "2U = C(L1)", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"zvc_l2", "x", "y", "2U = C(L2)", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"zvc_l3", "x", "y", "2U = C(L3)", 0, TL_CURVE_DASHED, NULL, NULL, NULL, NULL,
                 NULL, NULL}},
     .nmarks = 7,
     .marks = {{"earth_x", "Earth", "bodies_y", NULL, NULL, 0},
               {"moon_x", "Moon", "bodies_y", NULL, NULL, 0},
               MARK(1), MARK(2), MARK(3), MARK(4), MARK(5)}},
};

static const tl_preset presets[] = {
    {"2.26", "Libration points of the Earth-Moon system",
     "From (2.80), write a program computing the coordinates of the libration points of the "
     "Earth-Moon system with γm2 = 4.903·10¹² m³/s² for the Moon, γm3 = 3.986·10¹⁴ m³/s² for "
     "the Earth, ω = 2π/(3600·24·27.3217) rad/s and |m2m3| = 384 400 km; solve the equations "
     "x = f(x) by the iteration x(k+1) = (1 - α) x(k) + α f(x(k)) with α in (0, 1) chosen so "
     "that it converges.",
     "mu_moon=4.903e12 mu_earth=3.986e14 period=27.3217 d=384400 alpha=0.7", "book"},
};

static tl_status check(const double *si, tl_error *err)
{
    return tl_cr3bp_check(si[P_MU_MOON], si[P_MU_EARTH], si[P_PERIOD], si[P_D], err);
}

const tl_problem tl_problem_libration = {
    .id = "libration",
    .chapter = 2,
    .section = "2.7",
    .kind = "task",
    .title = "Libration points of the Earth-Moon system (task 2.26)",
    .title_ru = "Точки либрации системы Земля-Луна (задача 2.26)",
    .about = "The restricted circular three-body problem in the frame rotating with ω about the "
             "barycentre, the Earth at X3 = -d γm2/(γm2 + γm3), the Moon at X2 = d γm3/(γm2 + "
             "γm3): the five libration points from ∂U/∂X = ∂U/∂Y = 0 (2.85) with U of (2.81) "
             "(without the Z² of the print). L1 lies between the bodies, L2 beyond the Moon, "
             "L3 beyond the Earth, L4 (Y > 0) and L5 at the vertices of the triangles. "
             "Accurate: Newton for L1-L3, KINSOL for L4, L5; book: the relaxation x = (1 - α) "
             "x + α f(x) of the task's hint, solved for the distance to the nearer body, and "
             "the equilateral geometry for L4, L5. The distances from both bodies, the Jacobi "
             "constant C = 2U (2.84) of each point, the iteration counts of both methods, and "
             "the zero-velocity curves 2U = C of L1-L3. ω is the task's (2π over the sidereal "
             "month), not Kepler's: ω² d³ is 0.3 % less than γm2 + γm3, so L4 and L5 are "
             "384 748 km from both bodies, not d.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    TL_METHODS_STANDARD,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
