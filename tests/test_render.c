/* trajlab: tests of src/render/: every figure kind is rendered to PNG and
 * read back with libpng; the checks come from the data (where the points
 * must project), not from a stored picture. SVG and PDF files are read as
 * text. One figure per test, at a fixed size. */
#include <cairo.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_tap.h"
#include "render/render_impl.h" /* white box: ticks and text widths */
#include "render_fixtures.h"
#include "render_test_util.h"

/* A pixel of colour rgb (within tol) within r pixels of (x, y). */
static int near_color(const img *im, double x, double y, const double rgb[3], int r,
                      double tol)
{
    long cx = lround(x), cy = lround(y);
    for (long dy = -r; dy <= r; dy++)
        for (long dx = -r; dx <= r; dx++) {
            long px = cx + dx, py = cy + dy;
            if (px >= 0 && py >= 0 && px < im->w && py < im->h &&
                cdist(pix(im, (int)px, (int)py), rgb) <= tol)
                return 1;
        }
    return 0;
}

static int near_dark(const img *im, double x, double y, int r, double maxlum)
{
    long cx = lround(x), cy = lround(y);
    for (long dy = -r; dy <= r; dy++)
        for (long dx = -r; dx <= r; dx++) {
            long px = cx + dx, py = cy + dy;
            if (px >= 0 && py >= 0 && px < im->w && py < im->h &&
                lum(pix(im, (int)px, (int)py)) <= maxlum)
                return 1;
        }
    return 0;
}

static void color_of(int i, double rgb[3])
{
    tl_render_color(i, rgb);
}

/* The checks every figure gets. Outside the plot area (but for the legend
 * and the colour bar) there is no curve colour at all: every pixel is
 * white, grey or black. Text is present in the title and label boxes. */
static void check_common(const img *im, const tl_render_layout *L, double wmm,
                         double hmm, double dpi)
{
    ck_assert_int_eq(im->w, (int)lround(wmm / 25.4 * dpi));
    ck_assert_int_eq(im->w, L->width_px);
    ck_assert_int_eq(im->h, (int)lround(hmm / 25.4 * dpi));
    ck_assert_int_eq(im->h, L->height_px);
    const double *skip[] = {L->plot, L->legend, L->colorbar};
    long first_x, first_y;
    long coloured = coloured_outside(im, skip, 3, &first_x, &first_y);
    ck_assert_msg(coloured == 0,
                  "%ld coloured pixels outside the plot area, first at (%ld, %ld)",
                  coloured, first_x, first_y);
    const double *boxes[] = {L->title, L->xlabel, L->ylabel};
    const char *names[] = {"title", "x label", "y label"};
    for (int b = 0; b < 3; b++) {
        const double *bx = boxes[b];
        ck_assert_msg(bx[2] > 0 && bx[3] > 0, "no %s box", names[b]);
        long dark = 0;
        for (int y = (int)bx[1]; y <= (int)(bx[1] + bx[3]); y++)
            for (int x = (int)bx[0]; x <= (int)(bx[0] + bx[2]); x++)
                if (x >= 0 && y >= 0 && x < im->w && y < im->h && lum(pix(im, x, y)) < 128)
                    dark++;
        ck_assert_msg(dark >= 20, "%s box has %ld dark pixels; wanted text", names[b], dark);
    }
}

/* The legend must hide no data: no point of the curve (and of the segments
 * between points) falls inside the legend box. */
static void check_legend_clear(const tl_render_layout *L, const double *x,
                               const double *y, size_t n, int right)
{
    if (L->legend[2] <= 0)
        return;
    for (size_t i = 0; i < n; i++) {
        for (int k = 0; k < 4; k++) {
            if (i + 1 == n && k > 0)
                break;
            double t = k / 4.0;
            double xx = i + 1 < n ? x[i] + t * (x[i + 1] - x[i]) : x[i];
            double yy = i + 1 < n ? y[i] + t * (y[i + 1] - y[i]) : y[i];
            double px, py;
            tl_render_project(L, xx, yy, right, &px, &py);
            ck_assert_msg(!in_box(L->legend, px, py, 2),
                          "data point %zu (%g, %g) at pixel (%.1f, %.1f) is under the "
                          "legend [%.1f %.1f %.1f %.1f]",
                          i, xx, yy, px, py, L->legend[0], L->legend[1], L->legend[2],
                          L->legend[3]);
        }
    }
}

/* A curve as the test sees it: points in data units, drawn in this order,
 * in one colour or a colour per point (color -1: black or grey lines that
 * are drawn later, such as event lines and the frame). */
typedef struct tcurve {
    const double *x, *y;
    size_t n;
    int right, color;
    const int *colors;
    double reach; /* how far it covers what is under it; 0: 3.5 px */
} tcurve;

static double seg_dist(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(px - (ax + t * dx), py - (ay + t * dy));
}

static int tc_color(const tcurve *c, size_t i)
{
    return c->colors ? c->colors[i] : c->color;
}

/* Is point i of curve k under something drawn after it in another colour
 * (a later curve, a later group, an event line, the frame)? map: skip the
 * segments that wrap at +-180 deg. */
static int occluded(const tl_render_layout *L, const tcurve *cs, size_t nc, size_t k,
                    size_t i, double px, double py, int map)
{
    int mine = tc_color(&cs[k], i);
    for (size_t c = k; c < nc; c++)
        for (size_t j = c == k ? i + 1 : 0; j + 1 < cs[c].n; j++) {
            if (tc_color(&cs[c], j + 1) == mine)
                continue;
            if (map && fabs(cs[c].x[j + 1] - cs[c].x[j]) > 180)
                continue;
            double ax, ay, bx, by;
            tl_render_project(L, cs[c].x[j], cs[c].y[j], cs[c].right, &ax, &ay);
            tl_render_project(L, cs[c].x[j + 1], cs[c].y[j + 1], cs[c].right, &bx, &by);
            if (seg_dist(px, py, ax, ay, bx, by) < (cs[c].reach > 0 ? cs[c].reach : 3.5))
                return 1;
        }
    const double *p = L->plot; /* the frame */
    return fabs(px - p[0]) < 2.5 || fabs(px - p[0] - p[2]) < 2.5 || fabs(py - p[1]) < 2.5 ||
           fabs(py - p[1] - p[3]) < 2.5;
}

/* Every sampled point of the coloured curves has its colour within 2 px,
 * unless something drawn later covers it there; at least min_seen of the
 * points must be checked that way (not covered). */
static void check_points(const img *im, const tl_render_layout *L, const tcurve *cs,
                         size_t nc, size_t every, double min_seen, int map)
{
    for (size_t k = 0; k < nc; k++) {
        if (cs[k].color < 0 && !cs[k].colors)
            continue;
        size_t tried = 0, seen = 0;
        for (size_t i = 0; i < cs[k].n; i += every) {
            double px, py, rgb[3];
            if (!isfinite(cs[k].x[i]) || !isfinite(cs[k].y[i]))
                continue;
            tl_render_project(L, cs[k].x[i], cs[k].y[i], cs[k].right, &px, &py);
            tried++;
            tl_render_color(tc_color(&cs[k], i), rgb);
            if (near_color(im, px, py, rgb, 2, 40)) {
                seen++;
                continue;
            }
            ck_assert_msg(occluded(L, cs, nc, k, i, px, py, map),
                          "curve %zu, point %zu (%g, %g) at pixel (%.1f, %.1f): no pixel "
                          "of colour %d within 2 px, and nothing drawn over it",
                          k + 1, i, cs[k].x[i], cs[k].y[i], px, py, tc_color(&cs[k], i));
        }
        ck_assert_msg(seen >= min_seen * tried, "curve %zu: only %zu of %zu points uncovered",
                      k + 1, seen, tried);
    }
}

