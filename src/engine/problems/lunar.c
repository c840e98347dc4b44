/* lunar: section 5.10 «Задача о выборе оптимальной программы управления
 * при посадке на Луну» (L4170-L4274): the minimum-fuel soft landing from a
 * descent orbit, in the Moon's central field.
 *
 * The frame Oxy has its origin on the surface under the start, x along the
 * motion, y up; states x1 = x, x2 = V_x, x3 = y, x4 = V_y, x5 = m; controls
 * u1 = cos ϑ, u2 = sin ϑ, u3 = ṁ (0 <= u3 <= ṁ_max (5.118)). The thrust
 * I u3 points backwards in x at the angle ϑ above the -x axis:
 *
 *   (5.115) x1' = x2;  x2' = -(I u3/x5) u1 - g x1/r;  x3' = x4;
 *           x4' = (I u3/x5) u2 - g (x3 + R_L)/r;  x5' = -u3,
 *           g = μ_L/r², r = sqrt(x1² + (x3 + R_L)²);
 *   (5.116) x1(t0) = 0, the rest from H0, V0, θ0, m0;
 *   (5.117) at the free t_k: r = R_L, x2 = x4 = 0.
 *
 * Method "exact" (the maximum principle, shooting): H (5.122) is maximal
 * for the thrust along the primer vector p = (λ2, λ4): -u1 = λ2/Λ,
 * u2 = λ4/Λ, Λ = |p|, and for u3 = ṁ_max where the switching function
 * S = I Λ/x5 - λ5 is positive, 0 where it is negative (the bang-bang of
 * (5.72)). The adjoint is the exact -∂H/∂x:
 *   λ1' = -(λ2 G11 + λ4 G12), λ3' = -(λ2 G12 + λ4 G22), λ2' = -λ1,
 *   λ4' = -λ3, λ5' = I u3 Λ/x5² (5.123 with x5² [corr]),
 * G = μ/r³ (3 r r^T/r² - E) the gravity gradient. The book's (5.123)
 * keeps only the values of G at x1 = 0 (G11 = -g/r, G12 = 0, G22 = 2g/r);
 * the landing flies about 1000 km, 0.58 R_L, where G12 and G11 are far
 * from them, so the exact G is used (parameter adjoint = book gives the
 * book's). The ends: λ5(t_k) = 1 (5.37), (λ1, λ3) along the radius at t_k
 * (λ1 (x3 + R_L) - λ3 x1 = 0: the transversality of the surface
 * constraint), H = 0 along the whole optimal motion (t_k free, (5.39)).
 *
 * The structure: coast to t_s, then full thrust to touchdown. On the
 * coast λ5 is constant, and S(t_s) = 0 fixes it; H = 0 at t_s then reads
 * λ1 x2 + λ3 x4 + λ2 g_x + λ4 g_y = 0 there (the thrust term is zero),
 * which gives λ1. With |p(t_s)| = 1, p(t_s) = (cos α, sin α), the
 * unknowns are z = (t_s, t_b, α, λ3(t_s)) (t_k = t_s + t_b) and the
 * equations V_x = V_y = 0, r = R_L and the transversality at t_k: Newton
 * (KINSOL) after Levenberg-Marquardt from a guess (optim/targeting.h).
 * The structure is then checked: S < 0 on the coast, S > 0 on the burn
 * (outputs S_coast_max, S_burn_min), and H(t_k) = 0 by the integration.
 *
 * Method "penalty" (the book's): the gradient method of section 5.4
 * (optim/gradient.h) on J = -x5 + w (x2² + x4²) (5.119) with the end
 * φ = x1² + x3² + 2 x3 R_L = 0 (5.120), μ from (5.49) and λ(t_k) from
 * (5.48) = (5.124), the adjoint above, the gradients (5.125)
 *   ∂H/∂ϑ = (I u3/x5)(λ2 u2 + λ4 u1),  ∂H/∂u3 = (I/x5)(-λ2 u1 + λ4 u2) - λ5.
 *
 * The thrust angle to the local horizon (Fig. 5.7): ϑ_г = ϑ - β with
 * sin β = x1/r, cos β = (x3 + R_L)/r (L4176).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "ode.h"
#include "optim/gradient.h"
#include "optim/iterlog.h"
#include "optim/targeting.h"
#include "problem.h"
#include "work.h"
#include "problems/lunar.h"

enum {
    P_H0, P_V0, P_TH0, P_M0, P_ISP, P_MDOT, P_W, P_MU, P_RL, P_ADJ, P_HU, P_ITER, P_STEP, NP
};
enum { M_EXACT, M_PENALTY, NM };
enum { ADJ_EXACT, ADJ_BOOK };

static const tl_choice adjoint_options[] = {
    {"exact", "exact gravity gradient", ADJ_EXACT},
    {"book", "the book's (5.123), x1, x3 << R_L", ADJ_BOOK},
};

static const tl_param_def params[NP] = {
    [P_H0] = {"h0", "altitude at the start", "H(t0)", "km", 1e3, 100, 0, 1000, TL_P_MIN_OPEN,
              NULL},
    [P_V0] = {"v0", "speed at the start", "V(t0)", "m/s", 1.0, 1600, 0, 3000, TL_P_MIN_OPEN,
              NULL},
    [P_TH0] = {"theta0", "flight-path angle at the start", "θ(t0)", "deg", TL_DEG2RAD, -5,
               -89, 0, 0, NULL, "the descent starts level or going down"},
    [P_M0] = {"m0", "mass at the start", "m(t0)", "kg", 1.0, 15000, 0, 1e6, TL_P_MIN_OPEN,
              NULL},
    [P_ISP] = {"isp", "specific impulse", "I_sp", "m/s", 1.0, 3000, 0, 5e4, TL_P_MIN_OPEN,
               NULL},
    [P_MDOT] = {"mdot_max", "largest mass flow (5.118)", "ṁ_max", "kg/s", 1.0, 20, 0, 1e4,
                TL_P_MIN_OPEN, NULL},
    [P_W] = {"w", "penalty weight of (5.119)", "w", "kg·s²/m²", 1.0, 0.01, 0, 1e6,
             TL_P_MIN_OPEN, NULL},
    [P_MU] = {"mu", "gravitational parameter of the Moon", "μ_M", "km³/s²", 1e9, 4902.65, 0,
              1e6, TL_P_MIN_OPEN, NULL},
    [P_RL] = {"r_moon", "radius of the Moon (as printed)", "R_M", "km", 1e3, 1736.7, 0, 1e5,
              TL_P_MIN_OPEN, NULL},
    [P_ADJ] = {"adjoint", "adjoint system", "λ'", "", 1.0, ADJ_EXACT, 0, 1, 0, NULL, NULL,
               TL_PK_CHOICE, adjoint_options, 2},
    [P_HU] = {"h_u", "penalty: control grid step", "h", "s", 1.0, 5, 0.5, 100, 0, NULL},
    [P_ITER] = {"max_iter", "penalty: iteration limit", "", "", 1.0, 400, 1, 5000,
                TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
    [P_STEP] = {"step", "output interval of the trajectory", "Δt", "s", 1.0, 5, 0, 1000,
                TL_P_MIN_OPEN, NULL},
};

static const tl_column traj_cols[] = {
    {"t", "time t", "s", 1.0},
    {"x", "x", "km", 1e3},
    {"Vx", "V_x", "m/s", 1.0},
    {"y", "y", "km", 1e3},
    {"Vy", "V_y", "m/s", 1.0},
    {"h", "altitude r - R_M", "km", 1e3},
    {"m", "mass m", "kg", 1.0},
    {"mdot", "mass flow ṁ", "kg/s", 1.0},
    {"u", "relative flow ū = ṁ/ṁ_max", "", 1.0},
    {"tg", "tan ϑ_h (thrust to the local horizon)", "", 1.0},
    {"S", "switching function I Λ/m - λ5", "", 1.0},
    {"V", "speed V", "m/s", 1.0},
};
enum { C_T, C_X, C_VX, C_Y, C_VY, C_H, C_M, C_MDOT, C_U, C_TG, C_S, C_V, NC };

enum {
    O_MK, O_FUEL, O_TK, O_TS, O_TB, O_VK, O_VXK, O_VYK, O_HK, O_RANGE, O_ITER, O_J, O_CONV,
    O_HAM, O_SCOAST, O_SBURN, O_DVID, O_JOPT, O_MOPT, O_VOPT, NO
};

static const tl_output_def outputs[NO] = {
    [O_MK] = TL_OUT("m_k", "final mass m(t_k)", "kg", 1.0),
    [O_FUEL] = TL_OUT("fuel", "fuel used m0 - m_k", "kg", 1.0),
    [O_TK] = TL_OUT("t_k", "touchdown time t_k", "s", 1.0),
    [O_TS] = TL_OUT("t_s", "engine on: switch time t_s", "s", 1.0),
    [O_TB] = TL_OUT("t_burn", "burn time (ṁ = ṁ_max equivalent)", "s", 1.0),
    [O_VK] = TL_OUT_MS("V_k", "touchdown speed |V(t_k)|"),
    [O_VXK] = TL_OUT_MS("Vx_k", "touchdown V_x"),
    [O_VYK] = TL_OUT_MS("Vy_k", "touchdown V_y"),
    [O_HK] = TL_OUT("h_k", "altitude at t_k (0: on the surface)", "m", 1.0),
    [O_RANGE] = TL_OUT_KM("range", "range along the surface R_M β(t_k)"),
    [O_ITER] = TL_OUT_PURE("iterations", "iterations"),
    [O_J] = TL_OUT("J", "functional J (5.119)", "kg", 1.0),
    [O_CONV] = TL_OUT_BOOL("converged", "converged"),
    [O_HAM] = TL_OUT_PURE("H_k", "H(t_k)/λ5(t_k) (0 for the optimum)"),
    [O_SCOAST] = TL_OUT_PURE("S_coast_max", "largest S on the coast (< 0: engine off right)"),
    [O_SBURN] = TL_OUT_PURE("S_burn_min", "smallest S on the burn (> 0: full thrust right)"),
    [O_DVID] = TL_OUT_MS("dv_ideal", "ideal velocity I ln(m0/m_k)"),
    [O_JOPT] = TL_OUT("J_opt", "optimum of (5.119) by the maximum principle: J", "kg", 1.0),
    [O_MOPT] = TL_OUT("m_k_opt", "optimum of (5.119): final mass", "kg", 1.0),
    [O_VOPT] = TL_OUT_MS("V_k_opt", "optimum of (5.119): touchdown speed"),
};

/* The history is res->history; the figures read only res->series, so the
 * run also copies it into "iterations" for the figure of J(iteration). */
