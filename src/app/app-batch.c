#define _XOPEN_SOURCE 700 /* nice */
/* trajlab: batches of runs on a pool of threads (app-batch.h).
 *
 * Why whole runs are the jobs, not single figures: a run's figures are
 * drawn by tl_app_export_with in one go, from one result, and a batch has
 * many more runs (20 variants) than cores (2), so a queue of runs keeps
 * every core busy to the last few figures and leaves the export's own
 * code, and its bytes, as they are. Each job draws on cairo surfaces of
 * its own; cairo, pixman and libpng keep no state shared between
 * surfaces. What is shared and lazily set up is set up here first:
 * the figures plugin (its one font face is made under a lock and never
 * asks fontconfig to parse its configuration), the message catalogue
 * (bound on first use), the data directory. */
#include <config.h>

#include "app/app-batch.h"

#include "render/render.h"
#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int tl_batch_threads(void)
{
    const char *env = getenv("TRAJLAB_THREADS");
    if (env && env[0]) {
        char *end;
        long n = strtol(env, &end, 10);
        if (!*end && n >= 1 && n <= 256)
            return (int)n;
    }
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n >= 1 ? (n > 256 ? 256 : (int)n) : 1;
}

typedef struct batch_queue {
    pthread_mutex_t lock;
    tl_batch_job *jobs;
    size_t n, next;
} batch_queue;

static void do_job(tl_batch_job *j)
{
    tl_run_opts opts = {.method = j->origin.method, .table = j->table, .clock = tl_app_clock};
    j->run_st = tl_problem_run(j->p, j->shown, &opts, &j->res);
    j->export_st = TL_OK;
    if (j->run_st == TL_OK && j->dir)
        j->export_st = tl_app_export_with(j->p, &j->res, &j->origin, j->shown, j->table, j->dir,
                                          j->format, j->eo, j->files, &j->err);
}

static tl_batch_job *take(batch_queue *q)
{
    pthread_mutex_lock(&q->lock);
    tl_batch_job *j = q->next < q->n ? &q->jobs[q->next++] : NULL;
    pthread_mutex_unlock(&q->lock);
    return j;
}

static void *worker(void *arg)
{
    batch_queue *q = arg;
    for (tl_batch_job *j; (j = take(q)) != NULL;)
        do_job(j);
    return NULL;
}

/* The lazily made shared state, made now, before any thread races for it. */
static void shared_setup(void)
{
    (void)tl_datadir();
    (void)tl_app_tr("trajlab");
    tl_render_prepare();
}

tl_status tl_batch_run(tl_batch_job *jobs, size_t n, int nthreads, tl_error *err)
{
    for (size_t i = 0; i < n; i++) {
        tl_result_init(&jobs[i].res);
        if (!(jobs[i].files = calloc(1, sizeof *jobs[i].files)))
            return tl_error_set(err, TL_ENOMEM, "batch: out of memory");
    }
    shared_setup();
    /* A batch (a class's answer key) shares the class server with
     * interactive sessions: it yields them the CPU (make loadtest: the
     * sessions' 95th-percentile key latency 800 ms at equal priority,
     * 123 ms with the batch at nice 10). Set before the threads start:
     * Linux keeps the nice value per thread, and threads inherit it. */
    errno = 0;
    if (nice(10) == -1 && errno)
        errno = 0; /* not allowed to lower it: run at the priority given */
    batch_queue q = {.jobs = jobs, .n = n};
    if ((size_t)nthreads > n)
        nthreads = (int)n;
    if (nthreads < 1)
        nthreads = 1;
    pthread_mutex_init(&q.lock, NULL);
    /* this thread is one of the nthreads workers */
    pthread_t *t = calloc((size_t)nthreads - 1, sizeof *t);
    int started = 0;
    while (t && started < nthreads - 1 &&
           pthread_create(&t[started], NULL, worker, &q) == 0)
        started++;
    worker(&q); /* and all of the work if no thread started */
    for (int i = 0; i < started; i++)
        pthread_join(t[i], NULL);
    free(t);
    pthread_mutex_destroy(&q.lock);
    return TL_OK;
}

void tl_batch_free(tl_batch_job *jobs, size_t n)
{
    for (size_t i = 0; jobs && i < n; i++) {
        tl_result_free(&jobs[i].res);
        free(jobs[i].files);
        jobs[i].files = NULL;
    }
}
