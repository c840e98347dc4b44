/* minheat (5.9, Appendix B) against independent means:
 *  - the adjoint (5.112), re-derived with the dg/dr terms, is -dH/dx of
 *    (5.111) by central differences of H itself;
 *  - the adjoint node gradient (tl_grad_gradient) equals a central
 *    finite-difference gradient of J (forward passes only) to 1 %;
 *  - the optimum keeps n <= n_m + 0.05 along its flight (the flight
 *    series, not the summary) and has less heat than the start and than
 *    the book's early stop (102.9 MJ/m^2 after 18 iterations);
 *  - the direct method (no adjoint: coordinate descent over a coarse grid)
 *    finds the same Q to 1 %;
 *  - the exported program, written as CSV and loaded by entry2d, flies
 *    the same Q to 0.1 %;
 *  - bad input is refused by name. */
#include "check_tap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "constants.h"
#include "io/table.h"
#include "problem.h"
#include "problem_test.h"
#include "problems/minheat.h"

static void defaults_si(double *si)
{
    const tl_problem *p = pt_problem("minheat");
    double shown[TL_MAX_PARAMS];
    tl_error err;
    pt_defaults(p, shown);
    ck_assert_int_eq(tl_params_to_si(p->params, p->nparams, shown, si, &err), TL_OK);
}

/* H (5.111) = lambda . f - F at (x, u, lambda), from the model's f. */
static double hamiltonian(tl_minheat_model *m, tl_grad_problem *gp, const double *x, double u,
                          const double *lam)
{
    double xd[3];
    ck_assert_int_eq(gp->f(m, 0.0, x, &u, xd), 0);
    return lam[0] * xd[0] + lam[1] * xd[1] + lam[2] * xd[2] - tl_minheat_integrand(m, x);
}

START_TEST(the_adjoint_is_minus_dH_dx)
{
    double si[TL_MAX_PARAMS];
    defaults_si(si);
    tl_minheat_model m;
    tl_minheat_model_init(&m, si);
    tl_grad_problem gp;
    tl_minheat_grad_problem(&m, &gp);
    /* points high and low, the penalty off and on (n > 4 at 40 km, 6 km/s) */
    const double pts[3][4] = {{7700, -0.05, 80e3, 0.7}, {6000, -0.02, 40e3, 1.2},
                              {3000, -0.3, 25e3, 2.5}};
    const double lam[3] = {2e6, -3e8, 4e3};
    for (int k = 0; k < 3; k++) {
        double x[3] = {pts[k][0], pts[k][1], pts[k][2]}, u = pts[k][3], ld[3];
        ck_assert_int_eq(tl_minheat_adjoint(&m, x, u, lam, ld), 0);
        const double step[3] = {1e-3, 1e-7, 1e-2};
        for (int i = 0; i < 3; i++) {
            double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
            xp[i] += step[i], xm[i] -= step[i];
            double dH = (hamiltonian(&m, &gp, xp, u, lam) - hamiltonian(&m, &gp, xm, u, lam)) /
                        (2 * step[i]);
            pt_near(ld[i], -dH, 1e-6 * fabs(dH) + 1e-9, "lambda' = -dH/dx");
        }
        double up = u + 1e-6, um = u - 1e-6;
        double dHu = (hamiltonian(&m, &gp, x, up, lam) - hamiltonian(&m, &gp, x, um, lam)) / 2e-6;
        pt_near(tl_minheat_dHdu(&m, x, u, lam), dHu, 1e-6 * fabs(dHu), "dH/du (5.114)");
    }
}
END_TEST

