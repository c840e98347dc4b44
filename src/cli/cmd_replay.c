/* trajlab replay: recomputes the run of a record (app/app-record.h) with
 * the same values, method and table, re-exports its files into a
 * temporary directory, and says item by item whether each result and each
 * file is what the record says. Exit 0: all match; 1: something differs
 * (or the run fails now); 2: the record cannot be read or names what
 * trajlab does not have. */
#include <config.h>

#include <dirent.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app-record.h"
#include "cli/cli.h"
#include "io/sha256.h"
#include "io/table.h"

typedef struct replay {
    const char *path;
    tl_record *r;
    const tl_problem *p;
    tl_app_origin o;
    double shown[TL_MAX_PARAMS];
    double from[TL_MAX_PARAMS]; /* the values of the variant or task */
    tl_table table;
    int have_table;
    double tol;
    int items, differ;
} replay;

static int replay_help(void)
{
    fputs(_("Usage: trajlab replay FILE [OPTION]...\n"
            "Recompute the run recorded in FILE (trajlab run --record FILE, or \"save "
            "record\"\nin the interface) with the same values, method and table, write its "
            "files again\ninto a temporary directory, and report item by item whether every "
            "result and\nevery file matches the record.\n\n"
            "  -T, --tolerance REL    the relative tolerance of the results (default: the\n"
            "                         record's, 1e-12)\n"
            "  -h, --help             display this help and exit\n\n"
            "Exit status: 0 everything matches, 1 something differs, 2 the record cannot be\n"
            "read (the message names the line) or names what trajlab does not have.\n"),
          stdout);
    return 1;
}

