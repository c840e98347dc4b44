/* transfer: LAB 3 «Исследование траекторий двухимпульсного маневра КА»,
 * section 2.5 of the book, 20 variants (share/variants/transfer.csv).
 *
 * The method is the lab's steps 1)-6) (L1674-L1751), in
 * src/engine/models/transfer_model.c: the state at A1, the first impulse
 * Δv̄1 = ΔV1/V_кр(r1) at χ1 from V1, the transfer orbit, its crossing A2
 * with the final orbit (2.61)-(2.63) with the corrected (2.62), the
 * second impulse, ΔV_Σ and t_m from (2.42), (2.46).
 *
 * Readings where the book is silent:
 *   - ω: polar angles are counted from the initial perigee along the
 *     motion. Step 4's η2' = η2 + α with α = ω - Δη (Δη = η1' - η1) puts
 *     the final perigee at -ω; that is the default ("book"), the other
 *     sense ("along": the final perigee at +ω, α = -ω - Δη) is a choice.
 *   - The root: the first crossing reached moving forward along the
 *     transfer orbit from A1 (smallest η2 - η1' > 0 modulo 2π; a crossing
 *     at A1 itself counts only after a full turn); the other is shown.
 *   - The study: the one interval of the variant is swept over `points`
 *     values (11: the ends and tenths); a point whose orbits do not meet
 *     (|F| > 1) is a row flagged 0 with NaN from step 4 on, and the sweep
 *     goes on. The run fails on bad input, and when no point of the sweep
 *     meets the final orbit (nothing to study, no curve to draw).
 */
#include <math.h>
#include <stddef.h>

#include "constants.h"
#include "problem.h"
#include "models/transfer_model.h"

enum {
    P_P1, P_E1, P_P2, P_E2,
    P_OMEGA, P_OMEGA_HI, P_ETA1, P_ETA1_HI, P_DV1, P_DV1_HI, P_CHI1, P_CHI1_HI,
    P_POINTS, P_SKETCH, P_SIDE, NP
};

#define MAX_POINTS 201
#define ANGLE_MAX 6.283185307179586 /* a full turn, rad */

static const tl_choice sides[] = {
    {"book", "the book's α = ω - Δη: the final perigee at -ω from the initial one",
     TL_TRANSFER_OMEGA_BOOK},
    {"along", "α = -ω - Δη: the final perigee at +ω, along the motion",
     TL_TRANSFER_OMEGA_ALONG},
};

#define ELLIPSE_WHY "the lab transfers between elliptic orbits: 0 <= e < 1"
#define ANGLE_WHY "an angle in rad, at most a full turn either way"

