/* The shared types: parameter checks and parsing, series, results, and
 * every registered problem's descriptor (tl_problem_validate on each, and
 * on fixtures with broken figures and a conic-only figure). */
#include "check_tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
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

/* ---- tl_problem_validate over the registry and on broken fixtures ---- */

START_TEST(every_registered_problem_validates)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        tl_error err;
        /* TRANSITION: a problem not yet on the widened contract (no
         * declared outputs) cannot validate its figures; remove this skip
         * once every problem declares them. */
        if (all[i]->noutputs == 0) {
            printf("# %s declares no outputs yet: not validated\n", all[i]->id);
            continue;
        }
        ck_assert_msg(tl_problem_validate(all[i], &err) == TL_OK, "%s", err.msg);
    }
}
END_TEST

/* A fixture: one series "s" (columns t, x), outputs p (a length), e,
 * flag (a boolean); its figures are set by each test. */
enum { FX_P, FX_E, FX_FLAG, FX_N };
static const tl_output_def fx_outputs[FX_N] = {
    [FX_P] = {"p", "semi-latus rectum", "km", 1e3, TL_VAL_NUMBER},
    [FX_E] = {"e", "eccentricity", "", 1.0, TL_VAL_NUMBER},
    [FX_FLAG] = {"flag", "a flag", "", 1.0, TL_VAL_BOOL},
};
static const tl_column fx_cols[] = {{"t", "time", "s", 1.0}, {"x", "x", "km", 1e3}};
static const tl_series_def fx_series[] = {{"s", "a series", fx_cols, 2}};

static tl_status fx_run(const double *si, const tl_run_opts *o, tl_result *res)
{
    (void)si, (void)o;
    tl_result_set(res, FX_P, 7000e3);
    tl_result_set(res, FX_E, 0.1);
    tl_result_set_bool(res, FX_FLAG, 1);
    return TL_OK;
}

static tl_problem fixture(const tl_figure_def *figs, size_t nfigs)
{
    return (tl_problem){.id = "fixture", .chapter = 2, .section = "2.1", .kind = "task",
                        .title = "a fixture", .about = "for tl_problem_validate",
                        .run = fx_run, .figures = figs, .nfigures = nfigs,
                        .outputs = fx_outputs, .noutputs = FX_N, .series = fx_series,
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

static Suite *suite(void)
{
    Suite *s = suite_create("base");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, param_ranges_open_and_closed);
    tcase_add_test(tc, number_parsing_is_strict);
    tcase_add_test(tc, series_store_si_and_show_units);
    tcase_add_test(tc, every_problem_is_well_formed);
    tcase_add_test(tc, set_edits_are_validated);
    tcase_add_test(tc, messages_are_said_again_in_another_language);
    tcase_add_test(tc, every_registered_problem_validates);
    tcase_add_test(tc, validate_catches_broken_figures);
    tcase_add_test(tc, conic_only_curve_validates_and_renders);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
