/* trajlab render: what needs no cairo of the figure API (formats, default
 * options, bar geometry), so that the program (trajlab), which loads the
 * drawing code only at its first figure (loader.c), has it without it. */
#include "render/render_impl.h"

#include <string.h>
#include <strings.h>

tl_status tl_format_parse(const char *name, tl_format *out, tl_error *err)
{
    static const struct {
        const char *name;
        tl_format f;
    } tab[] = {{"png", TL_FMT_PNG}, {"svg", TL_FMT_SVG}, {"pdf", TL_FMT_PDF}};
    for (size_t i = 0; name && i < sizeof tab / sizeof tab[0]; i++) {
        if (strcasecmp(name, tab[i].name) == 0) {
            *out = tab[i].f;
            return TL_OK;
        }
    }
    return tl_error_set(err, TL_EINVAL,
                        "figure format '%s' is unknown; use png, svg or pdf",
                        name ? name : "(none)");
}

const char *tl_format_ext(tl_format f)
{
    switch (f) {
    case TL_FMT_PNG: return "png";
    case TL_FMT_SVG: return "svg";
    case TL_FMT_PDF: return "pdf";
    }
    return "";
}

void tl_render_opts_default(tl_render_opts *o)
{
    memset(o, 0, sizeof *o);
    o->format = TL_FMT_PNG;
    o->width_mm = 170;
    o->height_mm = 110;
    o->dpi = 150;
    o->lang = "en";
}

void rd_bar_span(size_t n, size_t i, double k, double *x0, double *x1)
{
    *x0 = k - RD_BAR_GROUP / 2 + RD_BAR_GROUP * (double)i / (double)n;
    *x1 = k - RD_BAR_GROUP / 2 + RD_BAR_GROUP * (double)(i + 1) / (double)n;
}

