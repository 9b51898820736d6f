/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_dyn: the tube maneuver (seed Eq. 25) with the full paper-like model on IDA/KLU. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/study.h"

static double now(void)
{
  struct timespec ts;
  timespec_get(&ts, TIME_UTC);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int law(void *user, double t, double out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

/* usage: bench_dyn [t_end_s (3)] [--set name=value ...] (run from the repository root) */
int main(int argc, char **argv)
{
  double t_end = argc > 1 ? atof(argv[1]) : 3.0;
  const char *sets[16];
  int n_sets = 0;
  for (int i = 2; i + 1 < argc && n_sets < 16; i += 2)
    if (strcmp(argv[i], "--set") == 0) sets[n_sets++] = argv[i + 1];
  csub_context *ctx = NULL;
  csub_model *model = NULL;
  csub_study_fe *s = NULL;
  csub_dyn *d = NULL;
  if (csub_context_create(&ctx)) return 1;
  double w0 = now();
  int rc = csub_model_load(ctx, "models/tube.yaml", n_sets, sets, &model);
  if (rc == CSUB_OK) rc = csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
  if (rc) {
    fprintf(stderr, "bench_dyn: error = %s\n", csub_context_last_error(ctx));
    return 1;
  }
  const csub_model_joint *j = &model->joints[0];
  const csub_model_motion *mo = &model->motions[j->motion_index];
  csub_dyn_frame_motion fm = {{0}, {0}, law, (void *)mo};
  memcpy(fm.axis, mo->axis, sizeof fm.axis);
  memcpy(fm.origin, model->nodes[j->node_index].position, sizeof fm.origin);
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = model->solver.rtol;
  o.atol = model->solver.atol;
  o.share = 0.5;
  for (int i = 0; i < model->n_nodes; i++)
    if (strcmp(model->nodes[i].name, "tip") == 0) o.tip_point = s->node_point[i];
  rc = csub_dyn_create(ctx, s->fe, &fm, &o, &d);
  double w1 = now();
  if (rc == CSUB_OK) rc = csub_dyn_init(d, 0, NULL, NULL);
  double tmax = 0, tr = 0;
  for (int k = 1; rc == CSUB_OK && k <= 30; k++) {
    rc = csub_dyn_advance(d, t_end * k / 30, &tr, NULL);
    csub_dyn_quantities q;
    if (rc == CSUB_OK && csub_dyn_get_quantities(d, &q) == CSUB_OK && fabs(q.tip[1]) > tmax)
      tmax = fabs(q.tip[1]);
  }
  double w2 = now();
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  printf("bench_dyn: model = tube.yaml (half, n_circ x n_axial as in the file)\n");
  printf("bench_dyn: unknowns = %lld\n", (long long)csub_dyn_n_coords(d));
  printf("bench_dyn: t_end_s = %g\n", t_end);
  printf("bench_dyn: status = %s\n", rc ? csub_context_last_error(ctx) : "ok");
  printf("bench_dyn: setup_s = %.3f\n", w1 - w0);
  printf("bench_dyn: wall_s = %.3f\n", w2 - w1);
  printf("bench_dyn: steps = %ld\n", st.steps);
  printf("bench_dyn: residual_evals = %ld\n", st.residual_evals);
  printf("bench_dyn: jacobian_evals = %ld\n", st.jacobian_evals);
  printf("bench_dyn: klu_factor = %ld\n", st.klu_factor);
  printf("bench_dyn: klu_refactor = %ld\n", st.klu_refactor);
  printf("bench_dyn: newton_iters = %ld\n", st.newton_iters);
  printf("bench_dyn: tip_uy_abs_max_m = %.6g\n", tmax);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return rc ? 1 : 0;
}
