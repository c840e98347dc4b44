/* trajlab: the iteration log of chapter 5's methods (see iterlog.h). */
#include "optim/iterlog.h"

#include <math.h>

const tl_column tl_iterlog_cols[TL_IL_N] = {
    [TL_IL_ITER] = {"iter", "iteration", "", 1.0},
    [TL_IL_FUNCTIONAL] = {"functional", "functional J", "", 1.0},
    [TL_IL_VIOLATION] = {"violation", "constraint violation (0: met)", "", 1.0},
    [TL_IL_STEP] = {"step", "step from the previous iterate", "", 1.0},
    [TL_IL_ELAPSED] = {"elapsed", "time since the start", "s", 1.0},
};

void tl_iterlog_init(tl_iterlog *l, tl_series *history, tl_progress_fn progress,
                     void *ctx, tl_iter_fn iterate, tl_clock_fn clock)
{
    *l = (tl_iterlog){.history = history,
                      .progress = {progress, ctx},
                      .iterate = iterate,
                      .clock = clock,
                      .best_iter = -1,
                      .best_merit = INFINITY};
    l->t_start = clock ? clock() : NAN;
}

double tl_iterlog_elapsed(const tl_iterlog *l)
{
    return l->clock ? l->clock() - l->t_start : NAN;
}

int tl_iterlog_record(tl_iterlog *l, double functional, double violation, double step,
                      double merit)
{
    tl_iter_info it = {l->iter, functional, violation, step, tl_iterlog_elapsed(l)};
    int best = merit < l->best_merit || l->best_iter < 0;
    if (best) {
        l->best_merit = merit;
        l->best_iter = l->iter;
    }
    l->iter++;
    if (l->history) {
        double row[TL_IL_N] = {(double)it.iteration, functional, violation, step, it.elapsed};
        if (tl_series_append(l->history, row) != TL_OK)
            l->stop = TL_ITERLOG_NOMEM;
    }
    if (l->iterate && l->iterate(l->progress.ctx, &it) && !l->stop)
        l->stop = TL_ITERLOG_USER;
    if (tl_progress_report(&l->progress, -1, it.iteration, functional) && !l->stop)
        l->stop = TL_ITERLOG_USER;
    return best;
}

int tl_iterlog_inner_progress(void *ctx, double fraction, long steps, double functional)
{
    tl_iterlog *l = ctx;
    (void)fraction;
    (void)steps;
    (void)functional;
    if (l->stop)
        return 1;
    double last = NAN;
    if (l->history && l->history->nrows > 0)
        last = tl_series_get(l->history, l->history->nrows - 1, TL_IL_FUNCTIONAL);
    if (tl_progress_report(&l->progress, -1, l->iter > 0 ? l->iter - 1 : 0, last))
        l->stop = TL_ITERLOG_USER;
    return l->stop != 0;
}
