/* Benchmark: the restricted three-body problem (issue 10): 30 days of the
 * lunar flyby in the rotating frame with each method (no comparison run).
 * Target: CVODE under 50 ms; RK4 (30 s steps, 86 400 steps) under 100 ms. */
#include <stdio.h>
#include <time.h>

#include "problem.h"

#include "bench_goal.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int set(const tl_problem *p, double *v, const char *name, double x)
{
    int k = tl_param_find(p->params, p->nparams, name);
    if (k < 0)
        return 1;
    v[k] = x;
    return 0;
}

/* The mean time of one run of method m (reps runs), or -1 on failure. */
static double time_runs(const tl_problem *p, const double *v, tl_method m, int reps,
                        double *drift)
{
    double t0 = now();
    for (int k = 0; k < reps; k++) {
        tl_result r;
        tl_result_init(&r);
        tl_run_opts o = {.method = m};
        tl_status st = tl_problem_run(p, v, &o, &r);
        const tl_summary_item *it = tl_result_find(&r, "jacobi_drift");
        *drift = it && it->set ? it->value : -1;
        tl_result_free(&r);
        if (st != TL_OK) {
            fprintf(stderr, "threebody: %s\n", r.message);
            return -1;
        }
    }
    return (now() - t0) / reps;
}

int main(void)
{
    const tl_problem *p = tl_problem_find("threebody");
    if (!p)
        return 1;
    double v[TL_MAX_PARAMS];
    for (size_t i = 0; i < p->nparams; i++)
        v[i] = p->params[i].def;
    if (set(p, v, "days", 30) || set(p, v, "compare", 0))
        return 1;
    double dc, dr;
    double tc = time_runs(p, v, TL_METHOD_ACCURATE, 10, &dc);
    double tr = time_runs(p, v, TL_METHOD_BOOK, 10, &dr);
    if (tc < 0 || tr < 0)
        return 1;
    printf("threebody: 30 days of the lunar flyby, CVODE %.1f ms (Jacobi drift %.2g; target < 50 ms)\n",
           tc * 1e3, dc);
    printf("threebody: 30 days of the lunar flyby, RK4 30 s %.1f ms (Jacobi drift %.2g; target < 100 ms)\n",
           tr * 1e3, dr);
    int missed = bench_goal("threebody.cvode_30_days", tc * 1e3, "ms", "<", 50);
    missed |= bench_goal("threebody.rk4_30_days", tr * 1e3, "ms", "<", 100);
    return missed;
}
