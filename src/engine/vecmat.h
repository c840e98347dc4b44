/* trajlab: 3-vectors and 3x3 rotation matrices (section 1.1).
 *
 * Vectors are double[3], matrices double[3][3] (row-major, A[i][j] is row i,
 * column j), ERFA style: inputs first, outputs last into caller arrays.
 * Every output may alias an input (results are formed in a temporary).
 *
 * Matrix inputs are not modified.  They are not declared const because
 * ISO C before C23 does not convert double (*)[3] to const double (*)[3]
 * without a diagnostic (-Wpedantic); vector inputs are const.
 */
#ifndef TL_VECMAT_H
#define TL_VECMAT_H

/* Vectors. */
void tl_vcopy(const double a[3], double out[3]);
void tl_vset(double x, double y, double z, double out[3]);
double tl_vdot(const double a[3], const double b[3]);
void tl_vcross(const double a[3], const double b[3], double out[3]);
double tl_vnorm(const double a[3]);
void tl_vscale(double s, const double a[3], double out[3]);
void tl_vadd(const double a[3], const double b[3], double out[3]);
void tl_vsub(const double a[3], const double b[3], double out[3]);
/* out = a + s b */
void tl_vaxpy(const double a[3], double s, const double b[3], double out[3]);
/* Unit vector of a; returns |a|.  For a = 0, out = 0 and 0 is returned. */
double tl_vunit(const double a[3], double out[3]);

/* Matrices. */
void tl_mcopy(double A[3][3], double out[3][3]);
void tl_mident(double out[3][3]);
void tl_mxv(double A[3][3], const double v[3], double out[3]);   /* out = A v   (1.1) */
void tl_mtxv(double A[3][3], const double v[3], double out[3]);  /* out = A^T v */
void tl_mxm(double A[3][3], double B[3][3], double out[3][3]);   /* out = A B   */
void tl_mtrans(double A[3][3], double out[3][3]);                /* out = A^T   */
double tl_mdet(double A[3][3]);
/* max |(A A^T - E)_ij|: 0 for an orthonormal matrix (1.2). */
double tl_morth_err(double A[3][3]);
/* 1 if A is a proper rotation to tol: A A^T = E and det A = +1 (1.2). */
int tl_mis_rotation(double A[3][3], double tol);

/* Elementary rotations of the frame by an angle (rad) about axis 1, 2, 3,
 * the book's example (1.1) (L191-L193). */
void tl_rx(double a, double out[3][3]);
void tl_ry(double b, double out[3][3]);
void tl_rz(double g, double out[3][3]);

#endif
