/* tsiolkovsky: the approximate method of section 1.6 and tasks 1.5-1.6
 * (L893-L987): the velocity gained by one stage from the first and second
 * Tsiolkovsky formulas with the losses of (1.75) entered as averages.
 *
 *   (1.70) ideal velocity        dV_id    = I ln(1/mu_k)
 *          burn time (constant thrust and flow, L830)
 *                                dt       = I (1 - mu_k)/(n0 g0)
 *   (1.73) gravity loss          dV_grav  = g (sin theta)_avg dt
 *   (1.71) steering loss         dV_steer = (1 - cos alpha) dV_id
 *   (1.72) thrust-altitude loss  dV_thr   = rbar pbar_avg dV_id
 *   (1.74) drag loss             dV_aero  = (C_x q)_avg/(n0 p_m) dV_id
 *   (1.75) dV = dV_id - dV_grav - dV_steer - dV_aero - dV_thr
 *   (1.76) vertical flight, constant g: dV = I ln(1/mu_k) - g dt
 *
 * theta(t) is taken linear in time from theta0 to theta_k (task 1.5: the
 * law of Fig. 1.10 is lost), so (sin theta)_avg = (cos theta0 - cos theta_k)/
 * (theta_k - theta0); theta0 = theta_k = 90 deg is the vertical flight of
 * (1.76). The sensitivities are the exact derivatives of (1.75) with dt as
 * above (task 1.6: I = 3300 m/s, mu_k = 0.3, n0 = 1.5 give
 * d dV/d mu_k = I (1/n0 - 1/mu_k) = -8800 m/s for the vertical flight).
 */
#include <math.h>

#include "constants.h"
#include "problem.h"

enum {
    P_ISP, P_MUK, P_N0, P_TH0, P_THK, P_G, P_ALPHA, P_RBAR, P_PBAR, P_CXQ, P_PM,
    P_SPAN, P_SPAN_END, P_NPTS, NP
};

/* The curve ΔV(μ_k): 99 points from 0.01 to 0.99 unless the user sweeps
 * another span; the whole open range (0, 1) of μ_k may be swept. */
#define SPAN_LO 0.01
#define SPAN_HI 0.99
#define SPAN_POINTS 99
#define MAX_POINTS 100000

