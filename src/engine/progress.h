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

#endif
