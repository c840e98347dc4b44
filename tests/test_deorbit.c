/* deorbit (sections 4.1-4.2, tasks 4.1-4.2) against independent truth:
 * the two-body problem integrated numerically with the ODE layer from a
 * post-burn state built here by vectors (never by (4.4)-(4.9)), closed
 * forms derived by hand for the circular orbit (the optimal chi of task
 * 4.1, the retro impulse of task 4.2, the impulse that just grazes the
 * boundary), and the book's statement on the optimal burn point (L2973). */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem.h"
#include "problem_test.h"

#define MU 3.986e14
#define RE 6371e3

#define NPAR TL_MAX_PARAMS

static const tl_problem *deorbit(void)
{
    return pt_problem("deorbit");
}

/* The parameters by name (shown units: km, deg, m/s). */
static void values(double *v, double p_km, double e, double eta, double dv, double chi,
                   double hatm, double threq)
{
    const tl_problem *p = deorbit();
    pt_defaults(p, v);
    pt_set(p, v, "p", p_km);
    pt_set(p, v, "e", e);
    pt_set(p, v, "eta", eta);
    pt_set(p, v, "dv", dv);
    pt_set(p, v, "chi", chi);
    pt_set(p, v, "h_atm", hatm);
    pt_set(p, v, "theta_req", threq);
}

static double par(const double *v, const char *name)
{
    return pt_get(deorbit(), v, name);
}

static tl_status run(const double *v, tl_result *r)
{
    tl_result_init(r);
    return tl_problem_run(deorbit(), v, NULL, r);
}

static void run_ok(const double *v, tl_result *r)
{
    tl_status st = run(v, r);
    ck_assert_msg(st == TL_OK, "deorbit failed: %s", r->message);
}

static double sv(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

/* ---- the two-body problem, numerically ----------------------------------- */

static int two_body(double t, const double *y, double *yd, void *u)
{
    (void)t, (void)u;
    double r = hypot(y[0], y[1]), k = -MU / (r * r * r);
    yd[0] = y[2], yd[1] = y[3], yd[2] = k * y[0], yd[3] = k * y[1];
    return 0;
}

static double boundary(double t, const double *y, void *u)
{
    (void)t;
    return hypot(y[0], y[1]) - *(const double *)u;
}

typedef struct arrival {
    double V, theta, t, arc;
} arrival;

/* The burn applied as a vector at the true anomaly eta of the orbit
 * (p, e): V0 from the radial and transverse speeds, the impulse along -V0
 * turned by chi towards the Earth; then the conic integrated to r_атм. */
static arrival propagate(double p, double e, double eta, double dv, double chi, double r_atm)
{
    double r0 = p / (1 + e * cos(eta));
    double vr = sqrt(MU / p) * e * sin(eta), vt = sqrt(MU / p) * (1 + e * cos(eta));
    double V0 = hypot(vr, vt), ut = -vt / V0, ur = -vr / V0; /* -V0 direction */
    double dt_ = ut * cos(chi) - ur * sin(chi), dr_ = ut * sin(chi) + ur * cos(chi);
    vt += dv * dt_;
    vr += dv * dr_;
    double er[2] = {cos(eta), sin(eta)}, et[2] = {-sin(eta), cos(eta)};
    double y0[4] = {r0 * er[0], r0 * er[1], vr * er[0] + vt * et[0], vr * er[1] + vt * et[1]};
    tl_event ev = {"r = r_atm", boundary, -1, 1};
    tl_ode_problem prob = {.n = 4, .t0 = 0, .tmax = 1e6, .y0 = y0, .rhs = two_body,
                           .user = &r_atm, .events = &ev, .nevents = 1};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(rep.stop_event, 0);
    const double *y = rep.y_end;
    double r = hypot(y[0], y[1]), V = hypot(y[2], y[3]);
    arrival a = {V, asin((y[0] * y[2] + y[1] * y[3]) / (r * V)), rep.t_end, 0};
    a.arc = atan2(y0[0] * y[1] - y0[1] * y[0], y0[0] * y[0] + y0[1] * y[1]);
    if (a.arc < 0)
        a.arc += TL_TWO_PI;
    return a;
}

static void against_two_body(const double *v)
{
    tl_result r;
    run_ok(v, &r);
    arrival a = propagate(par(v, "p") * 1e3, par(v, "e"), par(v, "eta") * TL_DEG2RAD,
                          par(v, "dv"), par(v, "chi") * TL_DEG2RAD, RE + par(v, "h_atm") * 1e3);
    TL_ASSERT_NEAR(sv(&r, "V_in"), a.V, 1e-5);
    TL_ASSERT_NEAR(sv(&r, "theta_in"), a.theta, 1e-8);
    TL_ASSERT_NEAR(sv(&r, "t_arc"), a.t, 1e-4);
    TL_ASSERT_NEAR(sv(&r, "arc"), a.arc, 1e-8);
    ck_assert(sv(&r, "theta_in") < 0); /* descending, in the program's sign */
    tl_result_free(&r);
}

START_TEST(retro_burn_from_a_circular_orbit_matches_two_body)
{
    static const double cases[][3] = {
        /* h0 (km), dv (m/s), h_atm (km) */
        {300, 100, 120}, {500, 200, 100}, {250, 60, 120}, {400, 1000, 120}, {1000, 400, 100},
    };
    double v[NPAR];
    values(v, (RE / 1e3 + cases[_i][0]), 0, 180, cases[_i][1], 0, cases[_i][2], -2);
    against_two_body(v);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sv(&r, "dtheta"), 0.0, 0);
    TL_ASSERT_NEAR(sv(&r, "V1"), sqrt(MU / (par(v, "p") * 1e3)) - par(v, "dv"), 1e-9);
    tl_result_free(&r);
}
END_TEST

