/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_reduce: time to build model 1 and model 2 of the paper-like half tube (20 x 40,
 * models/tube.yaml) and the reduced force + tangent evaluation for n = 20 and 26
 * (condensed, quartic, and tied, cubic), and of model 2 with the critical modes of C±.
 * Run from the repository root: bench_reduce [MODEL] [--n26]; --n26 only builds the n = 26
 * basis (tied) and times force + tangent for tied and condensed side by side (the
 * condensed object made from the same columns). Prints `bench_reduce: key = value` lines. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/reduce.h"
#include "corosub/study.h"

static double eval_timing(const csub_reduced *red)
{
  const int n = csub_reduced_size(red);
  csub_real *q = calloc((size_t)n, sizeof *q), *f = malloc((size_t)n * sizeof *f);
  csub_real *K = malloc((size_t)n * n * sizeof *K);
  csub_real *w = malloc((size_t)csub_reduced_work_size(red) * sizeof *w);
  for (int i = csub_reduced_n_frame(red); i < n; i++) q[i] = 1e-3 * (i % 5 - 2);
  const int reps = 20000;
  double t0 = csub_wall_seconds();
  for (int r = 0; r < reps; r++) csub_reduced_force_tangent(red, q, f, K, w);
  double t = (csub_wall_seconds() - t0) / reps;
  const char *kind = csub_reduced_stress_kind(red) == CSUB_STRESS_CONDENSED ? "condensed" : "tied";
  printf("bench_reduce: n = %d\nbench_reduce: force_tangent_us_n%d_%s = %.3f\n", n, n, kind,
         1e6 * t);
  free(q), free(f), free(K), free(w);
  return t;
}

int main(int argc, char **argv)
{
  const char *model_file = "models/tube.yaml";
  int n26_only = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--n26") == 0)
      n26_only = 1;
    else
      model_file = argv[i];
  }
  csub_context *ctx = NULL;
  csub_context_create(&ctx);
  csub_context_set_verbosity(ctx, 0);
  setvbuf(stdout, NULL, _IOLBF, 0); /* lines appear as measured (long model 2 builds) */
  csub_model *model = NULL;
  csub_study_fe *s = NULL;
  if (csub_model_load(ctx, model_file, 0, NULL, &model) ||
      csub_study_fe_build(ctx, model, 0, "path", CSUB_SUPPORT_FREE, &s)) {
    fprintf(stderr, "bench_reduce: %s\n", csub_context_last_error(ctx));
    return 1;
  }
  const csub_model_substructure *sub = &model->substructures[0];
  csub_index pts[8];
  for (int i = 0; i < sub->n_interfaces && i < 8; i++)
    pts[i] = s->node_point[sub->interfaces[i].node_index];
  printf("bench_reduce: unknowns = %lld\nbench_reduce: elements = %lld\n",
         (long long)csub_fe_n_unknowns(s->fe), (long long)csub_fe_n_elements(s->fe));
  struct {
    const char *name;
    csub_reduce_options o;
  } cases[5] = {{"model1", {.natural_modes = 14}},
                {"n26", {.natural_modes = 20}},
                {"n26_tied", {.natural_modes = 20, .stress = CSUB_STRESS_TIED}},
                {"model2", {.natural_modes = 10, .static_modes = 4}},
                {"model2_critical", {.natural_modes = 10, .static_modes = 4, .critical_modes = 1}}};
  int rc = 0;
  if (n26_only) { /* tied and condensed force + tangent for n = 26, side by side */
    csub_reduced *tied = NULL, *cond = NULL;
    double t0 = csub_wall_seconds();
    rc = csub_reduce_build(ctx, s->fe, sub->n_interfaces, pts, &cases[2].o, &tied, NULL);
    printf("bench_reduce: n26_tied_build_s = %.3f\n", csub_wall_seconds() - t0);
    const int n = rc ? 0 : csub_reduced_size(tied);
    csub_mode_info *info = malloc((size_t)(n > 0 ? n : 1) * sizeof *info);
    for (int i = 0; i < n; i++) info[i] = *csub_reduced_mode(tied, i);
    t0 = csub_wall_seconds();
    if (rc == CSUB_OK)
      rc = csub_reduced_create(ctx, s->fe, n, csub_reduced_basis(tied), info,
                               csub_reduced_n_frame(tied), CSUB_STRESS_CONDENSED, &cond);
    printf("bench_reduce: n26_condensed_operators_s = %.3f\n", csub_wall_seconds() - t0);
    if (rc == CSUB_OK) {
      double tt = eval_timing(tied), tc = eval_timing(cond);
      printf("bench_reduce: force_tangent_us_n%d: tied = %.3f, condensed = %.3f (target tied "
             "< 20: %s)\n",
             n, 1e6 * tt, 1e6 * tc, 1e6 * tt < 20 ? "met" : "MISSED");
    } else {
      fprintf(stderr, "bench_reduce: n26: %s\n", csub_context_last_error(ctx));
    }
    free(info);
    csub_reduced_free(&tied), csub_reduced_free(&cond);
    csub_study_fe_free(&s);
    csub_model_free(&model);
    csub_context_free(&ctx);
    return rc ? 1 : 0;
  }
  for (int c = 0; c < 5; c++) {
    csub_reduced *red = NULL;
    csub_reduce_stats st;
    double t0 = csub_wall_seconds();
    rc = csub_reduce_build(ctx, s->fe, sub->n_interfaces, pts, &cases[c].o, &red, &st);
    double t = csub_wall_seconds() - t0;
    if (rc) {
      fprintf(stderr, "bench_reduce: %s: %s\n", cases[c].name, csub_context_last_error(ctx));
      break;
    }
    printf("bench_reduce: %s_build_s = %.3f\nbench_reduce: %s_modes = %d\n"
           "bench_reduce: %s_time_constraint_s = %.3f\nbench_reduce: %s_time_natural_s = %.3f\n"
           "bench_reduce: %s_time_static_s = %.3f\nbench_reduce: %s_time_operators_s = %.3f\n",
           cases[c].name, t, cases[c].name, csub_reduced_size(red), cases[c].name,
           st.time_constraint, cases[c].name, st.time_natural, cases[c].name, st.time_static,
           cases[c].name, st.time_operators);
    if (c >= 3)
      printf("bench_reduce: %s_lambda_c = %.6g\nbench_reduce: %s_deflection_c_m = %.6g\n",
             cases[c].name, st.lambda_c[0], cases[c].name, st.deflection_c[0]);
    if (c == 4) printf("bench_reduce: model2_critical_mu1 = %.4g\n", st.critical_mu[0]);
    eval_timing(red);
    csub_reduced_free(&red);
  }
  csub_study_fe_free(&s);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return rc ? 1 : 0;
}
