/* entry_common: what the chapter-4 entry problems share (private to
 * src/engine/problems/ and the tests): the parameter schema, the declared
 * outputs and series, the run and the figures of `entry` (3-D) and
 * `entry2d` (planar). The capsule itself (equations of motion, heating,
 * ablation, the integration) is models/entry_model.h.
 *
 * All values SI: m, s, rad, kg, K, J.
 */
#ifndef TL_ENTRY_COMMON_H
#define TL_ENTRY_COMMON_H

#include <stddef.h>

#include "models/entry_model.h"
#include "problem.h"
#include "problems/entry2d.h"

/* The parameter schema shared by entry and entry2d (the columns of
 * share/variants/entry.csv first), in shown units. */
enum {
    TL_EP_SIGMA, TL_EP_K, TL_EP_ROLL, TL_EP_V0, TL_EP_TH0, TL_EP_TABL, TL_EP_HABL,
    TL_EP_EPS, TL_EP_RHOM, TL_EP_H0, TL_EP_HK, TL_EP_RN, TL_EP_DT, TL_EP_PRINT,
    TL_EP_TMAX, TL_EP_CMP, TL_EP_COUNT
};
extern const tl_param_def tl_entry_params[TL_EP_COUNT];

/* Cross-parameter feasibility: hk < h0, print a multiple of dt, at most
 * 1e6 steps. si[] in SI, schema order. */
tl_status tl_entry_check(const double *si, tl_error *err);

/* CVODE's relative tolerance for the labs entry and entry2d. */
#define TL_ENTRY_LAB_RTOL 1e-12

/* The case of a run from SI parameters (constant roll; no table). */
void tl_entry_case_from_params(const double *si, const tl_run_opts *opts, int planar,
                               tl_entry_case *c);


/* The declared outputs: X(id, name, label, unit, scale, kind) in the
 * summary's order; X3 marks those of the 3-D problem only. */
#define TL_ENTRY_OUTPUTS(X, X3)                                                              \
    X(TL_EO_N_MAX, "n_max", "maximum load factor n_max (4.2)", "", 1.0, TL_VAL_NUMBER)       \
    X(TL_EO_T_N_MAX, "t_n_max", "time of n_max", "s", 1.0, TL_VAL_NUMBER)                    \
    X(TL_EO_NX_MAX, "nx_max", "maximum longitudinal load factor n_x", "", 1.0, TL_VAL_NUMBER) \
    X(TL_EO_Q_MAX, "q_max", "maximum dynamic pressure q", "kPa", 1e3, TL_VAL_NUMBER)         \
    X(TL_EO_FK_MAX, "fk_max", "maximum heat flux f_k,max (4.28)", "kW/m²", 1e3, TL_VAL_NUMBER) \
    X(TL_EO_T_FK_MAX, "t_fk_max", "time of f_k,max", "s", 1.0, TL_VAL_NUMBER)                \
    X(TL_EO_Q, "Q", "total heat Q (4.29)", "MJ/m²", 1e6, TL_VAL_NUMBER)                      \
    X(TL_EO_TEQ_MAX, "Teq_max", "highest equilibrium temperature (4.31)", "K", 1.0,          \
      TL_VAL_NUMBER)                                                                         \
    X(TL_EO_TW_MAX, "Tw_max", "highest wall temperature T_w (4.32)", "K", 1.0, TL_VAL_NUMBER) \
    X(TL_EO_ABLATION, "ablation", "the wall reaches T_abl: ablation (4.32)", "", 1.0,          \
      TL_VAL_BOOL)                                                                           \
    X(TL_EO_T1, "t1", "ablation starts t1", "s", 1.0, TL_VAL_NUMBER)                         \
    X(TL_EO_T2, "t2", "ablation ends t2", "s", 1.0, TL_VAL_NUMBER)                           \
    X(TL_EO_NABL, "n_ablation", "number of ablation intervals", "", 1.0, TL_VAL_NUMBER)      \
    X(TL_EO_DELTA, "delta", "ablated thickness δ (4.35)", "mm", 1e-3, TL_VAL_NUMBER)         \
    X(TL_EO_T_F, "t_f", "flight time to h_k", "s", 1.0, TL_VAL_NUMBER)                       \
    X(TL_EO_V_F, "V_f", "final speed", "m/s", 1.0, TL_VAL_NUMBER)                            \
    X(TL_EO_THETA_F, "theta_f", "final flight-path angle θ", "deg", TL_DEG2RAD, TL_VAL_NUMBER) \
    X(TL_EO_H_F, "h_f", "final altitude", "km", 1e3, TL_VAL_NUMBER)                            \
    X(TL_EO_L, "L", "downrange L = λR", "km", 1e3, TL_VAL_NUMBER)                            \
    X3(TL_EO_LC, "Lc", "crossrange L_c = φR (north +)", "km", 1e3, TL_VAL_NUMBER)          \
    X3(TL_EO_LAMBDA_F, "lambda_f", "final longitude λ", "deg", TL_DEG2RAD, TL_VAL_NUMBER)    \
    X3(TL_EO_PHI_F, "phi_f", "final latitude φ", "deg", TL_DEG2RAD, TL_VAL_NUMBER)           \
    X3(TL_EO_PSI_F, "psi_f", "final heading ψ", "deg", TL_DEG2RAD, TL_VAL_NUMBER)            \
    X(TL_EO_STEPS, "steps", "integration steps", "", 1.0, TL_VAL_NUMBER)                     \
    X(TL_EO_SKIP_OUT, "skip_out", "skip-out: left the atmosphere again", "", 1.0, TL_VAL_BOOL) \
    X(TL_EO_CMP_METHOD, "cmp_method", "compared with", "", 1.0, TL_VAL_TEXT)                 \
    X(TL_EO_CMP_N_MAX, "cmp_n_max", "n_max, other method", "", 1.0, TL_VAL_NUMBER)          \
    X(TL_EO_CMP_Q, "cmp_Q", "Q, other method", "MJ/m²", 1e6, TL_VAL_NUMBER)                 \
    X(TL_EO_CMP_DELTA, "cmp_delta", "δ, other method", "mm", 1e-3, TL_VAL_NUMBER)           \
    X(TL_EO_CMP_T_F, "cmp_t_f", "flight time, other method", "s", 1.0, TL_VAL_NUMBER)       \
    X(TL_EO_CMP_L, "cmp_L", "downrange, other method", "km", 1e3, TL_VAL_NUMBER)            \
    X(TL_EO_DIFF_N_MAX, "diff_n_max", "n_max difference (this - other)", "%", 1.0,          \
      TL_VAL_NUMBER)                                                                         \
    X(TL_EO_DIFF_Q, "diff_Q", "Q difference (this - other)", "%", 1.0, TL_VAL_NUMBER)       \
    X(TL_EO_DIFF_T_F, "diff_t_f", "flight-time difference (this - other)", "s", 1.0,        \
      TL_VAL_NUMBER)                                                                         \
    X(TL_EO_DIFF_L, "diff_L", "downrange difference (this - other)", "km", 1e3,             \
      TL_VAL_NUMBER)                                                                         \
    X(TL_EO_DIFF_V_F, "diff_V_f", "final-speed difference (this - other)", "m/s", 1.0,      \
      TL_VAL_NUMBER)

