/* trajlab: small targeting systems (see targeting.h). */
#include "optim/targeting.h"

#include <math.h>
#include <string.h>

const tl_column tl_tgt_history_cols[TL_TGT_H_N] = {
    [TL_TGT_H_ITER] = {"iter", "iteration", "", 1.0},
    [TL_TGT_H_FUNCTIONAL] = {"functional", "functional: the miss ||F|| (1 = the tolerance)", "",
                             1.0},
    [TL_TGT_H_VIOLATION] = {"violation", "constraint violation (scaled, 0 inside the bounds)",
                            "", 1.0},
    [TL_TGT_H_STEP] = {"step", "scaled step from the previous iterate", "", 1.0},
};

void tl_tgt_init(tl_tgt *t, size_t n, tl_nl_fn f, void *user, const double *xscale,
                 const double *fscale, const double *lo, const double *hi, double tol)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    t->f = f;
    t->user = user;
    t->xscale = xscale;
    t->fscale = fscale;
    t->lo = lo;
    t->hi = hi;
    t->tol = tol;
    t->last_fnorm = NAN;
}

double tl_tgt_fnorm(const tl_tgt *t, const double *F)
{
    double m = 0.0;
    for (size_t i = 0; i < t->n; i++)
        m = fmax(m, fabs(F[i] * t->fscale[i]));
    return m;
}

double tl_tgt_phi(const tl_tgt *t, const double *F)
{
    double s = 0.0;
    for (size_t i = 0; i < t->n; i++) {
        double a = F[i] * t->fscale[i];
        s += a * a;
    }
    return s;
}

int tl_tgt_eval(tl_tgt *t, const double *x, double *F)
{
    int rc = t->f(x, F, t->user);
    if (rc < 0) {
        t->stop = 1;
        if (!t->err.code)
            tl_error_set(&t->err, TL_ESOLVER, "the targeting's F failed");
        return rc;
    }
    if (rc > 0)
        return rc;
    int k = t->ncache++ % TL_TGT_CACHE;
    memcpy(t->cache_x[k], x, t->n * sizeof *x);
    memcpy(t->cache_F[k], F, t->n * sizeof *F);
    return 0;
}

static int cached(const tl_tgt *t, const double *x, double *F)
{
    for (int k = 0; k < TL_TGT_CACHE && k < t->ncache; k++) {
        int same = 1;
        for (size_t i = 0; i < t->n && same; i++)
            same = x[i] == t->cache_x[k][i];
        if (same) {
            memcpy(F, t->cache_F[k], t->n * sizeof *F);
            return 1;
        }
    }
    return 0;
}

int tl_tgt_lookup(tl_tgt *t, const double *x, double *F)
{
    return cached(t, x, F) ? 0 : tl_tgt_eval(t, x, F);
}

static double violation(const tl_tgt *t, const double *x)
{
    double v = 0.0;
    for (size_t i = 0; i < t->n; i++)
        v = fmax(v, fmax(t->lo[i] - x[i], x[i] - t->hi[i]) * t->xscale[i]);
    return v;
}

static double scaled_step(const tl_tgt *t, const double *x)
{
    double s = 0.0;
    if (!t->have_prev)
        return 0.0;
    for (size_t i = 0; i < t->n; i++)
        s = fmax(s, fabs(x[i] - t->prev_x[i]) * t->xscale[i]);
    return s;
}

static int stop_with(tl_tgt *t, tl_status code, const char *what)
{
    t->stop = 1;
    tl_error_set(&t->err, code, "%s", what);
    return 1;
}

int tl_tgt_record(tl_tgt *t, const double *x, const double *F)
{
    double fn = tl_tgt_fnorm(t, F);
    double row[TL_TGT_H_N] = {(double)t->iter, fn, violation(t, x), scaled_step(t, x)};
    if (t->iterate && t->iterate(t->iterate_ctx, t->iter, x, F))
        return stop_with(t, TL_ENOMEM, "out of memory");
    t->iter++;
    t->last_fnorm = fn;
    memcpy(t->prev_x, x, t->n * sizeof *x);
    t->have_prev = 1;
    if (t->history && tl_series_append(t->history, row) != TL_OK)
        return stop_with(t, TL_ENOMEM, "out of memory");
    if (tl_progress_report(&t->progress, -1.0, t->iter, fn))
        return stop_with(t, TL_ECANCEL, TL_N_("targeting cancelled"));
    return 0;
}

