/* trajlab: the descriptor strings of every registered problem as a C
 * file of N_("...") lines, for xgettext (po/extract.sh).
 *
 * The problems' words (titles, parameter labels, units and symbols,
 * choice options, outputs, series columns, figure texts, task titles and
 * statements, method labels) are data in static tables, not literals at a
 * call that xgettext could find. This program walks the registry and
 * prints each of them once, with a comment saying where it comes from;
 * it also runs every problem (the defaults, the variants, the few-valued
 * parameters flipped, a table input; every method) for the texts that
 * only a run shows (the method's label, text outputs, the items and the
 * columns of series a problem makes without declaring them).
 *
 *   tools/descriptor-strings > descriptor-strings.c
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "io/variants.h"
#include "problem.h"

typedef struct seen {
    char **text;
    size_t n, cap;
} seen;

static int already(seen *s, const char *text)
{
    for (size_t i = 0; i < s->n; i++)
        if (strcmp(s->text[i], text) == 0)
            return 1;
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 512;
        char **t = realloc(s->text, cap * sizeof *t);
        if (!t) {
            perror("descriptor-strings");
            exit(1);
        }
        s->text = t;
        s->cap = cap;
    }
    s->text[s->n] = strdup(text);
    if (!s->text[s->n]) {
        perror("descriptor-strings");
        exit(1);
    }
    s->n++;
    return 0;
}

/* text as the body of a C string literal. */
static void put_escaped(const char *text)
{
    for (const char *c = text; *c; c++) {
        unsigned char u = (unsigned char)*c;
        if (u == '"' || u == '\\')
            printf("\\%c", u);
        else if (u == '\n')
            fputs("\\n", stdout);
        else if (u == '\t')
            fputs("\\t", stdout);
        else if (u < 0x20)
            printf("\\%03o", u);
        else
            putchar(u);
    }
}

/* One N_() line, with the origin as a comment for the translators; not
 * a C format, whatever '%' it holds (a unit "%"). */
static void emit(seen *s, const char *id, const char *what, const char *text)
{
    if (!text || !text[0] || already(s, text))
        return;
    printf("/* TL: %s: %s */\n/* xgettext:no-c-format */\nN_(\"", id, what);
    put_escaped(text);
    fputs("\");\n", stdout);
}

/* A text in a message context (gettext's msgctxt) as the edges ask for
 * it: a figure's legend and mark texts (TL_LEGEND_CONTEXT) and the
 * parameters' symbols (TL_SYMBOL_CONTEXT), so that a symbol ("h", "m") is
 * never the msgid of the unit or word spelled alike ("h" hours, "m"
 * metres). */
static void emit_ctx(seen *s, const char *ctx, const char *id, const char *what,
                     const char *text)
{
    char key[1024];
    if (!text || !text[0])
        return;
    snprintf(key, sizeof key, "%s\004%s", ctx, text);
    if (already(s, key))
        return;
    printf("/* TL: %s: %s */\n/* xgettext:no-c-format */\nNC_(\"%s\", \"", id, what, ctx);
    put_escaped(text);
    fputs("\");\n", stdout);
}

static void emit_legend(seen *s, const char *id, const char *what, const char *text)
{
    emit_ctx(s, TL_LEGEND_CONTEXT, id, what, text);
}

/* A choice option's name as the form shows it, in the context "choice
 * name" (NC_: msgctxt): a short word ("flat", "off") means something else
 * elsewhere. The CLI, JSON and the session keep the English name. */
static void emit_choice_name(seen *s, const char *id, const char *name)
{
    char key[160];
    snprintf(key, sizeof key, "choice name\004%s", name ? name : "");
    if (!name || !name[0] || already(s, key))
        return;
    printf("/* TL: %s: choice option name, shown in a form field of 14 cells */\n"
           "/* xgettext:no-c-format */\nNC_(\"choice name\", \"",
           id);
    put_escaped(name);
    fputs("\");\n", stdout);
}

static void emit_columns(seen *s, const char *id, const char *what, const tl_column *cols,
                         size_t n)
{
    for (size_t i = 0; cols && i < n; i++) {
        emit(s, id, what, cols[i].label);
        emit(s, id, what, cols[i].unit);
    }
}

static void emit_params(seen *s, const tl_problem *p)
{
    for (size_t i = 0; i < p->nparams; i++) {
        const tl_param_def *d = &p->params[i];
        emit(s, p->id, "parameter label", d->label);
        emit_ctx(s, TL_SYMBOL_CONTEXT, p->id, "parameter symbol", d->symbol);
        emit(s, p->id, "parameter unit", d->unit);
        emit(s, p->id, "parameter range note", d->why);
        for (size_t k = 0; d->options && k < d->noptions; k++) {
            emit(s, p->id, "choice option", d->options[k].label);
            emit_choice_name(s, p->id, d->options[k].name);
        }
    }
}

