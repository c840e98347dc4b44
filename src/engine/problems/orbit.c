/* orbit: the two-body calculator of sections 2.1-2.3, tasks 2.1-2.13 and
 * 2.16 (L1236-L1248, L1364-L1369, L1436-L1438, L1629).
 *
 * The orbit is given one of seven ways (the choice `from`; only the
 * parameters of the chosen way are read):
 *   state     r, V, theta at a point K        (2.15)-(2.18), (2.48)
 *   state_h   the same with the altitude h     (task 2.5)
 *   point_p   r, theta and p at K              p = r nu cos^2 theta (L1116)
 *   apsides   r_a, r_pi                        (2.26); K is the perigee
 *   speeds    V_a, V_pi                        (2.40); K is the perigee
 *   vector    r, V in the absolute frame       (2.3), (2.9)-(2.15)
 *   elements  p, e, i, Omega, omega, eta       (2.16), (2.49)-(2.50)
 * The planar ways put the orbit in the equatorial plane of the absolute
 * frame with the perigee on the x axis (i = Omega = omega = 0) and K on
 * the ascending branch when theta > 0.
 *
 * From the conic (p, e) and K it gives the apsides (2.20)-(2.21), a
 * (2.24)/(2.32), T (2.47), the apsis speeds (2.40), the constants h (2.2)
 * and C (2.4), the class (section 2.2: elliptic, circular, parabolic,
 * hyperbolic; ballistic when r_pi < R + h_atm, L1190), for an open conic
 * V_inf (2.29), the impact parameter d = b (2.34), C = d V_inf (L1232),
 * and the effective radius of task 2.7; the speed and path angle at a
 * query altitude (task 2.1); the synodic period (task 2.12); the arc
 * above an altitude h_c and its surface range (task 2.5); the new p and e
 * when V_pi grows by dv_pi (task 2.16); and K as a state vector and as
 * elements (tasks 2.8, 2.13).
 */
#include <math.h>
#include <stddef.h>

#include "conics.h"
#include "constants.h"
#include "kepler.h"
#include "problem.h"
#include "vecmat.h"

enum { F_STATE, F_STATE_H, F_POINT_P, F_APSIDES, F_SPEEDS, F_VECTOR, F_ELEMENTS, NF };

static const tl_choice from_options[NF] = {
    {"state", "a point: radius r, speed V, flight-path angle θ", F_STATE},
    {"state_h", "a point: altitude h, speed V, flight-path angle θ", F_STATE_H},
    {"point_p", "a point: radius r, flight-path angle θ, and the focal parameter p", F_POINT_P},
    {"apsides", "the apsides r_a, r_π", F_APSIDES},
    {"speeds", "the speeds at the apsides V_a, V_π", F_SPEEDS},
    {"vector", "a state vector x, y, z, V_x, V_y, V_z (absolute frame)", F_VECTOR},
    {"elements", "the elements p, e, i, Ω, ω, η", F_ELEMENTS},
};

enum {
    P_FROM, P_R, P_H, P_V, P_THETA, P_P, P_RA, P_RPI, P_VA, P_VPI,
    P_X, P_Y, P_Z, P_VX, P_VY, P_VZ, P_E, P_I, P_RAAN, P_ARGP, P_ETA,
    P_HATM, P_HQ, P_HC, P_DVPI, NP
};

#define LEN(nm, lab, sym, def, lo, flags) {nm, lab, sym, "km", 1e3, def, lo, 1e7, flags, NULL}
#define SPEED(nm, lab, sym, def) {nm, lab, sym, "m/s", 1.0, def, 0, 1e5, TL_P_MIN_OPEN, NULL}
#define COMP(nm, lab, sym, unit, scale, def, big) {nm, lab, sym, unit, scale, def, -(big), big, 0, NULL}
#define ANG(nm, lab, sym, def, lo, hi) {nm, lab, sym, "deg", TL_DEG2RAD, def, lo, hi, 0, NULL}

