/* glonass: visibility of the GLONASS satellites at a user's point and the
 * service probability there (sections 3.7-3.8, task 3.11 a-b).
 *
 * Method (L2660-L2677, L2636-L2652):
 *   1. the satellites of the chosen constellation (section 3.8 or table
 *      3.2) on circular orbits, propagated as the ground track does:
 *      u = u0 + n t and the Earth-fixed position (2.52);
 *   2. the user at geodetic (phi, lambda, H) on WGS-84 (1.20);
 *   3. at each step the elevation (3.72) of every satellite; it is
 *      visible when gamma > gamma_kr. A change between two steps is
 *      refined by bisection to the crossing time (the entry or exit);
 *   4. the count n(t) is the step function of those crossings (Fig. 3.7);
 *      P = (1/T_H) sum T_i over the intervals with n >= n_min (3.71), and
 *      the outages (n < n_min) with the longest one (t_P of L2652).
 */
#include <math.h>
#include <stdlib.h>

#include "constants.h"
#include "constellation.h"
#include "geodetic.h"
#include "nav_common.h"
#include "problem.h"

enum { P_CONST, P_LAT, P_LON, P_H, P_MASK, P_NMIN, P_S0, P_HOURS, P_STEP, NP };

#define MAX_HOURS 192.0    /* 8 days: the track repeats in 7 d 23 h 27 min (L2722) */
#define MAX_STEPS 200000L  /* time steps of one run */
#define SKY_POINTS 720     /* sky-plot samples of a satellite over the interval */
#define BISECTIONS 60      /* crossing refinement: the step / 2^60, or 1 us */

static const tl_param_def params[NP] = {
    [P_CONST] = TL_NAV_CONSTELLATION_PARAM,
    [P_LAT] = TL_NAV_LAT_PARAM,
    [P_LON] = TL_NAV_LON_PARAM,
    [P_H] = TL_NAV_H_PARAM,
    [P_MASK] = TL_NAV_MASK_PARAM,
    [P_NMIN] = {"n_min", "satellites needed", "n_min", "", 1.0, 4, 1, TL_NAV_MAX_SATS,
                TL_P_INTEGER, NULL, "four for X, Y, Z and the clock (L2622)"},
    [P_S0] = {"s0", "Greenwich sidereal time at t = 0", "S0", "h", TL_HOUR_S, 0, 0, 24, 0, NULL,
              NULL},
    [P_HOURS] = {"hours", "observation interval", "T_H", "h", TL_HOUR_S, 24, 0, MAX_HOURS,
                 TL_P_MIN_OPEN | TL_P_KEY, NULL, "up to 8 days, one repeat of the tracks"},
    [P_STEP] = {"step", "time step", "Δt", "s", 1.0, 60, 0, 3600, TL_P_MIN_OPEN, NULL,
                "a step of up to an hour; crossings are refined inside it"},
};

static const tl_column count_cols[] = {
    {"t", "time t", "h", TL_HOUR_S},
    {"n", "visible satellites n", "", 1.0},
};
enum { CC_T, CC_N, NCC };
static const tl_column pass_cols[] = {
    {"slot", "slot (point)", "", 1.0},
    {"plane", "plane", "", 1.0},
    {"number", "GLONASS number", "", 1.0},
    {"t_in", "entry time", "h", TL_HOUR_S},
    {"t_out", "exit time", "h", TL_HOUR_S},
    {"duration", "time visible", "min", 60.0},
    {"el_max", "highest elevation", "deg", TL_DEG2RAD},
};
enum { CP_SLOT, CP_PLANE, CP_NO, CP_IN, CP_OUT, CP_DUR, CP_ELMAX, NCP };
static const tl_column outage_cols[] = {
    {"t_from", "outage from", "h", TL_HOUR_S},
    {"t_to", "outage to", "h", TL_HOUR_S},
    {"duration", "outage length", "min", 60.0},
    {"n_low", "fewest visible", "", 1.0},
};
enum { CO_FROM, CO_TO, CO_DUR, CO_NLOW, NCO };
static const tl_column sky_cols[] = {
    {"slot", "slot (point)", "", 1.0},
    {"t", "time t", "h", TL_HOUR_S},
    {"az", "azimuth A", "deg", TL_DEG2RAD},
    {"el", "elevation γ", "deg", TL_DEG2RAD},
    {"x", "east coordinate (90° − γ) sin A", "deg", TL_DEG2RAD},
    {"y", "north coordinate (90° − γ) cos A", "deg", TL_DEG2RAD},
};
enum { CS_SLOT, CS_T, CS_AZ, CS_EL, CS_X, CS_Y, NCS };
static const tl_column ring_cols[] = {
    {"x", "east coordinate (90° − γ) sin A", "deg", TL_DEG2RAD},
    {"y", "north coordinate (90° − γ) cos A", "deg", TL_DEG2RAD},
};

