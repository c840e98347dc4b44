/* trajlab ui: what the screens share.
 *
 * A screen is a const ui_screen of callbacks (tmux's window modes, htop's
 * panels). Screens form a stack: the main menu at the bottom, then the
 * problem, the form, the results, a preview, help on top. Only the top
 * screen owns curses objects (windows, menus, forms): they are built by
 * layout() for the current terminal size and freed by unlayout() when the
 * screen is covered, popped or the terminal is resized. Everything a
 * screen must keep across that lives in its private state (u->priv[idx],
 * made by enter(), freed by leave()) or in the ui itself.
 *
 * Keys go through one table (ui-keys.c): key -> action, per screen. A key
 * handler returns UI_HANDLED if it used the action; the main loop then
 * handles the global ones (help, quit, redraw).
 *
 * TO ADD A SCREEN: give it the next UI_I_* index, a UI_S_* bit, its
 * bindings in ui-keys.c, and a const ui_screen in its own ui-<name>.c.
 */
#ifndef TL_UI_IMPL_H
#define TL_UI_IMPL_H

#include <curses.h>
#include <stddef.h>
#include <wchar.h>

#include "app/app.h"
#include "app/app-record.h"
#include "engine/problem.h"
#include "ui/ui-book.h"
#include "ui/ui-model.h"
#include "ui/ui-state.h"
#include "ui/ui-text.h"

/* Translation hooks (ui-lang.c): _() for text shown now, N_() marks
 * static tables for xgettext. */
void ui_lang_init(void);
int ui_lang_ru(void); /* the Russian catalogue is in use */
const char *ui_tr(const char *s);
#define _(s) ui_tr(s)
/* A message with a count: the catalogue's plural form for n (Russian has
 * three: 1 значение, 2 значения, 5 значений); one and many are the English. */
const char *ui_ntr(const char *one, const char *many, unsigned long n);
#define P_(one, many, n) ui_ntr(one, many, (unsigned long)(n))
#define N_(s) (s)

enum ui_index {
    UI_I_MENU, UI_I_PROBLEM, UI_I_FORM, UI_I_RUN, UI_I_RESULTS,
    UI_I_PREVIEW, UI_I_EXPORT, UI_I_TABLE, UI_I_HELP, UI_I_SMALL,
    UI_I_CHECK, UI_NSCREENS
};

enum {
    UI_S_MENU = 1u << UI_I_MENU,
    UI_S_PROBLEM = 1u << UI_I_PROBLEM,
    UI_S_FORM = 1u << UI_I_FORM,
    UI_S_RUN = 1u << UI_I_RUN,
    UI_S_RESULTS = 1u << UI_I_RESULTS,
    UI_S_PREVIEW = 1u << UI_I_PREVIEW,
    UI_S_EXPORT = 1u << UI_I_EXPORT,
    UI_S_TABLE = 1u << UI_I_TABLE,
    UI_S_HELP = 1u << UI_I_HELP,
    UI_S_SMALL = 1u << UI_I_SMALL,
    UI_S_CHECK = 1u << UI_I_CHECK,
    UI_S_ALL = (1u << UI_NSCREENS) - 1
};

/* Key handler flags (htop's HANDLED / REDRAW). */
enum { UI_HANDLED = 1 };

typedef enum ui_action {
    ACT_NONE = 0,
    ACT_HELP, ACT_QUIT, ACT_BACK, ACT_REDRAW,
    ACT_OPEN, ACT_UP, ACT_DOWN, ACT_PGUP, ACT_PGDN, ACT_HOME, ACT_END, ACT_LEFT, ACT_RIGHT,
    ACT_NEXT, ACT_PREV,
    ACT_RUN, ACT_RESET, ACT_REVERT, ACT_CLEAR, ACT_RESULTS,
    ACT_CANCEL,
    ACT_EXPORT, ACT_PREVIEW, ACT_FORMAT, ACT_TAB_SUMMARY, ACT_TAB_TABLE, ACT_TAB_FIGURES,
    ACT_MORE, ACT_LESS, ACT_SERIES, ACT_METHOD, ACT_TABLE,
    ACT_RECORD,
    ACT_TOGGLE, /* export: check or uncheck the highlighted figure */
    ACT_CHECK,
    ACT_REPORT,
    ACT_NEXT_LAB, ACT_PREV_LAB, /* the main menu: the next / previous lab work */
    UI_NACTIONS
} ui_action;

typedef struct ui_key {
    int is_key;   /* 1: a KEY_* code; 0: a character */
    wint_t code;
} ui_key;

struct ui;

/* Line editing of a form field (ui-keys.c); fresh: the next character
 * replaces the field's text. Returns UI_HANDLED or 0. */
struct formnode;
int ui_field_edit_key(struct formnode *form, int *fresh, const ui_key *k);

typedef struct ui_binding {
    unsigned screens; /* UI_S_* bits */
    int is_key;
    wint_t code;
    ui_action action;
    const char *name;  /* as the key line writes it: "F5" */
    const char *label; /* key-line label, NULL: help only */
    const char *help;  /* what it does, for the help screen */
    /* NULL: always; > 0: on; 0: dimmed on the key line (not now); < 0: not
     * on the key line at all (never on this screen for this problem, so it
     * leaves the room to the others). The help lists the key either way. */
    int (*enabled)(const struct ui *u);
} ui_binding;

