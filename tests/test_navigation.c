/* navigation (LAB 4, section 3.6) against independent truth: the 20
 * variants' ranges (whole km, so the solution must meet each within the
 * rounding, 0.5 km), the construction's spacecraft positions
 * (share/variants/navigation_construction.csv), a synthetic spacecraft at
 * a known geodetic point with exact ranges, and Vermeille's closed-form
 * geodetic inverse (J. Geodesy 76, 2002) written here, independent of
 * the Bowring iteration of geodetic.c. */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constants.h"
#include "geodetic.h"
#include "io/variants.h"
#include "problem_test.h"

static const tl_problem *nav(void)
{
    return pt_problem("navigation");
}

/* Vermeille (2002): Cartesian -> geodetic in closed form (valid outside
 * the evolute, i.e. everywhere but within ~45 km of the centre). */
static void vermeille(const double xyz[3], double *lat, double *lon, double *h)
{
    const double a = TL_WGS84_A, f = TL_WGS84_F, e2 = f * (2 - f), e4 = e2 * e2;
    double X = xyz[0], Y = xyz[1], Z = xyz[2], rho = hypot(X, Y);
    double p = rho * rho / (a * a), q = (1 - e2) * Z * Z / (a * a), r = (p + q - e4) / 6;
    double s = e4 * p * q / (4 * r * r * r), t = cbrt(1 + s + sqrt(s * (2 + s)));
    double u = r * (1 + t + 1 / t), v = sqrt(u * u + e4 * q), w = e2 * (u + v - q) / (2 * v);
    double k = sqrt(u + v + w * w) - w, D = k * rho / (k + e2);
    *lat = 2 * atan2(Z, D + hypot(D, Z));
    *lon = 2 * atan2(Y, X + rho);
    *h = (k + e2 - 1) / k * hypot(D, Z);
}

static void load_variant(size_t n, double *v)
{
    tl_variants vs;
    tl_error err;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), nav(), &vs, &err) == TL_OK, "%s",
                  err.msg);
    ck_assert_uint_eq(vs.count, 20);
    memcpy(v, tl_variant_row(&vs, n), nav()->nparams * sizeof *v);
    tl_variants_free(&vs);
}

static const tl_series *series(const tl_result *r, const char *name)
{
    for (size_t i = 0; i < r->nseries; i++)
        if (strcmp(r->series[i]->name, name) == 0)
            return r->series[i];
    ck_abort_msg("no series %s", name);
    return NULL;
}

/* The construction's spacecraft of variant n (km). */
static void construction(int n, double sc[3])
{
    char path[4096], line[512];
    snprintf(path, sizeof path, "%s/variants/navigation_construction.csv",
             getenv("TRAJLAB_DATA"));
    FILE *f = fopen(path, "r");
    ck_assert_msg(f != NULL, "cannot open %s", path);
    int found = 0;
    while (fgets(line, sizeof line, f)) {
        int k;
        if (sscanf(line, "%d,%lf,%lf,%lf", &k, &sc[0], &sc[1], &sc[2]) == 4 && k == n)
            found = 1;
        if (found)
            break;
    }
    fclose(f);
    ck_assert_msg(found, "variant %d not in %s", n, path);
}

/* Every variant: Newton converges outside the Earth, and the solution
 * meets all four whole-km ranges within their rounding, 0.5 km. */
START_TEST(variants_reproduce_the_ranges)
{
    double v[TL_MAX_PARAMS];
    load_variant((size_t)_i, v);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    ck_assert_msg(pt_out(&r, "converged") == 1, "v%d did not converge", _i);
    ck_assert_msg(pt_out(&r, "outside") == 1, "v%d inside the Earth", _i);
    ck_assert(pt_out(&r, "iterations") <= 50);
    const tl_series *st = series(&r, "stations");
    int cd = tl_series_col(st, "dD"), cx = tl_series_col(st, "x"), cD = tl_series_col(st, "D");
    double x[3] = {pt_out(&r, "X"), pt_out(&r, "Y"), pt_out(&r, "Z")};
    for (size_t i = 0; i < 4; i++) {
        /* the residual recomputed here from the stations and the solution */
        double p[3] = {tl_series_get(st, i, cx), tl_series_get(st, i, cx + 1),
                       tl_series_get(st, i, cx + 2)};
        double dhat = sqrt((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) +
                           (x[2] - p[2]) * (x[2] - p[2]));
        double res = dhat - tl_series_get(st, i, cD);
        pt_near(tl_series_get(st, i, cd), res, 1e-6, "residual column");
        ck_assert_msg(fabs(res) <= 500.0, "v%d station %zu: |dD| = %.3f km > 0.5 km", _i, i + 1,
                      fabs(res) / 1e3);
    }
    tl_result_free(&r);
}
END_TEST

