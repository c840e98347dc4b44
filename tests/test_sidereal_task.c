/* sidereal (task 1.4) against independent truth: the Julian date by the
 * integer algorithm of Fliegel and Van Flandern (1968), GMST by Meeus,
 * Astronomical Algorithms (1998) eq. (12.4), a direct function of the JD at
 * any UT (not the book's S0 + ratio t), and the published value at
 * 2000-01-01 0h UT, GMST = 6h39m52.2707s (Astronomical Almanac). */
#include "check_tap.h"

#include <string.h>

#include "problem_test.h"

static const tl_problem *sid(void)
{
    return pt_problem("sidereal");
}

static void values(double *v, double y, double mo, double d, double h, double mi, double s)
{
    double w[6] = {y, mo, d, h, mi, s};
    const char *names[6] = {"year", "month", "day", "ut_h", "ut_min", "ut_s"};
    pt_defaults(sid(), v);
    for (int k = 0; k < 6; k++)
        pt_set(sid(), v, names[k], w[k]);
}

static double sval(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

static void run_ok(const double *v, tl_result *r)
{
    pt_run_ok(sid(), v, NULL, r);
}

/* Fliegel & Van Flandern: Julian day number at noon, integer arithmetic. */
static double jd0_fvf(long y, long m, long d)
{
    long a = (m - 14) / 12;
    long jdn = (1461 * (y + 4800 + a)) / 4 + (367 * (m - 2 - 12 * a)) / 12 -
               (3 * ((y + 4900 + a) / 100)) / 4 + d - 32075;
    return (double)jdn - 0.5;
}

/* Meeus (12.4): GMST in degrees at the instant JD (UT). */
static double gmst_meeus_s(double jd)
{
    double T = (jd - 2451545.0) / 36525.0;
    double deg = 280.46061837 + 360.98564736629 * (jd - 2451545.0) + 0.000387933 * T * T -
                 T * T * T / 38710000.0;
    deg = fmod(deg, 360.0);
    if (deg < 0)
        deg += 360.0;
    return deg / 15.0 * 3600.0;
}

START_TEST(j2000_published_value)
{
    double v[TL_MAX_PARAMS];
    values(v, 2000, 1, 1, 0, 0, 0);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "JD"), 2451544.5, 0);
    TL_ASSERT_NEAR(sval(&r, "T"), -0.5 / 36525.0, 1e-15);
    TL_ASSERT_NEAR(sval(&r, "S0_s"), 6 * 3600 + 39 * 60 + 52.2707, 0.0005);
    TL_ASSERT_NEAR(sval(&r, "S0_h"), 6 * 3600.0, 0); /* components in SI seconds */
    TL_ASSERT_NEAR(sval(&r, "S0_m"), 39 * 60.0, 0);
    TL_ASSERT_NEAR(sval(&r, "S0_sec"), 52.27, 1e-9);
    TL_ASSERT_NEAR(sval(&r, "S_s"), sval(&r, "S0_s"), 0);
    /* the same value shown in hours and degrees: 15 deg per hour */
    const tl_summary_item *h = tl_result_find(&r, "S0_hours");
    const tl_summary_item *d = tl_result_find(&r, "S0_deg");
    TL_ASSERT_NEAR(h->value / h->scale, 23992.2707 / 3600, 1e-6);
    TL_ASSERT_NEAR(d->value / d->scale, 23992.2707 / 3600 * 15, 1e-5);
    tl_result_free(&r);
}
END_TEST

static const int dates[][6] = {
    {2000, 2, 29, 0, 0, 0},   {2000, 12, 31, 23, 59, 59}, {2007, 1, 1, 0, 0, 0},
    {2010, 6, 15, 12, 34, 56}, {2024, 2, 29, 6, 0, 30},   {2031, 11, 7, 18, 45, 0},
    {2099, 12, 31, 0, 0, 0},  {2100, 3, 1, 3, 0, 0},
};

START_TEST(dates_against_fliegel_van_flandern_and_meeus)
{
    const int *w = dates[_i];
    double v[TL_MAX_PARAMS];
    values(v, w[0], w[1], w[2], w[3], w[4], w[5] + 0.25);
    tl_result r;
    run_ok(v, &r);
    double jd0 = jd0_fvf(w[0], w[1], w[2]);
    TL_ASSERT_NEAR(sval(&r, "JD"), jd0, 0);
    double t = w[3] * 3600.0 + w[4] * 60.0 + w[5] + 0.25;
    TL_ASSERT_NEAR(sval(&r, "t_ut"), t, 1e-9);
    TL_ASSERT_NEAR(sval(&r, "S0_s"), gmst_meeus_s(jd0), 0.001);
    double S = sval(&r, "S_s"), want = gmst_meeus_s(jd0 + t / 86400.0);
    TL_ASSERT_NEAR(remainder(S - want, 86400.0), 0.0, 0.002);
    ck_assert(S >= 0 && S < 86400);
    /* the h:m:s components add up to S (rounded to 0.01 s) */
    double sum = sval(&r, "S_h") + sval(&r, "S_m") + sval(&r, "S_sec");
    TL_ASSERT_NEAR(remainder(sum - S, 86400.0), 0.0, 0.0051);
    ck_assert(sval(&r, "S_sec") < 60.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(known_jd)
{
    /* 1 Jan 2007 0h UT: JD 2454101.5 (the inventory's check of (1.14)) */
    double v[TL_MAX_PARAMS];
    values(v, 2007, 1, 1, 0, 0, 0);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "JD"), 2454101.5, 0);
    tl_result_free(&r);
}
END_TEST

