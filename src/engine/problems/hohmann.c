/* hohmann: the coplanar transfers of section 2.5 between circular orbits
 * (L1566-L1601) and the capture of task 2.19 (L1635).
 *
 *   (2.57) Hohmann ΔV_Σ, (2.58)-(2.59) its normalised cost Δu_Σ(r̄);
 *   the maximum of (2.59), found numerically (the root of d(2.59)/dr̄ = 0),
 *   and its limit √2 - 1 (L1584-L1586);
 *   (2.60) the bi-elliptic (three-impulse) cost Δu_Σ(r̄, r̄_a), and where it
 *   becomes cheaper than Hohmann: (a) with r̄_a -> ∞ above r̄ = 11.94,
 *   (b) with any r̄_a > r̄ above 15.58, (c) with the given r̄_a above the
 *   crossing of (2.59) and (2.60);
 *   the transfer times, half the period (2.47) of each half-ellipse (L1594);
 *   task 2.19: one braking impulse from the approach hyperbola onto a circle
 *   of radius r, ΔV(r) = sqrt(V∞² + 2μ/r) - sqrt(μ/r), least at r = 2μ/V∞².
 * The formulas are in src/engine/maneuvers.c.
 */
#include <math.h>

#include "conics.h"
#include "constants.h"
#include "maneuvers.h"
#include "problem.h"

enum {
    P_RN, P_RBAR, P_RBAR_A, P_SPAN, P_SPAN_END, P_NPTS, P_ASPAN, P_ASPAN_END, P_ANPTS,
    P_VINF, P_CSPAN, P_CSPAN_END, P_CNPTS, NP
};

#define MAX_POINTS 100000

