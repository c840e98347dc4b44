/* optascent (5.6, Appendix A) against independent truth: the inventory's
 * sanity run of the reconstructed appendix program (full thrust, C2 =
 * 0.008, C3 = 0.7: V_x = 9325.6 m/s, y = 204.5 km, V_y = -469.4 m/s at
 * t = 136 s, 1400 kg); the closed-form flight at constant pitch (C2 = 0:
 * the rocket equation along a fixed direction); the optimum re-flown by
 * this test's own fine RK4 from the reported unknowns; the terminal
 * conditions to the precision the penalty and its weights allow; the
 * thrust following the sign of R (5.73) recomputed from the state with
 * lambda4 by quadrature; the linear-tangent law in the motion itself; H
 * constant along the solution (the problem is autonomous); the bad input
 * named; a user stop keeping the best iterate. */
#include "check_tap.h"

#include <math.h>
#include <string.h>

#include "problem.h"
#include "problem_test.h"

static const tl_problem *oa(void)
{
    return pt_problem("optascent");
}

static void defaults(double *v)
{
    pt_defaults(oa(), v);
}

static double col(const tl_series *s, size_t r, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return tl_series_get(s, (size_t)r, (size_t)c);
}

START_TEST(the_inventory_sanity_run_by_the_book_method)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    pt_set(oa(), v, "optimize", 0);
    pt_set(oa(), v, "lam4", -1);
    tl_result r;
    pt_run_ok(oa(), v, "book", &r);
    pt_near(pt_out(&r, "Vx_k"), 9325.6, 0.05, "V_x");
    pt_near(pt_out(&r, "y_k"), 204.5e3, 50, "y");
    pt_near(pt_out(&r, "Vy_k"), -469.4, 0.05, "V_y");
    pt_near(pt_out(&r, "t_k"), 136, 0, "t_k");
    pt_near(pt_out(&r, "m_k"), 1400, 1e-9, "m_k: the strict test m < m_k at a step start");
    pt_near(pt_out(&r, "switches"), 0, 0, "full thrust");
    tl_result_free(&r);
    /* with the printed I = 300 m/s the target is out of reach (inventory) */
    pt_set(oa(), v, "isp", 300);
    pt_run_ok(oa(), v, "book", &r);
    pt_near(pt_out(&r, "Vx_k"), 3182.6, 0.05, "V_x, I = 300");
    pt_near(pt_out(&r, "y_k"), 150.5e3, 50, "y, I = 300");
    tl_result_free(&r);
}
END_TEST

/* At C2 = 0 and full thrust the pitch is constant, and (5.60) integrates
 * in closed form: V = V0 + I e ln(m0/m) - g t j, and
 * int_0^t ln(m0/m) = (m0 - m + m ln(m/m0))/beta. */
START_TEST(constant_pitch_is_the_rocket_equation)
{
    static const char *const ms[] = {"accurate", "book"};
    for (int k = 0; k < 2; k++) {
        double v[TL_MAX_PARAMS];
        defaults(v);
        pt_set(oa(), v, "optimize", 0);
        pt_set(oa(), v, "lam4", -5);
        pt_set(oa(), v, "c2", 0);
        pt_set(oa(), v, "c3", 0.4);
        tl_result r;
        pt_run_ok(oa(), v, ms[k], &r);
        double I = 3000, b = 100, g = 9.2, m0 = 15000, tg = 0.4;
        double c = 1 / sqrt(1 + tg * tg), s = tg * c;
        double t = k == 0 ? 135.0 : 136.0, m = m0 - b * t;
        pt_near(pt_out(&r, "t_k"), t, 1e-7, "t_k");
        pt_near(pt_out(&r, "m_k"), m, 1e-6, "m_k");
        double L = log(m0 / m), Q = (m0 - m + m * log(m / m0)) / b;
        double tol = k == 0 ? 1e-4 : 1e-2; /* CVODE rtol 1e-10; RK4, h = 1 s */
        pt_near(pt_out(&r, "Vx_k"), 2500 + I * c * L, tol, "V_x");
        pt_near(pt_out(&r, "Vy_k"), 1100 + I * s * L - g * t, tol, "V_y");
        pt_near(pt_out(&r, "y_k"), 80e3 + 1100 * t - g * t * t / 2 + I * s * Q, 100 * tol, "y");
        tl_result_free(&r);
    }
}
END_TEST

