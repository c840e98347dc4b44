/* trajlab ui: the session state file (see ui-state.h for the format). */
#include "ui/ui-state.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>
#include <unistd.h>

#include "io/atomic.h"
#include "io/file.h"

#define STATE_MAGIC "trajlab-session"
#define STATE_VERSION 1
#define LINE_MAX_LEN 2048
/* what the format can hold: a problem with every parameter and a table */
#define UI_STATE_MAX_BYTES ((size_t)64 << 10)

void ui_state_init(ui_state *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->export_dir, sizeof s->export_dir, "./trajlab-out/");
    snprintf(s->format, sizeof s->format, "png");
}

static int is_name(const char *v, size_t max, int lower_only)
{
    size_t n = strlen(v);
    if (n == 0 || n >= max)
        return 0;
    for (size_t i = 0; i < n; i++) {
        char c = v[i];
        int ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                 (lower_only ? c == '-' : (c >= 'A' && c <= 'Z'));
        if (!ok)
            return 0;
    }
    return 1;
}

static int parse_count(const char *v, size_t *out)
{
    char *end;
    errno = 0;
    if (!(v[0] >= '0' && v[0] <= '9'))
        return -1;
    unsigned long n = strtoul(v, &end, 10);
    if (errno || *end || n > 1000000)
        return -1;
    *out = n;
    return 0;
}

/* The length of the UTF-8 character at v (2-4 bytes, no overlong form, no
 * surrogate, no C1 control), or 0. */
static size_t utf8_char(const unsigned char *v)
{
    unsigned c = v[0];
    size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    if (n == 0 || c > 0xf4)
        return 0;
    for (size_t k = 1; k < n; k++)
        if ((v[k] & 0xc0) != 0x80)
            return 0;
    if ((c == 0xe0 && v[1] < 0xa0) || (c == 0xed && v[1] >= 0xa0) || (c == 0xf0 && v[1] < 0x90) ||
        (c == 0xf4 && v[1] >= 0x90) || (c == 0xc2 && v[1] < 0xa0))
        return 0;
    return n;
}

/* A value's text: "0.3", "flat", "on", "0..1", or the text of an invalid
 * edit as it was typed ("1.5", "0,3", "1 5"): printable, UTF-8, spaces only
 * inside (the line's end is the value's end); what it means is the
 * parameter kind's business. No control byte: the text goes back onto the
 * terminal. */
static int is_value(const char *v)
{
    size_t n = strlen(v);
    if (n == 0 || n >= UI_STATE_VALUE_MAX || v[0] == ' ' || v[n - 1] == ' ')
        return 0;
    for (size_t i = 0; i < n;) {
        const unsigned char *c = (const unsigned char *)v + i;
        size_t k = *c >= ' ' && *c < 0x7f ? 1 : utf8_char(c);
        if (k == 0)
            return 0;
        i += k;
    }
    return 1;
}

static int parse_set(const char *v, ui_state *s)
{
    const char *sp = strchr(v, ' ');
    char name[TL_NAME_MAX];
    if (!sp || (size_t)(sp - v) >= sizeof name)
        return -1;
    memcpy(name, v, (size_t)(sp - v));
    name[sp - v] = '\0';
    if (!is_name(name, sizeof name, 0) || !is_value(sp + 1))
        return -1;
    size_t k = 0;
    while (k < s->nset && strcmp(s->set[k].name, name) != 0)
        k++;
    if (k == TL_MAX_PARAMS)
        return -1;
    if (k == s->nset)
        s->nset++;
    snprintf(s->set[k].name, sizeof s->set[k].name, "%s", name);
    snprintf(s->set[k].value, sizeof s->set[k].value, "%s", sp + 1);
    return 0;
}

/* "ID fig,fig": a name, one space, then names and commas. */
static int parse_export_skip(const char *v, ui_state *s)
{
    const char *sp = strchr(v, ' ');
    if (!sp || sp == v || !sp[1] || strlen(v) >= sizeof s->export_skip)
        return -1;
    for (const char *c = v; *c; c++)
        if (!(isalnum((unsigned char)*c) || *c == '_' || *c == '-' || *c == '.' ||
              (c > sp && *c == ',') || c == sp))
            return -1;
    snprintf(s->export_skip, sizeof s->export_skip, "%s", v);
    return 0;
}

static int parse_format(const char *v, ui_state *s)
{
    if (strcmp(v, "png") != 0 && strcmp(v, "svg") != 0 && strcmp(v, "pdf") != 0)
        return -1;
    snprintf(s->format, sizeof s->format, "%s", v);
    return 0;
}