static int parse_replay_args(int argc, char **argv, replay *rp)
{
    static const struct option opts[] = {
        {"tolerance", required_argument, NULL, 'T'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    int c;
    optind = 1;
    rp->tol = -1;
    while ((c = getopt_long(argc, argv, "T:h", opts, NULL)) != -1) {
        char *end;
        switch (c) {
        case 'T':
            rp->tol = strtod(optarg, &end);
            if (end == optarg || *end || !(rp->tol >= 0 && rp->tol < 1))
                return cli_fail(-1, "--tolerance \"%s\": expected a number from 0 to 1",
                                optarg);
            break;
        case 'h': return replay_help();
        default: cli_usage_error("replay"); return -1;
        }
    }
    if (argc - optind != 1) {
        cli_fail(-1, "replay: expected one record FILE");
        cli_usage_error("replay");
        return -1;
    }
    rp->path = argv[optind];
    return 0;
}

/* ---- the verdicts ------------------------------------------------------- */

static void verdict(replay *rp, int ok, const char *what, const char *name, const char *detail)
{
    rp->items++;
    rp->differ += !ok;
    fputs("  ", stdout);
    cli_print_padded(ok ? _("match") : _("DIFFERS"), 11);
    printf("%s %s%s%s\n", what, name, detail[0] ? ": " : "", detail);
}

/* Numbers within the relative tolerance; any other value as the same text. */
static int same_value(const char *was, const char *now, double tol, double *rel)
{
    char *e1, *e2;
    double a = strtod(was, &e1), b = strtod(now, &e2);
    *rel = 0;
    if (e1 == was || *e1 || e2 == now || *e2)
        return strcmp(was, now) == 0;
    if (a == b)
        return 1;
    double m = fmax(fabs(a), fabs(b));
    *rel = fabs(a - b) / m;
    return *rel <= tol;
}

/* ---- the run's inputs --------------------------------------------------- */

static int bad_line(const replay *rp, int line, const char *what, const char *name)
{
    return cli_fail(-1, "%s, line %d: %s \"%s\"", rp->path, line, what, name);
}

static int origin(replay *rp)
{
    tl_record *r = rp->r;
    tl_error err;
    tl_status st;
    if (r->task[0]) {
        if (!(rp->o.task = tl_problem_preset(rp->p, r->task)))
            return cli_fail(-1, "%s: problem %s has no task \"%s\"", rp->path, rp->p->id,
                            r->task);
        st = tl_app_preset_values(rp->p, rp->o.task, rp->from, &err);
    } else {
        tl_variants v;
        if (cli_variants(rp->p, &v) != 0)
            return -1;
        rp->o.variant = (size_t)r->variant;
        st = tl_app_values(rp->p, &v, rp->o.variant, rp->from, &err);
        tl_variants_free(&v);
    }
    if (st != TL_OK)
        return cli_fail_error(-1, &err);
    int m = tl_problem_method_find(rp->p, r->method);
    if (m < 0)
        return cli_fail(-1, "%s: problem %s has no method \"%s\"", rp->path, rp->p->id,
                        r->method);
    rp->o.method = (tl_method)m;
    return 0;
}

static int param_index(const tl_problem *p, const char *name)
{
    for (size_t k = 0; k < p->nparams; k++)
        if (p->params[k].kind != TL_PK_INTERVAL_END && strcmp(p->params[k].name, name) == 0)
            return (int)k;
    return -1;
}

/* Every parameter from the record, read and checked as the edges read them. */
static int values(replay *rp)
{
    const tl_problem *p = rp->p;
    tl_record *r = rp->r;
    char seen[TL_MAX_PARAMS] = {0};
    memcpy(rp->shown, rp->from, sizeof rp->shown);
    for (size_t i = 0; i < r->nparams; i++) {
        int k = param_index(p, r->params[i].name);
        if (k < 0)
            return bad_line(rp, r->params[i].line, _("no such parameter"), r->params[i].name);
        tl_error err;
        if (tl_app_parse_param(p, (size_t)k, r->params[i].value, rp->shown, &err) != TL_OK) {
            char said[TL_MSG_MAX];
            return cli_fail(-1, "%s, line %d: %s", rp->path, r->params[i].line,
                            tl_app_say_error(&err, said, sizeof said));
        }
        seen[k] = 1;
    }
    for (size_t k = 0; k < p->nparams; k++)
        if (p->params[k].kind != TL_PK_INTERVAL_END && !seen[k])
            return cli_fail(-1, "%s: the record has no value of parameter %s", rp->path,
                            p->params[k].name);
    tl_variants v = {0};
    if (!rp->o.task && cli_variants(p, &v) != 0)
        return -1;
    rp->o.edited = tl_app_is_edited(p, &v, &rp->o, rp->shown);
    tl_variants_free(&v);
    return 0;
}

/* A record of unedited values names every parameter that now differs from
 * its variant's or task's (an edit by hand of a parameter line). */
static void check_edited(replay *rp)
{
    const tl_problem *p = rp->p;
    if (rp->r->edited || !rp->o.edited) {
        verdict(rp, rp->r->edited == rp->o.edited, _("values"),
                rp->r->edited ? _("edited") : _("as the variant or task gives them"), "");
        return;
    }
    for (size_t k = 0; k < p->nparams; k++) {
        char was[160], now[160], detail[400];
        if (p->params[k].kind == TL_PK_INTERVAL_END ||
            (rp->shown[k] == rp->from[k] &&
             (p->params[k].kind != TL_PK_INTERVAL || rp->shown[k + 1] == rp->from[k + 1])))
            continue;
        tl_app_value_text(p, rp->from, k, was, sizeof was);
        tl_app_value_text(p, rp->shown, k, now, sizeof now);
        snprintf(detail, sizeof detail, _("the record says unedited, but it is %s, not %s"),
                 now, was);
        verdict(rp, 0, _("parameter"), p->params[k].name, detail);
    }
}

static int table(replay *rp)
{
    tl_record *r = rp->r;
    if (!r->table[0])
        return 0;
    char hex[65], detail[300];
    if (tl_sha256_file(r->table, hex) != 0)
        return cli_fail(-1, "%s: the table input %s: %s", rp->path, r->table, strerror(errno));
    int ok = strcmp(hex, r->table_sha) == 0;
    if (ok)
        snprintf(detail, sizeof detail, "SHA-256 %.12s...", hex);
    else
        snprintf(detail, sizeof detail, _("SHA-256 recorded %.12s..., now %.12s..."),
                 r->table_sha, hex);
    verdict(rp, ok, _("table"), r->table, detail);
    tl_error err;
    if (tl_app_table_load(rp->p, r->table, &rp->table, &err) != TL_OK)
        return cli_fail_error(-1, &err);
    rp->have_table = 1;
    rp->o.with_table = 1; /* the files' names say so */
    return 0;
}

/* ---- the results and the files ----------------------------------------- */

static void results(replay *rp, const tl_result *res)
{
    const tl_record *r = rp->r;
    size_t nm;
    const tl_method_def *m = tl_problem_methods(rp->p, &nm);
    const char *how = res->method ? res->method : m[rp->o.method].label;
    verdict(rp, strcmp(how, r->method_text) == 0, _("method"), r->method,
            strcmp(how, r->method_text) == 0 ? "" : how);
    for (size_t i = 0; i < r->nresults; i++) {
        const tl_record_item *it = &r->results[i];
        const tl_summary_item *now = NULL;
        for (size_t j = 0; j < res->nsummary && !now; j++)
            if (strcmp(res->summary[j].name, it->name) == 0)
                now = &res->summary[j];
        char text[600], detail[800];
        double rel;
        if (!now) {
            verdict(rp, 0, _("result"), it->name, _("the run has no such result"));
            continue;
        }
        tl_record_value_text(now, text, sizeof text);
        int ok = same_value(it->value, text, rp->tol, &rel);
        if (ok)
            snprintf(detail, sizeof detail, "%s%s%s", it->value, now->set && it->unit[0] ? " " : "",
                     now->set ? it->unit : "");
        else
            snprintf(detail, sizeof detail,
                     _("recorded %s, recomputed %s (relative difference %.3g, tolerance %g)"),
                     it->value, text, rel, rp->tol);
        verdict(rp, ok, _("result"), it->name, detail);
    }
    for (size_t j = 0; j < res->nsummary; j++) {
        int found = 0;
        for (size_t i = 0; i < r->nresults && !found; i++)
            found = strcmp(res->summary[j].name, r->results[i].name) == 0;
        if (!found)
            verdict(rp, 0, _("result"), res->summary[j].name, _("not in the record"));
    }
}

static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL) {
        char path[4352];
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        remove(path);
    }
    if (d)
        closedir(d);
    rmdir(dir);
}

