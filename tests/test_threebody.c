/* threebody against independent truth: the Jacobi integral (2.84)
 * evaluated here from the end state, RK4's fourth order (halving the step
 * divides the drift by about 16), the equilibrium at L4 (placed here by
 * its geometry), a direct integration of the restricted problem in the
 * inertial frame (the primaries on circles) compared with the rotating
 * frame's trajectory turned back by w t, the accelerations (2.80) against
 * finite differences of U (2.81) as in (2.82), the collision events
 * against the end state's distance, and bad inputs refused. */
#include "check_tap.h"

#include <string.h>

#include "models/cr3bp_model.h"
#include "ode.h"
#include "problem_test.h"

#define PI 3.14159265358979323846
#define MU_M 4.903e12
#define MU_E 3.986e14
#define D 384400e3
#define OMEGA (2 * PI / (86400 * 27.3217))
#define R_EARTH 6371e3
#define R_MOON 1736.7e3
#define DAY 86400.0

static const tl_problem *tb(void)
{
    return pt_problem("threebody");
}

static double x_earth(void) { return -D * MU_M / (MU_M + MU_E); }
static double x_moon(void) { return D * MU_E / (MU_M + MU_E); }

/* (2.84) written here: C = V^2 - 2 (mu3/rho3 + mu2/rho2) - w^2 (X^2 + Y^2) */
static double jacobi(const double *y)
{
    double re = sqrt(pow(y[0] - x_earth(), 2) + y[1] * y[1] + y[2] * y[2]);
    double rm = sqrt(pow(y[0] - x_moon(), 2) + y[1] * y[1] + y[2] * y[2]);
    return y[3] * y[3] + y[4] * y[4] + y[5] * y[5] - 2 * (MU_E / re + MU_M / rm) -
           OMEGA * OMEGA * (y[0] * y[0] + y[1] * y[1]);
}

static void end_state(const tl_result *r, double *y)
{
    static const char *n[6] = {"x_end", "y_end", "z_end", "vx_end", "vy_end", "vz_end"};
    for (int k = 0; k < 6; k++)
        y[k] = pt_out(r, n[k]);
}

static void custom(double *v, const double *y)
{
    static const char *n[6] = {"x", "y", "z", "vx", "vy", "vz"};
    pt_set(tb(), v, "start", 0);
    for (int k = 0; k < 6; k++)
        pt_set(tb(), v, n[k], k < 3 ? y[k] / 1e3 : y[k]);
}

static const char *starts[3] = {"near-L4", "lunar-flyby", "hill-bound"};

static void set_start(double *v, int i)
{
    const tl_param_def *d = &tb()->params[tl_param_find(tb()->params, tb()->nparams, "start")];
    const tl_choice *c = tl_param_option_parse(d, starts[i]);
    ck_assert(c != NULL);
    pt_set(tb(), v, "start", c->value);
}

/* The "done when": C kept to 1e-9 relative over 30 days by CVODE,
 * for each of the examples; the drift reported is what the end state
 * gives here. _i: the start. */
START_TEST(cvode_keeps_the_jacobi_integral)
{
    double v[TL_MAX_PARAMS], y[6];
    pt_defaults(tb(), v);
    set_start(v, _i);
    pt_set(tb(), v, "days", 30);
    tl_result r;
    pt_run_ok(tb(), v, "accurate", &r);
    ck_assert(pt_out(&r, "t_end") == 30 * DAY);
    end_state(&r, y);
    double c0 = pt_out(&r, "c_start"), c1 = jacobi(y);
    ck_assert_msg(fabs(c1 - c0) / fabs(c0) < 1e-9, "%s: dC/C = %g", starts[_i],
                  (c1 - c0) / c0);
    ck_assert(pt_out(&r, "jacobi_drift") < 1e-9);
    ck_assert(pt_out(&r, "jacobi_drift") >= fabs(c1 - c0) / fabs(c0) * 0.999);
    tl_result_free(&r);
}
END_TEST

/* RK4's Jacobi drift falls about 16 times when its step is halved (the
 * lunar orbit of hill-bound, 30 days, steps of 1200 s and 600 s). */
