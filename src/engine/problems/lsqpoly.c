/* lsqpoly: least squares with orthogonal polynomials, section 3.2 of the
 * book (L2010-L2106), task 3.1.
 *
 * The measurements (t_i, f_i), i = 0..n, are the book's test example (the
 * launch vehicle's altitude, L2102-L2106, compiled in below: twelve
 * points the book prints) or a user table (run --table FILE, columns t_s
 * and f_km as the data pack's task3_1_lsq.csv). For every degree m = 1..8
 * (the book's m <= 5..8, L2020; fewer when the table has fewer points)
 * the orthogonal polynomials (3.9)-(3.15) and coefficients (3.8) give
 * P_m (3.4), the smoothed values f^_i = P_m(t_i), the errors h_i =
 * P_m(t_i) - f_i and the RMS σ_m = sqrt(Σ h_i²/(n + 1)) (L2086); the
 * engine is src/engine/lsq.c.
 *
 * The book's rule for the degree against the instrument error ε (L2086-
 * L2092): σ_m >> ε, the approximation is too coarse (increase m); σ_m <<
 * ε, it follows the measurement errors (decrease m); σ_m ≈ ε, the degree
 * is "optimal". The book gives no numbers for >> and ≈: here σ_m ≈ ε
 * means ε/ρ <= σ_m <= ρ ε with the factor ρ a parameter (2 by default),
 * and the chosen degree is the smallest m with σ_m ≈ ε (the simplest
 * adequate polynomial). The book gives no ε for task 3.1: 0.5 km is the
 * default, the scatter the table shows (σ_m levels off near 0.5 km from
 * m = 2 on). When no degree qualifies the run says why (σ_m
 * >> ε throughout suggests anomalous measurements, L2092) and takes the
 * degree whose σ_m is nearest ε in ratio.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "lsq.h"
#include "problem.h"

#define KM 1e3
#define MAXM TL_LSQ_MAX_DEGREE
#define MAX_ROWS 100000 /* a user table: bounded work */
#define CURVE_POINTS 241

enum { P_DEGREE, P_EPS, P_RHO, NP };

static const tl_param_def params[NP] = {
    [P_DEGREE] = {"m", "degree of P_m for the figure (0: the degree chosen against ε)", "m", "",
                  1.0, 0, 0, MAXM, TL_P_INTEGER, NULL,
                  "the book's degrees m <= 8 (L2020)", TL_PK_WHOLE, NULL, 0},
    [P_EPS] = {"eps", "instrument error of the measurements", "ε", "km", KM, 0.5, 0, 1e6,
               TL_P_MIN_OPEN, NULL, "an error is positive", TL_PK_NUMBER, NULL, 0},
    [P_RHO] = {"rho", "σ_m ≈ ε when ε/ρ <= σ_m <= ρ ε", "ρ", "", 1.0, 2, 1, 100, TL_P_MIN_OPEN,
               NULL, "a factor above 1", TL_PK_NUMBER, NULL, 0},
};

/* Task 3.1's test example (L2102-L2106): the LV altitude, km, against t, s. */
static const double book_t[] = {40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150};
static const double book_f[] = {4.5,  7.8,  11.5, 13.6, 18.8, 23.3,
                                27.8, 33.4, 40.3, 46.8, 51.8, 58.7};
#define BOOK_N (sizeof book_t / sizeof book_t[0])

static const tl_column table_cols[] = {
    {"t_s", "time t_i", "s", 1.0},
    {"f_km", "measured value f_i", "km", KM},
};

enum {
    O_N, O_MMAX, O_M_CHOSEN, O_SIGMA_CHOSEN, O_RULE, O_M, O_SIGMA, O_RATIO, O_VERDICT, O_EPS,
    O_SOURCE, NO
};
static const tl_output_def outputs[NO] = {
    [O_N] = {"points", "number of points n + 1", "", 1.0, TL_VAL_NUMBER},
    [O_MMAX] = {"m_max", "highest degree fitted", "", 1.0, TL_VAL_NUMBER},
    [O_M_CHOSEN] = {"m_chosen", "degree chosen against ε (section 3.2)", "", 1.0, TL_VAL_NUMBER},
    [O_SIGMA_CHOSEN] = {"sigma_chosen", "its RMS error σ_m", "km", KM, TL_VAL_NUMBER},
    [O_RULE] = {"rule", "how the degree was chosen", "", 1.0, TL_VAL_TEXT},
    [O_M] = {"m", "degree of the polynomial shown", "", 1.0, TL_VAL_NUMBER},
    [O_SIGMA] = {"sigma", "its RMS error σ_m = sqrt(Σ h_i²/(n + 1))", "km", KM, TL_VAL_NUMBER},
    [O_RATIO] = {"sigma_eps", "σ_m/ε", "", 1.0, TL_VAL_NUMBER},
    [O_VERDICT] = {"verdict", "the book's reading of σ_m against ε", "", 1.0, TL_VAL_TEXT},
    [O_EPS] = {"eps", "instrument error ε", "km", KM, TL_VAL_NUMBER},
    [O_SOURCE] = {"data", "the measurements", "", 1.0, TL_VAL_TEXT},
};