static const tl_param_def params[NP] = {
    [P_P1] = {"p1", "focal parameter of the initial orbit", "p1", "km", 1e3, 7500, 0, 1e6,
              TL_P_MIN_OPEN | TL_P_KEY, "p1_km", "a focal parameter is positive"},
    [P_E1] = {"e1", "eccentricity of the initial orbit", "e1", "", 1.0, 0.1, 0, 1,
              TL_P_MAX_OPEN | TL_P_KEY, "e1", ELLIPSE_WHY},
    [P_P2] = {"p2", "focal parameter of the final orbit", "p2", "km", 1e3, 9000, 0, 1e6,
              TL_P_MIN_OPEN | TL_P_KEY, "p2_km", "a focal parameter is positive"},
    [P_E2] = {"e2", "eccentricity of the final orbit", "e2", "", 1.0, 0.2, 0, 1,
              TL_P_MAX_OPEN | TL_P_KEY, "e2", ELLIPSE_WHY},
    [P_OMEGA] = {"omega", "angle between the perigee lines of the initial and final orbits",
                 "ω", "rad", 1.0, 0, -ANGLE_MAX, ANGLE_MAX, TL_P_KEY, "omega_rad", ANGLE_WHY,
                 TL_PK_INTERVAL, NULL, 0},
    [P_OMEGA_HI] = {"omega_hi", "angle between the perigee lines: upper end of the swept "
                    "interval", "ω", "rad", 1.0, 0, -ANGLE_MAX, ANGLE_MAX, 0, NULL, ANGLE_WHY,
                    TL_PK_INTERVAL_END, NULL, 0},
    [P_ETA1] = {"eta1", "true anomaly of the first impulse point A1", "η1", "rad", 1.0, 0,
                -ANGLE_MAX, ANGLE_MAX, TL_P_KEY, "eta1_rad", ANGLE_WHY, TL_PK_INTERVAL, NULL,
                0},
    [P_ETA1_HI] = {"eta1_hi", "true anomaly of A1: upper end of the swept interval", "η1",
                   "rad", 1.0, 0, -ANGLE_MAX, ANGLE_MAX, 0, NULL, ANGLE_WHY,
                   TL_PK_INTERVAL_END, NULL, 0},
    [P_DV1] = {"dv1", "first impulse over the circular speed, ΔV1/V_c(r1)", "Δv̄1", "", 1.0,
               0.15, 0, 1, TL_P_KEY, "dv1_norm",
               "a fraction of the circular speed at A1; the lab's impulses are below 0.4",
               TL_PK_INTERVAL, NULL, 0},
    [P_DV1_HI] = {"dv1_hi", "first impulse Δv̄1: upper end of the swept interval", "Δv̄1", "",
                  1.0, 0.15, 0, 1, 0, NULL, "a fraction of the circular speed at A1",
                  TL_PK_INTERVAL_END, NULL, 0},
    [P_CHI1] = {"chi1", "direction of the first impulse from V1 (> 0: outwards)", "χ1", "rad",
                1.0, 0, -ANGLE_MAX, ANGLE_MAX, TL_P_KEY, "chi1_rad", ANGLE_WHY,
                TL_PK_INTERVAL, NULL, 0},
    [P_CHI1_HI] = {"chi1_hi", "direction of the first impulse: upper end of the swept "
                   "interval", "χ1", "rad", 1.0, 1.047197551, -ANGLE_MAX, ANGLE_MAX, 0, NULL,
                   ANGLE_WHY, TL_PK_INTERVAL_END, NULL, 0},
    [P_POINTS] = {"points", "number of points of the swept interval (11: ends and tenths)", "n",
                  "", 1.0, 11, 2, MAX_POINTS, TL_P_INTEGER, NULL,
                  "the lab takes 10-15 values of the interval", TL_PK_WHOLE, NULL, 0},
    [P_SKETCH] = {"sketch", "the sweep point the orbit sketch shows", "№", "", 1.0, 1, 1,
                  MAX_POINTS, TL_P_INTEGER, NULL, "one of the points, 1 <= sketch <= points",
                  TL_PK_WHOLE, NULL, 0},
    [P_SIDE] = {"omega_side", "side on which ω is counted", "±ω", "", 1.0, TL_TRANSFER_OMEGA_BOOK,
                0, 1, 0, NULL, NULL, TL_PK_CHOICE, sides, 2},
};

/* ---- outputs: the report of the sketch point ---------------------------- */

enum {
    O_SWEPT_LABEL, O_STATUS, O_FOUND, O_POINT, O_SKETCH_X,
    O_OMEGA, O_ETA1, O_DV1N, O_CHI1,
    O_RP1, O_RA1, O_VP1, O_R1, O_V1, O_THETA1, O_VC1,
    O_DV1, O_V1P, O_DTHETA1, O_THETA1P,
    O_HT, O_CT, O_PT, O_ET, O_ETA1P, O_DETA,
    O_ALPHA, O_A, O_F, O_PHI, O_ETA2, O_ETA2P, O_R2, O_ETA2_O, O_ETA2P_O, O_R2_O,
    O_RP2, O_RA2, O_R_OK,
    O_V2, O_THETA2, O_H2, O_C2, O_V2P, O_THETA2P,
    O_DV2, O_CHI2, O_DVSUM, O_TM,
    O_P_INI, O_E_INI, O_P_FIN, O_E_FIN, O_OM_FIN, O_OM_TR, O_ARC_FROM, O_ARC_TO, O_REST_FROM,
    O_REST_TO, O_A1X, O_A1Y, O_A2X, O_A2Y, O_IMP1X, O_IMP1Y, O_IMP2X, O_IMP2Y, O_R,
    NO
};

