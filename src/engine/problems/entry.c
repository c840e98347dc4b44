/* entry: LAB 5 «Расчет траектории движения КА скользящего типа»,
 * sections 4.1-4.4 of the book, 20 variants (share/variants/entry.csv).
 *
 * The 3-D equations of motion (4.24)-(4.25) with a constant roll gamma
 * (4.26), from h0 = 120 km to h_k = 9 km (an event), psi = lambda = phi = 0
 * at t = 0, nose radius 3 m (L3175-L3185); at every point g (1.54),
 * rho (1.64), q, the load factors (4.2), the heat flux (4.28), the heat
 * (4.29), the wall temperature (4.31)-(4.32) and the ablation (4.33)-(4.35)
 * (methodological notes L3210-L3239). The model is in entry_common.c.
 *
 * Sign convention (one for the whole program): theta < 0 is descent, as
 * in the variant table; section 4.2's theta > 0 is not used here.
 */
#include <stdlib.h>

#include "problem.h"
#include "problems/entry2d.h"
#include "problems/entry_common.h"

/* The roll program of a table (run --table: the optimal programs of
 * chapter 5, e.g. crossrange's) replaces the constant roll. */
static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    double *buf = NULL;
    tl_roll_table tab;
    tl_entry_case c;
    tl_entry_case_from_params(si, opts, 0, &c);
    if (opts->table) {
        if (tl_entry_roll_view(opts->table, &buf, &tab) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
        c.table = &tab;
    }
    tl_status st = tl_entry_run(&c, si[TL_EP_CMP] != 0.0, res);
    free(buf);
    return st;
}

static const tl_figure_def figures[] = {
    TL_ENTRY_FIG_LOAD,
    TL_ENTRY_FIG_HEAT,
    TL_ENTRY_FIG_HV,
    {.id = "ground",
     .title = "Ground projection: downrange L = λR, crossrange L_c = φR",
     .kind = TL_FIG_LINE,
     .xlabel = "downrange L",
     .ylabel = "crossrange L_c",
     .ncurves = 1,
     .curves = {{"full", "L", "Lc", "ground track", 0}},
     .nmarks = 1,
     .marks = {{NULL, "entry"}}},
    TL_ENTRY_FIG_ABLATION,
};

/* What the lab's report must contain: n_max, L, L_бок, the flight time,
 * the final speed, f_k, whether and when [t1, t2] the wall ablates, δ and
 * Q (PART 6, LAB 5); its series is already the print table (print = 10 s). */
static const char *const report_items[] = {
    "n_max", "t_n_max", "q_max", "fk_max", "t_fk_max", "Q",  "Tw_max", "ablation",
    "t1",    "t2",      "delta", "t_f",    "V_f",      "L",  "Lc",
};

const tl_problem tl_problem_entry = {
    .id = "entry",
    .chapter = 4,
    .section = "4.3",
    .kind = "lab",
    .title = "Gliding entry trajectory with heating and ablation",
    .title_ru = "Расчет траектории движения КА скользящего типа",
    .about = "3-D entry of a gliding capsule with a constant roll γ from h0 = 120 km to "
             "hk = 9 km: equations of motion (4.24)-(4.25) over a spherical non-rotating "
             "Earth, gravity (1.54), exponential atmosphere (1.64), load factors (4.2); at the "
             "stagnation point (nose radius 3 m) the heat flux (4.28), the heat Q (4.29), the "
             "wall temperature (4.31)-(4.32) and, once the wall reaches T_abl, the ablation "
             "(4.33)-(4.35). Downrange L = λR and crossrange φR (entry along the equator, "
             "ψ = λ = φ = 0). Sign convention: θ < 0 is descent (section 4.2 alone counts "
             "descent positive); a positive entry angle would climb out and is refused. "
             "γ > 0 banks to the right (south, φ < 0). A skip-out that leaves the atmosphere "
             "is reported as an infeasible run. Methods: CVODE (accurate) or the book's RK4 "
             "with Δt = 1 s; compare = 1 shows both. A roll program γ(t) from a CSV file (run "
             "--table FILE, columns t [s] and roll [deg]; the optimum of crossrange) "
             "replaces the constant γ.",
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
    .outputs = tl_entry_outputs3,
    .noutputs = TL_EO_COUNT,
    .series = tl_entry_series3,
    .nseries = TL_ES_COUNT,
    .report_items = report_items,
    .nreport_items = sizeof report_items / sizeof report_items[0],
};
