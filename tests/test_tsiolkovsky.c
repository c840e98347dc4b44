/* tsiolkovsky (tasks 1.5-1.6) against independent truth: the inventory's
 * hand value of task 1.6 (d dV/d mu_k = I (1/n0 - 1/mu_k) = -8800 m/s),
 * central finite differences of the problem itself for the derivatives,
 * Simpson quadrature for the mean of sin(theta(t)), and the ascent lab's
 * ODE integration of a vertical flight in a constant field for (1.76). */
#include "check_tap.h"

#include <string.h>

#include "problem.h"

#define G0 9.81
#define DEG (3.14159265358979323846 / 180.0)

static const tl_problem *tsi(void)
{
    const tl_problem *p = tl_problem_find("tsiolkovsky");
    ck_assert_ptr_nonnull(p);
    return p;
}

static void defaults(const tl_problem *p, double *v)
{
    for (size_t i = 0; i < p->nparams; i++)
        v[i] = p->params[i].def;
}

static void set(const tl_problem *p, double *v, const char *name, double x)
{
    int k = tl_param_find(p->params, p->nparams, name);
    ck_assert_msg(k >= 0, "no parameter %s", name);
    v[k] = x;
}

static double run_value(const tl_problem *p, const double *v, const char *name)
{
    tl_result r;
    tl_result_init(&r);
    tl_status st = tl_problem_run(p, v, NULL, &r);
    ck_assert_msg(st == TL_OK, "run failed: %s", r.message);
    const tl_summary_item *it = tl_result_find(&r, name);
    ck_assert_msg(it != NULL, "no summary value %s", name);
    double x = it->value;
    tl_result_free(&r);
    return x;
}

START_TEST(task_1_6_values)
{
    double v[TL_MAX_PARAMS];
    defaults(tsi(), v); /* I = 3300 m/s, mu_k = 0.3, n0 = 1.5, vertical */
    double ideal = 3300 * log(1 / 0.3), tb = 3300 * 0.7 / (1.5 * G0);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_ideal"), 3973.1, 0.05); /* inventory */
    TL_ASSERT_NEAR(run_value(tsi(), v, "t_burn"), tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv"), ideal - G0 * tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_vertical"), ideal - G0 * tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "d_dv_d_muk"), -8800.0, 1e-6);
}
END_TEST

/* Central difference of the summary value `out` in the parameter `in`. */
static double fd(const double *v0, const char *in, const char *out, double h)
{
    double v[TL_MAX_PARAMS];
    int k = tl_param_find(tsi()->params, tsi()->nparams, in);
    memcpy(v, v0, sizeof v);
    v[k] += h;
    double up = run_value(tsi(), v, out);
    v[k] -= 2 * h;
    double dn = run_value(tsi(), v, out);
    return (up - dn) / (2 * h);
}

START_TEST(sensitivities_are_derivatives)
{
    static const double cases[][9] = {
        /* isp, muk, n0, theta0, thetak, alpha, rbar, pbar, cxq */
        {3300, 0.3, 1.5, 90, 90, 0, 0, 0, 0},
        {4500, 0.35, 1.4, 90, 20, 2, 0.1, 0.3, 8},
        {3000, 0.15, 0.8, 10, -5, 5, 0, 0, 0},
    };
    const double *c = cases[_i];
    double v[TL_MAX_PARAMS];
    defaults(tsi(), v);
    const char *names[9] = {"isp", "muk", "n0", "theta0", "thetak", "alpha", "rbar", "pbar",
                            "cxq"};
    for (int k = 0; k < 9; k++)
        set(tsi(), v, names[k], c[k]);
    double dmu = run_value(tsi(), v, "d_dv_d_muk");
    TL_ASSERT_NEAR(dmu, fd(v, "muk", "dv", 1e-5), 1e-4 * fabs(dmu) + 1e-6);
    double disp = run_value(tsi(), v, "d_dv_d_isp");
    TL_ASSERT_NEAR(disp, fd(v, "isp", "dv", 1e-2), 1e-6 * fabs(disp) + 1e-8);
    double dn0 = run_value(tsi(), v, "d_dv_d_n0");
    TL_ASSERT_NEAR(dn0, fd(v, "n0", "dv", 1e-5), 1e-5 * fabs(dn0) + 1e-6);
}
END_TEST

