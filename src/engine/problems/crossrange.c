/* crossrange: section 5.8, the roll program gamma(t) that gives a gliding
 * capsule the largest crossrange, by the gradient method of section 5.4
 * (optim/gradient.h), from the constant program gamma = 40 deg (Fig. 5.4).
 *
 * The model is (5.93): the 3-D entry equations (4.24)-(4.25) in the
 * equatorial plane with the longitude dropped, flown by the very capsule
 * of `entry` (models/entry_model.h, tl_entry_rates), so the optimum's
 * table (columns t, roll) flies again in `entry --table`. The lost
 * (5.94)-(5.101) are derived here from (5.32)-(5.37) and (5.45)-(5.49)
 * (the help text below repeats the derivation).
 */
#include "problems/crossrange.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "optim/gradient.h"
#include "optim/iterlog.h"
#include "problem.h"

#define L_REF 1e3 /* J in units of 1 km of crossrange */
#define MAX_NODES 20001

/* ---- the model (5.93) and its derivatives ---------------------------- */

static void to_entry(const double *x, double *y)
{
    memset(y, 0, TL_EY_N3 * sizeof *y);
    y[TL_EY_V] = x[TL_CR_V];
    y[TL_EY_THETA] = x[TL_CR_THETA];
    y[TL_EY_PSI] = x[TL_CR_PSI];
    y[TL_EY_H] = x[TL_CR_H];
    y[TL_EY_PHI] = x[TL_CR_PHI];
}

/* (5.93): (4.24)-(4.25) without lambda, through entry's own rates. */
int tl_cr_rates(tl_cr_model *m, double t, const double *x, double gamma, double *xdot)
{
    double y[TL_EY_N3], yd[TL_EY_N3];
    to_entry(x, y);
    m->c.roll = gamma;
    m->c.table = NULL;
    if (tl_entry_rates(&m->c, t, y, yd) != 0)
        return -1;
    xdot[TL_CR_V] = yd[TL_EY_V];
    xdot[TL_CR_THETA] = yd[TL_EY_THETA];
    xdot[TL_CR_PSI] = yd[TL_EY_PSI];
    xdot[TL_CR_H] = yd[TL_EY_H];
    xdot[TL_CR_PHI] = yd[TL_EY_PHI];
    return 0;
}

/* What the derivatives of (5.93) are made of at x: r = R + h, g (1.54)
 * with dg/dh = -2 g/r, q = rho V^2/2 with d rho/dh = -rho/h_н (1.64),
 * the drag D = sigma_x g0 q and the lift L = K D per unit mass. */
typedef struct cr_point {
    double r, g, D, L, hn;
    double sth, cth, sps, cps, tph, cph;
} cr_point;

static void point(const tl_cr_model *m, const double *x, cr_point *p)
{
    const tl_entry_model *em = &m->c.model;
    double V = x[TL_CR_V], h = x[TL_CR_H];
    p->r = em->R + h;
    p->g = em->gravity(h);
    p->D = m->c.veh.sigma_x * em->g0 * 0.5 * em->density(h) * V * V;
    p->L = m->c.veh.K * p->D;
    p->hn = em->hn;
    p->sth = sin(x[TL_CR_THETA]), p->cth = cos(x[TL_CR_THETA]);
    p->sps = sin(x[TL_CR_PSI]), p->cps = cos(x[TL_CR_PSI]);
    p->tph = tan(x[TL_CR_PHI]), p->cph = cos(x[TL_CR_PHI]);
}

