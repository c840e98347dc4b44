/* trajlab: variant tables (share/variants/<id>.csv).
 *
 * The file is UTF-8 CSV with a header line; the first column is
 * "variant" (1, 2, ... in order); every schema parameter with a `column`
 * must have that column; extra columns are allowed and ignored, except
 * "sweep" (see check_sweep in variants.c) and "provenance": a text note
 * per row saying which cells were reconstructed (share/variants/
 * navigation.csv), kept in notes[] and shown to the user. Cells are
 * read by the parameter's kind (io/values.h: an option name, on/off,
 * "lo..hi"). Every value is checked against the schema's range. Errors
 * read "file:line: column: what is wrong".
 */
#ifndef TL_VARIANTS_H
#define TL_VARIANTS_H

#include <stddef.h>

#include "engine/problem.h"
#include "io/file.h" /* tl_read_file, once declared here */

typedef struct tl_variants {
    size_t count;   /* variants 1..count */
    size_t nparams; /* = the problem's nparams */
    double *values; /* count x nparams, shown units; defaults where no column */
    char **notes;   /* count provenance notes ("" when the cell is empty), or
                       NULL when the file has no provenance column */
} tl_variants;

/* Pure parser: text of length len, named fname in messages. */
tl_status tl_variants_parse(const char *text, size_t len, const char *fname,
                            const tl_problem *p, tl_variants *out, tl_error *err);

/* Reads datadir/variants/<p->variant_file> and parses it. A problem
 * without a variant file gets count = 0 and no error. */
tl_status tl_variants_load(const char *datadir, const tl_problem *p,
                           tl_variants *out, tl_error *err);

void tl_variants_free(tl_variants *v);

/* Values of variant n (1-based), or NULL if out of range. */
const double *tl_variant_row(const tl_variants *v, size_t n);

/* The provenance note of variant n (1-based): "" when the row has none
 * or the file no provenance column, NULL if n is out of range. */
const char *tl_variant_note(const tl_variants *v, size_t n);


#endif
