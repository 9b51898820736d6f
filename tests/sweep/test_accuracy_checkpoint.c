/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The work-precision study started from a checkpoint of `run`: reference and runs start at
 * its time, errors fall with the tolerance, the reference agrees with the uninterrupted one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "testlib.h"

/*
 * Spin-up beam (models/spinup-beam.yaml, ω_s = 6 rad/s, 0–4 s). `run` at rtol 1e-9 is
 * stopped at t0 = 2 s (checkpoint.bin); csub_study_accuracy with start_checkpoint then
 * integrates [t0, 4 s] only. Checks against things the checkpointed study did not compute:
 *  - every run starts at t0 (result t_start_s, the first row of reference.csv);
 *  - its reference (IDA 1e-10) agrees on [t0, 4] with the reference of an uninterrupted
 *    study over [0, 4] to 1e-6 of the peak (the checkpoint's own run tolerance is 1e-9);
 *  - the IDA error vs that reference falls with the tolerance (1e-3 > 1e-5 > 1e-7 runs,
 *    the last below 1e-4), and generalized-α from t0 is second order (error ratio 2.8–5.6
 *    when the step is halved; first order would give 2).
 */
enum { NS_FULL = 80, NS = 40, MAXS = 128 };

static int read_ref(const char *path, double *t, double *u)
{
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[512];
  int n = 0;
  if (!fgets(line, sizeof line, f)) n = -1;
  while (n >= 0 && n < MAXS && fgets(line, sizeof line, f))
    if (sscanf(line, "%lf,%lf", &t[n], &u[n]) == 2) n++;
  fclose(f);
  return n;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const char *sets[1] = {"omega_s=6"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/spinup-beam.yaml", 1, sets, &model));
  if (!model) return csub_test_summary("test_accuracy_checkpoint");
  model->solver.t_end = 4.0;
  model->solver.rtol = 1e-9; /* the checkpoint's state: accurate far below the checks */
  model->solver.atol = 1e-11;
  model->outputs.history_interval = 0.05;
  model->outputs.vtu_interval = 0;
  char base[128], dr[160], dc[160], du[160], ck[200], path[200];
  snprintf(base, sizeof base, "results/test-accuracy-checkpoint/%ld", (long)getpid());
  snprintf(dr, sizeof dr, "%s/run", base);
  snprintf(dc, sizeof dc, "%s/from-checkpoint", base);
  snprintf(du, sizeof du, "%s/uninterrupted", base);
  CHECK_OK(csub_mkdir_p(ctx, dr));
  CHECK_OK(csub_mkdir_p(ctx, dc));
  CHECK_OK(csub_mkdir_p(ctx, du));
  snprintf(ck, sizeof ck, "%s/checkpoint.bin", dr);
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.checkpoint_wall = -1;
  ro.stop_time = 2.0;
  CHECK_OK(csub_study_run_ex(ctx, model, dr, &ro));

  static const csub_real rtol[3] = {1e-3, 1e-5, 1e-7};
  static const long ga[2] = {NS, 2 * NS}; /* h = 50 ms, 25 ms over [2, 4] s */
  csub_accuracy_options o = {.n_rtol = 3,
                             .rtol = rtol,
                             .n_ga = 2,
                             .ga_steps = ga,
                             .ref_rtol = 1e-10,
                             .t_end = 4.0,
                             .n_samples = NS,
                             .start_checkpoint = ck};
  csub_accuracy_result r;
  CHECK_OK(csub_study_accuracy(ctx, model, &o, dc, &r));
  static const long none[1] = {0};
  csub_accuracy_options ou = {.n_rtol = 0,
                              .rtol = rtol,
                              .n_ga = 0,
                              .ga_steps = none,
                              .ref_rtol = 1e-10,
                              .t_end = 4.0,
                              .n_samples = NS_FULL};
  csub_accuracy_result ru;
  CHECK_OK(csub_study_accuracy(ctx, model, &ou, du, &ru));

  CHECK_CLOSE(r.t_start_s, 2.0, 0, 1e-9);
  CHECK(ru.t_start_s == 0);
  static double tc[MAXS], uc[MAXS], tu[MAXS], uu[MAXS];
  snprintf(path, sizeof path, "%s/reference.csv", dc);
  int nc = read_ref(path, tc, uc);
  snprintf(path, sizeof path, "%s/reference.csv", du);
  int nu = read_ref(path, tu, uu);
  CHECK(nc == NS + 1 && nu == NS_FULL + 1);
  double peak = 0, diff = 0;
  int matched = 0;
  if (nc == NS + 1 && nu == NS_FULL + 1) {
    CHECK_CLOSE(tc[0], 2.0, 0, 1e-9);
    for (int k = 0; k < nc; k++) { /* sample k of [2, 4] is sample 40 + k of [0, 4] */
      CHECK_CLOSE(tc[k], tu[NS_FULL / 2 + k], 0, 1e-12);
      peak = fmax(peak, fabs(uu[NS_FULL / 2 + k]));
      diff = fmax(diff, fabs(uc[k] - uu[NS_FULL / 2 + k]));
      matched++;
    }
  }
  printf("test_accuracy_checkpoint: t_start %.6f s; reference from the checkpoint vs "
         "uninterrupted: %d samples, max diff %.3e m (%.2e of the peak %.4f m)\n",
         r.t_start_s, matched, diff, peak > 0 ? diff / peak : NAN, peak);
  CHECK(matched == NS + 1 && peak > 0.05);
  CHECK(diff <= 1e-6 * peak);
  CHECK(r.n_rows == 5);
  for (int i = 0; i < r.n_rows; i++)
    printf("test_accuracy_checkpoint: %s rtol %g step %.4g s: err_tip %.3e, err_final %.3e, "
           "steps %ld%s\n",
           r.rows[i].method, r.rows[i].rtol, r.rows[i].step, r.rows[i].err_tip, r.rows[i].err_final,
           r.rows[i].steps, r.rows[i].failed ? " (failed)" : "");
  if (r.n_rows == 5) {
    for (int i = 0; i < 5; i++) CHECK(!r.rows[i].failed);
    CHECK(r.rows[0].err_tip > r.rows[1].err_tip && r.rows[1].err_tip > r.rows[2].err_tip);
    CHECK(r.rows[2].err_tip < 1e-4);
    CHECK(r.rows[0].steps > 0 && r.rows[0].steps < r.rows[2].steps); /* from t0, not 0 */
    double ratio = r.rows[3].err_tip / r.rows[4].err_tip;
    printf("test_accuracy_checkpoint: generalized-alpha error ratio per halving %.3f\n", ratio);
    CHECK(ratio > 2.8 && ratio < 5.6);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_accuracy_checkpoint");
}
