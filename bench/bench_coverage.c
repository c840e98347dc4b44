/* Benchmark: the global coverage map of GLONASS (issue 11): 24 h at a
 * 2-degree grid with a 1-minute step for the 24 satellites (16 200 cells,
 * 1440 steps), goal under 2 s; and the same with its figures written. */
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

int main(void)
{
    const tl_problem *p = tl_problem_find("coverage");
    const tl_preset *task = p ? tl_problem_preset(p, "3.11") : NULL;
    double shown[TL_MAX_PARAMS];
    tl_error err;
    if (!task || tl_app_preset_values(p, task, shown, &err) != TL_OK) {
        fprintf(stderr, "coverage: no task 3.11\n");
        return 1;
    }
    /* task 3.11's grid, at the 1-minute step over 24 h */
    static const struct {
        const char *name;
        double value;
    } set[] = {{"constellation", 0}, {"dphi", 2}, {"dlam", 2}, {"hours", 24}, {"step", 1}};
    for (size_t k = 0; k < sizeof set / sizeof set[0]; k++) {
        int i = tl_param_find(p->params, p->nparams, set[k].name);
        if (i < 0)
            return 1;
        shown[i] = set[k].value;
    }
    tl_result r;
    tl_result_init(&r);
    double t0 = now();
    int bad = tl_problem_run(p, shown, NULL, &r) != TL_OK;
    double run = now() - t0;
    const tl_summary_item *steps = tl_result_find(&r, "steps"), *cells = tl_result_find(&r, "cells");
    char dir[] = "/tmp/trajlab-bench-XXXXXX";
    double fig = 0;
    if (!bad && mkdtemp(dir)) {
        tl_export_list files;
        t0 = now();
        bad = tl_app_export(p, &r, &(tl_app_origin){.task = task, .edited = 1}, shown, NULL, dir, "png",
                            &files, &err) != TL_OK;
        fig = now() - t0;
        char cmd[128];
        snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
        bad |= system(cmd) != 0;
    }
    if (bad)
        fprintf(stderr, "coverage: %s %s\n", r.message, err.msg);
    printf("coverage: %.0f cells x %.0f steps x 24 satellites in %.3f s (target < 2 s)\n",
           cells ? cells->value : 0, steps ? steps->value : 0, run);
    printf("coverage: its csv and 3 figures written in %.3f s\n", fig);
    tl_result_free(&r);
    return bad | bench_goal("coverage.run", run, "s", "<", 2);
}
