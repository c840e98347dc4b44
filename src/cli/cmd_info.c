/* trajlab list, variants, show: what there is and with which values. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"
#include "cli/json.h"

/* Parses [--json] and one optional positional argument; shared by the
 * information commands. Returns -1 on a usage error. */
static int info_args(int argc, char **argv, const char *cmd, int want_id, int *json,
                     const char **id, long *variant)
{
    static const struct option opts[] = {
        {"json", no_argument, NULL, 'j'},
        {"variant", required_argument, NULL, 'v'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    int c;
    *json = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, "jv:h", opts, NULL)) != -1) {
        switch (c) {
        case 'j': *json = 1; break;
        case 'v':
            if (!variant) {
                cli_fail(EXIT_USAGE, "%s: --variant is not an option of this command", cmd);
                return -1;
            }
            if ((*variant = cli_variant_number(optarg)) < 0)
                return -1;
            break;
        case 'h':
            printf(_("Usage: trajlab %s%s [--json]%s\n"), cmd, want_id ? " ID" : "",
                   variant ? " [--variant N]" : "");
            return 1;
        default: cli_usage_error(cmd); return -1;
        }
    }
    int rest = argc - optind;
    if (rest != (want_id ? 1 : 0)) {
        if (want_id)
            cli_fail(EXIT_USAGE, "%s: expected one problem ID", cmd);
        else
            cli_fail(EXIT_USAGE, "%s: no arguments expected", cmd);
        cli_usage_error(cmd);
        return -1;
    }
    if (want_id)
        *id = argv[optind];
    return 0;
}

int cmd_list(int argc, char **argv)
{
    int json, r = info_args(argc, argv, "list", 0, &json, NULL, NULL);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    if (json)
        fputc('[', stdout);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        if (!json) {
            printf("%-12s %-8s %-4s %s\n", p->id, p->section, p->kind,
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

static void print_variants_text(const tl_problem *p, const tl_variants *v)
{
    printf("%-7s", _("variant"));
    for (size_t k = 0; k < p->nparams; k++)
        if (p->params[k].column)
            printf(" %10s", p->params[k].name);
    fputc('\n', stdout);
    for (size_t i = 1; i <= v->count; i++) {
        const double *row = tl_variant_row(v, i);
        printf("%-7zu", i);
        for (size_t k = 0; k < p->nparams; k++)
            if (p->params[k].column)
                printf(" %10.6g", row[k]);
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
            json_num(stdout, row[k]);
        }
        fputc('}', stdout);
    }
    fputs("]\n", stdout);
}

int cmd_variants(int argc, char **argv)
{
    int json;
    const char *id;
    int r = info_args(argc, argv, "variants", 1, &json, &id, NULL);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(id);
    tl_variants v;
    if (!p || cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    if (v.count == 0)
        json ? (void)printf("[]\n") : (void)printf(_("%s has no variant table\n"), p->id);
    else if (json)
        print_variants_json(p, &v);
    else
        print_variants_text(p, &v);
    tl_variants_free(&v);
    return EXIT_OK;
}

static void show_text(const tl_problem *p, long n, const double *shown)
{
    printf(_("%s (section %s, %s): %s\n%s\n"), p->id, p->section, _(p->kind),
           tl_app_problem_title(p), _(p->about));
    n ? (void)printf(_("Variant %ld.\n\n"), n) : (void)printf("%s", _("Default values.\n\n"));
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        char range[128];
        tl_app_range_text(d, range, sizeof range);
        printf("  %-8s %-12.10g ", d->name, shown[k]);
        cli_print_padded(_(d->unit), 4);
        printf(" %s (%s)\n", _(d->label), range);
    }
    if (p->table_about)
        printf(_("\nTable input (run --table FILE): %s\n"), _(p->table_about));
}

static void show_json(const tl_problem *p, long n, const double *shown)
{
    printf("{\"problem\": ");
    json_str(stdout, p->id);
    printf(", \"variant\": ");
    n ? printf("%ld", n) : printf("null");
    printf(", \"parameters\": {");
    for (size_t k = 0; k < p->nparams; k++) {
        const tl_param_def *d = &p->params[k];
        printf("%s", k ? ", " : "");
        json_key(stdout, d->name);
        printf("{\"value\": ");
        json_num(stdout, shown[k]);
        printf(", \"unit\": ");
        json_str(stdout, d->unit);
        printf(", \"label\": ");
        json_str(stdout, d->label);
        printf(", \"min\": ");
        json_num(stdout, d->min);
        printf(", \"max\": ");
        json_num(stdout, d->max);
        printf("}");
    }
    printf("}}\n");
}

int cmd_show(int argc, char **argv)
{
    int json;
    const char *id;
    long n = -1;
    int r = info_args(argc, argv, "show", 1, &json, &id, &n);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(id);
    tl_variants v;
    if (!p || cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    if (n < 0)
        n = v.count ? 1 : 0;
    double shown[TL_MAX_PARAMS];
    tl_error err;
    int st = EXIT_OK;
    if (tl_app_values(p, &v, (size_t)n, shown, &err) != TL_OK)
        st = cli_fail_error(EXIT_USAGE, &err);
    else if (json)
        show_json(p, n, shown);
    else
        show_text(p, n, shown);
    tl_variants_free(&v);
    return st;
}
