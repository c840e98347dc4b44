/* ascent: LAB 1 «Расчет активного участка траектории ракеты-носителя»,
 * sections 1.5-1.6 of the book, 20 variants (share/variants/ascent.csv).
 *
 * Model (the lab's methodological notes, L818-L891):
 *   stage 1: constant thrust P1 = n01 g0 m01, mass flow m1' = P1/I1, burn
 *     time t_k1 = I1 (1 - mu_k1)/(n01 g0); no control forces, gravity turn
 *     alpha = 0 so theta = vartheta_pr(t), the pitch program (1.62); drag
 *     X = C_x rho V^2/2 S with the exponential atmosphere (1.64); gravity
 *     (1.54); the equations (1.63) with (1.48), (1.53)-(1.55):
 *       V' = (P1 - X)/m - g sin theta_m,  x' = V cos theta,  y' = V sin theta.
 *   stage 2: m02 = lambda m01, P2 = n02 g0 m02, m2' = P2/I2, from the
 *     stage-1 end state (V_x = V cos theta, V_y = V sin theta), no
 *     aerodynamics, the launch-frame equations (1.58) with gravity towards
 *     the Earth's centre, the pitch program (1.66)
 *       vartheta = vartheta_k1 + dvartheta - vartheta2' (t - t_k1),
 *     theta and theta_m from (1.67); the powered flight ends where
 *     V = V* = sqrt(mu/(R + h*)) (1.59), located as an event.
 *
 * The gravity term of (1.63). The book prints g sin theta, but (1.57) and
 * the stage-2 equations (1.58) take gravity towards the Earth's centre, whose
 * component along the velocity is g sin(theta + beta) = g sin theta_m. Both
 * stages here use the component of the gravity vector along the velocity:
 * g sin theta_m in the central field (the default, gmodel = central, 1), so stage 1
 * and stage 2 are one model and V is continuous in meaning at separation.
 * In the flat-parallel field of section 1.3 (gmodel = flat, 2: g = g0 along -y of the
 * launch frame) that component is exactly the printed g sin theta.
 *
 * Extensions (defaults give the book's lab): rbar, the engine altitude
 * coefficient of (1.16) (P = P_vac (1 - rbar p/p0), p/p0 = rho/rho0 in the
 * isothermal exponential atmosphere; n01 is then the vacuum thrust-to-weight
 * ratio n0 of (1.74)); gmodel = off, 0 (no gravity) for the checks of section 1.6.
 *
 * Velocity losses (section 1.6): along the trajectory the terms of (1.69)
 * are integrated with the motion: the ideal velocity J1 (1.70) (in closed
 * form, I ln(m0/m)), the steering loss J2 (1.71) = int P/m (1 - cos alpha),
 * the thrust-altitude loss J3 (1.72) = int P_vac rbar pbar/m cos alpha, the
 * gravity loss J4 (1.73) = int g sin theta_m and the drag loss J5 (1.74) =
 * int X/m; V_k - V_0 = J1 - J2 - J3 - J4 - J5 per stage.
 *
 * Targeting: dvartheta and vartheta2' such that h = h* and theta_m = 0 at
 * V = V* (1.60), to 10 m and 0.001 deg (the solver aims at 1/100 of that),
 * over the programs whose stage 2 starts pointing forward
 * (|vartheta_k1 + dvartheta| <= 90 deg) with |vartheta2'| <= 0.05 rad/s:
 *   1. Newton's method (KINSOL; the book method: nlsolve's own damped
 *      Newton) from the entered values;
 *   2. if the vehicle does not reach V* there, Newton again from the first
 *      larger dvartheta (steps of 0.1 rad) where it does;
 *   3. otherwise Levenberg-Marquardt on the scaled miss from the best points
 *      of a grid over and beyond the book's guide ranges (L891).
 * The result says which step hit, or that none did, with the closest
 * approach found and why (the edge of the programs, or a local minimum).
 * "hit" is decided from the final run, never from the solver's claim.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */

#include "constants.h"
#include "models/ascent_model.h"
#include "nlsolve.h"
#include "optim/targeting.h"
#include "problem.h"
#include "work.h"

enum {
    P_N01, P_M01, P_ISP1, P_MUK1, P_LAMBDA, P_N02, P_ISP2, P_H, P_S,
    P_CX, P_THK1, P_T1, P_RBAR, P_GMODEL,
    P_DTHETA, P_RATE2, P_TARGET, P_STEP, P_DT, NP
};

/* The gravity models; the values are the numbers gmodel took before it had
 * names (old sessions and variant files keep working). */
static const tl_choice gmodel_options[] = {
    {"central", "central field (1.54)", TL_ASC_GRAV_CENTRAL},
    {"flat", "flat field, constant g0 (1.3)", TL_ASC_GRAV_FLAT},
    {"off", "no gravity", TL_ASC_GRAV_OFF},
};

