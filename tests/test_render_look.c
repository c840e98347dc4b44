/* trajlab render: the look of issue 13: colours past the palette, the
 * compact legend of many groups, mono line styles, labels clear of the
 * curves, twin axes whose maxima lie apart, and the styled text preview.
 *
 * The truths: distinguishable colours (a distance in RGB), the pixels of
 * the PNG read back along a line of known place, the dash periods the
 * renderer documents, label boxes tested against the segments between
 * the series' own points (projected here through the public layout), and
 * a preview whose dots follow in closed form from a diagonal and a
 * horizontal line. */
#include "check_tap.h"

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "problem.h"
#include "render/render.h"
#include "render_fixtures.h"
#include "render_test_util.h"

/* ---- synthetic figures --------------------------------------------------- */

static const tl_column lines_cols[] = {
    {"x", "x", "", 1.0}, {"a", "a", "", 1.0}, {"b", "b", "", 1.0},
    {"c", "c", "", 1.0}, {"d", "d", "", 1.0}, {"g", "group", "", 1.0},
};

/* Four horizontal lines y = 1, 2, 3, 4 over x = 0..10. */
static const tl_figure_def flat_fig = {
    .id = "flat", .title = "Flat", .kind = TL_FIG_LINE, .ncurves = 4,
    .curves = {{"s", "x", "a", "first", 0}, {"s", "x", "b", "second", 0},
               {"s", "x", "c", "third", 0}, {"s", "x", "d", "fourth", 0}}};

static void flat_result(tl_result *r)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("s", lines_cols, 6);
    for (int i = 0; i <= 200; i++) {
        double row[6] = {i * 0.05, 1, 2, 3, 4, 1};
        tl_series_append(s, row);
    }
    tl_result_add_series(r, s);
}

/* ---- colours ------------------------------------------------------------- */

START_TEST(fifteen_colours_distinct)
{
    double c[15][3];
    for (int i = 0; i < 15; i++) {
        tl_render_color(i, c[i]);
        /* not a grey: those are grid, text and land */
        double mx = fmax(c[i][0], fmax(c[i][1], c[i][2]));
        double mn = fmin(c[i][0], fmin(c[i][1], c[i][2]));
        ck_assert_msg(mx - mn > 0.2, "colour %d is grey (%g %g %g)", i, c[i][0], c[i][1],
                      c[i][2]);
    }
    for (int i = 0; i < 15; i++)
        for (int j = 0; j < i; j++) {
            double d = 255 * sqrt(pow(c[i][0] - c[j][0], 2) + pow(c[i][1] - c[j][1], 2) +
                                  pow(c[i][2] - c[j][2], 2));
            ck_assert_msg(d > 40, "colours %d and %d are %g of 255 apart", i, j, d);
        }
}
END_TEST

/* A ground track of 15 revolutions: 15 colours in the picture, and one
 * legend row ("revolution 1-15") instead of fifteen. */
START_TEST(groundtrack_15_revolutions)
{
    static const tl_column cols[] = {
        {"t", "time", "s", 1.0}, {"lon", "longitude", "deg", FX_D2R},
        {"lat", "latitude", "deg", FX_D2R}, {"rev", "revolution", "", 1.0}};
    static const tl_figure_def map = {
        .id = "map", .title = "Ground track", .kind = TL_FIG_MAP, .ncurves = 1,
        .curves = {{"track", "lon", "lat", "track", 0}}, .group_by = "rev"};
    tl_result r;
    tl_result_init(&r);
    tl_series *s = tl_series_new("track", cols, 4);
    size_t n = 15 * 100 + 1;
    for (size_t i = 0; i < n; i++) {
        double t = 15 * 5400.0 * (double)i / (double)(n - 1), row[4];
        fx_track_point(t, &row[1], &row[2]);
        row[0] = t;
        row[3] = 1 + floor(t / 5400.0 - 1e-9 * (i == n - 1));
        tl_series_append(s, row);
    }
    tl_result_add_series(&r, s);
    img im;
    tl_render_layout L;
    render_read(&map, &r, NULL, "track15.png", &im, &L);
    /* one legend row: the legend is less than two text lines high (8 pt
     * text, 1.45 lines, 4 pt padding: about 20 pt; 150 dpi) */
    double pt = 150 / 72.0;
    ck_assert_msg(L.legend[2] > 0 && L.legend[3] < 24 * pt, "legend %g px high", L.legend[3]);
    /* every revolution's colour on the map, where its points project */
    int col_of = tl_series_col(s, "rev");
    for (int rev = 1; rev <= 15; rev++) {
        double rgb[3];
        tl_render_color(rev - 1, rgb);
        int seen = 0, tried = 0;
        for (size_t i = 0; i < s->nrows; i++) {
            if ((int)tl_series_get(s, i, (size_t)col_of) != rev || i % 5)
                continue;
            double x, y;
            tl_render_project(&L, tl_series_shown(s, i, 1), tl_series_shown(s, i, 2), 0, &x,
                              &y);
            tried++;
            for (int dx = -1; dx <= 1; dx++)
                for (int dy = -1; dy <= 1; dy++)
                    if (cdist(pix(&im, (int)x + dx, (int)y + dy), rgb) < 30) {
                        seen++;
                        dx = dy = 2;
                    }
        }
        ck_assert_msg(seen > tried / 4, "revolution %d: its colour at %d of %d points", rev,
                      seen, tried);
    }
    free(im.px);
    tl_result_free(&r);
}
END_TEST

