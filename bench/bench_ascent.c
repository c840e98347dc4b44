/* Benchmark: the ascent lab. Targets (issue 5): one ascent run (stage 1
 * and stage 2 with the time histories, no targeting) under 5 ms; one
 * targeting (Newton on Δϑ, ϑ̇2 and the final run) under 100 ms. Per variant,
 * the best of several repetitions; both methods. A variant whose target is
 * unreachable (its targeting ends in the search) is timed and shown but
 * not held to the 100 ms target. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "app/app.h"
#include "problem.h"

#include "bench_goal.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Best wall time of reps runs; *hit the "hit" flag of the last run. */
static double time_run(const tl_problem *p, const double *shown, tl_method m, int reps,
                       int *hit, int *bad)
{
    double best = 1e30;
    tl_run_opts o = {.method = m};
    for (int k = 0; k < reps; k++) {
        tl_result r;
        tl_result_init(&r);
        double t0 = now();
        tl_status st = tl_problem_run(p, shown, &o, &r);
        double dt = now() - t0;
        if (st != TL_OK) {
            fprintf(stderr, "ascent: %s\n", r.message);
            *bad = 1;
        }
        const tl_summary_item *h = tl_result_find(&r, "hit");
        *hit = h && h->value != 0;
        tl_result_free(&r);
        if (dt < best)
            best = dt;
    }
    return best;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("ascent");
    tl_variants v;
    tl_error err;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "%s\n", p ? err.msg : "no problem ascent");
        return 1;
    }
    int it = tl_param_find(p->params, p->nparams, "target");
    int bad = 0;
    double worst_run[2] = {0}, worst_tgt[2] = {0};
    printf("ascent: best of 5, ms   run (accurate, book)   targeting (accurate, book)\n");
    for (size_t n = 1; n <= v.count; n++) {
        double shown[TL_MAX_PARAMS], t_run[2], t_tgt[2];
        int hit[2], dummy;
        if (tl_app_values(p, &v, n, shown, &err) != TL_OK) {
            fprintf(stderr, "%s\n", err.msg);
            return 1;
        }
        for (int m = 0; m < 2; m++) {
            tl_method meth = m ? TL_METHOD_BOOK : TL_METHOD_ACCURATE;
            shown[it] = 0;
            t_run[m] = time_run(p, shown, meth, 5, &dummy, &bad);
            shown[it] = 1;
            t_tgt[m] = time_run(p, shown, meth, 5, &hit[m], &bad);
            if (t_run[m] > worst_run[m])
                worst_run[m] = t_run[m];
            if (hit[m] && t_tgt[m] > worst_tgt[m])
                worst_tgt[m] = t_tgt[m];
        }
        printf("  variant %2zu          %7.3f %7.3f          %8.3f %8.3f%s\n", n,
               t_run[0] * 1e3, t_run[1] * 1e3, t_tgt[0] * 1e3, t_tgt[1] * 1e3,
               hit[0] ? "" : "   (target unreachable: search)");
    }
    printf("ascent: slowest run %.3f ms accurate, %.3f ms book (target < 5 ms)\n",
           worst_run[0] * 1e3, worst_run[1] * 1e3);
    printf("ascent: slowest targeting that hits %.3f ms accurate, %.3f ms book "
           "(target < 100 ms)\n",
           worst_tgt[0] * 1e3, worst_tgt[1] * 1e3);
    tl_variants_free(&v);
    int missed = bench_goal("ascent.slowest_run", worst_run[0] * 1e3, "ms", "<", 5);
    missed |= bench_goal("ascent.slowest_targeting", worst_tgt[0] * 1e3, "ms", "<", 100);
    return bad || missed;
}
