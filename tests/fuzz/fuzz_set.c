/* libFuzzer target: "--set NAME=VALUE" edits on every problem (numbers,
 * choices, switches, intervals). A refused edit leaves the values as they
 * were; an accepted one is in range, and every value's text reads back as
 * the same value. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size); /* libFuzzer calls it */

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
        double si[TL_MAX_PARAMS];
        if (tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK)
            abort(); /* every range, every interval's ends in order */
        /* the text of every value reads back as the same value */
        double back[TL_MAX_PARAMS];
        memcpy(back, before, sizeof back);
        for (size_t k = 0; k < p->nparams; k++) {
            char v[128];
            if (p->params[k].kind == TL_PK_INTERVAL_END)
                continue;
            tl_app_value_text(p, shown, k, v, sizeof v);
            if (tl_app_parse_param(p, k, v, back, &err) != TL_OK)
                abort();
        }
        if (memcmp(back, shown, p->nparams * sizeof *shown) != 0)
            abort();
    }
    return 0;
}
