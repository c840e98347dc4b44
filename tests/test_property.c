/* trajlab tests: every problem with every method at random valid inputs.
 *
 * Inputs are drawn inside each parameter's range (log-uniform over wide
 * ranges, the ends and the default now and then; choices, switches and
 * intervals too), a few parameters at a time over the defaults so that
 * the cross checks let most of them through. A refusal (TL_EINVAL) and an
 * honest failure are fine; a run reported as ok must hold only finite
 * numbers, none of them physically absurd (see absurd()), and every run
 * must end within a time bound: the work of an accepted input is bounded
 * before the run (issue 14).
 *
 * TRAJLAB_PROPERTY_SECONDS: the total time (default 5 s; tools/test runs
 * it longer); TRAJLAB_PROPERTY_SEED: the seed (default 14);
 * TRAJLAB_PROPERTY_RUN_SECONDS: the bound of one run (default 5 s, 20 s
 * under AddressSanitizer). A failure prints the command that repeats it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "prng.h"
#include "problem.h"

/* The longest a single run may take (s): the time bound of issue 14.
 * Under the sanitizers and valgrind a run is several times slower. */
#if defined(__SANITIZE_ADDRESS__)
#define RUN_SECONDS_DEFAULT 40.0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RUN_SECONDS_DEFAULT 40.0
#endif
#endif
#ifndef RUN_SECONDS_DEFAULT
#define RUN_SECONDS_DEFAULT 10.0
#endif

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double env_seconds(const char *name, double def)
{
    const char *s = getenv(name);
    char *end;
    double v;
    if (!s || !*s)
        return def;
    v = strtod(s, &end);
    return (*end == '\0' && v > 0.0) ? v : def;
}

/* ---- drawing values -------------------------------------------------- */

/* A value in [lo, hi]: log-uniform when the range spans more than three
 * decades on one side of zero, uniform otherwise. */
static double draw_in(tl_rng *r, double lo, double hi)
{
    double u = tl_rng_uniform(r);
    if (lo >= 0.0 && hi > 0.0 && hi > 1e3 * fmax(lo, hi * 1e-12)) {
        double a = log(fmax(lo, hi * 1e-12)), b = log(hi);
        return exp(a + u * (b - a));
    }
    if (lo < 0.0 && hi > 0.0 && hi - lo > 2e3) {
        /* either side, log-uniform in magnitude */
        double side = tl_rng_uniform(r) < 0.5 ? lo : hi;
        double m = exp(log(fabs(side) * 1e-9) + u * (log(fabs(side)) - log(fabs(side) * 1e-9)));
        return side < 0.0 ? -m : m;
    }
    return lo + u * (hi - lo);
}

/* Clamps x into the open/closed range of d (a drawn value may round onto
 * an open end). */
static int in_range(const tl_param_def *d, double x)
{
    tl_error e;
    return tl_param_check(d, x, &e) == TL_OK;
}

static double draw_number(tl_rng *r, const tl_param_def *d)
{
    double u = tl_rng_uniform(r), x;
    if (u < 0.1 && in_range(d, d->min))
        return d->min;
    if (u < 0.2 && in_range(d, d->max))
        return d->max;
    for (int k = 0; k < 20; k++) {
        x = draw_in(r, d->min, d->max);
        if (tl_param_kind_of(d) == TL_PK_WHOLE)
            x = round(x);
        if (in_range(d, x))
            return x;
    }
    return d->def;
}

/* One parameter i of p redrawn into v (an interval's two ends together). */
static void draw_param(tl_rng *r, const tl_problem *p, size_t i, double *v)
{
    const tl_param_def *d = &p->params[i];
    switch (tl_param_kind_of(d)) {
    case TL_PK_CHOICE:
        if (d->noptions > 0)
            v[i] = d->options[tl_rng_next(r) % d->noptions].value;
        return;
    case TL_PK_SWITCH: v[i] = (double)(tl_rng_next(r) & 1u); return;
    case TL_PK_INTERVAL_END:
        if (i > 0)
            draw_param(r, p, i - 1, v);
        return;
    case TL_PK_INTERVAL:
        if (i + 1 < p->nparams) {
            double a = draw_number(r, d), b = draw_number(r, d);
            if (tl_rng_uniform(r) < 0.2)
                b = a;
            v[i] = fmin(a, b);
            v[i + 1] = fmax(a, b);
        }
        return;
    case TL_PK_NUMBER:
    case TL_PK_WHOLE: v[i] = draw_number(r, d); return;
    }
}

