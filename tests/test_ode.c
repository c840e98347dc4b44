/* Tests of src/engine/ode.c against exact solutions: exponential decay
 * y' = -k y, the harmonic oscillator x'' = -w^2 x; events, sampling,
 * cancellation and failures, backward integration, dense output (also
 * under a backward adjoint-like integral), for both methods. */
#include "constants.h"
#include "ode.h"

#include <string.h>

#include "check_tap.h"

#define MAXS 4096

static const double K = 0.5;                       /* decay rate, 1/s */
static const double PERIOD = 2.0;                  /* oscillator, s */
#define OMEGA (TL_TWO_PI / PERIOD)

/* ---- samples recorded by the tests ---- */

typedef struct rec {
    int n;
    double t[MAXS], y0[MAXS], y1[MAXS];
    int ev[MAXS];
    int stop_after; /* sample returns 1 after this many (0: never) */
} rec;

static int rec_sample(double t, const double *y, int ev, void *ctx)
{
    rec *r = ctx;
    ck_assert_int_lt(r->n, MAXS);
    r->t[r->n] = t;
    r->y0[r->n] = y[0];
    r->y1[r->n] = y[1];
    r->ev[r->n] = ev;
    r->n++;
    return r->stop_after > 0 && r->n >= r->stop_after;
}

static void check_time_order(const rec *r)
{
    for (int i = 1; i < r->n; i++)
        ck_assert_msg(r->t[i] > r->t[i - 1],
                      "sample %d at t = %.17g after t = %.17g", i, r->t[i],
                      r->t[i - 1]);
}

static int count_events(const rec *r, int ev)
{
    int c = 0;
    for (int i = 0; i < r->n; i++)
        c += r->ev[i] == ev;
    return c;
}

/* ---- right-hand sides and event functions ---- */

/* y0' = -K y0 and, as a second component, y1' = -2K y1. */
static int rhs_decay(double t, const double *y, double *yd, void *user)
{
    (void)t, (void)user;
    yd[0] = -K * y[0];
    yd[1] = -2.0 * K * y[1];
    return 0;
}

static int rhs_osc(double t, const double *y, double *yd, void *user)
{
    (void)t, (void)user;
    yd[0] = y[1];
    yd[1] = -OMEGA * OMEGA * y[0];
    return 0;
}

/* Fails (fatally) after t = 2 s. */
static int rhs_fail(double t, const double *y, double *yd, void *user)
{
    if (t > 2.0)
        return -1;
    return rhs_decay(t, y, yd, user);
}

static int rhs_nan(double t, const double *y, double *yd, void *user)
{
    rhs_decay(t, y, yd, user);
    if (t > 2.0)
        yd[0] = NAN;
    return 0;
}

static double g_half(double t, const double *y, void *user)
{
    (void)t, (void)user;
    return y[0] - 0.5;
}

static double g_x(double t, const double *y, void *user)
{
    (void)t, (void)user;
    return y[0];
}

static double g_t3(double t, const double *y, void *user)
{
    (void)y, (void)user;
    return t - 3.0;
}

static double g_3t(double t, const double *y, void *user)
{
    (void)y, (void)user;
    return 3.0 - t;
}

/* t - c, c from user: events just before or after an output time. */
static double g_tc(double t, const double *y, void *user)
{
    (void)y;
    return t - *(const double *)user;
}

/* Zero at t0 = 0 (must not fire there), then at every half period. */
static double g_sin(double t, const double *y, void *user)
{
    (void)y, (void)user;
    return sin(OMEGA * t);
}

/* ---- problem set-up ---- */

static const double Y_DECAY[2] = {1.0, 1.0};
static const double Y_OSC[2] = {1.0, 0.0};

static tl_ode_problem decay(double tmax, rec *r)
{
    return (tl_ode_problem){.n = 2, .t0 = 0.0, .tmax = tmax, .y0 = Y_DECAY,
                            .rhs = rhs_decay, .sample = rec_sample,
                            .sample_ctx = r};
}

static tl_ode_problem osc(double tmax, rec *r)
{
    return (tl_ode_problem){.n = 2, .t0 = 0.0, .tmax = tmax, .y0 = Y_OSC,
                            .rhs = rhs_osc, .sample = rec_sample,
                            .sample_ctx = r};
}

/* 1: the CVODE checks run with the fixed-point iteration (opts.functional),
 * the one-step path with outputs interpolated from each step (set by the
 * test that runs them so; each test runs in its own process). */
static int g_functional;

static tl_ode_opts opts_for(tl_ode_method m, double rk4_step)
{
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.method = m;
    o.rk4_step = rk4_step;
    o.functional = g_functional;
    return o;
}

static rec R; /* big: static, reset by each test */

static void reset(void)
{
    memset(&R, 0, sizeof R);
}

/* ---- tests ---- */

START_TEST(test_defaults)
{
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    ck_assert_int_eq(o.method, TL_ODE_CVODE);
    TL_ASSERT_NEAR(o.rtol, 1e-10, 0.0);
    TL_ASSERT_NEAR(o.atol, 1e-10, 0.0);
    TL_ASSERT_NEAR(o.rk4_step, 1.0, 0.0);
    ck_assert_int_eq(o.max_steps, 100000);
    ck_assert_ptr_null(o.atol_v);
    ck_assert(o.progress == NULL);
}
END_TEST

