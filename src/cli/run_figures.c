/* trajlab run: choosing and combining figures (see run_figures.h). */
#include "cli/run_figures.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static int parse_dpi(const char *arg, double *dpi)
{
    char *end = NULL;
    errno = 0;
    double v = strtod(arg, &end);
    if (errno || end == arg || *end || !(v >= TL_DPI_MIN && v <= TL_DPI_MAX))
        return cli_fail(-1, "--dpi \"%s\": allowed %d to %d dots per inch", arg, TL_DPI_MIN,
                        TL_DPI_MAX);
    *dpi = v;
    return 0;
}

int runf_option(int code, const char *arg, tl_export_opts *eo, runf_overlay *ov)
{
    tl_error err;
    switch (code) {
    case RUNF_FIGURES:
        if (!arg[0])
            return cli_fail(-1, "--figures \"\": name one figure or more, separated by "
                                "commas");
        eo->figures = arg;
        return 0;
    case RUNF_DPI: return parse_dpi(arg, &eo->dpi);
    case RUNF_SIZE:
        if (tl_app_parse_size(arg, &eo->width_px, &eo->height_px, &err) != TL_OK)
            return cli_fail_error(-1, &err);
        return 0;
    case RUNF_COMPARE: ov->compare = 1; return 0;
    case RUNF_OVERLAY: {
        char *end = NULL;
        errno = 0;
        long n = strtol(arg, &end, 10);
        if (errno || end == arg || *end || n < 1)
            return cli_fail(-1, "--overlay-variant \"%s\": expected a variant number 1, 2, ...",
                            arg);
        ov->variant = n;
        return 0;
    }
    default: return -1;
    }
}

int runf_check_args(const tl_export_opts *eo, const runf_overlay *ov, const char *out,
                    const char *format)
{
    const char *what = eo->figures ? "--figures" : eo->dpi ? "--dpi" : eo->width_px ? "--size"
                       : ov->compare ? "--compare-method" : ov->variant ? "--overlay-variant"
                                                                     : NULL;
    if (ov->compare && ov->variant)
        return cli_fail(-1, "run: --compare-method and --overlay-variant cannot be used "
                            "together (one figure compares two runs)");
    if (what && !out)
        return cli_fail(-1, "run: %s chooses the figures written: it goes with --out DIR", what);
    if ((eo->dpi || eo->width_px) && strcmp(format, "png") != 0)
        return cli_fail(-1, "run: %s sets the pixels of PNG figures: it goes with --format png",
                        eo->dpi ? "--dpi" : "--size");
    return 0;
}

/* The method drawn beside o's: the other of two, the next of more. */
static int compare_method(const tl_problem *p, const tl_app_origin *o, runf_overlay *ov)
{
    size_t nm;
    tl_problem_methods(p, &nm);
    if (nm < 2)
        return cli_fail(-1, "--compare-method: %s has one method only; nothing to compare it "
                            "with", p->id);
    ov->origin.method = (o->method + 1) % nm;
    return 0;
}

static int overlay_values(const tl_problem *p, const tl_app_origin *o, runf_overlay *ov,
                          const char *const *sets, size_t nsets)
{
    tl_variants v;
    if (cli_variants(p, &v) != 0)
        return -1;
    int r = 0;
    tl_error err;
    if (v.count == 0)
        r = cli_fail(-1, "--overlay-variant: %s has no variants to overlay", p->id);
    else if (o->task)
        r = cli_fail(-1, "--overlay-variant goes with a variant, not with --task %s",
                     o->task->id);
    else if ((size_t)ov->variant > v.count)
        r = cli_fail(-1, "--overlay-variant %ld: %s has variants 1 to %zu", ov->variant, p->id,
                     v.count);
    else if ((size_t)ov->variant == o->variant)
        r = cli_fail(-1, "--overlay-variant %ld: that is the variant run; name another one",
                     ov->variant);
    else if (tl_app_values(p, &v, (size_t)ov->variant, ov->shown, &err) != TL_OK)
        r = cli_fail_error(-1, &err);
    for (size_t i = 0; r == 0 && i < nsets; i++)
        if (tl_app_set(p, ov->shown, sets[i], &err) != TL_OK)
            r = cli_fail_error(-1, &err);
    if (r == 0) {
        ov->origin.variant = (size_t)ov->variant;
        ov->origin.edited = tl_app_is_edited(p, &v, &ov->origin, ov->shown);
    }
    tl_variants_free(&v);
    return r;
}

int runf_prepare(const tl_problem *p, const tl_export_opts *eo, runf_overlay *ov,
                 const tl_app_origin *o, const double *shown, const char *const *sets,
                 size_t nsets)
{
    tl_error err;
    if (tl_app_export_opts_check(p, eo, &err) != TL_OK)
        return cli_fail_error(-1, &err);
    ov->origin = *o;
    memcpy(ov->shown, shown, sizeof ov->shown);
    if (ov->compare)
        return compare_method(p, o, ov);
    if (ov->variant)
        return overlay_values(p, o, ov, sets, nsets);
    return 0;
}

tl_status runf_run(const tl_problem *p, runf_overlay *ov, const tl_run_opts *opts,
                   tl_export_opts *eo)
{
    if (!ov->compare && !ov->variant)
        return TL_OK;
    tl_run_opts ro = *opts;
    ro.method = ov->origin.method;
    tl_result_init(&ov->res);
    ov->have = 1;
    tl_status st = tl_problem_run(p, ov->shown, &ro, &ov->res);
    if (st != TL_OK)
        return st;
    size_t nm;
    const tl_method_def *m = tl_problem_methods(p, &nm);
    eo->overlay = &ov->res;
    eo->overlay_origin = &ov->origin;
    eo->overlay_method = ov->compare ? m[ov->origin.method].id : NULL;
    return TL_OK;
}

void runf_free(runf_overlay *ov)
{
    if (ov->have)
        tl_result_free(&ov->res);
    ov->have = 0;
}
