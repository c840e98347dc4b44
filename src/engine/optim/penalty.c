/* trajlab: penalty functions (5.43), (5.58)-(5.59) (see penalty.h). */
#include "optim/penalty.h"

#include <math.h>

double tl_penalty(size_t n, const double *w, const double *psi)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += w[i] * psi[i] * psi[i];
    return s;
}

double tl_penalty_point(size_t n, const double *w, const double *z, const size_t *idx,
                        const double *x, size_t nx, double *grad)
{
    double s = 0;
    if (grad)
        for (size_t k = 0; k < nx; k++)
            grad[k] = 0;
    for (size_t i = 0; i < n; i++) {
        double d = z[i] - x[idx[i]];
        s += w[i] * d * d;
        if (grad)
            grad[idx[i]] += -2.0 * w[i] * d;
    }
    return s;
}

double tl_penalty_miss_bound(double Phi, double w)
{
    return w > 0 && Phi >= 0 ? sqrt(Phi / w) : NAN;
}

#define TL_PENALTY_MAXRES 16

typedef struct bvp_ctx {
    tl_penalty_residual_fn res;
    void *user;
    size_t nres;
    const double *w;
} bvp_ctx;

static int bvp_phi(void *user, const double *z, double *f, double *violation, tl_error *err)
{
    bvp_ctx *c = user;
    double psi[TL_PENALTY_MAXRES];
    int rc = c->res(c->user, z, psi, err);
    if (rc != 0)
        return rc;
    *f = tl_penalty(c->nres, c->w, psi); /* (5.43) */
    double v = 0;
    for (size_t i = 0; i < c->nres; i++)
        v = fmax(v, sqrt(c->w[i]) * fabs(psi[i]));
    *violation = v;
    return 0;
}

tl_status tl_penalty_bvp_minimize(tl_penalty_residual_fn res, void *user, size_t nres,
                                  const double *w, const double *z0, const tl_cd_opts *o,
                                  tl_iterlog *log, tl_cd_out *out, tl_error *err)
{
    if (nres < 1 || nres > TL_PENALTY_MAXRES)
        return tl_error_set(err, TL_EINVAL, "penalty method: %zu conditions (1 to %d)", nres,
                            TL_PENALTY_MAXRES);
    bvp_ctx c = {res, user, nres, w};
    return tl_cd_minimize(bvp_phi, &c, z0, o, log, out, err);
}
