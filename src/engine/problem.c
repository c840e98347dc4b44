/* trajlab: running a problem and checking its descriptor. */
#include <math.h>
#include <string.h>

#include "problem.h"

const tl_method_def tl_methods_standard[2] = {
    {"accurate", "accurate (Newton, CVODE)"},
    {"book", "the book's method (fixed-point iteration, RK4)"},
};

static const tl_method_def only_method[1] = {{"default", "the problem's method"}};

const tl_method_def *tl_problem_methods(const tl_problem *p, size_t *count)
{
    if (!p->methods || p->nmethods == 0) {
        *count = 1;
        return only_method;
    }
    *count = p->nmethods;
    return p->methods;
}

int tl_problem_method_find(const tl_problem *p, const char *id)
{
    size_t n;
    const tl_method_def *m = tl_problem_methods(p, &n);
    for (size_t i = 0; i < n; i++)
        if (strcmp(m[i].id, id) == 0)
            return (int)i;
    return -1;
}

const tl_preset *tl_problem_preset(const tl_problem *p, const char *id)
{
    for (size_t i = 0; i < p->npresets; i++)
        if (strcmp(p->presets[i].id, id) == 0)
            return &p->presets[i];
    return NULL;
}

int tl_preset_next(const char **s, char *one, size_t len)
{
    const char *at = *s + strspn(*s, " ");
    size_t n = strcspn(at, " ");
    if (n == 0)
        return 0;
    if (n >= len)
        return -1;
    memcpy(one, at, n);
    one[n] = '\0';
    *s = at + n;
    return 1;
}

tl_series *tl_result_new_series(tl_result *res, const tl_series_def *def)
{
    tl_series *s = tl_series_new(def->name, def->cols, def->ncols);
    if (tl_result_add_series(res, s) != TL_OK) {
        tl_result_fail(res, TL_ENOMEM, "out of memory");
        return NULL;
    }
    return s;
}

tl_series *tl_result_new_history(tl_result *res, const tl_series_def *def)
{
    tl_series *s = tl_series_new(def->name, def->cols, def->ncols);
    if (!s) {
        tl_result_fail(res, TL_ENOMEM, "out of memory");
        return NULL;
    }
    tl_series_free(res->history);
    res->history = s;
    return s;
}

static const tl_series_def *series_def(const tl_problem *p, const char *name)
{
    for (size_t i = 0; i < p->nseries; i++)
        if (strcmp(p->series[i].name, name) == 0)
            return &p->series[i];
    return NULL;
}

/* Every series of a result must be one the problem declares, with the
 * declared columns: figures and exports are checked against those. */
static tl_status check_produced(const tl_problem *p, tl_result *res)
{
    for (size_t i = 0; i < res->nseries; i++) {
        const tl_series_def *d = series_def(p, res->series[i]->name);
        if (!d || d->cols != res->series[i]->cols)
            return tl_result_fail(res, TL_EINFEASIBLE, "%s: the run made the series '%s', "
                                  "which the problem does not declare", p->id,
                                  res->series[i]->name);
    }
    return TL_OK;
}

