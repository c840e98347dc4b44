/* threebody: a spacecraft in the restricted circular three-body problem of
 * the Earth and the Moon, section 2.7 (L1905-L1949): the equations (2.80)
 * in the rotating frame [corr: no w^2 Z term] integrated from a given
 * state, with the Jacobi integral (2.84) C = V^2 + 2U as the accuracy
 * check. The frame, the signs and the task 2.26 data: cr3bp_model.h.
 *
 * The start (parameter `start`) is either the state typed in (custom:
 * X, Y, Z in km and X', Y', Z' in m/s in the rotating frame) or one of
 * three examples that fill the whole state (the typed values are then
 * not used):
 *   - near-L4: at rest 2000 km from L4 along +X; L4 is stable for the
 *     Earth-Moon mass ratio, so the craft librates about it;
 *   - lunar-flyby: a prograde 200 km circular-speed perigee raised to
 *     a translunar ellipse (the speed FLYBY_V inertial, perpendicular to
 *     the Earth radius at the angle FLYBY_ANGLE from +X); the Moon's
 *     gravity bends it in a pass about 25 000 km from its centre, and it swings back
 *     towards the Earth (about 30 000 km from it at 12 days);
 *   - hill-bound: a prograde circular orbit of radius 20 000 km round the
 *     Moon (speed sqrt(gamma m2/rho) relative to the Moon in the inertial
 *     frame); its C is below C of L1 (the book's sign: the region 2U <= C
 *     round the Moon is closed at L1), so it cannot leave the Moon.
 * The rotating-frame velocity of an inertial speed v perpendicular to the
 * radius rho from a primary is (v - w rho) along the same direction (the
 * primaries are at rest in the frame).
 *
 * Events: hitting the Earth (rho3 = R_E) or the Moon (rho2 = R_M) stops
 * the run; the closest approaches to both are found as the events
 * d(rho^2)/dt = 0 rising (not terminal). The Jacobi drift max |C - C0|/|C0|
 * is taken over every sample. Unless switched off, the other method is
 * run too, for its drift and the difference of the final positions.
 *
 * Figures: the trajectory with the Earth, the Moon and L1-L5 (the whole
 * system, equal scales); a close-up of the trajectory alone, where a body
 * or a point is marked only when it lies within the trajectory's extent
 * (its near_* output set); the drift (C - C0)/|C0| against time, the
 * other method's on the right axis (the two differ by orders).
 */
#include <math.h>
#include <string.h>

#include "constants.h"
#include "models/cr3bp_model.h"
#include "ode.h"
#include "problem.h"

enum {
    P_START, P_X, P_Y, P_Z, P_VX, P_VY, P_VZ, P_DAYS, P_STEP, P_SAMPLES, P_COMPARE,
    P_MU_MOON, P_MU_EARTH, P_PERIOD, P_D, NP
};

#define MAX_DAYS 365.0
#define MAX_RK4_STEPS 1.5e6   /* the RK4 step is at least span/MAX_RK4_STEPS */
#define L4_OFFSET 2000e3    /* near-L4: m along +X */
#define FLYBY_R (TL_R_EARTH + 200e3)
#define FLYBY_ANGLE (-126.0 * TL_DEG2RAD) /* position angle about the Earth */
#define FLYBY_V 10914.0     /* inertial perigee speed, m/s */
#define HILL_RHO 20000e3    /* hill-bound: radius of the lunar orbit, m */

enum { START_CUSTOM, START_L4, START_FLYBY, START_HILL };
static const tl_choice start_options[] = {
    {"custom", "the state typed in below", START_CUSTOM},
    {"near-L4", "at rest 2000 km from L4", START_L4},
    {"lunar-flyby", "from a 200 km perigee past the Moon", START_FLYBY},
    {"hill-bound", "a 20 000 km orbit round the Moon, C below C(L1)", START_HILL},
};

