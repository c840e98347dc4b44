/* trajlab render: drawing a laid-out figure with cairo.
 *
 * Every helper wraps its state changes in cairo_save/cairo_restore, so the
 * helpers compose; cairo keeps the first error (sticky status) and the
 * caller checks it once, after drawing. Units are PNG pixels.
 */
#include "render/render_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RD_PI 3.14159265358979323846

static void rgb255(cairo_t *cr, int r, int g, int b)
{
    cairo_set_source_rgb(cr, r / 255.0, g / 255.0, b / 255.0);
}

static void pal(cairo_t *cr, int i)
{
    double c[3];
    tl_render_color(i, c);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

/* Mono figures (black-and-white printing): curve or group i is drawn in
 * black with dash pattern i mod 4 (solid, dashed, dotted, dash-dot) and,
 * from i = 4 on, a marker every RD_MARK_GAP points along it: a circle,
 * a square, a triangle for (i / 4) mod 4 = 1, 2, 3: 16 distinct styles. */
#define RD_MARK_GAP 28

static int mono_dash(int i, double u, double d[4])
{
    int k = ((i % 4) + 4) % 4;
    static const double pat[4][4] = {{0, 0, 0, 0}, {6, 3, 0, 0}, {0.1, 2.6, 0, 0},
                                     {6, 2.6, 0.1, 2.6}};
    static const int n[4] = {0, 2, 2, 4};
    for (int j = 0; j < 4; j++)
        d[j] = pat[k][j] * u;
    return n[k];
}

static int mono_marker(int i)
{
    return i < 0 ? 0 : (i / 4) % 4;
}

static void marker_at(cairo_t *cr, const rd_layout *L, int kind, double x, double y)
{
    double r = 2.4 * L->u;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_new_path(cr);
    if (kind == 1) {
        cairo_arc(cr, x, y, r, 0, 2 * RD_PI);
    } else if (kind == 2) {
        cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
    } else if (kind == 3) {
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r);
        cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
        cairo_close_path(cr);
    }
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8 * L->u);
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* Colour i, or black in a mono figure. */
static void ink(cairo_t *cr, const rd_layout *L, int i)
{
    if (L->mono)
        cairo_set_source_rgb(cr, 0, 0, 0);
    else
        pal(cr, i);
}

