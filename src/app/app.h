/* trajlab: what the CLI and the terminal interface share: finding the
 * data, building a parameter set from a variant and edits, exporting a
 * result (CSV and figures) into a directory. */
#ifndef TL_APP_H
#define TL_APP_H

#include <stddef.h>

#include "engine/problem.h"
#include "io/variants.h"

/* The data directory: $TRAJLAB_DATA if set and not empty, else the
 * installed pkgdatadir, or, for a build that is not installed (the program
 * in its build tree: tl_app_uninstalled), the source tree's share/ when
 * the pkgdatadir has no data. An installed program never reads the tree
 * it was built from. */
const char *tl_datadir(void);

/* Seconds on the monotonic clock: the clock of a run's iteration log
 * (tl_run_opts.clock). */
double tl_app_clock(void);

/* Shown values of variant n (1-based) of the table, or the schema defaults
 * when n == 0. TL_EINVAL names the valid range of n. */
tl_status tl_app_values(const tl_problem *p, const tl_variants *v, size_t n,
                        double *shown, tl_error *err);

/* Shown values of task preset t: the schema defaults, then t->values. */
tl_status tl_app_preset_values(const tl_problem *p, const tl_preset *t, double *shown,
                               tl_error *err);

/* Applies one "NAME=VALUE" edit (shown units) with full validation; VALUE
 * is read by the parameter's kind (tl_app_parse_param). */
tl_status tl_app_set(const tl_problem *p, double *shown, const char *assignment,
                     tl_error *err);

/* Reads text as the value of parameter i of p, by its kind: a number; a
 * choice's option name or value; a switch as on/off, yes/no, 1/0; an
 * interval as "lo..hi" or one number (lo = hi), writing shown[i] and
 * shown[i + 1]. An empty text, a non-number and an out-of-range value
 * each get their own message naming the field, the text and the allowed
 * range (for a choice, its options). Nothing is written on failure. */
tl_status tl_app_parse_param(const tl_problem *p, size_t i, const char *text, double *shown,
                             tl_error *err);

/* The text of parameter i's value as the edges show it and take it back:
 * "%.10g", a choice's option name, "on"/"off", an interval "lo..hi"; ""
 * for an interval's end entry (shown with its interval). Returns buf. */
const char *tl_app_value_text(const tl_problem *p, const double *shown, size_t i, char *buf,
                              size_t len);

/* The short text of parameter i's value in a table of variants: "%.6g";
 * an interval "lo..hi" (4 digits each) when it sweeps, else its one
 * value; a choice's option name; a switch on/off. Returns buf. */
const char *tl_app_cell_text(const tl_problem *p, const double *shown, size_t i, char *buf,
                             size_t len);

/* Where a run's values came from, for file names and metadata. */
typedef struct tl_app_origin {
    size_t variant;        /* 1.. a lab variant; 0: none */
    const tl_preset *task; /* a task preset, or NULL */
    tl_method method;      /* index into the problem's methods */
    int edited;            /* values differ from the variant's, task's or defaults */
    int with_table;        /* a table input was used */
} tl_app_origin;

/* Whether shown differs from the values that origin o starts from. */
int tl_app_is_edited(const tl_problem *p, const tl_variants *v, const tl_app_origin *o,
                     const double *shown);

/* Reads the table input of p from the CSV at path (its columns, then the
 * problem's own rules, table_check): a table that a run would refuse is
 * refused here, with the same message. */
tl_status tl_app_table_load(const tl_problem *p, const char *path, tl_table *out,
                            tl_error *err);

/* The base of exported file names, saying what made them, so that no run
 * replaces the files of another: "<id>-v<N>", "<id>-t<task>" or
 * "<id>-custom", then "-<method id>" for a method other than the
 * default, "-edited" for edited values, "-table" for a table input. */
void tl_app_basename(const tl_problem *p, const tl_app_origin *o, char *buf, size_t len);

#define TL_EXPORT_MAX 40
typedef struct tl_export_list {
    size_t count;
    char paths[TL_EXPORT_MAX][4096];
} tl_export_list;

/* What an export writes besides the defaults (issue 13); a zeroed struct
 * (or NULL) is the default export: every figure, no caption, colour, the
 * renderer's size and resolution, the portable CSV. */
typedef struct tl_export_opts {
    const char *figures;   /* comma-separated figure ids to write, or NULL: all */
    int caption;           /* figure titles say the variant or task and the
                              values changed from it */
    int mono;              /* black-and-white line styles */
    double dpi;            /* PNG resolution (0: the renderer's default) */
    int width_px, height_px; /* PNG size in pixels (0: from the default size) */
    const tl_result *overlay;       /* a second run drawn on the same axes */
    const tl_app_origin *overlay_origin; /* where its values came from */
    const char *overlay_method;     /* its method id, when that differs */
    int csv_ru;            /* ';'-separated CSV with decimal commas */
} tl_export_opts;

/* Writes dir/<base>.csv (main series, names and units in the header) and
 * dir/<base>-<figure>.<fmt> for every figure. Each file is written whole
 * or not at all. format is "png", "svg" or "pdf". table: the table input
 * of the run (SI, p->table_cols), or NULL; a PNG's metadata carries it,
 * row by row in shown units, with the parameters. */
tl_status tl_app_export(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                        const double *shown, const tl_table *table, const char *dir,
                        const char *format, tl_export_list *out, tl_error *err);
