#include "io/values.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

tl_status tl_value_parse_number(const tl_param_def *d, const char *text, double *v,
                                tl_error *err)
{
    if (!text[0]) {
        tl_error_set(err, TL_EINVAL, "%s: enter a value: allowed ", d->name);
        tl_error_add_range(err, d);
        return TL_EINVAL;
    }
    if (tl_parse_number(text, v) != TL_OK) {
        tl_error_set(err, TL_EINVAL, "%s = \"%s\" is not a number: allowed ", d->name, text);
        tl_error_add_range(err, d);
        return TL_EINVAL;
    }
    return tl_param_check(d, *v, err);
}

/* An empty text: the message names the field and what it takes. */
static tl_status empty_value(const tl_param_def *d, tl_error *err)
{
    tl_param_kind k = tl_param_kind_of(d);
    if (k == TL_PK_CHOICE) {
        char names[256];
        tl_param_options_text(d, names, sizeof names);
        return tl_error_set(err, TL_EINVAL, "%s: enter a value: one of %s", d->name, names);
    }
    if (k == TL_PK_SWITCH)
        return tl_error_set(err, TL_EINVAL, "%s: enter a value: on or off", d->name);
    double v;
    return tl_value_parse_number(d, "", &v, err);
}

/* A choice: an option's name, or its value (the numbers that sessions
 * and scripts from before the choice kinds used: gmodel=2). */
static tl_status parse_choice(const tl_param_def *d, const char *text, double *v,
                              tl_error *err)
{
    const tl_choice *c = tl_param_option_parse(d, text);
    if (c) {
        *v = c->value;
        return TL_OK;
    }
    char names[256];
    tl_param_options_text(d, names, sizeof names);
    return tl_error_set(err, TL_EINVAL, "%s = \"%s\" is not one of the options: %s", d->name,
                        text, names);
}

static tl_status parse_switch(const tl_param_def *d, const char *text, double *v,
                              tl_error *err)
{
    static const char *const on[] = {"on", "yes", "1"}, *const off[] = {"off", "no", "0"};
    for (size_t k = 0; k < sizeof on / sizeof on[0]; k++) {
        if (strcmp(text, on[k]) == 0) {
            *v = 1.0;
            return TL_OK;
        }
        if (strcmp(text, off[k]) == 0) {
            *v = 0.0;
            return TL_OK;
        }
    }
    return tl_error_set(err, TL_EINVAL, "%s = \"%s\": allowed on or off (yes/no, 1/0)", d->name,
                        text);
}

/* "lo..hi" or one number (lo = hi): each end a number in its range, the
 * lower end not above the upper one. */
static tl_status parse_interval(const tl_param_def *lo_def, const tl_param_def *hi_def,
                                const char *text, double *lo, double *hi, tl_error *err)
{
    const char *dots = strstr(text, "..");
    if (!dots)
        return tl_value_parse_number(lo_def, text, lo, err) == TL_OK && (*hi = *lo, 1)
                   ? tl_param_check(hi_def, *hi, err)
                   : TL_EINVAL;
    char a[64];
    size_t n = (size_t)(dots - text);
    if (n >= sizeof a || !n || !dots[2] || dots[2] == '.' || strstr(dots + 2, ".."))
        return tl_error_set(err, TL_EINVAL,
                            "%s = \"%s\" is not an interval: expected LO..HI or one number",
                            lo_def->name, text);
    memcpy(a, text, n);
    a[n] = '\0';
    if (tl_value_parse_number(lo_def, a, lo, err) != TL_OK ||
        tl_value_parse_number(hi_def, dots + 2, hi, err) != TL_OK)
        return TL_EINVAL;
    if (*lo > *hi)
        return tl_error_set(err, TL_EINVAL,
                            "%s = %.10g..%.10g: the interval's lower end is above its upper end",
                            lo_def->name, *lo, *hi);
    return TL_OK;
}

tl_status tl_value_parse(const tl_param_def *defs, size_t n, size_t i, const char *text,
                         double *shown, tl_error *err)
{
    const tl_param_def *d = &defs[i];
    double v, hi;
    tl_status st;
    if (!text[0])
        return empty_value(d, err);
    switch (tl_param_kind_of(d)) {
    case TL_PK_CHOICE: st = parse_choice(d, text, &v, err); break;
    case TL_PK_SWITCH: st = parse_switch(d, text, &v, err); break;
    case TL_PK_INTERVAL:
        if (i + 1 >= n || defs[i + 1].kind != TL_PK_INTERVAL_END)
            return tl_error_set(err, TL_EINVAL, "%s: an interval without its end entry",
                                d->name);
        if ((st = parse_interval(d, &defs[i + 1], text, &v, &hi, err)) == TL_OK)
            shown[i + 1] = hi;
        break;
    default: st = tl_value_parse_number(d, text, &v, err); break;
    }
    if (st == TL_OK)
        shown[i] = v;
    return st;
}

/* "%.10g" as people type and read numbers, or all 17 digits when ten do
 * not give the value back (a value near an open end of its range would
 * otherwise read back out of range). */
static int number_text(double v, char *buf, size_t len)
{
    char t[40];
    snprintf(t, sizeof t, "%.10g", v);
    if (strtod(t, NULL) != v)
        snprintf(t, sizeof t, "%.17g", v);
    return snprintf(buf, len, "%s", t);
}

const char *tl_value_text(const tl_param_def *defs, size_t n, const double *shown, size_t i,
                          char *buf, size_t len)
{
    const tl_param_def *d = &defs[i];
    const tl_choice *c;
    switch (tl_param_kind_of(d)) {
    case TL_PK_CHOICE:
        if ((c = tl_param_option_of(d, shown[i])) != NULL) {
            snprintf(buf, len, "%s", c->name);
            return buf;
        }
        break;
    case TL_PK_SWITCH:
        if (shown[i] == 0.0 || shown[i] == 1.0) {
            snprintf(buf, len, "%s", shown[i] != 0.0 ? "on" : "off");
            return buf;
        }
        break;
    case TL_PK_INTERVAL:
        if (i + 1 < n) {
            char lo[40], hi[40];
            number_text(shown[i], lo, sizeof lo);
            number_text(shown[i + 1], hi, sizeof hi);
            snprintf(buf, len, "%s..%s", lo, hi);
            return buf;
        }
        break;
    case TL_PK_INTERVAL_END:
        if (len)
            buf[0] = '\0';
        return buf;
    default: break;
    }
    number_text(shown[i], buf, len);
    return buf;
}

const char *tl_value_kind_name(const tl_param_def *d)
{
    switch (tl_param_kind_of(d)) {
    case TL_PK_WHOLE: return "whole";
    case TL_PK_CHOICE: return "choice";
    case TL_PK_SWITCH: return "switch";
    case TL_PK_INTERVAL: return "interval";
    case TL_PK_INTERVAL_END: return "interval end";
    default: return "number";
    }
}
