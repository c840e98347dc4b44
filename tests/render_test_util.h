/* trajlab render tests: the helpers that test_render, test_render_bars and
 * test_groundtrack_png share: a scratch directory for the files they write,
 * reading files and PNGs back, pixels and colours, the coastlines, the
 * checks of a refused figure and of a text preview's rows.
 *
 * Everything is static inline, so a test that uses only part of it builds
 * without "defined but not used" errors. The Check assertions stay inside
 * the helpers, as they were in each test. */
#ifndef TL_RENDER_TEST_UTIL_H
#define TL_RENDER_TEST_UTIL_H

#include <dirent.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check_tap.h"
#include "render/render.h"

/* ---- the scratch directory ------------------------------------------------ */

/* Where a test writes its figures: made by render_test_main. */
static char tmpdir[256];

/* The path of file name in tmpdir, so tests name their files only. */
static inline void tpath(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", tmpdir, name);
}

/* Does path exist? (A refused figure must write no file.) */
static inline int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Any entry of tmpdir whose name starts with prefix (temporaries too). */
static inline int left_behind(const char *prefix)
{
    DIR *d = opendir(tmpdir);
    ck_assert_ptr_nonnull(d);
    int found = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strncmp(e->d_name, prefix, strlen(prefix)) == 0)
            found = 1;
    closedir(d);
    return found;
}

/* Removes dir and the files in it, after the run. */
static inline void rm_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char p[1024];
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            unlink(p);
        }
    closedir(d);
    rmdir(dir);
}

/* The main of a render test: the figures go to a fresh directory made from
 * tmpl (removed after the run) or to $TL_RENDER_KEEP (kept, to look at);
 * then the suite make() builds is run, and the fonts and cairo's caches
 * are let go, so leak checkers see nothing of them. */
static inline int render_test_main(const char *tmpl, Suite *(*make)(void))
{
    const char *keep = getenv("TL_RENDER_KEEP"); /* a directory to keep the figures in */
    if (keep) {
        snprintf(tmpdir, sizeof tmpdir, "%s", keep);
        mkdir(tmpdir, 0777);
    } else {
        snprintf(tmpdir, sizeof tmpdir, "%s", tmpl);
        if (!mkdtemp(tmpdir))
            return EXIT_FAILURE;
    }
    int rc = tl_check_main(make());
    if (!keep)
        rm_tree(tmpdir);
    tl_render_shutdown();
    return rc;
}

/* ---- files ---------------------------------------------------------------- */

/* The whole of a written file (SVG, PDF, PNG bytes), NUL-terminated; its
 * length in *len. */
static inline char *slurp(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    ck_assert_msg(fp != NULL, "cannot open %s", path);
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    ck_assert_ptr_nonnull(buf);
    ck_assert_uint_eq(fread(buf, 1, (size_t)n, fp), (size_t)n);
    buf[n] = '\0';
    fclose(fp);
    *len = (size_t)n;
    return buf;
}

/* The shipped coastlines, to draw maps with and to look for them in the
 * picture: from dir/maps; dir NULL: from $TRAJLAB_DATA/maps, or else the
 * source tree's share/maps ($top_srcdir, set by the test harness). */
static inline void coast_load(const char *dir, tl_polylines *pl)
{
    char path[4096];
    if (!dir)
        dir = getenv("TRAJLAB_DATA");
    if (dir)
        snprintf(path, sizeof path, "%s/maps/ne_110m_land_outlines.txt", dir);
    else
        snprintf(path, sizeof path, "%s/share/maps/ne_110m_land_outlines.txt",
                 getenv("top_srcdir") ? getenv("top_srcdir") : ".");
    tl_error err = {0};
    ck_assert_msg(tl_polylines_load(path, pl, &err) == TL_OK, "%s", err.msg);
}

/* ---- reading PNGs back ---------------------------------------------------- */

/* A PNG read back as 8-bit RGB; free px. */
typedef struct img {
    int w, h;
    unsigned char *px; /* RGB */
} img;

/* Reads the PNG at path into im, so the tests check the pixels written. must:
 * every failure is a failed assertion (with libpng's reason); otherwise -1,
 * with nothing left allocated, for the caller to assert on. 0: read. */
static inline int img_load(const char *path, img *im, int must)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    int ok = png_image_begin_read_from_file(&pi, path) != 0;
    if (must)
        ck_assert_msg(ok, "%s: %s", path, pi.message);
    if (!ok)
        return -1;
    pi.format = PNG_FORMAT_RGB;
    im->w = (int)pi.width;
    im->h = (int)pi.height;
    im->px = malloc(PNG_IMAGE_SIZE(pi));
    if (must)
        ck_assert_ptr_nonnull(im->px);
    ok = im->px && png_image_finish_read(&pi, NULL, im->px, 0, NULL);
    if (must)
        ck_assert_msg(ok, "%s: %s", path, pi.message);
    if (!ok) {
        free(im->px);
        im->px = NULL;
        png_image_free(&pi);
        return -1;
    }
    return 0;
}

/* Reads the PNG at path into im; any failure fails the test. */
static inline void img_read(const char *path, img *im)
{
    img_load(path, im, 1);
}

/* The RGB of pixel (x, y), which must be inside the image. */
static inline const unsigned char *pix(const img *im, int x, int y)
{
    return im->px + 3 * ((size_t)y * (size_t)im->w + (size_t)x);
}

/* Distance of pixel p from colour rgb (0..1 a channel), in 0..255 units:
 * how the tests tell a curve's colour. */
static inline double cdist(const unsigned char *p, const double rgb[3])
{
    double d = 0;
    for (int k = 0; k < 3; k++) {
        double e = p[k] - 255.0 * rgb[k];
        d += e * e;
    }
    return sqrt(d);
}

