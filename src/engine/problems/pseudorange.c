/* pseudorange: the user's position and clock offset from GLONASS
 * pseudoranges, and the DOP of the geometry (section 3.9, (3.76)-(3.77)).
 *
 * Method (L2774-L2786):
 *   1. the satellites visible (3.72) from the user at the moment t (the
 *      constellations and positions of the glonass problem);
 *   2. simulated pseudoranges (3.76) D'_i = |r_i - r| + c dt + sigma xi_i,
 *      xi_i normal deviates from a seeded generator (the geometric range:
 *      no light time, no Earth rotation during the signal's flight, no
 *      atmosphere; the solver uses the same model);
 *   3. eta = [X, Y, Z, c dt] by the iterative least squares (3.77),
 *      eta(k) = eta(k-1) + (H^T R^-1 H)^-1 H^T R^-1 (D' - D'(k-1)), with
 *      R_D = sigma^2 E (equal weights: R cancels), H_i = [-(r_i - r)^T /
 *      D_i, 1], from the Earth's centre and dt = 0;
 *   4. Q = (H^T H)^-1 at the true position: GDOP = sqrt(tr Q), PDOP from
 *      its position block, TDOP = sqrt(Q_44), HDOP and VDOP from the
 *      position block turned to the local east-north-up frame (the WGS-84
 *      normal);
 *   5. the error against the noise: for sigma_j over [0, sigma], `draws`
 *      solutions each, the RMS error against sigma_j PDOP (and H, V).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "constants.h"
#include "constellation.h"
#include "geodetic.h"
#include "nav_common.h"
#include "prng.h"
#include "problem.h"

enum {
    P_CONST, P_LAT, P_LON, P_H, P_MASK, P_S0, P_T, P_DT, P_SIGMA, P_SEED, P_DRAWS, P_POINTS, NP
};

#define MAX_ITER 30
#define STEP_TOL 1e-7 /* m: the last correction of (3.77) */

static const tl_param_def params[NP] = {
    [P_CONST] = TL_NAV_CONSTELLATION_PARAM,
    [P_LAT] = TL_NAV_LAT_PARAM,
    [P_LON] = TL_NAV_LON_PARAM,
    [P_H] = TL_NAV_H_PARAM,
    [P_MASK] = TL_NAV_MASK_PARAM,
    [P_S0] = {"s0", "Greenwich sidereal time at t = 0", "S0", "h", TL_HOUR_S, 0, 0, 24, 0, NULL,
              NULL},
    [P_T] = {"t", "the moment of the measurement", "t", "h", TL_HOUR_S, 0, 0, 192, TL_P_KEY,
             NULL, NULL},
    [P_DT] = {"clock", "receiver clock offset", "δt", "ms", 1e-3, 1, -1000, 1000, TL_P_KEY, NULL,
              "up to a second either way"},
    [P_SIGMA] = {"sigma", "pseudorange noise (one sigma)", "σ", "m", 1.0, 10, 0, 10000,
                 TL_P_KEY, NULL, "0 for exact ranges; up to 10 km"},
    [P_SEED] = {"seed", "seed of the noise", "", "", 1.0, 1, 0, 4294967295.0, TL_P_INTEGER,
                NULL, "the same seed repeats the same noise"},
    [P_DRAWS] = {"draws", "draws per noise level", "", "", 1.0, 200, 1, 5000, TL_P_INTEGER,
                 NULL, "bounded: at most 5000"},
    [P_POINTS] = {"points", "noise levels from 0 to σ", "", "", 1.0, 11, 2, 21, TL_P_INTEGER,
                  NULL, NULL},
};

