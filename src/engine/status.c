#include "status.h"

#include <stdarg.h>
#include <stdio.h> /* vsnprintf only: formatting into memory, no I/O */
#include <string.h>

/* One printf conversion: the text of its flags, width and precision, and
 * the class of its argument. */
typedef struct spec {
    size_t len;      /* characters from '%' to the conversion, inclusive */
    char cls;        /* 'i', 'u', 'f', 's', 'c', '%' (a literal), 0: not kept */
    char conv;       /* the conversion character */
    char mod[3];     /* the length modifier of the source format */
    char body[24];   /* flags, width and precision, without '%' */
} spec;

/* Parses the conversion at p (p[0] == '%'). Star widths, positional
 * arguments, long doubles and the j and t modifiers are not kept (cls 0): no engine message uses
 * them, and a message that did would still be said in English. */
static spec parse_spec(const char *p)
{
    spec s = {0};
    size_t i = 1, b = 0;
    while (p[i] && strchr("-+ #0", p[i]))
        i++;
    while (p[i] >= '0' && p[i] <= '9')
        i++;
    if (p[i] == '.') {
        i++;
        while (p[i] >= '0' && p[i] <= '9')
            i++;
    }
    b = i - 1;
    size_t m = 0;
    while (p[i] && strchr("hlz", p[i]) && m < 2)
        s.mod[m++] = p[i++];
    s.conv = p[i];
    s.len = p[i] ? i + 1 : i;
    if (b >= sizeof s.body)
        return s;
    memcpy(s.body, p + 1, b);
    switch (p[i]) {
    case 'd': case 'i': s.cls = 'i'; break;
    case 'u': case 'x': case 'X': case 'o': s.cls = 'u'; break;
    case 'f': case 'F': case 'e': case 'E': case 'g': case 'G': case 'a': case 'A':
        s.cls = m ? 0 : 'f';
        break;
    case 's': s.cls = m ? 0 : 's'; break;
    case 'c': s.cls = m ? 0 : 'c'; break;
    case '%': s.cls = b == 0 && m == 0 ? '%' : 0; break;
    default: s.cls = 0; break;
    }
    return s;
}

static long long signed_arg(const spec *s, va_list *ap)
{
    if (strcmp(s->mod, "l") == 0)
        return va_arg(*ap, long);
    if (strcmp(s->mod, "ll") == 0)
        return va_arg(*ap, long long);
    if (strcmp(s->mod, "z") == 0)
        return (long long)va_arg(*ap, size_t);
    return va_arg(*ap, int); /* none, h, hh: promoted to int */
}

static unsigned long long unsigned_arg(const spec *s, va_list *ap)
{
    if (strcmp(s->mod, "l") == 0)
        return va_arg(*ap, unsigned long);
    if (strcmp(s->mod, "ll") == 0)
        return va_arg(*ap, unsigned long long);
    if (strcmp(s->mod, "z") == 0)
        return va_arg(*ap, size_t);
    return va_arg(*ap, unsigned);
}

/* Keeps the arguments of fmt (read from *ap) as a new segment of parts. */
static void capture(tl_msg_parts *parts, const char *fmt, va_list *ap)
{
    if (parts->nsegs < 0)
        return;
    if (parts->nsegs >= TL_MSG_SEGS) {
        parts->nsegs = -1;
        return;
    }
    int seg = parts->nsegs;
    parts->fmt[seg] = fmt;
    parts->first[seg] = (unsigned char)parts->nargs;
    for (const char *p = fmt; *p; p++) {
        if (*p != '%')
            continue;
        spec s = parse_spec(p);
        if (s.cls == 0 || (s.cls != '%' && parts->nargs >= TL_MSG_ARGS)) {
            parts->nsegs = -1;
            return;
        }
        p += s.len - 1;
        if (s.cls == '%')
            continue;
        tl_msg_arg *a = &parts->args[parts->nargs++];
        a->cls = s.cls;
        switch (s.cls) {
        case 'i': a->i = signed_arg(&s, ap); break;
        case 'u': a->u = unsigned_arg(&s, ap); break;
        case 'f': a->f = va_arg(*ap, double); break;
        case 'c': a->i = va_arg(*ap, int); break;
        case 's': {
            const char *str = va_arg(*ap, const char *);
            size_t n = strlen(str ? str : "(null)");
            if (parts->nstr + n + 1 > sizeof parts->strs) {
                parts->nsegs = -1;
                return;
            }
            memcpy(parts->strs + parts->nstr, str ? str : "(null)", n + 1);
            a->s = parts->nstr;
            parts->nstr += n + 1;
            break;
        }
        }
    }
    parts->count[seg] = (unsigned char)(parts->nargs - parts->first[seg]);
    parts->nsegs = seg + 1;
}

/* A message cut at its buffer's end must not end inside a UTF-8 character
 * (a Russian message, a path): the cut character goes too, so the text
 * stays valid UTF-8 for the terminal and for --json. */
static void utf8_cut_whole(char *text)
{
    size_t n = strlen(text), i = n, cont = 0;
    while (i > 0 && cont < 3 && ((unsigned char)text[i - 1] & 0xC0) == 0x80)
        i--, cont++;
    if (i == 0)
        return;
    unsigned char lead = (unsigned char)text[i - 1];
    size_t need = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : 0;
    if (lead >= 0xC0 ? cont < need : cont > 0)
        text[lead >= 0xC0 ? i - 1 : i] = '\0';
}

