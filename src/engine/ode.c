/* trajlab: ODE integration with output sampling and events.
 *
 * Two methods behind tl_ode_solve (see ode.h):
 *
 *   TL_ODE_CVODE  SUNDIALS CVODE, variable-order variable-step Adams-Moulton
 *                 (orders 1..12) with a Newton corrector over a dense
 *                 linear solver (difference-quotient Jacobian) or, for
 *                 non-stiff problems (opts.functional), a fixed-point
 *                 corrector; root finding for the events; one step a call
 *                 (CV_ONE_STEP), the outputs interpolated from each step
 *                 (CVodeGetDky, as CV_NORMAL would), so that an output
 *                 costs no stop and no root check; restarted only at the
 *                 events that mark a kink of the rhs (opts.restart). The
 *                 default.
 *   TL_ODE_RK4    the book's classical fixed-step fourth-order Runge-Kutta
 *                 (LAB 5, dt = 1 s), events found by a sign change of g over
 *                 a step and located on a shortened RK4 step from the start
 *                 of that step (Illinois regula falsi with bisection as a
 *                 safeguard), so every reported state is an RK4 state.
 *
 * Sampling rules common to both (implemented once, in the "emitter"):
 *   - samples come in time order, without duplicates: a regular output
 *     and an event closer than coinc_tol() are one sample, at the event
 *     time, with the event index; to merge an event that falls just after
 *     an output time, the latest regular sample is held back until the
 *     integration has moved on (pending);
 *   - the end point (tmax or a terminal event) is always sampled;
 *   - an event whose g is exactly zero at t0 (or at the point where it was
 *     just reported) is inactive until g leaves zero, so it never fires
 *     at once (CVODE does the same, cvRcheck1).
 *
 * No I/O (SUNDIALS' error printing is replaced by a handler that keeps the
 * message), no globals: all state lives in an ode_run on the stack.
 */
#include "ode.h"

#include <float.h>
#include <math.h>
#include <stdio.h> /* snprintf only: formatting into memory, no I/O */
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sundials_ctx.h"

#define PROGRESS_MARKS 100 /* progress is reported at most this often */
#define MAX_POINTS 1e9     /* limit on (tmax - t0) / step for grids */
#define RK4_LOCATE_MAXIT 200
/* Between the marks, progress is also reported after every this many
 * right-hand-side evaluations, so that a cancel is seen at once however
 * long a run is (a fine RK4 step, a stiff stretch for CVODE). */
#define PROGRESS_EVERY_RHS 256

/* ------------------------------------------------------------------ */
/* Defaults and validation                                             */
/* ------------------------------------------------------------------ */

void tl_ode_opts_default(tl_ode_opts *opts)
{
    if (!opts)
        return;
    *opts = (tl_ode_opts){
        .method = TL_ODE_CVODE,
        .rtol = 1e-10,
        .atol = 1e-10,
        .atol_v = NULL,
        .rk4_step = 1.0,
        .out_step = 0.0,
        .max_step = 0.0,
        .max_steps = 100000,
        .functional = 0,
        .restart = 0,
        .progress = NULL,
        .progress_ctx = NULL,
        .dense = NULL,
    };
}

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static tl_status check_events(const tl_ode_problem *p, tl_error *err)
{
    if (p->nevents > TL_ODE_MAXEV)
        return tl_error_set(err, TL_EINVAL,
                            "nevents = %zu is outside 0..%d", p->nevents,
                            TL_ODE_MAXEV);
    if (p->nevents > 0 && !p->events)
        return tl_error_set(err, TL_EINVAL, "nevents = %zu but no events",
                            p->nevents);
    for (size_t i = 0; i < p->nevents; i++) {
        const tl_event *e = &p->events[i];
        if (!e->g)
            return tl_error_set(err, TL_EINVAL,
                                "event %zu has no function g", i);
        if (e->direction < -1 || e->direction > 1)
            return tl_error_set(err, TL_EINVAL,
                                "event %zu: direction = %d is not -1, 0 or 1",
                                i, e->direction);
    }
    return TL_OK;
}

static tl_status check_problem(const tl_ode_problem *p, tl_error *err)
{
    if (!p || !p->rhs || !p->y0)
        return tl_error_set(err, TL_EINVAL,
                            "the ODE problem needs rhs and y0");
    if (p->n < 1 || p->n > TL_ODE_MAXN)
        return tl_error_set(err, TL_EINVAL,
                            "state dimension n = %zu is outside 1..%d", p->n,
                            TL_ODE_MAXN);
    if (!isfinite(p->t0) || !isfinite(p->tmax) || !(p->tmax != p->t0))
        return tl_error_set(err, TL_EINVAL,
                            "tmax = %g s must be finite and differ from "
                            "t0 = %g s", p->tmax, p->t0);
    for (size_t i = 0; i < p->n; i++)
        if (!isfinite(p->y0[i]))
            return tl_error_set(err, TL_EINVAL, "y0[%zu] = %g is not finite",
                                i, p->y0[i]);
    return check_events(p, err);
}

/* A fixed step h (RK4 step, output interval) must give distinct grid
 * times and a bounded number of them. */
static tl_status check_grid_step(const char *name, double h,
                                 const tl_ode_problem *p, tl_error *err)
{
    double tscale = fmax(1.0, fmax(fabs(p->t0), fabs(p->tmax)));
    double hmin = fmax(1e-9 * tscale, fabs(p->tmax - p->t0) / MAX_POINTS);
    if (!isfinite(h) || !(h >= hmin))
        return tl_error_set(err, TL_EINVAL,
                            "%s = %g s must be finite and at least %g s "
                            "(1e-9 of |t|, and at most 1e9 steps)",
                            name, h, hmin);
    return TL_OK;
}

static tl_status check_cvode_opts(const tl_ode_opts *o, size_t n,
                                  tl_error *err)
{
    if (!isfinite(o->rtol) || !(o->rtol > 0.0))
        return tl_error_set(err, TL_EINVAL, "rtol = %g must be positive",
                            o->rtol);
    if (!isfinite(o->atol) || !(o->atol >= 0.0))
        return tl_error_set(err, TL_EINVAL,
                            "atol = %g must be zero or positive", o->atol);
    for (size_t i = 0; o->atol_v && i < n; i++)
        if (!isfinite(o->atol_v[i]) || !(o->atol_v[i] >= 0.0))
            return tl_error_set(err, TL_EINVAL,
                                "atol_v[%zu] = %g must be zero or positive",
                                i, o->atol_v[i]);
    if (!isfinite(o->max_step) || !(o->max_step >= 0.0))
        return tl_error_set(err, TL_EINVAL,
                            "max_step = %g s must be zero (no limit) or "
                            "positive", o->max_step);
    if (o->max_steps < 1)
        return tl_error_set(err, TL_EINVAL, "max_steps = %ld must be >= 1",
                            o->max_steps);
    return TL_OK;
}

