/* trajlab ui: export: every series as CSV, the summary, the iteration
 * history where there is one, and the figures checked in its list (all of
 * them unless unchecked: Tab to the list, Space) (PNG, SVG or PDF) of the
 * last result into a directory the user can edit (default ./trajlab-out/);
 * the files written are listed by full path. Files there of the same names
 * made from other values (tl_app_export_conflicts) are replaced only after
 * a yes. */
#include "app/app-report.h"
#include "ui/ui-impl.h"

#include "app/app-path.h"

#include <form.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wctype.h>

#define LABEL_W 12
#define MAX_FIGS 32
#define LIST_Y 7 /* the first row of the list of figures */

static const char *const formats[] = {"png", "svg", "pdf"};
#define NFORMATS (sizeof formats / sizeof formats[0])

typedef struct export_priv {
    char dir[UI_STATE_PATH_MAX];
    size_t format;
    tl_export_list list; /* the files written by the last export */
    const tl_problem *figs_of;  /* the problem whose figures off[] are */
    unsigned char off[MAX_FIGS]; /* figure i of the result's problem: not written */
    int in_list;                 /* the keys go to the list, not the directory */
    int editing;                 /* the directory is being typed: keys are text */
    char before[UI_STATE_PATH_MAX]; /* the directory when the edit began */
    size_t cur;                  /* the highlighted figure */
    char figures[1024];          /* the checked ones, for tl_export_opts */
    char shown[TL_EXPORT_MAX][PATH_MAX];
    ui_line_field lf;
} export_priv;

static export_priv *priv(ui *u)
{
    return u->priv[UI_I_EXPORT];
}

tl_status ui_export_conflicts(ui *u, const char *dir, tl_export_list *out, tl_error *err)
{
    out->count = 0;
    if (!u->has_res)
        return TL_OK;
    tl_app_origin o = ui_result_origin(u);
    return tl_app_export_conflicts(u->res_p, &u->res, &o, u->res_val,
                                   u->res_tab.data ? &u->res_tab : NULL, dir, out, err);
}

/* The session keeps the figures left out: "ID fig,fig" (ui-state.h). */
static void ui_export_figures_keep(ui *u, const unsigned char *off, size_t n)
{
    char *k = u->st.export_skip;
    size_t len = sizeof u->st.export_skip;
    size_t used = (size_t)snprintf(k, len, "%s ", u->res_p->id), first = used;
    for (size_t i = 0; i < n && used < len; i++)
        if (off[i]) {
            int w = snprintf(k + used, len - used, "%s%s", used > first ? "," : "",
                             u->res_p->figures[i].id);
            used += w > 0 ? (size_t)w : 0;
        }
    if (used == first || used >= len)
        k[0] = '\0'; /* all written: nothing to keep */
}

static void ui_export_figures_restore(ui *u, unsigned char *off, size_t max)
{
    const char *k = u->st.export_skip;
    size_t n = u->has_res ? strlen(u->res_p->id) : 0;
    memset(off, 0, max);
    if (!n || strncmp(k, u->res_p->id, n) != 0 || k[n] != ' ')
        return;
    for (size_t i = 0; i < u->res_p->nfigures && i < max; i++)
        off[i] = (unsigned char)tl_app_figure_wanted(k + n + 1, u->res_p->figures[i].id);
}

/* The figures checked (NULL: all of them) as tl_export_opts.figures. */
static const char *checked_figures(ui *u)
{
    export_priv *e = priv(u);
    if (!e || e->figs_of != u->res_p)
        return NULL;
    size_t used = 0, all = 1;
    e->figures[0] = '\0';
    for (size_t i = 0; i < u->res_p->nfigures && i < MAX_FIGS; i++) {
        all &= !e->off[i];
        if (!e->off[i] && used < sizeof e->figures) {
            int w = snprintf(e->figures + used, sizeof e->figures - used, "%s%s",
                             used ? "," : "", u->res_p->figures[i].id);
            used += w > 0 ? (size_t)w : 0;
        }
    }
    return all ? NULL : e->figures;
}

/* "save record" lists what was exported of this result (app-record.h). */
static void ui_note_export(ui *u, const tl_app_origin *o, const char *format,
                           const tl_export_opts *eo, const tl_export_list *files)
{
    tl_record_in in = {u->res_p, o, u->res_val, NULL, &u->res, format, eo, files, NULL};
    if (files)
        tl_record_exports_add(&u->res_exports, &in);
}

