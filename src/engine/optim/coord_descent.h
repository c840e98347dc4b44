/* trajlab: coordinate descent with quadratic interpolation-extrapolation,
 * the book's minimiser of a penalty function (5.3, (5.44); the procedure
 * sqroot of Appendix A).
 *
 * Along each coordinate in turn, F is evaluated at x - d, x and x + d and
 * the vertex of the parabola through them, (5.44)
 *     x_m = [F0 (2x + d) - 4 F1 x + F2 (2x - d)] / (2 (F0 - 2 F1 + F2)),
 * is tried; the coordinate moves to the best of x_m, x - d, x, x + d
 * (the book's safeguard: a vertex that is a maximum, or an extrapolation
 * too far, is never taken when it is worse). An iteration is one sweep over
 * all coordinates; the descent stops when every |x_m - x| < eps in a sweep
 * (converged) or after max_iter sweeps. When the best F is still above
 * f_ok, it restarts from the next of the caller's other guesses and keeps
 * the best point of all starts.
 *
 * With a fixed d the descent settles where F(x - d) = F(x + d): the minimum
 * of a quadratic, but O(d^2) off it for any other F. The book's method keeps
 * d; refine > 0 instead divides every d by 10 whenever a sweep settles,
 * down to d_i * refine, and only then stops.
 *
 * Each sweep is one record of the iteration log (functional = the best F,
 * its violation, step = max |Δx_i| / d_i of the sweep). A stop of the log
 * (the user) ends the descent at once with the best point so far.
 */
#ifndef TL_OPTIM_COORD_DESCENT_H
#define TL_OPTIM_COORD_DESCENT_H

#include <stddef.h>

#include "optim/iterlog.h"
#include "status.h"

#define TL_CD_MAXN 64

/* F at x: 0 with *f set (and *violation, which may be left NAN when the
 * problem has none); > 0 when F is undefined at x (that point is never
 * taken); < 0 fatal (err set; the descent stops with it). */
typedef int (*tl_cd_fn)(void *user, const double *x, double *f, double *violation,
                        tl_error *err);

typedef struct tl_cd_opts {
    size_t n;               /* unknowns, 1..TL_CD_MAXN */
    const double *d;        /* half-step along each coordinate (> 0); book 0.02 */
    double eps;             /* book 1e-6 */
    long max_iter;          /* sweeps per start; book 100 */
    const double *lo, *hi;  /* a box kept by every trial point, or NULL */
    double f_ok;            /* restart while the best F > f_ok (INFINITY: never) */
    double refine;          /* 0: the book's fixed d; else down to d_i refine */
    size_t nrestarts;       /* other starting guesses, nrestarts x n, row-major */
    const double *restarts;
} tl_cd_opts;

typedef struct tl_cd_out {
    double x[TL_CD_MAXN];   /* the best point of all starts */
    double f, violation;    /* F and the violation there */
    long iterations;        /* sweeps, all starts */
    long nfev;              /* evaluations of F */
    int converged;          /* the start that gave x ended by the eps rule */
    size_t starts;          /* starts made (1 + restarts used) */
} tl_cd_out;

/* Minimises F from x0. TL_OK when a defined point was found (converged or
 * not: see out->converged; a user stop: log->stop), TL_EINFEASIBLE when F
 * is undefined at every start, TL_ENOMEM, or the fatal status of F (err). */
tl_status tl_cd_minimize(tl_cd_fn f, void *user, const double *x0, const tl_cd_opts *o,
                         tl_iterlog *log, tl_cd_out *out, tl_error *err);

/* (5.44) the vertex of the parabola through (x - d, F0), (x, F1),
 * (x + d, F2); NAN when the three are on a line. */
double tl_cd_parabola_vertex(double x, double d, double F0, double F1, double F2);

#endif