/* The node gradient by the adjoint against central differences of J. */
START_TEST(the_adjoint_gradient_matches_finite_differences)
{
    double si[TL_MAX_PARAMS];
    defaults_si(si);
    tl_minheat_model m;
    tl_minheat_model_init(&m, si);
    tl_grad_problem gp;
    tl_minheat_grad_problem(&m, &gp);
    const double h = 20.0;
    size_t n = (size_t)(si[TL_MH_TMAX] / h) + 1;
    tl_grad_opts o;
    tl_grad_opts_default(&o);
    o.nnodes = n;
    o.h = h;
    o.rtol = 1e-11;
    o.atol = 1e-11;
    static const double atol_x[3] = {1e-8, 1e-12, 1e-6};
    o.atol_x = atol_x;
    double *u = malloc(n * sizeof *u), *g = malloc(n * sizeof *g);
    ck_assert_ptr_nonnull(u);
    ck_assert_ptr_nonnull(g);
    /* 45 deg (n below 4), a varying program, and 70 deg (n above 4: the
     * penalty's terms) */
    for (int c = 0; c < 3; c++) {
        for (size_t j = 0; j < n; j++) {
            double t = (double)j * h;
            u[j] = c == 0 ? 45 * TL_DEG2RAD
                 : c == 1 ? (50 + 20 * sin(t / 80)) * TL_DEG2RAD
                          : 70 * TL_DEG2RAD;
        }
        double J;
        tl_error err;
        ck_assert_int_eq(tl_grad_gradient(&gp, &o, u, g, &J, &err), TL_OK);
        /* 1 % of each component; of a component below 1 % of the largest
         * (where dH/du changes sign inside the node's two intervals, which
         * the 3-point quadrature of tl_grad_gradient then meets) 1 % of
         * 1 % of the largest */
        double gmax = 0;
        for (size_t j = 0; j < n; j++)
            gmax = fmax(gmax, fabs(g[j]));
        const size_t nodes[] = {3, 5, 6, 8, 10, 12, 15};
        for (size_t k = 0; k < sizeof nodes / sizeof nodes[0]; k++) {
            size_t j = nodes[k];
            double d = 1e-4, keep = u[j];
            tl_grad_out op, om;
            u[j] = keep + d;
            ck_assert_int_eq(tl_grad_evaluate(&gp, &o, u, &op, &err), TL_OK);
            u[j] = keep - d;
            ck_assert_int_eq(tl_grad_evaluate(&gp, &o, u, &om, &err), TL_OK);
            u[j] = keep;
            double fd = (op.J - om.J) / (2 * d);
            ck_assert_msg(fabs(g[j] - fd) <= 0.01 * fmax(fabs(fd), 0.01 * gmax),
                          "program %d node %zu (t = %g s): adjoint %.8g, differences %.8g", c, j,
                          (double)j * h, g[j], fd);
        }
    }
    free(u);
    free(g);
}
END_TEST

static double column_max(const tl_series *s, const char *col)
{
    int c = tl_series_col(s, col);
    ck_assert_int_ge(c, 0);
    double mx = -INFINITY;
    for (size_t i = 0; i < s->nrows; i++)
        mx = fmax(mx, tl_series_get(s, i, (size_t)c));
    return mx;
}

static double Q_of(const tl_result *r)
{
    return pt_out(r, "Q");
}

START_TEST(each_method_ends_below_the_limit_and_the_start)
{
    static const char *const ms[] = {"gradient", "book", "direct"};
    const tl_problem *p = pt_problem("minheat");
    double shown[TL_MAX_PARAMS];
    pt_defaults(p, shown);
    tl_result r;
    pt_run_ok(p, shown, ms[_i], &r);
    const tl_series *fl = tl_result_series(&r, "flight");
    ck_assert_ptr_nonnull(fl);
    double nmax = column_max(fl, "n");
    ck_assert_msg(nmax <= 4.0 + 0.05, "%s: n_max = %.6g over 4.05", ms[_i], nmax);
    ck_assert_msg(Q_of(&r) < pt_out(&r, "Q0"), "%s: Q = %.8g not below Q(45 deg) = %.8g",
                  ms[_i], Q_of(&r), pt_out(&r, "Q0"));
    /* the book stops at 102.9 MJ/m^2 after 18 iterations; an optimum is not
     * above its early stop */
    if (_i != 1)
        ck_assert_msg(Q_of(&r) < 102.9e6, "%s: Q = %.8g MJ/m^2 above the book's 102.9",
                      ms[_i], Q_of(&r) / 1e6);
    /* the history: J never rises (each iterate is accepted by (5.54) or the
     * descent's best point) */
    const tl_series *h = r.history;
    ck_assert_ptr_nonnull(h);
    ck_assert_uint_ge(h->nrows, 2);
    for (size_t i = 1; i < h->nrows; i++)
        ck_assert_msg(tl_series_get(h, i, TL_IL_FUNCTIONAL) <=
                          tl_series_get(h, i - 1, TL_IL_FUNCTIONAL) * (1 + 1e-12),
                      "%s: J rises at row %zu", ms[_i], i);
    tl_result_free(&r);
}
END_TEST

/* Two independent methods, one with the adjoint (1 s grid), one without
 * (16 nodes 35 s apart): the coarse grid cannot follow the quick rise of
 * the roll where n reaches 4, and both stop at a local minimum of a
 * non-convex functional with a kink (the penalty): 1 %. */
START_TEST(the_direct_method_agrees_with_the_gradient_method)
{
    const tl_problem *p = pt_problem("minheat");
    double shown[TL_MAX_PARAMS];
    pt_defaults(p, shown);
    tl_result g, d;
    pt_run_ok(p, shown, "gradient", &g);
    pt_run_ok(p, shown, "direct", &d);
    pt_near(Q_of(&d), Q_of(&g), 0.01 * Q_of(&g), "Q direct vs gradient");
    pt_near(pt_out(&d, "J"), pt_out(&g, "J"), 0.01 * pt_out(&g, "J"), "J direct vs gradient");
    tl_result_free(&g);
    tl_result_free(&d);
}
END_TEST