static const tl_output_def outputs[NO] = {
    [O_SWEPT_LABEL] = {"swept_label", "the swept parameter", "", 1.0, TL_VAL_TEXT},
    [O_STATUS] = {"status", "the sketch point", "", 1.0, TL_VAL_TEXT},
    [O_FOUND] = {"found", "the transfer orbit meets the final orbit (A2 found)", "", 1.0,
                 TL_VAL_BOOL},
    [O_POINT] = TL_OUT("point", "number of the sketch point in the sweep", "", 1.0),
    [O_SKETCH_X] = TL_OUT("sketch_x", "the swept parameter at the sketch point", "", 1.0),
    [O_OMEGA] = TL_OUT_DEG("omega", "angle between the perigee lines ω"),
    [O_ETA1] = TL_OUT_DEG("eta1", "true anomaly of A1 η1"),
    [O_DV1N] = TL_OUT("dv1", "first impulse Δv̄1 = ΔV1/V_c(r1)", "", 1.0),
    [O_CHI1] = TL_OUT_DEG("chi1", "direction of the first impulse χ1 (from V1)"),
    [O_RP1] = TL_OUT_KM("rp1", "perigee radius of the initial orbit r_π1 (2.20)"),
    [O_RA1] = TL_OUT_KM("ra1", "apogee radius of the initial orbit r_a1 (2.21)"),
    [O_VP1] = TL_OUT_MS("Vp1", "perigee speed of the initial orbit V_π1 (2.40)"),
    [O_R1] = TL_OUT_KM("r1", "A1: radius r1 (2.16)"),
    [O_V1] = TL_OUT_MS("V1", "A1: speed before the first impulse V1 (2.2)"),
    [O_THETA1] = TL_OUT_DEG("theta1", "A1: flight-path angle before the first impulse θ1 (2.48)"),
    [O_VC1] = TL_OUT_MS("Vc1", "A1: circular speed V_c(r1) (2.22)"),
    [O_DV1] = TL_OUT_MS("dV1", "first impulse ΔV1"),
    [O_V1P] = TL_OUT_MS("V1p", "A1: speed after the first impulse V1'"),
    [O_DTHETA1] = TL_OUT_DEG("dtheta1", "A1: turn of the velocity Δθ1"),
    [O_THETA1P] = TL_OUT_DEG("theta1p", "A1: flight-path angle after the first impulse θ1'"),
    [O_HT] = TL_OUT("h_t", "energy constant of the transfer orbit h̃ (2.2)", "km²/s²", 1e6),
    [O_CT] = TL_OUT("C_t", "area constant of the transfer orbit C̃ (2.4)", "km²/s", 1e6),
    [O_PT] = TL_OUT_KM("p_t", "focal parameter of the transfer orbit p̃ (2.15)"),
    [O_ET] = TL_OUT("e_t", "eccentricity of the transfer orbit ẽ (2.15)", "", 1.0),
    [O_ETA1P] = TL_OUT_DEG("eta1p", "A1: true anomaly on the transfer orbit η1'"),
    [O_DETA] = TL_OUT_DEG("deta", "angle from the initial to the transfer perigee line Δη = η1' - η1"),
    [O_ALPHA] = TL_OUT_DEG("alpha", "α = η2' - η2 (step 4)"),
    [O_A] = TL_OUT_KM("a62", "a = p̃ e2 sin α (2.62)"),
    [O_F] = TL_OUT("F", "F (2.62): the orbits cross when |F| <= 1", "", 1.0),
    [O_PHI] = TL_OUT_DEG("phi", "φ (2.62)"),
    [O_ETA2] = TL_OUT_DEG("eta2", "A2: true anomaly on the transfer orbit η2 (2.63)"),
    [O_ETA2P] = TL_OUT_DEG("eta2p", "A2: true anomaly on the final orbit η2' = η2 + α"),
    [O_R2] = TL_OUT_KM("r2", "A2: radius r2 (2.61)"),
    [O_ETA2_O] = TL_OUT_DEG("eta2_other", "the other crossing: η2"),
    [O_ETA2P_O] = TL_OUT_DEG("eta2p_other", "the other crossing: η2'"),
    [O_R2_O] = TL_OUT_KM("r2_other", "the other crossing: r2"),
    [O_RP2] = TL_OUT_KM("rp2", "perigee radius of the final orbit r_π2 (2.20)"),
    [O_RA2] = TL_OUT_KM("ra2", "apogee radius of the final orbit r_a2 (2.21)"),
    [O_R_OK] = {"r_check", "check r_π2 <= r2 <= r_a2", "", 1.0, TL_VAL_BOOL},
    [O_V2] = TL_OUT_MS("V2", "A2: speed before the second impulse V2"),
    [O_THETA2] = TL_OUT_DEG("theta2", "A2: flight-path angle before the second impulse θ2"),
    [O_H2] = TL_OUT("h2", "energy constant of the final orbit h2", "km²/s²", 1e6),
    [O_C2] = TL_OUT("C2", "area constant of the final orbit C2", "km²/s", 1e6),
    [O_V2P] = TL_OUT_MS("V2p", "A2: speed after the second impulse V2'"),
    [O_THETA2P] = TL_OUT_DEG("theta2p", "A2: flight-path angle after the second impulse θ2'"),
    [O_DV2] = TL_OUT_MS("dV2", "second impulse ΔV2"),
    [O_CHI2] = TL_OUT_DEG("chi2", "direction of the second impulse χ2 (from V2)"),
    [O_DVSUM] = TL_OUT_MS("dV_sum", "total ΔV_Σ = ΔV1 + ΔV2"),
    [O_TM] = TL_OUT("t_m", "transfer time t_m (2.42), (2.46)", "min", 60.0),
    [O_P_INI] = TL_OUT_KM("p_initial", "initial orbit: focal parameter"),
    [O_E_INI] = TL_OUT("e_initial", "initial orbit: eccentricity", "", 1.0),
    [O_P_FIN] = TL_OUT_KM("p_final", "final orbit: focal parameter"),
    [O_E_FIN] = TL_OUT("e_final", "final orbit: eccentricity", "", 1.0),
    [O_OM_FIN] = TL_OUT_DEG("omega_final", "final orbit: polar angle of its perigee"),
    [O_OM_TR] = TL_OUT_DEG("omega_transfer", "transfer orbit: polar angle of its perigee"),
    [O_ARC_FROM] = TL_OUT_DEG("arc_from", "transfer arc A1→A2: from η̃"),
    [O_ARC_TO] = TL_OUT_DEG("arc_to", "transfer arc A1→A2: to η̃"),
    [O_REST_FROM] = TL_OUT_DEG("rest_from", "rest of the transfer orbit: from η̃"),
    [O_REST_TO] = TL_OUT_DEG("rest_to", "rest of the transfer orbit: to η̃"),
    [O_A1X] = TL_OUT_KM("a1_x", "A1: x"),
    [O_A1Y] = TL_OUT_KM("a1_y", "A1: y"),
    [O_A2X] = TL_OUT_KM("a2_x", "A2: x"),
    [O_A2Y] = TL_OUT_KM("a2_y", "A2: y"),
    [O_IMP1X] = TL_OUT_KM("imp1_x", "arrow of the first impulse: tip x"),
    [O_IMP1Y] = TL_OUT_KM("imp1_y", "arrow of the first impulse: tip y"),
    [O_IMP2X] = TL_OUT_KM("imp2_x", "arrow of the second impulse: tip x"),
    [O_IMP2Y] = TL_OUT_KM("imp2_y", "arrow of the second impulse: tip y"),
    [O_R] = TL_OUT_KM("R", "radius of the Earth"),
};