enum { SER_TRAJ, SER_ITER, SER_HISTORY, NSER };
static const tl_series_def series[NSER] = {
    [SER_TRAJ] = {"landing", "the landing: state, control, switching function", traj_cols, NC},
    [SER_ITER] = {"iterations", "the iterates (a copy of the history)", tl_iterlog_cols,
                  TL_IL_N},
    [SER_HISTORY] = {"history", "iteration history", tl_iterlog_cols, TL_IL_N},
};

static tl_status copy_history(tl_result *res)
{
    if (res->status != TL_OK)
        return res->status;
    tl_series *s = tl_result_new_series(res, &series[SER_ITER]);
    if (!s)
        return res->status;
    const tl_series *h = res->history;
    for (size_t r = 0; r < h->nrows; r++)
        if (tl_series_append(s, h->data + r * h->ncols) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const tl_method_def methods[NM] = {
    [M_EXACT] = {"exact", "exact: maximum principle, shooting (coast, full thrust)"},
    [M_PENALTY] = {"penalty", "book: penalty (5.119), gradient method (5.4)"},
};

/* ---- the model ----------------------------------------------------------- */


static void lunar_from(const double *si, lunar *L)
{
    L->mu = si[P_MU];
    L->R = si[P_RL];
    L->I = si[P_ISP];
    L->mdot_max = si[P_MDOT];
    L->m0 = si[P_M0];
    L->w = si[P_W];
    L->book_adjoint = (int)si[P_ADJ] == ADJ_BOOK;
    double th = si[P_TH0];
    L->x0[0] = 0.0;
    L->x0[1] = si[P_V0] * cos(th);
    L->x0[2] = si[P_H0];
    L->x0[3] = si[P_V0] * sin(th);
    L->x0[4] = si[P_M0];
}

/* The central field of (5.115): the acceleration g_x = -g x1/r,
 * g_y = -g (x3 + R_L)/r and its gradient G = ∂g/∂(x1, x3) (G11, G12, G22),
 * exact or the book's values at x1 = 0 (5.123). Returns r. */
static double field(const lunar *L, const double *x, double *ga, double *G)
{
    double X = x[0], Y = x[2] + L->R;
    double r2 = X * X + Y * Y, r = sqrt(r2), k = L->mu / (r2 * r);
    ga[0] = -k * X;
    ga[1] = -k * Y;
    if (G) {
        if (L->book_adjoint) {
            G[0] = -k, G[1] = 0.0, G[2] = 2.0 * k; /* g/r = μ/r³ */
        } else {
            G[0] = k * (3.0 * X * X / r2 - 1.0);
            G[1] = k * 3.0 * X * Y / r2;
            G[2] = k * (3.0 * Y * Y / r2 - 1.0);
        }
    }
    return r;
}

/* (5.115) with the thrust acceleration a along (ex, ey) = (-u1, u2). */
static void state_rhs(const lunar *L, const double *x, double mdot, double ex, double ey,
                      double *xd)
{
    double ga[2];
    field(L, x, ga, NULL);
    double a = L->I * mdot / x[4];
    xd[0] = x[1];
    xd[1] = a * ex + ga[0];
    xd[2] = x[3];
    xd[3] = a * ey + ga[1];
    xd[4] = -mdot;
}

/* (5.123) λ' = -∂H/∂x of (5.122) for the thrust direction (ex, ey). */
static void adjoint_rhs(const lunar *L, const double *x, const double *lam, double mdot,
                        double ex, double ey, double *ld)
{
    double ga[2], G[3];
    field(L, x, ga, G);
    ld[0] = -(lam[1] * G[0] + lam[3] * G[1]);
    ld[1] = -lam[0];
    ld[2] = -(lam[1] * G[1] + lam[3] * G[2]);
    ld[3] = -lam[2];
    ld[4] = L->I * mdot / (x[4] * x[4]) * (lam[1] * ex + lam[3] * ey);
}

/* H (5.122) at (x, λ) with the flow mdot along (ex, ey). */
static double hamiltonian(const lunar *L, const double *x, const double *lam, double mdot,
                          double ex, double ey)
{
    double xd[5];
    state_rhs(L, x, mdot, ex, ey, xd);
    double H = 0.0;
    for (int i = 0; i < 5; i++)
        H += lam[i] * xd[i];
    return H;
}

/* Altitude r - R_L, the end (5.117). */
static double altitude(const lunar *L, const double *x)
{
    return hypot(x[0], x[2] + L->R) - L->R;
}

/* ---- the exact method: the maximum principle with the primer ------------ */

/* y = [x (5), λ (5)] on one arc, the engine off (burn = 0) or at ṁ_max
 * along the primer vector. */
typedef struct arc {
    const lunar *L;
    int burn;
} arc;

static void primer_dir(const double *lam, double *ex, double *ey)
{
    double P = hypot(lam[1], lam[3]);
    *ex = P > 0 ? lam[1] / P : 0.0;
    *ey = P > 0 ? lam[3] / P : 0.0;
}

static int arc_rhs(double t, const double *y, double *yd, void *user)
{
    (void)t;
    const arc *a = user;
    if (!(y[4] > 0))
        return -1;
    double ex, ey, mdot = a->burn ? a->L->mdot_max : 0.0;
    primer_dir(y + 5, &ex, &ey);
    state_rhs(a->L, y, mdot, ex, ey, yd);
    adjoint_rhs(a->L, y, y + 5, mdot, ex, ey, yd + 5);
    return 0;
}

/* Integrates an arc of y from t0 to t1 (backwards when t1 < t0), sampling
 * into sample (may be NULL). */
static tl_status fly_arc(const lunar *L, int burn, double t0, double t1, double *y,
                         double out_step, tl_sample_fn sample, void *ctx, tl_progress_fn pf,
                         void *pctx, tl_error *err)
{
    arc a = {L, burn};
    tl_ode_problem pr = {.n = 10, .t0 = t0, .tmax = t1, .y0 = y, .rhs = arc_rhs, .user = &a,
                         .sample = sample, .sample_ctx = ctx};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-10;
    double atol[10] = {1e-4, 1e-7, 1e-4, 1e-7, 1e-6, 1e-14, 1e-11, 1e-14, 1e-11, 1e-12};
    o.atol_v = atol;
    o.out_step = sample ? out_step : 0.0;
    o.progress = pf;
    o.progress_ctx = pctx;
    tl_ode_report rep;
    if (t1 == t0)
        return TL_OK;
    tl_status st = tl_ode_solve(&pr, &o, &rep, err);
    if (st == TL_OK)
        memcpy(y, rep.y_end, 10 * sizeof *y);
    return st;
}

/* The shooting: z = (t_s, t_b, α, λ3(t_s)). */
typedef struct shoot {
    const lunar *L;
    tl_tgt tg;
    tl_iterlog *log;
    tl_progress_fn pf;
    void *pctx;
    double lo[4], hi[4];
    double best_z[4];
    int have_best;
    int burn_only; /* 1: full thrust from t0, z[0] = λ1(t0) (H(t0) = 0
                      gives λ5(t0)); 0: coast to t_s = z[0] first */
    double w_end; /* 0: V(t_k) = 0 (5.117); > 0: the end of the penalty
                     problem (5.119), λ2 = -2w x2 λ5, λ4 = -2w x4 λ5 (5.124) */
} shoot;

/* The coast from t0 to t_s and the adjoint there (|p| = 1, S = 0, H = 0),
 * into y; nonzero where that cannot be (V_x = 0 at t_s). */
static double t_switch(const shoot *s, const double *z)
{
    return s->burn_only ? 0.0 : z[0];
}

static int coast_to(const shoot *s, const double *z, double *y, tl_error *err)
{
    const lunar *L = s->L;
    memcpy(y, L->x0, 5 * sizeof *y);
    memset(y + 5, 0, 5 * sizeof *y);
    if (fly_arc(L, 0, 0.0, t_switch(s, z), y, 0, NULL, NULL, s->pf, s->pctx, err) != TL_OK)
        return -1;
    double ga[2];
    field(L, y, ga, NULL);
    double l2 = cos(z[2]), l4 = sin(z[2]), l3 = z[3];
    if (s->burn_only) {
        /* H(t0) = A + ṁ_max (I/m0 - λ5) = 0, A = λ1 x2 + λ3 x4 + λ2 g_x + λ4 g_y */
        double A = z[0] * y[1] + l3 * y[3] + l2 * ga[0] + l4 * ga[1];
        y[5] = z[0], y[6] = l2, y[7] = l3, y[8] = l4;
        y[9] = L->I / y[4] + A / L->mdot_max;
        return 0;
    }
    if (fabs(y[1]) < 1.0)
        return 1;
    /* H(t_s) = λ1 x2 + λ3 x4 + λ2 g_x + λ4 g_y = 0 (S(t_s) = 0) */
    y[5] = -(l3 * y[3] + l2 * ga[0] + l4 * ga[1]) / y[1];
    y[6] = l2;
    y[7] = l3;
    y[8] = l4;
    y[9] = L->I / y[4]; /* S(t_s) = I |p|/m - λ5 = 0 */
    return 0;
}

static int shoot_fn(const double *z, double *F, void *user)
{
    shoot *s = user;
    const lunar *L = s->L;
    tl_error err;
    double y[10];
    if (z[1] <= 0 || L->m0 - L->mdot_max * z[1] <= 0.01 * L->m0)
        return 1;
    int c = coast_to(s, z, y, &err);
    if (c)
        return c < 0 && err.code == TL_ECANCEL ? -1 : 1;
    double ts = t_switch(s, z);
    if (fly_arc(L, 1, ts, ts + z[1], y, 0, NULL, NULL, s->pf, s->pctx, &err) != TL_OK)
        return err.code == TL_ECANCEL ? -1 : 1;
    double Y = y[2] + L->R, r = hypot(y[0], Y);
    if (s->w_end > 0) {
        F[0] = y[1] + y[6] / (2 * s->w_end * y[9]);
        F[1] = y[3] + y[8] / (2 * s->w_end * y[9]);
    } else {
        F[0] = y[1];
        F[1] = y[3];
    }
    F[2] = r - L->R;
    F[3] = (y[5] * Y - y[7] * y[0]) / r;
    return 0;
}

/* Each accepted iterate into the log: the functional -m_k, the violation
 * the touchdown speed (m/s); the best is the smallest scaled miss (1 = the
 * tolerances: 1 mm/s, 1 cm, 1e-9 /s). */
static int shoot_iterate(void *ctx, long iteration, const double *z, const double *F)
{
    (void)iteration;
    shoot *s = ctx;
    double fn = tl_tgt_fnorm(&s->tg, F);
    double step = NAN;
    if (s->tg.have_prev) {
        step = 0;
        for (int i = 0; i < 4; i++)
            step = fmax(step, fabs(z[i] - s->tg.prev_x[i]) * s->tg.xscale[i]);
    }
    double mk = s->L->m0 - s->L->mdot_max * z[1];
    if (tl_iterlog_record(s->log, -mk, hypot(F[0], F[1]), step, fn)) {
        memcpy(s->best_z, z, sizeof s->best_z);
        s->have_best = 1;
    }
    return s->log->stop == TL_ITERLOG_NOMEM;
}

/* The coast alone until the surface: where the guess must switch on. */
static double impact_event(double t, const double *y, void *user)
{
    (void)t;
    return altitude(((const arc *)user)->L, y);
}

static tl_status coast_impact(const lunar *L, double *t_imp, tl_error *err)
{
    arc a = {L, 0};
    double y0[10] = {0};
    memcpy(y0, L->x0, 5 * sizeof *y0);
    tl_event ev = {"surface", impact_event, -1, 1};
    tl_ode_problem pr = {.n = 10, .t0 = 0, .tmax = 2e5, .y0 = y0, .rhs = arc_rhs, .user = &a,
                         .events = &ev, .nevents = 1};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-9;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&pr, &o, &rep, err);
    if (st != TL_OK)
        return st;
    if (rep.stop_event != 0)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "the descent orbit does not reach the surface: periapsis above "
                            "R_M (lower v0 or a steeper theta0)");
    *t_imp = rep.t_end;
    return TL_OK;
}

