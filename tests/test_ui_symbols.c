/* Every symbol and word of every problem has a readable ASCII spelling
 * (issue 14: under LANG=C the form showed λ, ϑ_k1, Δϑ, ϑ̇2 and Δt as a bare
 * "~", "r̄" as "r?", and the summary "ϑ̇2" as "theta?2").
 *
 * The independent truth is the issue's wanted spellings for the symbols it
 * names, and for all the others the rule they follow: the display form
 * under a non-UTF-8 locale (ui_text_conv with utf8 = 0) is printable ASCII
 * that brings no '?' (an unknown character) the text did not have; a
 * parameter's symbol also no '~' and at most UI_SYM_W_MAX cells, so that
 * the form's symbol column (as wide as the widest symbol) shows it whole.
 * Parameters, outputs, series columns and figure curve labels of every
 * problem are checked, in English and through the Russian catalogue.
 */
#include "check_tap.h"
#include "l10n_util.h"

#include <stdio.h>
#include <string.h>

#include "app/app.h"
#include "problem.h"
#include "ui/ui-text.h"

static const char *ascii(const char *s)
{
    static char buf[4096];
    ui_text_conv(s, 0, buf, sizeof buf);
    return buf;
}

START_TEST(the_issue_symbols)
{
    static const char *const want[][2] = {
        {"λ", "lambda"},     {"ϑ_k1", "theta_k1"}, {"Δϑ", "dtheta"},     {"ϑ̇2", "thetadot2"},
        {"Δt", "dt"},        {"r̄", "rbar"},         {"ṁ", "mdot"},        {"ẍ", "xddot"},
        {"ΔV_Σ", "dV_Sigma"}, {"Δ = 1", "Delta = 1"}, {"∂ΔV/∂I", "ddV/dI"},
    };
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        ck_assert_str_eq(ascii(want[i][0]), want[i][1]);
        ck_assert_int_eq(ui_text_width(want[i][0], 0), (int)strlen(want[i][1]));
    }
}
END_TEST

static char bad[65536];
static size_t nbad, nchecked;

static size_t count(const char *s, char c)
{
    size_t n = 0;
    for (; *s; s++)
        n += *s == c;
    return n;
}

static void check(const char *id, const char *what, const char *text, int symbol)
{
    if (!text || !text[0])
        return;
    nchecked++;
    const char *a = ascii(text);
    const char *why = NULL;
    for (const unsigned char *c = (const unsigned char *)a; *c && !why; c++)
        if (*c < 0x20 || *c > 0x7E)
            why = "not printable ASCII";
    if (!why && count(a, '?') > count(text, '?'))
        why = "an unknown character ('?')";
    if (!why && symbol && strchr(a, '~'))
        why = "a '~'";
    if (!why && symbol && ui_text_width(text, 0) > UI_SYM_W_MAX)
        why = "wider than the symbol column";
    if (why) {
        size_t len = strlen(bad);
        snprintf(bad + len, sizeof bad - len, "\n  %s %s \"%s\" -> \"%s\": %s", id, what, text,
                 a, why);
        nbad++;
    }
}

static const char *same(const char *s)
{
    return s;
}

static void check_problem(const tl_problem *p, const char *(*tr)(const char *))
{
    for (size_t i = 0; i < p->nparams; i++) {
        const tl_param_def *d = &p->params[i];
        /* a parameter without a symbol shows its name (ASCII), cut to the
         * column when it is longer */
        if (d->symbol[0])
            check(p->id, "symbol", tr == same ? d->symbol : tl_app_symbol(d->symbol), 1);
        check(p->id, "parameter", tr(d->label), 0);
        check(p->id, "unit", tr(d->unit), 0);
    }
    for (size_t i = 0; i < p->noutputs; i++) {
        check(p->id, "output", tr(p->outputs[i].label), 0);
        check(p->id, "unit", tr(p->outputs[i].unit), 0);
    }
    for (size_t i = 0; i < p->nseries; i++)
        for (size_t k = 0; k < p->series[i].ncols; k++) {
            check(p->id, "column", tr(p->series[i].cols[k].label), 0);
            check(p->id, "unit", tr(p->series[i].cols[k].unit), 0);
        }
    for (size_t f = 0; f < p->nfigures; f++)
        for (size_t c = 0; c < p->figures[f].ncurves; c++)
            check(p->id, "curve", p->figures[f].curves[c].label, 0);
}

START_TEST(every_symbol_spells_in_ascii)
{
    l10n_use_build_catalogue();
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        check_problem(all[i], same);
        check_problem(all[i], tl_app_tr);
    }
    fprintf(stderr, "# %zu texts\n", nchecked);
    ck_assert_uint_ge(nchecked, 1000);
    ck_assert_msg(nbad == 0, "%zu texts have no readable ASCII spelling:%s", nbad, bad);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ui_symbols");
    TCase *tc = tcase_create("ui_symbols");
    tcase_add_test(tc, the_issue_symbols);
    tcase_add_test(tc, every_symbol_spells_in_ascii);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
