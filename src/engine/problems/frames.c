/* frames: section 1.2 of the book and tasks 1.1-1.3 (L161-L370).
 *
 * What it computes:
 *   - from the angles, the transition matrices of sections 1.1-1.2
 *     ((1.3), (1.4), (1.5), (1.6), (1.8), (1.12); src/engine/frames.c), each
 *     with its determinant and orthonormality error (1.2);
 *   - task 1.2: from the velocity components in body axes, the angle of
 *     attack alpha and the sideslip beta and the matrix (1.12);
 *   - task 1.3: from the same components, the total angle of attack
 *     alpha_n and the aerodynamic roll gamma_a and the matrix from the
 *     modified velocity frame to the body frame ((1.13), lost in the OCR;
 *     derived here from the frame's definition, L353-L362);
 *   - task 1.1: every completion of a partly given transition matrix with
 *     both frames right-handed (A A^T = E, det A = +1, (1.2)), and which of
 *     them satisfy the task's sign condition (a31 > 0 in the book).
 *
 * The entries given in task 1.1 are garbled in the OCR (L197-L201); the
 * default reading is a11 = a12 = a21 = 1/2 with a31 > 0. The given entries
 * are nine switches a11_given..a33_given, the sign condition a choice of
 * one entry (or none). The book's data of tasks 1.1-1.3 are the presets.
 */
#include <math.h>

#include "constants.h"
#include "frames.h"
#include "problem.h"
#include "sidereal.h"
#include "vecmat.h"

enum {
    P_LAT, P_LON, P_AZ, P_S, P_YAW, P_PITCH, P_ROLL, P_ALPHA, P_BETA,
    P_VX, P_VY, P_VZ,
    P_A11, P_A12, P_A13, P_A21, P_A22, P_A23, P_A31, P_A32, P_A33,
    P_G11, P_G12, P_G13, P_G21, P_G22, P_G23, P_G31, P_G32, P_G33,
    P_POS, NP
};

#define ANGLE(nm, lab, sym, def, lo, hi) \
    {nm, lab, sym, "deg", TL_DEG2RAD, def, lo, hi, 0, NULL}
#define ENTRY(nm, def) {nm, "task 1.1: entry " nm, nm, "", 1.0, def, -1, 1, 0, NULL}
#define GIVEN(nm, def)                                                                  \
    {nm "_given", "task 1.1: entry " nm " is given", "", "", 1.0, def, 0, 1, 0, NULL,   \
     NULL, TL_PK_SWITCH, NULL, 0}

/* The sign condition of task 1.1: an entry that must be > 0, or none. The
 * value ij (row i, column j) is the code the run reads. */
static const tl_choice positive_options[] = {
    {"none", "no sign condition", 0},
    {"a11", "a11 > 0", 11}, {"a12", "a12 > 0", 12}, {"a13", "a13 > 0", 13},
    {"a21", "a21 > 0", 21}, {"a22", "a22 > 0", 22}, {"a23", "a23 > 0", 23},
    {"a31", "a31 > 0", 31}, {"a32", "a32 > 0", 32}, {"a33", "a33 > 0", 33},
};

