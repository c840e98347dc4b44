/* entry_model: the gliding-entry capsule of chapter 4, shared by the
 * problems that fly it (entry, entry2d; chapter 5's crossrange and
 * minimum-heat problems).
 *
 * The model of section 4.3 (Savinov 2007): the 3-D equations of motion
 * (4.24)-(4.25) and their planar case (4.27), with the exponential
 * atmosphere (1.64), the inverse-square gravity (1.54), the load factors
 * (4.2), and the stagnation-point heating and ablation of section 4.4,
 * (4.28)-(4.35). One integrator serves `entry` (3-D) and `entry2d`
 * (planar), with the accurate (CVODE) or the book's (RK4) method.
 *
 * Sign convention (the lab's, L3188): the flight-path angle theta is
 * measured from the local horizon, theta < 0 is descent. Heading psi is
 * measured from the local parallel (east), psi > 0 turns north; a positive
 * roll gamma turns the vehicle to the right (for psi = 0: to the south).
 *
 * All values SI: m, s, rad, kg, K, J.
 */
#ifndef TL_ENTRY_MODEL_H
#define TL_ENTRY_MODEL_H

#include <stddef.h>

#include "ode.h"
#include "progress.h"
#include "series.h"
#include "status.h"

/* A roll program gamma(t): n nodes, times t[] in s strictly increasing,
 * roll angles gamma[] in rad, |gamma| <= 2 pi. Between nodes the roll is
 * interpolated linearly; before the first node and after the last it is
 * held at the first and the last value. Not owned by the engine. */
typedef struct tl_roll_table {
    size_t n;
    const double *t;
    const double *gamma;
} tl_roll_table;

#define TL_ROLL_TABLE_MAX 100000

/* Checks a table: 1 <= n <= TL_ROLL_TABLE_MAX, finite values, strictly
 * increasing times, |gamma| <= 2 pi. TL_EINVAL names the node and value. */
tl_status tl_roll_table_check(const tl_roll_table *tab, tl_error *err);

/* (4.26) gamma(t) of a valid table (linear interpolation, held at the ends). */
double tl_roll_table_at(const tl_roll_table *tab, double t);

/* The environment and the empirical constants. tl_entry_model_book()
 * gives the book's: the core's (1.64) tl_atm_density and (1.54)
 * tl_grav_height. Tests put in their own (constant density, no gravity). */
typedef struct tl_entry_model {
    double R;                       /* planet radius R_З, m (r = R + h) */
    double (*density)(double h);    /* rho(h), kg/m^3 */
    double hn;                      /* -1/(d ln rho/dh), m (INFINITY: constant
                                       density); used to locate the maxima */
    double (*gravity)(double h);    /* g(h), m/s^2 */
    double g0;                      /* weight unit of sigma_x and n (4.1)-(4.2) */
    double fk_coef;                 /* (4.28) coefficient, SI */
    double fk_exp;                  /* (4.28) exponent of V */
    double sigma_sb;                /* (4.30) Stefan-Boltzmann, W/(m^2 K^4) */
} tl_entry_model;

/* The book's model: R = 6371 km, (1.64) with rho0 = 1.225 kg/m^3 and
 * h_н = 7100 m, (1.54) with g0 = 9.81 m/s^2, f_k = 2.6e-5 sqrt(rho/r_н)
 * V^3.25, sigma = 5.67e-8. */
void tl_entry_model_book(tl_entry_model *m);

/* The vehicle and its heat shield (the lab's variant table, L3188). */
typedef struct tl_entry_vehicle {
    double sigma_x; /* (4.1) ballistic parameter C_x S/(m g0), m^2/N */
    double K;       /* lift-to-drag ratio C_y/C_x */
    double rn;      /* nose radius r_н, m */
    double eps;     /* emissivity ε, (0, 1] */
    double T_abl;   /* destruction temperature T_р, K */
    double H_abl;   /* effective heat of ablation H_м, J/kg */
    double rho_m;   /* heat-shield density ρ_м, kg/m^3 */
} tl_entry_vehicle;

/* (4.2) load factors at dynamic pressure q (Pa): n_x = sigma_x q,
 * n_y = K sigma_x q, n = sqrt(1 + K^2) sigma_x q (in units of g0). */
void tl_entry_load_factors(double sigma_x, double K, double q, double *nx,
                           double *ny, double *n);

/* (4.28) convective stagnation-point heat flux, W/m^2, at density rho
 * (kg/m^3), nose radius rn (m) and speed V (m/s). */
double tl_entry_heat_flux(const tl_entry_model *m, double rho, double rn,
                          double V);

/* (4.31) radiative-equilibrium wall temperature for heat flux fk (W/m^2)
 * and emissivity eps, K: (fk/(eps sigma))^(1/4). The wall of (4.32) is
 * min(this, T_р). */
double tl_entry_equilibrium_temperature(const tl_entry_model *m, double fk,
                                        double eps);