static const tl_param_def params[NP] = {
    [P_START] = {"start", "start", "", "", 1.0, START_FLYBY, 0, 3, TL_P_KEY, NULL, NULL,
                 TL_PK_CHOICE, start_options, 4},
    [P_X] = {"x", "custom start: X (rotating frame)", "X", "km", 1e3, 1900, -2e6, 2e6, 0, NULL},
    [P_Y] = {"y", "custom start: Y", "Y", "km", 1e3, 0, -2e6, 2e6, 0, NULL},
    [P_Z] = {"z", "custom start: Z", "Z", "km", 1e3, 0, -2e6, 2e6, 0, NULL},
    [P_VX] = {"vx", "custom start: Ẋ (relative to the rotating frame)", "Ẋ", "m/s", 1.0, 0,
              -5e4, 5e4, 0, NULL},
    [P_VY] = {"vy", "custom start: Ẏ", "Ẏ", "m/s", 1.0, 7770, -5e4, 5e4, 0, NULL},
    [P_VZ] = {"vz", "custom start: Ż", "Ż", "m/s", 1.0, 0, -5e4, 5e4, 0, NULL},
    [P_DAYS] = {"days", "time of flight", "t_f", "d", TL_DAY_S, 30, 0, MAX_DAYS,
                TL_P_MIN_OPEN | TL_P_KEY, NULL, "a flight of up to a year"},
    [P_STEP] = {"step", "step of the book's RK4", "Δt", "s", 1.0, 30, 0, 3600, TL_P_MIN_OPEN,
                NULL, "a step of up to an hour"},
    [P_SAMPLES] = {"samples", "number of samples of the trajectory", "", "", 1.0, 2000, 10,
                   20000, TL_P_INTEGER, NULL, NULL, TL_PK_WHOLE, NULL, 0},
    [P_COMPARE] = {"compare", "also run the other method for the comparison", "", "", 1.0, 1,
                   0, 1, 0, NULL, NULL, TL_PK_SWITCH, NULL, 0},
    [P_MU_MOON] = {"mu_moon", "gravitational parameter of the Moon", "γm2", "m³/s²", 1.0,
                   TL_TASK226_MU_MOON, 0, 1e16, TL_P_MIN_OPEN, NULL},
    [P_MU_EARTH] = {"mu_earth", "gravitational parameter of the Earth", "γm3", "m³/s²", 1.0,
                    TL_MU_EARTH, 0, 1e17, TL_P_MIN_OPEN, NULL},
    [P_PERIOD] = {"period", "period of the frame's rotation, ω = 2π/T (the sidereal month)",
                  "T", "d", TL_DAY_S, TL_SIDEREAL_MONTH_DAYS, 1, 1000, 0, NULL,
                  "a period from a day up to 1000 days"},
    [P_D] = {"d", "distance between the Earth and the Moon", "|m2m3|", "km", 1e3,
             TL_EARTH_MOON_D / 1e3, 1e4, 1e7, 0, NULL},
};

