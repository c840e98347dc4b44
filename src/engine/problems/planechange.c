/* planechange: the spatial (non-coplanar) manoeuvres of section 2.6
 * (L1759-L1819), tasks 2.21-2.25.
 *
 *   two impulses between circular orbits r_н -> r_к on the line of nodes,
 *   along the Hohmann half-ellipse, the plane change Δi split as Δi1 at the
 *   first impulse and Δi - Δi1 at the second: the impulses (L1781) and the
 *   normalised cost (2.64); the best split from (2.65), found as the
 *   bracketed root of the analytic derivative after a scan (tasks 2.24-2.25);
 *   the two ends, all the change at the 1st (Δi1 = Δi) or at the 2nd
 *   (Δi1 = 0) impulse (task 2.21);
 *   the transfer time, half the period (2.47) of the half-ellipse,
 *   independent of Δi1 (L1799);
 *   three impulses with the whole change at the apocentre r_a (L1801-L1803,
 *   task 2.22);
 *   the angle between two orbit planes from (Ω1, i1), (Ω2, i2) by n1·n2
 *   with (2.50) (task 2.23), which may also be the Δi of the manoeuvre.
 * The formulas are in src/engine/maneuvers.c.
 */
#include <math.h>

#include "conics.h"
#include "constants.h"
#include "maneuvers.h"
#include "problem.h"

enum {
    P_RN, P_RK, P_DI_FROM, P_DI, P_DI1, P_RA, P_RAAN1, P_I1, P_RAAN2, P_I2, P_NPTS, NP
};

#define MAX_POINTS 100000
#define DI_GIVEN 0
#define DI_PLANES 1

static const tl_choice di_from_options[] = {
    {"given", "given Δi", DI_GIVEN},
    {"planes", "the angle between the planes (Ω1, i1), (Ω2, i2) (task 2.23)", DI_PLANES},
};

#define RADIUS_WHY "the orbit cannot be below the Earth's surface (6371 km)"
#define ANGLE_WHY "the angle between two planes is at most 180°"

