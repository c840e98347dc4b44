/* trajlab ui: the results: the summary (name, value, unit), the table of a
 * series (scrolling in both directions, every n-th row), and the list of
 * figures, each opening a terminal preview. On a tall terminal the three
 * panes are stacked; otherwise Tab switches between them. */
#include "ui/ui-impl.h"

#include "app/app-record.h"
#include "io/atomic.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { PANE_SUMMARY, PANE_TABLE, PANE_FIGURES, NPANES };

static const size_t strides[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 10000};
#define NSTRIDES (sizeof strides / sizeof strides[0])
#define COL_W 13
#define STACK_LINES 40

typedef struct results_priv {
    int pane;
    size_t sum_top, row_top, col_left, stride, series, fig;
    size_t col_cur; /* the highlighted column (Left/Right), named in full */
    int body_h[NPANES]; /* rows of each pane at the last draw */
} results_priv;

static results_priv *priv(ui *u)
{
    return u->priv[UI_I_RESULTS];
}

static void results_enter(ui *u)
{
    u->priv[UI_I_RESULTS] = calloc(1, sizeof(results_priv));
}

static void results_leave(ui *u)
{
    free(u->priv[UI_I_RESULTS]);
    u->priv[UI_I_RESULTS] = NULL;
}

static size_t nseries(const ui *u)
{
    return u->res.nseries + (u->res.history ? 1 : 0);
}

static const tl_series *series_at(const ui *u, size_t i)
{
    if (i < u->res.nseries)
        return u->res.series[i];
    return i == u->res.nseries ? u->res.history : NULL;
}

static size_t shown_rows(const tl_series *s, size_t stride)
{
    return s ? (s->nrows + stride - 1) / stride : 0;
}

/* ---- the summary -------------------------------------------------------- */

/* An output the run did not set is "not computed", never a number. */
static void value_text(const tl_summary_item *it, char *buf, size_t len)
{
    if (!it->set) {
        snprintf(buf, len, "%s", _("not computed"));
        return;
    }
    switch (it->kind) {
    case TL_VAL_NUMBER:
        snprintf(buf, len, "%.8g", it->value / (it->scale != 0 ? it->scale : 1.0));
        break;
    case TL_VAL_BOOL:
        snprintf(buf, len, "%s", it->value != 0 ? _("yes") : _("no"));
        break;
    case TL_VAL_TEXT:
        snprintf(buf, len, "%s", it->text ? _(it->text) : "");
        break;
    }
}

static void draw_summary(ui *u, results_priv *r, int y, int h)
{
    int lw = 12;
    if (h <= 0)
        return;
    for (size_t i = 0; i < u->res.nsummary; i++) {
        int w = ui_text_width(_(u->res.summary[i].label), u->utf8);
        lw = w > lw ? w : lw;
    }
    lw = lw < COLS - 34 ? lw : COLS - 34;
    if (r->sum_top + (size_t)h > u->res.nsummary)
        r->sum_top = u->res.nsummary > (size_t)h ? u->res.nsummary - (size_t)h : 0;
    for (int k = 0; k < h && r->sum_top + (size_t)k < u->res.nsummary; k++) {
        const tl_summary_item *it = &u->res.summary[r->sum_top + (size_t)k];
        char v[128];
        value_text(it, v, sizeof v);
        ui_put(u, stdscr, y + k, 2, lw, _(it->label), UI_R_NORMAL);
        ui_putf(u, stdscr, y + k, 3 + lw, 18, UI_R_TITLE, "%18s", v);
        ui_put(u, stdscr, y + k, 3 + lw + 19, COLS - lw - 23,
               it->set && it->unit ? _(it->unit) : "", UI_R_NORMAL);
    }
    if (u->res.nsummary == 0)
        ui_put(u, stdscr, y, 2, COLS - 4, _("This problem gives no summary values."), UI_R_DIM);
}

/* ---- the table ------------------------------------------------------------ */

