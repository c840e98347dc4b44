/* trajlab key: the answer key of a lab, every variant: one table (CSV and
 * Markdown) of the quantities a report must contain, and every variant's
 * files and figures beside it. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app-batch.h"
#include "app/app-class.h"
#include "cli/cli.h"

static int key_help(void)
{
    fputs(_("Usage: trajlab key ID [OPTION]...\n"
            "Write the answer key of problem ID: one table of the quantities a report must\n"
            "contain, a row per variant (a problem without variants: a row per task of the\n"
            "book, or the defaults), in the shown units, as ID-key.csv and ID-key.md, and\n"
            "every variant's tables and figures (as 'run --out' names them) beside it.\n\n"
            "  -o, --out DIR          the directory (default trajlab-key)\n"
            "  -m, --method ID        one of the problem's methods (default: its first)\n"
            "  -f, --format FMT       figure format: png (default), svg, pdf\n"
            "  -h, --help             display this help and exit\n\n"
            "Exit status: 0 every row computed, 1 some row could not be computed (its cells\n"
            "are empty and the Markdown says why), 2 usage error.\n"), stdout);
    fputs(_("\n  -c, --csv STYLE        the CSV written (the key's and every variant's):\n"
            "                         portable (default: ',' and a decimal point) or ru\n"
            "                         (';' and decimal commas)\n"
            "Every row is computed in this one process, on all cores.\n"), stdout);
    return 1;
}

typedef struct key_args {
    const char *id, *out, *method, *format;
    int csv_ru; /* --csv ru */
} key_args;

static int parse_key(int argc, char **argv, key_args *a)
{
    static const struct option opts[] = {
        {"out", required_argument, NULL, 'o'},    {"method", required_argument, NULL, 'm'},
        {"format", required_argument, NULL, 'f'}, {"help", no_argument, NULL, 'h'},
        {"csv", required_argument, NULL, 'c'},    {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    a->out = "trajlab-key";
    a->format = "png";
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:m:f:c:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': a->out = optarg; break;
        case 'm': a->method = optarg; break;
        case 'f': a->format = optarg; break;
        case 'c':
            if (cli_csv_style(optarg, &a->csv_ru) != 0)
                return -1;
            break;
        case 'h': return key_help();
        default: cli_usage_error("key"); return -1;
        }
    }
    if (strcmp(a->format, "png") && strcmp(a->format, "svg") && strcmp(a->format, "pdf"))
        return cli_fail(-1, "--format \"%s\": allowed png, svg, pdf", a->format);
    if (!a->out[0])
        return cli_fail(-1, "--out \"\": the directory name is empty (use --out . for the "
                            "current directory)");
    if (argc - optind != 1) {
        cli_fail(-1, "key: expected one problem ID");
        cli_usage_error("key");
        return -1;
    }
    a->id = argv[optind];
    return 0;
}

/* One row of the key: where its values come from (the job's origin and
 * values), its run and its files (the job's results). */
typedef struct key_row {
    tl_batch_job job;
    char label[32];
} key_row;

static int plan_rows(const tl_problem *p, const tl_variants *v, key_row **rows, size_t *n)
{
    *n = v->count ? v->count : p->npresets ? p->npresets : 1;
    if (!(*rows = calloc(*n, sizeof **rows)))
        return cli_fail(-1, "%s", "out of memory");
    for (size_t i = 0; i < *n; i++) {
        key_row *r = &(*rows)[i];
        tl_app_origin *o = &r->job.origin;
        tl_error err;
        tl_status st;
        r->job.p = p;
        if (v->count) {
            o->variant = i + 1;
            snprintf(r->label, sizeof r->label, "%zu", i + 1);
            st = tl_app_values(p, v, i + 1, r->job.shown, &err);
        } else if (p->npresets) {
            o->task = &p->presets[i];
            snprintf(r->label, sizeof r->label, "%s", p->presets[i].id);
            st = tl_app_preset_values(p, &p->presets[i], r->job.shown, &err);
        } else {
            snprintf(r->label, sizeof r->label, "default");
            st = tl_app_values(p, v, 0, r->job.shown, &err);
        }
        if (st != TL_OK)
            return cli_fail_error(-1, &err);
    }
    return 0;
}

/* --method for every row, else a task's own method, else the first. */
static int row_method(const tl_problem *p, const key_args *a, key_row *r)
{
    return cli_pick_method(p, a->method, &r->job.origin);
}

