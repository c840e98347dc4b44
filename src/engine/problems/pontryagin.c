/* pontryagin: tasks 5.2-5.4 (L3493-L3513), the maximum principle of
 * section 5.2 on the double integrator x'' = u:
 *
 *   5.2  time-optimal transfer with |u| <= 1 from (x0, v0) to (0, 0);
 *   5.3  minimum energy J = int u^2/2 dt to (x_k, v_k) at a given t_k;
 *   5.4  the combined J = int (1 + u^2/2) dt with |u| <= 1, free t_k,
 *        from (x0, v0) to (0, 0).
 *
 * For all three the Hamiltonian (5.32) is H = l1 v + l2 u - F(u) with
 * F = 1, u^2/2 or 1 + u^2/2; the adjoint system (5.35)-(5.36) is
 * l1' = -dH/dx = 0, l2' = -dH/dv = -l1, so l1 is a constant and
 * l2 = l2(0) - l1 t is linear in t. The control of max H (5.34) is
 * u = sign l2 (5.2), u = l2 (5.3) and u = sat(l2) = max(-1, min(1, l2))
 * (5.4). The final state is given, so (5.37) gives no condition on l(t_k);
 * a free t_k adds H(t_k) = 0 (5.39), and H is constant along the solution
 * (an autonomous problem), so H = 0 everywhere.
 *
 * Two methods: "analytic", the closed forms derived in the help text
 * (about) and below; "shooting", the maximum principle solved numerically
 * by optim/shooting.h (5.41)-(5.42): z = (l1, l2(0)[, t_k]), the state and
 * adjoint integrated by RK4 with the steps cut at the corners of the
 * control (where l2 crosses 0 or +-1), Psi = (x(t_k) - x_k, v(t_k) - v_k
 * [, H(t_k)]).
 */
#include <math.h>
#include <string.h>

#include "optim/iterlog.h"
#include "optim/shooting.h"
#include "problem.h"

enum { C_TIME = 0, C_ENERGY = 1, C_COMBINED = 2 };
enum { M_ANALYTIC = 0, M_SHOOTING = 1 };
enum { P_CASE, P_X0, P_V0, P_XK, P_VK, P_TK, NP };

static const tl_choice case_options[] = {
    {"timeopt", "5.2: minimum time, |u| <= 1, to (0, 0)", C_TIME},
    {"energy", "5.3: minimum energy ∫u²/2 dt to (x_k, v_k) at t_k", C_ENERGY},
    {"combined", "5.4: ∫(1 + u²/2) dt, |u| <= 1, free t_k, to (0, 0)", C_COMBINED},
};

#define NUM(nm, lab, sym, def, lo, hi, fl) {nm, lab, sym, "", 1.0, def, lo, hi, fl, NULL}

static const tl_param_def params[NP] = {
    [P_CASE] = {"case", "problem (task)", "", "", 1.0, C_TIME, 0, 2, TL_P_KEY, NULL, NULL,
                TL_PK_CHOICE, case_options, 3},
    [P_X0] = NUM("x0", "initial position x(0)", "x0", 1, -100, 100, TL_P_KEY),
    [P_V0] = NUM("v0", "initial velocity ẋ(0)", "v0", 1, -100, 100, TL_P_KEY),
    [P_XK] = NUM("xk", "final position x(t_k) (5.3)", "x_k", 1, -100, 100, 0),
    [P_VK] = NUM("vk", "final velocity ẋ(t_k) (5.3)", "v_k", 3, -100, 100, 0),
    [P_TK] = {"tk", "final time t_k (5.3; lost in the book, 1 chosen)", "t_k", "", 1.0, 1, 0,
              100, TL_P_MIN_OPEN, NULL,
              "the transfer takes a positive time", TL_PK_NUMBER, NULL, 0},
};

enum { O_TK, O_J, O_TS, O_NSW, O_T1, O_T2, O_A, O_B, O_L1, O_L20, O_U0, O_HDEV, O_MISS,
       O_ITER, O_XS, O_VS, O_X1, O_V1, O_X2, O_V2, NOUT };

static const tl_output_def outputs[NOUT] = {
    [O_TK] = TL_OUT_PURE("tk", "final time t_k"),
    [O_J] = TL_OUT_PURE("J", "functional J"),
    [O_TS] = TL_OUT_PURE("ts", "switch time t_s (5.2)"),
    [O_NSW] = TL_OUT_PURE("switches", "number of control switches (5.2)"),
    [O_T1] = TL_OUT_PURE("t1", "end of the first arc |u| = 1 (5.4)"),
    [O_T2] = TL_OUT_PURE("t2", "start of the last arc |u| = 1 (5.4)"),
    [O_A] = TL_OUT_PURE("a", "control u = a + b t: a (5.3)"),
    [O_B] = TL_OUT_PURE("b", "control u = a + b t: b (5.3)"),
    [O_L1] = TL_OUT_PURE("lambda1", "adjoint λ1 (constant)"),
    [O_L20] = TL_OUT_PURE("lambda20", "initial adjoint λ2(0)"),
    [O_U0] = TL_OUT_PURE("u0", "initial control u(0)"),
    [O_HDEV] = TL_OUT_PURE("Hdev", "max |H - H(0)| along the solution"),
    [O_MISS] = TL_OUT_PURE("miss", "terminal miss max(|x - x_k|, |v - v_k|)"),
    [O_ITER] = TL_OUT_PURE("iterations", "shooting: Newton iterations"),
    [O_XS] = TL_OUT_PURE("xs", "switch point x"),
    [O_VS] = TL_OUT_PURE("vs", "switch point v"),
    [O_X1] = TL_OUT_PURE("x1", "end of the first arc: x"),
    [O_V1] = TL_OUT_PURE("v1", "end of the first arc: v"),
    [O_X2] = TL_OUT_PURE("x2", "start of the last arc: x"),
    [O_V2] = TL_OUT_PURE("v2", "start of the last arc: v"),
};

