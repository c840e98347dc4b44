/* trajlab render: internal types shared by the render files.
 *
 * A figure goes through three stages:
 *   resolve.c  figure def + result -> rd_fig: the data in shown units
 *              (maps: degrees), marks, legend entries; all validation;
 *   layout.c   rd_fig + size -> rd_layout: plot area, ticks, legend place;
 *   draw.c     rd_fig + rd_layout -> cairo drawing (any surface).
 * output.c writes PNG (libpng), SVG and PDF; preview.c draws text.
 */
#ifndef TL_RENDER_IMPL_H
#define TL_RENDER_IMPL_H

#include <cairo.h>

#include "render/render.h"

#define RD_NPAL 9
#define RD_MAX_LEG 16
/* a figure's curves, and as many again for an overlay run (render.h) */
#define RD_MAX_CURVES (2 * TL_FIG_MAX_CURVES)
#define RD_MAX_MARKS (TL_FIG_MAX_MARKS + TL_FIG_MAX_CURVES)
#define RD_MAX_TICKS 64
#define RD_TEXT 160
/* bar charts: categories 1 .. RD_MAX_CATS; a group of bars is
 * RD_BAR_GROUP category units wide, centred on its category */
#define RD_MAX_CATS 32
#define RD_BAR_GROUP 0.8


typedef enum rd_mark_kind {
    RD_MARK_VLINE, /* event: vertical line at x */
    RD_MARK_START, /* a curve's first point */
    RD_MARK_POINT, /* labelled point */
    RD_MARK_ARROW  /* impulse arrow from (x, y) to (x2, y2) */
} rd_mark_kind;

typedef struct rd_mark {
    rd_mark_kind kind;
    double x, y, x2, y2; /* shown units */
    int color;           /* palette index (start marks), -1: black */
    int right;           /* start mark of a right-axis curve */
    char label[RD_TEXT]; /* "" for none */
} rd_mark;

typedef struct rd_curve {
    const tl_fig_curve *def;
    size_t n;
    double *x, *y, *z; /* shown units, owned; z for heat maps only */
    int *color;        /* palette index per point when grouped, or NULL */
    int base_color;
    int leg; /* index of its (first) legend entry, -1: none */
    int right, heat, conic;
    tl_curve_style style; /* resolved: never TL_CURVE_AUTO */
    double cell_w, cell_h; /* heat-map cell size */
    int overlay;           /* from the overlay run: drawn dashed */
} rd_curve;

/* a grouped curve with more groups gets one legend entry for them all */
#define RD_LEG_GROUPS 6

typedef struct rd_legend_entry {
    char text[RD_TEXT];
    int color;
    int ncolors; /* > 1: a range of groups, colours color .. color + ncolors - 1 */
    tl_curve_style style;
    int overlay; /* names the overlay run: a dashed sample */
} rd_legend_entry;

typedef struct rd_fig {
    const tl_figure_def *def;
    tl_fig_kind kind;
    int ru;
    const char *(*translate)(const char *text);
    const tl_polylines *coast;
    size_t ncurves;
    rd_curve c[RD_MAX_CURVES];
    size_t nmarks;
    rd_mark m[RD_MAX_MARKS];
    int has_right, has_heat, has_thr, has_body;
    int has_overlay;  /* o->overlay: its curves follow the figure's own */
    double thr, body_r;
    char thr_label[RD_TEXT], body_label[RD_TEXT];
    char title[3 * RD_TEXT]; /* with the caption (tl_render_opts.caption) */
    char xlabel[RD_TEXT], ylabel[RD_TEXT], y2label[RD_TEXT], zlabel[RD_TEXT];
    /* data ranges of the finite values (left, right, heat values) */
    double xmin, xmax, ymin, ymax, y2min, y2max, zmin, zmax;
    int y_int, y2_int; /* every value on that axis is a whole number */
    size_t nleg;
    rd_legend_entry leg[RD_MAX_LEG];
    /* bar charts: categories kmin .. kmax (x = k), named cat[k - 1] */
    int kmin, kmax;
    char cat[RD_MAX_CATS][RD_TEXT];
} rd_fig;