/* ---- mono ---------------------------------------------------------------- */

/* Along row y of the plot: the share of dark pixels and the number of
 * dark runs (dashes) per 100 points of length. */
static void dashes(const img *im, const tl_render_layout *L, double y, double *dark,
                   double *runs)
{
    int x0 = (int)L->plot[0] + 4, x1 = (int)(L->plot[0] + L->plot[2]) - 4, n = 0, r = 0;
    int prev = 0;
    for (int x = x0; x < x1; x++) {
        int d = 0;
        for (int dy = -1; dy <= 1; dy++)
            d |= lum(pix(im, x, (int)floor(y) + dy)) < 110;
        n += d;
        r += d && !prev;
        prev = d;
    }
    *dark = (double)n / (x1 - x0);
    *runs = r / ((x1 - x0) / (150 / 72.0) / 100);
}

START_TEST(mono_dash_patterns)
{
    tl_result r;
    flat_result(&r);
    tl_render_opts o;
    tl_render_opts_default(&o);
    o.mono = 1;
    img im;
    tl_render_layout L;
    render_read(&flat_fig, &r, &o, "mono.png", &im, &L);
    /* the documented patterns (points): solid; 6 on 3 off; dots 2.7
     * apart; 6, 2.6, dot, 2.6: dashes every 9, 2.7 and 11.3 points, the
     * dash-dot one two runs a period */
    const double want_runs[4] = {0, 100 / 9.0, 100 / 2.7, 200 / 11.3};
    double got_runs[4];
    for (int c = 0; c < 4; c++) {
        double x, y, dark;
        tl_render_project(&L, 5, c + 1, 0, &x, &y);
        dashes(&im, &L, y, &dark, &got_runs[c]);
        if (c == 0) {
            ck_assert_msg(dark > 0.97, "solid line: %g dark", dark);
        } else {
            ck_assert_msg(dark < 0.95, "curve %d: %g dark, no gaps", c, dark);
            TL_ASSERT_NEAR(got_runs[c], want_runs[c], 0.2 * want_runs[c]);
        }
        /* black, not a colour */
        const unsigned char *p = pix(&im, (int)L.plot[0] + 6, (int)floor(y));
        ck_assert(abs(p[0] - p[1]) < 40 && abs(p[1] - p[2]) < 40);
    }
    free(im.px);
    /* the SVG says it too: three distinct dash arrays, one solid line */
    o.format = TL_FMT_SVG;
    char path[512];
    tpath(path, sizeof path, "mono.svg");
    tl_error err;
    ck_assert_msg(tl_render_file(&flat_fig, &r, &o, path, &err) == TL_OK, "%s", err.msg);
    size_t len;
    char *svg = slurp(path, &len);
    char seen[8][64];
    int ns = 0;
    for (const char *q = svg; (q = strstr(q, "stroke-dasharray:")); q++) {
        q += strlen("stroke-dasharray:");
        const char *e = q + strcspn(q, ";\"");
        char v[64];
        snprintf(v, sizeof v, "%.*s", (int)(e - q), q);
        int k = 0;
        while (k < ns && strcmp(seen[k], v))
            k++;
        if (k == ns && ns < 8)
            snprintf(seen[ns++], sizeof seen[0], "%s", v);
    }
    /* the three dashed curves' patterns (their legend samples repeat
     * them; nothing else of this figure is dashed) */
    ck_assert_msg(ns == 3, "%d distinct dash arrays", ns);
    free(svg);
    tl_result_free(&r);
}
END_TEST