typedef struct ui_screen {
    enum ui_index index;
    const char *name; /* "Main menu" */
    const char *help; /* what the screen is for (help screen) */
    void (*enter)(struct ui *u);
    void (*leave)(struct ui *u);
    void (*layout)(struct ui *u);
    void (*unlayout)(struct ui *u);
    void (*draw)(struct ui *u);    /* into stdscr, below the header */
    void (*show)(struct ui *u); /* its own windows, after stdscr; may be NULL */
    int (*key)(struct ui *u, ui_action a, const ui_key *k);
    void (*sync)(struct ui *u); /* pending edits into the model; may be NULL */
} ui_screen;

#define UI_DEPTH 12
#define UI_MIN_COLS 80
#define UI_MIN_LINES 24

typedef enum ui_role {
    UI_R_NORMAL, UI_R_HEADER, UI_R_KEY, UI_R_LABEL, UI_R_ERROR, UI_R_EDITED,
    UI_R_DIM, UI_R_TITLE, UI_R_SELECT, UI_R_FIELD, UI_R_FIELD_CUR, UI_R_OK,
    UI_R_BAR, UI_NROLES
} ui_role;

typedef struct ui {
    ui_model m;  /* the open problem (m.p NULL: none) */
    ui_state st; /* the session state (loaded at start, saved at exit) */
    int resume;  /* the main menu offers to continue st */
    char state_path[UI_STATE_PATH_MAX];

    tl_result res; /* the last run, for the results screen */
    int has_res;
    const tl_problem *res_p;
    size_t res_variant;
    const tl_preset *res_task; /* the task preset of the run, or NULL */
    tl_method res_method;
    int res_edited; /* the run's values differ from its variant's */
    double res_val[TL_MAX_PARAMS];
    unsigned res_table_serial; /* the table input of the run (0: none) */
    char res_table[128];       /* "table: roll.csv, 3 rows", or "" */
    tl_table res_tab;          /* a copy of that table (data NULL: none), for the export */
    tl_record_exports res_exports; /* what this session exported of it, for its record */
    size_t preview_fig; /* the figure the preview opens with */
    char res_said[TL_MSG_MAX]; /* what the run said at its end ("Done in 0.05 s"), kept */

    const ui_screen *stack[UI_DEPTH];
    int depth;
    void *priv[UI_NSCREENS];
    int laid_out; /* the top screen has its curses objects */

    int utf8, color;
    int small; /* the terminal is below 80 x 24 */
    int cursor;
    int shown_cursor; /* what curs_set was last told (-1: unknown) */
    int dead_reads;   /* reads that failed at once in a row */
    int state_unwritable; /* said at the start: not again at the exit */
    char msg[TL_MSG_MAX];
    int msg_error;
    int rendered; /* cairo has been used: clean up at exit */
    int quit;
    int exit_status;
} ui;

/* ui-main.c: the stack, the loop, input. */
void ui_push(ui *u, const ui_screen *s);
void ui_pop(ui *u);
const ui_screen *ui_top(const ui *u);
const ui_screen *ui_below(const ui *u); /* the screen under the top, or NULL */
void ui_frame(ui *u);                   /* draw everything now */
void ui_relayout(ui *u);
/* Waits up to ms (-1 for ever) for a key: 1 and *k, or 0 on timeout. */
int ui_read_key(ui *u, ui_key *k, int ms);
int ui_signalled(void); /* SIGHUP/SIGTERM/SIGINT arrived */
double ui_now_ms(void);  /* a monotonic clock */
void ui_request_quit(ui *u); /* asks if there are unexported edits */
void ui_msg(ui *u, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void ui_error(ui *u, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Opens problem p in the model (asks before dropping edits of another). */
int ui_open_problem(ui *u, const tl_problem *p);
/* Takes task t of the open problem into the form (asks before dropping
 * edits of other values): 1, or 0 when the user said no or it failed. */
int ui_take_task(ui *u, const tl_preset *t);
void ui_set_result(ui *u, tl_result *res); /* takes ownership */
void ui_drop_result(ui *u);
/* Are the results from the values now in the form? */
int ui_result_current(const ui *u);
/* Where the shown result came from (file names of its export). */
tl_app_origin ui_result_origin(const ui *u);
/* Writes the lab report of the shown result into the export directory
 * (tl_app_report) and says which files it wrote (ui-export.c). */
void ui_report(ui *u);

/* ui-term.c: the terminal. 1 if the interface can run on it (or curses
 * will say why not), 0 with the reason in why (TERM=dumb: no cursor
 * addressing). */
int ui_term_check(char *why, size_t len);
/* Teaches curses the F1-F4, Home and End of PuTTY and the Linux console
 * where the terminfo entry lacks them (after keypad()). */
void ui_term_keys(void);

/* ui-keys.c: the one key table. */
const ui_binding *ui_key_find(unsigned screen, const ui_key *k);
void ui_draw_keyline(ui *u, unsigned screen);
/* Help lines for a screen: calls fn(ctx, keys, help) once per action. */
void ui_key_help(unsigned screen, void (*fn)(void *ctx, const char *keys, const char *help),
                 void *ctx);
int ui_can_run(const ui *u);
int ui_has_results(const ui *u);
int ui_takes_table(const ui *u); /* 1, or -1: the open problem takes none */
int ui_has_methods(const ui *u); /* 1, or -1: the open problem has one method */
/* The export screen: 1 when its directory is not being edited, 0 while it
 * is (Enter then takes the text instead of writing). */
int ui_export_idle(const ui *u);

/* ui-draw.c: attributes and text. */
void ui_colors_init(ui *u);
attr_t ui_attr(const ui *u, ui_role r);
short ui_pair(const ui *u, ui_role r);
void ui_set_attr(const ui *u, WINDOW *w, ui_role r);
/* Draws UTF-8 text s at (y, x) in at most width cells (clipped, display
 * form); returns the cells drawn. */
int ui_put(const ui *u, WINDOW *w, int y, int x, int width, const char *s, ui_role r);
void ui_putf(const ui *u, WINDOW *w, int y, int x, int width, ui_role r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 7, 8)))
#endif
    ;
