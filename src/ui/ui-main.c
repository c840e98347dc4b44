/* trajlab ui: start-up, the screen stack, the main loop, signals, exit. */
#include <config.h>

#include "ui/ui.h"
#include "ui/ui-impl.h"
#include "io/safetext.h"
#include "io/table.h"
#include "render/render.h"

#include <langinfo.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The only global: set by the signal handler, read by the loops. */
static volatile sig_atomic_t got_signal;

static void on_signal(int sig)
{
    got_signal = sig;
}

int ui_signalled(void)
{
    return got_signal != 0;
}

/* No SA_RESTART: a read blocked in get_wch returns, and the loop saves. */
static void catch_signals(void)
{
    static const int sigs[] = {SIGHUP, SIGTERM, SIGINT};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
}

/* ---- the screen stack ------------------------------------------------ */

const ui_screen *ui_top(const ui *u)
{
    return u->depth ? u->stack[u->depth - 1] : NULL;
}

const ui_screen *ui_below(const ui *u)
{
    return u->depth > 1 ? u->stack[u->depth - 2] : NULL;
}

static void unlayout_top(ui *u)
{
    const ui_screen *s = ui_top(u);
    if (u->laid_out && s && s->unlayout)
        s->unlayout(u);
    u->laid_out = 0;
}

void ui_relayout(ui *u)
{
    unlayout_top(u);
}

void ui_push(ui *u, const ui_screen *s)
{
    if (u->depth == UI_DEPTH)
        return;
    unlayout_top(u);
    u->stack[u->depth++] = s;
    if (s->enter)
        s->enter(u);
}

void ui_pop(ui *u)
{
    if (u->depth <= 1)
        return;
    unlayout_top(u);
    const ui_screen *s = u->stack[--u->depth];
    if (s->leave)
        s->leave(u);
}

static void ensure_layout(ui *u)
{
    const ui_screen *s = ui_top(u);
    u->small = COLS < UI_MIN_COLS || LINES < UI_MIN_LINES;
    if (u->small || u->laid_out)
        return;
    if (s->layout)
        s->layout(u);
    u->laid_out = 1;
}

/* ---- messages ---------------------------------------------------------- */

static void vmsg(ui *u, int error, const char *fmt, va_list ap)
{
    vsnprintf(u->msg, sizeof u->msg, fmt, ap);
    u->msg_error = error;
}

void ui_msg(ui *u, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(u, 0, fmt, ap);
    va_end(ap);
}

void ui_error(ui *u, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(u, 1, fmt, ap);
    va_end(ap);
}

/* ---- drawing and input ------------------------------------------------- */

static void draw_small(ui *u)
{
    char text[256];
    snprintf(text, sizeof text,
             _("The window is %d x %d: please enlarge the window to at least %d x %d. "
               "(F10 or q quits.)"),
             COLS, LINES, UI_MIN_COLS, UI_MIN_LINES);
    int w = COLS > 4 ? COLS - 2 : COLS;
    ui_put_wrapped(u, LINES / 2 > 1 ? LINES / 2 - 1 : 0, COLS > 4 ? 1 : 0, w, LINES, text,
                   UI_R_TITLE);
}

void ui_frame(ui *u)
{
    const ui_screen *s = ui_top(u);
    ensure_layout(u);
    u->cursor = 0;
    werase(stdscr);
    if (u->small) {
        draw_small(u);
    } else {
        s->draw(u);
        ui_draw_status(u);
        ui_draw_keyline(u, 1u << s->index);
    }
    wnoutrefresh(stdscr);
    if (!u->small && s->show)
        s->show(u);
    if (u->cursor != u->shown_cursor) {
        curs_set(u->cursor);
        u->shown_cursor = u->cursor;
    }
    doupdate();
}

double ui_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* get_wch returns ERR at once, again and again, when the terminal has gone
 * (end of file without a SIGHUP): count those and end the session. */
