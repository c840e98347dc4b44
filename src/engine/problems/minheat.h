/* minheat: section 5.9 (Appendix B), the minimum-heat roll program with a
 * load-factor limit. The model's pieces are here for the tests (the adjoint
 * against finite differences, the flight against entry2d); private to
 * src/engine/problems/ and tests/.
 *
 * All values SI: m, s, rad, J; the functional J and the heat Q in J/m^2.
 */
#ifndef TL_MINHEAT_H
#define TL_MINHEAT_H

#include "models/entry_model.h"
#include "optim/gradient.h"
#include "param.h"

enum {
    TL_MH_SIGMA, TL_MH_K, TL_MH_V0, TL_MH_TH0, TL_MH_H0, TL_MH_HK, TL_MH_RN, TL_MH_NM,
    TL_MH_W, TL_MH_GAMMA0, TL_MH_ALPHA, TL_MH_DUMAX, TL_MH_HU, TL_MH_ITBOOK, TL_MH_MAXIT,
    TL_MH_EPSJ, TL_MH_DELTAU, TL_MH_NDIRECT, TL_MH_SWEEPS, TL_MH_TMAX, TL_MH_COUNT
};
extern const tl_param_def tl_minheat_params[TL_MH_COUNT];

/* The capsule of entry2d (planar (4.27) = (5.107)) with the limit n_m and
 * the penalty weight w of (5.110) (W/m^2 per unit of n). */
typedef struct tl_minheat_model {
    tl_entry_case c;
    double nm, w;
    double x0[3]; /* V, theta, h at t0 */
} tl_minheat_model;

/* The model from the SI parameters (schema order). */
void tl_minheat_model_init(tl_minheat_model *m, const double *si);

/* (5.110) the integrand f_k + w (n - n_m)|_{n > n_m} at x = (V, theta, h). */
double tl_minheat_integrand(const tl_minheat_model *m, const double *x);

/* (5.112) lambda' = -dH/dx at x, roll u, adjoint lam (3 each). */
int tl_minheat_adjoint(const tl_minheat_model *m, const double *x, double u,
                       const double *lam, double *lamdot);

/* (5.114) dH/du. */
double tl_minheat_dHdu(const tl_minheat_model *m, const double *x, double u,
                       const double *lam);

/* The gradient method's problem (5.107)-(5.114) on m (kept by p->user). */
void tl_minheat_grad_problem(tl_minheat_model *m, tl_grad_problem *p);

/* A flight of the roll program tab, as entry2d flies it, with the penalty
 * integral: Q (4.29), P = int (n - n_m)|_{n > n_m} dt, J = Q + w P, the
 * largest n (sampled every second and at the end) and t_k. */
typedef struct tl_minheat_flight {
    double Q, P, J, n_max, t_end;
} tl_minheat_flight;

tl_status tl_minheat_fly(tl_minheat_model *m, const tl_roll_table *tab, double rtol,
                         tl_minheat_flight *out, tl_error *err);

#endif