/* The data's own check (tools/verify_navigation.py of the data set, an
 * independent Python implementation of the same method, its results in
 * the data README): heights over the 6378-km sphere to 0.1 km and the
 * Newton iteration counts. */
START_TEST(matches_the_independent_verification)
{
    static const double h6378[20] = {1000.2, 1999.5, 2984.1, 4000.7, 5000.9, 6000.5, 6999.9,
                                     8000.2, 9001.0, 10000.8, 1000.0, 2000.7, 3000.3, 4000.5,
                                     5000.4, 5999.8, 6999.7, 8000.1, 8998.4, 9997.1};
    static const int iters[20] = {11, 9, 11, 8, 11, 6, 8, 8, 12, 12,
                                  12, 12, 10, 8, 8, 8, 7, 9, 24, 12};
    double v[TL_MAX_PARAMS];
    load_variant((size_t)_i, v);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    pt_near(pt_out(&r, "r") / 1e3 - 6378.0, h6378[_i - 1], 0.05 + 1e-9, "height over 6378 km");
    pt_near(pt_out(&r, "iterations"), iters[_i - 1], 0, "Newton iterations");
    tl_result_free(&r);
}
END_TEST

/* The construction's spacecraft meets the ranges it made exactly (the
 * computed ones to their rounding) and the least squares lands near it:
 * a 0.5 km range error moves the point by up to the geometry's dilution
 * (stations ~500 km apart seen from 1000-10000 km: up to ~30x). */
START_TEST(solution_near_the_construction)
{
    double v[TL_MAX_PARAMS], sc[3];
    load_variant((size_t)_i, v);
    construction(_i, sc);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    double d = sqrt(pow(pt_out(&r, "X") / 1e3 - sc[0], 2) + pow(pt_out(&r, "Y") / 1e3 - sc[1], 2) +
                    pow(pt_out(&r, "Z") / 1e3 - sc[2], 2));
    printf("# v%d: |x - x_construction| = %.2f km\n", _i, d);
    ck_assert_msg(d < 10.0, "v%d: %.2f km from the construction", _i, d);
    tl_result_free(&r);
}
END_TEST

/* Four stations around a spacecraft at lat 45, lon 60, h 1000 km, exact
 * ranges: the run puts it back there to 1 mm in H and the angles. */
START_TEST(known_point_round_trip)
{
    const double lat0 = 45 * TL_DEG2RAD, lon0 = 60 * TL_DEG2RAD, h0 = 1000e3;
    double sc[3], v[TL_MAX_PARAMS];
    tl_geodetic_to_xyz(lat0, lon0, h0, sc);
    /* there and back by the library, both methods */
    double lat, lon, h;
    ck_assert_int_eq(tl_xyz_to_geodetic(sc, &lat, &lon, &h), TL_OK);
    pt_near(lat * TL_WGS84_A, lat0 * TL_WGS84_A, 1e-3, "lat (m)");
    pt_near(lon * TL_WGS84_A, lon0 * TL_WGS84_A, 1e-3, "lon (m)");
    pt_near(h, h0, 1e-3, "h");
    pt_defaults(nav(), v);
    const double st[4][2] = {{43, 57}, {47, 58}, {44, 63}, {46.5, 61.5}};
    const char *nm[4][4] = {{"x1", "y1", "z1", "d1"}, {"x2", "y2", "z2", "d2"},
                            {"x3", "y3", "z3", "d3"}, {"x4", "y4", "z4", "d4"}};
    for (int i = 0; i < 4; i++) {
        double p[3];
        tl_geodetic_to_xyz(st[i][0] * TL_DEG2RAD, st[i][1] * TL_DEG2RAD, 0.0, p);
        double d = sqrt(pow(sc[0] - p[0], 2) + pow(sc[1] - p[1], 2) + pow(sc[2] - p[2], 2));
        for (int c = 0; c < 3; c++)
            pt_set(nav(), v, nm[i][c], p[c] / 1e3);
        pt_set(nav(), v, nm[i][3], d / 1e3);
    }
    pt_set(nav(), v, "eps", 1e-8);
    pt_set(nav(), v, "gtol", 1e-6);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    pt_near(pt_out(&r, "X"), sc[0], 1e-3, "X");
    pt_near(pt_out(&r, "Y"), sc[1], 1e-3, "Y");
    pt_near(pt_out(&r, "Z"), sc[2], 1e-3, "Z");
    pt_near(pt_out(&r, "lat") * TL_WGS84_A, lat0 * TL_WGS84_A, 1e-3, "lat (m)");
    pt_near(pt_out(&r, "lon") * TL_WGS84_A, lon0 * TL_WGS84_A, 1e-3, "lon (m)");
    pt_near(pt_out(&r, "H"), h0, 1e-3, "H");
    /* the book's (3.70) to a 1e-6 m step: within 1 cm */
    pt_near(pt_out(&r, "lat_book") * TL_WGS84_A, lat0 * TL_WGS84_A, 1e-2, "lat book (m)");
    pt_near(pt_out(&r, "H_book"), h0, 1e-2, "H book");
    printf("# known point: book (3.70) %g iterations, dlat %.2e m, dH %.2e m\n",
           pt_out(&r, "iterations_book"), pt_out(&r, "dlat_book"), pt_out(&r, "dH_book"));
    tl_result_free(&r);
}
END_TEST

