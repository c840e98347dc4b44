/* planechange (section 2.6, tasks 2.21-2.25) against independent truth:
 * the impulses as differences of 3-D velocity vectors built here (the
 * orbit planes turned about the line of nodes), the best split as the
 * minimum of that vector cost found by a brute-force scan, the
 * three-impulse transfer by vis-viva sums, the plane angle from the
 * normals n1·n2 of (2.50) built by rotations, the time by Kepler's third
 * law, and bad inputs refused with the reason. */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define MU 3.986e14
#define KM 1e3
#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const tl_problem *pc(void)
{
    return pt_problem("planechange");
}

static double visviva(double r, double a)
{
    return sqrt(MU * (2.0 / r - 1.0 / a));
}

static double norm3(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1])
                + (a[2] - b[2]) * (a[2] - b[2]));
}

/* The two impulses of the transfer rn -> rk with di1 at the first, as
 * velocity vectors: the line of nodes is x; the initial orbit the xy
 * plane, the transfer plane turned by di1 and the final by di about x. */
static double vector_cost(double rn, double rk, double di, double di1, double *d1, double *d2)
{
    double a = 0.5 * (rn + rk), vc_n = visviva(rn, rn), vc_k = visviva(rk, rk);
    double vp = visviva(rn, a), va = visviva(rk, a);
    double b1[3] = {0, vc_n, 0}, a1[3] = {0, vp * cos(di1), vp * sin(di1)};
    double b2[3] = {0, -va * cos(di1), -va * sin(di1)};
    double a2[3] = {0, -vc_k * cos(di), -vc_k * sin(di)};
    double x1 = norm3(a1, b1), x2 = norm3(a2, b2);
    if (d1)
        *d1 = x1;
    if (d2)
        *d2 = x2;
    return x1 + x2;
}

/* The least vector cost over di1 in [0, di]: a scan and two zooms. */
static double scan_best(double rn, double rk, double di)
{
    double lo = 0, hi = di, best = 0;
    for (int pass = 0; pass < 3; pass++) {
        double fbest = INFINITY, step = (hi - lo) / 20000;
        for (int k = 0; k <= 20000; k++) {
            double x = lo + step * k, f = vector_cost(rn, rk, di, x, NULL, NULL);
            if (f < fbest) {
                fbest = f;
                best = x;
            }
        }
        lo = fmax(0, best - 2 * step);
        hi = fmin(di, best + 2 * step);
    }
    return best;
}