enum { T_T, T_X, T_V, T_U, T_L2, T_H, T_N };
static const tl_column traj_cols[T_N] = {
    [T_T] = {"t", "time t", "", 1.0},
    [T_X] = {"x", "position x", "", 1.0},
    [T_V] = {"v", "velocity v = ẋ", "", 1.0},
    [T_U] = {"u", "control u", "", 1.0},
    [T_L2] = {"l2", "adjoint λ2", "", 1.0},
    [T_H] = {"H", "Hamiltonian H", "", 1.0},
};
static const tl_column phase_cols[2] = {
    {"x", "position x", "", 1.0},
    {"v", "velocity v = ẋ", "", 1.0},
};

enum { S_TRAJ, S_SWITCH, S_FAMILY, S_HISTORY, NSERIES };
static const tl_series_def series[NSERIES] = {
    [S_TRAJ] = {"traj", "the optimal trajectory, control and adjoint", traj_cols, T_N},
    [S_SWITCH] = {"switch", "switching curve x = -v|v|/2", phase_cols, 2},
    [S_FAMILY] = {"family", "optimal trajectories from other starts", phase_cols, 2},
    [S_HISTORY] = {"history", "shooting iteration history", tl_iterlog_cols, TL_IL_N},
};

/* ---- the solution as arcs of a linear control ------------------------- */

/* An arc of u(t) = u0 + u1 (t - t0) for t0 <= t <= t0 + dt. */
typedef struct arc {
    double t0, dt, u0, u1;
} arc;

typedef struct plan {
    int c;              /* C_TIME, C_ENERGY, C_COMBINED */
    double x0, v0;
    int narc;
    arc a[3];
    double tk, l1, l20; /* l2(t) = l20 - l1 t */
} plan;

/* The running cost F(u) of (5.29): 1, u^2/2 or 1 + u^2/2. */
static double cost(int c, double u)
{
    return c == C_TIME ? 1.0 : c == C_ENERGY ? 0.5 * u * u : 1.0 + 0.5 * u * u;
}

/* H = l1 v + l2 u - F(u) (5.32). */
static double hamiltonian(int c, double l1, double l2, double v, double u)
{
    return l1 * v + l2 * u - cost(c, u);
}

/* The state at time t of a plan (exact: x'' = u, u linear on each arc). */
static void plan_state(const plan *p, double t, double *x, double *v, double *u)
{
    double xx = p->x0, vv = p->v0, uu = p->narc ? p->a[0].u0 : 0.0;
    for (int i = 0; i < p->narc; i++) {
        const arc *a = &p->a[i];
        double tau = fmin(fmax(t - a->t0, 0.0), a->dt);
        uu = a->u0 + a->u1 * tau;
        double nx = xx + vv * tau + a->u0 * tau * tau / 2 + a->u1 * tau * tau * tau / 6;
        vv += a->u0 * tau + a->u1 * tau * tau / 2;
        xx = nx;
        if (t <= a->t0 + a->dt)
            break;
    }
    *x = xx;
    *v = vv;
    if (u)
        *u = uu;
}

/* J = int F(u) dt over the arcs (u^2 of a linear u integrated exactly). */
static double plan_cost(const plan *p)
{
    double J = 0.0;
    for (int i = 0; i < p->narc; i++) {
        const arc *a = &p->a[i];
        double d = a->dt, u2 = a->u0 * a->u0 * d + a->u0 * a->u1 * d * d +
                               a->u1 * a->u1 * d * d * d / 3;
        J += (p->c == C_ENERGY ? 0.0 : d) + (p->c == C_TIME ? 0.0 : 0.5 * u2);
    }
    return J;
}

static void add_arc(plan *p, double dt, double u0, double u1)
{
    double t0 = p->narc ? p->a[p->narc - 1].t0 + p->a[p->narc - 1].dt : 0.0;
    if (dt > 0.0)
        p->a[p->narc++] = (arc){t0, dt, u0, u1};
    p->tk = t0 + fmax(dt, 0.0);
}

/* The side of the switching curve x = -v|v|/2 (task 5.2): sigma > 0 above
 * it (decelerate first, u = -1), sigma < 0 below it. */
static double sigma_of(double x, double v)
{
    return x + 0.5 * v * fabs(v);
}

static double sgn(double a)
{
    return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0;
}

/* 5.2 by the synthesis: with s = sign sigma, the first arc u = -s keeps
 * s x + v^2/2 = E (E = s x0 + v0^2/2) and meets the curve at
 * s v = -sqrt(E): t_s = s v0 + sqrt(E), t_k = s v0 + 2 sqrt(E). The
 * adjoint l2 = s (t - t_s)/(t_k - t_s) changes sign at t_s and
 * |l2(t_k)| = 1 gives H(t_k) = 0. On the curve (s = 0) one arc
 * u = -sign v0 of |v0|, with l1 = 0, l2 = u. */
