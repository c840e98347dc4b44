/* navigation: LAB 4 «Решение навигационной задачи для КА», section 3.6
 * of the book, 20 variants (share/variants/navigation.csv, RECONSTRUCTED:
 * its `provenance` column says what was rebuilt in each row).
 *
 * Method (the lab's methodological notes, L2571-L2607):
 *   1. the initial guess (3.69): X0 = (2/n) sum x_pi, ... (n = 4);
 *   2. Newton's method (3.67) on the gradient (3.61) of the sum of
 *      squares (3.58)-(3.59), the Jacobian (3.65)-(3.66), each step solved
 *      by Gaussian elimination, to |dx| < eps (book: 1e-3 km), k <= k_max
 *      (book: 50); optionally the weighted sum (3.68);
 *   3. geodetic latitude, longitude and height on WGS-84 by the book's
 *      relaxed iteration (3.70) with gamma (book: 0.1), and by Bowring's
 *      accurate method (geodetic.c), side by side.
 */
#include <math.h>

#include "constants.h"
#include "frames.h"
#include "geodetic.h"
#include "problem.h"
#include "vecmat.h"

#define NST 4

enum {
    P_X1, P_Y1, P_Z1, P_D1,
    P_X2, P_Y2, P_Z2, P_D2,
    P_X3, P_Y3, P_Z3, P_D3,
    P_X4, P_Y4, P_Z4, P_D4,
    P_EPS, P_KMAX, P_WEIGHTS, P_GAMMA, P_GTOL, NP
};

/* Stations and ranges: km, within 100 000 km of the centre (beyond the
 * Moon's distance nothing in the lab lives). */
#define COORD(nm, lab, sym, def, col)                                                   \
    {nm, lab, sym, "km", 1e3, def, -1e5, 1e5, TL_P_KEY, col,                            \
     "a station is an Earth-fixed point: within 100000 km of the centre"}
#define RANGE(nm, lab, sym, def, col)                                                   \
    {nm, lab, sym, "km", 1e3, def, 0, 1e5, TL_P_KEY, col,                               \
     "a slant range is positive; 0 means no measurement"}

enum { W_NONE, W_RESID };
static const tl_choice weight_opts[] = {
    {"none", "none: S = sum s_i^2 (3.59)", W_NONE},
    {"residuals", "weighted (3.68): w_i = 1/sigma_i^2 from the residuals of an unweighted pass",
     W_RESID},
};

static const tl_param_def params[NP] = {
    [P_X1] = COORD("x1", "station 1: x", "x_p1", 1747, "x1_km"),
    [P_Y1] = COORD("y1", "station 1: y", "y_p1", 1630, "y1_km"),
    [P_Z1] = COORD("z1", "station 1: z", "z_p1", 5914, "z1_km"),
    [P_D1] = RANGE("d1", "range from station 1", "D_1", 1090, "d1_km"),
    [P_X2] = COORD("x2", "station 2: x", "x_p2", 2478, "x2_km"),
    [P_Y2] = COORD("y2", "station 2: y", "y_p2", 2007, "y2_km"),
    [P_Z2] = COORD("z2", "station 2: z", "z_p2", 5524, "z2_km"),
    [P_D2] = RANGE("d2", "range from station 2", "D_2", 1139, "d2_km"),
    [P_X3] = COORD("x3", "station 3: x", "x_p3", 2124, "x3_km"),
    [P_Y3] = COORD("y3", "station 3: y", "y_p3", 1660, "y3_km"),
    [P_Z3] = COORD("z3", "station 3: z", "z_p3", 5781, "z3_km"),
    [P_D3] = RANGE("d3", "range from station 3", "D_3", 1011, "d3_km"),
    [P_X4] = COORD("x4", "station 4: x", "x_p4", 2187, "x4_km"),
    [P_Y4] = COORD("y4", "station 4: y", "y_p4", 2185.5, "y4_km"),
    [P_Z4] = COORD("z4", "station 4: z", "z_p4", 5579, "z4_km"),
    [P_D4] = RANGE("d4", "range from station 4", "D_4", 1108, "d4_km"),
    [P_EPS] = {"eps", "Newton tolerance on the correction |h|", "ε", "km", 1e3, 1e-3, 1e-9,
               100, TL_P_MIN_OPEN, NULL, "the book: 1e-3 km; below 1e-9 km rounding rules"},
    [P_KMAX] = {"kmax", "Newton iteration limit", "k_max", "", 1.0, 50, 1, 1000,
                TL_P_INTEGER, NULL, "the book: 50"},
    [P_WEIGHTS] = {"weights", "weights of the sum of squares", "w_i", "", 1.0, W_NONE, 0, 1,
                   0, NULL, NULL, TL_PK_CHOICE, weight_opts,
                   sizeof weight_opts / sizeof weight_opts[0]},
    [P_GAMMA] = {"gamma", "relaxation factor of (3.70)", "γ", "", 1.0, 0.1, 0, 1,
                 TL_P_MIN_OPEN, NULL, "the book: 0.1; 1 is the plain fixed-point iteration"},
    [P_GTOL] = {"gtol", "tolerance of (3.70) on the height step", "", "m", 1.0, 1e-4, 1e-9, 1e3,
                0, NULL, "the book gives none; the latitude step is held to gtol / a"},
};

