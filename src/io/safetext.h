/* trajlab: text from users made safe to show.
 *
 * A message that quotes a user's value (a --set value, a file name, a
 * table cell, a session value) must not send that value's control bytes
 * to the terminal: an ESC would start an escape sequence that recolours,
 * moves or retitles the user's terminal. Every message printer (the CLI's
 * stderr, the interface's status line) passes its text through
 * tl_safe_text(). */
#ifndef TL_SAFETEXT_H
#define TL_SAFETEXT_H

#include <stddef.h>
#include <stdint.h>

/* The length (1-4) of the well-formed UTF-8 sequence at s, its code point
 * in *cp; 0 for a byte that does not start one (a stray continuation
 * byte, an overlong form, a surrogate, beyond U+10FFFF, cut short). */
size_t tl_utf8_next(const char *s, uint32_t *cp);

enum { TL_SAFE_KEEP_NEWLINE = 1 };

/* s into buf[len] with every C0 control byte, DEL and byte that is not
 * well-formed UTF-8 written as \xNN (ESC as \x1b) and every C1 control
 * (U+0080-U+009F) as \u00NN; a line break stays with
 * TL_SAFE_KEEP_NEWLINE. A text too long for buf is cut at a character's
 * boundary. Returns buf. */
char *tl_safe_text(const char *s, char *buf, size_t len, int flags);

#endif
