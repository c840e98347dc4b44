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
    TL_FIG_BARS   /* bar chart of summary values */
} tl_fig_kind;

#define TL_FIG_MAX_CURVES 8
#define TL_FIG_MAX_MARKS 8

typedef struct tl_fig_curve {
    const char *series; /* series name in the result */
    const char *x;      /* column names */
    const char *y;
    const char *label;  /* legend text; NULL takes the column label */
    int right_axis;     /* 1: plot against the second y axis */
} tl_fig_curve;

/* A marked event: a vertical line at x = summary value `summary`, or a
 * point at the first row of the curve when summary is NULL (the start). */
typedef struct tl_fig_mark {
    const char *summary; /* name of a summary value holding x, or NULL */
    const char *label;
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
} tl_figure_def;

#endif