static const double shoot_xscale[4] = {1e-2, 1e-2, 1.0, 1e3};
static const double burn_xscale[4] = {1e3, 1e-2, 1.0, 1e3};
static const double shoot_fscale[4] = {1e3, 1e3, 1e2, 1e9};

/* The first guess: thrust along -V at t_s with a still primer (λ3 = 0),
 * the burn of the ideal velocity to stop at the surface on the coast
 * orbit plus 5 %, t_s on a grid before the coast's impact: the best miss. */
static void guess(shoot *s, double t_imp, double *z)
{
    const lunar *L = s->L;
    const double *x0 = L->x0;
    double r0 = L->R + x0[2];
    double v2 = x0[1] * x0[1] + x0[3] * x0[3] + 2 * L->mu * (1 / L->R - 1 / r0);
    double dv = 1.05 * sqrt(fmax(v2, 0));
    double tb = L->m0 * (1 - exp(-dv / L->I)) / L->mdot_max;
    tb = fmin(tb, 0.95 * s->hi[1]);
    double best = INFINITY;
    z[0] = 0.5 * t_imp, z[1] = tb, z[2] = TL_PI, z[3] = 0;
    for (int k = 1; k < 20; k++) {
        double zz[4] = {t_imp * k / 20.0, tb, 0, 0}, y[10], F[4];
        tl_error err;
        if (coast_to(s, zz, y, &err))
            continue;
        zz[2] = atan2(-y[3], -y[1]);
        if (tl_tgt_eval(&s->tg, zz, F) != 0)
            continue;
        double phi = tl_tgt_phi(&s->tg, F);
        if (phi < best)
            best = phi, memcpy(z, zz, sizeof zz);
    }
}

