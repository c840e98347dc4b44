/* trajlab: Newton's forward-difference formula (3.51)-(3.56); see
 * finite_diff.h. */
#include "finite_diff.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

void tl_fd_forward(const double *f, int n, double *top)
{
    double row[TL_FD_MAX_ORDER + 1];
    for (int i = 0; i < n; i++)
        row[i] = f[i];
    for (int k = 0; k < n; k++) {
        top[k] = row[0];
        for (int i = 0; i + 1 < n - k; i++)
            row[i] = row[i + 1] - row[i]; /* (3.52) */
    }
}

double tl_fd_binomial(const double *f, int k)
{
    double s = 0.0, c = 1.0; /* C_k^j, built as j grows */
    for (int j = 0; j <= k; j++) {
        s += (j % 2 ? -c : c) * f[k - j]; /* (3.53) [corr] */
        c = c * (k - j) / (j + 1);
    }
    return s;
}

double tl_fd_newton_dq(const double *top, int m, double q)
{
    double s = 0.0, fact = 1.0;
    for (int k = 1; k <= m; k++) {
        fact *= k;
        double d = 0.0; /* d/dq of q(q-1)...(q-k+1) */
        for (int l = 0; l < k; l++) {
            double p = 1.0;
            for (int j = 0; j < k; j++)
                if (j != l)
                    p *= q - j;
            d += p;
        }
        s += top[k] * d / fact; /* (3.54) */
    }
    return s;
}

double tl_fd_deriv4(const double *top, int pos, double h)
{
    const double d1 = top[1], d2 = top[2], d3 = top[3], d4 = top[4];
    switch (pos) {
    case 0: return (d1 - d2 / 2.0 + d3 / 3.0 - d4 / 4.0) / h;              /* (3.55) */
    case 2: return (d1 + 3.0 * d2 / 2.0 + d3 / 3.0 - d4 / 12.0) / h;       /* (3.56) */
    case 4: return (d1 + 7.0 * d2 / 2.0 + 13.0 * d3 / 3.0 + 25.0 * d4 / 12.0) / h; /* [derived] */
    default: return NAN;
    }
}

/* The least-squares fit of y_i (i = 0..m-1, mean removed: sy = 0) by
 * c + e p_i, where p is nonzero only at i0..i0+np-1 (values pv): the
 * residual sum of squares, the fitted e into *e. O(np). */
static double fit_pattern(const double *y, size_t m, double syy, long i0, const double *pv,
                          int np, double *e)
{
    double sp = 0.0, spp = 0.0, spy = 0.0;
    for (int k = 0; k < np; k++) {
        long i = i0 + k;
        if (i < 0 || (size_t)i >= m)
            continue;
        sp += pv[k], spp += pv[k] * pv[k], spy += pv[k] * y[i];
    }
    double det = (double)m * spp - sp * sp;
    if (!(det > 0.0)) {
        *e = 0.0;
        return syy;
    }
    *e = (double)m * spy / det;      /* [m sp; sp spp][c; e] = [0; spy] */
    return fmax(syy - *e * spy, 0.0); /* S = Syy - c Sy - e Spy with Sy = 0 */
}

/* The differences of order k of f into d (n - k values). */
static void differences(const double *f, size_t n, int k, double *d)
{
    for (size_t i = 0; i + (size_t)k < n; i++)
        d[i] = tl_fd_binomial(f + i, k); /* (3.53) */
}

static double max_abs(const double *d, size_t m)
{
    double big = 0.0;
    for (size_t i = 0; i < m; i++)
        big = fmax(big, fabs(d[i]));
    return big;
}

/* Removes the mean of y; returns the sum of squares about it. */
static double centre(double *y, size_t m)
{
    double s = 0.0, ss = 0.0;
    for (size_t i = 0; i < m; i++)
        s += y[i];
    s /= (double)m;
    for (size_t i = 0; i < m; i++)
        y[i] -= s, ss += y[i] * y[i];
    return ss;
}

void tl_fd_find_outlier(const double *f, size_t n, tl_fd_outlier *o)
{
    static const double p4[5] = {1, -4, 6, -4, 1}; /* (-1)^(4-j) C_4^j, j = 4..0 */
    static const double p2[5][3] = {
        {1, 0, 0}, {-2, 1, 0}, {1, -2, 1}, {0, 1, -2}, {0, 0, 1}};
    o->flagged = 0, o->b = 0, o->e = 0.0, o->r0 = 0.0, o->rb = 0.0;
    if (n < 5)
        return;
    double *d2 = malloc(2 * n * sizeof *d2);
    if (!d2)
        return; /* no check rather than a failed run */
    double *d4 = d2 + n, big = max_abs(f, n);
    differences(f, n, 2, d2);
    differences(f, n, 4, d4);
    int rough = max_abs(d4, n - 4) > max_abs(d2, n - 2);
    int global = n >= 6;
    double *y = global ? d4 : d2;
    size_t m = global ? n - 4 : 3;
    double syy = centre(y, m), best = INFINITY;
    for (size_t b = 0; b < n; b++) {
        double e, s;
        if (global) /* the pattern's value at i = b - 4 + k is p4[k] */
            s = fit_pattern(y, m, syy, (long)b - 4, p4, 5, &e);
        else
            s = fit_pattern(y, m, syy, 0, p2[b], 3, &e);
        if (s < best)
            best = s, o->b = b, o->e = e;
    }
    o->r0 = sqrt(syy / (double)m);
    o->rb = sqrt(best / (double)m);
    o->flagged = rough && o->r0 > TL_FD_SMOOTH_RATIO * o->rb && o->r0 > 1e-12 * big;
    free(d2);
}
