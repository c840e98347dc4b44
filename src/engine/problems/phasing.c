/* phasing: task 2.18 (L1633), moving a satellite along its circular orbit
 * by a phase angle with a two-impulse phasing orbit.
 *
 * At the point A of the circular orbit (radius r, period T) a tangential
 * impulse puts the satellite on a coplanar ellipse with A as an apsis;
 * after k revolutions of the ellipse (period T_ph) it is back at A and an
 * equal and opposite impulse restores the circular orbit. A companion
 * left on the circular orbit has meanwhile turned by 2 pi k T_ph/T, so the
 * satellite ends behind it by L = 2 pi k (T_ph/T - 1) (mod 2 pi).
 *   - higher phasing orbit (A its perigee, T_ph > T) loses phase:
 *       T_ph = T (1 + L/(2 pi k));
 *   - lower phasing orbit (A its apogee, T_ph < T) gains phase:
 *       T_ph = T (1 - (2 pi - L)/(2 pi k)),
 * with L = dphi for a satellite to end behind by dphi and L = 2 pi - dphi
 * to end ahead. a_ph from (2.47), the other apsis 2 a_ph - r, the speed
 * at A by vis-viva, dV_sum = 2 |V_ph - V_c| (2.22), the time k T_ph. A
 * lower orbit whose perigee is below the top of the atmosphere (or that
 * cannot exist, a_ph < r/2) is infeasible.
 */
#include <math.h>
#include <stddef.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"
#include "problem.h"

enum { DIR_BEHIND, DIR_AHEAD };
static const tl_choice dir_options[] = {
    {"behind", "the satellite ends behind its companion (lags)", DIR_BEHIND},
    {"ahead", "the satellite ends ahead of its companion (leads)", DIR_AHEAD},
};

enum { P_H, P_DIR, P_DPHI, P_NMAX, P_HATM, NP };

#define MAX_REVS 50

static const tl_param_def params[NP] = {
    [P_H] = {"h", "altitude of the circular orbit", "h", "km", 1e3, 329, 0, 1e6,
             TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_DIR] = {"dir", "where the satellite ends", "", "", 1.0, DIR_BEHIND, 0, 1, TL_P_KEY, NULL,
               NULL, TL_PK_CHOICE, dir_options, 2},
    [P_DPHI] = {"dphi", "phase shift from the companion", "Δη", "deg", TL_DEG2RAD, 90, 0, 360,
                TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, NULL},
    [P_NMAX] = {"nmax", "largest number of revolutions on the phasing orbit", "N", "", 1.0, 10,
                2, MAX_REVS, TL_P_INTEGER, NULL,
                "each k = 1..N is a scheme; more revolutions cost less but take longer; from "
                "k = 2 on a lower phasing orbit always exists",
                TL_PK_WHOLE, NULL, 0},
    [P_HATM] = {"h_atm", "top of the atmosphere (a lower perigee is infeasible)", "h_atm", "km",
                1e3, 100, 0, 1000, 0, NULL},
};

static const tl_column scheme_cols[] = {
    {"k", "revolutions k", "", 1.0},
    {"higher", "phasing orbit higher (1) or lower (0)", "", 1.0},
    {"T_ph", "period of the phasing orbit T_ph", "min", 60.0},
    {"r_other", "radius of its other apsis", "km", 1e3},
    {"h_other", "altitude of its other apsis", "km", 1e3},
    {"V_ph", "speed at A on the phasing orbit", "m/s", 1.0},
    {"dv", "total impulse ΔV_Σ = 2|V_ph - V_c|", "m/s", 1.0},
    {"time", "duration k T_ph", "h", 3600.0},
    {"feasible", "feasible (above the atmosphere)", "", 1.0},
};
enum { K_K, K_HIGHER, K_TPH, K_ROTHER, K_HOTHER, K_VPH, K_DV, K_TIME, K_FEAS, KNC };

static const tl_column dvk_cols[] = {
    {"k", "revolutions k", "", 1.0},
    {"dv_higher", "higher phasing orbit", "m/s", 1.0},
    {"dv_lower", "lower phasing orbit", "m/s", 1.0},
    {"h_lower", "perigee altitude of the lower phasing orbit", "km", 1e3},
};
enum { D_K, D_HIGH, D_LOW, D_HLOW, DNC };

