/* libration (task 2.26) against independent truth: the acceleration of a
 * body at rest in the rotating frame (the two attractions and the
 * centrifugal one, written here from Newton's law and the barycentre of
 * the task's data, not from the model's U), the book's printed distances
 * (L1961-L1964), the closed forms of the barycentre and of the triangular
 * points, the zero-velocity curves against 2U = C evaluated here, and the
 * two methods against each other. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "problem_test.h"

#define PI 3.14159265358979323846
#define MU_M 4.903e12
#define MU_E 3.986e14
#define D 384400e3
#define OMEGA (2 * PI / (86400 * 27.3217))

static const tl_problem *lib(void)
{
    return pt_problem("libration");
}

static void task(double *v)
{
    pt_task(lib(), "2.26", v);
}

/* The positions of the bodies: the barycentre at the origin. */
static double x_earth(void) { return -D * MU_M / (MU_M + MU_E); }
static double x_moon(void) { return D * MU_E / (MU_M + MU_E); }

/* |a| of a body at rest at (x, y) in the rotating frame: Newton's
 * attractions of both bodies and the centrifugal acceleration w^2 r. */
static double rest_acceleration(double x, double y)
{
    double dxe = x - x_earth(), dxm = x - x_moon();
    double re = hypot(dxe, y), rm = hypot(dxm, y);
    double ax = -MU_E * dxe / (re * re * re) - MU_M * dxm / (rm * rm * rm) + OMEGA * OMEGA * x;
    double ay = -MU_E * y / (re * re * re) - MU_M * y / (rm * rm * rm) + OMEGA * OMEGA * y;
    return hypot(ax, ay);
}

static double out_of(const tl_result *r, int point, const char *what)
{
    char name[32];
    snprintf(name, sizeof name, "l%d_%s", point, what);
    return pt_out(r, name);
}

START_TEST(both_methods_agree_to_a_metre)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result a, b;
    pt_run_ok(lib(), v, "accurate", &a);
    pt_run_ok(lib(), v, "book", &b);
    for (int k = 1; k <= 5; k++) {
        double dx = out_of(&a, k, "x") - out_of(&b, k, "x");
        double dy = out_of(&a, k, "y") - out_of(&b, k, "y");
        ck_assert_msg(hypot(dx, dy) < 1.0, "L%d: the methods differ by %g m", k, hypot(dx, dy));
        if (k <= 3) /* the collinear points: both iterate */
            ck_assert(out_of(&a, k, "iter") >= 1 && out_of(&b, k, "iter") >= 1);
    }
    ck_assert(pt_out(&a, "method_diff") < 1.0);
    ck_assert(pt_out(&a, "relax_converged") == 1);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

/* _i: 0 accurate, 1 book */
START_TEST(the_points_are_at_rest)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result r;
    pt_run_ok(lib(), v, _i ? "book" : "accurate", &r);
    double scale = MU_E / (D * D);
    for (int k = 1; k <= 5; k++) {
        double a = rest_acceleration(out_of(&r, k, "x"), out_of(&r, k, "y"));
        ck_assert_msg(a < 1e-12 * scale, "L%d: residual acceleration %g m/s^2 = %g mu/d^2", k,
                      a, a / scale);
    }
    tl_result_free(&r);
}
END_TEST

/* The book's distances (L1961-L1964), to the precision printed: two
 * significant figures for L1, L2 (58 000, 65 000 km) and L3 (380 000 km);
 * the task's data give 57 943, 64 680 and 382 023 km. The barycentre
 * offset 4 660 km is three figures; the task's data give d mu2/(mu2 + mu3)
 * = 4 671 km, 11 km more (the book's value corresponds to a mass ratio
 * mu2/mu3 = 0.012272 instead of 4.903/398.6 = 0.012300): matched here
 * to the closed form, and to the book within those 11 km. */
