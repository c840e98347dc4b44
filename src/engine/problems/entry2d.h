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

#include "models/entry_model.h"
#include "problem.h"

/* The roll program tl_roll_table and its checks: models/entry_model.h. */

/* The table input of entry2d and entry: columns t [s], roll [deg]. */
extern const tl_column tl_entry_table_cols[2];

/* The roll program of a table in those columns (SI) as the model reads
 * it; *buf (freed by the caller) holds its nodes. TL_ENOMEM. */
tl_status tl_entry_roll_view(const tl_table *tb, double **buf, tl_roll_table *tab);

/* The table's own rules (tl_roll_table_check): the descriptor's
 * table_check of entry2d and entry. */
tl_status tl_entry_table_check(const tl_table *tb, tl_error *err);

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
