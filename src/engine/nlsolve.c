/* trajlab: small nonlinear systems F(x) = 0 (see nlsolve.h).
 *
 * TL_NL_KINSOL  KINSOL's Newton with line search (KIN_LINESEARCH), the
 *               Jacobian by difference quotients into a dense matrix,
 *               refreshed every iteration (KINSetMaxSetupCalls 1: plain
 *               Newton, not KINSOL's default modified Newton).
 * TL_NL_NEWTON  damped Newton: forward-difference Jacobian, Gaussian
 *               elimination with partial pivoting, backtracking by halves
 *               on 0.5 ||fscale F||_2^2 with Armijo's test (alpha 1e-4).
 *
 * Every evaluation of F goes through nl_eval, which counts it, maps a
 * non-finite F to "undefined here" (> 0), and keeps the last and the best
 * point: a failed solve returns the best point evaluated. The iteration
 * callback for KINSOL is driven from the same place: KINSOL starts
 * iteration m + 1 (its counter moves) only after accepting iterate m, and
 * that iterate is the last point it evaluated.
 *
 * No I/O (KINSOL's error printing is replaced by the handler of the shared
 * context, sundials_ctx.c, that keeps the message), no globals.
 */
#include "nlsolve.h"

#include <float.h>
#include <math.h>
#include <stdio.h> /* snprintf only: formatting into memory, no I/O */
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sundials_ctx.h"

#define ARMIJO 1e-4
#define LAMBDA_MIN 1e-10

void tl_nl_opts_default(tl_nl_opts *opts)
{
    if (!opts)
        return;
    *opts = (tl_nl_opts){
        .method = TL_NL_KINSOL,
        .fnormtol = 1e-10,
        .scsteptol = 1e-12,
        .max_iter = 200,
        .relfunc = 0.0,
        .max_step = 0.0,
        .xscale = NULL,
        .fscale = NULL,
        .iter = NULL,
        .iter_ctx = NULL,
    };
}

/* ------------------------------------------------------------------ */
/* Validation                                                          */
/* ------------------------------------------------------------------ */

static tl_status check_scale(const char *name, const double *v, size_t n,
                             tl_error *err)
{
    for (size_t i = 0; v && i < n; i++)
        if (!isfinite(v[i]) || !(v[i] > 0.0))
            return tl_error_set(err, TL_EINVAL, "%s[%zu] = %g must be "
                                "positive", name, i, v[i]);
    return TL_OK;
}

static tl_status check_args(const tl_nl_problem *p, const double *x,
                            const tl_nl_opts *o, tl_error *err)
{
    if (!p || !p->f || !x)
        return tl_error_set(err, TL_EINVAL, "the system needs f and x");
    if (p->n < 1 || p->n > TL_NL_MAXN)
        return tl_error_set(err, TL_EINVAL, "n = %zu is outside 1..%d",
                            p->n, TL_NL_MAXN);
    for (size_t i = 0; i < p->n; i++)
        if (!isfinite(x[i]))
            return tl_error_set(err, TL_EINVAL, "x[%zu] = %g is not finite",
                                i, x[i]);
    if (o->method != TL_NL_KINSOL && o->method != TL_NL_NEWTON)
        return tl_error_set(err, TL_EINVAL, "unknown method %d",
                            (int)o->method);
    if (!isfinite(o->fnormtol) || !(o->fnormtol > 0.0))
        return tl_error_set(err, TL_EINVAL, "fnormtol = %g must be positive",
                            o->fnormtol);
    if (!isfinite(o->scsteptol) || !(o->scsteptol >= 0.0))
        return tl_error_set(err, TL_EINVAL, "scsteptol = %g must be >= 0",
                            o->scsteptol);
    if (o->max_iter < 1)
        return tl_error_set(err, TL_EINVAL, "max_iter = %ld must be >= 1",
                            o->max_iter);
    if (!isfinite(o->relfunc) || !(o->relfunc >= 0.0 && o->relfunc < 1.0))
        return tl_error_set(err, TL_EINVAL, "relfunc = %g is outside [0, 1)",
                            o->relfunc);
    if (!isfinite(o->max_step) || !(o->max_step >= 0.0))
        return tl_error_set(err, TL_EINVAL, "max_step = %g must be >= 0",
                            o->max_step);
    if (check_scale("xscale", o->xscale, p->n, err) != TL_OK)
        return TL_EINVAL;
    return check_scale("fscale", o->fscale, p->n, err);
}

