/* trajlab render: layout: plot area, "nice" ticks, legend placement.
 *
 * All lengths are PNG pixels; u = dpi / 72 pixels make one point, so text
 * and lines keep their printed size at any resolution. Text is measured on
 * a scratch surface with fixed font options, so the layout of a figure is
 * the same whatever surface it is drawn on.
 */
#include "render/render_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PX_MIN 32
#define PX_MAX 20000
#define RD_TWIN_ROOM 0.3

void rd_font(cairo_t *cr, double size)
{
    cairo_font_face_t *face = rd_font_face();
    if (face)
        cairo_set_font_face(cr, face);
    cairo_set_font_size(cr, size);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
}

double rd_text_width(cairo_t *cr, double size, const char *s)
{
    cairo_text_extents_t e;
    rd_font(cr, size);
    cairo_text_extents(cr, s, &e);
    return e.x_advance;
}

static double text_height(cairo_t *cr, double size)
{
    cairo_font_extents_t e;
    rd_font(cr, size);
    cairo_font_extents(cr, &e);
    return e.ascent + e.descent;
}

tl_status rd_check_opts(const tl_render_opts *o, tl_error *err)
{
    if (o->format != TL_FMT_PNG && o->format != TL_FMT_SVG &&
        o->format != TL_FMT_PDF)
        return tl_error_set(err, TL_EINVAL,
                            "figure: unknown output format %d (png, svg or pdf)",
                            (int)o->format);
    if (!(o->width_mm > 0) || !(o->height_mm > 0) || !(o->dpi > 0) ||
        !isfinite(o->width_mm) || !isfinite(o->height_mm) || !isfinite(o->dpi))
        return tl_error_set(err, TL_EINVAL,
                            "figure: size %g x %g mm at %g dpi; width, height "
                            "and dpi must be positive",
                            o->width_mm, o->height_mm, o->dpi);
    double w = o->width_mm / 25.4 * o->dpi, h = o->height_mm / 25.4 * o->dpi;
    if (w < PX_MIN || h < PX_MIN || w > PX_MAX || h > PX_MAX)
        return tl_error_set(err, TL_EINVAL,
                            "figure: size %g x %g mm at %g dpi is %.0f x %.0f "
                            "pixels; each side must be %d to %d",
                            o->width_mm, o->height_mm, o->dpi, w, h, PX_MIN,
                            PX_MAX);
    return TL_OK;
}

/* ---- ticks ------------------------------------------------------------ */

/* The smallest 1-2-5 step >= raw. */
static double nice_step(double raw)
{
    double e = pow(10.0, floor(log10(raw)));
    double m = raw / e;
    double s = m <= 1.0 + 1e-9 ? 1 : m <= 2.0 + 1e-9 ? 2 : m <= 5.0 + 1e-9 ? 5 : 10;
    return s * e;
}

/* floor and ceil of v that forgive a rounding error at whole numbers */
static double floor_s(double v)
{
    double r = round(v);
    return fabs(v - r) < 1e-9 * fmax(1.0, fabs(v)) ? r : floor(v);
}

static double ceil_s(double v)
{
    double r = round(v);
    return fabs(v - r) < 1e-9 * fmax(1.0, fabs(v)) ? r : ceil(v);
}

/* The 1-2-5 step after step. */
static double next_step(double step)
{
    double e = pow(10.0, floor(log10(step) + 1e-9));
    double m = step / e;
    return (m < 1.5 ? 2 : m < 3.5 ? 5 : 10) * e;
}

static void fmt_tick(char *buf, size_t n, double v, double step, double amax)
{
    char tmp[24];
    if (amax >= 1e6 || step < 1e-4) {
        snprintf(tmp, sizeof tmp, "%g", v);
    } else {
        int d = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
        snprintf(tmp, sizeof tmp, "%.*f", d, v);
    }
    /* typographic minus */
    if (tmp[0] == '-')
        snprintf(buf, n, "\xe2\x88\x92%s", tmp + 1);
    else
        snprintf(buf, n, "%s", tmp);
}