enum { S_SCHEMES, S_DVK, NS };
static const tl_series_def series_defs[NS] = {
    [S_SCHEMES] = {"schemes", "the phasing schemes, k = 1..N, lower and higher", scheme_cols,
                   KNC},
    [S_DVK] = {"dv_k", "total impulse against k for both families", dvk_cols, DNC},
};

enum {
    O_RC, O_VC, O_TC, O_LAG,
    O_BEST_K, O_BEST_FAM, O_BEST_DV, O_BEST_TIME, O_BEST_TPH, O_BEST_ROTHER, O_BEST_HOTHER,
    O_QUICK_K, O_QUICK_FAM, O_QUICK_DV, O_QUICK_TIME,
    O_NBAD,
    O_HATM, O_R, O_BEST_P, O_BEST_E, O_BEST_OMEGA, O_ZERO, O_AX, O_AY,
    NO
};

static const tl_output_def outputs[NO] = {
    [O_RC] = TL_OUT("r", "radius of the circular orbit", "km", 1e3),
    [O_VC] = TL_OUT("V_c", "circular speed V_c (2.22)", "m/s", 1.0),
    [O_TC] = TL_OUT("T", "period of the circular orbit (2.47)", "min", 60.0),
    [O_LAG] = TL_OUT("lag", "phase lost to the companion, mod 360°", "deg", TL_DEG2RAD),
    [O_BEST_K] = TL_OUT("best_k", "least ΔV_Σ: revolutions k", "", 1.0),
    [O_BEST_FAM] = TL_OUT_TEXT("best_orbit", "least ΔV_Σ: phasing orbit"),
    [O_BEST_DV] = TL_OUT("best_dv", "least ΔV_Σ", "m/s", 1.0),
    [O_BEST_TIME] = TL_OUT("best_time", "least ΔV_Σ: duration", "h", 3600.0),
    [O_BEST_TPH] = TL_OUT("best_T_ph", "least ΔV_Σ: period of the phasing orbit", "min", 60.0),
    [O_BEST_ROTHER] = TL_OUT("best_r_other", "least ΔV_Σ: radius of the other apsis", "km", 1e3),
    [O_BEST_HOTHER] = TL_OUT("best_h_other", "least ΔV_Σ: altitude of the other apsis", "km", 1e3),
    [O_QUICK_K] = TL_OUT("quick_k", "quickest feasible: revolutions k", "", 1.0),
    [O_QUICK_FAM] = TL_OUT_TEXT("quick_orbit", "quickest feasible: phasing orbit"),
    [O_QUICK_DV] = TL_OUT("quick_dv", "quickest feasible: ΔV_Σ", "m/s", 1.0),
    [O_QUICK_TIME] = TL_OUT("quick_time", "quickest feasible: duration", "h", 3600.0),
    [O_NBAD] = TL_OUT("n_infeasible", "lower schemes infeasible (perigee in the atmosphere)", "",
                   1.0),
    [O_HATM] = TL_OUT("h_atm", "top of the atmosphere", "km", 1e3),
    [O_R] = TL_OUT("R", "radius of the Earth", "km", 1e3),
    [O_BEST_P] = TL_OUT("best_p", "sketch: focal parameter of the best phasing orbit", "km", 1e3),
    [O_BEST_E] = TL_OUT("best_e", "sketch: its eccentricity", "", 1.0),
    [O_BEST_OMEGA] = TL_OUT("best_omega", "sketch: angle of its perigee from A", "deg", TL_DEG2RAD),
    [O_ZERO] = TL_OUT("e_c", "sketch: eccentricity of the circular orbit", "", 1.0),
    [O_AX] = TL_OUT("A_x", "sketch: the impulse point A", "km", 1e3),
    [O_AY] = TL_OUT("A_y", "sketch: the impulse point A, across", "km", 1e3),
};

typedef struct scheme {
    int k, higher, feasible;
    double T_ph, a, r_other, v_ph, dv, time;
} scheme;

/* One scheme of k revolutions: the period above, a from (2.47), the
 * other apsis 2a - r, vis-viva at A and dV_sum = 2 |V_ph - V_c|. */
