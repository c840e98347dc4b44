/* trajlab: writing and reading the records of runs (app-record.h has the
 * format). The record is the instructor's proof of what was computed: its
 * last line is the SHA-256 of the lines above, so that an edit by hand is
 * seen even where it changes no result. */
/* realpath(3) is XSI */
#define _XOPEN_SOURCE 700
#include <config.h>

#include "app/app-record.h"
#include "app/app-text.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/atomic.h"
#include "io/sha256.h"

/* ---- writing ------------------------------------------------------------ */

/* A text as one field: tabs and line breaks would split the line. */
static void field(tl_text *b, const char *s)
{
    for (const char *c = s ? s : ""; *c; c++)
        tl_text_printf(b, "%c", *c == '\t' || *c == '\n' || *c == '\r' ? ' ' : *c);
}

const char *tl_record_value_text(const tl_summary_item *it, char *buf, size_t len)
{
    if (!it->set)
        snprintf(buf, len, "not-computed");
    else if (it->kind == TL_VAL_NUMBER)
        snprintf(buf, len, "%.17g", it->value / (it->scale != 0.0 ? it->scale : 1.0));
    else if (it->kind == TL_VAL_BOOL)
        snprintf(buf, len, "%s", it->value != 0.0 ? "yes" : "no");
    else
        snprintf(buf, len, "%s", it->text ? it->text : "");
    return buf;
}

/* Parameter k at full precision, as tl_app_parse_param reads it back. */
static void param_text(const tl_problem *p, const double *shown, size_t k, char *buf,
                       size_t len)
{
    switch (tl_param_kind_of(&p->params[k])) {
    case TL_PK_NUMBER:
    case TL_PK_WHOLE: snprintf(buf, len, "%.17g", shown[k]); break;
    case TL_PK_INTERVAL: snprintf(buf, len, "%.17g..%.17g", shown[k], shown[k + 1]); break;
    default: tl_app_value_text(p, shown, k, buf, len); break;
    }
}

static void write_origin(tl_text *b, const tl_record_in *in)
{
    const tl_problem *p = in->p;
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    tl_text_printf(b, "trajlab-record\t%d\nversion\t%s\nproblem\t%s\n", TL_RECORD_VERSION,
              PACKAGE_VERSION, p->id);
    if (in->o->task)
        tl_text_printf(b, "task\t%s\n", in->o->task->id);
    else if (in->o->variant)
        tl_text_printf(b, "variant\t%zu\n", in->o->variant);
    else
        tl_text_printf(b, "custom\n");
    tl_text_printf(b, "edited\t%s\nmethod\t%s\nmethod-text\t", in->o->edited ? "yes" : "no",
              in->o->method < nm ? m[in->o->method].id : "");
    field(b, in->res->method ? in->res->method : m[in->o->method].label);
    tl_text_printf(b, "\n");
}

static void write_params(tl_text *b, const tl_record_in *in)
{
    for (size_t k = 0; k < in->p->nparams; k++) {
        char v[160];
        if (in->p->params[k].kind == TL_PK_INTERVAL_END)
            continue;
        param_text(in->p, in->shown, k, v, sizeof v);
        tl_text_printf(b, "param\t%s\t", in->p->params[k].name);
        field(b, v);
        tl_text_printf(b, "\t");
        field(b, in->p->params[k].unit);
        tl_text_printf(b, "\n");
    }
}

static tl_status write_table(tl_text *b, const char *path, tl_error *err)
{
    char hex[65], *abs = realpath(path, NULL);
    if (!abs || tl_sha256_file(abs, hex) != 0) {
        free(abs);
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    }
    tl_text_printf(b, "table\t");
    field(b, abs);
    tl_text_printf(b, "\t%s\n", hex);
    free(abs);
    return TL_OK;
}

/* The language of the words in the figures, as the export picks it. */
static const char *figure_lang(void)
{
    const char *language = getenv("LANGUAGE");
    return (language && strncmp(language, "ru", 2) == 0) || tl_app_lang_ru() ? "ru" : "en";
}

static void write_export(tl_text *b, const tl_record_in *in)
{
    static const tl_export_opts none;
    const tl_export_opts *eo = in->eo ? in->eo : &none;
    tl_text_printf(b, "export\t%s\t%s\tlang=%s", in->format, eo->csv_ru ? "ru" : "portable",
              in->lang ? in->lang : figure_lang());
    const char *sp = " ";
    if (eo->figures && eo->figures[0]) { /* after lang=, as every option: a space */
        tl_text_printf(b, "%sfigures=", sp);
        field(b, eo->figures);
        sp = " ";
    }
    if (eo->caption)
        tl_text_printf(b, "%scaption", sp), sp = " ";
    if (eo->mono)
        tl_text_printf(b, "%smono", sp), sp = " ";
    if (eo->dpi > 0)
        tl_text_printf(b, "%sdpi=%.17g", sp, eo->dpi), sp = " ";
    if (eo->width_px > 0 || eo->height_px > 0)
        tl_text_printf(b, "%ssize=%dx%d", sp, eo->width_px, eo->height_px);
    tl_text_printf(b, "\n");
}

