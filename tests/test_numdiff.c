/* numdiff (task 3.9) against independent truth: the analytic derivatives
 * of polynomials of degree 0..4 (Newton's formula of degree 4 is exact on
 * them), the Lagrange-weight formulas for five equidistant nodes written
 * here for the book's data (f'_0 = (-25f0 + 48f1 - 36f2 + 16f3 - 3f4)/12h,
 * f'_2 = (f0 - 8f1 + 8f3 - f4)/12h, f'_4 = (3f0 - 16f1 + 36f2 - 48f3 +
 * 25f4)/12h), and a smooth range history with an error put in here. */
#include "check_tap.h"

#include <string.h>

#include "finite_diff.h"
#include "problem_test.h"

static const tl_problem *nd(void)
{
    return pt_problem("numdiff");
}

static tl_status run_table(const double *v, const double *rows, size_t n, tl_result *r)
{
    tl_table tb = {n, 2, rows};
    tl_run_opts o = {.table = &tb};
    tl_result_init(r);
    return tl_problem_run(nd(), v, &o, r);
}

/* p(t) = Σ c_k (t - 103)^k and its derivative, c in m/s^k. */
static double poly(const double *c, int deg, double t, double *dp)
{
    double x = t - 103.0, p = 0, d = 0;
    for (int k = deg; k >= 0; k--) {
        d = d * x + p;
        p = p * x + c[k];
    }
    *dp = d;
    return p;
}

