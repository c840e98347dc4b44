/* trajlab tests: which strings of the interface need a translation.
 * One rule for tests/test_figure_text.c and tests/test_l10n.c. */
#ifndef TL_L10N_UTIL_H
#define TL_L10N_UTIL_H

#include <locale.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "app/app.h"

/* Binds the build tree's Russian catalogue ($top_builddir/po), as an
 * uninstalled trajlab run with LANGUAGE=ru would read it. */
static inline void l10n_use_build_catalogue(void)
{
    static char localedir[4096];
    const char *top = getenv("top_builddir");
    snprintf(localedir, sizeof localedir, "%s/po", top && top[0] ? top : ".");
    setenv("TRAJLAB_LOCALEDIR", localedir, 1);
    setenv("LANGUAGE", "ru", 1);
    setlocale(LC_ALL, "");
    tl_app_lang_init();
}

static inline int latin(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/* A word (or a unit made of letters) rather than a symbol: a run of two or
 * more ASCII Latin letters that is not a subscript (after '_': "n_max",
 * "T_w" are symbols). */
static inline int needs_translation(const char *s)
{
    for (size_t i = 0; s[i];) {
        if (!latin(s[i])) {
            i++;
            continue;
        }
        size_t j = i;
        while (latin(s[j]))
            j++;
        if (j - i >= 2 && !(i > 0 && s[i - 1] == '_'))
            return 1;
        i = j;
    }
    return 0;
}

#endif