START_TEST(any_burn_from_an_ellipse_matches_two_body)
{
    static const double cases[][5] = {
        /* p (km), e, eta (deg), dv, chi (deg) */
        {7500, 0.1, 120, 300, 30},   {7500, 0.1, 250, 300, -20}, {8000, 0.15, 180, 500, 10},
        {7000, 0.05, 30, 500, 60},   {9000, 0.2, 300, 1500, -45}, {6900, 0.02, 90, 2500, 120},
        {7000, 0.05, 300, 6000, 150}, /* a hyperbola after the burn */
    };
    const double *c = cases[_i];
    double v[NPAR];
    values(v, c[0], c[1], c[2], c[3], c[4], 120, -2);
    against_two_body(v);
    if (_i == 6) {
        tl_result r;
        run_ok(v, &r);
        ck_assert_msg(sv(&r, "e1") > 1, "e1 = %g", sv(&r, "e1"));
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(task_4_1_optimal_chi_of_a_circular_orbit)
{
    /* by hand from (4.9) with theta0 = 0: d cos theta_вх / d cos chi = 0 at
     * cos chi* = (dv^2 + xi)/(V0 dv), when that is below 1; else chi* = 0 */
    static const double cases[][3] = {
        {130, 100, 120}, {125, 150, 120}, {140, 300, 120}, {300, 100, 120}, {200, 80, 100},
    };
    double r0 = RE + cases[_i][0] * 1e3, dv = cases[_i][1], ra = RE + cases[_i][2] * 1e3;
    double V0 = sqrt(MU / r0), xi = 2 * MU / r0 * (r0 / ra - 1);
    double c = (dv * dv + xi) / (V0 * dv), want = c < 1 ? acos(c) : 0.0;
    double v[NPAR];
    values(v, r0 / 1e3, 0, 0, dv, 0, cases[_i][2], -1);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sv(&r, "chi_opt"), want, 1e-5);
    /* and the steepest entry there is that of the two-body problem */
    arrival a = propagate(r0, 0, 0, dv, want, ra);
    TL_ASSERT_NEAR(sv(&r, "theta_in_opt"), a.theta, 1e-7);
    ck_assert(sv(&r, "theta_in_opt") <= sv(&r, "theta_in") + 1e-15);
    tl_result_free(&r);
}
END_TEST

START_TEST(steepest_entry_from_an_ellipse_is_a_retro_burn_at_apogee)
{
    /* L2973: when r~ is not close to 1 the optimum of (4.11) is eta = pi,
     * chi = 0. Orbit 200 x 1000 km, boundary 120 km (r~ = 1.136). */
    double rp = RE + 200e3, ra = RE + 1000e3, e = (ra - rp) / (ra + rp);
    double p = 2 * ra * rp / (ra + rp);
    double v[NPAR];
    values(v, p / 1e3, e, 60, 150, 0, 120, -2);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sv(&r, "eta_best"), TL_PI, 1e-4);
    TL_ASSERT_NEAR(sv(&r, "chi_best"), 0.0, 1e-4);
    arrival a = propagate(p, e, TL_PI, 150, 0, RE + 120e3);
    TL_ASSERT_NEAR(sv(&r, "theta_in_best"), a.theta, 1e-7);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_4_2_retro_impulse_for_a_required_angle)
{
    /* by hand: with u = V0 - dv, cos theta = r~ u / sqrt(u^2 + xi), so
     * u = c sqrt(xi/(r~^2 - c^2)) and V_вх = sqrt(u^2 + xi) */
    static const double cases[][3] = {{300, 120, -2}, {400, 100, -3}, {250, 120, -1.5},
                                      {500, 120, -5}};
    double r0 = RE + cases[_i][0] * 1e3, ratm = RE + cases[_i][1] * 1e3;
    double th = cases[_i][2] * TL_DEG2RAD, c = cos(th), rt = r0 / ratm;
    double V0 = sqrt(MU / r0), xi = 2 * MU / r0 * (rt - 1);
    double u = c * sqrt(xi / (rt * rt - c * c));
    double v[NPAR];
    values(v, r0 / 1e3, 0, 180, 300, 0, cases[_i][1], cases[_i][2]);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sv(&r, "dv_retro"), V0 - u, 1e-5);
    TL_ASSERT_NEAR(sv(&r, "V_in_retro"), sqrt(u * u + xi), 1e-5);
    /* the two-body problem enters at the required angle with it */
    arrival a = propagate(r0, 0, 0, sv(&r, "dv_retro"), 0, ratm);
    TL_ASSERT_NEAR(a.theta, th, 1e-7);
    /* far from the boundary the retro burn is the cheapest (L2973) */
    TL_ASSERT_NEAR(sv(&r, "dv_min"), sv(&r, "dv_retro"), 1e-3);
    tl_result_free(&r);
}
END_TEST

