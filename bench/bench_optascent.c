/* Benchmark: optascent (5.6, Appendix A). Target (issue 12): each method
 * with the defaults, the descent run to its end (convergence, the sweep
 * limits or the penalty goal f_ok), in under 1 s; and the longest gap
 * between two progress reports, which bounds how long Esc may wait. */
#include <stdio.h>

#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

int main(void)
{
    const tl_problem *p = tl_problem_find("optascent");
    if (!p) {
        fprintf(stderr, "no problem optascent\n");
        return 1;
    }
    double shown[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        shown[i] = p->params[i].def;
    int bad = 0;
    for (size_t m = 0; m < p->nmethods; m++) {
        gap_log g = {now(), 0.0, 0};
        tl_run_opts o = {.method = m, .progress = note_gap, .progress_ctx = &g};
        tl_result r;
        tl_result_init(&r);
        double t0 = now();
        tl_status st = tl_problem_run(p, shown, &o, &r);
        double dt = now() - t0;
        const tl_summary_item *f = tl_result_find(&r, "penalty");
        const tl_summary_item *it = tl_result_find(&r, "iterations");
        const tl_summary_item *ev = tl_result_find(&r, "evaluations");
        if (st != TL_OK || !f || !it || !ev) {
            fprintf(stderr, "%s: %s\n", p->methods[m].id, r.message);
            bad = 1;
        } else
            printf("optascent %s: %.3f s (target < 1 s), %.0f sweeps, %.0f flights, "
                   "penalty %.4g; longest gap between progress reports %.2f ms\n",
                   p->methods[m].id, dt, it->value, ev->value, f->value, g.worst * 1e3);
        char name[64];
        snprintf(name, sizeof name, "optascent.%s", p->methods[m].id);
        bad |= bench_goal(name, dt, "s", "<", 1);
        snprintf(name, sizeof name, "optascent.%s_cancel_gap", p->methods[m].id);
        bad |= bench_goal(name, gap_ms(&g), "ms", "<", 50);
        tl_result_free(&r);
    }
    return bad;
}
