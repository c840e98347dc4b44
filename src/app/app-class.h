/* trajlab: the instructor's tools, shared by the CLI (assign, key, check)
 * and the interface's "check my answers" form: a class list and its
 * assignment of variants, the quantities a report must contain, their
 * tolerances, and the checking of a student's answers. */
#ifndef TL_APP_CLASS_H
#define TL_APP_CLASS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "app/app.h"
#include "engine/problem.h"

/* ---- the class list and the assignment --------------------------------- */

typedef struct tl_class_list {
    size_t count;
    char **names; /* UTF-8, trimmed, none empty */
} tl_class_list;

/* One name a line (UTF-8; a BOM, CR LF line ends, blank lines and the
 * spaces around a name are accepted). Refuses an empty list and text
 * that is not UTF-8 (naming the line). `what` names the text in messages
 * (the file's path). */
tl_status tl_class_list_parse(const char *text, size_t len, const char *what,
                              tl_class_list *out, tl_error *err);
/* The same from a file; a missing or unreadable file is refused with the
 * path and the reason. */
tl_status tl_class_list_read(const char *path, tl_class_list *out, tl_error *err);
void tl_class_list_free(tl_class_list *l);

/* The variant (1..nvariants) of each of n students, in list order: the
 * students are taken in rounds of nvariants, each round a permutation of
 * all the variants (a Fisher-Yates shuffle by trajlab's own SplitMix64,
 * seeded by seed and the round), so every variant is used before any is
 * used again, and the counts differ by at most one. The same n, nvariants
 * and seed give the same mapping on every platform; adding a student at
 * the end changes no one else's variant. */
tl_status tl_class_assign(size_t n, size_t nvariants, uint64_t seed, size_t *variant,
                          tl_error *err);

/* "student,variant" and one line per student (a name with a comma or a
 * quote is quoted). Returns 0, or -1 when the stream failed. */
int tl_class_assign_csv(FILE *f, const tl_class_list *l, const size_t *variant);

/* ---- the quantities of a report and their tolerances -------------------- */

#define TL_CLASS_MAX 128

/* The quantities that check compares: the problem's report items
 * (tl_problem_report_items) that are numbers or yes/no, or, when it
 * declares none, every declared output that is; indices into p->outputs
 * (the same as into a result's summary). Returns how many (at most max). */
size_t tl_class_items(const tl_problem *p, size_t *idx, size_t max);

/* The index of output name among tl_class_items, or -1. */
int tl_class_item_find(const tl_problem *p, const char *name);

/* "n_max, Q, delta": the names of tl_class_items, for messages. */
void tl_class_item_names(const tl_problem *p, char *buf, size_t len);

/* An answer is right when |given - reference| <= max(rel * |reference|,
 * abs), in the shown unit; rel = abs = 0: it must be equal (a yes/no). */
typedef struct tl_tolerance {
    double rel; /* a fraction: 0.01 is 1 % */
    double abs; /* in the output's shown unit */
} tl_tolerance;

/* The tolerance of output out of p, from the one rule table in
 * app-class.c (a rule per problem and output first, then per unit, then
 * the default). */
tl_tolerance tl_class_tolerance(const tl_problem *p, size_t out);

/* "±1 %", "±5 km", "±max(0.1 %, 5 km)" (the larger of the two), or
 * "exact match", with the unit
 * translated. Returns buf. */
const char *tl_class_tolerance_text(const tl_tolerance *t, const char *unit, char *buf,
                                    size_t len);

/* ---- checking ------------------------------------------------------------- */

typedef struct tl_class_answer {
    size_t out;       /* index into p->outputs and the result's summary */
    int none;         /* answered "-": the quantity does not occur */
    double value;     /* the answer, shown unit (yes/no as 1/0) */
    tl_tolerance tol;
    int judged;       /* tl_class_judge has run */
    int right;
    int ref_set;      /* the reference was computed */
    double ref;       /* the reference, shown unit */
} tl_class_answer;

/* Reads "NAME=VALUE". NAME must be one of tl_class_items (else TL_EINVAL
 * naming the known ones); VALUE a number in the shown unit (a decimal
 * comma is read as a point), yes/no (да/нет, 1/0) for a yes/no, or "-"
 * for a quantity that does not occur in the variant (no ablation). */
tl_status tl_class_parse_answer(const tl_problem *p, const char *assignment,
                                tl_class_answer *a, tl_error *err);
/* Reads VALUE alone for output out (the form's field). */
tl_status tl_class_parse_value(const tl_problem *p, size_t out, const char *text,
                               tl_class_answer *a, tl_error *err);

/* Compares a with the reference result res (a run of the same problem):
 * fills ref, ref_set, tol, right. A "-" is right when the reference was
 * not computed; a number is wrong then. */
void tl_class_judge(const tl_problem *p, const tl_result *res, tl_class_answer *a);

/* The reference value of output out in res as text ("%.6g", yes/no
 * translated, "-" when not computed). Returns buf. */
const char *tl_class_value_text(const tl_result *res, size_t out, char *buf, size_t len);

/* ---- the answer key --------------------------------------------------------- */

/* The columns of the key over the results of all its rows: the report
 * items when the problem declares them, else every output that at least
 * one row's run set (in the declared order). Returns how many. */
size_t tl_class_key_items(const tl_problem *p, const tl_result *const *res, size_t nrows,
                          size_t *idx, size_t max);

/* Writes dir/<base>.csv (row_head, then "name [unit]" per item; values in
 * the shown unit, "%.10g" as run --json gives them, empty when not
 * computed) and dir/<base>.md (a table in the user's language, with the
 * items' labels and tolerances below it), both or neither
 * (tl_app_write_set); adds their paths to out. A row whose run failed has its message in the Markdown
 * and empty cells. */
tl_status tl_class_key_write(const tl_problem *p, const char *row_head,
                             const char *const *row_labels, const tl_result *const *res,
                             size_t nrows, const char *title, const char *dir,
                             const char *base, tl_export_list *out, tl_error *err);
/* The same with the CSV in the style csv_ru (1: ';' and decimal commas,
 * as --csv ru asks; 0: the portable CSV above). */
tl_status tl_class_key_write_as(const tl_problem *p, const char *row_head,
                                const char *const *row_labels, const tl_result *const *res,
                                size_t nrows, const char *title, const char *dir,
                                const char *base, int csv_ru, tl_export_list *out,
                                tl_error *err);

#endif
