/* trajlab ui: the open problem, its variant and the values of the form. */
#include "ui/ui-model.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app/app.h"
#include "io/table.h"

void ui_model_format(double v, char *buf, size_t len)
{
    snprintf(buf, len, "%.15g", v);
}

static tl_param_kind kind_of(const ui_model *m, size_t i)
{
    return tl_param_kind_of(&m->p->params[i]);
}

int ui_model_is_field(const ui_model *m, size_t i)
{
    return i < m->p->nparams && kind_of(m, i) != TL_PK_INTERVAL_END;
}

void ui_model_value_text(const ui_model *m, const double *v, size_t i, int digits, char *buf,
                         size_t len)
{
    tl_param_kind k = kind_of(m, i);
    if (k == TL_PK_NUMBER || k == TL_PK_WHOLE)
        snprintf(buf, len, "%.*g", digits, v[i]);
    else
        tl_app_value_text(m->p, v, i, buf, len);
}

/* Runs the problem's own feasibility check when every field is valid. */
static void check_all(ui_model *m)
{
    double si[TL_MAX_PARAMS];
    tl_error err;
    m->cross[0] = '\0';
    for (size_t i = 0; i < m->p->nparams; i++)
        if (m->err[i][0])
            return;
    if (tl_params_to_si(m->p->params, m->p->nparams, m->val, si, &err) != TL_OK ||
        (m->p->check && m->p->check(si, &err) != TL_OK))
        tl_app_say_error(&err, m->cross, sizeof m->cross);
}

/* Field i takes the values from v (both of an interval's), its text is
 * normalised and its error cleared. */
static void set_field(ui_model *m, size_t i, const double *v)
{
    m->val[i] = v[i];
    m->err[i][0] = '\0';
    if (kind_of(m, i) == TL_PK_INTERVAL && i + 1 < m->p->nparams) {
        m->val[i + 1] = v[i + 1];
        m->err[i + 1][0] = '\0';
        m->text[i + 1][0] = '\0';
    }
    if (kind_of(m, i) == TL_PK_INTERVAL_END)
        m->text[i][0] = '\0';
    else
        ui_model_value_text(m, m->val, i, 15, m->text[i], sizeof m->text[i]);
}

void ui_model_reset(ui_model *m)
{
    for (size_t i = 0; i < m->p->nparams; i++)
        if (ui_model_is_field(m, i))
            set_field(m, i, m->base);
    check_all(m);
}

void ui_model_reset_field(ui_model *m, size_t i)
{
    if (i >= m->p->nparams)
        return;
    if (!ui_model_is_field(m, i) && i > 0)
        i--; /* an interval's end: the interval */
    set_field(m, i, m->base);
    check_all(m);
}

tl_status ui_model_variant(ui_model *m, size_t n, tl_error *err)
{
    double v[TL_MAX_PARAMS];
    if (tl_app_values(m->p, &m->vars, n, v, err) != TL_OK)
        return TL_EINVAL;
    memcpy(m->base, v, m->p->nparams * sizeof v[0]);
    m->variant = n;
    m->task = NULL;
    ui_model_reset(m);
    return TL_OK;
}

tl_status ui_model_task(ui_model *m, const tl_preset *t, tl_error *err)
{
    double v[TL_MAX_PARAMS];
    if (tl_app_preset_values(m->p, t, v, err) != TL_OK)
        return TL_EINVAL;
    memcpy(m->base, v, m->p->nparams * sizeof v[0]);
    m->variant = 0;
    m->task = t;
    int k = t->method ? tl_problem_method_find(m->p, t->method) : -1;
    if (k >= 0)
        m->method = (tl_method)k;
    ui_model_reset(m);
    return TL_OK;
}

/* ---- choices, switches and the method --------------------------------- */

int ui_model_option(const ui_model *m, size_t i)
{
    const tl_param_def *d = &m->p->params[i];
    const tl_choice *c = kind_of(m, i) == TL_PK_CHOICE ? tl_param_option_of(d, m->val[i]) : NULL;
    return c ? (int)(c - d->options) : -1;
}

