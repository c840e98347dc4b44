/* trajlab: the GLONASS problems' shared choice; see nav_common.h. */
#include "nav_common.h"

#include "constants.h"

const tl_choice tl_nav_constellation_options[4] = {
    {"full", "full: 24 satellites in 3 planes (section 3.8)", TL_NAV_FULL},
    {"2007", "12 Feb 2007: the 10 in the system (table 3.2)", TL_NAV_2007},
    {"2007-all", "12 Feb 2007: all 13, with 3 being commissioned", TL_NAV_2007_ALL},
    {"one", "one satellite (slot 1): its visibility zone", TL_NAV_ONE},
};

double tl_nav_theta0(double s0_si)
{
    return s0_si / TL_HOUR_S * 15.0 * TL_DEG2RAD;
}
