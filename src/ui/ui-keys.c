/* trajlab ui: the one key table (htop's Action.c), the key line at the
 * bottom and the key list of the help screen.
 *
 * A key maps to an action per screen: the first row of the table whose
 * screens include the current one and whose key matches wins. The order
 * of the rows is also the order of the key line and of the help screen.
 *
 * TO ADD A KEY: add a row here (and its action to ui_action in
 * ui-impl.h if new); the screen's key() handles the action.
 */
#include "ui/ui-impl.h"

#include <form.h>
#include <stdio.h>
#include <string.h>
#include <wctype.h>

#define CTRL(c) ((c) & 0x1f)
#define ESC 27

/* Screens where letters, Home/End and Left/Right edit text. */
#define TEXT (UI_S_FORM | UI_S_EXPORT | UI_S_TABLE | UI_S_CHECK)
/* Screens with one path field always in edit mode: every printable key is
 * text there (the export's directory has an edit mode of its own: its
 * screen types the characters while it is on). */
#define PATHS (UI_S_TABLE | UI_S_CHECK)
#define LISTS (UI_S_MENU | UI_S_PROBLEM | UI_S_RESULTS | UI_S_HELP | UI_S_PREVIEW)
#define NOT(m) (UI_S_ALL & ~(unsigned)(m))

int ui_can_run(const ui *u)
{
    return u->m.p && ui_model_block(&u->m) == NULL;
}

int ui_has_results(const ui *u)
{
    return u->has_res;
}

int ui_has_methods(const ui *u)
{
    size_t n = 0;
    if (u->m.p)
        tl_problem_methods(u->m.p, &n);
    return n > 1 ? 1 : -1;
}

int ui_takes_table(const ui *u)
{
    return u->m.p && u->m.p->table_cols ? 1 : -1;
}