/* The test's own flight: RK4 with a small step and the thrust fixed in
 * each step; a step across R = 0 (5.73) is cut at the crossing, found by
 * bisection, and the thrust flips there (5.72); the end is where m = m_k
 * (m is linear on a thrust arc). */
typedef struct fly_out {
    double t, y[5];
    int nsw;
} fly_out;

static double sw(double t, const double *y, const double *u)
{
    double tg = u[2] - u[1] * t;
    return 3000 * sqrt(1 + tg * tg) / y[3] - y[4];
}

static void rhs(double t, const double *y, const double *u, double b, double *f)
{
    double I = 3000, g = 9.2, tg = u[2] - u[1] * t, lam = sqrt(1 + tg * tg), a = I * b / y[3];
    f[0] = a / lam;
    f[1] = y[2];
    f[2] = a * tg / lam - g;
    f[3] = -b;
    f[4] = a * lam / y[3];
}

static void step(double t, const double *y, double h, const double *u, double b, double *yn)
{
    static const double cs[4] = {0, 0.5, 0.5, 1};
    double k[4][5], z[5];
    for (int s = 0; s < 4; s++) {
        for (int i = 0; i < 5; i++)
            z[i] = s ? y[i] + cs[s] * h * k[s - 1][i] : y[i];
        rhs(t + cs[s] * h, z, u, b, k[s]);
    }
    for (int i = 0; i < 5; i++)
        yn[i] = y[i] + h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
}

static void fly(const double *u, double h, fly_out *o)
{
    double y[5] = {2500, 80e3, 1100, 15000, u[0]}, t = 0, yn[5];
    int on = sw(t, y, u) >= 0;
    o->nsw = 0;
    for (;;) {
        double b = on ? 100 : 0;
        step(t, y, h, u, b, yn);
        if (on && yn[3] <= 1500) {
            step(t, y, (y[3] - 1500) / b, u, b, o->y);
            o->t = t + (y[3] - 1500) / b;
            return;
        }
        double Rn = sw(t + h, yn, u);
        if (on ? Rn < 0 : Rn > 0) {
            double lo = 0, hi = h;
            for (int k = 0; k < 60; k++) {
                double mid = 0.5 * (lo + hi);
                step(t, y, mid, u, b, yn);
                if ((sw(t + mid, yn, u) < 0) == on)
                    hi = mid;
                else
                    lo = mid;
            }
            step(t, y, hi, u, b, yn);
            t += hi, on = !on, o->nsw++;
        } else
            t += h;
        memcpy(y, yn, sizeof y);
        ck_assert_msg(t < 2e4, "the test's flight does not end");
    }
}