/* Viridis, sampled at 9 points, linear in between; v in [0, 1]. */
static void viridis(double v, double rgb[3])
{
    static const unsigned char s[9][3] = {
        {68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
        {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37},
    };
    if (!(v > 0))
        v = 0;
    if (v > 1)
        v = 1;
    double p = v * 8;
    int i = (int)floor(p);
    if (i > 7)
        i = 7;
    double t = p - i;
    for (int k = 0; k < 3; k++)
        rgb[k] = ((1 - t) * s[i][k] + t * s[i + 1][k]) / 255.0;
}

static void clip_plot(cairo_t *cr, const rd_layout *L)
{
    const double *p = L->pub.plot;
    cairo_rectangle(cr, p[0], p[1], p[2], p[3]);
    cairo_clip(cr);
}

/* Text anchored at (x, y): ax 0 left, 0.5 centre, 1 right; ay 0 top of the
 * line, 0.5 middle, 1 bottom. halo: a white outline under the text. */
static void text_at(cairo_t *cr, double size, double x, double y, double ax,
                    double ay, const char *s, int halo)
{
    if (!s || !s[0])
        return;
    cairo_save(cr);
    rd_font(cr, size);
    cairo_font_extents_t fe;
    cairo_text_extents_t te;
    cairo_font_extents(cr, &fe);
    cairo_text_extents(cr, s, &te);
    double bx = x - ax * te.x_advance;
    double by = y - ay * (fe.ascent + fe.descent) + fe.ascent;
    if (halo) {
        cairo_save(cr);
        cairo_move_to(cr, bx, by);
        cairo_text_path(cr, s);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_line_width(cr, size * 0.25);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    cairo_move_to(cr, bx, by);
    cairo_show_text(cr, s);
    cairo_restore(cr);
}

/* Text turned 90 degrees counter-clockwise, filling box b. */
static void text_up(cairo_t *cr, double size, const double b[4], const char *s)
{
    if (!s || !s[0] || b[2] <= 0)
        return;
    cairo_save(cr);
    rd_font(cr, size);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    cairo_translate(cr, b[0] + fe.ascent, b[1] + b[3]);
    cairo_rotate(cr, -RD_PI / 2);
    cairo_move_to(cr, 0, 0);
    cairo_show_text(cr, s);
    cairo_restore(cr);
}

/* ---- layers ----------------------------------------------------------- */

static void draw_heat(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    cairo_save(cr);
    clip_plot(cr, L);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    double span = f->zmax - f->zmin;
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        if (!c->heat)
            continue;
        for (size_t i = 0; i < c->n; i++) {
            if (!isfinite(c->x[i]) || !isfinite(c->y[i]) || !isfinite(c->z[i]))
                continue;
            double x0, y0, x1, y1, rgb[3];
            rd_project(L, c->x[i] - c->cell_w / 2, c->y[i] + c->cell_h / 2, 0, &x0, &y0);
            rd_project(L, c->x[i] + c->cell_w / 2, c->y[i] - c->cell_h / 2, 0, &x1, &y1);
            viridis(span > 0 ? (c->z[i] - f->zmin) / span : 0.5, rgb);
            cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
            /* whole pixels, so neighbouring cells leave no seams */
            double ax = floor(x0 + 0.5), ay = floor(y0 + 0.5);
            cairo_rectangle(cr, ax, ay, floor(x1 + 0.5) - ax, floor(y1 + 0.5) - ay);
            cairo_fill(cr);
        }
    }
    cairo_restore(cr);
}

/* Outlines projected to pixels and thinned by Douglas-Peucker to within
 * RD_COAST_TOL pixels: the 1:110m rings are denser than any figure shows,
 * and cairo's time goes with the number of segments (-40 % at 0.5 px). */
#define RD_COAST_TOL 0.5

typedef struct coast_px {
    double *x, *y;
    unsigned char *keep;
    size_t *stack;
} coast_px;

static void dp_ring(coast_px *c, size_t a, size_t b)
{
    size_t top = 0;
    c->stack[top++] = a;
    c->stack[top++] = b;
    while (top > 0) {
        size_t hi = c->stack[--top], lo = c->stack[--top];
        if (hi <= lo + 1)
            continue;
        double dx = c->x[hi] - c->x[lo], dy = c->y[hi] - c->y[lo], l = hypot(dx, dy);
        double best = -1;
        size_t bi = lo;
        for (size_t i = lo + 1; i < hi; i++) {
            double ex = c->x[i] - c->x[lo], ey = c->y[i] - c->y[lo];
            double d = l > 0 ? fabs(ex * dy - ey * dx) / l : hypot(ex, ey);
            if (d > best) {
                best = d;
                bi = i;
            }
        }
        if (best > RD_COAST_TOL) {
            c->keep[bi] = 1;
            c->stack[top++] = lo;
            c->stack[top++] = bi;
            c->stack[top++] = bi;
            c->stack[top++] = hi;
        }
    }
}

/* 0, or -1 when out of memory (the caller then draws every point). */
static int coast_thin(coast_px *c, const tl_polylines *pl, const rd_layout *L)
{
    size_t n = pl->npoints;
    c->x = malloc(n * sizeof *c->x);
    c->y = malloc(n * sizeof *c->y);
    c->keep = calloc(n, 1);
    c->stack = malloc(4 * n * sizeof *c->stack + 4 * sizeof *c->stack);
    if (!c->x || !c->y || !c->keep || !c->stack)
        return -1;
    for (size_t i = 0; i < n; i++)
        rd_project(L, pl->lon[i], pl->lat[i], 0, &c->x[i], &c->y[i]);
    for (size_t r = 0; r < pl->nrings; r++) {
        size_t s = pl->start[r], m = s, e = s + pl->count[r] - 1;
        if (pl->count[r] == 0)
            continue;
        /* a closed ring: split at the point farthest from its start */
        double far = -1;
        for (size_t i = s; i <= e; i++) {
            double d = hypot(c->x[i] - c->x[s], c->y[i] - c->y[s]);
            if (d > far) {
                far = d;
                m = i;
            }
        }
        c->keep[s] = c->keep[m] = c->keep[e] = 1;
        dp_ring(c, s, m);
        dp_ring(c, m, e);
    }
    return 0;
}

static void coast_free(coast_px *c)
{
    free(c->x);
    free(c->y);
    free(c->keep);
    free(c->stack);
}

static void coast_path(cairo_t *cr, const tl_polylines *pl, const coast_px *c,
                       const rd_layout *L, size_t r)
{
    size_t s = pl->start[r], n = pl->count[r];
    int first = 1;
    for (size_t i = s; i < s + n; i++) {
        double x, y;
        if (c) {
            if (!c->keep[i])
                continue;
            x = c->x[i];
            y = c->y[i];
        } else {
            rd_project(L, pl->lon[i], pl->lat[i], 0, &x, &y);
        }
        if (first)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
        first = 0;
    }
}

static void draw_map_base(cairo_t *cr, const rd_fig *f, const rd_layout *L,
                          const coast_px *cp)
{
    const double *p = L->pub.plot;
    cairo_save(cr);
    clip_plot(cr, L);
    rgb255(cr, 234, 242, 250); /* sea */
    cairo_rectangle(cr, p[0], p[1], p[2], p[3]);
    cairo_fill(cr);
    const tl_polylines *pl = f->coast;
    if (pl && !f->has_heat) {
        /* all rings in one path: outer rings and the islands in holes wind
         * one way, holes the other (shapefile order), so the nonzero rule
         * fills land and leaves holes; one fill is much faster than 287 */
        rgb255(cr, 238, 234, 222); /* land */
        cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
        for (size_t r = 0; r < pl->nrings; r++) {
            if (pl->count[r] < 3)
                continue;
            coast_path(cr, pl, cp, L, r);
            cairo_close_path(cr);
        }
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

static void draw_map_lines(cairo_t *cr, const rd_fig *f, const rd_layout *L,
                           const coast_px *cp)
{
    const tl_polylines *pl = f->coast;
    cairo_save(cr);
    clip_plot(cr, L);
    if (pl) {
        if (f->has_heat)
            rgb255(cr, 255, 255, 255);
        else
            rgb255(cr, 150, 145, 135);
        cairo_set_line_width(cr, 0.5 * L->u);
        /* thin grey lines: bevel joins and cairo's fast antialiasing look
         * the same here and halve the time of the longest step of a map */
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_BEVEL);
        cairo_set_antialias(cr, CAIRO_ANTIALIAS_FAST);
        for (size_t r = 0; r < pl->nrings; r++) {
            if (pl->count[r] < 2)
                continue;
            coast_path(cr, pl, cp, L, r);
        }
        cairo_stroke(cr);
    }
    /* graticule every 30 degrees */
    rgb255(cr, 185, 190, 200);
    cairo_set_line_width(cr, 0.4 * L->u);
    for (int lon = -150; lon <= 150; lon += 30) {
        double x, y;
        rd_project(L, lon, 0, 0, &x, &y);
        cairo_move_to(cr, x, L->pub.plot[1]);
        cairo_line_to(cr, x, L->pub.plot[1] + L->pub.plot[3]);
    }
    for (int lat = -60; lat <= 60; lat += 30) {
        double x, y;
        rd_project(L, 0, lat, 0, &x, &y);
        cairo_move_to(cr, L->pub.plot[0], y);
        cairo_line_to(cr, L->pub.plot[0] + L->pub.plot[2], y);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* Grid lines at the ticks; bar charts only across (not through bars). */
static void draw_grid(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    cairo_save(cr);
    clip_plot(cr, L);
    rgb255(cr, 222, 222, 222);
    cairo_set_line_width(cr, 0.4 * L->u);
    for (size_t i = 0; f->kind != TL_FIG_BARS && i < L->x.nt; i++) {
        double x, y;
        rd_project(L, L->x.t[i], 0, 0, &x, &y);
        cairo_move_to(cr, x, p[1]);
        cairo_line_to(cr, x, p[1] + p[3]);
    }
    for (size_t i = 0; i < L->y.nt; i++) {
        double x, y;
        rd_project(L, 0, L->y.t[i], 0, &x, &y);
        cairo_move_to(cr, p[0], y);
        cairo_line_to(cr, p[0] + p[2], y);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void line_style(cairo_t *cr, const rd_layout *L, tl_curve_style st, int color)
{
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (st == TL_CURVE_DASHED) {
        double d[2] = {5 * L->u, 3 * L->u};
        cairo_set_dash(cr, d, 2, 0);
        if (L->mono) /* grey: the black dashes are the curves' */
            cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
        else
            cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.9 * L->u);
    } else if (L->mono) {
        double d[4];
        int n = mono_dash(color, L->u, d);
        cairo_set_dash(cr, n ? d : NULL, n, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, L->lw);
    } else {
        cairo_set_dash(cr, NULL, 0, 0);
        pal(cr, color);
        cairo_set_line_width(cr, L->lw);
    }
}

/* An overlay run's curves: dashed in their own colour, so that where
 * they lie on the figure's own curves both still show. */
static void overlay_dash(cairo_t *cr, const rd_layout *L)
{
    double d[2] = {6 * L->u, 3 * L->u};
    cairo_set_dash(cr, d, 2, 0);
}

typedef struct curve_ctx {
    cairo_t *cr;
    const rd_layout *L;
    const rd_curve *c;
    int color; /* colour of the path being built, -1 none */
    /* mono markers: every RD_MARK_GAP points of the way, after stroking */
    double acc, *mk;
    size_t nmk, cap;
    int mkind;
} curve_ctx;

static void curve_flush(curve_ctx *k)
{
    if (k->color < 0)
        return;
    if (k->c->style == TL_CURVE_POINTS)
        cairo_fill(k->cr);
    else
        cairo_stroke(k->cr);
    for (size_t i = 0; i < k->nmk; i++)
        marker_at(k->cr, k->L, k->mkind, k->mk[2 * i], k->mk[2 * i + 1]);
    k->nmk = 0;
    k->color = -1;
}

/* Markers of a mono line along the segment a-b, every RD_MARK_GAP points
 * of the way from the curve's start (the first one half a gap in). */
static void curve_markers(curve_ctx *k, double ax, double ay, double bx, double by)
{
    double gap = RD_MARK_GAP * k->L->u, len = hypot(bx - ax, by - ay), at = 0;
    while (len > 0 && k->acc + (len - at) >= gap) {
        at += gap - k->acc;
        k->acc = 0;
        if (k->nmk == k->cap) {
            size_t cap = k->cap ? 2 * k->cap : 64;
            double *m = realloc(k->mk, 2 * cap * sizeof *m);
            if (!m)
                return;
            k->mk = m;
            k->cap = cap;
        }
        k->mk[2 * k->nmk] = ax + (bx - ax) * at / len;
        k->mk[2 * k->nmk + 1] = ay + (by - ay) * at / len;
        k->nmk++;
    }
    k->acc += len - at;
}

static void curve_piece(void *ctx, const double *x, const double *y, size_t n,
                        int color)
{
    curve_ctx *k = ctx;
    cairo_t *cr = k->cr;
    if (color != k->color) {
        curve_flush(k);
        line_style(cr, k->L, k->c->style, color);
        if (k->c->overlay)
            overlay_dash(cr, k->L);
        k->color = color;
        k->mkind = k->L->mono && k->c->style != TL_CURVE_DASHED &&
                   k->c->style != TL_CURVE_POINTS ? mono_marker(color) : 0;
        k->acc = RD_MARK_GAP * k->L->u / 2;
    }
    double qx = 0, qy = 0;
    for (size_t i = 0; i < n; i++) {
        double px, py;
        rd_project(k->L, x[i], y[i], k->c->right, &px, &py);
        if (k->mkind && i > 0)
            curve_markers(k, qx, qy, px, py);
        qx = px;
        qy = py;
        if (k->c->style == TL_CURVE_POINTS) {
            cairo_new_sub_path(cr);
            cairo_arc(cr, px, py, 1.6 * k->L->u, 0, 2 * RD_PI);
        } else if (i == 0) {
            cairo_move_to(cr, px, py);
            if (n == 1)
                cairo_line_to(cr, px, py); /* a lone point: a round dot */
        } else {
            cairo_line_to(cr, px, py);
        }
    }
}

static void draw_curves(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    cairo_save(cr);
    clip_plot(cr, L);
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        if (c->heat)
            continue;
        curve_ctx ctx = {cr, L, c, -1, 0, NULL, 0, 0, 0};
        rd_curve_pieces(f, c, curve_piece, &ctx);
        curve_flush(&ctx);
        free(ctx.mk);
    }
    cairo_restore(cr);
}

/* A bar's fill: its colour, or in a mono figure a grey of four levels. */
static void bar_fill(cairo_t *cr, const rd_layout *L, int i)
{
    if (L->mono) {
        double g = 0.15 + 0.25 * (((i % 4) + 4) % 4);
        cairo_set_source_rgb(cr, g, g, g);
    } else {
        pal(cr, i);
    }
}

/* Bar charts: each bar one filled rectangle with edges on whole pixels
 * (neighbours share an edge: no seam, no overlap), none for NaN or for a
 * bar less than a pixel high; then the zero line when the axis has
 * negative values. */
static void draw_bars(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    cairo_save(cr);
    clip_plot(cr, L);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        for (size_t r = 0; r < c->n; r++) {
            double b[4];
            if (rd_bar_box(&L->pub, f->ncurves, k, c->x[r], c->y[r], b) != 0)
                continue;
            double x0 = floor(b[0] + 0.5), x1 = floor(b[0] + b[2] + 0.5);
            double y0 = floor(b[1] + 0.5), y1 = floor(b[1] + b[3] + 0.5);
            if (x1 <= x0 || y1 <= y0)
                continue;
            bar_fill(cr, L, c->base_color);
            cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
            cairo_fill(cr);
        }
    }
    cairo_restore(cr);
    if (L->y.min < 0 && L->y.max > 0) {
        const double *p = L->pub.plot;
        double x, y;
        rd_project(L, 0, 0, 0, &x, &y);
        cairo_save(cr);
        clip_plot(cr, L);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.8 * L->u);
        cairo_move_to(cr, p[0], y);
        cairo_line_to(cr, p[0] + p[2], y);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
}

static void draw_body(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    double cx, cy, ex, ey;
    rd_project(L, 0, 0, 0, &cx, &cy);
    rd_project(L, f->body_r, 0, 0, &ex, &ey);
    double r = ex - cx;
    cairo_save(cr);
    clip_plot(cr, L);
    cairo_arc(cr, cx, cy, r, 0, 2 * RD_PI);
    rgb255(cr, 198, 219, 239);
    cairo_fill_preserve(cr);
    rgb255(cr, 70, 100, 140);
    cairo_set_line_width(cr, 0.8 * L->u);
    cairo_stroke(cr);
    if (f->body_label[0]) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        double w = rd_text_width(cr, L->fs_tick, f->body_label);
        if (w < 1.8 * r)
            text_at(cr, L->fs_tick, cx, cy, 0.5, 0.5, f->body_label, 0);
        else
            text_at(cr, L->fs_tick, cx, cy + r + 2 * L->u, 0.5, 0, f->body_label, 1);
    }
    cairo_restore(cr);
}

static void draw_threshold(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    double x, y;
    rd_project(L, 0, f->thr, 0, &x, &y);
    cairo_save(cr);
    clip_plot(cr, L);
    double d[2] = {6 * L->u, 3 * L->u};
    cairo_set_dash(cr, d, 2, 0);
    rgb255(cr, 60, 60, 60);
    cairo_set_line_width(cr, 0.9 * L->u);
    cairo_move_to(cr, p[0], y);
    cairo_line_to(cr, p[0] + p[2], y);
    cairo_stroke(cr);
    if (L->thr_lab[2] > 0)
        text_at(cr, L->fs_tick, L->thr_lab[0], L->thr_lab[1], 0, 0, f->thr_label, 1);
    cairo_restore(cr);
}

static void arrow(cairo_t *cr, const rd_layout *L, double ax, double ay,
                  double bx, double by)
{
    double dx = bx - ax, dy = by - ay, len = hypot(dx, dy);
    if (!(len > 0))
        return;
    double ux = dx / len, uy = dy / len, h = fmin(8 * L->u, len * 0.6), w = h * 0.4;
    cairo_set_line_width(cr, 1.2 * L->u);
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx - ux * h * 0.8, by - uy * h * 0.8);
    cairo_stroke(cr);
    cairo_move_to(cr, bx, by);
    cairo_line_to(cr, bx - ux * h - uy * w, by - uy * h + ux * w);
    cairo_line_to(cr, bx - ux * h + uy * w, by - uy * h - ux * w);
    cairo_close_path(cr);
    cairo_fill(cr);
}

/* ---- labels inside the plot: placed at layout time -------------------- */

/* What a label must not cover: the labels placed so far, the dots of every
 * point mark, the legend inside the plot, and (where any such place
 * exists) the curves. */
typedef struct label_room {
    cairo_t *cr;
    const rd_fig *f;
    const rd_layout *L;
    double box[RD_MAX_MARKS + 1][4]; /* x, y, w, h */
    size_t nbox;
    double dot[RD_MAX_MARKS][2];
    size_t ndot;
} label_room;

static void text_size(cairo_t *cr, double fs, const char *s, double *w, double *h)
{
    cairo_save(cr);
    rd_font(cr, fs);
    cairo_font_extents_t fe;
    cairo_text_extents_t te;
    cairo_font_extents(cr, &fe);
    cairo_text_extents(cr, s, &te);
    cairo_restore(cr);
    *w = te.x_advance;
    *h = fe.ascent + fe.descent;
}

static int box_inside(const rd_layout *L, const double b[4])
{
    const double *p = L->pub.plot;
    return b[0] >= p[0] && b[0] + b[2] <= p[0] + p[2] && b[1] >= p[1] &&
           b[1] + b[3] <= p[1] + p[3];
}

static int boxes_meet(const double a[4], const double b[4])
{
    return a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
}

/* 0: clear of everything; 1: covers only curves; 2: covers a label, a
 * dot or the legend (own: the dot the label belongs to, or NULL). */
static int label_cost(const label_room *r, const double b[4], const double *own)
{
    double d = 3 * r->L->u;
    for (size_t i = 0; i < r->nbox; i++)
        if (boxes_meet(b, r->box[i]))
            return 2;
    for (size_t i = 0; i < r->ndot; i++) {
        if (own && fabs(r->dot[i][0] - own[0]) < 1e-9 && fabs(r->dot[i][1] - own[1]) < 1e-9)
            continue;
        double q[4] = {r->dot[i][0] - d, r->dot[i][1] - d, 2 * d, 2 * d};
        if (boxes_meet(b, q))
            return 2;
    }
    if (r->L->legend_inside && boxes_meet(b, r->L->pub.legend))
        return 2;
    /* a little air between a label and a curve, so they do not seem to touch */
    double g[4] = {b[0] - 2 * r->L->u, b[1] - 2 * r->L->u, b[2] + 4 * r->L->u,
                   b[3] + 4 * r->L->u};
    return rd_curve_hits(r->f, r->L, g) > 0;
}

/* The first candidate inside the plot of the lowest cost; -1 if none is
 * inside. */
static int best_box(const label_room *r, double (*cand)[4], int n, const double *own)
{
    int best = -1, bc = 3;
    for (int i = 0; i < n && bc > 0; i++) {
        if (!box_inside(r->L, cand[i]))
            continue;
        int c = label_cost(r, cand[i], own);
        if (c < bc) {
            bc = c;
            best = i;
        }
    }
    return best;
}

static void room_take(label_room *r, const double b[4])
{
    if (r->nbox < RD_MAX_MARKS + 1)
        memcpy(r->box[r->nbox++], b, 4 * sizeof b[0]);
}

/* Quadrant boxes round (x, y), ox, oy points off, in the order given. */
static int quad_boxes(const rd_layout *L, double x, double y, double w, double h,
                      const int (*q)[2], double ox, double oy, double (*cand)[4])
{
    for (int i = 0; i < 4; i++) {
        double x0 = x + q[i][0] * ox * L->u, y0 = y + q[i][1] * oy * L->u;
        cand[i][0] = q[i][0] > 0 ? x0 : x0 - w;
        cand[i][1] = q[i][1] < 0 ? y0 - h : y0;
        cand[i][2] = w;
        cand[i][3] = h;
    }
    return 4;
}

/* A start mark's label: the quadrants ordered from the most across the
 * curve's way (ties: up-right, down-right, up-left, down-left). */
static void place_start(label_room *r, const rd_mark *m, double x, double y, double *out)
{
    static const int q0[4][2] = {{1, -1}, {1, 1}, {-1, -1}, {-1, 1}};
    const rd_layout *L = r->L;
    double x2, y2, w, h, cost[4];
    rd_project(L, m->x2, m->y2, m->right, &x2, &y2);
    double dx = x2 - x, dy = y2 - y, d = hypot(dx, dy);
    int across = d > 0 && fabs(m->x2 - m->x) <= 180.0, q[4][2], ord[4] = {0, 1, 2, 3};
    for (int i = 0; i < 4; i++)
        cost[i] = across ? fabs(q0[i][0] * dx + q0[i][1] * dy) / (d * sqrt(2.0)) : 0.0;
    for (int i = 1; i < 4; i++) /* stable insertion sort by cost */
        for (int j = i; j > 0 && cost[ord[j]] < cost[ord[j - 1]] - 1e-9; j--) {
            int t = ord[j];
            ord[j] = ord[j - 1];
            ord[j - 1] = t;
        }
    for (int i = 0; i < 4; i++) {
        q[i][0] = q0[ord[i]][0];
        q[i][1] = q0[ord[i]][1];
    }
    double cand[4][4], own[2] = {x, y};
    text_size(r->cr, L->fs_tick, m->label, &w, &h);
    quad_boxes(L, x, y, w, h, (const int(*)[2])q, 5, 3, cand);
    int k = best_box(r, cand, 4, own);
    memcpy(out, cand[k < 0 ? 0 : k], 4 * sizeof *out);
}

static void place_point(label_room *r, const char *label, double x, double y, double *out)
{
    static const int q[4][2] = {{1, -1}, {-1, -1}, {1, 1}, {-1, 1}};
    double cand[4][4], own[2] = {x, y}, w, h;
    text_size(r->cr, r->L->fs_tick, label, &w, &h);
    quad_boxes(r->L, x, y, w, h, q, 4, 2, cand);
    int k = best_box(r, cand, 4, own);
    memcpy(out, cand[k < 0 ? 0 : k], 4 * sizeof *out);
}

#define RD_SLIDE 24

/* An event line's label reads upwards beside the line: right of it from
 * the top first, then left of it, then lower down, where no curve passes. */
static void place_vline(label_room *r, const char *label, double x, double *out)
{
    const rd_layout *L = r->L;
    const double *p = L->pub.plot;
    double w, h, u = L->u, cand[2 * RD_SLIDE][4];
    text_size(r->cr, L->fs_tick, label, &h, &w); /* turned: w across, h along */
    double room = p[3] - 6 * u - h;
    int n = 0;
    for (int i = 0; i < RD_SLIDE; i++) {
        double y = p[1] + 3 * u + (room > 0 ? room * i / (RD_SLIDE - 1) : 0);
        double b0[4] = {x + 1 * u, y, w, h}, b1[4] = {x - 1 * u - w, y, w, h};
        memcpy(cand[n++], b0, sizeof b0);
        memcpy(cand[n++], b1, sizeof b1);
    }
    int k = best_box(r, cand, n, NULL);
    memcpy(out, cand[k < 0 ? 0 : k], 4 * sizeof *out);
}

/* The threshold's label: above the line at the right end first, then
 * below it, then further left. */
static void place_threshold(label_room *r, double *out)
{
    const rd_layout *L = r->L;
    const rd_fig *f = r->f;
    const double *p = L->pub.plot;
    double w, h, u = L->u, x, y, cand[2 * RD_SLIDE][4];
    text_size(r->cr, L->fs_tick, f->thr_label, &w, &h);
    rd_project(L, 0, f->thr, 0, &x, &y);
    double right = p[0] + p[2] - 4 * u - w, room = right - (p[0] + 4 * u);
    int n = 0;
    for (int i = 0; i < RD_SLIDE; i++) {
        double x0 = right - (room > 0 ? room * i / (RD_SLIDE - 1) : 0);
        double b0[4] = {x0, y - 1.5 * u - h, w, h}, b1[4] = {x0, y + 1.5 * u, w, h};
        memcpy(cand[n++], b0, sizeof b0);
        memcpy(cand[n++], b1, sizeof b1);
    }
    int k = best_box(r, cand, n, NULL);
    memcpy(out, cand[k < 0 ? 0 : k], 4 * sizeof *out);
}

void rd_place_labels(cairo_t *cr, const rd_fig *f, rd_layout *L)
{
    label_room *r = calloc(1, sizeof *r);
    memset(L->mlab, 0, sizeof L->mlab);
    memset(L->thr_lab, 0, sizeof L->thr_lab);
    L->pub.nlabels = 0;
    if (!r)
        return;
    r->cr = cr;
    r->f = f;
    r->L = L;
    for (size_t i = 0; i < f->nmarks && r->ndot < RD_MAX_MARKS; i++)
        if (f->m[i].kind != RD_MARK_VLINE) {
            rd_project(L, f->m[i].x, f->m[i].y, f->m[i].right, &r->dot[r->ndot][0],
                       &r->dot[r->ndot][1]);
            r->ndot++;
        }
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        double x, y, x2, y2, w, h, *b = L->mlab[i];
        if (!m->label[0])
            continue;
        rd_project(L, m->x, m->y, m->right, &x, &y);
        switch (m->kind) {
        case RD_MARK_VLINE: place_vline(r, m->label, x, b); break;
        case RD_MARK_START: place_start(r, m, x, y, b); break;
        case RD_MARK_POINT: place_point(r, m->label, x, y, b); break;
        case RD_MARK_ARROW:
            rd_project(L, m->x2, m->y2, 0, &x2, &y2);
            text_size(cr, L->fs_tick, m->label, &w, &h);
            b[0] = x2 + 3 * L->u;
            b[1] = y2 - h / 2;
            b[2] = w;
            b[3] = h;
            break;
        }
        room_take(r, b);
    }
    if (f->has_thr && f->thr_label[0]) {
        place_threshold(r, L->thr_lab);
        room_take(r, L->thr_lab);
    }
    for (size_t i = 0; i < f->nmarks && L->pub.nlabels < TL_RENDER_MAX_LABELS; i++)
        if (L->mlab[i][2] > 0)
            memcpy(L->pub.labels[L->pub.nlabels++], L->mlab[i], 4 * sizeof(double));
    if (L->thr_lab[2] > 0 && L->pub.nlabels < TL_RENDER_MAX_LABELS)
        memcpy(L->pub.labels[L->pub.nlabels++], L->thr_lab, 4 * sizeof(double));
    free(r);
}