/* df/dx of (5.93), every term (the book's (5.101) drops the dg/dr ones). */
void tl_cr_jacobian(const tl_cr_model *m, const double *x, double gamma, double *A)
{
    cr_point p;
    point(m, x, &p);
    double V = x[TL_CR_V], r = p.r, g = p.g, D = p.D, L = p.L, hn = p.hn;
    double sg = sin(gamma), cg = cos(gamma);
    double sth = p.sth, cth = p.cth, sps = p.sps, cps = p.cps, tph = p.tph;
    double k3 = V * cth / r * cps * tph; /* the frame's turn in psi' */
    memset(A, 0, TL_CR_NX * TL_CR_NX * sizeof *A);
#define J(i, j) A[(i) * TL_CR_NX + (j)]
    /* f1 = -D - g sin(theta) */
    J(0, 0) = -2.0 * D / V;
    J(0, 1) = -g * cth;
    J(0, 3) = D / hn + 2.0 * g * sth / r;
    /* f2 = (L cos(gamma) - g cos(theta))/V + V cos(theta)/r */
    J(1, 0) = L * cg / (V * V) + g * cth / (V * V) + cth / r;
    J(1, 1) = g * sth / V - V * sth / r;
    J(1, 3) = -L * cg / (hn * V) + 2.0 * g * cth / (r * V) - V * cth / (r * r);
    /* f3 = -L sin(gamma)/(V cos(theta)) - (V cos(theta)/r) cos(psi) tan(phi) */
    J(2, 0) = -L * sg / (V * V * cth) - k3 / V;
    J(2, 1) = -L * sg * sth / (V * cth * cth) + V * sth / r * cps * tph;
    J(2, 2) = V * cth / r * sps * tph;
    J(2, 3) = L * sg / (hn * V * cth) + k3 / r;
    J(2, 4) = -V * cth / r * cps / (p.cph * p.cph);
    /* f4 = V sin(theta) */
    J(3, 0) = sth;
    J(3, 1) = V * cth;
    /* f5 = V cos(theta) sin(psi)/r */
    J(4, 0) = cth * sps / r;
    J(4, 1) = -V * sth * sps / r;
    J(4, 2) = V * cth * cps / r;
    J(4, 3) = -V * cth * sps / (r * r);
#undef J
}

/* (5.101) lambda_j' = -dH/dx_j = -sum_i lambda_i df_i/dx_j (F = 0). */
int tl_cr_adjoint(const tl_cr_model *m, const double *x, double gamma, const double *lam,
                  double *lamdot)
{
    double A[TL_CR_NX * TL_CR_NX];
    if (!(x[TL_CR_V] > 0.0) || fabs(cos(x[TL_CR_THETA])) < 1e-9)
        return -1;
    tl_cr_jacobian(m, x, gamma, A);
    for (int j = 0; j < TL_CR_NX; j++) {
        double s = 0.0;
        for (int i = 0; i < TL_CR_NX; i++)
            s += lam[i] * A[i * TL_CR_NX + j];
        lamdot[j] = -s;
    }
    return 0;
}

/* dH/dgamma of (5.100): the roll enters f2 through cos and f3 through sin. */
double tl_cr_dHdu(const tl_cr_model *m, const double *x, double gamma, const double *lam)
{
    cr_point p;
    point(m, x, &p);
    double V = x[TL_CR_V];
    return -lam[TL_CR_THETA] * p.L * sin(gamma) / V -
           lam[TL_CR_PSI] * p.L * cos(gamma) / (V * p.cth);
}

/* ---- the callbacks of the gradient method ----------------------------- */

static int cb_f(void *user, double t, const double *x, const double *u, double *xdot)
{
    return tl_cr_rates(user, t, x, u[0], xdot);
}

static int cb_adjoint(void *user, double t, const double *x, const double *u,
                      const double *lam, double *lamdot)
{
    (void)t;
    return tl_cr_adjoint(user, x, u[0], lam, lamdot);
}

static int cb_dHdu(void *user, double t, const double *x, const double *u, const double *lam,
                   double *g)
{
    (void)t;
    g[0] = tl_cr_dHdu(user, x, u[0], lam);
    return isfinite(g[0]) ? 0 : -1;
}

/* (5.106) phi = r - (R + h_k) = h - h_k */
static double cb_phi(void *user, const double *x)
{
    const tl_cr_model *m = user;
    return x[TL_CR_H] - m->c.hk;
}

static void cb_dphidx(void *user, const double *x, double *g)
{
    (void)user, (void)x;
    memset(g, 0, TL_CR_NX * sizeof *g);
    g[TL_CR_H] = 1.0;
}

/* (5.97) G = side R phi(t_k)/L_ref: minus the crossrange towards the bank,
 * in km (the book's G = -x5 for a bank to the left, side = -1). */
static double cb_G(void *user, const double *x)
{
    const tl_cr_model *m = user;
    return m->side * m->c.model.R * x[TL_CR_PHI] / L_REF;
}

static void cb_dGdx(void *user, const double *x, double *g)
{
    const tl_cr_model *m = user;
    (void)x;
    memset(g, 0, TL_CR_NX * sizeof *g);
    g[TL_CR_PHI] = m->side * m->c.model.R / L_REF;
}

/* ---- parameters ------------------------------------------------------------ */

