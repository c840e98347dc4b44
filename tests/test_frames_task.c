/* frames (sections 1.1-1.2, tasks 1.1-1.3) against independent truth:
 * the book's matrices written out here element by element (the seed
 * inventory's corrected rows of (1.4), (1.6), (1.8), (1.12)) and composed
 * here from elementary rotations (A = A3 A2 A1); velocities built here from
 * known angles; task 1.1 solved here by hand for the default entries and
 * checked on rotations whose entries are known. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "problem_test.h"

#define DEG (3.14159265358979323846 / 180.0)

static const tl_problem *fr(void)
{
    return pt_problem("frames");
}

static void defaults(double *v)
{
    pt_defaults(fr(), v);
}

static void set(double *v, const char *name, double x)
{
    pt_set(fr(), v, name, x);
}

static void run_ok(const double *v, tl_result *r)
{
    pt_run_ok(fr(), v, NULL, r);
}

static double sval(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

typedef double mat[3][3];

static void mul(mat A, mat B, mat C)
{
    mat T;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            T[i][j] = 0;
            for (int k = 0; k < 3; k++)
                T[i][j] += A[i][k] * B[k][j];
        }
    memcpy(C, T, sizeof T);
}

/* The book's elementary matrices of (1.1) (L191-L193). */
static void r1(double a, mat A)
{
    mat M = {{1, 0, 0}, {0, cos(a), sin(a)}, {0, -sin(a), cos(a)}};
    memcpy(A, M, sizeof M);
}
static void r2(double a, mat A)
{
    mat M = {{cos(a), 0, -sin(a)}, {0, 1, 0}, {sin(a), 0, cos(a)}};
    memcpy(A, M, sizeof M);
}
static void r3(double a, mat A)
{
    mat M = {{cos(a), sin(a), 0}, {-sin(a), cos(a), 0}, {0, 0, 1}};
    memcpy(A, M, sizeof M);
}

/* Row n (1-based) of a series of matrices as a matrix. */
static void row_matrix(const tl_series *s, size_t row, mat A)
{
    int c = tl_series_col(s, "a11");
    ck_assert_int_ge(c, 0);
    for (int k = 0; k < 9; k++)
        A[k / 3][k % 3] = tl_series_get(s, row, (size_t)c + (size_t)k);
}

static void assert_mat(mat A, mat B, double tol, const char *what)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ck_assert_msg(fabs(A[i][j] - B[i][j]) <= tol, "%s: a%d%d = %.17g, wanted %.17g",
                          what, i + 1, j + 1, A[i][j], B[i][j]);
}

static void assert_rotation(mat A, double tol)
{
    mat At, P;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            At[i][j] = A[j][i];
    mul(A, At, P);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TL_ASSERT_NEAR(P[i][j], i == j, tol);
    double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                 A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                 A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    TL_ASSERT_NEAR(det, 1.0, tol);
}

static const double angle_sets[][9] = {
    /* lat, lon, azimuth, S [h], yaw, pitch, roll, alpha, beta */
    {45.6, 63.3, 65, 6, 10, 30, 5, 10, 5},
    {-33.9, -70.7, 190, 23.5, -120, -80, 170, -150, -60},
    {0, 180, 0, 0, 0, 90, 0, 0, 90},
    {89.9, -179.9, 359, 12.25, 179, -45, -179, 179, 1},
};