static const tl_column sat_cols[] = {
    {"slot", "slot (point)", "", 1.0},
    {"plane", "plane", "", 1.0},
    {"X", "X", "km", 1e3},
    {"Y", "Y", "km", 1e3},
    {"Z", "Z", "km", 1e3},
    {"az", "azimuth A", "deg", TL_DEG2RAD},
    {"el", "elevation γ", "deg", TL_DEG2RAD},
    {"range", "range D", "km", 1e3},
    {"pseudorange", "pseudorange D'", "km", 1e3},
    {"residual", "residual D' − D'(η)", "m", 1.0},
    {"x", "east coordinate (90° − γ) sin A", "deg", TL_DEG2RAD},
    {"y", "north coordinate (90° − γ) cos A", "deg", TL_DEG2RAD},
};
enum { CS_SLOT, CS_PLANE, CS_X, CS_Y, CS_Z, CS_AZ, CS_EL, CS_D, CS_DP, CS_RES, CS_SX, CS_SY, NCS };
static const tl_column iter_cols[] = {
    {"k", "iteration k", "", 1.0},
    {"X", "X", "km", 1e3},
    {"Y", "Y", "km", 1e3},
    {"Z", "Z", "km", 1e3},
    {"c_dt", "c δt", "km", 1e3},
    {"step", "correction |Δη|", "m", 1.0},
};
enum { CI_K, CI_X, CI_Y, CI_Z, CI_B, CI_STEP, NCI };
static const tl_column noise_cols[] = {
    {"sigma", "noise σ", "m", 1.0},
    {"rms", "RMS position error", "m", 1.0},
    {"sigma_pdop", "σ·PDOP", "m", 1.0},
    {"rms_h", "RMS horizontal error", "m", 1.0},
    {"sigma_hdop", "σ·HDOP", "m", 1.0},
    {"rms_v", "RMS vertical error", "m", 1.0},
    {"sigma_vdop", "σ·VDOP", "m", 1.0},
};
enum { CN_SIGMA, CN_RMS, CN_SP, CN_RMSH, CN_SH, CN_RMSV, CN_SV, NCN };
static const tl_column ring_cols[] = {
    {"x", "east coordinate (90° − γ) sin A", "deg", TL_DEG2RAD},
    {"y", "north coordinate (90° − γ) cos A", "deg", TL_DEG2RAD},
};

enum { S_SATS, S_ITER, S_NOISE, S_GRID, S_MASK, NS };
static const tl_series_def series_defs[NS] = {
    [S_SATS] = {"sats", "the visible satellites and their pseudoranges", sat_cols, NCS},
    [S_ITER] = {"iterations", "the iterations of (3.77)", iter_cols, NCI},
    [S_NOISE] = {"noise", "the position error against the noise", noise_cols, NCN},
    [S_GRID] = {"sky_grid", "the horizon, 30° and 60° elevation circles", ring_cols, 2},
    [S_MASK] = {"sky_mask", "the elevation-mask circle", ring_cols, 2},
};

enum {
    O_NVIS, O_X, O_Y, O_Z, O_DT, O_LAT, O_LON, O_H, O_ERR, O_ERR_DT, O_ITERS, O_GDOP, O_PDOP,
    O_HDOP, O_VDOP, O_TDOP, O_SPDOP, O_RMS, NO
};
static const tl_output_def outputs[NO] = {
    [O_NVIS] = TL_OUT("nvis", "satellites visible", "", 1.0),
    [O_X] = TL_OUT("X", "solution X", "km", 1e3),
    [O_Y] = TL_OUT("Y", "solution Y", "km", 1e3),
    [O_Z] = TL_OUT("Z", "solution Z", "km", 1e3),
    [O_DT] = TL_OUT("dt", "solution clock offset δt", "ms", 1e-3),
    [O_LAT] = TL_OUT("lat", "solution latitude φ", "deg", TL_DEG2RAD),
    [O_LON] = TL_OUT("lon", "solution longitude λ", "deg", TL_DEG2RAD),
    [O_H] = TL_OUT("h", "solution height H", "km", 1e3),
    [O_ERR] = TL_OUT("error", "position error |r̂ − r|", "m", 1.0),
    [O_ERR_DT] = TL_OUT("error_dt", "clock error c·(δt̂ − δt)", "m", 1.0),
    [O_ITERS] = TL_OUT("iterations", "iterations of (3.77)", "", 1.0),
    [O_GDOP] = TL_OUT("GDOP", "GDOP", "", 1.0),
    [O_PDOP] = TL_OUT("PDOP", "PDOP", "", 1.0),
    [O_HDOP] = TL_OUT("HDOP", "HDOP", "", 1.0),
    [O_VDOP] = TL_OUT("VDOP", "VDOP", "", 1.0),
    [O_TDOP] = TL_OUT("TDOP", "TDOP", "", 1.0),
    [O_SPDOP] = TL_OUT("sigma_pdop", "expected RMS error σ·PDOP", "m", 1.0),
    [O_RMS] = TL_OUT("rms", "RMS position error over the draws at σ", "m", 1.0),
};

