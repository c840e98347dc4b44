/* groundtrack: LAB 2 «Расчет трассы искусственного спутника Земли»,
 * section 2.4 of the book, 20 variants (share/variants/groundtrack.csv).
 *
 * Method (the lab's methodological notes, L1487-L1516):
 *   1. orbit parameters r_a, r_p (2.20)-(2.21), a (2.24), T (2.47);
 *   2. for t_k = k dt, dt = 0.01 T, over 3 T:
 *      E_k from Kepler's equation (2.45)/(2.46) (book: fixed-point
 *      iteration from E_{k-1} to 1e-3; accurate: Newton to 1e-12),
 *      eta from (2.42), r from (2.16),
 *      X, Y, Z from (2.52) with delta = 15 deg * S0[h] + omega_e t - Omega,
 *      latitude and longitude from (2.54).
 */
#include <math.h>
#include <stdlib.h>

#include "constants.h"
#include "constellation.h"
#include "frames.h"
#include "kepler.h"
#include "work.h"
#include "problem.h"

enum { P_RAAN, P_INCL, P_ARGP, P_P, P_E, P_NU0, P_S0, P_PERIODS, P_STEP, NP };


static const tl_param_def params[NP] = {
    [P_RAAN] = {"raan", "longitude of the ascending node", "Ω", "deg", TL_DEG2RAD,
                120, 0, 360, TL_P_KEY, "raan_deg"},
    [P_INCL] = {"i", "inclination", "i", "deg", TL_DEG2RAD, 28, 0, 180, TL_P_KEY,
                "incl_deg"},
    [P_ARGP] = {"argp", "argument of perigee", "ω", "deg", TL_DEG2RAD, 30, 0, 360,
                TL_P_KEY, "argp_deg"},
    [P_P] = {"p", "focal parameter", "p", "km", 1e3, 8000, 0, 1e6,
             TL_P_MIN_OPEN | TL_P_KEY, "p_km"},
    [P_E] = {"e", "eccentricity", "e", "", 1.0, 0.18, 0, 1, TL_P_MAX_OPEN | TL_P_KEY, "e"},
    [P_NU0] = {"eta0", "initial true anomaly", "η0", "deg", TL_DEG2RAD, 10, -360, 360,
               TL_P_KEY, "nu0_deg"},
    [P_S0] = {"s0", "initial Greenwich sidereal time", "S0", "h", TL_HOUR_S, 21, 0, 24,
              TL_P_KEY, "s0_h"},
    [P_PERIODS] = {"periods", "observation interval, in periods", "", "T", 1.0, 3, 0,
                   100, TL_P_MIN_OPEN, NULL},
    [P_STEP] = {"step", "time step, as a fraction of the period", "Δt", "T", 1.0, 0.01,
                0, 1, TL_P_MIN_OPEN, NULL},
};

static const tl_column track_cols[] = {
    {"t", "time t", "s", 1.0},
    {"E", "eccentric anomaly E", "rad", 1.0},
    {"eta", "true anomaly η", "deg", TL_DEG2RAD},
    {"r", "radius r", "km", 1e3},
    {"X", "X", "km", 1e3},
    {"Y", "Y", "km", 1e3},
    {"Z", "Z", "km", 1e3},
    {"lat", "latitude φ", "deg", TL_DEG2RAD},
    {"lon", "longitude λ", "deg", TL_DEG2RAD},
    {"rev", "revolution", "", 1.0},
};
enum { C_T, C_E, C_ETA, C_R, C_X, C_Y, C_Z, C_LAT, C_LON, C_REV, NC };

enum { S_TRACK, NS };
static const tl_series_def series_defs[NS] = {
    [S_TRACK] = {"track", "sub-satellite points", track_cols, NC},
};

enum {
    O_RP, O_RA, O_A, O_T_S, O_T_H, O_HP, O_SHIFT_WEST, O_SHIFT, O_LAT_MIN, O_LAT_MAX,
    O_HITS_EARTH, NO
};
static const tl_output_def outputs[NO] = {
    [O_RP] = TL_OUT("rp", "perigee radius r_p", "km", 1e3),
    [O_RA] = TL_OUT("ra", "apogee radius r_a", "km", 1e3),
    [O_A] = TL_OUT("a", "semi-major axis a", "km", 1e3),
    [O_T_S] = TL_OUT("T_s", "period T", "s", 1.0),
    [O_T_H] = TL_OUT("T_h", "period T", "h", TL_HOUR_S),
    [O_HP] = TL_OUT("hp", "perigee altitude h_p = r_p - R", "km", 1e3),
    [O_SHIFT_WEST] = TL_OUT("shift_west", "westward shift per revolution ω_e·T", "deg",
                         TL_DEG2RAD),
    [O_SHIFT] = TL_OUT("shift", "longitude change per revolution (east +)", "deg", TL_DEG2RAD),
    [O_LAT_MIN] = TL_OUT("lat_min", "lowest latitude", "deg", TL_DEG2RAD),
    [O_LAT_MAX] = TL_OUT("lat_max", "highest latitude", "deg", TL_DEG2RAD),
    [O_HITS_EARTH] = {"hits_earth", "the orbit hits the Earth (r_p < R)", "", 1.0, TL_VAL_BOOL},
};