static void col_unit(const tl_column *c, char *buf, size_t len)
{
    if (c->unit && c->unit[0])
        snprintf(buf, len, "[%s]", _(c->unit));
    else
        buf[0] = '\0';
}

/* The line above the table: the highlighted column in full, since a
 * column is 12 cells and its name and unit may be longer ("gravity [m/s²]"). */
static void draw_column_name(ui *u, const tl_series *s, size_t c, int y)
{
    const tl_column *col = &s->cols[c];
    char unit[64], line[512];
    col_unit(col, unit, sizeof unit);
    snprintf(line, sizeof line, _("column %zu of %zu: %s%s%s%s%s"), c + 1, s->ncols, col->name,
             col->label && col->label[0] ? ", " : "", col->label ? _(col->label) : "",
             unit[0] ? " " : "", unit);
    ui_put(u, stdscr, y, 1, COLS - 2, line, UI_R_DIM);
}

static void put_right(ui *u, int y, int x, int w, const char *s, ui_role role)
{
    int pad = w - ui_text_width(s, u->utf8);
    ui_put(u, stdscr, y, x + (pad > 0 ? pad : 0), w, s, role);
}

/* How many columns after column 0 fit the width. */
static size_t cols_fit(void)
{
    int n = (COLS - 2) / COL_W - 1;
    return n > 1 ? (size_t)n : 1;
}

/* The highlighted column in range, and the columns scrolled to show it. */
static void clamp_cols(results_priv *r, const tl_series *s)
{
    size_t fit = cols_fit();
    if (r->col_cur >= s->ncols)
        r->col_cur = s->ncols - 1;
    if (r->col_cur > 0 && r->col_cur < r->col_left + 1)
        r->col_left = r->col_cur - 1;
    if (r->col_cur > r->col_left + fit)
        r->col_left = r->col_cur - fit;
    if (r->col_left + 1 >= s->ncols)
        r->col_left = s->ncols > 1 ? s->ncols - 2 : 0;
}

/* Columns drawn: 0, then col_left+1 ... as many as fit; returns how many. */
static size_t visible_cols(const tl_series *s, size_t col_left, size_t *cols, size_t max)
{
    size_t n = 0, width = (size_t)(COLS - 2);
    cols[n++] = 0;
    for (size_t c = col_left + 1; c < s->ncols && n < max && (n + 1) * COL_W <= width; c++)
        cols[n++] = c;
    return n;
}

static void draw_table(ui *u, results_priv *r, int y, int h)
{
    const tl_series *s = series_at(u, r->series);
    size_t cols[64], stride = strides[r->stride];
    if (h <= 0)
        return;
    if (!s || s->ncols == 0) {
        ui_put(u, stdscr, y, 2, COLS - 4, _("This problem gives no table."), UI_R_DIM);
        return;
    }
    clamp_cols(r, s);
    size_t nc = visible_cols(s, r->col_left, cols, sizeof cols / sizeof cols[0]);
    /* the full name, then the header in two rows: the name, the unit */
    int head_h = h > 4 ? 3 : 1;
    size_t total = shown_rows(s, stride), body = h > head_h ? (size_t)(h - head_h) : 1;
    if (r->row_top + body > total)
        r->row_top = total > body ? total - body : 0;
    if (head_h == 3)
        draw_column_name(u, s, r->col_cur, y);
    for (size_t c = 0; c < nc; c++) {
        char unit[64];
        const tl_column *col = &s->cols[cols[c]];
        ui_role role = cols[c] == r->col_cur ? UI_R_SELECT : UI_R_TITLE;
        col_unit(col, unit, sizeof unit);
        put_right(u, head_h == 3 ? y + 1 : y, 1 + (int)c * COL_W, COL_W - 1, col->name, role);
        if (head_h == 3)
            put_right(u, y + 2, 1 + (int)c * COL_W, COL_W - 1, unit, role);
    }
    for (size_t k = 0; k < body && r->row_top + k < total; k++) {
        size_t row = (r->row_top + k) * stride;
        for (size_t c = 0; c < nc; c++) {
            char v[64];
            snprintf(v, sizeof v, "%.6g", tl_series_shown(s, row, cols[c]));
            put_right(u, y + head_h + (int)k, 1 + (int)c * COL_W, COL_W - 1, v,
                      c == 0 ? UI_R_DIM : UI_R_NORMAL);
        }
    }
}

