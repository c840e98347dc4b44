/* groundtrack (LAB 2, section 2.4) against independent truth:
 * the book's printed example (T = 90 min, i = 60 deg: 22.5 deg per
 * revolution, latitudes within +-60 deg), a numerical two-body
 * integration (a second method that never solves Kepler's equation), and
 * geometric identities. */
#include "check_tap.h"

#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem_test.h"

static const tl_problem *gt(void)
{
    return pt_problem("groundtrack");
}

/* Runs with shown values and the method called method ("accurate",
 * "book"); fails the test on error. */
static void run_gt(const double *shown, const char *method, tl_result *res)
{
    pt_run_ok(gt(), shown, method, res);
}

static double summary(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

static double get(const double *v, const char *name)
{
    return pt_get(gt(), v, name);
}

/* The lab's values (shown units) over 3 periods with the step 0.01 T. */
static void book_values(double *v, double raan, double incl, double argp, double p_km,
                        double e, double nu0, double s0)
{
    pt_defaults(gt(), v);
    pt_set(gt(), v, "raan", raan);
    pt_set(gt(), v, "i", incl);
    pt_set(gt(), v, "argp", argp);
    pt_set(gt(), v, "p", p_km);
    pt_set(gt(), v, "e", e);
    pt_set(gt(), v, "eta0", nu0);
    pt_set(gt(), v, "s0", s0);
    pt_set(gt(), v, "periods", 3);
    pt_set(gt(), v, "step", 0.01);
}

/* The radius of a circular orbit with period T (Kepler's third law). */
static double radius_for_period(double T)
{
    return cbrt(TL_MU_EARTH * (T / TL_TWO_PI) * (T / TL_TWO_PI));
}

/* Longitudes (rad) of the ascending-node crossings along the track,
 * linearly interpolated between samples. Returns how many were found. */
static int node_longitudes(const tl_series *s, double *lon, int max)
{
    int cz = tl_series_col(s, "Z"), cl = tl_series_col(s, "lon"), n = 0;
    for (size_t r = 1; r < s->nrows && n < max; r++) {
        double z0 = tl_series_get(s, r - 1, (size_t)cz), z1 = tl_series_get(s, r, (size_t)cz);
        if (z0 < 0 && z1 >= 0) {
            double l0 = tl_series_get(s, r - 1, (size_t)cl), l1 = tl_series_get(s, r, (size_t)cl);
            double dl = remainder(l1 - l0, TL_TWO_PI);
            lon[n++] = l0 + dl * (-z0 / (z1 - z0));
        }
    }
    return n;
}

START_TEST(book_example_shift_and_latitudes)
{
    /* L1375: T = 90 min, i = 60 deg, e = 0: shift 22.5 deg per revolution,
     * latitudes within [-60, 60] deg (Fig. 2.6a) */
    double v[TL_MAX_PARAMS], T = 90 * 60.0;
    book_values(v, 0, 60, 0, radius_for_period(T) / 1e3, 0, 0, 0);
    pt_set(gt(), v, "step", 0.001);
    tl_result r;
    run_gt(v, "accurate", &r);
    TL_ASSERT_NEAR(summary(&r, "T_s"), T, 1e-6);
    TL_ASSERT_NEAR(summary(&r, "shift_west") * TL_RAD2DEG, 22.5, 0.1);
    TL_ASSERT_NEAR(summary(&r, "lat_max") * TL_RAD2DEG, 60.0, 0.01);
    TL_ASSERT_NEAR(summary(&r, "lat_min") * TL_RAD2DEG, -60.0, 0.01);
    double lon[8];
    int n = node_longitudes(r.series[0], lon, 8);
    ck_assert_int_ge(n, 2);
    for (int k = 1; k < n; k++)
        TL_ASSERT_NEAR(remainder(lon[k] - lon[k - 1], TL_TWO_PI) * TL_RAD2DEG, -22.5, 0.1);
    ck_assert(summary(&r, "hits_earth") == 0.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(book_eastward_example)
{
    /* L1379/L1386: T = 17 h, i = 65 deg, e = 0.5, omega = 270 deg: the
     * track shifts east by omega_e (T_e - T), about 105 deg per revolution */
    double T = 17 * 3600.0, a = radius_for_period(T), e = 0.5;
    double v[TL_MAX_PARAMS];
    book_values(v, 0, 65, 270, a * (1 - e * e) / 1e3, e, 0, 0);
    tl_result r;
    run_gt(v, "accurate", &r);
    TL_ASSERT_NEAR(summary(&r, "shift") * TL_RAD2DEG, 105.0, 1.0);
    tl_result_free(&r);
}
END_TEST

/* The two-body problem (2.1) integrated numerically: a second method. */
static int two_body(double t, const double *y, double *yd, void *u)
{
    (void)t;
    (void)u;
    double r = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), k = -TL_MU_EARTH / (r * r * r);
    for (int i = 0; i < 3; i++) {
        yd[i] = y[i + 3];
        yd[i + 3] = k * y[i];
    }
    return 0;
}

typedef struct compare_ctx {
    const tl_series *s;
    size_t row;
    double s0_angle;
    double max_dlat, max_dlon, max_dr;
} compare_ctx;

/* At each sample: rotate the inertial state into the Earth-fixed frame
 * by the sidereal angle and compare with the problem's track. */
static int compare_sample(double t, const double *y, int ev, void *c_)
{
    (void)ev;
    compare_ctx *c = c_;
    if (c->row >= c->s->nrows)
        return 0;
    double th = c->s0_angle + TL_OMEGA_EARTH * t;
    double x = y[0] * cos(th) + y[1] * sin(th), yy = -y[0] * sin(th) + y[1] * cos(th);
    double lat = atan2(y[2], hypot(x, yy)), lon = atan2(yy, x);
    const tl_series *s = c->s;
    TL_ASSERT_NEAR(tl_series_get(s, c->row, (size_t)tl_series_col(s, "t")), t, 1e-6);
    double dlat = fabs(lat - tl_series_get(s, c->row, (size_t)tl_series_col(s, "lat")));
    double dlon = fabs(remainder(lon - tl_series_get(s, c->row, (size_t)tl_series_col(s, "lon")), TL_TWO_PI));
    double dr = fabs(sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) -
                     tl_series_get(s, c->row, (size_t)tl_series_col(s, "r")));
    if (dlat > c->max_dlat) c->max_dlat = dlat;
    if (cos(lat) > 0.1 && dlon > c->max_dlon) c->max_dlon = dlon;
    if (dr > c->max_dr) c->max_dr = dr;
    c->row++;
    return 0;
}

/* Initial inertial state from the elements by (2.49) and the rotations
 * of section 2.4, written out here independently of the engine. */
static void initial_state(const double *v, double y0[6])
{
    double raan = get(v, "raan") * TL_DEG2RAD, inc = get(v, "i") * TL_DEG2RAD;
    double p = get(v, "p") * 1e3, e = get(v, "e"), eta = get(v, "eta0") * TL_DEG2RAD;
    double u = get(v, "argp") * TL_DEG2RAD + eta, r = p / (1 + e * cos(eta));
    double vr = sqrt(TL_MU_EARTH / p) * e * sin(eta), vt = sqrt(TL_MU_EARTH / p) * (1 + e * cos(eta));
    double P[3] = {cos(raan) * cos(u) - sin(raan) * sin(u) * cos(inc),
                   sin(raan) * cos(u) + cos(raan) * sin(u) * cos(inc), sin(u) * sin(inc)};
    double Q[3] = {-cos(raan) * sin(u) - sin(raan) * cos(u) * cos(inc),
                   -sin(raan) * sin(u) + cos(raan) * cos(u) * cos(inc), cos(u) * sin(inc)};
    for (int i = 0; i < 3; i++) {
        y0[i] = r * P[i];
        y0[i + 3] = vr * P[i] + vt * Q[i];
    }
}

static void against_integration(int variant_row, const char *m, double tol_angle, double tol_r)
{
    static const double rows[][7] = {
        {120, 28, 30, 8000, 0.18, 10, 21}, /* variant 1 */
        {60, 60, 90, 17000, 0.7, 30, 12},  /* variant 3 */
        {90, 55, 120, 25000, 0.05, 70, 18}, /* variant 7 */
        {150, 28, 75, 12000, 0.1, 50, 1.5}, /* variant 20 */
    };
    const double *w = rows[variant_row];
    double v[TL_MAX_PARAMS];
    book_values(v, w[0], w[1], w[2], w[3], w[4], w[5], w[6]);
    tl_result r;
    run_gt(v, m, &r);
    const tl_series *s = r.series[0];
    double y0[6];
    initial_state(v, y0);
    compare_ctx c = {.s = s, .s0_angle = get(v, "s0") * 15.0 * TL_DEG2RAD};
    tl_ode_problem prob = {.n = 6, .t0 = 0, .tmax = tl_series_get(s, s->nrows - 1, 0),
                           .y0 = y0, .rhs = two_body, .sample = compare_sample, .sample_ctx = &c};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    o.out_step = summary(&r, "T_s") * 0.01;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(c.row, s->nrows);
    ck_assert_msg(c.max_dlat < tol_angle && c.max_dlon < tol_angle && c.max_dr < tol_r,
                  "row %d: max |dlat| %.3g, |dlon| %.3g rad, |dr| %.3g m", variant_row,
                  c.max_dlat, c.max_dlon, c.max_dr);
    tl_result_free(&r);
}

START_TEST(accurate_matches_two_body_integration)
{
    against_integration(_i, "accurate", 1e-6, 10.0);
}
END_TEST

START_TEST(book_method_close_to_two_body_integration)
{
    /* the book stops Kepler's iteration at |dE| < 1e-3 */
    against_integration(_i, "book", 1e-2, 1e5);
}
END_TEST

START_TEST(geometry_identities)
{
    double v[TL_MAX_PARAMS];
    book_values(v, 60, 60, 90, 17000, 0.7, 30, 12);
    tl_result r;
    run_gt(v, "accurate", &r);
    const tl_series *s = r.series[0];
    double p = 17000e3, e = 0.7, rp = p / (1 + e), ra = p / (1 - e);
    TL_ASSERT_NEAR(summary(&r, "rp"), rp, 1e-6);
    TL_ASSERT_NEAR(summary(&r, "ra"), ra, 1e-6);
    TL_ASSERT_NEAR(summary(&r, "a"), (rp + ra) / 2, 1e-6);
    TL_ASSERT_NEAR(summary(&r, "hp"), rp - TL_R_EARTH, 1e-6);
    ck_assert_uint_eq(s->nrows, 301);
    for (size_t k = 0; k < s->nrows; k++) {
        double X = tl_series_get(s, k, 4), Y = tl_series_get(s, k, 5), Z = tl_series_get(s, k, 6);
        double rr = tl_series_get(s, k, 3), eta = tl_series_get(s, k, 2), E = tl_series_get(s, k, 1);
        TL_ASSERT_NEAR(sqrt(X * X + Y * Y + Z * Z), rr, 1e-6 * rr);
        TL_ASSERT_NEAR(rr, p / (1 + e * cos(eta)), 1e-6 * rr); /* (2.16) */
        TL_ASSERT_NEAR(rr, (rp + ra) / 2 * (1 - e * cos(E)), 1e-6 * rr);
        ck_assert(fabs(tl_series_get(s, k, 7)) <= 60 * TL_DEG2RAD + 1e-12);
        ck_assert(fabs(tl_series_get(s, k, 8)) <= TL_PI);
        double rev = tl_series_get(s, k, 9);
        ck_assert(rev >= 1 && rev <= 3);
    }
    tl_result_free(&r);
}
END_TEST

START_TEST(book_and_accurate_agree_to_the_book_tolerance)
{
    double v[TL_MAX_PARAMS];
    book_values(v, 30, 52, 180, 21000, 0.6, 20, 4);
    tl_result a, b;
    run_gt(v, "accurate", &a);
    run_gt(v, "book", &b);
    ck_assert_uint_eq(a.series[0]->nrows, b.series[0]->nrows);
    for (size_t k = 0; k < a.series[0]->nrows; k++)
        TL_ASSERT_NEAR(tl_series_get(b.series[0], k, 1), tl_series_get(a.series[0], k, 1), 2e-3);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

START_TEST(low_orbit_hits_the_earth)
{
    double v[TL_MAX_PARAMS];
    book_values(v, 0, 45, 0, 7000, 0.2, 0, 0); /* r_p = 5833 km < R */
    tl_result r;
    run_gt(v, "accurate", &r);
    ck_assert(summary(&r, "hits_earth") == 1.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(invalid_values_are_refused_before_running)
{
    double v[TL_MAX_PARAMS];
    book_values(v, 0, 45, 0, 7000, 1.0, 0, 0);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(gt(), v, NULL, &r), TL_EINVAL);
    ck_assert_str_eq(r.message, "e = 1 is out of range: allowed 0 <= e < 1");
    ck_assert_uint_eq(r.nseries, 0);
    tl_result_free(&r);
}
END_TEST

/* What the progress callback saw. */
typedef struct seen {
    int calls;
    double last;   /* the last fraction */
    int monotone;  /* fractions never went down */
    int stop_at;   /* ask to stop at this call (0: never) */
} seen;

static int watch(void *ctx, double fraction, long iteration, double functional)
{
    seen *w = ctx;
    (void)iteration;
    (void)functional;
    if (fraction < w->last || fraction < 0 || fraction > 1)
        w->monotone = 0;
    w->last = fraction;
    w->calls++;
    return w->stop_at && w->calls >= w->stop_at;
}

START_TEST(progress_is_reported_and_a_run_can_be_cancelled)
{
    /* 100 periods at 0.01 T: 10001 points, a report every 1000 */
    double v[TL_MAX_PARAMS];
    book_values(v, 120, 28, 30, 8000, 0.18, 10, 21);
    pt_set(gt(), v, "periods", 100);
    seen w = {.last = 0, .monotone = 1};
    tl_run_opts o = {.method = 0, .progress = watch, .progress_ctx = &w};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(gt(), v, &o, &r), TL_OK);
    ck_assert_int_eq(w.calls, 11);
    ck_assert(w.monotone);
    TL_ASSERT_NEAR(w.last, 10000.0 / 10001.0, 1e-12);
    ck_assert_uint_eq(tl_result_series(&r, "track")->nrows, 10001);
    tl_result_free(&r);
    /* asked to stop at the third report: cancelled, not a result */
    seen c = {.last = 0, .monotone = 1, .stop_at = 3};
    o.progress_ctx = &c;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(gt(), v, &o, &r), TL_ECANCEL);
    ck_assert_int_eq(c.calls, 3);
    tl_result_free(&r);
}
END_TEST

START_TEST(outputs_and_series_are_declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(gt(), &err) == TL_OK, "%s", err.msg);
    double v[TL_MAX_PARAMS];
    pt_defaults(gt(), v);
    tl_result r;
    run_gt(v, "book", &r);
    /* every declared output is computed by a run that succeeds */
    ck_assert_uint_eq(r.nsummary, gt()->noutputs);
    for (size_t k = 0; k < r.nsummary; k++)
        ck_assert_msg(r.summary[k].set, "%s not computed", r.summary[k].name);
    ck_assert_uint_eq(r.nseries, 1);
    ck_assert_str_eq(r.series[0]->name, gt()->series[0].name);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("groundtrack");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, book_example_shift_and_latitudes);
    tcase_add_test(tc, book_eastward_example);
    tcase_add_loop_test(tc, accurate_matches_two_body_integration, 0, 4);
    tcase_add_loop_test(tc, book_method_close_to_two_body_integration, 0, 4);
    tcase_add_test(tc, geometry_identities);
    tcase_add_test(tc, book_and_accurate_agree_to_the_book_tolerance);
    tcase_add_test(tc, low_orbit_hits_the_earth);
    tcase_add_test(tc, invalid_values_are_refused_before_running);
    tcase_add_test(tc, progress_is_reported_and_a_run_can_be_cancelled);
    tcase_add_test(tc, outputs_and_series_are_declared);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