START_TEST(the_optimum_meets_the_target_to_the_penalty_precision)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    tl_result r;
    pt_run_ok(oa(), v, "accurate", &r);
    double phi = pt_out(&r, "penalty");
    double u[3] = {pt_out(&r, "lam4_0"), pt_out(&r, "c2"), pt_out(&r, "c3")};
    fly_out f;
    fly(u, 0.05, &f);
    /* the accurate method's end is this test's flight */
    /* (h = 0.05 and 0.01 agree to 1e-9 here; CVODE's lambda4 to ~1e-8,
     * and R' ~ 1e-3/s at the re-ignition turns that into 1e-5 s) */
    pt_near(pt_out(&r, "t_k"), f.t, 2e-5, "t_k");
    pt_near(pt_out(&r, "Vx_k"), f.y[0], 2e-3, "V_x");
    pt_near(pt_out(&r, "y_k"), f.y[1], 0.05, "y");
    pt_near(pt_out(&r, "Vy_k"), f.y[2], 2e-3, "V_y");
    pt_near(pt_out(&r, "switches"), f.nsw, 0, "switches");
    pt_near(pt_out(&r, "m_k"), 1500, 1e-6, "m = m_k exactly");
    /* the descent reached its goal f_ok = 0.1, so (5.78) with w1 = 1e-6,
     * w2 = 0.01 bounds the misses of the re-flown end: 316 m and 3.2 m/s at
     * most; each by sqrt(phi/w) (plus the flight's own error) */
    ck_assert_msg(phi <= 0.1, "penalty %g above f_ok", phi);
    pt_near(f.y[1], 400e3, sqrt(phi / 1e-6) + 0.05, "y - h* within sqrt(Φ/w1)");
    pt_near(f.y[2], 0, sqrt(phi / 0.01) + 2e-3, "V_y within sqrt(Φ/w2)");
    pt_near(pt_out(&r, "H_k"), 0, sqrt(phi / 0.001), "H within sqrt(Φ/w3)");
    /* and the penalty is what the reported end gives */
    double dy = pt_out(&r, "dy"), vy = pt_out(&r, "Vy_k"), H = pt_out(&r, "H_k");
    pt_near(phi, 1e-6 * dy * dy + 0.01 * vy * vy + 0.001 * H * H, 1e-12 * phi, "Φ (5.78)");
    /* the structure derived from R's single minimum: full, coast, full */
    pt_near(pt_out(&r, "switches"), 2, 0, "two switches");
    ck_assert(pt_out(&r, "t_sw1") < u[2] / u[1] && u[2] / u[1] < pt_out(&r, "t_sw2"));
    tl_result_free(&r);

    /* the book method: its own end within the same precision of its Φ */
    pt_run_ok(oa(), v, "book", &r);
    phi = pt_out(&r, "penalty");
    ck_assert_msg(phi < 1.0, "book penalty %g", phi);
    pt_near(pt_out(&r, "dy"), 0, sqrt(phi / 1e-6) * (1 + 1e-12), "book: y - h*");
    pt_near(pt_out(&r, "Vy_k"), 0, sqrt(phi / 0.01) * (1 + 1e-12), "book: V_y");
    double mk = pt_out(&r, "m_k");
    ck_assert_msg(mk < 1500 && mk >= 1400, "book: the end mass %g in [1400, 1500)", mk);
    tl_result_free(&r);
}
END_TEST

/* Along the trajectory: the thrust follows the sign of R, recomputed from
 * (t, m) and lambda4 by quadrature of lambda4' = I mdot lambda/m^2
 * (trapezoid over the rows); tg is C3 - C2 t; the thrust direction in the
 * motion is that tangent; H is constant. */
START_TEST(the_switching_and_the_tangent_law_hold_along_the_solution)
{
    static const char *const ms[] = {"accurate", "book"};
    for (int k = 0; k < 2; k++) {
        double v[TL_MAX_PARAMS];
        defaults(v);
        tl_result r;
        pt_run_ok(oa(), v, ms[k], &r);
        const tl_series *s = tl_result_series(&r, "trajectory");
        ck_assert(s && s->nrows > 100);
        double l4 = pt_out(&r, "lam4_0"), c2 = pt_out(&r, "c2"), c3 = pt_out(&r, "c3");
        double I = 3000, g = 9.2, H0 = NAN, Hmin = INFINITY, Hmax = -INFINITY;
        long checked = 0;
        for (size_t i = 0; i < s->nrows; i++) {
            double t = col(s, i, "t"), m = col(s, i, "m"), tg = c3 - c2 * t;
            double lam = sqrt(1 + tg * tg);
            if (i > 0) {
                double tp = col(s, i - 1, "t"), mp = col(s, i - 1, "m");
                double tgp = c3 - c2 * tp, lamp = sqrt(1 + tgp * tgp);
                /* d lambda4 = -I lambda dm/m^2, exact where m does not change */
                l4 += -I * 0.5 * (lam / (m * m) + lamp / (mp * mp)) * (m - mp);
            }
            double R = I * lam / m - l4, mdot = col(s, i, "mdot");
            pt_near(col(s, i, "tg"), tg, 1e-12, "tg ϑ = C3 - C2 t (5.74)");
            if (fabs(R) > 5e-3 * I / m) { /* away from the switches */
                pt_near(mdot, R > 0 ? 100 : 0, 0, "ṁ by the sign of R (5.72)");
                checked++;
            }
            /* H from the method's own lambda4 (the column): constant only
             * if the adjoint equation was integrated right */
            double H = mdot * (I * lam / m - col(s, i, "lam4")) + c2 * col(s, i, "Vy") - tg * g;
            if (i == 0)
                H0 = H;
            Hmin = fmin(Hmin, H), Hmax = fmax(Hmax, H);
            /* the thrust direction: (dVy + g dt)/dVx over a thrust step */
            if (k == 0 && i + 1 < s->nrows && mdot > 0 && col(s, i + 1, "mdot") > 0) {
                double dt = col(s, i + 1, "t") - t;
                if (dt > 0.5) {
                    double dvx = col(s, i + 1, "Vx") - col(s, i, "Vx");
                    double dvy = col(s, i + 1, "Vy") - col(s, i, "Vy") + g * dt;
                    /* tg at the middle of the step, the slope of a mean */
                    pt_near(dvy / dvx, c3 - c2 * (t + dt / 2), 2e-3, "the thrust along tg ϑ");
                }
            }
        }
        ck_assert_msg(checked > (long)s->nrows / 2, "%s: %ld rows checked", ms[k], checked);
        /* H constant: CVODE to 1e-6 of it; RK4 with the switch inside a step
         * breaks it there by a step's share */
        double tol = k == 0 ? 1e-6 * fabs(H0) : 0.05 * fabs(H0);
        ck_assert_msg(Hmax - Hmin <= tol, "%s: H from %g to %g", ms[k], Hmin, Hmax);
        pt_near(pt_out(&r, "H_k"), H0, tol, "H(t_k) = H(t0)");
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(bad_input_is_named)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    pt_set(oa(), v, "mk", 15000);
    tl_run_opts o = {0};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "mk = 15000") && strstr(r.message, "m0 = 15000"), "%s",
                  r.message);
    tl_result_free(&r);
    defaults(v);
    pt_set(oa(), v, "bmin", 200);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "bmin = 200"), "%s", r.message);
    tl_result_free(&r);
    defaults(v);
    pt_set(oa(), v, "w1", 0), pt_set(oa(), v, "w2", 0), pt_set(oa(), v, "w3", 0);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "w1, w2, w3"), "%s", r.message);
    tl_result_free(&r);
    defaults(v);
    pt_set(oa(), v, "m0", -1);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "m0"), "%s", r.message);
    tl_result_free(&r);
}
END_TEST