static const tl_column iter_cols[] = {
    {"k", "iteration k", "", 1.0},
    {"X", "X^(k)", "km", 1e3},
    {"Y", "Y^(k)", "km", 1e3},
    {"Z", "Z^(k)", "km", 1e3},
    {"H", "altitude |r| - R", "km", 1e3},
    {"step", "correction |h| to the next iterate", "km", 1e3},
    {"lgstep", "lg |h| (|h| in km)", "", 1.0},
    {"S", "sum of squares S (3.59)", "km^4", 1e12},
};
enum { I_K, I_X, I_Y, I_Z, I_H, I_STEP, I_LG, I_S, NIC };

static const tl_column station_cols[] = {
    {"i", "station i", "", 1.0},
    {"x", "x_pi", "km", 1e3},
    {"y", "y_pi", "km", 1e3},
    {"z", "z_pi", "km", 1e3},
    {"lat", "latitude φ (geocentric)", "deg", TL_DEG2RAD},
    {"lon", "longitude λ", "deg", TL_DEG2RAD},
    {"D", "measured range D_i", "km", 1e3},
    {"Dhat", "range to the solution D̂_i", "km", 1e3},
    {"dD", "residual D̂_i - D_i", "km", 1e3},
    {"w", "weight w_i (mean 1)", "", 1.0},
};
enum { T_I, T_X, T_Y, T_Z, T_LAT, T_LON, T_D, T_DHAT, T_DD, T_W, NTC };

static const tl_column point_cols[] = {
    {"lat", "latitude φ", "deg", TL_DEG2RAD},
    {"lon", "longitude λ", "deg", TL_DEG2RAD},
};

enum { S_ITER, S_STATIONS, S_POINT, NS };
static const tl_series_def series_defs[NS] = {
    [S_ITER] = {"iterations", "Newton iterations (3.67)", iter_cols, NIC},
    [S_STATIONS] = {"stations", "stations, ranges and residuals", station_cols, NTC},
    [S_POINT] = {"subpoint", "sub-spacecraft point (geodetic)", point_cols, 2},
};

