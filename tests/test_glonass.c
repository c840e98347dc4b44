/* glonass (sections 3.7-3.8, task 3.11) against independent truth: the
 * test builds the constellation from the book's rules itself (section
 * 3.8), puts the satellites in the Earth-fixed frame by its own rotation
 * (R3(-theta) of the inertial position), computes the elevation by the
 * book's arccos form of (3.72), and counts the visible satellites by
 * brute force every 10 s; the problem's P, outages and passes must agree.
 * The full constellation gives n >= 4 everywhere (P = 1). */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "problem_test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define MU 3.986e14
#define RE 6371.0e3
#define WE 7.292115e-5
#define A_WGS 6378137.0
#define F_WGS (1.0 / 298.257563)

static const tl_problem *gl(void)
{
    return pt_problem("glonass");
}

/* One satellite of section 3.8 by its slot: plane, Omega, u0. */
typedef struct sat {
    double raan, u0;
} sat;

static sat slot_sat(int slot)
{
    int plane = (slot - 1) / 8, k = (slot - 1) % 8;
    sat s = {120.0 * plane * DEG, (15.0 * plane - 45.0 * k) * DEG};
    return s;
}

/* The satellites in the system on 12 Feb 2007 (table 3.2). */
static const int slots_2007[10] = {1, 2, 4, 6, 8, 18, 19, 21, 23, 24};

/* Earth-fixed position: the inertial position of the circular orbit
 * rotated by the sidereal angle theta0 + we t about the pole. */
static void sat_ecef(sat s, double theta0, double t, double out[3])
{
    double r = 19100e3 + RE, i = 64.8 * DEG, u = s.u0 + sqrt(MU / (r * r * r)) * t;
    double xi = r * (cos(s.raan) * cos(u) - sin(s.raan) * sin(u) * cos(i));
    double yi = r * (sin(s.raan) * cos(u) + cos(s.raan) * sin(u) * cos(i));
    double zi = r * sin(u) * sin(i), th = theta0 + WE * t;
    out[0] = cos(th) * xi + sin(th) * yi;
    out[1] = -sin(th) * xi + cos(th) * yi;
    out[2] = zi;
}

static void user_ecef(double lat, double lon, double h, double out[3])
{
    double e2 = F_WGS * (2 - F_WGS), n = A_WGS / sqrt(1 - e2 * sin(lat) * sin(lat));
    out[0] = (n + h) * cos(lat) * cos(lon);
    out[1] = (n + h) * cos(lat) * sin(lon);
    out[2] = (n * (1 - e2) + h) * sin(lat);
}

/* (3.72) as printed: gamma = arccos((rp^2 + D^2 - R^2)/(2 rp D)) - pi/2. */
static double elev(const double p[3], const double s[3])
{
    double d2 = 0, rp2 = 0, R2 = 0;
    for (int k = 0; k < 3; k++) {
        d2 += (s[k] - p[k]) * (s[k] - p[k]);
        rp2 += p[k] * p[k];
        R2 += s[k] * s[k];
    }
    return acos((rp2 + d2 - R2) / (2 * sqrt(rp2) * sqrt(d2))) - PI / 2;
}

static int count_visible(const int *slots, int nsl, const double p[3], double t, double mask)
{
    int n = 0;
    for (int j = 0; j < nsl; j++) {
        double s[3];
        sat_ecef(slot_sat(slots[j]), 0, t, s);
        n += elev(p, s) > mask;
    }
    return n;
}

static void setp(double *v, const char *name, double x)
{
    pt_set(gl(), v, name, x);
}

START_TEST(full_constellation_serves_everywhere)
{
    static const double pts[][2] = {{90, 0},  {-90, 0},    {0, 0},   {0, 100},
                                    {45, 60}, {-35, -70},  {64.8, 20}, {-64.8, 200},
                                    {30, -150}, {55.75, 37.62}};
    int nt = sizeof pts / sizeof pts[0], all[24];
    for (int k = 0; k < 24; k++)
        all[k] = k + 1;
    for (int j = 0; j < nt; j++) {
        double v[TL_MAX_PARAMS], p[3];
        pt_defaults(gl(), v);
        setp(v, "constellation", 0);
        setp(v, "lat", pts[j][0]);
        setp(v, "lon", pts[j][1]);
        setp(v, "h", 0);
        setp(v, "hours", 24);
        setp(v, "step", 60);
        tl_result r;
        pt_run_ok(gl(), v, NULL, &r);
        ck_assert_msg(pt_out(&r, "P") == 1.0, "point %d: P = %.17g", j, pt_out(&r, "P"));
        ck_assert_msg(pt_out(&r, "n_low") >= 4, "point %d: n_low %g", j, pt_out(&r, "n_low"));
        ck_assert(pt_out(&r, "outages") == 0);
        tl_result_free(&r);
        /* brute force every 10 s */
        user_ecef(pts[j][0] * DEG, pts[j][1] * DEG, 0, p);
        int nlow = 99;
        for (double t = 0; t <= 86400; t += 10) {
            int n = count_visible(all, 24, p, t, 5 * DEG);
            nlow = n < nlow ? n : nlow;
        }
        ck_assert_msg(nlow >= 4, "point %d: brute force sees %d", j, nlow);
    }
}
END_TEST

