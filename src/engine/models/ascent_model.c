/* trajlab: the two-stage launch vehicle of LAB 1 (see ascent_model.h).
 *
 * The expressions are those the ascent lab has always used, in the same
 * order, so that moving them here changed none of its numbers. */
#include "models/ascent_model.h"

#include <math.h>
#include <string.h>

#include "atmosphere.h"
#include "constants.h"
#include "gravity.h"

void tl_asc_vehicle_init(tl_asc_vehicle *v, const tl_asc_design *in)
{
    const tl_asc_design *d = in;
    v->in = *in;
    v->P1 = d->n01 * TL_G0 * d->m01;
    v->mdot1 = v->P1 / d->isp1;
    v->tk1 = d->isp1 * (1.0 - d->muk1) / (d->n01 * TL_G0);
    v->mk1 = d->muk1 * d->m01;
    v->m02 = d->lambda * d->m01;
    v->P2 = d->n02 * TL_G0 * v->m02;
    v->mdot2 = v->P2 / d->isp2;
    v->t2max = (1.0 - TL_ASC_M2_MIN_FRACTION) * v->m02 / v->mdot2;
    v->V_star = sqrt(TL_MU_EARTH / (TL_R_EARTH + d->h_star)); /* (1.59) */
}

/* The ideal velocity (1.70) of both stages, stage 2 burnt down to
 * TL_ASC_M2_MIN_FRACTION, plus the escape speed sqrt(2 mu/R), the most
 * that gravity can add in a fall: no solution of (1.63), (1.58) is faster. */
double tl_asc_speed_bound(const tl_asc_vehicle *v)
{
    return v->in.isp1 * log(1.0 / v->in.muk1) +
           v->in.isp2 * log(1.0 / TL_ASC_M2_MIN_FRACTION) + sqrt(2.0 * TL_MU_EARTH / TL_R_EARTH);
}

/* (1.62) */
double tl_asc_pitch1(const tl_asc_vehicle *v, double t)
{
    if (t <= v->in.t1)
        return 0.5 * TL_PI;
    double u = (v->tk1 - t) / (v->tk1 - v->in.t1);
    return (0.5 * TL_PI - v->in.thk1) * u * u + v->in.thk1;
}

/* (1.66) */
double tl_asc_pitch2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t)
{
    return v->in.thk1 + pr->dtheta - pr->rate2 * (t - v->tk1);
}

/* (1.53) r and h, (1.55) beta, (1.48) L = R beta; gravity (1.54) towards
 * the Earth's centre with its launch-frame components (1.58), g0 along -y,
 * or none. */