START_TEST(rk4_is_fourth_order)
{
    double v[TL_MAX_PARAMS], drift[2];
    pt_defaults(tb(), v);
    set_start(v, 2);
    pt_set(tb(), v, "compare", 0);
    for (int k = 0; k < 2; k++) {
        tl_result r;
        pt_set(tb(), v, "step", k ? 600 : 1200);
        pt_run_ok(tb(), v, "book", &r);
        drift[k] = pt_out(&r, "jacobi_drift");
        tl_result_free(&r);
    }
    double ratio = drift[0] / drift[1];
    ck_assert_msg(ratio > 12 && ratio < 20, "drift %g, %g: ratio %g", drift[0], drift[1], ratio);
}
END_TEST

/* At rest exactly at L4 (placed here by the geometry: equal distances
 * rho = ((mu2 + mu3)/w^2)^(1/3)) the craft stays there: 30 days within
 * 1 km, with either method. */
START_TEST(at_l4_it_stays)
{
    double rho = cbrt((MU_M + MU_E) / (OMEGA * OMEGA));
    double y0[6] = {x_earth() + D / 2, sqrt(rho * rho - D * D / 4), 0, 0, 0, 0};
    double v[TL_MAX_PARAMS], y[6];
    pt_defaults(tb(), v);
    custom(v, y0);
    for (int m = 0; m < 2; m++) {
        tl_result r;
        pt_run_ok(tb(), v, m ? "book" : "accurate", &r);
        end_state(&r, y);
        double moved = hypot(y[0] - y0[0], y[1] - y0[1]);
        ck_assert_msg(moved < 1e3, "moved %g m", moved);
        tl_result_free(&r);
    }
}
END_TEST

/* near-L4 (2000 km off, at rest) librates about L4 and stays within
 * 50 000 km of it for a year (L4 stable: the mass ratio is below 0.0385),
 * and the close-up marks L4 but not the Moon. */
START_TEST(near_l4_librates)
{
    double rho = cbrt((MU_M + MU_E) / (OMEGA * OMEGA));
    double l4[2] = {x_earth() + D / 2, sqrt(rho * rho - D * D / 4)};
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    set_start(v, 0);
    pt_set(tb(), v, "days", 365);
    pt_set(tb(), v, "compare", 0);
    tl_result r;
    pt_run_ok(tb(), v, "accurate", &r);
    pt_near(pt_out(&r, "x0"), l4[0] + 2e6, 1e-3, "the start");
    const tl_series *s = tl_result_series(&r, "trajectory");
    double far = 0;
    for (size_t i = 0; i < s->nrows; i++)
        far = fmax(far, hypot(tl_series_get(s, i, 1) - l4[0], tl_series_get(s, i, 2) - l4[1]));
    ck_assert_msg(far < 5e7 && far > 5e6, "%g m from L4", far);
    ck_assert(tl_result_find(&r, "near_l4_x")->set);
    ck_assert(!tl_result_find(&r, "near_moon_x")->set);
    tl_result_free(&r);
}
END_TEST

/* ---- the inertial frame: the primaries on circles ---- */

static int inertial_rhs(double t, const double *y, double *f, void *user)
{
    (void)user;
    double c = cos(OMEGA * t), s = sin(OMEGA * t);
    double pe[2] = {x_earth() * c, x_earth() * s}, pm[2] = {x_moon() * c, x_moon() * s};
    double de[3] = {y[0] - pe[0], y[1] - pe[1], y[2]}, dm[3] = {y[0] - pm[0], y[1] - pm[1], y[2]};
    double re = sqrt(de[0] * de[0] + de[1] * de[1] + de[2] * de[2]);
    double rm = sqrt(dm[0] * dm[0] + dm[1] * dm[1] + dm[2] * dm[2]);
    for (int k = 0; k < 3; k++) {
        f[k] = y[3 + k];
        f[3 + k] = -MU_E * de[k] / (re * re * re) - MU_M * dm[k] / (rm * rm * rm);
    }
    return 0;
}

/* The rotating state of y (rotating) at time t in the inertial frame:
 * r_in = A(wt) r, v_in = A(wt) (v + w x r). */
static void to_inertial(const double *y, double t, double *out)
{
    double c = cos(OMEGA * t), s = sin(OMEGA * t);
    double vx = y[3] - OMEGA * y[1], vy = y[4] + OMEGA * y[0];
    out[0] = c * y[0] - s * y[1];
    out[1] = s * y[0] + c * y[1];
    out[2] = y[2];
    out[3] = c * vx - s * vy;
    out[4] = s * vx + c * vy;
    out[5] = y[5];
}

