/* The shared types: parameter checks and parsing, series, results, and
 * every registered problem's descriptor (tl_problem_validate on each, and
 * on fixtures with broken figures and a conic-only figure). */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "io/variants.h"
#include "render/render.h"
#include "problem.h"
#include "render/render.h"

static const tl_param_def e_def = {"e", "eccentricity", "e", "", 1.0, 0.1, 0, 1,
                                   TL_P_MAX_OPEN, "e", NULL, TL_PK_NUMBER, NULL, 0};
static const tl_param_def n_def = {"n", "count", "n", "", 1.0, 3, 1, 10, TL_P_INTEGER, NULL,
                                   "a count of whole things", TL_PK_WHOLE, NULL, 0};

START_TEST(param_ranges_open_and_closed)
{
    tl_error err;
    ck_assert_int_eq(tl_param_check(&e_def, 0.0, &err), TL_OK);
    ck_assert_int_eq(tl_param_check(&e_def, 0.999, &err), TL_OK);
    ck_assert_int_eq(tl_param_check(&e_def, 1.0, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "e = 1 is out of range: allowed 0 <= e < 1");
    ck_assert_int_eq(tl_param_check(&e_def, -0.1, &err), TL_EINVAL);
    ck_assert_int_eq(tl_param_check(&e_def, NAN, &err), TL_EINVAL);
    ck_assert_int_eq(tl_param_check(&n_def, 2.5, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "n = 2.5 is out of range: allowed 1 <= n <= 10, a whole number "
                              "(a count of whole things)");
}
END_TEST

START_TEST(number_parsing_is_strict)
{
    double v;
    ck_assert_int_eq(tl_parse_number("0.25", &v), TL_OK);
    TL_ASSERT_NEAR(v, 0.25, 0);
    ck_assert_int_eq(tl_parse_number("0,25", &v), TL_OK); /* decimal comma */
    TL_ASSERT_NEAR(v, 0.25, 0);
    ck_assert_int_eq(tl_parse_number("-1.5e3", &v), TL_OK);
    TL_ASSERT_NEAR(v, -1500, 0);
    static const char *bad[] = {"", " ", "1x", "x1", "nan", "inf", "0x10", "1e999", "--1", "1 2", "1..2"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_msg(tl_parse_number(bad[i], &v) == TL_EINVAL, "accepted \"%s\"", bad[i]);
}
END_TEST

static const tl_column cols[] = {{"t", "time", "s", 1.0}, {"h", "height", "km", 1e3}};

START_TEST(series_store_si_and_show_units)
{
    tl_series *s = tl_series_new("a-very-long-series-name-that-does-not-fit", cols, 2);
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_lt(strlen(s->name), TL_NAME_MAX);
    for (int k = 0; k < 1000; k++) {
        double row[2] = {k, 1000.0 * k};
        ck_assert_int_eq(tl_series_append(s, row), TL_OK);
    }
    ck_assert_uint_eq(s->nrows, 1000);
    ck_assert_int_eq(tl_series_col(s, "h"), 1);
    ck_assert_int_eq(tl_series_col(s, "x"), -1);
    TL_ASSERT_NEAR(tl_series_shown(s, 999, 1), 999.0, 0);
    tl_series_free(s);
}
END_TEST

START_TEST(every_problem_is_well_formed)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    ck_assert_uint_ge(n, 1);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        ck_assert_ptr_eq(tl_problem_find(p->id), p);
        ck_assert(p->chapter >= 1 && p->chapter <= 5);
        ck_assert(p->nparams <= TL_MAX_PARAMS && p->run && p->title && p->about);
        double shown[TL_MAX_PARAMS];
        for (size_t k = 0; k < p->nparams; k++) {
            tl_error err;
            ck_assert_msg(tl_param_check(&p->params[k], p->params[k].def, &err) == TL_OK,
                          "%s: default outside its range: %s", p->id, err.msg);
            ck_assert(p->params[k].scale > 0);
            ck_assert_int_eq(tl_param_find(p->params, p->nparams, p->params[k].name), (int)k);
            shown[k] = p->params[k].def;
        }
        /* the defaults run, and every figure names series and columns that exist */
        tl_result r;
        tl_result_init(&r);
        ck_assert_msg(tl_problem_run(p, shown, NULL, &r) == TL_OK, "%s: %s", p->id, r.message);
        for (size_t f = 0; f < p->nfigures; f++)
            for (size_t c = 0; c < p->figures[f].ncurves; c++) {
                const tl_fig_curve *cv = &p->figures[f].curves[c];
                if (!cv->series)
                    continue; /* a conic drawn from summary values */
                tl_series *s = tl_result_series(&r, cv->series);
                ck_assert_msg(s != NULL, "%s: figure %s: no series %s", p->id, p->figures[f].id, cv->series);
                ck_assert(tl_series_col(s, cv->x) >= 0 && tl_series_col(s, cv->y) >= 0);
            }
        tl_result_free(&r);
    }
}
END_TEST

START_TEST(set_edits_are_validated)
{
    const tl_problem *p = tl_problem_find("groundtrack");
    double shown[TL_MAX_PARAMS];
    tl_error err;
    ck_assert_int_eq(tl_app_values(p, NULL, 0, shown, &err), TL_OK);
    ck_assert_int_eq(tl_app_set(p, shown, "e=0,5", &err), TL_OK);
    TL_ASSERT_NEAR(shown[tl_param_find(p->params, p->nparams, "e")], 0.5, 0);
    ck_assert_int_eq(tl_app_set(p, shown, "=1", &err), TL_EINVAL);
    ck_assert_int_eq(tl_app_set(p, shown, "e=", &err), TL_EINVAL);
    ck_assert_int_eq(tl_app_set(p, shown, "i=181", &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "i = 181 is out of range: allowed 0 <= i <= 180 deg");
    TL_ASSERT_NEAR(shown[tl_param_find(p->params, p->nparams, "e")], 0.5, 0); /* unchanged */
}
END_TEST

/* A stand-in catalogue: the formats and words it knows, in "Russian". */
static const char *toy_tr(const char *s)
{
    static const char *const pairs[][2] = {
        {"%s = %.10g is out of range: allowed ", "%s = %.10g вне диапазона: допустимо "},
        {", a whole number", ", целое число"},
        {" (%s)", " (%s)"},
        {"a count of whole things", "число целых вещей"},
        {"deg", "град"},
        {"%zu rows, %ld left, %d%% done, mark %c, %8.3f s", "%zu строк, осталось %ld, готово %d%%, метка %c, %8.3f с"},
        /* a wrong translation: a string where the source has a number */
        {"stage %d failed", "ступень %s отказала"},
    };
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
        if (strcmp(s, pairs[i][0]) == 0)
            return pairs[i][1];
    return s;
}

START_TEST(messages_are_said_again_in_another_language)
{
    tl_error err;
    char out[TL_MSG_MAX], want[TL_MSG_MAX];
    /* every segment translated, the string arguments too */
    ck_assert_int_eq(tl_param_check(&n_def, 2.5, &err), TL_EINVAL);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, "n = 2.5 вне диапазона: допустимо 1 <= n <= 10, целое число "
                          "(число целых вещей)");
    /* without a catalogue it is the text itself */
    tl_msg_say(err.msg, &err.parts, NULL, out, sizeof out);
    ck_assert_str_eq(out, err.msg);
    /* the unit is an argument of its own */
    static const tl_param_def i_def = {"i", "inclination", "i", "deg", 1.0, 10, 0, 180, 0,
                                       NULL, NULL, TL_PK_NUMBER, NULL, 0};
    ck_assert_int_eq(tl_param_check(&i_def, 181, &err), TL_EINVAL);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, "i = 181 вне диапазона: допустимо 0 <= i <= 180 град");
    /* each conversion formats as printf formats the translated format */
    tl_error_set(&err, TL_EINVAL, "%zu rows, %ld left, %d%% done, mark %c, %8.3f s",
                 (size_t)12, -3L, 40, 'x', 2.0 / 3.0);
    snprintf(want, sizeof want, "%zu строк, осталось %ld, готово %d%%, метка %c, %8.3f с",
             (size_t)12, -3L, 40, 'x', 2.0 / 3.0);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, want);
    /* a translation whose conversions do not fit keeps the English */
    tl_error_set(&err, TL_ESOLVER, "stage %d failed", 2);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, "stage 2 failed");
    /* a format it cannot keep (a star width) is said as its text */
    tl_error_set(&err, TL_ESOLVER, "width %*d", 5, 3);
    ck_assert_int_lt(err.parts.nsegs, 0);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, "width     3");
    /* string arguments longer than the store: the text, whole */
    char longs[TL_MSG_MAX];
    memset(longs, 'a', sizeof longs - 1);
    longs[sizeof longs - 1] = '\0';
    tl_error_set(&err, TL_ESOLVER, "%.5s: %s", "abcdefgh", longs);
    ck_assert_int_lt(err.parts.nsegs, 0);
    tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, err.msg);
    ck_assert_uint_eq(strlen(out), TL_MSG_MAX - 1);
    /* a failed result keeps the parts of the error it failed with */
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_param_check(&n_def, 0, &err), TL_EINVAL);
    ck_assert_int_eq(tl_result_fail_error(&r, &err), TL_EINVAL);
    tl_msg_say(r.message, &r.message_parts, toy_tr, out, sizeof out);
    ck_assert_str_eq(out, "n = 0 вне диапазона: допустимо 1 <= n <= 10, целое число "
                          "(число целых вещей)");
    tl_result_free(&r);
}
END_TEST

