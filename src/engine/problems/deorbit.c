/* deorbit: the exo-atmospheric segment of the descent, sections 4.1-4.2
 * of the book, tasks 4.1-4.2.
 *
 * Given the initial orbit (p, e), the true anomaly eta of the burn point
 * and the braking impulse dv at the angle chi from the direction opposite
 * to V0, it computes:
 *   - the state after the burn, (4.10) and (4.4)-(4.5);
 *   - the entry speed and angle at the conventional atmosphere boundary
 *     r_атм = R + h_атм, (4.6)-(4.9);
 *   - the flight time and central angle of the arc to the boundary, from
 *     the two-body relations (the post-burn conic and Kepler's equation);
 *   - the steepest entry (4.11), found numerically: the best chi for the
 *     given dv and eta (task 4.1), and the best burn point eta with it;
 *   - the inverse task 4.2: the retro impulse (chi = 0) at eta giving the
 *     required entry angle, and the smallest dv over chi and eta.
 * A burn whose conic does not reach r_атм is an infeasible run (status
 * TL_EINFEASIBLE) whose message gives the perigee and the dv needed.
 *
 * Sign convention. Section 4.2 alone counts theta > 0 for descent (L2935);
 * the formulas below are written in that convention (suffix _d), as
 * printed. Everything shown (summary, series) uses the program's single
 * convention, theta < 0 for descent. (4.10) as printed, tg theta0 =
 * e sin eta/(1 + e cos eta), is the chapter-2 (climb-positive) angle; in
 * 4.2's convention it is the negative of that, which is what is used.
 * chi > 0 turns the impulse towards the Earth (Delta theta_d > 0, (4.5)).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h> /* snprintf into memory only */
#include <string.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"
#include "problem.h"

enum { P_P, P_E, P_ETA, P_DV, P_CHI, P_HATM, P_THREQ, NP };

static const tl_param_def params[NP] = {
    [P_P] = {"p", "focal parameter of the initial orbit", "p", "km", 1e3, 6671, 0, 1e6,
             TL_P_MIN_OPEN | TL_P_KEY, NULL},
    [P_E] = {"e", "eccentricity of the initial orbit", "e", "", 1.0, 0, 0, 1,
             TL_P_MAX_OPEN | TL_P_KEY, NULL},
    [P_ETA] = {"eta", "true anomaly of the burn point", "η", "deg", TL_DEG2RAD, 180, 0, 360,
               TL_P_KEY, NULL},
    [P_DV] = {"dv", "braking impulse", "ΔV", "m/s", 1.0, 100, 0, 20000, TL_P_KEY, NULL},
    [P_CHI] = {"chi", "impulse angle from -V0 (> 0: towards the Earth)", "χ", "deg",
               TL_DEG2RAD, 0, -180, 180, TL_P_KEY, NULL},
    [P_HATM] = {"h_atm", "altitude of the atmosphere boundary", "h_atm", "km", 1e3, 120, 0, 1000,
                TL_P_MIN_OPEN, NULL},
    [P_THREQ] = {"theta_req", "required entry angle for the inverse task 4.2 (< 0)", "θ_e",
                 "deg", TL_DEG2RAD, -2, -89, 0, TL_P_MAX_OPEN, NULL},
};

/* The declared outputs (the summary, in its order). */
enum {
    O_R0,
    O_H_BURN,
    O_V0,
    O_THETA0,
    O_V1,
    O_DTHETA,
    O_THETA1,
    O_P1,
    O_E1,
    O_HP1,
    O_R_ATM,
    O_V_IN,
    O_THETA_IN,
    O_ARC,
    O_T_ARC,
    O_T_ARC_MIN,
    O_CHI_OPT,
    O_THETA_IN_OPT,
    O_ETA_BEST,
    O_CHI_BEST,
    O_THETA_IN_BEST,
    O_DV_RETRO,
    O_V_IN_RETRO,
    O_DV_MIN,
    O_CHI_DV_MIN,
    O_ETA_DV_MIN,
    O_BURN_X,
    O_BURN_Y,
    O_ENTRY_X,
    O_ENTRY_Y,
    O_R,
    NOUT
};

