/* trajlab render: a figure as text for the terminal: Unicode braille
 * (2 x 4 dots a cell), or plain ASCII when the locale is not UTF-8.
 * The dot mapping is documented in render.h so that tests can derive the
 * expected picture on their own.
 */
#include "render/render_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PV_MAX_CELLS 1000

typedef struct pv_buf {
    char *s;
    size_t n, cap;
    int ok;
} pv_buf;

static void pv_add(pv_buf *b, const char *fmt, ...)
{
    if (!b->ok)
        return;
    va_list ap;
    va_start(ap, fmt);
    char tmp[1024];
    int k = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (k < 0)
        k = 0;
    size_t len = (size_t)k < sizeof tmp ? (size_t)k : sizeof tmp - 1;
    if (b->n + len + 1 > b->cap) {
        size_t cap = (b->n + len + 1) * 2;
        char *ns = realloc(b->s, cap);
        if (!ns) {
            b->ok = 0;
            return;
        }
        b->s = ns;
        b->cap = cap;
    }
    memcpy(b->s + b->n, tmp, len);
    b->n += len;
    b->s[b->n] = '\0';
}

/* ASCII only: every UTF-8 multi-byte character becomes '?'. */
static void pv_text(pv_buf *b, const char *s, int utf8)
{
    if (utf8) {
        pv_add(b, "%s", s);
        return;
    }
    char tmp[RD_TEXT];
    size_t k = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p && k + 1 < sizeof tmp; p++) {
        if (*p < 0x80)
            tmp[k++] = (char)*p;
        else if ((*p & 0xC0) != 0x80)
            tmp[k++] = '?';
    }
    tmp[k] = '\0';
    pv_add(b, "%s", tmp);
}

typedef struct pv_canvas {
    int w, h; /* dots */
    unsigned char *dot;
    double xmin, xmax, ymin, ymax, y2min, y2max;
    int right;
} pv_canvas;

static void pv_set(pv_canvas *c, long i, long j)
{
    if (i >= 0 && i < c->w && j >= 0 && j < c->h)
        c->dot[(size_t)j * (size_t)c->w + (size_t)i] = 1;
}

static void pv_dot_of(const pv_canvas *c, double x, double y, long *i, long *j)
{
    double lo = c->right ? c->y2min : c->ymin, hi = c->right ? c->y2max : c->ymax;
    *i = lround((x - c->xmin) / (c->xmax - c->xmin) * (c->w - 1));
    *j = lround((hi - y) / (hi - lo) * (c->h - 1));
}

/* Bresenham between two dots. */
static void pv_line(pv_canvas *c, long x0, long y0, long x1, long y1)
{
    long dx = labs(x1 - x0), dy = -labs(y1 - y0);
    long sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, e = dx + dy;
    for (;;) {
        pv_set(c, x0, y0);
        if (x0 == x1 && y0 == y1)
            break;
        long e2 = 2 * e;
        if (e2 >= dy) {
            e += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            e += dx;
            y0 += sy;
        }
    }
}

static void pv_piece(void *ctx, const double *x, const double *y, size_t n,
                     int color)
{
    pv_canvas *c = ctx;
    (void)color;
    long pi = 0, pj = 0;
    for (size_t k = 0; k < n; k++) {
        long i, j;
        pv_dot_of(c, x[k], y[k], &i, &j);
        if (k == 0)
            pv_set(c, i, j);
        else
            pv_line(c, pi, pj, i, j);
        pi = i;
        pj = j;
    }
}

/* Heat cells at or above the middle of the value range: all their dots. */
static void pv_heat(pv_canvas *c, const rd_fig *f, const rd_curve *h)
{
    double mid = (f->zmin + f->zmax) / 2;
    for (size_t k = 0; k < h->n; k++) {
        if (!(h->z[k] >= mid) || !isfinite(h->x[k]) || !isfinite(h->y[k]))
            continue;
        long i0, j0, i1, j1;
        pv_dot_of(c, h->x[k] - h->cell_w / 2, h->y[k] + h->cell_h / 2, &i0, &j0);
        pv_dot_of(c, h->x[k] + h->cell_w / 2, h->y[k] - h->cell_h / 2, &i1, &j1);
        for (long j = j0; j < j1 || j == j0; j++)
            for (long i = i0; i < i1 || i == i0; i++)
                pv_set(c, i, j);
    }
}