/* ------------------------------------------------------------------ */
/* Evaluations, best point, iteration reports                          */
/* ------------------------------------------------------------------ */

typedef struct nl_run {
    const tl_nl_problem *p;
    const tl_nl_opts *o;
    tl_error *err;
    size_t n;
    double xs[TL_NL_MAXN], fs[TL_NL_MAXN]; /* scales (ones by default) */
    double scsteptol, max_step;
    long nfev;
    int fatal_rc;                  /* f returned < 0 at fatal_x */
    double fatal_x[TL_NL_MAXN];
    int cancelled;
    long cancel_iter;
    long next_iter;                /* next iteration to report */
    int have_last, have_best;
    double last_x[TL_NL_MAXN], last_F[TL_NL_MAXN], last_norm;
    double best_x[TL_NL_MAXN], best_F[TL_NL_MAXN], best_norm;
} nl_run;

static double fnorm_inf(const nl_run *k, const double *F)
{
    double m = 0.0;
    for (size_t i = 0; i < k->n; i++)
        m = fmax(m, fabs(k->fs[i] * F[i]));
    return m;
}

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static void keep_point(nl_run *k, const double *x, const double *F)
{
    size_t sz = k->n * sizeof *x;
    k->have_last = 1;
    memcpy(k->last_x, x, sz);
    memcpy(k->last_F, F, sz);
    k->last_norm = fnorm_inf(k, F);
    if (!k->have_best || k->last_norm < k->best_norm) {
        k->have_best = 1;
        memcpy(k->best_x, x, sz);
        memcpy(k->best_F, F, sz);
        k->best_norm = k->last_norm;
    }
}

/* F(x) through the user's function: 0, > 0 (undefined here) or < 0. */
static int nl_eval(nl_run *k, const double *x, double *F)
{
    int rc = k->p->f(x, F, k->p->user);
    k->nfev++;
    if (rc < 0) {
        k->fatal_rc = rc;
        memcpy(k->fatal_x, x, k->n * sizeof *x);
        return rc;
    }
    if (rc == 0 && !all_finite(F, k->n))
        rc = 1;
    if (rc == 0)
        keep_point(k, x, F);
    return rc;
}

/* Reports iteration it at (x, norm); nonzero if the callback said stop. */
static int nl_iter(nl_run *k, long it, double norm, const double *x)
{
    k->next_iter = it + 1;
    if (k->o->iter && k->o->iter(k->o->iter_ctx, it, norm, x) != 0) {
        k->cancelled = 1;
        k->cancel_iter = it;
        return 1;
    }
    return 0;
}

/* "(1.5, -2, ...)" with up to four components. */
static void fmt_vec(char *buf, size_t size, const double *v, size_t n)
{
    size_t len = 0;
    for (size_t i = 0; i < n && i < 4 && len < size; i++) {
        int w = snprintf(buf + len, size - len, "%s%.9g", i ? ", " : "",
                         v[i]);
        len += w > 0 ? (size_t)w : 0;
    }
    if (n > 4 && len < size)
        snprintf(buf + len, size - len, ", ...");
}

/* Puts the best point into x and rep. */
static void return_best(const nl_run *k, double *x, tl_nl_report *rep)
{
    if (!k->have_best)
        return;
    memcpy(x, k->best_x, k->n * sizeof *x);
    memcpy(rep->F, k->best_F, k->n * sizeof *x);
    rep->fnorm = k->best_norm;
}

static tl_status fail_noconv(const nl_run *k, const char *who, double *x,
                             tl_nl_report *rep)
{
    char xb[128] = "";
    return_best(k, x, rep);
    fmt_vec(xb, sizeof xb, x, k->n);
    return tl_error_set(k->err, TL_ENOCONV,
                        "%s did not converge (%s) after %ld iterations: "
                        "||F|| = %.3g > fnormtol = %.3g at the best x = (%s)",
                        who, rep->reason, rep->iterations, rep->fnorm,
                        k->o->fnormtol, xb);
}

static tl_status fail_user(const nl_run *k, double *x, tl_nl_report *rep)
{
    char xb[128] = "";
    fmt_vec(xb, sizeof xb, k->fatal_x, k->n);
    return_best(k, x, rep);
    return tl_error_set(k->err, TL_ESOLVER,
                        "the function failed at x = (%s) (returned %d; %s)",
                        xb, k->fatal_rc, rep->reason);
}