static const tl_param_def params[NP] = {
    [P_FROM] = {"from", "the orbit is given by", "", "", 1.0, F_STATE, 0, NF - 1, TL_P_KEY,
                NULL, NULL, TL_PK_CHOICE, from_options, NF},
    [P_R] = LEN("r", "from=state, point_p: radius of the point K", "r", 7972, 0, TL_P_MIN_OPEN),
    [P_H] = LEN("h", "from=state_h: altitude of the point K", "h", 59, 0, 0),
    [P_V] = SPEED("V", "from=state, state_h: speed at K", "V", 4763),
    [P_THETA] = {"theta", "from=state, state_h, point_p: flight-path angle at K (> 0 climbing)", "θ",
                 "deg", TL_DEG2RAD, 0, -90, 90, TL_P_MIN_OPEN | TL_P_MAX_OPEN, NULL},
    [P_P] = LEN("p", "from=point_p, elements: focal parameter", "p", 8000, 0, TL_P_MIN_OPEN),
    [P_RA] = LEN("r_a", "from=apsides: apocentre radius", "r_a", 8000, 0, TL_P_MIN_OPEN),
    [P_RPI] = LEN("r_pi", "from=apsides: pericentre radius", "r_π", 7000, 0, TL_P_MIN_OPEN),
    [P_VA] = SPEED("V_a", "from=speeds: speed at the apocentre", "V_a", 6000),
    [P_VPI] = SPEED("V_pi", "from=speeds: speed at the pericentre", "V_π", 8000),
    [P_X] = COMP("x", "from=vector: position x", "x", "km", 1e3, 8000, 1e7),
    [P_Y] = COMP("y", "from=vector: position y", "y", "km", 1e3, 0, 1e7),
    [P_Z] = COMP("z", "from=vector: position z", "z", "km", 1e3, 0, 1e7),
    [P_VX] = COMP("vx", "from=vector: velocity V_x", "V_x", "m/s", 1.0, 0, 1e5),
    [P_VY] = COMP("vy", "from=vector: velocity V_y", "V_y", "m/s", 1.0, 3938, 1e5),
    [P_VZ] = COMP("vz", "from=vector: velocity V_z", "V_z", "m/s", 1.0, 6829, 1e5),
    [P_E] = {"e", "from=elements: eccentricity", "e", "", 1.0, 0.1, 0, 100, 0, NULL},
    [P_I] = ANG("i", "from=elements: inclination", "i", 60, 0, 180),
    [P_RAAN] = ANG("raan", "from=elements: longitude of the ascending node", "Ω", 30, 0, 360),
    [P_ARGP] = ANG("argp", "from=elements: argument of perigee", "ω", 30, 0, 360),
    [P_ETA] = ANG("eta", "from=elements: true anomaly of K", "η", 0, -360, 360),
    [P_HATM] = {"h_atm", "top of the atmosphere (ballistic below it)", "h_atm", "km", 1e3, 100,
                0, 1000, 0, NULL},
    [P_HQ] = {"h_query", "task 2.1: altitude where V and θ are asked", "h_K", "km", 1e3, 429,
              0, 1e7, 0, NULL},
    [P_HC] = {"h_c", "task 2.5: altitude of the ends of the arc (0: the surface)", "h_c", "km", 1e3, 0, 0,
              1e7, 0, NULL},
    [P_DVPI] = {"dv_pi", "task 2.16: increase of the pericentre speed", "ΔV_π", "m/s", 1.0, 0,
                -1e5, 1e5, 0, NULL},
};


enum {
    O_CLASS, O_BALLISTIC, O_HITS, O_SATELLITE,
    O_P, O_E, O_A, O_RPI, O_HPI, O_RA, O_HA, O_T, O_VPI, O_VA, O_ENERGY, O_C, O_NU,
    O_R0, O_H0, O_V0, O_TH0,
    O_VINF, O_D, O_REFF,
    O_I, O_RAAN, O_ARGP, O_ETA,
    O_X, O_Y, O_Z, O_VX, O_VY, O_VZ,
    O_Q_REACHED, O_VQ, O_THQ, O_ETAQ,
    O_TSYN, O_EAST,
    O_ARC, O_RANGE, O_TARC,
    O_P2, O_E2, O_DP, O_DE,
    O_R, O_KX, O_KY, O_PIX, O_PIY, O_AX, O_AY, O_QX, O_QY, O_C1X, O_C1Y, O_C2X, O_C2Y,
    NO
};