/* CVODE on y' = -k y: every sample against exp(-k t), to 1e-9. */
START_TEST(test_cvode_decay)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_ode_report rep;
    tl_error err;
    reset();
    p = decay(10.0, &R);
    o.out_step = 1.0;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, &err), TL_OK);
    ck_assert_int_eq(R.n, 11);
    for (int i = 0; i < R.n; i++) {
        ck_assert_int_eq(R.ev[i], -1);
        TL_ASSERT_NEAR(R.t[i], (double)i, 0.0);
        /* global error: a few times rtol, or atol once y is small */
        double y0 = exp(-K * R.t[i]), y1 = exp(-2 * K * R.t[i]);
        TL_ASSERT_NEAR(R.y0[i], y0, 1e-8 * y0 + 1e-9);
        TL_ASSERT_NEAR(R.y1[i], y1, 1e-8 * y1 + 1e-9);
    }
    TL_ASSERT_NEAR(rep.t_end, 10.0, 0.0);
    TL_ASSERT_NEAR(rep.y_end[0], exp(-5.0), 1e-8 * exp(-5.0));
    ck_assert_int_eq(rep.stop_event, -1);
    ck_assert_int_gt(rep.nsteps, 10);
    ck_assert_int_ge(rep.nrhs, rep.nsteps);
}
END_TEST

/* Per-component absolute tolerances. */
START_TEST(test_cvode_atol_vector)
{
    static const double atol[2] = {1e-12, 1e-12};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_ode_report rep;
    reset();
    p = decay(4.0, &R);
    o.atol_v = atol;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    TL_ASSERT_NEAR(rep.y_end[1], exp(-4.0), 1e-9 * exp(-4.0));
    ck_assert_int_eq(R.n, 2); /* t0 and the end only */
}
END_TEST

/* R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: RK4 on y' = -k y gives exactly
 * y_N = R(-k h)^N. */
static double rk4_exact(double kh, int nsteps)
{
    double z = -kh;
    return pow(1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24,
               nsteps);
}

START_TEST(test_rk4_decay_is_rk4)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_RK4, 0.5);
    tl_ode_report rep;
    reset();
    p = decay(10.0, &R);
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(rep.nsteps, 20);
    ck_assert_int_eq(rep.nrhs, 80);
    TL_ASSERT_NEAR(rep.t_end, 10.0, 0.0);
    TL_ASSERT_NEAR(rep.y_end[0], rk4_exact(K * 0.5, 20),
                   1e-14 * rk4_exact(K * 0.5, 20));
    TL_ASSERT_NEAR(rep.y_end[1], rk4_exact(2 * K * 0.5, 20),
                   1e-14 * rk4_exact(2 * K * 0.5, 20));
}
END_TEST

/* Halving the step divides the global error by ~16 (4th order). */
START_TEST(test_rk4_order)
{
    double e[3];
    for (int i = 0; i < 3; i++) {
        tl_ode_problem p;
        tl_ode_opts o = opts_for(TL_ODE_RK4, 0.25 / (1 << i));
        tl_ode_report rep;
        reset();
        p = decay(10.0, &R);
        ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
        e[i] = fabs(rep.y_end[1] - exp(-2 * K * 10.0));
    }
    TL_ASSERT_NEAR(e[0] / e[1], 16.0, 2.5);
    TL_ASSERT_NEAR(e[1] / e[2], 16.0, 1.5);
}
END_TEST

/* Oscillator over 10 periods: positions against cos, energy. */
static void check_osc(tl_ode_method m, double h, double tol_x, double tol_e)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    tl_error err;
    reset();
    p = osc(10 * PERIOD, &R);
    o.out_step = PERIOD / 8;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, &err), TL_OK);
    ck_assert_int_eq(R.n, 81);
    for (int i = 0; i < R.n; i++) {
        double t = R.t[i];
        double energy = 0.5 * (R.y1[i] * R.y1[i] +
                               OMEGA * OMEGA * R.y0[i] * R.y0[i]);
        TL_ASSERT_NEAR(t, i * (PERIOD / 8), 0.0);
        TL_ASSERT_NEAR(R.y0[i], cos(OMEGA * t), tol_x);
        TL_ASSERT_NEAR(R.y1[i], -OMEGA * sin(OMEGA * t), tol_x * OMEGA);
        TL_ASSERT_NEAR(energy, 0.5 * OMEGA * OMEGA,
                       tol_e * 0.5 * OMEGA * OMEGA);
    }
}

START_TEST(test_cvode_oscillator)
{
    check_osc(TL_ODE_CVODE, 1.0, 1e-7, 1e-7);
}
END_TEST

START_TEST(test_rk4_oscillator)
{
    /* 100 steps a period: phase error ~ (w h)^4 w t / 120 = 5e-6 */
    check_osc(TL_ODE_RK4, PERIOD / 100, 2e-5, 2e-6);
}
END_TEST

/* Terminal event y = 0.5 on exp decay: t = ln 2 / k to 1e-8. */
static void check_half_event(tl_ode_method m, double h)
{
    const tl_event ev = {.name = "half", .g = g_half, .direction = -1,
                         .terminal = 1};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    reset();
    p = decay(10.0, &R);
    p.events = &ev;
    p.nevents = 1;
    o.out_step = 0.5;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(rep.stop_event, 0);
    TL_ASSERT_NEAR(rep.t_end, log(2.0) / K, 1e-8 * log(2.0) / K);
    TL_ASSERT_NEAR(rep.y_end[0], 0.5, 1e-9);
    /* samples at 0, 0.5, 1.0 and the event (1.386) last */
    ck_assert_int_eq(R.n, 4);
    ck_assert_int_eq(R.ev[R.n - 1], 0);
    TL_ASSERT_NEAR(R.t[R.n - 1], rep.t_end, 0.0);
    check_time_order(&R);
}

START_TEST(test_cvode_event_half)
{
    check_half_event(TL_ODE_CVODE, 1.0);
}
END_TEST

START_TEST(test_rk4_event_half)
{
    check_half_event(TL_ODE_RK4, 0.01);
}
END_TEST