static tl_status fail_cancel(const nl_run *k, double *x, tl_nl_report *rep)
{
    return_best(k, x, rep);
    return tl_error_set(k->err, TL_ECANCEL,
                        "stopped by the iteration callback at iteration %ld",
                        k->cancel_iter);
}

/* ------------------------------------------------------------------ */
/* KINSOL                                                              */
/* ------------------------------------------------------------------ */

typedef struct kin_solver {
    nl_run *k;
    tl_sun sun; /* the context; KINSOL's last error message */
    void *mem;
    N_Vector u, su, sf;
    SUNMatrix J;
    SUNLinearSolver ls;
} kin_solver;

static int kin_fn(N_Vector u, N_Vector fval, void *ud)
{
    kin_solver *ks = ud;
    nl_run *k = ks->k;
    long nni = 0;
    KINGetNumNonlinSolvIters(ks->mem, &nni);
    if (nni > k->next_iter && k->have_last &&
        nl_iter(k, nni - 1, k->last_norm, k->last_x))
        return -1;
    return nl_eval(k, N_VGetArrayPointer(u), N_VGetArrayPointer(fval));
}

static void kin_free(kin_solver *ks)
{
    if (ks->mem)
        KINFree(&ks->mem);
    if (ks->ls)
        SUNLinSolFree(ks->ls);
    if (ks->J)
        SUNMatDestroy(ks->J);
    if (ks->sf)
        N_VDestroy(ks->sf);
    if (ks->su)
        N_VDestroy(ks->su);
    if (ks->u)
        N_VDestroy(ks->u);
    tl_sun_close(&ks->sun);
}

static N_Vector kin_vector(kin_solver *ks, const double *v)
{
    N_Vector nv = N_VNew_Serial((sunindextype)ks->k->n, ks->sun.ctx);
    if (nv)
        memcpy(N_VGetArrayPointer(nv), v, ks->k->n * sizeof *v);
    return nv;
}

static int kin_options(kin_solver *ks)
{
    const tl_nl_opts *o = ks->k->o;
    int rc;
    if ((rc = KINSetUserData(ks->mem, ks)) != KIN_SUCCESS ||
        (rc = KINSetFuncNormTol(ks->mem, o->fnormtol)) != KIN_SUCCESS ||
        (rc = KINSetScaledStepTol(ks->mem, ks->k->scsteptol)) !=
            KIN_SUCCESS ||
        (rc = KINSetNumMaxIters(ks->mem, o->max_iter)) != KIN_SUCCESS ||
        (rc = KINSetMaxSetupCalls(ks->mem, 1)) != KIN_SUCCESS)
        return rc;
    if (o->relfunc > 0.0 &&
        (rc = KINSetRelErrFunc(ks->mem, o->relfunc)) != KIN_SUCCESS)
        return rc;
    return KINSetMaxNewtonStep(ks->mem, ks->k->max_step);
}

static int kin_configure(kin_solver *ks)
{
    sunindextype n = (sunindextype)ks->k->n;
    int rc;
#if SUNDIALS_VERSION_MAJOR < 7
    if ((rc = KINSetErrHandlerFn(ks->mem, tl_sun_errh, &ks->sun)) != KIN_SUCCESS)
        return rc;
#endif
    if ((rc = KINInit(ks->mem, kin_fn, ks->u)) != KIN_SUCCESS ||
        (rc = kin_options(ks)) != KIN_SUCCESS)
        return rc;
    ks->J = SUNDenseMatrix(n, n, ks->sun.ctx);
    ks->ls = ks->J ? SUNLinSol_Dense(ks->u, ks->J, ks->sun.ctx) : NULL;
    if (!ks->ls)
        return KIN_MEM_FAIL;
    return KINSetLinearSolver(ks->mem, ks->ls, ks->J);
}

static void copy_reason(tl_nl_report *rep, long flag)
{
    char *name = KINGetReturnFlagName(flag);
    snprintf(rep->reason, sizeof rep->reason, "%s", name ? name : "KIN_?");
    free(name);
}

