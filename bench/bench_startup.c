/* trajlab benchmark: process start-up (issue 15).
 *
 *   bench_startup [TRAJLAB [BASELINE]]
 *
 * Runs, in rounds, /bin/true, `TRAJLAB --version` and a figure-free run
 * (`TRAJLAB run entry`, the summary only), each as its own process, and
 * reads each child's CPU time (user + system) from wait4(). The programs
 * of one round run back to back, in an order that rotates from round to
 * round, so the load of a shared machine falls on all of them alike; the
 * medians over the rounds are printed, and the ratio of each to /bin/true
 * in the same run. With BASELINE (another trajlab binary, e.g. the one of
 * main) it is timed in the same rounds and the ratio new / old printed: the
 * goal is a start-up cost (the time beyond /bin/true's) at most half the
 * baseline's. Without BASELINE the goal is judged against main's start-up
 * cost before issue 15, in units of /bin/true's time of the same run
 * (main, 2026-12-23, medians of 41 paired rounds on the 2-core machine:
 * --version 5.7-6.3 x /bin/true, so 4.9 beyond it; run entry 6.4-7.2 x,
 * so 5.8 beyond it).
 * Also timed, not judged: `TRAJLAB run entry --out DIR`, the same run
 * writing its 5 figures (PNG) and CSV files, and the difference per figure.
 * Exit status 1 if a goal is missed. Environment: BENCH_ROUNDS (default 41).
 */
#define _GNU_SOURCE
#include "bench_goal.h"
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

extern char **environ;

#define MAXP 7
#define MAXR 401

typedef struct prog {
    const char *name;
    char *argv[6];
    double cpu[MAXR];
} prog;

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One run of p: its CPU time in ms, or -1 when it could not run or failed. */
static double run_once(prog *p)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    int rc = posix_spawn(&pid, p->argv[0], &fa, NULL, p->argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1;
    int status;
    struct rusage ru;
    if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        return -1;
    return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
           (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof v[0], cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv)
{
    /* argv strings of the children (spawn takes char *const []) */
    static char s_true[] = "/bin/true", s_tl[] = "./trajlab", s_ver[] = "--version",
                s_run[] = "run", s_entry[] = "entry";
    char *tl = argc > 1 ? argv[1] : s_tl;
    char *base = argc > 2 ? argv[2] : NULL;
    const char *e = getenv("BENCH_ROUNDS");
    int rounds = e ? atoi(e) : 41;
    if (rounds < 3 || rounds > MAXR)
        rounds = 41;
    static prog P[MAXP];
    int np = 0;
    P[np++] = (prog){"/bin/true", {s_true, NULL}, {0}};
    P[np++] = (prog){"trajlab --version", {tl, s_ver, NULL}, {0}};
    P[np++] = (prog){"trajlab run entry (no figures)", {tl, s_run, s_entry, NULL}, {0}};
    if (base) {
        P[np++] = (prog){"baseline --version", {base, s_ver, NULL}, {0}};
        P[np++] = (prog){"baseline run entry (no figures)", {base, s_run, s_entry, NULL}, {0}};
    }
    static char s_out[] = "--out", dir[] = "/tmp/bench_startup.XXXXXX";
    if (!mkdtemp(dir)) {
        perror("bench_startup: mkdtemp");
        return 1;
    }
    int nfig = np;
    P[np++] = (prog){"trajlab run entry --out (5 PNG)", {tl, s_run, s_entry, s_out, dir, NULL}, {0}};
    if (base)
        P[np++] = (prog){"baseline run entry --out (5 PNG)", {base, s_run, s_entry, s_out, dir, NULL},
                         {0}};
    for (int i = 0; i < np; i++) /* warm the page cache */
        if (run_once(&P[i]) < 0) {
            fprintf(stderr, "bench_startup: %s did not run or failed\n", P[i].name);
            return 1;
        }
    for (int r = 0; r < rounds; r++)
        for (int k = 0; k < np; k++) {
            prog *p = &P[(r + k) % np];
            p->cpu[r] = run_once(p);
        }
    double med[MAXP];
    printf("bench_startup: CPU time (user + system) of each process, median of %d rounds\n",
           rounds);
    for (int i = 0; i < np; i++) {
        med[i] = median(P[i].cpu, rounds);
        printf("  %-34s %7.3f ms  (%5.2f x /bin/true)\n", P[i].name, med[i],
               med[i] / med[0]);
    }
    printf("  per figure, in a process of its own: %.3f ms%s", (med[nfig] - med[2]) / 5,
           base ? "" : "\n");
    if (base)
        printf(", baseline %.3f ms\n", (med[nfig + 1] - med[4]) / 5);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "bench_startup: cannot remove %s\n", dir);
    int bad = 0;
    for (int i = 1; i <= 2; i++) {
        double cost = med[i] - med[0];
        static const double main_cost[3] = {0, 4.9, 5.8}; /* x /bin/true */
        double was = base ? med[i + 2] - med[0] : main_cost[i] * med[0];
        double ratio = cost / was;
        printf("note: start-up cost of %-26s %6.3f ms, %s %6.3f ms\n", P[i].name + 8, cost,
               base ? "baseline" : "main before", was);
        /* "no more than half of today's time": the cost beyond /bin/true */
        bad |= bench_goal(i == 1 ? "startup.version_cost_share" : "startup.run_cost_share",
                          ratio, "x", "<", 0.5 + 1e-9);
    }
    return bad;
}
