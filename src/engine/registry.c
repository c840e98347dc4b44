/* trajlab: the problem registry, in the book's order.
 *
 * TO ADD A PROBLEM: declare it below and add it to `problems` in its
 * chapter's place; tests/test_base.c checks every descriptor. */
#include <string.h>

#include "problem.h"

extern const tl_problem tl_problem_ascent;
extern const tl_problem tl_problem_frames;
extern const tl_problem tl_problem_sidereal;
extern const tl_problem tl_problem_tsiolkovsky;
extern const tl_problem tl_problem_groundtrack;
extern const tl_problem tl_problem_deorbit;
extern const tl_problem tl_problem_entry;
extern const tl_problem tl_problem_entry2d;
extern const tl_problem tl_problem_entryranges;

static const tl_problem *const problems[] = {
    &tl_problem_ascent,
    &tl_problem_frames,
    &tl_problem_sidereal,
    &tl_problem_tsiolkovsky,
    &tl_problem_groundtrack,
    &tl_problem_deorbit,
    &tl_problem_entry,
    &tl_problem_entry2d,
    &tl_problem_entryranges,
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

tl_status tl_problem_run(const tl_problem *p, const double *shown,
                         const tl_run_opts *opts, tl_result *res)
{
    double si[TL_MAX_PARAMS];
    tl_error err;
    tl_run_opts defaults = {0};
    if (!opts)
        opts = &defaults;
    if (p->nparams > TL_MAX_PARAMS)
        return tl_result_fail(res, TL_EINVAL, "%s: too many parameters", p->id);
    if (opts->table && !p->table_cols)
        return tl_result_fail(res, TL_EINVAL, "%s takes no table input", p->id);
    if (opts->table && opts->table->ncols != p->ntable_cols)
        return tl_result_fail(res, TL_EINVAL, "%s: the table has %zu columns, %zu expected",
                              p->id, opts->table->ncols, p->ntable_cols);
    if (opts->table && p->table_check && p->table_check(opts->table, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    if (tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK ||
        (p->check && p->check(si, &err) != TL_OK))
        return tl_result_fail_error(res, &err);
    res->status = TL_OK;
    tl_status st = p->run(si, opts, res);
    if (st != TL_OK && res->status == TL_OK)
        tl_result_fail(res, st, "%s", tl_status_name(st));
    return res->status;
}