/* First zero of cos(w t): a quarter period. */
static void check_cos_zero(tl_ode_method m, double h)
{
    const tl_event ev = {.name = "x = 0", .g = g_x, .direction = 0,
                         .terminal = 1};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    reset();
    p = osc(10 * PERIOD, &R);
    p.events = &ev;
    p.nevents = 1;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(rep.stop_event, 0);
    TL_ASSERT_NEAR(rep.t_end, PERIOD / 4, 1e-8 * PERIOD / 4);
    ck_assert_int_eq(R.n, 2);
    ck_assert_int_eq(R.ev[1], 0);
}

START_TEST(test_cvode_event_cos_zero)
{
    check_cos_zero(TL_ODE_CVODE, 1.0);
}
END_TEST

START_TEST(test_rk4_event_cos_zero)
{
    check_cos_zero(TL_ODE_RK4, PERIOD / 1000);
}
END_TEST

/* A non-terminal event is sampled and the integration goes on; the
 * direction filters the crossings. x = cos(w t) falls through zero at
 * T/4 + k T and rises at 3T/4 + k T. */
static void check_nonterminal(tl_ode_method m, double h, int dir)
{
    const tl_event ev = {.name = "x = 0", .g = g_x, .direction = dir,
                         .terminal = 0};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    int j = 0;
    reset();
    p = osc(2 * PERIOD, &R);
    p.events = &ev;
    p.nevents = 1;
    o.out_step = PERIOD / 10;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(rep.stop_event, -1);
    TL_ASSERT_NEAR(rep.t_end, 2 * PERIOD, 0.0);
    ck_assert_int_eq(count_events(&R, 0), dir == 0 ? 4 : 2);
    ck_assert_int_eq(R.n, 21 + (dir == 0 ? 4 : 2));
    check_time_order(&R);
    for (int i = 0; i < R.n; i++) {
        double want;
        if (R.ev[i] != 0)
            continue;
        want = dir == 0   ? PERIOD / 4 + j * PERIOD / 2
               : dir < 0 ? PERIOD / 4 + j * PERIOD
                          : 3 * PERIOD / 4 + j * PERIOD;
        TL_ASSERT_NEAR(R.t[i], want, 1e-8 * want);
        TL_ASSERT_NEAR(R.y0[i], 0.0, 1e-8);
        j++;
    }
    TL_ASSERT_NEAR(R.t[R.n - 1], 2 * PERIOD, 0.0);
    ck_assert_int_eq(R.ev[R.n - 1], -1);
}

START_TEST(test_cvode_nonterminal)
{
    check_nonterminal(TL_ODE_CVODE, 1.0, 0);
}
END_TEST

START_TEST(test_cvode_direction)
{
    check_nonterminal(TL_ODE_CVODE, 1.0, +1);
    check_nonterminal(TL_ODE_CVODE, 1.0, -1);
}
END_TEST

START_TEST(test_rk4_nonterminal)
{
    check_nonterminal(TL_ODE_RK4, PERIOD / 1000, 0);
}
END_TEST

START_TEST(test_rk4_direction)
{
    check_nonterminal(TL_ODE_RK4, PERIOD / 1000, +1);
    check_nonterminal(TL_ODE_RK4, PERIOD / 1000, -1);
}
END_TEST

/* g = sin(w t) is zero at t0: the first event is at T/2, not at 0. */
static void check_no_event_at_t0(tl_ode_method m, double h)
{
    const tl_event ev = {.name = "sin", .g = g_sin, .direction = 0,
                         .terminal = 0};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    reset();
    p = osc(1.2 * PERIOD, &R);
    p.events = &ev;
    p.nevents = 1;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, NULL), TL_OK);
    ck_assert_int_eq(R.n, 4); /* t0, T/2, T, end */
    ck_assert_int_eq(R.ev[0], -1);
    TL_ASSERT_NEAR(R.t[0], 0.0, 0.0);
    ck_assert_int_eq(R.ev[1], 0);
    TL_ASSERT_NEAR(R.t[1], PERIOD / 2, 1e-8);
    ck_assert_int_eq(R.ev[2], 0);
    TL_ASSERT_NEAR(R.t[2], PERIOD, 1e-8);
}

START_TEST(test_cvode_no_event_at_t0)
{
    check_no_event_at_t0(TL_ODE_CVODE, 1.0);
}
END_TEST

START_TEST(test_rk4_no_event_at_t0)
{
    check_no_event_at_t0(TL_ODE_RK4, 0.01);
}
END_TEST

/* Sampling at exactly t0 + k out_step, the end included. */
static void check_sampling(tl_ode_method m, double h, double tmax)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    int nreg;
    reset();
    p = decay(tmax, &R);
    p.t0 = 1.5;
    o.out_step = 0.1;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    nreg = (int)floor((tmax - 1.5) / 0.1 + 1e-9);
    ck_assert_int_eq(R.n, fabs(1.5 + nreg * 0.1 - tmax) < 1e-12 ? nreg + 1
                                                                 : nreg + 2);
    for (int i = 0; i < R.n - 1; i++)
        ck_assert_msg(R.t[i] == 1.5 + i * 0.1, "sample %d at %.17g, not "
                      "%.17g", i, R.t[i], 1.5 + i * 0.1);
    ck_assert_msg(R.t[R.n - 1] == tmax, "last sample at %.17g", R.t[R.n - 1]);
    for (int i = 0; i < R.n; i++)
        TL_ASSERT_NEAR(R.y0[i], exp(-K * (R.t[i] - 1.5)), 1e-8);
}

START_TEST(test_cvode_sampling)
{
    check_sampling(TL_ODE_CVODE, 1.0, 2.7);
    check_sampling(TL_ODE_CVODE, 1.0, 2.75);
}
END_TEST

