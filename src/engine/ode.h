/* trajlab: ODE integration with output sampling and events.
 *
 * Two methods behind one interface: CVODE (BDF/Adams with error control
 * and root finding; the default) and the book's fixed-step classical RK4
 * (LAB 5 uses dt = 1 s). The caller's sample() is called at t0, at every
 * multiple of out_step after t0, at each event, and at the end. Both
 * integrate forwards (tmax > t0) or backwards (tmax < t0), and can keep
 * the solution (dense output) to be evaluated at any t of the interval,
 * e.g. by an adjoint system integrated backwards on a forward solution.
 *
 * Details of the contract (src/engine/ode.c):
 *  - Backwards, everything below holds with time read in the direction of
 *    integration: samples at t0 - k out_step in decreasing t, an event's
 *    direction +1 meaning g rising as the integration proceeds (so
 *    falling in t), RK4 steps on the grid t0 - j rk4_step.
 *  - Regular samples are at exactly t0 + k out_step (an output within
 *    1e-9 out_step of tmax is made at tmax). Samples come in time order
 *    without duplicates: an event within 4e-12 max(1, |t|) of an output
 *    time is one sample, at the event time, with the event index.
 *  - Events found together: one sample, with the first terminal event of
 *    them, else the first. An event whose g is exactly 0 at t0 does not
 *    fire there (nor again at the point where it was just reported).
 *  - progress() gets (ctx, (t - t0)/(tmax - t0), steps so far, NAN), the
 *    fraction never decreasing: at every 1% of [t0, tmax] and also after
 *    every 256 right-hand-side evaluations, so that a cancel (a nonzero
 *    return: TL_ECANCEL) is seen at once. CVODE takes one step at a time
 *    and interpolates the outputs inside each step (no stop, no restart
 *    there); max_steps counts CVODE steps between two outputs or 1% marks.
 *  - Dense output (opts.dense): the solution at every step end (CVODE's
 *    internal steps, taken from its interpolant; RK4's steps), with
 *    dy/dt there; tl_ode_dense_eval interpolates between them by cubic
 *    Hermite interpolation (error O(h^4) for a step h). Asking for it
 *    does not change the integration.
 *  - RK4: steps of rk4_step on the grid t0 + j rk4_step, shortened to land
 *    on output times and tmax; an event is located on a shortened RK4 step
 *    to 1e-12 max(1, |t|). A nonzero rhs return or a non-finite ydot is a
 *    failure (a fixed step cannot retry); with CVODE a non-finite ydot is
 *    fatal as well, a positive return makes CVODE retry.
 *  - On failure the report holds the last good state, and the samples
 *    before the failure have been passed on.
 */
#ifndef TL_ODE_H
#define TL_ODE_H

#include <stddef.h>

#include "progress.h"
#include "status.h"

#define TL_ODE_MAXN 32
#define TL_ODE_MAXEV 8

/* dy/dt = f(t, y). Returns 0 on success, > 0 for a recoverable failure
 * (the solver retries with a smaller step), < 0 for a fatal one. */
typedef int (*tl_rhs_fn)(double t, const double *y, double *ydot, void *user);

/* Event function g(t, y): an event happens where g crosses zero. */
typedef double (*tl_event_fn)(double t, const double *y, void *user);

typedef struct tl_event {
    const char *name;  /* "altitude reaches h_k" */
    tl_event_fn g;
    int direction;     /* +1: g rising only, -1: falling only, 0: both */
    int terminal;      /* 1: stop the integration there */
} tl_event;

/* Called for every output point. event is -1 for a regular sample, or the
 * index of the event that happened at t. Nonzero return stops the run
 * with TL_ECANCEL. */
typedef int (*tl_sample_fn)(double t, const double *y, int event, void *ctx);

typedef enum tl_ode_method { TL_ODE_CVODE = 0, TL_ODE_RK4 } tl_ode_method;

/* The solution kept by a run for evaluation at any t of [t0, t_end]:
 * count points in the order of integration. Owned by the caller:
 * tl_ode_dense_init before the first run, tl_ode_dense_free after the
 * last (a run replaces what it held). */
typedef struct tl_ode_dense {
    size_t n;          /* state dimension */
    size_t count, cap;
    double *t;         /* count times, from t0 towards tmax */
    double *y;         /* count x n states */
    double *f;         /* count x n derivatives dy/dt */
} tl_ode_dense;

void tl_ode_dense_init(tl_ode_dense *d);
void tl_ode_dense_free(tl_ode_dense *d);

/* y(t) for t between the first and last point kept; TL_EINVAL (naming
 * the interval) outside it or when nothing is kept. */
tl_status tl_ode_dense_eval(const tl_ode_dense *d, double t, double *y,
                            tl_error *err);

typedef struct tl_ode_opts {
    tl_ode_method method;
    double rtol;      /* CVODE relative tolerance (default 1e-10) */
    double atol;      /* CVODE absolute tolerance, scalar (default 1e-10) */
    const double *atol_v; /* optional per-component absolute tolerances */
    double rk4_step;  /* RK4 fixed step, s (default 1) */
    double out_step;  /* sampling interval; <= 0: sample only t0, events, end */
    double max_step;  /* CVODE maximum step; 0: no limit */
    long max_steps;   /* CVODE internal steps between outputs (default 100000) */
    int functional;   /* CVODE: 1 = Adams with fixed-point (functional)
                         iteration, no Jacobian (non-stiff problems);
                         0 = Newton over a dense solver (default) */
    unsigned restart; /* CVODE: bit i set = the rhs has a kink at event i (a
                         switch inside the model): CVODE restarts there
                         instead of stepping over it with the history of
                         before (RK4 ends its step there anyway) */
    tl_progress_fn progress; /* optional; called with (t - t0)/(tmax - t0) */
    void *progress_ctx;
    tl_ode_dense *dense;     /* optional: filled with the solution */
} tl_ode_opts;

/* Fills opts with the defaults above. */
void tl_ode_opts_default(tl_ode_opts *opts);

typedef struct tl_ode_problem {
    size_t n;           /* state dimension, 1..TL_ODE_MAXN */
    double t0, tmax;    /* integrate from t0 to tmax (tmax < t0: backwards) */
    const double *y0;
    tl_rhs_fn rhs;
    void *user;         /* passed to rhs and the event functions */
    const tl_event *events;
    size_t nevents;     /* 0..TL_ODE_MAXEV */
    tl_sample_fn sample;
    void *sample_ctx;
} tl_ode_problem;

typedef struct tl_ode_report {
    double t_end;            /* where the integration stopped */
    double y_end[TL_ODE_MAXN];
    int stop_event;          /* index of the terminal event, -1 if tmax reached */
    long nsteps;             /* internal steps taken */
    long nrhs;               /* right-hand-side evaluations */
    long nevents;            /* evaluations of the event functions (each
                                one: all of them at one point) */
} tl_ode_report;

/* Integrates; TL_OK when tmax or a terminal event is reached. Solver
 * failures return TL_ESOLVER with CVODE's reason in err. */
tl_status tl_ode_solve(const tl_ode_problem *prob, const tl_ode_opts *opts,
                       tl_ode_report *rep, tl_error *err);

#endif