static const tl_column sat_cols[] = {
    {"slot", "slot (point)", "", 1.0},
    {"plane", "plane", "", 1.0},
    {"number", "GLONASS number", "", 1.0},
    {"raan", "longitude of the ascending node Ω", "deg", TL_DEG2RAD},
    {"u0", "argument of latitude u at t = 0", "deg", TL_DEG2RAD},
    {"r", "orbit radius r", "km", 1e3},
    {"i", "inclination i", "deg", TL_DEG2RAD},
};
enum { CT_SLOT, CT_PLANE, CT_NO, CT_RAAN, CT_U0, CT_R, CT_I, NCT };

enum { S_COUNT, S_PASSES, S_OUTAGES, S_SKY, S_GRID, S_MASK, S_SATS, NS };
static const tl_series_def series_defs[NS] = {
    [S_COUNT] = {"count", "visible satellites against time (steps at the crossings)",
                 count_cols, NCC},
    [S_PASSES] = {"passes", "entry and exit of each satellite", pass_cols, NCP},
    [S_OUTAGES] = {"outages", "intervals with fewer than n_min visible", outage_cols, NCO},
    [S_SKY] = {"sky", "the satellites' paths on the sky", sky_cols, NCS},
    [S_GRID] = {"sky_grid", "the horizon, 30° and 60° elevation circles", ring_cols, 2},
    [S_MASK] = {"sky_mask", "the elevation-mask circle", ring_cols, 2},
    [S_SATS] = {"satellites", "the constellation: the satellites' orbits", sat_cols, NCT},
};

enum {
    O_NSAT, O_PERIOD, O_P, O_NMIN, O_NLOW, O_NHIGH, O_NMEAN, O_OUT_MAX, O_OUT_FROM,
    O_OUT_COUNT, O_OUT_TOTAL, O_PASSES, NO
};
static const tl_output_def outputs[NO] = {
    [O_NSAT] = TL_OUT("nsat", "satellites in the constellation", "", 1.0),
    [O_PERIOD] = TL_OUT("T", "orbit period T", "h", TL_HOUR_S),
    [O_P] = TL_OUT("P", "service probability P (3.71)", "", 1.0),
    [O_NMIN] = TL_OUT("n_min", "n_min", "", 1.0),
    [O_NLOW] = TL_OUT("n_low", "fewest satellites visible", "", 1.0),
    [O_NHIGH] = TL_OUT("n_high", "most satellites visible", "", 1.0),
    [O_NMEAN] = TL_OUT("n_mean", "mean number visible", "", 1.0),
    [O_OUT_MAX] = TL_OUT("outage_max", "longest outage t_P", "min", 60.0),
    [O_OUT_FROM] = TL_OUT("outage_from", "longest outage begins at", "h", TL_HOUR_S),
    [O_OUT_COUNT] = TL_OUT("outages", "number of outages", "", 1.0),
    [O_OUT_TOTAL] = TL_OUT("outage_total", "total outage time", "min", 60.0),
    [O_PASSES] = TL_OUT("passes", "passes over the interval", "", 1.0),
};

/* The user, the satellites and the time grid, SI. */
typedef struct setup {
    tl_nav_sat sats[TL_NAV_MAX_SATS];
    size_t nsat;
    double user[3], mask, theta0, T, dt;
    long nsteps; /* time points t_k = min(k dt, T), k < nsteps */
    int n_min;
} setup;

static long steps_of(double T, double dt)
{
    return (long)ceil(T / dt - 1e-9) + 1;
}

static void setup_from(const double *si, setup *w)
{
    w->nsat = tl_nav_constellation_sats((int)si[P_CONST], w->sats);
    tl_geodetic_to_xyz(si[P_LAT], si[P_LON], si[P_H], w->user); /* (1.20) */
    w->mask = si[P_MASK];
    w->theta0 = tl_nav_theta0(si[P_S0]);
    w->T = si[P_HOURS];
    w->dt = si[P_STEP];
    w->nsteps = steps_of(w->T, w->dt);
    w->n_min = (int)si[P_NMIN];
}