/* ---- labels and twin axes of the entry figures ------------------------ */

/* Does the segment a-b meet box {x, y, w, h}? Sampled every 0.25 px. */
static int seg_meets(const double b[4], double ax, double ay, double bx, double by)
{
    double len = hypot(bx - ax, by - ay);
    int n = (int)ceil(len / 0.25) + 1;
    for (int i = 0; i <= n; i++) {
        double x = ax + (bx - ax) * i / n, y = ay + (by - ay) * i / n;
        if (x >= b[0] && x <= b[0] + b[2] && y >= b[1] && y <= b[1] + b[3])
            return 1;
    }
    return 0;
}

static void check_labels(const tl_problem *p, const tl_result *res, size_t v,
                         const tl_figure_def *f)
{
    tl_render_opts o;
    tl_render_opts_default(&o);
    tl_render_layout L;
    tl_error err;
    ck_assert_msg(tl_render_layout_get(f, res, &o, &L, &err) == TL_OK, "%s", err.msg);
    for (size_t k = 0; k < f->ncurves; k++) {
        const tl_fig_curve *c = &f->curves[k];
        const tl_series *s = tl_result_series(res, c->series);
        int cx = tl_series_col(s, c->x), cy = tl_series_col(s, c->y);
        double px = NAN, py = NAN;
        for (size_t r = 0; r < s->nrows; r++) {
            double x, y;
            tl_render_project(&L, tl_series_shown(s, r, (size_t)cx),
                              tl_series_shown(s, r, (size_t)cy), c->right_axis, &x, &y);
            for (size_t l = 0; r > 0 && l < L.nlabels; l++)
                ck_assert_msg(!seg_meets(L.labels[l], px, py, x, y),
                              "%s variant %zu figure %s: label %zu {%g %g %g %g} crosses "
                              "curve %zu at row %zu",
                              p->id, v, f->id, l, L.labels[l][0], L.labels[l][1],
                              L.labels[l][2], L.labels[l][3], k + 1, r);
            px = x;
            py = y;
        }
    }
    /* twin axes: the two curves' highest points lie apart (at least 10 %
     * of the plot's height), and their lowest (3 %: an axis of data that
     * are not negative stops at 0) */
    if (f->ncurves == 2 && f->curves[1].right_axis && !f->curves[0].right_axis) {
        double top[2], bottom[2];
        for (int k = 0; k < 2; k++) {
            const tl_fig_curve *c = &f->curves[k];
            const tl_series *s = tl_result_series(res, c->series);
            int cx = tl_series_col(s, c->x), cy = tl_series_col(s, c->y);
            top[k] = INFINITY;
            bottom[k] = -INFINITY;
            for (size_t r = 0; r < s->nrows; r++) {
                double x, y;
                tl_render_project(&L, tl_series_shown(s, r, (size_t)cx),
                                  tl_series_shown(s, r, (size_t)cy), k, &x, &y);
                top[k] = fmin(top[k], y);
                bottom[k] = fmax(bottom[k], y);
            }
        }
        ck_assert_msg(fabs(top[0] - top[1]) > 0.1 * L.plot[3],
                      "%s variant %zu figure %s: maxima at %g and %g px", p->id, v, f->id,
                      top[0], top[1]);
        ck_assert_msg(fabs(bottom[0] - bottom[1]) > 0.03 * L.plot[3],
                      "%s variant %zu figure %s: minima at %g and %g px", p->id, v, f->id,
                      bottom[0], bottom[1]);
    }
}

START_TEST(entry_labels_clear)
{
    const tl_problem *p = tl_problem_find("entry");
    ck_assert_ptr_nonnull(p);
    tl_variants v;
    tl_error err;
    ck_assert_msg(tl_variants_load(tl_datadir(), p, &v, &err) == TL_OK, "%s", err.msg);
    size_t n = (size_t)_i;
    ck_assert(n <= v.count);
    double shown[TL_MAX_PARAMS];
    tl_result res;
    tl_result_init(&res);
    ck_assert_int_eq(tl_app_values(p, &v, n, shown, &err), TL_OK);
    ck_assert_msg(tl_problem_run(p, shown, NULL, &res) == TL_OK, "%s", res.message);
    for (size_t k = 0; k < p->nfigures; k++)
        check_labels(p, &res, n, &p->figures[k]);
    tl_result_free(&res);
    tl_variants_free(&v);
}
END_TEST