static const ui_binding bindings[] = {
    {NOT(UI_S_SMALL | UI_S_RUN), 1, KEY_F(1), ACT_HELP, "F1", N_("Help"),
     N_("show the keys of this screen"), NULL},
    {NOT(UI_S_SMALL | UI_S_RUN | PATHS), 0, '?', ACT_HELP, "?", NULL, N_("help"), NULL},
    /* every F key has a Ctrl or letter twin: terminals (PuTTY's default
       mode, a laptop's Fn row, a screen reader) may send no F keys at all.
       Ctrl: the form's fields take letters ("1e-3"); ^Z, ^S, ^Q, ^C, ^\
       belong to the terminal, ^A and ^B to screen and tmux. */
    {NOT(UI_S_SMALL | UI_S_RUN), 0, CTRL('g'), ACT_HELP, "^G", NULL,
     N_("show the keys of this screen"), NULL},

    /* the main menu */
    {UI_S_MENU, 0, '\r', ACT_OPEN, "Enter", N_("Open"), N_("open the highlighted problem"), NULL},
    {UI_S_MENU, 0, '1', ACT_NONE, "1-5", N_("Chapter"),
     N_("jump to the first lab of chapter 1 .. 5"), NULL},
    {UI_S_MENU, 0, 'n', ACT_NEXT_LAB, "n", N_("Next lab"),
     N_("to the next lab work (after the last one: the first)"), NULL},
    {UI_S_MENU, 0, 'N', ACT_PREV_LAB, "N", NULL, N_("to the previous lab work"), NULL},
    /* the problem: its variants */
    {UI_S_PROBLEM, 0, '\r', ACT_OPEN, "Enter", N_("Choose"),
     N_("take the highlighted variant and edit its parameters"), NULL},
    {UI_S_PROBLEM, 0, '0', ACT_NONE, "0-9", N_("Variant No."),
     N_("type a variant number to jump to it"), NULL},
    /* the parameter form */
    {UI_S_FORM, 1, KEY_F(5), ACT_RUN, "F5", N_("Run"),
     N_("run the computation (not while a field is invalid)"), ui_can_run},
    {UI_S_FORM, 0, CTRL('r'), ACT_RUN, "^R", NULL, N_("run the computation"), ui_can_run},
    /* help only: the 80-column key line keeps its room for F4 and F7 */
    {UI_S_FORM, 0, '\t', ACT_NEXT, "Tab", NULL, N_("take the value, go to the next field"), NULL},
    {UI_S_FORM, 1, KEY_BTAB, ACT_PREV, "S-Tab", NULL, N_("go to the previous field"), NULL},
    {UI_S_FORM, 0, '\r', ACT_OPEN, "Enter", NULL,
     N_("take the value and go to the next field (an invalid value stays)"), NULL},
    {UI_S_FORM, 1, KEY_F(2), ACT_REVERT, "F2", N_("Undo"),
     N_("set this field back to the variant's or task's value"), NULL},
    {UI_S_FORM, 0, CTRL('o'), ACT_REVERT, "^O", NULL,
     N_("set this field back to the variant's or task's value"), NULL},
    {UI_S_FORM, 1, KEY_F(3), ACT_RESET, "F3", N_("Reset"),
     N_("reset all fields to the variant's or task's values"), NULL},
    {UI_S_FORM, 0, CTRL('d'), ACT_RESET, "^D", NULL,
     N_("reset all fields to the variant's or task's values"), NULL},
    /* before F6: on the 80-column key line of a problem with a table input
     * F4 takes the room of F6 (still in the help and on wider lines) */
    {UI_S_FORM, 1, KEY_F(4), ACT_TABLE, "F4", N_("Table"),
     N_("load the problem's table input from a CSV file (task 4.4: the roll program)"),
     ui_takes_table},
    {UI_S_FORM, 0, CTRL('t'), ACT_TABLE, "^T", NULL,
     N_("load the problem's table input from a CSV file (task 4.4: the roll program)"),
     ui_takes_table},
    {UI_S_FORM, 1, KEY_F(6), ACT_RESULTS, "F6", N_("Results"), N_("show the last results again"),
     ui_has_results},
    {UI_S_FORM, 0, CTRL('e'), ACT_RESULTS, "^E", NULL, N_("show the last results again"),
     ui_has_results},
    {UI_S_FORM, 1, KEY_F(7), ACT_METHOD, "F7", N_("Method"),
     N_("take the problem's next method (the line above the fields names it)"),
     ui_has_methods},
    {UI_S_FORM, 0, CTRL('n'), ACT_METHOD, "^N", NULL,
     N_("take the problem's next method (the line above the fields names it)"),
     ui_has_methods},
    {TEXT, 0, CTRL('u'), ACT_CLEAR, "^U", NULL, N_("clear the field"), NULL},
    /* the run */
    {UI_S_RUN, 0, ESC, ACT_CANCEL, "Esc", N_("Cancel"), N_("stop the computation"), NULL},
    /* the results */
    {UI_S_RESULTS, 0, '\t', ACT_NEXT, "Tab", N_("Pane"),
     N_("next pane: summary, table, figures"), NULL},
    {UI_S_RESULTS, 1, KEY_BTAB, ACT_PREV, "S-Tab", NULL, N_("previous pane"), NULL},
    {UI_S_RESULTS, 0, 's', ACT_TAB_SUMMARY, "s", NULL, N_("the summary"), NULL},
    {UI_S_RESULTS, 0, 't', ACT_TAB_TABLE, "t", NULL, N_("the table of the series"), NULL},
    {UI_S_RESULTS, 0, 'f', ACT_TAB_FIGURES, "f", NULL, N_("the list of figures"), NULL},
    {UI_S_RESULTS, 0, 'p', ACT_PREVIEW, "p", N_("Preview"), N_("preview the highlighted figure"),
     NULL},
    {UI_S_RESULTS, 0, '\r', ACT_OPEN, "Enter", NULL, N_("preview the highlighted figure"), NULL},
    {UI_S_RESULTS | UI_S_PREVIEW, 0, 'e', ACT_EXPORT, "e", N_("Export"),
     N_("write the CSV and the figures to a directory"), NULL},
    {UI_S_RESULTS, 0, 'R', ACT_RECORD, "R", N_("Record"),
     N_("save a record of the run for trajlab replay"), NULL},
    {UI_S_RESULTS, 0, 'c', ACT_CHECK, "c", N_("Check"),
     N_("check my answers: type your values, see which are right"), NULL},
    {UI_S_RESULTS, 0, 'r', ACT_REPORT, "r", NULL,
     N_("write the lab report (Markdown and PDF, captioned figures) to the export directory"),
     NULL},
    {UI_S_RESULTS, 0, '+', ACT_MORE, "+", NULL, N_("table: show every n-th row, n larger"), NULL},
    {UI_S_RESULTS, 0, '-', ACT_LESS, "-", NULL, N_("table: show every n-th row, n smaller"), NULL},
    {UI_S_RESULTS, 0, '>', ACT_SERIES, ">", NULL, N_("table: the next series"), NULL},
    /* the export */
    {UI_S_EXPORT, 0, '\r', ACT_OPEN, "Enter", N_("Write"),
     N_("write the files; while the directory is edited: take it"), ui_export_idle},
    {UI_S_EXPORT, 1, KEY_F(2), ACT_FORMAT, "F2", N_("Format"), N_("switch PNG / SVG / PDF"),
     NULL},
    {UI_S_EXPORT, 0, CTRL('f'), ACT_FORMAT, "^F", NULL, N_("switch PNG / SVG / PDF"), NULL},
    {UI_S_EXPORT, 0, '\t', ACT_NEXT, "Tab", N_("Figures"),
     N_("between the directory and the list of figures to write"), NULL},
    {UI_S_EXPORT, 1, KEY_BTAB, ACT_NEXT, "S-Tab", NULL,
     N_("between the directory and the list of figures to write"), NULL},
    {UI_S_EXPORT, 0, ' ', ACT_TOGGLE, "Space", NULL,
     N_("in the list of figures: write the highlighted figure or not"), NULL},
    {UI_S_EXPORT, 1, KEY_UP, ACT_UP, "Up", NULL, N_("in the list of figures: move up"), NULL},
    {UI_S_EXPORT, 1, KEY_DOWN, ACT_DOWN, "Down", NULL,
     N_("in the list of figures: move down (from the directory: into the list)"), NULL},

    /* check my answers */
    {UI_S_CHECK, 0, '\r', ACT_OPEN, "Enter", N_("Check"), N_("check the answers typed"), NULL},
    {UI_S_CHECK, 0, '\t', ACT_NEXT, "Tab", N_("Next"), N_("the next quantity"), NULL},
    {UI_S_CHECK, 1, KEY_BTAB, ACT_PREV, "S-Tab", NULL, N_("the previous quantity"), NULL},

    /* the table input */
    {UI_S_TABLE, 0, '\r', ACT_OPEN, "Enter", N_("Load"),
     N_("load the file (an empty path: no table, the parameters alone)"), NULL},

    /* moving */
    {NOT(UI_S_SMALL | UI_S_RUN | PATHS), 1, KEY_UP, ACT_UP, "Up", NULL, N_("move up"), NULL},
    {NOT(UI_S_SMALL | UI_S_RUN | PATHS), 1, KEY_DOWN, ACT_DOWN, "Down", NULL, N_("move down"),
     NULL},
    {LISTS | UI_S_FORM, 1, KEY_PPAGE, ACT_PGUP, "PgUp", NULL, N_("page up"), NULL},
    {LISTS | UI_S_FORM, 1, KEY_NPAGE, ACT_PGDN, "PgDn", NULL, N_("page down"), NULL},
    {LISTS, 1, KEY_HOME, ACT_HOME, "Home", NULL, N_("to the top"), NULL},
    {LISTS, 1, KEY_END, ACT_END, "End", NULL, N_("to the bottom"), NULL},
    {UI_S_RESULTS | UI_S_PREVIEW, 1, KEY_LEFT, ACT_LEFT, "Left", NULL,
     N_("table: columns to the left; preview: the previous figure"), NULL},
    {UI_S_RESULTS | UI_S_PREVIEW, 1, KEY_RIGHT, ACT_RIGHT, "Right", NULL,
     N_("table: columns to the right; preview: the next figure"), NULL},

    /* leaving */
    {UI_S_HELP, 0, 'q', ACT_BACK, "q", NULL, N_("close the help"), NULL},
    {NOT(UI_S_MENU | UI_S_RUN | UI_S_SMALL), 0, ESC, ACT_BACK, "Esc", N_("Back"),
     N_("back to the previous screen"), NULL},
    {NOT(UI_S_RUN), 1, KEY_F(10), ACT_QUIT, "F10", N_("Quit"),
     N_("quit trajlab (asks only if edited values were not exported)"), NULL},
    {NOT(UI_S_RUN), 0, CTRL('x'), ACT_QUIT, "^X", NULL,
     N_("quit trajlab (asks only if edited values were not exported)"), NULL},
    {NOT(UI_S_RUN | PATHS | UI_S_HELP), 0, 'q', ACT_QUIT, "q", NULL, N_("quit"), NULL},
    {UI_S_ALL, 0, CTRL('l'), ACT_REDRAW, "^L", NULL, N_("redraw the screen"), NULL},
};

