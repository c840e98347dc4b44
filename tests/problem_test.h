/* trajlab tests: what the problem tests share. Parameters are filled by
 * name, never by position, so a test keeps its meaning when a schema
 * grows; every helper fails the test with the name it could not find. */
#ifndef TL_PROBLEM_TEST_H
#define TL_PROBLEM_TEST_H

#include <check.h>
#include <math.h>

#include "app/app.h"
#include "problem.h"

static inline const tl_problem *pt_problem(const char *id)
{
    const tl_problem *p = tl_problem_find(id);
    ck_assert_msg(p != NULL, "no problem %s", id);
    return p;
}

/* The schema defaults of p into v. */
static inline void pt_defaults(const tl_problem *p, double *v)
{
    for (size_t i = 0; i < p->nparams; i++)
        v[i] = p->params[i].def;
}

/* v[name] = x (shown units). */
static inline void pt_set(const tl_problem *p, double *v, const char *name, double x)
{
    int k = tl_param_find(p->params, p->nparams, name);
    ck_assert_msg(k >= 0, "%s has no parameter %s", p->id, name);
    v[k] = x;
}

static inline double pt_get(const tl_problem *p, const double *v, const char *name)
{
    int k = tl_param_find(p->params, p->nparams, name);
    ck_assert_msg(k >= 0, "%s has no parameter %s", p->id, name);
    return v[k];
}

/* The values of task preset id of p (the defaults, then the task's data). */
static inline void pt_task(const tl_problem *p, const char *id, double *v)
{
    const tl_preset *t = tl_problem_preset(p, id);
    tl_error err;
    ck_assert_msg(t != NULL, "%s serves no task %s", p->id, id);
    ck_assert_msg(tl_app_preset_values(p, t, v, &err) == TL_OK, "%s task %s: %s", p->id, id,
                  err.msg);
}

/* Runs p with the method called method_id ("accurate", "book", ...); fails
 * the test with the run's message when it does not succeed. */
static inline void pt_run_ok(const tl_problem *p, const double *v, const char *method_id,
                             tl_result *r)
{
    int m = method_id ? tl_problem_method_find(p, method_id) : 0;
    ck_assert_msg(m >= 0, "%s has no method %s", p->id, method_id);
    tl_run_opts o = {.method = (tl_method)m};
    tl_result_init(r);
    tl_status st = tl_problem_run(p, v, &o, r);
    ck_assert_msg(st == TL_OK, "%s: run failed: %s", p->id, r->message);
}

/* A summary value that the run must have set (SI). */
static inline double pt_out(const tl_result *r, const char *name)
{
    const tl_summary_item *it = tl_result_find(r, name);
    ck_assert_msg(it != NULL, "no output %s", name);
    ck_assert_msg(it->set, "output %s was not computed", name);
    return it->value;
}

/* |got - want| <= tol, printing both in full. */
#define pt_near(got, want, tol, what)                                                    \
    do {                                                                                 \
        double g_ = (got), w_ = (want), t_ = (tol);                                      \
        ck_assert_msg(fabs(g_ - w_) <= t_, "%s: got %.17g, wanted %.17g (tol %.3g)",    \
                      (what), g_, w_, t_);                                               \
    } while (0)

#endif
