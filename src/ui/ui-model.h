/* trajlab ui: what the parameter form edits, without curses.
 *
 * One open problem: its variant table, the chosen variant or task preset
 * (the default of every field), the method, the current value and text of
 * every field, and why a field or the whole set is invalid. A field is a
 * parameter of any kind but an interval's end: an interval is one field
 * ("lo..hi") over two values. A choice and a switch are changed by
 * ui_model_cycle (the form's pick list and toggle) or by their text. Values are in the schema's shown units. A
 * field is "edited" when its value differs from the variant's or its text
 * is invalid. `dirty` tells whether there are edits not exported in this
 * session, made now or restored from the last one (quitting asks only
 * then). A problem that takes a table input
 * (p->table_cols) may have one loaded: it is the model's, so it goes with
 * the problem (freed when another is opened and at close).
 */
#ifndef TL_UI_MODEL_H
#define TL_UI_MODEL_H

#include <stddef.h>

#include "engine/problem.h"
#include "io/variants.h"
#include "ui/ui-state.h"

#define UI_TEXT_MAX 64

typedef struct ui_model {
    const tl_problem *p; /* NULL: nothing open */
    tl_variants vars;
    char load_err[TL_MSG_MAX]; /* why the variant table could not be read */
    size_t variant;            /* 1..vars.count; 0: the schema defaults */
    const tl_preset *task;     /* the task the values start from, or NULL */
    tl_method method;          /* index into tl_problem_methods() */
    double base[TL_MAX_PARAMS];
    double val[TL_MAX_PARAMS];
    char text[TL_MAX_PARAMS][UI_TEXT_MAX];
    char err[TL_MAX_PARAMS][TL_MSG_MAX]; /* "" when the field is valid */
    char cross[TL_MSG_MAX];              /* the problem's own check; "" if ok */
    int dirty;
    tl_table table;                      /* the table input; data NULL: none */
    char table_path[UI_STATE_PATH_MAX];  /* where it was read (absolute) */
    unsigned table_serial;               /* unique per load; 0: none */
    char dropped[TL_MSG_MAX];            /* what the last ui_model_restore
                                            skipped: "name=value, ..." */
} ui_model;

/* Opens p: reads its variants from datadir (a damaged or missing table is
 * reported in m->load_err and the schema defaults are used) and selects
 * variant 1 (or the defaults when there is no table). */
void ui_model_open(ui_model *m, const tl_problem *p, const char *datadir);
void ui_model_close(ui_model *m);

/* Selects variant n (0: defaults) and resets every field to it. */
tl_status ui_model_variant(ui_model *m, size_t n, tl_error *err);
/* Selects task preset t of the open problem (its values over the
 * defaults, tl_app_preset_values, and its method when it names one) and
 * resets every field to it. */
tl_status ui_model_task(ui_model *m, const tl_preset *t, tl_error *err);

/* Is parameter i a field of its own (not an interval's end)? */
int ui_model_is_field(const ui_model *m, size_t i);

/* A choice: the next (dir > 0) or previous option, around; a switch:
 * toggled (dir ignored). TL_EINVAL for other kinds. */
tl_status ui_model_cycle(ui_model *m, size_t i, int dir);
/* A choice: option k (0-based). TL_EINVAL if there is none. */
tl_status ui_model_pick(ui_model *m, size_t i, size_t k);
/* The index of the choice's current option, or -1. */
int ui_model_option(const ui_model *m, size_t i);

/* The method: the next one of the problem's list, around. */
void ui_model_next_method(ui_model *m);
/* The current method's label (English) and id. */
const char *ui_model_method_label(const ui_model *m);
const char *ui_model_method_id(const ui_model *m);

/* Resets all fields, or field i, to the variant's (or task's) value. */
void ui_model_reset(ui_model *m);
void ui_model_reset_field(ui_model *m, size_t i);

/* Takes the text typed into field i, read by its kind (tl_app_parse_param:
 * an interval sets both of its values): on success the value is set and the
 * text normalised; otherwise err[i] says why ("e = 1.5 is out of range:
 * allowed 0 <= e < 1", "e = \"x\" is not a number: allowed ...") and the
 * value keeps its last valid setting. */
tl_status ui_model_set_text(ui_model *m, size_t i, const char *text);

int ui_model_edited(const ui_model *m, size_t i);
size_t ui_model_nedited(const ui_model *m);

/* Why the problem cannot be run now (the first invalid field, or the
 * problem's own feasibility check), or NULL. */
const char *ui_model_block(const ui_model *m);

/* The text of a value as the form shows it ("%.15g"). */
void ui_model_format(double v, char *buf, size_t len);
/* The text of parameter i's value, as the form shows it and the session
 * keeps it: numbers "%.15g" (digits: significant digits, "%.17g" for the
 * session), other kinds by tl_app_value_text ("flat", "on", "0..1"). */
void ui_model_value_text(const ui_model *m, const double *v, size_t i, int digits, char *buf,
                         size_t len);

/* Loads the problem's table input from path (relative to the working
 * directory; kept as an absolute path) and puts it in use in place of the
 * one before. On error (the problem takes no table, the file does not
 * read or parse) err says why and the table in use stays. */
tl_status ui_model_load_table(ui_model *m, const char *path, tl_error *err);
/* Frees the table: the runs use the parameters alone again. */
void ui_model_clear_table(ui_model *m);
/* The table in use, or NULL. */
const tl_table *ui_model_table(const ui_model *m);
/* The file name of the table in use (no directory), or "" for none. */
const char *ui_model_table_name(const ui_model *m);

/* The session state of the model (problem, variant or task, method, edited
 * values by name and kind, the table's path). */
void ui_model_save(const ui_model *m, ui_state *s);
/* Applies the state's variant (or task), method and values to an open
 * model of the same problem. A text the field does not take (an invalid
 * edit saved as typed, a value out of range) comes back invalid: in the
 * field, with err[i] saying why. Entries that cannot be shown (an unknown
 * name, a choice or switch its kind does not read) are skipped and listed
 * in m->dropped ("g2=1"; a variant or task that the problem no longer has
 * as "variant=99"). Restored edits make the model dirty. Returns the number
 * of values applied (the invalid ones too). */
size_t ui_model_restore(ui_model *m, const ui_state *s);
/* Loads the state's table into an open model of the same problem: TL_OK
 * when it has none; on error nothing is in use and err says why. */
tl_status ui_model_restore_table(ui_model *m, const ui_state *s, tl_error *err);

#endif