/* The measurement geometry: the user and the visible satellites. */
typedef struct geometry {
    double user[3], lat, lon;
    double sat[TL_NAV_MAX_SATS][3];
    const tl_nav_sat *which[TL_NAV_MAX_SATS];
    size_t n;
} geometry;

/* Solves the 4x4 symmetric positive definite N x = b by Cholesky; -1 when
 * N is not positive definite (the satellites' geometry is degenerate). */
static int chol4(double N[4][4], double L[4][4])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j <= i; j++) {
            double s = N[i][j];
            for (int k = 0; k < j; k++)
                s -= L[i][k] * L[j][k];
            if (i == j) {
                if (!(s > 1e-12 * N[i][i]))
                    return -1;
                L[i][i] = sqrt(s);
            } else {
                L[i][j] = s / L[j][j];
            }
        }
    return 0;
}

static void chol4_solve(double L[4][4], const double b[4], double x[4])
{
    double y[4];
    for (int i = 0; i < 4; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= L[i][k] * y[k];
        y[i] = s / L[i][i];
    }
    for (int i = 3; i >= 0; i--) {
        double s = y[i];
        for (int k = i + 1; k < 4; k++)
            s -= L[k][i] * x[k];
        x[i] = s / L[i][i];
    }
}

/* H (n x 4) at position x: rows [-(r_i - x)/D_i, 1], and the ranges. */
static void design(const geometry *g, const double x[3], double H[][4], double *D)
{
    for (size_t i = 0; i < g->n; i++) {
        double d[3] = {g->sat[i][0] - x[0], g->sat[i][1] - x[1], g->sat[i][2] - x[2]};
        D[i] = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; c++)
            H[i][c] = -d[c] / D[i];
        H[i][3] = 1.0;
    }
}

/* H^T H and H^T v. */
static void normal_eq(size_t n, double H[][4], const double *v, double N[4][4], double b[4])
{
    for (int a = 0; a < 4; a++) {
        b[a] = 0;
        for (int c = 0; c < 4; c++)
            N[a][c] = 0;
    }
    for (size_t i = 0; i < n; i++)
        for (int a = 0; a < 4; a++) {
            b[a] += H[i][a] * v[i];
            for (int c = 0; c < 4; c++)
                N[a][c] += H[i][a] * H[i][c];
        }
}

/* (3.77) from eta = 0 (the Earth's centre, no clock offset); eta gets
 * [X, Y, Z, c dt]. A history series may be NULL. Returns the iterations,
 * -1 for a degenerate geometry, -2 without convergence, -3 out of memory. */
static int solve(const geometry *g, const double *Dp, double eta[4], tl_series *hist)
{
    double H[TL_NAV_MAX_SATS][4], D[TL_NAV_MAX_SATS], v[TL_NAV_MAX_SATS];
    for (int c = 0; c < 4; c++)
        eta[c] = 0;
    for (int k = 1; k <= MAX_ITER; k++) {
        design(g, eta, H, D);
        for (size_t i = 0; i < g->n; i++)
            v[i] = Dp[i] - (D[i] + eta[3]); /* D' - D'(k-1) */
        double N[4][4], b[4], L[4][4], dx[4];
        normal_eq(g->n, H, v, N, b);
        if (chol4(N, L))
            return -1;
        chol4_solve(L, b, dx);
        for (int c = 0; c < 4; c++)
            eta[c] += dx[c];
        double step = sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] + dx[3] * dx[3]);
        if (hist) {
            double row[NCI] = {k, eta[0], eta[1], eta[2], eta[3], step};
            if (tl_series_append(hist, row) != TL_OK)
                return -3;
        }
        if (step < STEP_TOL)
            return k;
    }
    return -2;
}