enum {
    P_SIGMA, P_K, P_ROLL0, P_V0, P_TH0, P_H0, P_HK, P_STEP, P_ALPHA, P_DUMAX, P_ITER,
    P_EPSJ, P_DELTAU, P_TMAX, P_COUNT
};

/* The book's data are lost (L4004): the vehicle of variant 20 of the entry
 * lab (share/variants/entry.csv: sigma_x = 4e-4 m^2/N, K = 0.5), entering
 * at 7800 m/s, -1 deg from the lab's 120 km, down to its 9 km. */
static const tl_param_def params[P_COUNT] = {
    [P_SIGMA] = {"sigma_x", "ballistic parameter C_x S/(m g0) (4.1)", "σ_x", "m²/N", 1.0, 4e-4,
                 0, 0.01, TL_P_MIN_OPEN | TL_P_KEY, NULL,
                 "a vehicle without drag (sigma_x <= 0) never slows down"},
    [P_K] = {"K", "lift-to-drag ratio C_y/C_x", "K", "", 1.0, 0.5, 0, 3,
             TL_P_MIN_OPEN | TL_P_KEY, NULL, "without lift there is no crossrange to optimise"},
    [P_ROLL0] = {"roll0", "initial constant roll γ⁽⁰⁾ (> 0 banks right)", "γ⁽⁰⁾", "deg",
                 TL_DEG2RAD, 40, -179, 179, TL_P_KEY, NULL, NULL},
    [P_V0] = {"v0", "entry speed", "V_e", "m/s", 1.0, 7800, 100, 20000, TL_P_KEY, NULL},
    [P_TH0] = {"theta0", "entry flight-path angle (< 0: descent)", "θ_e", "deg", TL_DEG2RAD,
               -1, -89, 0, TL_P_KEY | TL_P_MAX_OPEN, NULL,
               "a non-negative angle means climbing out of the atmosphere"},
    [P_H0] = {"h0", "entry altitude (atmosphere boundary)", "h_e", "km", 1e3, 120, 0, 1000,
              TL_P_MIN_OPEN, NULL},
    [P_HK] = {"hk", "end altitude h_k (5.106), below h0", "h_k", "km", 1e3, 9, 0, 1000, 0, NULL},
    [P_STEP] = {"step", "node spacing of the roll program", "h", "s", 1.0, 10, 1, 600, 0, NULL},
    [P_ALPHA] = {"alpha", "step factor α of (5.51), per unit of ∂H/∂γ", "α", "", 1.0, 0.02,
                 0, 1e6, TL_P_MIN_OPEN, NULL},
    [P_DUMAX] = {"du_max", "step limit Δu₀ of (5.53)", "Δu₀", "deg", TL_DEG2RAD, 5, 0, 90,
                 TL_P_MIN_OPEN, NULL},
    [P_ITER] = {"iterations", "iteration limit", "", "", 1.0, 300, 1, 10000, TL_P_INTEGER, NULL},
    [P_EPSJ] = {"eps_J", "stop (5.56): change of the crossrange below", "ε", "km", 1e3, 0.01, 0,
                1e3, 0, NULL},
    [P_DELTAU] = {"delta_u", "stop (5.56): largest change of γ below", "δ", "deg", TL_DEG2RAD,
                  0.05, 0, 90, 0, NULL},
    [P_TMAX] = {"tmax", "longest flight time (the program's grid reaches it)", "t_max", "s", 1.0,
                3600, 0, 1e5, TL_P_MIN_OPEN, NULL},
};

static size_t nodes_of(const double *si)
{
    return (size_t)ceil(si[P_TMAX] / si[P_STEP] - 1e-9) + 1;
}

static tl_status check(const double *si, tl_error *err)
{
    if (!(si[P_HK] < si[P_H0]))
        return tl_error_set(err, TL_EINVAL,
                            "hk = %.10g km is out of range: allowed 0 <= hk < h0 = %.10g km "
                            "(the end altitude must be below the entry altitude)",
                            si[P_HK] / 1e3, si[P_H0] / 1e3);
    if (fabs(si[P_ROLL0]) < 0.5 * TL_DEG2RAD)
        return tl_error_set(err, TL_EINVAL,
                            "roll0 = %.10g deg is out of range: allowed 0.5 <= |roll0| <= 179 deg "
                            "(its sign chooses the side of the crossrange; at 0 there is none)",
                            si[P_ROLL0] * TL_RAD2DEG);
    if (nodes_of(si) > MAX_NODES)
        return tl_error_set(err, TL_EINVAL,
                            "tmax / step = %.10g nodes of the roll program: at most %d (raise "
                            "step or lower tmax)",
                            si[P_TMAX] / si[P_STEP], MAX_NODES - 1);
    return TL_OK;
}