static tl_status check(const double *si, tl_error *err)
{
    /* in double: a tiny step would overflow the count as a long */
    double n = ceil(si[P_HOURS] / si[P_STEP] - 1e-9);
    if (!(n < (double)MAX_STEPS))
        return tl_error_set(err, TL_EINVAL,
                            "hours / step = %.3g steps: at most %ld (raise step or shorten hours)",
                            n, MAX_STEPS - 1);
    return TL_OK;
}

static double time_at(const setup *w, long k)
{
    double t = (double)k * w->dt;
    return t < w->T ? t : w->T;
}

static double elevation_at(const setup *w, const tl_nav_sat *s, double t)
{
    double xyz[3];
    tl_nav_sat_position(s, w->theta0, t, xyz);
    return tl_nav_elevation(w->user, xyz); /* (3.72) */
}

/* The crossing of gamma = gamma_kr between ta (visibility vis_a) and tb,
 * by bisection. */
static double crossing(const setup *w, const tl_nav_sat *s, double ta, double tb, int vis_a)
{
    for (int i = 0; i < BISECTIONS && tb - ta > 1e-6; i++) {
        double tm = 0.5 * (ta + tb);
        if ((elevation_at(w, s, tm) > w->mask) == vis_a)
            ta = tm;
        else
            tb = tm;
    }
    return 0.5 * (ta + tb);
}

/* A change of the count: +1 at an entry, -1 at an exit. */
typedef struct event {
    double t;
    int dn;
} event;

typedef struct events {
    event *e;
    size_t n, cap;
} events;

static int event_push(events *ev, double t, int dn)
{
    if (ev->n == ev->cap) {
        size_t cap = ev->cap ? 2 * ev->cap : 256;
        event *e = realloc(ev->e, cap * sizeof *e);
        if (!e)
            return -1;
        ev->e = e;
        ev->cap = cap;
    }
    ev->e[ev->n++] = (event){t, dn};
    return 0;
}

static int event_cmp(const void *a, const void *b)
{
    double ta = ((const event *)a)->t, tb = ((const event *)b)->t;
    return (ta > tb) - (ta < tb);
}

typedef struct series_set {
    tl_series *count, *passes, *outages, *sky, *grid, *mask, *sats;
} series_set;

static tl_status sky_row(tl_series *sky, const setup *w, const tl_nav_sat *s, double t,
                         int gap)
{
    double xyz[3], row[NCS], az, el;
    tl_nav_sat_position(s, w->theta0, t, xyz);
    tl_nav_azel(w->user, xyz, &az, &el);
    double rho = TL_PI / 2 - el;
    row[CS_SLOT] = s->slot;
    row[CS_T] = t;
    row[CS_AZ] = az;
    row[CS_EL] = el;
    row[CS_X] = gap ? NAN : rho * sin(az);
    row[CS_Y] = gap ? NAN : rho * cos(az);
    return tl_series_append(sky, row);
}

static tl_status pass_row(tl_series *passes, const tl_nav_sat *s, double t_in, double t_out,
                          double el_max)
{
    double row[NCP] = {s->slot, s->plane, s->glonass_no, t_in, t_out, t_out - t_in, el_max};
    return tl_series_append(passes, row);
}

/* One satellite over the interval: its passes (entries and exits, which
 * go into ev), and its sky path. *vis0 says whether it is visible at t = 0. */
static tl_status follow_satellite(const setup *w, const tl_nav_sat *s, const series_set *ss,
                                  events *ev, int *vis0, long *npass)
{
    long sky_every = (w->nsteps + SKY_POINTS - 1) / SKY_POINTS;
    int prev = 0, on_sky = 0;
    double t_prev = 0, t_in = 0, el_max = -HUGE_VAL;
    for (long k = 0; k < w->nsteps; k++) {
        double t = time_at(w, k), el = elevation_at(w, s, t);
        int vis = el > w->mask;
        if (k == 0) {
            *vis0 = vis;
            t_in = 0;
        } else if (vis != prev) {
            double tc = crossing(w, s, t_prev, t, prev);
            if (event_push(ev, tc, vis ? 1 : -1))
                return TL_ENOMEM;
            if (vis) {
                t_in = tc;
                el_max = -HUGE_VAL;
            } else {
                if (pass_row(ss->passes, s, t_in, tc, el_max) != TL_OK)
                    return TL_ENOMEM;
                ++*npass;
            }
        }
        if (vis && el > el_max)
            el_max = el;
        int last = k == w->nsteps - 1;
        if (vis && (k % sky_every == 0 || last || !prev)) {
            if (sky_row(ss->sky, w, s, t, 0) != TL_OK)
                return TL_ENOMEM;
            on_sky = 1;
        } else if (!vis && on_sky) {
            if (sky_row(ss->sky, w, s, t, 1) != TL_OK) /* a gap between passes */
                return TL_ENOMEM;
            on_sky = 0;
        }
        prev = vis;
        t_prev = t;
    }
    if (prev) { /* visible at the end: the pass is cut there */
        if (pass_row(ss->passes, s, t_in, w->T, el_max) != TL_OK)
            return TL_ENOMEM;
        ++*npass;
    }
    if (on_sky && sky_row(ss->sky, w, s, w->T, 1) != TL_OK)
        return TL_ENOMEM;
    return TL_OK;
}