tl_status tl_problem_run(const tl_problem *p, const double *shown,
                         const tl_run_opts *opts, tl_result *res)
{
    double si[TL_MAX_PARAMS];
    tl_error err;
    tl_run_opts defaults = {0};
    size_t nmethods;
    if (!opts)
        opts = &defaults;
    tl_problem_methods(p, &nmethods);
    if (p->nparams > TL_MAX_PARAMS)
        return tl_result_fail(res, TL_EINVAL, "%s: too many parameters", p->id);
    if (opts->method >= nmethods)
        return tl_result_fail(res, TL_EINVAL, "method = %zu is out of range: allowed 0 <= method <= %zu",
                              opts->method, nmethods - 1);
    if (opts->table && !p->table_cols)
        return tl_result_fail(res, TL_EINVAL, "%s takes no table input", p->id);
    if (opts->table && opts->table->ncols != p->ntable_cols)
        return tl_result_fail(res, TL_EINVAL, "%s: the table has %zu columns, %zu expected",
                              p->id, opts->table->ncols, p->ntable_cols);
    if (opts->table && p->table_check && p->table_check(opts->table, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    if (tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK ||
        (p->check && p->check(si, &err) != TL_OK))
        return tl_result_fail_error(res, &err);
    if (tl_result_bind(res, p->outputs, p->noutputs) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    res->status = TL_OK;
    tl_status st = p->run(si, opts, res);
    if (st != TL_OK && res->status == TL_OK)
        tl_result_fail(res, st, "%s", tl_status_name(st));
    if (res->status == TL_OK)
        check_produced(p, res);
    return res->status;
}

/* ---- tl_problem_validate ---------------------------------------------- */

static int output_index(const tl_problem *p, const char *name)
{
    for (size_t i = 0; i < p->noutputs; i++)
        if (strcmp(p->outputs[i].name, name) == 0)
            return (int)i;
    return -1;
}

static int has_col(const tl_series_def *d, const char *name)
{
    for (size_t i = 0; i < d->ncols; i++)
        if (strcmp(d->cols[i].name, name) == 0)
            return 1;
    return 0;
}

/* A summary value a figure names: declared, and a number. */
static tl_status need_output(const tl_problem *p, const char *fig, const char *what,
                             const char *name, tl_error *err)
{
    int k = output_index(p, name);
    if (k < 0)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: %s names the output '%s', "
                            "which is not declared", p->id, fig, what, name);
    if (p->outputs[k].kind != TL_VAL_NUMBER)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: %s names the output '%s', "
                            "which is not a number", p->id, fig, what, name);
    return TL_OK;
}

static tl_status need_column(const tl_problem *p, const char *fig, const tl_series_def *d,
                             const char *col, tl_error *err)
{
    if (!col)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: a curve of series '%s' names "
                            "no column", p->id, fig, d->name);
    if (!has_col(d, col))
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: the series '%s' has no column "
                            "'%s'", p->id, fig, d->name, col);
    return TL_OK;
}

#define TRY(x)                                                                            \
    do {                                                                                  \
        if ((x) != TL_OK)                                                                 \
            return TL_EINVAL;                                                             \
    } while (0)

static tl_status validate_curve(const tl_problem *p, const tl_figure_def *f,
                                const tl_fig_curve *c, tl_error *err)
{
    if (c->conic_p) {
        TRY(need_output(p, f->id, "a conic", c->conic_p, err));
        if (c->conic_e) TRY(need_output(p, f->id, "a conic", c->conic_e, err));
        if (c->conic_omega) TRY(need_output(p, f->id, "a conic", c->conic_omega, err));
        if (c->conic_nu_from) TRY(need_output(p, f->id, "a conic", c->conic_nu_from, err));
        if (c->conic_nu_to) TRY(need_output(p, f->id, "a conic", c->conic_nu_to, err));
        if (!c->series)
            return TL_OK;
    }
    if (!c->series)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: a curve has neither a series "
                            "nor a conic", p->id, f->id);
    const tl_series_def *d = series_def(p, c->series);
    if (!d)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: the curve names the series "
                            "'%s', which is not declared", p->id, f->id, c->series);
    TRY(need_column(p, f->id, d, c->x, err));
    TRY(need_column(p, f->id, d, c->y, err));
    if (c->z) TRY(need_column(p, f->id, d, c->z, err));
    return TL_OK;
}

static const tl_series_def *first_series(const tl_problem *p, const tl_figure_def *f)
{
    for (size_t i = 0; i < f->ncurves; i++)
        if (f->curves[i].series)
            return series_def(p, f->curves[i].series);
    return NULL;
}

