/* trajlab: the shooting method (5.41)-(5.42) (see shooting.h). */
#include "optim/shooting.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void tl_shoot_opts_default(tl_shoot_opts *o)
{
    *o = (tl_shoot_opts){.method = TL_SHOOT_NEWTON,
                         .tol = 1e-10,
                         .max_iter = 50,
                         .max_halvings = 30,
                         .fd_rel = 1e-7};
}

typedef struct shoot {
    size_t n;
    tl_shoot_fn f;
    void *user;
    const tl_shoot_opts *o;
    double zs[TL_SHOOT_MAXN], ps[TL_SHOOT_MAXN];
    tl_iterlog *log;
    tl_shoot_report *rep;
    int fatal;
    /* the best iterate (least violation) */
    double best_z[TL_SHOOT_MAXN], best_psi[TL_SHOOT_MAXN], best_v;
    double prev_z[TL_SHOOT_MAXN];
    int have_prev;
} shoot;

static int outside(const shoot *s, const double *z)
{
    for (size_t j = 0; j < s->n; j++)
        if ((s->o->lo && z[j] < s->o->lo[j]) || (s->o->hi && z[j] > s->o->hi[j]))
            return 1;
    return 0;
}

/* Psi at z: 0 defined (and finite), 1 undefined, -1 fatal. */
static int eval(shoot *s, const double *z, double *psi)
{
    if (outside(s, z))
        return 1;
    s->rep->nfev++;
    int r = s->f(z, psi, s->user);
    if (r < 0) {
        s->fatal = 1;
        return -1;
    }
    for (size_t i = 0; r == 0 && i < s->n; i++)
        if (!isfinite(psi[i]))
            r = 1;
    return r == 0 ? 0 : 1;
}

static double violation(const shoot *s, const double *psi)
{
    double v = 0.0;
    for (size_t i = 0; i < s->n; i++)
        v = fmax(v, fabs(psi[i]) * s->ps[i]);
    return v;
}

/* The merit whose decrease the halving asks for: sum (psiscale_i Psi_i)^2. */
static double merit(const shoot *s, const double *psi)
{
    double m = 0.0;
    for (size_t i = 0; i < s->n; i++)
        m += (psi[i] * s->ps[i]) * (psi[i] * s->ps[i]);
    return m;
}

/* One accepted iterate into the log and the best. Nonzero: stop. */
static int record(shoot *s, const double *z, const double *psi)
{
    double f2 = 0.0, v = violation(s, psi), step = NAN;
    for (size_t i = 0; i < s->n; i++)
        f2 += psi[i] * psi[i];
    if (s->have_prev) {
        step = 0.0;
        for (size_t j = 0; j < s->n; j++)
            step = fmax(step, fabs(z[j] - s->prev_z[j]) * s->zs[j]);
    }
    memcpy(s->prev_z, z, s->n * sizeof *z);
    s->have_prev = 1;
    if (!(v >= s->best_v)) {
        s->best_v = v;
        memcpy(s->best_z, z, s->n * sizeof *z);
        memcpy(s->best_psi, psi, s->n * sizeof *psi);
    }
    if (!s->log)
        return 0;
    tl_iterlog_record(s->log, sqrt(f2), v, step, v);
    return s->log->stop != 0;
}

/* Solves A x = b (n <= TL_SHOOT_MAXN) by Gaussian elimination with partial
 * pivoting; 0 when A is singular (a pivot below 1e-14 of the largest). */
static int solve_linear(size_t n, double A[TL_SHOOT_MAXN][TL_SHOOT_MAXN], double *b)
{
    double amax = 0.0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            amax = fmax(amax, fabs(A[i][j]));
    if (!(amax > 0.0))
        return 0;
    for (size_t k = 0; k < n; k++) {
        size_t p = k;
        for (size_t r = k + 1; r < n; r++)
            if (fabs(A[r][k]) > fabs(A[p][k]))
                p = r;
        if (!(fabs(A[p][k]) > 1e-14 * amax))
            return 0;
        for (size_t c = 0; c < n; c++) {
            double t = A[k][c];
            A[k][c] = A[p][c];
            A[p][c] = t;
        }
        double t = b[k];
        b[k] = b[p];
        b[p] = t;
        for (size_t r = k + 1; r < n; r++) {
            double f = A[r][k] / A[k][k];
            for (size_t c = k; c < n; c++)
                A[r][c] -= f * A[k][c];
            b[r] -= f * b[k];
        }
    }
    for (size_t k = n; k-- > 0;) {
        for (size_t c = k + 1; c < n; c++)
            b[k] -= A[k][c] * b[c];
        b[k] /= A[k][k];
    }
    return 1;
}