START_TEST(exact_on_polynomials_up_to_degree_4)
{
    static const double c[5] = {7.3e5, -1.2e3, 35.0, -0.9, 0.021};
    int deg = _i;
    enum { N = 9 };
    double rows[2 * N], dp[N];
    for (int i = 0; i < N; i++) {
        rows[2 * i] = 100.0 + 2.5 * i;
        rows[2 * i + 1] = poly(c, deg, rows[2 * i], &dp[i]);
    }
    double v[TL_MAX_PARAMS];
    pt_defaults(nd(), v);
    for (int start = 1; start <= N - 4; start += 2) {
        pt_set(nd(), v, "start", start);
        tl_result r;
        ck_assert_int_eq(run_table(v, rows, N, &r), TL_OK);
        int w = start - 1;
        double tol = 1e-9 * 2e3;
        pt_near(pt_out(&r, "d_left"), dp[w], tol, "left end, q = 0 (3.55)");
        pt_near(pt_out(&r, "d_mid"), dp[w + 2], tol, "middle, q = 2 (3.56)");
        pt_near(pt_out(&r, "d_right"), dp[w + 4], tol, "right end, q = 4");
        const tl_series *s = tl_result_series(&r, "derivatives");
        ck_assert_uint_eq(s->nrows, 3);
        for (size_t q = 0; q < 3; q++) /* the general (3.54) */
            pt_near(tl_series_get(s, q, (size_t)tl_series_col(s, "d")), dp[w + 2 * q], tol,
                    "(3.54)");
        ck_assert(!tl_result_find(&r, "flagged")->value);
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(the_difference_table)
{
    /* (3.52) against (3.53) and against the hand differences of task 3.9 */
    static const double f[5] = {650.30, 664.92, 719.95, 755.61, 791.64};
    double top[5];
    tl_fd_forward(f, 5, top);
    for (int k = 0; k < 5; k++)
        pt_near(top[k], tl_fd_binomial(f, k), 1e-10, "(3.52) = (3.53)");
    double v[TL_MAX_PARAMS];
    pt_task(nd(), "3.9", v);
    tl_result r;
    pt_run_ok(nd(), v, NULL, &r);
    const tl_series *s = tl_result_series(&r, "differences");
    ck_assert_uint_eq(s->nrows, 5);
    static const double d1[4] = {14.62, 55.03, 35.66, 36.03}; /* the inventory's */
    for (size_t j = 0; j < 4; j++)
        pt_near(tl_series_get(s, j, (size_t)tl_series_col(s, "d1")), d1[j] * 1e3, 1e-6, "Δf");
    pt_near(tl_series_get(s, 0, (size_t)tl_series_col(s, "d4")), 79.52e3, 1e-6, "Δ⁴f");
    ck_assert(isnan(tl_series_get(s, 1, (size_t)tl_series_col(s, "d4"))));
    tl_result_free(&r);
}
END_TEST

START_TEST(task_3_9_both_readings)
{
    double v[TL_MAX_PARAMS];
    pt_task(nd(), "3.9", v);
    tl_result r;
    pt_run_ok(nd(), v, NULL, &r);
    double f[5] = {650.30, 664.92, 719.95, 755.61, 791.64}, h = 5;
    double right = (3 * f[0] - 16 * f[1] + 36 * f[2] - 48 * f[3] + 25 * f[4]) / (12 * h);
    double left = (-25 * f[0] + 48 * f[1] - 36 * f[2] + 16 * f[3] - 3 * f[4]) / (12 * h);
    double mid = (f[0] - 8 * f[1] + 8 * f[3] - f[4]) / (12 * h);
    pt_near(pt_out(&r, "d_right") / 1e3, right, 1e-9, "right");
    pt_near(pt_out(&r, "d_left") / 1e3, left, 1e-9, "left");
    pt_near(pt_out(&r, "d_mid") / 1e3, mid, 1e-9, "mid");
    pt_near(pt_out(&r, "d_right_printed") / 1e3, right, 1e-9, "printed");
    f[1] = 684.92;
    double likely = (3 * f[0] - 16 * f[1] + 36 * f[2] - 48 * f[3] + 25 * f[4]) / (12 * h);
    pt_near(pt_out(&r, "d_right_likely") / 1e3, likely, 1e-9, "likely");
    pt_near(likely, 7.2017, 1e-4, "by hand");
    /* the smoothness check finds the printed 664.92 */
    ck_assert(tl_result_find(&r, "flagged")->value);
    pt_near(pt_out(&r, "flag_t"), 505, 0, "flagged t");
    pt_near(pt_out(&r, "flag_f") / 1e3, 664.92, 1e-9, "flagged value");
    pt_near(pt_out(&r, "flag_suggest") / 1e3, 684.92, 0.1, "suggested value");
    tl_result_free(&r);
    /* with the likely value the differences are smooth */
    pt_set(nd(), v, "likely", 1);
    pt_run_ok(nd(), v, NULL, &r);
    ck_assert(!tl_result_find(&r, "flagged")->value);
    pt_near(pt_out(&r, "d_right") / 1e3, likely, 1e-9, "with likely on");
    tl_result_free(&r);
}
END_TEST

START_TEST(an_error_in_a_smooth_range_is_found)
{
    /* D(t) = sqrt(d0² + (v (t - tc))²), a pass at 7 km/s, 20 s steps */
    enum { N = 12 };
    double rows[2 * N];
    for (int i = 0; i < N; i++) {
        double t = 400.0 + 20.0 * i, x = 7e3 * (t - 300.0);
        rows[2 * i] = t;
        rows[2 * i + 1] = sqrt(600e3 * 600e3 + x * x);
    }
    double v[TL_MAX_PARAMS];
    pt_defaults(nd(), v);
    tl_result r;
    ck_assert_int_eq(run_table(v, rows, N, &r), TL_OK);
    ck_assert_msg(!tl_result_find(&r, "flagged")->value, "a smooth range flagged");
    tl_result_free(&r);
    int bad = 1 + _i * 3; /* rows 2, 5, 8, 11 */
    double truth = rows[2 * bad + 1];
    rows[2 * bad + 1] += 3e3; /* a 3 km slip */
    ck_assert_int_eq(run_table(v, rows, N, &r), TL_OK);
    ck_assert(tl_result_find(&r, "flagged")->value);
    pt_near(pt_out(&r, "flag_t"), rows[2 * bad], 0, "the slipped row");
    /* near an end fewer differences see the slip: to 5% of it */
    pt_near(pt_out(&r, "flag_suggest"), truth, 150, "the value suggested");
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *v, const double *rows, size_t n, const char *needle)
{
    tl_result r;
    ck_assert_int_eq(run_table(v, rows, n, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, needle) != NULL, "%s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(nd(), v);
    static const double four[] = {0, 1, 1, 2, 2, 3, 3, 4};
    expect_refused(v, four, 4, "the table has 4 rows");
    static const double step0[] = {0, 1, 0, 2, 0, 3, 0, 4, 0, 5};
    expect_refused(v, step0, 5, "the step h = 0 s must be positive");
    static const double uneven[] = {0, 1, 1, 2, 2, 3, 4, 4, 5, 5};
    expect_refused(v, uneven, 5, "equidistant");
    static const double ok[] = {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6};
    pt_set(nd(), v, "start", 3);
    expect_refused(v, ok, 6, "start = 3");
    pt_set(nd(), v, "start", 0);
    pt_set(nd(), v, "likely", 1);
    expect_refused(v, ok, 6, "likely = on");
}
END_TEST

START_TEST(declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(nd(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(nd(), "3.9"));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("numdiff");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, exact_on_polynomials_up_to_degree_4, 0, 5);
    tcase_add_test(tc, the_difference_table);
    tcase_add_test(tc, task_3_9_both_readings);
    tcase_add_loop_test(tc, an_error_in_a_smooth_range_is_found, 0, 4);
    tcase_add_test(tc, bad_input_is_refused);
    tcase_add_test(tc, declared);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