/* ---- Newton ----------------------------------------------------------- */

static int nl_f(const double *x, double *F, void *user)
{
    return tl_tgt_eval(user, x, F);
}

/* nlsolve's callback after each accepted iterate: F there is the last
 * defined evaluation at that x. */
static int nl_iter(void *ctx, long iteration, double fnorm, const double *x)
{
    tl_tgt *t = ctx;
    double F[TL_TGT_MAXN];
    (void)iteration;
    (void)fnorm;
    if (tl_tgt_lookup(t, x, F) != 0)
        return t->stop;
    return tl_tgt_record(t, x, F);
}

int tl_tgt_newton(tl_tgt *t, const double *x0, const tl_nl_opts *base, double *x, double *F,
                  int *defined)
{
    tl_nl_opts o = *base;
    o.xscale = t->xscale;
    o.fscale = t->fscale;
    o.iter = nl_iter;
    o.iter_ctx = t;
    tl_nl_problem pr = {.n = t->n, .f = nl_f, .user = t};
    tl_nl_report rep;
    tl_error err;
    *defined = 0;
    t->have_prev = 0;
    memmove(x, x0, t->n * sizeof *x);
    tl_status st = tl_nl_solve(&pr, x, &o, &rep, &err);
    if (t->stop)
        return -1;
    if (st == TL_ECANCEL) {
        stop_with(t, TL_ECANCEL, TL_N_("targeting cancelled"));
        return -1;
    }
    if ((st == TL_OK || st == TL_ENOCONV) && tl_tgt_lookup(t, x, F) == 0) {
        *defined = 1;
        return tl_tgt_fnorm(t, F) <= t->tol;
    }
    return t->stop ? -1 : 0;
}

/* ---- Levenberg-Marquardt ------------------------------------------------ */

void tl_tgt_clamp(const tl_tgt *t, double *x)
{
    for (size_t i = 0; i < t->n; i++)
        x[i] = fmin(t->hi[i], fmax(t->lo[i], x[i]));
}

/* Forward-difference Jacobian of the scaled F at x (backward where the
 * forward point is undefined). 0 if neither is defined. */
static int lm_jacobian(tl_tgt *t, const double *x, const double *F,
                       double J[TL_TGT_MAXN][TL_TGT_MAXN])
{
    for (size_t j = 0; j < t->n; j++) {
        double xp[TL_TGT_MAXN], Fp[TL_TGT_MAXN], hstep = 1e-6 / t->xscale[j];
        memcpy(xp, x, t->n * sizeof *x);
        xp[j] += hstep;
        if (tl_tgt_eval(t, xp, Fp) != 0) {
            xp[j] = x[j] - hstep;
            hstep = -hstep;
            if (tl_tgt_eval(t, xp, Fp) != 0)
                return 0;
        }
        for (size_t i = 0; i < t->n; i++)
            J[i][j] = (Fp[i] - F[i]) * t->fscale[i] / hstep;
    }
    return 1;
}

/* Solves (A + mu diag A) dx = -g over the unknowns not in fixed (those get
 * dx = 0). Two free unknowns: the closed form (Cramer's rule); one: a
 * division (a singular system there gives a non-finite dx, which the box
 * then cuts back to a bound); more: Gaussian elimination with partial
 * pivoting, returning 0 (dx = 0) if the system is singular. */