/* Under the curves: event lines and every mark label, so that no label
 * ever hides data. */
static void draw_marks_under(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    double u = L->u;
    cairo_save(cr);
    clip_plot(cr, L);
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        const double *b = L->mlab[i];
        double x, y;
        rd_project(L, m->x, m->y, m->right, &x, &y);
        cairo_save(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        if (m->kind == RD_MARK_VLINE) {
            double d[2] = {3 * u, 2 * u};
            cairo_set_dash(cr, d, 2, 0);
            rgb255(cr, 90, 90, 90);
            cairo_set_line_width(cr, 0.8 * u);
            cairo_move_to(cr, x, p[1]);
            cairo_line_to(cr, x, p[1] + p[3]);
            cairo_stroke(cr);
            rgb255(cr, 40, 40, 40);
            if (b[2] > 0)
                text_up(cr, L->fs_tick, b, m->label);
        } else if (b[2] > 0) {
            text_at(cr, L->fs_tick, b[0], b[1], 0, 0, m->label, 1);
        }
        cairo_restore(cr);
    }
    cairo_restore(cr);
}

/* Over the curves: the start dots, points and impulse arrows. */
static void draw_marks_over(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    double u = L->u;
    cairo_save(cr);
    clip_plot(cr, L);
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        double x, y, x2, y2;
        rd_project(L, m->x, m->y, m->right, &x, &y);
        cairo_save(cr);
        switch (m->kind) {
        case RD_MARK_VLINE:
            break;
        case RD_MARK_START:
            cairo_arc(cr, x, y, 3.5 * u, 0, 2 * RD_PI);
            if (L->mono)
                cairo_set_source_rgb(cr, 1, 1, 1);
            else if (m->color >= 0)
                pal(cr, m->color);
            else
                cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 0.8 * u);
            cairo_stroke(cr);
            break;
        case RD_MARK_POINT:
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_arc(cr, x, y, 2.5 * u, 0, 2 * RD_PI);
            cairo_fill(cr);
            break;
        case RD_MARK_ARROW:
            rd_project(L, m->x2, m->y2, 0, &x2, &y2);
            cairo_set_source_rgb(cr, 0, 0, 0);
            arrow(cr, L, x, y, x2, y2);
            break;
        }
        cairo_restore(cr);
    }
    cairo_restore(cr);
}