START_TEST(task_2_21_against_vectors)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_task(pc(), "2.21", v);
    /* the reading: a height of 600 km */
    TL_ASSERT_NEAR(pt_get(pc(), v, "r_n"), 6971, 0);
    pt_run_ok(pc(), v, NULL, &r);
    double rn = 6971 * KM, rk = 42164 * KM, di = 51.7 * DEG, d1, d2;
    double want = vector_cost(rn, rk, di, 0, &d1, &d2);
    pt_near(pt_out(&r, "dv1"), d1, 1e-8, "ΔV1, all the change at the 2nd impulse");
    pt_near(pt_out(&r, "dv2"), d2, 1e-8, "ΔV2");
    pt_near(pt_out(&r, "dv"), want, 1e-8, "ΔV_Σ");
    pt_near(pt_out(&r, "dv_all_second"), want, 1e-8, "ΔV_Σ, Δi1 = 0");
    pt_near(pt_out(&r, "du"), want / visviva(rn, rn), 1e-13, "(2.64)");
    pt_near(pt_out(&r, "dv_all_first"), vector_cost(rn, rk, di, di, NULL, NULL), 1e-8,
            "ΔV_Σ, Δi1 = Δi");
    /* the plane change costs: the coplanar Hohmann is cheaper */
    ck_assert(pt_out(&r, "dv_coplanar") < want);
    pt_near(pt_out(&r, "dv_coplanar"), vector_cost(rn, rk, 0, 0, NULL, NULL), 1e-8,
            "no plane change");
    double a = 0.5 * (rn + rk);
    pt_near(pt_out(&r, "t_transfer"), PI * sqrt(a * a * a / MU), 1e-6, "half the period");
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_25_best_split_by_scan)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    const double cases[][3] = {{6971, 42164, 51.7}, {6571, 7000, 10}, {7000, 26000, 90},
                               {42164, 6971, 51.7}, {6671, 13342, 150}};
    for (size_t i = 0; i < 5; i++) {
        pt_task(pc(), "2.25", v);
        pt_set(pc(), v, "r_n", cases[i][0]);
        pt_set(pc(), v, "r_k", cases[i][1]);
        pt_set(pc(), v, "di", cases[i][2]);
        pt_set(pc(), v, "r_a", 200000);
        pt_run_ok(pc(), v, NULL, &r);
        double rn = cases[i][0] * KM, rk = cases[i][1] * KM, di = cases[i][2] * DEG;
        double want = scan_best(rn, rk, di), got = pt_out(&r, "di1_opt");
        ck_assert_msg(fabs(got - want) <= 1e-4 * DEG, "case %zu: Δi1 %.8f, scan %.8f deg", i,
                      got / DEG, want / DEG);
        pt_near(pt_out(&r, "dv_opt"), vector_cost(rn, rk, di, want, NULL, NULL), 1e-6,
                "ΔV_Σ at the best split");
        ck_assert(pt_out(&r, "dv_opt") <= pt_out(&r, "dv_all_second") + 1e-9);
        ck_assert(pt_out(&r, "dv_opt") <= pt_out(&r, "dv_all_first") + 1e-9);
        ck_assert(pt_out(&r, "opt_interior") == 1);
        /* the time does not depend on the split (L1799) */
        double t = pt_out(&r, "t_transfer");
        tl_result_free(&r);
        pt_set(pc(), v, "di1", cases[i][2] / 3);
        pt_run_ok(pc(), v, NULL, &r);
        pt_near(pt_out(&r, "t_transfer"), t, 0, "time independent of Δi1");
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(task_2_24_given_split)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_task(pc(), "2.24", v);
    TL_ASSERT_NEAR(pt_get(pc(), v, "di1"), 5, 0);
    pt_set(pc(), v, "di1_points", 181);
    pt_run_ok(pc(), v, NULL, &r);
    double d1, d2;
    double want = vector_cost(6971 * KM, 42164 * KM, 51.7 * DEG, 5 * DEG, &d1, &d2);
    pt_near(pt_out(&r, "dv"), want, 1e-8, "ΔV_Σ at Δi1 = 5°");
    pt_near(pt_out(&r, "dv1"), d1, 1e-8, "ΔV1 at Δi1 = 5°");
    /* the series: its ends are the two "all at one impulse" costs */
    const tl_series *s = tl_result_series(&r, "split");
    ck_assert(s && s->nrows == 181);
    int cx = tl_series_col(s, "di1"), cu = tl_series_col(s, "du");
    TL_ASSERT_NEAR(tl_series_get(s, 0, (size_t)cu), pt_out(&r, "du_all_second"), 1e-15);
    TL_ASSERT_NEAR(tl_series_get(s, 180, (size_t)cu), pt_out(&r, "du_all_first"), 1e-15);
    TL_ASSERT_NEAR(tl_series_get(s, 180, (size_t)cx), 51.7 * DEG, 1e-15);
    for (size_t k = 0; k < s->nrows; k += 9) {
        double x = tl_series_get(s, k, (size_t)cx);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)cu) * visviva(6971 * KM, 6971 * KM),
                       vector_cost(6971 * KM, 42164 * KM, 51.7 * DEG, x, NULL, NULL), 1e-8);
    }
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_22_three_impulses)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_task(pc(), "2.22", v);
    pt_run_ok(pc(), v, NULL, &r);
    double rn = 6971 * KM, rk = 42164 * KM, ra = 150000 * KM, di = 51.7 * DEG;
    double a1 = 0.5 * (rn + ra), a2 = 0.5 * (rk + ra);
    /* at the apocentre the velocity turns by Δi: the vectors' difference */
    double va1 = visviva(ra, a1), va2 = visviva(ra, a2);
    double b[3] = {0, va1, 0}, a[3] = {0, va2 * cos(di), va2 * sin(di)};
    double w1 = visviva(rn, a1) - visviva(rn, rn), w2 = norm3(a, b);
    double w3 = visviva(rk, a2) - visviva(rk, rk);
    pt_near(pt_out(&r, "dv3_1"), w1, 1e-8, "ΔV1 at r_н");
    pt_near(pt_out(&r, "dv3_2"), w2, 1e-8, "ΔV2 at r_a");
    pt_near(pt_out(&r, "dv3_3"), w3, 1e-8, "ΔV3 at r_к");
    pt_near(pt_out(&r, "dv3"), w1 + w2 + w3, 1e-8, "ΔV_Σ, three impulses");
    pt_near(pt_out(&r, "t3"), PI * (sqrt(a1 * a1 * a1 / MU) + sqrt(a2 * a2 * a2 / MU)), 1e-6,
            "three-impulse time");
    /* the comparison with the best two-impulse transfer */
    double best = vector_cost(rn, rk, di, scan_best(rn, rk, di), NULL, NULL);
    pt_near(pt_out(&r, "dv3_saving"), best - (w1 + w2 + w3), 1e-6, "the saving");
    ck_assert(pt_out(&r, "three_cheaper") == (w1 + w2 + w3 < best));
    tl_result_free(&r);
}
END_TEST