static const tl_param_def params[NP] = {
    [P_N01] = {"n01", "stage 1 initial thrust-to-weight ratio P01/(g0 m01)", "n01", "", 1.0,
               1.6, 0, 10, TL_P_MIN_OPEN | TL_P_KEY, "n01"},
    [P_M01] = {"m01", "stage 1 initial mass", "m01", "t", 1e3, 100, 0, 1e5,
               TL_P_MIN_OPEN | TL_P_KEY, "m01_t"},
    [P_ISP1] = {"isp1", "stage 1 specific impulse", "I_sp1", "m/s", 1.0, 3500, 0, 5e5,
                TL_P_MIN_OPEN | TL_P_KEY, "isp1_m_s"},
    [P_MUK1] = {"muk1", "stage 1 relative final mass m_k1/m01", "μ_k1", "", 1.0, 0.3, 0, 1,
                TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, "muk1"},
    [P_LAMBDA] = {"lambda", "stage 2 relative initial mass m02/m01", "λ", "", 1.0, 0.22, 0, 1,
                  TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, "lambda"},
    [P_N02] = {"n02", "stage 2 initial thrust-to-weight ratio P02/(g0 m02)", "n02", "", 1.0,
               0.9, 0, 10, TL_P_MIN_OPEN | TL_P_KEY, "n02"},
    [P_ISP2] = {"isp2", "stage 2 specific impulse", "I_sp2", "m/s", 1.0, 3500, 0, 5e5,
                TL_P_MIN_OPEN | TL_P_KEY, "isp2_m_s"},
    [P_H] = {"h", "altitude of the target circular orbit", "h*", "km", 1e3, 250, 0, 40000,
             TL_P_MIN_OPEN | TL_P_KEY, "h_km"},
    [P_S] = {"s", "midsection area", "S", "m²", 1.0, 8, 0, 1000, TL_P_KEY, "s_m2"},
    [P_CX] = {"cx", "drag coefficient", "C_x", "", 1.0, 1, 0, 10, 0, NULL},
    [P_THK1] = {"theta_k1", "pitch at the end of stage 1 (1.62)", "ϑ_k1", "deg", TL_DEG2RAD,
                15, 0, 90, 0, NULL},
    [P_T1] = {"t1", "end of the vertical flight (1.62)", "t1", "s", 1.0, 8, 0, 1e4, 0, NULL},
    [P_RBAR] = {"rbar", "engine altitude coefficient S_a p0/P_vac (1.16), 0 in the lab", "r̄",
                "", 1.0, 0, 0, 1, TL_P_MAX_OPEN, NULL},
    [P_GMODEL] = {"gmodel", "gravity model", "g", "", 1.0, TL_ASC_GRAV_CENTRAL, 0, 2, 0, NULL,
                  NULL, TL_PK_CHOICE, gmodel_options, 3},
    [P_DTHETA] = {"dtheta", "stage 2 pitch increment (1.66); targeting starts here", "Δϑ",
                  "rad", 1.0, 0.1, -3.2, 3.2, 0, NULL},
    [P_RATE2] = {"rate2", "stage 2 pitch rate (1.66); targeting starts here", "ϑ̇2", "rad/s",
                 1.0, 0.002, -0.05, 0.05, 0, NULL},
    [P_TARGET] = {"target", "targeting: solve for Δϑ and ϑ̇2 (h = h*, θ_m = 0 at V = V*)", "→",
                  "", 1.0, 1, 0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
    [P_STEP] = {"step", "output interval of the time histories", "Δt", "s", 1.0, 1, 0, 1000,
                TL_P_MIN_OPEN, NULL},
    [P_DT] = {"dt", "RK4 step of the book method", "h_RK", "s", 1.0, 0.1, 0, 10, TL_P_MIN_OPEN,
              NULL},
};

/* ---- columns of the time histories, the loss table, the iterations ---- */

static const tl_column traj_cols[] = {
    {"t", "time t", "s", 1.0},
    {"stage", "stage", "", 1.0},
    {"m", "mass m", "t", 1e3},
    {"pitch", "pitch ϑ", "deg", TL_DEG2RAD},
    {"theta", "flight-path angle θ", "deg", TL_DEG2RAD},
    {"theta_m", "local flight-path angle θ_m", "deg", TL_DEG2RAD},
    {"alpha", "angle of attack α = ϑ - θ", "deg", TL_DEG2RAD},
    {"V", "speed V", "m/s", 1.0},
    {"Vdot", "acceleration dV/dt", "m/s²", 1.0},
    {"Vx", "V_x", "m/s", 1.0},
    {"Vy", "V_y", "m/s", 1.0},
    {"h", "altitude h", "km", 1e3},
    {"L", "range L", "km", 1e3},
    {"x", "x", "km", 1e3},
    {"y", "y", "km", 1e3},
    {"beta", "central angle β", "deg", TL_DEG2RAD},
    {"g", "gravity g", "m/s²", 1.0},
    {"q", "dynamic pressure q", "kPa", 1e3},
    {"P", "thrust P", "kN", 1e3},
    {"dv_ideal", "ideal velocity so far (1.70)", "m/s", 1.0},
    {"dv_grav", "gravity loss so far (1.73)", "m/s", 1.0},
    {"dv_drag", "drag loss so far (1.74)", "m/s", 1.0},
    {"dv_press", "thrust-altitude loss so far (1.72)", "m/s", 1.0},
    {"dv_steer", "steering loss so far (1.71)", "m/s", 1.0},
};
enum {
    C_T, C_STAGE, C_M, C_PITCH, C_THETA, C_THETA_M, C_ALPHA, C_V, C_VDOT, C_VX, C_VY,
    C_H, C_L, C_X, C_Y, C_BETA, C_G, C_Q, C_P, C_IDEAL, C_JG, C_JX, C_JP, C_JA, NC
};

static const tl_column loss_cols[] = {
    {"stage", "stage (1, 2; 3 = both)", "", 1.0},
    {"ideal", "ideal velocity (1.70)", "m/s", 1.0},
    {"gravity", "gravity loss (1.73)", "m/s", 1.0},
    {"drag", "drag loss (1.74)", "m/s", 1.0},
    {"pressure", "thrust-altitude loss (1.72)", "m/s", 1.0},
    {"steering", "steering loss (1.71)", "m/s", 1.0},
    {"losses", "all losses", "m/s", 1.0},
    {"dv", "speed gained", "m/s", 1.0},
    {"resid", "ideal - losses - speed gained (1.69)", "m/s", 1.0},
};
enum { L_STAGE, L_IDEAL, L_GRAV, L_DRAG, L_PRESS, L_STEER, L_SUM, L_DV, L_RESID, LNC };

/* The targeting table: one row per accepted iterate (its unknowns and
 * misses); the generic view of the same iterates is the history. */
static const tl_column tgt_cols[] = {
    {"iter", "iteration", "", 1.0},
    {"dtheta", "Δϑ", "rad", 1.0},
    {"rate2", "ϑ̇2", "rad/s", 1.0},
    {"dh", "h - h*", "km", 1e3},
    {"theta_m", "θ_m at V = V*", "deg", TL_DEG2RAD},
    {"fnorm", "scaled miss (1 = 10 m or 0.001°)", "", 1.0},
};
enum { H_ITER, H_DTHETA, H_RATE2, H_DH, H_THM, H_FNORM, HNC };

/* ---- declared outputs and series --------------------------------------- */

/* The summary, the verdict first (the order the interface shows). */
enum {
    O_HIT, O_IN_LAB_TOL, O_TARGETING, O_DH, O_THETA_M_K2, O_DTHETA, O_RATE2, O_ITERATIONS,
    O_EVALUATIONS, O_END, O_V_STAR, O_T_K2, O_V_K2, O_H_K2, O_L_K2, O_M_K2, O_MUK2, O_VX_K2,
    O_VY_K2, O_THETA_K2, O_PITCH_K2, O_V_K1, O_THETA_M_K1, O_H_K1, O_L_K1, O_Q_MAX, O_T_K1,
    O_P1, O_MDOT1, O_M02, O_P2, O_MDOT2, O_IDEAL1, O_GRAV1, O_DRAG1, O_PRESS1, O_IDEAL2,
    O_GRAV2, O_STEER2, O_IDEAL, O_LOSSES, O_LOSS_RESID, NO
};

#define OUT_NUM(n, l, u, s) {n, l, u, s, TL_VAL_NUMBER}

static const tl_output_def outputs[NO] = {
    [O_HIT] = {"hit", "target hit (10 m, 0.001°)", "", 1.0, TL_VAL_BOOL},
    [O_IN_LAB_TOL] = {"in_lab_tol", "within the lab's tolerances (5 km, 5°)", "", 1.0,
                      TL_VAL_BOOL},
    [O_TARGETING] = {"targeting", "targeting", "", 1.0, TL_VAL_TEXT},
    [O_DH] = OUT_NUM("dh", "miss Δh = h - h*", "km", 1e3),
    [O_THETA_M_K2] = OUT_NUM("theta_m_k2", "miss θ_m(t_k2)", "deg", TL_DEG2RAD),
    [O_DTHETA] = OUT_NUM("dtheta", "stage 2 pitch increment Δϑ", "rad", 1.0),
    [O_RATE2] = OUT_NUM("rate2", "stage 2 pitch rate ϑ̇2", "rad/s", 1.0),
    [O_ITERATIONS] = OUT_NUM("iterations", "targeting: iterations (history rows)", "", 1.0),
    [O_EVALUATIONS] = OUT_NUM("evaluations", "targeting: stage-2 runs", "", 1.0),
    [O_END] = {"end", "end of the powered flight", "", 1.0, TL_VAL_TEXT},
    [O_V_STAR] = OUT_NUM("V_star", "orbital speed V* (1.59)", "m/s", 1.0),
    [O_T_K2] = OUT_NUM("t_k2", "end: time t_k2", "s", 1.0),
    [O_V_K2] = OUT_NUM("V_k2", "end: speed", "m/s", 1.0),
    [O_H_K2] = OUT_NUM("h_k2", "end: altitude", "km", 1e3),
    [O_L_K2] = OUT_NUM("L_k2", "end: range", "km", 1e3),
    [O_M_K2] = OUT_NUM("m_k2", "end: mass", "t", 1e3),
    [O_MUK2] = OUT_NUM("muk2", "end: stage 2 relative final mass m_k2/m02", "", 1.0),
    [O_VX_K2] = OUT_NUM("Vx_k2", "end: V_x", "m/s", 1.0),
    [O_VY_K2] = OUT_NUM("Vy_k2", "end: V_y", "m/s", 1.0),
    [O_THETA_K2] = OUT_NUM("theta_k2", "end: θ", "deg", TL_DEG2RAD),
    [O_PITCH_K2] = OUT_NUM("pitch_k2", "end: pitch ϑ", "deg", TL_DEG2RAD),
    [O_V_K1] = OUT_NUM("V_k1", "stage 1 end: speed", "m/s", 1.0),
    [O_THETA_M_K1] = OUT_NUM("theta_m_k1", "stage 1 end: θ_m", "deg", TL_DEG2RAD),
    [O_H_K1] = OUT_NUM("h_k1", "stage 1 end: altitude", "km", 1e3),
    [O_L_K1] = OUT_NUM("L_k1", "stage 1 end: range", "km", 1e3),
    [O_Q_MAX] = OUT_NUM("q_max", "stage 1: largest dynamic pressure (sampled)", "kPa", 1e3),
    [O_T_K1] = OUT_NUM("t_k1", "stage 1 burn time t_k1 = I1 (1 - μ_k1)/(n01 g0)", "s", 1.0),
    [O_P1] = OUT_NUM("P1", "stage 1 thrust P1 = n01 g0 m01", "kN", 1e3),
    [O_MDOT1] = OUT_NUM("mdot1", "stage 1 mass flow P1/I1", "kg/s", 1.0),
    [O_M02] = OUT_NUM("m02", "stage 2 initial mass m02 = λ m01", "t", 1e3),
    [O_P2] = OUT_NUM("P2", "stage 2 thrust P2 = n02 g0 m02", "kN", 1e3),
    [O_MDOT2] = OUT_NUM("mdot2", "stage 2 mass flow P2/I2", "kg/s", 1.0),
    [O_IDEAL1] = OUT_NUM("ideal1", "stage 1 ideal velocity (1.70)", "m/s", 1.0),
    [O_GRAV1] = OUT_NUM("grav1", "stage 1 gravity loss (1.73)", "m/s", 1.0),
    [O_DRAG1] = OUT_NUM("drag1", "stage 1 drag loss (1.74)", "m/s", 1.0),
    [O_PRESS1] = OUT_NUM("press1", "stage 1 thrust-altitude loss (1.72)", "m/s", 1.0),
    [O_IDEAL2] = OUT_NUM("ideal2", "stage 2 ideal velocity (1.70)", "m/s", 1.0),
    [O_GRAV2] = OUT_NUM("grav2", "stage 2 gravity loss (1.73)", "m/s", 1.0),
    [O_STEER2] = OUT_NUM("steer2", "stage 2 steering loss (1.71)", "m/s", 1.0),
    [O_IDEAL] = OUT_NUM("ideal", "ideal velocity, both stages", "m/s", 1.0),
    [O_LOSSES] = OUT_NUM("losses", "all losses, both stages", "m/s", 1.0),
    [O_LOSS_RESID] = OUT_NUM("loss_resid", "ideal - losses - speed gained, both stages (1.69)", "m/s", 1.0),
};

enum { SER_ASCENT, SER_LOSSES, SER_TARGETING, SER_HISTORY, NSER };

static const tl_series_def series[NSER] = {
    [SER_ASCENT] = {"ascent", "time histories of both stages", traj_cols, NC},
    [SER_LOSSES] = {"losses", "velocity losses (1.69)-(1.74) by stage", loss_cols, LNC},
    [SER_TARGETING] = {"targeting", "targeting iterates: Δϑ, ϑ̇2 and the misses", tgt_cols,
                       HNC},
    [SER_HISTORY] = {"history", "targeting iteration history", tl_tgt_history_cols,
                     TL_TGT_H_N},
};

/* ---- the vehicle ---------------------------------------------------- */

/* Targeting tolerances (issue 5: 10 m, 0.001 deg); the lab's own for the
 * verdict are TL_LAB1_TOL_H, TL_LAB1_TOL_THM (L769: 5 km, 5 deg). */
#define TOL_H 10.0
#define TOL_THM (0.001 * TL_DEG2RAD)
/* The solver aims at 1/100 of the tolerances. */
#define FNORM_TOL 0.01

/* The vehicle of the lab's table row (models/ascent_model.h). */
static void vehicle_from_params(const double *si, tl_asc_vehicle *v)
{
    tl_asc_design d = {
        .n01 = si[P_N01], .m01 = si[P_M01], .isp1 = si[P_ISP1], .muk1 = si[P_MUK1],
        .lambda = si[P_LAMBDA], .n02 = si[P_N02], .isp2 = si[P_ISP2], .h_star = si[P_H],
        .S = si[P_S], .cx = si[P_CX], .thk1 = si[P_THK1], .t1 = si[P_T1], .rbar = si[P_RBAR],
        .gravity = (tl_asc_gravity)(int)si[P_GMODEL],
    };
    tl_asc_vehicle_init(v, &d);
}

/* ---- runs ----------------------------------------------------------- */

/* The time histories: one row a sample, the losses so far continued from
 * the stage-1 totals on stage 2. */
typedef struct sampler {
    tl_series *s;
    const tl_asc_vehicle *v;
    double base[5]; /* stage-1 totals: ideal, grav, drag, press, steer */
} sampler;

static void point_row(const tl_asc_point *p, const double *y, const sampler *sm, double *row)
{
    const tl_asc_vehicle *v = sm->v;
    row[C_T] = p->t;
    row[C_STAGE] = p->stage;
    row[C_M] = p->m;
    row[C_PITCH] = p->pitch;
    row[C_THETA] = p->theta;
    row[C_THETA_M] = p->theta_m;
    row[C_ALPHA] = p->alpha;
    row[C_V] = p->V;
    row[C_VDOT] = p->Vdot;
    row[C_VX] = p->Vx;
    row[C_VY] = p->Vy;
    row[C_H] = p->h;
    row[C_L] = p->L;
    row[C_X] = p->x;
    row[C_Y] = p->y;
    row[C_BETA] = p->beta;
    row[C_G] = p->g;
    row[C_Q] = p->q;
    row[C_P] = p->P;
    if (p->stage == 1) {
        row[C_IDEAL] = v->in.isp1 * log(v->in.m01 / p->m); /* (1.70) */
        row[C_JG] = y[TL_ASC_S1_JG];
        row[C_JX] = y[TL_ASC_S1_JX];
        row[C_JP] = y[TL_ASC_S1_JP];
        row[C_JA] = 0.0;
    } else {
        row[C_IDEAL] = sm->base[0] + v->in.isp2 * log(v->m02 / p->m); /* (1.70) */
        row[C_JG] = sm->base[1] + y[TL_ASC_S2_JG];
        row[C_JX] = sm->base[2];
        row[C_JP] = sm->base[3];
        row[C_JA] = sm->base[4] + y[TL_ASC_S2_JA];
    }
}

static tl_status sample_row(const tl_asc_point *p, const double *y, void *ctx)
{
    sampler *sm = ctx;
    double row[NC];
    /* the end of one segment is the start of the next: one row */
    tl_series *s = sm->s;
    if (s->nrows > 0 && tl_series_get(s, s->nrows - 1, C_T) == p->t &&
        tl_series_get(s, s->nrows - 1, C_STAGE) == p->stage)
        return TL_OK;
    point_row(p, y, sm, row);
    return tl_series_append(s, row);
}

/* How the run integrates: the method's ODE solver, its RK4 step, and the
 * progress of the whole run (see run()). */
static void integ_init(const tl_run_opts *opts, const double *si, const tl_progress *pg,
                       tl_asc_integ *in)
{
    *in = (tl_asc_integ){
        .method = opts->method == TL_METHOD_BOOK ? TL_ODE_RK4 : TL_ODE_CVODE,
        .rk4_step = si[P_DT],
        .out_step = si[P_STEP],
        .progress = pg,
        .frac_lo = 0.0,
        .frac_hi = 1.0,
        .iteration = 0,
        .functional = NAN,
    };
}

/* ---- targeting ---------------------------------------------------------- */

/* F = (h - h*, theta_m) at V = V*, scaled so that 1 is the tolerance. */
static const double fscale[2] = {1.0 / TOL_H, 1.0 / TOL_THM};
static const double xscale[2] = {10.0, 500.0};

/* The targeting searches pitch programs whose stage-2 start points
 * forward (|vartheta_k1 + dvartheta| <= 90 deg) with |vartheta2'| <= 0.05
 * rad/s; outside, F is undefined for the solvers. */
#define RATE2_MAX 0.05

typedef struct target_ctx {
    const tl_asc_vehicle *v;
    const double *y1;     /* the stage-1 end state */
    tl_asc_integ in;      /* stage-2 runs: no samples */
    double lo[2], hi[2];  /* the box of (dtheta, rate2) */
    tl_tgt tg;            /* the solver's state (optim/targeting.h) */
    tl_series *table;     /* the targeting table (tgt_cols) */
    long nfev;
} target_ctx;

static int in_domain(const tl_asc_vehicle *v, const double *x)
{
    return fabs(v->in.thk1 + x[0]) <= 0.5 * TL_PI && fabs(x[1]) <= RATE2_MAX;
}

/* Distance (in the scaled x) of x from the edge of the domain. */
static double domain_margin(const tl_asc_vehicle *v, const double *x)
{
    double a = (0.5 * TL_PI - fabs(v->in.thk1 + x[0])) * xscale[0];
    double b = (RATE2_MAX - fabs(x[1])) * xscale[1];
    return fmin(a, b);
}

/* The targeting system (1.60): F = (h - h*, theta_m) where stage 2 with
 * the program x = (dtheta, rate2) reaches V = V*. */
static int target_fn(const double *x, double *F, void *user)
{
    target_ctx *tc = user;
    tl_asc_stage2_end e;
    tl_asc_program pr = {x[0], x[1]};
    if (!in_domain(tc->v, x))
        return 1;
    tc->nfev++;
    tl_asc_integ in = tc->in;
    in.iteration = tc->tg.iter;
    in.functional = tc->tg.last_fnorm;
    if (tl_asc_run_stage2(tc->v, tc->y1, &pr, &in, NULL, NULL, &e, &tc->tg.err) != TL_OK) {
        if (tc->tg.err.code != TL_ECANCEL)
            tc->tg.err.code = TL_ESOLVER;
        return -1;
    }
    if (e.kind != TL_ASC_END_VSTAR)
        return 1; /* F undefined: V* is not reached */
    F[0] = e.p.h - tc->v->in.h_star;
    F[1] = e.p.theta_m;
    return 0;
}

/* Each accepted iterate: a row of the targeting table. */
static int table_row(void *ctx, long iteration, const double *x, const double *F)
{
    target_ctx *tc = ctx;
    double row[HNC] = {(double)iteration, x[0], x[1], F[0], F[1], tl_tgt_fnorm(&tc->tg, F)};
    return tl_series_append(tc->table, row) != TL_OK;
}

typedef enum target_kind {
    TGT_MANUAL, TGT_NEWTON, TGT_SEARCH, TGT_MISS_EDGE, TGT_MISS_LOCAL, TGT_NOVSTAR
} target_kind;

typedef struct target_out {
    target_kind kind;
    double x[2], F[2];
    int have_F;
    long iter, nfev; /* history rows and stage-2 runs */
} target_out;

/* Keeps x as the best point so far if its miss is the smallest. */
static void keep_best(const tl_tgt *tg, target_out *out, const double x[2], const double F[2])
{
    if (!out->have_F || tl_tgt_phi(tg, F) < tl_tgt_phi(tg, out->F)) {
        out->x[0] = x[0], out->x[1] = x[1], out->F[0] = F[0], out->F[1] = F[1];
        out->have_F = 1;
    }
}

/* The search after a failed Newton solve: the miss on a grid over and
 * beyond the guide ranges (L891), then LM from the best few points (and
 * from Newton's best point). */
static void target_search(target_ctx *tc, target_out *out)
{
    static const double dth[] = {-0.3, -0.1, 0.0, 0.1, 0.2, 0.3, 0.5, 0.8, 1.1};
    static const double rt[] = {-0.001, 0.0, 0.001, 0.002, 0.003, 0.005};
    enum { ND = sizeof dth / sizeof dth[0], NR = sizeof rt / sizeof rt[0], NBEST = 4 };
    tl_tgt *tg = &tc->tg;
    double gx[ND * NR + 1][2], gn[ND * NR + 1];
    int ng = 0;
    for (size_t i = 0; i < ND; i++)
        for (size_t j = 0; j < NR && !tg->stop; j++) {
            double x[2] = {dth[i], rt[j]}, F[2];
            if (tl_tgt_eval(tg, x, F) != 0)
                continue;
            gx[ng][0] = x[0], gx[ng][1] = x[1], gn[ng++] = tl_tgt_phi(tg, F);
        }
    if (out->have_F)
        gx[ng][0] = out->x[0], gx[ng][1] = out->x[1], gn[ng++] = tl_tgt_phi(tg, out->F);
    for (int k = 0; k < NBEST && k < ng && !tg->stop; k++) {
        int b = k; /* selection: the k-th best grid point */
        for (int i = k + 1; i < ng; i++)
            if (gn[i] < gn[b])
                b = i;
        double tx0 = gx[k][0], tx1 = gx[k][1], tn = gn[k];
        gx[k][0] = gx[b][0], gx[k][1] = gx[b][1], gn[k] = gn[b];
        gx[b][0] = tx0, gx[b][1] = tx1, gn[b] = tn;
        double x[2] = {gx[k][0], gx[k][1]}, F[2];
        if (!tl_tgt_lm(tg, x, F, 60) || tg->stop)
            continue;
        keep_best(tg, out, x, F);
        if (tl_tgt_fnorm(tg, out->F) <= FNORM_TOL)
            break;
    }
}

/* Newton (KINSOL, or nlsolve's own damped Newton for the book method) from
 * x0. Returns 1 on convergence, 0 if not, -1 on a solver failure or a
 * cancel (tc->tg.err set). */
static int newton_from(target_ctx *tc, const double x0[2], target_out *out)
{
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    o.method = tc->in.method == TL_ODE_RK4 ? TL_NL_NEWTON : TL_NL_KINSOL;
    o.fnormtol = FNORM_TOL;
    o.scsteptol = 1e-13;
    o.max_iter = 50;
    o.relfunc = 1e-10;
    double x[2], F[2];
    int defined;
    int r = tl_tgt_newton(&tc->tg, x0, &o, x, F, &defined);
    if (r < 0)
        return -1;
    if (defined)
        keep_best(&tc->tg, out, x, F);
    return r;
}

/* Targeting: Newton from the entered values; if the vehicle does not reach
 * V* there, Newton again from the first larger pitch increment (steps of
 * 0.1 rad) where it does; then the search of target_search(). */
static tl_status target(target_ctx *tc, const double x0[2], target_out *out)
{
    tl_tgt *tg = &tc->tg;
    double F[2];
    out->have_F = 0;
    int r = newton_from(tc, x0, out);
    if (r < 0)
        return tg->err.code;
    if (r > 0) {
        out->kind = TGT_NEWTON;
        return TL_OK;
    }
    if (tl_tgt_lookup(tg, x0, F) != 0 && !tg->stop) {
        for (double x[2] = {x0[0] + 0.1, x0[1]}; in_domain(tc->v, x) && !tg->stop;
             x[0] += 0.1) {
            if (tl_tgt_eval(tg, x, F) != 0)
                continue;
            if ((r = newton_from(tc, x, out)) < 0)
                return tg->err.code;
            break;
        }
    }
    if (r == 0 && !tg->stop)
        target_search(tc, out);
    if (tg->stop)
        return tg->err.code;
    if (!out->have_F)
        out->kind = TGT_NOVSTAR;
    else if (tl_tgt_fnorm(tg, out->F) <= FNORM_TOL)
        out->kind = TGT_SEARCH;
    else
        out->kind = domain_margin(tc->v, out->x) < 1e-3 ? TGT_MISS_EDGE : TGT_MISS_LOCAL;
    return TL_OK;
}

/* ---- results ------------------------------------------------------------ */

typedef struct losses {
    double ideal, grav, drag, press, steer, dv;
} losses;

static tl_status add_loss_row(tl_series *s, int stage, const losses *l)
{
    double sum = l->grav + l->drag + l->press + l->steer;
    double row[LNC] = {stage, l->ideal, l->grav, l->drag, l->press, l->steer, sum, l->dv,
                       l->ideal - sum - l->dv};
    return tl_series_append(s, row);
}

/* The terms of (1.69) per stage: ideal velocity (1.70), the losses
 * (1.71)-(1.74) and the speed gained. */
static void stage_losses(const tl_asc_vehicle *v, const double *y1, const tl_asc_stage2_end *e2,
                         losses *l1, losses *l2, losses *lt)
{
    tl_asc_point p1;
    tl_asc_eval1(v, v->tk1, y1, &p1);
    *l1 = (losses){v->in.isp1 * log(1.0 / v->in.muk1), y1[TL_ASC_S1_JG], y1[TL_ASC_S1_JX],
                   y1[TL_ASC_S1_JP], 0.0, p1.V};
    *l2 = (losses){v->in.isp2 * log(v->m02 / e2->p.m), e2->y[TL_ASC_S2_JG], 0.0, 0.0,
                   e2->y[TL_ASC_S2_JA], e2->p.V - p1.V};
    *lt = (losses){l1->ideal + l2->ideal, l1->grav + l2->grav, l1->drag, l1->press,
                   l2->steer, l1->dv + l2->dv};
}

static void summarise_losses(tl_result *res, const losses *l1, const losses *l2,
                             const losses *lt)
{
    tl_result_set(res, O_IDEAL1, l1->ideal);
    tl_result_set(res, O_GRAV1, l1->grav);
    tl_result_set(res, O_DRAG1, l1->drag);
    tl_result_set(res, O_PRESS1, l1->press);
    tl_result_set(res, O_IDEAL2, l2->ideal);
    tl_result_set(res, O_GRAV2, l2->grav);
    tl_result_set(res, O_STEER2, l2->steer);
    tl_result_set(res, O_IDEAL, lt->ideal);
    tl_result_set(res, O_LOSSES, lt->grav + lt->drag + lt->press + lt->steer);
    tl_result_set(res, O_LOSS_RESID,
                  lt->ideal - lt->grav - lt->drag - lt->press - lt->steer - lt->dv);
}

static const char *end_text(tl_asc_end k)
{
    switch (k) {
    case TL_ASC_END_VSTAR: return TL_N_("V = V* (1.59)");
    case TL_ASC_END_GROUND: return TL_N_("the vehicle fell back to h = 0 before V = V*");
    /* xgettext:no-c-format */
    default: return TL_N_("stage 2 burned down to 1% of m02 before V = V*");
    }
}

static const char *target_text(target_kind k)
{
    switch (k) {
    case TGT_MANUAL: return TL_N_("manual: Δϑ and ϑ̇2 as entered");
    case TGT_NEWTON: return TL_N_("converged (Newton)");
    case TGT_SEARCH:
        return TL_N_("converged (Newton failed from the entered values; found by a search)");
    case TGT_MISS_EDGE:
        return TL_N_("not reached: the closest approach (least (Δh/10 m)² + (θ_m/0.001°)²) is at "
               "the edge of the programs searched (stage 2 starting straight up, ϑ_k1 + Δϑ = "
               "90°, or |ϑ̇2| = 0.05 rad/s): with the program (1.66) this vehicle cannot reach "
               "h* with θ_m = 0 at V = V*; a steeper stage 1 (a larger ϑ_k1) may");
    case TGT_MISS_LOCAL:
        return TL_N_("not reached: the closest approach (least (Δh/10 m)² + (θ_m/0.001°)²) is a "
               "local minimum of the miss; no Δϑ, ϑ̇2 with h = h* and θ_m = 0 at V = V* was "
               "found");
    default: return TL_N_("not reached: no Δϑ, ϑ̇2 tried lets stage 2 reach V = V*");
    }
}

/* The summary. */
static void summarise(tl_result *res, const tl_asc_vehicle *v, const double *y1,
                      const tl_asc_stage2_end *e2, const double x[2], const target_out *tg,
                      const tl_series *s)
{
    double qmax = 0;
    for (size_t r = 0; r < s->nrows; r++)
        qmax = fmax(qmax, tl_series_get(s, r, C_Q));
    tl_asc_point p1;
    tl_asc_eval1(v, v->tk1, y1, &p1);
    const tl_asc_point *p2 = &e2->p;
    double dh = p2->h - v->in.h_star;
    tl_result_set_bool(res, O_HIT, e2->kind == TL_ASC_END_VSTAR && fabs(dh) <= TOL_H &&
                                       fabs(p2->theta_m) <= TOL_THM);
    tl_result_set_bool(res, O_IN_LAB_TOL, e2->kind == TL_ASC_END_VSTAR &&
                                              fabs(dh) <= TL_LAB1_TOL_H &&
                                              fabs(p2->theta_m) <= TL_LAB1_TOL_THM);
    tl_result_set_text(res, O_TARGETING, target_text(tg->kind));
    tl_result_set(res, O_DH, dh);
    tl_result_set(res, O_THETA_M_K2, p2->theta_m);
    tl_result_set(res, O_DTHETA, x[0]);
    tl_result_set(res, O_RATE2, x[1]);
    if (tg->kind != TGT_MANUAL) {
        tl_result_set(res, O_ITERATIONS, (double)tg->iter);
        tl_result_set(res, O_EVALUATIONS, (double)tg->nfev);
    }
    tl_result_set_text(res, O_END, end_text(e2->kind));
    tl_result_set(res, O_V_STAR, v->V_star);
    tl_result_set(res, O_T_K2, e2->t);
    tl_result_set(res, O_V_K2, p2->V);
    tl_result_set(res, O_H_K2, p2->h);
    tl_result_set(res, O_L_K2, p2->L);
    tl_result_set(res, O_M_K2, p2->m);
    tl_result_set(res, O_MUK2, p2->m / v->m02);
    tl_result_set(res, O_VX_K2, p2->Vx);
    tl_result_set(res, O_VY_K2, p2->Vy);
    tl_result_set(res, O_THETA_K2, p2->theta);
    tl_result_set(res, O_PITCH_K2, p2->pitch);
    tl_result_set(res, O_V_K1, p1.V);
    tl_result_set(res, O_THETA_M_K1, p1.theta_m);
    tl_result_set(res, O_H_K1, p1.h);
    tl_result_set(res, O_L_K1, p1.L);
    tl_result_set(res, O_Q_MAX, qmax);
    tl_result_set(res, O_T_K1, v->tk1);
    tl_result_set(res, O_P1, v->P1);
    tl_result_set(res, O_MDOT1, v->mdot1);
    tl_result_set(res, O_M02, v->m02);
    tl_result_set(res, O_P2, v->P2);
    tl_result_set(res, O_MDOT2, v->mdot2);
}

/* The work of a run, bounded before it (issue 14): the flight lasts at
 * most t_k1 + t2max (stage 2 burnt down to 1% of m02), sampled every step
 * seconds and, by the book method, integrated in RK4 steps of dt. */
static tl_status check_work(const double *si, const tl_asc_vehicle *v, tl_error *err)
{
    double T = v->tk1 + v->t2max;
    double rows = tl_work_points(T, si[P_STEP]);
    double steps = fmax(tl_work_points(v->tk1, si[P_DT]), tl_work_points(v->t2max, si[P_DT]));
    if (rows > TL_WORK_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "step = %g s over a flight of up to %.4g s (stage 1 t_k1 = %.4g s, "
                            "stage 2 up to %.4g s from n02 = %g, isp2 = %g m/s) gives %.3g rows "
                            "of the time history, more than %g: take step at least %.3g s or a larger n02",
                            si[P_STEP], T, v->tk1, v->t2max, si[P_N02], si[P_ISP2], rows,
                            TL_WORK_MAX_ROWS, T / (TL_WORK_MAX_ROWS - 1.0));
    if (steps > TL_WORK_MAX_STEPS)
        return tl_error_set(err, TL_EINVAL,
                            "dt = %g s over a stage of up to %.4g s (stage 1 t_k1 = %.4g s, "
                            "stage 2 up to %.4g s from n02 = %g, isp2 = %g m/s) gives %.3g RK4 "
                            "steps of the book method, more than %g: take dt at least %.3g s or a larger n02",
                            si[P_DT], fmax(v->tk1, v->t2max), v->tk1, v->t2max, si[P_N02],
                            si[P_ISP2], steps, TL_WORK_MAX_STEPS,
                            fmax(v->tk1, v->t2max) / (TL_WORK_MAX_STEPS - 1.0));
    return TL_OK;
}

static tl_status check(const double *si, tl_error *err)
{
    tl_asc_vehicle v;
    vehicle_from_params(si, &v);
    if (si[P_LAMBDA] >= si[P_MUK1])
        return tl_error_set(err, TL_EINVAL,
                            "lambda = %g must be less than muk1 = %g: stage 2 (λ m01 = %.6g t) "
                            "would be heavier than the whole vehicle at the end of the stage 1 "
                            "burn (μ_k1 m01 = %.6g t)",
                            si[P_LAMBDA], si[P_MUK1], v.m02 / 1e3, v.mk1 / 1e3);
    double tw = si[P_N01] * (1.0 - si[P_RBAR]);
    if (tw <= 1.0)
        return tl_error_set(err, TL_EINVAL,
                            "n01 = %g: the thrust-to-weight ratio at lift-off n01 (1 - rbar) = "
                            "%g must exceed 1, or the vehicle cannot leave the pad",
                            si[P_N01], tw);
    if (v.in.t1 >= v.tk1)
        return tl_error_set(err, TL_EINVAL,
                            "t1 = %g s must be shorter than the stage 1 burn t_k1 = "
                            "I1 (1 - μ_k1)/(n01 g0) = %.6g s",
                            v.in.t1, v.tk1);
    return check_work(si, &v, err);
}

static tl_status fail_err(tl_result *res, const tl_error *err)
{
    tl_error e = *err;
    if (!e.code)
        e.code = TL_ESOLVER;
    return tl_result_fail_error(res, &e);
}

/* The targeting from the entered (dtheta, rate2): its table goes into the
 * series, its iteration history into res->history. */
static tl_status do_target(const tl_asc_vehicle *v, const double *y1, const tl_asc_integ *in,
                           const double *si, tl_result *res, double x[2], target_out *out)
{
    target_ctx ctx = {.v = v, .y1 = y1, .in = *in};
    target_ctx *tc = &ctx;
    tc->in.out_step = 0.0;
    tc->table = tl_result_new_series(res, &series[SER_TARGETING]);
    if (!tc->table)
        return res->status;
    res->history = tl_series_new(series[SER_HISTORY].name, series[SER_HISTORY].cols,
                                 series[SER_HISTORY].ncols);
    if (!res->history)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tc->lo[0] = -0.5 * TL_PI - v->in.thk1, tc->hi[0] = 0.5 * TL_PI - v->in.thk1;
    tc->lo[1] = -RATE2_MAX, tc->hi[1] = RATE2_MAX;
    tl_tgt_init(&tc->tg, 2, target_fn, tc, xscale, fscale, tc->lo, tc->hi, FNORM_TOL);
    tc->tg.active = 1u; /* on the edge of dtheta, only the rate moves */
    tc->tg.progress = *in->progress;
    tc->tg.history = res->history;
    tc->tg.iterate = table_row;
    tc->tg.iterate_ctx = tc;
    double x0[2] = {si[P_DTHETA], si[P_RATE2]};
    tl_status st = target(tc, x0, out);
    if (st != TL_OK)
        return fail_err(res, &tc->tg.err);
    if (out->have_F) {
        x[0] = out->x[0];
        x[1] = out->x[1];
    }
    out->iter = tc->tg.iter;
    out->nfev = tc->nfev;
    return TL_OK;
}

/* The final stage-2 run after a targeting reports the targeting's last
 * iteration and miss. */
static void final_progress(const tl_result *res, const target_out *tg, tl_asc_integ *in)
{
    const tl_series *h = res->history;
    in->iteration = tg->iter;
    in->functional = h && h->nrows ? tl_series_get(h, h->nrows - 1, TL_TGT_H_FUNCTIONAL) : NAN;
}

/* Progress (tl_asc_integ): without targeting the length of the run is
 * known, stage 1 is the first half of the bar (by time) and stage 2 the
 * second (by speed); with it, every integration (stage 1, each stage-2 run
 * of the targeting, the final one) reports its own fraction, with the
 * targeting's iteration number and miss. */
static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_asc_vehicle v;
    vehicle_from_params(si, &v);
    tl_progress pg = {opts->progress, opts->progress_ctx};
    tl_asc_integ in;
    integ_init(opts, si, &pg, &in);
    in.stats = &res->stats;
    int targeting = si[P_TARGET] != 0;
    res->method = opts->method == TL_METHOD_BOOK
                      ? "book: RK4 with a fixed step, targeting by the own damped Newton"
                      : "accurate: CVODE (rtol 1e-10), targeting by KINSOL";
    tl_series *s = tl_result_new_series(res, &series[SER_ASCENT]);
    tl_series *ls = s ? tl_result_new_series(res, &series[SER_LOSSES]) : NULL;
    if (!ls)
        return res->status;
    tl_error err;
    double y1[TL_ASC_S1_N];
    sampler sm = {.s = s, .v = &v};
    if (!targeting)
        in.frac_hi = 0.5;
    if (tl_asc_run_stage1(&v, &in, sample_row, &sm, y1, &err) != TL_OK)
        return fail_err(res, &err);
    tl_asc_point p1;
    tl_asc_eval1(&v, v.tk1, y1, &p1);
    if (p1.V >= v.V_star)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "stage 1 ends at V = %.1f m/s, already above V* = %.1f m/s",
                              p1.V, v.V_star);
    double x[2] = {si[P_DTHETA], si[P_RATE2]};
    target_out tg = {.kind = TGT_MANUAL};
    if (targeting && do_target(&v, y1, &in, si, res, x, &tg) != TL_OK)
        return res->status;
    sm.base[0] = v.in.isp1 * log(1.0 / v.in.muk1);
    sm.base[1] = y1[TL_ASC_S1_JG];
    sm.base[2] = y1[TL_ASC_S1_JX];
    sm.base[3] = y1[TL_ASC_S1_JP];
    sm.base[4] = 0.0;
    if (!targeting)
        in.frac_lo = 0.5, in.frac_hi = 1.0;
    else
        final_progress(res, &tg, &in);
    tl_asc_stage2_end e2;
    tl_asc_program pr = {x[0], x[1]};
    if (tl_asc_run_stage2(&v, y1, &pr, &in, sample_row, &sm, &e2, &err) != TL_OK)
        return fail_err(res, &err);
    summarise(res, &v, y1, &e2, x, &tg, s);
    losses l1, l2, lt;
    stage_losses(&v, y1, &e2, &l1, &l2, &lt);
    summarise_losses(res, &l1, &l2, &lt);
    if (add_loss_row(ls, 1, &l1) != TL_OK || add_loss_row(ls, 2, &l2) != TL_OK ||
        add_loss_row(ls, 3, &lt) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    double dh = e2.p.h - v.in.h_star, thm = e2.p.theta_m * TL_RAD2DEG;
    int missed = tg.kind == TGT_MISS_EDGE || tg.kind == TGT_MISS_LOCAL ||
                 tg.kind == TGT_NOVSTAR;
    if (missed || e2.kind != TL_ASC_END_VSTAR)
        tl_result_note(res, "%s; end: %s; Δh = %.3f km, θ_m = %.4f° at Δϑ = %.6f rad, ϑ̇2 = %.7f rad/s",
                 missed ? "target NOT reached (closest approach; see 'targeting')"
                        : target_text(tg.kind),
                 end_text(e2.kind), dh / 1e3, thm, x[0], x[1]);
    else
        tl_result_note(res, "%s: Δh = %.3g m, θ_m = %.3g° at Δϑ = %.6f rad, ϑ̇2 = %.7f rad/s",
                 target_text(tg.kind), dh, thm, x[0], x[1]);
    return TL_OK;
}

