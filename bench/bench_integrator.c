/* Benchmark (issue 15): the accurate integrator against the book's RK4 at
 * its prescribed step, for all 20 variants of the entry lab (LAB 5, RK4
 * dt = 1 s) and of the ascent lab (LAB 1, RK4 dt = 0.1 s).
 *
 * Goals, both at once:
 *   - accuracy: on every reported quantity the accurate method's error is
 *     not larger than the book RK4's, against a reference computed by
 *     CVODE at rtol 1e-13, itself checked against Richardson-extrapolated
 *     RK4 at dt/16 and dt/32 (the "ref check" column); an error below
 *     that uncertainty is shown as the uncertainty (not told from zero);
 *   - cost: less CPU time in-process than the book's RK4, as the ratio
 *     t(accurate) / t(RK4) < 1, both measured in this run, paired.
 *
 * The ascent comparison flies the program that the lab's targeting finds
 * (dtheta, rate2 of the accurate run) without targeting, so that only the
 * integrator differs (the two targeting solvers stop at different points
 * within their tolerance).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/app.h"
#include "io/variants.h"
#include "models/ascent_model.h"
#include "models/entry_model.h"
#include "problem.h"
#include "problems/entry_common.h"

#define REF_RTOL 1e-13
#define MAXQ 16

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* A quantity's error relative to the reference's scale; below 1e-13 of
 * it both methods are at round-off and the error counts as that floor. */
static double rel_err(double v, double ref, double scale)
{
    double e = fabs(v - ref) / (scale > 0.0 ? scale : 1.0);
    return e < 1e-13 ? 1e-13 : e;
}

/* ---- entry --------------------------------------------------------------- */

static const char *const entry_q[] = {"n_max", "t_n_max", "q_max", "fk_max", "t_fk_max",
                                      "Q",     "t1",      "t2",    "delta",  "t_f",
                                      "V_f",   "L",       "Lc"};
#define ENTRY_NQ (sizeof entry_q / sizeof entry_q[0])

static void entry_values(const tl_entry_out *o, double *q)
{
    double v[ENTRY_NQ] = {o->n_max, o->t_n_max, o->q_max, o->fk_max, o->t_fk_max,
                          o->Q,     o->t1,      o->t2,    o->delta,  o->t_end,
                          o->V_end, o->L,       o->Lc};
    memcpy(q, v, sizeof v);
}

/* Each quantity's scale: its own size, times for the flight time. */
static void entry_scales(const double *ref, double *sc)
{
    for (size_t k = 0; k < ENTRY_NQ; k++)
        sc[k] = fabs(ref[k]);
    sc[1] = sc[4] = sc[6] = sc[7] = ref[9]; /* times: the flight time */
    sc[12] = fmax(fabs(ref[12]), fabs(ref[11])); /* crossrange: the range */
}

static tl_entry_out last_out;

static int entry_fly(const tl_entry_case *c0, tl_ode_method m, double rtol, double dt,
                     double *q)
{
    tl_entry_case c = *c0;
    tl_entry_out o;
    tl_error err;
    c.method = m;
    if (rtol > 0.0) /* else the lab's own */
        c.rtol = rtol;
    c.dt = dt;
    c.print_dt = dt;
    if (tl_entry_simulate(&c, NULL, NULL, &o, &err) != TL_OK) {
        fprintf(stderr, "entry: %s\n", err.msg);
        return 1;
    }
    entry_values(&o, q);
    last_out = o;
    return 0;
}

/* CPU time of one lab run (the whole tl_problem_run, series and summary),
 * s: the median of 9 batches, the two methods alternating. */
static void time_lab(const tl_problem *p, const double *shown, double *t_acc, double *t_book,
                     int reps)
{
    double a[9], b[9];
    for (int k = 0; k < 9; k++) {
        for (int m = 0; m < 2; m++) {
            tl_run_opts o = {.method = m ? TL_METHOD_BOOK : TL_METHOD_ACCURATE};
            double t0 = cpu_now();
            for (int r = 0; r < reps; r++) {
                tl_result res;
                tl_result_init(&res);
                tl_problem_run(p, shown, &o, &res);
                tl_result_free(&res);
            }
            (m ? b : a)[k] = (cpu_now() - t0) / reps;
        }
    }
    qsort(a, 9, sizeof *a, cmp_double);
    qsort(b, 9, sizeof *b, cmp_double);
    *t_acc = a[4];
    *t_book = b[4];
}

