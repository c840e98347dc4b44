/* trajlab: the problem descriptor and the registry.
 *
 * One lab work or computer task of the book is one const tl_problem.
 * The UI and the CLI are generic over these descriptors.
 *
 * TO ADD A PROBLEM: write src/engine/problems/<id>.c defining
 * `const tl_problem tl_problem_<id>`, add its line to registry.c, its
 * variant CSV (if any) to share/variants/, and its tests.
 */
#ifndef TL_PROBLEM_H
#define TL_PROBLEM_H

#include <stddef.h>

#include "figure.h"
#include "param.h"
#include "result.h"
#include "status.h"

typedef enum tl_method {
    TL_METHOD_ACCURATE = 0, /* Newton, CVODE: the default */
    TL_METHOD_BOOK          /* the book's own method: fixed-point, RK4 */
} tl_method;

/* Progress report: fraction in [0, 1] (or < 0 if unknown), the iteration
 * number and the current value of the functional (NAN if none). Returns
 * nonzero to ask the run to stop (it then ends with TL_ECANCEL). */
typedef int (*tl_progress_fn)(void *ctx, double fraction, long iteration,
                              double functional);

/* A table input of a problem (e.g. a roll program γ(t)): rows of values
 * in SI, in the order of the problem's table_cols. Not owned. */
typedef struct tl_table {
    size_t nrows;
    size_t ncols;
    const double *data; /* row-major, nrows x ncols */
} tl_table;

typedef struct tl_run_opts {
    tl_method method;
    tl_progress_fn progress; /* may be NULL */
    void *progress_ctx;
    const tl_table *table;   /* the problem's table input, or NULL */
} tl_run_opts;

typedef struct tl_problem {
    const char *id;       /* "groundtrack" */
    int chapter;          /* 1..5 */
    const char *section;  /* "2.4" */
    const char *kind;     /* "lab" or "task" */
    const char *title;    /* English title */
    const char *title_ru; /* the book's Russian title */
    const char *about;    /* what it computes, with equation numbers */
    const tl_param_def *params;
    size_t nparams;
    const char *variant_file; /* "groundtrack.csv" under share/variants, or NULL */
    /* Cross-parameter feasibility beyond the ranges (may be NULL).
     * si[] holds the values in SI, in schema order. */
    tl_status (*check)(const double *si, tl_error *err);
    /* Pure computation: fills res (initialised by the caller). */
    tl_status (*run)(const double *si, const tl_run_opts *opts, tl_result *res);
    const tl_figure_def *figures;
    size_t nfigures;
    /* The columns of an optional table input (run --table FILE), or NULL
     * when the problem takes none; table_about says what it is. */
    const tl_column *table_cols;
    size_t ntable_cols;
    const char *table_about;
    /* The table's own rules beyond its columns (times increasing, values
     * in range), or NULL: checked before every run and by the front ends
     * as soon as a table is loaded, so a bad file is refused at once. */
    tl_status (*table_check)(const tl_table *t, tl_error *err);
} tl_problem;

/* The registry: all problems, in book order. */
const tl_problem *const *tl_registry(size_t *count);
const tl_problem *tl_problem_find(const char *id);

/* Validates shown values, converts to SI, runs the feasibility check and
 * the problem. On invalid input res->status is TL_EINVAL and no run is made. */
tl_status tl_problem_run(const tl_problem *p, const double *shown,
                         const tl_run_opts *opts, tl_result *res);

#endif