static const tl_param_def params[NP] = {
    [P_ISP] = {"isp", "specific impulse (vacuum)", "I_sp", "m/s", 1.0, 3300, 0, 5e5,
               TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_MUK] = {"muk", "relative final mass m_k/m0", "μ_k", "", 1.0, 0.3, 0, 1,
               TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, NULL},
    [P_N0] = {"n0", "initial thrust-to-weight ratio P/(g0 m0)", "n0", "", 1.0, 1.5, 0, 100,
              TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_TH0] = {"theta0", "flight-path angle at the start (θ linear in t)", "θ0", "deg",
               TL_DEG2RAD, 90, -90, 90, 0, NULL},
    [P_THK] = {"thetak", "flight-path angle at the end (θ linear in t)", "θ_k", "deg",
               TL_DEG2RAD, 90, -90, 90, 0, NULL},
    [P_G] = {"g", "gravity, taken constant", "g", "m/s²", 1.0, TL_G0, 0, 100, 0, NULL},
    [P_ALPHA] = {"alpha", "mean angle of attack: (1 - cos α)_avg = 1 - cos α", "α", "deg",
                 TL_DEG2RAD, 0, 0, 90, 0, NULL},
    [P_RBAR] = {"rbar", "engine altitude coefficient (1.16)", "r̄", "", 1.0, 0, 0, 1,
                TL_P_MAX_OPEN, NULL},
    [P_PBAR] = {"pbar", "mean relative pressure p_h/p0", "p̄_avg", "", 1.0, 0, 0, 1, 0, NULL},
    [P_CXQ] = {"cxq", "mean drag coefficient times dynamic pressure", "(C_x q)_avg", "kPa", 1e3,
               0, 0, 1e4, 0, NULL},
    [P_PM] = {"pm", "midsection load p_m = g0 m0/S", "p_m", "kPa", 1e3, 300, 0, 1e6,
              TL_P_MIN_OPEN, NULL},
    [P_SPAN] = {"muk_span", "the curve ΔV(μ_k): swept μ_k from..to", "μ_k", "", 1.0, SPAN_LO,
                0, 1, TL_P_MIN_OPEN | TL_P_MAX_OPEN, NULL, NULL, TL_PK_INTERVAL, NULL, 0},
    [P_SPAN_END] = {"muk_span_end", "the curve ΔV(μ_k): last swept μ_k", "μ_k", "", 1.0,
                    SPAN_HI, 0, 1, TL_P_MIN_OPEN | TL_P_MAX_OPEN, NULL, NULL,
                    TL_PK_INTERVAL_END, NULL, 0},
    [P_NPTS] = {"muk_points", "the curve ΔV(μ_k): number of points", "", "", 1.0, SPAN_POINTS,
                1, MAX_POINTS, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
};

static const tl_column curve_cols[] = {
    {"muk", "relative final mass μ_k", "", 1.0},
    {"dv", "velocity gained ΔV (1.75)", "m/s", 1.0},
    {"dv_ideal", "ideal velocity (1.70)", "m/s", 1.0},
    {"dv_grav", "gravity loss (1.73)", "m/s", 1.0},
    {"t_burn", "burn time Δt", "s", 1.0},
};
enum { K_MUK, K_DV, K_IDEAL, K_GRAV, K_T, KNC };

enum { S_ESTIMATE, NS };
static const tl_series_def series_defs[NS] = {
    [S_ESTIMATE] = {"estimate", "the estimate against μ_k over the swept span", curve_cols,
                    KNC},
};

enum {
    O_MUK, O_IDEAL, O_T_BURN, O_SIN_AVG, O_GRAV, O_STEER, O_THRUST, O_AERO, O_DV, O_DV_VERT,
    O_D_MUK, O_D_ISP, O_D_N0, O_DV_POSITIVE, NO
};
static const tl_output_def outputs[NO] = {
    [O_MUK] = TL_OUT("muk", "relative final mass μ_k", "", 1.0),
    [O_IDEAL] = TL_OUT("dv_ideal", "ideal velocity I ln(1/μ_k) (1.70)", "m/s", 1.0),
    [O_T_BURN] = TL_OUT("t_burn", "burn time I (1 - μ_k)/(n0 g0)", "s", 1.0),
    [O_SIN_AVG] = TL_OUT("sin_theta_avg", "(sin θ)_avg over the burn", "", 1.0),
    [O_GRAV] = TL_OUT("dv_grav", "gravity loss (g sin θ)_avg Δt (1.73)", "m/s", 1.0),
    [O_STEER] = TL_OUT("dv_steer", "steering loss (1 - cos α) ΔV_id (1.71)", "m/s", 1.0),
    [O_THRUST] = TL_OUT("dv_thrust", "thrust-altitude loss r̄ p̄ ΔV_id (1.72)", "m/s", 1.0),
    [O_AERO] = TL_OUT("dv_aero", "drag loss (C_x q)/(n0 p_m) ΔV_id (1.74)", "m/s", 1.0),
    [O_DV] = TL_OUT("dv", "velocity gained ΔV (1.75)", "m/s", 1.0),
    [O_DV_VERT] = TL_OUT("dv_vertical", "vertical flight, gravity only (1.76)", "m/s", 1.0),
    [O_D_MUK] = TL_OUT("d_dv_d_muk", "sensitivity ∂ΔV/∂μ_k", "m/s", 1.0),
    [O_D_ISP] = TL_OUT("d_dv_d_isp", "sensitivity ∂ΔV/∂I_sp", "", 1.0),
    [O_D_N0] = TL_OUT("d_dv_d_n0", "sensitivity ∂ΔV/∂n0", "m/s", 1.0),
    [O_DV_POSITIVE] = {"dv_positive", "the stage gains speed (ΔV > 0)", "", 1.0, TL_VAL_BOOL},
};

typedef struct estimate {
    double ideal, t_burn, sin_avg, grav, steer, thrust, aero, dv, dv_vert;
    double k_loss; /* the losses proportional to the ideal velocity, as a fraction */
    double d_muk, d_isp, d_n0;
} estimate;

/* (sin theta)_avg over the burn for theta linear in time. */
static double mean_sin(double th0, double thk)
{
    double d = thk - th0;
    if (fabs(d) < 1e-9)
        return sin(0.5 * (th0 + thk));
    return (cos(th0) - cos(thk)) / d;
}

/* (1.70)-(1.76) and the derivatives of (1.75) for the values si[]. */
static void estimate_of(const double *si, double muk, estimate *e)
{
    double I = si[P_ISP], n0 = si[P_N0], g = si[P_G];
    e->ideal = I * log(1.0 / muk);                             /* (1.70) */
    e->t_burn = I * (1.0 - muk) / (n0 * TL_G0);                /* L830 */
    e->sin_avg = mean_sin(si[P_TH0], si[P_THK]);
    e->grav = g * e->sin_avg * e->t_burn;                      /* (1.73) */
    double f_steer = 1.0 - cos(si[P_ALPHA]);
    double f_thr = si[P_RBAR] * si[P_PBAR];
    double f_aero = si[P_CXQ] / (n0 * si[P_PM]);
    e->steer = f_steer * e->ideal;                             /* (1.71) */
    e->thrust = f_thr * e->ideal;                              /* (1.72) */
    e->aero = f_aero * e->ideal;                               /* (1.74) */
    e->k_loss = f_steer + f_thr + f_aero;
    e->dv = e->ideal - e->grav - e->steer - e->aero - e->thrust; /* (1.75) */
    e->dv_vert = e->ideal - g * e->t_burn;                     /* (1.76) */
    double gs = g * e->sin_avg / (n0 * TL_G0);
    e->d_muk = -I / muk * (1.0 - e->k_loss) + gs * I;
    e->d_isp = log(1.0 / muk) * (1.0 - e->k_loss) - gs * (1.0 - muk);
    e->d_n0 = e->ideal * f_aero / n0 + gs * I * (1.0 - muk) / n0;
}

/* The series ΔV(μ_k) of (1.75) over the span the user sweeps. */
static tl_status sweep(const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_ESTIMATE]);
    if (!s)
        return res->status;
    long n = (long)si[P_NPTS];
    for (long j = 0; j < n; j++) {
        estimate c;
        double mu = tl_interval_point(si[P_SPAN], si[P_SPAN_END], j, n);
        estimate_of(si, mu, &c);
        double row[KNC] = {mu, c.dv, c.ideal, c.grav, c.t_burn};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    estimate e;
    estimate_of(si, si[P_MUK], &e);
    res->method = "closed forms (1.70)-(1.76)";
    tl_result_set(res, O_MUK, si[P_MUK]);
    tl_result_set(res, O_IDEAL, e.ideal);
    tl_result_set(res, O_T_BURN, e.t_burn);
    tl_result_set(res, O_SIN_AVG, e.sin_avg);
    tl_result_set(res, O_GRAV, e.grav);
    tl_result_set(res, O_STEER, e.steer);
    tl_result_set(res, O_THRUST, e.thrust);
    tl_result_set(res, O_AERO, e.aero);
    tl_result_set(res, O_DV, e.dv);
    tl_result_set(res, O_DV_VERT, e.dv_vert);
    tl_result_set(res, O_D_MUK, e.d_muk);
    tl_result_set(res, O_D_ISP, e.d_isp);
    tl_result_set(res, O_D_N0, e.d_n0);
    tl_result_set_bool(res, O_DV_POSITIVE, e.dv > 0);
    return sweep(si, res);
}