static void geometry(const tl_asc_vehicle *v, tl_asc_point *p)
{
    double r = hypot(TL_R_EARTH + p->y, p->x);
    p->h = r - TL_R_EARTH;
    p->beta = atan2(p->x, TL_R_EARTH + p->y);
    p->L = TL_R_EARTH * p->beta;
    switch (v->in.gravity) {
    case TL_ASC_GRAV_CENTRAL:
        p->g = tl_grav_height(p->h);
        p->gx = -p->g * sin(p->beta); /* (1.58) */
        p->gy = -p->g * cos(p->beta);
        break;
    case TL_ASC_GRAV_FLAT:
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
static void angles(tl_asc_point *p)
{
    p->theta_m = p->theta + p->beta;
    p->alpha = p->pitch - p->theta;
    p->dgrav = -(p->gx * cos(p->theta) + p->gy * sin(p->theta));
}

/* (1.63) with (1.64), (1.16), (1.48), (1.53)-(1.55), (1.62). */
void tl_asc_eval1(const tl_asc_vehicle *v, double t, const double *y, tl_asc_point *p)
{
    p->stage = 1;
    p->t = t;
    p->m = v->in.m01 - v->mdot1 * t;   /* (1.52) */
    p->pitch = tl_asc_pitch1(v, t);    /* (1.62) */
    p->theta = p->pitch;               /* alpha = 0 (L832) */
    p->V = y[TL_ASC_S1_V];
    p->x = y[TL_ASC_S1_X];
    p->y = y[TL_ASC_S1_Y];
    geometry(v, p);
    angles(p);
    p->Vx = p->V * cos(p->theta);
    p->Vy = p->V * sin(p->theta);
    p->rho = tl_atm_density(p->h);                        /* (1.64) */
    p->q = tl_dynamic_pressure(p->rho, p->V);             /* (1.26) */
    p->X = v->in.cx * p->q * v->in.S;
    p->pbar = p->rho / TL_RHO0;                           /* p/p0, isothermal */
    p->P = v->P1 * (1.0 - v->in.rbar * p->pbar);          /* (1.16) */
    p->ddrag = p->X / p->m;                               /* (1.74) */
    p->dpress = v->P1 * v->in.rbar * p->pbar / p->m;      /* (1.72), alpha = 0 */
    p->dsteer = 0.0;                                      /* (1.71), alpha = 0 */
    p->Vdot = (p->P - p->X) / p->m - p->dgrav;            /* (1.63) */
}

/* (1.58) with (1.66), (1.67), (1.53)-(1.55). */
void tl_asc_eval2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t, const double *y,
                  tl_asc_point *p)
{
    p->stage = 2;
    p->t = t;
    p->m = v->m02 - v->mdot2 * (t - v->tk1);
    p->pitch = tl_asc_pitch2(v, pr, t);
    p->Vx = y[TL_ASC_S2_VX];
    p->Vy = y[TL_ASC_S2_VY];
    p->x = y[TL_ASC_S2_X];
    p->y = y[TL_ASC_S2_Y];
    p->V = hypot(p->Vx, p->Vy);
    p->theta = atan2(p->Vy, p->Vx); /* (1.67) */
    geometry(v, p);
    angles(p);
    p->rho = p->q = p->X = p->pbar = 0.0;
    p->P = v->P2;
    p->ddrag = p->dpress = 0.0;
    p->dsteer = v->P2 / p->m * (1.0 - cos(p->alpha)); /* (1.71) */
    p->Vdot = v->P2 / p->m * cos(p->alpha) - p->dgrav;
}

/* (1.63): V' = (P - X)/m - g sin theta_m, x' = V cos theta, y' = V sin
 * theta, with the integrands of (1.73), (1.74), (1.72). */
void tl_asc_deriv1(const tl_asc_vehicle *v, double t, const double *y, double *yd)
{
    tl_asc_point p;
    tl_asc_eval1(v, t, y, &p);
    yd[TL_ASC_S1_V] = p.Vdot;
    yd[TL_ASC_S1_X] = p.V * cos(p.theta);
    yd[TL_ASC_S1_Y] = p.V * sin(p.theta);
    yd[TL_ASC_S1_JG] = p.dgrav;
    yd[TL_ASC_S1_JX] = p.ddrag;
    yd[TL_ASC_S1_JP] = p.dpress;
}

/* (1.58): V_x' = P/m cos vartheta + g_x, V_y' = P/m sin vartheta + g_y,
 * x' = V_x, y' = V_y, with the integrands of (1.73), (1.71). */
void tl_asc_deriv2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t,
                   const double *y, double *yd)
{
    tl_asc_point p;
    tl_asc_eval2(v, pr, t, y, &p);
    double a = v->P2 / p.m;
    yd[TL_ASC_S2_VX] = a * cos(p.pitch) + p.gx;
    yd[TL_ASC_S2_VY] = a * sin(p.pitch) + p.gy;
    yd[TL_ASC_S2_X] = p.Vx;
    yd[TL_ASC_S2_Y] = p.Vy;
    yd[TL_ASC_S2_JG] = p.dgrav;
    yd[TL_ASC_S2_JA] = p.dsteer;
}

void tl_asc_stage2_start(const tl_asc_vehicle *v, const double *y1, double *y2)
{
    tl_asc_point p;
    tl_asc_eval1(v, v->tk1, y1, &p);
    y2[TL_ASC_S2_VX] = p.V * cos(p.theta); /* L871 */
    y2[TL_ASC_S2_VY] = p.V * sin(p.theta);
    y2[TL_ASC_S2_X] = y1[TL_ASC_S1_X];
    y2[TL_ASC_S2_Y] = y1[TL_ASC_S1_Y];
    y2[TL_ASC_S2_JG] = 0.0;
    y2[TL_ASC_S2_JA] = 0.0;
}

/* ---- integration of a stage -------------------------------------------- */

/* One stage's integration: the vehicle, its program, the watch on the
 * progress and the caller's sampler. Lives on the stack of the stage's
 * run only. */
typedef struct stage_run {
    const tl_asc_vehicle *v;
    const tl_asc_program *pr; /* NULL on stage 1 */
    const tl_asc_integ *in;
    long nrhs, every;
    double V0;      /* stage 2: speed at its start (the fraction is by speed) */
    double vmax;    /* the fastest the vehicle can physically fly (speed_bound) */
    int diverged;   /* the state left the physical bound: the speed ... */
    double div_t, div_V; /* ... at this time */
    double done;    /* the largest fraction reported so far */
    int cancelled;
    tl_asc_sample_fn sample;
    void *ctx;
    tl_status sample_st;
} stage_run;

/* How far the stage is, in [0, 1]: stage 1 by time (it ends at t_k1),
 * stage 2 by speed (it ends at V = V*). */
