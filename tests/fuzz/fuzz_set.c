/* libFuzzer target: "--set NAME=VALUE" edits on every problem. A refused
 * edit leaves the values as they were; an accepted one is in range. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char text[256];
    if (size >= sizeof text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        const tl_problem *p = all[i];
        double shown[TL_MAX_PARAMS], before[TL_MAX_PARAMS];
        tl_error err;
        tl_app_values(p, NULL, 0, shown, &err);
        memcpy(before, shown, sizeof shown);
        if (tl_app_set(p, shown, text, &err) != TL_OK) {
            if (memcmp(before, shown, sizeof shown) != 0)
                abort();
            continue;
        }
        for (size_t k = 0; k < p->nparams; k++)
            if (tl_param_check(&p->params[k], shown[k], &err) != TL_OK)
                abort();
    }
    return 0;
}
