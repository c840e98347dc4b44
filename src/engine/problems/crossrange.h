/* crossrange: the pieces of section 5.8's problem that the tests check on
 * their own (private to src/engine/problems/ and the tests).
 *
 * The state of the optimisation is (5.93)'s x = (V, theta, psi, h, phi)
 * (x4 is the height h = r - R_З, which has the same derivatives as r),
 * the control u = gamma (rad). All values SI.
 */
#ifndef TL_CROSSRANGE_H
#define TL_CROSSRANGE_H

#include "models/entry_model.h"
#include "optim/gradient.h"

enum { TL_CR_V, TL_CR_THETA, TL_CR_PSI, TL_CR_H, TL_CR_PHI, TL_CR_NX };

/* The capsule and the side: side = +1 for a bank to the right (gamma > 0,
 * the crossrange to the south, phi < 0), -1 to the left. J = side R phi(t_k)
 * / L_ref, i.e. minus the crossrange in km. */
typedef struct tl_cr_model {
    tl_entry_case c; /* entry's capsule; c.roll is set per call, c.table NULL */
    double side;
} tl_cr_model;

/* (5.93) = (4.24)-(4.25) by tl_entry_rates: xdot of the 5 states. */
int tl_cr_rates(tl_cr_model *m, double t, const double *x, double gamma, double *xdot);

/* (5.101) lamdot = -dH/dx = -(df/dx)^T lambda, every term kept. */
int tl_cr_adjoint(const tl_cr_model *m, const double *x, double gamma, const double *lam,
                  double *lamdot);

/* dH/dgamma of (5.100). */
double tl_cr_dHdu(const tl_cr_model *m, const double *x, double gamma, const double *lam);

/* df_i/dx_j into A[i*5 + j]: the Jacobian the adjoint is made of. */
void tl_cr_jacobian(const tl_cr_model *m, const double *x, double gamma, double *A);

/* The whole problem for the gradient method: the model, the callbacks,
 * the options, from the problem's parameters in SI (schema order of
 * tl_problem_crossrange). w must stay where it is (gp points into it). */
typedef struct tl_cr_run {
    tl_cr_model m;
    tl_grad_problem gp;
    tl_grad_opts go;
    double roll0, alpha, du_max, umin, umax, x0[TL_CR_NX];
} tl_cr_run;

void tl_cr_setup(const double *si, tl_cr_run *w);

#endif
