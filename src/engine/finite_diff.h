/* trajlab: numerical differentiation by Newton's forward-difference
 * formula on equidistant nodes, section 3.5 of the book (L2369-L2413),
 * equations (3.51)-(3.56).
 *
 * On the nodes t_{i+k} = t_i + k h, k = 0..m, with q = (t - t_i)/h:
 *   (3.51) N_m(q) = Σ_{k=0..m} Δ^k f_i q(q-1)...(q-k+1)/k!  [corr]
 *   (3.52) Δ^k f_i = Δ^{k-1} f_{i+1} - Δ^{k-1} f_i
 *   (3.53) Δ^k f_i = Σ_{j=0..k} (-1)^j C_k^j f_{i+k-j}  [corr: f_{i+k-j}]
 *   (3.54) f'(t) = (1/h) dN_m/dq
 *   (3.55) m = 4, q = 0: f'_i = (1/h)[Δf - Δ²f/2 + Δ³f/3 - Δ⁴f/4]
 *   (3.56) m = 4, q = 2: f'_{i+2} = (1/h)[Δf + 3Δ²f/2 + Δ³f/3 - Δ⁴f/12]
 *   [derived] q = 4: f'_{i+4} = (1/h)[Δf + 7Δ²f/2 + 13Δ³f/3 + 25Δ⁴f/12]
 * The derivative is exact for polynomials of degree <= m.
 */
#ifndef TL_FINITE_DIFF_H
#define TL_FINITE_DIFF_H

#include <stddef.h>

#define TL_FD_MAX_ORDER 8

/* The top diagonal of the difference table (3.52): top[k] = Δ^k f_0,
 * k = 0..n-1, for n <= TL_FD_MAX_ORDER + 1 values f[0..n-1]. */
void tl_fd_forward(const double *f, int n, double *top);

/* Δ^k f_0 by the binomial sum (3.53) [corr], k <= TL_FD_MAX_ORDER. */
double tl_fd_binomial(const double *f, int k);

/* dN_m/dq at q (3.54) from top[k] = Δ^k f_i, k = 0..m (m <= the max
 * order): the derivative of each q(q-1)...(q-k+1)/k! by the product rule. */
double tl_fd_newton_dq(const double *top, int m, double q);

/* The book's closed forms for m = 4 at the node pos = 0 (3.55), 2 (3.56)
 * or 4 [derived]: f' = (1/h)[...]; NAN for another pos. */
double tl_fd_deriv4(const double *top, int pos, double h);

/* The smoothness check of n >= 5 equidistant values. An isolated error e
 * in f_b adds e times a binomial pattern (3.53) to the differences, while
 * those of a smooth function shrink with the order at a fine step:
 *   - n >= 6: the fourth differences Δ⁴f_i, i = 0..n-5, are fitted by
 *     least squares by a constant (RMS residual r0) and by a constant plus
 *     e times the pattern of each b, (-1)^(4-j) C_4^j at i = b - j
 *     (residual r_b);
 *   - n = 5 (one fourth difference): the three second differences, by a
 *     constant and by a constant plus e times (1,0,0), (-2,1,0), (1,-2,1),
 *     (0,1,-2), (0,0,1) for b = 0..4 (a locally quadratic function).
 * The b with the smallest r_b is the suspect, e its error and f_b - e the
 * value the differences suggest. flagged: the differences do not shrink
 * (max |Δ⁴f| > max |Δ²f|), the error explains the roughness (r0 >
 * TL_FD_SMOOTH_RATIO r_b) and r0 is above rounding (1e-12 of the values).
 * Work O(n). Five points cannot tell an error from a genuine fourth-degree
 * term: the first condition keeps smooth polynomials from being flagged. */
#define TL_FD_SMOOTH_RATIO 10.0
typedef struct tl_fd_outlier {
    int flagged;
    size_t b;    /* the suspect, 0..n-1 */
    double e;    /* its error estimate */
    double r0;   /* RMS residual without an error */
    double rb;   /* RMS residual with the error at b */
} tl_fd_outlier;

void tl_fd_find_outlier(const double *f, size_t n, tl_fd_outlier *o);

#endif
