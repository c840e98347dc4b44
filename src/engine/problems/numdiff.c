/* numdiff: numerical differentiation by Newton's forward-difference
 * formula, section 3.5 of the book (L2369-L2413), task 3.9 (L2423-L2430).
 *
 * The data: the book's slant ranges D(t) at t = 500, 505, ..., 520 s
 * (compiled in: five values the book prints), or a user table (run
 * --table FILE, columns t_s and d_km as the data pack's
 * task3_9_ranges.csv) of at least five equidistant times. On a window of
 * five nodes the derivative is the one of the degree-4 Newton polynomial
 * (3.51): at the left end q = 0 (3.55), the middle q = 2 (3.56) and the
 * right end q = 4 (derived: (1/h)[Δf + 7Δ²f/2 + 13Δ³f/3 + 25Δ⁴f/12]),
 * each also from the general (3.54); the engine is src/engine/
 * finite_diff.c. The difference table (3.52) is shown in Table 3.1's
 * layout, each row t_j, f_j, Δf_j .. Δ⁴f_j.
 *
 * Task 3.9's D(505 s) is printed 664.92 km. Its first differences 14.62,
 * 55.03, 35.66, 36.03 are irregular; with 684.92 they are a smooth 34.62,
 * 35.03, 35.66, 36.03 (inventory, task3_9_ranges.NOTE.txt): very likely
 * an OCR or printing slip. The run keeps the printed value by default;
 * the switch `likely` takes 684.92. The smoothness check (finite_diff.h)
 * finds such a value in every five-point window: an isolated error adds
 * a binomial pattern to the second differences, which are otherwise
 * nearly constant. Five points cannot tell an error from a genuine fourth-
 * degree term, so the check is a warning, not a correction: the suggested
 * value is shown, never used.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "finite_diff.h"
#include "problem.h"

#define KM 1e3
#define WIN 5           /* the window of m = 4 */
#define MAX_ROWS 100000 /* a user table: bounded work */
#define CURVE_POINTS 81
#define LIKELY_D505 684.92 /* km, the NOTE's reading of the printed 664.92 */

enum { P_LIKELY, P_START, NP };