static tl_status check_opts(const tl_ode_opts *o, const tl_ode_problem *p,
                            tl_error *err)
{
    tl_status s = TL_OK;
    if (o->out_step > 0.0 || !isfinite(o->out_step))
        s = check_grid_step("out_step", o->out_step, p, err);
    if (s != TL_OK)
        return s;
    switch (o->method) {
    case TL_ODE_CVODE: return check_cvode_opts(o, p->n, err);
    case TL_ODE_RK4: return check_grid_step("rk4_step", o->rk4_step, p, err);
    }
    return tl_error_set(err, TL_EINVAL, "unknown ODE method %d",
                        (int)o->method);
}

/* ------------------------------------------------------------------ */
/* The run: schedule, emitter, progress (shared by both methods)       */
/* ------------------------------------------------------------------ */

/* The run works in s = dir t, dir = +1 forward and -1 backward, so that
 * s always grows from s0 = dir t0 to s1 = dir tmax: dy/ds = dir f(dir s,
 * y). Forward, every product with dir is exact, so the numbers are those
 * of a plain forward integration. The caller sees t everywhere. */
typedef struct ode_run {
    const tl_ode_problem *p;
    const tl_ode_opts *o;
    tl_error *err;
    size_t n;
    double dir;              /* +1 or -1 */
    double s0, s1;           /* dir t0 < dir tmax */
    double span;             /* s1 - s0 = |tmax - t0| */
    tl_progress prog;        /* the options' progress callback */
    long rhs_since_report;   /* rhs evaluations since the last report */
    double prog_last;        /* fraction last reported */
    int cancelled;           /* the progress callback said stop */
    tl_ode_dense *dense;     /* the options' dense output, or NULL */
    long k_out;              /* index of the next output time */
    long j_prog;             /* next progress mark, 1..PROGRESS_MARKS */
    int have_pend;           /* a regular sample held back */
    double pend_t, pend_y[TL_ODE_MAXN];
    int have_last;           /* time of the last sample passed on */
    double last_t;
    double t, y[TL_ODE_MAXN]; /* the current state */
    int stop_event;
    long nsteps, nrhs;
    long nev;                /* points where the events were evaluated */
} ode_run;

/* Two times closer than this are the same sample (an event located to
 * 1e-12 relative next to an output time). */
static double coinc_tol(double t)
{
    return 4e-12 * fmax(1.0, fabs(t));
}

/* Output time k: s0 + k out_step, the last one snapped onto s1. */
static double out_time(const ode_run *r, long k)
{
    double h = r->o->out_step, t;
    if (!(h > 0.0))
        return r->s1;
    t = r->s0 + (double)k * h;
    return t > r->s1 - 1e-9 * h ? r->s1 : t;
}

static double prog_time(const ode_run *r, long j)
{
    if (j >= PROGRESS_MARKS)
        return r->s1;
    return r->s0 + r->span * (double)j / PROGRESS_MARKS;
}

/* The caller's time of run time s. */
static double user_t(const ode_run *r, double s)
{
    return r->dir * s;
}

/* dy/ds = dir f(dir s, y): the caller's rhs, its sign turned backwards. */
static int call_rhs(const ode_run *r, double s, const double *y, double *yd)
{
    int rc = r->p->rhs(user_t(r, s), y, yd, r->p->user);
    for (size_t i = 0; rc == 0 && r->dir < 0.0 && i < r->n; i++)
        yd[i] = -yd[i];
    return rc;
}

static double call_g(const ode_run *r, size_t i, double s, const double *y)
{
    return r->p->events[i].g(user_t(r, s), y, r->p->user);
}

static void set_state(ode_run *r, double t, const double *y)
{
    r->t = t;
    if (y != r->y)
        memcpy(r->y, y, r->n * sizeof *y);
}

static tl_status emit_call(ode_run *r, double t, const double *y, int ev)
{
    r->have_last = 1;
    r->last_t = t;
    if (r->p->sample &&
        r->p->sample(user_t(r, t), y, ev, r->p->sample_ctx) != 0)
        return tl_error_set(r->err, TL_ECANCEL,
                            "stopped by the sample callback at t = %.9g s",
                            user_t(r, t));
    return TL_OK;
}

static tl_status emit_flush(ode_run *r)
{
    if (!r->have_pend)
        return TL_OK;
    r->have_pend = 0;
    return emit_call(r, r->pend_t, r->pend_y, -1);
}

/* A regular output at t; held back in case an event follows within tol. */
static tl_status emit_regular(ode_run *r, double t, const double *y,
                              double tol)
{
    tl_status s;
    if (r->have_last && t - r->last_t <= tol)
        return TL_OK; /* an event sample already stands for it */
    if ((s = emit_flush(r)) != TL_OK)
        return s;
    r->have_pend = 1;
    r->pend_t = t;
    memcpy(r->pend_y, y, r->n * sizeof *y);
    return TL_OK;
}

static tl_status emit_event(ode_run *r, double t, const double *y, int ev,
                            double tol)
{
    if (r->have_pend && t - r->pend_t <= tol) {
        r->have_pend = 0; /* one sample for both, with the event index */
    } else {
        tl_status s = emit_flush(r);
        if (s != TL_OK)
            return s;
    }
    return emit_call(r, t, y, ev);
}

/* One progress report at run time t (the fraction never goes back: a
 * trial step of CVODE may lie ahead of the accepted one). */
static tl_status progress_report(ode_run *r, double t)
{
    double f = fmin(1.0, fmax(r->prog_last, (t - r->s0) / r->span));
    r->rhs_since_report = 0;
    r->prog_last = f;
    if (tl_progress_report(&r->prog, f, r->nsteps, NAN) == 0)
        return TL_OK;
    r->cancelled = 1;
    return tl_error_set(r->err, TL_ECANCEL,
                        "stopped by the progress callback at t = %.9g s",
                        user_t(r, t));
}

