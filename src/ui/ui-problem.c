/* trajlab ui: the problem screen: what the problem computes (with the
 * book's section and equations), and its variant table (menu library) with
 * the key parameters; a typed number jumps to that variant. The book's
 * tasks the problem serves follow the variants: on a task's row the text
 * above is the task's statement, and Enter opens the form with its data. */
#include "ui/ui-impl.h"

#include <menu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLS 12
#define MAX_VARIANTS 1000

typedef struct problem_priv {
    size_t cur;          /* list row: variant cur + 1, or the defaults */
    char digits[8];      /* the number being typed */
    double digits_at;    /* when its last digit came */
    size_t col[MAX_COLS]; /* the parameters shown as columns */
    int colw[MAX_COLS];
    size_t ncols;
    WINDOW *win;
    MENU *menu;
    ITEM **items;
    char **names;
    size_t nitems;
    int top, height; /* where the list is */
} problem_priv;

/* The variant rows (the defaults' row when there is no table). */
static size_t nvariant_rows(const ui *u)
{
    return u->m.vars.count > 0 ? u->m.vars.count : 1;
}

static size_t nrows(const ui *u)
{
    size_t n = nvariant_rows(u);
    n = n < MAX_VARIANTS ? n : MAX_VARIANTS;
    return n + u->m.p->npresets;
}

/* The task of list row r, or NULL for a variant's row. */
static const tl_preset *row_task(const ui *u, size_t r)
{
    size_t nv = nvariant_rows(u) < MAX_VARIANTS ? nvariant_rows(u) : MAX_VARIANTS;
    return r >= nv && r - nv < u->m.p->npresets ? &u->m.p->presets[r - nv] : NULL;
}

static void pick_columns(const ui *u, problem_priv *q)
{
    const tl_problem *p = u->m.p;
    q->ncols = 0;
    for (size_t i = 0; i < p->nparams && q->ncols < MAX_COLS; i++)
        if (p->params[i].flags & TL_P_KEY)
            q->col[q->ncols++] = i;
    for (size_t i = 0; q->ncols == 0 && i < p->nparams && i < 8; i++)
        q->col[i] = i, q->ncols = i + 1;
}

static void value_text(const ui *u, size_t row, size_t param, char *buf, size_t len)
{
    const double *v = tl_variant_row(&u->m.vars, row + 1);
    double def[TL_MAX_PARAMS];
    if (!v) {
        for (size_t k = 0; k < u->m.p->nparams && k < TL_MAX_PARAMS; k++)
            def[k] = u->m.p->params[k].def;
        v = def;
    }
    tl_app_cell_text(u->m.p, v, param, buf, len);
}

static void column_widths(const ui *u, problem_priv *q)
{
    for (size_t c = 0; c < q->ncols; c++) {
        const tl_param_def *d = &u->m.p->params[q->col[c]];
        int w = ui_text_width(d->symbol[0] ? tl_app_symbol(d->symbol) : d->name, u->utf8);
        int wu = ui_text_width(_(d->unit), u->utf8);
        w = w > wu ? w : wu;
        for (size_t r = 0; r < u->m.vars.count; r++) {
            char buf[64];
            value_text(u, r, q->col[c], buf, sizeof buf);
            int n = (int)strlen(buf);
            w = w > n ? w : n;
        }
        q->colw[c] = w + 2;
    }
}

/* One line of the table: the variant number, then each column right
 * aligned (cells may be UTF-8: padded by width). */
static void table_line(const ui *u, const problem_priv *q, const char *first,
                       const char *const *cells, char *buf, size_t len)
{
    size_t used = (size_t)snprintf(buf, len, "%5s ", first);
    for (size_t c = 0; c < q->ncols && used < len; c++) {
        int pad = q->colw[c] - ui_text_width(cells[c], u->utf8);
        used += (size_t)snprintf(buf + used, len - used, "%*s%s", pad > 0 ? pad : 0, "",
                                 cells[c]);
    }
}