/* Luminance of pixel p (0..255): how the tests tell text and black lines. */
static inline double lum(const unsigned char *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/* Is (x, y) inside box b = {x, y, w, h} grown by m? A box of no width
 * (a part the layout has not) holds nothing. */
static inline int in_box(const double b[4], double x, double y, double m)
{
    return b[2] > 0 && x >= b[0] - m && x <= b[0] + b[2] + m && y >= b[1] - m &&
           y <= b[1] + b[3] + m;
}

/* Coloured pixels (channels more than 30 apart) outside every one of the nb
 * boxes (each grown by 1.5 px): outside the plot, the legend and the colour
 * bar a figure has only white, grey and black. The first one's place goes
 * to *fx, *fy (-1 when there is none). */
static inline long coloured_outside(const img *im, const double *const *boxes, int nb,
                                    long *fx, long *fy)
{
    long coloured = 0;
    *fx = *fy = -1;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            int inside = 0;
            for (int b = 0; b < nb && !inside; b++)
                inside = in_box(boxes[b], x, y, 1.5);
            if (inside)
                continue;
            const unsigned char *p = pix(im, x, y);
            int mx = p[0] > p[1] ? (p[0] > p[2] ? p[0] : p[2]) : (p[1] > p[2] ? p[1] : p[2]);
            int mn = p[0] < p[1] ? (p[0] < p[2] ? p[0] : p[2]) : (p[1] < p[2] ? p[1] : p[2]);
            if (mx - mn > 30 && coloured++ == 0) {
                *fx = x;
                *fy = y;
            }
        }
    return coloured;
}

/* ---- rendering ------------------------------------------------------------ */

/* Renders fig to <name> in tmpdir with options o (NULL: the defaults),
 * gets the layout the same options give, and reads the PNG back. */
static inline void render_read(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, const char *name, img *im,
                               tl_render_layout *L)
{
    char path[512];
    tpath(path, sizeof path, name);
    tl_error err = {0};
    ck_assert_msg(tl_render_file(fig, res, o, path, &err) == TL_OK, "%s", err.msg);
    ck_assert_msg(tl_render_layout_get(fig, res, o, L, &err) == TL_OK, "%s", err.msg);
    img_read(path, im);
}

/* Rendering fig to <name> in tmpdir with options o is refused (TL_EINVAL),
 * with words in the message, and leaves no file, not even a temporary;
 * *err holds the refusal, for the caller's further checks. */
static inline void expect_refused(const tl_figure_def *fig, const tl_result *r,
                                  const tl_render_opts *o, const char *name, const char *words,
                                  tl_error *err)
{
    char path[512];
    tpath(path, sizeof path, name);
    tl_status st = tl_render_file(fig, r, o, path, err);
    ck_assert_msg(st == TL_EINVAL, "%s: status %d (%s)", name, (int)st, err->msg);
    ck_assert_msg(strstr(err->msg, words) != NULL, "%s: message \"%s\" lacks \"%s\"", name,
                  err->msg, words);
    ck_assert_msg(!exists(path) && !left_behind(name), "%s: a file was left", name);
}

/* ---- the text preview ----------------------------------------------------- */

/* The preview cells of a grid of dots (2 x 4 a cell; dot[j * 2 cols + i]),
 * as the mapping in render.h gives them, into lines[0 .. rows - 1]: each
 * line cols cells, NUL-terminated. Unicode braille (utf8): dots 1,2,3,7 down
 * the left column, 4,5,6,8 down the right; dot k is bit k-1 of the offset
 * from U+2800. ASCII: ':' with dots in the top and bottom halves, '\'' in
 * the top only, '.' in the bottom only, ' ' with none. */
static inline void dots_to_cells(const unsigned char *dot, int cols, int rows, int utf8,
                                 char **lines)
{
    int W = 2 * cols;
    static const int num[4][2] = {{1, 4}, {2, 5}, {3, 6}, {7, 8}};
    for (int r = 0; r < rows; r++) {
        char *s = lines[r];
        for (int c = 0; c < cols; c++) {
            unsigned v = 0;
            int top = 0, bot = 0;
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 2; b++)
                    if (dot[(4 * r + a) * W + 2 * c + b]) {
                        v |= 1u << (num[a][b] - 1);
                        top |= a < 2;
                        bot |= a >= 2;
                    }
            if (utf8) {
                unsigned cp = 0x2800 + v;
                *s++ = (char)(0xE0 | (cp >> 12));
                *s++ = (char)(0x80 | ((cp >> 6) & 0x3F));
                *s++ = (char)(0x80 | (cp & 0x3F));
            } else {
                *s++ = top && bot ? ':' : top ? '\'' : bot ? '.' : ' ';
            }
        }
        *s = '\0';
    }
}

/* The rows of a preview, the next rows lines of strtok_r state *save: each
 * a gutter (top on the first row, bottom on the last, blank between; all
 * three of one width), then the cells the test wants, lines[i]. */
static inline void check_preview_rows(char **save, int rows, const char *top,
                                      const char *bottom, const char *blank, char **lines)
{
    size_t w = strlen(top);
    for (int i = 0; i < rows; i++) {
        char *line = strtok_r(NULL, "\n", save);
        ck_assert_ptr_nonnull(line);
        const char *gut = i == 0 ? top : i == rows - 1 ? bottom : blank;
        ck_assert_msg(strncmp(line, gut, w) == 0, "row %d gutter: \"%s\"", i, line);
        const char *cells = line + w;
        ck_assert_msg(strcmp(cells, lines[i]) == 0, "row %d:\n got  \"%s\"\n want \"%s\"",
                      i, cells, lines[i]);
    }
}

#endif
