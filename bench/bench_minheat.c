/* Benchmark: minheat (5.9). Targets (issue 12): the gradient method to its
 * stopping rule (5.56) in under 1 s; every method with the defaults in
 * under 2 s; the longest gap between two progress reports (how long Esc
 * may wait) under 50 ms. */
#include <stdio.h>

#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

/* Mean time of reps runs of method id with the defaults, s. */
static double time_method(const tl_problem *p, const char *id, int reps, gap_log *g, int *bad)
{
    double shown[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        shown[i] = p->params[i].def;
    int m = tl_problem_method_find(p, id);
    double t0 = now();
    for (int k = 0; k < reps; k++) {
        tl_result r;
        tl_result_init(&r);
        *g = (gap_log){now(), 0.0, 0};
        tl_run_opts o = {.method = (tl_method)(m < 0 ? 0 : m), .progress = note_gap,
                         .progress_ctx = g};
        if (m < 0 || tl_problem_run(p, shown, &o, &r) != TL_OK) {
            fprintf(stderr, "minheat %s: %s\n", id, r.message);
            *bad = 1;
        } else if (k == 0) {
            const tl_summary_item *q = tl_result_find(&r, "Q"), *it = tl_result_find(&r, "iterations");
            printf("minheat %s: Q = %.4f MJ/m², %g iterations\n", id, q->value / 1e6, it->value);
        }
        tl_result_free(&r);
    }
    return (now() - t0) / reps;
}

/* The larger of two gaps; NaN (not measured) wins. */
static double worse(double a, double b)
{
    return isnan(a) || isnan(b) ? NAN : fmax(a, b);
}

int main(void)
{
    const tl_problem *p = tl_problem_find("minheat");
    if (!p) {
        fprintf(stderr, "no problem minheat\n");
        return 1;
    }
    int bad = 0;
    gap_log g;
    double tg = time_method(p, "gradient", 5, &g, &bad);
    printf("minheat: gradient method to (5.56) %.1f ms (target < 1000 ms); longest progress "
           "gap %.1f ms (target < 50 ms)\n", tg * 1e3, g.worst * 1e3);
    double worst_gap = gap_ms(&g) / 1e3;
    double tb = time_method(p, "book", 3, &g, &bad);
    printf("minheat: the book's 18 iterations (RK4) %.1f ms (target < 2000 ms)\n", tb * 1e3);
    worst_gap = worse(gap_ms(&g) / 1e3, worst_gap);
    double td = time_method(p, "direct", 1, &g, &bad);
    printf("minheat: direct method %.1f ms (target < 2000 ms); longest progress gap %.1f ms\n",
           td * 1e3, g.worst * 1e3);
    worst_gap = worse(gap_ms(&g) / 1e3, worst_gap);
    int missed = bench_goal("minheat.gradient", tg * 1e3, "ms", "<", 1000);
    missed |= bench_goal("minheat.book_18_iterations", tb * 1e3, "ms", "<", 2000);
    missed |= bench_goal("minheat.direct", td * 1e3, "ms", "<", 2000);
    missed |= bench_goal("minheat.cancel_gap", worst_gap * 1e3, "ms", "<", 50);
    return bad || missed;
}
