/* trajlab: impulsive manoeuvres between orbits (sections 2.5-2.6,
 * (2.55)-(2.65), tasks 2.19, 2.22, 2.23).
 *
 * Coplanar: the two-impulse transfer between coaxial ellipses (2.55)-(2.56),
 * the Hohmann transfer between circles (2.57) and its normalised cost
 * (2.58)-(2.59), the bi-elliptic (three-impulse) transfer (2.60).
 * Non-coplanar: the two-impulse Hohmann transfer with the plane change split
 * between the impulses (2.64)-(2.65) and the three-impulse transfer with the
 * whole plane change at the apocentre (task 2.22); the angle between two
 * orbit planes (task 2.23). Capture from a hyperbola (task 2.19).
 *
 * SI units: m, m/s, s, mu in m^3/s^2, angles in rad. Normalised costs
 * Δu are ΔV / V_кр(r_н) (2.58) and relative radii r̄ = r/r_н. Circular
 * speeds and periods come from conics.h and kepler.h. The functions are
 * pure; a double function returns NaN outside its stated domain.
 */
#ifndef TL_MANEUVERS_H
#define TL_MANEUVERS_H

#include "status.h"

/* (2.55)-(2.56) Two tangential impulses between coaxial ellipses, from the
 * perigee of the initial orbit (r_pi_n, r_a_n) to the apogee of the final
 * one (r_pi_k, r_a_k), along the half-ellipse (r_pi_n, r_a_k). dv1 at the
 * initial perigee, dv2 at the final apogee, signed as printed (> 0
 * accelerates). Returns dv1 + dv2 as signed; NaN for a radius <= 0. */
double tl_coaxial_transfer_dv(double r_pi_n, double r_a_n, double r_pi_k, double r_a_k,
                              double mu, double *dv1, double *dv2);

/* (2.57) Hohmann transfer between circles r_n -> r_k: the magnitudes of
 * the two impulses (both braking when r_k < r_n) into dv1, dv2 (either may
 * be NULL); returns ΔV_Σ = |dv1| + |dv2|. */
double tl_hohmann_dv(double r_n, double r_k, double mu, double *dv1, double *dv2);

/* (2.58)-(2.59) Normalised Hohmann cost Δu_Σ(r̄), r̄ = r_k/r_n >= 1
 * (0 at r̄ = 1, maximum 0.536 at r̄ = 15.58, -> √2 - 1 as r̄ -> ∞). */
double tl_hohmann_du(double rbar);

/* d(2.59)/dr̄ = √2 (3 r̄ + 1) / (2 (r̄ (r̄ + 1))^(3/2)) - 1 / (2 r̄^(3/2)). */
double tl_hohmann_du_deriv(double rbar);

/* The limit of (2.59) as r̄ -> ∞, √2 - 1 (L1586). */
double tl_hohmann_du_limit(void);

/* (2.60) Normalised bi-elliptic cost Δu_Σ(r̄, r̄_a), 1 <= r̄ <= r̄_a;
 * NaN for r̄_a < r̄ (the apocentre of the transfer must not be inside the
 * final orbit). At r̄_a = r̄ it is the Hohmann cost (2.59). */
double tl_bielliptic_du(double rbar, double rbar_a);

/* ∂(2.60)/∂r̄_a: negative where raising the apocentre further saves. */
double tl_bielliptic_du_deriv_a(double rbar, double rbar_a);

/* The limit of (2.60) as r̄_a -> ∞: (√2 - 1)(1 + 1/√r̄) (the bi-parabolic
 * transfer). */
double tl_bielliptic_du_inf(double rbar);

/* (2.60) dimensional: the three impulses (magnitudes) at r_n, r_a and
 * r_k into dv[3] (may be NULL); returns their sum. NaN for r_a < r_k. */
double tl_bielliptic_dv(double r_n, double r_k, double r_a, double mu, double dv[3]);

/* (2.47) Transfer times: half the period of the half-ellipse (r_n, r_k);
 * of the bi-elliptic the two halves (r_n, r_a) and (r_a, r_k). */
double tl_hohmann_time(double r_n, double r_k, double mu);
double tl_bielliptic_time(double r_n, double r_k, double r_a, double mu);

