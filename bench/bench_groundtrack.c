/* Benchmark: the ground-track lab. Targets (issue 2): one variant in
 * under 5 ms; all 20 variants with their figures in under 1 s. */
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
    tl_error err;
    tl_result r;
    tl_result_init(&r);
    int bad = tl_app_values(p, v, n, shown, &err) != TL_OK ||
              tl_problem_run(p, shown, NULL, &r) != TL_OK;
    tl_export_list files;
    if (!bad && out)
        bad = tl_app_export(p, &r, &(tl_app_origin){.variant = n}, shown, NULL, out, "png", &files, &err) != TL_OK;
    if (bad)
        fprintf(stderr, "variant %zu: %s %s\n", n, r.message, err.msg);
    tl_result_free(&r);
    return bad;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("groundtrack");
    tl_variants v;
    tl_error err;
    if (tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    int reps = 50, bad = 0;
    double t0 = now();
    for (int k = 0; k < reps; k++)
        bad |= run_one(p, &v, 7, NULL);
    double one = (now() - t0) / reps;
    char dir[] = "/tmp/trajlab-bench-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    t0 = now();
    for (size_t n = 1; n <= v.count; n++)
        bad |= run_one(p, &v, n, dir);
    double all = now() - t0;
    printf("groundtrack: one variant (301 points) %.3f ms (target < 5 ms)\n", one * 1e3);
    printf("groundtrack: all %zu variants with figures %.1f ms (target < 1000 ms)\n", v.count,
           all * 1e3);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    bad |= system(cmd) != 0;
    tl_variants_free(&v);
    int missed = bench_goal("groundtrack.one_variant", one * 1e3, "ms", "<", 5);
    missed |= bench_goal("groundtrack.20_variants_figures", all * 1e3, "ms", "<", 1000);
    return bad || missed;
}
