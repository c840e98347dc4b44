/* Unit tests of src/engine/geodetic.c: (1.20) against the ellipsoid's
 * geometry (the surface equation and its normal), round trips over a
 * grid to 1 mm, the book's relaxed iteration (3.70). */
#include "check_tap.h"

#include "constants.h"
#include "geodetic.h"
#include "vecmat.h"

static const double lats_deg[] = {-90.0, -89.9999999, -89.99, -77.5, -75.0, -45.0, -44.9,
                                  -10.0, 0.0, 1e-7, 30.0, 45.1, 60.0, 77.0, 85.0, 89.999,
                                  89.9999999, 90.0};
static const double lons_deg[] = {-180.0, -135.0, -90.0, -1e-6, 0.0, 45.0, 90.0, 179.9, 180.0};
static const double heights[] = {-1000.0, 0.0, 0.001, 1000.0, 1e5, 1e6, 2e7, 4e7};

#define N_OF(a) (sizeof (a) / sizeof (a)[0])

START_TEST(test_known_points)
{
    double xyz[3];
    tl_geodetic_to_xyz(0.0, 0.0, 0.0, xyz);
    TL_ASSERT_NEAR(xyz[0], TL_WGS84_A, 1e-9);
    TL_ASSERT_NEAR(xyz[1], 0.0, 0.0);
    TL_ASSERT_NEAR(xyz[2], 0.0, 0.0);
    tl_geodetic_to_xyz(TL_PI / 2, 0.3, 0.0, xyz);
    /* Published WGS-84 b = 6356752.3142 m.  The book prints the flattening
     * as 1/298.257563 (L450), WGS-84 defines 1/298.257223563: b differs
     * by 24 mm, hence the tolerance. */
    double b = TL_WGS84_A * (1.0 - TL_WGS84_F);
    TL_ASSERT_NEAR(b, 6356752.3142, 0.03);
    TL_ASSERT_NEAR(tl_wgs84_b(), b, 1e-9);
    TL_ASSERT_NEAR(xyz[2], b, 1e-8);
    TL_ASSERT_NEAR(hypot(xyz[0], xyz[1]), 0.0, 1e-9);
    tl_geodetic_to_xyz(-TL_PI / 2, 0.0, 500.0, xyz);
    TL_ASSERT_NEAR(xyz[2], -(b + 500.0), 1e-8);
    tl_geodetic_to_xyz(0.0, TL_PI / 2, 100.0, xyz);
    TL_ASSERT_NEAR(xyz[1], TL_WGS84_A + 100.0, 1e-8);
    /* Published WGS-84 first eccentricity squared (same flattening note). */
    TL_ASSERT_NEAR(tl_wgs84_e2(), 6.69437999014e-3, 1e-8);
    TL_ASSERT_NEAR(tl_wgs84_e2(), 2 * TL_WGS84_F - TL_WGS84_F * TL_WGS84_F, 1e-18);
}
END_TEST

START_TEST(test_on_ellipsoid_and_normal)
{
    /* H = 0 lies on X^2/a^2 + Y^2/a^2 + Z^2/b^2 = 1; moving by H goes
     * along the ellipsoid normal (X/a^2, Y/a^2, Z/b^2). */
    const double a = TL_WGS84_A, b = TL_WGS84_A * (1.0 - TL_WGS84_F);
    for (size_t i = 0; i < N_OF(lats_deg); i++)
        for (size_t j = 0; j < N_OF(lons_deg); j++) {
            double lat = lats_deg[i] * TL_DEG2RAD, lon = lons_deg[j] * TL_DEG2RAD;
            double s[3], u[3], d[3], n[3];
            tl_geodetic_to_xyz(lat, lon, 0.0, s);
            TL_ASSERT_NEAR((s[0] * s[0] + s[1] * s[1]) / (a * a) + s[2] * s[2] / (b * b), 1.0, 1e-15);
            tl_geodetic_to_xyz(lat, lon, 12345.0, u);
            tl_vsub(u, s, d);
            TL_ASSERT_NEAR(tl_vnorm(d), 12345.0, 1e-8);
            tl_vset(s[0] / (a * a), s[1] / (a * a), s[2] / (b * b), n);
            tl_vunit(n, n);
            TL_ASSERT_NEAR(tl_vdot(d, n) / 12345.0, 1.0, 1e-12);
            tl_vcross(d, n, n);
            TL_ASSERT_NEAR(tl_vnorm(n) / 12345.0, 0.0, 1e-12);
        }
}
END_TEST

START_TEST(test_round_trip_exact)
{
    for (size_t i = 0; i < N_OF(lats_deg); i++)
        for (size_t j = 0; j < N_OF(lons_deg); j++)
            for (size_t k = 0; k < N_OF(heights); k++) {
                double lat = lats_deg[i] * TL_DEG2RAD, lon = lons_deg[j] * TL_DEG2RAD;
                double h = heights[k], xyz[3], back[3], la, lo, hh;
                tl_geodetic_to_xyz(lat, lon, h, xyz);
                ck_assert_int_eq(tl_xyz_to_geodetic(xyz, &la, &lo, &hh), TL_OK);
                TL_ASSERT_NEAR(hh, h, 1e-3);
                TL_ASSERT_NEAR(la, lat, 1e-3 / (TL_WGS84_A + h));
                tl_geodetic_to_xyz(la, lo, hh, back);
                tl_vsub(back, xyz, back);
                TL_ASSERT_NEAR(tl_vnorm(back), 0.0, 1e-3);
                ck_assert(la >= -TL_PI / 2 && la <= TL_PI / 2);
                ck_assert(lo > -TL_PI - 1e-15 && lo <= TL_PI);
            }
}
END_TEST

