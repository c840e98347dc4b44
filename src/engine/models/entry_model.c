/* entry_model: the entry model of sections 4.3-4.4 and its integration,
 * shared by `entry` (LAB 5, 3-D), `entry2d` (task 4.4, planar) and the
 * chapter-5 problems that fly the same capsule.
 *
 * References (Savinov 2007; the inventory's corrected reading):
 *   (1.54) g = g0 (R/r)^2;  (1.64) rho = rho0 exp(-h/h_н);
 *   (4.2)  load factors;  (4.24)-(4.25) the 3-D equations of motion,
 *          corrected where the OCR prints "r' = -sigma_x g s0 ...": the
 *          first equation is V' and "g s0" is g0 q (q = rho V^2/2);
 *   (4.27) the planar case (OCR "v', R0, l"): V', theta', h' = V sin theta,
 *          L' = (V cos theta / r) R;
 *   (4.28)-(4.35) heat flux, total heat, wall temperature, ablation.
 * The lab's procedure (L3210-L3239): RK4 with dt = 1 s, gamma = const,
 * Q = sum f_k dt and delta = sum delta' dt. Here Q and delta are two more
 * components of the state, integrated by the same method (RK4 or CVODE):
 * the sums of the book are their rectangle-rule approximation.
 */
#include "models/entry_model.h"

#include <math.h>
#include <string.h>

#include "atmosphere.h"
#include "constants.h"
#include "gravity.h"

void tl_entry_model_book(tl_entry_model *m)
{
    m->R = TL_R_EARTH;             /* L3232 */
    m->density = tl_atm_density;   /* (1.64), L3218 */
    m->hn = TL_ATM_HN;             /* the scale height of tl_atm_density */
    m->gravity = tl_grav_height;   /* (1.54) */
    m->g0 = TL_G0;
    m->fk_coef = TL_FK_COEF;       /* (4.28) */
    m->fk_exp = TL_FK_EXP;
    m->sigma_sb = TL_STEFAN_BOLTZMANN; /* (4.30) */
}

/* (4.2) */
void tl_entry_load_factors(double sigma_x, double K, double q, double *nx,
                           double *ny, double *n)
{
    *nx = sigma_x * q;
    *ny = K * sigma_x * q;
    *n = sqrt(1.0 + K * K) * sigma_x * q;
}

/* (4.28) */
double tl_entry_heat_flux(const tl_entry_model *m, double rho, double rn,
                          double V)
{
    return m->fk_coef * sqrt(rho / rn) * pow(V, m->fk_exp);
}

/* (4.31) */
double tl_entry_equilibrium_temperature(const tl_entry_model *m, double fk,
                                        double eps)
{
    return pow(fk / (eps * m->sigma_sb), 0.25);
}

/* (4.33)-(4.34) */
double tl_entry_ablation_rate(const tl_entry_model *m,
                              const tl_entry_vehicle *v, double fk)
{
    double T2 = v->T_abl * v->T_abl;
    double fp = fk - v->eps * m->sigma_sb * T2 * T2; /* (4.33) */
    return fp > 0.0 ? fp / (v->rho_m * v->H_abl) : 0.0; /* (4.34) */
}

/* ---- roll programs (4.26) ------------------------------------------- */

