/* ascent (LAB 1, sections 1.5-1.6) against independent truth:
 *   - the lab's design formulas (t_k1 = I (1 - mu_k1)/(n01 g0), V*) and the
 *     seed inventory's derived table, recomputed here from the book's
 *     variant table (typed in below from the book, L795-L816);
 *   - the end state re-derived here from x, y, V_x, V_y of the last row
 *     ((1.53), (1.55), (1.67)), not taken from the problem's summary;
 *   - Tsiolkovsky's formulas (1.70), (1.76) and the closed-form altitude of
 *     a vertical flight in constant gravity;
 *   - the velocity losses (1.71)-(1.74) integrated here by quadrature from
 *     the time histories with the test's own atmosphere and gravity, and
 *     stage 2 without gravity integrated here as a quadrature of
 *     P cos(vartheta)/m, P sin(vartheta)/m (no ODE solver).
 */
#include "check_tap.h"

#include <stdlib.h>
#include <string.h>

#include "io/variants.h"
#include "models/ascent_model.h"
#include "optim/targeting.h"
#include "problem.h"
#include "problem_test.h"

/* Independent constants, as printed in the book (L433, L439, L435, L851). */
#define G0 9.81
#define MU 3.986e14
#define RE 6371e3
#define RHO0 1.225
#define HN 7100.0
#define DEG (3.14159265358979323846 / 180.0)

/* The book's table (L796-L816): n01, m01 [t], I1, mu_k1, lambda, n02, I2,
 * h [km], S [m^2]. */
static const double book[20][9] = {
    {1.4, 300, 4500, 0.35, 0.26, 1.1, 3500, 200, 10},
    {1.5, 500, 4500, 0.35, 0.26, 1, 4500, 220, 12},
    {1.6, 100, 3500, 0.3, 0.22, 0.9, 3500, 250, 8},
    {1.7, 150, 3500, 0.27, 0.2, 0.8, 3500, 220, 8},
    {1.8, 600, 3300, 0.27, 0.2, 1.0, 3600, 200, 12},
    {1.4, 300, 4500, 0.35, 0.26, 1, 3500, 220, 10},
    {1.5, 500, 4500, 0.35, 0.26, 0.9, 4500, 270, 12},
    {1.6, 150, 3300, 0.25, 0.19, 0.8, 3400, 250, 8},
    {1.7, 300, 3300, 0.3, 0.22, 0.7, 3400, 200, 9},
    {1.8, 200, 4300, 0.3, 0.21, 1.1, 3400, 230, 8},
    {1.4, 250, 3400, 0.26, 0.2, 0.7, 4500, 270, 10},
    {1.3, 100, 3300, 0.3, 0.23, 0.8, 3400, 220, 8},
    {1.6, 300, 4200, 0.35, 0.26, 0.9, 3500, 220, 10},
    {1.7, 500, 4500, 0.3, 0.22, 1, 3500, 200, 12},
    {1.8, 400, 4200, 0.3, 0.22, 0.9, 4300, 270, 12},
    {1.3, 350, 3000, 0.35, 0.26, 0.7, 4600, 270, 10},
    {1.5, 200, 3300, 0.3, 0.22, 1.1, 3600, 250, 8},
    {1.6, 150, 4200, 0.37, 0.28, 0.7, 3700, 230, 9},
    {1.7, 100, 4300, 0.25, 0.19, 0.9, 3500, 250, 9},
    {1.8, 150, 4500, 0.3, 0.22, 0.6, 3200, 260, 10},
};
static const char *const book_names[9] = {"n01", "m01", "isp1", "muk1", "lambda",
                                          "n02", "isp2", "h",    "s"};

/* The seed inventory's derived table (computed there by hand from the
 * table): t_k1 [s] and V* [m/s] for variants 1, 5, 12, 19. */
static const struct {
    int v;
    double tk1, vstar, p1_kn, ideal1;
} derived[] = {
    {1, 213.0, 7788.5, 4120.2, 4724.2},
    {5, 136.4, 7788.5, 10594.8, 4320.8},
    {12, 181.1, 7776.7, 1275.3, 3973.1},
    {19, 193.4, 7759.0, 1667.7, 5961.1},
};

static const tl_problem *asc(void)
{
    return pt_problem("ascent");
}

static void set(double *v, const char *name, double x)
{
    pt_set(asc(), v, name, x);
}

/* A choice parameter set by its option's name, as the CLI takes it. */
static void set_option(double *v, const char *name, const char *option)
{
    int k = tl_param_find(asc()->params, asc()->nparams, name);
    ck_assert_msg(k >= 0, "no parameter %s", name);
    const tl_choice *c = tl_param_option_parse(&asc()->params[k], option);
    ck_assert_msg(c != NULL, "%s has no option %s", name, option);
    v[k] = c->value;
}

static double get(const double *v, const char *name)
{
    return pt_get(asc(), v, name);
}

/* Schema defaults, then the book's row of variant n (1-based). */
static void variant(double *v, int n)
{
    pt_defaults(asc(), v);
    for (int k = 0; k < 9; k++)
        set(v, book_names[k], book[n - 1][k]);
}

static void run_ok(const double *v, tl_method m, tl_result *r)
{
    pt_run_ok(asc(), v, m == TL_METHOD_BOOK ? "book" : "accurate", r);
}

static double sval(const tl_result *r, const char *name)
{
    return pt_out(r, name);
}

static const tl_series *traj(const tl_result *r)
{
    const tl_series *s = tl_result_series(r, "ascent");
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_gt(s->nrows, 10);
    return s;
}

static double col(const tl_series *s, size_t row, const char *name)
{
    int c = tl_series_col(s, name);
    ck_assert_msg(c >= 0, "no column %s", name);
    return tl_series_get(s, row, (size_t)c);
}

/* Index of the last row of stage 1. */
static size_t last_stage1(const tl_series *s)
{
    size_t k = 0;
    for (size_t r = 0; r < s->nrows; r++)
        if (col(s, r, "stage") == 1)
            k = r;
    return k;
}

/* The end state re-derived from the launch-frame coordinates of a row:
 * h (1.53), beta (1.55), theta (1.67), theta_m = theta + beta. */
typedef struct endstate {
    double V, h, theta_m;
} endstate;

