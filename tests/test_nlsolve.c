/* Tests of src/engine/nlsolve.c on systems with known roots (and one
 * without), for both methods. */
#include "nlsolve.h"

#include <string.h>

#include "check_tap.h"

/* x^2 + y^2 = 4, x - y = 0: root (sqrt 2, sqrt 2). */
static int f_circle(const double *x, double *F, void *user)
{
    (void)user;
    F[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
    F[1] = x[0] - x[1];
    return 0;
}

/* Rosenbrock's function as a system: 10 (y - x^2) = 0, 1 - x = 0. */
static int f_rosen(const double *x, double *F, void *user)
{
    (void)user;
    F[0] = 10.0 * (x[1] - x[0] * x[0]);
    F[1] = 1.0 - x[0];
    return 0;
}

/* x^2 + y^2 + 1 = 0, x - y = 0: no real root (||F|| >= 1). */
static int f_noroot(const double *x, double *F, void *user)
{
    (void)user;
    F[0] = x[0] * x[0] + x[1] * x[1] + 1.0;
    F[1] = x[0] - x[1];
    return 0;
}

/* Fails fatally once x leaves [0, 1.2]. */
static int f_fatal(const double *x, double *F, void *user)
{
    if (x[0] > 1.2 || x[0] < 0.0)
        return -1;
    return f_circle(x, F, user);
}

/* x^2 = 4, undefined (recoverable) above x = 3. */
static int f_domain(const double *x, double *F, void *user)
{
    (void)user;
    if (x[0] > 3.0)
        return 1;
    F[0] = x[0] * x[0] - 4.0;
    return 0;
}

/* 16 decoupled equations (i + 1)(x_i - i) + 0.1 (x_i - i)^3 = 0. */
static int f_big(const double *x, double *F, void *user)
{
    (void)user;
    for (int i = 0; i < TL_NL_MAXN; i++) {
        double d = x[i] - i;
        F[i] = (i + 1) * d + 0.1 * d * d * d;
    }
    return 0;
}

/* A launch-like scaling: metres against radians. */
static int f_scaled(const double *x, double *F, void *user)
{
    (void)user;
    F[0] = 2.0e5 * (x[0] - 0.3) + 1.0e4 * (x[1] - 0.01); /* m */
    F[1] = 0.5 * (x[0] - 0.3) - 10.0 * (x[1] - 0.01);    /* rad */
    return 0;
}

typedef struct iters {
    int calls;
    long last_it;
    int sequential;
    double last_norm;
    int stop_at;
} iters;

static int iter_cb(void *ctx, long it, double fnorm, const double *x)
{
    iters *c = ctx;
    (void)x;
    if (it != c->calls)
        c->sequential = 0;
    c->calls++;
    c->last_it = it;
    c->last_norm = fnorm;
    return c->stop_at > 0 && c->calls >= c->stop_at;
}

static tl_nl_opts opts_for(tl_nl_method m)
{
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    o.method = m;
    return o;
}

static const tl_nl_method METHODS[2] = {TL_NL_KINSOL, TL_NL_NEWTON};

START_TEST(test_defaults)
{
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    ck_assert_int_eq(o.method, TL_NL_KINSOL);
    TL_ASSERT_NEAR(o.fnormtol, 1e-10, 0.0);
    TL_ASSERT_NEAR(o.scsteptol, 1e-12, 0.0);
    ck_assert_int_eq(o.max_iter, 200);
    ck_assert(o.iter == NULL && o.xscale == NULL && o.fscale == NULL);
}
END_TEST

START_TEST(test_circle)
{
    tl_nl_problem p = {.n = 2, .f = f_circle};
    iters c = {.sequential = 1};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    tl_error err;
    double x[2] = {1.0, 0.5};
    o.iter = iter_cb;
    o.iter_ctx = &c;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, &err), TL_OK);
    TL_ASSERT_NEAR(x[0], sqrt(2.0), 1e-10);
    TL_ASSERT_NEAR(x[1], sqrt(2.0), 1e-10);
    ck_assert(rep.fnorm <= 1e-10);
    TL_ASSERT_NEAR(fmax(fabs(rep.F[0]), fabs(rep.F[1])), rep.fnorm, 0.0);
    ck_assert_int_ge(rep.iterations, 3);
    ck_assert_int_le(rep.iterations, 10);
    ck_assert_int_ge(rep.nfev, 3 * rep.iterations);
    /* iterations 0 (the guess) .. N, in order, the last one the result */
    ck_assert(c.sequential);
    ck_assert_int_eq(c.calls, rep.iterations + 1);
    ck_assert_int_eq(c.last_it, rep.iterations);
    TL_ASSERT_NEAR(c.last_norm, rep.fnorm, 0.0);
    ck_assert_str_eq(rep.reason, _i == 0 ? "KIN_SUCCESS" : "NEWTON_SUCCESS");
}
END_TEST

START_TEST(test_rosenbrock)
{
    tl_nl_problem p = {.n = 2, .f = f_rosen};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    double x[2] = {-1.2, 1.0};
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, NULL), TL_OK);
    TL_ASSERT_NEAR(x[0], 1.0, 1e-10);
    TL_ASSERT_NEAR(x[1], 1.0, 1e-10);
    ck_assert(rep.fnorm <= 1e-10);
}
END_TEST

