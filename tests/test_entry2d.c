/* entry2d (task 4.4): the planar entry (4.27) with a roll program, constant
 * or a table gamma(t) (tl_entry2d_run_table), against independent facts:
 * the planar equations see the roll only through cos gamma (a bank
 * reversal changes nothing), a constant table is the constant program,
 * the interpolation is linear, lift up flies farther and softer than lift
 * down, and the two integrators agree. */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "constants.h"
#include "io/table.h"
#include "problem.h"
#include "problem_test.h"
#include "problems/entry2d.h"

static const tl_problem *e2d(void)
{
    return pt_problem("entry2d");
}

static int idx(const char *name)
{
    int k = tl_param_find(e2d()->params, e2d()->nparams, name);
    ck_assert_msg(k >= 0, "no parameter %s", name);
    return k;
}

/* Variant 14 of the lab (L3202): sigma_x 3.5e-4, K 0.3, gamma 70 deg,
 * V 7600 m/s, theta -3 deg, T_р 2100 K, H_м 1000 kJ/kg, eps 0.75, rho_м 1400. */
static void values(double *shown)
{
    static const char *const names[] = {"sigma_x", "K",     "roll", "v0",   "theta0",
                                        "t_abl",   "h_abl", "eps",  "rho_m"};
    static const double v14[] = {3.5e-4, 0.3, 70, 7600, -3, 2100, 1000, 0.75, 1400};
    pt_defaults(e2d(), shown);
    for (size_t k = 0; k < 9; k++)
        pt_set(e2d(), shown, names[k], v14[k]);
}

static double sv(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

static void run_const(const double *shown, tl_method m, tl_result *r)
{
    pt_run_ok(e2d(), shown, m == TL_METHOD_BOOK ? "book" : "accurate", r);
}

static void run_table(const double *shown, const tl_roll_table *tab, tl_method m, tl_result *r)
{
    tl_run_opts o = {.method = m};
    tl_result_init(r);
    tl_status st = tl_entry2d_run_table(shown, tab, &o, r);
    ck_assert_msg(st == TL_OK, "entry2d (table) failed: %s", r->message);
}

static const char *names[] = {"n_max", "Q", "t_f", "V_f", "L", "fk_max", "delta", "t1", "t2"};

static void same_results(const tl_result *a, const tl_result *b, double rel)
{
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        TL_ASSERT_NEAR(sv(b, names[i]), sv(a, names[i]), rel * fabs(sv(a, names[i])));
}

START_TEST(a_constant_table_is_the_constant_program)
{
    double shown[TL_MAX_PARAMS];
    values(shown);
    tl_method m = _i ? TL_METHOD_BOOK : TL_METHOD_ACCURATE;
    double g = 70 * TL_DEG2RAD;
    double t1[] = {0}, g1[] = {g};
    double t3[] = {0, 100, 1000}, g3[] = {g, g, g};
    tl_roll_table one = {1, t1, g1}, three = {3, t3, g3};
    tl_result a, b, c;
    run_const(shown, m, &a);
    run_table(shown, &one, m, &b);
    run_table(shown, &three, m, &c);
    same_results(&a, &b, 0);
    same_results(&a, &c, 0);
    ck_assert(strstr(b.method, "roll program from a table") != NULL);
    tl_result_free(&a);
    tl_result_free(&b);
    tl_result_free(&c);
}
END_TEST

START_TEST(a_bank_reversal_does_not_change_the_planar_flight)
{
    /* (4.27) has cos gamma only: reversing +70 -> -70 deg at t = 150 s
     * (within 1 microsecond) leaves the planar trajectory unchanged */
    double shown[TL_MAX_PARAMS];
    values(shown);
    double g = 70 * TL_DEG2RAD;
    double t[] = {0, 150, 150 + 1e-6, 250, 250 + 1e-6}, gm[] = {g, g, -g, -g, g};
    tl_roll_table tab = {5, t, gm};
    tl_result a, b;
    run_const(shown, TL_METHOD_ACCURATE, &a);
    run_table(shown, &tab, TL_METHOD_ACCURATE, &b);
    same_results(&a, &b, 1e-6);
    /* but the roll column shows the reversal */
    const tl_series *s = tl_result_series(&b, "full");
    int ct = tl_series_col(s, "t"), cg = tl_series_col(s, "gamma");
    for (size_t k = 0; k < s->nrows; k++) {
        double tk = tl_series_get(s, k, (size_t)ct), gk = tl_series_get(s, k, (size_t)cg);
        if (tk < 149.5 || tk > 250.5)
            TL_ASSERT_NEAR(gk, g, 1e-12);
        else if (tk > 150.5 && tk < 249.5)
            TL_ASSERT_NEAR(gk, -g, 1e-12);
    }
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

START_TEST(the_roll_is_interpolated_linearly)
{
    double t[] = {10, 110, 210}, g[] = {0.0, 1.0, 0.5};
    tl_roll_table tab = {3, t, g};
    tl_error err;
    ck_assert_int_eq(tl_roll_table_check(&tab, &err), TL_OK);
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, -5), 0.0, 0);   /* held before */
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, 10), 0.0, 0);
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, 35), 0.25, 1e-15);
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, 110), 1.0, 0);
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, 160), 0.75, 1e-15);
    TL_ASSERT_NEAR(tl_roll_table_at(&tab, 1e4), 0.5, 0);  /* held after */
    /* and the run uses it at every point of the full series */
    double shown[TL_MAX_PARAMS];
    values(shown);
    tl_result r;
    run_table(shown, &tab, TL_METHOD_BOOK, &r);
    const tl_series *s = tl_result_series(&r, "full");
    int ct = tl_series_col(s, "t"), cg = tl_series_col(s, "gamma");
    for (size_t k = 0; k < s->nrows; k++) {
        double tk = tl_series_get(s, k, (size_t)ct), want;
        if (tk <= 10)
            want = 0;
        else if (tk <= 110)
            want = (tk - 10) / 100;
        else if (tk <= 210)
            want = 1 - 0.5 * (tk - 110) / 100;
        else
            want = 0.5;
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cg), want, 1e-12);
    }
    tl_result_free(&r);
}
END_TEST

