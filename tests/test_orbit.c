/* orbit (tasks 2.1-2.16) against independent truth: each task's data
 * worked by hand in the test (the energy and area integrals (2.2), (2.4)
 * solved for the apsides, the state vector of task 2.13 built from the
 * rotations of section 2.4 written out, task 2.8's elements from r x V by
 * hand), and a numerical two-body propagation with the ODE layer from the
 * task's state (the apsides as the points where r.V = 0, their speeds,
 * the period as the time between two perigees, the arc of task 2.5 as the
 * flight to the altitude h_c, the synodic period of task 2.12 as the
 * return of the sub-satellite longitude). The book's cosmic velocities,
 * a round trip elements -> state -> elements over many orbits, the class
 * of every task preset argued from its data, and refused inputs. */
#include "check_tap.h"

#include <string.h>

#include "constants.h"
#include "ode.h"
#include "problem_test.h"

#define MU TL_MU_EARTH
#define RE TL_R_EARTH
#define DEG TL_DEG2RAD

static const tl_problem *orb(void)
{
    return pt_problem("orbit");
}

static void task(const char *id, tl_result *r)
{
    double v[TL_MAX_PARAMS];
    pt_task(orb(), id, v);
    pt_run_ok(orb(), v, NULL, r);
}

static int is_set(const tl_result *r, const char *name)
{
    const tl_summary_item *it = tl_result_find(r, name);
    ck_assert_msg(it != NULL, "no output %s", name);
    return it->set;
}

static const char *text(const tl_result *r, const char *name)
{
    const tl_summary_item *it = tl_result_find(r, name);
    ck_assert_msg(it && it->set && it->text, "no text output %s", name);
    return it->text;
}

static double rel(double want)
{
    return 1e-9 * fabs(want) + 1e-9;
}

/* ---- the two-body problem, numerically ------------------------------- */

typedef struct prop {
    double r_stop;              /* terminal event |r| = r_stop falling (0: none) */
    int nperi, napo;
    double t_peri[4], r_peri, v_peri;
    double t_apo[4], r_apo, v_apo;
    double t_end, y_end[6];
} prop;