#define CJ(nm, lab) {nm, lab, "km²/s²", 1e6, TL_VAL_NUMBER}
#define DAYS(nm, lab) {nm, lab, "d", TL_DAY_S, TL_VAL_NUMBER}
enum {
    O_X0, O_Y0, O_VX0, O_VY0,
    O_T_END, O_STOP, O_HIT_EARTH, O_HIT_MOON,
    O_X, O_Y, O_Z, O_VX, O_VY, O_VZ,
    O_MIN_MOON, O_T_MIN_MOON, O_MIN_EARTH, O_T_MIN_EARTH,
    O_C0, O_C1, O_DRIFT, O_C_L1, O_BOUND,
    O_DRIFT_OTHER, O_DIFF_OTHER, O_STEPS,
    O_EARTH_X, O_MOON_X, O_ZERO,
    O_L1X, O_L1Y, O_L2X, O_L2Y, O_L3X, O_L3Y, O_L4X, O_L4Y, O_L5X, O_L5Y,
    O_NEAR_EARTH, O_NEAR_MOON, O_NEAR_L1, O_NEAR_L2, O_NEAR_L3, O_NEAR_L4, O_NEAR_L5,
    NO
};
static const tl_output_def outputs[NO] = {
    [O_X0] = TL_OUT_KM("x0", "start: X"),
    [O_Y0] = TL_OUT_KM("y0", "start: Y"),
    [O_VX0] = TL_OUT_MS("vx0", "start: Ẋ"),
    [O_VY0] = TL_OUT_MS("vy0", "start: Ẏ"),
    [O_T_END] = DAYS("t_end", "end of the flight"),
    [O_STOP] = {"stop", "how the flight ended", "", 1.0, TL_VAL_TEXT},
    [O_HIT_EARTH] = {"hit_earth", "hit the Earth", "", 1.0, TL_VAL_BOOL},
    [O_HIT_MOON] = {"hit_moon", "hit the Moon", "", 1.0, TL_VAL_BOOL},
    [O_X] = TL_OUT_KM("x_end", "end: X"),
    [O_Y] = TL_OUT_KM("y_end", "end: Y"),
    [O_Z] = TL_OUT_KM("z_end", "end: Z"),
    [O_VX] = TL_OUT_MS("vx_end", "end: Ẋ"),
    [O_VY] = TL_OUT_MS("vy_end", "end: Ẏ"),
    [O_VZ] = TL_OUT_MS("vz_end", "end: Ż"),
    [O_MIN_MOON] = TL_OUT_KM("min_rho_moon", "closest approach to the Moon (from its centre)"),
    [O_T_MIN_MOON] = DAYS("t_min_moon", "time of the closest approach to the Moon"),
    [O_MIN_EARTH] = TL_OUT_KM("min_rho_earth", "closest approach to the Earth (from its centre)"),
    [O_T_MIN_EARTH] = DAYS("t_min_earth", "time of the closest approach to the Earth"),
    [O_C0] = CJ("c_start", "Jacobi constant C = V² + 2U at the start (2.84)"),
    [O_C1] = CJ("c_end", "Jacobi constant C at the end"),
    [O_DRIFT] = TL_OUT_PURE("jacobi_drift", "Jacobi drift max |C - C0|/|C0|"),
    [O_C_L1] = CJ("c_l1", "Jacobi constant of L1"),
    [O_BOUND] = {"bound_by_l1", "C < C(L1): cannot pass from one body to the other", "", 1.0,
                 TL_VAL_BOOL},
    [O_DRIFT_OTHER] = TL_OUT_PURE("jacobi_drift_other", "Jacobi drift of the other method"),
    [O_DIFF_OTHER] = TL_OUT_KM("diff_other", "end position: difference from the other method"),
    [O_STEPS] = TL_OUT_PURE("steps", "integration steps"),
    [O_EARTH_X] = TL_OUT_KM("earth_x", "the Earth: X3"),
    [O_MOON_X] = TL_OUT_KM("moon_x", "the Moon: X2"),
    [O_ZERO] = TL_OUT_KM("bodies_y", "the bodies: Y"),
    [O_L1X] = TL_OUT_KM("l1_x", "L1: X"), [O_L1Y] = TL_OUT_KM("l1_y", "L1: Y"),
    [O_L2X] = TL_OUT_KM("l2_x", "L2: X"), [O_L2Y] = TL_OUT_KM("l2_y", "L2: Y"),
    [O_L3X] = TL_OUT_KM("l3_x", "L3: X"), [O_L3Y] = TL_OUT_KM("l3_y", "L3: Y"),
    [O_L4X] = TL_OUT_KM("l4_x", "L4: X"), [O_L4Y] = TL_OUT_KM("l4_y", "L4: Y"),
    [O_L5X] = TL_OUT_KM("l5_x", "L5: X"), [O_L5Y] = TL_OUT_KM("l5_y", "L5: Y"),
    [O_NEAR_EARTH] = TL_OUT_KM("near_earth_x", "close-up: the Earth's X (in view only)"),
    [O_NEAR_MOON] = TL_OUT_KM("near_moon_x", "close-up: the Moon's X (in view only)"),
    [O_NEAR_L1] = TL_OUT_KM("near_l1_x", "close-up: L1's X (in view only)"),
    [O_NEAR_L2] = TL_OUT_KM("near_l2_x", "close-up: L2's X (in view only)"),
    [O_NEAR_L3] = TL_OUT_KM("near_l3_x", "close-up: L3's X (in view only)"),
    [O_NEAR_L4] = TL_OUT_KM("near_l4_x", "close-up: L4's X (in view only)"),
    [O_NEAR_L5] = TL_OUT_KM("near_l5_x", "close-up: L5's X (in view only)"),
};