/* Bar charts: the bar of curve i at category k, value v, fills the dot
 * columns from its left edge's up to (not with) its right edge's, so that
 * neighbours do not merge (one column when they are the same), in the rows
 * from j(0) to j(v), both included. */
static void pv_bars(pv_canvas *c, const rd_fig *f)
{
    c->right = 0;
    for (size_t i = 0; i < f->ncurves; i++) {
        const rd_curve *cv = &f->c[i];
        for (size_t r = 0; r < cv->n; r++) {
            double k = cv->x[r], v = cv->y[r], x0, x1;
            if (!isfinite(k) || !isfinite(v))
                continue;
            rd_bar_span(f->ncurves, i, k, &x0, &x1);
            long i0, j0, i1, j1;
            pv_dot_of(c, x0, 0, &i0, &j0);
            pv_dot_of(c, x1, v, &i1, &j1);
            long jlo = j0 < j1 ? j0 : j1, jhi = j0 < j1 ? j1 : j0;
            for (long di = i0; di < i1 || di == i0; di++)
                for (long dj = jlo; dj <= jhi; dj++)
                    pv_set(c, di, dj);
        }
    }
}

static int pv_chars(const char *s)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xC0) != 0x80;
    return n;
}

/* Bar charts, the last line: each category's name centred on the cell of
 * its group's centre, one space at least between names; a name that does
 * not fit is left out. */
static void pv_categories(pv_buf *b, const rd_fig *f, const pv_canvas *c, int cols,
                          int gw, int utf8)
{
    pv_add(b, "%*s ", gw, "");
    int at = 0, placed = 0;
    for (int k = f->kmin; k <= f->kmax; k++) {
        const char *s = f->cat[k - 1];
        int len = pv_chars(s);
        long i, j;
        pv_dot_of(c, k, 0, &i, &j);
        int start = (int)(i / 2) - len / 2, min = placed ? at + 1 : 0;
        if (start < min)
            start = min;
        if (len == 0 || start + len > cols)
            continue;
        pv_add(b, "%*s", start - at, "");
        pv_text(b, s, utf8);
        at = start + len;
        placed = 1;
    }
    pv_add(b, "\n");
}

static void widen(double *lo, double *hi)
{
    if (*hi > *lo)
        return;
    double d = *lo != 0 ? fabs(*lo) * 0.1 : 1.0;
    *lo -= d;
    *hi += d;
}

/* Cell (cx, cy): braille U+2800 + bits, dots 1-8 as in Unicode. */
static void pv_cell(pv_buf *b, const pv_canvas *c, int cx, int cy, int utf8)
{
    static const unsigned bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    unsigned v = 0, top = 0, bottom = 0;
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 2; k++)
            if (c->dot[(size_t)(4 * cy + r) * (size_t)c->w + (size_t)(2 * cx + k)]) {
                v |= bit[r][k];
                if (r < 2)
                    top = 1;
                else
                    bottom = 1;
            }
    if (utf8) {
        unsigned cp = 0x2800 + v;
        pv_add(b, "%c%c%c", (char)(0xE0 | (cp >> 12)), (char)(0x80 | ((cp >> 6) & 0x3F)),
               (char)(0x80 | (cp & 0x3F)));
    } else {
        pv_add(b, "%c", top && bottom ? ':' : top ? '\'' : bottom ? '.' : ' ');
    }
}

typedef struct pv_styled pv_styled;
static void ps_cell(pv_buf *b, const pv_styled *p, int cx, int cy);

