/* trajlab report: a run and its lab report (Markdown and PDF) in a
 * directory (src/app/app-report.c writes it). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "app/app-report.h"
#include "app/app.h"
#include "cli/cli.h"
#include "io/table.h"

typedef struct report_args {
    const char *id;
    cli_pick pick; /* --variant, --task, --method, --set */
    const char *student;
    const char *out;
    const char *table;
    int csv_ru; /* --csv ru */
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
    fputs(_("  -c, --csv STYLE        the CSV written: portable (default: ',' and a decimal\n"
            "                         point) or ru (';' and decimal commas)\n"), stdout);
    return 1;
}

static int parse_report_args(int argc, char **argv, report_args *a)
{
    static const struct option opts[] = {
        {"variant", required_argument, NULL, 'v'}, {"task", required_argument, NULL, 'k'},
        {"student", required_argument, NULL, 'n'}, {"set", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},  {"out", required_argument, NULL, 'o'},
        {"table", required_argument, NULL, 't'},   {"csv", required_argument, NULL, 'c'},
        {"help", no_argument, NULL, 'h'},          {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    cli_pick_init(&a->pick);
    int c;
    optind = 1;
    while ((c = cli_pick_getopt(argc, argv, "v:k:n:s:m:o:t:c:h", opts, &a->pick)) != -1) {
        switch (c) {
        case CLI_PICK_BAD: return -1;
        case 'n': a->student = optarg; break;
        case 'o': a->out = optarg; break;
        case 't': a->table = optarg; break;
        case 'c':
            if (cli_csv_style(optarg, &a->csv_ru) != 0)
                return -1;
            break;
        case 'h': return report_help();
        default: cli_usage_error("report"); return -1;
        }
    }
    if (cli_pick_finish(&a->pick, "report", argc, argv, &a->id) != 0)
        return -1;
    if (!a->out)
        return cli_fail(-1, "report: --out DIR is required (the directory of the report)");
    if (!a->out[0])
        return cli_fail(-1, "--out \"\": the directory name is empty (use --out . for the "
                            "current directory)");
    if (a->table && !a->table[0])
        return cli_fail(-1, "--table \"\": the file name is empty");
    return 0;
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
    if (!p || cli_pick_values(p, &a.pick, &o, shown) != 0)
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
        tl_report_opts ro = {.student = a.student, .csv_ru = a.csv_ru};
        st = tl_app_report(p, &res, &o, shown, a.table ? &table : NULL, &ro, a.out, &files, &err);
        if (st != TL_OK)
            tl_result_fail_error(&res, &err);
    }
    for (size_t i = 0; i < files.count; i++)
        cli_say_wrote(files.paths[i]);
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
