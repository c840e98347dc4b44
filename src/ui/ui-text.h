/* trajlab ui: text for the terminal, without curses.
 *
 * Every string of the program is UTF-8 (the schema's symbols "Ω", "η0",
 * the book's Russian titles). What reaches the terminal is its "display
 * form": the same UTF-8 under a UTF-8 locale, or plain ASCII otherwise
 * (Greek letters by name, "Δ" before a letter as "d", combining marks by
 * name after their letter ("ϑ̇" as "thetadot", "r̄" as "rbar"), "≤" as
 * "<=", Cyrillic transliterated, anything else as '?'), so a non-UTF-8
 * terminal never shows garbage.
 *
 * Widths are in terminal cells. Under a UTF-8 locale they come from
 * wcwidth(3) (so the caller must have called setlocale); in ASCII they are
 * byte counts of the display form.
 */
#ifndef TL_UI_TEXT_H
#define TL_UI_TEXT_H

#include <stddef.h>
#include <stdint.h>

/* Decodes one UTF-8 character at s (s[0] != '\0') into *cp and returns the
 * number of bytes used (1..4). A malformed sequence gives U+FFFD and 1. */
size_t ui_utf8_next(const char *s, uint32_t *cp);

/* Encodes cp into out (at least 5 bytes, NUL-terminated); returns bytes. */
size_t ui_utf8_put(uint32_t cp, char *out);

/* The ASCII stand-in of a non-ASCII code point ("Omega", "<=", "zh"),
 * or "?" when there is none. */
const char *ui_ascii_of(uint32_t cp);

/* The widest a parameter's symbol may be, in cells of either display
 * form: the form's symbol column is as wide as the problem's widest
 * symbol, up to this ("lambda4(t0)" in ASCII). */
#define UI_SYM_W_MAX 11

/* Cells taken by code point cp in the display form. */
int ui_cp_width(uint32_t cp, int utf8);

/* Cells taken by the display form of s. */
int ui_text_width(const char *s, int utf8);

/* Writes the display form of src into dst (len bytes, always
 * NUL-terminated; cut at a character boundary if too long). Returns the
 * length written. */
size_t ui_text_conv(const char *src, int utf8, char *dst, size_t len);

/* Writes the display form of src cut to at most `width` cells (the last
 * cell an ellipsis, "~" in ASCII, if anything was cut); with pad, spaces
 * fill it to exactly `width` cells. Returns the cells used. */
int ui_text_fit(const char *src, int utf8, int width, int pad, char *dst,
                size_t len);

/* Word wrapping of UTF-8 text s for `width` cells: returns the number of
 * bytes of s that make its first line (breaking after a space where it
 * can, inside a word only when a word is longer than the line) and sets
 * *next to the offset where the next line starts (spaces skipped). At the
 * end of s, returns 0 and *next = 0. */
size_t ui_text_wrap(const char *s, int width, int utf8, size_t *next);

/* Copies at most n bytes of s (cut back to a character boundary) into
 * dst (len bytes, NUL-terminated). */
void ui_text_copy(char *dst, size_t len, const char *s, size_t n);

#endif
