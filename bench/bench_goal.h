/* trajlab benchmarks: one line per goal, the format bench/run-benches.sh
 * collects into the summary of `make bench` and bench/RESULTS.md:
 *
 *   goal: NAME  MEASURED UNIT  goal REL GOAL UNIT  ratio R  met|MISSED
 *
 * REL is "<" (lower is better) or ">=" (higher is better); the ratio is
 * MEASURED / GOAL, so a "<" goal is met below 1 and a ">=" goal at 1 or
 * more. A bench prints every goal it measures and exits non-zero only
 * when a goal is missed or it could not measure. */
#ifndef TL_BENCH_GOAL_H
#define TL_BENCH_GOAL_H

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Prints the goal line; 1 when the goal is missed (or not measured: NaN). */
static inline int bench_goal(const char *name, double measured, const char *unit,
                             const char *rel, double goal)
{
    int higher = strcmp(rel, ">=") == 0;
    double ratio = measured / goal;
    int met = isfinite(ratio) && (higher ? ratio >= 1.0 : ratio < 1.0);
    printf("goal: %-34s %10.4g %-3s goal %-2s %-8.4g %-3s ratio %6.3f  %s\n", name, measured,
           unit, rel, goal, unit, ratio, met ? "met" : "MISSED");
    fflush(stdout);
    return !met;
}

#endif
