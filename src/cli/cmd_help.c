/* trajlab CLI: `trajlab help ID`, the theory page of a problem. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>

#include "app/app-help.h"
#include "cli/cli.h"

int cli_help_page(const char *id)
{
    const tl_problem *p = tl_problem_find(id);
    if (!p)
        return -1;
    char *text = NULL;
    tl_error err;
    if (tl_app_help_page(p->id, &text, &err) != TL_OK)
        return cli_fail_error(EXIT_COMPUTE, &err);
    fputs(text, stdout);
    free(text);
    return EXIT_OK;
}
