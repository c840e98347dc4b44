/* trajlab render: drawing a laid-out figure with cairo.
 *
 * Every helper wraps its state changes in cairo_save/cairo_restore, so the
 * helpers compose; cairo keeps the first error (sticky status) and the
 * caller checks it once, after drawing. Units are PNG pixels.
 */
#include "render/render_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define RD_PI 3.14159265358979323846

static void rgb255(cairo_t *cr, int r, int g, int b)
{
    cairo_set_source_rgb(cr, r / 255.0, g / 255.0, b / 255.0);
}

static void pal(cairo_t *cr, int i)
{
    double c[3];
    rd_palette(i, c);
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

static void coast_path(cairo_t *cr, const tl_polylines *pl, const rd_layout *L,
                       size_t r)
{
    size_t s = pl->start[r];
    for (size_t i = 0; i < pl->count[r]; i++) {
        double x, y;
        rd_project(L, pl->lon[s + i], pl->lat[s + i], 0, &x, &y);
        if (i == 0)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
    }
}

static void draw_map_base(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    cairo_save(cr);
    clip_plot(cr, L);
    rgb255(cr, 234, 242, 250); /* sea */
    cairo_rectangle(cr, p[0], p[1], p[2], p[3]);
    cairo_fill(cr);
    const tl_polylines *pl = f->coast;
    if (pl && !f->has_heat) {
        rgb255(cr, 238, 234, 222); /* land */
        for (size_t r = 0; r < pl->nrings; r++) {
            if (pl->count[r] < 3)
                continue;
            coast_path(cr, pl, L, r);
            cairo_close_path(cr);
            cairo_fill(cr);
        }
    }
    cairo_restore(cr);
}

static void draw_map_lines(cairo_t *cr, const rd_fig *f, const rd_layout *L)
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
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        for (size_t r = 0; r < pl->nrings; r++) {
            if (pl->count[r] < 2)
                continue;
            coast_path(cr, pl, L, r);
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

static void draw_grid(cairo_t *cr, const rd_layout *L)
{
    const double *p = L->pub.plot;
    cairo_save(cr);
    clip_plot(cr, L);
    rgb255(cr, 222, 222, 222);
    cairo_set_line_width(cr, 0.4 * L->u);
    for (size_t i = 0; i < L->x.nt; i++) {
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

static void draw_marks(cairo_t *cr, const rd_fig *f, const rd_layout *L)
{
    const double *p = L->pub.plot;
    double u = L->u;
    cairo_save(cr);
    clip_plot(cr, L);
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *m = &f->m[i];
        double x, y, x2, y2;
        rd_project(L, m->x, m->y, m->right, &x, &y);
        cairo_save(cr);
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
            cairo_arc(cr, x, y, 3.5 * u, 0, 2 * RD_PI);
            if (m->color >= 0)
                pal(cr, m->color);
            else
                cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 0.8 * u);
            cairo_stroke(cr);
            text_at(cr, L->fs_tick, x + 5 * u, y - 3 * u, 0, 1, m->label, 1);
            break;
        case RD_MARK_POINT:
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_arc(cr, x, y, 2.5 * u, 0, 2 * RD_PI);
            cairo_fill(cr);
            text_at(cr, L->fs_tick, x + 4 * u, y - 2 * u, 0, 1, m->label, 1);
            break;
        case RD_MARK_ARROW:
            rd_project(L, m->x2, m->y2, 0, &x2, &y2);
            cairo_set_source_rgb(cr, 0, 0, 0);
            arrow(cr, L, x, y, x2, y2);
            text_at(cr, L->fs_tick, x2 + 3 * u, y2, 0, 0.5, m->label, 1);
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
        text_at(cr, L->fs_tick, x, p[1] + p[3] + tick + gap, 0.5, 0, L->x.lab[i], 0);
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
    text_at(cr, L->fs_title, t[0], t[1], 0, 0, f->title, 0);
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
        if (e->style == TL_CURVE_POINTS) {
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
    if (f->kind == TL_FIG_MAP)
        draw_map_base(cr, f, L);
    if (f->has_heat)
        draw_heat(cr, f, L);
    if (f->kind == TL_FIG_MAP)
        draw_map_lines(cr, f, L);
    else
        draw_grid(cr, L);
    if (f->has_body)
        draw_body(cr, f, L);
    if (f->has_thr)
        draw_threshold(cr, f, L);
    draw_curves(cr, f, L);
    draw_marks(cr, f, L);
    draw_axes(cr, f, L);
    draw_legend(cr, f, L);
    draw_colorbar(cr, f, L);
    cairo_restore(cr);
}
