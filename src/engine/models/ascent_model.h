/* trajlab: the two-stage launch vehicle of LAB 1 (sections 1.5-1.6):
 * design values, pitch programs, equations of motion, the staging and the
 * integration of each stage. Shared by the ascent lab and by chapter 5's
 * problems that fly the same vehicle.
 *
 *   stage 1: constant thrust P1 = n01 g0 m01, mass flow P1/I1, gravity turn
 *     (alpha = 0) with the pitch program (1.62), drag with the exponential
 *     atmosphere (1.64), the thrust-altitude term (1.16), the equations
 *     (1.63) with (1.48), (1.53)-(1.55);
 *   stage 2: m02 = lambda m01, P2 = n02 g0 m02, no aerodynamics, the
 *     launch-frame equations (1.58) with the pitch program (1.66) and the
 *     angles (1.67); it ends where V = V* (1.59), or when the vehicle falls
 *     to h = 0, or when it has burned down to 1% of m02.
 *
 * Gravity is the component of the gravity vector along the velocity in
 * both stages: g sin theta_m in the central field (1.54) (the book prints
 * g sin theta in (1.63), which is this component in the flat field of
 * section 1.3, TL_ASC_GRAV_FLAT).
 *
 * The velocity-loss integrands of (1.71)-(1.74) ride along in the state, so
 * that each stage's losses come out of the same integration.
 */
#ifndef TL_ASCENT_MODEL_H
#define TL_ASCENT_MODEL_H

#include "ode.h"
#include "progress.h"
#include "result.h"
#include "status.h"

/* The gravity models (the values are the lab's gmodel numbers). */
typedef enum tl_asc_gravity {
    TL_ASC_GRAV_OFF = 0,     /* no gravity (the checks of section 1.6) */
    TL_ASC_GRAV_CENTRAL = 1, /* (1.54) towards the Earth's centre */
    TL_ASC_GRAV_FLAT = 2     /* g0 along -y of the launch frame (section 1.3) */
} tl_asc_gravity;

/* What the lab's table and form give (SI). */
typedef struct tl_asc_design {
    double n01, m01, isp1, muk1; /* stage 1 */
    double lambda, n02, isp2;    /* stage 2 */
    double h_star;               /* the target orbit's altitude */
    double S, cx;                /* midsection area, drag coefficient */
    double thk1, t1;             /* pitch program (1.62) */
    double rbar;                 /* engine altitude coefficient (1.16) */
    tl_asc_gravity gravity;
} tl_asc_design;

/* Stage 2 may burn down to this fraction of m02 (a guard: the lab's table
 * gives no stage-2 structural mass). */
#define TL_ASC_M2_MIN_FRACTION 0.01

/* The design with its derived values. */
typedef struct tl_asc_vehicle {
    tl_asc_design in;
    double P1, mdot1, tk1, mk1;   /* stage 1: vacuum thrust, flow, burn time, end mass */
    double m02, P2, mdot2, t2max; /* stage 2 and the longest stage-2 burn */
    double V_star;                /* (1.59) */
} tl_asc_vehicle;

/* The fastest the vehicle can fly, m/s: both stages' ideal velocity
 * (1.70) and the escape speed; a state beyond it has diverged. */
double tl_asc_speed_bound(const tl_asc_vehicle *v);

/* The stage-2 pitch program (1.66): increment and rate. */
typedef struct tl_asc_program {
    double dtheta, rate2;
} tl_asc_program;

/* Stage-1 design values P1 = n01 g0 m01, m1' = P1/I1,
 * t_k1 = I1 (1 - mu_k1)/(n01 g0) (L820-L830); stage 2 m02 = lambda m01,
 * P2 = n02 g0 m02, m2' = P2/I2 (L861-L869); V* = sqrt(mu/(R + h*)) (1.59). */
void tl_asc_vehicle_init(tl_asc_vehicle *v, const tl_asc_design *in);

/* (1.62): pi/2 up to t1, then (pi/2 - vartheta_k1)(t_k1 - t)^2/(t_k1 - t1)^2
 * + vartheta_k1. */
double tl_asc_pitch1(const tl_asc_vehicle *v, double t);
/* (1.66): vartheta_k1 + dvartheta - vartheta2' (t - t_k1). */
double tl_asc_pitch2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t);

/* Everything at one point of the trajectory (SI). */
typedef struct tl_asc_point {
    int stage;
    double t, m, pitch, theta, theta_m, alpha, V, Vdot, Vx, Vy;
    double x, y, h, L, beta, g, gx, gy, rho, q, X, P, pbar;
    double dgrav, ddrag, dpress, dsteer; /* loss integrands (1.71)-(1.74) */
} tl_asc_point;