/* A threshold label on a plot whose curve runs along the top right, where
 * the label would go first: it moves where no curve passes. */
START_TEST(threshold_label_moves)
{
    static const tl_figure_def fig = {
        .id = "thr", .title = "Threshold", .kind = TL_FIG_LINE, .ncurves = 1,
        .curves = {{"s", "x", "a", "a", 0}}, .threshold = "lim"};
    tl_result r;
    tl_result_init(&r);
    tl_series *s = tl_series_new("s", lines_cols, 6);
    for (int i = 0; i <= 100; i++) {
        double x = i * 0.1, row[6] = {x, x < 5 ? 0 : 1.02, 0, 0, 0, 0};
        tl_series_append(s, row);
    }
    tl_result_add_series(&r, s);
    fx_number(&r, "lim", "limit", "", 1.0, 1.0);
    tl_render_layout L;
    tl_error err;
    ck_assert_msg(tl_render_layout_get(&fig, &r, NULL, &L, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_eq(L.nlabels, 1);
    const double *b = L.labels[0];
    double px = NAN, py = NAN;
    for (size_t i = 0; i < s->nrows; i++) {
        double x, y;
        tl_render_project(&L, tl_series_get(s, i, 0), tl_series_get(s, i, 1), 0, &x, &y);
        if (i > 0)
            ck_assert_msg(!seg_meets(b, px, py, x, y), "label crosses the curve at row %zu", i);
        px = x;
        py = y;
    }
    tl_result_free(&r);
}
END_TEST

/* ---- the styled preview -------------------------------------------------- */

/* Curve 0 along the bottom (y = 0), curve 1 the diagonal y = x, on a
 * canvas of 8 x 4 cells = 16 x 16 dots: the diagonal visits dots
 * (k, 15 - k), k = 0..15, one Bresenham step each, and the bottom line
 * dots (k, 15). */
static const tl_figure_def diag_fig = {
    .id = "diag", .title = "D", .kind = TL_FIG_LINE, .ncurves = 2,
    .curves = {{"s", "x", "a", "bottom", 0}, {"s", "x", "b", "diagonal", 0}}};

static void diag_result(tl_result *r)
{
    tl_result_init(r);
    tl_series *s = tl_series_new("s", lines_cols, 6);
    double r0[6] = {0, 0, 0, 0, 0, 0}, r1[6] = {1, 0, 1, 0, 0, 0};
    tl_series_append(s, r0);
    tl_series_append(s, r1);
    tl_result_add_series(r, s);
}

/* The i-th line of text (0-based), without the newline. */
static void line_of(const char *text, int i, char *out, size_t n)
{
    const char *p = text;
    for (int k = 0; k < i && p; k++) {
        p = strchr(p, '\n');
        p = p ? p + 1 : NULL;
    }
    ck_assert_ptr_nonnull(p);
    const char *e = strchr(p, '\n');
    size_t len = e ? (size_t)(e - p) : strlen(p);
    snprintf(out, n, "%.*s", (int)len, p);
}

static void utf8_cp(unsigned cp, char *out)
{
    out[0] = (char)(0xE0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[2] = (char)(0x80 | (cp & 0x3F));
    out[3] = '\0';
}

START_TEST(preview_styled_braille)
{
    tl_result r;
    diag_result(&r);
    tl_error err;
    char *t = tl_render_preview_styled(&diag_fig, &r, NULL, 8, 4, 1, &err);
    ck_assert_msg(t != NULL, "%s", err.msg);
    unsigned pat1 = tl_render_preview_pattern(1);
    ck_assert_uint_eq(tl_render_preview_pattern(0), 0xFF);
    ck_assert_uint_ne(pat1, 0xFF);
    static const unsigned bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    for (int row = 0; row < 4; row++) {
        char want[256] = "", got[256], cell[4];
        /* the gutter: "1" on the first row, "0" on the last, width 1 */
        snprintf(want, sizeof want, "%s ", row == 0 ? "1" : row == 3 ? "0" : " ");
        for (int c = 0; c < 8; c++) {
            unsigned v = 0;
            for (int dj = 0; dj < 4; dj++)
                for (int di = 0; di < 2; di++) {
                    int i = 2 * c + di, j = 4 * row + dj;
                    int on = (j == 15) || (j == 15 - i && ((pat1 >> (i % 8)) & 1u));
                    if (on)
                        v |= bit[dj][di];
                }
            utf8_cp(0x2800 + v, cell);
            strcat(want, cell);
        }
        line_of(t, row + 1, got, sizeof got);
        ck_assert_str_eq(got, want);
    }
    /* the legend: a sample of each pattern on the cells' second dot row */
    for (int k = 0; k < 2; k++) {
        unsigned pat = tl_render_preview_pattern(k);
        char want[128] = "  ", got[128], cell[4];
        for (int c = 0; c < 4; c++) {
            utf8_cp(0x2800 + (((pat >> (2 * c)) & 1u) ? 0x02u : 0u) +
                        (((pat >> (2 * c + 1)) & 1u) ? 0x10u : 0u),
                    cell);
            strcat(want, cell);
        }
        strcat(want, k == 0 ? " bottom" : " diagonal");
        line_of(t, 6 + k, got, sizeof got);
        ck_assert_str_eq(got, want);
    }
    free(t);
    tl_result_free(&r);
}
END_TEST

START_TEST(preview_styled_ascii)
{
    tl_result r;
    diag_result(&r);
    tl_error err;
    char *t = tl_render_preview_styled(&diag_fig, &r, NULL, 8, 4, 0, &err);
    ck_assert_msg(t != NULL, "%s", err.msg);
    for (const unsigned char *p = (const unsigned char *)t; *p; p++)
        ck_assert_msg(*p < 0x80, "a byte %#x in the ASCII preview", *p);
    /* cell (c, row) holds diagonal dots (k, 15 - k) for k = 2c, 2c + 1 when
     * 4 row <= 15 - k <= 4 row + 3, and the bottom dots in row 3 */
    for (int row = 0; row < 4; row++) {
        char want[64], got[64];
        snprintf(want, sizeof want, "%s ", row == 0 ? "1" : row == 3 ? "0" : " ");
        for (int c = 0; c < 8; c++) {
            int diag = 0;
            for (int k = 2 * c; k <= 2 * c + 1; k++)
                diag |= 15 - k >= 4 * row && 15 - k <= 4 * row + 3;
            int bottom = row == 3;
            size_t at = strlen(want);
            want[at] = diag && bottom ? '#' : diag ? 'o' : bottom ? '*' : ' ';
            want[at + 1] = '\0';
        }
        line_of(t, row + 1, got, sizeof got);
        ck_assert_str_eq(got, want);
    }
    char got[64];
    line_of(t, 6, got, sizeof got);
    ck_assert_str_eq(got, "  **** bottom");
    line_of(t, 7, got, sizeof got);
    ck_assert_str_eq(got, "  oooo diagonal");
    free(t);
    tl_result_free(&r);
}
END_TEST

/* A dashed guide between two curves takes no colour: the legend still
 * names each curve by its own entry, in order. */
START_TEST(preview_styled_names)
{
    static const tl_figure_def fig = {
        .id = "names", .title = "N", .kind = TL_FIG_LINE, .ncurves = 3,
        .curves = {{"s", "x", "a", "bottom", 0},
                   {"s", "x", "b", "guide", 0, TL_CURVE_DASHED},
                   {"s", "x", "b", "diagonal", 0}}};
    tl_result r;
    diag_result(&r);
    tl_error err;
    char *t = tl_render_preview_styled(&fig, &r, NULL, 8, 4, 0, &err);
    ck_assert_msg(t != NULL, "%s", err.msg);
    char got[64];
    line_of(t, 6, got, sizeof got);
    ck_assert_str_eq(got, "  **** bottom");
    line_of(t, 7, got, sizeof got);
    ck_assert_str_eq(got, "  oooo guide");
    line_of(t, 8, got, sizeof got);
    ck_assert_str_eq(got, "  ++++ diagonal");
    free(t);
    tl_result_free(&r);
}
END_TEST

static Suite *look_suite(void)
{
    Suite *s = suite_create("render_look");
    TCase *tc = tcase_create("look");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, fifteen_colours_distinct);
    tcase_add_test(tc, groundtrack_15_revolutions);
    tcase_add_test(tc, mono_dash_patterns);
    tcase_add_test(tc, threshold_label_moves);
    tcase_add_loop_test(tc, entry_labels_clear, 1, 21);
    tcase_add_test(tc, preview_styled_braille);
    tcase_add_test(tc, preview_styled_ascii);
    tcase_add_test(tc, preview_styled_names);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return render_test_main("/tmp/trajlab-look-XXXXXX", look_suite);
}