static void table_status(ui *u, results_priv *r)
{
    const tl_series *s = series_at(u, r->series);
    size_t stride = strides[r->stride];
    if (!s)
        return;
    size_t total = shown_rows(s, stride), body = r->body_h[PANE_TABLE] > 4
                                                    ? (size_t)r->body_h[PANE_TABLE] - 3
                                                    : 1;
    size_t last = r->row_top + body < total ? r->row_top + body : total;
    char every[64];
    if (stride == 1)
        snprintf(every, sizeof every, "%s", _("every row"));
    else
        snprintf(every, sizeof every, _("every %zu-th row"), stride);
    ui_putf(u, stdscr, LINES - 2, 0, COLS, UI_R_DIM,
            _("%s (%zu/%zu): rows %zu-%zu of %zu, %s; columns from %zu of %zu. "
              "+/- interval, Left/Right columns, > series"),
            s->name, r->series + 1, nseries(u), total ? r->row_top + 1 : 0, last, total, every,
            r->col_left + 2 > s->ncols ? s->ncols : r->col_left + 2, s->ncols);
}

/* ---- the figures ---------------------------------------------------------- */

static const char *kind_name(tl_fig_kind k)
{
    static const char *const names[] = {N_("line plot"), N_("step plot"), N_("world map"),
                                        N_("orbit sketch"), N_("phase plane"),
                                        N_("bar chart")};
    return (size_t)k < sizeof names / sizeof names[0] ? _(names[k]) : "";
}

static void draw_figures(ui *u, results_priv *r, int y, int h, int focus)
{
    const tl_problem *p = u->res_p;
    if (h <= 0)
        return;
    if (p->nfigures == 0) {
        ui_put(u, stdscr, y, 2, COLS - 4, _("This problem draws no figures."), UI_R_DIM);
        return;
    }
    if (r->fig >= p->nfigures)
        r->fig = 0;
    size_t top = r->fig >= (size_t)h ? r->fig - (size_t)h + 1 : 0;
    for (size_t i = top; i < p->nfigures && i < top + (size_t)h; i++) {
        const tl_figure_def *f = &p->figures[i];
        int cur = i == r->fig;
        ui_putf(u, stdscr, y + (int)(i - top), 0, COLS - 1,
                cur && focus ? UI_R_SELECT : UI_R_NORMAL, "%s %-10s %s (%s)",
                cur ? ">" : " ", f->id, _(f->title), kind_name(f->kind));
    }
}

/* ---- the screen ----------------------------------------------------------- */

static void draw_tabs(ui *u, results_priv *r)
{
    static const char *const names[NPANES] = {N_("Summary"), N_("Table"), N_("Figures")};
    int x = 1;
    for (int i = 0; i < NPANES; i++) {
        char t[64];
        snprintf(t, sizeof t, " %s ", _(names[i]));
        x += ui_put(u, stdscr, 1, x, COLS - x, t, i == r->pane ? UI_R_SELECT : UI_R_TITLE) + 1;
    }
    char var[64];
    if (u->res_variant)
        snprintf(var, sizeof var, _("variant %zu"), u->res_variant);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    ui_putf(u, stdscr, 1, x + 1, COLS - x - 2, UI_R_DIM, "%s, %s", var,
            u->res.method ? _(u->res.method) : "");
}

