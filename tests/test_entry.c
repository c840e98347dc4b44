/* entry (LAB 5, sections 4.3-4.4) against independent truth: the book's
 * variant table, closed forms (straight-line deceleration at constant
 * density without gravity), the planar model, mirror symmetry, the other
 * integrator, quadrature of the printed series and the heating formulas
 * (4.28)-(4.34) applied to the series by hand. No number here comes from
 * the program's output. Parameters are set by name (problem_test.h). */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "app/app.h"
#include "constants.h"
#include "problem.h"
#include "problem_test.h"
#include "problems/entry_common.h"

/* The book's variant table (L3188-L3208): sigma_x, K, gamma, V, theta,
 * T_р, H_м (kJ/kg), eps, rho_м. */
static const double book[20][9] = {
    {2e-4, 0.2, 30, 7500, -2, 1500, 700, 0.7, 1100},
    {2e-4, 0.3, 50, 7600, -3, 2100, 1000, 0.75, 1300},
    {2e-4, 0.35, 20, 7400, -3, 1900, 800, 0.75, 1400},
    {2e-4, 0.4, 80, 7600, -2, 1800, 1400, 0.6, 2000},
    {2.5e-4, 0.2, 15, 7500, -4, 2000, 900, 0.85, 1600},
    {2.5e-4, 0.25, 55, 8000, -4, 2100, 800, 0.75, 1400},
    {2.5e-4, 0.3, 30, 7400, -3, 1700, 800, 0.75, 1300},
    {2.5e-4, 0.35, 75, 8100, -4, 2200, 1200, 0.6, 1500},
    {3e-4, 0.2, 25, 7500, -4, 2100, 900, 0.75, 1400},
    {3e-4, 0.25, 60, 8100, -5, 2200, 900, 0.7, 1500},
    {3e-4, 0.35, 30, 7700, -4, 1600, 900, 0.9, 1100},
    {3e-4, 0.4, 80, 7800, -5, 2200, 1000, 0.75, 1500},
    {3.5e-4, 0.2, 15, 7500, -3, 1400, 1000, 0.85, 1600},
    {3.5e-4, 0.3, 70, 7600, -3, 2100, 1000, 0.75, 1400},
    {3.5e-4, 0.4, 75, 7700, -2, 2100, 900, 0.75, 1400},
    {3.5e-4, 0.5, 80, 7900, -4, 2200, 1200, 0.6, 1500},
    {4e-4, 0.2, 35, 7700, -4, 2100, 700, 0.65, 1800},
    {4e-4, 0.3, 65, 7600, -3, 2000, 1000, 0.85, 1500},
    {4e-4, 0.4, 75, 7500, -3, 1900, 1400, 0.9, 1800},
    {4e-4, 0.5, 60, 7900, -4, 2000, 1000, 0.75, 1400},
};

/* The columns of the variant table, in the order of book[][]. */
static const char *const book_cols[9] = {"sigma_x", "K",     "roll", "v0",   "theta0",
                                         "t_abl",   "h_abl", "eps",  "rho_m"};

static const tl_problem *prob(const char *id)
{
    return pt_problem(id);
}

/* Shown values of book variant v (1-based) with the lab's fixed inputs. */
static void variant_values(int v, double *shown)
{
    const tl_problem *p = prob("entry");
    pt_defaults(p, shown);
    for (size_t k = 0; k < 9; k++)
        pt_set(p, shown, book_cols[k], book[v - 1][k]);
}

static int idx(const char *id, const char *name)
{
    const tl_problem *p = prob(id);
    int k = tl_param_find(p->params, p->nparams, name);
    ck_assert_msg(k >= 0, "no parameter %s", name);
    return k;
}

static const char *method_id(tl_method m)
{
    return m == TL_METHOD_BOOK ? "book" : "accurate";
}

static tl_status run_as(const char *id, const double *shown, tl_method m, tl_result *res)
{
    const tl_problem *p = prob(id);
    int k = tl_problem_method_find(p, method_id(m));
    ck_assert_int_ge(k, 0);
    tl_run_opts o = {.method = (tl_method)k};
    tl_result_init(res);
    return tl_problem_run(p, shown, &o, res);
}

static void run_ok(const char *id, const double *shown, tl_method m, tl_result *res)
{
    pt_run_ok(prob(id), shown, method_id(m), res);
}

/* A summary value the run must have set. */
static double sv(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

static int col(const tl_series *s, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s in %s", name, s->name);
    return c;
}

static double at(const tl_series *s, size_t r, const char *name)
{
    return tl_series_get(s, r, (size_t)col(s, name));
}

static tl_series *series(const tl_result *r, const char *name)
{
    tl_series *s = tl_result_series(r, name);
    ck_assert_msg(s != NULL, "no series %s", name);
    return s;
}

/* Trapezoidal integral of column y over t. */
static double trapz(const tl_series *s, const char *y)
{
    double sum = 0.0;
    for (size_t r = 1; r < s->nrows; r++)
        sum += 0.5 * (at(s, r, y) + at(s, r - 1, y)) * (at(s, r, "t") - at(s, r - 1, "t"));
    return sum;
}

/* ---- the variant table and the lab's run -------------------------------- */

START_TEST(installed_variants_are_the_books_table)
{
    const tl_problem *p = prob("entry");
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 20);
    for (size_t n = 1; n <= 20; n++) {
        double shown[TL_MAX_PARAMS];
        ck_assert_int_eq(tl_app_values(p, &v, n, shown, &err), TL_OK);
        for (size_t k = 0; k < 9; k++)
            TL_ASSERT_NEAR(pt_get(p, shown, book_cols[k]), book[n - 1][k],
                           1e-12 * fabs(book[n - 1][k]));
        TL_ASSERT_NEAR(shown[idx("entry", "h0")], 120, 0);  /* L3179 */
        TL_ASSERT_NEAR(shown[idx("entry", "hk")], 9, 0);    /* L3179 */
        TL_ASSERT_NEAR(shown[idx("entry", "rn")], 3, 0);    /* L3185 */
        TL_ASSERT_NEAR(shown[idx("entry", "dt")], 1, 0);    /* L3212 */
        TL_ASSERT_NEAR(shown[idx("entry", "print")], 10, 0); /* L3234 */
    }
    tl_variants_free(&v);
}
END_TEST

