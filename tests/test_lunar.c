/* lunar (5.10): the minimum-fuel landing on the Moon, against independent
 * facts: the exact method lands softly on the surface and satisfies the
 * maximum principle along its answer (H = 0 at t_k, the switching function
 * of the sign of the thrust on each arc); the coast conserves energy and
 * angular momentum (the model (5.115)); the mass follows Tsiolkovsky's
 * formula along both answers; the adjoint gradient of the penalty method
 * equals finite differences of J; the gradient method cannot beat the
 * optimum of its own functional found by the maximum principle, and that
 * optimum carries at least the soft landing's mass; bad input is named. */
#include "check_tap.h"

#include <stdlib.h>
#include <string.h>

#include "problem.h"
#include "problem_test.h"
#include "problems/lunar.h"

static const tl_problem *lun(void)
{
    return pt_problem("lunar");
}

static double col(const tl_series *s, size_t r, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return tl_series_get(s, r, (size_t)c);
}

static const tl_series *landing(const tl_result *r)
{
    const tl_series *s = tl_result_series(r, "landing");
    ck_assert_msg(s && s->nrows > 10, "no landing series");
    return s;
}

START_TEST(exact_lands_softly_on_the_surface)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_run_ok(lun(), v, "exact", &r);
    ck_assert_msg(pt_out(&r, "converged") == 1, "shooting did not converge");
    ck_assert_msg(pt_out(&r, "V_k") < 1.0, "touchdown at %g m/s", pt_out(&r, "V_k"));
    pt_near(pt_out(&r, "h_k"), 0.0, 0.1, "altitude at t_k, m");
    /* H = 0 is imposed at the switch only: its value at t_k checks the
     * adjoint integrated over the burn (H is constant on an optimum) */
    pt_near(pt_out(&r, "H_k"), 0.0, 1e-5, "H(t_k)/λ5");
    /* the book's penalty answer (L4270: 8220 kg) is a soft landing no
     * optimum can fall below */
    ck_assert_msg(pt_out(&r, "m_k") >= 8220.0, "m_k = %g below the book's 8220 kg",
                  pt_out(&r, "m_k"));
    /* the last row is the touchdown */
    const tl_series *s = landing(&r);
    pt_near(col(s, s->nrows - 1, "h"), 0.0, 0.1, "series: h at t_k");
    pt_near(col(s, s->nrows - 1, "m"), pt_out(&r, "m_k"), 1e-6, "series: m at t_k");
    tl_result_free(&r);
}
END_TEST

/* From 5 km at 1690 m/s no coast fits: full thrust from t0 to touchdown,
 * S > 0 all the way, H(t_k) = 0. */
START_TEST(a_low_start_burns_from_t0)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_set(lun(), v, "h0", 5);
    pt_set(lun(), v, "v0", 1690);
    pt_run_ok(lun(), v, "exact", &r);
    ck_assert(pt_out(&r, "converged") == 1);
    ck_assert(pt_out(&r, "V_k") < 1.0);
    pt_near(pt_out(&r, "t_s"), 0.0, 0.0, "t_s");
    ck_assert(pt_out(&r, "S_burn_min") > 0);
    pt_near(pt_out(&r, "H_k"), 0.0, 1e-5, "H(t_k)/λ5");
    /* a burn from t0 at ṁ_max: t_k is the burn time, m_k = m0 - ṁ_max t_k */
    pt_near(pt_out(&r, "m_k"), 15000 - 20 * pt_out(&r, "t_k"), 1e-6, "m_k");
    tl_result_free(&r);
}
END_TEST

