/* trajlab: the CSV line handling shared by variant tables and table
 * inputs (the data pack's CSV has no quoting and no commas in fields). */
#ifndef TL_CSV_H
#define TL_CSV_H

#include <stddef.h>

#define TL_CSV_MAX_FIELDS 64

/* Strips blanks and a trailing CR in place; returns the first non-blank. */
char *tl_csv_trim(char *s);

/* Splits line in place at commas into f[] (each field trimmed); returns
 * the number of fields, or -1 if there are more than TL_CSV_MAX_FIELDS. */
int tl_csv_split(char *line, char **f);

/* The CSV that trajlab writes: the portable one (',' between fields, a
 * decimal point) or, for spreadsheets set up for Russian (ru nonzero),
 * ';' between fields and a decimal comma. */
char tl_csv_sep(int ru);
/* v as "%.10g" (a decimal comma under ru) into buf; returns buf. */
char *tl_csv_number(double v, int ru, char *buf, size_t len);
/* Whether field s must be quoted in the style ru: it holds the field
 * separator, a quote or a line break. The writer then doubles its quotes. */
int tl_csv_needs_quotes(const char *s, int ru);

#endif
