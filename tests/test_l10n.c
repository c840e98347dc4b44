/* The engine's data strings (what the problems, their parameters and
 * their results are called) have a Russian translation in po/ru.po.
 *
 * For every registered problem the test collects its about and
 * table_about texts, the label, unit and why of every parameter and the
 * label and unit of every table-input column; then it runs the problem
 * with the schema defaults and with every variant of its variant file,
 * each with both methods (accurate and the book's), and collects from
 * every run that succeeds the label and unit of every summary item, the
 * text of the text items, the method's name and the label and unit of
 * every column of every series and of the iteration history. Runs with
 * a switch parameter flipped and with a table input add the texts that
 * only they show. (The figures' own words are tests/test_figure_text's.)
 *
 * With the build tree's catalogue (po/ru/LC_MESSAGES/trajlab.mo) and
 * LANGUAGE=ru, every collected string that has a run of two or more Latin
 * letters not after '_' (see l10n_util.h) must have a translation; the
 * failure names every string that has none, once, with the problems that
 * show it, so a new untranslated label makes this test fail. With
 * TL_L10N_POT=FILE the missing strings are also written to FILE as PO
 * entries for the translators.
 */
#include "check_tap.h"
#include "l10n_util.h"

#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "io/variants.h"
#include "problem.h"

/* One collected string and the problems that show it ("ascent, entry"). */
typedef struct found {
    char *text;
    char *where; /* what it is in the first problem that shows it */
    char ids[256];
} found;

static found *all_found;
static size_t nfound, capfound;

static void collect(const char *id, const char *what, const char *s)
{
    if (!s || !s[0])
        return;
    for (size_t i = 0; i < nfound; i++) {
        found *f = &all_found[i];
        if (strcmp(f->text, s) != 0)
            continue;
        /* the problem ids, each once */
        size_t idlen = strlen(id), len = strlen(f->ids);
        for (const char *q = f->ids; (q = strstr(q, id)) != NULL; q += idlen)
            if ((q == f->ids || q[-1] == ' ') && (q[idlen] == ',' || q[idlen] == '\0'))
                return;
        snprintf(f->ids + len, sizeof f->ids - len, ", %s", id);
        return;
    }
    if (nfound == capfound) {
        capfound = capfound ? 2 * capfound : 256;
        all_found = realloc(all_found, capfound * sizeof *all_found);
        ck_assert_ptr_nonnull(all_found);
    }
    found *f = &all_found[nfound++];
    f->text = strdup(s);
    f->where = strdup(what);
    ck_assert_ptr_nonnull(f->text);
    ck_assert_ptr_nonnull(f->where);
    snprintf(f->ids, sizeof f->ids, "%s", id);
}

static void forget(void)
{
    for (size_t i = 0; i < nfound; i++) {
        free(all_found[i].text);
        free(all_found[i].where);
    }
    free(all_found);
    all_found = NULL;
    nfound = capfound = 0;
}

static void collect_columns(const char *id, const char *what, const tl_column *cols,
                            size_t ncols)
{
    for (size_t c = 0; c < ncols; c++) {
        collect(id, what, cols[c].label);
        collect(id, what, cols[c].unit);
    }
}

/* What the descriptor itself names. */
static void collect_problem(const tl_problem *p)
{
    collect(p->id, "about", p->about);
    collect(p->id, "table_about", p->table_about);
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        collect(p->id, "parameter label", d->label);
        collect(p->id, "parameter unit", d->unit);
        collect(p->id, "parameter why", d->why);
    }
    if (p->table_cols)
        collect_columns(p->id, "table column", p->table_cols, p->ntable_cols);
}

/* What a run shows; nothing of a run that fails. Returns the status. */
static tl_status collect_run(const tl_problem *p, const double *shown, tl_method method,
                             const tl_table *table)
{
    tl_run_opts opts = {.method = method, .progress = NULL, .progress_ctx = NULL,
                        .table = table};
    tl_result r;
    tl_result_init(&r);
    tl_status st = tl_problem_run(p, shown, &opts, &r);
    if (st == TL_OK)
        st = r.status;
    if (st == TL_OK) {
        collect(p->id, "method", r.method);
        for (size_t k = 0; k < r.nsummary; k++) {
            const tl_summary_item *it = &r.summary[k];
            collect(p->id, "summary label", it->label);
            collect(p->id, "summary unit", it->unit);
            if (it->kind == TL_VAL_TEXT)
                collect(p->id, "summary text", it->text);
        }
        for (size_t k = 0; k < r.nseries; k++)
            if (r.series[k])
                collect_columns(p->id, "series column", r.series[k]->cols,
                                r.series[k]->ncols);
        if (r.history)
            collect_columns(p->id, "history column", r.history->cols, r.history->ncols);
    }
    tl_result_free(&r);
    return st;
}

/* s as a C string literal body: quotes, backslashes and controls escaped. */
static void write_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        switch (c) {
        case '"':
            fputs("\\\"", f);
            break;
        case '\\':
            fputs("\\\\", f);
            break;
        case '\n':
            fputs("\\n", f);
            break;
        case '\t':
            fputs("\\t", f);
            break;
        default:
            if (c < 0x20)
                fprintf(f, "\\%03o", c);
            else
                fputc(c, f);
        }
    }
}

