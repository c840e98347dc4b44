/* transfer (LAB 3, section 2.5) against independent truth:
 *   - the Hohmann formulas (2.55)-(2.57) for tangential impulses;
 *   - a numerical two-body integration (CVODE) of the state after the
 *     first impulse, built here by hand: it must meet the final orbit
 *     first at A2 at the time t_m, with the speed and angle of step 5;
 *   - the state after the second impulse has the final orbit's elements,
 *     and its speed is the vis-viva speed of the final orbit;
 *   - both readings of ω place A2 on their own final orbit;
 *   - the inventory's derived step-1 table to its printed precision;
 *   - every variant sweeps; bad inputs are refused with the reason; a
 *     point with |F| > 1 is a flagged row and the sweep goes on;
 *   - the figure's x label chosen by the run (xlabel_output). */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem_test.h"
#include "render/render_impl.h"

#define MU TL_MU_EARTH

static const tl_problem *tr(void)
{
    return pt_problem("transfer");
}

/* One study quantity given as a single number (lo = hi: no sweep). */
static void single(double *v, const char *name, double x)
{
    char hi[32];
    snprintf(hi, sizeof hi, "%s_hi", name);
    pt_set(tr(), v, name, x);
    pt_set(tr(), v, hi, x);
}

/* The defaults with no interval: every study quantity a number. */
static void plain(double *v, double p1, double e1, double p2, double e2)
{
    pt_defaults(tr(), v);
    pt_set(tr(), v, "p1", p1);
    pt_set(tr(), v, "e1", e1);
    pt_set(tr(), v, "p2", p2);
    pt_set(tr(), v, "e2", e2);
    single(v, "omega", 0);
    single(v, "eta1", 0);
    single(v, "dv1", 0.1);
    single(v, "chi1", 0);
}

static tl_variants load_variants(void)
{
    tl_variants vs;
    tl_error err;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), tr(), &vs, &err) == TL_OK, "%s",
                  err.msg);
    ck_assert_uint_eq(vs.count, 20);
    return vs;
}

static void variant_values(const tl_variants *vs, size_t n, double *v)
{
    tl_error err;
    ck_assert_msg(tl_app_values(tr(), vs, n, v, &err) == TL_OK, "%s", err.msg);
}

static int col(const tl_series *s, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return c;
}

/* ---- every variant sweeps ---------------------------------------------- */

START_TEST(all_variants_sweep)
{
    tl_variants vs = load_variants();
    size_t found_total = 0, rows_total = 0;
    for (size_t n = 1; n <= vs.count; n++) {
        double v[TL_MAX_PARAMS];
        variant_values(&vs, n, v);
        for (int side = 0; side < 2; side++) {
            pt_set(tr(), v, "omega_side", side);
            tl_result r;
            pt_run_ok(tr(), v, NULL, &r);
            const tl_series *s = tl_result_series(&r, "sweep");
            ck_assert_ptr_nonnull(s);
            ck_assert_uint_eq(s->nrows, 11);
            int cf = col(s, "found"), cd = col(s, "dV_sum"), ct = col(s, "t_m"),
                cF = col(s, "F");
            for (size_t i = 0; i < s->nrows; i++) {
                double f = tl_series_get(s, i, (size_t)cf);
                double dv = tl_series_get(s, i, (size_t)cd), F = tl_series_get(s, i, (size_t)cF);
                if (f == 1.0) {
                    ck_assert_msg(isfinite(dv) && dv >= 0 && tl_series_get(s, i, (size_t)ct) > 0,
                                  "variant %zu row %zu", n, i + 1);
                    ck_assert(fabs(F) <= 1.0 + 1e-10);
                    found_total++;
                } else {
                    ck_assert_msg(f == 0.0 && isnan(dv), "variant %zu row %zu", n, i + 1);
                    ck_assert_msg(!(fabs(F) <= 1.0), "variant %zu row %zu: F = %g", n, i + 1, F);
                }
                rows_total++;
            }
            tl_result_free(&r);
        }
    }
    printf("# transfer: %zu of %zu sweep points meet the final orbit (both ω readings)\n",
           found_total, rows_total);
    ck_assert(found_total > rows_total / 2);
    tl_variants_free(&vs);
}
END_TEST

/* ---- step 1 against the inventory's derived table ---------------------- */