/* The orbit and the observation grid, all SI. */
typedef struct orbit {
    double raan, incl, argp, p, e, eta0, s0_angle;
    double rp, ra, a, T, n, E0;
    double dt;
    long npoints;
} orbit;

static void orbit_from_params(const double *si, orbit *o)
{
    o->raan = si[P_RAAN];
    o->incl = si[P_INCL];
    o->argp = si[P_ARGP];
    o->p = si[P_P];
    o->e = si[P_E];
    o->eta0 = si[P_NU0];
    /* S0 is given in hours of sidereal time: the angle is 15 deg per hour
     * (L1412; the book's literal omega_e * S0[s] differs by 0.27 %). */
    o->s0_angle = si[P_S0] / TL_HOUR_S * 15.0 * TL_DEG2RAD;
    o->rp = o->p / (1.0 + o->e);                    /* (2.20) */
    o->ra = o->p / (1.0 - o->e);                    /* (2.21) */
    o->a = 0.5 * (o->ra + o->rp);                   /* (2.24) */
    o->T = tl_period(o->a, TL_MU_EARTH);            /* (2.47) */
    o->n = tl_mean_motion(o->a, TL_MU_EARTH);
    o->E0 = tl_eccentric_from_true(o->eta0, o->e);  /* (2.42) */
    o->dt = si[P_STEP] * o->T;
    o->npoints = (long)floor(si[P_PERIODS] / si[P_STEP] + 1e-9) + 1;
}

static tl_status check(const double *si, tl_error *err)
{
    double pts = floor(si[P_PERIODS] / si[P_STEP] + 1e-9) + 1;
    double rp = si[P_P] / (1.0 + si[P_E]);
    if (pts - 1.0 > TL_WORK_MAX_ROWS)
        return tl_error_set(err, TL_EINVAL,
                            "periods = %g with step = %g T gives %.3g points of the track, more "
                            "than %g: raise step or lower periods",
                            si[P_PERIODS], si[P_STEP], pts, TL_WORK_MAX_ROWS);
    /* A perigee inside the Earth is shown (hits_earth); one at its centre
     * has no period worth the name: T of 1e-300 km underflows to 0 and
     * Kepler's equation (2.45) cannot be solved for n t = 0 inf. */
    if (rp < 0.01 * TL_R_EARTH)
        return tl_error_set(err, TL_EINVAL,
                            "p = %g km with e = %g: the perigee radius p/(1 + e) (2.20) = %g km "
                            "is within 1%% of the Earth's radius from its centre (%g km): take "
                            "p at least %g km",
                            si[P_P] / 1e3, si[P_E], rp / 1e3, 0.01 * TL_R_EARTH / 1e3,
                            0.01 * TL_R_EARTH * (1.0 + si[P_E]) / 1e3);
    return TL_OK;
}

/* (2.52) Earth-fixed coordinates of the satellite at argument of latitude
 * u and radius r, with delta = S0 angle + omega_e t - Omega (the formula
 * is shared with the navigation constellations: constellation.c). */
static void earth_fixed(const orbit *o, double r, double u, double t, double xyz[3])
{
    double delta = o->s0_angle + TL_OMEGA_EARTH * t - o->raan;
    tl_orbit_earth_fixed(r, u, o->incl, delta, xyz);
}

/* E at time t: the book's iteration (2.46) from E_prev, or Newton on (2.45). */
static tl_status eccentric_at(const orbit *o, double t, double E_prev, tl_method m,
                              double *E, tl_error *err)
{
    int it = 0;
    tl_status st;
    if (m == TL_METHOD_BOOK)
        st = tl_kepler_book_step(o->n * t, o->e, o->E0, E_prev, 1e-3, E, &it);
    else
        st = tl_kepler_solve(o->E0 - o->e * sin(o->E0) + o->n * t, o->e, E_prev,
                             TL_KEPLER_NEWTON, E, &it);
    /* the input is valid (check): a failure here is the method's */
    if (st != TL_OK && m == TL_METHOD_BOOK)
        return tl_error_set(err, TL_ESOLVER,
                            "the book's fixed-point iteration (2.46) for Kepler's equation did "
                            "not converge at t = %.6g s with e = %.10g: it slows down without bound "
                            "as e nears 1; take a smaller e or the accurate method (Newton)",
                            t, o->e);
    if (st != TL_OK)
        return tl_error_set(err, TL_ESOLVER,
                            "Kepler's equation (2.45) did not converge at t = %.6g s with e = %.10g",
                            t, o->e);
    return TL_OK;
}