/* Value x into field i of a choice or a switch: always in range. */
static void set_value(ui_model *m, size_t i, double x)
{
    double v[TL_MAX_PARAMS];
    memcpy(v, m->val, sizeof v);
    v[i] = x;
    if (x != m->val[i] || m->err[i][0])
        m->dirty = 1;
    set_field(m, i, v);
    check_all(m);
}

tl_status ui_model_pick(ui_model *m, size_t i, size_t k)
{
    const tl_param_def *d = &m->p->params[i];
    if (kind_of(m, i) != TL_PK_CHOICE || k >= d->noptions)
        return TL_EINVAL;
    set_value(m, i, d->options[k].value);
    return TL_OK;
}

tl_status ui_model_cycle(ui_model *m, size_t i, int dir)
{
    if (i >= m->p->nparams)
        return TL_EINVAL;
    const tl_param_def *d = &m->p->params[i];
    if (kind_of(m, i) == TL_PK_SWITCH) {
        set_value(m, i, m->val[i] != 0 ? 0 : 1);
        return TL_OK;
    }
    if (kind_of(m, i) != TL_PK_CHOICE || d->noptions == 0)
        return TL_EINVAL;
    long n = (long)d->noptions, k = ui_model_option(m, i);
    k = k < 0 ? 0 : ((k + (dir < 0 ? -1 : 1)) % n + n) % n;
    return ui_model_pick(m, i, (size_t)k);
}

void ui_model_next_method(ui_model *m)
{
    size_t n;
    tl_problem_methods(m->p, &n);
    m->method = n ? (m->method + 1) % n : 0;
}

const char *ui_model_method_label(const ui_model *m)
{
    size_t n;
    const tl_method_def *d = tl_problem_methods(m->p, &n);
    return m->method < n ? d[m->method].label : "";
}

const char *ui_model_method_id(const ui_model *m)
{
    size_t n;
    const tl_method_def *d = tl_problem_methods(m->p, &n);
    return m->method < n ? d[m->method].id : "";
}

void ui_model_open(ui_model *m, const tl_problem *p, const char *datadir)
{
    tl_error err;
    memset(m, 0, sizeof *m);
    m->p = p;
    if (p->nparams > TL_MAX_PARAMS) {
        snprintf(m->load_err, sizeof m->load_err, "%s: too many parameters", p->id);
        m->p = NULL;
        return;
    }
    if (tl_variants_load(datadir, p, &m->vars, &err) != TL_OK) {
        tl_app_say_error(&err, m->load_err, sizeof m->load_err);
        memset(&m->vars, 0, sizeof m->vars);
    }
    ui_model_variant(m, m->vars.count > 0 ? 1 : 0, &err);
}

void ui_model_close(ui_model *m)
{
    ui_model_clear_table(m);
    if (m->p)
        tl_variants_free(&m->vars);
    memset(m, 0, sizeof *m);
}

static void trim(const char *text, char *out, size_t len)
{
    while (*text == ' ' || *text == '\t')
        text++;
    snprintf(out, len, "%s", text);
    size_t n = strlen(out);
    while (n > 0 && (out[n - 1] == ' ' || out[n - 1] == '\t'))
        out[--n] = '\0';
}

static int values_differ(const ui_model *m, const double *a, const double *b, size_t i)
{
    return a[i] != b[i] ||
           (kind_of(m, i) == TL_PK_INTERVAL && i + 1 < m->p->nparams && a[i + 1] != b[i + 1]);
}

tl_status ui_model_set_text(ui_model *m, size_t i, const char *text)
{
    char t[UI_TEXT_MAX];
    double v[TL_MAX_PARAMS];
    tl_error err;
    if (!ui_model_is_field(m, i))
        return TL_EINVAL;
    trim(text, t, sizeof t);
    snprintf(m->text[i], sizeof m->text[i], "%s", t);
    memcpy(v, m->val, sizeof v);
    if (tl_app_parse_param(m->p, i, t, v, &err) != TL_OK) {
        tl_app_say_error(&err, m->err[i], sizeof m->err[i]);
    } else {
        if (values_differ(m, v, m->val, i))
            m->dirty = 1;
        set_field(m, i, v);
        check_all(m);
        return TL_OK;
    }
    m->dirty = 1;
    m->cross[0] = '\0';
    return TL_EINVAL;
}

