/* crossrange (5.8): the roll program for the largest crossrange by the
 * gradient method, against independent means:
 *  - the adjoint system (5.101) and dH/dgamma equal central differences of
 *    H = lambda . f built on entry's own rates (tl_entry_rates);
 *  - the adjoint gradient of J (tl_grad_gradient) equals a finite-difference
 *    gradient of J (forward passes only) to 1 % at a few controls;
 *  - the optimum flies farther sideways than gamma0 = 40 deg, than every
 *    constant roll of a coarse scan and than the optimum with a bump, each
 *    flown by the `entry` problem;
 *  - the exported program (series CSV) loads as entry's table and flies
 *    the same crossrange to 0.1 %;
 *  - a bank to the left is the mirror image of the bank to the right;
 *  - bad input is refused by name. */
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
#include "problems/crossrange.h"

static const tl_problem *cr(void)
{
    return pt_problem("crossrange");
}

static void si_of(const double *shown, double *si)
{
    tl_error err;
    ck_assert_msg(tl_params_to_si(cr()->params, cr()->nparams, shown, si, &err) == TL_OK, "%s",
                  err.msg);
}

/* The default problem, ready for the gradient method. */
static void default_run(tl_cr_run *w)
{
    double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS];
    pt_defaults(cr(), shown);
    si_of(shown, si);
    tl_cr_setup(si, w);
}

/* H = lambda . f (F = 0) by entry's rates. */
static double H_of(tl_cr_model *m, const double *x, double gamma, const double *lam)
{
    double f[TL_CR_NX];
    ck_assert_int_eq(tl_cr_rates(m, 0.0, x, gamma, f), 0);
    double H = 0;
    for (int i = 0; i < TL_CR_NX; i++)
        H += lam[i] * f[i];
    return H;
}

START_TEST(the_adjoint_is_minus_dH_dx_by_differences)
{
    tl_cr_run w;
    default_run(&w);
    /* high and fast, deep and slow, far to the side */
    static const double xs[3][TL_CR_NX] = {
        {7600, -0.5 * TL_DEG2RAD, -5 * TL_DEG2RAD, 75e3, -0.1 * TL_DEG2RAD},
        {3000, -12 * TL_DEG2RAD, -70 * TL_DEG2RAD, 30e3, -2.5 * TL_DEG2RAD},
        {800, -35 * TL_DEG2RAD, -95 * TL_DEG2RAD, 15e3, -3.4 * TL_DEG2RAD}};
    static const double lam[TL_CR_NX] = {0.3, -200.0, 150.0, 0.02, -6371.0};
    static const double scale[TL_CR_NX] = {1.0, 1e-4, 1e-4, 1.0, 1e-5};
    static const double gammas[] = {10 * TL_DEG2RAD, 40 * TL_DEG2RAD, 75 * TL_DEG2RAD};
    for (int k = 0; k < 3; k++)
        for (int gk = 0; gk < 3; gk++) {
            double g = gammas[gk], ld[TL_CR_NX];
            ck_assert_int_eq(tl_cr_adjoint(&w.m, xs[k], g, lam, ld), 0);
            for (int j = 0; j < TL_CR_NX; j++) {
                double xp[TL_CR_NX], xm[TL_CR_NX], e = scale[j];
                memcpy(xp, xs[k], sizeof xp), memcpy(xm, xs[k], sizeof xm);
                xp[j] += e, xm[j] -= e;
                double d = (H_of(&w.m, xp, g, lam) - H_of(&w.m, xm, g, lam)) / (2 * e);
                pt_near(-ld[j], d, 1e-6 * fabs(d) + 1e-12, "dH/dx_j");
            }
            double e = 1e-5;
            double d = (H_of(&w.m, xs[k], g + e, lam) - H_of(&w.m, xs[k], g - e, lam)) / (2 * e);
            pt_near(tl_cr_dHdu(&w.m, xs[k], g, lam), d, 1e-7 * fabs(d), "dH/dgamma");
        }
}
END_TEST

static double J_of(const tl_cr_run *w, const double *u)
{
    tl_grad_out o;
    tl_error err;
    ck_assert_msg(tl_grad_evaluate(&w->gp, &w->go, u, &o, &err) == TL_OK, "%s", err.msg);
    return o.J;
}

/* The adjoint gradient at u against central differences of J: three
 * nodes and one smooth direction over all of them. */
