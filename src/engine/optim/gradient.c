/* trajlab: the gradient method of optimal control (5.4) (see gradient.h).
 *
 * The state of the forward pass is x with J's integral appended (y[nx] =
 * int F dt), so one integration gives the trajectory and the functional;
 * its dense output is what the backward pass reads x(t) from. */
#include "optim/gradient.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void tl_grad_opts_default(tl_grad_opts *o)
{
    memset(o, 0, sizeof *o);
    o->max_halvings = 12;
    o->method = TL_ODE_CVODE;
    o->rtol = 1e-8;
    o->atol = 1e-8;
}

void tl_grad_control_at(const tl_grad_opts *o, size_t nu, const double *u, double t, double *ut)
{
    double s = t / o->h; /* t from t0: callers pass t - t0 */
    size_t last = o->nnodes - 1;
    if (!(s > 0)) {
        memcpy(ut, u, nu * sizeof *ut);
        return;
    }
    if (s >= (double)last) {
        memcpy(ut, u + last * nu, nu * sizeof *ut);
        return;
    }
    size_t j = (size_t)s;
    double w = s - (double)j;
    for (size_t i = 0; i < nu; i++)
        ut[i] = (1 - w) * u[j * nu + i] + w * u[(j + 1) * nu + i];
}

/* One pass's shared context. */
typedef struct grad_ctx {
    const tl_grad_problem *p;
    const tl_grad_opts *o;
    const double *u;            /* the control of this pass */
    tl_ode_dense fwd, bwd;      /* forward (x, int F) and backward (lambda) */
    double t_end;
    double x_end[TL_GRAD_MAXX];
    double J;
    double viol;                /* the largest violation seen (NAN: no hook) */
    int model_failed;
    tl_iterlog *log;            /* may be NULL */
    long steps;                 /* integration steps of all its passes */
} grad_ctx;

static void control(const grad_ctx *c, double t, double *ut)
{
    tl_grad_control_at(c->o, c->p->nu, c->u, t - c->p->t0, ut);
}

static int fwd_rhs(double t, const double *y, double *ydot, void *user)
{
    grad_ctx *c = user;
    const tl_grad_problem *p = c->p;
    double ut[TL_GRAD_MAXU];
    control(c, t, ut);
    if (p->f(p->user, t, y, ut, ydot) != 0) {
        c->model_failed = 1;
        return -1;
    }
    ydot[p->nx] = p->F ? p->F(p->user, t, y, ut) : 0.0;
    return 0;
}

static double fwd_end(double t, const double *y, void *user)
{
    (void)t;
    grad_ctx *c = user;
    return c->p->phi(c->p->user, y);
}

static void note_violation(grad_ctx *c, double v)
{
    if (isfinite(v) && (!isfinite(c->viol) || v > c->viol))
        c->viol = v;
}

static int fwd_sample(double t, const double *y, int event, void *ctx)
{
    (void)event;
    grad_ctx *c = ctx;
    const tl_grad_problem *p = c->p;
    if (p->path_violation) {
        double ut[TL_GRAD_MAXU];
        control(c, t, ut);
        note_violation(c, p->path_violation(p->user, t, y, ut));
    }
    return 0;
}

static void ode_opts(const grad_ctx *c, tl_ode_opts *oo, double *atol_v, size_t n,
                     const double *atol_part, tl_ode_dense *dense)
{
    const tl_grad_opts *o = c->o;
    tl_ode_opts_default(oo);
    oo->rtol = o->rtol > 0 ? o->rtol : 1e-8;
    oo->atol = o->atol > 0 ? o->atol : 1e-8;
    if (atol_part) {
        for (size_t i = 0; i < n; i++)
            atol_v[i] = i < c->p->nx ? atol_part[i] : oo->atol;
        oo->atol_v = atol_v;
    }
    oo->max_step = o->h; /* the control has a kink at every node */
    oo->out_step = o->h;
    oo->dense = dense;
    if (c->log) {
        oo->progress = tl_iterlog_inner_progress;
        oo->progress_ctx = c->log;
    }
}