int ui_read_key(ui *u, ui_key *k, int ms)
{
    wint_t ch;
    double t0 = ms > 0 ? ui_now_ms() : 0;
    timeout(ms);
    int r = get_wch(&ch);
    if (r == ERR) {
        if (ms > 0 && ui_now_ms() - t0 < ms / 4.0 && ++u->dead_reads > 200)
            got_signal = SIGHUP;
        return 0;
    }
    u->dead_reads = 0;
    k->is_key = r == KEY_CODE_YES;
    k->code = ch;
    return 1;
}

/* ---- the open problem and its results --------------------------------- */

int ui_open_problem(ui *u, const tl_problem *p)
{
    char q[TL_MSG_MAX];
    if (u->m.p == p)
        return 1;
    if (u->m.p && u->m.dirty && ui_model_nedited(&u->m) > 0) {
        snprintf(q, sizeof q,
                 P_("Drop the %zu edited value of \"%s\" and open \"%s\"?",
                    "Drop the %zu edited values of \"%s\" and open \"%s\"?",
                    ui_model_nedited(&u->m)),
                 ui_model_nedited(&u->m), ui_problem_title(u->m.p), ui_problem_title(p));
        if (!ui_confirm(u, q))
            return 0;
    }
    ui_model_close(&u->m);
    ui_model_open(&u->m, p, tl_datadir());
    if (u->m.load_err[0])
        ui_error(u, "%s", u->m.load_err);
    return u->m.p != NULL;
}

int ui_take_task(ui *u, const tl_preset *t)
{
    char q[TL_MSG_MAX], why[TL_MSG_MAX];
    tl_error err;
    size_t ne = ui_model_nedited(&u->m);
    if (u->m.task == t)
        return 1; /* the same task: its edits stay */
    snprintf(q, sizeof q,
             P_("Drop your %zu edited value and take task %s?",
                "Drop your %zu edited values and take task %s?", ne), ne, t->id);
    if (ne > 0 && !ui_confirm(u, q))
        return 0;
    if (ui_model_task(&u->m, t, &err) != TL_OK) {
        ui_error(u, "%s", tl_app_say_error(&err, why, sizeof why));
        return 0;
    }
    return 1;
}

void ui_drop_result(ui *u)
{
    if (u->has_res)
        tl_result_free(&u->res);
    tl_table_free(&u->res_tab);
    u->has_res = 0;
    u->res_said[0] = '\0';
}

void ui_set_result(ui *u, tl_result *res)
{
    ui_drop_result(u);
    u->res = *res;
    u->has_res = 1;
    u->res_p = u->m.p;
    u->res_variant = u->m.variant;
    u->res_task = u->m.task;
    u->res_method = u->m.method;
    memcpy(u->res_val, u->m.val, sizeof u->res_val);
    tl_app_origin o = {.variant = u->m.variant, .task = u->m.task, .method = u->m.method};
    u->res_edited = tl_app_is_edited(u->m.p, &u->m.vars, &o, u->m.val);
    u->res_table_serial = u->m.table_serial;
    ui_table_text(&u->m, u->res_table, sizeof u->res_table);
    /* the run's own table: a later load must not change what is exported
       (without memory the export says nothing of it, and the result stays) */
    if (u->m.table.data && tl_table_copy(&u->m.table, &u->res_tab) != TL_OK)
        u->res_tab = (tl_table){0};
}

int ui_result_current(const ui *u)
{
    return u->has_res && u->res_p == u->m.p && u->res_variant == u->m.variant &&
           u->res_task == u->m.task && u->res_method == u->m.method &&
           memcmp(u->res_val, u->m.val, sizeof u->res_val) == 0 &&
           u->res_table_serial == u->m.table_serial;
}

tl_app_origin ui_result_origin(const ui *u)
{
    tl_app_origin o = {.variant = u->res_variant, .task = u->res_task,
                       .method = u->res_method, .edited = u->res_edited, .with_table = u->res_tab.data != NULL};
    return o;
}

/* ---- quitting and the session state ----------------------------------- */

static void sync_top(ui *u)
{
    const ui_screen *s = ui_top(u);
    if (u->laid_out && s && s->sync)
        s->sync(u);
}