/* Word-wrapped text in rows y..y+rows-1; returns the rows used. */
int ui_put_wrapped(const ui *u, int y, int x, int width, int rows, const char *s, ui_role r);
void ui_hline(const ui *u, int y);
void ui_draw_header(ui *u, const char *where);
void ui_draw_status(ui *u);
/* Asks a yes/no question in a box over the current screen: 1 for yes.
 * A signal (SIGHUP, SIGTERM) answers no: nothing is dropped, and the main
 * loop then saves the session and ends. */
int ui_confirm(ui *u, const char *question);
/* Lets the user pick one of n lines (a choice's options) in a box over the
 * current screen, the cursor first on cur: Up/Down move, Enter or Space
 * takes, Esc (or a signal) leaves it as it was. Returns the index taken, or
 * -1. */
#define UI_PICK_MAX 16
int ui_pick(ui *u, const char *title, const char *const *lines, size_t n, size_t cur);
/* The titles in the interface language (the book's Russian ones in ru). */
const char *ui_chapter_title(const ui_chapter *ch);
const char *ui_section_title(const ui_section *s);
/* The problem's title in the interface language. */
const char *ui_problem_title(const tl_problem *p);
/* "Lab" / "Task" */
const char *ui_problem_kind(const tl_problem *p);

/* ui-run.c: runs the open problem with a progress screen. */
void ui_run(ui *u);

/* ui-table.c: the table input of the open problem. */
/* "table: roll.csv, 3 rows" for the table in use, or "" for none. */
void ui_table_text(const ui_model *m, char *buf, size_t len);

/* ui-linefield.c: a one-line text field (a path) in a window of its own. */
typedef struct ui_line_field {
    struct formnode *form;
    struct fieldnode *fields[2];
    WINDOW *win;
    int fresh; /* the next character replaces the text (ui_field_edit_key) */
    int typed; /* not fresh when last closed: a relayout (close, open)
                  keeps the typing going on; 0 in a new screen's state */
} ui_line_field;
/* Posts the field at (y, x), w columns wide, holding text (at most max
 * bytes), the cursor at its end, fresh: 0, or -1 with nothing left
 * allocated. */
int ui_line_field_open(ui *u, ui_line_field *lf, int y, int x, int w, const char *text,
                       int max);
void ui_line_field_close(ui_line_field *lf);
/* The field's text, trimmed, into buf: 1, or 0 when the field is not open. */
int ui_line_field_text(ui_line_field *lf, char *buf, size_t len);
/* Puts the field over the screen just drawn, with the cursor in it. */
void ui_line_field_show(ui *u, ui_line_field *lf);
/* The editing keys (characters, arrows, Backspace, ^U): UI_HANDLED or 0. */
int ui_line_field_key(ui_line_field *lf, ui_action a, const ui_key *k);

/* ui-export.c */
/* Writes the CSV and figures of the last result into dir (format "png",
 * ...); lists the paths in out. */
tl_status ui_export(ui *u, const char *dir, const char *format, tl_export_list *out,
                    tl_error *err);
/* The export directory typed (the session's, "" for ".") as the files go
 * into it: "~" expanded as a shell does, trailing slashes dropped. */
tl_status ui_export_dir(const char *typed, char *dir, size_t len, tl_error *err);
/* The files an export of the last result into dir would replace that were
 * made from other values (tl_app_export_conflicts). */
tl_status ui_export_conflicts(ui *u, const char *dir, tl_export_list *out, tl_error *err);

extern const ui_screen ui_screen_menu, ui_screen_problem, ui_screen_form, ui_screen_run,
    ui_screen_results, ui_screen_preview, ui_screen_export, ui_screen_table, ui_screen_help,
    ui_screen_small, ui_screen_check;

#endif
