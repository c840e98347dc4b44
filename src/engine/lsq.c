/* trajlab: least squares with orthogonal polynomials (3.2)-(3.15); see
 * lsq.h. */
#include "lsq.h"

#include <math.h>
#include <string.h>

tl_status tl_lsq_check_nodes(const double *t, size_t n, int m, tl_error *err)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(t[i]))
            return tl_error_set(err, TL_EINVAL, "row %zu: t = %g is not a finite number",
                                i + 1, t[i]);
        if (i > 0 && !(t[i] > t[i - 1]))
            return tl_error_set(err, TL_EINVAL,
                                "row %zu: t = %g after t = %g: the times must be strictly "
                                "increasing (no repeated or unordered t)",
                                i + 1, t[i], t[i - 1]);
    }
    if (m < 1 || m > TL_LSQ_MAX_DEGREE)
        return tl_error_set(err, TL_EINVAL, "m = %d is out of range: allowed 1 <= m <= %d", m,
                            TL_LSQ_MAX_DEGREE);
    if (n < (size_t)m + 1)
        return tl_error_set(err, TL_EINVAL,
                            "m = %d: the table has %zu points; a polynomial of degree m needs "
                            "at least m + 1 = %d (the book takes m < n, fewer unknowns than "
                            "points)",
                            m, n, m + 1);
    return TL_OK;
}

/* q_0(t) .. q_k(t) into q[] by (3.9), (3.11), with the β, γ built so far. */
static void q_upto(const tl_lsq_fit *fit, int k, double t, double *q)
{
    q[0] = 1.0;
    if (k >= 1)
        q[1] = t - fit->beta[0]; /* (3.9) */
    for (int j = 2; j <= k; j++)
        q[j] = (t - fit->beta[j - 1]) * q[j - 1] - fit->gamma[j - 2] * q[j - 2]; /* (3.11) */
}

/* β_{k-1} (3.13) and, for k >= 2, γ_{k-2} (3.15): the coefficients that
 * make q_k orthogonal to q_{k-1} and q_{k-2}. */
static void next_coefficients(tl_lsq_fit *fit, const double *t, size_t n, int k)
{
    double stq2 = 0.0, sq2 = 0.0, stqq = 0.0, sq2m = 0.0;
    double q[TL_LSQ_MAX_DEGREE + 1];
    for (size_t i = 0; i < n; i++) {
        q_upto(fit, k - 1, t[i], q);
        stq2 += t[i] * q[k - 1] * q[k - 1];
        sq2 += q[k - 1] * q[k - 1];
        if (k >= 2) {
            stqq += t[i] * q[k - 2] * q[k - 1];
            sq2m += q[k - 2] * q[k - 2];
        }
    }
    fit->beta[k - 1] = stq2 / sq2; /* (3.13); k = 1: the mean (3.10) */
    if (k >= 2)
        fit->gamma[k - 2] = stqq / sq2m; /* (3.15) */
}

tl_status tl_lsq_fit_build(const double *t, const double *f, size_t n, int m, tl_lsq_fit *fit,
                           tl_error *err)
{
    tl_status st = tl_lsq_check_nodes(t, n, m, err);
    if (st != TL_OK)
        return st;
    memset(fit, 0, sizeof *fit);
    fit->n = n;
    for (int k = 1; k <= m; k++) {
        fit->m = k - 1;
        next_coefficients(fit, t, n, k);
    }
    fit->m = m;
    double sfq[TL_LSQ_MAX_DEGREE + 1] = {0}, q[TL_LSQ_MAX_DEGREE + 1];
    for (size_t i = 0; i < n; i++) {
        q_upto(fit, m, t[i], q);
        for (int k = 0; k <= m; k++) {
            fit->norm2[k] += q[k] * q[k];
            sfq[k] += f[i] * q[k];
        }
    }
    for (int k = 0; k <= m; k++) {
        if (!(fit->norm2[k] > 0.0))
            return tl_error_set(err, TL_EINFEASIBLE,
                                "||q_%d||² = %g on the nodes: the nodes do not support "
                                "degree %d",
                                k, fit->norm2[k], k);
        fit->a[k] = sfq[k] / fit->norm2[k]; /* (3.8) */
    }
    return TL_OK;
}

double tl_lsq_q(const tl_lsq_fit *fit, int k, double t)
{
    double q[TL_LSQ_MAX_DEGREE + 1];
    q_upto(fit, k, t, q);
    return q[k];
}

double tl_lsq_eval(const tl_lsq_fit *fit, int m, double t)
{
    double q[TL_LSQ_MAX_DEGREE + 1], p = 0.0;
    q_upto(fit, m, t, q);
    for (int k = 0; k <= m; k++)
        p += fit->a[k] * q[k]; /* (3.4) */
    return p;
}

void tl_lsq_power(const tl_lsq_fit *fit, int m, double c[TL_LSQ_MAX_DEGREE + 1])
{
    /* the coefficients of q_{k-2}, q_{k-1}, q_k in powers of t */
    double qm2[TL_LSQ_MAX_DEGREE + 1] = {0}, qm1[TL_LSQ_MAX_DEGREE + 1] = {0};
    double qk[TL_LSQ_MAX_DEGREE + 1];
    for (int j = 0; j <= TL_LSQ_MAX_DEGREE; j++)
        c[j] = 0.0;
    qm1[0] = 1.0; /* q_0 */
    c[0] = fit->a[0];
    for (int k = 1; k <= m; k++) {
        double g = k >= 2 ? fit->gamma[k - 2] : 0.0;
        for (int j = 0; j <= k; j++) /* (3.11): t q_{k-1} - β q_{k-1} - γ q_{k-2} */
            qk[j] = (j > 0 ? qm1[j - 1] : 0.0) - fit->beta[k - 1] * qm1[j] - g * qm2[j];
        for (int j = k + 1; j <= TL_LSQ_MAX_DEGREE; j++)
            qk[j] = 0.0;
        for (int j = 0; j <= k; j++)
            c[j] += fit->a[k] * qk[j];
        memcpy(qm2, qm1, sizeof qm2);
        memcpy(qm1, qk, sizeof qm1);
    }
}