static const tl_column traj_cols[] = {
    {"t", "time t", "d", TL_DAY_S},
    {"x", "X", "km", 1e3},
    {"y", "Y", "km", 1e3},
    {"z", "Z", "km", 1e3},
    {"v", "speed V in the rotating frame", "m/s", 1.0},
    {"c", "Jacobi constant C (2.84)", "km²/s²", 1e6},
    {"dc", "Jacobi drift (C - C0)/|C0|", "", 1.0},
};
enum { K_T, K_X, K_Y, K_Z, K_V, K_C, K_DC, NK };
static const tl_column drift_cols[] = {
    {"t", "time t", "d", TL_DAY_S},
    {"dc", "Jacobi drift (C - C0)/|C0|", "", 1.0},
};

enum { S_TRAJ, S_OTHER, NS };
static const tl_series_def series_defs[NS] = {
    [S_TRAJ] = {"trajectory", "the trajectory in the rotating frame", traj_cols, NK},
    [S_OTHER] = {"other", "the Jacobi drift of the other method", drift_cols, 2},
};

/* ---- the start ---- */

/* The rotating-frame state at distance rho from a primary at (xb, 0, 0),
 * at the angle th, with the inertial speed v relative to the primary
 * perpendicular to the radius, prograde. */
static void circular_start(const tl_cr3bp *m, double xb, double rho, double th, double v,
                           double *y)
{
    double u = v - m->omega * rho; /* relative to the rotating frame */
    y[0] = xb + rho * cos(th);
    y[1] = rho * sin(th);
    y[2] = 0;
    y[3] = -u * sin(th);
    y[4] = u * cos(th);
    y[5] = 0;
}

static void start_state(const tl_cr3bp *m, const double *si, double *y)
{
    int kind = (int)si[P_START];
    if (kind == START_L4) {
        tl_libration l4;
        tl_cr3bp_triangular(m, TL_L4, &l4);
        double s[6] = {l4.x + L4_OFFSET, l4.y, 0, 0, 0, 0};
        memcpy(y, s, sizeof s);
    } else if (kind == START_FLYBY) {
        circular_start(m, m->x_earth, FLYBY_R, FLYBY_ANGLE, FLYBY_V, y);
    } else if (kind == START_HILL) {
        circular_start(m, m->x_moon, HILL_RHO, 0.0, sqrt(m->mu_moon / HILL_RHO), y);
    } else {
        for (int k = 0; k < 6; k++)
            y[k] = si[P_X + k];
    }
}

/* ---- the flight ---- */

enum { EV_EARTH, EV_MOON, EV_PERI_EARTH, EV_PERI_MOON, NEV };

static double g_earth(double t, const double *y, void *user)
{
    (void)t;
    double rm, re;
    tl_cr3bp_distances(user, y, &rm, &re);
    return re - TL_R_EARTH;
}

static double g_moon(double t, const double *y, void *user)
{
    (void)t;
    double rm, re;
    tl_cr3bp_distances(user, y, &rm, &re);
    return rm - TL_R_MOON;
}

/* The cosine of the angle between the radius from a primary on the X axis
 * at xb and the velocity (d(rho^2)/dt normalised), less 1e-6: a start at
 * a pericentre (cosine 0 to rounding) is then clearly before the root, not
 * on it (the solver refuses a root at the start), and the minimum found is
 * off by rho 1e-12/2 only. The 1 mm/s keeps it finite at rest. */
