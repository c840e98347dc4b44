/* Unit tests of src/engine/sidereal.c: (1.14) against an independent
 * integer algorithm, (1.15) against published values of GMST. */
#include "check_tap.h"

#include <string.h>

#include "constants.h"
#include "sidereal.h"

/* Julian day number at noon, Fliegel & Van Flandern (1968), an algorithm
 * independent of (1.14); JD at 0h UT is JDN - 0.5. */
static long jdn_fvf(long y, long m, long d)
{
    long a = (m - 14) / 12;
    return (1461 * (y + 4800 + a)) / 4 + (367 * (m - 2 - 12 * a)) / 12
         - (3 * ((y + 4900 + a) / 100)) / 4 + d - 32075;
}

START_TEST(test_jd_known)
{
    double jd;
    ck_assert_int_eq(tl_julian_date0(2007, 1, 1, &jd, NULL), TL_OK);
    TL_ASSERT_NEAR(jd, 2454101.5, 0.0); /* inventory 1.2, (1.14) check */
    ck_assert_int_eq(tl_julian_date0(2000, 1, 1, &jd, NULL), TL_OK);
    TL_ASSERT_NEAR(jd, 2451544.5, 0.0); /* J2000.0 is 2451545.0 at 12h */
}
END_TEST

START_TEST(test_jd_against_fvf)
{
    for (int y = 2000; y <= 2450; y++)
        for (int m = 1; m <= 12; m++)
            for (int d = 1; d <= tl_days_in_month(y, m); d += 3) {
                double jd;
                ck_assert_int_eq(tl_julian_date0(y, m, d, &jd, NULL), TL_OK);
                TL_ASSERT_NEAR(jd, (double)jdn_fvf(y, m, d) - 0.5, 0.0);
            }
}
END_TEST

START_TEST(test_day_of_year)
{
    int doy;
    ck_assert_int_eq(tl_day_of_year(2000, 12, 31, &doy, NULL), TL_OK);
    ck_assert_int_eq(doy, 366);
    ck_assert_int_eq(tl_day_of_year(2001, 12, 31, &doy, NULL), TL_OK);
    ck_assert_int_eq(doy, 365);
    ck_assert_int_eq(tl_day_of_year(2004, 3, 1, &doy, NULL), TL_OK);
    ck_assert_int_eq(doy, 61);
    ck_assert_int_eq(tl_day_of_year(2100, 3, 1, &doy, NULL), TL_OK);
    ck_assert_int_eq(doy, 60);
    ck_assert_int_eq(tl_day_of_year(2007, 1, 1, &doy, NULL), TL_OK);
    ck_assert_int_eq(doy, 1);
}
END_TEST

START_TEST(test_invalid_dates)
{
    tl_error err;
    double jd;
    ck_assert_int_eq(tl_julian_date0(2001, 2, 29, &jd, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "day = 29"));
    ck_assert_ptr_nonnull(strstr(err.msg, "1..28"));
    ck_assert_int_eq(tl_julian_date0(2000, 2, 29, &jd, &err), TL_OK); /* 400 rule */
    ck_assert_int_eq(tl_julian_date0(2100, 2, 29, &jd, &err), TL_EINVAL);
    ck_assert_int_eq(tl_julian_date0(2024, 4, 31, &jd, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "1..30"));
    ck_assert_int_eq(tl_julian_date0(2024, 13, 1, &jd, &err), TL_EINVAL);
    ck_assert_int_eq(err.code, TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "month = 13"));
    ck_assert_ptr_nonnull(strstr(err.msg, "1..12"));
    ck_assert_int_eq(tl_julian_date0(2024, 0, 1, &jd, &err), TL_EINVAL);
    ck_assert_int_eq(tl_julian_date0(2024, 1, 0, &jd, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "day = 0"));
    ck_assert_int_eq(tl_julian_date0(1999, 12, 31, &jd, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "year = 1999"));
    ck_assert_ptr_nonnull(strstr(err.msg, "2000"));
    ck_assert_int_eq(tl_julian_date0(2024, 1, 1, &jd, NULL), TL_OK);
    ck_assert_int_eq(tl_julian_date0(2024, 1, 32, &jd, NULL), TL_EINVAL);
    double S;
    ck_assert_int_eq(tl_gmst_date(2024, 1, 1, 86400.0, &S, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "86400"));
    ck_assert_int_eq(tl_gmst_date(2024, 1, 1, NAN, &S, &err), TL_EINVAL);
}
END_TEST