/* Ticks at the multiples of a->step inside [a->min, a->max]. */
static void axis_ticks(rd_axis *a)
{
    double k0 = ceil_s(a->min / a->step), k1 = floor_s(a->max / a->step);
    double amax = fmax(fabs(a->min), fabs(a->max));
    a->nt = 0;
    for (double k = k0; k <= k1 && a->nt < RD_MAX_TICKS; k++) {
        double v = k * a->step;
        if (fabs(v) < a->step * 1e-9)
            v = 0.0;
        a->t[a->nt] = v;
        fmt_tick(a->lab[a->nt], sizeof a->lab[0], v, a->step, amax);
        a->nt++;
    }
}

static void widen(double *lo, double *hi)
{
    if (*hi - *lo > 1e-12 * (fabs(*lo) + fabs(*hi)))
        return;
    double d = *lo != 0 ? fabs(*lo) * 0.1 : 1.0;
    *lo -= d;
    *hi += d;
}

/* Loose: the range grows to multiples of the step (at most nmax steps). */
static void axis_loose(rd_axis *a, double lo, double hi, double nmax)
{
    widen(&lo, &hi);
    if (nmax < 1)
        nmax = 1;
    a->step = nice_step((hi - lo) / nmax);
    for (int it = 0; it < 8; it++) {
        a->min = floor_s(lo / a->step) * a->step;
        a->max = ceil_s(hi / a->step) * a->step;
        if ((a->max - a->min) / a->step <= nmax + 1e-9)
            break;
        a->step = next_step(a->step);
    }
    axis_ticks(a);
}

/* 4 % room above and below the data, so that no curve runs along the
 * frame. */
static void pad_range(double *lo, double *hi)
{
    widen(lo, hi);
    double pad = 0.04 * (*hi - *lo);
    *lo -= pad;
    *hi += pad;
}

/* A vertical axis of length len pixels: the finest 1-2-5 step whose ticks
 * are at least gap pixels apart, but never so coarse that fewer than two
 * ticks remain. */
static void axis_vertical(rd_axis *a, double lo, double hi, double len, double gap,
                          int padded, int integer)
{
    if (padded)
        pad_range(&lo, &hi);
    else
        widen(&lo, &hi);
    a->min = lo;
    a->max = hi;
    double span = hi - lo, step = nice_step(span / 40);
    if (integer && step < 1)
        step = 1; /* counts: whole numbers only */
    for (int it = 0; it < 40 && len * step / span < gap; it++) {
        double next = next_step(step);
        a->step = next;
        axis_ticks(a);
        if (a->nt < 2) {
            /* a short axis: the range grows to two multiples of next */
            a->min = fmin(lo, floor_s(lo / next) * next);
            a->max = fmax(hi, ceil_s(hi / next) * next);
            axis_ticks(a);
            return;
        }
        step = next;
    }
    a->step = step;
    axis_ticks(a);
}

/* Bar charts: one tick per category, at x = k, from kmin - 0.5 to
 * kmax + 0.5. The labels are the figure's category names (f->cat), drawn
 * from there: lab[] stays empty. */
static void axis_bars_x(rd_axis *a, const rd_fig *f)
{
    memset(a, 0, sizeof *a);
    a->min = f->xmin;
    a->max = f->xmax;
    a->step = 1;
    for (int k = f->kmin; k <= f->kmax && a->nt < RD_MAX_TICKS; k++)
        a->t[a->nt++] = k;
}

/* Bar charts: the y axis starts at 0 and has 4 % room on the side where
 * the bars are; below 0 it reaches down to a tick, so that negative bars
 * can be read off a labelled grid line. */
static void axis_bars_y(rd_axis *a, const rd_fig *f, double len, double gap)
{
    double lo = f->ymin, hi = f->ymax, span = hi - lo;
    if (!(span > 0)) {
        hi = 1; /* all bars 0 */
        span = 1;
    }
    if (hi > 0)
        hi += 0.04 * span;
    if (lo < 0)
        lo -= 0.04 * span;
    axis_vertical(a, lo, hi, len, gap, 0, f->y_int);
    if (lo < 0) {
        a->min = fmin(a->min, floor_s(lo / a->step) * a->step);
        axis_ticks(a);
    }
}

static double max_label_w(cairo_t *cr, double fs, const rd_axis *a)
{
    double w = 0;
    for (size_t i = 0; i < a->nt; i++)
        w = fmax(w, rd_text_width(cr, fs, a->lab[i]));
    return w;
}