/* Splits line at sep in place (trajlab's series CSV quotes no number). */
static size_t split_at(char *line, char sep, char **f, size_t max)
{
    size_t n = 0;
    for (char *s = line;; s++) {
        if (n < max)
            f[n++] = s;
        s = strchr(s, sep);
        if (!s)
            return n;
        *s = '\0';
    }
}

int tl_record_untimed_sha(const char *path, char hex[65])
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    enum { MAXC = 64 };
    char line[16384], *fld[MAXC];
    int timed[MAXC] = {0}, any = 0, first = 1;
    char sep = ',';
    tl_sha256 c;
    tl_sha256_init(&c);
    while (fgets(line, sizeof line, f)) {
        size_t len = strlen(line);
        if (len && line[len - 1] == '\n')
            line[--len] = '\0';
        if (first && strchr(line, ';'))
            sep = ';';
        size_t n = split_at(line, sep, fld, MAXC);
        for (size_t i = 0; i < n; i++) {
            if (first && strncmp(fld[i], "elapsed", 7) == 0)
                timed[i] = any = 1;
            if (i)
                tl_sha256_update(&c, &sep, 1);
            if (!timed[i])
                tl_sha256_update(&c, fld[i], strlen(fld[i]));
        }
        tl_sha256_update(&c, "\n", 1);
        first = 0;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return -1;
    if (any)
        tl_sha256_final_hex(&c, hex);
    return any;
}

static tl_status write_files(tl_text *b, const tl_export_list *files, tl_error *err)
{
    for (size_t i = 0; files && i < files->count; i++) {
        char hex[65];
        if (tl_sha256_file(files->paths[i], hex) != 0)
            return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", files->paths[i],
                                strerror(errno));
        const char *slash = strrchr(files->paths[i], '/');
        tl_text_printf(b, "file\t");
        field(b, slash ? slash + 1 : files->paths[i]);
        tl_text_printf(b, "\t%s", hex);
        size_t n = strlen(files->paths[i]);
        if (n > 4 && strcmp(files->paths[i] + n - 4, ".csv") == 0 &&
            tl_record_untimed_sha(files->paths[i], hex) == 1)
            tl_text_printf(b, "\tuntimed=%s", hex);
        tl_text_printf(b, "\n");
    }
    return TL_OK;
}

static void write_results(tl_text *b, const tl_record_in *in)
{
    for (size_t i = 0; i < in->res->nsummary; i++) {
        const tl_summary_item *it = &in->res->summary[i];
        char v[600];
        tl_text_printf(b, "result\t%s\t", it->name);
        field(b, tl_record_value_text(it, v, sizeof v));
        tl_text_printf(b, "\t");
        field(b, it->kind == TL_VAL_NUMBER ? it->unit : "");
        tl_text_printf(b, "\n");
    }
}

static tl_status record_text(const tl_record_in *in, tl_text *b, tl_error *err)
{
    write_origin(b, in);
    write_params(b, in);
    if (in->table_path && write_table(b, in->table_path, err) != TL_OK)
        return TL_EINFEASIBLE;
    if (in->format)
        write_export(b, in);
    tl_text_printf(b, "tolerance\t%g\n", TL_RECORD_TOL);
    write_results(b, in);
    if (write_files(b, in->files, err) != TL_OK)
        return TL_EINFEASIBLE;
    if (b->failed)
        return tl_error_set(err, TL_ENOMEM, "record: out of memory");
    char hex[65];
    tl_sha256_hex(b->s, b->len, hex);
    tl_text_printf(b, "record-sha256\t%s\n", hex);
    return b->failed ? tl_error_set(err, TL_ENOMEM, "record: out of memory") : TL_OK;
}

tl_status tl_record_write(const char *path, const tl_record_in *in, tl_error *err)
{
    tl_text b = {0};
    tl_status st = record_text(in, &b, err);
    if (st == TL_OK) {
        tl_atomic a;
        if (tl_atomic_open(&a, path) != 0)
            st = tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
        else {
            fwrite(b.s, 1, b.len, a.fp);
            if (tl_atomic_commit(&a) != 0)
                st = tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
        }
    }
    free(b.s);
    return st;
}