static void gradient_check(tl_cr_run *w, double *u, const char *what)
{
    size_t n = w->go.nnodes;
    double *grad = malloc(n * sizeof *grad), *d = malloc(n * sizeof *d);
    double J;
    tl_error err;
    /* J is ~400 km: differences of J need the forward passes at 1e-12 */
    w->go.rtol = 1e-12;
    w->go.atol = 1e-12;
    ck_assert_msg(tl_grad_gradient(&w->gp, &w->go, u, grad, &J, &err) == TL_OK, "%s", err.msg);
    static const size_t nodes[] = {10, 40, 80};
    for (size_t k = 0; k < 3; k++) {
        size_t j = nodes[k];
        double e = 0.01, u0 = u[j];
        u[j] = u0 + e;
        double Jp = J_of(w, u);
        u[j] = u0 - e;
        double Jm = J_of(w, u);
        u[j] = u0;
        double fd = (Jp - Jm) / (2 * e);
        ck_assert_msg(fabs(grad[j] - fd) <= 0.01 * fabs(fd),
                      "%s, node %zu: adjoint %.9g, differences %.9g", what, j, grad[j], fd);
    }
    double dir = 0, e = 0.005;
    for (size_t j = 0; j < n; j++) {
        d[j] = sin(TL_PI * (double)j / 60.0);
        dir += grad[j] * d[j];
    }
    double *up = malloc(n * sizeof *up), *um = malloc(n * sizeof *um);
    for (size_t j = 0; j < n; j++)
        up[j] = u[j] + e * d[j], um[j] = u[j] - e * d[j];
    double fd = (J_of(w, up) - J_of(w, um)) / (2 * e);
    ck_assert_msg(fabs(dir - fd) <= 0.01 * fabs(fd), "%s, direction: adjoint %.9g, "
                  "differences %.9g", what, dir, fd);
    free(up), free(um), free(grad), free(d);
}

START_TEST(the_adjoint_gradient_matches_finite_differences)
{
    tl_cr_run w;
    default_run(&w);
    size_t n = w.go.nnodes;
    double *u = malloc(n * sizeof *u);
    for (size_t j = 0; j < n; j++)
        u[j] = 40 * TL_DEG2RAD;
    gradient_check(&w, u, "gamma = 40 deg");
    for (size_t j = 0; j < n; j++)
        u[j] = (30.0 + 30.0 * fmin(1.0, (double)j / 100.0)) * TL_DEG2RAD;
    gradient_check(&w, u, "a ramp 30...60 deg");
    for (size_t j = 0; j < n; j++)
        u[j] = (55.0 - 0.04 * (double)j) * TL_DEG2RAD;
    gradient_check(&w, u, "a falling program");
    free(u);
}
END_TEST

/* entry with the vehicle and entry point of crossrange's defaults. */
static void entry_values(double *shown)
{
    const tl_problem *e = pt_problem("entry");
    double c[TL_MAX_PARAMS];
    pt_defaults(cr(), c);
    pt_defaults(e, shown);
    static const char *const same[] = {"sigma_x", "K", "v0", "theta0", "h0", "hk"};
    for (size_t k = 0; k < 6; k++)
        pt_set(e, shown, same[k], pt_get(cr(), c, same[k]));
}

/* The crossrange to the south (a right bank) of entry's flight, m. */
static double entry_crossrange(const double *shown, const tl_table *tab)
{
    tl_result r;
    tl_run_opts o = {0};
    o.table = tab;
    tl_result_init(&r);
    tl_status st = tl_problem_run(pt_problem("entry"), shown, &o, &r);
    ck_assert_msg(st == TL_OK, "entry: %s", r.message);
    double Lc = -pt_out(&r, "Lc");
    tl_result_free(&r);
    return Lc;
}

static tl_result opt; /* the default run, made once */

static void run_default(void)
{
    double shown[TL_MAX_PARAMS];
    pt_defaults(cr(), shown);
    pt_run_ok(cr(), shown, "gradient", &opt);
}

static void free_default(void)
{
    tl_result_free(&opt);
}

START_TEST(the_optimum_beats_every_constant_program)
{
    double Lc = pt_out(&opt, "Lc"), shown[TL_MAX_PARAMS];
    ck_assert(pt_out(&opt, "converged") == 1.0);
    entry_values(shown);
    pt_set(pt_problem("entry"), shown, "roll", 40);
    double L40 = entry_crossrange(shown, NULL);
    pt_near(pt_out(&opt, "Lc0"), L40, 1e-6 * L40, "crossrange of gamma = 40 deg");
    ck_assert_msg(Lc > 1.05 * L40, "optimum %.6g km, gamma = 40 deg %.6g km", Lc / 1e3,
                  L40 / 1e3);
    for (int g = 5; g <= 90; g += 5) {
        pt_set(pt_problem("entry"), shown, "roll", g);
        double L = entry_crossrange(shown, NULL);
        ck_assert_msg(Lc > L, "optimum %.6g km, constant %d deg %.6g km", Lc / 1e3, g, L / 1e3);
    }
}
END_TEST

