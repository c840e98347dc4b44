/* Tests of the pontryagin problem (tasks 5.2-5.4) against independent
 * truth: the closed forms worked out here by hand, the bang-bang and
 * saturated controls flown by an own RK4 to the origin, a one-parameter
 * family of feasible controls of 5.4 whose cost must not be lower, and the
 * agreement of the two methods (the closed forms and shooting). */
#include <string.h>

#include "check_tap.h"
#include "problem_test.h"

static const tl_problem *P(void)
{
    return pt_problem("pontryagin");
}

static void values(const char *c, double x0, double v0, double *v)
{
    const tl_problem *p = P();
    pt_defaults(p, v);
    const tl_param_def *d = &p->params[tl_param_find(p->params, p->nparams, "case")];
    const tl_choice *o = tl_param_option_parse(d, c);
    ck_assert(o != NULL);
    pt_set(p, v, "case", o->value);
    pt_set(p, v, "x0", x0);
    pt_set(p, v, "v0", v0);
}

/* x'' = u(t) by RK4 from (x0, v0) over [0, T] in n steps. */
typedef double (*law_fn)(double t, const double *k);

static void fly(law_fn u, const double *k, double x0, double v0, double T, int n, double *x,
                double *v)
{
    double h = T / n, X = x0, V = v0;
    for (int i = 0; i < n; i++) {
        double t = i * h;
        double u1 = u(t, k), u2 = u(t + h / 2, k), u4 = u(t + h, k);
        /* x' = v, v' = u(t): RK4 with u a function of t only */
        double k1x = V, k2x = V + h / 2 * u1, k3x = V + h / 2 * u2, k4x = V + h * u2;
        X += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        V += h / 6 * (u1 + 4 * u2 + u4);
    }
    *x = X;
    *v = V;
}

/* k = {u_first, t_s}: u_first before t_s, -u_first after. */
static double bang(double t, const double *k)
{
    return t < k[1] ? k[0] : -k[0];
}

/* k = {l1, l20}: sat(l20 - l1 t). */
static double sat_law(double t, const double *k)
{
    return fmax(-1.0, fmin(1.0, k[1] - k[0] * t));
}

/* 5.2 by hand: above the curve x = -v|v|/2 (x + v|v|/2 > 0), u = -1 first;
 * x + v^2/2 = E is kept on it, and it meets the curve's branch x = v^2/2,
 * v < 0 at v = -sqrt(E). */
START_TEST(test_time_closed_form)
{
    struct {
        double x0, v0, ts, tk, u0;
    } cases[] = {
        {1, 1, 1 + sqrt(1.5), 1 + 2 * sqrt(1.5), -1}, /* task 5.2's preset */
        {-2, 0, sqrt(2.0), 2 * sqrt(2.0), 1},         /* below: mirrored */
        {3, -2, -2 + sqrt(5.0), -2 + 2 * sqrt(5.0), -1},
        {0, 2, 2 + sqrt(2.0), 2 + 2 * sqrt(2.0), -1},
    };
    const char *m[] = {"analytic", "shooting"};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        for (int j = 0; j < 2; j++) {
            double v[TL_MAX_PARAMS];
            tl_result r;
            values("timeopt", cases[i].x0, cases[i].v0, v);
            pt_run_ok(P(), v, m[j], &r);
            double tol = j ? 1e-8 : 1e-12;
            pt_near(pt_out(&r, "ts"), cases[i].ts, tol, "switch time t_s");
            pt_near(pt_out(&r, "tk"), cases[i].tk, tol, "final time t_k");
            pt_near(pt_out(&r, "J"), cases[i].tk, tol, "J = t_k");
            pt_near(pt_out(&r, "u0"), cases[i].u0, 0.0, "first control");
            pt_near(pt_out(&r, "switches"), 1, 0.0, "one switch");
            /* the switch point lies on the switching curve */
            double xs = pt_out(&r, "xs"), vs = pt_out(&r, "vs");
            pt_near(xs, -0.5 * vs * fabs(vs), 1e-7, "switch point on x = -v|v|/2");
            /* brute force: the bang-bang control flown lands at the origin */
            double k[2] = {cases[i].u0, pt_out(&r, "ts")}, x, vv;
            fly(bang, k, cases[i].x0, cases[i].v0, pt_out(&r, "tk"), 20000, &x, &vv);
            pt_near(x, 0.0, 1e-3, "x(t_k) flown");
            pt_near(vv, 0.0, 1e-3, "v(t_k) flown");
            /* H = l1 v + |l2| - 1 = 0 along (free t_k, (5.39)) */
            ck_assert(pt_out(&r, "Hdev") < 1e-9);
            pt_near(pt_out(&r, "lambda1") * cases[i].v0 + fabs(pt_out(&r, "lambda20")) - 1.0,
                    0.0, 1e-8, "H(0) = l1 v0 + |l2(0)| - 1 = 0");
            tl_result_free(&r);
        }
}
END_TEST

