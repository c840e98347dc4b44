/* rendezvous (5.7): the model and the solution against independent facts:
 * the unpowered (5.83) is the difference of two Kepler orbits seen from
 * the target's rotating frame; the linearised two-impulse transfer flown
 * in the full equations arrives near the target; the thrust follows the
 * sign of the switching function along the solution; the fuel is not
 * below the Tsiolkovsky mass of the Clohessy-Wiltshire two-impulse
 * transfer of the same duration (circular target) and not far above it;
 * H(t_k) is the derivative of the optimal fuel by the end time (the
 * adjoint system's check); bad input is refused by name. */
#include "check_tap.h"

#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem.h"
#include "problem_test.h"
#include "problems/rendezvous.h"

static const tl_problem *rdv(void)
{
    return pt_problem("rendezvous");
}

/* Planar Kepler propagation by the eccentric anomaly (own Newton). */
static void kepler(double mu, const double r0[2], const double v0[2], double t, double r[2],
                   double v[2])
{
    double rn = hypot(r0[0], r0[1]), v2 = v0[0] * v0[0] + v0[1] * v0[1];
    double a = 1.0 / (2.0 / rn - v2 / mu), n = sqrt(mu / (a * a * a));
    double rv = r0[0] * v0[0] + r0[1] * v0[1];
    double ec = 1.0 - rn / a, es = rv / sqrt(mu * a); /* e cos E0, e sin E0 */
    double E0 = atan2(es, ec), e = hypot(ec, es);
    double M = E0 - es + n * t, E = M;
    for (int k = 0; k < 50; k++)
        E -= (E - e * sin(E) - M) / (1.0 - e * cos(E));
    /* f and g functions */
    double dE = E - E0;
    double f = 1.0 - a / rn * (1.0 - cos(dE));
    double g = t - (dE - sin(dE)) / n;
    for (int i = 0; i < 2; i++)
        r[i] = f * r0[i] + g * v0[i];
    double rr = hypot(r[0], r[1]);
    double fd = -sqrt(mu * a) / (rr * rn) * sin(dE), gd = 1.0 - a / rr * (1.0 - cos(dE));
    for (int i = 0; i < 2; i++)
        v[i] = fd * r0[i] + gd * v0[i];
}

/* The target's frame at the target state (rt, vt): unit x (opposite to the
 * motion), y (radial) and the rate omega. */
static void frame(const double rt[2], const double vt[2], double xh[2], double yh[2],
                  double *w)
{
    double r = hypot(rt[0], rt[1]);
    yh[0] = rt[0] / r, yh[1] = rt[1] / r;
    xh[0] = yh[1], xh[1] = -yh[0];
    *w = (rt[0] * vt[1] - rt[1] * vt[0]) / (r * r);
}

START_TEST(the_unpowered_motion_is_the_difference_of_two_kepler_orbits)
{
    double mu = TL_MU_EARTH, e = 0.08, rp = TL_R_EARTH + 300e3, p = rp * (1 + e);
    tl_rdv_model m = {mu, p, e, 3000, 0.1, 0};
    double eta0 = 0.7, s0[4] = {20e3, 1.0, -3e3, 2.0}; /* x, vx, y, vy */
    double T = TL_TWO_PI * sqrt(pow(p / (1 - e * e), 3) / mu);
    /* (5.83) with the thrust off */
    double y[TL_RDV_N] = {s0[0], s0[1], s0[2], s0[3], 1000, 0, 0, 0, 0, 0, eta0};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12, o.atol = 1e-9;
    tl_ode_problem pr = {TL_RDV_N, 0, T, y, tl_rdv_rhs, &m, NULL, 0, NULL, NULL};
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&pr, &o, &rep, &err) == TL_OK, "%s", err.msg);
    /* two inertial Kepler orbits */
    double rt0[2] = {p / (1 + e * cos(eta0)) * cos(eta0), p / (1 + e * cos(eta0)) * sin(eta0)};
    double vt0[2] = {-sqrt(mu / p) * sin(eta0), sqrt(mu / p) * (e + cos(eta0))};
    double xh[2], yh[2], w;
    frame(rt0, vt0, xh, yh, &w);
    double rc0[2], vc0[2];
    for (int i = 0; i < 2; i++) {
        rc0[i] = rt0[i] + s0[0] * xh[i] + s0[2] * yh[i];
        /* v = v_t + omega x rho + v_rel; z x x^ = y^, z x y^ = -x^ */
        vc0[i] = vt0[i] + (s0[1] - w * s0[2]) * xh[i] + (s0[3] + w * s0[0]) * yh[i];
    }
    double rt[2], vt[2], rc[2], vc[2];
    kepler(mu, rt0, vt0, T, rt, vt);
    kepler(mu, rc0, vc0, T, rc, vc);
    frame(rt, vt, xh, yh, &w);
    double d[2] = {rc[0] - rt[0], rc[1] - rt[1]}, dv[2] = {vc[0] - vt[0], vc[1] - vt[1]};
    double x = d[0] * xh[0] + d[1] * xh[1], yy = d[0] * yh[0] + d[1] * yh[1];
    double vx = dv[0] * xh[0] + dv[1] * xh[1] + w * yy;
    double vy = dv[0] * yh[0] + dv[1] * yh[1] - w * x;
    /* the chaser has drifted tens of km: the comparison is nonlinear */
    ck_assert_msg(fabs(x - s0[0]) > 1e3, "x moved only %g m", x - s0[0]);
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_X], x, 0.05);
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_Y], yy, 0.05);
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_VX], vx, 5e-5);
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_VY], vy, 5e-5);
    TL_ASSERT_NEAR(remainder(rep.y_end[TL_RDV_ETA] - eta0, TL_TWO_PI), 0.0, 1e-8);
}
END_TEST

