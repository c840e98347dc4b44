/* entry2d: task 4.4 (computer), the planar entry trajectory (4.27) with a
 * roll program gamma(t) (4.26): constant (the parameter roll), or a table
 * passed to tl_entry2d_run_table() (entry2d.h).
 *
 * Outputs of the task (L3164-L3169): V, theta, h, L, n, f_k against t and
 * n_max, f_k,max, Q and delta; the same heating model as the lab
 * (4.28)-(4.35). The planar model is the 3-D one restricted to the plane
 * of r_вх and V_вх (psi = phi = 0, the lateral equation dropped), so it
 * takes the lab's variant table too. The model is in entry_common.c.
 *
 * Sign convention: theta < 0 is descent.
 */
#include "problems/entry2d.h"

#include <stdlib.h>

#include "constants.h"
#include "problem.h"
#include "problems/entry_common.h"

/* The table input of the descriptor: the roll program γ(t) (entry's too). */
const tl_column tl_entry_table_cols[2] = {
    {"t", "time t", "s", 1.0},
    {"roll", "roll angle γ", "deg", TL_DEG2RAD},
};

/* The roll program of a table (columns t, roll; SI) as the model reads
 * it; *buf (freed by the caller) holds its nodes. */
tl_status tl_entry_roll_view(const tl_table *tb, double **buf, tl_roll_table *tab)
{
    *buf = malloc((tb->nrows ? 2 * tb->nrows : 1) * sizeof **buf);
    if (!*buf)
        return TL_ENOMEM;
    for (size_t k = 0; k < tb->nrows; k++) {
        (*buf)[k] = tb->data[k * tb->ncols];
        (*buf)[tb->nrows + k] = tb->data[k * tb->ncols + 1];
    }
    *tab = (tl_roll_table){tb->nrows, *buf, *buf + tb->nrows};
    return TL_OK;
}

tl_status tl_entry_table_check(const tl_table *tb, tl_error *err)
{
    double *buf;
    tl_roll_table tab;
    if (tl_entry_roll_view(tb, &buf, &tab) != TL_OK)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    tl_status st = tl_roll_table_check(&tab, err);
    free(buf);
    return st;
}

/* A roll program from the run's table, checked by tl_problem_run. */
static tl_status run_with_table(const double *si, const tl_run_opts *opts, tl_result *res)
{
    double *buf;
    tl_roll_table tab;
    if (tl_entry_roll_view(opts->table, &buf, &tab) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_entry_case c;
    tl_entry_case_from_params(si, opts, 1, &c);
    c.table = &tab;
    tl_status st = tl_entry_run(&c, si[TL_EP_CMP] != 0.0, res);
    free(buf);
    return st;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    if (opts->table)
        return run_with_table(si, opts, res);
    tl_entry_case c;
    tl_entry_case_from_params(si, opts, 1, &c);
    return tl_entry_run(&c, si[TL_EP_CMP] != 0.0, res);
}

tl_status tl_entry2d_run_table(const double *shown, const tl_roll_table *tab,
                               const tl_run_opts *opts, tl_result *res)
{
    double si[TL_EP_COUNT];
    tl_error err;
    tl_run_opts defaults = {0};
    if (!opts)
        opts = &defaults;
    if (tl_result_bind(res, tl_entry_outputs2, TL_EO_COUNT_2D) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    if (tl_params_to_si(tl_entry_params, TL_EP_COUNT, shown, si, &err) != TL_OK ||
        tl_entry_check(si, &err) != TL_OK || tl_roll_table_check(tab, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    res->status = TL_OK;
    tl_entry_case c;
    tl_entry_case_from_params(si, opts, 1, &c);
    c.table = tab;
    tl_status st = tl_entry_run(&c, si[TL_EP_CMP] != 0.0, res);
    if (st != TL_OK && res->status == TL_OK)
        tl_result_fail(res, st, "%s", tl_status_name(st));
    return res->status;
}

/* Task 4.4 gives no numbers: it flies "the given vehicle" with "the
 * given" program and entry point. Its preset is the vehicle, the roll and
 * the entry of the lab's variant 1 (L3188) with the lab's fixed inputs
 * (h_вх = 120 km, h_k = 9 km, r_н = 3 m, L3179-L3185). */
static const tl_preset presets[] = {
    {.id = "4.4",
     .title = "Planar entry trajectory with a roll program",
     .statement = "Program the planar equations of motion in the atmosphere (4.27) with a roll "
                  "program γ(t) and fly the capsule from the entry point at 120 km down to 9 km. "
                  "Tabulate V, θ, h, L, n and f_k against time, and find a figure of merit to "
                  "compare trajectories: the peak load factor n_max, the peak heat flux f_k,max, "
                  "the total heat Q at the stagnation point or the ablated thickness δ.",
     .values = "sigma_x=0.0002 K=0.2 roll=30 v0=7500 theta0=-2 t_abl=1500 h_abl=700 eps=0.7 "
               "rho_m=1100 h0=120 hk=9 rn=3",
     .method = NULL},
};

static const tl_figure_def figures[] = {
    TL_ENTRY_FIG_LOAD,
    TL_ENTRY_FIG_HEAT,
    TL_ENTRY_FIG_HV,
    {.id = "profile",
     .title = "Trajectory profile: altitude against downrange",
     .kind = TL_FIG_LINE,
     .xlabel = "downrange L",
     .ylabel = "altitude h",
     .ncurves = 1,
     .curves = {{"full", "L", "h", "h(L)", 0}},
     .nmarks = 1,
     .marks = {{NULL, "entry"}}},
    TL_ENTRY_FIG_ABLATION,
    {.id = "roll",
     .title = "Roll program γ(t) (4.26)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "roll γ",
     .ncurves = 1,
     .curves = {{"full", "t", "gamma", "γ", 0}},
     .nmarks = 0},
};

const tl_problem tl_problem_entry2d = {
    .id = "entry2d",
    .chapter = 4,
    .section = "4.4",
    .kind = "task",
    .title = "Planar entry with a roll program (task 4.4)",
    .title_ru = "Расчет плоской траектории движения КА (задача 4.4)",
    .about = "Planar entry (4.27) in the plane of the entry radius and velocity, with the "
             "roll program γ(t) (4.26): constant, or a table γ(t) from a CSV file "
             "(run --table FILE; the optimal programs of chapter 5). Gravity (1.54), "
             "exponential atmosphere (1.64), load factor (4.2); heat flux (4.28), total heat "
             "(4.29), wall temperature (4.31)-(4.32) and ablation (4.33)-(4.35) at the "
             "stagnation point. Outputs V, θ, h, L, n, f_k against t and n_max, f_k,max, Q, δ. "
             "Sign convention: θ < 0 is descent. Takes the variants of the entry lab; a "
             "skip-out is reported as an infeasible run. Methods: CVODE (accurate) or the "
             "book's RK4 with Δt = 1 s.",
    .params = tl_entry_params,
    .nparams = TL_EP_COUNT,
    .variant_file = "entry.csv",
    .check = tl_entry_check,
    .run = run,
    TL_METHODS_STANDARD,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .table_cols = tl_entry_table_cols,
    .ntable_cols = 2,
    .table_about = "roll program γ(t): columns t [s] and roll [deg], linear between the "
                   "nodes and held at both ends (replaces the parameter roll)",
    .table_check = tl_entry_table_check,
    .outputs = tl_entry_outputs2,
    .noutputs = TL_EO_COUNT_2D,
    .series = tl_entry_series2,
    .nseries = TL_ES_COUNT,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
