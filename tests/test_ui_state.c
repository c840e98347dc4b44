/* The parts of the terminal interface that need no terminal: the session
 * state file (format, forgiving parser, path, atomic save), the form's
 * model (variants, validation with the reasons, edits, restore, the table
 * input with its session line), the book's
 * table of contents over the registry, and the text helpers (widths,
 * fitting, wrapping, ASCII fallbacks). */
#include "check_tap.h"

#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "problem.h"
#include "ui/ui-book.h"
#include "ui/ui-model.h"
#include "ui/ui-state.h"
#include "ui/ui-text.h"

static const tl_problem *gt(void)
{
    return tl_problem_find("groundtrack");
}

/* ---- the state file ---------------------------------------------------- */

START_TEST(state_round_trips)
{
    ui_state a, b;
    char buf[4096];
    ui_state_init(&a);
    snprintf(a.problem, sizeof a.problem, "groundtrack");
    a.variant = 7;
    a.nset = 2;
    snprintf(a.set[0].name, sizeof a.set[0].name, "e");
    snprintf(a.set[0].value, sizeof a.set[0].value, "0.3");
    snprintf(a.set[1].name, sizeof a.set[1].name, "p");
    snprintf(a.set[1].value, sizeof a.set[1].value, "%.17g", 1.0 / 3.0);
    snprintf(a.task, sizeof a.task, "1.2");
    snprintf(a.method, sizeof a.method, "book");
    snprintf(a.table, sizeof a.table, "/home/student/task 4.4/roll.csv");
    snprintf(a.export_dir, sizeof a.export_dir, "/tmp/my report/out");
    snprintf(a.format, sizeof a.format, "svg");
    size_t n = ui_state_format(&a, buf, sizeof buf);
    ck_assert(strstr(buf, "\ntable /home/student/task 4.4/roll.csv\n") != NULL);
    ck_assert_uint_lt(n, sizeof buf);
    ck_assert_uint_eq(n, strlen(buf));
    ui_state_init(&b);
    ck_assert_int_eq(ui_state_parse(buf, n, &b), 0);
    ck_assert_str_eq(b.problem, "groundtrack");
    ck_assert_uint_eq(b.variant, 7);
    ck_assert_uint_eq(b.nset, 2);
    ck_assert_str_eq(b.set[1].name, "p");
    double third;
    ck_assert_str_eq(b.set[0].value, "0.3");
    ck_assert(tl_parse_number(b.set[1].value, &third) == TL_OK && third == 1.0 / 3.0); /* exact */
    ck_assert_str_eq(b.task, "1.2");
    ck_assert_str_eq(b.method, "book");
    ck_assert_str_eq(b.table, "/home/student/task 4.4/roll.csv"); /* spaces kept */
    ck_assert_str_eq(b.export_dir, "/tmp/my report/out");
    /* no table: no table line */
    a.table[0] = '\0';
    ui_state_format(&a, buf, sizeof buf);
    ck_assert(strstr(buf, "table") == NULL);
    ck_assert_str_eq(b.format, "svg");
}
END_TEST

START_TEST(state_format_measures_like_snprintf)
{
    ui_state a;
    char small[10];
    ui_state_init(&a);
    size_t need = ui_state_format(&a, NULL, 0);
    ck_assert_uint_eq(ui_state_format(&a, small, sizeof small), need);
    ck_assert_uint_eq(strlen(small), sizeof small - 1);
}
END_TEST

START_TEST(state_parser_skips_damage)
{
    const char *t = "# comment\r\n"
                    "trajlab-session 1\n"
                    "problem groundtrack\n"
                    "variant seven\n"          /* bad number */
                    "variant 7\n"
                    "set e\n"                  /* no value */
                    "set e 0,25\n"             /* decimal comma */
                    "set e; rm -rf 1\n"        /* bad name */
                    "set p 1 2\n"              /* an invalid edit as typed: kept */
                    "set i \xd0\n"              /* not UTF-8 */
                    "set n 1\x1b[31m\n"         /* a control byte */
                    "method ../x\n"            /* bad id */
                    "task 1 2\n"               /* bad id */
                    "format gif\n"             /* unknown format */
                    "export-dir \n"            /* empty */
                    "colour blue\n"            /* unknown key */
                    "problem ../../etc\n"      /* bad id */
                    " leading space\n"
                    "\n";
    ui_state s;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(t, strlen(t), &s), 12);
    ck_assert_str_eq(s.problem, "groundtrack");
    ck_assert_uint_eq(s.variant, 7);
    ck_assert_uint_eq(s.nset, 2);
    ck_assert_str_eq(s.set[0].value, "0,25"); /* read by the kind at the restore */
    ck_assert_str_eq(s.set[1].value, "1 2");
    ck_assert_str_eq(s.method, "");
    ck_assert_str_eq(s.task, "");
    ck_assert_str_eq(s.format, "png");
    ck_assert_str_eq(s.export_dir, "./trajlab-out/");
}
END_TEST

START_TEST(state_table_goes_with_its_problem)
{
    const char *t = "trajlab-session 1\n"
                    "table /before/any/problem.csv\n" /* no problem yet: skipped */
                    "problem entry2d\n"
                    "table \n"                        /* empty: skipped */
                    "table /home/s/roll.csv\r\n"      /* CRLF: the CR is not the path's */
                    "tablex /home/s/other.csv\n"      /* unknown key */
                    "variant 3\n";
    ui_state s;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(t, strlen(t), &s), 3);
    ck_assert_str_eq(s.problem, "entry2d");
    ck_assert_str_eq(s.table, "/home/s/roll.csv");
    ck_assert_uint_eq(s.variant, 3);
    /* a later problem line starts afresh: the table was the other one's */
    const char *u = "problem groundtrack\n";
    ck_assert_int_eq(ui_state_parse(u, strlen(u), &s), 0);
    ck_assert_str_eq(s.table, "");
    /* a path too long for the state is skipped, not cut */
    char big[UI_STATE_PATH_MAX + 64];
    int n = snprintf(big, sizeof big, "problem entry2d\ntable /");
    memset(big + n, 'a', UI_STATE_PATH_MAX);
    big[n + UI_STATE_PATH_MAX] = '\n';
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(big, (size_t)n + UI_STATE_PATH_MAX + 1, &s), 1);
    ck_assert_str_eq(s.table, "");
    /* without a problem the state writes no table */
    char buf[512];
    ui_state_init(&s);
    snprintf(s.table, sizeof s.table, "/x.csv");
    ui_state_format(&s, buf, sizeof buf);
    ck_assert(strstr(buf, "table") == NULL);
}
END_TEST

