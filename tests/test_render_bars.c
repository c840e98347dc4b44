/* trajlab: tests of grouped bar charts (TL_FIG_BARS) in src/render/.
 *
 * A known result (3 categories, 4 quantities, one negative value, one NaN)
 * is rendered to PNG and read back with libpng; where every bar must be
 * comes from the rule in render.h (tl_render_bar_rect's comment) and
 * tl_render_project, not from a stored picture. The SVG is read as text;
 * the preview is compared with the grid the documented dot rule gives. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_tap.h"
#include "render/render_impl.h" /* white box: ticks, category names */
#include "render_fixtures.h"
#include "render_test_util.h"

#define NQ 4 /* quantities (curves) of fx_bars_fig */
#define NK 3 /* categories */

/* ---- reading PNGs back ------------------------------------------------- */

/* Pixels darker than maxlum in the pixel rectangle [x0, x1] x [y0, y1]. */
static long dark_in(const img *im, double x0, double y0, double x1, double y1, double maxlum)
{
    long n = 0;
    for (int y = (int)floor(y0); y <= (int)ceil(y1); y++)
        for (int x = (int)floor(x0); x <= (int)ceil(x1); x++)
            if (x >= 0 && y >= 0 && x < im->w && y < im->h && lum(pix(im, x, y)) <= maxlum)
                n++;
    return n;
}

/* Horizontal extent (pixels from the leftmost to the rightmost) of the
 * dark pixels in a rectangle; 0 when there are none. */
static int dark_extent(const img *im, double x0, double y0, double x1, double y1)
{
    int lo = -1, hi = -1;
    for (int y = (int)floor(y0); y <= (int)ceil(y1); y++)
        for (int x = (int)floor(x0); x <= (int)ceil(x1); x++)
            if (x >= 0 && y >= 0 && x < im->w && y < im->h && lum(pix(im, x, y)) < 128) {
                lo = lo < 0 || x < lo ? x : lo;
                hi = x > hi ? x : hi;
            }
    return lo < 0 ? 0 : hi - lo + 1;
}

/* ---- the bars as the rule in render.h puts them -------------------------- */

typedef struct want_bar {
    int finite;
    double v;
    double x0, x1;  /* pixel columns of the left and right edges */
    double yz, yv;  /* pixel rows of y = 0 and y = v */
    double box[4];  /* {x, y, w, h} */
} want_bar;

static want_bar bar_rule(const tl_render_layout *L, size_t n, size_t i, int k, double v)
{
    want_bar b;
    memset(&b, 0, sizeof b);
    b.v = v;
    b.finite = isfinite(v);
    double e0 = k - 0.4 + 0.8 * (double)i / (double)n;
    double e1 = k - 0.4 + 0.8 * (double)(i + 1) / (double)n;
    tl_render_project(L, e0, 0, 0, &b.x0, &b.yz);
    tl_render_project(L, e1, isfinite(v) ? v : 0, 0, &b.x1, &b.yv);
    b.box[0] = b.x0;
    b.box[1] = fmin(b.yz, b.yv);
    b.box[2] = b.x1 - b.x0;
    b.box[3] = fabs(b.yv - b.yz);
    return b;
}

static int boxes_meet(const double a[4], const double b[4], double m)
{
    return !(a[0] + a[2] + m < b[0] || b[0] + b[2] + m < a[0] || a[1] + a[3] + m < b[1] ||
             b[1] + b[3] + m < a[1]);
}

/* The run of pixels of colour rgb through (x, y), along x (dir 0) or y
 * (dir 1): its first and last pixel. */
static void color_run(const img *im, int x, int y, int dir, const double rgb[3], int *lo,
                      int *hi)
{
    int a = dir ? y : x, b = a;
    int lim = dir ? im->h : im->w;
    while (a - 1 >= 0 && cdist(dir ? pix(im, x, a - 1) : pix(im, a - 1, y), rgb) <= 2)
        a--;
    while (b + 1 < lim && cdist(dir ? pix(im, x, b + 1) : pix(im, b + 1, y), rgb) <= 2)
        b++;
    *lo = a;
    *hi = b;
}