static const tl_column sigma_cols[] = {
    {"m", "degree m", "", 1.0},
    {"sigma", "RMS error σ_m", "km", KM},
    {"eps", "instrument error ε", "km", KM},
    {"ratio", "σ_m/ε", "", 1.0},
    {"verdict", "-1: σ_m >> ε, 0: ≈ ε, 1: σ_m << ε", "", 1.0},
};
static const tl_column basis_cols[] = {
    {"k", "degree k of q_k", "", 1.0},
    {"beta", "β_(k-1) in q_k (3.10), (3.13)", "s", 1.0},
    {"gamma", "γ_(k-2) in q_k (3.15)", "s²", 1.0},
    {"norm2", "||q_k||² (3.3)", "s^(2k)", 1.0},
    {"a", "a_k (3.8)", "km/s^k", KM},
};
static const tl_column power_cols[] = {
    {"m", "degree m", "", 1.0},     {"c0", "c0", "km", KM},         {"c1", "c1", "km/s", KM},
    {"c2", "c2", "km/s²", KM},      {"c3", "c3", "km/s³", KM},      {"c4", "c4", "km/s⁴", KM},
    {"c5", "c5", "km/s⁵", KM},      {"c6", "c6", "km/s⁶", KM},      {"c7", "c7", "km/s⁷", KM},
    {"c8", "c8", "km/s⁸", KM},
};
static const tl_column smooth_cols[] = {
    {"t", "time t_i", "s", 1.0}, {"f", "measured f_i", "km", KM}, {"P1", "P_1(t_i)", "km", KM},
    {"P2", "P_2(t_i)", "km", KM}, {"P3", "P_3(t_i)", "km", KM},  {"P4", "P_4(t_i)", "km", KM},
    {"P5", "P_5(t_i)", "km", KM}, {"P6", "P_6(t_i)", "km", KM},  {"P7", "P_7(t_i)", "km", KM},
    {"P8", "P_8(t_i)", "km", KM},
};
static const tl_column error_cols[] = {
    {"t", "time t_i", "s", 1.0},    {"h1", "h_i, m = 1", "km", KM}, {"h2", "h_i, m = 2", "km", KM},
    {"h3", "h_i, m = 3", "km", KM}, {"h4", "h_i, m = 4", "km", KM}, {"h5", "h_i, m = 5", "km", KM},
    {"h6", "h_i, m = 6", "km", KM}, {"h7", "h_i, m = 7", "km", KM}, {"h8", "h_i, m = 8", "km", KM},
};
static const tl_column fit_cols[] = {
    {"t", "time t_i", "s", 1.0},
    {"f", "measured f_i", "km", KM},
    {"P", "smoothed P_m(t_i)", "km", KM},
    {"h", "error h_i = P_m(t_i) - f_i", "km", KM},
};
static const tl_column curve_cols[] = {
    {"t", "time t", "s", 1.0},
    {"P", "P_m(t) (3.4)", "km", KM},
};

enum { S_SIGMA, S_BASIS, S_POWER, S_SMOOTH, S_ERRORS, S_FIT, S_CURVE, NS };
static const tl_series_def series_defs[NS] = {
    [S_SIGMA] = {"sigma", "σ_m against the degree m, and the book's rule", sigma_cols, 5},
    [S_BASIS] = {"basis", "the orthogonal polynomials q_k and coefficients a_k", basis_cols, 5},
    [S_POWER] = {"power", "P_m(t) = Σ c_j t^j for each degree m", power_cols, MAXM + 2},
    [S_SMOOTH] = {"smoothed", "the smoothed values P_m(t_i), m = 1..8", smooth_cols, MAXM + 2},
    [S_ERRORS] = {"errors", "the errors h_i = P_m(t_i) - f_i, m = 1..8", error_cols, MAXM + 1},
    [S_FIT] = {"fit", "the points, P_m and h_i for the degree shown", fit_cols, 4},
    [S_CURVE] = {"curve", "P_m(t) between the points", curve_cols, 2},
};

