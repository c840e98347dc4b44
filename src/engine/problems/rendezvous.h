/* rendezvous (section 5.7): the model of the in-plane rendezvous in the
 * target's orbital frame, (5.79)-(5.83), with the adjoint system of the
 * minimum-fuel problem, for the problem and its tests.
 *
 * Frame D x y (5.7, L3852): origin at the target, Dy along the target's
 * radius vector, Dx in the orbit plane opposite to the target's motion
 * (so a chaser behind the target has x > 0), Dz along the angular momentum.
 * State (SI): x1 = x, x2 = dx/dt, x3 = y, x4 = dy/dt (m, m/s), x5 = m (kg);
 * the adjoints lambda1..lambda5; the target's true anomaly eta (rad).
 */
#ifndef TL_PROBLEMS_RENDEZVOUS_H
#define TL_PROBLEMS_RENDEZVOUS_H

#include "status.h"

enum {
    TL_RDV_X, TL_RDV_VX, TL_RDV_Y, TL_RDV_VY, TL_RDV_M,
    TL_RDV_L1, TL_RDV_L2, TL_RDV_L3, TL_RDV_L4, TL_RDV_L5,
    TL_RDV_ETA, TL_RDV_N
};

typedef struct tl_rdv_model {
    double mu;   /* gravitational parameter, m^3/s^2 */
    double p, e; /* the target's orbit: semi-latus rectum (m), eccentricity */
    double isp;  /* specific impulse I_уд, m/s */
    double mdot; /* largest mass flow, kg/s */
    int burn;    /* thrust regime of this arc: 1 u3 = mdot, 0 coast */
} tl_rdv_model;

/* (5.81) the target at true anomaly eta: radius r (m), the frame's rate
 * omega = deta/dt (rad/s) and its derivative epsilon (rad/s^2). */
void tl_rdv_target(const tl_rdv_model *m, double eta, double *r, double *omega,
                   double *epsilon);

/* (5.83) and the adjoint system lambda' = -dH/dx (see the problem's
 * about), thrust along the primer (lambda2, lambda4) in the regime
 * m->burn. y, ydot: TL_RDV_N values. user: the tl_rdv_model. Returns 0. */
int tl_rdv_rhs(double t, const double *y, double *ydot, void *user);

/* The switching function R = I_уд |(lambda2, lambda4)| / x5 - lambda5. */
double tl_rdv_switching(const tl_rdv_model *m, const double *y);

/* The Hamiltonian H = sum lambda_i f_i with the regime m->burn. */
double tl_rdv_hamiltonian(const tl_rdv_model *m, const double *y);

/* The two-impulse transfer of the linearised (5.83) (about the target,
 * thrust off) from the relative state s0 = (x, vx, y, vy) at eta0 to the
 * target in time T: the impulses dv1 at t0 and dv2 at t0 + T (m/s,
 * (vx, vy)). TL_EINFEASIBLE when T makes the transfer singular. */
tl_status tl_rdv_two_impulse(const tl_rdv_model *m, double eta0, const double s0[4], double T,
                             double dv1[2], double dv2[2], tl_error *err);

#endif
