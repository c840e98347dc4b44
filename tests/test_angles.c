/* angles (sections 3.4-3.5, tasks 3.3-3.8) against independent truth: a
 * known point C, its directions from two stations computed here (azimuth
 * and elevation of the vector O_iC), recovered by each formula away from
 * its singular case; the singular cases refused with the reason; task
 * 3.7 against the spherical-trigonometry formulas of a geostationary
 * satellite's look angles; the velocity of (3.47)-(3.50) and of task 3.8
 * against a velocity built here by differencing the position in time. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "constants.h"
#include "problem_test.h"

static const tl_problem *ang(void)
{
    return pt_problem("angles");
}

/* Azimuth (from x north towards z east) and elevation of the vector v in
 * a frame with x north, y up, z east, in deg. */
static void look(const double v[3], double *az, double *el)
{
    *az = atan2(v[2], v[0]) / TL_DEG2RAD;
    *el = atan2(v[1], hypot(v[0], v[2])) / TL_DEG2RAD;
}

/* The parameters for a point C (km) seen from O1 = 0 and O2 = (0, 0, B). */
static void two_stations(const double C[3], double B, const char *what, double *v)
{
    double a1, g1, a2, g2, w[3] = {C[0], C[1], C[2] - B};
    look(C, &a1, &g1);
    look(w, &a2, &g2);
    pt_defaults(ang(), v);
    const tl_param_def *d = &ang()->params[tl_param_find(ang()->params, ang()->nparams, "what")];
    for (size_t i = 0; i < d->noptions; i++)
        if (strcmp(d->options[i].name, what) == 0)
            pt_set(ang(), v, "what", d->options[i].value);
    pt_set(ang(), v, "B", B);
    pt_set(ang(), v, "a1", a1);
    pt_set(ang(), v, "g1", g1);
    pt_set(ang(), v, "a2", a2);
    pt_set(ang(), v, "g2", g2);
}

static void expect_point(const tl_result *r, const double C[3], const char *what)
{
    char m[64];
    snprintf(m, sizeof m, "%s X1", what);
    pt_near(pt_out(r, "X1"), C[0] * 1e3, 1e-6, m);
    snprintf(m, sizeof m, "%s Y1", what);
    pt_near(pt_out(r, "Y1"), C[1] * 1e3, 1e-6, m);
    snprintf(m, sizeof m, "%s Z1", what);
    pt_near(pt_out(r, "Z1"), C[2] * 1e3, 1e-6, m);
    pt_near(pt_out(r, "miss"), 0, 1e-6, "miss");
}

static const double points[][3] = {
    {300, 200, 50}, {-500, 800, 420}, {1200, 40, -300}, {50, 3000, 10}, {-80, 150, 900},
};

/* Each formula recovers every point off its singular case. */
START_TEST(formulas_recover_known_points)
{
    const double *C = points[_i];
    const char *what[] = {"hproj", "vproj"};
    for (int k = 0; k < 2; k++) {
        double v[TL_MAX_PARAMS];
        two_stations(C, 100, what[k], v);
        tl_result r;
        pt_run_ok(ang(), v, NULL, &r);
        expect_point(&r, C, what[k]);
        tl_result_free(&r);
    }
    /* the cone: one of the two signs gives C; with the other sign the
     * point (if in front) is on the same cone, i.e. has the same m2 */
    double v[TL_MAX_PARAMS], w[3] = {C[0], C[1], C[2] - 100}, found = 0;
    for (int root = 0; root < 2; root++) {
        two_stations(C, 100, "vcone", v);
        pt_set(ang(), v, "root", root);
        tl_result r;
        tl_result_init(&r);
        tl_run_opts o = {0};
        if (tl_problem_run(ang(), v, &o, &r) == TL_OK) {
            double P[3] = {pt_out(&r, "X1"), pt_out(&r, "Y1"), pt_out(&r, "Z1") - 100e3};
            double m2 = P[1] / sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]);
            pt_near(m2, w[1] / sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), 1e-9, "cone m2");
            if (fabs(pt_out(&r, "X1") - C[0] * 1e3) < 1e-6 &&
                fabs(pt_out(&r, "Y1") - C[1] * 1e3) < 1e-6 &&
                fabs(pt_out(&r, "Z1") - C[2] * 1e3) < 1e-6)
                found = 1;
        }
        tl_result_free(&r);
    }
    ck_assert_msg(found, "point %d: neither root of (3.40) gives C", _i);
}
END_TEST