/* A message may be made from the message it replaces (a clause added to
 * the reason of a failed step): both the text and its parts hold the old
 * message, not the half-written new one. */
START_TEST(a_message_may_quote_the_one_it_replaces)
{
    tl_error err;
    char out[TL_MSG_MAX];
    tl_error_set(&err, TL_EINVAL, "r_a = %g km is below r_p", 6000.0);
    tl_error_set(&err, TL_EINVAL, "%s: the given values define no orbit", err.msg);
    ck_assert_str_eq(err.msg, "r_a = 6000 km is below r_p: the given values define no orbit");
    tl_msg_say(err.msg, &err.parts, NULL, out, sizeof out);
    ck_assert_str_eq(out, err.msg);
    tl_result r;
    tl_result_init(&r);
    tl_result_fail(&r, TL_EINVAL, "the first reason");
    tl_result_fail(&r, TL_EINFEASIBLE, "%s, and a second", r.message);
    ck_assert_str_eq(r.message, "the first reason, and a second");
    tl_msg_say(r.message, &r.message_parts, NULL, out, sizeof out);
    ck_assert_str_eq(out, r.message);
    tl_result_free(&r);
}
END_TEST

/* Whether s is whole UTF-8: no cut or stray sequence. */
static int utf8_whole(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        size_t need = *p < 0x80 ? 0 : *p >= 0xF0 ? 3 : *p >= 0xE0 ? 2 : *p >= 0xC0 ? 1 : 9;
        if (need == 9)
            return 0;
        p++;
        for (size_t k = 0; k < need; k++, p++)
            if ((*p & 0xC0) != 0x80)
                return 0;
    }
    return 1;
}

