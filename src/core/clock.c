/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The library's timer for elapsed times: a monotonic clock, immune to clock changes. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <time.h>

#include "corosub/core.h"

double csub_wall_seconds(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