/* st: the styled preview's cells instead of c's dots */
static void pv_compose(pv_buf *b, const rd_fig *f, const pv_canvas *c, int cols,
                       int rows, int utf8, const pv_styled *st)
{
    char ytop[32], ybot[32], xl[32], xr[32];
    snprintf(ytop, sizeof ytop, "%.4g", c->ymax);
    snprintf(ybot, sizeof ybot, "%.4g", c->ymin);
    snprintf(xl, sizeof xl, "%.4g", c->xmin);
    snprintf(xr, sizeof xr, "%.4g", c->xmax);
    int gw = (int)(strlen(ytop) > strlen(ybot) ? strlen(ytop) : strlen(ybot));
    pv_text(b, f->title, utf8);
    if (f->ylabel[0]) {
        pv_add(b, "%s", f->title[0] ? ": " : "");
        pv_text(b, f->ylabel, utf8);
    }
    pv_add(b, "\n");
    for (int r = 0; r < rows; r++) {
        pv_add(b, "%*s ", gw, r == 0 ? ytop : r == rows - 1 ? ybot : "");
        for (int k = 0; k < cols; k++)
            st ? ps_cell(b, st, k, r) : pv_cell(b, c, k, r, utf8);
        pv_add(b, "\n");
    }
    if (f->kind == TL_FIG_BARS) {
        pv_categories(b, f, c, cols, gw, utf8);
        return;
    }
    /* x range under the cells: xmin at the left, xmax ending at the right */
    int used = (int)(strlen(xl) + strlen(xr));
    pv_add(b, "%*s %s", gw, "", xl);
    int room = cols - used;
    if (room >= 1) {
        size_t lab = 0; /* the x label in the middle, if it fits */
        for (const unsigned char *p = (const unsigned char *)f->xlabel; *p; p++)
            lab += (*p & 0xC0) != 0x80;
        if (f->xlabel[0] && (int)lab + 2 <= room) {
            int left = (room - (int)lab) / 2;
            pv_add(b, "%*s", left, "");
            pv_text(b, f->xlabel, utf8);
            pv_add(b, "%*s", room - left - (int)lab, "");
        } else {
            pv_add(b, "%*s", room, "");
        }
    } else {
        pv_add(b, " ");
    }
    pv_add(b, "%s\n", xr);
}

char *tl_render_preview(const tl_figure_def *fig, const tl_result *res,
                        int cols, int rows, int utf8, tl_error *err)
{
    if (cols < 2 || rows < 2 || cols > PV_MAX_CELLS || rows > PV_MAX_CELLS) {
        tl_error_set(err, TL_EINVAL,
                     "preview: %d x %d cells; each side must be 2 to %d", cols,
                     rows, PV_MAX_CELLS);
        return NULL;
    }
    rd_fig f;
    if (rd_resolve(fig, res, NULL, &f, err) != TL_OK)
        return NULL;
    pv_canvas c = {2 * cols, 4 * rows, NULL, f.xmin, f.xmax, f.ymin, f.ymax,
                   f.y2min, f.y2max, 0};
    widen(&c.xmin, &c.xmax);
    widen(&c.ymin, &c.ymax);
    if (f.has_right)
        widen(&c.y2min, &c.y2max);
    c.dot = calloc((size_t)c.w * (size_t)c.h, 1);
    pv_buf b = {NULL, 0, 0, c.dot != NULL};
    if (c.dot && f.kind == TL_FIG_BARS) {
        pv_bars(&c, &f);
        pv_compose(&b, &f, &c, cols, rows, utf8, NULL);
    } else if (c.dot) {
        for (size_t k = 0; k < f.ncurves; k++) {
            if (f.c[k].heat) {
                pv_heat(&c, &f, &f.c[k]);
                continue;
            }
            c.right = f.c[k].right;
            rd_curve_pieces(&f, &f.c[k], pv_piece, &c);
        }
        pv_compose(&b, &f, &c, cols, rows, utf8, NULL);
    }
    free(c.dot);
    rd_fig_free(&f);
    if (!b.ok) {
        free(b.s);
        tl_error_set(err, TL_ENOMEM, "preview: out of memory");
        return NULL;
    }
    return b.s;
}