static void plan_time(double x0, double v0, plan *p)
{
    double s = sgn(sigma_of(x0, v0));
    *p = (plan){.c = C_TIME, .x0 = x0, .v0 = v0};
    if (s == 0.0) {
        double u = -sgn(v0);
        add_arc(p, fabs(v0), u, 0.0);
        p->l1 = 0.0;
        p->l20 = u;
        return;
    }
    double E = s * x0 + 0.5 * v0 * v0, r = sqrt(E);
    double ts = s * v0 + r, tk = s * v0 + 2 * r, k = 1.0 / (tk - ts);
    add_arc(p, ts, -s, 0.0);
    add_arc(p, tk - ts, s, 0.0);
    p->l1 = -s * k;
    p->l20 = -s * k * ts;
}

/* 5.3: u = l2 = a + b t; x(t_k) = x_k, v(t_k) = v_k give
 * b = (6 dv T - 12 dx)/T^3, a = (6 dx - 2 dv T)/T^2 with
 * dv = v_k - v0, dx = x_k - x0 - v0 T, T = t_k. */
static void plan_energy(double x0, double v0, double xk, double vk, double T, plan *p)
{
    double dv = vk - v0, dx = xk - x0 - v0 * T;
    double b = (6 * dv * T - 12 * dx) / (T * T * T), a = (6 * dx - 2 * dv * T) / (T * T);
    *p = (plan){.c = C_ENERGY, .x0 = x0, .v0 = v0};
    add_arc(p, T, a, b);
    p->l1 = -b;
    p->l20 = a;
}

/* The ramp of 5.4 run backwards from its end, scaled: with s = k sigma
 * (sigma the time before the ramp ends), v = V(s)/k, x = X(s)/k^2. */
static double ramp_V(double s)
{
    return -0.5 - s + 0.5 * s * s;
}

static double ramp_X(double s)
{
    return 0.125 + 0.5 * s + 0.5 * s * s - s * s * s / 6;
}

/* 5.4 by the synthesis (derived in the help text). Mirrored so that the
 * control rises from -1 to +1 (s = sign sigma; H is even in (x, v, u, l)):
 * l2 = l20 + k t, l1 = -k, u = sat(l2), and H = 0 at t_k with v = 0,
 * |u| = 1 needs |l2(t_k)| = 3/2. So the last arc u = +1 lasts 1/(2k) and
 * starts at v = -1/(2k), x = 1/(8k^2); the ramp u = -1 + k tau lasts 2/k
 * and starts at v = -1/(2k), x = 43/(24k^2); before it the arc u = -1
 * keeps x + v^2/2 = 23/(12k^2). Region A (that first arc exists,
 * T1 = v0 + 1/(2k) >= 0): k = sqrt(23/(12 E)). Region B (the start on the
 * ramp, x0/v0^2 < 43/6): the root s of X(s) - (x0/v0^2) V(s)^2 in [0, 2]
 * by bisection (X/V^2 rises from 1/2 to 43/6), k = V(s)/v0. On the
 * switching curve: the last arc alone, k = 1/(2|v0|). */
static void plan_combined(double x0, double v0, plan *p)
{
    double s = sgn(sigma_of(x0, v0));
    *p = (plan){.c = C_COMBINED, .x0 = x0, .v0 = v0};
    if (s == 0.0) {
        double u = -sgn(v0), k = 1.0 / (2 * fabs(v0));
        add_arc(p, fabs(v0), u, 0.0);
        p->l1 = -u * k;
        p->l20 = u;
        return;
    }
    double x = s * x0, v = s * v0, E = x + 0.5 * v * v, k = sqrt(23.0 / (12.0 * E));
    double T1 = v + 1.0 / (2 * k);
    if (T1 >= 0.0) {
        add_arc(p, T1, -s, 0.0);
        add_arc(p, 2.0 / k, -s, s * k);
        add_arc(p, 1.0 / (2 * k), s, 0.0);
        p->l20 = s * (-1.0 - k * T1);
    } else {
        double q = x / (v * v), lo = 0.0, hi = 2.0;
        for (int i = 0; i < 80; i++) {
            double m = 0.5 * (lo + hi), V = ramp_V(m);
            if (ramp_X(m) - q * V * V < 0.0)
                lo = m;
            else
                hi = m;
        }
        double sr = 0.5 * (lo + hi);
        k = ramp_V(sr) / v;
        add_arc(p, sr / k, s * (1.0 - sr), s * k);
        add_arc(p, 1.0 / (2 * k), s, 0.0);
        p->l20 = s * (1.0 - sr);
    }
    p->l1 = -s * k;
}

static void plan_for(int c, double x0, double v0, const double *si, plan *p)
{
    if (c == C_TIME)
        plan_time(x0, v0, p);
    else if (c == C_ENERGY)
        plan_energy(x0, v0, si[P_XK], si[P_VK], si[P_TK], p);
    else
        plan_combined(x0, v0, p);
}

/* ---- the shooting method ------------------------------------------------ */

/* The control of max H (5.34) on a piece where l2 stays on one side of
 * the corners: branch -1/+1 saturated, 0 the inner solution. */
static int branch_of(int c, double l2)
{
    if (c == C_TIME)
        return l2 >= 0 ? 1 : -1;
    if (c == C_COMBINED)
        return l2 > 1 ? 1 : l2 < -1 ? -1 : 0;
    return 0;
}

