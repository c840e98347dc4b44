/* trajlab: figures from result data (cairo), no display needed.
 *
 * A figure is a tl_figure_def (src/engine/figure.h) applied to a tl_result:
 * the renderer looks the named series, columns and summary values up in the
 * result and draws them in the columns' shown units. Output is PNG (written
 * with libpng, with text metadata and no timestamps), SVG or PDF, always
 * through tl_atomic_open(): a file is written whole or not at all. The same
 * input gives the same bytes.
 *
 * Sizes: a figure is width_mm x height_mm; a PNG has
 * round(mm / 25.4 * dpi) pixels per side. SVG and PDF are in points, with
 * the same layout as the PNG (text and lines scale with dpi the same way).
 *
 * Errors: TL_EINVAL with a message naming what is wrong (unknown format,
 * zero size, an unknown series, column or summary value, an empty series,
 * a curve without a finite point, a bad bar-chart category); TL_ENOMEM; TL_ESOLVER when cairo or libpng fail or the
 * file cannot be written (the message says why). No file is left behind.
 */
#ifndef TL_RENDER_H
#define TL_RENDER_H

#include <stddef.h>

#include "figure.h"
#include "result.h"
#include "status.h"

typedef enum tl_format { TL_FMT_PNG = 0, TL_FMT_SVG, TL_FMT_PDF } tl_format;

/* "png", "svg" or "pdf" (case-insensitive) -> *out. TL_EINVAL otherwise,
 * with a message listing the formats. */
tl_status tl_format_parse(const char *name, tl_format *out, tl_error *err);
/* "png", "svg", "pdf": the file-name extension of a format. */
const char *tl_format_ext(tl_format f);

/* One PNG text chunk: key (1..79 printable Latin letters, digits, spaces
 * and punctuation) and a UTF-8 value. ASCII values go into tEXt chunks,
 * others into iTXt; a "Title" chunk with the figure title comes first unless
 * meta has its own. SVG and PDF ignore them (a PDF carries the title). */
typedef struct tl_meta {
    const char *key;
    const char *value;
} tl_meta;

/* Coastlines (or any outlines): rings of lon/lat points in degrees. */
typedef struct tl_polylines {
    size_t nrings;
    size_t *start; /* ring r is points start[r] .. start[r] + count[r] - 1 */
    size_t *count;
    size_t npoints;
    double *lon; /* deg */
    double *lat; /* deg */
} tl_polylines;

/* Parses the outline text format: '#' comment lines, then rings of
 * "lon lat" lines (degrees) separated by one or more blank lines. Pure: no
 * I/O. On error *out is empty and the message names the line. */
tl_status tl_polylines_parse(const char *text, size_t len, tl_polylines *out,
                             tl_error *err);
/* Reads and parses a file (TL_EINVAL naming the path if it cannot). */
tl_status tl_polylines_load(const char *path, tl_polylines *out, tl_error *err);
void tl_polylines_free(tl_polylines *pl);

typedef struct tl_render_opts {
    tl_format format;
    double width_mm, height_mm; /* default 170 x 110: an A4 report figure */
    double dpi;                 /* default 150; PNG pixels only */
    const char *lang;           /* "en" (default) or "ru": the words the
                                   renderer adds itself ("start") */
    const tl_meta *meta;        /* PNG text chunks, in this order */
    size_t nmeta;
    const tl_polylines *coast;  /* drawn on maps; NULL for none */
    /* Applied to every word taken from the figure def and the result
     * (title, axis labels, units, legend, mark, category, group, body and
     * threshold labels) before it is drawn; NULL: none. Units are passed
     * as whole strings ("km/s"). Must return a string (not NULL) that
     * lives while the figure is drawn. */
    const char *(*translate)(const char *text);
    /* Issue 13 (figures a report wants); all off by default: */
    const char *caption;        /* added to the title: what the figure shows
                                   ("variant 7, e = 0.3"), already in the
                                   user's language; NULL: none */
    int mono;                   /* line styles (dashes, markers) that
                                   survive black-and-white printing */
    const tl_result *overlay;   /* a second run drawn on the same axes
                                   (the other method, another variant), or
                                   NULL */
    const char *label;          /* the legend's name of res ("variant 7",
                                   "accurate"), with an overlay */
    const char *overlay_label;  /* and of the overlay ("variant 9", "book") */
} tl_render_opts;