/* Asks when there are edits not exported in this session: made now, or
 * restored from the last one (ui_model_restore makes the model dirty:
 * the student may not have exported them then either). */
void ui_request_quit(ui *u)
{
    sync_top(u);
    size_t n = u->m.p ? ui_model_nedited(&u->m) : 0;
    if (n > 0 && u->m.dirty) {
        char q[TL_MSG_MAX];
        snprintf(q, sizeof q,
                 _("Edited values not exported in this session: %zu (they are kept for your "
                   "next session). Quit trajlab?"),
                 n);
        if (!ui_confirm(u, q))
            return;
    }
    u->quit = 1;
}

/* Appends one sentence to what the start has to say (the status line of
 * the first screen): the session's damage, its table, its directory. */
static void say_more(char *buf, size_t len, const char *fmt, const char *arg)
{
    size_t used = strlen(buf);
    if (used && used + 2 < len) {
        snprintf(buf + used, len - used, " | ");
        used += 3;
    }
    if (used < len)
        snprintf(buf + used, len - used, fmt, arg);
}

/* The table of the last session: a file that no longer loads (moved,
 * edited into something else) is dropped with the reason; the session
 * goes on with the parameters alone. */
static void restore_table(ui *u, char *said, size_t len)
{
    tl_error err;
    char why[TL_MSG_MAX];
    if (ui_model_restore_table(&u->m, &u->st, &err) == TL_OK)
        return;
    tl_app_say_error(&err, why, sizeof why);
    say_more(said, len, _("Table dropped: %s"), why); /* short: the path is long */
}

/* The session file's lines that were skipped and the edits that no
 * longer fit the problem: said, so that nothing vanishes unnoticed. */
static void say_dropped(ui *u, char *said, size_t len)
{
    char what[UI_STATE_DROPPED_MAX + 2 * TL_MSG_MAX + 4], cut[TL_MSG_MAX] = "";
    if (u->st.cut_line[0])
        snprintf(cut, sizeof cut, _("\"%s\" (cut off)"), u->st.cut_line);
    snprintf(what, sizeof what, "%s%s%s%s%s", cut, cut[0] && u->st.dropped[0] ? ", " : "",
             u->st.dropped, (cut[0] || u->st.dropped[0]) && u->m.dropped[0] ? ", " : "",
             u->m.dropped);
    if (what[0])
        say_more(said, len, _("Not restored from the last session: %s"), what);
}

static void load_state(ui *u)
{
    tl_error err;
    char said[TL_MSG_MAX] = "", why[TL_MSG_MAX];
    ui_state_init(&u->st);
    if (ui_state_path(u->state_path, sizeof u->state_path) != 0) {
        u->state_path[0] = '\0';
        return;
    }
    if (ui_state_load(u->state_path, &u->st, &err) != TL_OK) {
        say_more(said, sizeof said, _("The last session could not be read: %s"),
                 tl_app_say_error(&err, why, sizeof why));
    } else {
        const tl_problem *p = u->st.problem[0] ? tl_problem_find(u->st.problem) : NULL;
        if (p)
            ui_model_open(&u->m, p, tl_datadir());
        if (p && u->m.p)
            ui_model_restore(&u->m, &u->st);
        say_dropped(u, said, sizeof said);
        if (p)
            restore_table(u, said, sizeof said);
        u->resume = u->m.p != NULL;
    }
    /* said now, not only on stderr after the session it would not keep */
    if (ui_state_dir_check(u->state_path, &err) != TL_OK) {
        u->state_unwritable = 1;
        say_more(said, sizeof said, _("This session will not be kept: %s"),
                 tl_app_say_error(&err, why, sizeof why));
    }
    if (said[0])
        ui_error(u, "%s", said);
}

static void save_state(ui *u)
{
    tl_error err;
    if (!u->state_path[0])
        return;
    ui_model_save(&u->m, &u->st);
    if (ui_state_save(u->state_path, &u->st, &err) != TL_OK && !u->state_unwritable)
        tl_app_say_error(&err, u->msg, sizeof u->msg); /* shown on stderr at exit */
    else
        u->msg[0] = '\0';
}

