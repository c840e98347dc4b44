/* trajlab: what the CLI and the terminal interface share: finding the
 * data, building a parameter set from a variant and edits, exporting a
 * result (CSV and figures) into a directory. */
#ifndef TL_APP_H
#define TL_APP_H

#include <stddef.h>

#include "engine/problem.h"
#include "io/variants.h"

/* The data directory: $TRAJLAB_DATA if set and not empty, else the
 * installed pkgdatadir, or, for a build that is not installed, the source
 * tree's share/. */
const char *tl_datadir(void);

/* Shown values of variant n (1-based) of the table, or the schema defaults
 * when n == 0. TL_EINVAL names the valid range of n. */
tl_status tl_app_values(const tl_problem *p, const tl_variants *v, size_t n,
                        double *shown, tl_error *err);

/* Applies one "NAME=VALUE" edit (shown units) with full validation. */
tl_status tl_app_set(const tl_problem *p, double *shown, const char *assignment,
                     tl_error *err);

/* Reads text as a value of d (shown units): a plain decimal in range.
 * An empty text, a non-number and an out-of-range value each get their
 * own message naming the field, the text and the allowed range. */
tl_status tl_app_parse_value(const tl_param_def *d, const char *text, double *v,
                             tl_error *err);

/* Reads the table input of p from the CSV at path (its columns, then the
 * problem's own rules, table_check): a table that a run would refuse is
 * refused here, with the same message. */
tl_status tl_app_table_load(const tl_problem *p, const char *path, tl_table *out,
                            tl_error *err);

/* The base of exported file names: "<id>-v<N>", or "<id>-custom" for
 * n == 0; "-table" follows when a table input was used, so such files do
 * not replace those of the same variant without one. */
void tl_app_basename(const tl_problem *p, size_t n, int with_table, char *buf, size_t len);

typedef struct tl_export_list {
    size_t count;
    char paths[16][4096];
} tl_export_list;

/* Writes dir/<base>.csv (main series, names and units in the header) and
 * dir/<base>-<figure>.<fmt> for every figure. Each file is written whole
 * or not at all. format is "png", "svg" or "pdf". table: the table input
 * of the run (SI, p->table_cols), or NULL; a PNG's metadata carries it,
 * row by row in shown units, with the parameters. */
tl_status tl_app_export(const tl_problem *p, const tl_result *res, size_t n,
                        const double *shown, const tl_table *table, const char *dir,
                        const char *format, tl_export_list *out, tl_error *err);

/* Writes one series as CSV (shown units) through an atomic file. */
tl_status tl_write_series_csv(const tl_series *s, const char *path, tl_error *err);

/* Binds the message catalogue (domain "trajlab"): $TRAJLAB_LOCALEDIR,
 * else the installed localedir, else the build tree's po/. May be called
 * again (after TRAJLAB_LOCALEDIR changes). */
void tl_app_lang_init(void);
/* The catalogue's translation of s (s itself when it has none, is NULL or
 * empty); binds the catalogue first if tl_app_lang_init() was not called.
 * The figures' translate hook. */
const char *tl_app_tr(const char *s);

/* The message of err (or of a failed result) in the catalogue's language:
 * the engine's formats translated, the same arguments (tl_msg_say).
 * Returns buf. */
const char *tl_app_say_error(const tl_error *err, char *buf, size_t len);
const char *tl_app_say_result(const tl_result *res, char *buf, size_t len);

/* The catalogue is Russian (LANGUAGE=ru or a Russian locale, UTF-8). */
int tl_app_lang_ru(void);
/* The problem's title in the catalogue's language: the book's own Russian
 * title under Russian. */
const char *tl_app_problem_title(const tl_problem *p);

/* The allowed range of a parameter with its unit translated. */
void tl_app_range_text(const tl_param_def *def, char *buf, size_t len);

#endif
