/* Tests of src/engine/optim/shooting.c on boundary-value problems with
 * analytic solutions, and on ones without a solution. */
#include "optim/shooting.h"

#include <string.h>

#include "check_tap.h"

#define NSTEP 400

/* RK4 of y'' = g(y, y') from t = 0 to 1 with y(0) = y0, y'(0) = z. */
typedef double (*accel_fn)(double y, double yp);

static void rk4(accel_fn g, double y0, double z, double T, double *y1, double *yp1)
{
    double y = y0, p = z, h = T / NSTEP;
    for (int i = 0; i < NSTEP; i++) {
        double k1y = p, k1p = g(y, p);
        double k2y = p + 0.5 * h * k1p, k2p = g(y + 0.5 * h * k1y, p + 0.5 * h * k1p);
        double k3y = p + 0.5 * h * k2p, k3p = g(y + 0.5 * h * k2y, p + 0.5 * h * k2p);
        double k4y = p + h * k3p, k4p = g(y + h * k3y, p + h * k3p);
        y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
        p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    }
    *y1 = y;
    *yp1 = p;
}

/* y'' = 3/2 y^2, y(0) = 4, y(1) = 1: y = 4/(1 + t)^2, y'(0) = -8. */
static double g_quad(double y, double yp)
{
    (void)yp;
    return 1.5 * y * y;
}

static int psi_quad(const double *z, double *psi, void *user)
{
    double y1, yp1;
    (void)user;
    rk4(g_quad, 4.0, z[0], 1.0, &y1, &yp1);
    psi[0] = y1 - 1.0;
    return 0;
}

/* Two unknowns, as for initial adjoints: y'' = -y on [0, 1] with y(0) = a,
 * y'(0) = b unknown and y(1) = 1, y'(1) = 0: y = cos(t - 1),
 * a = cos 1, b = sin 1. */
static double g_osc(double y, double yp)
{
    (void)yp;
    return -y;
}

static int psi_osc(const double *z, double *psi, void *user)
{
    double y1, yp1;
    (void)user;
    rk4(g_osc, z[0], z[1], 1.0, &y1, &yp1);
    psi[0] = y1 - 1.0;
    psi[1] = yp1;
    return 0;
}

/* No solution: y'' = -y, y(0) = 0, y(pi) = 1 (every y = c sin t ends at 0):
 * Psi does not depend on z, the Jacobian is singular. */
static int psi_resonant(const double *z, double *psi, void *user)
{
    double y1, yp1;
    (void)user;
    rk4(g_osc, 0.0, z[0], 3.14159265358979323846, &y1, &yp1);
    psi[0] = y1 - 1.0;
    return 0;
}

/* No root: Psi = (z^2 + 1, z - 3) never vanishes; undefined above z = 10. */
static int psi_noroot(const double *z, double *psi, void *user)
{
    (void)user;
    if (z[0] > 10.0)
        return 1;
    psi[0] = z[0] * z[0] + 1.0;
    psi[1] = z[1] - 3.0;
    return 0;
}

static const tl_shoot_method METHODS[] = {TL_SHOOT_NEWTON, TL_SHOOT_KINSOL, TL_SHOOT_LM};

START_TEST(test_quadratic_bvp)
{
    tl_shoot_opts o;
    tl_shoot_report rep;
    tl_error err;
    tl_shoot_opts_default(&o);
    o.method = METHODS[_i];
    o.tol = 1e-11;
    double z[1] = {-5.0};
    tl_status st = tl_shoot_solve(1, psi_quad, NULL, z, &o, NULL, &rep, &err);
    ck_assert_msg(st == TL_OK, "method %d: %s", _i, err.msg);
    ck_assert(rep.converged);
    /* the analytic y'(0) = -8, to the RK4 truncation error */
    TL_ASSERT_NEAR(z[0], -8.0, 1e-6);
    ck_assert(rep.psinorm <= 1e-11);
    ck_assert_str_eq(rep.reason, "converged");
}
END_TEST

START_TEST(test_two_unknowns_logged)
{
    tl_series *h = tl_series_new("history", tl_iterlog_cols, TL_IL_N);
    tl_iterlog log;
    tl_iterlog_init(&log, h, NULL, NULL, NULL, NULL);
    tl_shoot_opts o;
    tl_shoot_report rep;
    tl_error err;
    tl_shoot_opts_default(&o);
    o.method = METHODS[_i];
    double z[2] = {0.0, 0.0};
    ck_assert_int_eq(tl_shoot_solve(2, psi_osc, NULL, z, &o, &log, &rep, &err), TL_OK);
    TL_ASSERT_NEAR(z[0], cos(1.0), 1e-9);
    TL_ASSERT_NEAR(z[1], sin(1.0), 1e-9);
    /* one row per iterate, the start first; the functional falls to ~0 and
     * the last row is the best */
    ck_assert(h->nrows >= 2);
    ck_assert_int_eq((long)h->nrows, log.iter);
    ck_assert_int_eq((long)h->nrows, rep.iterations + 1);
    ck_assert(isnan(tl_series_get(h, 0, TL_IL_STEP)));
    TL_ASSERT_NEAR(tl_series_get(h, 0, TL_IL_FUNCTIONAL), 1.0, 1e-12); /* Psi(0) = (-1, 0) */
    ck_assert(tl_series_get(h, h->nrows - 1, TL_IL_FUNCTIONAL) < 1e-9);
    ck_assert(tl_series_get(h, h->nrows - 1, TL_IL_STEP) >= 0.0);
    ck_assert_int_eq(log.best_iter, (long)h->nrows - 1);
    tl_series_free(h);
}
END_TEST