/* A message longer than its buffer is cut between characters, never in
 * the middle of one (Russian text is two bytes a letter). */
START_TEST(a_long_message_is_cut_between_characters)
{
    char ru[1024] = "";
    for (int k = 0; k < 200; k++)
        strcat(ru, "ж");
    for (int shift = 0; shift < 4; shift++) {
        tl_error err;
        char out[TL_MSG_MAX];
        tl_error_set(&err, TL_EINVAL, "%.*s%s", shift, "abc", ru);
        ck_assert_msg(utf8_whole(err.msg), "shift %d: the message ends inside a character", shift);
        ck_assert_uint_ge(strlen(err.msg), TL_MSG_MAX - 4);
        tl_msg_say(err.msg, &err.parts, toy_tr, out, sizeof out);
        ck_assert_msg(utf8_whole(out), "shift %d: the message said again is cut inside", shift);
        tl_error_add(&err, "%s", ru);
        ck_assert_msg(utf8_whole(err.msg), "shift %d: an added clause is cut inside", shift);
    }
}
END_TEST

/* ---- the edges over a fixture problem with every kind ------------------- */

#define FX_DEG 0.017453292519943295

static const tl_choice fx_models[] = {
    {"flat", "flat Earth", 0}, {"central", "central field", 1}, {"j2", "with J2", 2}};

/* a number, a choice, a switch, an interval (and its end), a whole number */
static const tl_param_def fx_params[] = {
    {"a", "length", "a", "km", 1000.0, 10, 0, 100, 0, "a_km", NULL, TL_PK_NUMBER, NULL, 0},
    {"gmodel", "gravity model", "g", "", 1.0, 1, 0, 2, 0, "gmodel", NULL, TL_PK_CHOICE,
     fx_models, 3},
    {"drag", "drag", "D", "", 1.0, 0, 0, 1, 0, "drag", NULL, TL_PK_SWITCH, NULL, 0},
    {"chi", "angle", "chi", "deg", FX_DEG, 0, -90, 90, 0, "chi_deg", NULL, TL_PK_INTERVAL, NULL,
     0},
    {"chi_hi", "angle, upper end", "chi", "deg", FX_DEG, 0, -90, 90, 0, NULL, NULL,
     TL_PK_INTERVAL_END, NULL, 0},
    {"n", "points", "n", "", 1.0, 5, 1, 100, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
};
enum { FX_A, FX_GMODEL, FX_DRAG, FX_CHI, FX_CHI_HI, FX_N, FX_NPARAMS };

static const tl_output_def fx_outputs[] = {
    {"sum", "sum, in km", "km", 1000.0, TL_VAL_NUMBER},
    {"flag", "drag on", "", 1.0, TL_VAL_BOOL},
    {"note", "note", "", 1.0, TL_VAL_TEXT},
    {"never", "never computed", "km", 1000.0, TL_VAL_NUMBER},
    {"p", "parameter p", "km", 1000.0, TL_VAL_NUMBER},
    {"e", "eccentricity", "", 1.0, TL_VAL_NUMBER},
};
enum { FO_SUM, FO_FLAG, FO_NOTE, FO_NEVER, FO_P, FO_E };

static const tl_column fx_xy[] = {{"x", "x", "km", 1000.0}, {"y", "y", "km", 1000.0}};
static const tl_column fx_k[] = {{"k", "index", "", 1.0}};
static const tl_column fx_hist[] = {{"iteration", "iteration", "", 1.0},
                                    {"f", "functional", "km", 1000.0}};
static const tl_series_def fx_series[] = {{"main", "the main table", fx_xy, 2},
                                          {"extra", "a second table", fx_k, 1}};

/* an orbit sketch of a conic alone (no series), with a mark on an output
 * that no run computes */
static const tl_figure_def fx_figures[] = {
    {.id = "orbit", .title = "orbit", .kind = TL_FIG_ORBIT, .ncurves = 1,
     .curves = {{.conic_p = "p", .conic_e = "e"}}, .nmarks = 1,
     .marks = {{.summary = "never", .label = "never", .y = "never"}}},
};

static const tl_preset fx_presets[] = {
    {"9.10", "A later task", "Its statement.", "drag=on", NULL},
    {"9.2", "A fixture task", "The statement of the task.", "gmodel=j2 chi=-10..20", "book"},
};

static tl_status fx_run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &fx_series[0]);
    tl_series *k = tl_result_new_series(res, &fx_series[1]);
    tl_series *h = tl_series_new("history", fx_hist, 2);
    if (!s || !k || !h) {
        tl_series_free(h);
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    res->history = h;
    for (size_t r = 0; r < 3; r++) {
        double xy[2] = {si[FX_A] * (double)r, -si[FX_A]}, kk = (double)r;
        double it[2] = {(double)r, si[FX_A] / (double)(r + 1)};
        if (tl_series_append(s, xy) != TL_OK || tl_series_append(k, &kk) != TL_OK ||
            tl_series_append(h, it) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    tl_result_set(res, FO_SUM, si[FX_A] + (opts->method == TL_METHOD_BOOK ? 1000.0 : 0.0));
    tl_result_set_bool(res, FO_FLAG, si[FX_DRAG] != 0.0);
    tl_result_set_text(res, FO_NOTE, "a, \"b\"");
    tl_result_set(res, FO_P, 7000e3);
    tl_result_set(res, FO_E, 0.1);
    return TL_OK;
}

static const tl_problem fx = {
    .id = "fx", .chapter = 9, .section = "9.1", .kind = "task", .title = "fixture",
    .title_ru = "fixture", .about = "a fixture of every kind", .params = fx_params,
    .nparams = FX_NPARAMS, .run = fx_run, .figures = fx_figures, .nfigures = 1,
    .outputs = fx_outputs, .noutputs = 6, .series = fx_series, .nseries = 2,
    TL_METHODS_STANDARD, .presets = fx_presets, .npresets = 2,
};

static void fx_defaults(double *v)
{
    for (size_t i = 0; i < FX_NPARAMS; i++)
        v[i] = fx_params[i].def;
}

/* Sets text into a copy of the defaults; on success *v has the result. */
static tl_status fx_set(const char *text, double *v, tl_error *err)
{
    fx_defaults(v);
    return tl_app_set(&fx, v, text, err);
}

static void fx_refused(const char *text, const char *want)
{
    double v[FX_NPARAMS], before[FX_NPARAMS];
    tl_error err;
    fx_defaults(before);
    ck_assert_msg(fx_set(text, v, &err) == TL_EINVAL, "%s was taken", text);
    ck_assert_str_eq(err.msg, want);
    ck_assert_msg(memcmp(v, before, sizeof v) == 0, "%s changed the values", text);
}

START_TEST(fixture_is_valid)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(&fx, &err) == TL_OK, "%s", err.msg);
}
END_TEST