static void draw_stacked(ui *u, results_priv *r, int y, int h)
{
    int hs = (int)u->res.nsummary + 1, hf = (int)u->res_p->nfigures + 1;
    if (hs > h / 3)
        hs = h / 3;
    if (hf > h / 4)
        hf = h / 4;
    int ht = h - hs - hf - 2;
    static const char *const names[NPANES] = {N_("Summary"), N_("Table"), N_("Figures")};
    int ys[NPANES] = {y, y + hs + 1, y + hs + ht + 2}, hh[NPANES] = {hs, ht, hf};
    for (int i = 0; i < NPANES; i++) {
        ui_put(u, stdscr, ys[i], 0, COLS, _(names[i]), i == r->pane ? UI_R_SELECT : UI_R_TITLE);
        r->body_h[i] = hh[i] - 1;
    }
    draw_summary(u, r, ys[0] + 1, hs - 1);
    draw_table(u, r, ys[1] + 1, ht - 1);
    draw_figures(u, r, ys[2] + 1, hf - 1, r->pane == PANE_FIGURES);
}

static void results_draw(ui *u)
{
    results_priv *r = priv(u);
    char where[192];
    /* which table the run took (the method line says only that it had one) */
    snprintf(where, sizeof where, "%s%s%s", _("results"), u->res_table[0] ? "  |  " : "",
             u->res_table);
    ui_draw_header(u, where);
    if (!r || !u->has_res)
        return;
    int y = 2;
    if (!ui_result_current(u)) {
        ui_put(u, stdscr, y++, 1, COLS - 2,
               _("These results are from earlier values: F5 in the form runs again."),
               UI_R_EDITED);
    }
    int h = LINES - 2 - y;
    draw_tabs(u, r);
    if (LINES >= STACK_LINES) {
        draw_stacked(u, r, y, h);
    } else {
        for (int i = 0; i < NPANES; i++)
            r->body_h[i] = h;
        if (r->pane == PANE_SUMMARY)
            draw_summary(u, r, y, h);
        else if (r->pane == PANE_TABLE)
            draw_table(u, r, y, h);
        else
            draw_figures(u, r, y, h, 1);
    }
    if (!u->msg[0] && r->pane == PANE_TABLE)
        table_status(u, r);
    else if (!u->msg[0] && r->pane == PANE_SUMMARY)
        ui_put(u, stdscr, LINES - 2, 0, COLS, u->res_said, UI_R_OK); /* "Done in 0.05 s" */
    else if (!u->msg[0] && r->pane == PANE_FIGURES)
        ui_put(u, stdscr, LINES - 2, 0, COLS, _("Enter or p: preview; e: export the files; r: the report."),
               UI_R_DIM);
}

static void scroll_pane(results_priv *r, long d)
{
    size_t *v = r->pane == PANE_SUMMARY ? &r->sum_top : r->pane == PANE_TABLE ? &r->row_top
                                                                             : &r->fig;
    long n = (long)*v + d;
    *v = n < 0 ? 0 : (size_t)n; /* the draw clamps the upper end */
}

static void clamp_fig(const ui *u, results_priv *r)
{
    size_t n = u->res_p->nfigures;
    if (n && r->fig >= n)
        r->fig = n - 1;
}

static void preview(ui *u, results_priv *r)
{
    if (u->res_p->nfigures == 0) {
        ui_msg(u, "%s", _("This problem draws no figures."));
        return;
    }
    u->preview_fig = r->fig;
    ui_push(u, &ui_screen_preview);
}

static void set_stride(results_priv *r, int d)
{
    size_t first = r->row_top * strides[r->stride];
    if (d > 0 && r->stride + 1 < NSTRIDES)
        r->stride++;
    if (d < 0 && r->stride > 0)
        r->stride--;
    r->row_top = first / strides[r->stride];
}

/* "save record": <export dir>/<base>.record, beside the files an export
 * writes there, checked by trajlab replay. */
