/* The trajlab side of the SciPy peer (bench/bench_scipy.sh): for every
 * variant of the entry lab (LAB 5) and of the ground track (LAB 2), the
 * inputs in SI, the reported quantities and the in-process CPU time of
 * one computation, as lines that bench/scipy_peer.py reads:
 *
 *   entry-lab N  cpu_s  n_max Q t_f L  | sigma_x K roll V0 theta0 T_abl H_abl eps rho_m h0 hk rn tmax
 *   entry-tol N  cpu_s  n_max Q t_f L  model_evaluations
 *   groundtrack N  cpu_s  T lat_min lat_max lat_end lon_end  | raan i argp p e eta0 s0 periods step
 *
 * entry-lab is the lab's run as a user gets it (tl_problem_run, accurate
 * method: its own tolerances, series and figures' data included);
 * entry-tol is the same model (tl_entry_rates, the public model API)
 * integrated by the engine's tl_ode_solve at the peer's tolerances
 * (rtol 1e-10 and the absolute tolerances below, the same numbers as
 * scipy_peer.py), since the lab's tolerance is not a parameter. Only the
 * public engine API: the integrator's internals may change underneath. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app/app.h"
#include "models/entry_model.h"
#include "ode.h"
#include "param.h"
#include "problem.h"
#include "problems/entry_common.h"

/* The peer's tolerances (scipy_peer.py: RTOL, ATOL), state order of
 * entry_model.h: V, theta, psi, h, lambda, phi, Q, delta. */
#define PEER_RTOL 1e-10
static const double peer_atol[TL_EY_N3] = {1e-7, 1e-12, 1e-12, 1e-5, 1e-14, 1e-14, 1e-3, 1e-13};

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

#define REPS 15

static double median(double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    return t[n / 2];
}

static double out_value(const tl_result *r, const char *name)
{
    const tl_summary_item *it = tl_result_find(r, name);
    return it && it->set ? it->value : NAN;
}

/* ---- entry at the peer's tolerances ------------------------------------ */

typedef struct peer_ctx {
    const tl_entry_case *c;
    double n_max;
    long nmodel; /* model evaluations: the rhs and the maximum event */
} peer_ctx;

static int peer_rhs(double t, const double *y, double *yd, void *u)
{
    peer_ctx *x = u;
    x->nmodel++;
    return tl_entry_rates(x->c, t, y, yd) != 0 ? 1 : 0;
}

static double peer_end(double t, const double *y, void *u)
{
    (void)t;
    const peer_ctx *x = u;
    return y[TL_EY_H] - x->c->hk;
}

static double peer_skip(double t, const double *y, void *u)
{
    (void)t;
    const peer_ctx *x = u;
    return y[TL_EY_H] - (x->c->h0 + 1.0);
}

/* (4.2): n is proportional to q = rho V^2/2; with (1.64) d ln q/dt =
 * -h'/h_н + 2 V'/V, zero at the maximum. */
static double peer_qmax(double t, const double *y, void *u)
{
    peer_ctx *x = u;
    double yd[TL_EY_N3];
    x->nmodel++;
    if (tl_entry_rates(x->c, t, y, yd) != 0)
        return 1.0;
    return -yd[TL_EY_H] / x->c->model.hn + 2.0 * yd[TL_EY_V] / y[TL_EY_V];
}

static int peer_sample(double t, const double *y, int ev, void *u)
{
    (void)t;
    peer_ctx *x = u;
    if (ev == 2) {
        const tl_entry_case *c = x->c;
        double q = 0.5 * c->model.density(y[TL_EY_H]) * y[TL_EY_V] * y[TL_EY_V];
        double nx, ny, n;
        tl_entry_load_factors(c->veh.sigma_x, c->veh.K, q, &nx, &ny, &n);
        if (n > x->n_max)
            x->n_max = n;
    }
    return 0;
}

static const tl_event peer_events[] = {
    {"altitude reaches h_k", peer_end, -1, 1},
    {"skip-out", peer_skip, +1, 1},
    {"load factor maximum", peer_qmax, -1, 0},
};

static int entry_tol(const tl_entry_case *c, double q[5])
{
    peer_ctx x = {c, 0.0, 0};
    double y0[TL_EY_N3] = {c->V0, c->theta0, 0.0, c->h0, 0.0, 0.0, 0.0, 0.0};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.method = TL_ODE_CVODE;
    o.rtol = PEER_RTOL;
    o.atol_v = peer_atol;
    o.out_step = 0.0;
    tl_ode_problem prob = {.n = TL_EY_N3, .t0 = 0.0, .tmax = c->tmax, .y0 = y0,
                           .rhs = peer_rhs, .user = &x, .events = peer_events,
                           .nevents = sizeof peer_events / sizeof peer_events[0],
                           .sample = peer_sample, .sample_ctx = &x};
    tl_ode_report rep;
    tl_error err;
    if (tl_ode_solve(&prob, &o, &rep, &err) != TL_OK || rep.stop_event != 0) {
        fprintf(stderr, "bench_peer: entry at rtol %g: %s\n", PEER_RTOL,
                rep.stop_event == 1 ? "skip-out" : err.msg);
        return 1;
    }
    q[0] = x.n_max;
    q[1] = rep.y_end[TL_EY_Q];
    q[2] = rep.t_end;
    q[3] = rep.y_end[TL_EY_LAMBDA] * c->model.R;
    q[4] = (double)x.nmodel;
    return 0;
}