static int lm_step(size_t n, double A[TL_TGT_MAXN][TL_TGT_MAXN], const double *g, double mu,
                   unsigned fixed, double *dx)
{
    size_t idx[TL_TGT_MAXN], m = 0;
    for (size_t i = 0; i < n; i++) {
        dx[i] = 0.0;
        if (!(fixed & (1u << i)))
            idx[m++] = i;
    }
    if (m == 0)
        return 0;
    if (m == 1) {
        size_t i = idx[0];
        dx[i] = -g[i] / (A[i][i] * (1 + mu));
        return 1;
    }
    if (m == 2) {
        size_t i = idx[0], j = idx[1];
        double a = A[i][i] * (1 + mu), c = A[j][j] * (1 + mu), b = A[i][j];
        double det = a * c - b * b;
        dx[i] = -(c * g[i] - b * g[j]) / det;
        dx[j] = -(a * g[j] - b * g[i]) / det;
        return 1;
    }
    double M[TL_TGT_MAXN][TL_TGT_MAXN + 1];
    for (size_t r = 0; r < m; r++) {
        for (size_t c = 0; c < m; c++)
            M[r][c] = A[idx[r]][idx[c]] * (r == c ? 1 + mu : 1.0);
        M[r][m] = -g[idx[r]];
    }
    for (size_t k = 0; k < m; k++) {
        size_t p = k;
        for (size_t r = k + 1; r < m; r++)
            if (fabs(M[r][k]) > fabs(M[p][k]))
                p = r;
        if (M[p][k] == 0.0)
            return 0;
        for (size_t c = 0; c <= m; c++) {
            double tmp = M[k][c];
            M[k][c] = M[p][c];
            M[p][c] = tmp;
        }
        for (size_t r = k + 1; r < m; r++) {
            double f = M[r][k] / M[k][k];
            for (size_t c = k; c <= m; c++)
                M[r][c] -= f * M[k][c];
        }
    }
    for (size_t k = m; k-- > 0;) {
        double s = M[k][m];
        for (size_t c = k + 1; c < m; c++)
            s -= M[k][c] * dx[idx[c]];
        dx[idx[k]] = s / M[k][k];
    }
    return 1;
}

/* The unknowns of the active set that sit on a bound with dx pointing out. */
static unsigned blocked(const tl_tgt *t, const double *x, const double *dx)
{
    unsigned b = 0;
    for (size_t i = 0; i < t->n; i++)
        if ((t->active & (1u << i)) &&
            ((x[i] <= t->lo[i] && dx[i] < 0) || (x[i] >= t->hi[i] && dx[i] > 0)))
            b |= 1u << i;
    return b;
}

int tl_tgt_lm(tl_tgt *t, double *x, double *F, int max_iter)
{
    size_t n = t->n;
    double mu = 1e-3;
    t->have_prev = 0;
    if (tl_tgt_eval(t, x, F) != 0)
        return 0;
    for (int it = 0; it < max_iter && tl_tgt_fnorm(t, F) > t->tol && !t->stop; it++) {
        double J[TL_TGT_MAXN][TL_TGT_MAXN], A[TL_TGT_MAXN][TL_TGT_MAXN];
        double f[TL_TGT_MAXN], g[TL_TGT_MAXN];
        if (!lm_jacobian(t, x, F, J))
            return 1;
        for (size_t i = 0; i < n; i++)
            f[i] = F[i] * t->fscale[i];
        for (size_t j = 0; j < n; j++) {
            g[j] = 0.0;
            for (size_t i = 0; i < n; i++)
                g[j] += J[i][j] * f[i];
            for (size_t k = 0; k < n; k++) {
                A[j][k] = 0.0;
                for (size_t i = 0; i < n; i++)
                    A[j][k] += J[i][j] * J[i][k];
            }
        }
        double phi = tl_tgt_phi(t, F);
        int improved = 0;
        while (!improved && mu < 1e12 && !t->stop) {
            double dx[TL_TGT_MAXN], xt[TL_TGT_MAXN], Ft[TL_TGT_MAXN];
            int ok = lm_step(n, A, g, mu, 0u, dx);
            unsigned b = ok ? blocked(t, x, dx) : 0u;
            if (b)
                ok = lm_step(n, A, g, mu, b, dx);
            int same = 1;
            for (size_t i = 0; i < n; i++)
                xt[i] = x[i] + (ok ? dx[i] : 0.0);
            tl_tgt_clamp(t, xt);
            for (size_t i = 0; i < n && same; i++)
                same = xt[i] == x[i];
            if (same)
                break;
            if (tl_tgt_eval(t, xt, Ft) == 0 && tl_tgt_phi(t, Ft) < phi) {
                memcpy(x, xt, n * sizeof *x);
                memcpy(F, Ft, n * sizeof *F);
                mu = fmax(mu * 0.1, 1e-9);
                improved = 1;
            } else {
                mu *= 10.0;
            }
        }
        if (!improved)
            break; /* a minimum of the miss (in the box) */
        if (tl_tgt_record(t, x, F))
            return 1;
        if (tl_tgt_phi(t, F) > (1.0 - 1e-9) * phi)
            break; /* no more progress */
    }
    return 1;
}