#define TL_EO_ENUM(id, ...) id,
enum { TL_ENTRY_OUTPUTS(TL_EO_ENUM, TL_EO_ENUM) TL_EO_COUNT };
#define TL_EO_ENUM2(id, ...) id##_2D,
#define TL_EO_NONE(...)
/* the planar problem's indices: the same names with _2D */
enum { TL_ENTRY_OUTPUTS(TL_EO_ENUM2, TL_EO_NONE) TL_EO_COUNT_2D };

/* The outputs of entry (3-D: all) and of entry2d (planar: without X3). */
extern const tl_output_def tl_entry_outputs3[TL_EO_COUNT];
extern const tl_output_def tl_entry_outputs2[TL_EO_COUNT_2D];

/* The series of a run: "print" (every print interval and the end), "full"
 * (every dt and every event) and, with compare on, "other" (the other
 * integrator's full series): 3-D and planar columns. */
enum { TL_ES_PRINT, TL_ES_FULL, TL_ES_OTHER, TL_ES_COUNT };
extern const tl_series_def tl_entry_series3[TL_ES_COUNT];
extern const tl_series_def tl_entry_series2[TL_ES_COUNT];

/* The whole run of a problem: series "print" (series[0]) and "full",
 * the summary, the method text; with compare on also the other method's
 * full series "other" and its results with the differences. */
tl_status tl_entry_run(const tl_entry_case *c, int compare, tl_result *res);

/* The figures that entry and entry2d share (one definition for both). */
#define TL_ENTRY_FIG_LOAD \
    {.id = "load", \
     .title = "Load factor n(t) (4.2)", \
     .kind = TL_FIG_LINE, \
     .xlabel = "time t", \
     .ylabel = "load factor n", \
     .ncurves = 1, \
     .curves = {{"full", "t", "n", "n", 0}}, \
     .nmarks = 1, \
     .marks = {{"t_n_max", "n_max"}}}

#define TL_ENTRY_FIG_HEAT \
    {.id = "heat", \
     .title = "Heat flux f_k(t) (4.28) and wall temperature T_w (4.31)-(4.32)", \
     .kind = TL_FIG_LINE, \
     .xlabel = "time t", \
     .ylabel = "heat flux f_k", \
     .y2label = "wall temperature T_w", \
     .ncurves = 2, \
     .curves = {{"full", "t", "fk", "f_k", 0}, {"full", "t", "Tw", "T_w", 1}}, \
     .nmarks = 2, \
     .marks = {{"t1", "ablation starts"}, {"t2", "ablation ends"}}}

#define TL_ENTRY_FIG_HV \
    {.id = "hv", \
     .title = "Altitude h(t) and speed V(t)", \
     .kind = TL_FIG_LINE, \
     .xlabel = "time t", \
     .ylabel = "altitude h", \
     .y2label = "speed V", \
     .ncurves = 2, \
     .curves = {{"full", "t", "h", "h", 0}, {"full", "t", "V", "V", 1}}, \
     .nmarks = 0}

#define TL_ENTRY_FIG_ABLATION \
    {.id = "ablation", \
     .title = "Ablated thickness δ(t) (4.35)", \
     .kind = TL_FIG_LINE, \
     .xlabel = "time t", \
     .ylabel = "ablated thickness δ", \
     .ncurves = 1, \
     .curves = {{"full", "t", "delta", "δ", 0}}, \
     .nmarks = 2, \
     .marks = {{"t1", "ablation starts"}, {"t2", "ablation ends"}}}

#endif
