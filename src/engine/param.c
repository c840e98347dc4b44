#include "param.h"

#include <math.h>
#include <stdio.h> /* snprintf into memory only */
#include <stdlib.h>
#include <string.h>

void tl_param_range_text_in(const tl_param_def *def, const char *unit, char *buf, size_t len)
{
    const char *lo = (def->flags & TL_P_MIN_OPEN) ? "<" : "<=";
    const char *hi = (def->flags & TL_P_MAX_OPEN) ? "<" : "<=";
    snprintf(buf, len, "%.10g %s %s %s %.10g%s%s", def->min, lo, def->name, hi,
             def->max, unit[0] ? " " : "", unit);
}

void tl_error_add_range(tl_error *err, const tl_param_def *def)
{
    /* the range and its unit are clauses of their own, so the unit is
       translated and the rest needs no catalogue entry */
    const char *lo = (def->flags & TL_P_MIN_OPEN) ? "<" : "<=";
    const char *hi = (def->flags & TL_P_MAX_OPEN) ? "<" : "<=";
    tl_error_add(err, "%.10g %s %s %s %.10g", def->min, lo, def->name, hi, def->max);
    if (def->unit[0])
        tl_error_add(err, " %s", def->unit);
}

tl_param_kind tl_param_kind_of(const tl_param_def *def)
{
    if (def->kind == TL_PK_NUMBER && (def->flags & TL_P_INTEGER))
        return TL_PK_WHOLE;
    return def->kind;
}

const tl_choice *tl_param_option_of(const tl_param_def *def, double v)
{
    for (size_t i = 0; i < def->noptions; i++)
        if (def->options[i].value == v)
            return &def->options[i];
    return NULL;
}

const tl_choice *tl_param_option_parse(const tl_param_def *def, const char *text)
{
    for (size_t i = 0; i < def->noptions; i++)
        if (strcmp(def->options[i].name, text) == 0)
            return &def->options[i];
    double v;
    if (tl_parse_number(text, &v) == TL_OK)
        return tl_param_option_of(def, v);
    return NULL;
}

void tl_param_options_text(const tl_param_def *def, char *buf, size_t len)
{
    size_t at = 0;
    if (len)
        buf[0] = '\0';
    for (size_t i = 0; i < def->noptions && at < len; i++) {
        int n = snprintf(buf + at, len - at, "%s%s", i ? ", " : "", def->options[i].name);
        if (n < 0)
            break;
        at += (size_t)n;
    }
}

/* A choice or a switch: the value must be one of its options. */
static tl_status check_option(const tl_param_def *def, double v, tl_error *err)
{
    if (def->kind == TL_PK_SWITCH) {
        if (v == 0.0 || v == 1.0)
            return TL_OK;
        return tl_error_set(err, TL_EINVAL, "%s = %.10g is out of range: allowed off (0) or on (1)",
                            def->name, v);
    }
    if (tl_param_option_of(def, v))
        return TL_OK;
    char names[256];
    tl_param_options_text(def, names, sizeof names);
    return tl_error_set(err, TL_EINVAL, "%s = %.10g is not one of the options: %s", def->name,
                        v, names);
}

tl_status tl_param_check(const tl_param_def *def, double v, tl_error *err)
{
    if (def->kind == TL_PK_CHOICE || def->kind == TL_PK_SWITCH)
        return check_option(def, v, err);
    int ok = isfinite(v);
    if (ok)
        ok = (def->flags & TL_P_MIN_OPEN) ? v > def->min : v >= def->min;
    if (ok)
        ok = (def->flags & TL_P_MAX_OPEN) ? v < def->max : v <= def->max;
    if (ok && (def->flags & TL_P_INTEGER))
        ok = v == floor(v);
    if (ok)
        return TL_OK;
    tl_error_set(err, TL_EINVAL, "%s = %.10g is out of range: allowed ", def->name, v);
    tl_error_add_range(err, def);
    if (def->flags & TL_P_INTEGER)
        tl_error_add(err, ", a whole number");
    if (def->why)
        tl_error_add(err, " (%s)", def->why);
    return TL_EINVAL;
}

tl_status tl_params_to_si(const tl_param_def *defs, size_t n,
                          const double *shown, double *si, tl_error *err)
{
    for (size_t i = 0; i < n; i++) {
        tl_status st = tl_param_check(&defs[i], shown[i], err);
        if (st != TL_OK)
            return st;
        if (defs[i].kind == TL_PK_INTERVAL_END && i > 0 && shown[i] < shown[i - 1])
            return tl_error_set(err, TL_EINVAL,
                                "%s = %.10g..%.10g: the interval's lower end is above its upper end",
                                defs[i - 1].name, shown[i - 1], shown[i]);
        si[i] = shown[i] * defs[i].scale;
    }
    return TL_OK;
}

double tl_interval_point(double lo, double hi, long j, long n)
{
    if (n < 2)
        return lo;
    return j == n - 1 ? hi : lo + (hi - lo) * (double)j / (double)(n - 1);
}

int tl_param_find(const tl_param_def *defs, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(defs[i].name, name) == 0)
            return (int)i;
    return -1;
}

tl_status tl_parse_number(const char *text, double *out)
{
    char buf[64];
    size_t n = strlen(text);
    if (n == 0 || n >= sizeof buf)
        return TL_EINVAL;
    for (size_t i = 0; i <= n; i++)
        buf[i] = text[i] == ',' ? '.' : text[i];
    /* strtod accepts "inf", "nan" and hex; a parameter is a plain decimal */
    for (size_t i = 0; i < n; i++)
        if (!strchr("0123456789+-.eE", buf[i]))
            return TL_EINVAL;
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0' || !isfinite(v))
        return TL_EINVAL;
    *out = v;
    return TL_OK;
}