static double radial(const double *y, double xb)
{
    double dx = y[0] - xb;
    double r = sqrt(dx * dx + y[1] * y[1] + y[2] * y[2]);
    double v = sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5]);
    return (dx * y[3] + y[1] * y[4] + y[2] * y[5]) / (r * (v + 1e-3)) - 1e-6;
}

static double g_peri_earth(double t, const double *y, void *user)
{
    (void)t;
    return radial(y, ((const tl_cr3bp *)user)->x_earth);
}

static double g_peri_moon(double t, const double *y, void *user)
{
    (void)t;
    return radial(y, ((const tl_cr3bp *)user)->x_moon);
}

static const tl_event events[NEV] = {
    [EV_EARTH] = {"hits the Earth", g_earth, -1, 1},
    [EV_MOON] = {"hits the Moon", g_moon, -1, 1},
    [EV_PERI_EARTH] = {"closest to the Earth", g_peri_earth, +1, 0},
    [EV_PERI_MOON] = {"closest to the Moon", g_peri_moon, +1, 0},
};

typedef struct flight {
    const tl_cr3bp *m;
    tl_series *s;    /* rows of traj_cols, or NULL */
    tl_series *drift; /* rows of drift_cols, or NULL */
    double c0, drift_max;
    double min_moon, t_moon, min_earth, t_earth;
    int failed;      /* out of memory */
} flight;

static void closest(flight *f, double t, const double *y)
{
    double rm, re;
    tl_cr3bp_distances(f->m, y, &rm, &re);
    if (rm < f->min_moon) {
        f->min_moon = rm;
        f->t_moon = t;
    }
    if (re < f->min_earth) {
        f->min_earth = re;
        f->t_earth = t;
    }
}

static int sample(double t, const double *y, int event, void *ctx)
{
    flight *f = ctx;
    closest(f, t, y);
    double c = tl_cr3bp_jacobi(f->m, y);
    double dc = (c - f->c0) / fabs(f->c0);
    f->drift_max = fmax(f->drift_max, fabs(dc));
    if (event == EV_PERI_EARTH || event == EV_PERI_MOON)
        return 0; /* the closest approaches only, not rows */
    double v = sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5]);
    double row[NK] = {t, y[0], y[1], y[2], v, c, dc};
    double drow[2] = {t, dc};
    if ((f->s && tl_series_append(f->s, row) != TL_OK) ||
        (f->drift && tl_series_append(f->drift, drow) != TL_OK)) {
        f->failed = 1;
        return 1;
    }
    return 0;
}

/* One flight with method me (TL_METHOD_ACCURATE: CVODE, tight
 * tolerances; TL_METHOD_BOOK: RK4 with the given step). */
static tl_status fly(const tl_cr3bp *m, const double *si, const double *y0, tl_method me,
                     flight *f, tl_ode_report *rep, const tl_run_opts *opts, tl_error *err)
{
    f->m = m;
    f->c0 = tl_cr3bp_jacobi(m, y0);
    f->drift_max = 0;
    f->min_moon = f->min_earth = HUGE_VAL;
    f->t_moon = f->t_earth = 0;
    f->failed = 0;
    tl_ode_opts o;
    tl_ode_opts_default(&o);
    static const double atol[6] = {1e-4, 1e-4, 1e-4, 1e-10, 1e-10, 1e-10};
    o.method = me == TL_METHOD_BOOK ? TL_ODE_RK4 : TL_ODE_CVODE;
    o.rtol = 1e-13;
    o.atol_v = atol;
    o.rk4_step = si[P_STEP];
    o.out_step = si[P_DAYS] / si[P_SAMPLES];
    o.progress = opts ? opts->progress : NULL;
    o.progress_ctx = opts ? opts->progress_ctx : NULL;
    tl_cr3bp model = *m; /* the ODE layer's user data is not const */
    tl_ode_problem p = {6, 0.0, si[P_DAYS], y0, tl_cr3bp_rhs, &model, events, NEV, sample, f};
    return tl_ode_solve(&p, &o, rep, err);
}

