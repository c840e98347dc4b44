/* trajlab list, variants, show, tasks: what there is and with which values. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"
#include "cli/json.h"
#include "io/values.h"

/* The options of the information commands. */
typedef struct info_opts {
    int json;
    long variant;     /* -1: not given */
    const char *task; /* --task T, or NULL */
} info_opts;

/* Parses [--json] [--variant N] [--task T] and the positional ID
 * (want_id: 1 required, 2 optional); shared by the information commands.
 * Returns 1 after --help, -1 on a usage error. */
static int info_args(int argc, char **argv, const char *cmd, int want_id, info_opts *o,
                     const char **id, int takes_variant, int takes_task)
{
    static const struct option opts[] = {
        {"json", no_argument, NULL, 'j'},
        {"variant", required_argument, NULL, 'v'},
        {"task", required_argument, NULL, 'k'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "jv:k:h", opts, NULL)) != -1) {
        switch (c) {
        case 'j': o->json = 1; break;
        case 'v':
            if (!takes_variant) {
                cli_fail(EXIT_USAGE, "%s: --variant is not an option of this command", cmd);
                return -1;
            }
            if ((o->variant = cli_variant_number(optarg)) < 0)
                return -1;
            break;
        case 'k':
            if (!takes_task) {
                cli_fail(EXIT_USAGE, "%s: --task is not an option of this command", cmd);
                return -1;
            }
            o->task = optarg;
            break;
        case 'h':
            printf(_("Usage: trajlab %s%s [--json]%s%s\n"), cmd,
                   want_id == 1 ? " ID" : want_id == 2 ? " [ID]" : "",
                   takes_variant ? " [--variant N]" : "", takes_task ? " [--task T]" : "");
            return 1;
        default: cli_usage_error(cmd); return -1;
        }
    }
    int rest = argc - optind;
    if (want_id == 2 ? rest > 1 : rest != want_id) {
        if (want_id)
            cli_fail(EXIT_USAGE, "%s: expected one problem ID", cmd);
        else
            cli_fail(EXIT_USAGE, "%s: no arguments expected", cmd);
        cli_usage_error(cmd);
        return -1;
    }
    if (o->task && o->variant >= 0) {
        cli_fail(EXIT_USAGE, "%s: --task and --variant cannot be used together", cmd);
        return -1;
    }
    if (id)
        *id = rest ? argv[optind] : NULL;
    return 0;
}

int cmd_list(int argc, char **argv)
{
    info_opts o = {0, -1, NULL};
    int r = info_args(argc, argv, "list", 0, &o, NULL, 0, 0), json = o.json;
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    int iw = 12, sw = 8; /* the columns as wide as the longest id, section */
    for (size_t i = 0; i < n; i++) {
        iw = (int)strlen(all[i]->id) > iw ? (int)strlen(all[i]->id) : iw;
        sw = (int)strlen(all[i]->section) > sw ? (int)strlen(all[i]->section) : sw;
    }
    if (json)
        fputc('[', stdout);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        if (!json) {
            printf("%-*s %-*s %-4s %s\n", iw, p->id, sw, p->section, p->kind,
                   tl_app_problem_title(p));
            continue;
        }
        fputs(i ? ",\n {" : "{", stdout);
        json_key(stdout, "id"), json_str(stdout, p->id), fputs(", ", stdout);
        json_key(stdout, "chapter"), printf("%d, ", p->chapter);
        json_key(stdout, "section"), json_str(stdout, p->section), fputs(", ", stdout);
        json_key(stdout, "kind"), json_str(stdout, p->kind), fputs(", ", stdout);
        json_key(stdout, "title"), json_str(stdout, p->title), fputs(", ", stdout);
        json_key(stdout, "title_ru"), json_str(stdout, p->title_ru), fputs(", ", stdout);
        json_key(stdout, "variants");
        p->variant_file ? json_str(stdout, p->variant_file) : (void)fputs("null", stdout);
        fputc('}', stdout);
    }
    if (json)
        fputs("]\n", stdout);
    return EXIT_OK;
}