START_TEST(choice_by_name_or_old_number)
{
    double v[FX_NPARAMS];
    tl_error err;
    ck_assert_int_eq(fx_set("gmodel=flat", v, &err), TL_OK);
    TL_ASSERT_NEAR(v[FX_GMODEL], 0, 0);
    ck_assert_int_eq(fx_set("gmodel=j2", v, &err), TL_OK);
    TL_ASSERT_NEAR(v[FX_GMODEL], 2, 0);
    ck_assert_int_eq(fx_set("gmodel=2", v, &err), TL_OK); /* before the choice kinds */
    TL_ASSERT_NEAR(v[FX_GMODEL], 2, 0);
    fx_refused("gmodel=3", "gmodel = \"3\" is not one of the options: flat, central, j2");
    fx_refused("gmodel=Flat", "gmodel = \"Flat\" is not one of the options: flat, central, j2");
    fx_refused("gmodel=", "gmodel: enter a value: one of flat, central, j2");
}
END_TEST

START_TEST(switch_on_off_yes_no)
{
    static const char *const on[] = {"drag=on", "drag=yes", "drag=1"};
    static const char *const off[] = {"drag=off", "drag=no", "drag=0"};
    double v[FX_NPARAMS];
    tl_error err;
    for (size_t i = 0; i < 3; i++) {
        ck_assert_int_eq(fx_set(on[i], v, &err), TL_OK);
        TL_ASSERT_NEAR(v[FX_DRAG], 1, 0);
        v[FX_DRAG] = 1;
        ck_assert_int_eq(tl_app_set(&fx, v, off[i], &err), TL_OK);
        TL_ASSERT_NEAR(v[FX_DRAG], 0, 0);
    }
    fx_refused("drag=maybe", "drag = \"maybe\": allowed on or off (yes/no, 1/0)");
    fx_refused("drag=2", "drag = \"2\": allowed on or off (yes/no, 1/0)");
}
END_TEST