static endstate end_of(const tl_series *s, size_t r)
{
    double x = col(s, r, "x"), y = col(s, r, "y"), vx = col(s, r, "Vx"), vy = col(s, r, "Vy");
    endstate e;
    e.V = hypot(vx, vy);
    e.h = sqrt((RE + y) * (RE + y) + x * x) - RE;
    e.theta_m = atan2(vy, vx) + atan2(x, RE + y);
    return e;
}

static double vstar(double h_km)
{
    return sqrt(MU / (RE + h_km * 1e3));
}

/* --------------------------------------------------------------------- */

START_TEST(design_values_and_burn_time)
{
    int n = derived[_i].v;
    double v[TL_MAX_PARAMS];
    variant(v, n);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const double *b = book[n - 1];
    double tk1 = b[2] * (1 - b[3]) / (b[0] * G0); /* L830 */
    TL_ASSERT_NEAR(sval(&r, "t_k1"), tk1, 1e-9 * tk1);
    TL_ASSERT_NEAR(sval(&r, "t_k1"), derived[_i].tk1, 0.05);
    TL_ASSERT_NEAR(sval(&r, "V_star"), vstar(b[7]), 1e-6);
    TL_ASSERT_NEAR(sval(&r, "V_star"), derived[_i].vstar, 0.05);
    TL_ASSERT_NEAR(sval(&r, "P1") / 1e3, derived[_i].p1_kn, 0.05);
    TL_ASSERT_NEAR(sval(&r, "m02"), b[4] * b[1] * 1e3, 1e-6);
    TL_ASSERT_NEAR(sval(&r, "ideal1"), derived[_i].ideal1, 0.05);
    /* the time histories: stage 1 ends at t_k1 with m = mu_k1 m01, stage 2
     * starts there with m02 = lambda m01 */
    const tl_series *s = traj(&r);
    size_t k = last_stage1(s);
    TL_ASSERT_NEAR(col(s, k, "t"), tk1, 1e-9 * tk1);
    TL_ASSERT_NEAR(col(s, k, "m"), b[3] * b[1] * 1e3, 1e-6);
    TL_ASSERT_NEAR(col(s, k + 1, "t"), tk1, 1e-9 * tk1);
    TL_ASSERT_NEAR(col(s, k + 1, "m"), b[4] * b[1] * 1e3, 1e-6);
    ck_assert(col(s, k + 1, "stage") == 2);
    tl_result_free(&r);
}
END_TEST

START_TEST(pitch_programs_as_printed)
{
    /* (1.62) on stage 1 and (1.66) on stage 2, evaluated here */
    double v[TL_MAX_PARAMS];
    variant(v, 7);
    set(v, "step", 0.5);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    double tk1 = sval(&r, "t_k1"), t1 = 8, thk1 = 15 * DEG;
    double dth = sval(&r, "dtheta"), rate = sval(&r, "rate2");
    for (size_t k = 0; k < s->nrows; k++) {
        double t = col(s, k, "t"), want;
        if (col(s, k, "stage") == 1)
            want = t < t1 ? 90 * DEG
                          : (90 * DEG - thk1) * (tk1 - t) * (tk1 - t) / ((tk1 - t1) * (tk1 - t1)) +
                                thk1;
        else
            want = thk1 + dth - rate * (t - tk1);
        TL_ASSERT_NEAR(col(s, k, "pitch"), want, 1e-12);
        if (col(s, k, "stage") == 1) /* gravity turn: theta = vartheta (alpha = 0) */
            TL_ASSERT_NEAR(col(s, k, "theta"), want, 1e-12);
    }
    tl_result_free(&r);
}
END_TEST

START_TEST(cutoff_at_vstar)
{
    /* for several variants, both methods, targeted and manual: V = V* at
     * the end to 0.01 m/s, from V_x, V_y of the last row */
    static const int vs[] = {1, 4, 10, 14, 20};
    int n = vs[_i / 3], mode = _i % 3;
    double v[TL_MAX_PARAMS];
    variant(v, n);
    if (mode == 2) {
        set(v, "target", 0);
        set(v, "dtheta", 0.2);
        set(v, "rate2", 0.002);
    }
    tl_result r;
    run_ok(v, mode == 1 ? TL_METHOD_BOOK : TL_METHOD_ACCURATE, &r);
    ck_assert_str_eq(tl_result_find(&r, "end")->text, "V = V* (1.59)");
    const tl_series *s = traj(&r);
    endstate e = end_of(s, s->nrows - 1);
    TL_ASSERT_NEAR(e.V, vstar(book[n - 1][7]), 0.01);
    TL_ASSERT_NEAR(col(s, s->nrows - 1, "t"), sval(&r, "t_k2"), 1e-9);
    /* the event is the first crossing: every earlier sample is below V* */
    for (size_t k = 0; k + 1 < s->nrows; k++)
        ck_assert(end_of(s, k).V < vstar(book[n - 1][7]));
    tl_result_free(&r);
}
END_TEST

/* Variant 16 has no pitch program of the form (1.66) that reaches its
 * orbit (see the report): every other variant must be hit. */
START_TEST(targeting_all_variants)
{
    int n = _i + 1;
    double v[TL_MAX_PARAMS];
    variant(v, n);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    endstate e = end_of(s, s->nrows - 1);
    double hstar = book[n - 1][7] * 1e3;
    int hit = sval(&r, "hit") != 0;
    const char *tg = tl_result_find(&r, "targeting")->text;
    if (hit) {
        /* a reported hit is a hit, by the independent end state */
        TL_ASSERT_NEAR(e.h, hstar, 10.0);
        TL_ASSERT_NEAR(e.theta_m / DEG, 0.0, 0.001);
        TL_ASSERT_NEAR(e.V, vstar(book[n - 1][7]), 0.01);
        ck_assert_msg(strncmp(tg, "converged", 9) == 0, "%s", tg);
        ck_assert(sval(&r, "in_lab_tol") != 0);
        ck_assert_uint_ge(r.history->nrows, 1);
    } else {
        /* a miss is never reported as a hit, and says why */
        ck_assert(fabs(e.h - hstar) > 10.0 || fabs(e.theta_m / DEG) > 0.001);
        ck_assert_msg(strncmp(tg, "not reached", 11) == 0, "%s", tg);
        ck_assert_msg(strstr(r.message, "NOT reached") != NULL, "%s", r.message);
        TL_ASSERT_NEAR(sval(&r, "dh"), e.h - hstar, 1e-3);
    }
    ck_assert_msg(hit == (n != 16), "variant %d: hit = %d (%s)", n, hit, r.message);
    tl_result_free(&r);
}
END_TEST