typedef struct tally {
    int variants, wins, lose_q[MAXQ];
    double worst_ratio, sum_acc, sum_book, worst_ref;
} tally;

static void print_errors(const char *const *names, size_t nq, const double *ea,
                         const double *eb, tally *t)
{
    int win = 1;
    for (size_t k = 0; k < nq; k++) {
        int ok = ea[k] <= eb[k];
        printf("  %-10s acc %8.1e book %8.1e%s\n", names[k], ea[k], eb[k], ok ? "" : "  WORSE");
        if (!ok)
            t->lose_q[k]++, win = 0;
    }
    t->wins += win;
}

static int bench_entry(tally *t)
{
    const tl_problem *p = tl_problem_find("entry");
    tl_variants v;
    tl_error err;
    int bad = 0;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK)
        return fprintf(stderr, "entry: %s\n", p ? err.msg : "no problem"), 1;
    for (size_t n = 1; n <= v.count; n++) {
        double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS];
        double ref[ENTRY_NQ], acc[ENTRY_NQ], book[ENTRY_NQ], r8[ENTRY_NQ], r16[ENTRY_NQ];
        double sc[ENTRY_NQ], ea[ENTRY_NQ], eb[ENTRY_NQ], worst_ref = 0.0;
        tl_entry_case c;
        tl_run_opts ro = {.method = TL_METHOD_ACCURATE};
        if (tl_app_values(p, &v, n, shown, &err) != TL_OK ||
            tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK) {
            bad = 1;
            continue;
        }
        tl_entry_case_from_params(si, &ro, 0, &c);
        bad |= entry_fly(&c, TL_ODE_CVODE, REF_RTOL, c.dt, ref);
        bad |= entry_fly(&c, TL_ODE_CVODE, 0.0, c.dt, acc);
        tl_entry_out oa = last_out;
        bad |= entry_fly(&c, TL_ODE_RK4, 0.0, c.dt, book);
        tl_entry_out ob = last_out;
        bad |= entry_fly(&c, TL_ODE_RK4, 0.0, c.dt / 16, r8);
        bad |= entry_fly(&c, TL_ODE_RK4, 0.0, c.dt / 32, r16);
        entry_scales(ref, sc);
        for (size_t k = 0; k < ENTRY_NQ; k++) {
            double rich = (16.0 * r16[k] - r8[k]) / 15.0;
            if (isnan(ref[k]) && isnan(acc[k]) && isnan(book[k])) {
                ea[k] = eb[k] = 0.0; /* not computed (no ablation): nothing to compare */
                continue;
            }
            double unc = rel_err(rich, ref[k], sc[k]); /* below it: not told from 0 */
            worst_ref = fmax(worst_ref, unc);
            ea[k] = fmax(unc, rel_err(acc[k], ref[k], sc[k]));
            eb[k] = fmax(unc, rel_err(book[k], ref[k], sc[k]));
        }
        double ta, tb;
        time_lab(p, shown, &ta, &tb, 20);
        printf("entry variant %zu: CPU accurate %.3f ms, book RK4 %.3f ms, ratio %.2f "
               "(goal < 1); ref check (Richardson RK4) %.1e\n",
               n, ta * 1e3, tb * 1e3, ta / tb, worst_ref);
        printf("  counts: accurate %ld steps, %ld rhs, %ld event points, %ld model; "
               "book %ld steps, %ld rhs, %ld event points, %ld model\n",
               oa.nsteps, oa.nrhs, oa.nevents, oa.nmodel, ob.nsteps, ob.nrhs, ob.nevents,
               ob.nmodel);
        if (getenv("BENCH_REFCHECK"))
            for (size_t k = 0; k < ENTRY_NQ; k++)
                printf("  refcheck %-8s %.2e\n", entry_q[k],
                       rel_err((16.0 * r16[k] - r8[k]) / 15.0, ref[k], sc[k]));
        print_errors(entry_q, ENTRY_NQ, ea, eb, t);
        t->variants++;
        t->sum_acc += ta, t->sum_book += tb;
        t->worst_ratio = fmax(t->worst_ratio, ta / tb);
        t->worst_ref = fmax(t->worst_ref, worst_ref);
    }
    tl_variants_free(&v);
    return bad;
}