/* The outages at Moscow with the 2007 constellation, brute force every
 * 10 s: each brute-force outage matches one of the problem's to 10 s at
 * both ends, and P agrees to the sampling. */
START_TEST(moscow_2007_outages_agree_with_brute_force)
{
    double v[TL_MAX_PARAMS], p[3];
    pt_task(gl(), "3.11", v);
    setp(v, "constellation", 1);
    tl_result r;
    pt_run_ok(gl(), v, NULL, &r);
    double P = pt_out(&r, "P");
    ck_assert_msg(P < 1 && P > 0, "P = %g", P);
    ck_assert(pt_out(&r, "nsat") == 10);
    tl_series *o = tl_result_series(&r, "outages");
    ck_assert(o != NULL);
    user_ecef(55.75 * DEG, 37.62 * DEG, 200, p);
    double good = 0, t_from = -1, longest = 0;
    size_t matched = 0;
    int prev_bad = 0;
    for (long k = 0; k <= 8640; k++) {
        double t = 10.0 * k;
        int bad = count_visible(slots_2007, 10, p, t, 5 * DEG) < 4;
        if (k < 8640 && !bad)
            good += 10;
        if (bad && !prev_bad)
            t_from = t;
        if ((!bad || k == 8640) && prev_bad) {
            double t_to = bad ? t : t; /* first good sample (or the end) */
            int found = 0;
            for (size_t i = 0; i < o->nrows; i++)
                if (fabs(tl_series_get(o, i, 0) - t_from) <= 10 + 1e-6 &&
                    fabs(tl_series_get(o, i, 1) - t_to) <= 10 + 1e-6)
                    found = 1;
            ck_assert_msg(found, "brute-force outage %.0f..%.0f s not found", t_from, t_to);
            matched++;
            if (t_to - t_from > longest)
                longest = t_to - t_from;
        }
        prev_bad = bad;
    }
    ck_assert(matched > 0);
    ck_assert_msg(matched == o->nrows, "brute force %zu outages, problem %zu", matched, o->nrows);
    pt_near(P, good / 86400.0, 10.0 * 2 * (double)matched / 86400.0, "P against brute force");
    pt_near(pt_out(&r, "outage_max"), longest, 20, "longest outage");
    tl_result_free(&r);
}
END_TEST

/* Each pass's entry and exit: the elevation equals the mask there (by the
 * test's own positions), and the satellite is visible in between. */
START_TEST(passes_cross_the_mask)
{
    double v[TL_MAX_PARAMS], p[3];
    pt_task(gl(), "3.11", v);
    setp(v, "constellation", 1);
    setp(v, "mask", 10);
    tl_result r;
    pt_run_ok(gl(), v, NULL, &r);
    tl_series *s = tl_result_series(&r, "passes");
    ck_assert(s != NULL && s->nrows > 10);
    user_ecef(55.75 * DEG, 37.62 * DEG, 200, p);
    for (size_t i = 0; i < s->nrows; i++) {
        sat st = slot_sat((int)tl_series_get(s, i, 0));
        double tin = tl_series_get(s, i, 3), tout = tl_series_get(s, i, 4), x[3];
        double ends[2] = {tin, tout};
        for (int e = 0; e < 2; e++) {
            if (ends[e] <= 0 || ends[e] >= 86400)
                continue;
            sat_ecef(st, 0, ends[e], x);
            pt_near(elev(p, x), 10 * DEG, 1e-6, "elevation at a crossing");
        }
        sat_ecef(st, 0, 0.5 * (tin + tout), x);
        ck_assert(elev(p, x) > 10 * DEG);
    }
    ck_assert(pt_out(&r, "passes") == (double)s->nrows);
    tl_result_free(&r);
}
END_TEST

static void refused(const char *name, double x, const char *what)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(gl(), v);
    setp(v, name, x);
    tl_result r;
    tl_result_init(&r);
    tl_status st = tl_problem_run(gl(), v, NULL, &r);
    ck_assert_msg(st == TL_EINVAL, "%s = %g accepted", name, x);
    ck_assert_msg(strstr(r.message, what) != NULL, "message: %s", r.message);
    tl_result_free(&r);
}

START_TEST(bad_input_is_refused)
{
    refused("step", 0, "step");
    refused("lat", 91, "lat");
    refused("lat", -90.5, "lat");
    refused("mask", -1, "mask");
    refused("mask", 91, "mask");
    refused("hours", 0, "hours");
    refused("step", 0.4, "step"); /* 24 h / 0.4 s is too many steps */
}
END_TEST

