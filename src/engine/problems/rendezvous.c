/* rendezvous: section 5.7 «Оптимальная программа сближения», the in-plane
 * rendezvous with a target on an elliptic orbit at minimum fuel, by the
 * penalty method (5.5) minimised by the parabolic coordinate descent (5.44).
 *
 * Model (5.79)-(5.83), with the inventory's corrections (the thrust terms
 * divided by x5; omega and epsilon of the target's true anomaly eta).
 * The book's (5.86)-(5.91) are lost; they are derived here (and in the
 * about text) from the maximum principle of 5.2:
 *   J = -x5(t_k) (G = -x5, F = 0: the largest final mass);
 *   H = l1 x2 + l2 (eps x3 + w^2 x1 + 2w x4 + g_x + I u3 u1/x5) + l3 x4
 *       + l4 (mu/r^2 - eps x1 + w^2 x3 - 2w x2 + g_y + I u3 u2/x5) - l5 u3;
 *   l' = -dH/dx (5.35), with the gravity gradient at the chaser;
 *   u1, u2 = (l2, l4)/|(l2, l4)| (H largest on the unit circle (5.34));
 *   u3 = mdot_max when R = I |(l2, l4)|/x5 - l5 > 0, 0 when R < 0;
 *   l5(t_k) = 1 (5.37); x1..x4(t_k) = 0 (5.85); H(t_k) = 0 (5.39), and at
 *   x = 0 every term of H but u3 R vanishes, so u3(t_k) R(t_k) = 0: the
 *   last burn ends with the manoeuvre, R(t_k) = 0 (the book's L3925).
 * The adjoint system is homogeneous in lambda (the control sees only the
 * primer's direction and the sign of R), so lambda is normalised by
 * l5(t0) = I/m0 instead of l5(t_k) = 1: R(t0) = (I/m0)(|p(t0)| - 1).
 * Penalty (5.5): Phi = w_r x1^2 + w_v x2^2 + w_r x3^2 + w_v x4^2 at the
 * end, minimised over l1..l4(t0) by coordinate descent. The end (param
 * end): t_k = T fixed (default); or t_k free where x stops falling, or at
 * the book's (5.45) x1 = 0 (L3929-L3933; a flight whose x stops short of 0
 * ends there with w_r x1^2 counted), both with w_H (H/H0)^2 added for
 * H(t_k) = 0 as (5.78) of Appendix A (H0 = I mdot_max/m0). (5.45) is a
 * tangency at a soft rendezvous (x2 = 0 where x1 = 0), so the penalty has
 * a kink there on which a coordinate-wise descent stalls: hence the fixed
 * end by default. For the fixed end, H(t_k)/l5(t_k) = dm_k/dt_k (the
 * sensitivity of the optimum), reported and tested.
 * Initial guess: the cheapest two-impulse transfer of the linearised
 * (5.83) that arrives at T (possibly coasting first), its primer vector,
 * scaled so that the burns last about what Tsiolkovsky gives; the descent
 * works in coordinates orthonormal for the misses (basis()).
 */
#include "problems/rendezvous.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */
#include <string.h>

#include "constants.h"
#include "ode.h"
#include "optim/coord_descent.h"
#include "optim/iterlog.h"
#include "problem.h"
#include "work.h"

enum {
    P_HP, P_E, P_ETA0, P_X0, P_Y0, P_VX0, P_VY0, P_M0, P_ISP, P_MDOT, P_TGUESS,
    P_END, P_WR, P_WV, P_WH, P_D, P_MAXIT, P_STEP, P_DT, NP
};

/* How the motion ends (the values are the engine's). */
enum { ENDM_FIXED = 0, ENDM_XMIN = 1, ENDM_X0 = 2 };
static const tl_choice end_options[] = {
    {"fixed", "at the planned time T (t_k = T fixed)", ENDM_FIXED},
    {"xmin", "where x stops falling, ẋ = 0 (t_k free)", ENDM_XMIN},
    {"x0", "at x = 0, the book's (5.45) (t_k free)", ENDM_X0},
};

static const tl_param_def params[NP] = {
    [P_HP] = {"hp", "perigee altitude of the target's orbit", "h_π", "km", 1e3, 300, 100,
              40000, 0, NULL},
    [P_E] = {"e", "eccentricity of the target's orbit", "e", "", 1.0, 0.05, 0, 0.9,
             TL_P_MAX_OPEN, NULL},
    [P_ETA0] = {"eta0", "target's true anomaly at t0", "η0", "deg", TL_DEG2RAD, 0, -360, 360,
                0, NULL},
    [P_X0] = {"x0", "chaser's x at t0 (behind the target: x > 0)", "x0", "km", 1e3, 5, 0, 100,
              TL_P_MIN_OPEN, NULL,
              "the manoeuvre ends where x comes down to 0 (5.45): the chaser starts behind"},
    [P_Y0] = {"y0", "chaser's y at t0 (below the target: y < 0)", "y0", "km", 1e3, -0.5, -100,
              100, 0, NULL},
    [P_VX0] = {"vx0", "chaser's dx/dt at t0", "ẋ0", "m/s", 1.0, 0, -200, 200, 0, NULL},
    [P_VY0] = {"vy0", "chaser's dy/dt at t0", "ẏ0", "m/s", 1.0, 0, -200, 200, 0, NULL},
    [P_M0] = {"m0", "chaser's initial mass", "m0", "kg", 1.0, 1000, 0, 1e6, TL_P_MIN_OPEN,
              NULL},
    [P_ISP] = {"isp", "specific impulse", "I_sp", "m/s", 1.0, 3000, 0, 5e5, TL_P_MIN_OPEN,
               NULL},
    [P_MDOT] = {"mdot", "largest mass flow", "ṁ_max", "kg/s", 1.0, 0.1, 0, 1000,
                TL_P_MIN_OPEN, NULL},
    [P_TGUESS] = {"tguess", "planned transfer time (the two-impulse initial guess)", "T", "s",
                  1.0, 800, 0, 1e5, TL_P_MIN_OPEN, NULL},
    [P_END] = {"end", "end of the motion and of the penalty's terms", "t_k", "", 1.0,
               ENDM_FIXED, 0, 2, 0, NULL, NULL, TL_PK_CHOICE, end_options, 3},
    [P_WR] = {"w_r", "penalty weight of the position miss", "w_r", "1/m²", 1.0, 1e-4, 0, 1e6,
              TL_P_MIN_OPEN, NULL},
    [P_WV] = {"w_v", "penalty weight of the velocity miss", "w_v", "s²/m²", 1.0, 1, 0, 1e6,
              TL_P_MIN_OPEN, NULL},
    [P_WH] = {"w_H", "penalty weight of H(t_k) (free end time)", "w_H", "", 1.0, 1, 0, 1e6, 0,
              NULL},
    [P_D] = {"d", "half-step of the coordinate descent (5.44)", "d", "", 1.0, 0.01, 0, 1,
             TL_P_MIN_OPEN, NULL},
    [P_MAXIT] = {"maxiter", "largest number of descent sweeps per round", "N", "", 1.0, 20, 1, 10000,
                 TL_P_INTEGER, NULL},
    [P_STEP] = {"step", "output interval of the trajectory", "Δt", "s", 1.0, 2, 0, 1e4,
                TL_P_MIN_OPEN, NULL},
    [P_DT] = {"dt", "RK4 step of the book method", "h_RK", "s", 1.0, 1, 0, 100, TL_P_MIN_OPEN,
              NULL},
};

static const tl_method_def methods[] = {
    {"accurate", "penalty (5.5) by coordinate descent (5.44), CVODE with switching events"},
    {"book", "penalty (5.5) by coordinate descent (5.44), RK4 with a fixed step"},
};

/* ---- the model ---------------------------------------------------------- */

