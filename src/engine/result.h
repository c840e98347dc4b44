/* trajlab: the result of a run: summary values, series tables, iteration
 * history, status. Owned by the caller; freed by tl_result_free(). */
#ifndef TL_RESULT_H
#define TL_RESULT_H

#include <stddef.h>

#include "series.h"
#include "status.h"

typedef enum tl_value_kind {
    TL_VAL_NUMBER, /* value in SI, shown as value/scale in unit */
    TL_VAL_BOOL,   /* value 0 or 1, shown as yes/no */
    TL_VAL_TEXT    /* text: a static string */
} tl_value_kind;

typedef struct tl_summary_item {
    const char *name;  /* JSON name, e.g. "period_s" */
    const char *label; /* human label */
    const char *unit;  /* shown unit */
    double scale;      /* SI value of one shown unit */
    tl_value_kind kind;
    double value;      /* SI */
    const char *text;  /* TL_VAL_TEXT only */
} tl_summary_item;

#define TL_MAX_SUMMARY 64
#define TL_MAX_SERIES 8

typedef struct tl_result {
    tl_status status;
    char message[TL_MSG_MAX];
    const char *method; /* "accurate (Newton, CVODE)" or "book (...)" */
    size_t nsummary;
    tl_summary_item summary[TL_MAX_SUMMARY];
    size_t nseries;
    tl_series *series[TL_MAX_SERIES]; /* series[0] is the main table */
    tl_series *history;               /* iteration history, or NULL */
    tl_msg_parts message_parts;       /* message as formats and arguments */
} tl_result;

void tl_result_init(tl_result *r);
void tl_result_free(tl_result *r);

/* Adds a summary item; silently ignores overflow beyond TL_MAX_SUMMARY
 * (the tables are static and sized in tests). */
void tl_result_number(tl_result *r, const char *name, const char *label,
                      const char *unit, double scale, double value_si);
void tl_result_bool(tl_result *r, const char *name, const char *label, int v);
void tl_result_text(tl_result *r, const char *name, const char *label,
                    const char *text);

/* Takes ownership of s. TL_ENOMEM (and frees s) if the table is full. */
tl_status tl_result_add_series(tl_result *r, tl_series *s);

/* Marks the run failed: sets status and message; returns code. */
tl_status tl_result_fail(tl_result *r, tl_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Fails r with the code and the whole message (text and parts) of err. */
tl_status tl_result_fail_error(tl_result *r, const tl_error *err);

const tl_summary_item *tl_result_find(const tl_result *r, const char *name);
tl_series *tl_result_series(const tl_result *r, const char *name);

#endif