START_TEST(nominal_layout)
{
    /* the period from the radius: 11.238 h (the book: 11 h 15 min) */
    double v[TL_MAX_PARAMS];
    pt_defaults(gl(), v);
    tl_result r;
    pt_run_ok(gl(), v, NULL, &r);
    double a = 19100e3 + RE;
    pt_near(pt_out(&r, "T"), 2 * PI * sqrt(a * a * a / MU), 1e-6, "period");
    pt_near(pt_out(&r, "T") / 3600, 11.238, 0.001, "period in h");
    ck_assert(pt_out(&r, "nsat") == 24);
    tl_result_free(&r);
}
END_TEST

/* The compiled-in constellations against the data pack's CSV files
 * (tests/data/glonass.csv and glonass_2007.csv, copied from the shared
 * data of the book): every slot, plane, Omega, u, radius, inclination, and
 * the 2007 satellites "in_system" with their numbers. */
static FILE *open_data(const char *name)
{
    const char *top = getenv("top_srcdir");
    char path[512];
    snprintf(path, sizeof path, "%s/tests/data/%s", top && top[0] ? top : "..", name);
    FILE *f = fopen(path, "r");
    ck_assert_msg(f != NULL, "cannot open %s", path);
    return f;
}

static tl_series *sats_of(int constellation, tl_result *r)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(gl(), v);
    setp(v, "constellation", constellation);
    setp(v, "hours", 1);
    pt_run_ok(gl(), v, NULL, r);
    tl_series *s = tl_result_series(r, "satellites");
    ck_assert(s != NULL);
    return s;
}

START_TEST(constellations_match_the_data_files)
{
    tl_result r;
    tl_series *s = sats_of(0, &r);
    FILE *f = open_data("glonass.csv");
    char line[512];
    ck_assert(fgets(line, sizeof line, f) != NULL); /* header */
    size_t n = 0;
    int slot, plane;
    double raan, u, rad, inc;
    while (fscanf(f, "%d,%d,%lf,%lf,%lf,%lf", &slot, &plane, &raan, &u, &rad, &inc) == 6) {
        ck_assert(n < s->nrows);
        ck_assert(tl_series_get(s, n, 0) == slot && tl_series_get(s, n, 1) == plane);
        pt_near(tl_series_get(s, n, 3), raan * DEG, 1e-12, "raan");
        pt_near(remainder(tl_series_get(s, n, 4) - u * DEG, 2 * PI), 0, 1e-12, "u0");
        pt_near(tl_series_get(s, n, 5), rad * 1e3, 1e-6, "radius");
        pt_near(tl_series_get(s, n, 6), inc * DEG, 1e-12, "inclination");
        n++;
    }
    fclose(f);
    ck_assert_uint_eq(n, 24);
    ck_assert_uint_eq(s->nrows, 24);
    tl_result_free(&r);
    for (int c = 1; c <= 2; c++) {
        s = sats_of(c, &r);
        f = open_data("glonass_2007.csv");
        ck_assert(fgets(line, sizeof line, f) != NULL);
        size_t m = 0;
        while (fgets(line, sizeof line, f)) {
            int no = 0, pl = 0, sl = 0;
            ck_assert(sscanf(line, "%d,%*[^,],%d,%d", &no, &pl, &sl) == 3);
            int in_system = strstr(line, ",in_system,") != NULL;
            if (c == 1 && !in_system)
                continue;
            int found = 0;
            for (size_t i = 0; i < s->nrows; i++)
                if (tl_series_get(s, i, 0) == sl) {
                    found = 1;
                    ck_assert(tl_series_get(s, i, 1) == pl && tl_series_get(s, i, 2) == no);
                    /* the slot's orbit is the nominal one of section 3.8 */
                    sat ns = slot_sat(sl);
                    pt_near(tl_series_get(s, i, 3), ns.raan, 1e-12, "2007 raan");
                    pt_near(remainder(tl_series_get(s, i, 4) - ns.u0, 2 * PI), 0, 1e-12,
                            "2007 u0");
                }
            ck_assert_msg(found, "GLONASS %d (slot %d) missing", no, sl);
            m++;
        }
        fclose(f);
        ck_assert_uint_eq(m, c == 1 ? 10 : 13);
        ck_assert_uint_eq(s->nrows, m);
        tl_result_free(&r);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("glonass");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, full_constellation_serves_everywhere);
    tcase_add_test(tc, moscow_2007_outages_agree_with_brute_force);
    tcase_add_test(tc, passes_cross_the_mask);
    tcase_add_test(tc, bad_input_is_refused);
    tcase_add_test(tc, nominal_layout);
    tcase_add_test(tc, constellations_match_the_data_files);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
