/* trajlab: reproducible records of a run (trajlab run --record FILE, the
 * interface's "save record"; read back by trajlab replay FILE).
 *
 * A record is UTF-8 text, one item a line, its fields separated by a tab:
 *   trajlab-record<TAB>1           the format (first line)
 *   version<TAB>0.13               trajlab's version that wrote it
 *   problem<TAB>ID
 *   variant<TAB>N | task<TAB>T | custom
 *   edited<TAB>yes|no               values differ from the variant's or task's
 *   method<TAB>ID
 *   method-text<TAB>TEXT            the run's account of its method (tolerances)
 *   param<TAB>NAME<TAB>VALUE<TAB>UNIT   every parameter, shown unit, "%.17g"
 *   table<TAB>PATH<TAB>SHA256       the table input (absolute path) and its digest
 *   export<TAB>FMT<TAB>CSV<TAB>OPTS the export: png|svg|pdf, portable|ru, options
 *                                   (lang=en|ru, the figures' words, first)
 *   tolerance<TAB>1e-12             the relative tolerance of the results
 *   result<TAB>NAME<TAB>VALUE<TAB>UNIT  every summary result, shown unit, "%.17g"
 *   file<TAB>NAME<TAB>SHA256[<TAB>untimed=SHA256]  each CSV and figure written
 *                                   (base name); a CSV with the run's timings
 *                                   (an "elapsed" column, the wall clock of an
 *                                   optimisation's iterations) also has the
 *                                   digest of its text with that column empty
 *   record-sha256<TAB>SHA256        of all the lines above (last line)
 * Lines starting with '#' are comments. */
#ifndef TL_APP_RECORD_H
#define TL_APP_RECORD_H

#include <stdio.h>

#include "app/app.h"

#define TL_RECORD_VERSION 1
#define TL_RECORD_TOL 1e-12
#define TL_RECORD_MAX_RESULTS 128

/* What a record is written from. */
typedef struct tl_record_in {
    const tl_problem *p;
    const tl_app_origin *o;
    const double *shown;
    const char *table_path;      /* the table input's file, or NULL */
    const tl_result *res;
    const char *format;          /* of the figures, or NULL when nothing was exported */
    const tl_export_opts *eo;    /* the export's options, or NULL */
    const tl_export_list *files; /* the files written, or NULL */
    const char *lang;            /* the figures' language ("en", "ru"), or NULL:
                                    the language now */
} tl_record_in;

/* The files exported in a session for one result (the interface's
 * exports and reports), so that its "save record" lists them as run
 * --record does. The exports made with the same figure options add up
 * (their figure lists joined: replay writes them all again in one
 * export); an export with other options, or of another result, starts
 * the list again. A report's Markdown and PDF are left out: they carry
 * the date, and replay writes no report. */
typedef struct tl_record_exports {
    char key[65];          /* the SHA-256 of the result's record lines */
    char format[8];
    tl_export_opts eo;     /* eo.figures points into figures, or is NULL */
    char figures[1024];
    char lang[4];
    tl_export_list files;
} tl_record_exports;

/* Adds the export in (its format, eo, files; lang NULL: now) of the result
 * in->res, made from in->o and in->shown. */
void tl_record_exports_add(tl_record_exports *x, const tl_record_in *in);
/* Points in's format, eo, files and lang at x when x holds the exports of
 * the result in describes; leaves them as they are otherwise. Returns 1
 * when it did. */
int tl_record_exports_use(const tl_record_exports *x, tl_record_in *in);

/* Writes the record of in to path, atomically (io/atomic.h). */
tl_status tl_record_write(const char *path, const tl_record_in *in, tl_error *err);

typedef struct tl_record_item {
    char name[128];
    char value[512];
    char unit[80]; /* a file's: the digest without its timings, or "" */
    int line;
} tl_record_item;

/* A record as read back (texts as written). */
typedef struct tl_record {
    char version[64], problem[64], task[64], method[64], method_text[512];
    long variant; /* 0: none (a task or custom values) */
    int edited;
    char table[4096], table_sha[65];
    int exported;
    char format[8];
    int csv_ru, mono, caption, width_px, height_px;
    double dpi;
    char figures[256];
    char lang[4]; /* the figures' language: "en", "ru" ("" when not said) */
    double tol;
    int sha_ok; /* record-sha256 matches the lines above it */
    size_t nparams, nresults, nfiles;
    tl_record_item params[TL_MAX_PARAMS];
    tl_record_item results[TL_RECORD_MAX_RESULTS];
    tl_record_item files[TL_EXPORT_MAX];
} tl_record;

/* Reads the record at path into r. An unreadable file, an unknown format,
 * a malformed or missing item: TL_EINVAL with a message naming the file
 * and the line. */
tl_status tl_record_read(const char *path, tl_record *r, tl_error *err);
/* The same from an open stream, the messages naming it name. */
tl_status tl_record_parse(FILE *f, const char *name, tl_record *r, tl_error *err);

/* The SHA-256 of the CSV at path with its "elapsed" columns (the run's
 * timings) emptied, into hex: 1 when it has such a column, 0 when it has
 * none (hex untouched), -1 when it cannot be read. */
int tl_record_untimed_sha(const char *path, char hex[65]);

/* The text of a summary item as a record writes it: "%.17g" in the shown
 * unit, yes/no, the text, or "not-computed". Returns buf. */
const char *tl_record_value_text(const tl_summary_item *it, char *buf, size_t len);

#endif