static const tl_param_def params[NP] = {
    [P_RN] = {"r_n", "radius of the initial circular orbit", "r_i", "km", 1e3, 6571,
              TL_R_EARTH / 1e3, 1e7, TL_P_KEY, NULL,
              "the orbit cannot be below the Earth's surface (6371 km)"},
    [P_RBAR] = {"rbar", "final orbit r̄ = r_f/r_i (costs, times, the curve against r̄_a)",
                "r̄", "", 1.0, 20, 1, 1e4, TL_P_KEY, NULL,
                "(2.59) is written for raising the orbit, r_f >= r_i"},
    [P_RBAR_A] = {"rbar_a", "bi-elliptic apocentre r̄_a = r_a/r_i (the curve against r̄)",
                  "r̄_a", "", 1.0, 40, 1, 1e6, TL_P_KEY, NULL,
                  "the apocentre of the transfer is beyond the initial orbit"},
    [P_SPAN] = {"rbar_span", "the curves against r̄: swept r̄ from..to", "r̄", "", 1.0, 1,
                1, 1e4, 0, NULL, NULL, TL_PK_INTERVAL, NULL, 0},
    [P_SPAN_END] = {"rbar_span_end", "the curves against r̄: last swept r̄", "r̄", "", 1.0,
                    40, 1, 1e4, 0, NULL, NULL, TL_PK_INTERVAL_END, NULL, 0},
    [P_NPTS] = {"rbar_points", "the curves against r̄: number of points", "", "", 1.0, 157, 1,
                MAX_POINTS, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
    [P_ASPAN] = {"rbar_a_span", "the curve against r̄_a: swept r̄_a from..to", "r̄_a", "",
                 1.0, 20, 1, 1e6, 0, NULL, NULL, TL_PK_INTERVAL, NULL, 0},
    [P_ASPAN_END] = {"rbar_a_span_end", "the curve against r̄_a: last swept r̄_a", "r̄_a",
                     "", 1.0, 400, 1, 1e6, 0, NULL, NULL, TL_PK_INTERVAL_END, NULL, 0},
    [P_ANPTS] = {"rbar_a_points", "the curve against r̄_a: number of points", "", "", 1.0,
                 381, 1, MAX_POINTS, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
    [P_VINF] = {"v_inf", "hyperbolic excess speed of the approach (task 2.19)", "V∞", "km/s",
                1e3, 3, 0, 30, TL_P_MIN_OPEN | TL_P_KEY, NULL,
                "a hyperbola has V∞ > 0"},
    [P_CSPAN] = {"r_cap_span", "the capture curve: orbit radius from..to", "r", "km", 1e3,
                 6571, TL_R_EARTH / 1e3, 1e7, 0, NULL,
                 "the orbit cannot be below the Earth's surface (6371 km)", TL_PK_INTERVAL,
                 NULL, 0},
    [P_CSPAN_END] = {"r_cap_span_end", "the capture curve: last orbit radius", "r", "km",
                     1e3, 300000, TL_R_EARTH / 1e3, 1e7, 0, NULL, NULL, TL_PK_INTERVAL_END,
                     NULL, 0},
    [P_CNPTS] = {"r_cap_points", "the capture curve: number of points", "", "", 1.0, 300, 1,
                 MAX_POINTS, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
};

static const tl_column rbar_cols[] = {
    {"rbar", "relative radius r̄ = r_f/r_i", "", 1.0},
    {"du_h", "Hohmann Δu_Σ (2.59)", "", 1.0},
    {"du_be", "bi-elliptic Δu_Σ (2.60), given r̄_a", "", 1.0},
    {"du_inf", "bi-elliptic, r̄_a → ∞", "", 1.0},
    {"t_h", "Hohmann transfer time", "h", TL_HOUR_S},
    {"t_be", "bi-elliptic transfer time", "h", TL_HOUR_S},
};
enum { K_RBAR, K_DU_H, K_DU_BE, K_DU_INF, K_T_H, K_T_BE, KNC };

static const tl_column rbar_a_cols[] = {
    {"rbar_a", "relative apocentre r̄_a = r_a/r_i", "", 1.0},
    {"du_be", "bi-elliptic Δu_Σ (2.60)", "", 1.0},
    {"du_h", "Hohmann Δu_Σ (2.59) at the given r̄", "", 1.0},
    {"du_inf", "bi-elliptic, r̄_a → ∞", "", 1.0},
    {"t_be", "bi-elliptic transfer time", "h", TL_HOUR_S},
};
enum { A_RBAR_A, A_DU_BE, A_DU_H, A_DU_INF, A_T_BE, ANC };

static const tl_column capture_cols[] = {
    {"r", "orbit radius r", "km", 1e3},
    {"h", "orbit altitude h", "km", 1e3},
    {"dv", "capture impulse ΔV", "m/s", 1.0},
};
enum { C_R, C_H, C_DV, CNC };

enum { S_RBAR, S_RBAR_A, S_CAPTURE, NS };
static const tl_series_def series_defs[NS] = {
    [S_RBAR] = {"costs", "Hohmann and bi-elliptic costs against r̄", rbar_cols, KNC},
    [S_RBAR_A] = {"bielliptic", "bi-elliptic cost against r̄_a at the given r̄", rbar_a_cols,
                  ANC},
    [S_CAPTURE] = {"capture", "capture impulse against the orbit radius (task 2.19)",
                   capture_cols, CNC},
};

enum {
    O_RK, O_DU_H, O_DV1_H, O_DV2_H, O_DV_H, O_T_H,
    O_DU_BE, O_DV1_BE, O_DV2_BE, O_DV3_BE, O_DV_BE, O_T_BE, O_DU_INF, O_BE_CHEAPER,
    O_RBAR_MAX, O_DU_MAX, O_DU_LIMIT, O_RBAR_INF, O_DU_AT_INF, O_RBAR_ANY, O_RBAR_CROSS,
    O_DU_CROSS, O_CROSS_NOTE,
    O_R_CAP, O_H_CAP, O_DV_CAP, O_DV_CAP_RN, O_CAP_ABOVE, NO
};
static const tl_output_def outputs[NO] = {
    [O_RK] = TL_OUT("r_k", "radius of the final orbit r_f = r̄ r_i", "km", 1e3),
    [O_DU_H] = TL_OUT("du_hohmann", "Hohmann Δu_Σ at r̄ (2.59)", "", 1.0),
    [O_DV1_H] = TL_OUT("dv1_hohmann", "Hohmann first impulse ΔV1 (2.55)", "m/s", 1.0),
    [O_DV2_H] = TL_OUT("dv2_hohmann", "Hohmann second impulse ΔV2 (2.56)", "m/s", 1.0),
    [O_DV_H] = TL_OUT("dv_hohmann", "Hohmann ΔV_Σ (2.57)", "m/s", 1.0),
    [O_T_H] = TL_OUT("t_hohmann", "Hohmann transfer time, half a period (2.47)", "h", TL_HOUR_S),
    [O_DU_BE] = TL_OUT("du_bielliptic", "bi-elliptic Δu_Σ at r̄, r̄_a (2.60)", "", 1.0),
    [O_DV1_BE] = TL_OUT("dv1_bielliptic", "bi-elliptic first impulse, at r_i", "m/s", 1.0),
    [O_DV2_BE] = TL_OUT("dv2_bielliptic", "bi-elliptic second impulse, at r_a", "m/s", 1.0),
    [O_DV3_BE] = TL_OUT("dv3_bielliptic", "bi-elliptic third impulse, at r_f", "m/s", 1.0),
    [O_DV_BE] = TL_OUT("dv_bielliptic", "bi-elliptic ΔV_Σ", "m/s", 1.0),
    [O_T_BE] = TL_OUT("t_bielliptic", "bi-elliptic transfer time, two half-periods (2.47)", "h",
                   TL_HOUR_S),
    [O_DU_INF] = TL_OUT("du_biparabolic", "bi-elliptic Δu_Σ at r̄ as r̄_a → ∞", "", 1.0),
    [O_BE_CHEAPER] = {"bielliptic_cheaper", "the bi-elliptic transfer is cheaper at r̄, r̄_a",
                      "", 1.0, TL_VAL_BOOL},
    [O_RBAR_MAX] = TL_OUT("rbar_max", "maximum of (2.59): r̄", "", 1.0),
    [O_DU_MAX] = TL_OUT("du_max", "maximum of (2.59): Δu_Σ", "", 1.0),
    [O_DU_LIMIT] = TL_OUT("du_limit", "limit of (2.59)", "", 1.0),
    [O_RBAR_INF] = TL_OUT("rbar_biparabolic", "bi-elliptic with r̄_a → ∞ is cheaper above r̄",
                       "", 1.0),
    [O_DU_AT_INF] = TL_OUT("du_at_biparabolic", "Δu_Σ there", "", 1.0),
    [O_RBAR_ANY] = TL_OUT("rbar_any", "every bi-elliptic r̄_a > r̄ is cheaper above r̄", "", 1.0),
    [O_RBAR_CROSS] = TL_OUT("rbar_cross", "bi-elliptic with the given r̄_a is cheaper above r̄",
                         "", 1.0),
    [O_DU_CROSS] = TL_OUT("du_cross", "Δu_Σ at the crossing", "", 1.0),
    [O_CROSS_NOTE] = {"cross_note", "crossing of (2.59) and (2.60)", "", 1.0, TL_VAL_TEXT},
    [O_R_CAP] = TL_OUT("r_capture", "task 2.19: best capture radius r = 2μ/V∞²", "km", 1e3),
    [O_H_CAP] = TL_OUT("h_capture", "task 2.19: its altitude", "km", 1e3),
    [O_DV_CAP] = TL_OUT("dv_capture", "task 2.19: least capture impulse ΔV = V∞/√2", "m/s", 1.0),
    [O_DV_CAP_RN] = TL_OUT("dv_capture_rn", "capture impulse onto the orbit r_i", "m/s", 1.0),
    [O_CAP_ABOVE] = {"capture_above_surface", "task 2.19: the best orbit is above the surface",
                     "", 1.0, TL_VAL_BOOL},
};

/* The r̄ = 11.94 and 15.58 thresholds and the maximum of (2.59). */
static tl_status set_thresholds(const double *si, tl_result *res)
{
    double r_max, du_max, r_inf, r_any, r_cross;
    if (tl_hohmann_du_max(&r_max, &du_max) != TL_OK || tl_bielliptic_inf_threshold(&r_inf) != TL_OK
        || tl_bielliptic_any_threshold(&r_any) != TL_OK)
        return tl_result_fail(res, TL_ENOCONV, "the bracketed roots of (2.59)-(2.60) did not "
                                               "close");
    tl_result_set(res, O_RBAR_MAX, r_max);
    tl_result_set(res, O_DU_MAX, du_max);
    tl_result_set(res, O_DU_LIMIT, tl_hohmann_du_limit());
    tl_result_set(res, O_RBAR_INF, r_inf);
    tl_result_set(res, O_DU_AT_INF, tl_hohmann_du(r_inf));
    tl_result_set(res, O_RBAR_ANY, r_any);
    tl_status st = tl_bielliptic_crossing(si[P_RBAR_A], &r_cross);
    if (st == TL_OK) {
        tl_result_set(res, O_RBAR_CROSS, r_cross);
        tl_result_set(res, O_DU_CROSS, tl_hohmann_du(r_cross));
        tl_result_set_text(res, O_CROSS_NOTE,
                           TL_N_("the curves cross: above r̄ the bi-elliptic is cheaper"));
    } else if (st == TL_EINFEASIBLE) {
        tl_result_set_text(res, O_CROSS_NOTE,
                           TL_N_("no crossing below r̄_a: Hohmann is cheaper (r̄_a < 15.58)"));
    } else {
        return tl_result_fail(res, TL_ENOCONV, "the crossing of (2.59) and (2.60) did not "
                                               "close");
    }
    return TL_OK;
}

/* (2.57), (2.60) and the times at the given r̄ and r̄_a. */
static void set_transfers(const double *si, tl_result *res)
{
    double rn = si[P_RN], rk = si[P_RBAR] * rn, ra = si[P_RBAR_A] * rn, d1, d2, dv[3];
    tl_result_set(res, O_RK, rk);
    double du_h = tl_hohmann_du(si[P_RBAR]), du_be = tl_bielliptic_du(si[P_RBAR], si[P_RBAR_A]);
    tl_result_set(res, O_DU_H, du_h);
    tl_result_set(res, O_DV_H, tl_hohmann_dv(rn, rk, TL_MU_EARTH, &d1, &d2));
    tl_result_set(res, O_DV1_H, d1);
    tl_result_set(res, O_DV2_H, d2);
    tl_result_set(res, O_T_H, tl_hohmann_time(rn, rk, TL_MU_EARTH));
    tl_result_set(res, O_DU_BE, du_be);
    tl_result_set(res, O_DV_BE, tl_bielliptic_dv(rn, rk, ra, TL_MU_EARTH, dv));
    tl_result_set(res, O_DV1_BE, dv[0]);
    tl_result_set(res, O_DV2_BE, dv[1]);
    tl_result_set(res, O_DV3_BE, dv[2]);
    tl_result_set(res, O_T_BE, tl_bielliptic_time(rn, rk, ra, TL_MU_EARTH));
    tl_result_set(res, O_DU_INF, tl_bielliptic_du_inf(si[P_RBAR]));
    tl_result_set_bool(res, O_BE_CHEAPER, du_be < du_h);
}

/* Task 2.19 at V∞: the best radius, its height and impulse. */
static void set_capture(const double *si, tl_result *res)
{
    double r = tl_capture_best_radius(si[P_VINF], TL_MU_EARTH);
    tl_result_set(res, O_R_CAP, r);
    tl_result_set(res, O_H_CAP, r - TL_R_EARTH);
    tl_result_set(res, O_DV_CAP, tl_capture_dv(r, si[P_VINF], TL_MU_EARTH));
    tl_result_set(res, O_DV_CAP_RN, tl_capture_dv(si[P_RN], si[P_VINF], TL_MU_EARTH));
    tl_result_set_bool(res, O_CAP_ABOVE, r > TL_R_EARTH);
}

static tl_status append(tl_series *s, const double *row, tl_result *res)
{
    if (tl_series_append(s, row) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

/* The costs against r̄; (2.60) is a gap where r̄ > r̄_a. */
static tl_status sweep_rbar(const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_RBAR]);
    if (!s)
        return res->status;
    long n = (long)si[P_NPTS];
    double rn = si[P_RN], ra = si[P_RBAR_A] * rn;
    for (long j = 0; j < n; j++) {
        double x = tl_interval_point(si[P_SPAN], si[P_SPAN_END], j, n);
        double t_be = x <= si[P_RBAR_A] ? tl_bielliptic_time(rn, x * rn, ra, TL_MU_EARTH) : NAN;
        double row[KNC] = {x, tl_hohmann_du(x), tl_bielliptic_du(x, si[P_RBAR_A]),
                           tl_bielliptic_du_inf(x), tl_hohmann_time(rn, x * rn, TL_MU_EARTH),
                           t_be};
        if (append(s, row, res) != TL_OK)
            return res->status;
    }
    return TL_OK;
}

/* (2.60) against r̄_a at the given r̄; a gap where r̄_a < r̄. */
static tl_status sweep_rbar_a(const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_RBAR_A]);
    if (!s)
        return res->status;
    long n = (long)si[P_ANPTS];
    double rn = si[P_RN], rbar = si[P_RBAR];
    for (long j = 0; j < n; j++) {
        double a = tl_interval_point(si[P_ASPAN], si[P_ASPAN_END], j, n);
        double t = a >= rbar ? tl_bielliptic_time(rn, rbar * rn, a * rn, TL_MU_EARTH) : NAN;
        double row[ANC] = {a, tl_bielliptic_du(rbar, a), tl_hohmann_du(rbar),
                           tl_bielliptic_du_inf(rbar), t};
        if (append(s, row, res) != TL_OK)
            return res->status;
    }
    return TL_OK;
}

/* Task 2.19: ΔV(r) over the swept radii. */
static tl_status sweep_capture(const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_CAPTURE]);
    if (!s)
        return res->status;
    long n = (long)si[P_CNPTS];
    for (long j = 0; j < n; j++) {
        double r = tl_interval_point(si[P_CSPAN], si[P_CSPAN_END], j, n);
        double row[CNC] = {r, r - TL_R_EARTH, tl_capture_dv(r, si[P_VINF], TL_MU_EARTH)};
        if (append(s, row, res) != TL_OK)
            return res->status;
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    res->method = "closed forms (2.57)-(2.60), bracketed roots";
    if (set_thresholds(si, res) != TL_OK)
        return res->status;
    set_transfers(si, res);
    set_capture(si, res);
    if (sweep_rbar(si, res) != TL_OK || sweep_rbar_a(si, res) != TL_OK)
        return res->status;
    return sweep_capture(si, res);
}

