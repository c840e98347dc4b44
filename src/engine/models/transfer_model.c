/* trajlab: the two-impulse transfer of LAB 3, steps 1)-6) of the book's
 * methodological notes (L1674-L1757); see transfer_model.h. */
#include "transfer_model.h"

#include <math.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"

/* An angle in (-pi, pi]. */
static double wrap_pi(double x)
{
    double w = fmod(x + TL_PI, TL_TWO_PI);
    if (w < 0.0)
        w += TL_TWO_PI;
    return w == 0.0 ? TL_PI : w - TL_PI;
}

/* Everything not yet computed reads NaN. */
static void clear(tl_transfer *t)
{
    double *v[] = {&t->rp1, &t->ra1, &t->Vp1, &t->r1, &t->V1, &t->theta1, &t->vc1,
                   &t->dV1, &t->V1p, &t->dtheta1, &t->theta1p, &t->h_t, &t->C_t, &t->p_t,
                   &t->e_t, &t->eta1p, &t->deta, &t->alpha, &t->a, &t->F, &t->phi,
                   &t->eta2[0], &t->eta2[1], &t->eta2p[0], &t->eta2p[1], &t->r2[0],
                   &t->r2[1], &t->rp2, &t->ra2, &t->V2, &t->theta2, &t->h2, &t->C2,
                   &t->V2p, &t->theta2p, &t->dV2, &t->chi2, &t->dV_sum, &t->t_m,
                   &t->omega_t, &t->omega_f};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        *v[i] = NAN;
    t->r_ok = 0;
    t->status = TL_TRANSFER_FOUND;
}

void tl_transfer_state_a1(const tl_transfer_in *in, tl_transfer *t)
{
    double Va;
    t->rp1 = tl_periapsis(in->p1, in->e1);                          /* (2.20) */
    t->ra1 = tl_apoapsis(in->p1, in->e1);                           /* (2.21) */
    tl_v_apsides_pe(in->p1, in->e1, in->mu, &Va, &t->Vp1);          /* (2.40) */
    t->r1 = tl_conic_radius(in->p1, in->e1, in->eta1);              /* (2.16) */
    double v2 = t->Vp1 * t->Vp1 - 2.0 * in->mu / t->rp1 + 2.0 * in->mu / t->r1; /* (2.2) */
    t->V1 = sqrt(fmax(v2, 0.0));
    t->theta1 = tl_flight_path_angle(in->e1, in->eta1);             /* (2.48) */
    t->vc1 = tl_v_circular(t->r1, in->mu);                          /* (2.22) */
}

void tl_transfer_impulse1(const tl_transfer_in *in, tl_transfer *t)
{
    t->dV1 = in->dv1 * t->vc1;
    double c = cos(in->chi1), s = sin(in->chi1);
    double v2 = t->V1 * t->V1 + t->dV1 * t->dV1 + 2.0 * t->V1 * t->dV1 * c;
    t->V1p = sqrt(fmax(v2, 0.0));
    /* = arcsin(ΔV1 sin χ1 / V1') while V1 + ΔV1 cos χ1 > 0 */
    t->dtheta1 = atan2(t->dV1 * s, t->V1 + t->dV1 * c);
    t->theta1p = t->theta1 + t->dtheta1;
}

void tl_transfer_orbit(const tl_transfer_in *in, tl_transfer *t)
{
    double mu = in->mu;
    t->h_t = tl_energy(t->r1, t->V1p, mu);                     /* (2.2) */
    t->C_t = tl_area_constant(t->r1, t->V1p, t->theta1p);      /* (2.4) */
    t->p_t = t->C_t * t->C_t / mu;                             /* (2.15) */
    double e2 = 1.0 + 2.0 * t->h_t * t->C_t * t->C_t / (mu * mu);
    t->e_t = sqrt(fmax(e2, 0.0));                              /* (2.15) */
    double q = t->p_t / t->r1;                                 /* (2.16), (2.48) */
    t->eta1p = atan2(q * tan(t->theta1p), q - 1.0);
    t->deta = wrap_pi(t->eta1p - in->eta1);
    t->omega_t = -t->deta;
}

/* The forward angle from A1 to a crossing at transfer anomaly x, in
 * (0, 2 pi]: a crossing at A1 itself is reached after a full turn. */
static double ahead(double x, double eta1p)
{
    double d = fmod(x - eta1p, TL_TWO_PI);
    if (d < 0.0)
        d += TL_TWO_PI;
    return d < 1e-9 ? TL_TWO_PI : d;
}