/* ---- ascent -------------------------------------------------------------- */

static const char *const asc_q[] = {"V_k1", "theta_m_k1", "h_k1", "L_k1",    "t_k2",
                                    "theta_k2", "theta_m_k2", "h_k2", "L_k2", "m_k2"};
#define ASC_NQ (sizeof asc_q / sizeof asc_q[0])

static double shown_param(const tl_problem *p, const double *si, const char *name)
{
    return si[tl_param_find(p->params, p->nparams, name)];
}

static void asc_vehicle(const tl_problem *p, const double *si, tl_asc_vehicle *v)
{
    tl_asc_design d = {
        .n01 = shown_param(p, si, "n01"), .m01 = shown_param(p, si, "m01"),
        .isp1 = shown_param(p, si, "isp1"), .muk1 = shown_param(p, si, "muk1"),
        .lambda = shown_param(p, si, "lambda"), .n02 = shown_param(p, si, "n02"),
        .isp2 = shown_param(p, si, "isp2"), .h_star = shown_param(p, si, "h"),
        .S = shown_param(p, si, "s"), .cx = shown_param(p, si, "cx"),
        .thk1 = shown_param(p, si, "theta_k1"), .t1 = shown_param(p, si, "t1"),
        .rbar = shown_param(p, si, "rbar"),
        .gravity = (tl_asc_gravity)(int)shown_param(p, si, "gmodel"),
    };
    tl_asc_vehicle_init(v, &d);
}

static int asc_fly(const tl_asc_vehicle *v, const tl_asc_program *pr, tl_ode_method m,
                   double rtol, double dt, double *q)
{
    tl_asc_integ in = {.method = m, .rk4_step = dt, .out_step = 0.0, .rtol = rtol,
                       .frac_lo = 0.0, .frac_hi = 1.0, .functional = NAN};
    double y1[TL_ASC_S1_N];
    tl_asc_stage2_end e;
    tl_asc_point p1;
    tl_error err;
    if (tl_asc_run_stage1(v, &in, NULL, NULL, y1, &err) != TL_OK ||
        tl_asc_run_stage2(v, y1, pr, &in, NULL, NULL, &e, &err) != TL_OK)
        return fprintf(stderr, "ascent: %s\n", err.msg), 1;
    tl_asc_eval1(v, v->tk1, y1, &p1);
    double val[ASC_NQ] = {p1.V,      p1.theta_m, p1.h,   p1.L,   e.t,
                          e.p.theta, e.p.theta_m, e.p.h, e.p.L, e.p.m};
    memcpy(q, val, sizeof val);
    return 0;
}

static void asc_scales(const double *ref, double *sc)
{
    for (size_t k = 0; k < ASC_NQ; k++)
        sc[k] = fabs(ref[k]);
    sc[1] = sc[5] = sc[6] = 1.0;  /* angles: in rad */
    sc[2] = sc[7] = 1e5;          /* heights and ranges: 100 km */
}