/* The outcome of KINSol: the status and what x and rep then hold. */
static tl_status kin_outcome(kin_solver *ks, int flag, double *x,
                             tl_nl_report *rep)
{
    nl_run *k = ks->k;
    const double *u = N_VGetArrayPointer(ks->u);
    int at_last = k->have_last &&
                  memcmp(u, k->last_x, k->n * sizeof *u) == 0;
    copy_reason(rep, flag);
    if (flag >= 0 && !at_last && !k->cancelled && k->fatal_rc == 0) {
        double F[TL_NL_MAXN]; /* not expected: KINSOL ends on its last F */
        at_last = nl_eval(k, u, F) == 0;
    }
    if (k->cancelled)
        return fail_cancel(k, x, rep);
    if (k->fatal_rc < 0)
        return fail_user(k, x, rep);
    if (flag >= 0 && at_last && k->last_norm <= k->o->fnormtol) {
        memcpy(x, u, k->n * sizeof *x);
        memcpy(rep->F, k->last_F, k->n * sizeof *x);
        rep->fnorm = k->last_norm;
        return TL_OK;
    }
    switch (flag) {
    case KIN_MEM_FAIL:
        return tl_error_set(k->err, TL_ENOMEM, "KINSOL: out of memory");
    case KIN_ILL_INPUT: case KIN_MEM_NULL: case KIN_NO_MALLOC:
    case KIN_LINIT_FAIL: case KIN_VECTOROP_ERR: case KIN_CONTEXT_ERR:
    case KIN_FIRST_SYSFUNC_ERR:
        return_best(k, x, rep);
        return tl_error_set(k->err, TL_ESOLVER, "KINSOL failed: %s: %s",
                            rep->reason, ks->sun.msg);
    default:
        return fail_noconv(k, "KINSOL", x, rep);
    }
}

static tl_status kin_solve(nl_run *k, double *x, tl_nl_report *rep)
{
    kin_solver ks = {.k = k};
    tl_status s = TL_OK;
    long nni = 0;
    int flag;
    if (tl_sun_open(&ks.sun) != 0 || !(ks.u = kin_vector(&ks, x)) ||
        !(ks.su = kin_vector(&ks, k->xs)) ||
        !(ks.sf = kin_vector(&ks, k->fs)) || !(ks.mem = KINCreate(ks.sun.ctx))) {
        s = tl_error_set(k->err, TL_ENOMEM, "KINSOL: out of memory");
        goto done;
    }
    flag = kin_configure(&ks);
    if (flag == KIN_SUCCESS)
        flag = KINSol(ks.mem, ks.u, KIN_LINESEARCH, ks.su, ks.sf);
    KINGetNumNonlinSolvIters(ks.mem, &nni);
    rep->iterations = nni;
    /* the last iterate, if KINSOL accepted it and it is not yet reported */
    if (!k->cancelled && k->fatal_rc == 0 && k->next_iter <= nni &&
        k->have_last &&
        memcmp(N_VGetArrayPointer(ks.u), k->last_x, k->n * sizeof *x) == 0)
        nl_iter(k, nni, k->last_norm, k->last_x);
    s = kin_outcome(&ks, flag, x, rep);
done:
    kin_free(&ks);
    return s;
}

/* ------------------------------------------------------------------ */
/* The own damped Newton                                               */
/* ------------------------------------------------------------------ */

/* Solves A z = b in place (A row-major n x n, destroyed; z into b) by
 * Gaussian elimination with partial pivoting; -1 if A is singular. */
static int lu_solve(size_t n, double *A, double *b)
{
    double amax = 0.0;
    for (size_t i = 0; i < n * n; i++)
        amax = fmax(amax, fabs(A[i]));
    for (size_t c = 0; c < n; c++) {
        size_t piv = c;
        for (size_t r = c + 1; r < n; r++)
            if (fabs(A[r * n + c]) > fabs(A[piv * n + c]))
                piv = r;
        if (!(fabs(A[piv * n + c]) > (double)n * DBL_EPSILON * amax))
            return -1;
        for (size_t j = 0; piv != c && j < n; j++) {
            double t = A[c * n + j];
            A[c * n + j] = A[piv * n + j], A[piv * n + j] = t;
        }
        if (piv != c) {
            double t = b[c];
            b[c] = b[piv], b[piv] = t;
        }
        for (size_t r = c + 1; r < n; r++) {
            double f = A[r * n + c] / A[c * n + c];
            for (size_t j = c; j < n; j++)
                A[r * n + j] -= f * A[c * n + j];
            b[r] -= f * b[c];
        }
    }
    for (size_t c = n; c-- > 0;) {
        for (size_t j = c + 1; j < n; j++)
            b[c] -= A[c * n + j] * b[j];
        b[c] /= A[c * n + c];
    }
    return 0;
}