static void compare_files(replay *rp, const tl_export_list *out)
{
    const tl_record *r = rp->r;
    for (size_t i = 0; i < r->nfiles; i++) {
        const tl_record_item *it = &r->files[i];
        char hex[65] = "", untimed[65] = "", detail[300] = "";
        const char *now = NULL;
        for (size_t j = 0; j < out->count && !now; j++) {
            const char *slash = strrchr(out->paths[j], '/');
            if (strcmp(slash ? slash + 1 : out->paths[j], it->name) == 0)
                now = out->paths[j];
        }
        if (now && tl_sha256_file(now, hex) != 0)
            snprintf(hex, sizeof hex, "?");
        int ok = strcmp(hex, it->value) == 0;
        /* the wall clock of the iterations cannot repeat: the rest must */
        if (!ok && now && it->unit[0] && tl_record_untimed_sha(now, untimed) == 1 &&
            strcmp(untimed, it->unit) == 0) {
            ok = 1;
            snprintf(detail, sizeof detail, "%s",
                     _("the same but for the run's timings (elapsed)"));
        }
        if (!hex[0])
            snprintf(detail, sizeof detail, "%s", _("the export no longer writes it"));
        else if (!ok)
            snprintf(detail, sizeof detail, _("SHA-256 recorded %.12s..., now %.12s..."),
                     it->value, hex);
        verdict(rp, ok, _("file"), it->name, detail);
    }
}