static void emit_figure(seen *s, const tl_problem *p, const tl_figure_def *f)
{
    emit(s, p->id, "figure title", f->title);
    emit(s, p->id, "figure axis", f->xlabel);
    emit(s, p->id, "figure axis", f->ylabel);
    emit(s, p->id, "figure axis", f->y2label);
    emit(s, p->id, "figure body", f->body_label);
    for (size_t i = 0; i < f->ncurves && i < TL_FIG_MAX_CURVES; i++)
        emit_legend(s, p->id, "figure curve", f->curves[i].label);
    for (size_t i = 0; i < f->nmarks && i < TL_FIG_MAX_MARKS; i++)
        emit_legend(s, p->id, "figure mark", f->marks[i].label);
    for (size_t i = 0; i < TL_FIG_MAX_CATEGORIES; i++)
        emit(s, p->id, "figure category", f->categories[i]);
}

static void emit_declared(seen *s, const tl_problem *p)
{
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    emit(s, p->id, "problem title", p->title);
    emit(s, p->id, "problem about", p->about);
    emit(s, p->id, "table input", p->table_about);
    emit_columns(s, p->id, "table column", p->table_cols, p->ntable_cols);
    emit_params(s, p);
    for (size_t i = 0; i < p->noutputs; i++) {
        emit(s, p->id, "output label", p->outputs[i].label);
        emit(s, p->id, "output unit", p->outputs[i].unit);
    }
    for (size_t i = 0; i < p->nseries; i++) {
        emit(s, p->id, "series", p->series[i].label);
        emit_columns(s, p->id, "series column", p->series[i].cols, p->series[i].ncols);
    }
    for (size_t i = 0; i < p->nfigures; i++)
        emit_figure(s, p, &p->figures[i]);
    for (size_t i = 0; i < p->npresets; i++) {
        emit(s, p->id, "task title", p->presets[i].title);
        emit(s, p->id, "task statement", p->presets[i].statement);
    }
    for (size_t i = 0; i < nm; i++)
        emit(s, p->id, "method", m[i].label);
}

/* What a run shows beyond the declarations; nothing of a run that fails. */
static void emit_run(seen *s, const tl_problem *p, const double *shown, size_t m,
                     const tl_table *table)
{
    tl_run_opts o = {.method = m, .table = table};
    tl_result r;
    tl_result_init(&r);
    if (tl_problem_run(p, shown, &o, &r) == TL_OK) {
        emit(s, p->id, "method", r.method);
        for (size_t k = 0; k < r.nsummary; k++) {
            emit(s, p->id, "output label", r.summary[k].label);
            emit(s, p->id, "output unit", r.summary[k].unit);
            if (r.summary[k].kind == TL_VAL_TEXT && r.summary[k].set)
                emit(s, p->id, "output text", r.summary[k].text);
        }
        for (size_t k = 0; k < r.nseries; k++)
            if (r.series[k])
                emit_columns(s, p->id, "series column", r.series[k]->cols, r.series[k]->ncols);
        if (r.history)
            emit_columns(s, p->id, "history column", r.history->cols, r.history->ncols);
    }
    tl_result_free(&r);
}

/* Every method on: the defaults and every variant (of the data directory:
 * $TRAJLAB_DATA or the source tree's share/); each whole-number, choice
 * or switch parameter with at most three values at its other values; a
 * two-row table input (row r holding r in every column, SI) for a problem
 * that takes one. As tests/test_l10n runs them. */
static void emit_runs(seen *s, const tl_problem *p)
{
    double shown[TL_MAX_PARAMS];
    size_t nm;
    tl_variants v = {0};
    tl_error err;
    tl_problem_methods(p, &nm);
    if (tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK)
        v.count = 0;
    for (size_t var = 0; var <= v.count; var++)
        if (tl_app_values(p, v.count ? &v : NULL, var, shown, &err) == TL_OK)
            for (size_t m = 0; m < nm; m++)
                emit_run(s, p, shown, m, NULL);
    tl_variants_free(&v);
    if (tl_app_values(p, NULL, 0, shown, &err) != TL_OK)
        return;
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        if (tl_param_kind_of(d) == TL_PK_NUMBER || d->max - d->min > 2)
            continue;
        for (double x = d->min; x <= d->max; x += 1) {
            if (x == d->def)
                continue;
            shown[k] = x;
            for (size_t m = 0; m < nm; m++)
                emit_run(s, p, shown, m, NULL);
        }
        shown[k] = d->def;
    }
    if (p->table_cols && p->ntable_cols <= 16) {
        double data[2 * 16];
        for (size_t r = 0; r < 2; r++)
            for (size_t c = 0; c < p->ntable_cols; c++)
                data[r * p->ntable_cols + c] = (double)r;
        tl_table tb = {.nrows = 2, .ncols = p->ntable_cols, .data = data};
        for (size_t m = 0; m < nm; m++)
            emit_run(s, p, shown, m, &tb);
    }
}

int main(void)
{
    seen s = {0};
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    puts("/* Generated by tools/descriptor-strings from the problem registry\n"
         " * (src/engine/problems/list.h) for xgettext: not compiled. */");
    for (size_t i = 0; i < n; i++)
        emit_declared(&s, all[i]);
    for (size_t i = 0; i < n; i++)
        emit_runs(&s, all[i]);
    for (size_t i = 0; i < s.n; i++)
        free(s.text[i]);
    free(s.text);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        perror("descriptor-strings");
        return 1;
    }
    return 0;
}