/* A trajectory out of the plane (hill-bound lifted by Z' = 100 m/s),
 * 10 days, by the problem in the rotating frame and here in the
 * inertial frame: the same end to 100 m. */
START_TEST(the_inertial_frame_agrees)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    set_start(v, 2);
    pt_set(tb(), v, "days", 10);
    tl_result r;
    pt_run_ok(tb(), v, "accurate", &r);
    double y0[6] = {pt_out(&r, "x0"), pt_out(&r, "y0"), 0, pt_out(&r, "vx0"), pt_out(&r, "vy0"),
                    100};
    tl_result_free(&r);
    pt_defaults(tb(), v);
    custom(v, y0);
    pt_set(tb(), v, "days", 10);
    pt_run_ok(tb(), v, "accurate", &r);
    double yr[6], want[6], yi[6];
    end_state(&r, yr);
    tl_result_free(&r);
    to_inertial(yr, 10 * DAY, want);
    double s0[6];
    to_inertial(y0, 0, s0);
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-13;
    o.atol = 1e-6;
    tl_ode_problem p = {6, 0, 10 * DAY, s0, inertial_rhs, NULL, NULL, 0, NULL, NULL};
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    memcpy(yi, rep.y_end, sizeof yi);
    double dr = sqrt(pow(yi[0] - want[0], 2) + pow(yi[1] - want[1], 2) + pow(yi[2] - want[2], 2));
    ck_assert_msg(dr < 100, "the frames differ by %g m", dr);
    ck_assert(fabs(want[2]) > 1e5); /* it did leave the plane */
}
END_TEST

/* (2.82) <-> (2.80): the acceleration at rest is -grad U, by central
 * differences of U at points round both bodies and out of the plane. */
START_TEST(accelerations_are_minus_grad_u)
{
    tl_cr3bp m;
    tl_cr3bp_init(&m, MU_M, MU_E, OMEGA, D);
    static const double pts[4][3] = {
        {1e8, 2e8, 3e7}, {3.7e8, 1e7, -5e6}, {-4e8, -1e8, 2e7}, {1e7, -1e7, 1e7}};
    for (int i = 0; i < 4; i++) {
        double y[6] = {pts[i][0], pts[i][1], pts[i][2], 0, 0, 0}, a[3];
        tl_cr3bp_accel(&m, y, a);
        for (int k = 0; k < 3; k++) {
            double h = 1e3, p[3], q[3];
            memcpy(p, pts[i], sizeof p);
            memcpy(q, pts[i], sizeof q);
            p[k] += h;
            q[k] -= h;
            double g = (tl_cr3bp_potential(&m, p) - tl_cr3bp_potential(&m, q)) / (2 * h);
            ck_assert_msg(fabs(a[k] + g) < 1e-6 * (fabs(g) + 1e-6), "point %d axis %d: %g %g",
                          i, k, a[k], -g);
        }
    }
    /* and the Coriolis terms 2 w Y', -2 w X' */
    double y[6] = {1e8, 2e8, 0, 10, 20, 0}, y0[6] = {1e8, 2e8, 0, 0, 0, 0}, a[3], b[3];
    tl_cr3bp_accel(&m, y, a);
    tl_cr3bp_accel(&m, y0, b);
    pt_near(a[0] - b[0], 2 * OMEGA * 20, 1e-15, "2 w Y'");
    pt_near(a[1] - b[1], -2 * OMEGA * 10, 1e-15, "-2 w X'");
}
END_TEST

/* Dropped at rest 10 000 km from the Earth's centre (or 5 000 km from the
 * Moon's) the craft falls: the run stops at the surface, says so, and
 * the end state is R from the centre. */
