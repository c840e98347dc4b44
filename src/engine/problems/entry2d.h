/* entry2d: the planar entry of task 4.4 with a roll program gamma(t) given
 * as a table (the optimal programs of chapter 5 are fed here).
 *
 * The framework's run() takes scalar parameters only, so the table path
 * is this engine function; the CLI reads the CSV (I/O stays outside the
 * engine) and passes the table in SI units.
 */
#ifndef TL_ENTRY2D_H
#define TL_ENTRY2D_H

#include <stddef.h>

#include "problem.h"

/* A roll program gamma(t): n nodes, times t[] in s strictly increasing,
 * roll angles gamma[] in rad, |gamma| <= 2 pi. Between nodes the roll is
 * interpolated linearly; before the first node and after the last it is
 * held at the first and the last value. Not owned by the engine. */
typedef struct tl_roll_table {
    size_t n;
    const double *t;
    const double *gamma;
} tl_roll_table;

#define TL_ROLL_TABLE_MAX 100000

/* Checks a table: 1 <= n <= TL_ROLL_TABLE_MAX, finite values, strictly
 * increasing times, |gamma| <= 2 pi. TL_EINVAL names the node and value. */
tl_status tl_roll_table_check(const tl_roll_table *tab, tl_error *err);

/* gamma(t) of a valid table (linear interpolation, held at the ends). */
double tl_roll_table_at(const tl_roll_table *tab, double t);

/* Runs entry2d with the roll program tab instead of the constant roll
 * parameter, exactly as tl_problem_run() does for the constant program:
 * shown[] are the entry2d parameters in shown units (schema order of
 * tl_problem_entry2d); they are validated, converted to SI and checked,
 * then the table is checked. On invalid input res->status is TL_EINVAL
 * and no run is made. The result has the same series, summary and figures
 * as run(), with the method text naming the table. */
tl_status tl_entry2d_run_table(const double *shown, const tl_roll_table *tab,
                               const tl_run_opts *opts, tl_result *res);

#endif
