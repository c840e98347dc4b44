/* trajlab ui: the main menu: the book's chapters with their sections and,
 * under each, its registered problems (menu library), each followed by the
 * book's computer tasks it serves (its presets), by their numbers. A "continue" line on
 * top goes back to the last problem with its variant and edits. Chapter
 * and section lines are headings: the cursor skips them. */
#include "ui/ui-impl.h"

#include <menu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum row_kind { ROW_RESUME, ROW_CHAPTER, ROW_SECTION, ROW_PROBLEM, ROW_TASK } row_kind;

typedef struct menu_row {
    row_kind kind;
    const ui_chapter *ch;
    const ui_section *sec;
    const tl_problem *p;
    const tl_preset *task; /* ROW_TASK */
} menu_row;

#define MAX_ROWS 512

typedef struct menu_priv {
    menu_row rows[MAX_ROWS];
    size_t nrows;
    size_t cur;
    const tl_problem *cur_p; /* what the cursor is on, kept across layouts */
    const tl_preset *cur_task;
    int cur_resume;
    /* curses objects (layout) */
    WINDOW *win;
    MENU *menu;
    ITEM *items[MAX_ROWS + 1];
    char *names[MAX_ROWS];
    int height;
} menu_priv;

static void add_row(menu_priv *m, row_kind k, const ui_chapter *ch, const ui_section *sec,
                    const tl_problem *p)
{
    if (m->nrows < MAX_ROWS)
        m->rows[m->nrows++] = (menu_row){k, ch, sec, p, NULL};
}

static void add_problems(menu_priv *m, const ui_chapter *ch, const ui_section *sec)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        if (!ui_book_holds(ch, sec, all[i]))
            continue;
        add_row(m, ROW_PROBLEM, ch, sec, all[i]);
        for (size_t t = 0; t < all[i]->npresets && m->nrows < MAX_ROWS; t++) {
            add_row(m, ROW_TASK, ch, sec, all[i]);
            m->rows[m->nrows - 1].task = &all[i]->presets[t];
        }
    }
}

static void build_rows(ui *u, menu_priv *m)
{
    size_t nch;
    const ui_chapter *chs = ui_book_chapters(&nch);
    m->nrows = 0;
    if (u->m.p)
        add_row(m, ROW_RESUME, NULL, NULL, u->m.p);
    for (size_t c = 0; c < nch; c++) {
        add_row(m, ROW_CHAPTER, &chs[c], NULL, NULL);
        for (size_t s = 0; s < chs[c].nsections; s++) {
            add_row(m, ROW_SECTION, &chs[c], &chs[c].sections[s], NULL);
            add_problems(m, &chs[c], &chs[c].sections[s]);
        }
        add_problems(m, &chs[c], NULL);
    }
}

static int selectable(const menu_row *r)
{
    return r->kind == ROW_RESUME || r->kind == ROW_PROBLEM || r->kind == ROW_TASK;
}

static void resume_text(const ui *u, char *buf, size_t len)
{
    size_t ne = ui_model_nedited(&u->m);
    char var[64];
    if (u->m.task)
        snprintf(var, sizeof var, _("task %s"), u->m.task->id);
    else if (u->m.variant)
        snprintf(var, sizeof var, _("variant %zu"), u->m.variant);
    else
        snprintf(var, sizeof var, "%s", _("default values"));
    char edits[64] = "";
    if (ne > 0)
        snprintf(edits, sizeof edits, P_(", %zu edited value", ", %zu edited values", ne), ne);
    snprintf(buf, len, _("Continue: %s, %s%s"), ui_problem_title(u->m.p), var, edits);
}

static void row_text(const ui *u, const menu_row *r, char *buf, size_t len)
{
    switch (r->kind) {
    case ROW_RESUME:
        resume_text(u, buf, len);
        break;
    case ROW_CHAPTER:
        snprintf(buf, len, _("Chapter %d. %s"), r->ch->num, ui_chapter_title(r->ch));
        break;
    case ROW_SECTION:
        snprintf(buf, len, "   %-4s %s", r->sec->num, ui_section_title(r->sec));
        break;
    case ROW_PROBLEM: {
        const char *kind = ui_problem_kind(r->p);
        int pad = 7 - ui_text_width(kind, 1); /* padded by width, not bytes */
        snprintf(buf, len, "         %s%*s%s  [%s]", kind, pad > 0 ? pad : 1, "",
                 ui_problem_title(r->p), r->p->id);
        break;
    }
    case ROW_TASK:
        snprintf(buf, len, "             %s %-5s %s", _("task"), r->task->id, _(r->task->title));
        break;
    }
}

static size_t first_selectable(const menu_priv *m, size_t from, int dir)
{
    for (size_t i = from; i < m->nrows; i = dir > 0 ? i + 1 : i - 1) {
        if (selectable(&m->rows[i]))
            return i;
        if (dir < 0 && i == 0)
            break;
    }
    return (size_t)-1;
}