/* ---- the series: one row per sweep point -------------------------------- */

static const tl_column sweep_cols[] = {
    {"point", "point", "", 1.0},
    {"omega", "ω", "deg", TL_DEG2RAD},
    {"eta1", "η1", "deg", TL_DEG2RAD},
    {"dv1", "Δv̄1", "", 1.0},
    {"chi1", "χ1", "deg", TL_DEG2RAD},
    /* the swept one as the figure's x axis shows it: deg for the angles,
     * the plain ratio for Δv̄1; its label is the output swept_label */
    {"swept", "swept parameter (angles in deg)", "", 1.0},
    {"found", "A2 found (1) or the orbits do not meet (0)", "", 1.0},
    {"r1", "r1", "km", 1e3},
    {"V1", "V1", "m/s", 1.0},
    {"theta1", "θ1", "deg", TL_DEG2RAD},
    {"dV1", "ΔV1", "m/s", 1.0},
    {"V1p", "V1'", "m/s", 1.0},
    {"theta1p", "θ1'", "deg", TL_DEG2RAD},
    {"p_t", "p̃", "km", 1e3},
    {"e_t", "ẽ", "", 1.0},
    {"eta1p", "η1'", "deg", TL_DEG2RAD},
    {"deta", "Δη", "deg", TL_DEG2RAD},
    {"F", "F (2.62)", "", 1.0},
    {"eta2", "η2", "deg", TL_DEG2RAD},
    {"eta2_other", "η2, the other crossing", "deg", TL_DEG2RAD},
    {"eta2p", "η2'", "deg", TL_DEG2RAD},
    {"r2", "r2", "km", 1e3},
    {"V2", "V2", "m/s", 1.0},
    {"theta2", "θ2", "deg", TL_DEG2RAD},
    {"V2p", "V2'", "m/s", 1.0},
    {"theta2p", "θ2'", "deg", TL_DEG2RAD},
    {"dV2", "ΔV2", "m/s", 1.0},
    {"chi2", "χ2", "deg", TL_DEG2RAD},
    {"dV_sum", "ΔV_Σ", "m/s", 1.0},
    {"t_m", "transfer time t_m", "min", 60.0},
};
enum {
    C_POINT, C_OMEGA, C_ETA1, C_DV1N, C_CHI1, C_SWEPT, C_FOUND, C_R1, C_V1, C_THETA1, C_DV1,
    C_V1P, C_THETA1P, C_PT, C_ET, C_ETA1P, C_DETA, C_F, C_ETA2, C_ETA2_O, C_ETA2P, C_R2, C_V2,
    C_THETA2, C_V2P, C_THETA2P, C_DV2, C_CHI2, C_DVSUM, C_TM, NC
};

