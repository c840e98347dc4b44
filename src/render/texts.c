/* trajlab render: a figure's words after translation, without drawing it
 * (tl_render_texts_get, render.h). */
#include <stdio.h>
#include <string.h>

#include "render/render_impl.h"

_Static_assert(RD_TEXT == TL_RENDER_TEXT, "tl_render_texts holds rd_fig's texts whole");
_Static_assert(RD_MAX_LEG <= TL_RENDER_MAX_TEXTS, "tl_render_texts holds every legend entry");
_Static_assert(RD_MAX_MARKS <= TL_RENDER_MAX_TEXTS, "tl_render_texts holds every mark");

tl_status tl_render_texts_get(const tl_figure_def *fig, const tl_result *res,
                              const tl_render_opts *o, tl_render_texts *out,
                              tl_error *err)
{
    tl_render_opts def;
    if (!o) {
        tl_render_opts_default(&def);
        o = &def;
    }
    rd_fig f;
    tl_status st = rd_resolve(fig, res, o, &f, err);
    if (st != TL_OK)
        return st;
    memset(out, 0, sizeof *out);
    snprintf(out->title, sizeof out->title, "%s", f.title);
    snprintf(out->xlabel, sizeof out->xlabel, "%s", f.xlabel);
    snprintf(out->ylabel, sizeof out->ylabel, "%s", f.ylabel);
    snprintf(out->y2label, sizeof out->y2label, "%s", f.y2label);
    for (size_t i = 0; i < f.nleg; i++)
        snprintf(out->legend[out->nlegend++], TL_RENDER_TEXT, "%s", f.leg[i].text);
    for (size_t i = 0; i < f.nmarks; i++)
        if (f.m[i].label[0])
            snprintf(out->marks[out->nmarks++], TL_RENDER_TEXT, "%s", f.m[i].label);
    rd_fig_free(&f);
    return TL_OK;
}
