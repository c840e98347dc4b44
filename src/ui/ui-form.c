/* trajlab ui: the parameter form (form library, wide-character input).
 *
 * One line a parameter: a mark ('*' edited, '!' invalid), the book's
 * symbol, the label, the value field, the unit and, to the right, the
 * allowed range, or the reason an entry was refused. The current field
 * has the terminal's cursor and a '>' before it. The status line repeats
 * its name, label and range; when it is invalid (or the run is off) the
 * name and label come first, then the reason, so both are seen together. A
 * value is taken when the cursor leaves the field (Enter, Tab, arrows) or
 * on F5; invalid text stays in the field, marked, and F5 is refused until
 * it is corrected. The first character typed into a field replaces its
 * value; arrows, Home/End and Backspace edit it instead. More parameters
 * than lines make pages (PgUp/PgDn, or the arrows across the edge).
 *
 * By kind: a choice shows its option's name in the field and its label to
 * the right; Enter or Space opens the list of options, Left/Right take the
 * previous/next one. A switch shows "[x] on" or "[ ] off" and Space (or
 * Left/Right) toggles it. An interval is one text field "lo..hi" over its
 * two values (its end has no row of its own). F7 takes the problem's next
 * method; the line above the fields names the current one and the number
 * of edits (never cut: the title gives way, a long method label is cut
 * before its id). Text typed into a field and not yet taken survives a
 * relayout (a resize): it is put back, with the cursor where it was.
 */
#include "ui/ui-impl.h"

#include <form.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wctype.h>

#define FIELD_W 14
#define UNIT_W 6
#define SYM_W 5 /* at least: as wide as the widest symbol, up to UI_SYM_W_MAX */
#define TOP 3

typedef struct form_priv {
    size_t cur;  /* the current row */
    size_t row_param[TL_MAX_PARAMS]; /* row -> parameter index */
    size_t nrows;
    int fresh; /* the next character replaces the field */
    FORM *form;
    FIELD *fields[TL_MAX_PARAMS + 1];
    WINDOW *win;
    int per_page, sym_w, label_w, field_x, info_x, info_w;
    /* the text being typed when the form was taken down (a resize), put
       back by the next layout if the model's text is still the same */
    int pend_on, pend_col;
    size_t pend_param;
    char pend[UI_TEXT_MAX * 4]; /* the field buffer: multibyte */
    char pend_model[UI_TEXT_MAX];
} form_priv;

static form_priv *priv(ui *u)
{
    return u->priv[UI_I_FORM];
}

/* The parameter of the current row. */
static size_t cur_param(const form_priv *f)
{
    return f->row_param[f->cur];
}

static tl_param_kind kind_at(const ui *u, size_t i)
{
    return tl_param_kind_of(&u->m.p->params[i]);
}

/* Choices and switches are not typed into: keys change them. */
static int is_picked(const ui *u, size_t i)
{
    tl_param_kind k = kind_at(u, i);
    return k == TL_PK_CHOICE || k == TL_PK_SWITCH;
}

static void make_rows(ui *u, form_priv *f)
{
    f->nrows = 0;
    for (size_t i = 0; i < u->m.p->nparams; i++)
        if (ui_model_is_field(&u->m, i))
            f->row_param[f->nrows++] = i;
}

/* A choice option's name as the form shows it: in the interface's
 * language (msgctxt "choice name": a short word means other things
 * elsewhere); the CLI, JSON and the session keep the English name. */
static const char *option_name(const tl_choice *c)
{
    char key[160];
    snprintf(key, sizeof key, "choice name\004%s", c->name);
    const char *t = ui_tr(key);
    return t == key || strcmp(t, key) == 0 ? c->name : t;
}

/* The names of d's options, "central, flat, off", as the form shows them. */
static void option_names(const tl_param_def *d, char *buf, size_t len)
{
    size_t at = 0;
    if (len)
        buf[0] = '\0';
    for (size_t k = 0; k < d->noptions && at < len; k++) {
        int n = snprintf(buf + at, len - at, "%s%s", k ? ", " : "", option_name(&d->options[k]));
        if (n < 0)
            break;
        at += (size_t)n;
    }
}

