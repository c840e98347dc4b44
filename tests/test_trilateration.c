/* trilateration (tasks 3.2, 3.10) against independent truth: the
 * distances from the answer to the stations, computed here, against the
 * measured ranges (3.16); known points and velocities whose ranges and
 * range rates are computed here from their definitions; the mirror image
 * of the two roots in the stations' plane, with the plane's normal from a
 * cross product here. */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define KKM 1e6 /* 10^3 km */

static const tl_problem *tri(void)
{
    return pt_problem("trilateration");
}

static double dist(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

static void root_of(const tl_result *r, int which, double U[3])
{
    static const char *const names[2][3] = {{"X", "Y", "Z"}, {"X2", "Y2", "Z2"}};
    for (int k = 0; k < 3; k++)
        U[k] = pt_out(r, names[which][k]);
}

/* Stations p (m) and ranges from the point U (m), into the values v. */
static void set_case(double *v, const double p[3][3], const double U[3])
{
    static const char *const n[3][4] = {
        {"x1", "y1", "z1", "d1"}, {"x2", "y2", "z2", "d2"}, {"x3", "y3", "z3", "d3"}};
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < 3; k++)
            pt_set(tri(), v, n[i][k], p[i][k] / KKM);
        pt_set(tri(), v, n[i][3], dist(U, p[i]) / KKM);
    }
}

