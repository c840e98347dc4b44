/* trajlab render tests and benchmark: known results and figure defs, one
 * per figure kind. The data are synthetic but shaped like the labs'. */
#ifndef TL_RENDER_FIXTURES_H
#define TL_RENDER_FIXTURES_H

#include <math.h>
#include <stdlib.h>

#include "render/render.h"

#define FX_PI 3.14159265358979323846
#define FX_D2R (FX_PI / 180.0)

/* A summary item made on the fly: the fixtures are results of no real
 * problem, so they have no declared outputs. Grows r->summary, which
 * tl_result_free() frees. */
static inline void fx_number(tl_result *r, const char *name, const char *label,
                             const char *unit, double scale, double v)
{
    tl_summary_item *grown = realloc(r->summary, (r->nsummary + 1) * sizeof *grown);
    if (!grown)
        return;
    r->summary = grown;
    r->summary[r->nsummary++] = (tl_summary_item){.name = name, .label = label, .unit = unit,
                                                  .scale = scale, .kind = TL_VAL_NUMBER,
                                                  .set = 1, .value = v};
}

static const tl_column fx_track_cols[] = {
    {"t", "time", "s", 1.0},
    {"lon", "longitude λ", "deg", FX_D2R},
    {"lat", "latitude φ", "deg", FX_D2R},
    {"rev", "revolution", "", 1.0},
};

/* The lead's ground-track figure, exactly as the problem will give it. */
static const tl_figure_def fx_map_fig = {
    .id = "map", .title = "Ground track", .kind = TL_FIG_MAP,
    .xlabel = "longitude λ", .ylabel = "latitude φ", .ncurves = 1,
    .curves = {{"track", "lon", "lat", "track", 0}}, .group_by = "rev"};

/* A circular orbit of inclination 51.6 deg, period 5400 s, three
 * revolutions at 0.01 T (the lab's step), over a rotating Earth. */
static inline void fx_track_point(double t, double *lon, double *lat)
{
    double T = 5400, inc = 51.6 * FX_D2R, u = 2 * FX_PI * t / T;
    *lat = asin(sin(inc) * sin(u));
    double l = atan2(cos(inc) * sin(u), cos(u)) - 7.292115e-5 * t + 30 * FX_D2R;
    *lon = atan2(sin(l), cos(l));
}

static inline void fx_groundtrack(tl_result *r, size_t n)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("track", fx_track_cols, 4);
    for (size_t i = 0; i < n; i++) {
        double t = 3 * 5400.0 * (double)i / (double)(n - 1), row[4];
        fx_track_point(t, &row[1], &row[2]);
        row[0] = t;
        row[3] = 1 + floor(t / 5400.0 - 1e-9 * (i == n - 1));
        if (row[3] < 1)
            row[3] = 1;
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
}

/* ---- line plot: 3 series, a second y axis, event marks -------------- */

static const tl_column fx_ascent_cols[] = {
    {"t", "time", "s", 1.0},
    {"h", "height h", "km", 1000.0},
    {"L", "range L", "km", 1000.0},
    {"theta", "path angle θ", "deg", FX_D2R},
};

static const tl_figure_def fx_line_fig = {
    .id = "ascent", .title = "Ascent: height, speed, path angle",
    .kind = TL_FIG_LINE, .xlabel = "time t", .ylabel = "height h, range L",
    .y2label = "path angle θ", .ncurves = 3,
    .curves = {{"ascent", "t", "h", "height h", 0},
               {"ascent", "t", "L", "range L", 0},
               {"ascent", "t", "theta", "path angle θ", 1}},
    .nmarks = 2,
    .marks = {{"t_sep_s", "stage separation", NULL, NULL, NULL, 0},
              {"t_qmax_s", "maximum load", NULL, NULL, NULL, 0}}};

static inline void fx_ascent_row(double t, double row[4])
{
    row[0] = t;
    row[1] = 200e3 * (1 - cos(FX_PI * t / 600)) / 2;      /* 0..200 km */
    row[2] = 150e3 * pow(t / 600, 2.5);                    /* 0..150 km */
    row[3] = (90 - 90 * sin(FX_PI * t / 1200)) * FX_D2R;  /* 90..0 deg */
}

static inline void fx_ascent(tl_result *r, size_t n)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("ascent", fx_ascent_cols, 4);
    for (size_t i = 0; i < n; i++) {
        double row[4];
        fx_ascent_row(600.0 * (double)i / (double)(n - 1), row);
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
    fx_number(r, "t_sep_s", "stage separation", "s", 1.0, 160.0);
    fx_number(r, "t_qmax_s", "maximum load", "s", 1.0, 75.0);
}

/* ---- step plot with a threshold ---------------------------------------- */

static const tl_column fx_vis_cols[] = {
    {"t", "time", "h", 3600.0},
    {"n", "visible satellites", "", 1.0},
};