/* (5.72)-like bang-bang: ṁ = ṁ_max where S > 0, 0 where S < 0. */
START_TEST(switching_function_has_the_sign_of_the_thrust)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_run_ok(lun(), v, "exact", &r);
    const tl_series *s = landing(&r);
    double ts = pt_out(&r, "t_s");
    size_t on = 0, off = 0;
    for (size_t i = 0; i < s->nrows; i++) {
        double t = col(s, i, "t"), u = col(s, i, "u"), S = col(s, i, "S");
        if (fabs(t - ts) < 1e-6)
            continue;
        if (u > 0.5)
            ck_assert_msg(S > 0, "full thrust at t = %g s with S = %g", t, S), on++;
        else
            ck_assert_msg(S < 0, "engine off at t = %g s with S = %g", t, S), off++;
        ck_assert_msg((t < ts) == (u < 0.5), "thrust %g at t = %g s, t_s = %g", u, t, ts);
    }
    ck_assert_msg(on > 10 && off > 10, "arcs: %zu on, %zu off", on, off);
    ck_assert(pt_out(&r, "S_coast_max") < 0);
    ck_assert(pt_out(&r, "S_burn_min") > 0);
    tl_result_free(&r);
}
END_TEST

/* (5.115) without thrust is Kepler's motion: E = V²/2 - μ/r and
 * c = x V_y - (y + R) V_x constant along the coast. */
START_TEST(coast_conserves_energy_and_angular_momentum)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_run_ok(lun(), v, "exact", &r);
    const tl_series *s = landing(&r);
    double mu = pt_get(lun(), v, "mu") * 1e9, R = pt_get(lun(), v, "r_moon") * 1e3;
    double E0 = NAN, c0 = NAN;
    size_t n = 0;
    for (size_t i = 0; i < s->nrows && col(s, i, "u") < 0.5; i++, n++) {
        double x = col(s, i, "x"), Y = col(s, i, "y") + R, vx = col(s, i, "Vx"),
               vy = col(s, i, "Vy");
        double E = 0.5 * (vx * vx + vy * vy) - mu / hypot(x, Y), c = x * vy - Y * vx;
        if (i == 0)
            E0 = E, c0 = c;
        pt_near(E, E0, 1e-7 * fabs(E0), "energy on the coast");
        pt_near(c, c0, 1e-8 * fabs(c0), "angular momentum on the coast");
    }
    ck_assert_msg(n > 50, "only %zu coast rows", n);
    /* and the start is the book's: 100 km, 1600 m/s, -5 deg */
    pt_near(col(s, 0, "h"), 100e3, 1e-2, "h(t0)"); /* the coast is flown back from t_s */
    pt_near(col(s, 0, "V"), 1600.0, 1e-4, "V(t0)");
    pt_near(col(s, 0, "Vy"), 1600.0 * sin(-5 * TL_DEG2RAD), 1e-4, "V_y(t0)");
    tl_result_free(&r);
}
END_TEST

/* m_k = m0 exp(-int a dt / I) with a = I ṁ/m, the thrust acceleration,
 * and m_k = m0 - int ṁ dt: by the trapezoid rule on the series. */
static void tsiolkovsky(const char *method, double tol)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_set(lun(), v, "step", 1);
    pt_run_ok(lun(), v, method, &r);
    const tl_series *s = landing(&r);
    double I = pt_get(lun(), v, "isp"), m0 = pt_get(lun(), v, "m0");
    double dv = 0, fuel = 0;
    for (size_t i = 1; i < s->nrows; i++) {
        double dt = col(s, i, "t") - col(s, i - 1, "t");
        double a0 = I * col(s, i - 1, "mdot") / col(s, i - 1, "m"),
               a1 = I * col(s, i, "mdot") / col(s, i, "m");
        dv += 0.5 * dt * (a0 + a1);
        fuel += 0.5 * dt * (col(s, i - 1, "mdot") + col(s, i, "mdot"));
    }
    double mk = pt_out(&r, "m_k");
    pt_near(m0 * exp(-dv / I), mk, tol * mk, "Tsiolkovsky: m0 exp(-int a dt/I)");
    pt_near(m0 - fuel, mk, tol * mk, "m0 - int mdot dt");
    tl_result_free(&r);
}

START_TEST(mass_follows_tsiolkovsky)
{
    tsiolkovsky("exact", 1e-5);
    tsiolkovsky("penalty", 2e-3);
}
END_TEST

/* The adjoint gradient of J (5.119) against central differences of J,
 * at the start control and at one turned down by 5° (tight forward passes). */
