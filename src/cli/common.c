#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "cli/cli.h"

const tl_problem *cli_problem(const char *id)
{
    const tl_problem *p = tl_problem_find(id);
    if (p)
        return p;
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    fprintf(stderr, "trajlab: unknown problem '%s'; known:", id);
    for (size_t i = 0; i < n; i++)
        fprintf(stderr, " %s", all[i]->id);
    fputc('\n', stderr);
    return NULL;
}

int cli_variants(const tl_problem *p, tl_variants *v)
{
    tl_error err;
    if (tl_variants_load(tl_datadir(), p, v, &err) != TL_OK) {
        cli_fail_error(EXIT_USAGE, &err);
        return -1;
    }
    return 0;
}

void cli_print_padded(const char *s, int width)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xC0) != 0x80;
    fputs(s, stdout);
    for (; n < width; n++)
        fputc(' ', stdout);
}

long cli_variant_number(const char *text)
{
    char *end = NULL;
    errno = 0;
    long n = strtol(text, &end, 10);
    if (errno || end == text || *end || n < 1) {
        cli_fail(EXIT_USAGE, "--variant \"%s\": expected a variant number 1, 2, ...", text);
        return -1;
    }
    return n;
}