static const tl_figure_def fx_step_fig = {
    .id = "visible", .title = "Visible satellites", .kind = TL_FIG_STEP,
    .xlabel = "time t", .ylabel = "number of satellites N", .ncurves = 1,
    .curves = {{"visible", "t", "n", "visible", 0}}, .threshold = "n_min"};

static inline double fx_vis_n(size_t i)
{
    static const double n[] = {5, 6, 6, 7, 5, 4, 3, 4, 6, 8, 7, 6, 5, 5, 6, 7, 6, 4, 5, 6, 6, 7, 8, 6, 5};
    return n[i % (sizeof n / sizeof n[0])];
}

static inline void fx_visible(tl_result *r)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("visible", fx_vis_cols, 2);
    for (size_t i = 0; i < 25; i++) {
        double row[2] = {3600.0 * (double)i, fx_vis_n(i)};
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
    fx_number(r, "n_min", "N_min", "", 1.0, 4.0);
}

/* ---- map with a coverage heat layer ----------------------------------- */

static const tl_column fx_cov_cols[] = {
    {"lon", "longitude", "deg", FX_D2R},
    {"lat", "latitude", "deg", FX_D2R},
    {"p", "service probability", "", 1.0},
};

static const tl_figure_def fx_heat_fig = {
    .id = "coverage", .title = "Coverage: service probability",
    .kind = TL_FIG_MAP, .xlabel = "longitude λ", .ylabel = "latitude φ",
    .ncurves = 1,
    .curves = {{"coverage", "lon", "lat", NULL, 0, .z = "p"}}};

static inline double fx_cov_p(double lon_deg, double lat_deg)
{
    double v = 0.5 + 0.45 * cos(lat_deg * FX_D2R * 2) * cos(lon_deg * FX_D2R);
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

static inline void fx_coverage(tl_result *r)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("coverage", fx_cov_cols, 3);
    for (int j = 0; j < 18; j++)
        for (int i = 0; i < 36; i++) {
            double lon = -175 + 10 * i, lat = -85 + 10 * j;
            double row[3] = {lon * FX_D2R, lat * FX_D2R, fx_cov_p(lon, lat)};
            tl_series_append(s, row);
        }
    tl_result_add_series(r, s);
}

/* ---- orbit sketch: two-impulse transfer -------------------------------- */

static const tl_column fx_orb_cols[] = {
    {"x", "x", "km", 1000.0},
    {"y", "y", "km", 1000.0},
};

static const tl_figure_def fx_orbit_fig = {
    .id = "transfer", .title = "Two-impulse transfer", .kind = TL_FIG_ORBIT,
    .xlabel = "x", .ylabel = "y", .ncurves = 3,
    .curves = {{NULL, NULL, NULL, "initial orbit", 0, .conic_p = "p1", .conic_e = "e1"},
               {NULL, NULL, NULL, "final orbit", 0, .conic_p = "p2", .conic_e = "e2",
                .conic_omega = "w2"},
               {"transfer", "x", "y", "transfer orbit", 0}},
    .nmarks = 3,
    .marks = {{"a1_x", "A1", "a1_y", "dv1_x", "dv1_y", 0},
              {"a2_x", "A2", "a2_y", "dv2_x", "dv2_y", 0},
              {"pe_x", "perigee", "pe_y", NULL, NULL, 0}},
    .body_radius = "r_earth", .body_label = "Earth"};