/* A start on the switching curve: one arc, no switch, t_k = |v0|. */
START_TEST(test_time_on_curve)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    values("timeopt", 0.5, -1.0, v);
    pt_run_ok(P(), v, "analytic", &r);
    pt_near(pt_out(&r, "tk"), 1.0, 1e-15, "t_k = |v0|");
    pt_near(pt_out(&r, "switches"), 0, 0.0, "no switch");
    pt_near(pt_out(&r, "u0"), 1.0, 0.0, "u = +1");
    tl_result_free(&r);
    pt_run_ok(P(), v, "shooting", &r);
    pt_near(pt_out(&r, "tk"), 1.0, 1e-8, "shooting t_k");
    tl_result_free(&r);
}
END_TEST

/* 5.3 by hand: the book's case x_k = 1, v_k = 3 with t_k = 1 gives
 * u = 6t (x = t^3), J = int 18 t^2 = 6; a general case by Cramer's rule on
 * a T + b T^2/2 = dv, a T^2/2 + b T^3/6 = dx. */
START_TEST(test_energy_linear_control)
{
    struct {
        double x0, v0, xk, vk, T;
    } cases[] = {{0, 0, 1, 3, 1}, {0.5, -1, 1, 3, 2}, {-1, 2, 0, 0, 0.5}};
    const char *m[] = {"analytic", "shooting"};
    for (size_t i = 0; i < 3; i++) {
        double T = cases[i].T, dv = cases[i].vk - cases[i].v0;
        double dx = cases[i].xk - cases[i].x0 - cases[i].v0 * T;
        /* det of [[T, T^2/2], [T^2/2, T^3/6]] = T^4/6 - T^4/4 */
        double det = T * T * T * T / 6 - T * T * T * T / 4;
        double a = (dv * T * T * T / 6 - T * T / 2 * dx) / det;
        double b = (T * dx - T * T / 2 * dv) / det;
        double J = 0.5 * (a * a * T + a * b * T * T + b * b * T * T * T / 3);
        if (i == 0) {
            pt_near(a, 0.0, 1e-14, "book case a");
            pt_near(b, 6.0, 1e-14, "book case b");
            pt_near(J, 6.0, 1e-14, "book case J");
        }
        for (int j = 0; j < 2; j++) {
            double v[TL_MAX_PARAMS];
            tl_result r;
            values("energy", cases[i].x0, cases[i].v0, v);
            pt_set(P(), v, "xk", cases[i].xk);
            pt_set(P(), v, "vk", cases[i].vk);
            pt_set(P(), v, "tk", T);
            pt_run_ok(P(), v, m[j], &r);
            double tol = 1e-9 * (1 + fabs(a) + fabs(b));
            pt_near(pt_out(&r, "a"), a, tol, "a");
            pt_near(pt_out(&r, "b"), b, tol, "b");
            pt_near(pt_out(&r, "J"), J, 1e-9 * (1 + J), "J");
            ck_assert(pt_out(&r, "miss") < 1e-9);
            /* u = a + b t on every row of the trajectory */
            const tl_series *s = tl_result_series(&r, "traj");
            ck_assert(s && s->nrows > 10);
            int ct = tl_series_col(s, "t"), cu = tl_series_col(s, "u");
            for (size_t k = 0; k < s->nrows; k++)
                pt_near(tl_series_get(s, k, (size_t)cu), a + b * tl_series_get(s, k, (size_t)ct),
                        tol, "u(t) = a + b t");
            tl_result_free(&r);
        }
    }
}
END_TEST