static const tl_param_def params[NP] = {
    [P_LIKELY] = {"likely", "D(505 s) = 684.92 km, the likely value of the printed 664.92",
                  "", "", 1.0, 0, 0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
    [P_START] = {"start", "first row of the five-point window (0: the last five rows)", "i",
                 "", 1.0, 0, 0, MAX_ROWS, TL_P_INTEGER, NULL, "a row of the table",
                 TL_PK_WHOLE, NULL, 0},
};

/* Task 3.9 (L2425-L2426): t, s and the slant range D, km, as printed. */
static const double book_t[WIN] = {500, 505, 510, 515, 520};
static const double book_d[WIN] = {650.30, 664.92, 719.95, 755.61, 791.64};
#define BOOK_SUSPECT 1 /* the row of 664.92 */

static const tl_column table_cols[] = {
    {"t_s", "time t_j", "s", 1.0},
    {"d_km", "slant range D_j", "km", KM},
};

enum {
    O_N, O_H, O_T0, O_T4, O_DL, O_DM, O_DR, O_DR_PRINTED, O_DR_LIKELY, O_FLAG, O_FLAG_T,
    O_FLAG_F, O_FLAG_SUGGEST, O_FLAG_RATIO, O_DATA, NO
};
static const tl_output_def outputs[NO] = {
    [O_N] = TL_OUT("points", "number of points", "", 1.0),
    [O_H] = TL_OUT("h", "step h", "s", 1.0),
    [O_T0] = TL_OUT("t_left", "window: left end t_i", "s", 1.0),
    [O_T4] = TL_OUT("t_right", "window: right end t_i+4", "s", 1.0),
    [O_DL] = TL_OUT("d_left", "derivative at the left end, q = 0 (3.55)", "km/s", KM),
    [O_DM] = TL_OUT("d_mid", "derivative in the middle, q = 2 (3.56)", "km/s", KM),
    [O_DR] = TL_OUT("d_right", "derivative at the right end, q = 4", "km/s", KM),
    [O_DR_PRINTED] = TL_OUT("d_right_printed", "task 3.9: Ḋ(520 s) with the printed 664.92",
                         "km/s", KM),
    [O_DR_LIKELY] = TL_OUT("d_right_likely", "task 3.9: Ḋ(520 s) with the likely 684.92", "km/s",
                        KM),
    [O_FLAG] = {"flagged", "a value breaks the smoothness of the differences", "", 1.0,
                TL_VAL_BOOL},
    [O_FLAG_T] = TL_OUT("flag_t", "the suspect value: t", "s", 1.0),
    [O_FLAG_F] = TL_OUT("flag_f", "the suspect value: f", "km", KM),
    [O_FLAG_SUGGEST] = TL_OUT("flag_suggest", "the value the differences suggest", "km", KM),
    [O_FLAG_RATIO] = TL_OUT("flag_ratio", "roughness explained: r0/r_j", "", 1.0),
    [O_DATA] = {"data", "the data", "", 1.0, TL_VAL_TEXT},
};

static const tl_column diff_cols[] = {
    {"t", "t_j", "s", 1.0},          {"f", "f_j", "km", KM},
    {"d1", "Δf_j", "km", KM},        {"d2", "Δ²f_j", "km", KM},
    {"d3", "Δ³f_j", "km", KM},       {"d4", "Δ⁴f_j", "km", KM},
    {"flag", "breaks the smoothness (1)", "", 1.0},
    {"suggest", "the value the differences suggest", "km", KM},
};
enum { DC_T, DC_F, DC_D1, DC_D2, DC_D3, DC_D4, DC_FLAG, DC_SUGGEST, NDC };
static const tl_column deriv_cols[] = {
    {"q", "node q in the window", "", 1.0},
    {"t", "time t", "s", 1.0},
    {"f", "value f", "km", KM},
    {"d", "derivative by (3.54)", "km/s", KM},
    {"d_book", "by the closed form (3.55), (3.56), q = 4", "km/s", KM},
};
static const tl_column curve_cols[] = {
    {"t", "time t", "s", 1.0},
    {"N", "N_4(t), the data used", "km", KM},
    {"N_other", "N_4(t), the suspect value replaced", "km", KM},
};

enum { S_DIFF, S_DERIV, S_CURVE, NS };
static const tl_series_def series_defs[NS] = {
    [S_DIFF] = {"differences", "the difference table (Table 3.1's layout)", diff_cols, NDC},
    [S_DERIV] = {"derivatives", "the derivatives at q = 0, 2, 4 of the window", deriv_cols, 5},
    [S_CURVE] = {"curve", "the Newton polynomial N_4 over the window", curve_cols, 3},
};

/* ---- the data ------------------------------------------------------------ */

typedef struct data {
    size_t n;
    double *t, *f; /* SI; owned */
    int book;      /* the book's table */
} data;

static tl_status data_of(const double *si, const tl_run_opts *opts, data *d)
{
    const tl_table *tb = opts ? opts->table : NULL;
    d->book = tb == NULL;
    d->n = tb ? tb->nrows : WIN;
    d->t = malloc((d->n ? d->n : 1) * sizeof *d->t);
    d->f = malloc((d->n ? d->n : 1) * sizeof *d->f);
    if (!d->t || !d->f)
        return TL_ENOMEM;
    for (size_t i = 0; i < d->n; i++) {
        d->t[i] = tb ? tb->data[i * tb->ncols] : book_t[i];
        d->f[i] = tb ? tb->data[i * tb->ncols + 1] : book_d[i] * KM;
    }
    if (d->book && si[P_LIKELY])
        d->f[BOOK_SUSPECT] = LIKELY_D505 * KM;
    return TL_OK;
}

static void data_free(data *d)
{
    free(d->t);
    free(d->f);
}

/* At least five finite rows, equidistant with a step h > 0 (to 1e-9 of h). */
static tl_status check_table(const tl_table *tb, tl_error *err)
{
    if (tb->nrows < WIN || tb->nrows > MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "the table has %zu rows: allowed %d to %d (Newton's formula of "
                            "degree m = 4 needs five nodes)",
                            tb->nrows, WIN, MAX_ROWS);
    const double *x = tb->data;
    size_t nc = tb->ncols;
    double h = x[nc] - x[0];
    for (size_t i = 0; i < tb->nrows; i++) {
        if (!isfinite(x[i * nc]) || !isfinite(x[i * nc + 1]))
            return tl_error_set(err, TL_EINVAL, "row %zu: t = %g, D = %g: not finite", i + 1,
                                x[i * nc], x[i * nc + 1] / KM);
        if (i == 0)
            continue;
        double hi = x[i * nc] - x[(i - 1) * nc];
        if (!(hi > 0))
            return tl_error_set(err, TL_EINVAL,
                                "row %zu: t = %g s after t = %g s: the step h = %g s must be "
                                "positive (times strictly increasing)",
                                i + 1, x[i * nc], x[(i - 1) * nc], hi);
        if (fabs(hi - h) > 1e-9 * h)
            return tl_error_set(err, TL_EINVAL,
                                "row %zu: the step %g s differs from h = %g s: the nodes of "
                                "Newton's formula must be equidistant",
                                i + 1, hi, h);
    }
    return TL_OK;
}

/* ---- the computation ------------------------------------------------------ */
/* The second curve of the figure, N_4 with the suspect value replaced: by
 * the other reading of D(505 s) for the book's table, by the value the
 * differences suggest for a table given (the same curve when nothing in
 * the window is flagged). */

/* The smoothness check over the whole table (finite_diff.h): the flagged
 * row into *best ((size_t)-1: none), flag[] and suggest[] per row. */
static void smoothness(const data *d, double *flag, double *suggest, size_t *best,
                       double *ratio)
{
    tl_fd_outlier o;
    tl_fd_find_outlier(d->f, d->n, &o);
    for (size_t i = 0; i < d->n; i++)
        flag[i] = 0.0, suggest[i] = NAN;
    *best = (size_t)-1;
    *ratio = 0.0;
    if (!o.flagged)
        return;
    *best = o.b;
    *ratio = o.rb > 0 ? o.r0 / o.rb : INFINITY;
    flag[o.b] = 1.0;
    suggest[o.b] = d->f[o.b] - o.e;
}

static tl_status append(tl_series *s, const double *row, tl_result *res)
{
    if (tl_series_append(s, row) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

/* Table 3.1: row j holds t_j, f_j and Δ^k f_j as far as the table goes. */
static tl_status difference_table(const data *d, const double *flag, const double *suggest,
                                  tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_DIFF]);
    if (!s)
        return res->status;
    tl_status st = TL_OK;
    for (size_t j = 0; j < d->n && st == TL_OK; j++) {
        double top[WIN], row[NDC];
        int n = d->n - j < WIN ? (int)(d->n - j) : WIN;
        tl_fd_forward(d->f + j, n, top);
        row[DC_T] = d->t[j];
        for (int k = 0; k < WIN; k++)
            row[DC_F + k] = k < n ? top[k] : NAN;
        row[DC_FLAG] = flag[j];
        row[DC_SUGGEST] = suggest[j];
        st = append(s, row, res);
    }
    return st;
}

/* N_4 (3.51) at q from the top diagonal. */
static double newton_value(const double *top, double q)
{
    double s = 0.0, c = 1.0;
    for (int k = 0; k < WIN; k++) {
        s += top[k] * c;
        c *= (q - k) / (k + 1);
    }
    return s;
}

static tl_status window_series(const data *d, size_t w, double h, const double *other,
                               tl_result *res)
{
    tl_series *sd = tl_result_new_series(res, &series_defs[S_DERIV]);
    tl_series *sc = sd ? tl_result_new_series(res, &series_defs[S_CURVE]) : NULL;
    if (!sc)
        return res->status;
    double top[WIN], topo[WIN];
    tl_fd_forward(d->f + w, WIN, top);
    if (other)
        tl_fd_forward(other, WIN, topo);
    tl_status st = TL_OK;
    for (int q = 0; q <= 4 && st == TL_OK; q += 2) {
        double row[5] = {q, d->t[w + q], d->f[w + q], tl_fd_newton_dq(top, 4, q) / h,
                         tl_fd_deriv4(top, q, h)};
        st = append(sd, row, res);
    }
    for (long j = 0; j < CURVE_POINTS && st == TL_OK; j++) {
        double q = tl_interval_point(0.0, 4.0, j, CURVE_POINTS);
        double row[3] = {d->t[w] + q * h, newton_value(top, q),
                         other ? newton_value(topo, q) : NAN};
        st = append(sc, row, res);
    }
    return st;
}

/* Task 3.9's right-end derivative with both readings of D(505 s). */
static void book_readings(tl_result *res, double h)
{
    double f[WIN], top[WIN];
    for (int i = 0; i < WIN; i++)
        f[i] = book_d[i] * KM;
    tl_fd_forward(f, WIN, top);
    tl_result_set(res, O_DR_PRINTED, tl_fd_deriv4(top, 4, h));
    f[BOOK_SUSPECT] = LIKELY_D505 * KM;
    tl_fd_forward(f, WIN, top);
    tl_result_set(res, O_DR_LIKELY, tl_fd_deriv4(top, 4, h));
}

static tl_status compute(const double *si, const data *d, tl_result *res)
{
    size_t start = (size_t)si[P_START];
    if (start > 0 && start + WIN - 1 > d->n)
        return tl_result_fail(res, TL_EINVAL,
                              "start = %zu: the window of five rows would end at row %zu, "
                              "the table has %zu (allowed 1 to %zu, or 0 for the last five)",
                              start, start + WIN - 1, d->n, d->n - WIN + 1);
    size_t w = start ? start - 1 : d->n - WIN;
    double h = d->t[1] - d->t[0];
    double top[WIN];
    tl_fd_forward(d->f + w, WIN, top);
    tl_result_set(res, O_N, (double)d->n);
    tl_result_set(res, O_H, h);
    tl_result_set(res, O_T0, d->t[w]);
    tl_result_set(res, O_T4, d->t[w + 4]);
    tl_result_set(res, O_DL, tl_fd_deriv4(top, 0, h));
    tl_result_set(res, O_DM, tl_fd_deriv4(top, 2, h));
    tl_result_set(res, O_DR, tl_fd_deriv4(top, 4, h));
    double other[WIN];
    if (d->book) {
        book_readings(res, h);
        for (int i = 0; i < WIN; i++)
            other[i] = book_d[i] * KM;
        if (!si[P_LIKELY])
            other[BOOK_SUSPECT] = LIKELY_D505 * KM;
    }
    double *flag = malloc(2 * d->n * sizeof *flag);
    if (!flag)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    double *suggest = flag + d->n, ratio;
    size_t best;
    smoothness(d, flag, suggest, &best, &ratio);
    if (!d->book) /* the window with the suggested value, if the suspect is in it */
        for (int i = 0; i < WIN; i++)
            other[i] = w + i == best ? suggest[best] : d->f[w + i];
    tl_result_set_bool(res, O_FLAG, best != (size_t)-1);
    if (best != (size_t)-1) {
        tl_result_set(res, O_FLAG_T, d->t[best]);
        tl_result_set(res, O_FLAG_F, d->f[best]);
        tl_result_set(res, O_FLAG_SUGGEST, suggest[best]);
        tl_result_set(res, O_FLAG_RATIO, ratio);
    }
    tl_status st = difference_table(d, flag, suggest, res);
    free(flag);
    return st != TL_OK ? st : window_series(d, w, h, other, res);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    res->method = "Newton's forward differences (3.51)-(3.56)";
    if (opts && opts->table && si[P_LIKELY])
        return tl_result_fail(res, TL_EINVAL,
                              "likely = on: the likely value 684.92 km belongs to the book's "
                              "table of task 3.9; a table given is used as it is");
    data d;
    if (data_of(si, opts, &d) != TL_OK) {
        data_free(&d);
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    tl_result_set_text(res, O_DATA,
                       !d.book ? TL_N_("the table given (run --table)")
                       : si[P_LIKELY]
                           ? TL_N_("task 3.9 with D(505 s) = 684.92 km, the likely value")
                           : TL_N_("task 3.9 as printed: D(505 s) = 664.92 km"));
    tl_status st = compute(si, &d, res);
    data_free(&d);
    return st;
}

static const tl_figure_def figures[] = {
    {.id = "differences",
     .title = "Finite differences of the data (Table 3.1): a bad value shows as a jump",
     .kind = TL_FIG_LINE,
     .xlabel = "time t_j",
     .ylabel = "differences",
     .ncurves = 4,
     .curves = {{"differences", "t", "d1", "Δf_j", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"differences", "t", "d2", "Δ²f_j", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"differences", "t", "d3", "Δ³f_j", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"differences", "t", "d4", "Δ⁴f_j", 0, TL_CURVE_POINTS, NULL, NULL, NULL,
                 NULL, NULL, NULL}},
     .nmarks = 1,
     .marks = {{"flag_t", "suspect value", NULL, NULL, NULL, 0}}},
    {.id = "newton",
     .title = "The data and Newton's polynomial N_4(t) over the window",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "slant range D",
     .ncurves = 3,
     .curves = {{"curve", "t", "N", "N_4(t), the data used", 0, TL_CURVE_LINE, NULL, NULL, NULL,
                 NULL, NULL, NULL},
                {"curve", "t", "N_other", "N_4(t), the suspect value replaced", 0,
                 TL_CURVE_DASHED, NULL, NULL, NULL, NULL, NULL, NULL},
                {"differences", "t", "f", "data D_j", 0, TL_CURVE_POINTS, NULL, NULL, NULL,
                 NULL, NULL, NULL}},
     .nmarks = 1,
     .marks = {{"flag_t", "suspect value", "flag_f", NULL, NULL, 0}}},
};

static const tl_preset presets[] = {
    {"3.9", "The range rate from five slant ranges",
     "The slant ranges D are given at t = 500, 505, 510, 515, 520 s. Find the range rate Ḋ at "
     "t = 520 s by numerical differentiation with an interpolating polynomial of degree m = 4. "
     "D(505 s) is printed 664.92 km, which breaks the smoothness of the differences: 684.92 km "
     "is very likely meant (switch likely); the result with both readings is shown.",
     "likely=off start=0", NULL},
};

const tl_problem tl_problem_numdiff = {
    .id = "numdiff",
    .chapter = 3,
    .section = "3.5",
    .kind = "task",
    .title = "Numerical differentiation by Newton's formula (task 3.9)",
    .title_ru = "Численное дифференцирование по первой интерполяционной формуле Ньютона "
                "(задача 3.9)",
    .about = "Derivatives from Newton's forward-difference formula (3.51) of degree m = 4 on "
             "five equidistant nodes: the differences (3.52)-(3.53) in Table 3.1's layout, "
             "the derivative (3.54) at the left end q = 0 (3.55), the middle q = 2 (3.56) and "
             "the right end q = 4 (derived). A smoothness check of the differences flags a "
             "value that breaks them, with the value they suggest. Data: task 3.9's slant "
             "ranges (D(505 s) as printed, 664.92 km, or the likely 684.92 km), or a table of "
             "t_s and d_km (run --table), at least five equidistant rows.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = NULL,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .table_cols = table_cols,
    .ntable_cols = 2,
    .table_about = "measurements: columns t_s [s] (equidistant, increasing) and d_km [km], as "
                   "the data pack's task3_9_ranges.csv; replaces the book's table",
    .table_check = check_table,
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