static void summarise(const orbit *o, double lat_min, double lat_max, tl_result *res)
{
    double shift_west = TL_OMEGA_EARTH * o->T;
    /* the same shift as an eastward longitude change in (-180, 180] deg */
    double shift = remainder(-shift_west, TL_TWO_PI);
    tl_result_set(res, O_RP, o->rp);
    tl_result_set(res, O_RA, o->ra);
    tl_result_set(res, O_A, o->a);
    tl_result_set(res, O_T_S, o->T);
    tl_result_set(res, O_T_H, o->T);
    tl_result_set(res, O_HP, o->rp - TL_R_EARTH);
    tl_result_set(res, O_SHIFT_WEST, shift_west);
    tl_result_set(res, O_SHIFT, shift);
    tl_result_set(res, O_LAT_MIN, lat_min);
    tl_result_set(res, O_LAT_MAX, lat_max);
    tl_result_set_bool(res, O_HITS_EARTH, o->rp < TL_R_EARTH);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    orbit o;
    orbit_from_params(si, &o);
    tl_series *s = tl_result_new_series(res, &series_defs[S_TRACK]);
    tl_progress progress = {opts->progress, opts->progress_ctx};
    if (!s)
        return res->status;
    res->method = opts->method == TL_METHOD_BOOK
                      ? "book: fixed-point Kepler iteration, tolerance 1e-3"
                      : "accurate: Newton on Kepler's equation, tolerance 1e-12";
    long nrev = (long)ceil(si[P_PERIODS] - 1e-9);
    double E = o.E0, lat_min = HUGE_VAL, lat_max = -HUGE_VAL;
    tl_error err;
    for (long k = 0; k < o.npoints; k++) {
        double t = (double)k * o.dt, row[NC], xyz[3];
        if (eccentric_at(&o, t, E, opts->method, &E, &err) != TL_OK)
            return tl_result_fail_error(res, &err);
        double eta = tl_true_from_eccentric(E, o.e);        /* (2.42) */
        double r = o.p / (1.0 + o.e * cos(eta));             /* (2.16) */
        earth_fixed(&o, r, o.argp + eta, t, xyz);            /* (2.52) */
        row[C_T] = t;
        row[C_E] = E;
        row[C_ETA] = eta;
        row[C_R] = r;
        row[C_X] = xyz[0];
        row[C_Y] = xyz[1];
        row[C_Z] = xyz[2];
        tl_latlon_from_xyz(xyz, &row[C_LAT], &row[C_LON]); /* (2.54) */
        long rev = (long)floor(t / o.T + 1e-9) + 1;
        row[C_REV] = (double)(rev > nrev ? nrev : rev);
        if (row[C_LAT] < lat_min) lat_min = row[C_LAT];
        if (row[C_LAT] > lat_max) lat_max = row[C_LAT];
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
        /* the end is known: the fraction of the points computed */
        if (k % 1000 == 0 &&
            tl_progress_report(&progress, (double)k / (double)o.npoints, k, NAN))
            return tl_result_fail(res, TL_ECANCEL, "cancelled");
    }
    summarise(&o, lat_min, lat_max, res);
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "map",
     .title = "Ground track",
     .kind = TL_FIG_MAP,
     .xlabel = "longitude λ",
     .ylabel = "latitude φ",
     .ncurves = 1,
     .curves = {{"track", "lon", "lat", "track", 0}},
     .group_by = "rev",
     .nmarks = 1,
     .marks = {{NULL, "start"}}},
};

/* What the lab's report must contain: the orbit's r_a, r_π, a, T and what shapes the track (PART 6, LAB 2). */
static const char *const report_items[] = {
    "rp", "ra", "a", "T_s", "T_h", "hp", "shift_west", "shift", "lat_min", "lat_max",
};

const tl_problem tl_problem_groundtrack = {
    .id = "groundtrack",
    .chapter = 2,
    .section = "2.4",
    .kind = "lab",
    .title = "Ground track of an Earth satellite",
    .title_ru = "Расчет трассы искусственного спутника Земли",
    .about = "Sub-satellite points over a number of periods: Kepler's equation (2.45)-(2.46) "
             "for E, the true anomaly (2.42), the radius (2.16), Earth-fixed coordinates (2.52) "
             "and latitude and longitude (2.54); orbit parameters (2.20)-(2.24), (2.47).",
    .params = params,
    .nparams = NP,
    .variant_file = "groundtrack.csv",
    .check = check,
    .run = run,
    TL_METHODS_STANDARD,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .report_items = report_items,
    .nreport_items = sizeof report_items / sizeof report_items[0],
};
