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

/* What kind of value a parameter takes. A choice, a switch and an
 * interval are still doubles in the value arrays, so the engine and the
 * front ends pass one double per schema entry:
 *   - TL_PK_CHOICE: the value of one of options[] (e.g. gmodel 0, 1, 2);
 *     the edges take the option's name or its value;
 *   - TL_PK_SWITCH: 0 (off) or 1 (on);
 *   - TL_PK_INTERVAL: the lower end of a swept interval; the next schema
 *     entry, of kind TL_PK_INTERVAL_END, holds the upper end (lo <= hi,
 *     both in [min, max]). The edges show and take the pair as "lo..hi";
 *     a single number sets lo = hi (no sweep). The number of points is an
 *     ordinary whole-number parameter of the problem.
 * TL_PK_NUMBER with TL_P_INTEGER is the whole-number kind (TL_PK_WHOLE
 * sets that flag's meaning too). */
typedef enum tl_param_kind {
    TL_PK_NUMBER = 0,
    TL_PK_WHOLE,
    TL_PK_CHOICE,
    TL_PK_SWITCH,
    TL_PK_INTERVAL,
    TL_PK_INTERVAL_END
} tl_param_kind;

/* One option of a choice: its CLI/JSON/session name ("flat"), its label
 * ("flat Earth, constant g0 (1.3)") and the value the engine gets. */
typedef struct tl_choice {
    const char *name;
    const char *label;
    double value;
} tl_choice;

/* The message context of the symbols (tl_param_def.symbol): the edges
 * show a symbol through the catalogue as TL_SYMBOL_CONTEXT "\004" symbol
 * (gettext's msgctxt), never as the word or unit spelled alike; the
 * Russian catalogue gives the book's Cyrillic subscripts there (I_sp1 is
 * I_уд1), every other symbol has no translation. */
#define TL_SYMBOL_CONTEXT "parameter symbol"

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
    /* Appended (zero = a plain number, as before): */
    tl_param_kind kind;
    const tl_choice *options; /* TL_PK_CHOICE only */
    size_t noptions;
} tl_param_def;

/* The kind of def, with TL_P_INTEGER read as TL_PK_WHOLE. */
tl_param_kind tl_param_kind_of(const tl_param_def *def);

/* The option of a choice whose name is text (case-sensitive) or whose
 * value is the number text spells; NULL if none. */
const tl_choice *tl_param_option_parse(const tl_param_def *def, const char *text);
/* The option of a choice holding value v, or NULL. */
const tl_choice *tl_param_option_of(const tl_param_def *def, double v);

/* "flat, central, off": the option names of a choice, for messages. */
void tl_param_options_text(const tl_param_def *def, char *buf, size_t len);

#define TL_MAX_PARAMS 48

/* Checks one value (shown unit) against its range; on failure the message
 * reads: "e = 1.5 is out of range: allowed 0 <= e < 1". */
tl_status tl_param_check(const tl_param_def *def, double shown, tl_error *err);

/* Appends "MIN <= name <= MAX unit" (the allowed range) to err's message. */
void tl_error_add_range(tl_error *err, const tl_param_def *def);

/* Writes "0 <= e < 1" (the allowed range) into buf, with the unit as
 * given (the edge passes the translated one). */
void tl_param_range_text_in(const tl_param_def *def, const char *unit, char *buf, size_t len);

/* Checks all values (each against its range and kind; an interval's
 * ends also against each other), then converts shown -> SI. */
tl_status tl_params_to_si(const tl_param_def *defs, size_t n,
                          const double *shown, double *si, tl_error *err);

/* Point j (0..n-1) of n evenly spaced over a swept interval [lo, hi],
 * the ends exact (n = 11 gives the ends and the tenths); lo when n < 2. */
double tl_interval_point(double lo, double hi, long j, long n);

/* Index of the parameter called name, or -1. */
int tl_param_find(const tl_param_def *defs, size_t n, const char *name);

/* Strict number parsing for the edges: the whole string must be a finite
 * number (a decimal comma is accepted, as students type it). */
tl_status tl_parse_number(const char *text, double *out);

#endif