static void find_cursor(menu_priv *m)
{
    for (size_t i = 0; i < m->nrows; i++) {
        const menu_row *r = &m->rows[i];
        if ((m->cur_resume && r->kind == ROW_RESUME) ||
            (!m->cur_resume && r->kind != ROW_RESUME && selectable(r) && r->p == m->cur_p &&
             r->task == m->cur_task)) {
            m->cur = i;
            return;
        }
    }
    size_t f = first_selectable(m, 0, 1);
    m->cur = f == (size_t)-1 ? 0 : f;
}

/* Makes row m->cur current with its line on the page. The menu library
 * alone may leave it off the page after a long jump past rows that are not
 * selectable (seen with the cursor on the coverage task of chapter 3: the
 * last page shown, no highlighted line), so the page is set first. */
static void show_current(menu_priv *m)
{
    int top = top_row(m->menu), cur = (int)m->cur, h = m->height;
    int nrows = (int)m->nrows;
    if (cur < top || cur >= top + h) {
        int t = cur < top ? cur : cur - h + 1;
        if (t > nrows - h)
            t = nrows - h;
        set_top_row(m->menu, t < 0 ? 0 : t);
    }
    set_current_item(m->menu, m->items[m->cur]);
}

static void set_cursor(menu_priv *m, size_t i)
{
    if (i >= m->nrows)
        return;
    m->cur = i;
    m->cur_resume = m->rows[i].kind == ROW_RESUME;
    m->cur_p = m->rows[i].p;
    m->cur_task = m->rows[i].task;
    if (m->menu)
        show_current(m);
}

static void menu_enter(ui *u)
{
    menu_priv *m = calloc(1, sizeof *m);
    u->priv[UI_I_MENU] = m;
    if (m)
        m->cur_resume = u->resume;
}

static void menu_leave(ui *u)
{
    free(u->priv[UI_I_MENU]);
    u->priv[UI_I_MENU] = NULL;
}

static void menu_unlayout(ui *u)
{
    menu_priv *m = u->priv[UI_I_MENU];
    if (m->menu) {
        unpost_menu(m->menu);
        free_menu(m->menu);
    }
    for (size_t i = 0; i < m->nrows; i++) {
        if (m->items[i])
            free_item(m->items[i]);
        free(m->names[i]);
        m->items[i] = NULL;
        m->names[i] = NULL;
    }
    if (m->win)
        delwin(m->win);
    m->menu = NULL;
    m->win = NULL;
}

static int make_items(ui *u, menu_priv *m, int width)
{
    for (size_t i = 0; i < m->nrows; i++) {
        char text[512], shown[2048];
        row_text(u, &m->rows[i], text, sizeof text);
        ui_text_fit(text, u->utf8, width, 0, shown, sizeof shown);
        m->names[i] = strdup(shown);
        if (!m->names[i] || !(m->items[i] = new_item(m->names[i], "")))
            return -1;
        if (!selectable(&m->rows[i]))
            item_opts_off(m->items[i], O_SELECTABLE);
    }
    m->items[m->nrows] = NULL;
    return 0;
}

static void menu_layout(ui *u)
{
    menu_priv *m = u->priv[UI_I_MENU];
    if (!m)
        return;
    build_rows(u, m);
    find_cursor(m);
    m->height = LINES - 7;
    m->win = newwin(m->height, COLS, 1, 0);
    if (!m->win || make_items(u, m, COLS - 3) != 0 || !(m->menu = new_menu(m->items))) {
        menu_unlayout(u);
        return;
    }
    set_menu_win(m->menu, m->win);
    set_menu_sub(m->menu, m->win);
    set_menu_format(m->menu, m->height, 1);
    set_menu_mark(m->menu, "> ");
    menu_opts_off(m->menu, O_SHOWDESC);
    set_menu_fore(m->menu, ui_attr(u, UI_R_SELECT));
    set_menu_back(m->menu, ui_attr(u, UI_R_NORMAL));
    set_menu_grey(m->menu, ui_attr(u, UI_R_TITLE));
    set_current_item(m->menu, m->items[m->cur]);
    post_menu(m->menu);
}

static void describe(ui *u, const menu_row *r, int y, int rows)
{
    char head[512];
    if (r->kind == ROW_RESUME) {
        ui_put_wrapped(u, y, 1, COLS - 2, rows,
                       _("Back to the problem you worked on last, with its variant and your "
                         "edited values."),
                       UI_R_NORMAL);
        return;
    }
    if (r->kind == ROW_TASK) {
        snprintf(head, sizeof head, "%s %s: %s", _("Task"), r->task->id, _(r->task->title));
        ui_put(u, stdscr, y, 1, COLS - 2, head, UI_R_TITLE);
        ui_put_wrapped(u, y + 1, 1, COLS - 2, rows - 1, _(r->task->statement), UI_R_NORMAL);
        return;
    }
    if (r->kind != ROW_PROBLEM)
        return;
    snprintf(head, sizeof head, _("%s, section %s: %s"), ui_problem_kind(r->p), r->p->section,
             ui_problem_title(r->p));
    ui_put(u, stdscr, y, 1, COLS - 2, head, UI_R_TITLE);
    ui_put_wrapped(u, y + 1, 1, COLS - 2, rows - 1, _(r->p->about), UI_R_NORMAL);
}

