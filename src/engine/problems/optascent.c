/* optascent: section 5.6 of the book and its Appendix A, the optimal
 * ascent program of a single-stage vehicle, solved as the appendix does:
 * the penalty (5.78) over the unknowns lambda4(t0), C2, C3, minimised by
 * the parabolic coordinate descent (5.44) (optim/coord_descent.h).
 *
 * Model (5.60): flat gravity g = const, no atmosphere or rotation, the
 * x equation dropped; states x1 = V_x, x2 = y, x3 = V_y, x4 = m; controls
 * u1 = cos(theta), u2 = sin(theta), u3 = mdot in [beta_min, beta_max]:
 *   x1' = I u3 u1/x4,  x2' = x3,  x3' = I u3 u2/x4 - g,  x4' = -u3.
 * Goal (5.63): the largest V_x(t_k) with y(t_k) = h*, V_y(t_k) = 0 (5.62),
 * t_k free, ended by m(t_k) = m_k (the propellant load is fixed).
 *
 * Maximum principle (5.66)-(5.74): H = u3 R + lambda2 x3 - lambda3 g with
 * the switching function R = I lambda/x4 - lambda4 (5.73),
 * lambda = sqrt(lambda1^2 + lambda3^2); the adjoints (5.67) give lambda1 = 1
 * (5.68), lambda2 = C2, lambda3 = C3 - C2 t (5.74), so the thrust points
 * along (lambda1, lambda3) (5.71): the linear-tangent law tg(theta) =
 * C3 - C2 t, and u3 = beta_max where R > 0, beta_min where R < 0 (5.72).
 * lambda4 obeys lambda4' = (I u3/x4^2)(lambda1 u1 + lambda3 u2) =
 * I u3 lambda/x4^2; the 5 equations (the "system (5.77)" of the appendix)
 * are integrated from (V_x0, y0, V_y0, m0, lambda4(t0)).
 * [derived] Then R' = (I/x4) lambda' = -(I/x4) C2 tg(theta)/lambda with or
 * without thrust: R has one minimum, at tg(theta) = 0, so the thrust is
 * full, or full-coast-full (the intermediate coast of Fig. 5.1 for high
 * targets), or coast-full.
 *
 * Methods (both minimise (5.78) by the same descent):
 *   book: Appendix A exactly: RK4 with h = 1 s, the switching decided in
 *     every stage from R, the run ended at the first step start where
 *     m < m_k (strictly), so a full-thrust run ends at 1400 kg, t = 136 s;
 *   accurate: CVODE arc by arc, the switches located as events R = 0 and
 *     the end exactly at m = m_k.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */

#include "constants.h"
#include "ode.h"
#include "optim/coord_descent.h"
#include "optim/iterlog.h"
#include "problem.h"

enum {
    P_VX0, P_Y0, P_VY0, P_M0, P_ISP, P_BMAX, P_BMIN, P_G, P_MK, P_H,
    P_LAM4, P_C2, P_C3, P_W1, P_W2, P_W3, P_OPT, P_D1, P_D2, P_D3, P_EPS, P_MAXIT, P_FOK, NP
};

#define D_WHY "Appendix A takes d = 0.02 along every unknown"
#define W_WHY "the weights of the penalty (5.78); Appendix A takes 1e-6, 0.01, 0.001"

