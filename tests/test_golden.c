/* Every problem gives the numbers it gave before the contract's refactor.
 *
 * tests/data/summary-d50acdb.csv holds, for every problem, every variant
 * (0: the schema defaults, then 1..count of its variant file) and both
 * methods of the time ("accurate", "book"), every summary value of the run
 * (%.17g, SI; texts quoted; "status" is the run's status), made at commit
 * d50acdb. Here every registered problem is run with every variant and
 * every method it has: a method with the id "accurate" or "book" is
 * compared with those rows; a problem that now declares one method (or
 * none) compares its method 0 with the "accurate" rows and has no "book"
 * run to compare. Every golden name must exist in the new run, be set and
 * agree to 1e-12 relative (texts equal); the failure prints wanted and got
 * in full. Every golden row must be compared by some run, so a lost
 * problem, variant or method fails too. */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "io/variants.h"
#include "problem.h"

#define REL_TOL 1e-12

/* Issue 15 changed the accurate integrator of entry, entry2d (CVODE rtol
 * 1e-9 -> 1e-12, restarted at the ablation kink) and ascent (fixed-point
 * iteration instead of Newton): their accurate numbers moved, by at most
 * the error the old integrator had (its rtol 1e-9 gave a few 1e-8 of
 * global error, δ up to 9e-7 from crossing the kink). The allowed change:
 * 1e-6 relative; for the targeting's misses and the loss balance, which
 * are near zero, at least a floor far below the lab's tolerances (10 m,
 * 0.001°); the integrators' work counts may change. */
static double issue15_tol(const char *problem, const char *method, const char *name,
                          double want)
{
    static const char *const changed[] = {"entry", "entry2d", "ascent"};
    int hit = 0;
    for (size_t i = 0; i < sizeof changed / sizeof changed[0]; i++)
        hit |= strcmp(problem, changed[i]) == 0;
    if (!hit || strcmp(method, "accurate") != 0)
        return REL_TOL * fabs(want);
    if (strcmp(name, "steps") == 0 || strcmp(name, "evaluations") == 0)
        return INFINITY;
    double floor = 0.0;
    if (strcmp(name, "dh") == 0)
        floor = 1e-3; /* m: the targeting aims at 0.1 m */
    else if (strcmp(name, "theta_m_k2") == 0)
        floor = 1e-8; /* rad: it aims at 1e-5 deg */
    else if (strcmp(name, "loss_resid") == 0)
        floor = 1e-3; /* m/s, of a balance of 1e4 m/s */
    return fmax(floor, 1e-6 * fabs(want));
}

typedef struct golden_row {
    char problem[32];
    size_t variant;
    char method[32];
    char name[64];
    char value[1024]; /* the text as written, quotes removed */
    int quoted;      /* a text value */
    int used;
} golden_row;

static golden_row *rows;
static size_t nrows;

/* One CSV field at *s into out (quotes removed, "" as "); *s moves past
 * the comma. Returns whether it was quoted. */
static int csv_field(const char **s, char *out, size_t len)
{
    const char *p = *s;
    size_t k = 0;
    int quoted = *p == '"';
    if (quoted) {
        p++;
        while (*p && !(*p == '"' && p[1] != '"')) {
            if (*p == '"')
                p++;
            if (k + 1 < len)
                out[k++] = *p;
            p++;
        }
        if (*p == '"')
            p++;
    } else {
        while (*p && *p != ',' && *p != '\n' && *p != '\r') {
            if (k + 1 < len)
                out[k++] = *p;
            p++;
        }
    }
    out[k] = '\0';
    if (*p == ',')
        p++;
    *s = p;
    return quoted;
}

static void load_golden(void)
{
    const char *top = getenv("top_srcdir");
    char path[4096], vbuf[32];
    tl_error err;
    size_t len, cap = 0;
    snprintf(path, sizeof path, "%s/tests/data/summary-d50acdb.csv", top && top[0] ? top : "..");
    char *text = tl_read_file(path, &len, &err);
    ck_assert_msg(text != NULL, "%s", err.msg);
    nrows = 0;
    for (const char *s = text; *s;) {
        if (*s == '\n' || *s == '\r') {
            s++;
            continue;
        }
        if (nrows == cap) {
            cap = cap ? 2 * cap : 4096;
            rows = realloc(rows, cap * sizeof *rows);
            ck_assert_ptr_nonnull(rows);
        }
        golden_row *g = &rows[nrows++];
        memset(g, 0, sizeof *g);
        csv_field(&s, g->problem, sizeof g->problem);
        csv_field(&s, vbuf, sizeof vbuf);
        g->variant = (size_t)strtoul(vbuf, NULL, 10);
        csv_field(&s, g->method, sizeof g->method);
        csv_field(&s, g->name, sizeof g->name);
        g->quoted = csv_field(&s, g->value, sizeof g->value);
        while (*s && *s != '\n')
            s++;
    }
    free(text);
    ck_assert_uint_gt(nrows, 1000);
}

/* The golden file's method column for method m of p: its id when it is
 * one of the two of the time; a one-method problem's method is the
 * "accurate" of then; other methods are new (NULL). */