static inline void fx_transfer(tl_result *r)
{
    tl_result_init(r);
    double p1 = 7000e3, p2 = 20000e3, e2 = 0.2, w2 = 0.5;
    fx_number(r, "p1", "p1", "km", 1000, p1);
    fx_number(r, "e1", "e1", "", 1, 0.0);
    fx_number(r, "p2", "p2", "km", 1000, p2);
    fx_number(r, "e2", "e2", "", 1, e2);
    fx_number(r, "w2", "omega2", "rad", 1, w2);
    fx_number(r, "r_earth", "R", "km", 1000, 6371e3);
    /* transfer: an ellipse from A1 = (p1, 0) to apogee 2 on the far side */
    double ra = p2 / (1 + e2 * cos(FX_PI - w2 + 0.0)), rp = p1;
    double a = (ra + rp) / 2, e = (ra - rp) / (ra + rp), pt = a * (1 - e * e);
    tl_series *s = tl_series_new("transfer", fx_orb_cols, 2);
    for (int i = 0; i <= 180; i++) {
        double nu = FX_PI * i / 180.0, rr = pt / (1 + e * cos(nu));
        double row[2] = {rr * cos(nu), rr * sin(nu)};
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
    fx_number(r, "a1_x", "A1 x", "km", 1000, rp);
    fx_number(r, "a1_y", "A1 y", "km", 1000, 0);
    fx_number(r, "dv1_x", "", "km", 1000, rp);
    fx_number(r, "dv1_y", "", "km", 1000, 4000e3);
    fx_number(r, "a2_x", "A2 x", "km", 1000, -ra);
    fx_number(r, "a2_y", "A2 y", "km", 1000, 0);
    fx_number(r, "dv2_x", "", "km", 1000, -ra);
    fx_number(r, "dv2_y", "", "km", 1000, -4000e3);
    fx_number(r, "pe_x", "", "km", 1000, p2 / (1 + e2) * cos(w2));
    fx_number(r, "pe_y", "", "km", 1000, p2 / (1 + e2) * sin(w2));
}

/* ---- phase plane (problem 5.2): x'' = u, |u| <= 1 ---------------------- */

static const tl_column fx_ph_cols[] = {
    {"x", "position x", "m", 1.0},
    {"v", "speed v", "m/s", 1.0},
};

static const tl_figure_def fx_phase_fig = {
    .id = "phase", .title = "Phase plane: time-optimal control",
    .kind = TL_FIG_PHASE, .ncurves = 3,
    .curves = {{"traj1", "x", "v", "trajectory 1", 0},
               {"traj2", "x", "v", "trajectory 2", 0},
               {"switch", "x", "v", "switching curve", 0, .style = TL_CURVE_DASHED}}};

/* From (x0, 0) with u = -sign(x0) to the switching curve x = -v|v|/2
 * (met at x0 / 2), then along it to the origin. */
static inline void fx_phase_traj(tl_series *s, double x0)
{
    double sg = x0 > 0 ? 1 : -1;
    for (int i = 0; i <= 100; i++) {
        double x = x0 + (x0 / 2 - x0) * i / 100.0;
        double row[2] = {x, -sg * sqrt(2 * fabs(x - x0))};
        tl_series_append(s, row);
    }
    double v1 = -sg * sqrt(fabs(x0));
    for (int i = 1; i <= 100; i++) {
        double v = v1 * (1 - i / 100.0);
        double row[2] = {sg * v * v / 2, v};
        tl_series_append(s, row);
    }
}

static inline void fx_phase(tl_result *r)
{
    tl_result_init(r);
    tl_series *a = tl_series_new("traj1", fx_ph_cols, 2);
    tl_series *b = tl_series_new("traj2", fx_ph_cols, 2);
    tl_series *c = tl_series_new("switch", fx_ph_cols, 2);
    fx_phase_traj(a, 4);
    fx_phase_traj(b, -3);
    for (int i = 0; i <= 200; i++) {
        double v = -3 + 6 * i / 200.0;
        double row[2] = {-v * fabs(v) / 2, v};
        tl_series_append(c, row);
    }
    tl_result_add_series(r, a);
    tl_result_add_series(r, b);
    tl_result_add_series(r, c);
}

/* ---- a sine for the preview -------------------------------------------- */

static const tl_column fx_sine_cols[] = {
    {"x", "x", "rad", 1.0},
    {"y", "sin x", "", 1.0},
};

static const tl_figure_def fx_sine_fig = {
    .id = "sine", .title = "Sine", .kind = TL_FIG_LINE, .xlabel = "x",
    .ylabel = "y", .ncurves = 1, .curves = {{"sine", "x", "y", NULL, 0}}};

static inline void fx_sine(tl_result *r, size_t n)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("sine", fx_sine_cols, 2);
    for (size_t i = 0; i < n; i++) {
        double x = 2 * FX_PI * (double)i / (double)(n - 1);
        double row[2] = {x, sin(x)};
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
}

/* ---- grouped bars: 3 categories (stages), 4 quantities --------------- */

static const tl_column fx_bar_cols[] = {
    {"stage", "stage", "", 1.0},
    {"ideal", "ideal velocity", "m/s", 1.0},
    {"gravity", "gravity loss", "m/s", 1.0},
    {"drag", "drag loss", "m/s", 1.0},
    {"reserve", "speed reserve", "m/s", 1.0},
};

static const tl_figure_def fx_bars_fig = {
    .id = "losses", .title = "Velocity budget by stage", .kind = TL_FIG_BARS,
    .xlabel = "stage", .ylabel = "velocity", .ncurves = 4,
    .curves = {{"budget", "stage", "ideal", "ideal velocity", 0},
               {"budget", "stage", "gravity", "gravity loss", 0},
               {"budget", "stage", "drag", "drag loss", 0},
               {"budget", "stage", "reserve", "speed reserve", 0}},
    .categories = {"stage 1", "stage 2", "both"}};

/* value of quantity q (0..3) at stage k (1..3): stage 2 has no drag (NaN)
 * and a negative reserve */
static inline double fx_bar_value(int q, int k)
{
    static const double v[4][3] = {{4200, 3600, 7800},
                                   {1100, 450, 1550},
                                   {250, NAN, 250},
                                   {500, -600, 300}};
    return v[q][k - 1];
}

static inline void fx_bars(tl_result *r)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("budget", fx_bar_cols, 5);
    for (int k = 1; k <= 3; k++) {
        double row[5] = {k, fx_bar_value(0, k), fx_bar_value(1, k), fx_bar_value(2, k),
                         fx_bar_value(3, k)};
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
}

#endif