/* ---- the exports of a session -------------------------------------------- */

/* What identifies a result: the lines of its record that say what was
 * run and what came out (the origin, every parameter, every result). */
static int result_key(const tl_record_in *in, char hex[65])
{
    tl_text b = {0};
    write_origin(&b, in);
    write_params(&b, in);
    write_results(&b, in);
    int ok = !b.failed;
    if (ok)
        tl_sha256_hex(b.s, b.len, hex);
    free(b.s);
    return ok ? 0 : -1;
}

/* The options of two exports that change their files' bytes, but for the
 * figures chosen. */
static int same_options(const tl_export_opts *a, const tl_export_opts *b)
{
    return a->caption == b->caption && a->mono == b->mono && a->dpi == b->dpi &&
           a->width_px == b->width_px && a->height_px == b->height_px &&
           a->csv_ru == b->csv_ru && !a->overlay && !b->overlay;
}

/* x's figures and those of eo: NULL (every figure) when either is. */
static void join_figures(tl_record_exports *x, const tl_export_opts *eo)
{
    if (!x->eo.figures || !eo->figures || !eo->figures[0]) {
        x->eo.figures = NULL;
        return;
    }
    char add[1024];
    snprintf(add, sizeof add, "%s", eo->figures);
    for (char *id = strtok(add, ","); id; id = strtok(NULL, ",")) {
        size_t n = strlen(x->figures);
        if (tl_app_figure_wanted(x->figures, id))
            continue;
        if (n + strlen(id) + 2 > sizeof x->figures) {
            x->eo.figures = NULL; /* too many to list: write them all */
            return;
        }
        snprintf(x->figures + n, sizeof x->figures - n, "%s%s", n ? "," : "", id);
    }
}

static int is_report_file(const char *path)
{
    size_t n = strlen(path);
    return (n > 10 && strcmp(path + n - 10, "-report.md") == 0) ||
           (n > 11 && strcmp(path + n - 11, "-report.pdf") == 0);
}

static void add_file(tl_export_list *l, const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *name = slash ? slash + 1 : path;
    size_t i = 0;
    for (; i < l->count; i++) { /* the same name written again: the last one */
        const char *s = strrchr(l->paths[i], '/');
        if (strcmp(s ? s + 1 : l->paths[i], name) == 0)
            break;
    }
    if (i == l->count && l->count == TL_EXPORT_MAX)
        return;
    snprintf(l->paths[i], sizeof l->paths[i], "%s", path);
    l->count += i == l->count;
}

void tl_record_exports_add(tl_record_exports *x, const tl_record_in *in)
{
    static const tl_export_opts none;
    const tl_export_opts *eo = in->eo ? in->eo : &none;
    const char *lang = in->lang ? in->lang : figure_lang();
    char key[65];
    if (!in->format || !in->files || result_key(in, key) != 0)
        return;
    if (strcmp(x->key, key) != 0 || strcmp(x->format, in->format) != 0 ||
        strcmp(x->lang, lang) != 0 || !same_options(&x->eo, eo)) {
        memset(x, 0, sizeof *x);
        snprintf(x->key, sizeof x->key, "%s", key);
        snprintf(x->format, sizeof x->format, "%s", in->format);
        snprintf(x->lang, sizeof x->lang, "%s", lang);
        x->eo = *eo;
        x->eo.overlay = NULL;
        x->eo.overlay_origin = NULL;
        x->eo.overlay_method = NULL;
        x->eo.figures = x->figures;
        x->figures[0] = '\0';
        if (!eo->figures || !eo->figures[0])
            x->eo.figures = NULL;
    }
    if (x->eo.figures)
        join_figures(x, eo);
    for (size_t i = 0; i < in->files->count; i++)
        if (!is_report_file(in->files->paths[i]))
            add_file(&x->files, in->files->paths[i]);
}

int tl_record_exports_use(const tl_record_exports *x, tl_record_in *in)
{
    char key[65];
    if (!x->files.count || result_key(in, key) != 0 || strcmp(key, x->key) != 0)
        return 0;
    in->format = x->format;
    in->eo = &x->eo;
    in->files = &x->files;
    in->lang = x->lang;
    return 1;
}

/* ---- reading ------------------------------------------------------------ */

typedef struct rec_line {
    const char *path;
    int no;
    char *f[5];
    int n;
} rec_line;

static tl_status bad(const rec_line *l, tl_error *err, const char *what)
{
    return tl_error_set(err, TL_EINVAL, "%s, line %d: %s", l->path, l->no, what);
}

static int copy(char *dst, size_t len, const char *src)
{
    return snprintf(dst, len, "%s", src) >= (int)len ? -1 : 0;
}

