/* hohmann (section 2.5, task 2.19) against independent truth: the book's
 * printed maximum 15.58 and 0.536 of (2.59) (L1584-L1586), the root of the
 * cubic r̄^3 - 15 r̄^2 - 9 r̄ - 1 = 0 (d(2.59)/dr̄ = 0 squared by hand,
 * solved here by Viète's method), the literature's 11.94 (Vallado,
 * Escobal) and its cubic s^3 - (1 + 2√2) s^2 + s + 1 = 0 in s = √r̄, the
 * transfers by vis-viva speeds written out here, the capture optimum by a
 * brute-force scan, and bad inputs refused with the reason. */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define MU 3.986e14
#define KM 1e3
#define PI 3.14159265358979323846

static const tl_problem *hoh(void)
{
    return pt_problem("hohmann");
}

static double visviva(double r, double a)
{
    return sqrt(MU * (2.0 / r - 1.0 / a));
}

/* Viète: the largest real root of t^3 + b t^2 + c t + d (three real roots). */
static double cubic_largest_root(double b, double c, double d)
{
    double p = c - b * b / 3.0, q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
    double m = 2.0 * sqrt(-p / 3.0);
    return m * cos(acos(3.0 * q / (p * m)) / 3.0) - b / 3.0;
}

/* (2.59) by vis-viva: the two impulses of the Hohmann transfer 1 -> x
 * over the circular speed at 1 (r_н = 1e7 m). */
static double hohmann_visviva(double x)
{
    double r1 = 1e7, r2 = x * r1, a = 0.5 * (r1 + r2);
    return (visviva(r1, a) - visviva(r1, r1) + visviva(r2, r2) - visviva(r2, a))
           / visviva(r1, r1);
}

/* (2.60) by vis-viva: 1 -> x via the apocentre xa. */
static double bielliptic_visviva(double x, double xa)
{
    double r1 = 1e7, r2 = x * r1, ra = xa * r1, a1 = 0.5 * (r1 + ra), a2 = 0.5 * (r2 + ra);
    return (visviva(r1, a1) - visviva(r1, r1) + visviva(ra, a2) - visviva(ra, a1)
            + visviva(r2, a2) - visviva(r2, r2)) / visviva(r1, r1);
}

START_TEST(maximum_and_limit)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(hoh(), v);
    pt_run_ok(hoh(), v, NULL, &r);
    double rmax = pt_out(&r, "rbar_max"), dumax = pt_out(&r, "du_max");
    /* the book's printed values, to the printed precision */
    pt_near(rmax, 15.58, 0.005, "r̄ of the maximum, book L1584");
    pt_near(dumax, 0.536, 0.0005, "Δu of the maximum, book L1584");
    /* to more digits: the root of the cubic */
    double root = cubic_largest_root(-15, -9, -1);
    pt_near(rmax, root, 1e-10, "r̄ of the maximum against the cubic");
    pt_near(dumax, hohmann_visviva(root), 1e-12, "Δu of the maximum by vis-viva");
    pt_near(pt_out(&r, "du_limit"), sqrt(2.0) - 1, 1e-15, "the limit √2 - 1");
    pt_near(pt_out(&r, "du_limit"), 0.414, 0.0005, "the limit, book L1586");
    /* (b) any bi-elliptic beats Hohmann above the same r̄ */
    pt_near(pt_out(&r, "rbar_any"), root, 1e-10, "any bi-elliptic cheaper above");
    /* (a) the bi-parabolic limit: the literature's 11.94 and the cubic in √r̄ */
    double ri = pt_out(&r, "rbar_biparabolic");
    pt_near(ri, 11.94, 0.005, "bi-parabolic cheaper above, literature 11.94");
    double s = 3.5;
    for (int k = 0; k < 60; k++) {
        double b = -(1 + 2 * sqrt(2.0));
        s -= (((s + b) * s + 1) * s + 1) / ((3 * s + 2 * b) * s + 1);
    }
    pt_near(ri, s * s, 1e-10, "bi-parabolic threshold against its cubic");
    tl_result_free(&r);
}
END_TEST