static const tl_param_def params[NP] = {
    [P_RN] = {"r_n", "radius of the initial circular orbit", "r_i", "km", 1e3, 6971,
              TL_R_EARTH / 1e3, 1e7, TL_P_KEY, NULL, RADIUS_WHY},
    [P_RK] = {"r_k", "radius of the final circular orbit", "r_f", "km", 1e3, 42164,
              TL_R_EARTH / 1e3, 1e7, TL_P_KEY, NULL, RADIUS_WHY},
    [P_DI_FROM] = {"di_from", "the plane change Δi is", "", "", 1.0, DI_GIVEN, 0, 1, 0, NULL,
                   NULL, TL_PK_CHOICE, di_from_options, 2},
    [P_DI] = {"di", "plane change, the angle between the orbits", "Δi", "deg", TL_DEG2RAD, 51.7,
              0, 180, TL_P_KEY, NULL, ANGLE_WHY},
    [P_DI1] = {"di1", "part of the plane change at the first impulse", "Δi1", "deg",
               TL_DEG2RAD, 0, 0, 180, TL_P_KEY, NULL, ANGLE_WHY},
    [P_RA] = {"r_a", "apocentre of the three-impulse transfer (task 2.22)", "r_a", "km", 1e3,
              150000, TL_R_EARTH / 1e3, 1e8, TL_P_KEY, NULL, RADIUS_WHY},
    [P_RAAN1] = {"raan1", "first plane: longitude of the ascending node", "Ω1", "deg",
                 TL_DEG2RAD, 0, 0, 360, 0, NULL, NULL},
    [P_I1] = {"i1", "first plane: inclination", "i1", "deg", TL_DEG2RAD, 51.7, 0, 180, 0, NULL,
              NULL},
    [P_RAAN2] = {"raan2", "second plane: longitude of the ascending node", "Ω2", "deg",
                 TL_DEG2RAD, 0, 0, 360, 0, NULL, NULL},
    [P_I2] = {"i2", "second plane: inclination", "i2", "deg", TL_DEG2RAD, 0, 0, 180, 0, NULL,
              NULL},
    [P_NPTS] = {"di1_points", "the curve against Δi1 over [0, Δi]: number of points", "", "",
                1.0, 181, 1, MAX_POINTS, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
};

static const tl_column split_cols[] = {
    {"di1", "plane change at the first impulse Δi1", "deg", TL_DEG2RAD},
    {"du", "normalised cost Δu_Σ (2.64)", "", 1.0},
    {"du1", "first impulse ΔV1/V_c(r_i)", "", 1.0},
    {"du2", "second impulse ΔV2/V_c(r_i)", "", 1.0},
    {"dv", "total impulse ΔV_Σ", "m/s", 1.0},
};
enum { K_DI1, K_DU, K_DU1, K_DU2, K_DV, KNC };

enum { S_SPLIT, NS };
static const tl_series_def series_defs[NS] = {
    [S_SPLIT] = {"split", "the cost against the split Δi1 of the plane change", split_cols, KNC},
};

enum {
    O_PLANE_ANGLE, O_DI, O_RBAR, O_DI1, O_DU, O_DU1, O_DU2, O_DV1, O_DV2, O_DV,
    O_DI1_OPT, O_DU_OPT, O_DV1_OPT, O_DV2_OPT, O_DV_OPT, O_OPT_INTERIOR, O_OPT_ITER,
    O_DI1_END2, O_DU_END2, O_DV_END2, O_DU_END1, O_DV_END1, O_DV_COPLANAR, O_T,
    O_DV3_1, O_DV3_2, O_DV3_3, O_DV3, O_DU3, O_T3, O_DV3_SAVING, O_THREE_CHEAPER, NO
};
static const tl_output_def outputs[NO] = {
    [O_PLANE_ANGLE] = TL_OUT("plane_angle", "task 2.23: angle between the planes (Ω1, i1), (Ω2, i2)",
                          "deg", TL_DEG2RAD),
    [O_DI] = TL_OUT("di", "plane change Δi", "deg", TL_DEG2RAD),
    [O_RBAR] = TL_OUT("rbar", "relative radius r̄ = r_f/r_i", "", 1.0),
    [O_DI1] = TL_OUT("di1", "given split: Δi1", "deg", TL_DEG2RAD),
    [O_DU] = TL_OUT("du", "given split: Δu_Σ (2.64)", "", 1.0),
    [O_DU1] = TL_OUT("du1", "given split: ΔV1/V_c(r_i)", "", 1.0),
    [O_DU2] = TL_OUT("du2", "given split: ΔV2/V_c(r_i)", "", 1.0),
    [O_DV1] = TL_OUT("dv1", "given split: first impulse ΔV1", "m/s", 1.0),
    [O_DV2] = TL_OUT("dv2", "given split: second impulse ΔV2", "m/s", 1.0),
    [O_DV] = TL_OUT("dv", "given split: ΔV_Σ", "m/s", 1.0),
    [O_DI1_OPT] = TL_OUT("di1_opt", "best split from (2.65): Δi1", "deg", TL_DEG2RAD),
    [O_DU_OPT] = TL_OUT("du_opt", "best split: Δu_Σ", "", 1.0),
    [O_DV1_OPT] = TL_OUT("dv1_opt", "best split: ΔV1", "m/s", 1.0),
    [O_DV2_OPT] = TL_OUT("dv2_opt", "best split: ΔV2", "m/s", 1.0),
    [O_DV_OPT] = TL_OUT("dv_opt", "best split: ΔV_Σ", "m/s", 1.0),
    [O_OPT_INTERIOR] = {"opt_interior", "(2.65) holds at the best split (not an end)", "", 1.0,
                        TL_VAL_BOOL},
    [O_OPT_ITER] = TL_OUT("opt_iterations", "iterations of the root of (2.65)", "", 1.0),
    [O_DI1_END2] = TL_OUT("di1_all_second", "all at the 2nd impulse: Δi1", "deg", TL_DEG2RAD),
    [O_DU_END2] = TL_OUT("du_all_second", "all at the 2nd impulse (Δi1 = 0): Δu_Σ", "", 1.0),
    [O_DV_END2] = TL_OUT("dv_all_second", "all at the 2nd impulse: ΔV_Σ", "m/s", 1.0),
    [O_DU_END1] = TL_OUT("du_all_first", "all at the 1st impulse (Δi1 = Δi): Δu_Σ", "", 1.0),
    [O_DV_END1] = TL_OUT("dv_all_first", "all at the 1st impulse: ΔV_Σ", "m/s", 1.0),
    [O_DV_COPLANAR] = TL_OUT("dv_coplanar", "without the plane change, Hohmann (2.57)", "m/s", 1.0),
    [O_T] = TL_OUT("t_transfer", "two-impulse transfer time, half a period (2.47)", "h",
                TL_HOUR_S),
    [O_DV3_1] = TL_OUT("dv3_1", "three impulses (task 2.22): ΔV1 at r_i", "m/s", 1.0),
    [O_DV3_2] = TL_OUT("dv3_2", "three impulses: ΔV2 at r_a with the plane change", "m/s", 1.0),
    [O_DV3_3] = TL_OUT("dv3_3", "three impulses: ΔV3 at r_f", "m/s", 1.0),
    [O_DV3] = TL_OUT("dv3", "three impulses: ΔV_Σ", "m/s", 1.0),
    [O_DU3] = TL_OUT("du3", "three impulses via r_a, Δu_Σ", "", 1.0),
    [O_T3] = TL_OUT("t3", "three impulses: transfer time, two half-periods (2.47)", "h",
                 TL_HOUR_S),
    [O_DV3_SAVING] = TL_OUT("dv3_saving", "three impulses save against the best split", "m/s",
                         1.0),
    [O_THREE_CHEAPER] = {"three_cheaper", "three impulses are cheaper than the best split", "",
                         1.0, TL_VAL_BOOL},
};

/* The plane change of the manoeuvre: given, or that between the planes. */
static double plane_change(const double *si)
{
    if ((int)si[P_DI_FROM] == DI_PLANES)
        return tl_plane_angle(si[P_RAAN1], si[P_I1], si[P_RAAN2], si[P_I2]);
    return si[P_DI];
}

/* (2.64), L1781 at the given split and at the two ends. */
static void set_split(const double *si, double di, tl_result *res)
{
    double rn = si[P_RN], rk = si[P_RK], rbar = rk / rn, u1, u2, d1, d2;
    tl_result_set(res, O_DI1, si[P_DI1]);
    tl_result_set(res, O_DU, tl_noncoplanar_du(rbar, di, si[P_DI1], &u1, &u2));
    tl_result_set(res, O_DU1, u1);
    tl_result_set(res, O_DU2, u2);
    tl_result_set(res, O_DV, tl_noncoplanar_dv(rn, rk, di, si[P_DI1], TL_MU_EARTH, &d1, &d2));
    tl_result_set(res, O_DV1, d1);
    tl_result_set(res, O_DV2, d2);
    tl_result_set(res, O_DI1_END2, 0.0);
    tl_result_set(res, O_DU_END2, tl_noncoplanar_du(rbar, di, 0.0, NULL, NULL));
    tl_result_set(res, O_DV_END2, tl_noncoplanar_dv(rn, rk, di, 0.0, TL_MU_EARTH, NULL, NULL));
    tl_result_set(res, O_DU_END1, tl_noncoplanar_du(rbar, di, di, NULL, NULL));
    tl_result_set(res, O_DV_END1, tl_noncoplanar_dv(rn, rk, di, di, TL_MU_EARTH, NULL, NULL));
    tl_result_set(res, O_DV_COPLANAR, tl_hohmann_dv(rn, rk, TL_MU_EARTH, NULL, NULL));
    tl_result_set(res, O_T, tl_hohmann_time(rn, rk, TL_MU_EARTH));
}

/* The best split (2.65); returns its ΔV_Σ, or NaN with res failed. */
static double set_best(const double *si, double di, tl_result *res)
{
    double rn = si[P_RN], rk = si[P_RK], x, du, d1, d2;
    int interior, it;
    if (tl_noncoplanar_best_split(rk / rn, di, &x, &du, &interior, &it) != TL_OK) {
        tl_result_fail(res, TL_ENOCONV, "the root of (2.65) did not close in its bracket");
        return NAN;
    }
    double dv = tl_noncoplanar_dv(rn, rk, di, x, TL_MU_EARTH, &d1, &d2);
    tl_result_set(res, O_DI1_OPT, x);
    tl_result_set(res, O_DU_OPT, du);
    tl_result_set(res, O_DV1_OPT, d1);
    tl_result_set(res, O_DV2_OPT, d2);
    tl_result_set(res, O_DV_OPT, dv);
    tl_result_set_bool(res, O_OPT_INTERIOR, interior);
    tl_result_set(res, O_OPT_ITER, it);
    return dv;
}

/* Task 2.22 and its comparison with the best two-impulse split. */
static void set_three(const double *si, double di, double dv_best, tl_result *res)
{
    double rn = si[P_RN], rk = si[P_RK], ra = si[P_RA], dv[3];
    double sum = tl_threeimpulse_dv(rn, rk, ra, di, TL_MU_EARTH, dv);
    tl_result_set(res, O_DV3_1, dv[0]);
    tl_result_set(res, O_DV3_2, dv[1]);
    tl_result_set(res, O_DV3_3, dv[2]);
    tl_result_set(res, O_DV3, sum);
    tl_result_set(res, O_DU3, sum / tl_v_circular(rn, TL_MU_EARTH));
    tl_result_set(res, O_T3, tl_bielliptic_time(rn, rk, ra, TL_MU_EARTH));
    tl_result_set(res, O_DV3_SAVING, dv_best - sum);
    tl_result_set_bool(res, O_THREE_CHEAPER, sum < dv_best);
}

/* (2.64) over Δi1 in [0, Δi]. */
static tl_status sweep(const double *si, double di, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_SPLIT]);
    if (!s)
        return res->status;
    long n = (long)si[P_NPTS];
    double rn = si[P_RN], rk = si[P_RK];
    for (long j = 0; j < n; j++) {
        double x = tl_interval_point(0.0, di, j, n), u1, u2;
        double du = tl_noncoplanar_du(rk / rn, di, x, &u1, &u2);
        double row[KNC] = {x, du, u1, u2, du * tl_v_circular(rn, TL_MU_EARTH)};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    double di = plane_change(si);
    res->method = "closed forms (2.64), bracketed root of (2.65)";
    tl_result_set(res, O_PLANE_ANGLE,
                  tl_plane_angle(si[P_RAAN1], si[P_I1], si[P_RAAN2], si[P_I2]));
    tl_result_set(res, O_DI, di);
    tl_result_set(res, O_RBAR, si[P_RK] / si[P_RN]);
    set_split(si, di, res);
    double dv_best = set_best(si, di, res);
    if (isnan(dv_best))
        return res->status;
    set_three(si, di, dv_best, res);
    return sweep(si, di, res);
}

