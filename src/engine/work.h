/* trajlab: the limits on the work of one run (issue 14).
 *
 * Every accepted input must run in bounded time and memory, so each
 * problem's check() estimates its work before the run from the values
 * (output rows, fixed integration steps, sweep points, iterations times
 * their cost) and refuses, naming the parameters and the limit, what
 * exceeds these. The limits are far above what the book's labs need (a
 * few thousand rows, 1e4-1e5 RK4 steps) and keep a run within seconds
 * and tens of megabytes.
 */
#ifndef TL_WORK_H
#define TL_WORK_H

/* Rows of one output table (a time history, a track, a sweep): 2e5 rows
 * of ~20 columns are ~30 MB in memory and in a CSV. */
#define TL_WORK_MAX_ROWS 2e5

/* Fixed steps (RK4) of one integration: ~0.5 s for the usual model. */
#define TL_WORK_MAX_STEPS 5e5

/* The points of an output grid of step h over a span (both in one unit):
 * the count a run will produce, as a double (it may be beyond any int). */
static inline double tl_work_points(double span, double h)
{
    return span / h + 1.0;
}

#endif
