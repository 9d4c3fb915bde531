/* Clocks shared by the benchmarks. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_BENCH_CLOCK_H
#define FFACE_BENCH_CLOCK_H

#include <time.h>

/* Seconds on the monotonic wall clock. */
static inline double bench_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU seconds of the whole process (all threads): on a shared machine the wall-clock rate of a
 * parallel run depends on the other load, the rate per CPU-second says what the code costs. */
static inline double bench_cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