static void row_name(const ui *u, const problem_priv *q, size_t r, char *buf, size_t len)
{
    char vals[MAX_COLS][64], num[24];
    const char *cells[MAX_COLS];
    const tl_preset *t = row_task(u, r);
    if (t) {
        snprintf(buf, len, "%s %-5s %s", _("task"), t->id, _(t->title));
        return;
    }
    if (u->m.vars.count == 0) {
        snprintf(buf, len, "      %s", _("the default values (the book's example)"));
        return;
    }
    for (size_t c = 0; c < q->ncols; c++) {
        value_text(u, r, q->col[c], vals[c], sizeof vals[c]);
        cells[c] = vals[c];
    }
    /* a row rebuilt from a damaged table (a provenance note) is starred */
    const char *note = tl_variant_note(&u->m.vars, r + 1);
    snprintf(num, sizeof num, "%zu%s", r + 1, note && note[0] ? "*" : "");
    table_line(u, q, num, cells, buf, len);
}

static void problem_enter(ui *u)
{
    problem_priv *q = calloc(1, sizeof *q);
    u->priv[UI_I_PROBLEM] = q;
    if (!q)
        return;
    q->cur = u->m.variant > 0 ? u->m.variant - 1 : 0;
    for (size_t r = 0; u->m.task && r < nrows(u); r++)
        if (row_task(u, r) == u->m.task)
            q->cur = r;
    pick_columns(u, q);
    column_widths(u, q);
}

static void problem_leave(ui *u)
{
    free(u->priv[UI_I_PROBLEM]);
    u->priv[UI_I_PROBLEM] = NULL;
}

static void problem_unlayout(ui *u)
{
    problem_priv *q = u->priv[UI_I_PROBLEM];
    if (q->menu) {
        unpost_menu(q->menu);
        free_menu(q->menu);
    }
    for (size_t i = 0; i < q->nitems; i++) {
        if (q->items && q->items[i])
            free_item(q->items[i]);
        if (q->names)
            free(q->names[i]);
    }
    free(q->items);
    free(q->names);
    if (q->win)
        delwin(q->win);
    q->menu = NULL;
    q->items = NULL;
    q->names = NULL;
    q->nitems = 0;
    q->win = NULL;
}

/* Rows a text takes: at most 4. */
static int text_rows(const ui *u, const char *s)
{
    int rows = 0;
    while (*s && rows < 4) {
        size_t next;
        ui_text_wrap(s, COLS - 2, u->utf8, &next);
        rows++;
        if (!next)
            break;
        s += next;
    }
    return rows;
}

/* Rows the description takes: the problem's, or the longest statement of
 * its tasks (shown there on a task's row); at most 4. */
static int about_rows(const ui *u)
{
    int rows = text_rows(u, _(u->m.p->about));
    for (size_t t = 0; t < u->m.p->npresets; t++) {
        int r = text_rows(u, _(u->m.p->presets[t].statement)) + 1;
        rows = r > rows ? r : rows;
    }
    return rows < 4 ? rows : 4;
}

static int make_list(ui *u, problem_priv *q)
{
    size_t n = nrows(u);
    q->items = calloc(n + 1, sizeof *q->items);
    q->names = calloc(n, sizeof *q->names);
    if (!q->items || !q->names)
        return -1;
    q->nitems = n;
    for (size_t r = 0; r < n; r++) {
        char text[1024], shown[4096];
        row_name(u, q, r, text, sizeof text);
        ui_text_fit(text, u->utf8, COLS - 3, 0, shown, sizeof shown);
        if (!(q->names[r] = strdup(shown)) || !(q->items[r] = new_item(q->names[r], "")))
            return -1;
    }
    return 0;
}