/* The variants as a table, each column as wide as its widest cell. */
static void print_variants_text(const tl_problem *p, const tl_variants *v)
{
    int w[TL_MAX_PARAMS];
    char text[128];
    for (size_t k = 0; k < p->nparams && k < TL_MAX_PARAMS; k++) {
        w[k] = (int)strlen(p->params[k].name);
        for (size_t i = 1; i <= v->count && p->params[k].column; i++) {
            int n = (int)strlen(tl_app_cell_text(p, tl_variant_row(v, i), k, text, sizeof text));
            w[k] = n > w[k] ? n : w[k];
        }
        w[k] = w[k] > 10 ? w[k] : 10;
    }
    printf("%-7s", _("variant"));
    for (size_t k = 0; k < p->nparams && k < TL_MAX_PARAMS; k++)
        if (p->params[k].column)
            printf(" %*s", w[k], p->params[k].name);
    if (v->notes)
        printf("  %s", _("provenance (reconstructed cells)"));
    fputc('\n', stdout);
    for (size_t i = 1; i <= v->count; i++) {
        const double *row = tl_variant_row(v, i);
        printf("%-7zu", i);
        for (size_t k = 0; k < p->nparams && k < TL_MAX_PARAMS; k++)
            if (p->params[k].column)
                printf(" %*s", w[k], tl_app_cell_text(p, row, k, text, sizeof text));
        if (v->notes)
            printf("  %s", tl_variant_note(v, i));
        fputc('\n', stdout);
    }
}

static void print_variants_json(const tl_problem *p, const tl_variants *v)
{
    fputc('[', stdout);
    for (size_t i = 1; i <= v->count; i++) {
        const double *row = tl_variant_row(v, i);
        printf("%s{\"variant\": %zu", i > 1 ? ",\n " : "", i);
        for (size_t k = 0; k < p->nparams; k++) {
            if (!p->params[k].column)
                continue;
            fputs(", ", stdout);
            json_key(stdout, p->params[k].name);
            cli_json_value(stdout, p, row, k);
        }
        if (v->notes) {
            fputs(", \"provenance\": ", stdout);
            json_str(stdout, tl_variant_note(v, i));
        }
        fputc('}', stdout);
    }
    fputs("]\n", stdout);
}

int cmd_variants(int argc, char **argv)
{
    info_opts o = {0, -1, NULL};
    const char *id;
    int r = info_args(argc, argv, "variants", 1, &o, &id, 0, 0);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(id);
    tl_variants v;
    if (!p || cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    if (v.count == 0)
        o.json ? (void)printf("[]\n") : (void)printf(_("%s has no variant table\n"), p->id);
    else if (o.json)
        print_variants_json(p, &v);
    else
        print_variants_text(p, &v);
    tl_variants_free(&v);
    return EXIT_OK;
}

/* What parameter d takes, after its label: the range of a number, the
 * options of a choice (one a line, with their labels), on/off. */
static void show_kind_text(const tl_param_def *d)
{
    char range[128];
    switch (tl_param_kind_of(d)) {
    case TL_PK_CHOICE:
        printf(" %s (%s)\n", _(d->label), _("one of:"));
        for (size_t i = 0; i < d->noptions; i++)
            printf("      %-10s = %-4.10g %s\n", d->options[i].name, d->options[i].value,
                   _(d->options[i].label));
        break;
    case TL_PK_SWITCH: printf(" %s (%s)\n", _(d->label), _("on or off")); break;
    case TL_PK_INTERVAL:
        tl_app_range_text(d, range, sizeof range);
        printf(" %s (%s; %s)\n", _(d->label), _("an interval LO..HI or one value"), range);
        break;
    default:
        tl_app_range_text(d, range, sizeof range);
        printf(" %s (%s)\n", _(d->label), range);
        break;
    }
}

/* Terminal cells of s as cli_print_padded counts them: one a character. */
static int text_cells(const char *s)
{
    int n = 0;
    for (const unsigned char *c = (const unsigned char *)s; *c; c++)
        n += (*c & 0xC0) != 0x80;
    return n;
}

/* The header of show and run: where the values came from. */
static void show_origin_text(long n, const tl_preset *task, const char *note)
{
    if (task)
        printf(_("Task %s: %s\n%s\n\n"), task->id, _(task->title), _(task->statement));
    else if (n && note && note[0])
        printf(_("Variant %ld: %s (the book's table is damaged: this row is partly "
                 "reconstructed)\n\n"), n, note);
    else if (n)
        printf(_("Variant %ld.\n\n"), n);
    else
        printf("%s", _("Default values.\n\n"));
}

static void show_text(const tl_problem *p, long n, const tl_preset *task, const char *note,
                      const double *shown)
{
    printf(_("%s (section %s, %s): %s\n%s\n"), p->id, p->section, _(p->kind),
           tl_app_problem_title(p), _(p->about));
    show_origin_text(n, task, note);
    /* each column as wide as its widest entry (names, values, units in
     * the user's language: "kJ/kg", "кг/м³"), so that the labels line up */
    int w = 8, vw = 12, uw = 4;
    for (size_t k = 0; k < p->nparams; k++) {
        char text[128];
        int nw = text_cells(p->params[k].name);
        int v = text_cells(tl_app_value_text(p, shown, k, text, sizeof text));
        int u = text_cells(_(p->params[k].unit));
        w = nw > w ? nw : w;
        vw = v > vw ? v : vw;
        uw = u > uw ? u : uw;
    }
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        char text[128];
        if (d->kind == TL_PK_INTERVAL_END)
            continue; /* shown with its interval */
        printf("  %-*s ", w, d->name);
        cli_print_padded(tl_app_value_text(p, shown, k, text, sizeof text), vw);
        fputc(' ', stdout);
        cli_print_padded(_(d->unit), uw);
        show_kind_text(d);
    }
    if (p->table_about)
        printf(_("\nTable input (run --table FILE): %s\n"), _(p->table_about));
}