/* One sample of an arc into the trajectory (λ scaled to λ5(t_k) = 1). */
typedef struct traj {
    const lunar *L;
    tl_series *s;
    double lam_scale;
    int burn;
    double t_switch;
    double S_coast_max, S_burn_min;
} traj;

static tl_status traj_row(tl_series *s, const lunar *L, double t, const double *x, double mdot,
                          double ex, double ey, double S)
{
    double row[NC];
    double Y = x[2] + L->R, r = hypot(x[0], Y);
    double beta = atan2(x[0], Y);
    double th = atan2(ey, -ex); /* e = (-cos ϑ, sin ϑ) */
    row[C_T] = t;
    row[C_X] = x[0];
    row[C_VX] = x[1];
    row[C_Y] = x[2];
    row[C_VY] = x[3];
    row[C_H] = r - L->R;
    row[C_M] = x[4];
    row[C_MDOT] = mdot;
    row[C_U] = mdot / L->mdot_max;
    row[C_TG] = tan(th - beta);
    row[C_S] = S;
    row[C_V] = hypot(x[1], x[3]);
    return tl_series_append(s, row);
}

static int traj_sample(double t, const double *y, int event, void *ctx)
{
    (void)event;
    traj *tr = ctx;
    double lam[5], ex, ey;
    for (int i = 0; i < 5; i++)
        lam[i] = y[5 + i] * tr->lam_scale;
    primer_dir(lam, &ex, &ey);
    double S = tr->L->I * hypot(lam[1], lam[3]) / y[4] - lam[4];
    if (fabs(t - tr->t_switch) <= 1e-9 * fmax(1.0, t))
        ; /* S(t_s) = 0 by construction: the arcs' insides are checked */
    else if (tr->burn)
        tr->S_burn_min = fmin(tr->S_burn_min, S);
    else
        tr->S_coast_max = fmax(tr->S_coast_max, S);
    return traj_row(tr->s, tr->L, t, y, tr->burn ? tr->L->mdot_max : 0.0, ex, ey, S) != TL_OK;
}

/* The coast's samples come backwards from t_s (the adjoint is known
 * there); they are put in time order afterwards. */
static void reverse_rows(tl_series *s, size_t from)
{
    size_t n = s->nrows, nc = s->ncols;
    if (n < from + 2)
        return; /* no coast (t_s = 0) or one row */
    for (size_t i = from, j = n - 1; i < j; i++, j--)
        for (size_t c = 0; c < nc; c++) {
            double tmp = s->data[i * nc + c];
            s->data[i * nc + c] = s->data[j * nc + c];
            s->data[j * nc + c] = tmp;
        }
}

static tl_status fail_err(tl_result *res, tl_error *err)
{
    if (!err->code)
        err->code = TL_ESOLVER;
    return tl_result_fail_error(res, err);
}

/* The state and adjoint at t_k of z into y (nonzero: not defined). */
static int shoot_end(const shoot *s, const double *z, double *y)
{
    tl_error err;
    if (coast_to(s, z, y, &err))
        return 1;
    double ts = t_switch(s, z);
    return fly_arc(s->L, 1, ts, ts + z[1], y, 0, NULL, NULL, NULL, NULL, &err) != TL_OK;
}

/* The final flight of z: the trajectory, the checks of the structure and
 * the summary. */
static tl_status exact_final(const lunar *L, shoot *s, const double *z, double step,
                             tl_series *ts, tl_result *res)
{
    tl_error err = {0};
    double y[10], yk[10];
    double t_s = t_switch(s, z);
    if (coast_to(s, z, y, &err))
        return fail_err(res, &err);
    memcpy(yk, y, sizeof y);
    if (fly_arc(L, 1, t_s, t_s + z[1], yk, 0, NULL, NULL, NULL, NULL, &err) != TL_OK)
        return fail_err(res, &err);
    traj tr = {.L = L, .s = ts, .lam_scale = 1.0 / yk[9], .t_switch = t_s, .S_coast_max = -INFINITY,
               .S_burn_min = INFINITY};
    /* the coast backwards from t_s to t0 */
    double yb[10];
    memcpy(yb, y, sizeof y);
    if (fly_arc(L, 0, t_s, 0.0, yb, step, traj_sample, &tr, NULL, NULL, &err) != TL_OK)
        return fail_err(res, &err);
    reverse_rows(ts, 0);
    tr.burn = 1;
    memcpy(yb, y, sizeof y);
    if (fly_arc(L, 1, t_s, t_s + z[1], yb, step, traj_sample, &tr, NULL, NULL, &err) !=
        TL_OK)
        return fail_err(res, &err);
    double ex, ey, lam[5];
    for (int i = 0; i < 5; i++)
        lam[i] = yk[5 + i] / yk[9];
    primer_dir(lam, &ex, &ey);
    double mk = yk[4];
    tl_result_set(res, O_MK, mk);
    tl_result_set(res, O_FUEL, L->m0 - mk);
    tl_result_set(res, O_TK, t_s + z[1]);
    tl_result_set(res, O_TS, t_s);
    tl_result_set(res, O_TB, z[1]);
    tl_result_set(res, O_VK, hypot(yk[1], yk[3]));
    tl_result_set(res, O_VXK, yk[1]);
    tl_result_set(res, O_VYK, yk[3]);
    tl_result_set(res, O_HK, altitude(L, yk));
    tl_result_set(res, O_RANGE, L->R * atan2(yk[0], yk[2] + L->R));
    tl_result_set(res, O_J, -mk);
    tl_result_set(res, O_HAM, hamiltonian(L, yk, lam, L->mdot_max, ex, ey));
    if (isfinite(tr.S_coast_max)) /* no coast when the burn starts at t0 */
        tl_result_set(res, O_SCOAST, tr.S_coast_max);
    if (isfinite(tr.S_burn_min)) /* no burn sampled: nothing to say (was inf) */
        tl_result_set(res, O_SBURN, tr.S_burn_min);
    tl_result_set(res, O_DVID, L->I * log(L->m0 / mk));
    return TL_OK;
}

