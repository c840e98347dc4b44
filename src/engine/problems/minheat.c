/* minheat: section 5.9 and Appendix B, the roll program gamma(t) of the
 * gliding capsule that minimises the total heat at the stagnation point
 * with the load factor limited, n <= n_m.
 *
 * The model is the planar entry (4.27) = (5.107) of entry2d, flown by the
 * shared capsule (models/entry_model.h, tl_entry_rates): the state x =
 * (V, theta, h) with r = R + h, the control u = gamma. The functional is
 * the penalised heat (5.110)
 *     J = int [f_k + w (n - n_m)|_{n > n_m}] dt,
 * with f_k (4.28) = (5.109) (the sign of D corrected: f_k = D e^{-r/(2h_н)}
 * V^3.25 with D = 2.6e-5 sqrt(rho0/r_н) e^{+R/(2h_н)}), to the end
 * phi = h - h_k = 0 (5.106).
 *
 * Methods:
 *   gradient: the gradient method (5.4) of optim/gradient.h, the forward
 *             pass by CVODE, the adjoint (5.112) backwards, the update
 *             (5.51) with (5.53)-(5.54), to the stopping rule (5.56);
 *   book:     Appendix B: RK4 with h = 1 s, the control one value a
 *             second, a constant alpha, a fixed number of iterations (18);
 *   direct:   the control on a coarse grid (linear between nodes) and J
 *             minimised over the node values by the parabolic coordinate
 *             descent (5.44) of optim/coord_descent.h: a second method
 *             that uses no adjoint at all.
 * The result flies the final program in the entry model exactly as entry2d
 * does (tl_entry_simulate with the program as a roll table), and exports
 * the program as a series with entry2d's table columns (t [s], roll [deg]).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "models/entry_model.h"
#include "optim/coord_descent.h"
#include "optim/gradient.h"
#include "optim/iterlog.h"
#include "problem.h"
#include "problems/minheat.h"

/* ---- parameters ---------------------------------------------------------- */

const tl_param_def tl_minheat_params[TL_MH_COUNT] = {
    [TL_MH_SIGMA] = {"sigma_x", "ballistic parameter C_x S/(m g0) (4.1)", "σ_x", "m²/N", 1.0,
                     4e-4, 0, 0.01, TL_P_MIN_OPEN | TL_P_KEY, NULL,
                     "a vehicle without drag (sigma_x <= 0) never slows down"},
    [TL_MH_K] = {"K", "lift-to-drag ratio C_y/C_x", "K", "", 1.0, 0.4, 0, 3, TL_P_KEY, NULL},
    [TL_MH_V0] = {"v0", "entry speed", "V(t0)", "m/s", 1.0, 7800, 100, 20000, TL_P_KEY, NULL},
    [TL_MH_TH0] = {"theta0", "entry flight-path angle (< 0: descent)", "θ(t0)", "deg",
                   TL_DEG2RAD, -3, -89, 0, TL_P_KEY, NULL,
                   "a positive angle means climbing out of the atmosphere"},
    [TL_MH_H0] = {"h0", "entry altitude", "h(t0)", "km", 1e3, 100, 0, 1000, TL_P_MIN_OPEN, NULL},
    [TL_MH_HK] = {"hk", "end altitude (below h0) (5.106)", "h_k", "km", 1e3, 10, 0, 1000, 0,
                  NULL},
    [TL_MH_RN] = {"rn", "nose radius", "r_n", "m", 1.0, 3, 0, 100, TL_P_MIN_OPEN, NULL},
    [TL_MH_NM] = {"nmax", "load-factor limit n_m (5.110)", "n_m", "", 1.0, 4, 0, 100,
                  TL_P_MIN_OPEN, NULL},
    [TL_MH_W] = {"w", "penalty weight w of (5.110) (heat flux per unit of n above n_m)", "w",
                 "kW/m²", 1e3, 1000, 0, 1e9, 0, NULL},
    [TL_MH_GAMMA0] = {"gamma0", "starting program u⁽⁰⁾ = γ (constant)", "γ⁽⁰⁾", "deg",
                      TL_DEG2RAD, 45, 0, 180, 0, NULL,
                      "the roll is kept in [0, 180] deg: cos γ takes every value there"},
    [TL_MH_ALPHA] = {"alpha", "gradient step α (5.51): Δγ [deg] = α ∂H/∂γ [kW/m²]", "α",
                     "deg·m²/kW", TL_DEG2RAD * 1e-3, 0.05, 0, 1e6, TL_P_MIN_OPEN, NULL},
    [TL_MH_DUMAX] = {"du_max", "step limit Δu_0 (5.53)", "Δu_0", "deg", TL_DEG2RAD, 5, 0, 180,
                     TL_P_MIN_OPEN, NULL},
    [TL_MH_HU] = {"h_u", "control grid spacing (the book: 1 s)", "h", "s", 1.0, 1, 0.1, 100,
                  TL_P_MIN_OPEN, NULL},
    [TL_MH_ITBOOK] = {"iter_book", "iterations of the book's method (the book: 18)", "", "",
                      1.0, 18, 1, 1000, TL_P_INTEGER, NULL},
    [TL_MH_MAXIT] = {"max_iter", "iteration limit of the gradient method", "",
                     "", 1.0, 400, 1, 5000, TL_P_INTEGER, NULL},
    [TL_MH_EPSJ] = {"eps_J", "stopping rule (5.56): |ΔJ| <= ε", "ε", "kJ/m²", 1e3, 1, 0, 1e6,
                    0, NULL},
    [TL_MH_DELTAU] = {"delta_u", "stopping rule (5.56): max |Δu| <= δ (also the direct method's ε of (5.44))", "δ", "deg",
                      TL_DEG2RAD, 0.05, 0, 180, 0, NULL},
    [TL_MH_NDIRECT] = {"n_direct", "control nodes of the direct method", "", "", 1.0, 16, 2,
                       TL_CD_MAXN, TL_P_INTEGER, NULL},
    [TL_MH_SWEEPS] = {"sweeps", "sweeps of the direct method's coordinate descent", "", "", 1.0,
                      40, 1, 2000, TL_P_INTEGER, NULL},
    [TL_MH_TMAX] = {"tmax", "longest flight computed", "t_max", "s", 1.0, 1500, 10, 1e5,
                    TL_P_MIN_OPEN, NULL},
};