static double norm3(const double *x)
{
    return sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

static int two_body(double t, const double *y, double *yd, void *u)
{
    (void)t, (void)u;
    double r = norm3(y), k = -MU / (r * r * r);
    for (int i = 0; i < 3; i++)
        yd[i] = y[i + 3], yd[i + 3] = k * y[i];
    return 0;
}

static double g_rv(double t, const double *y, void *u)
{
    (void)t, (void)u;
    return (y[0] * y[3] + y[1] * y[4] + y[2] * y[5]) / norm3(y);
}

static double g_stop(double t, const double *y, void *u)
{
    (void)t;
    const prop *p = u;
    return norm3(y) - (p->r_stop > 0 ? p->r_stop : 0.5);
}

static int record(double t, const double *y, int ev, void *ctx)
{
    prop *p = ctx;
    if (ev == 0 && p->nperi < 4)
        p->t_peri[p->nperi++] = t, p->r_peri = norm3(y), p->v_peri = norm3(y + 3);
    if (ev == 1 && p->napo < 4)
        p->t_apo[p->napo++] = t, p->r_apo = norm3(y), p->v_apo = norm3(y + 3);
    return 0;
}

/* Propagates (r0, v0) for tmax: apsides as r.V crossing 0 upwards
 * (perigee) and downwards (apogee), and an optional stop at r_stop. */
static void propagate(const double r0[3], const double v0[3], double tmax, prop *p)
{
    double y0[6] = {r0[0], r0[1], r0[2], v0[0], v0[1], v0[2]};
    tl_event ev[3] = {{"perigee", g_rv, +1, 0}, {"apogee", g_rv, -1, 0},
                      {"r = r_stop", g_stop, -1, 1}};
    tl_ode_problem prob = {.n = 6, .t0 = 0, .tmax = tmax, .y0 = y0, .rhs = two_body,
                           .user = p, .events = ev, .nevents = p->r_stop > 0 ? 3 : 2,
                           .sample = record, .sample_ctx = p};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    p->t_end = rep.t_end;
    memcpy(p->y_end, rep.y_end, sizeof p->y_end);
}

static void state_of(const tl_result *r, double x[3], double v[3])
{
    static const char *xn[3] = {"x", "y", "z"}, *vn[3] = {"vx", "vy", "vz"};
    for (int k = 0; k < 3; k++)
        x[k] = pt_out(r, xn[k]), v[k] = pt_out(r, vn[k]);
}

/* An ellipse's apsides, apsis speeds and period from the output state,
 * propagated over a little more than two periods (T from the energy). */
static void ellipse_by_propagation(const tl_result *r)
{
    double x[3], v[3];
    state_of(r, x, v);
    double h = 0.5 * norm3(v) * norm3(v) - MU / norm3(x), a = -MU / (2 * h);
    prop p = {0};
    propagate(x, v, 2.2 * TL_TWO_PI * sqrt(a * a * a / MU), &p);
    ck_assert_int_ge(p.nperi, 2);
    ck_assert_int_ge(p.napo, 2);
    pt_near(pt_out(r, "r_pi"), p.r_peri, 1e-6 * p.r_peri, "r_pi by propagation");
    pt_near(pt_out(r, "r_a"), p.r_apo, 1e-6 * p.r_apo, "r_a by propagation");
    pt_near(pt_out(r, "V_pi"), p.v_peri, 1e-6 * p.v_peri, "V_pi by propagation");
    pt_near(pt_out(r, "V_a"), p.v_apo, 1e-6 * p.v_apo, "V_a by propagation");
    double T = p.t_peri[1] - p.t_peri[0];
    pt_near(pt_out(r, "T"), T, 1e-6 * T, "T: the time between two perigees");
    pt_near(pt_out(r, "T"), p.t_apo[1] - p.t_apo[0], 1e-6 * T, "T: between two apogees");
}

/* The roots r_pi <= r_a of h r^2 + mu r - C^2/2 = 0: the apsides from the
 * energy (2.2) and area (2.4) integrals with V = C/r where theta = 0. */
static void apsides_by_integrals(double r, double V, double theta, double *rpi, double *ra)
{
    double h = 0.5 * V * V - MU / r, C = r * V * cos(theta);
    double d = sqrt(MU * MU + 2 * h * C * C);
    *rpi = (-MU + d) / (2 * h);
    *ra = (-MU - d) / (2 * h);
    if (*rpi > *ra) {
        double t = *rpi;
        *rpi = *ra, *ra = t;
    }
}

/* ---- the tasks ---------------------------------------------------------- */

START_TEST(task_2_1_speed_and_angle_at_429_km)
{
    tl_result r;
    task("2.1", &r);
    /* K is the apocentre: r = (r_a, 0, 0), V = (0, V_a, 0) up to the frame */
    double x[3] = {7972e3, 0, 0}, v[3] = {0, 4763, 0};
    /* the flight from the apocentre down to h = 429 km, numerically */
    prop p = {.r_stop = RE + 429e3};
    propagate(x, v, 1e5, &p);
    double rr = norm3(p.y_end), V = norm3(p.y_end + 3);
    double th = asin(g_rv(0, p.y_end, NULL) / V);
    ck_assert(th < 0); /* reached descending: the climbing point has -theta */
    pt_near(pt_out(&r, "V_query"), V, 1e-6 * V, "V at 429 km");
    pt_near(pt_out(&r, "theta_query"), -th, 1e-8, "theta at 429 km");
    pt_near(rr, RE + 429e3, 1e-3, "stopped at 429 km");
    /* by hand: V^2 = V_a^2 + 2 mu (1/r - 1/r_a) and cos theta = r_a V_a/(r V) */
    double Vh = sqrt(4763.0 * 4763.0 + 2 * MU * (1 / 6800e3 - 1 / 7972e3));
    pt_near(pt_out(&r, "V_query"), Vh, rel(Vh), "V by the energy integral");
    pt_near(pt_out(&r, "theta_query"), acos(7972e3 * 4763 / (6800e3 * Vh)), 1e-12,
            "theta by the area integral");
    pt_near(pt_out(&r, "V_query"), 6318.3, 0.1, "V at 429 km, rounded");
    pt_near(pt_out(&r, "theta_query") / DEG, 27.90, 0.01, "theta at 429 km, rounded");
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_2_extreme_speeds)
{
    tl_result r;
    task("2.2", &r);
    /* V at K from p = C^2/mu (2.15) and C = r V cos theta (2.4) */
    double rk = 6800e3, th = 7 * DEG, p = 8020e3;
    double V = sqrt(MU * p) / (rk * cos(th)), rpi, ra;
    pt_near(pt_out(&r, "V_K"), V, rel(V), "V_K from p and theta");
    apsides_by_integrals(rk, V, th, &rpi, &ra);
    double C = sqrt(MU * p);
    pt_near(pt_out(&r, "V_pi"), C / rpi, rel(C / rpi), "V_max = C/r_pi");
    pt_near(pt_out(&r, "V_a"), C / ra, rel(C / ra), "V_min = C/r_a");
    pt_near(pt_out(&r, "r_pi"), rpi, rel(rpi), "r_pi by the integrals");
    pt_near(pt_out(&r, "p"), p, rel(p), "p given back");
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_3_not_a_satellite)
{
    tl_result r;
    task("2.3", &r);
    double rpi, ra;
    apsides_by_integrals(7200e3, 7190, 0, &rpi, &ra);
    pt_near(ra, 7200e3, 1e-3, "K is the apocentre");
    ck_assert(rpi < RE); /* 6305.9 km: the perigee is under the surface */
    pt_near(pt_out(&r, "r_pi"), rpi, rel(rpi), "r_pi by the integrals");
    ck_assert_str_eq(text(&r, "class"), "elliptic");
    ck_assert(pt_out(&r, "ballistic") == 1 && pt_out(&r, "hits_earth") == 1);
    ck_assert(pt_out(&r, "satellite") == 0);
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_4_apsides_from_speeds)
{
    tl_result r;
    task("2.4", &r);
    /* V_a r_a = V_pi r_pi (2.4) and the energy (2.2) at both apsides give
     * r_pi = 2 mu/(V_pi (V_pi + V_a)), r_a = r_pi V_pi/V_a */
    double rpi = 2 * MU / (8000.0 * 14000.0), ra = rpi * 8000 / 6000;
    pt_near(pt_out(&r, "r_pi"), rpi, rel(rpi), "r_pi");
    pt_near(pt_out(&r, "r_a"), ra, rel(ra), "r_a");
    pt_near(pt_out(&r, "r_pi") / 1e3, 7117.86, 0.01, "r_pi rounded");
    pt_near(pt_out(&r, "r_a") / 1e3, 9490.48, 0.01, "r_a rounded");
    pt_near(pt_out(&r, "e"), 1.0 / 7.0, 1e-14, "e = (V_pi - V_a)/(V_pi + V_a)");
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_5_booster_range)
{
    tl_result r;
    task("2.5", &r);
    double r0 = RE + 59e3, V = 2300, th = 20 * DEG;
    double x[3] = {r0, 0, 0}, v[3] = {V * sin(th), V * cos(th), 0};
    prop p = {.r_stop = r0};
    propagate(x, v, 1e4, &p);
    double ang = atan2(p.y_end[1], p.y_end[0]);
    pt_near(pt_out(&r, "arc"), ang, 1e-8, "arc: the central angle flown to h_c");
    pt_near(pt_out(&r, "range"), RE * ang, 1e-3, "range R·angle");
    pt_near(pt_out(&r, "t_arc"), p.t_end, 1e-5, "flight time of the arc");
    /* the flat-Earth estimate V^2 sin 2 theta/g at the mean height is the
     * same within the curvature and the fall of g: within 10 % */
    double g = MU / (r0 * r0), flat = V * V * sin(2 * th) / g;
    ck_assert_msg(fabs(pt_out(&r, "range") - flat) < 0.1 * flat, "range %g vs flat %g",
                  pt_out(&r, "range"), flat);
    pt_near(pt_out(&r, "theta_K"), th, 1e-12, "theta at K");
    pt_near(pt_out(&r, "h_K"), 59e3, 1e-6, "h at K");
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_8_elements_from_the_state)
{
    tl_result r;
    task("2.8", &r);
    double rx = 8000e3, vy = 3938, vz = 6829, V2 = vy * vy + vz * vz;
    /* C = r x V = (0, -rx vz, rx vy); node line e_z x C = (rx vz, 0, 0) */
    double C = rx * sqrt(V2);
    pt_near(pt_out(&r, "i"), acos(rx * vy / C), 1e-12, "i = acos(C_z/C)");
    pt_near(pt_out(&r, "raan"), 0, 1e-12, "Omega: the node on x");
    /* r.V = 0 and V above the circular speed: K is the perigee */
    ck_assert(V2 > MU / rx);
    pt_near(pt_out(&r, "argp"), 0, 1e-12, "omega: the perigee at the node");
    pt_near(pt_out(&r, "eta"), 0, 1e-12, "K is the perigee");
    pt_near(pt_out(&r, "p"), C * C / MU, rel(C * C / MU), "p = C^2/mu");
    pt_near(pt_out(&r, "e"), V2 * rx / MU - 1, 1e-12, "e = nu - 1 at the perigee");
    pt_near(pt_out(&r, "i") / DEG, 60.03, 0.01, "i rounded");
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

/* The sub-satellite longitude lambda = atan2(y, x) - omega_e t returns to
 * its start: sin(lambda - lambda0) rises through zero. */
static double g_lon(double t, const double *y, void *u)
{
    (void)u;
    return sin(atan2(y[1], y[0]) - TL_OMEGA_EARTH * t);
}

START_TEST(task_2_12_synodic_period)
{
    tl_result r;
    task("2.12", &r);
    ck_assert_str_eq(text(&r, "class"), "circular");
    double x[3] = {1e7, 0, 0}, v[3] = {0, sqrt(MU / 1e7), 0}, y0[6];
    memcpy(y0, x, sizeof x);
    memcpy(y0 + 3, v, sizeof v);
    tl_event ev = {"the same meridian", g_lon, +1, 1};
    tl_ode_problem prob = {.n = 6, .t0 = 0, .tmax = 1e5, .y0 = y0, .rhs = two_body,
                           .events = &ev, .nevents = 1};
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-6;
    tl_ode_report rep;
    tl_error err;
    ck_assert_msg(tl_ode_solve(&prob, &o, &rep, &err) == TL_OK, "%s", err.msg);
    ck_assert_int_eq(rep.stop_event, 0);
    pt_near(pt_out(&r, "T_syn"), rep.t_end, 1e-5, "synodic period: the return over a meridian");
    pt_near(pt_out(&r, "T_syn") / 3600, 3.1254, 1e-4, "T_syn, h");
    ck_assert(pt_out(&r, "moves_east") == 1);
    tl_result_free(&r);
}
END_TEST

START_TEST(synodic_period_above_geo_runs_west)
{
    /* r = 50000 km: n < omega_e, the point drifts west; the period is
     * still 1/|1/T - 1/T_e| and positive */
    double v[TL_MAX_PARAMS];
    pt_defaults(orb(), v);
    pt_set(orb(), v, "from", 3);
    pt_set(orb(), v, "r_a", 50000);
    pt_set(orb(), v, "r_pi", 50000);
    tl_result r;
    pt_run_ok(orb(), v, NULL, &r);
    double T = TL_TWO_PI * sqrt(5e7 * 5e7 * 5e7 / MU), Te = TL_TWO_PI / TL_OMEGA_EARTH;
    pt_near(pt_out(&r, "T_syn"), 1 / (1 / Te - 1 / T), 1e-3, "T_syn above GEO");
    ck_assert(pt_out(&r, "moves_east") == 0);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_13_state_at_the_perigee)
{
    tl_result r;
    task("2.13", &r);
    double O = TL_PI / 6, i = TL_PI / 3, u = TL_PI / 6, p = 8000e3, e = 0.1;
    double rp = p / (1 + e), vp = sqrt(MU / p) * (1 + e);
    /* the rotations of section 2.4 written out: by Omega about z, by i
     * about the node, by u in the orbit plane */
    double want_r[3] = {rp * (cos(O) * cos(u) - sin(O) * sin(u) * cos(i)),
                        rp * (sin(O) * cos(u) + cos(O) * sin(u) * cos(i)),
                        rp * sin(u) * sin(i)};
    double want_v[3] = {vp * (-cos(O) * sin(u) - sin(O) * cos(u) * cos(i)),
                        vp * (-sin(O) * sin(u) + cos(O) * cos(u) * cos(i)),
                        vp * cos(u) * sin(i)};
    double x[3], v[3];
    state_of(&r, x, v);
    for (int k = 0; k < 3; k++) {
        pt_near(x[k], want_r[k], 1e-6, "perigee position");
        pt_near(v[k], want_v[k], 1e-9, "perigee velocity");
    }
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

START_TEST(task_2_16_pericentre_boost)
{
    tl_result r;
    task("2.16", &r);
    /* (2.40) by hand: sqrt(mu/p) = (V_a + V_pi)/2 */
    double p = 4 * MU / (11000.0 * 11000.0), e = 3.0 / 11.0, rpi = p / (1 + e);
    pt_near(pt_out(&r, "p"), p, rel(p), "p from the speeds");
    pt_near(pt_out(&r, "e"), e, 1e-14, "e from the speeds");
    /* the boosted orbit, numerically: its apogee, and p from the apsides */
    double x[3] = {rpi, 0, 0}, v[3] = {0, 7400, 0};
    prop q = {0};
    propagate(x, v, 1e6, &q);
    ck_assert_int_ge(q.napo, 1);
    double p2 = 2 * q.r_apo * rpi / (q.r_apo + rpi), e2 = (q.r_apo - rpi) / (q.r_apo + rpi);
    pt_near(pt_out(&r, "p_new"), p2, 1e-6 * p2, "p after the boost");
    pt_near(pt_out(&r, "e_new"), e2, 1e-7, "e after the boost");
    pt_near(pt_out(&r, "dp"), p2 - p, 1e-6 * p2, "change of p");
    pt_near(pt_out(&r, "de"), e2 - e, 1e-7, "change of e");
    ellipse_by_propagation(&r);
    tl_result_free(&r);
}
END_TEST

/* ---- the class of every task, argued from its data ---------------------- */

START_TEST(every_task_is_classified)
{
    static const struct {
        const char *id, *cls;
        int ballistic;
    } want[] = {
        /* 2.1: nu = V_a^2 r_a/mu = 0.454 < 1 at an apsis with theta = 0:
         * K is the apocentre and r_pi = r_a nu/(2 - nu) = 2339 km < R */
        {"2.1", "elliptic", 1},
        /* 2.2: r_pi = 6517 km by the integrals, above R + 100 km */
        {"2.2", "elliptic", 0},
        /* 2.3: r_pi = 6306 km < R */
        {"2.3", "elliptic", 1},
        /* 2.4: r_pi = 7118 km */
        {"2.4", "elliptic", 0},
        /* 2.5: V = 2300 m/s at 59 km, far below the circular speed */
        {"2.5", "elliptic", 1},
        /* 2.8: nu = 1.247 < 2 at the perigee of 8000 km */
        {"2.8", "elliptic", 0},
        /* 2.12: r_a = r_pi */
        {"2.12", "circular", 0},
        /* 2.13: e = 0.1, r_pi = 7273 km */
        {"2.13", "elliptic", 0},
        /* 2.16: e = 3/11, r_pi = 10353 km */
        {"2.16", "elliptic", 0},
    };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        tl_result r;
        task(want[k].id, &r);
        ck_assert_msg(strcmp(text(&r, "class"), want[k].cls) == 0, "task %s: %s", want[k].id,
                      text(&r, "class"));
        ck_assert_msg((int)pt_out(&r, "ballistic") == want[k].ballistic, "task %s", want[k].id);
        ck_assert_msg((int)pt_out(&r, "satellite") == !want[k].ballistic, "task %s",
                      want[k].id);
        tl_result_free(&r);
    }
    ck_assert_uint_eq(orb()->npresets, sizeof want / sizeof want[0]);
}
END_TEST

/* ---- hyperbola, parabola, the cosmic velocities ------------------------- */

static void run_state(double r_km, double V, double theta_deg, tl_result *r)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(orb(), v);
    pt_set(orb(), v, "from", 0);
    pt_set(orb(), v, "r", r_km);
    pt_set(orb(), v, "V", V);
    pt_set(orb(), v, "theta", theta_deg);
    pt_run_ok(orb(), v, NULL, r);
}

START_TEST(tasks_2_6_2_7_hyperbola)
{
    tl_result r;
    double r0 = RE + 500e3, V = 12000, th = 10 * DEG;
    run_state(r0 / 1e3, V, 10, &r);
    ck_assert_str_eq(text(&r, "class"), "hyperbolic");
    double vinf = sqrt(V * V - 2 * MU / r0), C = r0 * V * cos(th), d = C / vinf;
    pt_near(pt_out(&r, "V_inf"), vinf, rel(vinf), "V_inf (2.30)");
    pt_near(pt_out(&r, "d"), d, rel(d), "d = C/V_inf (L1232)");
    /* task 2.6: a = mu/V_inf^2, e = sqrt(1 + d^2 V_inf^4/mu^2), p = d^2 V_inf^2/mu */
    double a = MU / (vinf * vinf), e = sqrt(1 + d * d * pow(vinf, 4) / (MU * MU));
    pt_near(pt_out(&r, "a"), a, rel(a), "a of task 2.6");
    pt_near(pt_out(&r, "e"), e, 1e-12, "e of task 2.6");
    pt_near(pt_out(&r, "p"), d * d * vinf * vinf / MU, rel(d * d * vinf * vinf / MU),
            "p of task 2.6");
    pt_near(pt_out(&r, "r_pi"), a * (e - 1), rel(a), "r_pi = a (e - 1)");
    ck_assert(!is_set(&r, "T") && !is_set(&r, "r_a"));
    /* task 2.7: the hyperbola with d = r_eff grazes the Earth */
    double reff = pt_out(&r, "r_eff");
    double e2 = sqrt(1 + reff * reff * pow(vinf, 4) / (MU * MU));
    pt_near(a * (e2 - 1), RE, 1e-6, "r_pi of d = r_eff is R");
    tl_result_free(&r);
}
END_TEST

START_TEST(cosmic_velocities)
{
    tl_result r;
    double v[TL_MAX_PARAMS];
    pt_defaults(orb(), v);
    pt_set(orb(), v, "from", 3);
    pt_set(orb(), v, "r_a", 6371);
    pt_set(orb(), v, "r_pi", 6371);
    pt_run_ok(orb(), v, NULL, &r);
    pt_near(pt_out(&r, "V_pi"), 7910, 1, "first cosmic velocity (L1160)");
    ck_assert(pt_out(&r, "hits_earth") == 0 && pt_out(&r, "ballistic") == 1);
    tl_result_free(&r);
    double vpar = sqrt(2 * MU / RE);
    pt_near(vpar, 11180, 10, "second cosmic velocity (L1170), rounded in the book");
    run_state(6371, vpar, 0, &r);
    ck_assert_str_eq(text(&r, "class"), "parabolic");
    pt_near(pt_out(&r, "V_inf"), 0, 0, "V_inf of a parabola");
    tl_result_free(&r);
    run_state(6371, 11100, 0, &r);
    ck_assert_str_eq(text(&r, "class"), "elliptic");
    tl_result_free(&r);
    run_state(6371, 11200, 0, &r);
    ck_assert_str_eq(text(&r, "class"), "hyperbolic");
    tl_result_free(&r);
}
END_TEST

/* ---- elements -> state -> elements -------------------------------------- */

static double ang_diff(double a, double b)
{
    return fabs(remainder(a - b, TL_TWO_PI));
}

START_TEST(elements_round_trip)
{
    static const double ps[] = {7000, 20000, 42164};
    static const double es[] = {0.01, 0.3, 0.9, 1.5};
    static const double is[] = {5, 60, 120, 175};
    static const double Os[] = {10, 200}, ws[] = {45, 300}, etas[] = {30, 100, 250};
    int n = 0;
    for (size_t a = 0; a < 3; a++)
        for (size_t b = 0; b < 4; b++)
            for (size_t c = 0; c < 4; c++)
                for (size_t d = 0; d < 2; d++)
                    for (size_t f = 0; f < 2; f++)
                        for (size_t g = 0; g < 3; g++) {
                            double v[TL_MAX_PARAMS];
                            pt_defaults(orb(), v);
                            pt_set(orb(), v, "from", 6);
                            pt_set(orb(), v, "p", ps[a]);
                            pt_set(orb(), v, "e", es[b]);
                            pt_set(orb(), v, "i", is[c]);
                            pt_set(orb(), v, "raan", Os[d]);
                            pt_set(orb(), v, "argp", ws[f]);
                            pt_set(orb(), v, "eta", etas[g]);
                            tl_result r, q;
                            pt_run_ok(orb(), v, NULL, &r);
                            double x[3], vv[3];
                            state_of(&r, x, vv);
                            pt_defaults(orb(), v);
                            pt_set(orb(), v, "from", 5);
                            const char *names[6] = {"x", "y", "z", "vx", "vy", "vz"};
                            for (int k = 0; k < 3; k++) {
                                pt_set(orb(), v, names[k], x[k] / 1e3);
                                pt_set(orb(), v, names[k + 3], vv[k]);
                            }
                            pt_run_ok(orb(), v, NULL, &q);
                            pt_near(pt_out(&q, "p"), ps[a] * 1e3, 1e-10 * ps[a] * 1e3, "p");
                            pt_near(pt_out(&q, "e"), es[b], 1e-10 * es[b], "e");
                            ck_assert(ang_diff(pt_out(&q, "i"), is[c] * DEG) < 1e-10);
                            ck_assert(ang_diff(pt_out(&q, "raan"), Os[d] * DEG) < 1e-10);
                            ck_assert(ang_diff(pt_out(&q, "argp"), ws[f] * DEG) < 1e-10);
                            ck_assert(ang_diff(pt_out(&q, "eta"), etas[g] * DEG) < 1e-10);
                            tl_result_free(&r);
                            tl_result_free(&q);
                            n++;
                        }
    ck_assert_int_eq(n, 576);
}
END_TEST

/* ---- refused inputs -------------------------------------------------------- */

static void refused(const char *const *names, const double *vals, size_t n, const char *msg)
{
    double v[TL_MAX_PARAMS];
    pt_defaults(orb(), v);
    for (size_t k = 0; k < n; k++)
        pt_set(orb(), v, names[k], vals[k]);
    tl_result r;
    tl_result_init(&r);
    ck_assert_int_eq(tl_problem_run(orb(), v, NULL, &r), TL_EINVAL);
    ck_assert_msg(strstr(r.message, msg) != NULL, "'%s' lacks '%s'", r.message, msg);
    tl_result_free(&r);
}

START_TEST(bad_inputs_are_refused)
{
    const char *ap[] = {"from", "r_a", "r_pi"};
    refused(ap, (double[]){3, 7000, 8000}, 3, "r_a = 7000 km is below r_pi = 8000 km");
    refused(ap, (double[]){3, 7000, 0}, 3, "r_pi = 0 is out of range");
    refused(ap, (double[]){3, -7000, 6000}, 3, "r_a = -7000 is out of range");
    const char *sp[] = {"from", "V_a", "V_pi"};
    refused(sp, (double[]){4, 8000, 6000}, 3, "V_a = 8000 m/s exceeds V_pi = 6000 m/s");
    const char *st[] = {"from", "r", "V", "theta"};
    refused(st, (double[]){0, 7000, 0, 0}, 4, "V = 0 is out of range");
    refused(st, (double[]){0, 0, 7000, 0}, 4, "r = 0 is out of range");
    refused(st, (double[]){0, 7000, 7000, 90}, 4, "theta = 90 is out of range");
    const char *vec[] = {"from", "x", "y", "z", "vx", "vy", "vz"};
    refused(vec, (double[]){5, 0, 0, 0, 0, 7000, 0}, 7, "x = y = z = 0");
    refused(vec, (double[]){5, 7000, 0, 0, 0, 0, 0}, 7, "vx = vy = vz = 0");
    refused(vec, (double[]){5, 7000, 0, 0, 100, 0, 0}, 7, "rectilinear");
    const char *el[] = {"from", "e", "eta"};
    refused(el, (double[]){6, 1.5, 150}, 3, "eta = 150 deg is beyond the asymptote");
    refused(el, (double[]){6, -0.1, 0}, 3, "e = -0.1 is out of range");
    const char *dv[] = {"from", "V_a", "V_pi", "dv_pi"};
    refused(dv, (double[]){4, 4000, 7000, -7000}, 4, "dv_pi = -7000 m/s stops the motion");
}
END_TEST

START_TEST(a_point_not_reached_is_not_computed)
{
    tl_result r;
    task("2.13", &r); /* r_pi = 7273 km: never at 429 km */
    ck_assert(pt_out(&r, "query_reached") == 0);
    ck_assert(!is_set(&r, "V_query") && !is_set(&r, "arc"));
    tl_result_free(&r);
}
END_TEST

START_TEST(declared)
{
    tl_error err;
    ck_assert_msg(tl_problem_validate(orb(), &err) == TL_OK, "%s", err.msg);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("orbit");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, declared);
    tcase_add_test(tc, task_2_1_speed_and_angle_at_429_km);
    tcase_add_test(tc, task_2_2_extreme_speeds);
    tcase_add_test(tc, task_2_3_not_a_satellite);
    tcase_add_test(tc, task_2_4_apsides_from_speeds);
    tcase_add_test(tc, task_2_5_booster_range);
    tcase_add_test(tc, task_2_8_elements_from_the_state);
    tcase_add_test(tc, task_2_12_synodic_period);
    tcase_add_test(tc, synodic_period_above_geo_runs_west);
    tcase_add_test(tc, task_2_13_state_at_the_perigee);
    tcase_add_test(tc, task_2_16_pericentre_boost);
    tcase_add_test(tc, every_task_is_classified);
    tcase_add_test(tc, tasks_2_6_2_7_hyperbola);
    tcase_add_test(tc, cosmic_velocities);
    tcase_add_test(tc, elements_round_trip);
    tcase_add_test(tc, bad_inputs_are_refused);
    tcase_add_test(tc, a_point_not_reached_is_not_computed);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    return tl_check_main(suite());
}