tl_status ui_export(ui *u, const char *dir, const char *format, tl_export_list *out,
                    tl_error *err)
{
    out->count = 0;
    if (!u->has_res)
        return tl_error_set(err, TL_EINVAL, "%s", _("nothing to export: run the problem first"));
    tl_export_opts eo = {.figures = checked_figures(u)};
    if (eo.figures && !eo.figures[0])
        return tl_error_set(err, TL_EINVAL, "%s",
                            _("no figure is checked: Tab to the list, Space checks one"));
    u->rendered = 1;
    tl_app_origin o = ui_result_origin(u);
    tl_status st = tl_app_export_with(u->res_p, &u->res, &o, u->res_val,
                                      u->res_tab.data ? &u->res_tab : NULL, dir, format,
                                      &eo, out, err);
    ui_note_export(u, &o, format, &eo, st == TL_OK ? out : NULL);
    if (st == TL_OK && ui_result_current(u))
        u->m.dirty = 0;
    return st;
}

tl_status ui_export_dir(const char *typed, char *dir, size_t len, tl_error *err)
{
    /* "~/out" as a shell reads it, not a directory named "~" */
    if (tl_app_expand_home(typed[0] ? typed : ".", dir, len, err) != TL_OK)
        return TL_EINVAL;
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') /* "./trajlab-out/" -> "./trajlab-out" */
        dir[--n] = '\0';
    return TL_OK;
}

void ui_report(ui *u)
{
    if (!u->has_res) {
        ui_error(u, "%s", _("nothing to export: run the problem first"));
        return;
    }
    char dir[UI_STATE_PATH_MAX], why[TL_MSG_MAX];
    tl_error derr;
    if (ui_export_dir(u->st.export_dir, dir, sizeof dir, &derr) != TL_OK) {
        ui_error(u, "%s", tl_app_say_error(&derr, why, sizeof why));
        return;
    }
    tl_export_list *list = malloc(sizeof *list);
    if (!list) {
        ui_error(u, "%s", _("Export failed"));
        return;
    }
    u->rendered = 1;
    tl_app_origin o = ui_result_origin(u);
    tl_report_opts ro = {0};
    tl_error err;
    tl_status st = tl_app_report(u->res_p, &u->res, &o, u->res_val,
                                 u->res_tab.data ? &u->res_tab : NULL, &ro, dir, list, &err);
    if (st != TL_OK) {
        char said[TL_MSG_MAX];
        ui_error(u, "%s: %s", _("Export failed"), tl_app_say_error(&err, said, sizeof said));
    } else {
        tl_export_opts eo = {.caption = 1, .csv_ru = ro.csv_ru}; /* as tl_app_report's */
        ui_note_export(u, &o, "png", &eo, list);
        /* the report's two files come last; the figures and CSV before them */
        const char *md = list->count >= 2 ? list->paths[list->count - 2] : "";
        const char *slash = strrchr(md, '/');
        size_t nf = list->count >= 2 ? list->count - 2 : 0;
        ui_msg(u,
               P_("Report written: %s/%s and .pdf, with %zu figure or CSV file.",
                  "Report written: %s/%s and .pdf, with %zu figure and CSV files.", nf),
               dir, slash ? slash + 1 : md, nf);
        if (ui_result_current(u))
            u->m.dirty = 0;
    }
    free(list);
}

static void export_enter(ui *u)
{
    export_priv *e = calloc(1, sizeof *e);
    u->priv[UI_I_EXPORT] = e;
    if (!e)
        return;
    snprintf(e->dir, sizeof e->dir, "%s", u->st.export_dir);
    for (size_t i = 0; i < NFORMATS; i++)
        if (strcmp(u->st.format, formats[i]) == 0)
            e->format = i;
    e->figs_of = u->has_res ? u->res_p : NULL;
    ui_export_figures_restore(u, e->off, MAX_FIGS);
}

static void export_unlayout(ui *u)
{
    export_priv *e = priv(u);
    if (!e)
        return;
    ui_line_field_text(&e->lf, e->dir, sizeof e->dir); /* what was typed survives a resize */
    ui_line_field_close(&e->lf);
}

static void export_leave(ui *u)
{
    export_unlayout(u);
    free(u->priv[UI_I_EXPORT]);
    u->priv[UI_I_EXPORT] = NULL;
}

static void export_layout(ui *u)
{
    export_priv *e = priv(u);
    if (e && ui_line_field_open(u, &e->lf, 3, LABEL_W + 2, COLS - LABEL_W - 3, e->dir,
                                (int)sizeof e->dir - 1) == 0 && e->editing)
        e->lf.fresh = 0; /* an edit under way (a resize, the help): typing goes on */
}