/* The capsule of `entry` with its lab defaults for what the trajectory
 * does not feel (the heat shield, r_н = 3 m), CVODE, dt = 1 s. */
static void model_from(const double *si, tl_cr_model *m)
{
    memset(m, 0, sizeof *m);
    tl_entry_case *c = &m->c;
    tl_entry_model_book(&c->model);
    c->veh = (tl_entry_vehicle){si[P_SIGMA], si[P_K], 3.0, 0.7, 1500.0, 700e3, 1100.0};
    c->roll = si[P_ROLL0];
    c->V0 = si[P_V0];
    c->theta0 = si[P_TH0];
    c->h0 = si[P_H0];
    c->hk = si[P_HK];
    c->tmax = si[P_TMAX];
    c->dt = 1.0;
    c->print_dt = 10.0;
    c->method = TL_ODE_CVODE;
    m->side = si[P_ROLL0] > 0.0 ? 1.0 : -1.0;
}

/* ---- outputs and series -------------------------------------------------- */

enum {
    O_LC0, O_LC, O_GAIN, O_ROLL_BEST, O_LC_BEST, O_GAIN_BEST, O_J0, O_J, O_ITER, O_CONV,
    O_STALL, O_NFWD, O_NBWD, O_N_MAX, O_T_F, O_V_F, O_TH_F, O_H_F, O_L, O_PSI_F, O_PHI_F,
    O_ROLL_END, O_T_F0, O_COUNT
};

static const tl_output_def outputs[O_COUNT] = {
    [O_LC0] = TL_OUT_KM("Lc0", "crossrange of the initial program γ = γ⁽⁰⁾"),
    [O_LC] = TL_OUT_KM("Lc", "crossrange of the optimal program"),
    [O_GAIN] = TL_OUT("gain", "gain over the initial program", "%", 1.0),
    [O_ROLL_BEST] = TL_OUT_DEG("roll_best", "best constant roll (scan 5°...90°)"),
    [O_LC_BEST] = TL_OUT_KM("Lc_best", "crossrange of the best constant roll"),
    [O_GAIN_BEST] = TL_OUT("gain_best", "gain over the best constant roll", "%", 1.0),
    [O_J0] = TL_OUT_PURE("J0", "functional J = −L_c/km of the initial program"),
    [O_J] = TL_OUT_PURE("J", "functional J = −L_c/km at the optimum"),
    [O_ITER] = TL_OUT_PURE("iterations", "iterations (improvements of γ(t))"),
    [O_CONV] = TL_OUT_BOOL("converged", "stopping rule (5.56) met"),
    [O_STALL] = TL_OUT_BOOL("stalled", "stopped: no decrease after the halvings (5.54)"),
    [O_NFWD] = TL_OUT_PURE("forward_passes", "forward passes"),
    [O_NBWD] = TL_OUT_PURE("backward_passes", "backward (adjoint) passes"),
    [O_N_MAX] = TL_OUT_PURE("n_max", "maximum load factor n_max (4.2), optimum"),
    [O_T_F] = TL_OUT("t_f", "flight time to h_k, optimum", "s", 1.0),
    [O_V_F] = TL_OUT_MS("V_f", "final speed, optimum"),
    [O_TH_F] = TL_OUT_DEG("theta_f", "final flight-path angle θ, optimum"),
    [O_H_F] = TL_OUT_KM("h_f", "final altitude, optimum"),
    [O_L] = TL_OUT_KM("L", "downrange L = λR, optimum"),
    [O_PSI_F] = TL_OUT_DEG("psi_f", "final heading ψ, optimum"),
    [O_PHI_F] = TL_OUT_DEG("phi_f", "final latitude φ, optimum"),
    [O_ROLL_END] = TL_OUT_DEG("roll_end", "optimal roll at the end"),
    [O_T_F0] = TL_OUT("t_f0", "flight time to h_k, initial program", "s", 1.0),
};

/* The program's columns are entry's table input (t [s], roll [deg]), so
 * the exported series loads with `trajlab run entry --table`. */