tl_status tl_roll_table_check(const tl_roll_table *tab, tl_error *err)
{
    if (!tab || tab->n < 1 || tab->n > TL_ROLL_TABLE_MAX || !tab->t || !tab->gamma)
        return tl_error_set(err, TL_EINVAL,
                            "roll table: %zu nodes; allowed 1 to %d",
                            tab ? tab->n : 0, TL_ROLL_TABLE_MAX);
    for (size_t i = 0; i < tab->n; i++) {
        if (!isfinite(tab->t[i]) || !isfinite(tab->gamma[i]))
            return tl_error_set(err, TL_EINVAL,
                                "roll table: node %zu (t = %.10g s, gamma = %.10g deg) is not finite",
                                i + 1, tab->t[i], tab->gamma[i] * TL_RAD2DEG);
        if (fabs(tab->gamma[i]) > TL_TWO_PI)
            return tl_error_set(err, TL_EINVAL,
                                "roll table: node %zu: gamma = %.10g deg is out of range: "
                                "allowed -360 <= gamma <= 360 deg",
                                i + 1, tab->gamma[i] * TL_RAD2DEG);
        if (i > 0 && !(tab->t[i] > tab->t[i - 1]))
            return tl_error_set(err, TL_EINVAL,
                                "roll table: node %zu: t = %.10g s is not after t = %.10g s of "
                                "node %zu (times must increase)",
                                i + 1, tab->t[i], tab->t[i - 1], i);
    }
    return TL_OK;
}