static int is_hex64(const char *s)
{
    size_t n = strspn(s, "0123456789abcdef");
    return n == 64 && s[n] == '\0';
}

static tl_status add_item(tl_record_item *items, size_t *n, size_t max, const rec_line *l,
                          int want_unit, tl_error *err)
{
    int untimed = !want_unit && l->n == 4 && strncmp(l->f[3], "untimed=", 8) == 0 &&
                  is_hex64(l->f[3] + 8);
    if (l->n != (want_unit ? 4 : 3) && !untimed)
        return bad(l, err, want_unit ? "expected NAME, VALUE and UNIT after the key"
                                     : "expected NAME and SHA256 (and untimed=SHA256) after "
                                       "the key");
    if (*n == max)
        return bad(l, err, "too many items of this kind");
    tl_record_item *it = &items[(*n)++];
    it->line = l->no;
    it->unit[0] = '\0';
    if (copy(it->name, sizeof it->name, l->f[1]) || copy(it->value, sizeof it->value, l->f[2]) ||
        (want_unit && copy(it->unit, sizeof it->unit, l->f[3])) ||
        (untimed && copy(it->unit, sizeof it->unit, l->f[3] + 8)))
        return bad(l, err, "a field is too long");
    if (!want_unit && !is_hex64(it->value))
        return bad(l, err, "the SHA-256 is not 64 hexadecimal digits");
    return TL_OK;
}

static tl_status read_export(tl_record *r, const rec_line *l, tl_error *err)
{
    if (l->n != 4 || (strcmp(l->f[1], "png") && strcmp(l->f[1], "svg") && strcmp(l->f[1], "pdf")))
        return bad(l, err, "expected the figure format (png, svg, pdf), the CSV style and "
                           "the options");
    if (strcmp(l->f[2], "ru") && strcmp(l->f[2], "portable"))
        return bad(l, err, "the CSV style is ru or portable");
    r->exported = 1;
    snprintf(r->format, sizeof r->format, "%s", l->f[1]);
    r->csv_ru = strcmp(l->f[2], "ru") == 0;
    for (char *o = strtok(l->f[3], " "); o; o = strtok(NULL, " ")) {
        char *end;
        if (strncmp(o, "figures=", 8) == 0 && !copy(r->figures, sizeof r->figures, o + 8))
            continue;
        if ((strcmp(o, "lang=en") == 0 || strcmp(o, "lang=ru") == 0)) {
            snprintf(r->lang, sizeof r->lang, "%s", o + 5);
            continue;
        }
        if (strcmp(o, "caption") == 0 || strcmp(o, "mono") == 0) {
            *(o[0] == 'c' ? &r->caption : &r->mono) = 1;
            continue;
        }
        if (strncmp(o, "dpi=", 4) == 0 && (r->dpi = strtod(o + 4, &end)) > 0 && !*end)
            continue;
        if (sscanf(o, "size=%dx%d", &r->width_px, &r->height_px) == 2)
            continue;
        return bad(l, err, "an unknown export option");
    }
    return TL_OK;
}

static tl_status read_number(const rec_line *l, long *v, tl_error *err)
{
    char *end;
    if (l->n != 2 || (*v = strtol(l->f[1], &end, 10)) < 1 || *end)
        return bad(l, err, "expected a positive whole number");
    return TL_OK;
}

static tl_status read_text(const rec_line *l, char *dst, size_t len, tl_error *err)
{
    if (l->n != 2 || !l->f[1][0])
        return bad(l, err, "expected one value after the key");
    return copy(dst, len, l->f[1]) ? bad(l, err, "the value is too long") : TL_OK;
}