static void expect_refused(const double *v, const char *part)
{
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(ang(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, part) != NULL, "message \"%s\" lacks \"%s\"", r.message,
                  part);
    tl_result_free(&r);
}

START_TEST(singular_cases_refused)
{
    double v[TL_MAX_PARAMS];
    /* C in the vertical base plane x = 0: l1 = l2 = 0 */
    const double Cv[3] = {0, 300, 200};
    two_stations(Cv, 100, "hproj", v);
    expect_refused(v, "l1 = l2 = 0");
    two_stations(Cv, 100, "vproj", v); /* the other formula still works there */
    tl_result r;
    pt_run_ok(ang(), v, NULL, &r);
    expect_point(&r, Cv, "vproj in the vertical plane");
    tl_result_free(&r);
    /* C in the horizontal base plane y = 0: m1 = m2 = 0 */
    const double Ch[3] = {300, 0, 200};
    two_stations(Ch, 100, "vproj", v);
    expect_refused(v, "m1 = m2 = 0");
    two_stations(Ch, 100, "hproj", v);
    pt_run_ok(ang(), v, NULL, &r);
    expect_point(&r, Ch, "hproj in the horizontal plane");
    tl_result_free(&r);
    two_stations(Ch, 100, "vcone", v);
    expect_refused(v, "m1 and m2");
    /* parallel lines of sight: no intersection */
    two_stations(points[0], 100, "hproj", v);
    pt_set(ang(), v, "a2", pt_get(ang(), v, "a1"));
    pt_set(ang(), v, "g2", pt_get(ang(), v, "g1"));
    expect_refused(v, "parallel");
    /* the cone missed: station 2 sees much higher than the line can reach */
    two_stations(points[2], 100, "vcone", v);
    pt_set(ang(), v, "g2", 80);
    expect_refused(v, "misses the cone");
    /* m1 = m2: the minus root is at infinity */
    two_stations(points[0], 100, "vcone", v);
    pt_set(ang(), v, "root", 1);
    expect_refused(v, "take the other root");
    /* task 3.8 on the horizon, and not a direction */
    pt_defaults(ang(), v);
    pt_set(ang(), v, "what", 5);
    pt_set(ang(), v, "l", 0.6);
    pt_set(ang(), v, "n", 0.8);
    expect_refused(v, "m = 0");
    pt_set(ang(), v, "n", 0.9);
    expect_refused(v, "is not a direction");
}
END_TEST

/* Task 3.7: look angles of a geostationary satellite at longitude 45 deg
 * from 45N 60E (spherical Earth): the central angle psi, cos psi =
 * cos phi cos dlambda; tan gamma = (cos psi - R/r) / sin psi; azimuth
 * from the spherical triangle, atan2(sin dl, -sin phi cos dl). */
START_TEST(task_3_7_against_spherical_trigonometry)
{
    double v[TL_MAX_PARAMS];
    pt_task(ang(), "3.7", v);
    tl_result r;
    pt_run_ok(ang(), v, NULL, &r);
    double phi = 45 * TL_DEG2RAD, dl = (45 - 60) * TL_DEG2RAD, R = 6371.0, rs = 42164.0;
    double cpsi = cos(phi) * cos(dl), spsi = sqrt(1 - cpsi * cpsi);
    double el = atan2(cpsi - R / rs, spsi), az = atan2(sin(dl), -sin(phi) * cos(dl));
    if (az < 0)
        az += 2 * TL_PI;
    pt_near(pt_out(&r, "elevation"), el, 1e-12, "elevation");
    pt_near(pt_out(&r, "azimuth"), az, 1e-12, "azimuth");
    /* (3.41) */
    pt_near(pt_out(&r, "l1"), cos(el) * cos(az), 1e-12, "l");
    pt_near(pt_out(&r, "m1"), sin(el), 1e-12, "m");
    pt_near(pt_out(&r, "n1"), cos(el) * sin(az), 1e-12, "n");
    /* the range by the law of cosines */
    pt_near(pt_out(&r, "D1"), sqrt(R * R + rs * rs - 2 * R * rs * cpsi) * 1e3, 1e-6, "D");
    ck_assert(pt_out(&r, "visible") == 1);
    printf("# task 3.7: azimuth %.4f deg, elevation %.4f deg, D %.1f km\n", az / TL_DEG2RAD,
           el / TL_DEG2RAD, pt_out(&r, "D1") / 1e3);
    tl_result_free(&r);
}
END_TEST