START_TEST(interval_both_ends_checked)
{
    double v[FX_NPARAMS];
    tl_error err;
    ck_assert_int_eq(fx_set("chi=-10..20", v, &err), TL_OK);
    TL_ASSERT_NEAR(v[FX_CHI], -10, 0);
    TL_ASSERT_NEAR(v[FX_CHI_HI], 20, 0);
    ck_assert_int_eq(fx_set("chi=15", v, &err), TL_OK); /* one number: lo = hi */
    TL_ASSERT_NEAR(v[FX_CHI], 15, 0);
    TL_ASSERT_NEAR(v[FX_CHI_HI], 15, 0);
    ck_assert_int_eq(fx_set("chi=5..5", v, &err), TL_OK);
    fx_refused("chi=20..-10", "chi = 20..-10: the interval's lower end is above its upper end");
    fx_refused("chi=-100..0", "chi = -100 is out of range: allowed -90 <= chi <= 90 deg");
    fx_refused("chi=0..100", "chi_hi = 100 is out of range: allowed -90 <= chi_hi <= 90 deg");
    fx_refused("chi=91", "chi = 91 is out of range: allowed -90 <= chi <= 90 deg");
    fx_refused("chi=1..2..3", "chi = \"1..2..3\" is not an interval: expected LO..HI or one number");
    fx_refused("chi=..3", "chi = \"..3\" is not an interval: expected LO..HI or one number");
    fx_refused("chi=1...3", "chi = \"1...3\" is not an interval: expected LO..HI or one number");
    fx_refused("chi=1..x", "chi_hi = \"x\" is not a number: allowed -90 <= chi_hi <= 90 deg");
    fx_refused("n=2.5", "n = 2.5 is out of range: allowed 1 <= n <= 100, a whole number");
}
END_TEST

START_TEST(value_text_reads_back)
{
    double v[FX_NPARAMS], back[FX_NPARAMS];
    char text[128], one[160];
    tl_error err;
    fx_defaults(v);
    v[FX_A] = 12.5, v[FX_GMODEL] = 2, v[FX_DRAG] = 1, v[FX_CHI] = -10, v[FX_CHI_HI] = 20;
    const char *want[FX_NPARAMS] = {"12.5", "j2", "on", "-10..20", "", "5"};
    fx_defaults(back);
    for (size_t k = 0; k < FX_NPARAMS; k++) {
        ck_assert_str_eq(tl_app_value_text(&fx, v, k, text, sizeof text), want[k]);
        if (fx_params[k].kind == TL_PK_INTERVAL_END)
            continue;
        snprintf(one, sizeof one, "%s=%s", fx_params[k].name, text);
        ck_assert_msg(tl_app_set(&fx, back, one, &err) == TL_OK, "%s: %s", one, err.msg);
    }
    ck_assert_msg(memcmp(v, back, sizeof v) == 0, "the texts read back other values");
    /* ten digits where they give the value back, all of them where not:
     * a value just inside an open end must not read back outside it */
    v[FX_A] = 99.99999999999;
    ck_assert_str_eq(tl_app_value_text(&fx, v, FX_A, text, sizeof text), "99.999999999989996");
    ck_assert_int_eq(tl_app_parse_param(&fx, FX_A, text, back, &err), TL_OK);
    TL_ASSERT_NEAR(back[FX_A], v[FX_A], 0);
}
END_TEST

START_TEST(task_values_edits_and_names)
{
    double v[FX_NPARAMS];
    tl_error err;
    const tl_preset *t = tl_problem_preset(&fx, "9.2");
    ck_assert_ptr_nonnull(t);
    ck_assert_int_eq(tl_app_preset_values(&fx, t, v, &err), TL_OK);
    TL_ASSERT_NEAR(v[FX_GMODEL], 2, 0);
    TL_ASSERT_NEAR(v[FX_CHI], -10, 0);
    TL_ASSERT_NEAR(v[FX_CHI_HI], 20, 0);
    TL_ASSERT_NEAR(v[FX_A], 10, 0); /* the default where the task says nothing */
    tl_app_origin o = {.task = t, .method = (tl_method)tl_problem_method_find(&fx, "book")};
    ck_assert_int_eq(tl_app_is_edited(&fx, NULL, &o, v), 0);
    /* an edit to the value the task has already is no edit */
    ck_assert_int_eq(tl_app_set(&fx, v, "chi=-10..20", &err), TL_OK);
    ck_assert_int_eq(tl_app_is_edited(&fx, NULL, &o, v), 0);
    char base[128];
    tl_app_basename(&fx, &o, base, sizeof base);
    ck_assert_str_eq(base, "fx-t9.2-book");
    ck_assert_int_eq(tl_app_set(&fx, v, "gmodel=flat", &err), TL_OK);
    o.edited = tl_app_is_edited(&fx, NULL, &o, v);
    ck_assert_int_eq(o.edited, 1);
    tl_app_basename(&fx, &o, base, sizeof base);
    ck_assert_str_eq(base, "fx-t9.2-book-edited");
    tl_app_origin plain = {.variant = 3};
    tl_app_basename(&fx, &plain, base, sizeof base);
    ck_assert_str_eq(base, "fx-v3");
}
END_TEST

static void fx_run_ok(const double *v, tl_method m, tl_result *r)
{
    tl_run_opts o = {.method = m};
    tl_result_init(r);
    ck_assert_msg(tl_problem_run(&fx, v, &o, r) == TL_OK, "%s", r->message);
}

static char *slurp(const char *path)
{
    size_t len;
    tl_error err;
    char *s = tl_read_file(path, &len, &err);
    ck_assert_msg(s != NULL, "%s", err.msg);
    return s;
}

