/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the path study on the tube: Newton iterations and wall time per converged
 * point and the limit load, per mesh, traced to just past the first limit point.
 * Usage: bench_pathstudy [MODEL] [NCIRCxNAXIAL[@GRADING] ...] (default: models/tube.yaml,
 * the paper-like 20x40 half tube and the 4x finer 40x80). Prints `bench_pathstudy: key = value`.
 * Environment: BENCH_PATHSTUDY_SIGN (+1/-1), BENCH_PATHSTUDY_VERBOSE, BENCH_PATHSTUDY_ARC,
 * BENCH_PATHSTUDY_FACTORIZATION (auto | klu | mumps: solver.factorization),
 * BENCH_PATHSTUDY_FULL (1: do not stop past the first limit; the model's own bounds). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"

typedef struct watch {
  int after_limit; /* points after the first limit maximum */
  int full;        /* 1: trace the whole path */
} watch;

static int on_point(void *user, const csub_study_path_sample *s)
{
  watch *w = user;
  if (w->after_limit > 0 || strcmp(s->type, "limit_max") == 0) w->after_limit++;
  if (w->full) return 0;
  return w->after_limit > 2; /* stop two points past the limit */
}

static int run(csub_context *ctx, const char *file, const char *mesh, int sign)
{
  int nc = 20, na = 40;
  double g = 1;
  if (sscanf(mesh, "%dx%d@%lf", &nc, &na, &g) < 2) {
    fprintf(stderr, "bench_pathstudy: bad mesh '%s' (expected NCIRCxNAXIAL[@GRADING])\n", mesh);
    return 1;
  }
  char s1[64], s2[64], s3[64], s4[64];
  snprintf(s1, sizeof s1, "n_circ=%d", nc);
  snprintf(s2, sizeof s2, "n_axial=%d", na);
  snprintf(s3, sizeof s3, "grading=%.17g", g);
  snprintf(s4, sizeof s4, "load_sign=%d", sign);
  const char *sets[] = {s1, s2, s3, s4};
  csub_model *model = NULL;
  int rc = csub_model_load(ctx, file, 4, sets, &model);
  if (rc) {
    fprintf(stderr, "bench_pathstudy: %s\n", csub_context_last_error(ctx));
    return 1;
  }
  /* BENCH_PATHSTUDY_ARC="INITIAL,MAX": larger arc steps (fractions of the lambda scale) take
   * fewer points to the limit; the limit itself is located by bisection, not by the step */
  const char *arc = getenv("BENCH_PATHSTUDY_ARC");
  double a0 = 0, a1 = 0;
  if (arc && sscanf(arc, "%lf,%lf", &a0, &a1) == 2 && a0 > 0 && a1 >= a0) {
    model->solver.path.arc_initial = a0;
    model->solver.path.arc_max = a1;
  }
  const char *fac = getenv("BENCH_PATHSTUDY_FACTORIZATION");
  if (fac) {
    csub_factor_backend b = CSUB_FACTOR_AUTO;
    if (csub_factor_backend_parse(fac, &b)) {
      fprintf(stderr,
              "bench_pathstudy: BENCH_PATHSTUDY_FACTORIZATION '%s' is not auto, klu or "
              "mumps\n",
              fac);
      csub_model_free(&model);
      return 1;
    }
    model->solver.factorization = b;
  }
  watch w = {0};
  w.full = getenv("BENCH_PATHSTUDY_FULL") && atoi(getenv("BENCH_PATHSTUDY_FULL"));
  double c0 = csub_cpu_seconds();
  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = &w};
  csub_study_path_result r;
  rc = csub_study_path(ctx, model, NULL, &o, &r);
  double c1 = csub_cpu_seconds();
  char label[96];
  snprintf(label, sizeof label, "%dx%d_g%g_%s", nc, na, g, sign > 0 ? "plus" : "minus");
  if (rc) fprintf(stderr, "bench_pathstudy: %s failed: %s\n", label, csub_context_last_error(ctx));
  const double pts = r.n_points > 1 ? (double)(r.n_points - 1) : 1;
  printf("bench_pathstudy: %s_unknowns = %lld\n", label, (long long)r.n_unknowns);
  printf("bench_pathstudy: %s_points = %ld\n", label, r.n_points);
  printf("bench_pathstudy: %s_newton_per_point = %.2f\n", label, (double)r.newton_iters / pts);
  printf("bench_pathstudy: %s_s_per_point = %.3f\n", label, r.time_s / pts);
  printf("bench_pathstudy: %s_time_s = %.2f\n", label, r.time_s);
  printf("bench_pathstudy: %s_cpu_s = %.2f\n", label, c1 - c0);
  printf("bench_pathstudy: %s_factorization = %s\n", label, fac ? fac : "auto");
  printf("bench_pathstudy: %s_limit_N = %.6g\n", label, r.n_limit ? r.limit_load[0] : 0.0);
  printf("bench_pathstudy: %s_limit_tip_m = %.6g\n", label,
         r.n_limit ? r.limit_deflection[0] : 0.0);
  printf("bench_pathstudy: %s_ovalization = %.4g\n", label, r.max_ovalization);
  printf("bench_pathstudy: %s_ovalization_x_m = %.4g\n", label, r.max_ovalization_x);
  fflush(stdout);
  csub_model_free(&model);
  return rc ? 1 : 0;
}

int main(int argc, char **argv)
{
  const char *file = argc > 1 ? argv[1] : "models/tube.yaml";
  static const char *const defaults[] = {"20x40", "40x80"};
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  csub_context_set_verbosity(ctx, getenv("BENCH_PATHSTUDY_VERBOSE") ? 1 : 0);
  int sign = getenv("BENCH_PATHSTUDY_SIGN") ? atoi(getenv("BENCH_PATHSTUDY_SIGN")) : -1;
  int fails = 0;
  if (argc > 2)
    for (int i = 2; i < argc; i++) fails += run(ctx, file, argv[i], sign);
  else
    for (int i = 0; i < 2; i++) fails += run(ctx, file, defaults[i], sign);
  csub_context_free(&ctx);
  return fails ? 1 : 0;
}