/* Horizontal tick labels (centred on their ticks) must not touch. */
/* The title as drawn: the whole of it when it fits in width, else cut
 * at a character and ended with "…" (a caption can be long; the PNG's
 * Title metadata keeps the whole text). */
static void fit_title(cairo_t *cr, rd_layout *L, const char *title, double width)
{
    snprintf(L->title, sizeof L->title, "%s", title);
    size_t n = strlen(L->title);
    while (n > 0 && rd_text_width(cr, L->fs_title, L->title) > width) {
        /* cut a character, and room for the 3 bytes of the ellipsis */
        do
            n--;
        while (n > 0 && (((unsigned char)L->title[n] & 0xC0) == 0x80 ||
                         n + 4 > sizeof L->title));
        while (n > 0 && L->title[n - 1] == ' ')
            n--;
        snprintf(L->title + n, sizeof L->title - n, "…");
    }
}

static int x_overlaps(cairo_t *cr, const rd_layout *L, const rd_axis *a,
                      double len)
{
    double gap = L->fs_tick * 0.8, prev_r = -INFINITY;
    for (size_t i = 0; i < a->nt; i++) {
        double c = (a->t[i] - a->min) / (a->max - a->min) * len;
        double w = rd_text_width(cr, L->fs_tick, a->lab[i]);
        if (c - w / 2 < prev_r + gap)
            return 1;
        prev_r = c + w / 2;
    }
    return 0;
}

/* ---- the layout ------------------------------------------------------- */

typedef struct lay_ctx {
    cairo_t *cr;
    const rd_fig *f;
    rd_layout *L;
    double W, H, pad, tick, tgap, th, lab_h, title_h;
    double top_m, bottom_m, left_m, right_m;
    double leg_w, leg_h, leg_pad, leg_sample, leg_gap;
    int legend_out; /* 0 inside, 1 right, 2 below */
} lay_ctx;

static void set_box(double b[4], double x, double y, double w, double h)
{
    b[0] = x;
    b[1] = y;
    b[2] = w;
    b[3] = h;
}

/* Each curve of a twin-axis plot reaches its own top and bottom: the
 * right axis reaches RD_TWIN_ROOM of its span higher, and the left one as
 * much lower, so that the maxima and the minima of the two lie apart and
 * the curves do not seem to touch there. An axis of data that are not
 * negative never goes below 0 (no negative heat flux on the scale). */
static double twin_bottom(double lo, double hi, int twin)
{
    if (!twin)
        return lo;
    double b = lo - RD_TWIN_ROOM * (hi - lo);
    return lo >= 0 && b < 0 ? 0 : b;
}

static void y_axes(lay_ctx *c, double ah)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    if (f->kind == TL_FIG_MAP) {
        L->y.min = -90;
        L->y.max = 90;
        L->y.step = ah / 6 >= c->th * 1.6 ? 30 : ah / 3 >= c->th * 1.6 ? 60 : 90;
        axis_ticks(&L->y);
    } else if (f->kind == TL_FIG_BARS) {
        axis_bars_y(&L->y, f, ah, c->th * 1.8);
    } else if (f->kind != TL_FIG_ORBIT || L->y.nt == 0) {
        axis_vertical(&L->y, twin_bottom(f->ymin, f->ymax, f->has_right), f->ymax, ah,
                      c->th * 1.8, 1, f->y_int);
    }
    if (f->has_right) {
        /* the left axis could not reach lower (its data start at 0): the
         * right one does, so that the minima lie apart all the same */
        double lo = f->y2min;
        if (twin_bottom(f->ymin, f->ymax, 1) > f->ymin - 0.5 * RD_TWIN_ROOM * (f->ymax - f->ymin))
            lo = twin_bottom(f->y2min, f->y2max, 1);
        double top = f->y2max + RD_TWIN_ROOM * (f->y2max - f->y2min);
        axis_vertical(&L->y2, lo, top, ah, c->th * 1.8, 1, f->y2_int);
    }
    if (f->has_heat)
        axis_vertical(&L->z, f->zmin, f->zmax, ah, fmax(c->th * 1.8, ah / 6), 0, 0);
}

