/* trajlab: the lab report (issue 13): one document built from a run, in
 * the user's language, written as Markdown (with the figures' PNGs
 * beside it) and as one A4 PDF laid out with Pango. The CLI's `report`
 * and the interface's results screen call the same code. */
#ifndef TL_APP_REPORT_H
#define TL_APP_REPORT_H

#include <stddef.h>

#include "app/app.h"

typedef struct tl_report_opts {
    const char *student; /* the student's name, or NULL */
    const char *date;    /* "2026-12-23", or NULL: today ($SOURCE_DATE_EPOCH
                            when set, so that a build can be reproduced) */
    int csv_ru;          /* the run's CSV ';'-separated, decimal commas (--csv ru) */
} tl_report_opts;

/* The lab's number in the course (LAB 1 ascent .. LAB 5 entry, the
 * inventory's numbering), or 0 for a problem that is not a lab. */
int tl_app_lab_number(const tl_problem *p);

/* What a figure of this run shows, in the user's language: "variant 7",
 * "task 1.4" or "default values", then every value changed from it
 * ("e = 0.3 km") and "(edited)": the caption of exported figures. */
void tl_app_caption(const tl_problem *p, const tl_app_origin *o, const double *shown,
                    char *buf, size_t len);

/* Writes the run's export (CSV and captioned PNG figures, as
 * tl_app_export_with) into dir, then dir/<base>-report.md and
 * dir/<base>-report.pdf; every file written is listed in out. res must
 * be a successful run of p made from o and shown. */
tl_status tl_app_report(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const tl_report_opts *ro,
                        const char *dir, tl_export_list *out, tl_error *err);

#endif
