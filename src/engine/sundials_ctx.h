/* trajlab: the SUNDIALS context shared by ode.c (CVODE) and nlsolve.c
 * (KINSOL): one SUNContext whose errors are kept as a message instead of
 * being printed (the engine does no I/O).
 *
 * SUNDIALS 7 reports errors through the context's handler stack; 6.x
 * through a handler set on each solver's memory (CVodeSetErrHandlerFn,
 * KINSetErrHandlerFn), which then gets tl_sun_errh and the tl_sun. */
#ifndef TL_SUNDIALS_CTX_H
#define TL_SUNDIALS_CTX_H

#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>

#if !defined(SUNDIALS_DOUBLE_PRECISION)
#error "trajlab needs SUNDIALS built with sunrealtype = double"
#endif

typedef struct tl_sun {
    SUNContext ctx;
    char msg[200]; /* the last error message of SUNDIALS ("" if none) */
} tl_sun;

/* Creates the context with the message-keeping handler: 0, or -1 when
 * out of memory. s must stay where it is until tl_sun_close. */
int tl_sun_open(tl_sun *s);
void tl_sun_close(tl_sun *s);

#if SUNDIALS_VERSION_MAJOR < 7
/* The 6.x per-solver handler; user data: the tl_sun. Warnings are
 * dropped (SUNDIALS goes on), errors kept in msg. */
void tl_sun_errh(int code, const char *module, const char *func, char *msg, void *ud);
#endif

#endif
