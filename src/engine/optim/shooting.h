/* trajlab: the shooting method of section 5.3, (5.41)-(5.42).
 *
 * The maximum principle turns an optimal-control problem into a
 * boundary-value problem: the initial state is given, the initial adjoints
 * are not, and at the end the terminal conditions (5.28), the
 * transversality conditions (5.37) and, with a free final time, H = 0
 * (5.39) must hold. Shooting guesses the unknowns z (the initial adjoints
 * (5.41), optionally with free parameters such as t_k or switch times),
 * lets the caller integrate the state and adjoint systems with the control
 * of max H (5.34) and return the misses Psi(z) of those end conditions, and
 * solves Psi(z) = 0 (5.42):
 *
 *   TL_SHOOT_NEWTON   the book's Newton, z <- z - Psi_z^-1 Psi, with the
 *                     Jacobian Psi_z by finite differences (each z_j
 *                     perturbed in turn, as the book says, L3541-L3561) and
 *                     the step halved while ||Psi|| does not decrease;
 *   TL_SHOOT_KINSOL   Newton with a line search by KINSOL (targeting.h);
 *   TL_SHOOT_LM       Levenberg-Marquardt on sum (psiscale_i Psi_i)^2
 *                     (targeting.h), which also finds the least miss of a
 *                     problem that has no solution.
 *
 * Every accepted iterate is one record of the caller's iteration log
 * (optim/iterlog.h): functional ||Psi||_2 (unscaled), violation
 * max_i |psiscale_i Psi_i| (1 where the largest miss equals its tolerance),
 * step max_j zscale_j |dz_j| (NAN at the first); the best iterate is the
 * one of the least violation. A stop asked by the user (log->stop) ends the
 * solve at once with the best iterate in z.
 */
#ifndef TL_OPTIM_SHOOTING_H
#define TL_OPTIM_SHOOTING_H

#include <stddef.h>

#include "optim/iterlog.h"
#include "optim/targeting.h"
#include "status.h"

#define TL_SHOOT_MAXN TL_TGT_MAXN

/* Psi(z): the misses of the end conditions (n of them). Returns 0 when
 * defined, > 0 when undefined at z (e.g. a negative t_k: the step is
 * halved), < 0 for a fatal failure (the solve ends with TL_ESOLVER). */
typedef int (*tl_shoot_fn)(const double *z, double *psi, void *user);

typedef enum tl_shoot_method { TL_SHOOT_NEWTON = 0, TL_SHOOT_KINSOL, TL_SHOOT_LM } tl_shoot_method;

typedef struct tl_shoot_opts {
    tl_shoot_method method;
    const double *zscale;   /* n positive scales of z, or NULL: ones */
    const double *psiscale; /* n positive scales of Psi (1/tolerance of each), or NULL: ones */
    const double *lo, *hi;  /* a box of z (LM keeps inside; Newton refuses
                               points outside as undefined), or NULL: none */
    double tol;             /* converged: max_i |psiscale_i Psi_i| <= tol */
    long max_iter;          /* Newton (or LM) iterations */
    int max_halvings;       /* step halvings per Newton iteration */
    double fd_rel;          /* finite-difference step: fd_rel max(|z_j|, 1/zscale_j) */
} tl_shoot_opts;

/* Defaults: own Newton, no scales, no box, tol 1e-10, 50 iterations,
 * 30 halvings, fd_rel 1e-7. */
void tl_shoot_opts_default(tl_shoot_opts *o);

typedef struct tl_shoot_report {
    long iterations; /* accepted iterates after the start */
    long nfev;       /* evaluations of Psi, differences included */
    double psinorm;  /* the violation (scaled max miss) at the returned z */
    double psi[TL_SHOOT_MAXN]; /* Psi at the returned z */
    int converged;
    char reason[64]; /* why it stopped: "converged", "no decrease after 30 halvings", ... */
} tl_shoot_report;

/* Solves Psi(z) = 0 from the guess in z (n unknowns, 1..TL_SHOOT_MAXN),
 * recording into log (may be NULL). On return z holds the solution, or
 * the best iterate.
 *   TL_OK       converged
 *   TL_ENOCONV  no convergence (singular Jacobian, no decrease, iteration
 *               limit): err says why, rep->psinorm how far it got
 *   TL_ECANCEL  the user stopped it (log->stop): z is the best iterate
 *   TL_EINVAL   bad arguments, or Psi undefined at the guess
 *   TL_ESOLVER  Psi failed fatally
 *   TL_ENOMEM   out of memory (the log) */
tl_status tl_shoot_solve(size_t n, tl_shoot_fn f, void *user, double *z,
                         const tl_shoot_opts *o, tl_iterlog *log, tl_shoot_report *rep,
                         tl_error *err);

#endif