static tl_status check(const double *si, tl_error *err)
{
    /* the stage must be able to accelerate along its initial direction */
    double need = si[P_G] * sin(si[P_TH0]) / TL_G0;
    if (need > 0 && si[P_N0] <= need)
        return tl_error_set(err, TL_EINVAL,
                            "n0 = %g: the thrust-to-weight ratio must exceed g sin θ0/g0 = %g, "
                            "or the stage cannot accelerate at the start (cannot leave the pad "
                            "in vertical flight)",
                            si[P_N0], need);
    /* the estimates (1.70)-(1.76) are for a burn of minutes; over days at
     * a tiny n0 the gravity term alone is beyond any speed (1e6 m/s) */
    double muk = fmin(si[P_MUK], si[P_SPAN]);
    double t_burn = si[P_ISP] * (1.0 - muk) / (si[P_N0] * TL_G0); /* L830 */
    if (si[P_G] * t_burn > 1e5)
        return tl_error_set(err, TL_EINVAL,
                            "n0 = %g with isp = %g m/s: the burn down to μ_k = %g lasts t_k = "
                            "I (1 - μ_k)/(n0 g0) = %g s, in which gravity g = %g m/s² alone "
                            "changes the speed by %g m/s, more than 1e5 m/s: raise n0",
                            si[P_N0], si[P_ISP], muk, t_burn, si[P_G], si[P_G] * t_burn);
    double f_aero = si[P_CXQ] / (si[P_N0] * si[P_PM]); /* (1.74) */
    if (f_aero >= 1.0)
        return tl_error_set(err, TL_EINVAL,
                            "cxq = %g kPa with n0 = %g and pm = %g kPa: the mean drag is "
                            "(C_x q)_avg/(n0 p_m) = %g of the thrust (1.74), all of it or more: "
                            "the stage cannot accelerate; lower cxq or raise n0 or pm",
                            si[P_CXQ] / 1e3, si[P_N0], si[P_PM] / 1e3, f_aero);
    if (si[P_ISP] * log(1.0 / muk) > 1e6)
        return tl_error_set(err, TL_EINVAL,
                            "isp = %g m/s with μ_k = %g: the ideal velocity I ln(1/μ_k) (1.70) = "
                            "%g m/s exceeds 1e6 m/s, beyond any rocket and the book's "
                            "mechanics; lower isp or raise muk",
                            si[P_ISP], muk, si[P_ISP] * log(1.0 / muk));
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "dv-muk",
     .title = "Velocity gained against the relative final mass μ_k",
     .kind = TL_FIG_LINE,
     .xlabel = "relative final mass μ_k",
     .ylabel = "velocity",
     .ncurves = 3,
     .curves = {{"estimate", "muk", "dv", "ΔV (1.75)", 0, TL_CURVE_AUTO, NULL, NULL, NULL,
                 NULL, NULL, NULL},
                {"estimate", "muk", "dv_ideal", "ideal (1.70)", 0, TL_CURVE_AUTO, NULL, NULL,
                 NULL, NULL, NULL, NULL},
                {"estimate", "muk", "dv_grav", "gravity loss (1.73)", 0, TL_CURVE_DASHED, NULL,
                 NULL, NULL, NULL, NULL, NULL}},
     .nmarks = 1,
     .marks = {{"muk", "μ_k", NULL, NULL, NULL, 0}}},
};

