/* trajlab: GLONASS constellations and their Earth-fixed positions
 * (sections 3.7-3.8); see constellation.h. */
#include "constellation.h"

#include <math.h>

#include "constants.h"
#include "frames.h"
#include "kepler.h"
#include "vecmat.h"

/* Section 3.8 (L2718-L2722) and the hint of task 3.11 (L2768): circular
 * orbits of radius 19100 + 6371 km, i = 64.8 deg; planes 1, 2, 3 in the
 * direction of the Earth's rotation, Omega = 0, 120, 240 deg; 8 slots a
 * plane 45 deg apart, numbered against the motion (u falls by 45 deg from
 * slot to slot); each plane shifted 15 deg in u from the previous one (in
 * the direction of motion: the book gives no sign; Walker 24/3/1). The
 * epoch values Omega_1 = 0 and u_1 = 0 are arbitrary (the book gives
 * none). The same rule wrote share data glonass.csv. */
#define GLONASS_RADIUS (19100.0e3 + TL_R_EARTH)
#define GLONASS_INCL (64.8 * TL_DEG2RAD)

/* Table 3.2 (L2731-L2746), 12 February 2007: number, plane/slot; the
 * first 10 are «В системе», the last 3 «На этапе входа в эксплуатацию». */
typedef struct slot_2007 {
    int glonass_no, slot;
} slot_2007;
static const slot_2007 table_3_2[] = {
    {796, 1}, {794, 2}, {795, 4}, {701, 6},  {797, 8},  {783, 18}, {798, 19},
    {792, 21}, {714, 23}, {713, 24}, {717, 10}, {715, 14}, {716, 15},
};
#define N_2007_IN_SYSTEM 10
#define N_2007_ALL (sizeof table_3_2 / sizeof table_3_2[0])

/* The nominal satellite of slot 1..24 (section 3.8). */
static tl_nav_sat nominal_slot(int slot)
{
    int plane = (slot - 1) / 8 + 1, k = (slot - 1) % 8 + 1;
    double u_deg = fmod(15.0 * (plane - 1) - 45.0 * (k - 1) + 720.0, 360.0);
    tl_nav_sat s = {slot, plane, 0, GLONASS_RADIUS, GLONASS_INCL,
                    120.0 * (plane - 1) * TL_DEG2RAD, u_deg * TL_DEG2RAD};
    return s;
}

size_t tl_nav_constellation_sats(int which, tl_nav_sat *out)
{
    size_t n = 0;
    switch (which) {
    case TL_NAV_FULL:
        for (int slot = 1; slot <= TL_NAV_MAX_SATS; slot++)
            out[n++] = nominal_slot(slot);
        break;
    case TL_NAV_2007:
    case TL_NAV_2007_ALL: {
        size_t m = which == TL_NAV_2007 ? N_2007_IN_SYSTEM : N_2007_ALL;
        for (size_t j = 0; j < m; j++) {
            out[n] = nominal_slot(table_3_2[j].slot);
            out[n++].glonass_no = table_3_2[j].glonass_no;
        }
        break;
    }
    case TL_NAV_ONE:
        out[n++] = nominal_slot(1);
        break;
    default:
        break;
    }
    return n;
}

/* ------------------------------------------------------------------
 * (2.52) X = r (cos u cos d + sin u cos i sin d),
 *        Y = r (-cos u sin d + sin u cos i cos d), Z = r sin u sin i,
 * d = S0 + omega_e t - Omega (L1508-L1510). The ground track's formula,
 * moved here from groundtrack.c unchanged (its numbers are golden).
 * ------------------------------------------------------------------ */
void tl_orbit_earth_fixed(double r, double u, double incl, double delta, double xyz[3])
{
    double cu = cos(u), su = sin(u), cd = cos(delta), sd = sin(delta);
    double ci = cos(incl), si_ = sin(incl);
    xyz[0] = r * (cu * cd + su * ci * sd);
    xyz[1] = r * (-cu * sd + su * ci * cd);
    xyz[2] = r * su * si_;
}

void tl_nav_sat_position(const tl_nav_sat *s, double theta0, double t, double xyz[3])
{
    double n = tl_mean_motion(s->radius, TL_MU_EARTH);
    double delta = theta0 + TL_OMEGA_EARTH * t - s->raan;
    tl_orbit_earth_fixed(s->radius, s->u0 + n * t, s->incl, delta, xyz);
}

double tl_nav_sat_period(const tl_nav_sat *s)
{
    return tl_period(s->radius, TL_MU_EARTH); /* (2.47) with a = r */
}

/* (3.72) gamma = arccos((r_p^2 + D^2 - R^2) / (2 r_p D)) - pi/2 (L2660-
 * L2664). With R^2 = |p + d|^2 = r_p^2 + 2 p.d + D^2 the argument is
 * -p.d / (r_p D), so gamma = asin(p.d / (r_p D)): the same angle, written
 * so that it keeps its precision near the zenith. */
double tl_nav_elevation(const double p[3], const double sat[3])
{
    double d[3];
    tl_vsub(sat, p, d);
    double rp = tl_vnorm(p), D = tl_vnorm(d);
    if (!(rp > 0) || !(D > 0))
        return D > 0 ? asin(d[2] / D) : TL_PI / 2;
    double s = tl_vdot(p, d) / (rp * D);
    return asin(s > 1 ? 1 : s < -1 ? -1 : s);
}

void tl_nav_azel(const double p[3], const double sat[3], double *az, double *el)
{
    double lat, lon, A[3][3], d[3], m[3];
    tl_latlon_from_xyz(p, &lat, &lon);
    tl_topo2geo(lat, lon, A); /* topocentric (x north, y up, z east) -> Earth-fixed */
    tl_vsub(sat, p, d);
    tl_mtxv(A, d, m);
    double a = atan2(m[2], m[0]);
    *az = a < 0 ? a + TL_TWO_PI : a;
    *el = tl_nav_elevation(p, sat);
}

/* The visibility zone: in the triangle (Earth centre, user, satellite)
 * the angle at the user is 90 deg + mask, so by the sine rule the angle
 * at the satellite is asin(rp cos(mask) / r) and the central angle is
 * 90 deg - mask - that = arccos(rp cos(mask) / r) - mask. */
double tl_nav_zone_angle(double rp, double r, double mask)
{
    if (!(r > rp))
        return 0;
    double psi = acos(rp * cos(mask) / r) - mask;
    return psi > 0 ? psi : 0;
}
