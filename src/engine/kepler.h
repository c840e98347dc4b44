/* trajlab: Kepler's equation and the anomalies (section 2.3).
 *
 * Angles in rad, times in s, lengths in m, mu in m^3/s^2.
 */
#ifndef TL_KEPLER_H
#define TL_KEPLER_H

#include "status.h"

typedef enum tl_kepler_method {
    TL_KEPLER_NEWTON = 0, /* Newton's method to |dE| < 1e-12 (default) */
    TL_KEPLER_BOOK        /* the book's fixed-point iteration (LAB 2), |dE| < 1e-3 */
} tl_kepler_method;

/* (2.45) Solves M = E - e sin E for E, 0 <= e < 1, any real M.
 * E_guess is the starting value (the book starts from E_{k-1}); pass M if
 * none. *iterations (may be NULL) receives the iteration count.
 * Returns TL_EINVAL for e outside [0, 1), TL_ENOCONV if 100 iterations
 * (Newton) or 100000 (book) do not reach the tolerance. */
tl_status tl_kepler_solve(double M, double e, double E_guess,
                          tl_kepler_method method, double *E, int *iterations);

/* The book's iteration in the form (2.46) as used in LAB 2:
 * E^(s) = n t + e (sin E^(s-1) - sin E0) + E0, from E_guess, to |dE| < tol. */
tl_status tl_kepler_book_step(double n_t, double e, double E0, double E_guess,
                              double tol, double *E, int *iterations);

/* (2.42) true anomaly from eccentric anomaly, continuous in E (the result
 * has the same number of whole turns as E). */
double tl_true_from_eccentric(double E, double e);

/* (2.42) eccentric anomaly from true anomaly, continuous in eta. */
double tl_eccentric_from_true(double eta, double e);

/* (2.47) period of an ellipse with semi-major axis a. */
double tl_period(double a, double mu);

/* Mean motion n = sqrt(mu / a^3). */
double tl_mean_motion(double a, double mu);

#endif
