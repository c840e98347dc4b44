#include "series.h"

#include <stdlib.h>
#include <string.h>

tl_series *tl_series_new(const char *name, const tl_column *cols, size_t ncols)
{
    tl_series *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    size_t n = strlen(name);
    if (n >= sizeof s->name)
        n = sizeof s->name - 1;
    memcpy(s->name, name, n);
    s->name[n] = '\0';
    s->cols = cols;
    s->ncols = ncols;
    return s;
}

void tl_series_free(tl_series *s)
{
    if (s) {
        free(s->data);
        free(s);
    }
}

tl_status tl_series_append(tl_series *s, const double *row)
{
    if (s->nrows == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 64;
        double *d = realloc(s->data, cap * s->ncols * sizeof *d);
        if (!d)
            return TL_ENOMEM;
        s->data = d;
        s->cap = cap;
    }
    memcpy(s->data + s->nrows * s->ncols, row, s->ncols * sizeof *row);
    s->nrows++;
    return TL_OK;
}

int tl_series_col(const tl_series *s, const char *name)
{
    for (size_t c = 0; c < s->ncols; c++)
        if (strcmp(s->cols[c].name, name) == 0)
            return (int)c;
    return -1;
}

double tl_series_get(const tl_series *s, size_t r, size_t c)
{
    return s->data[r * s->ncols + c];
}

double tl_series_shown(const tl_series *s, size_t r, size_t c)
{
    double scale = s->cols[c].scale;
    return tl_series_get(s, r, c) / (scale != 0.0 ? scale : 1.0);
}