static int files(replay *rp, const tl_result *res)
{
    const tl_record *r = rp->r;
    if (!r->exported)
        return 0;
    const char *tmpdir = getenv("TMPDIR");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/trajlab-replay-XXXXXX", tmpdir && tmpdir[0] ? tmpdir : "/tmp");
    if (!mkdtemp(dir))
        return cli_fail(-1, "%s: %s", dir, strerror(errno));
    tl_export_opts eo = {.figures = r->figures[0] ? r->figures : NULL, .caption = r->caption,
                         .mono = r->mono, .dpi = r->dpi, .width_px = r->width_px,
                         .height_px = r->height_px, .csv_ru = r->csv_ru};
    tl_export_list *out = calloc(1, sizeof *out);
    tl_error err;
    /* the figures in the record's language, whatever this replay speaks */
    const char *was = getenv("LANGUAGE");
    char saved[64] = "";
    if (was)
        snprintf(saved, sizeof saved, "%s", was);
    if (r->lang[0]) {
        tl_app_set_lang(r->lang);
        tl_app_lang_init();
    }
    tl_status st = out ? tl_app_export_with(rp->p, res, &rp->o, rp->shown,
                                            rp->have_table ? &rp->table : NULL, dir, r->format,
                                            &eo, out, &err)
                       : tl_error_set(&err, TL_ENOMEM, "replay: out of memory");
    if (r->lang[0]) {
        if (was)
            tl_app_set_lang(saved);
        else
            unsetenv("LANGUAGE");
        tl_app_lang_init();
    }
    if (st == TL_OK)
        compare_files(rp, out);
    else
        cli_fail_error(0, &err), rp->differ++;
    free(out);
    remove_dir(dir);
    return 0;
}

/* ---- the command -------------------------------------------------------- */

static void heading(const replay *rp)
{
    const tl_record *r = rp->r;
    printf(_("replay of %s: %s"), rp->path, rp->p->id);
    if (r->task[0])
        printf(_(", task %s"), r->task);
    else if (r->variant)
        printf(_(", variant %ld"), r->variant);
    printf(_(", method %s (recorded by trajlab %s)\n"), r->method, r->version);
    if (strcmp(r->version, PACKAGE_VERSION) != 0)
        printf(_("note: this is trajlab %s; the files name the version that wrote them\n"),
               PACKAGE_VERSION);
}

static int recompute(replay *rp)
{
    tl_run_opts opts = {.method = rp->o.method, .table = rp->have_table ? &rp->table : NULL,
                        .clock = NULL};
    tl_result res;
    tl_result_init(&res);
    tl_status st = tl_problem_run(rp->p, rp->shown, &opts, &res);
    if (st != TL_OK) {
        char said[TL_MSG_MAX];
        verdict(rp, 0, _("run"), rp->p->id, tl_app_say_result(&res, said, sizeof said));
    } else {
        results(rp, &res);
        files(rp, &res);
    }
    tl_result_free(&res);
    return 0;
}

int cmd_replay(int argc, char **argv)
{
    replay rp;
    memset(&rp, 0, sizeof rp);
    int r = parse_replay_args(argc, argv, &rp);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    if (!(rp.r = malloc(sizeof *rp.r)))
        return cli_fail(EXIT_COMPUTE, "replay: out of memory");
    tl_error err;
    int status = EXIT_USAGE;
    if (tl_record_read(rp.path, rp.r, &err) != TL_OK) {
        cli_fail_error(0, &err);
        goto done;
    }
    if (rp.tol < 0)
        rp.tol = rp.r->tol;
    if (!(rp.p = tl_problem_find(rp.r->problem))) {
        cli_fail(0, "%s: trajlab has no problem \"%s\"", rp.path, rp.r->problem);
        goto done;
    }
    if (origin(&rp) != 0 || values(&rp) != 0)
        goto done;
    heading(&rp);
    if (table(&rp) != 0)
        goto done;
    check_edited(&rp);
    recompute(&rp);
    verdict(&rp, rp.r->sha_ok, _("record"), "record-sha256",
            rp.r->sha_ok ? "" : _("the record was changed after it was written"));
    if (rp.differ)
        printf(_("%d of %d items differ\n"), rp.differ, rp.items);
    else
        printf(_("all %d items match\n"), rp.items);
    status = rp.differ ? EXIT_COMPUTE : EXIT_OK;
done:
    if (rp.have_table)
        tl_table_free(&rp.table);
    free(rp.r);
    return status;
}
