/* trajlab run: one computation, its summary, and optionally its files. */
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/app.h"
#include "app/app-batch.h"
#include "app/app-class.h"
#include "app/app-record.h"
#include "app/app-path.h"
#include "cli/cli.h"
#include "cli/json.h"
#include "io/safetext.h"
#include "cli/run_figures.h"
#include "io/table.h"

/* long options without a short one */
enum { RUN_OPT_CAPTION = 0x1401 }; /* clear of run_figures.h's 0x13xx */

typedef struct run_args {
    const char *id;
    cli_pick pick; /* --variant, --task, --method, --set */
    const char *out;
    const char *format;
    const char *table;
    int json;
    int series;
    int iterations; /* --iterations: each iterate on stderr as it comes */
    int preview;    /* --preview: the figures as text after the summary */
    tl_export_opts eo; /* what --out writes besides the defaults */
    runf_overlay ov;   /* --compare-method, --overlay-variant: a second run */
    const char *record; /* --record FILE */
    char out_buf[4096], table_buf[4096]; /* --out, --table with "~" expanded */
} run_args;

static int run_help(void)
{
    fputs(_("Usage: trajlab run ID [OPTION]...\n"
           "Run problem ID with the values of a variant or a task and the edits given.\n\n"
           "  -v, --variant N        take the values of variant N (default 1, if the\n"
           "                         problem has a variant table)\n"
           "  -k, --task T           take the values of the book's task T (trajlab tasks)\n"
           "  -s, --set NAME=VALUE   change one parameter (in the units of 'trajlab show';\n"
           "                         a choice by name, a switch on/off, an interval LO..HI)\n"
           "  -m, --method ID        one of the problem's methods (default: its first;\n"
           "                         accurate or book for most)\n"
           "  -o, --out DIR          write DIR/ID-vN.csv (every series), the summary,\n"
           "                         the values and the figures there\n"
           "  -f, --format FMT       figure format: png (default), svg, pdf\n"
           "      --figures LIST     write only these figures: ids separated by commas\n"
           "                         (map,load; a wrong id gets the list)\n"
           "      --dpi N            PNG resolution, 50 to 600 dots per inch (default 150)\n"
           "      --size WxH         PNG size in pixels, 200 to 6000 each (default: 170 x\n"
           "                         110 mm at the resolution)\n"
           "      --compare-method   run the problem's other method too and draw both on\n"
           "                         the same axes (ID-vN-FIG-vs-METHOD.png)\n"
           "      --overlay-variant M  run variant M too (with the same edits) and draw it\n"
           "                         beside variant N on the same axes (ID-vN-FIG-vs-vM.png)\n"
           "      --caption          with --out: the figures' titles say the variant or\n"
           "                         task and the values changed from it\n"
           "  -t, --table FILE       a table input (CSV with a header), for the problems\n"
           "                         that take one (entry2d, entry: a roll program t [s],\n"
           "                         roll [deg])\n"
           "  -j, --json             print one JSON object instead of the summary\n"
           "  -S, --series           with --json: every series and the iteration history\n"
           "  -r, --record FILE      write a record of the run (version, values, method,\n"
           "                         results, the SHA-256 of the files): trajlab replay\n"
           "  -c, --csv STYLE        the CSV written: portable (default: ',' and a decimal\n"
           "                         point) or ru (';' and decimal commas)\n"
           "  -i, --iterations       print each iterate of an optimisation on stderr as it\n"
           "                         comes (Ctrl-C stops the iterations and keeps the best)\n"
           "  -h, --help             display this help and exit\n"), stdout);
    /* issue 13's figure options: their own entry, so that the catalogue's
       translation of the block above stays as it is */
    fputs(_("      --preview          after the summary, draw the figures in the terminal\n"
            "                         (braille, ASCII under a non-UTF-8 locale; sized to\n"
            "                         COLUMNS and LINES, else 80 x 24)\n"
            "      --mono             with --out: figures in black line styles (dashes,\n"
            "                         markers) that survive black-and-white printing\n"),
          stdout);
    /* issue 15's batch: its own entry too */
    fputs(_("  -v all, --variant all  run every variant in one process, on all cores:\n"
            "                         with --out DIR, variant N's files go into DIR/vNN/\n"
            "                         (as 'run --variant N --out DIR/vNN' writes them) and\n"
            "                         a table of every variant's results into\n"
            "                         DIR/ID-variants.csv and .md\n"), stdout);
    return 1;
}