static tl_status check(const double *si, tl_error *err)
{
    if (!(si[TL_MH_HK] < si[TL_MH_H0]))
        return tl_error_set(err, TL_EINVAL,
                            "hk = %.10g km is out of range: allowed 0 <= hk < h0 = %.10g km "
                            "(the end altitude must be below the entry altitude)",
                            si[TL_MH_HK] / 1e3, si[TL_MH_H0] / 1e3);
    if (si[TL_MH_TMAX] / si[TL_MH_HU] > 200000.0)
        return tl_error_set(err, TL_EINVAL,
                            "tmax / h_u = %.3g control nodes: at most 200000 (raise h_u or "
                            "lower tmax)",
                            si[TL_MH_TMAX] / si[TL_MH_HU]);
    /* the direct method's work (issue 14): each sweep tries every node
     * both ways, a flight each; 1500 node-sweeps are about 3 s */
    if (si[TL_MH_SWEEPS] * si[TL_MH_NDIRECT] > 1500.0)
        return tl_error_set(err, TL_EINVAL,
                            "sweeps = %g with n_direct = %g nodes is %g node-sweeps of the "
                            "direct method, more work than a run may take (at most 1500): "
                            "take sweeps at most %.0f",
                            si[TL_MH_SWEEPS], si[TL_MH_NDIRECT],
                            si[TL_MH_SWEEPS] * si[TL_MH_NDIRECT],
                            floor(1500.0 / si[TL_MH_NDIRECT]));
    return TL_OK;
}

/* ---- the model: (5.107) by the shared capsule ------------------------- */

void tl_minheat_model_init(tl_minheat_model *m, const double *si)
{
    memset(m, 0, sizeof *m);
    tl_entry_case *c = &m->c;
    c->planar = 1;
    tl_entry_model_book(&c->model);
    /* eps, T_р, H_м, ρ_м do not enter (5.107)-(5.110); entry2d's defaults */
    c->veh = (tl_entry_vehicle){si[TL_MH_SIGMA], si[TL_MH_K], si[TL_MH_RN], 0.7, 1500.0,
                                700e3, 1100.0};
    c->V0 = si[TL_MH_V0];
    c->theta0 = si[TL_MH_TH0];
    c->h0 = si[TL_MH_H0];
    c->hk = si[TL_MH_HK];
    c->tmax = si[TL_MH_TMAX];
    c->dt = 1.0;
    c->print_dt = 10.0;
    c->method = TL_ODE_CVODE;
    m->nm = si[TL_MH_NM];
    m->w = si[TL_MH_W];
    m->x0[0] = c->V0;
    m->x0[1] = c->theta0;
    m->x0[2] = c->h0;
}

/* The point quantities of (5.107)-(5.111) at (V, theta, h). */
typedef struct mh_point {
    double r, g, rho, q, drag, fk, n;
} mh_point;

static void point(const tl_minheat_model *m, const double *x, mh_point *p)
{
    const tl_entry_model *em = &m->c.model;
    const tl_entry_vehicle *v = &m->c.veh;
    double nx, ny;
    p->r = em->R + x[2];
    p->g = em->gravity(x[2]);                            /* (1.54) */
    p->rho = em->density(x[2]);                          /* (1.64) */
    p->q = 0.5 * p->rho * x[0] * x[0];
    p->drag = v->sigma_x * em->g0 * p->q;                /* sigma_x q g0 */
    p->fk = tl_entry_heat_flux(em, p->rho, v->rn, x[0]); /* (4.28) = (5.109) */
    tl_entry_load_factors(v->sigma_x, v->K, p->q, &nx, &ny, &p->n); /* (4.2) */
}

/* (5.107): entry2d's (4.27) by tl_entry_rates at the constant roll u. */
static int mh_f(void *user, double t, const double *x, const double *u, double *xdot)
{
    tl_minheat_model *m = user;
    double y[TL_EY_N2] = {0}, yd[TL_EY_N2];
    y[TL_EY2_V] = x[0];
    y[TL_EY2_THETA] = x[1];
    y[TL_EY2_H] = x[2];
    m->c.table = NULL;
    m->c.roll = u[0];
    if (tl_entry_rates(&m->c, t, y, yd) != 0)
        return 1;
    xdot[0] = yd[TL_EY2_V];
    xdot[1] = yd[TL_EY2_THETA];
    xdot[2] = yd[TL_EY2_H];
    return 0;
}

