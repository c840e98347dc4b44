/* trajlab CLI: a minimal JSON writer (strings escaped, non-finite numbers
 * as null, numbers with 10 significant digits for stable output). The
 * output is always valid UTF-8: a byte of a string that is not (a file
 * name is bytes) is written as U+FFFD (\ufffd). */
#ifndef TL_JSON_H
#define TL_JSON_H

#include <stdio.h>

void json_str(FILE *f, const char *s);
void json_num(FILE *f, double v);
/* "key": */
void json_key(FILE *f, const char *key);

#endif