enum {
    O_X, O_Y, O_Z, O_R, O_HR, O_ITER, O_CONV, O_OUTSIDE, O_RMS, O_DMAX,
    O_LAT, O_LON, O_H, O_LAT_B, O_H_B, O_ITER_B, O_DLAT_M, O_DH, NO
};
static const tl_output_def outputs[NO] = {
    [O_X] = TL_OUT("X", "X", "km", 1e3),
    [O_Y] = TL_OUT("Y", "Y", "km", 1e3),
    [O_Z] = TL_OUT("Z", "Z", "km", 1e3),
    [O_R] = TL_OUT("r", "radius |r|", "km", 1e3),
    [O_HR] = TL_OUT("h_R", "altitude over the sphere |r| - R", "km", 1e3),
    [O_ITER] = TL_OUT("iterations", "Newton iterations", "", 1.0),
    [O_CONV] = {"converged", "Newton converged (|h| < ε)", "", 1.0, TL_VAL_BOOL},
    [O_OUTSIDE] = {"outside", "the solution is outside the Earth (|r| > R)", "", 1.0,
                   TL_VAL_BOOL},
    [O_RMS] = TL_OUT("rms_dD", "RMS of the residuals D̂_i - D_i", "km", 1e3),
    [O_DMAX] = TL_OUT("max_dD", "largest |D̂_i - D_i|", "km", 1e3),
    [O_LAT] = TL_OUT("lat", "geodetic latitude φ (accurate: Bowring)", "deg", TL_DEG2RAD),
    [O_LON] = TL_OUT("lon", "longitude λ", "deg", TL_DEG2RAD),
    [O_H] = TL_OUT("H", "geodetic height H (accurate: Bowring)", "km", 1e3),
    [O_LAT_B] = TL_OUT("lat_book", "geodetic latitude φ (book: (3.70))", "deg", TL_DEG2RAD),
    [O_H_B] = TL_OUT("H_book", "geodetic height H (book: (3.70))", "km", 1e3),
    [O_ITER_B] = TL_OUT("iterations_book", "iterations of (3.70)", "", 1.0),
    [O_DLAT_M] = TL_OUT("dlat_book", "latitude: book - accurate, as a meridian arc",
                     "m", 1.0),
    [O_DH] = TL_OUT("dH_book", "height difference book - accurate", "m", 1.0),
};

/* The stations and ranges of the run, SI. */
typedef struct nav_data {
    double p[NST][3];
    double d[NST];
    double w[NST];
} nav_data;

static void data_from_params(const double *si, nav_data *nd)
{
    for (int i = 0; i < NST; i++) {
        for (int c = 0; c < 3; c++)
            nd->p[i][c] = si[P_X1 + 4 * i + c];
        nd->d[i] = si[P_D1 + 4 * i];
        nd->w[i] = 1.0;
    }
}

/* Twice the area of the largest triangle of stations, over the squared
 * largest distance: 0 when all stations are on one line. */
static double spread_of(const nav_data *nd, double *dmax)
{
    double best = 0.0, dm = 0.0;
    for (int i = 0; i < NST; i++)
        for (int j = i + 1; j < NST; j++) {
            double u[3];
            tl_vsub(nd->p[j], nd->p[i], u);
            if (tl_vnorm(u) > dm)
                dm = tl_vnorm(u);
            for (int k = j + 1; k < NST; k++) {
                double v[3], c[3];
                tl_vsub(nd->p[k], nd->p[i], v);
                tl_vcross(u, v, c);
                if (tl_vnorm(c) > best)
                    best = tl_vnorm(c);
            }
        }
    *dmax = dm;
    return dm > 0.0 ? best / (dm * dm) : 0.0;
}

/* Refuses what the least squares (3.57)-(3.67) cannot solve: fewer than
 * four ranges (n > 3 is the premise of (3.57)); stations on one line
 * (the ranges then fix a circle around it, not a point). */
static tl_status check(const double *si, tl_error *err)
{
    nav_data nd;
    data_from_params(si, &nd);
    int n = 0, missing = 0;
    for (int i = 0; i < NST; i++) {
        if (nd.d[i] > 0.0)
            n++;
        else if (!missing)
            missing = i + 1;
    }
    if (n < NST)
        return tl_error_set(err, TL_EINVAL,
                            "d%d = 0: only %d of 4 stations measured a range; the least "
                            "squares (3.57) needs 4 stations (n > 3), each with d > 0",
                            missing, n);
    double dmax, spread = spread_of(&nd, &dmax);
    if (dmax < 1.0)
        return tl_error_set(err, TL_EINVAL,
                            "the 4 stations are at one point: 4 distinct, non-collinear "
                            "stations are needed");
    if (spread < 1e-6)
        return tl_error_set(err, TL_EINVAL,
                            "the stations are collinear (largest triangle / longest side^2 = "
                            "%.2g, needs > 1e-6): the ranges fix a circle, not a point",
                            spread);
    return TL_OK;
}

/* (3.58) s_i = (X - x_pi)^2 + (Y - y_pi)^2 + (Z - z_pi)^2 - D_i^2. */
static double s_of(const nav_data *nd, int i, const double x[3])
{
    double u[3];
    tl_vsub(x, nd->p[i], u);
    return tl_vdot(u, u) - nd->d[i] * nd->d[i];
}

