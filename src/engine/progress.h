/* trajlab: progress reports from a running computation.
 *
 * Kept apart from the problem descriptor so that the numerical layers
 * (ode, nlsolve, optim) report progress without knowing about problems. */
#ifndef TL_PROGRESS_H
#define TL_PROGRESS_H

/* Progress report: fraction in [0, 1] (or < 0 if unknown), the iteration
 * number and the current value of the functional (NAN if none). Returns
 * nonzero to ask the run to stop (it then ends with TL_ECANCEL). The
 * engine calls it often (every few hundred steps at most); the front end
 * decides, by its own clock, when to redraw or poll the keyboard. */
typedef int (*tl_progress_fn)(void *ctx, double fraction, long iteration,
                              double functional);

typedef struct tl_progress {
    tl_progress_fn fn; /* may be NULL */
    void *ctx;
} tl_progress;

/* Calls p->fn when set; returns its answer (0 when there is none). */
static inline int tl_progress_report(const tl_progress *p, double fraction, long iteration,
                                     double functional)
{
    return p && p->fn ? p->fn(p->ctx, fraction, iteration, functional) : 0;
}

/* One iteration of an optimisation method, as the front ends show it live
 * (the iteration number, the functional, the constraint violation, the
 * step from the previous iterate, the seconds since the method started)
 * and as a row of the iteration history (optim/iterlog.h). */
typedef struct tl_iter_info {
    long iteration;
    double functional;
    double violation; /* 0 when the constraints hold (NAN: none) */
    double step;      /* NAN at the first iterate */
    double elapsed;   /* s, by the run's clock (NAN without one) */
} tl_iter_info;

/* Called with every iterate of a method; nonzero asks the method to stop
 * and keep its best iterate (the result is then marked interrupted). */
typedef int (*tl_iter_fn)(void *ctx, const tl_iter_info *it);

/* Seconds on a monotonic clock, given by the front end (the engine reads
 * no clock of its own). */
typedef double (*tl_clock_fn)(void);

#endif