static double stage_fraction(const stage_run *r, double t, const double *y)
{
    double f;
    if (!r->pr)
        f = t / r->v->tk1;
    else
        f = (hypot(y[TL_ASC_S2_VX], y[TL_ASC_S2_VY]) - r->V0) / (r->v->V_star - r->V0);
    return isfinite(f) ? fmin(1.0, fmax(0.0, f)) : 0.0;
}

/* The progress report every r->every evaluations of the right-hand side;
 * returns nonzero once the front end has asked to stop. */
static int watch(stage_run *r, double t, const double *y)
{
    const tl_asc_integ *in = r->in;
    if (r->cancelled)
        return 1;
    if (!in->progress || !in->progress->fn || ++r->nrhs % r->every != 0)
        return 0;
    double f = -1.0;
    if (in->frac_lo >= 0.0) {
        r->done = fmax(r->done, stage_fraction(r, t, y));
        f = in->frac_lo + (in->frac_hi - in->frac_lo) * r->done;
    }
    if (tl_progress_report(in->progress, f, in->iteration, in->functional))
        r->cancelled = 1;
    return r->cancelled;
}

/* The integration has diverged once the speed leaves [-vmax, vmax]: a
 * fixed RK4 step too long for the drag of a light vehicle blows up to
 * 1e22 m/s while every number stays finite. A positive return lets CVODE
 * retry with a shorter step; RK4 fails at once. */
static int physical(stage_run *r, double t, double V)
{
    if (fabs(V) <= r->vmax)
        return 1;
    if (!r->diverged) {
        r->diverged = 1;
        r->div_t = t;
        r->div_V = V;
    }
    return 0;
}

static int rhs1(double t, const double *y, double *yd, void *user)
{
    stage_run *r = user;
    if (watch(r, t, y))
        return -1;
    if (!physical(r, t, y[TL_ASC_S1_V]))
        return 1;
    tl_asc_deriv1(r->v, t, y, yd);
    return 0;
}

static int rhs2(double t, const double *y, double *yd, void *user)
{
    stage_run *r = user;
    if (watch(r, t, y))
        return -1;
    if (!physical(r, t, hypot(y[TL_ASC_S2_VX], y[TL_ASC_S2_VY])))
        return 1;
    tl_asc_deriv2(r->v, r->pr, t, y, yd);
    return 0;
}

static int sample(double t, const double *y, int event, void *ctx)
{
    stage_run *r = ctx;
    tl_asc_point p;
    (void)event;
    if (r->pr)
        tl_asc_eval2(r->v, r->pr, t, y, &p);
    else
        tl_asc_eval1(r->v, t, y, &p);
    r->sample_st = r->sample(&p, y, r->ctx);
    return r->sample_st != TL_OK;
}

/* Stage-2 events: V reaches V* (1.59); the vehicle falls to h = 0. */
static double ev_vstar(double t, const double *y, void *user)
{
    const stage_run *r = user;
    (void)t;
    return hypot(y[TL_ASC_S2_VX], y[TL_ASC_S2_VY]) - r->v->V_star;
}

static double ev_ground(double t, const double *y, void *user)
{
    (void)t;
    (void)user;
    return hypot(TL_R_EARTH + y[TL_ASC_S2_Y], y[TL_ASC_S2_X]) - TL_R_EARTH;
}

static const tl_event stage2_events[] = {
    {"V reaches V* (1.59)", ev_vstar, +1, 1},
    {"the vehicle falls to h = 0", ev_ground, -1, 1},
};
enum { EV_VSTAR, EV_GROUND };

/* The lab's tolerances (rtol 1e-10 and atol0), or tighter ones in
 * proportion; atol (n values) receives the absolute ones. */
static void ode_opts(const tl_asc_integ *in, const double *atol0, size_t n, double *atol,
                     tl_ode_opts *o)
{
    tl_ode_opts_default(o);
    o->method = in->method;
    o->rk4_step = in->rk4_step;
    o->rtol = in->rtol > 0.0 ? in->rtol : 1e-10;
    o->functional = 1; /* non-stiff: Adams with fixed-point iteration (measured: 7% less
                          CPU than Newton, the same error) */
    for (size_t i = 0; i < n; i++)
        atol[i] = atol0[i] * (o->rtol / 1e-10);
    o->atol_v = atol;
    o->out_step = in->out_step;
}

static void stage_run_init(stage_run *r, const tl_asc_vehicle *v, const tl_asc_program *pr,
                           const tl_asc_integ *in, tl_asc_sample_fn fn, void *ctx)
{
    memset(r, 0, sizeof *r);
    r->v = v;
    r->pr = pr;
    r->in = in;
    r->every = in->method == TL_ODE_RK4 ? TL_ASC_RK4_REPORT : 1;
    r->sample = fn;
    r->ctx = ctx;
    r->vmax = tl_asc_speed_bound(v);
    r->sample_st = TL_OK;
}