/* ---- the styled preview: one dot pattern (ASCII: one character) a curve */

#define PV_HEAT 0x100 /* owner bit of heat-map cells */

static const unsigned pv_patterns[8] = {0xFF, 0x3F, 0x55, 0x2F, 0x0F, 0x11, 0x77, 0x33};
static const char pv_sym[] = "*o+x%@=~";

unsigned tl_render_preview_pattern(int k)
{
    return pv_patterns[((k % 8) + 8) % 8];
}

struct pv_styled {
    pv_canvas c;
    unsigned short *own; /* per dot: the curves (bit k) that set it */
    unsigned pattern;
    unsigned bit;
    unsigned long step; /* dots visited along the current curve */
    int utf8;
};

static void ps_visit(pv_styled *p, long i, long j)
{
    unsigned on = !p->utf8 || ((p->pattern >> (p->step % 8)) & 1u);
    p->step++;
    if (on && i >= 0 && i < p->c.w && j >= 0 && j < p->c.h)
        p->own[(size_t)j * (size_t)p->c.w + (size_t)i] |= (unsigned short)p->bit;
}

/* Bresenham from (x0, y0), not visited again, to (x1, y1). */
static void ps_line(pv_styled *p, long x0, long y0, long x1, long y1)
{
    long dx = labs(x1 - x0), dy = -labs(y1 - y0);
    long sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, e = dx + dy;
    while (!(x0 == x1 && y0 == y1)) {
        long e2 = 2 * e;
        if (e2 >= dy) {
            e += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            e += dx;
            y0 += sy;
        }
        ps_visit(p, x0, y0);
    }
}

static void ps_piece(void *ctx, const double *x, const double *y, size_t n, int color)
{
    pv_styled *p = ctx;
    (void)color;
    long pi = 0, pj = 0;
    for (size_t k = 0; k < n; k++) {
        long i, j;
        pv_dot_of(&p->c, x[k], y[k], &i, &j);
        if (k == 0)
            ps_visit(p, i, j);
        else
            ps_line(p, pi, pj, i, j);
        pi = i;
        pj = j;
    }
}

static void ps_cell(pv_buf *b, const pv_styled *p, int cx, int cy)
{
    static const unsigned bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    unsigned v = 0, owners = 0;
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 2; k++) {
            unsigned o = p->own[(size_t)(4 * cy + r) * (size_t)p->c.w + (size_t)(2 * cx + k)];
            if (o) {
                v |= bit[r][k];
                owners |= o;
            }
        }
    if (p->utf8) {
        unsigned cp = 0x2800 + v;
        pv_add(b, "%c%c%c", (char)(0xE0 | (cp >> 12)), (char)(0x80 | ((cp >> 6) & 0x3F)),
               (char)(0x80 | (cp & 0x3F)));
        return;
    }
    int k = -1, n = 0;
    for (int i = 0; i < 9; i++)
        if (owners & (1u << i)) {
            k = i;
            n++;
        }
    pv_add(b, "%c", n == 0 ? ' ' : n > 1 ? '#' : (owners & PV_HEAT) ? ':' : pv_sym[k % 8]);
}

/* The legend's name of curve c: its legend entry, else the y axis label. */
static const char *ps_name(const rd_fig *f, const rd_curve *c)
{
    if (c->leg >= 0 && (size_t)c->leg < f->nleg)
        return f->leg[c->leg].text;
    return f->ylabel;
}