START_TEST(smallest_impulse_near_the_boundary_is_not_retro)
{
    /* r~ close to 1: a tilted impulse does better than the retro one */
    double v[NPAR];
    values(v, RE / 1e3 + 130, 0, 0, 100, 0, 120, -3);
    tl_result r;
    run_ok(v, &r);
    double dvm = sv(&r, "dv_min"), chi = sv(&r, "chi_dv_min");
    ck_assert_msg(dvm < sv(&r, "dv_retro") - 1.0, "dv_min %g, dv_retro %g", dvm,
                  sv(&r, "dv_retro"));
    ck_assert(chi > 0.1);
    arrival a = propagate(RE + 130e3, 0, 0, dvm, chi, RE + 120e3);
    TL_ASSERT_NEAR(a.theta, -3 * TL_DEG2RAD, 1e-5);
    tl_result_free(&r);
}
END_TEST

START_TEST(a_burn_that_does_not_reach_the_atmosphere_is_reported)
{
    /* 300 km circular, boundary 120 km: the perigee reaches 120 km when
     * V1 = sqrt(2 mu r_атм/(r0 (r0 + r_атм))) (by hand) */
    double r0 = RE + 300e3, ra = RE + 120e3;
    double need = sqrt(MU / r0) - sqrt(2 * MU * ra / (r0 * (r0 + ra)));
    double v[NPAR];
    values(v, r0 / 1e3, 0, 180, 40, 0, 120, -2);
    tl_result r;
    ck_assert_int_eq(run(v, &r), TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "the burn does not reach the atmosphere") != NULL, "%s",
                  r.message);
    const char *at = strstr(r.message, "at this chi is ");
    ck_assert_msg(at != NULL, "%s", r.message);
    double got = 0;
    ck_assert_int_eq(sscanf(at, "at this chi is %lf m/s", &got), 1);
    TL_ASSERT_NEAR(got, need, 1e-3);
    tl_result_free(&r);
    values(v, r0 / 1e3, 0, 180, need + 0.01, 0, 120, -2);
    run_ok(v, &r);
    TL_ASSERT_NEAR(sv(&r, "theta_in"), 0.0, 0.01); /* grazing */
    tl_result_free(&r);
}
END_TEST

