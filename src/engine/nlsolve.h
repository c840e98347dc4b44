/* trajlab: small nonlinear systems F(x) = 0, n <= TL_NL_MAXN.
 *
 * Two methods behind one interface: KINSOL (Newton with a line search, the
 * Jacobian by KINSOL's difference quotients over a dense direct solver,
 * refreshed every iteration; the default) and an own damped Newton with
 * forward differences, whose steps a student can follow through the
 * iteration callback. Both stop on the same tests:
 *
 *   converged   ||F||  = max_i |fscale_i F_i(x)|  <= fnormtol
 *   stalled     scaled step max_i |dx_i| / (|x_i| + 1/xscale_i) <= scsteptol
 *               (a stalled run with ||F|| > fnormtol has not converged)
 *
 * Use: the launch targeting (2 unknowns, pitch increment and pitch rate,
 * so that h = h* and the flight-path angle is 0 at engine cutoff) with
 * fscale = (1e-3 /m, 180/pi /rad), so that ||F|| reads in km and degrees,
 * and relfunc near the relative tolerance of the ODE solve inside F.
 */
#ifndef TL_NLSOLVE_H
#define TL_NLSOLVE_H

#include <stddef.h>

#include "status.h"

#define TL_NL_MAXN 16

/* F(x). Returns 0 on success, > 0 if F is undefined at x (recoverable:
 * the solver tries a shorter step), < 0 for a fatal failure. A non-finite
 * F counts as > 0. */
typedef int (*tl_nl_fn)(const double *x, double *F, void *user);

/* Called after each accepted iterate: iteration 0 is the initial guess.
 * fnorm is ||F|| as above, x the iterate. Nonzero return stops the solve
 * with TL_ECANCEL. */
typedef int (*tl_nl_iter_fn)(void *ctx, long iteration, double fnorm,
                             const double *x);

typedef enum tl_nl_method { TL_NL_KINSOL = 0, TL_NL_NEWTON } tl_nl_method;

typedef struct tl_nl_opts {
    tl_nl_method method;
    double fnormtol;       /* ||F|| tolerance (default 1e-10) */
    double scsteptol;      /* scaled step tolerance (default 1e-12) */
    long max_iter;         /* Newton iterations (default 200) */
    double relfunc;        /* relative error of F: finite-difference steps are
                              sqrt(relfunc) relative; 0: machine epsilon */
    double max_step;       /* longest scaled step ||xscale dx||_2; 0: 1000
                              max(||xscale x0||_2, 1) as KINSOL */
    const double *xscale;  /* optional positive scales of x (NULL: ones) */
    const double *fscale;  /* optional positive scales of F (NULL: ones) */
    tl_nl_iter_fn iter;    /* optional */
    void *iter_ctx;
} tl_nl_opts;

/* Fills opts with the defaults above. */
void tl_nl_opts_default(tl_nl_opts *opts);

typedef struct tl_nl_problem {
    size_t n;      /* number of unknowns and equations, 1..TL_NL_MAXN */
    tl_nl_fn f;
    void *user;    /* passed to f */
} tl_nl_problem;

typedef struct tl_nl_report {
    long iterations;          /* Newton iterations */
    long nfev;                /* evaluations of F, differences included */
    double fnorm;             /* ||F|| at the returned x */
    double F[TL_NL_MAXN];     /* F at the returned x */
    char reason[32];          /* KINSOL's flag name (KIN_SUCCESS, ...) or
                                 the own method's (NEWTON_SUCCESS, ...) */
} tl_nl_report;

/* Solves F(x) = 0 from the initial guess in x. On return x holds the
 * solution (TL_OK), or the point with the smallest ||F|| evaluated
 * (TL_ENOCONV: with the solver's reason in err and rep->reason).
 *   TL_OK       ||F|| <= fnormtol
 *   TL_EINVAL   a bad argument (message names it)
 *   TL_ENOCONV  no convergence: line search failed, step stalled, singular
 *               Jacobian, max_iter reached
 *   TL_ESOLVER  f failed (< 0) or KINSOL failed otherwise
 *   TL_ECANCEL  the iteration callback asked to stop
 *   TL_ENOMEM   out of memory (KINSOL) */
tl_status tl_nl_solve(const tl_nl_problem *prob, double *x,
                      const tl_nl_opts *opts, tl_nl_report *rep,
                      tl_error *err);

#endif
