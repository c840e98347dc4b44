/* trajlab: the GLONASS problems' shared choice; see nav_common.h. */
#include "nav_common.h"

#include <math.h>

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

/* Circles of the sky plot: rings of elevation el (one per entry), and the
 * north-south and east-west diameters when axes is set; gaps between. */
tl_status tl_nav_sky_rings(tl_series *s, const double *el, size_t nel, int axes)
{
    double gap[2] = {NAN, NAN};
    for (size_t j = 0; j < nel; j++) {
        double rho = TL_PI / 2 - el[j];
        for (int k = 0; k <= 120; k++) {
            double a = TL_TWO_PI * k / 120.0, row[2] = {rho * sin(a), rho * cos(a)};
            if (tl_series_append(s, row) != TL_OK)
                return TL_ENOMEM;
        }
        if (tl_series_append(s, gap) != TL_OK)
            return TL_ENOMEM;
    }
    if (axes) {
        double r = TL_PI / 2, pts[6][2] = {{0, -r}, {0, r}, {NAN, NAN}, {-r, 0}, {r, 0},
                                            {NAN, NAN}};
        for (int k = 0; k < 6; k++)
            if (tl_series_append(s, pts[k]) != TL_OK)
                return TL_ENOMEM;
    }
    return TL_OK;
}

