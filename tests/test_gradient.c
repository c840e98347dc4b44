/* The gradient method (5.4) of optim/gradient.h against problems with
 * known answers:
 *  - the linear-quadratic problem x' = u, J = int (x^2 + u^2)/2 dt on
 *    [0, T] (the end phi = t - T through a clock state): u* = lambda with
 *    lambda' = x, lambda(T) = 0, so x* = x0 (cosh t - tanh T sinh t) and
 *    J* = x0^2 tanh(T)/2;
 *  - a free end time with a state-dependent end (x' = cos u, y' = sin u,
 *    the end at x = 1, J = t_k + (y_k - 1/2)^2): the adjoint gradient with
 *    mu (5.49) and lambda(t_k) (5.48) against central differences of J; and
 *    the minimum: lambda is constant, so the optimal path is a straight
 *    line, whose J(u) = 1/cos u + (tan u - 1/2)^2 is minimised by a fine
 *    scan;
 *  - a user stop keeps the best control, bounds are kept. */
#include "check_tap.h"

#include <math.h>
#include <string.h>

#include "optim/gradient.h"

/* ---- linear-quadratic: x = [x, t] ---- */
static int lq_f(void *user, double t, const double *x, const double *u, double *xdot)
{
    (void)user; (void)t; (void)x;
    xdot[0] = u[0];
    xdot[1] = 1;
    return 0;
}
static double lq_F(void *user, double t, const double *x, const double *u)
{
    (void)user; (void)t;
    return 0.5 * (x[0] * x[0] + u[0] * u[0]);
}
static int lq_adj(void *user, double t, const double *x, const double *u, const double *lam,
                  double *lamdot)
{
    (void)user; (void)t; (void)u; (void)lam;
    /* H = l0 u + l1 - (x^2 + u^2)/2: l0' = -dH/dx = x, l1' = 0 */
    lamdot[0] = x[0];
    lamdot[1] = 0;
    return 0;
}
static int lq_dHdu(void *user, double t, const double *x, const double *u, const double *lam,
                   double *g)
{
    (void)user; (void)t; (void)x;
    g[0] = lam[0] - u[0];
    return 0;
}
static const double LQ_T = 2.0;
static double lq_phi(void *user, const double *x)
{
    (void)user;
    return x[1] - LQ_T;
}
static void lq_dphi(void *user, const double *x, double *g)
{
    (void)user; (void)x;
    g[0] = 0;
    g[1] = 1;
}

static const double lq_x0[2] = {1.0, 0.0};
static tl_grad_problem lq_problem(void)
{
    return (tl_grad_problem){.nx = 2, .nu = 1, .t0 = 0, .x0 = lq_x0, .tmax = 10,
                             .f = lq_f, .F = lq_F, .adjoint = lq_adj, .dHdu = lq_dHdu,
                             .phi = lq_phi, .phi_direction = 1, .dphidx = lq_dphi};
}

static const double one = 1.0, big = 10.0, lq_alpha = 0.5;
static tl_grad_opts lq_opts(size_t nnodes)
{
    tl_grad_opts o;
    tl_grad_opts_default(&o);
    o.nnodes = nnodes;
    o.h = LQ_T / (double)(nnodes - 1);
    o.alpha = &lq_alpha;
    o.du_max = &big;
    o.eps_J = 1e-12;
    o.delta_u = 1e-7;
    o.max_iter = 500;
    o.adapt = 1;
    return o;
}

START_TEST(lq_converges_to_closed_form)
{
    tl_grad_problem p = lq_problem();
    tl_grad_opts o = lq_opts(81);
    double u[81];
    for (size_t j = 0; j < 81; j++)
        u[j] = 0;
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_minimize(&p, &o, u, &log, &out, &err), TL_OK);
    double Jstar = 0.5 * tanh(LQ_T);
    /* the grid's linear control costs O(h^2) above the continuous optimum;
     * the integration of J (rtol 1e-8) may put it 1e-7 below */
    ck_assert_msg(out.J >= Jstar * (1 - 1e-6) && out.J < Jstar * (1 + 1e-4), "J %.12g J* %.12g",
                  out.J, Jstar);
    ck_assert(out.J < out.J_first);
    for (size_t j = 0; j < 81; j += 10) {
        double t = (double)j * o.h;
        double ustar = sinh(t) - tanh(LQ_T) * cosh(t);
        TL_ASSERT_NEAR(u[j], ustar, 2e-3);
    }
    TL_ASSERT_NEAR(out.t_end, LQ_T, 1e-9);
    ck_assert_int_eq(log.iter, out.iterations + 1);
}
END_TEST

