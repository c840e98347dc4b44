/* trajlab render: figure files: PNG (cairo image + libpng), SVG, PDF.
 *
 * Every file goes through tl_atomic_open/commit: it appears whole or not
 * at all. The request is validated and laid out before the file is opened.
 * Nothing time-dependent is written: the PNG has no tIME chunk, the PDF no
 * creation date, the SVG no process-wide counters, so the same input gives
 * the same bytes.
 */
#include "render/render_impl.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>
#include <errno.h>
#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io/atomic.h"

/* cairo 1.16 writes the time of the run as the PDF's /CreationDate unless
 * told otherwise; an empty date leaves the entry out (checked by a test).
 * A fixed ISO date would come out without the "D:" prefix the PDF
 * standard asks for. */
#define RD_PDF_DATE ""

/* ---- PNG ----------------------------------------------------------------- */

static int key_ok(const char *k)
{
    size_t n = k ? strlen(k) : 0;
    if (n < 1 || n > 79 || k[0] == ' ' || k[n - 1] == ' ')
        return 0;
    for (size_t i = 0; i < n; i++)
        if ((unsigned char)k[i] < 32 || (unsigned char)k[i] > 126)
            return 0;
    return 1;
}

static int is_ascii(const char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s > 126 || ((unsigned char)*s < 32 && *s != '\n'))
            return 0;
    return 1;
}

static tl_status check_meta(const tl_render_opts *o, tl_error *err)
{
    for (size_t i = 0; i < o->nmeta; i++) {
        if (!key_ok(o->meta[i].key))
            return tl_error_set(err, TL_EINVAL,
                                "figure: metadata key %zu ('%s') must be 1 to "
                                "79 printable ASCII characters",
                                i + 1, o->meta[i].key ? o->meta[i].key : "");
        if (!o->meta[i].value)
            return tl_error_set(err, TL_EINVAL,
                                "figure: metadata '%s' has no value",
                                o->meta[i].key);
    }
    return TL_OK;
}

typedef struct png_job {
    FILE *fp;
    const unsigned char *z; /* the zlib stream of the rows */
    size_t nz;
    int w, h;
    const tl_render_opts *o;
    const char *title;
    char why[128];
} png_job;

static void png_err(png_structp png, png_const_charp msg)
{
    png_job *j = png_get_error_ptr(png);
    snprintf(j->why, sizeof j->why, "%s", msg);
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static void fill_text(png_text *t, const char *key, const char *value)
{
    memset(t, 0, sizeof *t);
    t->key = (png_charp)(uintptr_t)key;
    t->text = (png_charp)(uintptr_t)value;
    if (is_ascii(value)) {
        t->compression = PNG_TEXT_COMPRESSION_NONE;
        t->text_length = strlen(value);
    } else {
        t->compression = PNG_ITXT_COMPRESSION_NONE;
        t->itxt_length = strlen(value);
    }
}

/* The body of the PNG write, separate so that nothing it changes lives
 * across setjmp in the caller. libpng writes the header and the metadata
 * chunks as before; the rows are deflated by rd_png_deflate. */
static void png_body(png_structp png, png_infop info, png_job *j, png_text *texts)
{
    png_init_io(png, j->fp);
    png_set_IHDR(png, info, (png_uint_32)j->w, (png_uint_32)j->h, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    int dpm = (int)(j->o->dpi / 0.0254 + 0.5);
    png_set_pHYs(png, info, (png_uint_32)dpm, (png_uint_32)dpm, PNG_RESOLUTION_METER);
    size_t nt = 0;
    int has_title = 0;
    for (size_t i = 0; i < j->o->nmeta; i++)
        has_title |= strcmp(j->o->meta[i].key, "Title") == 0;
    if (j->title && j->title[0] && !has_title)
        fill_text(&texts[nt++], "Title", j->title);
    for (size_t i = 0; i < j->o->nmeta; i++)
        fill_text(&texts[nt++], j->o->meta[i].key, j->o->meta[i].value);
    if (nt)
        png_set_text(png, info, texts, (int)nt);
    png_write_info(png, info);
    /* the rows come deflated (rd_png_deflate): one IDAT, then the end */
    png_write_chunk(png, (png_const_bytep) "IDAT", j->z, j->nz);
    png_write_chunk(png, (png_const_bytep) "IEND", NULL, 0);
}

static int png_write(png_job *j)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, j, png_err, png_warn);
    if (!png) {
        snprintf(j->why, sizeof j->why, "out of memory");
        return -1;
    }
    png_infop info = png_create_info_struct(png);
    png_text *texts = calloc(j->o->nmeta + 1, sizeof *texts);
    if (!info || !texts) {
        snprintf(j->why, sizeof j->why, "out of memory");
        png_destroy_write_struct(&png, info ? &info : NULL);
        free(texts);
        return -1;
    }
    int rc = 0;
    if (setjmp(png_jmpbuf(png)))
        rc = -1;
    else
        png_body(png, info, j, texts);
    png_destroy_write_struct(&png, &info);
    free(texts);
    return rc;
}

