/* trajlab: the problem registry, in the book's order.
 *
 * TO ADD A PROBLEM: one line in src/engine/problems/list.h;
 * tests/test_base.c validates and runs every descriptor. */
#include <string.h>

#include "problem.h"

#define TL_PROBLEM(id) extern const tl_problem tl_problem_##id;
#include "problems/list.h"
#undef TL_PROBLEM

static const tl_problem *const problems[] = {
#define TL_PROBLEM(id) &tl_problem_##id,
#include "problems/list.h"
#undef TL_PROBLEM
};

const tl_problem *const *tl_registry(size_t *count)
{
    *count = sizeof problems / sizeof problems[0];
    return problems;
}

const tl_problem *tl_problem_find(const char *id)
{
    size_t n;
    const tl_problem *const *all = tl_registry(&n);
    for (size_t i = 0; i < n; i++)
        if (strcmp(all[i]->id, id) == 0)
            return all[i];
    return NULL;
}