/* ---- axes, labels, legend, colour bar ---------------------------------- */

static void draw_axes(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    double u = L->u, tick = 3.5 * u, gap = 2 * u;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8 * u);
    cairo_rectangle(cr, p[0], p[1], p[2], p[3]);
    cairo_stroke(cr);
    for (size_t i = 0; i < L->x.nt; i++) {
        double x, y;
        rd_project(L, L->x.t[i], 0, 0, &x, &y);
        cairo_move_to(cr, x, p[1] + p[3]);
        cairo_line_to(cr, x, p[1] + p[3] + tick);
        /* bar charts: the category's name under its group */
        const char *lab = f->kind == TL_FIG_BARS ? f->cat[(int)L->x.t[i] - 1] : L->x.lab[i];
        text_at(cr, L->fs_tick, x, p[1] + p[3] + tick + gap, 0.5, 0, lab, 0);
    }
    for (size_t i = 0; i < L->y.nt; i++) {
        double x, y;
        rd_project(L, 0, L->y.t[i], 0, &x, &y);
        cairo_move_to(cr, p[0], y);
        cairo_line_to(cr, p[0] - tick, y);
        text_at(cr, L->fs_tick, p[0] - tick - gap, y, 1, 0.5, L->y.lab[i], 0);
    }
    if (f->has_right) {
        for (size_t i = 0; i < L->y2.nt; i++) {
            double x, y;
            rd_project(L, 0, L->y2.t[i], 1, &x, &y);
            cairo_move_to(cr, p[0] + p[2], y);
            cairo_line_to(cr, p[0] + p[2] + tick, y);
            text_at(cr, L->fs_tick, p[0] + p[2] + tick + gap, y, 0, 0.5, L->y2.lab[i], 0);
        }
    }
    cairo_stroke(cr);
    const double *t = L->pub.title;
    text_at(cr, L->fs_title, t[0], t[1], 0, 0, L->title, 0);
    text_at(cr, L->fs_label, L->pub.xlabel[0], L->pub.xlabel[1], 0, 0, f->xlabel, 0);
    text_up(cr, L->fs_label, L->pub.ylabel, f->ylabel);
    text_up(cr, L->fs_label, L->pub.y2label, f->y2label);
    cairo_restore(cr);
}