START_TEST(test_gmst_j2000)
{
    /* GMST at 2000-01-01 0h UT = 6h39m52.27s (to 0.01 s). */
    double jd;
    ck_assert_int_eq(tl_julian_date0(2000, 1, 1, &jd, NULL), TL_OK);
    double S0 = tl_gmst0(tl_julian_centuries(jd));
    TL_ASSERT_NEAR(S0, 6 * 3600.0 + 39 * 60.0 + 52.27, 0.01);
    /* At J2000.0 (12h UT) GMST = 18h41m50.54841s by the IAU 1982 definition. */
    double S;
    ck_assert_int_eq(tl_gmst_date(2000, 1, 1, 43200.0, &S, NULL), TL_OK);
    TL_ASSERT_NEAR(S, 18 * 3600.0 + 41 * 60.0 + 50.54841, 1e-4);
}
END_TEST

START_TEST(test_gmst_daily_gain)
{
    /* A mean solar day is longer than a sidereal one by 86400 (r - 1) s,
     * r = 1.00273790935: S0 gains 236.555 s a day. */
    for (int d = 1; d < 28; d++) {
        double j1, j2;
        ck_assert_int_eq(tl_julian_date0(2030, 5, d, &j1, NULL), TL_OK);
        ck_assert_int_eq(tl_julian_date0(2030, 5, d + 1, &j2, NULL), TL_OK);
        double g = tl_wrap_day(tl_gmst0(tl_julian_centuries(j2)) - tl_gmst0(tl_julian_centuries(j1)));
        TL_ASSERT_NEAR(g, 86400.0 * 0.00273790935, 1e-3);
    }
    /* S at 24h UT of a day equals S0 of the next day (continuity). */
    double j1, j2;
    ck_assert_int_eq(tl_julian_date0(2030, 5, 1, &j1, NULL), TL_OK);
    ck_assert_int_eq(tl_julian_date0(2030, 5, 2, &j2, NULL), TL_OK);
    TL_ASSERT_NEAR(tl_gmst(tl_gmst0(tl_julian_centuries(j1)), 86400.0),
                   tl_gmst0(tl_julian_centuries(j2)), 2e-3);
}
END_TEST

START_TEST(test_ranges_and_angle)
{
    for (int k = -50; k <= 50; k++) {
        double S = tl_gmst0(0.37 * k);
        ck_assert(S >= 0.0 && S < 86400.0);
    }
    TL_ASSERT_NEAR(tl_wrap_day(-1.0), 86399.0, 1e-9);
    TL_ASSERT_NEAR(tl_wrap_day(86400.0), 0.0, 0.0);
    TL_ASSERT_NEAR(tl_wrap_day(-1e-20), 0.0, 0.0);
    TL_ASSERT_NEAR(tl_sidereal_angle(6 * 3600.0), TL_PI / 2, 1e-15);
}
END_TEST

START_TEST(test_hms)
{
    int h, m;
    double s;
    char buf[32];
    tl_hms_split(23992.27, 2, &h, &m, &s);
    ck_assert_int_eq(h, 6);
    ck_assert_int_eq(m, 39);
    TL_ASSERT_NEAR(s, 52.27, 1e-9);
    ck_assert_str_eq(tl_hms_format(23992.2707, 2, buf, sizeof buf), "6h39m52.27s");
    /* Rounding carries into minutes and hours, never shows 60 s. */
    ck_assert_str_eq(tl_hms_format(3599.999, 2, buf, sizeof buf), "1h00m00.00s");
    ck_assert_str_eq(tl_hms_format(86399.9999, 2, buf, sizeof buf), "0h00m00.00s");
    ck_assert_str_eq(tl_hms_format(67310.54841, 0, buf, sizeof buf), "18h41m51s");
    ck_assert_str_eq(tl_hms_format(67310.54841, 5, buf, sizeof buf), "18h41m50.54841s");
    ck_assert_str_eq(tl_hms_format(65.0, 1, buf, sizeof buf), "0h01m05.0s");
    ck_assert_str_eq(tl_hms_format(-1.0, 0, buf, sizeof buf), "23h59m59s");
    tl_hms_format(100.0, 2, buf, 4); /* truncated, terminated */
    ck_assert_int_eq((int)strlen(buf), 3);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("sidereal");
    TCase *tc = tcase_create("sidereal");
    tcase_add_test(tc, test_jd_known);
    tcase_add_test(tc, test_jd_against_fvf);
    tcase_add_test(tc, test_day_of_year);
    tcase_add_test(tc, test_invalid_dates);
    tcase_add_test(tc, test_gmst_j2000);
    tcase_add_test(tc, test_gmst_daily_gain);
    tcase_add_test(tc, test_ranges_and_angle);
    tcase_add_test(tc, test_hms);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