static const tl_param_def params[NP] = {
    [P_VX0] = {"vx0", "initial horizontal speed V_x(t0)", "V_x0", "m/s", 1.0, 2500, 0, 2e4, 0,
               NULL},
    [P_Y0] = {"y0", "initial altitude y(t0)", "y0", "km", 1e3, 80, 0, 1e4, 0, NULL},
    [P_VY0] = {"vy0", "initial vertical speed V_y(t0)", "V_y0", "m/s", 1.0, 1100, -2e4, 2e4, 0,
               NULL},
    [P_M0] = {"m0", "initial mass m(t0)", "m0", "kg", 1.0, 15000, 0, 1e7, TL_P_MIN_OPEN, NULL},
    [P_ISP] = {"isp", "specific impulse (Appendix A prints 300: see the help)", "I_sp", "m/s",
               1.0, 3000, 0, 5e4, TL_P_MIN_OPEN, NULL},
    [P_BMAX] = {"bmax", "largest mass flow β_max (5.65)", "β_max", "kg/s", 1.0, 100, 0, 1e5,
                TL_P_MIN_OPEN, NULL},
    [P_BMIN] = {"bmin", "smallest mass flow β_min (5.65); Appendix A: 0", "β_min", "kg/s", 1.0,
                0, 0, 1e5, 0, NULL},
    [P_G] = {"g", "gravity, constant (flat field)", "g", "m/s²", 1.0, 9.2, 0, 100, 0, NULL},
    [P_MK] = {"mk", "final mass m_k (the end of the burn)", "m_k", "kg", 1.0, 1500, 0, 1e7,
              TL_P_MIN_OPEN, NULL},
    [P_H] = {"h", "target altitude h* (5.62)", "h*", "km", 1e3, 400, 0, 1e4, 0, NULL},
    [P_LAM4] = {"lam4", "initial guess of λ4(t0)", "λ4(t0)", "m/(kg s)", 1.0, -1, -100, 100, 0,
                NULL},
    [P_C2] = {"c2", "initial guess of C2 = λ2 (5.74)", "C2", "1/s", 1.0, 0.008, -1, 1, 0, NULL},
    [P_C3] = {"c3", "initial guess of C3 = tg ϑ(t0) (5.74)", "C3", "", 1.0, 0.7, -100, 100, 0,
              NULL},
    [P_W1] = {"w1", "penalty weight of (y - h*)² (5.78)", "w1", "1/m²", 1.0, 1e-6, 0, 1e6, 0,
              NULL, W_WHY},
    [P_W2] = {"w2", "penalty weight of V_y² (5.78)", "w2", "s²/m²", 1.0, 0.01, 0, 1e6, 0, NULL,
              W_WHY},
    [P_W3] = {"w3", "penalty weight of H(t_k)² (5.78)", "w3", "s⁴/m²", 1.0, 0.001, 0, 1e6, 0,
              NULL, W_WHY},
    [P_OPT] = {"optimize", "minimise the penalty (off: fly the initial guess)", "→", "", 1.0, 1,
               0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
    [P_D1] = {"d1", "coordinate descent: half-step d along λ4(t0) (5.44)", "d1", "m/(kg s)",
              1.0, 0.02, 0, 10, TL_P_MIN_OPEN, NULL, D_WHY},
    [P_D2] = {"d2", "coordinate descent: half-step d along C2 (5.44)", "d2", "1/s", 1.0, 0.02,
              0, 10, TL_P_MIN_OPEN, NULL, D_WHY},
    [P_D3] = {"d3", "coordinate descent: half-step d along C3 (5.44)", "d3", "", 1.0, 0.02, 0,
              10, TL_P_MIN_OPEN, NULL, D_WHY},
    [P_EPS] = {"eps", "coordinate descent: tolerance ε on |x_m - x|", "ε", "", 1.0, 1e-6, 0, 1,
               TL_P_MIN_OPEN, NULL},
    [P_MAXIT] = {"maxiter", "coordinate descent: sweeps per start", "maxiter", "", 1.0, 100, 1,
                 300, TL_P_INTEGER, NULL},
    [P_FOK] = {"f_ok", "restart (smaller d, other guesses) while the penalty is above", "Φ_ok",
               "", 1.0, 0.1, 0, 1e30, 0, NULL},
};

/* ---- the model ---------------------------------------------------------- */

enum { Y_VX, Y_Y, Y_VY, Y_M, Y_L4, NY };
enum { U_L4, U_C2, U_C3, NU };

#define MAXSW 8        /* switches kept (R has one minimum: 2 at most) */
#define T_LIMIT 2.0e4  /* s: a run that has not burnt to m_k by then is undefined */

typedef struct oa_case {
    double x0[NY - 1];
    double isp, bmax, bmin, g, mk, h, w[3];
    tl_ode_method method;
} oa_case;

/* The end of a flight and its switching. */
typedef struct oa_end {
    double t, y[NY];
    double beta, R, H; /* at t_k: the thrust, (5.73), the Hamiltonian (5.66) */
    double phi, viol;  /* (5.78) and the largest sqrt(w_i) |psi_i| */
    int nsw;           /* thrust switches */
    double tsw[MAXSW];
    int first_on;      /* the first arc is a thrust arc */
} oa_end;

/* (5.73) the switching function R = I lambda/x4 - lambda4, lambda by (5.74). */
static double switching(const oa_case *c, const double *u, double t, const double *y)
{
    double tg = u[U_C3] - u[U_C2] * t;
    return c->isp * sqrt(1.0 + tg * tg) / y[Y_M] - y[Y_L4];
}

/* (5.72) bang-bang: beta_max where R > 0; Appendix A also at R = 0. */
static double thrust(const oa_case *c, double R)
{
    return R < 0.0 ? c->bmin : c->bmax;
}

/* (5.60) with (5.71) and the lambda4 equation of (5.67): the 5 equations. */
static void rhs5(const oa_case *c, const double *u, double t, const double *y, double beta,
                 double *f)
{
    double tg = u[U_C3] - u[U_C2] * t, lam = sqrt(1.0 + tg * tg), a = c->isp * beta / y[Y_M];
    f[Y_VX] = a / lam;
    f[Y_Y] = y[Y_VY];
    f[Y_VY] = a * tg / lam - c->g;
    f[Y_M] = -beta;
    f[Y_L4] = a * lam / y[Y_M];
}

/* (5.66) H = u3 R + lambda2 x3 - lambda3 g with lambda2 = C2, lambda3 = tg. */
static double hamiltonian(const oa_case *c, const double *u, double t, const double *y,
                          double beta)
{
    double R = switching(c, u, t, y);
    return beta * R + u[U_C2] * y[Y_VY] - (u[U_C3] - u[U_C2] * t) * c->g;
}

/* (5.78) at the end, with the free-final-time condition H(t_k) = 0 (5.39). */
static void terminal(const oa_case *c, const double *u, oa_end *e)
{
    e->R = switching(c, u, e->t, e->y);
    e->H = hamiltonian(c, u, e->t, e->y, e->beta);
    double psi[3] = {e->y[Y_Y] - c->h, e->y[Y_VY], e->H};
    e->phi = 0.0, e->viol = 0.0;
    for (int i = 0; i < 3; i++) {
        e->phi += c->w[i] * psi[i] * psi[i];
        e->viol = fmax(e->viol, sqrt(c->w[i]) * fabs(psi[i]));
    }
}

static void add_switch(oa_end *e, double t)
{
    if (e->nsw < MAXSW)
        e->tsw[e->nsw] = t;
    e->nsw++;
}

/* The trajectory table (NULL: none). */
enum { C_T, C_VX, C_Y, C_VY, C_M, C_TG, C_MDOT, C_R, C_L4, C_H, NC };

static const tl_column traj_cols[NC] = {
    {"t", "time t", "s", 1.0},
    {"Vx", "horizontal speed V_x", "m/s", 1.0},
    {"y", "altitude y", "km", 1e3},
    {"Vy", "vertical speed V_y", "m/s", 1.0},
    {"m", "mass m", "kg", 1.0},
    {"tg", "tg ϑ = C3 - C2 t (5.74)", "", 1.0},
    {"mdot", "mass flow ṁ (5.72)", "kg/s", 1.0},
    {"R", "switching function R (5.73)", "m/(kg s)", 1.0},
    {"lam4", "adjoint λ4", "m/(kg s)", 1.0},
    {"H", "Hamiltonian H (5.66)", "m/s²", 1.0},
};

typedef struct traj {
    tl_series *s;
    const oa_case *c;
    const double *u;
    double beta; /* the arc's thrust (accurate) */
    int fail;
} traj;

static void traj_row(traj *tr, double t, const double *y, double beta)
{
    if (!tr || !tr->s || tr->fail)
        return;
    const double *u = tr->u;
    double row[NC] = {t, y[Y_VX], y[Y_Y], y[Y_VY], y[Y_M], u[U_C3] - u[U_C2] * t, beta,
                      switching(tr->c, u, t, y), y[Y_L4], hamiltonian(tr->c, u, t, y, beta)};
    if (tl_series_append(tr->s, row) != TL_OK)
        tr->fail = 1;
}

/* Book: fixed-step RK4 of Appendix A (fstraf): every stage picks its own
 * thrust from R (5.72); the run stops at the first step start with
 * m < m_k, and the end state, thrust and R are those of that step start.
 * Returns 0, 1 (undefined: no m_k by T_LIMIT, or a step that burns the
 * mass below zero), -1 out of memory. */
static int fly_book(const oa_case *c, const double *u, traj *tr, oa_end *e)
{
    const double h = 1.0;
    double t = 0.0, y[NY], k[4][NY], z[NY];
    for (int i = 0; i < NY - 1; i++)
        y[i] = c->x0[i];
    y[Y_L4] = u[U_L4];
    e->nsw = 0;
    double Rprev = switching(c, u, t, y), tprev = t;
    e->first_on = Rprev >= 0.0;
    for (;;) {
        double R = switching(c, u, t, y), beta = thrust(c, R);
        if (t > tprev && (R < 0.0) != (Rprev < 0.0))
            add_switch(e, tprev + (t - tprev) * Rprev / (Rprev - R)); /* R linear in the step */
        Rprev = R, tprev = t;
        /* a step that burns more than is left (bmax h > m - m_k near the
         * end) ends below zero mass: no physical end state, undefined */
        if (!(y[Y_M] > 0.0))
            return 1;
        traj_row(tr, t, y, beta);
        if (y[Y_M] < c->mk) {
            e->t = t, e->beta = beta;
            for (int i = 0; i < NY; i++)
                e->y[i] = y[i];
            terminal(c, u, e);
            return tr && tr->fail ? -1 : 0;
        }
        if (t > T_LIMIT)
            return 1;
        static const double cs[4] = {0.0, 0.5, 0.5, 1.0};
        for (int s = 0; s < 4; s++) {
            for (int i = 0; i < NY; i++)
                z[i] = s == 0 ? y[i] : y[i] + cs[s] * h * k[s - 1][i];
            double ts = t + cs[s] * h;
            rhs5(c, u, ts, z, thrust(c, switching(c, u, ts, z)), k[s]);
        }
        for (int i = 0; i < NY; i++)
            y[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
        t += h;
    }
}

/* ---- accurate: CVODE arc by arc ------------------------------------------ */

typedef struct arc {
    const oa_case *c;
    const double *u;
    double beta;
    traj *tr;
} arc;

static int arc_rhs(double t, const double *y, double *f, void *user)
{
    const arc *a = user;
    if (!(y[Y_M] > 0.0))
        return -1;
    rhs5(a->c, a->u, t, y, a->beta, f);
    return 0;
}

static double ev_switch(double t, const double *y, void *user)
{
    const arc *a = user;
    return switching(a->c, a->u, t, y);
}

static double ev_mass(double t, const double *y, void *user)
{
    (void)t;
    const arc *a = user;
    return y[Y_M] - a->c->mk;
}

static int arc_sample(double t, const double *y, int event, void *ctx)
{
    (void)event;
    arc *a = ctx;
    traj_row(a->tr, t, y, a->beta);
    return 0;
}

/* Accurate: each arc with its thrust fixed, ended by R = 0 (falling on a
 * thrust arc, rising on a coast) or by m = m_k. Returns 0, 1 (undefined:
 * no m_k by T_LIMIT, or more switches than the model allows), -1 fatal. */
static int fly_accurate(const oa_case *c, const double *u, traj *tr, oa_end *e,
                        const tl_progress *inner, tl_error *err)
{
    double t = 0.0, y[NY];
    for (int i = 0; i < NY - 1; i++)
        y[i] = c->x0[i];
    y[Y_L4] = u[U_L4];
    double R0 = switching(c, u, t, y);
    /* On R = 0 at t0, the sign R takes next: R' = -(I/m) C2 tg/lambda. */
    int on = R0 > 0.0 || (R0 == 0.0 && u[U_C2] * u[U_C3] <= 0.0);
    e->first_on = on;
    e->nsw = 0;
    static const double atol[NY] = {1e-8, 1e-6, 1e-8, 1e-8, 1e-12};
    for (;;) {
        arc a = {c, u, on ? c->bmax : c->bmin, tr};
        tl_event ev[2] = {{"R = 0 (5.73)", ev_switch, on ? -1 : +1, 1},
                          {"m = m_k", ev_mass, -1, 1}};
        tl_ode_problem p = {NY, t, T_LIMIT, y, arc_rhs, &a, ev, 2, tr ? arc_sample : NULL, &a};
        tl_ode_opts o;
        tl_ode_opts_default(&o);
        o.rtol = 1e-10;
        o.atol_v = atol;
        o.out_step = tr ? 1.0 : 0.0;
        o.progress = inner ? inner->fn : NULL;
        o.progress_ctx = inner ? inner->ctx : NULL;
        tl_ode_report rep;
        tl_status st = tl_ode_solve(&p, &o, &rep, err);
        if (st != TL_OK)
            return st == TL_ECANCEL ? -2 : -1;
        t = rep.t_end;
        for (int i = 0; i < NY; i++)
            y[i] = rep.y_end[i];
        if (rep.stop_event == 1) {
            e->t = t, e->beta = a.beta;
            for (int i = 0; i < NY; i++)
                e->y[i] = y[i];
            terminal(c, u, e);
            return tr && tr->fail ? -1 : 0;
        }
        if (rep.stop_event != 0 || e->nsw >= MAXSW)
            return 1;
        add_switch(e, t);
        on = !on;
    }
}

/* ---- the penalty and its minimisation ------------------------------------ */

typedef struct pen_ctx {
    const oa_case *c;
    tl_iterlog *log;
} pen_ctx;

static int fly(const oa_case *c, const double *u, traj *tr, oa_end *e, tl_iterlog *log,
               tl_error *err)
{
    if (c->method == TL_ODE_RK4)
        return fly_book(c, u, tr, e);
    tl_progress inner = {tl_iterlog_inner_progress, log};
    return fly_accurate(c, u, tr, e, log ? &inner : NULL, err);
}

/* (5.78) as a function of (lambda4(t0), C2, C3) for the descent. */
static int penalty_fn(void *user, const double *x, double *f, double *violation, tl_error *err)
{
    pen_ctx *pc = user;
    oa_end e;
    int rc = fly(pc->c, x, NULL, &e, pc->log, err);
    if (rc == -2) /* the user stopped an inner solve: the log knows */
        return 1;
    if (rc != 0)
        return rc;
    *f = e.phi;
    *violation = e.viol;
    return 0;
}

/* ---- outputs, series, figures --------------------------------------------- */

enum {
    O_PENALTY, O_CONVERGED, O_ITER, O_NFEV, O_STARTS, O_LAM4, O_C2, O_C3, O_STRUCT, O_NSW,
    O_TSW1, O_TSW2, O_TSW3, O_TK, O_VXK, O_YK, O_VYK, O_MK, O_DY, O_HK, O_RK, O_TGK, O_H_STAR,
    O_COAST, NO
};

static const tl_output_def outputs[NO] = {
    [O_PENALTY] = TL_OUT_PURE("penalty", "penalty Φ (5.78)"),
    [O_CONVERGED] = TL_OUT_BOOL("converged", "descent converged (every |x_m - x| < ε)"),
    [O_ITER] = TL_OUT_PURE("iterations", "descent: sweeps over λ4(t0), C2, C3 (all starts)"),
    [O_NFEV] = TL_OUT_PURE("evaluations", "descent: trajectories flown"),
    [O_STARTS] = TL_OUT_PURE("starts", "descent: starts (1 + restarts)"),
    [O_LAM4] = TL_OUT("lam4_0", "λ4(t0)", "m/(kg s)", 1.0),
    [O_C2] = TL_OUT("c2", "C2 = λ2 (5.74)", "1/s", 1.0),
    [O_C3] = TL_OUT_PURE("c3", "C3 = tg ϑ(t0) (5.74)"),
    [O_STRUCT] = TL_OUT_TEXT("structure", "thrust program"),
    [O_NSW] = TL_OUT_PURE("switches", "thrust switches"),
    [O_TSW1] = TL_OUT("t_sw1", "first thrust switch", "s", 1.0),
    [O_TSW2] = TL_OUT("t_sw2", "second thrust switch", "s", 1.0),
    [O_TSW3] = TL_OUT("t_sw3", "third thrust switch", "s", 1.0),
    [O_TK] = TL_OUT("t_k", "end: time t_k", "s", 1.0),
    [O_VXK] = TL_OUT_MS("Vx_k", "end: V_x (the functional -J (5.63))"),
    [O_YK] = TL_OUT_KM("y_k", "end: altitude y"),
    [O_VYK] = TL_OUT_MS("Vy_k", "end: V_y"),
    [O_MK] = TL_OUT("m_k", "end: mass m", "kg", 1.0),
    [O_DY] = TL_OUT("dy", "end: miss y - h*", "m", 1.0),
    [O_HK] = TL_OUT("H_k", "end: Hamiltonian H(t_k) (5.39)", "m/s²", 1.0),
    [O_RK] = TL_OUT("R_k", "end: switching function R (5.73)", "m/(kg s)", 1.0),
    [O_TGK] = TL_OUT_PURE("tg_k", "end: tg ϑ"),
    [O_H_STAR] = TL_OUT_KM("h_star", "target altitude h*"),
    [O_COAST] = TL_OUT("coast", "time without thrust (β_min)", "s", 1.0),
};

enum { D_ITER, D_F, D_LGF, DNC };
static const tl_column descent_cols[DNC] = {
    {"iter", "iteration", "", 1.0},
    {"penalty", "penalty Φ (5.78)", "", 1.0},
    {"lg_penalty", "lg Φ", "", 1.0},
};

enum { SER_TRAJ, SER_DESCENT, SER_HISTORY, NSER };

static const tl_series_def series[NSER] = {
    [SER_TRAJ] = {"trajectory", "the optimal ascent: state, program and switching function",
                  traj_cols, NC},
    [SER_DESCENT] = {"descent", "the penalty against the sweep, and its lg", descent_cols, DNC},
    [SER_HISTORY] = {"history", "coordinate descent iteration history", tl_iterlog_cols,
                     TL_IL_N},
};

/* The thrust programs R allows ((5.72) with R of one minimum), named. */
static const char *structure_text(const oa_end *e)
{
    if (e->nsw == 0)
        return e->first_on ? TL_N_("full thrust throughout") : TL_N_("no thrust");
    if (e->nsw == 1)
        return e->first_on ? TL_N_("thrust, then coast") : TL_N_("coast, then thrust");
    if (e->nsw == 2 && e->first_on)
        return TL_N_("thrust, coast, thrust");
    return TL_N_("several switches");
}

static void summarise(tl_result *res, const oa_case *c, const double *u, const oa_end *e)
{
    tl_result_set(res, O_PENALTY, e->phi);
    tl_result_set(res, O_LAM4, u[U_L4]);
    tl_result_set(res, O_C2, u[U_C2]);
    tl_result_set(res, O_C3, u[U_C3]);
    tl_result_set_text(res, O_STRUCT, structure_text(e));
    tl_result_set(res, O_NSW, (double)e->nsw);
    for (int k = 0; k < 3 && k < e->nsw; k++)
        tl_result_set(res, O_TSW1 + (size_t)k, e->tsw[k]);
    tl_result_set(res, O_TK, e->t);
    tl_result_set(res, O_VXK, e->y[Y_VX]);
    tl_result_set(res, O_YK, e->y[Y_Y]);
    tl_result_set(res, O_VYK, e->y[Y_VY]);
    tl_result_set(res, O_MK, e->y[Y_M]);
    tl_result_set(res, O_DY, e->y[Y_Y] - c->h);
    tl_result_set(res, O_HK, e->H);
    tl_result_set(res, O_RK, e->R);
    tl_result_set(res, O_TGK, u[U_C3] - u[U_C2] * e->t);
    tl_result_set(res, O_H_STAR, c->h);
    /* The coast: the sum of the arcs without thrust, from the switches. */
    double coast = 0.0, t0 = 0.0;
    int on = e->first_on;
    for (int k = 0; k <= e->nsw && k <= MAXSW; k++) {
        double t1 = k < e->nsw && k < MAXSW ? e->tsw[k] : e->t;
        if (!on)
            coast += t1 - t0;
        t0 = t1, on = !on;
    }
    tl_result_set(res, O_COAST, coast);
}

static tl_status check(const double *si, tl_error *err)
{
    if (si[P_MK] >= si[P_M0])
        return tl_error_set(err, TL_EINVAL,
                            "mk = %g kg must be less than m0 = %g kg: the final mass of the "
                            "burn (5.62) is below the initial one",
                            si[P_MK], si[P_M0]);
    if (si[P_BMIN] > si[P_BMAX])
        return tl_error_set(err, TL_EINVAL,
                            "bmin = %g kg/s must not exceed bmax = %g kg/s (5.65)", si[P_BMIN],
                            si[P_BMAX]);
    if (si[P_W1] + si[P_W2] + si[P_W3] <= 0.0)
        return tl_error_set(err, TL_EINVAL,
                            "w1, w2, w3 are all 0: the penalty (5.78) needs a positive weight");
    return TL_OK;
}

static void case_from(const double *si, const tl_run_opts *opts, oa_case *c)
{
    *c = (oa_case){.x0 = {si[P_VX0], si[P_Y0], si[P_VY0], si[P_M0]},
                   .isp = si[P_ISP], .bmax = si[P_BMAX], .bmin = si[P_BMIN], .g = si[P_G],
                   .mk = si[P_MK], .h = si[P_H], .w = {si[P_W1], si[P_W2], si[P_W3]},
                   .method = opts->method == 1 ? TL_ODE_RK4 : TL_ODE_CVODE};
}

/* The starts of the descent: the entered guess with the entered d; while
 * the penalty stays above f_ok, the best point so far with d/10 and d/100
 * (a d as large as Appendix A's spans the whole valley of (5.78) along C2,
 * and the three points of (5.44) then say little); then other guesses with
 * d/10: lambda4(t0) at 0.9 and 0.75 of I lambda(t0)/m0, i.e. R(t0) (5.73)
 * just positive, with the entered C2, C3 and with C2/2. */
enum { START_GUESS, START_BEST, START_OTHER };
static const struct { int from; double dscale, f, c2scale; } starts[] = {
    {START_GUESS, 1.0, 0, 0},    {START_BEST, 0.1, 0, 0},      {START_BEST, 0.01, 0, 0},
    {START_OTHER, 0.1, 0.9, 1.0}, {START_OTHER, 0.1, 0.75, 1.0}, {START_OTHER, 0.1, 0.9, 0.5},
};
#define NSTARTS (sizeof starts / sizeof starts[0])

typedef struct opt_out {
    double x[NU], f;
    long iterations, nfev;
    size_t starts;
    int converged;
} opt_out;

static tl_status optimise(const oa_case *c, const double *si, tl_result *res, double *u,
                          opt_out *oo, tl_iterlog *log)
{
    pen_ctx pc = {c, log};
    double lo[NU] = {-100, -1, -100}, hi[NU] = {100, 1, 100};
    *oo = (opt_out){.f = INFINITY};
    for (size_t k = 0; k < NSTARTS && !log->stop; k++) {
        if (k > 0 && oo->f <= si[P_FOK])
            break;
        double d[NU] = {si[P_D1] * starts[k].dscale, si[P_D2] * starts[k].dscale,
                        si[P_D3] * starts[k].dscale};
        double x0[NU];
        for (int i = 0; i < NU; i++)
            x0[i] = starts[k].from == START_BEST && oo->starts ? oo->x[i] : u[i];
        if (starts[k].from == START_OTHER) {
            x0[U_C2] = u[U_C2] * starts[k].c2scale;
            x0[U_L4] = starts[k].f * c->isp * sqrt(1.0 + u[U_C3] * u[U_C3]) / c->x0[Y_M];
        }
        tl_cd_opts o = {.n = NU, .d = d, .eps = si[P_EPS], .max_iter = (long)si[P_MAXIT],
                        .lo = lo, .hi = hi, .f_ok = INFINITY};
        tl_error err = {0};
        tl_cd_out out;
        tl_status st = tl_cd_minimize(penalty_fn, &pc, x0, &o, log, &out, &err);
        oo->iterations += out.iterations;
        oo->nfev += out.nfev;
        if (st == TL_EINFEASIBLE)
            continue;
        if (st != TL_OK)
            return tl_result_fail_error(res, &err);
        oo->starts = k + 1;
        if (out.f < oo->f) {
            for (int i = 0; i < NU; i++)
                oo->x[i] = out.x[i];
            oo->f = out.f;
            oo->converged = out.converged;
        }
    }
    if (!isfinite(oo->f))
        return log->stop ? TL_OK
                         : tl_result_fail(res, TL_EINFEASIBLE,
                                          "the penalty (5.78) is undefined at every start: "
                                          "the mass never reaches m_k (R < 0 for good)");
    for (int i = 0; i < NU; i++)
        u[i] = oo->x[i];
    return TL_OK;
}

static tl_status descent_series(tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series[SER_DESCENT]);
    if (!s)
        return res->status;
    const tl_series *h = res->history;
    for (size_t r = 0; h && r < h->nrows; r++) {
        double f = tl_series_get(h, r, TL_IL_FUNCTIONAL);
        double row[DNC] = {tl_series_get(h, r, TL_IL_ITER), f, f > 0 ? log10(f) : NAN};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    oa_case c;
    case_from(si, opts, &c);
    res->method = c.method == TL_ODE_RK4
                      ? "book: Appendix A, RK4 h = 1 s, end at the first m < m_k"
                      : "accurate: CVODE, switches at R = 0, end at m = m_k";
    tl_series *s = tl_result_new_series(res, &series[SER_TRAJ]);
    if (!s)
        return res->status;
    double u[NU] = {si[P_LAM4], si[P_C2], si[P_C3]};
    tl_iterlog log;
    opt_out out = {0};
    int optimising = si[P_OPT] != 0.0;
    if (optimising) {
        res->history = tl_series_new(series[SER_HISTORY].name, series[SER_HISTORY].cols,
                                     series[SER_HISTORY].ncols);
        if (!res->history)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
        tl_iterlog_init(&log, res->history, opts->progress, opts->progress_ctx, opts->iterate,
                        opts->clock);
        if (optimise(&c, si, res, u, &out, &log) != TL_OK || res->status != TL_OK)
            return res->status;
    }
    /* the descent's table; when the guess is only flown, its one row is
     * the guess's penalty (added below) */
    if (descent_series(res) != TL_OK)
        return res->status;
    traj tr = {s, &c, u, 0, 0};
    oa_end e;
    tl_error err = {0};
    int rc = fly(&c, u, &tr, &e, NULL, &err);
    if (rc < 0)
        return tr.fail ? tl_result_fail(res, TL_ENOMEM, "out of memory")
                       : tl_result_fail_error(res, &err);
    if (rc > 0)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "the mass does not reach m_k = %g kg within %g s with λ4(t0) = "
                              "%g, C2 = %g, C3 = %g: R (5.73) stays negative (a coast "
                              "without end)",
                              c.mk, T_LIMIT, u[U_L4], u[U_C2], u[U_C3]);
    summarise(res, &c, u, &e);
    if (!optimising) {
        double row[DNC] = {0.0, e.phi, e.phi > 0 ? log10(e.phi) : NAN};
        if (tl_series_append(tl_result_series(res, series[SER_DESCENT].name), row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    if (optimising) {
        tl_result_set_bool(res, O_CONVERGED, out.converged);
        tl_result_set(res, O_ITER, (double)out.iterations);
        tl_result_set(res, O_NFEV, (double)out.nfev);
        tl_result_set(res, O_STARTS, (double)out.starts);
        if (tl_iterlog_user_stopped(&log)) {
            res->interrupted = 1;
            res->interrupted_at = log.best_iter;
            res->interrupted_after = log.iter;
        }
    }
    tl_result_note(res, "Φ = %.3g: y - h* = %.3g m, V_y = %.3g m/s, H = %.3g m/s²; V_x = %.2f m/s "
                     "at t_k = %.2f s",
                e.phi, e.y[Y_Y] - c.h, e.y[Y_VY], e.H, e.y[Y_VX], e.t);
    return TL_OK;
}

/* ---- figures ------------------------------------------------------------- */

#define SW_MARKS                                                                         \
    .nmarks = 2, .marks = {{"t_sw1", "thrust switch", NULL, NULL, NULL, 0},             \
                           {"t_sw2", "thrust switch", NULL, NULL, NULL, 0}}

static const tl_figure_def figures[] = {
    {.id = "program",
     .title = "Optimal program: mass flow ṁ(t) and tg ϑ(t) (5.72), (5.74)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "mass flow ṁ",
     .y2label = "tg ϑ",
     .ncurves = 2,
     .curves = {{"trajectory", "t", "mdot", "ṁ", 0, TL_CURVE_STEP, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"trajectory", "t", "tg", "tg ϑ = C3 - C2 t", 1, TL_CURVE_DASHED, NULL, NULL,
                 NULL, NULL, NULL, NULL}},
     SW_MARKS},
    {.id = "altitude",
     .title = "Altitude y(t) and the target h*",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "altitude y",
     .ncurves = 1,
     .curves = {{"trajectory", "t", "y", "y", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .threshold = "h_star"},
    {.id = "switching",
     .title = "Switching function R(t) (5.73) and the thrust",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "R",
     .y2label = "mass flow ṁ",
     .ncurves = 2,
     .curves = {{"trajectory", "t", "R", "R", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL, NULL,
                 NULL},
                {"trajectory", "t", "mdot", "ṁ", 1, TL_CURVE_STEP, NULL, NULL, NULL, NULL,
                 NULL, NULL}},
     SW_MARKS},
    {.id = "penalty",
     .title = "Penalty (5.78) against the iteration",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration",
     .ylabel = "penalty Φ",
     .y2label = "lg Φ",
     .ncurves = 2,
     .curves = {{"descent", "iter", "penalty", "Φ", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"descent", "iter", "lg_penalty", "lg Φ", 1, TL_CURVE_DASHED, NULL, NULL, NULL,
                 NULL, NULL, NULL}}},
};

const tl_problem tl_problem_optascent = {
    .id = "optascent",
    .chapter = 5,
    .section = "5.6",
    .kind = "task",
    .title = "Optimal ascent program of a single-stage vehicle (Appendix A)",
    .title_ru = "Оптимальная программа выведения (приложение А)",
    .about = "Section 5.6 and Appendix A: the ascent of a single-stage vehicle to the "
             "altitude h* with V_y = 0 and the largest V_x, the propellant burnt to m_k. Flat "
             "gravity g = const, no air; states V_x, y, V_y, m (5.60), controls cos ϑ, sin ϑ "
             "and ṁ in [β_min, β_max] (5.64)-(5.65); J = -V_x(t_k) (5.63), t_k free, the end "
             "at m = m_k. Derivation (the book's (5.75)-(5.77) are lost): H = ṁ R + λ2 V_y - "
             "λ3 g (5.66) with R = I λ/m - λ4 (5.73), λ = sqrt(λ1² + λ3²); the adjoints (5.67) "
             "give λ1 = 1 (5.68), λ2 = C2, λ3 = C3 - C2 t, so H is largest with the thrust "
             "along (λ1, λ3) (5.71), the linear-tangent law tg ϑ = C3 - C2 t (5.74), and with "
             "ṁ = β_max for R > 0, β_min for R < 0 (5.72); λ4' = I ṁ λ/m². These 5 equations "
             "are flown from (V_x0, y0, V_y0, m0, λ4(t0)); the unknowns λ4(t0), C2, C3 must "
             "give y = h*, V_y = 0 and, t_k being free, H(t_k) = 0 (5.39). Newton fails on the "
             "bang-bang control, so Appendix A minimises the penalty (5.78) Φ = w1 (y - h*)² "
             "+ w2 V_y² + w3 H(t_k)² by the parabolic coordinate descent (5.44) (d = 0.02, "
             "ε = 1e-6, 100 sweeps, the best of x_m, x ± d, x kept). While Φ > Φ_ok the "
             "descent restarts from its best point with d/10 and d/100 (d = 0.02 spans the "
             "whole valley of Φ along C2), then from other guesses (R(t0) just positive). "
             "Data of Appendix A: V_x0 = 2500 m/s, y0 = 80 km, V_y0 = 1100 m/s, m0 = 15000 kg, "
             "β_max = 100 kg/s, β_min = 0, g = 9.2 m/s², m_k = 1500 kg, h* = 400 km, the "
             "guess C2 = 0.008, C3 = 0.7 and λ4(t0) printed garbled as a negative constant: "
             "here -1 (full thrust at the start). I_sp is printed as 300 m/s; here 3000: with "
             "300 the thrust of 30 kN is below the weight (138 kN) and full thrust reaches "
             "only 150 km, while 3000 m/s (a liquid engine, 1.3) gives 204.5 km with the "
             "guess. [derived] R' = (I/m) λ' = -(I/m) C2 tg ϑ/λ with or without thrust, so R "
             "has one minimum, at tg ϑ = 0: the thrust is full, or full-coast-full (the "
             "intermediate coast of Fig. 5.1). H is constant along the solution (the problem "
             "is autonomous); on a coast H = C2 V_y - λ3 g, so H = 0 would put the apex at "
             "t = C3/C2, the middle of the coast (R is symmetric about it): the last burn "
             "would start falling with tg ϑ < 0 and could not end at V_y = 0, and full thrust "
             "cannot reach 400 km. With these data the three conditions do not hold "
             "together: the minimum of Φ is a compromise with H(t_k) > 0, met by y and V_y to "
             "sqrt(Φ/w1) and sqrt(Φ/w2), and the descent creeps along a valley (the "
             "physical optimum is a burn, a coast to the apex at h* and a final burn that "
             "shrinks to nothing: with these data one burn of all the propellant, C2 ≈ "
             "0.002 1/s, and a coast to the apex at 400 km give V_x ≈ 9140 m/s). Methods: book, RK4 with h = 1 s, the thrust chosen in "
             "every stage from R, the end at the first step start with m < m_k (a full-thrust "
             "flight ends at 1400 kg, t = 136 s), so Φ jumps with the step; accurate, CVODE "
             "arc by arc with the switches as events R = 0 and the end exactly at m = m_k. "
             "optimize = off flies the guess.",
    .params = params,
    .nparams = NP,
    .check = check,
    .run = run,
    .methods = (const tl_method_def[]){
        {"accurate", "accurate: CVODE, switches at R = 0, end at m = m_k"},
        {"book", "book: Appendix A, RK4 h = 1 s"}},
    .nmethods = 2,
    .outputs = outputs,
    .noutputs = NO,
    .series = series,
    .nseries = NSER,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
};
