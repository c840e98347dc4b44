/* trajlab assign: a class list to variant numbers, spread evenly, as CSV. */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app-class.h"
#include "cli/cli.h"
#include "io/atomic.h"

static int assign_help(void)
{
    fputs(_("Usage: trajlab assign --students FILE --problem ID [OPTION]...\n"
            "Give every student of a class list a variant of lab ID, spread evenly: every\n"
            "variant is used once before any is used again. The mapping depends only on\n"
            "the list's order, the number of variants and the seed (the same on every\n"
            "platform); a student added at the end changes no one else's variant.\n\n"
            "  -l, --students FILE    the class list: one name a line, UTF-8 (blank lines\n"
            "                         and the spaces around a name are ignored)\n"
            "  -p, --problem ID       the lab (a problem with a variant table)\n"
            "  -r, --seed N           the seed of the shuffle, 0 .. 2^64-1 (default 1)\n"
            "  -o, --out FILE         write the CSV there (whole or not at all) instead of\n"
            "                         to standard output\n"
            "  -h, --help             display this help and exit\n\n"
            "Output: CSV with the header student,variant, one line per student.\n"), stdout);
    return 1;
}

typedef struct assign_args {
    const char *students, *problem, *out;
    unsigned long long seed;
} assign_args;

static int parse_seed(const char *text, unsigned long long *seed)
{
    char *end = NULL;
    errno = 0;
    if (text[0] == '-' || !text[0])
        errno = EINVAL;
    unsigned long long v = strtoull(text, &end, 10);
    if (errno || !end || *end)
        return cli_fail(-1, "--seed \"%s\": expected a whole number 0 .. 18446744073709551615",
                        text);
    *seed = v;
    return 0;
}

static int parse_assign(int argc, char **argv, assign_args *a)
{
    static const struct option opts[] = {
        {"students", required_argument, NULL, 'l'}, {"problem", required_argument, NULL, 'p'},
        {"seed", required_argument, NULL, 'r'},     {"out", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},           {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    a->seed = 1;
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "l:p:r:o:h", opts, NULL)) != -1) {
        switch (c) {
        case 'l': a->students = optarg; break;
        case 'p': a->problem = optarg; break;
        case 'r':
            if (parse_seed(optarg, &a->seed) != 0)
                return -1;
            break;
        case 'o': a->out = optarg; break;
        case 'h': return assign_help();
        default: cli_usage_error("assign"); return -1;
        }
    }
    if (optind < argc)
        return cli_fail(-1, "assign: unexpected argument '%s'", argv[optind]);
    if (!a->students || !a->problem) {
        if (a->students)
            cli_fail(-1, "assign: --problem ID is required");
        else
            cli_fail(-1, "assign: --students FILE is required");
        cli_usage_error("assign");
        return -1;
    }
    if (a->out && !a->out[0])
        return cli_fail(-1, "--out \"\": the file name is empty");
    return 0;
}

static int write_out(const assign_args *a, const tl_class_list *l, const size_t *variant)
{
    if (!a->out)
        return tl_class_assign_csv(stdout, l, variant) == 0 ? EXIT_OK : EXIT_COMPUTE;
    tl_atomic at;
    if (tl_atomic_open(&at, a->out) != 0)
        return cli_fail(EXIT_COMPUTE, "%s: %s", a->out, strerror(errno));
    if (tl_class_assign_csv(at.fp, l, variant) != 0) {
        tl_atomic_abort(&at);
        return cli_fail(EXIT_COMPUTE, "%s: %s", a->out, strerror(errno));
    }
    if (tl_atomic_commit(&at) != 0)
        return cli_fail(EXIT_COMPUTE, "%s: %s", a->out, strerror(errno));
    return EXIT_OK;
}

int cmd_assign(int argc, char **argv)
{
    assign_args a;
    int r = parse_assign(argc, argv, &a);
    if (r)
        return r > 0 ? EXIT_OK : EXIT_USAGE;
    const tl_problem *p = cli_problem(a.problem);
    if (!p)
        return EXIT_USAGE;
    tl_variants v;
    if (cli_variants(p, &v) != 0)
        return EXIT_USAGE;
    size_t nv = v.count;
    tl_variants_free(&v);
    if (nv == 0)
        return cli_fail(EXIT_USAGE,
                        "assign: %s has no variants to assign (the labs with variants: see "
                        "'trajlab list')", p->id);
    tl_class_list l;
    tl_error err;
    if (tl_class_list_read(a.students, &l, &err) != TL_OK)
        return cli_fail_error(EXIT_USAGE, &err);
    size_t *variant = malloc(l.count * sizeof *variant);
    int st = EXIT_COMPUTE;
    if (!variant)
        cli_fail(EXIT_COMPUTE, "%s", "out of memory");
    else if (tl_class_assign(l.count, nv, a.seed, variant, &err) != TL_OK)
        cli_fail_error(EXIT_COMPUTE, &err);
    else
        st = write_out(&a, &l, variant);
    free(variant);
    tl_class_list_free(&l);
    return st;
}
