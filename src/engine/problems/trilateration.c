/* trilateration: position from three measured ranges, section 3.3 of the
 * book (L2108-L2174), task 3.2, and the velocity from three range rates,
 * section 3.5 (L2309-L2337), task 3.10.
 *
 * Given the stations p_i = (x_pi, y_pi, z_pi) and the slant ranges D_i,
 * i = 1..3 (10^3 km), the spacecraft U = (X, Y, Z) solves the spheres
 *   (3.16) (X - x_pi)^2 + (Y - y_pi)^2 + (Z - z_pi)^2 = D_i^2.
 * With (3.17) r_i^2 = |p_i|^2 and (3.18) D^2 = |U|^2 they become (3.19)
 * D_i^2 = r_i^2 + D^2 - 2 p_i.U, whose pairwise differences (3.20) are
 * linear: (3.21) A U = C, rows of A = p1 - p2, p1 - p3, p2 - p3 and
 * [corr] C = 1/2 [D2^2 - D1^2 + r1^2 - r2^2; D3^2 - D1^2 + r1^2 - r3^2;
 * D3^2 - D2^2 + r2^2 - r3^2]. A is singular (row 3 = row 2 - row 1), so
 * rows 1 and 3 give (3.22) X = k1 Y + b1, Z = k2 Y + b2 [corr, derived:
 * k1 = (a13 a32 - a33 a12)/Δ, b1 = (a33 c1 - a13 c3)/Δ, k2 = (a12 a31 -
 * a11 a32)/Δ, b2 = (a11 c3 - a31 c1)/Δ, Δ = a33 a11 - a13 a31], and the
 * first sphere the quadratic (3.23) A Y^2 - 2 B Y + C = 0 with A = 1 +
 * k1^2 + k2^2, B = k1 (x_p1 - b1) + k2 (z_p1 - b2) + y_p1 [corr: z_p1],
 * C = (x_p1 - b1)^2 + y_p1^2 + (z_p1 - b2)^2 - D1^2 [lost; derived].
 * When all y_pi = 0 this is the special case (3.24) (reconstructed):
 * Y = ±sqrt(D1^2 - (X - x_p1)^2 - (Z - z_p1)^2) with X = b1, Z = b2.
 *
 * Δ is the y component of the normal of the stations' (base) plane, up
 * to sign: it vanishes for collinear stations (refused) but also for a
 * base plane containing the y axis direction, where Y is the same for
 * both roots and cannot be the unknown. The book's Y is kept unless |Δ|
 * is less than half the largest component of the normal; then the
 * coordinate along that component plays Y's part in the same formulas.
 *
 * The two roots are mirror images in the base plane (L2160). The book
 * takes Y > 0 when Oxz is near the local horizontal and y points up.
 * Task 3.2's frame is geocentric (its stations are at |p_i| = 6378 km,
 * on the Earth's surface), where that rule does not apply: the physical
 * root is the one on the far side of the base plane from the frame's
 * origin, the Earth's centre, i.e. above the stations' horizon (the
 * other is inside the Earth there). The choice `root` says which rule;
 * auto takes the far side when the origin is off the base plane and the
 * book's Y > 0 when it is in it (a local frame with a station at O).
 *
 * Velocity (task 3.10): differentiating (3.42) = (3.16) and dividing by
 * 2 D_i gives (3.43) l_i Vx + m_i Vy + n_i Vz = Ḋ_i (the OCR prints
 * 2Ḋ_i), with the direction cosines (3.44) l_i = (X - x_pi)/D_i, ...;
 * (3.45) A V = Ḋ, A = [l_i m_i n_i] (3.46), solved by Cramer's rule. A is
 * singular when the spacecraft is in the base plane (the lines of sight
 * are coplanar).
 */
#include <math.h>
#include <stddef.h>

#include "constants.h"
#include "problem.h"
#include "vecmat.h"

#define KKM 1e6 /* the task's unit, 10^3 km, in m */

enum {
    P_X1, P_Y1, P_Z1, P_D1,
    P_X2, P_Y2, P_Z2, P_D2,
    P_X3, P_Y3, P_Z3, P_D3,
    P_ROOT, P_VEL, P_DD1, P_DD2, P_DD3,
    NP
};

