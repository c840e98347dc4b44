/* trajlab: series tables.
 *
 * A series is a table of rows with named columns. Values are stored in SI
 * units; each column carries the unit it is shown in and the SI scale of
 * that unit (value_shown = value_SI / scale), so CSV export, tables and
 * figures show the book's units without the engine using them.
 */
#ifndef TL_SERIES_H
#define TL_SERIES_H

#include <stddef.h>

#include "status.h"

#define TL_NAME_MAX 32
#define TL_UNIT_MAX 16
#define TL_LABEL_MAX 64

typedef struct tl_column {
    const char *name;  /* machine name, e.g. "lat" */
    const char *label; /* human label, e.g. "latitude φ" */
    const char *unit;  /* unit shown, e.g. "deg"; "" if dimensionless */
    double scale;      /* SI value of one shown unit, e.g. pi/180 */
} tl_column;

typedef struct tl_series {
    char name[TL_NAME_MAX]; /* e.g. "track" */
    size_t ncols;
    size_t nrows;
    size_t cap;
    const tl_column *cols; /* not owned: column tables are static data */
    double *data;          /* row-major, nrows x ncols, SI */
} tl_series;

/* Creates an empty series; cols must outlive it. NULL on out of memory. */
tl_series *tl_series_new(const char *name, const tl_column *cols, size_t ncols);
void tl_series_free(tl_series *s);

/* Appends one row of ncols SI values. TL_ENOMEM on failure. */
tl_status tl_series_append(tl_series *s, const double *row);

/* Column index by name, or -1. */
int tl_series_col(const tl_series *s, const char *name);

/* Value at row r, column c (SI); r < nrows and c < ncols are the caller's
 * to keep (no abort() below main). */
double tl_series_get(const tl_series *s, size_t r, size_t c);

/* Value in the shown unit. */
double tl_series_shown(const tl_series *s, size_t r, size_t c);

#endif
