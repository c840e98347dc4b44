/* trajlab: the gradient method (5.4) (see gradient.h). STUB: being written. */
#include "optim/gradient.h"

#include <math.h>
#include <string.h>

void tl_grad_opts_default(tl_grad_opts *o)
{
    memset(o, 0, sizeof *o);
    o->max_halvings = 12;
    o->method = TL_ODE_CVODE;
    o->rtol = 1e-8;
    o->atol = 1e-8;
}

void tl_grad_control_at(const tl_grad_opts *o, size_t nu, const double *u, double t, double *ut)
{
    (void)o; (void)t;
    for (size_t i = 0; i < nu; i++)
        ut[i] = u[i];
}

tl_status tl_grad_evaluate(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           tl_grad_out *out, tl_error *err)
{
    (void)p; (void)o; (void)u; (void)out;
    return tl_error_set(err, TL_ESOLVER, "gradient method: not yet built");
}

tl_status tl_grad_gradient(const tl_grad_problem *p, const tl_grad_opts *o, const double *u,
                           double *grad, double *J, tl_error *err)
{
    (void)p; (void)o; (void)u; (void)grad; (void)J;
    return tl_error_set(err, TL_ESOLVER, "gradient method: not yet built");
}

tl_status tl_grad_minimize(const tl_grad_problem *p, const tl_grad_opts *o, double *u,
                           tl_iterlog *log, tl_grad_out *out, tl_error *err)
{
    (void)p; (void)o; (void)u; (void)log; (void)out;
    return tl_error_set(err, TL_ESOLVER, "gradient method: not yet built");
}
