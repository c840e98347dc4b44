/* entry_common: the parameters, the declared outputs and series and the
 * run of `entry` (LAB 5, 3-D) and `entry2d` (task 4.4, planar). The model
 * they fly, sections 4.3-4.4 of Savinov 2007, is models/entry_model.c.
 */
#include "problems/entry_common.h"

#include <math.h>

#include "constants.h"
#include "work.h"

/* ---- the parameters ---------------------------------------------------- */


/* The defaults are variant 1 of the lab with its fixed inputs: h_вх =
 * 120 km, h_k = 9 km (L3179), r_н = 3 m (L3185), dt = 1 s (L3212), a
 * table every 10 s (L3234). The columns are those of entry.csv. */
const tl_param_def tl_entry_params[TL_EP_COUNT] = {
    [TL_EP_SIGMA] = {"sigma_x", "ballistic parameter C_x S/(m g0) (4.1)", "σ_x", "m²/N", 1.0,
                     2e-4, 0, 0.01, TL_P_MIN_OPEN | TL_P_KEY, "sigma_x_m2_N",
                     "a vehicle without drag (sigma_x <= 0) never slows down"},
    [TL_EP_K] = {"K", "lift-to-drag ratio C_y/C_x", "K", "", 1.0, 0.2, 0, 3, TL_P_KEY, "K"},
    [TL_EP_ROLL] = {"roll", "roll angle (constant; > 0 banks right)", "γ", "deg", TL_DEG2RAD,
                    30, -180, 180, TL_P_KEY, "roll_deg"},
    [TL_EP_V0] = {"v0", "entry speed", "V_e", "m/s", 1.0, 7500, 100, 20000, TL_P_KEY,
                  "v_entry_m_s"},
    [TL_EP_TH0] = {"theta0", "entry flight-path angle (< 0: descent)", "θ_e", "deg",
                   TL_DEG2RAD, -2, -89, 0, TL_P_KEY, "theta_entry_deg",
                   "a positive angle means climbing out of the atmosphere"},
    [TL_EP_TABL] = {"t_abl", "destruction temperature of the heat shield", "T_abl", "K", 1.0,
                    1500, 0, 10000, TL_P_MIN_OPEN, "t_ablation_K"},
    [TL_EP_HABL] = {"h_abl", "effective heat of ablation", "H_m", "kJ/kg", 1e3, 700, 0, 1e6,
                    TL_P_MIN_OPEN, "h_ablation_kJ_kg"},
    [TL_EP_EPS] = {"eps", "surface emissivity", "ε", "", 1.0, 0.7, 0, 1, TL_P_MIN_OPEN,
                   "emissivity", "the emissivity of a real surface lies in (0, 1]"},
    [TL_EP_RHOM] = {"rho_m", "heat-shield density", "ρ_m", "kg/m³", 1.0, 1100, 0, 30000,
                    TL_P_MIN_OPEN, "rho_material_kg_m3"},
    [TL_EP_H0] = {"h0", "entry altitude (atmosphere boundary)", "h_e", "km", 1e3, 120, 0, 1000,
                  TL_P_MIN_OPEN, NULL},
    [TL_EP_HK] = {"hk", "end altitude (below h0)", "h_k", "km", 1e3, 9, 0, 1000, 0, NULL},
    [TL_EP_RN] = {"rn", "nose radius", "r_n", "m", 1.0, 3, 0, 100, TL_P_MIN_OPEN, NULL},
    [TL_EP_DT] = {"dt", "time step (RK4 step; step of the full series)", "Δt", "s", 1.0, 1,
                  0.01, 10, 0, NULL},
    [TL_EP_PRINT] = {"print", "print interval of the table (a multiple of dt)", "Δt_p", "s",
                     1.0, 10, 0.01, 3600, 0, NULL},
    [TL_EP_TMAX] = {"tmax", "longest flight time computed", "t_max", "s", 1.0, 3600, 0, 1e5,
                    TL_P_MIN_OPEN, NULL},
    [TL_EP_CMP] = {"compare", "also run the other integrator, show the differences", "", "",
                   1.0, 0, 0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
};

tl_status tl_entry_check(const double *si, tl_error *err)
{
    double ratio = si[TL_EP_PRINT] / si[TL_EP_DT];
    if (!(si[TL_EP_HK] < si[TL_EP_H0]))
        return tl_error_set(err, TL_EINVAL,
                            "hk = %.10g km is out of range: allowed 0 <= hk < h0 = %.10g km "
                            "(the end altitude must be below the entry altitude)",
                            si[TL_EP_HK] / 1e3, si[TL_EP_H0] / 1e3);
    if (fabs(ratio - floor(ratio + 0.5)) > 1e-9 * ratio)
        return tl_error_set(err, TL_EINVAL,
                            "print = %.10g s must be a whole multiple of dt = %.10g s",
                            si[TL_EP_PRINT], si[TL_EP_DT]);
    /* the full series has a row every dt up to tmax (issue 14: dt = print
     * = 0.01 s over tmax = 9999 s wrote 1e6 rows, 103 MB, in 10 s) */
    if (tl_work_points(si[TL_EP_TMAX], si[TL_EP_DT]) > TL_WORK_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "tmax = %g s with dt = %g s gives up to %.3g steps and rows of the "
                            "full series, more than %g: raise dt or lower tmax to at most %g s",
                            si[TL_EP_TMAX], si[TL_EP_DT],
                            tl_work_points(si[TL_EP_TMAX], si[TL_EP_DT]), TL_WORK_MAX_ROWS,
                            (TL_WORK_MAX_ROWS - 1.0) * si[TL_EP_DT]);
    return TL_OK;
}

void tl_entry_case_from_params(const double *si, const tl_run_opts *opts, int planar,
                               tl_entry_case *c)
{
    *c = (tl_entry_case){0};
    c->planar = planar;
    tl_entry_model_book(&c->model);
    c->veh = (tl_entry_vehicle){si[TL_EP_SIGMA], si[TL_EP_K], si[TL_EP_RN], si[TL_EP_EPS],
                                si[TL_EP_TABL], si[TL_EP_HABL], si[TL_EP_RHOM]};
    c->roll = si[TL_EP_ROLL];
    c->V0 = si[TL_EP_V0];
    c->theta0 = si[TL_EP_TH0];
    c->h0 = si[TL_EP_H0];
    c->hk = si[TL_EP_HK];
    c->tmax = si[TL_EP_TMAX];
    c->dt = si[TL_EP_DT];
    c->print_dt = si[TL_EP_PRINT];
    c->method = opts->method == TL_METHOD_BOOK ? TL_ODE_RK4 : TL_ODE_CVODE;
    /* Measured over the 20 variants (bench_integrator, issue 15): at rtol
     * 1e-9 CVODE is less accurate than the book's RK4 at dt = 1 s on some
     * of n_max, Q, δ, t1, t_f; from 1e-12 it is more accurate on every
     * reported quantity of every variant. */
    c->rtol = TL_ENTRY_LAB_RTOL;
    c->progress = opts->progress;
    c->progress_ctx = opts->progress_ctx;
}

/* ---- the result --------------------------------------------------------- */

static const char *method_text(const tl_entry_case *c)
{
    if (c->method == TL_ODE_RK4)
        return c->table ? "book: classical RK4, fixed step dt (the lab: 1 s); roll program "
                          "from a table"
                        : "book: classical RK4, fixed step dt (the lab: 1 s)";
    return c->table ? "accurate: CVODE (Adams, rtol 1e-12), events by root finding; roll "
                      "program from a table"
                    : "accurate: CVODE (Adams, rtol 1e-12), events by root finding";
}

/* ---- the declared outputs and series -------------------------------- */

#define OUT_DEF(id, name, label, unit, scale, kind) [id] = {name, label, unit, scale, kind},
#define OUT_DEF2(id, name, label, unit, scale, kind) \
    [id##_2D] = {name, label, unit, scale, kind},
#define OUT_NONE(...)

const tl_output_def tl_entry_outputs3[TL_EO_COUNT] = {
    TL_ENTRY_OUTPUTS(OUT_DEF, OUT_DEF)};
const tl_output_def tl_entry_outputs2[TL_EO_COUNT_2D] = {
    TL_ENTRY_OUTPUTS(OUT_DEF2, OUT_NONE)};

/* Index of output o (3-D numbering) in the planar table, plus one; 0 for
 * the outputs of the 3-D problem only. */
#define OUT_MAP2(id, ...) [id] = id##_2D + 1,
static const size_t planar_index[TL_EO_COUNT] = {TL_ENTRY_OUTPUTS(OUT_MAP2, OUT_NONE)};

const tl_series_def tl_entry_series3[TL_ES_COUNT] = {
    [TL_ES_PRINT] = {"print", "the table at every print interval", tl_entry_cols3,
                     TL_ENTRY_NCOLS3},
    [TL_ES_FULL] = {"full", "every step and every event", tl_entry_cols3, TL_ENTRY_NCOLS3},
    [TL_ES_OTHER] = {"other", "the other integrator's flight (compare)", tl_entry_cols3,
                     TL_ENTRY_NCOLS3},
};
const tl_series_def tl_entry_series2[TL_ES_COUNT] = {
    [TL_ES_PRINT] = {"print", "the table at every print interval", tl_entry_cols2,
                     TL_ENTRY_NCOLS2},
    [TL_ES_FULL] = {"full", "every step and every event", tl_entry_cols2, TL_ENTRY_NCOLS2},
    [TL_ES_OTHER] = {"other", "the other integrator's flight (compare)", tl_entry_cols2,
                     TL_ENTRY_NCOLS2},
};

/* Sets output o (3-D numbering) of the case's problem. */
static void put(const tl_entry_case *c, tl_result *r, size_t o, double v)
{
    if (!c->planar)
        tl_result_set(r, o, v);
    else if (planar_index[o] > 0)
        tl_result_set(r, planar_index[o] - 1, v);
}

static void put_bool(const tl_entry_case *c, tl_result *r, size_t o, int v)
{
    tl_result_set_bool(r, c->planar ? planar_index[o] - 1 : o, v);
}

static void put_text(const tl_entry_case *c, tl_result *r, size_t o, const char *v)
{
    tl_result_set_text(r, c->planar ? planar_index[o] - 1 : o, v);
}

static void summary_ablation(const tl_entry_case *c, const tl_entry_out *o, tl_result *r)
{
    put_bool(c, r, TL_EO_ABLATION, o->nabl > 0);
    if (o->nabl > 0) { /* t1, t2: not computed when the wall stays below T_р */
        put(c, r, TL_EO_T1, o->t1);
        put(c, r, TL_EO_T2, o->t2);
    }
    put(c, r, TL_EO_NABL, o->nabl);
    put(c, r, TL_EO_DELTA, o->delta);
}

static void summary_main(const tl_entry_case *c, const tl_entry_out *o, tl_result *r)
{
    put(c, r, TL_EO_N_MAX, o->n_max);
    put(c, r, TL_EO_T_N_MAX, o->t_n_max);
    put(c, r, TL_EO_NX_MAX, o->nx_max);
    put(c, r, TL_EO_Q_MAX, o->q_max);
    put(c, r, TL_EO_FK_MAX, o->fk_max);
    put(c, r, TL_EO_T_FK_MAX, o->t_fk_max);
    put(c, r, TL_EO_Q, o->Q);
    put(c, r, TL_EO_TEQ_MAX, o->Teq_max);
    put(c, r, TL_EO_TW_MAX, o->Tw_max);
    summary_ablation(c, o, r);
    put(c, r, TL_EO_T_F, o->t_end);
    put(c, r, TL_EO_V_F, o->V_end);
    put(c, r, TL_EO_THETA_F, o->theta_end);
    put(c, r, TL_EO_H_F, o->h_end);
    put(c, r, TL_EO_L, o->L);
    put(c, r, TL_EO_LC, o->Lc); /* the 3-D ones: ignored for the planar case */
    put(c, r, TL_EO_LAMBDA_F, o->lambda_end);
    put(c, r, TL_EO_PHI_F, o->phi_end);
    put(c, r, TL_EO_PSI_F, o->psi_end);
    put(c, r, TL_EO_STEPS, (double)o->nsteps);
}

static double pct(double a, double b)
{
    return b != 0.0 ? 100.0 * (a - b) / fabs(b) : (a == b ? 0.0 : NAN);
}

static void summary_compare(const tl_entry_case *c2, const tl_entry_out *a,
                            const tl_entry_out *b, tl_result *r)
{
    put_text(c2, r, TL_EO_CMP_METHOD, method_text(c2));
    put(c2, r, TL_EO_CMP_N_MAX, b->n_max);
    put(c2, r, TL_EO_CMP_Q, b->Q);
    put(c2, r, TL_EO_CMP_DELTA, b->delta);
    put(c2, r, TL_EO_CMP_T_F, b->t_end);
    put(c2, r, TL_EO_CMP_L, b->L);
    put(c2, r, TL_EO_DIFF_N_MAX, pct(a->n_max, b->n_max));
    put(c2, r, TL_EO_DIFF_Q, pct(a->Q, b->Q));
    put(c2, r, TL_EO_DIFF_T_F, a->t_end - b->t_end);
    put(c2, r, TL_EO_DIFF_L, a->L - b->L);
    put(c2, r, TL_EO_DIFF_V_F, a->V_end - b->V_end);
}

static tl_series *new_series(const tl_entry_case *c, size_t k, tl_result *res)
{
    return tl_result_new_series(res, c->planar ? &tl_entry_series2[k] : &tl_entry_series3[k]);
}

/* The flight's work into the run's stats (both flights with compare). */
static void add_stats(const tl_entry_out *o, tl_result *res)
{
    tl_run_stats *s = &res->stats;
    s->have = 1;
    s->steps += o->nsteps;
    s->rhs_evals += o->nrhs;
    s->event_evals += o->nevents;
    s->model_evals += o->nmodel;
}

static tl_status run_other(const tl_entry_case *c, const tl_entry_out *a, tl_result *res)
{
    tl_entry_case c2 = *c;
    tl_entry_out b;
    tl_error err;
    c2.method = c->method == TL_ODE_RK4 ? TL_ODE_CVODE : TL_ODE_RK4;
    c2.progress_from = 0.5; /* the first flight took [0, 0.5] */
    c2.progress_to = 1.0;
    tl_series *other = new_series(&c2, TL_ES_OTHER, res);
    if (!other)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_status st = tl_entry_simulate(&c2, NULL, other, &b, &err);
    if (st == TL_ECANCEL)
        return tl_result_fail_error(res, &err);
    if (st != TL_OK)
        return tl_result_fail(res, st, "the comparison run (%s) failed: %s",
                              method_text(&c2), err.msg);
    summary_compare(&c2, a, &b, res);
    add_stats(&b, res);
    return TL_OK;
}

tl_status tl_entry_run(const tl_entry_case *c, int compare, tl_result *res)
{
    tl_entry_out o;
    tl_error err;
    res->method = method_text(c);
    tl_entry_case c1 = *c;
    if (compare) /* two flights: the first one is half of the run */
        c1.progress_from = 0.0, c1.progress_to = 0.5;
    tl_series *print = new_series(c, TL_ES_PRINT, res);
    tl_series *full = print ? new_series(c, TL_ES_FULL, res) : NULL;
    if (!full)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_status st = tl_entry_simulate(&c1, print, full, &o, &err);
    /* a failed flight keeps what it computed up to the failure */
    summary_main(c, &o, res);
    add_stats(&o, res);
    put_bool(c, res, TL_EO_SKIP_OUT, o.skip_out);
    if (st != TL_OK) {
        err.code = st;
        return tl_result_fail_error(res, &err);
    }
    return compare ? run_other(c, &o, res) : TL_OK;
}