START_TEST(book_method_agrees_and_hits)
{
    static const int vs[] = {2, 8, 15};
    int n = vs[_i];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    tl_result a, b;
    run_ok(v, TL_METHOD_ACCURATE, &a);
    run_ok(v, TL_METHOD_BOOK, &b);
    const tl_series *s = traj(&b);
    endstate e = end_of(s, s->nrows - 1);
    TL_ASSERT_NEAR(e.h, book[n - 1][7] * 1e3, 10.0);
    TL_ASSERT_NEAR(e.theta_m / DEG, 0.0, 0.001);
    /* RK4 with dt = 0.1 s solves the same problem: the same program */
    TL_ASSERT_NEAR(sval(&b, "dtheta"), sval(&a, "dtheta"), 1e-5);
    TL_ASSERT_NEAR(sval(&b, "rate2"), sval(&a, "rate2"), 1e-7);
    tl_result_free(&a);
    tl_result_free(&b);
}
END_TEST

/* Trapezoid rule over the rows of one stage of f(row). */
typedef double (*row_fn)(const tl_series *s, size_t r, const double *par);

static double integrate(const tl_series *s, int stage, row_fn f, const double *par)
{
    double sum = 0;
    for (size_t r = 1; r < s->nrows; r++) {
        if (col(s, r, "stage") != stage || col(s, r - 1, "stage") != stage)
            continue;
        double dt = col(s, r, "t") - col(s, r - 1, "t");
        sum += 0.5 * dt * (f(s, r, par) + f(s, r - 1, par));
    }
    return sum;
}

/* (1.73) g sin theta_m with (1.54) */
static double f_grav(const tl_series *s, size_t r, const double *par)
{
    (void)par;
    double x = col(s, r, "x"), y = col(s, r, "y");
    double h = sqrt((RE + y) * (RE + y) + x * x) - RE, g = G0 * pow(RE / (RE + h), 2);
    double theta = col(s, r, "stage") == 1 ? col(s, r, "theta")
                                           : atan2(col(s, r, "Vy"), col(s, r, "Vx"));
    return g * sin(theta + atan2(x, RE + y));
}

/* (1.74) X/m, X = C_x rho V^2/2 S with (1.64); par = {C_x, S} */
static double f_drag(const tl_series *s, size_t r, const double *par)
{
    double h = col(s, r, "h"), V = col(s, r, "V");
    return par[0] * RHO0 * exp(-h / HN) * V * V / 2 * par[1] / col(s, r, "m");
}

/* (1.71) P/m (1 - cos(vartheta - theta)), vartheta by (1.66);
 * par = {P2, thk1, dtheta, rate2, t_k1} */
static double f_steer(const tl_series *s, size_t r, const double *par)
{
    double t = col(s, r, "t");
    double pitch = par[1] + par[2] - par[3] * (t - par[4]);
    double theta = atan2(col(s, r, "Vy"), col(s, r, "Vx"));
    return par[0] / col(s, r, "m") * (1 - cos(pitch - theta));
}

/* (1.72) P_vac rbar (p/p0)/m, p/p0 = exp(-h/h_n); par = {P_vac, rbar} */
static double f_press(const tl_series *s, size_t r, const double *par)
{
    return par[0] * par[1] * exp(-col(s, r, "h") / HN) / col(s, r, "m");
}