/* Resolves and validates; on error frees what it took and sets err. */
tl_status rd_resolve(const tl_figure_def *def, const tl_result *res,
                     const tl_render_opts *o, rd_fig *f, tl_error *err);
void rd_fig_free(rd_fig *f);

/* Visits the curve as polyline pieces in data coordinates, split at NaN,
 * at map wraps (|dlon| > 180 deg: each piece runs to the map edge) and at
 * colour changes; step curves come out as their steps. */
typedef void (*rd_piece_fn)(void *ctx, const double *x, const double *y,
                            size_t n, int color);
void rd_curve_pieces(const rd_fig *f, const rd_curve *c, rd_piece_fn fn,
                     void *ctx);

typedef struct rd_axis {
    double min, max, step;
    size_t nt;
    double t[RD_MAX_TICKS];
    char lab[RD_MAX_TICKS][32];
} rd_axis;

typedef struct rd_layout {
    tl_render_layout pub;
    double u; /* pixels per point */
    double fs_title, fs_label, fs_tick, fs_leg, lw;
    rd_axis x, y, y2, z;
    int legend_inside;
    int mono; /* black lines with dashes and markers */
    /* the labels inside the plot: mark i's box (w = 0: none), and the
     * threshold's; text boxes {x, y, w, h}, upright ones rotated */
    double mlab[RD_MAX_MARKS][4];
    double thr_lab[4];
    double leg_x[RD_MAX_LEG], leg_y[RD_MAX_LEG]; /* baseline-left of sample */
    double leg_row;
    char title[3 * RD_TEXT]; /* the title as drawn: shortened to fit */
} rd_layout;

/* The face of every text (font.c): made once, shared by all threads; NULL
 * only when out of memory (cairo then keeps its own default). */
cairo_font_face_t *rd_font_face(void);
/* A pixel buffer of at least n bytes, the calling thread's own, kept for
 * its next figure; NULL when out of memory. */
unsigned char *rd_pixels(size_t n);
/* The zlib stream (RFC 1950) of the unfiltered PNG rows of a w x h RGB24
 * cairo image (deflate.c): *out is malloc'd, *nout bytes; -1 when out of
 * memory. */
int rd_png_deflate(const unsigned char *pix, int stride, int w, int h, unsigned char **out,
                   size_t *nout);
/* Drops the face and the calling thread's buffer (tl_render_shutdown). */
void rd_font_release(void);

/* Font, size and options set on cr for text: the same everywhere. */
void rd_font(cairo_t *cr, double size);
double rd_text_width(cairo_t *cr, double size, const char *s);

tl_status rd_layout_make(const rd_fig *f, const tl_render_opts *o,
                         rd_layout *L, tl_error *err);
void rd_project(const rd_layout *L, double x, double y, int right, double *px,
                double *py);

/* Bar charts: the left and right edges (category units) of the bar of
 * curve i of n at category k. */
void rd_bar_span(size_t n, size_t i, double k, double *x0, double *x1);
/* Bar charts: the box {x, y, w, h} in pixels of the bar of curve i of n
 * at category k with value v (shown units), unrounded; 0, or -1 when there
 * is no bar (k or v not finite). */
int rd_bar_box(const tl_render_layout *l, size_t n, size_t i, double k,
               double v, double box[4]);

/* How many curve segments (and points) of the figure meet the box
 * {x, y, w, h} in pixels, widened by a line's width. */
size_t rd_curve_hits(const rd_fig *f, const rd_layout *L, const double b[4]);
/* Places the labels inside the plot (L->mlab, L->thr_lab, L->pub.labels)
 * once the plot and the legend are placed; cr measures the text. */
void rd_place_labels(cairo_t *cr, const rd_fig *f, rd_layout *L);

/* Draws the whole figure on cr in pixel units (origin top left). */
void rd_draw(cairo_t *cr, const rd_fig *f, const rd_layout *L);

/* Size checks shared by file output and layout. */
tl_status rd_check_opts(const tl_render_opts *o, tl_error *err);

#endif