START_TEST(the_book_s_distances)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result r;
    pt_run_ok(lib(), v, "book", &r);
    pt_near(out_of(&r, 1, "rho_moon"), 58000e3, 500e3, "|m2L1|");
    pt_near(out_of(&r, 2, "rho_moon"), 65000e3, 500e3, "|m2L2|");
    pt_near(out_of(&r, 3, "rho_earth"), 380000e3, 5000e3, "|m3L3|");
    pt_near(pt_out(&r, "bary_earth"), -x_earth(), 1e-6, "|m3O| closed form");
    pt_near(pt_out(&r, "bary_earth"), 4660e3, 12e3, "|m3O| the book's");
    /* L1 between the bodies, L2 beyond the Moon, L3 beyond the Earth */
    ck_assert(out_of(&r, 1, "x") > x_earth() && out_of(&r, 1, "x") < x_moon());
    ck_assert(out_of(&r, 2, "x") > x_moon());
    ck_assert(out_of(&r, 3, "x") < x_earth());
    ck_assert(out_of(&r, 4, "y") > 0 && out_of(&r, 5, "y") < 0);
    tl_result_free(&r);
}
END_TEST

/* L4, L5: equidistant from both bodies, at (mu2 + mu3)^(1/3)/w^(2/3)
 * (not d: the task's w is 0.3 % off Kepler's third law), and the
 * accurate method (KINSOL from the triangle of side d) finds them. */
START_TEST(triangular_points_are_equidistant)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result r;
    pt_run_ok(lib(), v, "accurate", &r);
    double rho = cbrt((MU_M + MU_E) / (OMEGA * OMEGA));
    for (int k = 4; k <= 5; k++) {
        pt_near(out_of(&r, k, "rho_moon"), out_of(&r, k, "rho_earth"), 1e-3, "equidistant");
        pt_near(out_of(&r, k, "rho_moon"), rho, 1e-3, "the side");
    }
    ck_assert(fabs(rho - D) > 300e3 && fabs(rho - D) < 400e3);
    pt_near(pt_out(&r, "kepler_ratio"), OMEGA * OMEGA * D * D * D / (MU_M + MU_E), 1e-15,
            "w^2 d^3/mu");
    tl_result_free(&r);
}
END_TEST

/* C = 2U at each point (V = 0), U of (2.81) written here; the order of
 * the levels C(L1) < C(L2) < C(L3) < C(L4) = C(L5) (the book's sign). */
START_TEST(jacobi_constants_of_the_points)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result r;
    pt_run_ok(lib(), v, NULL, &r);
    double c[6];
    for (int k = 1; k <= 5; k++) {
        double x = out_of(&r, k, "x"), y = out_of(&r, k, "y");
        double u = -MU_E / hypot(x - x_earth(), y) - MU_M / hypot(x - x_moon(), y) -
                   0.5 * OMEGA * OMEGA * (x * x + y * y);
        c[k] = out_of(&r, k, "c");
        pt_near(c[k], 2 * u, 1e-9 * fabs(2 * u), "C = 2U");
    }
    ck_assert(c[1] < c[2] && c[2] < c[3] && c[3] < c[4]);
    pt_near(c[4], c[5], 1e-9 * fabs(c[4]), "C(L4) = C(L5)");
    tl_result_free(&r);
}
END_TEST

/* Every point of a zero-velocity curve is on 2U = C (to the grid's linear
 * interpolation), the curve of L1 passes through L1, and the polylines are
 * separated by NaN rows (the renderer draws them as gaps). */
