/* angles: position and velocity of a spacecraft from measured angles,
 * sections 3.4-3.5 of the book, tasks 3.3-3.8.
 *
 * Frames: each station's measuring frame is topocentric (x north, y up,
 * z east; (3.41)); two stations have parallel frames, station 2 at
 * z = B on station 1's z axis (the base, L2178).  What is computed is a
 * choice:
 *   hproj  horizontal projection (3.28)-(3.30): D1 = B l2 / (n1 l2 - n2 l1);
 *   vproj  vertical projection (3.31)-(3.32): D1 = B m2 / (n1 m2 - n2 m1)
 *          [corr: the OCR prints the denominator "m1 m2 - m2 m1"];
 *   vcone  vertical cone (3.33)-(3.40): station 1 gives m1, n1, station 2
 *          only m2: D1 = B / (n1 +- sqrt(m1^2/m2^2 + n1^2 - 1));
 *   azel   azimuth and elevation of a satellite from a station (3.41),
 *          spherical Earth (task 3.7);
 *   vang   velocity from D, D', alpha, gamma and their rates (3.47)-(3.50)
 *          [corr: V_gamma = D gamma', V_alpha = D alpha' cos gamma];
 *   vcos   velocity from D, D', l, n, l', n' (task 3.8).
 * The directions of stations 1 and 2 are given as azimuth and elevation
 * and turned into direction cosines by (3.41) (task 3.3's form).
 */
#include <math.h>

#include "constants.h"
#include "frames.h"
#include "problem.h"
#include "vecmat.h"

enum { W_HPROJ, W_VPROJ, W_VCONE, W_AZEL, W_VANG, W_VCOS };
static const tl_choice what_opts[] = {
    {"hproj", "position: horizontal-projection formula (3.29)", W_HPROJ},
    {"vproj", "position: vertical-projection formula (3.32)", W_VPROJ},
    {"vcone", "position: vertical-cone formula (3.40)", W_VCONE},
    {"azel", "azimuth and elevation of a satellite from a station (3.41)", W_AZEL},
    {"vang", "velocity from D, D', angles and their rates (3.47)-(3.50)", W_VANG},
    {"vcos", "velocity from D, D', l, n and their rates (task 3.8)", W_VCOS},
};
enum { R_PLUS, R_MINUS };
static const tl_choice root_opts[] = {
    {"plus", "+ before the root in (3.40)", R_PLUS},
    {"minus", "- before the root in (3.40)", R_MINUS},
};

enum {
    P_WHAT, P_B, P_A1, P_G1, P_A2, P_G2, P_ROOT,
    P_LATP, P_LONP, P_SLAT, P_SLON, P_SR, P_GMIN,
    P_D, P_DDOT, P_ADOT, P_GDOT, P_L, P_N, P_LDOT, P_NDOT, NP
};

#define ANG(nm, lab, sym, def, lo, hi, why)                                             \
    {nm, lab, sym, "deg", TL_DEG2RAD, def, lo, hi, 0, NULL, why}

/* The defaults put C at (300, 200, 50) km in station 1's frame, B = 100
 * km, the angles to 4 decimals (the lines then miss by metres). */