/* The export screen's unchecked figures (issue 13): "export-skip ID LIST"
 * is read back as written, and malformed values are skipped. */
START_TEST(state_keeps_the_figures_left_out)
{
    const char *t = "trajlab-session 1\n"
                    "export-skip entry\n"            /* no list: skipped */
                    "export-skip entry hv;rm\n"      /* not a list of names: skipped */
                    "export-skip  hv\n"              /* no problem: skipped */
                    "export-skip entry hv,ablation\n";
    ui_state s;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(t, strlen(t), &s), 3);
    ck_assert_str_eq(s.export_skip, "entry hv,ablation");
    char buf[1024];
    ui_state_format(&s, buf, sizeof buf);
    ck_assert_msg(strstr(buf, "\nexport-skip entry hv,ablation\n") != NULL, "%s", buf);
    ui_state_init(&s);
    ck_assert_str_eq(s.export_skip, "");
    ui_state_format(&s, buf, sizeof buf);
    ck_assert(strstr(buf, "export-skip") == NULL);
}
END_TEST

START_TEST(state_parser_survives_every_byte_mutation)
{
    char good[512], buf[512];
    ui_state a, s;
    ui_state_init(&a);
    snprintf(a.problem, sizeof a.problem, "groundtrack");
    a.variant = 3;
    a.nset = 1;
    snprintf(a.set[0].name, sizeof a.set[0].name, "e");
    snprintf(a.set[0].value, sizeof a.set[0].value, "0.5");
    snprintf(a.method, sizeof a.method, "book");
    size_t n = ui_state_format(&a, good, sizeof good);
    static const char bytes[] = {'\0', '\n', ' ', '=', 'x', '9', '-', '\xff', '\xd0'};
    for (size_t i = 0; i < n; i++)
        for (size_t b = 0; b < sizeof bytes; b++) {
            memcpy(buf, good, n);
            buf[i] = bytes[b];
            ui_state_init(&s);
            ui_state_parse(buf, n, &s);
            ck_assert_uint_le(s.nset, TL_MAX_PARAMS);
            ck_assert_uint_lt(strlen(s.problem), sizeof s.problem);
        }
    /* a line far too long is skipped, not cut */
    char *big = malloc(100000);
    memset(big, 'a', 99999);
    memcpy(big, "problem ", 8);
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(big, 99999, &s), 1);
    ck_assert_str_eq(s.problem, "");
    free(big);
}
END_TEST

START_TEST(state_path_follows_xdg)
{
    char p[UI_STATE_PATH_MAX];
    setenv("HOME", "/home/student", 1);
    setenv("XDG_STATE_HOME", "/var/state", 1);
    ck_assert_int_eq(ui_state_path(p, sizeof p), 0);
    ck_assert_str_eq(p, "/var/state/trajlab/session");
    setenv("XDG_STATE_HOME", "relative/is/ignored", 1);
    ck_assert_int_eq(ui_state_path(p, sizeof p), 0);
    ck_assert_str_eq(p, "/home/student/.local/state/trajlab/session");
    unsetenv("XDG_STATE_HOME");
    ck_assert_int_eq(ui_state_path(p, sizeof p), 0);
    ck_assert_str_eq(p, "/home/student/.local/state/trajlab/session");
    unsetenv("HOME");
    ck_assert_int_eq(ui_state_path(p, sizeof p), -1);
    setenv("HOME", "/h", 1);
    ck_assert_int_eq(ui_state_path(p, 5), -1);
}
END_TEST

