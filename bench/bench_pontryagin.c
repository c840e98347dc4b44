/* Benchmark: the pontryagin problem (tasks 5.2-5.4). Target (issue 12):
 * each case by each method well under 0.1 s; the worst of the shooting
 * runs over a ring of starts is shown too. Best of several repetitions. */
#include <math.h>
#include <stdio.h>

#include "app/app.h"
#include "bench_progress.h"
#include "problem.h"

#include "bench_goal.h"

#define GOAL 0.1

static double time_run(const tl_problem *p, const double *shown, int m, int reps, int *bad)
{
    double best = 1e30;
    tl_run_opts o = {.method = (tl_method)m};
    for (int k = 0; k < reps; k++) {
        tl_result r;
        tl_result_init(&r);
        double t0 = now();
        tl_status st = tl_problem_run(p, shown, &o, &r);
        double dt = now() - t0;
        if (st != TL_OK) {
            fprintf(stderr, "pontryagin: %s\n", r.message);
            *bad = 1;
        }
        tl_result_free(&r);
        best = dt < best ? dt : best;
    }
    return best;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("pontryagin");
    if (!p)
        return 1;
    const char *tasks[] = {"5.2", "5.3", "5.4"};
    const char *methods[] = {"analytic", "shooting"};
    int bad = 0;
    double worst = 0.0;
    printf("pontryagin: best of 5, ms   analytic   shooting\n");
    for (int i = 0; i < 3; i++) {
        double shown[TL_MAX_PARAMS], t[2];
        tl_error err;
        if (tl_app_preset_values(p, tl_problem_preset(p, tasks[i]), shown, &err) != TL_OK) {
            fprintf(stderr, "%s\n", err.msg);
            return 1;
        }
        for (int m = 0; m < 2; m++) {
            t[m] = time_run(p, shown, tl_problem_method_find(p, methods[m]), 5, &bad);
            worst = fmax(worst, t[m]);
        }
        printf("  task %s %24.3f %10.3f\n", tasks[i], 1e3 * t[0], 1e3 * t[1]);
    }
    /* shooting from a ring of starts, 5.2 and 5.4 */
    for (int i = 0; i < 3; i += 2) {
        double shown[TL_MAX_PARAMS], ring = 0.0;
        tl_error err;
        tl_app_preset_values(p, tl_problem_preset(p, tasks[i]), shown, &err);
        int ix = tl_param_find(p->params, p->nparams, "x0");
        int iv = tl_param_find(p->params, p->nparams, "v0");
        for (int j = 0; j < 12; j++) {
            double th = 2 * 3.14159265358979 * (j + 0.1) / 12;
            shown[ix] = 3 * cos(th);
            shown[iv] = 2 * sin(th);
            ring = fmax(ring, time_run(p, shown, 1, 2, &bad));
        }
        printf("  task %s shooting, worst of 12 starts: %.3f ms\n", tasks[i], 1e3 * ring);
        worst = fmax(worst, ring);
    }
    printf("  worst %.3f ms (goal < %.0f ms)%s\n", 1e3 * worst, 1e3 * GOAL,
           worst < GOAL ? "" : "  SLOW");
    return bad | bench_goal("pontryagin.worst_case", worst * 1e3, "ms", "<", GOAL * 1e3);
}