#define NBIND (sizeof bindings / sizeof bindings[0])

static int key_is(const ui_binding *b, const ui_key *k)
{
    if (b->is_key != k->is_key)
        return k->is_key && k->code == KEY_ENTER && !b->is_key && b->code == '\r';
    if (b->code == k->code)
        return 1;
    /* Enter arrives as CR (nonl), LF or KEY_ENTER; digits as a range */
    if (!b->is_key && b->code == '\r' && k->code == '\n')
        return 1;
    if (!b->is_key && b->action == ACT_NONE && b->code == '1')
        return k->code >= '1' && k->code <= '5';
    if (!b->is_key && b->action == ACT_NONE && b->code == '0')
        return k->code >= '0' && k->code <= '9';
    return 0;
}

const ui_binding *ui_key_find(unsigned screen, const ui_key *k)
{
    for (size_t i = 0; i < NBIND; i++)
        if ((bindings[i].screens & screen) && key_is(&bindings[i], k))
            return &bindings[i];
    return NULL;
}

/* Was this action's label already drawn earlier on the line? */
static int seen_before(size_t i, unsigned screen)
{
    for (size_t j = 0; j < i; j++)
        if ((bindings[j].screens & screen) && bindings[j].label &&
            bindings[j].action == bindings[i].action && bindings[i].action != ACT_NONE)
            return 1;
    return 0;
}

