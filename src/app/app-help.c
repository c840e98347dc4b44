/* trajlab: reading the theory pages (app-help.h). */
#include <config.h>

#include "app/app-help.h"
#include "app/app.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tl_app_help_path(const char *id, const char *lang, char *buf, size_t len)
{
    snprintf(buf, len, "%s/help/%s.%s.txt", tl_datadir(), id, lang);
}

/* Decodes one code point at s (n bytes left): its length, or 0 when the
 * bytes there are not valid UTF-8. */
static size_t utf8_next(const unsigned char *s, size_t n, unsigned long *cp)
{
    static const unsigned long least[5] = {0, 0, 0x80, 0x800, 0x10000};
    size_t len = s[0] < 0x80 ? 1 : (s[0] & 0xE0) == 0xC0 ? 2 : (s[0] & 0xF0) == 0xE0 ? 3
               : (s[0] & 0xF8) == 0xF0 ? 4 : 0;
    if (len == 0 || len > n)
        return 0;
    unsigned long c = len == 1 ? s[0] : s[0] & (0x7Fu >> len);
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        c = c << 6 | (s[i] & 0x3Fu);
    }
    if (c < least[len] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))
        return 0;
    *cp = c;
    return len;
}

int tl_app_utf8_valid(const char *s, size_t n)
{
    const unsigned char *p = (const unsigned char *)s;
    while (n > 0) {
        unsigned long c;
        size_t k = utf8_next(p, n, &c);
        if (k == 0)
            return 0;
        p += k;
        n -= k;
    }
    return 1;
}

static int combining(unsigned long c)
{
    return (c >= 0x300 && c <= 0x36F) || (c >= 0x20D0 && c <= 0x20FF) || c == 0x200B;
}

size_t tl_app_text_columns(const char *s, size_t n)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t cols = 0;
    while (n > 0) {
        unsigned long c = 0;
        size_t k = utf8_next(p, n, &c);
        if (k == 0) /* a stray byte takes a cell as the terminal shows it */
            k = 1, c = '?';
        cols += !combining(c);
        p += k;
        n -= k;
    }
    return cols;
}

/* The whole file at path, NUL-terminated, ending with a newline; NULL
 * with errno set when it cannot be read. */
static char *slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 8192, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0)
            break;
        if (cap - n - 1 < 1024) {
            char *more = realloc(buf, cap * 2);
            if (!more) {
                free(buf);
                buf = NULL;
                errno = ENOMEM;
                break;
            }
            buf = more;
            cap *= 2;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        if (bad)
            errno = EIO;
        return NULL;
    }
    if (n > 0 && buf[n - 1] != '\n')
        buf[n++] = '\n';
    buf[n] = '\0';
    *size = n;
    return buf;
}

tl_status tl_app_help_page(const char *id, char **text, tl_error *err)
{
    char path[4096];
    size_t n = 0;
    const char *lang = tl_app_lang_ru() ? "ru" : "en";
    *text = NULL;
    tl_app_help_path(id, lang, path, sizeof path);
    char *page = slurp(path, &n);
    int why = errno;
    const char *note = NULL;
    if (!page && strcmp(lang, "en") != 0) {
        /* TRANSLATORS: the first line of a theory page shown in English
         * because its translation is missing */
        note = tl_app_tr(TL_N_("(This page has not been translated yet: it is shown in "
                               "English.)"));
        tl_app_help_path(id, "en", path, sizeof path);
        page = slurp(path, &n);
        why = errno;
    }
    if (!page)
        return tl_error_set(err, why == ENOMEM ? TL_ENOMEM : TL_EINFEASIBLE,
                            "cannot read the help page %s: %s", path, strerror(why));
    if (!tl_app_utf8_valid(page, n)) {
        free(page);
        return tl_error_set(err, TL_EINVAL, "the help page %s is not valid UTF-8", path);
    }
    if (note) {
        size_t k = strlen(note);
        char *both = malloc(k + 2 + n + 1);
        if (!both) {
            free(page);
            return tl_error_set(err, TL_ENOMEM, "out of memory");
        }
        memcpy(both, note, k);
        memcpy(both + k, "\n\n", 2);
        memcpy(both + k + 2, page, n + 1);
        free(page);
        page = both;
    }
    *text = page;
    return TL_OK;
}