static void problem_layout(ui *u)
{
    problem_priv *q = u->priv[UI_I_PROBLEM];
    if (!q)
        return;
    q->top = 3 + about_rows(u) + 3;
    q->height = LINES - 2 - q->top;
    if (q->cur >= nrows(u))
        q->cur = 0;
    q->win = newwin(q->height, COLS, q->top, 0);
    if (!q->win || make_list(u, q) != 0 || !(q->menu = new_menu(q->items))) {
        problem_unlayout(u);
        return;
    }
    set_menu_win(q->menu, q->win);
    set_menu_sub(q->menu, q->win);
    set_menu_format(q->menu, q->height, 1);
    set_menu_mark(q->menu, "> ");
    menu_opts_off(q->menu, O_SHOWDESC);
    set_menu_fore(q->menu, ui_attr(u, UI_R_SELECT));
    set_menu_back(q->menu, ui_attr(u, UI_R_NORMAL));
    set_current_item(q->menu, q->items[q->cur]);
    post_menu(q->menu);
}

static void draw_table_head(ui *u, const problem_priv *q, int y)
{
    const char *sym[MAX_COLS], *unit[MAX_COLS];
    char line[1024];
    if (u->m.vars.count == 0)
        return;
    for (size_t c = 0; c < q->ncols; c++) {
        const tl_param_def *d = &u->m.p->params[q->col[c]];
        sym[c] = d->symbol[0] ? tl_app_symbol(d->symbol) : d->name;
        unit[c] = _(d->unit);
    }
    table_line(u, q, _("No."), sym, line, sizeof line);
    ui_put(u, stdscr, y, 2, COLS - 3, line, UI_R_TITLE);
    table_line(u, q, "", unit, line, sizeof line);
    ui_put(u, stdscr, y + 1, 2, COLS - 3, line, UI_R_DIM);
}

static void problem_draw(ui *u)
{
    problem_priv *q = u->priv[UI_I_PROBLEM];
    const tl_problem *p = u->m.p;
    char where[256];
    snprintf(where, sizeof where, "%s %s  >  %s", ui_problem_kind(p), p->section,
             _("variants"));
    ui_draw_header(u, where);
    ui_putf(u, stdscr, 1, 1, COLS - 2, UI_R_TITLE, _("%s, section %s: %s"), ui_problem_kind(p), p->section,
            ui_problem_title(p));
    if (u->utf8 && p->title_ru)
        ui_putf(u, stdscr, 2, 1, COLS - 2, UI_R_DIM, "\xC2\xAB%s\xC2\xBB", p->title_ru);
    const tl_preset *t = q ? row_task(u, q->cur) : NULL;
    if (t) {
        ui_putf(u, stdscr, 3, 1, COLS - 2, UI_R_TITLE, "%s %s: %s", _("Task"), t->id,
                _(t->title));
        ui_put_wrapped(u, 4, 1, COLS - 2, 3, _(t->statement), UI_R_NORMAL);
    } else {
        ui_put_wrapped(u, 3, 1, COLS - 2, 4, _(p->about), UI_R_NORMAL);
    }
    if (!q)
        return;
    if (u->m.load_err[0])
        ui_put(u, stdscr, q->top - 2, 1, COLS - 2, u->m.load_err, UI_R_ERROR);
    else
        draw_table_head(u, q, q->top - 2);
    const char *note = t ? NULL : tl_variant_note(&u->m.vars, q->cur + 1);
    if (!u->msg[0] && note && note[0]) {
        char line[1024];
        snprintf(line, sizeof line, _("* variant %zu is reconstructed: %s"), q->cur + 1, note);
        ui_put(u, stdscr, LINES - 2, 0, COLS, line, UI_R_DIM);
    } else if (!u->msg[0]) {
        char hint[256];
        snprintf(hint, sizeof hint,
                 u->m.vars.count ? _("%zu variants: Enter takes the highlighted one; type a "
                                     "number to jump.")
                                 : _("No variant table: Enter edits the default values."),
                 u->m.vars.count);
        ui_put(u, stdscr, LINES - 2, 0, COLS, hint, UI_R_DIM);
    }
}

static void problem_refresh(ui *u)
{
    problem_priv *q = u->priv[UI_I_PROBLEM];
    if (q && q->win) {
        touchwin(q->win); /* stdscr was drawn over it */
        wnoutrefresh(q->win);
    }
}

