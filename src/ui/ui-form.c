/* trajlab ui: the parameter form (form library, wide-character input).
 *
 * One line a parameter: a mark ('*' edited, '!' invalid), the book's
 * symbol, the label, the value field, the unit and, to the right, the
 * allowed range, or the reason an entry was refused. The status line
 * repeats the current field's label and range (or its error in full). A
 * value is taken when the cursor leaves the field (Enter, Tab, arrows) or
 * on F5; invalid text stays in the field, marked, and F5 is refused until
 * it is corrected. The first character typed into a field replaces its
 * value; arrows, Home/End and Backspace edit it instead. More parameters
 * than lines make pages (PgUp/PgDn, or the arrows across the edge).
 */
#include "ui/ui-impl.h"

#include <form.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wctype.h>

#define FIELD_W 14
#define UNIT_W 6
#define SYM_W 5
#define TOP 3

typedef struct form_priv {
    size_t cur;
    int fresh; /* the next character replaces the field */
    FORM *form;
    FIELD *fields[TL_MAX_PARAMS + 1];
    WINDOW *win;
    int per_page, label_w, field_x, info_x, info_w;
} form_priv;

static form_priv *priv(ui *u)
{
    return u->priv[UI_I_FORM];
}

static void form_enter(ui *u)
{
    u->priv[UI_I_FORM] = calloc(1, sizeof(form_priv));
}

static void form_leave(ui *u)
{
    free(u->priv[UI_I_FORM]);
    u->priv[UI_I_FORM] = NULL;
}

static void form_unlayout(ui *u)
{
    form_priv *f = priv(u);
    if (f->form) {
        unpost_form(f->form);
        free_form(f->form);
    }
    for (size_t i = 0; i < TL_MAX_PARAMS && f->fields[i]; i++) {
        free_field(f->fields[i]);
        f->fields[i] = NULL;
    }
    if (f->win)
        delwin(f->win);
    f->form = NULL;
    f->win = NULL;
}

/* Column geometry: the label takes what the range column can spare. */
static void geometry(ui *u, form_priv *f)
{
    int longest = 12;
    for (size_t i = 0; i < u->m.p->nparams; i++) {
        int w = ui_text_width(_(u->m.p->params[i].label), u->utf8);
        longest = w > longest ? w : longest;
    }
    int fixed = 2 + SYM_W + 1 + 1 + FIELD_W + 1 + UNIT_W + 1;
    int room = COLS - fixed;
    f->label_w = longest < room - 24 ? longest : room - 24;
    f->field_x = 2 + SYM_W + 1 + f->label_w + 1;
    f->info_x = f->field_x + FIELD_W + 1 + UNIT_W + 1;
    f->info_w = COLS - f->info_x - 1;
    f->per_page = LINES - 2 - TOP;
}

static FIELD *make_field(const ui *u, size_t i, int row)
{
    FIELD *fl = new_field(1, FIELD_W, row, 0, 0, 0);
    if (!fl)
        return NULL;
    field_opts_off(fl, O_AUTOSKIP | O_BLANK | O_STATIC);
    set_max_field(fl, UI_TEXT_MAX - 1);
    set_field_buffer(fl, 0, u->m.text[i]);
    return fl;
}

static void form_layout(ui *u)
{
    form_priv *f = priv(u);
    const tl_problem *p = u->m.p;
    if (!f || !p || p->nparams == 0)
        return;
    geometry(u, f);
    for (size_t i = 0; i < p->nparams; i++) {
        if (!(f->fields[i] = make_field(u, i, (int)(i % (size_t)f->per_page)))) {
            form_unlayout(u);
            return;
        }
        if (i > 0 && i % (size_t)f->per_page == 0)
            set_new_page(f->fields[i], TRUE);
    }
    if (f->cur >= p->nparams)
        f->cur = 0;
    f->win = newwin(f->per_page, FIELD_W, TOP, f->field_x);
    if (!f->win || !(f->form = new_form(f->fields))) {
        form_unlayout(u);
        return;
    }
    set_form_win(f->form, f->win);
    set_form_sub(f->form, f->win);
    set_current_field(f->form, f->fields[f->cur]);
    post_form(f->form);
    form_driver(f->form, REQ_END_FIELD);
    f->fresh = 1;
}

/* The text in the current field, into the model. */
static void commit(ui *u)
{
    form_priv *f = priv(u);
    if (!f->form)
        return;
    form_driver(f->form, REQ_VALIDATION);
    const char *buf = field_buffer(f->fields[f->cur], 0);
    char text[UI_TEXT_MAX];
    snprintf(text, sizeof text, "%s", buf ? buf : "");
    if (ui_model_set_text(&u->m, f->cur, text) == TL_OK)
        set_field_buffer(f->fields[f->cur], 0, u->m.text[f->cur]);
}

static void reload(ui *u)
{
    form_priv *f = priv(u);
    for (size_t i = 0; f->form && i < u->m.p->nparams; i++)
        set_field_buffer(f->fields[i], 0, u->m.text[i]);
    if (f->form)
        form_driver(f->form, REQ_END_FIELD);
    f->fresh = 1;
}