int ui_model_edited(const ui_model *m, size_t i)
{
    return ui_model_is_field(m, i) &&
           (m->err[i][0] != '\0' || values_differ(m, m->val, m->base, i));
}

size_t ui_model_nedited(const ui_model *m)
{
    size_t n = 0;
    for (size_t i = 0; m->p && i < m->p->nparams; i++)
        n += ui_model_edited(m, i) != 0;
    return n;
}

const char *ui_model_block(const ui_model *m)
{
    if (!m->p)
        return "no problem is open";
    for (size_t i = 0; i < m->p->nparams; i++)
        if (m->err[i][0])
            return m->err[i];
    return m->cross[0] ? m->cross : NULL;
}

/* ---- the table input ----------------------------------------------------- */

/* Every load gets a serial of its own, so that a result can tell whether
 * it was computed with the table now in use (a reload of an edited file
 * is another table, though its path is the same). */
static unsigned last_serial;

/* The absolute form of path: the session is restored from whatever
 * directory trajlab is started in next time. */
static tl_status absolute_path(const char *path, char *out, size_t len, tl_error *err)
{
    char full[PATH_MAX];
    const char *use = realpath(path, full) ? full : path;
    if (strlen(use) >= len)
        return tl_error_set(err, TL_EINVAL, "%s: the path is too long (at most %zu bytes)",
                            path, len - 1);
    snprintf(out, len, "%s", use);
    return TL_OK;
}

tl_status ui_model_load_table(ui_model *m, const char *path, tl_error *err)
{
    char full[sizeof m->table_path];
    tl_table t;
    if (!m->p || !m->p->table_cols)
        return tl_error_set(err, TL_EINVAL, "%s takes no table input", m->p ? m->p->id : "-");
    /* tl_table_load refuses what is not a regular file, without blocking */
    if (absolute_path(path, full, sizeof full, err) != TL_OK)
        return TL_EINVAL;
    tl_status st = tl_app_table_load(m->p, path, &t, err);
    if (st != TL_OK)
        return st; /* the table in use stays */
    ui_model_clear_table(m);
    m->table = t;
    snprintf(m->table_path, sizeof m->table_path, "%s", full);
    if (++last_serial == 0) /* 0 means "no table" */
        last_serial = 1;
    m->table_serial = last_serial;
    return TL_OK;
}

void ui_model_clear_table(ui_model *m)
{
    tl_table_free(&m->table);
    memset(&m->table, 0, sizeof m->table);
    m->table_path[0] = '\0';
    m->table_serial = 0;
}

const tl_table *ui_model_table(const ui_model *m)
{
    return m->table.data ? &m->table : NULL;
}

const char *ui_model_table_name(const ui_model *m)
{
    const char *slash = strrchr(m->table_path, '/');
    return !m->table.data ? "" : slash ? slash + 1 : m->table_path;
}

/* ---- the session ------------------------------------------------------- */

void ui_model_save(const ui_model *m, ui_state *s)
{
    s->problem[0] = '\0';
    s->variant = 0;
    s->task[0] = '\0';
    s->method[0] = '\0';
    s->nset = 0;
    s->table[0] = '\0';
    if (!m->p)
        return;
    snprintf(s->problem, sizeof s->problem, "%s", m->p->id);
    s->variant = m->variant;
    if (m->task)
        snprintf(s->task, sizeof s->task, "%s", m->task->id);
    /* the default method too: a task that names another would take that
       one back at the restore */
    snprintf(s->method, sizeof s->method, "%s", ui_model_method_id(m));
    if (m->table.data)
        snprintf(s->table, sizeof s->table, "%s", m->table_path);
    for (size_t i = 0; i < m->p->nparams; i++) {
        if (!ui_model_is_field(m, i) || !ui_model_edited(m, i))
            continue;
        ui_state_set *e = &s->set[s->nset++];
        snprintf(e->name, sizeof e->name, "%s", m->p->params[i].name);
        if (m->err[i][0]) /* invalid: kept as typed, to come back invalid */
            snprintf(e->value, sizeof e->value, "%s", m->text[i]);
        else
            ui_model_value_text(m, m->val, i, 17, e->value, sizeof e->value);
    }
}