/* (4.33)-(4.34) ablation rate, m/s: f_р/(ρ_м H_м) with
 * f_р = fk - eps sigma T_р^4, zero while f_р <= 0 (wall below T_р). */
double tl_entry_ablation_rate(const tl_entry_model *m,
                              const tl_entry_vehicle *v, double fk);

/* One trajectory to compute. psi = lambda = phi = 0 at t = 0 (L3185). */
typedef struct tl_entry_case {
    int planar;                 /* 1: (4.27); 0: (4.24)-(4.25) */
    tl_entry_model model;
    tl_entry_vehicle veh;
    double roll;                /* constant roll gamma, rad */
    const tl_roll_table *table; /* roll program gamma(t), or NULL: constant */
    double V0, theta0;          /* entry speed (m/s) and angle (rad, < 0 down) */
    double h0, hk;              /* entry and end heights, m (hk < h0) */
    double tmax;                /* give up after this flight time, s */
    double dt;                  /* RK4 step and step of the full series, s */
    double print_dt;            /* print interval, s (a multiple of dt) */
    tl_ode_method method;       /* TL_ODE_CVODE or TL_ODE_RK4 */
    /* CVODE's relative tolerance, 0: the lab's (see ode_setup); the
     * absolute ones scale with it. A tighter one makes a reference. */
    double rtol;
    /* Progress: reported at every sample (every dt), as the fraction
     * (h0 - h_min)/(h0 - hk) of the height to lose, mapped onto
     * [progress_from, progress_to] (both 0: onto [0, 1]); a nonzero
     * answer stops the flight at once with TL_ECANCEL. */
    tl_progress_fn progress;    /* may be NULL */
    void *progress_ctx;
    double progress_from, progress_to;
} tl_entry_case;

/* The state of the integration: 3-D V, theta, psi, h, lambda, phi, Q,
 * delta (8); planar V, theta, h, lambda, Q, delta (6), with L = lambda R.
 * Q (4.29) and delta (4.35) are integrated with the motion. */
enum {
    TL_EY_V, TL_EY_THETA, TL_EY_PSI, TL_EY_H, TL_EY_LAMBDA, TL_EY_PHI, TL_EY_Q, TL_EY_DELTA,
    TL_EY_N3
};
enum { TL_EY2_V, TL_EY2_THETA, TL_EY2_H, TL_EY2_LAMBDA, TL_EY2_Q, TL_EY2_DELTA, TL_EY_N2 };

/* The equations of motion (4.24)-(4.25), or (4.27) for c->planar, with
 * (4.29) and (4.35): ydot = dy/dt at t under the case's roll program (the
 * layout above). Nonzero where (4.25) is singular: V <= 0, a vertical
 * flight, a pole. */
int tl_entry_rates(const tl_entry_case *c, double t, const double *y, double *ydot);

/* Summary of a trajectory (SI; NaN where an event did not happen). */
typedef struct tl_entry_out {
    double n_max, t_n_max, nx_max, q_max;
    double fk_max, t_fk_max, Teq_max, Tw_max;
    double Q;       /* (4.29) total heat, J/m^2 */
    double delta;   /* (4.35) ablated thickness, m */
    double t1, t2;  /* first start and last end of ablation, s (NaN: none) */
    int nabl;       /* number of ablation intervals */
    double t_end, V_end, theta_end, psi_end, h_end, lambda_end, phi_end;
    double L, Lc;   /* downrange lambda R and crossrange phi R, m (L3236) */
    double V_exit;  /* skip-out: speed when leaving the atmosphere */
    int skip_out;   /* 1: left the atmosphere again (status TL_EINFEASIBLE) */
    long nsteps, nrhs;
    long nevents;   /* points where the events were evaluated */
    long nmodel;    /* evaluations of the model (one per point: the rhs, the
                       events and the sample there share it) */
} tl_entry_out;

/* Columns of the series: 3-D (t V theta psi h lambda phi L Lc, then q g
 * rho n nx ny fk Tw Q ddot delta gamma) or planar (without psi, lambda,
 * phi, Lc). */
#define TL_ENTRY_NCOLS3 21
#define TL_ENTRY_NCOLS2 17
extern const tl_column tl_entry_cols3[TL_ENTRY_NCOLS3];
extern const tl_column tl_entry_cols2[TL_ENTRY_NCOLS2];
const tl_column *tl_entry_columns(int planar, size_t *ncols);

/* Integrates from h0 down to hk (an event). Appends rows to print (every
 * print_dt and the end; may be NULL) and full (every dt and every event:
 * ablation start/end, the n and f_k maxima; may be NULL). TL_EINFEASIBLE
 * for a skip-out (out->skip_out set), for tmax reached, or for a vertical
 * flight where (4.25) is singular; TL_ECANCEL when the progress callback
 * asks to stop; the rows up to there are kept. */
tl_status tl_entry_simulate(const tl_entry_case *c, tl_series *print,
                            tl_series *full, tl_entry_out *out, tl_error *err);


#endif