START_TEST(step1_table)
{
    /* variant, r1 km, V1 m/s, θ1 deg, V_кр(r1) m/s (seed inventory, LAB 3) */
    static const double tab[][5] = {
        {1, 6818.2, 8019.2, 0, 7646.0},     {2, 6709.5, 7875.1, 1.373, 7707.7},
        {3, 7142.9, 7654.7, 0, 7470.2},     {4, 6818.2, 8019.2, 0, 7646.0},
        {5, 7500.0, 7290.2, 0, 7290.2},     {6, 7500.0, 7290.2, 0, 7290.2},
        {7, 8000.0, 7058.7, 0, 7058.7},     {8, 7004.7, 7822.7, 3.778, 7543.5},
        {9, 6902.2, 7929.9, 2.635, 7599.3}, {10, 6818.2, 8019.2, 0, 7646.0},
        {11, 7471.7, 7574.3, 3.778, 7304.0}, {12, 6666.7, 8470.4, 0, 7732.4},
        {19, 6818.2, 8019.2, 0, 7646.0},    {20, 8888.9, 6352.8, 0, 6696.5},
    };
    tl_variants vs = load_variants();
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++) {
        double v[TL_MAX_PARAMS];
        variant_values(&vs, (size_t)tab[i][0], v);
        tl_result r;
        pt_run_ok(tr(), v, NULL, &r);
        char what[64];
        snprintf(what, sizeof what, "variant %g r1", tab[i][0]);
        pt_near(pt_out(&r, "r1") / 1e3, tab[i][1], 0.05 + 1e-9, what);
        snprintf(what, sizeof what, "variant %g V1", tab[i][0]);
        pt_near(pt_out(&r, "V1"), tab[i][2], 0.05 + 1e-9, what);
        snprintf(what, sizeof what, "variant %g theta1", tab[i][0]);
        pt_near(pt_out(&r, "theta1") * TL_RAD2DEG, tab[i][3], 0.0005 + 1e-9, what);
        snprintf(what, sizeof what, "variant %g Vc", tab[i][0]);
        pt_near(pt_out(&r, "Vc1"), tab[i][4], 0.05 + 1e-9, what);
        tl_result_free(&r);
    }
    tl_variants_free(&vs);
}
END_TEST

/* ---- tangential impulses: Hohmann ---------------------------------------- */

static double vc(double r)
{
    return sqrt(MU / r);
}

/* (2.57): circles r_н = 7000 km -> r_к = 12000 km. */
START_TEST(hohmann_between_circles)
{
    double rn = 7000e3, rk = 12000e3, v[TL_MAX_PARAMS];
    double dv1 = vc(rn) * (sqrt(2 * rk / (rn + rk)) - 1);
    double dv2 = vc(rk) * (1 - sqrt(2 * rn / (rn + rk)));
    double a = 0.5 * (rn + rk), half = TL_PI * sqrt(a * a * a / MU);
    plain(v, 7000, 0, 12000, 0);
    single(v, "eta1", 0.4); /* anywhere on a circle */
    single(v, "dv1", dv1 / vc(rn));
    tl_result r;
    pt_run_ok(tr(), v, NULL, &r);
    ck_assert(tl_result_find(&r, "found")->value == 1);
    pt_near(pt_out(&r, "dV1"), dv1, 1e-6, "ΔV1 (2.57)");
    pt_near(pt_out(&r, "dV2"), dv2, 1e-5, "ΔV2 (2.57)");
    pt_near(pt_out(&r, "dV_sum"), dv1 + dv2, 1e-5, "ΔV_Σ (2.57)");
    pt_near(pt_out(&r, "dV_sum") / vc(rn),
            sqrt(2 * (rk / rn) / (1 + rk / rn)) - 1 +
                (1 - sqrt(2 / (1 + rk / rn))) / sqrt(rk / rn),
            1e-9, "Δu_Σ (2.59)");
    pt_near(pt_out(&r, "t_m"), half, 1e-3, "t_m: half the transfer period (L1594)");
    pt_near(pt_out(&r, "r2"), rk, 1e-3, "r2 = r_к");
    pt_near(pt_out(&r, "eta2") - pt_out(&r, "eta1p"), TL_PI, 1e-6, "A2 opposite A1");
    tl_result_free(&r);
}
END_TEST