START_TEST(export_writes_every_part)
{
    char dir[] = "/tmp/trajlab-test-XXXXXX", path[4200];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    double v[FX_NPARAMS];
    fx_defaults(v);
    tl_result r;
    fx_run_ok(v, 0, &r);
    tl_app_origin o = {0};
    tl_export_list files;
    tl_error err;
    ck_assert_msg(tl_app_export(&fx, &r, &o, v, NULL, dir, "svg", &files, &err) == TL_OK, "%s",
                  err.msg);
    static const char *const names[] = {"fx-custom.csv",         "fx-custom-extra.csv",
                                        "fx-custom-summary.csv", "fx-custom-history.csv",
                                        "fx-custom-params.csv",  "fx-custom-orbit.svg"};
    ck_assert_uint_eq(files.count, 6);
    for (size_t i = 0; i < 6; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        ck_assert_str_eq(files.paths[i], path);
    }
    /* the summary in shown units; the output no run computes is empty */
    snprintf(path, sizeof path, "%s/fx-custom-summary.csv", dir);
    char *s = slurp(path);
    ck_assert_str_eq(s, "name,label,value,unit\n"
                        "sum,\"sum, in km\",10,km\n"
                        "flag,drag on,0,\n"
                        "note,note,\"a, \"\"b\"\"\",\n"
                        "never,never computed,,km\n"
                        "p,parameter p,7000,km\n"
                        "e,eccentricity,0.1,\n");
    free(s);
    snprintf(path, sizeof path, "%s/fx-custom-history.csv", dir);
    s = slurp(path);
    ck_assert_str_eq(s, "iteration,f [km]\n0,10\n1,5\n2,3.333333333\n");
    free(s);
    snprintf(path, sizeof path, "%s/fx-custom-params.csv", dir);
    s = slurp(path);
    ck_assert_str_eq(s, "name,value,unit\na,10,km\ngmodel,central,\ndrag,off,\n"
                        "chi,0..0,deg\nn,5,\ntrajlab:method,accurate,\ntrajlab:task,,\n");
    free(s);
    /* the same values again: nothing to ask; other values: every file */
    tl_export_list c;
    ck_assert_int_eq(tl_app_export_conflicts(&fx, &r, &o, v, NULL, dir, &c, &err), TL_OK);
    ck_assert_uint_eq(c.count, 0);
    v[FX_A] = 11;
    ck_assert_int_eq(tl_app_export_conflicts(&fx, &r, &o, v, NULL, dir, &c, &err), TL_OK);
    ck_assert_uint_eq(c.count, 6);
    /* a directory without the files: nothing to ask */
    v[FX_A] = 10;
    ck_assert_int_eq(tl_app_export_conflicts(&fx, &r, &o, v, NULL, "/nonexistent", &c, &err),
                     TL_OK);
    ck_assert_uint_eq(c.count, 0);
    /* files without the record of their values (an older export): asked */
    snprintf(path, sizeof path, "%s/fx-custom-params.csv", dir);
    remove(path);
    ck_assert_int_eq(tl_app_export_conflicts(&fx, &r, &o, v, NULL, dir, &c, &err), TL_OK);
    ck_assert_uint_eq(c.count, 5);
    /* another method: its own names, so nothing of the first export */
    tl_result_free(&r);
    fx_run_ok(v, TL_METHOD_BOOK, &r);
    o.method = TL_METHOD_BOOK;
    ck_assert_int_eq(tl_app_export_conflicts(&fx, &r, &o, v, NULL, dir, &c, &err), TL_OK);
    ck_assert_uint_eq(c.count, 0);
    tl_result_free(&r);
    for (size_t i = 0; i < 6; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        remove(path);
    }
    remove(dir);
}
END_TEST

START_TEST(figures_of_outputs_not_computed)
{
    double v[FX_NPARAMS];
    fx_defaults(v);
    tl_result r;
    fx_run_ok(v, 0, &r);
    tl_render_layout l;
    tl_error err;
    /* the conic alone, no series: drawn; the mark of "never": not drawn */
    ck_assert_msg(tl_render_layout_get(&fx_figures[0], &r, NULL, &l, &err) == TL_OK, "%s",
                  err.msg);
    tl_figure_def thr = fx_figures[0];
    thr.threshold = "never";
    thr.kind = TL_FIG_ORBIT;
    ck_assert_int_eq(tl_render_layout_get(&thr, &r, NULL, &l, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "figure: the threshold needs the summary value 'never', which "
                              "this run did not compute");
    tl_figure_def conic = fx_figures[0];
    conic.curves[0].conic_p = "never";
    ck_assert_int_eq(tl_render_layout_get(&conic, &r, NULL, &l, &err), TL_EINVAL);
    ck_assert_str_eq(err.msg, "figure: conic 1 needs the summary value 'never', which this "
                              "run did not compute");
    tl_result_free(&r);
}
END_TEST

/* ---- tl_problem_validate over the registry and on broken fixtures ---- */

START_TEST(every_registered_problem_validates)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        tl_error err;
        ck_assert_msg(all[i]->noutputs > 0, "%s declares no outputs", all[i]->id);
        ck_assert_msg(tl_problem_validate(all[i], &err) == TL_OK, "%s", err.msg);
    }
}
END_TEST

