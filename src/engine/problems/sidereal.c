/* sidereal: computer task 1.4 of section 1.2 (L372-L392): the Greenwich
 * sidereal time S of a calendar date (from 1 January 2000) and a UT time.
 *
 * Method (the task's algorithm, implemented in src/engine/sidereal.c):
 *   1. (1.14) the Julian date JD at 0h UT of the date;
 *   2. T = (JD - 2451545)/36525, Julian centuries from J2000.0 (L382);
 *   3. (1.15) S0, the Greenwich mean sidereal time at 0h UT, reduced to
 *      [0, 24h) (L388-L390);
 *   4. S = S0 + omega_c t, omega_c = 1.00273790935 (L392, read as the
 *      ratio of sidereal to solar time).
 *
 * Results are numbers (a summary item holds a static text only): S0 and S
 * in seconds, in hours and in degrees, and each split into its h, m, s
 * components (the components are stored in SI seconds with the shown units
 * h, min and s, so "6 h 39 min 52.27 s" reads off three items).
 */
#include <math.h>

#include "constants.h"
#include "problem.h"
#include "sidereal.h"

enum { P_YEAR, P_MONTH, P_DAY, P_HOUR, P_MIN, P_SEC, NP };

static const tl_param_def params[NP] = {
    [P_YEAR] = {"year", "year (from 2000)", "YYYY", "", 1.0, 2000, TL_YEAR_MIN,
                TL_YEAR_MAX, TL_P_INTEGER | TL_P_KEY, NULL},
    [P_MONTH] = {"month", "month", "MM", "", 1.0, 1, 1, 12, TL_P_INTEGER | TL_P_KEY, NULL},
    [P_DAY] = {"day", "day of the month", "DD", "", 1.0, 1, 1, 31, TL_P_INTEGER | TL_P_KEY,
               NULL},
    [P_HOUR] = {"ut_h", "universal time: hours", "t", "h", TL_HOUR_S, 0, 0, 23,
                TL_P_INTEGER, NULL},
    [P_MIN] = {"ut_min", "universal time: minutes", "t", "min", 60.0, 0, 0, 59,
               TL_P_INTEGER, NULL},
    [P_SEC] = {"ut_s", "universal time: seconds", "t", "s", 1.0, 0, 0, 60, TL_P_MAX_OPEN,
               NULL},
};

/* The date fields are whole numbers already checked against their ranges;
 * (int) is exact. */
static void date_of(const double *si, int *y, int *m, int *d)
{
    *y = (int)si[P_YEAR];
    *m = (int)si[P_MONTH];
    *d = (int)si[P_DAY];
}

/* Cross-field check: the day must exist in that month of that year
 * (2000-02-30 and 2001-02-29 are refused, 2000-02-29 is accepted). */
static tl_status check(const double *si, tl_error *err)
{
    int y, m, d;
    date_of(si, &y, &m, &d);
    return tl_date_check(y, m, d, err);
}

/* One time of day (s) as seconds, hours, degrees and h/m/s components. */
static void add_time(tl_result *res, double s, const char *names[6], const char *labels[6])
{
    int h, m;
    double sec;
    tl_hms_split(s, 2, &h, &m, &sec);
    tl_result_number(res, names[0], labels[0], "s", 1.0, s);
    tl_result_number(res, names[1], labels[1], "h", TL_HOUR_S, s);
    tl_result_number(res, names[2], labels[2], "deg", TL_DEG2RAD, tl_sidereal_angle(s));
    tl_result_number(res, names[3], labels[3], "h", TL_HOUR_S, h * TL_HOUR_S);
    tl_result_number(res, names[4], labels[4], "min", 60.0, m * 60.0);
    tl_result_number(res, names[5], labels[5], "s", 1.0, sec);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    static const char *s0_names[6] = {"S0_s", "S0_hours", "S0_deg", "S0_h", "S0_m", "S0_sec"};
    static const char *s0_labels[6] = {
        "S0, sidereal time at 0h UT (1.15)", "S0 in hours", "S0 as an angle",
        "S0 h:m:s - hours", "S0 h:m:s - minutes", "S0 h:m:s - seconds"};
    static const char *s_names[6] = {"S_s", "S_hours", "S_deg", "S_h", "S_m", "S_sec"};
    static const char *s_labels[6] = {
        "S = S0 + 1.00273790935 t, Greenwich sidereal time", "S in hours", "S as an angle",
        "S h:m:s - hours", "S h:m:s - minutes", "S h:m:s - seconds"};
    (void)opts;
    int y, m, d;
    double jd;
    tl_error err;
    date_of(si, &y, &m, &d);
    if (tl_julian_date0(y, m, d, &jd, &err) != TL_OK) /* (1.14) */
        return tl_result_fail_error(res, &err);
    double t_ut = si[P_HOUR] + si[P_MIN] + si[P_SEC];
    double T = tl_julian_centuries(jd);
    double S0 = tl_gmst0(T);      /* (1.15) */
    double S = tl_gmst(S0, t_ut); /* step 4 */
    res->method = "the book's algorithm (1.14)-(1.15) (both methods)";
    tl_result_number(res, "JD", "Julian date at 0h UT (1.14)", "d", 1.0, jd);
    tl_result_number(res, "JD_t", "Julian date at the given UT", "d", 1.0, jd + t_ut / TL_DAY_S);
    tl_result_number(res, "T", "T = (JD - 2451545)/36525", "cy", 1.0, T);
    tl_result_number(res, "t_ut", "universal time t", "s", 1.0, t_ut);
    add_time(res, S0, s0_names, s0_labels);
    add_time(res, S, s_names, s_labels);
    return TL_OK;
}

const tl_problem tl_problem_sidereal = {
    .id = "sidereal",
    .chapter = 1,
    .section = "1.2",
    .kind = "task",
    .title = "Greenwich sidereal time (task 1.4)",
    .title_ru = "Звездное время гринвичского меридиана (задача 1.4)",
    .about = "Greenwich mean sidereal time S of a calendar date (from 1 January 2000) and "
             "UT t: the Julian date at 0h UT (1.14), T = (JD - 2451545)/36525, S0 at 0h UT "
             "(1.15, IAU 1982 coefficients) reduced to [0, 24h), and S = S0 + 1.00273790935 t. "
             "S0 and S are shown in seconds, hours, degrees and as h, min, s components. "
             "Impossible dates (2000-02-30, 2001-02-29) are refused.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = NULL,
    .nfigures = 0,
};
