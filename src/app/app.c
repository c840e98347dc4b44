#include <config.h>

#include "app/app.h"
#include "app/app-path.h"
#include "io/table.h"

#include <stdio.h>
#include <time.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/values.h"

#ifndef TL_SRCDATADIR
#define TL_SRCDATADIR "share"
#endif
#ifndef TL_DATADIR
#define TL_DATADIR "/usr/local/share/trajlab"
#endif

static int has_variants(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/variants", dir);
    return access(path, R_OK | X_OK) == 0;
}

const char *tl_datadir(void)
{
    const char *d = getenv("TRAJLAB_DATA");
    if (d && *d)
        return d;
    /* an uninstalled build (README's first command runs build/trajlab)
     * takes the data of its source tree; an installed one only its own,
     * even when that is missing and the tree it was built from is there */
    if (tl_app_uninstalled() && !has_variants(TL_DATADIR) && has_variants(TL_SRCDATADIR))
        return TL_SRCDATADIR;
    return TL_DATADIR;
}

tl_status tl_app_values(const tl_problem *p, const tl_variants *v, size_t n,
                        double *shown, tl_error *err)
{
    if (n == 0) {
        for (size_t i = 0; i < p->nparams; i++)
            shown[i] = p->params[i].def;
        return TL_OK;
    }
    const double *row = tl_variant_row(v, n);
    if (!row) {
        if (v->count == 0)
            return tl_error_set(err, TL_EINVAL, "variant = %zu: %s has no variant table",
                                n, p->id);
        return tl_error_set(err, TL_EINVAL,
                            "variant = %zu is out of range: allowed 1 <= variant <= %zu",
                            n, v->count);
    }
    memcpy(shown, row, p->nparams * sizeof *shown);
    return TL_OK;
}

tl_status tl_app_set(const tl_problem *p, double *shown, const char *assignment,
                     tl_error *err)
{
    const char *eq = strchr(assignment, '=');
    char name[64];
    size_t n = eq ? (size_t)(eq - assignment) : 0;
    if (!eq || n == 0 || n >= sizeof name)
        return tl_error_set(err, TL_EINVAL, "--set %s: expected NAME=VALUE", assignment);
    memcpy(name, assignment, n);
    name[n] = '\0';
    int k = tl_param_find(p->params, p->nparams, name);
    if (k < 0) {
        char known[512] = "";
        for (size_t i = 0; i < p->nparams; i++) {
            size_t used = strlen(known);
            snprintf(known + used, sizeof known - used, "%s%s", i ? ", " : "",
                     p->params[i].name);
        }
        return tl_error_set(err, TL_EINVAL, "unknown parameter \"%s\" for %s; known: %s",
                            name, p->id, known);
    }
    return tl_app_parse_param(p, (size_t)k, eq + 1, shown, err);
}

tl_status tl_app_parse_param(const tl_problem *p, size_t i, const char *text, double *shown,
                             tl_error *err)
{
    return tl_value_parse(p->params, p->nparams, i, text, shown, err);
}

const char *tl_app_value_text(const tl_problem *p, const double *shown, size_t i, char *buf,
                              size_t len)
{
    return tl_value_text(p->params, p->nparams, shown, i, buf, len);
}

const char *tl_app_cell_text(const tl_problem *p, const double *shown, size_t i, char *buf,
                             size_t len)
{
    tl_param_kind kind = tl_param_kind_of(&p->params[i]);
    if (kind == TL_PK_INTERVAL && i + 1 < p->nparams && shown[i + 1] != shown[i])
        snprintf(buf, len, "%.4g..%.4g", shown[i], shown[i + 1]);
    else if (kind == TL_PK_CHOICE || kind == TL_PK_SWITCH)
        tl_app_value_text(p, shown, i, buf, len);
    else
        snprintf(buf, len, "%.6g", shown[i]);
    return buf;
}

tl_status tl_app_table_load(const tl_problem *p, const char *path, tl_table *out,
                            tl_error *err)
{
    if (!p->table_cols)
        return tl_error_set(err, TL_EINVAL, "%s takes no table input", p->id);
    tl_status st = tl_table_load(path, p->table_cols, p->ntable_cols, out, err);
    if (st == TL_OK && p->table_check && (st = p->table_check(out, err)) != TL_OK)
        tl_table_free(out);
    return st;
}

void tl_app_basename(const tl_problem *p, const tl_app_origin *o, char *buf, size_t len)
{
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    int at;
    if (o->task)
        at = snprintf(buf, len, "%s-t%s", p->id, o->task->id);
    else if (o->variant)
        at = snprintf(buf, len, "%s-v%zu", p->id, o->variant);
    else
        at = snprintf(buf, len, "%s-custom", p->id);
    if (at < 0 || (size_t)at >= len)
        return;
    snprintf(buf + at, len - (size_t)at, "%s%s%s%s",
             o->method > 0 && o->method < nm ? "-" : "",
             o->method > 0 && o->method < nm ? m[o->method].id : "",
             o->edited ? "-edited" : "", o->with_table ? "-table" : "");
}

tl_status tl_app_preset_values(const tl_problem *p, const tl_preset *t, double *shown,
                               tl_error *err)
{
    tl_app_values(p, NULL, 0, shown, err);
    const char *s = t->values;
    char one[256];
    int got;
    while ((got = tl_preset_next(&s, one, sizeof one)) > 0)
        if (tl_app_set(p, shown, one, err) != TL_OK)
            return TL_EINVAL;
    if (got < 0)
        return tl_error_set(err, TL_EINVAL, "task %s: an assignment is too long", t->id);
    return TL_OK;
}

int tl_app_is_edited(const tl_problem *p, const tl_variants *v, const tl_app_origin *o,
                     const double *shown)
{
    double base[TL_MAX_PARAMS];
    tl_error err;
    tl_status st = o->task ? tl_app_preset_values(p, o->task, base, &err)
                           : tl_app_values(p, v, o->variant, base, &err);
    return st != TL_OK || memcmp(base, shown, p->nparams * sizeof *shown) != 0;
}

double tl_app_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
