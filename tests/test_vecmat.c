/* Unit tests of src/engine/vecmat.c: vector identities, the elementary
 * rotations written out as in the book's example (1.1), and (1.2). */
#include "check_tap.h"

#include "constants.h"
#include "vecmat.h"

static void assert_mat_near(double A[3][3], double B[3][3], double tol)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TL_ASSERT_NEAR(A[i][j], B[i][j], tol);
}

START_TEST(test_vector_ops)
{
    const double a[3] = {1.0, -2.0, 3.0}, b[3] = {4.0, 0.5, -1.0};
    double c[3], d[3];
    TL_ASSERT_NEAR(tl_vdot(a, b), 4.0 - 1.0 - 3.0, 0.0);
    TL_ASSERT_NEAR(tl_vnorm(a), sqrt(14.0), 1e-15);
    tl_vcross(a, b, c);
    TL_ASSERT_NEAR(c[0], -2.0 * -1.0 - 3.0 * 0.5, 0.0);
    TL_ASSERT_NEAR(c[1], 3.0 * 4.0 - 1.0 * -1.0, 0.0);
    TL_ASSERT_NEAR(c[2], 1.0 * 0.5 - -2.0 * 4.0, 0.0);
    TL_ASSERT_NEAR(tl_vdot(c, a), 0.0, 1e-13);
    TL_ASSERT_NEAR(tl_vdot(c, b), 0.0, 1e-13);
    /* Lagrange's identity |a x b|^2 = |a|^2 |b|^2 - (a.b)^2. */
    TL_ASSERT_NEAR(tl_vdot(c, c), tl_vdot(a, a) * tl_vdot(b, b) - tl_vdot(a, b) * tl_vdot(a, b), 1e-12);
    tl_vadd(a, b, d);
    TL_ASSERT_NEAR(d[1], -1.5, 0.0);
    tl_vsub(a, b, d);
    TL_ASSERT_NEAR(d[2], 4.0, 0.0);
    tl_vscale(-2.0, a, d);
    TL_ASSERT_NEAR(d[0], -2.0, 0.0);
    tl_vaxpy(a, 2.0, b, d);
    TL_ASSERT_NEAR(d[0], 9.0, 0.0);
    TL_ASSERT_NEAR(tl_vunit(a, d), sqrt(14.0), 1e-15);
    TL_ASSERT_NEAR(tl_vnorm(d), 1.0, 1e-15);
    const double z[3] = {0, 0, 0};
    TL_ASSERT_NEAR(tl_vunit(z, d), 0.0, 0.0);
    TL_ASSERT_NEAR(tl_vnorm(d), 0.0, 0.0);
}
END_TEST

START_TEST(test_right_handed_basis)
{
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    double c[3];
    tl_vcross(ex, ey, c);
    TL_ASSERT_NEAR(c[0], 0.0, 0.0);
    TL_ASSERT_NEAR(c[1], 0.0, 0.0);
    TL_ASSERT_NEAR(c[2], 1.0, 0.0);
}
END_TEST

START_TEST(test_aliasing)
{
    double a[3] = {1, 2, 3}, b[3] = {-1, 0.5, 2};
    double want[3];
    tl_vcross(a, b, want);
    tl_vcross(a, b, a);
    for (int i = 0; i < 3; i++)
        TL_ASSERT_NEAR(a[i], want[i], 0.0);
    double A[3][3], B[3][3], C[3][3];
    tl_rx(0.3, A);
    tl_rz(-1.1, B);
    tl_mxm(A, B, C);
    tl_mxm(A, B, A);
    assert_mat_near(A, C, 0.0);
    double v[3] = {1, 2, 3}, w[3];
    tl_mxv(B, v, w);
    tl_mxv(B, v, v);
    for (int i = 0; i < 3; i++)
        TL_ASSERT_NEAR(v[i], w[i], 0.0);
    tl_mtrans(B, C);
    tl_mtrans(B, B);
    assert_mat_near(B, C, 0.0);
}
END_TEST