void tl_rdv_target(const tl_rdv_model *m, double eta, double *r, double *omega,
                   double *epsilon)
{
    double k = 1.0 + m->e * cos(eta);
    double p3 = m->p * m->p * m->p;
    *r = m->p / k;
    *omega = sqrt(m->mu / p3) * k * k;                       /* (5.81) omega = eta' */
    *epsilon = -2.0 * m->mu * m->e / p3 * k * k * k * sin(eta); /* epsilon = eta'' */
}

/* The primer's direction (u1, u2) and length |(l2, l4)|. */
static double primer(const double *y, double *u1, double *u2)
{
    double L = hypot(y[TL_RDV_L2], y[TL_RDV_L4]);
    *u1 = L > 0 ? y[TL_RDV_L2] / L : 1.0;
    *u2 = L > 0 ? y[TL_RDV_L4] / L : 0.0;
    return L;
}

double tl_rdv_switching(const tl_rdv_model *m, const double *y)
{
    double u1, u2;
    return m->isp * primer(y, &u1, &u2) / y[TL_RDV_M] - y[TL_RDV_L5];
}

/* (5.83), and the adjoint system lambda' = -dH/dx of the lost (5.88). */
int tl_rdv_rhs(double t, const double *y, double *f, void *user)
{
    const tl_rdv_model *m = user;
    (void)t;
    double r, w, eps;
    tl_rdv_target(m, y[TL_RDV_ETA], &r, &w, &eps);
    double X = y[TL_RDV_X], Y = r + y[TL_RDV_Y];
    double rho2 = X * X + Y * Y, rho = sqrt(rho2), k = m->mu / (rho2 * rho);
    double u1, u2, L = primer(y, &u1, &u2);
    double u3 = m->burn ? m->mdot : 0.0, acc = m->isp * u3 / y[TL_RDV_M];
    double w2 = w * w;
    f[TL_RDV_X] = y[TL_RDV_VX];
    f[TL_RDV_VX] = eps * y[TL_RDV_Y] + w2 * X + 2.0 * w * y[TL_RDV_VY] - k * X + acc * u1;
    f[TL_RDV_Y] = y[TL_RDV_VY];
    f[TL_RDV_VY] = m->mu / (r * r) - eps * X + w2 * y[TL_RDV_Y] - 2.0 * w * y[TL_RDV_VX] -
                   k * Y + acc * u2;
    f[TL_RDV_M] = -u3;
    /* The gravity gradient d g/d(x1, x3) = -mu/rho^3 (I - 3 R R^T/rho^2). */
    double g11 = -k * (1.0 - 3.0 * X * X / rho2), g12 = 3.0 * k * X * Y / rho2;
    double g22 = -k * (1.0 - 3.0 * Y * Y / rho2);
    double l1 = y[TL_RDV_L1], l2 = y[TL_RDV_L2], l3 = y[TL_RDV_L3], l4 = y[TL_RDV_L4];
    f[TL_RDV_L1] = -(l2 * (w2 + g11) + l4 * (g12 - eps));
    f[TL_RDV_L2] = -l1 + 2.0 * w * l4;
    f[TL_RDV_L3] = -(l2 * (eps + g12) + l4 * (w2 + g22));
    f[TL_RDV_L4] = -2.0 * w * l2 - l3;
    f[TL_RDV_L5] = m->isp * u3 * L / (y[TL_RDV_M] * y[TL_RDV_M]);
    f[TL_RDV_ETA] = w;
    return 0;
}

double tl_rdv_hamiltonian(const tl_rdv_model *m, const double *y)
{
    double f[TL_RDV_N];
    tl_rdv_model mm = *m;
    tl_rdv_rhs(0.0, y, f, &mm);
    double H = 0;
    for (int i = 0; i < 5; i++)
        H += y[TL_RDV_L1 + i] * f[i];
    return H;
}

/* ---- the linearised motion: the two-impulse guess ---------------------- */

/* Phi' = A(t) Phi, A: (5.83) linearised about the target, thrust off. */
static int stm_rhs(double t, const double *y, double *f, void *user)
{
    const tl_rdv_model *m = user;
    (void)t;
    double r, w, eps;
    tl_rdv_target(m, y[16], &r, &w, &eps);
    double k = m->mu / (r * r * r), w2 = w * w;
    const double A[4][4] = {{0, 1, 0, 0},
                            {w2 - k, 0, eps, 2 * w},
                            {0, 0, 0, 1},
                            {-eps, -2 * w, w2 + 2 * k, 0}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int l = 0; l < 4; l++)
                s += A[i][l] * y[4 * l + j];
            f[4 * i + j] = s;
        }
    f[16] = w;
    return 0;
}

/* Phi(t0 + T, t0) of the linearised motion from eta0. */
static tl_status stm(const tl_rdv_model *m, double eta0, double T, double P[4][4],
                     tl_error *err)
{
    double y0[17] = {0};
    for (int i = 0; i < 4; i++)
        y0[5 * i] = 1.0;
    y0[16] = eta0;
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    tl_rdv_model mm = *m;
    tl_ode_problem pr = {.n = 17, .t0 = 0, .tmax = T, .y0 = y0, .rhs = stm_rhs, .user = &mm};
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&pr, &o, &rep, err);
    if (st != TL_OK)
        return st;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            P[i][j] = rep.y_end[4 * i + j];
    return TL_OK;
}

/* x = A^-1 b for 2 x 2; 0 when A is singular. */
static int solve2(double A[2][2], const double b[2], double x[2])
{
    double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    double sc = fabs(A[0][0]) + fabs(A[0][1]) + fabs(A[1][0]) + fabs(A[1][1]);
    if (!(fabs(det) > 1e-9 * sc * sc))
        return 0;
    x[0] = (A[1][1] * b[0] - A[0][1] * b[1]) / det;
    x[1] = (A[0][0] * b[1] - A[1][0] * b[0]) / det;
    return 1;
}

/* The blocks of a 4 x 4 matrix over (x, vx, y, vy): rows ri, columns ci
 * of {0, 2} (position) or {1, 3} (velocity). */
static void block(double P[4][4], int ri, int ci, double B[2][2])
{
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            B[i][j] = P[2 * i + ri][2 * j + ci];
}

tl_status tl_rdv_two_impulse(const tl_rdv_model *m, double eta0, const double s0[4], double T,
                             double dv1[2], double dv2[2], tl_error *err)
{
    double P[4][4], Prr[2][2], Prv[2][2], Pvr[2][2], Pvv[2][2];
    tl_status st = stm(m, eta0, T, P, err);
    if (st != TL_OK)
        return st;
    block(P, 0, 0, Prr), block(P, 0, 1, Prv), block(P, 1, 0, Pvr), block(P, 1, 1, Pvv);
    double r0[2] = {s0[0], s0[2]}, v0[2] = {s0[1], s0[3]}, b[2], v0p[2];
    for (int i = 0; i < 2; i++)
        b[i] = -(Prr[i][0] * r0[0] + Prr[i][1] * r0[1]);
    if (!solve2(Prv, b, v0p))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "tguess = %g s: the two-impulse transfer in this time is singular "
                            "(a whole number of revolutions); take another planned time",
                            T);
    for (int i = 0; i < 2; i++) {
        dv1[i] = v0p[i] - v0[i];
        dv2[i] = -(Pvr[i][0] * r0[0] + Pvr[i][1] * r0[1] + Pvv[i][0] * v0p[0] +
                   Pvv[i][1] * v0p[1]);
    }
    return TL_OK;
}

/* A^-T of a 4 x 4 matrix (the adjoint's transition matrix); 0: singular. */
static int inv_transpose(double P[4][4], double Q[4][4])
{
    double a[4][8];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 8; j++)
            a[i][j] = j < 4 ? P[j][i] : (j - 4 == i);
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int i = c + 1; i < 4; i++)
            if (fabs(a[i][c]) > fabs(a[piv][c]))
                piv = i;
        if (!(fabs(a[piv][c]) > 0))
            return 0;
        for (int j = 0; j < 8; j++) {
            double tmp = a[c][j];
            a[c][j] = a[piv][j], a[piv][j] = tmp;
        }
        double d = a[c][c];
        for (int j = 0; j < 8; j++)
            a[c][j] /= d;
        for (int i = 0; i < 4; i++)
            if (i != c) {
                double q = a[i][c];
                for (int j = 0; j < 8; j++)
                    a[i][j] -= q * a[c][j];
            }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            Q[i][j] = a[i][j + 4];
    return 1;
}