enum { S_SWEEP, NS };
static const tl_series_def series_defs[NS] = {
    [S_SWEEP] = {"sweep", "the report items at every point of the swept interval", sweep_cols,
                 NC},
};

/* ---- the study: which quantity is swept --------------------------------- */

/* The four study quantities: their parameter (lo; hi is the next), the
 * axis label of the figure and whether the axis shows deg. */
typedef struct study {
    int param;
    const char *axis;
    int angle;
} study;

static const study studies[4] = {
    {P_OMEGA, TL_N_("angle between the perigee lines ω, deg"), 1},
    {P_ETA1, TL_N_("true anomaly of the first impulse point η1, deg"), 1},
    {P_DV1, TL_N_("first impulse Δv̄1 = ΔV1/V_c(r1)"), 0},
    {P_CHI1, TL_N_("direction of the first impulse χ1, deg"), 1},
};

static int is_swept(const double *si, int param)
{
    return si[param + 1] > si[param];
}

/* The swept study (index into studies), or the Δv̄1 one when none is. */
static int swept_study(const double *si)
{
    for (int k = 0; k < 4; k++)
        if (is_swept(si, studies[k].param))
            return k;
    return 2;
}

static long point_count(const double *si)
{
    return is_swept(si, studies[swept_study(si)].param) ? (long)si[P_POINTS] : 1;
}

static tl_status check(const double *si, tl_error *err)
{
    int first = -1;
    for (int k = 0; k < 4; k++) {
        int p = studies[k].param;
        if (!is_swept(si, p))
            continue;
        if (first < 0) {
            first = p;
            continue;
        }
        return tl_error_set(err, TL_EINVAL,
                            "%s = %.10g..%.10g and %s = %.10g..%.10g are both intervals: a "
                            "variant sweeps one study parameter, give the other one number",
                            params[first].name, si[first], si[first + 1], params[p].name, si[p],
                            si[p + 1]);
    }
    if (si[P_SKETCH] > si[P_POINTS])
        return tl_error_set(err, TL_EINVAL,
                            "sketch = %.0f: the sketch shows one of the sweep points, "
                            "1 <= sketch <= points = %.0f",
                            si[P_SKETCH], si[P_POINTS]);
    return TL_OK;
}

/* The inputs of sweep point j of n. */
static tl_transfer_in point_input(const double *si, long j, long n)
{
    tl_transfer_in in = {si[P_P1], si[P_E1], si[P_P2], si[P_E2], 0, 0, 0, 0,
                         (int)si[P_SIDE], TL_MU_EARTH};
    double *q[4] = {&in.omega, &in.eta1, &in.dv1, &in.chi1};
    for (int k = 0; k < 4; k++) {
        int p = studies[k].param;
        *q[k] = tl_interval_point(si[p], si[p + 1], j, n);
    }
    return in;
}

/* The swept value as the figure's x axis shows it. */
static double axis_value(const tl_transfer_in *in, int k)
{
    const double v[4] = {in->omega, in->eta1, in->dv1, in->chi1};
    return studies[k].angle ? v[k] * TL_RAD2DEG : v[k];
}

static void row_of(const tl_transfer_in *in, const tl_transfer *t, long j, int k,
                   double *row)
{
    const double v[NC] = {
        (double)(j + 1), in->omega, in->eta1, in->dv1, in->chi1, axis_value(in, k),
        t->status == TL_TRANSFER_FOUND, t->r1, t->V1, t->theta1, t->dV1, t->V1p, t->theta1p,
        t->p_t, t->e_t, t->eta1p, t->deta, t->F, t->eta2[0], t->eta2[1], t->eta2p[0],
        t->r2[0], t->V2, t->theta2, t->V2p, t->theta2p, t->dV2, t->chi2, t->dV_sum, t->t_m};
    for (size_t c = 0; c < NC; c++)
        row[c] = v[c];
}

/* Sets a value the run computed (a finite one); + 0.0 shows -0 as 0. */
static void set_if(tl_result *res, size_t idx, double v)
{
    if (isfinite(v))
        tl_result_set(res, idx, v + 0.0);
}

/* ---- the sketch ---------------------------------------------------------- */

/* A point at polar angle u and radius r. */
static void polar_xy(double r, double u, double *x, double *y)
{
    *x = r * cos(u);
    *y = r * sin(u);
}

