/* trajlab ui: UTF-8 text, display widths and ASCII fallbacks. */
#include "ui/ui-text.h"

#include <string.h>
#include <wchar.h>

size_t ui_utf8_next(const char *s, uint32_t *cp)
{
    const unsigned char *u = (const unsigned char *)s;
    size_t n;
    uint32_t v, min;
    if (u[0] < 0x80) {
        *cp = u[0];
        return 1;
    }
    if ((u[0] & 0xE0) == 0xC0)
        n = 2, v = u[0] & 0x1Fu, min = 0x80;
    else if ((u[0] & 0xF0) == 0xE0)
        n = 3, v = u[0] & 0x0Fu, min = 0x800;
    else if ((u[0] & 0xF8) == 0xF0)
        n = 4, v = u[0] & 0x07u, min = 0x10000;
    else
        goto bad;
    for (size_t k = 1; k < n; k++) {
        if ((u[k] & 0xC0) != 0x80)
            goto bad;
        v = (v << 6) | (u[k] & 0x3Fu);
    }
    if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))
        goto bad;
    *cp = v;
    return n;
bad:
    *cp = 0xFFFD;
    return 1;
}

size_t ui_utf8_put(uint32_t cp, char *out)
{
    size_t n = 0;
    if (cp < 0x80) {
        out[n++] = (char)cp;
    } else if (cp < 0x800) {
        out[n++] = (char)(0xC0 | (cp >> 6));
        out[n++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out[n++] = (char)(0xE0 | (cp >> 12));
        out[n++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[n++] = (char)(0x80 | (cp & 0x3F));
    } else {
        out[n++] = (char)(0xF0 | (cp >> 18));
        out[n++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[n++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[n++] = (char)(0x80 | (cp & 0x3F));
    }
    out[n] = '\0';
    return n;
}

/* Greek U+0391..U+03A9 and U+03B1..U+03C9 by name (index cp - base). */
static const char *const greek[25] = {
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota",
    "kappa", "lambda", "mu", "nu", "xi", "omicron", "pi", "rho", "sigma", "sigma",
    "tau", "upsilon", "phi", "chi", "psi", "omega",
};
static const char *const Greek[25] = {
    "Alpha", "Beta", "Gamma", "Delta", "Epsilon", "Zeta", "Eta", "Theta", "Iota",
    "Kappa", "Lambda", "Mu", "Nu", "Xi", "Omicron", "Pi", "Rho", "?", "Sigma",
    "Tau", "Upsilon", "Phi", "Chi", "Psi", "Omega",
};
/* Cyrillic U+0430..U+044F (lower case; upper case is U+0410..U+042F). */
static const char *const cyr[32] = {
    "a", "b", "v", "g", "d", "e", "zh", "z", "i", "j", "k", "l", "m", "n", "o", "p",
    "r", "s", "t", "u", "f", "h", "c", "ch", "sh", "sch", "\"", "y", "'", "e", "yu", "ya",
};
static const char *const Cyr[32] = {
    "A", "B", "V", "G", "D", "E", "Zh", "Z", "I", "J", "K", "L", "M", "N", "O", "P",
    "R", "S", "T", "U", "F", "H", "C", "Ch", "Sh", "Sch", "\"", "Y", "'", "E", "Yu", "Ya",
};

typedef struct ascii_sub {
    uint32_t cp;
    const char *ascii;
} ascii_sub;

/* Sorted by code point (ui_ascii_of searches it in halves). Every
 * character of a symbol of the book has a spelling without '?' or '~'
 * (tests/test_ui_symbols.c): combining marks and the letters they
 * make spell the mark after the letter, as the book reads them ("ϑ̇" is
 * "thetadot", "r̄" "rbar", "ẍ" "xddot"). */
static const ascii_sub subs[] = {
    {0x00A0, " "},      {0x00AB, "\""},     {0x00B0, "deg"},    {0x00B1, "+-"},
    {0x00B2, "^2"},     {0x00B3, "^3"},     {0x00B5, "u"},      {0x00B7, "*"},
    {0x00B9, "^1"},     {0x00BB, "\""},     {0x00D7, "x"},      {0x00FF, "yddot"},
    {0x0112, "Ebar"},   {0x0113, "ebar"},   {0x0120, "Gdot"},   {0x0121, "gdot"},
    {0x016A, "Ubar"},   {0x016B, "ubar"},   {0x017B, "Zdot"},   {0x017C, "zdot"},
    {0x0302, "hat"},    {0x0303, "tilde"},  {0x0304, "bar"},    {0x0305, "bar"},
    {0x0307, "dot"},    {0x0308, "ddot"},   {0x03C2, "sigma"},  {0x03D1, "theta"},
    {0x03D5, "phi"},    {0x0401, "Yo"},     {0x0451, "yo"},     {0x1D40, "^T"},
    {0x1E0A, "Ddot"},   {0x1E0B, "ddot"},   {0x1E40, "Mdot"},   {0x1E41, "mdot"},
    {0x1E44, "Ndot"},   {0x1E45, "ndot"},   {0x1E58, "Rdot"},   {0x1E59, "rdot"},
    {0x1E8A, "Xdot"},   {0x1E8B, "xdot"},   {0x1E8C, "Xddot"},  {0x1E8D, "xddot"},
    {0x1E8E, "Ydot"},   {0x1E8F, "ydot"},   {0x1EBC, "Etilde"}, {0x1EBD, "etilde"},
    {0x2010, "-"},      {0x2013, "-"},      {0x2014, "-"},      {0x2018, "'"},
    {0x2019, "'"},      {0x201C, "\""},     {0x201D, "\""},     {0x2022, "*"},
    {0x2026, "..."},    {0x2032, "'"},      {0x2033, "\""},     {0x2070, "^0"},
    {0x2074, "^4"},     {0x2075, "^5"},     {0x2076, "^6"},     {0x2077, "^7"},
    {0x2078, "^8"},     {0x2079, "^9"},     {0x207B, "^-"},     {0x207D, "^("},
    {0x207E, ")"},      {0x2116, "No"},     {0x2190, "<-"},     {0x2191, "^"},
    {0x2192, "->"},     {0x2193, "v"},      {0x2202, "d"},      {0x2211, "sum"},
    {0x2212, "-"},      {0x2213, "-+"},     {0x221A, "sqrt"},   {0x221E, "inf"},
    {0x222B, "int"},    {0x2248, "~="},     {0x2260, "!="},     {0x2264, "<="},
    {0x2265, ">="},     {0x2500, "-"},      {0x2502, "|"},      {0x25B6, ">"},
    {0x25B8, ">"},      {0x2588, "#"},      {0x2591, "."},      {0x2713, "v"},
    {0x2717, "x"},
};

const char *ui_ascii_of(uint32_t cp)
{
    static const char *const digits[10] = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
    if (cp >= 0x0391 && cp <= 0x03A9)
        return Greek[cp - 0x0391];
    if (cp >= 0x03B1 && cp <= 0x03C9)
        return greek[cp - 0x03B1];
    if (cp >= 0x0410 && cp <= 0x042F)
        return Cyr[cp - 0x0410];
    if (cp >= 0x0430 && cp <= 0x044F)
        return cyr[cp - 0x0430];
    if (cp >= 0x2080 && cp <= 0x2089) /* subscript digits */
        return digits[cp - 0x2080];
    size_t lo = 0, hi = sizeof subs / sizeof subs[0];
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (subs[mid].cp == cp)
            return subs[mid].ascii;
        if (subs[mid].cp < cp)
            lo = mid + 1;
        else
            hi = mid;
    }
    return "?";
}

static int is_letter(uint32_t cp)
{
    return (cp >= 'a' && cp <= 'z') || (cp >= 'A' && cp <= 'Z') ||
           (cp >= 0x0391 && cp <= 0x03C9) || cp == 0x03D1 || cp == 0x03D5;
}

/* The ASCII of the code point cp that starts at s (n bytes): Δ before a
 * letter is the book's difference, spelled "d" ("Δt" is "dt", "Δϑ"
 * "dtheta"); elsewhere as ui_ascii_of. */
static const char *ascii_at(const char *s, size_t n, uint32_t cp)
{
    if (cp == 0x0394 && s[n]) {
        uint32_t next;
        ui_utf8_next(s + n, &next);
        if (is_letter(next))
            return "d";
    }
    return ui_ascii_of(cp);
}

/* Cells of the code point cp at s (n bytes) in the display form. */
static int width_at(const char *s, size_t n, uint32_t cp, int utf8)
{
    if (cp < 0x80 || utf8)
        return ui_cp_width(cp, utf8);
    return (int)strlen(ascii_at(s, n, cp));
}

int ui_cp_width(uint32_t cp, int utf8)
{
    if (cp < 0x80)
        return cp >= 0x20 && cp != 0x7F ? 1 : 0;
    if (!utf8)
        return (int)strlen(ui_ascii_of(cp));
    int w = wcwidth((wchar_t)cp);
    return w < 0 ? 1 : w;
}

int ui_text_width(const char *s, int utf8)
{
    int w = 0;
    while (*s) {
        uint32_t cp;
        size_t n = ui_utf8_next(s, &cp);
        w += width_at(s, n, cp, utf8);
        s += n;
    }
    return w;
}

/* The display bytes of one code point: into buf (>= 5 bytes) or a static
 * ASCII string. Control characters become nothing. */
static const char *display_of(const char *at, size_t n, uint32_t cp, int utf8, char *buf)
{
    if (cp < 0x80) {
        buf[0] = cp >= 0x20 && cp != 0x7F ? (char)cp : '\0';
        buf[1] = '\0';
        return buf;
    }
    if (!utf8)
        return ascii_at(at, n, cp);
    if (cp == 0xFFFD && n == 1 && (unsigned char)at[0] != 0xEF)
        return "\xEF\xBF\xBD"; /* malformed input: the replacement character */
    memcpy(buf, at, n);
    buf[n] = '\0';
    return buf;
}

size_t ui_text_conv(const char *src, int utf8, char *dst, size_t len)
{
    size_t used = 0;
    if (len == 0)
        return 0;
    while (*src) {
        uint32_t cp;
        char buf[8];
        size_t n = ui_utf8_next(src, &cp);
        const char *d = display_of(src, n, cp, utf8, buf);
        size_t dl = strlen(d);
        if (used + dl + 1 > len)
            break;
        memcpy(dst + used, d, dl);
        used += dl;
        src += n;
    }
    dst[used] = '\0';
    return used;
}

int ui_text_fit(const char *src, int utf8, int width, int pad, char *dst, size_t len)
{
    const char *ell = utf8 ? "\xE2\x80\xA6" : "~";
    int total = ui_text_width(src, utf8), cells = 0;
    int room = total > width ? width - 1 : width; /* one cell for the ellipsis */
    size_t used = 0;
    if (len == 0)
        return 0;
    while (*src && room > 0) {
        uint32_t cp;
        char buf[8];
        size_t n = ui_utf8_next(src, &cp);
        int w = width_at(src, n, cp, utf8);
        const char *d = display_of(src, n, cp, utf8, buf);
        size_t dl = strlen(d);
        if (cells + w > room || used + dl + 1 > len)
            break;
        memcpy(dst + used, d, dl);
        used += dl;
        cells += w;
        src += n;
    }
    if (total > width && width > 0 && used + strlen(ell) + 1 <= len) {
        memcpy(dst + used, ell, strlen(ell));
        used += strlen(ell);
        cells++;
    }
    while (pad && cells < width && used + 2 <= len) {
        dst[used++] = ' ';
        cells++;
    }
    dst[used] = '\0';
    return cells;
}

size_t ui_text_wrap(const char *s, int width, int utf8, size_t *next)
{
    size_t i = 0, brk = 0, line;
    int cells = 0;
    if (!s[0]) {
        *next = 0;
        return 0;
    }
    while (s[i] && s[i] != '\n') {
        uint32_t cp;
        size_t n = ui_utf8_next(s + i, &cp);
        int w = width_at(s + i, n, cp, utf8);
        if (cells + w > width)
            break;
        if (cp == ' ')
            brk = i;
        cells += w;
        i += n;
    }
    if (i == 0 && s[0] != '\n') { /* not even one character fits: take it */
        uint32_t cp;
        i = ui_utf8_next(s, &cp);
    }
    if (!s[i] || s[i] == '\n') {
        line = i;
        *next = s[i] ? i + 1 : i;
    } else if (brk > 0) {
        line = brk;
        *next = brk + 1;
    } else {
        line = i;
        *next = i;
    }
    while (s[*next] == ' ')
        (*next)++;
    return line;
}

void ui_text_copy(char *dst, size_t len, const char *s, size_t n)
{
    if (len == 0)
        return;
    size_t sl = strlen(s);
    if (n > sl)
        n = sl;
    if (n > len - 1)
        n = len - 1;
    while (n > 0 && n < sl && ((unsigned char)s[n] & 0xC0) == 0x80)
        n--; /* do not cut a UTF-8 sequence */
    memcpy(dst, s, n);
    dst[n] = '\0';
}