static const tl_output_def outputs[NOUT] = {
    [O_R0] = {"r0", "radius of the burn point r0 (4.10)", "km", 1e3, TL_VAL_NUMBER},
    [O_H_BURN] = {"h_burn", "altitude of the burn point", "km", 1e3, TL_VAL_NUMBER},
    [O_V0] = {"V0", "speed before the burn V0 (4.10)", "m/s", 1.0, TL_VAL_NUMBER},
    [O_THETA0] = {"theta0", "flight-path angle before the burn θ0",
                  "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_V1] = {"V1", "speed after the burn V1 (4.4)", "m/s", 1.0, TL_VAL_NUMBER},
    [O_DTHETA] = {"dtheta", "change of the flight-path angle Δθ (4.5)",
                  "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_THETA1] = {"theta1", "flight-path angle after the burn θ1",
                  "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_P1] = {"p1", "focal parameter after the burn", "km", 1e3, TL_VAL_NUMBER},
    [O_E1] = {"e1", "eccentricity after the burn", "", 1.0, TL_VAL_NUMBER},
    [O_HP1] = {"hp1", "perigee altitude after the burn", "km", 1e3, TL_VAL_NUMBER},
    [O_R_ATM] = {"r_atm", "radius of the boundary r_atm", "km", 1e3, TL_VAL_NUMBER},
    [O_V_IN] = {"V_in", "entry speed V_e (4.6)", "m/s", 1.0, TL_VAL_NUMBER},
    [O_THETA_IN] = {"theta_in", "entry angle θ_e (4.8)-(4.9), < 0 descending",
                    "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_ARC] = {"arc", "central angle of the exo-atmospheric arc", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_T_ARC] = {"t_arc", "flight time to the boundary", "s", 1.0, TL_VAL_NUMBER},
    [O_T_ARC_MIN] = {"t_arc_min", "flight time to the boundary", "min", 60.0, TL_VAL_NUMBER},
    [O_CHI_OPT] = {"chi_opt", "steepest entry at this η and ΔV: χ (4.11), task 4.1",
                   "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_THETA_IN_OPT] = {"theta_in_opt", "its entry angle θ_e", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_ETA_BEST] = {"eta_best", "steepest entry over η and χ at this ΔV: η (4.11)",
                    "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_CHI_BEST] = {"chi_best", "... and χ", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_THETA_IN_BEST] = {"theta_in_best", "... its entry angle θ_e",
                         "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_DV_RETRO] = {"dv_retro", "task 4.2: retro impulse (χ = 0) giving θ_req",
                    "m/s", 1.0, TL_VAL_NUMBER},
    [O_V_IN_RETRO] = {"V_in_retro", "task 4.2: its entry speed V_e", "m/s", 1.0, TL_VAL_NUMBER},
    [O_DV_MIN] = {"dv_min", "smallest impulse over χ and η giving θ_req",
                  "m/s", 1.0, TL_VAL_NUMBER},
    [O_CHI_DV_MIN] = {"chi_dv_min", "... its χ", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_ETA_DV_MIN] = {"eta_dv_min", "... its η", "deg", TL_DEG2RAD, TL_VAL_NUMBER},
    [O_BURN_X] = {"burn_x", "burn point x", "km", 1e3, TL_VAL_NUMBER},
    [O_BURN_Y] = {"burn_y", "burn point y", "km", 1e3, TL_VAL_NUMBER},
    [O_ENTRY_X] = {"entry_x", "entry point x", "km", 1e3, TL_VAL_NUMBER},
    [O_ENTRY_Y] = {"entry_y", "entry point y", "km", 1e3, TL_VAL_NUMBER},
    [O_R] = {"R", "radius of the Earth", "km", 1e3, TL_VAL_NUMBER},
};

static const tl_column sweep_cols[] = {
    {"chi", "impulse angle χ", "deg", TL_DEG2RAD},
    {"th_1", "θ_e at ΔV", "deg", TL_DEG2RAD},
    {"th_1_5", "θ_e at 1.5 ΔV", "deg", TL_DEG2RAD},
    {"th_2", "θ_e at 2 ΔV", "deg", TL_DEG2RAD},
    {"th_3", "θ_e at 3 ΔV", "deg", TL_DEG2RAD},
};
static const tl_column xy_cols[] = {
    {"x", "x", "km", 1e3},
    {"y", "y", "km", 1e3},
};


/* The declared series. */
enum { S_SWEEP, S_ORBIT, S_DESCENT, S_BOUNDARY, NSERIES };
static const tl_series_def series[NSERIES] = {
    [S_SWEEP] = {"sweep", "Entry angle θ_e against the impulse angle χ (4.9)", sweep_cols, 5},
    [S_ORBIT] = {"orbit", "initial orbit", xy_cols, 2},
    [S_DESCENT] = {"descent", "descent arc", xy_cols, 2},
    [S_BOUNDARY] = {"boundary", "atmosphere boundary", xy_cols, 2},
};

/* ---- the book's relations -------------------------------------------- */

/* Motion at the burn point (4.10): radius, speed, flight-path angle in
 * 4.2's convention (> 0 descending). */
typedef struct burn_point {
    double r0, V0, th0_d;
} burn_point;

static burn_point point_on_orbit(double p, double e, double eta)
{
    burn_point b;
    double d = 1.0 + e * cos(eta);
    b.r0 = p / d;                                              /* (4.10) */
    b.th0_d = -tl_flight_path_angle(e, eta);                   /* (4.10), 4.2's sign */
    b.V0 = sqrt(TL_MU_EARTH / p) * sqrt(1.0 + e * e + 2.0 * e * cos(eta)); /* (4.10) [corr] */
    return b;
}

/* (4.8)-(4.9): xi = (2 mu/r0)(r~ - 1), r~ = r0/r_атм. */
static double xi_of(double r0, double r_atm)
{
    return 2.0 * TL_MU_EARTH / r0 * (r0 / r_atm - 1.0);
}

/* (4.9) cos theta_вх for the impulse (dv, chi) at the burn point b; a
 * value > 1 means the conic does not reach r_атм. NAN where the motion
 * would reverse (V0 - dv cos chi <= 0, outside the assumption of (4.5))
 * or where the burn point is not above the boundary. */
static double cos_entry(const burn_point *b, double r_atm, double dv, double chi)
{
    if (!(b->V0 - dv * cos(chi) > 0.0) || !(b->r0 > r_atm))
        return NAN;
    double rt = b->r0 / r_atm, xi = xi_of(b->r0, r_atm);
    double num = b->V0 * cos(b->th0_d) - dv * cos(chi - b->th0_d);
    return rt * num / sqrt(b->V0 * b->V0 + dv * dv - 2.0 * b->V0 * dv * cos(chi) + xi);
}

/* After the burn (4.4)-(4.5), and at the boundary (4.6), (4.8). */
typedef struct after_burn {
    double V1, dth_d, th1_d; /* (4.4), (4.5) */
    double V_in, cos_in;     /* (4.6), (4.8) */
} after_burn;

static after_burn apply_burn(const burn_point *b, double r_atm, double dv, double chi)
{
    after_burn a;
    double rt = b->r0 / r_atm, xi = xi_of(b->r0, r_atm);
    a.V1 = sqrt(b->V0 * b->V0 + dv * dv - 2.0 * b->V0 * dv * cos(chi)); /* (4.4) */
    a.dth_d = a.V1 > 0.0 ? asin(dv * sin(chi) / a.V1) : 0.0;            /* (4.5) */
    a.th1_d = b->th0_d + a.dth_d;
    a.V_in = sqrt(a.V1 * a.V1 + xi);                                     /* (4.6) */
    a.cos_in = rt * a.V1 * cos(a.th1_d) / a.V_in;                        /* (4.8) */
    return a;
}

/* ---- the exo-atmospheric arc: the post-burn conic (two-body) ---------- */

typedef struct arc {
    double p, e, a;      /* conic; a < 0 for a hyperbola */
    double nu0, nu_in;   /* true anomalies at the burn and the entry point */
    double omega;        /* angle of its perigee from the initial perigee */
    double rp;           /* perigee radius */
    double time;         /* flight time, s */
    int reaches;
} arc;

/* Time from perigee to true anomaly nu (continuous in nu for an ellipse). */
static double time_since_perigee(const arc *c, double nu)
{
    if (fabs(c->e - 1.0) < 1e-9) { /* parabola: Barker's equation */
        double D = tan(0.5 * nu);
        return 0.5 * sqrt(c->p * c->p * c->p / TL_MU_EARTH) * (D + D * D * D / 3.0);
    }
    if (c->e < 1.0) { /* (2.42), Kepler's equation (2.45) */
        double E = tl_eccentric_from_true(nu, c->e);
        return (E - c->e * sin(E)) / tl_mean_motion(c->a, TL_MU_EARTH);
    }
    /* hyperbola: tanh(F/2) = sqrt((e-1)/(e+1)) tan(nu/2), M = e sinh F - F */
    double F = 2.0 * atanh(sqrt((c->e - 1.0) / (c->e + 1.0)) * tan(0.5 * nu));
    return (c->e * sinh(F) - F) / sqrt(TL_MU_EARTH / (-c->a * -c->a * -c->a));
}

static arc arc_to_boundary(const burn_point *b, const after_burn *ab, double eta,
                           double r_atm)
{
    arc c = {0};
    double th1 = -ab->th1_d;                                 /* climb-positive */
    double h = tl_area_constant(b->r0, ab->V1, th1);         /* (2.4) */
    double vr = ab->V1 * sin(th1);                           /* radial speed, up + */
    tl_conic_from_rvtheta(b->r0, ab->V1, th1, TL_MU_EARTH, &c.p, &c.e); /* (2.15)-(2.18) */
    c.a = fabs(c.e - 1.0) < 1e-9 ? INFINITY : c.p / (1.0 - c.e * c.e);  /* (2.24), (2.32) */
    c.rp = tl_periapsis(c.p, c.e);                           /* (2.20) */
    c.nu0 = atan2(h * vr / TL_MU_EARTH, c.p / b->r0 - 1.0);
    c.omega = eta - c.nu0;
    c.reaches = ab->cos_in <= 1.0 && c.rp <= r_atm && !(c.e >= 1.0 && vr > 0.0);
    if (!c.reaches)
        return c;
    double ce = c.e > 0.0 ? (c.p / r_atm - 1.0) / c.e : 1.0;
    c.nu_in = -acos(fmin(1.0, fmax(-1.0, ce))); /* descending: sin nu < 0 */
    if (c.nu_in < c.nu0)
        c.nu_in += TL_TWO_PI; /* passes the apogee first */
    c.time = time_since_perigee(&c, c.nu_in) - time_since_perigee(&c, c.nu0);
    return c;
}

/* ---- the steepest entry (4.11), numerically ---------------------------- */

/* Golden-section minimum of f on [a, b] to |b - a| < tol. */
typedef double (*scalar_fn)(double x, const void *ctx);

static double golden_min(scalar_fn f, const void *ctx, double a, double b, double tol)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = f(x1, ctx), f2 = f(x2, ctx);
    for (int it = 0; it < 200 && b - a > tol; it++) {
        if (f1 <= f2) {
            b = x2, x2 = x1, f2 = f1;
            x1 = b - g * (b - a), f1 = f(x1, ctx);
        } else {
            a = x1, x1 = x2, f1 = f2;
            x2 = a + g * (b - a), f2 = f(x2, ctx);
        }
    }
    return 0.5 * (a + b);
}

/* A grid scan of n points on [a, b] and a golden-section refinement in
 * the cell around the best point (NaN values count as infinitely bad). */
static double scan_min(scalar_fn f, const void *ctx, double a, double b, int n, double tol)
{
    double best = INFINITY, xb = a, h = (b - a) / (n - 1);
    for (int i = 0; i < n; i++) {
        double x = a + h * i, v = f(x, ctx);
        if (v < best)
            best = v, xb = x;
    }
    double lo = fmax(a, xb - h), hi = fmin(b, xb + h);
    double x = golden_min(f, ctx, lo, hi, tol);
    double v = f(x, ctx);
    return v < best ? x : xb;
}

/* The searches' progress: reported once per burn point tried (each a
 * scan over chi) and once per bisection step of the inverse task, whose
 * number is known; a nonzero answer stops every search at once. */
typedef struct search {
    const tl_run_opts *opts;
    double frac; /* the fraction of the work done so far */
    long step;   /* bisection step of the inverse task */
    double nsteps; /* ... and their number */
    int stop;    /* 1: the progress callback asked to stop */
} search;

/* The inverse task's share of the work starts here (the steepest entry
 * over eta before it takes about a tenth). */
#define INV_FROM 0.1

/* Whether to stop now (reporting progress unless already stopped). */
static int search_tick(search *s)
{
    if (!s || s->stop)
        return s ? s->stop : 0;
    if (s->opts->progress && s->opts->progress(s->opts->progress_ctx, s->frac, s->step, NAN))
        s->stop = 1;
    return s->stop;
}

typedef struct opt_ctx {
    double p, e, eta, r_atm, dv, chi;
    search *s; /* may be NULL: no reports */
} opt_ctx;

static double nan_big(double v)
{
    return isnan(v) ? INFINITY : v;
}

static double cos_of_chi(double chi, const void *u)
{
    const opt_ctx *o = u;
    burn_point b = point_on_orbit(o->p, o->e, o->eta);
    return nan_big(cos_entry(&b, o->r_atm, o->dv, chi));
}

/* (4.11) first condition: the chi of the steepest entry at eta. On a
 * circular orbit (4.9) is even in chi: the tie goes to chi >= 0, the
 * impulse tilted towards the Earth, which enters on the shorter arc. */
static double best_chi(const opt_ctx *o)
{
    double chi = scan_min(cos_of_chi, o, -TL_PI, TL_PI, 181, 1e-10);
    if (chi < 0.0 && cos_of_chi(-chi, o) <= cos_of_chi(chi, o) + 1e-15)
        chi = -chi;
    return chi;
}

static double cos_of_eta(double eta, const void *u)
{
    opt_ctx o = *(const opt_ctx *)u;
    if (search_tick(o.s))
        return INFINITY;
    o.eta = eta;
    return cos_of_chi(best_chi(&o), &o);
}

/* (4.11) both conditions: the steepest entry over chi and eta. For a
 * circular orbit every burn point is the same: eta is kept. */
static void best_chi_eta(const opt_ctx *o, double *chi, double *eta)
{
    opt_ctx w = *o;
    if (o->e > 0.0)
        w.eta = scan_min(cos_of_eta, o, 0.0, TL_TWO_PI, 37, 1e-9);
    *eta = w.eta;
    *chi = best_chi(&w);
}

/* ---- the inverse task 4.2 -------------------------------------------- */

/* Bisection for the smallest x in [lo, hi] with f(x) <= target, f
 * decreasing (NaN counts as above target). */
static double bisect_down(scalar_fn f, const void *ctx, double lo, double hi, double target,
                          double tol)
{
    for (int it = 0; it < 200 && hi - lo > tol; it++) {
        double m = 0.5 * (lo + hi), v = f(m, ctx);
        if (v <= target)
            hi = m;
        else
            lo = m;
    }
    return hi;
}

static double cos_retro(double dv, const void *u)
{
    const opt_ctx *o = u;
    burn_point b = point_on_orbit(o->p, o->e, o->eta);
    return nan_big(cos_entry(&b, o->r_atm, dv, 0.0));
}

static double cos_best(double dv, const void *u)
{
    opt_ctx o = *(const opt_ctx *)u;
    double chi, eta;
    if (o.s) { /* one call per bisection step: the end is known */
        o.s->step++;
        o.s->frac = INV_FROM + (1.0 - INV_FROM) * fmin(1.0, (double)o.s->step / o.s->nsteps);
    }
    if (search_tick(o.s))
        return INFINITY;
    o.dv = dv;
    best_chi_eta(&o, &chi, &eta);
    o.eta = eta;
    return cos_of_chi(chi, &o);
}

/* ---- the run ----------------------------------------------------------- */

static tl_status check(const double *si, tl_error *err)
{
    double r_atm = TL_R_EARTH + si[P_HATM];
    burn_point b = point_on_orbit(si[P_P], si[P_E], si[P_ETA]);
    if (!(b.r0 > r_atm))
        return tl_error_set(err, TL_EINVAL,
                            "eta = %.10g deg puts the burn point at h = %.6g km: it must be above "
                            "h_atm = %.10g km",
                            si[P_ETA] * TL_RAD2DEG, (b.r0 - TL_R_EARTH) / 1e3, si[P_HATM] / 1e3);
    if (!(b.V0 - si[P_DV] * cos(si[P_CHI]) > 0.0))
        return tl_error_set(err, TL_EINVAL,
                            "dv = %.10g m/s at chi = %.10g deg reverses the motion: V0 - dv cos chi "
                            "= %.6g m/s must be > 0 (the assumption of (4.5); V0 = %.6g m/s)",
                            si[P_DV], si[P_CHI] * TL_RAD2DEG, b.V0 - si[P_DV] * cos(si[P_CHI]),
                            b.V0);
    return TL_OK;
}

static double cos_of_dv(double dv, const void *u)
{
    const opt_ctx *o = u;
    burn_point b = point_on_orbit(o->p, o->e, o->eta);
    return nan_big(cos_entry(&b, o->r_atm, dv, o->chi));
}

/* The smallest dv at this chi that reaches r_атм, or NaN if none does. */
static double dv_to_reach(const double *si)
{
    burn_point b = point_on_orbit(si[P_P], si[P_E], si[P_ETA]);
    double c = cos(si[P_CHI]);
    double hi = c > 0.0 ? b.V0 / c * (1.0 - 1e-12) : 3.0 * b.V0;
    opt_ctx o = {si[P_P], si[P_E], si[P_ETA], TL_R_EARTH + si[P_HATM], 0.0, si[P_CHI], NULL};
    for (int i = 1; i <= 400; i++) {
        double dv = hi * i / 400.0;
        if (cos_of_dv(dv, &o) <= 1.0)
            return bisect_down(cos_of_dv, &o, hi * (i - 1) / 400.0, dv, 1.0, 1e-6);
    }
    return NAN;
}

static tl_status not_reaching(const double *si, const arc *c, tl_result *res)
{
    double need = dv_to_reach(si);
    tl_error e;
    tl_error_set(&e, TL_EINFEASIBLE,
                 "the burn does not reach the atmosphere: after dv = %.6g m/s at chi = %.6g "
                 "deg the perigee is at h = %.6g km, above h_atm = %.6g km; ",
                 si[P_DV], si[P_CHI] * TL_RAD2DEG, (c->rp - TL_R_EARTH) / 1e3,
                 si[P_HATM] / 1e3);
    /* the advice is a clause of its own, so it is said in the user's
     * language with the rest */
    if (isfinite(need))
        tl_error_add(&e, "the smallest dv that reaches it at this chi is %.6g m/s", need);
    else
        tl_error_add(&e, "no dv at this chi reaches it");
    return tl_result_fail_error(res, &e);
}

/* Entry angle (shown convention, < 0) at (dv, chi), NaN if not reaching. */
static double theta_in_shown(const burn_point *b, double r_atm, double dv, double chi)
{
    double c = cos_entry(b, r_atm, dv, chi);
    return isnan(c) || c > 1.0 ? NAN : -acos(c);
}

/* The figure "entry angle against chi for several dv" ((4.9), L2963):
 * chi over [-180, 180] deg in 1-deg steps and the given chi itself, so
 * that the curve of the given dv has at least the given (reaching) point. */
static tl_status sweep(const double *si, const burn_point *b, tl_result *res)
{
    static const double mult[] = {1.0, 1.5, 2.0, 3.0};
    tl_series *s = tl_result_new_series(res, &series[S_SWEEP]);
    if (!s)
        return TL_ENOMEM;
    double r_atm = TL_R_EARTH + si[P_HATM], given = si[P_CHI];
    int done = 0;
    for (int i = 0; i <= 360; i++) {
        double chi = (-180.0 + i) * TL_DEG2RAD;
        if (!done && given <= chi + 1e-12) {
            done = 1;
            if (given < chi - 1e-12)
                i--, chi = given; /* the given chi first, the grid point next */
        }
        double row[5] = {chi};
        for (int k = 0; k < 4; k++)
            row[k + 1] = theta_in_shown(b, r_atm, mult[k] * si[P_DV], chi);
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    return TL_OK;
}

/* Points of the conic (p, e, omega) for true anomalies nu0..nu1. */
static tl_status conic_series(size_t which, double p, double e, double omega, double nu0,
                              double nu1, int n, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series[which]);
    if (!s)
        return TL_ENOMEM;
    for (int i = 0; i < n; i++) {
        double nu = nu0 + (nu1 - nu0) * i / (n - 1), r = tl_conic_radius(p, e, nu);
        double row[2] = {r * cos(omega + nu), r * sin(omega + nu)};
        if (tl_series_append(s, row) != TL_OK)
            return TL_ENOMEM;
    }
    return TL_OK;
}

/* Shown angles are climb-positive; 0.0 - x also keeps -0 from showing. */
static void summary_burn(const double *si, const burn_point *b, const after_burn *a,
                         const arc *c, tl_result *r)
{
    tl_result_set(r, O_R0, b->r0);
    tl_result_set(r, O_H_BURN, b->r0 - TL_R_EARTH);
    tl_result_set(r, O_V0, b->V0);
    tl_result_set(r, O_THETA0, 0.0 - b->th0_d);
    tl_result_set(r, O_V1, a->V1);
    tl_result_set(r, O_DTHETA, 0.0 - a->dth_d);
    tl_result_set(r, O_THETA1, 0.0 - a->th1_d);
    tl_result_set(r, O_P1, c->p);
    tl_result_set(r, O_E1, c->e);
    tl_result_set(r, O_HP1, c->rp - TL_R_EARTH);
    tl_result_set(r, O_R_ATM, TL_R_EARTH + si[P_HATM]);
    tl_result_set(r, O_V_IN, a->V_in);
    tl_result_set(r, O_THETA_IN, -acos(a->cos_in));
    tl_result_set(r, O_ARC, c->nu_in - c->nu0);
    tl_result_set(r, O_T_ARC, c->time);
    tl_result_set(r, O_T_ARC_MIN, c->time);
}

static void summary_optimum(const double *si, const burn_point *b, search *s, tl_result *r)
{
    double r_atm = TL_R_EARTH + si[P_HATM];
    opt_ctx o = {si[P_P], si[P_E], si[P_ETA], r_atm, si[P_DV], 0.0, s};
    double chi = best_chi(&o), chi2, eta2;
    best_chi_eta(&o, &chi2, &eta2);
    if (s->stop)
        return; /* cancelled: nothing found */
    burn_point b2 = point_on_orbit(si[P_P], si[P_E], eta2);
    tl_result_set(r, O_CHI_OPT, chi);
    tl_result_set(r, O_THETA_IN_OPT, theta_in_shown(b, r_atm, si[P_DV], chi));
    tl_result_set(r, O_ETA_BEST, eta2);
    tl_result_set(r, O_CHI_BEST, chi2);
    tl_result_set(r, O_THETA_IN_BEST, theta_in_shown(&b2, r_atm, si[P_DV], chi2));
}

static void summary_inverse(const double *si, const burn_point *b, search *s, tl_result *r)
{
    double r_atm = TL_R_EARTH + si[P_HATM], target = cos(si[P_THREQ]);
    opt_ctx o = {si[P_P], si[P_E], si[P_ETA], r_atm, 0.0, 0.0, s};
    /* retro (chi = 0): cos theta_вх falls from its dv = 0 value to 0 as dv -> V0 */
    double dv = bisect_down(cos_retro, &o, 0.0, b->V0 * (1.0 - 1e-12), target, 1e-7);
    after_burn a = apply_burn(b, r_atm, dv, 0.0);
    tl_result_set(r, O_DV_RETRO, dv);
    tl_result_set(r, O_V_IN_RETRO, a.V_in);
    s->frac = INV_FROM;
    s->nsteps = dv > 1e-4 ? ceil(log2(dv / 1e-4)) : 1.0; /* the bisection's steps */
    double dvm = bisect_down(cos_best, &o, 0.0, dv, target, 1e-4), chi, eta;
    if (s->stop)
        return;
    o.dv = dvm;
    best_chi_eta(&o, &chi, &eta);
    if (s->stop)
        return;
    tl_result_set(r, O_DV_MIN, dvm);
    tl_result_set(r, O_CHI_DV_MIN, chi);
    tl_result_set(r, O_ETA_DV_MIN, eta);
}

static void summary_points(const burn_point *b, const arc *c, double eta, double r_atm,
                           tl_result *r)
{
    double ang = c->omega + c->nu_in;
    tl_result_set(r, O_BURN_X, b->r0 * cos(eta));
    tl_result_set(r, O_BURN_Y, b->r0 * sin(eta));
    tl_result_set(r, O_ENTRY_X, r_atm * cos(ang));
    tl_result_set(r, O_ENTRY_Y, r_atm * sin(ang));
    tl_result_set(r, O_R, TL_R_EARTH);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    /* closed-form relations and searches: one method */
    search s = {.opts = opts};
    res->method = "closed form (4.4)-(4.10), two-body arc; (4.11) and task 4.2 by grid "
                  "scan, golden section and bisection";
    double r_atm = TL_R_EARTH + si[P_HATM];
    burn_point b = point_on_orbit(si[P_P], si[P_E], si[P_ETA]);
    after_burn a = apply_burn(&b, r_atm, si[P_DV], si[P_CHI]);
    arc c = arc_to_boundary(&b, &a, si[P_ETA], r_atm);
    if (!c.reaches)
        return not_reaching(si, &c, res);
    summary_burn(si, &b, &a, &c, res);
    summary_optimum(si, &b, &s, res);
    if (!s.stop)
        summary_inverse(si, &b, &s, res);
    if (s.stop)
        return tl_result_fail(res, TL_ECANCEL, "cancelled");
    summary_points(&b, &c, si[P_ETA], r_atm, res);
    if (sweep(si, &b, res) != TL_OK ||
        conic_series(S_ORBIT, si[P_P], si[P_E], 0.0, 0.0, TL_TWO_PI, 361, res) != TL_OK ||
        conic_series(S_DESCENT, c.p, c.e, c.omega, c.nu0, c.nu_in, 181, res) != TL_OK ||
        conic_series(S_BOUNDARY, r_atm, 0.0, 0.0, 0.0, TL_TWO_PI, 361, res) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const tl_figure_def figures[] = {
    {.id = "chi",
     .title = "Entry angle θ_e against the impulse angle χ (4.9)",
     .kind = TL_FIG_LINE,
     .xlabel = "impulse angle χ",
     .ylabel = "entry angle θ_e",
     .ncurves = 4,
     .curves = {{"sweep", "chi", "th_1", "ΔV", 0},
                {"sweep", "chi", "th_1_5", "1.5 ΔV", 0},
                {"sweep", "chi", "th_2", "2 ΔV", 0},
                {"sweep", "chi", "th_3", "3 ΔV", 0}},
     .nmarks = 1,
     .marks = {{"chi_opt", "steepest at ΔV"}}},
    {.id = "orbit",
     .title = "Initial orbit and the descent arc to the atmosphere boundary",
     .kind = TL_FIG_ORBIT,
     .xlabel = "x",
     .ylabel = "y",
     .ncurves = 3,
     .curves = {{"orbit", "x", "y", "initial orbit", 0},
                {"descent", "x", "y", "descent arc", 0},
                {"boundary", "x", "y", "atmosphere boundary", 0}},
     .nmarks = 2,
     .marks = {{"burn_x", "burn", "burn_y"}, {"entry_x", "entry", "entry_y"}},
     .body_radius = "R",
     .body_label = "Earth"},
};

/* The book prints no numbers for tasks 4.1-4.2 (L2981-L2983): the presets
 * fly a 300 km circular orbit with the boundary at 120 km (L2849), and for
 * task 4.1 an impulse large enough that the steepest entry is not the
 * pure retro burn (below about 455 m/s it is: chi = 0). */
static const tl_preset presets[] = {
    {.id = "4.1",
     .title = "The impulse angle of the steepest entry from a circular orbit",
     .statement = "A capsule on a circular orbit of radius r0 brakes with an impulse ΔV at the "
                  "angle χ from the direction opposite to its velocity. For given ΔV and r_atm, "
                  "find the angle χ that gives the steepest entry, the largest |θ_e| (4.9), "
                  "(4.11). Here: a 300 km orbit, ΔV = 500 m/s, the boundary at 120 km.",
     .values = "p=6671 e=0 eta=180 dv=500 chi=0 h_atm=120",
     .method = NULL},
    {.id = "4.2",
     .title = "The retro impulse for a required entry angle",
     .statement = "From a circular orbit of radius r0, with r̃ = r0/r_atm known, find the "
                  "braking impulse ΔV directed against the velocity (χ = 0) that gives a "
                  "required entry angle θ_e, and the entry speed V_e. Here: a 300 km orbit, "
                  "the boundary at 120 km (r̃ = 1.0277), θ_e = -2°.",
     .values = "p=6671 e=0 eta=180 chi=0 h_atm=120 theta_req=-2",
     .method = NULL},
};

const tl_problem tl_problem_deorbit = {
    .id = "deorbit",
    .chapter = 4,
    .section = "4.2",
    .kind = "task",
    .title = "Deorbit burn and the entry conditions (tasks 4.1-4.2)",
    .title_ru = "Расчет внеатмосферного участка траектории",
    .about = "From the initial orbit (p, e), the burn point η and the braking impulse ΔV at the "
             "angle χ from -V0: the state before the burn (4.10) and after it (4.4)-(4.5), "
             "the entry speed and angle at the boundary h_atm (4.6)-(4.9), and the flight "
             "time and central "
             "angle of the arc (two-body relations). The steepest entry (4.11) over χ (task "
             "4.1) and over η, and the inverse task 4.2 (the impulse for a required entry "
             "angle), are found numerically. Sign convention: θ < 0 is descent everywhere "
             "shown (section 4.2 of the book counts descent positive); χ > 0 turns the impulse "
             "towards the Earth. A burn that does not reach the atmosphere is reported as an "
             "infeasible run with the perigee and the impulse needed.",
    .params = params,
    .nparams = NP,
    .variant_file = NULL,
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NOUT,
    .series = series,
    .nseries = NSERIES,
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