START_TEST(test_elementary_as_printed)
{
    /* The matrices of the example (1.1), L191-L193, written out. */
    const double a = 0.7, c = cos(a), s = sin(a);
    double Rx[3][3] = {{1, 0, 0}, {0, c, s}, {0, -s, c}};
    double Ry[3][3] = {{c, 0, -s}, {0, 1, 0}, {s, 0, c}};
    double Rz[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    double M[3][3];
    tl_rx(a, M);
    assert_mat_near(M, Rx, 0.0);
    tl_ry(a, M);
    assert_mat_near(M, Ry, 0.0);
    tl_rz(a, M);
    assert_mat_near(M, Rz, 0.0);
}
END_TEST

START_TEST(test_passive_rotation)
{
    /* Turning the frame by +90 deg about z: the old x axis has the
     * components (0, -1, 0) in the new frame. */
    const double ex[3] = {1, 0, 0};
    double R[3][3], v[3];
    tl_rz(TL_PI / 2, R);
    tl_mxv(R, ex, v);
    TL_ASSERT_NEAR(v[0], 0.0, 1e-16);
    TL_ASSERT_NEAR(v[1], -1.0, 1e-16);
    TL_ASSERT_NEAR(v[2], 0.0, 1e-16);
    tl_mtxv(R, v, v);
    TL_ASSERT_NEAR(v[0], 1.0, 1e-16);
}
END_TEST

START_TEST(test_orthonormal_det)
{
    /* (1.2) for composite rotations Rz(g) Ry(b) Rx(a) over a spread of
     * angles (a deterministic pseudo-random walk). */
    unsigned x = 12345u;
    for (int k = 0; k < 500; k++) {
        double ang[3];
        for (int j = 0; j < 3; j++) {
            x = x * 1103515245u + 12345u;
            ang[j] = ((x >> 8) % 100000u) * (4.0 * TL_PI / 100000.0) - 2.0 * TL_PI;
        }
        double A[3][3], B[3][3], C[3][3], At[3][3], I[3][3], E[3][3];
        tl_rx(ang[0], A);
        tl_ry(ang[1], B);
        tl_rz(ang[2], C);
        tl_mxm(B, A, B);
        tl_mxm(C, B, C);
        ck_assert(tl_mis_rotation(C, 1e-14));
        TL_ASSERT_NEAR(tl_mdet(C), 1.0, 1e-14);
        ck_assert(tl_morth_err(C) <= 1e-15);
        /* The inverse is the transpose (1.2). */
        tl_mtrans(C, At);
        tl_mxm(At, C, I);
        tl_mident(E);
        assert_mat_near(I, E, 1e-15);
    }
}
END_TEST

START_TEST(test_not_rotation)
{
    double M[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}; /* a reflection */
    TL_ASSERT_NEAR(tl_mdet(M), -1.0, 0.0);
    ck_assert(!tl_mis_rotation(M, 1e-12));
    double S[3][3] = {{2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    TL_ASSERT_NEAR(tl_morth_err(S), 3.0, 0.0);
    ck_assert(!tl_mis_rotation(S, 1e-12));
    double G[3][3] = {{2, -3, 1}, {2, 0, -1}, {1, 4, 5}};
    TL_ASSERT_NEAR(tl_mdet(G), 49.0, 1e-13); /* by cofactors: 2*4 +3*11 +1*8 */
}
END_TEST

START_TEST(test_composition_order)
{
    /* A rotation by a about z then by b about z equals one by a + b. */
    double A[3][3], B[3][3], C[3][3], D[3][3];
    tl_rz(0.4, A);
    tl_rz(1.3, B);
    tl_mxm(B, A, C);
    tl_rz(1.7, D);
    assert_mat_near(C, D, 1e-15);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("vecmat");
    TCase *tc = tcase_create("vecmat");
    tcase_add_test(tc, test_vector_ops);
    tcase_add_test(tc, test_right_handed_basis);
    tcase_add_test(tc, test_aliasing);
    tcase_add_test(tc, test_elementary_as_printed);
    tcase_add_test(tc, test_passive_rotation);
    tcase_add_test(tc, test_orthonormal_det);
    tcase_add_test(tc, test_not_rotation);
    tcase_add_test(tc, test_composition_order);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
