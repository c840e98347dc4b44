/* trajlab run --preview: the figures of a run as text after its summary,
 * braille under a UTF-8 locale and ASCII otherwise, one line style a curve
 * with a legend saying which is which (tl_render_preview_styled). */
#include <langinfo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"
#include "render/render.h"

/* A terminal dimension from the environment (COLUMNS, LINES), or def. */
static int term_size(const char *name, int def)
{
    const char *v = getenv(name);
    char *end;
    long n = v && v[0] ? strtol(v, &end, 10) : 0;
    return n >= 8 && n <= 1000 && *end == '\0' ? (int)n : def;
}

/* Is id one of the comma-separated list (NULL: every figure)? */
static int wanted(const char *list, const char *id)
{
    if (!list)
        return 1;
    size_t n = strlen(id);
    for (const char *p = list; *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if (len == n && strncmp(p, id, n) == 0)
            return 1;
        p += len + (e != NULL);
    }
    return 0;
}

int cli_run_preview(const tl_problem *p, const tl_result *res, const char *figures)
{
    int utf8 = strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
    int W = term_size("COLUMNS", 80), H = term_size("LINES", 24);
    tl_render_opts ro;
    tl_render_opts_default(&ro);
    const char *language = getenv("LANGUAGE");
    if ((language && strncmp(language, "ru", 2) == 0) || tl_app_lang_ru())
        ro.lang = "ru";
    ro.translate = tl_app_tr;
    int bad = 0;
    for (size_t i = 0; i < p->nfigures; i++) {
        const tl_figure_def *f = &p->figures[i];
        if (!wanted(figures, f->id))
            continue;
        /* the window less the y gutter (up to 10) and a space; the title,
         * the x line and a legend line per curve */
        int cols = W - 11, rows = H - 3 - (int)f->ncurves;
        tl_error err;
        char *s = tl_render_preview_styled(f, res, &ro, cols < 10 ? 10 : cols,
                                           rows < 4 ? 4 : rows, utf8, &err);
        if (!s) {
            char said[TL_MSG_MAX];
            cli_fail(0, "%s", tl_app_say_error(&err, said, sizeof said));
            bad = 1;
            continue;
        }
        printf("\n%s", s);
        free(s);
    }
    return bad;
}