START_TEST(the_two_impulse_guess_arrives_in_the_full_equations)
{
    double e = 0.05, rp = TL_R_EARTH + 300e3;
    tl_rdv_model m = {TL_MU_EARTH, rp * (1 + e), e, 3000, 0.1, 0};
    double s0[4] = {5e3, 0, -500, 0}, dv1[2], dv2[2], T = 800;
    tl_error err;
    ck_assert(tl_rdv_two_impulse(&m, 0, s0, T, dv1, dv2, &err) == TL_OK);
    double y[TL_RDV_N] = {s0[0], dv1[0], s0[2], dv1[1], 1000, 0, 0, 0, 0, 0, 0};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    tl_ode_problem pr = {TL_RDV_N, 0, T, y, tl_rdv_rhs, &m, NULL, 0, NULL, NULL};
    tl_ode_report rep;
    ck_assert(tl_ode_solve(&pr, &o, &rep, &err) == TL_OK);
    /* linearisation error of a 5 km transfer: (5 km)^2 / r ~ 4 m */
    ck_assert_msg(hypot(rep.y_end[TL_RDV_X], rep.y_end[TL_RDV_Y]) < 20.0, "miss %g m",
                  hypot(rep.y_end[TL_RDV_X], rep.y_end[TL_RDV_Y]));
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_VX] + dv2[0], 0.0, 0.03);
    TL_ASSERT_NEAR(rep.y_end[TL_RDV_VY] + dv2[1], 0.0, 0.03);
}
END_TEST

START_TEST(the_thrust_follows_the_switching_function)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    const char *meth = _i ? "book" : "accurate";
    tl_result r;
    pt_run_ok(rdv(), v, meth, &r);
    tl_series *s = tl_result_series(&r, "trajectory");
    ck_assert(s && s->nrows > 10);
    int cR = tl_series_col(s, "R"), cu = tl_series_col(s, "ubar");
    long on = 0, off = 0;
    for (size_t k = 0; k < s->nrows; k++) {
        double R = tl_series_get(s, k, (size_t)cR), u = tl_series_get(s, k, (size_t)cu);
        if (R > 1e-7) {
            ck_assert_msg(u == 1.0, "%s: row %zu R = %g but u = %g", meth, k, R, u);
            on++;
        } else if (R < -1e-7) {
            ck_assert_msg(u == 0.0, "%s: row %zu R = %g but u = %g", meth, k, R, u);
            off++;
        }
    }
    ck_assert(on > 0 && off > 0);
    /* the burn times against the series' thrust */
    ck_assert(pt_out(&r, "nburns") >= 1);
    ck_assert(pt_out(&r, "burn1_off") > pt_out(&r, "burn1_on"));
    tl_result_free(&r);
}
END_TEST

/* The Clohessy-Wiltshire two-impulse Δv (Hill frame: radial xr, along-track
 * ya) from (xr, ya) at rest-relative velocity (vr, va) to the origin in T. */
static double cw_dv(double n, const double r0[2], const double v0[2], double T)
{
    double c = cos(n * T), s = sin(n * T);
    double Prr[2][2] = {{4 - 3 * c, 0}, {6 * (s - n * T), 1}};
    double Prv[2][2] = {{s / n, 2 / n * (1 - c)}, {-2 / n * (1 - c), (4 * s - 3 * n * T) / n}};
    double Pvr[2][2] = {{3 * n * s, 0}, {-6 * n * (1 - c), 0}};
    double Pvv[2][2] = {{c, 2 * s}, {-2 * s, 4 * c - 3}};
    double b[2] = {-(Prr[0][0] * r0[0] + Prr[0][1] * r0[1]),
                   -(Prr[1][0] * r0[0] + Prr[1][1] * r0[1])};
    double det = Prv[0][0] * Prv[1][1] - Prv[0][1] * Prv[1][0];
    double vp[2] = {(Prv[1][1] * b[0] - Prv[0][1] * b[1]) / det,
                    (Prv[0][0] * b[1] - Prv[1][0] * b[0]) / det};
    double vT[2];
    for (int i = 0; i < 2; i++)
        vT[i] = Pvr[i][0] * r0[0] + Pvr[i][1] * r0[1] + Pvv[i][0] * vp[0] + Pvv[i][1] * vp[1];
    return hypot(vp[0] - v0[0], vp[1] - v0[1]) + hypot(vT[0], vT[1]);
}