START_TEST(test_axis_and_centre)
{
    double la, lo, h;
    const double np[3] = {0, 0, 7e6}, sp[3] = {0, 0, -6e6}, c[3] = {0, 0, 0};
    double b = TL_WGS84_A * (1.0 - TL_WGS84_F);
    ck_assert_int_eq(tl_xyz_to_geodetic(np, &la, &lo, &h), TL_OK);
    TL_ASSERT_NEAR(la, TL_PI / 2, 0.0);
    TL_ASSERT_NEAR(h, 7e6 - b, 1e-9);
    ck_assert_int_eq(tl_xyz_to_geodetic(sp, &la, &lo, &h), TL_OK);
    TL_ASSERT_NEAR(la, -TL_PI / 2, 0.0);
    TL_ASSERT_NEAR(h, 6e6 - b, 1e-9);
    ck_assert_int_eq(tl_xyz_to_geodetic(c, &la, &lo, &h), TL_OK);
    TL_ASSERT_NEAR(h, -TL_WGS84_A, 0.0);
    const double bad[3] = {NAN, 0, 0};
    ck_assert_int_eq(tl_xyz_to_geodetic(bad, &la, &lo, &h), TL_EINVAL);
}
END_TEST

START_TEST(test_book_method)
{
    /* (3.70), gamma = 0.1: converges over the grid, including near the
     * poles and at sin(lon) = 0 where the printed H row is singular.
     * The printed form alone diverges above 77 deg (geodetic.c, note 2);
     * the grid has 85, 89.999 and 89.9999999 deg to hold the mirror form
     * to the same 1 mm.  The error is about 9 times the last step. */
    for (size_t i = 0; i < N_OF(lats_deg); i++)
        for (size_t j = 0; j < N_OF(lons_deg); j++)
            for (size_t k = 0; k < N_OF(heights); k++) {
                double lat = lats_deg[i] * TL_DEG2RAD, lon = lons_deg[j] * TL_DEG2RAD;
                double h = heights[k], xyz[3], la, lo, hh;
                int it = 0;
                tl_geodetic_to_xyz(lat, lon, h, xyz);
                ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 1e-14, 1e-5, 5000,
                                                         &la, &lo, &hh, &it), TL_OK);
                ck_assert_int_gt(it, 1);
                TL_ASSERT_NEAR(hh, h, 1e-3);
                TL_ASSERT_NEAR(la, lat, 1e-3 / (TL_WGS84_A + h));
                if (fabs(lats_deg[i]) < 90.0)
                    TL_ASSERT_NEAR(remainder(lo - lon, TL_TWO_PI), 0.0, 1e-15);
            }
}
END_TEST

START_TEST(test_book_method_gamma1)
{
    /* Without relaxation (gamma = 1) the iteration converges too, faster. */
    double xyz[3], la, lo, hh;
    int it1, it01;
    tl_geodetic_to_xyz(0.7, 0.2, 400e3, xyz);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 1.0, 1e-13, 1e-6, 1000, &la, &lo, &hh, &it1), TL_OK);
    TL_ASSERT_NEAR(hh, 400e3, 1e-5);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 1e-13, 1e-6, 5000, &la, &lo, &hh, &it01), TL_OK);
    ck_assert_int_lt(it1, it01);
}
END_TEST

START_TEST(test_book_method_errors)
{
    double xyz[3], la, lo, hh;
    int it = 0;
    tl_geodetic_to_xyz(0.7, 0.2, 400e3, xyz);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 1e-12, 1e-4, 3, &la, &lo, &hh, &it), TL_ENOCONV);
    ck_assert_int_eq(it, 3);
    ck_assert(isfinite(la) && isfinite(hh));
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.0, 1e-12, 1e-4, 100, &la, &lo, &hh, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 1.5, 1e-12, 1e-4, 100, &la, &lo, &hh, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 0.0, 1e-4, 100, &la, &lo, &hh, NULL), TL_EINVAL);
    ck_assert_int_eq(tl_xyz_to_geodetic_book(xyz, 0.1, 1e-12, 1e-4, 0, &la, &lo, &hh, NULL), TL_EINVAL);
    const double c[3] = {0, 0, 0};
    ck_assert_int_eq(tl_xyz_to_geodetic_book(c, 0.1, 1e-12, 1e-4, 100, &la, &lo, &hh, NULL), TL_EINVAL);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("geodetic");
    TCase *tc = tcase_create("geodetic");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_known_points);
    tcase_add_test(tc, test_on_ellipsoid_and_normal);
    tcase_add_test(tc, test_round_trip_exact);
    tcase_add_test(tc, test_axis_and_centre);
    tcase_add_test(tc, test_book_method);
    tcase_add_test(tc, test_book_method_gamma1);
    tcase_add_test(tc, test_book_method_errors);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