static void menu_draw(ui *u)
{
    menu_priv *m = u->priv[UI_I_MENU];
    ui_draw_header(u, _("Savinov: Analysis and optimization of spacecraft trajectories"));
    ui_hline(u, LINES - 6);
    if (m && m->nrows)
        describe(u, &m->rows[m->cur], LINES - 5, 3);
}

static void menu_refresh(ui *u)
{
    menu_priv *m = u->priv[UI_I_MENU];
    if (m && m->win) {
        touchwin(m->win); /* stdscr was drawn over it */
        wnoutrefresh(m->win);
    }
}

static void move_by(menu_priv *m, long delta)
{
    long target = (long)m->cur + delta;
    if (target < 0)
        target = 0;
    if (target >= (long)m->nrows)
        target = (long)m->nrows - 1;
    int dir = delta > 0 ? 1 : -1;
    size_t i = first_selectable(m, (size_t)target, dir);
    if (i == (size_t)-1)
        i = first_selectable(m, (size_t)target, -dir);
    if (i != (size_t)-1)
        set_cursor(m, i);
}

static int is_lab(const menu_row *r)
{
    return r->kind == ROW_PROBLEM && strcmp(r->p->kind, "lab") == 0;
}

/* The chapter's first lab work (what a student opens it for: the
 * computer tasks before it are a step away), else its first problem. */
static void jump_chapter(ui *u, menu_priv *m, int n)
{
    size_t first = (size_t)-1;
    for (size_t i = 0; i < m->nrows; i++) {
        const menu_row *r = &m->rows[i];
        if (r->kind != ROW_PROBLEM || r->ch->num != n)
            continue;
        if (is_lab(r)) {
            set_cursor(m, i);
            return;
        }
        first = first == (size_t)-1 ? i : first;
    }
    if (first != (size_t)-1)
        set_cursor(m, first);
    else
        ui_msg(u, _("Chapter %d has no problems yet."), n);
}

/* The next (dir 1) or previous (-1) lab work from the cursor, around the
 * ends of the menu. */
static void next_lab(menu_priv *m, int dir)
{
    size_t n = m->nrows;
    for (size_t step = 1; step <= n; step++) {
        size_t i = (m->cur + (dir > 0 ? step : n - step)) % n;
        if (is_lab(&m->rows[i])) {
            set_cursor(m, i);
            return;
        }
    }
}

static void open_row(ui *u, const menu_row *r)
{
    if (!ui_open_problem(u, r->p))
        return;
    if (r->kind == ROW_TASK && !ui_take_task(u, r->task))
        return;
    ui_push(u, &ui_screen_problem);
    if (r->kind == ROW_RESUME || r->kind == ROW_TASK)
        ui_push(u, &ui_screen_form);
}

static int menu_key(ui *u, ui_action a, const ui_key *k)
{
    menu_priv *m = u->priv[UI_I_MENU];
    if (!m || !m->nrows)
        return 0;
    long page = m->height > 2 ? m->height - 1 : 1;
    switch (a) {
    case ACT_UP: move_by(m, -1); break;
    case ACT_DOWN: move_by(m, 1); break;
    case ACT_PGUP: move_by(m, -page); break;
    case ACT_PGDN: move_by(m, page); break;
    case ACT_HOME: move_by(m, -(long)m->nrows); break;
    case ACT_END: move_by(m, (long)m->nrows); break;
    case ACT_OPEN: open_row(u, &m->rows[m->cur]); break;
    case ACT_NEXT_LAB: next_lab(m, 1); break;
    case ACT_PREV_LAB: next_lab(m, -1); break;
    case ACT_NONE:
        if (k->is_key || k->code < '1' || k->code > '5')
            return 0;
        jump_chapter(u, m, (int)(k->code - '0'));
        break;
    default:
        return 0;
    }
    return UI_HANDLED;
}

const ui_screen ui_screen_menu = {
    .index = UI_I_MENU,
    .name = N_("Main menu"),
    .help = N_("The chapters of the book with their sections; under each section its lab "
               "works and computer tasks, and under a problem the book's tasks it solves, "
               "by their numbers. Move with the arrows, open a problem or a task with Enter "
               "(a task opens the form with its data); 1 to 5 go to the first lab of a "
               "chapter, n and N to the next and the previous lab. "
               "The first line, when there is one, continues your last session."),
    .enter = menu_enter,
    .leave = menu_leave,
    .layout = menu_layout,
    .unlayout = menu_unlayout,
    .draw = menu_draw,
    .show = menu_refresh,
    .key = menu_key,
};