enum { ROOT_AUTO, ROOT_AWAY, ROOT_YUP };
static const tl_choice root_options[] = {
    {"auto", "auto: away from the origin, or Y > 0 if the origin is in the stations' plane",
     ROOT_AUTO},
    {"away", "the root on the far side of the stations' plane from the origin (Earth's centre)",
     ROOT_AWAY},
    {"y_up", "Y > 0: the book's rule for y pointing up (L2160)", ROOT_YUP},
};

#define COORD_WHY "a station within 10^6 km of the frame's origin"
#define RANGE_WHY "a slant range is positive"
#define RATE_WHY "faster than any spacecraft"
#define STATION(n, xd, yd, zd, dd)                                                           \
    [P_X##n] = {"x" #n, "station " #n ": x_p" #n, "x_p" #n, "10³ km", KKM, xd, -1e3, 1e3,   \
                0, NULL, COORD_WHY},                                                         \
    [P_Y##n] = {"y" #n, "station " #n ": y_p" #n, "y_p" #n, "10³ km", KKM, yd, -1e3, 1e3,   \
                0, NULL, COORD_WHY},                                                         \
    [P_Z##n] = {"z" #n, "station " #n ": z_p" #n, "z_p" #n, "10³ km", KKM, zd, -1e3, 1e3,   \
                0, NULL, COORD_WHY},                                                         \
    [P_D##n] = {"d" #n, "station " #n ": slant range D" #n, "D" #n, "10³ km", KKM, dd, 0,    \
                1e3, TL_P_MIN_OPEN, NULL, RANGE_WHY}

