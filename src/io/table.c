#include "io/table.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/csv.h"
#include "io/file.h"
#include "io/units.h"
#include "io/variants.h"

#define MAX_FIELDS TL_CSV_MAX_FIELDS

/* Where the lines come from: the text of tl_table_parse or the file of
 * tl_table_load, read a line at a time so that the first error ends the
 * reading (a 10-million-row file stops at row TL_TABLE_MAX_ROWS + 1). */
typedef struct line_src {
    const char *text; /* the text, or NULL for fp */
    size_t len, at;
    FILE *fp;
    size_t bytes; /* read so far */
} line_src;

enum { LINE_OK, LINE_EOF, LINE_LONG, LINE_NUL, LINE_BIG, LINE_ERR };

static int src_getc(line_src *s)
{
    if (s->text)
        return s->at < s->len ? (unsigned char)s->text[s->at++] : EOF;
    return getc(s->fp);
}

/* The next line into buf (TL_TABLE_LINE_MAX + 1 bytes), without its '\n'. */
static int next_line(line_src *s, char *buf)
{
    size_t n = 0;
    int c, any = 0;
    while ((c = src_getc(s)) != EOF) {
        any = 1;
        if (++s->bytes > TL_TABLE_MAX_BYTES)
            return LINE_BIG;
        if (c == '\n')
            break;
        if (c == '\0')
            return LINE_NUL;
        if (n == TL_TABLE_LINE_MAX)
            return LINE_LONG;
        buf[n++] = (char)c;
    }
    buf[n] = '\0';
    if (!s->text && ferror(s->fp))
        return LINE_ERR;
    return any ? LINE_OK : LINE_EOF;
}

/* "roll [deg]" -> "roll" and "deg" ("" when the cell names no unit). */
static void cell_split(const char *cell, char *name, char *unit, size_t len)
{
    size_t n = strcspn(cell, "[");
    const char *u = cell[n] ? cell + n + 1 : cell + n;
    while (n && cell[n - 1] == ' ')
        n--;
    snprintf(name, len, "%.*s", (int)n, cell);
    size_t un = strcspn(u, "]");
    while (un && u[un - 1] == ' ')
        un--;
    while (un && *u == ' ')
        u++, un--;
    snprintf(unit, len, "%.*s", (int)un, u);
}

/* The SI value of one unit of a column given in unit (the column's own
 * unit when the cell names none); the units table decides the others. */
static tl_status column_scale(const char *fname, const tl_column *col, const char *cell,
                              const char *unit, double *scale, tl_error *err)
{
    if (!unit[0] || strcmp(unit, col->unit) == 0) {
        *scale = col->scale;
        return TL_OK;
    }
    const tl_unit *u = tl_unit_find(unit), *own = tl_unit_find(col->unit);
    char names[128];
    if (own)
        tl_unit_names(own->kind, names, sizeof names);
    else
        snprintf(names, sizeof names, "%s", col->unit[0] ? col->unit : TL_N_("no unit"));
    /* the cell as the file has it ("t [km]"): a name or a unit alone
     * would be said in the catalogue's words, not the file's */
    if (!u)
        return tl_error_set(err, TL_EINVAL, "%s:1: \"%s\": unknown unit (the column takes %s)",
                            fname, cell, names);
    if (!own || strcmp(u->kind, own->kind) != 0)
        return tl_error_set(err, TL_EINVAL, "%s:1: \"%s\": a unit of %s (the column takes %s)",
                            fname, cell, u->kind, names);
    *scale = u->si;
    return TL_OK;
}

typedef struct reader {
    const char *fname;
    const tl_column *cols;
    size_t ncols;
    int where[MAX_FIELDS];
    double scale[MAX_FIELDS];
    int nfields; /* 0 until the header */
    size_t nrows, cap;
    double *data;
} reader;

static tl_status map_header(reader *r, char *line, tl_error *err)
{
    char *f[MAX_FIELDS];
    if ((r->nfields = tl_csv_split(line, f)) < 0)
        return tl_error_set(err, TL_EINVAL, "%s:1: header: more than %d columns", r->fname,
                            MAX_FIELDS);
    for (size_t c = 0; c < r->ncols; c++) {
        r->where[c] = -1;
        for (int i = 0; i < r->nfields; i++) {
            char name[64], unit[64];
            cell_split(f[i], name, unit, sizeof name);
            if (strcmp(name, r->cols[c].name) != 0)
                continue;
            if (r->where[c] >= 0)
                return tl_error_set(err, TL_EINVAL, "%s:1: %s: column appears twice", r->fname,
                                    r->cols[c].name);
            r->where[c] = i;
            tl_status st = column_scale(r->fname, &r->cols[c], f[i], unit, &r->scale[c], err);
            if (st != TL_OK)
                return st;
        }
        if (r->where[c] < 0)
            return tl_error_set(err, TL_EINVAL, "%s:1: %s: missing column (%s, %s)", r->fname,
                                r->cols[c].name, r->cols[c].label, r->cols[c].unit);
    }
    return TL_OK;
}

