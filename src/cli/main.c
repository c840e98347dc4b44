/* trajlab: entry point and the subcommand table. */
#include <config.h>

#include <getopt.h>
#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli.h"
#include "io/cleanup.h"
#include "io/safetext.h"
#include "render/render.h"
#include "ui/ui.h"

static int cmd_help(int argc, char **argv);

static const cli_cmd commands[] = {
    {"list", "[--json]", N_("list the problems (lab works and computer tasks)"), cmd_list},
    {"variants", "ID [--json]", N_("list the variants of a problem"), cmd_variants},
    {"tasks", "[ID] [--json]", N_("list the book's computer tasks (of one problem: with statements)"),
     cmd_tasks},
    {"show", "ID [--variant N | --task T] [--json]",
     N_("show a problem's parameters with values, units and kinds"), cmd_show},
    {"run", "ID [--variant N | --task T] [--set NAME=VALUE]... [--method ID] [--out DIR] "
            "[--format png|svg|pdf] [--table FILE] [--json [--series]] [--record FILE] "
            "[--csv portable|ru]",
     N_("run a problem; print the summary; write CSV and figures with --out"), cmd_run},
    {"report", "ID [--variant N | --task T] [--student NAME] [--set NAME=VALUE]... "
               "[--method ID] [--table FILE] --out DIR",
     N_("write a lab report (Markdown and PDF, with captioned figures) into DIR"), cmd_report},
    {"replay", "FILE [--tolerance REL]",
     N_("recompute a run's record and report whether every result and file matches"),
     cmd_replay},
    {"assign", "--students FILE --problem ID [--seed N] [--out FILE]",
     N_("give each student of a class list a variant, spread evenly (CSV)"), cmd_assign},
    {"key", "ID [--out DIR] [--method ID] [--format png|svg|pdf]",
     N_("write the answer key: every variant's report quantities, tables and figures"),
     cmd_key},
    {"check", "ID [--variant N | --task T] --answer NAME=VALUE... [--method ID] [--reveal]",
     N_("check a student's answers against trajlab's results (exit 1 if some are wrong)"),
     cmd_check},
    {"help", "[COMMAND | ID]", N_("show this help, a command's, or the theory page of problem ID"),
     cmd_help},
};

/* The command's arguments when one of them holds bytes that must not
 * reach the terminal raw: getopt then keeps quiet (opterr = 0) and
 * cli_usage_error says what it would have, escaped. */
static char **quiet_argv;
static int quiet_argc, messages; /* messages: printed so far */

static int unsafe_word(const char *w)
{
    char buf[4 * 4096 + 1];
    return strcmp(tl_safe_text(w, buf, sizeof buf, 0), w) != 0;
}

static void quiet_getopt(int argc, char **argv)
{
    for (int i = 0; i < argc; i++)
        if (unsafe_word(argv[i])) {
            opterr = 0;
            quiet_argv = argv;
            quiet_argc = argc;
            return;
        }
}

/* getopt's message for the option it has just refused: the word before
 * optind for a long option (optopt 0: unknown; else its argument is
 * missing, or given to one that takes none), optopt for a short one. The
 * command's name stays as typed (as a string argument of cli_fail it
 * would be translated). */
static void option_message(const char *cmd)
{
    const char *w = optind > 0 && optind <= quiet_argc ? quiet_argv[optind - 1] : "";
    char msg[1024], name[256];
    if (strncmp(w, "--", 2) == 0) {
        size_t n = strcspn(w, "=");
        snprintf(name, sizeof name, "%.*s", (int)(n < sizeof name ? n : sizeof name - 1), w);
        if (!optopt)
            snprintf(msg, sizeof msg, _("%s: unrecognized option '%s'"), cmd, name);
        else if (w[n])
            snprintf(msg, sizeof msg, _("%s: option '%s' doesn't allow an argument"), cmd, name);
        else
            snprintf(msg, sizeof msg, _("%s: option '%s' requires an argument"), cmd, name);
    } else {
        name[0] = (char)optopt;
        name[1] = '\0';
        snprintf(msg, sizeof msg, _("%s: invalid option, or its argument is missing -- '%s'"),
                 cmd, name);
    }
    cli_fail(0, "%s", msg);
}

int cli_fail(int status, const char *fmt, ...)
{
    messages++;
    char text[1024], said[1024];
    tl_msg_parts parts;
    va_list ap;
    va_start(ap, fmt);
    tl_msg_vset(text, sizeof text, &parts, fmt, ap);
    va_end(ap);
    tl_msg_say(text, &parts, tl_app_tr, said, sizeof said);
    cli_say(said);
    return status;
}

int cli_fail_error(int status, const tl_error *err)
{
    messages++;
    char said[TL_MSG_MAX];
    cli_say(tl_app_say_error(err, said, sizeof said));
    return status;
}

int cli_usage_error(const char *cmd)
{
    if (quiet_argv && !messages)
        option_message(cmd);
    fprintf(stderr, _("Try 'trajlab %s --help' for more information.\n"), cmd);
    return EXIT_USAGE;
}