static void report_bodies(const tl_cr3bp *m, tl_result *res)
{
    tl_result_set(res, O_EARTH_X, m->x_earth);
    tl_result_set(res, O_MOON_X, m->x_moon);
    tl_result_set(res, O_ZERO, 0.0);
    for (int k = 0; k < TL_NLIB; k++) {
        tl_libration l;
        tl_error err;
        if (k >= TL_L4)
            tl_cr3bp_triangular(m, k, &l);
        else if (tl_cr3bp_collinear_newton(m, k, 1e-6, 100, &l, &err) != TL_OK)
            continue;
        tl_result_set(res, (size_t)(O_L1X + 2 * k), l.x);
        tl_result_set(res, (size_t)(O_L1Y + 2 * k), l.y);
    }
}

static void report_flight(const tl_cr3bp *m, const flight *f, const tl_ode_report *rep,
                          tl_result *res)
{
    const double *y = rep->y_end;
    tl_result_set(res, O_T_END, rep->t_end);
    tl_result_set_text(res, O_STOP,
                       rep->stop_event == EV_EARTH  ? TL_N_("hit the Earth")
                       : rep->stop_event == EV_MOON ? TL_N_("hit the Moon")
                                                    : TL_N_("the time of flight reached"));
    tl_result_set_bool(res, O_HIT_EARTH, rep->stop_event == EV_EARTH);
    tl_result_set_bool(res, O_HIT_MOON, rep->stop_event == EV_MOON);
    for (int k = 0; k < 6; k++)
        tl_result_set(res, (size_t)(O_X + k), y[k]);
    tl_result_set(res, O_MIN_MOON, f->min_moon);
    tl_result_set(res, O_T_MIN_MOON, f->t_moon);
    tl_result_set(res, O_MIN_EARTH, f->min_earth);
    tl_result_set(res, O_T_MIN_EARTH, f->t_earth);
    tl_result_set(res, O_C0, f->c0);
    tl_result_set(res, O_C1, tl_cr3bp_jacobi(m, y));
    tl_result_set(res, O_DRIFT, f->drift_max);
    tl_result_set(res, O_STEPS, (double)rep->nsteps);
}

static tl_status compare(const tl_cr3bp *m, const double *si, const double *y0, tl_method me,
                         const tl_ode_report *rep, tl_result *res)
{
    flight g;
    tl_ode_report r2;
    tl_error err;
    memset(&g, 0, sizeof g);
    g.drift = tl_result_new_series(res, &series_defs[S_OTHER]);
    if (!g.drift)
        return res->status;
    tl_method other = me == TL_METHOD_BOOK ? TL_METHOD_ACCURATE : TL_METHOD_BOOK;
    if (fly(m, si, y0, other, &g, &r2, NULL, &err) != TL_OK)
        return g.failed ? tl_result_fail(res, TL_ENOMEM, "out of memory") : TL_OK;
    tl_result_set(res, O_DRIFT_OTHER, g.drift_max);
    if (fabs(r2.t_end - rep->t_end) <= 1e-6 * (1.0 + fabs(rep->t_end)))
        tl_result_set(res, O_DIFF_OTHER,
                      sqrt(pow(r2.y_end[0] - rep->y_end[0], 2) +
                           pow(r2.y_end[1] - rep->y_end[1], 2) +
                           pow(r2.y_end[2] - rep->y_end[2], 2)));
    return TL_OK;
}

/* The close-up shows the trajectory alone: a body or a libration point
 * gets its mark there (its near_* X set) only when it lies within the
 * trajectory's extent, widened by a tenth of it on each side. */