static const tl_param_def params[NP] = {
    [P_WHAT] = {"what", "what to compute", "", "", 1.0, W_HPROJ, 0, 5, 0, NULL, NULL,
                TL_PK_CHOICE, what_opts, sizeof what_opts / sizeof what_opts[0]},
    [P_B] = {"B", "measuring base O1O2 (along z)", "B", "km", 1e3, 100, 0, 1e5,
             TL_P_MIN_OPEN, NULL, "the base is a positive length"},
    [P_A1] = ANG("a1", "azimuth at station 1", "α1", 9.4623, -360, 360, NULL),
    [P_G1] = ANG("g1", "elevation at station 1", "γ1", 33.3288, -90, 90,
                 "an elevation is within +-90 deg"),
    [P_A2] = ANG("a2", "azimuth at station 2", "α2", -9.4623, -360, 360, NULL),
    [P_G2] = ANG("g2", "elevation at station 2", "γ2", 33.3288, -90, 90,
                 "an elevation is within +-90 deg"),
    [P_ROOT] = {"root", "sign before the root in (3.40)", "±", "", 1.0, R_PLUS, 0, 1, 0, NULL,
                NULL, TL_PK_CHOICE, root_opts, sizeof root_opts / sizeof root_opts[0]},
    [P_LATP] = ANG("latp", "station latitude (geocentric)", "φ_p", 45, -90, 90,
                   "latitudes are within +-90 deg"),
    [P_LONP] = ANG("lonp", "station longitude", "λ_p", 60, -360, 360, NULL),
    [P_SLAT] = ANG("slat", "satellite latitude (geocentric)", "φ", 0, -90, 90,
                   "latitudes are within +-90 deg"),
    [P_SLON] = ANG("slon", "satellite longitude", "λ", 45, -360, 360, NULL),
    [P_SR] = {"sr", "satellite radius (geostationary: 42164 km)", "r", "km", 1e3, 42164, 0, 1e6,
              TL_P_MIN_OPEN, NULL, NULL},
    [P_GMIN] = ANG("gmin", "visibility elevation γ_p (task 3.6)", "γ_p", 0, 0, 90,
                   "an elevation mask is within 0-90 deg"),
    [P_D] = {"D", "slant range D", "D", "km", 1e3, 1000, 0, 1e6, TL_P_MIN_OPEN, NULL,
             "a range is positive"},
    [P_DDOT] = {"Ddot", "radial velocity D'", "Ḋ", "km/s", 1e3, 1, -100, 100, 0, NULL, NULL},
    [P_ADOT] = {"adot", "azimuth rate α'", "α̇", "deg/s", TL_DEG2RAD, 0.1, -100, 100, 0, NULL,
                NULL},
    [P_GDOT] = {"gdot", "elevation rate γ'", "γ̇", "deg/s", TL_DEG2RAD, 0.05, -100, 100, 0,
                NULL, NULL},
    [P_L] = {"l", "direction cosine l", "l", "", 1.0, 0.6, -1, 1, 0, NULL,
             "a direction cosine is within +-1"},
    [P_N] = {"n", "direction cosine n", "n", "", 1.0, 0.3, -1, 1, 0, NULL,
             "a direction cosine is within +-1"},
    [P_LDOT] = {"ldot", "rate l'", "l̇", "1/s", 1.0, 1e-3, -1, 1, 0, NULL, NULL},
    [P_NDOT] = {"ndot", "rate n'", "ṅ", "1/s", 1.0, -5e-4, -1, 1, 0, NULL, NULL},
};

static const tl_column plan_cols[] = {
    {"z", "z (east)", "km", 1e3},
    {"x", "x (north)", "km", 1e3},
};
enum { S_LINE1, S_LINE2, NS };
static const tl_series_def series_defs[NS] = {
    [S_LINE1] = {"line1", "line of sight from O1, horizontal plane", plan_cols, 2},
    [S_LINE2] = {"line2", "second line: O2C, north or V, horizontal plane", plan_cols, 2},
};