START_TEST(section_matrices_are_the_book_s)
{
    const double *w = angle_sets[_i];
    double v[TL_MAX_PARAMS];
    defaults(v);
    const char *names[9] = {"lat", "lon", "azimuth", "s_h", "yaw", "pitch", "roll", "alpha",
                            "beta"};
    for (int k = 0; k < 9; k++)
        set(v, names[k], w[k]);
    tl_result r;
    run_ok(v, &r);
    const tl_series *s = tl_result_series(&r, "matrices");
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_eq(s->nrows, 8);
    double f = w[0] * DEG, l = w[1] * DEG, psi = w[2] * DEG, th = w[3] * 15 * DEG;
    double ya = w[4] * DEG, pi_ = w[5] * DEG, ro = w[6] * DEG, al = w[7] * DEG, be = w[8] * DEG;
    mat want[6];
    /* (1.3) */
    mat A3 = {{cos(th), -sin(th), 0}, {sin(th), cos(th), 0}, {0, 0, 1}};
    memcpy(want[0], A3, sizeof A3);
    /* (1.4) A_m2, columns north, up, east */
    mat A4 = {{-cos(l) * sin(f), cos(l) * cos(f), -sin(l)},
              {-sin(l) * sin(f), sin(l) * cos(f), cos(l)},
              {cos(f), sin(f), 0}};
    memcpy(want[1], A4, sizeof A4);
    /* (1.5) A_cz = A_m2 A_cm */
    mat Acm = {{cos(psi), 0, -sin(psi)}, {0, 1, 0}, {sin(psi), 0, cos(psi)}};
    mul(A4, Acm, want[2]);
    /* (1.6) the inventory's corrected rows, delta = lambda + omega_e S */
    double d = l + th;
    mat A6 = {{-cos(d) * sin(f) * cos(psi) - sin(d) * sin(psi), cos(d) * cos(f),
               cos(d) * sin(f) * sin(psi) - sin(d) * cos(psi)},
              {-sin(d) * sin(f) * cos(psi) + cos(d) * sin(psi), sin(d) * cos(f),
               sin(d) * sin(f) * sin(psi) + cos(d) * cos(psi)},
              {cos(f) * cos(psi), sin(f), -cos(f) * sin(psi)}};
    memcpy(want[3], A6, sizeof A6);
    /* (1.8) the inventory's corrected rows, psi = yaw, v = pitch, g = roll */
    mat A8 = {{cos(pi_) * cos(ya), sin(pi_), -cos(pi_) * sin(ya)},
              {sin(ro) * sin(ya) - cos(ro) * sin(pi_) * cos(ya), cos(pi_) * cos(ro),
               sin(ro) * cos(ya) + cos(ro) * sin(pi_) * sin(ya)},
              {cos(ro) * sin(ya) + sin(ro) * sin(pi_) * cos(ya), -sin(ro) * cos(pi_),
               cos(ro) * cos(ya) - sin(ro) * sin(pi_) * sin(ya)}};
    memcpy(want[4], A8, sizeof A8);
    /* (1.12) */
    mat A12 = {{cos(al) * cos(be), sin(al), -cos(al) * sin(be)},
               {-sin(al) * cos(be), cos(al), sin(al) * sin(be)},
               {sin(be), 0, cos(be)}};
    memcpy(want[5], A12, sizeof A12);
    for (size_t k = 0; k < 6; k++) {
        mat A;
        row_matrix(s, k, A);
        assert_mat(A, want[k], 1e-12, "matrix");
        assert_rotation(A, 1e-12);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)tl_series_col(s, "det")), 1.0, 1e-12);
        TL_ASSERT_NEAR(tl_series_get(s, k, (size_t)tl_series_col(s, "orth")), 0.0, 1e-12);
    }
    /* A = A3 A2 A1 with the elementary rotations: (1.8) = A_g A_v A_psi,
     * (1.12) = A_a A_b, (1.6) = (1.3) (1.5) */
    mat E1, E2, E3, P;
    r2(ya, E1);
    r3(pi_, E2);
    r1(ro, E3);
    mul(E2, E1, P);
    mul(E3, P, P);
    assert_mat(want[4], P, 1e-12, "(1.8) = Ag Av Apsi");
    r3(al, E1);
    r2(be, E2);
    mul(E1, E2, P);
    assert_mat(want[5], P, 1e-12, "(1.12) = Aa Ab");
    mul(A3, want[2], P);
    assert_mat(want[3], P, 1e-12, "(1.6) = (1.3) (1.5)");
    TL_ASSERT_NEAR(sval(&r, "orth_max"), 0.0, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "det_min"), 1.0, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "det_max"), 1.0, 1e-12);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_1_2_book_values)
{
    /* V_c = [sqrt3/2; -sqrt3/4; 1/4] V: sin b = 1/4, tg a = 1/2 */
    double v[TL_MAX_PARAMS];
    pt_task(fr(), "1.2", v);
    tl_result r;
    run_ok(v, &r);
    double a = atan(0.5), b = asin(0.25);
    TL_ASSERT_NEAR(sval(&r, "alpha"), a, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "beta"), b, 1e-12);
    TL_ASSERT_NEAR(cos(sval(&r, "beta")), sqrt(15.0) / 4, 1e-12); /* inventory: 0.968 */
    TL_ASSERT_NEAR(sval(&r, "V"), 100.0, 1e-9);
    TL_ASSERT_NEAR(sval(&r, "t12_a11"), sqrt(3.0) / 2, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t12_a21"), -sqrt(3.0) / 4, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t12_a31"), 0.25, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t12_a12"), sin(a), 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t12_a32"), 0.0, 1e-15);
    /* the whole matrix (1.12) written out from a and b, and a rotation */
    mat W = {{cos(a) * cos(b), sin(a), -cos(a) * sin(b)},
             {-sin(a) * cos(b), cos(a), sin(a) * sin(b)},
             {sin(b), 0, cos(b)}}, A;
    for (int k = 0; k < 9; k++)
        A[k / 3][k % 3] = sval(&r, (const char *[]){"t12_a11", "t12_a12", "t12_a13", "t12_a21",
                                                    "t12_a22", "t12_a23", "t12_a31", "t12_a32",
                                                    "t12_a33"}[k]);
    assert_mat(A, W, 1e-12, "task 1.2 (1.12)");
    assert_rotation(A, 1e-12);
    /* its first column is the velocity's direction: V_body = A [V; 0; 0] */
    double V = 100.0, vb[3] = {sqrt(3.0) / 2 * V, -sqrt(3.0) / 4 * V, V / 4};
    for (int i = 0; i < 3; i++)
        TL_ASSERT_NEAR(A[i][0] * V, vb[i], 1e-10);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_1_3_by_its_preset)
{
    /* the velocity of task 1.2: cos a_n = v_x/V = sqrt3/2, so a_n = 30 deg;
     * tg g_a = v_z/(-v_y) = (1/4)/(sqrt3/4), so g_a = 30 deg */
    double v[TL_MAX_PARAMS];
    pt_task(fr(), "1.3", v);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "alpha_n"), 30 * DEG, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "gamma_a"), 30 * DEG, 1e-12);
    ck_assert(sval(&r, "gamma_a_defined") == 1.0);
    /* the matrix Rx(g_a) Rz(a_n) of the elementary rotations of (1.1),
     * written out here: rows (ca, sa, 0), (-sa cg, ca cg, sg), (sa sg, -ca sg, cg) */
    double ca = cos(30 * DEG), sa = sin(30 * DEG), cg = cos(30 * DEG), sg = sin(30 * DEG);
    mat W = {{ca, sa, 0}, {-sa * cg, ca * cg, sg}, {sa * sg, -ca * sg, cg}}, A;
    const tl_series *s = tl_result_series(&r, "matrices");
    ck_assert_ptr_nonnull(s);
    row_matrix(s, 7, A);
    assert_mat(A, W, 1e-12, "task 1.3 modified velocity -> body");
    assert_rotation(A, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t13_a21"), -sa * cg, 1e-12);
    TL_ASSERT_NEAR(sval(&r, "t13_a33"), cg, 1e-12);
    /* x_n is along V: the first column is V/|V| */
    double vb[3] = {sqrt(3.0) / 2, -sqrt(3.0) / 4, 0.25};
    for (int i = 0; i < 3; i++)
        TL_ASSERT_NEAR(A[i][0], vb[i], 1e-12);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_1_2_and_1_3_round_trip)
{
    /* velocities built from known angles give the angles back */
    double al = (-170 + 23.7 * _i) * DEG, be = (-80 + 11.3 * _i) * DEG, V = 250 + 50 * _i;
    double an = (5 + 12.1 * _i) * DEG, ga = (-175 + 27.9 * _i) * DEG;
    double v[TL_MAX_PARAMS];
    defaults(v);
    set(v, "vx", V * cos(al) * cos(be));
    set(v, "vy", -V * sin(al) * cos(be));
    set(v, "vz", V * sin(be));
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "alpha"), al, 1e-10);
    TL_ASSERT_NEAR(sval(&r, "beta"), be, 1e-10);
    TL_ASSERT_NEAR(sval(&r, "V"), V, 1e-9);
    tl_result_free(&r);
    set(v, "vx", V * cos(an));
    set(v, "vy", -V * sin(an) * cos(ga));
    set(v, "vz", V * sin(an) * sin(ga));
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "alpha_n"), an, 1e-10);
    TL_ASSERT_NEAR(sval(&r, "gamma_a"), ga, 1e-10);
    const tl_series *s = tl_result_series(&r, "matrices");
    mat A;
    row_matrix(s, 7, A);
    assert_rotation(A, 1e-12);
    /* x_n along V; y_n in the plane of the body x axis and V */
    double ux[3] = {cos(an), -sin(an) * cos(ga), sin(an) * sin(ga)};
    for (int i = 0; i < 3; i++)
        TL_ASSERT_NEAR(A[i][0], ux[i], 1e-12);
    double yn[3] = {A[0][1], A[1][1], A[2][1]};
    /* det[e_x, V, y_n] = V_y y_nz - V_z y_ny = 0 */
    TL_ASSERT_NEAR(ux[1] * yn[2] - ux[2] * yn[1], 0.0, 1e-12);
    /* y_n on the side of the normal force of (1.29), whose (y, z) parts are
     * along (cos g, -sin g), for a_n < 90 deg (it turns over beyond) */
    TL_ASSERT_NEAR(yn[1] * -sin(ga) - yn[2] * cos(ga), 0.0, 1e-12);
    ck_assert((yn[1] * cos(ga) - yn[2] * sin(ga)) * cos(an) > 0);
    tl_result_free(&r);
}
END_TEST

