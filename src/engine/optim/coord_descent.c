/* trajlab: parabolic coordinate descent (5.44) (see coord_descent.h). */
#include "optim/coord_descent.h"

#include <math.h>
#include <string.h>

double tl_cd_parabola_vertex(double x, double d, double F0, double F1, double F2)
{
    double den = 2.0 * (F0 - 2.0 * F1 + F2);
    if (den == 0.0 || !isfinite(den))
        return NAN;
    return (F0 * (2.0 * x + d) - 4.0 * F1 * x + F2 * (2.0 * x - d)) / den;
}

typedef struct cd_run {
    tl_cd_fn f;
    void *user;
    const tl_cd_opts *o;
    tl_iterlog *log;
    tl_cd_out *out;
    tl_error *err;
    int fatal; /* F failed fatally: its status */
} cd_run;

static double clamp_coord(const tl_cd_opts *o, size_t i, double v)
{
    if (o->lo && v < o->lo[i])
        v = o->lo[i];
    if (o->hi && v > o->hi[i])
        v = o->hi[i];
    return v;
}

/* F at x: 1 defined (*fv, *viol), 0 undefined, -1 stop (fatal or user). */
static int eval(cd_run *r, const double *x, double *fv, double *viol)
{
    if (r->log->stop)
        return -1;
    *viol = NAN;
    int rc = r->f(r->user, x, fv, viol, r->err);
    r->out->nfev++;
    if (rc < 0) {
        r->fatal = 1;
        return -1;
    }
    if (r->log->stop)
        return -1;
    return rc == 0 && isfinite(*fv) ? 1 : 0;
}

/* One start from x (f1, v1: F and violation there). Returns 1 converged,
 * 0 at the sweep limit, -1 stopped; x, f1, v1 always hold the best point
 * of this start (F never increases: the current point is a candidate). */
static int descend(cd_run *r, double *x, double *f1, double *v1)
{
    const tl_cd_opts *o = r->o;
    double dd[TL_CD_MAXN], shrink = 1;
    for (size_t i = 0; i < o->n; i++)
        dd[i] = o->d[i];
    for (long it = 0; it < o->max_iter; it++) {
        int settled = 1;
        double step = 0;
        for (size_t i = 0; i < o->n; i++) {
            double xi = x[i], d = dd[i];
            double cand[3] = {clamp_coord(o, i, xi - d), clamp_coord(o, i, xi + d), NAN};
            double fc[3] = {NAN, NAN, NAN}, vc[3] = {NAN, NAN, NAN};
            int ok[3] = {0, 0, 0};
            for (int k = 0; k < 2; k++) {
                x[i] = cand[k];
                int e = eval(r, x, &fc[k], &vc[k]);
                if (e < 0) {
                    x[i] = xi;
                    return -1;
                }
                ok[k] = e;
            }
            /* (5.44) with F0 = F(x - d), F1 = F(x), F2 = F(x + d); only
             * where both neighbours are defined and lie at +-d. */
            if (ok[0] && ok[1] && cand[0] == xi - d && cand[1] == xi + d) {
                double xm = tl_cd_parabola_vertex(xi, d, fc[0], *f1, fc[1]);
                if (isfinite(xm)) {
                    cand[2] = clamp_coord(o, i, xm);
                    x[i] = cand[2];
                    int e = eval(r, x, &fc[2], &vc[2]);
                    if (e < 0) {
                        x[i] = xi;
                        return -1;
                    }
                    ok[2] = e;
                }
            }
            /* The best of x_m, x - d, x + d and x itself. */
            double xbest = xi, fbest = *f1, vbest = *v1, xm = isfinite(cand[2]) ? cand[2] : xi;
            for (int k = 2; k >= 0; k--)
                if (ok[k] && fc[k] < fbest) {
                    xbest = cand[k];
                    fbest = fc[k];
                    vbest = vc[k];
                }
            x[i] = xbest;
            *f1 = fbest;
            *v1 = vbest;
            if (fabs(xm - xi) > o->eps || !isfinite(cand[2]))
                settled = 0;
            double s = fabs(xbest - xi) / d;
            step = s > step ? s : step;
        }
        r->out->iterations++;
        tl_iterlog_record(r->log, *f1, *v1, step, *f1);
        if (r->log->stop)
            return -1;
        if (settled && o->refine > 0 && shrink * 0.1 >= o->refine * (1 - 1e-12)) {
            shrink *= 0.1;
            for (size_t i = 0; i < o->n; i++)
                dd[i] = o->d[i] * shrink;
            continue;
        }
        if (settled)
            return 1;
    }
    return 0;
}

tl_status tl_cd_minimize(tl_cd_fn f, void *user, const double *x0, const tl_cd_opts *o,
                         tl_iterlog *log, tl_cd_out *out, tl_error *err)
{
    cd_run r = {f, user, o, log, out, err, 0};
    memset(out, 0, sizeof *out);
    out->f = INFINITY;
    out->violation = NAN;
    if (o->n < 1 || o->n > TL_CD_MAXN)
        return tl_error_set(err, TL_EINVAL, "coordinate descent: %zu unknowns (1 to %d)", o->n,
                            TL_CD_MAXN);
    int have = 0;
    for (size_t s = 0; s <= o->nrestarts; s++) {
        if (s > 0 && have && out->f <= o->f_ok)
            break;
        double x[TL_CD_MAXN], f1, v1;
        const double *start = s == 0 ? x0 : o->restarts + (s - 1) * o->n;
        for (size_t i = 0; i < o->n; i++)
            x[i] = clamp_coord(o, i, start[i]);
        int e = eval(&r, x, &f1, &v1);
        if (e < 0)
            break;
        out->starts = s + 1;
        if (e == 0)
            continue;
        if (!have || f1 < out->f) {
            memcpy(out->x, x, o->n * sizeof *x);
            out->f = f1;
            out->violation = v1;
        }
        have = 1;
        int rc = descend(&r, x, &f1, &v1); /* x, f1: never worse than the start */
        if (f1 <= out->f) {
            memcpy(out->x, x, o->n * sizeof *x);
            out->f = f1;
            out->violation = v1;
            out->converged = rc == 1;
        }
        if (rc < 0)
            break;
    }
    if (r.fatal)
        return err->code != TL_OK ? err->code : TL_ESOLVER;
    if (log->stop == TL_ITERLOG_NOMEM)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    if (!have)
        return log->stop ? TL_OK : tl_error_set(err, TL_EINFEASIBLE,
                                                "coordinate descent: F is undefined at every "
                                                "start");
    return TL_OK;
}
