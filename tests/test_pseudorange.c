/* pseudorange (section 3.9, (3.76)-(3.77)) against independent truth:
 * with exact ranges the solution is the true point to 1 mm and the true
 * clock offset; the DOPs equal the square roots of the diagonal of
 * (H^T H)^-1 built here from the satellites' positions in the user's
 * east-north-up frame and inverted by Gauss-Jordan elimination; the RMS
 * error over many draws matches sigma * PDOP (the covariance of linear
 * least squares); fewer than 4 satellites are refused with the reason. */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define A_WGS 6378137.0
#define F_WGS (1.0 / 298.257563)

static const tl_problem *pr(void)
{
    return pt_problem("pseudorange");
}

static void setp(double *v, const char *name, double x)
{
    pt_set(pr(), v, name, x);
}

static void user_ecef(double lat, double lon, double h, double out[3])
{
    double e2 = F_WGS * (2 - F_WGS), n = A_WGS / sqrt(1 - e2 * sin(lat) * sin(lat));
    out[0] = (n + h) * cos(lat) * cos(lon);
    out[1] = (n + h) * cos(lat) * sin(lon);
    out[2] = (n * (1 - e2) + h) * sin(lat);
}

static const double places[][3] = {{55.75, 37.62, 0.2}, {0, 0, 0}, {-33.9, 18.4, 0.1},
                                   {89, 0, 3}, {40, -100, 1.5}};

START_TEST(exact_ranges_give_the_point)
{
    for (int j = 0; j < 5; j++) {
        double v[TL_MAX_PARAMS], p[3];
        pt_defaults(pr(), v);
        setp(v, "lat", places[j][0]);
        setp(v, "lon", places[j][1]);
        setp(v, "h", places[j][2]);
        setp(v, "sigma", 0);
        setp(v, "clock", 3.0); /* c dt = 900 km */
        setp(v, "t", 2.0 * j);
        setp(v, "draws", 5);
        tl_result r;
        pt_run_ok(pr(), v, NULL, &r);
        user_ecef(places[j][0] * DEG, places[j][1] * DEG, places[j][2] * 1e3, p);
        double d = hypot(hypot(pt_out(&r, "X") - p[0], pt_out(&r, "Y") - p[1]),
                         pt_out(&r, "Z") - p[2]);
        ck_assert_msg(d < 1e-3, "place %d: %.3g m off", j, d);
        pt_near(pt_out(&r, "dt"), 3e-3, 1e-3 / 299792458.0, "clock offset");
        pt_near(pt_out(&r, "lat"), places[j][0] * DEG, 1e-9, "latitude");
        pt_near(pt_out(&r, "h"), places[j][2] * 1e3, 1e-3, "height");
        ck_assert(pt_out(&r, "nvis") >= 4);
        tl_result_free(&r);
    }
}
END_TEST

/* Gauss-Jordan inverse of a 4x4 with partial pivoting. */
static void invert4(double A[4][4], double X[4][4])
{
    double M[4][8];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 8; j++)
            M[i][j] = j < 4 ? A[i][j] : (j - 4 == i);
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int i = c + 1; i < 4; i++)
            if (fabs(M[i][c]) > fabs(M[piv][c]))
                piv = i;
        for (int j = 0; j < 8; j++) {
            double t = M[c][j];
            M[c][j] = M[piv][j];
            M[piv][j] = t;
        }
        double d = M[c][c];
        for (int j = 0; j < 8; j++)
            M[c][j] /= d;
        for (int i = 0; i < 4; i++)
            if (i != c) {
                double f = M[i][c];
                for (int j = 0; j < 8; j++)
                    M[i][j] -= f * M[c][j];
            }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            X[i][j] = M[i][j + 4];
}