/* The IAU 1982 GMST at 0h UT (Aoki et al. 1982), in seconds, reduced to
 * [0, 86400): the formula the book's (1.15) prints with scrambled digits. */
static double gmst0_iau1982_s(double jd0)
{
    double T = (jd0 - 2451545.0) / 36525.0;
    double s = 24110.54841 + 8640184.812866 * T + 0.093104 * T * T - 6.2e-6 * T * T * T;
    s = fmod(s, 86400.0);
    return s < 0 ? s + 86400.0 : s;
}

START_TEST(task_1_4_by_its_preset)
{
    /* 1 January 2007, 12:30:00 UT */
    double v[TL_MAX_PARAMS];
    pt_task(sid(), "1.4", v);
    tl_result r;
    run_ok(v, &r);
    double jd0 = 2454101.5; /* the inventory's check of (1.14) */
    TL_ASSERT_NEAR(sval(&r, "JD"), jd0, 0);
    TL_ASSERT_NEAR(sval(&r, "JD"), jd0_fvf(2007, 1, 1), 0);
    TL_ASSERT_NEAR(sval(&r, "T"), (jd0 - 2451545.0) / 36525.0, 1e-15);
    double t = 12 * 3600.0 + 30 * 60.0;
    TL_ASSERT_NEAR(sval(&r, "t_ut"), t, 0);
    TL_ASSERT_NEAR(sval(&r, "JD_t"), jd0 + t / 86400.0, 1e-9);
    double S0 = gmst0_iau1982_s(jd0);
    TL_ASSERT_NEAR(sval(&r, "S0_s"), S0, 1e-6);
    /* step 4: S = S0 + omega_c t, omega_c = 1.00273790935, less whole days */
    double S = fmod(S0 + 1.00273790935 * t, 86400.0);
    TL_ASSERT_NEAR(sval(&r, "S_s"), S, 1e-6);
    /* and a second formula, GMST as a direct function of the instant */
    TL_ASSERT_NEAR(remainder(sval(&r, "S_s") - gmst_meeus_s(jd0 + t / 86400.0), 86400.0), 0.0,
                   0.002);
    /* h:m:s of S, split here */
    double Sr = round(S * 100.0) / 100.0;
    TL_ASSERT_NEAR(sval(&r, "S_h"), floor(Sr / 3600.0) * 3600.0, 0);
    TL_ASSERT_NEAR(sval(&r, "S_m"), floor(fmod(Sr, 3600.0) / 60.0) * 60.0, 0);
    TL_ASSERT_NEAR(sval(&r, "S_sec"), fmod(Sr, 60.0), 1e-9);
    TL_ASSERT_NEAR(sval(&r, "S_deg"), S / 240.0 * (3.14159265358979323846 / 180.0), 1e-12);
    tl_result_free(&r);
}
END_TEST

START_TEST(outputs_and_the_task_are_declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(sid(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(sid(), "1.4"));
    double v[TL_MAX_PARAMS];
    pt_defaults(sid(), v);
    tl_result r;
    run_ok(v, &r);
    ck_assert_uint_eq(r.nsummary, sid()->noutputs);
    for (size_t k = 0; k < r.nsummary; k++)
        ck_assert_msg(r.summary[k].set, "%s not computed", r.summary[k].name);
    tl_result_free(&r);
}
END_TEST

static void refused(double y, double mo, double d, double s, const char *text)
{
    double v[TL_MAX_PARAMS];
    values(v, y, mo, d, 0, 0, s);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(sid(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, text) != NULL, "message \"%s\" lacks \"%s\"", r.message,
                  text);
    tl_result_free(&r);
}

START_TEST(impossible_dates_are_refused)
{
    refused(2000, 2, 30, 0, "day = 30 is outside the allowed range 1..29 for 2000-02");
    refused(2001, 2, 29, 0, "day = 29 is outside the allowed range 1..28 for 2001-02");
    refused(2100, 2, 29, 0, "1..28 for 2100-02");
    refused(2023, 4, 31, 0, "1..30");
    refused(1999, 12, 31, 0, "year = 1999 is out of range");
    refused(2000, 13, 1, 0, "month = 13 is out of range");
    refused(2000, 1, 0, 0, "day = 0 is out of range");
    refused(2000, 1, 1, 60, "ut_s = 60 is out of range");
    refused(2000, 1, 1.5, 0, "a whole number");
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("sidereal_task");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, j2000_published_value);
    tcase_add_loop_test(tc, dates_against_fliegel_van_flandern_and_meeus, 0,
                        sizeof dates / sizeof dates[0]);
    tcase_add_test(tc, known_jd);
    tcase_add_test(tc, task_1_4_by_its_preset);
    tcase_add_test(tc, outputs_and_the_task_are_declared);
    tcase_add_test(tc, impossible_dates_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
