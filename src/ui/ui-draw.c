/* trajlab ui: attributes (colour or monochrome), text drawing, the header
 * and status lines, the yes/no box. */
#include <config.h>

#include "ui/ui-impl.h"
#include "io/safetext.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Colour pairs by role (0: none) and the attributes that go with them;
 * without colour (NO_COLOR, a monochrome terminal) only the attributes. */
typedef struct role_look {
    short fg, bg;    /* -1: the terminal's default */
    attr_t color_at; /* with colour */
    attr_t mono_at;  /* without */
} role_look;

static const role_look looks[UI_NROLES] = {
    [UI_R_NORMAL] = {-1, -1, A_NORMAL, A_NORMAL},
    [UI_R_HEADER] = {COLOR_WHITE, COLOR_BLUE, A_BOLD, A_REVERSE},
    [UI_R_KEY] = {COLOR_BLACK, COLOR_CYAN, A_NORMAL, A_REVERSE},
    [UI_R_LABEL] = {-1, -1, A_NORMAL, A_NORMAL},
    [UI_R_ERROR] = {COLOR_RED, -1, A_BOLD, A_BOLD},
    [UI_R_EDITED] = {COLOR_YELLOW, -1, A_BOLD, A_BOLD},
    [UI_R_DIM] = {-1, -1, A_DIM, A_DIM},
    [UI_R_TITLE] = {COLOR_CYAN, -1, A_BOLD, A_BOLD},
    [UI_R_SELECT] = {COLOR_BLACK, COLOR_CYAN, A_NORMAL, A_REVERSE},
    [UI_R_FIELD] = {-1, -1, A_UNDERLINE, A_UNDERLINE},
    [UI_R_FIELD_CUR] = {COLOR_BLACK, COLOR_WHITE, A_NORMAL, A_REVERSE},
    [UI_R_OK] = {COLOR_GREEN, -1, A_NORMAL, A_NORMAL},
    [UI_R_BAR] = {COLOR_CYAN, -1, A_BOLD, A_BOLD},
};

void ui_colors_init(ui *u)
{
    const char *nc = getenv("NO_COLOR");
    u->color = has_colors() && !(nc && nc[0]);
    if (!u->color)
        return;
    start_color();
    int deflt = use_default_colors() == OK;
    for (int r = 1; r < UI_NROLES; r++) {
        short fg = looks[r].fg, bg = looks[r].bg;
        if (!deflt) {
            fg = fg < 0 ? COLOR_WHITE : fg;
            bg = bg < 0 ? COLOR_BLACK : bg;
        }
        init_pair((short)r, fg, bg);
    }
}

short ui_pair(const ui *u, ui_role r)
{
    return u->color && (looks[r].fg >= 0 || looks[r].bg >= 0) ? (short)r : 0;
}

attr_t ui_attr(const ui *u, ui_role r)
{
    if (!u->color)
        return looks[r].mono_at;
    short p = ui_pair(u, r);
    return looks[r].color_at | (p ? (attr_t)COLOR_PAIR(p) : 0);
}

void ui_set_attr(const ui *u, WINDOW *w, ui_role r)
{
    wattrset(w, (int)ui_attr(u, r));
}

int ui_put(const ui *u, WINDOW *w, int y, int x, int width, const char *s, ui_role r)
{
    char buf[4096];
    if (width <= 0)
        return 0;
    int cells = ui_text_fit(s, u->utf8, width, 0, buf, sizeof buf);
    ui_set_attr(u, w, r);
    mvwaddstr(w, y, x, buf);
    wattrset(w, A_NORMAL);
    return cells;
}

void ui_putf(const ui *u, WINDOW *w, int y, int x, int width, ui_role r, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    ui_put(u, w, y, x, width, buf, r);
}

int ui_put_wrapped(const ui *u, int y, int x, int width, int rows, const char *s, ui_role r)
{
    int used = 0;
    while (*s && used < rows) {
        size_t next, n = ui_text_wrap(s, width, u->utf8, &next);
        char line[1024];
        if (used == rows - 1 && s[next]) { /* the last row: cut with an ellipsis */
            ui_put(u, stdscr, y + used, x, width, s, r);
            return used + 1;
        }
        ui_text_copy(line, sizeof line, s, n);
        ui_put(u, stdscr, y + used, x, width, line, r);
        used++;
        if (next == 0)
            break;
        s += next;
    }
    return used;
}

void ui_hline(const ui *u, int y)
{
    ui_set_attr(u, stdscr, UI_R_DIM);
    mvwhline(stdscr, y, 0, ACS_HLINE, COLS);
    wattrset(stdscr, A_NORMAL);
}

void ui_draw_header(ui *u, const char *where)
{
    char left[512];
    snprintf(left, sizeof left, " trajlab %s  %s", PACKAGE_VERSION, where);
    ui_set_attr(u, stdscr, UI_R_HEADER);
    mvwhline(stdscr, 0, 0, ' ', COLS);
    ui_put(u, stdscr, 0, 0, COLS - 1, left, UI_R_HEADER);
}