static void set_row(problem_priv *q, size_t r)
{
    if (r >= q->nitems)
        return;
    q->cur = r;
    if (q->menu)
        set_current_item(q->menu, q->items[r]);
}

static void move_by(problem_priv *q, long d)
{
    long r = (long)q->cur + d;
    if (r < 0)
        r = 0;
    if (r >= (long)q->nitems)
        r = (long)q->nitems - 1;
    set_row(q, (size_t)r);
}

/* A digit: the number typed so far (a pause of 1.5 s starts a new one). */
static void type_digit(ui *u, problem_priv *q, wint_t c)
{
    double t = ui_now_ms();
    size_t n = strlen(q->digits);
    if (t - q->digits_at > 1500 || n + 1 >= sizeof q->digits)
        n = 0;
    q->digits[n] = (char)c;
    q->digits[n + 1] = '\0';
    q->digits_at = t;
    unsigned long v = strtoul(q->digits, NULL, 10);
    if (v == 0 || v > u->m.vars.count) { /* start again with this digit */
        q->digits[0] = (char)c;
        q->digits[1] = '\0';
        v = (unsigned long)(c - '0');
    }
    if (v >= 1 && v <= u->m.vars.count) {
        set_row(q, v - 1);
        ui_msg(u, _("Variant %lu: Enter to take it."), v);
    }
}

static void choose(ui *u, problem_priv *q)
{
    size_t n = u->m.vars.count ? q->cur + 1 : 0;
    tl_error err;
    const tl_preset *t = row_task(u, q->cur);
    if (t) {
        if (ui_take_task(u, t))
            ui_push(u, &ui_screen_form);
        return;
    }
    if (n != u->m.variant || u->m.task) {
        size_t ne = ui_model_nedited(&u->m);
        char ask[256];
        snprintf(ask, sizeof ask,
                 P_("Drop your %zu edited value and take variant %zu?",
                    "Drop your %zu edited values and take variant %zu?", ne), ne, n);
        if (ne > 0 && !ui_confirm(u, ask))
            return;
        if (ui_model_variant(&u->m, n, &err) != TL_OK) {
            char why[TL_MSG_MAX];
            ui_error(u, "%s", tl_app_say_error(&err, why, sizeof why));
            return;
        }
    }
    ui_push(u, &ui_screen_form);
}

static int problem_key(ui *u, ui_action a, const ui_key *k)
{
    problem_priv *q = u->priv[UI_I_PROBLEM];
    if (!q || !q->menu)
        return 0;
    long page = q->height > 2 ? q->height - 1 : 1;
    switch (a) {
    case ACT_UP: move_by(q, -1); break;
    case ACT_DOWN: move_by(q, 1); break;
    case ACT_PGUP: move_by(q, -page); break;
    case ACT_PGDN: move_by(q, page); break;
    case ACT_HOME: set_row(q, 0); break;
    case ACT_END: set_row(q, q->nitems - 1); break;
    case ACT_OPEN: choose(u, q); break;
    case ACT_NONE:
        if (k->is_key || k->code < '0' || k->code > '9' || !u->m.vars.count)
            return 0;
        type_digit(u, q, k->code);
        break;
    default:
        return 0;
    }
    return UI_HANDLED;
}

const ui_screen ui_screen_problem = {
    .index = UI_I_PROBLEM,
    .name = N_("Problem and variants"),
    .help = N_("What the problem computes, with the book's section and equation numbers, "
               "and the table of its variants with their key parameters. Choose your "
               "variant (type its number, or move to it) and press Enter: the parameter "
               "form opens with that variant's values. The book's tasks the problem solves "
               "follow the variants: on a task the text above is its statement, and Enter "
               "opens the form with the task's data. F1 shows the problem's theory page "
               "(the model, its equations and symbols, what to look at) above these keys."),
    .enter = problem_enter,
    .leave = problem_leave,
    .layout = problem_layout,
    .unlayout = problem_unlayout,
    .draw = problem_draw,
    .show = problem_refresh,
    .key = problem_key,
};