static void shown_xy(const tl_series *s, const char *cx, const char *cy, double **x,
                     double **y)
{
    int ix = tl_series_col(s, cx), iy = tl_series_col(s, cy);
    ck_assert(ix >= 0 && iy >= 0);
    *x = malloc(s->nrows * sizeof **x);
    *y = malloc(s->nrows * sizeof **y);
    for (size_t r = 0; r < s->nrows; r++) {
        (*x)[r] = tl_series_shown(s, r, (size_t)ix);
        (*y)[r] = tl_series_shown(s, r, (size_t)iy);
    }
}

/* Renders fig to <name>.png at the default size; returns its layout. */
static void render_png(const tl_figure_def *fig, const tl_result *res,
                       const tl_polylines *coast, const char *name, img *im,
                       tl_render_layout *L)
{
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.coast = coast;
    render_read(fig, res, &o, name, im, L);
    check_common(im, L, 170, 110, 150);
}

/* ---- figure kinds ------------------------------------------------------- */

START_TEST(map_groundtrack)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result r;
    fx_groundtrack(&r, 301);
    img im;
    tl_render_layout L;
    render_png(&fx_map_fig, &r, &pl, "map.png", &im, &L);
    /* equirectangular: 360 by 180 degrees, 2 : 1 */
    TL_ASSERT_NEAR(L.plot[2], 2 * L.plot[3], 1.0);
    TL_ASSERT_NEAR(L.xmin, -180, 0);
    TL_ASSERT_NEAR(L.xmax, 180, 0);
    TL_ASSERT_NEAR(L.ymin, -90, 0);
    TL_ASSERT_NEAR(L.ymax, 90, 0);
    /* every other track point, in the colour of its revolution */
    const tl_series *s = r.series[0];
    double *x, *y;
    shown_xy(s, "lon", "lat", &x, &y);
    int *col = malloc(s->nrows * sizeof *col);
    for (size_t i = 0; i < s->nrows; i++)
        col[i] = (int)tl_series_get(s, i, 3) - 1;
    tcurve tc = {x, y, s->nrows, 0, 0, col, 0};
    check_points(&im, &L, &tc, 1, 2, 0.95, 1);
    free(col);
    free(x);
    free(y);
    /* the legend is below the map, with the three revolution colours */
    ck_assert(L.legend[2] > 0);
    ck_assert(L.legend[1] > L.plot[1] + L.plot[3]);
    for (int g = 0; g < 3; g++) {
        double rgb[3];
        color_of(g, rgb);
        int found = 0;
        for (int py = (int)L.legend[1]; py < L.legend[1] + L.legend[3] && !found; py++)
            for (int px = (int)L.legend[0]; px < L.legend[0] + L.legend[2] && !found; px++)
                found = cdist(pix(&im, px, py), rgb) < 30;
        ck_assert_msg(found, "legend lacks the colour of revolution %d", g + 1);
    }
    /* coastlines: most outline points have the outline colour nearby */
    const double coast_rgb[3] = {150 / 255.0, 145 / 255.0, 135 / 255.0};
    size_t cn = 0, ch = 0;
    for (size_t i = 0; i < pl.npoints; i += 37) {
        double px, py;
        tl_render_project(&L, pl.lon[i], pl.lat[i], 0, &px, &py);
        if (!in_box(L.plot, px, py, -3))
            continue;
        cn++;
        ch += near_color(&im, px, py, coast_rgb, 2, 45);
    }
    ck_assert_msg(ch >= cn * 8 / 10, "coastline seen at %zu of %zu points", ch, cn);
    /* the start is marked where the track begins */
    double sx, sy;
    tl_render_project(&L, tl_series_shown(s, 0, 1), tl_series_shown(s, 0, 2), 0, &sx, &sy);
    ck_assert(near_dark(&im, sx + 3.5 * 150 / 72.0, sy, 2, 60)); /* its outline */
    free(im.px);
    tl_result_free(&r);
    tl_polylines_free(&pl);
}
END_TEST

/* Tracks are broken where they wrap at +-180 deg: no line across the map. */
START_TEST(map_wrap_breaks)
{
    static const tl_column cols[] = {{"lon", "longitude", "deg", FX_D2R},
                                     {"lat", "latitude", "deg", FX_D2R}};
    static const tl_figure_def fig = {.id = "wrap", .title = "Wrap", .kind = TL_FIG_MAP,
                                      .xlabel = "longitude λ", .ylabel = "latitude φ",
                                      .ncurves = 1, .curves = {{"w", "lon", "lat", "w", 0}}};
    tl_result r;
    tl_result_init(&r);
    tl_series *s = tl_series_new("w", cols, 2);
    const double pts[][2] = {{150, 10}, {170, 10}, {-170, 10}, {-150, 10}};
    for (int i = 0; i < 4; i++) {
        double row[2] = {pts[i][0] * FX_D2R, pts[i][1] * FX_D2R};
        tl_series_append(s, row);
    }
    tl_result_add_series(&r, s);
    img im;
    tl_render_layout L;
    render_png(&fig, &r, NULL, "wrap.png", &im, &L);
    double rgb[3], px, py;
    color_of(0, rgb);
    /* drawn to both edges... */
    for (double lon = 152; lon <= 179.5; lon += 3) {
        tl_render_project(&L, lon, 10, 0, &px, &py);
        ck_assert_msg(near_color(&im, px, py, rgb, 2, 40), "no track at lon %g", lon);
        tl_render_project(&L, -lon, 10, 0, &px, &py);
        ck_assert_msg(near_color(&im, px, py, rgb, 2, 40), "no track at lon %g", -lon);
    }
    /* ...and not across the map */
    for (double lon = -140; lon <= 140; lon += 5) {
        tl_render_project(&L, lon, 10, 0, &px, &py);
        ck_assert_msg(!near_color(&im, px, py, rgb, 2, 60), "a wrap line at lon %g", lon);
    }
    free(im.px);
    tl_result_free(&r);
}
END_TEST