static int stop_at(void *ctx, const tl_iter_info *it)
{
    return it->iteration >= *(const long *)ctx;
}

START_TEST(a_user_stop_keeps_the_best_iterate)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    long at = 30;
    tl_run_opts o = {.method = 1, .iterate = stop_at, .progress_ctx = &at};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_OK);
    ck_assert(r.interrupted);
    ck_assert_int_eq(r.interrupted_after, 31);
    ck_assert(r.history && r.history->nrows == 31);
    double best = INFINITY;
    for (size_t i = 0; i < r.history->nrows; i++)
        best = fmin(best, tl_series_get(r.history, i, 1));
    pt_near(pt_out(&r, "penalty"), best, 1e-12 * best, "the best iterate's Φ");
    tl_result_free(&r);
}
END_TEST

static int stop_after_calls(void *ctx, double fraction, long it, double f)
{
    (void)fraction, (void)it, (void)f;
    long *n = ctx;
    return --*n <= 0;
}

/* Esc during a CVODE flight inside a sweep: the run stops there and hands
 * back a point no worse than any recorded iterate. */
START_TEST(a_stop_inside_a_flight_keeps_the_best_point)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    long calls = 400;
    tl_run_opts o = {.method = 0, .progress = stop_after_calls, .progress_ctx = &calls};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(oa(), v, &o, &r), TL_OK);
    ck_assert(r.interrupted);
    ck_assert(r.history && r.history->nrows >= 1);
    double best = INFINITY;
    for (size_t i = 0; i < r.history->nrows; i++)
        best = fmin(best, tl_series_get(r.history, i, 1));
    ck_assert_msg(pt_out(&r, "penalty") <= best * (1 + 1e-12), "Φ %g above the best %g",
                  pt_out(&r, "penalty"), best);
    ck_assert_int_eq(r.interrupted_after, (long)r.history->nrows);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("optascent");
    TCase *tc = tcase_create("optimal ascent (5.6, Appendix A)");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, the_inventory_sanity_run_by_the_book_method);
    tcase_add_test(tc, constant_pitch_is_the_rocket_equation);
    tcase_add_test(tc, the_optimum_meets_the_target_to_the_penalty_precision);
    tcase_add_test(tc, the_switching_and_the_tangent_law_hold_along_the_solution);
    tcase_add_test(tc, bad_input_is_named);
    tcase_add_test(tc, a_user_stop_keeps_the_best_iterate);
    tcase_add_test(tc, a_stop_inside_a_flight_keeps_the_best_point);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
