/* trajlab: 3-vectors and 3x3 rotation matrices (Savinov 2007, section 1.1).
 *
 * Pure functions: no I/O, no globals, no allocation.  Outputs may alias
 * inputs.  See vecmat.h.
 */
#include "vecmat.h"

#include <math.h>
#include <string.h>

void tl_vcopy(const double a[3], double out[3])
{
    memmove(out, a, 3 * sizeof a[0]);
}

void tl_vset(double x, double y, double z, double out[3])
{
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

double tl_vdot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void tl_vcross(const double a[3], const double b[3], double out[3])
{
    double c[3] = {a[1] * b[2] - a[2] * b[1],
                   a[2] * b[0] - a[0] * b[2],
                   a[0] * b[1] - a[1] * b[0]};
    tl_vcopy(c, out);
}

double tl_vnorm(const double a[3])
{
    return sqrt(tl_vdot(a, a));
}

void tl_vscale(double s, const double a[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = s * a[i];
}

void tl_vadd(const double a[3], const double b[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] + b[i];
}

void tl_vsub(const double a[3], const double b[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] - b[i];
}

void tl_vaxpy(const double a[3], double s, const double b[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] + s * b[i];
}

double tl_vunit(const double a[3], double out[3])
{
    double n = tl_vnorm(a);
    tl_vscale(n > 0.0 ? 1.0 / n : 0.0, a, out);
    return n;
}

void tl_mcopy(double A[3][3], double out[3][3])
{
    memmove(out, A, 9 * sizeof A[0][0]);
}

void tl_mident(double out[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            out[i][j] = (i == j) ? 1.0 : 0.0;
}

/* (1.1) v' = A v. */
void tl_mxv(double A[3][3], const double v[3], double out[3])
{
    double w[3];
    for (int i = 0; i < 3; i++)
        w[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
    tl_vcopy(w, out);
}

/* v = A^T v': the inverse transformation of (1.1), since A^-1 = A^T (1.2). */
void tl_mtxv(double A[3][3], const double v[3], double out[3])
{
    double w[3];
    for (int i = 0; i < 3; i++)
        w[i] = A[0][i] * v[0] + A[1][i] * v[1] + A[2][i] * v[2];
    tl_vcopy(w, out);
}

void tl_mxm(double A[3][3], double B[3][3], double out[3][3])
{
    double C[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    tl_mcopy(C, out);
}

void tl_mtrans(double A[3][3], double out[3][3])
{
    double T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[i][j] = A[j][i];
    tl_mcopy(T, out);
}

double tl_mdet(double A[3][3])
{
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1])
         - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
         + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

/* (1.2) A A^T = E: the largest deviation of an element. */
double tl_morth_err(double A[3][3])
{
    double err = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2];
            double d = fabs(s - (i == j ? 1.0 : 0.0));
            if (!(d <= err)) /* NaN propagates */
                err = d;
        }
    return err;
}

/* (1.2) A A^T = E and det A = 1. */
int tl_mis_rotation(double A[3][3], double tol)
{
    return tl_morth_err(A) <= tol && fabs(tl_mdet(A) - 1.0) <= tol;
}

/* Elementary rotations, (1.1) example (L191-L193): the matrix takes the
 * components of a vector in the original frame to those in the frame
 * rotated by the angle about the axis (a passive rotation). */
static void elementary(int axis, double ang, double out[3][3])
{
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    double c = cos(ang), s = sin(ang);
    tl_mident(out);
    out[i][i] = c;
    out[i][j] = s;
    out[j][i] = -s;
    out[j][j] = c;
}

/* Rx(a) = [[1,0,0],[0,cos a,sin a],[0,-sin a,cos a]] (1.1). */
void tl_rx(double a, double out[3][3])
{
    elementary(0, a, out);
}

/* Ry(b) = [[cos b,0,-sin b],[0,1,0],[sin b,0,cos b]] (1.1). */
void tl_ry(double b, double out[3][3])
{
    elementary(1, b, out);
}

/* Rz(g) = [[cos g,sin g,0],[-sin g,cos g,0],[0,0,1]] (1.1). */
void tl_rz(double g, double out[3][3])
{
    elementary(2, g, out);
}
