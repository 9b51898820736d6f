/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint/restart of `run`: a run stopped at t1 and resumed against an
 * uninterrupted run of the spin-up beam (models/spinup-beam.yaml). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "testlib.h"

enum { MAXROWS = 1000 };

/* time and tip_uy columns of a history.csv; returns the number of rows. */
static int read_history(const char *path, double *t, double *uy)
{
  FILE *f = fopen(path, "r");
  if (f == NULL) return -1;
  char line[8192];
  int n = 0;
  if (fgets(line, sizeof line, f) == NULL) n = -1;
  while (n >= 0 && n < MAXROWS && fgets(line, sizeof line, f)) {
    double a, b, c;
    if (sscanf(line, "%lf,%lf,%lf", &a, &b, &c) != 3) break;
    t[n] = a;
    uy[n] = c;
    n++;
  }
  fclose(f);
  return n;
}

static int exists(const char *path)
{
  FILE *f = fopen(path, "r");
  if (f) fclose(f);
  return f != NULL;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const char *sets[1] = {"omega_s=6"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/spinup-beam.yaml", 1, sets, &model));
  if (model == NULL) return csub_test_summary("test_dyn_checkpoint");
  model->solver.t_end = 6.0; /* ψ'' ≠ 0 across the interruption */
  model->outputs.history_interval = 0.05;
  model->outputs.vtu_interval = 0;
  const char *da = "results/test-dyn-checkpoint/a", *db = "results/test-dyn-checkpoint/b";
  CHECK_OK(csub_mkdir_p(ctx, da));
  CHECK_OK(csub_mkdir_p(ctx, db));
  char pa[256], pb[256], pp[256], pc[256];
  snprintf(pa, sizeof pa, "%s/history.csv", da);
  snprintf(pb, sizeof pb, "%s/history.csv", db);
  snprintf(pp, sizeof pp, "%s/history.csv.partial", db);
  snprintf(pc, sizeof pc, "%s/checkpoint.bin", db);
  remove(pb);
  remove(pp);
  remove(pc);
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.checkpoint_wall = -1;
  CHECK_OK(csub_study_run_ex(ctx, model, da, &ro)); /* uninterrupted */
  ro.stop_time = 2.5;                               /* "interrupted" at t1 = 2.5 s */
  CHECK_OK(csub_study_run_ex(ctx, model, db, &ro));
  CHECK(exists(pc) && exists(pp) && !exists(pb)); /* only a partial history so far */
  /* resuming a missing checkpoint is refused with a message */
  csub_run_options bad = ro;
  bad.stop_time = 0;
  bad.resume = 1;
  CHECK(csub_study_run_ex(ctx, model, "results/test-dyn-checkpoint/none", &bad) != CSUB_OK);
  ro.stop_time = 0;
  ro.resume = 1;
  CHECK_OK(csub_study_run_ex(ctx, model, db, &ro));
  static double ta[MAXROWS], ua[MAXROWS], tb[MAXROWS], ub[MAXROWS];
  int na = read_history(pa, ta, ua), nb = read_history(pb, tb, ub);
  CHECK(na == 121);
  CHECK(nb == na);
  double peak = 0, diff = 0, tdiff = 0;
  for (int k = 0; k < na && k < nb; k++) {
    peak = fmax(peak, fabs(ua[k]));
    diff = fmax(diff, fabs(ua[k] - ub[k]));
    tdiff = fmax(tdiff, fabs(ta[k] - tb[k]));
  }
  printf("test_dyn_checkpoint: rows %d / %d, peak |u_y| = %.6f m, max |uninterrupted − "
         "resumed| = %.3e m (%.2e of the peak)\n",
         na, nb, peak, diff, diff / peak);
  CHECK(tdiff < 1e-12);
  CHECK(peak > 0.1);
  /* before t1 the rows are copied; after it IDA restarts at order 1: tolerance-level */
  CHECK(diff <= 2e-4 * peak);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_checkpoint");
}