static tl_status validate_figure(const tl_problem *p, const tl_figure_def *f, tl_error *err)
{
    if (!f->id || !f->title || f->ncurves == 0 || f->ncurves > TL_FIG_MAX_CURVES ||
        f->nmarks > TL_FIG_MAX_MARKS)
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: an id, a title and 1..%d curves "
                            "are needed", p->id, f->id ? f->id : "?", TL_FIG_MAX_CURVES);
    for (size_t i = 0; i < f->ncurves; i++)
        TRY(validate_curve(p, f, &f->curves[i], err));
    const tl_series_def *first = first_series(p, f);
    if (f->group_by && (!first || !has_col(first, f->group_by)))
        return tl_error_set(err, TL_EINVAL, "%s: figure %s: group_by names '%s', not a "
                            "column of its first series", p->id, f->id, f->group_by);
    for (size_t i = 0; i < f->nmarks; i++) {
        const tl_fig_mark *m = &f->marks[i];
        if (m->summary) TRY(need_output(p, f->id, "a mark", m->summary, err));
        if (m->y) TRY(need_output(p, f->id, "a mark", m->y, err));
        if (m->x2) TRY(need_output(p, f->id, "a mark", m->x2, err));
        if (m->y2) TRY(need_output(p, f->id, "a mark", m->y2, err));
        if (!m->summary && (m->curve >= f->ncurves || !f->curves[m->curve].series))
            return tl_error_set(err, TL_EINVAL, "%s: figure %s: a start mark names curve "
                                "%zu, which has no series", p->id, f->id, m->curve);
    }
    if (f->threshold) TRY(need_output(p, f->id, "the threshold", f->threshold, err));
    if (f->body_radius) TRY(need_output(p, f->id, "the body radius", f->body_radius, err));
    if (f->xlabel_output) {
        int k = output_index(p, f->xlabel_output);
        if (k < 0 || p->outputs[k].kind != TL_VAL_TEXT)
            return tl_error_set(err, TL_EINVAL, "%s: figure %s: the x label names the output "
                                "'%s', which is %s", p->id, f->id, f->xlabel_output,
                                k < 0 ? "not declared" : "not a text");
    }
    return TL_OK;
}

static tl_status validate_param(const tl_problem *p, size_t i, tl_error *err)
{
    const tl_param_def *d = &p->params[i];
    tl_error ignored;
    if (tl_param_find(p->params, i, d->name) >= 0)
        return tl_error_set(err, TL_EINVAL, "%s: two parameters are called '%s'", p->id,
                            d->name);
    if (d->kind == TL_PK_CHOICE && (!d->options || d->noptions == 0))
        return tl_error_set(err, TL_EINVAL, "%s: the choice '%s' has no options", p->id,
                            d->name);
    if (d->kind == TL_PK_INTERVAL &&
        (i + 1 >= p->nparams || p->params[i + 1].kind != TL_PK_INTERVAL_END))
        return tl_error_set(err, TL_EINVAL, "%s: the interval '%s' is not followed by its "
                            "end", p->id, d->name);
    if (d->kind == TL_PK_INTERVAL_END && (i == 0 || p->params[i - 1].kind != TL_PK_INTERVAL))
        return tl_error_set(err, TL_EINVAL, "%s: '%s' ends no interval", p->id, d->name);
    if (tl_param_check(d, d->def, &ignored) != TL_OK)
        return tl_error_set(err, TL_EINVAL, "%s: the default of '%s' is not a valid value",
                            p->id, d->name);
    return TL_OK;
}

/* "a=1 b=flat c=0..2": each assignment names a parameter. */
static tl_status validate_preset(const tl_problem *p, const tl_preset *t, tl_error *err)
{
    if (!t->id || !t->title || !t->statement || !t->values)
        return tl_error_set(err, TL_EINVAL, "%s: a task needs an id, a title, a statement "
                            "and values", p->id);
    if (t->method && tl_problem_method_find(p, t->method) < 0)
        return tl_error_set(err, TL_EINVAL, "%s: task %s names the method '%s', which the "
                            "problem does not have", p->id, t->id, t->method);
    const char *s = t->values;
    char one[256];
    int got;
    while ((got = tl_preset_next(&s, one, sizeof one)) != 0) {
        char *eq = strchr(one, '=');
        if (got < 0 || !eq || eq == one)
            return tl_error_set(err, TL_EINVAL, "%s: task %s: an assignment is not NAME=VALUE "
                                "(or is too long)", p->id, t->id);
        *eq = '\0';
        if (tl_param_find(p->params, p->nparams, one) < 0)
            return tl_error_set(err, TL_EINVAL, "%s: task %s sets '%s', which is not a "
                                "parameter", p->id, t->id, one);
    }
    return TL_OK;
}

