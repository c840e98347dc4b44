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
 * Results are declared numbers (a summary item holds a static text only): S0 and S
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

/* The summary: the Julian date and T, then S0 and S, each as seconds,
 * hours, degrees and h/m/s components (SI seconds, shown in h, min, s). */
enum {
    O_JD, O_JD_T, O_T, O_T_UT,
    O_S0, O_S = O_S0 + 6, NO = O_S + 6
};
enum { T_S, T_HOURS, T_DEG, T_H, T_M, T_SEC }; /* offsets in a time's six */

#define OUT_TIME(p, lab)                                                                 \
    TL_OUT(p "_s", lab, "s", 1.0), TL_OUT(p "_hours", p " in hours", "h", TL_HOUR_S),         \
    TL_OUT(p "_deg", p " as an angle", "deg", TL_DEG2RAD),                                  \
    TL_OUT(p "_h", p " h:m:s - hours", "h", TL_HOUR_S),                                     \
    TL_OUT(p "_m", p " h:m:s - minutes", "min", 60.0), TL_OUT(p "_sec", p " h:m:s - seconds", "s", 1.0)

static const tl_output_def outputs[NO] = {
    [O_JD] = TL_OUT("JD", "Julian date at 0h UT (1.14)", "d", 1.0),
    [O_JD_T] = TL_OUT("JD_t", "Julian date at the given UT", "d", 1.0),
    [O_T] = TL_OUT("T", "T = (JD - 2451545)/36525", "cy", 1.0),
    [O_T_UT] = TL_OUT("t_ut", "universal time t", "s", 1.0),
    [O_S0] = OUT_TIME("S0", "S0, sidereal time at 0h UT (1.15)"),
    [O_S] = OUT_TIME("S", "S = S0 + 1.00273790935 t, Greenwich sidereal time"),
};

/* One time of day (s) into the six outputs from first. */
static void set_time(tl_result *res, size_t first, double s)
{
    int h, m;
    double sec;
    tl_hms_split(s, 2, &h, &m, &sec);
    tl_result_set(res, first + T_S, s);
    tl_result_set(res, first + T_HOURS, s);
    tl_result_set(res, first + T_DEG, tl_sidereal_angle(s));
    tl_result_set(res, first + T_H, h * TL_HOUR_S);
    tl_result_set(res, first + T_M, m * 60.0);
    tl_result_set(res, first + T_SEC, sec);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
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
    res->method = "the book's algorithm (1.14)-(1.15)";
    tl_result_set(res, O_JD, jd);
    tl_result_set(res, O_JD_T, jd + t_ut / TL_DAY_S);
    tl_result_set(res, O_T, T);
    tl_result_set(res, O_T_UT, t_ut);
    set_time(res, O_S0, S0);
    set_time(res, O_S, S);
    return TL_OK;
}

/* The book gives the algorithm, not a date: the task's date is the
 * inventory's check of (1.14) (1 January 2007, JD 2454101.5), at a UT
 * that exercises step 4. */
static const tl_preset presets[] = {
    {"1.4", "Greenwich sidereal time of a date and a universal time",
     "Write a program for the Greenwich sidereal time S. From a calendar date after 1 "
     "January 2000 find the Julian date (1.14) and T in Julian centuries, the sidereal time "
     "S0 at 0h UT (1.15) less whole days, then S = S0 + ω_c t for the universal time t. "
     "Here: 1 January 2007, 12:30:00 UT.",
     "year=2007 month=1 day=1 ut_h=12 ut_min=30 ut_s=0", NULL},
};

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
    .outputs = outputs,
    .noutputs = NO,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
