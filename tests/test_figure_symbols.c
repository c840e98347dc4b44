/* The symbols of every figure of every problem are the same in Russian as
 * in English (issue 14: the ascent altitude legend said "ч", hours, for
 * the symbol h, and the mass legend "м", metres, for m).
 *
 * Every registered problem is run with its defaults and every figure is
 * resolved twice by tl_render_texts_get: without a translation (the
 * English the descriptors are written in) and with the build tree's
 * Russian catalogue. The independent truth is the English text itself:
 * (a) a legend entry or mark label that is a bare symbol in English (no
 *     word by the rule of tests/l10n_util.h: "h", "m", "T_w", "ΔV_1")
 *     must read the same in Russian;
 * (b) every symbol of the title and the axis labels (a token with a
 *     letter and no word: "h", "h(t)", "V", "n_max") must appear in the
 *     Russian text as a token of its own, as written or with the book's
 *     Cyrillic subscripts of doc/glossary.md (L_c is L_бок, r_i is r_н).
 * The failure names every figure and text that differs.
 */
#include "check_tap.h"
#include "l10n_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "problem.h"
#include "render/render.h"

static char failures[65536];
static size_t nfail;

static void fail_add(const char *id, const char *fig, const char *what, const char *en,
                     const char *ru)
{
    size_t len = strlen(failures);
    snprintf(failures + len, sizeof failures - len, "\n  %s/%s %s: \"%s\" became \"%s\"", id,
             fig, what, en, ru);
    nfail++;
}

static int has_letter(const char *s)
{
    for (const unsigned char *c = (const unsigned char *)s; *c; c++)
        if (latin((char)*c) || *c >= 0xC0) /* a Latin letter or a non-ASCII lead byte */
            return 1;
    return 0;
}

/* The English words of one letter the titles use: the article, and the
 * compass points of the sky plots ("N up, E right"). */
static int english_word(const char *t)
{
    return strcmp(t, "a") == 0 || strcmp(t, "N") == 0 || strcmp(t, "E") == 0;
}

/* Whether the token tok (len bytes) stands in text as a token of its own. */
static int has_token(const char *text, const char *tok, size_t len)
{
    for (const char *p = strstr(text, tok); p; p = strstr(p + 1, tok)) {
        int before = p == text || strchr(" (", p[-1]);
        int after = !p[len] || strchr(" ,;:)", p[len]);
        if (before && after && strncmp(p, tok, len) == 0)
            return 1;
    }
    return 0;
}

/* The glossary's Latin spellings of the book's Cyrillic subscripts
 * (doc/glossary.md), as the Russian catalogue writes them. */
static const char *const cyrillic[][2] = {
    {"I_sp", "I_уд"},   {"L_c", "L_бок"},   {"_atm", "_атм"}, {"_e", "_вх"},   {"V_c", "V_кр"},
    {"γ_min", "γ_кр"},  {"r_i", "r_н"},     {"r_f", "r_к"},   {"R_E", "R_З"},  {"T_abl", "T_р"},
    {"p_m", "p_м"},     {"H_m", "H_м"},     {"ρ_m", "ρ_м"},   {"t_f", "t_к"},  {"_avg", "_ср"},
    {"h_s", "h_н"},     {"μ_M", "μ_Л"},     {"R_M", "R_Л"},   {"ϑ_h", "ϑ_г"},  {"f_abl", "f_р"},
    {"V_esc", "V_пар"}, {"P_vac", "P_п"},   {"r_n", "r_н"},
};

/* tok with every subscript of the table in its Cyrillic spelling (a
 * subscript ends where no Latin letter follows). */
static void to_cyrillic(const char *tok, char *out, size_t len)
{
    size_t o = 0;
    while (*tok && o + 1 < len) {
        size_t k, n = 0;
        for (k = 0; k < sizeof cyrillic / sizeof cyrillic[0]; k++) {
            n = strlen(cyrillic[k][0]);
            if (strncmp(tok, cyrillic[k][0], n) == 0 && !latin(tok[n]))
                break;
        }
        if (k < sizeof cyrillic / sizeof cyrillic[0]) {
            o += (size_t)snprintf(out + o, len - o, "%s", cyrillic[k][1]);
            tok += n;
        } else {
            out[o++] = *tok++;
        }
        if (o >= len)
            o = len - 1;
    }
    out[o] = '\0';
}