/* (2.55)-(2.56): from a circle r_πн = r_aн = 7000 km at A1 (η1 = 0.7) to
 * the apogee r_aк = 15000 km of an ellipse with r_πк = 9000 km whose
 * apogee is opposite A1, placed by each reading of ω. */
START_TEST(hohmann_coaxial_ellipses)
{
    int side = _i;
    double rpn = 7000e3, ran = 7000e3, rpk = 9000e3, rak = 15000e3, eta1 = 0.7;
    double dv1 = vc(rpn) * (sqrt(2 * rak / (rpn + rak)) - sqrt(2 * ran / (rpn + ran)));
    double dv2 = vc(rak) * (sqrt(2 * rpk / (rak + rpk)) - sqrt(2 * rpn / (rak + rpn)));
    double e2 = (rak - rpk) / (rak + rpk), p2 = 2 * rak * rpk / (rak + rpk), v[TL_MAX_PARAMS];
    plain(v, 7000, 0, p2 / 1e3, e2);
    /* the final perigee at polar angle η1 (apogee opposite A1): book -ω, along +ω */
    single(v, "omega", side ? eta1 : -eta1);
    single(v, "eta1", eta1);
    single(v, "dv1", dv1 / vc(rpn));
    pt_set(tr(), v, "omega_side", side);
    tl_result r;
    pt_run_ok(tr(), v, NULL, &r);
    ck_assert_msg(tl_result_find(&r, "found")->value == 1, "%s",
                  tl_result_find(&r, "status")->text);
    pt_near(pt_out(&r, "dV1"), dv1, 1e-6, "ΔV1 (2.55)");
    pt_near(pt_out(&r, "dV2"), dv2, 1e-4, "ΔV2 (2.56)");
    pt_near(pt_out(&r, "r2"), rak, 1e-2, "A2 at the final apogee");
    pt_near(fabs(pt_out(&r, "eta2p")), TL_PI, 1e-6, "η2' = π");
    double a = 0.5 * (rpn + rak);
    pt_near(pt_out(&r, "t_m"), TL_PI * sqrt(a * a * a / MU), 1e-3, "t_m = T/2");
    tl_result_free(&r);
}
END_TEST

/* ---- a numerical two-body integration ------------------------------------ */

static int kepler_rhs(double t, const double *y, double *f, void *u)
{
    (void)t;
    (void)u;
    double r = hypot(y[0], y[1]), k = -MU / (r * r * r);
    f[0] = y[2];
    f[1] = y[3];
    f[2] = k * y[0];
    f[3] = k * y[1];
    return 0;
}

typedef struct final_orbit {
    double p, e, w; /* focal parameter, eccentricity, perigee polar angle */
} final_orbit;

/* r - r_final(u): zero on the final orbit. */
static double on_final(double t, const double *y, void *u)
{
    (void)t;
    const final_orbit *o = u;
    double ang = atan2(y[1], y[0]);
    return hypot(y[0], y[1]) - o->p / (1 + o->e * cos(ang - o->w));
}

static int no_sample(double t, const double *y, int ev, void *ctx)
{
    (void)t, (void)y, (void)ev, (void)ctx;
    return 0;
}

/* The state after the first impulse, by hand: position at polar angle η1
 * on the initial orbit, velocity from (2.49), the impulse Δv̄1 V_кр(r1)
 * turned by χ1 from V1 towards the outward radial. */
static void state_after_impulse1(double p1, double e1, double eta1, double dv1, double chi1,
                                 double y[4])
{
    double r = p1 / (1 + e1 * cos(eta1));
    double vr = sqrt(MU / p1) * e1 * sin(eta1), vt = sqrt(MU / p1) * (1 + e1 * cos(eta1));
    double ur[2] = {cos(eta1), sin(eta1)}, ut[2] = {-sin(eta1), cos(eta1)};
    double v = hypot(vr, vt), dv = dv1 * sqrt(MU / r);
    /* unit vectors along V1 and 90 deg from it towards the outward radial */
    double along[2] = {(vr * ur[0] + vt * ut[0]) / v, (vr * ur[1] + vt * ut[1]) / v};
    double up[2] = {(vt * ur[0] - vr * ut[0]) / v, (vt * ur[1] - vr * ut[1]) / v};
    y[0] = r * ur[0];
    y[1] = r * ur[1];
    y[2] = vr * ur[0] + vt * ut[0] + dv * (cos(chi1) * along[0] + sin(chi1) * up[0]);
    y[3] = vr * ur[1] + vt * ut[1] + dv * (cos(chi1) * along[1] + sin(chi1) * up[1]);
}