START_TEST(test_no_root)
{
    tl_nl_problem p = {.n = 2, .f = f_noroot};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    tl_error err;
    double x[2] = {1.0, 0.5};
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, &err), TL_ENOCONV);
    ck_assert_int_eq(err.code, TL_ENOCONV);
    ck_assert(strlen(rep.reason) > 4);
    ck_assert_msg(strstr(err.msg, rep.reason) != NULL, "message: %s",
                  err.msg);
    ck_assert_msg(strstr(err.msg, "best x") != NULL, "message: %s", err.msg);
    /* the best point: finite, ||F|| >= 1, and F matches x */
    ck_assert(isfinite(x[0]) && isfinite(x[1]));
    ck_assert(rep.fnorm >= 1.0);
    TL_ASSERT_NEAR(rep.F[0], x[0] * x[0] + x[1] * x[1] + 1.0, 0.0);
    TL_ASSERT_NEAR(rep.fnorm, fmax(fabs(rep.F[0]), fabs(rep.F[1])), 0.0);
    ck_assert(rep.fnorm < 1.0 + 1.25); /* better than the guess */
}
END_TEST

START_TEST(test_max_iter)
{
    tl_nl_problem p = {.n = 2, .f = f_rosen};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    tl_error err;
    double x[2] = {-1.2, 1.0};
    o.max_iter = 1;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, &err), TL_ENOCONV);
    ck_assert_str_eq(rep.reason, _i == 0 ? "KIN_MAXITER_REACHED"
                                         : "NEWTON_MAXITER_REACHED");
    ck_assert_int_eq(rep.iterations, 1);
}
END_TEST

START_TEST(test_cancel)
{
    tl_nl_problem p = {.n = 2, .f = f_rosen};
    iters c = {.sequential = 1, .stop_at = 2};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_error err;
    double x[2] = {-1.2, 1.0};
    o.iter = iter_cb;
    o.iter_ctx = &c;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, NULL, &err), TL_ECANCEL);
    ck_assert_int_eq(c.calls, 2);
    ck_assert_ptr_nonnull(strstr(err.msg, "iteration 1"));
}
END_TEST

START_TEST(test_fatal)
{
    tl_nl_problem p = {.n = 2, .f = f_fatal};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    tl_error err;
    double x[2] = {0.1, 0.1}; /* the first Newton step leaves [0, 1.2] */
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, &err), TL_ESOLVER);
    ck_assert_msg(strstr(err.msg, "function failed at x = ") != NULL,
                  "message: %s", err.msg);
}
END_TEST

START_TEST(test_domain)
{
    tl_nl_problem p = {.n = 1, .f = f_domain};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    tl_error err;
    double x[1] = {0.5}; /* the full Newton step lands at 4.25 */
    tl_status s = tl_nl_solve(&p, x, &o, &rep, &err);
    ck_assert_msg(s == TL_OK, "%s: %s", tl_status_name(s), err.msg);
    TL_ASSERT_NEAR(x[0], 2.0, 1e-10);
}
END_TEST

START_TEST(test_sixteen)
{
    tl_nl_problem p = {.n = TL_NL_MAXN, .f = f_big};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    double x[TL_NL_MAXN] = {0};
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, NULL), TL_OK);
    for (int i = 0; i < TL_NL_MAXN; i++)
        TL_ASSERT_NEAR(x[i], i, 1e-10);
}
END_TEST

START_TEST(test_scaled)
{
    static const double fscale[2] = {1e-3, 1.0}; /* km, rad */
    static const double xscale[2] = {1.0, 10.0};
    tl_nl_problem p = {.n = 2, .f = f_scaled};
    tl_nl_opts o = opts_for(METHODS[_i]);
    tl_nl_report rep;
    double x[2] = {0.0, 0.0};
    o.fscale = fscale;
    o.xscale = xscale;
    o.fnormtol = 1e-9;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, &rep, NULL), TL_OK);
    TL_ASSERT_NEAR(x[0], 0.3, 1e-11);
    TL_ASSERT_NEAR(x[1], 0.01, 1e-11);
    ck_assert(fabs(rep.F[0]) * 1e-3 <= 1e-9);
}
END_TEST

START_TEST(test_invalid)
{
    tl_nl_problem p = {.n = 0, .f = f_circle};
    tl_nl_opts o = opts_for(TL_NL_KINSOL);
    tl_error err;
    double x[TL_NL_MAXN + 1] = {1.0, 0.5};
    static const double bad[2] = {1.0, 0.0};
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, NULL, &err), TL_EINVAL);
    p.n = TL_NL_MAXN + 1;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, NULL, &err), TL_EINVAL);
    p.n = 2;
    o.fnormtol = 0.0;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, NULL, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "fnormtol"));
    o = opts_for(TL_NL_NEWTON);
    o.fscale = bad;
    ck_assert_int_eq(tl_nl_solve(&p, x, &o, NULL, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "fscale[1]"));
    ck_assert_int_eq(tl_nl_solve(&p, NULL, NULL, NULL, &err), TL_EINVAL);
    /* NULL opts: the defaults */
    ck_assert_int_eq(tl_nl_solve(&p, x, NULL, NULL, &err), TL_OK);
    TL_ASSERT_NEAR(x[0], sqrt(2.0), 1e-10);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("nlsolve");
    TCase *c = tcase_create("core");
    tcase_add_test(c, test_defaults);
    /* each loop test runs with _i = 0 (KINSOL) and 1 (own Newton) */
    tcase_add_loop_test(c, test_circle, 0, 2);
    tcase_add_loop_test(c, test_rosenbrock, 0, 2);
    tcase_add_loop_test(c, test_no_root, 0, 2);
    tcase_add_loop_test(c, test_max_iter, 0, 2);
    tcase_add_loop_test(c, test_cancel, 0, 2);
    tcase_add_loop_test(c, test_fatal, 0, 2);
    tcase_add_loop_test(c, test_domain, 0, 2);
    tcase_add_loop_test(c, test_sixteen, 0, 2);
    tcase_add_loop_test(c, test_scaled, 0, 2);
    tcase_add_test(c, test_invalid);
    suite_add_tcase(s, c);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