START_TEST(every_variant_runs_to_the_end_height)
{
    int v = _i;
    double shown[TL_MAX_PARAMS];
    variant_values(v, shown);
    tl_result r;
    run_ok("entry", shown, TL_METHOD_ACCURATE, &r);
    TL_ASSERT_NEAR(sv(&r, "h_f"), 9e3, 1e-3);
    ck_assert(sv(&r, "skip_out") == 0.0);
    const tl_series *pr = series(&r, "print"), *full = series(&r, "full");
    ck_assert_ptr_eq(r.series[0], pr); /* the main table is the print table */
    double tf = sv(&r, "t_f");
    /* rows every 10 s from 0, then the end point at h_k */
    for (size_t k = 0; k + 1 < pr->nrows; k++)
        TL_ASSERT_NEAR(at(pr, k, "t"), 10.0 * (double)k, 1e-9);
    TL_ASSERT_NEAR(at(pr, pr->nrows - 1, "t"), tf, 1e-9);
    ck_assert_uint_eq(pr->nrows, (size_t)ceil(tf / 10.0 - 1e-9) + 1);
    TL_ASSERT_NEAR(at(pr, pr->nrows - 1, "h"), 9e3, 1e-3);
    TL_ASSERT_NEAR(at(full, full->nrows - 1, "h"), 9e3, 1e-3);
    TL_ASSERT_NEAR(at(full, 0, "h"), 120e3, 0);
    TL_ASSERT_NEAR(at(full, 0, "V"), book[v - 1][3], 0);
    TL_ASSERT_NEAR(at(full, 0, "theta"), book[v - 1][4] * TL_DEG2RAD, 1e-15);
    /* the full series has every second and the events; all finite, in order,
     * above h_k and below the entry height */
    ck_assert_uint_ge(full->nrows, (size_t)floor(tf) + 1);
    for (size_t k = 0; k < full->nrows; k++) {
        for (size_t c = 0; c < full->ncols; c++)
            ck_assert_msg(isfinite(tl_series_get(full, k, c)), "row %zu column %zu", k, c);
        if (k > 0)
            ck_assert(at(full, k, "t") > at(full, k - 1, "t"));
        ck_assert(at(full, k, "h") >= 9e3 - 1e-3 && at(full, k, "h") <= 120e3 + 1.0);
    }
    /* a constant roll, as the variant gives it */
    TL_ASSERT_NEAR(at(full, full->nrows / 2, "gamma"), book[v - 1][2] * TL_DEG2RAD, 1e-15);
    tl_result_free(&r);
}
END_TEST

/* Load factors (4.2), q, rho (1.64), g (1.54) and the heating chain
 * (4.28)-(4.34) recomputed by hand from h and V on every printed row. */
START_TEST(point_quantities_follow_the_books_formulas)
{
    double shown[TL_MAX_PARAMS];
    variant_values(_i, shown);
    const double *b = book[_i - 1];
    tl_result r;
    run_ok("entry", shown, TL_METHOD_ACCURATE, &r);
    const tl_series *s = series(&r, "print");
    double sig = b[0], K = b[1], Tp = b[5], H = b[6] * 1e3, eps = b[7], rhom = b[8];
    for (size_t k = 0; k < s->nrows; k++) {
        double h = at(s, k, "h"), V = at(s, k, "V");
        double rho = 1.225 * exp(-h / 7100.0), q = rho * V * V / 2;
        double g = 9.81 * pow(6371e3 / (6371e3 + h), 2);
        double fk = 2.6e-5 * sqrt(rho / 3.0) * pow(V, 3.25);
        double Teq = pow(fk / (eps * 5.67e-8), 0.25);
        double fp = fk - eps * 5.67e-8 * pow(Tp, 4);
        TL_ASSERT_NEAR(at(s, k, "rho"), rho, 1e-12 * rho);
        TL_ASSERT_NEAR(at(s, k, "q"), q, 1e-12 * q);
        TL_ASSERT_NEAR(at(s, k, "g"), g, 1e-12 * g);
        TL_ASSERT_NEAR(at(s, k, "nx"), sig * q, 1e-12 * sig * q);
        TL_ASSERT_NEAR(at(s, k, "ny"), K * sig * q, 1e-12 * sig * q);
        TL_ASSERT_NEAR(at(s, k, "n"), sqrt(1 + K * K) * sig * q, 1e-12 * sig * q);
        TL_ASSERT_NEAR(at(s, k, "fk"), fk, 1e-12 * fk);
        TL_ASSERT_NEAR(at(s, k, "Tw"), Teq < Tp ? Teq : Tp, 1e-9 * Tp);
        TL_ASSERT_NEAR(at(s, k, "ddot"), fp > 0 ? fp / (rhom * H) : 0.0, 1e-15);
        TL_ASSERT_NEAR(at(s, k, "L"), at(s, k, "lambda") * 6371e3, 1e-6);
        TL_ASSERT_NEAR(at(s, k, "Lc"), at(s, k, "phi") * 6371e3, 1e-6);
    }
    tl_result_free(&r);
}
END_TEST