START_TEST(test_rk4_sampling)
{
    /* 0.1 is not a multiple of 0.03: steps are shortened onto outputs */
    check_sampling(TL_ODE_RK4, 0.03, 2.7);
    check_sampling(TL_ODE_RK4, 0.03, 2.75);
    check_sampling(TL_ODE_RK4, 0.05, 2.75);
}
END_TEST

/* An event at an output time gives one sample, with the event index. */
static void check_coincident(tl_ode_method m, double h, int terminal)
{
    const tl_event ev = {.name = "t = 3", .g = g_t3, .direction = 0,
                         .terminal = terminal};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    reset();
    p = decay(10.0, &R);
    p.events = &ev;
    p.nevents = 1;
    o.out_step = 1.0;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(R.n, terminal ? 4 : 11);
    check_time_order(&R);
    ck_assert_int_eq(count_events(&R, 0), 1);
    ck_assert_int_eq(R.ev[3], 0);
    TL_ASSERT_NEAR(R.t[3], 3.0, 1e-11);
    ck_assert_int_eq(rep.stop_event, terminal ? 0 : -1);
}

START_TEST(test_cvode_coincident)
{
    check_coincident(TL_ODE_CVODE, 1.0, 0);
    check_coincident(TL_ODE_CVODE, 1.0, 1);
}
END_TEST

START_TEST(test_rk4_coincident)
{
    check_coincident(TL_ODE_RK4, 0.25, 0);
    check_coincident(TL_ODE_RK4, 0.25, 1);
    check_coincident(TL_ODE_RK4, 0.7, 0); /* 3 is not on the step grid */
}
END_TEST

/* Events 1e-13 relative before or after an output time are still one
 * sample, at the event time (the regular one before it is held back). */
static void check_near_coincident(tl_ode_method m, double h, double c)
{
    const tl_event ev = {.name = "t = c", .g = g_tc, .direction = 0,
                         .terminal = 0};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    reset();
    p = decay(10.0, &R);
    p.user = &c;
    p.events = &ev;
    p.nevents = 1;
    o.out_step = 1.0;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, NULL), TL_OK);
    ck_assert_int_eq(R.n, 11);
    check_time_order(&R);
    ck_assert_int_eq(R.ev[3], 0);
    TL_ASSERT_NEAR(R.t[3], c, 1e-12 * c); /* RK4's location accuracy */
    TL_ASSERT_NEAR(R.t[4], 4.0, 0.0);
}

START_TEST(test_near_coincident)
{
    for (int m = 0; m < 2; m++) {
        tl_ode_method meth = m ? TL_ODE_RK4 : TL_ODE_CVODE;
        check_near_coincident(meth, 0.25, 3.0 * (1 + 3e-13));
        check_near_coincident(meth, 0.25, 3.0 * (1 - 3e-13));
    }
}
END_TEST

/* max_step bounds CVODE's steps. */
START_TEST(test_cvode_max_step)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_ode_report rep;
    reset();
    p = decay(10.0, &R);
    o.max_step = 0.01;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_ge(rep.nsteps, 1000);
    TL_ASSERT_NEAR(rep.y_end[0], exp(-5.0), 1e-8 * exp(-5.0));
}
END_TEST

/* Two events at the same time: one sample, the terminal one reported. */
static void check_simultaneous(tl_ode_method m, double h)
{
    const tl_event ev[2] = {
        {.name = "t = 3 up", .g = g_t3, .direction = 0, .terminal = 0},
        {.name = "t = 3 down", .g = g_3t, .direction = 0, .terminal = 1}};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    reset();
    p = decay(10.0, &R);
    p.events = ev;
    p.nevents = 2;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    ck_assert_int_eq(rep.stop_event, 1);
    ck_assert_int_eq(R.n, 2);
    ck_assert_int_eq(R.ev[1], 1);
    TL_ASSERT_NEAR(rep.t_end, 3.0, 1e-11);
}

START_TEST(test_simultaneous)
{
    check_simultaneous(TL_ODE_CVODE, 1.0);
    check_simultaneous(TL_ODE_RK4, 0.7);
}
END_TEST

/* ---- progress and cancellation ---- */

typedef struct prog {
    int calls, stop_at;
    double last;
    int monotone;
} prog;

static int progress_cb(void *ctx, double fraction, long it, double fn)
{
    prog *pr = ctx;
    (void)it, (void)fn;
    pr->calls++;
    if (fraction < pr->last || fraction < 0.0 || fraction > 1.0)
        pr->monotone = 0;
    pr->last = fraction;
    return pr->stop_at > 0 && pr->calls >= pr->stop_at;
}

static void check_progress(tl_ode_method m, double h)
{
    prog pr = {.monotone = 1};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, h);
    reset();
    p = osc(10 * PERIOD, &R);
    o.progress = progress_cb;
    o.progress_ctx = &pr;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, NULL), TL_OK);
    /* every 1% mark, and every 256 right-hand sides besides */
    ck_assert_int_ge(pr.calls, 100);
    ck_assert(pr.monotone);
    TL_ASSERT_NEAR(pr.last, 1.0, 1e-12);
}

START_TEST(test_progress)
{
    check_progress(TL_ODE_CVODE, 1.0);
    check_progress(TL_ODE_RK4, 0.001);
}
END_TEST

static void check_progress_cancel(tl_ode_method m)
{
    prog pr = {.stop_at = 3, .monotone = 1};
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, 0.01);
    tl_ode_report rep;
    tl_error err;
    reset();
    p = osc(10 * PERIOD, &R);
    o.progress = progress_cb;
    o.progress_ctx = &pr;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, &err), TL_ECANCEL);
    ck_assert_int_eq(err.code, TL_ECANCEL);
    ck_assert_int_eq(pr.calls, 3);
    ck_assert_ptr_nonnull(strstr(err.msg, "progress"));
    ck_assert(rep.t_end < 0.1 * 10 * PERIOD);
}