void tl_render_opts_default(tl_render_opts *o);

/* Draws fig from res into path in o->format (o NULL: the defaults). */
tl_status tl_render_file(const tl_figure_def *fig, const tl_result *res,
                         const tl_render_opts *o, const char *path,
                         tl_error *err);

#define TL_RENDER_MAX_LABELS 24

/* The geometry of a figure, in pixels of the PNG (y down), for tests and
 * for tools that annotate figures. A box is {x, y, w, h}; w = 0: absent. */
typedef struct tl_render_layout {
    int width_px, height_px;
    double plot[4];    /* the plot area: curves are clipped to it */
    double legend[4];
    double title[4];
    double xlabel[4];
    double ylabel[4];
    double y2label[4];
    double colorbar[4]; /* the heat-map colour bar with its ticks */
    double xmin, xmax, ymin, ymax; /* axis ranges in shown units */
    double y2min, y2max;           /* second y axis (if any); with one,
                                      the right axis reaches 0.3 of its
                                      data span higher and the left one
                                      as much lower (not below 0 for data
                                      that are not negative; then the
                                      right one lower), before the 4 %
                                      margin: the two curves' maxima and
                                      minima lie apart */
    /* The boxes of the labels the renderer places inside the plot (marks,
     * the threshold, the body disc), in mark order, then the threshold's:
     * each is put where no curve passes when such a place exists. */
    size_t nlabels;
    double labels[TL_RENDER_MAX_LABELS][4];
} tl_render_layout;

tl_status tl_render_layout_get(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, tl_render_layout *out,
                               tl_error *err);
/* The words of a figure as they would be drawn, after translation (o's
 * translate hook): for tests that compare the languages, and for tools
 * that describe a figure in text. */
#define TL_RENDER_TEXT 160
#define TL_RENDER_MAX_TEXTS 32
typedef struct tl_render_texts {
    char title[3 * TL_RENDER_TEXT];
    char xlabel[TL_RENDER_TEXT], ylabel[TL_RENDER_TEXT], y2label[TL_RENDER_TEXT];
    size_t nlegend;                                   /* legend entries */
    char legend[TL_RENDER_MAX_TEXTS][TL_RENDER_TEXT];
    size_t nmarks;                                    /* mark labels */
    char marks[TL_RENDER_MAX_TEXTS][TL_RENDER_TEXT];
} tl_render_texts;

tl_status tl_render_texts_get(const tl_figure_def *fig, const tl_result *res,
                              const tl_render_opts *o, tl_render_texts *out,
                              tl_error *err);

/* Pixel of the data point (x, y) in shown units (right: second y axis). */
void tl_render_project(const tl_render_layout *l, double x, double y,
                       int right, double *px, double *py);

/* Bar charts (TL_FIG_BARS). Every curve's x column holds the category, a
 * whole number 1 to 32 (NaN: the row is no bar; anything else, or two rows
 * of one curve with the same category, is TL_EINVAL), its y column the
 * value. The x axis runs in category units from the smallest category
 * - 0.5 to the largest + 0.5, with a tick at every whole k between,
 * labelled fig->categories[k - 1] or else the number; the y axis has 1-2-5
 * ticks and reaches from 0 to above the highest value; with negative
 * values, from a tick below the lowest of them, and a zero line is drawn.
 * The bar of curve i (0-based, n = fig->ncurves) at category k with value
 * v spans, in data units,
 *   x from k - 0.4 + 0.8 i / n  to  k - 0.4 + 0.8 (i + 1) / n,
 *   y from 0 to v,
 * filled with tl_render_color(i); the legend shows a swatch of that colour
 * with the curve's label. Marks, thresholds, heat maps, conics, a second
 * axis, styles and group_by are TL_EINVAL in a bar chart. This function
 * puts that bar's box {x, y, w, h} in pixels of l into box (projected as by
 * tl_render_project, not rounded; h = 0 for v = 0); the PNG draws it with
 * every edge rounded to the nearest whole pixel (floor(e + 0.5)), and not
 * at all when that leaves no pixel. Returns 0, or -1 with box untouched
 * when there is no such bar: fig is not a bar chart, i >= n, or k or v is
 * not finite (NaN is no bar). */