START_TEST(map_heat)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result r;
    fx_coverage(&r);
    img im;
    tl_render_layout L;
    /* with coastlines: white outlines over the cells */
    render_png(&fx_heat_fig, &r, &pl, "heat-coast.png", &im, &L);
    const double white[3] = {1, 1, 1};
    size_t cn = 0, ch = 0;
    for (size_t i = 0; i < pl.npoints; i += 37) {
        double px, py;
        tl_render_project(&L, pl.lon[i], pl.lat[i], 0, &px, &py);
        if (!in_box(L.plot, px, py, -3))
            continue;
        cn++;
        ch += near_color(&im, px, py, white, 1, 60);
    }
    ck_assert_msg(ch >= cn * 8 / 10, "white coastline seen at %zu of %zu points", ch, cn);
    free(im.px);
    /* without them, every cell can be seen whole */
    render_png(&fx_heat_fig, &r, NULL, "heat.png", &im, &L);
    /* the colour bar: viridis, dark purple at 0, yellow at 1 */
    ck_assert(L.colorbar[2] > 0);
    ck_assert(L.colorbar[0] > L.plot[0] + L.plot[2]);
    const double lo[3] = {68 / 255.0, 1 / 255.0, 84 / 255.0}, hi[3] = {253 / 255.0, 231 / 255.0, 37 / 255.0};
    double bx = L.colorbar[0] + 5;
    ck_assert(near_color(&im, bx, L.colorbar[1] + L.colorbar[3] - 3, lo, 1, 30));
    ck_assert(near_color(&im, bx, L.colorbar[1] + 3, hi, 1, 30));
    /* cells: the colour of the value, from the 9-stop viridis table the
     * renderer documents (0, 1/8, ..., 1, linear in between): the 5x5
     * pixels at a cell centre have it (but for a graticule line) */
    static const double vir[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                     {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                     {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
    const tl_series *s = r.series[0];
    size_t n = s->nrows;
    for (size_t i = 0; i < n; i++) {
        double z = tl_series_get(s, i, 2), px, py, want[3];
        int k = (int)floor(z * 8) > 7 ? 7 : (int)floor(z * 8);
        double t = z * 8 - k;
        for (int c = 0; c < 3; c++)
            want[c] = ((1 - t) * vir[k][c] + t * vir[k + 1][c]) / 255.0;
        tl_render_project(&L, tl_series_shown(s, i, 0), tl_series_shown(s, i, 1), 0, &px, &py);
        int good = 0;
        for (int dy = -2; dy <= 2; dy++)
            for (int dx = -2; dx <= 2; dx++)
                good += cdist(pix(&im, (int)lround(px) + dx, (int)lround(py) + dy), want) <= 4;
        ck_assert_msg(good >= 20, "cell %zu (z = %.3f) at (%.0f, %.0f): %d of 25 pixels have "
                      "its colour", i, z, px, py, good);
    }
    free(im.px);
    tl_result_free(&r);
    tl_polylines_free(&pl);
}
END_TEST

START_TEST(line_plot)
{
    tl_result r;
    fx_ascent(&r, 2000);
    img im;
    tl_render_layout L;
    render_png(&fx_line_fig, &r, NULL, "line.png", &im, &L);
    /* x: a loose nice range 0..600 s; y: the data with a margin */
    TL_ASSERT_NEAR(L.xmin, 0, 1e-9);
    TL_ASSERT_NEAR(L.xmax, 600, 1e-9);
    /* twin axes: the right one (theta, 0..90 deg) reaches 0.3 of its span
     * higher (to 117), so that the maxima of the two axes' curves lie
     * apart; neither reaches below 0 (their data start there); then the
     * 4 % margin: -8 .. 208 and -4.68 .. 121.68 */
    TL_ASSERT_NEAR(L.ymin, -8, 1e-9);
    TL_ASSERT_NEAR(L.ymax, 208, 1e-9);
    TL_ASSERT_NEAR(L.y2min, -4.68, 1e-9);
    TL_ASSERT_NEAR(L.y2max, 121.68, 1e-9);
    const tl_series *s = r.series[0];
    const char *ys[] = {"h", "L", "theta"};
    double *x[3], *y[3];
    tcurve tc[3];
    for (int c = 0; c < 3; c++) {
        shown_xy(s, "t", ys[c], &x[c], &y[c]);
        tc[c] = (tcurve){x[c], y[c], s->nrows, c == 2, c, NULL, 0};
        check_legend_clear(&L, x[c], y[c], s->nrows, c == 2);
    }
    check_points(&im, &L, tc, 3, 10, 0.95, 0);
    for (int c = 0; c < 3; c++) {
        free(x[c]);
        free(y[c]);
    }
    /* the legend sits inside the plot area */
    ck_assert(L.legend[2] > 0 && in_box(L.plot, L.legend[0], L.legend[1], 0) &&
              in_box(L.plot, L.legend[0] + L.legend[2], L.legend[1] + L.legend[3], 0));
    /* event marks: dashed vertical lines at 75 s and 160 s */
    const double ev[2] = {75, 160};
    for (int e = 0; e < 2; e++) {
        double px, py;
        tl_render_project(&L, ev[e], 0, 0, &px, &py);
        int dark = 0, rows = 0;
        for (int row = (int)L.plot[1] + 2; row < L.plot[1] + L.plot[3] - 2; row++, rows++)
            dark += near_dark(&im, px, row, 1, 200);
        ck_assert_msg(dark > rows / 3, "event at %g s: %d of %d rows dark", ev[e], dark, rows);
    }
    /* the second axis has its label */
    ck_assert(L.y2label[2] > 0 && L.y2label[0] > L.plot[0] + L.plot[2]);
    free(im.px);
    tl_result_free(&r);
}
END_TEST

START_TEST(step_plot)
{
    tl_result r;
    fx_visible(&r);
    img im;
    tl_render_layout L;
    render_png(&fx_step_fig, &r, NULL, "step.png", &im, &L);
    const tl_series *s = r.series[0];
    double rgb[3];
    color_of(0, rgb);
    for (size_t i = 0; i < s->nrows; i++) {
        double x = tl_series_shown(s, i, 0), y = tl_series_shown(s, i, 1), px, py;
        tl_render_project(&L, x, y, 0, &px, &py);
        /* (the last step ends on the frame, which is drawn over it) */
        ck_assert_msg(near_color(&im, px, py, rgb, 2, 40) || fabs(px - L.plot[0] - L.plot[2]) < 2.5,
                      "step %zu (%g, %g)", i, x, y);
        if (i + 1 < s->nrows) {
            /* the value is held until the next time (the step's corner)
             * and halfway there */
            double x1 = tl_series_shown(s, i + 1, 0);
            tl_render_project(&L, x1, y, 0, &px, &py);
            ck_assert_msg(near_color(&im, px, py, rgb, 2, 40), "corner %zu", i);
            tl_render_project(&L, (x + x1) / 2, y, 0, &px, &py);
            ck_assert_msg(near_color(&im, px, py, rgb, 2, 40), "held value %zu", i);
        }
    }
    /* the threshold N_min = 4: a dashed line across the plot */
    double px, py;
    tl_render_project(&L, 0, 4, 0, &px, &py);
    int dark = 0, cols = 0;
    for (int x = (int)L.plot[0] + 2; x < L.plot[0] + L.plot[2] - 2; x++, cols++)
        dark += near_dark(&im, x, py, 1, 120);
    ck_assert_msg(dark > cols * 4 / 10, "threshold: %d of %d columns dark", dark, cols);
    double *x, *y;
    shown_xy(s, "t", "n", &x, &y);
    check_legend_clear(&L, x, y, s->nrows, 0);
    free(x);
    free(y);
    free(im.px);
    tl_result_free(&r);
}
END_TEST

START_TEST(orbit_sketch)
{
    tl_result r;
    fx_transfer(&r);
    img im;
    tl_render_layout L;
    render_png(&fx_orbit_fig, &r, NULL, "orbit.png", &im, &L);
    /* equal scales */
    double ox, oy, ax, ay, bx, by;
    tl_render_project(&L, 0, 0, 0, &ox, &oy);
    tl_render_project(&L, 10000, 0, 0, &ax, &ay);
    tl_render_project(&L, 0, 10000, 0, &bx, &by);
    TL_ASSERT_NEAR(ax - ox, oy - by, 1e-6);
    /* the Earth to scale: its fill inside 6371 km, not outside */
    const double earth[3] = {198 / 255.0, 219 / 255.0, 239 / 255.0};
    tl_render_project(&L, 0, -3000, 0, &ax, &ay);
    ck_assert(near_color(&im, ax, ay, earth, 0, 8));
    tl_render_project(&L, 0, -6200, 0, &ax, &ay);
    ck_assert(near_color(&im, ax, ay, earth, 0, 8));
    tl_render_project(&L, 0, -6600, 0, &ax, &ay);
    ck_assert(!near_color(&im, ax, ay, earth, 0, 8));
    /* conics from their parameters, computed here, then the transfer;
     * the marks are drawn over them */
    const double p[2] = {7000, 20000}, e[2] = {0, 0.2}, w[2] = {0, 0.5};
    double xs[2][361], ys[2][361];
    tcurve tc[6];
    for (int c = 0; c < 2; c++) {
        for (int i = 0; i <= 360; i++) {
            double nu = i * FX_PI / 180, rr = p[c] / (1 + e[c] * cos(nu));
            xs[c][i] = rr * cos(w[c] + nu);
            ys[c][i] = rr * sin(w[c] + nu);
        }
        tc[c] = (tcurve){xs[c], ys[c], 361, 0, c, NULL, 0};
        check_legend_clear(&L, xs[c], ys[c], 361, 0);
    }
    double *x, *y;
    shown_xy(r.series[0], "x", "y", &x, &y);
    tc[2] = (tcurve){x, y, r.series[0]->nrows, 0, 2, NULL, 0};
    check_legend_clear(&L, x, y, r.series[0]->nrows, 0);
    double a2x = tl_result_find(&r, "a2_x")->value / 1000;
    double ax1[2] = {7000, 7000}, ay1[2] = {0, 4000};
    double ax2[2] = {a2x, a2x}, ay2[2] = {0, -4000};
    /* the perigee dot, 2.5 pt across */
    double pex[2], pey[2];
    pex[0] = pex[1] = tl_result_find(&r, "pe_x")->value / 1000;
    pey[0] = pey[1] = tl_result_find(&r, "pe_y")->value / 1000;
    tc[3] = (tcurve){ax1, ay1, 2, 0, -1, NULL, 0};
    tc[4] = (tcurve){ax2, ay2, 2, 0, -1, NULL, 0};
    tc[5] = (tcurve){pex, pey, 2, 0, -1, NULL, 2.5 * 150 / 72.0 + 2.5};
    check_points(&im, &L, tc, 6, 2, 0.9, 0);
    free(x);
    free(y);
    /* points and impulse arrows are black */
    const double pts[][2] = {{7000, 0}, {7000, 2500}, {14620, 7987}};
    for (int i = 0; i < 3; i++) {
        tl_render_project(&L, pts[i][0], pts[i][1], 0, &ax, &ay);
        ck_assert_msg(near_dark(&im, ax, ay, 2, 60), "mark at (%g, %g)", pts[i][0], pts[i][1]);
    }
    free(im.px);
    tl_result_free(&r);
}
END_TEST

START_TEST(phase_plane)
{
    tl_result r;
    fx_phase(&r);
    img im;
    tl_render_layout L;
    render_png(&fx_phase_fig, &r, NULL, "phase.png", &im, &L);
    double *tx[2], *ty[2];
    tcurve tc[2];
    for (int c = 0; c < 2; c++) {
        double rgb[3], px, py;
        shown_xy(r.series[c], "x", "v", &tx[c], &ty[c]);
        color_of(c, rgb);
        /* the part before the switching curve (the rest runs under it) */
        tc[c] = (tcurve){tx[c], ty[c], 100, 0, c, NULL, 0};
        check_legend_clear(&L, tx[c], ty[c], r.series[c]->nrows, 0);
        /* the start is marked */
        tl_render_project(&L, tx[c][0], ty[c][0], 0, &px, &py);
        ck_assert(near_color(&im, px, py, rgb, 1, 40));
    }
    check_points(&im, &L, tc, 2, 2, 0.95, 0);
    for (int c = 0; c < 2; c++) {
        free(tx[c]);
        free(ty[c]);
    }
    /* the switching curve, dashed black */
    double *x, *y;
    const tl_series *s = r.series[2];
    shown_xy(s, "x", "v", &x, &y);
    size_t dark = 0, tried = 0;
    for (size_t i = 0; i < s->nrows; i += 2) {
        double px, py;
        tl_render_project(&L, x[i], y[i], 0, &px, &py);
        if (!in_box(L.plot, px, py, -3))
            continue;
        tried++;
        dark += near_dark(&im, px, py, 1, 80);
    }
    ck_assert_msg(dark > tried / 2, "switching curve: %zu of %zu dark", dark, tried);
    check_legend_clear(&L, x, y, s->nrows, 0);
    free(x);
    free(y);
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* Ticks are 1-2-5 steps and their labels never overlap, at any size. */
START_TEST(ticks_nice_no_overlap)
{
    static const tl_column cols[] = {{"x", "x", "m", 1.0}, {"y", "y", "m", 1.0}};
    static const tl_figure_def fig = {.id = "t", .title = "Ticks", .kind = TL_FIG_LINE,
                                      .xlabel = "x", .ylabel = "y", .ncurves = 1,
                                      .curves = {{"s", "x", "y", NULL, 0}}};
    const double ranges[][2] = {{0, 600}, {-1e-3, 2e-3}, {1234, 98765}, {0, 1e7}, {-7.3, 7.3}, {42, 42}};
    const double sizes[][2] = {{170, 110}, {120, 80}, {80, 55}};
    cairo_surface_t *cs = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
    cairo_t *cr = cairo_create(cs);
    for (size_t ri = 0; ri < sizeof ranges / sizeof ranges[0]; ri++)
        for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
            tl_result r;
            tl_result_init(&r);
            tl_series *s = tl_series_new("s", cols, 2);
            for (int i = 0; i <= 10; i++) {
                double v = ranges[ri][0] + (ranges[ri][1] - ranges[ri][0]) * i / 10.0;
                double row[2] = {v, v};
                tl_series_append(s, row);
            }
            tl_result_add_series(&r, s);
            tl_render_opts o;
            tl_render_opts_default(&o);
            o.width_mm = sizes[si][0];
            o.height_mm = sizes[si][1];
            rd_fig f;
            rd_layout L;
            tl_error err = {0};
            ck_assert_msg(rd_resolve(&fig, &r, &o, &f, &err) == TL_OK, "%s", err.msg);
            ck_assert_msg(rd_layout_make(&f, &o, &L, &err) == TL_OK, "%s", err.msg);
            const rd_axis *axes[2] = {&L.x, &L.y};
            for (int a = 0; a < 2; a++) {
                const rd_axis *ax = axes[a];
                double m = ax->step / pow(10, floor(log10(ax->step) + 1e-12));
                ck_assert_msg(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9,
                              "range %g..%g: step %g is not 1-2-5", ranges[ri][0],
                              ranges[ri][1], ax->step);
                ck_assert_msg(ax->nt >= 2, "range %g..%g at %g mm: %zu ticks",
                              ranges[ri][0], ranges[ri][1], sizes[si][0], ax->nt);
                ck_assert_msg(ax->min <= ranges[ri][0] && ax->max >= ranges[ri][1],
                              "range %g..%g at %g mm: axis %d is %g..%g", ranges[ri][0],
                              ranges[ri][1], sizes[si][0], a, ax->min, ax->max);
            }
            double prev = -INFINITY;
            for (size_t i = 0; i < L.x.nt; i++) {
                double px, py, w = rd_text_width(cr, L.fs_tick, L.x.lab[i]);
                rd_project(&L, L.x.t[i], 0, 0, &px, &py);
                ck_assert_msg(px - w / 2 > prev, "range %g..%g at %g mm: x labels %zu and "
                              "%zu overlap", ranges[ri][0], ranges[ri][1], sizes[si][0],
                              i - 1, i);
                prev = px + w / 2;
            }
            double yprev = INFINITY;
            for (size_t i = 0; i < L.y.nt; i++) {
                double px, py;
                rd_project(&L, 0, L.y.t[i], 0, &px, &py);
                ck_assert_msg(yprev - py > L.fs_tick * 1.2,
                              "range %g..%g at %g mm: y labels %zu and %zu overlap (%g px)",
                              ranges[ri][0], ranges[ri][1], sizes[si][0], i - 1, i,
                              yprev - py);
                yprev = py;
            }
            rd_fig_free(&f);
            tl_result_free(&r);
        }
    cairo_destroy(cr);
    cairo_surface_destroy(cs);
}
END_TEST

/* ---- files: vector formats, metadata, golden bytes ---------------------- */

/* Strokes per palette colour in an SVG written by cairo. */
static void svg_strokes(const char *svg, int ncol, int *count)
{
    for (int c = 0; c < ncol; c++)
        count[c] = 0;
    for (const char *p = strstr(svg, "<path"); p; p = strstr(p + 5, "<path")) {
        const char *end = strchr(p, '>');
        const char *st = strstr(p, "stroke:rgb(");
        if (!st || st > end)
            continue;
        double v[3];
        if (sscanf(st, "stroke:rgb(%lf%%,%lf%%,%lf%%)", &v[0], &v[1], &v[2]) != 3)
            continue;
        for (int c = 0; c < ncol; c++) {
            double rgb[3];
            color_of(c, rgb);
            if (fabs(v[0] - 100 * rgb[0]) < 0.5 && fabs(v[1] - 100 * rgb[1]) < 0.5 &&
                fabs(v[2] - 100 * rgb[2]) < 0.5)
                count[c]++;
        }
    }
}

static void render_to(const tl_figure_def *fig, const tl_result *r,
                      const tl_polylines *pl, tl_format fmt, const char *name)
{
    char path[512];
    tpath(path, sizeof path, name);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.format = fmt;
    o.coast = pl;
    tl_error err = {0};
    ck_assert_msg(tl_render_file(fig, r, &o, path, &err) == TL_OK, "%s", err.msg);
}

START_TEST(svg_paths)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result r;
    fx_groundtrack(&r, 301);
    render_to(&fx_map_fig, &r, &pl, TL_FMT_SVG, "map.svg");
    char path[512];
    size_t n;
    tpath(path, sizeof path, "map.svg");
    char *svg = slurp(path, &n);
    ck_assert(strncmp(svg, "<?xml", 5) == 0);
    ck_assert(n > 7 && strcmp(svg + n - 7, "</svg>\n") == 0);
    int count[4];
    svg_strokes(svg, 4, count);
    /* one path per revolution plus its legend sample; no fourth colour */
    for (int c = 0; c < 3; c++)
        ck_assert_msg(count[c] == 2, "revolution %d: %d stroked paths", c + 1, count[c]);
    ck_assert_int_eq(count[3], 0);
    /* the land is one filled path with a closed subpath per ring */
    const char *land_style = "fill:rgb(93.333333%,91.764706%,87.058824%)";
    const char *lp = strstr(svg, land_style);
    ck_assert_ptr_nonnull(lp);
    ck_assert_ptr_null(strstr(lp + 1, land_style));
    const char *d = strstr(lp, " d=\""), *dend = d ? strchr(d + 4, '"') : NULL;
    ck_assert(d && dend);
    size_t sub = 0;
    for (const char *q = d + 4; q < dend; q++)
        sub += *q == 'Z'; /* every ring is closed */
    size_t rings = 0;
    for (size_t i = 0; i < pl.nrings; i++)
        rings += pl.count[i] >= 3;
    ck_assert_uint_eq(sub, rings);
    free(svg);
    tl_result_free(&r);
    /* the line plot: two paths (curve and legend sample) per curve */
    fx_ascent(&r, 500);
    render_to(&fx_line_fig, &r, NULL, TL_FMT_SVG, "line.svg");
    tpath(path, sizeof path, "line.svg");
    svg = slurp(path, &n);
    svg_strokes(svg, 4, count);
    for (int c = 0; c < 3; c++)
        ck_assert_msg(count[c] == 2, "curve %d: %d stroked paths", c + 1, count[c]);
    ck_assert_int_eq(count[3], 0);
    free(svg);
    tl_result_free(&r);
    tl_polylines_free(&pl);
}
END_TEST

START_TEST(pdf_pages)
{
    tl_result r;
    fx_transfer(&r);
    render_to(&fx_orbit_fig, &r, NULL, TL_FMT_PDF, "orbit.pdf");
    char path[512];
    size_t n;
    tpath(path, sizeof path, "orbit.pdf");
    char *pdf = slurp(path, &n);
    ck_assert(strncmp(pdf, "%PDF-1.", 7) == 0);
    ck_assert(n > 6 && strstr(pdf + n - 7, "%%EOF"));
    int pages = 0;
    for (const char *p = pdf; (p = memchr(p, '/', (size_t)(pdf + n - p))); p++)
        if (strncmp(p, "/Type /Page", 11) == 0 && p[11] != 's')
            pages++;
    ck_assert_int_eq(pages, 1);
    /* no time of the run: cairo would write one as /CreationDate */
    const char *dates[] = {"/CreationDate", "/ModDate", "D:20"};
    for (int k = 0; k < 3; k++)
        for (const char *p = pdf; p + strlen(dates[k]) <= pdf + n; p++)
            ck_assert_msg(memcmp(p, dates[k], strlen(dates[k])) != 0, "the PDF has %s",
                          dates[k]);
    const char *title = "/Title (Two-impulse transfer)";
    int has_title = 0;
    for (const char *p = pdf; p + strlen(title) <= pdf + n && !has_title; p++)
        has_title = memcmp(p, title, strlen(title)) == 0;
    ck_assert(has_title);
    free(pdf);
    tl_result_free(&r);
}
END_TEST

START_TEST(golden_identical_bytes)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result r;
    fx_groundtrack(&r, 301);
    const tl_format fmts[3] = {TL_FMT_PNG, TL_FMT_SVG, TL_FMT_PDF};
    for (int k = 0; k < 3; k++) {
        char a[64], b[64], pa[512], pb[512];
        snprintf(a, sizeof a, "gold-a.%s", tl_format_ext(fmts[k]));
        snprintf(b, sizeof b, "gold-b.%s", tl_format_ext(fmts[k]));
        render_to(&fx_map_fig, &r, &pl, fmts[k], a);
        render_to(&fx_map_fig, &r, &pl, fmts[k], b);
        tpath(pa, sizeof pa, a);
        tpath(pb, sizeof pb, b);
        size_t na, nb;
        char *da = slurp(pa, &na), *db = slurp(pb, &nb);
        ck_assert_msg(na == nb && memcmp(da, db, na) == 0, "%s: two renders differ",
                      tl_format_ext(fmts[k]));
        ck_assert(na > 1000);
        free(da);
        free(db);
    }
    tl_result_free(&r);
    tl_polylines_free(&pl);
}
END_TEST