/* The east-north-up axes at geodetic lat, lon (rows). */
static void enu_axes(double lat, double lon, double R[3][3])
{
    double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
    double e[3] = {-so, co, 0}, n[3] = {-sl * co, -sl * so, cl}, u[3] = {cl * co, cl * so, sl};
    for (int c = 0; c < 3; c++) {
        R[0][c] = e[c];
        R[1][c] = n[c];
        R[2][c] = u[c];
    }
}

typedef struct dops {
    double g, p, h, v, t;
} dops;

/* Q = (H^T H)^-1 at the true position; the DOPs of step 4. */
static int dop_of(const geometry *g, dops *d)
{
    double H[TL_NAV_MAX_SATS][4], D[TL_NAV_MAX_SATS], zero[TL_NAV_MAX_SATS] = {0};
    double N[4][4], b[4], L[4][4], Q[4][4];
    design(g, g->user, H, D);
    normal_eq(g->n, H, zero, N, b);
    if (chol4(N, L))
        return -1;
    for (int c = 0; c < 4; c++) {
        double e[4] = {0, 0, 0, 0}, col[4];
        e[c] = 1;
        chol4_solve(L, e, col);
        for (int r = 0; r < 4; r++)
            Q[r][c] = col[r];
    }
    double R[3][3], Qe[3][3];
    enu_axes(g->lat, g->lon, R);
    for (int a = 0; a < 3; a++)
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    s += R[a][i] * Q[i][j] * R[c][j];
            Qe[a][c] = s;
        }
    d->g = sqrt(Q[0][0] + Q[1][1] + Q[2][2] + Q[3][3]);
    d->p = sqrt(Q[0][0] + Q[1][1] + Q[2][2]);
    d->t = sqrt(Q[3][3]);
    d->h = sqrt(Qe[0][0] + Qe[1][1]);
    d->v = sqrt(Qe[2][2]);
    return 0;
}

/* The visible satellites at the moment: (3.72) above the mask. */
static void visible(const double *si, const tl_nav_sat *sats, size_t nsat, geometry *g)
{
    double theta0 = tl_nav_theta0(si[P_S0]);
    g->lat = si[P_LAT];
    g->lon = si[P_LON];
    tl_geodetic_to_xyz(si[P_LAT], si[P_LON], si[P_H], g->user); /* (1.20) */
    g->n = 0;
    for (size_t j = 0; j < nsat; j++) {
        double xyz[3];
        tl_nav_sat_position(&sats[j], theta0, si[P_T], xyz);
        if (tl_nav_elevation(g->user, xyz) > si[P_MASK]) {
            for (int c = 0; c < 3; c++)
                g->sat[g->n][c] = xyz[c];
            g->which[g->n++] = &sats[j];
        }
    }
}

/* (3.76) D'_i = D_i + c dt + sigma xi_i. */
static void pseudoranges(const geometry *g, double b, double sigma, tl_rng *rng, double *Dp)
{
    for (size_t i = 0; i < g->n; i++) {
        double d[3] = {g->sat[i][0] - g->user[0], g->sat[i][1] - g->user[1],
                       g->sat[i][2] - g->user[2]};
        Dp[i] = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + b + sigma * tl_rng_normal(rng);
    }
}

/* The error of a solution: total, horizontal and vertical (ENU). */
static void split_error(const geometry *g, const double eta[4], double *e3, double *eh,
                        double *ev)
{
    double R[3][3], d[3] = {eta[0] - g->user[0], eta[1] - g->user[1], eta[2] - g->user[2]};
    enu_axes(g->lat, g->lon, R);
    double E = 0, N = 0, U = 0;
    for (int c = 0; c < 3; c++) {
        E += R[0][c] * d[c];
        N += R[1][c] * d[c];
        U += R[2][c] * d[c];
    }
    *e3 = sqrt(E * E + N * N + U * U);
    *eh = sqrt(E * E + N * N);
    *ev = fabs(U);
}

