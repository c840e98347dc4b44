/* trajlab render tests: the fast PNG path of issue 15 (font face made once
 * from its file, a pixel buffer kept per thread, rows deflated by
 * rd_png_deflate) keeps the pixels. The truth is cairo's own: its PNG
 * writer on a fresh surface, its fontconfig-matched "DejaVu Sans", and
 * libpng/zlib's decoder (which checks the Adler-32 and the CRCs). */
#include <cairo-ft.h>
#include <cairo.h>
#include <pthread.h>

#include "render/render_impl.h"
#include "render_fixtures.h"
#include "render_test_util.h"

/* The figure drawn by cairo on a fresh surface and written by cairo's own
 * PNG writer (cairo_surface_write_to_png): the pixels to get back. */
static void cairo_drawn(const tl_figure_def *fig, const tl_result *res,
                            const tl_render_opts *o, const char *path)
{
    tl_error err = {0};
    rd_fig f;
    rd_layout L;
    ck_assert_int_eq(rd_resolve(fig, res, o, &f, &err), TL_OK);
    ck_assert_int_eq(rd_layout_make(&f, o, &L, &err), TL_OK);
    cairo_surface_t *s =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, L.pub.width_px, L.pub.height_px);
    cairo_t *cr = cairo_create(s);
    rd_draw(cr, &f, &L);
    cairo_destroy(cr);
    ck_assert_int_eq(cairo_surface_write_to_png(s, path), CAIRO_STATUS_SUCCESS);
    cairo_surface_destroy(s);
    rd_fig_free(&f);
}

static void same_pixels(const char *got_path, const char *want_path)
{
    img got, want;
    img_read(got_path, &got);
    img_read(want_path, &want);
    ck_assert_int_eq(got.w, want.w);
    ck_assert_int_eq(got.h, want.h);
    size_t n = (size_t)got.w * (size_t)got.h, bad = 0, first = n;
    for (size_t i = 0; i < n; i++)
        if (memcmp(got.px + 3 * i, want.px + 3 * i, 3) != 0 && bad++ == 0)
            first = i;
    ck_assert_msg(bad == 0, "%s: %zu of %zu pixels differ from cairo's, the first at (%zu, %zu)",
                  got_path, bad, n, first % (size_t)got.w, first / (size_t)got.w);
    free(got.px);
    free(want.px);
}

/* A map, a larger line plot (a bigger buffer), the map again (the buffer
 * of the larger figure reused: nothing of it may show through). */
START_TEST(pixels_as_cairo_draws_them)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result map, line;
    fx_groundtrack(&map, 301);
    fx_ascent(&line, 2000);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.coast = &pl;
    tl_render_opts big = o;
    big.dpi = 200;
    struct {
        const tl_figure_def *fig;
        const tl_result *res;
        const tl_render_opts *o;
    } seq[] = {{&fx_map_fig, &map, &o}, {&fx_line_fig, &line, &big}, {&fx_map_fig, &map, &o}};
    char got[512], want[512];
    tl_error err = {0};
    for (size_t i = 0; i < sizeof seq / sizeof seq[0]; i++) {
        tpath(got, sizeof got, "fast.png");
        tpath(want, sizeof want, "cairo.png");
        ck_assert_msg(tl_render_file(seq[i].fig, seq[i].res, seq[i].o, got, &err) == TL_OK, "%s",
                      err.msg);
        cairo_drawn(seq[i].fig, seq[i].res, seq[i].o, want);
        same_pixels(got, want);
    }
    tl_result_free(&map);
    tl_result_free(&line);
    tl_polylines_free(&pl);
}
END_TEST

/* rd_png_deflate's stream in a PNG of w x h (libpng writes the chunks, as
 * output.c does), read back by libpng and compared with the pixels. */
static void deflate_round_trip(const uint32_t *px, int w, int h)
{
    unsigned char *z;
    size_t nz;
    ck_assert_int_eq(rd_png_deflate((const unsigned char *)px, 4 * w, w, h, &z, &nz), 0);
    char path[512];
    tpath(path, sizeof path, "deflate.png");
    FILE *fp = fopen(path, "wb");
    ck_assert_ptr_nonnull(fp);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    ck_assert_int_eq(setjmp(png_jmpbuf(png)), 0);
    png_init_io(png, fp);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_chunk(png, (png_const_bytep) "IDAT", z, nz);
    png_write_chunk(png, (png_const_bytep) "IEND", NULL, 0);
    png_destroy_write_struct(&png, &info);
    ck_assert_int_eq(fclose(fp), 0);
    free(z);
    img im;
    img_read(path, &im);
    ck_assert_int_eq(im.w, w);
    ck_assert_int_eq(im.h, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t p = px[(size_t)y * (size_t)w + (size_t)x];
            const unsigned char *q = pix(&im, x, y);
            ck_assert_msg(q[0] == (p >> 16 & 255) && q[1] == (p >> 8 & 255) && q[2] == (p & 255),
                          "%d x %d: pixel (%d, %d) is %02x%02x%02x, wanted %06x", w, h, x, y, q[0],
                          q[1], q[2], (unsigned)(p & 0xffffff));
        }
    free(im.px);
}

/* The images a figure never is, and the edges of the encoder: noise (all
 * literals, the 9-bit codes too), one pixel, runs far longer than a
 * match's 258 bytes, rows equal to the one above, and rows too long for
 * the distance of the row above (over 32768 bytes: runs only). */
