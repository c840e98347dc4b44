/* trajlab ui: "check my answers", from the results (c): a field for each
 * quantity the lab's report must contain (app-class.c: tl_class_items),
 * then Enter says of each answer given whether it is right, at the
 * quantity's tolerance, the same judgement as `trajlab check`. trajlab's
 * own values are not shown here (the results screen has them). */
#include "ui/ui-impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app-class.h"

#define TOP 4       /* the first row of the list */
#define FIELD_W 11
#define UNIT_W 6
#define TEXT_MAX 64

typedef struct check_priv {
    size_t items[TL_CLASS_MAX];
    size_t n, cur, top;
    char text[TL_CLASS_MAX][TEXT_MAX];
    tl_class_answer ans[TL_CLASS_MAX]; /* judged: ans[i].judged */
    size_t given, right;               /* of the last check */
    int checked;
    ui_line_field lf;
} check_priv;

static check_priv *priv(ui *u)
{
    return u->priv[UI_I_CHECK];
}

static void check_enter(ui *u)
{
    check_priv *c = calloc(1, sizeof *c);
    u->priv[UI_I_CHECK] = c;
    if (c && u->has_res)
        c->n = tl_class_items(u->res_p, c->items, TL_CLASS_MAX);
}

static int rows(void)
{
    int h = LINES - TOP - 4;
    return h > 1 ? h : 1;
}

static int label_w(void)
{
    int w = COLS - FIELD_W - UNIT_W - 33; /* room for right/wrong and the tolerance */
    return w > 40 ? 40 : w < 16 ? 16 : w;
}

static void take_text(check_priv *c)
{
    if (c->lf.form && c->cur < c->n)
        ui_line_field_text(&c->lf, c->text[c->cur], sizeof c->text[0]);
}

static void check_unlayout(ui *u)
{
    check_priv *c = priv(u);
    if (!c)
        return;
    take_text(c); /* what was typed survives a resize */
    ui_line_field_close(&c->lf);
}

static void check_leave(ui *u)
{
    check_unlayout(u);
    free(u->priv[UI_I_CHECK]);
    u->priv[UI_I_CHECK] = NULL;
}

/* The field on the current row (scrolled into view). */
static void check_layout(ui *u)
{
    check_priv *c = priv(u);
    if (!c || c->n == 0)
        return;
    size_t h = (size_t)rows();
    if (c->cur < c->top)
        c->top = c->cur;
    if (c->cur >= c->top + h)
        c->top = c->cur - h + 1;
    ui_line_field_open(u, &c->lf, TOP + (int)(c->cur - c->top), 2 + label_w() + 1, FIELD_W,
                       c->text[c->cur], TEXT_MAX - 1);
}

static void move_to(ui *u, check_priv *c, long d)
{
    if (c->n == 0)
        return;
    check_unlayout(u);
    long k = (long)c->cur + d;
    c->cur = k < 0 ? 0 : (size_t)k >= c->n ? c->n - 1 : (size_t)k;
    check_layout(u);
}

/* Every answer given is read and judged; the first that cannot be read
 * is reported and moved to. */
static void check_all(ui *u, check_priv *c)
{
    take_text(c);
    c->given = c->right = 0;
    c->checked = 0;
    for (size_t i = 0; i < c->n; i++) {
        tl_error err;
        c->ans[i].judged = 0;
        if (!c->text[i][0])
            continue;
        if (tl_class_parse_value(u->res_p, c->items[i], c->text[i], &c->ans[i], &err) !=
            TL_OK) {
            char said[TL_MSG_MAX];
            ui_error(u, "%s", tl_app_say_error(&err, said, sizeof said));
            move_to(u, c, (long)i - (long)c->cur);
            return;
        }
        tl_class_judge(u->res_p, &u->res, &c->ans[i]);
        c->given++;
        c->right += c->ans[i].right != 0;
    }
    c->checked = 1;
    if (c->given == 0)
        ui_msg(u, "%s", _("Type your values first: nothing to check."));
    else
        ui_msg(u, _("%zu of %zu right."), c->right, c->given);
}

