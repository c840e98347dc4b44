/* trajlab report: a run and its lab report (Markdown and PDF) in a
 * directory (src/app/app-report.c writes it). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "app/app-report.h"
#include "app/app.h"
#include "cli/cli.h"
#include "io/table.h"

#define MAX_SETS 64

typedef struct report_args {
    const char *id;
    long variant; /* -1: not given */
    const char *task;
    const char *student;
    const char *method;
    const char *out;
    const char *table;
    const char *sets[MAX_SETS];
    size_t nsets;
} report_args;

static int report_help(void)
{
    fputs(_("Usage: trajlab report ID --out DIR [OPTION]...\n"
            "Run problem ID and write its lab report: DIR/<base>-report.md with the\n"
            "figures (PNG) beside it and DIR/<base>-report.pdf (A4), in the language\n"
            "of --lang, with the CSV files of the run.\n\n"
            "  -v, --variant N        take the values of variant N (default 1, if the\n"
            "                         problem has a variant table)\n"
            "  -k, --task T           take the values of the book's task T (trajlab tasks)\n"
            "  -n, --student NAME     the student's name for the title block\n"
            "  -s, --set NAME=VALUE   change one parameter (as for 'trajlab run')\n"
            "  -m, --method ID        one of the problem's methods (default: its first)\n"
            "  -t, --table FILE       a table input, as for 'trajlab run'\n"
            "  -o, --out DIR          the directory of the report (required)\n"
            "  -h, --help             display this help and exit\n"), stdout);
    return 1;
}

static int parse_report_args(int argc, char **argv, report_args *a)
{
    static const struct option opts[] = {
        {"variant", required_argument, NULL, 'v'}, {"task", required_argument, NULL, 'k'},
        {"student", required_argument, NULL, 'n'}, {"set", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},  {"out", required_argument, NULL, 'o'},
        {"table", required_argument, NULL, 't'},
        {"help", no_argument, NULL, 'h'},          {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    a->variant = -1;
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "v:k:n:s:m:o:t:h", opts, NULL)) != -1) {
        switch (c) {
        case 'v':
            if ((a->variant = cli_variant_number(optarg)) < 0)
                return -1;
            break;
        case 'k': a->task = optarg; break;
        case 'n': a->student = optarg; break;
        case 's':
            if (a->nsets == MAX_SETS)
                return cli_fail(-1, "--set: at most %d edits", MAX_SETS);
            a->sets[a->nsets++] = optarg;
            break;
        case 'm': a->method = optarg; break;
        case 'o': a->out = optarg; break;
        case 't': a->table = optarg; break;
        case 'h': return report_help();
        default: cli_usage_error("report"); return -1;
        }
    }
    if (argc - optind != 1) {
        cli_fail(-1, "report: expected one problem ID");
        cli_usage_error("report");
        return -1;
    }
    a->id = argv[optind];
    if (!a->out)
        return cli_fail(-1, "report: --out DIR is required (the directory of the report)");
    if (!a->out[0])
        return cli_fail(-1, "--out \"\": the directory name is empty (use --out . for the "
                            "current directory)");
    if (a->task && a->variant >= 0)
        return cli_fail(-1, "report: --task and --variant cannot be used together");
    if (a->table && !a->table[0])
        return cli_fail(-1, "--table \"\": the file name is empty");
    return 0;
}

/* The values of the task or the variant (or the defaults), then the edits. */
static int report_values(const tl_problem *p, report_args *a, tl_app_origin *o, double *shown)
{
    tl_variants v;
    if (cli_variants(p, &v) != 0)
        return -1;
    tl_error err;
    tl_status st;
    if (o->task) {
        a->variant = 0;
        st = tl_app_preset_values(p, o->task, shown, &err);
    } else {
        if (a->variant < 0)
            a->variant = v.count ? 1 : 0;
        st = tl_app_values(p, &v, (size_t)a->variant, shown, &err);
    }
    o->variant = (size_t)a->variant;
    for (size_t i = 0; st == TL_OK && i < a->nsets; i++)
        st = tl_app_set(p, shown, a->sets[i], &err);
    if (st == TL_OK)
        o->edited = tl_app_is_edited(p, &v, o, shown);
    tl_variants_free(&v);
    return st == TL_OK ? 0 : cli_fail_error(-1, &err);
}

static int report_prepare(const tl_problem *p, report_args *a, tl_app_origin *o, double *shown)
{
    if (a->task && !(o->task = cli_task(p, a->task)))
        return -1;
    o->method = 0;
    if (a->method && cli_method(p, a->method, &o->method) != 0)
        return -1;
    if (!a->method && o->task && o->task->method && cli_method(p, o->task->method, &o->method))
        return -1;
    return report_values(p, a, o, shown);
}

int cmd_report(int argc, char **argv)
{
    report_args a;
    int r = parse_report_args(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(a.id);
    double shown[TL_MAX_PARAMS];
    tl_app_origin o = {0};
    if (!p || report_prepare(p, &a, &o, shown) != 0)
        return EXIT_USAGE;
    tl_table table = {0};
    o.with_table = a.table != NULL;
    if (a.table) {
        tl_error err;
        if (tl_app_table_load(p, a.table, &table, &err) != TL_OK)
            return cli_fail_error(EXIT_USAGE, &err);
    }
    tl_run_opts opts = {.method = o.method, .clock = tl_app_clock,
                        .table = a.table ? &table : NULL};
    tl_result res;
    tl_result_init(&res);
    tl_status st = tl_problem_run(p, shown, &opts, &res);
    tl_export_list files = {0};
    if (st == TL_OK) {
        tl_error err;
        tl_report_opts ro = {.student = a.student};
        st = tl_app_report(p, &res, &o, shown, a.table ? &table : NULL, &ro, a.out, &files, &err);
        if (st != TL_OK)
            tl_result_fail_error(&res, &err);
    }
    for (size_t i = 0; i < files.count; i++)
        printf(_("wrote %s\n"), files.paths[i]);
    if (st != TL_OK) {
        char said[TL_MSG_MAX];
        cli_fail(0, "%s", tl_app_say_result(&res, said, sizeof said));
    }
    tl_result_free(&res);
    tl_table_free(&table);
    if (st == TL_OK)
        return EXIT_OK;
    return st == TL_EINVAL ? EXIT_USAGE : EXIT_COMPUTE;
}