static const tl_param_def params[NP] = {
    STATION(1, 4.784, 2.762, 3.189, 6.123),
    STATION(2, 4.231, 3.551, 3.189, 5.846),
    STATION(3, 3.141, 3.743, 4.100, 5.830),
    [P_ROOT] = {"root", "which root of (3.23) is the spacecraft", "", "", 1.0, ROOT_AUTO, 0, 2,
                0, NULL, NULL, TL_PK_CHOICE, root_options, 3},
    [P_VEL] = {"velocity", "velocity from the range rates (3.43)-(3.46), task 3.10", "", "", 1.0,
               0, 0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
    [P_DD1] = {"dd1", "station 1: range rate Ḋ1", "Ḋ1", "km/s", 1e3, 0, -100, 100, 0, NULL,
               RATE_WHY},
    [P_DD2] = {"dd2", "station 2: range rate Ḋ2", "Ḋ2", "km/s", 1e3, 0, -100, 100, 0, NULL,
               RATE_WHY},
    [P_DD3] = {"dd3", "station 3: range rate Ḋ3", "Ḋ3", "km/s", 1e3, 0, -100, 100, 0, NULL,
               RATE_WHY},
};

enum {
    O_X, O_Y, O_Z, O_R, O_H,
    O_X2, O_Y2, O_Z2, O_R2, O_H2,
    O_CHOICE, O_OFF_PLANE, O_ORIGIN_SIDE, O_DELTA, O_AXIS, O_SPECIAL, O_RESID,
    O_VX, O_VY, O_VZ, O_V, O_DET,
    O_SK_U1, O_SK_W1, O_SK_U2, O_SK_W2, O_SK_U0, O_SK_W0, O_R_EARTH,
    NO
};
static const tl_output_def outputs[NO] = {
    [O_X] = TL_OUT("X", "spacecraft X (the chosen root)", "km", 1e3),
    [O_Y] = TL_OUT("Y", "spacecraft Y (the chosen root)", "km", 1e3),
    [O_Z] = TL_OUT("Z", "spacecraft Z (the chosen root)", "km", 1e3),
    [O_R] = TL_OUT("r", "its distance from the origin |U|", "km", 1e3),
    [O_H] = TL_OUT("h", "its altitude above the sphere R_E = 6371 km", "km", 1e3),
    [O_X2] = TL_OUT("X2", "the other root (mirror image): X", "km", 1e3),
    [O_Y2] = TL_OUT("Y2", "the other root: Y", "km", 1e3),
    [O_Z2] = TL_OUT("Z2", "the other root: Z", "km", 1e3),
    [O_R2] = TL_OUT("r2", "the other root: |U|", "km", 1e3),
    [O_H2] = TL_OUT("h2", "the other root: altitude above R_E", "km", 1e3),
    [O_CHOICE] = {"choice", "why this root", "", 1.0, TL_VAL_TEXT},
    [O_OFF_PLANE] = TL_OUT("off_plane", "distance of the roots from the stations' plane", "km", 1e3),
    [O_ORIGIN_SIDE] = TL_OUT("origin_plane", "distance of the origin from the stations' plane",
                          "km", 1e3),
    [O_DELTA] = TL_OUT("delta", "Δ = a33 a11 - a13 a31 of (3.22)", "10⁶ km²", 1e12),
    [O_AXIS] = {"unknown", "the unknown of the quadratic (3.23)", "", 1.0, TL_VAL_TEXT},
    [O_SPECIAL] = {"special_case", "special case (3.24): y_p1 = y_p2 = y_p3 = 0", "", 1.0,
                   TL_VAL_BOOL},
    [O_RESID] = TL_OUT("resid", "largest | |U - p_i| - D_i | (check of (3.16))", "m", 1.0),
    [O_VX] = TL_OUT("Vx", "velocity Vx (3.45)", "km/s", 1e3),
    [O_VY] = TL_OUT("Vy", "velocity Vy (3.45)", "km/s", 1e3),
    [O_VZ] = TL_OUT("Vz", "velocity Vz (3.45)", "km/s", 1e3),
    [O_V] = TL_OUT("V", "speed |V|", "km/s", 1e3),
    [O_DET] = TL_OUT("det", "det A of (3.46) (the lines of sight not coplanar: ≠ 0)", "", 1.0),
    [O_SK_U1] = TL_OUT("sk_u1", "sketch: chosen root, along the plane", "km", 1e3),
    [O_SK_W1] = TL_OUT("sk_w1", "sketch: chosen root, off the plane", "km", 1e3),
    [O_SK_U2] = TL_OUT("sk_u2", "sketch: other root, along the plane", "km", 1e3),
    [O_SK_W2] = TL_OUT("sk_w2", "sketch: other root, off the plane", "km", 1e3),
    [O_SK_U0] = TL_OUT("sk_u0", "sketch: origin, along the plane", "km", 1e3),
    [O_SK_W0] = TL_OUT("sk_w0", "sketch: origin, off the plane", "km", 1e3),
    [O_R_EARTH] = TL_OUT("R", "radius of the Earth R_E", "km", 1e3),
};

static const tl_column station_cols[] = {
    {"i", "station i", "", 1.0},
    {"x", "x_pi", "10³ km", KKM},
    {"y", "y_pi", "10³ km", KKM},
    {"z", "z_pi", "10³ km", KKM},
    {"D", "measured range D_i", "10³ km", KKM},
    {"D_root1", "distance to the chosen root", "10³ km", KKM},
    {"D_root2", "distance to the other root", "10³ km", KKM},
    {"l", "direction cosine l_i (3.44)", "", 1.0},
    {"m", "direction cosine m_i (3.44)", "", 1.0},
    {"n", "direction cosine n_i (3.44)", "", 1.0},
    {"Ddot", "range rate Ḋ_i", "km/s", 1e3},
};
enum { C_I, C_X, C_Y, C_Z, C_D, C_D1, C_D2, C_L, C_M, C_N, C_DD, NC };

static const tl_column sketch_cols[] = {
    {"u", "along the stations' plane", "km", 1e3},
    {"w", "off the plane (+: away from the origin)", "km", 1e3},
};

enum { S_STATIONS, S_SK_STATIONS, S_SK_SIGHT, S_SK_EARTH, NS };
static const tl_series_def series_defs[NS] = {
    [S_STATIONS] = {"stations", "the stations, ranges and lines of sight", station_cols, NC},
    [S_SK_STATIONS] = {"sketch_stations", "sketch: the stations, projected", sketch_cols, 2},
    [S_SK_SIGHT] = {"sketch_sight", "sketch: the lines of sight to both roots", sketch_cols, 2},
    [S_SK_EARTH] = {"sketch_earth", "sketch: the Earth's great circle in the section",
                    sketch_cols, 2},
};

/* ---- the book's solution (3.16)-(3.24) ------------------------------ */

typedef struct trilat {
    double p[3][3], D[3];
    double normal[3];  /* (p1 - p2) x (p2 - p3) */
    double delta;      /* Δ of (3.22) for the unknown used */
    int axis;          /* the coordinate playing Y's part: 1 is the book's Y */
    int special;       /* (3.24) */
    double root[2][3]; /* root[0]: + sign of the square root */
    double disc;       /* B^2 - A C of (3.23) */
} trilat;

static void stations_of(const double *si, trilat *t)
{
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < 3; k++)
            t->p[i][k] = si[P_X1 + 4 * i + k];
        t->D[i] = si[P_D1 + 4 * i];
    }
}

