#include "cli/json.h"

#include <math.h>

#include "io/safetext.h"

/* RFC 8259 strings: '"', '\\' and the C0 controls escaped; DEL, the C1
 * controls and U+2028/U+2029 escaped too, so that the text is safe on a
 * terminal and in JavaScript; a byte that is not well-formed UTF-8 (a
 * path is bytes) becomes U+FFFD, as decoders replace it. */
void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (const char *p = s ? s : ""; *p;) {
        uint32_t cp;
        size_t n = tl_utf8_next(p, &cp);
        if (n == 0) {
            fputs("\\ufffd", f);
            p++;
            continue;
        }
        if (cp == '"' || cp == '\\')
            fprintf(f, "\\%c", (char)cp);
        else if (cp == '\n')
            fputs("\\n", f);
        else if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029)
            fprintf(f, "\\u%04x", (unsigned)cp);
        else
            fwrite(p, 1, n, f);
        p += n;
    }
    fputc('"', f);
}

void json_num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.10g", v);
    else
        fputs("null", f);
}

void json_key(FILE *f, const char *key)
{
    json_str(f, key);
    fputs(": ", f);
}