/* Psi_z by forward differences, each z_j perturbed in turn (L3553-L3557);
 * a backward difference where the forward point is undefined. 0: neither
 * defined, -1: fatal. */
static int jacobian(shoot *s, const double *z, const double *psi,
                    double J[TL_SHOOT_MAXN][TL_SHOOT_MAXN])
{
    for (size_t j = 0; j < s->n; j++) {
        double zp[TL_SHOOT_MAXN], pp[TL_SHOOT_MAXN];
        double h = s->o->fd_rel * fmax(fabs(z[j]), 1.0 / s->zs[j]);
        memcpy(zp, z, s->n * sizeof *z);
        zp[j] = z[j] + h;
        int r = eval(s, zp, pp);
        if (r > 0) {
            h = -h;
            zp[j] = z[j] + h;
            r = eval(s, zp, pp);
        }
        if (r != 0)
            return r < 0 ? -1 : 0;
        h = zp[j] - z[j]; /* the step as represented */
        for (size_t i = 0; i < s->n; i++)
            J[i][j] = (pp[i] - psi[i]) / h;
    }
    return 1;
}

#define REASON(s, text) snprintf((s)->rep->reason, sizeof (s)->rep->reason, "%s", (text))

/* The book's Newton (5.42) with step halving. 1 converged, 0 not, -1 stopped. */
static int newton(shoot *s, double *z, double *psi, tl_error *err)
{
    size_t n = s->n;
    for (long it = 0;; it++) {
        if (violation(s, psi) <= s->o->tol) {
            REASON(s, "converged");
            return 1;
        }
        if (it >= s->o->max_iter) {
            tl_error_set(err, TL_ENOCONV,
                         "shooting: no convergence in %ld Newton iterations (||Psi|| = %.3g)",
                         s->o->max_iter, violation(s, psi));
            REASON(s, "iteration limit");
            return 0;
        }
        double J[TL_SHOOT_MAXN][TL_SHOOT_MAXN], dz[TL_SHOOT_MAXN];
        int jr = jacobian(s, z, psi, J);
        if (jr < 0)
            return -1;
        for (size_t i = 0; i < n; i++)
            dz[i] = -psi[i];
        if (jr == 0 || !solve_linear(n, J, dz)) {
            tl_error_set(err, TL_ENOCONV,
                         "shooting: the Jacobian Psi_z is singular at iteration %ld "
                         "(||Psi|| = %.3g)",
                         it, violation(s, psi));
            REASON(s, "singular Jacobian");
            return 0;
        }
        double m0 = merit(s, psi), alpha = 1.0;
        int accepted = 0;
        for (int h = 0; h <= s->o->max_halvings && !accepted; h++, alpha *= 0.5) {
            double zt[TL_SHOOT_MAXN], pt[TL_SHOOT_MAXN];
            for (size_t j = 0; j < n; j++)
                zt[j] = z[j] + alpha * dz[j];
            int r = eval(s, zt, pt);
            if (r < 0)
                return -1;
            if (r == 0 && merit(s, pt) < m0) {
                memcpy(z, zt, n * sizeof *z);
                memcpy(psi, pt, n * sizeof *psi);
                accepted = 1;
            }
        }
        if (!accepted) {
            tl_error_set(err, TL_ENOCONV,
                         "shooting: ||Psi|| = %.3g does not decrease after %d step halvings",
                         violation(s, psi), s->o->max_halvings);
            REASON(s, "no decrease");
            return 0;
        }
        s->rep->iterations++;
        if (record(s, z, psi))
            return -1;
    }
}

/* ---- KINSOL and Levenberg-Marquardt through targeting.h ---------------- */

static int tgt_f(const double *z, double *psi, void *user)
{
    shoot *s = user;
    return eval(s, z, psi);
}

static int tgt_iterate(void *ctx, long iteration, const double *z, const double *psi)
{
    shoot *s = ctx;
    /* Newton's iterate 0 is the start (recorded already); LM records only
     * its accepted steps, from 0 */
    if (iteration == 0 && s->o->method == TL_SHOOT_KINSOL)
        return 0;
    s->rep->iterations++;
    return record(s, z, psi);
}

