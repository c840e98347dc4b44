/* Unit tests of src/engine/atmosphere.c and src/engine/gravity.c against
 * independent truth: properties of the exponential law, the ISA speed of
 * sound, minus the numerical gradient of the potential (1.23) (the check
 * of the corrected sign in (1.22)), and the WGS-84 normal gravity. */
#include "check_tap.h"

#include "atmosphere.h"
#include "constants.h"
#include "gravity.h"
#include "vecmat.h"

START_TEST(test_density)
{
    TL_ASSERT_NEAR(tl_atm_density(0.0), 1.225, 0.0);
    TL_ASSERT_NEAR(tl_atm_density(7100.0), 1.225 / exp(1.0), 1e-15);
    TL_ASSERT_NEAR(tl_atm_density(7100.0 * log(2.0)), 1.225 / 2, 1e-15);
    /* exp law: rho(a + b) rho(0) = rho(a) rho(b). */
    TL_ASSERT_NEAR(tl_atm_density(30e3) * tl_atm_density(0.0),
                   tl_atm_density(12e3) * tl_atm_density(18e3), 1e-17);
    ck_assert(tl_atm_density(120e3) < 1e-7);
}
END_TEST

START_TEST(test_q_and_sound)
{
    TL_ASSERT_NEAR(tl_dynamic_pressure(1.225, 100.0), 6125.0, 1e-9);
    /* ISA sea level: 340.294 m/s at 288.15 K; inventory: 340.3 m/s. */
    TL_ASSERT_NEAR(tl_speed_of_sound(288.15), 340.294, 0.01);
    TL_ASSERT_NEAR(tl_mach(340.294, 288.15), 1.0, 1e-4);
    ck_assert(isnan(tl_speed_of_sound(0.0)));
    ck_assert(isnan(tl_speed_of_sound(-5.0)));
}
END_TEST

START_TEST(test_central)
{
    const double r[3] = {3e6, -4e6, 5e6};
    double g[3], rn = tl_vnorm(r);
    tl_grav_central(r, TL_MU_EARTH, g);
    TL_ASSERT_NEAR(tl_vnorm(g), TL_MU_EARTH / (rn * rn), 1e-12);
    TL_ASSERT_NEAR(tl_vdot(g, r) / (tl_vnorm(g) * rn), -1.0, 1e-15);
    TL_ASSERT_NEAR(tl_grav_central_mag(rn, TL_MU_EARTH), TL_MU_EARTH / (rn * rn), 0.0);
    TL_ASSERT_NEAR(tl_grav_central_potential(rn, TL_MU_EARTH), -TL_MU_EARTH / rn, 0.0);
}
END_TEST

START_TEST(test_height_law)
{
    TL_ASSERT_NEAR(tl_grav_height(0.0), TL_G0, 0.0);
    TL_ASSERT_NEAR(tl_grav_height(TL_R_EARTH), TL_G0 / 4, 1e-15);
    /* g0 R^2 is the book's mu to 0.2 %. */
    TL_ASSERT_NEAR(TL_G0 * TL_R_EARTH * TL_R_EARTH / TL_MU_EARTH, 1.0, 2e-3);
}
END_TEST

START_TEST(test_ellipsoid_reduces_to_central)
{
    tl_gravity_field f = {TL_MU_EARTH, 0.0, 0.0};
    for (int k = -5; k <= 5; k++) {
        double r[3] = {7e6 * cos(0.3 * k), 1e6, 7e6 * sin(0.3 * k)}, g1[3], g2[3], gr, gw;
        double rn = tl_vnorm(r);
        tl_grav_ellipsoid(&f, rn, r[2] / rn, &gr, &gw);
        TL_ASSERT_NEAR(gr, -TL_MU_EARTH / (rn * rn), 1e-14);
        TL_ASSERT_NEAR(gw, 0.0, 0.0);
        tl_grav_central(r, TL_MU_EARTH, g1);
        tl_grav_ellipsoid_vec(&f, r, g2);
        for (int i = 0; i < 3; i++)
            TL_ASSERT_NEAR(g2[i], g1[i], 1e-14);
        TL_ASSERT_NEAR(tl_grav_potential(&f, rn, r[2] / rn), -TL_MU_EARTH / rn, 1e-7);
    }
}
END_TEST

/* Potential (1.23) as a function of Cartesian position, plus the
 * centrifugal potential -omega^2 (x^2 + y^2)/2 of a rotating frame. */
static double pot_xyz(const tl_gravity_field *f, double omega, const double r[3])
{
    double rn = tl_vnorm(r);
    return tl_grav_potential(f, rn, r[2] / rn) - 0.5 * omega * omega * (r[0] * r[0] + r[1] * r[1]);
}

static void minus_num_grad(const tl_gravity_field *f, double omega, const double r[3], double g[3])
{
    const double h = 10.0;
    for (int i = 0; i < 3; i++) {
        double rp[3] = {r[0], r[1], r[2]}, rm[3] = {r[0], r[1], r[2]};
        rp[i] += h;
        rm[i] -= h;
        g[i] = -(pot_xyz(f, omega, rp) - pot_xyz(f, omega, rm)) / (2 * h);
    }
}