static tl_status check(const double *si, tl_error *err)
{
    double di = plane_change(si), ra_min = fmax(si[P_RN], si[P_RK]);
    /* a rounding margin: di1 = di typed in degrees against di in radians */
    if (si[P_DI1] > di * (1.0 + 1e-12) + 1e-15)
        return tl_error_set(err, TL_EINVAL,
                            "di1 = %g°: the part at the first impulse must lie within the plane "
                            "change, 0 <= Δi1 <= Δi = %g°",
                            si[P_DI1] * TL_RAD2DEG, di * TL_RAD2DEG);
    if (si[P_RA] < ra_min)
        return tl_error_set(err, TL_EINVAL,
                            "r_a = %g km: the apocentre of the three-impulse transfer must not be "
                            "inside either orbit, r_a >= max(r_i, r_f) = %g km",
                            si[P_RA] / 1e3, ra_min / 1e3);
    return TL_OK;
}

#define NOX NULL, NULL, NULL, NULL, NULL, NULL
static const tl_figure_def figures[] = {
    {.id = "split",
     .title = "Two-impulse spatial transfer: the cost Δu_Σ (2.64) against Δi1",
     .kind = TL_FIG_LINE,
     .xlabel = "plane change at the first impulse Δi1",
     .ylabel = "normalised impulse ΔV/V_c(r_i)",
     .ncurves = 3,
     .curves = {{"split", "di1", "du", "Δu_Σ (2.64)", 0, TL_CURVE_AUTO, NOX},
                {"split", "di1", "du1", "first impulse", 0, TL_CURVE_AUTO, NOX},
                {"split", "di1", "du2", "second impulse", 0, TL_CURVE_AUTO, NOX}},
     .nmarks = 3,
     .marks = {{"di1_opt", "best split (2.65)", NULL, NULL, NULL, 0},
               {"di1_all_second", "all at the 2nd impulse", "du_all_second", NULL, NULL, 0},
               {"di", "all at the 1st impulse", "du_all_first", NULL, NULL, 0}},
     .threshold = "du3"},
};

