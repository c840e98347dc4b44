/* The ground-track figure of every variant, exported the way
 * `trajlab run groundtrack --variant N --out DIR` exports it, read back
 * with libpng: a real map (size, track pixels where the track's own points
 * project, land and sea where the coastlines put them). */
#include "check_tap.h"

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "constants.h"
#include "problem.h"
#include "render/render.h"
#include "render_test_util.h"

/* The pixel at (x, y), clamped into the image: the windows below may reach
 * past its edge. */
static const unsigned char *px(const img *im, long x, long y)
{
    if (x < 0) x = 0;
    if (y < 0) y = 0;
    if (x >= (long)im->w) x = (long)im->w - 1;
    if (y >= (long)im->h) y = (long)im->h - 1;
    return pix(im, (int)x, (int)y);
}

static int close_to(const unsigned char *p, const unsigned char *q, int tol)
{
    return abs(p[0] - q[0]) <= tol && abs(p[1] - q[1]) <= tol && abs(p[2] - q[2]) <= tol;
}

/* A pixel of colour c within 2 px of (x, y)? */
static int colour_near(const img *im, double x, double y, const unsigned char c[3])
{
    for (long dy = -2; dy <= 2; dy++)
        for (long dx = -2; dx <= 2; dx++)
            if (close_to(px(im, lround(x) + dx, lround(y) + dy), c, 40))
                return 1;
    return 0;
}

/* The most common colour of a 9x9 window: robust to a track line
 * crossing it. */
static void window_colour(const img *im, double x, double y, unsigned char out[3])
{
    int best = -1;
    for (long a = -4; a <= 4; a++)
        for (long b = -4; b <= 4; b++) {
            const unsigned char *c = px(im, lround(x) + a, lround(y) + b);
            int n = 0;
            for (long i = -4; i <= 4; i++)
                for (long j = -4; j <= 4; j++)
                    n += close_to(px(im, lround(x) + i, lround(y) + j), c, 6);
            if (n > best) {
                best = n;
                memcpy(out, c, 3);
            }
        }
}

static void check_variant(const tl_problem *p, const tl_variants *v, size_t n, const char *dir)
{
    double shown[TL_MAX_PARAMS];
    tl_error err;
    tl_result res;
    tl_result_init(&res);
    ck_assert_int_eq(tl_app_values(p, v, n, shown, &err), TL_OK);
    ck_assert_msg(tl_problem_run(p, shown, NULL, &res) == TL_OK, "%s", res.message);
    tl_export_list files;
    ck_assert_msg(tl_app_export(p, &res, &(tl_app_origin){.variant = n}, shown, NULL, dir, "png", &files, &err) == TL_OK, "%s", err.msg);
    char path[4200];
    snprintf(path, sizeof path, "%s/groundtrack-v%zu-map.png", dir, n);
    img im;
    ck_assert_msg(img_load(path, &im, 0) == 0, "cannot read %s", path);

    tl_render_opts ro;
    tl_render_opts_default(&ro);
    tl_polylines coast;
    coast_load(tl_datadir(), &coast);
    ro.coast = &coast;
    tl_render_layout lay;
    ck_assert_int_eq(tl_render_layout_get(&p->figures[0], &res, &ro, &lay, &err), TL_OK);
    /* the default figure: 170 x 110 mm at 150 dpi */
    ck_assert_uint_eq(im.w, (png_uint_32)lround(170 / 25.4 * 150));
    ck_assert_uint_eq(im.h, (png_uint_32)lround(110 / 25.4 * 150));
    ck_assert_uint_eq(im.w, (png_uint_32)lay.width_px);
    ck_assert_uint_eq(im.h, (png_uint_32)lay.height_px);

    /* track pixels, in each revolution's colour, where the points project */
    const tl_series *s = tl_result_series(&res, "track");
    int clat = tl_series_col(s, "lat"), clon = tl_series_col(s, "lon"), crev = tl_series_col(s, "rev");
    size_t hit = 0;
    for (size_t r = 0; r < s->nrows; r++) {
        double x, y, rgb[3];
        tl_render_project(&lay, tl_series_shown(s, r, (size_t)clon), tl_series_shown(s, r, (size_t)clat), 0, &x, &y);
        tl_render_color((int)tl_series_get(s, r, (size_t)crev) - 1, rgb);
        unsigned char c[3] = {(unsigned char)lround(rgb[0] * 255), (unsigned char)lround(rgb[1] * 255),
                              (unsigned char)lround(rgb[2] * 255)};
        hit += (size_t)colour_near(&im, x, y, c);
    }
    /* later revolutions, the start mark and the legend may cover a few points */
    ck_assert_msg(hit >= s->nrows * 9 / 10, "variant %zu: %zu of %zu track points drawn", n, hit, s->nrows);

    /* land where the continents are, sea where the oceans are */
    static const double land[][2] = {{20, 15}, {-55, -10}, {100, 62}, {134, -25}, {-100, 40}};
    static const double sea[][2] = {{-140, -20}, {-30, 20}, {75, -30}, {170, 30}};
    unsigned char l0[3], s0[3], c[3];
    double x, y;
    tl_render_project(&lay, land[0][0], land[0][1], 0, &x, &y);
    window_colour(&im, x, y, l0);
    tl_render_project(&lay, sea[0][0], sea[0][1], 0, &x, &y);
    window_colour(&im, x, y, s0);
    ck_assert_msg(!close_to(l0, s0, 6), "land and sea have the same colour");
    /* the start mark and its label may cover one sample of each */
    int nland = 0, nsea = 0;
    for (size_t k = 0; k < 5; k++) {
        tl_render_project(&lay, land[k][0], land[k][1], 0, &x, &y);
        window_colour(&im, x, y, c);
        nland += close_to(c, l0, 6);
    }
    for (size_t k = 0; k < 4; k++) {
        tl_render_project(&lay, sea[k][0], sea[k][1], 0, &x, &y);
        window_colour(&im, x, y, c);
        nsea += close_to(c, s0, 6);
    }
    ck_assert_msg(nland >= 4 && nsea >= 3, "variant %zu: land at %d of 5 land points, sea at %d of 4 sea points",
                  n, nland, nsea);
    tl_polylines_free(&coast);
    free(im.px);
    /* every file the export wrote (the map, the series, the summary) */
    for (size_t k = 0; k < files.count; k++)
        unlink(files.paths[k]);
    tl_result_free(&res);
}

START_TEST(every_variant_draws_a_real_map)
{
    const tl_problem *p = tl_problem_find("groundtrack");
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(v.count, 20);
    char dir[] = "/tmp/trajlab-test-XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(dir));
    check_variant(p, &v, (size_t)_i, dir);
    rmdir(dir);
    tl_variants_free(&v);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("groundtrack_png");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_checked_fixture(tc, NULL, tl_render_shutdown);
    tcase_add_loop_test(tc, every_variant_draws_a_real_map, 1, 21);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    int st = tl_check_main(suite());
    return st;
}
