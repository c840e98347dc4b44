/* coverage: the current service probability of GLONASS over the whole
 * Earth at a moment and its average over an interval (section 3.7,
 * (3.72)-(3.74), task 3.11 c).
 *
 * Method (L2679-L2695): the sphere of radius R_З is cut into cells of
 * dphi x dlambda centred at phi_i = -pi/2 - dphi/2 + i dphi,
 * lambda_j = -pi - dlambda/2 + j dlambda; a cell is served (omega_ij = 1)
 * when at least n_min satellites are above the mask at its centre;
 * E = sum S_ij omega_ij / S (3.73) and E-bar = (1/N) sum E^(k) (3.74).
 *
 * The cell area: the book's S_ij = r^2 cos(phi_i) dphi dlambda (3.72) is
 * the first-order form of the exact zone area r^2 dlambda (sin phi_top -
 * sin phi_bottom) = 2 r^2 dlambda cos(phi_i) sin(dphi/2), which is used
 * here, so that the cells sum to 4 pi r^2 (the book's sum is larger by
 * dphi / (2 sin(dphi/2)) - 1, 5e-5 at 2 deg).
 *
 * The inner loop is a dot product: a user at the centre's unit vector u
 * sees a satellite at unit vector s when u.s > cos psi, psi the
 * visibility-zone angle arccos(R cos gamma_kr / r) - gamma_kr; the
 * satellites' positions are computed once a step, and a satellite is
 * tried only on the rows of cells its zone can reach.
 */
#include <math.h>
#include <stdlib.h>

#include "constants.h"
#include "constellation.h"
#include "nav_common.h"
#include "problem.h"

enum { P_CONST, P_MASK, P_NMIN, P_DPHI, P_DLAM, P_S0, P_TNOW, P_HOURS, P_STEP, NP };

#define MAX_HOURS 192.0
#define MAX_STEPS 20000L
#define MAX_WORK 2.0e9 /* cells x steps x satellites of one run */

static const tl_param_def params[NP] = {
    [P_CONST] = TL_NAV_CONSTELLATION_PARAM,
    [P_MASK] = {"mask", "elevation mask", "γ_min", "deg", TL_DEG2RAD, 5, 0, 90, TL_P_KEY, NULL,
                "an elevation over the horizon (typically 5-10 deg, L2666)"},
    [P_NMIN] = {"n_min", "satellites needed", "n_min", "", 1.0, 4, 1, TL_NAV_MAX_SATS,
                TL_P_INTEGER, NULL, "four for X, Y, Z and the clock (L2622)"},
    [P_DPHI] = {"dphi", "cell size in latitude", "dφ", "deg", TL_DEG2RAD, 3, 0.25, 30, TL_P_KEY,
                NULL, "180 / dphi cells from pole to pole"},
    [P_DLAM] = {"dlam", "cell size in longitude", "dλ", "deg", TL_DEG2RAD, 3, 0.25, 30, TL_P_KEY,
                NULL, "360 / dlam cells round the Earth"},
    [P_S0] = {"s0", "Greenwich sidereal time at t = 0", "S0", "h", TL_HOUR_S, 0, 0, 24, 0, NULL,
              NULL},
    [P_TNOW] = {"t_now", "the moment of the current E", "t", "h", TL_HOUR_S, 0, 0, MAX_HOURS, 0,
                NULL, NULL},
    [P_HOURS] = {"hours", "averaging interval", "T", "h", TL_HOUR_S, 24, 0, MAX_HOURS,
                 TL_P_MIN_OPEN | TL_P_KEY, NULL, "up to 8 days, one repeat of the tracks"},
    [P_STEP] = {"step", "time step", "Δt", "min", 60.0, 10, 0, 600, TL_P_MIN_OPEN, NULL,
                "a step of up to 10 hours"},
};

