/* trajlab run: one computation, its summary, and optionally its files. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"
#include "cli/json.h"
#include "io/table.h"

#define MAX_SETS 64

typedef struct run_args {
    const char *id;
    long variant; /* -1: not given */
    const char *sets[MAX_SETS];
    size_t nsets;
    tl_method method;
    const char *out;
    const char *format;
    const char *table;
    int json;
} run_args;

static int run_help(void)
{
    fputs(_("Usage: trajlab run ID [OPTION]...\n"
           "Run problem ID with the values of a variant and the edits given.\n\n"
           "  -v, --variant N        take the values of variant N (default 1, if the\n"
           "                         problem has a variant table)\n"
           "  -s, --set NAME=VALUE   change one parameter (in the units of 'trajlab show')\n"
           "  -m, --method METHOD    accurate (default: Newton, CVODE) or book (the\n"
           "                         book's own iteration or RK4)\n"
           "  -o, --out DIR          write DIR/ID-vN.csv and the figures there\n"
           "  -f, --format FMT       figure format: png (default), svg, pdf\n"
           "  -t, --table FILE       a table input (CSV with a header), for the problems\n"
           "                         that take one (entry2d: a roll program t [s], roll [deg])\n"
           "  -j, --json             print one JSON object instead of the summary\n"
           "  -h, --help             display this help and exit\n"), stdout);
    return 1;
}

static int parse_method(const char *s, tl_method *m)
{
    if (strcmp(s, "accurate") == 0)
        *m = TL_METHOD_ACCURATE;
    else if (strcmp(s, "book") == 0)
        *m = TL_METHOD_BOOK;
    else
        return cli_fail(-1, "--method \"%s\": allowed book, accurate", s);
    return 0;
}

static int parse_run_args(int argc, char **argv, run_args *a)
{
    static const struct option opts[] = {
        {"variant", required_argument, NULL, 'v'}, {"set", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},  {"out", required_argument, NULL, 'o'},
        {"format", required_argument, NULL, 'f'},  {"json", no_argument, NULL, 'j'},
        {"table", required_argument, NULL, 't'},
        {"help", no_argument, NULL, 'h'},          {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    a->variant = -1;
    a->format = "png";
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "v:s:m:o:f:t:jh", opts, NULL)) != -1) {
        switch (c) {
        case 'v':
            if ((a->variant = cli_variant_number(optarg)) < 0)
                return -1;
            break;
        case 's':
            if (a->nsets == MAX_SETS)
                return cli_fail(-1, "--set: at most %d edits", MAX_SETS);
            a->sets[a->nsets++] = optarg;
            break;
        case 'm':
            if (parse_method(optarg, &a->method) != 0)
                return -1;
            break;
        case 'o': a->out = optarg; break;
        case 'f': a->format = optarg; break;
        case 't': a->table = optarg; break;
        case 'j': a->json = 1; break;
        case 'h': return run_help();
        default: cli_usage_error("run"); return -1;
        }
    }
    if (strcmp(a->format, "png") && strcmp(a->format, "svg") && strcmp(a->format, "pdf"))
        return cli_fail(-1, "--format \"%s\": allowed png, svg, pdf", a->format);
    if (argc - optind != 1) {
        cli_fail(-1, "run: expected one problem ID");
        cli_usage_error("run");
        return -1;
    }
    a->id = argv[optind];
    return 0;
}

static void print_value(FILE *f, const tl_summary_item *it, int json)
{
    if (it->kind == TL_VAL_NUMBER)
        json ? json_num(f, it->value / it->scale) : (void)fprintf(f, "%.10g", it->value / it->scale);
    else if (it->kind == TL_VAL_BOOL)
        fputs(it->value != 0.0 ? (json ? "true" : _("yes")) : (json ? "false" : _("no")), f);
    else
        json ? json_str(f, it->text) : (void)fputs(it->text ? _(it->text) : "", f);
}

static void print_text(const tl_problem *p, long n, const tl_result *res,
                       const tl_export_list *files)
{
    if (n)
        printf(_("%s, variant %ld: %s\n"), p->id, n, tl_app_problem_title(p));
    else
        printf(_("%s, default values: %s\n"), p->id, tl_app_problem_title(p));
    if (res->status != TL_OK)
        return;
    if (res->method)
        printf(_("method: %s\n"), _(res->method));
    for (size_t i = 0; i < res->nsummary; i++) {
        const tl_summary_item *it = &res->summary[i];
        fputs("  ", stdout);
        cli_print_padded(_(it->label), 44);
        fputc(' ', stdout);
        print_value(stdout, it, 0);
        printf("%s%s\n", it->kind == TL_VAL_NUMBER && it->unit[0] ? " " : "",
               it->kind == TL_VAL_NUMBER ? _(it->unit) : "");
    }
    for (size_t i = 0; i < files->count; i++)
        printf(_("wrote %s\n"), files->paths[i]);
}

