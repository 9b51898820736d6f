/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep's verdict rule under the tangent criterion (docs/sweep.md "Verdict rule with
 * failures"), from what a run returns: the run's stability monitor for λ_1 = 100 − 200 t
 * (zero at 0.5 s) reports the unstable interval's start, the sweep adds the dwell, an
 * unstable point whose run failed later keeps its verdict with the seconds to the
 * failure in its own field, a run that failed before the dwell is failed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/study.h"
#include "corosub/study_run.h"
#include "study/sweep_tangent.h"
#include "testlib.h"

/* What the run study returns for λ_1 = 100 − 200 t, rows to t_stop, with the dwell: the
 * monitor's interval starts at the zero 0.5 s and has lasted t_stop − 0.5 s. */
static csub_run_result ramp_run(double dwell, double t_stop, int failed)
{
  csub_run_result r;
  memset(&r, 0, sizeof r);
  r.stability = CSUB_RUN_STABILITY_TANGENT;
  r.failed = failed;
  r.t_integrator_s = t_stop;
  r.t_reached_s = failed ? 0.6 : t_stop;
  r.t_first_crossing_s = 0.5;
  r.unstable_longest_s = t_stop - 0.5;
  r.t_instability_s = t_stop - 0.5 >= dwell ? 0.5 : NAN;
  r.stable = !isfinite(r.t_instability_s);
  r.indicator = 1 - (100 - 200 * t_stop) / 100;
  r.tip_max_m = 0.01 * t_stop;
  return r;
}

static csub_sweep_point judge(const csub_run_result *r, double dwell, const char *msg)
{
  csub_sweep_point p;
  memset(&p, 0, sizeof p);
  p.failure_after_s = NAN;
  csub_sweep_point_from_run(r, dwell, r->failed, msg, &p);
  return p;
}

int main(void)
{
  const char *ida = "dyn: IDASolve failed at t = 0.63 s (step size 1e-12 s): IDA_CONV_FAIL";

  /* failure at 0.63 s after the zero at 0.5 s: dwell 0 → unstable at 0.5 s, 0.13 s later */
  csub_run_result r = ramp_run(0, 0.63, 1);
  csub_sweep_point p = judge(&r, 0, ida);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.5, 0, 1e-12);
  CHECK_CLOSE(p.failure_after_s, 0.13, 0, 1e-12);
  CHECK(p.indicator >= 1);
  CHECK(strstr(p.message, "IDA_CONV_FAIL") != NULL);
  CHECK(strstr(p.message, "after the instability") != NULL);
  /* dwell 0.1: met at 0.6 s, the failure 0.03 s later */
  r = ramp_run(0.1, 0.63, 1);
  p = judge(&r, 0.1, ida);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.6, 0, 1e-12);
  CHECK_CLOSE(p.failure_after_s, 0.03, 0, 1e-12);
  /* dwell 0.2 > the 0.13 s before the failure: failed, with how long it was negative */
  r = ramp_run(0.2, 0.63, 1);
  p = judge(&r, 0.2, ida);
  CHECK(p.verdict == CSUB_SWEEP_FAILED);
  CHECK(isnan(p.t_instability_s) && isnan(p.indicator) && isnan(p.failure_after_s));
  CHECK(strstr(p.message, "IDA_CONV_FAIL") != NULL);
  CHECK(strstr(p.message, "negative for 0.13 s only") != NULL);
  /* a failure with the tangent never negative: failed, the message as it came */
  r = ramp_run(0, 0.63, 1);
  r.t_instability_s = NAN;
  r.unstable_longest_s = 0;
  p = judge(&r, 0, NULL);
  CHECK(p.verdict == CSUB_SWEEP_FAILED);
  CHECK(strcmp(p.message, "integration failure") == 0);
  /* to t_end (3 s) unstable from 0.5 s, dwell 0.3: unstable at 0.8 s, no failure */
  r = ramp_run(0.3, 3.0, 0);
  p = judge(&r, 0.3, NULL);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.8, 0, 1e-12);
  CHECK(isnan(p.failure_after_s) && p.message[0] == '\0');
  CHECK_CLOSE(p.tip_max_m, 0.03, 0, 1e-15);
  /* the monitor found no interval as long as the dwell: stable, the run's indicator */
  r = ramp_run(0, 0.55, 0);
  r.t_instability_s = NAN;
  r.indicator = 0.4;
  p = judge(&r, 0.1, NULL);
  CHECK(p.verdict == CSUB_SWEEP_STABLE);
  CHECK(isnan(p.t_instability_s));
  CHECK_CLOSE(p.indicator, 0.4, 0, 0);
  return csub_test_summary("test_sweep_tangent_run");
}