/* The field's text, trimmed, into e->dir and the session state. */
static void take_dir(ui *u, export_priv *e)
{
    if (!ui_line_field_text(&e->lf, e->dir, sizeof e->dir))
        return;
    if (e->dir[0])
        snprintf(u->st.export_dir, sizeof u->st.export_dir, "%s", e->dir);
    snprintf(u->st.format, sizeof u->st.format, "%s", formats[e->format]);
}

/* Files of these names made from other values: replaced only after a yes. */
static int replace_ok(ui *u, const char *dir)
{
    tl_export_list *c = malloc(sizeof *c);
    tl_error err;
    char q[TL_MSG_MAX + 64];
    int ok = 1;
    if (!c)
        return 1;
    if (ui_export_conflicts(u, dir, c, &err) == TL_OK && c->count > 0) {
        const char *slash = strrchr(c->paths[0], '/');
        snprintf(q, sizeof q,
                 P_("%zu file in %s was made from other values (%s%s). Replace it?",
                    "%zu files in %s were made from other values (%s%s). Replace them?",
                    c->count),
                 c->count, dir, slash ? slash + 1 : c->paths[0], c->count > 1 ? ", ..." : "");
        ok = ui_confirm(u, q);
        if (!ok)
            ui_msg(u, "%s", _("Nothing was written."));
    }
    free(c);
    return ok;
}

static void write_files(ui *u, export_priv *e)
{
    char dir[UI_STATE_PATH_MAX];
    tl_error err;
    char why[TL_MSG_MAX];
    take_dir(u, e);
    if (!e->dir[0]) {
        ui_error(u, "%s", _("Enter a directory to write into."));
        return;
    }
    if (ui_export_dir(e->dir, dir, sizeof dir, &err) != TL_OK) {
        ui_error(u, "%s", tl_app_say_error(&err, why, sizeof why));
        return;
    }
    if (!replace_ok(u, dir))
        return;
    if (ui_export(u, dir, formats[e->format], &e->list, &err) != TL_OK) {
        ui_error(u, "%s: %s", _("Export failed"), err.msg);
        return;
    }
    for (size_t i = 0; i < e->list.count && i < TL_EXPORT_MAX; i++)
        if (!realpath(e->list.paths[i], e->shown[i]))
            snprintf(e->shown[i], sizeof e->shown[i], "%s", e->list.paths[i]);
    ui_msg(u, P_("%zu file written.", "%zu files written.", e->list.count), e->list.count);
}

/* The files written, in rows y.. (at most rows of them; the last row says
 * how many more there are when they do not all fit). */
static void draw_written(ui *u, const export_priv *e, int y, int rows)
{
    size_t n = e->list.count < TL_EXPORT_MAX ? e->list.count : TL_EXPORT_MAX;
    size_t fit = rows > 0 ? (size_t)rows : 0;
    if (n > fit && fit > 0)
        fit--; /* room for "... and N more" */
    for (size_t i = 0; i < n && i < fit; i++)
        ui_put(u, stdscr, y + (int)i, 3, COLS - 4, e->shown[i], UI_R_NORMAL);
    if (n > fit && rows > 0)
        ui_putf(u, stdscr, y + (int)fit, 3, COLS - 4, UI_R_DIM, _("... and %zu more"), n - fit);
}

/* The checklist of the figures from row y, compact so that the files
 * written still have room: "[x] id" cells side by side, and while the keys
 * go to the list, the highlighted figure's title under them. Returns the
 * row after it. */
static int draw_figures(ui *u, const export_priv *e, int y)
{
    const tl_problem *p = u->res_p;
    if (!p || p->nfigures == 0)
        return y;
    size_t n = p->nfigures < MAX_FIGS ? p->nfigures : MAX_FIGS;
    int cell = 0;
    for (size_t i = 0; i < n; i++) {
        int w = (int)strlen(p->figures[i].id) + 6;
        cell = w > cell ? w : cell;
    }
    int x0 = LABEL_W + 2, x = x0;
    ui_put(u, stdscr, y, 1, LABEL_W, _("Figures"), UI_R_NORMAL);
    for (size_t i = 0; i < n; i++) {
        if (x + cell > COLS - 1 && x > x0) {
            x = x0;
            y++;
        }
        char t[64];
        snprintf(t, sizeof t, "[%s] %s", e->off[i] ? " " : "x", p->figures[i].id);
        ui_role r = e->in_list && e->cur == i ? UI_R_SELECT : e->off[i] ? UI_R_DIM : UI_R_NORMAL;
        ui_put(u, stdscr, y, x, cell - 1, t, r);
        x += cell;
    }
    y++;
    if (e->in_list && e->cur < n)
        ui_putf(u, stdscr, y, x0, COLS - x0 - 1, UI_R_DIM, "%s: %s", p->figures[e->cur].id,
                _(p->figures[e->cur].title));
    else
        ui_put(u, stdscr, y, x0, COLS - x0 - 1,
               _("(Tab: to the list; Space: write it or not)"), UI_R_DIM);
    return y + 1;
}

