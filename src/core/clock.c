/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The library's timers: elapsed time on a monotonic clock (immune to clock changes) and
 * the process's CPU time (the comparable figure on a shared machine). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <time.h>

#include "corosub/core.h"

double csub_wall_seconds(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

double csub_cpu_seconds(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