/* (4.26) gamma(t): linear between nodes (binary search), held at the ends. */
double tl_roll_table_at(const tl_roll_table *tab, double t)
{
    size_t lo = 0, hi = tab->n - 1;
    if (t <= tab->t[0])
        return tab->gamma[0];
    if (t >= tab->t[hi])
        return tab->gamma[hi];
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (tab->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    double w = (t - tab->t[lo]) / (tab->t[hi] - tab->t[lo]);
    return tab->gamma[lo] + w * (tab->gamma[hi] - tab->gamma[lo]);
}

static double roll_at(const tl_entry_case *c, double t)
{
    return c->table ? tl_roll_table_at(c->table, t) : c->roll;
}

/* ---- the state and the point quantities ------------------------------ */

/* The state layouts of the header (TL_EY_*, TL_EY2_*), by short names. */
enum {
    Y_V = TL_EY_V, Y_TH = TL_EY_THETA, Y_PSI = TL_EY_PSI, Y_H = TL_EY_H,
    Y_LAM = TL_EY_LAMBDA, Y_PHI = TL_EY_PHI, Y_Q = TL_EY_Q, Y_DEL = TL_EY_DELTA,
    NY3 = TL_EY_N3
};
enum {
    Y2_V = TL_EY2_V, Y2_TH = TL_EY2_THETA, Y2_H = TL_EY2_H, Y2_LAM = TL_EY2_LAMBDA,
    Y2_Q = TL_EY2_Q, Y2_DEL = TL_EY2_DELTA, NY2 = TL_EY_N2
};

typedef struct ent_state {
    double V, theta, psi, h, lambda, phi, Q, delta;
} ent_state;

static void unpack(int planar, const double *y, ent_state *s)
{
    if (planar) {
        *s = (ent_state){y[Y2_V], y[Y2_TH], 0.0, y[Y2_H], y[Y2_LAM], 0.0, y[Y2_Q], y[Y2_DEL]};
    } else {
        *s = (ent_state){y[Y_V], y[Y_TH], y[Y_PSI], y[Y_H], y[Y_LAM], y[Y_PHI], y[Y_Q], y[Y_DEL]};
    }
}

static void pack(int planar, const ent_state *s, double *y)
{
    if (planar) {
        y[Y2_V] = s->V, y[Y2_TH] = s->theta, y[Y2_H] = s->h, y[Y2_LAM] = s->lambda;
        y[Y2_Q] = s->Q, y[Y2_DEL] = s->delta;
    } else {
        y[Y_V] = s->V, y[Y_TH] = s->theta, y[Y_PSI] = s->psi, y[Y_H] = s->h;
        y[Y_LAM] = s->lambda, y[Y_PHI] = s->phi, y[Y_Q] = s->Q, y[Y_DEL] = s->delta;
    }
}

/* What the lab computes at every point (L3214-L3232). */
typedef struct ent_point {
    double r, g, rho, q, gamma, nx, ny, n, fk, Teq, Tw, ddot;
} ent_point;

static void point_at(const tl_entry_case *c, double t, const ent_state *s, ent_point *p)
{
    const tl_entry_model *m = &c->model;
    p->r = m->R + s->h;
    p->g = m->gravity(s->h);                                /* (1.54) */
    p->rho = m->density(s->h);                              /* (1.64) */
    p->q = tl_dynamic_pressure(p->rho, s->V);               /* q = rho V^2/2 */
    p->gamma = roll_at(c, t);                               /* (4.26) */
    tl_entry_load_factors(c->veh.sigma_x, c->veh.K, p->q, &p->nx, &p->ny, &p->n); /* (4.2) */
    p->fk = tl_entry_heat_flux(m, p->rho, c->veh.rn, s->V); /* (4.28) */
    p->Teq = tl_entry_equilibrium_temperature(m, p->fk, c->veh.eps); /* (4.31) */
    p->Tw = p->Teq < c->veh.T_abl ? p->Teq : c->veh.T_abl;  /* (4.32) */
    p->ddot = tl_entry_ablation_rate(m, &c->veh, p->fk);    /* (4.33)-(4.34) */
}

/* Mutable context of one integration (on the caller's stack). */
typedef struct sim_ctx {
    const tl_entry_case *c;
    tl_series *print, *full;
    tl_entry_out *out;
    double thr;       /* eps sigma T_р^4: the heat flux at which ablation starts */
    int ablating;
    long last_print;  /* index k of the last print row (t = k print_dt) */
    int singular;     /* 1: (4.25) singular (vertical flight, pole) */
    double t_sing;
    double h_low;     /* lowest height so far: the progress made */
    int cancelled;    /* 1: the progress callback asked to stop */
    tl_status st;     /* first append failure */
    /* The last model evaluation, by (t, y): the three events that need
     * the model (ablation, the two maxima), the rhs and the sample at one
     * point share it (an RK4 step end, a CVODE root-function call). */
    int have;
    double mt, my[NY3];
    ent_state ms, md;
    ent_point mp;
    int mrc;
    long nmodel;      /* model evaluations made */
} sim_ctx;

/* (4.24)-(4.25) or (4.27): the derivatives of the state s with its point
 * quantities p. */
static int derivs_at(const tl_entry_case *c, const ent_state *s, const ent_point *p,
                     ent_state *d)
{
    double ct = cos(s->theta), st = sin(s->theta);
    double drag = c->veh.sigma_x * c->model.g0 * p->q;  /* X/m = sigma_x g0 q, (4.3) */
    double lift = c->veh.K * drag;                      /* Y/m = K sigma_x g0 q */
    if (!(s->V > 0.0) || fabs(ct) < 1e-9 || (!c->planar && fabs(cos(s->phi)) < 1e-9))
        return -1;
    d->V = -drag - p->g * st;                                      /* (4.25) V' */
    d->theta = (lift * cos(p->gamma) - p->g * ct) / s->V + s->V * ct / p->r; /* theta' */
    d->h = s->V * st;                                              /* (4.24) r' */
    if (c->planar) {
        d->psi = d->phi = 0.0;
        d->lambda = s->V * ct / p->r;                              /* (4.27) L'/R */
    } else {
        d->psi = -lift * sin(p->gamma) / (s->V * ct)
                 - s->V * ct / p->r * cos(s->psi) * tan(s->phi);  /* (4.25) psi' */
        d->lambda = s->V * ct * cos(s->psi) / (p->r * cos(s->phi)); /* (4.24) */
        d->phi = s->V * ct * sin(s->psi) / p->r;                   /* (4.24) */
    }
    d->Q = p->fk;       /* (4.29) */
    d->delta = p->ddot; /* (4.35) */
    return 0;
}

/* (4.24)-(4.25) or (4.27) at t. */
static int derivs(const tl_entry_case *c, double t, const ent_state *s, ent_state *d)
{
    ent_point p;
    point_at(c, t, s, &p);
    return derivs_at(c, s, &p, d);
}

/* The model at (t, y): the state, its point quantities and derivatives
 * (x->ms, x->mp, x->md; x->mrc nonzero where (4.25) is singular),
 * evaluated once per point. */
static void model_at(sim_ctx *x, double t, const double *y)
{
    size_t n = x->c->planar ? NY2 : NY3;
    if (x->have && t == x->mt && memcmp(y, x->my, n * sizeof *y) == 0)
        return;
    x->have = 1;
    x->mt = t;
    memcpy(x->my, y, n * sizeof *y);
    unpack(x->c->planar, y, &x->ms);
    point_at(x->c, t, &x->ms, &x->mp);
    x->mrc = derivs_at(x->c, &x->ms, &x->mp, &x->md);
    x->nmodel++;
}

/* (4.24)-(4.25) or (4.27), with (4.29) and (4.35) */
int tl_entry_rates(const tl_entry_case *c, double t, const double *y, double *ydot)
{
    ent_state s, d;
    unpack(c->planar, y, &s);
    if (derivs(c, t, &s, &d) != 0)
        return -1;
    pack(c->planar, &d, ydot);
    return 0;
}

static int rhs(double t, const double *y, double *yd, void *u)
{
    sim_ctx *x = u;
    model_at(x, t, y);
    if (x->mrc != 0) {
        /* recoverable: CVODE retries a smaller step; RK4 stops */
        x->singular = 1;
        x->t_sing = t;
        return 1;
    }
    pack(x->c->planar, &x->md, yd);
    return 0;
}

/* ---- events ------------------------------------------------------------ */

enum { EV_END, EV_SKIP, EV_ABL, EV_QMAX, EV_FKMAX, NEV };

static double state_h(const sim_ctx *x, const double *y)
{
    return y[x->c->planar ? Y2_H : Y_H];
}

/* "altitude reaches h_k" */
static double ev_end(double t, const double *y, void *u)
{
    (void)t;
    const sim_ctx *x = u;
    return state_h(x, y) - x->c->hk;
}

/* "back above the entry altitude": a skip-out, 1 m above h0 so that the
 * start (g = 0 there) is not an event */
static double ev_skip(double t, const double *y, void *u)
{
    (void)t;
    const sim_ctx *x = u;
    return state_h(x, y) - (x->c->h0 + 1.0);
}

/* (4.32) T_w = T_р: f_k = eps sigma T_р^4 */
static double ev_abl(double t, const double *y, void *u)
{
    sim_ctx *x = u;
    model_at(x, t, y);
    return x->mp.fk / x->thr - 1.0;
}

/* d ln q/dt = rho'/rho + 2 V'/V with rho'/rho = -h'/h_н (1.64); with a
 * constant sigma_x and K the load factor (4.2) is proportional to q. */
static double dlog(sim_ctx *x, double t, const double *y, double kv, double krho)
{
    model_at(x, t, y);
    if (x->mrc != 0)
        return 1.0; /* the rhs reports the failure */
    return -krho * x->md.h / x->c->model.hn + kv * x->md.V / x->ms.V;
}

static double ev_qmax(double t, const double *y, void *u)
{
    return dlog(u, t, y, 2.0, 1.0);
}

/* (4.28): d ln f_k/dt = rho'/(2 rho) + 3.25 V'/V */
static double ev_fkmax(double t, const double *y, void *u)
{
    sim_ctx *x = u;
    return dlog(u, t, y, x->c->model.fk_exp, 0.5);
}

static const tl_event events[NEV] = {
    [EV_END] = {"altitude reaches h_k", ev_end, -1, 1},
    [EV_SKIP] = {"skip-out: back above the entry altitude", ev_skip, +1, 1},
    [EV_ABL] = {"wall reaches the destruction temperature", ev_abl, 0, 0},
    [EV_QMAX] = {"load factor maximum", ev_qmax, -1, 0},
    [EV_FKMAX] = {"heat flux maximum", ev_fkmax, -1, 0},
};

/* ---- series ------------------------------------------------------------ */

#define COL_T {"t", "time t", "s", 1.0}
#define COL_V {"V", "speed V", "m/s", 1.0}
#define COL_TH {"theta", "flight-path angle θ", "deg", TL_DEG2RAD}
#define COL_H {"h", "altitude h", "km", 1e3}
#define COL_L {"L", "downrange L = λR", "km", 1e3}
#define COL_REST                                                  \
    {"q", "dynamic pressure q", "kPa", 1e3},                      \
    {"g", "gravity g", "m/s²", 1.0},                              \
    {"rho", "density ρ", "kg/m³", 1.0},                           \
    {"n", "load factor n", "", 1.0},                              \
    {"nx", "load factor n_x", "", 1.0},                           \
    {"ny", "load factor n_y", "", 1.0},                           \
    {"fk", "heat flux f_k", "kW/m²", 1e3},                        \
    {"Tw", "wall temperature T_w", "K", 1.0},                     \
    {"Q", "heat Q", "MJ/m²", 1e6},                                \
    {"ddot", "ablation rate δ'", "mm/s", 1e-3},                   \
    {"delta", "ablated thickness δ", "mm", 1e-3},                 \
    {"gamma", "roll γ", "deg", TL_DEG2RAD}

const tl_column tl_entry_cols3[] = {
    COL_T, COL_V, COL_TH,
    {"psi", "heading ψ", "deg", TL_DEG2RAD},
    COL_H,
    {"lambda", "longitude λ", "deg", TL_DEG2RAD},
    {"phi", "latitude φ", "deg", TL_DEG2RAD},
    COL_L,
    {"Lc", "crossrange L_c = φR", "km", 1e3},
    COL_REST,
};
const tl_column tl_entry_cols2[] = {COL_T, COL_V, COL_TH, COL_H, COL_L, COL_REST};

const tl_column *tl_entry_columns(int planar, size_t *ncols)
{
    *ncols = planar ? TL_ENTRY_NCOLS2 : TL_ENTRY_NCOLS3;
    return planar ? tl_entry_cols2 : tl_entry_cols3;
}

static void make_row(const sim_ctx *x, double t, const ent_state *s, const ent_point *p,
                       double *row)
{
    const double R = x->c->model.R;
    size_t k = 0;
    row[k++] = t;
    row[k++] = s->V;
    row[k++] = s->theta;
    if (!x->c->planar)
        row[k++] = s->psi;
    row[k++] = s->h;
    if (!x->c->planar) {
        row[k++] = s->lambda;
        row[k++] = s->phi;
    }
    row[k++] = s->lambda * R; /* L = lambda R (L3236) */
    if (!x->c->planar)
        row[k++] = s->phi * R; /* L_бок = phi R */
    double rest[] = {p->q,  p->g,  p->rho, p->n,    p->nx,      p->ny,
                     p->fk, p->Tw, s->Q,   p->ddot, s->delta, p->gamma};
    for (size_t i = 0; i < sizeof rest / sizeof rest[0]; i++)
        row[k++] = rest[i];
}

static void track_maxima(sim_ctx *x, double t, const ent_point *p)
{
    tl_entry_out *o = x->out;
    if (p->n > o->n_max)
        o->n_max = p->n, o->t_n_max = t;
    if (p->nx > o->nx_max)
        o->nx_max = p->nx;
    if (p->q > o->q_max)
        o->q_max = p->q;
    if (p->fk > o->fk_max)
        o->fk_max = p->fk, o->t_fk_max = t;
    if (p->Teq > o->Teq_max)
        o->Teq_max = p->Teq;
}

/* (4.32): ablation starts and ends where T_w = T_р; the crossings of a
 * continuous f_k alternate, each reported once by the ODE layer. */
static void ablation_event(sim_ctx *x, double t)
{
    tl_entry_out *o = x->out;
    if (!x->ablating) {
        if (o->nabl == 0)
            o->t1 = t;
        o->nabl++;
        x->ablating = 1;
    } else {
        o->t2 = t;
        x->ablating = 0;
    }
}

/* Print rows at t = k print_dt (the ODE samples every dt, a divisor of
 * print_dt) and at the end. */
static int print_due(sim_ctx *x, double t, int ev)
{
    double k = floor(t / x->c->print_dt + 0.5);
    int on_grid = fabs(t - k * x->c->print_dt) <= 1e-6 * fmax(1.0, t);
    int end = ev == EV_END || ev == EV_SKIP;
    if ((on_grid && (long)k > x->last_print) || end) {
        if (on_grid)
            x->last_print = (long)k;
        return 1;
    }
    return 0;
}

/* The fraction of the height to lose, (h0 - h_min)/(h0 - hk), on the
 * case's progress range. The flight ends at hk (or earlier), so this is a
 * real fraction of the way; it never goes back on a climb. */
static int report_progress(sim_ctx *x, double t, double h)
{
    const tl_entry_case *c = x->c;
    if (!c->progress)
        return 0;
    if (h < x->h_low)
        x->h_low = h;
    double f = (c->h0 - x->h_low) / (c->h0 - c->hk);
    double lo = c->progress_from, hi = c->progress_to;
    if (lo == 0.0 && hi == 0.0)
        hi = 1.0;
    f = lo + (hi - lo) * fmin(1.0, fmax(0.0, f));
    if (c->progress(c->progress_ctx, f, (long)floor(t / c->dt + 0.5), NAN) != 0)
        x->cancelled = 1;
    return x->cancelled;
}

static int sample(double t, const double *y, int ev, void *u)
{
    sim_ctx *x = u;
    double row[32];
    model_at(x, t, y);
    ent_state s = x->ms;
    ent_point p = x->mp;
    make_row(x, t, &s, &p, row);
    if (ev == EV_ABL)
        ablation_event(x, t);
    track_maxima(x, t, &p);
    if (x->full && tl_series_append(x->full, row) != TL_OK)
        x->st = TL_ENOMEM;
    if (x->print && print_due(x, t, ev) && tl_series_append(x->print, row) != TL_OK)
        x->st = TL_ENOMEM;
    if (x->st != TL_OK)
        return 1;
    return report_progress(x, t, s.h);
}

/* ---- the integration ---------------------------------------------------- */

static void out_init(tl_entry_out *o)
{
    memset(o, 0, sizeof *o);
    o->t1 = o->t2 = NAN;
    o->V_exit = NAN;
    o->n_max = o->nx_max = o->q_max = o->fk_max = o->Teq_max = -1.0;
}

static void out_final(const sim_ctx *x, const tl_ode_report *rep)
{
    tl_entry_out *o = x->out;
    ent_state s;
    unpack(x->c->planar, rep->y_end, &s);
    o->t_end = rep->t_end;
    o->V_end = s.V;
    o->theta_end = s.theta;
    o->psi_end = s.psi;
    o->h_end = s.h;
    o->lambda_end = s.lambda;
    o->phi_end = s.phi;
    o->L = s.lambda * x->c->model.R;
    o->Lc = s.phi * x->c->model.R;
    o->Q = s.Q;
    o->delta = s.delta;
    if (x->ablating)
        o->t2 = rep->t_end; /* still ablating at h_k: the interval ends there */
    o->Tw_max = o->Teq_max < x->c->veh.T_abl ? o->Teq_max : x->c->veh.T_abl;
    o->nsteps = rep->nsteps;
    o->nrhs = rep->nrhs;
    o->nevents = rep->nevents;
    o->nmodel = x->nmodel;
}

static void ode_setup(const tl_entry_case *c, tl_ode_opts *o, double *atol)
{
    tl_ode_opts_default(o);
    o->method = c->method;
    o->rtol = c->rtol > 0.0 ? c->rtol : 1e-9;
    double k = o->rtol / 1e-9; /* the absolute tolerances go with rtol */
    if (c->planar) {
        double a[NY2] = {1e-6, 1e-10, 1e-4, 1e-12, 1e-3, 1e-12};
        for (size_t i = 0; i < NY2; i++)
            atol[i] = k * a[i];
    } else {
        double a[NY3] = {1e-6, 1e-10, 1e-10, 1e-4, 1e-12, 1e-12, 1e-3, 1e-12};
        for (size_t i = 0; i < NY3; i++)
            atol[i] = k * a[i];
    }
    o->atol_v = atol;
    o->functional = 1; /* non-stiff: Adams with fixed-point iteration */
    o->restart = 1u << EV_ABL; /* the ablation rate (4.34) switches there: a kink */
    o->rk4_step = c->dt;
    o->out_step = c->dt;
    /* progress comes from the samples (every dt), as a fraction of the
     * height to lose: not from the ODE layer's t/tmax */
    o->progress = NULL;
    o->progress_ctx = NULL;
}

static tl_status finish(const sim_ctx *x, const tl_ode_report *rep, tl_status st,
                        tl_error *err)
{
    const tl_entry_case *c = x->c;
    tl_entry_out *o = x->out;
    if (x->st != TL_OK)
        return tl_error_set(err, x->st, "out of memory");
    if (x->cancelled)
        return tl_error_set(err, TL_ECANCEL, "stopped by the progress callback at t = %.9g s",
                            rep->t_end);
    if (st != TL_OK && x->singular)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "the trajectory became vertical (|θ| = 90°)%s at t = %.6g s, "
                            "where the equations (4.25) are singular",
                            c->planar ? "" : TL_N_(" or reached a pole"), x->t_sing);
    if (st != TL_OK)
        return st;
    if (rep->stop_event == EV_SKIP) {
        o->skip_out = 1;
        o->V_exit = o->V_end;
        return tl_error_set(err, TL_EINFEASIBLE,
                            "skip-out: the vehicle left the atmosphere at t = %.6g s, climbing "
                            "back above h0 = %.6g km at V = %.6g m/s, θ = %.4g°; it does not reach "
                            "hk = %.6g km (steeper entry, less lift or a larger roll)",
                            o->t_end, c->h0 / 1e3, o->V_end, o->theta_end * TL_RAD2DEG,
                            c->hk / 1e3);
    }
    if (rep->stop_event != EV_END)
        return tl_error_set(err, TL_EINFEASIBLE,
                            "hk = %.6g km not reached within tmax = %.6g s (h = %.6g km, "
                            "V = %.6g m/s at the end): raise tmax",
                            c->hk / 1e3, c->tmax, o->h_end / 1e3, o->V_end);
    return TL_OK;
}