/* A fixture: one series "s" (columns t, x), outputs p (a length), e,
 * flag (a boolean); its figures are set by each test. */
enum { VX_P, VX_E, VX_FLAG, VX_N };
static const tl_output_def vx_outputs[VX_N] = {
    [VX_P] = {"p", "semi-latus rectum", "km", 1e3, TL_VAL_NUMBER},
    [VX_E] = {"e", "eccentricity", "", 1.0, TL_VAL_NUMBER},
    [VX_FLAG] = {"flag", "a flag", "", 1.0, TL_VAL_BOOL},
};
static const tl_column vx_cols[] = {{"t", "time", "s", 1.0}, {"x", "x", "km", 1e3}};
static const tl_series_def vx_series[] = {{"s", "a series", vx_cols, 2}};

static tl_status vx_run(const double *si, const tl_run_opts *o, tl_result *res)
{
    (void)si, (void)o;
    tl_result_set(res, VX_P, 7000e3);
    tl_result_set(res, VX_E, 0.1);
    tl_result_set_bool(res, VX_FLAG, 1);
    return TL_OK;
}

static tl_problem fixture(const tl_figure_def *figs, size_t nfigs)
{
    return (tl_problem){.id = "fixture", .chapter = 2, .section = "2.1", .kind = "task",
                        .title = "a fixture", .about = "for tl_problem_validate",
                        .run = vx_run, .figures = figs, .nfigures = nfigs,
                        .outputs = vx_outputs, .noutputs = VX_N, .series = vx_series,
                        .nseries = 1};
}

static void expect_invalid(const tl_figure_def *fig, const char *words)
{
    tl_problem p = fixture(fig, 1);
    tl_error err;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, words) != NULL, "message \"%s\" lacks \"%s\"", err.msg,
                  words);
}

/* The report's items must name declared outputs, once each; its print
 * interval must be a finite time of 0 or more. */
START_TEST(validate_checks_report_items)
{
    static const tl_figure_def good = {
        .id = "good", .title = "fine", .kind = TL_FIG_LINE, .ncurves = 1,
        .curves = {{"s", "t", "x", NULL, 0}}};
    static const char *const ok[] = {"e", "p"};
    static const char *const unknown[] = {"p", "q"};
    static const char *const twice[] = {"e", "e"};
    tl_problem p = fixture(&good, 1);
    tl_error err;
    p.report_items = ok, p.nreport_items = 2, p.report_print = 10;
    ck_assert_msg(tl_problem_validate(&p, &err) == TL_OK, "%s", err.msg);
    p.report_items = unknown;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "'q' is not a declared output"), "%s", err.msg);
    p.report_items = twice;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "'e' is listed twice"), "%s", err.msg);
    p.report_items = ok, p.report_print = -1;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "print interval"), "%s", err.msg);
}
END_TEST

START_TEST(validate_catches_broken_figures)
{
    static const tl_figure_def good = {
        .id = "good", .title = "fine", .kind = TL_FIG_LINE, .ncurves = 1,
        .curves = {{"s", "t", "x", NULL, 0}}, .nmarks = 1, .marks = {{"p", "mark", NULL}}};
    tl_problem p = fixture(&good, 1);
    tl_error err;
    ck_assert_msg(tl_problem_validate(&p, &err) == TL_OK, "%s", err.msg);
    /* a column the series does not have */
    static const tl_figure_def nocol = {.id = "nocol", .title = "t", .kind = TL_FIG_LINE,
                                        .ncurves = 1, .curves = {{"s", "t", "v", NULL, 0}}};
    expect_invalid(&nocol, "no column 'v'");
    /* a series that is not declared */
    static const tl_figure_def noseries = {.id = "noseries", .title = "t", .kind = TL_FIG_LINE,
                                           .ncurves = 1, .curves = {{"q", "t", "x", NULL, 0}}};
    expect_invalid(&noseries, "series 'q', which is not declared");
    /* a mark at an output that is not declared, a threshold that is not a number */
    static const tl_figure_def nomark = {.id = "nomark", .title = "t", .kind = TL_FIG_LINE,
                                         .ncurves = 1, .curves = {{"s", "t", "x", NULL, 0}},
                                         .nmarks = 1, .marks = {{"t_burn", "burn", NULL}}};
    expect_invalid(&nomark, "output 't_burn', which is not declared");
    static const tl_figure_def boolthr = {.id = "boolthr", .title = "t", .kind = TL_FIG_STEP,
                                          .ncurves = 1, .curves = {{"s", "t", "x", NULL, 0}},
                                          .threshold = "flag"};
    expect_invalid(&boolthr, "not a number");
    /* a curve with neither a series nor a conic */
    static const tl_figure_def empty = {.id = "empty", .title = "t", .kind = TL_FIG_ORBIT,
                                        .ncurves = 1, .curves = {{NULL, NULL, NULL, "?", 0}}};
    expect_invalid(&empty, "neither a series nor a conic");
    /* a conic naming an output that is not there */
    static const tl_figure_def badconic = {
        .id = "badconic", .title = "t", .kind = TL_FIG_ORBIT, .ncurves = 1,
        .curves = {{.label = "orbit", .conic_p = "p", .conic_e = "ecc"}}};
    expect_invalid(&badconic, "output 'ecc', which is not declared");
    /* presets: a parameter that is not there, an assignment without a name */
    static const tl_preset nosuch[] = {{"9.1", "t", "s", "e=0.1 q=2", NULL}};
    static const tl_preset noname[] = {{"9.2", "t", "s", "=2", NULL}};
    p.params = &e_def;
    p.nparams = 1;
    p.presets = nosuch;
    p.npresets = 1;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "sets 'q', which is not a parameter"), "%s", err.msg);
    p.presets = noname;
    ck_assert_int_eq(tl_problem_validate(&p, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "not NAME=VALUE"), "%s", err.msg);
}
END_TEST