START_TEST(crossing_for_given_apocentre)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    const double as[] = {100, 30, 1000};
    for (size_t i = 0; i < 3; i++) {
        pt_defaults(hoh(), v);
        pt_set(hoh(), v, "rbar_a", as[i]);
        pt_run_ok(hoh(), v, NULL, &r);
        double c = pt_out(&r, "rbar_cross");
        /* equal costs by vis-viva, the bi-elliptic cheaper just above */
        pt_near(bielliptic_visviva(c, as[i]), hohmann_visviva(c), 1e-12, "costs at the crossing");
        ck_assert(bielliptic_visviva(c * 1.01, as[i]) < hohmann_visviva(c * 1.01));
        ck_assert(bielliptic_visviva(c * 0.99, as[i]) > hohmann_visviva(c * 0.99));
        pt_near(pt_out(&r, "du_cross"), hohmann_visviva(c), 1e-12, "Δu at the crossing");
        ck_assert(pt_out(&r, "rbar_biparabolic") < c && c < pt_out(&r, "rbar_any"));
        tl_result_free(&r);
    }
    /* r̄_a below 15.58: no crossing, said so */
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "rbar", 10);
    pt_set(hoh(), v, "rbar_a", 15);
    pt_run_ok(hoh(), v, NULL, &r);
    ck_assert(!tl_result_find(&r, "rbar_cross")->set);
    const tl_summary_item *note = tl_result_find(&r, "cross_note");
    ck_assert(note->set && strstr(note->text, "no crossing"));
    tl_result_free(&r);
}
END_TEST

START_TEST(transfers_against_visviva)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "r_n", 6571);
    pt_set(hoh(), v, "rbar", 6.4165); /* to about GEO */
    pt_set(hoh(), v, "rbar_a", 30);
    pt_run_ok(hoh(), v, NULL, &r);
    double r1 = 6571 * KM, r2 = 6.4165 * r1, ra = 30 * r1, a = 0.5 * (r1 + r2);
    double d1 = visviva(r1, a) - visviva(r1, r1), d2 = visviva(r2, r2) - visviva(r2, a);
    pt_near(pt_out(&r, "dv1_hohmann"), d1, 1e-8, "Hohmann ΔV1");
    pt_near(pt_out(&r, "dv2_hohmann"), d2, 1e-8, "Hohmann ΔV2");
    pt_near(pt_out(&r, "dv_hohmann"), d1 + d2, 1e-8, "Hohmann ΔV_Σ (2.57)");
    pt_near(pt_out(&r, "du_hohmann"), (d1 + d2) / visviva(r1, r1), 1e-13, "(2.58)");
    pt_near(pt_out(&r, "t_hohmann"), PI * sqrt(a * a * a / MU), 1e-6, "Hohmann time");
    double a1 = 0.5 * (r1 + ra), a2 = 0.5 * (r2 + ra);
    double b = visviva(r1, a1) - visviva(r1, r1) + visviva(ra, a2) - visviva(ra, a1)
               + visviva(r2, a2) - visviva(r2, r2);
    pt_near(pt_out(&r, "dv_bielliptic"), b, 1e-8, "bi-elliptic ΔV_Σ");
    pt_near(pt_out(&r, "du_bielliptic"), b / visviva(r1, r1), 1e-13, "(2.60)");
    pt_near(pt_out(&r, "t_bielliptic"),
            PI * (sqrt(a1 * a1 * a1 / MU) + sqrt(a2 * a2 * a2 / MU)), 1e-6,
            "bi-elliptic time");
    /* below 11.94 Hohmann is cheaper */
    ck_assert(pt_out(&r, "bielliptic_cheaper") == 0);
    tl_result_free(&r);
}
END_TEST