/* What field i shows: its text, a choice's option name, a switch's box. */
static const char *field_text(const ui *u, size_t i, char *buf, size_t len)
{
    const tl_param_def *d = &u->m.p->params[i];
    const tl_choice *c;
    if (kind_at(u, i) == TL_PK_SWITCH)
        snprintf(buf, len, "%s", u->m.val[i] != 0 ? _("[x] on") : _("[ ] off"));
    else if (kind_at(u, i) == TL_PK_CHOICE && (c = tl_param_option_of(d, u->m.val[i])))
        snprintf(buf, len, "%s", option_name(c));
    else
        snprintf(buf, len, "%s", u->m.text[i]);
    return buf;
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

static void trim_copy(const char *buf, char *out, size_t len)
{
    while (buf && *buf == ' ')
        buf++;
    snprintf(out, len, "%s", buf ? buf : "");
    size_t n = strlen(out);
    while (n > 0 && out[n - 1] == ' ')
        out[--n] = '\0';
}

/* Keeps what is being typed into the current field (not yet taken): the
 * form is about to be freed by a relayout. */
static void keep_typing(ui *u, form_priv *f)
{
    f->pend_on = 0;
    if (!f->form || f->fresh || f->cur >= f->nrows || is_picked(u, cur_param(f)))
        return;
    form_driver(f->form, REQ_VALIDATION); /* the edit in progress into the buffer */
    trim_copy(field_buffer(f->fields[f->cur], 0), f->pend, sizeof f->pend);
    size_t i = cur_param(f);
    if (strcmp(f->pend, u->m.text[i]) == 0)
        return; /* nothing new: the model's text comes back anyway */
    f->pend_on = 1;
    f->pend_param = i;
    f->pend_col = f->form->curcol;
    snprintf(f->pend_model, sizeof f->pend_model, "%s", u->m.text[i]);
}

/* Puts the kept text back into the current field, cursor and all. */
static void restore_typing(ui *u, form_priv *f)
{
    int on = f->pend_on;
    f->pend_on = 0;
    if (!on || f->cur >= f->nrows || cur_param(f) != f->pend_param ||
        strcmp(u->m.text[f->pend_param], f->pend_model) != 0)
        return;
    set_field_buffer(f->fields[f->cur], 0, f->pend);
    form_driver(f->form, REQ_BEG_FIELD);
    for (int k = 0; k < f->pend_col; k++)
        form_driver(f->form, REQ_NEXT_CHAR);
    f->fresh = 0; /* the next character goes on with the text */
}

static void form_unlayout(ui *u)
{
    form_priv *f = priv(u);
    keep_typing(u, f);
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
    make_rows(u, f);
    f->sym_w = SYM_W;
    for (size_t i = 0; i < u->m.p->nparams; i++) {
        const tl_param_def *d = &u->m.p->params[i];
        int w = ui_text_width(_(d->label), u->utf8);
        longest = w > longest ? w : longest;
        int ws = ui_text_width(d->symbol[0] ? tl_app_symbol(d->symbol) : d->name, u->utf8);
        f->sym_w = ws > f->sym_w ? (ws < UI_SYM_W_MAX ? ws : UI_SYM_W_MAX) : f->sym_w;
    }
    int fixed = 2 + f->sym_w + 1 + 1 + FIELD_W + 1 + UNIT_W + 1;
    int room = COLS - fixed;
    f->label_w = longest < room - 24 ? longest : room - 24;
    f->field_x = 2 + f->sym_w + 1 + f->label_w + 1;
    f->info_x = f->field_x + FIELD_W + 1 + UNIT_W + 1;
    f->info_w = COLS - f->info_x - 1;
    f->per_page = LINES - 2 - TOP;
}

static FIELD *make_field(const ui *u, size_t i, int row)
{
    char t[UI_TEXT_MAX];
    FIELD *fl = new_field(1, FIELD_W, row, 0, 0, 0);
    if (!fl)
        return NULL;
    field_opts_off(fl, O_AUTOSKIP | O_BLANK | O_STATIC);
    if (is_picked(u, i))
        field_opts_off(fl, O_EDIT);
    set_max_field(fl, UI_TEXT_MAX - 1);
    set_field_buffer(fl, 0, field_text(u, i, t, sizeof t));
    return fl;
}

static void form_layout(ui *u)
{
    form_priv *f = priv(u);
    const tl_problem *p = u->m.p;
    if (!f || !p || p->nparams == 0)
        return;
    geometry(u, f);
    if (f->nrows == 0)
        return;
    for (size_t r = 0; r < f->nrows; r++) {
        if (!(f->fields[r] = make_field(u, f->row_param[r], (int)(r % (size_t)f->per_page)))) {
            form_unlayout(u);
            return;
        }
        if (r > 0 && r % (size_t)f->per_page == 0)
            set_new_page(f->fields[r], TRUE);
    }
    if (f->cur >= f->nrows)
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
    restore_typing(u, f);
}

/* The text in the current field, into the model. */
static void commit(ui *u)
{
    form_priv *f = priv(u);
    if (!f->form || is_picked(u, cur_param(f)))
        return;
    form_driver(f->form, REQ_VALIDATION);
    const char *buf = field_buffer(f->fields[f->cur], 0);
    char text[UI_TEXT_MAX];
    snprintf(text, sizeof text, "%s", buf ? buf : "");
    if (ui_model_set_text(&u->m, cur_param(f), text) == TL_OK)
        set_field_buffer(f->fields[f->cur], 0, u->m.text[cur_param(f)]);
}

static void reload(ui *u)
{
    form_priv *f = priv(u);
    char t[UI_TEXT_MAX];
    for (size_t r = 0; f->form && r < f->nrows; r++)
        set_field_buffer(f->fields[r], 0, field_text(u, f->row_param[r], t, sizeof t));
    if (f->form)
        form_driver(f->form, REQ_END_FIELD);
    f->fresh = 1;
}

static void go_to(ui *u, long i)
{
    form_priv *f = priv(u);
    long n = (long)f->nrows;
    if (n == 0)
        return;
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

/* Right of a choice: its option's label; of a switch: how to change it;
 * of the others: the allowed range. */
static void draw_info_cell(ui *u, form_priv *f, size_t i, int y)
{
    const tl_param_def *d = &u->m.p->params[i];
    const tl_choice *c;
    char range[256];
    if (kind_at(u, i) == TL_PK_CHOICE && (c = tl_param_option_of(d, u->m.val[i]))) {
        ui_put(u, stdscr, y, f->info_x, f->info_w, _(c->label), UI_R_NORMAL);
        return;
    }
    if (kind_at(u, i) == TL_PK_SWITCH) {
        ui_put(u, stdscr, y, f->info_x, f->info_w, _("Space switches"), UI_R_DIM);
        return;
    }
    tl_app_range_text(d, range, sizeof range);
    ui_put(u, stdscr, y, f->info_x, f->info_w, range, UI_R_DIM);
}

static void draw_row(ui *u, form_priv *f, size_t r, int y)
{
    size_t i = f->row_param[r];
    const tl_param_def *d = &u->m.p->params[i];
    int bad = u->m.err[i][0] != '\0', edited = ui_model_edited(&u->m, i);
    /* the row being edited, seen without colour too (reverse video alone
       is lost on some terminals and in a screen dump) */
    if (r == f->cur)
        ui_put(u, stdscr, y, f->field_x - 1, 1, u->utf8 ? "\u25b6" : ">", UI_R_TITLE);
    ui_put(u, stdscr, y, 0, 1, bad ? "!" : edited ? "*" : " ", bad ? UI_R_ERROR : UI_R_EDITED);
    ui_put(u, stdscr, y, 2, f->sym_w, d->symbol[0] ? tl_app_symbol(d->symbol) : d->name,
           UI_R_TITLE);
    ui_put(u, stdscr, y, 2 + f->sym_w + 1, f->label_w, _(d->label),
           edited ? UI_R_EDITED : UI_R_NORMAL);
    ui_put(u, stdscr, y, f->field_x + FIELD_W + 1, UNIT_W, _(d->unit), UI_R_NORMAL);
    if (bad)
        ui_put(u, stdscr, y, f->info_x, f->info_w, short_reason(u, u->m.err[i], f->info_w),
               UI_R_ERROR);
    else
        draw_info_cell(u, f, i, y);
    set_field_back(f->fields[r], ui_attr(u, field_role(u, i, r == f->cur)));
}

/* The status line of a choice or a switch: how to change it. */
static void picked_status(const tl_param_def *d, char *line, size_t len)
{
    char opts[256];
    if (tl_param_kind_of(d) == TL_PK_SWITCH) {
        snprintf(line, len, "%s: %s; %s", d->name, _(d->label), _("Space switches it on or off"));
        return;
    }
    option_names(d, opts, sizeof opts);
    snprintf(line, len, "%s: %s (%s); %s", d->name, _(d->label), opts,
             _("Enter or Space: the list, Left/Right: the next option"));
}

/* The status line of an invalid field (or of a run that is off): the
 * field's name and label, cut to leave the reason its room, then the
 * reason. */
static void status_with_error(ui *u, const tl_param_def *d, const char *why)
{
    char desc[512], cut[512], line[TL_MSG_MAX + 600];
    snprintf(desc, sizeof desc, "%s: %s", d->name, _(d->label));
    int dw = ui_text_width(desc, u->utf8), room = COLS - ui_text_width(why, u->utf8) - 5;
    room = room < 16 ? 16 : room;
    ui_text_fit(desc, u->utf8, dw < room ? dw : room, 0, cut, sizeof cut);
    int x = ui_put(u, stdscr, LINES - 2, 0, COLS, cut, UI_R_NORMAL);
    snprintf(line, sizeof line, "  |  %s", why);
    ui_put(u, stdscr, LINES - 2, x, COLS - x, line, UI_R_ERROR);
}

/* The status line: what the current field is and takes, and its error
 * or why the run is off. */
static void draw_status(ui *u, form_priv *f)
{
    const tl_param_def *d = &u->m.p->params[cur_param(f)];
    char line[TL_MSG_MAX + 512], range[128];
    const char *block = ui_model_block(&u->m);
    if (u->m.err[cur_param(f)][0]) {
        status_with_error(u, d, u->m.err[cur_param(f)]);
        return;
    }
    if (block) {
        if (!u->m.cross[0])
            snprintf(line, sizeof line, _("Run is off until this is corrected: %s"), block);
        status_with_error(u, d, u->m.cross[0] ? u->m.cross : line);
        return;
    }
    if (is_picked(u, cur_param(f))) {
        picked_status(d, line, sizeof line);
    } else {
        tl_app_range_text(d, range, sizeof range);
        snprintf(line, sizeof line, "%s: %s; %s %s", d->name, _(d->label), _("allowed"), range);
    }
    ui_put(u, stdscr, LINES - 2, 0, COLS, line, UI_R_NORMAL);
}

/* The method as it fits in width cells: its label, or as much of it as
 * fits and then its id, so that two methods whose labels begin alike
 * still differ ("penalty (5.5) by coordinate… [book]"). */
static void method_text(const ui *u, int width, char *buf, size_t len)
{
    const char *label = _(ui_model_method_label(&u->m));
    char id[64];
    snprintf(id, sizeof id, " [%s]", ui_model_method_id(&u->m));
    int room = width - ui_text_width(id, u->utf8);
    if (ui_text_width(label, u->utf8) <= width || room < 8) {
        snprintf(buf, len, "%s", label);
        return;
    }
    ui_text_fit(label, u->utf8, room, 0, buf, len);
    size_t used = strlen(buf);
    snprintf(buf + used, len > used ? len - used : 0, "%s", id);
}

/* The line above the fields: the variant, the number of edits and the
 * method always show, in this order; the title goes in front only where
 * they leave it room. */
static void draw_info(ui *u)
{
    const tl_problem *p = u->m.p;
    char var[128], fixed[256], meth[512];
    size_t ne = ui_model_nedited(&u->m);
    if (u->m.task)
        snprintf(var, sizeof var, _("task %s"), u->m.task->id);
    else if (u->m.variant)
        snprintf(var, sizeof var, _("variant %zu of %zu"), u->m.variant, u->m.vars.count);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    snprintf(fixed, sizeof fixed, "%s  |  %zu %s  |  ", var, ne, _("edited"));
    int fw = ui_text_width(fixed, u->utf8), width = COLS - 2;
    const char *label = _(ui_model_method_label(&u->m));
    int mw = ui_text_width(label, u->utf8);
    int lw = width - fw - mw - 5, x = 1;
    if (lw >= 12) {
        x += ui_put(u, stdscr, 1, 1, lw, ui_problem_title(p), UI_R_TITLE);
        x += ui_put(u, stdscr, 1, x, 5, "  |  ", UI_R_TITLE);
    }
    x += ui_put(u, stdscr, 1, x, COLS - 1 - x, fixed, UI_R_TITLE);
    method_text(u, COLS - 1 - x, meth, sizeof meth);
    ui_put(u, stdscr, 1, x, COLS - 1 - x, meth, UI_R_TITLE);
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
    ui_put(u, stdscr, 2, 2, f->sym_w, _("Sym"), UI_R_DIM);
    ui_put(u, stdscr, 2, 2 + f->sym_w + 1, f->label_w, _("Parameter"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->field_x, FIELD_W, _("Value"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->field_x + FIELD_W + 1, UNIT_W, _("Unit"), UI_R_DIM);
    ui_put(u, stdscr, 2, f->info_x, f->info_w, _("Allowed"), UI_R_DIM);
    size_t page = f->cur / (size_t)f->per_page, n = f->nrows;
    for (size_t r = page * (size_t)f->per_page; r < n && r < (page + 1) * (size_t)f->per_page; r++)
        draw_row(u, f, r, TOP + (int)(r % (size_t)f->per_page));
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
    if (f->fresh) /* set_field_back redrew the field: the cursor to its end again */
        form_driver(f->form, REQ_END_FIELD);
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


/* The list of a choice's options over the form; the one taken goes in. */
static void pick_option(ui *u, form_priv *f)
{
    size_t i = cur_param(f);
    const tl_param_def *d = &u->m.p->params[i];
    const char *labels[UI_PICK_MAX];
    char text[UI_PICK_MAX][160], title[256];
    size_t n = d->noptions < UI_PICK_MAX ? d->noptions : UI_PICK_MAX;
    for (size_t k = 0; k < n; k++) {
        /* the name padded by cells, not bytes: it may be Cyrillic */
        const char *name = option_name(&d->options[k]);
        int pad = 14 - ui_text_width(name, u->utf8);
        snprintf(text[k], sizeof text[k], "%s%*s %s", name, pad > 0 ? pad : 0, "",
                 _(d->options[k].label));
        labels[k] = text[k];
    }
    snprintf(title, sizeof title, "%s: %s", d->name, _(d->label));
    int cur = ui_model_option(&u->m, i);
    int k = ui_pick(u, title, labels, n, cur < 0 ? 0 : (size_t)cur);
    if (k >= 0)
        ui_model_pick(&u->m, i, (size_t)k);
    reload(u);
}

static void cycle(ui *u, form_priv *f, int dir)
{
    ui_model_cycle(&u->m, cur_param(f), dir);
    reload(u);
}

/* Keys on a choice or a switch: UI_HANDLED, or 0 for the usual ones. */
static int picked_key(ui *u, form_priv *f, ui_action a, const ui_key *k)
{
    int sw = kind_at(u, cur_param(f)) == TL_PK_SWITCH;
    int space = !k->is_key && k->code == ' ';
    int left = k->is_key && k->code == KEY_LEFT, right = k->is_key && k->code == KEY_RIGHT;
    if (a == ACT_OPEN && !sw) {
        pick_option(u, f);
        return UI_HANDLED;
    }
    if (a != ACT_NONE)
        return 0;
    if (space && !sw)
        pick_option(u, f);
    else if (space || left || right)
        cycle(u, f, left ? -1 : 1);
    return UI_HANDLED; /* typing does not change a choice or a switch */
}

static void next_method(ui *u)
{
    size_t n;
    tl_problem_methods(u->m.p, &n);
    if (n < 2) {
        ui_msg(u, "%s", _("This problem has one method."));
        return;
    }
    ui_model_next_method(&u->m);
    ui_msg(u, _("Method: %s"), _(ui_model_method_label(&u->m)));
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
    long per = f->per_page, n = (long)f->nrows, cur = (long)f->cur;
    if (is_picked(u, cur_param(f)) && picked_key(u, f, a, k))
        return UI_HANDLED;
    switch (a) {
    case ACT_OPEN: /* Enter: an invalid value keeps the cursor in its field */
        commit(u);
        if (!u->m.err[cur_param(f)][0])
            go_to(u, cur + 1);
        else
            f->fresh = 1; /* typing replaces the refused text */
        break;
    case ACT_NEXT: case ACT_DOWN: commit(u); go_to(u, cur + 1); break;
    case ACT_PREV: case ACT_UP: commit(u); go_to(u, cur - 1); break;
    case ACT_PGDN: commit(u); go_to(u, cur + per < n ? cur + per : n - 1); break;
    case ACT_PGUP: commit(u); go_to(u, cur - per > 0 ? cur - per : 0); break;
    case ACT_RUN: commit(u); run_now(u); break;
    case ACT_REVERT: ui_model_reset_field(&u->m, cur_param(f)); reload(u); break;
    case ACT_RESET:
        ui_model_reset(&u->m);
        reload(u);
        ui_msg(u, "%s", u->m.task ? _("All values reset to the task.")
                                  : _("All values reset to the variant."));
        break;
    case ACT_CLEAR: form_driver(f->form, REQ_CLR_FIELD); f->fresh = 0; break;
    case ACT_METHOD: commit(u); next_method(u); break;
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
    .help = N_("The parameters of the chosen variant or task. Type a new value into a field "
               "(the first character replaces it; arrows and Backspace edit it) and press "
               "Enter or Tab. A value outside the allowed range is refused with the reason, "
               "and the computation cannot run until it is corrected. A choice opens its "
               "list with Enter or Space (Left/Right take the next option), Space switches "
               "a switch, an interval is typed as lo..hi. '*' marks a value different from "
               "the variant's or task's, '!' an invalid one. F2 undoes one field, F3 all of "
               "them. F7 takes the next method. F5 runs. Your edits are remembered for the "
               "next session."),
    .enter = form_enter,
    .leave = form_leave,
    .layout = form_layout,
    .unlayout = form_unlayout,
    .draw = form_draw,
    .show = form_refresh,
    .key = form_key,
    .sync = form_sync,
};
