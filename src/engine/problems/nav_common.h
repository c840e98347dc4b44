/* trajlab: what the GLONASS problems (glonass, coverage, pseudorange;
 * sections 3.7-3.9, task 3.11) share: the constellation choice and the
 * satellites' positions at one moment. */
#ifndef TL_NAV_COMMON_H
#define TL_NAV_COMMON_H

#include <stddef.h>

#include "constants.h"
#include "constellation.h"
#include "param.h"
#include "series.h"

/* The options of the `constellation` choice (values tl_nav_constellation). */
extern const tl_choice tl_nav_constellation_options[4];
#define TL_NAV_N_CONSTELLATIONS 4

/* The parameter entry of the choice, for the problems' tables. */
#define TL_NAV_CONSTELLATION_PARAM                                                      \
    {"constellation", "constellation", "", "", 1.0, TL_NAV_FULL, 0, 3, TL_P_KEY, NULL, \
     NULL, TL_PK_CHOICE, tl_nav_constellation_options, TL_NAV_N_CONSTELLATIONS}

/* The user's point and elevation mask, shared by glonass and pseudorange:
 * [P_LAT] = TL_NAV_LAT_PARAM, ... */
#define TL_NAV_LAT_PARAM                                                                 \
    {"lat", "user's geodetic latitude", "φ", "deg", TL_DEG2RAD, 55.75, -90, 90, TL_P_KEY, \
     NULL, "a latitude is between the poles"}
#define TL_NAV_LON_PARAM                                                                 \
    {"lon", "user's longitude (east +)", "λ", "deg", TL_DEG2RAD, 37.62, -180, 360,        \
     TL_P_KEY, NULL, NULL}
#define TL_NAV_H_PARAM                                                                   \
    {"h", "user's height over the WGS-84 ellipsoid", "H", "km", 1e3, 0.2, -25, 2000, 0,   \
     NULL, "from the 6371-km sphere (21 km under the ellipsoid at the poles) to a low orbit"}
#define TL_NAV_MASK_PARAM                                                                \
    {"mask", "elevation mask", "γ_min", "deg", TL_DEG2RAD, 5, 0, 90, TL_P_KEY, NULL,       \
     "an elevation over the horizon (typically 5-10 deg, L2666)"}

/* The sidereal angle at t = 0 from S0 in hours of sidereal time: 15 deg
 * an hour, as in the ground track (L1412). */
double tl_nav_theta0(double s0_si);

/* Circles of a sky plot (x = (90 deg - el) sin A, y = (90 deg - el) cos A,
 * rad): rings at the elevations el[0..nel-1] and, with axes set, the
 * north-south and east-west diameters, separated by gap rows (NaN); into
 * a series of the two columns x, y. */
tl_status tl_nav_sky_rings(tl_series *s, const double *el, size_t nel, int axes);

#endif