/* Forward differences, steps sqrt(relfunc) max(|x_j|, 1/xscale_j) as
 * KINSOL's kinLsDenseDQJac; a step where F is undefined is tried
 * backwards. Returns nl_eval's code. */
static int newton_jacobian(nl_run *k, const double *x, const double *F,
                           double *J)
{
    double sq = sqrt(k->o->relfunc > 0.0 ? k->o->relfunc : DBL_EPSILON);
    double xp[TL_NL_MAXN], Fp[TL_NL_MAXN];
    size_t n = k->n;
    memcpy(xp, x, n * sizeof *x);
    for (size_t j = 0; j < n; j++) {
        double inc = sq * fmax(fabs(x[j]), 1.0 / k->xs[j]);
        int rc;
        xp[j] = x[j] + (x[j] < 0.0 ? -inc : inc);
        rc = nl_eval(k, xp, Fp);
        if (rc > 0) {
            xp[j] = x[j] - (x[j] < 0.0 ? -inc : inc);
            rc = nl_eval(k, xp, Fp);
        }
        if (rc != 0)
            return rc;
        for (size_t i = 0; i < n; i++)
            J[i * n + j] = (Fp[i] - F[i]) / (xp[j] - x[j]);
        xp[j] = x[j];
    }
    return 0;
}

static double half_sq(const nl_run *k, const double *F)
{
    double s = 0.0;
    for (size_t i = 0; i < k->n; i++)
        s += 0.5 * (k->fs[i] * F[i]) * (k->fs[i] * F[i]);
    return s;
}

/* KINSOL's scaled step length max_i |dx_i| / (|x_i| + 1/xscale_i). */
static double scaled_step(const nl_run *k, const double *x, const double *dx)
{
    double m = 0.0;
    for (size_t i = 0; i < k->n; i++)
        m = fmax(m, fabs(dx[i]) / (fabs(x[i]) + 1.0 / k->xs[i]));
    return m;
}

/* Shortens dx to the longest scaled step allowed. */
static void limit_step(const nl_run *k, double *dx)
{
    double len = 0.0;
    for (size_t i = 0; i < k->n; i++)
        len = hypot(len, k->xs[i] * dx[i]);
    for (size_t i = 0; len > k->max_step && i < k->n; i++)
        dx[i] *= k->max_step / len;
}

enum { LS_ACCEPT, LS_TINY, LS_FAIL };

/* Backtracking by halves from x along dx; on LS_ACCEPT x and F move, on
 * LS_TINY (no acceptable step longer than scsteptol) and LS_FAIL they do
 * not. */
static int newton_linesearch(nl_run *k, double *x, double *F,
                             const double *dx, int *rc_out)
{
    double phi0 = half_sq(k, F), slen = scaled_step(k, x, dx);
    double xt[TL_NL_MAXN], Ft[TL_NL_MAXN];
    *rc_out = 0;
    for (double lam = 1.0; lam >= LAMBDA_MIN; lam *= 0.5) {
        int rc;
        if (lam * slen <= k->scsteptol)
            return LS_TINY;
        for (size_t i = 0; i < k->n; i++)
            xt[i] = x[i] + lam * dx[i];
        rc = nl_eval(k, xt, Ft);
        if (rc < 0) {
            *rc_out = rc;
            return LS_FAIL;
        }
        if (rc == 0 && half_sq(k, Ft) <= (1.0 - 2.0 * ARMIJO * lam) * phi0) {
            memcpy(x, xt, k->n * sizeof *x);
            memcpy(F, Ft, k->n * sizeof *F);
            return LS_ACCEPT;
        }
    }
    return LS_FAIL;
}

static void set_reason(tl_nl_report *rep, const char *r)
{
    snprintf(rep->reason, sizeof rep->reason, "%s", r);
}

/* One Newton iteration from (x, F): NULL to go on, else the reason to
 * stop ("" for a fatal failure of f); *moved if x took a step. */