static const tl_column cell_cols[] = {
    {"lat", "latitude φ", "deg", TL_DEG2RAD},
    {"lon", "longitude λ", "deg", TL_DEG2RAD},
    {"area", "cell area S_ij", "km²", 1e6},
    {"frac", "fraction of time served", "", 1.0},
    {"n_low", "fewest visible", "", 1.0},
    {"n_now", "visible at the moment", "", 1.0},
};
enum { CC_LAT, CC_LON, CC_AREA, CC_FRAC, CC_NLOW, CC_NNOW, NCC };
static const tl_column e_cols[] = {
    {"t", "time t", "h", TL_HOUR_S},
    {"E", "service probability E (3.73)", "", 1.0},
};
enum { CE_T, CE_E, NCE };

enum { S_CELLS, S_E, NS };
static const tl_series_def series_defs[NS] = {
    [S_CELLS] = {"cells", "the grid cells: coverage over the interval", cell_cols, NCC},
    [S_E] = {"E", "the current service probability against time", e_cols, NCE},
};

enum {
    O_NSAT, O_NCELLS, O_AREA, O_PSI, O_E_NOW, O_E_MEAN, O_E_MIN, O_E_MAX, O_T_MIN, O_ALWAYS,
    O_NEVER, O_STEPS, NO
};
static const tl_output_def outputs[NO] = {
    [O_NSAT] = TL_OUT("nsat", "satellites in the constellation", "", 1.0),
    [O_NCELLS] = TL_OUT("cells", "cells of the grid", "", 1.0),
    [O_AREA] = TL_OUT("area", "sum of the cell areas S", "km²", 1e6),
    [O_PSI] = TL_OUT("psi", "visibility-zone angle ψ (Earth central angle)", "deg", TL_DEG2RAD),
    [O_E_NOW] = TL_OUT("E_now", "current service probability E (3.73) at the moment", "", 1.0),
    [O_E_MEAN] = TL_OUT("E_mean", "average service probability Ē (3.74)", "", 1.0),
    [O_E_MIN] = TL_OUT("E_min", "lowest E over the interval", "", 1.0),
    [O_E_MAX] = TL_OUT("E_max", "highest E over the interval", "", 1.0),
    [O_T_MIN] = TL_OUT("t_E_min", "time of the lowest E", "h", TL_HOUR_S),
    [O_ALWAYS] = TL_OUT("always", "share of the area served at all times", "", 1.0),
    [O_NEVER] = TL_OUT("never", "share of the area never served", "", 1.0),
    [O_STEPS] = TL_OUT("steps", "time steps averaged", "", 1.0),
};

static long steps_of(double T, double dt)
{
    return (long)ceil(T / dt - 1e-9);
}

static long cells_along(double span, double d)
{
    return (long)floor(span / d + 0.5);
}

static tl_status check(const double *si, tl_error *err)
{
    double nphi = 180.0 * TL_DEG2RAD / si[P_DPHI], nlam = 360.0 * TL_DEG2RAD / si[P_DLAM];
    if (fabs(nphi - floor(nphi + 0.5)) > 1e-6)
        return tl_error_set(err, TL_EINVAL,
                            "dphi = %g deg: it must divide 180 deg (e.g. 1, 2, 3, 5)",
                            si[P_DPHI] * TL_RAD2DEG);
    if (fabs(nlam - floor(nlam + 0.5)) > 1e-6)
        return tl_error_set(err, TL_EINVAL,
                            "dlam = %g deg: it must divide 360 deg (e.g. 1, 2, 3, 5)",
                            si[P_DLAM] * TL_RAD2DEG);
    /* in double: a tiny step would overflow the count as a long */
    double n = ceil(si[P_HOURS] / si[P_STEP] - 1e-9);
    if (!(n <= (double)MAX_STEPS))
        return tl_error_set(err, TL_EINVAL,
                            "hours / step = %.3g steps: at most %ld (raise step or shorten hours)",
                            n, MAX_STEPS);
    double work = floor(nphi + 0.5) * floor(nlam + 0.5) * n * TL_NAV_MAX_SATS;
    if (work > MAX_WORK)
        return tl_error_set(err, TL_EINVAL,
                            "%.3g cell-steps of 24 satellites: at most %.3g (coarser cells or a "
                            "longer step)",
                            work / TL_NAV_MAX_SATS, MAX_WORK / TL_NAV_MAX_SATS);
    return TL_OK;
}