static void draw_legend(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *b = L->pub.legend;
    double u = L->u;
    if (f->nleg == 0 || b[2] <= 0)
        return;
    cairo_save(cr);
    cairo_rectangle(cr, b[0], b[1], b[2], b[3]);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    rgb255(cr, 160, 160, 160);
    cairo_set_line_width(cr, 0.6 * u);
    cairo_stroke(cr);
    for (size_t i = 0; i < f->nleg; i++) {
        const rd_legend_entry *e = &f->leg[i];
        double x = b[0] + L->leg_x[i], y = b[1] + L->leg_y[i];
        cairo_save(cr);
        if (f->kind == TL_FIG_BARS) {
            bar_fill(cr, L, e->color);
            cairo_rectangle(cr, x + 3 * u, y - 3.5 * u, 10 * u, 7 * u);
            cairo_fill(cr);
        } else if (e->style == TL_CURVE_POINTS) {
            ink(cr, L, e->color);
            cairo_arc(cr, x + 8 * u, y, 2 * u, 0, 2 * RD_PI);
            cairo_fill(cr);
        } else if (e->ncolors > 1 && !L->mono) {
            /* a range of groups: the run of their colours */
            for (int j = 0; j < e->ncolors; j++) {
                double a = x + 16 * u * j / e->ncolors, z = x + 16 * u * (j + 1) / e->ncolors;
                pal(cr, e->color + j);
                cairo_rectangle(cr, a, y - 1.5 * u, z - a, 3 * u);
                cairo_fill(cr);
            }
        } else {
            line_style(cr, L, e->style, e->color);
            if (e->overlay)
                overlay_dash(cr, L);
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + 16 * u, y);
            cairo_stroke(cr);
            int mk = L->mono && e->style != TL_CURVE_DASHED ? mono_marker(e->color) : 0;
            if (mk)
                marker_at(cr, L, mk, x + 8 * u, y);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        text_at(cr, L->fs_leg, x + 20 * u, y, 0, 0.5, e->text, 0);
        cairo_restore(cr);
    }
    cairo_restore(cr);
}

