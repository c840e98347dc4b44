/* trajlab: the result of a run: summary values, series tables, iteration
 * history, status. Owned by the caller; freed by tl_result_free(). */
#ifndef TL_RESULT_H
#define TL_RESULT_H

#include <stddef.h>

#include "constants.h"
#include "series.h"
#include "status.h"

typedef enum tl_value_kind {
    TL_VAL_NUMBER, /* value in SI, shown as value/scale in unit */
    TL_VAL_BOOL,   /* value 0 or 1, shown as yes/no */
    TL_VAL_TEXT    /* text: a static string */
} tl_value_kind;

/* One declared output of a problem (a static table in its file): the
 * summary items a run can set, by index into that table. */
typedef struct tl_output_def {
    const char *name;  /* JSON name, e.g. "period_s" */
    const char *label; /* human label */
    const char *unit;  /* shown unit ("" if none) */
    double scale;      /* SI value of one shown unit (0 is read as 1) */
    tl_value_kind kind;
} tl_output_def;

/* Initialisers of the output tables, one shape for every problem: a
 * number in unit (scale = SI value of one unit), and the usual units. */
#define TL_OUT(nm, lab, unit, scale) {nm, lab, unit, scale, TL_VAL_NUMBER}
#define TL_OUT_PURE(nm, lab) TL_OUT(nm, lab, "", 1.0)
#define TL_OUT_KM(nm, lab) TL_OUT(nm, lab, "km", 1e3)
#define TL_OUT_MS(nm, lab) TL_OUT(nm, lab, "m/s", 1.0)
#define TL_OUT_DEG(nm, lab) TL_OUT(nm, lab, "deg", TL_DEG2RAD)
#define TL_OUT_BOOL(nm, lab) {nm, lab, "", 1.0, TL_VAL_BOOL}
#define TL_OUT_TEXT(nm, lab) {nm, lab, "", 1.0, TL_VAL_TEXT}

/* A declared output and what the run made of it. */
typedef struct tl_summary_item {
    const char *name;
    const char *label;
    const char *unit;
    double scale;
    tl_value_kind kind;
    int set;           /* 0: not computed by this run (shown so, never as 0) */
    double value;      /* SI */
    const char *text;  /* TL_VAL_TEXT only */
} tl_summary_item;

#define TL_MAX_SERIES 8

/* The work of a run's integrations, counted by the engine (no clock: the
 * front end times the run). have = 0: the problem does not count. */
typedef struct tl_run_stats {
    int have;
    long steps;       /* integration steps */
    long rhs_evals;   /* right-hand-side evaluations */
    long event_evals; /* points where the event functions were evaluated */
    long model_evals; /* evaluations of the model (shared by the rhs, the
                         events and the sample at one point); 0: not counted */
} tl_run_stats;

typedef struct tl_result {
    tl_status status;
    char message[TL_MSG_MAX];
    const char *method; /* "accurate (Newton, CVODE)" or "book (...)" */
    size_t nsummary;
    tl_summary_item *summary; /* one per declared output, in their order */
    size_t nseries;
    tl_series *series[TL_MAX_SERIES]; /* series[0] is the main table */
    tl_series *history;               /* iteration history, or NULL */
    tl_msg_parts message_parts;       /* message as formats and arguments */
    /* An optimisation stopped by the user (a callback's nonzero answer):
     * status TL_OK, and the result is the best iterate, found at
     * iteration interrupted_at (of interrupted_after made). */
    int interrupted;
    long interrupted_at, interrupted_after;
    tl_run_stats stats; /* the integrations' work (entry, ascent) */
} tl_result;

void tl_result_init(tl_result *r);
void tl_result_free(tl_result *r);

/* Gives r one unset summary item per declared output (tl_problem_run
 * does it before the run). TL_ENOMEM if they cannot be allocated. */
tl_status tl_result_bind(tl_result *r, const tl_output_def *defs, size_t n);

/* Set output number idx (its index in the declared table). An index out
 * of the table, or a kind that does not match, is ignored here and
 * caught by the tests that run every problem (tl_result_unset_count). */
void tl_result_set(tl_result *r, size_t idx, double value_si);
void tl_result_set_bool(tl_result *r, size_t idx, int v);
void tl_result_set_text(tl_result *r, size_t idx, const char *text);

/* Whether output idx was set, and its SI value (NAN when it was not). */
int tl_result_is_set(const tl_result *r, size_t idx);
double tl_result_get(const tl_result *r, size_t idx);

/* Takes ownership of s. TL_ENOMEM (and frees s) if the table is full. */
tl_status tl_result_add_series(tl_result *r, tl_series *s);

/* Marks the run failed: sets status and message; returns code. */
tl_status tl_result_fail(tl_result *r, tl_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Sets the message of a run without changing its status (a note on a
 * successful run: "shooting did not converge: ..."), kept as its format
 * and arguments like a failure's, so it is said in the user's language. */
void tl_result_note(tl_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Fails r with the code and the whole message (text and parts) of err. */
tl_status tl_result_fail_error(tl_result *r, const tl_error *err);

/* The declared output called name (set or not), or NULL. */
const tl_summary_item *tl_result_find(const tl_result *r, const char *name);
/* The series called name: one of series[], or the iteration history. */
tl_series *tl_result_series(const tl_result *r, const char *name);

#endif
