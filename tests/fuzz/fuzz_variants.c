/* libFuzzer target: the variant-table parser against every problem's
 * schema. It must never crash, leak or read out of bounds; a failure
 * must always come with a message naming the file, and every row it
 * accepts must be valid input of a run. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io/variants.h"
#include "problem.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size); /* libFuzzer calls it */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++) {
        tl_variants v;
        tl_error err;
        if (tl_variants_parse((const char *)data, size, "f.csv", all[i], &v, &err) != TL_OK) {
            if (strncmp(err.msg, "f.csv", 5) != 0)
                abort();
            continue;
        }
        /* every row it takes is one a run takes: ranges, options, intervals */
        for (size_t r = 1; r <= v.count; r++) {
            double si[TL_MAX_PARAMS];
            if (tl_params_to_si(all[i]->params, all[i]->nparams, tl_variant_row(&v, r), si,
                                &err) != TL_OK)
                abort();
        }
        tl_variants_free(&v);
    }
    return 0;
}