static const tl_output_def outputs[NO] = {
    [O_CLASS] = {"class", "class of the trajectory (section 2.2)", "", 1.0, TL_VAL_TEXT},
    [O_BALLISTIC] = TL_OUT_BOOL("ballistic", "ballistic: r_π < R + h_atm, meets the atmosphere"),
    [O_HITS] = TL_OUT_BOOL("hits_earth", "meets the Earth: r_π < R"),
    [O_SATELLITE] = TL_OUT_BOOL("satellite", "a satellite orbit: closed, r_π >= R + h_atm (L1190)"),
    [O_P] = TL_OUT_KM("p", "focal parameter p (2.15)"),
    [O_E] = TL_OUT("e", "eccentricity e (2.15)", "", 1.0),
    [O_A] = TL_OUT_KM("a", "semi-major axis a (2.24), (2.32)"),
    [O_RPI] = TL_OUT_KM("r_pi", "pericentre radius r_π (2.20)"),
    [O_HPI] = TL_OUT_KM("h_pi", "pericentre altitude"),
    [O_RA] = TL_OUT_KM("r_a", "apocentre radius r_a (2.21)"),
    [O_HA] = TL_OUT_KM("h_a", "apocentre altitude"),
    [O_T] = TL_OUT("T", "period T (2.47)", "min", 60.0),
    [O_VPI] = TL_OUT_MS("V_pi", "pericentre speed V_π (2.40)"),
    [O_VA] = TL_OUT_MS("V_a", "apocentre speed V_a (2.40)"),
    [O_ENERGY] = TL_OUT("energy", "energy constant h (2.2)", "km²/s²", 1e6),
    [O_C] = TL_OUT("C", "area constant C (2.4)", "km²/s", 1e6),
    [O_NU] = TL_OUT("nu", "relative speed ν = V²r/μ at K (2.17)", "", 1.0),
    [O_R0] = TL_OUT_KM("r_K", "radius at K"),
    [O_H0] = TL_OUT_KM("h_K", "altitude at K"),
    [O_V0] = TL_OUT_MS("V_K", "speed at K"),
    [O_TH0] = TL_OUT_DEG("theta_K", "flight-path angle at K (2.48)"),
    [O_VINF] = TL_OUT_MS("V_inf", "hyperbolic excess speed V_∞ (2.29)"),
    [O_D] = TL_OUT_KM("d", "impact parameter d = b (2.34), C = d V_∞"),
    [O_REFF] = TL_OUT_KM("r_eff", "effective radius of the Earth for this V_∞ (task 2.7)"),
    [O_I] = TL_OUT_DEG("i", "inclination i"),
    [O_RAAN] = TL_OUT_DEG("raan", "longitude of the ascending node Ω"),
    [O_ARGP] = TL_OUT_DEG("argp", "argument of perigee ω"),
    [O_ETA] = TL_OUT_DEG("eta", "true anomaly of K η"),
    [O_X] = TL_OUT_KM("x", "position of K: x (absolute frame)"),
    [O_Y] = TL_OUT_KM("y", "position of K: y"),
    [O_Z] = TL_OUT_KM("z", "position of K: z"),
    [O_VX] = TL_OUT_MS("vx", "velocity at K: V_x"),
    [O_VY] = TL_OUT_MS("vy", "velocity at K: V_y"),
    [O_VZ] = TL_OUT_MS("vz", "velocity at K: V_z"),
    [O_Q_REACHED] = TL_OUT_BOOL("query_reached", "the orbit reaches the altitude h_K (task 2.1)"),
    [O_VQ] = TL_OUT_MS("V_query", "speed at h_K (2.2)"),
    [O_THQ] = TL_OUT_DEG("theta_query", "flight-path angle at h_K, climbing (-θ descending) (2.4)"),
    [O_ETAQ] = TL_OUT_DEG("eta_query", "true anomaly at h_K, climbing (2.16)"),
    [O_TSYN] = TL_OUT("T_syn", "synodic period over the rotating Earth (task 2.12)", "h", 3600.0),
    [O_EAST] = TL_OUT_BOOL("moves_east", "the sub-satellite point moves eastward"),
    [O_ARC] = TL_OUT_DEG("arc", "central angle of the arc above h_c (task 2.5)"),
    [O_RANGE] = TL_OUT_KM("range", "range of the arc on the surface R·angle (task 2.5)"),
    [O_TARC] = TL_OUT("t_arc", "flight time of the arc above h_c (2.46)", "s", 1.0),
    [O_P2] = TL_OUT_KM("p_new", "task 2.16: p after V_π + ΔV_π"),
    [O_E2] = TL_OUT("e_new", "task 2.16: e after V_π + ΔV_π", "", 1.0),
    [O_DP] = TL_OUT_KM("dp", "task 2.16: change of p"),
    [O_DE] = TL_OUT("de", "task 2.16: change of e", "", 1.0),
    [O_R] = TL_OUT_KM("R", "radius of the Earth"),
    [O_KX] = TL_OUT_KM("K_x", "sketch: K in the orbit plane, along the perigee"),
    [O_KY] = TL_OUT_KM("K_y", "sketch: K in the orbit plane, across"),
    [O_PIX] = TL_OUT_KM("pi_x", "sketch: pericentre"),
    [O_PIY] = TL_OUT_KM("pi_y", "sketch: pericentre, across"),
    [O_AX] = TL_OUT_KM("a_x", "sketch: apocentre"),
    [O_AY] = TL_OUT_KM("a_y", "sketch: apocentre, across"),
    [O_QX] = TL_OUT_KM("q_x", "sketch: the point at h_K"),
    [O_QY] = TL_OUT_KM("q_y", "sketch: the point at h_K, across"),
    [O_C1X] = TL_OUT_KM("c1_x", "sketch: the arc above h_c starts"),
    [O_C1Y] = TL_OUT_KM("c1_y", "sketch: the arc above h_c starts, across"),
    [O_C2X] = TL_OUT_KM("c2_x", "sketch: the arc above h_c ends"),
    [O_C2Y] = TL_OUT_KM("c2_y", "sketch: the arc above h_c ends, across"),
};

static const tl_column xy_cols[] = {
    {"x", "x", "km", 1e3},
    {"y", "y", "km", 1e3},
};
static const tl_column profile_cols[] = {
    {"s", "surface distance R·(η - η_start)", "km", 1e3},
    {"h", "altitude h", "km", 1e3},
    {"eta", "true anomaly η", "deg", TL_DEG2RAD},
};
enum { S_BOUNDARY, S_PROFILE, NS };
static const tl_series_def series_defs[NS] = {
    [S_BOUNDARY] = {"boundary", "top of the atmosphere", xy_cols, 2},
    [S_PROFILE] = {"profile", "altitude along the trajectory (the arc above h_c if any)",
                   profile_cols, 3},
};

/* Below these the conic is taken as a circle or a parabola (an apsis
 * state given by apsides or speeds is exact; a rounded state is not). */