/* What the batch did for row r: its files, or why it has none. -1: the
 * run failed; -2: its files could not be written. */
static int row_outcome(const tl_problem *p, key_row *r)
{
    tl_batch_job *j = &r->job;
    if (j->run_st != TL_OK) {
        char said[TL_MSG_MAX];
        cli_fail(0, _("%s, %s: %s"), p->id, r->label,
                 tl_app_say_result(&j->res, said, sizeof said));
        return -1;
    }
    if (j->export_st != TL_OK) {
        cli_fail_error(0, &j->err);
        return -2;
    }
    for (size_t i = 0; i < j->files->count; i++)
        cli_say_wrote(j->files->paths[i]);
    return 0;
}

/* Every row's run and files, in one process on all cores; each row's
 * outcome said in the order of the rows. */
static int run_rows(const tl_problem *p, const key_args *a, key_row *rows, size_t n,
                    int *failed)
{
    static tl_export_opts eo = {.caption = 1};
    eo.csv_ru = a->csv_ru;
    tl_batch_job *jobs = calloc(n, sizeof *jobs);
    tl_error err;
    if (!jobs)
        return cli_fail(EXIT_COMPUTE, "%s", "out of memory");
    for (size_t i = 0; i < n; i++) {
        rows[i].job.dir = a->out;
        rows[i].job.format = a->format;
        rows[i].job.eo = &eo;
        jobs[i] = rows[i].job;
    }
    int st = EXIT_OK;
    if (tl_batch_run(jobs, n, tl_batch_threads(), &err) != TL_OK)
        st = cli_fail_error(EXIT_COMPUTE, &err);
    for (size_t i = 0; i < n; i++) /* the rows own the results from here */
        rows[i].job = jobs[i];
    free(jobs);
    for (size_t i = 0; st == EXIT_OK && i < n; i++) {
        int rr = row_outcome(p, &rows[i]);
        if (rr == -2)
            st = EXIT_COMPUTE; /* the directory cannot be written: stop */
        *failed |= rr != 0;
    }
    return st;
}

static int write_key(const tl_problem *p, const key_args *a, key_row *rows, size_t n,
                     const char *head)
{
    const char **labels = calloc(n, sizeof *labels);
    const tl_result **res = calloc(n, sizeof *res);
    char base[128], title[512];
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    int st = EXIT_OK;
    if (!labels || !res) {
        free(labels);
        free((void *)res);
        return cli_fail(EXIT_COMPUTE, "%s", "out of memory");
    }
    for (size_t i = 0; i < n; i++)
        labels[i] = rows[i].label, res[i] = &rows[i].job.res;
    snprintf(base, sizeof base, "%s-key%s%s", p->id, a->method ? "-" : "",
             a->method ? m[rows[0].job.origin.method].id : "");
    snprintf(title, sizeof title, _("Answer key: %s (%s), method %s"), tl_app_problem_title(p),
             p->id, a->method || !rows[0].job.origin.task ? m[rows[0].job.origin.method].id
                                                          : _("as each task asks"));
    tl_export_list files = {0};
    tl_error err;
    if (tl_class_key_write_as(p, head, labels, res, n, title, a->out, base, a->csv_ru, &files,
                              &err) != TL_OK)
        st = cli_fail_error(EXIT_COMPUTE, &err);
    for (size_t i = 0; i < files.count; i++)
        cli_say_wrote(files.paths[i]);
    free(labels);
    free((void *)res);
    return st;
}

int cmd_key(int argc, char **argv)
{
    key_args a;
    int r = parse_key(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(a.id);
    tl_variants v;
    if (!p || cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    key_row *rows = NULL;
    size_t n = 0;
    int st = plan_rows(p, &v, &rows, &n) == 0 ? EXIT_OK : EXIT_USAGE;
    const char *head = v.count ? N_("variant") : p->npresets ? N_("task") : N_("values");
    for (size_t i = 0; st == EXIT_OK && i < n; i++)
        if (row_method(p, &a, &rows[i]) != 0)
            st = EXIT_USAGE;
    int failed = 0;
    if (st == EXIT_OK)
        st = run_rows(p, &a, rows, n, &failed);
    if (st == EXIT_OK)
        st = write_key(p, &a, rows, n, head);
    if (st == EXIT_OK && failed)
        st = EXIT_COMPUTE;
    for (size_t i = 0; rows && i < n; i++)
        tl_batch_free(&rows[i].job, 1);
    free(rows);
    tl_variants_free(&v);
    return st;
}