static scheme scheme_of(double r, double lag, int k, int higher, double r_atm)
{
    scheme s = {k, higher, 0, 0, 0, 0, 0, 0, 0};
    double T = tl_period(r, TL_MU_EARTH), vc = tl_v_circular(r, TL_MU_EARTH);
    double ratio = higher ? 1.0 + lag / (TL_TWO_PI * k) : 1.0 - (TL_TWO_PI - lag) / (TL_TWO_PI * k);
    s.T_ph = T * ratio;
    s.time = k * s.T_ph;
    s.a = r * pow(ratio, 2.0 / 3.0); /* (2.47): a ~ T^(2/3) */
    s.r_other = 2.0 * s.a - r;
    if (!(s.r_other > 0.0)) { /* no ellipse has A as its apogee */
        s.r_other = s.v_ph = s.dv = NAN;
        return s;
    }
    s.v_ph = tl_v_visviva(r, s.a, TL_MU_EARTH);
    s.dv = 2.0 * fabs(s.v_ph - vc);
    s.feasible = higher || s.r_other >= r_atm;
    return s;
}

static double lag_of(const double *si)
{
    return (int)si[P_DIR] == DIR_BEHIND ? si[P_DPHI] : TL_TWO_PI - si[P_DPHI];
}

static const char *family_text(int higher)
{
    return higher ? TL_N_("higher (loses phase)") : TL_N_("lower (gains phase)");
}

static tl_status check(const double *si, tl_error *err)
{
    if (!(si[P_H] > si[P_HATM]))
        return tl_error_set(err, TL_EINVAL,
                            "h = %.10g km is not above h_atm = %.10g km: the circular orbit must "
                            "be above the atmosphere, h > h_atm",
                            si[P_H] / 1e3, si[P_HATM] / 1e3);
    return TL_OK;
}

/* The sketch: the circular orbit, the best phasing orbit with A at the
 * angle 0 (its perigee for a higher orbit, its apogee for a lower one). */
static void sketch(double r, const scheme *b, tl_result *res)
{
    double e = fabs(b->a - r) / b->a; /* A is an apsis: |a - r| = a e */
    tl_result_set(res, O_R, TL_R_EARTH);
    tl_result_set(res, O_BEST_P, b->a * (1.0 - e * e));
    tl_result_set(res, O_BEST_E, e);
    tl_result_set(res, O_BEST_OMEGA, b->higher ? 0.0 : TL_PI);
    tl_result_set(res, O_ZERO, 0.0);
    tl_result_set(res, O_AX, r);
    tl_result_set(res, O_AY, 0.0);
}

