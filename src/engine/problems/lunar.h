/* trajlab: the lunar landing (5.10), the parts its test reaches: the
 * model and the penalty method's gradient problem (problems/lunar.c). */
#ifndef TL_PROBLEMS_LUNAR_H
#define TL_PROBLEMS_LUNAR_H

#include <stddef.h>

#include "optim/gradient.h"
#include "status.h"

/* The data in SI; x0 the start (5.116). */
typedef struct lunar {
    double mu, R, I, mdot_max, m0, w;
    double x0[5];
    int book_adjoint;
} lunar;

/* The gradient method's problem and options: the control grid reaches
 * twice the burn-to-empty time past the coast's impact. */
typedef struct pen_setup {
    tl_grad_problem p;
    tl_grad_opts o;
    double alpha[2], du_max[2], umin[2], umax[2];
    size_t nnodes;
} pen_setup;

/* From the shown values (schema order): the model, the coast's impact
 * time, the gradient problem (whose user is L, so L must stay put) and
 * the start control u^(0) (malloc'ed into *u, ps->nnodes x 2). */
tl_status tl_lunar_penalty_setup(const double *shown, lunar *L, pen_setup *ps, double **u,
                                 tl_error *err);

#endif