START_TEST(losses_from_averages)
{
    double v[TL_MAX_PARAMS];
    defaults(tsi(), v);
    set(tsi(), v, "isp", 4000);
    set(tsi(), v, "muk", 0.25);
    set(tsi(), v, "n0", 1.6);
    set(tsi(), v, "theta0", 90);
    set(tsi(), v, "thetak", 0);
    set(tsi(), v, "alpha", 10);
    set(tsi(), v, "rbar", 0.1);
    set(tsi(), v, "pbar", 0.3);
    set(tsi(), v, "cxq", 10);
    set(tsi(), v, "pm", 300);
    set(tsi(), v, "g", 9.5);
    double ideal = 4000 * log(4), tb = 4000 * 0.75 / (1.6 * G0);
    /* the mean of sin(theta) for theta linear from 90 to 0 deg, by Simpson */
    int n = 1000;
    double sum = 0;
    for (int k = 0; k <= 2 * n; k++) {
        double th = (90 - 90.0 * k / (2 * n)) * DEG;
        sum += (k == 0 || k == 2 * n ? 1 : (k % 2 ? 4 : 2)) * sin(th);
    }
    double mean = sum / (6.0 * n);
    TL_ASSERT_NEAR(run_value(tsi(), v, "sin_theta_avg"), mean, 1e-10);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_grav"), 9.5 * mean * tb, 1e-6);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_steer"), (1 - cos(10 * DEG)) * ideal, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_thrust"), 0.03 * ideal, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_aero"), 10.0 / (1.6 * 300) * ideal, 1e-9);
    double dv = ideal * (1 - (1 - cos(10 * DEG)) - 0.03 - 10.0 / 480) - 9.5 * mean * tb;
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv"), dv, 1e-6);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_vertical"), ideal - 9.5 * tb, 1e-9);
}
END_TEST

START_TEST(second_formula_matches_the_ascent_integration)
{
    /* (1.76) against the ascent lab's stage 1 in a flat field, vertical,
     * without drag: two different computations of the same flight */
    const tl_problem *a = tl_problem_find("ascent");
    ck_assert_ptr_nonnull(a);
    double v[TL_MAX_PARAMS], w[TL_MAX_PARAMS];
    defaults(a, v);
    set(a, v, "n01", 1.7);
    set(a, v, "isp1", 4300);
    set(a, v, "muk1", 0.25);
    set(a, v, "gmodel", 2);
    set(a, v, "cx", 0);
    set(a, v, "theta_k1", 90);
    set(a, v, "target", 0);
    set(a, v, "lambda", 0.19);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(a, v, NULL, &r), TL_OK);
    double vk1 = tl_result_find(&r, "V_k1")->value;
    tl_result_free(&r);
    defaults(tsi(), w);
    set(tsi(), w, "isp", 4300);
    set(tsi(), w, "muk", 0.25);
    set(tsi(), w, "n0", 1.7);
    TL_ASSERT_NEAR(run_value(tsi(), w, "dv_vertical"), vk1, 0.1);
    TL_ASSERT_NEAR(run_value(tsi(), w, "dv"), vk1, 0.1);
}
END_TEST

START_TEST(curve_against_mu_k)
{
    double v[TL_MAX_PARAMS];
    defaults(tsi(), v);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(tsi(), v, NULL, &r), TL_OK);
    const tl_series *s = tl_result_series(&r, "estimate");
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_eq(s->nrows, 99);
    int cm = tl_series_col(s, "muk"), cd = tl_series_col(s, "dv_ideal");
    for (size_t k = 0; k < s->nrows; k++) {
        double mu = tl_series_get(s, k, (size_t)cm);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cd), 3300 * log(1 / mu), 1e-9);
    }
    /* the row at mu_k = 0.30 is the summary */
    TL_ASSERT_NEAR(tl_series_get(s, 29, (size_t)cm), 0.3, 1e-12);
    TL_ASSERT_NEAR(tl_series_get(s, 29, (size_t)tl_series_col(s, "dv")),
                   tl_result_find(&r, "dv")->value, 1e-9);
    tl_result_free(&r);
}
END_TEST

START_TEST(a_stage_that_cannot_accelerate_is_refused)
{
    double v[TL_MAX_PARAMS];
    defaults(tsi(), v);
    set(tsi(), v, "n0", 0.9);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(tsi(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "n0 = 0.9") && strstr(r.message, "cannot accelerate"),
                  "%s", r.message);
    tl_result_free(&r);
    set(tsi(), v, "theta0", 20); /* an upper stage flying near the horizontal */
    set(tsi(), v, "thetak", 0);
    set(tsi(), v, "n0", 0.5);
    ck_assert(run_value(tsi(), v, "dv") > 0);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("tsiolkovsky");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, task_1_6_values);
    tcase_add_loop_test(tc, sensitivities_are_derivatives, 0, 3);
    tcase_add_test(tc, losses_from_averages);
    tcase_add_test(tc, second_formula_matches_the_ascent_integration);
    tcase_add_test(tc, curve_against_mu_k);
    tcase_add_test(tc, a_stage_that_cannot_accelerate_is_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