START_TEST(invalid_burns_are_refused)
{
    double v[NPAR];
    tl_result r;
    values(v, RE / 1e3 + 300, 0, 180, 8000, 0, 120, -2);
    ck_assert_int_eq(run(v, &r), TL_EINVAL);
    ck_assert_msg(strncmp(r.message, "dv = 8000 m/s at chi = 0 deg reverses the motion", 48) == 0,
                  "%s", r.message);
    tl_result_free(&r);
    values(v, RE / 1e3 + 100, 0, 180, 100, 0, 120, -2);
    ck_assert_int_eq(run(v, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "it must be above h_atm = 120 km") != NULL, "%s", r.message);
    tl_result_free(&r);
    values(v, RE / 1e3 + 300, 1.0, 180, 100, 0, 120, -2);
    ck_assert_int_eq(run(v, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, "e = 1 is out of range: allowed 0 <= e < 1");
    tl_result_free(&r);
    values(v, RE / 1e3 + 300, 0, 180, 100, 0, 120, 1);
    ck_assert_int_eq(run(v, &r), TL_EINVAL);
    ck_assert_str_eq(r.message,
                     "theta_req = 1 is out of range: allowed -89 <= theta_req < 0 deg");
    tl_result_free(&r);
}
END_TEST

START_TEST(the_figure_curves_follow_the_entry_angle)
{
    double v[NPAR];
    values(v, 7500, 0.1, 120, 300, 30, 120, -2);
    tl_result r;
    run_ok(v, &r);
    const tl_series *s = tl_result_series(&r, "sweep");
    ck_assert_ptr_nonnull(s);
    int cx = tl_series_col(s, "chi"), c1 = tl_series_col(s, "th_1"), c2 = tl_series_col(s, "th_2");
    ck_assert(cx >= 0 && c1 >= 0 && c2 >= 0);
    int seen_given = 0;
    for (size_t k = 0; k < s->nrows; k++) {
        double chi = tl_series_get(s, k, (size_t)cx);
        if (k > 0)
            ck_assert(chi > tl_series_get(s, k - 1, (size_t)cx));
        if (fabs(chi - 30 * TL_DEG2RAD) < 1e-12) {
            seen_given = 1;
            TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)c1), sv(&r, "theta_in"), 1e-12);
        }
        if (k % 45 == 0 && isfinite(tl_series_get(s, k, (size_t)c2))) {
            arrival a = propagate(7500e3, 0.1, 120 * TL_DEG2RAD, 600, chi, RE + 120e3);
            TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)c2), a.theta, 1e-7);
        }
    }
    ck_assert(seen_given);
    tl_result_free(&r);
}
END_TEST