static void go_to(ui *u, long i)
{
    form_priv *f = priv(u);
    long n = (long)u->m.p->nparams;
    i = (i % n + n) % n;
    f->cur = (size_t)i;
    if (f->form) {
        set_current_field(f->form, f->fields[f->cur]);
        form_driver(f->form, REQ_END_FIELD);
    }
    f->fresh = 1;
}

/* ---- drawing ------------------------------------------------------------ */

/* The reason an entry was refused, as much as fits in width cells:
 * "e = 1.5 is out of range: allowed 0 <= e < 1", else the part after
 * " is ", else the allowed range alone. */
static const char *short_reason(const ui *u, const char *msg, int width)
{
    const char *is = strstr(msg, " is ");
    const char *allowed = strstr(msg, "allowed ");
    if (ui_text_width(msg, u->utf8) <= width)
        return msg;
    if (is && ui_text_width(is + 4, u->utf8) <= width)
        return is + 4;
    return allowed ? allowed : msg;
}

static ui_role field_role(const ui *u, size_t i, int current)
{
    if (u->m.err[i][0])
        return UI_R_ERROR;
    if (current)
        return UI_R_FIELD_CUR;
    return ui_model_edited(&u->m, i) ? UI_R_EDITED : UI_R_FIELD;
}

static void draw_row(ui *u, form_priv *f, size_t i, int y)
{
    const tl_param_def *d = &u->m.p->params[i];
    int bad = u->m.err[i][0] != '\0', edited = ui_model_edited(&u->m, i);
    char range[128];
    ui_put(u, stdscr, y, 0, 1, bad ? "!" : edited ? "*" : " ", bad ? UI_R_ERROR : UI_R_EDITED);
    ui_put(u, stdscr, y, 2, SYM_W, d->symbol[0] ? d->symbol : d->name, UI_R_TITLE);
    ui_put(u, stdscr, y, 2 + SYM_W + 1, f->label_w, _(d->label),
           edited ? UI_R_EDITED : UI_R_NORMAL);
    ui_put(u, stdscr, y, f->field_x + FIELD_W + 1, UNIT_W, _(d->unit), UI_R_NORMAL);
    if (bad) {
        ui_put(u, stdscr, y, f->info_x, f->info_w, short_reason(u, u->m.err[i], f->info_w),
               UI_R_ERROR);
    } else {
        tl_app_range_text(d, range, sizeof range);
        ui_put(u, stdscr, y, f->info_x, f->info_w, range, UI_R_DIM);
    }
    set_field_back(f->fields[i], ui_attr(u, field_role(u, i, i == f->cur)));
}

static void draw_status(ui *u, form_priv *f)
{
    const tl_param_def *d = &u->m.p->params[f->cur];
    char line[TL_MSG_MAX + 128], range[128];
    const char *block = ui_model_block(&u->m);
    if (u->m.err[f->cur][0]) {
        ui_put(u, stdscr, LINES - 2, 0, COLS, u->m.err[f->cur], UI_R_ERROR);
        return;
    }
    if (block && !u->m.cross[0]) {
        snprintf(line, sizeof line, _("Run is off until this is corrected: %s"), block);
        ui_put(u, stdscr, LINES - 2, 0, COLS, line, UI_R_ERROR);
        return;
    }
    if (u->m.cross[0]) {
        ui_put(u, stdscr, LINES - 2, 0, COLS, u->m.cross, UI_R_ERROR);
        return;
    }
    tl_app_range_text(d, range, sizeof range);
    snprintf(line, sizeof line, "%s: %s; %s %s", d->name, _(d->label), _("allowed"), range);
    ui_put(u, stdscr, LINES - 2, 0, COLS, line, UI_R_NORMAL);
}

static void draw_info(ui *u)
{
    const tl_problem *p = u->m.p;
    char var[128], line[512];
    size_t ne = ui_model_nedited(&u->m);
    if (u->m.variant)
        snprintf(var, sizeof var, _("variant %zu of %zu"), u->m.variant, u->m.vars.count);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    snprintf(line, sizeof line, "%s %s: %s  |  %s  |  %zu %s  |  %s", ui_problem_kind(p),
             p->section, ui_problem_title(p), var, ne, _("edited"),
             u->method == TL_METHOD_BOOK ? _("book's method") : _("accurate method"));
    ui_put(u, stdscr, 1, 1, COLS - 2, line, UI_R_TITLE);
}