static tl_status draw_png(const rd_fig *f, const rd_layout *L,
                          const tl_render_opts *o, FILE *fp, tl_error *err)
{
    int w = L->pub.width_px, h = L->pub.height_px;
    /* the thread's buffer of the last figure: rd_draw paints every pixel */
    int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, w);
    unsigned char *pix = stride > 0 ? rd_pixels((size_t)stride * (size_t)h) : NULL;
    if (!pix)
        return tl_error_set(err, TL_ENOMEM, "figure: no memory for %d x %d pixels", w, h);
    cairo_surface_t *s =
        cairo_image_surface_create_for_data(pix, CAIRO_FORMAT_RGB24, w, h, stride);
    cairo_t *cr = cairo_create(s);
    rd_draw(cr, f, L);
    cairo_surface_flush(s);
    cairo_status_t cs = cairo_status(cr);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(s);
    tl_status st = TL_OK;
    if (cs != CAIRO_STATUS_SUCCESS) {
        st = tl_error_set(err, TL_ESOLVER, "figure: cairo: %s",
                          cairo_status_to_string(cs));
    } else {
        png_job j = {fp, NULL, 0, w, h, o, f->title, ""};
        unsigned char *z = NULL;
        if (rd_png_deflate(pix, stride, w, h, &z, &j.nz) != 0)
            st = tl_error_set(err, TL_ENOMEM, "figure: no memory to compress the PNG");
        else if ((j.z = z, png_write(&j) != 0))
            st = tl_error_set(err, TL_ESOLVER, "figure: libpng: %s", j.why);
        free(z);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return st;
}

/* ---- SVG and PDF ------------------------------------------------------ */

static cairo_status_t to_file(void *closure, const unsigned char *data,
                              unsigned int len)
{
    FILE *fp = closure;
    return fwrite(data, 1, len, fp) == len ? CAIRO_STATUS_SUCCESS
                                           : CAIRO_STATUS_WRITE_ERROR;
}

/* cairo names the SVG's groups by a process-wide surface counter
 * ("surface115"), so a second figure in the same run would differ. The SVG
 * is kept in memory and those numbers are renamed 1, 2, ... in order of
 * appearance before it is written. */
typedef struct mem_buf {
    unsigned char *p;
    size_t n, cap;
    int bad;
} mem_buf;

static cairo_status_t to_mem(void *closure, const unsigned char *data,
                             unsigned int len)
{
    mem_buf *b = closure;
    if (b->n + len > b->cap) {
        size_t cap = (b->n + len) * 2;
        unsigned char *np = realloc(b->p, cap);
        if (!np) {
            b->bad = 1;
            return CAIRO_STATUS_NO_MEMORY;
        }
        b->p = np;
        b->cap = cap;
    }
    memcpy(b->p + b->n, data, len);
    b->n += len;
    return CAIRO_STATUS_SUCCESS;
}

#define RD_MAX_SURF 64