START_TEST(dops_are_the_diagonal_of_the_inverse)
{
    for (int j = 0; j < 5; j++) {
        double v[TL_MAX_PARAMS], p[3];
        pt_defaults(pr(), v);
        setp(v, "lat", places[j][0]);
        setp(v, "lon", places[j][1]);
        setp(v, "h", places[j][2]);
        setp(v, "t", 1.0 + 3 * j);
        setp(v, "draws", 5);
        tl_result r;
        pt_run_ok(pr(), v, NULL, &r);
        tl_series *s = tl_result_series(&r, "sats");
        ck_assert(s != NULL && s->nrows >= 4);
        double lat = places[j][0] * DEG, lon = places[j][1] * DEG;
        user_ecef(lat, lon, places[j][2] * 1e3, p);
        /* the ENU axes at the geodetic point */
        double e[3] = {-sin(lon), cos(lon), 0};
        double n[3] = {-sin(lat) * cos(lon), -sin(lat) * sin(lon), cos(lat)};
        double u[3] = {cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat)};
        double N[4][4] = {{0}}, Q[4][4];
        for (size_t i = 0; i < s->nrows; i++) {
            double d[3], D = 0, h[4];
            for (int c = 0; c < 3; c++) {
                d[c] = tl_series_get(s, i, 2 + c) - p[c];
                D += d[c] * d[c];
            }
            D = sqrt(D);
            /* the line of sight in ENU: its cosines against the axes */
            h[0] = -(d[0] * e[0] + d[1] * e[1] + d[2] * e[2]) / D;
            h[1] = -(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / D;
            h[2] = -(d[0] * u[0] + d[1] * u[1] + d[2] * u[2]) / D;
            h[3] = 1;
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++)
                    N[a][b] += h[a] * h[b];
        }
        invert4(N, Q);
        pt_near(pt_out(&r, "HDOP"), sqrt(Q[0][0] + Q[1][1]), 1e-9, "HDOP");
        pt_near(pt_out(&r, "VDOP"), sqrt(Q[2][2]), 1e-9, "VDOP");
        pt_near(pt_out(&r, "TDOP"), sqrt(Q[3][3]), 1e-9, "TDOP");
        pt_near(pt_out(&r, "PDOP"), sqrt(Q[0][0] + Q[1][1] + Q[2][2]), 1e-9, "PDOP");
        pt_near(pt_out(&r, "GDOP"), sqrt(Q[0][0] + Q[1][1] + Q[2][2] + Q[3][3]), 1e-9, "GDOP");
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(rms_error_is_sigma_pdop)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(pr(), v);
    setp(v, "sigma", 20);
    setp(v, "draws", 3000);
    setp(v, "points", 3);
    tl_result r;
    pt_run_ok(pr(), v, NULL, &r);
    tl_series *s = tl_result_series(&r, "noise");
    ck_assert(s->nrows == 3);
    pt_near(tl_series_get(s, 0, 1), 0, 1e-6, "no noise, no error");
    for (size_t i = 1; i < 3; i++) {
        /* 3000 draws: the RMS is within a few percent of its expectation */
        double ratio = tl_series_get(s, i, 1) / tl_series_get(s, i, 2);
        ck_assert_msg(fabs(ratio - 1) < 0.06, "RMS / sigma PDOP = %g", ratio);
        ratio = tl_series_get(s, i, 3) / tl_series_get(s, i, 4);
        ck_assert_msg(fabs(ratio - 1) < 0.06, "horizontal: %g", ratio);
        ratio = tl_series_get(s, i, 5) / tl_series_get(s, i, 6);
        ck_assert_msg(fabs(ratio - 1) < 0.06, "vertical: %g", ratio);
    }
    pt_near(pt_out(&r, "sigma_pdop"), 20 * pt_out(&r, "PDOP"), 1e-9, "sigma PDOP");
    tl_result_free(&r);
}
END_TEST

START_TEST(same_seed_same_noise)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(pr(), v);
    setp(v, "draws", 20);
    tl_result a, b, c;
    pt_run_ok(pr(), v, NULL, &a);
    pt_run_ok(pr(), v, NULL, &b);
    setp(v, "seed", 2);
    pt_run_ok(pr(), v, NULL, &c);
    ck_assert(pt_out(&a, "X") == pt_out(&b, "X") && pt_out(&a, "rms") == pt_out(&b, "rms"));
    ck_assert(pt_out(&a, "X") != pt_out(&c, "X"));
    ck_assert(pt_out(&a, "error") > 0.01 && pt_out(&a, "error") < 1000);
    tl_result_free(&a);
    tl_result_free(&b);
    tl_result_free(&c);
}
END_TEST

START_TEST(fewer_than_four_refused)
{
    /* the 2007 constellation at Moscow: only 2 or 3 above 5 deg at 7.5 h
     * (the glonass problem's count, itself checked by brute force) */
    const tl_problem *gl = pt_problem("glonass");
    double w[TL_MAX_PARAMS];
    pt_defaults(gl, w);
    pt_set(gl, w, "constellation", 1);
    pt_set(gl, w, "hours", 7.5);
    tl_result g;
    pt_run_ok(gl, w, NULL, &g);
    tl_series *cnt = tl_result_series(&g, "count");
    double n = tl_series_get(cnt, cnt->nrows - 1, 1);
    tl_result_free(&g);
    ck_assert(n < 4);
    double v[TL_MAX_PARAMS];
    pt_defaults(pr(), v);
    setp(v, "constellation", 1);
    setp(v, "t", 7.5);
    tl_result r;
    tl_result_init(&r);
    ck_assert(tl_problem_run(pr(), v, NULL, &r) == TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "at least 4") != NULL, "message: %s", r.message);
    tl_result_free(&r);
    /* a mask of 89 deg leaves none */
    pt_defaults(pr(), v);
    setp(v, "mask", 89);
    tl_result_init(&r);
    ck_assert(tl_problem_run(pr(), v, NULL, &r) == TL_EINFEASIBLE);
    ck_assert_msg(strstr(r.message, "0 satellites") != NULL, "message: %s", r.message);
    tl_result_free(&r);
}
END_TEST

START_TEST(bad_input_is_refused)
{
    static const char *names[] = {"sigma", "draws", "mask", "lat", "points"};
    static const double bad[] = {-1, 0, 91, 91, 100};
    for (int k = 0; k < 5; k++) {
        double v[TL_MAX_PARAMS];
        pt_defaults(pr(), v);
        setp(v, names[k], bad[k]);
        tl_result r;
        tl_result_init(&r);
        ck_assert_msg(tl_problem_run(pr(), v, NULL, &r) == TL_EINVAL, "%s accepted", names[k]);
        ck_assert_msg(strstr(r.message, names[k]) != NULL, "message: %s", r.message);
        tl_result_free(&r);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("pseudorange");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, exact_ranges_give_the_point);
    tcase_add_test(tc, dops_are_the_diagonal_of_the_inverse);
    tcase_add_test(tc, rms_error_is_sigma_pdop);
    tcase_add_test(tc, same_seed_same_noise);
    tcase_add_test(tc, fewer_than_four_refused);
    tcase_add_test(tc, bad_input_is_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