static void form_draw(ui *u)
{
    form_priv *f = priv(u);
    char where[256], table[128];
    /* the header names the table in use: the student sees which roll
     * program the next run takes */
    ui_table_text(&u->m, table, sizeof table);
    snprintf(where, sizeof where, "%s %s  >  %s%s%s", ui_problem_kind(u->m.p), u->m.p->section,
             _("parameters"), table[0] ? "  |  " : "", table);
    ui_draw_header(u, where);
    draw_info(u);
    if (!f || !f->form)
        return;
    ui_put(u, stdscr, 2, 2, SYM_W, _("Sym"), UI_R_DIM);
    ui_put(u, stdscr, 2, 2 + SYM_W + 1, f->label_w, _("Parameter"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->field_x, FIELD_W, _("Value"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->field_x + FIELD_W + 1, UNIT_W, _("Unit"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->info_x, f->info_w, _("Allowed"), UI_R_DIM);
    size_t page = f->cur / (size_t)f->per_page, n = u->m.p->nparams;
    for (size_t i = page * (size_t)f->per_page; i < n && i < (page + 1) * (size_t)f->per_page; i++)
        draw_row(u, f, i, TOP + (int)(i % (size_t)f->per_page));
    if (n > (size_t)f->per_page)
        ui_putf(u, stdscr, 2, COLS - 12, 11, UI_R_DIM, _("page %zu/%zu"), page + 1,
                (n + (size_t)f->per_page - 1) / (size_t)f->per_page);
    if (!u->msg[0])
        draw_status(u, f);
}

static void form_refresh(ui *u)
{
    form_priv *f = priv(u);
    if (!f || !f->form)
        return;
    pos_form_cursor(f->form);
    touchwin(f->win); /* stdscr was drawn over it */
    wnoutrefresh(f->win);
    u->cursor = 1;
}

/* ---- keys ------------------------------------------------------------- */

static void run_now(ui *u)
{
    const char *why = ui_model_block(&u->m);
    if (why) {
        ui_error(u, _("Cannot run: %s"), why);
        return;
    }
    ui_run(u); /* the form is laid out anew afterwards: touch nothing here */
}


static int form_key(ui *u, ui_action a, const ui_key *k)
{
    form_priv *f = priv(u);
    if (f && !f->form && a == ACT_RUN && u->m.p && u->m.p->nparams == 0) {
        run_now(u); /* a problem without parameters */
        return UI_HANDLED;
    }
    if (!f || !f->form)
        return 0;
    long per = f->per_page, n = (long)u->m.p->nparams, cur = (long)f->cur;
    switch (a) {
    case ACT_OPEN: /* Enter: an invalid value keeps the cursor in its field */
        commit(u);
        if (!u->m.err[f->cur][0])
            go_to(u, cur + 1);
        else
            f->fresh = 1; /* typing replaces the refused text */
        break;
    case ACT_NEXT: case ACT_DOWN: commit(u); go_to(u, cur + 1); break;
    case ACT_PREV: case ACT_UP: commit(u); go_to(u, cur - 1); break;
    case ACT_PGDN: commit(u); go_to(u, cur + per < n ? cur + per : n - 1); break;
    case ACT_PGUP: commit(u); go_to(u, cur - per > 0 ? cur - per : 0); break;
    case ACT_RUN: commit(u); run_now(u); break;
    case ACT_REVERT: ui_model_reset_field(&u->m, f->cur); reload(u); break;
    case ACT_RESET: ui_model_reset(&u->m); reload(u); ui_msg(u, "%s", _("All values reset to the variant.")); break;
    case ACT_CLEAR: form_driver(f->form, REQ_CLR_FIELD); f->fresh = 0; break;
    case ACT_METHOD:
        u->method = u->method == TL_METHOD_BOOK ? TL_METHOD_ACCURATE : TL_METHOD_BOOK;
        break;
    case ACT_TABLE:
        commit(u);
        if (u->m.p->table_cols)
            ui_push(u, &ui_screen_table);
        else
            ui_msg(u, "%s", _("This problem takes no table input."));
        break;
    case ACT_RESULTS:
        commit(u);
        if (u->has_res)
            ui_push(u, &ui_screen_results);
        else
            ui_msg(u, "%s", _("No results yet: F5 runs the computation."));
        break;
    case ACT_BACK: case ACT_HELP: case ACT_QUIT: commit(u); return 0;
    case ACT_NONE: return ui_field_edit_key(f->form, &f->fresh, k);
    default: return 0;
    }
    return UI_HANDLED;
}

static void form_sync(ui *u)
{
    form_priv *f = priv(u);
    if (f && f->form)
        commit(u);
}

const ui_screen ui_screen_form = {
    .index = UI_I_FORM,
    .name = N_("Parameters"),
    .help = N_("The parameters of the chosen variant. Type a new value into a field (the "
               "first character replaces it; arrows and Backspace edit it) and press Enter "
               "or Tab. A value outside the allowed range is refused with the reason, and "
               "the computation cannot run until it is corrected. '*' marks a value "
               "different from the variant's, '!' an invalid one. F2 undoes one field, F3 "
               "all of them. F5 runs. Your edits are remembered for the next session."),
    .enter = form_enter,
    .leave = form_leave,
    .layout = form_layout,
    .unlayout = form_unlayout,
    .draw = form_draw,
    .show = form_refresh,
    .key = form_key,
    .sync = form_sync,
};