START_TEST(the_fuel_is_not_below_the_impulsive_bound)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    pt_set(rdv(), v, "e", 0.0);
    tl_result r;
    pt_run_ok(rdv(), v, "accurate", &r);
    double hp = pt_get(rdv(), v, "hp") * 1e3, a = TL_R_EARTH + hp;
    double n = sqrt(TL_MU_EARTH / (a * a * a));
    /* the book's x = -along-track, y = radial */
    double r0[2] = {pt_get(rdv(), v, "y0") * 1e3, -pt_get(rdv(), v, "x0") * 1e3};
    double v0[2] = {pt_get(rdv(), v, "vy0"), -pt_get(rdv(), v, "vx0")};
    /* Lawden: with the primer <= 1 two impulses are the impulsive optimum,
     * a lower bound for finite burns of the same duration */
    ck_assert_msg(pt_out(&r, "primer_max") <= 1.0 + 1e-9, "primer %g",
                  pt_out(&r, "primer_max"));
    double tk = pt_out(&r, "t_k"), dv = cw_dv(n, r0, v0, tk);
    double m0 = pt_get(rdv(), v, "m0"), I = pt_get(rdv(), v, "isp");
    double bound = m0 * (1 - exp(-dv / I)), fuel = pt_out(&r, "fuel");
    /* 2 %: the final miss left by the penalty and the linearisation */
    ck_assert_msg(fuel >= 0.98 * bound, "fuel %g kg below the CW bound %g kg", fuel, bound);
    ck_assert_msg(fuel <= 1.5 * bound, "fuel %g kg absurdly above the CW bound %g kg", fuel,
                  bound);
    tl_result_free(&r);
}
END_TEST

/* The defaults end at the planned time: the misses of the final state (the
 * trajectory's last row, not the summary) are what the penalty left; both
 * methods find the same flight; the fuel is above the two-impulse bound. */
START_TEST(the_rendezvous_conditions_hold_to_the_penalty)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    tl_result r[2];
    pt_run_ok(rdv(), v, "accurate", &r[0]);
    pt_run_ok(rdv(), v, "book", &r[1]);
    for (int k = 0; k < 2; k++) {
        tl_series *s = tl_result_series(&r[k], "trajectory");
        size_t last = s->nrows - 1;
        double x = tl_series_get(s, last, (size_t)tl_series_col(s, "x"));
        double y = tl_series_get(s, last, (size_t)tl_series_col(s, "y"));
        double vx = tl_series_get(s, last, (size_t)tl_series_col(s, "vx"));
        double vy = tl_series_get(s, last, (size_t)tl_series_col(s, "vy"));
        double phi = pt_out(&r[k], "penalty");
        double wr = pt_get(rdv(), v, "w_r"), wv = pt_get(rdv(), v, "w_v");
        TL_ASSERT_NEAR(wr * (x * x + y * y) + wv * (vx * vx + vy * vy), phi, 1e-3 * phi + 1e-15);
        /* 1 cm and 0.1 mm/s: far inside what a docking needs */
        ck_assert_msg(hypot(x, y) < 0.01 && hypot(vx, vy) < 1e-4, "miss %g m, %g m/s",
                      hypot(x, y), hypot(vx, vy));
        TL_ASSERT_NEAR(tl_series_get(s, last, 0), pt_get(rdv(), v, "tguess"), 1e-9);
        ck_assert(pt_out(&r[k], "fuel") >= pt_out(&r[k], "fuel_2imp"));
        ck_assert(pt_out(&r[k], "fuel") <= 1.2 * pt_out(&r[k], "fuel_2imp"));
    }
    double f0 = pt_out(&r[0], "fuel"), f1 = pt_out(&r[1], "fuel");
    TL_ASSERT_NEAR(f1, f0, 1e-4 * f0);
    TL_ASSERT_NEAR(pt_out(&r[1], "burn2_on"), pt_out(&r[0], "burn2_on"), 0.05);
    tl_result_free(&r[0]);
    tl_result_free(&r[1]);
}
END_TEST

/* The sensitivity theorem checks the adjoint system, the transversality
 * and the optimality together: for the optimum of a fixed end time,
 * dm_k/dt_k = H(t_k)/lambda5(t_k); here against the central difference of
 * the fuel of three optimal rendezvous 20 s apart. */
