/* The parabolic coordinate descent (5.44) of optim/coord_descent against
 * facts that do not depend on it: the vertex of a parabola through three
 * of its points is its minimum, exactly; a separable quadratic is
 * minimised in one sweep; the descent never increases F and crawls to the
 * minimum of a Rosenbrock-like valley; a restart leaves a local minimum
 * for the global one; a region where F is undefined is never taken; and a
 * stop by the user keeps the best point evaluated. */
#include "check_tap.h"

#include <math.h>

#include "optim/coord_descent.h"
#include "optim/iterlog.h"
#include "series.h"

START_TEST(the_vertex_of_a_parabola_is_exact)
{
    /* F = a (x - c)^2 + b sampled at x - d, x, x + d: the vertex is c for
     * any x and d (the three points determine the parabola). */
    static const double a[] = {1.0, 0.25, 40.0}, c[] = {0.3, -7.0, 1e3};
    for (int k = 0; k < 3; k++)
        for (double x = -2.0; x <= 2.0; x += 0.5) {
            double d = 0.02 * (k + 1), b = 5.0 - k;
            double F0 = a[k] * (x - d - c[k]) * (x - d - c[k]) + b;
            double F1 = a[k] * (x - c[k]) * (x - c[k]) + b;
            double F2 = a[k] * (x + d - c[k]) * (x + d - c[k]) + b;
            double xm = tl_cd_parabola_vertex(x, d, F0, F1, F2);
            /* rounding: F0 - 2 F1 + F2 = 2 a d^2 cancels against F ~ a (c - x)^2 */
            double r = fabs(c[k] - x) / d;
            TL_ASSERT_NEAR(xm, c[k], 1e-12 + 1e-15 * fabs(c[k] - x) * r * r);
        }
    /* three points on a line have no vertex */
    ck_assert(isnan(tl_cd_parabola_vertex(1.0, 0.1, 1.0, 2.0, 3.0)));
    /* a maximum (F0 - 2F1 + F2 < 0) is still the vertex: the caller decides */
    TL_ASSERT_NEAR(tl_cd_parabola_vertex(0.0, 1.0, -1.0, 0.0, -1.0), 0.0, 1e-15);
}
END_TEST

typedef struct fn_ctx {
    int kind;
    long calls;
    double best_f; /* the smallest F evaluated */
    double best_x[3];
} fn_ctx;

static int fn(void *user, const double *x, double *f, double *viol, tl_error *err)
{
    (void)err;
    fn_ctx *c = user;
    c->calls++;
    switch (c->kind) {
    case 0: /* separable quadratic, minimum 1 at (1, -2, 3) */
        *f = 1.0 + (x[0] - 1) * (x[0] - 1) + 4 * (x[1] + 2) * (x[1] + 2) +
             0.5 * (x[2] - 3) * (x[2] - 3);
        break;
    case 1: /* Rosenbrock-like valley, minimum 0 at (1, 1) */
        *f = (1 - x[0]) * (1 - x[0]) + 10 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
        break;
    case 2: /* a local minimum 1 at x = -3, the global 0 at x = 3 */
        *f = fmin((x[0] + 3) * (x[0] + 3) + 1.0, (x[0] - 3) * (x[0] - 3));
        break;
    case 3: /* (x + 1)^2, undefined for x < 0 */
        if (x[0] < 0)
            return 1;
        *f = (x[0] + 1) * (x[0] + 1);
        break;
    default:
        return -1;
    }
    *viol = NAN;
    if (*f < c->best_f) {
        c->best_f = *f;
        for (int i = 0; i < 3; i++)
            c->best_x[i] = x[i];
    }
    return 0;
}

static tl_iterlog new_log(tl_series **h, tl_iter_fn it, void *ctx)
{
    *h = tl_series_new("history", tl_iterlog_cols, TL_IL_N);
    ck_assert(*h != NULL);
    tl_iterlog log;
    tl_iterlog_init(&log, *h, NULL, ctx, it, NULL);
    return log;
}