/* p, e and the perigee polar angle of a planar state. */
static void elements_of(const double y[4], double *p, double *e, double *w)
{
    double r = hypot(y[0], y[1]), h = y[0] * y[3] - y[1] * y[2], v2 = y[2] * y[2] + y[3] * y[3];
    double rv = y[0] * y[2] + y[1] * y[3];
    double ex = ((v2 - MU / r) * y[0] - rv * y[2]) / MU;
    double ey = ((v2 - MU / r) * y[1] - rv * y[3]) / MU;
    *p = h * h / MU;
    *e = hypot(ex, ey);
    *w = atan2(ey, ex);
}

static double wrap(double x)
{
    return atan2(sin(x), cos(x));
}

static const struct {
    int variant, point, side;
} propagated[] = {
    {1, 6, 0},  {1, 11, 1}, {8, 5, 0},  {8, 5, 1},  {9, 6, 0},  {12, 2, 0}, {12, 10, 1},
    {17, 11, 1}, {19, 3, 0}, {20, 3, 1}, {15, 1, 0}, {5, 11, 1},
};

START_TEST(integration_meets_a2_at_t_m)
{
    tl_variants vs = load_variants();
    double v[TL_MAX_PARAMS];
    variant_values(&vs, (size_t)propagated[_i].variant, v);
    tl_variants_free(&vs);
    pt_set(tr(), v, "sketch", propagated[_i].point);
    pt_set(tr(), v, "omega_side", propagated[_i].side);
    tl_result r;
    pt_run_ok(tr(), v, NULL, &r);
    ck_assert_msg(tl_result_find(&r, "found")->value == 1, "variant %d point %d: %s",
                  propagated[_i].variant, propagated[_i].point,
                  tl_result_find(&r, "status")->text);
    double omega = pt_out(&r, "omega"), eta1 = pt_out(&r, "eta1");
    double p1 = pt_get(tr(), v, "p1") * 1e3, e1 = pt_get(tr(), v, "e1");
    final_orbit fo = {pt_get(tr(), v, "p2") * 1e3, pt_get(tr(), v, "e2"),
                      propagated[_i].side ? omega : -omega};
    double y0[4];
    state_after_impulse1(p1, e1, eta1, pt_out(&r, "dv1"), pt_out(&r, "chi1"), y0);
    /* one period of the transfer orbit, from the state itself */
    double r0 = hypot(y0[0], y0[1]), a = 1 / (2 / r0 - (y0[2] * y0[2] + y0[3] * y0[3]) / MU);
    ck_assert(a > 0);
    tl_event ev = {"meets the final orbit", on_final, 0, 1};
    tl_ode_problem prob = {.n = 4, .t0 = 0, .tmax = 1.01 * TL_TWO_PI * sqrt(a * a * a / MU),
                           .y0 = y0, .rhs = kepler_rhs, .user = &fo, .events = &ev,
                           .nevents = 1, .sample = no_sample};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(rep.stop_event, 0);
    const double *y = rep.y_end;
    pt_near(rep.t_end, pt_out(&r, "t_m"), 1e-3, "t_m = the propagated time to the first crossing");
    pt_near(y[0], pt_out(&r, "a2_x"), 1.0, "A2 x");
    pt_near(y[1], pt_out(&r, "a2_y"), 1.0, "A2 y");
    pt_near(hypot(y[0], y[1]), pt_out(&r, "r2"), 1.0, "r2");
    double vv = hypot(y[2], y[3]);
    pt_near(vv, pt_out(&r, "V2"), 1e-3, "V2 before the second impulse");
    double radial = (y[0] * y[2] + y[1] * y[3]) / hypot(y[0], y[1]);
    pt_near(asin(radial / vv), pt_out(&r, "theta2"), 1e-8, "θ2");
    /* the second impulse: V2' along θ2' at A2 must fly the final orbit */
    double u = atan2(y[1], y[0]), th = pt_out(&r, "theta2p"), V2p = pt_out(&r, "V2p");
    double y2[4] = {y[0], y[1],
                    V2p * (sin(th) * cos(u) - cos(th) * sin(u)),
                    V2p * (sin(th) * sin(u) + cos(th) * cos(u))};
    double p, e, w;
    elements_of(y2, &p, &e, &w);
    pt_near(p / fo.p, 1, 1e-9, "after impulse 2: p = p2");
    pt_near(e, fo.e, 1e-9, "after impulse 2: e = e2");
    if (fo.e > 0)
        pt_near(wrap(w - fo.w), 0, 1e-7, "after impulse 2: the final perigee");
    double a2 = fo.p / (1 - fo.e * fo.e), rr = hypot(y[0], y[1]);
    pt_near(V2p, sqrt(MU * (2 / rr - 1 / a2)), 1e-6, "V2' = vis-viva speed of the final orbit");
    pt_near(hypot(y2[2] - y[2], y2[3] - y[3]), pt_out(&r, "dV2"), 1e-3, "|ΔV2|");
    /* its direction from V2, counted as χ1 (towards the outward radial) */
    double dvx = y2[2] - y[2], dvy = y2[3] - y[3];
    /* V x ΔV > 0 turns counterclockwise, i.e. inwards for prograde motion */
    double ang = atan2(-(y[2] * dvy - y[3] * dvx), y[2] * dvx + y[3] * dvy);
    pt_near(wrap(ang - pt_out(&r, "chi2")), 0, 1e-6, "χ2");
    tl_result_free(&r);
}
END_TEST