void ui_draw_status(ui *u)
{
    if (!u->msg[0])
        return;
    /* a message may quote a value or a file name the user typed */
    char safe[4 * sizeof u->msg + 1];
    tl_safe_text(u->msg, safe, sizeof safe, 0);
    wmove(stdscr, LINES - 2, 0);
    wclrtoeol(stdscr);
    ui_put(u, stdscr, LINES - 2, 0, COLS, safe, u->msg_error ? UI_R_ERROR : UI_R_OK);
}

const char *ui_problem_title(const tl_problem *p)
{
    return tl_app_problem_title(p);
}

const char *ui_chapter_title(const ui_chapter *ch)
{
    return ui_lang_ru() ? ch->title_ru : ch->title;
}

const char *ui_section_title(const ui_section *s)
{
    return ui_lang_ru() ? s->title_ru : s->title;
}

const char *ui_problem_kind(const tl_problem *p)
{
    return strcmp(p->kind, "lab") == 0 ? _("Lab") : _("Task");
}

/* ---- the yes/no box ----------------------------------------------------- */

static void draw_box(ui *u, const char *q)
{
    int w = COLS - 8 < 60 ? COLS - 8 : 60, rows = 0;
    for (const char *s = q; *s && rows < 8; rows++) {
        size_t next;
        ui_text_wrap(s, w - 4, u->utf8, &next);
        if (next == 0)
            break;
        s += next;
    }
    int h = rows + 4, y = (LINES - h) / 2, x = (COLS - w) / 2;
    WINDOW *win = newwin(h, w, y, x);
    if (!win)
        return;
    werase(win);
    box(win, 0, 0);
    const char *s = q;
    for (int r = 0; r < rows && *s; r++) {
        size_t next, n = ui_text_wrap(s, w - 4, u->utf8, &next);
        char line[512];
        ui_text_copy(line, sizeof line, s, n);
        ui_put(u, win, 1 + r, 2, w - 4, line, UI_R_TITLE);
        s += next;
    }
    ui_put(u, win, h - 2, 2, w - 4, _("y: yes    n or Esc: no"), UI_R_NORMAL);
    wnoutrefresh(win);
    doupdate();
    delwin(win);
}

int ui_confirm(ui *u, const char *question)
{
    int redraw = 1;
    for (;;) {
        if (redraw) {
            ui_frame(u);
            if (!u->small)
                draw_box(u, question);
        }
        ui_key k;
        redraw = ui_read_key(u, &k, 250);
        if (ui_signalled()) /* "no": nothing is dropped; the loop then saves and ends */
            return 0;
        if (!redraw || k.is_key) {
            if (redraw && k.code == KEY_RESIZE) {
                ui_relayout(u);
                clearok(curscr, TRUE);
            }
            continue;
        }
        if (k.code == 'y' || k.code == 'Y')
            return 1;
        if (k.code == 'n' || k.code == 'N' || k.code == 27 || k.code == '\r' || k.code == 'q')
            return 0;
    }
}

/* ---- the pick list ------------------------------------------------------ */

static void draw_pick(ui *u, const char *title, const char *const *lines, size_t n,
                      size_t cur)
{
    int w = COLS - 8 < 70 ? COLS - 8 : 70, h = (int)n + 4;
    if (h > LINES - 2)
        h = LINES - 2;
    WINDOW *win = newwin(h, w, (LINES - h) / 2, (COLS - w) / 2);
    if (!win)
        return;
    werase(win);
    box(win, 0, 0);
    ui_put(u, win, 0, 2, w - 4, title, UI_R_TITLE);
    for (size_t k = 0; k < n && (int)k < h - 3; k++) {
        ui_put(u, win, 1 + (int)k, 1, 2, k == cur ? "> " : "  ", UI_R_SELECT);
        ui_put(u, win, 1 + (int)k, 3, w - 4, lines[k], k == cur ? UI_R_SELECT : UI_R_NORMAL);
    }
    ui_put(u, win, h - 2, 2, w - 4, _("Enter: take    Esc: leave as it was"), UI_R_DIM);
    wnoutrefresh(win);
    doupdate();
    delwin(win);
}

int ui_pick(ui *u, const char *title, const char *const *lines, size_t n, size_t cur)
{
    int redraw = 1;
    if (n == 0)
        return -1;
    cur = cur < n ? cur : 0;
    for (;;) {
        if (redraw) {
            ui_frame(u);
            if (!u->small)
                draw_pick(u, title, lines, n, cur);
        }
        ui_key k;
        redraw = ui_read_key(u, &k, 250);
        if (ui_signalled())
            return -1;
        if (!redraw)
            continue;
        if (k.is_key && k.code == KEY_RESIZE) {
            ui_relayout(u);
            clearok(curscr, TRUE);
        } else if (k.is_key && k.code == KEY_UP) {
            cur = (cur + n - 1) % n;
        } else if (k.is_key && k.code == KEY_DOWN) {
            cur = (cur + 1) % n;
        } else if ((k.is_key && k.code == KEY_ENTER) ||
                   (!k.is_key && (k.code == '\r' || k.code == '\n' || k.code == ' '))) {
            return (int)cur;
        } else if (!k.is_key && k.code == 27) {
            return -1;
        }
    }
}
