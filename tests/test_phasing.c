/* phasing (task 2.18) against independent truth: a scheme flown
 * numerically with the ODE layer (the impulse ΔV_Σ/2 applied at A, the
 * phasing orbit propagated for the scheme's time, then the satellite's
 * position compared with A and the companion's phase n t with the shift
 * asked for), the ΔV by vis-viva and Kepler's third law written here, the
 * infeasible lower orbits flagged by their perigee computed here, and
 * refused inputs. */
#include "check_tap.h"

#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem_test.h"

#define MU TL_MU_EARTH
#define RE TL_R_EARTH
#define DEG TL_DEG2RAD

static const tl_problem *ph(void)
{
    return pt_problem("phasing");
}

static int two_body(double t, const double *y, double *yd, void *u)
{
    (void)t, (void)u;
    double r = hypot(y[0], y[1]), k = -MU / (r * r * r);
    yd[0] = y[2], yd[1] = y[3], yd[2] = k * y[0], yd[3] = k * y[1];
    return 0;
}

/* The state after flying from A = (r, 0) with the tangential speed v for
 * the time t. */
static void fly(double r, double v, double t, double y[4])
{
    double y0[4] = {r, 0, 0, v};
    tl_ode_problem prob = {.n = 4, .t0 = 0, .tmax = t, .y0 = y0, .rhs = two_body};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    memcpy(y, rep.y_end, 4 * sizeof y[0]);
}

static const tl_series *schemes(const tl_result *r)
{
    const tl_series *s = tl_result_series(r, "schemes");
    ck_assert_ptr_nonnull(s);
    return s;
}

static double cell(const tl_series *s, size_t row, const char *col)
{
    int c = tl_series_col(s, col);
    ck_assert_msg(c >= 0, "no column %s", col);
    return tl_series_get(s, row, (size_t)c);
}

/* Row k, family higher of the schemes table. */
static size_t row_of(const tl_series *s, int k, int higher)
{
    for (size_t j = 0; j < s->nrows; j++)
        if ((int)cell(s, j, "k") == k && (int)cell(s, j, "higher") == higher)
            return j;
    ck_abort_msg("no scheme k = %d, higher = %d", k, higher);
    return 0;
}

/* Flies scheme row j: after its time the satellite is back at A (the
 * second impulse point) and the companion, which kept the circular
 * speed, is `lead` ahead of it (mod 2 pi). */
static void fly_scheme(const tl_series *s, size_t j, double r, double lead)
{
    double vc = sqrt(MU / r), dv = cell(s, j, "dv"), t = cell(s, j, "time");
    int higher = (int)cell(s, j, "higher");
    double y[4], vph = vc + (higher ? 0.5 : -0.5) * dv, path = vph * t;
    fly(r, vph, t, y);
    /* the integrator's own error grows with the path: 1e-8 of it */
    pt_near(hypot(y[0] - r, y[1]), 0, 1e-8 * path, "back at A after k revolutions");
    pt_near(y[3], vph, 1e-8 * vph, "at A with the phasing speed");
    double companion = remainder(sqrt(MU / (r * r * r)) * t, TL_TWO_PI);
    double sat = atan2(y[1], y[0]);
    pt_near(fabs(remainder(companion - sat - lead, TL_TWO_PI)), 0, 1e-8 * path / r,
            "the phase shift");
}

/* By hand: T_ph from the shift, a from Kepler's third law (2.47), the
 * speed at A by vis-viva, dV = 2 |V_ph - V_c|. */
static double dv_by_hand(double r, double lag, int k, int higher)
{
    double ratio = higher ? 1 + lag / (TL_TWO_PI * k) : 1 - (TL_TWO_PI - lag) / (TL_TWO_PI * k);
    double T = TL_TWO_PI * sqrt(r * r * r / MU) * ratio;
    double a = cbrt(MU * (T / TL_TWO_PI) * (T / TL_TWO_PI));
    return 2 * fabs(sqrt(MU * (2 / r - 1 / a)) - sqrt(MU / r));
}

