#include "io/safetext.h"

#include <stdio.h>
#include <string.h>

size_t tl_utf8_next(const char *str, uint32_t *cp)
{
    const unsigned char *s = (const unsigned char *)str;
    uint32_t c = s[0];
    size_t n;
    uint32_t min;
    if (c < 0x80) {
        *cp = c;
        return 1;
    }
    if (c >= 0xC2 && c <= 0xDF)
        n = 2, c &= 0x1F, min = 0x80;
    else if (c >= 0xE0 && c <= 0xEF)
        n = 3, c &= 0x0F, min = 0x800;
    else if (c >= 0xF0 && c <= 0xF4)
        n = 4, c &= 0x07, min = 0x10000;
    else
        return 0;
    for (size_t i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80) /* also the terminating NUL */
            return 0;
        c = (c << 6) | (s[i] & 0x3F);
    }
    if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))
        return 0;
    *cp = c;
    return n;
}

char *tl_safe_text(const char *s, char *buf, size_t len, int flags)
{
    size_t at = 0;
    if (len == 0)
        return buf;
    while (*s) {
        uint32_t cp = 0;
        size_t n = tl_utf8_next(s, &cp);
        char esc[8];
        const char *piece = s;
        size_t w = n;
        if (n == 0) {
            snprintf(esc, sizeof esc, "\\x%02x", (unsigned char)*s);
            piece = esc, w = 4, n = 1;
        } else if ((cp < 0x20 && !(cp == '\n' && (flags & TL_SAFE_KEEP_NEWLINE))) ||
                   cp == 0x7F) {
            snprintf(esc, sizeof esc, "\\x%02x", (unsigned)cp);
            piece = esc, w = 4;
        } else if (cp >= 0x80 && cp <= 0x9F) {
            snprintf(esc, sizeof esc, "\\u%04x", (unsigned)cp);
            piece = esc, w = 6;
        }
        if (at + w >= len)
            break;
        memcpy(buf + at, piece, w);
        at += w;
        s += n;
    }
    buf[at] = '\0';
    return buf;
}