enum {
    O_D1, O_X1, O_Y1, O_Z1, O_D1ALT, O_DEN, O_MISS, O_L1, O_M1, O_N1, O_L2, O_M2, O_N2,
    O_AZ, O_EL, O_VIS, O_VX, O_VY, O_VZ, O_V, NO
};
static const tl_output_def outputs[NO] = {
    [O_D1] = TL_OUT("D1", "slant range D1 = |O1C|", "km", 1e3),
    [O_X1] = TL_OUT("X1", "X1 (north)", "km", 1e3),
    [O_Y1] = TL_OUT("Y1", "Y1 (up)", "km", 1e3),
    [O_Z1] = TL_OUT("Z1", "Z1 (east)", "km", 1e3),
    [O_D1ALT] = TL_OUT("D1_other", "D1 by the other sign in (3.40)", "km", 1e3),
    [O_DEN] = TL_OUT("denominator", "denominator of the formula (0: singular)", "", 1.0),
    [O_MISS] = TL_OUT("miss", "distance from C to the line of sight from O2", "km", 1e3),
    [O_L1] = TL_OUT("l1", "direction cosine l1", "", 1.0),
    [O_M1] = TL_OUT("m1", "direction cosine m1", "", 1.0),
    [O_N1] = TL_OUT("n1", "direction cosine n1", "", 1.0),
    [O_L2] = TL_OUT("l2", "direction cosine l2", "", 1.0),
    [O_M2] = TL_OUT("m2", "direction cosine m2", "", 1.0),
    [O_N2] = TL_OUT("n2", "direction cosine n2", "", 1.0),
    [O_AZ] = TL_OUT("azimuth", "azimuth α", "deg", TL_DEG2RAD),
    [O_EL] = TL_OUT("elevation", "elevation γ", "deg", TL_DEG2RAD),
    [O_VIS] = {"visible", "visible: γ > γ_p (task 3.6)", "", 1.0, TL_VAL_BOOL},
    [O_VX] = TL_OUT("Vx", "V_x (north)", "km/s", 1e3),
    [O_VY] = TL_OUT("Vy", "V_y (up)", "km/s", 1e3),
    [O_VZ] = TL_OUT("Vz", "V_z (east)", "km/s", 1e3),
    [O_V] = TL_OUT("V", "speed |V|", "km/s", 1e3),
};

/* (3.41) l = cos g cos a, m = sin g, n = cos g sin a. */
static void cosines(double az, double el, double c[3])
{
    c[0] = cos(el) * cos(az);
    c[1] = sin(el);
    c[2] = cos(el) * sin(az);
}

/* A denominator this small (the cosines are of order 1) is singular. */
#define SING 1e-9

/* (3.29) horizontal projection D1 = B l2 / (n1 l2 - n2 l1). */
static double den_hproj(const double c1[3], const double c2[3])
{
    return c1[2] * c2[0] - c2[2] * c1[0];
}

/* (3.32) vertical projection D1 = B m2 / (n1 m2 - n2 m1) [corr]. */
static double den_vproj(const double c1[3], const double c2[3])
{
    return c1[2] * c2[1] - c2[2] * c1[1];
}

/* (3.40) the radicand m1^2/m2^2 + n1^2 - 1 of the vertical cone. */
static double cone_radicand(const double c1[3], double m2)
{
    return c1[1] * c1[1] / (m2 * m2) + c1[2] * c1[2] - 1.0;
}

/* (3.40) D1 = B / (n1 + sign sqrt(...)), sign = +1 or -1. */
static double cone_range(double B, const double c1[3], double m2, double sign)
{
    return B / (c1[2] + sign * sqrt(cone_radicand(c1, m2)));
}

