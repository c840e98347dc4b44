/* lsqpoly (task 3.1) against independent truth: a direct least-squares
 * fit by the normal equations of the power basis (centred and scaled
 * Vandermonde, solved here in long double by Gaussian elimination), data
 * sampled from a known polynomial (reproduced exactly), the orthogonality
 * (3.3) of the q_k summed here, and the book's degree rule applied here to
 * the directly fitted σ_m. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "lsq.h"
#include "problem_test.h"

static const double book_t[] = {40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150};
static const double book_f[] = {4.5,  7.8,  11.5, 13.6, 18.8, 23.3,
                                27.8, 33.4, 40.3, 46.8, 51.8, 58.7};
#define BOOK_N 12

static const tl_problem *lsq(void)
{
    return pt_problem("lsqpoly");
}

/* The least-squares polynomial of degree m through (t, f) by the normal
 * equations in x = (t - mid)/half, in long double; p[i] = P_m(t_i). */
static void direct_fit(const double *t, const double *f, size_t n, int m, long double *p)
{
    long double mid = 0.5L * ((long double)t[0] + t[n - 1]);
    long double half = 0.5L * ((long double)t[n - 1] - t[0]);
    long double A[9][10] = {{0}};
    for (size_t i = 0; i < n; i++) {
        long double x = ((long double)t[i] - mid) / half, pw[9];
        pw[0] = 1;
        for (int j = 1; j <= m; j++)
            pw[j] = pw[j - 1] * x;
        for (int r = 0; r <= m; r++) {
            for (int c = 0; c <= m; c++)
                A[r][c] += pw[r] * pw[c];
            A[r][m + 1] += pw[r] * f[i];
        }
    }
    for (int k = 0; k <= m; k++) { /* elimination with partial pivoting */
        int piv = k;
        for (int r = k + 1; r <= m; r++)
            if (fabsl(A[r][k]) > fabsl(A[piv][k]))
                piv = r;
        for (int c = 0; c <= m + 1; c++) {
            long double s = A[k][c];
            A[k][c] = A[piv][c];
            A[piv][c] = s;
        }
        for (int r = k + 1; r <= m; r++) {
            long double g = A[r][k] / A[k][k];
            for (int c = k; c <= m + 1; c++)
                A[r][c] -= g * A[k][c];
        }
    }
    long double c[9];
    for (int k = m; k >= 0; k--) {
        long double s = A[k][m + 1];
        for (int j = k + 1; j <= m; j++)
            s -= A[k][j] * c[j];
        c[k] = s / A[k][k];
    }
    for (size_t i = 0; i < n; i++) {
        long double x = ((long double)t[i] - mid) / half, s = 0;
        for (int j = m; j >= 0; j--)
            s = s * x + c[j];
        p[i] = s;
    }
}

static double col(const tl_series *s, size_t r, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return tl_series_get(s, r, (size_t)c);
}

START_TEST(book_table_equals_the_normal_equations)
{
    double v[TL_MAX_PARAMS];
    pt_task(lsq(), "3.1", v);
    tl_result r;
    pt_run_ok(lsq(), v, NULL, &r);
    const tl_series *sm = tl_result_series(&r, "smoothed");
    const tl_series *se = tl_result_series(&r, "errors");
    const tl_series *ss = tl_result_series(&r, "sigma");
    ck_assert_ptr_nonnull(sm);
    ck_assert_uint_eq(sm->nrows, BOOK_N);
    ck_assert_uint_eq(ss->nrows, 8);
    for (int m = 1; m <= 8; m++) {
        long double p[BOOK_N], s2 = 0;
        direct_fit(book_t, book_f, BOOK_N, m, p);
        char pn[4], hn[4];
        snprintf(pn, sizeof pn, "P%d", m);
        snprintf(hn, sizeof hn, "h%d", m);
        for (size_t i = 0; i < BOOK_N; i++) {
            pt_near(col(sm, i, pn) / 1e3, (double)p[i], 1e-9, pn);
            pt_near(col(se, i, hn) / 1e3, (double)(p[i] - book_f[i]), 1e-9, hn);
            s2 += (p[i] - book_f[i]) * (p[i] - book_f[i]);
        }
        pt_near(col(ss, (size_t)m - 1, "sigma") / 1e3, (double)sqrtl(s2 / BOOK_N), 1e-9,
                "sigma_m");
        if (m == 4)
            pt_near(pt_out(&r, "sigma") / 1e3, (double)sqrtl(s2 / BOOK_N), 1e-9, "sigma_4");
    }
    /* the figure's degree is the task's m = 4 */
    pt_near(pt_out(&r, "m"), 4, 0, "m");
    /* the power coefficients give the same polynomial */
    const tl_series *sp = tl_result_series(&r, "power");
    for (int m = 1; m <= 8; m++)
        for (size_t i = 0; i < BOOK_N; i++) {
            double s = 0;
            for (int j = m; j >= 0; j--) {
                char cn[4];
                snprintf(cn, sizeof cn, "c%d", j);
                s = s * book_t[i] + col(sp, (size_t)m - 1, cn);
            }
            char pn[4];
            snprintf(pn, sizeof pn, "P%d", m);
            pt_near(s, col(sm, i, pn), 1e-6 * 60e3, "power series");
        }
    tl_result_free(&r);
}
END_TEST

