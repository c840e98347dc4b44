/* trajlab run: the options that choose and combine figures (issue 13):
 * --figures, --dpi, --size, --compare-method, --overlay-variant. */
#ifndef TL_CLI_RUN_FIGURES_H
#define TL_CLI_RUN_FIGURES_H

#include "cli/cli.h"

/* getopt codes of the options (long only) */
enum {
    RUNF_FIGURES = 0x1301,
    RUNF_DPI,
    RUNF_SIZE,
    RUNF_COMPARE,
    RUNF_OVERLAY
};

#define RUNF_LONGOPTS                                                      \
    {"figures", required_argument, NULL, RUNF_FIGURES},                    \
    {"dpi", required_argument, NULL, RUNF_DPI},                            \
    {"size", required_argument, NULL, RUNF_SIZE},                          \
    {"compare-method", no_argument, NULL, RUNF_COMPARE},                   \
    {"overlay-variant", required_argument, NULL, RUNF_OVERLAY}

/* The second run of an overlay figure and what it was made from. */
typedef struct runf_overlay {
    int compare;          /* --compare-method */
    long variant;         /* --overlay-variant M; 0: not given */
    tl_app_origin origin; /* the overlay run's */
    double shown[TL_MAX_PARAMS];
    tl_result res;
    int have; /* res holds a run */
} runf_overlay;

/* One option of the table above into eo / ov; -1 (message printed) when
 * its value is bad. */
int runf_option(int code, const char *arg, tl_export_opts *eo, runf_overlay *ov);
/* The checks that need no problem: the options go with --out, --dpi and
 * --size with PNG, --compare-method and --overlay-variant not together. */
int runf_check_args(const tl_export_opts *eo, const runf_overlay *ov, const char *out,
                    const char *format);
/* The checks against the problem and the main run's origin o (shown: its
 * values; sets: the --set edits, applied to the overlay's variant too);
 * fills the overlay's origin and values. 0, or -1 with a message. */
int runf_prepare(const tl_problem *p, const tl_export_opts *eo, runf_overlay *ov,
                 const tl_app_origin *o, const double *shown, const char *const *sets,
                 size_t nsets);
/* Runs the overlay (opts: the main run's, its method replaced) and points
 * eo at it. TL_OK without an overlay. On failure res says why. */
tl_status runf_run(const tl_problem *p, runf_overlay *ov, const tl_run_opts *opts,
                   tl_export_opts *eo);
void runf_free(runf_overlay *ov);

#endif