/* The variant or task of the state, and its method. */
static tl_status restore_origin(ui_model *m, const ui_state *s, tl_error *err)
{
    const tl_preset *t = s->task[0] ? tl_problem_preset(m->p, s->task) : NULL;
    if (s->task[0] && !t)
        return tl_error_set(err, TL_EINVAL, "%s has no task %s", m->p->id, s->task);
    if (t ? ui_model_task(m, t, err) != TL_OK : ui_model_variant(m, s->variant, err) != TL_OK)
        return TL_EINVAL;
    int k = s->method[0] ? tl_problem_method_find(m->p, s->method) : -1;
    if (k >= 0)
        m->method = (tl_method)k;
    else if (!t)
        m->method = 0;
    return TL_OK;
}

/* Adds "name=value" to m->dropped: the interface lists them. */
static void note_dropped(ui_model *m, const char *name, const char *value)
{
    size_t used = strlen(m->dropped);
    snprintf(m->dropped + used, sizeof m->dropped - used, "%s%s=%s", used ? ", " : "", name,
             value);
}

size_t ui_model_restore(ui_model *m, const ui_state *s)
{
    tl_error err;
    size_t applied = 0;
    m->dropped[0] = '\0';
    if (!m->p || strcmp(s->problem, m->p->id) != 0)
        return 0;
    if (restore_origin(m, s, &err) != TL_OK) {
        char v[32];
        snprintf(v, sizeof v, "%zu", s->variant);
        note_dropped(m, s->task[0] ? "task" : "variant", s->task[0] ? s->task : v);
        for (size_t k = 0; k < s->nset; k++) /* edits of a base that is gone */
            note_dropped(m, s->set[k].name, s->set[k].value);
        return 0;
    }
    for (size_t k = 0; k < s->nset; k++) {
        int i = tl_param_find(m->p->params, m->p->nparams, s->set[k].name);
        double v[TL_MAX_PARAMS];
        memcpy(v, m->val, sizeof v);
        if (i < 0 || !ui_model_is_field(m, (size_t)i)) {
            note_dropped(m, s->set[k].name, s->set[k].value);
            continue;
        }
        if (tl_app_parse_param(m->p, (size_t)i, s->set[k].value, v, &err) == TL_OK) {
            set_field(m, (size_t)i, v);
        } else if (kind_of(m, (size_t)i) == TL_PK_CHOICE ||
                   kind_of(m, (size_t)i) == TL_PK_SWITCH) {
            /* nothing types into these: the field could not show the text */
            note_dropped(m, s->set[k].name, s->set[k].value);
            continue;
        } else {
            /* an invalid edit (or a value the range no longer allows)
             * comes back as it was left: marked, with its reason */
            snprintf(m->text[i], sizeof m->text[i], "%s", s->set[k].value);
            tl_app_say_error(&err, m->err[i], sizeof m->err[i]);
        }
        applied++;
    }
    check_all(m);
    /* not exported in this session: quitting or opening another problem
       asks before they go, as for edits made now */
    m->dirty = ui_model_nedited(m) > 0;
    return applied;
}

tl_status ui_model_restore_table(ui_model *m, const ui_state *s, tl_error *err)
{
    if (!m->p || strcmp(s->problem, m->p->id) != 0 || !s->table[0])
        return TL_OK;
    ui_model_clear_table(m);
    return ui_model_load_table(m, s->table, err);
}