/* Renders fig to <name>.png at the default size (170 x 110 mm, 150 dpi). */
static void render_png(const tl_figure_def *fig, const tl_result *res, const char *name,
                       img *im, tl_render_layout *L)
{
    render_read(fig, res, NULL, name, im, L);
    ck_assert_int_eq(im->w, (int)lround(170 / 25.4 * 150));
    ck_assert_int_eq(im->h, (int)lround(110 / 25.4 * 150));
    ck_assert_int_eq(im->w, L->width_px);
    ck_assert_int_eq(im->h, L->height_px);
}

/* The white-box layout (ticks) of a figure at the default size. */
static void white_layout(const tl_figure_def *fig, const tl_result *res, rd_fig *f,
                         rd_layout *RL)
{
    tl_render_opts o;
    tl_render_opts_default(&o);
    tl_error err = {0};
    ck_assert_msg(rd_resolve(fig, res, &o, f, &err) == TL_OK, "%s", err.msg);
    ck_assert_msg(rd_layout_make(f, &o, RL, &err) == TL_OK, "%s", err.msg);
}

/* Outside the plot area and the legend no pixel is coloured. */
static void check_no_colour_outside(const img *im, const tl_render_layout *L)
{
    const double *skip[] = {L->plot, L->legend};
    long fx, fy;
    long coloured = coloured_outside(im, skip, 2, &fx, &fy);
    ck_assert_msg(coloured == 0, "%ld coloured pixels outside the plot, first at (%ld, %ld)",
                  coloured, fx, fy);
}

/* ---- the figure ---------------------------------------------------------- */

