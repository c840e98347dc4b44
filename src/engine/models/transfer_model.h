/* trajlab: the two-impulse coplanar transfer of LAB 3 («Исследование
 * траекторий двухимпульсного маневра КА», section 2.5, L1674-L1757),
 * the book's method step by step. Shared by the problem (transfer.c) and
 * its tests.
 *
 * Frame: polar angles in the orbit plane measured from the perigee of
 * the initial orbit in the direction of motion. The transfer orbit's
 * perigee is at polar angle -Δη (Δη = η1' - η1, step 3). The book's
 * relation of step 4, η2' = η2 + α with α = ω - Δη, puts the final
 * orbit's perigee at polar angle -ω (TL_TRANSFER_OMEGA_BOOK); the other
 * reading puts it at +ω, α = -ω - Δη (TL_TRANSFER_OMEGA_ALONG).
 *
 * SI: m, m/s, s, rad. θ is the flight-path angle from the local horizon,
 * positive climbing; χ the angle from the velocity to the impulse,
 * positive towards the outward radial (it raises θ, step 2).
 */
#ifndef TL_TRANSFER_MODEL_H
#define TL_TRANSFER_MODEL_H

enum { TL_TRANSFER_OMEGA_BOOK = 0, TL_TRANSFER_OMEGA_ALONG = 1 };

typedef enum tl_transfer_status {
    TL_TRANSFER_FOUND = 0,   /* A2 found, steps 5-6 done */
    TL_TRANSFER_NO_CROSSING, /* |F| > 1: the orbits do not meet (step 4) */
    TL_TRANSFER_OPEN,        /* the transfer orbit is not an ellipse */
    TL_TRANSFER_DEGENERATE   /* no transfer orbit (V1' cos θ1' = 0) */
} tl_transfer_status;

typedef struct tl_transfer_in {
    double p1, e1, p2, e2;           /* initial and final orbits */
    double omega, eta1, dv1, chi1;   /* the lab's four study quantities */
    int side;                        /* TL_TRANSFER_OMEGA_* */
    double mu;
} tl_transfer_in;

typedef struct tl_transfer {
    tl_transfer_status status;
    /* step 1: the state at A1 on the initial orbit */
    double rp1, ra1, Vp1, r1, V1, theta1, vc1;
    /* step 2: after impulse 1 */
    double dV1, V1p, dtheta1, theta1p;
    /* step 3: the transfer orbit */
    double h_t, C_t, p_t, e_t, eta1p, deta;
    /* step 4: the crossing A2; [0] the chosen root (the first crossing
     * after A1 moving forward), [1] the other. eta2 are true anomalies
     * on the transfer orbit, continuous: eta1p < eta2 <= eta1p + 2 pi;
     * eta2p on the final orbit, in (-pi, pi]. */
    double alpha, a, F, phi;
    double eta2[2], eta2p[2], r2[2];
    double rp2, ra2;
    int r_ok;              /* r_π2 <= r2 <= r_a2 (to 1e-9) */
    /* step 5: at A2 before and after impulse 2 */
    double V2, theta2, h2, C2, V2p, theta2p;
    /* step 6 */
    double dV2, chi2, dV_sum, t_m;
    /* perigee polar angles of the transfer and final orbits */
    double omega_t, omega_f;
} tl_transfer;

/* Step 1 (L1678-L1680): r_π1 (2.20), V_π1 (2.40), r1 (2.16),
 * V1 = sqrt(V_π1^2 - 2μ/r_π1 + 2μ/r1) (2.2), θ1 (2.48), V_кр(r1) (2.22). */
void tl_transfer_state_a1(const tl_transfer_in *in, tl_transfer *t);

/* Step 2 (L1682-L1684): ΔV1 = Δv̄1 V_кр(r1),
 * V1' = sqrt(V1^2 + ΔV1^2 + 2 V1 ΔV1 cos χ1), Δθ1 (the book's
 * arcsin(ΔV1 sin χ1/V1'), taken as the angle of V1 + ΔV1 so that it holds
 * also when the impulse reverses the along-track speed), θ1' = θ1 + Δθ1. */
void tl_transfer_impulse1(const tl_transfer_in *in, tl_transfer *t);

/* Step 3 (L1686-L1699): h̃ (2.2), C̃ = V1' r1 cos θ1' (2.4), p̃ = C̃^2/μ,
 * ẽ = sqrt(1 + 2 h̃ C̃^2/μ^2) (2.15); η1' from (2.16) and (2.48):
 * ẽ cos η1' = p̃/r1 - 1, ẽ sin η1' = (p̃/r1) tg θ1'; Δη = η1' - η1. */
void tl_transfer_orbit(const tl_transfer_in *in, tl_transfer *t);

/* Step 4 (L1701-L1733): α, (2.61)-(2.63) with the corrected (2.62)
 * F = (p̃ - p2)/sqrt((p̃ e2)^2 - 2 p2 p̃ ẽ e2 cos α + (p2 ẽ)^2); φ is taken
 * with atan2, which covers both signs of a and a = 0 in one formula
 * sin(η2 + φ) = F. |F| <= 1 + 1e-10 counts as a crossing (tangency). */
void tl_transfer_intersect(const tl_transfer_in *in, tl_transfer *t);

/* Steps 5-6 (L1735-L1751): V2, θ2 on the transfer orbit; V2', θ2' on the
 * final one (h2 = μ(e2^2 - 1)/(2 p2)); ΔV2 by the cosine rule, its
 * direction χ2 from V2; ΔV_Σ; t_m from (2.42), (2.46). */
void tl_transfer_arrival(const tl_transfer_in *in, tl_transfer *t);

/* All steps; t->status says how far they went (the values of the steps
 * not reached are NaN). */
void tl_transfer_solve(const tl_transfer_in *in, tl_transfer *t);

#endif