/* Calls the progress callback once per mark passed (PROGRESS_MARKS
 * times in a run), besides the reports by count (progress_count). */
static tl_status progress_check(ode_run *r, double t)
{
    double tol = coinc_tol(t);
    if (t < prog_time(r, r->j_prog) - tol)
        return TL_OK;
    while (r->j_prog <= PROGRESS_MARKS && prog_time(r, r->j_prog) <= t + tol)
        r->j_prog++;
    return progress_report(r, t);
}

/* Counts nrhs right-hand-side evaluations; reports every
 * PROGRESS_EVERY_RHS of them. */
static tl_status progress_count(ode_run *r, double t, long nrhs)
{
    r->rhs_since_report += nrhs;
    if (!r->prog.fn || r->rhs_since_report < PROGRESS_EVERY_RHS)
        return TL_OK;
    return progress_report(r, t);
}

/* ------------------------------------------------------------------ */
/* Dense output                                                        */
/* ------------------------------------------------------------------ */

void tl_ode_dense_init(tl_ode_dense *d)
{
    memset(d, 0, sizeof *d);
}

void tl_ode_dense_free(tl_ode_dense *d)
{
    if (!d)
        return;
    free(d->t);
    free(d->y);
    free(d->f);
    tl_ode_dense_init(d);
}

static int dense_grow(tl_ode_dense *d)
{
    size_t cap = d->cap ? 2 * d->cap : 256;
    double *t = realloc(d->t, cap * sizeof *t);
    if (t)
        d->t = t;
    double *y = t ? realloc(d->y, cap * d->n * sizeof *y) : NULL;
    if (y)
        d->y = y;
    double *f = y ? realloc(d->f, cap * d->n * sizeof *f) : NULL;
    if (!f)
        return -1;
    d->f = f;
    d->cap = cap;
    return 0;
}

/* Keeps the point (run time s, y, dy/ds) in the caller's t and dy/dt;
 * a point at the time of the last one replaces it, one behind it is
 * dropped. */
static tl_status dense_add(ode_run *r, double s, const double *y,
                           const double *yds)
{
    tl_ode_dense *d = r->dense;
    size_t k;
    if (!d)
        return TL_OK;
    k = d->count;
    if (k > 0 && s < r->dir * d->t[k - 1])
        return TL_OK;
    if (k > 0 && d->t[k - 1] == user_t(r, s))
        k--;
    else if (k == d->cap && dense_grow(d) != 0)
        return tl_error_set(r->err, TL_ENOMEM,
                            "out of memory for the dense output");
    d->t[k] = user_t(r, s);
    for (size_t i = 0; i < r->n; i++) {
        d->y[k * r->n + i] = y[i];
        d->f[k * r->n + i] = r->dir * yds[i];
    }
    d->count = k + 1;
    return TL_OK;
}

/* Index i of the stored interval [t_i, t_i+1] holding t (binary search;
 * the times run from t0 towards tmax). */
static size_t dense_find(const tl_ode_dense *d, double t)
{
    double dir = d->t[d->count - 1] >= d->t[0] ? 1.0 : -1.0;
    size_t lo = 0, hi = d->count - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (dir * (t - d->t[mid]) >= 0.0)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

tl_status tl_ode_dense_eval(const tl_ode_dense *d, double t, double *y,
                            tl_error *err)
{
    double a, b, h, th, h00, h10, h01, h11;
    size_t i, n;
    if (!d || d->count < 2 || !y)
        return tl_error_set(err, TL_EINVAL,
                            "the dense output holds no solution");
    a = fmin(d->t[0], d->t[d->count - 1]);
    b = fmax(d->t[0], d->t[d->count - 1]);
    if (!(t >= a && t <= b))
        return tl_error_set(err, TL_EINVAL,
                            "t = %.9g s is outside the integrated interval "
                            "%.9g <= t <= %.9g s", t, a, b);
    i = dense_find(d, t);
    n = d->n;
    /* cubic Hermite on [t_i, t_i+1] from y and dy/dt at both ends */
    h = d->t[i + 1] - d->t[i];
    th = (t - d->t[i]) / h;
    h00 = (1.0 + 2.0 * th) * (1.0 - th) * (1.0 - th);
    h10 = th * (1.0 - th) * (1.0 - th);
    h01 = th * th * (3.0 - 2.0 * th);
    h11 = th * th * (th - 1.0);
    for (size_t k = 0; k < n; k++)
        y[k] = h00 * d->y[i * n + k] + h * h10 * d->f[i * n + k] +
               h01 * d->y[(i + 1) * n + k] + h * h11 * d->f[(i + 1) * n + k];
    return TL_OK;
}

/* Of the events found together, the first terminal one, else the first. */
static int pick_event(const tl_ode_problem *p, const int *found)
{
    int best = -1;
    for (size_t i = 0; i < p->nevents; i++) {
        if (!found[i])
            continue;
        if (best < 0 || (p->events[i].terminal && !p->events[best].terminal))
            best = (int)i;
    }
    return best;
}

static const char *event_name(const tl_ode_problem *p, int i)
{
    const char *nm = p->events[i].name;
    return nm ? nm : "(unnamed)";
}

/* ------------------------------------------------------------------ */
/* CVODE                                                               */
/* ------------------------------------------------------------------ */

typedef struct cv_solver {
    ode_run *r;
    tl_sun sun;          /* the context; CVODE's last error message */
    void *mem;
    N_Vector y, atol;
    SUNMatrix A;
    SUNLinearSolver ls;
    SUNNonlinearSolver nls; /* the fixed-point iteration (opts.functional) */
    int rhs_rc;          /* last nonzero return of the user's rhs */
    int rhs_nonfinite;   /* ... or 1 if it produced Inf/NaN */
    double rhs_t;
    int g_bad;           /* 1 + index of an event returning Inf/NaN */
    double g_t;
    double dense_tn;     /* the last step end kept in the dense output */
    int dense_fail;      /* the dense output could not grow */
    long steps_since;    /* steps since the last output or progress mark */
    long nst_base;       /* steps before the last restart (ReInit resets) */
    int outs_done;       /* the output at tmax is made */
} cv_solver;

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
    cv_solver *cv = ud;
    ode_run *r = cv->r;
    double *yd = N_VGetArrayPointer(ydot);
    int rc;
    if (progress_count(r, t, 1) != TL_OK)
        return -1; /* cancelled: fatal for CVODE, cv_fail says so */
    rc = call_rhs(r, t, N_VGetArrayPointer(y), yd);
    r->nrhs++;
    if (rc == 0 && !all_finite(yd, r->n)) {
        /* fatal: as recoverable, CVODE would creep up to a NaN region
         * with ever smaller steps until max_steps */
        cv->rhs_nonfinite = 1;
        rc = -1;
    } else if (rc != 0) {
        cv->rhs_nonfinite = 0;
    }
    if (rc != 0) {
        cv->rhs_rc = rc;
        cv->rhs_t = user_t(r, t);
    }
    return rc;
}