START_TEST(loss_identity_and_quadratures)
{
    static const int vs[] = {1, 6, 11, 17};
    int n = vs[_i];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    set(v, "step", 0.05);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    const double *b = book[n - 1];
    double m01 = b[1] * 1e3, m02 = b[4] * m01, mk2 = col(s, s->nrows - 1, "m");
    double ideal = b[2] * log(1 / b[3]) + b[6] * log(m02 / mk2); /* (1.70) */
    double losses = sval(&r, "grav1") + sval(&r, "drag1") + sval(&r, "press1") +
                    sval(&r, "grav2") + sval(&r, "steer2");
    endstate e = end_of(s, s->nrows - 1);
    TL_ASSERT_NEAR(ideal - losses, e.V, 1.0); /* (1.69) */
    TL_ASSERT_NEAR(sval(&r, "ideal"), ideal, 1e-6);
    /* each loss integrated here from the time histories */
    double drag_par[2] = {1.0, b[8]};
    double steer_par[5] = {b[5] * G0 * m02, 15 * DEG, sval(&r, "dtheta"), sval(&r, "rate2"),
                           sval(&r, "t_k1")};
    TL_ASSERT_NEAR(integrate(s, 1, f_grav, NULL), sval(&r, "grav1"), 0.5);
    TL_ASSERT_NEAR(integrate(s, 2, f_grav, NULL), sval(&r, "grav2"), 0.5);
    TL_ASSERT_NEAR(integrate(s, 1, f_drag, drag_par), sval(&r, "drag1"), 0.5);
    TL_ASSERT_NEAR(integrate(s, 2, f_steer, steer_par), sval(&r, "steer2"), 0.5);
    ck_assert(sval(&r, "press1") == 0.0); /* constant thrust in the lab */
    /* the loss table repeats the summary, per stage and in total */
    const tl_series *ls = tl_result_series(&r, "losses");
    ck_assert_ptr_nonnull(ls);
    ck_assert_uint_eq(ls->nrows, 3);
    TL_ASSERT_NEAR(col(ls, 2, "ideal"), ideal, 1e-6);
    TL_ASSERT_NEAR(col(ls, 2, "losses"), losses, 1e-6);
    TL_ASSERT_NEAR(col(ls, 2, "dv"), e.V, 0.01);
    TL_ASSERT_NEAR(col(ls, 0, "dv") + col(ls, 1, "dv"), e.V, 0.01);
    for (size_t k = 0; k < 3; k++)
        TL_ASSERT_NEAR(col(ls, k, "resid"), 0.0, 1.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(thrust_altitude_loss)
{
    /* with an engine altitude coefficient (1.16): the thrust-altitude loss
     * (1.72) by quadrature, and the identity still holds */
    double v[TL_MAX_PARAMS];
    variant(v, 5);
    set(v, "rbar", 0.1);
    set(v, "step", 0.05);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    double par[2] = {1.8 * G0 * 600e3, 0.1};
    TL_ASSERT_NEAR(integrate(s, 1, f_press, par), sval(&r, "press1"), 0.5);
    ck_assert(sval(&r, "press1") > 10.0);
    size_t k = last_stage1(s);
    double ideal1 = 3300 * log(1 / 0.27);
    TL_ASSERT_NEAR(ideal1 - sval(&r, "grav1") - sval(&r, "drag1") - sval(&r, "press1"),
                   col(s, k, "V"), 1.0);
    tl_result_free(&r);
}
END_TEST

START_TEST(stage1_without_drag_and_gravity_is_tsiolkovsky)
{
    /* thrust along the velocity, no drag, no gravity: V_k1 = I ln(1/mu_k1)
     * (1.70) to 0.1 m/s */
    static const int vs[] = {1, 3, 9, 19};
    int n = vs[_i / 2];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    set_option(v, "gmodel", "off");
    set(v, "cx", 0);
    set(v, "target", 0);
    tl_result r;
    run_ok(v, _i % 2 ? TL_METHOD_BOOK : TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    double want = book[n - 1][2] * log(1 / book[n - 1][3]);
    TL_ASSERT_NEAR(col(s, last_stage1(s), "V"), want, 0.1);
    tl_result_free(&r);
}
END_TEST

/* Simpson's rule for int_a^b f(t) dt with 2n intervals. */
static double simpson(double (*f)(double, const double *), const double *par, double a,
                      double b, int n)
{
    double h = (b - a) / (2 * n), sum = f(a, par) + f(b, par);
    for (int k = 1; k < 2 * n; k++)
        sum += (k % 2 ? 4 : 2) * f(a + k * h, par);
    return sum * h / 3;
}

/* P cos(vartheta)/m and P sin(vartheta)/m of stage 2 without gravity;
 * par = {P2, m02, mdot2, t_k1, vartheta_02, rate2} */
static double ax2(double t, const double *p)
{
    return p[0] * cos(p[4] - p[5] * (t - p[3])) / (p[1] - p[2] * (t - p[3]));
}

static double ay2(double t, const double *p)
{
    return p[0] * sin(p[4] - p[5] * (t - p[3])) / (p[1] - p[2] * (t - p[3]));
}

START_TEST(stage2_without_gravity_is_ideal_minus_steering)
{
    static const int vs[] = {2, 13, 18};
    int n = vs[_i];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    set_option(v, "gmodel", "off");
    set(v, "target", 0);
    set(v, "dtheta", 0.3);
    set(v, "rate2", 0.003);
    set(v, "step", 0.05);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    const double *b = book[n - 1];
    size_t k1 = last_stage1(s), ke = s->nrows - 1;
    double m02 = b[4] * b[1] * 1e3, P2 = b[5] * G0 * m02, mdot2 = P2 / b[6];
    double tk1 = col(s, k1, "t"), tk2 = col(s, ke, "t");
    double ideal2 = b[6] * log(m02 / col(s, ke, "m"));
    /* the velocity components by quadrature, no ODE solver */
    double par[6] = {P2, m02, mdot2, tk1, 15 * DEG + 0.3, 0.003};
    double vx = col(s, k1, "Vx") + simpson(ax2, par, tk1, tk2, 20000);
    double vy = col(s, k1, "Vy") + simpson(ay2, par, tk1, tk2, 20000);
    TL_ASSERT_NEAR(col(s, ke, "Vx"), vx, 0.01);
    TL_ASSERT_NEAR(col(s, ke, "Vy"), vy, 0.01);
    /* gain = ideal velocity (1.70) - steering loss (1.71) */
    double steer_par[5] = {P2, 15 * DEG, 0.3, 0.003, tk1};
    double steer = integrate(s, 2, f_steer, steer_par);
    double gain = end_of(s, ke).V - col(s, k1, "V");
    TL_ASSERT_NEAR(gain, ideal2 - steer, 0.1);
    TL_ASSERT_NEAR(sval(&r, "steer2"), steer, 0.1);
    TL_ASSERT_NEAR(sval(&r, "grav2"), 0.0, 1e-12);
    tl_result_free(&r);
}
END_TEST

START_TEST(vertical_flight_constant_gravity_is_second_formula)
{
    /* theta_k1 = 90 deg: vertical; flat field g = g0; no drag:
     * V_k1 = I ln(1/mu_k1) - g0 t_k1 (1.76) to 0.1 m/s, and the height
     * h = (I/mdot)(m0 - m - m ln(m0/m)) - g0 t^2/2 */
    static const int vs[] = {5, 12, 16};
    int n = vs[_i / 2];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    set_option(v, "gmodel", "flat");
    set(v, "cx", 0);
    set(v, "theta_k1", 90);
    set(v, "target", 0);
    tl_result r;
    run_ok(v, _i % 2 ? TL_METHOD_BOOK : TL_METHOD_ACCURATE, &r);
    const tl_series *s = traj(&r);
    const double *b = book[n - 1];
    double I = b[2], m0 = b[1] * 1e3, mk = b[3] * m0, tk = I * (1 - b[3]) / (b[0] * G0);
    double mdot = (m0 - mk) / tk;
    size_t k = last_stage1(s);
    TL_ASSERT_NEAR(col(s, k, "V"), I * log(m0 / mk) - G0 * tk, 0.1);
    TL_ASSERT_NEAR(col(s, k, "h"), I / mdot * (m0 - mk - mk * log(m0 / mk)) - G0 * tk * tk / 2,
                   1.0);
    TL_ASSERT_NEAR(col(s, k, "x"), 0.0, 1e-6);
    tl_result_free(&r);
}
END_TEST

START_TEST(manual_mode_reports_misses_against_the_lab_tolerances)
{
    double v[TL_MAX_PARAMS];
    variant(v, 1);
    set(v, "target", 0);
    set(v, "dtheta", 0.25);
    set(v, "rate2", 0.002);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    TL_ASSERT_NEAR(sval(&r, "dtheta"), 0.25, 0);
    TL_ASSERT_NEAR(sval(&r, "rate2"), 0.002, 0);
    ck_assert_ptr_null(r.history);
    const tl_series *s = traj(&r);
    endstate e = end_of(s, s->nrows - 1);
    double dh = e.h - 200e3;
    TL_ASSERT_NEAR(sval(&r, "dh"), dh, 1e-3);
    TL_ASSERT_NEAR(sval(&r, "theta_m_k2"), e.theta_m, 1e-9);
    int in_tol = fabs(dh) <= 5e3 && fabs(e.theta_m) <= 5 * DEG;
    ck_assert_int_eq(sval(&r, "in_lab_tol") != 0, in_tol);
    ck_assert(sval(&r, "hit") == 0); /* 0.25 rad is far from the solution */
    tl_result_free(&r);
}
END_TEST

START_TEST(falling_vehicle_is_reported)
{
    /* a stage-2 program that points down: the vehicle falls back */
    double v[TL_MAX_PARAMS];
    variant(v, 16);
    set(v, "target", 0);
    set(v, "dtheta", -0.5);
    set(v, "rate2", 0.01);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    ck_assert_str_eq(tl_result_find(&r, "end")->text,
                     "the vehicle fell back to h = 0 before V = V*");
    const tl_series *s = traj(&r);
    TL_ASSERT_NEAR(end_of(s, s->nrows - 1).h, 0.0, 1e-3);
    ck_assert(sval(&r, "hit") == 0 && sval(&r, "in_lab_tol") == 0);
    ck_assert_msg(strstr(r.message, "fell back") != NULL, "%s", r.message);
    tl_result_free(&r);
}
END_TEST

static void refused(double *v, const char *text)
{
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(asc(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, text) != NULL, "message \"%s\" lacks \"%s\"", r.message,
                  text);
    ck_assert_uint_eq(r.nseries, 0);
    tl_result_free(&r);
}

START_TEST(invalid_designs_are_refused)
{
    double v[TL_MAX_PARAMS];
    variant(v, 3);
    set(v, "lambda", 0.3); /* = muk1 */
    refused(v, "lambda = 0.3 must be less than muk1 = 0.3");
    set(v, "lambda", 0.4);
    refused(v, "heavier than the whole vehicle at the end of the stage 1 burn");
    variant(v, 3);
    set(v, "n01", 1.0);
    refused(v, "cannot leave the pad");
    set(v, "n01", 0.8);
    refused(v, "n01 = 0.8");
    variant(v, 3);
    set(v, "rbar", 0.5); /* 1.6 (1 - 0.5) = 0.8 at lift-off */
    refused(v, "cannot leave the pad");
    variant(v, 3);
    set(v, "t1", 200); /* t_k1 = 156 s */
    refused(v, "t1 = 200 s must be shorter than the stage 1 burn");
    variant(v, 3);
    set(v, "muk1", 1.0);
    refused(v, "muk1 = 1 is out of range");
    variant(v, 3);
    set(v, "target", 0.5); /* a switch is off (0) or on (1) */
    refused(v, "target = 0.5 is out of range: allowed off (0) or on (1)");
}
END_TEST

static int cancel_at(void *ctx, double f, long it, double fn)
{
    (void)f;
    (void)fn;
    return it >= *(long *)ctx;
}

START_TEST(targeting_can_be_cancelled)
{
    double v[TL_MAX_PARAMS];
    variant(v, 3);
    long at = 2;
    tl_run_opts o = {.method = TL_METHOD_ACCURATE, .progress = cancel_at, .progress_ctx = &at};
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(asc(), v, &o, &r), TL_ECANCEL);
    tl_result_free(&r);
}
END_TEST

START_TEST(csv_table_is_the_book_table)
{
    /* every row of share/variants/ascent.csv runs and equals the book */
    tl_variants vt;
    tl_error err;
    ck_assert_msg(tl_variants_load(getenv("TRAJLAB_DATA"), asc(), &vt, &err) == TL_OK, "%s",
                  err.msg);
    ck_assert_uint_eq(vt.count, 20);
    for (size_t n = 1; n <= 20; n++) {
        const double *row = tl_variant_row(&vt, n);
        for (int k = 0; k < 9; k++)
            TL_ASSERT_NEAR(get(row, book_names[k]), book[n - 1][k], 0);
    }
    tl_variants_free(&vt);
}
END_TEST

START_TEST(figures_name_existing_data)
{
    double v[TL_MAX_PARAMS];
    variant(v, 10);
    tl_result r;
    run_ok(v, TL_METHOD_ACCURATE, &r);
    const tl_problem *p = asc();
    ck_assert_uint_ge(p->nfigures, 6);
    int bars = 0;
    for (size_t f = 0; f < p->nfigures; f++) {
        const tl_figure_def *fd = &p->figures[f];
        bars += fd->kind == TL_FIG_BARS;
        for (size_t c = 0; c < fd->ncurves; c++) {
            const tl_series *s = tl_result_series(&r, fd->curves[c].series);
            ck_assert_msg(s != NULL, "%s: no series %s", fd->id, fd->curves[c].series);
            ck_assert_int_ge(tl_series_col(s, fd->curves[c].x), 0);
            ck_assert_int_ge(tl_series_col(s, fd->curves[c].y), 0);
        }
        for (size_t m = 0; m < fd->nmarks; m++) {
            const tl_fig_mark *mk = &fd->marks[m];
            ck_assert(mk->summary == NULL || tl_result_find(&r, mk->summary) != NULL);
            ck_assert(mk->y == NULL || tl_result_find(&r, mk->y) != NULL);
        }
        ck_assert(fd->threshold == NULL || tl_result_find(&r, fd->threshold) != NULL);
    }
    ck_assert_int_eq(bars, 2); /* ideal and gained; the four losses */
    tl_result_free(&r);
}
END_TEST

/* ---- parameter kinds ------------------------------------------------- */

static const tl_param_def *param(const char *name)
{
    int k = tl_param_find(asc()->params, asc()->nparams, name);
    ck_assert_msg(k >= 0, "no parameter %s", name);
    return &asc()->params[k];
}

START_TEST(gmodel_is_a_choice_keeping_the_old_numbers)
{
    /* the options' names stand for the numbers gmodel took before: old
     * sessions and variant files (1 central, 2 flat, 0 off) mean the same */
    const tl_param_def *g = param("gmodel");
    static const struct { const char *name, *number; double value; } opt[] = {
        {"central", "1", 1.0}, {"flat", "2", 2.0}, {"off", "0", 0.0}};
    ck_assert_int_eq(g->kind, TL_PK_CHOICE);
    ck_assert_uint_eq(g->noptions, 3);
    for (size_t i = 0; i < 3; i++) {
        const tl_choice *by_name = tl_param_option_parse(g, opt[i].name);
        ck_assert_ptr_nonnull(by_name);
        ck_assert_ptr_eq(by_name, tl_param_option_parse(g, opt[i].number));
        ck_assert(by_name->value == opt[i].value);
    }
    ck_assert(tl_param_option_of(g, g->def) == tl_param_option_parse(g, "central"));
    ck_assert_msg(strstr(g->label, "1:") == NULL && strstr(g->label, "0 off") == NULL,
                  "the options are no longer coded in the label: %s", g->label);
    const tl_param_def *t = param("target");
    ck_assert_int_eq(t->kind, TL_PK_SWITCH);
    ck_assert(t->def == 1.0); /* targeting on by default, as before */
    ck_assert_msg(strstr(t->label, "1:") == NULL && strstr(t->label, "0:") == NULL, "%s",
                  t->label);
}
END_TEST

START_TEST(gmodel_flat_is_the_old_gmodel_2)
{
    /* a run with gmodel = flat is the run with the old number 2, value for
     * value, and the flat field is g0 along -y: the gravity column is g0
     * everywhere (the central field's falls with height) */
    double a[TL_MAX_PARAMS], b[TL_MAX_PARAMS];
    variant(a, 12);
    variant(b, 12);
    set_option(a, "gmodel", "flat");
    set(b, "gmodel", 2);
    tl_result ra, rb;
    run_ok(a, TL_METHOD_ACCURATE, &ra);
    run_ok(b, TL_METHOD_ACCURATE, &rb);
    ck_assert_uint_eq(ra.nsummary, rb.nsummary);
    for (size_t k = 0; k < ra.nsummary; k++) {
        ck_assert_int_eq(ra.summary[k].set, rb.summary[k].set);
        if (ra.summary[k].set && ra.summary[k].kind != TL_VAL_TEXT)
            ck_assert_msg(ra.summary[k].value == rb.summary[k].value, "%s",
                          ra.summary[k].name);
    }
    const tl_series *s = traj(&ra);
    for (size_t r = 0; r < s->nrows; r++)
        TL_ASSERT_NEAR(col(s, r, "g"), G0, 0);
    tl_result_free(&ra);
    tl_result_free(&rb);
}
END_TEST

START_TEST(invalid_choice_is_refused_listing_the_options)
{
    double v[TL_MAX_PARAMS];
    variant(v, 3);
    ck_assert_ptr_null(tl_param_option_parse(param("gmodel"), "round"));
    ck_assert_ptr_null(tl_param_option_parse(param("gmodel"), "3"));
    set(v, "gmodel", 3);
    refused(v, "gmodel = 3 is not one of the options: central, flat, off");
    set(v, "gmodel", 1.5);
    refused(v, "central, flat, off");
}
END_TEST

/* ---- progress and cancel --------------------------------------------- */

typedef struct counter {
    long calls, stop_at;     /* answer 1 from call stop_at on (0: never) */
    long after;              /* calls after the first 1 */
    int bad_fraction;        /* a fraction outside [0, 1] and not -1 */
    double last_fraction;
    int backwards;           /* the fraction went down (target off only) */
    long max_iteration;
    double last_functional;
} counter;

static int count_progress(void *ctx, double fraction, long iteration, double functional)
{
    counter *c = ctx;
    c->calls++;
    if (c->stop_at && c->calls > c->stop_at)
        c->after++;
    if (!(fraction == -1.0 || (fraction >= 0.0 && fraction <= 1.0)))
        c->bad_fraction = 1;
    if (fraction < c->last_fraction)
        c->backwards = 1;
    c->last_fraction = fraction;
    if (iteration > c->max_iteration)
        c->max_iteration = iteration;
    c->last_functional = functional;
    return c->stop_at && c->calls >= c->stop_at;
}

static tl_status run_counted(const double *v, const char *method, counter *c, tl_result *r)
{
    tl_run_opts o = {.method = (tl_method)tl_problem_method_find(asc(), method),
                     .progress = count_progress, .progress_ctx = c};
    tl_result_init(r);
    return tl_problem_run(asc(), v, &o, r);
}

START_TEST(cancel_stops_at_once)
{
    /* a slow run: the book's RK4 with dt = 1e-3 s (the shortest the
     * work bound of issue 14 lets through for this vehicle: some 1e5
     * steps a stage, seconds of targeting; dt = 1e-5 s is refused now); a callback that answers 1
     * from call N on ends it with TL_ECANCEL after no further call, at any
     * N: in stage 1, in the first stage-2 runs of the targeting, later.
     * Counted in calls, not time: with a report every 100 RK4 steps a
     * cancel at call N has cost at most 100 N steps. */
    static const long at[] = {1, 30, 3000, 9000};
    static const char *const method[] = {"book", "accurate"};
    double v[TL_MAX_PARAMS];
    variant(v, 3);
    if (_i < 4)
        set(v, "dt", 1e-3);
    counter c = {.stop_at = at[_i % 4]};
    tl_result r;
    if (_i >= 4 && _i % 4 >= 2) {
        /* CVODE's run is short: cancel halfway and at the last call */
        counter all = {0};
        ck_assert_int_eq(run_counted(v, "accurate", &all, &r), TL_OK);
        tl_result_free(&r);
        c.stop_at = _i % 4 == 2 ? all.calls / 2 : all.calls;
    }
    ck_assert_int_eq(run_counted(v, method[_i / 4], &c, &r), TL_ECANCEL);
    ck_assert_int_eq(c.calls, c.stop_at);
    ck_assert_int_eq(c.after, 0);
    ck_assert_int_eq(r.status, TL_ECANCEL);
    tl_result_free(&r);
}
END_TEST

START_TEST(rk4_reports_every_hundred_steps)
{
    /* without targeting the run's length is known: the fraction rises
     * from stage 1 (first half) to V = V* (1), never backwards; and the
     * RK4 steps between two reports are at most 100 (t_k2/dt steps in all,
     * counted here from the run's own end time) */
    double v[TL_MAX_PARAMS];
    variant(v, 7);
    set(v, "target", 0);
    set(v, "dt", 0.01);
    counter c = {.last_fraction = 0.0};
    tl_result r;
    ck_assert_int_eq(run_counted(v, "book", &c, &r), TL_OK);
    double steps = sval(&r, "t_k2") / 0.01;
    ck_assert_msg(c.calls >= steps / 100 - 2, "%ld calls for %.0f steps", c.calls, steps);
    ck_assert(!c.bad_fraction);
    ck_assert(!c.backwards);
    ck_assert_msg(c.last_fraction > 0.99, "the last report says %g", c.last_fraction);
    tl_result_free(&r);
}
END_TEST

START_TEST(cvode_reports_and_targeting_counts_iterations)
{
    /* CVODE reports on every right-hand-side evaluation, so at least as
     * often as it samples; during the targeting the iteration number
     * reaches the number of history rows and the functional is the miss */
    double v[TL_MAX_PARAMS];
    variant(v, 5);
    counter c = {.last_fraction = -1.0};
    tl_result r;
    ck_assert_int_eq(run_counted(v, "accurate", &c, &r), TL_OK);
    ck_assert(!c.bad_fraction);
    ck_assert_uint_ge((size_t)c.calls, traj(&r)->nrows);
    ck_assert_ptr_nonnull(r.history);
    ck_assert_int_eq(c.max_iteration, (long)r.history->nrows);
    ck_assert(isfinite(c.last_functional) && c.last_functional <= 0.01);
    tl_result_free(&r);
}
END_TEST

/* ---- the iteration history ------------------------------------------- */

START_TEST(history_is_the_targeting)
{
    /* one history row per iteration: numbered 0.., as many as the
     * summary's iteration count and the targeting table's rows; the
     * functional is the miss max(|dh|/10 m, |theta_m|/0.001 deg), computed
     * here from the table's dh and theta_m; a hit ends below 1/100 of the
     * tolerance */
    static const int vs[] = {1, 9, 16};
    int n = vs[_i / 2];
    double v[TL_MAX_PARAMS];
    variant(v, n);
    tl_result r;
    run_ok(v, _i % 2 ? TL_METHOD_BOOK : TL_METHOD_ACCURATE, &r);
    const tl_series *h = r.history, *t = tl_result_series(&r, "targeting");
    ck_assert_ptr_nonnull(h);
    ck_assert_ptr_nonnull(t);
    ck_assert_str_eq(h->name, "history");
    ck_assert_uint_ge(h->nrows, 1);
    ck_assert_uint_eq(h->nrows, t->nrows);
    TL_ASSERT_NEAR(sval(&r, "iterations"), (double)h->nrows, 0);
    for (size_t k = 0; k < h->nrows; k++) {
        TL_ASSERT_NEAR(col(h, k, "iter"), (double)k, 0);
        double miss = fmax(fabs(col(t, k, "dh")) / 10.0, fabs(col(t, k, "theta_m")) / (0.001 * DEG));
        TL_ASSERT_NEAR(col(h, k, "functional"), miss, 1e-9 * (1 + miss));
        TL_ASSERT_NEAR(col(h, k, "violation"), 0.0, 0); /* iterates stay in the box */
        ck_assert(col(h, k, "step") >= 0.0);
    }
    double last = col(h, h->nrows - 1, "functional");
    if (n != 16) {
        ck_assert_msg(last <= 0.01, "variant %d ends at a miss of %g", n, last);
        ck_assert(sval(&r, "hit") != 0);
    } else {
        ck_assert(last > 1.0); /* variant 16 cannot be hit (see above) */
    }
    /* declared: the problem lists both series with these columns */
    int found = 0;
    for (size_t k = 0; k < asc()->nseries; k++)
        found += (strcmp(asc()->series[k].name, "history") == 0 &&
                  asc()->series[k].cols == h->cols) +
                 (strcmp(asc()->series[k].name, "targeting") == 0 &&
                  asc()->series[k].cols == t->cols);
    ck_assert_int_eq(found, 2);
    tl_error err;
    ck_assert_msg(tl_problem_validate(asc(), &err) == TL_OK, "%s", err.msg);
    tl_result_free(&r);
}
END_TEST

/* ---- the model ----------------------------------------------------- */

START_TEST(model_derivatives_by_hand)
{
    /* the equations of motion of models/ at one state of each stage,
     * against the formulas written out here: (1.62), (1.63), (1.64),
     * (1.54), (1.53), (1.55) on stage 1; (1.58), (1.66), (1.67), (1.71),
     * (1.73) on stage 2 */
    tl_asc_design d = {.n01 = 1.6, .m01 = 100e3, .isp1 = 3500, .muk1 = 0.3, .lambda = 0.22,
                       .n02 = 0.9, .isp2 = 3500, .h_star = 250e3, .S = 8, .cx = 1,
                       .thk1 = 15 * DEG, .t1 = 8, .rbar = 0.05,
                       .gravity = TL_ASC_GRAV_CENTRAL};
    tl_asc_vehicle veh;
    tl_asc_vehicle_init(&veh, &d);
    double tk1 = 3500 * 0.7 / (1.6 * G0), P1 = 1.6 * G0 * 100e3, mdot1 = P1 / 3500;
    TL_ASSERT_NEAR(veh.tk1, tk1, 1e-9);
    /* stage 1 at t = 60 s */
    double t = 60, y[TL_ASC_S1_N] = {700, 8e3, 15e3, 0, 0, 0}, yd[TL_ASC_S1_N];
    tl_asc_deriv1(&veh, t, y, yd);
    double m = 100e3 - mdot1 * t;
    double u = (tk1 - t) / (tk1 - 8), pitch = (90 * DEG - 15 * DEG) * u * u + 15 * DEG;
    double r = sqrt((RE + 15e3) * (RE + 15e3) + 8e3 * 8e3), h = r - RE;
    double beta = atan2(8e3, RE + 15e3), g = G0 * (RE / r) * (RE / r);
    double rho = RHO0 * exp(-h / HN), X = 1 * rho * 700 * 700 / 2 * 8;
    double P = P1 * (1 - 0.05 * rho / RHO0);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_V], (P - X) / m - g * sin(pitch + beta), 1e-10);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_X], 700 * cos(pitch), 1e-10);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_Y], 700 * sin(pitch), 1e-10);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_JG], g * sin(pitch + beta), 1e-12);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_JX], X / m, 1e-12);
    TL_ASSERT_NEAR(yd[TL_ASC_S1_JP], P1 * 0.05 * rho / RHO0 / m, 1e-12);
    /* stage 2 at t = t_k1 + 100 s */
    tl_asc_program pr = {0.1, 0.002};
    double t2 = tk1 + 100, z[TL_ASC_S2_N] = {3000, 400, 150e3, 60e3, 0, 0}, zd[TL_ASC_S2_N];
    tl_asc_deriv2(&veh, &pr, t2, z, zd);
    double m02 = 0.22 * 100e3, P2 = 0.9 * G0 * m02, m2 = m02 - P2 / 3500 * 100;
    double pitch2 = 15 * DEG + 0.1 - 0.002 * 100, theta = atan2(400, 3000);
    double r2 = sqrt((RE + 60e3) * (RE + 60e3) + 150e3 * 150e3), b2 = atan2(150e3, RE + 60e3);
    double g2 = G0 * (RE / r2) * (RE / r2);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_VX], P2 / m2 * cos(pitch2) - g2 * sin(b2), 1e-10);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_VY], P2 / m2 * sin(pitch2) - g2 * cos(b2), 1e-10);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_X], 3000, 0);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_Y], 400, 0);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_JG], g2 * sin(theta + b2), 1e-12);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_JA], P2 / m2 * (1 - cos(pitch2 - theta)), 1e-12);
    /* the flat field: g0 along -y, so the gravity loss is g0 sin theta */
    d.gravity = TL_ASC_GRAV_FLAT;
    tl_asc_vehicle_init(&veh, &d);
    tl_asc_deriv2(&veh, &pr, t2, z, zd);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_VY], P2 / m2 * sin(pitch2) - G0, 1e-10);
    TL_ASSERT_NEAR(zd[TL_ASC_S2_JG], G0 * sin(theta), 1e-12);
}
END_TEST