/* Runs lsqpoly on a table (SI rows t, f). */
static tl_status run_table(const double *v, const double *rows, size_t n, tl_result *r)
{
    tl_table tb = {n, 2, rows};
    tl_run_opts o = {.table = &tb};
    tl_result_init(r);
    return tl_problem_run(lsq(), v, &o, r);
}

START_TEST(a_polynomial_is_reproduced)
{
    /* f = 2 - 0.3 t + 0.01 t^2 + 1e-4 t^3 (km) on uneven nodes */
    static const double t[] = {-7, -4.5, -1, 0, 2, 2.5, 5, 8, 9.5, 12, 13};
    enum { N = sizeof t / sizeof t[0] };
    double rows[2 * N];
    for (int i = 0; i < N; i++) {
        rows[2 * i] = t[i];
        rows[2 * i + 1] = 1e3 * (2 - 0.3 * t[i] + 0.01 * t[i] * t[i] + 1e-4 * t[i] * t[i] * t[i]);
    }
    double v[TL_MAX_PARAMS];
    pt_defaults(lsq(), v);
    pt_set(lsq(), v, "m", 3);
    tl_result r;
    ck_assert_int_eq(run_table(v, rows, N, &r), TL_OK);
    const tl_series *se = tl_result_series(&r, "errors");
    const tl_series *ss = tl_result_series(&r, "sigma");
    for (int m = 3; m <= 8; m++) {
        char hn[4];
        snprintf(hn, sizeof hn, "h%d", m);
        for (size_t i = 0; i < N; i++)
            pt_near(col(se, i, hn), 0, 1e-9, hn); /* m; the values are ~ 1e3 m */
        pt_near(col(ss, (size_t)m - 1, "sigma"), 0, 1e-9, "sigma");
    }
    ck_assert(col(ss, 1, "sigma") > 1e-3); /* degree 2 cannot */
    /* the cubic's power coefficients, recovered */
    const tl_series *sp = tl_result_series(&r, "power");
    pt_near(col(sp, 2, "c0"), 2e3, 1e-8, "c0");
    pt_near(col(sp, 2, "c1"), -0.3e3, 1e-9, "c1");
    pt_near(col(sp, 2, "c2"), 0.01e3, 1e-10, "c2");
    pt_near(col(sp, 2, "c3"), 1e-4 * 1e3, 1e-11, "c3");
    tl_result_free(&r);
}
END_TEST

START_TEST(the_q_k_are_orthogonal_on_the_nodes)
{
    double t[BOOK_N], f[BOOK_N];
    for (int i = 0; i < BOOK_N; i++)
        t[i] = book_t[i], f[i] = book_f[i] * 1e3;
    tl_lsq_fit fit;
    tl_error err;
    ck_assert_int_eq(tl_lsq_fit_build(t, f, BOOK_N, 8, &fit, &err), TL_OK);
    for (int j = 0; j <= 8; j++)
        for (int k = 0; k <= j; k++) {
            double s = 0, nj = 0, nk = 0;
            for (int i = 0; i < BOOK_N; i++) {
                double qj = tl_lsq_q(&fit, j, t[i]), qk = tl_lsq_q(&fit, k, t[i]);
                s += qj * qk, nj += qj * qj, nk += qk * qk;
            }
            if (j == k)
                pt_near(s, fit.norm2[k], 1e-12 * s, "||q_k||^2");
            else
                pt_near(s / sqrt(nj * nk), 0, 1e-10, "orthogonality (3.3)");
        }
    pt_near(fit.beta[0], 95.0, 1e-12, "beta0 = mean t (3.10)");
}
END_TEST