double tl_minheat_integrand(const tl_minheat_model *m, const double *x)
{
    mh_point p;
    point(m, x, &p);
    return p.fk + (p.n > m->nm ? m->w * (p.n - m->nm) : 0.0); /* (5.110) */
}

static double mh_F(void *user, double t, const double *x, const double *u)
{
    (void)t, (void)u;
    return tl_minheat_integrand(user, x);
}

/* (5.112) lambda' = -dH/dx with H (5.111), re-derived with the terms of
 * dg/dr = -2g/r that the book omits (g = g0 (R/r)^2). With D = sigma_x q
 * g0 (dD/dV = 2D/V, dD/dh = -D/h_н) and L = K D:
 *   df1/dV = -2D/V,  df1/dth = -g cos th,  df1/dh = D/h_н + 2g sin th/r;
 *   df2/dV = (L cos u + g cos th)/V^2 + cos th/r,
 *   df2/dth = g sin th/V - V sin th/r,
 *   df2/dh = -L cos u/(V h_н) + 2g cos th/(r V) - V cos th/r^2;
 *   df3/dV = sin th,  df3/dth = V cos th;
 *   dF/dV = 3.25 f_k/V + [n > n_m] 2 w n/V,  dF/dh = -f_k/(2h_н) - [n > n_m] w n/h_н. */
int tl_minheat_adjoint(const tl_minheat_model *m, const double *x, double u,
                       const double *lam, double *lamdot)
{
    mh_point p;
    point(m, x, &p);
    double V = x[0], st = sin(x[1]), ct = cos(x[1]), hn = m->c.model.hn;
    double L = m->c.veh.K * p.drag * cos(u);
    double on = p.n > m->nm;
    double f1V = -2.0 * p.drag / V, f1t = -p.g * ct, f1h = p.drag / hn + 2.0 * p.g * st / p.r;
    double f2V = (L + p.g * ct) / (V * V) + ct / p.r;
    double f2t = p.g * st / V - V * st / p.r;
    double f2h = -L / (V * hn) + 2.0 * p.g * ct / (p.r * V) - V * ct / (p.r * p.r);
    double f3V = st, f3t = V * ct;
    double FV = 3.25 * p.fk / V + on * 2.0 * m->w * p.n / V;
    double Fh = -p.fk / (2.0 * hn) - on * m->w * p.n / hn;
    if (!(V > 0.0))
        return 1;
    lamdot[0] = -(lam[0] * f1V + lam[1] * f2V + lam[2] * f3V) + FV;
    lamdot[1] = -(lam[0] * f1t + lam[1] * f2t + lam[2] * f3t);
    lamdot[2] = -(lam[0] * f1h + lam[1] * f2h) + Fh;
    return 0;
}

static int mh_adjoint(void *user, double t, const double *x, const double *u,
                      const double *lam, double *lamdot)
{
    (void)t;
    return tl_minheat_adjoint(user, x, u[0], lam, lamdot);
}

/* (5.114) dH/du = -lambda2 K sigma_x q g0 sin u / V */
double tl_minheat_dHdu(const tl_minheat_model *m, const double *x, double u,
                       const double *lam)
{
    mh_point p;
    point(m, x, &p);
    return -lam[1] * m->c.veh.K * p.drag * sin(u) / x[0];
}

static int mh_dHdu(void *user, double t, const double *x, const double *u, const double *lam,
                   double *g)
{
    (void)t;
    g[0] = tl_minheat_dHdu(user, x, u[0], lam);
    return 0;
}

/* (5.106) phi = h - h_k; G = 0, so (5.48)-(5.49) give lambda(t_k) =
 * (F/h')(0, 0, 1) at t_k: the book's (5.113) lambda(t_k) = 0 drops F(t_k). */
static double mh_phi(void *user, const double *x)
{
    const tl_minheat_model *m = user;
    return x[2] - m->c.hk;
}

static void mh_dphidx(void *user, const double *x, double *g)
{
    (void)user, (void)x;
    g[0] = 0.0, g[1] = 0.0, g[2] = 1.0;
}

static double mh_path(void *user, double t, const double *x, const double *u)
{
    (void)t, (void)u;
    const tl_minheat_model *m = user;
    mh_point p;
    point(m, x, &p);
    return p.n > m->nm ? p.n - m->nm : 0.0;
}

void tl_minheat_grad_problem(tl_minheat_model *m, tl_grad_problem *p)
{
    static const double umin[1] = {0.0}, umax[1] = {TL_PI};
    *p = (tl_grad_problem){0};
    p->nx = 3;
    p->nu = 1;
    p->t0 = 0.0;
    p->x0 = m->x0;
    p->tmax = m->c.tmax;
    p->user = m;
    p->f = mh_f;
    p->F = mh_F;
    p->adjoint = mh_adjoint;
    p->dHdu = mh_dHdu;
    p->phi = mh_phi;
    p->phi_direction = -1;
    p->dphidx = mh_dphidx;
    p->umin = umin;
    p->umax = umax;
    p->path_violation = mh_path;
}

/* ---- the flight of a program: exactly entry2d's -------------------------- */

/* The forward pass of the direct method: entry2d's state (4.27), (4.29)
 * and the penalty integral of (5.110) as one more component. */