/* ---- geometry of both readings; vis-viva on every row ------------------- */

START_TEST(a2_on_the_final_orbit_of_its_reading)
{
    tl_variants vs = load_variants();
    size_t checked = 0;
    for (size_t n = 1; n <= vs.count; n++)
        for (int side = 0; side < 2; side++)
            for (int pt = 1; pt <= 11; pt += 5) {
                double v[TL_MAX_PARAMS];
                variant_values(&vs, n, v);
                pt_set(tr(), v, "omega_side", side);
                pt_set(tr(), v, "sketch", pt);
                tl_result r;
                pt_run_ok(tr(), v, NULL, &r);
                if (tl_result_find(&r, "found")->value == 1) {
                    double om = pt_out(&r, "omega"), w = side ? om : -om;
                    double p2 = pt_get(tr(), v, "p2") * 1e3, e2 = pt_get(tr(), v, "e2");
                    double x = pt_out(&r, "a2_x"), y = pt_out(&r, "a2_y");
                    double want = p2 / (1 + e2 * cos(atan2(y, x) - w));
                    pt_near(hypot(x, y), want, 1e-6 * want, "A2 on the final orbit");
                    /* ... and on the transfer orbit, by (2.16) */
                    double pt_ = pt_out(&r, "p_t"), et = pt_out(&r, "e_t");
                    double wt = pt_out(&r, "omega_transfer");
                    pt_near(hypot(x, y), pt_ / (1 + et * cos(atan2(y, x) - wt)), 1e-6 * want,
                            "A2 on the transfer orbit");
                    checked++;
                }
                const tl_series *s = tl_result_series(&r, "sweep");
                int cf = col(s, "found"), cr = col(s, "r2"), cv = col(s, "V2p");
                double p2 = pt_get(tr(), v, "p2") * 1e3, e2 = pt_get(tr(), v, "e2");
                double a2 = p2 / (1 - e2 * e2);
                for (size_t i = 0; i < s->nrows; i++)
                    if (tl_series_get(s, i, (size_t)cf) == 1) {
                        double r2 = tl_series_get(s, i, (size_t)cr);
                        pt_near(tl_series_get(s, i, (size_t)cv), sqrt(MU * (2 / r2 - 1 / a2)),
                                1e-6, "V2' vis-viva");
                    }
                tl_result_free(&r);
            }
    ck_assert(checked > 60);
    tl_variants_free(&vs);
}
END_TEST

