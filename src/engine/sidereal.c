/* trajlab: calendar, Julian date and Greenwich sidereal time
 * (Savinov 2007, Task 1.4, L372-L392; (1.14), (1.15)).
 *
 * Pure functions: no I/O (snprintf formats into memory), no globals.
 */
#include "sidereal.h"

#include <math.h>
#include <stdio.h>

#include "constants.h"

static const int month_days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

/* Floor division for the book's [ ] (see the note of tl_julian_date0). */
static long floor_div(long a, long b)
{
    long q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

int tl_is_leap_year(int year)
{
    return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int tl_days_in_month(int year, int month)
{
    if (month < 1 || month > 12)
        return 0;
    return month_days[month - 1] + (month == 2 && tl_is_leap_year(year));
}

/* ---------------------------------------------------------------------
 * tl_date_check: validates a Gregorian calendar date for (1.14).
 * Given:    year (TL_YEAR_MIN..TL_YEAR_MAX), month (1..12), day (1..28/29/30/31)
 * Status:   TL_OK, or TL_EINVAL with a message naming the field, its value
 *           and the allowed range (err may be NULL).
 * ------------------------------------------------------------------ */
tl_status tl_date_check(int year, int month, int day, tl_error *err)
{
    if (year < TL_YEAR_MIN || year > TL_YEAR_MAX)
        return tl_error_set(err, TL_EINVAL,
                            "year = %d is outside the allowed range %d..%d "
                            "(formula (1.14) holds from 1 January 2000)",
                            year, TL_YEAR_MIN, TL_YEAR_MAX);
    if (month < 1 || month > 12)
        return tl_error_set(err, TL_EINVAL,
                            "month = %d is outside the allowed range 1..12", month);
    int dim = tl_days_in_month(year, month);
    if (day < 1 || day > dim)
        return tl_error_set(err, TL_EINVAL,
                            "day = %d is outside the allowed range 1..%d for %04d-%02d",
                            day, dim, year, month);
    return TL_OK;
}

tl_status tl_day_of_year(int year, int month, int day, int *doy, tl_error *err)
{
    tl_status st = tl_date_check(year, month, day, err);
    if (st != TL_OK)
        return st;
    int n = day;
    for (int m = 1; m < month; m++)
        n += tl_days_in_month(year, m);
    *doy = n;
    return TL_OK;
}

/* ---------------------------------------------------------------------
 * tl_julian_date0: (1.14) JD = 2451545 + 365 N0 + [(N0 - 1)/4] + d + 0.5.
 *
 * Given:    year, month, day  Gregorian date, 2000-01-01 .. 9999-12-31
 * Returned: jd                Julian date at 0h UT of that date, days
 * Status:   TL_OK, TL_EINVAL (invalid date, message in err).
 * Notes:
 *   1) N0 = year - 2000 and d is the number of whole days elapsed since
 *      the start of the year (day of year - 1).
 *   2) [ ] must be the floor function (not truncation) for the formula to
 *      hold in 2000 (N0 = 0: [-1/4] = -1, JD(2000-01-01) = 2451544.5).
 *   3) (1.14) counts every fourth year as leap, which is right until 2100.
 *      The Gregorian century terms - [(N0-1)/100] + [(N0-1)/400] are added;
 *      they vanish for 2000..2100, so the result is the book's there.
 * Reference: Savinov (2007) (1.14), Task 1.4 step 1 (L376).
 * ------------------------------------------------------------------ */
tl_status tl_julian_date0(int year, int month, int day, double *jd, tl_error *err)
{
    int doy;
    tl_status st = tl_day_of_year(year, month, day, &doy, err);
    if (st != TL_OK)
        return st;
    long n0 = year - 2000, d = doy - 1;
    long leap = floor_div(n0 - 1, 4) - floor_div(n0 - 1, 100) + floor_div(n0 - 1, 400);
    *jd = TL_JD_J2000 + 365.0 * (double)n0 + (double)leap + (double)d + 0.5;
    return TL_OK;
}

/* T = (JD - 2451545)/36525, Julian centuries from J2000.0 (L382). */
double tl_julian_centuries(double jd)
{
    return (jd - TL_JD_J2000) / TL_DAYS_PER_CENTURY;
}

double tl_wrap_day(double s)
{
    double w = fmod(s, TL_DAY_S);
    if (w < 0.0)
        w += TL_DAY_S;
    return w >= TL_DAY_S ? 0.0 : w; /* w + 86400 may round up to 86400 */
}

/* ---------------------------------------------------------------------
 * tl_gmst0: (1.15) Greenwich mean sidereal time at 0h UT.
 *
 * Given:    T  Julian centuries from J2000.0 of the date at 0h UT
 * Returned: (function value) S0, sidereal seconds, in [0, 86400)
 * Notes:    the OCR digits of (1.15) are scrambled; the coefficients are
 *           the IAU 1982 ones (Aoki et al. 1982), which match the printed
 *           digits (inventory 1.2): S0 = 24110.54841 + 8640184.812866 T
 *           + 0.093104 T^2 - 6.2e-6 T^3 s, then whole days are removed.
 * Reference: Savinov (2007) (1.15), Task 1.4 step 3 (L384-L390).
 * ------------------------------------------------------------------ */
double tl_gmst0(double T)
{
    double s = 24110.54841 + T * (8640184.812866 + T * (0.093104 - T * 6.2e-6));
    return tl_wrap_day(s);
}

/* ---------------------------------------------------------------------
 * tl_gmst: Task 1.4 step 4, S = S0 + omega_c t.
 *
 * Given:    S0    GMST at 0h UT of the day, s;  t_ut  UT since 0h, s
 * Returned: (function value) S, s, in [0, 86400)
 * Notes:    omega_c is undefined in the text (L392); it is read as the
 *           ratio of sidereal to solar time, TL_SIDEREAL_RATIO.
 * Reference: Savinov (2007) Task 1.4 step 4 (L392).
 * ------------------------------------------------------------------ */
double tl_gmst(double S0, double t_ut)
{
    return tl_wrap_day(S0 + TL_SIDEREAL_RATIO * t_ut);
}

tl_status tl_gmst_date(int year, int month, int day, double t_ut, double *S,
                       tl_error *err)
{
    double jd;
    tl_status st = tl_julian_date0(year, month, day, &jd, err);
    if (st != TL_OK)
        return st;
    if (!(t_ut >= 0.0 && t_ut < TL_DAY_S))
        return tl_error_set(err, TL_EINVAL,
                            "UT t = %g s is outside the allowed range [0, 86400) s", t_ut);
    *S = tl_gmst(tl_gmst0(tl_julian_centuries(jd)), t_ut);
    return TL_OK;
}

/* The Greenwich sidereal angle of (1.3) and (2.51), rad.  The book writes
 * it omega_e S; with S in sidereal seconds the angle is 2 pi S/86400
 * (omega_e S with S in SI seconds would be 0.27 % larger). */
double tl_sidereal_angle(double S)
{
    return TL_TWO_PI * S / TL_DAY_S;
}

void tl_hms_split(double s, int decimals, int *h, int *m, double *sec)
{
    if (decimals < 0) decimals = 0;
    if (decimals > 9) decimals = 9;
    if (!isfinite(s)) {
        *h = *m = 0;
        *sec = s;
        return;
    }
    double scale = pow(10.0, decimals);
    double w = tl_wrap_day(round(tl_wrap_day(s) * scale) / scale);
    long whole = (long)floor(w);
    *h = (int)(whole / 3600);
    *m = (int)(whole % 3600 / 60);
    *sec = w - (double)(whole - whole % 60);
}

char *tl_hms_format(double s, int decimals, char *buf, size_t size)
{
    int h, m;
    double sec;
    if (decimals < 0) decimals = 0;
    if (decimals > 9) decimals = 9;
    tl_hms_split(s, decimals, &h, &m, &sec);
    if (size > 0)
        snprintf(buf, size, "%dh%02dm%0*.*fs", h, m, decimals ? decimals + 3 : 2,
                 decimals, sec);
    return buf;
}
