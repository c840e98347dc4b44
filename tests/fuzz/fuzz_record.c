/* libFuzzer target: the record parser (trajlab replay FILE). A record is
 * either read whole, or refused with a message naming the stream and a
 * line; never a crash. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app-record.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size); /* libFuzzer calls it */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static tl_record r;
    tl_error err;
    if (size == 0)
        return 0;
    FILE *f = fmemopen((void *)data, size, "rb");
    if (!f)
        return 0;
    tl_status st = tl_record_parse(f, "f.record", &r, &err);
    fclose(f);
    if (st == TL_OK) {
        if (!r.problem[0] || !r.method[0] || r.nresults == 0)
            abort();
    } else if (strncmp(err.msg, "f.record", 8) != 0) {
        abort();
    }
    return 0;
}