static tl_status check_two_stations(const double *si, tl_error *err)
{
    double c1[3], c2[3];
    cosines(si[P_A1], si[P_G1], c1);
    cosines(si[P_A2], si[P_G2], c2);
    int what = (int)si[P_WHAT];
    if (what == W_HPROJ && fabs(den_hproj(c1, c2)) < SING) {
        if (fabs(c1[0]) < SING && fabs(c2[0]) < SING)
            return tl_error_set(err, TL_EINVAL,
                                "a1 = %g, a2 = %g deg: l1 = l2 = 0, the object is in the vertical "
                                "base plane O1y1z1, where the horizontal projection (3.29) is "
                                "singular; use the vertical projection (what = vproj)",
                                si[P_A1] / TL_DEG2RAD, si[P_A2] / TL_DEG2RAD);
        return tl_error_set(err, TL_EINVAL,
                            "a1 = %g, a2 = %g deg: n1 l2 - n2 l1 = 0, the horizontal projections "
                            "of the lines of sight are parallel: (3.29) has no solution",
                            si[P_A1] / TL_DEG2RAD, si[P_A2] / TL_DEG2RAD);
    }
    if (what == W_VPROJ && fabs(den_vproj(c1, c2)) < SING) {
        if (fabs(c1[1]) < SING && fabs(c2[1]) < SING)
            return tl_error_set(err, TL_EINVAL,
                                "g1 = %g, g2 = %g deg: m1 = m2 = 0, the object is in the "
                                "horizontal base plane O1x1z1, where the vertical projection "
                                "(3.32) is singular; use the horizontal projection (what = hproj)",
                                si[P_G1] / TL_DEG2RAD, si[P_G2] / TL_DEG2RAD);
        return tl_error_set(err, TL_EINVAL,
                            "g1 = %g, g2 = %g deg: n1 m2 - n2 m1 = 0, the vertical projections "
                            "of the lines of sight are parallel: (3.32) has no solution",
                            si[P_G1] / TL_DEG2RAD, si[P_G2] / TL_DEG2RAD);
    }
    if (what != W_VCONE)
        return TL_OK;
    if (fabs(c2[1]) < SING || fabs(c1[1]) < SING)
        return tl_error_set(err, TL_EINVAL,
                            "g1 = %g, g2 = %g deg: the vertical cone (3.40) needs m1 and m2 "
                            "non-zero (elevations off the horizon)",
                            si[P_G1] / TL_DEG2RAD, si[P_G2] / TL_DEG2RAD);
    if (cone_radicand(c1, c2[1]) < 0.0)
        return tl_error_set(err, TL_EINVAL,
                            "g1 = %g, g2 = %g deg: m1^2/m2^2 + n1^2 - 1 = %.3g < 0: the line of "
                            "sight from O1 misses the cone of elevation g2 around O2",
                            si[P_G1] / TL_DEG2RAD, si[P_G2] / TL_DEG2RAD,
                            cone_radicand(c1, c2[1]));
    double sign = si[P_ROOT] == R_PLUS ? 1.0 : -1.0;
    double den = c1[2] + sign * sqrt(cone_radicand(c1, c2[1]));
    if (!(den > SING))
        return tl_error_set(err, TL_EINVAL,
                            "root = %s: n1 %s sqrt(...) = %.3g: that intersection is at "
                            "infinity or behind station 1 (D1 <= 0); take the other root",
                            sign > 0 ? "plus" : "minus", sign > 0 ? "+" : "-", den);
    return TL_OK;
}

static void velocity_angles(double D, double Ddot, double a, double g, double adot,
                            double gdot, double V[3]);
static void velocity_cosines(double D, double Ddot, double l, double n, double ldot,
                             double ndot, double pos[3], double V[3]);

/* The speed the range and its rates give: faster than any spacecraft (the
 * property test found 9e7 m/s reported) means the rates or D are mistyped. */
#define V_MAX 1e6

static tl_status check_speed(const double *si, tl_error *err)
{
    double V[3], pos[3];
    if ((int)si[P_WHAT] == W_VANG)
        velocity_angles(si[P_D], si[P_DDOT], si[P_A1], si[P_G1], si[P_ADOT], si[P_GDOT], V);
    else
        velocity_cosines(si[P_D], si[P_DDOT], si[P_L], si[P_N], si[P_LDOT], si[P_NDOT], pos,
                         V);
    double v = tl_vnorm(V);
    if (!(v <= V_MAX))
        return tl_error_set(err, TL_EINVAL,
                            "D = %g km with D' and the angle rates gives |V| = %.3g km/s, "
                            "more than %g km/s: no spacecraft is that fast; take a smaller D "
                            "or smaller rates",
                            si[P_D] / 1e3, v / 1e3, V_MAX / 1e3);
    return TL_OK;
}