/* Keeps CVODE's last step end t_n in the dense output: y and dy/ds from
 * its interpolant (CVodeGetDky), which is valid whenever the root
 * functions are called (at t0 and after each step, never inside one). */
static void cv_dense_step(cv_solver *cv)
{
    ode_run *r = cv->r;
    sunrealtype tn = 0.0;
    N_Vector y, yd;
    if (!r->dense || cv->dense_fail ||
        CVodeGetCurrentTime(cv->mem, &tn) != CV_SUCCESS ||
        (r->dense->count > 0 && tn <= cv->dense_tn))
        return;
    y = N_VNew_Serial((sunindextype)r->n, cv->sun.ctx);
    yd = y ? N_VNew_Serial((sunindextype)r->n, cv->sun.ctx) : NULL;
    if (!yd || CVodeGetDky(cv->mem, tn, 0, y) != CV_SUCCESS ||
        CVodeGetDky(cv->mem, tn, 1, yd) != CV_SUCCESS ||
        dense_add(r, tn, N_VGetArrayPointer(y), N_VGetArrayPointer(yd)) !=
            TL_OK)
        cv->dense_fail = 1;
    cv->dense_tn = tn;
    if (yd)
        N_VDestroy(yd);
    if (y)
        N_VDestroy(y);
}

static int cv_roots(sunrealtype t, N_Vector y, sunrealtype *gout, void *ud)
{
    cv_solver *cv = ud;
    const tl_ode_problem *p = cv->r->p;
    const double *yv = N_VGetArrayPointer(y);
    cv_dense_step(cv);
    if (cv->dense_fail)
        return -1;
    cv->r->nev += p->nevents > 0;
    for (size_t i = 0; i < p->nevents; i++) {
        gout[i] = call_g(cv->r, i, t, yv);
        if (!isfinite(gout[i])) {
            cv->g_bad = (int)i + 1;
            cv->g_t = user_t(cv->r, t);
            return -1;
        }
    }
    if (cv->r->dense)
        gout[p->nevents] = 1.0; /* the dense output's probe: never a root */
    return 0;
}

static void cv_free(cv_solver *cv)
{
    if (cv->mem)
        CVodeFree(&cv->mem);
    if (cv->ls)
        SUNLinSolFree(cv->ls);
    if (cv->nls)
        SUNNonlinSolFree(cv->nls);
    if (cv->A)
        SUNMatDestroy(cv->A);
    if (cv->atol)
        N_VDestroy(cv->atol);
    if (cv->y)
        N_VDestroy(cv->y);
    tl_sun_close(&cv->sun);
}

/* The message of a failed CVODE call: the user's function if it caused
 * it, else CVODE's flag name and text; always with t. */
static tl_status cv_fail(cv_solver *cv, int flag, double t)
{
    ode_run *r = cv->r;
    char *name = CVodeGetReturnFlagName(flag);
    const char *nm = name ? name : "CV_UNKNOWN";
    int rhs_flag = flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR ||
                   flag == CV_REPTD_RHSFUNC_ERR ||
                   flag == CV_UNREC_RHSFUNC_ERR;
    tl_status s;
    if (r->cancelled) /* the progress callback, from inside the rhs */
        s = TL_ECANCEL;
    else if (cv->dense_fail)
        s = tl_error_set(r->err, TL_ENOMEM,
                         "out of memory for the dense output");
    else if (flag == CV_RTFUNC_FAIL && cv->g_bad)
        s = tl_error_set(r->err, TL_ESOLVER,
                         "event function '%s' returned a non-finite value "
                         "at t = %.9g s (%s)",
                         event_name(r->p, cv->g_bad - 1), cv->g_t, nm);
    else if (cv->rhs_rc < 0 && cv->rhs_nonfinite)
        s = tl_error_set(r->err, TL_ESOLVER,
                         "right-hand side failed at t = %.9g s (non-finite "
                         "value; %s)", cv->rhs_t, nm);
    else if (cv->rhs_rc < 0)
        s = tl_error_set(r->err, TL_ESOLVER,
                         "right-hand side failed at t = %.9g s (returned "
                         "%d; %s)", cv->rhs_t, cv->rhs_rc, nm);
    else if (rhs_flag)
        s = tl_error_set(r->err, TL_ESOLVER,
                         "right-hand side failed at t = %.9g s (returned "
                         "%d repeatedly; %s)", cv->rhs_t, cv->rhs_rc, nm);
    else if (flag == CV_MEM_FAIL)
        s = tl_error_set(r->err, TL_ENOMEM, "CVODE: out of memory (%s)", nm);
    else
        s = tl_error_set(r->err, TL_ESOLVER, "CVODE failed at t = %.9g s: "
                         "%s: %s", user_t(r, t), nm, cv->sun.msg);
    free(name);
    return s;
}

static int cv_tolerances(cv_solver *cv)
{
    const tl_ode_opts *o = cv->r->o;
    if (!o->atol_v)
        return CVodeSStolerances(cv->mem, o->rtol, o->atol);
    cv->atol = N_VNew_Serial((sunindextype)cv->r->n, cv->sun.ctx);
    if (!cv->atol)
        return CV_MEM_FAIL;
    memcpy(N_VGetArrayPointer(cv->atol), o->atol_v, cv->r->n * sizeof(double));
    return CVodeSVtolerances(cv->mem, o->rtol, cv->atol);
}

static int cv_roots_init(cv_solver *cv)
{
    const tl_ode_problem *p = cv->r->p;
    int dir[TL_ODE_MAXEV + 1] = {0};
    int nroots = (int)p->nevents + (cv->r->dense ? 1 : 0);
    int rc;
    if (nroots == 0)
        return CV_SUCCESS;
    for (size_t i = 0; i < p->nevents; i++)
        dir[i] = p->events[i].direction;
    rc = CVodeRootInit(cv->mem, nroots, cv_roots);
    if (rc == CV_SUCCESS)
        rc = CVodeSetRootDirection(cv->mem, dir);
    if (rc == CV_SUCCESS)
        rc = CVodeSetNoInactiveRootWarn(cv->mem);
    return rc;
}

