#include "status.h"

#include <stdarg.h>
#include <stdio.h> /* vsnprintf only: formatting into memory, no I/O */

tl_status tl_error_set(tl_error *err, tl_status code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        err->code = code;
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return code;
}

void tl_error_clear(tl_error *err)
{
    if (err) {
        err->code = TL_OK;
        err->msg[0] = '\0';
    }
}

const char *tl_status_name(tl_status s)
{
    switch (s) {
    case TL_OK: return "ok";
    case TL_EINVAL: return "invalid parameter";
    case TL_EINFEASIBLE: return "cannot be computed";
    case TL_ENOCONV: return "no convergence";
    case TL_ESOLVER: return "solver failure";
    case TL_ECANCEL: return "cancelled";
    case TL_ENOMEM: return "out of memory";
    }
    return "unknown";
}