static void usage(FILE *f)
{
    fputs(_("Usage: trajlab [COMMAND [ARGS]...]\n"
            "Spacecraft trajectory labs of Savinov (2007): computations and figures.\n"
            "With no command, start the terminal interface.\n\nCommands:\n"), f);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-9s %s\n            %s\n", commands[i].name, commands[i].args,
                _(commands[i].summary));
    fprintf(f, _("\nOptions:\n"
               "  --lang LANG    language of the interface, the output and the figures:\n"
               "                 en, ru (anywhere on the line; LANGUAGE=ru works too)\n"
               "  -h, --help     display this help and exit\n"
               "  -V, --version  output version information and exit\n\n"
               "Environment:\n"
               "  TRAJLAB_DATA   directory of the data (variants/, maps/); default %s\n\n"
               "Exit status: 0 success, 1 the computation cannot be done, "
               "2 usage error or invalid parameter.\n"),
            TL_DATADIR);
}

/* `help` alone: the whole help; `help COMMAND`: that command's --help;
 * `help ID`: the theory page of a problem (a command's name wins); any
 * other word is a usage error (exit 2), as an unknown command is. */
static int cmd_help(int argc, char **argv)
{
    if (argc < 2) {
        usage(stdout);
        return EXIT_OK;
    }
    if (argc > 2)
        return cli_fail(EXIT_USAGE, "help: one command at a time, not '%s'", argv[2]);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(argv[1], commands[i].name) == 0) {
            if (commands[i].fn == cmd_help)
                return cmd_help(1, argv);
            static char help_opt[] = "--help";
            char *args[] = {argv[1], help_opt, NULL};
            return commands[i].fn(2, args);
        }
    int page = cli_help_page(argv[1]);
    if (page >= 0)
        return page;
    char names[512] = "", ids[1024] = "";
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", i ? ", " : "",
                 commands[i].name);
    size_t np = 0;
    const tl_problem *const *all = tl_registry(&np);
    for (size_t i = 0; i < np; i++)
        snprintf(ids + strlen(ids), sizeof ids - strlen(ids), "%s%s", i ? ", " : "",
                 all[i]->id);
    return cli_fail(EXIT_USAGE,
                    "help: '%s' is neither a command nor a problem; the commands are: %s; "
                    "the problems are: %s",
                    argv[1], names, ids);
}

static int version(void)
{
    printf("%s\n"
           "Copyright (C) 2026 the trajlab authors.\n"
           "Models and variants: Yu. G. Savinov, Analysis and optimization of spacecraft\n"
           "trajectories (2007). Coastlines: Natural Earth (public domain).\n",
           PACKAGE_STRING);
    return EXIT_OK;
}

/* A failed write to stdout (a full disk, a closed pipe) must fail the run. */
static int close_stdout(int status)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s", _("trajlab: write error on standard output\n"));
        return status == EXIT_OK ? EXIT_COMPUTE : status;
    }
    return status;
}

static int no_command(void)
{
    /* On a terminal: the interface. Otherwise (a pipe, a file, cron) the
     * bare command shows what there is and how to run it. */
    if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
        return tl_ui_main();
    printf(_("trajlab %s: the terminal interface needs a terminal; the batch commands work.\n\n"),
           PACKAGE_VERSION);
    static char list[] = "list";
    char *argv[] = {list, NULL};
    int st = cmd_list(1, argv);
    fputs(_("\nExample: trajlab run groundtrack --variant 7 --out trajlab-out\n"
            "More: trajlab --help\n"), stdout);
    return st;
}

/* --lang LANG (or --lang=LANG) anywhere on the command line: the
 * language of the interface and of the words the figures add. It is taken
 * out of argv (before the command's own options are read, which do not
 * know it); an argument after "--" is left alone. Returns the new argc,
 * or -1 after an error message. */
static int lang_option(int argc, char **argv)
{
    int out = 1;
    for (int i = 1; i < argc; i++) {
        const char *v = NULL;
        if (strcmp(argv[i], "--") == 0) {
            while (i < argc)
                argv[out++] = argv[i++];
            break;
        }
        if (strncmp(argv[i], "--lang=", 7) == 0)
            v = argv[i] + 7;
        else if (strcmp(argv[i], "--lang") == 0)
            v = i + 1 < argc ? argv[++i] : "";
        if (!v) {
            argv[out++] = argv[i];
            continue;
        }
        if (strcmp(v, "en") != 0 && strcmp(v, "ru") != 0)
            return cli_fail(-1, "--lang \"%s\": allowed en, ru", v);
        tl_app_set_lang(v);
    }
    argv[out] = NULL;
    return out;
}

static int dispatch(int argc, char **argv)
{
    if ((argc = lang_option(argc, argv)) < 0)
        return EXIT_USAGE;
    if (argc < 2)
        return no_command();
    /* a batch command removes its temporary files when it is stopped */
    tl_cleanup_catch_signals();
    const char *a = argv[1];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        return cmd_help(0, NULL);
    if (strcmp(a, "--version") == 0 || strcmp(a, "-V") == 0)
        return version();
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(a, commands[i].name) == 0) {
            quiet_getopt(argc - 1, argv + 1);
            return commands[i].fn(argc - 1, argv + 1);
        }
    if (a[0] == '-')
        cli_fail(EXIT_USAGE, "unrecognized option '%s'", a);
    else
        cli_fail(EXIT_USAGE, "unknown command '%s'", a);
    fprintf(stderr, "Try 'trajlab --help' for more information.\n");
    return EXIT_USAGE;
}

int main(int argc, char **argv)
{
    setlocale(LC_ALL, "");
    /* numbers are read and written with a decimal point in every locale */
    setlocale(LC_NUMERIC, "C");
    int status = close_stdout(dispatch(argc, argv));
    if (argc >= 2) /* the interface cleans up after itself */
        tl_render_shutdown();
    return status;
}