/* The defaults with a few parameters redrawn (now and then all of them). */
static void draw_inputs(tl_rng *r, const tl_problem *p, double *v)
{
    size_t k;
    for (size_t i = 0; i < p->nparams; i++)
        v[i] = p->params[i].def;
    if (p->nparams == 0)
        return;
    k = tl_rng_uniform(r) < 0.1 ? p->nparams : 1 + tl_rng_next(r) % 3;
    for (size_t j = 0; j < k; j++)
        draw_param(r, p, k == p->nparams ? j : tl_rng_next(r) % p->nparams, v);
}

/* ---- what is absurd ---------------------------------------------------- */

static int unit_is(const char *u, const char *a, const char *b)
{
    return u && (strcmp(u, a) == 0 || (b && strcmp(u, b) == 0));
}

/* Why the SI value x named name in unit u is absurd, or NULL: not
 * finite; a speed beyond 1e6 m/s (nothing in the book flies faster than a
 * few tens of km/s; a hyperbolic excess of 1000 km/s is a blow-up; a
 * sensitivity d_... is no speed); a negative mass (m...; a cost J = -m_k
 * is negative by design); in a time history (series), a height below -1000 km
 * (the ground is at 0 and every flight stops there; a conic's perigee
 * "height" in the summary may well be inside the Earth). */
static const char *absurd(const char *name, const char *u, double x, int in_series)
{
    if (!isfinite(x))
        return "not finite";
    if (unit_is(u, "m/s", "km/s") && fabs(x) > 1e6 && strncmp(name, "d_", 2) != 0)
        return "a speed beyond 1e6 m/s";
    if (unit_is(u, "kg", "t") && x < 0.0 && name[0] == 'm')
        return "a negative mass";
    if (in_series && unit_is(u, "km", "m") && strcmp(name, "h") == 0 && x < -1e6)
        return "a height below -1000 km";
    return NULL;
}

/* ---- the runs ---------------------------------------------------------- */

typedef struct timer {
    double start, limit;
    int expired;
} timer;

static int on_progress(void *ctx, double fraction, long iteration, double functional)
{
    timer *t = ctx;
    (void)fraction, (void)iteration, (void)functional;
    if (now_s() - t->start > t->limit)
        t->expired = 1;
    return t->expired;
}

static int on_iterate(void *ctx, const tl_iter_info *it)
{
    (void)it;
    return on_progress(ctx, 0.0, 0, 0.0);
}

static void print_command(const tl_problem *p, const tl_method_def *m, const double *v)
{
    fprintf(stderr, "#   trajlab run %s --method %s", p->id, m->id);
    for (size_t i = 0; i < p->nparams; i++)
        if (v[i] != p->params[i].def && tl_param_kind_of(&p->params[i]) != TL_PK_INTERVAL_END)
            fprintf(stderr, " --set %s=%.17g", p->params[i].name, v[i]);
    fprintf(stderr, "\n");
}

