/* trajlab: what the GLONASS problems (glonass, coverage, pseudorange;
 * sections 3.7-3.9, task 3.11) share: the constellation choice and the
 * satellites' positions at one moment. */
#ifndef TL_NAV_COMMON_H
#define TL_NAV_COMMON_H

#include <stddef.h>

#include "constellation.h"
#include "param.h"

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

#endif