#define E_CIRCLE 1e-9
#define E_PARABOLA 1e-9

/* The orbit and the given point K: elements (eta at K) and the state. */
typedef struct orbit {
    tl_elements el;
    double r[3], v[3];
} orbit;

/* K on the conic (p, e) in the equatorial plane, the perigee on x. */
static tl_status planar(double p, double e, double eta, orbit *o, tl_error *err)
{
    o->el = (tl_elements){p, e, 0.0, 0.0, 0.0, eta};
    return tl_elements_to_state(&o->el, TL_MU_EARTH, o->r, o->v, err);
}

/* (2.15)-(2.18) and (2.48) inverted: the conic and eta at (r, V, theta);
 * tg theta = e sin eta/(1 + e cos eta) with 1 + e cos eta = p/r. */
static tl_status from_rvtheta(double r, double v, double th, orbit *o, tl_error *err)
{
    double p, e;
    tl_conic_from_rvtheta(r, v, th, TL_MU_EARTH, &p, &e);
    double ec = p / r - 1.0, es = p / r * tan(th);
    return planar(p, e, e > 0.0 ? atan2(es, ec) : 0.0, o, err);
}

static tl_status build(const double *si, orbit *o, tl_error *err)
{
    double p, e;
    switch ((int)si[P_FROM]) {
    case F_STATE:
        return from_rvtheta(si[P_R], si[P_V], si[P_THETA], o, err);
    case F_STATE_H:
        return from_rvtheta(TL_R_EARTH + si[P_H], si[P_V], si[P_THETA], o, err);
    case F_POINT_P: {
        /* L1116: p = r nu cos^2 theta gives nu, and V from (2.17) */
        double c = cos(si[P_THETA]), nu = si[P_P] / (si[P_R] * c * c);
        return from_rvtheta(si[P_R], sqrt(nu * TL_MU_EARTH / si[P_R]), si[P_THETA], o, err);
    }
    case F_APSIDES:
        tl_ellipse_from_apsides(si[P_RA], si[P_RPI], &e, &p); /* (2.26) */
        return planar(p, e, 0.0, o, err);
    case F_SPEEDS:
        tl_conic_from_apsis_speeds(si[P_VA], si[P_VPI], TL_MU_EARTH, &p, &e); /* (2.40) */
        return planar(p, e, 0.0, o, err);
    case F_VECTOR:
        tl_vset(si[P_X], si[P_Y], si[P_Z], o->r);
        tl_vset(si[P_VX], si[P_VY], si[P_VZ], o->v);
        return tl_state_to_elements(o->r, o->v, TL_MU_EARTH, &o->el, err);
    default:
        o->el = (tl_elements){si[P_P], si[P_E], si[P_I], si[P_RAAN], si[P_ARGP], si[P_ETA]};
        return tl_elements_to_state(&o->el, TL_MU_EARTH, o->r, o->v, err);
    }
}

static tl_status check_mode(const double *si, tl_error *err)
{
    switch ((int)si[P_FROM]) {
    case F_APSIDES:
        if (si[P_RA] < si[P_RPI])
            return tl_error_set(err, TL_EINVAL,
                                "r_a = %.10g km is below r_pi = %.10g km: the apocentre is the "
                                "farthest point, r_pi <= r_a",
                                si[P_RA] / 1e3, si[P_RPI] / 1e3);
        break;
    case F_SPEEDS:
        if (si[P_VA] > si[P_VPI])
            return tl_error_set(err, TL_EINVAL,
                                "V_a = %.10g m/s exceeds V_pi = %.10g m/s: the speed is lowest "
                                "at the apocentre, 0 < V_a <= V_pi",
                                si[P_VA], si[P_VPI]);
        break;
    case F_VECTOR: {
        double r[3] = {si[P_X], si[P_Y], si[P_Z]}, v[3] = {si[P_VX], si[P_VY], si[P_VZ]};
        if (!(tl_vnorm(r) > 0.0))
            return tl_error_set(err, TL_EINVAL,
                                "x = y = z = 0: the point is at the centre of the Earth, "
                                "|r| > 0 is needed");
        if (!(tl_vnorm(v) > 0.0))
            return tl_error_set(err, TL_EINVAL,
                                "vx = vy = vz = 0: a fall along the radius has no orbit, "
                                "|V| > 0 is needed");
        double c[3];
        tl_vcross(r, v, c);
        if (!(tl_vnorm(c) > 1e-12 * tl_vnorm(r) * tl_vnorm(v)))
            return tl_error_set(err, TL_EINVAL,
                                "(vx, vy, vz) is parallel to (x, y, z): a rectilinear fall or "
                                "climb, r x V = 0, has no orbit plane; r x V != 0 is needed");
        break;
    }
    case F_ELEMENTS:
        if (!(1.0 + si[P_E] * cos(si[P_ETA]) > 0.0))
            return tl_error_set(err, TL_EINVAL,
                                "eta = %.10g deg is beyond the asymptote of the hyperbola e = "
                                "%.10g: |eta| < %.10g deg is needed (1 + e cos eta > 0)",
                                si[P_ETA] * TL_RAD2DEG, si[P_E],
                                acos(-1.0 / si[P_E]) * TL_RAD2DEG);
        break;
    default:
        break;
    }
    return TL_OK;
}