/* ---- the data ----------------------------------------------------------- */

typedef struct data {
    size_t n;
    double *t, *f; /* SI; owned */
} data;

static tl_status data_of(const tl_run_opts *opts, data *d)
{
    const tl_table *tb = opts ? opts->table : NULL;
    d->n = tb ? tb->nrows : BOOK_N;
    d->t = malloc((d->n ? d->n : 1) * sizeof *d->t);
    d->f = malloc((d->n ? d->n : 1) * sizeof *d->f);
    if (!d->t || !d->f)
        return TL_ENOMEM;
    for (size_t i = 0; i < d->n; i++) {
        d->t[i] = tb ? tb->data[i * tb->ncols] : book_t[i];
        d->f[i] = tb ? tb->data[i * tb->ncols + 1] : book_f[i] * KM;
    }
    return TL_OK;
}

static void data_free(data *d)
{
    free(d->t);
    free(d->f);
}

static tl_status check_table(const tl_table *tb, tl_error *err)
{
    if (tb->nrows < 2 || tb->nrows > MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "the table has %zu rows: allowed 2 to %d (a degree m needs at "
                            "least m + 1 points)",
                            tb->nrows, MAX_ROWS);
    double prev = 0.0;
    for (size_t i = 0; i < tb->nrows; i++) {
        double t = tb->data[i * tb->ncols], f = tb->data[i * tb->ncols + 1];
        if (!isfinite(t) || !isfinite(f))
            return tl_error_set(err, TL_EINVAL, "row %zu: t = %g, f = %g: not finite", i + 1,
                                t, f / KM);
        if (i > 0 && !(t > prev))
            return tl_error_set(err, TL_EINVAL,
                                "row %zu: t = %g s after t = %g s: the times must be strictly "
                                "increasing (no repeated or unordered t)",
                                i + 1, t, prev);
        prev = t;
    }
    return TL_OK;
}

/* ---- the book's rule for m ---------------------------------------------- */

/* -1: σ >> ε (too coarse), 0: σ ≈ ε, 1: σ << ε (follows the errors). */
static int verdict_of(double sigma, double eps, double rho)
{
    if (sigma > rho * eps)
        return -1;
    return sigma < eps / rho ? 1 : 0;
}

static const char *verdict_text(int v)
{
    if (v < 0)
        return TL_N_("σ_m >> ε: the approximation is too coarse, increase m");
    if (v > 0)
        return TL_N_("σ_m << ε: it follows the measurement errors (not physical), decrease m");
    return TL_N_("σ_m ≈ ε: the degree is optimal");
}

/* The chosen degree: the smallest with σ_m ≈ ε, else the one whose σ_m is
 * nearest ε in ratio; *why says which case. */
static int choose_degree(const double *sigma, int mmax, double eps, double rho,
                         const char **why)
{
    int best = 1;
    for (int m = 1; m <= mmax; m++)
        if (verdict_of(sigma[m], eps, rho) == 0) {
            *why = TL_N_("the smallest degree with σ_m ≈ ε: the book's optimal degree");
            return m;
        }
    for (int m = 2; m <= mmax; m++)
        if (fabs(log(sigma[m] / eps)) < fabs(log(sigma[best] / eps)))
            best = m;
    if (verdict_of(sigma[mmax], eps, rho) < 0)
        *why = TL_N_("σ_m >> ε for every degree: anomalous measurements are likely (L2092); "
                     "the degree with σ_m nearest ε is taken");
    else if (verdict_of(sigma[1], eps, rho) > 0)
        *why = TL_N_("σ_m << ε already for m = 1: the data are smoother than ε says; m = 1 "
                     "is taken");
    else
        *why = TL_N_("no degree gives σ_m ≈ ε (σ_m falls from >> ε to << ε): the degree "
                     "with σ_m nearest ε is taken");
    return best;
}

/* ---- the series ------------------------------------------------------- */