static void export_draw(ui *u)
{
    export_priv *e = priv(u);
    char base[128], line[512];
    ui_draw_header(u, _("export"));
    if (!e || !u->has_res)
        return;
    tl_app_origin o = ui_result_origin(u);
    tl_app_basename(u->res_p, &o, base, sizeof base);
    snprintf(line, sizeof line,
             _("The tables (%s*.csv), the summary and the figures of %s, into the directory:"),
             base, ui_problem_title(u->res_p));
    ui_put(u, stdscr, 1, 1, COLS - 2, line, UI_R_TITLE);
    ui_put(u, stdscr, 3, 1, LABEL_W, _("Directory"), UI_R_NORMAL);
    ui_put(u, stdscr, 4, LABEL_W + 2, COLS - LABEL_W - 3,
           e->editing ? _("(editing: keys are text; Enter or Tab takes it, Esc undoes it)")
           : e->in_list ? ""
                        : _("(type to change it; ? and q are keys until you do)"),
           e->editing ? UI_R_EDITED : UI_R_DIM);
    ui_put(u, stdscr, 5, 1, LABEL_W, _("Format"), UI_R_NORMAL);
    int x = LABEL_W + 2;
    for (size_t i = 0; i < NFORMATS; i++) {
        char t[16];
        snprintf(t, sizeof t, " %s ", formats[i]);
        for (char *c = t; *c; c++)
            *c = (char)(*c >= 'a' && *c <= 'z' ? *c - 32 : *c);
        x += ui_put(u, stdscr, 5, x, 6, t, i == e->format ? UI_R_SELECT : UI_R_DIM) + 1;
    }
    ui_put(u, stdscr, 5, x + 1, COLS - x - 2, _("(F2 switches)"), UI_R_DIM);
    int y = draw_figures(u, e, LIST_Y) + 1;
    if (e->list.count) {
        ui_putf(u, stdscr, y, 1, COLS - 2, UI_R_OK, P_("Written (%zu file):", "Written (%zu files):", e->list.count),
                e->list.count);
        draw_written(u, e, y + 1, LINES - 2 - (y + 1));
    } else if (!u->msg[0]) {
        ui_put(u, stdscr, LINES - 2, 0, COLS,
               _("Enter writes the files; it asks before it replaces files made from other "
                 "values."),
               UI_R_DIM);
    }
}

static void export_refresh(ui *u)
{
    export_priv *e = priv(u);
    if (!e)
        return;
    /* the field looks typed-into only while it is */
    if (e->lf.fields[0])
        set_field_back(e->lf.fields[0], ui_attr(u, e->editing ? UI_R_FIELD_CUR : UI_R_FIELD));
    ui_line_field_show(u, &e->lf);
    if (!e->editing)
        u->cursor = 0; /* the keys are commands */
}

/* The keys of the list of figures (Tab, Up, Down, Space). */
static int list_key(ui *u, export_priv *e, ui_action a)
{
    size_t n = u->res_p ? u->res_p->nfigures : 0;
    n = n < MAX_FIGS ? n : MAX_FIGS;
    if (a == ACT_NEXT || n == 0 || (a == ACT_UP && e->cur == 0)) {
        e->in_list = 0; /* back to the directory */
        return UI_HANDLED;
    }
    if (a == ACT_UP)
        e->cur--;
    else if (a == ACT_DOWN && e->cur + 1 < n)
        e->cur++;
    else if (a == ACT_TOGGLE) {
        e->off[e->cur] = !e->off[e->cur];
        ui_export_figures_keep(u, e->off, n);
    }
    return UI_HANDLED;
}


int ui_export_idle(const ui *u)
{
    const export_priv *e = u->priv[UI_I_EXPORT];
    return !e || !e->editing;
}