/* The tip of an impulse arrow from (x, y) at polar angle u: direction
 * θ + χ from the local horizon (along the motion); length len. */
static void arrow_tip(double x, double y, double u, double dir, double len, double *tx,
                      double *ty)
{
    /* radial (cos u, sin u), transverse (-sin u, cos u) */
    double ex = cos(dir), ey = sin(dir);
    *tx = x + len * (ey * cos(u) - ex * sin(u));
    *ty = y + len * (ey * sin(u) + ex * cos(u));
}

/* Arrows are not to the scale of speed: 12-30 % of the largest radius,
 * longer for the larger impulse, so that both are seen. */
static double arrow_len(double dv, double dv_max, double size)
{
    double f = dv_max > 0.0 ? dv / dv_max : 1.0;
    return size * (0.12 + 0.18 * f);
}

/* The arcs of the transfer orbit drawn: A1→A2 solid, the rest dashed;
 * without A2 the whole orbit the craft flies is the "arc" (an open one
 * up to r = 5 p̃, as the renderer draws open conics). */
static void sketch_arcs(const tl_transfer *t, tl_result *res)
{
    double from = t->eta1p, to, rest0, rest1;
    if (t->status == TL_TRANSFER_FOUND) {
        to = t->eta2[0];
        rest0 = to;
        rest1 = from + TL_TWO_PI;
    } else if (t->e_t < 1.0) {
        to = rest0 = rest1 = from + TL_TWO_PI;
    } else {
        double lim = acos(-0.8 / t->e_t);
        to = fmax(from, lim);
        rest0 = -lim;
        rest1 = fmin(from, lim);
    }
    tl_result_set(res, O_ARC_FROM, from);
    tl_result_set(res, O_ARC_TO, to);
    tl_result_set(res, O_REST_FROM, rest0);
    tl_result_set(res, O_REST_TO, rest1);
}

static void sketch(const tl_transfer_in *in, const tl_transfer *t, tl_result *res)
{
    tl_result_set(res, O_P_INI, in->p1);
    tl_result_set(res, O_E_INI, in->e1);
    tl_result_set(res, O_P_FIN, in->p2);
    tl_result_set(res, O_E_FIN, in->e2);
    set_if(res, O_OM_FIN, in->side == TL_TRANSFER_OMEGA_ALONG ? in->omega : -in->omega);
    tl_result_set(res, O_R, TL_R_EARTH);
    if (!isfinite(t->p_t))
        return; /* no transfer orbit: the initial and final ones only */
    set_if(res, O_OM_TR, t->omega_t);
    sketch_arcs(t, res);
    double size = fmax(t->ra1, t->ra2), x1, y1, tx, ty;
    double dvmax = t->status == TL_TRANSFER_FOUND ? fmax(t->dV1, t->dV2) : t->dV1;
    polar_xy(t->r1, in->eta1, &x1, &y1);
    arrow_tip(x1, y1, in->eta1, t->theta1 + in->chi1, arrow_len(t->dV1, dvmax, size), &tx, &ty);
    tl_result_set(res, O_A1X, x1);
    tl_result_set(res, O_A1Y, y1);
    tl_result_set(res, O_IMP1X, tx);
    tl_result_set(res, O_IMP1Y, ty);
    double u2 = t->eta2[0] + t->omega_t, x2 = NAN, y2 = NAN;
    tx = ty = NAN;
    if (t->status == TL_TRANSFER_FOUND) {
        polar_xy(t->r2[0], u2, &x2, &y2);
        arrow_tip(x2, y2, u2, t->theta2 + t->chi2, arrow_len(t->dV2, dvmax, size), &tx, &ty);
    }
    set_if(res, O_A2X, x2);
    set_if(res, O_A2Y, y2);
    set_if(res, O_IMP2X, tx);
    set_if(res, O_IMP2Y, ty);
}

/* ---- the report of the sketch point -------------------------------------- */

static const char *status_text(tl_transfer_status s)
{
    switch (s) {
    case TL_TRANSFER_FOUND:
        return TL_N_("A2 found: the first crossing after A1");
    case TL_TRANSFER_NO_CROSSING:
        return TL_N_("no intersection: |F| > 1, the transfer orbit does not meet the final "
                     "orbit");
    case TL_TRANSFER_OPEN:
        return TL_N_("no transfer ellipse: the first impulse makes the orbit open (ẽ >= 1)");
    default:
        return TL_N_("no transfer orbit: the first impulse leaves no horizontal speed");
    }
}