typedef struct fly_ctx {
    tl_minheat_model *m;
    double nmax;
} fly_ctx;

static int fly_rhs(double t, const double *y, double *yd, void *user)
{
    fly_ctx *f = user;
    if (tl_entry_rates(&f->m->c, t, y, yd) != 0)
        return 1;
    mh_point p;
    double x[3] = {y[TL_EY2_V], y[TL_EY2_THETA], y[TL_EY2_H]};
    point(f->m, x, &p);
    yd[TL_EY_N2] = p.n > f->m->nm ? p.n - f->m->nm : 0.0;
    return 0;
}

static double fly_end(double t, const double *y, void *user)
{
    (void)t;
    const fly_ctx *f = user;
    return y[TL_EY2_H] - f->m->c.hk;
}

static int fly_sample(double t, const double *y, int ev, void *ctx)
{
    (void)t, (void)ev;
    fly_ctx *f = ctx;
    mh_point p;
    double x[3] = {y[TL_EY2_V], y[TL_EY2_THETA], y[TL_EY2_H]};
    point(f->m, x, &p);
    if (p.n > f->nmax)
        f->nmax = p.n;
    return 0;
}

tl_status tl_minheat_fly(tl_minheat_model *m, const tl_roll_table *tab, double rtol,
                         tl_minheat_flight *out, tl_error *err)
{
    /* n_max from samples every second (every 5 s at a loose tolerance: the
     * direct method's many flights, where it is only shown) */
    double out_step = rtol < 1e-7 ? 1.0 : 5.0;
    static const tl_event ev[1] = {{"altitude reaches h_k", fly_end, -1, 1}};
    fly_ctx f = {m, 0.0};
    double y0[TL_EY_N2 + 1] = {0}, atol[TL_EY_N2 + 1] = {1e-6, 1e-10, 1e-4, 1e-12, 1e-3,
                                                           1e-12, 1e-9};
    y0[TL_EY2_V] = m->c.V0;
    y0[TL_EY2_THETA] = m->c.theta0;
    y0[TL_EY2_H] = m->c.h0;
    m->c.table = tab;
    tl_ode_problem pr = {TL_EY_N2 + 1, 0.0, m->c.tmax, y0, fly_rhs, &f, ev, 1, fly_sample, &f};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = rtol;
    o.atol_v = atol;
    o.out_step = out_step;
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&pr, &o, &rep, err);
    m->c.table = NULL;
    if (st != TL_OK)
        return st;
    if (rep.stop_event != 0)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "the capsule does not reach h_k = %.10g km before tmax = %.10g s",
                            m->c.hk / 1e3, m->c.tmax);
    out->Q = rep.y_end[TL_EY2_Q];
    out->P = rep.y_end[TL_EY_N2];
    out->J = out->Q + m->w * out->P;
    out->n_max = f.nmax;
    out->t_end = rep.t_end;
    return TL_OK;
}

/* ---- outputs, series, figures ------------------------------------------ */

enum {
    O_Q0, O_NMAX0, O_TK0, O_Q18, O_Q, O_J, O_NMAX, O_TK, O_VIOL, O_ITER, O_CONV, O_NFWD,
    O_GAMMA_T0, O_GAMMA_END, O_GAIN, O_NM, O_N
};
static const tl_output_def outputs[O_N] = {
    [O_Q0] = TL_OUT("Q0", "Q of the starting program γ = const (4.29)", "MJ/m²", 1e6),
    [O_NMAX0] = TL_OUT_PURE("n_max0", "n_max of the starting program"),
    [O_TK0] = TL_OUT("t_k0", "t_k of the starting program", "s", 1.0),
    [O_Q18] = TL_OUT("Q_book_iter", "Q after the book's number of iterations", "MJ/m²", 1e6),
    [O_Q] = TL_OUT("Q", "Q of the final program (4.29)", "MJ/m²", 1e6),
    [O_J] = TL_OUT("J", "functional J (5.110) of the final program", "MJ/m²", 1e6),
    [O_NMAX] = TL_OUT_PURE("n_max", "n_max of the final program (4.2)"),
    [O_TK] = TL_OUT("t_k", "t_k: h = h_k reached (5.106)", "s", 1.0),
    [O_VIOL] = TL_OUT_PURE("violation", "largest n - n_m (0: none)"),
    [O_ITER] = TL_OUT_PURE("iterations", "iterations made"),
    [O_CONV] = TL_OUT_BOOL("converged", "stopping rule met ((5.56); direct: (5.44) ε)"),
    [O_NFWD] = TL_OUT_PURE("passes", "forward passes (flights computed)"),
    [O_GAMMA_T0] = TL_OUT_DEG("gamma_t0", "γ_opt at t0"),
    [O_GAMMA_END] = TL_OUT_DEG("gamma_tk", "γ_opt at t_k"),
    [O_GAIN] = TL_OUT("gain", "heat saved against the starting program", "%", 1.0),
    [O_NM] = TL_OUT_PURE("n_m", "load-factor limit n_m"),
};

/* entry2d's table input columns, so that the exported series loads there. */
static const tl_column program_cols[2] = {
    {"t", "time t", "s", 1.0},
    {"roll", "roll angle γ", "deg", TL_DEG2RAD},
};

