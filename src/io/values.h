/* trajlab: parameter values as text, by the parameter's kind: the one
 * reading and writing of values shared by the variant files, the CLI's
 * --set, the form and the session file (app.h wraps these per problem).
 *
 *   number, whole number  a plain decimal in range (written back with 10
 *                         digits, or 17 where 10 do not give the value)
 *   choice                an option's name ("flat") or its value ("2", as
 *                         files and scripts from before the choice kinds
 *                         have it); written back as the name
 *   switch                on/off, yes/no, 1/0; written back as on/off
 *   interval              "lo..hi" or one number (lo = hi), both ends in
 *                         range, lo <= hi; written back as "lo..hi"; the
 *                         end entry is read and written with its interval
 *                         ("" alone)
 */
#ifndef TL_VALUES_H
#define TL_VALUES_H

#include <stddef.h>

#include "engine/param.h"

/* Reads text as a plain number of d (shown units) in range. An empty
 * text, a non-number and an out-of-range value each get their own
 * message naming the field, the text and the allowed range. */
tl_status tl_value_parse_number(const tl_param_def *d, const char *text, double *v,
                                tl_error *err);

/* Reads text as the value of defs[i] by its kind into shown[i] (and
 * shown[i + 1] for an interval). Nothing is written on failure. */
tl_status tl_value_parse(const tl_param_def *defs, size_t n, size_t i, const char *text,
                         double *shown, tl_error *err);

/* The text of shown[i] as tl_value_parse reads it back. Returns buf. */
const char *tl_value_text(const tl_param_def *defs, size_t n, const double *shown, size_t i,
                          char *buf, size_t len);

/* The kind's name for the edges' listings and JSON: "number", "whole",
 * "choice", "switch", "interval", "interval end". */
const char *tl_value_kind_name(const tl_param_def *d);

#endif
