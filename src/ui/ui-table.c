/* trajlab ui: the table input of the open problem (F4 in the form; today
 * the roll program γ(t) of task 4.4): what the table is, one path field
 * (form library), and what is loaded now. Enter loads the file and goes
 * back to the form; a file that does not load is reported here, inline,
 * and the table in use stays. An empty path clears the table. The table
 * itself lives in the model (ui-model.c): every run uses it until it is
 * cleared or another problem is opened, and the session keeps its path.
 */
#include "ui/ui-impl.h"

#include "app/app-path.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LABEL_W 12
#define ABOUT_Y 3
#define ABOUT_ROWS 3
#define FIELD_Y (ABOUT_Y + ABOUT_ROWS + 1)

typedef struct table_priv {
    char path[UI_STATE_PATH_MAX]; /* the field's text, trimmed */
    char err[TL_MSG_MAX];         /* why the last Enter loaded nothing; "" */
    ui_line_field lf;
} table_priv;

static table_priv *priv(ui *u)
{
    return u->priv[UI_I_TABLE];
}

/* "1 row" / "N rows" (and Russian's three forms) from the catalogue. */
static void rows_text(size_t n, char *buf, size_t len)
{
    snprintf(buf, len, P_("%zu row", "%zu rows", n), n);
}

void ui_table_text(const ui_model *m, char *buf, size_t len)
{
    const tl_table *t = ui_model_table(m);
    char rows[64];
    if (len)
        buf[0] = '\0';
    if (!t)
        return;
    rows_text(t->nrows, rows, sizeof rows);
    snprintf(buf, len, _("table: %s, %s"), ui_model_table_name(m), rows);
}

static void table_enter(ui *u)
{
    table_priv *t = calloc(1, sizeof *t);
    u->priv[UI_I_TABLE] = t;
    if (t) /* Enter at once reloads the file in use (after an edit of it) */
        snprintf(t->path, sizeof t->path, "%s", u->m.table_path);
}

static void take_path(table_priv *t);

static void table_unlayout(ui *u)
{
    table_priv *t = priv(u);
    if (!t)
        return;
    take_path(t); /* what was typed survives a resize */
    ui_line_field_close(&t->lf);
}

static void table_leave(ui *u)
{
    table_unlayout(u);
    free(u->priv[UI_I_TABLE]);
    u->priv[UI_I_TABLE] = NULL;
}

static void table_layout(ui *u)
{
    table_priv *t = priv(u);
    if (t)
        ui_line_field_open(u, &t->lf, FIELD_Y, LABEL_W + 2, COLS - LABEL_W - 3, t->path,
                           (int)sizeof t->path - 1);
}

/* The field's text, trimmed, into t->path (kept across a resize). */
static void take_path(table_priv *t)
{
    ui_line_field_text(&t->lf, t->path, sizeof t->path);
}

/* Enter: an empty path clears the table; a file that loads replaces it and
 * goes back to the form; one that does not stays here with the reason. */
static void load(ui *u, table_priv *t)
{
    tl_error err;
    char rows[64];
    take_path(t);
    if (!t->path[0]) {
        ui_model_clear_table(&u->m);
        ui_pop(u); /* frees t */
        ui_msg(u, "%s", _("No table: the runs use the parameters alone."));
        return;
    }
    char path[UI_STATE_PATH_MAX];
    if (tl_app_expand_home(t->path, path, sizeof path, &err) != TL_OK ||
        ui_model_load_table(&u->m, path, &err) != TL_OK) {
        tl_app_say_error(&err, t->err, sizeof t->err);
        t->lf.fresh = 1; /* typing replaces the refused path */
        return;
    }
    rows_text(u->m.table.nrows, rows, sizeof rows);
    char shown[UI_STATE_PATH_MAX];
    snprintf(shown, sizeof shown, "%s", t->path);
    ui_pop(u);
    ui_msg(u, _("Table loaded: %s (%s)"), shown, rows);
}

static void draw_loaded(ui *u, int y)
{
    char line[UI_STATE_PATH_MAX + 192], what[128];
    ui_put(u, stdscr, y, 1, LABEL_W, _("Loaded now"), UI_R_NORMAL);
    if (!ui_model_table(&u->m)) {
        ui_put(u, stdscr, y, LABEL_W + 2, COLS - LABEL_W - 3,
               _("no table: the runs use the parameters alone"), UI_R_DIM);
        return;
    }
    ui_table_text(&u->m, what, sizeof what);
    snprintf(line, sizeof line, "%s (%s)", what, u->m.table_path);
    ui_put(u, stdscr, y, LABEL_W + 2, COLS - LABEL_W - 3, line, UI_R_OK);
}

static void table_draw(ui *u)
{
    table_priv *t = priv(u);
    const tl_problem *p = u->m.p;
    char where[256];
    snprintf(where, sizeof where, "%s %s  >  %s", ui_problem_kind(p), p->section,
             _("table input"));
    ui_draw_header(u, where);
    ui_putf(u, stdscr, 1, 1, COLS - 2, UI_R_TITLE, _("Table input of %s %s: %s"),
            ui_problem_kind(p), p->section, ui_problem_title(p));
    ui_put_wrapped(u, ABOUT_Y, 1, COLS - 2, ABOUT_ROWS, p->table_about ? _(p->table_about) : "",
                   UI_R_NORMAL);
    ui_put(u, stdscr, FIELD_Y, 1, LABEL_W, _("File"), UI_R_NORMAL);
    draw_loaded(u, FIELD_Y + 2);
    int y = FIELD_Y + 4;
    if (t && t->err[0])
        y += ui_put_wrapped(u, y, 1, COLS - 2, 4, t->err, UI_R_ERROR) + 1;
    ui_put_wrapped(u, y, 1, COLS - 2, 3,
                   _("Enter loads the file (CSV with a header line; a relative path starts "
                     "in the directory you started trajlab from). Every run uses the table "
                     "until you clear it or open another problem. An empty path (^U, then "
                     "Enter) clears it."),
                   UI_R_DIM);
}

static void table_refresh(ui *u)
{
    table_priv *t = priv(u);
    if (t)
        ui_line_field_show(u, &t->lf);
}

static int table_key(ui *u, ui_action a, const ui_key *k)
{
    table_priv *t = priv(u);
    if (!t || !t->lf.form)
        return 0;
    switch (a) {
    case ACT_OPEN: load(u, t); break;
    case ACT_CLEAR: case ACT_NONE: return ui_line_field_key(&t->lf, a, k);
    default: return 0; /* Esc, F1, F10: the main loop; the table in use stays */
    }
    return UI_HANDLED;
}

static void table_sync(ui *u)
{
    table_priv *t = priv(u);
    if (t)
        take_path(t);
}

const ui_screen ui_screen_table = {
    .index = UI_I_TABLE,
    .name = N_("Table input"),
    .help = N_("The table input of the problem (task 4.4: the roll program, columns t [s] and "
               "roll [deg]). Type the path of a CSV file and press Enter: the table is read "
               "and used by every run until you clear it (an empty path) or open another "
               "problem; the form's header names it. A file that cannot be read is reported "
               "here and the table in use stays. Esc goes back without a change. The table's "
               "path is remembered with your session."),
    .enter = table_enter,
    .leave = table_leave,
    .layout = table_layout,
    .unlayout = table_unlayout,
    .draw = table_draw,
    .show = table_refresh,
    .key = table_key,
    .sync = table_sync,
};