/* The grid: cell centres as unit vectors (in separate arrays, for a
 * loop the compiler can vectorise), areas, and per-cell tallies. */
typedef struct grid {
    long nphi, nlam, ncells;
    double dphi, dlam;
    double *ux, *uy, *uz, *area_row; /* area_row[i]: a cell of row i */
    int *count;                      /* satellites seen this step */
    int *served;                     /* steps with count >= n_min */
    int *low;                        /* fewest seen over the steps */
    int *now;                        /* count at the moment */
} grid;

static void grid_free(grid *g)
{
    free(g->ux);
    free(g->uy);
    free(g->uz);
    free(g->area_row);
    free(g->count);
    free(g->served);
    free(g->low);
    free(g->now);
}

/* (3.72): centres and areas, the exact zone area (see the top). */
static int grid_make(grid *g, double dphi, double dlam)
{
    *g = (grid){0};
    g->nphi = cells_along(TL_PI, dphi);
    g->nlam = cells_along(TL_TWO_PI, dlam);
    g->dphi = TL_PI / (double)g->nphi;
    g->dlam = TL_TWO_PI / (double)g->nlam;
    g->ncells = g->nphi * g->nlam;
    size_t n = (size_t)g->ncells;
    g->ux = malloc(n * sizeof *g->ux);
    g->uy = malloc(n * sizeof *g->uy);
    g->uz = malloc(n * sizeof *g->uz);
    g->area_row = malloc((size_t)g->nphi * sizeof *g->area_row);
    g->count = malloc(n * sizeof *g->count);
    g->served = calloc(n, sizeof *g->served);
    g->low = malloc(n * sizeof *g->low);
    g->now = malloc(n * sizeof *g->now);
    if (!g->ux || !g->uy || !g->uz || !g->area_row || !g->count || !g->served || !g->low ||
        !g->now)
        return -1;
    for (long i = 0; i < g->nphi; i++) {
        double phi = -TL_PI / 2 - g->dphi / 2 + (double)(i + 1) * g->dphi;
        g->area_row[i] = 2.0 * TL_R_EARTH * TL_R_EARTH * g->dlam * cos(phi) * sin(g->dphi / 2);
        for (long j = 0; j < g->nlam; j++) {
            double lam = -TL_PI - g->dlam / 2 + (double)(j + 1) * g->dlam;
            long c = i * g->nlam + j;
            g->ux[c] = cos(phi) * cos(lam);
            g->uy[c] = cos(phi) * sin(lam);
            g->uz[c] = sin(phi);
            g->low[c] = TL_NAV_MAX_SATS + 1;
        }
    }
    return 0;
}

static double cell_lat(const grid *g, long i)
{
    return -TL_PI / 2 - g->dphi / 2 + (double)(i + 1) * g->dphi;
}

/* The constellation at one moment: unit vectors and the zone cosines. */
typedef struct sky {
    tl_nav_sat sats[TL_NAV_MAX_SATS];
    size_t nsat;
    double theta0, mask;
    double s[TL_NAV_MAX_SATS][3], cos_psi[TL_NAV_MAX_SATS];
    long row_lo[TL_NAV_MAX_SATS], row_hi[TL_NAV_MAX_SATS];
} sky;

static void sky_at(sky *k, const grid *g, double t)
{
    for (size_t j = 0; j < k->nsat; j++) {
        double xyz[3];
        tl_nav_sat_position(&k->sats[j], k->theta0, t, xyz);
        double r = sqrt(xyz[0] * xyz[0] + xyz[1] * xyz[1] + xyz[2] * xyz[2]);
        for (int c = 0; c < 3; c++)
            k->s[j][c] = xyz[c] / r;
        double psi = tl_nav_zone_angle(TL_R_EARTH, r, k->mask);
        k->cos_psi[j] = cos(psi);
        /* the rows whose centres can lie within psi of the sub-point */
        double lat = asin(k->s[j][2]);
        long lo = (long)floor((lat - psi + TL_PI / 2) / g->dphi) - 1;
        long hi = (long)ceil((lat + psi + TL_PI / 2) / g->dphi) + 1;
        k->row_lo[j] = lo < 0 ? 0 : lo;
        k->row_hi[j] = hi > g->nphi ? g->nphi : hi;
    }
}