static int bench_ascent(tally *t)
{
    const tl_problem *p = tl_problem_find("ascent");
    tl_variants v;
    tl_error err;
    int bad = 0;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK)
        return fprintf(stderr, "ascent: %s\n", p ? err.msg : "no problem"), 1;
    for (size_t n = 1; n <= v.count; n++) {
        double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS];
        double ref[ASC_NQ], acc[ASC_NQ], book[ASC_NQ], r8[ASC_NQ], r16[ASC_NQ];
        double sc[ASC_NQ], ea[ASC_NQ], eb[ASC_NQ], worst_ref = 0.0;
        tl_result res;
        tl_run_opts ro = {.method = TL_METHOD_ACCURATE};
        tl_result_init(&res);
        if (tl_app_values(p, &v, n, shown, &err) != TL_OK ||
            tl_problem_run(p, shown, &ro, &res) != TL_OK) {
            fprintf(stderr, "ascent variant %zu: %s\n", n, res.message);
            tl_result_free(&res);
            bad = 1;
            continue;
        }
        tl_asc_program pr = {tl_result_find(&res, "dtheta")->value,
                             tl_result_find(&res, "rate2")->value};
        tl_result_free(&res);
        /* the lab without targeting, on the targeted program */
        shown[tl_param_find(p->params, p->nparams, "target")] = 0.0;
        shown[tl_param_find(p->params, p->nparams, "dtheta")] = pr.dtheta;
        shown[tl_param_find(p->params, p->nparams, "rate2")] = pr.rate2;
        if (tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK) {
            bad = 1;
            continue;
        }
        tl_asc_vehicle veh;
        asc_vehicle(p, si, &veh);
        double dt = shown_param(p, si, "dt");
        bad |= asc_fly(&veh, &pr, TL_ODE_CVODE, REF_RTOL, dt, ref);
        bad |= asc_fly(&veh, &pr, TL_ODE_CVODE, 0.0, dt, acc);
        bad |= asc_fly(&veh, &pr, TL_ODE_RK4, 0.0, dt, book);
        bad |= asc_fly(&veh, &pr, TL_ODE_RK4, 0.0, dt / 16, r8);
        bad |= asc_fly(&veh, &pr, TL_ODE_RK4, 0.0, dt / 32, r16);
        asc_scales(ref, sc);
        for (size_t k = 0; k < ASC_NQ; k++) {
            double unc = rel_err((16.0 * r16[k] - r8[k]) / 15.0, ref[k], sc[k]);
            worst_ref = fmax(worst_ref, unc);
            ea[k] = fmax(unc, rel_err(acc[k], ref[k], sc[k]));
            eb[k] = fmax(unc, rel_err(book[k], ref[k], sc[k]));
        }
        double ta, tb;
        time_lab(p, shown, &ta, &tb, 5);
        printf("ascent variant %zu: CPU accurate %.3f ms, book RK4 %.3f ms, ratio %.2f "
               "(goal < 1); ref check (Richardson RK4) %.1e\n",
               n, ta * 1e3, tb * 1e3, ta / tb, worst_ref);
        print_errors(asc_q, ASC_NQ, ea, eb, t);
        t->variants++;
        t->sum_acc += ta, t->sum_book += tb;
        t->worst_ratio = fmax(t->worst_ratio, ta / tb);
        t->worst_ref = fmax(t->worst_ref, worst_ref);
    }
    tl_variants_free(&v);
    return bad;
}

static int summary(const char *lab, const tally *t, const char *const *names, size_t nq)
{
    printf("%s: accurate more accurate on every quantity in %d of %d variants (goal: all)\n",
           lab, t->wins, t->variants);
    for (size_t k = 0; k < nq; k++)
        if (t->lose_q[k])
            printf("%s:   %s worse in %d variants\n", lab, names[k], t->lose_q[k]);
    printf("%s: CPU time accurate/book RK4: total %.2f, worst variant %.2f (goal < 1)\n", lab,
           t->sum_acc / t->sum_book, t->worst_ratio);
    printf("%s: reference (CVODE rtol %.0e) against Richardson RK4: worst %.1e\n", lab,
           REF_RTOL, t->worst_ref);
    return t->wins == t->variants && t->worst_ratio < 1.0;
}

int main(int argc, char **argv)
{
    tally te = {0}, ta = {0};
    const char *only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    if (!only || !strcmp(only, "entry"))
        bad |= bench_entry(&te);
    if (!only || !strcmp(only, "ascent"))
        bad |= bench_ascent(&ta);
    int met = 1;
    if (!only || !strcmp(only, "entry"))
        met &= summary("entry", &te, entry_q, ENTRY_NQ);
    if (!only || !strcmp(only, "ascent"))
        met &= summary("ascent", &ta, asc_q, ASC_NQ);
    printf("integrator: goals %s\n", met ? "met" : "MISSED");
    return bad ? 1 : met ? 0 : 2;
}