/* |primer| at t of the adjoint lambda(t0) = l0 (Psi = Phi^-T). */
static tl_status primer_at(const tl_rdv_model *m, double eta0, double t, const double l0[4],
                           double *len, tl_error *err)
{
    double P[4][4], Q[4][4];
    tl_status st = stm(m, eta0, t, P, err);
    if (st != TL_OK)
        return st;
    if (!inv_transpose(P, Q))
        return tl_error_set(err, TL_ESOLVER, "the transition matrix at t = %g s is singular", t);
    double p[2];
    for (int i = 0; i < 2; i++) {
        p[i] = 0;
        for (int j = 0; j < 4; j++)
            p[i] += Q[2 * i + 1][j] * l0[j];
    }
    *len = hypot(p[0], p[1]);
    return TL_OK;
}

/* ---- one flight from the initial adjoints ------------------------------ */

#define MAXSW 24

typedef struct rdv_case {
    tl_rdv_model m;
    double y0[TL_RDV_N]; /* the chaser at t0 (adjoints filled per flight) */
    double nref;         /* scale of l1, l3: the mean motion */
    double tmax;
    double wr, wv, wh, h0;
    tl_ode_opts oo;
    tl_iterlog *log;
    double Ai[2][2], B[2][2]; /* the unknowns' map (adjoints_of) */
    double zb[4], Tm[4][4];   /* the descent's coordinates u: z = zb + Tm u */
    int endm;   /* ENDM_* */
} rdv_case;

enum { END_X0 = 1, END_XMIN = 2, END_TMAX = 0, END_T = 3 };

typedef struct rdv_end {
    double y[TL_RDV_N];
    double t;
    int how;             /* END_* */
    int nsw;
    double tsw[MAXSW];   /* switching times */
    int burn0;           /* regime at t0 */
    double H, R, phi, viol;
    double res[5]; /* Phi = sum res_i^2 */
} rdv_end;

static double ev_x(double t, const double *y, void *u)
{
    (void)t, (void)u;
    return y[TL_RDV_X];
}

static double ev_vx(double t, const double *y, void *u)
{
    (void)t, (void)u;
    return y[TL_RDV_VX];
}

static double ev_R(double t, const double *y, void *u)
{
    (void)t;
    return tl_rdv_switching(u, y);
}

/* The adjoints at t0 of the unknowns z: the primer (l2, l4) at t0 (z0,
 * z1) and at the planned end T (z2, z3) of the linearised adjoint system,
 * lambda_r(t0) = A^-1 (p_T - B p_0) (a linear change of the unknowns
 * l1..l4(t0) that makes the two burns nearly independent); l5 = I/m0. */
static void adjoints_of(const rdv_case *c, const double *z, double l[4])
{
    double b[2] = {z[2] - (c->B[0][0] * z[0] + c->B[0][1] * z[1]),
                   z[3] - (c->B[1][0] * z[0] + c->B[1][1] * z[1])};
    l[0] = c->Ai[0][0] * b[0] + c->Ai[0][1] * b[1];
    l[1] = z[0];
    l[2] = c->Ai[1][0] * b[0] + c->Ai[1][1] * b[1];
    l[3] = z[1];
}

static void start_state(const rdv_case *c, const double *z, double *y)
{
    double l[4];
    memcpy(y, c->y0, sizeof c->y0);
    adjoints_of(c, z, l);
    for (int i = 0; i < 4; i++)
        y[TL_RDV_L1 + i] = l[i];
    y[TL_RDV_L5] = c->m.isp / c->y0[TL_RDV_M];
}

/* Flies from z to the end (5.45); sample (may be NULL) gets every output
 * (sm->arc is the model of the arc being flown). TL_EINFEASIBLE: more than
 * MAXSW switches. */
static tl_status fly(const rdv_case *c, const double *z, tl_sample_fn sample, void *ctx,
                     tl_rdv_model *arc, rdv_end *e, tl_error *err)
{
    double y[TL_RDV_N];
    start_state(c, z, y);
    *arc = c->m;
    arc->burn = tl_rdv_switching(arc, y) > 0;
    e->burn0 = arc->burn;
    e->nsw = 0;
    double t = 0;
    size_t nev = c->endm == ENDM_FIXED ? 1 : c->endm == ENDM_XMIN ? 2 : 3;
    for (;;) {
        tl_event ev[3] = {{"thrust switch", ev_R, arc->burn ? -1 : +1, 1},
                          {"x stops falling", ev_vx, +1, 1},
                          {"x = 0 (5.45)", ev_x, -1, 1}};
        tl_ode_problem pr = {TL_RDV_N, t, c->tmax, y, tl_rdv_rhs, arc, ev, nev,
                             sample, ctx};
        tl_ode_report rep;
        tl_status st = tl_ode_solve(&pr, &c->oo, &rep, err);
        if (st != TL_OK)
            return st;
        t = rep.t_end;
        memcpy(y, rep.y_end, sizeof y);
        if (!(y[TL_RDV_M] > 0))
            return TL_EINFEASIBLE; /* the propellant ran out (m <= 0): no such flight */
        if (rep.stop_event != 0) {
            e->how = rep.stop_event == 2   ? END_X0
                     : rep.stop_event == 1 ? END_XMIN
                     : c->endm == ENDM_FIXED ? END_T
                                             : END_TMAX;
            break;
        }
        if (e->nsw == MAXSW)
            return TL_EINFEASIBLE; /* chattering: more than MAXSW switches */
        e->tsw[e->nsw++] = t;
        arc->burn = !arc->burn;
    }
    memcpy(e->y, y, sizeof y);
    e->t = t;
    e->H = tl_rdv_hamiltonian(arc, y);
    e->R = tl_rdv_switching(arc, y);
    double vx = y[TL_RDV_VX], vy = y[TL_RDV_VY], x = y[TL_RDV_X], yy = y[TL_RDV_Y];
    double hn = e->H / c->h0;
    e->res[0] = e->how != END_X0 ? sqrt(c->wr) * x : 0.0;
    e->res[1] = sqrt(c->wv) * vx;
    e->res[2] = sqrt(c->wr) * yy;
    e->res[3] = sqrt(c->wv) * vy;
    e->res[4] = c->endm == ENDM_FIXED ? 0.0 : sqrt(c->wh) * hn;
    e->viol = 0;
    for (int i = 0; i < 4; i++)
        e->viol += e->res[i] * e->res[i];
    e->phi = e->viol + e->res[4] * e->res[4];
    return TL_OK;
}

static void z_of_u(const rdv_case *c, const double *u, double *z)
{
    for (int i = 0; i < 4; i++) {
        z[i] = c->zb[i];
        for (int j = 0; j < 4; j++)
            z[i] += c->Tm[i][j] * u[j];
    }
}

/* Phi at the descent's coordinates u. */
static int penalty_fn(void *user, const double *u, double *f, double *viol, tl_error *err)
{
    rdv_case *c = user;
    tl_rdv_model arc;
    rdv_end e;
    tl_error e2;
    double z[4];
    z_of_u(c, u, z);
    tl_status st = fly(c, z, NULL, NULL, &arc, &e, &e2);
    if (st == TL_EINFEASIBLE || st == TL_ECANCEL || c->log->stop)
        return 1; /* undefined here (a chattering switch) or stopped */
    if (st != TL_OK) {
        *err = e2;
        return st == TL_ESOLVER ? 1 : -1;
    }
    *f = e.phi;
    *viol = e.viol;
    return 0;
}