static void ps_legend(pv_buf *b, const rd_fig *f, int utf8)
{
    int k = 0, n = 0;
    for (size_t i = 0; i < f->ncurves; i++)
        n += !f->c[i].heat;
    if (n < 2 && f->nleg == 0)
        return;
    for (size_t i = 0; i < f->ncurves; i++) {
        const rd_curve *c = &f->c[i];
        if (c->heat)
            continue;
        pv_add(b, "  ");
        unsigned pat = tl_render_preview_pattern(k);
        for (int cell = 0; cell < 4; cell++) {
            if (utf8) {
                unsigned v = (((pat >> (2 * cell)) & 1u) ? 0x02u : 0u) |
                             (((pat >> (2 * cell + 1)) & 1u) ? 0x10u : 0u);
                unsigned cp = 0x2800 + v;
                pv_add(b, "%c%c%c", (char)(0xE0 | (cp >> 12)),
                       (char)(0x80 | ((cp >> 6) & 0x3F)), (char)(0x80 | (cp & 0x3F)));
            } else {
                pv_add(b, "%c", pv_sym[k % 8]);
            }
        }
        pv_add(b, " ");
        pv_text(b, ps_name(f, c), utf8);
        if (c->right && f->has_right) {
            char r[80];
            snprintf(r, sizeof r, " (%s %.4g..%.4g)", f->ru ? "правая ось" : "right axis",
                     f->y2min, f->y2max);
            pv_text(b, r, utf8);
        }
        pv_add(b, "\n");
        k++;
    }
}

char *tl_render_preview_styled(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, int cols, int rows,
                               int utf8, tl_error *err)
{
    if (cols < 2 || rows < 2 || cols > PV_MAX_CELLS || rows > PV_MAX_CELLS) {
        tl_error_set(err, TL_EINVAL,
                     "preview: %d x %d cells; each side must be 2 to %d", cols,
                     rows, PV_MAX_CELLS);
        return NULL;
    }
    rd_fig f;
    if (rd_resolve(fig, res, o, &f, err) != TL_OK)
        return NULL;
    pv_styled p = {{2 * cols, 4 * rows, NULL, f.xmin, f.xmax, f.ymin, f.ymax, f.y2min,
                    f.y2max, 0},
                   NULL, 0, 0, 0, utf8};
    widen(&p.c.xmin, &p.c.xmax);
    widen(&p.c.ymin, &p.c.ymax);
    if (f.has_right) {
        widen(&p.c.y2min, &p.c.y2max);
        /* as in the figure files: the right axis reaches higher, so that
         * the two curves' maxima lie apart */
        p.c.y2max += 0.3 * (p.c.y2max - p.c.y2min);
    }
    size_t nd = (size_t)p.c.w * (size_t)p.c.h;
    p.own = calloc(nd, sizeof *p.own);
    p.c.dot = calloc(nd, 1);
    pv_buf b = {NULL, 0, 0, p.own != NULL && p.c.dot != NULL};
    if (b.ok && f.kind == TL_FIG_BARS) {
        /* bars: the plain picture, every bar solid */
        pv_bars(&p.c, &f);
        pv_compose(&b, &f, &p.c, cols, rows, utf8, NULL);
    } else if (b.ok) {
        int k = 0;
        for (size_t i = 0; i < f.ncurves; i++) {
            if (f.c[i].heat) {
                pv_heat(&p.c, &f, &f.c[i]);
                continue;
            }
            p.c.right = f.c[i].right;
            p.pattern = tl_render_preview_pattern(k);
            p.bit = 1u << (k % 8);
            p.step = 0;
            rd_curve_pieces(&f, &f.c[i], ps_piece, &p);
            k++;
        }
        for (size_t i = 0; i < nd; i++)
            if (p.c.dot[i])
                p.own[i] |= PV_HEAT;
        pv_compose(&b, &f, &p.c, cols, rows, utf8, &p);
        ps_legend(&b, &f, utf8);
    }
    free(p.own);
    free(p.c.dot);
    rd_fig_free(&f);
    if (!b.ok) {
        free(b.s);
        tl_error_set(err, TL_ENOMEM, "preview: out of memory");
        return NULL;
    }
    return b.s;
}