static const tl_column program_cols[] = {
    {"t", "time t", "s", 1.0},
    {"roll", "roll angle γ", "deg", TL_DEG2RAD},
};

enum { S_FLIGHT, S_PROGRAM, S_PROGRAM0, S_INITIAL, S_HISTORY, S_COUNT };

static const tl_series_def series[S_COUNT] = {
    [S_FLIGHT] = {"flight", "the flight of the optimal program (every 1 s)", tl_entry_cols3,
                  TL_ENTRY_NCOLS3},
    [S_PROGRAM] = {"program", "the optimal roll program γ(t): entry's table input",
                   program_cols, 2},
    [S_PROGRAM0] = {"program0", "the initial roll program γ = γ⁽⁰⁾", program_cols, 2},
    [S_INITIAL] = {"initial", "the flight of the initial program (every 1 s)", tl_entry_cols3,
                   TL_ENTRY_NCOLS3},
    [S_HISTORY] = {"history", "iterations of the gradient method", tl_iterlog_cols, TL_IL_N},
};

/* ---- the run --------------------------------------------------------------- */

/* The crossrange towards the bank of a flight, m. */
static double crossrange(const tl_cr_model *m, const tl_entry_out *o)
{
    return -m->side * o->Lc;
}

/* The best constant roll of 5, 10, ..., 90 deg (towards the side). */
static void scan_constant(const tl_cr_model *m, double *roll, double *Lc)
{
    *roll = NAN, *Lc = -INFINITY;
    for (int k = 1; k <= 18; k++) {
        tl_entry_case c = m->c;
        tl_entry_out o;
        tl_error err;
        c.roll = m->side * 5.0 * k * TL_DEG2RAD;
        c.table = NULL;
        if (tl_entry_simulate(&c, NULL, NULL, &o, &err) == TL_OK && crossrange(m, &o) > *Lc)
            *Lc = crossrange(m, &o), *roll = c.roll;
    }
}

/* The nodes that reach t_k: the last one at or beyond it (linear between
 * nodes, held after the last, both in the method and in entry's table);
 * that last one is then moved to t_k with the program's value there. */
static size_t program_nodes(const tl_grad_opts *go, double t_end)
{
    size_t n = (size_t)ceil(t_end / go->h - 1e-9) + 1;
    return n < go->nnodes ? n : go->nnodes;
}

void tl_cr_setup(const double *si, tl_cr_run *w)
{
    model_from(si, &w->m);
    w->roll0 = si[P_ROLL0];
    w->x0[TL_CR_V] = si[P_V0];
    w->x0[TL_CR_THETA] = si[P_TH0];
    w->x0[TL_CR_PSI] = 0.0;
    w->x0[TL_CR_H] = si[P_H0];
    w->x0[TL_CR_PHI] = 0.0;
    w->umin = w->m.side > 0 ? 0.0 : -TL_PI;
    w->umax = w->m.side > 0 ? TL_PI : 0.0;
    w->gp = (tl_grad_problem){.nx = TL_CR_NX, .nu = 1, .t0 = 0.0, .x0 = w->x0,
                              .tmax = si[P_TMAX], .user = &w->m, .f = cb_f,
                              .adjoint = cb_adjoint, .dHdu = cb_dHdu, .phi = cb_phi,
                              .phi_direction = -1, .G = cb_G, .dGdx = cb_dGdx,
                              .dphidx = cb_dphidx, .umin = &w->umin, .umax = &w->umax};
    tl_grad_opts_default(&w->go);
    w->alpha = si[P_ALPHA];
    w->du_max = si[P_DUMAX];
    w->go.nnodes = nodes_of(si);
    w->go.h = si[P_STEP];
    w->go.alpha = &w->alpha;
    w->go.du_max = &w->du_max;
    w->go.adapt = 1;
    w->go.eps_J = si[P_EPSJ] / L_REF;
    w->go.delta_u = si[P_DELTAU];
    w->go.max_iter = (long)si[P_ITER];
}

/* Flies a program in entry's model: the table's nodes or a constant. */
static tl_status fly(const tl_cr_run *w, const tl_roll_table *tab, double roll, tl_series *full,
                     tl_entry_out *o, tl_result *res)
{
    tl_entry_case c = w->m.c;
    tl_error err;
    c.roll = roll;
    c.table = tab;
    tl_status st = tl_entry_simulate(&c, NULL, full, o, &err);
    return st == TL_OK ? TL_OK : tl_result_fail_error(res, &err);
}