/* ---- the book's tasks by their presets ------------------------------------ */

/* The circular orbit of a task preset: r0, V0, r_атм, r~ and xi of (4.8). */
typedef struct circ {
    double r0, V0, ra, rt, xi;
} circ;

static circ circular(const double *v)
{
    circ c;
    ck_assert(par(v, "e") == 0.0);
    c.r0 = par(v, "p") * 1e3;
    c.V0 = sqrt(MU / c.r0);
    c.ra = RE + par(v, "h_atm") * 1e3;
    c.rt = c.r0 / c.ra;
    c.xi = 2 * MU / c.r0 * (c.rt - 1);
    return c;
}

START_TEST(task_4_1_by_its_preset)
{
    double v[NPAR];
    pt_task(deorbit(), "4.1", v);
    circ c = circular(v);
    double dv = par(v, "dv");
    /* by hand from (4.9) with theta0 = 0: cos theta_вх is least at
     * cos chi* = (dv^2 + xi)/(V0 dv), and there cos theta_вх =
     * r~ sqrt(V0^2 - dv^2 - xi)/V0 */
    double cchi = (dv * dv + c.xi) / (c.V0 * dv);
    ck_assert_msg(cchi < 1.0, "the preset's impulse is too small to tilt: cos chi* = %g", cchi);
    tl_result r;
    pt_run_ok(deorbit(), v, NULL, &r);
    pt_near(sv(&r, "chi_opt"), acos(cchi), 1e-5, "chi*");
    double cth = c.rt * sqrt(c.V0 * c.V0 - dv * dv - c.xi) / c.V0;
    pt_near(sv(&r, "theta_in_opt"), -acos(cth), 1e-8, "theta_вх at chi*");
    /* the two-body problem flown with chi* enters at that angle, and the
     * retro burn with the same impulse enters flatter */
    arrival a = propagate(c.r0, 0, TL_PI, dv, acos(cchi), c.ra);
    pt_near(a.theta, -acos(cth), 1e-7, "two-body theta_вх at chi*");
    ck_assert(sv(&r, "theta_in_opt") < sv(&r, "theta_in"));
    tl_result_free(&r);
}
END_TEST

START_TEST(task_4_2_by_its_preset)
{
    double v[NPAR];
    pt_task(deorbit(), "4.2", v);
    circ c = circular(v);
    ck_assert(par(v, "chi") == 0.0);
    double th = par(v, "theta_req") * TL_DEG2RAD, k = cos(th);
    /* by hand: u = V0 - dv with cos theta = r~ u/sqrt(u^2 + xi) (4.8) */
    double u = k * sqrt(c.xi / (c.rt * c.rt - k * k));
    tl_result r;
    pt_run_ok(deorbit(), v, NULL, &r);
    double dv = sv(&r, "dv_retro"), vin = sv(&r, "V_in_retro");
    pt_near(dv, c.V0 - u, 1e-5, "retro dv");
    /* V_вх from the energy (vis-viva) and the angular momentum: both hold */
    double V1 = c.V0 - dv;
    pt_near(vin, sqrt(V1 * V1 + 2 * MU * (1 / c.ra - 1 / c.r0)), 1e-6, "V_вх, vis-viva");
    pt_near(V1 * c.r0, vin * c.ra * cos(th), 1e-9 * V1 * c.r0, "V1 r0 = V_вх r_атм cos θ");
    /* more than the Hohmann-like burn that only grazes r_атм (theta = 0):
     * V1 = sqrt(2 mu r_атм/(r0 (r0 + r_атм))) by vis-viva at the apsides */
    double graze = c.V0 - sqrt(2 * MU * c.ra / (c.r0 * (c.r0 + c.ra)));
    ck_assert_msg(dv > graze, "dv %g <= grazing %g", dv, graze);
    tl_result_free(&r);
    /* and the grazing limit: theta_req -> 0 gives the Hohmann-like burn */
    pt_set(deorbit(), v, "theta_req", -1e-3);
    pt_run_ok(deorbit(), v, NULL, &r);
    pt_near(sv(&r, "dv_retro"), graze, 1e-3, "grazing dv (vis-viva)");
    tl_result_free(&r);
}
END_TEST

