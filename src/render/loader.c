/* trajlab render: the figure code as a plugin, loaded at the first figure.
 *
 * cairo, pango, libpng and fontconfig bring 30 shared libraries (X11, xcb,
 * glib, harfbuzz, ...) whose loading was three quarters of a run without
 * figures (`trajlab --version`, a summary: issue 15). The program itself
 * (trajlab) links this file instead of the drawing files of libtlrender.a
 * and of app-report.c: the entry points that draw are defined here and
 * forward to trajlab-figures.so, which holds those files and is opened,
 * once and from any thread (pthread_once), when the first of them is
 * called. The plugin takes everything else (errors, atomic files, the
 * catalogue, figure data) from the program, which exports its symbols.
 * The tests and the benchmarks link libtlrender.a and libtlapp.a whole and
 * never come here.
 *
 * The plugin is looked for in the build tree when the program runs from
 * there, else in $(pkglibdir).
 */
#include <config.h>

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "app/app-path.h"
#include "app/app-report.h"
#include "render/render.h"

#ifndef TL_PLUGIN_BUILDDIR
#define TL_PLUGIN_BUILDDIR "."
#endif
#ifndef TL_PKGLIBDIR
#define TL_PKGLIBDIR "."
#endif
#define TL_PLUGIN "trajlab-figures.so"

typedef tl_status (*render_file_fn)(const tl_figure_def *, const tl_result *,
                                    const tl_render_opts *, const char *, tl_error *);
typedef tl_status (*layout_get_fn)(const tl_figure_def *, const tl_result *,
                                   const tl_render_opts *, tl_render_layout *, tl_error *);
typedef void (*shutdown_fn)(void);
typedef void (*caption_fn)(const tl_problem *, const tl_app_origin *, const double *, char *,
                           size_t);
typedef tl_status (*report_fn)(const tl_problem *, const tl_result *, const tl_app_origin *,
                               const double *, const tl_table *, const tl_report_opts *,
                               const char *, tl_export_list *, tl_error *);

static struct {
    render_file_fn render_file;
    layout_get_fn layout_get;
    shutdown_fn shutdown;
    caption_fn caption;
    report_fn report;
    char path[PATH_MAX + 32];
    char why[512]; /* "": loaded */
} plug;
static pthread_once_t plug_once = PTHREAD_ONCE_INIT;
static int plug_tried; /* written under plug_once only */

/* One symbol of the plugin into *fn (a function pointer); 0 when found.
 * dlsym gives a data pointer: it is copied, the way POSIX allows. */
static int sym(void *h, const char *name, void *fn, size_t size)
{
    void *p = dlsym(h, name);
    if (!p) {
        snprintf(plug.why, sizeof plug.why, "%s", dlerror());
        return -1;
    }
    memcpy(fn, &p, size);
    return 0;
}

static void plug_load(void)
{
    plug_tried = 1;
    snprintf(plug.path, sizeof plug.path, "%s/%s",
             tl_app_uninstalled() ? TL_PLUGIN_BUILDDIR : TL_PKGLIBDIR, TL_PLUGIN);
    void *h = dlopen(plug.path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(plug.why, sizeof plug.why, "%s", dlerror());
        return;
    }
    if (sym(h, "tl_render_file", &plug.render_file, sizeof plug.render_file) ||
        sym(h, "tl_render_layout_get", &plug.layout_get, sizeof plug.layout_get) ||
        sym(h, "tl_render_shutdown", &plug.shutdown, sizeof plug.shutdown) ||
        sym(h, "tl_app_caption", &plug.caption, sizeof plug.caption) ||
        sym(h, "tl_app_report", &plug.report, sizeof plug.report)) {
        plug.render_file = NULL;
        dlclose(h);
        return;
    }
    plug.why[0] = '\0';
}

/* TL_OK when the plugin is there; else err says which file and why. */
static tl_status plug_get(tl_error *err)
{
    pthread_once(&plug_once, plug_load);
    if (plug.render_file)
        return TL_OK;
    return tl_error_set(err, TL_ESOLVER, "figures: cannot load %s: %s", plug.path, plug.why);
}

void tl_render_prepare(void)
{
    pthread_once(&plug_once, plug_load);
}

tl_status tl_render_file(const tl_figure_def *fig, const tl_result *res,
                         const tl_render_opts *o, const char *path, tl_error *err)
{
    tl_status st = plug_get(err);
    return st != TL_OK ? st : plug.render_file(fig, res, o, path, err);
}

tl_status tl_render_layout_get(const tl_figure_def *fig, const tl_result *res,
                               const tl_render_opts *o, tl_render_layout *out, tl_error *err)
{
    tl_status st = plug_get(err);
    return st != TL_OK ? st : plug.layout_get(fig, res, o, out, err);
}

void tl_app_caption(const tl_problem *p, const tl_app_origin *o, const double *shown, char *buf,
                    size_t len)
{
    tl_error err = {0};
    if (plug_get(&err) == TL_OK)
        plug.caption(p, o, shown, buf, len);
    else if (len > 0)
        buf[0] = '\0'; /* the figure it is for cannot be drawn either */
}

tl_status tl_app_report(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const tl_report_opts *ro,
                        const char *dir, tl_export_list *out, tl_error *err)
{
    tl_status st = plug_get(err);
    return st != TL_OK ? st : plug.report(p, res, o, shown, table, ro, dir, out, err);
}

/* Nothing to free when no figure was drawn: the plugin is not opened for
 * it. (Called at exit, after the other threads, so plug_tried is read
 * after the pthread_once that wrote it.) */
void tl_render_shutdown(void)
{
    if (plug_tried && plug.shutdown)
        plug.shutdown();
}
