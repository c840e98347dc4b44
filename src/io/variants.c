#include "io/variants.h"

#include "io/csv.h"
#include "io/file.h"
#include "io/values.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FIELDS TL_CSV_MAX_FIELDS
#define MAX_VARIANTS 1000
/* the data pack's largest is a few kB: a thousand variants of 64 cells */
#define TL_VARIANTS_MAX_BYTES ((size_t)4 << 20)

/* One CSV line split in place at commas. */
typedef struct csv_line {
    size_t n;
    char *f[TL_CSV_MAX_FIELDS];
} csv_line;

static int split_line(char *s, csv_line *out)
{
    int n = tl_csv_split(s, out->f);
    out->n = n < 0 ? 0 : (size_t)n;
    return n < 0 ? -1 : 0;
}

/* Next line of the buffer: NUL-terminates it and advances *pos. */
static char *next_line(char *buf, size_t len, size_t *pos)
{
    if (*pos >= len)
        return NULL;
    char *line = buf + *pos;
    char *nl = memchr(line, '\n', len - *pos);
    if (nl) {
        *nl = '\0';
        *pos = (size_t)(nl - buf) + 1;
    } else {
        *pos = len;
    }
    return line;
}

typedef struct header_map {
    int col_of_param[TL_MAX_PARAMS]; /* -1: no column, use the default */
    size_t ncols;
    int sweep_col; /* the "sweep" column when no parameter reads it, or -1 */
    int note_col;  /* the "provenance" column, or -1 */
} header_map;

static tl_status map_header(char *line, const char *fname, const tl_problem *p,
                            header_map *hm, tl_error *err)
{
    csv_line h;
    if (split_line(line, &h) != 0)
        return tl_error_set(err, TL_EINVAL, "%s:1: header: more than %d columns",
                            fname, MAX_FIELDS);
    for (size_t i = 0; i < h.n; i++)
        h.f[i] = tl_csv_trim(h.f[i]);
    if (strcmp(h.f[0], "variant") != 0)
        return tl_error_set(err, TL_EINVAL,
                            "%s:1: %s: the first column must be \"variant\"",
                            fname, h.f[0][0] ? h.f[0] : "(empty)");
    hm->ncols = h.n;
    hm->sweep_col = -1;
    hm->note_col = -1;
    for (size_t i = 1; i < h.n; i++) {
        if (strcmp(h.f[i], "sweep") == 0)
            hm->sweep_col = (int)i;
        if (strcmp(h.f[i], "provenance") == 0)
            hm->note_col = (int)i;
    }
    for (size_t k = 0; k < p->nparams; k++) {
        const char *want = p->params[k].column;
        hm->col_of_param[k] = -1;
        if (!want)
            continue;
        for (size_t i = 1; i < h.n; i++)
            if (strcmp(h.f[i], want) == 0) {
                if (hm->col_of_param[k] >= 0)
                    return tl_error_set(err, TL_EINVAL, "%s:1: %s: column appears twice",
                                        fname, want);
                hm->col_of_param[k] = (int)i;
            }
        if (hm->col_of_param[k] < 0)
            return tl_error_set(err, TL_EINVAL,
                                "%s:1: %s: missing column (parameter %s)", fname,
                                want, p->params[k].name);
    }
    int intervals = 0;
    for (size_t k = 0; k < p->nparams; k++) {
        intervals |= p->params[k].kind == TL_PK_INTERVAL;
        if (hm->col_of_param[k] >= 0 && hm->col_of_param[k] == hm->sweep_col)
            hm->sweep_col = -1;
    }
    if (!intervals)
        hm->sweep_col = -1;
    return TL_OK;
}

/* One cell of parameter k, by its kind: a number as always (its own
 * message), a choice's option, a switch, an interval "lo..hi". */