static int by_targeting(shoot *s, double *z, double *psi, tl_error *err)
{
    size_t n = s->n;
    double lo[TL_SHOOT_MAXN], hi[TL_SHOOT_MAXN];
    for (size_t j = 0; j < n; j++) {
        lo[j] = s->o->lo ? s->o->lo[j] : -HUGE_VAL;
        hi[j] = s->o->hi ? s->o->hi[j] : HUGE_VAL;
    }
    tl_tgt t;
    tl_tgt_init(&t, n, tgt_f, s, s->zs, s->ps, lo, hi, s->o->tol);
    t.iterate = tgt_iterate;
    t.iterate_ctx = s;
    int ok;
    if (s->o->method == TL_SHOOT_KINSOL) {
        tl_nl_opts no;
        tl_nl_opts_default(&no);
        no.method = TL_NL_KINSOL;
        no.fnormtol = s->o->tol;
        no.max_iter = s->o->max_iter;
        no.relfunc = s->o->fd_rel * s->o->fd_rel;
        double z0[TL_SHOOT_MAXN];
        int defined = 0;
        memcpy(z0, z, n * sizeof *z);
        ok = tl_tgt_newton(&t, z0, &no, z, psi, &defined);
        if (ok >= 0 && !defined)
            ok = 0;
    } else {
        ok = tl_tgt_lm(&t, z, psi, (int)s->o->max_iter) && violation(s, psi) <= s->o->tol;
    }
    if (s->fatal || (s->log && s->log->stop))
        return -1;
    if (ok < 0) {
        tl_error_set(err, TL_ENOCONV, "shooting: %s", t.err.msg);
        REASON(s, "targeting stopped");
        return 0;
    }
    if (ok == 1) {
        REASON(s, "converged");
        return 1;
    }
    tl_error_set(err, TL_ENOCONV, "shooting: %s found no root (least ||Psi|| = %.3g)",
                 s->o->method == TL_SHOOT_KINSOL ? TL_N_("KINSOL") : TL_N_("Levenberg-Marquardt"),
                 s->best_v);
    REASON(s, "no root found");
    return 0;
}

tl_status tl_shoot_solve(size_t n, tl_shoot_fn f, void *user, double *z,
                         const tl_shoot_opts *o, tl_iterlog *log, tl_shoot_report *rep,
                         tl_error *err)
{
    tl_shoot_report dummy;
    if (!rep)
        rep = &dummy;
    memset(rep, 0, sizeof *rep);
    rep->psinorm = NAN;
    if (n < 1 || n > TL_SHOOT_MAXN || !f || !z || !o)
        return tl_error_set(err, TL_EINVAL, "shooting: n = %zu unknowns: allowed 1..%d",
                            n, TL_SHOOT_MAXN);
    shoot s = {.n = n, .f = f, .user = user, .o = o, .log = log, .rep = rep,
               .best_v = INFINITY};
    for (size_t j = 0; j < n; j++) {
        s.zs[j] = o->zscale ? o->zscale[j] : 1.0;
        s.ps[j] = o->psiscale ? o->psiscale[j] : 1.0;
        if (!(s.zs[j] > 0.0) || !(s.ps[j] > 0.0))
            return tl_error_set(err, TL_EINVAL, "shooting: scale %zu is not positive", j + 1);
    }
    double psi[TL_SHOOT_MAXN];
    int r = eval(&s, z, psi);
    if (r < 0)
        return tl_error_set(err, TL_ESOLVER, "shooting: Psi failed at the initial guess");
    if (r > 0)
        return tl_error_set(err, TL_EINVAL,
                            "shooting: Psi is undefined at the initial guess (outside the box, "
                            "or the integration failed)");
    int res;
    if (record(&s, z, psi))
        res = -1;
    else if (o->method == TL_SHOOT_NEWTON)
        res = newton(&s, z, psi, err);
    else
        res = by_targeting(&s, z, psi, err);
    /* hand back the best iterate, never a worse one */
    memcpy(z, s.best_z, n * sizeof *z);
    memcpy(rep->psi, s.best_psi, n * sizeof *psi);
    rep->psinorm = s.best_v;
    rep->converged = res == 1 || s.best_v <= o->tol;
    if (s.fatal)
        return tl_error_set(err, TL_ESOLVER, "shooting: Psi failed (integration of the state "
                                             "and adjoint systems)");
    if (log && log->stop == TL_ITERLOG_NOMEM)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    if (res < 0) {
        REASON(&s, "stopped by the user");
        return tl_error_set(err, TL_ECANCEL, "shooting stopped by the user");
    }
    if (rep->converged)
        return TL_OK;
    /* a failure always says why (issue 14: lunar failed with no message) */
    if (err && err->code == TL_ENOCONV && err->msg[0] != '\0')
        return TL_ENOCONV;
    return tl_error_set(err, TL_ENOCONV,
                        "shooting did not converge: the least ||Psi|| found is %.3g, the "
                        "tolerance %.3g",
                        s.best_v, o->tol);
}
