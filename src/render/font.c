/* trajlab render: the one font face of every figure, and the PNG pixel
 * buffer, both kept for the next figure.
 *
 * The face: a "DejaVu Sans" toy face makes fontconfig parse its whole
 * configuration once per process (a tenth of a one-figure run, issue 15),
 * only to find the file that fonts-dejavu-core puts in a known place. The
 * face is made once, from that file, by cairo's FreeType back end (a
 * pattern that names the file is not matched: fontconfig is used as a data
 * structure only); where no known file exists, the toy face is the
 * fallback. It is shared by every thread: cairo locks a face's FreeType
 * object itself, the pointer here is guarded by a mutex.
 *
 * The pixels: a fresh 1004 x 650 surface for every figure costs its page
 * faults on the first fill (a quarter of a figure). Each thread keeps the
 * largest buffer it has drawn in (a thread key: freed when the thread
 * ends), so figures drawn in parallel threads never share one.
 */
#include "render/render_impl.h"

#include <cairo-ft.h>
#include <fontconfig/fontconfig.h>
#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

/* Where the distributions put DejaVu Sans (Debian and Ubuntu first). */
static const char *const font_files[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/local/share/fonts/dejavu/DejaVuSans.ttf",
};

static pthread_mutex_t font_lock = PTHREAD_MUTEX_INITIALIZER;
static cairo_font_face_t *font_face; /* NULL: not made yet (or released) */

static cairo_font_face_t *face_from_file(const char *path)
{
    if (access(path, R_OK) != 0)
        return NULL;
    FcPattern *p = FcPatternCreate();
    if (!p)
        return NULL;
    cairo_font_face_t *f = NULL;
    if (FcPatternAddString(p, FC_FILE, (const FcChar8 *)path) &&
        FcPatternAddInteger(p, FC_INDEX, 0))
        f = cairo_ft_font_face_create_for_pattern(p);
    FcPatternDestroy(p);
    if (f && cairo_font_face_status(f) != CAIRO_STATUS_SUCCESS) {
        cairo_font_face_destroy(f);
        f = NULL;
    }
    return f;
}

static cairo_font_face_t *face_make(void)
{
    for (size_t i = 0; i < sizeof font_files / sizeof font_files[0]; i++) {
        cairo_font_face_t *f = face_from_file(font_files[i]);
        if (f)
            return f;
    }
    return cairo_toy_font_face_create("DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                                      CAIRO_FONT_WEIGHT_NORMAL);
}

cairo_font_face_t *rd_font_face(void)
{
    pthread_mutex_lock(&font_lock);
    if (!font_face)
        font_face = face_make();
    cairo_font_face_t *f = font_face;
    pthread_mutex_unlock(&font_lock);
    return f;
}

/* ---- the pixel buffer --------------------------------------------------- */

typedef struct pix_buf {
    unsigned char *p;
    size_t cap;
} pix_buf;

static pthread_key_t pix_key;
static int pix_key_ok;
static pthread_once_t pix_once = PTHREAD_ONCE_INIT;

static void pix_free(void *v)
{
    pix_buf *b = v;
    free(b->p);
    free(b);
}

static void pix_key_make(void)
{
    pix_key_ok = pthread_key_create(&pix_key, pix_free) == 0;
}

unsigned char *rd_pixels(size_t n)
{
    pthread_once(&pix_once, pix_key_make);
    if (!pix_key_ok)
        return NULL;
    pix_buf *b = pthread_getspecific(pix_key);
    if (!b) {
        if (!(b = calloc(1, sizeof *b)))
            return NULL;
        if (pthread_setspecific(pix_key, b) != 0) {
            free(b);
            return NULL;
        }
    }
    if (b->cap < n) {
        free(b->p);
        b->cap = 0;
        if (!(b->p = malloc(n)))
            return NULL;
        b->cap = n;
    }
    return b->p;
}

void rd_font_release(void)
{
    pthread_mutex_lock(&font_lock);
    if (font_face)
        cairo_font_face_destroy(font_face);
    font_face = NULL;
    pthread_mutex_unlock(&font_lock);
    pthread_once(&pix_once, pix_key_make);
    if (pix_key_ok) {
        pix_buf *b = pthread_getspecific(pix_key);
        if (b) {
            pix_free(b);
            pthread_setspecific(pix_key, NULL);
        }
    }
}