/* The forward pass: the trajectory, t_k, x(t_k) and J. */
static tl_status forward(grad_ctx *c, tl_error *err)
{
    const tl_grad_problem *p = c->p;
    double y0[TL_GRAD_MAXX + 1], atol_v[TL_GRAD_MAXX + 1];
    memcpy(y0, p->x0, p->nx * sizeof *y0);
    y0[p->nx] = 0;
    tl_event ev = {"the end (5.45)", fwd_end, p->phi_direction, 1};
    tl_ode_problem op = {.n = p->nx + 1, .t0 = p->t0, .tmax = p->tmax, .y0 = y0,
                         .rhs = fwd_rhs, .user = c, .events = &ev, .nevents = 1,
                         .sample = fwd_sample, .sample_ctx = c};
    tl_ode_opts oo;
    ode_opts(c, &oo, atol_v, p->nx + 1, c->o->atol_x, &c->fwd);
    oo.method = c->o->method;
    oo.rk4_step = c->o->rk4_step > 0 ? c->o->rk4_step : c->o->h;
    tl_ode_report rep;
    c->viol = NAN;
    c->model_failed = 0;
    tl_status st = tl_ode_solve(&op, &oo, &rep, err);
    c->steps += rep.nsteps;
    if (st == TL_ECANCEL)
        return st;
    if (st != TL_OK || c->model_failed)
        return c->model_failed ? tl_error_set(err, TL_EINFEASIBLE,
                                              "gradient method: the model is undefined at "
                                              "t = %.6g s of the forward pass",
                                              rep.t_end)
                               : st;
    if (rep.stop_event != 0)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "gradient method: the motion does not reach its end (5.45) by "
                            "t = %.6g s",
                            p->tmax);
    c->t_end = rep.t_end;
    memcpy(c->x_end, rep.y_end, p->nx * sizeof *c->x_end);
    c->J = rep.y_end[p->nx] + (p->G ? p->G(p->user, c->x_end) : 0.0);
    if (p->end_violation)
        note_violation(c, p->end_violation(p->user, c->x_end));
    return TL_OK;
}

/* x(t) of the forward pass, t kept inside it (rounding at the ends). */
static void state_at(const grad_ctx *c, double t, double *x)
{
    double y[TL_ODE_MAXN];
    const tl_ode_dense *d = &c->fwd;
    double lo = d->t[0] < d->t[d->count - 1] ? d->t[0] : d->t[d->count - 1];
    double hi = d->t[0] < d->t[d->count - 1] ? d->t[d->count - 1] : d->t[0];
    t = t < lo ? lo : t > hi ? hi : t;
    tl_error e;
    tl_ode_dense_eval(d, t, y, &e);
    memcpy(x, y, c->p->nx * sizeof *x);
}

static void lambda_at(const grad_ctx *c, double t, double *lam)
{
    const tl_ode_dense *d = &c->bwd;
    double lo = d->t[d->count - 1], hi = d->t[0]; /* backwards: decreasing t */
    t = t < lo ? lo : t > hi ? hi : t;
    tl_error e;
    tl_ode_dense_eval(d, t, lam, &e);
}

static int bwd_rhs(double t, const double *lam, double *lamdot, void *user)
{
    grad_ctx *c = user;
    const tl_grad_problem *p = c->p;
    double x[TL_GRAD_MAXX], ut[TL_GRAD_MAXU];
    state_at(c, t, x);
    control(c, t, ut);
    return p->adjoint(p->user, t, x, ut, lam, lamdot) != 0 ? -1 : 0;
}