/* (3.59)/(3.68) S = sum w_i s_i^2. */
static double sum_sq(const nav_data *nd, const double x[3])
{
    double S = 0.0;
    for (int i = 0; i < NST; i++) {
        double s = s_of(nd, i, x);
        S += nd->w[i] * s * s;
    }
    return S;
}

/* (3.61) f = sum w_i s_i (x - p_i) and (3.65)-(3.66) F = 2 A W A^T +
 * (sum w_i s_i) E (the weights of (3.68); all 1 for (3.59)). */
static void gradient_jacobian(const nav_data *nd, const double x[3], double f[3],
                              double F[3][3])
{
    double ss = 0.0;
    for (int c = 0; c < 3; c++) {
        f[c] = 0.0;
        for (int k = 0; k < 3; k++)
            F[c][k] = 0.0;
    }
    for (int i = 0; i < NST; i++) {
        double u[3], s = s_of(nd, i, x), w = nd->w[i];
        tl_vsub(x, nd->p[i], u);
        ss += w * s;
        for (int c = 0; c < 3; c++) {
            f[c] += w * s * u[c];
            for (int k = 0; k < 3; k++)
                F[c][k] += 2.0 * w * u[c] * u[k];
        }
    }
    for (int c = 0; c < 3; c++)
        F[c][c] += ss;
}

/* Gaussian elimination with partial pivoting for F h = b (the lab's
 * step 1); 0 when F is singular. */
static int gauss3(double F[3][3], const double b[3], double h[3])
{
    double a[3][4];
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            a[r][c] = F[r][c];
        a[r][3] = b[r];
    }
    for (int c = 0; c < 3; c++) {
        int piv = c;
        for (int r = c + 1; r < 3; r++)
            if (fabs(a[r][c]) > fabs(a[piv][c]))
                piv = r;
        if (!(fabs(a[piv][c]) > 0.0) || !isfinite(a[piv][c]))
            return 0;
        for (int k = 0; k < 4; k++) {
            double t = a[c][k];
            a[c][k] = a[piv][k];
            a[piv][k] = t;
        }
        for (int r = c + 1; r < 3; r++) {
            double m = a[r][c] / a[c][c];
            for (int k = c; k < 4; k++)
                a[r][k] -= m * a[c][k];
        }
    }
    for (int r = 2; r >= 0; r--) {
        double t = a[r][3];
        for (int k = r + 1; k < 3; k++)
            t -= a[r][k] * h[k];
        h[r] = t / a[r][r];
    }
    return 1;
}

/* (3.69) X0 = (2/n) sum x_pi, ...: twice the centroid, outside the Earth. */
static void initial_guess(const nav_data *nd, double x[3])
{
    for (int c = 0; c < 3; c++) {
        x[c] = 0.0;
        for (int i = 0; i < NST; i++)
            x[c] += nd->p[i][c];
        x[c] *= 2.0 / NST;
    }
}

typedef struct newton_out {
    double x[3];
    int iterations;
    int converged;
} newton_out;

static tl_status append_iter(tl_series *s, int k, const double x[3], double step, double S)
{
    double row[NIC];
    row[I_K] = k;
    row[I_X] = x[0];
    row[I_Y] = x[1];
    row[I_Z] = x[2];
    row[I_H] = tl_vnorm(x) - TL_R_EARTH;
    row[I_STEP] = step;
    row[I_LG] = step > 0.0 ? log10(step / 1e3) : NAN;
    row[I_S] = S;
    return tl_series_append(s, row);
}

/* (3.67) x^(k+1) = x^(k) + h, F(x^(k)) h = -f(x^(k)), from (3.69), to
 * |h| < eps or k_max steps. Each row of s (may be NULL) holds an iterate
 * and the correction that leaves it (the last row: none, NaN). */