/* The shooting for the end w_end (0: the soft landing) from z (guess = 1:
 * from the first guess instead), LM then Newton; *hit when converged.
 * -1 when the targeting had to stop (s->tg.err). */
static int shoot_solve(shoot *s, const lunar *L, double w_end, tl_iterlog *ilog, double t_imp,
                       int from_guess, int burn_only, double *z)
{
    *s = (shoot){.L = L, .log = ilog, .pf = tl_iterlog_inner_progress, .pctx = ilog,
                 .w_end = w_end, .burn_only = burn_only};
    s->lo[0] = burn_only ? -1.0 : 0, s->hi[0] = burn_only ? 1.0 : t_imp;
    s->lo[1] = 1.0, s->hi[1] = 0.99 * L->m0 / L->mdot_max;
    s->lo[2] = -TL_PI, s->hi[2] = 3 * TL_PI;
    s->lo[3] = -1.0, s->hi[3] = 1.0;
    tl_tgt_init(&s->tg, 4, shoot_fn, s, burn_only ? burn_xscale : shoot_xscale, shoot_fscale,
                s->lo, s->hi, 1.0);
    s->tg.progress = (tl_progress){tl_iterlog_inner_progress, ilog};
    s->tg.iterate = shoot_iterate;
    s->tg.iterate_ctx = s;
    double F[4];
    if (from_guess)
        guess(s, t_imp, z);
    int hit = 0, defined = 0;
    if (!s->tg.stop) {
        defined = tl_tgt_lm(&s->tg, z, F, 200);
        hit = defined && tl_tgt_fnorm(&s->tg, F) <= s->tg.tol;
    }
    if (!hit && !s->tg.stop) {
        tl_nl_opts no;
        tl_nl_opts_default(&no);
        no.fnormtol = 1.0;
        no.max_iter = 50;
        no.relfunc = 1e-12;
        double zn[4];
        int r = tl_tgt_newton(&s->tg, z, &no, zn, F, &defined);
        if (r >= 0 && defined)
            memcpy(z, zn, 4 * sizeof *z), hit = r == 1;
    }
    if (hit && (z[0] < s->lo[0] || z[0] > s->hi[0]))
        hit = 0; /* Newton left the box: t_s < 0, no coast */
    return s->tg.stop ? -1 : hit;
}

/* The optimum of the penalty problem (5.119) itself, by the maximum
 * principle: the soft landing's shooting, then the penalty's end from
 * there (a second, independent answer to what the gradient method
 * minimises). Sets O_JOPT, O_MOPT, O_VOPT when both converge. */
static void penalty_optimum(const lunar *L, tl_result *res)
{
    tl_iterlog quiet;
    tl_iterlog_init(&quiet, NULL, NULL, NULL, NULL, NULL);
    tl_error err;
    double t_imp, z[4], y[10];
    shoot s;
    if (coast_impact(L, &t_imp, &err) != TL_OK || shoot_solve(&s, L, 0.0, &quiet, t_imp, 1, 0, z) != 1 ||
        shoot_solve(&s, L, L->w, &quiet, t_imp, 0, 0, z) != 1 || shoot_end(&s, z, y))
        return;
    double v2 = y[1] * y[1] + y[3] * y[3];
    tl_result_set(res, O_JOPT, -y[4] + L->w * v2);
    tl_result_set(res, O_MOPT, y[4]);
    tl_result_set(res, O_VOPT, sqrt(v2));
}

static tl_status run_exact(lunar *L, const double *si, tl_result *res, tl_iterlog *ilog)
{
    tl_error err = {0};
    double t_imp, z[4];
    if (coast_impact(L, &t_imp, &err) != TL_OK)
        return fail_err(res, &err);
    shoot s;
    int hit = shoot_solve(&s, L, 0.0, ilog, t_imp, 1, 0, z) == 1;
    if (!hit && !s.tg.stop) {
        /* no coast: the burn from t0, from where the coast-burn ended */
        double y[10], zc[4] = {fmax(z[0], 0.0), z[1], z[2], z[3]};
        if (coast_to(&s, zc, y, &err) == 0) {
            double zb[4] = {y[5], z[1], z[2], z[3]};
            shoot sb;
            if (shoot_solve(&sb, L, 0.0, ilog, t_imp, 0, 1, zb) == 1) {
                s = sb, hit = 1;
                memcpy(z, zb, sizeof zb);
            } else if (sb.tg.stop)
                s = sb;
        }
    }
    int user = tl_iterlog_user_stopped(ilog);
    if (s.tg.stop && !user && s.tg.err.code != TL_ECANCEL)
        return fail_err(res, &s.tg.err);
    if (user) {
        if (!s.have_best)
            return tl_result_fail(res, TL_ECANCEL, "stopped before the first iterate");
        memcpy(z, s.best_z, sizeof z);
        res->interrupted = 1;
        res->interrupted_at = ilog->best_iter;
        res->interrupted_after = ilog->iter;
    }
    tl_series *ts = tl_result_new_series(res, &series[SER_TRAJ]);
    if (!ts)
        return res->status;
    s.pf = NULL; /* the final flight runs after a stop too */
    if (exact_final(L, &s, z, si[P_STEP], ts, res) != TL_OK)
        return res->status;
    tl_result_set(res, O_ITER, (double)ilog->iter);
    tl_result_set_bool(res, O_CONV, hit);
    double vk = tl_result_get(res, O_VK), sc = tl_result_get(res, O_SCOAST),
           sb = tl_result_get(res, O_SBURN);
    if (!hit && !user)
        tl_result_note(res, "shooting did NOT converge: touchdown |V| = %.3g m/s, h = %.3g m",
                    vk, tl_result_get(res, O_HK));
    else if (!(sb > 0) || (tl_result_is_set(res, O_SCOAST) && !(sc < 0)))
        tl_result_note(res, "the structure coast-burn fails the maximum principle: S on the "
                         "coast up to %.3g, on the burn down to %.3g",
                    sc, sb);
    else
        tl_result_note(res, "exact: m_k = %.2f kg, coast to t_s = %.2f s, full thrust to t_k = "
                         "%.2f s, |V| = %.2g m/s",
                    tl_result_get(res, O_MK), tl_result_get(res, O_TS), tl_result_get(res, O_TK),
                    vk);
    return TL_OK;
}