static const char *golden_method(const tl_problem *p, size_t m)
{
    size_t nm;
    const tl_method_def *defs = tl_problem_methods(p, &nm);
    if (strcmp(defs[m].id, "accurate") == 0 || strcmp(defs[m].id, "book") == 0)
        return defs[m].id;
    return nm == 1 ? "accurate" : NULL;
}

/* The run's value of golden row g as text ("%.17g" for numbers), or a
 * reason it has none; returns whether it agrees. */
static int compare_row(const tl_result *r, const golden_row *g, char *got, size_t len)
{
    const char *problem = g->problem, *method = g->method;
    if (strcmp(g->name, "status") == 0) {
        snprintf(got, len, "%d", (int)r->status);
        return strcmp(got, g->value) == 0;
    }
    const tl_summary_item *it = tl_result_find(r, g->name);
    if (!it) {
        snprintf(got, len, "(no output called %s)", g->name);
        return 0;
    }
    if (!it->set) {
        snprintf(got, len, "(not computed)");
        return 0;
    }
    if (it->kind == TL_VAL_TEXT) {
        snprintf(got, len, "\"%s\"", it->text ? it->text : "");
        return g->quoted && it->text && strcmp(it->text, g->value) == 0;
    }
    double v = it->kind == TL_VAL_BOOL ? (it->value != 0.0) : it->value;
    snprintf(got, len, "%.17g", v);
    if (g->quoted)
        return 0;
    char *end;
    double want = strtod(g->value, &end);
    if (end == g->value || *end)
        return 0;
    return fabs(v - want) <= issue15_tol(problem, method, g->name, want);
}

/* Compares one run with its golden rows; appends the faults to bad. */
static void compare_run(const tl_problem *p, size_t var, const char *gm, const tl_result *r,
                        char *bad, size_t badlen, size_t *nbad, size_t *ncompared)
{
    char got[512];
    for (size_t i = 0; i < nrows; i++) {
        golden_row *g = &rows[i];
        if (g->variant != var || strcmp(g->problem, p->id) != 0 || strcmp(g->method, gm) != 0)
            continue;
        g->used = 1;
        (*ncompared)++;
        if (compare_row(r, g, got, sizeof got))
            continue;
        (*nbad)++;
        size_t l = strlen(bad);
        snprintf(bad + l, badlen - l, "\n  %s variant %zu %s: %s wanted %s%s%s, got %s", p->id,
                 var, gm, g->name, g->quoted ? "\"" : "", g->value, g->quoted ? "\"" : "",
                 got);
    }
}

START_TEST(every_problem_gives_the_numbers_of_before)
{
    static char bad[1 << 20];
    size_t n, nbad = 0, ncompared = 0, nruns = 0;
    const tl_problem *const *all = tl_registry(&n);
    load_golden();
    bad[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        tl_variants v;
        tl_error err;
        size_t nm;
        ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s: %s", p->id,
                      err.msg);
        tl_problem_methods(p, &nm);
        for (size_t var = 0; var <= v.count; var++) {
            double shown[TL_MAX_PARAMS];
            ck_assert_msg(tl_app_values(p, &v, var, shown, &err) == TL_OK, "%s variant %zu: %s",
                          p->id, var, err.msg);
            for (size_t m = 0; m < nm; m++) {
                const char *gm = golden_method(p, m);
                tl_run_opts o = {.method = m};
                tl_result r;
                tl_result_init(&r);
                tl_problem_run(p, shown, &o, &r);
                nruns++;
                if (gm)
                    compare_run(p, var, gm, &r, bad, sizeof bad, &nbad, &ncompared);
                tl_result_free(&r);
            }
        }
        tl_variants_free(&v);
    }
    /* rows no run stood for: a problem, variant or method gone */
    size_t nlost = 0;
    for (size_t i = 0; i < nrows; i++) {
        const golden_row *g = &rows[i];
        const tl_problem *p = tl_problem_find(g->problem);
        if (g->used)
            continue;
        if (p && strcmp(g->method, "book") == 0 && tl_problem_method_find(p, "book") < 0) {
            size_t nm;
            tl_problem_methods(p, &nm);
            if (nm == 1)
                continue; /* now one method: compared with "accurate" */
        }
        nlost++;
        size_t l = strlen(bad);
        snprintf(bad + l, sizeof bad - l, "\n  %s variant %zu %s: %s wanted %s, not run",
                 g->problem, g->variant, g->method, g->name, g->value);
    }
    fprintf(stderr, "# %zu runs, %zu golden values compared, %zu differ, %zu not run\n", nruns,
            ncompared, nbad, nlost);
    free(rows);
    rows = NULL;
    ck_assert_msg(nbad == 0 && nlost == 0, "%zu values differ from the golden ones, %zu were "
                  "not computed:%s", nbad, nlost, bad);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("golden");
    TCase *tc = tcase_create("golden");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, every_problem_gives_the_numbers_of_before);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    check_set_max_msg_size((1 << 20) + 4096);
    return tl_check_main(suite());
}
