/* trajlab: what an export's options ask of the figures (issue 13): which
 * figures, at what size and resolution, and the names of two runs drawn on
 * one figure. Shared by run's options, the interface's export screen and
 * the report. */
#include <config.h>

#include "app/app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The length of the item of a comma-separated list at s. */
static size_t item_len(const char *s)
{
    const char *c = strchr(s, ',');
    return c ? (size_t)(c - s) : strlen(s);
}

int tl_app_figure_wanted(const char *list, const char *id)
{
    if (!list)
        return 1;
    size_t n = strlen(id);
    for (const char *s = list;; s += item_len(s) + 1) {
        if (item_len(s) == n && strncmp(s, id, n) == 0)
            return 1;
        if (!s[item_len(s)])
            return 0;
    }
}

static void known_figures(const tl_problem *p, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t f = 0; f < p->nfigures && used < len; f++) {
        int w = snprintf(buf + used, len - used, "%s%s", f ? ", " : "", p->figures[f].id);
        if (w > 0)
            used += (size_t)w;
    }
}

static tl_status check_figures(const tl_problem *p, const char *list, tl_error *err)
{
    char known[1024];
    known_figures(p, known, sizeof known);
    if (!list[0])
        return tl_error_set(err, TL_EINVAL,
                            "--figures \"\": name one figure or more (%s has: %s)", p->id,
                            known);
    for (const char *s = list;; s += item_len(s) + 1) {
        size_t n = item_len(s);
        size_t f = 0;
        while (f < p->nfigures &&
               !(strlen(p->figures[f].id) == n && strncmp(p->figures[f].id, s, n) == 0))
            f++;
        if (f == p->nfigures)
            return tl_error_set(err, TL_EINVAL,
                                "--figures: %s has no figure \"%.*s\"; its figures: %s", p->id,
                                (int)n, s, known);
        if (!s[n])
            return TL_OK;
    }
}

tl_status tl_app_export_opts_check(const tl_problem *p, const tl_export_opts *eo, tl_error *err)
{
    if (eo->figures && check_figures(p, eo->figures, err) != TL_OK)
        return TL_EINVAL;
    if (eo->dpi != 0 && !(eo->dpi >= TL_DPI_MIN && eo->dpi <= TL_DPI_MAX))
        return tl_error_set(err, TL_EINVAL, "--dpi %g: allowed %d to %d dots per inch",
                            eo->dpi, TL_DPI_MIN, TL_DPI_MAX);
    int w = eo->width_px, h = eo->height_px;
    if ((w || h) && !(w >= TL_PX_MIN && w <= TL_PX_MAX && h >= TL_PX_MIN && h <= TL_PX_MAX))
        return tl_error_set(err, TL_EINVAL,
                            "--size %dx%d: width and height allowed %d to %d pixels", w, h,
                            TL_PX_MIN, TL_PX_MAX);
    return TL_OK;
}

tl_status tl_app_parse_size(const char *text, int *w, int *h, tl_error *err)
{
    char x = 0, end = 0;
    int a = 0, b = 0;
    if (sscanf(text, "%d%c%d%c", &a, &x, &b, &end) != 3 || (x != 'x' && x != 'X'))
        return tl_error_set(err, TL_EINVAL,
                            "--size \"%s\": give WIDTHxHEIGHT in pixels, e.g. 1200x800", text);
    if (!(a >= TL_PX_MIN && a <= TL_PX_MAX && b >= TL_PX_MIN && b <= TL_PX_MAX))
        return tl_error_set(err, TL_EINVAL,
                            "--size %dx%d: width and height allowed %d to %d pixels", a, b,
                            TL_PX_MIN, TL_PX_MAX);
    *w = a;
    *h = b;
    return TL_OK;
}

/* The legend's names of the usual methods (the others are named by id). */
static const char *method_word(const char *id)
{
    static const char *const words[] = {TL_N_("accurate"), TL_N_("book"), TL_N_("gradient"),
                                        TL_N_("direct"), TL_N_("analytic"), TL_N_("shooting")};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(id, words[i]) == 0)
            return tl_app_tr(words[i]);
    return id;
}

static void origin_word(const tl_app_origin *o, char *buf, size_t len)
{
    if (o->task)
        snprintf(buf, len, tl_app_tr(TL_N_("task %s")), o->task->id);
    else if (o->variant)
        snprintf(buf, len, tl_app_tr(TL_N_("variant %zu")), o->variant);
    else
        snprintf(buf, len, "%s", tl_app_tr(TL_N_("default values")));
}

void tl_app_overlay_labels(const tl_problem *p, const tl_app_origin *o,
                           const tl_export_opts *eo, char *label, char *overlay_label,
                           size_t len)
{
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    if (eo->overlay_method) {
        snprintf(label, len, "%s", method_word(o->method < nm ? m[o->method].id : ""));
        snprintf(overlay_label, len, "%s", method_word(eo->overlay_method));
    } else {
        origin_word(o, label, len);
        if (eo->overlay_origin)
            origin_word(eo->overlay_origin, overlay_label, len);
        else
            snprintf(overlay_label, len, "%s", "?");
    }
}

void tl_app_overlay_tag(const tl_export_opts *eo, char *buf, size_t len)
{
    buf[0] = '\0';
    if (!eo->overlay)
        return;
    if (eo->overlay_method)
        snprintf(buf, len, "-vs-%s", eo->overlay_method);
    else if (eo->overlay_origin && eo->overlay_origin->task)
        snprintf(buf, len, "-vs-t%s", eo->overlay_origin->task->id);
    else if (eo->overlay_origin)
        snprintf(buf, len, "-vs-v%zu", eo->overlay_origin->variant);
    else
        snprintf(buf, len, "-vs");
}

void tl_app_png_size(const tl_export_opts *eo, double dpi, double *width_mm, double *height_mm)
{
    if (eo->width_px > 0 && eo->height_px > 0 && dpi > 0) {
        *width_mm = eo->width_px / dpi * 25.4;
        *height_mm = eo->height_px / dpi * 25.4;
    }
}
