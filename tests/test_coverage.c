/* coverage (section 3.7, (3.72)-(3.74), task 3.11 c) against independent
 * truth: the cell areas sum to the sphere's 4 pi R^2; one satellite gives
 * the spherical cap of its visibility zone, whose area fraction is
 * (1 - cos psi)/2 with psi from the triangle Earth centre - user -
 * satellite (solved here by the law of sines, not the problem's formula),
 * within the grid's error; E-bar lies between the lowest and highest E;
 * and the current E at a moment agrees with counting the visible
 * satellites at random points by the glonass problem (a second method). */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define RE 6371.0e3

static const tl_problem *cov(void)
{
    return pt_problem("coverage");
}

static void setp(double *v, const char *name, double x)
{
    pt_set(cov(), v, name, x);
}

START_TEST(cell_areas_sum_to_the_sphere)
{
    static const double sizes[][2] = {{2, 2}, {5, 3}, {30, 30}, {1, 10}};
    for (int k = 0; k < 4; k++) {
        double v[TL_MAX_PARAMS];
        pt_defaults(cov(), v);
        setp(v, "dphi", sizes[k][0]);
        setp(v, "dlam", sizes[k][1]);
        setp(v, "hours", 1);
        setp(v, "step", 30);
        tl_result r;
        pt_run_ok(cov(), v, NULL, &r);
        pt_near(pt_out(&r, "area") / (4 * PI * RE * RE), 1.0, 1e-12, "sum of S_ij / 4 pi R^2");
        tl_series *s = tl_result_series(&r, "cells");
        double sum = 0;
        for (size_t i = 0; i < s->nrows; i++)
            sum += tl_series_get(s, i, 2);
        pt_near(sum / (4 * PI * RE * RE), 1.0, 1e-12, "the cells' own areas");
        ck_assert(s->nrows == (size_t)(180 / sizes[k][0] * 360 / sizes[k][1] + 0.5));
        tl_result_free(&r);
    }
}
END_TEST

/* The visibility cap of one satellite at radius r for the mask gamma: in
 * the triangle O (centre), U (user), S (satellite), the angle at U is
 * 90 + gamma, so sin(angle at S) = R sin(90 + gamma) / r and the central
 * angle is 180 - (90 + gamma) - angle at S. */
static double cap_fraction(double r, double gamma)
{
    double at_s = asin(RE * sin(PI / 2 + gamma) / r);
    double psi = PI - (PI / 2 + gamma) - at_s;
    return (1 - cos(psi)) / 2;
}

