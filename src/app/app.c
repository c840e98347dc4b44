#include <config.h>

#include "app/app.h"
#include "io/table.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/atomic.h"
#include "render/render.h"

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
     * takes the data of its source tree */
    if (!has_variants(TL_DATADIR) && has_variants(TL_SRCDATADIR))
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
    /* TODO(edges): choice names, switches, intervals */
    double v;
    if (tl_app_parse_value(&p->params[i], text, &v, err) != TL_OK)
        return TL_EINVAL;
    shown[i] = v;
    return TL_OK;
}

const char *tl_app_value_text(const tl_problem *p, const double *shown, size_t i, char *buf,
                              size_t len)
{
    /* TODO(edges): choice names, switches, intervals */
    snprintf(buf, len, "%.10g", shown[i]);
    (void)p;
    return buf;
}

tl_status tl_app_parse_value(const tl_param_def *d, const char *text, double *v,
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
    while (*s) {
        while (*s == ' ')
            s++;
        size_t len = strcspn(s, " ");
        if (len == 0)
            break;
        char one[256];
        if (len >= sizeof one)
            return tl_error_set(err, TL_EINVAL, "task %s: an assignment is too long", t->id);
        memcpy(one, s, len);
        one[len] = '\0';
        if (tl_app_set(p, shown, one, err) != TL_OK)
            return TL_EINVAL;
        s += len;
    }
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

static void csv_header_cell(FILE *f, const tl_column *c, int first)
{
    fprintf(f, "%s%s", first ? "" : ",", c->name);
    if (c->unit && c->unit[0])
        fprintf(f, " [%s]", c->unit);
}

tl_status tl_write_series_csv(const tl_series *s, const char *path, tl_error *err)
{
    tl_atomic a;
    if (tl_atomic_open(&a, path) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    for (size_t c = 0; c < s->ncols; c++)
        csv_header_cell(a.fp, &s->cols[c], c == 0);
    fputc('\n', a.fp);
    for (size_t r = 0; r < s->nrows; r++) {
        for (size_t c = 0; c < s->ncols; c++)
            fprintf(a.fp, "%s%.10g", c ? "," : "", tl_series_shown(s, r, c));
        fputc('\n', a.fp);
    }
    if (tl_atomic_commit(&a) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    return TL_OK;
}

/* PNG metadata: problem, variant, every parameter, the version, and the
 * table input when there was one. */
typedef struct meta_buf {
    tl_meta items[5];
    size_t count;
    char variant[32];
    char params[2048];
    char table[8192];
} meta_buf;

/* "t [s], roll [deg]: 0 0; 120 60; ..." in shown units; a table too long
 * for the buffer ends with its row count instead of its last rows. */
static void table_meta(const tl_problem *p, const tl_table *t, char *buf, size_t len)
{
    char tail[64];
    snprintf(tail, sizeof tail, " ... (%zu rows in all)", t->nrows);
    size_t room = len - strlen(tail) - 1, used = 0;
    buf[0] = '\0';
    for (size_t c = 0; c < p->ntable_cols; c++) {
        const tl_column *col = &p->table_cols[c];
        char head[128];
        snprintf(head, sizeof head, "%s%s%s%s%s", c ? ", " : "", col->name,
                 col->unit[0] ? " [" : "", col->unit, col->unit[0] ? "]" : "");
        if (used + strlen(head) < room)
            used += (size_t)snprintf(buf + used, len - used, "%s", head);
    }
    for (size_t r = 0; r < t->nrows; r++) {
        char row[256];
        size_t w = (size_t)snprintf(row, sizeof row, "%s", r ? ";" : ":");
        for (size_t c = 0; c < t->ncols && c < p->ntable_cols && w < sizeof row; c++)
            w += (size_t)snprintf(row + w, sizeof row - w, " %.10g",
                                  t->data[r * t->ncols + c] / p->table_cols[c].scale);
        if (w >= sizeof row || used + w >= room) {
            snprintf(buf + used, len - used, "%s", tail);
            return;
        }
        used += (size_t)snprintf(buf + used, len - used, "%s", row);
    }
}

static void build_meta(const tl_problem *p, size_t n, const double *shown,
                       const tl_table *table, meta_buf *m)
{
    size_t used = 0;
    m->params[0] = '\0';
    for (size_t i = 0; i < p->nparams && used < sizeof m->params; i++) {
        const tl_param_def *d = &p->params[i];
        int w = snprintf(m->params + used, sizeof m->params - used, "%s%s=%.10g%s%s",
                         i ? "; " : "", d->name, shown[i], d->unit[0] ? " " : "", d->unit);
        if (w > 0)
            used += (size_t)w;
    }
    snprintf(m->variant, sizeof m->variant, "%zu", n);
    m->items[0] = (tl_meta){"Software", PACKAGE_STRING};
    m->items[1] = (tl_meta){"trajlab:problem", p->id};
    m->items[2] = (tl_meta){"trajlab:variant", n ? m->variant : "custom"};
    m->items[3] = (tl_meta){"trajlab:parameters", m->params};
    m->count = 4;
    if (table && p->table_cols) {
        table_meta(p, table, m->table, sizeof m->table);
        m->items[m->count++] = (tl_meta){"trajlab:table", m->table};
    }
}

static tl_status export_figures(const tl_problem *p, const tl_result *res, size_t n,
                                const double *shown, const tl_table *table,
                                const char *dir, const char *base,
                                const char *format, tl_export_list *out, tl_error *err)
{
    tl_render_opts ro;
    tl_render_opts_default(&ro);
    if (tl_format_parse(format, &ro.format, err) != TL_OK)
        return TL_EINVAL;
    /* the language of the words the renderer adds: the interface's (the
     * catalogue's marker reads "ru" under a Russian LC_MESSAGES, too) */
    const char *language = getenv("LANGUAGE");
    if ((language && strncmp(language, "ru", 2) == 0) ||
        tl_app_lang_ru())
        ro.lang = "ru";
    /* the words of the figure (titles, labels, units): the catalogue's */
    ro.translate = tl_app_tr;
    meta_buf meta;
    build_meta(p, n, shown, table, &meta);
    ro.meta = meta.items;
    ro.nmeta = meta.count;
    tl_polylines coast = {0};
    int have_coast = 0;
    tl_status st = TL_OK;
    for (size_t f = 0; f < p->nfigures && st == TL_OK; f++) {
        if (p->figures[f].kind == TL_FIG_MAP && !have_coast) {
            char cpath[4096];
            snprintf(cpath, sizeof cpath, "%s/maps/ne_110m_land_outlines.txt", tl_datadir());
            if ((st = tl_polylines_load(cpath, &coast, err)) != TL_OK)
                break;
            have_coast = 1;
            ro.coast = &coast;
        }
        if (out->count == sizeof out->paths / sizeof out->paths[0]) {
            st = tl_error_set(err, TL_EINFEASIBLE, "%s: more figures than an export holds", p->id);
            break;
        }
        char *path = out->paths[out->count];
        snprintf(path, sizeof out->paths[0], "%s/%s-%s.%s", dir, base, p->figures[f].id,
                 tl_format_ext(ro.format));
        if ((st = tl_render_file(&p->figures[f], res, &ro, path, err)) == TL_OK)
            out->count++;
    }
    if (have_coast)
        tl_polylines_free(&coast);
    return st;
}

tl_status tl_app_export_conflicts(const tl_problem *p, const tl_result *res,
                                  const tl_app_origin *o, const double *shown,
                                  const tl_table *table, const char *dir,
                                  tl_export_list *out, tl_error *err)
{
    (void)p, (void)res, (void)o, (void)shown, (void)table, (void)dir, (void)err;
    out->count = 0; /* TODO(edges): read the values an existing export was made from */
    return TL_OK;
}

tl_status tl_app_export(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const char *dir,
                        const char *format, tl_export_list *out, tl_error *err)
{
    size_t n = o->variant;
    char base[128];
    out->count = 0;
    if (tl_mkdir_p(dir) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: cannot create the directory: %s",
                            dir, strerror(errno));
    tl_app_basename(p, o, base, sizeof base);
    if (res->nseries > 0) {
        char *path = out->paths[out->count];
        snprintf(path, sizeof out->paths[0], "%s/%s.csv", dir, base);
        tl_status st = tl_write_series_csv(res->series[0], path, err);
        if (st != TL_OK)
            return st;
        out->count++;
    }
    return export_figures(p, res, n, shown, table, dir, base, format, out, err);
}