/* The descent's coordinates at zc: z = zc + L^-T u with J^T J = L L^T, J the
 * misses' derivatives by finite differences, so that near zc the penalty
 * is |res + Q u|^2 with Q's columns orthonormal: a unit step along any
 * coordinate changes sqrt(Phi) by at most 1 and the coordinates do not
 * fight each other (the plain l1..l4 make a valley too narrow for a
 * coordinate-wise descent). The identity when J is rank-deficient. */
static void basis(rdv_case *c, const double *zc, tl_error *err)
{
    memcpy(c->zb, zc, sizeof c->zb);
    memset(c->Tm, 0, sizeof c->Tm);
    for (int i = 0; i < 4; i++)
        c->Tm[i][i] = 1.0;
    tl_rdv_model arc;
    rdv_end e0, e1;
    if (fly(c, zc, NULL, NULL, &arc, &e0, err) != TL_OK)
        return;
    double J[5][4];
    for (int j = 0; j < 4; j++) {
        double z[4], h = 1e-6 * fmax(1.0, fabs(zc[j]));
        memcpy(z, zc, sizeof z);
        z[j] += h;
        if (fly(c, z, NULL, NULL, &arc, &e1, err) != TL_OK || e1.how != e0.how ||
            e1.nsw != e0.nsw)
            return;
        for (int i = 0; i < 5; i++)
            J[i][j] = (e1.res[i] - e0.res[i]) / h;
    }
    double N[4][4], L[4][4] = {{0}}, tr = 0;
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            N[a][b] = 0;
            for (int i = 0; i < 5; i++)
                N[a][b] += J[i][a] * J[i][b];
        }
    for (int a = 0; a < 4; a++)
        tr += N[a][a];
    for (int a = 0; a < 4; a++)
        N[a][a] += 1e-10 * tr;
    for (int a = 0; a < 4; a++) /* Cholesky N = L L^T */
        for (int b = 0; b <= a; b++) {
            double sum = N[a][b];
            for (int k = 0; k < b; k++)
                sum -= L[a][k] * L[b][k];
            if (a == b) {
                if (!(sum > 0))
                    return;
                L[a][a] = sqrt(sum);
            } else
                L[a][b] = sum / L[b][b];
        }
    /* Tm = L^-T: solve L^T Tm = I (upper triangular) */
    double T[4][4];
    for (int col = 0; col < 4; col++)
        for (int a = 3; a >= 0; a--) {
            double sum = a == col;
            for (int k = a + 1; k < 4; k++)
                sum -= L[k][a] * T[k][col];
            T[a][col] = sum / L[a][a];
        }
    memcpy(c->Tm, T, sizeof T);
}

/* The descent in rounds: each from the best point so far, in coordinates
 * made there (basis); a round that gains less than half stops them. */
static tl_status descend(rdv_case *c, const double z0[4][4], const tl_cd_opts *co,
                         tl_iterlog *log, tl_cd_out *out, tl_error *err)
{
    tl_cd_out best = {.f = INFINITY}, o;
    long iters = 0, nfev = 0;
    for (int s = 0; s < 4 && !log->stop; s++) {
        double z[4];
        memcpy(z, z0[s], sizeof z);
        double fprev = INFINITY;
        for (int round = 0; round < 8 && !log->stop; round++) {
            basis(c, z, err);
            double u0[4] = {0, 0, 0, 0};
            tl_status st = tl_cd_minimize(penalty_fn, c, u0, co, log, &o, err);
            iters += o.iterations, nfev += o.nfev + 5;
            if (st != TL_OK)
                return st;
            z_of_u(c, o.x, z);
            if (o.f < best.f) {
                best = o;
                memcpy(best.x, z, sizeof z);
            }
            if (!(o.f < 0.5 * fprev) || o.f < 1e-14)
                break;
            fprev = o.f;
        }
        if (best.f <= co->f_ok)
            break;
    }
    *out = best;
    out->iterations = iters, out->nfev = nfev;
    return isfinite(best.f) || log->stop
               ? TL_OK
               : tl_error_set(err, TL_EINFEASIBLE,
                              "the penalty is undefined at every initial guess");
}

/* ---- series, outputs ----------------------------------------------------- */

static const tl_column traj_cols[] = {
    {"t", "time t", "s", 1.0},
    {"x", "x (behind the target)", "km", 1e3},
    {"vx", "dx/dt", "m/s", 1.0},
    {"y", "y (above the target)", "km", 1e3},
    {"vy", "dy/dt", "m/s", 1.0},
    {"m", "mass m", "kg", 1.0},
    {"mdot", "mass flow ṁ", "kg/s", 1.0},
    {"ubar", "throttle ṁ/ṁ_max", "", 1.0},
    {"sigma", "thrust angle σ1 to Dx", "deg", TL_DEG2RAD},
    {"R", "switching function R m0/I_sp", "", 1.0},
    {"H", "Hamiltonian H/H0", "", 1.0},
};
enum { C_T, C_X, C_VX, C_Y, C_VY, C_M, C_MDOT, C_UBAR, C_SIGMA, C_R, C_H, NC };

static const tl_column burn_cols[] = {
    {"t", "time t", "s", 1.0},
    {"x", "x (behind the target)", "km", 1e3},
    {"y", "y (above the target)", "km", 1e3},
};

/* The history again as a series of the result, with lg Φ for the figure
 * (Φ falls by orders of magnitude). */
static const tl_column descent_cols[] = {
    {"iter", "iteration", "", 1.0},
    {"functional", "penalty Φ", "", 1.0},
    {"lg_phi", "lg Φ", "", 1.0},
};

enum { SER_TRAJ, SER_BURNS, SER_HISTORY, SER_DESCENT, NSER };

static const tl_series_def series[NSER] = {
    [SER_TRAJ] = {"trajectory", "relative trajectory, thrust and switching function",
                  traj_cols, NC},
    [SER_BURNS] = {"burns", "the points of the trajectory with the engine on", burn_cols, 3},
    [SER_HISTORY] = {"history", "coordinate descent: the penalty at each sweep",
                     tl_iterlog_cols, TL_IL_N},
    [SER_DESCENT] = {"descent", "the iteration history, as a series of the result (figures)",
                     descent_cols, 3},
};

enum {
    O_CONVERGED, O_FUEL, O_M_K, O_DV, O_T_K, O_NBURNS, O_B1ON, O_B1OFF, O_B2ON, O_B2OFF, O_B3ON,
    O_B3OFF, O_MISS_R, O_MISS_V, O_X_K, O_VX_K, O_Y_K, O_VY_K, O_H_K, O_R_K, O_END, O_PENALTY,
    O_DMDT, O_ITER, O_NFEV, O_L1, O_L2, O_L3, O_L4, O_DV2, O_FUEL2, O_PMAX, O_PERIOD, O_NO
};