/* The program as entry's table (SI, columns t, roll). */
static tl_table program_table(const tl_result *r, double **buf)
{
    tl_series *s = tl_result_series(r, "program");
    ck_assert(s != NULL && s->ncols == 2);
    *buf = malloc(2 * s->nrows * sizeof **buf);
    memcpy(*buf, s->data, 2 * s->nrows * sizeof **buf);
    return (tl_table){s->nrows, 2, *buf};
}

START_TEST(a_bump_on_the_optimum_flies_less_far)
{
    double shown[TL_MAX_PARAMS], *buf;
    entry_values(shown);
    tl_table tab = program_table(&opt, &buf);
    double L = entry_crossrange(shown, &tab);
    for (int sgn = -1; sgn <= 1; sgn += 2)
        for (size_t mid = 20; mid <= 80; mid += 30) {
            double *b = malloc(2 * tab.nrows * sizeof *b);
            memcpy(b, buf, 2 * tab.nrows * sizeof *b);
            for (size_t k = 0; k < tab.nrows; k++) {
                double z = ((double)k - (double)mid) / 8.0;
                b[2 * k + 1] += sgn * 3 * TL_DEG2RAD * exp(-z * z);
            }
            tl_table bt = {tab.nrows, 2, b};
            double Lb = entry_crossrange(shown, &bt);
            ck_assert_msg(Lb < L, "bump %+d deg at node %zu: %.9g km, optimum %.9g km", 3 * sgn,
                          mid, Lb / 1e3, L / 1e3);
            free(b);
        }
    free(buf);
}
END_TEST