START_TEST(test_progress_cancel)
{
    check_progress_cancel(TL_ODE_CVODE);
    check_progress_cancel(TL_ODE_RK4);
}
END_TEST

START_TEST(test_sample_cancel)
{
    for (int m = 0; m < 2; m++) {
        tl_ode_problem p;
        tl_ode_opts o = opts_for(m ? TL_ODE_RK4 : TL_ODE_CVODE, 0.01);
        tl_error err;
        reset();
        R.stop_after = 5;
        p = osc(10 * PERIOD, &R);
        o.out_step = 0.1;
        ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_ECANCEL);
        ck_assert_int_eq(R.n, 5);
        ck_assert_ptr_nonnull(strstr(err.msg, "sample"));
    }
}
END_TEST

/* ---- failures ---- */

static void check_rhs_fails(tl_ode_method m, tl_rhs_fn f)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(m, 0.1);
    tl_ode_report rep;
    tl_error err;
    const char *at;
    reset();
    p = decay(10.0, &R);
    p.rhs = f;
    o.out_step = 0.5;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, &err), TL_ESOLVER);
    ck_assert_int_eq(err.code, TL_ESOLVER);
    at = strstr(err.msg, "right-hand side failed at t = ");
    ck_assert_msg(at != NULL, "message: %s", err.msg);
    TL_ASSERT_NEAR(atof(at + strlen("right-hand side failed at t = ")), 2.0,
                   0.2);
    ck_assert(rep.t_end <= 2.0 + 1e-12);
    ck_assert_int_ge(R.n, 4); /* the samples before the failure */
    check_time_order(&R);
}

START_TEST(test_cvode_rhs_fails)
{
    check_rhs_fails(TL_ODE_CVODE, rhs_fail);
    check_rhs_fails(TL_ODE_CVODE, rhs_nan);
}
END_TEST

START_TEST(test_rk4_rhs_fails)
{
    check_rhs_fails(TL_ODE_RK4, rhs_fail);
    check_rhs_fails(TL_ODE_RK4, rhs_nan);
}
END_TEST

START_TEST(test_cvode_too_much_work)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_error err;
    reset();
    p = osc(10 * PERIOD, &R);
    o.max_steps = 2;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_ESOLVER);
    ck_assert_msg(strstr(err.msg, "CV_TOO_MUCH_WORK") != NULL, "message: %s",
                  err.msg);
    ck_assert_msg(strstr(err.msg, "t = ") != NULL, "message: %s", err.msg);
}
END_TEST

START_TEST(test_cvode_too_much_accuracy)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_error err;
    reset();
    p = osc(10 * PERIOD, &R);
    o.rtol = 1e-20;
    o.atol = 1e-30;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_ESOLVER);
    ck_assert_msg(strstr(err.msg, "CV_TOO_MUCH_ACC") != NULL, "message: %s",
                  err.msg);
}
END_TEST

START_TEST(test_invalid)
{
    tl_ode_problem p;
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_error err;
    reset();
    p = decay(10.0, &R);
    p.tmax = 0.0;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "tmax"));
    p = decay(10.0, &R);
    p.n = 0;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_EINVAL);
    p = decay(10.0, &R);
    o.rtol = -1;
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "rtol"));
    o = opts_for(TL_ODE_RK4, 0.0);
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "rk4_step"));
    o = opts_for(TL_ODE_RK4, 1e-12);
    ck_assert_int_eq(tl_ode_solve(&p, &o, NULL, &err), TL_EINVAL);
    ck_assert_int_eq(tl_ode_solve(NULL, NULL, NULL, &err), TL_EINVAL);
    ck_assert_int_eq(R.n, 0);
}
END_TEST

/* NULL opts mean the defaults; NULL sample and report are allowed. */
START_TEST(test_null_opts)
{
    tl_ode_problem p;
    tl_ode_report rep;
    reset();
    p = decay(2.0, NULL);
    p.sample = NULL;
    ck_assert_int_eq(tl_ode_solve(&p, NULL, &rep, NULL), TL_OK);
    TL_ASSERT_NEAR(rep.y_end[0], exp(-K * 2.0), 1e-9);
}
END_TEST

/* ---- backward integration, dense output ---- */

static int decreasing(const rec *r)
{
    for (int i = 1; i < r->n; i++)
        if (!(r->t[i] < r->t[i - 1]))
            return 0;
    return 1;
}

/* y' = -K y from t0 = 10 s back to 0: y(t) = y(10) exp(-K (t - 10)), with
 * y(10) = 1 (so that the absolute tolerance plays no part); the samples
 * at 10 - k out_step, in decreasing t, each on the exact curve. */
static void check_backward_decay(tl_ode_method m, double tol)
{
    const double y10[2] = {1.0, 1.0};
    tl_ode_problem p = {.n = 2, .t0 = 10.0, .tmax = 0.0, .y0 = y10, .rhs = rhs_decay,
                        .sample = rec_sample, .sample_ctx = &R};
    tl_ode_opts o = opts_for(m, 0.01);
    tl_ode_report rep;
    tl_error err;
    reset();
    o.out_step = 0.5;
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(R.n, 21);
    ck_assert(decreasing(&R));
    for (int i = 0; i < R.n; i++) {
        TL_ASSERT_NEAR(R.t[i], 10.0 - 0.5 * i, 1e-12);
        TL_ASSERT_NEAR(R.y0[i] / exp(-K * (R.t[i] - 10.0)), 1.0, tol);
        TL_ASSERT_NEAR(R.y1[i] / exp(-2.0 * K * (R.t[i] - 10.0)), 1.0, tol);
    }
    TL_ASSERT_NEAR(rep.t_end, 0.0, 0);
    TL_ASSERT_NEAR(rep.y_end[0] / exp(10.0 * K), 1.0, tol);
    ck_assert_int_eq(rep.stop_event, -1);
}