START_TEST(deflate_edge_images)
{
    static const int size[][2] = {{1, 1}, {2, 3}, {97, 61}, {1004, 20}, {11000, 3}};
    for (size_t s = 0; s < sizeof size / sizeof size[0]; s++) {
        int w = size[s][0], h = size[s][1];
        uint32_t *px = malloc((size_t)w * (size_t)h * 4);
        ck_assert_ptr_nonnull(px);
        uint32_t r = 12345;
        for (int kind = 0; kind < 3; kind++) {
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    uint32_t *p = &px[(size_t)y * (size_t)w + (size_t)x];
                    r = r * 1103515245u + 12345u;
                    if (kind == 0) /* noise, the unused byte too */
                        *p = r;
                    else if (kind == 1) /* white with a few dots, every row alike */
                        *p = x % 37 == 5 ? 0xff1f77b4u : 0xffffffffu;
                    else /* bands and stripes: runs, rows alike, rows not */
                        *p = (y % 3 == 0 ? (uint32_t)x / 300 * 0x101010u : 0xfffefdu) ^
                             (x % 1000 == 999 ? (r >> 8) : 0u);
                }
            deflate_round_trip(px, w, h);
        }
        free(px);
    }
}
END_TEST

/* A line of text in Latin, Greek and Cyrillic drawn with face, the options
 * of rd_font, into a fresh surface; the surface is returned. */
static cairo_surface_t *text_with(cairo_font_face_t *face)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 600, 60);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    rd_font(cr, 17.3);
    cairo_set_font_face(cr, face);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 4.3, 40.6);
    cairo_show_text(cr, "Load factor n(t), φ λ δ Δ, перегрузка ЖЩЫ 0.5 km/s²");
    cairo_destroy(cr);
    cairo_surface_flush(s);
    return s;
}

/* The face made from the file draws the very pixels of the one fontconfig
 * finds for "DejaVu Sans" (the face the figures had before). */
START_TEST(font_face_as_fontconfig_finds_it)
{
    cairo_font_face_t *face = rd_font_face();
    ck_assert_ptr_nonnull(face);
    ck_assert_int_eq(cairo_font_face_get_type(face), CAIRO_FONT_TYPE_FT);
    ck_assert_ptr_eq(rd_font_face(), face); /* made once */
    cairo_font_face_t *toy = cairo_toy_font_face_create("DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                                                        CAIRO_FONT_WEIGHT_NORMAL);
    cairo_surface_t *a = text_with(face), *b = text_with(toy);
    int stride = cairo_image_surface_get_stride(a);
    const unsigned char *pa = cairo_image_surface_get_data(a), *pb = cairo_image_surface_get_data(b);
    long inked = 0;
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 600; x++) {
            uint32_t u, v;
            memcpy(&u, pa + (size_t)y * (size_t)stride + 4 * (size_t)x, 4);
            memcpy(&v, pb + (size_t)y * (size_t)stride + 4 * (size_t)x, 4);
            ck_assert_msg((u & 0xffffff) == (v & 0xffffff), "pixel (%d, %d): %06x, fontconfig's %06x",
                          x, y, u & 0xffffff, v & 0xffffff);
            inked += (u & 0xffffff) != 0xffffff;
        }
    ck_assert_int_gt(inked, 2000); /* the text was drawn at all */
    cairo_surface_destroy(a);
    cairo_surface_destroy(b);
    cairo_font_face_destroy(toy);
}
END_TEST

/* Figures drawn in two threads at once come out as drawn alone (the face
 * shared, each thread its own pixel buffer). */
typedef struct par_job {
    const tl_figure_def *fig;
    const tl_result *res;
    const tl_render_opts *o;
    char path[512];
    int bad;
} par_job;

static void *par_run(void *v)
{
    par_job *j = v;
    tl_error err = {0};
    for (int i = 0; i < 4; i++)
        j->bad |= tl_render_file(j->fig, j->res, j->o, j->path, &err) != TL_OK;
    return NULL;
}

START_TEST(threads_draw_alike)
{
    tl_polylines pl;
    coast_load(NULL, &pl);
    tl_result map, line;
    fx_groundtrack(&map, 301);
    fx_ascent(&line, 500);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.coast = &pl;
    par_job j[2] = {{&fx_map_fig, &map, &o, "", 0}, {&fx_line_fig, &line, &o, "", 0}};
    tpath(j[0].path, sizeof j[0].path, "par-map.png");
    tpath(j[1].path, sizeof j[1].path, "par-line.png");
    pthread_t t[2];
    for (int i = 0; i < 2; i++)
        ck_assert_int_eq(pthread_create(&t[i], NULL, par_run, &j[i]), 0);
    for (int i = 0; i < 2; i++) {
        ck_assert_int_eq(pthread_join(t[i], NULL), 0);
        ck_assert_int_eq(j[i].bad, 0);
    }
    char want[512];
    tpath(want, sizeof want, "par-want.png");
    cairo_drawn(&fx_map_fig, &map, &o, want);
    same_pixels(j[0].path, want);
    cairo_drawn(&fx_line_fig, &line, &o, want);
    same_pixels(j[1].path, want);
    tl_result_free(&map);
    tl_result_free(&line);
    tl_polylines_free(&pl);
}
END_TEST

static Suite *png_suite(void)
{
    Suite *s = suite_create("render_png");
    TCase *k = tcase_create("png");
    tcase_set_timeout(k, 120);
    tcase_add_checked_fixture(k, NULL, tl_render_shutdown);
    tcase_add_test(k, pixels_as_cairo_draws_them);
    tcase_add_test(k, deflate_edge_images);
    tcase_add_test(k, font_face_as_fontconfig_finds_it);
    tcase_add_test(k, threads_draw_alike);
    suite_add_tcase(s, k);
    return s;
}

int main(void)
{
    return render_test_main("/tmp/test_render_png.XXXXXX", png_suite);
}
