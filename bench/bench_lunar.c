/* Benchmark: the lunar landing (5.10). Targets (issue 12): each method
 * with the book's data to convergence in under 2 s; also the longest gap
 * between two progress reports (how long Esc may wait). */
#include <stdio.h>

#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

/* One run of method m with the defaults: its time, the longest progress
 * gap and the summary the report prints. */
static int run(const tl_problem *p, const char *m, double *secs, double *gap)
{
    double shown[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        shown[i] = p->params[i].def;
    gap_log g = {now(), 0.0, 0};
    int k = tl_problem_method_find(p, m);
    tl_run_opts o = {.method = (tl_method)(k < 0 ? 0 : k), .progress = note_gap,
                     .progress_ctx = &g};
    tl_result r;
    tl_result_init(&r);
    double t0 = now();
    int bad = k < 0 || tl_problem_run(p, shown, &o, &r) != TL_OK;
    *secs = now() - t0;
    *gap = gap_ms(&g) / 1e3;
    const tl_summary_item *mk = tl_result_find(&r, "m_k"), *vk = tl_result_find(&r, "V_k"),
                          *it = tl_result_find(&r, "iterations"),
                          *cv = tl_result_find(&r, "converged");
    if (bad || !mk || !mk->set || !cv || !cv->value)
        fprintf(stderr, "lunar %s: %s\n", m, bad ? r.message : "not converged");
    else
        printf("lunar %s: m_k = %.2f kg, |V_k| = %.3g m/s, %g iterations, %.3f s "
               "(target < 2 s); longest progress gap %.1f ms\n",
               m, mk->value, vk->value, it->value, *secs, *gap * 1e3);
    bad |= !mk || !mk->set || !cv || !cv->value;
    tl_result_free(&r);
    return bad;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("lunar");
    if (!p) {
        fprintf(stderr, "no problem lunar\n");
        return 1;
    }
    int bad = 0;
    static const char *const methods[] = {"exact", "penalty"};
    for (int i = 0; i < 2; i++) {
        double s, gap;
        bad |= run(p, methods[i], &s, &gap);
        char name[64];
        snprintf(name, sizeof name, "lunar.%s_run", methods[i]);
        bad |= bench_goal(name, s, "s", "<", 2);
        snprintf(name, sizeof name, "lunar.%s_cancel_gap", methods[i]);
        bad |= bench_goal(name, gap * 1e3, "ms", "<", 50);
    }
    return bad;
}
