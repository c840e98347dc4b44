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
 * g sin theta_m in the central field (the default, gmodel = 1), so stage 1
 * and stage 2 are one model and V is continuous in meaning at separation.
 * In the flat-parallel field of section 1.3 (gmodel = 2: g = g0 along -y of the
 * launch frame) that component is exactly the printed g sin theta.
 *
 * Extensions (defaults give the book's lab): rbar, the engine altitude
 * coefficient of (1.16) (P = P_vac (1 - rbar p/p0), p/p0 = rho/rho0 in the
 * isothermal exponential atmosphere; n01 is then the vacuum thrust-to-weight
 * ratio n0 of (1.74)); gmodel 0 (no gravity) for the checks of section 1.6.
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
#include <string.h>

#include "atmosphere.h"
#include "constants.h"
#include "gravity.h"
#include "nlsolve.h"
#include "ode.h"
#include "problem.h"

enum {
    P_N01, P_M01, P_ISP1, P_MUK1, P_LAMBDA, P_N02, P_ISP2, P_H, P_S,
    P_CX, P_THK1, P_T1, P_RBAR, P_GMODEL,
    P_DTHETA, P_RATE2, P_TARGET, P_STEP, P_DT, NP
};

static const tl_param_def params[NP] = {
    [P_N01] = {"n01", "stage 1 initial thrust-to-weight ratio P01/(g0 m01)", "n01", "", 1.0,
               1.6, 0, 10, TL_P_MIN_OPEN | TL_P_KEY, "n01"},
    [P_M01] = {"m01", "stage 1 initial mass", "m01", "t", 1e3, 100, 0, 1e5,
               TL_P_MIN_OPEN | TL_P_KEY, "m01_t"},
    [P_ISP1] = {"isp1", "stage 1 specific impulse", "I_уд1", "m/s", 1.0, 3500, 0, 5e5,
                TL_P_MIN_OPEN | TL_P_KEY, "isp1_m_s"},
    [P_MUK1] = {"muk1", "stage 1 relative final mass m_k1/m01", "μ_k1", "", 1.0, 0.3, 0, 1,
                TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, "muk1"},
    [P_LAMBDA] = {"lambda", "stage 2 relative initial mass m02/m01", "λ", "", 1.0, 0.22, 0, 1,
                  TL_P_MIN_OPEN | TL_P_MAX_OPEN | TL_P_KEY, "lambda"},
    [P_N02] = {"n02", "stage 2 initial thrust-to-weight ratio P02/(g0 m02)", "n02", "", 1.0,
               0.9, 0, 10, TL_P_MIN_OPEN | TL_P_KEY, "n02"},
    [P_ISP2] = {"isp2", "stage 2 specific impulse", "I_уд2", "m/s", 1.0, 3500, 0, 5e5,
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
    [P_GMODEL] = {"gmodel", "gravity: 1 central (1.54), 2 flat g0 (1.3), 0 off", "g", "", 1.0,
                  1, 0, 2, TL_P_INTEGER, NULL},
    [P_DTHETA] = {"dtheta", "stage 2 pitch increment (1.66); targeting starts here", "Δϑ",
                  "rad", 1.0, 0.1, -3.2, 3.2, 0, NULL},
    [P_RATE2] = {"rate2", "stage 2 pitch rate (1.66); targeting starts here", "ϑ̇2", "rad/s",
                 1.0, 0.002, -0.05, 0.05, 0, NULL},
    [P_TARGET] = {"target", "1: solve for Δϑ and ϑ̇2 (h = h*, θ_m = 0); 0: as entered", "→",
                  "", 1.0, 1, 0, 1, TL_P_INTEGER, NULL},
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
    {"resid", "ideal - losses - gained", "m/s", 1.0},
};
enum { L_STAGE, L_IDEAL, L_GRAV, L_DRAG, L_PRESS, L_STEER, L_SUM, L_DV, L_RESID, LNC };

static const tl_column hist_cols[] = {
    {"iter", "iteration", "", 1.0},
    {"dtheta", "Δϑ", "rad", 1.0},
    {"rate2", "ϑ̇2", "rad/s", 1.0},
    {"dh", "h - h*", "km", 1e3},
    {"theta_m", "θ_m at V = V*", "deg", TL_DEG2RAD},
    {"fnorm", "scaled miss (1 = 10 m or 0.001°)", "", 1.0},
};
enum { H_ITER, H_DTHETA, H_RATE2, H_DH, H_THM, H_FNORM, HNC };

/* ---- the vehicle ---------------------------------------------------- */

/* Targeting tolerances (issue 5: 10 m, 0.001 deg); the lab's own for the
 * verdict are TL_LAB1_TOL_H, TL_LAB1_TOL_THM (L769: 5 km, 5 deg). */
#define TOL_H 10.0
#define TOL_THM (0.001 * TL_DEG2RAD)
/* The solver aims at 1/100 of the tolerances. */
#define FNORM_TOL 0.01
/* Stage 2 may burn down to this fraction of m02 (a guard: the table gives
 * no stage-2 structural mass). */
#define M2_MIN_FRACTION 0.01

typedef struct design {
    double m01, n01, isp1, muk1, lambda, n02, isp2, h_star, S, cx, thk1, t1, rbar;
    int gmodel;
    double P1, mdot1, tk1, mk1;   /* stage 1: vacuum thrust, flow, burn time */
    double m02, P2, mdot2, t2max; /* stage 2 and the longest stage-2 burn */
    double V_star;                /* (1.59) */
} design;

/* Stage-1 design values: P1 = n01 g0 m01, m1' = P1/I1,
 * t_k1 = (m01 - m_k1)/m1' = I1 (1 - mu_k1)/(n01 g0) (L820-L830); stage 2:
 * m02 = lambda m01, P2 = n02 g0 m02, m2' = P2/I2 (L861-L869); V* (1.59). */
static void design_from_params(const double *si, design *d)
{
    d->n01 = si[P_N01];
    d->m01 = si[P_M01];
    d->isp1 = si[P_ISP1];
    d->muk1 = si[P_MUK1];
    d->lambda = si[P_LAMBDA];
    d->n02 = si[P_N02];
    d->isp2 = si[P_ISP2];
    d->h_star = si[P_H];
    d->S = si[P_S];
    d->cx = si[P_CX];
    d->thk1 = si[P_THK1];
    d->t1 = si[P_T1];
    d->rbar = si[P_RBAR];
    d->gmodel = (int)si[P_GMODEL];
    d->P1 = d->n01 * TL_G0 * d->m01;
    d->mdot1 = d->P1 / d->isp1;
    d->tk1 = d->isp1 * (1.0 - d->muk1) / (d->n01 * TL_G0);
    d->mk1 = d->muk1 * d->m01;
    d->m02 = d->lambda * d->m01;
    d->P2 = d->n02 * TL_G0 * d->m02;
    d->mdot2 = d->P2 / d->isp2;
    d->t2max = (1.0 - M2_MIN_FRACTION) * d->m02 / d->mdot2;
    d->V_star = sqrt(TL_MU_EARTH / (TL_R_EARTH + d->h_star));
}

/* (1.62) stage-1 pitch program: pi/2 up to t1, then
 * (pi/2 - vartheta_k1) (t_k1 - t)^2/(t_k1 - t1)^2 + vartheta_k1. */
static double pitch1(const design *d, double t)
{
    if (t <= d->t1)
        return 0.5 * TL_PI;
    double u = (d->tk1 - t) / (d->tk1 - d->t1);
    return (0.5 * TL_PI - d->thk1) * u * u + d->thk1;
}

/* (1.66) stage-2 pitch program. */
static double pitch2(const design *d, double dtheta, double rate2, double t)
{
    return d->thk1 + dtheta - rate2 * (t - d->tk1);
}

/* Everything at one point of the trajectory (SI). */
typedef struct point {
    int stage;
    double t, m, pitch, theta, theta_m, alpha, V, Vdot, Vx, Vy;
    double x, y, h, L, beta, g, gx, gy, rho, q, X, P, pbar;
    double dgrav, ddrag, dpress, dsteer; /* loss integrands */
} point;

/* (1.53) r and h, (1.55) beta, (1.48) L = R beta, gravity: (1.54) towards
 * the Earth's centre (gmodel 1), g0 along -y (gmodel 2), or none. */
static void geometry(const design *d, point *p)
{
    double r = hypot(TL_R_EARTH + p->y, p->x);
    p->h = r - TL_R_EARTH;
    p->beta = atan2(p->x, TL_R_EARTH + p->y);
    p->L = TL_R_EARTH * p->beta;
    switch (d->gmodel) {
    case 1:
        p->g = tl_grav_height(p->h);
        p->gx = -p->g * sin(p->beta); /* (1.58) */
        p->gy = -p->g * cos(p->beta);
        break;
    case 2:
        p->g = TL_G0;
        p->gx = 0.0;
        p->gy = -TL_G0;
        break;
    default:
        p->g = p->gx = p->gy = 0.0;
    }
}

/* Velocity angles (1.47), (1.67) and the gravity-loss integrand of (1.73):
 * minus the gravity component along the velocity, g sin theta_m in the
 * central field. */
static void angles(point *p)
{
    p->theta_m = p->theta + p->beta;
    p->alpha = p->pitch - p->theta;
    p->dgrav = -(p->gx * cos(p->theta) + p->gy * sin(p->theta));
}

/* Stage-1 state: V, x, y and the loss integrals (1.73), (1.74), (1.72). */
enum { S1_V, S1_X, S1_Y, S1_JG, S1_JX, S1_JP, S1_N };
/* Stage-2 state: V_x, V_y, x, y and the loss integrals (1.73), (1.71). */
enum { S2_VX, S2_VY, S2_X, S2_Y, S2_JG, S2_JA, S2_N };

/* (1.63) with (1.64), (1.16), (1.48), (1.53)-(1.55), (1.62). */
static void eval1(const design *d, double t, const double *y, point *p)
{
    p->stage = 1;
    p->t = t;
    p->m = d->m01 - d->mdot1 * t;   /* (1.52) */
    p->pitch = pitch1(d, t);        /* (1.62) */
    p->theta = p->pitch;            /* alpha = 0 (L832) */
    p->V = y[S1_V];
    p->x = y[S1_X];
    p->y = y[S1_Y];
    geometry(d, p);
    angles(p);
    p->Vx = p->V * cos(p->theta);
    p->Vy = p->V * sin(p->theta);
    p->rho = tl_atm_density(p->h);                       /* (1.64) */
    p->q = tl_dynamic_pressure(p->rho, p->V);            /* (1.26) */
    p->X = d->cx * p->q * d->S;
    p->pbar = p->rho / TL_RHO0;                          /* p/p0, isothermal */
    p->P = d->P1 * (1.0 - d->rbar * p->pbar);            /* (1.16) */
    p->ddrag = p->X / p->m;                              /* (1.74) */
    p->dpress = d->P1 * d->rbar * p->pbar / p->m;        /* (1.72), alpha = 0 */
    p->dsteer = 0.0;                                     /* (1.71), alpha = 0 */
    p->Vdot = (p->P - p->X) / p->m - p->dgrav;           /* (1.63) */
}

typedef struct stage2_ctl {
    const design *d;
    double dtheta, rate2;
} stage2_ctl;

/* (1.58) with (1.66), (1.67), (1.53)-(1.55). */
static void eval2(const stage2_ctl *c, double t, const double *y, point *p)
{
    const design *d = c->d;
    p->stage = 2;
    p->t = t;
    p->m = d->m02 - d->mdot2 * (t - d->tk1);
    p->pitch = pitch2(d, c->dtheta, c->rate2, t);
    p->Vx = y[S2_VX];
    p->Vy = y[S2_VY];
    p->x = y[S2_X];
    p->y = y[S2_Y];
    p->V = hypot(p->Vx, p->Vy);
    p->theta = atan2(p->Vy, p->Vx); /* (1.67) */
    geometry(d, p);
    angles(p);
    p->rho = p->q = p->X = p->pbar = 0.0;
    p->P = d->P2;
    p->ddrag = p->dpress = 0.0;
    p->dsteer = d->P2 / p->m * (1.0 - cos(p->alpha)); /* (1.71) */
    p->Vdot = d->P2 / p->m * cos(p->alpha) - p->dgrav;
}

static int rhs1(double t, const double *y, double *yd, void *user)
{
    point p;
    eval1(user, t, y, &p);
    yd[S1_V] = p.Vdot;
    yd[S1_X] = p.V * cos(p.theta);
    yd[S1_Y] = p.V * sin(p.theta);
    yd[S1_JG] = p.dgrav;
    yd[S1_JX] = p.ddrag;
    yd[S1_JP] = p.dpress;
    return 0;
}

static int rhs2(double t, const double *y, double *yd, void *user)
{
    const stage2_ctl *c = user;
    point p;
    eval2(c, t, y, &p);
    double a = c->d->P2 / p.m;
    yd[S2_VX] = a * cos(p.pitch) + p.gx; /* (1.58) */
    yd[S2_VY] = a * sin(p.pitch) + p.gy;
    yd[S2_X] = p.Vx;
    yd[S2_Y] = p.Vy;
    yd[S2_JG] = p.dgrav;
    yd[S2_JA] = p.dsteer;
    return 0;
}

/* Stage-2 events: V reaches V* (1.59); the vehicle falls to h = 0. */
static double ev_vstar(double t, const double *y, void *user)
{
    const stage2_ctl *c = user;
    (void)t;
    return hypot(y[S2_VX], y[S2_VY]) - c->d->V_star;
}

static double ev_ground(double t, const double *y, void *user)
{
    (void)t;
    (void)user;
    return hypot(TL_R_EARTH + y[S2_Y], y[S2_X]) - TL_R_EARTH;
}

static const tl_event stage2_events[] = {
    {"V reaches V* (1.59)", ev_vstar, +1, 1},
    {"the vehicle falls to h = 0", ev_ground, -1, 1},
};
enum { EV_VSTAR, EV_GROUND };

/* ---- runs ----------------------------------------------------------- */

typedef struct sampler {
    tl_series *s;
    const design *d;
    const stage2_ctl *c; /* NULL on stage 1 */
    double base[5];      /* stage-1 totals: ideal, grav, drag, press, steer */
    tl_status st;
} sampler;

static void point_row(const point *p, const double *y, const sampler *sm, double *row)
{
    const design *d = sm->d;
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
        row[C_IDEAL] = d->isp1 * log(d->m01 / p->m); /* (1.70) */
        row[C_JG] = y[S1_JG];
        row[C_JX] = y[S1_JX];
        row[C_JP] = y[S1_JP];
        row[C_JA] = 0.0;
    } else {
        row[C_IDEAL] = sm->base[0] + d->isp2 * log(d->m02 / p->m); /* (1.70) */
        row[C_JG] = sm->base[1] + y[S2_JG];
        row[C_JX] = sm->base[2];
        row[C_JP] = sm->base[3];
        row[C_JA] = sm->base[4] + y[S2_JA];
    }
}

static int sample(double t, const double *y, int event, void *ctx)
{
    sampler *sm = ctx;
    point p;
    double row[NC];
    (void)event;
    if (sm->c)
        eval2(sm->c, t, y, &p);
    else
        eval1(sm->d, t, y, &p);
    /* the end of one segment is the start of the next: one row */
    tl_series *s = sm->s;
    if (s->nrows > 0 && tl_series_get(s, s->nrows - 1, C_T) == t &&
        tl_series_get(s, s->nrows - 1, C_STAGE) == p.stage)
        return 0;
    point_row(&p, y, sm, row);
    if (tl_series_append(s, row) != TL_OK) {
        sm->st = TL_ENOMEM;
        return 1;
    }
    return 0;
}

typedef struct integ {
    tl_method method;
    double rk4_step;
} integ;

static void ode_opts(const integ *in, double out_step, const double *atol, tl_ode_opts *o)
{
    tl_ode_opts_default(o);
    o->method = in->method == TL_METHOD_BOOK ? TL_ODE_RK4 : TL_ODE_CVODE;
    o->rk4_step = in->rk4_step;
    o->rtol = 1e-10;
    o->atol_v = atol;
    o->out_step = out_step;
}

typedef struct stage1_end {
    double y[S1_N];
} stage1_end;

/* Stage 1 on [0, t1] (vertical) and [t1, t_k1]: the program (1.62) has a
 * kink at t1, so the integration restarts there. */
static tl_status run_stage1(const design *d, const integ *in, double out_step, sampler *sm,
                            stage1_end *end, tl_error *err)
{
    static const double atol[S1_N] = {1e-8, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8};
    double y[S1_N] = {0};
    double cuts[3] = {0.0, fmin(d->t1, d->tk1), d->tk1};
    tl_ode_opts o;
    ode_opts(in, out_step, atol, &o);
    for (int k = 0; k < 2; k++) {
        if (!(cuts[k + 1] > cuts[k]))
            continue;
        tl_ode_problem pr = {.n = S1_N, .t0 = cuts[k], .tmax = cuts[k + 1], .y0 = y,
                             .rhs = rhs1, .user = (void *)d,
                             .sample = sm ? sample : NULL, .sample_ctx = sm};
        tl_ode_report rep;
        tl_status st = tl_ode_solve(&pr, &o, &rep, err);
        if (sm && sm->st != TL_OK)
            return tl_error_set(err, sm->st, "out of memory");
        if (st != TL_OK)
            return st;
        memcpy(y, rep.y_end, sizeof y);
    }
    memcpy(end->y, y, sizeof y);
    return TL_OK;
}

typedef enum end_kind { END_VSTAR, END_GROUND, END_MASS } end_kind;

typedef struct stage2_end {
    end_kind kind;
    double t;
    double y[S2_N];
    point p;
} stage2_end;

static void stage2_start(const design *d, const stage1_end *e1, double y0[S2_N])
{
    point p;
    eval1(d, d->tk1, e1->y, &p);
    y0[S2_VX] = p.V * cos(p.theta); /* L871 */
    y0[S2_VY] = p.V * sin(p.theta);
    y0[S2_X] = e1->y[S1_X];
    y0[S2_Y] = e1->y[S1_Y];
    y0[S2_JG] = 0.0;
    y0[S2_JA] = 0.0;
}

static tl_status run_stage2(const design *d, const stage1_end *e1, double dtheta, double rate2,
                            const integ *in, double out_step, sampler *sm, stage2_end *end,
                            tl_error *err)
{
    static const double atol[S2_N] = {1e-8, 1e-8, 1e-6, 1e-6, 1e-8, 1e-8};
    stage2_ctl c = {d, dtheta, rate2};
    double y0[S2_N];
    stage2_start(d, e1, y0);
    tl_ode_opts o;
    ode_opts(in, out_step, atol, &o);
    if (sm)
        sm->c = &c;
    tl_ode_problem pr = {.n = S2_N, .t0 = d->tk1, .tmax = d->tk1 + d->t2max, .y0 = y0,
                         .rhs = rhs2, .user = &c, .events = stage2_events,
                         .nevents = sizeof stage2_events / sizeof stage2_events[0],
                         .sample = sm ? sample : NULL, .sample_ctx = sm};
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&pr, &o, &rep, err);
    if (sm) {
        sm->c = NULL;
        if (sm->st != TL_OK)
            return tl_error_set(err, sm->st, "out of memory");
    }
    if (st != TL_OK)
        return st;
    end->kind = rep.stop_event == EV_VSTAR ? END_VSTAR
                : rep.stop_event == EV_GROUND ? END_GROUND : END_MASS;
    end->t = rep.t_end;
    memcpy(end->y, rep.y_end, sizeof end->y);
    eval2(&c, rep.t_end, rep.y_end, &end->p);
    return TL_OK;
}

