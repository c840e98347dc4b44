#include <errno.h>
#include <getopt.h>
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

void cli_say_wrote(const char *path)
{
    char safe[4 * sizeof ((tl_export_list *)0)->paths[0] + 1];
    printf(_("wrote %s\n"), tl_safe_text(path, safe, sizeof safe, 0));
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

void cli_pick_init(cli_pick *k)
{
    memset(k, 0, sizeof *k);
    k->variant = -1;
}

int cli_pick_option(cli_pick *k, int c, const char *arg)
{
    switch (c) {
    case 'v':
        if (k->allow_all && strcmp(arg, "all") == 0) {
            k->variant = CLI_VARIANT_ALL;
            return 1;
        }
        return (k->variant = cli_variant_number(arg)) < 0 ? -1 : 1;
    case 'k': k->task = arg; return 1;
    case 'm': k->method = arg; return 1;
    case 's':
        if (k->nsets == CLI_MAX_SETS)
            return cli_fail(-1, "--set: at most %d edits", CLI_MAX_SETS);
        k->sets[k->nsets++] = arg;
        return 1;
    default: return 0;
    }
}

int cli_pick_finish(const cli_pick *k, const char *cmd, int argc, char **argv,
                    const char **id)
{
    if (k->task && k->variant != -1)
        return cli_fail(-1, "%s: --task and --variant cannot be used together", cmd);
    if (argc - optind != 1) {
        cli_fail(-1, "%s: expected one problem ID", cmd);
        cli_usage_error(cmd);
        return -1;
    }
    *id = argv[optind];
    return 0;
}

int cli_pick_getopt(int argc, char **argv, const char *shortopts,
                    const struct option *longopts, cli_pick *k)
{
    int c;
    while ((c = getopt_long(argc, argv, shortopts, longopts, NULL)) != -1) {
        int picked = cli_pick_option(k, c, optarg);
        if (picked < 0)
            return CLI_PICK_BAD;
        if (!picked)
            return c;
    }
    return -1;
}

int cli_pick_method(const tl_problem *p, const char *method, tl_app_origin *o)
{
    o->method = 0;
    if (method)
        return cli_method(p, method, &o->method);
    if (o->task && o->task->method)
        return cli_method(p, o->task->method, &o->method);
    return 0;
}

int cli_pick_values(const tl_problem *p, cli_pick *k, tl_app_origin *o, double *shown)
{
    if (k->task && !(o->task = cli_task(p, k->task)))
        return -1;
    tl_variants v;
    if (cli_pick_method(p, k->method, o) != 0 || cli_variants(p, &v) != 0)
        return -1;
    tl_error err;
    tl_status st;
    if (o->task) {
        k->variant = 0;
        st = tl_app_preset_values(p, o->task, shown, &err);
    } else {
        if (k->variant < 0)
            k->variant = v.count ? 1 : 0;
        st = tl_app_values(p, &v, (size_t)k->variant, shown, &err);
    }
    o->variant = (size_t)k->variant;
    const char *note = k->variant > 0 ? tl_variant_note(&v, (size_t)k->variant) : NULL;
    snprintf(k->note, sizeof k->note, "%s", note ? note : "");
    for (size_t i = 0; st == TL_OK && i < k->nsets; i++)
        st = tl_app_set(p, shown, k->sets[i], &err);
    if (st == TL_OK)
        o->edited = tl_app_is_edited(p, &v, o, shown);
    tl_variants_free(&v);
    return st == TL_OK ? 0 : cli_fail_error(-1, &err);
}
