/* Penalty functions (5.43), (5.58)-(5.59) (optim/penalty.h): the gradient
 * of the phase-point penalty against central differences; a boundary-value
 * problem with a closed-form root (the angle that sends a drag-free
 * projectile at speed V through (X, Y): tan th = (V^2 - sqrt(V^4 - g(g X^2 +
 * 2 Y V^2)))/(g X)) solved by minimising (5.43) with the coordinate descent
 * (5.44) (refining d: the fixed d settles O(d^2) off the root); a linear
 * system's root; the miss bound of a penalty value. */
#include "check_tap.h"

#include <math.h>

#include "optim/penalty.h"

START_TEST(point_penalty_gradient)
{
    const double w[2] = {2.0, 0.5}, z[2] = {1.0, -3.0}, x[4] = {0.3, 7.0, -1.0, 2.5};
    const size_t idx[2] = {2, 0};
    double g[4];
    double P = tl_penalty_point(2, w, z, idx, x, 4, g);
    TL_ASSERT_NEAR(P, 2.0 * 4.0 + 0.5 * 3.3 * 3.3, 1e-12);
    for (size_t k = 0; k < 4; k++) {
        double xp[4], xm[4], e = 1e-6;
        for (size_t i = 0; i < 4; i++)
            xp[i] = xm[i] = x[i];
        xp[k] += e;
        xm[k] -= e;
        double fd = (tl_penalty_point(2, w, z, idx, xp, 4, NULL) -
                     tl_penalty_point(2, w, z, idx, xm, 4, NULL)) / (2 * e);
        TL_ASSERT_NEAR(g[k], fd, 1e-6);
    }
}
END_TEST

static const double G = 9.81, V = 30.0, X = 50.0, Y = 10.0;

static int projectile(void *user, const double *z, double *psi, tl_error *err)
{
    (void)user;
    (void)err;
    double c = cos(z[0]);
    if (fabs(c) < 1e-6)
        return 1;
    psi[0] = X * tan(z[0]) - G * X * X / (2 * V * V * c * c) - Y;
    return 0;
}

START_TEST(bvp_projectile_angle)
{
    const double w = 1.0, d = 0.02, z0 = 0.2;
    tl_cd_opts o = {.n = 1, .d = &d, .eps = 1e-9, .max_iter = 200, .f_ok = INFINITY,
                    .refine = 1e-4};
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_penalty_bvp_minimize(projectile, NULL, 1, &w, &z0, &o, &log, &out, &err),
                     TL_OK);
    double disc = V * V * V * V - G * (G * X * X + 2 * Y * V * V);
    double th = atan((V * V - sqrt(disc)) / (G * X));
    TL_ASSERT_NEAR(out.x[0], th, 1e-6);
    ck_assert(out.converged);
    double psi = NAN;
    projectile(NULL, out.x, &psi, &err);
    ck_assert(fabs(psi) <= tl_penalty_miss_bound(out.f, w) * (1 + 1e-12));
    TL_ASSERT_NEAR(out.violation, fabs(psi), 1e-12);
}
END_TEST

static int linear(void *user, const double *z, double *psi, tl_error *err)
{
    (void)user;
    (void)err;
    psi[0] = z[0] + z[1] - 3.0;
    psi[1] = z[0] - 2.0 * z[1] + 3.0;
    return 0;
}

START_TEST(bvp_linear_root)
{
    const double w[2] = {1.0, 4.0}, d[2] = {0.1, 0.1}, z0[2] = {0, 0};
    tl_cd_opts o = {.n = 2, .d = d, .eps = 1e-10, .max_iter = 2000, .f_ok = INFINITY};
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_penalty_bvp_minimize(linear, NULL, 2, w, z0, &o, &log, &out, &err), TL_OK);
    TL_ASSERT_NEAR(out.x[0], 1.0, 1e-6); /* z0 + z1 = 3, z0 - 2 z1 = -3 */
    TL_ASSERT_NEAR(out.x[1], 2.0, 1e-6);
    ck_assert(out.f < 1e-10);
}
END_TEST

START_TEST(bvp_refuses_too_many_conditions)
{
    double w[20] = {0}, z0 = 0, d = 1;
    tl_cd_opts o = {.n = 1, .d = &d, .eps = 1e-6, .max_iter = 1};
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_penalty_bvp_minimize(linear, NULL, 20, w, &z0, &o, &log, &out, &err),
                     TL_EINVAL);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("penalty");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, point_penalty_gradient);
    tcase_add_test(tc, bvp_projectile_angle);
    tcase_add_test(tc, bvp_linear_root);
    tcase_add_test(tc, bvp_refuses_too_many_conditions);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