tl_status tl_entry_simulate(const tl_entry_case *c, tl_series *print, tl_series *full,
                            tl_entry_out *out, tl_error *err)
{
    double T2 = c->veh.T_abl * c->veh.T_abl;
    sim_ctx x = {.c = c, .print = print, .full = full, .out = out, .last_print = -1,
                 .h_low = c->h0,
                 .thr = c->veh.eps * c->model.sigma_sb * T2 * T2};
    out_init(out);
    ent_state s0 = {c->V0, c->theta0, 0.0, c->h0, 0.0, 0.0, 0.0, 0.0};
    ent_point p0;
    point_at(c, 0.0, &s0, &p0);
    if (p0.fk > x.thr) { /* already ablating at the entry point */
        x.ablating = 1;
        out->nabl = 1;
        out->t1 = 0.0;
    }
    double y0[NY3], atol[NY3];
    pack(c->planar, &s0, y0);
    tl_ode_opts o;
    ode_setup(c, &o, atol);
    tl_ode_problem prob = {.n = c->planar ? NY2 : NY3, .t0 = 0.0, .tmax = c->tmax,
                           .y0 = y0, .rhs = rhs, .user = &x, .events = events,
                           .nevents = NEV, .sample = sample, .sample_ctx = &x};
    tl_ode_report rep;
    tl_status st = tl_ode_solve(&prob, &o, &rep, err);
    out_final(&x, &rep);
    return finish(&x, &rep, st, err);
}