/* Adams-Moulton with fixed-point (functional) iteration: for a non-stiff
 * problem it converges in one or two right-hand-side evaluations a step
 * and needs no Jacobian (Newton's difference quotients cost n more). */
static int cv_functional(cv_solver *cv)
{
    int rc;
    cv->nls = SUNNonlinSol_FixedPoint(cv->y, 0, cv->sun.ctx);
    if (!cv->nls)
        return CV_MEM_FAIL;
    if ((rc = CVodeSetNonlinearSolver(cv->mem, cv->nls)) != CV_SUCCESS)
        return rc;
    return cv_roots_init(cv);
}

/* Adams-Moulton with Newton iteration over a dense direct solver, or the
 * fixed-point iteration (opts.functional). */
static int cv_configure(cv_solver *cv)
{
    ode_run *r = cv->r;
    int rc;
#if SUNDIALS_VERSION_MAJOR < 7
    if ((rc = CVodeSetErrHandlerFn(cv->mem, tl_sun_errh, &cv->sun)) !=
        CV_SUCCESS)
        return rc;
#endif
    if ((rc = CVodeInit(cv->mem, cv_rhs, r->s0, cv->y)) != CV_SUCCESS ||
        (rc = CVodeSetUserData(cv->mem, cv)) != CV_SUCCESS ||
        (rc = cv_tolerances(cv)) != CV_SUCCESS ||
        (rc = CVodeSetMaxNumSteps(cv->mem, r->o->max_steps)) != CV_SUCCESS ||
        (rc = CVodeSetStopTime(cv->mem, r->s1)) != CV_SUCCESS)
        return rc;
    if (r->o->max_step > 0.0 &&
        (rc = CVodeSetMaxStep(cv->mem, r->o->max_step)) != CV_SUCCESS)
        return rc;
    if (r->o->functional)
        return cv_functional(cv);
    cv->A = SUNDenseMatrix((sunindextype)r->n, (sunindextype)r->n,
                           cv->sun.ctx);
    cv->ls = cv->A ? SUNLinSol_Dense(cv->y, cv->A, cv->sun.ctx) : NULL;
    if (!cv->ls)
        return CV_MEM_FAIL;
    if ((rc = CVodeSetLinearSolver(cv->mem, cv->ls, cv->A)) != CV_SUCCESS)
        return rc;
    return cv_roots_init(cv);
}

static tl_status cv_create(cv_solver *cv)
{
    ode_run *r = cv->r;
    int rc;
    if (tl_sun_open(&cv->sun) != 0)
        goto nomem;
    cv->y = N_VNew_Serial((sunindextype)r->n, cv->sun.ctx);
    if (!cv->y)
        goto nomem;
    memcpy(N_VGetArrayPointer(cv->y), r->p->y0, r->n * sizeof(double));
    cv->mem = CVodeCreate(CV_ADAMS, cv->sun.ctx);
    if (!cv->mem)
        goto nomem;
    rc = cv_configure(cv);
    if (rc != CV_SUCCESS)
        return cv_fail(cv, rc, r->s0);
    return TL_OK;
nomem:
    return tl_error_set(r->err, TL_ENOMEM, "CVODE: out of memory");
}

/* The next output time or progress mark: CVODE's first step (and the
 * first after a restart) is chosen for it (cvHin: a tenth of the way). */
static double cv_next_stop(const ode_run *r)
{
    double t_out = out_time(r, r->k_out), t_prog = prog_time(r, r->j_prog);
    return t_prog < t_out - coinc_tol(t_out) ? t_prog : t_out;
}

static double cv_tol(cv_solver *cv, double t)
{
    sunrealtype h = 0.0;
    CVodeGetLastStep(cv->mem, &h);
    return coinc_tol(t) + 256.0 * DBL_EPSILON * fabs(h);
}

/* Has one of the events found a kink in the rhs (restart)? */
static int cv_restart_due(const ode_run *r, const int *found)
{
    for (size_t i = 0; i < r->p->nevents; i++)
        if (found[i] && (r->o->restart >> i & 1u))
            return 1;
    return 0;
}

/* Restarts CVODE at the event t, from the state there: its multistep
 * history holds the rhs from before the kink, and stepping over the kink
 * with it costs error and rejected steps (CVODE's guide, "reinit at a
 * discontinuity"). The root functions stay; one exactly zero at the new
 * start is inactive until it leaves zero. */
static tl_status cv_restart(cv_solver *cv, double t)
{
    long nst = 0;
    CVodeGetNumSteps(cv->mem, &nst);
    cv->nst_base += nst;
    int rc = CVodeReInit(cv->mem, t, cv->y);
    return rc == CV_SUCCESS ? TL_OK : cv_fail(cv, rc, t);
}

static tl_status cv_root(cv_solver *cv, double t, double t_out)
{
    ode_run *r = cv->r;
    int found[TL_ODE_MAXEV + 1] = {0};
    double tol = cv_tol(cv, t);
    int ev;
    tl_status s;
    if (CVodeGetRootInfo(cv->mem, found) != CV_SUCCESS ||
        (ev = pick_event(r->p, found)) < 0)
        return TL_OK;
    if ((s = emit_event(r, t, r->y, ev, tol)) != TL_OK)
        return s;
    if (fabs(t - t_out) <= tol) {
        r->k_out++; /* this sample stands for the output at t_out */
        cv->outs_done = t_out >= r->s1;
    }
    if (r->p->events[ev].terminal)
        r->stop_event = ev;
    else if (cv_restart_due(r, found))
        return cv_restart(cv, t);
    return TL_OK;
}

/* The steps taken, over the restarts. */
static void cv_nsteps(cv_solver *cv)
{
    long nst = 0;
    CVodeGetNumSteps(cv->mem, &nst);
    cv->r->nsteps = cv->nst_base + nst;
}

/* The regular outputs up to t, where CVode has just returned: from its
 * interpolant over the last step (CVodeGetDky: the numbers CV_NORMAL to
 * each output time would give, without a stop and a root check there).
 * At a root, the output within tol of t is left to the event's sample. */