/* The timeline n(t) from the crossings: the count series, P (3.71), the
 * outages. */
typedef struct timeline {
    double good, n_int, out_max, out_from, out_total;
    int n_low, n_high;
    long n_out;
} timeline;

static tl_status close_outage(const series_set *ss, timeline *tl, double from, double to,
                              int n_low)
{
    double row[NCO] = {from, to, to - from, n_low};
    if (to - from > tl->out_max) {
        tl->out_max = to - from;
        tl->out_from = from;
    }
    tl->out_total += to - from;
    tl->n_out++;
    return tl_series_append(ss->outages, row);
}

static tl_status sweep(const setup *w, events *ev, int n0, const series_set *ss, timeline *tl)
{
    if (ev->n > 0) /* qsort takes no NULL, even for no elements */
        qsort(ev->e, ev->n, sizeof *ev->e, event_cmp);
    *tl = (timeline){0, 0, 0, NAN, 0, n0, n0, 0};
    int n = n0, in_out = n0 < w->n_min, n_low = n0;
    double t = 0, out_from = 0;
    double row[NCC] = {0, n0};
    if (tl_series_append(ss->count, row) != TL_OK)
        return TL_ENOMEM;
    for (size_t j = 0; j <= ev->n; j++) {
        double te = j < ev->n ? ev->e[j].t : w->T;
        if (n >= w->n_min)
            tl->good += te - t;
        tl->n_int += n * (te - t);
        t = te;
        if (j == ev->n)
            break;
        n += ev->e[j].dn;
        if (n < tl->n_low) tl->n_low = n;
        if (n > tl->n_high) tl->n_high = n;
        row[CC_T] = t;
        row[CC_N] = n;
        if (tl_series_append(ss->count, row) != TL_OK)
            return TL_ENOMEM;
        if (!in_out && n < w->n_min) {
            in_out = 1;
            out_from = t;
            n_low = n;
        } else if (in_out && n < n_low) {
            n_low = n;
        } else if (in_out && n >= w->n_min) {
            in_out = 0;
            if (close_outage(ss, tl, out_from, t, n_low) != TL_OK)
                return TL_ENOMEM;
        }
    }
    row[CC_T] = w->T;
    row[CC_N] = n;
    if (tl_series_append(ss->count, row) != TL_OK)
        return TL_ENOMEM;
    if (in_out && close_outage(ss, tl, out_from, w->T, n_low) != TL_OK)
        return TL_ENOMEM;
    return TL_OK;
}

static tl_status make_series(tl_result *res, series_set *ss)
{
    tl_series **all[NS] = {&ss->count, &ss->passes, &ss->outages, &ss->sky, &ss->grid,
                           &ss->mask,  &ss->sats};
    for (int k = 0; k < NS; k++)
        if (!(*all[k] = tl_result_new_series(res, &series_defs[k])))
            return res->status;
    return TL_OK;
}