/* The history's columns with the functional in MJ/m^2 and n - n_m named. */
static const tl_column iter_cols[TL_IL_N] = {
    [TL_IL_ITER] = {"iter", "iteration", "", 1.0},
    [TL_IL_FUNCTIONAL] = {"functional", "functional J", "MJ/m²", 1e6},
    [TL_IL_VIOLATION] = {"violation", "largest n - n_m (0: none)", "", 1.0},
    [TL_IL_STEP] = {"step", "step from the previous iterate", "", 1.0},
    [TL_IL_ELAPSED] = {"elapsed", "time since the start", "s", 1.0},
};

enum { S_FLIGHT, S_PROGRAM, S_HISTORY, S_INITIAL, S_ITER, S_N };
static const tl_series_def series[S_N] = {
    [S_FLIGHT] = {"flight", "the flight with the final program (entry2d's columns)",
                  tl_entry_cols2, TL_ENTRY_NCOLS2},
    [S_PROGRAM] = {"program", "the final roll program (entry2d's table input)", program_cols,
                   2},
    [S_HISTORY] = {"history", "iteration history", tl_iterlog_cols, TL_IL_N},
    [S_INITIAL] = {"initial", "the flight with the starting program", tl_entry_cols2,
                   TL_ENTRY_NCOLS2},
    /* the history again as an ordinary series: the figures read series
     * only (res->history is not one of res->series) */
    [S_ITER] = {"iterations", "iteration history (for the figure)", iter_cols, TL_IL_N},
};

static const tl_figure_def figures[] = {
    {.id = "fig55",
     .title = "Load factor n(t) and optimal roll γ_opt(t) (Fig. 5.5)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "load factor n",
     .y2label = "roll γ",
     .ncurves = 3,
     .curves = {{"flight", "t", "n", "n, γ_opt", 0},
                {"initial", "t", "n", "n, γ = γ⁽⁰⁾", 0, TL_CURVE_DASHED},
                {"flight", "t", "gamma", "γ_opt", 1}},
     .nmarks = 0,
     .threshold = "n_m"},
    {.id = "functional",
     .title = "Functional J (5.110) against the iteration",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration",
     .ylabel = "functional J",
     .ncurves = 1,
     .curves = {{"iterations", "iter", "functional", "J", 0, TL_CURVE_LINE}},
     .nmarks = 0},
    {.id = "heat",
     .title = "Heat flux f_k(t) (4.28): optimal and starting programs",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "heat flux f_k",
     .ncurves = 2,
     .curves = {{"flight", "t", "fk", "f_k, γ_opt", 0},
                {"initial", "t", "fk", "f_k, γ = γ⁽⁰⁾", 0, TL_CURVE_DASHED}},
     .nmarks = 0},
};

/* ---- the run ------------------------------------------------------------ */

enum { M_GRADIENT, M_BOOK, M_DIRECT };
static const tl_method_def methods[] = {
    [M_GRADIENT] = {"gradient", "gradient method (5.4): CVODE, to the stopping rule (5.56)"},
    [M_BOOK] = {"book", "Appendix B: RK4 with h = 1 s, constant α, a fixed number of "
                        "iterations"},
    [M_DIRECT] = {"direct", "direct: γ on a coarse grid, coordinate descent (5.44)"},
};

/* A roll program on a grid: nodes t_j = j h, values u_j (rad). */
typedef struct mh_prog {
    size_t n;
    double *t, *u;
} mh_prog;

static tl_status prog_alloc(mh_prog *p, size_t n, double h, double u0)
{
    p->n = n;
    p->t = malloc(n * sizeof *p->t);
    p->u = malloc(n * sizeof *p->u);
    if (!p->t || !p->u)
        return TL_ENOMEM;
    for (size_t j = 0; j < n; j++)
        p->t[j] = (double)j * h, p->u[j] = u0;
    return TL_OK;
}

static void prog_free(mh_prog *p)
{
    free(p->t);
    free(p->u);
    p->t = p->u = NULL;
}

/* The flight of a program by entry2d's integrator (tl_entry_simulate,
 * CVODE at rtol 1e-9) into the series def (may be NULL). */
static tl_status fly_entry2d(tl_minheat_model *m, const mh_prog *p, tl_result *res,
                             const tl_series_def *def, tl_entry_out *eo, tl_error *err)
{
    tl_series *s = def ? tl_result_new_series(res, def) : NULL;
    if (def && !s)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    tl_roll_table tab = {p->n, p->t, p->u};
    m->c.table = &tab;
    m->c.method = TL_ODE_CVODE;
    tl_status st = tl_entry_simulate(&m->c, NULL, s, eo, err);
    m->c.table = NULL;
    return st;
}

typedef struct direct_ctx {
    tl_minheat_model *m;
    mh_prog *p;
} direct_ctx;

/* The direct method's F: J (5.110) of the node values x by one flight. */
static int direct_fn(void *user, const double *x, double *f, double *violation,
                     tl_error *err)
{
    direct_ctx *d = user;
    memcpy(d->p->u, x, d->p->n * sizeof *x);
    tl_roll_table tab = {d->p->n, d->p->t, d->p->u};
    tl_minheat_flight fl;
    tl_error e;
    tl_status st = tl_minheat_fly(d->m, &tab, 1e-6, &fl, &e);
    if (st == TL_ECANCEL || st == TL_ENOMEM) {
        *err = e;
        return -1;
    }
    if (st != TL_OK)
        return 1;
    *f = fl.J;
    *violation = fl.n_max > d->m->nm ? fl.n_max - d->m->nm : 0.0;
    return 0;
}