/* ---- targeting ---------------------------------------------------------- */

/* F = (h - h*, theta_m) at V = V*, scaled so that 1 is the tolerance. */
static const double fscale[2] = {1.0 / TOL_H, 1.0 / TOL_THM};
static const double xscale[2] = {10.0, 500.0};

typedef struct target_ctx {
    const design *d;
    const stage1_end *e1;
    const integ *in;
    const tl_run_opts *opts;
    tl_series *hist;
    long iter, nfev;
    int fatal;
    tl_error err;
    int ncache;                 /* the last evaluations, for the iterate */
    double cache_x[8][2], cache_F[8][2];
} target_ctx;

/* The targeting searches pitch programs whose stage-2 start points
 * forward (|vartheta_k1 + dvartheta| <= 90 deg) with |vartheta2'| <= 0.05
 * rad/s; outside, F is undefined for the solvers. */
#define RATE2_MAX 0.05

static int in_domain(const design *d, const double *x)
{
    return fabs(d->thk1 + x[0]) <= 0.5 * TL_PI && fabs(x[1]) <= RATE2_MAX;
}

static void clamp_to_domain(const design *d, double *x)
{
    double lo = -0.5 * TL_PI - d->thk1, hi = 0.5 * TL_PI - d->thk1;
    x[0] = fmin(hi, fmax(lo, x[0]));
    x[1] = fmin(RATE2_MAX, fmax(-RATE2_MAX, x[1]));
}