static tl_status cv_outputs(cv_solver *cv, double t, int at_root)
{
    ode_run *r = cv->r;
    double tol = cv_tol(cv, t);
    double yo[TL_ODE_MAXN];
    N_Vector v = N_VMake_Serial((sunindextype)r->n, yo, cv->sun.ctx);
    tl_status s = v ? TL_OK : tl_error_set(r->err, TL_ENOMEM, "CVODE: out of memory");
    while (s == TL_OK && !cv->outs_done) {
        double t_out = out_time(r, r->k_out);
        if (t_out > t + tol || (at_root && fabs(t_out - t) <= tol))
            break;
        if (t_out >= t - tol)
            s = emit_regular(r, t, r->y, tol); /* the state at t itself */
        else if (CVodeGetDky(cv->mem, t_out, 0, v) == CV_SUCCESS)
            s = emit_regular(r, t_out, yo, tol);
        else
            s = cv_fail(cv, CV_BAD_T, t_out);
        r->k_out++;
        cv->steps_since = 0;
        cv->outs_done = t_out >= r->s1;
    }
    if (v)
        N_VDestroy(v);
    return s;
}

/* CVODE's mxstep, counted here: one-step mode takes one step a call, so
 * max_steps bounds the steps between two outputs or progress marks. */
static tl_status cv_count_step(cv_solver *cv, double t)
{
    ode_run *r = cv->r;
    long j = r->j_prog;
    tl_status s = TL_OK;
    /* a step may pass several marks: one report for each, at the mark (as
     * when CVODE stopped there) */
    while (s == TL_OK && r->j_prog < PROGRESS_MARKS &&
           prog_time(r, r->j_prog + 1) <= t + coinc_tol(t))
        s = progress_report(r, prog_time(r, r->j_prog++));
    if (s == TL_OK)
        s = progress_check(r, t);
    if (r->j_prog != j)
        cv->steps_since = 0;
    if (s == TL_OK && ++cv->steps_since > r->o->max_steps) {
        snprintf(cv->sun.msg, sizeof cv->sun.msg,
                 "At t = %.9g, mxstep steps taken before reaching tout.", user_t(r, t));
        return cv_fail(cv, CV_TOO_MUCH_WORK, t);
    }
    return s;
}

/* CVode to each stop in turn (CV_NORMAL); *done set at tmax or a
 * terminal event. The problems that did not ask for the fixed-point
 * iteration keep this path, and so their numbers of before. */
static tl_status cv_advance_normal(cv_solver *cv, int *done)
{
    ode_run *r = cv->r;
    double t_out = out_time(r, r->k_out);
    double tout = cv_next_stop(r);
    sunrealtype t = r->t;
    int flag = CVode(cv->mem, tout, cv->y, &t, CV_NORMAL);
    tl_status s;
    cv_nsteps(cv);
    if (flag < 0)
        return cv_fail(cv, flag, t);
    set_state(r, t, N_VGetArrayPointer(cv->y));
    if (flag == CV_ROOT_RETURN) {
        s = cv_root(cv, t, t_out);
        *done = r->stop_event >= 0 || t >= r->s1 - cv_tol(cv, t);
        /* also moves the progress mark past t: the next stop is ahead */
        return s != TL_OK || *done ? s : progress_check(r, t);
    }
    if (tout == t_out) {
        if ((s = emit_regular(r, t, r->y, cv_tol(cv, t))) != TL_OK)
            return s;
        r->k_out++;
    }
    *done = t >= r->s1;
    return progress_check(r, t);
}

/* One CVODE step (CV_ONE_STEP), or up to the next root in it; the
 * outputs it passed; *done set at tmax or a terminal event. */
static tl_status cv_advance(cv_solver *cv, int *done)
{
    ode_run *r = cv->r;
    sunrealtype t = r->t;
    int flag = CVode(cv->mem, r->s1, cv->y, &t, CV_ONE_STEP);
    tl_status s;
    cv_nsteps(cv);
    if (flag < 0)
        return cv_fail(cv, flag, t);
    set_state(r, t, N_VGetArrayPointer(cv->y));
    if (flag == CV_ROOT_RETURN) {
        double t_out = out_time(r, r->k_out);
        if ((s = cv_outputs(cv, t, 1)) != TL_OK || (s = cv_root(cv, t, t_out)) != TL_OK)
            return s;
        *done = r->stop_event >= 0 || t >= r->s1 - cv_tol(cv, t);
        /* the marks the step passed before the root: reported even at the
         * end (CV_NORMAL used to stop at each) */
        return cv_count_step(cv, t);
    }
    if (flag == CV_TSTOP_RETURN || t >= r->s1)
        set_state(r, r->s1, N_VGetArrayPointer(cv->y));
    if ((s = cv_outputs(cv, r->t, 0)) != TL_OK)
        return s;
    *done = r->t >= r->s1;
    return cv_count_step(cv, r->t);
}

static tl_status solve_cvode(ode_run *r)
{
    cv_solver cv = {.r = r};
    tl_status s = cv_create(&cv);
    int done = 0;
    while (s == TL_OK && !done)
        s = r->o->functional ? cv_advance(&cv, &done) : cv_advance_normal(&cv, &done);
    if (cv.mem)
        cv_nsteps(&cv);
    cv_free(&cv);
    return s;
}

/* ------------------------------------------------------------------ */
/* The book's fixed-step RK4                                           */
/* ------------------------------------------------------------------ */

typedef struct rk4_solver {
    ode_run *r;
    double h;                 /* the fixed step */
    long j;                   /* grid index: s0 + j h <= s */
    double g[TL_ODE_MAXEV];   /* event functions at the current state */
    double k1[TL_ODE_MAXN];   /* f(t, y) at the start of the step */
} rk4_solver;

static tl_status rk4_rhs(ode_run *r, double t, const double *y, double *yd)
{
    int rc = call_rhs(r, t, y, yd);
    r->nrhs++;
    if (rc != 0)
        return tl_error_set(r->err, TL_ESOLVER,
                            "right-hand side failed at t = %.9g s (returned "
                            "%d; fixed-step RK4 cannot retry)", user_t(r, t),
                            rc);
    if (!all_finite(yd, r->n))
        return tl_error_set(r->err, TL_ESOLVER,
                            "right-hand side failed at t = %.9g s "
                            "(non-finite value)", user_t(r, t));
    return progress_count(r, t, 1);
}