/* ---- the penalty method (the book's) ------------------------------------ */

/* The gradient method's model: u = (ϑ, ṁ). */
static int pen_f(void *user, double t, const double *x, const double *u, double *xd)
{
    (void)t;
    const lunar *L = user;
    if (!(x[4] > 0))
        return 1;
    state_rhs(L, x, u[1], -cos(u[0]), sin(u[0]), xd);
    return 0;
}

static int pen_adjoint(void *user, double t, const double *x, const double *u,
                       const double *lam, double *ld)
{
    (void)t;
    adjoint_rhs(user, x, lam, u[1], -cos(u[0]), sin(u[0]), ld);
    return 0;
}

/* (5.125) */
static int pen_dHdu(void *user, double t, const double *x, const double *u,
                    const double *lam, double *g)
{
    (void)t;
    const lunar *L = user;
    double u1 = cos(u[0]), u2 = sin(u[0]);
    g[0] = L->I * u[1] / x[4] * (lam[1] * u2 + lam[3] * u1);
    g[1] = L->I / x[4] * (-lam[1] * u1 + lam[3] * u2) - lam[4];
    return 0;
}

/* (5.120) */
static double pen_phi(void *user, const double *x)
{
    const lunar *L = user;
    return x[0] * x[0] + x[2] * x[2] + 2 * x[2] * L->R;
}

static void pen_dphidx(void *user, const double *x, double *g)
{
    const lunar *L = user;
    g[0] = 2 * x[0], g[1] = 0, g[2] = 2 * (x[2] + L->R), g[3] = 0, g[4] = 0;
}

/* (5.119) and (5.121) */
static double pen_G(void *user, const double *x)
{
    const lunar *L = user;
    return -x[4] + L->w * (x[1] * x[1] + x[3] * x[3]);
}

static void pen_dGdx(void *user, const double *x, double *g)
{
    const lunar *L = user;
    g[0] = 0, g[1] = 2 * L->w * x[1], g[2] = 0, g[3] = 2 * L->w * x[3], g[4] = -1;
}

/* The violation of an iterate: the touchdown speed, m/s. */
static double pen_end_violation(void *user, const double *x)
{
    (void)user;
    return hypot(x[1], x[3]);
}

/* The gradient method's set-up (5.4) for (5.119)-(5.120): the grid of
 * h_u to twice the burn-to-empty time past the coast's impact, the box
 * (5.118), the steps (5.51) with the limits (5.53), the stop (5.56) at
 * |ΔJ| <= 0.05 kg and max |Δu| <= 0.01 (rad or kg/s). */
static void pen_init(lunar *L, const double *si, double t_imp, pen_setup *ps)
{
    double h = si[P_HU];
    double tmax = t_imp + 2 * L->m0 / L->mdot_max;
    ps->nnodes = (size_t)ceil(tmax / h) + 2;
    ps->p = (tl_grad_problem){.nx = 5, .nu = 2, .t0 = 0, .x0 = L->x0, .tmax = tmax,
                              .user = L, .f = pen_f, .adjoint = pen_adjoint,
                              .dHdu = pen_dHdu, .phi = pen_phi, .phi_direction = -1,
                              .G = pen_G, .dGdx = pen_dGdx, .dphidx = pen_dphidx,
                              .umin = ps->umin, .umax = ps->umax,
                              .end_violation = pen_end_violation};
    ps->umin[0] = -TL_PI, ps->umax[0] = TL_PI;
    ps->umin[1] = 0, ps->umax[1] = L->mdot_max;
    tl_grad_opts_default(&ps->o);
    ps->o.nnodes = ps->nnodes;
    ps->o.h = h;
    /* alpha: ∂H/∂ϑ ~ (I ṁ/m) |λ| reaches 1e3..1e5 kg/rad (the velocity
     * penalty), ∂H/∂ṁ = S ~ 0.1 s/kg: steps of about 0.1 rad and 1 kg/s,
     * then adapted */
    ps->alpha[0] = 1e-3, ps->alpha[1] = 10.0;
    ps->du_max[0] = 10 * TL_DEG2RAD, ps->du_max[1] = 0.25 * L->mdot_max;
    ps->o.alpha = ps->alpha;
    ps->o.du_max = ps->du_max;
    ps->o.adapt = 1;
    ps->o.eps_J = 0.05;
    ps->o.delta_u = 0.01;
    ps->o.max_iter = (long)si[P_ITER];
    static const double atol_x[5] = {1e-3, 1e-6, 1e-3, 1e-6, 1e-6};
    static const double atol_l[5] = {1e-10, 1e-7, 1e-10, 1e-7, 1e-8};
    ps->o.atol_x = atol_x;
    ps->o.atol_lam = atol_l;
}

/* The start u^(0) (step 0 of 5.4: the end (5.45) within reach): engine
 * off to t_on, then full thrust at a constant angle ϑ: the braking against
 * the velocity of the start lifted by 0..40°, and t_on before the coast's
 * impact, the best of a grid by J. */
static void pen_fill(const pen_setup *ps, double th, double t_on, double mdot, double *u)
{
    for (size_t j = 0; j < ps->nnodes; j++) {
        double t = (double)j * ps->o.h;
        u[2 * j] = th;
        u[2 * j + 1] = t < t_on ? 0.0 : mdot;
    }
}

static void pen_start(const lunar *L, const pen_setup *ps, double t_imp, double *u)
{
    double th0 = atan2(-L->x0[3], L->x0[1]);
    double best = INFINITY, t_best = 0, th_best = th0;
    for (int a = 0; a <= 8; a++)
        for (int k = 0; k < 10; k++) {
            double t_on = t_imp * k / 10.0, th = th0 + a * 5 * TL_DEG2RAD;
            tl_grad_out o;
            tl_error err;
            pen_fill(ps, th, t_on, L->mdot_max, u);
            if (tl_grad_evaluate(&ps->p, &ps->o, u, &o, &err) == TL_OK && o.J < best)
                best = o.J, t_best = t_on, th_best = th;
        }
    pen_fill(ps, th_best, t_best, L->mdot_max, u);
}

tl_status tl_lunar_penalty_setup(const double *shown, lunar *L, pen_setup *ps, double **u,
                                 tl_error *err)
{
    double si[NP], t_imp;
    for (size_t i = 0; i < NP; i++)
        si[i] = shown[i] * params[i].scale;
    lunar_from(si, L);
    tl_status st = coast_impact(L, &t_imp, err);
    if (st != TL_OK)
        return st;
    pen_init(L, si, t_imp, ps);
    *u = malloc(ps->nnodes * 2 * sizeof **u);
    if (!*u)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    pen_start(L, ps, t_imp, *u);
    return TL_OK;
}

/* The trajectory of the final control, flown again to t_k. */
typedef struct pen_traj {
    const lunar *L;
    const pen_setup *ps;
    const double *u;
    tl_series *s;
    double *ts_on;
    const double *S; /* the switching function at the nodes (NAN: none) */
} pen_traj;

static int pen_traj_rhs(double t, const double *y, double *yd, void *user)
{
    const pen_traj *pt = user;
    double uc[2];
    tl_grad_control_at(&pt->ps->o, 2, pt->u, t, uc);
    if (!(y[4] > 0))
        return -1;
    state_rhs(pt->L, y, uc[1], -cos(uc[0]), sin(uc[0]), yd);
    return 0;
}