START_TEST(one_method_and_both_tasks_declared)
{
    const tl_problem *p = deorbit();
    size_t n;
    tl_problem_methods(p, &n);
    ck_assert_uint_eq(n, 1); /* closed forms and a search: nothing to choose */
    ck_assert_ptr_nonnull(tl_problem_preset(p, "4.1"));
    ck_assert_ptr_nonnull(tl_problem_preset(p, "4.2"));
    tl_error err;
    ck_assert_msg(tl_problem_validate(p, &err) == TL_OK, "%s", err.msg);
}
END_TEST

/* ---- progress and cancel ------------------------------------------------------ */

typedef struct progress_log {
    long calls, stop_at;
    double last;
    int backwards;
} progress_log;

static int count_progress(void *ctx, double fraction, long it, double f)
{
    (void)it, (void)f;
    progress_log *g = ctx;
    g->calls++;
    if (fraction < g->last || fraction < 0.0 || fraction > 1.0)
        g->backwards = 1;
    g->last = fraction;
    return g->stop_at > 0 && g->calls >= g->stop_at;
}

/* An elliptic orbit: the searches over the burn point are the long part. */
static tl_status run_logged(progress_log *g, tl_result *r)
{
    double v[NPAR];
    values(v, 9000, 0.2, 300, 1500, 0, 120, -5);
    tl_run_opts o = {.progress = count_progress, .progress_ctx = g};
    tl_result_init(r);
    return tl_problem_run(deorbit(), v, &o, r);
}

START_TEST(the_searches_report_progress_and_stop_at_once)
{
    progress_log all = {0};
    tl_result r;
    ck_assert_int_eq(run_logged(&all, &r), TL_OK);
    /* a report per burn point tried (37 grid points and the golden
     * section, for the optimum and for each bisection step) */
    ck_assert_msg(all.calls > 37 * 10, "%ld reports", all.calls);
    ck_assert(!all.backwards);
    pt_near(all.last, 1.0, 1e-12, "the last fraction");
    tl_result_free(&r);
    static const long stops[] = {1, 50, 1000};
    for (size_t k = 0; k < 3; k++) {
        progress_log g = {.stop_at = stops[k]};
        ck_assert_int_eq(run_logged(&g, &r), TL_ECANCEL);
        ck_assert_int_eq(g.calls, stops[k]); /* no report after the one that said stop */
        ck_assert(!tl_result_find(&r, "dv_min")->set);
        tl_result_free(&r);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("deorbit");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, retro_burn_from_a_circular_orbit_matches_two_body, 0, 5);
    tcase_add_loop_test(tc, any_burn_from_an_ellipse_matches_two_body, 0, 7);
    tcase_add_loop_test(tc, task_4_1_optimal_chi_of_a_circular_orbit, 0, 5);
    tcase_add_test(tc, steepest_entry_from_an_ellipse_is_a_retro_burn_at_apogee);
    tcase_add_loop_test(tc, task_4_2_retro_impulse_for_a_required_angle, 0, 4);
    tcase_add_test(tc, smallest_impulse_near_the_boundary_is_not_retro);
    tcase_add_test(tc, a_burn_that_does_not_reach_the_atmosphere_is_reported);
    tcase_add_test(tc, invalid_burns_are_refused);
    tcase_add_test(tc, the_figure_curves_follow_the_entry_angle);
    tcase_add_test(tc, task_4_1_by_its_preset);
    tcase_add_test(tc, task_4_2_by_its_preset);
    tcase_add_test(tc, one_method_and_both_tasks_declared);
    tcase_add_test(tc, the_searches_report_progress_and_stop_at_once);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
