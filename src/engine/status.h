/* trajlab: errors are values.
 *
 * Every engine function that can fail returns a tl_status and, where the
 * caller passed one, fills a tl_error with a message that names the
 * parameter, the value and the allowed range (or the solver's reason).
 */
#ifndef TL_STATUS_H
#define TL_STATUS_H

#include <stdarg.h>
#include <stddef.h>

typedef enum tl_status {
    TL_OK = 0,
    TL_EINVAL,      /* invalid parameter value (the CLI exits 2) */
    TL_EINFEASIBLE, /* valid input, but the computation cannot be done (exit 1) */
    TL_ENOCONV,     /* an iteration did not converge */
    TL_ESOLVER,     /* the ODE or nonlinear solver failed; message has its reason */
    TL_ECANCEL,     /* stopped by the progress callback */
    TL_ENOMEM       /* out of memory */
} tl_status;

#define TL_MSG_MAX 320

/* A message kept also as its untranslated printf formats and their
 * arguments, so the edge can say it again in the user's language with a
 * translated format (tl_msg_say). The engine stays English and pure; only
 * the formats are catalogue entries. A message has up to TL_MSG_SEGS
 * segments (a base sentence and clauses added to it), each with its own
 * format. */
#define TL_MSG_SEGS 6
#define TL_MSG_ARGS 12

typedef struct tl_msg_arg {
    char cls;             /* 'i' signed, 'u' unsigned, 'f' double, 's', 'c' */
    long long i;
    unsigned long long u;
    double f;
    size_t s;             /* offset of a string argument in strs */
} tl_msg_arg;

typedef struct tl_msg_parts {
    int nsegs;            /* -1: a format this cannot keep (then only the text) */
    const char *fmt[TL_MSG_SEGS];
    unsigned char first[TL_MSG_SEGS];
    unsigned char count[TL_MSG_SEGS];
    int nargs;
    tl_msg_arg args[TL_MSG_ARGS];
    size_t nstr;
    char strs[TL_MSG_MAX];
} tl_msg_parts;

typedef struct tl_error {
    tl_status code;
    char msg[TL_MSG_MAX];
    tl_msg_parts parts;
} tl_error;

/* Marks a string that a message takes as an argument ("Newton", a clause)
 * for the catalogue: the edge translates string arguments it has. */
#define TL_N_(s) s

/* Sets err (if not NULL) to code and a printf-style message; returns code.
 * This formats into memory only: the engine performs no I/O. The format
 * must be a string literal (it is kept by pointer). */
tl_status tl_error_set(tl_error *err, tl_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Appends a clause (its own format) to the message of err. */
void tl_error_add(tl_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Resets parts and formats the first segment into text[len]. */
void tl_msg_vset(char *text, size_t len, tl_msg_parts *parts, const char *fmt, va_list ap);
/* Appends a segment to text and parts. */
void tl_msg_vadd(char *text, size_t len, tl_msg_parts *parts, const char *fmt, va_list ap);

/* Says the message again into out[len]: each segment with tr(format)
 * when tr gives one with the same conversions in the same order, else
 * with its own format; string arguments go through tr too. With tr NULL,
 * or parts that could not be kept, it is the text itself. */
void tl_msg_say(const char *text, const tl_msg_parts *parts,
                const char *(*tr)(const char *), char *out, size_t len);

void tl_error_clear(tl_error *err);

/* A short English name of a status code ("invalid parameter", ...). */
const char *tl_status_name(tl_status s);

#endif