static tl_status read_line(tl_record *r, rec_line *l, tl_error *err)
{
    const char *k = l->f[0];
    if (strcmp(k, "version") == 0)
        return read_text(l, r->version, sizeof r->version, err);
    if (strcmp(k, "problem") == 0)
        return read_text(l, r->problem, sizeof r->problem, err);
    if (strcmp(k, "variant") == 0)
        return read_number(l, &r->variant, err);
    if (strcmp(k, "task") == 0)
        return read_text(l, r->task, sizeof r->task, err);
    if (strcmp(k, "custom") == 0)
        return l->n == 1 ? TL_OK : bad(l, err, "custom takes no value");
    if (strcmp(k, "edited") == 0) {
        if (l->n != 2 || (strcmp(l->f[1], "yes") && strcmp(l->f[1], "no")))
            return bad(l, err, "edited is yes or no");
        r->edited = strcmp(l->f[1], "yes") == 0;
        return TL_OK;
    }
    if (strcmp(k, "method") == 0)
        return read_text(l, r->method, sizeof r->method, err);
    if (strcmp(k, "method-text") == 0)
        return read_text(l, r->method_text, sizeof r->method_text, err);
    if (strcmp(k, "param") == 0)
        return add_item(r->params, &r->nparams, TL_MAX_PARAMS, l, 1, err);
    if (strcmp(k, "result") == 0)
        return add_item(r->results, &r->nresults, TL_RECORD_MAX_RESULTS, l, 1, err);
    if (strcmp(k, "file") == 0)
        return add_item(r->files, &r->nfiles, TL_EXPORT_MAX, l, 0, err);
    if (strcmp(k, "table") == 0) {
        if (l->n != 3 || !is_hex64(l->f[2]) || copy(r->table, sizeof r->table, l->f[1]))
            return bad(l, err, "expected the table's path and its SHA-256");
        snprintf(r->table_sha, sizeof r->table_sha, "%s", l->f[2]);
        return TL_OK;
    }
    if (strcmp(k, "export") == 0)
        return read_export(r, l, err);
    if (strcmp(k, "tolerance") == 0) {
        char *end;
        if (l->n != 2 || !((r->tol = strtod(l->f[1], &end)) >= 0) || *end || r->tol >= 1)
            return bad(l, err, "the tolerance is a number from 0 to 1");
        return TL_OK;
    }
    return bad(l, err, "an unknown key");
}

static int split(char *s, rec_line *l)
{
    l->n = 0;
    for (;;) {
        if (l->n == 5)
            return -1;
        l->f[l->n++] = s;
        char *t = strchr(s, '\t');
        if (!t)
            return 0;
        *t = '\0';
        s = t + 1;
    }
}

static tl_status check_complete(const tl_record *r, const char *path, int lines,
                                tl_error *err)
{
    const char *missing = !r->version[0] ? "version" : !r->problem[0] ? "problem"
                          : !r->method[0] ? "method" : r->nresults == 0 ? "result" : NULL;
    if (missing)
        return tl_error_set(err, TL_EINVAL, "%s, line %d: the record ends without its %s line",
                            path, lines, missing);
    return TL_OK;
}

static tl_status read_lines(FILE *f, const char *path, tl_record *r, tl_error *err)
{
    char line[8192];
    rec_line l = {path, 0, {0}, 0};
    tl_sha256 c;
    tl_sha256_init(&c);
    int ended = 0;
    while (fgets(line, sizeof line, f)) {
        l.no++;
        size_t n = strlen(line);
        if (ended)
            return bad(&l, err, "a line after record-sha256, which ends the record");
        if (n == 0 || line[n - 1] != '\n')
            return bad(&l, err, feof(f) ? "the line is cut off (the record is truncated)"
                                        : "the line is too long");
        if (strncmp(line, "record-sha256\t", 14) == 0) {
            char want[65];
            tl_sha256_final_hex(&c, want);
            line[n - 1] = '\0';
            if (!is_hex64(line + 14))
                return bad(&l, err, "the SHA-256 is not 64 hexadecimal digits");
            r->sha_ok = strcmp(want, line + 14) == 0;
            ended = 1;
            continue;
        }
        tl_sha256_update(&c, line, n);
        line[--n] = '\0';
        if (line[0] == '#')
            continue;
        if (l.no == 1) {
            if (strcmp(line, "trajlab-record\t1") != 0)
                return bad(&l, err, "not a trajlab record (the first line is "
                                    "\"trajlab-record<TAB>1\")");
            continue;
        }
        if (split(line, &l) != 0)
            return bad(&l, err, "too many fields");
        if (read_line(r, &l, err) != TL_OK)
            return TL_EINVAL;
    }
    if (ferror(f))
        return tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(errno));
    if (l.no == 0)
        return tl_error_set(err, TL_EINVAL, "%s, line 1: the record is empty", path);
    if (!ended)
        return tl_error_set(err, TL_EINVAL, "%s, line %d: the record ends without its "
                                            "record-sha256 line (it is truncated)",
                            path, l.no + 1);
    return check_complete(r, path, l.no, err);
}

tl_status tl_record_parse(FILE *f, const char *name, tl_record *r, tl_error *err)
{
    memset(r, 0, sizeof *r);
    r->tol = TL_RECORD_TOL;
    return read_lines(f, name, r, err);
}

tl_status tl_record_read(const char *path, tl_record *r, tl_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return tl_error_set(err, TL_EINVAL, "%s: %s", path, strerror(errno));
    tl_status st = tl_record_parse(f, path, r, err);
    fclose(f);
    return st;
}
