/* Benchmark: the two-impulse transfer lab (issue 10): a 15-point sweep of
 * one variant's interval, target under 5 ms; and all 20 variants with
 * their figures, for the record. */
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

static int run_one(const tl_problem *p, const tl_variants *v, size_t n, const char *out)
{
    double shown[TL_MAX_PARAMS];
    tl_error err = {0};
    tl_result r;
    tl_result_init(&r);
    int bad = tl_app_values(p, v, n, shown, &err) != TL_OK;
    int k = tl_param_find(p->params, p->nparams, "points");
    if (!bad && k >= 0)
        shown[k] = 15;
    bad = bad || tl_problem_run(p, shown, NULL, &r) != TL_OK;
    tl_export_list files;
    if (!bad && out)
        bad = tl_app_export(p, &r, &(tl_app_origin){.variant = n}, shown, NULL, out, "png",
                            &files, &err) != TL_OK;
    if (bad)
        fprintf(stderr, "variant %zu: %s %s\n", n, r.message, err.msg);
    tl_result_free(&r);
    return bad;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("transfer");
    tl_variants v;
    tl_error err;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "%s\n", p ? err.msg : "no problem transfer");
        return 1;
    }
    int reps = 200, bad = 0;
    double t0 = now();
    for (int k = 0; k < reps; k++)
        bad |= run_one(p, &v, 1, NULL);
    double one = (now() - t0) / reps;
    char dir[] = "/tmp/trajlab-bench-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    t0 = now();
    for (size_t n = 1; n <= v.count; n++)
        bad |= run_one(p, &v, n, dir);
    double all = now() - t0;
    printf("transfer: one 15-point sweep (variant 1) %.3f ms (target < 5 ms)\n", one * 1e3);
    printf("transfer: all %zu variants (15 points) with figures %.1f ms\n", v.count, all * 1e3);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    bad |= system(cmd) != 0;
    tl_variants_free(&v);
    return bad | bench_goal("transfer.one_sweep", one * 1e3, "ms", "<", 5);
}
