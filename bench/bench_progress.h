/* trajlab benchmarks: a monotonic clock and the longest gap between two
 * progress reports of a run (how long Esc may have to wait), shared by
 * the benchmarks of the iterative problems. */
#ifndef TL_BENCH_PROGRESS_H
#define TL_BENCH_PROGRESS_H

#include <math.h>
#include <time.h>

static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct gap_log {
    double last, worst;
    long calls;
} gap_log;

/* A tl_progress_fn (ctx: a gap_log started at now()). */
static inline int note_gap(void *ctx, double fraction, long it, double f)
{
    (void)fraction, (void)it, (void)f;
    gap_log *g = ctx;
    double t = now();
    if (g->calls++ > 0 && t - g->last > g->worst)
        g->worst = t - g->last;
    g->last = t;
    return 0;
}

/* The longest gap, ms; NaN (a goal not measured, so missed) when the run
 * made fewer than two reports: a failed run must not pass as a fast one. */
static inline double gap_ms(const gap_log *g)
{
    return g->calls > 1 ? g->worst * 1e3 : NAN;
}

#endif