static int bench_entry(void)
{
    const tl_problem *p = tl_problem_find("entry");
    tl_variants v;
    tl_error err;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "bench_peer: %s\n", p ? err.msg : "no problem entry");
        return 1;
    }
    int bad = 0;
    for (size_t n = 1; n <= v.count && !bad; n++) {
        double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS], t[REPS], q[5] = {0};
        tl_run_opts ro = {.method = TL_METHOD_ACCURATE};
        bad = tl_app_values(p, &v, n, shown, &err) != TL_OK ||
              tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK;
        for (int k = 0; k < REPS && !bad; k++) {
            tl_result r;
            tl_result_init(&r);
            double t0 = cpu_now();
            bad = tl_problem_run(p, shown, &ro, &r) != TL_OK;
            t[k] = cpu_now() - t0;
            q[0] = out_value(&r, "n_max"), q[1] = out_value(&r, "Q");
            q[2] = out_value(&r, "t_f"), q[3] = out_value(&r, "L");
            if (bad)
                fprintf(stderr, "bench_peer: entry variant %zu: %s\n", n, r.message);
            tl_result_free(&r);
        }
        if (bad)
            break;
        printf("entry-lab %zu %.6e %.12e %.12e %.12e %.12e |", n, median(t, REPS), q[0], q[1],
               q[2], q[3]);
        int cols[] = {TL_EP_SIGMA, TL_EP_K, TL_EP_ROLL, TL_EP_V0, TL_EP_TH0, TL_EP_TABL,
                      TL_EP_HABL, TL_EP_EPS, TL_EP_RHOM, TL_EP_H0, TL_EP_HK, TL_EP_RN,
                      TL_EP_TMAX};
        for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
            printf(" %.17g", si[cols[i]]);
        printf("\n");
        tl_entry_case c;
        tl_entry_case_from_params(si, &ro, 0, &c);
        for (int k = 0; k < REPS && !bad; k++) {
            double t0 = cpu_now();
            bad = entry_tol(&c, q);
            t[k] = cpu_now() - t0;
        }
        if (!bad)
            printf("entry-tol %zu %.6e %.12e %.12e %.12e %.12e %.0f\n", n, median(t, REPS),
                   q[0], q[1], q[2], q[3], q[4]);
    }
    tl_variants_free(&v);
    return bad;
}

/* ---- the ground track --------------------------------------------------- */

static int bench_groundtrack(void)
{
    const tl_problem *p = tl_problem_find("groundtrack");
    tl_variants v;
    tl_error err;
    if (!p || tl_variants_load(tl_datadir(), p, &v, &err) != TL_OK) {
        fprintf(stderr, "bench_peer: %s\n", p ? err.msg : "no problem groundtrack");
        return 1;
    }
    int bad = 0;
    for (size_t n = 1; n <= v.count && !bad; n++) {
        double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS], t[REPS], q[5] = {0};
        tl_run_opts ro = {.method = TL_METHOD_ACCURATE};
        bad = tl_app_values(p, &v, n, shown, &err) != TL_OK ||
              tl_params_to_si(p->params, p->nparams, shown, si, &err) != TL_OK;
        for (int k = 0; k < REPS && !bad; k++) {
            tl_result r;
            tl_result_init(&r);
            double t0 = cpu_now();
            bad = tl_problem_run(p, shown, &ro, &r) != TL_OK;
            t[k] = cpu_now() - t0;
            const tl_series *s = tl_result_series(&r, "track");
            q[0] = out_value(&r, "T_s"), q[1] = out_value(&r, "lat_min");
            q[2] = out_value(&r, "lat_max");
            if (!bad && s && s->nrows > 0) {
                q[3] = tl_series_get(s, s->nrows - 1, (size_t)tl_series_col(s, "lat"));
                q[4] = tl_series_get(s, s->nrows - 1, (size_t)tl_series_col(s, "lon"));
            }
            if (bad)
                fprintf(stderr, "bench_peer: groundtrack variant %zu: %s\n", n, r.message);
            tl_result_free(&r);
        }
        if (bad)
            break;
        printf("groundtrack %zu %.6e %.12e %.12e %.12e %.12e %.12e |", n, median(t, REPS), q[0],
               q[1], q[2], q[3], q[4]);
        for (size_t i = 0; i < p->nparams; i++)
            printf(" %.17g", si[i]);
        printf("\n");
    }
    tl_variants_free(&v);
    return bad;
}

int main(void)
{
    int bad = bench_entry();
    bad |= bench_groundtrack();
    return bad;
}