static void margins(lay_ctx *c)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    cairo_t *cr = c->cr;
    double u = L->u;
    c->top_m = c->pad + (f->title[0] ? c->title_h + 5 * u : 0);
    c->bottom_m = c->pad + c->tick + c->tgap + c->th +
                  (f->xlabel[0] ? 4 * u + c->lab_h : 0);
    if (c->legend_out == 2)
        c->bottom_m += 6 * u + c->leg_h;
    c->left_m = c->pad + (f->ylabel[0] ? c->lab_h + 4 * u : 0) +
                max_label_w(cr, L->fs_tick, &L->y) + c->tgap + c->tick;
    if (f->has_right)
        c->right_m = c->pad + c->tick + c->tgap + max_label_w(cr, L->fs_tick, &L->y2) +
                     (f->y2label[0] ? 4 * u + c->lab_h : 0);
    else
        c->right_m = c->pad + 0.5 * max_label_w(cr, L->fs_tick, &L->x) + 2 * u;
    if (f->has_heat)
        c->right_m += 10 * u + 10 * u + c->tick + c->tgap +
                      max_label_w(cr, L->fs_tick, &L->z) +
                      (f->zlabel[0] ? 4 * u + c->lab_h : 0);
    if (c->legend_out == 1)
        c->right_m += 8 * u + c->leg_w;
}

/* Legend size for a column (inside, right) or rows (below, width aw). */
static void legend_size(lay_ctx *c, double aw)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    double u = L->u;
    c->leg_pad = 4 * u;
    c->leg_sample = 16 * u;
    c->leg_gap = 4 * u;
    L->leg_row = L->fs_leg * 1.45;
    if (f->nleg == 0) {
        c->leg_w = c->leg_h = 0;
        return;
    }
    if (c->legend_out != 2) {
        double mw = 0;
        for (size_t i = 0; i < f->nleg; i++)
            mw = fmax(mw, rd_text_width(c->cr, L->fs_leg, f->leg[i].text));
        c->leg_w = 2 * c->leg_pad + c->leg_sample + c->leg_gap + mw;
        c->leg_h = 2 * c->leg_pad + (double)f->nleg * L->leg_row;
        for (size_t i = 0; i < f->nleg; i++) {
            L->leg_x[i] = c->leg_pad;
            L->leg_y[i] = c->leg_pad + (i + 0.5) * L->leg_row;
        }
        return;
    }
    double x = 0, rows = 1, maxx = 0, space = 12 * u, avail = aw - 2 * c->leg_pad;
    for (size_t i = 0; i < f->nleg; i++) {
        double w = c->leg_sample + c->leg_gap + rd_text_width(c->cr, L->fs_leg, f->leg[i].text);
        if (x > 0 && x + w > avail) {
            rows++;
            x = 0;
        }
        L->leg_x[i] = c->leg_pad + x;
        L->leg_y[i] = c->leg_pad + (rows - 0.5) * L->leg_row;
        x += w + space;
        maxx = fmax(maxx, x - space);
    }
    c->leg_w = 2 * c->leg_pad + maxx;
    c->leg_h = 2 * c->leg_pad + rows * L->leg_row;
}

/* The x axis of line, step and phase plots: the finest 1-2-5 step whose
 * labels do not touch, with ticks at least 30 pt apart (or at most three).
 * The range grows to multiples of the step (phase planes: the data with a
 * margin), but never to more than 2.5 times the data; then it stays the
 * data range with the ticks inside it. */
static void x_axis_fit(lay_ctx *c, double pw)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    double lo = f->xmin, hi = f->xmax;
    if (f->kind == TL_FIG_PHASE)
        pad_range(&lo, &hi);
    else
        widen(&lo, &hi);
    double span = hi - lo, step = nice_step(span / 40);
    int have = 0;
    for (int it = 0; it < 60; it++, step = next_step(step)) {
        rd_axis a;
        a.step = step;
        a.min = lo;
        a.max = hi;
        if (f->kind != TL_FIG_PHASE) {
            double m0 = floor_s(lo / step) * step, m1 = ceil_s(hi / step) * step;
            if (m1 - m0 <= 2.5 * span) {
                a.min = m0;
                a.max = m1;
            }
        }
        axis_ticks(&a);
        if (a.nt < 2 && have)
            break;
        L->x = a;
        have = 1;
        int calm = pw * step / (a.max - a.min) >= 30 * L->u || a.nt <= 3;
        if ((calm && !x_overlaps(c->cr, L, &a, pw)) || a.nt <= 2)
            break;
    }
}