/* The count of satellites seen by every cell: the cheap inner loop. */
static void count_cells(const sky *k, grid *g)
{
    int *restrict cnt = g->count;
    const double *restrict ux = g->ux, *restrict uy = g->uy, *restrict uz = g->uz;
    for (long c = 0; c < g->ncells; c++)
        cnt[c] = 0;
    for (size_t j = 0; j < k->nsat; j++) {
        double sx = k->s[j][0], sy = k->s[j][1], sz = k->s[j][2], cp = k->cos_psi[j];
        long c0 = k->row_lo[j] * g->nlam, c1 = k->row_hi[j] * g->nlam;
        for (long c = c0; c < c1; c++)
            cnt[c] += ux[c] * sx + uy[c] * sy + uz[c] * sz > cp;
    }
}

/* (3.73) E = sum S_ij omega_ij / S. */
static double served_share(const grid *g, int n_min, double total)
{
    double sum = 0;
    for (long i = 0; i < g->nphi; i++) {
        long row = 0;
        const int *cnt = g->count + i * g->nlam;
        for (long j = 0; j < g->nlam; j++)
            row += cnt[j] >= n_min;
        sum += g->area_row[i] * (double)row;
    }
    return sum / total;
}

static void tally(grid *g, int n_min)
{
    for (long c = 0; c < g->ncells; c++) {
        g->served[c] += g->count[c] >= n_min;
        if (g->count[c] < g->low[c])
            g->low[c] = g->count[c];
    }
}

static double total_area(const grid *g)
{
    double s = 0;
    for (long i = 0; i < g->nphi; i++)
        s += g->area_row[i] * (double)g->nlam;
    return s;
}

static tl_status cells_series(const grid *g, long nsteps, tl_series *s, double *always,
                              double *never, double total)
{
    *always = *never = 0;
    for (long i = 0; i < g->nphi; i++)
        for (long j = 0; j < g->nlam; j++) {
            long c = i * g->nlam + j;
            double row[NCC] = {cell_lat(g, i), -TL_PI - g->dlam / 2 + (double)(j + 1) * g->dlam,
                               g->area_row[i], (double)g->served[c] / (double)nsteps,
                               g->low[c], g->now[c]};
            if (g->served[c] == nsteps)
                *always += g->area_row[i] / total;
            if (g->served[c] == 0)
                *never += g->area_row[i] / total;
            if (tl_series_append(s, row) != TL_OK)
                return TL_ENOMEM;
        }
    return TL_OK;
}

typedef struct stats {
    double sum, min, max, t_min;
} stats;

