/* trajlab check: a student's answers against trajlab's result for the
 * variant, each at its quantity's tolerance; the reference values only
 * with --reveal. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app-class.h"
#include "cli/cli.h"

#define MAX_ANSWERS TL_CLASS_MAX

static int check_help(void)
{
    fputs(_("Usage: trajlab check ID --variant N --answer NAME=VALUE... [OPTION]...\n"
            "Check a student's answers for variant N (or task T) of problem ID: each value\n"
            "is compared with trajlab's result at the quantity's tolerance (n_max to 1 %,\n"
            "an altitude to 5 km, ...; trajlab key lists them), and said right or wrong.\n\n"
            "  -v, --variant N        the variant (default 1, if the problem has variants)\n"
            "  -k, --task T           the book's task T instead of a variant\n"
            "  -a, --answer NAME=VALUE  one answer, in the units of the key (a decimal comma\n"
            "                         is read as a point; yes/no for a yes-or-no quantity;\n"
            "                         - for one that does not occur); repeat for each\n"
            "  -m, --method ID        one of the problem's methods (default: its first)\n"
            "  -r, --reveal           show trajlab's values too (for the instructor)\n"
            "  -h, --help             display this help and exit\n\n"
            "The quantities are the ones a report must contain; an unknown name is refused\n"
            "with the list of the known ones.\n\n"
            "Exit status: 0 every answer is right, 1 some answer is wrong (or the problem\n"
            "cannot be computed), 2 usage error.\n"), stdout);
    return 1;
}

typedef struct check_args {
    const char *id;
    cli_pick pick; /* --variant, --task, --method */
    const char *answers[MAX_ANSWERS];
    size_t nanswers;
    int reveal;
} check_args;

static int parse_check(int argc, char **argv, check_args *a)
{
    static const struct option opts[] = {
        {"variant", required_argument, NULL, 'v'}, {"task", required_argument, NULL, 'k'},
        {"answer", required_argument, NULL, 'a'},  {"method", required_argument, NULL, 'm'},
        {"reveal", no_argument, NULL, 'r'},        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    cli_pick_init(&a->pick);
    int c;
    optind = 1;
    while ((c = cli_pick_getopt(argc, argv, "v:k:a:m:rh", opts, &a->pick)) != -1) {
        switch (c) {
        case CLI_PICK_BAD: return -1;
        case 'a':
            if (a->nanswers == MAX_ANSWERS)
                return cli_fail(-1, "--answer: at most %d answers", MAX_ANSWERS);
            a->answers[a->nanswers++] = optarg;
            break;
        case 'r': a->reveal = 1; break;
        case 'h': return check_help();
        default: cli_usage_error("check"); return -1;
        }
    }
    if (cli_pick_finish(&a->pick, "check", argc, argv, &a->id) != 0)
        return -1;
    if (a->nanswers == 0) {
        cli_fail(-1, "check: no --answer NAME=VALUE given");
        cli_usage_error("check");
        return -1;
    }
    return 0;
}

/* Every answer read, each quantity at most once. */
static int read_answers(const tl_problem *p, const check_args *a, tl_class_answer *ans)
{
    for (size_t i = 0; i < a->nanswers; i++) {
        tl_error err;
        if (tl_class_parse_answer(p, a->answers[i], &ans[i], &err) != TL_OK)
            return cli_fail_error(-1, &err);
        for (size_t j = 0; j < i; j++)
            if (ans[j].out == ans[i].out)
                return cli_fail(-1, "--answer %s: given twice", p->outputs[ans[i].out].name);
    }
    return 0;
}

static void print_answer(const tl_problem *p, const tl_result *res, const tl_class_answer *an,
                         int reveal)
{
    const tl_output_def *d = &p->outputs[an->out];
    char given[64], ref[64], tol[96];
    if (an->none)
        snprintf(given, sizeof given, "-");
    else if (d->kind == TL_VAL_BOOL)
        snprintf(given, sizeof given, "%s", an->value != 0 ? _("yes") : _("no"));
    else
        snprintf(given, sizeof given, "%.10g", an->value);
    tl_class_tolerance_text(&an->tol, d->unit, tol, sizeof tol);
    printf("  %s  ", an->right ? "+" : "-");
    cli_print_padded(d->name, 12);
    printf(" %s%s%s  ", given, d->unit && d->unit[0] && !an->none ? " " : "",
           d->unit && !an->none ? _(d->unit) : "");
    fputs(an->right ? _("right") : _("wrong"), stdout);
    printf(_(" (tolerance %s)"), tol);
    if (reveal)
        printf(_("; trajlab: %s"), tl_class_value_text(res, an->out, ref, sizeof ref));
    else if (!an->right && !an->ref_set)
        printf(_("; trajlab finds no such value for this variant"));
    printf("  %s\n", _(d->label));
}

int cmd_check(int argc, char **argv)
{
    check_args a;
    int r = parse_check(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(a.id);
    static tl_class_answer ans[MAX_ANSWERS];
    double shown[TL_MAX_PARAMS];
    tl_app_origin o = {0};
    if (!p || read_answers(p, &a, ans) != 0 || cli_pick_values(p, &a.pick, &o, shown) != 0)
        return EXIT_USAGE;
    tl_run_opts opts = {.method = o.method, .clock = tl_app_clock};
    tl_result res;
    tl_result_init(&res);
    if (tl_problem_run(p, shown, &opts, &res) != TL_OK) {
        char said[TL_MSG_MAX];
        tl_status st = res.status;
        cli_fail(0, "%s", tl_app_say_result(&res, said, sizeof said));
        tl_result_free(&res);
        return st == TL_EINVAL ? EXIT_USAGE : EXIT_COMPUTE;
    }
    if (o.task)
        printf(_("%s, task %s: %s\n"), p->id, o.task->id, _(o.task->title));
    else if (o.variant)
        printf(_("%s, variant %zu: %s\n"), p->id, o.variant, tl_app_problem_title(p));
    else
        printf(_("%s, default values: %s\n"), p->id, tl_app_problem_title(p));
    size_t right = 0;
    for (size_t i = 0; i < a.nanswers; i++) {
        tl_class_judge(p, &res, &ans[i]);
        right += ans[i].right != 0;
        print_answer(p, &res, &ans[i], a.reveal);
    }
    printf(_("%zu of %zu right.\n"), right, a.nanswers);
    tl_result_free(&res);
    return right == a.nanswers ? EXIT_OK : EXIT_COMPUTE;
}