/* The normal of the plane (Ω, i): e_z turned by i about x, then by Ω about z. */
static void normal_of(double raan, double i, double n[3])
{
    double m[3] = {0, -sin(i), cos(i)};
    n[0] = cos(raan) * m[0] - sin(raan) * m[1];
    n[1] = sin(raan) * m[0] + cos(raan) * m[1];
    n[2] = m[2];
}

START_TEST(task_2_23_plane_angle)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    pt_task(pc(), "2.23", v);
    pt_run_ok(pc(), v, NULL, &r);
    double n1[3], n2[3];
    normal_of(30 * DEG, 51.7 * DEG, n1);
    normal_of(120 * DEG, 63.4 * DEG, n2);
    double want = acos(n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]);
    pt_near(pt_out(&r, "plane_angle"), want, 1e-14, "angle between the planes");
    /* the manoeuvre takes this angle as Δi */
    pt_near(pt_out(&r, "di"), want, 1e-14, "Δi from the planes");
    pt_near(pt_out(&r, "dv"), vector_cost(6971 * KM, 42164 * KM, want, 0, NULL, NULL), 1e-8,
            "ΔV_Σ with that Δi");
    tl_result_free(&r);
    /* given Δi: the planes still give their angle, the manoeuvre ignores it */
    pt_set(pc(), v, "di_from", 0);
    pt_set(pc(), v, "di", 20);
    pt_run_ok(pc(), v, NULL, &r);
    pt_near(pt_out(&r, "di"), 20 * DEG, 1e-15, "given Δi");
    pt_near(pt_out(&r, "plane_angle"), want, 1e-14, "angle between the planes");
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *v, const char *what, const char *why)
{
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(pc(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, what) != NULL, "wanted '%s' in: %s", what, r.message);
    ck_assert_msg(strstr(r.message, why) != NULL, "wanted '%s' in: %s", why, r.message);
    tl_result_free(&r);
}

START_TEST(bad_inputs_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(pc(), v);
    pt_set(pc(), v, "di", 181);
    expect_refused(v, "di = 181 is out of range", "at most 180");
    pt_defaults(pc(), v);
    pt_set(pc(), v, "r_n", -7000);
    expect_refused(v, "r_n = -7000 is out of range", "Earth's surface");
    pt_defaults(pc(), v);
    pt_set(pc(), v, "r_k", -42164);
    expect_refused(v, "r_k = -42164 is out of range", "Earth's surface");
    pt_defaults(pc(), v);
    pt_set(pc(), v, "di1", 60);
    expect_refused(v, "di1 = 60°", "Δi = 51.7°");
    pt_defaults(pc(), v);
    pt_set(pc(), v, "r_a", 30000);
    expect_refused(v, "r_a = 30000 km", "42164 km");
    /* the split within the change: all at the first impulse is allowed */
    pt_set(pc(), v, "r_a", 150000);
    pt_set(pc(), v, "di1", 51.7);
    tl_result r;
    pt_run_ok(pc(), v, NULL, &r);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("planechange");
    TCase *tc = tcase_create("planechange");
    tcase_add_test(tc, task_2_21_against_vectors);
    tcase_add_test(tc, task_2_25_best_split_by_scan);
    tcase_add_test(tc, task_2_24_given_split);
    tcase_add_test(tc, task_2_22_three_impulses);
    tcase_add_test(tc, task_2_23_plane_angle);
    tcase_add_test(tc, bad_inputs_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