static const tl_param_def params[NP] = {
    [P_LAT] = ANGLE("lat", "latitude of the launch point", "φ", 45.6, -90, 90),
    [P_LON] = ANGLE("lon", "longitude of the launch point", "λ", 63.3, -180, 180),
    [P_AZ] = ANGLE("azimuth", "launch azimuth (from north to east)", "ψ", 65, -360, 360),
    [P_S] = {"s_h", "Greenwich sidereal time at launch", "S", "h", TL_HOUR_S, 6, 0, 24,
             TL_P_MAX_OPEN, NULL},
    [P_YAW] = ANGLE("yaw", "yaw angle", "ψ", 10, -180, 180),
    [P_PITCH] = ANGLE("pitch", "pitch angle", "ϑ", 30, -90, 90),
    [P_ROLL] = ANGLE("roll", "roll angle", "γ", 5, -180, 180),
    [P_ALPHA] = ANGLE("alpha", "angle of attack", "α", 10, -180, 180),
    [P_BETA] = ANGLE("beta", "sideslip angle", "β", 5, -90, 90),
    /* task 1.2: V_c = [sqrt(3)/2 V; -sqrt(3)/4 V; V/4] with V = 100 m/s */
    [P_VX] = {"vx", "tasks 1.2-1.3: body velocity component", "v_x", "m/s", 1.0,
              86.602540378443865, -1e5, 1e5, 0, NULL},
    [P_VY] = {"vy", "tasks 1.2-1.3: body velocity component", "v_y", "m/s", 1.0,
              -43.301270189221932, -1e5, 1e5, 0, NULL},
    [P_VZ] = {"vz", "tasks 1.2-1.3: body velocity component", "v_z", "m/s", 1.0, 25, -1e5,
              1e5, 0, NULL},
    [P_A11] = ENTRY("a11", 0.5), [P_A12] = ENTRY("a12", 0.5), [P_A13] = ENTRY("a13", 0),
    [P_A21] = ENTRY("a21", 0.5), [P_A22] = ENTRY("a22", 0), [P_A23] = ENTRY("a23", 0),
    [P_A31] = ENTRY("a31", 0), [P_A32] = ENTRY("a32", 0), [P_A33] = ENTRY("a33", 0),
    [P_G11] = GIVEN("a11", 1), [P_G12] = GIVEN("a12", 1), [P_G13] = GIVEN("a13", 0),
    [P_G21] = GIVEN("a21", 1), [P_G22] = GIVEN("a22", 0), [P_G23] = GIVEN("a23", 0),
    [P_G31] = GIVEN("a31", 0), [P_G32] = GIVEN("a32", 0), [P_G33] = GIVEN("a33", 0),
    [P_POS] = {"positive", "task 1.1: entry required to be > 0", "", "", 1.0, 31, 0, 33, 0,
               NULL, NULL, TL_PK_CHOICE, positive_options,
               sizeof positive_options / sizeof positive_options[0]},
};

static const tl_column mat_cols[] = {
    {"n", "matrix", "", 1.0},
    {"eq", "equation", "", 1.0},
    {"a11", "a11", "", 1.0}, {"a12", "a12", "", 1.0}, {"a13", "a13", "", 1.0},
    {"a21", "a21", "", 1.0}, {"a22", "a22", "", 1.0}, {"a23", "a23", "", 1.0},
    {"a31", "a31", "", 1.0}, {"a32", "a32", "", 1.0}, {"a33", "a33", "", 1.0},
    {"det", "det A", "", 1.0},
    {"orth", "max |A A^T - E|", "", 1.0},
};
enum { M_N, M_EQ, M_A11, M_DET = M_A11 + 9, M_ORTH, M_NC };

static const tl_column comp_cols[] = {
    {"n", "completion", "", 1.0},
    {"a11", "a11", "", 1.0}, {"a12", "a12", "", 1.0}, {"a13", "a13", "", 1.0},
    {"a21", "a21", "", 1.0}, {"a22", "a22", "", 1.0}, {"a23", "a23", "", 1.0},
    {"a31", "a31", "", 1.0}, {"a32", "a32", "", 1.0}, {"a33", "a33", "", 1.0},
    {"det", "det A", "", 1.0},
    {"orth", "max |A A^T - E|", "", 1.0},
    {"resid", "max miss of the given entries", "", 1.0},
    {"cond", "sign condition holds", "", 1.0},
};
enum { K_N, K_A11, K_DET = K_A11 + 9, K_ORTH, K_RESID, K_COND, K_NC };

enum { S_MATRICES, S_COMPLETIONS, NS };
static const tl_series_def series_defs[NS] = {
    [S_MATRICES] = {"matrices", "transition matrices of sections 1.1-1.2 and tasks 1.2-1.3",
                    mat_cols, M_NC},
    [S_COMPLETIONS] = {"completions", "task 1.1: right-handed completions", comp_cols, K_NC},
};

/* The summary: the matrices' checks, tasks 1.2 and 1.3 with their
 * matrices entry by entry, task 1.1's counts and its first two
 * completions with the sign condition (all of them are the series). */
enum {
    O_ORTH, O_DET_MIN, O_DET_MAX, O_V, O_ALPHA, O_BETA,
    O_T12, O_ALPHA_N = O_T12 + 9, O_GAMMA_A, O_GDEF,
    O_T13, O_C11_STATUS = O_T13 + 9, O_C11_COUNT, O_C11_COUNT_COND,
    O_C1, O_C2 = O_C1 + 9, NO = O_C2 + 9
};