/* Plot rectangle inside the margins, x ticks, and the label boxes. */
static void place_plot(lay_ctx *c)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    double u = L->u;
    double aw = c->W - c->left_m - c->right_m, ah = c->H - c->top_m - c->bottom_m;
    double pw = aw, ph = ah;
    if (f->kind == TL_FIG_MAP) {
        if (pw > 2 * ph)
            pw = 2 * ph;
        else
            ph = pw / 2;
    }
    /* whole pixels: sharp frame, and clipping to it costs cairo no mask */
    pw = floor(pw);
    ph = f->kind == TL_FIG_MAP ? floor(pw / 2) : floor(ph);
    if (f->kind == TL_FIG_MAP)
        pw = 2 * ph;
    double x0 = floor(c->left_m + (aw - pw) / 2), y0 = floor(c->top_m + (ah - ph) / 2);
    set_box(L->pub.plot, x0, y0, pw, ph);
    if (f->kind == TL_FIG_MAP) {
        L->x.min = -180;
        L->x.max = 180;
        static const double steps[] = {30, 60, 90, 180};
        for (size_t i = 0; i < 4; i++) {
            L->x.step = steps[i];
            axis_ticks(&L->x);
            if (!x_overlaps(c->cr, L, &L->x, pw))
                break;
        }
    } else if (f->kind == TL_FIG_ORBIT) {
        /* equal scales: the axis with room to spare gets a wider range */
        double xs = f->xmax - f->xmin, ys = f->ymax - f->ymin;
        double xc = (f->xmax + f->xmin) / 2, yc = (f->ymax + f->ymin) / 2;
        if (!(xs > 0))
            xs = ys > 0 ? ys : 1;
        if (!(ys > 0))
            ys = xs;
        xs *= 1.08;
        ys *= 1.08;
        double k = fmin(pw / xs, ph / ys);
        xs = pw / k;
        ys = ph / k;
        double step = nice_step(fmax(xs / fmax(1, floor(pw / (c->th * 5))),
                                     ys / fmax(1, floor(ph / (c->th * 2.6)))));
        L->x.min = xc - xs / 2;
        L->x.max = xc + xs / 2;
        L->y.min = yc - ys / 2;
        L->y.max = yc + ys / 2;
        L->x.step = L->y.step = step;
        for (int it = 0; it < 8; it++) {
            axis_ticks(&L->x);
            if (!x_overlaps(c->cr, L, &L->x, pw))
                break;
            L->x.step = L->y.step = next_step(L->x.step);
        }
        axis_ticks(&L->y);
    } else if (f->kind == TL_FIG_BARS) {
        axis_bars_x(&L->x, f);
    } else {
        x_axis_fit(c, pw);
    }
    L->pub.xmin = L->x.min;
    L->pub.xmax = L->x.max;
    L->pub.ymin = L->y.min;
    L->pub.ymax = L->y.max;
    L->pub.y2min = L->y2.min;
    L->pub.y2max = L->y2.max;
    /* label boxes */
    cairo_t *cr = c->cr;
    memset(L->pub.title, 0, sizeof L->pub.title);
    memset(L->pub.xlabel, 0, sizeof L->pub.xlabel);
    memset(L->pub.ylabel, 0, sizeof L->pub.ylabel);
    memset(L->pub.y2label, 0, sizeof L->pub.y2label);
    memset(L->pub.colorbar, 0, sizeof L->pub.colorbar);
    fit_title(cr, L, f->title, c->W - 2 * c->pad);
    if (L->title[0]) {
        double w = rd_text_width(cr, L->fs_title, L->title);
        /* centred over the plot, but inside the figure's margins */
        double tx = fmin(fmax(x0 + (pw - w) / 2, c->pad), c->W - c->pad - w);
        set_box(L->pub.title, tx, y0 - 5 * u - c->title_h, w, c->title_h);
    }
    double below = y0 + ph + c->tick + c->tgap + c->th;
    if (f->xlabel[0]) {
        double w = rd_text_width(cr, L->fs_label, f->xlabel);
        set_box(L->pub.xlabel, x0 + (pw - w) / 2, below + 4 * u, w, c->lab_h);
        below += 4 * u + c->lab_h;
    }
    if (f->ylabel[0]) {
        double w = rd_text_width(cr, L->fs_label, f->ylabel);
        double x = x0 - c->tick - c->tgap - max_label_w(cr, L->fs_tick, &L->y) - 4 * u - c->lab_h;
        set_box(L->pub.ylabel, x, y0 + (ph - w) / 2, c->lab_h, w);
    }
    double right = x0 + pw;
    if (f->has_right) {
        right += c->tick + c->tgap + max_label_w(cr, L->fs_tick, &L->y2);
        if (f->y2label[0]) {
            double w = rd_text_width(cr, L->fs_label, f->y2label);
            set_box(L->pub.y2label, right + 4 * u, y0 + (ph - w) / 2, c->lab_h, w);
            right += 4 * u + c->lab_h;
        }
    }
    if (f->has_heat) {
        double w = 10 * u + c->tick + c->tgap + max_label_w(cr, L->fs_tick, &L->z) +
                   (f->zlabel[0] ? 4 * u + c->lab_h : 0);
        set_box(L->pub.colorbar, right + 10 * u, y0, w, ph);
        right += 10 * u + w;
    }
    memset(L->pub.legend, 0, sizeof L->pub.legend);
    if (c->legend_out == 1)
        set_box(L->pub.legend, right + 8 * u, y0, c->leg_w, c->leg_h);
    else if (c->legend_out == 2)
        set_box(L->pub.legend, x0 + (pw - c->leg_w) / 2, below + 6 * u, c->leg_w, c->leg_h);
}

