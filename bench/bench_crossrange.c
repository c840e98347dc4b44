/* Benchmark: crossrange (5.8), the default run to the stopping rule
 * (5.56) (goal: under 2 s, the limit of every problem's default run; it
 * takes about 0.4 s on an idle machine), and the longest gap between the
 * method's progress reports (Esc must be seen within 0.2 s). */
#include <stdio.h>

#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

int main(void)
{
    const tl_problem *p = tl_problem_find("crossrange");
    if (!p) {
        fprintf(stderr, "no problem crossrange\n");
        return 1;
    }
    double shown[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        shown[i] = p->params[i].def;
    int reps = 3, bad = 0;
    double best = 1e9;
    const tl_summary_item *it = NULL, *lc = NULL;
    for (int k = 0; k < reps; k++) {
        tl_result r;
        tl_result_init(&r);
        double t0 = now();
        bad |= tl_problem_run(p, shown, &(tl_run_opts){0}, &r) != TL_OK;
        double dt = now() - t0;
        best = dt < best ? dt : best;
        it = tl_result_find(&r, "iterations");
        lc = tl_result_find(&r, "Lc");
        if (k == reps - 1 && it && lc)
            printf("crossrange: default run %.0f ms (best of %d; goal < 2000 ms): %.0f "
                   "iterations, crossrange %.3f km\n",
                   best * 1e3, reps, it->value, lc->value / 1e3);
        tl_result_free(&r);
    }
    gap_log g = {now(), 0.0, 0};
    tl_result r;
    tl_result_init(&r);
    bad |= tl_problem_run(p, shown, &(tl_run_opts){.progress = note_gap, .progress_ctx = &g},
                          &r) != TL_OK;
    tl_result_free(&r);
    printf("crossrange: %ld progress reports, longest gap %.3f ms (target < 50 ms)\n", g.calls,
           g.worst * 1e3);
    int missed = bench_goal("crossrange.default_run", best * 1e3, "ms", "<", 2000);
    missed |= bench_goal("crossrange.cancel_gap", gap_ms(&g), "ms", "<", 50);
    return bad || missed;
}