START_TEST(task_2_18_best_scheme_flown)
{
    double v[TL_MAX_PARAMS];
    pt_task(ph(), "2.18", v);
    tl_result r;
    pt_run_ok(ph(), v, NULL, &r);
    double rc = RE + 329e3;
    const tl_series *s = schemes(&r);
    ck_assert_uint_eq(s->nrows, 20); /* k = 1..10, lower and higher */
    /* every lower orbit of k <= 10 dips below 100 km: the least dV is the
     * higher one of the most revolutions */
    ck_assert_int_eq((int)pt_out(&r, "best_k"), 10);
    ck_assert_str_eq(tl_result_find(&r, "best_orbit")->text, "higher (loses phase)");
    double want = dv_by_hand(rc, TL_PI / 2, 10, 1);
    pt_near(pt_out(&r, "best_dv"), want, 1e-9 * want, "least dV by vis-viva");
    fly_scheme(s, row_of(s, 10, 1), rc, TL_PI / 2);
    fly_scheme(s, row_of(s, 1, 1), rc, TL_PI / 2);
    /* the quickest: one revolution of the higher orbit, T (1 + 1/4) */
    ck_assert_int_eq((int)pt_out(&r, "quick_k"), 1);
    double T = TL_TWO_PI * sqrt(rc * rc * rc / MU);
    pt_near(pt_out(&r, "quick_time"), 1.25 * T, 1e-9 * T, "quickest time");
    tl_result_free(&r);
}
END_TEST

START_TEST(dv_of_every_scheme_by_hand)
{
    double v[TL_MAX_PARAMS];
    pt_task(ph(), "2.18", v);
    pt_set(ph(), v, "nmax", 50);
    tl_result r;
    pt_run_ok(ph(), v, NULL, &r);
    double rc = RE + 329e3, r_atm = RE + 100e3;
    const tl_series *s = schemes(&r);
    ck_assert_uint_eq(s->nrows, 100);
    int nbad = 0;
    for (size_t j = 0; j < s->nrows; j++) {
        int k = (int)cell(s, j, "k"), hi = (int)cell(s, j, "higher");
        double ratio = hi ? 1 + 0.25 / k : 1 - 0.75 / k;
        double a = rc * cbrt(ratio * ratio), other = 2 * a - rc;
        int ok = hi || other >= r_atm;
        ck_assert_msg((int)cell(s, j, "feasible") == ok, "k = %d, higher = %d", k, hi);
        nbad += !ok;
        if (other > 0) {
            double want = dv_by_hand(rc, TL_PI / 2, k, hi);
            pt_near(cell(s, j, "dv"), want, 1e-9 * want, "dV by vis-viva");
            pt_near(cell(s, j, "r_other"), other, 1e-6, "the other apsis");
        } else {
            ck_assert(isnan(cell(s, j, "dv"))); /* no ellipse has A as its apogee */
        }
    }
    pt_near(pt_out(&r, "n_infeasible"), nbad, 0, "infeasible count");
    ck_assert(nbad > 0 && nbad < 50);
    /* a feasible lower scheme, flown: it ends 90 deg behind by gaining 270 */
    fly_scheme(s, row_of(s, 50, 0), rc, TL_PI / 2);
    tl_result_free(&r);
}
END_TEST

START_TEST(ahead_is_behind_by_the_rest)
{
    double v[TL_MAX_PARAMS];
    pt_task(ph(), "2.18", v);
    pt_set(ph(), v, "dir", 1); /* ahead by 60 deg */
    pt_set(ph(), v, "dphi", 60);
    pt_set(ph(), v, "h", 1000);
    tl_result r;
    pt_run_ok(ph(), v, NULL, &r);
    double rc = RE + 1000e3;
    const tl_series *s = schemes(&r);
    pt_near(pt_out(&r, "lag"), 300 * DEG, 1e-12, "ahead by 60 = behind by 300");
    fly_scheme(s, row_of(s, 3, 1), rc, -60 * DEG);
    fly_scheme(s, row_of(s, 4, 0), rc, -60 * DEG);
    pt_near(cell(s, row_of(s, 4, 0), "dv"), dv_by_hand(rc, 300 * DEG, 4, 0), 1e-6,
            "dV by hand");
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double x, const char *msg)
{
    double v[TL_MAX_PARAMS];
    pt_task(ph(), "2.18", v);
    pt_set(ph(), v, name, x);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(ph(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, msg) != NULL, "'%s' lacks '%s'", r.message, msg);
    tl_result_free(&r);
}

START_TEST(bad_inputs_are_refused)
{
    refused("h", 80, "h = 80 km is not above h_atm = 100 km");
    refused("h", 0, "h = 0 is out of range");
    refused("dphi", 0, "dphi = 0 is out of range");
    refused("dphi", 360, "dphi = 360 is out of range");
    refused("nmax", 1, "nmax = 1 is out of range");
    refused("nmax", 51, "nmax = 51 is out of range");
    refused("nmax", 2.5, "nmax = 2.5 is out of range");
}
END_TEST

START_TEST(declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(ph(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(ph(), "2.18"));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("phasing");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, declared);
    tcase_add_test(tc, task_2_18_best_scheme_flown);
    tcase_add_test(tc, dv_of_every_scheme_by_hand);
    tcase_add_test(tc, ahead_is_behind_by_the_rest);
    tcase_add_test(tc, bad_inputs_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