/* ---- legend placement inside the plot: where it hides no data --------- */

typedef struct hit_ctx {
    const rd_layout *L;
    double box[4]; /* x0, y0, x1, y1 */
    int right;
    size_t hits;
} hit_ctx;

/* Liang-Barsky: does segment p-q meet the box? */
static int seg_hits(const double b[4], double px, double py, double qx, double qy)
{
    double t0 = 0, t1 = 1, dx = qx - px, dy = qy - py;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {px - b[0], b[2] - px, py - b[1], b[3] - py};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = fmax(t0, t);
        else
            t1 = fmin(t1, t);
        if (t0 > t1)
            return 0;
    }
    return 1;
}

static void hit_piece(void *ctx, const double *x, const double *y, size_t n,
                      int color)
{
    hit_ctx *h = ctx;
    (void)color;
    double px, py, qx, qy;
    rd_project(h->L, x[0], y[0], h->right, &px, &py);
    if (n == 1)
        h->hits += seg_hits(h->box, px, py, px, py);
    for (size_t i = 1; i < n; i++) {
        rd_project(h->L, x[i], y[i], h->right, &qx, &qy);
        h->hits += seg_hits(h->box, px, py, qx, qy);
        px = qx;
        py = qy;
    }
}

/* Bars under the box (x0, y0, x1, y1). */
static size_t bar_hits(const rd_fig *f, const rd_layout *L, const double b[4])
{
    size_t hits = 0;
    for (size_t k = 0; k < f->ncurves; k++) {
        const rd_curve *c = &f->c[k];
        for (size_t r = 0; r < c->n; r++) {
            double q[4];
            if (rd_bar_box(&L->pub, f->ncurves, k, c->x[r], c->y[r], q) != 0)
                continue;
            hits += !(q[0] + q[2] < b[0] || q[0] > b[2] || q[1] + q[3] < b[1] || q[1] > b[3]);
        }
    }
    return hits;
}

