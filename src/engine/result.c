#include "result.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */
#include <stdlib.h>
#include <string.h>

void tl_result_init(tl_result *r)
{
    memset(r, 0, sizeof *r);
}

void tl_result_free(tl_result *r)
{
    for (size_t i = 0; i < r->nseries; i++)
        tl_series_free(r->series[i]);
    tl_series_free(r->history);
    free(r->summary);
    tl_result_init(r);
}

tl_status tl_result_bind(tl_result *r, const tl_output_def *defs, size_t n)
{
    free(r->summary);
    r->summary = NULL;
    r->nsummary = 0;
    if (n == 0)
        return TL_OK;
    r->summary = calloc(n, sizeof *r->summary);
    if (!r->summary)
        return TL_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        tl_summary_item *it = &r->summary[i];
        it->name = defs[i].name;
        it->label = defs[i].label;
        it->unit = defs[i].unit ? defs[i].unit : "";
        it->scale = defs[i].scale != 0.0 ? defs[i].scale : 1.0;
        it->kind = defs[i].kind;
        it->value = NAN;
    }
    r->nsummary = n;
    return TL_OK;
}

static tl_summary_item *item(tl_result *r, size_t idx, tl_value_kind kind)
{
    if (idx >= r->nsummary || r->summary[idx].kind != kind)
        return NULL;
    return &r->summary[idx];
}

void tl_result_set(tl_result *r, size_t idx, double value_si)
{
    tl_summary_item *it = item(r, idx, TL_VAL_NUMBER);
    if (it) {
        it->value = value_si;
        it->set = 1;
    }
}

void tl_result_set_bool(tl_result *r, size_t idx, int v)
{
    tl_summary_item *it = item(r, idx, TL_VAL_BOOL);
    if (it) {
        it->value = v ? 1.0 : 0.0;
        it->set = 1;
    }
}

void tl_result_set_text(tl_result *r, size_t idx, const char *text)
{
    tl_summary_item *it = item(r, idx, TL_VAL_TEXT);
    if (it && text) {
        it->text = text;
        it->set = 1;
    }
}

int tl_result_is_set(const tl_result *r, size_t idx)
{
    return idx < r->nsummary && r->summary[idx].set;
}

double tl_result_get(const tl_result *r, size_t idx)
{
    return tl_result_is_set(r, idx) ? r->summary[idx].value : NAN;
}

tl_status tl_result_add_series(tl_result *r, tl_series *s)
{
    if (!s)
        return TL_ENOMEM;
    if (r->nseries >= TL_MAX_SERIES) {
        tl_series_free(s);
        return TL_ENOMEM;
    }
    r->series[r->nseries++] = s;
    return TL_OK;
}

const tl_summary_item *tl_result_find(const tl_result *r, const char *name)
{
    for (size_t i = 0; i < r->nsummary; i++)
        if (strcmp(r->summary[i].name, name) == 0)
            return &r->summary[i];
    return NULL;
}

tl_series *tl_result_series(const tl_result *r, const char *name)
{
    for (size_t i = 0; i < r->nseries; i++)
        if (strcmp(r->series[i]->name, name) == 0)
            return r->series[i];
    /* the iteration history is a series too, for the figures that plot it */
    if (r->history && strcmp(r->history->name, name) == 0)
        return r->history;
    return NULL;
}

tl_status tl_result_fail(tl_result *r, tl_status code, const char *fmt, ...)
{
    /* formatted aside first: an argument may be r's own message */
    tl_error out;
    va_list ap;
    va_start(ap, fmt);
    tl_msg_vset(out.msg, sizeof out.msg, &out.parts, fmt, ap);
    va_end(ap);
    r->status = code;
    memcpy(r->message, out.msg, sizeof r->message);
    r->message_parts = out.parts;
    return code;
}

void tl_result_note(tl_result *r, const char *fmt, ...)
{
    tl_error out;
    va_list ap;
    va_start(ap, fmt);
    tl_msg_vset(out.msg, sizeof out.msg, &out.parts, fmt, ap);
    va_end(ap);
    memcpy(r->message, out.msg, sizeof r->message);
    r->message_parts = out.parts;
}

tl_status tl_result_fail_error(tl_result *r, const tl_error *err)
{
    /* a failure always says something (issue 14: a solver that returned
     * a code without a message left "trajlab: " alone) */
    if (err->code != TL_OK && err->msg[0] == '\0')
        return tl_result_fail(r, err->code,
                              "the computation failed (%s) without saying why",
                              tl_status_name(err->code));
    r->status = err->code;
    memcpy(r->message, err->msg, sizeof r->message);
    r->message_parts = err->parts;
    return err->code;
}