/* A moving point: C(t) = C0 + V t (km, km/s); its D, D', alpha, gamma and
 * their rates by central differences of the angles computed here. */
START_TEST(velocity_from_one_station)
{
    const double C0[3] = {800, 600, -300}, V[3] = {-2.5, 1.2, 6.8}, h = 1e-3;
    double az[2], el[2], D[2], l[2], n[2];
    for (int s = 0; s < 2; s++) {
        double t = s ? h : -h, c[3];
        for (int k = 0; k < 3; k++)
            c[k] = C0[k] + V[k] * t;
        look(c, &az[s], &el[s]);
        D[s] = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        l[s] = c[0] / D[s];
        n[s] = c[2] / D[s];
    }
    double a0, g0, D0 = sqrt(C0[0] * C0[0] + C0[1] * C0[1] + C0[2] * C0[2]);
    look(C0, &a0, &g0);
    double v[TL_MAX_PARAMS];
    pt_defaults(ang(), v);
    pt_set(ang(), v, "what", 4);
    pt_set(ang(), v, "D", D0);
    pt_set(ang(), v, "Ddot", (D[1] - D[0]) / (2 * h));
    pt_set(ang(), v, "a1", a0);
    pt_set(ang(), v, "g1", g0);
    pt_set(ang(), v, "adot", (az[1] - az[0]) / (2 * h));
    pt_set(ang(), v, "gdot", (el[1] - el[0]) / (2 * h));
    tl_result r;
    pt_run_ok(ang(), v, NULL, &r);
    /* central differences with h = 1 ms: error ~ h^2 */
    pt_near(pt_out(&r, "Vx"), V[0] * 1e3, 1e-3, "Vx (3.50)");
    pt_near(pt_out(&r, "Vy"), V[1] * 1e3, 1e-3, "Vy (3.50)");
    pt_near(pt_out(&r, "Vz"), V[2] * 1e3, 1e-3, "Vz (3.50)");
    tl_result_free(&r);
    /* task 3.8: D, D', l, n, l', n' */
    pt_defaults(ang(), v);
    pt_set(ang(), v, "what", 5);
    pt_set(ang(), v, "D", D0);
    pt_set(ang(), v, "Ddot", (D[1] - D[0]) / (2 * h));
    pt_set(ang(), v, "l", C0[0] / D0);
    pt_set(ang(), v, "n", C0[2] / D0);
    pt_set(ang(), v, "ldot", (l[1] - l[0]) / (2 * h));
    pt_set(ang(), v, "ndot", (n[1] - n[0]) / (2 * h));
    pt_run_ok(ang(), v, NULL, &r);
    pt_near(pt_out(&r, "Vx"), V[0] * 1e3, 1e-3, "Vx (3.8)");
    pt_near(pt_out(&r, "Vy"), V[1] * 1e3, 1e-3, "Vy (3.8)");
    pt_near(pt_out(&r, "Vz"), V[2] * 1e3, 1e-3, "Vz (3.8)");
    pt_near(pt_out(&r, "Y1"), C0[1] * 1e3, 1e-6, "Y (3.8)");
    tl_result_free(&r);
}
END_TEST

/* The defaults (the point (300, 200, 50) km, angles to 4 decimals) run in
 * every mode, and the lines miss by metres only. */
START_TEST(every_mode_runs)
{
    double v[TL_MAX_PARAMS];
    for (int w = 0; w < 6; w++) {
        pt_defaults(ang(), v);
        pt_set(ang(), v, "what", w);
        tl_result r;
        pt_run_ok(ang(), v, NULL, &r);
        ck_assert(r.nseries == 2);
        if (w < 3) {
            ck_assert(pt_out(&r, "miss") < 20.0);
            pt_near(pt_out(&r, "X1"), 300e3, 50, "default X1");
        }
        tl_result_free(&r);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("angles");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, formulas_recover_known_points, 0, 5);
    tcase_add_test(tc, singular_cases_refused);
    tcase_add_test(tc, task_3_7_against_spherical_trigonometry);
    tcase_add_test(tc, velocity_from_one_station);
    tcase_add_test(tc, every_mode_runs);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