static tl_status check(const double *si, tl_error *err)
{
    int what = (int)si[P_WHAT];
    if (what <= W_VCONE)
        return check_two_stations(si, err);
    if (what == W_AZEL) {
        if (si[P_SR] <= TL_R_EARTH)
            return tl_error_set(err, TL_EINVAL,
                                "sr = %g km: the satellite must be above the spherical Earth, "
                                "sr > %g km", si[P_SR] / 1e3, TL_R_EARTH / 1e3);
        return TL_OK;
    }
    if (what == W_VCOS) {
        double m2 = 1.0 - si[P_L] * si[P_L] - si[P_N] * si[P_N];
        if (m2 < -1e-12)
            return tl_error_set(err, TL_EINVAL,
                                "l = %g, n = %g: l^2 + n^2 = %g > 1 is not a direction (3.25)",
                                si[P_L], si[P_N], si[P_L] * si[P_L] + si[P_N] * si[P_N]);
        if (m2 < 1e-12)
            return tl_error_set(err, TL_EINVAL,
                                "l = %g, n = %g: m = 0, the object is on the horizon, where "
                                "Y' = (D D' - X X' - Z Z') / Y is undetermined",
                                si[P_L], si[P_N]);
    }
    if (what == W_VANG || what == W_VCOS)
        return check_speed(si, err);
    return TL_OK;
}

static tl_status append2(tl_series *s, double z, double x)
{
    double row[2] = {z, x};
    return tl_series_append(s, row);
}

/* A segment of the plan view from (z0, x0) to (z1, x1). */
static tl_status segment(tl_series *s, double z0, double x0, double z1, double x1)
{
    if (append2(s, z0, x0) != TL_OK)
        return TL_ENOMEM;
    return append2(s, z1, x1);
}

static void set_position(tl_result *res, double D1, const double c1[3], double pos[3])
{
    for (int k = 0; k < 3; k++)
        pos[k] = D1 * c1[k]; /* (3.30) */
    tl_result_set(res, O_D1, D1);
    tl_result_set(res, O_X1, pos[0]);
    tl_result_set(res, O_Y1, pos[1]);
    tl_result_set(res, O_Z1, pos[2]);
}

/* Distance from C to the line from O2 = (0, 0, B) along c2: how far the
 * measurements are from a common point. */
static double miss_of(const double pos[3], double B, const double c2[3])
{
    double w[3] = {pos[0], pos[1], pos[2] - B}, t = tl_vdot(w, c2), q[3];
    tl_vaxpy(w, -t, c2, q);
    return tl_vnorm(q);
}