static tl_status parse_cell(const char *cell, size_t lineno, const char *fname,
                            const tl_problem *p, size_t k, double *vals, tl_error *err)
{
    const tl_param_def *d = &p->params[k];
    tl_param_kind kind = tl_param_kind_of(d);
    tl_error e;
    if (kind == TL_PK_NUMBER || kind == TL_PK_WHOLE) {
        if (strchr(cell, ',') || tl_parse_number(cell, &vals[k]) != TL_OK)
            return tl_error_set(err, TL_EINVAL, "%s:%zu: %s: \"%s\" is not a number",
                                fname, lineno, d->column, cell);
        if (tl_param_check(d, vals[k], &e) == TL_OK)
            return TL_OK;
    } else if (tl_value_parse(p->params, p->nparams, k, cell, vals, &e) == TL_OK) {
        return TL_OK;
    }
    return tl_error_set(err, TL_EINVAL, "%s:%zu: %s: %s", fname, lineno, d->column, e.msg);
}

/* The optional "sweep" column (share/variants/transfer.csv) names the
 * column of the interval that the variant sweeps: it must be one of the
 * problem's intervals, and the row's other intervals must be single
 * values. A problem that has a parameter of its own in that column reads
 * it as that parameter instead; one without intervals ignores it. */
static tl_status check_sweep(const char *cell, size_t lineno, const char *fname,
                             const tl_problem *p, const double *vals, tl_error *err)
{
    if (!cell[0])
        return TL_OK;
    int named = -1;
    for (size_t k = 0; k < p->nparams; k++)
        if (p->params[k].kind == TL_PK_INTERVAL && p->params[k].column &&
            strcmp(p->params[k].column, cell) == 0)
            named = (int)k;
    if (named < 0)
        return tl_error_set(err, TL_EINVAL,
                            "%s:%zu: sweep: \"%s\" is not the column of an interval",
                            fname, lineno, cell);
    for (size_t k = 0; k + 1 < p->nparams; k++)
        if (p->params[k].kind == TL_PK_INTERVAL && (int)k != named && vals[k] != vals[k + 1])
            return tl_error_set(err, TL_EINVAL,
                                "%s:%zu: sweep: the variant sweeps %s, but %s is an interval too",
                                fname, lineno, cell, p->params[k].column);
    return TL_OK;
}

/* A copy of the row's provenance cell (trimmed), for notes[]. */
static char *note_of(char *line_copy, const header_map *hm)
{
    csv_line r;
    const char *cell = "";
    if (hm->note_col >= 0 && split_line(line_copy, &r) == 0 && (size_t)hm->note_col < r.n)
        cell = tl_csv_trim(r.f[hm->note_col]);
    size_t n = strlen(cell);
    char *s = malloc(n + 1);
    if (s)
        memcpy(s, cell, n + 1);
    return s;
}

static tl_status parse_row(char *line, size_t lineno, size_t expect_variant,
                           const char *fname, const tl_problem *p,
                           const header_map *hm, double *vals, tl_error *err)
{
    csv_line r;
    if (split_line(line, &r) != 0 || r.n != hm->ncols)
        return tl_error_set(err, TL_EINVAL, "%s:%zu: row: %zu fields, the header has %zu",
                            fname, lineno, r.n, hm->ncols);
    double v;
    if (tl_parse_number(tl_csv_trim(r.f[0]), &v) != TL_OK || v != (double)expect_variant)
        return tl_error_set(err, TL_EINVAL,
                            "%s:%zu: variant: \"%s\" should be %zu (variants are numbered in order)",
                            fname, lineno, tl_csv_trim(r.f[0]), expect_variant);
    /* the defaults first: an interval's cell writes its end entry too */
    for (size_t k = 0; k < p->nparams; k++)
        vals[k] = p->params[k].def;
    for (size_t k = 0; k < p->nparams; k++) {
        if (hm->col_of_param[k] < 0)
            continue;
        tl_status st = parse_cell(tl_csv_trim(r.f[hm->col_of_param[k]]), lineno, fname, p, k,
                                  vals, err);
        if (st != TL_OK)
            return st;
    }
    if (hm->sweep_col < 0)
        return TL_OK;
    return check_sweep(tl_csv_trim(r.f[hm->sweep_col]), lineno, fname, p, vals, err);
}