/* The coordinate that plays the book's Y in (3.22)-(3.23): Y unless the
 * base plane nearly contains the y direction (|Δ| small, see above). */
static int unknown_axis(const double n[3])
{
    double big = fmax(fabs(n[0]), fmax(fabs(n[1]), fabs(n[2])));
    if (fabs(n[1]) >= 0.5 * big)
        return 1;
    return fabs(n[0]) >= fabs(n[2]) ? 0 : 2;
}

/* (3.21)-(3.24) with the coordinates relabelled so that axis b is the
 * book's Y (a and c its X and Z, in cyclic order). Fills t->root, disc,
 * delta; the roots need disc >= 0. */
static void solve_book(trilat *t)
{
    int b = t->axis, a = (b + 2) % 3, c = (b + 1) % 3;
    if (b == 1)
        a = 0, c = 2; /* the book's own labels */
    const double(*p)[3] = (const double(*)[3])t->p;
    double r2[3], A[3][3], C[3];
    for (int i = 0; i < 3; i++)
        r2[i] = tl_vdot(p[i], p[i]); /* (3.17) */
    static const int from[3] = {0, 0, 1}, to[3] = {1, 2, 2};
    for (int row = 0; row < 3; row++) { /* (3.21) [corr] */
        int i = from[row], j = to[row];
        A[row][0] = p[i][a] - p[j][a];
        A[row][1] = p[i][b] - p[j][b];
        A[row][2] = p[i][c] - p[j][c];
        C[row] = 0.5 * (t->D[j] * t->D[j] - t->D[i] * t->D[i] + r2[i] - r2[j]);
    }
    double d = A[2][2] * A[0][0] - A[0][2] * A[2][0]; /* Δ of (3.22) */
    double k1 = (A[0][2] * A[2][1] - A[2][2] * A[0][1]) / d;
    double b1 = (A[2][2] * C[0] - A[0][2] * C[2]) / d;
    double k2 = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) / d;
    double b2 = (A[0][0] * C[2] - A[2][0] * C[0]) / d;
    double xa = p[0][a] - b1, xc = p[0][c] - b2;
    double qa = 1.0 + k1 * k1 + k2 * k2;                              /* (3.23) A */
    double qb = k1 * xa + k2 * xc + p[0][b];                          /* B [corr] */
    double qc = xa * xa + p[0][b] * p[0][b] + xc * xc - t->D[0] * t->D[0]; /* C [derived] */
    t->delta = d;
    t->special = p[0][1] == 0.0 && p[1][1] == 0.0 && p[2][1] == 0.0 && b == 1;
    t->disc = qb * qb - qa * qc;
    double s = sqrt(fmax(t->disc, 0.0));
    for (int k = 0; k < 2; k++) {
        double yb = t->special ? (k ? -s : s) /* (3.24): k1 = k2 = 0, B = 0 */
                               : (qb + (k ? -s : s)) / qa;
        t->root[k][a] = k1 * yb + b1; /* (3.22) */
        t->root[k][b] = yb;
        t->root[k][c] = k2 * yb + b2;
    }
}