#define OUT_NUM(nm, lab) {nm, lab, "", 1.0, TL_VAL_NUMBER}
#define OUT_DEG(nm, lab) {nm, lab, "deg", TL_DEG2RAD, TL_VAL_NUMBER}
#define OUT_MATRIX(pfx, lab)                                                             \
    OUT_NUM(pfx "a11", lab "a11"), OUT_NUM(pfx "a12", lab "a12"),                        \
    OUT_NUM(pfx "a13", lab "a13"), OUT_NUM(pfx "a21", lab "a21"),                        \
    OUT_NUM(pfx "a22", lab "a22"), OUT_NUM(pfx "a23", lab "a23"),                        \
    OUT_NUM(pfx "a31", lab "a31"), OUT_NUM(pfx "a32", lab "a32"),                        \
    OUT_NUM(pfx "a33", lab "a33")

static const tl_output_def outputs[NO] = {
    [O_ORTH] = OUT_NUM("orth_max", "largest |A A^T - E| of the matrices (1.2)"),
    [O_DET_MIN] = OUT_NUM("det_min", "smallest det A"),
    [O_DET_MAX] = OUT_NUM("det_max", "largest det A"),
    [O_V] = {"V", "tasks 1.2-1.3: speed |V|", "m/s", 1.0, TL_VAL_NUMBER},
    [O_ALPHA] = OUT_DEG("alpha", "task 1.2: angle of attack α"),
    [O_BETA] = OUT_DEG("beta", "task 1.2: sideslip β"),
    [O_T12] = OUT_MATRIX("t12_", "task 1.2: velocity -> body (1.12), "),
    [O_ALPHA_N] = OUT_DEG("alpha_n", "task 1.3: total angle of attack α_n"),
    [O_GAMMA_A] = OUT_DEG("gamma_a", "task 1.3: aerodynamic roll γ_a"),
    [O_GDEF] = {"gamma_a_defined", "task 1.3: γ_a defined (V off the body axis)", "", 1.0,
                TL_VAL_BOOL},
    [O_T13] = OUT_MATRIX("t13_", "task 1.3: modified velocity -> body, "),
    [O_C11_STATUS] = {"c11_status", "task 1.1: completions", "", 1.0, TL_VAL_TEXT},
    [O_C11_COUNT] = OUT_NUM("c11_count", "task 1.1: right-handed completions"),
    [O_C11_COUNT_COND] = OUT_NUM("c11_count_cond",
                                 "task 1.1: completions with the sign condition (listed below)"),
    [O_C1] = OUT_MATRIX("c1_", "task 1.1: first completion, "),
    [O_C2] = OUT_MATRIX("c2_", "task 1.1: second completion, "),
};

/* ---- task 1.1: completion of a partly given rotation matrix ---------- */

#define C11_MAX 16      /* distinct completions kept (generically <= 8) */
#define C11_STARTS 729  /* deterministic starts spread over SO(3) */
#define C11_ITER 60

typedef struct c11_input {
    int n;          /* number of given entries */
    int row[9], col[9];
    double val[9];
} c11_input;

typedef enum c11_kind { C11_NONE, C11_FINITE, C11_CONTINUUM } c11_kind;

typedef struct c11_output {
    c11_kind kind;
    int count;
    double A[C11_MAX][3][3];
} c11_output;

/* Whether entry k (0..8, row-major) is given: its switch. */
static int entry_given(const double *si, int k)
{
    return si[P_G11 + k] != 0.0;
}

static void c11_from_params(const double *si, c11_input *in)
{
    in->n = 0;
    for (int k = 0; k < 9; k++)
        if (entry_given(si, k)) {
            in->row[in->n] = k / 3;
            in->col[in->n] = k % 3;
            in->val[in->n] = si[P_A11 + k];
            in->n++;
        }
}

/* Rodrigues: R = exp([w]x), the rotation by |w| about w (section 1.1). */
static void so3_exp(const double w[3], double R[3][3])
{
    double th = tl_vnorm(w), a, b;
    if (th < 1e-8) {
        a = 1.0 - th * th / 6.0;
        b = 0.5 - th * th / 24.0;
    } else {
        a = sin(th) / th;
        b = (1.0 - cos(th)) / (th * th);
    }
    double K[3][3] = {{0, -w[2], w[1]}, {w[2], 0, -w[0]}, {-w[1], w[0], 0}}, K2[3][3];
    tl_mxm(K, K, K2);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[i][j] = (i == j) + a * K[i][j] + b * K2[i][j];
}