/* A conic-only figure (no series at all) validates, and the renderer
 * draws it without a series to take its units from. */
START_TEST(conic_only_curve_validates_and_renders)
{
    static const tl_figure_def conic = {
        .id = "orbit", .title = "an orbit", .kind = TL_FIG_ORBIT, .xlabel = "x",
        .ylabel = "y", .ncurves = 1,
        .curves = {{.label = "orbit", .conic_p = "p", .conic_e = "e"}}};
    tl_problem p = fixture(&conic, 1);
    tl_error err;
    tl_result r;
    double none[1] = {0};
    ck_assert_msg(tl_problem_validate(&p, &err) == TL_OK, "%s", err.msg);
    tl_result_init(&r);
    ck_assert_msg(tl_problem_run(&p, none, NULL, &r) == TL_OK, "%s", r.message);
    char dir[] = "/tmp/trajlab-conic-XXXXXX", path[64];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/orbit.png", dir);
    ck_assert_msg(tl_render_file(&conic, &r, NULL, path, &err) == TL_OK, "%s", err.msg);
    FILE *f = fopen(path, "rb");
    unsigned char sig[8] = {0};
    ck_assert_ptr_nonnull(f);
    ck_assert_uint_eq(fread(sig, 1, 8, f), 8);
    fclose(f);
    ck_assert(sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G');
    remove(path);
    rmdir(dir);
    char *pv = tl_render_preview(&conic, &r, 40, 10, 1, &err);
    ck_assert_msg(pv != NULL, "%s", err.msg);
    free(pv);
    tl_result_free(&r);
    tl_render_shutdown();
}
END_TEST

/* Every task of the book that a problem serves loads from its preset (the
 * values read by kind, the method found) and runs: validate checks only
 * the names, so a preset with a value out of range would pass it. */
START_TEST(every_task_preset_loads_and_runs)
{
    size_t n, ntasks = 0;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < all[i]->npresets; k++, ntasks++) {
            const tl_problem *p = all[i];
            const tl_preset *t = &p->presets[k];
            double shown[TL_MAX_PARAMS];
            tl_error err;
            ck_assert_msg(tl_app_preset_values(p, t, shown, &err) == TL_OK, "%s task %s: %s",
                          p->id, t->id, err.msg);
            int m = t->method ? tl_problem_method_find(p, t->method) : 0;
            ck_assert_msg(m >= 0, "%s task %s: no method %s", p->id, t->id, t->method);
            tl_run_opts o = {.method = (tl_method)m};
            tl_result r;
            tl_result_init(&r);
            ck_assert_msg(tl_problem_run(p, shown, &o, &r) == TL_OK, "%s task %s: %s", p->id,
                          t->id, r.message);
            tl_result_free(&r);
        }
    /* the computer tasks: 1.1-1.6; 2.1-2.5, 2.8, 2.12, 2.13, 2.16, 2.18,
     * 2.19, 2.21-2.26; 3.1, 3.2, 3.7, 3.9, 3.10, 3.11 (glonass, coverage);
     * 4.1-4.4 */
    ck_assert_uint_eq(ntasks, 38);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("base");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, param_ranges_open_and_closed);
    tcase_add_test(tc, number_parsing_is_strict);
    tcase_add_test(tc, a_message_may_quote_the_one_it_replaces);
    tcase_add_test(tc, a_long_message_is_cut_between_characters);
    tcase_add_test(tc, series_store_si_and_show_units);
    tcase_add_test(tc, every_problem_is_well_formed);
    tcase_add_test(tc, set_edits_are_validated);
    tcase_add_test(tc, messages_are_said_again_in_another_language);
    tcase_add_test(tc, fixture_is_valid);
    tcase_add_test(tc, choice_by_name_or_old_number);
    tcase_add_test(tc, switch_on_off_yes_no);
    tcase_add_test(tc, interval_both_ends_checked);
    tcase_add_test(tc, value_text_reads_back);
    tcase_add_test(tc, task_values_edits_and_names);
    tcase_add_test(tc, export_writes_every_part);
    tcase_add_test(tc, figures_of_outputs_not_computed);
    tcase_add_test(tc, every_registered_problem_validates);
    tcase_add_test(tc, every_task_preset_loads_and_runs);
    tcase_add_test(tc, validate_catches_broken_figures);
    tcase_add_test(tc, validate_checks_report_items);
    tcase_add_test(tc, conic_only_curve_validates_and_renders);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