START_TEST(the_degree_rule_against_eps)
{
    /* the rule applied here to the direct fit's sigma_m: the smallest m
     * with eps/2 <= sigma_m <= 2 eps */
    double sigma[9];
    for (int m = 1; m <= 8; m++) {
        long double p[BOOK_N], s2 = 0;
        direct_fit(book_t, book_f, BOOK_N, m, p);
        for (int i = 0; i < BOOK_N; i++)
            s2 += (p[i] - book_f[i]) * (p[i] - book_f[i]);
        sigma[m] = (double)sqrtl(s2 / BOOK_N);
    }
    static const double eps_cases[] = {0.3, 0.6, 1.5, 0.5};
    double eps = eps_cases[_i];
    int want = 0;
    for (int m = 1; m <= 8 && !want; m++)
        if (sigma[m] >= eps / 2 && sigma[m] <= 2 * eps)
            want = m;
    ck_assert_int_gt(want, 0);
    double v[TL_MAX_PARAMS];
    pt_defaults(lsq(), v);
    pt_set(lsq(), v, "eps", eps);
    tl_result r;
    pt_run_ok(lsq(), v, NULL, &r);
    pt_near(pt_out(&r, "m_chosen"), want, 0, "chosen m");
    pt_near(pt_out(&r, "m"), want, 0, "the figure's m (m = 0: the chosen)");
    pt_near(pt_out(&r, "sigma_chosen") / 1e3, sigma[want], 1e-9, "its sigma");
    tl_result_free(&r);
    /* eps far below every sigma: anomalous measurements suspected */
    pt_set(lsq(), v, "eps", 1e-6);
    pt_run_ok(lsq(), v, NULL, &r);
    ck_assert(strstr(tl_result_find(&r, "rule")->text, "anomalous") != NULL);
    tl_result_free(&r);
    /* eps far above: m = 1 already follows the errors */
    pt_set(lsq(), v, "eps", 1e3);
    pt_run_ok(lsq(), v, NULL, &r);
    pt_near(pt_out(&r, "m_chosen"), 1, 0, "m = 1");
    tl_result_free(&r);
}
END_TEST

START_TEST(bad_tables_are_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(lsq(), v);
    pt_set(lsq(), v, "m", 4);
    tl_result r;
    static const double few[] = {0, 1e3, 1, 2e3, 2, 2.5e3, 3, 4e3};
    ck_assert_int_eq(run_table(v, few, 4, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "m = 4: the table has 4 points") != NULL, "%s", r.message);
    tl_result_free(&r);
    static const double repeated[] = {0, 1e3, 1, 2e3, 1, 2.5e3, 3, 4e3, 4, 1e3, 5, 0, 6, 1};
    ck_assert_int_eq(run_table(v, repeated, 7, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "row 3: t = 1 s after t = 1 s") &&
                      strstr(r.message, "strictly increasing"),
                  "%s", r.message);
    tl_result_free(&r);
    static const double back[] = {0, 1e3, 2, 2e3, 1, 2.5e3, 3, 4e3, 4, 1e3, 5, 0, 6, 1};
    ck_assert_int_eq(run_table(v, back, 7, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "row 3: t = 1 s after t = 2 s") != NULL, "%s", r.message);
    tl_result_free(&r);
    ck_assert_int_eq(run_table(v, few, 1, &r), TL_EINVAL);
    tl_result_free(&r);
    /* the engine's own check, without the problem */
    tl_error err;
    static const double t3[] = {0, 1, 2};
    ck_assert_int_eq(tl_lsq_check_nodes(t3, 3, 3, &err), TL_EINVAL);
    ck_assert_int_eq(tl_lsq_check_nodes(t3, 3, 2, &err), TL_OK);
    pt_set(lsq(), v, "eps", 0);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(lsq(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "eps = 0 is out of range") != NULL, "%s", r.message);
    tl_result_free(&r);
}
END_TEST

START_TEST(declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(lsq(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(lsq(), "3.1"));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("lsqpoly");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, book_table_equals_the_normal_equations);
    tcase_add_test(tc, a_polynomial_is_reproduced);
    tcase_add_test(tc, the_q_k_are_orthogonal_on_the_nodes);
    tcase_add_loop_test(tc, the_degree_rule_against_eps, 0, 4);
    tcase_add_test(tc, bad_tables_are_refused);
    tcase_add_test(tc, declared);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
