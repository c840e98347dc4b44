/* One figure, two runs (issue 13): an overlay run drawn on the same axes,
 * in colours of its own, with a legend naming both runs.
 *
 * The truth is what the data say: two known curves (y = sin x and
 * y = sin x + 0.6) must each show their own colour where the layout
 * projects their points, the axes must reach both, and the legend must hold
 * both colours; then the real thing, `run entry -v 5 --compare-method` and
 * `run groundtrack -v 7 --overlay-variant 9` as the CLI exports them, read
 * back from the PNG: two distinct curve colours in the plot area. */
#include "check_tap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "problem.h"
#include "render/render.h"
#include "render/render_impl.h"
#include "render_test_util.h"

#define TPI 3.14159265358979323846

static const tl_column sine_cols[] = {
    {"x", "angle x", "rad", 1.0},
    {"y", "value y", "", 1.0},
};

static const tl_figure_def sine_fig = {
    .id = "sine", .title = "A sine", .kind = TL_FIG_LINE, .ncurves = 1,
    .curves = {{"s", "x", "y", NULL, 0}}};

/* y = sin x + shift on [0, 2 pi], 400 points. */
static void sine(tl_result *r, double shift)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("s", sine_cols, 2);
    for (int i = 0; i < 400; i++) {
        double row[2] = {2 * TPI * i / 399.0, 0};
        row[1] = sin(row[0]) + shift;
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
}

/* Is a pixel within 2 px of (x, y) near colour rgb? */
static int colour_near(const img *im, double x, double y, const double rgb[3])
{
    for (int dy = -2; dy <= 2; dy++)
        for (int dx = -2; dx <= 2; dx++) {
            int px = (int)lround(x) + dx, py = (int)lround(y) + dy;
            if (px >= 0 && py >= 0 && px < im->w && py < im->h && cdist(pix(im, px, py), rgb) < 60)
                return 1;
        }
    return 0;
}

/* Pixels of colour rgb inside box b (minus box not, when given). */
static long count_colour(const img *im, const double b[4], const double *not,
                         const double rgb[3])
{
    long n = 0;
    for (int y = (int)b[1]; y < (int)(b[1] + b[3]) && y < im->h; y++)
        for (int x = (int)b[0]; x < (int)(b[0] + b[2]) && x < im->w; x++)
            if (!(not && in_box(not, x, y, 2)) && cdist(pix(im, x, y), rgb) < 40)
                n++;
    return n;
}