static void draw_colorbar(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *b = L->pub.colorbar;
    double u = L->u, bw = 10 * u, tick = 3.5 * u, gap = 2 * u;
    if (b[2] <= 0)
        return;
    cairo_save(cr);
    cairo_pattern_t *g = cairo_pattern_create_linear(0, b[1] + b[3], 0, b[1]);
    for (int i = 0; i <= 8; i++) {
        double rgb[3];
        viridis(i / 8.0, rgb);
        cairo_pattern_add_color_stop_rgb(g, i / 8.0, rgb[0], rgb[1], rgb[2]);
    }
    cairo_rectangle(cr, b[0], b[1], bw, b[3]);
    cairo_set_source(cr, g);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(g);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8 * u);
    cairo_stroke(cr);
    double span = L->z.max - L->z.min, maxw = 0;
    for (size_t i = 0; i < L->z.nt; i++) {
        double y = b[1] + b[3] - (L->z.t[i] - L->z.min) / span * b[3];
        cairo_move_to(cr, b[0] + bw, y);
        cairo_line_to(cr, b[0] + bw + tick, y);
        text_at(cr, L->fs_tick, b[0] + bw + tick + gap, y, 0, 0.5, L->z.lab[i], 0);
        maxw = fmax(maxw, rd_text_width(cr, L->fs_tick, L->z.lab[i]));
    }
    cairo_stroke(cr);
    if (f->zlabel[0]) {
        double w = rd_text_width(cr, L->fs_label, f->zlabel);
        double lb[4] = {b[0] + bw + tick + gap + maxw + 4 * u, b[1] + (b[3] - w) / 2,
                        L->fs_label, w};
        text_up(cr, L->fs_label, lb, f->zlabel);
    }
    cairo_restore(cr);
}

void rd_draw(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    cairo_save(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    coast_px cp = {NULL, NULL, NULL, NULL};
    int thin = f->kind == TL_FIG_MAP && f->coast && coast_thin(&cp, f->coast, L) == 0;
    if (f->kind == TL_FIG_MAP)
        draw_map_base(cr, f, L, thin ? &cp : NULL);
    if (f->has_heat)
        draw_heat(cr, f, L);
    if (f->kind == TL_FIG_MAP)
        draw_map_lines(cr, f, L, thin ? &cp : NULL);
    else
        draw_grid(cr, f, L);
    coast_free(&cp);
    if (f->has_body)
        draw_body(cr, f, L);
    if (f->has_thr)
        draw_threshold(cr, f, L);
    draw_marks_under(cr, f, L);
    if (f->kind == TL_FIG_BARS)
        draw_bars(cr, f, L);
    else
        draw_curves(cr, f, L);
    draw_marks_over(cr, f, L);
    draw_axes(cr, f, L);
    draw_legend(cr, f, L);
    draw_colorbar(cr, f, L);
    cairo_restore(cr);
}