static int essential(ui_action a)
{
    return a == ACT_HELP || a == ACT_BACK || a == ACT_QUIT || a == ACT_CANCEL;
}

static int shown_on_line(const ui *u, size_t i, unsigned screen)
{
    const ui_binding *b = &bindings[i];
    return (b->screens & screen) && b->label && !seen_before(i, screen) &&
           (!b->enabled || b->enabled(u) >= 0);
}

/* How the key line writes its items, the roomiest style that fits the
 * width: every labelled key of the screen should be on it at 80 columns
 * (in Russian too), so the line gets tighter before anything is left out:
 *   0  "F5/^R Run "   the key's twin too (wide terminals)
 *   1  "F5 Run "      the label on its coloured background
 *   2  "F5 Run"       no trailing pad
 *   3  "F5Run"        htop's style
 *   4  "F6Resul…"     labels cut to `clip` cells, the longest first
 * Only when even 4 with 3-cell labels does not fit, keys other than Help,
 * Back and Quit are left out from the end (the help lists them all). */
typedef struct line_style {
    int twin, inner, pad, clip; /* clip 0: whole labels */
} line_style;

/* The first help-only binding of the same action on the screen: the key
 * that does the same (F5's ^R), or NULL. */
static const ui_binding *twin_of(size_t i, unsigned screen)
{
    for (size_t j = i + 1; j < NBIND; j++)
        if ((bindings[j].screens & screen) && !bindings[j].label &&
            bindings[j].action == bindings[i].action)
            return &bindings[j];
    return NULL;
}

static void item_name(const ui_binding *b, size_t i, unsigned screen, const line_style *st,
                      char *buf, size_t len)
{
    const ui_binding *t = st->twin ? twin_of(i, screen) : NULL;
    snprintf(buf, len, "%s%s%s", b->name, t ? "/" : "", t ? t->name : "");
}

/* The label as drawn: with its pads, cut to st->clip cells ("Resul…"). */
static void item_label(const ui *u, const ui_binding *b, const line_style *st, char *buf,
                       size_t len)
{
    char cut[128];
    const char *l = _(b->label);
    if (st->clip > 0 && ui_text_width(l, u->utf8) > st->clip) {
        ui_text_fit(l, u->utf8, st->clip, 0, cut, sizeof cut); /* ends in an ellipsis */
        l = cut;
    }
    snprintf(buf, len, "%s%s%s", st->inner ? " " : "", l, st->pad ? " " : "");
}

static int item_width(const ui *u, size_t i, unsigned screen, const line_style *st)
{
    char name[64], lab[160];
    item_name(&bindings[i], i, screen, st, name, sizeof name);
    item_label(u, &bindings[i], st, lab, sizeof lab);
    return ui_text_width(name, u->utf8) + ui_text_width(lab, u->utf8) + 1;
}