/* Step 5: RMS errors over the draws at each noise level. */
static int noise_study(const double *si, const geometry *g, const dops *d, tl_series *s,
                       double *rms_last, tl_progress *progress)
{
    tl_rng rng;
    tl_rng_seed(&rng, (uint64_t)si[P_SEED] ^ UINT64_C(0x5DEECE66D));
    long points = (long)si[P_POINTS], draws = (long)si[P_DRAWS];
    double b = TL_C_LIGHT * si[P_DT], Dp[TL_NAV_MAX_SATS], eta[4];
    for (long j = 0; j < points; j++) {
        double sigma = tl_interval_point(0, si[P_SIGMA], j, points), s3 = 0, sh = 0, sv = 0;
        for (long k = 0; k < draws; k++) {
            pseudoranges(g, b, sigma, &rng, Dp);
            int it = solve(g, Dp, eta, NULL);
            if (it < 0)
                return it;
            double e3, eh, ev;
            split_error(g, eta, &e3, &eh, &ev);
            s3 += e3 * e3;
            sh += eh * eh;
            sv += ev * ev;
        }
        double row[NCN] = {sigma,
                           sqrt(s3 / (double)draws), sigma * d->p,
                           sqrt(sh / (double)draws), sigma * d->h,
                           sqrt(sv / (double)draws), sigma * d->v};
        *rms_last = row[CN_RMS];
        if (tl_series_append(s, row) != TL_OK)
            return -3;
        if (tl_progress_report(progress, (double)(j + 1) / (double)points, j, NAN))
            return -4;
    }
    return 0;
}

static tl_status sats_series(const geometry *g, const double *Dp, const double eta[4],
                             tl_series *s)
{
    for (size_t i = 0; i < g->n; i++) {
        double az, el, d[3];
        tl_nav_azel(g->user, g->sat[i], &az, &el);
        for (int c = 0; c < 3; c++)
            d[c] = g->sat[i][c] - eta[c];
        double pred = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + eta[3];
        double D = 0;
        for (int c = 0; c < 3; c++)
            D += (g->sat[i][c] - g->user[c]) * (g->sat[i][c] - g->user[c]);
        double row[NCS] = {g->which[i]->slot, g->which[i]->plane, g->sat[i][0], g->sat[i][1],
                           g->sat[i][2], az, el, sqrt(D), Dp[i], Dp[i] - pred,
                           (TL_PI / 2 - el) * sin(az), (TL_PI / 2 - el) * cos(az)};
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    return TL_OK;
}

static tl_status fail_solve(tl_result *res, int code)
{
    if (code == -1)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "the satellites' geometry is degenerate: H^T H is singular");
    if (code == -2)
        return tl_result_fail(res, TL_ENOCONV, "(3.77) did not converge in %d iterations",
                              MAX_ITER);
    if (code == -4)
        return tl_result_fail(res, TL_ECANCEL, "cancelled");
    return tl_result_fail(res, TL_ENOMEM, "out of memory");
}