/* ---- figures ------------------------------------------------------------- */

#define SEP_MARK {"t_k1", "stage separation", NULL, NULL, NULL, 0}

static const tl_figure_def figures[] = {
    {.id = "pitch",
     .title = "Pitch program ϑ(t) (Fig. 1.8-1.9)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "angle",
     .ncurves = 2,
     .curves = {{"ascent", "t", "pitch", "pitch ϑ", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"ascent", "t", "theta", "flight-path angle θ", 0, TL_CURVE_DASHED, NULL, NULL,
                 NULL, NULL, NULL, NULL}},
     .nmarks = 1,
     .marks = {SEP_MARK}},
    {.id = "altitude",
     .title = "Altitude h(t)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "altitude h",
     .ncurves = 1,
     .curves = {{"ascent", "t", "h", "h", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .nmarks = 1,
     .marks = {SEP_MARK}},
    {.id = "speed",
     .title = "Speed V(t) and acceleration",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "speed V",
     .y2label = "dV/dt",
     .ncurves = 2,
     .curves = {{"ascent", "t", "V", "V", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL},
                {"ascent", "t", "Vdot", "dV/dt", 1, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL}},
     .nmarks = 1,
     .marks = {SEP_MARK},
     .threshold = "V_star"},
    {.id = "angles",
     .title = "Flight-path angles θ and θ_m",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "angle",
     .ncurves = 3,
     .curves = {{"ascent", "t", "theta", "θ", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL},
                {"ascent", "t", "theta_m", "θ_m", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"ascent", "t", "pitch", "ϑ", 0, TL_CURVE_DASHED, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .nmarks = 1,
     .marks = {SEP_MARK}},
    {.id = "mass",
     .title = "Mass m(t)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "mass m",
     .ncurves = 1,
     .curves = {{"ascent", "t", "m", "m", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .nmarks = 1,
     .marks = {SEP_MARK}},
    {.id = "trajectory",
     .title = "Trajectory h(L)",
     .kind = TL_FIG_LINE,
     .xlabel = "range L",
     .ylabel = "altitude h",
     .ncurves = 1,
     .curves = {{"ascent", "L", "h", "h(L)", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .nmarks = 1,
     .marks = {{"L_k1", "stage separation", "h_k1", NULL, NULL, 0}}},
    {.id = "velocity",
     .title = "Ideal velocity (1.70) and speed gained, by stage",
     .kind = TL_FIG_BARS,
     .xlabel = "stage",
     .ylabel = "velocity",
     .ncurves = 2,
     .curves = {{.series = "losses", .x = "stage", .y = "ideal", .label = "ideal (1.70)"},
                {.series = "losses", .x = "stage", .y = "dv", .label = "speed gained"}},
     .categories = {"stage 1", "stage 2", "both stages"}},
    {.id = "losses",
     .title = "Velocity losses (1.69)-(1.74), by stage",
     .kind = TL_FIG_BARS,
     .xlabel = "stage",
     .ylabel = "velocity loss",
     .ncurves = 4,
     .curves = {{.series = "losses", .x = "stage", .y = "gravity", .label = "gravity (1.73)"},
                {.series = "losses", .x = "stage", .y = "drag", .label = "drag (1.74)"},
                {.series = "losses", .x = "stage", .y = "pressure", .label = "thrust-altitude (1.72)"},
                {.series = "losses", .x = "stage", .y = "steering", .label = "steering (1.71)"}},
     .categories = {"stage 1", "stage 2", "both stages"}},
};

/* What the lab's report must contain: the end of each stage, the final Δϑ and ϑ̇2 of the targeting (PART 6, LAB 1). */
static const char *const report_items[] = {
    "P1", "mdot1", "t_k1", "V_k1", "theta_m_k1", "h_k1", "L_k1", "m02", "P2", "mdot2",
    "t_k2", "V_k2", "theta_k2", "h_k2", "L_k2", "m_k2", "dtheta", "rate2", "dh",
    "theta_m_k2", "iterations", "hit",
};

const tl_problem tl_problem_ascent = {
    .id = "ascent",
    .chapter = 1,
    .section = "1.5",
    .kind = "lab",
    .title = "Powered ascent of a two-stage launch vehicle",
    .title_ru = "Расчет активного участка траектории ракеты-носителя",
    .about = "Stage 1: constant thrust P1 = n01 g0 m01, burn time t_k1 = I1 (1 - μ_k1)/(n01 g0), "
             "gravity turn with the pitch program (1.62), drag C_x ρ V²/2 S with the "
             "exponential atmosphere (1.64), gravity (1.54), equations (1.63) with (1.48), "
             "(1.53)-(1.55). Stage 2: m02 = λ m01, P2 = n02 g0 m02, no drag, the launch-frame "
             "equations (1.58), pitch (1.66) ϑ = ϑ_k1 + Δϑ - ϑ̇2 (t - t_k1), angles (1.67); "
             "cutoff where V = V* = sqrt(μ/(R + h*)) (1.59), found as an event. Gravity term: "
             "(1.63) prints g sin θ; here both stages use the gravity component along the "
             "velocity, g sin θ_m with θ_m = θ + β (as in (1.57) and (1.58)); gmodel = 2 (flat "
             "field of section 1.3) gives the printed g sin θ. Targeting (target = 1) solves for Δϑ "
             "and ϑ̇2 so that h = h* and θ_m = 0 at V = V* (1.60) to 10 m and 0.001°, by "
             "Newton from the entered values and then a search beyond the guide ranges "
             "(Δϑ -0.1...0.3 rad, ϑ̇2 0.001...0.003 rad/s); when it cannot, the closest "
             "approach is shown. target = 0: the misses of the entered Δϑ, ϑ̇2 against the "
             "lab's tolerances (5 km, 5°). Losses (1.69)-(1.74) per stage and in total: "
             "ideal velocity minus the gravity, drag, thrust-altitude and steering losses "
             "equals the speed reached (series 'losses').",
    .params = params,
    .nparams = NP,
    .variant_file = "ascent.csv",
    .check = check,
    .run = run,
    TL_METHODS_STANDARD,
    .outputs = outputs,
    .noutputs = NO,
    .series = series,
    .nseries = NSER,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .report_items = report_items,
    .nreport_items = sizeof report_items / sizeof report_items[0],
    .report_print = 10.0, /* the book prints every 10 s */
};