START_TEST(lift_up_flies_farther_and_softer_than_lift_down)
{
    double shown[TL_MAX_PARAMS];
    values(shown);
    shown[idx("roll")] = 0;
    tl_result up, down, half;
    run_const(shown, TL_METHOD_ACCURATE, &up);
    /* lift down from t = 60 s on: the table; the constant roll 90 between */
    double t[] = {60, 60 + 1e-6}, g[] = {0.0, TL_PI};
    tl_roll_table tab = {2, t, g};
    run_table(shown, &tab, TL_METHOD_ACCURATE, &down);
    shown[idx("roll")] = 90;
    run_const(shown, TL_METHOD_ACCURATE, &half);
    ck_assert(sv(&up, "L") > sv(&half, "L") && sv(&half, "L") > sv(&down, "L"));
    ck_assert(sv(&up, "n_max") < sv(&half, "n_max") && sv(&half, "n_max") < sv(&down, "n_max"));
    ck_assert(sv(&up, "t_f") > sv(&down, "t_f"));
    tl_result_free(&up);
    tl_result_free(&down);
    tl_result_free(&half);
}
END_TEST

START_TEST(the_integrators_agree_with_a_table)
{
    double shown[TL_MAX_PARAMS];
    values(shown);
    double t[] = {0, 100, 200, 300}, g[] = {0.2, 1.2, -0.4, 0.9};
    tl_roll_table tab = {4, t, g};
    tl_result a, b;
    run_table(shown, &tab, TL_METHOD_ACCURATE, &a);
    run_table(shown, &tab, TL_METHOD_BOOK, &b);
    TL_ASSERT_NEAR(sv(&b, "n_max"), sv(&a, "n_max"), 0.005 * sv(&a, "n_max"));
    TL_ASSERT_NEAR(sv(&b, "Q"), sv(&a, "Q"), 0.01 * sv(&a, "Q"));
    TL_ASSERT_NEAR(sv(&b, "L"), sv(&a, "L"), 0.01 * sv(&a, "L"));
    ck_assert(strncmp(b.method, "book: classical RK4", 19) == 0);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

static void table_refused(const tl_roll_table *tab, const char *want)
{
    double shown[TL_MAX_PARAMS];
    values(shown);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_entry2d_run_table(shown, tab, NULL, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, want);
    ck_assert_uint_eq(r.nseries, 0);
    tl_result_free(&r);
}

START_TEST(bad_tables_and_values_are_refused)
{
    double t[] = {0, 100, 100}, g[] = {0, 0.5, 0.6};
    tl_roll_table dup = {3, t, g}, empty = {0, t, g};
    table_refused(&dup, "roll table: node 3: t = 100 s is not after t = 100 s of node 2 "
                        "(times must increase)");
    table_refused(&empty, "roll table: 0 nodes; allowed 1 to 100000");
    table_refused(NULL, "roll table: 0 nodes; allowed 1 to 100000");
    double t2[] = {0, 50}, g2[] = {0, NAN};
    tl_roll_table bad = {2, t2, g2};
    table_refused(&bad, "roll table: node 2 (t = 50 s, gamma = nan deg) is not finite");
    double g3[] = {0, 7.0};
    tl_roll_table big = {2, t2, g3};
    table_refused(&big, "roll table: node 2: gamma = 401.0704566 deg is out of range: "
                        "allowed -360 <= gamma <= 360 deg");
    /* the parameters are validated as by tl_problem_run */
    double shown[TL_MAX_PARAMS];
    values(shown);
    shown[idx("eps")] = 1.5;
    double t1[] = {0}, g1[] = {0};
    tl_roll_table ok = {1, t1, g1};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_entry2d_run_table(shown, &ok, NULL, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, "eps = 1.5 is out of range: allowed 0 < eps <= 1 (the emissivity of a real surface lies in (0, 1])");
    tl_result_free(&r);
    values(shown);
    shown[idx("hk")] = 200;
    tl_result_init(&r);
    ck_assert_int_eq(tl_entry2d_run_table(shown, &ok, NULL, &r), TL_EINVAL);
    ck_assert(strncmp(r.message, "hk = 200 km is out of range", 27) == 0);
    tl_result_free(&r);
}
END_TEST

/* A table input (SI: t [s], roll [rad]) as a front end passes it. */
static tl_table input(const double *rows, size_t nrows)
{
    tl_table tb = {nrows, 2, rows};
    return tb;
}

START_TEST(a_table_that_a_run_refuses_is_refused_when_loaded)
{
    const tl_problem *p = tl_problem_find("entry2d");
    ck_assert_ptr_nonnull(p);
    ck_assert(p->table_check != NULL);
    const char *why = "roll table: node 2: t = 5 s is not after t = 5 s of node 1 "
                      "(times must increase)";
    /* the problem's own check and a run say the same */
    static const double rep[] = {5, 0.1, 5, 0.2};
    tl_table bad = input(rep, 2);
    tl_error err;
    ck_assert_int_eq(p->table_check(&bad, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, why);
    double shown[TL_MAX_PARAMS];
    values(shown);
    tl_run_opts o = {.table = &bad};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, shown, &o, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, why);
    tl_result_free(&r);
    /* loading the same rows from a file is refused with it too */
    char path[] = "/tmp/trajlab-roll-XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    FILE *f = fdopen(fd, "w");
    ck_assert_ptr_nonnull(f);
    fputs("t,roll\n5,5.729577951\n5,11.4591559\n", f);
    ck_assert_int_eq(fclose(f), 0);
    tl_table t;
    ck_assert_int_eq(tl_app_table_load(p, path, &t, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, why);
    /* a good file loads, in SI */
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("t,roll\n0,30\n100,60\n", f);
    ck_assert_int_eq(fclose(f), 0);
    ck_assert_int_eq(tl_app_table_load(p, path, &t, &err), TL_OK);
    ck_assert_uint_eq(t.nrows, 2);
    TL_ASSERT_NEAR(t.data[3], 60 * TL_DEG2RAD, 1e-15);
    tl_table_free(&t);
    unlink(path);
    /* a problem without a table input refuses any */
    ck_assert_int_eq(tl_app_table_load(tl_problem_find("entryranges"), path, &t, &err),
                     TL_EINVAL);
    ck_assert_str_eq(err.msg, "entryranges takes no table input");
}
END_TEST

START_TEST(a_planar_skip_out_is_reported)
{
    double shown[TL_MAX_PARAMS];
    values(shown);
    shown[idx("K")] = 0.5;
    shown[idx("v0")] = 8500;
    shown[idx("sigma_x")] = 4e-4;
    double t[] = {0}, g[] = {0};
    tl_roll_table tab = {1, t, g};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_entry2d_run_table(shown, &tab, NULL, &r), TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "skip-out") != NULL, "%s", r.message);
    ck_assert(sv(&r, "skip_out") == 1.0);
    tl_result_free(&r);
}
END_TEST