/* ---- the loop -------------------------------------------------------------- */

static void global_action(ui *u, ui_action a)
{
    switch (a) {
    case ACT_HELP:
        if (ui_top(u) != &ui_screen_help && !u->small)
            ui_push(u, &ui_screen_help);
        break;
    case ACT_QUIT:
        ui_request_quit(u);
        break;
    case ACT_REDRAW:
        clearok(curscr, TRUE);
        break;
    case ACT_BACK:
        ui_pop(u);
        break;
    default:
        break;
    }
}

static void dispatch(ui *u, const ui_key *k)
{
    if (k->is_key && k->code == KEY_RESIZE) {
        ui_relayout(u);
        clearok(curscr, TRUE);
        return;
    }
    const ui_screen *s = u->small ? &ui_screen_small : ui_top(u);
    const ui_binding *b = ui_key_find(1u << s->index, k);
    ui_action a = b ? b->action : ACT_NONE;
    u->msg[0] = '\0';
    int fl = s->key ? s->key(u, a, k) : 0;
    if (!(fl & UI_HANDLED))
        global_action(u, a);
}

static void loop(ui *u)
{
    int redraw = 1;
    while (!u->quit && !got_signal) {
        if (redraw)
            ui_frame(u);
        ui_key k;
        redraw = ui_read_key(u, &k, 250);
        if (redraw)
            dispatch(u, &k);
    }
}

static SCREEN *start_curses(ui *u)
{
    /* PuTTY (by default), the Linux console and tmux under TERM=xterm
     * ignore the VT100 line-drawing switch in UTF-8 mode and show "qqqq":
     * in a UTF-8 locale lines are drawn with Unicode's box characters
     * instead. A user's own setting of the variable wins. */
    if (strcmp(nl_langinfo(CODESET), "UTF-8") == 0)
        setenv("NCURSES_NO_UTF8_ACS", "1", 0);
    SCREEN *scr = newterm(NULL, stdout, stdin);
    if (!scr)
        return NULL;
    set_term(scr);
    cbreak();
    noecho();
    nonl();
    intrflush(stdscr, FALSE);
    keypad(stdscr, TRUE);
    ui_term_keys();
    set_escdelay(25);
    u->utf8 = strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
    ui_colors_init(u);
    return scr;
}

static void finish(ui *u, SCREEN *scr)
{
    sync_top(u);
    save_state(u);
    unlayout_top(u);
    while (u->depth > 0) {
        const ui_screen *s = u->stack[--u->depth];
        if (s->leave)
            s->leave(u);
    }
    curs_set(1);
    endwin();
    delscreen(scr);
    if (u->msg[0]) {
        char safe[4 * sizeof u->msg + 1];
        fprintf(stderr, "trajlab: %s\n",
                tl_safe_text(u->msg, safe, sizeof safe, TL_SAFE_KEEP_NEWLINE));
    }
    ui_drop_result(u);
    ui_model_close(&u->m);
    if (u->rendered)
        tl_render_shutdown();
}

int tl_ui_main(void)
{
    ui *u = calloc(1, sizeof *u);
    if (!u) {
        fputs("trajlab: out of memory\n", stderr);
        return 1;
    }
    u->shown_cursor = -1;
    ui_lang_init();
    char why[TL_MSG_MAX];
    if (!ui_term_check(why, sizeof why)) {
        /* 2 as for any other way of calling trajlab that cannot work */
        fprintf(stderr, "trajlab: %s\n", why);
        free(u);
        return 2;
    }
    catch_signals();
    load_state(u);
    SCREEN *scr = start_curses(u);
    if (!scr) {
        const char *t = getenv("TERM");
        fprintf(stderr, "trajlab: cannot start the terminal interface (TERM=%s); "
                        "the batch commands work: trajlab --help\n", t ? t : "");
        ui_model_close(&u->m);
        free(u);
        return 2;
    }
    ui_push(u, &ui_screen_menu);
    loop(u);
    finish(u, scr);
    int status = got_signal ? 128 + got_signal : 0;
    free(u);
    return status;
}
