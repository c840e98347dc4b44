/* trajlab: the export of a run into a directory: every series, the
 * summary, the iteration history, the values the run was made from, and
 * the figures. File names come from the run's origin (tl_app_basename),
 * so that no run replaces the files of another; <base>-params.csv records
 * the values, so that an export can tell the files it would replace that
 * were made from other values (tl_app_export_conflicts). */
#include <config.h>

#include "app/app.h"

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app-report.h"
#include "app/app-text.h"
#include "io/atomic.h"
#include "io/cleanup.h"
#include "io/csv.h"
#include "io/file.h"
#include "render/render.h"

/* The parts of an export besides the figures, in the order written. */
typedef enum part_kind { PART_SERIES, PART_SUMMARY, PART_HISTORY, PART_PARAMS } part_kind;

typedef struct export_part {
    part_kind kind;
    const tl_series *series; /* PART_SERIES, PART_HISTORY */
    char path[4096];
} export_part;

#define MAX_PARTS (TL_MAX_SERIES + 3)

typedef struct export_plan {
    size_t nparts;
    export_part parts[MAX_PARTS];
} export_plan;

static void add_part(export_plan *pl, part_kind k, const tl_series *s, const char *dir,
                     const char *base, const char *suffix)
{
    export_part *e = &pl->parts[pl->nparts++];
    e->kind = k;
    e->series = s;
    snprintf(e->path, sizeof e->path, "%s/%s%s%s.csv", dir, base, suffix[0] ? "-" : "",
             suffix);
}

/* <base>.csv for series[0], <base>-<name>.csv for the others, then
 * -summary, -history (when the run has one) and -params. */
static void plan_export(const tl_result *res, const char *dir, const char *base,
                        export_plan *pl)
{
    pl->nparts = 0;
    for (size_t i = 0; i < res->nseries && i < TL_MAX_SERIES; i++)
        add_part(pl, PART_SERIES, res->series[i], dir, base, i ? res->series[i]->name : "");
    add_part(pl, PART_SUMMARY, NULL, dir, base, "summary");
    if (res->history)
        add_part(pl, PART_HISTORY, res->history, dir, base, "history");
    add_part(pl, PART_PARAMS, NULL, dir, base, "params");
}

/* ---- CSV text ------------------------------------------------------------ */

/* One CSV field of the style ru (tl_csv_sep): quoted (with doubled
 * quotes) when it holds the separator, a quote or a line break, as
 * spreadsheets read it. */
static void tb_field_as(tl_text *b, const char *s, int first, int ru)
{
    if (!first)
        tl_text_printf(b, "%c", tl_csv_sep(ru));
    if (!s)
        return;
    if (!tl_csv_needs_quotes(s, ru)) {
        tl_text_printf(b, "%s", s);
        return;
    }
    tl_text_printf(b, "\"");
    for (const char *c = s; *c; c++)
        tl_text_printf(b, *c == '"' ? "\"\"" : "%c", *c);
    tl_text_printf(b, "\"");
}

static void tb_field(tl_text *b, const char *s, int first)
{
    tb_field_as(b, s, first, 0);
}

static void series_text(const tl_series *s, tl_text *b, int ru)
{
    for (size_t c = 0; c < s->ncols; c++) {
        const tl_column *col = &s->cols[c];
        char head[160];
        snprintf(head, sizeof head, "%s%s%s%s", col->name, col->unit && col->unit[0] ? " [" : "",
                 col->unit ? col->unit : "", col->unit && col->unit[0] ? "]" : "");
        tb_field_as(b, head, c == 0, ru);
    }
    tl_text_printf(b, "\n");
    for (size_t r = 0; r < s->nrows; r++) {
        for (size_t c = 0; c < s->ncols; c++) {
            char v[40];
            tl_text_printf(b, "%s%s", c ? (ru ? ";" : ",") : "",
                      tl_csv_number(tl_series_shown(s, r, c), ru, v, sizeof v));
        }
        tl_text_printf(b, "\n");
    }
}

/* name,label,value,unit: the value in the shown unit, a yes/no as 1/0, a
 * text as itself; empty for an output the run did not compute. */
