/* trajlab: the parameter schema.
 *
 * A problem's inputs are described by a static table of tl_param_def.
 * Values cross the edges (CLI, forms, variant files) in the shown unit of
 * the schema (the book's units: km, deg, h) and enter the engine in SI,
 * converted once by tl_params_to_si().
 */
#ifndef TL_PARAM_H
#define TL_PARAM_H

#include <stddef.h>

#include "status.h"

enum {
    TL_P_MIN_OPEN = 1u << 0, /* value must be > min (not >=) */
    TL_P_MAX_OPEN = 1u << 1, /* value must be < max (not <=) */
    TL_P_INTEGER = 1u << 2,  /* value must be a whole number */
    TL_P_KEY = 1u << 3       /* shown in the variant list */
};

typedef struct tl_param_def {
    const char *name;   /* CLI and JSON name, e.g. "e" */
    const char *label;  /* English label, e.g. "eccentricity" */
    const char *symbol; /* the book's symbol, e.g. "e", "Ω" */
    const char *unit;   /* shown unit, e.g. "km"; "" if dimensionless */
    double scale;       /* SI value of one shown unit */
    double def;         /* default, shown unit */
    double min, max;    /* allowed range, shown unit */
    unsigned flags;     /* TL_P_* */
    const char *column; /* variant-file column, or NULL */
    const char *why;    /* why the range is what it is, added to the
                           out-of-range message ("a positive angle means
                           climbing out"), or NULL */
} tl_param_def;

#define TL_MAX_PARAMS 48

/* Checks one value (shown unit) against its range; on failure the message
 * reads: "e = 1.5 is out of range: allowed 0 <= e < 1". */
tl_status tl_param_check(const tl_param_def *def, double shown, tl_error *err);

/* Appends "MIN <= name <= MAX unit" (the allowed range) to err's message. */
void tl_error_add_range(tl_error *err, const tl_param_def *def);

/* Writes "0 <= e < 1" (the allowed range) into buf. */
void tl_param_range_text(const tl_param_def *def, char *buf, size_t len);
/* The same with the unit as given (the edge passes the translated one). */
void tl_param_range_text_in(const tl_param_def *def, const char *unit, char *buf, size_t len);

/* Checks all values, then converts shown -> SI. */
tl_status tl_params_to_si(const tl_param_def *defs, size_t n,
                          const double *shown, double *si, tl_error *err);

/* Index of the parameter called name, or -1. */
int tl_param_find(const tl_param_def *defs, size_t n, const char *name);

/* Strict number parsing for the edges: the whole string must be a finite
 * number (a decimal comma is accepted, as students type it). */
tl_status tl_parse_number(const char *text, double *out);

#endif
