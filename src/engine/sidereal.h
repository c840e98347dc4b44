/* trajlab: calendar, Julian date and Greenwich sidereal time (Task 1.4,
 * section 1.2, (1.14)-(1.15)).
 *
 * Times in s, angles in rad.  Dates are Gregorian calendar dates from
 * 2000-01-01 (the range of (1.14)) to 9999-12-31.
 */
#ifndef TL_SIDEREAL_H
#define TL_SIDEREAL_H

#include <stddef.h>

#include "status.h"

#define TL_YEAR_MIN 2000
#define TL_YEAR_MAX 9999

/* 1 for a Gregorian leap year. */
int tl_is_leap_year(int year);

/* Number of days in a month (1..12) of a year; 0 for an invalid month. */
int tl_days_in_month(int year, int month);

/* Checks a calendar date: TL_EINVAL naming the field, value and range. */
tl_status tl_date_check(int year, int month, int day, tl_error *err);

/* Day of the year, 1 on 1 January.  The book's d of (1.14) is doy - 1. */
tl_status tl_day_of_year(int year, int month, int day, int *doy, tl_error *err);

/* (1.14) Julian date at 0h UT of a calendar date. */
tl_status tl_julian_date0(int year, int month, int day, double *jd, tl_error *err);

/* Julian centuries from J2000.0: T = (JD - 2451545)/36525 (L382). */
double tl_julian_centuries(double jd);

/* (1.15) Greenwich mean sidereal time at 0h UT, s, in [0, 86400). */
double tl_gmst0(double T);

/* Task 1.4 step 4: S = S0 + 1.00273790935 t, t the UT of the day (s);
 * result in [0, 86400) s. */
double tl_gmst(double S0, double t_ut);

/* Whole computation of Task 1.4: S at UT t_ut (s, 0 <= t_ut < 86400) of a
 * calendar date, in [0, 86400) s. */
tl_status tl_gmst_date(int year, int month, int day, double t_ut, double *S,
                       tl_error *err);

/* Sidereal time (s) as the Greenwich sidereal angle, rad: 2 pi S/86400. */
double tl_sidereal_angle(double S);

/* Reduces seconds to [0, 86400). */
double tl_wrap_day(double s);

/* Splits s (reduced to [0, 86400)) into h, m and seconds, rounding the
 * seconds to `decimals` places first (0..9) so that 59.999.. never shows
 * as 60. */
void tl_hms_split(double s, int decimals, int *h, int *m, double *sec);

/* Formats s as "6h39m52.27s" (decimals 0..9) into buf; returns buf. */
char *tl_hms_format(double s, int decimals, char *buf, size_t size);

#endif