/* Task 1.1 solved by hand for a11 = a12 = a21 = 1/2: a13 = s1 sqrt2/2,
 * a31 = s3 sqrt2/2, then row 2 from row2.row1 = 0 and
 * (row1 x row2)_1 = a31, a linear 2x2 system, and row 3 = row1 x row2. */
static void hand_completion(int s1, int s3, mat A)
{
    double c = s1 * sqrt(0.5), a31 = s3 * sqrt(0.5);
    double a22 = (-0.125 - c * a31) / 0.75, a23 = (0.5 * a31 - 0.25 * c) / 0.75;
    double r1v[3] = {0.5, 0.5, c}, r2v[3] = {0.5, a22, a23};
    double r3v[3] = {r1v[1] * r2v[2] - r1v[2] * r2v[1], r1v[2] * r2v[0] - r1v[0] * r2v[2],
                     r1v[0] * r2v[1] - r1v[1] * r2v[0]};
    for (int j = 0; j < 3; j++) {
        A[0][j] = r1v[j];
        A[1][j] = r2v[j];
        A[2][j] = r3v[j];
    }
}

static int find_in(const tl_series *s, mat W)
{
    for (size_t k = 0; k < s->nrows; k++) {
        mat A;
        row_matrix(s, k, A);
        double d = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                d = fmax(d, fabs(A[i][j] - W[i][j]));
        if (d < 1e-9)
            return (int)k;
    }
    return -1;
}

