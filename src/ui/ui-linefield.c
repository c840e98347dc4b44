/* trajlab ui: a one-line editable text field (a path), the piece the export
 * and the table-input screens share: posted in a window of its own, its
 * text read back trimmed, and taken down again on every relayout. Once the
 * user has typed into it, a reopen (a resize) keeps typing going on: the
 * cursor at the end, the next character appended, not replacing the text. */
#include "ui/ui-impl.h"

#include <form.h>
#include <stdio.h>
#include <string.h>

int ui_line_field_open(ui *u, ui_line_field *lf, int y, int x, int w, const char *text,
                       int max)
{
    int typed = lf->typed;
    memset(lf, 0, sizeof *lf);
    lf->typed = typed;
    FIELD *f = new_field(1, w, 0, 0, 0, 0);
    lf->fields[0] = f;
    lf->win = newwin(1, w, y, x);
    if (!f || !lf->win) {
        ui_line_field_close(lf);
        return -1;
    }
    field_opts_off(f, O_AUTOSKIP | O_BLANK | O_STATIC);
    set_max_field(f, max);
    set_field_buffer(f, 0, text);
    set_field_back(f, ui_attr(u, UI_R_FIELD_CUR));
    if (!(lf->form = new_form(lf->fields))) {
        ui_line_field_close(lf);
        return -1;
    }
    set_form_win(lf->form, lf->win);
    set_form_sub(lf->form, lf->win);
    post_form(lf->form);
    form_driver(lf->form, REQ_END_FIELD);
    lf->fresh = !typed;
    return 0;
}

void ui_line_field_close(ui_line_field *lf)
{
    /* the state of the typing, for the reopen */
    int typed = lf->form ? !lf->fresh : lf->typed;
    if (lf->form) {
        unpost_form(lf->form);
        free_form(lf->form);
    }
    if (lf->fields[0])
        free_field(lf->fields[0]);
    if (lf->win)
        delwin(lf->win);
    memset(lf, 0, sizeof *lf);
    lf->typed = typed;
}

int ui_line_field_text(ui_line_field *lf, char *buf, size_t len)
{
    if (!lf->form)
        return 0;
    form_driver(lf->form, REQ_VALIDATION); /* the edit in progress goes into the buffer */
    const char *b = field_buffer(lf->fields[0], 0);
    while (b && *b == ' ')
        b++;
    snprintf(buf, len, "%s", b ? b : "");
    size_t n = strlen(buf);
    while (n > 0 && buf[n - 1] == ' ')
        buf[--n] = '\0';
    return 1;
}

void ui_line_field_show(ui *u, ui_line_field *lf)
{
    if (!lf->form)
        return;
    pos_form_cursor(lf->form);
    touchwin(lf->win); /* stdscr was drawn over it */
    wnoutrefresh(lf->win);
    u->cursor = 1;
}

int ui_line_field_key(ui_line_field *lf, ui_action a, const ui_key *k)
{
    if (!lf->form)
        return 0;
    if (a == ACT_CLEAR) {
        form_driver(lf->form, REQ_CLR_FIELD);
        lf->fresh = 0;
        return UI_HANDLED;
    }
    return a == ACT_NONE ? ui_field_edit_key(lf->form, &lf->fresh, k) : 0;
}