/* ---- free end: x = [x, y], the end at x = 1 ---- */
static int fe_f(void *user, double t, const double *x, const double *u, double *xdot)
{
    (void)user; (void)t; (void)x;
    xdot[0] = cos(u[0]);
    xdot[1] = sin(u[0]);
    return 0;
}
static double fe_F(void *user, double t, const double *x, const double *u)
{
    (void)user; (void)t; (void)x; (void)u;
    return 1.0;
}
static int fe_adj(void *user, double t, const double *x, const double *u, const double *lam,
                  double *lamdot)
{
    (void)user; (void)t; (void)x; (void)u; (void)lam;
    lamdot[0] = lamdot[1] = 0;
    return 0;
}
static int fe_dHdu(void *user, double t, const double *x, const double *u, const double *lam,
                   double *g)
{
    (void)user; (void)t; (void)x;
    g[0] = -lam[0] * sin(u[0]) + lam[1] * cos(u[0]);
    return 0;
}
static double fe_phi(void *user, const double *x)
{
    (void)user;
    return x[0] - 1.0;
}
static void fe_dphi(void *user, const double *x, double *g)
{
    (void)user; (void)x;
    g[0] = 1;
    g[1] = 0;
}
static double fe_G(void *user, const double *x)
{
    (void)user;
    return (x[1] - 0.5) * (x[1] - 0.5);
}
static void fe_dG(void *user, const double *x, double *g)
{
    (void)user;
    g[0] = 0;
    g[1] = 2 * (x[1] - 0.5);
}
static const double fe_x0[2] = {0, 0};
static const double fe_umin = -1.2, fe_umax = 1.2;
static tl_grad_problem fe_problem(void)
{
    return (tl_grad_problem){.nx = 2, .nu = 1, .t0 = 0, .x0 = fe_x0, .tmax = 20, .f = fe_f,
                             .F = fe_F, .adjoint = fe_adj, .dHdu = fe_dHdu, .phi = fe_phi,
                             .phi_direction = 1, .G = fe_G, .dGdx = fe_dG, .dphidx = fe_dphi,
                             .umin = &fe_umin, .umax = &fe_umax};
}

static double fe_J(const tl_grad_problem *p, const tl_grad_opts *o, const double *u)
{
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_evaluate(p, o, u, &out, &err), TL_OK);
    return out.J;
}

START_TEST(free_end_gradient_matches_differences)
{
    tl_grad_problem p = fe_problem();
    tl_grad_opts o = lq_opts(11);
    o.h = 0.25; /* 2.5 s of grid: beyond every t_k here */
    o.rtol = 1e-11;
    o.atol = 1e-12;
    double u[11], grad[11], J;
    for (size_t j = 0; j < 11; j++)
        u[j] = 0.3 + 0.4 * sin(1.7 * (double)j);
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_gradient(&p, &o, u, grad, &J, &err), TL_OK);
    TL_ASSERT_NEAR(J, fe_J(&p, &o, u), 1e-12);
    double gmax = 0;
    for (size_t j = 0; j < 11; j++)
        gmax = fmax(gmax, fabs(grad[j]));
    for (size_t j = 0; j < 11; j++) {
        double e = 1e-5, up[11], dn[11];
        memcpy(up, u, sizeof up);
        memcpy(dn, u, sizeof dn);
        up[j] += e;
        dn[j] -= e;
        double fd = (fe_J(&p, &o, up) - fe_J(&p, &o, dn)) / (2 * e);
        ck_assert_msg(fabs(fd - grad[j]) <= 0.01 * gmax, "node %zu: adjoint %.9g fd %.9g", j,
                      grad[j], fd);
    }
}
END_TEST