static const tl_output_def outputs[O_NO] = {
    [O_CONVERGED] = TL_OUT_BOOL("converged", "descent converged (every |x_m - x| < ε)"),
    [O_FUEL] = TL_OUT("fuel", "fuel used m0 - m(t_k)", "kg", 1.0),
    [O_M_K] = TL_OUT("m_k", "final mass m(t_k)", "kg", 1.0),
    [O_DV] = TL_OUT_MS("dv", "characteristic velocity I_sp ln(m0/m_k)"),
    [O_T_K] = TL_OUT("t_k", "end of the manoeuvre t_k", "s", 1.0),
    [O_NBURNS] = TL_OUT_PURE("nburns", "number of burns"),
    [O_B1ON] = TL_OUT("burn1_on", "burn 1: engine on", "s", 1.0),
    [O_B1OFF] = TL_OUT("burn1_off", "burn 1: engine off", "s", 1.0),
    [O_B2ON] = TL_OUT("burn2_on", "burn 2: engine on", "s", 1.0),
    [O_B2OFF] = TL_OUT("burn2_off", "burn 2: engine off", "s", 1.0),
    [O_B3ON] = TL_OUT("burn3_on", "burn 3: engine on", "s", 1.0),
    [O_B3OFF] = TL_OUT("burn3_off", "burn 3: engine off", "s", 1.0),
    [O_MISS_R] = TL_OUT("miss_r", "final miss in position", "m", 1.0),
    [O_MISS_V] = TL_OUT_MS("miss_v", "final miss in velocity"),
    [O_X_K] = TL_OUT("x_k", "x(t_k)", "m", 1.0),
    [O_VX_K] = TL_OUT_MS("vx_k", "dx/dt(t_k)"),
    [O_Y_K] = TL_OUT("y_k", "y(t_k)", "m", 1.0),
    [O_VY_K] = TL_OUT_MS("vy_k", "dy/dt(t_k)"),
    [O_H_K] = TL_OUT_PURE("H_k", "H(t_k)/H0 (0: free end time met)"),
    [O_R_K] = TL_OUT_PURE("R_k", "switching function R(t_k) m0/I_sp"),
    [O_END] = TL_OUT_TEXT("end", "end of the motion"),
    [O_DMDT] = TL_OUT("dmk_dtk", "H(t_k)/λ5(t_k) = dm_k/dt_k: mass a later end saves",
                      "kg/s", 1.0),
    [O_PENALTY] = TL_OUT_PURE("penalty", "penalty Φ"),
    [O_ITER] = TL_OUT_PURE("iterations", "descent sweeps"),
    [O_NFEV] = TL_OUT_PURE("evaluations", "flights computed"),
    [O_L1] = TL_OUT_PURE("lambda1", "λ1(t0)/n (λ5(t0) = I_sp/m0)"),
    [O_L2] = TL_OUT_PURE("lambda2", "λ2(t0)"),
    [O_L3] = TL_OUT_PURE("lambda3", "λ3(t0)/n"),
    [O_L4] = TL_OUT_PURE("lambda4", "λ4(t0)"),
    [O_DV2] = TL_OUT_MS("dv_2imp", "two-impulse Δv in the same time (linearised)"),
    [O_FUEL2] = TL_OUT("fuel_2imp", "fuel of that Δv by Tsiolkovsky", "kg", 1.0),
    [O_PMAX] = TL_OUT_PURE("primer_max",
                           "largest |primer| of that transfer (≤ 1: two impulses optimal)"),
    [O_PERIOD] = TL_OUT("period", "target's orbital period", "s", 1.0),
};

/* The final flight's rows: every output, with the regime of its arc. */
typedef struct sampler {
    tl_rdv_model *arc; /* the arc being flown */
    const rdv_case *c;
    tl_series *s, *b;
    int fail;
} sampler;

static int sample_row(double t, const double *y, int event, void *ctx)
{
    sampler *sm = ctx;
    (void)event;
    const tl_rdv_model *m = sm->arc;
    double u1, u2;
    primer(y, &u1, &u2);
    double md = m->burn ? m->mdot : 0.0;
    double row[NC] = {t, y[TL_RDV_X], y[TL_RDV_VX], y[TL_RDV_Y], y[TL_RDV_VY], y[TL_RDV_M], md,
                      md / m->mdot, atan2(u2, u1),
                      tl_rdv_switching(m, y) * sm->c->y0[TL_RDV_M] / m->isp,
                      tl_rdv_hamiltonian(m, y) / sm->c->h0};
    if (tl_series_append(sm->s, row) != TL_OK)
        sm->fail = 1;
    if (m->burn) {
        double br[3] = {t, y[TL_RDV_X], y[TL_RDV_Y]};
        if (tl_series_append(sm->b, br) != TL_OK)
            sm->fail = 1;
    }
    return sm->fail;
}

static const char *end_text(int how)
{
    switch (how) {
    case END_T: return TL_N_("the planned time T reached");
    case END_X0: return TL_N_("x = 0 reached (5.45)");
    case END_XMIN: return TL_N_("x stopped falling before x = 0 (miss counted)");
    default: return TL_N_("the end was not reached in 3 planned times (miss counted)");
    }
}

static void model_from(const double *si, tl_rdv_model *m)
{
    double rp = TL_R_EARTH + si[P_HP];
    *m = (tl_rdv_model){.mu = TL_MU_EARTH, .p = rp * (1.0 + si[P_E]), .e = si[P_E],
                        .isp = si[P_ISP], .mdot = si[P_MDOT]};
}

static tl_status check(const double *si, tl_error *err)
{
    if (si[P_Y0] <= -si[P_HP] + 100e3)
        return tl_error_set(err, TL_EINVAL,
                            "y0 = %g km: the chaser would start within 100 km of the Earth's "
                            "surface (perigee altitude hp = %g km)",
                            si[P_Y0] / 1e3, si[P_HP] / 1e3);
    double tmax = ((int)si[P_END] == ENDM_FIXED ? 1.0 : 3.0) * si[P_TGUESS];
    if (tl_work_points(tmax, si[P_STEP]) > TL_WORK_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "step = %g s over a motion of up to %g s (from tguess = %g s) gives "
                            "%.3g rows of the trajectory, more than %g: take step at least %.3g s",
                            si[P_STEP], tmax, si[P_TGUESS], tl_work_points(tmax, si[P_STEP]),
                            TL_WORK_MAX_ROWS, tmax / (TL_WORK_MAX_ROWS - 1.0));
    return TL_OK;
}

/* The descent's work, bounded before it (issue 14): up to 4 starts x 8
 * rounds x maxiter sweeps of about 16 integrations each, of tmax/dt RK4
 * steps by the book method, of about RDV_CVODE_STEPS steps by CVODE. */
#define RDV_CVODE_STEPS 2000.0
#define RDV_MAX_SWEEP_STEPS 4e5 /* maxiter x steps of one integration */
static tl_status check_descent_work(const double *si, double tmax, int book, tl_error *err)
{
    double steps = book ? tl_work_points(tmax, si[P_DT]) : RDV_CVODE_STEPS;
    if (book && steps > TL_WORK_MAX_STEPS)
        return tl_error_set(err, TL_EINVAL,
                            "dt = %g s over a motion of up to %g s (from tguess = %g s) gives "
                            "%.3g RK4 steps, more than %g: take dt at least %.3g s",
                            si[P_DT], tmax, si[P_TGUESS], steps, TL_WORK_MAX_STEPS,
                            tmax / (TL_WORK_MAX_STEPS - 1.0));
    if (si[P_MAXIT] * steps > RDV_MAX_SWEEP_STEPS)
        return tl_error_set(err, TL_EINVAL,
                            "maxiter = %g sweeps of %.3g integration steps each (%s) is more "
                            "work than a run may take (maxiter x steps at most %g): take "
                            "maxiter at most %.0f%s",
                            si[P_MAXIT], steps,
                            book ? TL_N_("book method: tguess / dt") : TL_N_("accurate method"),
                            RDV_MAX_SWEEP_STEPS, floor(RDV_MAX_SWEEP_STEPS / steps),
                            book ? TL_N_(", or a longer dt") : "");
    return TL_OK;
}

/* The two-impulse guess: z0 and the restarts (k: scale of the primer). */
/* x = A^-1 b for 4 x 4 by Gauss elimination with pivoting; 0: singular. */
static int solve4(double A[4][4], double b[4], double x[4])
{
    double a[4][5];
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++)
            a[i][j] = A[i][j];
        a[i][4] = b[i];
    }
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int i = c + 1; i < 4; i++)
            if (fabs(a[i][c]) > fabs(a[piv][c]))
                piv = i;
        if (!(fabs(a[piv][c]) > 0))
            return 0;
        for (int j = 0; j < 5; j++) {
            double t = a[c][j];
            a[c][j] = a[piv][j], a[piv][j] = t;
        }
        for (int i = c + 1; i < 4; i++) {
            double q = a[i][c] / a[c][c];
            for (int j = c; j < 5; j++)
                a[i][j] -= q * a[c][j];
        }
    }
    for (int i = 3; i >= 0; i--) {
        double sum = a[i][4];
        for (int j = i + 1; j < 4; j++)
            sum -= a[i][j] * x[j];
        x[i] = sum / a[i][i];
    }
    return 1;
}