static void save_record(ui *u)
{
    tl_app_origin o = ui_result_origin(u);
    char base[128], path[4352], said[TL_MSG_MAX], dir[UI_STATE_PATH_MAX];
    tl_error err;
    /* "~/out" as the export reads it (not a directory named "~") */
    if (ui_export_dir(u->st.export_dir, dir, sizeof dir, &err) != TL_OK) {
        ui_error(u, "%s", tl_app_say_error(&err, said, sizeof said));
        return;
    }
    tl_app_basename(u->res_p, &o, base, sizeof base);
    size_t n = strlen(dir);
    snprintf(path, sizeof path, "%s%s%s.record", dir, n && dir[n - 1] == '/' ? "" : "/", base);
    tl_record_in in = {u->res_p, &o, u->res_val, u->res_tab.data && u->st.table[0] ? u->st.table
                                                                                   : NULL,
                       &u->res, NULL, NULL, NULL, NULL};
    /* the files exported of these results, with their SHA-256, as run --record */
    tl_record_exports_use(&u->res_exports, &in);
    if (tl_mkdir_p(dir) != 0)
        ui_msg(u, _("%s: cannot create the directory"), dir);
    else if (tl_record_write(path, &in, &err) != TL_OK)
        ui_msg(u, "%s", tl_app_say_error(&err, said, sizeof said));
    else
        ui_msg(u, _("Record saved: %s (trajlab replay checks it)"), path);
}

static int results_key(ui *u, ui_action a, const ui_key *k)
{
    results_priv *r = priv(u);
    (void)k;
    if (!r || !u->has_res)
        return 0;
    long page = r->body_h[r->pane] > 2 ? r->body_h[r->pane] - 1 : 1;
    switch (a) {
    case ACT_NEXT: r->pane = (r->pane + 1) % NPANES; break;
    case ACT_PREV: r->pane = (r->pane + NPANES - 1) % NPANES; break;
    case ACT_TAB_SUMMARY: r->pane = PANE_SUMMARY; break;
    case ACT_TAB_TABLE: r->pane = PANE_TABLE; break;
    case ACT_TAB_FIGURES: r->pane = PANE_FIGURES; break;
    case ACT_UP: scroll_pane(r, -1); break;
    case ACT_DOWN: scroll_pane(r, 1); clamp_fig(u, r); break;
    case ACT_PGUP: scroll_pane(r, -page); break;
    case ACT_PGDN: scroll_pane(r, page); clamp_fig(u, r); break;
    case ACT_HOME: scroll_pane(r, -(long)1e9); break;
    case ACT_END: scroll_pane(r, (long)1e9); clamp_fig(u, r); break;
    case ACT_LEFT: if (r->col_cur > 0) r->col_cur--; break;
    case ACT_RIGHT: r->col_cur++; break; /* the draw clamps it */
    case ACT_MORE: set_stride(r, 1); break;
    case ACT_LESS: set_stride(r, -1); break;
    case ACT_SERIES:
        r->series = nseries(u) ? (r->series + 1) % nseries(u) : 0;
        r->row_top = r->col_left = r->col_cur = 0;
        break;
    case ACT_OPEN:
        if (r->pane != PANE_FIGURES) {
            r->pane = PANE_FIGURES;
            break;
        }
        preview(u, r);
        break;
    case ACT_PREVIEW: preview(u, r); break;
    case ACT_EXPORT: ui_push(u, &ui_screen_export); break;
    case ACT_RECORD: save_record(u); break;
    case ACT_CHECK: ui_push(u, &ui_screen_check); break;
    case ACT_REPORT: ui_report(u); break;
    default: return 0;
    }
    return UI_HANDLED;
}

const ui_screen ui_screen_results = {
    .index = UI_I_RESULTS,
    .name = N_("Results"),
    .help = N_("The results of the run: the summary values with their units, the table of "
               "the computed series (scroll it; + and - show every n-th row; Left and Right "
               "move across the columns) and the figures. Enter or p previews the highlighted "
               "figure in the terminal; e writes the CSV and the figures for your report; r "
               "writes the report itself (Markdown and PDF) into the export directory; R "
               "saves a record of the run there (trajlab replay checks it)."),
    .enter = results_enter,
    .leave = results_leave,
    .draw = results_draw,
    .key = results_key,
};
