/* trajlab: the problem descriptor and the registry.
 *
 * One lab work or computer task of the book is one const tl_problem.
 * The UI and the CLI are generic over these descriptors.
 *
 * TO ADD A PROBLEM: see "To add a problem" in doc/design.md: the
 * problem file src/engine/problems/<id>.c defining
 * `const tl_problem tl_problem_<id>`, its test, its variant CSV (if any)
 * and one line in src/engine/problems/list.h.
 */
#ifndef TL_PROBLEM_H
#define TL_PROBLEM_H

#include <stddef.h>

#include "figure.h"
#include "param.h"
#include "progress.h"
#include "result.h"
#include "status.h"

/* A method of a problem: an index into its methods[] (0 is the default).
 * Problems with the usual pair declare tl_methods_standard, where
 * TL_METHOD_ACCURATE and TL_METHOD_BOOK name the two. */
typedef size_t tl_method;
enum { TL_METHOD_ACCURATE = 0, TL_METHOD_BOOK = 1 };

typedef struct tl_method_def {
    const char *id;    /* --method ID, JSON and the session: "accurate" */
    const char *label; /* shown: "accurate (Newton, CVODE)" */
} tl_method_def;

/* accurate (Newton, CVODE), book (the book's fixed-point iteration, RK4) */
extern const tl_method_def tl_methods_standard[2];
#define TL_METHODS_STANDARD .methods = tl_methods_standard, .nmethods = 2

/* A series a problem's runs may produce (its name and column table);
 * runs create it with tl_result_new_series() from this declaration. */
typedef struct tl_series_def {
    const char *name;  /* "track"; the file-name part <id>-v<N>-<name>.csv */
    const char *label; /* what it holds: "sub-satellite points" */
    const tl_column *cols;
    size_t ncols;
} tl_series_def;

/* One computer task of the book served by a problem, as a preset of its
 * parameters: `trajlab run ID --task 1.2`. */
typedef struct tl_preset {
    const char *id;        /* the book's task number: "1.2" */
    const char *title;     /* one line: "Velocity in the launch frame" */
    const char *statement; /* the task in a few lines, in our own words */
    const char *values;    /* assignments over the defaults, shown units,
                              separated by spaces: "vx=100 gmodel=flat" */
    const char *method;    /* the method the task asks for (an id), or NULL */
} tl_preset;

/* A table input of a problem (e.g. a roll program γ(t)): rows of values
 * in SI, in the order of the problem's table_cols. Not owned. */
typedef struct tl_table {
    size_t nrows;
    size_t ncols;
    const double *data; /* row-major, nrows x ncols */
} tl_table;

typedef struct tl_run_opts {
    tl_method method;        /* index into the problem's methods[] */
    tl_progress_fn progress; /* may be NULL */
    void *progress_ctx;
    const tl_table *table;   /* the problem's table input, or NULL */
    /* Chapter 5's methods: every iterate goes to iterate (with
     * progress_ctx; may be NULL), timed by clock (may be NULL). A nonzero
     * answer of either callback stops the method, which then keeps its
     * best iterate and finishes the run with it (res->interrupted). */
    tl_iter_fn iterate;
    tl_clock_fn clock;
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
    /* Appended for the widened contract: */
    const tl_output_def *outputs; /* the summary items a run may set */
    size_t noutputs;
    const tl_series_def *series;  /* the series a run may produce */
    size_t nseries;
    const tl_method_def *methods; /* methods[0] is the default; NULL or
                                     none: one method, "default" */
    size_t nmethods;
    const tl_preset *presets;     /* the book's computer tasks it serves */
    size_t npresets;
    /* Issue 13: the summary items a lab report must contain (the lab's
     * methodological notes; names of declared outputs), in the report's
     * order; NULL: every output the run sets. The report, the answer key
     * and `check` all read this one list. */
    const char *const *report_items;
    size_t nreport_items;
    /* The print interval of the report's time-history table, s (the lab's:
     * 10-15 s where the book says so); 0: the problem's own print series. */
    double report_print;
} tl_problem;

/* The registry: all problems, in book order (src/engine/problems/list.h). */
const tl_problem *const *tl_registry(size_t *count);
const tl_problem *tl_problem_find(const char *id);

/* Validates shown values, converts to SI, runs the feasibility check and
 * the problem. res gets one unset summary item per declared output first.
 * On invalid input res->status is TL_EINVAL and no run is made; a run that
 * produces a series it did not declare fails. */
tl_status tl_problem_run(const tl_problem *p, const double *shown,
                         const tl_run_opts *opts, tl_result *res);

/* Checks the descriptor without running it: names unique, every figure's
 * curves, columns, marks, thresholds and conic values against the
 * declared series and outputs, every interval followed by its end, every
 * choice with options, presets naming parameters and methods that exist.
 * The first fault found goes into err. */
tl_status tl_problem_validate(const tl_problem *p, tl_error *err);

/* The problem's methods (a one-entry default list when it declares none). */
const tl_method_def *tl_problem_methods(const tl_problem *p, size_t *count);
/* Index of the method called id, or -1. */
int tl_problem_method_find(const tl_problem *p, const char *id);
/* Steps through a preset's values: copies the next space-separated
 * assignment after *s into one (NUL-terminated) and moves *s past it.
 * Returns 1 for an assignment, 0 at the end, -1 when one does not fit. */
int tl_preset_next(const char **s, char *one, size_t len);

/* The report items of p (report_items, or NULL with *count 0 when the
 * problem declares none: then every output the run sets). */
const char *const *tl_problem_report_items(const tl_problem *p, size_t *count);

/* The preset of task id ("1.2"), or NULL. */
const tl_preset *tl_problem_preset(const tl_problem *p, const char *id);

/* Creates the declared series def (an entry of the problem's series[])
 * and adds it to res; NULL (with res failed, TL_ENOMEM) when that cannot
 * be done. */
tl_series *tl_result_new_series(tl_result *res, const tl_series_def *def);
/* The same for the iteration history (res->history, replacing any): the
 * declared series def, usually with the columns tl_iterlog_cols, so that a
 * figure can plot it and the exports write it as ID-history.csv. */
tl_series *tl_result_new_history(tl_result *res, const tl_series_def *def);

#endif