/* The cost of 5.4 along the feasible family u = -1 (T1), a ramp of slope
 * k' over 2/k', u = +1 (T3) into the origin, from a start above the curve
 * (x0 + v0^2/2 = E): the ramp starts at v = -T3, x = T3^2/2 + 2 T3/k'
 * + 2/(3k'^2), and the first arc needs x + v^2/2 = E there:
 * T3 = (sqrt(1/3 + E k'^2) - 1)/k', T1 = v0 + T3. */
static double family_cost(double x0, double v0, double kp)
{
    double E = x0 + 0.5 * v0 * v0;
    double T3 = (sqrt(1.0 / 3 + E * kp * kp) - 1) / kp, T1 = v0 + T3;
    ck_assert(T1 >= 0.0);
    return 1.5 * T1 + 2.0 / kp + 1.0 / (3 * kp) + 1.5 * T3;
}

START_TEST(test_combined_optimal)
{
    struct {
        double x0, v0;
    } cases[] = {{1, 1}, {10, 0}, {-5, 3}, {0.1, -2}, {3, -2}};
    const char *m[] = {"analytic", "shooting"};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double Ja = NAN, tka = NAN;
        for (int j = 0; j < 2; j++) {
            double v[TL_MAX_PARAMS];
            tl_result r;
            values("combined", cases[i].x0, cases[i].v0, v);
            pt_run_ok(P(), v, m[j], &r);
            double J = pt_out(&r, "J"), tk = pt_out(&r, "tk");
            double l1 = pt_out(&r, "lambda1"), l20 = pt_out(&r, "lambda20");
            /* the end conditions and H = 0 along the solution */
            ck_assert_msg(pt_out(&r, "miss") < 1e-8, "miss %g", pt_out(&r, "miss"));
            ck_assert(pt_out(&r, "Hdev") < 1e-8);
            const tl_series *s = tl_result_series(&r, "traj");
            int cH = tl_series_col(s, "H"), cu = tl_series_col(s, "u"), cl = tl_series_col(s, "l2");
            for (size_t k = 0; k < s->nrows; k++) {
                pt_near(tl_series_get(s, k, (size_t)cH), 0.0, 1e-8, "H = 0 (5.39)");
                double l2 = tl_series_get(s, k, (size_t)cl);
                pt_near(tl_series_get(s, k, (size_t)cu), fmax(-1, fmin(1, l2)), 1e-12,
                        "u = sat(l2)");
            }
            /* brute force: sat(l2(0) - l1 t) flown lands at the origin */
            double kk[2] = {l1, l20}, x, vv;
            fly(sat_law, kk, cases[i].x0, cases[i].v0, tk, 20000, &x, &vv);
            pt_near(x, 0.0, 1e-4, "x(t_k) flown");
            pt_near(vv, 0.0, 1e-4, "v(t_k) flown");
            if (j == 0) {
                Ja = J;
                tka = tk;
            } else {
                pt_near(J, Ja, 1e-8, "J: shooting = analytic");
                pt_near(tk, tka, 1e-8, "t_k: shooting = analytic");
            }
            /* not more costly than the time-optimal control (J = 1.5 t_k there) */
            tl_result rt;
            values("timeopt", cases[i].x0, cases[i].v0, v);
            pt_run_ok(P(), v, "analytic", &rt);
            ck_assert(J < 1.5 * pt_out(&rt, "tk"));
            ck_assert(tk > pt_out(&rt, "tk"));
            tl_result_free(&rt);
            /* region A (a first arc u = -1 exists, above the curve):
             * the feasible family costs no less near k = |l1| */
            if (pt_out(&r, "t1") > 0 && cases[i].x0 + 0.5 * cases[i].v0 * fabs(cases[i].v0) > 0) {
                double k = fabs(l1);
                pt_near(family_cost(cases[i].x0, cases[i].v0, k), J, 1e-9, "family at k");
                for (double e = -0.1; e <= 0.1001; e += 0.02)
                    if (fabs(e) > 1e-9)
                        ck_assert_msg(family_cost(cases[i].x0, cases[i].v0, k * (1 + e)) > J,
                                      "k(1%+g) costs less", e);
            }
            tl_result_free(&r);
        }
    }
}
END_TEST

/* The two methods agree from a grid of starts over the whole phase plane
 * (both sides of the switching curve, on the ramp of 5.4, on the axes). */