static int line_width(const ui *u, unsigned screen, const line_style *st)
{
    int w = 0;
    for (size_t i = 0; i < NBIND; i++)
        if (shown_on_line(u, i, screen))
            w += item_width(u, i, screen, st);
    return w;
}

/* The roomiest style in which the whole line fits (the last gap may
 * stick out); the tightest one when none does. */
static line_style pick_style(const ui *u, unsigned screen)
{
    static const line_style fixed[] = {{1, 1, 1, 0}, {0, 1, 1, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}};
    for (size_t k = 0; k < sizeof fixed / sizeof fixed[0]; k++)
        if (line_width(u, screen, &fixed[k]) <= COLS + 1)
            return fixed[k];
    int longest = 0;
    for (size_t i = 0; i < NBIND; i++)
        if (shown_on_line(u, i, screen)) {
            int w = ui_text_width(_(bindings[i].label), u->utf8);
            longest = w > longest ? w : longest;
        }
    line_style st = {0, 0, 0, longest};
    while (st.clip > 3 && line_width(u, screen, &st) > COLS + 1)
        st.clip--;
    return st;
}

/* The key line: the screen's keys in table order, in the roomiest style
 * that fits; Help, Back and Quit are always there. */
void ui_draw_keyline(ui *u, unsigned screen)
{
    int y = LINES - 1, x = 0, reserved = 0;
    line_style st = pick_style(u, screen);
    for (size_t i = 0; i < NBIND; i++)
        if (shown_on_line(u, i, screen) && essential(bindings[i].action))
            reserved += item_width(u, i, screen, &st);
    for (size_t i = 0; i < NBIND; i++) {
        const ui_binding *b = &bindings[i];
        if (!shown_on_line(u, i, screen))
            continue;
        int need = item_width(u, i, screen, &st), ess = essential(b->action);
        if (ess)
            reserved -= need;
        if (x + need + reserved > COLS + 1)
            continue;
        int on = !b->enabled || b->enabled(u) > 0;
        char name[64], lab[160];
        item_name(b, i, screen, &st, name, sizeof name);
        item_label(u, b, &st, lab, sizeof lab);
        x += ui_put(u, stdscr, y, x, COLS - x, name, on ? UI_R_KEY : UI_R_DIM);
        x += ui_put(u, stdscr, y, x, COLS - x, lab, on ? UI_R_LABEL : UI_R_DIM) + 1;
    }
}

void ui_key_help(unsigned screen, void (*fn)(void *ctx, const char *keys, const char *help),
                 void *ctx)
{
    unsigned char done[NBIND] = {0};
    for (size_t i = 0; i < NBIND; i++) {
        if (!(bindings[i].screens & screen) || done[i])
            continue;
        char keys[64] = "";
        for (size_t j = i; j < NBIND; j++) {
            const ui_binding *b = &bindings[j];
            if (!(b->screens & screen) || done[j] ||
                (j != i && (b->action != bindings[i].action || b->action == ACT_NONE)))
                continue;
            size_t n = strlen(keys);
            snprintf(keys + n, sizeof keys - n, "%s%s", n ? ", " : "", b->name);
            done[j] = 1;
        }
        fn(ctx, keys, _(bindings[i].help));
    }
}

/* Line editing inside a form field, shared by the parameter form, the
 * export directory and the table path: the first character typed into a
 * fresh field replaces its text (as in a spreadsheet), later ones insert. */
int ui_field_edit_key(FORM *form, int *fresh, const ui_key *k)
{
    int req = 0;
    if (k->is_key) {
        switch (k->code) {
        case KEY_LEFT: req = REQ_PREV_CHAR; break;
        case KEY_RIGHT: req = REQ_NEXT_CHAR; break;
        case KEY_HOME: req = REQ_BEG_FIELD; break;
        case KEY_END: req = REQ_END_FIELD; break;
        case KEY_BACKSPACE: req = REQ_DEL_PREV; break;
        case KEY_DC: req = REQ_DEL_CHAR; break;
        default: return 0;
        }
    } else if (k->code == 127 || k->code == 8) {
        req = REQ_DEL_PREV;
    } else if (iswprint(k->code)) {
        if (*fresh)
            form_driver(form, REQ_CLR_FIELD);
        *fresh = 0;
        form_driver_w(form, OK, (wchar_t)k->code);
        return UI_HANDLED;
    } else {
        return 0;
    }
    *fresh = 0;
    form_driver(form, req);
    return UI_HANDLED;
}