/* Task 2.21's "радиусом 600 км" (L1807) is read as a height of 600 km:
 * a radius of 600 km is inside the Earth. Tasks 2.22-2.25 share the
 * orbits. Task 2.23 gives no planes: illustrative ones are taken. */
#define ORBITS "r_n=6971 r_k=42164 di_from=given di=51.7"
static const tl_preset presets[] = {
    {"2.21", "Two impulses to the geostationary orbit, the plane change at the 2nd",
     "Find the impulses that move a satellite from a parking orbit of inclination 51.7° to the "
     "geostationary orbit (radius 42164 km) by two impulses, the whole plane change made by "
     "the second one (Δi1 = 0). The book's \"radius 600 km\" is read as an altitude of 600 km, "
     "r_i = 6971 km (a radius of 600 km is inside the Earth).",
     ORBITS " di1=0", NULL},
    {"2.22", "Three impulses to the geostationary orbit via the apocentre",
     "The orbits of task 2.21; three impulses, the whole plane change at the second one, in "
     "the apocentre r_a = 150000 km of the transfer (the outputs \"three impulses\"), compared "
     "with the two-impulse transfers.",
     ORBITS " di1=0 r_a=150000", NULL},
    {"2.23", "The angle between two orbit planes",
     "Find the angle between two orbit planes given by Ω1, i1 and Ω2, i2 from the normals "
     "n1·n2 of (2.50): cos Δi = cos i1 cos i2 + sin i1 sin i2 cos(Ω1 - Ω2). The book gives no "
     "numbers; Ω1 = 30°, i1 = 51.7° and Ω2 = 120°, i2 = 63.4° are taken, and the transfer "
     "between the orbits of task 2.21 is made with this angle.",
     "r_n=6971 r_k=42164 di_from=planes raan1=30 i1=51.7 raan2=120 i2=63.4 di1=0", NULL},
    {"2.24", "Two-impulse spatial transfer at a given split (computer task)",
     "Compute the total impulse of the two-impulse spatial transfer for a given plane change "
     "Δi and its part Δi1 at the first impulse. The orbits of task 2.21 are taken, circular "
     "(the book allows coaxial ellipses), with Δi1 = 5°.",
     ORBITS " di1=5", NULL},
    {"2.25", "The best split of the plane change (computer task)",
     "Find the part Δi1 of the plane change at the first impulse that minimises Δu_Σ (2.64), "
     "from (2.65), for the orbits of task 2.21 (the outputs \"best split\").",
     ORBITS " di1=0", NULL},
};

const tl_problem tl_problem_planechange = {
    .id = "planechange",
    .chapter = 2,
    .section = "2.6",
    .kind = "task",
    .title = "Spatial manoeuvres: plane change between circular orbits (tasks 2.21-2.25)",
    .title_ru = "Пространственные маневры КА (задачи 2.21-2.25)",
    .about = "Two impulses between circular orbits r_i, r_f on the line of nodes along the "
             "Hohmann half-ellipse, the plane change Δi split as Δi1 at the first impulse and "
             "Δi - Δi1 at the second: the impulses and their normalised sum Δu_Σ (2.64); the "
             "best split from ∂Δu_Σ/∂Δi1 = 0 (2.65), solved numerically; all the change at "
             "the 1st or at the 2nd impulse; the transfer time, half a period (2.47), "
             "independent of Δi1; three impulses with the whole change at the apocentre r_a "
             "(task 2.22); the angle between two orbit planes, cos Δi = n1·n2 with (2.50) "
             "(task 2.23), which may be taken as Δi. Lowering orbits (r_f < r_i) are allowed.",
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
