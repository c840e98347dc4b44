/* trajlab ui: help for the screen below (F1 or ?): what it is for and all
 * its keys, from the key table; over the problem screen, the problem's
 * theory page first (app-help.h); and the screen shown when the terminal
 * is smaller than 80 x 24. */
#include "ui/ui-impl.h"
#include "app/app-help.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct help_priv {
    int top; /* first line shown */
    int nlines;
    char *page; /* the theory page of the open problem, or NULL */
    char why[TL_MSG_MAX]; /* why there is none, or "" */
} help_priv;

static void help_enter(ui *u)
{
    help_priv *h = calloc(1, sizeof(help_priv));
    u->priv[UI_I_HELP] = h;
    if (!h || ui_below(u) != &ui_screen_problem || !u->m.p)
        return;
    tl_error err;
    if (tl_app_help_page(u->m.p->id, &h->page, &err) != TL_OK)
        tl_app_say_error(&err, h->why, sizeof h->why);
}

static void help_leave(ui *u)
{
    help_priv *h = u->priv[UI_I_HELP];
    if (h)
        free(h->page);
    free(h);
    u->priv[UI_I_HELP] = NULL;
}

typedef struct help_ctx {
    ui *u;
    int y, skip, bottom;
    int line; /* lines counted so far */
} help_ctx;

static void help_line(help_ctx *c, const char *keys, const char *text, ui_role r)
{
    int y = c->y + c->line - c->skip;
    c->line++;
    if (y < c->y || y >= c->bottom)
        return;
    if (keys) {
        ui_put(c->u, stdscr, y, 3, 16, keys, UI_R_TITLE);
        ui_put(c->u, stdscr, y, 20, COLS - 21, text, r);
    } else {
        ui_put(c->u, stdscr, y, 1, COLS - 2, text, r);
    }
}

static void key_line(void *ctx, const char *keys, const char *text)
{
    help_line(ctx, keys, text, UI_R_NORMAL);
}

static void help_text(help_ctx *c, const char *s, ui_role r)
{
    while (*s) {
        size_t next, n = ui_text_wrap(s, COLS - 2, c->u->utf8, &next);
        char line[1024];
        ui_text_copy(line, sizeof line, s, n);
        help_line(c, NULL, line, r);
        if (!next)
            break;
        s += next;
    }
}

/* The page line by line as written (its lines fit 76 columns), so that
 * its tables and equations keep their layout. */
static void page_lines(help_ctx *c, const char *s)
{
    while (*s) {
        const char *nl = strchr(s, '\n');
        size_t n = nl ? (size_t)(nl - s) : strlen(s);
        char line[1024];
        ui_text_copy(line, sizeof line, s, n);
        help_line(c, NULL, line, UI_R_NORMAL);
        s += n + (nl != NULL);
    }
}

static void help_draw(ui *u)
{
    help_priv *h = u->priv[UI_I_HELP];
    const ui_screen *s = ui_below(u);
    char where[128];
    if (!h || !s)
        return;
    if (s == &ui_screen_problem && u->m.p)
        snprintf(where, sizeof where, "%s  >  %s", _("theory"), u->m.p->id);
    else
        snprintf(where, sizeof where, "%s  >  %s", _("help"), _(s->name));
    ui_draw_header(u, where);
    help_ctx c = {u, 1, h->top, LINES - 2, 0};
    if (h->page) {
        page_lines(&c, h->page);
        help_line(&c, NULL, "", UI_R_NORMAL);
        help_line(&c, NULL, _("This screen:"), UI_R_TITLE);
    } else if (h->why[0]) {
        help_text(&c, h->why, UI_R_ERROR);
        help_line(&c, NULL, "", UI_R_NORMAL);
    }
    help_text(&c, _(s->help), UI_R_NORMAL);
    help_line(&c, NULL, "", UI_R_NORMAL);
    help_line(&c, NULL, _("Keys:"), UI_R_TITLE);
    ui_key_help(1u << s->index, key_line, &c);
    help_line(&c, NULL, "", UI_R_NORMAL);
    help_text(&c,
              _("Your session (the problem, the variant, your edited values and a loaded "
                "table) is saved when you quit and also when the connection drops; trajlab "
                "starts where you left off. The batch commands do the same from a script: "
                "trajlab --help."),
              UI_R_DIM);
    h->nlines = c.line;
}

static int help_key(ui *u, ui_action a, const ui_key *k)
{
    help_priv *h = u->priv[UI_I_HELP];
    int page = LINES - 4;
    (void)k;
    if (!h)
        return 0;
    switch (a) {
    case ACT_UP: h->top -= h->top > 0; break;
    case ACT_DOWN: h->top += h->top + page < h->nlines; break;
    case ACT_PGUP: h->top = h->top > page ? h->top - page : 0; break;
    case ACT_PGDN: h->top = h->top + 2 * page < h->nlines ? h->top + page : (h->nlines > page ? h->nlines - page : 0); break;
    case ACT_HOME: h->top = 0; break;
    case ACT_END: h->top = h->nlines > page ? h->nlines - page : 0; break;
    case ACT_HELP: ui_pop(u); break;
    default: return 0;
    }
    return UI_HANDLED;
}

const ui_screen ui_screen_help = {
    .index = UI_I_HELP,
    .name = N_("Help"),
    .help = N_("Help."),
    .enter = help_enter,
    .leave = help_leave,
    .draw = help_draw,
    .key = help_key,
};

/* The terminal is too small: only quitting and redrawing work. */
static int small_key(ui *u, ui_action a, const ui_key *k)
{
    (void)u;
    (void)k;
    return a == ACT_QUIT || a == ACT_REDRAW ? 0 : UI_HANDLED;
}

static void small_draw(ui *u)
{
    (void)u;
}

const ui_screen ui_screen_small = {
    .index = UI_I_SMALL,
    .name = N_("Window too small"),
    .help = "",
    .draw = small_draw,
    .key = small_key,
};
