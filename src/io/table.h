/* trajlab: table inputs (run --table FILE), e.g. a roll program γ(t).
 *
 * CSV with a header line; a header cell is a column name, optionally
 * followed by its unit in brackets ("roll [deg]"), as trajlab's own CSV
 * export writes it. The columns the problem needs may come in any order;
 * others are ignored, but a column the problem needs may come only once.
 * A value is in the unit its header cell names, converted to SI through
 * the units table (io/units.h: "t [min]" for a column shown in s), or in
 * the column's shown unit when the cell names none; an unknown unit, or
 * one of another kind, is refused by name. A UTF-8 BOM is skipped. Only
 * a regular file is read (io/file.h), a line at a time, and the reading
 * stops at the first error: more than TL_TABLE_MAX_ROWS rows, a line
 * longer than TL_TABLE_LINE_MAX or a file larger than TL_TABLE_MAX_BYTES
 * is refused there. Errors read "file:line: column: what is wrong". */
#ifndef TL_TABLE_H
#define TL_TABLE_H

#include <stddef.h>

#include "engine/problem.h"

#define TL_TABLE_MAX_ROWS 100000
#define TL_TABLE_LINE_MAX 4096
#define TL_TABLE_MAX_BYTES ((size_t)16 << 20)

/* Parses text into out (out->data malloc'ed, caller frees with
 * tl_table_free). */
tl_status tl_table_parse(const char *text, size_t len, const char *fname,
                         const tl_column *cols, size_t ncols, tl_table *out,
                         tl_error *err);
tl_status tl_table_load(const char *path, const tl_column *cols, size_t ncols,
                        tl_table *out, tl_error *err);
void tl_table_free(tl_table *t);
/* A copy of src with data of its own (an empty table for an empty src):
 * TL_OK, or TL_ENOMEM with dst empty. */
tl_status tl_table_copy(const tl_table *src, tl_table *dst);

#endif