static void axpy(size_t n, double a, const double *x, const double *y,
                 double *out)
{
    for (size_t i = 0; i < n; i++)
        out[i] = y[i] + a * x[i];
}

/* One classical RK4 step of length h from (t, y), k1 = f(t, y) given. */
static tl_status rk4_advance(ode_run *r, double t, const double *y,
                             const double *k1, double h, double *out)
{
    double k2[TL_ODE_MAXN], k3[TL_ODE_MAXN], k4[TL_ODE_MAXN];
    double tmp[TL_ODE_MAXN] = {0}; /* {0}: for -Wmaybe-uninitialized */
    size_t n = r->n;
    tl_status s;
    axpy(n, 0.5 * h, k1, y, tmp);
    if ((s = rk4_rhs(r, t + 0.5 * h, tmp, k2)) != TL_OK)
        return s;
    axpy(n, 0.5 * h, k2, y, tmp);
    if ((s = rk4_rhs(r, t + 0.5 * h, tmp, k3)) != TL_OK)
        return s;
    axpy(n, h, k3, y, tmp);
    if ((s = rk4_rhs(r, t + h, tmp, k4)) != TL_OK)
        return s;
    for (size_t i = 0; i < n; i++)
        out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    return TL_OK;
}

static tl_status event_g(ode_run *r, size_t i, double t, const double *y,
                         double *g)
{
    *g = call_g(r, i, t, y);
    if (!isfinite(*g))
        return tl_error_set(r->err, TL_ESOLVER,
                            "event function '%s' returned a non-finite "
                            "value at t = %.9g s", event_name(r->p, (int)i),
                            user_t(r, t));
    return TL_OK;
}

static tl_status events_eval(ode_run *r, double t, const double *y, double *g)
{
    tl_status s = TL_OK;
    r->nev += r->p->nevents > 0;
    for (size_t i = 0; i < r->p->nevents && s == TL_OK; i++)
        s = event_g(r, i, t, y, &g[i]);
    return s;
}

/* Has g gone from g0 to g1 through zero in the event's direction? A g0 of
 * exactly zero is an inactive event (as CVODE at t0). */
static int crossed(int dir, double g0, double g1)
{
    if (g0 < 0.0)
        return dir >= 0 && g1 >= 0.0;
    if (g0 > 0.0)
        return dir <= 0 && g1 <= 0.0;
    return 0;
}

/* A bracket [a, b] of step lengths from the step start: event i has not
 * crossed at a, has crossed at b (state yb). */
typedef struct bracket {
    double a, b, ga, gb;
    double yb[TL_ODE_MAXN];
} bracket;

/* RK4 events are located to this accuracy in t. */
static double locate_tol(double t)
{
    return 1e-12 * fmax(1.0, fabs(t));
}

static double locate_trial(const bracket *br, int bisect)
{
    double m = br->b - br->gb * (br->b - br->a) / (br->gb - br->ga);
    if (bisect || !(m > br->a && m < br->b))
        m = 0.5 * (br->a + br->b);
    return m;
}

/* Locates event i in the step from (t, y) of length br->b by the Illinois
 * method on shortened RK4 steps, to |b - a| < 1e-12 max(1, |t|). */
static tl_status rk4_locate(rk4_solver *k, size_t i, double g0, bracket *br)
{
    ode_run *r = k->r;
    int dir = r->p->events[i].direction, side = 0;
    double w2 = INFINITY, w1 = INFINITY, ym[TL_ODE_MAXN], gm;
    tl_status s;
    for (int it = 0; it < RK4_LOCATE_MAXIT && br->gb != 0.0 &&
                     br->b - br->a > locate_tol(r->t + br->b);
         it++) {
        double m = locate_trial(br, br->b - br->a > 0.5 * w2);
        w2 = w1;
        w1 = br->b - br->a;
        r->nev++;
        if ((s = rk4_advance(r, r->t, r->y, k->k1, m, ym)) != TL_OK ||
            (s = event_g(r, i, r->t + m, ym, &gm)) != TL_OK)
            return s;
        if (crossed(dir, g0, gm)) {
            br->b = m, br->gb = gm;
            memcpy(br->yb, ym, r->n * sizeof *ym);
            if (side == 1)
                br->ga *= 0.5;
            side = 1;
        } else {
            br->a = m, br->ga = gm;
            if (side == -1)
                br->gb *= 0.5;
            side = -1;
        }
    }
    return TL_OK;
}

/* The earliest event crossing in the step to (t + h, y1, g1), if any:
 * *ev its index (-1: none), *tau its step length and ye its state. */
static tl_status rk4_find_event(rk4_solver *k, double h, const double *y1,
                                const double *g1, int *ev, double *tau,
                                double *ye, int *group)
{
    ode_run *r = k->r;
    double taus[TL_ODE_MAXEV] = {0};
    int found[TL_ODE_MAXEV] = {0};
    tl_status s;
    *ev = -1;
    *tau = h;
    for (size_t i = 0; i < r->p->nevents; i++) {
        bracket br = {.a = 0.0, .b = h, .ga = k->g[i], .gb = g1[i]};
        if (!crossed(r->p->events[i].direction, k->g[i], g1[i]))
            continue;
        memcpy(br.yb, y1, r->n * sizeof *y1);
        if ((s = rk4_locate(k, i, k->g[i], &br)) != TL_OK)
            return s;
        if (h - br.b <= locate_tol(r->t + h)) /* on the step's end */
            br.b = h, memcpy(br.yb, y1, r->n * sizeof *y1);
        found[i] = 1;
        taus[i] = br.b;
        if (br.b < *tau || *ev < 0) {
            *ev = (int)i, *tau = br.b;
            memcpy(ye, br.yb, r->n * sizeof *ye);
        }
    }
    for (size_t i = 0; i < r->p->nevents; i++)
        group[i] = found[i] && taus[i] - *tau <= coinc_tol(r->t + *tau);
    if (*ev >= 0)
        *ev = pick_event(r->p, group);
    return TL_OK;
}

/* After an event: g at the new point; events reported together that have
 * not quite crossed there are made inactive (no second firing). */
static tl_status rk4_event_state(rk4_solver *k, const int *group)
{
    ode_run *r = k->r;
    double g[TL_ODE_MAXEV];
    tl_status s = events_eval(r, r->t, r->y, g);
    for (size_t i = 0; s == TL_OK && i < r->p->nevents; i++) {
        int dir = r->p->events[i].direction;
        k->g[i] = group[i] && !crossed(dir, k->g[i], g[i]) ? 0.0 : g[i];
    }
    return s;
}

