/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep's tangent verdict from a run's files: synthetic histories of analytic λ_1(t)
 * with known zeros (crossing then failure, failure alone, dwell vs negative interval,
 * crossings between rows, full det sign). */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/study.h"
#include "study/sweep_tangent.h"
#include "sweep_tmp.h"
#include "testlib.h"

typedef double (*lam_fn)(double t);

/* λ_1 = 100 − 200 t: zero at t = 0.5 */
static double lam_ramp(double t) { return 100 - 200 * t; }
/* λ_1 = (t − 1)² − 0.04: negative on (0.8, 1.2) */
static double lam_dip(double t) { return (t - 1) * (t - 1) - 0.04; }
/* λ_1 = (t − 1)² − 0.01: negative on (0.9, 1.1) */
static double lam_dip_narrow(double t) { return (t - 1) * (t - 1) - 0.01; }
/* always positive */
static double lam_pos(double t) { return 50 + t; }

/* A point folder: history rows t = 0, dt, ..., ≤ t_last (λ_1 from f, or NaN with the det
 * sign −1 on [det_lo, det_hi] for a full model), summary.json with the crossings and an
 * error message (NULL: none). Returns the folder in dir. */
static void make_point(char *dir, size_t size, lam_fn f, double dt, double t_last, double det_lo,
                       double det_hi, const double *cross, int nc, const char *error, int partial)
{
  CHECK(sweep_tmp_make(dir, size, "tangent_run") == 0);
  char path[700];
  snprintf(path, sizeof path, "%s/history.csv%s", dir, partial ? ".partial" : "");
  FILE *h = fopen(path, "w");
  CHECK(h != NULL);
  if (!h) return;
  fprintf(h, "time_s,tip_ux_m,tip_uy_m,tip_uz_m,tangent_lowest_eig_per_s2,tangent_det_sign,"
             "eta_1\n");
  for (int k = 0; k * dt <= t_last + 1e-12; k++) {
    double t = k * dt, lam = f ? f(t) : NAN;
    int sign = f ? (lam < 0 ? -1 : 1) : (t >= det_lo - 1e-12 && t <= det_hi + 1e-12 ? -1 : 1);
    fprintf(h, "%.10g,0,%.6g,0,%.17g,%d,0\n", t, 0.01 * t, lam, sign);
  }
  fclose(h);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  FILE *s = fopen(path, "w");
  CHECK(s != NULL);
  if (!s) return;
  fprintf(s, "{\n  \"t_reached_s\": %g,\n  \"tangent_crossings\": [", t_last);
  for (int i = 0; i < nc; i++) fprintf(s, "%s%.11g", i ? ", " : "", cross[i]);
  fprintf(s, "],\n  \"wall_time_s\": 1");
  if (error) fprintf(s, ",\n  \"error\": \"%s\"", error);
  fprintf(s, "\n}\n");
  fclose(s);
}

static csub_sweep_point judge(csub_context *ctx, const char *dir, int failed, double dwell)
{
  csub_sweep_point p;
  memset(&p, 0, sizeof p);
  CHECK_OK(csub_sweep_tangent_from_run(ctx, dir, failed, NULL, dwell, 3.0, &p));
  return p;
}