/* The two readings differ: for ω != 0 the final perigee is mirrored. */
START_TEST(readings_mirror_the_final_orbit)
{
    double v[TL_MAX_PARAMS];
    plain(v, 7500, 0.1, 12500, 0.3);
    single(v, "omega", 0.6);
    single(v, "dv1", 0.2);
    tl_result r0, r1;
    pt_run_ok(tr(), v, NULL, &r0);
    pt_set(tr(), v, "omega_side", 1);
    pt_run_ok(tr(), v, NULL, &r1);
    pt_near(pt_out(&r0, "omega_final"), -0.6, 1e-15, "book: the final perigee at -ω");
    pt_near(pt_out(&r1, "omega_final"), 0.6, 1e-15, "along: at +ω");
    /* α = ω - Δη and α = -ω - Δη */
    double deta = pt_out(&r0, "deta");
    pt_near(pt_out(&r0, "alpha"), wrap(0.6 - deta), 1e-12, "book α");
    pt_near(pt_out(&r1, "alpha"), wrap(-0.6 - deta), 1e-12, "along α");
    tl_result_free(&r0);
    tl_result_free(&r1);
}
END_TEST

/* ---- no intersection ----------------------------------------------------- */

/* From a 7000 km circle to a 20000 km one: Δv̄1 below the Hohmann value
 * sqrt(2 r̄/(1 + r̄)) - 1 = 0.2172 leaves the apogee below 20000 km. */
START_TEST(no_intersection_is_a_flagged_row)
{
    double v[TL_MAX_PARAMS];
    plain(v, 7000, 0, 20000, 0);
    pt_set(tr(), v, "dv1", 0.05);
    pt_set(tr(), v, "dv1_hi", 0.4);
    tl_result r;
    pt_run_ok(tr(), v, NULL, &r);
    ck_assert(tl_result_find(&r, "found")->value == 0);
    ck_assert(strstr(tl_result_find(&r, "status")->text, "no intersection") != NULL);
    ck_assert(fabs(pt_out(&r, "F")) > 1);
    ck_assert(!tl_result_find(&r, "dV_sum")->set);
    ck_assert(!tl_result_find(&r, "a2_x")->set || isnan(tl_result_find(&r, "a2_x")->value));
    const tl_series *s = tl_result_series(&r, "sweep");
    int cf = col(s, "found"), cd = col(s, "dv1");
    double hohmann = sqrt(2 * 20.0 / 27.0) - 1;
    for (size_t i = 0; i < s->nrows; i++) {
        double dv = tl_series_get(s, i, (size_t)cd);
        ck_assert_msg(tl_series_get(s, i, (size_t)cf) == (dv >= hohmann ? 1 : 0),
                      "row %zu: Δv̄1 = %g", i + 1, dv);
    }
    ck_assert_uint_eq(s->nrows, 11);
    tl_result_free(&r);
}
END_TEST

/* No point of the sweep meets the final orbit: the run says so. */
START_TEST(no_point_meets_the_final_orbit)
{
    double v[TL_MAX_PARAMS];
    plain(v, 7000, 0, 50000, 0);
    pt_set(tr(), v, "dv1_hi", 0.2);
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(tr(), v, &o, &r), TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "none of the 11 points meets the final orbit") != NULL, "%s",
                  r.message);
    tl_result_free(&r);
}
END_TEST

/* ---- bad inputs ----------------------------------------------------------- */