static double control(int c, int br, double l2)
{
    return br ? br : (c == C_TIME ? sgn(l2) : l2);
}

typedef struct flight {
    double x, v, J, Hdev, H0;
} flight;

typedef struct shot {
    int c;
    double x0, v0, xk, vk, tk; /* tk: fixed (5.3) */
    long nstep;
    tl_series *out;            /* rows of the trajectory, or NULL */
} shot;

static int put_row(tl_series *s, double t, double x, double v, double u, double l2, double H)
{
    double row[T_N] = {t, x, v, u, l2, H};
    return s && tl_series_append(s, row) != TL_OK;
}

/* One RK4 step of (x, v, J)' = (v, u, F(u)) with l2 = l2s - l1 tau, the
 * branch of the control fixed over the step (no corner inside). */
static void rk4_piece(int c, int br, double l1, double l2s, double h, double *y)
{
    double k[4][3], l2[4] = {l2s, l2s - l1 * h / 2, l2s - l1 * h / 2, l2s - l1 * h};
    double w[4] = {0, 0.5, 0.5, 1};
    for (int i = 0; i < 4; i++) {
        double v = y[1] + (i ? w[i] * h * k[i - 1][1] : 0.0);
        double u = control(c, br, l2[i]);
        k[i][0] = v;
        k[i][1] = u;
        k[i][2] = cost(c, u);
    }
    for (int j = 0; j < 3; j++)
        y[j] += h / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
}

/* Integrates the state and adjoint systems from (x0, v0), l1, l2(0) to t_k
 * with the control of max H, cutting the steps at the corners where l2
 * crosses 0 (5.2) or +-1 (5.4). Nonzero: out of memory. */
static int fly(const shot *sh, double l1, double l20, double tk, flight *f)
{
    int c = sh->c;
    double y[3] = {sh->x0, sh->v0, 0.0}, t = 0.0, h = tk / (double)sh->nstep;
    double corners[2] = {c == C_TIME ? 0.0 : -1.0, 1.0};
    int ncorner = c == C_TIME ? 1 : c == C_COMBINED ? 2 : 0;
    double u0 = control(c, branch_of(c, l20), l20);
    f->H0 = hamiltonian(c, l1, l20, sh->v0, u0);
    f->Hdev = 0.0;
    if (put_row(sh->out, 0.0, y[0], y[1], u0, l20, f->H0))
        return 1;
    for (long i = 0; i < sh->nstep; i++) {
        double te = (i + 1 == sh->nstep) ? tk : (double)(i + 1) * h;
        /* the cuts of this step: its corners in time order */
        double cut[3];
        int ncut = 0;
        double l2s = l20 - l1 * t, l2e = l20 - l1 * te;
        for (int j = 0; j < ncorner; j++)
            if ((l2s - corners[j]) * (l2e - corners[j]) < 0.0)
                cut[ncut++] = t + (l2s - corners[j]) / l1;
        if (ncut == 2 && cut[1] < cut[0]) {
            double tmp = cut[0];
            cut[0] = cut[1];
            cut[1] = tmp;
        }
        cut[ncut++] = te;
        for (int j = 0; j < ncut; j++) {
            double ta = t, l2a = l20 - l1 * ta, dt = cut[j] - ta;
            int br = branch_of(c, l20 - l1 * (ta + 0.5 * dt));
            rk4_piece(c, br, l1, l2a, dt, y);
            t = cut[j];
            double l2 = l20 - l1 * t, u = control(c, br, l2);
            double H = hamiltonian(c, l1, l2, y[1], u);
            f->Hdev = fmax(f->Hdev, fabs(H - f->H0));
            if (put_row(sh->out, t, y[0], y[1], u, l2, H))
                return 1;
        }
    }
    f->x = y[0];
    f->v = y[1];
    f->J = y[2];
    return 0;
}

/* Psi(z) (5.42): z = (l1, l2(0)) for 5.3, (l1, l2(0), t_k) otherwise;
 * Psi = (x(t_k) - x_k, v(t_k) - v_k[, H(t_k)]) by (5.28) and (5.39). */
static int psi_fn(const double *z, double *psi, void *user)
{
    const shot *sh = user;
    double tk = sh->c == C_ENERGY ? sh->tk : z[2];
    flight f;
    if (!(tk > 0.0) || !(tk < 1e4))
        return 1;
    if (fly(sh, z[0], z[1], tk, &f))
        return -1;
    psi[0] = f.x - sh->xk;
    psi[1] = f.v - sh->vk;
    if (sh->c != C_ENERGY) {
        double l2 = z[1] - z[0] * tk;
        psi[2] = hamiltonian(sh->c, z[0], l2, f.v, control(sh->c, branch_of(sh->c, l2), l2));
    }
    return 0;
}

/* ---- outputs and series ---------------------------------------------------- */

/* The times where l2 = l20 - l1 t crosses value inside (0, tk), or NAN. */
static double crossing(double l1, double l20, double value, double tk)
{
    if (l1 == 0.0)
        return NAN;
    double t = (l20 - value) / l1;
    return t > 0.0 && t < tk ? t : NAN;
}

/* The outputs every method sets from l1, l2(0), t_k and the state at
 * given times (state: a plan or a flown trajectory). */
typedef struct answer {
    int c;
    double tk, J, l1, l20, Hdev, miss;
    const plan *pl;           /* the analytic plan, or NULL */
    const tl_series *traj;    /* the flown trajectory otherwise */
} answer;

