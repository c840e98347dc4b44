/* trajlab benchmark: figure rendering (issue 3 targets).
 *   a 3-series line plot with 2000 points to PNG   < 30 ms
 *   the ground-track map with coastlines to PNG    < 60 ms
 * Each figure is rendered once to warm the font caches, then N times; the
 * median and the worst wall time are printed, and the median CPU time of
 * the process (steadier when other jobs share the machine: the verdict
 * uses it). Files go to $BENCH_DIR, else /dev/shm when it exists (tmpfs:
 * the fsync of tl_atomic_commit costs nothing there, so the disk does not
 * time the renderer), else /tmp; a second pass writes to /tmp, for the
 * cost with a disk (not judged). Exit status 1 if a median CPU time misses
 * its target. */
#include "bench_goal.h"
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../tests/render_fixtures.h"
#include "app/app.h"
#include "problem.h"

#define RUNS 25

static double clock_ms(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static double now_ms(void)
{
    return clock_ms(CLOCK_MONOTONIC);
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int bench(const char *what, const tl_figure_def *fig, const tl_result *res,
                 const tl_render_opts *o, const char *path, double target_ms)
{
    tl_error err = {0};
    double first = now_ms();
    if (tl_render_file(fig, res, o, path, &err) != TL_OK) {
        fprintf(stderr, "bench_render: %s: %s\n", what, err.msg);
        return 1;
    }
    first = now_ms() - first;
    double t[RUNS], c[RUNS];
    for (int i = 0; i < RUNS; i++) {
        double t0 = now_ms(), c0 = clock_ms(CLOCK_PROCESS_CPUTIME_ID);
        tl_render_file(fig, res, o, path, &err);
        t[i] = now_ms() - t0;
        c[i] = clock_ms(CLOCK_PROCESS_CPUTIME_ID) - c0;
    }
    qsort(t, RUNS, sizeof t[0], cmp);
    qsort(c, RUNS, sizeof c[0], cmp);
    double med = c[RUNS / 2];
    printf("%-40s wall: median %6.2f max %6.2f first %6.2f ms; cpu: median %6.2f ms",
           what, t[RUNS / 2], t[RUNS - 1], first, med);
    if (target_ms > 0)
        printf(" (target < %g ms) %s\n", target_ms, med < target_ms ? "ok" : "SLOW");
    else
        printf(" (not judged)\n");
    unlink(path);
    return target_ms <= 0 || med < target_ms ? 0 : 1;
}

/* Every figure of variant 1 of lab id, as `trajlab run id --out` draws
 * them: the median CPU time of one PNG over RUNS rounds of all of them
 * (issue 15: under 5 ms). The first round, which pays for the font set-up
 * and the first fill of the pixel buffer, is printed apart. */
static int bench_lab(const char *id, const char *path, double target_ms)
{
    const tl_problem *p = tl_problem_find(id);
    tl_variants v;
    tl_error err = {0};
    double shown[TL_MAX_PARAMS];
    tl_result r;
    tl_result_init(&r);
    tl_run_opts ro = {.method = 0};
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "bench_render: %s: %s\n", id, err.msg);
        return 1;
    }
    int bad = tl_app_values(p, &v, 1, shown, &err) != TL_OK ||
              tl_problem_run(p, shown, &ro, &r) != TL_OK;
    tl_variants_free(&v);
    if (bad) {
        fprintf(stderr, "bench_render: %s: %s %s\n", id, r.message, err.msg);
        tl_result_free(&r);
        return 1;
    }
    tl_render_opts o;
    tl_render_opts_default(&o);
    tl_polylines pl = {0};
    char coast[4096];
    snprintf(coast, sizeof coast, "%s/maps/ne_110m_land_outlines.txt", tl_datadir());
    if (tl_polylines_load(coast, &pl, &err) == TL_OK)
        o.coast = &pl;
    double c[RUNS], first = 0;
    for (int i = -1; i < RUNS && !bad; i++) {
        double c0 = clock_ms(CLOCK_PROCESS_CPUTIME_ID);
        for (size_t f = 0; f < p->nfigures && !bad; f++)
            bad = tl_render_file(&p->figures[f], &r, &o, path, &err) != TL_OK;
        double per = (clock_ms(CLOCK_PROCESS_CPUTIME_ID) - c0) / (double)p->nfigures;
        if (i < 0)
            first = per;
        else
            c[i] = per;
    }
    if (bad)
        fprintf(stderr, "bench_render: %s: %s\n", id, err.msg);
    qsort(c, RUNS, sizeof c[0], cmp);
    printf("note: %s lab, its %zu figures, PNG: cpu per figure median %6.2f ms, first round"
           " %6.2f ms\n",
           id, p->nfigures, c[RUNS / 2], first);
    char name[64];
    snprintf(name, sizeof name, "render.%s_png_cpu", id);
    int missed = bad ? bench_goal(name, NAN, "ms", "<", target_ms)
                     : bench_goal(name, c[RUNS / 2], "ms", "<", target_ms);
    unlink(path);
    tl_polylines_free(&pl);
    tl_result_free(&r);
    return missed;
}

int main(void)
{
    const char *dir = getenv("BENCH_DIR");
    if (!dir || !dir[0])
        dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    char path[512], disk[512];
    snprintf(path, sizeof path, "%s/bench_render.%ld.png", dir, (long)getpid());
    snprintf(disk, sizeof disk, "/tmp/bench_render.%ld.png", (long)getpid());
    printf("bench_render: figures written to %s\n", dir);
    const char *data = getenv("TRAJLAB_DATA");
    char coast_path[512];
    snprintf(coast_path, sizeof coast_path, "%s/maps/ne_110m_land_outlines.txt",
             data && data[0] ? data : "share");
    tl_polylines pl;
    tl_error err = {0};
    if (tl_polylines_load(coast_path, &pl, &err) != TL_OK) {
        fprintf(stderr, "bench_render: %s\n", err.msg);
        return 1;
    }
    tl_render_opts o;
    tl_render_opts_default(&o);
    int bad = 0;
    const char *labs[] = {"entry", "ascent", "groundtrack", "transfer"};
    for (size_t i = 0; i < sizeof labs / sizeof labs[0]; i++)
        bad |= bench_lab(labs[i], path, 5);
    tl_result r;
    fx_ascent(&r, 2000);
    bad |= bench("line plot, 3 series x 2000 points, PNG", &fx_line_fig, &r, &o, path, 30);
    tl_result_free(&r);
    fx_groundtrack(&r, 301);
    o.coast = &pl;
    bad |= bench("ground-track map with coastlines, PNG", &fx_map_fig, &r, &o, path, 60);
    if (strcmp(dir, "/tmp") != 0) {
        printf("the same map written to /tmp (with fsync; not judged):\n");
        bench("ground-track map, PNG, to /tmp", &fx_map_fig, &r, &o, disk, 0);
    }
    double t0 = now_ms();
    tl_polylines pl2;
    tl_polylines_load(coast_path, &pl2, &err);
    printf("%-44s %6.2f ms\n", "loading the coastlines (10582 points)", now_ms() - t0);
    tl_polylines_free(&pl2);
    tl_result_free(&r);
    tl_polylines_free(&pl);
    cairo_debug_reset_static_data();
    FcFini();
    return bad;
}