/* Stage-1 state: V, x, y and the loss integrals (1.73), (1.74), (1.72). */
enum { TL_ASC_S1_V, TL_ASC_S1_X, TL_ASC_S1_Y, TL_ASC_S1_JG, TL_ASC_S1_JX, TL_ASC_S1_JP,
       TL_ASC_S1_N };
/* Stage-2 state: V_x, V_y, x, y and the loss integrals (1.73), (1.71). */
enum { TL_ASC_S2_VX, TL_ASC_S2_VY, TL_ASC_S2_X, TL_ASC_S2_Y, TL_ASC_S2_JG, TL_ASC_S2_JA,
       TL_ASC_S2_N };

/* The point of stage 1 at (t, y): (1.63) with (1.64), (1.16), (1.48),
 * (1.53)-(1.55), (1.62). */
void tl_asc_eval1(const tl_asc_vehicle *v, double t, const double *y, tl_asc_point *p);
/* The point of stage 2 at (t, y): (1.58) with (1.66), (1.67), (1.53)-(1.55). */
void tl_asc_eval2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t, const double *y,
                  tl_asc_point *p);

/* The derivatives of the stage states: (1.63) and (1.58), with the loss
 * integrands (1.71)-(1.74). */
void tl_asc_deriv1(const tl_asc_vehicle *v, double t, const double *y, double *yd);
void tl_asc_deriv2(const tl_asc_vehicle *v, const tl_asc_program *pr, double t,
                   const double *y, double *yd);

/* The stage-2 start from the stage-1 end state y1 (L871): V_x = V cos
 * theta, V_y = V sin theta, the same x and y, no losses yet. */
void tl_asc_stage2_start(const tl_asc_vehicle *v, const double *y1, double *y2);

/* How a stage is integrated and watched. */
typedef struct tl_asc_integ {
    tl_ode_method method; /* CVODE (rtol 1e-10) or the book's RK4 */
    double rk4_step;
    double out_step;      /* sampling interval; <= 0: the ends and events only */
    double rtol;          /* CVODE's relative tolerance, 0: 1e-10; the absolute
                             ones scale with it (a tighter one: a reference) */
    /* Progress: reported from the right-hand side, after every evaluation
     * with CVODE (so at least once a step) and every TL_ASC_RK4_REPORT
     * evaluations with RK4, with the fraction of the stage done mapped to
     * [frac_lo, frac_hi] (frac_lo < 0: fraction unknown, -1 reported), the
     * iteration and the functional given here. A nonzero answer stops the
     * integration: the stage ends with TL_ECANCEL. */
    const tl_progress *progress; /* may be NULL */
    double frac_lo, frac_hi;
    long iteration;
    double functional;
    tl_run_stats *stats; /* may be NULL: every integration adds its work */
} tl_asc_integ;

/* RK4 right-hand-side evaluations between two progress reports (4 a step:
 * a report every 100 steps). */
#define TL_ASC_RK4_REPORT 400

/* Called for every output point of a stage, with the point and the state;
 * a status other than TL_OK stops the integration, and the stage returns
 * it (the callback sets no message: the stage says "out of memory" for
 * TL_ENOMEM, else the status's name). */
typedef tl_status (*tl_asc_sample_fn)(const tl_asc_point *p, const double *y, void *ctx);

/* Stage 1 on [0, t1] (vertical) and [t1, t_k1]: the program (1.62) has a
 * kink at t1, so the integration restarts there. y_end gets the state at
 * t_k1. */
tl_status tl_asc_run_stage1(const tl_asc_vehicle *v, const tl_asc_integ *in,
                            tl_asc_sample_fn sample, void *ctx, double *y_end, tl_error *err);

typedef enum tl_asc_end {
    TL_ASC_END_VSTAR,  /* V = V* (1.59) */
    TL_ASC_END_GROUND, /* fell to h = 0 */
    TL_ASC_END_MASS    /* burned down to TL_ASC_M2_MIN_FRACTION of m02 */
} tl_asc_end;

typedef struct tl_asc_stage2_end {
    tl_asc_end kind;
    double t;
    double y[TL_ASC_S2_N];
    tl_asc_point p;
} tl_asc_stage2_end;

/* Stage 2 from the stage-1 end state y1 with the program pr, up to the
 * first of V = V*, h = 0 and the mass guard (events). */
tl_status tl_asc_run_stage2(const tl_asc_vehicle *v, const double *y1, const tl_asc_program *pr,
                            const tl_asc_integ *in, tl_asc_sample_fn sample, void *ctx,
                            tl_asc_stage2_end *end, tl_error *err);

#endif