/* The table path: not empty, it fits, and a problem line came first (a
 * table means nothing without its problem). */
static int parse_table(const char *v, ui_state *s)
{
    if (!s->problem[0] || !v[0] || strlen(v) >= sizeof s->table)
        return -1;
    snprintf(s->table, sizeof s->table, "%s", v);
    return 0;
}

/* A task id ("1.2", "4.10a"): digits, letters, dots; a problem first. */
static int parse_task(const char *v, ui_state *s)
{
    size_t n = strlen(v);
    if (!s->problem[0] || n == 0 || n >= sizeof s->task ||
        strspn(v, "0123456789.abcdefghijklmnopqrstuvwxyz") != n)
        return -1;
    snprintf(s->task, sizeof s->task, "%s", v);
    return 0;
}

static int parse_method(const char *v, ui_state *s)
{
    if (!s->problem[0] || !is_name(v, sizeof s->method, 1))
        return -1;
    snprintf(s->method, sizeof s->method, "%s", v);
    return 0;
}

/* One "key value" line; 0 if taken, -1 if skipped. */
static int parse_line(const char *key, const char *v, ui_state *s)
{
    if (strcmp(key, STATE_MAGIC) == 0)
        return strcmp(v, "1") == 0 ? 0 : -1;
    if (strcmp(key, "problem") == 0) {
        if (!is_name(v, sizeof s->problem, 1))
            return -1;
        snprintf(s->problem, sizeof s->problem, "%s", v);
        s->nset = 0;
        s->variant = 0;
        s->task[0] = '\0';
        s->method[0] = '\0';
        s->table[0] = '\0';
        return 0;
    }
    if (strcmp(key, "task") == 0)
        return parse_task(v, s);
    if (strcmp(key, "method") == 0)
        return parse_method(v, s);
    if (strcmp(key, "variant") == 0)
        return parse_count(v, &s->variant);
    if (strcmp(key, "set") == 0)
        return parse_set(v, s);
    if (strcmp(key, "table") == 0)
        return parse_table(v, s);
    if (strcmp(key, "export-dir") == 0) {
        if (!v[0] || strlen(v) >= sizeof s->export_dir)
            return -1;
        snprintf(s->export_dir, sizeof s->export_dir, "%s", v);
        return 0;
    }
    if (strcmp(key, "format") == 0)
        return parse_format(v, s);
    if (strcmp(key, "export-skip") == 0)
        return parse_export_skip(v, s);
    return -1;
}

/* Splits "key value" (value may be empty); -1 for a comment or blank line,
 * -2 for a malformed one. */
static int split_line(char *line, char **key, char **value)
{
    size_t n = strlen(line);
    if (n && line[n - 1] == '\r')
        line[--n] = '\0';
    if (n == 0 || line[0] == '#')
        return -1;
    char *sp = strchr(line, ' ');
    *key = line;
    *value = sp ? sp + 1 : line + n;
    if (sp)
        *sp = '\0';
    return **key ? 0 : -2;
}

/* Adds what line [p, p + n) held to s->dropped (or, cut off, into
 * s->cut_line), its bytes that are not printable ASCII as '?' (the message
 * goes to the terminal), cut at 40. */
static void note_dropped(ui_state *s, const char *p, size_t n, int cut)
{
    char shown[48];
    size_t k = 0;
    if (n && p[n - 1] == '\r')
        n--;
    for (; k < n && k < 40; k++)
        shown[k] = p[k] >= ' ' && p[k] <= '~' ? p[k] : '?';
    snprintf(shown + k, sizeof shown - k, "%s", k < n && n > 40 ? "..." : "");
    if (cut) {
        snprintf(s->cut_line, sizeof s->cut_line, "%s", shown);
        return;
    }
    size_t used = strlen(s->dropped);
    snprintf(s->dropped + used, sizeof s->dropped - used, "%s\"%s\"", used ? ", " : "", shown);
}

int ui_state_parse(const char *text, size_t len, ui_state *s)
{
    int skipped = 0;
    size_t i = 0;
    s->dropped[0] = '\0';
    s->cut_line[0] = '\0';
    while (i < len) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        char line[LINE_MAX_LEN], *key, *value;
        size_t n = j - i;
        /* trajlab ends every line it writes: a last line without its end
         * was cut off ("set e 0." of "set e 0.5"), and its value would be
         * another one */
        int cut = j == len && n > 0;
        if (n >= sizeof line || memchr(text + i, '\0', n) || cut) {
            skipped++;
            note_dropped(s, text + i, n, cut);
        } else {
            memcpy(line, text + i, n);
            line[n] = '\0';
            int r = split_line(line, &key, &value);
            if (r == -2 || (r == 0 && parse_line(key, value, s) != 0)) {
                skipped++;
                note_dropped(s, text + i, n, 0);
            }
        }
        i = j + 1;
    }
    return skipped;
}

