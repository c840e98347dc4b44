/* trajlab CLI: one function per subcommand, registered in main.c. */
#ifndef TL_CLI_H
#define TL_CLI_H

#include <stdio.h>

#include "app/app.h"
#include "engine/problem.h"
#include "io/variants.h"

/* Exit statuses (GNU style). */
enum { EXIT_OK = 0, EXIT_COMPUTE = 1, EXIT_USAGE = 2 };

typedef struct cli_cmd {
    const char *name;
    const char *args;    /* synopsis of the arguments */
    const char *summary; /* one line for --help */
    int (*fn)(int argc, char **argv);
} cli_cmd;

int cmd_list(int argc, char **argv);
int cmd_variants(int argc, char **argv);
int cmd_show(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_tasks(int argc, char **argv);
/* run --preview: every figure of res (or those in the comma-separated
 * list figures) as text on stdout; nonzero if one could not be drawn. */
int cli_run_preview(const tl_problem *p, const tl_result *res, const char *figures);
/* `help ID`: prints the theory page of problem id; -1 when id names no
 * problem (cmd_help.c). */
int cli_help_page(const char *id);
int cmd_replay(int argc, char **argv);
int cmd_assign(int argc, char **argv);
int cmd_key(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_report(int argc, char **argv);

/* The catalogue's translation (the language of --lang or the locale). */
#define _(s) tl_app_tr(s)
#define N_(s) s

/* Prints "trajlab: message" to stderr, in the user's language where the
 * catalogue has the format, and returns status. */
int cli_fail(int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* cli_fail with err's message, said in the user's language. */
int cli_fail_error(int status, const tl_error *err);

/* Prints "trajlab: msg" to stderr with its control bytes and ill-formed
 * UTF-8 escaped (tl_safe_text): the one printer of messages. */
void cli_say(const char *msg);
/* "wrote PATH" on stdout, the path's control bytes shown, not obeyed. */
void cli_say_wrote(const char *path);

/* The problem called id, or NULL after printing the known ids. */
const tl_problem *cli_problem(const char *id);

/* Loads the problem's variants; prints the error and returns nonzero on
 * failure (a damaged file is a usage error: exit 2). */
int cli_variants(const tl_problem *p, tl_variants *v);

/* Parses a variant number; prints an error and returns -1 if it is not a
 * positive whole number. */
long cli_variant_number(const char *text);

/* Prints s left-aligned in width columns: counts characters, not bytes,
 * so UTF-8 labels (ω_e·T, φ) and Russian words line up. */
void cli_print_padded(const char *s, int width);

/* Writes parameter k's value as JSON by its kind: a choice as its option
 * name, a switch as true/false, an interval as [lo, hi], else a number. */
void cli_json_value(FILE *f, const tl_problem *p, const double *shown, size_t k);

/* The method of p called id into *m; else prints the allowed ids and
 * returns -1. */
int cli_method(const tl_problem *p, const char *id, tl_method *m);

/* The task preset id of p; else prints the known tasks, NULL. */
const tl_preset *cli_task(const tl_problem *p, const char *id);

/* --csv STYLE, for every command that writes CSV: "portable" (0) or "ru"
 * (1: ';' and decimal commas) into *csv_ru (tl_export_opts.csv_ru);
 * else prints the allowed styles and returns -1. */
int cli_csv_style(const char *text, int *csv_ru);

/* Where a run's values come from, as run, report and check take it:
 * --variant N (-v), --task T (-k), --method ID (-m), --set NAME=VALUE
 * (-s, repeated). One parser and one builder serve the three commands. */
#define CLI_MAX_SETS 64
#define CLI_VARIANT_ALL (-2) /* run --variant all */
typedef struct cli_pick {
    long variant;     /* -1: not given (then the number used: 0 for a task) */
    const char *task; /* --task, or NULL */
    const char *method;
    const char *sets[CLI_MAX_SETS];
    size_t nsets;
    int allow_all;    /* the command takes --variant all */
    char note[256];   /* the variant's provenance: its reconstructed cells */
} cli_pick;

void cli_pick_init(cli_pick *k);
/* Option c (getopt's v, k, m, s) with its argument: 1 when it was one of
 * them, 0 when it was not, -1 after printing why arg is refused. */
int cli_pick_option(cli_pick *k, int c, const char *arg);
/* getopt_long(argc, argv, shortopts, longopts) that takes the pick's
 * options on the way: the next other option (as getopt_long returns it),
 * -1 after the last, CLI_PICK_BAD after printing why a pick's value is
 * refused. */
#define CLI_PICK_BAD (-2)
struct option;
int cli_pick_getopt(int argc, char **argv, const char *shortopts,
                    const struct option *longopts, cli_pick *k);
/* The method of origin o (its task set): method (--method) when given,
 * else the task's, else the problem's first; -1 after printing why. */
int cli_pick_method(const tl_problem *p, const char *method, tl_app_origin *o);
/* After the options: --task with --variant is refused, and exactly one
 * operand, the problem ID, into *id; -1 after printing why. */
int cli_pick_finish(const cli_pick *k, const char *cmd, int argc, char **argv,
                    const char **id);
/* The task, the method (--method, else the task's, else the first), the
 * values of the task or the variant (default 1 when p has variants,
 * else the defaults), then the edits in order: into o and shown, with
 * o->edited only when the edits change a value. -1 after printing the
 * error. */
int cli_pick_values(const tl_problem *p, cli_pick *k, tl_app_origin *o, double *shown);

/* Reports unknown options and missing arguments the getopt way. */
int cli_usage_error(const char *cmd);

#endif
