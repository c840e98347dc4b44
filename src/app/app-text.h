/* trajlab app: a growing text in memory (a record, an export's CSV and
 * summary, an answer key), written out whole once it is complete. A failed
 * allocation makes it stick as failed: the caller checks `failed` once at
 * the end instead of after every addition. Zero-initialise; free(s). */
#ifndef TL_APP_TEXT_H
#define TL_APP_TEXT_H

#include <stddef.h>

typedef struct tl_text {
    char *s; /* NUL-terminated once anything was added */
    size_t len, cap;
    int failed;
} tl_text;

void tl_text_printf(tl_text *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

void tl_text_add(tl_text *b, const char *s);

#endif