/* --variant all: the options that make one run's files or text only */
static int run_all_check(const run_args *a)
{
    if (a->pick.variant != CLI_VARIANT_ALL)
        return 0;
    const char *bad = a->json ? "--json" : a->record ? "--record" : a->preview ? "--preview"
                      : a->ov.compare ? "--compare-method"
                      : a->ov.variant ? "--overlay-variant" : a->iterations ? "--iterations"
                                                                            : NULL;
    if (bad)
        return cli_fail(-1, "run: --variant all does not go with %s (it is one run's)", bad);
    return 0;
}

static int parse_run_args(int argc, char **argv, run_args *a)
{
    static const struct option opts[] = {
        {"variant", required_argument, NULL, 'v'}, {"set", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},  {"out", required_argument, NULL, 'o'},
        {"format", required_argument, NULL, 'f'},  {"json", no_argument, NULL, 'j'},
        {"table", required_argument, NULL, 't'},   {"task", required_argument, NULL, 'k'},
        {"series", no_argument, NULL, 'S'},        {"iterations", no_argument, NULL, 'i'},
        {"help", no_argument, NULL, 'h'},          {"preview", no_argument, NULL, 'P'},
        {"mono", no_argument, NULL, 'M'},
        {"record", required_argument, NULL, 'r'}, {"csv", required_argument, NULL, 'c'},
        RUNF_LONGOPTS,
        {"caption", no_argument, NULL, RUN_OPT_CAPTION},
        {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    cli_pick_init(&a->pick);
    a->pick.allow_all = 1;
    a->format = "png";
    int c;
    optind = 1;
    while ((c = cli_pick_getopt(argc, argv, "v:s:m:o:f:t:k:r:c:jSih", opts, &a->pick)) != -1) {
        switch (c) {
        case CLI_PICK_BAD: return -1;
        case 'o': a->out = optarg; break;
        case 'f': a->format = optarg; break;
        case 't': a->table = optarg; break;
        case 'j': a->json = 1; break;
        case 'S': a->series = 1; break;
        case 'i': a->iterations = 1; break;
        case 'P': a->preview = 1; break;
        case 'M': a->eo.mono = 1; break;
        case 'r': a->record = optarg; break;
        case 'c':
            if (cli_csv_style(optarg, &a->eo.csv_ru) != 0)
                return -1;
            break;
        case RUN_OPT_CAPTION: a->eo.caption = 1; break;
        case 'h': return run_help();
        case RUNF_FIGURES: case RUNF_DPI: case RUNF_SIZE: case RUNF_COMPARE: case RUNF_OVERLAY:
            if (runf_option(c, optarg, &a->eo, &a->ov) != 0)
                return -1;
            break;
        default: cli_usage_error("run"); return -1;
        }
    }
    if (strcmp(a->format, "png") && strcmp(a->format, "svg") && strcmp(a->format, "pdf"))
        return cli_fail(-1, "--format \"%s\": allowed png, svg, pdf", a->format);
    if (a->out && !a->out[0])
        return cli_fail(-1, "--out \"\": the directory name is empty (use --out . for the "
                            "current directory)");
    if (a->record && !a->record[0])
        return cli_fail(-1, "--record \"\": the file name is empty");
    if (a->table && !a->table[0])
        return cli_fail(-1, "--table \"\": the file name is empty");
    tl_error err;
    if (a->out && tl_app_expand_home(a->out, a->out_buf, sizeof a->out_buf, &err) != TL_OK)
        return cli_fail_error(-1, &err);
    if (a->table && tl_app_expand_home(a->table, a->table_buf, sizeof a->table_buf, &err) != TL_OK)
        return cli_fail_error(-1, &err);
    a->out = a->out ? a->out_buf : NULL;
    a->table = a->table ? a->table_buf : NULL;
    if (a->series && !a->json)
        return cli_fail(-1, "run: --series goes with --json");
    if (a->preview && a->json)
        return cli_fail(-1, "run: --preview does not go with --json (it draws text)");
    if (a->eo.mono && !a->out)
        return cli_fail(-1, "run: --mono goes with --out (it changes the figure files)");
    if (runf_check_args(&a->eo, &a->ov, a->out, a->format) != 0)
        return -1;
    if (cli_pick_finish(&a->pick, "run", argc, argv, &a->id) != 0)
        return -1;
    return run_all_check(a);
}

static void print_value(FILE *f, const tl_summary_item *it, int json)
{
    if (!it->set)
        json ? (void)fputs("null", f) : (void)fputs(_("not computed"), f);
    else if (it->kind == TL_VAL_NUMBER)
        json ? json_num(f, it->value / it->scale) : (void)fprintf(f, "%.10g", it->value / it->scale);
    else if (it->kind == TL_VAL_BOOL)
        fputs(it->value != 0.0 ? (json ? "true" : _("yes")) : (json ? "false" : _("no")), f);
    else
        json ? json_str(f, it->text) : (void)fputs(it->text ? _(it->text) : "", f);
}

/* What a run was made with: the problem, where its values came from, the
 * method. */
typedef struct run_ctx {
    const tl_problem *p;
    tl_app_origin origin;
    const double *shown;
    int series;
    const char *note; /* the variant's provenance, "" if none */
    const char *record; /* the record written (--record), or NULL */
    double compute_s;   /* CPU time of tl_problem_run, s (this thread) */
} run_ctx;

/* CPU time of the calling thread, s: the run's compute time, measured
 * here at the edge (the engine has no clock). */
static double thread_cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "stats": the compute time and the work the engine counted. */
static void print_stats_json(const run_ctx *rc, const tl_result *res)
{
    const tl_run_stats *s = &res->stats;
    printf(", \"stats\": {\"compute_s\": ");
    json_num(stdout, rc->compute_s);
    if (s->have)
        printf(", \"steps\": %ld, \"rhs_evals\": %ld, \"event_evals\": %ld", s->steps,
               s->rhs_evals, s->event_evals);
    if (s->have && s->model_evals > 0)
        printf(", \"model_evals\": %ld", s->model_evals);
    printf("}");
}

static void print_text(const run_ctx *rc, const tl_result *res, const tl_export_list *files)
{
    const tl_problem *p = rc->p;
    const tl_app_origin *o = &rc->origin;
    if (o->task)
        printf(_("%s, task %s: %s\n"), p->id, o->task->id, _(o->task->title));
    else if (o->variant)
        printf(_("%s, variant %zu: %s\n"), p->id, o->variant, tl_app_problem_title(p));
    else
        printf(_("%s, default values: %s\n"), p->id, tl_app_problem_title(p));
    if (o->variant && rc->note && rc->note[0])
        printf(_("Variant %ld: %s (the book's table is damaged: this row is partly "
                 "reconstructed)\n"), (long)o->variant, rc->note);
    if (res->status != TL_OK)
        return;
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    /* the run's own account of its method says more than the list's label
       (the tolerance, the step) */
    const char *how = res->method ? _(res->method) : _(m[o->method].label);
    if (p->nmethods > 1) /* a choice was made: say which */
        printf(_("method: %s, %s\n"), m[o->method].id, how);
    else
        printf(_("method: %s\n"), how);
    if (res->interrupted) {
        char said[TL_MSG_MAX];
        printf("%s\n", tl_app_say_interrupted(res, said, sizeof said));
    }
    if (res->message[0]) { /* a successful run's note: how it converged, what it missed */
        char said[TL_MSG_MAX];
        printf(_("note: %s\n"), tl_app_say_result(res, said, sizeof said));
    }
    for (size_t i = 0; i < res->nsummary; i++) {
        const tl_summary_item *it = &res->summary[i];
        int unit = it->set && it->kind == TL_VAL_NUMBER && it->unit[0];
        fputs("  ", stdout);
        cli_print_padded(_(it->label), 44);
        fputc(' ', stdout);
        print_value(stdout, it, 0);
        printf("%s%s\n", unit ? " " : "", unit ? _(it->unit) : "");
    }
    for (size_t i = 0; i < files->count; i++)
        cli_say_wrote(files->paths[i]);
}

/* {"name": ..., "label": ..., "columns": [{"name", "unit"}], "rows": [[...]]}
 * in shown units. */
static void print_series_json(const tl_series *s, const char *label)
{
    printf("{\"name\": ");
    json_str(stdout, s->name);
    printf(", \"label\": ");
    label ? json_str(stdout, label) : (void)fputs("null", stdout);
    printf(", \"columns\": [");
    for (size_t c = 0; c < s->ncols; c++) {
        printf("%s{\"name\": ", c ? ", " : "");
        json_str(stdout, s->cols[c].name);
        printf(", \"unit\": ");
        json_str(stdout, s->cols[c].unit);
        printf("}");
    }
    printf("], \"rows\": [");
    for (size_t r = 0; r < s->nrows; r++) {
        printf("%s[", r ? ", " : "");
        for (size_t c = 0; c < s->ncols; c++) {
            if (c)
                fputs(", ", stdout);
            json_num(stdout, tl_series_shown(s, r, c));
        }
        fputc(']', stdout);
    }
    printf("]}");
}

static const char *series_label(const tl_problem *p, const tl_series *s)
{
    for (size_t k = 0; k < p->nseries; k++)
        if (strcmp(p->series[k].name, s->name) == 0)
            return p->series[k].label;
    return NULL;
}

static void print_all_series_json(const tl_problem *p, const tl_result *res)
{
    printf(", \"series\": [");
    for (size_t i = 0; i < res->nseries; i++) {
        if (i)
            fputs(", ", stdout);
        print_series_json(res->series[i], series_label(p, res->series[i]));
    }
    printf("], \"history\": ");
    res->history ? print_series_json(res->history, NULL) : (void)fputs("null", stdout);
}

static void print_inputs_json(const tl_problem *p, const double *shown)
{
    int first = 1;
    printf(", \"inputs\": {");
    for (size_t k = 0; k < p->nparams; k++) {
        if (p->params[k].kind == TL_PK_INTERVAL_END)
            continue; /* the interval's [lo, hi] holds it */
        printf("%s", first ? "" : ", ");
        first = 0;
        json_key(stdout, p->params[k].name);
        printf("{\"value\": ");
        cli_json_value(stdout, p, shown, k);
        printf(", \"unit\": ");
        json_str(stdout, p->params[k].unit);
        printf("}");
    }
    printf("}");
}

static void print_json(const run_ctx *rc, const tl_result *res, const tl_export_list *files)
{
    const tl_problem *p = rc->p;
    const tl_app_origin *o = &rc->origin;
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    printf("{\"problem\": ");
    json_str(stdout, p->id);
    printf(", \"variant\": ");
    o->variant ? printf("%zu", o->variant) : printf("null");
    printf(", \"task\": ");
    o->task ? json_str(stdout, o->task->id) : (void)printf("null");
    print_inputs_json(p, rc->shown);
    printf(", \"edited\": %s, \"results\": {", o->edited ? "true" : "false");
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
    printf(", \"interrupted\": %s", res->interrupted ? "true" : "false");
    if (res->interrupted)
        printf(", \"best_iteration\": %ld, \"iterations_made\": %ld", res->interrupted_at,
               res->interrupted_after);
    printf(", \"method\": ");
    json_str(stdout, m[o->method].id);
    printf(", \"method_label\": ");
    json_str(stdout, m[o->method].label);
    print_stats_json(rc, res);
    if (rc->series)
        print_all_series_json(p, res);
    printf(", \"files\": [");
    for (size_t i = 0; i < files->count; i++) {
        printf("%s", i ? ", " : "");
        json_str(stdout, files->paths[i]);
    }
    printf("], \"record\": ");
    rc->record ? json_str(stdout, rc->record) : (void)fputs("null", stdout);
    printf("}\n");
}

static int exit_status(tl_status st)
{
    if (st == TL_OK)
        return EXIT_OK;
    return st == TL_EINVAL ? EXIT_USAGE : EXIT_COMPUTE;
}

/* Checks the arguments against the problem and fills the run's context;
 * nonzero (a message printed) on a usage error. */
static int prepare(run_args *a, run_ctx *rc, double *shown, tl_table *table)
{
    const tl_problem *p = rc->p;
    if (cli_pick_values(p, &a->pick, &rc->origin, shown) != 0)
        return -1;
    rc->note = a->pick.note;
    rc->origin.with_table = a->table != NULL;
    if (a->table) {
        tl_error err;
        if (tl_app_table_load(p, a->table, table, &err) != TL_OK)
            return cli_fail_error(-1, &err);
    }
    return runf_prepare(p, &a->eo, &a->ov, &rc->origin, shown, a->pick.sets, a->pick.nsets);
}

/* The first Ctrl-C of a run stops its iterations (an optimisation keeps
 * its best iterate, any other run ends cancelled); the second one kills. */
static volatile sig_atomic_t interrupted;

static void on_sigint(int sig)
{
    (void)sig;
    interrupted = 1;
    signal(SIGINT, SIG_DFL);
}

static int run_progress(void *ctx, double fraction, long iteration, double functional)
{
    (void)ctx;
    (void)fraction;
    (void)iteration;
    (void)functional;
    return interrupted != 0;
}

static void print_number(const char *label, double v)
{
    if (isfinite(v))
        fprintf(stderr, "  %s %.6g", label, v);
}

static int run_iterate(void *ctx, const tl_iter_info *it)
{
    const run_args *a = ctx;
    if (a->iterations) {
        fprintf(stderr, "%s %ld:", _("iteration"), it->iteration);
        print_number(_("functional"), it->functional);
        print_number(_("violation"), it->violation);
        print_number(_("step"), it->step);
        if (isfinite(it->elapsed))
            fprintf(stderr, "  %.3f s", it->elapsed);
        fputc('\n', stderr);
    }
    return interrupted != 0;
}

/* ---- run --variant all: every variant in one process ---------------------- */

typedef struct run_all_ctx {
    const tl_problem *p;
    size_t n;
    tl_batch_job *jobs;
    char (*dirs)[4128]; /* --out (4096 at most) and "/vNNN" */
    char (*notes)[256];
    char (*labels)[24];
} run_all_ctx;

/* Every variant's job, with its values, method and directory DIR/vNN. */
static int plan_all(run_args *a, run_all_ctx *c, const tl_table *table)
{
    for (size_t i = 0; i < c->n; i++) {
        tl_batch_job *j = &c->jobs[i];
        cli_pick k = a->pick;
        k.variant = (long)i + 1;
        if (cli_pick_values(c->p, &k, &j->origin, j->shown) != 0)
            return -1;
        snprintf(c->notes[i], sizeof c->notes[i], "%s", k.note);
        snprintf(c->labels[i], sizeof c->labels[i], "%zu", i + 1);
        j->origin.with_table = table != NULL;
        j->p = c->p;
        j->table = table;
        j->format = a->format;
        j->eo = &a->eo;
        if (a->out) {
            size_t len = strlen(a->out);
            const char *sep = len && a->out[len - 1] == '/' ? "" : "/";
            unsigned no = (unsigned)((i + 1) % 1000);
            snprintf(c->dirs[i], sizeof c->dirs[i], c->n >= 100 ? "%.4096s%sv%03u"
                                                                : "%.4096s%sv%02u",
                     a->out, sep, no);
            j->dir = c->dirs[i];
        }
    }
    return 0;
}

/* Each variant's text as run --variant N prints it, in order; the worst
 * exit status. */
static int report_all(const run_all_ctx *c)
{
    int status = EXIT_OK;
    for (size_t i = 0; i < c->n; i++) {
        tl_batch_job *j = &c->jobs[i];
        /* compute_s only goes to --json, which a batch refuses */
        run_ctx rc = {c->p, j->origin, j->shown, 0, c->notes[i], NULL, 0.0};
        tl_status st = j->run_st;
        if (st == TL_OK && j->export_st != TL_OK)
            st = tl_result_fail_error(&j->res, &j->err);
        print_text(&rc, &j->res, j->files);
        if (st != TL_OK) {
            char said[TL_MSG_MAX];
            cli_fail(0, "%s", tl_app_say_result(&j->res, said, sizeof said));
            int e = exit_status(st);
            status = e > status ? e : status;
        }
    }
    return status;
}

/* DIR/ID-variants.csv and .md: every variant's results in one table. */
static int write_all_table(const run_args *a, const run_all_ctx *c)
{
    const char **labels = calloc(c->n, sizeof *labels);
    const tl_result **res = calloc(c->n, sizeof *res);
    tl_export_list *files = calloc(1, sizeof *files);
    int st = EXIT_OK;
    if (!labels || !res || !files)
        st = cli_fail(EXIT_COMPUTE, "%s", "out of memory");
    for (size_t i = 0; st == EXIT_OK && i < c->n; i++)
        labels[i] = c->labels[i], res[i] = &c->jobs[i].res;
    char base[128], title[512];
    size_t nm;
    const tl_method_def *m = tl_problem_methods(c->p, &nm);
    snprintf(base, sizeof base, "%s-variants", c->p->id);
    snprintf(title, sizeof title, _("Every variant of %s (%s), method %s"),
             tl_app_problem_title(c->p), c->p->id, m[c->jobs[0].origin.method].id);
    tl_error err;
    if (st == EXIT_OK && tl_class_key_write_as(c->p, N_("variant"), labels, res, c->n, title,
                                               a->out, base, a->eo.csv_ru, files,
                                               &err) != TL_OK)
        st = cli_fail_error(EXIT_COMPUTE, &err);
    for (size_t i = 0; files && i < files->count; i++)
        cli_say_wrote(files->paths[i]);
    free(labels);
    free((void *)res);
    free(files);
    return st;
}

static int run_all(run_args *a)
{
    run_all_ctx c = {cli_problem(a->id), 0, NULL, NULL, NULL, NULL};
    tl_variants v;
    tl_table table = {0};
    tl_error err;
    if (!c.p || cli_variants(c.p, &v) != 0)
        return EXIT_USAGE;
    c.n = v.count;
    tl_variants_free(&v);
    if (c.n == 0)
        return cli_fail(EXIT_USAGE, "--variant all: %s has no variant table (see 'trajlab "
                                    "tasks' for its tasks)", c.p->id);
    if (tl_app_export_opts_check(c.p, &a->eo, &err) != TL_OK)
        return cli_fail_error(EXIT_USAGE, &err);
    if (a->table && tl_app_table_load(c.p, a->table, &table, &err) != TL_OK)
        return cli_fail_error(EXIT_USAGE, &err);
    c.jobs = calloc(c.n, sizeof *c.jobs);
    c.dirs = calloc(c.n, sizeof *c.dirs);
    c.notes = calloc(c.n, sizeof *c.notes);
    c.labels = calloc(c.n, sizeof *c.labels);
    int status = EXIT_USAGE;
    if (!c.jobs || !c.dirs || !c.notes || !c.labels)
        status = cli_fail(EXIT_COMPUTE, "%s", "out of memory");
    else if (plan_all(a, &c, a->table ? &table : NULL) == 0) {
        if (tl_batch_run(c.jobs, c.n, tl_batch_threads(), &err) != TL_OK)
            status = cli_fail_error(EXIT_COMPUTE, &err);
        else {
            status = report_all(&c);
            int t = a->out ? write_all_table(a, &c) : EXIT_OK;
            status = t > status ? t : status;
        }
    }
    tl_batch_free(c.jobs, c.jobs ? c.n : 0);
    free(c.jobs);
    free(c.dirs);
    free(c.notes);
    free(c.labels);
    tl_table_free(&table);
    return status;
}

int cmd_run(int argc, char **argv)
{
    run_args a;
    int r = parse_run_args(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    if (a.pick.variant == CLI_VARIANT_ALL)
        return run_all(&a);
    double shown[TL_MAX_PARAMS];
    run_ctx rc = {cli_problem(a.id), {0}, shown, a.series, "", NULL, 0.0};
    tl_table table = {0};
    if (!rc.p || prepare(&a, &rc, shown, &table) != 0)
        return EXIT_USAGE;
    const tl_problem *p = rc.p;
    tl_run_opts opts = {.method = rc.origin.method, .table = a.table ? &table : NULL,
                        .progress = run_progress, .progress_ctx = &a,
                        .iterate = run_iterate, .clock = tl_app_clock};
    tl_result res;
    tl_result_init(&res);
    interrupted = 0;
    void (*old_int)(int) = signal(SIGINT, on_sigint);
    double cpu0 = thread_cpu_s();
    tl_status st = tl_problem_run(p, shown, &opts, &res);
    rc.compute_s = thread_cpu_s() - cpu0;
    signal(SIGINT, old_int == SIG_ERR ? SIG_DFL : old_int);
    tl_export_list files = {0};
    if (st == TL_OK && a.out && runf_run(p, &a.ov, &opts, &a.eo) != TL_OK) {
        tl_error err;
        char said[TL_MSG_MAX];
        tl_error_set(&err, a.ov.res.status, "the second run of the figures failed: %s",
                     tl_app_say_result(&a.ov.res, said, sizeof said));
        st = tl_result_fail_error(&res, &err);
    }
    if (st == TL_OK && a.out) {
        tl_error err;
        st = tl_app_export_with(p, &res, &rc.origin, shown, a.table ? &table : NULL, a.out,
                                a.format, &a.eo, &files, &err);
        if (st != TL_OK)
            tl_result_fail_error(&res, &err);
    }
    if (st == TL_OK && a.record) {
        tl_error err;
        tl_record_in in = {p, &rc.origin, shown, a.table, &res, a.out ? a.format : NULL,
                           &a.eo, &files, NULL};
        if ((st = tl_record_write(a.record, &in, &err)) != TL_OK)
            tl_result_fail_error(&res, &err);
        else
            rc.record = a.record;
    }
    if (a.json)
        print_json(&rc, &res, &files);
    else
        print_text(&rc, &res, &files);
    if (rc.record && !a.json) {
        char safe[4 * 4096 + 1];
        printf(_("wrote the record %s\n"), tl_safe_text(a.record, safe, sizeof safe, 0));
    }
    int preview_bad = a.preview && st == TL_OK && res.status == TL_OK &&
                      cli_run_preview(p, &res, a.eo.figures) != 0;
    if (st != TL_OK) {
        char said[TL_MSG_MAX];
        cli_fail(0, "%s", tl_app_say_result(&res, said, sizeof said));
    }
    tl_result_free(&res);
    runf_free(&a.ov);
    tl_table_free(&table);
    return preview_bad ? EXIT_COMPUTE : exit_status(st);
}