static tl_status check(const double *si, tl_error *err)
{
    if (si[P_RBAR_A] < si[P_RBAR])
        return tl_error_set(err, TL_EINVAL,
                            "rbar_a = %g: the apocentre of the bi-elliptic transfer must not be "
                            "inside the final orbit, r̄_a >= r̄ = %g",
                            si[P_RBAR_A], si[P_RBAR]);
    return TL_OK;
}

#define NOX NULL, NULL, NULL, NULL, NULL, NULL
static const tl_figure_def figures[] = {
    {.id = "costs",
     .title = "Hohmann and bi-elliptic transfers: the cost Δu_Σ against r̄",
     .kind = TL_FIG_LINE,
     .xlabel = "relative radius of the final orbit r̄ = r_f/r_i",
     .ylabel = "normalised cost Δu_Σ = ΔV_Σ/V_c(r_i)",
     .ncurves = 3,
     .curves = {{"costs", "rbar", "du_h", "Hohmann (2.59)", 0, TL_CURVE_AUTO, NOX},
                {"costs", "rbar", "du_be", "bi-elliptic (2.60), given r̄_a", 0, TL_CURVE_AUTO,
                 NOX},
                {"costs", "rbar", "du_inf", "bi-elliptic, r̄_a → ∞", 0, TL_CURVE_DASHED, NOX}},
     .nmarks = 3,
     .marks = {{"rbar_max", "maximum of (2.59)", "du_max", NULL, NULL, 0},
               {"rbar_cross", "given r̄_a: cheaper to the right", NULL, NULL, NULL,
                0},
               {"rbar_biparabolic", "r̄_a → ∞: cheaper to the right", NULL, NULL,
                NULL, 0}},
     .threshold = "du_limit"},
    {.id = "bielliptic",
     .title = "Bi-elliptic transfer: the cost Δu_Σ (2.60) against r̄_a",
     .kind = TL_FIG_LINE,
     .xlabel = "relative apocentre of the transfer r̄_a = r_a/r_i",
     .ylabel = "normalised cost Δu_Σ = ΔV_Σ/V_c(r_i)",
     .ncurves = 3,
     .curves = {{"bielliptic", "rbar_a", "du_be", "bi-elliptic (2.60)", 0, TL_CURVE_AUTO, NOX},
                {"bielliptic", "rbar_a", "du_h", "Hohmann (2.59)", 0, TL_CURVE_AUTO, NOX},
                {"bielliptic", "rbar_a", "du_inf", "bi-elliptic, r̄_a → ∞", 0,
                 TL_CURVE_DASHED, NOX}}},
    {.id = "capture",
     .title = "Single-impulse capture from a hyperbola onto a circular orbit (task 2.19)",
     .kind = TL_FIG_LINE,
     .xlabel = "radius of the circular orbit r",
     .ylabel = "capture impulse ΔV",
     .ncurves = 1,
     .curves = {{"capture", "r", "dv", "ΔV = √(V∞² + 2μ/r) - √(μ/r)", 0, TL_CURVE_AUTO,
                 NOX}},
     .nmarks = 1,
     .marks = {{"r_capture", "best radius r = 2μ/V∞²", "dv_capture", NULL, NULL, 0}}},
};