static double dot(const double *a, const double *b, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

/* (5.49) mu and (5.48) lambda(t_k), then the backward pass (5.35). */
static tl_status backward(grad_ctx *c, tl_error *err)
{
    const tl_grad_problem *p = c->p;
    size_t nx = p->nx;
    double ut[TL_GRAD_MAXU], xdot[TL_GRAD_MAXX + 1], dG[TL_GRAD_MAXX] = {0},
                                                     dphi[TL_GRAD_MAXX] = {0};
    double lam_k[TL_GRAD_MAXX], atol_v[TL_GRAD_MAXX];
    control(c, c->t_end, ut);
    if (p->f(p->user, c->t_end, c->x_end, ut, xdot) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "gradient method: the model is undefined at "
                                                 "the end");
    double Fk = p->F ? p->F(p->user, c->t_end, c->x_end, ut) : 0.0;
    if (p->dGdx)
        p->dGdx(p->user, c->x_end, dG);
    p->dphidx(p->user, c->x_end, dphi);
    double phidot = dot(dphi, xdot, nx), Gdot = dot(dG, xdot, nx);
    if (phidot == 0 || !isfinite(phidot))
        return tl_error_set(err, TL_EINFEASIBLE,
                            "gradient method: the end (5.45) is reached tangentially "
                            "(dphi/dt = 0): (5.49) is undefined");
    double mu = -(Fk + Gdot) / phidot; /* (5.49) */
    for (size_t i = 0; i < nx; i++)
        lam_k[i] = -dG[i] - mu * dphi[i]; /* (5.48) */
    tl_ode_problem op = {.n = nx, .t0 = c->t_end, .tmax = p->t0, .y0 = lam_k,
                         .rhs = bwd_rhs, .user = c};
    tl_ode_opts oo;
    ode_opts(c, &oo, atol_v, nx, c->o->atol_lam, &c->bwd);
    oo.method = TL_ODE_CVODE;
    oo.out_step = 0;
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&op, &oo, &rep, err);
    c->steps += rep.nsteps;
    return st;
}

/* dH/du at t from both passes. */
static int dHdu_at(const grad_ctx *c, double t, double *g)
{
    const tl_grad_problem *p = c->p;
    double x[TL_GRAD_MAXX], lam[TL_GRAD_MAXX], ut[TL_GRAD_MAXU];
    state_at(c, t, x);
    lambda_at(c, t, lam);
    control(c, t, ut);
    return p->dHdu(p->user, t, x, ut, lam, g);
}

static void ctx_init(grad_ctx *c, const tl_grad_problem *p, const tl_grad_opts *o,
                     const double *u, tl_iterlog *log)
{
    memset(c, 0, sizeof *c);
    c->p = p;
    c->o = o;
    c->u = u;
    c->log = log;
    tl_ode_dense_init(&c->fwd);
    tl_ode_dense_init(&c->bwd);
}

static void ctx_free(grad_ctx *c)
{
    tl_ode_dense_free(&c->fwd);
    tl_ode_dense_free(&c->bwd);
}

static tl_status check_problem(const tl_grad_problem *p, const tl_grad_opts *o, tl_error *err)
{
    if (p->nx < 1 || p->nx > TL_GRAD_MAXX || p->nu < 1 || p->nu > TL_GRAD_MAXU)
        return tl_error_set(err, TL_EINVAL, "gradient method: %zu states, %zu controls "
                                            "(1 to %d, 1 to %d)",
                            p->nx, p->nu, TL_GRAD_MAXX, TL_GRAD_MAXU);
    if (o->nnodes < 2 || !(o->h > 0))
        return tl_error_set(err, TL_EINVAL, "gradient method: the control grid needs 2 nodes "
                                            "or more and a positive spacing");
    return TL_OK;
}

static void out_from(tl_grad_out *out, const grad_ctx *c, size_t nx)
{
    out->J = c->J;
    out->t_end = c->t_end;
    memcpy(out->x_end, c->x_end, nx * sizeof *c->x_end);
    out->violation = c->viol;
}

tl_status tl_grad_evaluate(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           tl_grad_out *out, tl_error *err)
{
    tl_status st = check_problem(p, o, err);
    if (st != TL_OK)
        return st;
    grad_ctx c;
    ctx_init(&c, p, o, u, NULL);
    st = forward(&c, err);
    if (st == TL_OK)
        out_from(out, &c, p->nx);
    ctx_free(&c);
    return st;
}

