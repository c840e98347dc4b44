/* Benchmark: the entry lab. Targets (issue 6): one variant with CVODE in
 * under 5 ms, with the book's RK4 (dt = 1 s) in under 5 ms; all 20
 * variants with all their figures in under 1 s. */
#include <math.h>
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

static int run_one(const tl_problem *p, const tl_variants *v, size_t n, tl_method m,
                   const char *out)
{
    double shown[TL_MAX_PARAMS];
    tl_error err = {0};
    tl_result r;
    tl_run_opts o = {.method = m};
    tl_result_init(&r);
    int bad = tl_app_values(p, v, n, shown, &err) != TL_OK ||
              tl_problem_run(p, shown, &o, &r) != TL_OK;
    tl_export_list files;
    if (!bad && out)
        bad = tl_app_export(p, &r, &(tl_app_origin){.variant = n}, shown, NULL, out, "png", &files, &err) != TL_OK;
    if (bad)
        fprintf(stderr, "variant %zu: %s %s\n", n, r.message, err.msg);
    tl_result_free(&r);
    return bad;
}

/* Mean time of one run of variant n, s. */
static double time_one(const tl_problem *p, const tl_variants *v, size_t n, tl_method m,
                       int *bad)
{
    int reps = 50;
    double t0 = now();
    for (int k = 0; k < reps; k++)
        *bad |= run_one(p, v, n, m, NULL);
    return (now() - t0) / reps;
}

/* The longest wall-clock gap between two progress reports: how long a
 * cancel (Esc) can wait. */
typedef struct gap_log {
    double last, worst;
    long calls;
} gap_log;

static int note_gap(void *ctx, double fraction, long it, double f)
{
    (void)fraction, (void)it, (void)f;
    gap_log *g = ctx;
    double t = now();
    if (g->calls++ > 0 && t - g->last > g->worst)
        g->worst = t - g->last;
    g->last = t;
    return 0;
}

/* The slowest run the lab can be asked for: the book's RK4 with the
 * smallest step (dt = 0.01 s) and the comparison with CVODE on, over the
 * longest tmax the work limit allows with it (issue 14: 2e5 rows). */
static double worst_gap(const tl_problem *p, const tl_variants *v, long *calls, int *bad)
{
    double shown[TL_MAX_PARAMS];
    tl_error err;
    gap_log g = {now(), 0.0, 0};
    tl_result r;
    tl_result_init(&r);
    *bad |= tl_app_values(p, v, 3, shown, &err) != TL_OK;
    *bad |= tl_app_set(p, shown, "dt=0.01", &err) != TL_OK;
    *bad |= tl_app_set(p, shown, "compare=1", &err) != TL_OK;
    *bad |= tl_app_set(p, shown, "tmax=1999", &err) != TL_OK;
    tl_run_opts o = {.method = TL_METHOD_BOOK, .progress = note_gap, .progress_ctx = &g};
    if (tl_problem_run(p, shown, &o, &r) != TL_OK) {
        fprintf(stderr, "entry: the slowest run: %s\n", r.message);
        *bad = 1;
    }
    tl_result_free(&r);
    *calls = g.calls;
    return g.calls > 1 ? g.worst : NAN; /* not measured */
}

int main(void)
{
    const tl_problem *p = tl_problem_find("entry");
    tl_variants v;
    tl_error err;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "%s\n", p ? err.msg : "no problem entry");
        return 1;
    }
    int bad = 0;
    double cv = 0, rk = 0;
    for (size_t n = 1; n <= v.count; n++) { /* the slowest variant counts */
        double a = time_one(p, &v, n, TL_METHOD_ACCURATE, &bad);
        double b = time_one(p, &v, n, TL_METHOD_BOOK, &bad);
        cv = a > cv ? a : cv;
        rk = b > rk ? b : rk;
    }
    char dir[] = "/tmp/trajlab-bench-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    double t0 = now();
    for (size_t n = 1; n <= v.count; n++)
        bad |= run_one(p, &v, n, TL_METHOD_ACCURATE, dir);
    double all = now() - t0;
    printf("entry: one variant with CVODE %.3f ms (slowest of 20; target < 5 ms)\n", cv * 1e3);
    printf("entry: one variant with RK4 dt = 1 s %.3f ms (slowest of 20; target < 5 ms)\n",
           rk * 1e3);
    printf("entry: all %zu variants with %zu figures each %.1f ms (target < 1000 ms)\n", v.count,
           p->nfigures, all * 1e3);
    long calls = 0;
    double gap = worst_gap(p, &v, &calls, &bad);
    printf("entry: RK4 dt = 0.01 s with compare: %ld progress reports, longest gap %.3f ms "
           "(target < 50 ms: a quarter of the 0.2 s that Esc may take)\n",
           calls, gap * 1e3);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    bad |= system(cmd) != 0;
    tl_variants_free(&v);
    int missed = bench_goal("entry.one_variant_cvode", cv * 1e3, "ms", "<", 5);
    missed |= bench_goal("entry.one_variant_rk4", rk * 1e3, "ms", "<", 5);
    missed |= bench_goal("entry.20_variants_figures", all * 1e3, "ms", "<", 1000);
    missed |= bench_goal("entry.cancel_gap", gap * 1e3, "ms", "<", 50);
    return bad || missed;
}