START_TEST(state_saves_atomically_and_loads)
{
    char dir[] = "/tmp/test_ui_stateXXXXXX", path[512], cmd[600];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/deep/er/trajlab/session", dir);
    ui_state a, b;
    tl_error err;
    ui_state_init(&a);
    snprintf(a.problem, sizeof a.problem, "groundtrack");
    a.variant = 12;
    ck_assert_int_eq(ui_state_load(path, &a, &err), TL_OK); /* missing: no error */
    ck_assert_uint_eq(a.variant, 12);
    ck_assert_msg(ui_state_save(path, &a, &err) == TL_OK, "%s", err.msg);
    ui_state_init(&b);
    ck_assert_int_eq(ui_state_load(path, &b, &err), TL_OK);
    ck_assert_uint_eq(b.variant, 12);
    /* nothing but the file itself is left in its directory */
    snprintf(cmd, sizeof cmd, "test \"$(ls -A '%s/deep/er/trajlab')\" = session", dir);
    ck_assert_int_eq(system(cmd), 0);
    /* a directory that cannot be made: an error naming the path, no file */
    char bad[600];
    snprintf(bad, sizeof bad, "%s/deep/er/trajlab/session/x/session", dir);
    ck_assert_int_eq(ui_state_save(bad, &a, &err), TL_EINFEASIBLE);
    ck_assert(strstr(err.msg, bad) != NULL);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

/* ---- the model of the form --------------------------------------------- */

START_TEST(model_opens_variant_one_and_switches)
{
    ui_model m;
    tl_error err;
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    ck_assert_str_eq(m.load_err, "");
    ck_assert_uint_eq(m.vars.count, 20);
    ck_assert_uint_eq(m.variant, 1);
    ck_assert_int_eq(ui_model_variant(&m, 7, &err), TL_OK);
    ck_assert_str_eq(m.text[3], "25000");
    ck_assert_str_eq(m.text[4], "0.05");
    ck_assert_uint_eq(ui_model_nedited(&m), 0);
    ck_assert_ptr_null(ui_model_block(&m));
    ck_assert_int_eq(ui_model_variant(&m, 21, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "variant = 21 is out of range: allowed 1 <= variant <= 20");
    ck_assert_uint_eq(m.variant, 7);
    ui_model_close(&m);
}
END_TEST

START_TEST(model_refuses_with_the_reason)
{
    ui_model m;
    tl_error err;
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    ui_model_variant(&m, 7, &err);
    ck_assert_int_eq(ui_model_set_text(&m, 4, " 1.5 "), TL_EINVAL);
    ck_assert_str_eq(m.err[4], "e = 1.5 is out of range: allowed 0 <= e < 1");
    ck_assert(m.val[4] == 0.05); /* the last valid value stays */
    ck_assert_str_eq(m.text[4], "1.5");
    ck_assert_str_eq(ui_model_block(&m), m.err[4]);
    ck_assert_int_eq(ui_model_edited(&m, 4), 1);
    ck_assert_int_eq(ui_model_set_text(&m, 4, "abc"), TL_EINVAL);
    ck_assert_str_eq(m.err[4], "e = \"abc\" is not a number: allowed 0 <= e < 1");
    ck_assert_int_eq(ui_model_set_text(&m, 4, ""), TL_EINVAL);
    ck_assert_str_eq(m.err[4], "e: enter a value: allowed 0 <= e < 1");
    ck_assert_int_eq(ui_model_set_text(&m, 4, "0,3"), TL_OK); /* a decimal comma */
    ck_assert_str_eq(m.err[4], "");
    ck_assert_str_eq(m.text[4], "0.3");
    ck_assert(m.val[4] == 0.3);
    ck_assert_ptr_null(ui_model_block(&m));
    ck_assert_uint_eq(ui_model_nedited(&m), 1);
    ck_assert_int_eq(m.dirty, 1);
    ui_model_reset_field(&m, 4);
    ck_assert_uint_eq(ui_model_nedited(&m), 0);
    ui_model_close(&m);
}
END_TEST

START_TEST(model_runs_the_problems_own_check)
{
    ui_model m;
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    int step = tl_param_find(gt()->params, gt()->nparams, "step");
    ck_assert_int_eq(ui_model_set_text(&m, (size_t)step, "1e-7"), TL_OK);
    ck_assert(strstr(m.cross, "periods = ") != NULL && strstr(m.cross, "step = 1e-07") != NULL);
    ck_assert_ptr_nonnull(ui_model_block(&m));
    ui_model_reset(&m);
    ck_assert_str_eq(m.cross, "");
    ck_assert_ptr_null(ui_model_block(&m));
    ui_model_close(&m);
}
END_TEST

START_TEST(model_saves_and_restores_edits)
{
    ui_model m, r;
    ui_state s;
    tl_error err;
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    ui_model_variant(&m, 7, &err);
    ui_model_set_text(&m, 3, "26000");
    ui_model_set_text(&m, 4, "1.5"); /* invalid: saved as typed (issue 14) */
    ui_state_init(&s);
    ui_model_save(&m, &s);
    ck_assert_str_eq(s.problem, "groundtrack");
    ck_assert_uint_eq(s.variant, 7);
    ck_assert_uint_eq(s.nset, 2);
    ck_assert_str_eq(s.set[1].name, "e");
    ck_assert_str_eq(s.set[1].value, "1.5");
    ck_assert_str_eq(s.method, "accurate"); /* the default method too */
    ck_assert_str_eq(s.set[0].name, "p");
    /* restore into a fresh model: a name it does not have is skipped, a
       text its field does not take comes back invalid, with the reason */
    ck_assert_str_eq(s.set[0].value, "26000");
    snprintf(s.set[1].name, sizeof s.set[1].name, "nosuch");
    snprintf(s.set[1].value, sizeof s.set[1].value, "1");
    snprintf(s.set[2].name, sizeof s.set[2].name, "e");
    snprintf(s.set[2].value, sizeof s.set[2].value, "7"); /* out of range */
    snprintf(s.set[3].name, sizeof s.set[3].name, "i");
    snprintf(s.set[3].value, sizeof s.set[3].value, "nan"); /* not a number */
    s.nset = 4;
    ui_model_open(&r, gt(), getenv("TRAJLAB_DATA"));
    ck_assert_uint_eq(ui_model_restore(&r, &s), 3);
    ck_assert_str_eq(r.dropped, "nosuch=1");
    ck_assert_uint_eq(r.variant, 7);
    ck_assert(r.val[3] == 26000 && r.val[4] == 0.05);
    ck_assert_str_eq(r.text[3], "26000");
    ck_assert_str_eq(r.text[4], "7");
    ck_assert_str_eq(r.err[4], "e = 7 is out of range: allowed 0 <= e < 1");
    ck_assert(r.err[1][0] != '\0'); /* i = nan */
    ck_assert_ptr_nonnull(ui_model_block(&r)); /* no run until corrected */
    ck_assert_int_eq(r.dirty, 1); /* not exported in this session: quit asks */
    ck_assert_uint_eq(ui_model_nedited(&r), 3);
    /* another problem's state, or a variant out of range: nothing applies */
    s.variant = 99;
    ck_assert_uint_eq(ui_model_restore(&r, &s), 0);
    snprintf(s.problem, sizeof s.problem, "entry");
    s.variant = 7;
    ck_assert_uint_eq(ui_model_restore(&r, &s), 0);
    ui_model_close(&m);
    ui_model_close(&r);
}
END_TEST

/* ---- parameter kinds, tasks and methods, over a fixture schema -------- */

static const tl_choice fx_options[] = {
    {"flat", "flat Earth", 0}, {"central", "central field", 1}, {"j2", "with J2", 2}};

enum { FX_A, FX_G, FX_SW, FX_SPAN, FX_SPAN_HI, FX_N };

static const tl_param_def fx_params[] = {
    [FX_A] = {"a", "length", "a", "km", 1000, 1, 0, 10, 0, NULL, NULL},
    [FX_G] = {"g", "gravity model", "g", "", 1, 1, 0, 2, 0, NULL, NULL, TL_PK_CHOICE,
              fx_options, 3},
    [FX_SW] = {"sw", "aim at the target", "sw", "", 1, 0, 0, 1, 0, NULL, NULL, TL_PK_SWITCH},
    [FX_SPAN] = {"span", "swept angle", "phi", "rad", 1, 0, 0, 2, 0, NULL, NULL,
                 TL_PK_INTERVAL},
    [FX_SPAN_HI] = {"span_hi", "swept angle, end", "phi2", "rad", 1, 1, 0, 2, 0, NULL, NULL,
                    TL_PK_INTERVAL_END},
};

/* numbers for the choice and the switch: the preset reads as before the kinds */
static const tl_preset fx_presets[] = {
    {"9.1", "A task", "Do this with that.", "a=2 g=2 sw=1", "book"},
};

static const tl_problem fx = {
    .id = "fixture", .chapter = 5, .section = "5.1", .kind = "task", .title = "Fixture",
    .about = "a schema of every kind", .params = fx_params, .nparams = FX_N,
    TL_METHODS_STANDARD, .presets = fx_presets, .npresets = 1,
};

START_TEST(model_fields_by_kind)
{
    ui_model m;
    ui_model_open(&m, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_ptr_eq(m.p, &fx);
    ck_assert_int_eq(ui_model_is_field(&m, FX_SPAN), 1);
    ck_assert_int_eq(ui_model_is_field(&m, FX_SPAN_HI), 0); /* no field of its own */
    ck_assert_int_eq(ui_model_option(&m, FX_G), 1);
    /* the pick list's Right/Left: around the options */
    ck_assert_int_eq(ui_model_cycle(&m, FX_G, 1), TL_OK);
    ck_assert(m.val[FX_G] == 2);
    ck_assert_int_eq(ui_model_cycle(&m, FX_G, 1), TL_OK);
    ck_assert(m.val[FX_G] == 0);
    ck_assert_int_eq(ui_model_cycle(&m, FX_G, -1), TL_OK);
    ck_assert(m.val[FX_G] == 2);
    ck_assert_int_eq(m.dirty, 1);
    ck_assert_int_eq(ui_model_pick(&m, FX_G, 0), TL_OK);
    ck_assert(m.val[FX_G] == 0);
    ck_assert_int_eq(ui_model_pick(&m, FX_G, 3), TL_EINVAL);
    ck_assert(m.val[FX_G] == 0);
    /* a switch toggles; a number does not cycle */
    ck_assert_int_eq(ui_model_cycle(&m, FX_SW, 1), TL_OK);
    ck_assert(m.val[FX_SW] == 1);
    ck_assert_int_eq(ui_model_cycle(&m, FX_SW, -1), TL_OK);
    ck_assert(m.val[FX_SW] == 0);
    ck_assert_int_eq(ui_model_cycle(&m, FX_A, 1), TL_EINVAL);
    ck_assert_uint_eq(ui_model_nedited(&m), 1); /* g: flat, not the default central */
    ck_assert_int_eq(ui_model_edited(&m, FX_G), 1);
    ui_model_reset_field(&m, FX_G);
    ck_assert_uint_eq(ui_model_nedited(&m), 0);
    ck_assert_int_eq(ui_model_set_text(&m, FX_SPAN_HI, "1"), TL_EINVAL);
    ui_model_close(&m);
}
END_TEST

START_TEST(model_reads_each_kind_by_its_text)
{
    ui_model m;
    ui_model_open(&m, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_str_eq(m.text[FX_G], "central");
    ck_assert_str_eq(m.text[FX_SW], "off");
    ck_assert_str_eq(m.text[FX_SPAN], "0..1");
    ck_assert_int_eq(ui_model_set_text(&m, FX_G, "j2"), TL_OK);
    ck_assert(m.val[FX_G] == 2);
    ck_assert_int_eq(ui_model_set_text(&m, FX_G, "round"), TL_EINVAL);
    ck_assert(strstr(m.err[FX_G], "flat") != NULL); /* the message names the options */
    ck_assert(m.val[FX_G] == 2);
    ck_assert_int_eq(ui_model_set_text(&m, FX_SW, "on"), TL_OK);
    ck_assert(m.val[FX_SW] == 1);
    /* an interval: one text, both values */
    ck_assert_int_eq(ui_model_set_text(&m, FX_SPAN, " 0.5..1.5 "), TL_OK);
    ck_assert(m.val[FX_SPAN] == 0.5 && m.val[FX_SPAN_HI] == 1.5);
    ck_assert_str_eq(m.text[FX_SPAN], "0.5..1.5");
    ck_assert_int_eq(ui_model_set_text(&m, FX_SPAN, "1.5..0.5"), TL_EINVAL);
    ck_assert_str_ne(m.err[FX_SPAN], "");
    ck_assert(m.val[FX_SPAN] == 0.5 && m.val[FX_SPAN_HI] == 1.5); /* the last valid one */
    ck_assert_int_eq(ui_model_set_text(&m, FX_SPAN, "0..2"), TL_OK);
    ck_assert_uint_eq(ui_model_nedited(&m), 3); /* g, sw, the interval once */
    ui_model_reset_field(&m, FX_SPAN);
    ck_assert(m.val[FX_SPAN] == 0 && m.val[FX_SPAN_HI] == 1);
    ui_model_close(&m);
}
END_TEST

START_TEST(model_session_keeps_kinds_by_name)
{
    ui_model m, r;
    ui_state s, back;
    char buf[4096];
    ui_model_open(&m, &fx, getenv("TRAJLAB_DATA"));
    ui_model_pick(&m, FX_G, 0);
    ui_model_cycle(&m, FX_SW, 1);
    ui_model_set_text(&m, FX_SPAN, "0.25..1.5");
    ui_model_set_text(&m, FX_A, "3.5");
    ui_model_next_method(&m);
    ck_assert_str_eq(ui_model_method_id(&m), "book");
    ui_state_init(&s);
    ui_model_save(&m, &s);
    size_t n = ui_state_format(&s, buf, sizeof buf);
    ck_assert(strstr(buf, "\nmethod book\n") != NULL);
    ck_assert(strstr(buf, "\nset g flat\n") != NULL);
    ck_assert(strstr(buf, "\nset sw on\n") != NULL);
    ck_assert(strstr(buf, "\nset span 0.25..1.5\n") != NULL);
    ck_assert(strstr(buf, "span_hi") == NULL);
    ck_assert(strstr(buf, "\nset a 3.5\n") != NULL);
    ui_state_init(&back);
    ck_assert_int_eq(ui_state_parse(buf, n, &back), 0);
    ui_model_open(&r, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_uint_eq(ui_model_restore(&r, &back), 4);
    ck_assert_uint_eq(r.method, TL_METHOD_BOOK);
    for (size_t i = 0; i < FX_N; i++)
        ck_assert(r.val[i] == m.val[i]);
    ck_assert_uint_eq(ui_model_nedited(&r), 4);
    ui_model_close(&m);
    ui_model_close(&r);
}
END_TEST

START_TEST(model_old_session_with_numbers_loads)
{
    /* written before the kinds: a choice and a switch as numbers */
    const char *old = "trajlab-session 1\nproblem fixture\nvariant 0\n"
                      "set g 2\nset sw 1\nset a 0.5\nset g2 1\n";
    ui_state s;
    ui_model m;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(old, strlen(old), &s), 0);
    ui_model_open(&m, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_uint_eq(ui_model_restore(&m, &s), 3); /* g2: no such parameter */
    ck_assert_str_eq(m.dropped, "g2=1"); /* and said so */
    ck_assert(m.val[FX_G] == 2 && m.val[FX_SW] == 1 && m.val[FX_A] == 0.5);
    ck_assert_uint_eq(m.method, TL_METHOD_ACCURATE);
    ui_model_close(&m);
}
END_TEST

START_TEST(model_task_preset_is_the_base)
{
    ui_model m, r;
    ui_state s;
    tl_error err;
    ui_model_open(&m, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_int_eq(ui_model_task(&m, &fx_presets[0], &err), TL_OK);
    ck_assert_ptr_eq(m.task, &fx_presets[0]);
    ck_assert(m.val[FX_A] == 2 && m.val[FX_G] == 2 && m.val[FX_SW] == 1);
    ck_assert_uint_eq(m.method, TL_METHOD_BOOK); /* the task's method */
    ck_assert_uint_eq(ui_model_nedited(&m), 0);   /* edits count from the task */
    ck_assert_int_eq(ui_model_set_text(&m, FX_A, "3"), TL_OK);
    ck_assert_uint_eq(ui_model_nedited(&m), 1);
    ui_state_init(&s);
    ui_model_save(&m, &s);
    ck_assert_str_eq(s.task, "9.1");
    ck_assert_uint_eq(s.nset, 1);
    ui_model_open(&r, &fx, getenv("TRAJLAB_DATA"));
    ck_assert_uint_eq(ui_model_restore(&r, &s), 1);
    ck_assert_ptr_eq(r.task, &fx_presets[0]);
    ck_assert(r.val[FX_A] == 3 && r.val[FX_G] == 2);
    ui_model_reset(&m); /* F3: back to the task's values */
    ck_assert(m.val[FX_A] == 2);
    ck_assert_ptr_eq(m.task, &fx_presets[0]);
    /* a variant drops the task */
    ck_assert_int_eq(ui_model_variant(&m, 0, &err), TL_OK);
    ck_assert_ptr_null(m.task);
    ck_assert(m.val[FX_A] == 1);
    /* F7 back to the default method over a task that names another: kept */
    ck_assert_int_eq(ui_model_task(&m, &fx_presets[0], &err), TL_OK);
    ui_model_next_method(&m);
    ck_assert_uint_eq(m.method, TL_METHOD_ACCURATE);
    ui_state_init(&s);
    ui_model_save(&m, &s);
    ck_assert_uint_eq(ui_model_restore(&r, &s), 0);
    ck_assert_ptr_eq(r.task, &fx_presets[0]);
    ck_assert_uint_eq(r.method, TL_METHOD_ACCURATE);
    /* a task the problem does not have: nothing applies */
    snprintf(s.task, sizeof s.task, "9.99");
    ck_assert_uint_eq(ui_model_restore(&r, &s), 0);
    ui_model_close(&m);
    ui_model_close(&r);
}
END_TEST

START_TEST(model_reports_a_damaged_table)
{
    char dir[] = "/tmp/test_ui_dataXXXXXX", path[512], cmd[600];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/variants", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/variants/groundtrack.csv", dir);
    FILE *f = fopen(path, "w");
    fputs("variant,nothing\n1,2\n", f);
    fclose(f);
    ui_model m;
    ui_model_open(&m, gt(), dir);
    ck_assert(strstr(m.load_err, "groundtrack.csv:1") != NULL);
    ck_assert_uint_eq(m.variant, 0); /* the schema defaults */
    ck_assert(m.val[4] == gt()->params[4].def);
    ui_model_close(&m);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

static const tl_problem *e2d(void)
{
    return tl_problem_find("entry2d");
}

/* Writes text into dir/name; the path into path. */
static void write_file(const char *dir, const char *name, const char *text, char *path,
                       size_t len)
{
    snprintf(path, len, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

START_TEST(model_loads_replaces_and_clears_a_table)
{
    char dir[] = "/tmp/test_ui_tableXXXXXX", good[600], other[600], bad[600], cmd[700];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    write_file(dir, "roll.csv", "t [s],roll [deg]\n0,10\n100,20\n200,30\n", good, sizeof good);
    write_file(dir, "two.csv", "roll,t\n45,0\n45,1000\n", other, sizeof other);
    write_file(dir, "bad.csv", "t [s],gamma\n0,1\n", bad, sizeof bad);
    ui_model m;
    tl_error err;
    ui_model_open(&m, e2d(), getenv("TRAJLAB_DATA"));
    ck_assert_ptr_null(ui_model_table(&m));
    ck_assert_str_eq(ui_model_table_name(&m), "");
    ck_assert_msg(ui_model_load_table(&m, good, &err) == TL_OK, "%s", err.msg);
    const tl_table *t = ui_model_table(&m);
    ck_assert_ptr_nonnull(t);
    ck_assert_uint_eq(t->nrows, 3);
    ck_assert(t->data[2 * 2] == 200.0); /* t of the last row, SI */
    ck_assert_str_eq(ui_model_table_name(&m), "roll.csv");
    ck_assert_int_eq(m.table_path[0], '/'); /* absolute (the same as good but for links) */
    unsigned first = m.table_serial;
    ck_assert_uint_ne(first, 0);
    /* a file that does not load: the reason, and the table in use stays */
    ck_assert_int_ne(ui_model_load_table(&m, bad, &err), TL_OK);
    ck_assert_msg(strstr(err.msg, "bad.csv:1: roll: missing column") != NULL, "%s", err.msg);
    ck_assert_int_ne(ui_model_load_table(&m, "/nonexistent/roll.csv", &err), TL_OK);
    ck_assert_msg(strstr(err.msg, "/nonexistent/roll.csv: ") != NULL, "%s", err.msg);
    ck_assert_int_ne(ui_model_load_table(&m, dir, &err), TL_OK); /* a directory */
    ck_assert_msg(strstr(err.msg, "not a regular file") != NULL, "%s", err.msg);
    ck_assert_uint_eq(ui_model_table(&m)->nrows, 3);
    ck_assert_uint_eq(m.table_serial, first);
    /* another file replaces it (columns in any order); a reload is a new table */
    ck_assert_int_eq(ui_model_load_table(&m, other, &err), TL_OK);
    ck_assert_uint_eq(ui_model_table(&m)->nrows, 2);
    ck_assert_str_eq(ui_model_table_name(&m), "two.csv");
    ck_assert_uint_ne(m.table_serial, first);
    ui_model_clear_table(&m);
    ck_assert_ptr_null(ui_model_table(&m));
    ck_assert_str_eq(m.table_path, "");
    ck_assert_uint_eq(m.table_serial, 0);
    ui_model_close(&m);
    /* a problem without a table input refuses one */
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    ck_assert_int_eq(ui_model_load_table(&m, good, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "groundtrack takes no table input");
    ui_model_close(&m);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

START_TEST(model_keeps_the_table_in_the_session)
{
    char dir[] = "/tmp/test_ui_tableXXXXXX", good[600], cwd[600], cmd[700], buf[4096];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    write_file(dir, "roll.csv", "t [s],roll [deg]\n0,10\n100,20\n", good, sizeof good);
    ui_model m, r;
    ui_state s, back;
    tl_error err;
    /* a relative path is read from the working directory, kept absolute */
    ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
    ck_assert_int_eq(chdir(dir), 0);
    ui_model_open(&m, e2d(), getenv("TRAJLAB_DATA"));
    tl_status st = ui_model_load_table(&m, "roll.csv", &err);
    ck_assert_int_eq(chdir(cwd), 0);
    ck_assert_msg(st == TL_OK, "%s", err.msg);
    ck_assert_int_eq(m.table_path[0], '/');
    ck_assert_str_eq(ui_model_table_name(&m), "roll.csv");
    ui_state_init(&s);
    ui_model_save(&m, &s);
    ck_assert_str_eq(s.table, m.table_path);
    /* the round trip through the file text */
    size_t n = ui_state_format(&s, buf, sizeof buf);
    ui_state_init(&back);
    ck_assert_int_eq(ui_state_parse(buf, n, &back), 0);
    ck_assert_str_eq(back.table, m.table_path);
    ui_model_open(&r, e2d(), getenv("TRAJLAB_DATA"));
    ui_model_restore(&r, &back);
    ck_assert_int_eq(ui_model_restore_table(&r, &back, &err), TL_OK);
    ck_assert_uint_eq(ui_model_table(&r)->nrows, 2);
    /* the file has gone: the restore says why and nothing is in use */
    snprintf(cmd, sizeof cmd, "rm -f '%s'", good);
    ck_assert_int_eq(system(cmd), 0);
    ck_assert_int_ne(ui_model_restore_table(&r, &back, &err), TL_OK);
    ck_assert_msg(strstr(err.msg, "roll.csv: No such file") != NULL, "%s", err.msg);
    ck_assert_ptr_null(ui_model_table(&r));
    ui_model_save(&r, &s);
    ck_assert_str_eq(s.table, "");
    /* another problem's state brings no table */
    snprintf(back.problem, sizeof back.problem, "entry");
    ck_assert_int_eq(ui_model_restore_table(&r, &back, &err), TL_OK);
    ck_assert_ptr_null(ui_model_table(&r));
    ui_model_close(&m);
    ui_model_close(&r);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

/* ---- the book --------------------------------------------------------- */

START_TEST(book_has_five_chapters_and_every_problem_a_place)
{
    size_t n, np;
    const ui_chapter *ch = ui_book_chapters(&n);
    ck_assert_uint_eq(n, 5);
    ck_assert_str_eq(ch[0].title, "Launch vehicle: powered flight");
    ck_assert_str_eq(ch[1].title, "Orbits, ground tracks and manoeuvres");
    ck_assert_str_eq(ch[2].title, "Navigation");
    ck_assert_str_eq(ch[3].title, "Atmospheric entry");
    ck_assert_str_eq(ch[4].title, "Optimal control");
    ck_assert_str_eq(ch[3].title_ru, "Вход в атмосферу и посадка");
    ck_assert_uint_eq(ch[4].nsections, 10);
    ck_assert_ptr_null(ui_book_chapter(6));
    const tl_problem *const *all = tl_registry(&np);
    for (size_t i = 0; i < np; i++) {
        const ui_chapter *c = ui_book_chapter(all[i]->chapter);
        ck_assert_msg(c != NULL, "%s: chapter %d", all[i]->id, all[i]->chapter);
        int places = ui_book_holds(c, NULL, all[i]);
        for (size_t s = 0; s < c->nsections; s++)
            places += ui_book_holds(c, &c->sections[s], all[i]);
        ck_assert_msg(places == 1, "%s is in %d places", all[i]->id, places);
    }
    const ui_section *s24 = ui_book_section(ui_book_chapter(2), "2.4");
    ck_assert_ptr_nonnull(s24);
    ck_assert(ui_book_holds(ui_book_chapter(2), s24, gt()));
}
END_TEST

START_TEST(book_places_ranges_under_their_first_section)
{
    tl_problem p = *gt();
    const ui_chapter *c1 = ui_book_chapter(1);
    p.chapter = 1;
    p.section = "1.1-1.2";
    ck_assert(ui_book_holds(c1, ui_book_section(c1, "1.1"), &p));
    p.section = "A";
    ck_assert(ui_book_holds(c1, NULL, &p));
}
END_TEST

/* ---- text ------------------------------------------------------------- */

START_TEST(text_ascii_fallbacks)
{
    char buf[128];
    /* Δ before a letter is the difference "d" (issue 14: Δt is dt) */
    ui_text_conv("Ω, η0, Δt ≤ 1·2 «Трасса»", 0, buf, sizeof buf);
    ck_assert_str_eq(buf, "Omega, eta0, dt <= 1*2 \"Trassa\"");
    ui_text_conv("\xff bad", 0, buf, sizeof buf);
    ck_assert_str_eq(buf, "? bad");
    ui_text_conv("Ω", 1, buf, sizeof buf);
    ck_assert_str_eq(buf, "Ω");
    ui_text_conv("tab\there", 1, buf, sizeof buf); /* controls are dropped */
    ck_assert_str_eq(buf, "tabhere");
    ck_assert_int_eq(ui_text_width("Ω η0", 0), 10); /* "Omega eta0" */
    ck_assert_int_eq(ui_text_width("Ω η0", 1), 4);
}
END_TEST

START_TEST(text_fit_cuts_at_cells)
{
    char buf[64];
    ck_assert_int_eq(ui_text_fit("ground track", 1, 6, 0, buf, sizeof buf), 6);
    ck_assert_str_eq(buf, "groun…");
    ck_assert_int_eq(ui_text_fit("ground track", 0, 6, 0, buf, sizeof buf), 6);
    ck_assert_str_eq(buf, "groun~");
    ck_assert_int_eq(ui_text_fit("ηηη", 1, 5, 1, buf, sizeof buf), 5);
    ck_assert_str_eq(buf, "ηηη  ");
    ck_assert_int_eq(ui_text_fit("Ω", 0, 3, 0, buf, sizeof buf), 1);
    ck_assert_str_eq(buf, "~"); /* "Omega" does not fit in 3 */
    ck_assert_int_eq(ui_text_fit("abc", 1, 0, 0, buf, sizeof buf), 0);
    ck_assert_str_eq(buf, "");
    ui_text_fit("abcdef", 1, 10, 1, buf, 4); /* a small buffer: cut, terminated */
    ck_assert_str_eq(buf, "abc");
}
END_TEST

START_TEST(text_wraps_at_spaces)
{
    const char *s = "Kepler's equation (2.45) for E, the true anomaly";
    size_t next, n = ui_text_wrap(s, 20, 1, &next);
    ck_assert_uint_eq(n, 17); /* "Kepler's equation" */
    ck_assert_str_eq(s + next, "(2.45) for E, the true anomaly");
    n = ui_text_wrap("abcdefghij", 4, 1, &next); /* a long word is broken */
    ck_assert_uint_eq(n, 4);
    ck_assert_uint_eq(next, 4);
    n = ui_text_wrap("short", 20, 1, &next);
    ck_assert_uint_eq(n, 5);
    ck_assert_uint_eq(next, 5);
    n = ui_text_wrap("", 20, 1, &next);
    ck_assert_uint_eq(n, 0);
    ck_assert_uint_eq(next, 0);
    n = ui_text_wrap("one\ntwo", 20, 1, &next);
    ck_assert_uint_eq(n, 3);
    ck_assert_uint_eq(next, 4);
    n = ui_text_wrap("ΩΩΩ ΩΩ", 4, 1, &next); /* widths in cells, not bytes */
    ck_assert_uint_eq(n, 6);
    /* every text is consumed in finitely many lines, each within the width */
    const char *t = "Sub-satellite points over a number of periods: Kepler's equation";
    for (int w = 1; w < 30; w++) {
        const char *p = t;
        int lines = 0;
        while (*p && lines < 200) {
            size_t nx, k = ui_text_wrap(p, w, 1, &nx);
            char line[128];
            ui_text_copy(line, sizeof line, p, k);
            ck_assert_int_le(ui_text_width(line, 1), w);
            ck_assert_uint_gt(nx, 0);
            p += nx;
            lines++;
        }
        ck_assert_int_lt(lines, 200);
    }
}
END_TEST

START_TEST(text_utf8_decoding)
{
    uint32_t cp;
    char out[8];
    ck_assert_uint_eq(ui_utf8_next("Ω", &cp), 2);
    ck_assert_uint_eq(cp, 0x3A9);
    ck_assert_uint_eq(ui_utf8_next("\xE2\xA0\x80", &cp), 3);
    ck_assert_uint_eq(cp, 0x2800);
    ck_assert_uint_eq(ui_utf8_next("\xC0\x80", &cp), 1); /* overlong */
    ck_assert_uint_eq(cp, 0xFFFD);
    ck_assert_uint_eq(ui_utf8_next("\xE2\x28\xA1", &cp), 1); /* bad continuation */
    ck_assert_uint_eq(ui_utf8_put(0x1F600, out), 4);
    ck_assert_uint_eq(ui_utf8_next(out, &cp), 4);
    ck_assert_uint_eq(cp, 0x1F600);
    ui_text_copy(out, sizeof out, "ηηηη", 3); /* never half a character */
    ck_assert_str_eq(out, "η");
}
END_TEST

/* ---- issue 14: the session file as a reader ----------------------------- */

START_TEST(state_cut_off_line_is_not_restored)
{
    /* the file of "set e 0.5" cut after "0.": e = 0 would be another value */
    const char *t = "trajlab-session 1\nproblem groundtrack\nvariant 7\nset e 0.";
    ui_state s;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(t, strlen(t), &s), 1);
    ck_assert_uint_eq(s.variant, 7);
    ck_assert_uint_eq(s.nset, 0);
    ck_assert_str_eq(s.cut_line, "set e 0.");
    ck_assert_str_eq(s.dropped, "");
    /* a skipped line is listed, its control bytes as '?' */
    const char *u = "trajlab-session 1\nformat gif\ncolour \x1b[31m\n";
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(u, strlen(u), &s), 2);
    ck_assert_str_eq(s.dropped, "\"format gif\", \"colour ?[31m\"");
    /* the whole file: nothing dropped */
    const char *w = "trajlab-session 1\nproblem groundtrack\nset e 0.5\n";
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(w, strlen(w), &s), 0);
    ck_assert_str_eq(s.dropped, "");
    ck_assert_str_eq(s.cut_line, "");
    ck_assert_str_eq(s.set[0].value, "0.5");
}
END_TEST

/* A FIFO, a link to /dev/zero, a directory: refused at once (the test's
 * timeout fails a load that blocks or reads without end). */
START_TEST(state_load_reads_regular_files_only)
{
    char dir[] = "/tmp/test_ui_stateXXXXXX", fifo[512], zero[512];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(fifo, sizeof fifo, "%s/fifo", dir);
    snprintf(zero, sizeof zero, "%s/zero", dir);
    ck_assert_int_eq(mkfifo(fifo, 0600), 0);
    ck_assert_int_eq(symlink("/dev/zero", zero), 0);
    const char *paths[] = {fifo, zero, dir};
    const char *kinds[] = {"a FIFO", "a character device", "a directory"};
    for (int i = 0; i < 3; i++) {
        ui_state s;
        tl_error err;
        char want[600];
        ui_state_init(&s);
        ck_assert_int_eq(ui_state_load(paths[i], &s, &err), TL_EINFEASIBLE);
        snprintf(want, sizeof want, "%s: not a regular file (%s)", paths[i], kinds[i]);
        ck_assert_str_eq(err.msg, want);
    }
    char rm[600];
    snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(rm), 0);
}
END_TEST

/* The state directory is checked at the start: a path under a regular
 * file cannot be a directory, even for root. */
START_TEST(state_dir_check_names_the_directory)
{
    char dir[] = "/tmp/test_ui_stateXXXXXX", file[512], path[600], want[700];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(file, sizeof file, "%s/plain", dir);
    FILE *f = fopen(file, "w");
    ck_assert_ptr_nonnull(f);
    fclose(f);
    snprintf(path, sizeof path, "%s/trajlab/session", file);
    tl_error err;
    ck_assert_int_eq(ui_state_dir_check(path, &err), TL_EINFEASIBLE);
    snprintf(want, sizeof want, "%s/trajlab: Not a directory", file);
    ck_assert_str_eq(err.msg, want);
    snprintf(path, sizeof path, "%s/new/trajlab/session", dir);
    ck_assert_int_eq(ui_state_dir_check(path, &err), TL_OK); /* made */
    char rm[600];
    snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(rm), 0);
}
END_TEST

START_TEST(model_restore_lists_invalid_edits)
{
    const char *t = "trajlab-session 1\nproblem groundtrack\nvariant 7\n"
                    "set e 5\nset p 9000\nset nosuch 1\n";
    ui_state s;
    ui_model m;
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(t, strlen(t), &s), 0);
    ui_model_open(&m, gt(), getenv("TRAJLAB_DATA"));
    size_t applied = ui_model_restore(&m, &s);
    ck_assert_str_eq(m.dropped, "nosuch=1");
    ck_assert_uint_eq(applied, 2);
    /* e < 1: out of range, back in its field as it was, marked invalid */
    ck_assert_str_eq(m.text[4], "5");
    ck_assert_str_eq(m.err[4], "e = 5 is out of range: allowed 0 <= e < 1");
    ck_assert_int_eq(ui_model_edited(&m, 4), 1);
    /* a variant the table no longer has: it and its edits */
    const char *gone = "trajlab-session 1\nproblem groundtrack\nvariant 99\nset e 0.5\n";
    ui_state_init(&s);
    ck_assert_int_eq(ui_state_parse(gone, strlen(gone), &s), 0);
    ck_assert_uint_eq(ui_model_restore(&m, &s), 0);
    ck_assert_str_eq(m.dropped, "variant=99, e=0.5");
    ui_model_close(&m);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ui_state");
    TCase *st = tcase_create("state");
    tcase_add_test(st, state_round_trips);
    tcase_add_test(st, state_format_measures_like_snprintf);
    tcase_add_test(st, state_parser_skips_damage);
    tcase_add_test(st, state_table_goes_with_its_problem);
    tcase_add_test(st, state_keeps_the_figures_left_out);
    tcase_add_test(st, state_parser_survives_every_byte_mutation);
    tcase_add_test(st, state_path_follows_xdg);
    tcase_add_test(st, state_saves_atomically_and_loads);
    tcase_add_test(st, state_cut_off_line_is_not_restored);
    tcase_add_test(st, state_load_reads_regular_files_only);
    tcase_add_test(st, state_dir_check_names_the_directory);
    tcase_add_test(st, model_restore_lists_invalid_edits);
    suite_add_tcase(s, st);
    TCase *mo = tcase_create("model");
    tcase_add_test(mo, model_opens_variant_one_and_switches);
    tcase_add_test(mo, model_refuses_with_the_reason);
    tcase_add_test(mo, model_runs_the_problems_own_check);
    tcase_add_test(mo, model_saves_and_restores_edits);
    tcase_add_test(mo, model_reports_a_damaged_table);
    tcase_add_test(mo, model_loads_replaces_and_clears_a_table);
    tcase_add_test(mo, model_keeps_the_table_in_the_session);
    tcase_add_test(mo, model_fields_by_kind);
    tcase_add_test(mo, model_reads_each_kind_by_its_text);
    tcase_add_test(mo, model_session_keeps_kinds_by_name);
    tcase_add_test(mo, model_old_session_with_numbers_loads);
    tcase_add_test(mo, model_task_preset_is_the_base);
    suite_add_tcase(s, mo);
    TCase *bk = tcase_create("book");
    tcase_add_test(bk, book_has_five_chapters_and_every_problem_a_place);
    tcase_add_test(bk, book_places_ranges_under_their_first_section);
    suite_add_tcase(s, bk);
    TCase *tx = tcase_create("text");
    tcase_add_test(tx, text_ascii_fallbacks);
    tcase_add_test(tx, text_fit_cuts_at_cells);
    tcase_add_test(tx, text_wraps_at_spaces);
    tcase_add_test(tx, text_utf8_decoding);
    suite_add_tcase(s, tx);
    return s;
}

int main(void)
{
    setlocale(LC_ALL, "C.UTF-8"); /* wcwidth for the UTF-8 widths */
    return tl_check_main(suite());
}