/* The book's tasks (L974-L987). Fig. 1.10 with the law theta(t) of task
 * 1.5 is lost, and so are its stage data; the stage of task 1.6 (its only
 * printed data) is taken, with theta falling linearly from 90 deg to the
 * 15 deg that ends LAB 1's first-stage pitch program (L836; alpha = 0, so
 * the pitch is the path angle). Task 1.6 is read as the vertical flight of
 * (1.76) (its statement is lost, the data survive). */
#define TASK_STAGE "isp=3300 muk=0.3 n0=1.5 g=9.81"
#define ONLY_GRAVITY "alpha=0 rbar=0 pbar=0 cxq=0"
static const tl_preset presets[] = {
    {"1.5", "Stage velocity with gravity losses only",
     "For known design parameters of a stage find the velocity it gains, counting only the "
     "gravity loss, with the flight-path angle θ(t) of Fig. 1.10 (lost: θ is taken linear in time "
     "from 90° to 15°) and g = const. The stage is that of task 1.6.",
     TASK_STAGE " theta0=90 thetak=15 " ONLY_GRAVITY, NULL},
    {"1.6", "Sensitivity of the stage velocity to μ_k",
     "Find the velocity gained by a stage in vertical flight (1.76) and its derivative "
     "∂ΔV/∂μ_k, for I_sp = 3300 m/s, μ_k = 0.3 and n0 = 1.5 (the rest of the statement is "
     "lost).",
     TASK_STAGE " theta0=90 thetak=90 " ONLY_GRAVITY, NULL},
};

const tl_problem tl_problem_tsiolkovsky = {
    .id = "tsiolkovsky",
    .chapter = 1,
    .section = "1.6",
    .kind = "task",
    .title = "Approximate stage velocity: Tsiolkovsky's formulas (tasks 1.5-1.6)",
    .title_ru = "Приближенный метод определения скорости РН (задачи 1.5-1.6)",
    .about = "Ideal velocity I ln(1/μ_k) (1.70), burn time I (1 - μ_k)/(n0 g0), and the losses "
             "of (1.75) from averages: gravity (g sin θ)_avg Δt (1.73) with θ linear in time "
             "from θ0 to θ_k, steering (1 - cos α) ΔV_id (1.71), thrust-altitude r̄ p̄ ΔV_id "
             "(1.72), drag (C_x q)_avg/(n0 p_m) ΔV_id (1.74); the second formula (1.76) for "
             "vertical flight; the sensitivities ∂ΔV/∂μ_k, ∂ΔV/∂I, ∂ΔV/∂n0; ΔV against μ_k "
             "over the swept span muk_span (muk_points points).",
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
