/* trajlab: the CSV line handling shared by variant tables and table
 * inputs (the data pack's CSV has no quoting and no commas in fields). */
#ifndef TL_CSV_H
#define TL_CSV_H

#define TL_CSV_MAX_FIELDS 64

/* Strips blanks and a trailing CR in place; returns the first non-blank. */
char *tl_csv_trim(char *s);

/* Splits line in place at commas into f[] (each field trimmed); returns
 * the number of fields, or -1 if there are more than TL_CSV_MAX_FIELDS. */
int tl_csv_split(char *line, char **f);

#endif
