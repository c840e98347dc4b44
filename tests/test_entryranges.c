/* entryranges (task 4.3, Fig. 4.4) against spherical geometry done by
 * hand: the task's data by its preset, the right spherical triangle
 * A'B'K' (cos A'K' = cos A'B' cos B'K', Napier), the 3-D entry lab's own
 * ranges (an equatorial initial plane) and the refusals of a bad geometry.
 * Parameters are set by name (problem_test.h). */
#include "check_tap.h"

#include <string.h>

#include "problem.h"
#include "problem_test.h"

static const double R_EARTH_KM = 6371.0; /* R_З of the book (L3232) */

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double norm3(const double *a)
{
    return sqrt(dot3(a, a));
}

START_TEST(task_4_3_by_its_preset)
{
    const tl_problem *p = pt_problem("entryranges");
    double v[TL_MAX_PARAMS];
    pt_task(p, "4.3", v);
    /* the task's data (L3116-L3118) */
    const double rin[3] = {1936, 3090, 5349}, rk[3] = {0, 3060, 5600};
    const double n[3] = {0, -sqrt(3.0) / 2, 0.5};
    static const char *names[9] = {"rin_x", "rin_y", "rin_z", "rk_x", "rk_y",
                                   "rk_z",  "n_x",   "n_y",   "n_z"};
    for (size_t k = 0; k < 9; k++) {
        double want = k < 3 ? rin[k] : k < 6 ? rk[k - 3] : n[k - 6];
        pt_near(pt_get(p, v, names[k]), want, 1e-15, names[k]);
    }
    tl_result r;
    pt_run_ok(p, v, NULL, &r);
    /* by hand: r_k.n = -3060 sqrt(3)/2 + 5600/2 = 149.97 km, |r_k| = 6381.5
     * km, so the crossrange angle is asin(0.023501): 149.7 km on the
     * surface; the projection (0, 3189.87, 5525.02) km makes 17.40 deg with
     * r_вх: 1934.9 km along the initial plane */
    double side = dot3(rk, n), rkn = norm3(rk);
    pt_near(pt_out(&r, "Lc") / 1e3, R_EARTH_KM * asin(side / rkn), 1e-6, "L_бок, km");
    pt_near(pt_out(&r, "Lc") / 1e3, 149.7, 0.1, "L_бок, km (rounded by hand)");
    double rbar[3] = {rk[0] - side * n[0], rk[1] - side * n[1], rk[2] - side * n[2]};
    double off = dot3(rin, n); /* r_вх is in the plane only to 1.5 km: project it too */
    double rinp[3] = {rin[0] - off * n[0], rin[1] - off * n[1], rin[2] - off * n[2]};
    double dlam = acos(dot3(rinp, rbar) / (norm3(rinp) * norm3(rbar)));
    pt_near(pt_out(&r, "L") / 1e3, R_EARTH_KM * dlam, 1e-6, "L, km");
    pt_near(pt_out(&r, "L") / 1e3, 1934.9, 0.2, "L, km (rounded by hand)");
    /* the right spherical triangle A'B'K' (right angle at B'): Napier's
     * rule cos A'K' = cos A'B' cos B'K', with A'K' the great-circle arc
     * between r_вх and r_k; r_вх lies in the plane only to 2.3e-4 rad, so
     * the rule holds to about that */
    double c = acos(dot3(rin, rk) / (norm3(rin) * rkn));
    pt_near(cos(c), cos(pt_out(&r, "dlambda")) * cos(pt_out(&r, "dpsi")), 2e-4,
            "cos A'K' = cos A'B' cos B'K'");
    pt_near(pt_out(&r, "total"), c, 1e-12, "A'K'");
    pt_near(pt_out(&r, "h_k") / 1e3, rkn - R_EARTH_KM, 1e-9, "h_k, km");
    tl_result_free(&r);
}
END_TEST

/* The lab starts on the equator heading east: its initial plane is the
 * equator (n = z), so the geometry of Fig. 4.4 gives L = λR, L_бок = φR. */
START_TEST(ranges_of_a_lab_trajectory)
{
    const tl_problem *e = pt_problem("entry"), *p = pt_problem("entryranges");
    double v[TL_MAX_PARAMS];
    tl_variants vars;
    tl_error err;
    ck_assert_msg(tl_variants_load(tl_datadir(), e, &vars, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(tl_app_values(e, &vars, (size_t)(1 + _i), v, &err), TL_OK);
    tl_variants_free(&vars);
    tl_result re;
    pt_run_ok(e, v, "accurate", &re);
    double lam = pt_out(&re, "lambda_f"), phi = pt_out(&re, "phi_f"), R = 6371.0 + 9.0;
    double g[TL_MAX_PARAMS];
    pt_defaults(p, g);
    pt_set(p, g, "rin_x", 6491), pt_set(p, g, "rin_y", 0), pt_set(p, g, "rin_z", 0);
    pt_set(p, g, "rk_x", R * cos(phi) * cos(lam));
    pt_set(p, g, "rk_y", R * cos(phi) * sin(lam));
    pt_set(p, g, "rk_z", R * sin(phi));
    pt_set(p, g, "n_x", 0), pt_set(p, g, "n_y", 0), pt_set(p, g, "n_z", 1);
    tl_result r;
    pt_run_ok(p, g, NULL, &r);
    pt_near(pt_out(&r, "L"), pt_out(&re, "L"), 1e-6 * fabs(pt_out(&re, "L")), "L");
    pt_near(pt_out(&r, "Lc"), pt_out(&re, "Lc"), 1e-6 * fabs(pt_out(&re, "Lc")) + 1e-6, "Lc");
    tl_result_free(&re);
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *n, const char *want)
{
    const tl_problem *p = pt_problem("entryranges");
    double v[TL_MAX_PARAMS];
    pt_defaults(p, v);
    pt_set(p, v, "n_x", n[0]), pt_set(p, v, "n_y", n[1]), pt_set(p, v, "n_z", n[2]);
    tl_result r;
    tl_run_opts o = {0};
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, want) != NULL, "%s", r.message);
    tl_result_free(&r);
}

START_TEST(entryranges_refuses_bad_geometry)
{
    const double zero[3] = {0, 0, 0}, x[3] = {1, 0, 0};
    expect_refused(zero, "n = (0, 0, 0): the normal must not be zero");
    expect_refused(x, "r_in is not in the plane normal to n"); /* r_вх far out of x = 0 */
}
END_TEST

START_TEST(one_method_and_the_task_declared)
{
    const tl_problem *p = pt_problem("entryranges");
    size_t n;
    tl_problem_methods(p, &n);
    ck_assert_uint_eq(n, 1);
    ck_assert_uint_eq(p->npresets, 1);
    tl_error err;
    ck_assert_msg(tl_problem_validate(p, &err) == TL_OK, "%s", err.msg);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("entryranges");
    TCase *tc = tcase_create("ranges");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, task_4_3_by_its_preset);
    tcase_add_loop_test(tc, ranges_of_a_lab_trajectory, 0, 20);
    tcase_add_test(tc, entryranges_refuses_bad_geometry);
    tcase_add_test(tc, one_method_and_the_task_declared);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