static tl_status parse_row(reader *r, char *line, size_t lineno, double *row, tl_error *err)
{
    char *f[MAX_FIELDS];
    int n = tl_csv_split(line, f);
    if (n != r->nfields)
        return tl_error_set(err, TL_EINVAL, "%s:%zu: row: %d fields, the header has %d",
                            r->fname, lineno, n, r->nfields);
    for (size_t c = 0; c < r->ncols; c++) {
        double v;
        if (tl_parse_number(f[r->where[c]], &v) != TL_OK)
            return tl_error_set(err, TL_EINVAL, "%s:%zu: %s: \"%s\" is not a number", r->fname,
                                lineno, r->cols[c].name, f[r->where[c]]);
        row[c] = v * r->scale[c];
    }
    return TL_OK;
}

static tl_status feed(reader *r, char *line, size_t lineno, tl_error *err)
{
    if (lineno == 1 && memcmp(line, "\xEF\xBB\xBF", 3) == 0)
        memmove(line, line + 3, strlen(line + 3) + 1); /* a BOM from a spreadsheet */
    if (*tl_csv_trim(line) == '\0' || line[0] == '#')
        return TL_OK;
    if (r->nfields == 0)
        return map_header(r, line, err);
    if (r->nrows == TL_TABLE_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL, "%s:%zu: row: more than %d rows", r->fname, lineno,
                            TL_TABLE_MAX_ROWS);
    if (r->nrows == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 64;
        double *g = realloc(r->data, cap * r->ncols * sizeof *g);
        if (!g)
            return tl_error_set(err, TL_ENOMEM, "%s: out of memory", r->fname);
        r->data = g;
        r->cap = cap;
    }
    tl_status st = parse_row(r, line, lineno, r->data + r->nrows * r->ncols, err);
    r->nrows += st == TL_OK;
    return st;
}

static tl_status read_lines(line_src *src, const char *fname, const tl_column *cols,
                            size_t ncols, tl_table *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    out->ncols = ncols;
    if (ncols == 0 || ncols > MAX_FIELDS)
        return tl_error_set(err, TL_EINVAL, "%s: not a text table", fname);
    char *buf = malloc(TL_TABLE_LINE_MAX + 1);
    if (!buf)
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
    reader r = {.fname = fname, .cols = cols, .ncols = ncols};
    tl_status st = TL_OK;
    size_t lineno = 0;
    int got;
    while (st == TL_OK && (got = next_line(src, buf)) != LINE_EOF) {
        lineno++;
        if (got == LINE_NUL)
            st = tl_error_set(err, TL_EINVAL, "%s:%zu: not a text table (a NUL byte)", fname,
                              lineno);
        else if (got == LINE_LONG)
            st = tl_error_set(err, TL_EINVAL, "%s:%zu: a line longer than %d bytes", fname,
                              lineno, TL_TABLE_LINE_MAX);
        else if (got == LINE_BIG)
            st = tl_error_set(err, TL_EINVAL, "%s: more than the limit of %zu bytes", fname,
                              (size_t)TL_TABLE_MAX_BYTES);
        else if (got == LINE_ERR)
            st = tl_error_set(err, TL_EINVAL, "%s: cannot read the file", fname);
        else
            st = feed(&r, buf, lineno, err);
    }
    free(buf);
    if (st == TL_OK && r.nfields == 0)
        st = tl_error_set(err, TL_EINVAL, "%s:1: header: the file is empty", fname);
    else if (st == TL_OK && r.nrows == 0)
        st = tl_error_set(err, TL_EINVAL, "%s:%zu: row: no rows after the header", fname, lineno);
    if (st != TL_OK) {
        free(r.data);
        return st;
    }
    out->nrows = r.nrows;
    out->data = r.data;
    return TL_OK;
}

tl_status tl_table_parse(const char *text, size_t len, const char *fname,
                         const tl_column *cols, size_t ncols, tl_table *out, tl_error *err)
{
    line_src src = {.text = text ? text : "", .len = text ? len : 0};
    return read_lines(&src, fname, cols, ncols, out, err);
}

tl_status tl_table_load(const char *path, const tl_column *cols, size_t ncols, tl_table *out,
                        tl_error *err)
{
    memset(out, 0, sizeof *out);
    /* no limit at the open: the reading stops at the first of the row
     * limit and the size limit, whichever the file reaches first */
    FILE *fp = tl_file_open(path, SIZE_MAX, err);
    if (!fp)
        return TL_EINVAL;
    line_src src = {.fp = fp};
    tl_status st = read_lines(&src, path, cols, ncols, out, err);
    fclose(fp);
    return st;
}

tl_status tl_table_copy(const tl_table *src, tl_table *dst)
{
    *dst = (tl_table){0};
    if (!src || !src->data)
        return TL_OK;
    size_t n = src->nrows * src->ncols;
    double *d = malloc((n ? n : 1) * sizeof *d);
    if (!d)
        return TL_ENOMEM;
    memcpy(d, src->data, n * sizeof *d);
    *dst = (tl_table){src->nrows, src->ncols, d};
    return TL_OK;
}

void tl_table_free(tl_table *t)
{
    /* the table owns what it points at; its users only read it */
    free((void *)(uintptr_t)t->data);
    t->data = NULL;
    t->nrows = 0;
}