START_TEST(h_at_the_end_is_the_derivative_of_the_fuel_by_the_end_time)
{
    double v[TL_MAX_PARAMS], fuel[3], T0 = 800, h = 20;
    tl_result r;
    double dmdt = NAN;
    for (int k = 0; k < 3; k++) {
        pt_defaults(rdv(), v);
        pt_set(rdv(), v, "tguess", T0 + (k - 1) * h);
        pt_run_ok(rdv(), v, "accurate", &r);
        fuel[k] = pt_out(&r, "fuel");
        if (k == 1)
            dmdt = pt_out(&r, "dmk_dtk");
        tl_result_free(&r);
    }
    double fd = (fuel[0] - fuel[2]) / (2 * h);
    ck_assert(fd > 0);
    TL_ASSERT_NEAR(dmdt, fd, 0.01 * fd);
}
END_TEST

/* The free ends: the motion stops where x stops falling (xmin) or at x = 0
 * (the book's (5.45)), seen in the trajectory's last row, and the misses
 * are smaller than where the descent started. */
START_TEST(the_free_ends_stop_where_they_say)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    pt_set(rdv(), v, "end", _i ? 2 : 1);
    tl_result r;
    pt_run_ok(rdv(), v, "book", &r);
    tl_series *s = tl_result_series(&r, "trajectory");
    size_t last = s->nrows - 1;
    double x = tl_series_get(s, last, (size_t)tl_series_col(s, "x"));
    double vx = tl_series_get(s, last, (size_t)tl_series_col(s, "vx"));
    ck_assert_msg(fabs(vx) < 1e-8 || (_i && fabs(x) < 1e-6), "end %d: x %g m, vx %g m/s", _i,
                  x, vx);
    ck_assert(fabs(pt_out(&r, "t_k") - pt_get(rdv(), v, "tguess")) > 1e-3);
    ck_assert(pt_out(&r, "penalty") < tl_series_get(r.history, 0, 1));
    tl_result_free(&r);
}
END_TEST

/* Esc: an iterate callback asking to stop at the second sweep ends the run
 * with the best iterate so far, marked interrupted. */
static int stop_at_two(void *ctx, const tl_iter_info *it)
{
    long *n = ctx;
    ++*n;
    return it->iteration >= 1;
}

START_TEST(a_user_stop_keeps_the_best_iterate)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    long calls = 0;
    tl_run_opts o = {.iterate = stop_at_two, .progress_ctx = &calls};
    tl_result r;
    tl_result_init(&r);
    ck_assert(tl_problem_run(rdv(), v, &o, &r) == TL_OK);
    ck_assert(r.interrupted);
    ck_assert_int_eq(r.interrupted_after, 2);
    ck_assert(r.history && r.history->nrows == 2);
    double f0 = tl_series_get(r.history, 0, 1), f1 = tl_series_get(r.history, 1, 1);
    /* the final flight samples the output, so CVODE steps differently */
    TL_ASSERT_NEAR(pt_out(&r, "penalty"), fmin(f0, f1), 1e-4 * fmin(f0, f1));
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double value, const char *word)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(rdv(), v);
    pt_set(rdv(), v, name, value);
    tl_run_opts o = {0};
    tl_result r;
    tl_result_init(&r);
    tl_status st = tl_problem_run(rdv(), v, &o, &r);
    ck_assert_msg(st != TL_OK, "%s = %g was accepted", name, value);
    ck_assert_msg(strstr(r.message, word) != NULL, "%s = %g: message '%s' does not name %s",
                  name, value, r.message, word);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused_by_name)
{
    refused("x0", 0.0, "x0");
    refused("x0", -3.0, "x0");
    refused("e", 0.95, "e");
    refused("y0", -250.0, "y0");
    refused("mdot", 1e-4, "mdot");
    refused("maxiter", 2.5, "maxiter");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("rendezvous");
    TCase *tc = tcase_create("rendezvous");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, the_unpowered_motion_is_the_difference_of_two_kepler_orbits);
    tcase_add_test(tc, the_two_impulse_guess_arrives_in_the_full_equations);
    tcase_add_loop_test(tc, the_thrust_follows_the_switching_function, 0, 2);
    tcase_add_test(tc, the_fuel_is_not_below_the_impulsive_bound);
    tcase_add_test(tc, the_rendezvous_conditions_hold_to_the_penalty);
    tcase_add_test(tc, h_at_the_end_is_the_derivative_of_the_fuel_by_the_end_time);
    tcase_add_loop_test(tc, the_free_ends_stop_where_they_say, 0, 2);
    tcase_add_test(tc, a_user_stop_keeps_the_best_iterate);
    tcase_add_test(tc, bad_input_is_refused_by_name);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