START_TEST(test_methods_agree_on_grid)
{
    const char *cases[] = {"timeopt", "combined"};
    for (int c = 0; c < 2; c++)
        for (int i = -4; i <= 4; i++)
            for (int j = -4; j <= 4; j++) {
                if (i == 0 && j == 0)
                    continue;
                double v[TL_MAX_PARAMS];
                tl_result a, b;
                values(cases[c], 1.3 * i, 0.9 * j, v);
                pt_run_ok(P(), v, "analytic", &a);
                pt_run_ok(P(), v, "shooting", &b);
                pt_near(pt_out(&b, "tk"), pt_out(&a, "tk"), 1e-8, "t_k by both methods");
                pt_near(pt_out(&b, "J"), pt_out(&a, "J"), 1e-8, "J by both methods");
                ck_assert(pt_out(&b, "miss") < 1e-8 && pt_out(&a, "miss") < 1e-12);
                tl_result_free(&a);
                tl_result_free(&b);
            }
}
END_TEST

START_TEST(test_presets)
{
    const tl_problem *p = P();
    double v[TL_MAX_PARAMS];
    tl_result r;
    tl_error err;
    ck_assert_msg(tl_problem_validate(p, &err) == TL_OK, "%s", err.msg);
    pt_task(p, "5.2", v);
    pt_run_ok(p, v, "analytic", &r);
    pt_near(pt_out(&r, "tk"), 1 + 2 * sqrt(1.5), 1e-12, "5.2 t_k");
    tl_result_free(&r);
    pt_task(p, "5.3", v);
    pt_run_ok(p, v, "analytic", &r);
    pt_near(pt_out(&r, "b"), 6.0, 1e-12, "5.3: u = 6t");
    pt_near(pt_out(&r, "J"), 6.0, 1e-12, "5.3: J = 6");
    tl_result_free(&r);
    pt_task(p, "5.4", v);
    pt_run_ok(p, v, "analytic", &r);
    /* k = sqrt(23/(12 * 1.5)) */
    pt_near(fabs(pt_out(&r, "lambda1")), sqrt(23.0 / 18.0), 1e-12, "5.4 k");
    tl_result_free(&r);
}
END_TEST

START_TEST(test_bad_input)
{
    const tl_problem *p = P();
    double v[TL_MAX_PARAMS];
    tl_result r;
    tl_run_opts o = {0};
    values("timeopt", 0, 0, v);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "x0 = 0, v0 = 0") != NULL, "%s", r.message);
    tl_result_free(&r);
    values("combined", 0, 0, v);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, &o, &r), TL_EINVAL);
    tl_result_free(&r);
    /* 5.3 from the origin is fine (the book's case) */
    values("energy", 0, 0, v);
    pt_run_ok(p, v, "analytic", &r);
    tl_result_free(&r);
    double bad_tk[] = {0.0, -1.0};
    for (int i = 0; i < 2; i++) {
        values("energy", 0, 0, v);
        pt_set(p, v, "tk", bad_tk[i]);
        tl_result_init(&r);
        ck_assert_int_eq(tl_problem_run(p, v, &o, &r), TL_EINVAL);
        ck_assert_msg(strstr(r.message, "tk") != NULL, "%s", r.message);
        tl_result_free(&r);
    }
}
END_TEST

typedef struct stopper {
    long calls;
} stopper;

static int stop_at_2(void *ctx, const tl_iter_info *it)
{
    stopper *s = ctx;
    s->calls++;
    return it->iteration >= 2;
}

START_TEST(test_user_stop)
{
    const tl_problem *p = P();
    double v[TL_MAX_PARAMS];
    tl_result r;
    stopper st = {0};
    values("combined", 1, 1, v);
    tl_run_opts o = {.method = (tl_method)tl_problem_method_find(p, "shooting"),
                     .iterate = stop_at_2, .progress_ctx = &st};
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, v, &o, &r), TL_OK);
    ck_assert(r.interrupted);
    ck_assert_int_eq(r.interrupted_after, 3);
    ck_assert(r.interrupted_at >= 0 && r.interrupted_at < 3);
    ck_assert(r.history && r.history->nrows == 3);
    ck_assert(tl_result_series(&r, "traj") != NULL);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("pontryagin");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_time_closed_form);
    tcase_add_test(tc, test_time_on_curve);
    tcase_add_test(tc, test_energy_linear_control);
    tcase_add_test(tc, test_combined_optimal);
    tcase_add_test(tc, test_methods_agree_on_grid);
    tcase_add_test(tc, test_presets);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_user_stop);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