/* ---- independent facts ---------------------------------------------------- */

START_TEST(the_two_integrators_agree)
{
    double shown[TL_MAX_PARAMS];
    variant_values(_i, shown);
    tl_result a, b;
    run_ok("entry", shown, TL_METHOD_ACCURATE, &a);
    run_ok("entry", shown, TL_METHOD_BOOK, &b);
    ck_assert_str_eq(a.method, "accurate: CVODE (Adams, rtol 1e-12), events by root finding");
    ck_assert_str_eq(b.method, "book: classical RK4, fixed step dt (the lab: 1 s)");
    TL_ASSERT_NEAR(sv(&b, "n_max"), sv(&a, "n_max"), 0.005 * sv(&a, "n_max"));
    TL_ASSERT_NEAR(sv(&b, "Q"), sv(&a, "Q"), 0.01 * sv(&a, "Q"));
    TL_ASSERT_NEAR(sv(&b, "t_f"), sv(&a, "t_f"), 0.01 * sv(&a, "t_f"));
    TL_ASSERT_NEAR(sv(&b, "L"), sv(&a, "L"), 0.01 * sv(&a, "L"));
    TL_ASSERT_NEAR(sv(&b, "delta"), sv(&a, "delta"), 0.01 * sv(&a, "delta") + 1e-9);
    /* the book's table: the RK4 rows fall on whole seconds */
    const tl_series *full = series(&b, "full");
    for (size_t k = 0; k < 50; k++)
        TL_ASSERT_NEAR(at(full, k, "t"), (double)k, 1e-9);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

START_TEST(total_heat_is_the_integral_of_the_heat_flux)
{
    int v = 1 + _i % 20;
    tl_method m = _i < 20 ? TL_METHOD_ACCURATE : TL_METHOD_BOOK;
    double shown[TL_MAX_PARAMS];
    variant_values(v, shown);
    tl_result r;
    run_ok("entry", shown, m, &r);
    const tl_series *full = series(&r, "full");
    double Q = sv(&r, "Q");
    /* (4.29) by the trapezoidal rule over the 1-s series */
    TL_ASSERT_NEAR(trapz(full, "fk"), Q, 2e-4 * Q);
    TL_ASSERT_NEAR(at(full, full->nrows - 1, "Q"), Q, 1e-9 * Q);
    /* (4.35) likewise for the ablated thickness */
    double d = sv(&r, "delta");
    TL_ASSERT_NEAR(trapz(full, "ddot"), d, 2e-3 * d + 1e-12);
    /* the maxima are those of the series (the series holds the exact peaks) */
    double nmax = 0, fkmax = 0;
    for (size_t k = 0; k < full->nrows; k++) {
        nmax = fmax(nmax, at(full, k, "n"));
        fkmax = fmax(fkmax, at(full, k, "fk"));
    }
    TL_ASSERT_NEAR(sv(&r, "n_max"), nmax, 1e-12 * nmax);
    TL_ASSERT_NEAR(sv(&r, "fk_max"), fkmax, 1e-12 * fkmax);
    tl_result_free(&r);
}
END_TEST

START_TEST(ablation_only_inside_its_interval)
{
    int v = 1 + _i % 20;
    tl_method m = _i < 20 ? TL_METHOD_ACCURATE : TL_METHOD_BOOK;
    double shown[TL_MAX_PARAMS];
    variant_values(v, shown);
    tl_result r;
    run_ok("entry", shown, m, &r);
    const tl_series *full = series(&r, "full");
    double Tp = book[v - 1][5], eps = book[v - 1][7];
    double fk_abl = eps * 5.67e-8 * pow(Tp, 4); /* (4.31) with T_w = T_р */
    int ablates = 0;
    for (size_t k = 0; k < full->nrows; k++)
        ablates |= at(full, k, "fk") > fk_abl * (1 + 1e-9);
    ck_assert_int_eq(sv(&r, "ablation") != 0.0, ablates);
    if (!ablates) {
        tl_result_free(&r);
        return;
    }
    double t1 = sv(&r, "t1"), t2 = sv(&r, "t2"), d = sv(&r, "delta");
    ck_assert(t1 < t2 && d > 0);
    ck_assert(sv(&r, "n_ablation") == 1.0);
    for (size_t k = 0; k < full->nrows; k++) {
        double t = at(full, k, "t"), dk = at(full, k, "delta");
        if (k > 0)
            ck_assert(dk >= at(full, k - 1, "delta") - 1e-6 * d); /* never decreases */
        /* "zero" and "constant" to 1e-6 of delta: CVODE's interpolation
         * inside the step that crosses t1 (or t2) leaks a few 1e-10 m */
        if (t <= t1)
            TL_ASSERT_NEAR(dk, 0.0, 1e-6 * d);
        if (t >= t2)
            TL_ASSERT_NEAR(dk, d, 1e-6 * d);
        if (t > t1 + 1e-6 && t < t2 - 1e-6) {
            ck_assert(at(full, k, "ddot") > 0.0);
            TL_ASSERT_NEAR(at(full, k, "Tw"), Tp, 1e-9 * Tp);
        } else if (t < t1 - 1e-6 || t > t2 + 1e-6) {
            ck_assert(at(full, k, "Tw") < Tp && at(full, k, "ddot") == 0.0);
        }
    }
    /* at t1 and t2 the wall is at T_р: f_k = eps sigma T_р^4 (4.32) */
    tl_result_free(&r);
}
END_TEST

START_TEST(no_ablation_below_the_destruction_temperature)
{
    double shown[TL_MAX_PARAMS];
    variant_values(3, shown);
    shown[idx("entry", "t_abl")] = 4000; /* far above the hottest wall */
    tl_result r;
    run_ok("entry", shown, TL_METHOD_ACCURATE, &r);
    double Teq = pow(sv(&r, "fk_max") / (0.75 * 5.67e-8), 0.25); /* (4.31) */
    ck_assert_msg(Teq < 4000, "T_eq = %g", Teq);
    ck_assert(sv(&r, "ablation") == 0.0);
    ck_assert(sv(&r, "n_ablation") == 0.0);
    /* no interval: t1 and t2 are not computed (shown so, never as 0) */
    ck_assert(!tl_result_find(&r, "t1")->set && !tl_result_find(&r, "t2")->set);
    TL_ASSERT_NEAR(sv(&r, "delta"), 0.0, 0);
    TL_ASSERT_NEAR(sv(&r, "Tw_max"), Teq, 1e-9 * Teq);
    const tl_series *full = series(&r, "full");
    for (size_t k = 0; k < full->nrows; k++) {
        TL_ASSERT_NEAR(at(full, k, "delta"), 0.0, 0);
        ck_assert(at(full, k, "Tw") < 4000);
    }
    /* the same trajectory as with ablation: heating does not act back */
    double shown2[TL_MAX_PARAMS];
    variant_values(3, shown2);
    tl_result r2;
    run_ok("entry", shown2, TL_METHOD_ACCURATE, &r2);
    TL_ASSERT_NEAR(sv(&r2, "Q"), sv(&r, "Q"), 1e-7 * sv(&r, "Q"));
    ck_assert(sv(&r2, "ablation") != 0.0);
    tl_result_free(&r);
    tl_result_free(&r2);
}
END_TEST

START_TEST(a_side_roll_turns_the_vehicle_and_shortens_the_range)
{
    double s0[TL_MAX_PARAMS], s90[TL_MAX_PARAMS], sm90[TL_MAX_PARAMS];
    int v = 1 + _i;
    variant_values(v, s0);
    variant_values(v, s90);
    variant_values(v, sm90);
    s0[idx("entry", "roll")] = 0;
    s90[idx("entry", "roll")] = 90;
    sm90[idx("entry", "roll")] = -90;
    tl_result a, b, c;
    run_ok("entry", s0, TL_METHOD_ACCURATE, &a);
    run_ok("entry", s90, TL_METHOD_ACCURATE, &b);
    run_ok("entry", sm90, TL_METHOD_ACCURATE, &c);
    /* gamma = 0: the motion stays in the initial plane (the equator) */
    TL_ASSERT_NEAR(sv(&a, "Lc"), 0.0, 1e-6);
    /* gamma = 90 deg: no vertical lift, the lift turns the plane */
    ck_assert_msg(fabs(sv(&b, "Lc")) > 10e3, "crossrange %g m", sv(&b, "Lc"));
    ck_assert_msg(sv(&b, "L") < sv(&a, "L"), "downrange %g >= %g m", sv(&b, "L"), sv(&a, "L"));
    /* the right bank (gamma > 0) goes south; the mirror image goes north */
    ck_assert(sv(&b, "Lc") < 0.0);
    TL_ASSERT_NEAR(sv(&c, "Lc"), -sv(&b, "Lc"), 1e-6 * fabs(sv(&b, "Lc")));
    TL_ASSERT_NEAR(sv(&c, "L"), sv(&b, "L"), 1e-6 * sv(&b, "L"));
    TL_ASSERT_NEAR(sv(&c, "n_max"), sv(&b, "n_max"), 1e-6 * sv(&b, "n_max"));
    tl_result_free(&a);
    tl_result_free(&b);
    tl_result_free(&c);
}
END_TEST

/* With K = 0 (any roll) or gamma = 0 the 3-D motion stays in the plane
 * and (4.24)-(4.25) reduce to (4.27). */
static void planar_agrees(int v, double K, double roll, tl_method m)
{
    double shown[TL_MAX_PARAMS];
    variant_values(v, shown);
    shown[idx("entry", "K")] = K;
    shown[idx("entry", "roll")] = roll;
    tl_result a, b;
    run_ok("entry", shown, m, &a);
    run_ok("entry2d", shown, m, &b);
    /* to the integrator's accuracy (CVODE rtol 1e-9: a few 1e-8 globally) */
    static const char *names[] = {"n_max", "Q", "t_f", "V_f", "L", "fk_max", "theta_f"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        TL_ASSERT_NEAR(sv(&b, names[i]), sv(&a, names[i]), 1e-6 * fabs(sv(&a, names[i])));
    TL_ASSERT_NEAR(sv(&b, "delta"), sv(&a, "delta"), 1e-5 * sv(&a, "delta") + 1e-12);
    TL_ASSERT_NEAR(sv(&a, "Lc"), 0.0, 1e-6);
    const tl_series *p3 = series(&a, "print"), *p2 = series(&b, "print");
    ck_assert_uint_eq(p2->nrows, p3->nrows);
    for (size_t k = 0; k < p3->nrows; k++) {
        TL_ASSERT_NEAR(at(p2, k, "t"), at(p3, k, "t"), 1e-7 * at(p3, k, "t"));
        TL_ASSERT_NEAR(at(p2, k, "h"), at(p3, k, "h"), 1e-2);
        TL_ASSERT_NEAR(at(p2, k, "V"), at(p3, k, "V"), 1e-6 * at(p3, k, "V"));
        TL_ASSERT_NEAR(at(p2, k, "theta"), at(p3, k, "theta"), 1e-7);
        TL_ASSERT_NEAR(at(p2, k, "L"), at(p3, k, "L"), 0.1);
    }
    tl_result_free(&a);
    tl_result_free(&b);
}

START_TEST(planar_and_3d_agree_without_lift)
{
    planar_agrees(1 + _i, 0.0, 45.0, TL_METHOD_ACCURATE);
    planar_agrees(1 + _i, 0.0, 45.0, TL_METHOD_BOOK);
}
END_TEST

START_TEST(planar_and_3d_agree_without_roll)
{
    planar_agrees(1 + _i, book[_i][1], 0.0, TL_METHOD_ACCURATE);
}
END_TEST

/* Constant density, no gravity, no lift: dV/dt = -sigma_x g0 rho V^2/2,
 * so V(t) = V0/(1 + V0 sigma_x g0 rho t/2), along a straight line in space
 * (r cos theta stays the distance of the line from the centre). */
static double const_rho(double h)
{
    (void)h;
    return 1e-2;
}

static double no_gravity(double h)
{
    (void)h;
    return 0.0;
}

static void closed_form(int planar, tl_ode_method m, double tol)
{
    tl_entry_case c = {0};
    tl_entry_model_book(&c.model);
    c.model.density = const_rho;
    c.model.hn = INFINITY;
    c.model.gravity = no_gravity;
    c.planar = planar;
    c.veh = (tl_entry_vehicle){2e-4, 0.0, 3.0, 0.8, 5000, 1e6, 1500};
    c.roll = 30 * TL_DEG2RAD;
    c.V0 = 7500;
    c.theta0 = -60 * TL_DEG2RAD;
    c.h0 = 120e3;
    c.hk = 9e3;
    c.tmax = 1000;
    c.dt = 1;
    c.print_dt = 10;
    c.method = m;
    size_t nc;
    const tl_column *cols = tl_entry_columns(planar, &nc);
    tl_series *full = tl_series_new("full", cols, nc);
    tl_entry_out o;
    tl_error err;
    ck_assert_msg(tl_entry_simulate(&c, NULL, full, &o, &err) == TL_OK, "%s", err.msg);
    double k = 7500 * 2e-4 * 9.81 * 1e-2 / 2, r0 = 6371e3 + 120e3;
    double dist = r0 * cos(c.theta0);
    ck_assert_uint_ge(full->nrows, 20);
    for (size_t i = 0; i < full->nrows; i++) {
        double t = at(full, i, "t"), V = 7500 / (1 + k * t);
        TL_ASSERT_NEAR(at(full, i, "V"), V, tol * V);
        double r = 6371e3 + at(full, i, "h");
        TL_ASSERT_NEAR(r * cos(at(full, i, "theta")), dist, tol * dist);
        /* the path length is the integral of V: s = ln(1 + k t) V0/k */
        double s = log(1 + k * t) * 7500 / k;
        double r_line = sqrt(r0 * r0 + s * s - 2 * r0 * s * sin(-c.theta0));
        TL_ASSERT_NEAR(r, r_line, tol * r0);
    }
    TL_ASSERT_NEAR(o.h_end, 9e3, 1e-3);
    tl_series_free(full);
}

START_TEST(constant_density_without_gravity_matches_the_closed_form)
{
    closed_form(0, TL_ODE_CVODE, 1e-7);
    closed_form(1, TL_ODE_CVODE, 1e-7);
    /* RK4 with dt = 1 s: its truncation error here is 1.2e-7 of V (checked
     * by hand on V' = -a V^2, a V0 = 0.074 1/s) */
    closed_form(0, TL_ODE_RK4, 3e-7);
    closed_form(1, TL_ODE_RK4, 3e-7);
}
END_TEST

/* ---- settings, edges and failures ---------------------------------------- */

START_TEST(print_interval_and_step_are_settable)
{
    double shown[TL_MAX_PARAMS];
    variant_values(7, shown);
    shown[idx("entry", "print")] = 15;
    shown[idx("entry", "dt")] = 0.5;
    tl_result r, ref;
    run_ok("entry", shown, TL_METHOD_BOOK, &r);
    const tl_series *pr = series(&r, "print"), *full = series(&r, "full");
    for (size_t k = 0; k + 1 < pr->nrows; k++)
        TL_ASSERT_NEAR(at(pr, k, "t"), 15.0 * (double)k, 1e-9);
    for (size_t k = 0; k < 20; k++)
        TL_ASSERT_NEAR(at(full, k, "t"), 0.5 * (double)k, 1e-9);
    variant_values(7, shown);
    run_ok("entry", shown, TL_METHOD_ACCURATE, &ref);
    /* RK4 with half the step is closer still */
    TL_ASSERT_NEAR(sv(&r, "n_max"), sv(&ref, "n_max"), 1e-5 * sv(&ref, "n_max"));
    tl_result_free(&r);
    tl_result_free(&ref);
}
END_TEST

START_TEST(compare_shows_the_other_integrator)
{
    double shown[TL_MAX_PARAMS];
    variant_values(12, shown);
    shown[idx("entry", "compare")] = 1;
    tl_result r;
    run_ok("entry", shown, TL_METHOD_ACCURATE, &r);
    ck_assert_ptr_nonnull(tl_result_series(&r, "other"));
    const tl_summary_item *it = tl_result_find(&r, "cmp_method");
    ck_assert_ptr_nonnull(it);
    ck_assert_str_eq(it->text, "book: classical RK4, fixed step dt (the lab: 1 s)");
    double other = sv(&r, "cmp_n_max"), diff = sv(&r, "diff_n_max");
    TL_ASSERT_NEAR(diff, 100 * (sv(&r, "n_max") - other) / other, 1e-9);
    ck_assert(fabs(diff) < 0.5);
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const char *name, double value, const char *want)
{
    double shown[TL_MAX_PARAMS];
    variant_values(1, shown);
    shown[idx("entry", name)] = value;
    tl_result r;
    ck_assert_int_eq(run_as("entry", shown, TL_METHOD_ACCURATE, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, want);
    ck_assert_uint_eq(r.nseries, 0);
    tl_result_free(&r);
}

START_TEST(invalid_inputs_are_refused_with_the_reason)
{
    expect_refused("theta0", 1, "theta0 = 1 is out of range: allowed -89 <= theta0 <= 0 deg "
                                         "(a positive angle means climbing out of the atmosphere)");
    expect_refused("sigma_x", 0, "sigma_x = 0 is out of range: allowed 0 < sigma_x <= 0.01 m²/N"
                                          " (a vehicle without drag (sigma_x <= 0) never slows down)");
    expect_refused("sigma_x", -2e-4,
                   "sigma_x = -0.0002 is out of range: allowed 0 < sigma_x <= 0.01 m²/N"
                   " (a vehicle without drag (sigma_x <= 0) never slows down)");
    expect_refused("eps", 0, "eps = 0 is out of range: allowed 0 < eps <= 1 (the emissivity of a real surface lies in (0, 1])");
    expect_refused("eps", 1.2, "eps = 1.2 is out of range: allowed 0 < eps <= 1 (the emissivity of a real surface lies in (0, 1])");
    expect_refused("hk", 130,
                   "hk = 130 km is out of range: allowed 0 <= hk < h0 = 120 km "
                   "(the end altitude must be below the entry altitude)");
    expect_refused("hk", 120,
                   "hk = 120 km is out of range: allowed 0 <= hk < h0 = 120 km "
                   "(the end altitude must be below the entry altitude)");
    expect_refused("print", 2.5, "print = 2.5 s must be a whole multiple of dt = 1 s");
    expect_refused("compare", 0.5, "compare = 0.5 is out of range: allowed off (0) or on (1)");
}
END_TEST

START_TEST(a_skip_out_is_reported_not_run_forever)
{
    /* a super-circular speed with full lift up (K = 0.5, gamma = 0) */
    double shown[TL_MAX_PARAMS];
    variant_values(20, shown);
    shown[idx("entry", "v0")] = 8500;
    shown[idx("entry", "roll")] = 0;
    shown[idx("entry", "theta0")] = -3;
    shown[idx("entry", "tmax")] = 1e5;
    tl_result r;
    ck_assert_int_eq(run_as("entry", shown, TL_METHOD_ACCURATE, &r), TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "skip-out: the vehicle left the atmosphere") != NULL, "%s",
                  r.message);
    ck_assert(sv(&r, "skip_out") == 1.0);
    /* it dipped in and came back out above the entry height */
    const tl_series *full = series(&r, "full");
    double hmin = INFINITY;
    for (size_t k = 0; k < full->nrows; k++)
        hmin = fmin(hmin, at(full, k, "h"));
    ck_assert_msg(hmin < 100e3, "h_min = %g m", hmin);
    ck_assert(at(full, full->nrows - 1, "h") > 120e3);
    ck_assert(at(full, full->nrows - 1, "V") < 8500 - 300); /* drag took its share */
    ck_assert(at(full, full->nrows - 1, "theta") > 0);
    ck_assert(at(full, full->nrows - 1, "t") < 1000);
    tl_result_free(&r);
    /* the same with RK4 */
    ck_assert_int_eq(run_as("entry", shown, TL_METHOD_BOOK, &r), TL_EINFEASIBLE);
    ck_assert(strstr(r.message, "skip-out") != NULL);
    tl_result_free(&r);
}
END_TEST

START_TEST(a_flight_longer_than_tmax_is_reported)
{
    double shown[TL_MAX_PARAMS];
    variant_values(3, shown);
    shown[idx("entry", "tmax")] = 100;
    tl_result r;
    ck_assert_int_eq(run_as("entry", shown, TL_METHOD_ACCURATE, &r), TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "hk = 9 km not reached within tmax = 100 s") != NULL, "%s",
                  r.message);
    tl_result_free(&r);
}
END_TEST

/* Counts the progress calls, checks the fraction and stops after stop_at
 * calls (never when stop_at is 0). */
typedef struct progress_log {
    long calls, stop_at;
    double last, first_after_half;
    int backwards;
} progress_log;

static int count_progress(void *ctx, double fraction, long it, double f)
{
    (void)it, (void)f;
    progress_log *g = ctx;
    g->calls++;
    if (fraction < g->last - 1e-12 || fraction < 0.0 || fraction > 1.0)
        g->backwards = 1;
    g->last = fraction;
    return g->stop_at > 0 && g->calls >= g->stop_at;
}

static tl_status run_logged(const char *method, int compare, progress_log *g, tl_result *r)
{
    const tl_problem *p = prob("entry");
    double shown[TL_MAX_PARAMS];
    variant_values(3, shown);
    pt_set(p, shown, "compare", compare);
    tl_run_opts o = {.method = (tl_method)tl_problem_method_find(p, method),
                     .progress = count_progress, .progress_ctx = g};
    tl_result_init(r);
    return tl_problem_run(p, shown, &o, r);
}

START_TEST(progress_is_the_height_lost_and_reported_every_step)
{
    static const char *methods[] = {"accurate", "book"};
    for (size_t m = 0; m < 2; m++) {
        progress_log g = {0};
        tl_result r;
        ck_assert_int_eq(run_logged(methods[m], 0, &g, &r), TL_OK);
        /* one report per sample at least: every dt = 1 s of flight (the
         * RK4 step; CVODE samples there too), from 0 to the whole way */
        ck_assert_msg(g.calls >= (long)floor(sv(&r, "t_f")), "%ld calls for %g s", g.calls,
                      sv(&r, "t_f"));
        ck_assert(!g.backwards);
        TL_ASSERT_NEAR(g.last, 1.0, 1e-12); /* at h_k: (h0 - hk)/(h0 - hk) */
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(progress_stops_the_run_at_once)
{
    static const char *methods[] = {"accurate", "book"};
    for (size_t m = 0; m < 2; m++) {
        progress_log g = {.stop_at = 37};
        tl_result r;
        ck_assert_int_eq(run_logged(methods[m], 0, &g, &r), TL_ECANCEL);
        ck_assert_int_eq(g.calls, 37); /* no call after the one that said stop */
        ck_assert(g.last > 0.0 && g.last < 1.0);
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(progress_covers_both_flights_of_a_comparison)
{
    progress_log all = {0};
    tl_result r;
    ck_assert_int_eq(run_logged("accurate", 1, &all, &r), TL_OK);
    ck_assert(!all.backwards);
    TL_ASSERT_NEAR(all.last, 1.0, 1e-12);
    tl_result_free(&r);
    /* stopped in the second (comparison) flight, after more than half */
    progress_log g = {.stop_at = all.calls - 5};
    ck_assert_int_eq(run_logged("accurate", 1, &g, &r), TL_ECANCEL);
    ck_assert_int_eq(g.calls, all.calls - 5);
    ck_assert(g.last > 0.5 && g.last < 1.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(every_figure_has_its_data)
{
    static const char *ids[] = {"entry", "entry2d"};
    for (size_t i = 0; i < 2; i++) {
        const tl_problem *p = prob(ids[i]);
        double shown[TL_MAX_PARAMS];
        variant_values(5, shown);
        tl_result r;
        run_ok(ids[i], shown, TL_METHOD_ACCURATE, &r);
        ck_assert_uint_ge(p->nfigures, 5);
        for (size_t f = 0; f < p->nfigures; f++) {
            const tl_figure_def *d = &p->figures[f];
            for (size_t c = 0; c < d->ncurves; c++) {
                const tl_series *s = series(&r, d->curves[c].series);
                col(s, d->curves[c].x);
                col(s, d->curves[c].y);
            }
            for (size_t m = 0; m < d->nmarks; m++)
                if (d->marks[m].summary)
                    ck_assert(isfinite(sv(&r, d->marks[m].summary)));
        }
        tl_result_free(&r);
    }
}
END_TEST

/* The model's equations of motion (4.24)-(4.25) at one state, by hand:
 * what chapter 5 integrates with its own methods. */
START_TEST(the_equations_of_motion_are_the_books)
{
    tl_entry_case c = {0};
    tl_entry_model_book(&c.model);
    c.veh = (tl_entry_vehicle){3e-4, 0.35, 3.0, 0.9, 1600, 900e3, 1100};
    c.roll = 40 * TL_DEG2RAD;
    double V = 6500, th = -3 * TL_DEG2RAD, psi = 10 * TL_DEG2RAD, h = 60e3;
    double lam = 0.2, phi = 0.1;
    double y[TL_EY_N3] = {[TL_EY_V] = V, [TL_EY_THETA] = th, [TL_EY_PSI] = psi,
                          [TL_EY_H] = h, [TL_EY_LAMBDA] = lam, [TL_EY_PHI] = phi};
    double d[TL_EY_N3];
    ck_assert_int_eq(tl_entry_rates(&c, 0.0, y, d), 0);
    double r = 6371e3 + h, g = 9.81 * pow(6371e3 / r, 2), rho = 1.225 * exp(-h / 7100.0);
    double q = rho * V * V / 2, X = 3e-4 * 9.81 * q, Y = 0.35 * X;
    TL_ASSERT_NEAR(d[TL_EY_V], -X - g * sin(th), 1e-12 * X);
    TL_ASSERT_NEAR(d[TL_EY_THETA], (Y * cos(c.roll) - g * cos(th)) / V + V * cos(th) / r,
                   1e-12);
    TL_ASSERT_NEAR(d[TL_EY_PSI],
                   -Y * sin(c.roll) / (V * cos(th)) - V * cos(th) / r * cos(psi) * tan(phi),
                   1e-12);
    TL_ASSERT_NEAR(d[TL_EY_H], V * sin(th), 1e-9);
    TL_ASSERT_NEAR(d[TL_EY_LAMBDA], V * cos(th) * cos(psi) / (r * cos(phi)), 1e-15);
    TL_ASSERT_NEAR(d[TL_EY_PHI], V * cos(th) * sin(psi) / r, 1e-15);
    double fk = 2.6e-5 * sqrt(rho / 3.0) * pow(V, 3.25);
    TL_ASSERT_NEAR(d[TL_EY_Q], fk, 1e-12 * fk);
    double fp = fk - 0.9 * 5.67e-8 * pow(1600.0, 4);
    TL_ASSERT_NEAR(d[TL_EY_DELTA], fp > 0 ? fp / (1100 * 900e3) : 0.0, 1e-18);
    /* the planar case (4.27): the same V', theta', h' and L' = V cos theta/r R */
    c.planar = 1;
    double y2[TL_EY_N2] = {[TL_EY2_V] = V, [TL_EY2_THETA] = th, [TL_EY2_H] = h};
    double d2[TL_EY_N2];
    ck_assert_int_eq(tl_entry_rates(&c, 0.0, y2, d2), 0);
    TL_ASSERT_NEAR(d2[TL_EY2_V], d[TL_EY_V], 1e-12 * X);
    TL_ASSERT_NEAR(d2[TL_EY2_THETA], d[TL_EY_THETA], 1e-15);
    TL_ASSERT_NEAR(d2[TL_EY2_LAMBDA] * 6371e3, V * cos(th) / r * 6371e3, 1e-9);
    /* vertical flight: (4.25) is singular */
    y2[TL_EY2_THETA] = -TL_PI / 2;
    ck_assert_int_ne(tl_entry_rates(&c, 0.0, y2, d2), 0);
}
END_TEST

START_TEST(the_descriptors_validate)
{
    static const char *ids[] = {"entry", "entry2d"};
    for (size_t i = 0; i < 2; i++) {
        tl_error err;
        ck_assert_msg(tl_problem_validate(prob(ids[i]), &err) == TL_OK, "%s: %s", ids[i],
                      err.msg);
    }
    ck_assert_uint_eq(prob("entry2d")->npresets, 1);
    const tl_param_def *cmp = &prob("entry")->params[idx("entry", "compare")];
    ck_assert_int_eq(tl_param_kind_of(cmp), TL_PK_SWITCH);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("entry");
    TCase *tc = tcase_create("lab");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, installed_variants_are_the_books_table);
    tcase_add_loop_test(tc, every_variant_runs_to_the_end_height, 1, 21);
    tcase_add_loop_test(tc, point_quantities_follow_the_books_formulas, 1, 21);
    tcase_add_loop_test(tc, the_two_integrators_agree, 1, 21);
    tcase_add_loop_test(tc, total_heat_is_the_integral_of_the_heat_flux, 0, 40);
    tcase_add_loop_test(tc, ablation_only_inside_its_interval, 0, 40);
    tcase_add_test(tc, no_ablation_below_the_destruction_temperature);
    tcase_add_loop_test(tc, a_side_roll_turns_the_vehicle_and_shortens_the_range, 0, 20);
    tcase_add_loop_test(tc, planar_and_3d_agree_without_lift, 0, 20);
    tcase_add_loop_test(tc, planar_and_3d_agree_without_roll, 0, 20);
    tcase_add_test(tc, constant_density_without_gravity_matches_the_closed_form);
    tcase_add_test(tc, print_interval_and_step_are_settable);
    tcase_add_test(tc, compare_shows_the_other_integrator);
    tcase_add_test(tc, invalid_inputs_are_refused_with_the_reason);
    tcase_add_test(tc, a_skip_out_is_reported_not_run_forever);
    tcase_add_test(tc, a_flight_longer_than_tmax_is_reported);
    tcase_add_test(tc, progress_is_the_height_lost_and_reported_every_step);
    tcase_add_test(tc, progress_stops_the_run_at_once);
    tcase_add_test(tc, progress_covers_both_flights_of_a_comparison);
    tcase_add_test(tc, every_figure_has_its_data);
    tcase_add_test(tc, the_equations_of_motion_are_the_books);
    tcase_add_test(tc, the_descriptors_validate);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
