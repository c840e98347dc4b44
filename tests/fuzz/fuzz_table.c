/* libFuzzer target: the table-input parser (run --table FILE). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io/table.h"

static const tl_column cols[] = {{"t", "time t", "s", 1.0}, {"roll", "roll", "deg", 0.0174532925}};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size); /* libFuzzer calls it */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tl_table t;
    tl_error err;
    if (tl_table_parse((const char *)data, size, "f.csv", cols, 2, &t, &err) == TL_OK) {
        if (t.nrows == 0 || t.ncols != 2)
            abort();
        tl_table_free(&t);
    } else if (strncmp(err.msg, "f.csv", 5) != 0) {
        abort();
    }
    return 0;
}