static size_t add(char *buf, size_t len, size_t used, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static size_t add(char *buf, size_t len, size_t used, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(used < len ? buf + used : NULL, used < len ? len - used : 0, fmt, ap);
    va_end(ap);
    return used + (k > 0 ? (size_t)k : 0);
}

size_t ui_state_format(const ui_state *s, char *buf, size_t len)
{
    size_t u = 0;
    if (len)
        buf[0] = '\0';
    u = add(buf, len, u, "# trajlab session state: written by trajlab, safe to delete\n");
    u = add(buf, len, u, "%s %d\n", STATE_MAGIC, STATE_VERSION);
    if (s->problem[0]) {
        u = add(buf, len, u, "problem %s\nvariant %zu\n", s->problem, s->variant);
        if (s->task[0])
            u = add(buf, len, u, "task %s\n", s->task);
        if (s->method[0])
            u = add(buf, len, u, "method %s\n", s->method);
        for (size_t k = 0; k < s->nset; k++)
            if (is_value(s->set[k].value))
                u = add(buf, len, u, "set %s %s\n", s->set[k].name, s->set[k].value);
        if (s->table[0] && !strchr(s->table, '\n'))
            u = add(buf, len, u, "table %s\n", s->table);
    }
    if (s->export_dir[0] && !strchr(s->export_dir, '\n'))
        u = add(buf, len, u, "export-dir %s\n", s->export_dir);
    u = add(buf, len, u, "format %s\n", s->format[0] ? s->format : "png");
    if (s->export_skip[0] && !strchr(s->export_skip, '\n'))
        u = add(buf, len, u, "export-skip %s\n", s->export_skip);
    return u;
}

int ui_state_path(char *buf, size_t len)
{
    const char *x = getenv("XDG_STATE_HOME");
    const char *h = getenv("HOME");
    int n;
    if (x && x[0] == '/')
        n = snprintf(buf, len, "%s/trajlab/session", x);
    else if (h && h[0])
        n = snprintf(buf, len, "%s/.local/state/trajlab/session", h);
    else
        return -1;
    return n > 0 && (size_t)n < len ? 0 : -1;
}

static int make_parent(const char *path)
{
    char dir[UI_STATE_PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (!slash || slash == path)
        return 0;
    size_t n = (size_t)(slash - path);
    if (n >= sizeof dir) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(dir, path, n);
    dir[n] = '\0';
    return tl_mkdir_p(dir);
}

tl_status ui_state_load(const char *path, ui_state *s, tl_error *err)
{
    struct stat st;
    if (stat(path, &st) != 0 && errno == ENOENT)
        return TL_OK;
    size_t len;
    /* a regular file only, opened without blocking: a FIFO or a link to
     * /dev/zero must not keep the interface from starting */
    char *text = tl_file_read(path, UI_STATE_MAX_BYTES, &len, err);
    if (!text)
        return TL_EINFEASIBLE;
    ui_state_parse(text, len, s);
    free(text);
    return TL_OK;
}

tl_status ui_state_dir_check(const char *path, tl_error *err)
{
    char dir[UI_STATE_PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (!slash || slash == path)
        return TL_OK;
    snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    if (make_parent(path) != 0 || access(dir, W_OK | X_OK) != 0)
        return tl_error_set(err, TL_EINFEASIBLE, "%s: %s", dir, strerror(errno));
    return TL_OK;
}

tl_status ui_state_save(const char *path, const ui_state *s, tl_error *err)
{
    size_t need = ui_state_format(s, NULL, 0);
    char *text = malloc(need + 1);
    if (!text)
        return tl_error_set(err, TL_ENOMEM, "out of memory");
    ui_state_format(s, text, need + 1);
    tl_atomic a;
    tl_status st = TL_OK;
    if (make_parent(path) != 0 || tl_atomic_open(&a, path) != 0) {
        st = tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    } else {
        fputs(text, a.fp);
        if (tl_atomic_commit(&a) != 0)
            st = tl_error_set(err, TL_EINFEASIBLE, "%s: %s", path, strerror(errno));
    }
    free(text);
    return st;
}