START_TEST(entry2d_flies_the_exported_program_with_the_same_Q)
{
    static const char *const ms[] = {"gradient", "direct"};
    const tl_problem *p = pt_problem("minheat"), *e = pt_problem("entry2d");
    double shown[TL_MAX_PARAMS], es[TL_MAX_PARAMS];
    pt_defaults(p, shown);
    tl_result r;
    pt_run_ok(p, shown, ms[_i], &r);
    char path[] = "/tmp/trajlab-minheat-XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    close(fd);
    tl_error err;
    ck_assert_int_eq(tl_write_series_csv(tl_result_series(&r, "program"), path, &err), TL_OK);
    tl_table t;
    ck_assert_msg(tl_app_table_load(e, path, &t, &err) == TL_OK, "%s", err.msg);
    unlink(path);
    /* the same vehicle and entry in entry2d's own units */
    pt_defaults(e, es);
    pt_set(e, es, "sigma_x", 4e-4);
    pt_set(e, es, "K", 0.4);
    pt_set(e, es, "v0", 7800);
    pt_set(e, es, "theta0", -3);
    pt_set(e, es, "h0", 100);
    pt_set(e, es, "hk", 10);
    pt_set(e, es, "rn", 3);
    tl_run_opts o = {.table = &t};
    tl_result q;
    tl_result_init(&q);
    ck_assert_int_eq(tl_problem_run(e, es, &o, &q), TL_OK);
    pt_near(pt_out(&q, "Q"), Q_of(&r), 1e-3 * Q_of(&r), "Q in entry2d");
    pt_near(pt_out(&q, "n_max"), pt_out(&r, "n_max"), 1e-3 * 4, "n_max in entry2d");
    pt_near(pt_out(&q, "t_f"), pt_out(&r, "t_k"), 1e-3 * pt_out(&r, "t_k"), "t_k in entry2d");
    tl_table_free(&t);
    tl_result_free(&q);
    tl_result_free(&r);
}
END_TEST

/* A front end's stop (Esc) after 5 iterates: the run ends TL_OK with the
 * best iterate, flown, and says so. */
static int stop_after_5(void *ctx, const tl_iter_info *it)
{
    (void)ctx;
    return it->iteration >= 5;
}

START_TEST(a_user_stop_keeps_the_best_iterate)
{
    static const char *const ms[] = {"gradient", "book", "direct"};
    const tl_problem *p = pt_problem("minheat");
    double shown[TL_MAX_PARAMS];
    pt_defaults(p, shown);
    tl_run_opts o = {.method = (tl_method)tl_problem_method_find(p, ms[_i]),
                     .iterate = stop_after_5};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, shown, &o, &r), TL_OK);
    ck_assert_int_eq(r.interrupted, 1);
    ck_assert_int_eq(r.interrupted_after, 6);
    ck_assert_int_le(r.interrupted_at, 5);
    /* the best of the history is the program flown: its J */
    double best = INFINITY;
    for (size_t i = 0; i < r.history->nrows; i++)
        best = fmin(best, tl_series_get(r.history, i, TL_IL_FUNCTIONAL));
    pt_near(pt_out(&r, "J"), best, 2e-4 * best, "J of the best iterate");
    ck_assert(Q_of(&r) < pt_out(&r, "Q0"));
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double value, const char *want)
{
    const tl_problem *p = pt_problem("minheat");
    double shown[TL_MAX_PARAMS];
    pt_defaults(p, shown);
    pt_set(p, shown, name, value);
    tl_run_opts o = {0};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(p, shown, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, want) != NULL, "%s = %g: message \"%s\" lacks \"%s\"", name,
                  value, r.message, want);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused_by_name)
{
    refused("hk", 100, "hk = 100 km is out of range");
    refused("gamma0", 200, "gamma0");
    refused("n_direct", 1, "n_direct");
    refused("nmax", 0, "nmax");
    refused("sigma_x", 0, "sigma_x");
    refused("h_u", 0.001, "h_u");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("minheat");
    TCase *tc = tcase_create("minimum heat");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, the_adjoint_is_minus_dH_dx);
    tcase_add_test(tc, the_adjoint_gradient_matches_finite_differences);
    tcase_add_loop_test(tc, each_method_ends_below_the_limit_and_the_start, 0, 3);
    tcase_add_test(tc, the_direct_method_agrees_with_the_gradient_method);
    tcase_add_loop_test(tc, entry2d_flies_the_exported_program_with_the_same_Q, 0, 2);
    tcase_add_loop_test(tc, a_user_stop_keeps_the_best_iterate, 0, 3);
    tcase_add_test(tc, bad_input_is_refused_by_name);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
