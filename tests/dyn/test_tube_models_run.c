/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The seed's maneuver (Eq. 25, accel_scale 1, 0-3 s) on the tube of models/tube.yaml on a
 * coarse mesh (half 8 x 16, L = 2 m) with the full model (the reference), model 1 and
 * model 2 (their defaults: the mixed model with the pair stresses, docs/reduction.md "Never
 * softer than the full model"): model 1 has no ovalization, so it must not deflect more
 * than the full model (seed Fig. 8: the softening of model 2 / the full model gives the
 * larger tip displacement), and model 2 follows the full model's peak. Label slow. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "testlib.h"

/* tip_displacement_max_m of a run's summary.json (NAN if absent). */
static double peak(const char *dir)
{
  char path[512], buf[16384];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  FILE *f = fopen(path, "r");
  if (!f) return NAN;
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  const char *k = strstr(buf, "\"tip_displacement_max_m\":");
  return k ? strtod(k + strlen("\"tip_displacement_max_m\":"), NULL) : NAN;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  static const char *const red[3] = {"full", "model1", "model2"};
  double tip[3] = {NAN, NAN, NAN};
  for (int k = 0; k < 3; k++) {
    char rs[64], dir[256];
    snprintf(rs, sizeof rs, "reduction=%s", red[k]);
    const char *sets[] = {"n_circ=8", "n_axial=16", "accel_scale=1", rs};
    csub_model *m = NULL;
    CHECK_OK(csub_model_load(ctx, "models/tube.yaml", 4, sets, &m));
    if (!m) continue;
    m->outputs.vtu_interval = 10; /* no shapes needed */
    snprintf(dir, sizeof dir, "results/test-tube-models-run-%s", red[k]);
    CHECK_OK(csub_mkdir_p(ctx, dir));
    CHECK_OK(csub_study_run(ctx, m, dir));
    tip[k] = peak(dir);
    csub_model_free(&m);
  }
  printf("test_tube_models_run: peak tip displacement full %.6g m, model 1 %.6g m (%+.2f %%), "
         "model 2 %.6g m (%+.2f %%)\n",
         tip[0], tip[1], 100 * (tip[1] / tip[0] - 1), tip[2], 100 * (tip[2] / tip[0] - 1));
  CHECK(tip[0] > 0 && tip[1] > 0 && tip[2] > 0);
  CHECK(tip[1] <= tip[0] * 1.002); /* model 1: never softer than the full model */
  CHECK_CLOSE(tip[2], tip[0], 0.02, 0);
  csub_context_free(&ctx);
  return csub_test_summary("test_tube_models_run");
}