/* Unit quaternion (Shoemake) from three numbers in [0, 1) to a matrix. */
static void start_matrix(double u1, double u2, double u3, double R[3][3])
{
    double s1 = sqrt(1 - u1), s2 = sqrt(u1);
    double x = s1 * sin(TL_TWO_PI * u2), y = s1 * cos(TL_TWO_PI * u2);
    double z = s2 * sin(TL_TWO_PI * u3), w = s2 * cos(TL_TWO_PI * u3);
    R[0][0] = 1 - 2 * (y * y + z * z); R[0][1] = 2 * (x * y - z * w); R[0][2] = 2 * (x * z + y * w);
    R[1][0] = 2 * (x * y + z * w); R[1][1] = 1 - 2 * (x * x + z * z); R[1][2] = 2 * (y * z - x * w);
    R[2][0] = 2 * (x * z - y * w); R[2][1] = 2 * (y * z + x * w); R[2][2] = 1 - 2 * (x * x + y * y);
}

/* Residuals r_k = A[row][col] - val and the Jacobian with respect to a
 * rotation exp([w]x) A: d A / d w_l = [e_l]x A. Returns max |r_k|. */
static double c11_linearise(const c11_input *in, double A[3][3], double r[9], double J[9][3])
{
    double rmax = 0;
    for (int k = 0; k < in->n; k++) {
        int i = in->row[k], j = in->col[k];
        r[k] = A[i][j] - in->val[k];
        if (fabs(r[k]) > rmax)
            rmax = fabs(r[k]);
        /* ([e_l]x A)_ij = sum_m eps(i, l, m)... written out per axis */
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int l = 0; l < 3; l++)
            J[k][l] = (l == i2 ? -A[i1][j] : 0.0) + (l == i1 ? A[i2][j] : 0.0);
    }
    return rmax;
}

/* Solves the 3x3 symmetric system M x = b by Cramer's rule; 0 if singular. */
static int solve3(double M[3][3], const double b[3], double x[3])
{
    double d = tl_mdet(M);
    if (!(fabs(d) > 1e-300))
        return 0;
    for (int c = 0; c < 3; c++) {
        double T[3][3];
        tl_mcopy(M, T);
        for (int r = 0; r < 3; r++)
            T[r][c] = b[r];
        x[c] = tl_mdet(T) / d;
    }
    return 1;
}

/* det(J^T J) of the given-entry Jacobian: near 0 where the solutions are
 * not isolated (a one-parameter family passes through A). */
