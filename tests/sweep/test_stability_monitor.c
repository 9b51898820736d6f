/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The run's stability monitor (src/study/stability.c) fed analytic tangents: λ_1(t) with
 * known zeros sampled at rows, their located zeros, and full models' det signs; the
 * verdict, its time and the dwell rule against the zeros. */
#include <math.h>

#include "study/stability.h"
#include "testlib.h"

typedef double (*lam_fn)(double t);
static double ramp(double t) { return 100 - 200 * t; }             /* zero at 0.5 */
static double dip(double t) { return (t - 1) * (t - 1) - 0.0225; } /* < 0 on (0.85, 1.15) */

/* Rows every dt on [0, t_end] with the located zeros z[] fed before the first row after
 * each; returns the row time at which the verdict became unstable (NaN: never). */
static double feed(csub_stability *m, lam_fn f, double dt, double t_end, const double *z, int nz)
{
  double when = NAN;
  int iz = 0;
  for (int k = 0; k * dt <= t_end + 1e-12; k++) {
    double t = k * dt;
    while (iz < nz && z[iz] <= t) csub_stability_crossing(m, z[iz++]);
    if (csub_stability_row(m, t, f(t), f(t) < 0 ? -1 : 1) && isnan(when)) when = t;
  }
  return when;
}

int main(void)
{
  csub_stability m;
  /* 1. a ramp through zero at 0.5 (located), rows every 0.01, dwell 0.05: the interval
   * starts at the zero, the verdict at the first row 0.05 later */
  const double z1[1] = {0.5};
  csub_stability_init(&m, 1, 0.05);
  double when = feed(&m, ramp, 0.01, 1.0, z1, 1);
  CHECK(csub_stability_lost(&m));
  CHECK_CLOSE(m.t_loss, 0.5, 0, 1e-15);
  CHECK_CLOSE(when, 0.55, 0, 1e-12);
  CHECK_CLOSE(m.longest, 0.5, 0, 1e-12);
  CHECK(csub_stability_indicator(&m, 1.0, 1.0) >= 1);
  /* 2. a dip negative on (0.85, 1.15), zeros located, rows every 0.1 (negative at 0.9,
   * 1.0, 1.1): an interval opens at the zero 0.85 and closes at the first stable row 1.2 */
  const double z2[2] = {0.85, 1.15};
  csub_stability_init(&m, 1, 0.3); /* longer than the open interval at row 1.1 (0.25) */
  feed(&m, dip, 0.1, 2.0, z2, 2);
  CHECK(!csub_stability_lost(&m));
  CHECK(isnan(m.t_loss));
  CHECK_CLOSE(m.longest, 1.2 - 0.85, 0, 1e-12);
  CHECK(csub_stability_indicator(&m, 2.0, 2.0) < 1);
  csub_stability_init(&m, 1, 0.2); /* reached at row 1.1: unstable from 0.85 */
  double when2 = feed(&m, dip, 0.1, 2.0, z2, 2);
  CHECK(csub_stability_lost(&m));
  CHECK_CLOSE(m.t_loss, 0.85, 0, 1e-15);
  CHECK_CLOSE(when2, 1.1, 0, 1e-12);
  /* indicator from λ_1: 1 − min λ_1 / |λ_1(0)|, the lowest row λ_1(1) = −0.0225 */
  CHECK_CLOSE(csub_stability_indicator(&m, 2.0, 2.0), 1 + 0.0225 / 0.9775, 1e-12, 0);
  /* 3. dwell 0: the first unstable row decides, from the located zero */
  csub_stability_init(&m, 1, 0);
  when = feed(&m, dip, 0.1, 2.0, z2, 2);
  CHECK_CLOSE(m.t_loss, 0.85, 0, 1e-15);
  CHECK_CLOSE(when, 0.9, 0, 1e-12);
  /* 4. full model (det sign only): the interval starts at the last time the sign was +1
   * (a check between rows at 0.97), after the previous row 0.95 */
  csub_stability_init(&m, 0, 0.1);
  csub_stability_row(&m, 0.95, NAN, 1);
  csub_stability_stable_seen(&m, 0.97);
  CHECK(!csub_stability_row(&m, 1.0, NAN, -1));
  CHECK_CLOSE(m.t_since, 0.97, 0, 1e-15);
  CHECK(!csub_stability_row(&m, 1.05, NAN, -1));
  CHECK(csub_stability_row(&m, 1.1, NAN, -1));   /* 0.13 s ≥ 0.1 */
  CHECK(!csub_stability_row(&m, 1.15, NAN, -1)); /* decided once */
  CHECK_CLOSE(m.t_loss, 0.97, 0, 1e-15);
  /* full indicator: 1 + (t_stop − t_loss − dwell) / t_end */
  CHECK_CLOSE(csub_stability_indicator(&m, 2.0, 2.0), 1 + (2.0 - 0.97 - 0.1) / 2.0, 1e-12, 0);
  /* 5. the list of zeros keeps the first MAXCROSS, the count all */
  csub_stability_init(&m, 1, 0);
  for (int i = 0; i < CSUB_STABILITY_MAXCROSS + 10; i++) csub_stability_crossing(&m, i);
  CHECK(m.n_cross == CSUB_STABILITY_MAXCROSS);
  CHECK(m.n_cross_total == CSUB_STABILITY_MAXCROSS + 10);
  return csub_test_summary("test_stability_monitor");
}