/* The same with the export options eo (NULL: the defaults). */
tl_status tl_app_export_with(const tl_problem *p, const tl_result *res, const tl_app_origin *o,
                             const double *shown, const tl_table *table, const char *dir,
                             const char *format, const tl_export_opts *eo,
                             tl_export_list *out, tl_error *err);

/* Writes the n texts (texts[i]: lens[i] bytes; NULL: out of memory) to
 * dir/names[i] as one set, as an export is: staged beside them and moved
 * into dir together, or none of them (the message names the file that
 * failed); base names the staging directory. Adds the paths to out. */
tl_status tl_app_write_set(const char *dir, const char *base, size_t n,
                           const char *const *names, const char *const *texts,
                           const size_t *lens, tl_export_list *out, tl_error *err);

/* Figures of an export (src/app/app-figures.c). PNG resolution and size
 * allowed by the export options: */
#define TL_DPI_MIN 50
#define TL_DPI_MAX 600
#define TL_PX_MIN 200
#define TL_PX_MAX 6000
/* Whether figure id is in the comma-separated list (NULL: every figure). */
int tl_app_figure_wanted(const char *list, const char *id);
/* TL_EINVAL naming the field, the value and what is allowed: a figure id
 * p does not have (the message lists its figures), an empty list, a dpi
 * or a size in pixels out of range. */
tl_status tl_app_export_opts_check(const tl_problem *p, const tl_export_opts *eo,
                                   tl_error *err);
/* "1200x800" -> *w, *h (pixels, each TL_PX_MIN..TL_PX_MAX). */
tl_status tl_app_parse_size(const char *text, int *w, int *h, tl_error *err);
/* The legend's names of the two runs of an overlay, in the user's
 * language: the methods ("accurate", "book") when eo->overlay_method is
 * set, else the variants or tasks ("variant 7", "variant 9"). */
void tl_app_overlay_labels(const tl_problem *p, const tl_app_origin *o,
                           const tl_export_opts *eo, char *label, char *overlay_label,
                           size_t len);
/* The file-name part of an overlay figure: "-vs-book", "-vs-v9" ("" without
 * an overlay), so that it replaces no figure of either run alone. */
void tl_app_overlay_tag(const tl_export_opts *eo, char *buf, size_t len);
/* A PNG size in pixels (eo->width_px x height_px, when set) as the
 * renderer's size in mm at dpi; untouched when no size is set. */
void tl_app_png_size(const tl_export_opts *eo, double dpi, double *width_mm, double *height_mm);

/* The files of an export into dir that exist already and were made from
 * other values (another variant, edits, method or table): the interface
 * asks before it replaces them. Fills out (count 0: none). */
tl_status tl_app_export_conflicts(const tl_problem *p, const tl_result *res,
                                  const tl_app_origin *o, const double *shown,
                                  const tl_table *table, const char *dir,
                                  tl_export_list *out, tl_error *err);

/* Writes one series as CSV (shown units) through an atomic file. */
tl_status tl_write_series_csv(const tl_series *s, const char *path, tl_error *err);
/* The same in the CSV style csv_ru (1: ';' and decimal commas, as
 * --csv ru asks; 0: the portable CSV). Cells of other tables: tl_csv_number
 * and tl_csv_needs_quotes in io/csv.h. */
tl_status tl_write_series_csv_as(const tl_series *s, const char *path, int csv_ru,
                                 tl_error *err);

/* Binds the message catalogue (domain "trajlab"): $TRAJLAB_LOCALEDIR,
 * else the installed localedir, else the build tree's po/. May be called
 * again (after TRAJLAB_LOCALEDIR changes). */
void tl_app_lang_init(void);
/* The catalogue's translation of s (s itself when it has none, is NULL or
 * empty); binds the catalogue first if tl_app_lang_init() was not called.
 * The figures' translate hook. */
const char *tl_app_tr(const char *s);
/* A parameter's symbol in the user's language (TL_SYMBOL_CONTEXT, param.h):
 * the book's Cyrillic subscript in Russian, as written otherwise. */
const char *tl_app_symbol(const char *sym);

/* The message of err (or of a failed result) in the catalogue's language:
 * the engine's formats translated, the same arguments (tl_msg_say).
 * Returns buf. */
const char *tl_app_say_error(const tl_error *err, char *buf, size_t len);
const char *tl_app_say_result(const tl_result *res, char *buf, size_t len);
/* "Stopped at your request after N iterations; the best, number M, is
 * shown." for an interrupted result, in the user's language ("" when
 * the result was not interrupted). */
const char *tl_app_say_interrupted(const tl_result *res, char *buf, size_t len);

/* The language for a command-line option ("ru", "en"): sets LANGUAGE,
 * read by the catalogue (call before tl_app_lang_init or the interface).
 * LANGUAGE=ru in the environment does the same. */
void tl_app_set_lang(const char *lang);

/* The catalogue is Russian (LANGUAGE=ru or a Russian locale, UTF-8). */
int tl_app_lang_ru(void);
/* The problem's title in the catalogue's language: the book's own Russian
 * title under Russian. */
const char *tl_app_problem_title(const tl_problem *p);

/* The allowed range of a parameter with its unit translated. */
void tl_app_range_text(const tl_param_def *def, char *buf, size_t len);

#endif
