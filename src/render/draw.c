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
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.9 * L->u);
    } else {
        cairo_set_dash(cr, NULL, 0, 0);
        pal(cr, color);
        cairo_set_line_width(cr, L->lw);
    }
}

typedef struct curve_ctx {
    cairo_t *cr;
    const rd_layout *L;
    const rd_curve *c;
    int color; /* colour of the path being built, -1 none */
} curve_ctx;

static void curve_flush(curve_ctx *k)
{
    if (k->color < 0)
        return;
    if (k->c->style == TL_CURVE_POINTS)
        cairo_fill(k->cr);
    else
        cairo_stroke(k->cr);
    k->color = -1;
}

static void curve_piece(void *ctx, const double *x, const double *y, size_t n,
                        int color)
{
    curve_ctx *k = ctx;
    cairo_t *cr = k->cr;
    if (color != k->color) {
        curve_flush(k);
        line_style(cr, k->L, k->c->style, color);
        k->color = color;
    }
    for (size_t i = 0; i < n; i++) {
        double px, py;
        rd_project(k->L, x[i], y[i], k->c->right, &px, &py);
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
        curve_ctx ctx = {cr, L, c, -1};
        rd_curve_pieces(f, c, curve_piece, &ctx);
        curve_flush(&ctx);
    }
    cairo_restore(cr);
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
            pal(cr, c->base_color);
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
    text_at(cr, L->fs_tick, p[0] + p[2] - 4 * L->u, y - 1.5 * L->u, 1, 1, f->thr_label, 1);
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

/* Does a label placed (ox, oy) units from (x, y) towards quadrant
 * (sx, sy) fit in the plot? */
static int label_fits(cairo_t *cr, const rd_layout *L, const char *s, double x, double y,
                      int sx, int sy, double ox, double oy)
{
    const double *p = L->pub.plot;
    cairo_save(cr);
    rd_font(cr, L->fs_tick);
    cairo_font_extents_t fe;
    cairo_text_extents_t te;
    cairo_font_extents(cr, &fe);
    cairo_text_extents(cr, s, &te);
    cairo_restore(cr);
    double x0 = x + sx * ox * L->u, w = te.x_advance, h = fe.ascent + fe.descent;
    double y0 = y + sy * oy * L->u;
    double left = sx > 0 ? x0 : x0 - w, top = sy < 0 ? y0 - h : y0;
    return left >= p[0] && left + w <= p[0] + p[2] && top >= p[1] && top + h <= p[1] + p[3];
}

/* What the mark labels must not cover: the boxes of the labels placed so
 * far and the dots of every point mark. A label goes to the first
 * quadrant (in its usual order) that fits in the plot and is clear of
 * them; when none is clear, where it went before (close marks, e.g. the
 * libration points round the Moon, would overlap otherwise). */
typedef struct label_room {
    double box[RD_MAX_MARKS][4]; /* left, top, width, height */
    size_t nbox;
    double dot[RD_MAX_MARKS][2];
    size_t ndot;
} label_room;

static void label_box(cairo_t *cr, const rd_layout *L, const char *s, double x, double y,
                      int sx, int sy, double ox, double oy, double *b)
{
    cairo_save(cr);
    rd_font(cr, L->fs_tick);
    cairo_font_extents_t fe;
    cairo_text_extents_t te;
    cairo_font_extents(cr, &fe);
    cairo_text_extents(cr, s, &te);
    cairo_restore(cr);
    double x0 = x + sx * ox * L->u, w = te.x_advance, h = fe.ascent + fe.descent;
    double y0 = y + sy * oy * L->u;
    b[0] = sx > 0 ? x0 : x0 - w;
    b[1] = sy < 0 ? y0 - h : y0;
    b[2] = w;
    b[3] = h;
}

static int label_clear(cairo_t *cr, const rd_layout *L, const label_room *room, const char *s,
                       double x, double y, int sx, int sy, double ox, double oy)
{
    double b[4], r = 3 * L->u;
    if (!room)
        return 1;
    label_box(cr, L, s, x, y, sx, sy, ox, oy, b);
    for (size_t i = 0; i < room->nbox; i++) {
        const double *o = room->box[i];
        if (b[0] < o[0] + o[2] && o[0] < b[0] + b[2] && b[1] < o[1] + o[3] && o[1] < b[1] + b[3])
            return 0;
    }
    for (size_t i = 0; i < room->ndot; i++) {
        double dx = room->dot[i][0], dy = room->dot[i][1];
        if (fabs(dx - x) < 1e-9 && fabs(dy - y) < 1e-9)
            continue; /* its own dot */
        if (dx + r > b[0] && dx - r < b[0] + b[2] && dy + r > b[1] && dy - r < b[1] + b[3])
            return 0;
    }
    return 1;
}

static void label_taken(cairo_t *cr, const rd_layout *L, label_room *room, const char *s,
                        double x, double y, int sx, int sy, double ox, double oy)
{
    if (room && room->nbox < RD_MAX_MARKS)
        label_box(cr, L, s, x, y, sx, sy, ox, oy, room->box[room->nbox++]);
}

/* The label of a start mark, in the quadrant most across the curve's way
 * among those where it fits inside the plot (ties: the first of up-right,
 * down-right, up-left, down-left). */
static void start_label(cairo_t *cr, const rd_layout *L, const rd_mark *m,
                        double x, double y, label_room *room)
{
    static const int q[4][2] = {{1, -1}, {1, 1}, {-1, -1}, {-1, 1}};
    double x2, y2, u = L->u;
    rd_project(L, m->x2, m->y2, m->right, &x2, &y2);
    double dx = x2 - x, dy = y2 - y, d = hypot(dx, dy);
    int across = d > 0 && fabs(m->x2 - m->x) <= 180.0;
    int best = -1;
    double bc = INFINITY;
    for (int pass = 0; pass < 3 && best < 0; pass++)
        for (int i = 0; i < 4; i++) {
            if (pass < 2 && !label_fits(cr, L, m->label, x, y, q[i][0], q[i][1], 5, 3))
                continue;
            if (pass == 0 && !label_clear(cr, L, room, m->label, x, y, q[i][0], q[i][1], 5, 3))
                continue;
            double c = across ? fabs(q[i][0] * dx + q[i][1] * dy) / (d * sqrt(2.0)) : 0.0;
            if (c < bc - 1e-9) {
                bc = c;
                best = i;
            }
        }
    int sx = q[best][0], sy = q[best][1];
    text_at(cr, L->fs_tick, x + sx * 5 * u, y + sy * 3 * u, sx > 0 ? 0 : 1,
            sy < 0 ? 1 : 0, m->label, 1);
    label_taken(cr, L, room, m->label, x, y, sx, sy, 5, 3);
}

/* The label of a labelled point: up-right of it, or in the first other
 * quadrant (up-left, down-right, down-left) where it stays in the plot. */
static void point_label(cairo_t *cr, const rd_layout *L, const char *label, double x,
                        double y, label_room *room)
{
    static const int q[4][2] = {{1, -1}, {-1, -1}, {1, 1}, {-1, 1}};
    int k = 0;
    while (k < 4 && !(label_fits(cr, L, label, x, y, q[k][0], q[k][1], 4, 2) &&
                      label_clear(cr, L, room, label, x, y, q[k][0], q[k][1], 4, 2)))
        k++;
    if (k == 4) {
        k = 0;
        while (k < 4 && !label_fits(cr, L, label, x, y, q[k][0], q[k][1], 4, 2))
            k++;
    }
    if (k == 4)
        k = 0;
    text_at(cr, L->fs_tick, x + q[k][0] * 4 * L->u, y + q[k][1] * 2 * L->u,
            q[k][0] > 0 ? 0 : 1, q[k][1] < 0 ? 1 : 0, label, 1);
    label_taken(cr, L, room, label, x, y, q[k][0], q[k][1], 4, 2);
}

/* Under the curves: event lines and every mark label, so that no label
 * ever hides data. */
static void draw_marks_under(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    double u = L->u;
    label_room room = {.nbox = 0, .ndot = 0};
    for (size_t i = 0; i < f->nmarks && room.ndot < RD_MAX_MARKS; i++)
        if (f->m[i].kind != RD_MARK_VLINE) {
            rd_project(L, f->m[i].x, f->m[i].y, f->m[i].right, &room.dot[room.ndot][0],
                       &room.dot[room.ndot][1]);
            room.ndot++;
        }
    cairo_save(cr);
    clip_plot(cr, L);
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        double x, y, x2, y2;
        rd_project(L, m->x, m->y, m->right, &x, &y);
        cairo_save(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        switch (m->kind) {
        case RD_MARK_VLINE: {
            double d[2] = {3 * u, 2 * u};
            cairo_set_dash(cr, d, 2, 0);
            rgb255(cr, 90, 90, 90);
            cairo_set_line_width(cr, 0.8 * u);
            cairo_move_to(cr, x, p[1]);
            cairo_line_to(cr, x, p[1] + p[3]);
            cairo_stroke(cr);
            /* the label reads upwards beside the line, from the top */
            double b[4] = {x + 1 * u, p[1] + 3 * u, L->fs_tick * 1.2,
                           rd_text_width(cr, L->fs_tick, m->label)};
            rgb255(cr, 40, 40, 40);
            text_up(cr, L->fs_tick, b, m->label);
            break;
        }
        case RD_MARK_START:
            start_label(cr, L, m, x, y, &room);
            break;
        case RD_MARK_POINT:
            point_label(cr, L, m->label, x, y, &room);
            break;
        case RD_MARK_ARROW:
            rd_project(L, m->x2, m->y2, 0, &x2, &y2);
            text_at(cr, L->fs_tick, x2 + 3 * u, y2, 0, 0.5, m->label, 1);
            break;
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
            if (m->color >= 0)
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
            pal(cr, e->color);
            cairo_rectangle(cr, x + 3 * u, y - 3.5 * u, 10 * u, 7 * u);
            cairo_fill(cr);
        } else if (e->style == TL_CURVE_POINTS) {
            pal(cr, e->color);
            cairo_arc(cr, x + 8 * u, y, 2 * u, 0, 2 * RD_PI);
            cairo_fill(cr);
        } else {
            line_style(cr, L, e->style, e->color);
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + 16 * u, y);
            cairo_stroke(cr);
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