static void summary_text(const tl_result *res, tl_text *b, int ru)
{
    tl_text_printf(b, ru ? "name;label;value;unit\n" : "name,label,value,unit\n");
    for (size_t i = 0; i < res->nsummary; i++) {
        const tl_summary_item *it = &res->summary[i];
        char value[64] = "";
        const char *v = value;
        if (it->set && it->kind == TL_VAL_NUMBER)
            tl_csv_number(it->value / (it->scale != 0.0 ? it->scale : 1.0), ru, value,
                          sizeof value);
        else if (it->set && it->kind == TL_VAL_BOOL)
            snprintf(value, sizeof value, "%d", it->value != 0.0);
        else if (it->set)
            v = it->text ? it->text : "";
        tb_field_as(b, it->name, 1, ru);
        tb_field_as(b, it->label, 0, ru);
        tb_field_as(b, v, 0, ru);
        tb_field_as(b, it->kind == TL_VAL_NUMBER ? it->unit : "", 0, ru);
        tl_text_printf(b, "\n");
    }
}

/* FNV-1a over the table's values as the file gave them (shown units,
 * "%.10g"): a short, stable name for the table a run was made with. */
static uint64_t table_digest(const tl_problem *p, const tl_table *t)
{
    uint64_t h = 1469598103934665603u;
    for (size_t r = 0; r < t->nrows; r++)
        for (size_t c = 0; c < t->ncols && c < p->ntable_cols; c++) {
            char v[40];
            snprintf(v, sizeof v, "%.10g;", t->data[r * t->ncols + c] / p->table_cols[c].scale);
            for (const char *s = v; *s; s++)
                h = (h ^ (unsigned char)*s) * 1099511628211u;
        }
    return h;
}

/* name,value,unit: every parameter as the edges read it back (an
 * interval as lo..hi on its own line, its end entry with it), then the
 * method, the task and the table's digest under "trajlab:" names that no
 * parameter can have. */
static void params_text(const tl_problem *p, const tl_app_origin *o, const double *shown,
                        const tl_table *table, tl_text *b)
{
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    tl_text_printf(b, "name,value,unit\n");
    for (size_t k = 0; k < p->nparams; k++) {
        char v[128];
        if (p->params[k].kind == TL_PK_INTERVAL_END)
            continue;
        tb_field(b, p->params[k].name, 1);
        tb_field(b, tl_app_value_text(p, shown, k, v, sizeof v), 0);
        tb_field(b, p->params[k].unit, 0);
        tl_text_printf(b, "\n");
    }
    tl_text_printf(b, "trajlab:method,%s,\n", o->method < nm ? m[o->method].id : "");
    tl_text_printf(b, "trajlab:task,%s,\n", o->task ? o->task->id : "");
    if (table && p->table_cols)
        tl_text_printf(b, "trajlab:table,%016llx,\n", (unsigned long long)table_digest(p, table));
}

/* Writes b to the file at path; a failure names the file as the user
 * knows it, shown (the final name of a staged file). */