static void view_marks(const tl_series *s, tl_result *res)
{
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (size_t i = 0; i < s->nrows; i++)
        for (int k = 0; k < 2; k++) {
            double v = tl_series_get(s, i, (size_t)(K_X + k));
            lo[k] = fmin(lo[k], v);
            hi[k] = fmax(hi[k], v);
        }
    double pad = 0.1 * fmax(hi[0] - lo[0], hi[1] - lo[1]);
    static const size_t xs[7] = {O_EARTH_X, O_MOON_X, O_L1X, O_L2X, O_L3X, O_L4X, O_L5X};
    static const size_t ys[7] = {O_ZERO, O_ZERO, O_L1Y, O_L2Y, O_L3Y, O_L4Y, O_L5Y};
    for (int k = 0; k < 7; k++) {
        if (!tl_result_is_set(res, xs[k]))
            continue;
        double x = tl_result_get(res, xs[k]), y = tl_result_get(res, ys[k]);
        if (x >= lo[0] - pad && x <= hi[0] + pad && y >= lo[1] - pad && y <= hi[1] + pad)
            tl_result_set(res, (size_t)(O_NEAR_EARTH + k), x);
    }
}

static void model_of(const double *si, tl_cr3bp *m)
{
    tl_cr3bp_init(m, si[P_MU_MOON], si[P_MU_EARTH], TL_TWO_PI / si[P_PERIOD], si[P_D]);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    tl_cr3bp m;
    model_of(si, &m);
    double y0[6];
    start_state(&m, si, y0);
    tl_method me = opts->method == TL_METHOD_BOOK ? TL_METHOD_BOOK : TL_METHOD_ACCURATE;
    res->method = me == TL_METHOD_BOOK ? "book: RK4 with a fixed step"
                                       : "accurate: CVODE (Adams), rtol 1e-13";
    tl_result_set(res, O_X0, y0[0]);
    tl_result_set(res, O_Y0, y0[1]);
    tl_result_set(res, O_VX0, y0[3]);
    tl_result_set(res, O_VY0, y0[4]);
    report_bodies(&m, res);
    tl_libration l1;
    tl_error err;
    if (tl_cr3bp_collinear_newton(&m, TL_L1, 1e-6, 100, &l1, &err) == TL_OK) {
        double s[6] = {l1.x, 0, 0, 0, 0, 0};
        double cl1 = tl_cr3bp_jacobi(&m, s);
        tl_result_set(res, O_C_L1, cl1);
        tl_result_set_bool(res, O_BOUND, tl_cr3bp_jacobi(&m, y0) < cl1);
    }
    flight f;
    memset(&f, 0, sizeof f);
    f.s = tl_result_new_series(res, &series_defs[S_TRAJ]);
    if (!f.s)
        return res->status;
    tl_ode_report rep;
    tl_status st = fly(&m, si, y0, me, &f, &rep, opts, &err);
    if (f.failed)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    if (st != TL_OK)
        return tl_result_fail_error(res, &err);
    report_flight(&m, &f, &rep, res);
    view_marks(f.s, res);
    return si[P_COMPARE] > 0.5 ? compare(&m, si, y0, me, &rep, res) : TL_OK;
}

static tl_status check(const double *si, tl_error *err)
{
    double min_step = si[P_DAYS] / MAX_RK4_STEPS;
    tl_status st = tl_cr3bp_check(si[P_MU_MOON], si[P_MU_EARTH], si[P_PERIOD], si[P_D], err);
    if (st != TL_OK)
        return st;
    if (si[P_STEP] < min_step)
        return tl_error_set(err, TL_EINVAL,
                            "step = %g s: %g days need an RK4 step of at least %g s "
                            "(at most %g steps)",
                            si[P_STEP], si[P_DAYS] / TL_DAY_S, min_step, MAX_RK4_STEPS);
    if ((int)si[P_START] != START_CUSTOM)
        return TL_OK;
    tl_cr3bp m;
    model_of(si, &m);
    double rm, re;
    tl_cr3bp_distances(&m, si + P_X, &rm, &re);
    if (re <= TL_R_EARTH)
        return tl_error_set(err, TL_EINVAL,
                            "x, y, z: the start is %g km from the Earth's centre, inside the "
                            "Earth (R = %g km)",
                            re / 1e3, TL_R_EARTH / 1e3);
    if (rm <= TL_R_MOON)
        return tl_error_set(err, TL_EINVAL,
                            "x, y, z: the start is %g km from the Moon's centre, inside the "
                            "Moon (R = %g km)",
                            rm / 1e3, TL_R_MOON / 1e3);
    return TL_OK;
}