static void start_editing(export_priv *e)
{
    ui_line_field_text(&e->lf, e->dir, sizeof e->dir);
    snprintf(e->before, sizeof e->before, "%s", e->dir);
    e->editing = 1;
}

/* The keys while the directory is typed: every character is text (?, q
 * and Space too); Enter, Tab and Esc end the edit (Esc puts the old text
 * back); F1, F10 and the Ctrl keys keep their meaning. */
static int edit_key(ui *u, export_priv *e, ui_action a, const ui_key *k)
{
    if (!k->is_key && k->code >= ' ' && k->code != 127 && iswprint(k->code))
        return ui_line_field_key(&e->lf, ACT_NONE, k);
    switch (a) {
    case ACT_OPEN: case ACT_NEXT: case ACT_DOWN:
        e->editing = 0;
        take_dir(u, e);
        return UI_HANDLED;
    case ACT_BACK:
        ui_line_field_close(&e->lf); /* the text typed is dropped */
        snprintf(e->dir, sizeof e->dir, "%s", e->before);
        e->editing = 0;
        ui_relayout(u);
        return UI_HANDLED;
    case ACT_UP: return UI_HANDLED;
    case ACT_FORMAT: e->format = (e->format + 1) % NFORMATS; take_dir(u, e); return UI_HANDLED;
    case ACT_QUIT: case ACT_HELP: take_dir(u, e); return 0;
    case ACT_CLEAR: case ACT_NONE: return ui_line_field_key(&e->lf, a, k);
    default: return 0;
    }
}

static int export_key(ui *u, ui_action a, const ui_key *k)
{
    export_priv *e = priv(u);
    if (!e || !e->lf.form)
        return 0;
    if (e->editing)
        return edit_key(u, e, a, k);
    if (e->in_list && a != ACT_OPEN && a != ACT_FORMAT && a != ACT_BACK && a != ACT_QUIT &&
        a != ACT_HELP && a != ACT_CLEAR && a != ACT_NONE && a != ACT_REDRAW)
        return list_key(u, e, a);
    switch (a) {
    case ACT_NEXT:
    case ACT_DOWN:
        if (u->res_p && u->res_p->nfigures > 0) {
            take_dir(u, e);
            e->in_list = 1;
        }
        break;
    case ACT_UP: break;
    case ACT_OPEN: write_files(u, e); break;
    case ACT_FORMAT: e->format = (e->format + 1) % NFORMATS; take_dir(u, e); break;
    case ACT_BACK: case ACT_QUIT: case ACT_HELP: take_dir(u, e); return 0;
    case ACT_TOGGLE: case ACT_CLEAR: case ACT_NONE:
        if (e->in_list)
            return UI_HANDLED;
        /* a character, Backspace, an arrow or ^U: the edit begins with it
           (the first character replaces the text, as in the form) */
        start_editing(e);
        if (!ui_line_field_key(&e->lf, a == ACT_TOGGLE ? ACT_NONE : a, k)) {
            e->editing = 0; /* not an editing key after all */
            return 0;
        }
        return UI_HANDLED;
    default: return 0;
    }
    return UI_HANDLED;
}

static void export_sync(ui *u)
{
    export_priv *e = priv(u);
    if (e)
        take_dir(u, e);
}

const ui_screen ui_screen_export = {
    .index = UI_I_EXPORT,
    .name = N_("Export"),
    .help = N_("Writes every table of the results as CSV (names and units in the header), "
               "the summary, the iteration history where there is one, and the figures "
               "checked in the list (all unless you uncheck some: Tab goes to the list, Space "
               "checks or unchecks; the choice is remembered) as "
               "PNG, SVG or PDF into the directory you give (it is created if needed; a "
               "relative path starts in the directory you started trajlab from). The file "
               "names say what made them (variant, task, method, edits), and files made "
               "from other values are replaced only after you say yes. The paths written "
               "are listed. The directory and format are remembered. The directory is edited "
               "in a mode of its own: a character, Backspace, an arrow or ^U starts it, and "
               "then every key is text; Enter or Tab takes the text, Esc undoes the edit. "
               "Outside it ?, q, F1 and Enter (write) work as everywhere. A leading ~ is your "
               "home directory."),
    .enter = export_enter,
    .leave = export_leave,
    .layout = export_layout,
    .unlayout = export_unlayout,
    .draw = export_draw,
    .show = export_refresh,
    .key = export_key,
    .sync = export_sync,
};