START_TEST(every_engine_string_is_translated)
{
    l10n_use_build_catalogue();
    /* the catalogue is there and read */
    ck_assert_str_eq(tl_app_tr("trajlab-language"), "ru");

    static const tl_method methods[] = {TL_METHOD_ACCURATE, TL_METHOD_BOOK};
    size_t n, nruns = 0, nok = 0;
    const tl_problem *const *reg = tl_registry(&n);
    ck_assert_uint_ge(n, 1);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = reg[i];
        collect_problem(p);
        tl_variants v;
        tl_error err;
        ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s: %s", p->id,
                      err.msg);
        size_t ok_here = 0;
        /* 0: the schema defaults, then variants 1..count */
        for (size_t var = 0; var <= v.count; var++) {
            double shown[TL_MAX_PARAMS];
            ck_assert_msg(tl_app_values(p, &v, var, shown, &err) == TL_OK, "%s variant %zu: %s",
                          p->id, var, err.msg);
            for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++) {
                nruns++;
                if (collect_run(p, shown, methods[m], NULL) == TL_OK)
                    ok_here++;
            }
        }
        ck_assert_msg(ok_here > 0, "%s: no run with the defaults or a variant succeeded",
                      p->id);
        /* Beyond the defaults and the variants, texts that only a switch or
         * a table input shows: every integer parameter with at most three values (ascent's
         * target and gmodel, the entry labs' compare) at each of its other
         * values, and for a problem with a table input (entry2d's roll
         * program) a two-row table, row r holding r in every column (SI);
         * the rest at the defaults, both methods. These may fail: only what
         * succeeds is collected. */
        double shown[TL_MAX_PARAMS];
        ck_assert(tl_app_values(p, &v, 0, shown, &err) == TL_OK);
        for (size_t k = 0; k < p->nparams; k++) {
            const tl_param_def *d = &p->params[k];
            if (!(d->flags & TL_P_INTEGER) || d->max - d->min > 2)
                continue;
            for (double x = d->min; x <= d->max; x += 1) {
                if (x == d->def)
                    continue;
                shown[k] = x;
                for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++) {
                    nruns++;
                    if (collect_run(p, shown, methods[m], NULL) == TL_OK)
                        ok_here++;
                }
            }
            shown[k] = d->def;
        }
        if (p->table_cols) {
            double data[2 * 16];
            ck_assert_uint_le(p->ntable_cols, 16);
            for (size_t r = 0; r < 2; r++)
                for (size_t c = 0; c < p->ntable_cols; c++)
                    data[r * p->ntable_cols + c] = (double)r;
            tl_table tb = {.nrows = 2, .ncols = p->ntable_cols, .data = data};
            for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++) {
                nruns++;
                if (collect_run(p, shown, methods[m], &tb) == TL_OK)
                    ok_here++;
            }
        }
        tl_variants_free(&v);
        nok += ok_here;
    }

    static char missing[1 << 20];
    missing[0] = '\0';
    size_t nmissing = 0, nneed = 0;
    const char *pot = getenv("TL_L10N_POT");
    FILE *potf = NULL;
    if (pot && pot[0]) {
        potf = fopen(pot, "w");
        ck_assert_msg(potf != NULL, "cannot write %s", pot);
        fputs("# The engine's strings that po/ru.po does not translate "
              "(tests/test_l10n).\n", potf);
    }
    for (size_t k = 0; k < nfound; k++) {
        const found *f = &all_found[k];
        if (!needs_translation(f->text))
            continue;
        nneed++;
        if (strcmp(tl_app_tr(f->text), f->text) != 0)
            continue;
        size_t len = strlen(missing);
        snprintf(missing + len, sizeof missing - len, "\n  %s (%s): \"%s\"", f->ids, f->where,
                 f->text);
        nmissing++;
        if (potf) {
            fprintf(potf, "\n#. %s: %s\nmsgid \"", f->ids, f->where);
            write_escaped(potf, f->text);
            fputs("\"\nmsgstr \"\"\n", potf);
        }
    }
    if (potf)
        ck_assert_msg(fclose(potf) == 0, "cannot write %s", pot);
    fprintf(stderr, "# %zu problems, %zu runs (%zu succeeded), %zu strings, %zu to translate, "
            "%zu untranslated\n", n, nruns, nok, nfound, nneed, nmissing);
    if (nmissing)
        fprintf(stderr, "# untranslated:%s\n", missing);
    forget();
    ck_assert_msg(nmissing == 0, "%zu engine strings have no Russian translation in "
                  "po/ru.po:%s", nmissing, missing);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("l10n");
    TCase *tc = tcase_create("l10n");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, every_engine_string_is_translated);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    /* the failure message names every missing string: more than Check's
     * default 4 KiB when many are missing */
    check_set_max_msg_size((1 << 20) + 4096);
    return tl_check_main(suite());
}