START_TEST(one_satellite_sees_its_cap)
{
    static const double masks[] = {0, 5, 20, 45};
    for (int k = 0; k < 4; k++) {
        double v[TL_MAX_PARAMS];
        pt_defaults(cov(), v);
        setp(v, "constellation", 3); /* one */
        setp(v, "n_min", 1);
        setp(v, "mask", masks[k]);
        setp(v, "dphi", 0.5);
        setp(v, "dlam", 0.5);
        setp(v, "hours", 12);
        setp(v, "step", 60);
        tl_result r;
        pt_run_ok(cov(), v, NULL, &r);
        double want = cap_fraction(19100e3 + RE, masks[k] * DEG);
        /* the cap's rim crosses cells of 0.5 deg: a strip of half a cell
         * along the rim bounds the error */
        double psi = acos(1 - 2 * want);
        double strip = 2 * PI * sin(psi) * (0.5 * DEG) / (4 * PI);
        pt_near(pt_out(&r, "E_now"), want, strip, "E of one satellite at the moment");
        pt_near(pt_out(&r, "E_mean"), want, strip, "E-bar of one satellite");
        pt_near(pt_out(&r, "E_min"), want, strip, "lowest E");
        pt_near(pt_out(&r, "E_max"), want, strip, "highest E");
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(mean_between_min_and_max)
{
    for (int c = 0; c < 3; c++) {
        double v[TL_MAX_PARAMS];
        pt_task(cov(), "3.11", v);
        setp(v, "constellation", c);
        setp(v, "dphi", 5);
        setp(v, "dlam", 5);
        setp(v, "step", 10);
        tl_result r;
        pt_run_ok(cov(), v, NULL, &r);
        double lo = pt_out(&r, "E_min"), hi = pt_out(&r, "E_max"), m = pt_out(&r, "E_mean");
        ck_assert_msg(lo <= m && m <= hi, "E-bar %g outside [%g, %g]", m, lo, hi);
        if (c == 0) /* the full constellation serves the whole Earth (n >= 4 at 5 deg) */
            pt_near(m, 1.0, 0, "E-bar of the full constellation");
        else
            ck_assert_msg(hi < 1 && lo < hi, "2007: E in [%g, %g]", lo, hi);
        /* E-bar is the mean of the E series, and the map's average */
        tl_series *e = tl_result_series(&r, "E"), *cells = tl_result_series(&r, "cells");
        double sum = 0, served = 0, area = 0;
        for (size_t i = 0; i < e->nrows; i++)
            sum += tl_series_get(e, i, 1);
        pt_near(m, sum / (double)e->nrows, 1e-12, "E-bar (3.74)");
        for (size_t i = 0; i < cells->nrows; i++) {
            served += tl_series_get(cells, i, 2) * tl_series_get(cells, i, 3);
            area += tl_series_get(cells, i, 2);
        }
        pt_near(m, served / area, 1e-12, "E-bar as the area-weighted map");
        tl_result_free(&r);
    }
}
END_TEST

/* The current E against the glonass problem: at the cell centres of a
 * coarse grid, the glonass count at t = 0 (its own elevation (3.72))
 * decides n >= n_min; the area-weighted share must equal E_now. The user
 * is put on the sphere: geodetic = geocentric latitude needs a sphere, so
 * the height makes up the ellipsoid's radius there. */
START_TEST(current_E_agrees_with_the_point_problem)
{
    const tl_problem *gl = pt_problem("glonass");
    double v[TL_MAX_PARAMS];
    pt_defaults(cov(), v);
    setp(v, "constellation", 1); /* 2007 */
    setp(v, "dphi", 30);
    setp(v, "dlam", 30);
    setp(v, "t_now", 3);
    setp(v, "hours", 1);
    setp(v, "step", 60);
    tl_result r;
    pt_run_ok(cov(), v, NULL, &r);
    tl_series *cells = tl_result_series(&r, "cells");
    double served = 0, area = 0;
    int mixed[2] = {0, 0};
    for (size_t i = 0; i < cells->nrows; i++) {
        double lat = tl_series_get(cells, i, 0), lon = tl_series_get(cells, i, 1);
        /* a geocentric point at radius RE: its geodetic latitude and height */
        double e2 = (1.0 / 298.257563) * (2 - 1.0 / 298.257563), a = 6378137.0;
        double x = RE * cos(lat), z = RE * sin(lat), phi = atan2(z, x * (1 - e2)), h = 0;
        for (int it = 0; it < 50; it++) {
            double n = a / sqrt(1 - e2 * sin(phi) * sin(phi));
            h = x / cos(phi) - n;
            phi = atan2(z, x * (1 - e2 * n / (n + h)));
        }
        double w[TL_MAX_PARAMS];
        pt_defaults(gl, w);
        pt_set(gl, w, "constellation", 1);
        pt_set(gl, w, "lat", phi / DEG);
        pt_set(gl, w, "lon", lon / DEG);
        pt_set(gl, w, "h", h / 1e3);
        pt_set(gl, w, "hours", 3);
        pt_set(gl, w, "step", 60);
        tl_result g;
        pt_run_ok(gl, w, NULL, &g);
        tl_series *cnt = tl_result_series(&g, "count");
        double n_end = tl_series_get(cnt, cnt->nrows - 1, 1); /* n at t = 3 h */
        int ok = n_end >= 4;
        mixed[ok] = 1;
        served += ok * tl_series_get(cells, i, 2);
        area += tl_series_get(cells, i, 2);
        ck_assert_msg(tl_series_get(cells, i, 5) == n_end, "cell %zu: %g seen, glonass %g", i,
                      tl_series_get(cells, i, 5), n_end);
        tl_result_free(&g);
    }
    ck_assert(mixed[0] && mixed[1]); /* some cells served, some not */
    pt_near(pt_out(&r, "E_now"), served / area, 1e-12, "E at the moment (3.73)");
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double x, const char *what)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(cov(), v);
    setp(v, name, x);
    tl_result r;
    tl_result_init(&r);
    tl_status st = tl_problem_run(cov(), v, NULL, &r);
    ck_assert_msg(st == TL_EINVAL, "%s = %g accepted", name, x);
    ck_assert_msg(strstr(r.message, what) != NULL, "message: %s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused)
{
    refused("step", 0, "step");
    refused("mask", -1, "mask");
    refused("mask", 95, "mask");
    refused("dphi", 7, "dphi");
    refused("dlam", 7, "dlam");
    refused("dphi", 0, "dphi");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("coverage");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, cell_areas_sum_to_the_sphere);
    tcase_add_test(tc, one_satellite_sees_its_cap);
    tcase_add_test(tc, mean_between_min_and_max);
    tcase_add_test(tc, current_E_agrees_with_the_point_problem);
    tcase_add_test(tc, bad_input_is_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