START_TEST(the_exported_program_flies_again_in_entry)
{
    char dir[] = "/tmp/test-crossrange-XXXXXX", path[256];
    ck_assert(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/program.csv", dir);
    tl_error err;
    ck_assert_msg(tl_write_series_csv(tl_result_series(&opt, "program"), path, &err) == TL_OK,
                  "%s", err.msg);
    tl_table t;
    ck_assert_msg(tl_app_table_load(pt_problem("entry"), path, &t, &err) == TL_OK, "%s",
                  err.msg);
    double shown[TL_MAX_PARAMS];
    entry_values(shown);
    double L = entry_crossrange(shown, &t), Lc = pt_out(&opt, "Lc");
    pt_near(L, Lc, 1e-3 * Lc, "crossrange of entry --table");
    /* the method's own forward pass is entry's flight: J = -L_бок/km */
    pt_near(-pt_out(&opt, "J") * 1e3, Lc, 1e-5 * Lc, "J of the method");
    tl_table_free(&t);
    unlink(path);
    rmdir(dir);
}
END_TEST

START_TEST(a_left_bank_is_the_mirror_image)
{
    double shown[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(cr(), shown);
    pt_set(cr(), shown, "roll0", -40);
    pt_run_ok(cr(), shown, "gradient", &r);
    double Lc = pt_out(&opt, "Lc");
    pt_near(pt_out(&r, "Lc"), Lc, 1e-4 * Lc, "crossrange to the north");
    pt_near(pt_out(&r, "phi_f"), -pt_out(&opt, "phi_f"), 1e-4 * fabs(pt_out(&opt, "phi_f")),
            "latitude");
    /* the end of the program is the least determined part (lambda2 = lambda3
     * = 0 at t_k make dH/dgamma vanish there) */
    pt_near(pt_out(&r, "roll_end"), -pt_out(&opt, "roll_end"), 0.5 * TL_DEG2RAD, "roll");
    tl_result_free(&r);
}
END_TEST

/* (5.54): every accepted iterate lowers J; the log starts with J of gamma0
 * and ends with the optimum's. */
START_TEST(the_history_falls_to_the_optimum)
{
    tl_series *h = tl_result_series(&opt, "history");
    ck_assert(h != NULL);
    int jc = tl_series_col(h, "functional");
    ck_assert_int_ge(jc, 0);
    ck_assert_uint_eq(h->nrows, (size_t)pt_out(&opt, "iterations") + 1);
    for (size_t k = 1; k < h->nrows; k++)
        ck_assert_msg(h->data[k * h->ncols + jc] < h->data[(k - 1) * h->ncols + jc],
                      "iterate %zu does not lower J", k);
    pt_near(h->data[jc], pt_out(&opt, "J0"), 1e-12, "first J");
    pt_near(h->data[(h->nrows - 1) * h->ncols + jc], pt_out(&opt, "J"), 1e-9, "last J");
}
END_TEST

static int stop_at_3(void *ctx, const tl_iter_info *it)
{
    (void)ctx;
    return it->iteration >= 3;
}

START_TEST(a_user_stop_keeps_the_best_iterate)
{
    double shown[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(cr(), shown);
    tl_run_opts o = {.iterate = stop_at_3};
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(cr(), shown, &o, &r), TL_OK);
    ck_assert(r.interrupted);
    double Lc = pt_out(&r, "Lc"), Lc0 = pt_out(&r, "Lc0");
    ck_assert_msg(Lc > Lc0 && Lc < pt_out(&opt, "Lc"), "stopped %.9g, start %.9g", Lc, Lc0);
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double v, const char *msg)
{
    double shown[TL_MAX_PARAMS];
    tl_result r;
    pt_defaults(cr(), shown);
    pt_set(cr(), shown, name, v);
    if (strcmp(name, "step") == 0)
        pt_set(cr(), shown, "tmax", 1e5);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(cr(), shown, &(tl_run_opts){0}, &r), TL_EINVAL);
    ck_assert_msg(strncmp(r.message, msg, strlen(msg)) == 0, "got \"%s\", wanted \"%s...\"",
                  r.message, msg);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused_by_name)
{
    refused("roll0", 0.2, "roll0 = 0.2 deg is out of range: allowed 0.5 <= |roll0| <= 179 deg");
    refused("hk", 130, "hk = 130 km is out of range: allowed 0 <= hk < h0 = 120 km");
    refused("step", 1, "tmax / step = 100000 nodes of the roll program: at most 20000");
    refused("K", 0, "K = 0 is out of range");
    refused("theta0", 0, "theta0 = 0 is out of range: allowed -89 <= theta0 < 0 deg (a "
                        "non-negative angle means climbing out of the atmosphere)");
    refused("du_max", 0, "du_max = 0 is out of range: allowed 0 < du_max <= 90 deg");
}
END_TEST

START_TEST(entry_flies_a_table_and_refuses_a_bad_one)
{
    double shown[TL_MAX_PARAMS];
    entry_values(shown);
    pt_set(pt_problem("entry"), shown, "roll", 35);
    double L = entry_crossrange(shown, NULL);
    double rows[] = {0, 35 * TL_DEG2RAD, 500, 35 * TL_DEG2RAD};
    tl_table t = {2, 2, rows};
    pt_near(entry_crossrange(shown, &t), L, 1e-9 * L, "a constant table is the constant roll");
    rows[1] = 20 * TL_DEG2RAD; /* less bank early: a different flight */
    ck_assert(fabs(entry_crossrange(shown, &t) - L) > 1e3);
    rows[2] = 0;
    tl_result r;
    tl_run_opts o = {.table = &t};
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(pt_problem("entry"), shown, &o, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, "roll table: node 2: t = 0 s is not after t = 0 s of node 1 "
                                "(times must increase)");
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("crossrange");
    TCase *tc = tcase_create("adjoint");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, the_adjoint_is_minus_dH_dx_by_differences);
    tcase_add_test(tc, the_adjoint_gradient_matches_finite_differences);
    tcase_add_test(tc, entry_flies_a_table_and_refuses_a_bad_one);
    suite_add_tcase(s, tc);
    TCase *to = tcase_create("optimum");
    tcase_set_timeout(to, 120);
    tcase_add_unchecked_fixture(to, run_default, free_default);
    tcase_add_test(to, the_optimum_beats_every_constant_program);
    tcase_add_test(to, a_bump_on_the_optimum_flies_less_far);
    tcase_add_test(to, the_exported_program_flies_again_in_entry);
    tcase_add_test(to, a_left_bank_is_the_mirror_image);
    tcase_add_test(to, a_user_stop_keeps_the_best_iterate);
    tcase_add_test(to, the_history_falls_to_the_optimum);
    tcase_add_test(to, bad_input_is_refused_by_name);
    suite_add_tcase(s, to);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