/* The two impulses of the linearised motion: dv1 at the state s (x, vx,
 * y, vy) and dv2 on arrival at the origin, with F the transition matrix
 * of the transfer; 0 when F's position-velocity block is singular. */
static int two_impulse_F(double F[4][4], const double s[4], double dv1[2], double dv2[2])
{
    double Prr[2][2], Prv[2][2], Pvr[2][2], Pvv[2][2];
    block(F, 0, 0, Prr), block(F, 0, 1, Prv), block(F, 1, 0, Pvr), block(F, 1, 1, Pvv);
    double r0[2] = {s[0], s[2]}, v0[2] = {s[1], s[3]}, b[2], vp[2];
    for (int i = 0; i < 2; i++)
        b[i] = -(Prr[i][0] * r0[0] + Prr[i][1] * r0[1]);
    if (!solve2(Prv, b, vp))
        return 0;
    for (int i = 0; i < 2; i++) {
        dv1[i] = vp[i] - v0[i];
        dv2[i] = -(Pvr[i][0] * r0[0] + Pvr[i][1] * r0[1] + Pvv[i][0] * vp[0] +
                   Pvv[i][1] * vp[1]);
    }
    return 1;
}

#define NCOAST 24

/* The guess: the cheapest of the two-impulse transfers of the linearised
 * motion that coast from t0 to t1 = j T/NCOAST (j = 0..NCOAST-1), burn,
 * and arrive at T (when the primer of the transfer that burns at t0
 * exceeds 1 later on, waiting first is cheaper); the primer with
 * p(t1) = dv1/|dv1|, p(T) = dv2/|dv2|, scaled by k so that k |p| = 1 where
 * the burns of the Tsiolkovsky durations end: z0 and the restarts. */
static tl_status guess(rdv_case *c, const double *si, double *dv, double *pmax,
                       double z[4][4], tl_error *err)
{
    double Qs[NCOAST][4][4];
    double s0[4] = {si[P_X0], si[P_VX0], si[P_Y0], si[P_VY0]};
    double T = si[P_TGUESS], eta0 = si[P_ETA0];
    double PT[4][4], QT[4][4], P1[4][4], Q1[4][4];
    tl_status st = stm(&c->m, eta0, T, PT, err);
    if (st != TL_OK)
        return st;
    if (!inv_transpose(PT, QT))
        return tl_error_set(err, TL_ESOLVER, "the transition matrix is singular");
    double best = INFINITY, t1 = 0, dv1[2] = {0, 0}, dv2[2] = {0, 0}, Qb[4][4];
    for (int j = 0; j < NCOAST; j++) {
        double t = j * T / NCOAST, F[4][4], s1[4], d1[2], d2[2];
        if (j == 0) {
            memset(P1, 0, sizeof P1);
            for (int i = 0; i < 4; i++)
                P1[i][i] = 1.0;
        } else if ((st = stm(&c->m, eta0, t, P1, err)) != TL_OK)
            return st;
        if (!inv_transpose(P1, Q1)) {
            memset(Qs[j], 0, sizeof Qs[j]);
            continue;
        }
        memcpy(Qs[j], Q1, sizeof Q1);
        /* F = Phi(T, t1) = PT P1^-1 = PT Q1^T; s1 = P1 s0 */
        for (int i = 0; i < 4; i++) {
            s1[i] = 0;
            for (int k = 0; k < 4; k++)
                s1[i] += P1[i][k] * s0[k];
            for (int k = 0; k < 4; k++) {
                F[i][k] = 0;
                for (int l = 0; l < 4; l++)
                    F[i][k] += PT[i][l] * Q1[k][l];
            }
        }
        if (!two_impulse_F(F, s1, d1, d2))
            continue;
        double tot = hypot(d1[0], d1[1]) + hypot(d2[0], d2[1]);
        if (tot < best) {
            best = tot, t1 = t;
            dv1[0] = d1[0], dv1[1] = d1[1], dv2[0] = d2[0], dv2[1] = d2[1];
            memcpy(Qb, Q1, sizeof Qb);
        }
    }
    if (!isfinite(best))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "tguess = %g s: the two-impulse transfer in this time is singular "
                            "(a whole number of revolutions); take another planned time",
                            T);
    double a1 = hypot(dv1[0], dv1[1]), a2 = hypot(dv2[0], dv2[1]);
    *dv = a1 + a2;
    double m0 = si[P_M0], I = si[P_ISP], md = si[P_MDOT];
    double tau1 = m0 / md * (1.0 - exp(-a1 / I));
    double tau2 = (m0 - md * tau1) / md * (1.0 - exp(-a2 / I));
    if (tau1 + tau2 >= 0.8 * T)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "mdot = %g kg/s: the engine is too weak for tguess = %g s: the "
                            "two-impulse Δv = %.3g m/s takes burns of %.4g s, more than 0.8 of "
                            "the planned time",
                            md, T, *dv, tau1 + tau2);
    if (a1 == 0 || a2 == 0)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "the chaser is on a coasting arc to the target in tguess = %g s: "
                            "there is nothing to optimise",
                            T);
    /* The unknowns' map (adjoints_of) from Psi(T) = QT. */
    double A[2][2] = {{QT[1][0], QT[1][2]}, {QT[3][0], QT[3][2]}};
    double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    double sc = fabs(A[0][0]) + fabs(A[0][1]) + fabs(A[1][0]) + fabs(A[1][1]);
    if (!(fabs(det) > 1e-9 * sc * sc))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "tguess = %g s: the primer of the two-impulse transfer cannot be "
                            "fitted; take another planned time",
                            T);
    c->Ai[0][0] = A[1][1] / det, c->Ai[0][1] = -A[0][1] / det;
    c->Ai[1][0] = -A[1][0] / det, c->Ai[1][1] = A[0][0] / det;
    c->B[0][0] = QT[1][1], c->B[0][1] = QT[1][3], c->B[1][0] = QT[3][1], c->B[1][1] = QT[3][3];
    /* lambda(t0): the velocity rows of Psi(t1) and Psi(T) give p1 and pT. */
    double M[4][4], rhs[4] = {dv1[0] / a1, dv1[1] / a1, dv2[0] / a2, dv2[1] / a2}, l0[4];
    for (int j = 0; j < 4; j++) {
        M[0][j] = Qb[1][j], M[1][j] = Qb[3][j];
        M[2][j] = QT[1][j], M[3][j] = QT[3][j];
    }
    if (!solve4(M, rhs, l0))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "tguess = %g s: the primer of the two-impulse transfer cannot be "
                            "fitted; take another planned time",
                            T);
    /* Lawden's test on the grid: the primer of an optimal impulsive
     * transfer never exceeds 1 between its impulses. */
    *pmax = 1.0;
    for (int j = 0; j < NCOAST; j++) {
        double pv[2] = {0, 0};
        for (int k = 0; k < 4; k++)
            pv[0] += Qs[j][1][k] * l0[k], pv[1] += Qs[j][3][k] * l0[k];
        if (j * T / NCOAST >= t1)
            *pmax = fmax(*pmax, hypot(pv[0], pv[1]));
    }
    double zg[4] = {l0[1], l0[3], rhs[2], rhs[3]}, q1, q2;
    double ta = t1 > 0 ? t1 + 0.5 * tau1 : tau1;
    if ((st = primer_at(&c->m, eta0, fmax(ta, 1e-3 * T), l0, &q1, err)) != TL_OK ||
        (st = primer_at(&c->m, eta0, T - fmax(tau2, 1e-3 * T), l0, &q2, err)) != TL_OK)
        return st;
    double k1 = fmax(1.0 / q1, 1.0 + 1e-4), k2 = fmax(1.0 / q2, 1.0 + 1e-4);
    double ks[4] = {0.5 * (k1 + k2), k1, k2, fmax(k1, k2)};
    for (int s = 0; s < 4; s++)
        for (int i = 0; i < 4; i++)
            z[s][i] = ks[s] * zg[i];
    return TL_OK;
}