static tl_status sweep_time(const double *si, sky *k, grid *g, tl_series *es,
                            const tl_run_opts *opts, long nsteps, double total, stats *st)
{
    tl_progress progress = {opts->progress, opts->progress_ctx};
    int n_min = (int)si[P_NMIN];
    *st = (stats){0, HUGE_VAL, -HUGE_VAL, 0};
    for (long n = 0; n < nsteps; n++) {
        double t = (double)n * si[P_STEP];
        sky_at(k, g, t);
        count_cells(k, g);
        tally(g, n_min);
        double E = served_share(g, n_min, total); /* (3.73) */
        st->sum += E;
        if (E < st->min) {
            st->min = E;
            st->t_min = t;
        }
        if (E > st->max)
            st->max = E;
        double row[NCE] = {t, E};
        if (tl_series_append(es, row) != TL_OK)
            return TL_ENOMEM;
        if (n % 64 == 0 &&
            tl_progress_report(&progress, (double)n / (double)nsteps, n, NAN))
            return TL_ECANCEL;
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_series *cs = tl_result_new_series(res, &series_defs[S_CELLS]);
    tl_series *es = cs ? tl_result_new_series(res, &series_defs[S_E]) : NULL;
    if (!es)
        return res->status;
    sky k;
    k.nsat = tl_nav_constellation_sats((int)si[P_CONST], k.sats);
    k.theta0 = tl_nav_theta0(si[P_S0]);
    k.mask = si[P_MASK];
    grid g;
    if (grid_make(&g, si[P_DPHI], si[P_DLAM])) {
        grid_free(&g);
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    double total = total_area(&g);
    int n_min = (int)si[P_NMIN];
    /* the moment first: its counts are kept for the map's n_now */
    sky_at(&k, &g, si[P_TNOW]);
    count_cells(&k, &g);
    double E_now = served_share(&g, n_min, total);
    for (long c = 0; c < g.ncells; c++)
        g.now[c] = g.count[c];
    long nsteps = steps_of(si[P_HOURS], si[P_STEP]);
    stats st;
    tl_status s = sweep_time(si, &k, &g, es, opts, nsteps, total, &st);
    double always = 0, never = 0;
    if (s == TL_OK)
        s = cells_series(&g, nsteps, cs, &always, &never, total);
    grid_free(&g);
    if (s == TL_ECANCEL)
        return tl_result_fail(res, TL_ECANCEL, "cancelled");
    if (s != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    res->method = "visibility by the zone angle at every cell centre, every step";
    tl_result_set(res, O_NSAT, (double)k.nsat);
    tl_result_set(res, O_NCELLS, (double)(g.nphi * g.nlam));
    tl_result_set(res, O_AREA, total);
    tl_result_set(res, O_PSI, tl_nav_zone_angle(TL_R_EARTH, k.sats[0].radius, k.mask));
    tl_result_set(res, O_E_NOW, E_now);
    tl_result_set(res, O_E_MEAN, st.sum / (double)nsteps); /* (3.74) */
    tl_result_set(res, O_E_MIN, st.min);
    tl_result_set(res, O_E_MAX, st.max);
    tl_result_set(res, O_T_MIN, st.t_min);
    tl_result_set(res, O_ALWAYS, always);
    tl_result_set(res, O_NEVER, never);
    tl_result_set(res, O_STEPS, (double)nsteps);
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "map",
     .title = "Share of the time with n ≥ n_min",
     .kind = TL_FIG_MAP,
     .xlabel = "longitude λ",
     .ylabel = "latitude φ",
     .ncurves = 1,
     .curves = {{"cells", "lon", "lat", "fraction of time served", 0, 0, "frac"}}},
    {.id = "map_low",
     .title = "Fewest satellites visible over the interval",
     .kind = TL_FIG_MAP,
     .xlabel = "longitude λ",
     .ylabel = "latitude φ",
     .ncurves = 1,
     .curves = {{"cells", "lon", "lat", "fewest visible", 0, 0, "n_low"}}},
    {.id = "E",
     .title = "Current service probability E over the Earth (3.73)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "E",
     .ncurves = 1,
     .curves = {{"E", "t", "E", "E(t)", 0}}},
};

static const tl_preset presets[] = {
    {"3.11", "GLONASS service probability over the whole Earth",
     "Find the current service probability (3.73) over the whole Earth at a given moment (taken: "
     "t = 0 with S0 = 0) on a 2° × 2° grid, for n ≥ 4 satellites above 5°, and its average "
     "(3.74) over a day at a 5-min step. The constellation is the full one of section 3.8; "
     "choose 2007 for the state of table 3.2.",
     "constellation=full mask=5 n_min=4 dphi=2 dlam=2 t_now=0 hours=24 step=5", NULL},
};

const tl_problem tl_problem_coverage = {
    .id = "coverage",
    .chapter = 3,
    .section = "3.7",
    .kind = "task",
    .title = "GLONASS global coverage: the service probability over the Earth (task 3.11 c)",
    .title_ru = "Текущая вероятность обслуживания ГЛОНАСС по всей Земле (задача 3.11 в)",
    .about = "The Earth cut into dφ × dλ cells (3.72) weighted by their areas; at every step "
             "the satellites' Earth-fixed positions (2.52), and the number seen above γ_min at "
             "each cell centre (through the visibility-zone angle); the current service "
             "probability E (3.73) at a moment and over the interval, its average Ē (3.74), and "
             "maps of the share of the time served and of the fewest satellites seen.",
    .params = params,
    .nparams = NP,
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