static void state_at(const answer *an, double t, double *x, double *v)
{
    if (an->pl) {
        plan_state(an->pl, t, x, v, NULL);
        return;
    }
    const tl_series *s = an->traj;
    size_t i = 1;
    while (i + 1 < s->nrows && tl_series_get(s, i, T_T) < t)
        i++;
    /* between rows i-1 and i: the cubic Hermite of x and v (x' = v, v' = u) */
    double ta = tl_series_get(s, i - 1, T_T), tb = tl_series_get(s, i, T_T);
    double xa = tl_series_get(s, i - 1, T_X), xb = tl_series_get(s, i, T_X);
    double va = tl_series_get(s, i - 1, T_V), vb = tl_series_get(s, i, T_V);
    double w = tb > ta ? (t - ta) / (tb - ta) : 1.0;
    *v = va + w * (vb - va);
    double hh = tb - ta, w2 = w * w, w3 = w2 * w;
    *x = (2 * w3 - 3 * w2 + 1) * xa + (w3 - 2 * w2 + w) * hh * va + (-2 * w3 + 3 * w2) * xb +
         (w3 - w2) * hh * vb;
}

static void set_point(tl_result *res, const answer *an, double t, size_t ox, size_t ov)
{
    double x, v;
    if (!isfinite(t))
        return;
    state_at(an, t, &x, &v);
    tl_result_set(res, ox, x);
    tl_result_set(res, ov, v);
}

static void set_outputs(tl_result *res, const answer *an)
{
    tl_result_set(res, O_TK, an->tk);
    tl_result_set(res, O_J, an->J);
    tl_result_set(res, O_L1, an->l1);
    tl_result_set(res, O_L20, an->l20);
    tl_result_set(res, O_U0, control(an->c, branch_of(an->c, an->l20), an->l20));
    tl_result_set(res, O_HDEV, an->Hdev);
    tl_result_set(res, O_MISS, an->miss);
    if (an->c == C_TIME) {
        double ts = crossing(an->l1, an->l20, 0.0, an->tk);
        tl_result_set(res, O_NSW, isfinite(ts) ? 1.0 : 0.0);
        if (isfinite(ts))
            tl_result_set(res, O_TS, ts);
        set_point(res, an, ts, O_XS, O_VS);
    } else if (an->c == C_ENERGY) {
        tl_result_set(res, O_A, an->l20);
        tl_result_set(res, O_B, -an->l1);
    } else {
        /* l2 rises (or falls) through the ramp -1..1 */
        double s = an->l1 < 0 ? 1.0 : -1.0;
        double t1 = crossing(an->l1, an->l20, -s, an->tk);
        double t2 = crossing(an->l1, an->l20, s, an->tk);
        tl_result_set(res, O_T1, isfinite(t1) ? t1 : 0.0);
        tl_result_set(res, O_T2, isfinite(t2) ? t2 : 0.0);
        set_point(res, an, t1, O_X1, O_V1);
        set_point(res, an, t2, O_X2, O_V2);
    }
}

#define ARC_SAMPLES 80

/* The analytic trajectory: ARC_SAMPLES rows on each arc, both ends (a
 * switch shows u on either side). */
static int sample_plan(const plan *p, tl_series *s, double *Hdev)
{
    double H0 = NAN;
    *Hdev = 0.0;
    for (int i = 0; i < p->narc; i++) {
        const arc *a = &p->a[i];
        for (int j = 0; j <= ARC_SAMPLES; j++) {
            double tau = a->dt * j / ARC_SAMPLES, t = a->t0 + tau, x, v;
            double u = a->u0 + a->u1 * tau, l2 = p->l20 - p->l1 * t;
            plan_state(p, t, &x, &v, NULL);
            double H = hamiltonian(p->c, p->l1, l2, v, u);
            if (isnan(H0))
                H0 = H;
            *Hdev = fmax(*Hdev, fabs(H - H0));
            if (put_row(s, t, x, v, u, l2, H))
                return 1;
        }
    }
    return 0;
}

#define NFAMILY 10
#define FAMILY_SAMPLES 60

static int append_xy(tl_series *s, double x, double v)
{
    double row[2] = {x, v};
    return tl_series_append(s, row) != TL_OK;
}

/* The family of the phase portrait: for 5.2 and 5.4 the optimal
 * trajectories from NFAMILY starts on an ellipse through the size of the
 * chosen start; for 5.3 the transfers to (x_k, v_k) in 0.5..2 t_k. Each
 * trajectory is followed by a NAN row (a break in the line). */
static int family(int c, const double *si, tl_series *s)
{
    double x0 = si[P_X0], v0 = si[P_V0];
    double R = fmax(fmax(fabs(x0), 0.5 * v0 * v0), 0.5);
    for (int j = 0; j < NFAMILY; j++) {
        plan p;
        if (c == C_ENERGY) {
            double sc = 0.5 + 1.5 * j / (NFAMILY - 1);
            plan_energy(x0, v0, si[P_XK], si[P_VK], si[P_TK] * sc, &p);
        } else {
            double th = 2 * 3.14159265358979323846 * (j + 0.25) / NFAMILY;
            plan_for(c, R * cos(th), sqrt(2 * R) * sin(th), si, &p);
        }
        for (int k = 0; k <= FAMILY_SAMPLES; k++) {
            double x, v;
            plan_state(&p, p.tk * k / FAMILY_SAMPLES, &x, &v, NULL);
            if (append_xy(s, x, v))
                return 1;
        }
        if (append_xy(s, NAN, NAN))
            return 1;
    }
    return 0;
}