static void summarise(tl_result *res, const rdv_case *c, const rdv_end *e, const double *z,
                      const tl_cd_out *out)
{
    const double *y = e->y;
    double m0 = c->y0[TL_RDV_M];
    tl_result_set_bool(res, O_CONVERGED, out->converged);
    tl_result_set(res, O_FUEL, m0 - y[TL_RDV_M]);
    tl_result_set(res, O_M_K, y[TL_RDV_M]);
    tl_result_set(res, O_DV, c->m.isp * log(m0 / y[TL_RDV_M]));
    tl_result_set(res, O_T_K, e->t);
    /* Burns from the switching times: on at t0 when burn0, then alternating. */
    double on[MAXSW + 1], off[MAXSW + 1];
    int nb = 0, burning = e->burn0;
    double t_on = 0;
    for (int k = 0; k <= e->nsw; k++) {
        double t = k < e->nsw ? e->tsw[k] : e->t;
        if (burning) {
            on[nb] = t_on, off[nb] = t;
            nb++;
        } else
            t_on = t;
        burning = !burning;
    }
    tl_result_set(res, O_NBURNS, nb);
    for (int k = 0; k < nb && k < 3; k++) {
        tl_result_set(res, O_B1ON + 2 * k, on[k]);
        tl_result_set(res, O_B1OFF + 2 * k, off[k]);
    }
    tl_result_set(res, O_MISS_R, hypot(y[TL_RDV_X], y[TL_RDV_Y]));
    tl_result_set(res, O_MISS_V, hypot(y[TL_RDV_VX], y[TL_RDV_VY]));
    tl_result_set(res, O_X_K, y[TL_RDV_X]);
    tl_result_set(res, O_VX_K, y[TL_RDV_VX]);
    tl_result_set(res, O_Y_K, y[TL_RDV_Y]);
    tl_result_set(res, O_VY_K, y[TL_RDV_VY]);
    tl_result_set(res, O_H_K, e->H / c->h0);
    tl_result_set(res, O_R_K, e->R * m0 / c->m.isp);
    /* The sensitivity of the optimum to the end time: with l5(t_k) = 1,
     * dJ_opt/dt_k = -H(t_k), J = -m_k (the free-time condition asks for 0). */
    tl_result_set(res, O_DMDT, e->H / y[TL_RDV_L5]);
    tl_result_set_text(res, O_END, end_text(e->how));
    tl_result_set(res, O_PENALTY, e->phi);
    tl_result_set(res, O_ITER, (double)out->iterations);
    tl_result_set(res, O_NFEV, (double)out->nfev);
    double l[4];
    adjoints_of(c, z, l);
    tl_result_set(res, O_L1, l[0] / c->nref);
    tl_result_set(res, O_L2, l[1]);
    tl_result_set(res, O_L3, l[2] / c->nref);
    tl_result_set(res, O_L4, l[3]);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    rdv_case c;
    memset(&c, 0, sizeof c);
    model_from(si, &c.m);
    double a = c.m.p / (1.0 - c.m.e * c.m.e);
    c.nref = sqrt(c.m.mu / (a * a * a));
    c.y0[TL_RDV_X] = si[P_X0], c.y0[TL_RDV_VX] = si[P_VX0];
    c.y0[TL_RDV_Y] = si[P_Y0], c.y0[TL_RDV_VY] = si[P_VY0];
    c.y0[TL_RDV_M] = si[P_M0];
    c.y0[TL_RDV_ETA] = si[P_ETA0];
    c.endm = (int)si[P_END];
    c.tmax = (c.endm == ENDM_FIXED ? 1.0 : 3.0) * si[P_TGUESS];
    c.wr = si[P_WR], c.wv = si[P_WV], c.wh = si[P_WH];
    c.h0 = si[P_ISP] * si[P_MDOT] / si[P_M0];
    tl_ode_opts_default(&c.oo);
    static const double atol[TL_RDV_N] = {1e-6, 1e-9, 1e-6, 1e-9, 1e-9, 1e-12,
                                          1e-10, 1e-12, 1e-10, 1e-10, 1e-12};
    int book = opts->method == 1;
    tl_error werr;
    if (check_descent_work(si, c.tmax, book, &werr) != TL_OK)
        return tl_result_fail_error(res, &werr);
    c.oo.method = book ? TL_ODE_RK4 : TL_ODE_CVODE;
    c.oo.rtol = 1e-9;
    c.oo.atol_v = atol;
    c.oo.rk4_step = si[P_DT];
    c.oo.out_step = 0;
    res->method = book ? methods[1].label : methods[0].label;
    tl_result_set(res, O_PERIOD, TL_TWO_PI / c.nref);

    tl_error err = {0};
    double dv2 = NAN, pmax = NAN, z0[4][4];
    if (guess(&c, si, &dv2, &pmax, z0, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    tl_result_set(res, O_DV2, dv2);
    tl_result_set(res, O_PMAX, pmax);
    tl_result_set(res, O_FUEL2, si[P_M0] * (1.0 - exp(-dv2 / si[P_ISP])));

    res->history = tl_series_new("history", tl_iterlog_cols, TL_IL_N);
    if (!res->history)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_iterlog log;
    tl_iterlog_init(&log, res->history, opts->progress, opts->progress_ctx, opts->iterate,
                    opts->clock);
    c.log = &log;
    c.oo.progress = tl_iterlog_inner_progress;
    c.oo.progress_ctx = &log;
    double d[4] = {si[P_D], si[P_D], si[P_D], si[P_D]};
    tl_cd_opts co = {.n = 4, .d = d, .eps = 1e-5, .max_iter = (long)si[P_MAXIT],
                     .f_ok = INFINITY};
    co.f_ok = 1e-6;
    tl_cd_out out;
    tl_status st = descend(&c, (const double(*)[4])z0, &co, &log, &out, &err);
    if (st != TL_OK)
        return tl_result_fail_error(res, &err);
    if (tl_iterlog_user_stopped(&log)) {
        res->interrupted = 1;
        res->interrupted_at = log.best_iter;
        res->interrupted_after = log.iter;
    }

    /* The best flight again, with its time history. */
    c.oo.progress = NULL;
    c.oo.out_step = si[P_STEP];
    tl_rdv_model arc;
    sampler sm = {.arc = &arc, .c = &c};
    sm.s = tl_result_new_series(res, &series[SER_TRAJ]);
    sm.b = sm.s ? tl_result_new_series(res, &series[SER_BURNS]) : NULL;
    if (!sm.b)
        return res->status;
    rdv_end e;
    st = fly(&c, out.x, sample_row, &sm, &arc, &e, &err);
    if (sm.fail)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    if (st == TL_EINFEASIBLE)
        return tl_result_fail(res, TL_ESOLVER,
                              "the best flight switches the engine more than %d times", MAXSW);
    if (st != TL_OK)
        return tl_result_fail_error(res, &err);
    summarise(res, &c, &e, out.x, &out);
    double mr = hypot(e.y[TL_RDV_X], e.y[TL_RDV_Y]), mv = hypot(e.y[TL_RDV_VX], e.y[TL_RDV_VY]);
    if (mr > 10.0 || mv > 0.1)
        tl_result_note(res,
                    "target NOT reached: miss %.3g m, %.3g m/s (Φ = %.3g)%s", mr, mv, e.phi,
                    pmax > 1.0 + 1e-6 ? "; the two-impulse guess is not optimal (its primer "
                                        "exceeds 1: a third burn is needed), take a shorter "
                                        "planned time"
                                      : "");
    else
        tl_result_note(res, "rendezvous: miss %.3g m, %.3g m/s, fuel %.4g kg, t_k = %.1f s, %s", mr,
                    mv, c.y0[TL_RDV_M] - e.y[TL_RDV_M], e.t, end_text(e.how));
    tl_series *ds = tl_result_new_series(res, &series[SER_DESCENT]);
    if (!ds)
        return res->status;
    for (size_t r = 0; r < res->history->nrows; r++) {
        double phi = tl_series_get(res->history, r, TL_IL_FUNCTIONAL);
        double row[3] = {tl_series_get(res->history, r, TL_IL_ITER), phi,
                         phi > 0 ? log10(phi) : NAN};
        if (tl_series_append(ds, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

/* ---- figures ------------------------------------------------------------- */

static const tl_figure_def figures[] = {
    {.id = "trajectory",
     .title = "Relative trajectory (the target at the origin)",
     .kind = TL_FIG_LINE,
     .xlabel = "x (behind the target)",
     .ylabel = "y (above the target)",
     .ncurves = 2,
     .curves = {{.series = "trajectory", .x = "x", .y = "y", .label = "trajectory"},
                {.series = "burns", .x = "x", .y = "y", .label = "engine on",
                 .style = TL_CURVE_POINTS}},
     .nmarks = 1,
     .marks = {{.label = "start"}}},
    {.id = "thrust",
     .title = "Thrust program: ṁ/ṁ_max and the thrust angle σ1",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "ṁ/ṁ_max",
     .y2label = "σ1",
     .ncurves = 2,
     .curves = {{.series = "trajectory", .x = "t", .y = "ubar", .label = "ṁ/ṁ_max",
                 .style = TL_CURVE_STEP},
                {.series = "trajectory", .x = "t", .y = "sigma", .label = "σ1 (primer)",
                 .right_axis = 1, .style = TL_CURVE_DASHED}}},
    {.id = "switching",
     .title = "Switching function R and the thrust",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "R m0/I_sp",
     .y2label = "ṁ/ṁ_max",
     .ncurves = 2,
     .curves = {{.series = "trajectory", .x = "t", .y = "R", .label = "R m0/I_sp"},
                {.series = "trajectory", .x = "t", .y = "ubar", .label = "ṁ/ṁ_max",
                 .right_axis = 1, .style = TL_CURVE_STEP}}},
    {.id = "history",
     .title = "Penalty Φ against the descent sweep",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration",
     .ylabel = "lg Φ",
     .ncurves = 1,
     .curves = {{.series = "descent", .x = "iter", .y = "lg_phi", .label = "lg Φ"}}},
};

const tl_problem tl_problem_rendezvous = {
    .id = "rendezvous",
    .chapter = 5,
    .section = "5.7",
    .kind = "task",
    .title = "Minimum-fuel rendezvous with a target on an elliptic orbit",
    .title_ru = "Оптимальная программа сближения",
    .about =
        "The chaser's motion in the target's orbital frame D x y (origin at the target, Dy "
        "along its radius vector, Dx opposite to its motion), (5.79)-(5.83): x1 = x, x2 = ẋ, "
        "x3 = y, x4 = ẏ, x5 = m; ẍ = ε y + ω² x + 2ω ẏ - μ x/r_KA³ + I u3 u1/m, ÿ = μ/r² - "
        "ε x + ω² y - 2ω ẋ - μ (r + y)/r_KA³ + I u3 u2/m, ṁ = -u3, with ω = η̇ = √(μ/p³)(1 + "
        "e cos η)², ε = η̈ = -(2μe/p³)(1 + e cos η)³ sin η of the target's true anomaly η. "
        "Soft rendezvous (5.85): x1..x4 = 0 at a free t_k. The book's (5.86)-(5.91) are "
        "lost; derived from the maximum principle (5.2): minimum fuel is J = -x5(t_k) (G = "
        "-x5, F = 0); H = λ1 x2 + λ2 ẍ + λ3 x4 + λ4 ÿ - λ5 u3; the adjoint system λ̇ = -∂H/∂x: "
        "λ̇1 = -λ2 (ω² + g11) - λ4 (g12 - ε), λ̇2 = -λ1 + 2ω λ4, λ̇3 = -λ2 (ε + g12) - λ4 (ω² "
        "+ g22), λ̇4 = -2ω λ2 - λ3, λ̇5 = I u3 |λ_v|/m², where g = -μ (∂/∂x)(R/|R|³) is the "
        "gravity gradient at the chaser; H is largest over u1² + u2² = 1 for the thrust "
        "along the primer λ_v = (λ2, λ4): u1 = λ2/|λ_v|, u2 = λ4/|λ_v|; H = u3 R + ..., so "
        "the thrust is bang-bang, u3 = ṁ_max when the switching function R = I |λ_v|/m - λ5 "
        "> 0 and 0 when R < 0 (Ṙ = I |λ_v|'/m: the mass terms cancel). Transversality: λ5(t_k) "
        "= 1, and for the free t_k H(t_k) = 0; at x = 0 every term of H but u3 R vanishes, so "
        "u3 R = 0 at t_k: the manoeuvre ends with a burn whose end is the last switch, "
        "R(t_k) = 0 (the book's conclusion). λ enters the control only by its direction "
        "and the sign of R, so it is normalised by λ5(t0) = I/m0 (R(t0) = (I/m0)(|λ_v(t0)| "
        "- 1)). Penalty method (5.5): Φ = w_r x² + w_v ẋ² + w_r y² + w_v ẏ² at t_k (the "
        "terms the end makes zero dropped), minimised over λ1..λ4(t0) by the parabolic "
        "coordinate descent (5.44). The end (parameter end): fixed (default) t_k = T, the "
        "planned time; xmin: where x stops falling (ẋ = 0), t_k free, with w_H (H/H0)² added "
        "for H(t_k) = 0 (H0 = I ṁ_max/m0), as (5.78) of Appendix A; x0: the book's (5.45) x = "
        "0, t_k free, the same H term (x stopping short of 0 ends there with w_r x² counted). "
        "Why the fixed end is the default: a soft rendezvous reaches x = 0 with ẋ = 0, so "
        "the crossing x = 0 that (5.45) takes for the end is a tangency; near it the end "
        "state changes as the square root of the unknowns (the crossing time's derivative "
        "is 1/ẋ), Φ has a kink there and a coordinate-wise descent stalls on it; μ of (5.49) is infinite for the same "
        "reason (φ̇ = ẋ = 0). With t_k free, H(t_k) shows where the free optimum lies: H "
        "= -∂J/∂t_k > 0 means a longer transfer saves fuel (for these data it is a much "
        "longer one, so the H term and the misses pull apart). The descent's coordinates: "
        "λ1..λ4(t0) are first written through the primer p(t0) and p(T) of the linearised "
        "adjoint system, then through u with z = z_c + L^-T u, J^T J = L L^T, J the misses' "
        "derivatives by finite differences at the start of a round: a unit step of any u "
        "changes √Φ by at most 1, so the coordinates do not fight; rounds repeat from the best point "
        "while Φ halves. Initial guess: the two-impulse transfer of the linearised "
        "equations in the time T and its primer, scaled so that the burns last what "
        "Tsiolkovsky gives; the other scalings are restarts; the first burn may wait "
        "(the cheapest of the transfers that coast first). The largest |primer| of that "
        "transfer is shown: above 1 (Lawden) a third burn would be cheaper and the guess "
        "fails. The book's data are lost; "
        "ours: the target's perigee 300 km, e = 0.05, at perigee; the chaser 5 km behind, "
        "0.5 km below, at rest in the frame; m0 = 1000 kg, I = 3000 m/s, ṁ_max = 0.1 kg/s "
        "(300 N), T = 800 s. The two-impulse Δv in the same time and its Tsiolkovsky fuel "
        "are shown for comparison. "
        "Task 5.5 (minimum time, controls ṁ and the thrust angle), formulated: J = t_k (F = 1), "
        "H = λ·f - 1, the same adjoint system and the thrust along the primer; the mass is "
        "free at t_k, λ5(t_k) = 0, so λ5 < 0 before it (λ̇5 ≥ 0) and R > 0: full thrust "
        "throughout; the same penalty with the free-time term H(t_k) = 0.",
    .params = params,
    .nparams = NP,
    .check = check,
    .run = run,
    .methods = methods,
    .nmethods = 2,
    .outputs = outputs,
    .noutputs = O_NO,
    .series = series,
    .nseries = NSER,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
};