static tl_status add_program(tl_result *res, size_t k, const double *t, const double *g,
                             size_t n)
{
    tl_series *s = tl_result_new_series(res, &series[k]);
    if (!s)
        return TL_ENOMEM;
    for (size_t j = 0; j < n; j++) {
        double row[2] = {t[j], g[j]};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

static void set_outputs(tl_result *res, const tl_cr_run *w, const tl_grad_out *go,
                        const tl_entry_out *o0, const tl_entry_out *o, double gamma_end)
{
    double Lc0 = crossrange(&w->m, o0), Lc = crossrange(&w->m, o);
    double roll_best, Lc_best;
    scan_constant(&w->m, &roll_best, &Lc_best);
    tl_result_set(res, O_LC0, Lc0);
    tl_result_set(res, O_LC, Lc);
    tl_result_set(res, O_GAIN, 100.0 * (Lc / Lc0 - 1.0));
    if (isfinite(roll_best)) {
        tl_result_set(res, O_ROLL_BEST, roll_best);
        tl_result_set(res, O_LC_BEST, Lc_best);
        tl_result_set(res, O_GAIN_BEST, 100.0 * (Lc / Lc_best - 1.0));
    }
    tl_result_set(res, O_J0, go->J_first);
    tl_result_set(res, O_J, go->J);
    tl_result_set(res, O_ITER, (double)go->iterations);
    tl_result_set_bool(res, O_CONV, go->converged);
    tl_result_set_bool(res, O_STALL, go->stalled);
    tl_result_set(res, O_NFWD, (double)go->nforward);
    tl_result_set(res, O_NBWD, (double)go->nbackward);
    tl_result_set(res, O_N_MAX, o->n_max);
    tl_result_set(res, O_T_F, o->t_end);
    tl_result_set(res, O_V_F, o->V_end);
    tl_result_set(res, O_TH_F, o->theta_end);
    tl_result_set(res, O_H_F, o->h_end);
    tl_result_set(res, O_L, o->L);
    tl_result_set(res, O_PSI_F, o->psi_end);
    tl_result_set(res, O_PHI_F, o->phi_end);
    tl_result_set(res, O_ROLL_END, gamma_end);
    tl_result_set(res, O_T_F0, o0->t_end);
}

/* After the method: the program up to t_k, its flight in entry's model,
 * the initial program's series and the summary. */
static tl_status finish(tl_result *res, const tl_cr_run *w, const double *u, const tl_grad_out *go,
                        tl_series *flight, const tl_entry_out *o0)
{
    size_t n = program_nodes(&w->go, go->t_end);
    double *t = malloc(2 * n * sizeof *t), *g = t + n;
    if (!t)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    for (size_t j = 0; j < n; j++)
        t[j] = (double)j * w->go.h, g[j] = u[j];
    if (n >= 2 && t[n - 1] > go->t_end && go->t_end > t[n - 2]) {
        /* the last row at t_k itself: the same program on [0, t_k] */
        tl_grad_control_at(&w->go, 1, u, go->t_end, &g[n - 1]);
        t[n - 1] = go->t_end;
    }
    tl_roll_table tab = {n, t, g};
    tl_entry_out o;
    tl_status st = fly(w, &tab, 0.0, flight, &o, res);
    if (st == TL_OK)
        st = add_program(res, S_PROGRAM, t, g, n);
    double t0[2] = {0.0, o0->t_end}, g0[2] = {w->roll0, w->roll0};
    if (st == TL_OK)
        st = add_program(res, S_PROGRAM0, t0, g0, 2);
    double gamma_end = tl_roll_table_at(&tab, o.t_end);
    free(t);
    if (st != TL_OK)
        return st;
    set_outputs(res, w, go, o0, &o, gamma_end);
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_cr_run w;
    tl_cr_setup(si, &w);
    res->method = "gradient method (5.4): adjoint (5.101) backwards by CVODE";
    tl_series *flight = tl_result_new_series(res, &series[S_FLIGHT]);
    tl_series *initial = flight ? tl_result_new_series(res, &series[S_INITIAL]) : NULL;
    tl_series *hist = initial ? tl_result_new_history(res, &series[S_HISTORY]) : NULL;
    if (!hist)
        return res->status;
    tl_entry_out o0;
    tl_status st = fly(&w, NULL, si[P_ROLL0], initial, &o0, res);
    if (st != TL_OK)
        return st;
    double *u = malloc(w.go.nnodes * sizeof *u);
    if (!u)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    for (size_t j = 0; j < w.go.nnodes; j++)
        u[j] = si[P_ROLL0];
    tl_iterlog log;
    tl_iterlog_init(&log, hist, opts->progress, opts->progress_ctx, opts->iterate, opts->clock);
    tl_grad_out go;
    tl_error err;
    st = tl_grad_minimize(&w.gp, &w.go, u, &log, &go, &err);
    if (st != TL_OK) {
        free(u);
        return tl_result_fail_error(res, &err);
    }
    if (tl_iterlog_user_stopped(&log)) {
        res->interrupted = 1;
        res->interrupted_at = log.best_iter;
        res->interrupted_after = log.iter;
    }
    st = finish(res, &w, u, &go, flight, &o0);
    free(u);
    return st;
}

/* ---- the descriptor ------------------------------------------------------ */

static const tl_method_def methods[] = {
    {"gradient", "gradient method (5.4), adjoint by CVODE"},
};

static const tl_figure_def figures[] = {
    {.id = "roll",
     .title = "Roll program γ(t): initial and optimal (Fig. 5.4)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "roll γ",
     .ncurves = 2,
     .curves = {{"program0", "t", "roll", "initial γ = γ⁽⁰⁾", 0},
                {"program", "t", "roll", "optimal γ(t)", 0}},
     .nmarks = 0},
    {.id = "ground",
     .title = "Crossrange against downrange: initial and optimal program",
     .kind = TL_FIG_LINE,
     .xlabel = "downrange L",
     .ylabel = "crossrange L_c",
     .ncurves = 2,
     .curves = {{"initial", "L", "Lc", "initial γ = γ⁽⁰⁾", 0},
                {"flight", "L", "Lc", "optimal γ(t)", 0}},
     .nmarks = 0},
    {.id = "hv",
     .title = "Altitude h(t): initial and optimal program",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "altitude h",
     .ncurves = 2,
     .curves = {{"initial", "t", "h", "initial γ = γ⁽⁰⁾", 0},
                {"flight", "t", "h", "optimal γ(t)", 0}},
     .nmarks = 0},
    {.id = "history",
     .title = "Functional J = −L_c/km against the iteration",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration",
     .ylabel = "functional J",
     .ncurves = 1,
     .curves = {{"history", "iter", "functional", "J", 0, TL_CURVE_LINE}},
     .nmarks = 0},
};

static const tl_preset presets[] = {
    {.id = "5.8",
     .title = "Roll program for the largest crossrange",
     .statement = "Find the roll program γ(t) that gives a gliding capsule entering in the "
                  "equatorial plane the largest crossrange at the end altitude h_k, by the "
                  "gradient method, starting from the constant γ = 40°, and give its gain over "
                  "the constant program (the book: +8.6 % for its data, which are lost; here "
                  "the vehicle of variant 20 of the entry lab, σ_x = 4·10⁻⁴ m²/N and "
                  "K = 0.5, entering at 7800 m/s and −1° from 120 km, down to 9 km).",
     .values = "sigma_x=0.0004 K=0.5 roll0=40 v0=7800 theta0=-1 h0=120 hk=9",
     .method = NULL},
};

const tl_problem tl_problem_crossrange = {
    .id = "crossrange",
    .chapter = 5,
    .section = "5.8",
    .kind = "task",
    .title = "Roll program for maximum crossrange (gradient method)",
    .title_ru = "Оптимальная программа крена для максимальной боковой дальности",
    .about =
        "The roll program γ(t) that takes a gliding capsule farthest sideways, by the gradient "
        "method (5.4), from the constant program γ = γ⁽⁰⁾ = 40° (Fig. 5.4). Model (5.93): the "
        "3-D equations (4.24)-(4.25) with the entry along the equator and the longitude "
        "dropped, the very capsule of the entry lab (gravity (1.54), atmosphere (1.64)): "
        "x1 = V, x2 = θ, x3 = ψ, x4 = r (here h = r − R, the same derivatives), x5 = φ; "
        "f1 = −D − g sin θ, f2 = (L cos γ − g cos θ)/V + V cos θ/r, "
        "f3 = −L sin γ/(V cos θ) − (V cos θ/r) cos ψ tg φ, f4 = V sin θ, "
        "f5 = V cos θ sin ψ/r, with D = σ_x g0 q, L = K D, q = ρV²/2. "
        "Derivation of the lost (5.94)-(5.101): (5.94) x(0) = (V_e, θ_e, 0, R + h_e, 0); "
        "the end (5.106) φ = r − (R + h_k) = 0; the functional (5.97) G = −x5(t_k) for a bank "
        "to the left (the book's sign: u2 = sin γ < 0 turns north). A positive γ banks right "
        "and turns south (the lab's convention), so here G = side·R·x5(t_k)/km with side = "
        "sign γ⁽⁰⁾: J = −L_c in km, L_c the crossrange towards the bank (the mirror image "
        "φ → −φ, ψ → −ψ, γ → −γ leaves (5.93) unchanged). F = 0, so (5.100) H = Σ λi fi, and "
        "(5.101) λ̇j = −∂H/∂xj = −Σ λi ∂fi/∂xj with every term kept, using ∂q/∂V = 2q/V, "
        "∂ρ/∂r = −ρ/h_s and ∂g/∂r = −2g/r: "
        "λ̇1 = λ1·2D/V − λ2(L cos γ/V² + g cos θ/V² + cos θ/r) + λ3(L sin γ/(V² cos θ) + cos θ "
        "cos ψ tg φ/r) − λ4 sin θ − λ5 cos θ sin ψ/r; "
        "λ̇2 = λ1 g cos θ − λ2(g/V − V/r) sin θ + λ3(L sin γ sin θ/(V cos² θ) − V sin θ cos ψ "
        "tg φ/r) − λ4 V cos θ + λ5 V sin θ sin ψ/r; "
        "λ̇3 = −λ3 V cos θ sin ψ tg φ/r − λ5 V cos θ cos ψ/r; "
        "λ̇4 = −λ1(D/h_s + 2g sin θ/r) + λ2(L cos γ/(h_s V) − 2g cos θ/(rV) + V cos θ/r²) − "
        "λ3(L sin γ/(h_s V cos θ) + V cos θ cos ψ tg φ/r²) + λ5 V cos θ sin ψ/r²; "
        "λ̇5 = λ3 V cos θ cos ψ/(r cos² φ). The printed (5.101) is garbled, and the book's "
        "adjoint systems drop the ∂g/∂r terms (see (5.112)). Every term is kept here: at "
        "γ = 40° dropping the ∂g/∂r and 1/r² terms errs the adjoint gradient by 1 % (rms "
        "over the nodes), dropping the terms of the frame's turn (tg φ, cos ψ) by 4 %, up "
        "to 20 % at the early nodes; the finite-difference check needs them all. "
        "The control: ∂H/∂γ = −λ2 L sin γ/V − λ3 L cos γ/(V cos θ) (the book's (5.102) in "
        "u1 = cos γ). The end (5.104)/(5.106) with (5.48)-(5.49): ∂G/∂x = side·(R/km)·e5, "
        "∂φ/∂x = e4, μ = −Ġ/φ̇ = −side (R/km) f5/f4, so λ1 = λ2 = λ3 = 0, λ4(t_k) = "
        "side (R/km) f5/f4, λ5(t_k) = −side R/km (the book's λ4 = −ẋ5/ẋ4, λ5 = 1 in its "
        "scale and sign). The gradient method: γ on a grid of nodes every h s, the update "
        "(5.51) Δγ = α ∂H/∂γ at the nodes within |Δγ| ≤ Δu₀ (5.53) and 0 ≤ γ ≤ 180° (the "
        "side of the bank), halving (5.54), stop (5.56). The book's data are lost: here the "
        "vehicle of variant 20 of the entry lab (σ_x = 4·10⁻⁴ m²/N, K = 0.5), entering at "
        "7800 m/s and −1° from 120 km, down to 9 km (r_n = 3 m for the flight's heating). "
        "The optimal program (series program: columns t [s], roll [deg]) flies again in `entry` (run entry "
        "--table FILE) with the same crossrange. The gain depends on the data, so it differs "
        "from the book's +8.6 %; the gain over the best constant roll of a scan is also "
        "given.",
    .params = params,
    .nparams = P_COUNT,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = O_COUNT,
    .series = series,
    .nseries = S_COUNT,
    .methods = methods,
    .nmethods = sizeof methods / sizeof methods[0],
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