/* The maximum of (2.59), found by a bracketed root of d(2.59)/dr̄ = 0 on
 * [2, 100] (the root of r̄^3 - 15 r̄^2 - 9 r̄ - 1 = 0, L1584). TL_ENOCONV
 * if the bracket does not close in the bounded iterations. */
tl_status tl_hohmann_du_max(double *rbar, double *du);

/* Where the bi-elliptic transfer becomes cheaper than Hohmann's:
 *  - tl_bielliptic_inf_threshold: the r̄ above which the limit r̄_a -> ∞
 *    beats (2.59) (11.94; the root of s^3 - (1 + 2√2) s^2 + s + 1 = 0,
 *    s = √r̄);
 *  - tl_bielliptic_any_threshold: the r̄ above which every bi-elliptic
 *    r̄_a > r̄ beats it, where ∂(2.60)/∂r̄_a at r̄_a = r̄ changes sign
 *    (15.58: that derivative equals d(2.59)/dr̄, so the threshold is the
 *    maximum of (2.59));
 *  - tl_bielliptic_crossing: for the given r̄_a, the r̄ in (1, r̄_a)
 *    above which (2.60) is below (2.59); TL_EINFEASIBLE when the curves
 *    do not cross there (r̄_a too small: Hohmann is cheaper throughout).
 * TL_ENOCONV if a bracket does not close. */
tl_status tl_bielliptic_inf_threshold(double *rbar);
tl_status tl_bielliptic_any_threshold(double *rbar);
tl_status tl_bielliptic_crossing(double rbar_a, double *rbar);

/* (2.64) Normalised cost of the two-impulse transfer between circular
 * orbits with the plane change di split as di1 at the first impulse and
 * di - di1 at the second; r̄ = r_k/r_n > 0 (r̄ < 1 lowers). du1, du2
 * receive the two terms (may be NULL). */
double tl_noncoplanar_du(double rbar, double di, double di1, double *du1, double *du2);

/* (2.65) ∂(2.64)/∂Δi1. */
double tl_noncoplanar_du_deriv(double rbar, double di, double di1);

/* L1781 dimensional impulses of (2.64): dv1, dv2 (may be NULL); returns
 * their sum. */
double tl_noncoplanar_dv(double r_n, double r_k, double di, double di1, double mu,
                         double *dv1, double *dv2);

/* The split di1 in [0, di] minimising (2.64): a scan of the interval, then
 * the bracketed root of (2.65) around the best scan point. *interior is 1
 * when (2.65) holds there, 0 when the minimum is an end (e.g. r̄ = 1,
 * where one impulse is best). *iterations (may be NULL) counts the root
 * iterations. TL_EINVAL for rbar <= 0 or di outside [0, π]; TL_ENOCONV if
 * the bracket does not close. */
tl_status tl_noncoplanar_best_split(double rbar, double di, double *di1, double *du,
                                    int *interior, int *iterations);

/* Task 2.22: three impulses between circles r_n -> r_k via the apocentre
 * r_a >= max(r_n, r_k): tangential at r_n, at r_a the whole plane change
 * di with the perigee raised to r_k, tangential braking at r_k. The
 * magnitudes into dv[3] (may be NULL); returns the sum. NaN for r_a below
 * either orbit. */
double tl_threeimpulse_dv(double r_n, double r_k, double r_a, double di, double mu,
                          double dv[3]);

/* Task 2.23: the angle between two orbit planes given by (Ω, i), from
 * n1·n2 with the normals of (2.50): cos Δi = cos i1 cos i2 +
 * sin i1 sin i2 cos(Ω1 - Ω2); in [0, π]. */
double tl_plane_angle(double raan1, double i1, double raan2, double i2);

/* Task 2.19: one braking impulse at the pericentre r of an approach
 * hyperbola with excess speed v_inf onto the circle of radius r:
 * ΔV(r) = sqrt(v_inf^2 + 2 mu/r) - sqrt(mu/r). */
double tl_capture_dv(double r, double v_inf, double mu);

/* Task 2.19: the radius of least capture ΔV, r = 2 mu / v_inf^2 (from
 * dΔV/dr = 0), where ΔV = v_inf / √2. */
double tl_capture_best_radius(double v_inf, double mu);

#endif