static tl_status newton(const nav_data *nd, double eps, int kmax, tl_series *s,
                        newton_out *out, tl_error *err)
{
    double x[3];
    initial_guess(nd, x);
    out->converged = 0;
    int k;
    for (k = 0; k < kmax; k++) {
        double f[3], F[3][3], h[3], mf[3];
        gradient_jacobian(nd, x, f, F);
        tl_vscale(-1.0, f, mf);
        if (!gauss3(F, mf, h))
            return tl_error_set(err, TL_ENOCONV,
                                "iteration %d: the Jacobian (3.66) is singular", k);
        double step = tl_vnorm(h);
        if (s && append_iter(s, k, x, step, sum_sq(nd, x)) != TL_OK)
            return tl_error_set(err, TL_ENOMEM, "out of memory");
        tl_vadd(x, h, x);
        if (!(step < 1e12))
            return tl_error_set(err, TL_ENOCONV, "iteration %d: Newton diverged", k);
        if (step < eps) {
            out->converged = 1;
            k++;
            break;
        }
    }
    if (s && append_iter(s, k, x, NAN, sum_sq(nd, x)) != TL_OK)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    tl_vcopy(x, out->x);
    out->iterations = k;
    return TL_OK;
}

/* The rounding error of a whole-km range: a uniform error on +-0.5 km
 * has sigma = 0.5 / sqrt(3) km; no residual is taken as smaller. */
#define SIGMA_FLOOR (0.5e3 / 1.7320508075688772)

/* (3.68) w_i = 1 / sigma_i^2 of the range-squared residual s_i: s_i is
 * about 2 D_i (D̂_i - D_i), so sigma(s_i) = 2 D_i sigma_i with sigma_i
 * the range residual of an unweighted pass (at least SIGMA_FLOOR).
 * Normalised to a mean of 1 (S only scales). */
static void residual_weights(nav_data *nd, const double x[3])
{
    double sum = 0.0;
    for (int i = 0; i < NST; i++) {
        double u[3];
        tl_vsub(x, nd->p[i], u);
        double sig = fabs(tl_vnorm(u) - nd->d[i]);
        if (sig < SIGMA_FLOOR)
            sig = SIGMA_FLOOR;
        double ss = 2.0 * nd->d[i] * sig;
        nd->w[i] = 1.0 / (ss * ss);
        sum += nd->w[i];
    }
    for (int i = 0; i < NST; i++)
        nd->w[i] *= NST / sum;
}

