/* Unit tests of src/engine/frames.c: every frame matrix is a proper
 * rotation; each equals the book's printed (or inventory-corrected)
 * elements written out; (1.4) against spherical unit vectors; (1.10)
 * against a numerical derivative of the (1.8) matrix. */
#include "check_tap.h"

#include "constants.h"
#include "frames.h"
#include "vecmat.h"

static void assert_rotation(double A[3][3])
{
    ck_assert_msg(tl_morth_err(A) <= 1e-14, "not orthonormal: %g", tl_morth_err(A));
    TL_ASSERT_NEAR(tl_mdet(A), 1.0, 1e-14);
}

static void assert_mat_near(double A[3][3], double B[3][3], double tol)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TL_ASSERT_NEAR(A[i][j], B[i][j], tol);
}

/* Angle grid used by several tests, rad. */
static double grid(int k)
{
    return -3.0 + 0.61 * k; /* k = 0..10 spans [-3, 3.1] */
}

START_TEST(test_all_rotations)
{
    double A[3][3];
    for (int i = 0; i <= 10; i++)
        for (int j = 0; j <= 10; j++)
            for (int k = 0; k <= 10; k += 2) {
                double a = grid(i), b = grid(j) / 2.0, c = grid(k);
                tl_rel2abs(a, A);
                assert_rotation(A);
                tl_topo2geo(b, a, A);
                assert_rotation(A);
                tl_launch2geo(b, a, c, A);
                assert_rotation(A);
                tl_ilaunch2abs(b, a, c, 0.3 * k, A);
                assert_rotation(A);
                tl_ilaunch2body(a, b, c, A);
                assert_rotation(A);
                tl_vel2body(a, c, A);
                assert_rotation(A);
            }
}
END_TEST

START_TEST(test_rel2abs)
{
    /* (1.3): the relative x axis (Greenwich meridian) is at the angle theta
     * from the vernal equinox in the absolute frame. */
    const double ex[3] = {1, 0, 0};
    double A[3][3], v[3];
    for (int k = 0; k <= 10; k++) {
        double t = grid(k);
        tl_rel2abs(t, A);
        tl_mxv(A, ex, v);
        TL_ASSERT_NEAR(v[0], cos(t), 1e-15);
        TL_ASSERT_NEAR(v[1], sin(t), 1e-15);
        TL_ASSERT_NEAR(v[2], 0.0, 0.0);
    }
}
END_TEST

START_TEST(test_topo2geo_axes)
{
    /* The columns of A_m2 are north = d(up)/d(lat), up = the radial unit
     * vector, east = d(up)/d(lon) / cos(lat), by numerical derivatives. */
    const double h = 1e-6;
    for (int i = 0; i <= 10; i++)
        for (int j = 0; j <= 10; j++) {
            double lon = grid(i), lat = 0.9 * grid(j) / 2.0, A[3][3];
            tl_topo2geo(lat, lon, A);
            double up[3] = {cos(lon) * cos(lat), sin(lon) * cos(lat), sin(lat)};
            double np[3] = {cos(lon) * cos(lat + h), sin(lon) * cos(lat + h), sin(lat + h)};
            double nm[3] = {cos(lon) * cos(lat - h), sin(lon) * cos(lat - h), sin(lat - h)};
            double ep[3] = {cos(lon + h) * cos(lat), sin(lon + h) * cos(lat), sin(lat)};
            double em[3] = {cos(lon - h) * cos(lat), sin(lon - h) * cos(lat), sin(lat)};
            for (int r = 0; r < 3; r++) {
                TL_ASSERT_NEAR(A[r][0], (np[r] - nm[r]) / (2 * h), 1e-9);
                TL_ASSERT_NEAR(A[r][1], up[r], 1e-15);
                TL_ASSERT_NEAR(A[r][2], (ep[r] - em[r]) / (2 * h) / cos(lat), 1e-9);
            }
        }
}
END_TEST

