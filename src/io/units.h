/* trajlab: the units a file may name in a header cell ("t [min]",
 * "roll [rad]"): one table of names, kinds and SI values, read by the
 * table input (io/table.c) to convert a column given in another unit of
 * the same kind as the one the problem shows. */
#ifndef TL_UNITS_H
#define TL_UNITS_H

#include <stddef.h>

typedef struct tl_unit {
    const char *name;  /* as written in brackets: "min" */
    const char *kind;  /* "time", "angle", "length" */
    double si;         /* SI value of one unit: 60 */
} tl_unit;

/* The unit named name, or NULL when the table has no such unit. */
const tl_unit *tl_unit_find(const char *name);

/* The names of the units of kind, ", "-separated, into buf ("s, min, h");
 * returns buf. */
const char *tl_unit_names(const char *kind, char *buf, size_t len);

/* The whole table, for tests: *n entries. */
const tl_unit *tl_units(size_t *n);

#endif
