/* trajlab: the gradient method of optimal control (section 5.4), with the
 * penalty functions of 5.5 entering through the problem's F and G.
 *
 * The problem (5.26)-(5.29), (5.45): x' = f(t, x, u), x(t0) = x0, the motion
 * ends where phi(x) crosses zero (t_k free), J = int F dt + G(x(t_k)) is
 * minimised over u(t) in the box U_m. With H = lambda . f - F (5.32):
 *
 *   1. forward pass: x(t) and J with u^(k) (CVODE or RK4; the solution kept
 *      as dense output);
 *   2. at t_k: mu = -(F + G')/phi' (5.49), lambda(t_k) = -dG/dx - mu dphi/dx
 *      (5.48);
 *   3. backward pass: lambda' = -dH/dx (5.35) integrated by CVODE from t_k
 *      back to t0 on the stored forward solution;
 *   4. the update (5.51) du_j = alpha_j dH/du_j at the grid nodes, each
 *      limited to |du_j| <= du_max_j (5.53) and kept in U_m (5.55);
 *   5. (5.54): when J does not decrease, the step is halved (u^(k-1) +
 *      du/2, du/4, ...);
 *   6. the stopping rule (5.56): |J^(k+1) - J^(k)| <= eps_J and
 *      max_t |u^(k+1) - u^(k)| <= delta_u, or the iteration limit; the step
 *      there is the whole step of (5.51)-(5.55), before any halving (a much
 *      halved step is small away from the optimum too).
 *
 * The first variation is dJ = -int dH/du du dt ((5.50), for an F, G and phi
 * as above), so tl_grad_gradient gives the gradient of J with respect to the
 * node values of u as -int dH/du hat_j(t) dt: the check of an adjoint is
 * that this matches a finite-difference gradient of J.
 *
 * The control: nu functions on the grid t_j = t0 + j h (j = 0..nnodes-1),
 * linear between the nodes and held after the last (as entry2d reads a roll
 * table); the grid must reach beyond t_k (tmax at most t0 + (nnodes-1) h).
 */
#ifndef TL_OPTIM_GRADIENT_H
#define TL_OPTIM_GRADIENT_H

#include <stddef.h>

#include "ode.h"
#include "optim/iterlog.h"
#include "status.h"

#define TL_GRAD_MAXX 12 /* states */
#define TL_GRAD_MAXU 4  /* controls */

typedef struct tl_grad_problem {
    size_t nx, nu;
    double t0;
    const double *x0;
    double tmax;      /* no end by then: the forward pass fails (infeasible) */
    void *user;
    /* (5.26): 0 on success, nonzero where the model is undefined */
    int (*f)(void *user, double t, const double *x, const double *u, double *xdot);
    /* the integrand F of J (may be NULL: 0) */
    double (*F)(void *user, double t, const double *x, const double *u);
    /* (5.35) lamdot = -dH/dx at (t, x, u, lambda) */
    int (*adjoint)(void *user, double t, const double *x, const double *u,
                   const double *lam, double *lamdot);
    /* dH/du_j (5.50), nu values */
    int (*dHdu)(void *user, double t, const double *x, const double *u, const double *lam,
                double *g);
    /* (5.45) the end: phi(x) = 0, crossing in phi_direction (+1 rising,
     * -1 falling, 0 both); G(x) (may be NULL: 0) and the gradients of both
     * (dGdx may be NULL when G is) */
    double (*phi)(void *user, const double *x);
    int phi_direction;
    double (*G)(void *user, const double *x);
    void (*dGdx)(void *user, const double *x, double *g);
    void (*dphidx)(void *user, const double *x, double *g);
    /* the box U_m (nu each), or NULL: unbounded */
    const double *umin, *umax;
    /* the constraint violation shown with each iterate (may be NULL: NAN):
     * the largest of path() over the forward samples and end() at t_k */
    double (*path_violation)(void *user, double t, const double *x, const double *u);
    double (*end_violation)(void *user, const double *x);
} tl_grad_problem;

typedef struct tl_grad_opts {
    size_t nnodes;          /* control nodes, 2.. */
    double h;               /* node spacing, s */
    const double *alpha;    /* (5.51) step factors alpha_j (nu), > 0 */
    const double *du_max;   /* (5.53) step limits (nu), > 0 */
    int adapt;              /* 1: alpha doubles after a step taken whole and
                               halves with every halving (0: the book's
                               constant alpha) */
    double eps_J, delta_u;  /* (5.56) */
    long max_iter;          /* iterations (improvements of u) */
    int max_halvings;       /* (5.54): at most this many halvings (default 12) */
    tl_ode_method method;   /* forward pass: CVODE (default) or RK4 */
    double rk4_step;        /* RK4 step (default h) */
    double rtol, atol;      /* CVODE (defaults 1e-8, 1e-8 scaled by the problem) */
    const double *atol_x;   /* per-state absolute tolerances (nx), or NULL */
    const double *atol_lam; /* per-adjoint absolute tolerances (nx), or NULL */
    double max_work;        /* integration steps of all passes together before
                               the method stops (0: TL_GRAD_MAX_WORK) */
} tl_grad_opts;

/* The default work of one minimisation: 2e6 integration steps, about
 * 5 s (the book's problems take 1e4-1e5). */
#define TL_GRAD_MAX_WORK 2e6

/* The defaults above (nnodes, h, alpha, du_max, eps_J, delta_u and
 * max_iter are left for the caller). */
void tl_grad_opts_default(tl_grad_opts *o);

typedef struct tl_grad_out {
    double J;                  /* at the final (best) control */
    double t_end;              /* t_k */
    double x_end[TL_GRAD_MAXX];
    double violation;          /* of the final control (NAN: no hook) */
    long iterations;           /* improvements made */
    long nforward, nbackward;  /* passes */
    int converged;             /* (5.56) met */
    int stalled;               /* no decrease after max_halvings: stopped */
    int work_limited;          /* stopped at the work budget max_work */
    double J_first;            /* J of the starting control */
} tl_grad_out;

/* Minimises J from the control u (nnodes x nu, row-major: u[j*nu + i]),
 * which holds the best control on return (also after a user stop: the
 * log's stop). TL_OK unless the starting control fails (TL_EINFEASIBLE:
 * no end before tmax, the model undefined; TL_ESOLVER), TL_ENOMEM. */
tl_status tl_grad_minimize(const tl_grad_problem *p, const tl_grad_opts *o, double *u,
                           tl_iterlog *log, tl_grad_out *out, tl_error *err);

/* One forward pass: J, t_k and x(t_k) of the control u (out->J, t_end,
 * x_end, violation; the rest untouched). */
tl_status tl_grad_evaluate(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           tl_grad_out *out, tl_error *err);

/* The gradient of J with respect to the node values of u by the adjoint:
 * dJ/du_{j,i} = -int dH/du_i hat_j(t) dt over [t0, t_k] (nnodes x nu into
 * grad; nodes beyond t_k get 0), with J into *J. */
tl_status tl_grad_gradient(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           double *grad, double *J, tl_error *err);

/* u at the time s = t - t0 from the start (linear between the nodes, held
 * at both ends) of a control on the grid of o. */
void tl_grad_control_at(const tl_grad_opts *o, size_t nu, const double *u, double s,
                        double *ut);

#endif