START_TEST(png_metadata)
{
    tl_result r;
    fx_groundtrack(&r, 301);
    char path[512];
    tpath(path, sizeof path, "meta.png");
    const tl_meta meta[] = {{"problem", "groundtrack"},
                            {"variant", "3"},
                            {"parameters", "i = 51.6 deg, Ω = 30 deg, ϑ"},
                            {"Software", "trajlab 0.1.0"}};
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.meta = meta;
    o.nmeta = 4;
    o.dpi = 300;
    tl_error err = {0};
    ck_assert_msg(tl_render_file(&fx_map_fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    FILE *fp = fopen(path, "rb");
    ck_assert_ptr_nonnull(fp);
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    ck_assert(png && info);
    ck_assert(!setjmp(png_jmpbuf(png)));
    png_init_io(png, fp);
    png_read_info(png, info);
    ck_assert_uint_eq(png_get_image_width(png, info), (unsigned)lround(170 / 25.4 * 300));
    png_textp t;
    int nt = 0;
    png_get_text(png, info, &t, &nt);
    ck_assert_int_eq(nt, 5);
    ck_assert_str_eq(t[0].key, "Title");
    ck_assert_str_eq(t[0].text, "Ground track");
    for (int i = 0; i < 4; i++) {
        ck_assert_str_eq(t[i + 1].key, meta[i].key);
        ck_assert_str_eq(t[i + 1].text, meta[i].value);
    }
    ck_assert_int_eq(t[1].compression, PNG_TEXT_COMPRESSION_NONE); /* tEXt */
    ck_assert_int_eq(t[3].compression, PNG_ITXT_COMPRESSION_NONE); /* UTF-8: iTXt */
    ck_assert(!png_get_valid(png, info, PNG_INFO_tIME));
    png_uint_32 rx, ry;
    int unit;
    ck_assert(png_get_pHYs(png, info, &rx, &ry, &unit));
    ck_assert_uint_eq(rx, (png_uint_32)lround(300 / 0.0254));
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    /* a key libpng would refuse is refused first, with no file */
    const tl_meta badkey[] = {{"", "x"}};
    o.meta = badkey;
    o.nmeta = 1;
    tpath(path, sizeof path, "badmeta.png");
    ck_assert_int_eq(tl_render_file(&fx_map_fig, &r, &o, path, &err), TL_EINVAL);
    ck_assert(!left_behind("badmeta"));
    tl_result_free(&r);
}
END_TEST

/* ---- text ---------------------------------------------------------------- */

/* DejaVu Sans, found through fontconfig, has every glyph we use. */
START_TEST(font_covers_greek_cyrillic)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
    cairo_t *cr = cairo_create(s);
    rd_font(cr, 12);
    const char *txt = "ϑ θ φ λ γ Ω − Долгота, широта, град";
    cairo_glyph_t *g = NULL;
    int ng = 0;
    ck_assert_int_eq(cairo_scaled_font_text_to_glyphs(cairo_get_scaled_font(cr), 0, 0, txt,
                                                      -1, &g, &ng, NULL, NULL, NULL),
                     CAIRO_STATUS_SUCCESS);
    ck_assert_int_gt(ng, 20);
    for (int i = 0; i < ng; i++)
        ck_assert_msg(g[i].index != 0, "glyph %d of \"%s\" is missing", i, txt);
    cairo_glyph_free(g);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}
END_TEST

START_TEST(russian_labels)
{
    tl_figure_def fig = fx_map_fig;
    fig.title = "Трасса спутника";
    fig.xlabel = "долгота λ";
    fig.ylabel = "широта φ";
    tl_result r;
    fx_groundtrack(&r, 301);
    char path[512];
    tpath(path, sizeof path, "ru.png");
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.lang = "ru";
    tl_error err = {0};
    ck_assert_msg(tl_render_file(&fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    tl_render_layout L;
    ck_assert(tl_render_layout_get(&fig, &r, &o, &L, &err) == TL_OK);
    img im;
    img_read(path, &im);
    check_common(&im, &L, 170, 110, 150);
    /* the renderer's own word is Russian too */
    rd_fig f;
    ck_assert(rd_resolve(&fig, &r, &o, &f, &err) == TL_OK);
    int start = 0;
    for (size_t i = 0; i < f.nmarks; i++)
        start |= f.m[i].kind == RD_MARK_START && strcmp(f.m[i].label, "старт") == 0;
    ck_assert(start);
    rd_fig_free(&f);
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* Labels longer than the renderer keeps are cut at a character, never in
 * the middle of one (cairo would refuse the text). */
START_TEST(long_labels)
{
    char title[1200] = "", label[400] = "";
    for (int i = 0; i < 150; i++)
        strcat(title, "ж");
    strcat(label, "x");
    for (int i = 0; i < 120; i++)
        strcat(label, "λ");
    tl_figure_def fig = fx_sine_fig;
    fig.title = title;
    fig.xlabel = label;
    tl_result r;
    fx_sine(&r, 100);
    char path[512];
    tpath(path, sizeof path, "long.png");
    tl_error err = {0};
    ck_assert_msg(tl_render_file(&fig, &r, NULL, path, &err) == TL_OK, "%s", err.msg);
    tpath(path, sizeof path, "long.svg");
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.format = TL_FMT_SVG;
    ck_assert_msg(tl_render_file(&fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    tl_result_free(&r);
}
END_TEST

/* A caption follows the title ("Sine, variant 7, ..."): the whole of it
 * in the PNG's Title metadata; on the figure a long one is cut with "…" so
 * that the title box stays inside the figure, and a short one is drawn
 * whole, centred as a plain title is. */
START_TEST(caption_in_title)
{
    tl_result r;
    fx_sine(&r, 100);
    tl_render_opts o;
    tl_render_opts_default(&o);
    tl_error err = {0};
    tl_render_layout plain, capt, longer;
    ck_assert(tl_render_layout_get(&fx_sine_fig, &r, &o, &plain, &err) == TL_OK);
    o.caption = "variant 7";
    ck_assert(tl_render_layout_get(&fx_sine_fig, &r, &o, &capt, &err) == TL_OK);
    ck_assert_msg(capt.title[2] > plain.title[2] + 10, "title %g px wide, without caption %g",
                  capt.title[2], plain.title[2]);
    rd_fig f;
    ck_assert(rd_resolve(&fx_sine_fig, &r, &o, &f, &err) == TL_OK);
    ck_assert_str_eq(f.title, "Sine, variant 7");
    rd_fig_free(&f);
    char cap[1024] = "variant 7"; /* 9 + 40 x 18 bytes */
    for (int i = 0; i < 40; i++)
        strcat(cap, ", ω = 45 град");
    o.caption = cap;
    ck_assert(tl_render_layout_get(&fx_sine_fig, &r, &o, &longer, &err) == TL_OK);
    ck_assert_msg(longer.title[0] >= 0 && longer.title[0] + longer.title[2] <= longer.width_px,
                  "title box %g + %g outside 0..%d", longer.title[0], longer.title[2],
                  longer.width_px);
    ck_assert_msg(longer.title[2] > 0.8 * longer.width_px, "cut too short: %g of %d px",
                  longer.title[2], longer.width_px);
    char path[512];
    tpath(path, sizeof path, "caption.png");
    ck_assert_msg(tl_render_file(&fx_sine_fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    /* the metadata keeps the caption (as much as the title holds) */
    FILE *fp = fopen(path, "rb");
    ck_assert_ptr_nonnull(fp);
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    int found = 0;
    for (size_t i = 0; i + 30 < n && !found; i++)
        found = memcmp(buf + i, "Sine, variant 7, ω = 45 град, ω", 30) == 0;
    ck_assert_msg(found, "the PNG's Title does not hold the caption");
    tl_result_free(&r);
}
END_TEST

/* ---- the braille preview -------------------------------------------------- */

/* The dots a sine sets, from the mapping in render.h, and the cells. */
static void sine_expected(int cols, int rows, int utf8, char **lines)
{
    size_t n = 2000;
    int W = 2 * cols, H = 4 * rows;
    unsigned char *dot = calloc((size_t)(W * H), 1);
    double ymin = INFINITY, ymax = -INFINITY, xmax = 2 * FX_PI * (double)(n - 1) / (double)(n - 1);
    for (size_t i = 0; i < n; i++) {
        double y = sin(2 * FX_PI * (double)i / (double)(n - 1));
        ymin = fmin(ymin, y);
        ymax = fmax(ymax, y);
    }
    for (size_t i = 0; i < n; i++) {
        /* consecutive samples are less than a dot apart: the line between
         * them adds no dot of its own */
        double x = 2 * FX_PI * (double)i / (double)(n - 1), y = sin(x);
        long di = lround((x - 0) / (xmax - 0) * (W - 1));
        long dj = lround((ymax - y) / (ymax - ymin) * (H - 1));
        dot[dj * W + di] = 1;
    }
    dots_to_cells(dot, cols, rows, utf8, lines);
    free(dot);
}

static void check_sine_preview(int utf8)
{
    const int cols = 40, rows = 10;
    tl_result r;
    fx_sine(&r, 2000);
    tl_error err = {0};
    char *txt = tl_render_preview(&fx_sine_fig, &r, cols, rows, utf8, &err);
    ck_assert_msg(txt != NULL, "%s", err.msg);
    char *lines[10];
    for (int i = 0; i < rows; i++)
        lines[i] = malloc((size_t)cols * 3 + 1);
    sine_expected(cols, rows, utf8, lines);
    /* line 0: the title; then the rows after a gutter "%*s " of the y
     * range's width; then the x range */
    char *save = NULL, *line = strtok_r(txt, "\n", &save);
    ck_assert_str_eq(line, "Sine: y");
    check_preview_rows(&save, rows, " 1 ", "-1 ", "   ", lines);
    line = strtok_r(NULL, "\n", &save);
    ck_assert_ptr_nonnull(line);
    ck_assert_msg(strncmp(line, "   0 ", 5) == 0 && strstr(line, "6.283") &&
                      strstr(line, utf8 ? "x, rad" : "x, rad"),
                  "x range line: \"%s\"", line);
    ck_assert_ptr_null(strtok_r(NULL, "\n", &save));
    for (int i = 0; i < rows; i++)
        free(lines[i]);
    free(txt);
    tl_result_free(&r);
}

START_TEST(preview_sine_braille)
{
    check_sine_preview(1);
}
END_TEST

START_TEST(preview_sine_ascii)
{
    check_sine_preview(0);
    /* ASCII only, whatever the labels hold */
    tl_result r;
    fx_groundtrack(&r, 301);
    tl_error err = {0};
    char *txt = tl_render_preview(&fx_map_fig, &r, 30, 8, 0, &err);
    ck_assert_ptr_nonnull(txt);
    for (const unsigned char *p = (const unsigned char *)txt; *p; p++)
        ck_assert_msg(*p < 0x80, "byte 0x%02x in an ASCII preview", *p);
    free(txt);
    ck_assert_ptr_null(tl_render_preview(&fx_map_fig, &r, 1, 8, 1, &err));
    ck_assert_int_eq(err.code, TL_EINVAL);
    tl_result_free(&r);
}
END_TEST

/* ---- bad requests ----------------------------------------------------------- */

static void expect_bad(const tl_figure_def *fig, const tl_result *r,
                       const tl_render_opts *o, const char *name, const char *words)
{
    tl_error err = {0};
    expect_refused(fig, r, o, name, words, &err);
}

START_TEST(bad_requests)
{
    tl_error err = {0};
    tl_format f = TL_FMT_PNG;
    ck_assert_int_eq(tl_format_parse("gif", &f, &err), TL_EINVAL);
    ck_assert(strstr(err.msg, "gif") && strstr(err.msg, "png, svg or pdf"));
    ck_assert_int_eq(tl_format_parse("SVG", &f, &err), TL_OK);
    ck_assert_int_eq(f, TL_FMT_SVG);
    ck_assert_int_eq(tl_format_parse("pdf", &f, &err), TL_OK);
    ck_assert_int_eq(f, TL_FMT_PDF);

    tl_result r;
    fx_groundtrack(&r, 301);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.format = (tl_format)7;
    expect_bad(&fx_map_fig, &r, &o, "bad-format", "format");
    tl_render_opts_default(&o);
    o.width_mm = 0;
    expect_bad(&fx_map_fig, &r, &o, "bad-zero", "positive");
    tl_render_opts_default(&o);
    o.dpi = -1;
    expect_bad(&fx_map_fig, &r, &o, "bad-dpi", "positive");
    tl_render_opts_default(&o);
    o.height_mm = 1;
    expect_bad(&fx_map_fig, &r, &o, "bad-tiny", "pixels");

    tl_figure_def fig = fx_map_fig;
    fig.curves[0].series = "nope";
    expect_bad(&fig, &r, NULL, "bad-series", "no series 'nope'");
    fig = fx_map_fig;
    fig.curves[0].y = "height";
    expect_bad(&fig, &r, NULL, "bad-column", "no column 'height'");
    fig = fx_map_fig;
    fig.group_by = "orbit";
    expect_bad(&fig, &r, NULL, "bad-group", "'orbit'");
    fig = fx_map_fig;
    fig.ncurves = 0;
    expect_bad(&fig, &r, NULL, "bad-nocurves", "curves");
    fig = fx_map_fig;
    fig.nmarks = 1;
    fig.marks[0].summary = "t_missing";
    expect_bad(&fig, &r, NULL, "bad-mark", "t_missing");
    fig = fx_map_fig;
    fig.kind = TL_FIG_BARS;
    expect_bad(&fig, &r, NULL, "bad-kind", "kind");
    expect_bad(NULL, &r, NULL, "bad-null", "no figure");
    tl_result_free(&r);

    /* an empty series */
    tl_result_init(&r);
    tl_result_add_series(&r, tl_series_new("track", fx_track_cols, 4));
    expect_bad(&fx_map_fig, &r, NULL, "bad-empty", "empty");
    tl_result_free(&r);
    /* all NaN */
    tl_result_init(&r);
    tl_series *s = tl_series_new("track", fx_track_cols, 4);
    for (int i = 0; i < 10; i++) {
        double row[4] = {i, NAN, NAN, 1};
        tl_series_append(s, row);
    }
    tl_result_add_series(&r, s);
    expect_bad(&fx_map_fig, &r, NULL, "bad-nan", "no finite points");
    ck_assert_ptr_null(tl_render_preview(&fx_map_fig, &r, 40, 10, 1, &err));
    ck_assert_int_eq(err.code, TL_EINVAL);
    tl_result_free(&r);

    /* a directory that does not exist: an error, nothing written */
    fx_groundtrack(&r, 31);
    char path[512];
    tpath(path, sizeof path, "no-such-dir/map.png");
    ck_assert_int_eq(tl_render_file(&fx_map_fig, &r, NULL, path, &err), TL_ESOLVER);
    ck_assert(strstr(err.msg, "no-such-dir"));
    tl_result_free(&r);
}
END_TEST

/* Some NaN points are gaps, not errors. */
START_TEST(nan_gaps)
{
    tl_result r;
    fx_sine(&r, 200);
    tl_series *s = r.series[0];
    for (size_t i = 90; i < 110; i++)
        s->data[i * 2 + 1] = NAN;
    img im;
    tl_render_layout L;
    render_png(&fx_sine_fig, &r, NULL, "gap.png", &im, &L);
    double rgb[3], px, py;
    color_of(0, rgb);
    tl_render_project(&L, tl_series_shown(s, 80, 0), tl_series_shown(s, 80, 1), 0, &px, &py);
    ck_assert(near_color(&im, px, py, rgb, 2, 40));
    /* nothing drawn across the gap, at y = 0 near x = pi */
    tl_render_project(&L, FX_PI, 0, 0, &px, &py);
    ck_assert(!near_color(&im, px, py, rgb, 3, 60));
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* ---- outlines ---------------------------------------------------------------- */

START_TEST(polylines_parse)
{
    const char *txt = "# a comment\n# another\n10.5 20.25\n-11 -21.125\n12e0 2.2E1\n\n\n"
                      "  -180.000 -90.000\r\n180 90\n";
    tl_polylines pl;
    tl_error err = {0};
    ck_assert_msg(tl_polylines_parse(txt, strlen(txt), &pl, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(pl.nrings, 2);
    ck_assert_uint_eq(pl.npoints, 5);
    ck_assert_uint_eq(pl.count[0], 3);
    ck_assert_uint_eq(pl.start[1], 3);
    TL_ASSERT_NEAR(pl.lon[0], 10.5, 0);
    TL_ASSERT_NEAR(pl.lat[1], -21.125, 0);
    TL_ASSERT_NEAR(pl.lon[2], 12, 0);
    TL_ASSERT_NEAR(pl.lat[2], 22, 0);
    TL_ASSERT_NEAR(pl.lon[3], -180, 0);
    TL_ASSERT_NEAR(pl.lat[4], 90, 0);
    tl_polylines_free(&pl);

    const char *bad[] = {"1 2\n3\n", "1 2\n1,5 2\n", "1 2 3\n", "200 0\n", "0 -91\n", "# only\n", "x y\n"};
    const char *why[] = {"line 2", "line 2", "line 1", "outside", "outside", "no points", "line 1"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(tl_polylines_parse(bad[i], strlen(bad[i]), &pl, &err), TL_EINVAL);
        ck_assert_msg(strstr(err.msg, why[i]), "\"%s\": \"%s\"", bad[i], err.msg);
        ck_assert_uint_eq(pl.npoints, 0);
        ck_assert_ptr_null(pl.lon);
    }
    /* the shipped file: 287 rings, 10582 points (its header says so) */
    coast_load(NULL, &pl);
    ck_assert_uint_eq(pl.nrings, 287);
    ck_assert_uint_eq(pl.npoints, 10582);
    tl_polylines_free(&pl);
    ck_assert_int_eq(tl_polylines_load("/nonexistent/coast.txt", &pl, &err), TL_EINVAL);
    ck_assert(strstr(err.msg, "/nonexistent/coast.txt"));
}
END_TEST

static Suite *render_suite(void)
{
    Suite *s = suite_create("render");
    TCase *k = tcase_create("kinds");
    tcase_set_timeout(k, 60);
    /* after every test (in Check's child process too): fonts and cairo's
     * caches are let go, so leak checkers see nothing of them */
    tcase_add_checked_fixture(k, NULL, tl_render_shutdown);
    tcase_add_test(k, map_groundtrack);
    tcase_add_test(k, map_wrap_breaks);
    tcase_add_test(k, map_heat);
    tcase_add_test(k, line_plot);
    tcase_add_test(k, step_plot);
    tcase_add_test(k, orbit_sketch);
    tcase_add_test(k, phase_plane);
    tcase_add_test(k, ticks_nice_no_overlap);
    tcase_add_test(k, nan_gaps);
    suite_add_tcase(s, k);
    TCase *f = tcase_create("files");
    tcase_set_timeout(f, 60);
    tcase_add_checked_fixture(f, NULL, tl_render_shutdown);
    tcase_add_test(f, svg_paths);
    tcase_add_test(f, pdf_pages);
    tcase_add_test(f, golden_identical_bytes);
    tcase_add_test(f, png_metadata);
    tcase_add_test(f, bad_requests);
    suite_add_tcase(s, f);
    TCase *t = tcase_create("text");
    tcase_set_timeout(t, 60);
    tcase_add_checked_fixture(t, NULL, tl_render_shutdown);
    tcase_add_test(t, font_covers_greek_cyrillic);
    tcase_add_test(t, russian_labels);
    tcase_add_test(t, long_labels);
    tcase_add_test(t, preview_sine_braille);
    tcase_add_test(t, preview_sine_ascii);
    tcase_add_test(t, caption_in_title);
    tcase_add_test(t, polylines_parse);
    suite_add_tcase(s, t);
    return s;
}

int main(void)
{
    return render_test_main("/tmp/test_render.XXXXXX", render_suite);
}