static tl_status validate_names(const tl_problem *p, tl_error *err)
{
    for (size_t i = 0; i < p->noutputs; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(p->outputs[i].name, p->outputs[j].name) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: two outputs are called '%s'", p->id,
                                    p->outputs[i].name);
    for (size_t i = 0; i < p->nseries; i++) {
        if (strlen(p->series[i].name) >= TL_NAME_MAX)
            return tl_error_set(err, TL_EINVAL, "%s: the series name '%s' is too long", p->id,
                                p->series[i].name);
        for (size_t j = 0; j < i; j++)
            if (strcmp(p->series[i].name, p->series[j].name) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: two series are called '%s'", p->id,
                                    p->series[i].name);
    }
    for (size_t i = 0; i < p->nfigures; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(p->figures[i].id, p->figures[j].id) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: two figures are called '%s'", p->id,
                                    p->figures[i].id);
    for (size_t i = 0; i < p->npresets; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(p->presets[i].id, p->presets[j].id) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: two tasks are numbered %s", p->id,
                                    p->presets[i].id);
    return TL_OK;
}

/* The report's items are declared outputs, each once; its print interval
 * a finite, non-negative time. */
static tl_status validate_report(const tl_problem *p, tl_error *err)
{
    if (!(p->report_print >= 0.0) || !isfinite(p->report_print))
        return tl_error_set(err, TL_EINVAL, "%s: report print interval %g s; needs 0 or more",
                            p->id, p->report_print);
    if (p->nreport_items && !p->report_items)
        return tl_error_set(err, TL_EINVAL, "%s: %zu report items but no list", p->id,
                            p->nreport_items);
    for (size_t i = 0; i < p->nreport_items; i++) {
        const char *n = p->report_items[i];
        size_t k = 0;
        while (k < p->noutputs && !(n && strcmp(p->outputs[k].name, n) == 0))
            k++;
        if (k == p->noutputs)
            return tl_error_set(err, TL_EINVAL, "%s: report item '%s' is not a declared output",
                                p->id, n ? n : "(null)");
        for (size_t j = 0; j < i; j++)
            if (strcmp(p->report_items[j], n) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: report item '%s' is listed twice",
                                    p->id, n);
    }
    return TL_OK;
}

tl_status tl_problem_validate(const tl_problem *p, tl_error *err)
{
    if (!p->id || !p->title || !p->run || p->nparams > TL_MAX_PARAMS)
        return tl_error_set(err, TL_EINVAL, "%s: an id, a title, a run and at most %d "
                            "parameters are needed", p->id ? p->id : "?", TL_MAX_PARAMS);
    for (size_t i = 0; i < p->nparams; i++)
        TRY(validate_param(p, i, err));
    TRY(validate_names(p, err));
    for (size_t i = 0; i < p->nfigures; i++)
        TRY(validate_figure(p, &p->figures[i], err));
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    for (size_t i = 0; i < nm; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(m[i].id, m[j].id) == 0)
                return tl_error_set(err, TL_EINVAL, "%s: two methods are called '%s'", p->id,
                                    m[i].id);
    for (size_t i = 0; i < p->npresets; i++)
        TRY(validate_preset(p, &p->presets[i], err));
    TRY(validate_report(p, err));
    return TL_OK;
}

const char *const *tl_problem_report_items(const tl_problem *p, size_t *count)
{
    *count = p->report_items ? p->nreport_items : 0;
    return p->report_items;
}
