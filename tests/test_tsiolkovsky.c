/* tsiolkovsky (tasks 1.5-1.6) against independent truth: the inventory's
 * hand value of task 1.6 (d dV/d mu_k = I (1/n0 - 1/mu_k) = -8800 m/s),
 * central finite differences of the problem itself for the derivatives,
 * Simpson quadrature for the mean of sin(theta(t)), and the ascent lab's
 * ODE integration of a vertical flight in a constant field for (1.76). */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define G0 9.81
#define DEG (3.14159265358979323846 / 180.0)

static const tl_problem *tsi(void)
{
    return pt_problem("tsiolkovsky");
}

static void defaults(const tl_problem *p, double *v)
{
    pt_defaults(p, v);
}

static void set(const tl_problem *p, double *v, const char *name, double x)
{
    pt_set(p, v, name, x);
}

static double run_value(const tl_problem *p, const double *v, const char *name)
{
    tl_result r;
    pt_run_ok(p, v, NULL, &r);
    double x = pt_out(&r, name);
    tl_result_free(&r);
    return x;
}

/* The mean of sin(theta) over [0, 1] for theta linear from th0 to thk
 * (deg), by Simpson's rule on 2n intervals. */
static double simpson_mean_sin(double th0, double thk, int n)
{
    double sum = 0;
    for (int k = 0; k <= 2 * n; k++) {
        double th = (th0 + (thk - th0) * k / (2.0 * n)) * DEG;
        sum += (k == 0 || k == 2 * n ? 1 : (k % 2 ? 4 : 2)) * sin(th);
    }
    return sum / (6.0 * n);
}

START_TEST(task_1_6_values)
{
    double v[TL_MAX_PARAMS];
    pt_task(tsi(), "1.6", v); /* I = 3300 m/s, mu_k = 0.3, n0 = 1.5, vertical */
    double ideal = 3300 * log(1 / 0.3), tb = 3300 * 0.7 / (1.5 * G0);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_ideal"), 3973.1, 0.05); /* inventory */
    TL_ASSERT_NEAR(run_value(tsi(), v, "t_burn"), tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv"), ideal - G0 * tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_vertical"), ideal - G0 * tb, 1e-9);
    TL_ASSERT_NEAR(run_value(tsi(), v, "d_dv_d_muk"), -8800.0, 1e-6);
    /* by hand: 3300 ln(10/3) - 9.81 * 3300 * 0.7/(1.5 * 9.81) = 3973.11 - 1540 */
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv"), 2433.11, 0.005);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_grav"), 1540.0, 1e-9);
}
END_TEST

START_TEST(task_1_5_gravity_loss_only)
{
    /* the stage of task 1.6 with theta linear in time from 90 to 15 deg,
     * only the gravity loss: dV = I ln(1/mu_k) - g int sin(theta) dt */
    double v[TL_MAX_PARAMS];
    pt_task(tsi(), "1.5", v);
    TL_ASSERT_NEAR(pt_get(tsi(), v, "theta0"), 90, 0);
    TL_ASSERT_NEAR(pt_get(tsi(), v, "thetak"), 15, 0);
    double tb = 3300 * 0.7 / (1.5 * G0), mean = simpson_mean_sin(90, 15, 1000);
    /* the mean of sin over the arc in closed form, by hand */
    TL_ASSERT_NEAR(mean, cos(15 * DEG) / (75 * DEG), 1e-12);
    TL_ASSERT_NEAR(run_value(tsi(), v, "sin_theta_avg"), mean, 1e-10);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_grav"), G0 * mean * tb, 1e-6);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_steer"), 0, 0);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_aero"), 0, 0);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv_thrust"), 0, 0);
    TL_ASSERT_NEAR(run_value(tsi(), v, "dv"), 3300 * log(1 / 0.3) - G0 * mean * tb, 1e-6);
    /* flying lower than vertical loses less: 1540 m/s is the vertical loss */
    ck_assert(run_value(tsi(), v, "dv_grav") < 1540.0);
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
    double mean = simpson_mean_sin(90, 0, 1000);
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
    pt_run_ok(a, v, NULL, &r);
    double vk1 = pt_out(&r, "V_k1");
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
    pt_run_ok(tsi(), v, NULL, &r);
    const tl_series *s = tl_result_series(&r, "estimate");
    ck_assert_ptr_nonnull(s);
    /* the default sweep: mu_k = 0.01, 0.02, ..., 0.99 */
    ck_assert_uint_eq(s->nrows, 99);
    int cm = tl_series_col(s, "muk"), cd = tl_series_col(s, "dv_ideal");
    for (size_t k = 0; k < s->nrows; k++) {
        double mu = tl_series_get(s, k, (size_t)cm);
        TL_ASSERT_NEAR(mu, (double)(k + 1) / 100.0, 2e-16);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cd), 3300 * log(1 / mu), 1e-9);
    }
    /* the row at mu_k = 0.30 is the summary */
    TL_ASSERT_NEAR(tl_series_get(s, 29, (size_t)cm), 0.3, 1e-12);
    TL_ASSERT_NEAR(tl_series_get(s, 29, (size_t)tl_series_col(s, "dv")),
                   pt_out(&r, "dv"), 1e-9);
    tl_result_free(&r);
}
END_TEST

