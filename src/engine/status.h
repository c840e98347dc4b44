/* trajlab: errors are values.
 *
 * Every engine function that can fail returns a tl_status and, where the
 * caller passed one, fills a tl_error with a message that names the
 * parameter, the value and the allowed range (or the solver's reason).
 */
#ifndef TL_STATUS_H
#define TL_STATUS_H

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

typedef struct tl_error {
    tl_status code;
    char msg[TL_MSG_MAX];
} tl_error;

/* Sets err (if not NULL) to code and a printf-style message; returns code.
 * This formats into memory only: the engine performs no I/O. */
tl_status tl_error_set(tl_error *err, tl_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

void tl_error_clear(tl_error *err);

/* A short English name of a status code ("invalid parameter", ...). */
const char *tl_status_name(tl_status s);

#endif