/* Bowring (geodetic.c) against Vermeille over latitudes and heights to
 * 1 mm; the book's (3.70) error at its default tolerance reported. */
START_TEST(exact_geodetic_agrees_with_closed_form)
{
    double worst = 0, worst_book = 0;
    for (int il = -89; il <= 89; il += 7)
        for (int ih = 0; ih < 6; ih++) {
            const double hs[6] = {0, 1e3, 1e5, 1e6, 1e7, 4e7};
            double xyz[3], lat, lon, h, la, lo, hh, lb, lob, hb;
            tl_geodetic_to_xyz(il * TL_DEG2RAD, 0.3 * il * TL_DEG2RAD, hs[ih], xyz);
            ck_assert_int_eq(tl_xyz_to_geodetic(xyz, &lat, &lon, &h), TL_OK);
            vermeille(xyz, &la, &lo, &hh);
            double e = fmax(fabs(lat - la) * TL_WGS84_A, fmax(fabs(lon - lo) * TL_WGS84_A,
                                                               fabs(h - hh)));
            ck_assert_msg(e < 1e-3, "lat %d h %g: Bowring - Vermeille = %.3g m", il, hs[ih], e);
            worst = fmax(worst, e);
            ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 1e-4 / TL_WGS84_A, 1e-4, 100000,
                                                     &lb, &lob, &hb, NULL),
                             TL_OK);
            worst_book = fmax(worst_book, fmax(fabs(lb - la) * TL_WGS84_A, fabs(hb - hh)));
        }
    printf("# Bowring - Vermeille: %.2e m; book (3.70), gamma 0.1, 1e-4 m steps: %.2e m\n",
           worst, worst_book);
    ck_assert(worst_book < 0.01);
}
END_TEST

/* The problem's exact column against Vermeille on the 20 solutions. */
START_TEST(variant_geodetic_against_closed_form)
{
    double v[TL_MAX_PARAMS];
    load_variant((size_t)_i, v);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    double x[3] = {pt_out(&r, "X"), pt_out(&r, "Y"), pt_out(&r, "Z")}, la, lo, hh;
    vermeille(x, &la, &lo, &hh);
    pt_near(pt_out(&r, "lat") * TL_WGS84_A, la * TL_WGS84_A, 1e-3, "lat (m)");
    pt_near(pt_out(&r, "lon") * TL_WGS84_A, lo * TL_WGS84_A, 1e-3, "lon (m)");
    pt_near(pt_out(&r, "H"), hh, 1e-3, "H");
    /* the difference outputs are the book minus this exact value */
    pt_near(pt_out(&r, "dH_book"), pt_out(&r, "H_book") - hh, 1e-3, "dH");
    printf("# v%d: H = %.3f km, book - exact: dlat %.2e m, dH %.2e m (%g iterations)\n", _i,
           hh / 1e3, pt_out(&r, "dlat_book"), pt_out(&r, "dH_book"),
           pt_out(&r, "iterations_book"));
    tl_result_free(&r);
}
END_TEST

