#include "result.h"

#include <stdarg.h>
#include <stdio.h> /* vsnprintf into memory only */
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
    tl_result_init(r);
}

static tl_summary_item *next_item(tl_result *r, const char *name, const char *label)
{
    if (r->nsummary >= TL_MAX_SUMMARY)
        return NULL;
    tl_summary_item *it = &r->summary[r->nsummary++];
    memset(it, 0, sizeof *it);
    it->name = name;
    it->label = label;
    it->unit = "";
    it->scale = 1.0;
    return it;
}

void tl_result_number(tl_result *r, const char *name, const char *label,
                      const char *unit, double scale, double value_si)
{
    tl_summary_item *it = next_item(r, name, label);
    if (it) {
        it->kind = TL_VAL_NUMBER;
        it->unit = unit;
        it->scale = scale;
        it->value = value_si;
    }
}

void tl_result_bool(tl_result *r, const char *name, const char *label, int v)
{
    tl_summary_item *it = next_item(r, name, label);
    if (it) {
        it->kind = TL_VAL_BOOL;
        it->value = v ? 1.0 : 0.0;
    }
}

void tl_result_text(tl_result *r, const char *name, const char *label,
                    const char *text)
{
    tl_summary_item *it = next_item(r, name, label);
    if (it) {
        it->kind = TL_VAL_TEXT;
        it->text = text;
    }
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
    return NULL;
}

tl_status tl_result_fail(tl_result *r, tl_status code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    r->status = code;
    tl_msg_vset(r->message, sizeof r->message, &r->message_parts, fmt, ap);
    va_end(ap);
    return code;
}

tl_status tl_result_fail_error(tl_result *r, const tl_error *err)
{
    r->status = err->code;
    memcpy(r->message, err->msg, sizeof r->message);
    r->message_parts = err->parts;
    return err->code;
}