START_TEST(a_separable_quadratic_in_one_sweep)
{
    fn_ctx c = {0, 0, INFINITY, {0}};
    double d[3] = {0.1, 0.1, 0.1}, x0[3] = {0, 0, 0};
    tl_cd_opts o = {.n = 3, .d = d, .eps = 1e-9, .max_iter = 10, .f_ok = INFINITY};
    tl_series *h;
    tl_iterlog log = new_log(&h, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    /* (5.44) is exact on each parabola: the first sweep lands on the
     * minimum, the second finds nothing to move and stops */
    TL_ASSERT_NEAR(out.x[0], 1.0, 1e-12);
    TL_ASSERT_NEAR(out.x[1], -2.0, 1e-12);
    TL_ASSERT_NEAR(out.x[2], 3.0, 1e-12);
    TL_ASSERT_NEAR(out.f, 1.0, 1e-12);
    ck_assert(out.converged);
    ck_assert_int_eq(out.iterations, 2);
    ck_assert_int_eq((long)h->nrows, 2);
    TL_ASSERT_NEAR(tl_series_get(h, 0, TL_IL_FUNCTIONAL), 1.0, 1e-12);
    tl_series_free(h);
}
END_TEST

START_TEST(a_valley_is_followed_downhill)
{
    fn_ctx c = {1, 0, INFINITY, {0}};
    double d[2] = {0.01, 0.01}, x0[2] = {-1.0, 1.0};
    tl_cd_opts o = {.n = 2, .d = d, .eps = 1e-9, .max_iter = 20000, .f_ok = INFINITY};
    tl_series *h;
    tl_iterlog log = new_log(&h, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    /* the safeguard keeps F from rising, sweep after sweep */
    for (size_t r = 1; r < h->nrows; r++)
        ck_assert(tl_series_get(h, r, TL_IL_FUNCTIONAL) <=
                  tl_series_get(h, r - 1, TL_IL_FUNCTIONAL));
    /* (5.44) with a fixed d is exact on parabolas only: along x, F is a
     * quartic, and on the valley floor y = x^2 the parabola through x - d,
     * x, x + d has its vertex at x where 2 d F' = -(d^3/3) F''', i.e.
     * 1 - x = 20 d^2 x: the descent settles 2e-3 short of (1, 1) */
    double xs = 1.0 / (1.0 + 20 * d[0] * d[0]);
    TL_ASSERT_NEAR(out.x[0], xs, 2e-4);
    TL_ASSERT_NEAR(out.x[1], xs * xs, 4e-4);
    ck_assert(out.converged);
    TL_ASSERT_NEAR(out.f, c.best_f, 0.0);
    tl_series_free(h);
}
END_TEST

START_TEST(a_restart_leaves_a_local_minimum)
{
    double d[1] = {0.5}, x0[1] = {-4.0}, other[2] = {-2.5, 2.0};
    tl_cd_opts o = {.n = 1, .d = d, .eps = 1e-9, .max_iter = 50, .f_ok = 0.5,
                    .nrestarts = 2, .restarts = other};
    tl_cd_out out;
    tl_error err = {0};
    tl_series *h;
    /* without restarts: the local minimum */
    fn_ctx c = {2, 0, INFINITY, {0}};
    tl_cd_opts o1 = o;
    o1.nrestarts = 0;
    tl_iterlog log = new_log(&h, NULL, NULL);
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o1, &log, &out, &err), TL_OK);
    TL_ASSERT_NEAR(out.x[0], -3.0, 1e-9);
    TL_ASSERT_NEAR(out.f, 1.0, 1e-12);
    tl_series_free(h);
    /* with them: -2.5 falls back to -3 (F = 1 > f_ok), 2 finds 3 */
    c = (fn_ctx){2, 0, INFINITY, {0}};
    log = new_log(&h, NULL, NULL);
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    TL_ASSERT_NEAR(out.x[0], 3.0, 1e-9);
    TL_ASSERT_NEAR(out.f, 0.0, 1e-12);
    ck_assert_int_eq((long)out.starts, 3);
    /* with f_ok above the local minimum, no restart is made */
    o.f_ok = 2.0;
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    ck_assert_int_eq((long)out.starts, 1);
    TL_ASSERT_NEAR(out.x[0], -3.0, 1e-9);
    tl_series_free(h);
}
END_TEST

START_TEST(an_undefined_region_is_never_taken)
{
    fn_ctx c = {3, 0, INFINITY, {0}};
    double d[1] = {0.3}, x0[1] = {2.0};
    tl_cd_opts o = {.n = 1, .d = d, .eps = 1e-9, .max_iter = 100, .f_ok = INFINITY};
    tl_series *h;
    tl_iterlog log = new_log(&h, NULL, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    /* the vertex -1 is undefined: the descent stops on the edge's side,
     * at a defined point below the start */
    ck_assert(out.x[0] >= 0.0);
    ck_assert(out.x[0] < 2.0);
    TL_ASSERT_NEAR(out.f, (out.x[0] + 1) * (out.x[0] + 1), 1e-12);
    /* undefined at every start: refused as infeasible */
    double bad[1] = {-1.0};
    ck_assert_int_eq(tl_cd_minimize(fn, &c, bad, &o, &log, &out, &err), TL_EINFEASIBLE);
    tl_series_free(h);
}
END_TEST

static int stop_at_3(void *ctx, const tl_iter_info *it)
{
    (void)ctx;
    return it->iteration >= 3;
}

START_TEST(a_user_stop_keeps_the_best_point)
{
    fn_ctx c = {1, 0, INFINITY, {0}};
    double d[2] = {0.1, 0.1}, x0[2] = {-1.0, 1.0};
    tl_cd_opts o = {.n = 2, .d = d, .eps = 1e-9, .max_iter = 1000, .f_ok = INFINITY};
    tl_series *h;
    tl_iterlog log = new_log(&h, stop_at_3, NULL);
    tl_cd_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_cd_minimize(fn, &c, x0, &o, &log, &out, &err), TL_OK);
    ck_assert(tl_iterlog_user_stopped(&log));
    ck_assert_int_eq(log.iter, 4);
    /* the point handed back is the best evaluated (by the function's own
     * record), and its F is the last recorded functional */
    TL_ASSERT_NEAR(out.f, c.best_f, 0.0);
    TL_ASSERT_NEAR(out.x[0], c.best_x[0], 0.0);
    TL_ASSERT_NEAR(out.x[1], c.best_x[1], 0.0);
    TL_ASSERT_NEAR(tl_series_get(h, h->nrows - 1, TL_IL_FUNCTIONAL), out.f, 0.0);
    ck_assert(!out.converged);
    tl_series_free(h);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("coord_descent");
    TCase *tc = tcase_create("parabolic coordinate descent (5.44)");
    tcase_add_test(tc, the_vertex_of_a_parabola_is_exact);
    tcase_add_test(tc, a_separable_quadratic_in_one_sweep);
    tcase_add_test(tc, a_valley_is_followed_downhill);
    tcase_add_test(tc, a_restart_leaves_a_local_minimum);
    tcase_add_test(tc, an_undefined_region_is_never_taken);
    tcase_add_test(tc, a_user_stop_keeps_the_best_point);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