/* CVODE to its tolerances (1e-10 relative a step, summed over the
 * steps of a solution growing by e^10 backwards: 1e-7); RK4 with
 * h = 0.01: the global error of RK4 on y' = a y is about T a^5 h^4 / 120
 * relative, 8e-10 for the second component (a = 2K = 1, T = 10 s). */
START_TEST(test_backward_decay)
{
    check_backward_decay(TL_ODE_CVODE, 1e-7);
    check_backward_decay(TL_ODE_RK4, 2e-9);
}
END_TEST

/* An event backwards: y grows as t decreases, so g = y - 1/2 rises in the
 * direction of integration (+1) and is met at t0 - ln 2 / K from 1/4. */
static void check_backward_event(tl_ode_method m)
{
    static const tl_event ev[] = {{"y doubles", g_half, +1, 1}};
    const double ystart[2] = {0.25, 0.25};
    tl_ode_problem p = {.n = 2, .t0 = 10.0, .tmax = 0.0, .y0 = ystart, .rhs = rhs_decay,
                        .events = ev, .nevents = 1, .sample = rec_sample, .sample_ctx = &R};
    tl_ode_opts o = opts_for(m, 0.1);
    tl_ode_report rep;
    tl_error err;
    reset();
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(rep.stop_event, 0);
    TL_ASSERT_NEAR(rep.t_end, 10.0 - log(2.0) / K, 1e-7);
    TL_ASSERT_NEAR(rep.y_end[0], 0.5, 1e-9);
    ck_assert_int_eq(R.ev[R.n - 1], 0);
}

START_TEST(test_backward_event)
{
    check_backward_event(TL_ODE_CVODE);
    check_backward_event(TL_ODE_RK4);
}
END_TEST

/* x'' = -w^2 x backwards over 10 periods: the energy v^2/2 + w^2 x^2/2
 * stays that of the start at every sample, x follows cos(w t), and the
 * end is the start (x(-10 P) = 1, v = 0). */
static void check_backward_energy(tl_ode_method m, double h, double tol)
{
    tl_ode_problem p = osc(-10 * PERIOD, &R);
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    tl_error err;
    double e0 = 0.5 * OMEGA * OMEGA;
    reset();
    o.out_step = 0.05;
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert(decreasing(&R));
    ck_assert_int_eq(R.n, 401);
    for (int i = 0; i < R.n; i++) {
        double e = 0.5 * R.y1[i] * R.y1[i] + 0.5 * OMEGA * OMEGA * R.y0[i] * R.y0[i];
        TL_ASSERT_NEAR(e / e0, 1.0, tol);
        TL_ASSERT_NEAR(R.y0[i], cos(OMEGA * R.t[i]), tol);
    }
    TL_ASSERT_NEAR(rep.t_end, -10 * PERIOD, 0);
    TL_ASSERT_NEAR(rep.y_end[0], 1.0, tol);
}

/* RK4, h = 1e-3: (w h)^4 T w / 120 ~ 1e-11 over 10 periods. */
START_TEST(test_backward_energy)
{
    check_backward_energy(TL_ODE_CVODE, 1.0, 1e-7);
    check_backward_energy(TL_ODE_RK4, 1e-3, 1e-9);
}
END_TEST

/* Forward over 3.3 periods, then backwards from the end state: back at
 * the start. */
static void check_round_trip(tl_ode_method m, double h, double tol)
{
    tl_ode_problem p = osc(3.3 * PERIOD, NULL);
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report fwd, back;
    tl_error err;
    p.sample = NULL;
    ck_assert_msg(tl_ode_solve(&p, &o, &fwd, &err) == TL_OK, "%s", err.msg);
    p.t0 = fwd.t_end;
    p.tmax = 0.0;
    p.y0 = fwd.y_end;
    ck_assert_msg(tl_ode_solve(&p, &o, &back, &err) == TL_OK, "%s", err.msg);
    TL_ASSERT_NEAR(back.t_end, 0.0, 0);
    TL_ASSERT_NEAR(back.y_end[0], Y_OSC[0], tol);
    TL_ASSERT_NEAR(back.y_end[1] / OMEGA, Y_OSC[1], tol);
}

START_TEST(test_round_trip)
{
    check_round_trip(TL_ODE_CVODE, 1.0, 1e-7);
    check_round_trip(TL_ODE_RK4, 1e-3, 1e-9);
}
END_TEST

/* Times between the steps: 997 points, off any grid of the runs. */
static void check_dense_exact(const tl_ode_dense *d, double t0, double t1, double tol)
{
    tl_error err;
    double y[2], worst = 0.0;
    for (int k = 0; k < 997; k++) {
        double t = t0 + (t1 - t0) * (0.5 + k) / 997.0;
        ck_assert_msg(tl_ode_dense_eval(d, t, y, &err) == TL_OK, "%s", err.msg);
        worst = fmax(worst, fabs(y[0] - cos(OMEGA * t)));
        worst = fmax(worst, fabs(y[1] / OMEGA + sin(OMEGA * t)));
    }
    ck_assert_msg(worst <= tol, "dense output off by %.3g (tol %.3g)", worst, tol);
    /* the ends are the ends */
    ck_assert_int_eq(tl_ode_dense_eval(d, t1, y, &err), TL_OK);
    TL_ASSERT_NEAR(y[0], cos(OMEGA * t1), tol);
    ck_assert_int_eq(tl_ode_dense_eval(d, t0, y, &err), TL_OK);
    TL_ASSERT_NEAR(y[0], cos(OMEGA * t0), tol);
}