static double c11_gram_det(const c11_input *in, double A[3][3])
{
    double r[9], J[9][3], M[3][3] = {{0}};
    c11_linearise(in, A, r, J);
    for (int k = 0; k < in->n; k++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                M[a][b] += J[k][a] * J[k][b];
    return tl_mdet(M);
}

/* Levenberg-Marquardt on SO(3) from A; 1 if it ends on an exact match. */
static int c11_polish(const c11_input *in, double A[3][3])
{
    double mu = 1e-3;
    double r[9], J[9][3];
    double rmax = c11_linearise(in, A, r, J);
    for (int it = 0; it < C11_ITER && rmax > 1e-14; it++) {
        double M[3][3] = {{0}}, g[3] = {0}, d[3];
        for (int k = 0; k < in->n; k++)
            for (int a = 0; a < 3; a++) {
                g[a] -= J[k][a] * r[k];
                for (int b = 0; b < 3; b++)
                    M[a][b] += J[k][a] * J[k][b];
            }
        for (int a = 0; a < 3; a++)
            M[a][a] += mu;
        if (!solve3(M, g, d))
            return 0;
        double R[3][3], B[3][3], rn[9], Jn[9][3];
        so3_exp(d, R);
        tl_mxm(R, A, B);
        double rnew = c11_linearise(in, B, rn, Jn);
        if (rnew < rmax) {
            tl_mcopy(B, A);
            rmax = c11_linearise(in, A, r, J);
            mu = fmax(mu * 0.1, 1e-12);
        } else {
            mu *= 10.0;
            if (mu > 1e6)
                break;
        }
    }
    return rmax <= 1e-11;
}

static double mat_dist(double A[3][3], double B[3][3])
{
    double d = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            d = fmax(d, fabs(A[i][j] - B[i][j]));
    return d;
}

/* Radical inverse in base b (van der Corput), for the Halton starts. */
static double halton(int i, int b)
{
    double f = 1.0, x = 0.0;
    for (; i > 0; i /= b) {
        f /= b;
        x += f * (i % b);
    }
    return x;
}

/* All rotation matrices with the given entries (1.2), found by polishing
 * from C11_STARTS points spread over SO(3) and keeping the distinct ones.
 * Generically three given entries leave at most 8 isolated solutions; where
 * the solutions are not isolated (e.g. one whole row given) the kind is
 * C11_CONTINUUM and the count is that of the representatives found. */
static void c11_solve(const c11_input *in, c11_output *out)
{
    out->kind = C11_NONE;
    out->count = 0;
    int continuum = 0;
    for (int s = 1; s <= C11_STARTS && out->count < C11_MAX; s++) {
        double A[3][3];
        start_matrix(halton(s, 2), halton(s, 3), halton(s, 5), A);
        if (!c11_polish(in, A) || !tl_mis_rotation(A, 1e-10))
            continue;
        int dup = 0;
        for (int k = 0; k < out->count && !dup; k++)
            dup = mat_dist(A, out->A[k]) < 1e-7;
        if (dup)
            continue;
        if (c11_gram_det(in, A) < 1e-10) {
            continuum = 1;
            break;
        }
        tl_mcopy(A, out->A[out->count++]);
    }
    if (continuum) {
        out->kind = C11_CONTINUUM;
        out->count = 0;
    } else if (out->count > 0) {
        out->kind = C11_FINITE;
    }
}

/* ---- tasks 1.2 and 1.3 ------------------------------------------------ */

/* Task 1.2: from V_body = V (cos a cos b, -sin a cos b, sin b), the first
 * column of (1.12): b = asin(v_z/V), a = atan2(-v_y, v_x). */
static void alpha_beta(const double v[3], double *V, double *alpha, double *beta)
{
    *V = tl_vnorm(v);
    *beta = asin(fmax(-1.0, fmin(1.0, v[2] / *V)));
    *alpha = (v[0] == 0 && v[1] == 0) ? 0.0 : atan2(-v[1], v[0]);
}

/* Task 1.3: the modified velocity frame (L353-L362): x_n along V, y_n in
 * the plane of the total angle of attack (through V and the body axis x),
 * on the side of the normal force of (1.29), R = qS[-C_t; C_n cos g_a;
 * -C_n sin g_a]. Then V_body = V (cos a_n, -sin a_n cos g_a, sin a_n sin g_a)
 * and the matrix modified velocity -> body is A = Rx(g_a) Rz(a_n) with the
 * elementary matrices of (1.1) (for g_a = 0 it is (1.12) with b = 0).
 * Returns 0 when gamma_a is undefined (V along the body axis). */
static int total_alpha(const double v[3], double *alpha_n, double *gamma_a, double A[3][3])
{
    double w = hypot(v[1], v[2]), Rx[3][3], Rz[3][3];
    *alpha_n = atan2(w, v[0]);
    int defined = w > 1e-12 * tl_vnorm(v);
    *gamma_a = defined ? atan2(v[2], -v[1]) : 0.0;
    tl_rx(*gamma_a, Rx);
    tl_rz(*alpha_n, Rz);
    tl_mxm(Rx, Rz, A);
    return defined;
}

/* ---- the problem ------------------------------------------------------- */

static tl_status check(const double *si, tl_error *err)
{
    int given = 0;
    for (int k = 0; k < 9; k++)
        given += entry_given(si, k);
    if (given < 3)
        return tl_error_set(err, TL_EINVAL,
                            "a11_given..a33_given: %d entries are given: task 1.1 needs at "
                            "least 3 of the 9 (fewer leave a continuum of matrices)",
                            given);
    double v[3] = {si[P_VX], si[P_VY], si[P_VZ]};
    if (!(tl_vnorm(v) > 0))
        return tl_error_set(err, TL_EINVAL,
                            "vx = vy = vz = 0: the velocity of tasks 1.2-1.3 must not be zero");
    return TL_OK;
}

static tl_status add_matrix(tl_series *s, int n, double eq, double A[3][3])
{
    double row[M_NC];
    row[M_N] = n;
    row[M_EQ] = eq;
    for (int k = 0; k < 9; k++)
        row[M_A11 + k] = A[k / 3][k % 3];
    row[M_DET] = tl_mdet(A);
    row[M_ORTH] = tl_morth_err(A);
    return tl_series_append(s, row);
}

/* Sets the nine outputs from first (a11, a12, ..., a33) to A. */
static void set_entries(tl_result *res, size_t first, double A[3][3])
{
    for (size_t k = 0; k < 9; k++)
        tl_result_set(res, first + k, A[k / 3][k % 3]);
}

/* Builds the matrices of section 1.2 from the angles; returns the largest
 * orthonormality error and the extreme determinants. */
static tl_status section_matrices(const double *si, tl_series *s, double *orth, double *dmin,
                                  double *dmax)
{
    double A[6][3][3];
    static const double eq[6] = {1.3, 1.4, 1.5, 1.6, 1.8, 1.12};
    double theta = tl_sidereal_angle(si[P_S]);
    tl_rel2abs(theta, A[0]);                                   /* (1.3) */
    tl_topo2geo(si[P_LAT], si[P_LON], A[1]);                   /* (1.4) */
    tl_launch2geo(si[P_LAT], si[P_LON], si[P_AZ], A[2]);       /* (1.5) */
    tl_ilaunch2abs(si[P_LAT], si[P_LON], si[P_AZ], theta, A[3]); /* (1.6) */
    tl_ilaunch2body(si[P_YAW], si[P_PITCH], si[P_ROLL], A[4]); /* (1.8) */
    tl_vel2body(si[P_ALPHA], si[P_BETA], A[5]);                /* (1.12) */
    *orth = 0;
    *dmin = HUGE_VAL;
    *dmax = -HUGE_VAL;
    for (int k = 0; k < 6; k++) {
        if (add_matrix(s, k + 1, eq[k], A[k]) != TL_OK)
            return TL_ENOMEM;
        *orth = fmax(*orth, tl_morth_err(A[k]));
        *dmin = fmin(*dmin, tl_mdet(A[k]));
        *dmax = fmax(*dmax, tl_mdet(A[k]));
    }
    return TL_OK;
}

static const char *c11_text(const c11_output *o)
{
    switch (o->kind) {
    case C11_FINITE: return TL_N_("isolated solutions: all listed");
    case C11_CONTINUUM: return TL_N_("the given entries do not fix the matrix (a continuum)");
    default: return TL_N_("no rotation matrix has these entries");
    }
}

static tl_status task11(const double *si, tl_result *res, tl_series *s)
{
    c11_input in;
    c11_output out;
    c11_from_params(si, &in);
    c11_solve(&in, &out);
    int pos = (int)si[P_POS], ncond = 0;
    int pi = pos / 10 - 1, pj = pos % 10 - 1;
    double first[2][3][3];
    for (int k = 0; k < out.count; k++) {
        double row[K_NC], r[9], J[9][3];
        row[K_N] = k + 1;
        for (int e = 0; e < 9; e++)
            row[K_A11 + e] = out.A[k][e / 3][e % 3];
        row[K_DET] = tl_mdet(out.A[k]);
        row[K_ORTH] = tl_morth_err(out.A[k]);
        row[K_RESID] = c11_linearise(&in, out.A[k], r, J);
        row[K_COND] = pos == 0 || out.A[k][pi][pj] > 1e-12;
        if (row[K_COND] != 0 && ncond < 2)
            tl_mcopy(out.A[k], first[ncond]);
        ncond += row[K_COND] != 0;
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    tl_result_set_text(res, O_C11_STATUS, c11_text(&out));
    tl_result_set(res, O_C11_COUNT, out.count);
    tl_result_set(res, O_C11_COUNT_COND, ncond);
    if (ncond > 0)
        set_entries(res, O_C1, first[0]);
    if (ncond > 1)
        set_entries(res, O_C2, first[1]);
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    tl_series *m = tl_result_new_series(res, &series_defs[S_MATRICES]);
    tl_series *c = m ? tl_result_new_series(res, &series_defs[S_COMPLETIONS]) : NULL;
    if (!c)
        return res->status;
    res->method = "closed forms; task 1.1 by Levenberg-Marquardt on SO(3) from 729 starts";
    double orth, dmin, dmax;
    if (section_matrices(si, m, &orth, &dmin, &dmax) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");

    double v[3] = {si[P_VX], si[P_VY], si[P_VZ]}, V, alpha, beta, A12[3][3], A13[3][3];
    double alpha_n, gamma_a;
    alpha_beta(v, &V, &alpha, &beta);
    tl_vel2body(alpha, beta, A12); /* (1.12) */
    int gdef = total_alpha(v, &alpha_n, &gamma_a, A13);
    if (add_matrix(m, 7, 1.12, A12) != TL_OK || add_matrix(m, 8, 1.13, A13) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    orth = fmax(orth, fmax(tl_morth_err(A12), tl_morth_err(A13)));
    dmin = fmin(dmin, fmin(tl_mdet(A12), tl_mdet(A13)));
    dmax = fmax(dmax, fmax(tl_mdet(A12), tl_mdet(A13)));

    tl_result_set(res, O_ORTH, orth);
    tl_result_set(res, O_DET_MIN, dmin);
    tl_result_set(res, O_DET_MAX, dmax);
    tl_result_set(res, O_V, V);
    tl_result_set(res, O_ALPHA, alpha);
    tl_result_set(res, O_BETA, beta);
    set_entries(res, O_T12, A12);
    tl_result_set(res, O_ALPHA_N, alpha_n);
    tl_result_set(res, O_GAMMA_A, gamma_a);
    tl_result_set_bool(res, O_GDEF, gdef);
    set_entries(res, O_T13, A13);
    if (task11(si, res, c) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

/* The book's tasks (L197-L201, L368, L370). The OCR of task 1.1's matrix
 * is garbled; its reading a11 = a12 = a21 = 1/2 is explained in the
 * statement. Task 1.3 gives no numbers: it takes the velocity of task 1.2
 * (V = 100 m/s for the scale V of the book). */
#define TASK12_VELOCITY "vx=86.602540378443865 vy=-43.301270189221932 vz=25"
static const tl_preset presets[] = {
    {"1.1", "Completing a partly given transition matrix",
     "Some entries of a transition matrix A are given: the garbled print is read as "
     "a11 = a12 = a21 = 1/2. Find every value of the missing entries for which both "
     "frames are right-handed (A A^T = E, det A = +1), and which of them have a31 > 0.",
     "a11=0.5 a12=0.5 a21=0.5 a11_given=on a12_given=on a13_given=off a21_given=on "
     "a22_given=off a23_given=off a31_given=off a32_given=off a33_given=off positive=a31",
     NULL},
    {"1.2", "Angles of attack and sideslip from the body velocity",
     "The velocity of the centre of mass in body axes is V_c = [√3/2 V; -√3/4 V; V/4] with "
     "the scale V (here 100 m/s). Find the angle of attack α, the sideslip β and the matrix "
     "(1.12) from the velocity frame to the body frame.",
     TASK12_VELOCITY, NULL},
    {"1.3", "Total angle of attack and aerodynamic roll",
     "The velocity is given by its body components [v_x; v_y; v_z] (the book gives no "
     "numbers: those of task 1.2 are taken). Find the matrix from the modified velocity frame "
     "to the body frame, the total angle of attack α_n and the aerodynamic roll γ_a.",
     TASK12_VELOCITY, NULL},
};

const tl_problem tl_problem_frames = {
    .id = "frames",
    .chapter = 1,
    .section = "1.1-1.2",
    .kind = "task",
    .title = "Transition matrices, angles of attack (tasks 1.1-1.3)",
    .title_ru = "Матрицы перехода, углы атаки и скольжения (задачи 1.1-1.3)",
    .about = "Matrices (series 'matrices', n = 1..8): 1 (1.3) Earth-fixed -> absolute for "
             "the sidereal angle of S; 2 (1.4) topocentric -> geocentric; 3 (1.5) launch -> "
             "geocentric; 4 (1.6) initial launch -> absolute; 5 (1.8) initial launch -> body "
             "= A_γ A_ϑ A_ψ; 6 (1.12) velocity -> body = A_α A_β; 7 (1.12) from the α, β of "
             "task 1.2; 8 modified velocity -> body of task 1.3, Rx(γ_a) Rz(α_n) ((1.13) is "
             "lost). Each with det A and |A A^T - E| (1.2). Task 1.2: α = atan2(-v_y, v_x), "
             "β = asin(v_z/V). Task 1.3: α_n = angle between V and the body axis, γ_a = "
             "atan2(v_z, -v_y). Task 1.1: every rotation matrix (det +1, both frames "
             "right-handed) with the entries switched on in a11_given..a33_given, and which "
             "have the entry chosen in `positive` > 0 (series 'completions').",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = NULL,
    .nfigures = 0,
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