static tl_status append(tl_series *s, const double *row, tl_result *res)
{
    if (tl_series_append(s, row) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static tl_status table_series(const data *d, const tl_lsq_fit *fit, const double *sigma,
                              double eps, double rho, tl_result *res)
{
    tl_series *ss = tl_result_new_series(res, &series_defs[S_SIGMA]);
    tl_series *sb = ss ? tl_result_new_series(res, &series_defs[S_BASIS]) : NULL;
    tl_series *sp = sb ? tl_result_new_series(res, &series_defs[S_POWER]) : NULL;
    tl_series *sm = sp ? tl_result_new_series(res, &series_defs[S_SMOOTH]) : NULL;
    tl_series *se = sm ? tl_result_new_series(res, &series_defs[S_ERRORS]) : NULL;
    if (!se)
        return res->status;
    tl_status st = TL_OK;
    for (int m = 1; m <= fit->m && st == TL_OK; m++) {
        double row[5] = {m, sigma[m], eps, sigma[m] / eps, verdict_of(sigma[m], eps, rho)};
        st = append(ss, row, res);
    }
    for (int k = 0; k <= fit->m && st == TL_OK; k++) {
        double row[5] = {k, k >= 1 ? fit->beta[k - 1] : NAN, k >= 2 ? fit->gamma[k - 2] : NAN,
                         fit->norm2[k], fit->a[k]};
        st = append(sb, row, res);
    }
    for (int m = 1; m <= fit->m && st == TL_OK; m++) {
        double c[MAXM + 1], row[MAXM + 2];
        tl_lsq_power(fit, m, c);
        row[0] = m;
        for (int j = 0; j <= MAXM; j++)
            row[j + 1] = j <= m ? c[j] : NAN;
        st = append(sp, row, res);
    }
    for (size_t i = 0; i < d->n && st == TL_OK; i++) {
        double rs[MAXM + 2], re[MAXM + 1];
        rs[0] = re[0] = d->t[i];
        rs[1] = d->f[i];
        for (int m = 1; m <= MAXM; m++) {
            double p = m <= fit->m ? tl_lsq_eval(fit, m, d->t[i]) : NAN;
            rs[m + 1] = p;
            re[m] = p - d->f[i];
        }
        st = append(sm, rs, res);
        if (st == TL_OK)
            st = append(se, re, res);
    }
    return st;
}

static tl_status figure_series(const data *d, const tl_lsq_fit *fit, int m, tl_result *res)
{
    tl_series *sf = tl_result_new_series(res, &series_defs[S_FIT]);
    tl_series *sc = sf ? tl_result_new_series(res, &series_defs[S_CURVE]) : NULL;
    if (!sc)
        return res->status;
    tl_status st = TL_OK;
    for (size_t i = 0; i < d->n && st == TL_OK; i++) {
        double p = tl_lsq_eval(fit, m, d->t[i]);
        double row[4] = {d->t[i], d->f[i], p, p - d->f[i]};
        st = append(sf, row, res);
    }
    double t0 = d->t[0], t1 = d->t[d->n - 1];
    for (long j = 0; j < CURVE_POINTS && st == TL_OK; j++) {
        double t = tl_interval_point(t0, t1, j, CURVE_POINTS);
        double row[2] = {t, tl_lsq_eval(fit, m, t)};
        st = append(sc, row, res);
    }
    return st;
}

/* ---- the run ------------------------------------------------------------ */

static tl_status fit_all(const double *si, const data *d, tl_result *res)
{
    int want = (int)si[P_DEGREE];
    int mmax = d->n - 1 < (size_t)MAXM ? (int)d->n - 1 : MAXM;
    tl_error err;
    if (want > mmax)
        return tl_result_fail(res, TL_EINVAL,
                              "m = %d: the table has %zu points; a polynomial of degree m "
                              "needs at least m + 1 = %d",
                              want, d->n, want + 1);
    tl_lsq_fit fit;
    if (tl_lsq_fit_build(d->t, d->f, d->n, mmax, &fit, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    double sigma[MAXM + 1] = {0};
    for (int m = 1; m <= mmax; m++) {
        double s2 = 0.0;
        for (size_t i = 0; i < d->n; i++) {
            double h = tl_lsq_eval(&fit, m, d->t[i]) - d->f[i];
            s2 += h * h;
        }
        sigma[m] = sqrt(s2 / (double)d->n); /* L2086 */
    }
    double eps = si[P_EPS], rho = si[P_RHO];
    const char *why;
    int mc = choose_degree(sigma, mmax, eps, rho, &why);
    int m = want > 0 ? want : mc;
    tl_result_set(res, O_N, (double)d->n);
    tl_result_set(res, O_MMAX, mmax);
    tl_result_set(res, O_M_CHOSEN, mc);
    tl_result_set(res, O_SIGMA_CHOSEN, sigma[mc]);
    tl_result_set_text(res, O_RULE, why);
    tl_result_set(res, O_M, m);
    tl_result_set(res, O_SIGMA, sigma[m]);
    tl_result_set(res, O_RATIO, sigma[m] / eps);
    tl_result_set_text(res, O_VERDICT, verdict_text(verdict_of(sigma[m], eps, rho)));
    tl_result_set(res, O_EPS, eps);
    tl_status st = table_series(d, &fit, sigma, eps, rho, res);
    return st != TL_OK ? st : figure_series(d, &fit, m, res);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    data d;
    res->method = "orthogonal polynomials (3.9)-(3.15)";
    if (data_of(opts, &d) != TL_OK) {
        data_free(&d);
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    tl_result_set_text(res, O_SOURCE,
                       opts && opts->table
                           ? TL_N_("the table given (run --table)")
                           : TL_N_("the book's test example: LV altitude (task 3.1, L2102)"));
    tl_status st = fit_all(si, &d, res);
    data_free(&d);
    return st;
}

static const tl_figure_def figures[] = {
    {.id = "fit",
     .title = "Measurements, the least-squares polynomial P_m(t) and the errors h_i",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "f, P_m",
     .y2label = "error h_i",
     .ncurves = 3,
     .curves = {{"curve", "t", "P", "P_m(t) (3.4)", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"fit", "t", "f", "measured f_i", 0, TL_CURVE_POINTS, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"fit", "t", "h", "error h_i (right axis)", 1, TL_CURVE_LINE, NULL, NULL,
                 NULL, NULL, NULL, NULL}}},
    {.id = "sigma",
     .title = "RMS error σ_m against the degree m, and the instrument error ε",
     .kind = TL_FIG_LINE,
     .xlabel = "degree m",
     .ylabel = "error",
     .ncurves = 2,
     .curves = {{"sigma", "m", "sigma", "σ_m", 0, TL_CURVE_LINE, NULL, NULL, NULL, NULL, NULL,
                 NULL},
                {"sigma", "m", "eps", "ε", 0, TL_CURVE_DASHED, NULL, NULL, NULL, NULL, NULL,
                 NULL}},
     .nmarks = 1,
     .marks = {{"m_chosen", "chosen m", NULL, NULL, NULL, 0}}},
};

static const tl_preset presets[] = {
    {"3.1", "Least squares with orthogonal polynomials: the LV altitude",
     "From the table of the launch vehicle's altitude f(t_i) (t = 40..150 s, twelve points) "
     "build the least-squares polynomial P_m(t) of degree m = 4 on orthogonal polynomials "
     "(3.3)-(3.15), plot it and compute the errors h_i = P_m(t_i) - f(t_i). The degrees 1..8 "
     "and the degree chosen against ε are shown too (ε is not given in the book).",
     "m=4", NULL},
};

const tl_problem tl_problem_lsqpoly = {
    .id = "lsqpoly",
    .chapter = 3,
    .section = "3.2",
    .kind = "task",
    .title = "Least squares with orthogonal polynomials (task 3.1)",
    .title_ru = "Использование метода наименьших квадратов при обработке результатов "
                "измерений (задача 3.1)",
    .about = "Least-squares smoothing (3.2) of measurements f(t_i) by P_m(t) = Σ a_k q_k(t) "
             "(3.4) on polynomials orthogonal on the nodes (3.3), built by (3.9)-(3.11), "
             "(3.13), (3.15), with a_k by (3.8). For m = 1..8: the coefficients (also as "
             "powers of t), the smoothed values, the errors h_i = P_m(t_i) - f_i and σ_m; the "
             "book's rule for m against the instrument error ε (σ_m >> ε: increase m, σ_m << "
             "ε: decrease, σ_m ≈ ε: optimal, with ≈ meaning within the factor ρ). The data: "
             "the book's altitude table (task 3.1) or a table of t_s and f_km (run --table).",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = NULL,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .table_cols = table_cols,
    .ntable_cols = 2,
    .table_about = "measurements: columns t_s [s] (strictly increasing) and f_km [km], as the "
                   "data pack's task3_1_lsq.csv; replaces the book's altitude table",
    .table_check = check_table,
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