static void report(const tl_transfer_in *in, const tl_transfer *t, long j, int k,
                   tl_result *res)
{
    tl_result_set_text(res, O_SWEPT_LABEL, studies[k].axis);
    tl_result_set_text(res, O_STATUS, status_text(t->status));
    tl_result_set_bool(res, O_FOUND, t->status == TL_TRANSFER_FOUND);
    tl_result_set(res, O_POINT, (double)(j + 1));
    tl_result_set(res, O_SKETCH_X, axis_value(in, k));
    tl_result_set(res, O_OMEGA, in->omega);
    tl_result_set(res, O_ETA1, in->eta1);
    tl_result_set(res, O_DV1N, in->dv1);
    tl_result_set(res, O_CHI1, in->chi1);
    const struct {
        size_t idx;
        double v;
    } items[] = {
        {O_RP1, t->rp1}, {O_RA1, t->ra1}, {O_VP1, t->Vp1}, {O_R1, t->r1}, {O_V1, t->V1},
        {O_THETA1, t->theta1}, {O_VC1, t->vc1}, {O_DV1, t->dV1}, {O_V1P, t->V1p},
        {O_DTHETA1, t->dtheta1}, {O_THETA1P, t->theta1p}, {O_HT, t->h_t}, {O_CT, t->C_t},
        {O_PT, t->p_t}, {O_ET, t->e_t}, {O_ETA1P, t->eta1p}, {O_DETA, t->deta},
        {O_ALPHA, t->alpha}, {O_A, t->a}, {O_F, t->F}, {O_PHI, t->phi}, {O_ETA2, t->eta2[0]},
        {O_ETA2P, t->eta2p[0]}, {O_R2, t->r2[0]}, {O_ETA2_O, t->eta2[1]},
        {O_ETA2P_O, t->eta2p[1]}, {O_R2_O, t->r2[1]}, {O_RP2, t->rp2}, {O_RA2, t->ra2},
        {O_V2, t->V2}, {O_THETA2, t->theta2}, {O_H2, t->h2}, {O_C2, t->C2}, {O_V2P, t->V2p},
        {O_THETA2P, t->theta2p}, {O_DV2, t->dV2}, {O_CHI2, t->chi2}, {O_DVSUM, t->dV_sum},
        {O_TM, t->t_m},
    };
    for (size_t i = 0; i < sizeof items / sizeof items[0]; i++)
        set_if(res, items[i].idx, items[i].v);
    if (t->status == TL_TRANSFER_FOUND)
        tl_result_set_bool(res, O_R_OK, t->r_ok);
    sketch(in, t, res);
}

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    res->method = "the lab's steps 1)-6): closed forms (2.2)-(2.48), (2.61)-(2.63), "
                  "Kepler's equation (2.46)";
    tl_series *s = tl_result_new_series(res, &series_defs[S_SWEEP]);
    if (!s)
        return res->status;
    int k = swept_study(si);
    long n = point_count(si), js = (long)si[P_SKETCH] - 1;
    if (js >= n)
        js = n - 1; /* without a sweep there is one point */
    long found = 0;
    double F_sketch = NAN;
    for (long j = 0; j < n; j++) {
        tl_transfer_in in = point_input(si, j, n);
        tl_transfer t;
        double row[NC];
        tl_transfer_solve(&in, &t);
        row_of(&in, &t, j, k, row);
        if (tl_series_append(s, row) != TL_OK)
            return tl_result_fail(res, TL_ENOMEM, "out of memory");
        found += t.status == TL_TRANSFER_FOUND;
        if (j == js) {
            report(&in, &t, j, k, res);
            F_sketch = t.F;
        }
    }
    /* nothing to study (and no curve to draw): say why */
    if (found == 0)
        return tl_result_fail(res, TL_EINFEASIBLE,
                              "none of the %ld points meets the final orbit: at the sketch "
                              "point F = %.6g (|F| > 1: no intersection (2.63)); change the "
                              "first impulse or the orbits",
                              n, F_sketch);
    return TL_OK;
}

/* ---- figures ------------------------------------------------------------ */

