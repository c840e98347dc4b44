/* trajlab: a small seeded pseudo-random generator for simulated
 * measurement noise (section 3.9): SplitMix64 (Steele, Lea, Flood 2014)
 * and normal deviates by the Box-Muller transform. The state lives in the
 * caller's struct: no globals, so a run with the same seed repeats. */
#ifndef TL_PRNG_H
#define TL_PRNG_H

#include <stdint.h>

typedef struct tl_rng {
    uint64_t state;
    double spare; /* the second Box-Muller deviate */
    int has_spare;
} tl_rng;

void tl_rng_seed(tl_rng *r, uint64_t seed);
/* The next 64 random bits. */
uint64_t tl_rng_next(tl_rng *r);
/* Uniform in (0, 1), never 0 or 1. */
double tl_rng_uniform(tl_rng *r);
/* Standard normal N(0, 1). */
double tl_rng_normal(tl_rng *r);

#endif