/* Task 2.19 prints no V∞: 3 km/s is taken (a typical return from the
 * Moon's distance or a slow interplanetary arrival). */
static const tl_preset presets[] = {
    {"2.19", "Single-impulse capture onto a circular orbit",
     "A spacecraft approaches the Earth with the hyperbolic excess speed V∞ and is put onto a "
     "circular orbit by one braking impulse at the pericentre. Find the orbit altitude with the "
     "least impulse. The book gives no V∞: 3 km/s is taken here. Answer: r = 2μ/V∞², "
     "ΔV = V∞/√2.",
     "v_inf=3", NULL},
};

const tl_problem tl_problem_hohmann = {
    .id = "hohmann",
    .chapter = 2,
    .section = "2.5",
    .kind = "task",
    .title = "Hohmann and bi-elliptic transfers; capture from a hyperbola (task 2.19)",
    .title_ru = "Компланарные маневры КА: гоманновский и трехимпульсный переходы (задача 2.19)",
    .about = "Hohmann transfer between circular orbits: the impulses (2.55)-(2.57) and the "
             "normalised cost Δu_Σ(r̄) (2.58)-(2.59), its maximum (the root of d(2.59)/dr̄ = 0) "
             "and its limit √2 - 1; the bi-elliptic transfer (2.60) through the apocentre "
             "r̄_a, and where it becomes cheaper: with r̄_a → ∞ above r̄ = 11.94, with any "
             "r̄_a > r̄ above 15.58, with the given r̄_a above the crossing of (2.59) and "
             "(2.60); transfer times as half-periods (2.47). Task 2.19: the braking impulse "
             "from a hyperbola with V∞ onto a circle of radius r, ΔV = sqrt(V∞² + 2μ/r) - "
             "sqrt(μ/r), least at r = 2μ/V∞².",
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
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
