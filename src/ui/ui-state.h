/* trajlab ui: the session state of a user, kept between runs.
 *
 * File: $XDG_STATE_HOME/trajlab/session (an absolute XDG_STATE_HOME), else
 * $HOME/.local/state/trajlab/session. Written whole or not at all (an
 * atomic rename). Text, one "key value" a line:
 *
 *     # trajlab session state
 *     trajlab-session 1
 *     problem groundtrack
 *     variant 7
 *     method book
 *     set e 0.29999999999999999
 *     set gmodel flat
 *     set target on
 *     set span 0..1.047197551
 *     table /home/student/roll.csv
 *     export-dir ./trajlab-out/
 *     format png
 *     export-skip entry hv,ablation
 *
 * The parser is forgiving: unknown keys, malformed lines and bad values
 * are skipped (counted, and listed in `dropped` for the interface to say),
 * so a damaged file costs at most the entries on its damaged lines. A last
 * line without its newline was cut off and is skipped too (its value
 * would be another one: "set e 0." of "set e 0.5"). Only a regular file
 * of at most 64 kB is read, without blocking (io/file.h). "variant", "task", "method", "set" and "table" go
 * with the "problem" line before them (a new "problem" line clears them);
 * a "table" line with no problem before it is skipped. "task 1.2" names
 * the task preset the values start from (instead of a variant), "method"
 * the method by its id. A "set" value is kept as text and read by the
 * parameter's kind when the session is restored (tl_app_parse_param): a
 * number ("%.17g", exact), a choice's option name, "on"/"off", an interval
 * "lo..hi"; a number written by an older trajlab for a choice or a switch
 * still reads (an option's value, 0/1). An invalid edit is kept as it was
 * typed ("set e 1.5": printable UTF-8, inner spaces allowed) and comes
 * back invalid, marked, with its reason. "method" is written whenever a
 * problem is open, the default too (a task may name another). The table is the problem's
 * table input (tl_problem.table_cols) as an absolute path (the rest of the
 * line: spaces are kept); whether it still loads is checked by the
 * interface when it restores the session, not here. "export-skip ID
 * LIST" names the figures of problem ID that the export screen was told
 * not to write (unchecked in its list), ids separated by commas; the
 * interface ignores it for any other problem.
 */
#ifndef TL_UI_STATE_H
#define TL_UI_STATE_H

#include <stddef.h>

#include "engine/param.h"
#include "engine/series.h"
#include "engine/status.h"

#define UI_STATE_PATH_MAX 1024

#define UI_STATE_VALUE_MAX 64
#define UI_STATE_DROPPED_MAX 256

typedef struct ui_state_set {
    char name[TL_NAME_MAX];
    char value[UI_STATE_VALUE_MAX]; /* the value's text, shown unit */
} ui_state_set;

typedef struct ui_state {
    char problem[TL_NAME_MAX]; /* "" when none */
    size_t variant;            /* 0: the defaults (or the task) */
    char task[TL_NAME_MAX];    /* the task preset's id ("1.2"); "" when none */
    char method[TL_NAME_MAX];  /* the method's id; "" for the default */
    size_t nset;
    ui_state_set set[TL_MAX_PARAMS];
    char table[UI_STATE_PATH_MAX]; /* the problem's table input; "" when none */
    char export_dir[UI_STATE_PATH_MAX];
    char format[8]; /* "png", "svg" or "pdf" */
    char export_skip[UI_STATE_PATH_MAX]; /* "ID fig,fig" or "" */
    char dropped[UI_STATE_DROPPED_MAX]; /* the lines the last parse skipped,
                                           quoted, ", "-separated; "" none */
    char cut_line[48]; /* the last line, skipped as cut off; "" none */
} ui_state;

/* No problem; export to ./trajlab-out/ as PNG. */
void ui_state_init(ui_state *s);

/* Parses text (len bytes; need not be NUL-terminated) over the current
 * content of s. Returns the number of lines skipped. */
int ui_state_parse(const char *text, size_t len, ui_state *s);

/* Writes the file text into buf; returns the length it needs (like
 * snprintf: buf holds it all when the result is < len). */
size_t ui_state_format(const ui_state *s, char *buf, size_t len);

/* The state file's path; -1 when neither XDG_STATE_HOME nor HOME gives
 * one (or it does not fit). */
int ui_state_path(char *buf, size_t len);

/* Reads path into s (after ui_state_init). A missing file is not an
 * error (returns TL_OK with s unchanged). */
tl_status ui_state_load(const char *path, ui_state *s, tl_error *err);

/* Whether the directory of the state file at path exists (it is created)
 * and is writable: TL_EINFEASIBLE with the directory and the reason if
 * not, so the interface can say at its start that the session will not be
 * kept. */
tl_status ui_state_dir_check(const char *path, tl_error *err);

/* Creates the directory and writes the file atomically. */
tl_status ui_state_save(const char *path, const ui_state *s, tl_error *err);

#endif