static void draw_row(ui *u, const check_priv *c, size_t i, int y)
{
    const tl_output_def *d = &u->res_p->outputs[c->items[i]];
    int lw = label_w(), x = 2 + lw + 1;
    char tol[96];
    ui_put(u, stdscr, y, 2, lw, _(d->label), i == c->cur ? UI_R_TITLE : UI_R_NORMAL);
    ui_putf(u, stdscr, y, x, FIELD_W, UI_R_FIELD, "%-*s", FIELD_W, c->text[i]);
    x += FIELD_W + 1;
    ui_put(u, stdscr, y, x, UNIT_W, d->kind == TL_VAL_NUMBER ? _(d->unit) : "", UI_R_NORMAL);
    x += UNIT_W + 1;
    const tl_class_answer *a = &c->ans[i];
    if (!a->judged || !c->checked)
        return;
    tl_class_tolerance_text(&a->tol, d->unit, tol, sizeof tol);
    x += ui_put(u, stdscr, y, x, 8, a->right ? _("right") : _("wrong"),
                a->right ? UI_R_OK : UI_R_ERROR) + 1;
    ui_put(u, stdscr, y, x, COLS - x - 1, tol, UI_R_DIM);
}

static void check_draw(ui *u)
{
    check_priv *c = priv(u);
    ui_draw_header(u, _("check my answers"));
    if (!c || !u->has_res)
        return;
    tl_app_origin o = ui_result_origin(u);
    char line[512];
    ui_put(u, stdscr, 1, 1, COLS - 2, ui_problem_title(u->res_p), UI_R_TITLE);
    if (o.task)
        snprintf(line, sizeof line, _("Task %s: type your values, Enter checks them."),
                 o.task->id);
    else if (o.variant)
        snprintf(line, sizeof line, _("Variant %zu: type your values, Enter checks them."),
                 o.variant);
    else
        snprintf(line, sizeof line, "%s", _("Default values: type your values, Enter checks them."));
    ui_put(u, stdscr, 2, 1, COLS - 2, line, UI_R_NORMAL);
    if (c->n == 0) {
        ui_put(u, stdscr, TOP, 2, COLS - 4, _("This problem has no quantities to check."),
               UI_R_DIM);
        return;
    }
    for (int k = 0; k < rows() && c->top + (size_t)k < c->n; k++)
        draw_row(u, c, c->top + (size_t)k, TOP + k);
    if (!u->msg[0]) {
        const tl_output_def *d = &u->res_p->outputs[c->items[c->cur]];
        char tol[96];
        tl_tolerance t = tl_class_tolerance(u->res_p, c->items[c->cur]);
        tl_class_tolerance_text(&t, d->unit, tol, sizeof tol);
        snprintf(line, sizeof line, _("%s: checked to %s. A comma works as a point; yes/no; - "
                                      "for a value that does not occur."),
                 d->name, tol);
        ui_put(u, stdscr, LINES - 2, 0, COLS, line, UI_R_DIM);
    }
}

static void check_show(ui *u)
{
    check_priv *c = priv(u);
    if (c)
        ui_line_field_show(u, &c->lf);
}

static int check_key(ui *u, ui_action a, const ui_key *k)
{
    check_priv *c = priv(u);
    if (!c || !u->has_res)
        return 0;
    if (a == ACT_NONE && k->is_key && (k->code == KEY_UP || k->code == KEY_DOWN)) {
        move_to(u, c, k->code == KEY_UP ? -1 : 1);
        return UI_HANDLED;
    }
    switch (a) {
    case ACT_OPEN: check_all(u, c); break;
    case ACT_NEXT: move_to(u, c, 1); break;
    case ACT_PREV: move_to(u, c, -1); break;
    case ACT_BACK: case ACT_QUIT: case ACT_HELP: take_text(c); return 0;
    case ACT_CLEAR: case ACT_NONE: return ui_line_field_key(&c->lf, a, k);
    default: return 0;
    }
    return UI_HANDLED;
}

const ui_screen ui_screen_check = {
    .index = UI_I_CHECK,
    .name = N_("Check my answers"),
    .help = N_("Type the values you computed for the quantities your report must contain, "
               "in the units shown, and press Enter: each answer given is said right or "
               "wrong, with the tolerance it was checked to (the same as 'trajlab check'). "
               "Leave a field empty to skip it; type - for a value that does not occur in "
               "your variant. Tab, Up and Down move between the fields."),
    .enter = check_enter,
    .leave = check_leave,
    .layout = check_layout,
    .unlayout = check_unlayout,
    .draw = check_draw,
    .show = check_show,
    .key = check_key,
};