static size_t legend_hits(const rd_fig *f, const rd_layout *L, const double b[4])
{
    hit_ctx h = {L, {b[0], b[1], b[0] + b[2], b[1] + b[3]}, 0, 0};
    double m = 3 * L->lw; /* a line is drawn wide */
    h.box[0] -= m;
    h.box[1] -= m;
    h.box[2] += m;
    h.box[3] += m;
    if (f->kind == TL_FIG_BARS)
        return bar_hits(f, L, h.box);
    for (size_t k = 0; k < f->ncurves; k++) {
        if (f->c[k].heat)
            continue;
        h.right = f->c[k].right;
        rd_curve_pieces(f, &f->c[k], hit_piece, &h);
    }
    const double *p = L->pub.plot;
    for (size_t i = 0; i < f->nmarks; i++) {
        const rd_mark *mk = &f->m[i];
        double ax, ay, bx, by;
        rd_project(L, mk->x, mk->y, mk->right, &ax, &ay);
        if (mk->kind == RD_MARK_VLINE) {
            h.hits += seg_hits(h.box, ax, p[1], ax, p[1] + p[3]);
        } else if (mk->kind == RD_MARK_ARROW) {
            rd_project(L, mk->x2, mk->y2, 0, &bx, &by);
            h.hits += seg_hits(h.box, ax, ay, bx, by);
        } else {
            double r = 12 * L->u;
            double pb[4] = {ax - r, ay - r, ax + r, ay + r};
            h.hits += !(pb[2] < h.box[0] || pb[0] > h.box[2] || pb[3] < h.box[1] ||
                        pb[1] > h.box[3]);
        }
    }
    if (f->has_thr) {
        double ax, ay;
        rd_project(L, 0, f->thr, 0, &ax, &ay);
        h.hits += seg_hits(h.box, p[0], ay, p[0] + p[2], ay);
    }
    if (f->has_body) {
        double ax, ay, bx, by;
        rd_project(L, -f->body_r, f->body_r, 0, &ax, &ay);
        rd_project(L, f->body_r, -f->body_r, 0, &bx, &by);
        h.hits += !(bx < h.box[0] || ax > h.box[2] || by < h.box[1] || ay > h.box[3]);
    }
    return h.hits;
}

size_t rd_curve_hits(const rd_fig *f, const rd_layout *L, const double b[4])
{
    double m = L->lw;
    hit_ctx h = {L, {b[0] - m, b[1] - m, b[0] + b[2] + m, b[1] + b[3] + m}, 0, 0};
    if (f->kind == TL_FIG_BARS)
        return bar_hits(f, L, h.box);
    for (size_t k = 0; k < f->ncurves; k++) {
        if (f->c[k].heat)
            continue;
        h.right = f->c[k].right;
        rd_curve_pieces(f, &f->c[k], hit_piece, &h);
    }
    return h.hits;
}

static int place_legend_inside(lay_ctx *c)
{
    rd_layout *L = c->L;
    const double *p = L->pub.plot;
    double m = 6 * L->u, w = c->leg_w, h = c->leg_h;
    if (w + 2 * m > p[2] || h + 2 * m > p[3])
        return 0;
    double xl = p[0] + m, xr = p[0] + p[2] - m - w, xc = p[0] + (p[2] - w) / 2;
    double yt = p[1] + m, yb = p[1] + p[3] - m - h, yc = p[1] + (p[3] - h) / 2;
    const double cand[8][2] = {{xr, yt}, {xl, yt}, {xr, yb}, {xl, yb},
                               {xc, yt}, {xc, yb}, {xr, yc}, {xl, yc}};
    for (int i = 0; i < 8; i++) {
        double b[4] = {cand[i][0], cand[i][1], w, h};
        if (legend_hits(c->f, L, b) == 0) {
            set_box(L->pub.legend, b[0], b[1], w, h);
            return 1;
        }
    }
    return 0;
}

static void lay_all(lay_ctx *c)
{
    rd_layout *L = c->L;
    const rd_fig *f = c->f;
    memset(&L->x, 0, sizeof L->x);
    memset(&L->y, 0, sizeof L->y);
    /* first pass: rough x labels for the right margin */
    if (f->kind == TL_FIG_BARS)
        axis_bars_x(&L->x, f);
    else
        axis_loose(&L->x, f->xmin, f->xmax, 5);
    margins(c);
    double ah = c->H - c->top_m - c->bottom_m;
    y_axes(c, ah);
    margins(c);
    if (c->legend_out == 2) {
        legend_size(c, c->W - c->left_m - c->right_m);
        margins(c);
        ah = c->H - c->top_m - c->bottom_m;
        y_axes(c, ah);
    }
    place_plot(c);
    if (f->kind != TL_FIG_MAP) {
        /* y labels may have changed width (orbit: equal scales) */
        margins(c);
        place_plot(c);
    }
}