/* The parameters that make the orbit in each mode, for messages. */
static const char *from_params(int from)
{
    static const char *const names[NF] = {
        [F_STATE] = "r, V, theta", [F_STATE_H] = "h, V, theta", [F_POINT_P] = "r, p, theta",
        [F_APSIDES] = "r_a, r_pi", [F_SPEEDS] = "V_a, V_pi", [F_VECTOR] = "x, y, z, vx, vy, vz",
        [F_ELEMENTS] = "p, e",
    };
    return from >= 0 && from < NF ? names[from] : "?";
}

static tl_status check(const double *si, tl_error *err)
{
    tl_status st = check_mode(si, err);
    if (st != TL_OK)
        return st;
    orbit o;
    tl_error why;
    if (build(si, &o, &why) != TL_OK) { /* the conversions' own reason */
        if (err) {
            *err = why;
            err->code = TL_EINVAL;
        }
        return TL_EINVAL;
    }
    double v_a, v_pi, r_pi = o.el.p / (1.0 + o.el.e); /* (2.20) */
    tl_v_apsides_pe(o.el.p, o.el.e, TL_MU_EARTH, &v_a, &v_pi);
    /* a pericentre inside the Earth is shown (the orbit hits it); one at
     * its centre has speeds beyond 1e6 m/s and no meaning */
    if (!(r_pi >= 0.01 * TL_R_EARTH))
        return tl_error_set(err, TL_EINVAL,
                            "%s give an orbit whose pericentre r_π = p/(1 + e) (2.20) = %g km "
                            "is within 1%% of the Earth's radius from its centre (%g km), with "
                            "V_π = %g m/s: the point-mass conic means nothing there",
                            from_params((int)si[P_FROM]), r_pi / 1e3, 0.01 * TL_R_EARTH / 1e3,
                            v_pi);
    if (!(v_pi <= 1e6))
        return tl_error_set(err, TL_EINVAL,
                            "%s give an orbit with the pericentre speed V_π = %g m/s, beyond "
                            "1e6 m/s: no body flies so fast near the Earth, nor does the "
                            "book's mechanics hold",
                            from_params((int)si[P_FROM]), v_pi);
    if (!(v_pi + si[P_DVPI] > 0.0))
        return tl_error_set(err, TL_EINVAL,
                            "dv_pi = %.10g m/s stops the motion at the pericentre: V_pi + dv_pi "
                            "must be > 0, dv_pi > %.10g m/s",
                            si[P_DVPI], -v_pi);
    return TL_OK;
}

/* The class of section 2.2, as shown text. */
static const char *class_text(double e)
{
    if (e < E_CIRCLE)
        return TL_N_("circular");
    if (e < 1.0 - E_PARABOLA)
        return TL_N_("elliptic");
    if (e <= 1.0 + E_PARABOLA)
        return TL_N_("parabolic");
    return TL_N_("hyperbolic");
}

static void set_xy(tl_result *res, size_t ox, double r, double ang)
{
    tl_result_set(res, ox, r * cos(ang));
    tl_result_set(res, ox + 1, r * sin(ang));
}

/* Whether K is at the true anomaly eta0 (its sketch mark is K's then). */
static int at_eta(double eta, double eta0)
{
    return fabs(remainder(eta - eta0, TL_TWO_PI)) < 1e-9;
}

static void shape(const orbit *o, const double *si, tl_result *res)
{
    double p = o->el.p, e = o->el.e, rpi = tl_periapsis(p, e), r_atm = TL_R_EARTH + si[P_HATM];
    int closed = e < 1.0 - E_PARABOLA, open = e > 1.0 + E_PARABOLA;
    double v_a, v_pi;
    tl_v_apsides_pe(p, e, TL_MU_EARTH, &v_a, &v_pi);
    tl_result_set_text(res, O_CLASS, class_text(e));
    tl_result_set_bool(res, O_BALLISTIC, rpi < r_atm);
    tl_result_set_bool(res, O_HITS, rpi < TL_R_EARTH);
    tl_result_set_bool(res, O_SATELLITE, closed && rpi >= r_atm);
    tl_result_set(res, O_P, p);
    tl_result_set(res, O_E, e);
    tl_result_set(res, O_RPI, rpi);
    tl_result_set(res, O_HPI, rpi - TL_R_EARTH);
    tl_result_set(res, O_VPI, v_pi);
    if (!at_eta(o->el.eta, 0.0))
        set_xy(res, O_PIX, rpi, 0.0);
    if (closed) {
        double a = tl_ellipse_a(p, e), ra = tl_apoapsis(p, e);
        tl_result_set(res, O_A, a);
        tl_result_set(res, O_RA, ra);
        tl_result_set(res, O_HA, ra - TL_R_EARTH);
        tl_result_set(res, O_T, tl_period(a, TL_MU_EARTH));
        tl_result_set(res, O_VA, v_a);
        if (!at_eta(o->el.eta, TL_PI))
            set_xy(res, O_AX, ra, TL_PI);
    }
    if (open)
        tl_result_set(res, O_A, tl_hyperbola_a(p, e));
}