static const char *newton_iteration(nl_run *k, double *x, double *F,
                                    int *moved)
{
    double J[TL_NL_MAXN * TL_NL_MAXN], dx[TL_NL_MAXN];
    int rc = newton_jacobian(k, x, F, J), ls;
    *moved = 0;
    if (rc < 0)
        return "";
    if (rc > 0)
        return "NEWTON_JAC_FAIL";
    for (size_t i = 0; i < k->n; i++)
        dx[i] = -F[i];
    if (lu_solve(k->n, J, dx) != 0)
        return "NEWTON_SINGULAR_JACOBIAN";
    limit_step(k, dx);
    ls = newton_linesearch(k, x, F, dx, &rc);
    if (rc < 0)
        return "";
    *moved = ls == LS_ACCEPT;
    if (ls == LS_FAIL)
        return "NEWTON_LINESEARCH_NONCONV";
    return ls == LS_ACCEPT ? NULL : "NEWTON_STEP_LT_STPTOL";
}

static tl_status newton_solve(nl_run *k, double *x, tl_nl_report *rep)
{
    double F[TL_NL_MAXN];
    const char *stop = NULL;
    int rc = nl_eval(k, x, F), moved;
    set_reason(rep, "NEWTON_SUCCESS");
    if (rc != 0) {
        set_reason(rep, "NEWTON_FIRST_FUNC_ERR");
        return rc < 0 ? fail_user(k, x, rep)
                      : tl_error_set(k->err, TL_ESOLVER, "F is undefined at "
                                     "the initial guess (%s)", rep->reason);
    }
    if (nl_iter(k, 0, k->last_norm, x))
        return fail_cancel(k, x, rep);
    while (fnorm_inf(k, F) > k->o->fnormtol && !stop) {
        if (rep->iterations >= k->o->max_iter) {
            stop = "NEWTON_MAXITER_REACHED";
            break;
        }
        stop = newton_iteration(k, x, F, &moved);
        if (stop && !*stop) {
            set_reason(rep, "NEWTON_FUNC_FAIL");
            return fail_user(k, x, rep);
        }
        if (!moved)
            continue; /* stop is set */
        rep->iterations++;
        if (nl_iter(k, rep->iterations, fnorm_inf(k, F), x))
            return fail_cancel(k, x, rep);
    }
    if (fnorm_inf(k, F) <= k->o->fnormtol) {
        memcpy(rep->F, F, k->n * sizeof *F);
        rep->fnorm = fnorm_inf(k, F);
        return TL_OK;
    }
    set_reason(rep, stop);
    return fail_noconv(k, TL_N_("Newton"), x, rep);
}

/* ------------------------------------------------------------------ */
/* The entry point                                                     */
/* ------------------------------------------------------------------ */

static void init_run(nl_run *k, const tl_nl_problem *p, const tl_nl_opts *o)
{
    k->p = p;
    k->o = o;
    k->n = p->n;
    for (size_t i = 0; i < p->n; i++) {
        k->xs[i] = o->xscale ? o->xscale[i] : 1.0;
        k->fs[i] = o->fscale ? o->fscale[i] : 1.0;
    }
    /* 0: KINSOL's default, uround^(2/3) */
    k->scsteptol = o->scsteptol > 0.0 ? o->scsteptol
                                      : pow(DBL_EPSILON, 2.0 / 3.0);
}

/* 0: 1000 max(||xscale x0||_2, 1), for both methods (KINSOL's own
 * default drops the max with 1: from x0 = 0 it allows steps of 1 only). */
static void init_max_step(nl_run *k, const double *x0)
{
    double len = 0.0;
    for (size_t i = 0; i < k->n; i++)
        len = hypot(len, k->xs[i] * x0[i]);
    k->max_step = k->o->max_step > 0.0 ? k->o->max_step
                                       : 1000.0 * fmax(len, 1.0);
}

tl_status tl_nl_solve(const tl_nl_problem *prob, double *x,
                      const tl_nl_opts *opts, tl_nl_report *rep,
                      tl_error *err)
{
    tl_nl_opts defaults;
    tl_nl_report local;
    nl_run k = {.err = err};
    tl_status s;
    if (!opts) {
        tl_nl_opts_default(&defaults);
        opts = &defaults;
    }
    if (!rep)
        rep = &local;
    memset(rep, 0, sizeof *rep);
    rep->fnorm = NAN;
    tl_error_clear(err);
    if ((s = check_args(prob, x, opts, err)) != TL_OK)
        return s;
    init_run(&k, prob, opts);
    init_max_step(&k, x);
    s = opts->method == TL_NL_NEWTON ? newton_solve(&k, x, rep)
                                     : kin_solve(&k, x, rep);
    rep->nfev = k.nfev;
    return s;
}