static void set_best(const scheme *b, size_t o_k, size_t o_fam, size_t o_dv, size_t o_time,
                     tl_result *res)
{
    tl_result_set(res, o_k, b->k);
    tl_result_set_text(res, o_fam, family_text(b->higher));
    tl_result_set(res, o_dv, b->dv);
    tl_result_set(res, o_time, b->time);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    res->method = "closed forms: (2.47), vis-viva, (2.22)";
    double r = TL_R_EARTH + si[P_H], r_atm = TL_R_EARTH + si[P_HATM], lag = lag_of(si);
    tl_series *s = tl_result_new_series(res, &series_defs[S_SCHEMES]);
    tl_series *d = s ? tl_result_new_series(res, &series_defs[S_DVK]) : NULL;
    if (!d)
        return res->status;
    scheme best = {0}, quick = {0};
    int nbad = 0, have_best = 0, have_quick = 0;
    int n = (int)si[P_NMAX];
    for (int k = 1; k <= n && k <= MAX_REVS; k++) {
        double drow[DNC] = {k, NAN, NAN, NAN};
        for (int higher = 0; higher <= 1; higher++) {
            scheme c = scheme_of(r, lag, k, higher, r_atm);
            double row[KNC] = {k, higher, c.T_ph, c.r_other, c.r_other - TL_R_EARTH, c.v_ph,
                               c.dv, c.time, c.feasible};
            if (tl_series_append(s, row) != TL_OK)
                return tl_result_fail(res, TL_ENOMEM, "out of memory");
            drow[higher ? D_HIGH : D_LOW] = c.dv;
            if (!higher)
                drow[D_HLOW] = c.r_other - TL_R_EARTH;
            if (!c.feasible) {
                nbad++;
                continue;
            }
            if (!have_best || c.dv < best.dv)
                best = c, have_best = 1;
            if (!have_quick || c.time < quick.time)
                quick = c, have_quick = 1;
        }
        if (tl_series_append(d, drow) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    tl_result_set(res, O_RC, r);
    tl_result_set(res, O_VC, tl_v_circular(r, TL_MU_EARTH));
    tl_result_set(res, O_TC, tl_period(r, TL_MU_EARTH));
    tl_result_set(res, O_LAG, lag);
    tl_result_set(res, O_NBAD, nbad);
    tl_result_set(res, O_HATM, si[P_HATM]);
    /* a higher scheme is always feasible: both are found */
    set_best(&best, O_BEST_K, O_BEST_FAM, O_BEST_DV, O_BEST_TIME, res);
    tl_result_set(res, O_BEST_TPH, best.T_ph);
    tl_result_set(res, O_BEST_ROTHER, best.r_other);
    tl_result_set(res, O_BEST_HOTHER, best.r_other - TL_R_EARTH);
    set_best(&quick, O_QUICK_K, O_QUICK_FAM, O_QUICK_DV, O_QUICK_TIME, res);
    sketch(r, &best, res);
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "dv-k",
     .title = "Total impulse of the phasing schemes against the revolutions k",
     .kind = TL_FIG_LINE,
     .xlabel = "revolutions on the phasing orbit k",
     .ylabel = "total impulse ΔV_Σ",
     .ncurves = 2,
     .curves = {{"dv_k", "k", "dv_higher", "higher orbit (loses phase)", 0, TL_CURVE_POINTS},
                {"dv_k", "k", "dv_lower", "lower orbit (gains phase)", 0, TL_CURVE_POINTS}},
     .nmarks = 1,
     .marks = {{"best_k", "least ΔV_Σ"}}},
    {.id = "perigee-k",
     .title = "Perigee of the lower phasing orbits and the top of the atmosphere",
     .kind = TL_FIG_LINE,
     .xlabel = "revolutions on the phasing orbit k",
     .ylabel = "perigee altitude",
     .ncurves = 1,
     .curves = {{"dv_k", "k", "h_lower", "lower orbit (gains phase)", 0, TL_CURVE_POINTS}},
     .threshold = "h_atm"},
    {.id = "orbit",
     .title = "The circular orbit and the phasing orbit of the least ΔV_Σ",
     .kind = TL_FIG_ORBIT,
     .xlabel = "x",
     .ylabel = "y",
     .ncurves = 2,
     .curves = {{.label = "circular orbit", .conic_p = "r", .conic_e = "e_c"},
                {.label = "phasing orbit", .conic_p = "best_p", .conic_e = "best_e",
                 .conic_omega = "best_omega"}},
     .nmarks = 1,
     .marks = {{"A_x", "A (impulses)", "A_y"}},
     .body_radius = "R",
     .body_label = "Earth"},
};

/* Task 2.18: "lagging behind the second by pi/2" is dir=behind, 90 deg. */
static const tl_preset presets[] = {
    {"2.18", "Phasing along a circular orbit",
     "Two satellites are put on a circular orbit of h = 329 km. One of them is moved by a "
     "two-impulse manoeuvre onto the same orbit, lagging the other by Δη = π/2. Find the "
     "scheme of the manoeuvre and its total impulse (here: tangential impulses at one point, "
     "k = 1..10 revolutions on a lower or higher phasing orbit).",
     "h=329 dir=behind dphi=90 nmax=10", NULL},
};

const tl_problem tl_problem_phasing = {
    .id = "phasing",
    .chapter = 2,
    .section = "2.5",
    .kind = "task",
    .title = "Phasing along a circular orbit by a two-impulse manoeuvre (task 2.18)",
    .title_ru = "Фазирование на круговой орбите двухимпульсным маневром (задача 2.18)",
    .about = "A satellite on a circular orbit of altitude h is moved along it by Δη, behind or "
             "ahead of a companion that stays, by two equal tangential impulses at one point A "
             "with k = 1..N revolutions on a phasing ellipse between them. A higher ellipse "
             "(A its perigee) loses phase: T_ph = T (1 + L/(2πk)); a lower one (A its apogee) "
             "gains it: T_ph = T (1 - (2π - L)/(2πk)), L = Δη behind, 2π - Δη ahead. a from "
             "(2.47), the speed at A by vis-viva, ΔV_Σ = 2|V_ph - V_c| with V_c from (2.22), "
             "the time k T_ph. A lower ellipse whose perigee is below h_atm is infeasible. "
             "Gives every scheme, the least ΔV_Σ and the quickest feasible one.",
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