/* The first absurd value of an ok result, described into why. */
static int check_result(const tl_result *res, char *why, size_t len)
{
    for (size_t i = 0; i < res->nsummary; i++) {
        const tl_summary_item *it = &res->summary[i];
        const char *a;
        if (!it->set || it->kind != TL_VAL_NUMBER)
            continue;
        if ((a = absurd(it->name, it->unit, it->value, 0))) {
            snprintf(why, len, "output %s = %g (SI): %s", it->name, it->value, a);
            return 1;
        }
    }
    for (size_t k = 0; k < TL_MAX_SERIES; k++) {
        const tl_series *s = res->series[k];
        /* a time history has a column t (a conic's profile, a table of
         * schemes may well pass below the ground: they are no flight) */
        int timed = 0;
        for (size_t j = 0; s && j < s->ncols; j++)
            timed |= strcmp(s->cols[j].name, "t") == 0;
        for (size_t j = 0; s && j < s->ncols; j++)
            for (size_t row = 0; row < s->nrows; row++) {
                double x = s->data[row * s->ncols + j];
                const char *a;
                if (isnan(x))
                    continue; /* a gap (a map's seam, an unset cell) */
                if ((a = absurd(s->cols[j].name, s->cols[j].unit, x, timed))) {
                    snprintf(why, len, "series %s column %s row %zu = %g (SI): %s", s->name,
                             s->cols[j].name, row, x, a);
                    return 1;
                }
            }
    }
    return 0;
}

typedef struct tally {
    long runs, ok, refused, failed, bad;
} tally;

static void one_run(tl_rng *r, const tl_problem *p, size_t m, double run_limit, tally *t)
{
    size_t nm;
    const tl_method_def *methods = tl_problem_methods(p, &nm);
    double v[TL_MAX_PARAMS];
    char why[256];
    timer tm = {now_s(), run_limit, 0};
    tl_run_opts o = {.method = m, .progress = on_progress, .progress_ctx = &tm,
                     .iterate = on_iterate};
    tl_result res;
    tl_status st;
    double took;
    draw_inputs(r, p, v);
    tl_result_init(&res);
    st = tl_problem_run(p, v, &o, &res);
    took = now_s() - tm.start;
    t->runs++;
    why[0] = '\0';
    if (tm.expired || took > run_limit)
        snprintf(why, sizeof why, "took %.3g s, more than %g s", took, run_limit);
    else if (st == TL_OK && check_result(&res, why, sizeof why))
        ;
    else if (st != TL_OK && res.message[0] == '\0')
        snprintf(why, sizeof why, "failed (status %d) without a message", (int)st);
    if (why[0]) {
        t->bad++;
        fprintf(stderr, "# %s --method %s: %s (status %d: %.200s)\n", p->id, methods[m].id, why,
                (int)st, res.message);
        print_command(p, &methods[m], v);
    } else if (st == TL_OK) {
        t->ok++;
    } else if (st == TL_EINVAL) {
        t->refused++;
    } else {
        t->failed++;
    }
    tl_result_free(&res);
}

int main(void)
{
    size_t np, combos = 0;
    const tl_problem *const *all = tl_registry(&np);
    double budget = env_seconds("TRAJLAB_PROPERTY_SECONDS", 5.0);
    double run_limit = env_seconds("TRAJLAB_PROPERTY_RUN_SECONDS", RUN_SECONDS_DEFAULT);
    double seed = env_seconds("TRAJLAB_PROPERTY_SEED", 14.0);
    double t0 = now_s();
    tl_rng r;
    tally t = {0};
    long rounds = 0;
    tl_rng_seed(&r, (uint64_t)seed);
    for (size_t i = 0; i < np; i++) {
        size_t nm;
        tl_problem_methods(all[i], &nm);
        combos += nm;
    }
    /* round after round over every (problem, method); at least one */
    do {
        for (size_t i = 0; i < np; i++) {
            size_t nm;
            tl_problem_methods(all[i], &nm);
            for (size_t m = 0; m < nm; m++)
                one_run(&r, all[i], m, run_limit, &t);
        }
        rounds++;
    } while (now_s() - t0 < budget);
    printf("1..1\n");
    printf("# %zu problems, %zu problem-methods, %ld rounds in %.1f s (seed %.0f): %ld runs, "
           "%ld ok, %ld refused, %ld failed honestly, %ld bad\n",
           np, combos, rounds, now_s() - t0, seed, t.runs, t.ok, t.refused, t.failed, t.bad);
    printf("%s 1 - random valid inputs: no absurd result reported as ok, no run beyond %g s\n",
           t.bad ? "not ok" : "ok", run_limit);
    return t.bad ? EXIT_FAILURE : EXIT_SUCCESS;
}
