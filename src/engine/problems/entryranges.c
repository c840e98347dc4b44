/* entryranges: task 4.3 (L3116-L3118), the downrange and crossrange of the
 * atmospheric segment by the geometry of Fig. 4.4 (L3096-L3100).
 *
 * Given the geocentric radius vectors of the entry point r_вх and of the
 * end point r_k and the normal n to the initial plane of motion (the plane
 * of r_вх and V_вх, n along r_вх x V_вх): the end point K is projected on
 * the initial plane (r̄_k = r_k - (r_k·n)n); the downrange is the arc A'B'
 * on the surface, L = Δλ R_З with Δλ the angle from r_вх to r̄_k along the
 * motion, and the crossrange the arc K'B', L_бок = Δψ R_З with
 * sin Δψ = r_k·n/|r_k| (positive to the side of n, left of the motion).
 */
#include <math.h>

#include "constants.h"
#include "problem.h"
#include "vecmat.h"

enum { P_RIX, P_RIY, P_RIZ, P_RKX, P_RKY, P_RKZ, P_NX, P_NY, P_NZ, NP };

#define COORD(nm, lab, sym, def) \
    {nm, lab, sym, "km", 1e3, def, -1e6, 1e6, TL_P_KEY, NULL}
#define NORMAL(nm, lab, sym, def) {nm, lab, sym, "", 1.0, def, -1e3, 1e3, TL_P_KEY, NULL}

/* The defaults are the data of task 4.3 (L3116-L3118), which its preset
 * gives too (a task's data live in its preset; the defaults stay so that
 * a plain run is the book's case). */
static const tl_param_def params[NP] = {
    [P_RIX] = COORD("rin_x", "entry point r_e, x", "x_e", 1936),
    [P_RIY] = COORD("rin_y", "entry point r_e, y", "y_e", 3090),
    [P_RIZ] = COORD("rin_z", "entry point r_e, z", "z_e", 5349),
    [P_RKX] = COORD("rk_x", "end point r_k, x", "x_k", 0),
    [P_RKY] = COORD("rk_y", "end point r_k, y", "y_k", 3060),
    [P_RKZ] = COORD("rk_z", "end point r_k, z", "z_k", 5600),
    [P_NX] = NORMAL("n_x", "normal to the initial plane, x", "n_x", 0),
    [P_NY] = NORMAL("n_y", "normal to the initial plane, y", "n_y", -0.86602540378443865),
    [P_NZ] = NORMAL("n_z", "normal to the initial plane, z", "n_z", 0.5),
};

/* The declared outputs (the summary, in its order). */
enum { O_L, O_LC, O_DLAMBDA, O_DPSI, O_TOTAL, O_H_IN, O_H_K, O_OFF_IN, O_RBAR_X, O_RBAR_Y,
       O_RBAR_Z, NOUT };

static const tl_output_def outputs[NOUT] = {
    [O_L] = {"L", "downrange L = Δλ R_E", "km", 1e3, TL_VAL_NUMBER},
    [O_LC] = {"Lc", "crossrange L_c = Δψ R_E (+ to the side of n)", "km", 1e3, TL_VAL_NUMBER},
    [O_DLAMBDA] = {"dlambda", "downrange angle Δλ", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_DPSI] = {"dpsi", "crossrange angle Δψ", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_TOTAL] = {"total", "central angle between r_e and r_k", "deg", TL_DEG2RAD,
                 TL_VAL_NUMBER},
    [O_H_IN] = {"h_in", "entry altitude |r_e| - R_E", "km", 1e3, TL_VAL_NUMBER},
    [O_H_K] = {"h_k", "end altitude |r_k| - R_E", "km", 1e3, TL_VAL_NUMBER},
    [O_OFF_IN] = {"off_in", "angle of r_e out of the plane", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_RBAR_X] = {"rbar_x", "projection r̄_k, x", "km", 1e3, TL_VAL_NUMBER},
    [O_RBAR_Y] = {"rbar_y", "projection r̄_k, y", "km", 1e3, TL_VAL_NUMBER},
    [O_RBAR_Z] = {"rbar_z", "projection r̄_k, z", "km", 1e3, TL_VAL_NUMBER},
};

#define IN_PLANE_TOL 0.01 /* |r_вх·n|/|r_вх| allowed (0.57 deg) */

typedef struct geometry {
    double rin[3], rk[3], n[3];
} geometry;

static void geometry_from(const double *si, geometry *g)
{
    tl_vset(si[P_RIX], si[P_RIY], si[P_RIZ], g->rin);
    tl_vset(si[P_RKX], si[P_RKY], si[P_RKZ], g->rk);
    tl_vset(si[P_NX], si[P_NY], si[P_NZ], g->n);
}

static tl_status check(const double *si, tl_error *err)
{
    geometry g;
    double nh[3];
    geometry_from(si, &g);
    if (tl_vunit(g.n, nh) == 0.0)
        return tl_error_set(err, TL_EINVAL, "n = (0, 0, 0): the normal must not be zero");
    if (tl_vnorm(g.rin) == 0.0 || tl_vnorm(g.rk) == 0.0)
        return tl_error_set(err, TL_EINVAL, "r_%s = (0, 0, 0): a point must not be the centre",
                            tl_vnorm(g.rin) == 0.0 ? "in" : "k");
    double off = tl_vdot(g.rin, nh) / tl_vnorm(g.rin);
    if (fabs(off) > IN_PLANE_TOL)
        return tl_error_set(err, TL_EINVAL,
                            "r_in is not in the plane normal to n: r_in·n/|r_in| = %.6g is out "
                            "of range: allowed |r_in·n/|r_in|| <= %g",
                            off, IN_PLANE_TOL);
    if (fabs(tl_vdot(g.rk, nh)) / tl_vnorm(g.rk) > 1.0 - 1e-12)
        return tl_error_set(err, TL_EINVAL,
                            "r_k is along n: the end point has no projection on the plane");
    return TL_OK;
}