int main(void)
{
  (void)sweep_tmp_read; /* the shared helper header: not needed here */
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  char dir[512];
  const char *ida = "dyn: IDASolve failed at t = 0.63 s (step size 1e-12 s): IDA_CONV_FAIL";

  /* crossing at 0.5 (located root), rows to 0.6, failure at 0.63 */
  double c1[1] = {0.5};
  make_point(dir, sizeof dir, lam_ramp, 0.1, 0.6, 0, 0, c1, 1, ida, 1);
  csub_sweep_point p = judge(ctx, dir, 1, 0); /* dwell 0: the first crossing */
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.5, 0, 1e-10);
  CHECK_CLOSE(csub_sweep_failure_after(&p), 0.13, 1e-5, 0);
  CHECK(p.indicator >= 1);
  CHECK(strstr(p.message, "IDA_CONV_FAIL") != NULL);
  p = judge(ctx, dir, 1, 0.1); /* negative 0.5..0.63 ≥ 0.1: met at 0.6, failed 0.03 later */
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.6, 0, 1e-10);
  CHECK_CLOSE(csub_sweep_failure_after(&p), 0.03, 1e-5, 0);
  p = judge(ctx, dir, 1, 0.2); /* the run failed before the dwell was over: failed */
  CHECK(p.verdict == CSUB_SWEEP_FAILED);
  CHECK(isnan(p.t_instability_s) && isnan(p.indicator));
  CHECK(isnan(csub_sweep_failure_after(&p)));
  CHECK(strstr(p.message, "IDA_CONV_FAIL") != NULL);
  sweep_tmp_remove(dir);

  /* the same without the located root (an older run): the zero of the linear λ_1 from
   * the rows, exactly 0.5 */
  make_point(dir, sizeof dir, lam_ramp, 0.1, 0.6, 0, 0, NULL, 0, ida, 1);
  p = judge(ctx, dir, 1, 0);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 0.5, 0, 1e-10);
  sweep_tmp_remove(dir);

  /* failure without any crossing: failed, never unstable */
  make_point(dir, sizeof dir, lam_pos, 0.1, 0.6, 0, 0, NULL, 0, ida, 1);
  p = judge(ctx, dir, 1, 0);
  CHECK(p.verdict == CSUB_SWEEP_FAILED);
  CHECK(strstr(p.message, "failed at t = 0.63") != NULL);
  sweep_tmp_remove(dir);

  /* a run to t_end with λ_1 < 0 on (0.8, 1.2), crossings located */
  double c2[2] = {0.8, 1.2};
  make_point(dir, sizeof dir, lam_dip, 0.05, 3.0, 0, 0, c2, 2, NULL, 0);
  p = judge(ctx, dir, 0, 0.5); /* dwell longer than the negative interval: stable */
  CHECK(p.verdict == CSUB_SWEEP_STABLE);
  CHECK(p.indicator < 1);
  p = judge(ctx, dir, 0, 0.3);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 1.1, 0, 1e-10);
  CHECK(isnan(csub_sweep_failure_after(&p)) && p.message[0] == '\0');
  p = judge(ctx, dir, 0, 0);
  CHECK_CLOSE(p.t_instability_s, 0.8, 0, 1e-10);
  sweep_tmp_remove(dir);

  /* a dip between two rows (0.75 and 1.5, both positive): only the root function saw it */
  double c3[2] = {0.9, 1.1};
  make_point(dir, sizeof dir, lam_dip_narrow, 0.75, 3.0, 0, 0, c3, 2, NULL, 0);
  p = judge(ctx, dir, 0, 0.15);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 1.05, 0, 1e-10);
  p = judge(ctx, dir, 0, 0.25);
  CHECK(p.verdict == CSUB_SWEEP_STABLE);
  sweep_tmp_remove(dir);

  /* full model: det sign −1 at the rows 1.0 ... 1.3, +1 again from 1.35 */
  make_point(dir, sizeof dir, NULL, 0.05, 3.0, 1.0, 1.3, NULL, 0, NULL, 0);
  p = judge(ctx, dir, 0, 0);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 1.0, 0, 1e-10);
  p = judge(ctx, dir, 0, 0.3);
  CHECK(p.verdict == CSUB_SWEEP_UNSTABLE);
  CHECK_CLOSE(p.t_instability_s, 1.3, 0, 1e-10);
  p = judge(ctx, dir, 0, 0.4);
  CHECK(p.verdict == CSUB_SWEEP_STABLE);
  CHECK(p.indicator < 1);
  sweep_tmp_remove(dir);

  /* no tangent columns: an I/O error, not a verdict */
  CHECK(sweep_tmp_make(dir, sizeof dir, "tangent_run") == 0);
  csub_sweep_point q;
  memset(&q, 0, sizeof q);
  CHECK(csub_sweep_tangent_from_run(ctx, dir, 0, NULL, 0, 3.0, &q) == CSUB_EIO);
  sweep_tmp_remove(dir);

  csub_context_free(&ctx);
  return csub_test_summary("test_sweep_tangent_run");
}