static int switching_curve(tl_series *s, double vmax)
{
    for (int k = -50; k <= 50; k++) {
        double v = vmax * k / 50.0;
        if (append_xy(s, -0.5 * v * fabs(v), v))
            return 1;
    }
    return 0;
}

/* ---- the run --------------------------------------------------------------- */

static tl_status check(const double *si, tl_error *err)
{
    int c = (int)si[P_CASE];
    if (c != C_ENERGY && si[P_X0] == 0.0 && si[P_V0] == 0.0)
        return tl_error_set(err, TL_EINVAL,
                            "x0 = 0, v0 = 0: the start is already the target (0, 0), there "
                            "is nothing to transfer; choose (x0, v0) != (0, 0)");
    return TL_OK;
}

static tl_status run_analytic(const double *si, int c, tl_result *res, tl_series *traj)
{
    plan p;
    plan_for(c, si[P_X0], si[P_V0], si, &p);
    answer an = {.c = c, .tk = p.tk, .J = plan_cost(&p), .l1 = p.l1, .l20 = p.l20, .pl = &p};
    double x, v;
    if (sample_plan(&p, traj, &an.Hdev))
        return TL_ENOMEM;
    plan_state(&p, p.tk, &x, &v, NULL);
    double xk = c == C_ENERGY ? si[P_XK] : 0.0, vk = c == C_ENERGY ? si[P_VK] : 0.0;
    an.miss = fmax(fabs(x - xk), fabs(v - vk));
    res->method = c == C_TIME       ? "analytic: the synthesis by the switching curve (5.2)"
                  : c == C_ENERGY ? "analytic: u = a + b t from the end conditions (5.3)"
                                  : "analytic: the synthesis -1 / ramp / +1 with H = 0 (5.4)";
    set_outputs(res, &an);
    return TL_OK;
}

/* The shooting guesses: a crude final time from the size of the start and
 * l2 running from d to the opposite corner, for both signs d of the first
 * control (the synthesis is not used: the better converged root wins). */
static void guess(int c, const double *si, int a, double *z)
{
    double d = a % 2 ? 1.0 : -1.0, f = a < 2 ? 1.0 : 2.0;
    double tk = f * (2.0 * sqrt(fabs(si[P_X0])) + fabs(si[P_V0]) + 1.0);
    double l2a = c == C_TIME ? d : 1.2 * d, l2b = c == C_TIME ? -d : -1.5 * d;
    z[0] = (l2a - l2b) / tk;
    z[1] = l2a;
    z[2] = tk;
}