START_TEST(task_3_2_ranges_and_both_roots)
{
    static const double p[3][3] = {{4.784e6, 2.762e6, 3.189e6},
                                   {4.231e6, 3.551e6, 3.189e6},
                                   {3.141e6, 3.743e6, 4.100e6}};
    static const double D[3] = {6.123e6, 5.846e6, 5.830e6};
    double v[TL_MAX_PARAMS];
    pt_task(tri(), "3.2", v);
    tl_result r;
    pt_run_ok(tri(), v, NULL, &r);
    double U[3], W[3];
    root_of(&r, 0, U);
    root_of(&r, 1, W);
    for (int i = 0; i < 3; i++) {
        pt_near(dist(U, p[i]), D[i], 1.0, "chosen root: range");
        pt_near(dist(W, p[i]), D[i], 1.0, "other root: range");
    }
    /* the mirror image: U - W along the plane's normal, the midpoint in it */
    double a[3], b[3], n[3], d[3], mid[3];
    for (int k = 0; k < 3; k++)
        a[k] = p[1][k] - p[0][k], b[k] = p[2][k] - p[0][k], d[k] = U[k] - W[k],
        mid[k] = 0.5 * (U[k] + W[k]) - p[0][k];
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    double nn = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double dn = (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nn;
    pt_near(fabs(dn), dist(U, W), 1e-6 * dist(U, W), "roots differ along the normal");
    pt_near((mid[0] * n[0] + mid[1] * n[1] + mid[2] * n[2]) / nn, 0, 1.0, "midpoint in plane");
    /* the stations are on the Earth's surface; the spacecraft above it,
     * its mirror image inside */
    for (int i = 0; i < 3; i++)
        pt_near(sqrt(p[i][0] * p[i][0] + p[i][1] * p[i][1] + p[i][2] * p[i][2]), 6378e3, 1e3,
                "station radius");
    double rU = sqrt(U[0] * U[0] + U[1] * U[1] + U[2] * U[2]);
    double rW = sqrt(W[0] * W[0] + W[1] * W[1] + W[2] * W[2]);
    ck_assert_msg(rU > 6371e3 && rW < 6371e3, "r = %g, r2 = %g", rU, rW);
    pt_near(pt_out(&r, "r"), rU, 1e-6, "r");
    pt_near(pt_out(&r, "resid"), 0, 1.0, "residual");
    ck_assert(strstr(tl_result_find(&r, "choice")->text, "far side") != NULL);
    tl_result_free(&r);
}
END_TEST

/* Known points seen from three stations: geocentric and local frames, a
 * base plane containing the y direction, the special case (3.24). */
START_TEST(known_points_are_recovered)
{
    static const double cases[][4][3] = {
        /* stations (m), then the spacecraft */
        {{6378e3, 0, 0}, {6000e3, 2100e3, 500e3}, {5900e3, 300e3, 2400e3}, {8e6, 1e6, 1e6}},
        {{1e3, 0, 2e3}, {50e3, 0, -10e3}, {-20e3, 0, 40e3}, {100e3, 300e3, 50e3}},
        {{7e6, 1e6, 0}, {7e6, -1e6, 2e6}, {7e6, 3e6, 1e6}, {9e6, 0.5e6, 1e6}},
        {{0, 0, 0}, {30e3, 5e3, 0}, {10e3, -2e3, 40e3}, {2e3, 150e3, 3e3}},
    };
    static const int special[] = {0, 1, 0, 0};
    const double(*c)[3] = cases[_i];
    double v[TL_MAX_PARAMS];
    pt_defaults(tri(), v);
    set_case(v, c, c[3]);
    tl_result r;
    pt_run_ok(tri(), v, NULL, &r);
    double U[3], W[3];
    root_of(&r, 0, U);
    root_of(&r, 1, W);
    pt_near(dist(U, c[3]), 0, 1.0, "the chosen root is the point");
    for (int i = 0; i < 3; i++)
        pt_near(dist(W, c[i]), dist(c[3], c[i]), 1.0, "the mirror root's ranges");
    ck_assert(dist(U, W) > 1e3);
    ck_assert_int_eq(tl_result_find(&r, "special_case")->value != 0, special[_i]);
    if (_i == 2) /* the normal along x: X takes Y's part */
        ck_assert(strncmp(tl_result_find(&r, "unknown")->text, "X", 1) == 0);
    tl_result_free(&r);
}
END_TEST

START_TEST(the_y_up_rule_of_the_book)
{
    /* a local frame with y up, stations on the ground near O: Y > 0 */
    static const double p[3][3] = {{0, 0, 0}, {30e3, 100, 0}, {0, -50, 30e3}};
    static const double U[3] = {10e3, -200e3, 20e3}; /* below: the user says y_up */
    double v[TL_MAX_PARAMS];
    pt_defaults(tri(), v);
    set_case(v, p, U);
    pt_set(tri(), v, "root", 2);
    tl_result r;
    pt_run_ok(tri(), v, NULL, &r);
    ck_assert(pt_out(&r, "Y") > 0);
    ck_assert(pt_out(&r, "Y2") < 0);
    double W[3];
    root_of(&r, 1, W);
    pt_near(dist(W, U), 0, 1.0, "the point below is the other root");
    tl_result_free(&r);
}
END_TEST

START_TEST(velocity_from_range_rates)
{
    static const double cases[][5][3] = {
        /* stations, position (m), velocity (m/s) */
        {{4.784e6, 2.762e6, 3.189e6}, {4.231e6, 3.551e6, 3.189e6},
         {3.141e6, 3.743e6, 4.100e6}, {8e6, 6e6, 5e6}, {-3000, 5500, 1200}},
        {{6378e3, 0, 0}, {6000e3, 2100e3, 500e3}, {5900e3, 300e3, 2400e3}, {8e6, 1e6, 1e6},
         {100, -7200, 300}},
    };
    const double(*c)[3] = cases[_i];
    double v[TL_MAX_PARAMS];
    pt_defaults(tri(), v);
    set_case(v, c, c[3]);
    static const char *const dd[3] = {"dd1", "dd2", "dd3"};
    for (int i = 0; i < 3; i++) { /* Ḋ_i = (U - p_i).V/|U - p_i| */
        double s = 0;
        for (int k = 0; k < 3; k++)
            s += (c[3][k] - c[i][k]) * c[4][k];
        pt_set(tri(), v, dd[i], s / dist(c[3], c[i]) / 1e3);
    }
    pt_set(tri(), v, "velocity", 1);
    tl_result r;
    pt_run_ok(tri(), v, NULL, &r);
    pt_near(pt_out(&r, "Vx"), c[4][0], 1e-3, "Vx");
    pt_near(pt_out(&r, "Vy"), c[4][1], 1e-3, "Vy");
    pt_near(pt_out(&r, "Vz"), c[4][2], 1e-3, "Vz");
    pt_near(pt_out(&r, "V"), sqrt(c[4][0] * c[4][0] + c[4][1] * c[4][1] + c[4][2] * c[4][2]),
            1e-3, "V");
    tl_result_free(&r);
}
END_TEST

START_TEST(task_3_10_preset)
{
    double v[TL_MAX_PARAMS];
    pt_task(tri(), "3.10", v);
    tl_result r;
    pt_run_ok(tri(), v, NULL, &r);
    /* the velocity reproduces the preset's rates along the lines of sight */
    double U[3], V[3] = {pt_out(&r, "Vx"), pt_out(&r, "Vy"), pt_out(&r, "Vz")};
    root_of(&r, 0, U);
    static const double p[3][3] = {{4.784e6, 2.762e6, 3.189e6},
                                   {4.231e6, 3.551e6, 3.189e6},
                                   {3.141e6, 3.743e6, 4.100e6}};
    static const double rates[3] = {1058, 725, -663};
    for (int i = 0; i < 3; i++) {
        double s = 0;
        for (int k = 0; k < 3; k++)
            s += (U[k] - p[i][k]) * V[k];
        pt_near(s / dist(U, p[i]), rates[i], 1e-3, "range rate");
    }
    /* the rates were rounded from about (-4.05, 0, 4.05) km/s */
    pt_near(V[0], -4050, 5, "Vx");
    pt_near(V[1], 0, 5, "Vy");
    pt_near(V[2], 4050, 5, "Vz");
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *v, const char *needle)
{
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(tri(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, needle) != NULL, "%s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_inputs_are_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(tri(), v);
    /* station 3 on the line through 1 and 2 */
    pt_set(tri(), v, "x3", 2 * 4.231 - 4.784);
    pt_set(tri(), v, "y3", 2 * 3.551 - 2.762);
    pt_set(tri(), v, "z3", 3.189);
    expect_refused(v, "stations 1, 2 and 3 are collinear");
    pt_defaults(tri(), v);
    pt_set(tri(), v, "x2", 4.784);
    pt_set(tri(), v, "y2", 2.762);
    expect_refused(v, "stations 1 and 2 coincide");
    pt_defaults(tri(), v);
    pt_set(tri(), v, "d1", 0.1); /* the spheres do not meet */
    expect_refused(v, "no common point");
    pt_defaults(tri(), v);
    pt_set(tri(), v, "d2", 0);
    expect_refused(v, "d2 = 0 is out of range");
    pt_defaults(tri(), v);
    pt_set(tri(), v, "dd1", 1000);
    expect_refused(v, "dd1 = 1000 is out of range");
}
END_TEST

START_TEST(declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(tri(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(tri(), "3.2"));
    ck_assert_ptr_nonnull(tl_problem_preset(tri(), "3.10"));
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("trilateration");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, task_3_2_ranges_and_both_roots);
    tcase_add_loop_test(tc, known_points_are_recovered, 0, 4);
    tcase_add_test(tc, the_y_up_rule_of_the_book);
    tcase_add_loop_test(tc, velocity_from_range_rates, 0, 2);
    tcase_add_test(tc, task_3_10_preset);
    tcase_add_test(tc, bad_inputs_are_refused);
    tcase_add_test(tc, declared);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