START_TEST(zero_velocity_curves)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result r;
    pt_run_ok(lib(), v, NULL, &r);
    static const char *names[3] = {"zvc_l1", "zvc_l2", "zvc_l3"};
    double h = 3.0 * D / 300; /* the grid spacing */
    for (int k = 0; k < 3; k++) {
        const tl_series *s = tl_result_series(&r, names[k]);
        ck_assert_msg(s && s->nrows > 100, "%s", names[k]);
        double c = out_of(&r, k + 1, "c"), lx = out_of(&r, k + 1, "x"), near = INFINITY;
        size_t gaps = 0;
        for (size_t i = 0; i < s->nrows; i++) {
            double x = tl_series_get(s, i, 0), y = tl_series_get(s, i, 1);
            if (isnan(x)) {
                gaps++;
                continue;
            }
            double u = -MU_E / hypot(x - x_earth(), y) - MU_M / hypot(x - x_moon(), y) -
                       0.5 * OMEGA * OMEGA * (x * x + y * y);
            ck_assert_msg(fabs(2 * u - c) < 2e-3 * fabs(c), "%s row %zu: 2U = %g, C = %g",
                          names[k], i, 2 * u, c);
            near = fmin(near, hypot(x - lx, y));
        }
        ck_assert(gaps >= 1 && isnan(tl_series_get(s, s->nrows - 1, 0)));
        /* the saddle of L3 is so flat across the X axis (only the Moon's
         * term varies there) that the grid's interpolation opens the
         * crossing by a few cells; L1 and L2 are within a cell */
        ck_assert_msg(near < (k == 2 ? 10 * h : h), "%s: %g m from its point", names[k], near);
    }
    tl_result_free(&r);
}
END_TEST

/* A relaxation that diverges (alpha = 1.9: the factor 1 - 1.42 alpha of
 * L1 is below -1) is a failed book run with the reason, and an accurate
 * run says it did not converge and gives no comparison. */
START_TEST(a_diverging_relaxation_is_not_a_result)
{
    double v[TL_MAX_PARAMS];
    task(v);
    pt_set(lib(), v, "alpha", 1.9);
    tl_run_opts o = {.method = (tl_method)tl_problem_method_find(lib(), "book")};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(lib(), v, &o, &r), TL_ENOCONV);
    ck_assert_msg(strstr(r.message, "α = 1.9") != NULL, "%s", r.message);
    tl_result_free(&r);
    pt_run_ok(lib(), v, "accurate", &r);
    ck_assert(pt_out(&r, "relax_converged") == 0);
    ck_assert(!tl_result_find(&r, "method_diff")->set);
    tl_result_free(&r);
    /* too few iterations for a slow alpha: not converged either */
    task(v);
    pt_set(lib(), v, "alpha", 0.05);
    pt_set(lib(), v, "max_iter", 20);
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(lib(), v, &o, &r), TL_ENOCONV);
    tl_result_free(&r);
}
END_TEST

/* alpha near 1/(1 - f') (about 0.7) converges fastest; alpha = 0.3 takes
 * more iterations; Newton fewer than both. */
START_TEST(iteration_counts)
{
    double v[TL_MAX_PARAMS];
    task(v);
    tl_result fast, slow, newton;
    pt_run_ok(lib(), v, "book", &fast);
    pt_set(lib(), v, "alpha", 0.3);
    pt_run_ok(lib(), v, "book", &slow);
    pt_run_ok(lib(), v, "accurate", &newton);
    for (int k = 1; k <= 3; k++) {
        ck_assert(out_of(&slow, k, "iter") > out_of(&fast, k, "iter"));
        ck_assert(out_of(&newton, k, "iter") < out_of(&fast, k, "iter"));
    }
    tl_result_free(&fast);
    tl_result_free(&slow);
    tl_result_free(&newton);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("libration");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, both_methods_agree_to_a_metre);
    tcase_add_loop_test(tc, the_points_are_at_rest, 0, 2);
    tcase_add_test(tc, the_book_s_distances);
    tcase_add_test(tc, triangular_points_are_equidistant);
    tcase_add_test(tc, jacobi_constants_of_the_points);
    tcase_add_test(tc, zero_velocity_curves);
    tcase_add_test(tc, a_diverging_relaxation_is_not_a_result);
    tcase_add_test(tc, iteration_counts);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
