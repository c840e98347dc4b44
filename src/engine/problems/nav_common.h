/* trajlab: what the GLONASS problems (glonass, coverage, pseudorange;
 * sections 3.7-3.9, task 3.11) share: the constellation choice and the
 * satellites' positions at one moment. */
#ifndef TL_NAV_COMMON_H
#define TL_NAV_COMMON_H

#include <stddef.h>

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

/* The sidereal angle at t = 0 from S0 in hours of sidereal time: 15 deg
 * an hour, as in the ground track (L1412). */
double tl_nav_theta0(double s0_si);

/* Circles of a sky plot (x = (90 deg - el) sin A, y = (90 deg - el) cos A,
 * rad): rings at the elevations el[0..nel-1] and, with axes set, the
 * north-south and east-west diameters, separated by gap rows (NaN); into
 * a series of the two columns x, y. */
tl_status tl_nav_sky_rings(tl_series *s, const double *el, size_t nel, int axes);

#endif