/* Distance (in the scaled x) of x from the edge of the domain. */
static double domain_margin(const design *d, const double *x)
{
    double a = (0.5 * TL_PI - fabs(d->thk1 + x[0])) * xscale[0];
    double b = (RATE2_MAX - fabs(x[1])) * xscale[1];
    return fmin(a, b);
}

static int target_fn(const double *x, double *F, void *user)
{
    target_ctx *tc = user;
    stage2_end e;
    if (!in_domain(tc->d, x))
        return 1;
    tc->nfev++;
    if (run_stage2(tc->d, tc->e1, x[0], x[1], tc->in, 0.0, NULL, &e, &tc->err) != TL_OK) {
        tc->fatal = 1;
        return -1;
    }
    if (e.kind != END_VSTAR)
        return 1; /* F undefined: V* is not reached */
    F[0] = e.p.h - tc->d->h_star;
    F[1] = e.p.theta_m;
    int k = (int)(tc->ncache++ % 8);
    tc->cache_x[k][0] = x[0], tc->cache_x[k][1] = x[1];
    tc->cache_F[k][0] = F[0], tc->cache_F[k][1] = F[1];
    return 0;
}

static double fnorm_of(const double F[2])
{
    return fmax(fabs(F[0] * fscale[0]), fabs(F[1] * fscale[1]));
}