#define MARK(n) {"l" #n "_x", "L" #n, "l" #n "_y", NULL, NULL, 0}
static const tl_figure_def figures[] = {
    {.id = "trajectory",
     .title = "Trajectory in the rotating frame of the Earth and the Moon (2.80)",
     .kind = TL_FIG_ORBIT,
     .xlabel = "X",
     .ylabel = "Y",
     .ncurves = 1,
     .curves = {{"trajectory", "x", "y", "trajectory", 0, TL_CURVE_LINE, NULL, NULL, NULL,
                 NULL, NULL, NULL}},
     .nmarks = 8,
     .marks = {{"earth_x", "Earth", "bodies_y", NULL, NULL, 0},
               {"moon_x", "Moon", "bodies_y", NULL, NULL, 0},
               MARK(1), MARK(2), MARK(3), MARK(4), MARK(5),
               {NULL, "start", NULL, NULL, NULL, 0}}},
#define NEAR(n) {"near_l" #n "_x", "L" #n, "l" #n "_y", NULL, NULL, 0}
    {.id = "closeup",
     .title = "Trajectory close up, with the bodies and points in view",
     .kind = TL_FIG_ORBIT,
     .xlabel = "X",
     .ylabel = "Y",
     .ncurves = 1,
     .curves = {{"trajectory", "x", "y", "trajectory", 0, TL_CURVE_LINE, NULL, NULL, NULL,
                 NULL, NULL, NULL}},
     .nmarks = 8,
     .marks = {{"near_earth_x", "Earth", "bodies_y", NULL, NULL, 0},
               {"near_moon_x", "Moon", "bodies_y", NULL, NULL, 0},
               NEAR(1), NEAR(2), NEAR(3), NEAR(4), NEAR(5),
               {NULL, "start", NULL, NULL, NULL, 0}}},
    {.id = "jacobi",
     .title = "Drift of the Jacobi integral (2.84)",
     .kind = TL_FIG_LINE,
     .xlabel = "time t",
     .ylabel = "(C - C0)/|C0|",
     .y2label = "other method",
     .ncurves = 2,
     .curves = {{"trajectory", "t", "dc", "this method", 0, TL_CURVE_LINE, NULL, NULL, NULL,
                 NULL, NULL, NULL},
                {"other", "t", "dc", "the other method (right axis)", 1, TL_CURVE_DASHED, NULL,
                 NULL, NULL, NULL, NULL, NULL}}},
};

const tl_problem tl_problem_threebody = {
    .id = "threebody",
    .chapter = 2,
    .section = "2.7",
    .kind = "task",
    .title = "Restricted three-body problem: a flight in the Earth-Moon system",
    .title_ru = "Ограниченная круговая задача трех тел: полет в системе Земля-Луна",
    .about = "The equations (2.80) of the restricted circular three-body problem in the frame "
             "rotating with ω about the barycentre (the Earth at X3 < 0, the Moon at X2 > 0; "
             "without the ω²Z term of the print), integrated from a start: typed in (custom), "
             "at rest near L4, a lunar flyby from a 200 km perigee, or a 20 000 km orbit round "
             "the Moon with C below C(L1). Accurate: CVODE with rtol 1e-13; book: RK4 with the "
             "step Δt. The flight stops when it hits the Earth or the Moon. Reported: the end "
             "state, the closest approaches to both bodies, the Jacobi constant C = V² + 2U "
             "(2.84) at the start and the end and its drift max |C - C0|/|C0|, and, for the "
             "comparison, the other method's drift and end position. The task 2.26 data; ω is "
             "taken as given (0.3 % off Kepler's third law).",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    TL_METHODS_STANDARD,
};
