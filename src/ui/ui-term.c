/* trajlab ui: what the terminal can do, before and after curses starts.
 *
 * Kept apart from the screens because <term.h> defines a macro for every
 * terminfo capability (lines, columns, tab, ...).
 */
#include <config.h>

#include "ui/ui-impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <term.h>
#include <unistd.h>

int ui_term_check(char *why, size_t len)
{
    int err = 0;
    const char *t = getenv("TERM");
    /* an unknown TERM: newterm says so, with the batch commands */
    if (setupterm(NULL, STDOUT_FILENO, &err) != OK)
        return 1;
    /* TERM=dumb, an Emacs shell buffer, a printing terminal: no cursor
     * addressing, and every screen would come out as one garbled stream */
    const char *cup = tigetstr("cup");
    int ok = cup && cup != (char *)-1 && tigetflag("hc") <= 0 && tigetflag("gn") <= 0;
    del_curterm(cur_term);
    if (!ok)
        snprintf(why, len,
                 _("the terminal (TERM=%s) cannot move the cursor, which the interface "
                   "needs. The batch commands work on any terminal: trajlab list, "
                   "trajlab run ID, trajlab help."),
                 t ? t : "");
    return ok;
}

/* PuTTY (TERM=xterm, its default "ESC[n~" keyboard) sends F1-F4 as
 * ESC [11~ .. ESC [14~ and Home/End as ESC [1~ / ESC [4~; in its "Linux"
 * mode (and on the Linux console) F1-F5 are ESC [[A .. ESC [[E; rxvt's
 * Home/End are ESC [7~ / ESC [8~. The xterm entry has none of them, so
 * they are taught to curses unless the terminal's own entry already
 * means something by them. */
void ui_term_keys(void)
{
    static const struct {
        const char *seq;
        int code;
    } keys[] = {
        {"\033[11~", KEY_F(1)}, {"\033[12~", KEY_F(2)}, {"\033[13~", KEY_F(3)},
        {"\033[14~", KEY_F(4)}, {"\033[1~", KEY_HOME},  {"\033[4~", KEY_END},
        {"\033[[A", KEY_F(1)},  {"\033[[B", KEY_F(2)},  {"\033[[C", KEY_F(3)},
        {"\033[[D", KEY_F(4)},  {"\033[[E", KEY_F(5)},  {"\033[7~", KEY_HOME},
        {"\033[8~", KEY_END},
    };
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (key_defined(keys[i].seq) == 0)
            define_key(keys[i].seq, keys[i].code);
}