START_TEST(penalty_gradient_matches_finite_differences)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(lun(), v);
    lunar L;
    pen_setup ps;
    double *u;
    tl_error err;
    ck_assert_msg(tl_lunar_penalty_setup(v, &L, &ps, &u, &err) == TL_OK, "%s", err.msg);
    ps.p.user = &L;
    ps.o.rtol = 1e-11;
    static const double ax[5] = {1e-5, 1e-8, 1e-5, 1e-8, 1e-8};
    static const double al[5] = {1e-12, 1e-9, 1e-12, 1e-9, 1e-10};
    ps.o.atol_x = ax;
    ps.o.atol_lam = al;
    size_t n = ps.nnodes * 2;
    double *g = malloc(n * sizeof *g), J;
    ck_assert(g != NULL);
    for (int c = 0; c < 2; c++) {
        if (c == 1)
            for (size_t j = 0; j < ps.nnodes; j++)
                u[2 * j] -= 5 * TL_DEG2RAD;
        ck_assert_msg(tl_grad_gradient(&ps.p, &ps.o, u, g, &J, &err) == TL_OK, "%s", err.msg);
        double gmax[2] = {0, 0};
        for (size_t k = 0; k < n; k++)
            gmax[k % 2] = fmax(gmax[k % 2], fabs(g[k]));
        int checked = 0;
        for (size_t k = 0; k < n && checked < 8; k += 2 * 17 + 1) {
            size_t i = k % 2;
            if (fabs(g[k]) < 0.2 * gmax[i])
                continue;
            double h = i == 0 ? 1e-4 : 1e-2, s0 = u[k];
            tl_grad_out o1, o2;
            u[k] = s0 + h;
            ck_assert(tl_grad_evaluate(&ps.p, &ps.o, u, &o1, &err) == TL_OK);
            u[k] = s0 - h;
            ck_assert(tl_grad_evaluate(&ps.p, &ps.o, u, &o2, &err) == TL_OK);
            u[k] = s0;
            double fd = (o1.J - o2.J) / (2 * h);
            ck_assert_msg(fabs(g[k] - fd) <= 0.01 * fabs(fd),
                          "control %d, node %zu, %s: adjoint %.8g, differences %.8g", c,
                          k / 2, i ? "mdot" : "theta", g[k], fd);
            checked++;
        }
        ck_assert_msg(checked >= 4, "only %d nodes checked", checked);
    }
    free(g);
    free(u);
}
END_TEST

/* The maximum principle's optimum of (5.119) bounds the gradient method
 * from below, and it carries at least the soft landing's mass (the
 * penalty only relaxes the end: J_opt <= -m_exact). */
START_TEST(penalty_against_the_optimum_of_its_functional)
{
    double v[TL_MAX_PARAMS];
    tl_result re, rp;
    pt_defaults(lun(), v);
    pt_run_ok(lun(), v, "exact", &re);
    pt_run_ok(lun(), v, "penalty", &rp);
    double m_exact = pt_out(&re, "m_k"), J = pt_out(&rp, "J"), Jopt = pt_out(&rp, "J_opt");
    double w = pt_get(lun(), v, "w"), vopt = pt_out(&rp, "V_k_opt");
    pt_near(Jopt, -pt_out(&rp, "m_k_opt") + w * vopt * vopt, 1e-6, "J_opt from its parts");
    ck_assert_msg(Jopt <= -m_exact, "J_opt = %.6f above -m_exact = %.6f", Jopt, -m_exact);
    ck_assert_msg(pt_out(&rp, "m_k_opt") >= m_exact, "penalty optimum below the exact mass");
    ck_assert_msg(J >= Jopt - 1e-6 * fabs(Jopt), "gradient J = %.6f below the optimum %.6f",
                  J, Jopt);
    ck_assert_msg(J - Jopt <= 0.005 * fabs(Jopt), "gradient J = %.6f, optimum %.6f", J, Jopt);
    /* the start was worse: the method improved J */
    const tl_series *h = rp.history;
    ck_assert(h && h->nrows > 10);
    ck_assert(tl_series_get(h, 0, 1) > J);
    /* the penalty leaves the velocity the book warns of, the exact none */
    ck_assert(pt_out(&rp, "V_k") > 10 * pt_out(&re, "V_k"));
    tl_result_free(&re);
    tl_result_free(&rp);
}
END_TEST