static tl_status constellation_table(const setup *w, tl_series *s)
{
    for (size_t j = 0; j < w->nsat; j++) {
        const tl_nav_sat *t = &w->sats[j];
        double row[NCT] = {t->slot, t->plane, t->glonass_no, t->raan, t->u0, t->radius, t->incl};
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    return TL_OK;
}

static void summarise(const setup *w, const timeline *tl, long npass, tl_result *res)
{
    tl_result_set(res, O_NSAT, (double)w->nsat);
    tl_result_set(res, O_PERIOD, tl_nav_sat_period(&w->sats[0]));
    tl_result_set(res, O_P, tl->good / w->T); /* (3.71) */
    tl_result_set(res, O_NMIN, w->n_min);
    tl_result_set(res, O_NLOW, tl->n_low);
    tl_result_set(res, O_NHIGH, tl->n_high);
    tl_result_set(res, O_NMEAN, tl->n_int / w->T);
    tl_result_set(res, O_OUT_MAX, tl->out_max);
    if (tl->n_out > 0)
        tl_result_set(res, O_OUT_FROM, tl->out_from);
    tl_result_set(res, O_OUT_COUNT, (double)tl->n_out);
    tl_result_set(res, O_OUT_TOTAL, tl->out_total);
    tl_result_set(res, O_PASSES, (double)npass);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    setup w;
    setup_from(si, &w);
    series_set ss;
    if (make_series(res, &ss) != TL_OK)
        return res->status;
    tl_progress progress = {opts->progress, opts->progress_ctx};
    events ev = {NULL, 0, 0};
    int n0 = 0;
    long npass = 0;
    tl_status st = TL_OK;
    for (size_t j = 0; j < w.nsat && st == TL_OK; j++) {
        int vis0 = 0;
        st = follow_satellite(&w, &w.sats[j], &ss, &ev, &vis0, &npass);
        n0 += vis0;
        if (st == TL_OK &&
            tl_progress_report(&progress, (double)(j + 1) / (double)w.nsat, (long)j, NAN)) {
            free(ev.e);
            return tl_result_fail(res, TL_ECANCEL, "cancelled");
        }
    }
    timeline tl;
    if (st == TL_OK)
        st = sweep(&w, &ev, n0, &ss, &tl);
    free(ev.e);
    double grid_el[3] = {0, 30 * TL_DEG2RAD, 60 * TL_DEG2RAD};
    if (st == TL_OK)
        st = tl_nav_sky_rings(ss.grid, grid_el, 3, 1);
    if (st == TL_OK)
        st = tl_nav_sky_rings(ss.mask, &w.mask, 1, 0);
    if (st == TL_OK)
        st = constellation_table(&w, ss.sats);
    if (st != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    res->method = "elevation (3.72) at every step, crossings refined by bisection";
    summarise(&w, &tl, npass, res);
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "visibility",
     .title = "Visible satellites against time (Fig. 3.7)",
     .kind = TL_FIG_STEP,
     .xlabel = "time t",
     .ylabel = "visible satellites n",
     .ncurves = 1,
     .curves = {{"count", "t", "n", "visible satellites n", 0}},
     .threshold = "n_min"},
    {.id = "sky",
     .title = "Sky plot of the paths (zenith at the centre, N up, E right)",
     .kind = TL_FIG_ORBIT,
     .xlabel = "(90° − γ) sin A, east",
     .ylabel = "(90° − γ) cos A, north",
     .ncurves = 3,
     .curves = {{"sky_grid", "x", "y", "horizon, γ = 30°, 60°", 0, TL_CURVE_DASHED},
                {"sky_mask", "x", "y", "elevation mask γ_min", 0, TL_CURVE_LINE},
                {"sky", "x", "y", "satellite paths", 0, TL_CURVE_LINE}}},
};

static const tl_preset presets[] = {
    {"3.11", "GLONASS visibility and service probability at a point",
     "For a user at given geodetic coordinates (taken: Moscow, 55.75° N, 37.62° E, H = 0.2 km) "
     "plot the number of visible GLONASS satellites over an interval (taken: a day at a 1-min "
     "step, mask 5°) and find the averaged service probability (3.71) for n ≥ 4. The "
     "constellation is the full one of section 3.8, circular orbits of radius 19100 + 6371 km "
     "propagated as in LAB 2; choose 2007 for the state of table 3.2.",
     "constellation=full lat=55.75 lon=37.62 h=0.2 mask=5 n_min=4 hours=24 step=60", NULL},
};

const tl_problem tl_problem_glonass = {
    .id = "glonass",
    .chapter = 3,
    .section = "3.7",
    .kind = "task",
    .title = "GLONASS visibility and service probability at a point (task 3.11 a-b)",
    .title_ru = "Видимость НКА ГЛОНАСС и вероятность обслуживания в точке (задача 3.11 а-б)",
    .about = "The satellites of the full GLONASS constellation (section 3.8) or of its state on "
             "12 Feb 2007 (table 3.2) on circular orbits, u = u0 + n t, Earth-fixed by (2.52); "
             "the user on WGS-84 (1.20); the elevation (3.72) of each satellite at every step, "
             "visible above the mask γ_min, entry and exit times refined by bisection; the "
             "number visible n(t) (Fig. 3.7), the service probability P (3.71) for n ≥ n_min, "
             "the outages and the longest one; a sky plot of the paths.",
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