START_TEST(bars_png)
{
    tl_result r;
    fx_bars(&r);
    img im;
    tl_render_layout L;
    render_png(&fx_bars_fig, &r, "bars.png", &im, &L);
    /* x in category units: groups at 1, 2, 3 */
    TL_ASSERT_NEAR(L.xmin, 0.5, 0);
    TL_ASSERT_NEAR(L.xmax, 3.5, 0);
    /* y: from below the negative bar (-600) to above the highest (7800),
     * with some room but not much */
    ck_assert_msg(L.ymin < -600 && L.ymin >= -600 - 0.1 * 8400, "ymin %g", L.ymin);
    ck_assert_msg(L.ymax > 7800 && L.ymax <= 7800 + 0.1 * 8400, "ymax %g", L.ymax);

    want_bar wb[NQ][NK];
    for (size_t q = 0; q < NQ; q++)
        for (int k = 1; k <= NK; k++) {
            want_bar *b = &wb[q][k - 1];
            *b = bar_rule(&L, NQ, q, k, fx_bar_value((int)q, k));
            double got[4] = {-1, -1, -1, -1};
            int rc = tl_render_bar_rect(&L, &fx_bars_fig, q, k, b->v, got);
            if (!b->finite) {
                ck_assert_int_eq(rc, -1);
                ck_assert(got[0] == -1 && got[3] == -1); /* untouched */
                continue;
            }
            ck_assert_int_eq(rc, 0);
            for (int e = 0; e < 4; e++)
                TL_ASSERT_NEAR(got[e], b->box[e], 1e-9);
        }

    for (size_t q = 0; q < NQ; q++) {
        double rgb[3];
        tl_render_color((int)q, rgb);
        for (int k = 1; k <= NK; k++) {
            const want_bar *b = &wb[q][k - 1];
            if (!b->finite) {
                /* no bar: not a pixel of its colour in its slot */
                long seen = 0;
                for (int y = (int)L.plot[1]; y < L.plot[1] + L.plot[3]; y++)
                    for (int x = (int)ceil(b->x0) + 1; x < b->x1 - 1; x++)
                        seen += cdist(pix(&im, x, y), rgb) < 60;
                ck_assert_msg(seen == 0, "curve %zu, category %d (NaN): %ld pixels of its "
                              "colour in its slot", q + 1, k, seen);
                continue;
            }
            /* every interior pixel (2 px in from the edges) has the colour */
            ck_assert_msg(b->box[2] > 8 && b->box[3] > 8, "curve %zu, category %d: bar of "
                          "%g x %g px is too small to test", q + 1, k, b->box[2], b->box[3]);
            long bad = 0, all = 0;
            for (int y = (int)ceil(b->box[1] + 2); y <= b->box[1] + b->box[3] - 2; y++)
                for (int x = (int)ceil(b->box[0] + 2); x <= b->box[0] + b->box[2] - 2; x++) {
                    all++;
                    bad += cdist(pix(&im, x, y), rgb) > 2;
                }
            ck_assert_msg(all > 0 && bad == 0, "curve %zu, category %d: %ld of %ld interior "
                          "pixels are not its colour", q + 1, k, bad, all);
            /* its edges where the rule puts them (2 px): the value's edge
             * at the projected value, the other at y = 0 */
            int cx = (int)lround((b->x0 + b->x1) / 2), cy = (int)lround(b->box[1] + b->box[3] / 2);
            int top, bottom, left, right;
            color_run(&im, cx, cy, 1, rgb, &top, &bottom);
            color_run(&im, cx, cy, 0, rgb, &left, &right);
            double want_top = b->v > 0 ? b->yv : b->yz, want_bot = b->v > 0 ? b->yz : b->yv;
            ck_assert_msg(fabs(top - want_top) <= 2,
                          "curve %zu, category %d (v = %g): top edge at row %d, wanted %.1f",
                          q + 1, k, b->v, top, want_top);
            ck_assert_msg(fabs(bottom + 1 - want_bot) <= 2,
                          "curve %zu, category %d (v = %g): bottom edge at row %d, wanted %.1f",
                          q + 1, k, b->v, bottom + 1, want_bot);
            ck_assert_msg(fabs(left - b->x0) <= 2 && fabs(right + 1 - b->x1) <= 2,
                          "curve %zu, category %d: columns %d..%d, wanted %.1f..%.1f", q + 1,
                          k, left, right + 1, b->x0, b->x1);
        }
    }

    /* the legend: outside every bar, with every curve's colour */
    ck_assert(L.legend[2] > 0 && L.legend[3] > 0);
    for (size_t q = 0; q < NQ; q++) {
        for (int k = 1; k <= NK; k++)
            if (wb[q][k - 1].finite)
                ck_assert_msg(!boxes_meet(L.legend, wb[q][k - 1].box, 1),
                              "the legend [%.1f %.1f %.1f %.1f] covers the bar of curve %zu, "
                              "category %d", L.legend[0], L.legend[1], L.legend[2],
                              L.legend[3], q + 1, k);
        double rgb[3];
        tl_render_color((int)q, rgb);
        long found = 0;
        for (int y = (int)L.legend[1]; y < L.legend[1] + L.legend[3]; y++)
            for (int x = (int)L.legend[0]; x < L.legend[0] + L.legend[2]; x++)
                found += cdist(pix(&im, x, y), rgb) <= 2;
        ck_assert_msg(found >= 20, "the legend has %ld pixels of curve %zu's colour", found,
                      q + 1);
    }
    check_no_colour_outside(&im, &L);

    /* text: title, axis labels, a category name under each group, a
     * label at each y tick; the ticks are 1-2-5 with one at 0 */
    const double *boxes[] = {L.title, L.xlabel, L.ylabel};
    const char *names[] = {"title", "x label", "y label"};
    for (int i = 0; i < 3; i++) {
        ck_assert_msg(boxes[i][2] > 0 && boxes[i][3] > 0, "no %s box", names[i]);
        long d = dark_in(&im, boxes[i][0], boxes[i][1], boxes[i][0] + boxes[i][2],
                         boxes[i][1] + boxes[i][3], 128);
        ck_assert_msg(d >= 20, "%s box: %ld dark pixels", names[i], d);
    }
    rd_fig f;
    rd_layout RL;
    white_layout(&fx_bars_fig, &r, &f, &RL);
    double u = 150 / 72.0, below = L.plot[1] + L.plot[3];
    for (int k = 1; k <= NK; k++) {
        double px, py;
        tl_render_project(&L, k, 0, 0, &px, &py);
        long d = dark_in(&im, px - 30 * u, below + 4 * u, px + 30 * u, below + 14 * u, 128);
        ck_assert_msg(d >= 15, "category %d: %ld dark pixels under its group", k, d);
    }
    double m = RL.y.step / pow(10, floor(log10(RL.y.step) + 1e-12));
    ck_assert_msg(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9,
                  "y step %g is not 1-2-5", RL.y.step);
    int zero = 0;
    for (size_t i = 0; i < RL.y.nt; i++) {
        double px, py;
        zero |= RL.y.t[i] == 0;
        TL_ASSERT_NEAR(RL.y.t[i] / RL.y.step, round(RL.y.t[i] / RL.y.step), 1e-9);
        tl_render_project(&L, 0, RL.y.t[i], 0, &px, &py);
        long d = dark_in(&im, L.plot[0] - 45 * u, py - 4 * u, L.plot[0] - 5 * u, py + 4 * u, 128);
        ck_assert_msg(d >= 8, "y tick %g: %ld dark pixels beside it", RL.y.t[i], d);
    }
    ck_assert_msg(zero && RL.y.nt >= 3, "%zu y ticks, 0 among them: %d", RL.y.nt, zero);
    /* below 0 the axis ends at a tick under the negative bar */
    ck_assert_msg(RL.y.t[0] < -600, "lowest y tick %g", RL.y.t[0]);
    TL_ASSERT_NEAR(L.ymin, RL.y.t[0], 1e-9);
    rd_fig_free(&f);

    /* the zero line, across the gaps between the groups */
    for (double x = 0.55; x < 3.5; x += 0.5) {
        if (fabs(x - round(x)) < 0.45)
            continue; /* inside a group */
        double px, py;
        tl_render_project(&L, x, 0, 0, &px, &py);
        ck_assert_msg(dark_in(&im, px, py - 1, px, py + 1, 60) > 0, "no zero line at x = %g", x);
    }
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* Category names are drawn when the figure has them, numbers otherwise. */
START_TEST(bars_category_names)
{
    tl_result r;
    fx_bars(&r);
    tl_figure_def plain = fx_bars_fig;
    memset(plain.categories, 0, sizeof plain.categories);
    img a, b;
    tl_render_layout La, Lb;
    render_png(&fx_bars_fig, &r, "bars-named.png", &a, &La);
    render_png(&plain, &r, "bars-plain.png", &b, &Lb);
    rd_fig f;
    rd_layout RL;
    white_layout(&plain, &r, &f, &RL);
    ck_assert_str_eq(f.cat[0], "1");
    ck_assert_str_eq(f.cat[2], "3");
    rd_fig_free(&f);
    white_layout(&fx_bars_fig, &r, &f, &RL);
    ck_assert_str_eq(f.cat[0], "stage 1");
    ck_assert_str_eq(f.cat[2], "both");
    ck_assert_str_eq(f.cat[3], "4"); /* past the names: the number */
    rd_fig_free(&f);
    /* "stage 1" is drawn much wider than "1" */
    double u = 150 / 72.0;
    for (int k = 1; k <= 2; k++) {
        double pa, pb, py;
        tl_render_project(&La, k, 0, 0, &pa, &py);
        tl_render_project(&Lb, k, 0, 0, &pb, &py);
        double ya = La.plot[1] + La.plot[3], yb = Lb.plot[1] + Lb.plot[3];
        int wa = dark_extent(&a, pa - 40 * u, ya + 5 * u, pa + 40 * u, ya + 14 * u);
        int wb = dark_extent(&b, pb - 40 * u, yb + 5 * u, pb + 40 * u, yb + 14 * u);
        ck_assert_msg(wb > 2 && wa > 3 * wb, "category %d: label %d px wide with its name, "
                      "%d px as a number", k, wa, wb);
    }
    free(a.px);
    free(b.px);
    tl_result_free(&r);
}
END_TEST

/* All values >= 0: the axis starts at 0 exactly, with a tick there; a bar
 * of 0 draws nothing; rows need not be in order and categories may be
 * missing (an empty, labelled group); a row without a category is no bar. */
START_TEST(bars_positive_sparse)
{
    static const tl_column cols[] = {{"k", "case", "", 1.0},
                                     {"a", "a", "s", 1.0},
                                     {"b", "b", "s", 1.0}};
    static const tl_figure_def fig = {.id = "pos", .title = "Positive", .kind = TL_FIG_BARS,
                                      .xlabel = "case", .ylabel = "time", .ncurves = 2,
                                      .curves = {{"s", "k", "a", "a", 0},
                                                 {"s", "k", "b", "b", 0}}};
    tl_result r;
    tl_result_init(&r);
    tl_series *s = tl_series_new("s", cols, 3);
    const double rows[3][3] = {{3, 40, 0}, {NAN, 900, 900}, {1, 25, 35}};
    for (int i = 0; i < 3; i++)
        tl_series_append(s, rows[i]);
    tl_result_add_series(&r, s);
    img im;
    tl_render_layout L;
    render_png(&fig, &r, "bars-pos.png", &im, &L);
    TL_ASSERT_NEAR(L.xmin, 0.5, 0);
    TL_ASSERT_NEAR(L.xmax, 3.5, 0);
    TL_ASSERT_NEAR(L.ymin, 0, 0);
    ck_assert_msg(L.ymax > 40 && L.ymax < 45, "ymax %g (the NaN row's 900 is no bar)", L.ymax);
    rd_fig f;
    rd_layout RL;
    white_layout(&fig, &r, &f, &RL);
    ck_assert_uint_eq(RL.x.nt, 3);
    for (int k = 1; k <= 3; k++)
        TL_ASSERT_NEAR(RL.x.t[k - 1], k, 0);
    TL_ASSERT_NEAR(RL.y.t[0], 0, 0);
    rd_fig_free(&f);
    /* bars: (a, 1) = 25, (b, 1) = 35, (a, 3) = 40; (b, 3) = 0: nothing */
    const struct {
        size_t i;
        int k;
        double v;
    } bars[] = {{0, 1, 25}, {1, 1, 35}, {0, 3, 40}, {1, 3, 0}};
    for (size_t n = 0; n < 4; n++) {
        want_bar b = bar_rule(&L, 2, bars[n].i, bars[n].k, bars[n].v);
        double rgb[3];
        tl_render_color((int)bars[n].i, rgb);
        long in = 0, all = 0;
        for (int y = (int)L.plot[1] + 2; y < L.plot[1] + L.plot[3] - 2; y++)
            for (int x = (int)ceil(b.x0 + 2); x <= b.x1 - 2; x++) {
                int inside = y >= b.box[1] + 2 && y <= b.box[1] + b.box[3] - 2;
                all += inside;
                in += inside && cdist(pix(&im, x, y), rgb) <= 2;
                if (!inside && y < b.box[1] - 2 && !in_box(L.legend, x, y, 1))
                    ck_assert_msg(cdist(pix(&im, x, y), rgb) > 60,
                                  "bar %zu: its colour above its top at (%d, %d)", n, x, y);
            }
        ck_assert_msg(in == all, "bar %zu (v = %g): %ld of %ld interior pixels coloured", n,
                      bars[n].v, in, all);
    }
    /* the empty group 2 is labelled */
    double px, py, u = 150 / 72.0, below = L.plot[1] + L.plot[3];
    tl_render_project(&L, 2, 0, 0, &px, &py);
    ck_assert(dark_in(&im, px - 10 * u, below + 4 * u, px + 10 * u, below + 14 * u, 128) >= 10);
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* ---- files ------------------------------------------------------------ */

/* Filled paths of palette colour c in an SVG written by cairo. */
static int svg_fills(const char *svg, int c, int stroke)
{
    double want[3];
    tl_render_color(c, want);
    const char *key = stroke ? "stroke:rgb(" : "fill:rgb(";
    int n = 0;
    for (const char *p = strstr(svg, "<path"); p; p = strstr(p + 5, "<path")) {
        const char *end = strchr(p, '>');
        const char *st = strstr(p, key);
        double v[3];
        if (!st || (end && st > end))
            continue;
        if (sscanf(st + strlen(key), "%lf%%,%lf%%,%lf%%", &v[0], &v[1], &v[2]) != 3)
            continue;
        n += fabs(v[0] / 100 - want[0]) < 0.005 && fabs(v[1] / 100 - want[1]) < 0.005 &&
             fabs(v[2] / 100 - want[2]) < 0.005;
    }
    return n;
}

START_TEST(bars_svg_pdf)
{
    tl_result r;
    fx_bars(&r);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.format = TL_FMT_SVG;
    char path[512];
    tpath(path, sizeof path, "bars.svg");
    tl_error err = {0};
    ck_assert_msg(tl_render_file(&fx_bars_fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    size_t len;
    char *svg = slurp(path, &len);
    /* one filled path per finite bar, one for its legend swatch; no
     * strokes in the curves' colours */
    for (int q = 0; q < NQ; q++) {
        int bars = 0;
        for (int k = 1; k <= NK; k++)
            bars += isfinite(fx_bar_value(q, k));
        ck_assert_int_eq(svg_fills(svg, q, 0), bars + 1);
        ck_assert_int_eq(svg_fills(svg, q, 1), 0);
    }
    free(svg);
    o.format = TL_FMT_PDF;
    tpath(path, sizeof path, "bars.pdf");
    ck_assert_msg(tl_render_file(&fx_bars_fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    char *pdf = slurp(path, &len);
    ck_assert(len > 1000 && strncmp(pdf, "%PDF-1.", 7) == 0);
    ck_assert_ptr_nonnull(strstr(pdf + len - 8, "%%EOF"));
    free(pdf);
    tl_result_free(&r);
}
END_TEST

/* ---- the preview --------------------------------------------------------- */

/* The dots and lines the rule in render.h gives for fx_bars. */
static void bars_expected(int cols, int rows, int utf8, char **lines, char *last)
{
    int W = 2 * cols, H = 4 * rows;
    unsigned char *dot = calloc((size_t)(W * H), 1);
    ck_assert_ptr_nonnull(dot);
    double xmin = 0.5, xmax = 3.5, ymin = -600, ymax = 7800;
#define DI(x) lround(((x) - xmin) / (xmax - xmin) * (W - 1))
#define DJ(y) lround((ymax - (y)) / (ymax - ymin) * (H - 1))
    for (int q = 0; q < NQ; q++)
        for (int k = 1; k <= NK; k++) {
            double v = fx_bar_value(q, k);
            if (!isfinite(v))
                continue;
            long i0 = DI(k - 0.4 + 0.8 * q / NQ), i1 = DI(k - 0.4 + 0.8 * (q + 1) / NQ);
            long j0 = DJ(0.0), j1 = DJ(v);
            long jlo = j0 < j1 ? j0 : j1, jhi = j0 < j1 ? j1 : j0;
            for (long i = i0; i < i1 || i == i0; i++)
                for (long j = jlo; j <= jhi; j++)
                    dot[j * W + i] = 1;
        }
    dots_to_cells(dot, cols, rows, utf8, lines);
    /* the names: "stage 1", "stage 2", "both", each centred on the cell
     * of its group's centre; the gutter is 4 wide ("7800", "-600") */
    static const char *nm[3] = {"stage 1", "stage 2", "both"};
    int at = 0;
    strcpy(last, "     ");
    for (int k = 1; k <= NK; k++) {
        int len = (int)strlen(nm[k - 1]);
        int start = (int)(DI((double)k) / 2) - len / 2;
        if (k > 1 && start < at + 1)
            start = at + 1;
        ck_assert(start + len <= cols);
        for (; at < start; at++)
            strcat(last, " ");
        strcat(last, nm[k - 1]);
        at += len;
    }
#undef DI
#undef DJ
    free(dot);
}

static void check_bars_preview(int utf8)
{
    const int cols = 40, rows = 10;
    tl_result r;
    fx_bars(&r);
    tl_error err = {0};
    char *txt = tl_render_preview(&fx_bars_fig, &r, cols, rows, utf8, &err);
    ck_assert_msg(txt != NULL, "%s", err.msg);
    char *lines[10], last[256];
    for (int i = 0; i < rows; i++)
        lines[i] = malloc((size_t)cols * 3 + 1);
    bars_expected(cols, rows, utf8, lines, last);
    char *save = NULL, *line = strtok_r(txt, "\n", &save);
    ck_assert_str_eq(line, "Velocity budget by stage: velocity, m/s");
    check_preview_rows(&save, rows, "7800 ", "-600 ", "     ", lines);
    line = strtok_r(NULL, "\n", &save);
    ck_assert_ptr_nonnull(line);
    ck_assert_msg(strcmp(line, last) == 0, "names line:\n got  \"%s\"\n want \"%s\"", line,
                  last);
    ck_assert_ptr_null(strtok_r(NULL, "\n", &save));
    for (int i = 0; i < rows; i++)
        free(lines[i]);
    free(txt);
    tl_result_free(&r);
}

START_TEST(bars_preview_braille)
{
    check_bars_preview(1);
}
END_TEST

START_TEST(bars_preview_ascii)
{
    check_bars_preview(0);
}
END_TEST

/* ---- refused ------------------------------------------------------------- */

static void expect_bad(const tl_figure_def *fig, const tl_result *r, const char *name,
                       const char *words)
{
    tl_error err = {0};
    expect_refused(fig, r, NULL, name, words, &err);
    tl_render_layout L;
    ck_assert_int_eq(tl_render_layout_get(fig, r, NULL, &L, &err), TL_EINVAL);
    ck_assert_ptr_null(tl_render_preview(fig, r, 40, 10, 1, &err));
    ck_assert_int_eq(err.code, TL_EINVAL);
}

/* A result of one bars series with the given (category, value) rows. */
static void one_series(tl_result *r, const double (*rows)[5], int n)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("budget", fx_bar_cols, 5);
    for (int i = 0; i < n; i++)
        tl_series_append(s, rows[i]);
    tl_result_add_series(r, s);
}

START_TEST(bars_refused)
{
    tl_result r;
    /* all NaN: nothing to draw */
    const double nan_rows[3][5] = {{1, NAN, NAN, NAN, NAN}, {2, NAN, NAN, NAN, NAN},
                                   {3, NAN, NAN, NAN, NAN}};
    one_series(&r, nan_rows, 3);
    expect_bad(&fx_bars_fig, &r, "bars-nan", "no finite points");
    tl_result_free(&r);
    /* categories: whole numbers 1 to 32, one row each */
    const double frac[2][5] = {{1, 1, 1, 1, 1}, {1.5, 2, 2, 2, 2}};
    one_series(&r, frac, 2);
    expect_bad(&fx_bars_fig, &r, "bars-frac", "whole numbers 1 to 32");
    tl_result_free(&r);
    const double zero[2][5] = {{0, 1, 1, 1, 1}, {1, 2, 2, 2, 2}};
    one_series(&r, zero, 2);
    expect_bad(&fx_bars_fig, &r, "bars-zero", "whole numbers 1 to 32");
    tl_result_free(&r);
    const double big[1][5] = {{33, 1, 1, 1, 1}};
    one_series(&r, big, 1);
    expect_bad(&fx_bars_fig, &r, "bars-big", "whole numbers 1 to 32");
    tl_result_free(&r);
    const double dup[3][5] = {{1, 1, 1, 1, 1}, {2, 2, 2, 2, 2}, {1, 3, 3, 3, 3}};
    one_series(&r, dup, 3);
    expect_bad(&fx_bars_fig, &r, "bars-dup", "rows 1 and 3 for category 1");
    tl_result_free(&r);
    /* what a bar chart does not draw */
    fx_bars(&r);
    tl_figure_def fig = fx_bars_fig;
    fig.nmarks = 1;
    fig.marks[0].summary = "x";
    expect_bad(&fig, &r, "bars-marks", "takes no marks");
    fig = fx_bars_fig;
    fig.threshold = "x";
    expect_bad(&fig, &r, "bars-thr", "takes no threshold");
    fig = fx_bars_fig;
    fig.group_by = "stage";
    expect_bad(&fig, &r, "bars-group", "takes no group_by");
    fig = fx_bars_fig;
    fig.curves[2].right_axis = 1;
    expect_bad(&fig, &r, "bars-right", "curve 3 asks for a right axis");
    fig = fx_bars_fig;
    fig.curves[0].style = TL_CURVE_DASHED;
    expect_bad(&fig, &r, "bars-style", "curve 1 asks for a line style");
    fig = fx_bars_fig;
    fig.kind = (tl_fig_kind)(TL_FIG_BARS + 1);
    expect_bad(&fig, &r, "bars-kind", "line, step, map, orbit, phase, bars");
    /* the bar rectangle: only for bar charts, existing curves, finite k, v */
    tl_render_layout L;
    tl_error err = {0};
    ck_assert_msg(tl_render_layout_get(&fx_bars_fig, &r, NULL, &L, &err) == TL_OK, "%s",
                  err.msg);
    double box[4] = {-7, -7, -7, -7};
    ck_assert_int_eq(tl_render_bar_rect(&L, &fx_sine_fig, 0, 1, 1, box), -1);
    ck_assert_int_eq(tl_render_bar_rect(&L, &fx_bars_fig, NQ, 1, 1, box), -1);
    ck_assert_int_eq(tl_render_bar_rect(&L, &fx_bars_fig, 0, NAN, 1, box), -1);
    ck_assert_int_eq(tl_render_bar_rect(&L, &fx_bars_fig, 0, 1, NAN, box), -1);
    ck_assert(box[0] == -7 && box[1] == -7 && box[2] == -7 && box[3] == -7);
    ck_assert_int_eq(tl_render_bar_rect(&L, &fx_bars_fig, 0, 1, 0, box), 0);
    TL_ASSERT_NEAR(box[3], 0, 0);
    tl_result_free(&r);
}
END_TEST

static Suite *bars_suite(void)
{
    Suite *s = suite_create("render_bars");
    TCase *t = tcase_create("bars");
    tcase_set_timeout(t, 60);
    tcase_add_checked_fixture(t, NULL, tl_render_shutdown);
    tcase_add_test(t, bars_png);
    tcase_add_test(t, bars_category_names);
    tcase_add_test(t, bars_positive_sparse);
    tcase_add_test(t, bars_svg_pdf);
    tcase_add_test(t, bars_preview_braille);
    tcase_add_test(t, bars_preview_ascii);
    tcase_add_test(t, bars_refused);
    suite_add_tcase(s, t);
    return s;
}

int main(void)
{
    return render_test_main("/tmp/test_render_bars.XXXXXX", bars_suite);
}