static tl_status run_direct(tl_minheat_model *m, const double *si, double tk0, tl_iterlog *log,
                            mh_prog *p, long *iters, int *conv, long *passes, tl_error *err)
{
    size_t n = (size_t)si[TL_MH_NDIRECT];
    /* the nodes span the starting flight: the optimum ends no later (it
     * dives deeper), and a node after t_k would not change J */
    double h = tk0 / (double)(n - 1);
    if (prog_alloc(p, n, h, si[TL_MH_GAMMA0]) != TL_OK)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    double x0[TL_CD_MAXN], d[TL_CD_MAXN], lo[TL_CD_MAXN], hi[TL_CD_MAXN];
    for (size_t j = 0; j < n; j++)
        x0[j] = si[TL_MH_GAMMA0], lo[j] = 0.0, hi[j] = TL_PI;
    /* The penalty of (5.110) has a kink where n crosses n_m, where the
     * parabola of (5.44) through x - d, x, x + d never settles: the descent
     * is repeated from its best point with the half-step d shrunk 4 times
     * each stage (8, 2, 0.5 deg), each stage to its eps rule or a third of
     * the sweeps. */
    static const double dstage[3] = {8.0, 2.0, 0.5};
    long left = (long)si[TL_MH_SWEEPS];
    *iters = 0, *passes = 0, *conv = 0;
    for (int k = 0; k < 3 && left > 0 && !log->stop; k++) {
        for (size_t j = 0; j < n; j++)
            d[j] = dstage[k] * TL_DEG2RAD;
        long sweeps = k < 2 ? (left + 2) / 3 : left;
        tl_cd_opts o = {.n = n, .d = d, .eps = si[TL_MH_DELTAU], .max_iter = sweeps,
                        .lo = lo, .hi = hi, .f_ok = INFINITY};
        tl_cd_out out;
        direct_ctx dc = {m, p};
        tl_status st = tl_cd_minimize(direct_fn, &dc, x0, &o, log, &out, err);
        if (st != TL_OK)
            return st;
        memcpy(x0, out.x, n * sizeof *out.x);
        *iters += out.iterations;
        *passes += out.nfev;
        *conv = out.converged;
        left -= out.iterations;
    }
    memcpy(p->u, x0, n * sizeof *x0);
    return TL_OK;
}

/* Removes row k of the history (the rows after it keep their numbers). */
static void history_drop(tl_series *h, size_t k)
{
    if (!h || k >= h->nrows)
        return;
    memmove(h->data + k * h->ncols, h->data + (k + 1) * h->ncols,
            (h->nrows - k - 1) * h->ncols * sizeof *h->data);
    h->nrows--;
}

static tl_status run_gradient(tl_minheat_model *m, const double *si, int book, tl_iterlog *log,
                              mh_prog *p, double *Q18, long *iters, int *conv, long *passes,
                              tl_error *err)
{
    double h = book ? 1.0 : si[TL_MH_HU];
    size_t n = (size_t)ceil(si[TL_MH_TMAX] / h) + 1;
    if (prog_alloc(p, n, h, si[TL_MH_GAMMA0]) != TL_OK)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    tl_grad_problem gp;
    tl_minheat_grad_problem(m, &gp);
    double alpha = si[TL_MH_ALPHA], dumax = si[TL_MH_DUMAX];
    static const double atol_x[3] = {1e-5, 1e-9, 1e-3};
    tl_grad_opts o;
    tl_grad_opts_default(&o);
    o.nnodes = n;
    o.h = h;
    o.alpha = &alpha;
    o.du_max = &dumax;
    o.atol_x = atol_x;
    o.rtol = 1e-8;
    long nbook = (long)si[TL_MH_ITBOOK];
    tl_grad_out out;
    if (book) {
        /* Appendix B: RK4 at the control's step, alpha constant, no (5.56) */
        o.method = TL_ODE_RK4;
        o.rk4_step = 1.0;
        o.adapt = 0;
        o.eps_J = -1.0;
        o.delta_u = -1.0;
        o.max_iter = nbook;
    } else {
        o.adapt = 1;
        o.eps_J = si[TL_MH_EPSJ];
        o.delta_u = si[TL_MH_DELTAU];
        o.max_iter = nbook < (long)si[TL_MH_MAXIT] ? nbook : (long)si[TL_MH_MAXIT];
    }
    tl_status st = tl_grad_minimize(&gp, &o, p->u, log, &out, err);
    if (st != TL_OK)
        return st;
    *iters = out.iterations;
    *conv = out.converged;
    *passes = out.nforward;
    /* Q after the book's number of iterations, then on to (5.56) */
    tl_roll_table tab = {p->n, p->t, p->u};
    tl_minheat_flight fl;
    if (tl_minheat_fly(m, &tab, 1e-9, &fl, err) == TL_OK)
        *Q18 = fl.Q;
    if (book || out.converged || out.stalled || log->stop || out.iterations < o.max_iter ||
        (long)si[TL_MH_MAXIT] <= nbook)
        return TL_OK;
    /* the restart records its starting iterate again: drop that row */
    size_t dup = log->history ? log->history->nrows : 0;
    log->iter--;
    o.max_iter = (long)si[TL_MH_MAXIT] - out.iterations;
    tl_grad_out out2;
    st = tl_grad_minimize(&gp, &o, p->u, log, &out2, err);
    history_drop(log->history, dup);
    if (st != TL_OK)
        return st;
    *iters += out2.iterations;
    *conv = out2.converged;
    *passes += out2.nforward;
    return TL_OK;
}