/* 3-point Gauss-Legendre on [-1, 1]. */
static const double gl_x[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
static const double gl_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

tl_status tl_grad_gradient(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           double *grad, double *J, tl_error *err)
{
    tl_status st = check_problem(p, o, err);
    if (st != TL_OK)
        return st;
    size_t nu = p->nu;
    memset(grad, 0, o->nnodes * nu * sizeof *grad);
    grad_ctx c;
    ctx_init(&c, p, o, u, NULL);
    st = forward(&c, err);
    if (st == TL_OK)
        st = backward(&c, err);
    if (st == TL_OK) {
        *J = c.J;
        /* dJ/du_j = -int dH/du hat_j dt, interval by interval. */
        double span = c.t_end - p->t0;
        for (size_t j = 0; j + 1 < o->nnodes && (double)j * o->h < span; j++) {
            double a = (double)j * o->h, b = (double)(j + 1) * o->h;
            b = b < span ? b : span;
            for (int q = 0; q < 3; q++) {
                double s = 0.5 * (a + b) + 0.5 * (b - a) * gl_x[q], g[TL_GRAD_MAXU];
                double wq = 0.5 * (b - a) * gl_w[q], frac = s / o->h - (double)j;
                if (dHdu_at(&c, p->t0 + s, g) != 0) {
                    st = tl_error_set(err, TL_EINFEASIBLE,
                                      "gradient method: dH/du undefined at t = %.6g s",
                                      p->t0 + s);
                    break;
                }
                for (size_t i = 0; i < nu; i++) {
                    grad[j * nu + i] -= wq * (1 - frac) * g[i];
                    grad[(j + 1) * nu + i] -= wq * frac * g[i];
                }
            }
        }
        /* The last node also holds u after its own time. */
        double tl = (double)(o->nnodes - 1) * o->h;
        if (st == TL_OK && span > tl) {
            double a = tl, b = span;
            for (int q = 0; q < 3; q++) {
                double s = 0.5 * (a + b) + 0.5 * (b - a) * gl_x[q], g[TL_GRAD_MAXU];
                double wq = 0.5 * (b - a) * gl_w[q];
                if (dHdu_at(&c, p->t0 + s, g) != 0)
                    break;
                for (size_t i = 0; i < nu; i++)
                    grad[(o->nnodes - 1) * nu + i] -= wq * g[i];
            }
        }
    }
    ctx_free(&c);
    return st;
}

/* (5.51) with (5.53) and (5.55): the step of every node, dH/du taken at the
 * node (at t_k for the nodes after it, which then move as the last one). */
static tl_status make_step(const grad_ctx *c, const double *alpha, double *du, tl_error *err)
{
    const tl_grad_problem *p = c->p;
    const tl_grad_opts *o = c->o;
    size_t nu = p->nu;
    for (size_t j = 0; j < o->nnodes; j++) {
        double t = p->t0 + (double)j * o->h, g[TL_GRAD_MAXU];
        if (t > c->t_end)
            t = c->t_end;
        if (dHdu_at(c, t, g) != 0)
            return tl_error_set(err, TL_EINFEASIBLE,
                                "gradient method: dH/du undefined at t = %.6g s", t);
        for (size_t i = 0; i < nu; i++) {
            double d = alpha[i] * g[i];                 /* (5.51) */
            if (fabs(d) > o->du_max[i])
                d = copysign(o->du_max[i], d);          /* (5.53) */
            du[j * nu + i] = d;
        }
    }
    return TL_OK;
}

/* u + frac du kept in U_m (5.55); the largest |change| into *moved. */
static void apply_step(const tl_grad_problem *p, size_t n, const double *u, const double *du,
                       double frac, double *unew, double *moved)
{
    size_t nu = p->nu;
    double m = 0;
    for (size_t k = 0; k < n * nu; k++) {
        size_t i = k % nu;
        double v = u[k] + frac * du[k];
        if (p->umin && v < p->umin[i])
            v = p->umin[i];
        if (p->umax && v > p->umax[i])
            v = p->umax[i];
        unew[k] = v;
        m = fabs(v - u[k]) > m ? fabs(v - u[k]) : m;
    }
    *moved = m;
}

tl_status tl_grad_minimize(const tl_grad_problem *p, const tl_grad_opts *o, double *u,
                           tl_iterlog *log, tl_grad_out *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    out->violation = NAN;
    tl_status st = check_problem(p, o, err);
    if (st != TL_OK)
        return st;
    size_t n = o->nnodes * p->nu;
    double *du = malloc(n * sizeof *du), *trial = malloc(n * sizeof *trial);
    double alpha[TL_GRAD_MAXU];
    memcpy(alpha, o->alpha, p->nu * sizeof *alpha);
    int maxh = o->max_halvings > 0 ? o->max_halvings : 12;
    grad_ctx cur, tr;
    ctx_init(&cur, p, o, u, log);
    ctx_init(&tr, p, o, trial, log);
    if (!du || !trial) {
        st = tl_error_set(err, TL_ENOMEM, "out of memory");
        goto done;
    }
    st = forward(&cur, err);
    out->nforward++;
    if (st != TL_OK)
        goto done;
    out->J_first = cur.J;
    out_from(out, &cur, p->nx);
    tl_iterlog_record(log, cur.J, cur.viol, NAN, cur.J);
    double budget = o->max_work > 0 ? o->max_work : TL_GRAD_MAX_WORK;
    while (!log->stop && out->iterations < o->max_iter) {
        /* bounded work (issue 14): a run stops at its budget of steps with
         * its best control, as at the iteration limit, and says so */
        if ((double)(cur.steps + tr.steps) >= budget) {
            out->work_limited = 1;
            break;
        }
        st = backward(&cur, err);
        out->nbackward++;
        if (st == TL_OK)
            st = make_step(&cur, alpha, du, err);
        if (st != TL_OK)
            break;
        /* (5.54): the whole step, then halves of it, until J decreases. */
        int taken = -1;
        double moved = 0, whole = 0, frac = 1;
        for (int k = 0; k <= maxh && !log->stop; k++, frac *= 0.5) {
            apply_step(p, o->nnodes, u, du, frac, trial, &moved);
            if (k == 0)
                whole = moved;
            tl_error e2;
            tl_status s2 = forward(&tr, &e2);
            out->nforward++;
            if (s2 == TL_OK && tr.J < cur.J) {
                taken = k;
                break;
            }
            if (s2 == TL_ENOMEM) {
                st = tl_error_set(err, TL_ENOMEM, "out of memory");
                goto done;
            }
        }
        if (log->stop)
            break;
        if (taken < 0) {
            out->stalled = 1;
            break;
        }
        double dJ = fabs(tr.J - cur.J);
        memcpy(u, trial, n * sizeof *u);
        /* the accepted pass becomes the current one (swap the dense
         * buffers so that neither is freed twice) */
        tl_ode_dense tmp = cur.fwd;
        cur.fwd = tr.fwd;
        tr.fwd = tmp;
        cur.t_end = tr.t_end;
        memcpy(cur.x_end, tr.x_end, sizeof cur.x_end);
        cur.J = tr.J;
        cur.viol = tr.viol;
        out->iterations++;
        out_from(out, &cur, p->nx);
        tl_iterlog_record(log, cur.J, cur.viol, moved, cur.J);
        if (o->adapt)
            for (size_t i = 0; i < p->nu; i++)
                alpha[i] *= taken == 0 ? 2.0 : ldexp(1.0, -taken);
        /* (5.56), with the step u^(k+1) - u^(k) read as the whole step the
         * gradient asks for: a step halved many times is small and changes
         * J little far from the optimum too, and must not stop the method */
        if (dJ <= o->eps_J && whole <= o->delta_u) {
            out->converged = 1;
            break;
        }
    }
    if (st == TL_ECANCEL && log->stop == TL_ITERLOG_USER)
        st = TL_OK;
    if (log->stop == TL_ITERLOG_NOMEM)
        st = tl_error_set(err, TL_ENOMEM, "out of memory");
done:
    ctx_free(&cur);
    ctx_free(&tr);
    free(du);
    free(trial);
    return st;
}