START_TEST(test_topo2geo_pos)
{
    /* A point 1000 m straight up from P is at radius r_p + 1000. */
    const double up[3] = {0, 1000.0, 0};
    double r2[3];
    tl_topo2geo_pos(TL_R_EARTH, 0.5, -2.0, up, r2);
    TL_ASSERT_NEAR(tl_vnorm(r2), TL_R_EARTH + 1000.0, 1e-8);
    TL_ASSERT_NEAR(r2[2] / tl_vnorm(r2), sin(0.5), 1e-15);
    /* At lat = lon = 0: north is +Z, east is +Y. */
    const double ne[3] = {10.0, 0.0, 20.0};
    tl_topo2geo_pos(TL_R_EARTH, 0.0, 0.0, ne, r2);
    TL_ASSERT_NEAR(r2[0], TL_R_EARTH, 1e-9);
    TL_ASSERT_NEAR(r2[1], 20.0, 1e-12);
    TL_ASSERT_NEAR(r2[2], 10.0, 1e-12);
}
END_TEST

START_TEST(test_launch_azimuth)
{
    /* (1.5): azimuth 0 sends x north, azimuth 90 deg sends x east; y is up. */
    double A[3][3], T[3][3];
    const double lat = 0.8, lon = 1.2;
    tl_topo2geo(lat, lon, T);
    tl_launch2geo(lat, lon, 0.0, A);
    for (int r = 0; r < 3; r++) {
        TL_ASSERT_NEAR(A[r][0], T[r][0], 1e-15);
        TL_ASSERT_NEAR(A[r][1], T[r][1], 1e-15);
    }
    tl_launch2geo(lat, lon, TL_PI / 2, A);
    for (int r = 0; r < 3; r++) {
        TL_ASSERT_NEAR(A[r][0], T[r][2], 1e-15);
        TL_ASSERT_NEAR(A[r][1], T[r][1], 1e-15);
    }
}
END_TEST

START_TEST(test_ilaunch2abs_rows)
{
    /* (1.6) against the inventory's corrected rows, delta = lon + theta. */
    for (int i = 0; i <= 10; i++)
        for (int k = 0; k <= 10; k++) {
            double f = grid(i) / 2.0, l = 0.7, t = 0.4, p = grid(k), d = l + t;
            double cd = cos(d), sd = sin(d), cf = cos(f), sf = sin(f), cp = cos(p), sp = sin(p);
            double W[3][3] = {
                {-cd * sf * cp - sd * sp, cd * cf, cd * sf * sp - sd * cp},
                {-sd * sf * cp + cd * sp, sd * cf, sd * sf * sp + cd * cp},
                {cf * cp, sf, -cf * sp}};
            double A[3][3];
            tl_ilaunch2abs(f, l, p, t, A);
            assert_mat_near(A, W, 1e-15);
        }
}
END_TEST

START_TEST(test_ilaunch2body_rows)
{
    /* (1.8) against the inventory's corrected rows. */
    for (int i = 0; i <= 10; i++)
        for (int j = 0; j <= 10; j++) {
            double p = grid(i), v = grid(j) / 2.0, g = 0.5 * grid(10 - i) + 0.1;
            double cp = cos(p), sp = sin(p), cv = cos(v), sv = sin(v), cg = cos(g), sg = sin(g);
            double W[3][3] = {
                {cv * cp, sv, -cv * sp},
                {sg * sp - cg * sv * cp, cv * cg, sg * cp + cg * sv * sp},
                {cg * sp + sg * sv * cp, -sg * cv, cg * cp - sg * sv * sp}};
            double A[3][3];
            tl_ilaunch2body(p, v, g, A);
            assert_mat_near(A, W, 1e-15);
        }
}
END_TEST

START_TEST(test_vel2body_printed)
{
    /* (1.12) as printed (L348). */
    for (int i = 0; i <= 10; i++) {
        double a = grid(i), b = 0.3 * grid(10 - i);
        double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
        double W[3][3] = {{ca * cb, sa, -ca * sb}, {-sa * cb, ca, sa * sb}, {sb, 0, cb}};
        double A[3][3];
        tl_vel2body(a, b, A);
        assert_mat_near(A, W, 1e-15);
    }
}
END_TEST