START_TEST(task_1_1_by_its_preset)
{
    double v[TL_MAX_PARAMS];
    pt_task(fr(), "1.1", v); /* a11 = a12 = a21 = 1/2, a31 > 0 */
    tl_result r;
    run_ok(v, &r);
    const tl_series *s = tl_result_series(&r, "completions");
    ck_assert_ptr_nonnull(s);
    TL_ASSERT_NEAR(sval(&r, "c11_count"), 4, 0);
    TL_ASSERT_NEAR(sval(&r, "c11_count_cond"), 2, 0);
    ck_assert_uint_eq(s->nrows, 4);
    int cc = tl_series_col(s, "cond");
    for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s3 = -1; s3 <= 1; s3 += 2) {
            mat W;
            hand_completion(s1, s3, W);
            assert_rotation(W, 1e-12); /* the hand solution is one */
            int k = find_in(s, W);
            ck_assert_msg(k >= 0, "hand completion s1 = %d, s3 = %d not found", s1, s3);
            TL_ASSERT_NEAR(tl_series_get(s, (size_t)k, (size_t)cc), s3 > 0, 0);
        }
    /* every listed completion: a rotation (checked here) with the given entries */
    for (size_t k = 0; k < s->nrows; k++) {
        mat A;
        row_matrix(s, k, A);
        assert_rotation(A, 1e-10);
        TL_ASSERT_NEAR(A[0][0], 0.5, 1e-10);
        TL_ASSERT_NEAR(A[0][1], 0.5, 1e-10);
        TL_ASSERT_NEAR(A[1][0], 0.5, 1e-10);
    }
    /* the two with a31 > 0 are in the summary */
    TL_ASSERT_NEAR(sval(&r, "c1_a31"), sqrt(0.5), 1e-12);
    TL_ASSERT_NEAR(sval(&r, "c2_a31"), sqrt(0.5), 1e-12);
    ck_assert_str_eq(tl_result_find(&r, "c11_status")->text, "isolated solutions: all listed");
    tl_result_free(&r);
}
END_TEST