static tl_status run_shooting(const double *si, const tl_run_opts *opts, int c,
                              tl_result *res, tl_series *traj)
{
    shot sh = {.c = c, .x0 = si[P_X0], .v0 = si[P_V0], .nstep = 200};
    if (c == C_ENERGY) {
        sh.xk = si[P_XK];
        sh.vk = si[P_VK];
        sh.tk = si[P_TK];
    }
    res->history = tl_series_new(series[S_HISTORY].name, tl_iterlog_cols, TL_IL_N);
    if (!res->history)
        return TL_ENOMEM;
    tl_iterlog log;
    tl_iterlog_init(&log, res->history, opts->progress, opts->progress_ctx, opts->iterate,
                    opts->clock);
    tl_shoot_opts so;
    tl_shoot_opts_default(&so);
    so.tol = 1e-10;
    size_t n = c == C_ENERGY ? 2 : 3;
    double best[3] = {0, 0, 0}, bestJ = INFINITY, bestv = INFINITY;
    long iters = 0;
    int used_lm = 0;
    tl_error err = {0};
    tl_status st = TL_ENOCONV;
    /* both signs of the first control from t_k guessed, then from twice
     * that if neither converged */
    for (int a = 0; a < (c == C_ENERGY ? 1 : 4) && !(a == 2 && st == TL_OK); a++) {
        double z[3] = {0.0, 0.0, 0.0};
        tl_shoot_report rep;
        if (c != C_ENERGY)
            guess(c, si, a, z);
        double z0[3];
        memcpy(z0, z, sizeof z0);
        so.method = TL_SHOOT_NEWTON;
        tl_status s = tl_shoot_solve(n, psi_fn, &sh, z, &so, &log, &rep, &err);
        iters += rep.iterations;
        if (s == TL_ENOCONV) {
            /* the book's Newton stalls where a corner of the control
             * leaves the interval: Levenberg-Marquardt from the same guess */
            memcpy(z, z0, sizeof z0);
            so.method = TL_SHOOT_LM;
            s = tl_shoot_solve(n, psi_fn, &sh, z, &so, &log, &rep, &err);
            iters += rep.iterations;
            if (s == TL_OK)
                used_lm = 1;
        }
        if (s == TL_ENOMEM || s == TL_ESOLVER)
            return tl_result_fail_error(res, &err);
        if (s == TL_OK || s == TL_ECANCEL) {
            flight f;
            double tk = c == C_ENERGY ? sh.tk : z[2];
            fly(&sh, z[0], z[1], tk, &f);
            /* a root beats any stopped iterate; among roots the least J */
            int better = s == TL_OK ? (st != TL_OK || f.J < bestJ)
                                    : (st != TL_OK && rep.psinorm < bestv);
            if (better) {
                memcpy(best, z, sizeof best);
                bestJ = f.J;
                bestv = rep.psinorm;
                st = s == TL_OK ? TL_OK : st;
            }
        }
        if (s == TL_ECANCEL) {
            res->interrupted = 1;
            res->interrupted_at = log.best_iter;
            res->interrupted_after = log.iter;
            break;
        }
    }
    if (st != TL_OK && !res->interrupted)
        return tl_result_fail(res, TL_ENOCONV,
                              "shooting found no solution from any guess: %s", err.msg);
    double tk = c == C_ENERGY ? sh.tk : best[2];
    flight f;
    sh.out = traj;
    if (fly(&sh, best[0], best[1], tk, &f))
        return TL_ENOMEM;
    answer an = {.c = c, .tk = tk, .J = f.J, .l1 = best[0], .l20 = best[1], .Hdev = f.Hdev,
                 .traj = traj};
    an.miss = fmax(fabs(f.x - sh.xk), fabs(f.v - sh.vk));
    /* t_k is an unknown only where it is free (5.4, 5.2); 5.3 gives it */
    if (c == C_ENERGY)
        res->method = used_lm ? "shooting (5.41)-(5.42): Newton, then Levenberg-Marquardt, on "
                                "λ(0), t_k given; RK4"
                              : "shooting (5.41)-(5.42): Newton on λ(0), t_k given; RK4";
    else
        res->method = used_lm ? "shooting (5.41)-(5.42): Newton, then Levenberg-Marquardt, on "
                                "λ(0) and t_k; RK4"
                              : "shooting (5.41)-(5.42): Newton on λ(0) and t_k; RK4";
    set_outputs(res, &an);
    tl_result_set(res, O_ITER, (double)iters);
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    int c = (int)si[P_CASE];
    tl_series *traj = tl_result_new_series(res, &series[S_TRAJ]);
    tl_series *sw = tl_result_new_series(res, &series[S_SWITCH]);
    tl_series *fam = tl_result_new_series(res, &series[S_FAMILY]);
    if (!traj || !sw || !fam)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_status st = opts->method == M_SHOOTING ? run_shooting(si, opts, c, res, traj)
                                              : run_analytic(si, c, res, traj);
    if (st == TL_ENOMEM)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    if (st != TL_OK)
        return st;
    double vmax = 0.5, xmax = 0.5;
    if (family(c, si, fam))
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    for (size_t r = 0; r < traj->nrows; r++) {
        vmax = fmax(vmax, fabs(tl_series_get(traj, r, T_V)));
        xmax = fmax(xmax, fabs(tl_series_get(traj, r, T_X)));
    }
    for (size_t r = 0; r < fam->nrows; r++) {
        double x = tl_series_get(fam, r, 0), v = tl_series_get(fam, r, 1);
        if (isfinite(x)) {
            vmax = fmax(vmax, fabs(v));
            xmax = fmax(xmax, fabs(x));
        }
    }
    /* the curve within the plotted trajectories (|x| <= xmax too) */
    if (switching_curve(sw, fmin(vmax, sqrt(2 * xmax)) * 1.05))
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const tl_method_def methods[] = {
    {"analytic", "analytic (the closed-form synthesis)"},
    {"shooting", "shooting (maximum principle, Newton on λ(0) and t_k)"},
};

static const tl_figure_def figures[] = {
    {.id = "phase",
     .title = "Phase plane: the switching curve and optimal trajectories",
     .kind = TL_FIG_PHASE,
     .xlabel = "position x",
     .ylabel = "velocity v = ẋ",
     .ncurves = 3,
     .curves = {{"family", "x", "v", "optimal trajectories: other starts (5.3: other t_k)", 0, 0},
                {"traj", "x", "v", "the chosen start", 0, 0},
                {"switch", "x", "v", "switching curve x = -v|v|/2", 0, TL_CURVE_DASHED}},
     .nmarks = 3,
     .marks = {{"xs", "switch", "vs"}, {"x1", "ramp starts", "v1"}, {"x2", "ramp ends", "v2"}}},
    {.id = "states",
     .title = "Position x(t) and velocity v(t)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "x, v",
     .ncurves = 2,
     .curves = {{"traj", "t", "x", "position x", 0}, {"traj", "t", "v", "velocity v", 0}},
     .nmarks = 3,
     .marks = {{"ts", "switch"}, {"t1", "ramp starts"}, {"t2", "ramp ends"}}},
    {.id = "control",
     .title = "Control u(t) and adjoint λ2(t)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "u, λ2",
     .ncurves = 2,
     .curves = {{"traj", "t", "u", "control u", 0},
                {"traj", "t", "l2", "adjoint λ2", 0, TL_CURVE_DASHED}},
     .nmarks = 3,
     .marks = {{"ts", "switch"}, {"t1", "ramp starts"}, {"t2", "ramp ends"}}},
};

static const tl_preset presets[] = {
    {.id = "5.2",
     .title = "Time-optimal transfer of the double integrator to the origin",
     .statement = "ẍ = u, |u| <= 1: bring x(0) = x0, ẋ(0) = v0 to x(t_k) = 0, ẋ(t_k) = 0 in the "
                  "least time (the hint prints ẋ = u: ẍ is meant). H = λ1 v + λ2 u - 1, "
                  "λ1 = const, λ2 = λ2(0) - λ1 t, u = sign λ2: at most one switch. The optimal "
                  "arcs are parabolas x ± v²/2 = const; the last one runs into the origin along "
                  "the switching curve x = -v|v|/2. Above the curve u = -1 first, below it "
                  "u = +1. From (1, 1): t_s = 1 + √1.5, t_k = 1 + 2√1.5.",
     .values = "case=timeopt x0=1 v0=1",
     .method = "analytic"},
    {.id = "5.3",
     .title = "Minimum-energy transfer: the linear control u = a + b t",
     .statement = "ẍ = u, u unbounded, x(0) = 0, ẋ(0) = 0, x(t_k) = 1, ẋ(t_k) = 3, "
                  "J = ∫u²/2 dt. H = λ1 v + λ2 u - u²/2, max over u: u = λ2 = a + b t with "
                  "a = λ2(0), b = -λ1. The end conditions give b = (6 Δv t_k - 12 Δx)/t_k³, "
                  "a = (6 Δx - 2 Δv t_k)/t_k². The book's t_k is lost in the OCR: t_k = 1 is "
                  "chosen (a parameter), which gives u = 6t, x = t³, J = 6.",
     .values = "case=energy x0=0 v0=0 xk=1 vk=3 tk=1",
     .method = "analytic"},
    {.id = "5.4",
     .title = "Combined criterion: time plus energy with |u| <= 1",
     .statement = "ẍ = u, |u| <= 1, from (x0, v0) to (0, 0), t_k free, J = ∫(1 + u²/2) dt. "
                  "H = λ1 v + λ2 u - 1 - u²/2, λ2 linear, u = sat(λ2): arcs u = ∓1, a linear "
                  "ramp between, u = ±1 into the origin. H = 0 at the free end (5.39) with "
                  "v = 0 gives |λ2(t_k)| = 3/2, so the last arc lasts 1/(2k) (k = |λ1|), the "
                  "ramp 2/k, and the first arc keeps x ± v²/2 = 23/(12 k²).",
     .values = "case=combined x0=1 v0=1",
     .method = "analytic"},
};

const tl_problem tl_problem_pontryagin = {
    .id = "pontryagin",
    .chapter = 5,
    .section = "5.2",
    .kind = "task",
    .title = "Maximum principle on the double integrator (tasks 5.2-5.4)",
    .title_ru = "Принцип максимума для двойного интегратора (задачи 5.2-5.4)",
    .about =
        "The double integrator ẍ = u (x position, v = ẋ velocity; dimensionless, as in the "
        "book) by the maximum principle of section 5.2. Hamiltonian (5.32) H = λ1 v + λ2 u - F(u); "
        "adjoint system (5.35): λ1' = -∂H/∂x = 0, λ2' = -∂H/∂v = -λ1, so λ1 is constant and "
        "λ2 = λ2(0) - λ1 t is linear. The final state is given, so (5.37) leaves λ(t_k) free; a "
        "free t_k adds H(t_k) = 0 (5.39), and H is constant along the solution (the problem is "
        "autonomous).\n"
        "5.2, minimum time (F = 1, |u| <= 1): max H gives u = sign λ2, at most one switch; the "
        "arcs u = ±1 are parabolas x ∓ v²/2 = const, and the last one enters the origin along "
        "the switching curve x = -v|v|/2. With s = sign(x0 + v0|v0|/2) and E = s x0 + v0²/2: "
        "u = -s until t_s = s v0 + √E, then u = +s until t_k = s v0 + 2√E; λ2 = s(t - t_s)/√E. "
        "On the curve: one arc, no switch.\n"
        "5.3, minimum energy (F = u²/2, u free): u = λ2 = a + b t; x(t_k) = x_k, v(t_k) = v_k "
        "give b = (6 Δv T - 12 Δx)/T³, a = (6 Δx - 2 Δv T)/T² (Δv = v_k - v0, "
        "Δx = x_k - x0 - v0 T, T = t_k). The book's t_k is lost: t_k is a parameter, "
        "default 1.\n"
        "5.4, combined (F = 1 + u²/2, |u| <= 1, t_k free): u = sat(λ2). For a start above the "
        "switching curve λ2 rises at the rate k = -λ1 > 0: u = -1, a ramp u = -1 + k τ of "
        "length 2/k, u = +1 into the origin. H = 0 at t_k where v = 0 and u = 1 gives "
        "λ2(t_k) = 3/2: the last arc lasts 1/(2k) and starts at v = -1/(2k), x = 1/(8k²); the "
        "ramp starts at v = -1/(2k), x = 43/(24k²); the first arc keeps "
        "x + v²/2 = 23/(12k²), so k = √(23/(12E)). A start with x0/v0² < 43/6 (v0 < 0) lies on "
        "the ramp: the ramp's point is found by bisection. Below the curve everything is "
        "mirrored.\n"
        "Methods: analytic (these closed forms); shooting (5.41)-(5.42): Newton with a "
        "finite-difference Jacobian on z = (λ1, λ2(0), t_k) (5.3: (λ1, λ2(0))), the state and "
        "adjoint integrated by RK4 with the control of max H, the misses x(t_k), v(t_k) and "
        "H(t_k) driven to zero; guesses with either first control (then with twice the guessed "
        "t_k), Levenberg-Marquardt from a guess where Newton stalls, the root of least J kept.",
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
    .methods = methods,
    .nmethods = 2,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
