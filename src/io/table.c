#include "io/table.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io/csv.h"
#include "io/variants.h"

#define MAX_FIELDS TL_CSV_MAX_FIELDS

/* "roll [deg]" -> "roll": the name part of a header cell. */
static void cell_name(const char *cell, char *name, size_t len)
{
    size_t n = strcspn(cell, "[");
    while (n && cell[n - 1] == ' ')
        n--;
    if (n >= len)
        n = len - 1;
    memcpy(name, cell, n);
    name[n] = '\0';
}

static tl_status map_header(char *line, const char *fname, const tl_column *cols, size_t ncols,
                            int *where, int *nfields, tl_error *err)
{
    char *f[MAX_FIELDS];
    if ((*nfields = tl_csv_split(line, f)) < 0)
        return tl_error_set(err, TL_EINVAL, "%s:1: header: more than %d columns", fname, MAX_FIELDS);
    for (size_t c = 0; c < ncols; c++) {
        where[c] = -1;
        for (int i = 0; i < *nfields; i++) {
            char name[64];
            cell_name(f[i], name, sizeof name);
            if (strcmp(name, cols[c].name) == 0)
                where[c] = i;
        }
        if (where[c] < 0)
            return tl_error_set(err, TL_EINVAL, "%s:1: %s: missing column (%s, %s)", fname,
                                cols[c].name, cols[c].label, cols[c].unit);
    }
    return TL_OK;
}

static tl_status parse_row(char *line, size_t lineno, const char *fname, const tl_column *cols,
                           size_t ncols, const int *where, int nfields, double *row, tl_error *err)
{
    char *f[MAX_FIELDS];
    int n = tl_csv_split(line, f);
    if (n != nfields)
        return tl_error_set(err, TL_EINVAL, "%s:%zu: row: %d fields, the header has %d", fname,
                            lineno, n, nfields);
    for (size_t c = 0; c < ncols; c++) {
        double v;
        if (tl_parse_number(f[where[c]], &v) != TL_OK)
            return tl_error_set(err, TL_EINVAL, "%s:%zu: %s: \"%s\" is not a number", fname,
                                lineno, cols[c].name, f[where[c]]);
        row[c] = v * cols[c].scale;
    }
    return TL_OK;
}

tl_status tl_table_parse(const char *text, size_t len, const char *fname,
                         const tl_column *cols, size_t ncols, tl_table *out, tl_error *err)
{
    memset(out, 0, sizeof *out);
    out->ncols = ncols;
    if (ncols == 0 || ncols > MAX_FIELDS || memchr(text, '\0', len))
        return tl_error_set(err, TL_EINVAL, "%s: not a text table", fname);
    char *buf = malloc(len + 1);
    double *data = NULL;
    tl_status st = TL_OK;
    if (!buf)
        return tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
    memcpy(buf, text, len);
    buf[len] = '\0';
    int where[MAX_FIELDS], nfields = 0;
    size_t lineno = 0, nrows = 0, cap = 0;
    for (char *line = buf, *next; line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        lineno++;
        if (*tl_csv_trim(line) == '\0' || line[0] == '#')
            continue;
        if (nfields == 0) {
            if ((st = map_header(line, fname, cols, ncols, where, &nfields, err)) != TL_OK)
                break;
            continue;
        }
        if (nrows == TL_TABLE_MAX_ROWS) {
            st = tl_error_set(err, TL_EINVAL, "%s:%zu: row: more than %d rows", fname, lineno,
                              TL_TABLE_MAX_ROWS);
            break;
        }
        if (nrows == cap) {
            cap = cap ? 2 * cap : 64;
            double *g = realloc(data, cap * ncols * sizeof *g);
            if (!g) {
                st = tl_error_set(err, TL_ENOMEM, "%s: out of memory", fname);
                break;
            }
            data = g;
        }
        st = parse_row(line, lineno, fname, cols, ncols, where, nfields, data + nrows * ncols, err);
        if (st != TL_OK)
            break;
        nrows++;
    }
    if (st == TL_OK && nfields == 0)
        st = tl_error_set(err, TL_EINVAL, "%s:1: header: the file is empty", fname);
    else if (st == TL_OK && nrows == 0)
        st = tl_error_set(err, TL_EINVAL, "%s:%zu: row: no rows after the header", fname, lineno);
    free(buf);
    if (st != TL_OK) {
        free(data);
        return st;
    }
    out->nrows = nrows;
    out->data = data;
    return TL_OK;
}

tl_status tl_table_load(const char *path, const tl_column *cols, size_t ncols, tl_table *out,
                        tl_error *err)
{
    size_t len = 0;
    memset(out, 0, sizeof *out);
    char *text = tl_read_file(path, &len, err);
    if (!text)
        return TL_EINVAL;
    tl_status st = tl_table_parse(text, len, path, cols, ncols, out, err);
    free(text);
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