static const char *const entry_names[9] = {"a11", "a12", "a13", "a21", "a22",
                                           "a23", "a31", "a32", "a33"};

/* The given entries of task 1.1 from a pattern "110100000" (a11..a33). */
static void set_given(double *v, const char *pat)
{
    for (int k = 0; k < 9; k++) {
        char name[16];
        snprintf(name, sizeof name, "%s_given", entry_names[k]);
        set(v, name, pat[k] == '1');
    }
}

/* patterns with isolated completions */
static const char *const patterns[] = {"110100000", "100010001", "011001100", "000110001",
                                       "101010000", "110110000"};

START_TEST(task_1_1_every_completion_of_a_known_rotation)
{
    /* a rotation with known entries: it must be among the completions and
     * every completion must be a rotation with those entries */
    const char *pat = patterns[_i % 6];
    mat R, E1, E2, E3;
    r1(0.3 + 0.7 * _i, E1);
    r2(-0.4 + 0.5 * _i, E2);
    r3(1.1 - 0.9 * _i, E3);
    mul(E2, E1, R);
    mul(E3, R, R);
    double v[TL_MAX_PARAMS];
    defaults(v);
    set_given(v, pat);
    set(v, "positive", 0); /* the option "none" */
    for (int k = 0; k < 9; k++)
        set(v, entry_names[k], pat[k] == '1' ? R[k / 3][k % 3] : 0.0);
    tl_result r;
    run_ok(v, &r);
    const tl_series *s = tl_result_series(&r, "completions");
    ck_assert_msg(find_in(s, R) >= 0, "pattern %s: the rotation is not among %zu completions",
                  pat, s->nrows);
    ck_assert_uint_ge(s->nrows, 1);
    ck_assert_uint_le(s->nrows, 8);
    for (size_t k = 0; k < s->nrows; k++) {
        mat A;
        row_matrix(s, k, A);
        assert_rotation(A, 1e-10);
        for (int e = 0; e < 9; e++)
            if (pat[e] == '1')
                TL_ASSERT_NEAR(A[e / 3][e % 3], R[e / 3][e % 3], 1e-10);
    }
    tl_result_free(&r);
}
END_TEST

START_TEST(task_1_1_continuum_and_no_solution)
{
    double v[TL_MAX_PARAMS];
    tl_result r;
    /* a whole row given: rotations about it form a continuum */
    defaults(v);
    set_given(v, "111000000");
    set(v, "a11", 0.6);
    set(v, "a12", 0.8);
    set(v, "a13", 0.0);
    run_ok(v, &r);
    ck_assert_str_eq(tl_result_find(&r, "c11_status")->text,
                     "the given entries do not fix the matrix (a continuum)");
    tl_result_free(&r);
    /* a row longer than 1: no rotation matrix */
    set(v, "a13", 0.5);
    run_ok(v, &r);
    ck_assert_str_eq(tl_result_find(&r, "c11_status")->text,
                     "no rotation matrix has these entries");
    TL_ASSERT_NEAR(sval(&r, "c11_count"), 0, 0);
    /* no completion: the completions' entries are not computed (not 0) */
    const tl_summary_item *c1 = tl_result_find(&r, "c1_a11");
    ck_assert_ptr_nonnull(c1);
    ck_assert_int_eq(c1->set, 0);
    ck_assert(isnan(c1->value));
    tl_result_free(&r);
}
END_TEST

static void refused(double *v, const char *text)
{
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(fr(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, text) != NULL, "message \"%s\" lacks \"%s\"", r.message,
                  text);
    tl_result_free(&r);
}