static tl_status finish_result(mh_prog *p, double gk_end, tl_result *res, tl_error *err)
{
    /* the program as entry2d reads it: the nodes up to the first after t_k */
    tl_series *ps = tl_result_new_series(res, &series[S_PROGRAM]);
    if (!ps)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    size_t keep = p->n;
    for (size_t j = 0; j < p->n; j++)
        if (p->t[j] >= gk_end) {
            keep = j + 1;
            break;
        }
    for (size_t j = 0; j < keep; j++) {
        double row[2] = {p->t[j], p->u[j]};
        if (tl_series_append(ps, row) != TL_OK)
            return tl_error_set(err, TL_ENOMEM, "out of memory");
    }
    p->n = keep;
    return TL_OK;
}

static tl_status copy_history(tl_result *res, tl_error *err)
{
    tl_series *s = tl_result_new_series(res, &series[S_ITER]);
    if (!s)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    for (size_t i = 0; i < res->history->nrows; i++)
        if (tl_series_append(s, res->history->data + i * TL_IL_N) != TL_OK)
            return tl_error_set(err, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_minheat_model m;
    tl_minheat_model_init(&m, si);
    m.c.progress = NULL;
    tl_error err = {0};
    tl_entry_out e0, e1;
    mh_prog p0 = {0}, p = {0};
    tl_status st;
    size_t meth = opts->method;
    res->method = methods[meth].label;
    /* the starting program γ = const, flown by entry2d's integrator */
    if (prog_alloc(&p0, 1, 1.0, si[TL_MH_GAMMA0]) != TL_OK) {
        st = tl_error_set(&err, TL_ENOMEM, "out of memory");
        goto fail;
    }
    st = fly_entry2d(&m, &p0, res, NULL, &e0, &err);
    if (st != TL_OK)
        goto fail;
    res->history = tl_series_new("history", tl_iterlog_cols, TL_IL_N);
    if (!res->history) {
        st = tl_error_set(&err, TL_ENOMEM, "out of memory");
        goto fail;
    }
    tl_iterlog log;
    tl_iterlog_init(&log, res->history, opts->progress, opts->progress_ctx, opts->iterate,
                    opts->clock);
    double Q18 = NAN;
    long iters = 0, passes = 0;
    int conv = 0;
    if (meth == M_DIRECT)
        st = run_direct(&m, si, e0.t_end, &log, &p, &iters, &conv, &passes, &err);
    else
        st = run_gradient(&m, si, meth == M_BOOK, &log, &p, &Q18, &iters, &conv, &passes,
                          &err);
    if (st != TL_OK)
        goto fail;
    if (tl_iterlog_user_stopped(&log)) {
        res->interrupted = 1;
        res->interrupted_at = log.best_iter;
        res->interrupted_after = log.iter;
    }
    /* the final program: its flight, exactly entry2d's (first to find t_k
     * and trim the program after it) */
    st = fly_entry2d(&m, &p, res, NULL, &e1, &err);
    if (st == TL_OK)
        st = fly_entry2d(&m, &p, res, &series[S_FLIGHT], &e1, &err);
    if (st == TL_OK)
        st = finish_result(&p, e1.t_end, res, &err);
    if (st == TL_OK)
        st = fly_entry2d(&m, &p0, res, &series[S_INITIAL], &e0, &err);
    if (st == TL_OK)
        st = copy_history(res, &err);
    if (st != TL_OK)
        goto fail;
    tl_roll_table tab = {p.n, p.t, p.u};
    tl_minheat_flight fl;
    st = tl_minheat_fly(&m, &tab, 1e-9, &fl, &err);
    if (st != TL_OK)
        goto fail;
    tl_result_set(res, O_Q0, e0.Q);
    tl_result_set(res, O_NMAX0, e0.n_max);
    tl_result_set(res, O_TK0, e0.t_end);
    if (meth != M_DIRECT)
        tl_result_set(res, O_Q18, Q18);
    tl_result_set(res, O_Q, e1.Q);
    tl_result_set(res, O_J, fl.J);
    tl_result_set(res, O_NMAX, e1.n_max);
    tl_result_set(res, O_NM, m.nm);
    tl_result_set(res, O_TK, e1.t_end);
    tl_result_set(res, O_VIOL, e1.n_max > m.nm ? e1.n_max - m.nm : 0.0);
    tl_result_set(res, O_ITER, (double)iters);
    tl_result_set_bool(res, O_CONV, conv);
    tl_result_set(res, O_NFWD, (double)passes);
    tl_result_set(res, O_GAMMA_T0, p.u[0]);
    tl_result_set(res, O_GAMMA_END, tl_roll_table_at(&tab, e1.t_end));
    tl_result_set(res, O_GAIN, 100.0 * (e0.Q - e1.Q) / e0.Q);
    prog_free(&p0);
    prog_free(&p);
    return TL_OK;
fail:
    prog_free(&p0);
    prog_free(&p);
    return tl_result_fail_error(res, &err);
}

const tl_problem tl_problem_minheat = {
    .id = "minheat",
    .chapter = 5,
    .section = "5.9",
    .kind = "task",
    .title = "Minimum-heat roll program with a load-factor limit (5.9, Appendix B)",
    .title_ru = "Оптимальная программа крена для минимума суммарного теплового потока с "
                "ограничением по перегрузке (5.9, приложение Б)",
    .about = "The roll program γ(t) of the gliding capsule of 4.3 that minimises the total heat "
             "Q (4.29) at the stagnation point with the load factor limited, n ≤ n_m = 4 "
             "(section 5.9, Appendix B). Model (5.107) = (4.27), flown exactly as entry2d "
             "flies it: x = (V, θ, r), u = γ, with ρ = ρ0 e^{-(r-R)/h_s}, q = ρV²/2, "
             "g = g0 (R/r)², D = σ_x q g0 (drag), L = K D. Functional (5.110): J = ∫ [f + "
             "w (n − n_m)|_{n>n_m}] dt, f = f_k (4.28) = (5.109) with the sign of D corrected "
             "(D = 2.6·10⁻⁵ √(ρ0/r_n) e^{+R/(2h_s)}), n = √(1+K²) σ_x q; the end (5.106) "
             "φ = r − R − h_k = 0. "
             "Derivation. H = λ1 f1 + λ2 f2 + λ3 f3 − F (5.111). The adjoint λ' = −∂H/∂x "
             "(5.112), re-derived with the terms of ∂g/∂r = −2g/r that the book omits: "
             "λ1' = 2λ1 D/V − λ2 [(L cos γ + g cos θ)/V² + "
             "cos θ/r] − λ3 sin θ + 3.25 f/V + [n>n_m] 2wn/V; "
             "λ2' = λ1 g cos θ − λ2 (g sin θ/V − V sin θ/r) − λ3 V cos θ; "
             "λ3' = −λ1 (D/h_s + 2g sin θ/r) − λ2 (−L cos γ/(V h_s) + 2g cos θ/(rV) − "
             "V cos θ/r²) − f/(2h_s) − [n>n_m] wn/h_s. "
             "The end: G = 0, so (5.49) gives μ = −F/ṙ and (5.48) λ1 = λ2 = 0, λ3 = F/ṙ at "
             "t_k; the book's (5.113) λ(t_k) = 0 assumes F(t_k) = 0, which is nearly but not "
             "quite so (f_k at 10 km is small). (5.114) ∂H/∂γ = −λ2 K D sin γ/V; the update "
             "(5.51) Δγ = α ∂H/∂γ, limited to Δu_0 (5.53), γ kept in [0, 180°] (cos γ takes "
             "every value there). "
             "Methods: gradient (CVODE, α doubled after a whole step and halved with (5.54), "
             "run to (5.56)); book (Appendix B: RK4 with h = 1 s, γ one value a second, a "
             "constant α, a fixed number of iterations, 18 as in the book); direct (γ on 16 "
             "nodes over the starting flight, linear between them, J minimised by the "
             "coordinate descent (5.44) with the half-step shrunk 8, 2, 0.5°: no adjoint at "
             "all). The program is exported as the series program, columns t [s] and roll "
             "[deg]: trajlab run entry2d --table FILE flies it (with the same σ_x, K, entry "
             "and r_n) and gives the same Q. "
             "Results with the book's data (K = 0.4, σ_x = 4·10⁻⁴ m²/N, 100 km, 7800 m/s, "
             "−3°, to 10 km, r_n = 3 m, w = 1000 kW/m² per unit of n, from 45°): γ = 45° "
             "gives Q = 112.35 MJ/m², n_max = 3.91, t_k = 528 s. The gradient method: 99.83 "
             "MJ/m² after 18 iterations, 99.78 at its stop (5.56) after 23 (n_max = 4.004, "
             "t_k = 410 s); run on (ε = δ = 0) it creeps down: 99.67 after 100, 99.61 after "
             "400, 99.59 after 1000 iterations: the optimum is about 99.6 MJ/m², 11.4 % below "
             "45°. The direct method ends at 99.97 MJ/m² (t_k = 353 s), within 0.5 %: "
             "another local minimum of a non-convex functional, which holds n at 4 to about "
             "280 s and then turns the lift down (γ up to 180°) to dive to h_k; the gradient "
             "method, whose step there is proportional to λ2 → 0, does not reach it. The book's 102.9 MJ/m² after 18 "
             "iterations (printed \"МДж/км²\"; it is MJ/m², as the 112 MJ/m² of 45° shows) is "
             "an early stop 3 % above the optimum: its α is lost; here the book's method gives "
             "100.5 after 18 iterations with α = 0.05 and 102.4-102.6 with α = 0.008-0.01 "
             "deg·m²/kW. As the book says, γ barely moves at both ends: ∂H/∂γ is proportional "
             "to q (thin air at the start) and to λ2 (zero at t_k); γ rises to about 75° "
             "where n reaches 4 and holds n near 4 until about 230 s.",
    .params = tl_minheat_params,
    .nparams = TL_MH_COUNT,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = O_N,
    .series = series,
    .nseries = S_N,
    .methods = methods,
    .nmethods = sizeof methods / sizeof methods[0],
};