static void refused(const double *v, const char *want1, const char *want2)
{
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(tr(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, want1) != NULL, "%s", r.message);
    if (want2)
        ck_assert_msg(strstr(r.message, want2) != NULL, "%s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_inputs_are_refused)
{
    double v[TL_MAX_PARAMS];
    plain(v, 7500, 0.1, 9000, 0.2);
    pt_set(tr(), v, "e1", 1.0);
    refused(v, "e1 = 1", "0 <= e1 < 1");
    plain(v, 7500, 0.1, 9000, 1.3);
    refused(v, "e2 = 1.3", "ellip");
    plain(v, -7500, 0.1, 9000, 0.2);
    refused(v, "p1 = -7500", NULL);
    plain(v, 7500, 0.1, 0, 0.2);
    refused(v, "p2 = 0", NULL);
    plain(v, 7500, 0.1, 9000, 0.2);
    pt_set(tr(), v, "chi1", 1.0);
    pt_set(tr(), v, "chi1_hi", 0.5);
    refused(v, "chi1", "lower end");
    plain(v, 7500, 0.1, 9000, 0.2);
    pt_set(tr(), v, "omega_hi", 0.5);
    pt_set(tr(), v, "chi1_hi", 1.0);
    refused(v, "omega = 0..0.5 and chi1 = 0..1", "sweeps one");
    plain(v, 7500, 0.1, 9000, 0.2);
    pt_set(tr(), v, "chi1_hi", 1.0);
    pt_set(tr(), v, "sketch", 12);
    refused(v, "sketch = 12", "sketch <= points = 11");
    pt_set(tr(), v, "sketch", 1);
    pt_set(tr(), v, "points", 1);
    refused(v, "points = 1", NULL);
}
END_TEST

/* ---- the figure's x label: xlabel_output ---------------------------------- */

static const char *fake_ru(const char *s)
{
    return strcmp(s, "direction of the first impulse χ1, deg") == 0 ? "направление χ1, град"
                                                                      : NULL;
}

START_TEST(figure_x_label_names_the_swept_parameter)
{
    tl_variants vs = load_variants();
    double v[TL_MAX_PARAMS];
    static const char *want[] = {
        [1] = "direction of the first impulse χ1, deg",
        [2] = "first impulse Δv̄1 = ΔV1/V_c(r1)",
        [12] = "angle between the perigee lines ω, deg",
        [13] = "true anomaly of the first impulse point η1, deg",
    };
    const tl_figure_def *fig = &tr()->figures[0];
    ck_assert_str_eq(fig->xlabel_output, "swept_label");
    for (size_t n = 1; n <= 13; n++) {
        if (!want[n])
            continue;
        variant_values(&vs, n, v);
        tl_result r;
        pt_run_ok(tr(), v, NULL, &r);
        tl_render_opts o;
        tl_render_opts_default(&o);
        rd_fig f;
        tl_error err = {0};
        ck_assert_msg(rd_resolve(fig, &r, &o, &f, &err) == TL_OK, "%s", err.msg);
        ck_assert_str_eq(f.xlabel, want[n]);
        rd_fig_free(&f);
        /* the swept column is in deg for the angles: the ends of χ1 0..π/3 */
        if (n == 1) {
            const tl_series *s = tl_result_series(&r, "sweep");
            int c = col(s, "swept");
            pt_near(tl_series_get(s, 0, (size_t)c), 0, 1e-12, "first x");
            pt_near(tl_series_get(s, s->nrows - 1, (size_t)c), 60, 1e-6, "last x, deg");
            o.translate = fake_ru;
            ck_assert(rd_resolve(fig, &r, &o, &f, &err) == TL_OK);
            ck_assert_str_eq(f.xlabel, "направление χ1, град");
            rd_fig_free(&f);
            /* a run that did not set the text: the static xlabel, here
             * none, so the x column's label */
            for (size_t k = 0; k < r.nsummary; k++)
                if (strcmp(r.summary[k].name, "swept_label") == 0)
                    r.summary[k].set = 0;
            o.translate = NULL;
            ck_assert(rd_resolve(fig, &r, &o, &f, &err) == TL_OK);
            ck_assert_ptr_null(fig->xlabel);
            ck_assert_str_eq(f.xlabel, "swept parameter (angles in deg)");
            rd_fig_free(&f);
        }
        tl_result_free(&r);
    }
    tl_variants_free(&vs);
    /* validate: the x label must name a declared text output */
    tl_problem bad = *tr();
    tl_figure_def figs[2] = {tr()->figures[0], tr()->figures[1]};
    bad.figures = figs;
    tl_error err = {0};
    ck_assert_int_eq(tl_problem_validate(&bad, &err), TL_OK);
    figs[0].xlabel_output = "F";
    ck_assert_int_eq(tl_problem_validate(&bad, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "not a text") != NULL, "%s", err.msg);
    figs[0].xlabel_output = "nothing";
    ck_assert_int_eq(tl_problem_validate(&bad, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "not declared") != NULL, "%s", err.msg);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("transfer");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, all_variants_sweep);
    tcase_add_test(tc, step1_table);
    tcase_add_test(tc, hohmann_between_circles);
    tcase_add_loop_test(tc, hohmann_coaxial_ellipses, 0, 2);
    tcase_add_loop_test(tc, integration_meets_a2_at_t_m, 0,
                        (int)(sizeof propagated / sizeof propagated[0]));
    tcase_add_test(tc, a2_on_the_final_orbit_of_its_reading);
    tcase_add_test(tc, readings_mirror_the_final_orbit);
    tcase_add_test(tc, no_intersection_is_a_flagged_row);
    tcase_add_test(tc, no_point_meets_the_final_orbit);
    tcase_add_test(tc, bad_inputs_are_refused);
    tcase_add_test(tc, figure_x_label_names_the_swept_parameter);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