START_TEST(invalid_inputs_are_refused)
{
    double v[TL_MAX_PARAMS];
    defaults(v);
    set_given(v, "110000000");
    refused(v, "a11_given..a33_given: 2 entries are given: task 1.1 needs at least 3");
    defaults(v);
    set(v, "a22_given", 2);
    refused(v, "a22_given = 2 is out of range: allowed off (0) or on (1)");
    defaults(v);
    set(v, "positive", 14);
    refused(v, "positive = 14 is not one of the options: none, a11, a12");
    defaults(v);
    set(v, "vx", 0);
    set(v, "vy", 0);
    set(v, "vz", 0);
    refused(v, "must not be zero");
    defaults(v);
    set(v, "a11", 1.5);
    refused(v, "a11 = 1.5 is out of range");
}
END_TEST

START_TEST(tasks_and_kinds_are_declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(fr(), &err) == TL_OK, "%s", err.msg);
    ck_assert_ptr_nonnull(tl_problem_preset(fr(), "1.1"));
    ck_assert_ptr_nonnull(tl_problem_preset(fr(), "1.2"));
    ck_assert_ptr_nonnull(tl_problem_preset(fr(), "1.3"));
    int g = tl_param_find(fr()->params, fr()->nparams, "a32_given");
    ck_assert_int_ge(g, 0);
    ck_assert_int_eq(fr()->params[g].kind, TL_PK_SWITCH);
    ck_assert_int_lt(tl_param_find(fr()->params, fr()->nparams, "known"), 0);
    int k = tl_param_find(fr()->params, fr()->nparams, "positive");
    ck_assert_int_ge(k, 0);
    const tl_param_def *d = &fr()->params[k];
    ck_assert_int_eq(d->kind, TL_PK_CHOICE);
    /* the options are "none" and the nine entries, each holding its ij */
    ck_assert_uint_eq(d->noptions, 10);
    TL_ASSERT_NEAR(tl_param_option_parse(d, "none")->value, 0, 0);
    for (int i = 1; i <= 3; i++)
        for (int j = 1; j <= 3; j++) {
            char name[8];
            snprintf(name, sizeof name, "a%d%d", i, j);
            const tl_choice *c = tl_param_option_parse(d, name);
            ck_assert_msg(c != NULL, "no option %s", name);
            TL_ASSERT_NEAR(c->value, 10 * i + j, 0);
        }
    TL_ASSERT_NEAR(d->def, 31, 0); /* a31 > 0, as the book asks */
}
END_TEST

START_TEST(the_sign_condition_picks_the_completions)
{
    /* positive = a13 (value 13): of the four completions of the book's
     * entries, those with a13 > 0 (s1 = +1 in the hand solution) */
    double v[TL_MAX_PARAMS];
    pt_task(fr(), "1.1", v);
    const tl_param_def *d = &fr()->params[tl_param_find(fr()->params, fr()->nparams,
                                                         "positive")];
    set(v, "positive", tl_param_option_parse(d, "a13")->value);
    tl_result r;
    run_ok(v, &r);
    TL_ASSERT_NEAR(sval(&r, "c11_count_cond"), 2, 0);
    TL_ASSERT_NEAR(sval(&r, "c1_a13"), sqrt(0.5), 1e-12);
    TL_ASSERT_NEAR(sval(&r, "c2_a13"), sqrt(0.5), 1e-12);
    tl_result_free(&r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("frames_task");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, section_matrices_are_the_book_s, 0, 4);
    tcase_add_test(tc, task_1_2_book_values);
    tcase_add_loop_test(tc, task_1_2_and_1_3_round_trip, 0, 12);
    tcase_add_test(tc, task_1_3_by_its_preset);
    tcase_add_test(tc, task_1_1_by_its_preset);
    tcase_add_test(tc, tasks_and_kinds_are_declared);
    tcase_add_test(tc, the_sign_condition_picks_the_completions);
    tcase_add_loop_test(tc, task_1_1_every_completion_of_a_known_rotation, 0, 12);
    tcase_add_test(tc, task_1_1_continuum_and_no_solution);
    tcase_add_test(tc, invalid_inputs_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