int tl_render_bar_rect(const tl_render_layout *l, const tl_figure_def *fig,
                       size_t i, double k, double v, double box[4]);

/* The colour of curve (or group) i, as drawn: rgb in [0, 1]. Curves take
 * colours 0, 1, ... in the order of the figure def (dashed curves and heat
 * maps take none); a grouped curve takes one per group. */
void tl_render_color(int i, double rgb[3]);

/* The figure as text: a title line, `rows` lines of `cols` cells (Unicode
 * braille, 2 x 4 dots a cell, when utf8; otherwise ASCII: ' ', '\'', '.',
 * ':' for no dots, dots in the upper half, the lower half, both), each
 * preceded by a y gutter that shows ymax on the first line and ymin on the
 * last, then a line with xmin and xmax (and the x label between them when
 * it fits). The ranges are those of the figure's data, marks, threshold and
 * body disc (maps: -180..180, -90..90), widened when empty; right-axis
 * curves use their own y range. Heat-map cells at or above the middle of
 * the value range set all their dots. A dot (i, j), i = 0..2 cols - 1 from the left,
 * j = 0..4 rows - 1 from the top, is set for a point at
 * i = round((x - xmin) / (xmax - xmin) * (2 cols - 1)),
 * j = round((ymax - y) / (ymax - ymin) * (4 rows - 1)) (C's round), and
 * along the straight (Bresenham) line between consecutive points.
 * Bar charts: x runs from the smallest category - 0.5 to the largest
 * + 0.5 and y from min(0, values) to max(0, values); the bar of curve i at
 * category k with value v (edges x0, x1 as for tl_render_bar_rect) sets the
 * dots i with i(x0) <= i < i(x1) (just i(x0) when i(x1) <= i(x0)) in the
 * rows j from j(0) to j(v), both included, with i() and j() the formulas
 * above. The last line is then the gutter's width in spaces plus one, and
 * each category's name (as under the figure), left to right, starting at
 * cell floor(i(k) / 2) - floor(len / 2) (len: its characters), or one
 * cell after the previous name if that is later; a name that would end
 * past the last cell is left out. Returns a malloc'ed string
 * (caller frees) or NULL with err set. */
char *tl_render_preview(const tl_figure_def *fig, const tl_result *res,
                        int cols, int rows, int utf8, tl_error *err);

/* The preview with line styles, for the command line (run --preview): as
 * tl_render_preview (the right axis, though, reaches 0.3 of its span
 * higher, as in the figure files), but in braille curve k (the k-th curve
 * that is not a heat map) sets only the dots of its pattern along its way:
 * counting the dots it visits (a piece's first point, then every
 * Bresenham step after it; the count runs on over all its pieces), the
 * s-th (from 0) is set when tl_render_preview_pattern(k) has bit s mod 8
 * set. In ASCII every dot is set, and a cell with dots of curve k only
 * shows the character "*o+x%@=~"[k mod 8], of heat cells only ':', of
 * more than one '#'. After the x line, unless the figure has one curve and
 * no legend: a line per curve, two spaces, a sample (braille: 4 cells
 * with its pattern's dots 0-7 on the cells' second dot row; ASCII: its
 * character 4 times), a space and its legend text (with the translate
 * hook and language of o, which may be NULL); a right-axis curve adds
 * that axis's data range. Bar charts come out as in tl_render_preview. */
char *tl_render_preview_styled(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, int cols, int rows,
                               int utf8, tl_error *err);
/* The 8-dot pattern of curve k: solid, dashed, dotted, dash-dot, ... */
unsigned tl_render_preview_pattern(int k);

/* Frees the font and surface caches of cairo and fontconfig: call once at
 * exit, after the last figure, so leak checkers see a clean process. */
void tl_render_shutdown(void);

/* Loads the figures plugin now, before threads race for it (a batch);
 * a failure is reported again by the first figure. */
void tl_render_prepare(void);

#endif
