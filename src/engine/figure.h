/* trajlab: figures as data.
 *
 * A problem describes each figure it offers by a static tl_figure_def that
 * names series and columns; src/render/ draws it from a tl_result. The
 * engine never includes cairo, and render never includes problem headers.
 */
#ifndef TL_FIGURE_H
#define TL_FIGURE_H

#include <stddef.h>

typedef enum tl_fig_kind {
    TL_FIG_LINE,  /* y(x) curves, optional second y axis */
    TL_FIG_STEP,  /* step plot with an optional threshold line */
    TL_FIG_MAP,   /* equirectangular world map: x = longitude, y = latitude */
    TL_FIG_ORBIT, /* conics in a plane, equal scales, central body disc */
    TL_FIG_PHASE, /* phase plane with a switching curve */
    TL_FIG_BARS   /* grouped bar chart: one bar per curve and category */
} tl_fig_kind;

/* The message context of the legend and mark texts (tl_fig_curve.label,
 * tl_fig_mark.label): the renderer translates them as
 * TL_LEGEND_CONTEXT "\004" text (gettext's msgctxt), so that a symbol
 * there ("h", "m") never takes the translation of the unit or word spelled
 * alike ("h" hours, "m" metres); a symbol keeps no translation. */
#define TL_LEGEND_CONTEXT "figure legend"

#define TL_FIG_MAX_CURVES 8
#define TL_FIG_MAX_MARKS 8
#define TL_FIG_MAX_CATEGORIES 8

/* How a curve is drawn (appended for src/render/; 0 keeps the default). */
typedef enum tl_curve_style {
    TL_CURVE_AUTO = 0, /* a line; a step line in TL_FIG_STEP figures */
    TL_CURVE_LINE,     /* straight segments between points */
    TL_CURVE_STEP,     /* y held until the next x (post steps) */
    TL_CURVE_POINTS,   /* markers only */
    TL_CURVE_DASHED    /* dashed black line: a switching curve, a guide */
} tl_curve_style;

typedef struct tl_fig_curve {
    const char *series; /* series name in the result */
    const char *x;      /* column names */
    const char *y;
    const char *label;  /* legend text; NULL takes the column label */
    int right_axis;     /* 1: plot against the second y axis */
    /* Appended for src/render/ (all optional, zero/NULL = unused): */
    tl_curve_style style;
    /* Heat map: column of values (coverage in [0, 1]) on a regular x/y
     * grid; each row is one cell centred at (x, y), as wide and high as the
     * smallest spacing of the x and of the y values. The curve is then
     * drawn as a colour layer under everything else, with a colour bar
     * labelled by this column (0..1 when all values are inside it). */
    const char *z;
    /* A conic r = p / (1 + e cos nu) drawn at angle omega + nu in the
     * plane (TL_FIG_ORBIT), instead of a series: names of summary values
     * holding p (SI length), e, and omega (rad; NULL = 0). series, x and y
     * may then be NULL. nu_from / nu_to (summary names, rad) draw an arc
     * only; NULL draws the whole ellipse (of an open conic, the part with
     * r <= 5 p). Lengths are shown in the unit of the first series curve's
     * x column, or else in the unit of the p summary value. */
    const char *conic_p;
    const char *conic_e;
    const char *conic_omega;
    const char *conic_nu_from;
    const char *conic_nu_to;
} tl_fig_curve;

/* A marked event: a vertical line at x = summary value `summary`, or a
 * point at the first row of the curve when summary is NULL (the start). */
typedef struct tl_fig_mark {
    const char *summary; /* name of a summary value holding x, or NULL */
    const char *label;
    /* Appended for src/render/: with y set, the mark is a labelled point at
     * (summary, y); with x2 and y2 also set, an arrow (an impulse) from
     * that point to (x2, y2). All are names of summary values (SI), shown
     * with the scales of the first curve's x and y columns (maps: rad to
     * deg). A mark whose value is not finite (the event did not happen) is
     * not drawn. */
    const char *y;
    const char *x2;
    const char *y2;
    size_t curve; /* start marks: which curve's first row (default 0) */
} tl_fig_mark;

typedef struct tl_figure_def {
    const char *id;    /* file-name part: <problem>-v<N>-<id>.png */
    const char *title; /* English title */
    tl_fig_kind kind;
    const char *xlabel; /* axis labels without units; units come from columns */
    const char *ylabel;
    const char *y2label;
    size_t ncurves;
    tl_fig_curve curves[TL_FIG_MAX_CURVES];
    /* Column whose value changes start a new colour (e.g. revolution
     * number on a ground track); NULL for one colour per curve. */
    const char *group_by;
    size_t nmarks;
    tl_fig_mark marks[TL_FIG_MAX_MARKS];
    /* Appended for src/render/ (optional): */
    const char *threshold;   /* summary value: y of a horizontal threshold
                                line (n_min of a step plot), left axis */
    const char *body_radius; /* summary value: radius (SI length) of the
                                central body disc of an orbit sketch */
    const char *body_label;  /* text beside the disc, e.g. "Earth" */
    /* TL_FIG_BARS: every curve's x column holds the category (a whole
     * number 1, 2, ...), its y column the value; categories[k] names
     * category k + 1 under its group of bars (NULL: the number). */
    const char *categories[TL_FIG_MAX_CATEGORIES];
    /* Appended (optional): the name of a TL_VAL_TEXT summary output whose
     * text is the x axis label, used instead of xlabel when the run set
     * it: a figure whose x column stands for what the run chose (the
     * swept parameter of a study). The text is a TL_N_() literal,
     * translated like the other figure words; the x column's unit is
     * still appended (keep it "" when the text carries the unit). */
    const char *xlabel_output;
} tl_figure_def;

#endif
