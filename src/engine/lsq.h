/* trajlab: least squares with polynomials orthogonal on the nodes,
 * section 3.2 of the book (L2010-L2106), equations (3.2)-(3.15).
 *
 * Given the nodes t_i and values f_i, i = 0..n (n + 1 = N points), the
 * polynomials q_k(t), k = 0..m, orthogonal on {t_i} (3.3), are built by
 *   (3.9)  q_0 = 1, q_1 = t - β_0, (3.10) β_0 = Σ t_i/(n + 1),
 *   (3.11) q_k = (t - β_{k-1}) q_{k-1} - γ_{k-2} q_{k-2},
 *   (3.13) β_{k-1} = Σ t_i q_{k-1}²(t_i) / Σ q_{k-1}²(t_i),
 *   (3.15) γ_{k-2} = Σ t_i q_{k-2}(t_i) q_{k-1}(t_i) / Σ q_{k-2}²(t_i),
 * and the least-squares polynomial (3.2) of degree m is
 *   (3.4)  P_m(t) = Σ_{k=0..m} a_k q_k(t), (3.8) a_k = Σ f_i q_k(t_i)/||q_k||².
 * The a_k do not depend on m (orthogonality), so one fit of the highest
 * degree gives every lower one. Units are the caller's (SI in trajlab).
 * The values q_k(t_i) are recomputed from the recurrence where needed, so
 * no workspace is allocated: O(N m²) work.
 */
#ifndef TL_LSQ_H
#define TL_LSQ_H

#include <stddef.h>

#include "status.h"

/* The book's usual bound m <= 5..8 (L2020; OCR "5 + 8"). */
#define TL_LSQ_MAX_DEGREE 8

typedef struct tl_lsq_fit {
    int m;                                /* the highest degree built */
    size_t n;                             /* the number of points N */
    double beta[TL_LSQ_MAX_DEGREE];       /* β_0 .. β_{m-1} (3.10), (3.13) */
    double gamma[TL_LSQ_MAX_DEGREE];      /* γ_0 .. γ_{m-2} (3.15) */
    double norm2[TL_LSQ_MAX_DEGREE + 1];  /* ||q_k||² (3.3) */
    double a[TL_LSQ_MAX_DEGREE + 1];      /* a_k (3.8) */
} tl_lsq_fit;

/* The nodes' own rules: finite, strictly increasing, and at least m + 1
 * of them for degree m (a polynomial of degree m through fewer points is
 * not unique). TL_EINVAL with a message naming the row (1-based) and the
 * values. */
tl_status tl_lsq_check_nodes(const double *t, size_t n, int m, tl_error *err);

/* Builds the orthogonal polynomials and coefficients up to degree m
 * (1..TL_LSQ_MAX_DEGREE) on the n nodes t[] with values f[]; the nodes
 * are checked by tl_lsq_check_nodes first. */
tl_status tl_lsq_fit_build(const double *t, const double *f, size_t n, int m, tl_lsq_fit *fit,
                           tl_error *err);

/* q_k(t) by (3.9), (3.11); k <= fit->m. */
double tl_lsq_q(const tl_lsq_fit *fit, int k, double t);

/* P_m(t) by (3.4); m <= fit->m. */
double tl_lsq_eval(const tl_lsq_fit *fit, int m, double t);

/* The power-series coefficients of P_m: P_m(t) = Σ_{j=0..m} c[j] t^j
 * (c[j] = 0 for j > m up to TL_LSQ_MAX_DEGREE), by expanding (3.11). */
void tl_lsq_power(const tl_lsq_fit *fit, int m, double c[TL_LSQ_MAX_DEGREE + 1]);

#endif