static void show_json_kind(const tl_param_def *d)
{
    printf(", \"kind\": ");
    json_str(stdout, tl_value_kind_name(d));
    if (tl_param_kind_of(d) != TL_PK_CHOICE)
        return;
    printf(", \"options\": [");
    for (size_t i = 0; i < d->noptions; i++) {
        printf("%s{\"name\": ", i ? ", " : "");
        json_str(stdout, d->options[i].name);
        printf(", \"label\": ");
        json_str(stdout, d->options[i].label);
        printf(", \"value\": ");
        json_num(stdout, d->options[i].value);
        printf("}");
    }
    printf("]");
}

static void show_json(const tl_problem *p, long n, const tl_preset *task, const char *note,
                      const double *shown)
{
    printf("{\"problem\": ");
    json_str(stdout, p->id);
    printf(", \"variant\": ");
    n ? printf("%ld", n) : printf("null");
    if (note && note[0]) {
        printf(", \"provenance\": ");
        json_str(stdout, note);
    }
    printf(", \"task\": ");
    task ? json_str(stdout, task->id) : (void)printf("null");
    printf(", \"parameters\": {");
    int first = 1;
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        if (d->kind == TL_PK_INTERVAL_END)
            continue; /* the interval's [lo, hi] holds it */
        printf("%s", first ? "" : ", ");
        first = 0;
        json_key(stdout, d->name);
        printf("{\"value\": ");
        cli_json_value(stdout, p, shown, k);
        printf(", \"unit\": ");
        json_str(stdout, d->unit);
        printf(", \"label\": ");
        json_str(stdout, d->label);
        printf(", \"min\": ");
        json_num(stdout, d->min);
        printf(", \"max\": ");
        json_num(stdout, d->max);
        show_json_kind(d);
        printf("}");
    }
    printf("}}\n");
}