/* Fig. 4.4: the ranges as central angles, signed. */
typedef struct ranges {
    double dlam, dpsi, off_in, total, rbar_k[3];
} ranges;

static ranges compute(const geometry *g)
{
    ranges r;
    double nh[3], rin[3], cr[3];
    tl_vunit(g->n, nh);
    tl_vaxpy(g->rin, -tl_vdot(g->rin, nh), nh, rin);          /* r_вх in the plane */
    tl_vaxpy(g->rk, -tl_vdot(g->rk, nh), nh, r.rbar_k);       /* r̄_k: K projected */
    tl_vcross(rin, r.rbar_k, cr);
    r.dlam = atan2(tl_vdot(cr, nh), tl_vdot(rin, r.rbar_k));  /* arc A'B' */
    r.dpsi = asin(tl_vdot(g->rk, nh) / tl_vnorm(g->rk));      /* arc K'B' */
    r.off_in = asin(tl_vdot(g->rin, nh) / tl_vnorm(g->rin));
    tl_vcross(g->rin, g->rk, cr);
    r.total = atan2(tl_vnorm(cr), tl_vdot(g->rin, g->rk));    /* arc A'K' */
    return r;
}

static const tl_column xy_cols[] = {
    {"L", "downrange", "km", 1e3},
    {"Lc", "crossrange", "km", 1e3},
};

/* The declared series: two segments of the sketch of Fig. 4.4. */
enum { S_PLANE, S_OFFSET, NSERIES };
static const tl_series_def series[NSERIES] = {
    [S_PLANE] = {"plane", "trace of the initial plane A'B'", xy_cols, 2},
    [S_OFFSET] = {"offset", "lateral offset B'K'", xy_cols, 2},
};

static tl_status sketch(size_t which, double x0, double y0, double x1, double y1,
                        tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series[which]);
    double a[2] = {x0, y0}, b[2] = {x1, y1};
    if (!s || tl_series_append(s, a) != TL_OK ||
        tl_series_append(s, b) != TL_OK)
        return TL_ENOMEM;
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    geometry g;
    geometry_from(si, &g);
    ranges r = compute(&g);
    double R = TL_R_EARTH, L = r.dlam * R, Lc = r.dpsi * R;
    res->method = "geometry of Fig. 4.4: projection on the initial plane";
    tl_result_set(res, O_L, L);
    tl_result_set(res, O_LC, Lc);
    tl_result_set(res, O_DLAMBDA, r.dlam);
    tl_result_set(res, O_DPSI, r.dpsi);
    tl_result_set(res, O_TOTAL, r.total);
    tl_result_set(res, O_H_IN, tl_vnorm(g.rin) - R);
    tl_result_set(res, O_H_K, tl_vnorm(g.rk) - R);
    tl_result_set(res, O_OFF_IN, r.off_in);
    tl_result_set(res, O_RBAR_X, r.rbar_k[0]);
    tl_result_set(res, O_RBAR_Y, r.rbar_k[1]);
    tl_result_set(res, O_RBAR_Z, r.rbar_k[2]);
    if (sketch(S_PLANE, 0.0, 0.0, L, 0.0, res) != TL_OK ||
        sketch(S_OFFSET, L, 0.0, L, Lc, res) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "ranges",
     .title = "Downrange A'B' and crossrange B'K' on the surface (Fig. 4.4)",
     .kind = TL_FIG_LINE,
     .xlabel = "downrange",
     .ylabel = "crossrange",
     .ncurves = 2,
     .curves = {{"plane", "L", "Lc", "trace of the initial plane A'B'", 0},
                {"offset", "L", "Lc", "lateral offset B'K'", 0}},
     .nmarks = 2,
     .marks = {{NULL, "A' (entry)"}, {"L", "K' (end)", "Lc"}}},
};

static const tl_preset presets[] = {
    {.id = "4.3",
     .title = "Downrange and crossrange of the atmospheric segment",
     .statement = "In the geocentric frame the entry point r_e = (1936, 3090, 5349) km, the end "
                  "of the atmospheric segment r_k = (0, 3060, 5600) km and the normal to the "
                  "initial plane of motion n = (0, -√3/2, 1/2) are given. Find the downrange "
                  "and the crossrange of the segment (Fig. 4.4).",
     .values = "rin_x=1936 rin_y=3090 rin_z=5349 rk_x=0 rk_y=3060 rk_z=5600 n_x=0 "
               "n_y=-0.86602540378443865 n_z=0.5",
     .method = NULL},
};

const tl_problem tl_problem_entryranges = {
    .id = "entryranges",
    .chapter = 4,
    .section = "4.3",
    .kind = "task",
    .title = "Downrange and crossrange of the atmospheric segment (task 4.3)",
    .title_ru = "Продольная и боковая дальность на атмосферном участке (задача 4.3)",
    .about = "From the geocentric entry point r_e, the end point r_k and the normal n to the "
             "initial plane of motion (along r_e × V_e): the end point is projected on the "
             "plane, the downrange is the surface arc L = Δλ R_E from the entry point to the "
             "projection, and the crossrange the arc L_c = Δψ R_E from the projection to the "
             "end point (Fig. 4.4), positive to the side of n. The defaults are the data of "
             "task 4.3.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NOUT,
    .series = series,
    .nseries = NSERIES,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