static int history_add(target_ctx *tc, const double x[2], const double F[2])
{
    double row[HNC] = {(double)tc->iter, x[0], x[1], F[0], F[1], fnorm_of(F)};
    tc->iter++;
    if (tc->hist && tl_series_append(tc->hist, row) != TL_OK)
        return 1;
    if (tc->opts->progress &&
        tc->opts->progress(tc->opts->progress_ctx, -1.0, tc->iter, fnorm_of(F)))
        return 1;
    return 0;
}

/* nlsolve's callback after each accepted iterate: F there is the last
 * defined evaluation at that x. */
static int newton_iter(void *ctx, long iteration, double fnorm, const double *x)
{
    target_ctx *tc = ctx;
    double F[2];
    (void)iteration;
    (void)fnorm;
    for (int k = 0; k < 8 && k < tc->ncache; k++)
        if (x[0] == tc->cache_x[k][0] && x[1] == tc->cache_x[k][1]) {
            F[0] = tc->cache_F[k][0];
            F[1] = tc->cache_F[k][1];
            return history_add(tc, x, F);
        }
    if (target_fn(x, F, tc) != 0)
        return tc->fatal;
    return history_add(tc, x, F);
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

static double phi_of(const double F[2])
{
    double a = F[0] * fscale[0], b = F[1] * fscale[1];
    return a * a + b * b;
}

/* Forward-difference Jacobian of the scaled F at x (backward where the
 * forward point is undefined). 0 if neither is defined. */
static int lm_jacobian(target_ctx *tc, const double x[2], const double F[2], double J[2][2])
{
    for (int j = 0; j < 2; j++) {
        double xp[2] = {x[0], x[1]}, Fp[2], hstep = 1e-6 / xscale[j];
        xp[j] += hstep;
        if (target_fn(xp, Fp, tc) != 0) {
            xp[j] = x[j] - hstep;
            hstep = -hstep;
            if (target_fn(xp, Fp, tc) != 0)
                return 0;
        }
        J[0][j] = (Fp[0] - F[0]) * fscale[0] / hstep;
        J[1][j] = (Fp[1] - F[1]) * fscale[1] / hstep;
    }
    return 1;
}

/* Levenberg-Marquardt on phi = |scaled F|^2 from x, kept in the domain:
 * where x sits on the edge of the pitch increment and the step points out,
 * only the pitch rate moves (an active set). On return x is the best point
 * found and F its miss; returns 1 if F is defined there. */
static int lm_minimise(target_ctx *tc, double x[2], double F[2], int max_iter)
{
    double mu = 1e-3, lo = -0.5 * TL_PI - tc->d->thk1, hi = 0.5 * TL_PI - tc->d->thk1;
    if (target_fn(x, F, tc) != 0)
        return 0;
    for (int it = 0; it < max_iter && fnorm_of(F) > FNORM_TOL && !tc->fatal; it++) {
        double J[2][2];
        if (!lm_jacobian(tc, x, F, J))
            return 1;
        double f[2] = {F[0] * fscale[0], F[1] * fscale[1]};
        double g[2] = {J[0][0] * f[0] + J[1][0] * f[1], J[0][1] * f[0] + J[1][1] * f[1]};
        double A00 = J[0][0] * J[0][0] + J[1][0] * J[1][0];
        double A01 = J[0][0] * J[0][1] + J[1][0] * J[1][1];
        double A11 = J[0][1] * J[0][1] + J[1][1] * J[1][1];
        double phi = phi_of(F);
        int improved = 0;
        while (!improved && mu < 1e12 && !tc->fatal) {
            double a = A00 * (1 + mu), c = A11 * (1 + mu), det = a * c - A01 * A01;
            double dx0 = -(c * g[0] - A01 * g[1]) / det, dx1 = -(a * g[1] - A01 * g[0]) / det;
            if ((x[0] <= lo && dx0 < 0) || (x[0] >= hi && dx0 > 0)) {
                dx0 = 0.0;
                dx1 = -g[1] / c;
            }
            double xt[2] = {x[0] + dx0, x[1] + dx1}, Ft[2];
            clamp_to_domain(tc->d, xt);
            if (xt[0] == x[0] && xt[1] == x[1])
                break;
            if (target_fn(xt, Ft, tc) == 0 && phi_of(Ft) < phi) {
                x[0] = xt[0], x[1] = xt[1], F[0] = Ft[0], F[1] = Ft[1];
                mu = fmax(mu * 0.1, 1e-9);
                improved = 1;
            } else {
                mu *= 10.0;
            }
        }
        if (!improved)
            break; /* a minimum of the miss (in the domain) */
        if (history_add(tc, x, F))
            return 1;
        if (phi_of(F) > (1.0 - 1e-9) * phi)
            break; /* no more progress */
    }
    return 1;
}

/* F at x from the cache of recent evaluations, or evaluated. */
static int miss_at(target_ctx *tc, const double x[2], double F[2])
{
    for (int k = 0; k < 8 && k < tc->ncache; k++)
        if (x[0] == tc->cache_x[k][0] && x[1] == tc->cache_x[k][1]) {
            F[0] = tc->cache_F[k][0];
            F[1] = tc->cache_F[k][1];
            return 0;
        }
    return target_fn(x, F, tc);
}

/* Keeps x as the best point so far if its miss is the smallest. */
static void keep_best(target_out *out, const double x[2], const double F[2])
{
    if (!out->have_F || phi_of(F) < phi_of(out->F)) {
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
    double gx[ND * NR + 1][2], gn[ND * NR + 1];
    int ng = 0;
    for (size_t i = 0; i < ND; i++)
        for (size_t j = 0; j < NR && !tc->fatal; j++) {
            double x[2] = {dth[i], rt[j]}, F[2];
            if (target_fn(x, F, tc) != 0)
                continue;
            gx[ng][0] = x[0], gx[ng][1] = x[1], gn[ng++] = phi_of(F);
        }
    if (out->have_F)
        gx[ng][0] = out->x[0], gx[ng][1] = out->x[1], gn[ng++] = phi_of(out->F);
    for (int k = 0; k < NBEST && k < ng && !tc->fatal; k++) {
        int b = k; /* selection: the k-th best grid point */
        for (int i = k + 1; i < ng; i++)
            if (gn[i] < gn[b])
                b = i;
        double tx0 = gx[k][0], tx1 = gx[k][1], tn = gn[k];
        gx[k][0] = gx[b][0], gx[k][1] = gx[b][1], gn[k] = gn[b];
        gx[b][0] = tx0, gx[b][1] = tx1, gn[b] = tn;
        double x[2] = {gx[k][0], gx[k][1]}, F[2];
        if (!lm_minimise(tc, x, F, 60))
            continue;
        keep_best(out, x, F);
        if (fnorm_of(out->F) <= FNORM_TOL)
            break;
    }
}

/* Newton (KINSOL, or nlsolve's own damped Newton for the book method) from
 * x0. Returns 1 on convergence, 0 if not, -1 on a solver failure or a
 * cancel (tc->err set). */
static int newton_from(target_ctx *tc, const double x0[2], target_out *out)
{
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    o.method = tc->in->method == TL_METHOD_BOOK ? TL_NL_NEWTON : TL_NL_KINSOL;
    o.fnormtol = FNORM_TOL;
    o.scsteptol = 1e-13;
    o.max_iter = 50;
    o.relfunc = 1e-10;
    o.xscale = xscale;
    o.fscale = fscale;
    o.iter = newton_iter;
    o.iter_ctx = tc;
    tl_nl_problem pr = {.n = 2, .f = target_fn, .user = tc};
    tl_nl_report rep;
    tl_error err;
    double x[2] = {x0[0], x0[1]}, F[2];
    tl_status st = tl_nl_solve(&pr, x, &o, &rep, &err);
    if (tc->fatal) {
        tc->err.code = TL_ESOLVER;
        return -1;
    }
    if (st == TL_ECANCEL) {
        tl_error_set(&tc->err, TL_ECANCEL, "targeting cancelled");
        return -1;
    }
    if ((st == TL_OK || st == TL_ENOCONV) && miss_at(tc, x, F) == 0) {
        keep_best(out, x, F);
        return fnorm_of(F) <= FNORM_TOL;
    }
    return 0;
}

/* Targeting: Newton from the entered values; if the vehicle does not reach
 * V* there, Newton again from the first larger pitch increment (steps of
 * 0.1 rad) where it does; then the search of target_search(). */
static tl_status target(target_ctx *tc, const double x0[2], target_out *out)
{
    double F[2];
    out->have_F = 0;
    int r = newton_from(tc, x0, out);
    if (r < 0)
        return tc->err.code;
    if (r > 0) {
        out->kind = TGT_NEWTON;
        return TL_OK;
    }
    if (miss_at(tc, x0, F) != 0 && !tc->fatal) {
        for (double x[2] = {x0[0] + 0.1, x0[1]}; in_domain(tc->d, x); x[0] += 0.1) {
            if (target_fn(x, F, tc) != 0)
                continue;
            if ((r = newton_from(tc, x, out)) < 0)
                return tc->err.code;
            break;
        }
    }
    if (r == 0 && !tc->fatal)
        target_search(tc, out);
    if (tc->fatal)
        return tc->err.code = TL_ESOLVER;
    if (!out->have_F)
        out->kind = TGT_NOVSTAR;
    else if (fnorm_of(out->F) <= FNORM_TOL)
        out->kind = TGT_SEARCH;
    else
        out->kind = domain_margin(tc->d, out->x) < 1e-3 ? TGT_MISS_EDGE : TGT_MISS_LOCAL;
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

static void stage_losses(const design *d, const stage1_end *e1, const stage2_end *e2,
                         losses *l1, losses *l2, losses *lt)
{
    point p1;
    eval1(d, d->tk1, e1->y, &p1);
    *l1 = (losses){d->isp1 * log(1.0 / d->muk1), e1->y[S1_JG], e1->y[S1_JX], e1->y[S1_JP],
                   0.0, p1.V};
    *l2 = (losses){d->isp2 * log(d->m02 / e2->p.m), e2->y[S2_JG], 0.0, 0.0, e2->y[S2_JA],
                   e2->p.V - p1.V};
    *lt = (losses){l1->ideal + l2->ideal, l1->grav + l2->grav, l1->drag, l1->press,
                   l2->steer, l1->dv + l2->dv};
}

static void summarise_losses(tl_result *res, const losses *l1, const losses *l2,
                             const losses *lt)
{
    tl_result_number(res, "ideal1", "stage 1 ideal velocity (1.70)", "m/s", 1.0, l1->ideal);
    tl_result_number(res, "grav1", "stage 1 gravity loss (1.73)", "m/s", 1.0, l1->grav);
    tl_result_number(res, "drag1", "stage 1 drag loss (1.74)", "m/s", 1.0, l1->drag);
    tl_result_number(res, "press1", "stage 1 thrust-altitude loss (1.72)", "m/s", 1.0,
                     l1->press);
    tl_result_number(res, "ideal2", "stage 2 ideal velocity (1.70)", "m/s", 1.0, l2->ideal);
    tl_result_number(res, "grav2", "stage 2 gravity loss (1.73)", "m/s", 1.0, l2->grav);
    tl_result_number(res, "steer2", "stage 2 steering loss (1.71)", "m/s", 1.0, l2->steer);
    tl_result_number(res, "ideal", "ideal velocity, both stages", "m/s", 1.0, lt->ideal);
    tl_result_number(res, "losses", "all losses, both stages", "m/s", 1.0,
                     lt->grav + lt->drag + lt->press + lt->steer);
    tl_result_number(res, "loss_resid", "ideal - losses - V reached (1.69)", "m/s", 1.0,
                     lt->ideal - lt->grav - lt->drag - lt->press - lt->steer - lt->dv);
}

static const char *end_text(end_kind k)
{
    switch (k) {
    case END_VSTAR: return "V = V* (1.59)";
    case END_GROUND: return "the vehicle fell back to h = 0 before V = V*";
    default: return "stage 2 burned down to 1% of m02 before V = V*";
    }
}

static const char *target_text(target_kind k)
{
    switch (k) {
    case TGT_MANUAL: return "manual: Δϑ and ϑ̇2 as entered";
    case TGT_NEWTON: return "converged (Newton)";
    case TGT_SEARCH:
        return "converged (Newton failed from the entered values; found by a search)";
    case TGT_MISS_EDGE:
        return "not reached: the closest approach (least (Δh/10 m)² + (θ_m/0.001°)²) is at "
               "the edge of the programs searched (stage 2 starting straight up, ϑ_k1 + Δϑ = "
               "90°, or |ϑ̇2| = 0.05 rad/s): with the program (1.66) this vehicle cannot reach "
               "h* with θ_m = 0 at V = V*; a steeper stage 1 (a larger ϑ_k1) may";
    case TGT_MISS_LOCAL:
        return "not reached: the closest approach (least (Δh/10 m)² + (θ_m/0.001°)²) is a "
               "local minimum of the miss; no Δϑ, ϑ̇2 with h = h* and θ_m = 0 at V = V* was "
               "found";
    default: return "not reached: no Δϑ, ϑ̇2 tried lets stage 2 reach V = V*";
    }
}

/* The summary, the verdict first (the order the interface shows). */
static void summarise(tl_result *res, const design *d, const stage1_end *e1,
                      const stage2_end *e2, const double x[2], const target_out *tg,
                      const tl_series *s)
{
    double qmax = 0;
    for (size_t r = 0; r < s->nrows; r++)
        qmax = fmax(qmax, tl_series_get(s, r, C_Q));
    point p1;
    eval1(d, d->tk1, e1->y, &p1);
    const point *p2 = &e2->p;
    double dh = p2->h - d->h_star;
    tl_result_bool(res, "hit", "target hit (10 m, 0.001°)",
                   e2->kind == END_VSTAR && fabs(dh) <= TOL_H && fabs(p2->theta_m) <= TOL_THM);
    tl_result_bool(res, "in_lab_tol", "within the lab's tolerances (5 km, 5°)",
                   e2->kind == END_VSTAR && fabs(dh) <= TL_LAB1_TOL_H &&
                       fabs(p2->theta_m) <= TL_LAB1_TOL_THM);
    tl_result_text(res, "targeting", "targeting", target_text(tg->kind));
    tl_result_number(res, "dh", "miss Δh = h - h*", "km", 1e3, dh);
    tl_result_number(res, "theta_m_k2", "miss θ_m(t_k2)", "deg", TL_DEG2RAD, p2->theta_m);
    tl_result_number(res, "dtheta", "stage 2 pitch increment Δϑ", "rad", 1.0, x[0]);
    tl_result_number(res, "rate2", "stage 2 pitch rate ϑ̇2", "rad/s", 1.0, x[1]);
    if (tg->kind != TGT_MANUAL) {
        tl_result_number(res, "iterations", "targeting: iterations (history rows)", "", 1.0,
                         (double)tg->iter);
        tl_result_number(res, "evaluations", "targeting: stage-2 runs", "", 1.0,
                         (double)tg->nfev);
    }
    tl_result_text(res, "end", "end of the powered flight", end_text(e2->kind));
    tl_result_number(res, "V_star", "orbital speed V* (1.59)", "m/s", 1.0, d->V_star);
    tl_result_number(res, "t_k2", "end: time t_k2", "s", 1.0, e2->t);
    tl_result_number(res, "V_k2", "end: speed", "m/s", 1.0, p2->V);
    tl_result_number(res, "h_k2", "end: altitude", "km", 1e3, p2->h);
    tl_result_number(res, "L_k2", "end: range", "km", 1e3, p2->L);
    tl_result_number(res, "m_k2", "end: mass", "t", 1e3, p2->m);
    tl_result_number(res, "muk2", "end: stage 2 relative final mass m_k2/m02", "", 1.0,
                     p2->m / d->m02);
    tl_result_number(res, "Vx_k2", "end: V_x", "m/s", 1.0, p2->Vx);
    tl_result_number(res, "Vy_k2", "end: V_y", "m/s", 1.0, p2->Vy);
    tl_result_number(res, "theta_k2", "end: θ", "deg", TL_DEG2RAD, p2->theta);
    tl_result_number(res, "pitch_k2", "end: pitch ϑ", "deg", TL_DEG2RAD, p2->pitch);
    tl_result_number(res, "V_k1", "stage 1 end: speed", "m/s", 1.0, p1.V);
    tl_result_number(res, "theta_m_k1", "stage 1 end: θ_m", "deg", TL_DEG2RAD, p1.theta_m);
    tl_result_number(res, "h_k1", "stage 1 end: altitude", "km", 1e3, p1.h);
    tl_result_number(res, "L_k1", "stage 1 end: range", "km", 1e3, p1.L);
    tl_result_number(res, "q_max", "stage 1: largest dynamic pressure (sampled)", "kPa", 1e3,
                     qmax);
    tl_result_number(res, "t_k1", "stage 1 burn time t_k1 = I1 (1 - μ_k1)/(n01 g0)", "s", 1.0,
                     d->tk1);
    tl_result_number(res, "P1", "stage 1 thrust P1 = n01 g0 m01", "kN", 1e3, d->P1);
    tl_result_number(res, "mdot1", "stage 1 mass flow P1/I1", "kg/s", 1.0, d->mdot1);
    tl_result_number(res, "m02", "stage 2 initial mass m02 = λ m01", "t", 1e3, d->m02);
    tl_result_number(res, "P2", "stage 2 thrust P2 = n02 g0 m02", "kN", 1e3, d->P2);
    tl_result_number(res, "mdot2", "stage 2 mass flow P2/I2", "kg/s", 1.0, d->mdot2);
}

/* The run's message without changing its status (a long message is cut). */
static void set_message(tl_result *res, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void set_message(tl_result *res, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(res->message, sizeof res->message, fmt, ap);
    va_end(ap);
}

static tl_status check(const double *si, tl_error *err)
{
    design d;
    design_from_params(si, &d);
    if (si[P_LAMBDA] >= si[P_MUK1])
        return tl_error_set(err, TL_EINVAL,
                            "lambda = %g must be less than muk1 = %g: stage 2 (λ m01 = %.6g t) "
                            "would be heavier than the whole vehicle at the end of the stage 1 "
                            "burn (μ_k1 m01 = %.6g t)",
                            si[P_LAMBDA], si[P_MUK1], d.m02 / 1e3, d.mk1 / 1e3);
    double tw = si[P_N01] * (1.0 - si[P_RBAR]);
    if (tw <= 1.0)
        return tl_error_set(err, TL_EINVAL,
                            "n01 = %g: the thrust-to-weight ratio at lift-off n01 (1 - rbar) = "
                            "%g must exceed 1, or the vehicle cannot leave the pad",
                            si[P_N01], tw);
    if (d.t1 >= d.tk1)
        return tl_error_set(err, TL_EINVAL,
                            "t1 = %g s must be shorter than the stage 1 burn t_k1 = "
                            "I1 (1 - μ_k1)/(n01 g0) = %.6g s",
                            d.t1, d.tk1);
    return TL_OK;
}

static tl_status fail_err(tl_result *res, const tl_error *err)
{
    tl_error e = *err;
    if (!e.code)
        e.code = TL_ESOLVER;
    return tl_result_fail_error(res, &e);
}

static tl_status do_target(const design *d, const stage1_end *e1, const integ *in,
                           const double *si, const tl_run_opts *opts, tl_result *res,
                           double x[2], target_out *tg)
{
    tl_series *hist = tl_series_new("targeting", hist_cols, HNC);
    if (!hist)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    res->history = hist;
    target_ctx tc = {.d = d, .e1 = e1, .in = in, .opts = opts, .hist = hist};
    double x0[2] = {si[P_DTHETA], si[P_RATE2]};
    tl_status st = target(&tc, x0, tg);
    if (st != TL_OK)
        return fail_err(res, &tc.err);
    if (tg->have_F) {
        x[0] = tg->x[0];
        x[1] = tg->x[1];
    }
    tg->iter = tc.iter;
    tg->nfev = tc.nfev;
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    design d;
    design_from_params(si, &d);
    integ in = {opts->method, si[P_DT]};
    res->method = opts->method == TL_METHOD_BOOK
                      ? "book: RK4 with a fixed step, targeting by the own damped Newton"
                      : "accurate: CVODE (rtol 1e-10), targeting by KINSOL";
    tl_series *s = tl_series_new("ascent", traj_cols, NC);
    if (tl_result_add_series(res, s) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_series *ls = tl_series_new("losses", loss_cols, LNC);
    if (tl_result_add_series(res, ls) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_error err;
    stage1_end e1;
    sampler sm = {.s = s, .d = &d, .st = TL_OK};
    if (run_stage1(&d, &in, si[P_STEP], &sm, &e1, &err) != TL_OK)
        return fail_err(res, &err);
    point p1;
    eval1(&d, d.tk1, e1.y, &p1);
    if (p1.V >= d.V_star)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "stage 1 ends at V = %.1f m/s, already above V* = %.1f m/s",
                              p1.V, d.V_star);
    double x[2] = {si[P_DTHETA], si[P_RATE2]};
    target_out tg = {.kind = TGT_MANUAL};
    if (si[P_TARGET] != 0 && do_target(&d, &e1, &in, si, opts, res, x, &tg) != TL_OK)
        return res->status;
    sm.base[0] = d.isp1 * log(1.0 / d.muk1);
    sm.base[1] = e1.y[S1_JG];
    sm.base[2] = e1.y[S1_JX];
    sm.base[3] = e1.y[S1_JP];
    sm.base[4] = 0.0;
    stage2_end e2;
    if (run_stage2(&d, &e1, x[0], x[1], &in, si[P_STEP], &sm, &e2, &err) != TL_OK)
        return fail_err(res, &err);
    summarise(res, &d, &e1, &e2, x, &tg, s);
    losses l1, l2, lt;
    stage_losses(&d, &e1, &e2, &l1, &l2, &lt);
    summarise_losses(res, &l1, &l2, &lt);
    if (add_loss_row(ls, 1, &l1) != TL_OK || add_loss_row(ls, 2, &l2) != TL_OK ||
        add_loss_row(ls, 3, &lt) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    double dh = e2.p.h - d.h_star, thm = e2.p.theta_m * TL_RAD2DEG;
    int missed = tg.kind == TGT_MISS_EDGE || tg.kind == TGT_MISS_LOCAL ||
                 tg.kind == TGT_NOVSTAR;
    if (missed || e2.kind != END_VSTAR)
        set_message(res, "%s; end: %s; Δh = %.3f km, θ_m = %.4f° at Δϑ = %.6f rad, ϑ̇2 = %.7f rad/s",
                 missed ? "target NOT reached (closest approach; see 'targeting')"
                        : target_text(tg.kind),
                 end_text(e2.kind), dh / 1e3, thm, x[0], x[1]);
    else
        set_message(res, "%s: Δh = %.3g m, θ_m = %.3g° at Δϑ = %.6f rad, ϑ̇2 = %.7f rad/s",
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
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
};