static int pen_traj_sample(double t, const double *y, int event, void *ctx)
{
    (void)event;
    pen_traj *pt = ctx;
    double uc[2];
    tl_grad_control_at(&pt->ps->o, 2, pt->u, t, uc);
    if (isnan(*pt->ts_on) && uc[1] > 0.5 * pt->L->mdot_max)
        *pt->ts_on = t;
    double S = NAN;
    if (pt->S) {
        double q = t / pt->ps->o.h;
        size_t j = (size_t)q;
        if (j + 1 < pt->ps->nnodes)
            S = pt->S[j] + (q - (double)j) * (pt->S[j + 1] - pt->S[j]);
    }
    return traj_row(pt->s, pt->L, t, y, uc[1], -cos(uc[0]), sin(uc[0]), S) != TL_OK;
}

/* The switching function S = ∂H/∂ṁ (5.125) of the final control at the
 * nodes, from the adjoint gradient: dJ/du_j = -int S hat_j dt, and the
 * hat integrates to h (h/2 at the first node) for a linear S; NAN where
 * the hat reaches past t_k. NULL when it cannot be had (then no S). */
static double *pen_switching(const pen_setup *ps, const double *u, double tk)
{
    size_t n = ps->nnodes;
    double *g = malloc(2 * n * sizeof *g), *S = malloc(n * sizeof *S), J;
    tl_error err;
    if (!g || !S || tl_grad_gradient(&ps->p, &ps->o, u, g, &J, &err) != TL_OK) {
        free(g);
        free(S);
        return NULL;
    }
    double h = ps->o.h;
    for (size_t j = 0; j < n; j++)
        S[j] = (double)(j + 1) * h > tk ? NAN : -g[2 * j + 1] / (j == 0 ? 0.5 * h : h);
    free(g);
    return S;
}

static tl_status pen_fly(const lunar *L, const pen_setup *ps, const double *u, double tk,
                         double step, const double *S, tl_series *s, double *ts_on)
{
    pen_traj pt = {L, ps, u, s, ts_on, S};
    tl_ode_problem pr = {.n = 5, .t0 = 0, .tmax = tk, .y0 = L->x0, .rhs = pen_traj_rhs,
                         .user = &pt, .sample = pen_traj_sample, .sample_ctx = &pt};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-9;
    o.atol = 1e-6;
    o.out_step = step;
    o.max_step = ps->o.h;
    tl_ode_report rep;
    tl_error err;
    return tl_ode_solve(&pr, &o, &rep, &err);
}