static int blank(const char *s)
{
    return s[strspn(s, " \t\r")] == '\0';
}

tl_status tl_variants_parse(const char *text, size_t len, const char *fname,
                            const tl_problem *p, tl_variants *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    out->nparams = p->nparams;
    if (memchr(text, '\0', len))
        return tl_error_set(err, TL_EINVAL, "%s: not a text file (NUL byte)", fname);
    char *buf = malloc(len + 1);
    if (!buf)
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
    memcpy(buf, text, len);
    buf[len] = '\0';
    size_t pos = 0, lineno = 1;
    if (len >= 3 && memcmp(buf, "\xEF\xBB\xBF", 3) == 0)
        pos = 3; /* a BOM from a spreadsheet */
    header_map hm = {0};
    char *line = next_line(buf, len, &pos);
    tl_status st;
    if (!line || blank(line)) {
        st = tl_error_set(err, TL_EINVAL, "%s:1: header: the file is empty", fname);
        goto fail;
    }
    if ((st = map_header(line, fname, p, &hm, err)) != TL_OK)
        goto fail;
    while ((line = next_line(buf, len, &pos)) != NULL) {
        lineno++;
        if (blank(line))
            continue;
        if (out->count == MAX_VARIANTS) {
            st = tl_error_set(err, TL_EINVAL, "%s:%zu: row: more than %d variants",
                              fname, lineno, MAX_VARIANTS);
            goto fail;
        }
        double *grown = realloc(out->values, (out->count + 1) * p->nparams * sizeof *grown);
        if (!grown) {
            st = tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
            goto fail;
        }
        out->values = grown;
        if (hm.note_col >= 0) {
            char **gn = realloc(out->notes, (out->count + 1) * sizeof *gn);
            if (gn)
                out->notes = gn;
            /* the note from a copy: parse_row splits the line in place */
            char *copy = gn ? malloc(strlen(line) + 1) : NULL;
            if (copy)
                strcpy(copy, line);
            char *note = copy ? note_of(copy, &hm) : NULL;
            free(copy);
            if (!note) {
                st = tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
                goto fail;
            }
            out->notes[out->count] = note;
        }
        st = parse_row(line, lineno, out->count + 1, fname, p, &hm,
                       out->values + out->count * p->nparams, err);
        if (st != TL_OK) {
            if (out->notes)
                free(out->notes[out->count]);
            goto fail;
        }
        out->count++;
    }
    if (out->count == 0) {
        st = tl_error_set(err, TL_EINVAL, "%s:%zu: row: no variants after the header",
                          fname, lineno);
        goto fail;
    }
    free(buf);
    return TL_OK;
fail:
    free(buf);
    tl_variants_free(out);
    return st;
}

tl_status tl_variants_load(const char *datadir, const tl_problem *p,
                           tl_variants *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    out->nparams = p->nparams;
    if (!p->variant_file)
        return TL_OK;
    char path[4096];
    snprintf(path, sizeof path, "%s/variants/%s", datadir, p->variant_file);
    size_t len = 0;
    char *text = tl_file_read(path, TL_VARIANTS_MAX_BYTES, &len, err);
    if (!text)
        return TL_EINVAL;
    tl_status st = tl_variants_parse(text, len, path, p, out, err);
    free(text);
    return st;
}

void tl_variants_free(tl_variants *v)
{
    if (v->notes)
        for (size_t i = 0; i < v->count; i++)
            free(v->notes[i]);
    free(v->notes);
    v->notes = NULL;
    free(v->values);
    v->values = NULL;
    v->count = 0;
}

const char *tl_variant_note(const tl_variants *v, size_t n)
{
    if (n < 1 || n > v->count)
        return NULL;
    return v->notes ? v->notes[n - 1] : "";
}

const double *tl_variant_row(const tl_variants *v, size_t n)
{
    if (n < 1 || n > v->count)
        return NULL;
    return v->values + (n - 1) * v->nparams;
}