static tl_status write_bytes_as(const char *path, const char *shown, const char *s,
                                size_t len, tl_error *err)
{
    if (!s)
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", shown);
    tl_atomic a;
    if (tl_atomic_open(&a, path) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", shown, strerror(errno));
    if (len)
        fwrite(s, 1, len, a.fp);
    if (tl_atomic_commit(&a) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", shown, strerror(errno));
    return TL_OK;
}

static tl_status write_text_as(const char *path, const char *shown, const tl_text *b,
                               tl_error *err)
{
    return write_bytes_as(path, shown, b->failed ? NULL : b->s ? b->s : "", b->len, err);
}

static tl_status write_text(const char *path, const tl_text *b, tl_error *err)
{
    return write_text_as(path, path, b, err);
}

/* ---- a set written whole ------------------------------------------------- */

/* The files of an export are written into a staging directory beside
 * them (dir/.BASE.trajlab-XXXXXX.tmp) and move into dir only when every
 * one of them was written: a failed figure leaves no CSV of its set, and
 * no file of the set that was there before is replaced. The staging
 * directory and its files are in the signal registry (io/cleanup.h). */
typedef struct export_set {
    const char *dir;
    char stage[4096];
    int stage_slot;
    int made_dir;               /* dir did not exist before the export */
    size_t n;                   /* files staged: out->paths[0 .. n-1] */
    int pending;                /* out->paths[n] is being written */
    int slots[TL_EXPORT_MAX];   /* the staged files in the registry */
    tl_export_list *out;
} export_set;

static const char *last_part(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* a, b and c into buf[len], cut when too long (a cut path then fails
 * to open, by its name) */
static void join3(char *buf, size_t len, const char *a, const char *b, const char *c)
{
    const char *parts[3] = {a, b, c};
    size_t at = 0;
    for (int k = 0; k < 3; k++) {
        size_t n = strlen(parts[k]);
        if (at + n >= len)
            n = len - 1 - at;
        memcpy(buf + at, parts[k], n);
        at += n;
    }
    buf[at] = '\0';
}

static void staged_path(const export_set *s, const char *final, char *buf, size_t len)
{
    join3(buf, len, s->stage, "/", last_part(final));
}

static tl_status set_begin(export_set *s, const char *dir, const char *base,
                           tl_export_list *out, tl_error *err)
{
    struct stat st;
    s->dir = dir;
    s->out = out;
    s->n = 0;
    s->pending = 0;
    out->count = 0;
    s->made_dir = stat(dir, &st) != 0;
    if (tl_mkdir_p(dir) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: cannot create the directory: %s",
                            dir, strerror(errno));
    char where[4096];
    snprintf(where, sizeof where, "%s/%s", dir, base);
    for (int tries = 0; tries < 100; tries++) {
        if (tl_tmp_name(where, s->stage, sizeof s->stage) != 0)
            break;
        if (mkdir(s->stage, 0700) == 0) {
            s->stage_slot = tl_cleanup_add(s->stage, TL_CLEANUP_DIR);
            return TL_OK;
        }
        if (errno != EEXIST)
            break;
    }
    int e = errno;
    if (s->made_dir)
        rmdir(dir);
    return tl_error_set(err, TL_EINFEASIBLE, "%s: cannot write there: %s", dir, strerror(e));
}

/* The next file of the set, called final in dir: its staging path into
 * buf. The caller writes it there, then counts it with set_done. */
static tl_status set_add(export_set *s, const char *final, char *buf, size_t len,
                         tl_error *err)
{
    if (s->n == TL_EXPORT_MAX)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: more files than an export holds",
                            final);
    snprintf(s->out->paths[s->n], sizeof s->out->paths[0], "%s", final);
    staged_path(s, final, buf, len);
    s->slots[s->n] = tl_cleanup_add(buf, TL_CLEANUP_FILE);
    s->pending = 1;
    return TL_OK;
}

static void set_done(export_set *s)
{
    s->pending = 0;
    s->out->count = ++s->n;
}

/* Removes what was staged, and dir when the export made it. */
static void set_abort(export_set *s)
{
    char path[4096];
    for (size_t i = 0; i < s->n + (size_t)s->pending; i++) {
        staged_path(s, s->out->paths[i], path, sizeof path);
        unlink(path);
        tl_cleanup_drop(s->slots[i]);
    }
    rmdir(s->stage);
    tl_cleanup_drop(s->stage_slot);
    if (s->made_dir)
        rmdir(s->dir);
    s->out->count = 0;
}

/* The backup of the file the set's file i replaces: a hard link in the
 * staging directory, put back if a later rename fails. */
static void backup_path(const export_set *s, size_t i, char *buf, size_t len)
{
    char tail[32];
    snprintf(tail, sizeof tail, "/.old-%zu", i);
    join3(buf, len, s->stage, tail, "");
}

/* Moves every staged file into dir. Before any moves: a file of the set
 * whose name is taken by a directory (or anything but a file) fails the
 * set by that name. A rename that fails puts back the files it had
 * replaced. */
static tl_status set_commit(export_set *s, tl_error *err)
{
    char from[4096], old[4096];
    int backed[TL_EXPORT_MAX] = {0}, bslot[TL_EXPORT_MAX];
    for (size_t i = 0; i < s->n; i++) {
        struct stat st;
        if (lstat(s->out->paths[i], &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
            tl_error_set(err, TL_EINFEASIBLE, "%s: %s", s->out->paths[i],
                         strerror(S_ISDIR(st.st_mode) ? EISDIR : EEXIST));
            set_abort(s);
            return TL_EINFEASIBLE;
        }
    }
    size_t moved = 0;
    int e = 0;
    for (; moved < s->n; moved++) {
        const char *to = s->out->paths[moved];
        backup_path(s, moved, old, sizeof old);
        bslot[moved] = -1;
        if (link(to, old) == 0) {
            backed[moved] = 1;
            bslot[moved] = tl_cleanup_add(old, TL_CLEANUP_FILE);
        }
        staged_path(s, to, from, sizeof from);
        if (rename(from, to) != 0) {
            e = errno;
            break;
        }
    }
    if (e) {
        tl_error_set(err, TL_EINFEASIBLE, "%s: %s", s->out->paths[moved], strerror(e));
        for (size_t j = 0; j < moved; j++) {
            backup_path(s, j, old, sizeof old);
            if (!backed[j] || rename(old, s->out->paths[j]) != 0)
                unlink(s->out->paths[j]);
        }
    }
    for (size_t j = 0; j <= moved && j < s->n; j++) {
        backup_path(s, j, old, sizeof old);
        if (backed[j])
            unlink(old);
        tl_cleanup_drop(bslot[j]);
    }
    if (e) {
        set_abort(s);
        return TL_EINFEASIBLE;
    }
    for (size_t i = 0; i < s->n; i++)
        tl_cleanup_drop(s->slots[i]);
    rmdir(s->stage);
    tl_cleanup_drop(s->stage_slot);
    return TL_OK;
}

tl_status tl_app_write_set(const char *dir, const char *base, size_t n,
                           const char *const *names, const char *const *texts,
                           const size_t *lens, tl_export_list *out, tl_error *err)
{
    tl_export_list *got = malloc(sizeof *got);
    if (!got)
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", dir);
    export_set set;
    tl_status st = set_begin(&set, dir, base, got, err);
    for (size_t i = 0; i < n && st == TL_OK; i++) {
        char final[4096], path[4096];
        join3(final, sizeof final, dir, "/", names[i]);
        if ((st = set_add(&set, final, path, sizeof path, err)) != TL_OK)
            break;
        if ((st = write_bytes_as(path, final, texts[i], lens[i], err)) == TL_OK)
            set_done(&set);
    }
    if (st == TL_OK)
        st = set_commit(&set, err);
    else
        set_abort(&set);
    for (size_t i = 0; st == TL_OK && out && i < got->count && out->count < TL_EXPORT_MAX; i++)
        memcpy(out->paths[out->count++], got->paths[i], sizeof got->paths[i]);
    free(got);
    return st;
}

tl_status tl_write_series_csv(const tl_series *s, const char *path, tl_error *err)
{
    return tl_write_series_csv_as(s, path, 0, err);
}

tl_status tl_write_series_csv_as(const tl_series *s, const char *path, int csv_ru,
                                 tl_error *err)
{
    tl_text b = {0};
    series_text(s, &b, csv_ru);
    tl_status st = write_text(path, &b, err);
    free(b.s);
    return st;
}

/* ---- figures ------------------------------------------------------------- */

/* PNG metadata: problem, variant or task, method, every parameter, the
 * version, and the table input when there was one. */
typedef struct meta_buf {
    tl_meta items[7];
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

static void build_meta(const tl_problem *p, const tl_app_origin *o, const double *shown,
                       const tl_table *table, meta_buf *m)
{
    size_t used = 0, nm;
    const tl_method_def *methods = tl_problem_methods(p, &nm);
    m->params[0] = '\0';
    for (size_t i = 0; i < p->nparams && used < sizeof m->params; i++) {
        const tl_param_def *d = &p->params[i];
        char v[128];
        if (d->kind == TL_PK_INTERVAL_END)
            continue;
        int w = snprintf(m->params + used, sizeof m->params - used, "%s%s=%s%s%s",
                         used ? "; " : "", d->name, tl_app_value_text(p, shown, i, v, sizeof v),
                         d->unit[0] ? " " : "", d->unit);
        if (w > 0)
            used += (size_t)w;
    }
    snprintf(m->variant, sizeof m->variant, "%zu", o->variant);
    m->count = 0;
    m->items[m->count++] = (tl_meta){"Software", PACKAGE_STRING};
    m->items[m->count++] = (tl_meta){"trajlab:problem", p->id};
    if (o->task)
        m->items[m->count++] = (tl_meta){"trajlab:task", o->task->id};
    else
        m->items[m->count++] = (tl_meta){"trajlab:variant", o->variant ? m->variant : "custom"};
    m->items[m->count++] =
        (tl_meta){"trajlab:method", o->method < nm ? methods[o->method].id : ""};
    m->items[m->count++] = (tl_meta){"trajlab:parameters", m->params};
    if (o->edited)
        m->items[m->count++] = (tl_meta){"trajlab:edited", "yes"};
    if (table && p->table_cols) {
        table_meta(p, table, m->table, sizeof m->table);
        m->items[m->count++] = (tl_meta){"trajlab:table", m->table};
    }
}

static void figure_path(const char *dir, const char *base, const tl_figure_def *f,
                        const char *ext, char *path, size_t len)
{
    snprintf(path, len, "%s/%s-%s.%s", dir, base, f->id, ext);
}

/* An overlay figure: <base>-<figure>-vs-<other run>.<ext>. */
static void overlay_figure_path(const char *dir, const char *base, const tl_figure_def *f,
                                const char *tag, const char *ext, char *path, size_t len)
{
    snprintf(path, len, "%s/%s-%s%s.%s", dir, base, f->id, tag, ext);
}

/* A figure's error names the file as the user knows it: its final path
 * in place of the staged one, or before the renderer's reason. */
static void name_figure(const char *staged, const char *final, tl_error *err)
{
    char said[TL_MSG_MAX], named[TL_MSG_MAX];
    tl_app_say_error(err, said, sizeof said);
    char *at = strstr(said, staged);
    if (at) {
        *at = '\0';
        join3(named, sizeof named, said, final, at + strlen(staged));
    }
    tl_status code = err->code;
    if (at)
        tl_error_set(err, code, "%s", named);
    else
        tl_error_set(err, code, "%s: %s", final, said);
}

static tl_status export_figures(const tl_problem *p, const tl_result *res,
                                const tl_app_origin *o, const double *shown,
                                const tl_table *table, const char *dir, const char *base,
                                const char *format, const tl_export_opts *eo,
                                export_set *set, tl_error *err)
{
    tl_render_opts ro;
    tl_render_opts_default(&ro);
    if (tl_format_parse(format, &ro.format, err) != TL_OK)
        return TL_EINVAL;
    /* the language of the words the renderer adds: the interface's (the
     * catalogue's marker reads "ru" under a Russian LC_MESSAGES, too) */
    const char *language = getenv("LANGUAGE");
    if ((language && strncmp(language, "ru", 2) == 0) || tl_app_lang_ru())
        ro.lang = "ru";
    /* the words of the figure (titles, labels, units): the catalogue's */
    ro.translate = tl_app_tr;
    ro.mono = eo->mono;
    char caption[1024];
    if (eo->caption) {
        tl_app_caption(p, o, shown, caption, sizeof caption);
        ro.caption = caption;
    }
    if (eo->dpi > 0)
        ro.dpi = eo->dpi;
    tl_app_png_size(eo, ro.dpi, &ro.width_mm, &ro.height_mm);
    char label[128], overlay_label[128], tag[64];
    tl_app_overlay_tag(eo, tag, sizeof tag);
    if (eo->overlay) {
        tl_app_overlay_labels(p, o, eo, label, overlay_label, sizeof label);
        ro.overlay = eo->overlay;
        ro.label = label;
        ro.overlay_label = overlay_label;
    }
    meta_buf meta;
    build_meta(p, o, shown, table, &meta);
    ro.meta = meta.items;
    ro.nmeta = meta.count;
    tl_polylines coast = {0};
    int have_coast = 0;
    tl_status st = TL_OK;
    for (size_t f = 0; f < p->nfigures && st == TL_OK; f++) {
        if (!tl_app_figure_wanted(eo->figures, p->figures[f].id))
            continue;
        if (p->figures[f].kind == TL_FIG_MAP && !have_coast) {
            char cpath[4096];
            snprintf(cpath, sizeof cpath, "%s/maps/ne_110m_land_outlines.txt", tl_datadir());
            if ((st = tl_polylines_load(cpath, &coast, err)) != TL_OK)
                break;
            have_coast = 1;
            ro.coast = &coast;
        }
        char final[4096], path[4096];
        overlay_figure_path(dir, base, &p->figures[f], tag, tl_format_ext(ro.format), final,
                            sizeof final);
        if ((st = set_add(set, final, path, sizeof path, err)) != TL_OK)
            break;
        if ((st = tl_render_file(&p->figures[f], res, &ro, path, err)) == TL_OK)
            set_done(set);
        else
            name_figure(path, final, err);
    }
    if (have_coast)
        tl_polylines_free(&coast);
    return st;
}

/* ---- the export and its conflicts ---------------------------------------- */

/* The params file stays portable under csv_ru: trajlab reads it back
 * (tl_app_export_conflicts), a spreadsheet has no use for it. */
static void part_text(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                      const double *shown, const tl_table *table, const export_part *e,
                      int ru, tl_text *b)
{
    switch (e->kind) {
    case PART_SERIES:
    case PART_HISTORY: series_text(e->series, b, ru); break;
    case PART_SUMMARY: summary_text(res, b, ru); break;
    case PART_PARAMS: params_text(p, o, shown, table, b); break;
    }
}

tl_status tl_app_export(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const char *dir,
                        const char *format, tl_export_list *out, tl_error *err)
{
    return tl_app_export_with(p, res, o, shown, table, dir, format, NULL, out, err);
}

tl_status tl_app_export_with(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                             const double *shown, const tl_table *table, const char *dir,
                             const char *format, const tl_export_opts *eo,
                             tl_export_list *out, tl_error *err)
{
    static const tl_export_opts defaults;
    if (!eo)
        eo = &defaults;
    tl_status cst = tl_app_export_opts_check(p, eo, err);
    if (cst != TL_OK)
        return cst;
    export_plan pl;
    export_set set;
    char base[128];
    tl_app_basename(p, o, base, sizeof base);
    tl_status st = set_begin(&set, dir, base, out, err);
    if (st != TL_OK)
        return st;
    plan_export(res, dir, base, &pl);
    for (size_t i = 0; i < pl.nparts && st == TL_OK; i++) {
        char path[4096];
        if ((st = set_add(&set, pl.parts[i].path, path, sizeof path, err)) != TL_OK)
            break;
        tl_text b = {0};
        part_text(p, res, o, shown, table, &pl.parts[i], eo->csv_ru, &b);
        if ((st = write_text_as(path, pl.parts[i].path, &b, err)) == TL_OK)
            set_done(&set);
        free(b.s);
    }
    if (st == TL_OK)
        st = export_figures(p, res, o, shown, table, dir, base, format, eo, &set, err);
    if (st != TL_OK) {
        set_abort(&set);
        return st;
    }
    return set_commit(&set, err);
}

/* Whether the file at path holds exactly the text of b. */
static int same_content(const char *path, const tl_text *b)
{
    /* a FIFO or a device of that name must not block the export; a file
     * longer than b is not b */
    tl_error ignored;
    FILE *f = tl_file_open(path, b->len, &ignored);
    if (!f)
        return 0;
    int same = !b->failed;
    char chunk[4096];
    size_t at = 0, n;
    while (same && (n = fread(chunk, 1, sizeof chunk, f)) > 0) {
        same = at + n <= b->len && memcmp(b->s + at, chunk, n) == 0;
        at += n;
    }
    same = same && !ferror(f) && at == b->len;
    fclose(f);
    return same;
}

static void add_existing(tl_export_list *out, const char *path)
{
    if (out->count < TL_EXPORT_MAX && access(path, F_OK) == 0)
        snprintf(out->paths[out->count++], sizeof out->paths[0], "%s", path);
}

tl_status tl_app_export_conflicts(const tl_problem *p, const tl_result *res,
                                  const tl_app_origin *o, const double *shown,
                                  const tl_table *table, const char *dir,
                                  tl_export_list *out, tl_error *err)
{
    export_plan pl;
    out->count = 0;
    char base[128];
    tl_app_basename(p, o, base, sizeof base);
    plan_export(res, dir, base, &pl);
    tl_text b = {0};
    params_text(p, o, shown, table, &b);
    if (b.failed) {
        free(b.s);
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", p->id);
    }
    /* the params file names the values the files there were made from:
     * the same values replace nothing that anyone would miss */
    int same = same_content(pl.parts[pl.nparts - 1].path, &b);
    free(b.s);
    if (same)
        return TL_OK;
    for (size_t i = 0; i < pl.nparts; i++)
        add_existing(out, pl.parts[i].path);
    static const char *const exts[] = {"png", "svg", "pdf"};
    for (size_t f = 0; f < p->nfigures; f++)
        for (size_t k = 0; k < sizeof exts / sizeof exts[0]; k++) {
            char path[4096];
            figure_path(dir, base, &p->figures[f], exts[k], path, sizeof path);
            add_existing(out, path);
        }
    return TL_OK;
}