void tl_msg_vset(char *text, size_t len, tl_msg_parts *parts, const char *fmt, va_list ap)
{
    va_list copy;
    va_copy(copy, ap);
    vsnprintf(text, len, fmt, ap);
    utf8_cut_whole(text);
    memset(parts, 0, sizeof *parts);
    capture(parts, fmt, &copy);
    va_end(copy);
}

void tl_msg_vadd(char *text, size_t len, tl_msg_parts *parts, const char *fmt, va_list ap)
{
    va_list copy;
    va_copy(copy, ap);
    size_t used = strlen(text);
    if (used < len)
        vsnprintf(text + used, len - used, fmt, ap);
    utf8_cut_whole(text);
    capture(parts, fmt, &copy);
    va_end(copy);
}

tl_status tl_error_set(tl_error *err, tl_status code, const char *fmt, ...)
{
    if (err) {
        /* formatted aside first: an argument may be err's own message
         * ("%s: the given values define no orbit", err->msg) */
        tl_error out;
        va_list ap;
        va_start(ap, fmt);
        out.code = code;
        tl_msg_vset(out.msg, sizeof out.msg, &out.parts, fmt, ap);
        va_end(ap);
        *err = out;
    }
    return code;
}

void tl_error_add(tl_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        tl_msg_vadd(err->msg, sizeof err->msg, &err->parts, fmt, ap);
        va_end(ap);
    }
}

/* The conversions of fmt match the kept arguments of segment seg. */
static int fits(const tl_msg_parts *parts, int seg, const char *fmt)
{
    int k = 0;
    for (const char *p = fmt; *p; p++) {
        if (*p != '%')
            continue;
        spec s = parse_spec(p);
        if (s.cls == 0)
            return 0;
        p += s.len - 1;
        if (s.cls == '%')
            continue;
        if (k >= parts->count[seg] || parts->args[parts->first[seg] + k].cls != s.cls)
            return 0;
        k++;
    }
    return k == parts->count[seg];
}

/* Appends src to out[len] at *used, truncating. */
static void put(char *out, size_t len, size_t *used, const char *src, size_t n)
{
    if (*used + 1 >= len)
        return;
    if (n > len - 1 - *used)
        n = len - 1 - *used;
    memcpy(out + *used, src, n);
    *used += n;
    out[*used] = '\0';
}

static void say_segment(const tl_msg_parts *parts, int seg, const char *fmt,
                        const char *(*tr)(const char *), char *out, size_t len,
                        size_t *used)
{
    int k = 0;
    for (const char *p = fmt; *p;) {
        const char *pct = strchr(p, '%');
        if (!pct) {
            put(out, len, used, p, strlen(p));
            break;
        }
        put(out, len, used, p, (size_t)(pct - p));
        spec s = parse_spec(pct);
        p = pct + s.len;
        if (s.cls == '%') {
            put(out, len, used, "%", 1);
            continue;
        }
        const tl_msg_arg *a = &parts->args[parts->first[seg] + k++];
        char one[32], piece[TL_MSG_MAX];
        /* the source's length modifier is replaced by the one of the kept type */
        snprintf(one, sizeof one, "%%%s%s%c", s.body,
                 (s.cls == 'i' || s.cls == 'u') ? "ll" : "", s.conv);
        switch (a->cls) {
        case 'i': snprintf(piece, sizeof piece, one, a->i); break;
        case 'u': snprintf(piece, sizeof piece, one, a->u); break;
        case 'f': snprintf(piece, sizeof piece, one, a->f); break;
        case 'c': snprintf(piece, sizeof piece, one, (int)a->i); break;
        default: {
            const char *str = parts->strs + a->s;
            snprintf(piece, sizeof piece, one, tr && str[0] ? tr(str) : str);
            break;
        }
        }
        put(out, len, used, piece, strlen(piece));
    }
}

void tl_msg_say(const char *text, const tl_msg_parts *parts,
                const char *(*tr)(const char *), char *out, size_t len)
{
    if (len == 0)
        return;
    out[0] = '\0';
    if (!tr || !parts || parts->nsegs <= 0) {
        snprintf(out, len, "%s", text);
        utf8_cut_whole(out);
        return;
    }
    size_t used = 0;
    for (int seg = 0; seg < parts->nsegs; seg++) {
        const char *own = parts->fmt[seg];
        const char *t = tr(own);
        say_segment(parts, seg, t && fits(parts, seg, t) ? t : own, tr, out, len, &used);
    }
    utf8_cut_whole(out);
}

void tl_error_clear(tl_error *err)
{
    if (err) {
        err->code = TL_OK;
        err->msg[0] = '\0';
        memset(&err->parts, 0, sizeof err->parts);
    }
}

const char *tl_status_name(tl_status s)
{
    switch (s) {
    case TL_OK: return "ok";
    case TL_EINVAL: return TL_N_("invalid parameter");
    case TL_EINFEASIBLE: return TL_N_("cannot be computed");
    case TL_ENOCONV: return TL_N_("no convergence");
    case TL_ESOLVER: return TL_N_("solver failure");
    case TL_ECANCEL: return TL_N_("cancelled");
    case TL_ENOMEM: return TL_N_("out of memory");
    }
    return TL_N_("unknown");
}