START_TEST(overlay_draws_both_runs_on_one_axes)
{
    tl_result a, b;
    sine(&a, 0.0);
    sine(&b, 0.6);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.overlay = &b;
    o.label = "variant 7";
    o.overlay_label = "variant 9";
    img im;
    tl_render_layout L;
    render_read(&sine_fig, &a, &o, "sine-overlay.png", &im, &L);
    /* the axes cover both: -1 .. 1.6 */
    ck_assert_msg(L.ymin <= -1.0 && L.ymax >= 1.6, "y range %g .. %g", L.ymin, L.ymax);
    double c0[3], c1[3];
    tl_render_color(0, c0);
    tl_render_color(1, c1);
    /* each curve in its colour where its own points project (the overlay
     * is dashed: of three points near each other one at least is inked) */
    int own = 0, over = 0;
    for (int k = 1; k < 20; k++) {
        double x = 2 * TPI * k / 20.0, px, py, qx, qy;
        tl_render_project(&L, x, sin(x), 0, &px, &py);
        tl_render_project(&L, x, sin(x) + 0.6, 0, &qx, &qy);
        if (in_box(L.legend, px, py, 4) || in_box(L.legend, qx, qy, 4))
            continue;
        own += colour_near(&im, px, py, c0);
        over += colour_near(&im, qx, qy, c1) || colour_near(&im, qx + 3, qy, c1);
    }
    ck_assert_msg(own >= 15, "the figure's own curve found at %d of 19 points", own);
    ck_assert_msg(over >= 12, "the overlay's curve found at %d of 19 points", over);
    /* a legend with both colours */
    ck_assert_msg(L.legend[2] > 0, "no legend");
    ck_assert_int_gt(count_colour(&im, L.legend, NULL, c0), 10);
    ck_assert_int_gt(count_colour(&im, L.legend, NULL, c1), 5);
    free(im.px);
    /* its entries name the runs */
    rd_fig f;
    tl_error err = {0};
    ck_assert_msg(rd_resolve(&sine_fig, &a, &o, &f, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(f.nleg, 2);
    ck_assert_str_eq(f.leg[0].text, "variant 7");
    ck_assert_str_eq(f.leg[1].text, "variant 9");
    ck_assert_int_eq(f.leg[0].overlay, 0);
    ck_assert_int_eq(f.leg[1].overlay, 1);
    ck_assert_msg(fabs(f.ymax - 1.6) < 1e-3, "data ymax %g, wanted 1.6 (the overlay's)", f.ymax);
    rd_fig_free(&f);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

/* Runs problem id (variant n, method m) into r. */
static void run_problem(const tl_problem *p, size_t n, tl_method m, double *shown, tl_result *r)
{
    tl_variants v;
    tl_error err = {0};
    ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_msg(tl_app_values(p, &v, n, shown, &err) == TL_OK, "%s", err.msg);
    tl_variants_free(&v);
    tl_run_opts ro = {.method = m};
    tl_result_init(r);
    ck_assert_msg(tl_problem_run(p, shown, &ro, r) == TL_OK, "%s", r->message);
}

/* Exports fig of (p, main run) with the overlay as the CLI does, reads the
 * PNG back and counts each run's colour in the plot area outside the
 * legend. */
static void exported_two_colours(const char *id, size_t n, tl_method m, size_t n2,
                                 tl_method m2, const char *figid, const char *file,
                                 const char *label, const char *olabel)
{
    const tl_problem *p = tl_problem_find(id);
    ck_assert_ptr_nonnull(p);
    double shown[TL_MAX_PARAMS], shown2[TL_MAX_PARAMS];
    tl_result a, b;
    run_problem(p, n, m, shown, &a);
    run_problem(p, n2, m2, shown2, &b);
    size_t nm;
    const tl_method_def *md = tl_problem_methods(p, &nm);
    tl_app_origin o = {.variant = n, .method = m}, o2 = {.variant = n2, .method = m2};
    tl_export_opts eo = {.figures = figid, .overlay = &b, .overlay_origin = &o2,
                         .overlay_method = m2 != m ? md[m2].id : NULL};
    tl_export_list files;
    tl_error err = {0};
    ck_assert_msg(tl_app_export_with(p, &a, &o, shown, NULL, tmpdir, "png", &eo, &files, &err) ==
                      TL_OK,
                  "%s", err.msg);
    char path[512];
    tpath(path, sizeof path, file);
    int found = 0, pngs = 0;
    for (size_t i = 0; i < files.count; i++) {
        found |= strcmp(files.paths[i], path) == 0;
        pngs += strstr(files.paths[i], ".png") != NULL;
    }
    ck_assert_msg(found, "%s not written", path);
    ck_assert_int_eq(pngs, 1); /* --figures: that one alone */
    /* the labels the legend gets */
    char l1[128], l2[128];
    tl_app_overlay_labels(p, &o, &eo, l1, l2, sizeof l1);
    ck_assert_str_eq(l1, label);
    ck_assert_str_eq(l2, olabel);
    /* the layout of the same figure with the same options */
    const tl_figure_def *fig = NULL;
    for (size_t f = 0; f < p->nfigures; f++)
        if (strcmp(p->figures[f].id, figid) == 0)
            fig = &p->figures[f];
    ck_assert_ptr_nonnull(fig);
    tl_render_opts ro;
    tl_render_opts_default(&ro);
    ro.overlay = &b;
    ro.label = l1;
    ro.overlay_label = l2;
    tl_render_layout L;
    ck_assert_msg(tl_render_layout_get(fig, &a, &ro, &L, &err) == TL_OK, "%s", err.msg);
    img im;
    img_read(path, &im);
    ck_assert_int_eq(im.w, L.width_px);
    double c0[3], c1[3];
    tl_render_color(0, c0);
    tl_render_color(1, c1);
    long k0 = count_colour(&im, L.plot, L.legend, c0);
    long k1 = count_colour(&im, L.plot, L.legend, c1);
    ck_assert_msg(k0 > 200 && k1 > 200, "%s: %ld pixels of the first run's colour, %ld of the "
                  "overlay's, in the plot area", file, k0, k1);
    free(im.px);
    tl_result_free(&a);
    tl_result_free(&b);
}

START_TEST(compare_method_exports_two_colours)
{
    exported_two_colours("entry", 5, TL_METHOD_ACCURATE, 5, TL_METHOD_BOOK, "load",
                         "entry-v5-load-vs-book.png", "accurate", "book");
}
END_TEST

START_TEST(overlay_variant_exports_two_colours)
{
    exported_two_colours("groundtrack", 7, 0, 9, 0, "map", "groundtrack-v7-map-vs-v9.png",
                         "variant 7", "variant 9");
}
END_TEST

START_TEST(figures_list_and_sizes_checked)
{
    const tl_problem *p = tl_problem_find("entry");
    tl_error err = {0};
    tl_export_opts eo = {.figures = "load,nope"};
    ck_assert_int_eq(tl_app_export_opts_check(p, &eo, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "\"nope\"") && strstr(err.msg, "load, heat"), "%s", err.msg);
    eo = (tl_export_opts){.figures = "load,heat"};
    ck_assert_int_eq(tl_app_export_opts_check(p, &eo, &err), TL_OK);
    ck_assert(tl_app_figure_wanted("load,heat", "heat"));
    ck_assert(!tl_app_figure_wanted("load,heat", "hea"));
    ck_assert(!tl_app_figure_wanted("load,heat", "hv"));
    eo = (tl_export_opts){.dpi = 49};
    ck_assert_int_eq(tl_app_export_opts_check(p, &eo, &err), TL_EINVAL);
    ck_assert_msg(strstr(err.msg, "--dpi"), "%s", err.msg);
    int w = 0, h = 0;
    ck_assert_int_eq(tl_app_parse_size("1200x800", &w, &h, &err), TL_OK);
    ck_assert_int_eq(w, 1200);
    ck_assert_int_eq(h, 800);
    ck_assert_int_eq(tl_app_parse_size("199x800", &w, &h, &err), TL_EINVAL);
    ck_assert_int_eq(tl_app_parse_size("1200x", &w, &h, &err), TL_EINVAL);
    ck_assert_int_eq(tl_app_parse_size("1200x800x3", &w, &h, &err), TL_EINVAL);
    /* pixels -> mm at the dpi give those pixels back (round(mm / 25.4 * dpi)) */
    eo = (tl_export_opts){.width_px = 1201, .height_px = 777};
    double wm = 0, hm = 0;
    tl_app_png_size(&eo, 300, &wm, &hm);
    ck_assert_int_eq((int)lround(wm / 25.4 * 300), 1201);
    ck_assert_int_eq((int)lround(hm / 25.4 * 300), 777);
}
END_TEST

static Suite *make(void)
{
    Suite *s = suite_create("figures_overlay");
    TCase *tc = tcase_create("overlay");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, overlay_draws_both_runs_on_one_axes);
    tcase_add_test(tc, compare_method_exports_two_colours);
    tcase_add_test(tc, overlay_variant_exports_two_colours);
    tcase_add_test(tc, figures_list_and_sizes_checked);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return render_test_main("/tmp/tl-figov-XXXXXX", make);
}