/* The end of one integration: a cancel, a stopped sampler, or the ODE
 * layer's own status; its work into the run's stats. */
static tl_status stage_status(const stage_run *r, const tl_ode_report *rep, tl_status st,
                              tl_error *err)
{
    tl_run_stats *s = r->in->stats;
    if (s) {
        s->have = 1;
        s->steps += rep->nsteps;
        s->rhs_evals += rep->nrhs;
        s->event_evals += rep->nevents;
    }
    if (r->cancelled)
        return tl_error_set(err, TL_ECANCEL, "cancelled");
    if (st != TL_OK && r->diverged)
        return tl_error_set(err, TL_ESOLVER,
                            "the integration diverged at t = %.4g s: the speed V = %.3g m/s "
                            "exceeds %.4g m/s, all that the two stages and gravity can give "
                            "(their ideal velocity (1.70) and the escape speed); with the book "
                            "method take a shorter RK4 step dt (now %g s)",
                            r->div_t, r->div_V, r->vmax, r->in->rk4_step);
    if (r->sample_st != TL_OK)
        return tl_error_set(err, r->sample_st, "%s",
                            r->sample_st == TL_ENOMEM ? "out of memory"
                                                      : tl_status_name(r->sample_st));
    return st;
}

tl_status tl_asc_run_stage1(const tl_asc_vehicle *v, const tl_asc_integ *in,
                            tl_asc_sample_fn fn, void *ctx, double *y_end, tl_error *err)
{
    static const double atol0[TL_ASC_S1_N] = {1e-8, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8};
    double y[TL_ASC_S1_N] = {0}, atol[TL_ASC_S1_N];
    double cuts[3] = {0.0, fmin(v->in.t1, v->tk1), v->tk1};
    tl_ode_opts o;
    stage_run r;
    ode_opts(in, atol0, TL_ASC_S1_N, atol, &o);
    stage_run_init(&r, v, NULL, in, fn, ctx);
    for (int k = 0; k < 2; k++) {
        if (!(cuts[k + 1] > cuts[k]))
            continue;
        tl_ode_problem pr = {.n = TL_ASC_S1_N, .t0 = cuts[k], .tmax = cuts[k + 1], .y0 = y,
                             .rhs = rhs1, .user = &r,
                             .sample = fn ? sample : NULL, .sample_ctx = &r};
        tl_ode_report rep;
        tl_status st = stage_status(&r, &rep, tl_ode_solve(&pr, &o, &rep, err), err);
        if (st != TL_OK)
            return st;
        memcpy(y, rep.y_end, sizeof y);
    }
    memcpy(y_end, y, sizeof y);
    return TL_OK;
}

tl_status tl_asc_run_stage2(const tl_asc_vehicle *v, const double *y1, const tl_asc_program *pr,
                            const tl_asc_integ *in, tl_asc_sample_fn fn, void *ctx,
                            tl_asc_stage2_end *end, tl_error *err)
{
    static const double atol0[TL_ASC_S2_N] = {1e-8, 1e-8, 1e-6, 1e-6, 1e-8, 1e-8};
    double y0[TL_ASC_S2_N], atol[TL_ASC_S2_N];
    tl_ode_opts o;
    stage_run r;
    tl_asc_stage2_start(v, y1, y0);
    ode_opts(in, atol0, TL_ASC_S2_N, atol, &o);
    stage_run_init(&r, v, pr, in, fn, ctx);
    r.V0 = hypot(y0[TL_ASC_S2_VX], y0[TL_ASC_S2_VY]);
    tl_ode_problem prob = {.n = TL_ASC_S2_N, .t0 = v->tk1, .tmax = v->tk1 + v->t2max,
                           .y0 = y0, .rhs = rhs2, .user = &r, .events = stage2_events,
                           .nevents = sizeof stage2_events / sizeof stage2_events[0],
                           .sample = fn ? sample : NULL, .sample_ctx = &r};
    tl_ode_report rep;
    tl_status st = stage_status(&r, &rep, tl_ode_solve(&prob, &o, &rep, err), err);
    if (st != TL_OK)
        return st;
    end->kind = rep.stop_event == EV_VSTAR    ? TL_ASC_END_VSTAR
                : rep.stop_event == EV_GROUND ? TL_ASC_END_GROUND
                                              : TL_ASC_END_MASS;
    end->t = rep.t_end;
    memcpy(end->y, rep.y_end, sizeof end->y);
    tl_asc_eval2(v, pr, rep.t_end, rep.y_end, &end->p);
    return TL_OK;
}