/* One step (possibly shortened by an event) from the current state to
 * target; *ev is the event that ended it, or -1. */
static tl_status rk4_step(rk4_solver *k, double target, int *ev)
{
    ode_run *r = k->r;
    double h = target - r->t, tau;
    double y1[TL_ODE_MAXN], ye[TL_ODE_MAXN], g1[TL_ODE_MAXEV];
    int group[TL_ODE_MAXEV];
    tl_status s;
    if ((s = rk4_rhs(r, r->t, r->y, k->k1)) != TL_OK ||
        (s = dense_add(r, r->t, r->y, k->k1)) != TL_OK ||
        (s = rk4_advance(r, r->t, r->y, k->k1, h, y1)) != TL_OK ||
        (s = events_eval(r, target, y1, g1)) != TL_OK ||
        (s = rk4_find_event(k, h, y1, g1, ev, &tau, ye, group)) != TL_OK)
        return s;
    r->nsteps++;
    if (*ev < 0) {
        set_state(r, target, y1);
        memcpy(k->g, g1, r->p->nevents * sizeof *g1);
        return TL_OK;
    }
    set_state(r, tau == h ? target : r->t + tau, ye);
    return rk4_event_state(k, group);
}

/* The end of the next step: the next grid point t0 + (j+1) h, or an
 * output time or tmax if that comes first (shortened step); points
 * closer than 1e-9 h are the same point. */
static double rk4_target(const rk4_solver *k, double t_out)
{
    const ode_run *r = k->r;
    double snap = 1e-9 * k->h;
    double target = r->s0 + (double)(k->j + 1) * k->h;
    if (t_out <= target + snap)
        target = t_out;
    if (r->s1 <= target + snap)
        target = r->s1;
    return target;
}

static tl_status rk4_advance_run(rk4_solver *k, int *done)
{
    ode_run *r = k->r;
    double t_out = out_time(r, r->k_out);
    double t_grid = r->s0 + (double)(k->j + 1) * k->h;
    double target = rk4_target(k, t_out);
    double tol;
    int ev;
    tl_status s = rk4_step(k, target, &ev);
    if (s != TL_OK)
        return s;
    tol = coinc_tol(r->t);
    if (ev >= 0) {
        if ((s = emit_event(r, r->t, r->y, ev, tol)) != TL_OK)
            return s;
        if (r->p->events[ev].terminal)
            r->stop_event = ev;
    }
    if (fabs(r->t - t_out) <= tol) {
        if (ev < 0 && (s = emit_regular(r, r->t, r->y, tol)) != TL_OK)
            return s;
        r->k_out++;
    }
    if (t_grid <= r->t + 1e-9 * k->h)
        k->j++;
    *done = r->stop_event >= 0 || r->t >= r->s1;
    return progress_check(r, r->t);
}

static tl_status solve_rk4(ode_run *r)
{
    rk4_solver k = {.r = r, .h = r->o->rk4_step, .j = 0};
    int done = 0;
    tl_status s = events_eval(r, r->t, r->y, k.g);
    while (s == TL_OK && !done)
        s = rk4_advance_run(&k, &done);
    return s;
}

/* ------------------------------------------------------------------ */
/* The entry point                                                     */
/* ------------------------------------------------------------------ */

/* The dense output reaches the end point: its last point, with f there
 * (RK4 keeps the start of each step; CVODE's last step may end beyond a
 * terminal event, and then the dense output covers that step whole). */
static tl_status dense_end(ode_run *r)
{
    double yd[TL_ODE_MAXN];
    tl_ode_dense *d = r->dense;
    int rc;
    if (!d || (d->count > 0 && r->dir * d->t[d->count - 1] >= r->t))
        return TL_OK;
    rc = call_rhs(r, r->t, r->y, yd);
    r->nrhs++;
    if (rc != 0 || !all_finite(yd, r->n))
        return tl_error_set(r->err, TL_ESOLVER,
                            "right-hand side failed at the end t = %.9g s "
                            "(for the dense output)", user_t(r, r->t));
    return dense_add(r, r->t, r->y, yd);
}

static void fill_report(const ode_run *r, tl_ode_report *rep)
{
    if (!rep)
        return;
    memset(rep, 0, sizeof *rep);
    rep->t_end = user_t(r, r->t);
    memcpy(rep->y_end, r->y, r->n * sizeof *r->y);
    rep->stop_event = r->stop_event;
    rep->nsteps = r->nsteps;
    rep->nrhs = r->nrhs;
    rep->nevents = r->nev;
}

tl_status tl_ode_solve(const tl_ode_problem *prob, const tl_ode_opts *opts,
                       tl_ode_report *rep, tl_error *err)
{
    tl_ode_opts defaults;
    ode_run r = {.p = prob, .err = err, .k_out = 1, .j_prog = 1,
                 .stop_event = -1};
    tl_status s;
    if (!opts) {
        tl_ode_opts_default(&defaults);
        opts = &defaults;
    }
    r.o = opts;
    tl_error_clear(err);
    if (rep) {
        memset(rep, 0, sizeof *rep);
        rep->stop_event = -1;
    }
    if ((s = check_problem(prob, err)) != TL_OK ||
        (s = check_opts(opts, prob, err)) != TL_OK)
        return s;
    r.n = prob->n;
    r.dir = prob->tmax > prob->t0 ? 1.0 : -1.0;
    r.s0 = r.dir * prob->t0;
    r.s1 = r.dir * prob->tmax;
    r.span = r.s1 - r.s0;
    r.prog = (tl_progress){opts->progress, opts->progress_ctx};
    if ((r.dense = opts->dense) != NULL) {
        tl_ode_dense_free(r.dense);
        r.dense->n = prob->n;
    }
    set_state(&r, r.s0, prob->y0);
    if ((s = emit_regular(&r, r.t, r.y, 0.0)) == TL_OK)
        s = opts->method == TL_ODE_RK4 ? solve_rk4(&r) : solve_cvode(&r);
    if (s == TL_OK)
        s = dense_end(&r);
    if (s == TL_OK) {
        s = emit_flush(&r);
    } else if (s == TL_ESOLVER) {
        r.err = NULL; /* the held-back sample is valid: pass it on, but */
        emit_flush(&r); /* keep the solver's message */
    }
    fill_report(&r, rep);
    return s;
}