START_TEST(test_singular_fails_cleanly)
{
    tl_shoot_opts o;
    tl_shoot_report rep;
    tl_error err;
    tl_shoot_opts_default(&o);
    o.method = METHODS[_i];
    double z[1] = {0.3};
    ck_assert_int_eq(tl_shoot_solve(1, psi_resonant, NULL, z, &o, NULL, &rep, &err),
                     TL_ENOCONV);
    ck_assert(!rep.converged);
    ck_assert(isfinite(z[0]));
    TL_ASSERT_NEAR(rep.psinorm, 1.0, 1e-6); /* |y(pi) - 1| = 1 whatever z */
    ck_assert_msg(strstr(err.msg, "shooting") != NULL, "message: %s", err.msg);
}
END_TEST

START_TEST(test_no_root_keeps_best)
{
    tl_shoot_opts o;
    tl_shoot_report rep;
    tl_error err;
    tl_shoot_opts_default(&o);
    o.method = METHODS[_i];
    double z[2] = {2.0, 0.0};
    ck_assert_int_eq(tl_shoot_solve(2, psi_noroot, NULL, z, &o, NULL, &rep, &err),
                     TL_ENOCONV);
    ck_assert(!rep.converged);
    /* better than the guess (||Psi|| = 5 there), never below the bound 1 */
    ck_assert(rep.psinorm < 5.0 && rep.psinorm >= 1.0);
    TL_ASSERT_NEAR(rep.psi[0], z[0] * z[0] + 1.0, 0.0);
    ck_assert(strlen(err.msg) > 10);
}
END_TEST

typedef struct stopper {
    long stop_at, calls;
} stopper;

static int iterate_stop(void *ctx, const tl_iter_info *it)
{
    stopper *s = ctx;
    s->calls++;
    return it->iteration >= s->stop_at;
}

START_TEST(test_user_stop_keeps_best)
{
    /* the quadratic BVP from far away: several iterates, stopped at the 2nd */
    stopper st = {.stop_at = 1};
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, &st, iterate_stop, NULL);
    tl_shoot_opts o;
    tl_shoot_report rep;
    tl_error err;
    tl_shoot_opts_default(&o);
    double z[1] = {0.0};
    double psi0[1];
    psi_quad(z, psi0, NULL);
    ck_assert_int_eq(tl_shoot_solve(1, psi_quad, NULL, z, &o, &log, &rep, &err), TL_ECANCEL);
    ck_assert_int_eq(st.calls, 2);
    ck_assert(tl_iterlog_user_stopped(&log));
    /* the best of the two iterates is kept: better than the start */
    ck_assert(rep.psinorm < fabs(psi0[0]));
    double psi[1];
    psi_quad(z, psi, NULL);
    TL_ASSERT_NEAR(fabs(psi[0]), rep.psinorm, 0.0);
}
END_TEST

START_TEST(test_bad_arguments)
{
    tl_shoot_opts o;
    tl_error err;
    tl_shoot_opts_default(&o);
    double z[8] = {0};
    ck_assert_int_eq(tl_shoot_solve(0, psi_quad, NULL, z, &o, NULL, NULL, &err), TL_EINVAL);
    ck_assert_int_eq(tl_shoot_solve(TL_SHOOT_MAXN + 1, psi_quad, NULL, z, &o, NULL, NULL, &err),
                     TL_EINVAL);
    z[0] = 11.0; /* psi_noroot is undefined there */
    ck_assert_int_eq(tl_shoot_solve(2, psi_noroot, NULL, z, &o, NULL, NULL, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "undefined") != NULL, "message: %s", err.msg);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("shooting");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, test_quadratic_bvp, 0, 3);
    tcase_add_loop_test(tc, test_two_unknowns_logged, 0, 3);
    tcase_add_loop_test(tc, test_singular_fails_cleanly, 0, 3);
    tcase_add_loop_test(tc, test_no_root_keeps_best, 0, 3);
    tcase_add_test(tc, test_user_stop_keeps_best);
    tcase_add_test(tc, test_bad_arguments);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