/* x, or 0 when it is below the rounding of the sines and cosines that
 * made it (|x| < 1e-13 of its vector's norm): an apsis on the x axis
 * shows y = 0 and theta = 0, not 1e-13 km and 1e-15 deg. */
static double snap(double x, double norm)
{
    return fabs(x) < 1e-13 * norm ? 0.0 : x;
}

static void point_k(const orbit *o, tl_result *res)
{
    double r = tl_vnorm(o->r), v = tl_vnorm(o->v);
    double th = snap(tl_flight_path_angle(o->el.e, o->el.eta), 1.0);
    tl_result_set(res, O_R0, r);
    tl_result_set(res, O_H0, r - TL_R_EARTH);
    tl_result_set(res, O_V0, v);
    tl_result_set(res, O_TH0, th);
    tl_result_set(res, O_NU, tl_nu(r, v, TL_MU_EARTH));
    tl_result_set(res, O_ENERGY, tl_energy(r, v, TL_MU_EARTH));
    tl_result_set(res, O_C, tl_area_constant(r, v, th));
    tl_result_set(res, O_I, o->el.i);
    tl_result_set(res, O_RAAN, o->el.raan);
    tl_result_set(res, O_ARGP, o->el.argp);
    tl_result_set(res, O_ETA, o->el.eta);
    for (int k = 0; k < 3; k++) {
        tl_result_set(res, O_X + (size_t)k, snap(o->r[k], r));
        tl_result_set(res, O_VX + (size_t)k, snap(o->v[k], v));
    }
    tl_result_set(res, O_KX, snap(r * cos(o->el.eta), r));
    tl_result_set(res, O_KY, snap(r * sin(o->el.eta), r));
}

/* V_inf (2.29), the impact parameter d = b (2.34) and task 2.7's r_eff. */
static void open_conic(const orbit *o, tl_result *res)
{
    double r = tl_vnorm(o->r), h = tl_energy(r, tl_vnorm(o->v), TL_MU_EARTH);
    double e = o->el.e;
    if (e < 1.0 - E_PARABOLA)
        return;
    if (e <= 1.0 + E_PARABOLA) {
        tl_result_set(res, O_VINF, 0.0);
        return;
    }
    double vinf = tl_v_infinity(h);
    tl_result_set(res, O_VINF, vinf);
    tl_result_set(res, O_D, tl_hyperbola_b(tl_hyperbola_a(o->el.p, e), e));
    tl_result_set(res, O_REFF, tl_effective_radius(TL_R_EARTH, vinf, TL_MU_EARTH));
}

/* Task 2.1: V from the energy (2.2), theta from the area constant (2.4)
 * and eta from (2.16) at the radius R + h_K, on the climbing branch. */
static void query(const orbit *o, const double *si, tl_result *res)
{
    double p = o->el.p, e = o->el.e, rq = TL_R_EARTH + si[P_HQ];
    double r = tl_vnorm(o->r), v = tl_vnorm(o->v);
    int closed = e < 1.0 - E_PARABOLA;
    int reached = rq >= tl_periapsis(p, e) && (!closed || rq <= tl_apoapsis(p, e));
    tl_result_set_bool(res, O_Q_REACHED, reached);
    if (!reached)
        return;
    double vq = sqrt(v * v + 2.0 * TL_MU_EARTH * (1.0 / rq - 1.0 / r));
    double C = sqrt(TL_MU_EARTH * p);
    double eta = e > 0.0 ? acos(fmax(-1.0, fmin(1.0, (p / rq - 1.0) / e))) : 0.0;
    tl_result_set(res, O_VQ, vq);
    tl_result_set(res, O_THQ, acos(fmin(1.0, C / (rq * vq))));
    tl_result_set(res, O_ETAQ, eta);
    set_xy(res, O_QX, rq, eta);
}

/* Task 2.12: the synodic period with T_e the sidereal day 2 pi/omega_e;
 * a retrograde orbit (i > 90 deg) meets the meridians at 1/T + 1/T_e. */
static void synodic(const orbit *o, tl_result *res)
{
    if (!(o->el.e < 1.0 - E_PARABOLA))
        return;
    double T = tl_period(tl_ellipse_a(o->el.p, o->el.e), TL_MU_EARTH);
    double Te = TL_TWO_PI / TL_OMEGA_EARTH;
    int retro = o->el.i > 0.5 * TL_PI;
    double ts = tl_synodic_period(T, retro ? -Te : Te);
    if (isfinite(ts))
        tl_result_set(res, O_TSYN, ts);
    tl_result_set_bool(res, O_EAST, !retro && T < Te);
}

/* Task 2.5: the arc above R + h_c, its range R·angle and its time from
 * Kepler's equation (2.46), symmetric about the apocentre. */