START_TEST(test_euler_kinematics)
{
    /* (1.10) from the rotating (1.8) matrix: dA/dt = -[omega x] A, so
     * [omega x] = -(dA/dt) A^T (central differences in time). */
    const double dt = 1e-5;
    const double a0[3] = {0.3, -0.4, 1.1}, rate[3] = {0.05, -0.02, 0.07};
    for (int k = 0; k < 20; k++) {
        double t = 3.0 * k, ang[3], Ap[3][3], Am[3][3], A[3][3];
        for (int j = 0; j < 3; j++)
            ang[j] = a0[j] + rate[j] * t;
        tl_ilaunch2body(ang[0] + rate[0] * dt, ang[1] + rate[1] * dt, ang[2] + rate[2] * dt, Ap);
        tl_ilaunch2body(ang[0] - rate[0] * dt, ang[1] - rate[1] * dt, ang[2] - rate[2] * dt, Am);
        tl_ilaunch2body(ang[0], ang[1], ang[2], A);
        double W[3][3], D[3][3], At[3][3];
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                D[r][c] = -(Ap[r][c] - Am[r][c]) / (2 * dt);
        tl_mtrans(A, At);
        tl_mxm(D, At, W);
        double om[3];
        tl_euler_rates_to_omega(ang[1], ang[2], rate, om);
        TL_ASSERT_NEAR(om[0], W[2][1], 1e-9);
        TL_ASSERT_NEAR(om[1], W[0][2], 1e-9);
        TL_ASSERT_NEAR(om[2], W[1][0], 1e-9);
        /* (1.11) inverts (1.10). */
        double back[3];
        ck_assert_int_eq(tl_omega_to_euler_rates(ang[1], ang[2], om, back), TL_OK);
        for (int j = 0; j < 3; j++)
            TL_ASSERT_NEAR(back[j], rate[j], 1e-15);
    }
    double om[3] = {0.1, 0.2, 0.3}, r[3];
    ck_assert_int_eq(tl_omega_to_euler_rates(TL_PI / 2, 0.2, om, r), TL_EINFEASIBLE);
}
END_TEST

START_TEST(test_latlon_2_54)
{
    /* (2.54) with the book's piecewise arctangent, quadrant by quadrant. */
    const double X[4] = {3.0, -3.0, -3.0, 3.0}, Y[4] = {2.0, 2.0, -2.0, -2.0};
    for (int q = 0; q < 4; q++) {
        double xyz[3] = {X[q], Y[q], 1.5}, lat, lon;
        tl_latlon_from_xyz(xyz, &lat, &lon);
        double want = atan(Y[q] / X[q]);
        if (X[q] < 0 && Y[q] > 0) want += TL_PI;
        if (X[q] < 0 && Y[q] < 0) want -= TL_PI;
        TL_ASSERT_NEAR(lon, want, 1e-15);
        TL_ASSERT_NEAR(lat, atan(1.5 / sqrt(13.0)), 1e-15);
    }
    double pole[3] = {0, 0, -7.0}, lat, lon;
    tl_latlon_from_xyz(pole, &lat, &lon);
    TL_ASSERT_NEAR(lat, -TL_PI / 2, 0.0);
    double yaxis[3] = {0, 5.0, 0};
    tl_latlon_from_xyz(yaxis, &lat, &lon);
    TL_ASSERT_NEAR(lon, TL_PI / 2, 0.0);
    TL_ASSERT_NEAR(lat, 0.0, 0.0);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("frames");
    TCase *tc = tcase_create("frames");
    tcase_add_test(tc, test_all_rotations);
    tcase_add_test(tc, test_rel2abs);
    tcase_add_test(tc, test_topo2geo_axes);
    tcase_add_test(tc, test_topo2geo_pos);
    tcase_add_test(tc, test_launch_azimuth);
    tcase_add_test(tc, test_ilaunch2abs_rows);
    tcase_add_test(tc, test_ilaunch2body_rows);
    tcase_add_test(tc, test_vel2body_printed);
    tcase_add_test(tc, test_euler_kinematics);
    tcase_add_test(tc, test_latlon_2_54);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
