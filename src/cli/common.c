#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"
#include "cli/json.h"
#include "io/safetext.h"

const tl_problem *cli_problem(const char *id)
{
    const tl_problem *p = tl_problem_find(id);
    if (p)
        return p;
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    char known[2048] = "";
    for (size_t i = 0, at = 0; i < n && at < sizeof known; i++) {
        int w = snprintf(known + at, sizeof known - at, " %s", all[i]->id);
        at += w > 0 ? (size_t)w : 0;
    }
    cli_fail(0, "unknown problem '%s'; known:%s", id, known);
    return NULL;
}

void cli_say(const char *msg)
{
    /* a value quoted from the user must not reach the terminal raw */
    char safe[4 * 1024 + 1];
    fprintf(stderr, "trajlab: %s\n", tl_safe_text(msg, safe, sizeof safe, TL_SAFE_KEEP_NEWLINE));
}

int cli_variants(const tl_problem *p, tl_variants *v)
{
    tl_error err;
    if (tl_variants_load(tl_datadir(), p, v, &err) != TL_OK) {
        cli_fail_error(EXIT_USAGE, &err);
        return -1;
    }
    return 0;
}

void cli_print_padded(const char *s, int width)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xC0) != 0x80;
    fputs(s, stdout);
    for (; n < width; n++)
        fputc(' ', stdout);
}

long cli_variant_number(const char *text)
{
    char *end = NULL;
    errno = 0;
    long n = strtol(text, &end, 10);
    if (errno || end == text || *end || n < 1) {
        cli_fail(EXIT_USAGE, "--variant \"%s\": expected a variant number 1, 2, ...", text);
        return -1;
    }
    return n;
}

void cli_json_value(FILE *f, const tl_problem *p, const double *shown, size_t k)
{
    const tl_param_def *d = &p->params[k];
    char text[128];
    switch (tl_param_kind_of(d)) {
    case TL_PK_CHOICE:
        if (tl_param_option_of(d, shown[k]))
            json_str(f, tl_app_value_text(p, shown, k, text, sizeof text));
        else
            json_num(f, shown[k]);
        break;
    case TL_PK_SWITCH: fputs(shown[k] != 0.0 ? "true" : "false", f); break;
    case TL_PK_INTERVAL:
        fputc('[', f);
        json_num(f, shown[k]);
        fputs(", ", f);
        json_num(f, k + 1 < p->nparams ? shown[k + 1] : shown[k]);
        fputc(']', f);
        break;
    default: json_num(f, shown[k]); break;
    }
}

/* "accurate, book": the ids of p's methods, for messages. */
static void method_ids(const tl_problem *p, char *buf, size_t len)
{
    size_t n, at = 0;
    const tl_method_def *m = tl_problem_methods(p, &n);
    buf[0] = '\0';
    for (size_t i = 0; i < n && at < len; i++) {
        int w = snprintf(buf + at, len - at, "%s%s", i ? ", " : "", m[i].id);
        if (w < 0)
            break;
        at += (size_t)w;
    }
}

int cli_method(const tl_problem *p, const char *id, tl_method *m)
{
    int k = tl_problem_method_find(p, id);
    if (k >= 0) {
        *m = (tl_method)k;
        return 0;
    }
    char ids[512];
    method_ids(p, ids, sizeof ids);
    return cli_fail(-1, "--method \"%s\" for %s: allowed %s", id, p->id, ids);
}

const tl_preset *cli_task(const tl_problem *p, const char *id)
{
    const tl_preset *t = tl_problem_preset(p, id);
    if (t)
        return t;
    if (p->npresets == 0) {
        cli_fail(0, "--task \"%s\": %s serves none of the book's tasks; see 'trajlab tasks'",
                 id, p->id);
        return NULL;
    }
    char ids[512];
    size_t at = 0;
    ids[0] = '\0';
    for (size_t i = 0; i < p->npresets && at < sizeof ids; i++) {
        int w = snprintf(ids + at, sizeof ids - at, "%s%s", i ? ", " : "", p->presets[i].id);
        if (w < 0)
            break;
        at += (size_t)w;
    }
    cli_fail(0, "--task \"%s\": unknown task for %s; known: %s", id, p->id, ids);
    return NULL;
}

int cli_csv_style(const char *text, int *csv_ru)
{
    if (strcmp(text, "ru") == 0 || strcmp(text, "portable") == 0) {
        *csv_ru = text[0] == 'r';
        return 0;
    }
    return cli_fail(-1, "--csv \"%s\": allowed portable, ru", text);
}