static void arc(const orbit *o, const double *si, tl_result *res)
{
    double p = o->el.p, e = o->el.e, rc = TL_R_EARTH + si[P_HC];
    double ang = tl_arc_angle_above(p, e, rc);
    if (!isfinite(ang))
        return;
    double eta_c = TL_PI - 0.5 * ang, E = tl_eccentric_from_true(eta_c, e);
    double n = tl_mean_motion(tl_ellipse_a(p, e), TL_MU_EARTH);
    tl_result_set(res, O_ARC, ang);
    tl_result_set(res, O_RANGE, TL_R_EARTH * ang);
    tl_result_set(res, O_TARC, 2.0 * (TL_PI - (E - e * sin(E))) / n);
    set_xy(res, O_C1X, rc, eta_c);
    set_xy(res, O_C2X, rc, -eta_c);
}

/* Task 2.16: the new conic from the pericentre with V_pi + dv_pi, theta = 0
 * ((2.15)-(2.18) at r_pi). */
static void boost(const orbit *o, const double *si, tl_result *res)
{
    double p = o->el.p, e = o->el.e, v_a, v_pi, p2, e2;
    tl_v_apsides_pe(p, e, TL_MU_EARTH, &v_a, &v_pi);
    tl_conic_from_rvtheta(tl_periapsis(p, e), v_pi + si[P_DVPI], 0.0, TL_MU_EARTH, &p2, &e2);
    tl_result_set(res, O_P2, p2);
    tl_result_set(res, O_E2, e2);
    tl_result_set(res, O_DP, p2 - p);
    tl_result_set(res, O_DE, e2 - e);
}