static int svg_write_renumbered(const mem_buf *b, FILE *fp)
{
    static const char key[] = "surface";
    const size_t kl = sizeof key - 1;
    unsigned long seen[RD_MAX_SURF];
    size_t nseen = 0, i = 0, from = 0;
    int ok = 1;
    while (i + kl < b->n) {
        if (memcmp(b->p + i, key, kl) != 0 || b->p[i + kl] < '0' || b->p[i + kl] > '9') {
            i++;
            continue;
        }
        size_t j = i + kl;
        unsigned long v = 0;
        while (j < b->n && b->p[j] >= '0' && b->p[j] <= '9' && v < 100000000UL)
            v = v * 10 + (unsigned long)(b->p[j++] - '0');
        size_t k = 0;
        while (k < nseen && seen[k] != v)
            k++;
        if (k == nseen && nseen < RD_MAX_SURF)
            seen[nseen++] = v;
        if (k < RD_MAX_SURF) {
            ok &= fwrite(b->p + from, 1, i + kl - from, fp) == i + kl - from;
            ok &= fprintf(fp, "%zu", k + 1) > 0;
            from = j;
        }
        i = j;
    }
    ok &= fwrite(b->p + from, 1, b->n - from, fp) == b->n - from;
    return ok ? 0 : -1;
}

static tl_status draw_vector(const rd_fig *f, const rd_layout *L,
                             const tl_render_opts *o, FILE *fp, tl_error *err)
{
    double k = 72.0 / o->dpi; /* points per pixel */
    double wpt = L->pub.width_px * k, hpt = L->pub.height_px * k;
    cairo_surface_t *s;
    mem_buf mb = {NULL, 0, 0, 0};
    if (o->format == TL_FMT_SVG) {
        s = cairo_svg_surface_create_for_stream(to_mem, &mb, wpt, hpt);
        cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    } else {
        s = cairo_pdf_surface_create_for_stream(to_file, fp, wpt, hpt);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, RD_PDF_DATE);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "trajlab");
        if (f->title[0])
            cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, f->title);
    }
    cairo_t *cr = cairo_create(s);
    cairo_scale(cr, k, k);
    rd_draw(cr, f, L);
    cairo_show_page(cr);
    cairo_status_t cs = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(s);
    cairo_surface_destroy(s);
    tl_status st = TL_OK;
    if (cs != CAIRO_STATUS_SUCCESS)
        st = tl_error_set(err, mb.bad ? TL_ENOMEM : TL_ESOLVER, "figure: cairo: %s",
                          cairo_status_to_string(cs));
    else if (o->format == TL_FMT_SVG && svg_write_renumbered(&mb, fp) != 0)
        st = tl_error_set(err, TL_ESOLVER, "figure: cannot write the SVG: %s",
                          strerror(errno));
    free(mb.p);
    return st;
}

tl_status tl_render_file(const tl_figure_def *fig, const tl_result *res,
                         const tl_render_opts *o, const char *path,
                         tl_error *err)
{
    tl_render_opts def;
    if (!o) {
        tl_render_opts_default(&def);
        o = &def;
    }
    if (!path || !path[0])
        return tl_error_set(err, TL_EINVAL, "figure: no output file name");
    tl_status st = rd_check_opts(o, err);
    if (st == TL_OK)
        st = check_meta(o, err);
    if (st != TL_OK)
        return st;
    rd_fig f;
    st = rd_resolve(fig, res, o, &f, err);
    if (st != TL_OK)
        return st;
    rd_layout L;
    st = rd_layout_make(&f, o, &L, err);
    tl_atomic a;
    if (st == TL_OK && tl_atomic_open(&a, path) != 0)
        st = tl_error_set(err, TL_ESOLVER, "figure: cannot create %s: %s", path,
                          strerror(errno));
    else if (st == TL_OK) {
        st = o->format == TL_FMT_PNG ? draw_png(&f, &L, o, a.fp, err)
                                     : draw_vector(&f, &L, o, a.fp, err);
        if (st != TL_OK)
            tl_atomic_abort(&a);
        else if (tl_atomic_commit(&a) != 0)
            st = tl_error_set(err, TL_ESOLVER, "figure: cannot write %s: %s",
                              path, strerror(errno));
    }
    rd_fig_free(&f);
    return st;
}

void tl_render_shutdown(void)
{
    rd_font_release();
    cairo_debug_reset_static_data();
    FcFini();
}