static tl_status run_penalty(lunar *L, const double *si, tl_result *res, tl_iterlog *ilog)
{
    tl_error err = {0};
    double t_imp;
    if (coast_impact(L, &t_imp, &err) != TL_OK)
        return fail_err(res, &err);
    pen_setup ps;
    pen_init(L, si, t_imp, &ps);
    double *u = malloc(ps.nnodes * 2 * sizeof *u);
    if (!u)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    pen_start(L, &ps, t_imp, u);
    tl_grad_out out;
    tl_status st = tl_grad_minimize(&ps.p, &ps.o, u, ilog, &out, &err);
    if (st != TL_OK) {
        free(u);
        return fail_err(res, &err);
    }
    int user = tl_iterlog_user_stopped(ilog);
    if (user) {
        res->interrupted = 1;
        res->interrupted_at = ilog->best_iter;
        res->interrupted_after = ilog->iter;
    }
    tl_series *ts = tl_result_new_series(res, &series[SER_TRAJ]);
    if (!ts) {
        free(u);
        return res->status;
    }
    double ts_on = NAN;
    double *S = pen_switching(&ps, u, out.t_end);
    tl_status fs = pen_fly(L, &ps, u, out.t_end, si[P_STEP], S, ts, &ts_on);
    free(S);
    if (fs != TL_OK) {
        free(u);
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    free(u);
    const double *xk = out.x_end;
    double mk = xk[4];
    tl_result_set(res, O_MK, mk);
    tl_result_set(res, O_FUEL, L->m0 - mk);
    tl_result_set(res, O_TK, out.t_end);
    if (!isnan(ts_on))
        tl_result_set(res, O_TS, ts_on);
    tl_result_set(res, O_TB, (L->m0 - mk) / L->mdot_max);
    tl_result_set(res, O_VK, hypot(xk[1], xk[3]));
    tl_result_set(res, O_VXK, xk[1]);
    tl_result_set(res, O_VYK, xk[3]);
    tl_result_set(res, O_HK, altitude(L, xk));
    tl_result_set(res, O_RANGE, L->R * atan2(xk[0], xk[2] + L->R));
    tl_result_set(res, O_J, out.J);
    tl_result_set(res, O_ITER, (double)out.iterations);
    tl_result_set_bool(res, O_CONV, out.converged);
    tl_result_set(res, O_DVID, L->I * log(L->m0 / mk));
    penalty_optimum(L, res);
    tl_result_note(res, "penalty: m_k = %.1f kg, touchdown |V| = %.3g m/s after %ld iterations%s",
                mk, hypot(xk[1], xk[3]), out.iterations,
                out.converged ? "" : " (not converged)");
    return TL_OK;
}

/* ---- the run -------------------------------------------------------------- */

/* The start must be a descent: the coast orbit's periapsis below the
 * surface (else no landing needs the engine at all, and none ends), and
 * the engine must hold the vehicle up at the start (I ṁ_max > m0 g). */
static tl_status check(const double *si, tl_error *err)
{
    double mu = si[P_MU], R = si[P_RL], r0 = R + si[P_H0], v = si[P_V0], th = si[P_TH0];
    double hh = r0 * v * cos(th), E = 0.5 * v * v - mu / r0;
    double e = sqrt(fmax(0.0, 1.0 + 2.0 * E * hh * hh / (mu * mu)));
    double rp = hh * hh / mu / (1.0 + e);
    if (E >= 0)
        return tl_error_set(err, TL_EINVAL,
                            "v0 = %g m/s: at h0 = %g km the escape speed is %.1f m/s; the "
                            "landing starts from a closed orbit (v0 below it)",
                            v, si[P_H0] / 1e3, sqrt(2 * mu / r0));
    if (rp >= R)
        return tl_error_set(err, TL_EINVAL,
                            "v0 = %g m/s, theta0 = %g deg: the orbit's periapsis is %.1f km "
                            "above the surface, it never comes down; lower v0 (below %.1f m/s "
                            "for theta0 = 0) or steepen theta0",
                            v, th * TL_RAD2DEG, (rp - R) / 1e3,
                            sqrt(2 * mu * R / (r0 * (r0 + R))));
    double w0 = si[P_M0] * mu / (R * R);
    if (si[P_ISP] * si[P_MDOT] <= w0)
        return tl_error_set(err, TL_EINVAL,
                            "mdot_max = %g kg/s: the thrust I ṁ_max = %.4g N does not exceed "
                            "the weight on the surface m0 μ/R² = %.4g N; the range is above "
                            "%.4g kg/s",
                            si[P_MDOT], si[P_ISP] * si[P_MDOT], w0, w0 / si[P_ISP]);
    /* the work (issue 14): the landing lasts at most one period of the
     * initial orbit (2.47) of coast and m0/mdot_max of burn; a row of the
     * trajectory every step (1e-6 s took 4.5 GB) */
    double a = -mu / (2.0 * E), T = TL_TWO_PI * sqrt(a * a * a / mu) + si[P_M0] / si[P_MDOT];
    if (tl_work_points(T, si[P_STEP]) > TL_WORK_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "step = %g s over a landing of up to %.4g s (a period of the "
                            "initial orbit and m0/mdot_max of burn) gives %.3g rows of the "
                            "trajectory, more than %g: take step at least %.3g s",
                            si[P_STEP], T, tl_work_points(T, si[P_STEP]), TL_WORK_MAX_ROWS,
                            T / (TL_WORK_MAX_ROWS - 1.0));
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    lunar L;
    lunar_from(si, &L);
    res->history = tl_series_new(series[SER_HISTORY].name, series[SER_HISTORY].cols,
                                 series[SER_HISTORY].ncols);
    if (!res->history)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_iterlog log;
    tl_iterlog_init(&log, res->history, opts->progress, opts->progress_ctx, opts->iterate,
                    opts->clock);
    if (opts->method == M_PENALTY) {
        res->method = "penalty: gradient method (5.4) on (5.119)";
        run_penalty(&L, si, res, &log);
        return copy_history(res);
    }
    res->method = "exact: maximum principle, shooting by LM and Newton (KINSOL)";
    run_exact(&L, si, res, &log);
    return copy_history(res);
}

/* ---- figures ---------------------------------------------------------------- */

static const tl_figure_def figures[] = {
    {.id = "program",
     .title = "Thrust program ū(t) = ṁ/ṁ_max and tan ϑ_h(t) (Fig. 5.7)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "ū, tan ϑ_h",
     .ncurves = 2,
     .curves = {{.series = "landing", .x = "t", .y = "u", .label = "ū = ṁ/ṁ_max"},
                {.series = "landing", .x = "t", .y = "tg", .label = "tan ϑ_h",
                 .style = TL_CURVE_DASHED}},
     .nmarks = 1,
     .marks = {{"t_s", "engine on", NULL, NULL, NULL, 0}}},
    {.id = "altitude",
     .title = "Altitude h(t)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "altitude h",
     .ncurves = 1,
     .curves = {{.series = "landing", .x = "t", .y = "h", .label = "h"}},
     .nmarks = 1,
     .marks = {{"t_s", "engine on", NULL, NULL, NULL, 0}}},
    {.id = "profile",
     .title = "Altitude against range h(x)",
     .kind = TL_FIG_LINE,
     .xlabel = "x",
     .ylabel = "altitude h",
     .ncurves = 1,
     .curves = {{.series = "landing", .x = "x", .y = "h", .label = "h(x)"}}},
    {.id = "switching",
     .title = "Switching function S(t) and the thrust",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "S",
     .y2label = "ū",
     .ncurves = 2,
     .curves = {{.series = "landing", .x = "t", .y = "S", .label = "S = I Λ/m - λ5"},
                {.series = "landing", .x = "t", .y = "u", .label = "ū", .right_axis = 1,
                 .style = TL_CURVE_DASHED}}},
    {.id = "iterations",
     .title = "Functional against the iteration",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration",
     .ylabel = "functional J",
     .y2label = "touchdown speed |V(t_k)|, m/s",
     .ncurves = 2,
     .curves = {{.series = "iterations", .x = "iter", .y = "functional", .label = "J"},
                {.series = "iterations", .x = "iter", .y = "violation", .label = "|V(t_k)|",
                 .right_axis = 1, .style = TL_CURVE_DASHED}}},
};

const tl_problem tl_problem_lunar = {
    .id = "lunar",
    .chapter = 5,
    .section = "5.10",
    .kind = "task",
    .title = "Minimum-fuel soft landing on the Moon",
    .title_ru = "Задача о выборе оптимальной программы управления при посадке на Луну",
    .about = "The landing of section 5.10 from a descent orbit (H0 = 100 km, V0 = 1600 m/s, θ0 = -5°, "
             "m0 = 15 t) in the central field μ_M = 4902.65 km³/s², R_M = 1736.7 km as printed "
             "(today's mean radius is 1737.4 km). States x1 = x, x2 = V_x, x3 = y, x4 = V_y, x5 = m "
             "in the frame on the surface under the start; controls ϑ and ṁ, 0 ≤ ṁ ≤ ṁ_max "
             "(5.115)-(5.118). End: r = R_M with V_x = V_y = 0 at the free t_k (5.117). "
             "Maximum principle: H (5.122) is largest for the thrust along the primer (λ2, λ4) "
             "(-cos ϑ = λ2/Λ, sin ϑ = λ4/Λ) and for ṁ = ṁ_max where S = I Λ/m - λ5 > 0, ṁ = 0 "
             "where S < 0; λ' = -∂H/∂x (5.123) with the exact gravity gradient, λ5' = I ṁ Λ/m² "
             "[corr: m²]; λ5(t_k) = 1, (λ1, λ3) along the radius at t_k (the surface), H = 0 "
             "(free t_k). The book's (5.123) keeps the gradient of x1 = 0; the landing flies "
             "about 1000 km (0.6 R_M), where that is far off: adjoint = book shows what it does "
             "(a soft landing with about 100 kg less, H ≠ 0 and S of the wrong sign: not "
             "optimal). Method exact: coast, then full thrust to touchdown; at the switch t_s "
             "S = 0 fixes λ5 and H = 0 gives λ1; with |p(t_s)| = 1 the unknowns t_s, the burn "
             "time, the primer angle and λ3(t_s) meet V_x = V_y = 0, r = R_M and the "
             "transversality at t_k: Levenberg-Marquardt, then Newton (KINSOL); where no coast "
             "fits (the burn must start at once: a low start), the burn from t0 with λ5(t0) from "
             "H(t0) = 0 and λ1(t0) the unknown instead of t_s. The structure is "
             "checked along the answer: S < 0 on the coast, S > 0 on the burn, H(t_k) = 0. "
             "Method penalty (the book's): the gradient method (5.4) on J = -x5 + w(x2² + x4²) "
             "(5.119) with the end φ = x1² + x3² + 2 x3 R_M = 0 (5.120), μ (5.49), λ(t_k) "
             "(5.124) [corr: w in λ2, λ4], the gradients (5.125); the control (ϑ, ṁ) on a grid "
             "of h_u; the start: engine off, then full thrust at a constant angle, the best of a "
             "grid. w is taken as printed, in kg·s²/m² (the book's programs are in SI): then "
             "(5.119) is minimal for a touchdown at about 160 m/s with 8862 kg (its optimum by "
             "the maximum principle is given beside the gradient method's answer). For every w "
             "the optimum of (5.119) carries at least the exact final mass (it may trade "
             "velocity for fuel), so the book's 8220 kg, 150 kg below the exact 8368.6 kg, is "
             "no optimum of (5.119) for any w: an early stop, or the book's adjoint (which "
             "alone gives 8268 kg). A large w (say 10) makes the velocity errors small but the "
             "gradient method very slow (the end's μ (5.49) grows as the vertical speed at "
             "touchdown goes to 0). Figures: ū = ṁ/ṁ_max and tan ϑ_h, ϑ_h = ϑ - β the thrust "
             "angle to the local horizon (Fig. 5.7; on a coast, the primer's direction), the "
             "altitude, the switching function, J against the iteration.",
    .params = params,
    .nparams = NP,
    .check = check,
    .run = run,
    .methods = methods,
    .nmethods = NM,
    .outputs = outputs,
    .noutputs = NO,
    .series = series,
    .nseries = NSER,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
};