START_TEST(series_against_visviva)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "rbar_a", 50); /* the bi-elliptic stops at r̄ = 50 */
    pt_set(hoh(), v, "rbar_span", 1);
    pt_set(hoh(), v, "rbar_span_end", 100);
    pt_set(hoh(), v, "rbar_points", 397);
    pt_set(hoh(), v, "rbar_a_span", 20);
    pt_set(hoh(), v, "rbar_a_span_end", 400);
    pt_set(hoh(), v, "rbar_a_points", 381);
    pt_run_ok(hoh(), v, NULL, &r);
    const tl_series *s = tl_result_series(&r, "costs");
    ck_assert(s && s->nrows == 397);
    int cx = tl_series_col(s, "rbar"), ch = tl_series_col(s, "du_h"),
        cb = tl_series_col(s, "du_be");
    TL_ASSERT_NEAR(tl_series_get(s, 0, (size_t)ch), 0, 1e-16); /* (2.59) at r̄ = 1 */
    TL_ASSERT_NEAR(tl_series_get(s, s->nrows - 1, (size_t)cx), 100, 1e-12);
    for (size_t k = 0; k < s->nrows; k += 7) {
        double x = tl_series_get(s, k, (size_t)cx);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)ch), hohmann_visviva(x), 1e-12);
        if (x <= 50)
            TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cb), bielliptic_visviva(x, 50), 1e-12);
        else
            ck_assert(isnan(tl_series_get(s, k, (size_t)cb)));
    }
    const tl_series *sa = tl_result_series(&r, "bielliptic");
    ck_assert(sa && sa->nrows == 381);
    int ca = tl_series_col(sa, "rbar_a"), cba = tl_series_col(sa, "du_be");
    for (size_t k = 0; k < sa->nrows; k += 11) {
        double xa = tl_series_get(sa, k, (size_t)ca);
        TL_ASSERT_NEAR(tl_series_get(sa, k, (size_t)cba), bielliptic_visviva(20, xa), 1e-12);
    }
    /* at r̄_a = r̄ the bi-elliptic is the Hohmann level of the figure */
    TL_ASSERT_NEAR(tl_series_get(sa, 0, (size_t)cba), pt_out(&r, "du_hohmann"), 1e-15);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_19_capture_by_scan)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_task(hoh(), "2.19", v);
    TL_ASSERT_NEAR(pt_get(hoh(), v, "v_inf"), 3, 0);
    /* a fine capture curve; its least point by brute force */
    pt_set(hoh(), v, "r_cap_span", 6571);
    pt_set(hoh(), v, "r_cap_span_end", 300000);
    pt_set(hoh(), v, "r_cap_points", 100000);
    pt_run_ok(hoh(), v, NULL, &r);
    const tl_series *s = tl_result_series(&r, "capture");
    int cr = tl_series_col(s, "r"), cd = tl_series_col(s, "dv");
    double best = 0, fbest = INFINITY;
    for (size_t k = 0; k < s->nrows; k++) {
        double rr = tl_series_get(s, k, (size_t)cr);
        /* the scan's own ΔV: the energy integral at the pericentre, less circular */
        double f = sqrt(3000.0 * 3000.0 + 2 * MU / rr) - sqrt(MU / rr);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cd), f, 1e-9);
        if (f < fbest) {
            fbest = f;
            best = rr;
        }
    }
    double rc = pt_out(&r, "r_capture");
    pt_near(rc / best, 1, 1e-3, "best radius against the scan");
    pt_near(rc, 2 * MU / 9e6, 1e-6, "r = 2μ/V∞²");
    pt_near(pt_out(&r, "dv_capture"), fbest, 1e-3, "least ΔV against the scan");
    pt_near(pt_out(&r, "dv_capture"), 3000 / sqrt(2.0), 1e-9, "ΔV = V∞/√2");
    pt_near(pt_out(&r, "h_capture"), rc - 6371e3, 1e-6, "its height");
    ck_assert(pt_out(&r, "capture_above_surface") == 1);
    tl_result_free(&r);
    /* 15 km/s: the best radius would be inside the Earth */
    pt_set(hoh(), v, "v_inf", 15);
    pt_run_ok(hoh(), v, NULL, &r);
    ck_assert(pt_out(&r, "capture_above_surface") == 0);
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *v, const char *what)
{
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(hoh(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, what) != NULL, "wanted '%s' in: %s", what, r.message);
    tl_result_free(&r);
}

START_TEST(bad_inputs_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "rbar_a", 10); /* inside the final orbit r̄ = 20 */
    expect_refused(v, "rbar_a = 10");
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "r_n", -6571);
    expect_refused(v, "r_n = -6571 is out of range");
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "rbar_span", 50);
    pt_set(hoh(), v, "rbar_span_end", 2);
    expect_refused(v, "rbar_span = 50..2");
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "v_inf", 0);
    expect_refused(v, "v_inf = 0 is out of range");
    pt_defaults(hoh(), v);
    pt_set(hoh(), v, "rbar", 0.5);
    expect_refused(v, "rbar = 0.5 is out of range");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("hohmann");
    TCase *tc = tcase_create("hohmann");
    tcase_add_test(tc, maximum_and_limit);
    tcase_add_test(tc, crossing_for_given_apocentre);
    tcase_add_test(tc, transfers_against_visviva);
    tcase_add_test(tc, series_against_visviva);
    tcase_add_test(tc, task_2_19_capture_by_scan);
    tcase_add_test(tc, bad_inputs_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
