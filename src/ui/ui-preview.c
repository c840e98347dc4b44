/* trajlab ui: a figure of the last result as text in the terminal: the
 * braille preview of src/render/ (ASCII under a non-UTF-8 locale), sized
 * to the window and drawn again on resize. */
#include "ui/ui-impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/render.h"

typedef struct preview_priv {
    size_t fig;
    char *text; /* the rendered preview (layout) */
    char err[TL_MSG_MAX];
} preview_priv;

static void preview_enter(ui *u)
{
    preview_priv *v = calloc(1, sizeof *v);
    u->priv[UI_I_PREVIEW] = v;
    if (v)
        v->fig = u->preview_fig;
}

static void preview_unlayout(ui *u)
{
    preview_priv *v = u->priv[UI_I_PREVIEW];
    if (!v)
        return;
    free(v->text);
    v->text = NULL;
}

static void preview_leave(ui *u)
{
    preview_unlayout(u);
    free(u->priv[UI_I_PREVIEW]);
    u->priv[UI_I_PREVIEW] = NULL;
}

/* Cells for the plot: the window less the header, the figure's title and
 * x-axis lines, a legend line per curve, the status and key lines; the y
 * gutter takes up to 8. The texts in the user's language and the curves
 * in line styles, as `run --preview` draws them. */
static void preview_layout(ui *u)
{
    preview_priv *v = u->priv[UI_I_PREVIEW];
    tl_error err;
    if (!v || !u->has_res || v->fig >= u->res_p->nfigures)
        return;
    const tl_figure_def *f = &u->res_p->figures[v->fig];
    int cols = COLS - 10, rows = LINES - 5 - (int)f->ncurves;
    if (rows < 4)
        rows = 4;
    tl_render_opts ro;
    tl_render_opts_default(&ro);
    ro.translate = tl_app_tr;
    if (tl_app_lang_ru())
        ro.lang = "ru";
    v->err[0] = '\0';
    v->text = tl_render_preview_styled(f, &u->res, &ro, cols, rows, u->utf8, &err);
    if (!v->text)
        tl_app_say_error(&err, v->err, sizeof v->err);
}

static void preview_draw(ui *u)
{
    preview_priv *v = u->priv[UI_I_PREVIEW];
    char where[256];
    if (!v || !u->has_res || v->fig >= u->res_p->nfigures)
        return;
    const tl_figure_def *f = &u->res_p->figures[v->fig];
    snprintf(where, sizeof where, "%s  >  %s %zu/%zu: %s", _("preview"), _("figure"), v->fig + 1,
             u->res_p->nfigures, _(f->title));
    ui_draw_header(u, where);
    if (v->err[0]) {
        ui_put(u, stdscr, 2, 1, COLS - 2, v->err, UI_R_ERROR);
        return;
    }
    const char *s = v->text ? v->text : "";
    for (int y = 1; *s && y < LINES - 2; y++) {
        const char *nl = strchr(s, '\n');
        size_t n = nl ? (size_t)(nl - s) : strlen(s);
        char line[8192];
        ui_text_copy(line, sizeof line, s, n);
        ui_put(u, stdscr, y, 1, COLS - 1, line, y == 1 ? UI_R_TITLE : UI_R_NORMAL);
        s += n + (nl ? 1 : 0);
    }
    if (!u->msg[0])
        ui_put(u, stdscr, LINES - 2, 0, COLS,
               _("A terminal preview; the exported PNG, SVG or PDF is the full figure. "
                 "Left/Right: other figures."),
               UI_R_DIM);
}

static int preview_key(ui *u, ui_action a, const ui_key *k)
{
    preview_priv *v = u->priv[UI_I_PREVIEW];
    size_t n = u->has_res ? u->res_p->nfigures : 0;
    (void)k;
    if (!v || n == 0)
        return 0;
    switch (a) {
    case ACT_LEFT: case ACT_UP: v->fig = (v->fig + n - 1) % n; break;
    case ACT_RIGHT: case ACT_DOWN: v->fig = (v->fig + 1) % n; break;
    case ACT_EXPORT: ui_push(u, &ui_screen_export); return UI_HANDLED;
    default: return 0;
    }
    ui_relayout(u);
    return UI_HANDLED;
}

const ui_screen ui_screen_preview = {
    .index = UI_I_PREVIEW,
    .name = N_("Figure preview"),
    .help = N_("A figure of the results drawn in the terminal with braille dots (or ASCII "
               "when the terminal is not UTF-8), with the axis ranges. Left and Right show "
               "the other figures; e exports the files."),
    .enter = preview_enter,
    .leave = preview_leave,
    .layout = preview_layout,
    .unlayout = preview_unlayout,
    .draw = preview_draw,
    .key = preview_key,
};
