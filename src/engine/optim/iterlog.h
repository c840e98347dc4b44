/* trajlab: the iteration log that every method of chapter 5 keeps.
 *
 * One accepted iterate is one call of tl_iterlog_record: one row of the
 * iteration history (the series columns tl_iterlog_cols: iteration,
 * functional, constraint violation, step, elapsed seconds), one call of
 * the front end's iterate hook and one progress report. The log also
 * keeps which iterate was the best (the smallest merit: the functional
 * plus the violation, as the method defines it), so that a method stopped
 * by the user hands back its best iterate, never a worse one.
 *
 * Stopping: a nonzero answer of the iterate hook or of the progress
 * callback sets stop (TL_ITERLOG_USER). The methods also pass
 * tl_iterlog_inner_progress to their ODE solves, so that Esc during a long
 * forward pass stops the method within one progress report, not at the
 * next iterate.
 */
#ifndef TL_OPTIM_ITERLOG_H
#define TL_OPTIM_ITERLOG_H

#include <stddef.h>

#include "progress.h"
#include "series.h"
#include "status.h"

enum { TL_IL_ITER, TL_IL_FUNCTIONAL, TL_IL_VIOLATION, TL_IL_STEP, TL_IL_ELAPSED, TL_IL_N };
extern const tl_column tl_iterlog_cols[TL_IL_N];

enum { TL_ITERLOG_RUN = 0, TL_ITERLOG_USER = 1, TL_ITERLOG_NOMEM = 2 };

typedef struct tl_iterlog {
    tl_series *history;   /* columns tl_iterlog_cols, or NULL (not owned) */
    tl_progress progress; /* fraction unknown (-1), iteration, functional */
    tl_iter_fn iterate;   /* may be NULL; called with progress.ctx */
    tl_clock_fn clock;    /* may be NULL: elapsed is NAN */
    double t_start;
    long iter;            /* iterates recorded so far */
    long best_iter;       /* the best iterate's number (-1: none yet) */
    double best_merit;
    int stop;             /* TL_ITERLOG_USER or TL_ITERLOG_NOMEM: stop now */
} tl_iterlog;

/* A log writing into history (may be NULL), reporting to progress/iterate
 * (may be NULL) and timed by clock (may be NULL). */
void tl_iterlog_init(tl_iterlog *l, tl_series *history, tl_progress_fn progress,
                     void *ctx, tl_iter_fn iterate, tl_clock_fn clock);

/* Seconds since init (NAN without a clock). */
double tl_iterlog_elapsed(const tl_iterlog *l);

/* Records an iterate with its functional, violation (NAN: none) and step
 * (NAN: the first). merit decides the best iterate. Returns 1 when this
 * iterate is the best so far, 0 when not; check l->stop afterwards. */
int tl_iterlog_record(tl_iterlog *l, double functional, double violation, double step,
                      double merit);

/* A tl_progress_fn for the ODE solves inside an iteration (ctx: the log):
 * passes the last functional on with fraction -1 and stops the solve when
 * the front end asks (l->stop = TL_ITERLOG_USER). */
int tl_iterlog_inner_progress(void *ctx, double fraction, long steps, double functional);

/* Fills res-like counters: whether the log was stopped by the user. */
static inline int tl_iterlog_user_stopped(const tl_iterlog *l)
{
    return l->stop == TL_ITERLOG_USER;
}

#endif