static tl_status run_two_stations(const double *si, tl_series *s1, tl_series *s2,
                                  tl_result *res)
{
    double c1[3], c2[3], B = si[P_B], D1, den, pos[3];
    int what = (int)si[P_WHAT];
    cosines(si[P_A1], si[P_G1], c1);
    cosines(si[P_A2], si[P_G2], c2);
    if (what == W_HPROJ) {
        den = den_hproj(c1, c2);
        D1 = B * c2[0] / den; /* (3.29) */
    } else if (what == W_VPROJ) {
        den = den_vproj(c1, c2);
        D1 = B * c2[1] / den; /* (3.32) */
    } else {
        double sign = si[P_ROOT] == R_PLUS ? 1.0 : -1.0;
        den = c1[2] + sign * sqrt(cone_radicand(c1, c2[1]));
        D1 = cone_range(B, c1, c2[1], sign); /* (3.40) */
        tl_result_set(res, O_D1ALT, cone_range(B, c1, c2[1], -sign));
    }
    tl_result_set(res, O_DEN, den);
    set_position(res, D1, c1, pos);
    tl_result_set(res, O_MISS, miss_of(pos, B, c2));
    tl_result_set(res, O_L1, c1[0]);
    tl_result_set(res, O_M1, c1[1]);
    tl_result_set(res, O_N1, c1[2]);
    tl_result_set(res, O_L2, c2[0]);
    tl_result_set(res, O_M2, c2[1]);
    tl_result_set(res, O_N2, c2[2]);
    /* the plan: O1 -> C, O2 -> C, as far as C's distance along the line */
    double t2 = tl_vdot((double[3]){pos[0], pos[1], pos[2] - B}, c2);
    if (segment(s1, 0.0, 0.0, pos[2], pos[0]) != TL_OK ||
        segment(s2, B, 0.0, B + t2 * c2[2], t2 * c2[0]) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

/* Task 3.7: the satellite seen from a station on the spherical Earth:
 * the Earth-fixed difference turned into the station's topocentric frame
 * (1.4), then (3.41) read backwards: alpha = atan2(n, l), gamma = asin m. */
static tl_status run_azel(const double *si, tl_series *s1, tl_series *s2, tl_result *res)
{
    double A[3][3], rp[3], rs[3], d[3], topo[3], c[3];
    double latp = si[P_LATP], lonp = si[P_LONP];
    tl_vset(TL_R_EARTH * cos(latp) * cos(lonp), TL_R_EARTH * cos(latp) * sin(lonp),
            TL_R_EARTH * sin(latp), rp);
    tl_vset(si[P_SR] * cos(si[P_SLAT]) * cos(si[P_SLON]),
            si[P_SR] * cos(si[P_SLAT]) * sin(si[P_SLON]), si[P_SR] * sin(si[P_SLAT]), rs);
    tl_vsub(rs, rp, d);
    tl_topo2geo(latp, lonp, A);
    tl_mtxv(A, d, topo);
    double D = tl_vunit(topo, c);
    double az = atan2(c[2], c[0]), el = asin(c[1]);
    if (az < 0.0)
        az += TL_TWO_PI;
    set_position(res, D, c, topo);
    tl_result_set(res, O_L1, c[0]);
    tl_result_set(res, O_M1, c[1]);
    tl_result_set(res, O_N1, c[2]);
    tl_result_set(res, O_AZ, az);
    tl_result_set(res, O_EL, el);
    tl_result_set_bool(res, O_VIS, el > si[P_GMIN]);
    /* the plan: O1 -> C; the station's north-south axis and a short east
     * tick (so the axis is inside the frame), a gap (NaN) between them */
    double h = hypot(topo[0], topo[2]);
    if (segment(s1, 0.0, 0.0, topo[2], topo[0]) != TL_OK ||
        segment(s2, 0.0, -h, 0.0, h) != TL_OK || append2(s2, NAN, NAN) != TL_OK ||
        segment(s2, 0.0, 0.0, 0.2 * h, 0.0) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

/* (3.47)-(3.50) velocity from one station: V = A^T V_w with A (3.48) and
 * V_w = [D', D gamma', D alpha' cos gamma] (3.49) [corr]. */
static void velocity_angles(double D, double Ddot, double a, double g, double adot,
                            double gdot, double V[3])
{
    double ca = cos(a), sa = sin(a), cg = cos(g), sg = sin(g);
    double A[3][3] = {{ca * cg, sg, sa * cg}, {-ca * sg, cg, -sa * sg}, {-sa, 0.0, ca}};
    double Vw[3] = {Ddot, D * gdot, D * adot * cg};
    tl_mtxv(A, Vw, V);
}

/* Task 3.8: X = l D, Z = n D, Y = m D (m = +sqrt(1 - l^2 - n^2), the
 * object above the horizon); X' = l' D + l D', Z' = n' D + n D', and
 * from D D' = X X' + Y Y' + Z Z' (D^2 = X^2 + Y^2 + Z^2 differentiated):
 * Y' = (D D' - X X' - Z Z') / Y. */
static void velocity_cosines(double D, double Ddot, double l, double n, double ldot,
                             double ndot, double pos[3], double V[3])
{
    double m = sqrt(fmax(0.0, 1.0 - l * l - n * n));
    pos[0] = l * D;
    pos[1] = m * D;
    pos[2] = n * D;
    V[0] = ldot * D + l * Ddot;
    V[2] = ndot * D + n * Ddot;
    V[1] = (D * Ddot - pos[0] * V[0] - pos[2] * V[2]) / pos[1];
}

static tl_status run_velocity(const double *si, tl_series *s1, tl_series *s2, tl_result *res)
{
    double V[3], pos[3], c[3];
    double D = si[P_D];
    if ((int)si[P_WHAT] == W_VANG) {
        velocity_angles(D, si[P_DDOT], si[P_A1], si[P_G1], si[P_ADOT], si[P_GDOT], V);
        cosines(si[P_A1], si[P_G1], c);
    } else {
        velocity_cosines(D, si[P_DDOT], si[P_L], si[P_N], si[P_LDOT], si[P_NDOT], pos, V);
        tl_vscale(1.0 / D, pos, c);
    }
    set_position(res, D, c, pos);
    tl_result_set(res, O_L1, c[0]);
    tl_result_set(res, O_M1, c[1]);
    tl_result_set(res, O_N1, c[2]);
    tl_result_set(res, O_VX, V[0]);
    tl_result_set(res, O_VY, V[1]);
    tl_result_set(res, O_VZ, V[2]);
    double v = tl_vnorm(V);
    tl_result_set(res, O_V, v);
    /* the plan: O1 -> C, then V from C drawn as long as a third of D */
    double k = v > 0.0 ? D / (3.0 * v) : 0.0;
    if (segment(s1, 0.0, 0.0, pos[2], pos[0]) != TL_OK ||
        segment(s2, pos[2], pos[0], pos[2] + k * V[2], pos[0] + k * V[0]) != TL_OK)
        return tl_result_fail(res, TL_ENOMEM, "out of memory");
    return TL_OK;
}

static const char *const method_text[] = {
    TL_N_("horizontal-projection formula (3.29)"),
    TL_N_("vertical-projection formula (3.32)"),
    TL_N_("vertical-cone formula (3.40)"),
    TL_N_("azimuth and elevation (3.41), spherical Earth"),
    TL_N_("velocity (3.47)-(3.50)"),
    TL_N_("velocity from direction cosines (task 3.8)"),
};

static tl_status run(const double *si, const tl_run_opts *opts, tl_result *res)
{
    (void)opts;
    tl_series *s1 = tl_result_new_series(res, &series_defs[S_LINE1]);
    tl_series *s2 = s1 ? tl_result_new_series(res, &series_defs[S_LINE2]) : NULL;
    if (!s2)
        return res->status;
    int what = (int)si[P_WHAT];
    res->method = method_text[what];
    if (what <= W_VCONE)
        return run_two_stations(si, s1, s2, res);
    if (what == W_AZEL)
        return run_azel(si, s1, s2, res);
    return run_velocity(si, s1, s2, res);
}

static const tl_figure_def figures[] = {
    {.id = "plan",
     .title = "Lines of sight in the horizontal plane",
     .kind = TL_FIG_LINE,
     .xlabel = "z (east)",
     .ylabel = "x (north)",
     .ncurves = 2,
     .curves = {{"line1", "z", "x", "line of sight from O1", 0, TL_CURVE_LINE},
                {"line2", "z", "x", "O2C; N-S axis and east (azel); V from C (velocity)", 0,
                 TL_CURVE_DASHED}},
     .nmarks = 1,
     .marks = {{"Z1", "C", "X1", NULL, NULL, 0}}},
};

static const tl_preset presets[] = {
    {"3.7", "Azimuth and elevation of a geostationary satellite",
     "A geostationary spacecraft is over longitude 45 deg; a station on the surface of a "
     "spherical Earth is at geocentric latitude 45 deg, longitude 60 deg. Find the direction "
     "cosines of the line of sight in the station's topocentric frame, and the azimuth and "
     "elevation. The geostationary radius 42164 km is ours (the task gives none).",
     "what=azel latp=45 lonp=60 slat=0 slon=45 sr=42164", NULL},
};

const tl_problem tl_problem_angles = {
    .id = "angles",
    .chapter = 3,
    .section = "3.4",
    .kind = "task",
    .title = "Position and velocity from measured angles",
    .title_ru = "Определение координат КА по измеренным угловым величинам",
    .about = "Two stations on a base B measure directions (azimuth and elevation, turned into "
             "direction cosines by (3.41)): the position by the horizontal-projection (3.29), "
             "vertical-projection (3.32) or vertical-cone (3.40) formula with (3.30), their "
             "singular cases refused with the reason; the azimuth and elevation of a satellite "
             "from a station (3.41) (task 3.7); the velocity from one station's D, D', angles "
             "and angle rates (3.47)-(3.50), or from D, D', l, n, l', n' (task 3.8).",
    .params = params,
    .nparams = NP,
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