START_TEST(the_swept_span_is_the_user_s)
{
    static const double spans[][3] = {
        /* lo, hi, points */
        {0.2, 0.6, 5}, {0.05, 0.95, 200}, {0.3, 0.3, 1}, {0.001, 0.999, 2},
    };
    const double *w = spans[_i];
    const tl_problem *p = tsi();
    int k = tl_param_find(p->params, p->nparams, "muk_span");
    ck_assert_int_ge(k, 0);
    ck_assert_int_eq(p->params[k].kind, TL_PK_INTERVAL);
    ck_assert_int_eq(p->params[k + 1].kind, TL_PK_INTERVAL_END);
    double v[TL_MAX_PARAMS];
    defaults(p, v);
    v[k] = w[0]; /* an interval: lo in its slot, hi in the next */
    v[k + 1] = w[1];
    set(p, v, "muk_points", w[2]);
    tl_result r;
    pt_run_ok(p, v, NULL, &r);
    const tl_series *s = tl_result_series(&r, "estimate");
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_eq(s->nrows, (size_t)w[2]);
    int cm = tl_series_col(s, "muk"), cd = tl_series_col(s, "dv");
    TL_ASSERT_NEAR(tl_series_get(s, 0, (size_t)cm), w[0], 0);
    TL_ASSERT_NEAR(tl_series_get(s, s->nrows - 1, (size_t)cm), w[2] > 1 ? w[1] : w[0], 0);
    for (size_t j = 0; j < s->nrows; j++) {
        double mu = tl_series_get(s, j, (size_t)cm);
        if (s->nrows > 1)
            TL_ASSERT_NEAR(mu, w[0] + (w[1] - w[0]) * (double)j / (double)(s->nrows - 1),
                           1e-15);
        /* the vertical flight of the defaults, (1.76) by hand at each point */
        double tb = 3300 * (1 - mu) / (1.5 * G0);
        TL_ASSERT_NEAR(tl_series_get(s, j, (size_t)cd), 3300 * log(1 / mu) - G0 * tb, 1e-9);
    }
    /* the summary stays at the stage's own mu_k */
    TL_ASSERT_NEAR(pt_out(&r, "muk"), 0.3, 0);
    tl_result_free(&r);
}
END_TEST

START_TEST(a_span_upside_down_is_refused)
{
    const tl_problem *p = tsi();
    int k = tl_param_find(p->params, p->nparams, "muk_span");
    double v[TL_MAX_PARAMS];
    defaults(p, v);
    v[k] = 0.8;
    v[k + 1] = 0.4;
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "muk_span = 0.8..0.4") != NULL, "%s", r.message);
    tl_result_free(&r);
    defaults(p, v);
    v[k + 1] = 1.0; /* mu_k < 1 */
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, NULL, &r), TL_EINVAL);
    tl_result_free(&r);
    defaults(p, v);
    set(p, v, "muk_points", 0);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "muk_points = 0 is out of range") != NULL, "%s",
                  r.message);
    tl_result_free(&r);
}
END_TEST

START_TEST(tasks_are_declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(tsi(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(tsi(), "1.5"));
    ck_assert_ptr_nonnull(tl_problem_preset(tsi(), "1.6"));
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
    tcase_add_test(tc, task_1_5_gravity_loss_only);
    tcase_add_loop_test(tc, the_swept_span_is_the_user_s, 0, 4);
    tcase_add_test(tc, a_span_upside_down_is_refused);
    tcase_add_test(tc, tasks_are_declared);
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