static const tl_figure_def figures[] = {
    {.id = "dv",
     .title = "Impulses ΔV and the transfer time t_m",
     .kind = TL_FIG_LINE,
     /* the run names the axis (swept_label); else the column's label */
     .xlabel = NULL,
     .ylabel = "impulse",
     .y2label = "transfer time t_m",
     .ncurves = 4,
     .curves = {{"sweep", "swept", "dV_sum", "ΔV_Σ", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"sweep", "swept", "dV1", "ΔV1", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"sweep", "swept", "dV2", "ΔV2", 0, TL_CURVE_AUTO, NULL, NULL, NULL, NULL,
                 NULL, NULL},
                {"sweep", "swept", "t_m", "t_m (right axis)", 1, TL_CURVE_DASHED, NULL, NULL,
                 NULL, NULL, NULL, NULL}},
     .nmarks = 1,
     .marks = {{"sketch_x", "sketch point", NULL, NULL, NULL, 0}},
     .xlabel_output = "swept_label"},
    {.id = "orbits",
     .title = "The manoeuvre: initial, transfer and final orbits",
     .kind = TL_FIG_ORBIT,
     .xlabel = "x",
     .ylabel = "y",
     .ncurves = 4,
     .curves = {{NULL, NULL, NULL, "initial orbit", 0, TL_CURVE_AUTO, NULL, "p_initial",
                 "e_initial", NULL, NULL, NULL},
                {NULL, NULL, NULL, "transfer arc A1→A2", 0, TL_CURVE_AUTO, NULL, "p_t", "e_t",
                 "omega_transfer", "arc_from", "arc_to"},
                {NULL, NULL, NULL, "rest of the transfer orbit", 0, TL_CURVE_DASHED, NULL,
                 "p_t", "e_t", "omega_transfer", "rest_from", "rest_to"},
                {NULL, NULL, NULL, "final orbit", 0, TL_CURVE_AUTO, NULL, "p_final", "e_final",
                 "omega_final", NULL, NULL}},
     /* the arrows' names are points at their tips: a point's label is
      * placed where it stays inside the plot, an arrow's is not */
     .nmarks = 6,
     .marks = {{"a1_x", "A1", "a1_y", NULL, NULL, 0},
               {"a2_x", "A2", "a2_y", NULL, NULL, 0},
               {"a1_x", "", "a1_y", "imp1_x", "imp1_y", 0},
               {"a2_x", "", "a2_y", "imp2_x", "imp2_y", 0},
               {"imp1_x", "ΔV1", "imp1_y", NULL, NULL, 0},
               {"imp2_x", "ΔV2", "imp2_y", NULL, NULL, 0}},
     .body_radius = "R",
     .body_label = "Earth"},
};

/* What the lab's report must contain: position and velocity at A1 and A2 before and after the impulses, the impulses, ΔV_Σ and t_m (PART 6, LAB 3). */
static const char *const report_items[] = {
    "r1", "V1", "theta1", "eta1", "V1p", "theta1p", "dV1", "chi1", "r2", "V2", "theta2",
    "eta2", "V2p", "theta2p", "dV2", "chi2", "dV_sum", "t_m",
};

const tl_problem tl_problem_transfer = {
    .id = "transfer",
    .chapter = 2,
    .section = "2.5",
    .kind = "lab",
    .title = "Trajectories of a two-impulse manoeuvre",
    .title_ru = "Исследование траекторий двухимпульсного маневра КА",
    .about = "A coplanar two-impulse transfer between elliptic orbits by the lab's steps: the "
             "state at A1 (2.16), (2.2), (2.40), (2.48); the first impulse Δv̄1 = ΔV1/V_c(r1) "
             "(2.22) at the angle χ1 from V1; the transfer orbit p̃, ẽ (2.2), (2.4), (2.15) "
             "and Δη = η1' - η1; its crossing A2 with the final orbit (2.61)-(2.63), with "
             "(2.62) corrected to F = (p̃ - p2)/sqrt((p̃ e2)^2 - 2 p2 p̃ ẽ e2 cos α + "
             "(p2 ẽ)^2); the speeds at A2, the second impulse ΔV2 and its direction χ2 from "
             "V2, ΔV_Σ, and the transfer time t_m (2.42), (2.46). The variant's interval is "
             "swept over `points` values; a point where |F| > 1 is reported as no "
             "intersection and the sweep goes on. A2 is the first crossing reached moving "
             "forward along the transfer orbit from A1; the other is shown too. Polar angles "
             "are counted from the initial perigee along the motion; the book's relation "
             "α = ω - Δη (η2' = η2 + α) puts the final perigee at -ω (omega_side = book), "
             "the choice `along` puts it at +ω (α = -ω - Δη). Angles are given in rad as in "
             "the variant table and shown in deg.",
    .params = params,
    .nparams = NP,
    .variant_file = "transfer.csv",
    .check = check,
    .run = run,
    .figures = figures,
    .nfigures = sizeof figures / sizeof figures[0],
    .outputs = outputs,
    .noutputs = NO,
    .series = series_defs,
    .nseries = NS,
    .report_items = report_items,
    .nreport_items = sizeof report_items / sizeof report_items[0],
};