/* The book's adjoint (5.123) is the gradient at x1 = 0: shooting with it
 * lands softly but lighter, and the maximum principle fails on it. */
START_TEST(the_books_adjoint_is_not_optimal_here)
{
    double v[TL_MAX_PARAMS];
    tl_result re, rb;
    pt_defaults(lun(), v);
    pt_run_ok(lun(), v, "exact", &re);
    pt_set(lun(), v, "adjoint", 1);
    pt_run_ok(lun(), v, "exact", &rb);
    ck_assert(pt_out(&rb, "V_k") < 1.0);
    ck_assert_msg(pt_out(&rb, "m_k") < pt_out(&re, "m_k") - 10, "book adjoint %g, exact %g",
                  pt_out(&rb, "m_k"), pt_out(&re, "m_k"));
    tl_result_free(&re);
    tl_result_free(&rb);
}
END_TEST

/* Esc: the iterate hook asks to stop after a few iterates; the run ends
 * TL_OK with the best iterate, marked interrupted. */
static int stop_after_3(void *ctx, const tl_iter_info *it)
{
    (void)ctx;
    return it->iteration >= 3;
}

START_TEST(a_user_stop_keeps_the_best_iterate)
{
    static const char *const m[] = {"exact", "penalty"};
    for (int k = 0; k < 2; k++) {
        double v[TL_MAX_PARAMS];
        tl_result r;
        pt_defaults(lun(), v);
        tl_run_opts o = {.method = (tl_method)tl_problem_method_find(lun(), m[k]),
                         .iterate = stop_after_3};
        tl_result_init(&r);
        ck_assert_msg(tl_problem_run(lun(), v, &o, &r) == TL_OK, "%s: %s", m[k], r.message);
        ck_assert_msg(r.interrupted, "%s: not marked interrupted", m[k]);
        ck_assert_int_eq(r.interrupted_after, 4);
        ck_assert(r.interrupted_at >= 0 && r.interrupted_at <= 3);
        ck_assert(r.history && r.history->nrows == 4);
        ck_assert(pt_out(&r, "m_k") > 0 && pt_out(&r, "m_k") < 15000);
        tl_result_free(&r);
    }
}
END_TEST

static void refused(const char *name, double value, const char *name2, double value2,
                    const char *word)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(lun(), v);
    pt_set(lun(), v, name, value);
    if (name2)
        pt_set(lun(), v, name2, value2);
    tl_run_opts o = {0};
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(lun(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, word) != NULL, "message without %s: %s", word, r.message);
    tl_result_free(&r);
}

START_TEST(bad_input_is_named)
{
    refused("v0", 1700, "theta0", 0, "v0");        /* never comes down */
    refused("v0", 2900, NULL, 0, "escape");        /* not a closed orbit */
    refused("mdot_max", 5, NULL, 0, "mdot_max");   /* cannot hold its weight */
    refused("theta0", 5, NULL, 0, "theta0");       /* a climb: out of range */
    refused("w", 0, NULL, 0, "w");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("lunar");
    TCase *tc = tcase_create("lunar");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, exact_lands_softly_on_the_surface);
    tcase_add_test(tc, switching_function_has_the_sign_of_the_thrust);
    tcase_add_test(tc, a_low_start_burns_from_t0);
    tcase_add_test(tc, coast_conserves_energy_and_angular_momentum);
    tcase_add_test(tc, mass_follows_tsiolkovsky);
    tcase_add_test(tc, penalty_gradient_matches_finite_differences);
    tcase_add_test(tc, penalty_against_the_optimum_of_its_functional);
    tcase_add_test(tc, the_books_adjoint_is_not_optimal_here);
    tcase_add_test(tc, a_user_stop_keeps_the_best_iterate);
    tcase_add_test(tc, bad_input_is_named);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