/* J of the straight line at the angle u: t_k = 1/cos u, y_k = tan u. */
static double fe_line(double u)
{
    return 1 / cos(u) + (tan(u) - 0.5) * (tan(u) - 0.5);
}

START_TEST(free_end_reaches_the_best_line)
{
    tl_grad_problem p = fe_problem();
    tl_grad_opts o = lq_opts(11);
    o.h = 0.25;
    double u[11];
    for (size_t j = 0; j < 11; j++)
        u[j] = 1.0;
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_minimize(&p, &o, u, &log, &out, &err), TL_OK);
    double best = INFINITY, ubest = 0;
    for (double a = -1.2; a <= 1.2; a += 1e-5)
        if (fe_line(a) < best) {
            best = fe_line(a);
            ubest = a;
        }
    TL_ASSERT_NEAR(out.J, best, 1e-7);
    TL_ASSERT_NEAR(u[0], ubest, 1e-3);
    for (size_t j = 0; j < 11; j++)
        ck_assert(u[j] >= fe_umin && u[j] <= fe_umax);
}
END_TEST

static int stop_after(void *ctx, const tl_iter_info *it)
{
    (void)ctx;
    return it->iteration >= 3;
}

START_TEST(user_stop_keeps_the_best)
{
    tl_grad_problem p = lq_problem();
    tl_grad_opts o = lq_opts(41);
    o.adapt = 0;
    o.alpha = &one;
    double u[41] = {0};
    tl_series *h = tl_series_new("history", tl_iterlog_cols, TL_IL_N);
    tl_iterlog log;
    tl_iterlog_init(&log, h, NULL, NULL, stop_after, NULL);
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_minimize(&p, &o, u, &log, &out, &err), TL_OK);
    ck_assert_int_eq(log.stop, TL_ITERLOG_USER);
    ck_assert_uint_eq(h->nrows, 4);
    /* the control handed back is the one whose J was recorded last */
    TL_ASSERT_NEAR(fe_J(&p, &o, u), tl_series_get(h, 3, TL_IL_FUNCTIONAL), 1e-12);
    ck_assert(tl_series_get(h, 3, TL_IL_FUNCTIONAL) < tl_series_get(h, 0, TL_IL_FUNCTIONAL));
    tl_series_free(h);
}
END_TEST

START_TEST(no_end_is_infeasible)
{
    tl_grad_problem p = fe_problem();
    tl_grad_opts o = lq_opts(11);
    o.h = 0.25;
    double u[11];
    for (size_t j = 0; j < 11; j++)
        u[j] = 1.2; /* still reaches x = 1, slowly */
    p.tmax = 1.0;  /* but not by t = 1 */
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_evaluate(&p, &o, u, &out, &err), TL_EINFEASIBLE);
    ck_assert(strstr(err.msg, "does not reach") != NULL);
}
END_TEST

START_TEST(work_budget_stops_with_the_best)
{
    tl_grad_problem p = lq_problem();
    tl_grad_opts o = lq_opts(81);
    o.eps_J = 0;
    o.delta_u = 0;
    o.max_iter = 1000000;
    o.max_work = 2000; /* integration steps of all passes */
    double u[81] = {0};
    tl_iterlog log;
    tl_iterlog_init(&log, NULL, NULL, NULL, NULL, NULL);
    tl_grad_out out;
    tl_error err = {0};
    ck_assert_int_eq(tl_grad_minimize(&p, &o, u, &log, &out, &err), TL_OK);
    ck_assert(out.work_limited);
    ck_assert(!out.converged);
    ck_assert(out.iterations > 0 && out.iterations < 1000);
    ck_assert(out.J < out.J_first);
    TL_ASSERT_NEAR(fe_J(&p, &o, u), out.J, 1e-12);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("gradient");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, lq_converges_to_closed_form);
    tcase_add_test(tc, free_end_gradient_matches_differences);
    tcase_add_test(tc, free_end_reaches_the_best_line);
    tcase_add_test(tc, user_stop_keeps_the_best);
    tcase_add_test(tc, no_end_is_infeasible);
    tcase_add_test(tc, work_budget_stops_with_the_best);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