static void summarise(const geometry *g, const double *si, const double eta[4], int iters,
                      const dops *d, double rms, tl_result *res)
{
    double lat, lon, h, e3, eh, ev;
    tl_result_set(res, O_NVIS, (double)g->n);
    tl_result_set(res, O_X, eta[0]);
    tl_result_set(res, O_Y, eta[1]);
    tl_result_set(res, O_Z, eta[2]);
    tl_result_set(res, O_DT, eta[3] / TL_C_LIGHT);
    if (tl_xyz_to_geodetic(eta, &lat, &lon, &h) == TL_OK) {
        tl_result_set(res, O_LAT, lat);
        tl_result_set(res, O_LON, lon);
        tl_result_set(res, O_H, h);
    }
    split_error(g, eta, &e3, &eh, &ev);
    tl_result_set(res, O_ERR, e3);
    tl_result_set(res, O_ERR_DT, eta[3] - TL_C_LIGHT * si[P_DT]);
    tl_result_set(res, O_ITERS, iters);
    tl_result_set(res, O_GDOP, d->g);
    tl_result_set(res, O_PDOP, d->p);
    tl_result_set(res, O_HDOP, d->h);
    tl_result_set(res, O_VDOP, d->v);
    tl_result_set(res, O_TDOP, d->t);
    tl_result_set(res, O_SPDOP, si[P_SIGMA] * d->p);
    tl_result_set(res, O_RMS, rms);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_nav_sat sats[TL_NAV_MAX_SATS];
    size_t nsat = tl_nav_constellation_sats((int)si[P_CONST], sats);
    geometry g;
    visible(si, sats, nsat, &g);
    if (g.n < 4)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "%zu satellites are visible above γ_min = %g deg at t = %g h: X, Y, "
                              "Z and δt (3.76) need at least 4",
                              g.n, si[P_MASK] * TL_RAD2DEG, si[P_T] / TL_HOUR_S);
    tl_series *ss[NS];
    for (int k = 0; k < NS; k++)
        if (!(ss[k] = tl_result_new_series(res, &series_defs[k])))
            return res->status;
    dops d;
    if (dop_of(&g, &d))
        return fail_solve(res, -1);
    tl_rng rng;
    tl_rng_seed(&rng, (uint64_t)si[P_SEED]);
    double Dp[TL_NAV_MAX_SATS], eta[4];
    pseudoranges(&g, TL_C_LIGHT * si[P_DT], si[P_SIGMA], &rng, Dp);
    int iters = solve(&g, Dp, eta, ss[S_ITER]);
    if (iters < 0)
        return fail_solve(res, iters);
    tl_progress progress = {opts->progress, opts->progress_ctx};
    double rms = 0, grid_el[3] = {0, 30 * TL_DEG2RAD, 60 * TL_DEG2RAD};
    int st = noise_study(si, &g, &d, ss[S_NOISE], &rms, &progress);
    if (st < 0)
        return fail_solve(res, st);
    if (sats_series(&g, Dp, eta, ss[S_SATS]) != TL_OK ||
        tl_nav_sky_rings(ss[S_GRID], grid_el, 3, 1) != TL_OK ||
        tl_nav_sky_rings(ss[S_MASK], &si[P_MASK], 1, 0) != TL_OK)
        return fail_solve(res, -3);
    res->method = "iterative least squares (3.77) from the Earth's centre";
    summarise(&g, si, eta, iters, &d, rms, res);
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "noise",
     .title = "Position error against the noise, compared with σ·DOP",
     .kind = TL_FIG_LINE,
     .xlabel = "noise σ",
     .ylabel = "error",
     .ncurves = 6,
     .curves = {{"noise", "sigma", "rms", "RMS position error", 0, TL_CURVE_POINTS},
                {"noise", "sigma", "sigma_pdop", "σ·PDOP", 0, TL_CURVE_LINE},
                {"noise", "sigma", "rms_h", "RMS horizontal error", 0, TL_CURVE_POINTS},
                {"noise", "sigma", "sigma_hdop", "σ·HDOP", 0, TL_CURVE_LINE},
                {"noise", "sigma", "rms_v", "RMS vertical error", 0, TL_CURVE_POINTS},
                {"noise", "sigma", "sigma_vdop", "σ·VDOP", 0, TL_CURVE_LINE}}},
    {.id = "sky",
     .title = "The visible satellites (zenith at the centre, N up, E right)",
     .kind = TL_FIG_ORBIT,
     .xlabel = "(90° − γ) sin A, east",
     .ylabel = "(90° − γ) cos A, north",
     .ncurves = 3,
     .curves = {{"sky_grid", "x", "y", "horizon, γ = 30°, 60°", 0, TL_CURVE_DASHED},
                {"sky_mask", "x", "y", "elevation mask γ_min", 0, TL_CURVE_LINE},
                {"sats", "x", "y", "visible satellites", 0, TL_CURVE_POINTS}}},
};

const tl_problem tl_problem_pseudorange = {
    .id = "pseudorange",
    .chapter = 3,
    .section = "3.9",
    .kind = "task",
    .title = "Position and clock offset from GLONASS pseudoranges, with DOP",
    .title_ru = "Определение координат и поправки часов потребителя по псевдодальностям ГЛОНАСС",
    .about = "The satellites visible (3.72) at the user's point at a moment; simulated "
             "pseudoranges (3.76) with the receiver clock offset δt and a seeded normal noise σ; "
             "X, Y, Z and δt by the iterative least squares (3.77); GDOP, PDOP, HDOP, VDOP and "
             "TDOP from (HᵀH)⁻¹ (HDOP, VDOP in the local east-north-up frame); the RMS position "
             "error over many draws against the noise, compared with σ·PDOP.",
    .params = params,
    .nparams = NP,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
};
