/* trajlab: penalty functions (5.43), (5.58)-(5.59) of sections 5.3 and 5.5.
 *
 * A boundary-value problem Psi(z) = 0 becomes the minimisation of
 *     Phi(z) = sum_i w_i psi_i(z)^2                                  (5.43)
 * (the weights w_i normalise the conditions); a terminal condition of an
 * optimal-control problem enters its functional as
 *     G1 = G + sum_s w_s phi_s(x(t_k))^2                             (5.58)
 * and, to reach a phase point z, phi_s = z_s - x_s(t_k)              (5.59).
 * Large weights slow the minimisation down, small ones leave the end
 * conditions inaccurate (L3723): tl_penalty_miss says how far the
 * conditions are from met at the penalty's minimum. */
#ifndef TL_OPTIM_PENALTY_H
#define TL_OPTIM_PENALTY_H

#include <stddef.h>

#include "optim/coord_descent.h"

/* (5.43) / (5.58): sum_i w_i psi_i^2. */
double tl_penalty(size_t n, const double *w, const double *psi);

/* (5.59) sum_s w_s (z_s - x[idx_s])^2 over the n listed components of x,
 * and, when grad is not NULL, its gradient with respect to x (nx values,
 * zero outside idx): the dG/dx of the gradient method's (5.48). */
double tl_penalty_point(size_t n, const double *w, const double *z, const size_t *idx,
                        const double *x, size_t nx, double *grad);

/* The largest |psi_i| of conditions whose penalty is Phi with weight w_i
 * alone: sqrt(Phi / w_i), the bound a penalty value puts on each miss. */
double tl_penalty_miss_bound(double Phi, double w);

/* The residuals of a boundary-value problem: psi (n values) at z, as
 * tl_cd_fn answers (0 defined, > 0 undefined, < 0 fatal with err set). */
typedef int (*tl_penalty_residual_fn)(void *user, const double *z, double *psi,
                                      tl_error *err);

/* (5.43) minimised by the coordinate descent (5.44): the boundary-value
 * problem Psi(z) = 0 with nres residuals and weights w; the violation of an
 * iterate is max_i sqrt(w_i) |psi_i|. */
tl_status tl_penalty_bvp_minimize(tl_penalty_residual_fn res, void *user, size_t nres,
                                  const double *w, const double *z0, const tl_cd_opts *o,
                                  tl_iterlog *log, tl_cd_out *out, tl_error *err);

#endif