/* (b): the symbol tokens of en are all tokens of ru. */
static void same_symbols(const char *id, const char *fig, const char *what, const char *en,
                         const char *ru)
{
    char buf[3 * TL_RENDER_TEXT];
    snprintf(buf, sizeof buf, "%s", en);
    for (char *save = NULL, *t = strtok_r(buf, " ", &save); t; t = strtok_r(NULL, " ", &save)) {
        size_t n = strlen(t);
        while (n > 0 && strchr(",;:", t[n - 1]))
            t[--n] = '\0';
        if (t[0] == '(' && !strchr(t, ')'))
            memmove(t, t + 1, n--);
        if (!n || !has_letter(t) || needs_translation(t) || english_word(t))
            continue;
        char tok[TL_RENDER_TEXT];
        snprintf(tok, sizeof tok, "%s", t);
        char cyr[2 * TL_RENDER_TEXT];
        to_cyrillic(tok, cyr, sizeof cyr);
        if (!has_token(ru, tok, strlen(tok)) && !has_token(ru, cyr, strlen(cyr))) {
            char w[256];
            snprintf(w, sizeof w, "%s (symbol %s)", what, tok);
            fail_add(id, fig, w, en, ru);
        }
    }
}

/* An axis label without the unit the renderer appends (", s": a unit, not
 * a symbol, translated as a unit). */
static void drop_unit(char *label)
{
    char *c = strrchr(label, ',');
    if (c && c[1] == ' ')
        *c = '\0';
}

static const char *no_translation(const char *s)
{
    return s;
}

START_TEST(every_figure_keeps_its_symbols_in_russian)
{
    l10n_use_build_catalogue();
    ck_assert_str_eq(tl_app_tr("trajlab-language"), "ru");
    size_t n, nfigs = 0, nsym = 0;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        double shown[TL_MAX_PARAMS];
        for (size_t k = 0; k < p->nparams; k++)
            shown[k] = p->params[k].def;
        tl_result r;
        tl_result_init(&r);
        ck_assert_msg(tl_problem_run(p, shown, NULL, &r) == TL_OK, "%s: %s", p->id, r.message);
        for (size_t f = 0; f < p->nfigures; f++) {
            const tl_figure_def *fig = &p->figures[f];
            static tl_render_texts en, ru;
            tl_render_opts o;
            tl_render_opts_default(&o);
            o.translate = no_translation;
            tl_error err;
            ck_assert_msg(tl_render_texts_get(fig, &r, &o, &en, &err) == TL_OK, "%s/%s: %s",
                          p->id, fig->id, err.msg);
            o.lang = "ru";
            o.translate = tl_app_tr;
            ck_assert_msg(tl_render_texts_get(fig, &r, &o, &ru, &err) == TL_OK, "%s/%s: %s",
                          p->id, fig->id, err.msg);
            nfigs++;
            ck_assert_uint_eq(en.nlegend, ru.nlegend);
            ck_assert_uint_eq(en.nmarks, ru.nmarks);
            for (size_t k = 0; k < en.nlegend; k++)
                if (!needs_translation(en.legend[k]) && has_letter(en.legend[k])) {
                    nsym++;
                    if (strcmp(en.legend[k], ru.legend[k]) != 0)
                        fail_add(p->id, fig->id, "legend", en.legend[k], ru.legend[k]);
                }
            for (size_t k = 0; k < en.nmarks; k++)
                if (!needs_translation(en.marks[k]) && has_letter(en.marks[k])) {
                    nsym++;
                    if (strcmp(en.marks[k], ru.marks[k]) != 0)
                        fail_add(p->id, fig->id, "mark", en.marks[k], ru.marks[k]);
                }
            same_symbols(p->id, fig->id, "title", en.title, ru.title);
            drop_unit(en.xlabel), drop_unit(ru.xlabel);
            drop_unit(en.ylabel), drop_unit(ru.ylabel);
            drop_unit(en.y2label), drop_unit(ru.y2label);
            same_symbols(p->id, fig->id, "x axis", en.xlabel, ru.xlabel);
            same_symbols(p->id, fig->id, "y axis", en.ylabel, ru.ylabel);
            same_symbols(p->id, fig->id, "y2 axis", en.y2label, ru.y2label);
        }
        tl_result_free(&r);
    }
    fprintf(stderr, "# %zu figures, %zu symbol legends and marks\n", nfigs, nsym);
    /* the case of the issue is among them */
    ck_assert_uint_ge(nsym, 10);
    ck_assert_msg(nfail == 0, "%zu figure symbols differ in Russian:%s", nfail, failures);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("figure_symbols");
    TCase *tc = tcase_create("figure_symbols");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, every_figure_keeps_its_symbols_in_russian);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