/* The dense output against x = cos(w t) forwards and backwards; outside
 * the interval it refuses, naming it. Cubic Hermite between steps h errs
 * by at most h^4 max|y^(4)| / 384 besides the error of the steps: RK4
 * with h = 0.01 (w = pi), (pi 0.01)^4 / 384 ~ 3e-9, on RK4's own global
 * error (w h)^4 w T / 120 ~ 1.3e-7 over 2.5 periods; CVODE's steps at
 * rtol 1e-10 are shorter than 0.05 s, (pi 0.05)^4 / 384 ~ 2e-6. Asking
 * for it changes nothing of the integration. */
static void check_dense(tl_ode_method m, double h, double tol)
{
    tl_ode_dense d;
    tl_ode_problem p = osc(2.5 * PERIOD, NULL);
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report plain, rep;
    tl_error err;
    double y[2];
    tl_ode_dense_init(&d);
    p.sample = NULL;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &plain, &err), TL_OK);
    o.dense = &d;
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_uint_ge(d.count, 10);
    ck_assert(plain.y_end[0] == rep.y_end[0] && plain.y_end[1] == rep.y_end[1]);
    check_dense_exact(&d, 0.0, 2.5 * PERIOD, tol);
    ck_assert_int_eq(tl_ode_dense_eval(&d, 2.5 * PERIOD + 0.1, y, &err), TL_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.msg, "outside"));
    ck_assert_int_eq(tl_ode_dense_eval(&d, -0.1, y, &err), TL_EINVAL);
    /* backwards, from the exact state at 2.5 P */
    const double yend[2] = {cos(OMEGA * 2.5 * PERIOD), -OMEGA * sin(OMEGA * 2.5 * PERIOD)};
    p.t0 = 2.5 * PERIOD;
    p.tmax = 0.3;
    p.y0 = yend;
    ck_assert_msg(tl_ode_solve(&p, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert(d.t[0] == 2.5 * PERIOD && d.t[d.count - 1] <= 0.3);
    check_dense_exact(&d, 2.5 * PERIOD, 0.3, tol);
    tl_ode_dense_free(&d);
    ck_assert_uint_eq(d.count, 0);
}

START_TEST(test_dense_output)
{
    check_dense(TL_ODE_CVODE, 1.0, 2e-6);
    check_dense(TL_ODE_RK4, 0.01, 3e-7);
}
END_TEST

/* An adjoint-like use: lambda' = -x(t) integrated backwards from
 * lambda(T) = 0 on the stored forward solution x(t) = cos(w t) gives
 * lambda(0) = sin(w T) / w. */
typedef struct adj {
    const tl_ode_dense *fwd;
    int bad;
} adj;

static int rhs_adjoint(double t, const double *y, double *yd, void *user)
{
    adj *a = user;
    double x[2];
    (void)y;
    if (tl_ode_dense_eval(a->fwd, t, x, NULL) != TL_OK) {
        a->bad = 1;
        return -1;
    }
    yd[0] = -x[0];
    return 0;
}

static void check_adjoint(tl_ode_method m, double h, double tol)
{
    const double T = 0.8 * PERIOD;
    tl_ode_dense d;
    tl_ode_problem p = osc(T, NULL);
    tl_ode_opts o = opts_for(m, h);
    tl_ode_report rep;
    tl_error err;
    adj a = {.fwd = &d};
    const double zero[1] = {0.0};
    tl_ode_dense_init(&d);
    p.sample = NULL;
    o.dense = &d;
    ck_assert_msg(tl_ode_solve(&p, &o, NULL, &err) == TL_OK, "%s", err.msg);
    tl_ode_problem q = {.n = 1, .t0 = T, .tmax = 0.0, .y0 = zero, .rhs = rhs_adjoint,
                        .user = &a};
    o.dense = NULL;
    ck_assert_msg(tl_ode_solve(&q, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert(!a.bad);
    TL_ASSERT_NEAR(rep.y_end[0], sin(OMEGA * T) / OMEGA, tol);
    tl_ode_dense_free(&d);
}

START_TEST(test_adjoint_on_dense)
{
    check_adjoint(TL_ODE_CVODE, 1.0, 1e-6);
    check_adjoint(TL_ODE_RK4, 0.01, 1e-8);
}
END_TEST

/* A cancel is seen at once, not at the next 1% of a long run: the first
 * report comes within 256 right-hand sides (PROGRESS_EVERY_RHS). */
static void check_cancel_at_once(tl_ode_method m)
{
    prog pr = {.stop_at = 1, .monotone = 1};
    tl_ode_problem p = osc(1e4 * PERIOD, NULL);
    tl_ode_opts o = opts_for(m, 1e-4);
    tl_ode_report rep;
    tl_error err;
    p.sample = NULL;
    o.progress = progress_cb;
    o.progress_ctx = &pr;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, &err), TL_ECANCEL);
    ck_assert_int_eq(pr.calls, 1);
    ck_assert_msg(rep.nrhs <= 260, "%ld right-hand sides before the cancel", rep.nrhs);
    ck_assert_ptr_nonnull(strstr(err.msg, "progress"));
}

START_TEST(test_cancel_at_once)
{
    check_cancel_at_once(TL_ODE_CVODE);
    check_cancel_at_once(TL_ODE_RK4);
}
END_TEST

/* The CVODE contract again, with the fixed-point iteration: the same
 * analytic solutions, events, samples, progress and failures. */
START_TEST(test_cvode_functional)
{
    g_functional = 1;
    /* the oscillator over 10 periods at rtol 1e-10: 5e-7 of energy lost
     * (Newton: below 1e-7); the labs choose it by their own reference */
    check_osc(TL_ODE_CVODE, 1.0, 1e-6, 1e-6);
    check_half_event(TL_ODE_CVODE, 1.0);
    check_cos_zero(TL_ODE_CVODE, 1.0);
    check_nonterminal(TL_ODE_CVODE, 1.0, 0);
    check_nonterminal(TL_ODE_CVODE, 1.0, +1);
    check_nonterminal(TL_ODE_CVODE, 1.0, -1);
    check_no_event_at_t0(TL_ODE_CVODE, 1.0);
    check_sampling(TL_ODE_CVODE, 1.0, 2.7);
    check_sampling(TL_ODE_CVODE, 1.0, 2.75);
    check_coincident(TL_ODE_CVODE, 1.0, 0);
    check_coincident(TL_ODE_CVODE, 1.0, 1);
    check_simultaneous(TL_ODE_CVODE, 1.0);
    check_progress(TL_ODE_CVODE, 1.0);
    check_progress_cancel(TL_ODE_CVODE);
    check_rhs_fails(TL_ODE_CVODE, rhs_fail);
    check_rhs_fails(TL_ODE_CVODE, rhs_nan);
    check_backward_decay(TL_ODE_CVODE, 1e-7); /* Newton: 1e-8 */
    check_backward_event(TL_ODE_CVODE);
}
END_TEST

/* y' = max(0, t - 1): a kink at t = 1, y(t) = (t - 1)^2/2 after it; y1 = 0. */
static int rhs_kink(double t, const double *y, double *yd, void *u)
{
    (void)y, (void)u;
    yd[0] = t > 1.0 ? t - 1.0 : 0.0;
    yd[1] = 0.0; /* a second component: the recorder keeps two */
    return 0;
}

static double g_t1(double t, const double *y, void *u)
{
    (void)y, (void)u;
    return t - 1.0;
}

/* An event marked as a kink (opts.restart) restarts CVODE there: the run
 * goes on through the samples after it, the event reported once, and the
 * solution is the exact (t - 1)^2/2 to the tolerance. */
START_TEST(test_cvode_restart_at_kink)
{
    static const double y0[2] = {0.0, 0.0};
    const tl_event ev = {.name = "kink", .g = g_t1, .direction = 0, .terminal = 0};
    tl_ode_problem p = {.n = 2, .t0 = 0.0, .tmax = 5.0, .y0 = y0, .rhs = rhs_kink,
                        .events = &ev, .nevents = 1, .sample = rec_sample};
    tl_ode_opts o = opts_for(TL_ODE_CVODE, 1.0);
    tl_ode_report rep;
    int nev = 0;
    reset();
    p.sample_ctx = &R;
    o.functional = 1;
    o.restart = 1u;
    o.out_step = 0.5;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    ck_assert_int_eq(tl_ode_solve(&p, &o, &rep, NULL), TL_OK);
    check_time_order(&R);
    for (int k = 0; k < R.n; k++) {
        double t = R.t[k], want = t > 1.0 ? 0.5 * (t - 1.0) * (t - 1.0) : 0.0;
        nev += R.ev[k] == 0;
        TL_ASSERT_NEAR(R.y0[k], want, 1e-8);
    }
    ck_assert_int_eq(nev, 1);
    ck_assert_int_eq(R.n, 11); /* 0, 0.5, ..., 5 with the event at t = 1 merged */
    TL_ASSERT_NEAR(rep.t_end, 5.0, 0.0);
    TL_ASSERT_NEAR(rep.y_end[0], 8.0, 1e-8);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ode");
    TCase *c = tcase_create("core");
    tcase_set_timeout(c, 60);
    tcase_add_test(c, test_defaults);
    tcase_add_test(c, test_cvode_functional);
    tcase_add_test(c, test_cvode_restart_at_kink);
    tcase_add_test(c, test_cvode_decay);
    tcase_add_test(c, test_cvode_atol_vector);
    tcase_add_test(c, test_rk4_decay_is_rk4);
    tcase_add_test(c, test_rk4_order);
    tcase_add_test(c, test_cvode_oscillator);
    tcase_add_test(c, test_rk4_oscillator);
    tcase_add_test(c, test_cvode_event_half);
    tcase_add_test(c, test_rk4_event_half);
    tcase_add_test(c, test_cvode_event_cos_zero);
    tcase_add_test(c, test_rk4_event_cos_zero);
    tcase_add_test(c, test_cvode_nonterminal);
    tcase_add_test(c, test_cvode_direction);
    tcase_add_test(c, test_rk4_nonterminal);
    tcase_add_test(c, test_rk4_direction);
    tcase_add_test(c, test_cvode_no_event_at_t0);
    tcase_add_test(c, test_rk4_no_event_at_t0);
    tcase_add_test(c, test_cvode_sampling);
    tcase_add_test(c, test_rk4_sampling);
    tcase_add_test(c, test_cvode_coincident);
    tcase_add_test(c, test_rk4_coincident);
    tcase_add_test(c, test_near_coincident);
    tcase_add_test(c, test_cvode_max_step);
    tcase_add_test(c, test_simultaneous);
    tcase_add_test(c, test_progress);
    tcase_add_test(c, test_progress_cancel);
    tcase_add_test(c, test_sample_cancel);
    tcase_add_test(c, test_cvode_rhs_fails);
    tcase_add_test(c, test_rk4_rhs_fails);
    tcase_add_test(c, test_cvode_too_much_work);
    tcase_add_test(c, test_cvode_too_much_accuracy);
    tcase_add_test(c, test_invalid);
    tcase_add_test(c, test_null_opts);
    tcase_add_test(c, test_backward_decay);
    tcase_add_test(c, test_backward_event);
    tcase_add_test(c, test_backward_energy);
    tcase_add_test(c, test_round_trip);
    tcase_add_test(c, test_dense_output);
    tcase_add_test(c, test_adjoint_on_dense);
    tcase_add_test(c, test_cancel_at_once);
    suite_add_tcase(s, c);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