/* The weighted sum (3.68) also meets the ranges within the rounding. */
START_TEST(weighted_variant)
{
    double v[TL_MAX_PARAMS];
    load_variant((size_t)_i, v);
    pt_set(nav(), v, "weights", 1);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    ck_assert(pt_out(&r, "converged") == 1);
    ck_assert_msg(pt_out(&r, "max_dD") <= 500.0, "v%d weighted: %.3f km", _i,
                  pt_out(&r, "max_dD") / 1e3);
    const tl_series *st = series(&r, "stations");
    double sw = 0;
    for (size_t i = 0; i < 4; i++)
        sw += tl_series_get(st, i, (size_t)tl_series_col(st, "w"));
    pt_near(sw, 4.0, 1e-9, "weights sum");
    tl_result_free(&r);
}
END_TEST

static void expect_refused(const double *v, const char *part)
{
    tl_result r;
    tl_result_init(&r);
    tl_run_opts o = {0};
    ck_assert_int_eq(tl_problem_run(nav(), v, &o, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, part) != NULL, "message \"%s\" lacks \"%s\"", r.message,
                  part);
    tl_result_free(&r);
}

START_TEST(bad_geometry_refused)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(nav(), v);
    pt_set(nav(), v, "d4", 0);
    expect_refused(v, "d4 = 0: only 3 of 4 stations");
    pt_defaults(nav(), v);
    const char *nm[4][3] = {{"x1", "y1", "z1"}, {"x2", "y2", "z2"}, {"x3", "y3", "z3"},
                            {"x4", "y4", "z4"}};
    for (int i = 0; i < 4; i++) /* on the line (1, 2, 3) t */
        for (int c = 0; c < 3; c++)
            pt_set(nav(), v, nm[i][c], (c + 1) * 1000.0 * (i + 1));
    expect_refused(v, "collinear");
    for (int i = 0; i < 4; i++)
        for (int c = 0; c < 3; c++)
            pt_set(nav(), v, nm[i][c], 5000.0);
    expect_refused(v, "one point");
    pt_defaults(nav(), v);
    pt_set(nav(), v, "d2", -5);
    expect_refused(v, "d2");
}
END_TEST

START_TEST(iteration_table_and_outputs)
{
    double v[TL_MAX_PARAMS];
    load_variant(1, v);
    tl_result r;
    pt_run_ok(nav(), v, NULL, &r);
    for (size_t k = 0; k < r.nsummary; k++)
        ck_assert_msg(r.summary[k].set, "%s not computed", r.summary[k].name);
    const tl_series *it = series(&r, "iterations");
    /* one row per iterate, the first the guess (3.69) = twice the centroid */
    ck_assert_uint_eq(it->nrows, (size_t)pt_out(&r, "iterations") + 1);
    double cx = 2.0 * (1747 + 2478 + 2124 + 2187) / 4 * 1e3;
    pt_near(tl_series_get(it, 0, (size_t)tl_series_col(it, "X")), cx, 1e-6, "X0 (3.69)");
    /* the last correction is below eps = 1 m, the one before is not */
    size_t n = it->nrows, cs = (size_t)tl_series_col(it, "step");
    ck_assert(tl_series_get(it, n - 2, cs) < 1.0);
    ck_assert(n < 3 || tl_series_get(it, n - 3, cs) >= 1.0);
    /* k_max = 2 stops early and says so */
    pt_set(nav(), v, "kmax", 2);
    tl_result r2;
    pt_run_ok(nav(), v, NULL, &r2);
    ck_assert(pt_out(&r2, "converged") == 0);
    pt_near(pt_out(&r2, "iterations"), 2, 0, "iterations at k_max");
    tl_result_free(&r2);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("navigation");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, variants_reproduce_the_ranges, 1, 21);
    tcase_add_loop_test(tc, solution_near_the_construction, 1, 21);
    tcase_add_loop_test(tc, matches_the_independent_verification, 1, 21);
    tcase_add_test(tc, known_point_round_trip);
    tcase_add_test(tc, exact_geodetic_agrees_with_closed_form);
    tcase_add_loop_test(tc, variant_geodetic_against_closed_form, 1, 21);
    tcase_add_loop_test(tc, weighted_variant, 1, 21);
    tcase_add_test(tc, bad_geometry_refused);
    tcase_add_test(tc, iteration_table_and_outputs);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
