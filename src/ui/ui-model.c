/* trajlab ui: the open problem, its variant and the values of the form. */
#include "ui/ui-model.h"

#include <stdio.h>
#include <string.h>

#include "app/app.h"

void ui_model_format(double v, char *buf, size_t len)
{
    snprintf(buf, len, "%.15g", v);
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
        snprintf(m->cross, sizeof m->cross, "%s", err.msg);
}

static void set_field(ui_model *m, size_t i, double v)
{
    m->val[i] = v;
    m->err[i][0] = '\0';
    ui_model_format(v, m->text[i], sizeof m->text[i]);
}

void ui_model_reset(ui_model *m)
{
    for (size_t i = 0; i < m->p->nparams; i++)
        set_field(m, i, m->base[i]);
    check_all(m);
}

void ui_model_reset_field(ui_model *m, size_t i)
{
    if (i >= m->p->nparams)
        return;
    set_field(m, i, m->base[i]);
    check_all(m);
}

tl_status ui_model_variant(ui_model *m, size_t n, tl_error *err)
{
    double v[TL_MAX_PARAMS];
    if (tl_app_values(m->p, &m->vars, n, v, err) != TL_OK)
        return TL_EINVAL;
    memcpy(m->base, v, m->p->nparams * sizeof v[0]);
    m->variant = n;
    ui_model_reset(m);
    return TL_OK;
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
        snprintf(m->load_err, sizeof m->load_err, "%s", err.msg);
        memset(&m->vars, 0, sizeof m->vars);
    }
    ui_model_variant(m, m->vars.count > 0 ? 1 : 0, &err);
}

void ui_model_close(ui_model *m)
{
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

tl_status ui_model_set_text(ui_model *m, size_t i, const char *text)
{
    const tl_param_def *d = &m->p->params[i];
    char t[UI_TEXT_MAX], range[96];
    double v;
    tl_error err;
    trim(text, t, sizeof t);
    snprintf(m->text[i], sizeof m->text[i], "%s", t);
    tl_param_range_text(d, range, sizeof range);
    if (!t[0]) {
        snprintf(m->err[i], sizeof m->err[i], "%s: enter a value: allowed %s", d->name, range);
    } else if (tl_parse_number(t, &v) != TL_OK) {
        snprintf(m->err[i], sizeof m->err[i], "%s = \"%s\" is not a number: allowed %s",
                 d->name, t, range);
    } else if (tl_param_check(d, v, &err) != TL_OK) {
        snprintf(m->err[i], sizeof m->err[i], "%s", err.msg);
    } else {
        if (v != m->val[i])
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
    return m->err[i][0] != '\0' || m->val[i] != m->base[i];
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

void ui_model_save(const ui_model *m, ui_state *s)
{
    s->problem[0] = '\0';
    s->variant = 0;
    s->nset = 0;
    if (!m->p)
        return;
    snprintf(s->problem, sizeof s->problem, "%s", m->p->id);
    s->variant = m->variant;
    for (size_t i = 0; i < m->p->nparams; i++) {
        if (m->val[i] == m->base[i])
            continue;
        ui_state_set *e = &s->set[s->nset++];
        snprintf(e->name, sizeof e->name, "%s", m->p->params[i].name);
        e->value = m->val[i];
    }
}

size_t ui_model_restore(ui_model *m, const ui_state *s)
{
    tl_error err;
    size_t applied = 0;
    if (!m->p || strcmp(s->problem, m->p->id) != 0)
        return 0;
    if (ui_model_variant(m, s->variant, &err) != TL_OK)
        return 0;
    for (size_t k = 0; k < s->nset; k++) {
        int i = tl_param_find(m->p->params, m->p->nparams, s->set[k].name);
        if (i < 0 || tl_param_check(&m->p->params[i], s->set[k].value, &err) != TL_OK)
            continue;
        set_field(m, (size_t)i, s->set[k].value);
        applied++;
    }
    check_all(m);
    return applied;
}