void tl_transfer_intersect(const tl_transfer_in *in, tl_transfer *t)
{
    double pt = t->p_t, et = t->e_t, p2 = in->p2, e2 = in->e2;
    t->omega_f = in->side == TL_TRANSFER_OMEGA_ALONG ? in->omega : -in->omega;
    t->alpha = wrap_pi(t->omega_t - t->omega_f); /* book: ω - Δη; along: -ω - Δη */
    t->rp2 = tl_periapsis(p2, e2);               /* (2.20) */
    t->ra2 = tl_apoapsis(p2, e2);                /* (2.21) */
    /* (2.62) [corr]: a sin η2 + b cos η2 = p̃ - p2 */
    t->a = pt * e2 * sin(t->alpha);
    double b = p2 * et - pt * e2 * cos(t->alpha);
    double R = sqrt(pt * e2 * pt * e2 - 2.0 * p2 * pt * et * e2 * cos(t->alpha) +
                    p2 * et * p2 * et);
    t->F = R > 1e-12 * (pt + p2) ? (pt - p2) / R : NAN;
    t->phi = atan2(b, t->a);
    if (!(fabs(t->F) <= 1.0 + 1e-10)) {
        t->status = TL_TRANSFER_NO_CROSSING;
        return;
    }
    double s = asin(fmax(-1.0, fmin(1.0, t->F)));        /* (2.63) */
    double root[2] = {s - t->phi, TL_PI - s - t->phi};
    double d0 = ahead(root[0], t->eta1p), d1 = ahead(root[1], t->eta1p);
    double first = fmin(d0, d1), other = d0 <= d1 ? d1 : d0;
    double d[2] = {first, other};
    for (int k = 0; k < 2; k++) {
        t->eta2[k] = t->eta1p + d[k];
        t->eta2p[k] = wrap_pi(t->eta2[k] + t->alpha);
        t->r2[k] = tl_conic_radius(pt, et, t->eta2[k]);   /* (2.61) */
    }
    double tol = 1e-9 * t->ra2;
    t->r_ok = t->r2[0] >= t->rp2 - tol && t->r2[0] <= t->ra2 + tol;
}

/* (2.42), (2.46): the time along the transfer ellipse from η1' to η2
 * (η2 > η1', continuous anomalies). */
static double flight_time(double p, double e, double eta_from, double eta_to, double mu)
{
    double a = tl_ellipse_a(p, e);
    double E1 = tl_eccentric_from_true(eta_from, e), E2 = tl_eccentric_from_true(eta_to, e);
    return (E2 - E1 - e * (sin(E2) - sin(E1))) / tl_mean_motion(a, mu);
}

void tl_transfer_arrival(const tl_transfer_in *in, tl_transfer *t)
{
    double mu = in->mu, r2 = t->r2[0];
    t->V2 = sqrt(fmax(2.0 * t->h_t + 2.0 * mu / r2, 0.0));
    t->theta2 = tl_flight_path_angle(t->e_t, t->eta2[0]);          /* (2.48) */
    t->C2 = sqrt(in->p2 * mu);
    t->h2 = mu * (in->e2 * in->e2 - 1.0) / (2.0 * in->p2);
    t->V2p = sqrt(fmax(2.0 * t->h2 + 2.0 * mu / r2, 0.0));
    t->theta2p = tl_flight_path_angle(in->e2, t->eta2p[0]);        /* (2.48) */
    double dth = t->theta2p - t->theta2;
    t->dV2 = sqrt(fmax(t->V2 * t->V2 + t->V2p * t->V2p - 2.0 * t->V2 * t->V2p * cos(dth), 0.0));
    /* the angle from V2 to ΔV2 = V2' - V2, measured as χ1 */
    t->chi2 = atan2(t->V2p * sin(dth), t->V2p * cos(dth) - t->V2);
    t->dV_sum = t->dV1 + t->dV2;
    t->t_m = flight_time(t->p_t, t->e_t, t->eta1p, t->eta2[0], mu);
}

void tl_transfer_solve(const tl_transfer_in *in, tl_transfer *t)
{
    clear(t);
    tl_transfer_state_a1(in, t);
    tl_transfer_impulse1(in, t);
    if (!(fabs(t->V1p * cos(t->theta1p)) > 1e-9 * t->vc1)) {
        t->status = TL_TRANSFER_DEGENERATE;
        return;
    }
    tl_transfer_orbit(in, t);
    if (!(t->e_t < 1.0)) {
        t->status = TL_TRANSFER_OPEN;
        return;
    }
    tl_transfer_intersect(in, t);
    if (t->status == TL_TRANSFER_FOUND)
        tl_transfer_arrival(in, t);
}