START_TEST(collisions_stop_the_flight)
{
    double v[TL_MAX_PARAMS];
    for (int b = 0; b < 2; b++) {
        double xc = b ? x_moon() : x_earth(), rb = b ? R_MOON : R_EARTH;
        double y0[6] = {xc, b ? 5e6 : 1e7, 0, 0, 0, 0}, y[6];
        pt_defaults(tb(), v);
        custom(v, y0);
        for (int m = 0; m < 2; m++) {
            tl_result r;
            pt_run_ok(tb(), v, m ? "book" : "accurate", &r);
            ck_assert(pt_out(&r, b ? "hit_moon" : "hit_earth") == 1);
            ck_assert(pt_out(&r, b ? "hit_earth" : "hit_moon") == 0);
            ck_assert(pt_out(&r, "t_end") < DAY);
            ck_assert_str_eq(tl_result_find(&r, "stop")->text,
                             b ? "hit the Moon" : "hit the Earth");
            end_state(&r, y);
            pt_near(hypot(y[0] - xc, y[1]), rb, 1.0, "the surface");
            tl_result_free(&r);
        }
    }
}
END_TEST

/* hill-bound: C below C(L1) (computed here), and it stays round the Moon. */
START_TEST(hill_bound_cannot_leave_the_moon)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    set_start(v, 2);
    tl_result r;
    pt_run_ok(tb(), v, "accurate", &r);
    tl_result lr;
    double lv[TL_MAX_PARAMS];
    const tl_problem *lib = pt_problem("libration");
    pt_task(lib, "2.26", lv);
    pt_run_ok(lib, lv, "accurate", &lr);
    double cl1 = pt_out(&lr, "l1_c");
    ck_assert(pt_out(&r, "c_start") < cl1);
    ck_assert(pt_out(&r, "bound_by_l1") == 1);
    /* the region 2U <= C round the Moon ends short of L1 */
    double l1_rho = pt_out(&lr, "l1_rho_moon");
    double y[6];
    end_state(&r, y);
    ck_assert(hypot(y[0] - x_moon(), y[1]) < l1_rho);
    ck_assert(pt_out(&r, "min_rho_earth") > D - l1_rho);
    tl_result_free(&r);
    tl_result_free(&lr);
}
END_TEST

/* The flyby passes the Moon within its sphere of influence but above the
 * surface, and the two methods end within 100 km of each other. */
START_TEST(the_flyby_passes_the_moon)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    set_start(v, 1);
    tl_result r;
    pt_run_ok(tb(), v, "accurate", &r);
    double rm = pt_out(&r, "min_rho_moon");
    ck_assert_msg(rm > 5e6 && rm < 6e7, "closest %g m", rm);
    ck_assert(pt_out(&r, "t_min_moon") > 2 * DAY && pt_out(&r, "t_min_moon") < 6 * DAY);
    ck_assert(pt_out(&r, "diff_other") < 1e5);
    ck_assert(pt_out(&r, "jacobi_drift_other") > pt_out(&r, "jacobi_drift"));
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double x, const char *needle)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    pt_set(tb(), v, name, x);
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(tb(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, needle) != NULL, "%s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_inputs_are_refused)
{
    refused("days", -1, "days = -1");
    refused("days", 0, "days = 0");
    refused("days", 400, "days = 400");
    refused("step", 0, "step = 0");
    refused("step", -5, "step = -5");
    /* span/step above 1.5e6 steps */
    double v[TL_MAX_PARAMS];
    pt_defaults(tb(), v);
    pt_set(tb(), v, "days", 365);
    pt_set(tb(), v, "step", 1);
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(tb(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "step = 1 s") != NULL, "%s", r.message);
    tl_result_free(&r);
    /* a custom start inside the Earth */
    double y0[6] = {x_earth() + 1e6, 0, 0, 0, 0, 0};
    pt_defaults(tb(), v);
    custom(v, y0);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(tb(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, "inside the Earth") != NULL, "%s", r.message);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("threebody");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, cvode_keeps_the_jacobi_integral, 0, 3);
    tcase_add_test(tc, rk4_is_fourth_order);
    tcase_add_test(tc, at_l4_it_stays);
    tcase_add_test(tc, near_l4_librates);
    tcase_add_test(tc, the_inertial_frame_agrees);
    tcase_add_test(tc, accelerations_are_minus_grad_u);
    tcase_add_test(tc, collisions_stop_the_flight);
    tcase_add_test(tc, hill_bound_cannot_leave_the_moon);
    tcase_add_test(tc, the_flyby_passes_the_moon);
    tcase_add_test(tc, bad_inputs_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
