/* The entry labs' accurate integrator against the book's RK4 (issue 15):
 * on every reported quantity of a few variants of entry (3-D) and entry2d
 * (planar), the accurate method's error is not larger than that of the
 * book's RK4 at its prescribed step dt = 1 s.
 *
 * The truth is a reference flight by CVODE at rtol 1e-13, itself checked
 * against a second method: RK4 at dt/16 and dt/32, Richardson-extrapolated
 * ((16 y(h/2) - y(h))/15, order 5). An error below the reference's own
 * uncertainty (their difference) cannot be told from zero and counts as
 * that uncertainty. Timing is not tested here: bench/bench_integrator
 * measures it. */
#include "check_tap.h"

#include <stdio.h>
#include <string.h>

#include "models/entry_model.h"
#include "problem.h"
#include "problem_test.h"
#include "problems/entry_common.h"

/* The book's variant table (L3188-L3208), rows 1, 6, 13 and 20: sigma_x,
 * K, gamma, V, theta, T_р, H_м (kJ/kg), eps, rho_м. */
static const double book[4][9] = {
    {2e-4, 0.2, 30, 7500, -2, 1500, 700, 0.7, 1100},
    {2.5e-4, 0.25, 55, 8000, -4, 2100, 800, 0.75, 1400},
    {3.5e-4, 0.2, 15, 7500, -3, 1400, 1000, 0.85, 1600},
    {4e-4, 0.5, 60, 7900, -4, 2000, 1000, 0.75, 1400},
};
static const char *const cols[9] = {"sigma_x", "K",     "roll", "v0",   "theta0",
                                    "t_abl",   "h_abl", "eps",  "rho_m"};

/* The reported quantities (PART 6, LAB 5). */
enum { Q_NMAX, Q_TNMAX, Q_QMAX, Q_FKMAX, Q_TFKMAX, Q_Q, Q_T1, Q_T2, Q_DELTA, Q_TF, Q_VF,
       Q_L, Q_LC, NQ };
static const char *const qname[NQ] = {"n_max", "t_n_max", "q_max", "fk_max", "t_fk_max",
                                      "Q",     "t1",      "t2",    "delta",  "t_f",
                                      "V_f",   "L",       "Lc"};

static void quantities(const tl_entry_out *o, double *q)
{
    double v[NQ] = {o->n_max, o->t_n_max, o->q_max, o->fk_max, o->t_fk_max, o->Q, o->t1,
                    o->t2,    o->delta,   o->t_end, o->V_end,  o->L,        o->Lc};
    memcpy(q, v, sizeof v);
}

static void fly(const tl_entry_case *c0, tl_ode_method m, double rtol, double dt, double *q)
{
    tl_entry_case c = *c0;
    tl_entry_out o;
    tl_error err;
    c.method = m;
    if (rtol > 0.0)
        c.rtol = rtol;
    c.dt = c.print_dt = dt;
    ck_assert_msg(tl_entry_simulate(&c, NULL, NULL, &o, &err) == TL_OK, "%s", err.msg);
    quantities(&o, q);
}

/* The scale of each error: the quantity itself; times by the flight time;
 * the crossrange by the range. */
static double scale(const double *ref, int k)
{
    if (k == Q_TNMAX || k == Q_TFKMAX || k == Q_T1 || k == Q_T2)
        return ref[Q_TF];
    if (k == Q_LC)
        return fmax(fabs(ref[Q_LC]), fabs(ref[Q_L]));
    return fabs(ref[k]);
}

static void accurate_beats_book(int row, int planar)
{
    const tl_problem *p = pt_problem(planar ? "entry2d" : "entry");
    double shown[TL_MAX_PARAMS], si[TL_MAX_PARAMS];
    double ref[NQ], acc[NQ], bk[NQ], r8[NQ], r16[NQ];
    tl_error err;
    tl_entry_case c;
    tl_run_opts ro = {.method = TL_METHOD_ACCURATE};
    pt_defaults(p, shown);
    for (int k = 0; k < 9; k++)
        pt_set(p, shown, cols[k], book[row][k]);
    ck_assert_int_eq(tl_params_to_si(p->params, p->nparams, shown, si, &err), TL_OK);
    tl_entry_case_from_params(si, &ro, planar, &c); /* the lab's accurate method */
    ck_assert_double_eq(c.dt, 1.0);                  /* the book's step, L3212 */
    fly(&c, TL_ODE_CVODE, 1e-13, c.dt, ref);
    fly(&c, TL_ODE_RK4, 0.0, c.dt / 16, r8);
    fly(&c, TL_ODE_RK4, 0.0, c.dt / 32, r16);
    fly(&c, TL_ODE_CVODE, 0.0, c.dt, acc);
    fly(&c, TL_ODE_RK4, 0.0, c.dt, bk);
    for (int k = 0; k < NQ; k++) {
        if (isnan(ref[k])) { /* t1, t2 of a flight without ablation */
            ck_assert_msg(isnan(acc[k]) && isnan(bk[k]), "%s: computed by one method only",
                          qname[k]);
            continue;
        }
        double s = scale(ref, k);
        double unc = fabs((16.0 * r16[k] - r8[k]) / 15.0 - ref[k]) / s + 1e-13;
        double ea = fabs(acc[k] - ref[k]) / s, eb = fabs(bk[k] - ref[k]) / s;
        ck_assert_msg(unc < 1e-10, "row %d %s: the reference and Richardson's RK4 differ by %.3g",
                      row, qname[k], unc);
        ck_assert_msg(ea <= fmax(eb, unc),
                      "%s row %d: %s: accurate error %.3g > book RK4 error %.3g "
                      "(reference %.17g, accurate %.17g, RK4 %.17g, uncertainty %.3g)",
                      p->id, row, qname[k], ea, eb, ref[k], acc[k], bk[k], unc);
    }
}

START_TEST(the_accurate_entry_beats_the_book_rk4)
{
    accurate_beats_book(_i, 0);
}
END_TEST

START_TEST(the_accurate_planar_entry_beats_the_book_rk4)
{
    accurate_beats_book(_i, 1);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("integrator");
    TCase *tc = tcase_create("accuracy");
    tcase_set_timeout(tc, 60);
    tcase_add_loop_test(tc, the_accurate_entry_beats_the_book_rk4, 0, 4);
    tcase_add_loop_test(tc, the_accurate_planar_entry_beats_the_book_rk4, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
