/* trajlab: the shared SUNDIALS context (see sundials_ctx.h). */
#include "sundials_ctx.h"

#include <stdio.h> /* snprintf only: formatting into memory, no I/O */
#include <string.h>

static void keep(tl_sun *s, const char *msg)
{
    snprintf(s->msg, sizeof s->msg, "%s", msg ? msg : "");
}

#if SUNDIALS_VERSION_MAJOR >= 7
static void errh7(int line, const char *func, const char *file, const char *msg,
                  SUNErrCode code, void *ud, SUNContext ctx)
{
    (void)line, (void)func, (void)file, (void)code, (void)ctx;
    keep(ud, msg);
}

int tl_sun_open(tl_sun *s)
{
    s->msg[0] = '\0';
    s->ctx = NULL;
    if (SUNContext_Create(SUN_COMM_NULL, &s->ctx) != 0)
        return -1;
    SUNContext_ClearErrHandlers(s->ctx);
    return SUNContext_PushErrHandler(s->ctx, errh7, s) == 0 ? 0 : -1;
}
#else
void tl_sun_errh(int code, const char *module, const char *func, char *msg, void *ud)
{
    (void)module, (void)func;
    if (code < 0) /* CV_WARNING and KIN_WARNING are positive (99) */
        keep(ud, msg);
}

int tl_sun_open(tl_sun *s)
{
    s->msg[0] = '\0';
    s->ctx = NULL;
    return SUNContext_Create(NULL, &s->ctx) == 0 ? 0 : -1;
}
#endif

void tl_sun_close(tl_sun *s)
{
    if (s->ctx)
        SUNContext_Free(&s->ctx);
}
