#include "io/units.h"

#include <stdio.h>
#include <string.h>

#include "engine/constants.h"
#include "engine/status.h" /* TL_N_ */

/* The units of the problems' table inputs and a few a spreadsheet or
 * another program is likely to write instead. */
static const tl_unit units[] = {
    {"s", TL_N_("time"), 1.0},
    {"min", TL_N_("time"), 60.0},
    {"h", TL_N_("time"), 3600.0},
    {"deg", TL_N_("angle"), TL_DEG2RAD},
    {"rad", TL_N_("angle"), 1.0},
    {"m", TL_N_("length"), 1.0},
    {"km", TL_N_("length"), 1000.0},
};

const tl_unit *tl_units(size_t *n)
{
    *n = sizeof units / sizeof units[0];
    return units;
}

const tl_unit *tl_unit_find(const char *name)
{
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(units[i].name, name) == 0)
            return &units[i];
    return NULL;
}

const char *tl_unit_names(const char *kind, char *buf, size_t len)
{
    size_t used = 0;
    if (len)
        buf[0] = '\0';
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
        if (strcmp(units[i].kind, kind) != 0 || used >= len)
            continue;
        int k = snprintf(buf + used, len - used, "%s%s", used ? ", " : "", units[i].name);
        used += k > 0 ? (size_t)k : 0;
    }
    return buf;
}