int cmd_show(int argc, char **argv)
{
    info_opts o = {0, -1, NULL};
    const char *id;
    int r = info_args(argc, argv, "show", 1, &o, &id, 1, 1);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(id);
    const tl_preset *task = NULL;
    if (!p || (o.task && !(task = cli_task(p, o.task))))
        return EXIT_USAGE;
    tl_variants v;
    if (cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    long n = o.variant;
    if (n < 0)
        n = v.count && !task ? 1 : 0;
    double shown[TL_MAX_PARAMS];
    tl_error err;
    int st = EXIT_OK;
    tl_status got = task ? tl_app_preset_values(p, task, shown, &err)
                         : tl_app_values(p, &v, (size_t)n, shown, &err);
    if (got != TL_OK)
        st = cli_fail_error(EXIT_USAGE, &err);
    else if (o.json)
        show_json(p, n, task, n > 0 ? tl_variant_note(&v, (size_t)n) : NULL, shown);
    else
        show_text(p, n, task, n > 0 ? tl_variant_note(&v, (size_t)n) : NULL, shown);
    tl_variants_free(&v);
    return st;
}

/* ---- trajlab tasks [ID] ------------------------------------------------ */

typedef struct task_ref {
    const tl_problem *p;
    const tl_preset *t;
    size_t order; /* registry order, for ties */
} task_ref;

/* Task numbers compare part by part as numbers: 1.2 < 1.10 < 2.1. */
static int task_cmp(const void *a, const void *b)
{
    const task_ref *x = a, *y = b;
    const char *s = x->t->id, *u = y->t->id;
    while (*s || *u) {
        char *es, *eu;
        unsigned long ns = strtoul(s, &es, 10), nu = strtoul(u, &eu, 10);
        if (ns != nu)
            return ns < nu ? -1 : 1;
        if (es == s || eu == u) {
            int c = strcmp(s, u);
            if (c)
                return c;
            break;
        }
        s = *es == '.' ? es + 1 : es;
        u = *eu == '.' ? eu + 1 : eu;
    }
    return (x->order > y->order) - (x->order < y->order);
}

/* Every task preset of the registry (or of one problem), in task order;
 * the caller frees. NULL with *count 0 when there is none. */
static task_ref *collect_tasks(const tl_problem *only, size_t *count)
{
    size_t n, total = 0;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++)
        if (!only || all[i] == only)
            total += all[i]->npresets;
    *count = 0;
    if (total == 0)
        return NULL;
    task_ref *r = malloc(total * sizeof *r);
    if (!r)
        return NULL;
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; (!only || all[i] == only) && k < all[i]->npresets; k++) {
            r[*count] = (task_ref){all[i], &all[i]->presets[k], *count};
            ++*count;
        }
    qsort(r, *count, sizeof *r, task_cmp);
    return r;
}

static void task_json(const task_ref *r, int first)
{
    const tl_preset *t = r->t;
    fputs(first ? "{" : ",\n {", stdout);
    json_key(stdout, "task"), json_str(stdout, t->id), fputs(", ", stdout);
    json_key(stdout, "problem"), json_str(stdout, r->p->id), fputs(", ", stdout);
    json_key(stdout, "section"), json_str(stdout, r->p->section), fputs(", ", stdout);
    json_key(stdout, "title"), json_str(stdout, t->title), fputs(", ", stdout);
    json_key(stdout, "statement"), json_str(stdout, t->statement), fputs(", ", stdout);
    json_key(stdout, "values"), json_str(stdout, t->values), fputs(", ", stdout);
    json_key(stdout, "method");
    t->method ? json_str(stdout, t->method) : (void)fputs("null", stdout);
    fputc('}', stdout);
}

/* Each line of text, indented by two spaces. */
static void print_indented(const char *text)
{
    while (*text) {
        size_t n = strcspn(text, "\n");
        printf("  %.*s\n", (int)n, text);
        text += n + (text[n] == '\n');
    }
}

/* One task with its statement, for `trajlab tasks ID`. */
static void task_text_long(const task_ref *r)
{
    const tl_preset *t = r->t;
    printf(_("Task %s: %s\n"), t->id, _(t->title));
    print_indented(_(t->statement));
    if (t->values && t->values[0])
        printf(_("  values: %s\n"), t->values);
    if (t->method)
        printf(_("  method: %s\n"), t->method);
    printf(_("  run: trajlab run %s --task %s\n\n"), r->p->id, t->id);
}

int cmd_tasks(int argc, char **argv)
{
    info_opts o = {0, -1, NULL};
    const char *id = NULL;
    int r = info_args(argc, argv, "tasks", 2, &o, &id, 0, 0);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = NULL;
    if (id && !(p = cli_problem(id)))
        return EXIT_USAGE;
    size_t n;
    task_ref *all = collect_tasks(p, &n);
    if (o.json)
        fputc('[', stdout);
    else if (n == 0 && p)
        printf(_("%s serves none of the book's tasks\n"), p->id);
    for (size_t i = 0; i < n; i++) {
        if (o.json)
            task_json(&all[i], i == 0);
        else if (p)
            task_text_long(&all[i]);
        else
            printf("%-6s %-12s %s\n", all[i].t->id, all[i].p->id, _(all[i].t->title));
    }
    if (o.json)
        fputs("]\n", stdout);
    free(all);
    return EXIT_OK;
}
