/* Benchmark: the rendezvous of 5.7 to convergence of the penalty method,
 * with each method (goal: under 1 s each), and the longest wall-clock gap
 * between two progress reports (how long Esc can wait; goal < 50 ms). */
#include <stdio.h>

#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

int main(void)
{
    const tl_problem *p = tl_problem_find("rendezvous");
    if (!p) {
        fprintf(stderr, "no problem rendezvous\n");
        return 1;
    }
    double shown[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        shown[i] = p->params[i].def;
    int bad = 0;
    double worst = 0;
    for (size_t m = 0; m < p->nmethods; m++) {
        gap_log g = {now(), 0.0, 0};
        tl_run_opts o = {.method = m, .progress = note_gap, .progress_ctx = &g};
        tl_result r;
        tl_result_init(&r);
        double t0 = now();
        bad |= tl_problem_run(p, shown, &o, &r) != TL_OK;
        double dt = now() - t0;
        const tl_summary_item *phi = tl_result_find(&r, "penalty");
        const tl_summary_item *it = tl_result_find(&r, "iterations");
        printf("rendezvous (%s): %.3f s to convergence, %g sweeps, penalty %.3g "
               "(target < 1 s); longest progress gap %.1f ms (target < 50 ms)\n",
               p->methods[m].id, dt, it && it->set ? it->value : -1.0,
               phi && phi->set ? phi->value : -1.0, g.worst * 1e3);
        if (dt > worst)
            worst = dt;
        char name[64];
        snprintf(name, sizeof name, "rendezvous.%s_cancel_gap", p->methods[m].id);
        bad |= bench_goal(name, gap_ms(&g), "ms", "<", 50);
        tl_result_free(&r);
    }
    return bad | bench_goal("rendezvous.slowest_method", worst, "s", "<", 1);
}
