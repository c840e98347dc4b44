/* trajlab: a small targeting system F(x) = 0 (n <= TL_TGT_MAXN unknowns,
 * as many equations), solved in steps that a caller combines:
 *
 *   - Newton's method (KINSOL, or nlsolve's own damped Newton) from a start;
 *   - Levenberg-Marquardt on phi = sum (fscale_i F_i)^2 inside a box of x
 *     (where x sits on a bound of the box and the step points out, only the
 *     other unknowns move: an active set);
 *   - evaluations of F through a cache of the recent ones.
 *
 * Each accepted iterate is one row of the iteration history (the series
 * columns tl_tgt_history_cols: iteration, functional, constraint violation,
 * step), one call of the caller's iterate hook and one progress report
 * (fraction unknown, the iteration number, the functional). A nonzero
 * progress answer stops every later step at once (tl_tgt->stop, TL_ECANCEL).
 *
 * The functional of a targeting is its miss, ||F|| = max_i |fscale_i F_i|
 * (1 where the largest miss equals its tolerance 1/fscale_i); the
 * constraint violation is how far x lies outside the box (scaled by
 * xscale; 0 inside); the step is the scaled step max_i xscale_i |dx_i| from
 * the previous iterate of the same solve (0 at a solve's first).
 *
 * Use: the ascent lab's targeting of the pitch program (h = h*, theta_m = 0
 * at V = V*, (1.60)); chapter 5's boundary-value problems.
 */
#ifndef TL_OPTIM_TARGETING_H
#define TL_OPTIM_TARGETING_H

#include <stddef.h>

#include "nlsolve.h"
#include "progress.h"
#include "series.h"
#include "status.h"

#define TL_TGT_MAXN 4
#define TL_TGT_CACHE 8

/* The columns of the iteration history a targeting writes. */
enum { TL_TGT_H_ITER, TL_TGT_H_FUNCTIONAL, TL_TGT_H_VIOLATION, TL_TGT_H_STEP, TL_TGT_H_N };
extern const tl_column tl_tgt_history_cols[TL_TGT_H_N];

/* Called with every accepted iterate (before the history row and the
 * progress report): its number, x and F. Nonzero stops (TL_ENOMEM). */
typedef int (*tl_tgt_iterate_fn)(void *ctx, long iteration, const double *x, const double *F);

typedef struct tl_tgt {
    /* The caller's: */
    size_t n;
    tl_nl_fn f;     /* F(x): 0 defined, > 0 undefined at x, < 0 fatal (then
                       f has set err, or the solve reports TL_ESOLVER) */
    void *user;
    const double *xscale, *fscale; /* positive, n each */
    const double *lo, *hi;         /* the box of x (n each) */
    unsigned active;               /* bit j: on a bound of x_j with the LM
                                      step pointing out, x_j stays and the
                                      others move (active set); without it
                                      the step is only cut back to the box */
    double tol;                    /* ||F|| <= tol: converged */
    tl_progress progress;
    tl_series *history;            /* columns tl_tgt_history_cols, or NULL */
    tl_tgt_iterate_fn iterate;     /* may be NULL */
    void *iterate_ctx;
    /* The solver's: */
    long iter;      /* accepted iterates so far (history rows) */
    double last_fnorm; /* ||F|| of the last iterate (NAN before one) */
    int stop;       /* f failed, cancelled or out of memory: see err */
    tl_error err;
    int ncache;
    double cache_x[TL_TGT_CACHE][TL_TGT_MAXN], cache_F[TL_TGT_CACHE][TL_TGT_MAXN];
    double prev_x[TL_TGT_MAXN];
    int have_prev;
} tl_tgt;

/* Fills t with the caller's part (the rest zero; no history, no progress,
 * no hook: set those fields after). */
void tl_tgt_init(tl_tgt *t, size_t n, tl_nl_fn f, void *user, const double *xscale,
                 const double *fscale, const double *lo, const double *hi, double tol);

/* ||F|| = max_i |fscale_i F_i| and phi = sum_i (fscale_i F_i)^2. */
double tl_tgt_fnorm(const tl_tgt *t, const double *F);
double tl_tgt_phi(const tl_tgt *t, const double *F);

/* Evaluates F at x (f's answer); a defined F goes into the cache, a fatal
 * one sets t->stop. */
int tl_tgt_eval(tl_tgt *t, const double *x, double *F);
/* F at x from the cache, or evaluated. */
int tl_tgt_lookup(tl_tgt *t, const double *x, double *F);

/* Records the accepted iterate x with its F: the hook, the history row, the
 * progress report. Returns nonzero (and sets t->stop) to stop. */
int tl_tgt_record(tl_tgt *t, const double *x, const double *F);

/* Newton from x0 with the caller's nlsolve options (method, tolerances,
 * iteration limit; scales and the iteration callback are set here). On
 * return x holds the solver's final point; *defined says whether F is
 * defined there (then F holds it). Returns 1 when ||F|| <= tol there, 0
 * when not, -1 when the targeting must stop (t->stop, t->err). */
int tl_tgt_newton(tl_tgt *t, const double *x0, const tl_nl_opts *base, double *x, double *F,
                  int *defined);

/* Levenberg-Marquardt on phi from x, kept in the box, at most max_iter
 * iterations. On return x is the best point found and F its miss; returns
 * 1 if F is defined there, 0 if not (F undefined at the start). */
int tl_tgt_lm(tl_tgt *t, double *x, double *F, int max_iter);

/* Puts x into the box. */
void tl_tgt_clamp(const tl_tgt *t, double *x);

#endif