/* ---- task 4.4 by its preset ------------------------------------------------ */

static double col_at(const tl_series *s, size_t r, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return tl_series_get(s, r, (size_t)c);
}

/* What task 4.4 asks for (L3164-L3169), recomputed by hand from the
 * flight's V, theta and h with the book's formulas: the load factor (4.2),
 * the heat flux (4.28), the heat (4.29) and the ablation (4.33)-(4.35) by
 * the trapezoidal rule, and the energy law: drag alone does work, so
 * V^2/2 - g0 R^2/r falls by the integral of sigma_x g0 q V. */
static void task_4_4_answers(const char *method, double tol)
{
    const tl_problem *p = e2d();
    double v[TL_MAX_PARAMS];
    pt_task(p, "4.4", v);
    /* the vehicle, roll and entry of the lab's variant 1 (L3188), h 120 -> 9 km */
    static const char *const pnames[] = {"sigma_x", "K",   "roll",  "v0", "theta0", "t_abl",
                                         "h_abl",   "eps", "rho_m", "h0", "hk",     "rn"};
    static const double want[] = {2e-4, 0.2, 30, 7500, -2, 1500, 700, 0.7, 1100, 120, 9, 3};
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++)
        pt_near(pt_get(p, v, pnames[k]), want[k], 0, pnames[k]);
    tl_result r;
    pt_run_ok(p, v, method, &r);
    const tl_series *f = tl_result_series(&r, "full");
    ck_assert_ptr_nonnull(f);
    const double sig = 2e-4, K = 0.2, g0 = 9.81, R = 6371e3, hn = 7100, rn = 3;
    const double thr = 0.7 * 5.67e-8 * pow(1500.0, 4), rhoH = 1100 * 700e3;
    double nmax = 0, Q = 0, delta = 0, work = 0, fk_prev = 0, dd_prev = 0, w_prev = 0;
    for (size_t k = 0; k < f->nrows; k++) {
        double V = col_at(f, k, "V"), h = col_at(f, k, "h");
        double rho = 1.225 * exp(-h / hn), q = rho * V * V / 2;      /* (1.64) */
        double n = sqrt(1 + K * K) * sig * q;                        /* (4.2) */
        double fk = 2.6e-5 * sqrt(rho / rn) * pow(V, 3.25);          /* (4.28) */
        double dd = fk > thr ? (fk - thr) / rhoH : 0.0;              /* (4.33)-(4.34) */
        double w = sig * g0 * q * V;                                 /* drag power / m */
        nmax = fmax(nmax, n);
        if (k > 0) {
            double dt = col_at(f, k, "t") - col_at(f, k - 1, "t");
            Q += 0.5 * (fk + fk_prev) * dt;                          /* (4.29) */
            delta += 0.5 * (dd + dd_prev) * dt;                      /* (4.35) */
            work += 0.5 * (w + w_prev) * dt;
        }
        fk_prev = fk, dd_prev = dd, w_prev = w;
    }
    pt_near(sv(&r, "n_max"), nmax, 1e-9 * nmax, "n_max (4.2)");
    pt_near(sv(&r, "Q"), Q, tol * Q, "Q (4.29)");
    pt_near(sv(&r, "delta"), delta, 5 * tol * delta, "δ (4.35)");
    size_t e = f->nrows - 1;
    double V0 = 7500, Ve = col_at(f, e, "V"), he = col_at(f, e, "h");
    double E0 = V0 * V0 / 2 - g0 * R * R / (R + 120e3), Ee = Ve * Ve / 2 - g0 * R * R / (R + he);
    pt_near(E0 - Ee, work, tol * work, "energy lost = drag work");
    pt_near(sv(&r, "h_f"), 9e3, 1e-3, "h_k");
    tl_result_free(&r);
}

START_TEST(task_4_4_by_its_preset)
{
    task_4_4_answers("accurate", 2e-4);
    task_4_4_answers("book", 2e-4);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("entry2d");
    TCase *tc = tcase_create("roll program");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, a_constant_table_is_the_constant_program, 0, 2);
    tcase_add_test(tc, a_bank_reversal_does_not_change_the_planar_flight);
    tcase_add_test(tc, the_roll_is_interpolated_linearly);
    tcase_add_test(tc, lift_up_flies_farther_and_softer_than_lift_down);
    tcase_add_test(tc, the_integrators_agree_with_a_table);
    tcase_add_test(tc, bad_tables_and_values_are_refused);
    tcase_add_test(tc, a_table_that_a_run_refuses_is_refused_when_loaded);
    tcase_add_test(tc, a_planar_skip_out_is_reported);
    tcase_add_test(tc, task_4_4_by_its_preset);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
