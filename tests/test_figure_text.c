/* The words of every figure of every problem go through the renderer's
 * translate hook, and the Russian catalogue (po/ru.po) has a translation
 * for each of them.
 *
 * Every registered problem is run with its defaults and every figure is
 * drawn to a PNG with a hook that records the strings it is asked for.
 * (a) The hook must have seen the figure's title, its axis labels and
 * every curve label that the figure def names and the figure shows (not
 * those of grouped curves and heat maps): nothing bypasses it.
 * (b) With the build tree's catalogue (po/ru/LC_MESSAGES/trajlab.mo) and
 * LANGUAGE=ru, every string the hook saw that has a run of two or more
 * Latin letters not after '_' (a word or a unit such as "km"; not a symbol
 * such as "n", "T_w", "n_max" or "m/s") must have a translation that
 * differs from it; the failure names
 * every string that has none, so a new figure without a translation makes
 * this test fail.
 */
#include "check_tap.h"
#include "l10n_util.h"

#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "problem.h"
#include "render/render.h"

#define MAX_SEEN 4096

static char *seen[MAX_SEEN];
static size_t nseen;

static int was_seen(const char *s)
{
    char key[512];
    snprintf(key, sizeof key, "%s\004%s", TL_LEGEND_CONTEXT, s);
    for (size_t i = 0; i < nseen; i++)
        if (strcmp(seen[i], s) == 0 || strcmp(seen[i], key) == 0)
            return 1;
    return 0;
}

/* The text of a key the hook saw, without its message context. */
static const char *text_of(const char *key)
{
    const char *eot = strchr(key, '\004');
    return eot ? eot + 1 : key;
}

static const char *record(const char *s)
{
    if (s && !was_seen(s) && nseen < MAX_SEEN)
        seen[nseen++] = strdup(s);
    return tl_app_tr(s);
}

static void forget(void)
{
    for (size_t i = 0; i < nseen; i++)
        free(seen[i]);
    nseen = 0;
}

START_TEST(every_figure_word_is_translated)
{
    l10n_use_build_catalogue();
    /* the catalogue is there and read */
    ck_assert_str_eq(tl_app_tr("trajlab-language"), "ru");

    char dir[] = "/tmp/trajlab-test-XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(dir));
    static char missing[65536];
    missing[0] = '\0';
    size_t nmissing = 0, nfigs = 0;
    size_t n;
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
            tl_render_opts o;
            tl_render_opts_default(&o);
            o.lang = "ru";
            o.translate = record;
            char path[4200];
            snprintf(path, sizeof path, "%s/%s-%s.png", dir, p->id, fig->id);
            tl_error err;
            forget();
            ck_assert_msg(tl_render_file(fig, &r, &o, path, &err) == TL_OK,
                          "%s/%s: %s", p->id, fig->id, err.msg);
            unlink(path);
            nfigs++;
            /* (a) nothing of the def bypasses the hook */
            const char *must[4 + TL_FIG_MAX_CURVES];
            size_t nmust = 0;
            must[nmust++] = fig->title;
            must[nmust++] = fig->xlabel;
            must[nmust++] = fig->ylabel;
            for (size_t c = 0; c < fig->ncurves; c++)
                if (fig->curves[c].right_axis && !fig->curves[c].z) {
                    must[nmust++] = fig->y2label;
                    break;
                }
            /* grouped curves and heat maps show no label of their own */
            for (size_t c = 0; c < fig->ncurves; c++)
                if (!fig->group_by && !fig->curves[c].z)
                    must[nmust++] = fig->curves[c].label;
            for (size_t k = 0; k < nmust; k++)
                if (must[k] && must[k][0])
                    ck_assert_msg(was_seen(must[k]), "%s/%s: \"%s\" did not go through "
                                  "the translate hook", p->id, fig->id, must[k]);
            ck_assert_msg(nseen > 0, "%s/%s: the hook saw nothing", p->id, fig->id);
            /* (b) the catalogue translates every word the hook saw */
            for (size_t k = 0; k < nseen; k++) {
                char quoted[512];
                snprintf(quoted, sizeof quoted, "\"%s\"", text_of(seen[k]));
                if (needs_translation(text_of(seen[k])) &&
                    strcmp(tl_app_tr(seen[k]), seen[k]) == 0 &&
                    !strstr(missing, quoted)) {
                    size_t len = strlen(missing);
                    snprintf(missing + len, sizeof missing - len, "\n  %s/%s: \"%s\"",
                             p->id, fig->id, text_of(seen[k]));
                    nmissing++;
                }
            }
        }
        tl_result_free(&r);
    }
    forget();
    rmdir(dir);
    if (nmissing)
        fprintf(stderr, "# untranslated:%s\n", missing);
    ck_assert_uint_ge(nfigs, 1);
    ck_assert_msg(nmissing == 0, "%zu figure strings have no Russian translation in "
                  "po/ru.po:%s", nmissing, missing);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("figure_text");
    TCase *tc = tcase_create("figure_text");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, every_figure_word_is_translated);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