static double vec_sub_norm(const double a[3], const double b[3])
{
    double d[3];
    tl_vsub(a, b, d);
    return tl_vnorm(d);
}

/* The stations' geometry: coincident or collinear stations leave the
 * position undetermined (A of (3.21) has rank 1, Δ = 0 for every choice
 * of the unknown). */
static tl_status geometry_check(trilat *t, tl_error *err)
{
    static const int pi[3] = {0, 0, 1}, pj[3] = {1, 2, 2};
    double scale = 0.0;
    for (int k = 0; k < 3; k++) {
        double dij = vec_sub_norm(t->p[pi[k]], t->p[pj[k]]);
        if (dij <= 1e-9 * (tl_vnorm(t->p[pi[k]]) + 1.0))
            return tl_error_set(err, TL_EINVAL,
                                "stations %d and %d coincide (|p%d - p%d| = %g m): three "
                                "distinct stations are needed",
                                pi[k] + 1, pj[k] + 1, pi[k] + 1, pj[k] + 1, dij);
        scale = fmax(scale, dij);
    }
    double u[3], w[3];
    tl_vsub(t->p[0], t->p[1], u);
    tl_vsub(t->p[1], t->p[2], w);
    tl_vcross(u, w, t->normal);
    if (tl_vnorm(t->normal) <= 1e-9 * scale * scale)
        return tl_error_set(err, TL_EINVAL,
                            "stations 1, 2 and 3 are collinear: the matrix A of (3.21) is "
                            "singular and Δ = 0 in (3.22), so the position is undetermined "
                            "(the three spheres meet in a circle); the stations must not lie "
                            "on one straight line");
    t->axis = unknown_axis(t->normal);
    return TL_OK;
}

static tl_status solve(const double *si, trilat *t, tl_error *err)
{
    stations_of(si, t);
    tl_status st = geometry_check(t, err);
    if (st != TL_OK)
        return st;
    solve_book(t);
    /* a tangency computed with rounding may come out a hair negative */
    double tol = 1e-9 * t->D[0] * t->D[0];
    if (t->disc < -tol)
        return tl_error_set(err, TL_EINVAL,
                            "the ranges D1 = %g, D2 = %g, D3 = %g (10³ km) have no common "
                            "point: B² - AC < 0 in (3.23); they are too short (or one too "
                            "long) for the stations' spacing",
                            t->D[0] / KKM, t->D[1] / KKM, t->D[2] / KKM);
    return TL_OK;
}

static tl_status check(const double *si, tl_error *err)
{
    trilat t;
    return solve(si, &t, err);
}

/* ---- which root ------------------------------------------------------ */

/* Signed distance of point q from the base plane, + on the side the unit
 * normal nu points to. */
static double plane_side(const trilat *t, const double nu[3], const double q[3])
{
    double d[3];
    tl_vsub(q, t->p[0], d);
    return tl_vdot(d, nu);
}

/* Index of the chosen root (0 or 1) and the reason, by the rule asked. */
static int choose_root(const trilat *t, int rule, const double nu[3], const char **why)
{
    static const double origin[3] = {0, 0, 0};
    double o = plane_side(t, nu, origin);
    double s0 = plane_side(t, nu, t->root[0]);
    double scale = fmax(t->D[0], tl_vnorm(t->p[0]));
    int away_ok = fabs(o) > 1e-9 * scale;
    if (rule == ROOT_AWAY || (rule == ROOT_AUTO && away_ok)) {
        if (!away_ok) {
            *why = TL_N_("the origin is in the stations' plane, no side is away from it: "
                         "the root with Y > 0 is taken");
            return t->root[0][1] >= t->root[1][1] ? 0 : 1;
        }
        *why = TL_N_("the root on the far side of the stations' plane from the origin (the "
                     "Earth's centre in a geocentric frame): above the stations' horizon; "
                     "the other root is its mirror image on the origin's side");
        return (s0 > 0) == (o < 0) ? 0 : 1;
    }
    *why = rule == ROOT_YUP
               ? TL_N_("Y > 0: the book's rule when Oxz is the local horizontal and y points "
                       "up (L2160)")
               : TL_N_("the origin is in the stations' plane (a local frame): Y > 0, the "
                       "book's rule for y pointing up (L2160)");
    return t->root[0][1] >= t->root[1][1] ? 0 : 1;
}