static tl_status station_table(const nav_data *nd, const double x[3], tl_series *s,
                               double *rms, double *dmax)
{
    double sq = 0.0;
    *dmax = 0.0;
    for (int i = 0; i < NST; i++) {
        double row[NTC], u[3];
        tl_vsub(x, nd->p[i], u);
        row[T_I] = i + 1;
        row[T_X] = nd->p[i][0];
        row[T_Y] = nd->p[i][1];
        row[T_Z] = nd->p[i][2];
        tl_latlon_from_xyz(nd->p[i], &row[T_LAT], &row[T_LON]); /* (2.54) */
        row[T_D] = nd->d[i];
        row[T_DHAT] = tl_vnorm(u);
        row[T_DD] = row[T_DHAT] - nd->d[i];
        row[T_W] = nd->w[i];
        sq += row[T_DD] * row[T_DD];
        if (fabs(row[T_DD]) > *dmax)
            *dmax = fabs(row[T_DD]);
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    *rms = sqrt(sq / NST);
    return TL_OK;
}

/* Geodetic coordinates of x both ways, (3.70) and Bowring, and their
 * differences (the latitude one as an arc of the meridian, a dphi). */
static tl_status geodetic_pair(const double x[3], const double *si, tl_result *res,
                               double *lat_out, double *lon_out)
{
    double lat, lon, h, latb, lonb, hb;
    int itb = 0;
    if (tl_xyz_to_geodetic(x, &lat, &lon, &h) != TL_OK)
        return tl_result_fail(res, TL_ENOCONV, "the geodetic conversion did not converge");
    tl_status st = tl_xyz_to_geodetic_book(x, si[P_GAMMA], si[P_GTOL] / TL_WGS84_A,
                                           si[P_GTOL], 100000, &latb, &lonb, &hb, &itb);
    tl_result_set(res, O_LAT, lat);
    tl_result_set(res, O_LON, lon);
    tl_result_set(res, O_H, h);
    if (st == TL_OK) {
        tl_result_set(res, O_LAT_B, latb);
        tl_result_set(res, O_H_B, hb);
        tl_result_set(res, O_DLAT_M, (latb - lat) * TL_WGS84_A);
        tl_result_set(res, O_DH, hb - h);
    }
    tl_result_set(res, O_ITER_B, itb);
    *lat_out = lat;
    *lon_out = lon;
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    nav_data nd;
    data_from_params(si, &nd);
    tl_series *it = tl_result_new_series(res, &series_defs[S_ITER]);
    tl_series *st = it ? tl_result_new_series(res, &series_defs[S_STATIONS]) : NULL;
    tl_series *sp = st ? tl_result_new_series(res, &series_defs[S_POINT]) : NULL;
    if (!sp)
        return res->status;
    int weighted = si[P_WEIGHTS] == W_RESID;
    res->method = weighted ? "Newton (3.67) on the weighted sum (3.68)"
                           : "Newton (3.67) on the sum of squares (3.59)";
    newton_out no;
    tl_error err;
    int kmax = (int)si[P_KMAX];
    if (newton(&nd, si[P_EPS], kmax, weighted ? NULL : it, &no, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    if (weighted) {
        residual_weights(&nd, no.x);
        if (newton(&nd, si[P_EPS], kmax, it, &no, &err) != TL_OK)
            return tl_result_fail_error(res, &err);
    }
    double rms, dmax, r = tl_vnorm(no.x);
    if (station_table(&nd, no.x, st, &rms, &dmax) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    tl_result_set(res, O_X, no.x[0]);
    tl_result_set(res, O_Y, no.x[1]);
    tl_result_set(res, O_Z, no.x[2]);
    tl_result_set(res, O_R, r);
    tl_result_set(res, O_HR, r - TL_R_EARTH);
    tl_result_set(res, O_ITER, no.iterations);
    tl_result_set_bool(res, O_CONV, no.converged);
    tl_result_set_bool(res, O_OUTSIDE, r > TL_R_EARTH);
    tl_result_set(res, O_RMS, rms);
    tl_result_set(res, O_DMAX, dmax);
    double pt[2];
    if (geodetic_pair(no.x, si, res, &pt[0], &pt[1]) != TL_OK)
        return res->status;
    if (tl_series_append(sp, pt) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "map",
     .title = "Stations and the solution",
     .kind = TL_FIG_MAP,
     .xlabel = "longitude λ",
     .ylabel = "latitude φ",
     .ncurves = 2,
     .curves = {{"stations", "lon", "lat", "stations", 0, TL_CURVE_POINTS},
                {"subpoint", "lon", "lat", "sub-spacecraft point", 0, TL_CURVE_POINTS}},
     .nmarks = 1,
     .marks = {{NULL, "spacecraft", NULL, NULL, NULL, 1}}},
    {.id = "convergence",
     .title = "Convergence of Newton's method",
     .kind = TL_FIG_LINE,
     .xlabel = "iteration k",
     .ylabel = "lg |h|, |h| in km",
     .ncurves = 1,
     .curves = {{"iterations", "k", "lgstep", "lg |h|", 0, TL_CURVE_LINE}}},
};

/* What the lab's report must contain: X, Y, Z; λ, φ, H; the iterations and the residuals (PART 6, LAB 4). */
static const char *const report_items[] = {
    "X", "Y", "Z", "lon", "lat", "H", "iterations", "rms_dD", "max_dD", "lat_book",
    "H_book", "iterations_book",
};

const tl_problem tl_problem_navigation = {
    .id = "navigation",
    .chapter = 3,
    .section = "3.6",
    .kind = "lab",
    .title = "Solving the navigation problem for a spacecraft",
    .title_ru = "Решение навигационной задачи для КА",
    .about = "Spacecraft position from four measured slant ranges by least squares: the sum "
             "of squares (3.58)-(3.59) (or the weighted (3.68)) minimised by Newton's method "
             "(3.61)-(3.67) from the initial guess (3.69); residuals D̂_i - D_i; geodetic "
             "latitude, longitude and height on WGS-84 (1.20)-(1.21) by the book's relaxed "
             "iteration (3.70) and by Bowring's method, side by side. The variant table is "
             "damaged in the book: the reconstructed cells are named per variant.",
    .params = params,
    .nparams = NP,
    .variant_file = "navigation.csv",
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .report_items = report_items,
    .nreport_items = sizeof report_items / sizeof report_items[0],
};
