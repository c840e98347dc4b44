/* trajlab: batches in one process (issue 15): many runs of a problem,
 * each computed and exported by a pool of threads, one a core, taking
 * the next job from a shared queue. A job owns everything it writes (its
 * result, its files' list, its cairo surfaces), so the runs share
 * nothing but read-only data, and a batch writes the same bytes as the
 * same runs one after another. run --variant all and key use it. */
#ifndef TL_APP_BATCH_H
#define TL_APP_BATCH_H

#include <stddef.h>

#include "app/app.h"

typedef struct tl_batch_job {
    /* given */
    const tl_problem *p;
    tl_app_origin origin;
    double shown[TL_MAX_PARAMS];
    const tl_table *table;     /* a table input shared by the jobs, or NULL */
    const char *dir;           /* write the export here, or NULL: compute only */
    const char *format;        /* png, svg, pdf */
    const tl_export_opts *eo;  /* NULL: the defaults */
    /* returned */
    tl_result res;             /* tl_result_init'ed by tl_batch_run */
    tl_status run_st;          /* of the computation */
    tl_status export_st;       /* of the export (TL_OK when none) */
    tl_error err;              /* the export's error */
    tl_export_list *files;     /* the files written (allocated; tl_batch_free) */
} tl_batch_job;

/* The cores to use: online processors (at least 1), or $TRAJLAB_THREADS
 * when it is a whole number from 1 to 256. */
int tl_batch_threads(void);

/* Runs every job (computation, then its export when dir is set) on
 * nthreads threads (<= 1: in this thread). The shared set-up that is not
 * safe to race (the message catalogue, fontconfig's configuration) is
 * done once before the threads start. TL_ENOMEM when the jobs' file
 * lists cannot be allocated; each job's own outcome is in the job. */
tl_status tl_batch_run(tl_batch_job *jobs, size_t n, int nthreads, tl_error *err);

/* Frees what tl_batch_run allocated in the jobs (results, file lists). */
void tl_batch_free(tl_batch_job *jobs, size_t n);

#endif