static tl_status boundary(const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_BOUNDARY]);
    if (!s)
        return res->status;
    double ra = TL_R_EARTH + si[P_HATM];
    for (int k = 0; k <= 180; k++) {
        double row[2] = {ra * cos(TL_TWO_PI * k / 180.0), ra * sin(TL_TWO_PI * k / 180.0)};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

/* The span of true anomalies of the profile: the arc above h_c, else a
 * whole ellipse, else the part of an open conic with r <= 5 p. */
static void profile_span(const orbit *o, const double *si, double *from, double *to)
{
    double p = o->el.p, e = o->el.e;
    double ang = tl_arc_angle_above(p, e, TL_R_EARTH + si[P_HC]);
    if (isfinite(ang)) {
        *from = TL_PI - 0.5 * ang;
        *to = TL_PI + 0.5 * ang;
    } else if (e < 1.0 - E_PARABOLA) {
        *from = 0.0;
        *to = TL_TWO_PI;
    } else {
        *to = acos(fmax(-1.0, (0.2 - 1.0) / e)); /* (2.16) with r = 5 p */
        *from = -*to;
    }
}

static tl_status profile(const orbit *o, const double *si, tl_result *res)
{
    tl_series *s = tl_result_new_series(res, &series_defs[S_PROFILE]);
    if (!s)
        return res->status;
    double from, to;
    profile_span(o, si, &from, &to);
    for (int k = 0; k <= 360; k++) {
        double eta = from + (to - from) * k / 360.0;
        double row[3] = {TL_R_EARTH * (eta - from),
                         tl_conic_radius(o->el.p, o->el.e, eta) - TL_R_EARTH, eta};
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
    }
    return TL_OK;
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    res->method = "closed forms of sections 2.1-2.3";
    orbit o;
    tl_error err;
    if (build(si, &o, &err) != TL_OK)
        return tl_result_fail_error(res, &err);
    shape(&o, si, res);
    point_k(&o, res);
    open_conic(&o, res);
    query(&o, si, res);
    synodic(&o, res);
    arc(&o, si, res);
    boost(&o, si, res);
    tl_result_set(res, O_R, TL_R_EARTH);
    tl_status st = boundary(si, res);
    return st == TL_OK ? profile(&o, si, res) : st;
}

static const tl_figure_def figures[] = {
    {.id = "orbit",
     .title = "The trajectory in its plane, the Earth and the atmosphere to scale",
     .kind = TL_FIG_ORBIT,
     .xlabel = "along the pericentre",
     .ylabel = "across",
     .ncurves = 2,
     .curves = {{.label = "trajectory", .conic_p = "p", .conic_e = "e"},
                {"boundary", "x", "y", "top of the atmosphere", 0, TL_CURVE_DASHED}},
     .nmarks = 6,
     .marks = {{"K_x", "K", "K_y"},
               {"pi_x", "π", "pi_y"},
               {"a_x", "a", "a_y"},
               {"q_x", "h_K", "q_y"},
               {"c1_x", "h_c", "c1_y"},
               {"c2_x", "h_c", "c2_y"}},
     .body_radius = "R",
     .body_label = "Earth"},
    {.id = "profile",
     .title = "Altitude along the trajectory (the arc above h_c when it has one)",
     .kind = TL_FIG_LINE,
     .xlabel = "surface distance from the start of the arc",
     .ylabel = "altitude",
     .ncurves = 1,
     .curves = {{"profile", "s", "h", "altitude h", 0}}},
};

/* The tasks with data. Readings: 2.1 and 2.3 give the apocentre, a point
 * with theta = 0; 2.2's r_K, theta_K and p define V_K by L1116; 2.5's
 * "local path angle" is theta from the local horizon and its range is
 * the surface distance R·angle between the two points at h_c; 2.12's
 * synodic period is read as the return of the sub-satellite point over a
 * meridian, T_e the sidereal day; 2.13's "r = 8000 km" is read as p (its
 * elements list needs p), at the perigee (eta = 0). */
static const tl_preset presets[] = {
    {"2.1", "Speed and flight-path angle at a given altitude",
     "The apocentre radius r_a = 7972 km and the speed there V_a = 4763 m/s are known. Find "
     "the speed and the flight-path angle at the point at the altitude h_K = 429 km (read: the "
     "apocentre is the point K with θ = 0).",
     "from=state r=7972 V=4763 theta=0 h_query=429", NULL},
    {"2.2", "The largest and smallest speeds on the trajectory",
     "At a point K r_K = 6800 km, θ_K = 7°, and the focal parameter p = 8020 km. Find the "
     "largest and the smallest speed on the trajectory (V_π and V_a).",
     "from=point_p r=6800 theta=7 p=8020", NULL},
    {"2.3", "Is it a satellite orbit?",
     "The apocentre radius r_a = 7200 km and the speed there V_a = 7190 m/s are known. Is the "
     "trajectory a satellite orbit (r_π above the atmosphere)?",
     "from=state r=7200 V=7190 theta=0", NULL},
    {"2.4", "Apsides from the apsis speeds",
     "The speeds at the apocentre and the pericentre are V_a = 6000 m/s and V_π = 8000 m/s. "
     "Find the apocentre and pericentre radii.",
     "from=speeds V_a=6000 V_pi=8000", NULL},
    {"2.5", "Range of the ballistic arc of a separated booster",
     "At separation a first-stage booster is at h = 59 km with V = 2300 m/s and the local "
     "flight-path angle θ = 20° (from the local horizon). Find the range of the elliptic arc to the "
     "entry into the dense atmosphere at h_c = 59 km (read: the surface distance R·angle).",
     "from=state_h h=59 V=2300 theta=20 h_c=59", NULL},
    {"2.8", "Elements from a state vector",
     "In the absolute geocentric frame r = [8000 km; 0; 0] and V = [0; 3938; 6829] m/s. Find "
     "the elements Ω, i, ω, p, e.",
     "from=vector x=8000 y=0 z=0 vx=0 vy=3938 vz=6829", NULL},
    {"2.12", "Synodic period of a circular equatorial orbit",
     "A circular equatorial orbit has the radius r = 10000 km. Find the synodic period "
     "(read: the time between two passes of the sub-satellite point over the same meridian, "
     "1/|1/T - 1/T_e| with T_e the sidereal day).",
     "from=apsides r_a=10000 r_pi=10000", NULL},
    {"2.13", "State vector at the perigee from the elements",
     "The elements are Ω = π/6, i = π/3, ω = π/6, e = 0.1 and \"r\" = 8000 km (read as the "
     "focal parameter p). Find the position and velocity at the perigee in the absolute "
     "geocentric frame.",
     "from=elements p=8000 e=0.1 i=60 raan=30 argp=30 eta=0", NULL},
    {"2.16", "Changes of p and e after a pericentre boost",
     "The speeds at the apocentre and the pericentre are V_a = 4000 m/s and V_π = 7000 m/s. "
     "How do p and e change when V_π is increased by 400 m/s?",
     "from=speeds V_a=4000 V_pi=7000 dv_pi=400", NULL},
};

const tl_problem tl_problem_orbit = {
    .id = "orbit",
    .chapter = 2,
    .section = "2.1",
    .kind = "task",
    .title = "Two-body calculator: the conic from a state, apsides or elements (tasks 2.1-2.16)",
    .title_ru = "Невозмущенное движение: параметры траектории (задачи 2.1-2.16)",
    .about = "The orbit is given by a point (r or h, V, θ), a point and p (L1116), the apsides "
             "(2.26), the apsis speeds (2.40), a state vector (2.3), (2.9)-(2.15), or the "
             "elements (2.16), (2.49)-(2.50); only the parameters named for the chosen way "
             "are read. The planar ways put the orbit in the equatorial plane, the perigee on "
             "x. Gives p, e (2.15)-(2.18), a (2.24), (2.32), r_π, r_a (2.20)-(2.21), T (2.47), "
             "V_π, V_a (2.40), h (2.2), C (2.4), the class of section 2.2 (ballistic when r_π < "
             "R + h_atm, L1190), for a hyperbola V_∞ (2.29), the impact parameter d = b (2.34) "
             "and the effective radius R sqrt(1 + 2μ/(R V_∞²)) (task 2.7), V and θ at the "
             "altitude h_K (task 2.1), the synodic period 1/|1/T - 1/T_e| with the sidereal "
             "day T_e (task 2.12, exact for a circular equatorial orbit), the arc above h_c "
             "with its range R·angle and time (2.46) (task 2.5), p and e after V_π + ΔV_π "
             "(task 2.16), and K as a state vector and elements (tasks 2.8, 2.13).",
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
    .presets = presets,
    .npresets = sizeof presets / sizeof presets[0],
};