tl_status rd_layout_make(const rd_fig *f, const tl_render_opts *o,
                         rd_layout *L, tl_error *err)
{
    tl_status st = rd_check_opts(o, err);
    if (st != TL_OK)
        return st;
    memset(L, 0, sizeof *L);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
    cairo_t *cr = cairo_create(s);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        cairo_destroy(cr);
        cairo_surface_destroy(s);
        return tl_error_set(err, TL_ENOMEM, "figure: cannot create a cairo context");
    }
    lay_ctx c = {0};
    c.cr = cr;
    c.f = f;
    c.L = L;
    c.W = L->pub.width_px = (int)lround(o->width_mm / 25.4 * o->dpi);
    c.H = L->pub.height_px = (int)lround(o->height_mm / 25.4 * o->dpi);
    double u = L->u = o->dpi / 72.0;
    L->mono = o->mono != 0;
    L->fs_title = 11 * u;
    L->fs_label = 9 * u;
    L->fs_tick = 8 * u;
    L->fs_leg = 8 * u;
    L->lw = 1.1 * u;
    c.pad = 6 * u;
    c.tick = 3.5 * u;
    c.tgap = 2 * u;
    c.th = text_height(cr, L->fs_tick);
    c.lab_h = text_height(cr, L->fs_label);
    c.title_h = text_height(cr, L->fs_title);
    c.legend_out = f->kind == TL_FIG_MAP && f->nleg > 0 ? 2 : 0;
    legend_size(&c, 0);
    lay_all(&c);
    if (f->nleg > 0 && c.legend_out == 0) {
        L->legend_inside = place_legend_inside(&c);
        if (!L->legend_inside) {
            /* beside the plot; below it if that leaves the plot too narrow */
            c.legend_out = 1;
            lay_all(&c);
            if (L->pub.plot[2] < 0.55 * c.W) {
                c.legend_out = 2;
                lay_all(&c);
            }
        }
    }
    rd_place_labels(cr, f, L);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return TL_OK;
}

void rd_project(const rd_layout *L, double x, double y, int right, double *px,
                double *py)
{
    const double *p = L->pub.plot;
    const rd_axis *ay = right ? &L->y2 : &L->y;
    *px = p[0] + (x - L->x.min) / (L->x.max - L->x.min) * p[2];
    *py = p[1] + p[3] - (y - ay->min) / (ay->max - ay->min) * p[3];
}

void tl_render_project(const tl_render_layout *l, double x, double y, int right,
                       double *px, double *py)
{
    const double *p = l->plot;
    double lo = right ? l->y2min : l->ymin, hi = right ? l->y2max : l->ymax;
    *px = p[0] + (x - l->xmin) / (l->xmax - l->xmin) * p[2];
    *py = p[1] + p[3] - (y - lo) / (hi - lo) * p[3];
}

int rd_bar_box(const tl_render_layout *l, size_t n, size_t i, double k,
               double v, double box[4])
{
    if (!isfinite(k) || !isfinite(v) || n == 0 || i >= n)
        return -1;
    double x0, x1, px0, py0, px1, py1;
    rd_bar_span(n, i, k, &x0, &x1);
    tl_render_project(l, x0, 0, 0, &px0, &py0);
    tl_render_project(l, x1, v, 0, &px1, &py1);
    set_box(box, px0, fmin(py0, py1), px1 - px0, fabs(py1 - py0));
    return 0;
}

int tl_render_bar_rect(const tl_render_layout *l, const tl_figure_def *fig,
                       size_t i, double k, double v, double box[4])
{
    if (!l || !fig || fig->kind != TL_FIG_BARS || fig->ncurves > TL_FIG_MAX_CURVES)
        return -1;
    return rd_bar_box(l, fig->ncurves, i, k, v, box);
}

tl_status tl_render_layout_get(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, tl_render_layout *out,
                               tl_error *err)
{
    tl_render_opts def;
    if (!o) {
        tl_render_opts_default(&def);
        o = &def;
    }
    rd_fig f;
    tl_status st = rd_resolve(fig, res, o, &f, err);
    if (st != TL_OK)
        return st;
    rd_layout L;
    st = rd_layout_make(&f, o, &L, err);
    if (st == TL_OK && out)
        *out = L.pub;
    rd_fig_free(&f);
    return st;
}