/* ---- velocity (3.43)-(3.46) ------------------------------------------ */

static void direction_cosines(const trilat *t, const double U[3], double L[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            L[i][k] = (U[k] - t->p[i][k]) / t->D[i]; /* (3.44) */
}

/* Cramer's rule for (3.45) A V = Ḋ; returns det A. */
static double solve_velocity(double L[3][3], const double dd[3], double V[3])
{
    double det = tl_mdet(L);
    for (int k = 0; k < 3; k++) {
        double M[3][3];
        tl_mcopy(L, M);
        for (int i = 0; i < 3; i++)
            M[i][k] = dd[i];
        V[k] = tl_mdet(M) / det;
    }
    return det;
}

/* ---- the run ----------------------------------------------------------- */

static tl_status station_rows(const trilat *t, const double U[3], const double U2[3],
                              double L[3][3], const double dd[3], tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_STATIONS]);
    if (!s)
        return res->status;
    for (int i = 0; i < 3; i++) {
        double row[NC] = {i + 1, t->p[i][0], t->p[i][1], t->p[i][2], t->D[i],
                          vec_sub_norm(U, t->p[i]), vec_sub_norm(U2, t->p[i]),
                          L[i][0], L[i][1], L[i][2], dd[i]};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

/* The sketch: the section through the roots and the origin, normal to the
 * base plane. u runs along the plane (from the roots' foot F towards the
 * origin's projection), w off it (+ away from the origin). */
typedef struct sketch {
    double F[3], e1[3], nu[3];
} sketch;

static void sketch_point(const sketch *k, const double q[3], double uw[2])
{
    double d[3];
    tl_vsub(q, k->F, d);
    uw[0] = tl_vdot(d, k->e1);
    uw[1] = tl_vdot(d, k->nu);
}

static tl_status append_uw(tl_series *s, double u, double w, tl_result *res)
{
    double row[2] = {u, w};
    if (tl_series_append(s, row) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static tl_status sketch_series(const trilat *t, const sketch *k, double uw[3][2],
                               int geocentric, tl_result *res)
{
    tl_series *st = tl_result_new_series(res, &series_defs[S_SK_STATIONS]);
    tl_series *sight = st ? tl_result_new_series(res, &series_defs[S_SK_SIGHT]) : NULL;
    tl_series *earth = sight ? tl_result_new_series(res, &series_defs[S_SK_EARTH]) : NULL;
    if (!earth)
        return res->status;
    tl_status rc = TL_OK;
    for (int i = 0; i < 3 && rc == TL_OK; i++) {
        double q[2];
        sketch_point(k, t->p[i], q);
        rc = append_uw(st, q[0], q[1], res);
        for (int r = 0; r < 2 && rc == TL_OK; r++) { /* a segment, then a gap */
            rc = append_uw(sight, q[0], q[1], res);
            if (rc == TL_OK)
                rc = append_uw(sight, uw[r][0], uw[r][1], res);
            if (rc == TL_OK)
                rc = append_uw(sight, NAN, NAN, res);
        }
    }
    for (int j = 0; j <= 360 && rc == TL_OK && geocentric; j++) {
        double a = TL_DEG2RAD * j;
        rc = append_uw(earth, uw[2][0] + TL_R_EARTH * cos(a), uw[2][1] + TL_R_EARTH * sin(a),
                       res);
    }
    return rc;
}

static void set_root(tl_result *res, size_t o, const double U[3])
{
    tl_result_set(res, o, U[0]);
    tl_result_set(res, o + 1, U[1]);
    tl_result_set(res, o + 2, U[2]);
    tl_result_set(res, o + 3, tl_vnorm(U));
    tl_result_set(res, o + 4, tl_vnorm(U) - TL_R_EARTH);
}

/* The stations are on the Earth's surface (a geocentric frame) when every
 * |p_i| is within 10% of R_З: then the sketch draws the Earth. */
static int is_geocentric(const trilat *t)
{
    for (int i = 0; i < 3; i++)
        if (fabs(tl_vnorm(t->p[i]) / TL_R_EARTH - 1.0) > 0.1)
            return 0;
    return 1;
}

static tl_status velocity(const double *si, const trilat *t, const double U[3],
                          double L[3][3], double dd[3], tl_result *res)
{
    for (int i = 0; i < 3; i++)
        dd[i] = si[P_DD1 + i];
    direction_cosines(t, U, L);
    if (!si[P_VEL])
        return TL_OK;
    double V[3];
    double det = solve_velocity(L, dd, V);
    tl_result_set(res, O_DET, det);
    if (!(fabs(det) > 1e-9))
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "det A = %g in (3.46): the spacecraft is (nearly) in the "
                              "stations' plane, the lines of sight are coplanar and the range "
                              "rates do not determine the velocity",
                              det);
    tl_result_set(res, O_VX, V[0]);
    tl_result_set(res, O_VY, V[1]);
    tl_result_set(res, O_VZ, V[2]);
    tl_result_set(res, O_V, tl_vnorm(V));
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    trilat t;
    tl_error err;
    if (solve(si, &t, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    res->method = "the book's reduction (3.21)-(3.24)";
    double nu[3];
    tl_vunit(t.normal, nu);
    const char *why;
    int c = choose_root(&t, (int)si[P_ROOT], nu, &why);
    const double *U = t.root[c], *U2 = t.root[1 - c];
    set_root(res, O_X, U);
    set_root(res, O_X2, U2);
    tl_result_set_text(res, O_CHOICE, why);
    static const double origin[3] = {0, 0, 0};
    double o = plane_side(&t, nu, origin);
    if (o > 0) /* w > 0 away from the origin */
        tl_vscale(-1.0, nu, nu), o = -o;
    tl_result_set(res, O_OFF_PLANE, fabs(plane_side(&t, nu, U)));
    tl_result_set(res, O_ORIGIN_SIDE, fabs(o));
    tl_result_set(res, O_DELTA, t.delta);
    static const char *const axis_text[3] = {
        TL_N_("X (the base plane contains the y direction: X takes Y's part)"),
        TL_N_("Y, as the book"),
        TL_N_("Z (the base plane contains the y direction: Z takes Y's part)")};
    tl_result_set_text(res, O_AXIS, axis_text[t.axis]);
    tl_result_set_bool(res, O_SPECIAL, t.special);
    double resid = 0.0;
    for (int i = 0; i < 3; i++)
        resid = fmax(resid, fabs(vec_sub_norm(U, t.p[i]) - t.D[i]));
    tl_result_set(res, O_RESID, resid);
    double L[3][3], dd[3];
    tl_status st = velocity(si, &t, U, L, dd, res);
    if (st != TL_OK)
        return st;
    sketch k;
    tl_vaxpy(U, -plane_side(&t, nu, U), nu, k.F); /* the foot of the roots */
    tl_vcopy(nu, k.nu);
    double fo[3], oo[3] = {0, 0, 0};
    tl_vaxpy(oo, -plane_side(&t, nu, oo), nu, fo); /* the origin's projection */
    tl_vsub(fo, k.F, k.e1);
    if (tl_vunit(k.e1, k.e1) < 1e-6 * t.D[0]) {
        tl_vsub(t.p[0], k.F, k.e1);
        tl_vaxpy(k.e1, -tl_vdot(k.e1, nu), nu, k.e1);
        tl_vunit(k.e1, k.e1);
    }
    double uw[3][2];
    sketch_point(&k, U, uw[0]);
    sketch_point(&k, U2, uw[1]);
    sketch_point(&k, origin, uw[2]);
    tl_result_set(res, O_SK_U1, uw[0][0]);
    tl_result_set(res, O_SK_W1, uw[0][1]);
    tl_result_set(res, O_SK_U2, uw[1][0]);
    tl_result_set(res, O_SK_W2, uw[1][1]);
    tl_result_set(res, O_SK_U0, uw[2][0]);
    tl_result_set(res, O_SK_W0, uw[2][1]);
    tl_result_set(res, O_R_EARTH, TL_R_EARTH);
    st = station_rows(&t, U, U2, L, dd, res);
    return st != TL_OK ? st : sketch_series(&t, &k, uw, is_geocentric(&t), res);
}

static const tl_figure_def figures[] = {
    {.id = "sketch",
     .title = "The two roots: a section normal to the stations' plane",
     .kind = TL_FIG_ORBIT, /* equal scales */
     .xlabel = "along the stations' plane",
     .ylabel = "off the plane (+: away from the origin)",
     .ncurves = 3,
     .curves = {{"sketch_earth", "u", "w", "the Earth, R = 6371 km", 0, TL_CURVE_DASHED, NULL,
                 NULL, NULL, NULL, NULL, NULL},
                {"sketch_sight", "u", "w", "lines of sight (projected)", 0, TL_CURVE_LINE,
                 NULL, NULL, NULL, NULL, NULL, NULL},
                {"sketch_stations", "u", "w", "stations (projected)", 0, TL_CURVE_POINTS,
                 NULL, NULL, NULL, NULL, NULL, NULL}},
     .nmarks = 3,
     .marks = {{"sk_u1", "spacecraft", "sk_w1", NULL, NULL, 0},
               {"sk_u2", "mirror root", "sk_w2", NULL, NULL, 0},
               {"sk_u0", "origin O", "sk_w0", NULL, NULL, 0}}},
};

/* Task 3.2 (L2169-L2174): its data are the defaults. Task 3.10 (L2432-
 * L2434) gives no range rates ("полагаются известными"): the preset takes
 * the geometry of 3.2 and example rates. */
#define TASK_3_2                                                                         \
    "x1=4.784 y1=2.762 z1=3.189 d1=6.123 x2=4.231 y2=3.551 z2=3.189 d2=5.846 x3=3.141 "  \
    "y3=3.743 z3=4.100 d3=5.830"
static const tl_preset presets[] = {
    {"3.2", "Spacecraft position from three slant ranges",
     "Three stations with known Cartesian coordinates in the Earth-fixed geocentric frame "
     "measure the slant ranges D_i to the spacecraft. Find its coordinates X, Y, Z by (3.16)-"
     "(3.23). Data in 10³ km (the printed unit \"B.K.M\" read so): the stations are on the "
     "Earth's surface, so the root above their horizon is the spacecraft.",
     TASK_3_2 " root=auto velocity=off", NULL},
    {"3.10", "Spacecraft velocity from three range rates",
     "Extend task 3.2 with the velocity components from the range rates Ḋ_i by (3.43)-"
     "(3.46). The book gives no rates (\"they are known\"): the preset takes Ḋ1 = 1.058, Ḋ2 = "
     "0.725, Ḋ3 = -0.663 km/s, those of a velocity of about (-4.05, 0, 4.05) km/s, near the "
     "circular speed at that radius; enter your own.",
     TASK_3_2 " root=auto velocity=on dd1=1.058 dd2=0.725 dd3=-0.663", NULL},
};

const tl_problem tl_problem_trilateration = {
    .id = "trilateration",
    .chapter = 3,
    .section = "3.3",
    .kind = "task",
    .title = "Position from three ranges, velocity from range rates (tasks 3.2, 3.10)",
    .title_ru = "Определение координат КА по измеренным дальностям (задачи 3.2, 3.10)",
    .about = "Position of the spacecraft from three stations' slant ranges: the spheres (3.16) "
             "with (3.17)-(3.19), their differences (3.20)-(3.21), X and Z through Y (3.22) and "
             "the quadratic (3.23) for Y, or the special case (3.24) when all y_pi = 0. Both "
             "roots are reported (mirror images in the stations' plane) and one is chosen: the "
             "one away from the origin (the Earth's centre of a geocentric frame) or, as the "
             "book, Y > 0 for y pointing up. Collinear stations are refused. With velocity on, "
             "the velocity from the range rates (3.43) with the direction cosines (3.44), "
             "solving (3.45)-(3.46). Coordinates and ranges in 10³ km as the book's task.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
