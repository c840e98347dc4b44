/* trajlab: SplitMix64 and Box-Muller; see prng.h. */
#include "prng.h"

#include <math.h>

#include "constants.h"

void tl_rng_seed(tl_rng *r, uint64_t seed)
{
    r->state = seed;
    r->spare = 0;
    r->has_spare = 0;
}

uint64_t tl_rng_next(tl_rng *r)
{
    uint64_t z = (r->state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

double tl_rng_uniform(tl_rng *r)
{
    /* 53 random bits, shifted by half a unit off 0 */
    return ((double)(tl_rng_next(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double tl_rng_normal(tl_rng *r)
{
    if (r->has_spare) {
        r->has_spare = 0;
        return r->spare;
    }
    double u1 = tl_rng_uniform(r), u2 = tl_rng_uniform(r);
    double m = sqrt(-2.0 * log(u1));
    r->spare = m * sin(TL_TWO_PI * u2);
    r->has_spare = 1;
    return m * cos(TL_TWO_PI * u2);
}