/* ---- the targeting layer on its own ---------------------------------- */

/* Himmelblau's system: x0^2 + x1 - 11 = 0, x0 + x1^2 - 7 = 0, a root at
 * (3, 2) (checked by substitution); undefined for x0 < 0 (so that the box
 * and the "undefined" answer are exercised). */
static int himmelblau(const double *x, double *F, void *user)
{
    (void)user;
    if (x[0] < 0)
        return 1;
    F[0] = x[0] * x[0] + x[1] - 11;
    F[1] = x[0] + x[1] * x[1] - 7;
    return 0;
}

static int stop_at_second(void *ctx, double f, long it, double fn)
{
    (void)f;
    (void)fn;
    ++*(long *)ctx;
    return it >= 2;
}

START_TEST(targeting_layer_solves_a_known_system)
{
    static const double one[2] = {1, 1}, lo[2] = {0, -10}, hi[2] = {10, 10};
    tl_tgt t;
    tl_series *h = tl_series_new("history", tl_tgt_history_cols, TL_TGT_H_N);
    ck_assert_ptr_nonnull(h);
    tl_tgt_init(&t, 2, himmelblau, NULL, one, one, lo, hi, 1e-10);
    t.history = h;
    tl_nl_opts o;
    tl_nl_opts_default(&o);
    o.method = _i ? TL_NL_NEWTON : TL_NL_KINSOL;
    o.fnormtol = 1e-10;
    double x0[2] = {2.5, 1.5}, x[2], F[2];
    int defined;
    ck_assert_int_eq(tl_tgt_newton(&t, x0, &o, x, F, &defined), 1);
    ck_assert(defined);
    TL_ASSERT_NEAR(x[0], 3.0, 1e-9);
    TL_ASSERT_NEAR(x[1], 2.0, 1e-9);
    ck_assert_uint_eq(h->nrows, (size_t)t.iter);
    TL_ASSERT_NEAR(tl_series_get(h, h->nrows - 1, TL_TGT_H_FUNCTIONAL), 0.0, 1e-10);
    /* LM from the same start reaches the same root */
    double y[2] = {2.5, 1.5}, G[2];
    ck_assert_int_eq(tl_tgt_lm(&t, y, G, 100), 1);
    TL_ASSERT_NEAR(y[0], 3.0, 1e-6);
    TL_ASSERT_NEAR(y[1], 2.0, 1e-6);
    /* a progress answer of 1 stops the solve at once, as a cancel */
    long calls = 0;
    tl_tgt c;
    tl_tgt_init(&c, 2, himmelblau, NULL, one, one, lo, hi, 1e-14);
    c.progress = (tl_progress){stop_at_second, &calls};
    ck_assert_int_eq(tl_tgt_newton(&c, x0, &o, x, F, &defined), -1);
    ck_assert(c.stop);
    ck_assert_int_eq(c.err.code, TL_ECANCEL);
    ck_assert_int_eq(calls, 2);
    tl_series_free(h);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ascent");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 300);
    tcase_add_loop_test(tc, design_values_and_burn_time, 0, 4);
    tcase_add_test(tc, pitch_programs_as_printed);
    tcase_add_loop_test(tc, cutoff_at_vstar, 0, 15);
    tcase_add_loop_test(tc, targeting_all_variants, 0, 20);
    tcase_add_loop_test(tc, book_method_agrees_and_hits, 0, 3);
    tcase_add_loop_test(tc, loss_identity_and_quadratures, 0, 4);
    tcase_add_test(tc, thrust_altitude_loss);
    tcase_add_loop_test(tc, stage1_without_drag_and_gravity_is_tsiolkovsky, 0, 8);
    tcase_add_loop_test(tc, stage2_without_gravity_is_ideal_minus_steering, 0, 3);
    tcase_add_loop_test(tc, vertical_flight_constant_gravity_is_second_formula, 0, 6);
    tcase_add_test(tc, manual_mode_reports_misses_against_the_lab_tolerances);
    tcase_add_test(tc, falling_vehicle_is_reported);
    tcase_add_test(tc, invalid_designs_are_refused);
    tcase_add_test(tc, targeting_can_be_cancelled);
    tcase_add_test(tc, csv_table_is_the_book_table);
    tcase_add_test(tc, figures_name_existing_data);
    tcase_add_test(tc, gmodel_is_a_choice_keeping_the_old_numbers);
    tcase_add_test(tc, gmodel_flat_is_the_old_gmodel_2);
    tcase_add_test(tc, invalid_choice_is_refused_listing_the_options);
    tcase_add_loop_test(tc, cancel_stops_at_once, 0, 8);
    tcase_add_test(tc, rk4_reports_every_hundred_steps);
    tcase_add_test(tc, cvode_reports_and_targeting_counts_iterations);
    tcase_add_loop_test(tc, history_is_the_targeting, 0, 6);
    tcase_add_test(tc, model_derivatives_by_hand);
    tcase_add_loop_test(tc, targeting_layer_solves_a_known_system, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