START_TEST(test_ellipsoid_is_minus_grad_potential)
{
    /* The book's field, and one with mu2, mu4 enlarged 100 times so the
     * zonal terms dominate the rounding of the differences. */
    tl_gravity_field fields[2] = {tl_gravity_field_book(),
                                  {TL_GRAV_MU0, 100 * TL_GRAV_MU2, 100 * TL_GRAV_MU4}};
    for (int fi = 0; fi < 2; fi++)
        for (int ilat = -9; ilat <= 9; ilat++)
            for (int ir = 0; ir < 3; ir++) {
                double lat = ilat * 10.0 * TL_DEG2RAD * 0.999, lon = 0.4 * ilat;
                double rn = 6.36e6 + 4e6 * ir;
                double r[3] = {rn * cos(lat) * cos(lon), rn * cos(lat) * sin(lon), rn * sin(lat)};
                double g[3], w[3];
                tl_grav_ellipsoid_vec(&fields[fi], r, g);
                minus_num_grad(&fields[fi], 0.0, r, w);
                for (int i = 0; i < 3; i++)
                    TL_ASSERT_NEAR(g[i], w[i], 2e-8);
            }
}
END_TEST

START_TEST(test_ocr_sign_is_rejected)
{
    /* The same gradient check rejects the sign printed in the OCR,
     * g_r = ... - (3 mu2/(2 r^4))(1 - 5 s^2): the check is decisive. */
    tl_gravity_field f = tl_gravity_field_book();
    double lat = 0.3, rn = TL_WGS84_A, s = sin(lat);
    double r[3] = {rn * cos(lat), 0.0, rn * s}, gr, gw, w[3];
    tl_grav_ellipsoid(&f, rn, s, &gr, &gw);
    double gr_ocr = gr - 2.0 * 1.5 * f.mu2 / pow(rn, 4) * (1.0 - 5.0 * s * s);
    minus_num_grad(&f, 0.0, r, w);
    double radial_want = (w[0] * cos(lat) + w[2] * s) - gw * s; /* w.e_r - g_w e_z.e_r */
    TL_ASSERT_NEAR(gr, radial_want, 2e-8);
    ck_assert(fabs(gr_ocr - radial_want) > 1e-2);
}
END_TEST

START_TEST(test_rotating_is_minus_grad)
{
    /* (1.24): gravity plus centrifugal is -grad(Pi - omega^2 (x^2+y^2)/2). */
    tl_gravity_field f = tl_gravity_field_book();
    for (int ilat = -8; ilat <= 8; ilat++) {
        double lat = ilat * 10.0 * TL_DEG2RAD, rn = 6.5e6;
        double r[3] = {rn * cos(lat), 0.0, rn * sin(lat)}, gr, gw, w[3];
        tl_grav_rotating(&f, TL_OMEGA_EARTH, rn, sin(lat), &gr, &gw);
        minus_num_grad(&f, TL_OMEGA_EARTH, r, w);
        TL_ASSERT_NEAR(gr * cos(lat), w[0], 2e-8);
        TL_ASSERT_NEAR(gr * sin(lat) + gw, w[2], 2e-8);
    }
}
END_TEST

START_TEST(test_normal_gravity)
{
    /* WGS-84 normal gravity (Somigliana): 9.7803253359 m/s^2 at the
     * equator, 9.8321849378 at the poles.  The J2, J4 series of (1.22) with
     * the centrifugal term (1.24) reproduces them to 1e-4 m/s^2. */
    tl_gravity_field f = tl_gravity_field_book();
    double gr, gw;
    tl_grav_rotating(&f, TL_OMEGA_EARTH, TL_WGS84_A, 0.0, &gr, &gw);
    TL_ASSERT_NEAR(-gr, 9.7803253359, 1e-4);
    TL_ASSERT_NEAR(gw, 0.0, 0.0);
    double b = TL_WGS84_A * (1.0 - TL_WGS84_F);
    tl_grav_rotating(&f, TL_OMEGA_EARTH, b, 1.0, &gr, &gw);
    TL_ASSERT_NEAR(-(gr + gw), 9.8321849378, 1e-4);
}
END_TEST

START_TEST(test_coriolis)
{
    const double v[3] = {100.0, -250.0, 30.0};
    double w[3];
    tl_coriolis(TL_OMEGA_EARTH, v, w);
    TL_ASSERT_NEAR(w[0], 2 * TL_OMEGA_EARTH * 250.0, 1e-15);
    TL_ASSERT_NEAR(w[1], 2 * TL_OMEGA_EARTH * 100.0, 1e-15);
    TL_ASSERT_NEAR(w[2], 0.0, 0.0);
    /* Perpendicular to the velocity and to the axis. */
    TL_ASSERT_NEAR(tl_vdot(w, v), 0.0, 1e-12);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("atmosphere_gravity");
    TCase *tc = tcase_create("atmosphere_gravity");
    tcase_add_test(tc, test_density);
    tcase_add_test(tc, test_q_and_sound);
    tcase_add_test(tc, test_central);
    tcase_add_test(tc, test_height_law);
    tcase_add_test(tc, test_ellipsoid_reduces_to_central);
    tcase_add_test(tc, test_ellipsoid_is_minus_grad_potential);
    tcase_add_test(tc, test_ocr_sign_is_rejected);
    tcase_add_test(tc, test_rotating_is_minus_grad);
    tcase_add_test(tc, test_normal_gravity);
    tcase_add_test(tc, test_coriolis);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