static void print_json(const tl_problem *p, long n, const double *shown,
                       const tl_result *res, const tl_export_list *files)
{
    printf("{\"problem\": ");
    json_str(stdout, p->id);
    printf(", \"variant\": ");
    n ? printf("%ld", n) : printf("null");
    printf(", \"inputs\": {");
    for (size_t k = 0; k < p->nparams; k++) {
        printf("%s", k ? ", " : "");
        json_key(stdout, p->params[k].name);
        printf("{\"value\": ");
        json_num(stdout, shown[k]);
        printf(", \"unit\": ");
        json_str(stdout, p->params[k].unit);
        printf("}");
    }
    printf("}, \"results\": {");
    for (size_t i = 0; i < res->nsummary; i++) {
        const tl_summary_item *it = &res->summary[i];
        printf("%s", i ? ", " : "");
        json_key(stdout, it->name);
        printf("{\"value\": ");
        print_value(stdout, it, 1);
        printf(", \"unit\": ");
        json_str(stdout, it->kind == TL_VAL_NUMBER ? it->unit : "");
        printf("}");
    }
    printf("}, \"status\": ");
    json_str(stdout, res->status == TL_OK ? "ok" : tl_status_name(res->status));
    printf(", \"message\": ");
    json_str(stdout, res->message);
    printf(", \"method\": ");
    json_str(stdout, res->method);
    printf(", \"files\": [");
    for (size_t i = 0; i < files->count; i++) {
        printf("%s", i ? ", " : "");
        json_str(stdout, files->paths[i]);
    }
    printf("]}\n");
}

/* Values from the variant (or defaults), then the edits in order. */
static int build_values(const tl_problem *p, run_args *a, double *shown)
{
    tl_variants v;
    if (cli_variants(p, &v) != 0)
        return -1;
    if (a->variant < 0)
        a->variant = v.count ? 1 : 0;
    tl_error err;
    tl_status st = tl_app_values(p, &v, (size_t)a->variant, shown, &err);
    tl_variants_free(&v);
    for (size_t i = 0; st == TL_OK && i < a->nsets; i++)
        st = tl_app_set(p, shown, a->sets[i], &err);
    if (st != TL_OK)
        return cli_fail_error(-1, &err);
    return 0;
}

static int exit_status(tl_status st)
{
    if (st == TL_OK)
        return EXIT_OK;
    return st == TL_EINVAL ? EXIT_USAGE : EXIT_COMPUTE;
}

int cmd_run(int argc, char **argv)
{
    run_args a;
    int r = parse_run_args(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(a.id);
    double shown[TL_MAX_PARAMS];
    if (!p || build_values(p, &a, shown) != 0)
        return EXIT_USAGE;
    tl_table table = {0};
    tl_run_opts opts = {.method = a.method};
    if (a.table) {
        tl_error err;
        if (tl_app_table_load(p, a.table, &table, &err) != TL_OK)
            return cli_fail_error(EXIT_USAGE, &err);
        opts.table = &table;
    }
    tl_result res;
    tl_result_init(&res);
    tl_status st = tl_problem_run(p, shown, &opts, &res);
    tl_export_list files = {0};
    if (st == TL_OK && a.out) {
        tl_error err;
        tl_app_origin origin = {.variant = (size_t)a.variant, .method = a.method,
                                .edited = a.nsets > 0, .with_table = a.table != NULL};
        st = tl_app_export(p, &res, &origin, shown, a.table ? &table : NULL, a.out,
                           a.format, &files, &err);
        if (st != TL_OK)
            tl_result_fail_error(&res, &err);
    }
    if (a.json)
        print_json(p, a.variant, shown, &res, &files);
    else
        print_text(p, a.variant, &res, &files);
    if (st != TL_OK) {
        char said[TL_MSG_MAX];
        cli_fail(0, "%s", tl_app_say_result(&res, said, sizeof said));
    }
    tl_result_free(&res);
    tl_table_free(&table);
    return exit_status(st);
}
