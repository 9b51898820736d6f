/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the path study on the tube: Newton iterations and wall time per converged
 * point and the limit load, per mesh, traced to just past the first limit point.
 * Usage: bench_pathstudy [MODEL] [NCIRCxNAXIAL[@GRADING] ...] (default: models/tube.yaml,
 * the paper-like 20x40 half tube and the 4x finer 40x80). Prints `bench_pathstudy: key = value`.
 * Environment: BENCH_PATHSTUDY_SIGN (+1/-1), BENCH_PATHSTUDY_VERBOSE (1, or the log level),
 * BENCH_PATHSTUDY_ARC,
 * BENCH_PATHSTUDY_FACTORIZATION (auto | klu | mumps: solver.factorization),
 * BENCH_PATHSTUDY_FULL (1: do not stop past the first limit; the model's own bounds),
 * BENCH_PATHSTUDY_CORRECTOR (auto | full | modified: solver.path.corrector),
 * BENCH_PATHSTUDY_TRACE (1: one line per point with its load, tip, count and the CPU so
 * far, so that a run stopped early still says how far it got and what a point cost),
 * BENCH_PATHSTUDY_MODES=k: at every critical point and wherever n_unstable changes, the k
 * eigenpairs of K(z) x = ω² M x nearest ω² = −1 (consistent mass, ARPACK shift-invert),
 * each described: signed ω², tube class and wave number, where its largest radial
 * displacement is (x, angle from +y, and whether that is the compressed side −y of the
 * −P path), its axial half-wave length there and its share on the compressed half. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/eigen.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/model.h"
#include "corosub/study.h"

typedef struct watch {
  int after_limit;     /* points after the first limit maximum */
  int full;            /* 1: trace the whole path */
  int modes;           /* eigenpairs per described point (0: none) */
  int trace;           /* 1: a line per point */
  long n_unstable;     /* count of the last point */
  long limit_unstable; /* count at the first limit maximum (-2: none reached) */
  double cpu0;         /* CPU seconds at the start of the path */
  csub_context *ctx;
  csub_study_fe *s; /* the path's fe model (joints fixed) */
  csub_sparse *K, *M;
  double *val, *vec;
} watch;

/* Radial displacement of node i in mode v (0 where the dof is not an unknown). */
static double radial(const watch *w, const double *v, csub_index i, const double *X)
{
  double u[3] = {0, 0, 0};
  for (int d = 0; d < 3; d++) {
    csub_index k = csub_fe_dof_index(w->s->fe, i, d);
    if (k >= 0) u[d] = v[k];
  }
  const double r = hypot(X[1], X[2]);
  return r > 0 ? (u[1] * X[1] + u[2] * X[2]) / r : 0;
}

static void describe(watch *w, const csub_study_path_sample *s)
{
  csub_fe_model *fe = w->s->fe;
  const csub_index n = csub_fe_n_unknowns(fe);
  if (csub_fe_tangent(fe, s->z, w->K)) return;
  if (csub_eigen_shift_invert(w->ctx, w->K, w->M, -1.0, w->modes, NULL, w->val, w->vec, NULL)) {
    printf("bench_pathstudy: modes at step %ld failed: %s\n", s->step,
           csub_context_last_error(w->ctx));
    return;
  }
  const csub_index nn = csub_mesh_n_nodes(w->s->mesh);
  const csub_real *X = csub_mesh_coordinates(w->s->mesh);
  for (int m = 0; m < w->modes; m++) {
    const double *v = w->vec + (size_t)n * m;
    csub_fe_mode_class c = {0};
    csub_fe_mode_classify(fe, v, &c);
    csub_index imax = 0;
    double amax = 0, comp = 0, all = 0;
    for (csub_index i = 0; i < nn; i++) {
      const double ur = radial(w, v, i, X + 3 * i);
      if (fabs(ur) > amax) amax = fabs(ur), imax = i;
      all += ur * ur;
      if (X[3 * i + 1] < 0) comp += ur * ur;
    }
    /* half-wave length along the generator of the largest amplitude: the x range where
     * |u_r| > 0.1 max over the number of sign changes + 1 */
    const double *Xm = X + 3 * imax;
    double x0 = INFINITY, x1 = -INFINITY, prev = 0;
    int changes = 0;
    for (csub_index i = 0; i < nn; i++) { /* the generator: nodes at the same angle, x ascending */
      const double *Xi = X + 3 * i;
      if (fabs(Xi[1] - Xm[1]) > 1e-9 || fabs(Xi[2] - Xm[2]) > 1e-9) continue;
      const double ur = radial(w, v, i, Xi);
      if (fabs(ur) < 0.1 * amax) continue;
      x0 = fmin(x0, Xi[0]), x1 = fmax(x1, Xi[0]);
      if (prev != 0 && ur * prev < 0) changes++;
      prev = ur;
    }
    printf("bench_pathstudy: step %ld (%s, %.4f N, n_unstable %ld) mode %d: omega2 = %+.5g, "
           "%s (n = %d, share %.2f), max |u_r| at x = %.4f m, angle %.1f deg from +y, "
           "compressed-half share %.2f, %d sign changes over x = %.3f..%.3f m (half-wave "
           "%.4f m)\n",
           s->step, s->type, s->load, (long)s->n_unstable, m, w->val[m], c.label, c.wave_number,
           c.share, Xm[0], atan2(Xm[2], Xm[1]) * 45 / atan(1.0), all > 0 ? comp / all : 0, changes,
           x0, x1, (x1 - x0) / (changes + 1));
  }
  fflush(stdout);
}

static int on_point(void *user, const csub_study_path_sample *s)
{
  watch *w = user;
  if (w->modes > 0 && (strcmp(s->type, "regular") != 0 || s->n_unstable != w->n_unstable))
    describe(w, s);
  w->n_unstable = s->n_unstable;
  if (w->trace)
    printf("bench_pathstudy: point %ld %s load_N = %.6f tip_m = %.6g n_unstable = %ld "
           "newton = %d cpu_s = %.1f\n",
           s->step, s->type, s->load, s->deflection, (long)s->n_unstable, s->newton_iters,
           csub_cpu_seconds() - w->cpu0);
  if (w->trace) fflush(stdout);
  if (w->after_limit == 0 && strcmp(s->type, "limit_max") == 0) w->limit_unstable = s->n_unstable;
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
  static const char *const correctors[] = {"auto", "full", "modified"};
  const char *cor = getenv("BENCH_PATHSTUDY_CORRECTOR");
  if (cor) {
    int k = 0;
    while (k < 3 && strcmp(cor, correctors[k]) != 0) k++;
    if (k == 3) {
      fprintf(stderr,
              "bench_pathstudy: BENCH_PATHSTUDY_CORRECTOR '%s' is not auto, full or modified\n",
              cor);
      csub_model_free(&model);
      return 1;
    }
    model->solver.path.corrector = k; /* in the order of csub_path_corrector */
  }
  watch w = {.ctx = ctx, .n_unstable = 0, .limit_unstable = -2};
  w.trace = getenv("BENCH_PATHSTUDY_TRACE") && atoi(getenv("BENCH_PATHSTUDY_TRACE"));
  w.full = getenv("BENCH_PATHSTUDY_FULL") && atoi(getenv("BENCH_PATHSTUDY_FULL"));
  w.modes = getenv("BENCH_PATHSTUDY_MODES") ? atoi(getenv("BENCH_PATHSTUDY_MODES")) : 0;
  if (w.modes > 0) {
    const char *lc = model->solver.path.load_case;
    if (csub_study_fe_build(ctx, model, 0, lc, CSUB_SUPPORT_JOINTS_FIXED, &w.s) ||
        csub_fe_matrix_create(w.s->fe, &w.K) || csub_fe_matrix_create(w.s->fe, &w.M) ||
        csub_fe_mass(w.s->fe, w.M)) {
      fprintf(stderr, "bench_pathstudy: %s\n", csub_context_last_error(ctx));
      csub_model_free(&model);
      return 1;
    }
    const csub_index n = csub_fe_n_unknowns(w.s->fe);
    w.val = malloc((size_t)w.modes * sizeof *w.val);
    w.vec = malloc((size_t)n * (size_t)w.modes * sizeof *w.vec);
  }
  double c0 = csub_cpu_seconds();
  w.cpu0 = c0;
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
  printf("bench_pathstudy: %s_corrector = %s\n", label, cor ? cor : "auto");
  for (int k = 0; k < r.n_bifurcation && k < 16; k++)
    printf("bench_pathstudy: %s_bifurcation_N = %.6f (tip %.6g m)\n", label, r.bifurcation_load[k],
           r.bifurcation_deflection[k]);
  printf("bench_pathstudy: %s_limit_N = %.9g\n", label, r.n_limit ? r.limit_load[0] : 0.0);
  printf("bench_pathstudy: %s_limit_tip_m = %.6g\n", label,
         r.n_limit ? r.limit_deflection[0] : 0.0);
  printf("bench_pathstudy: %s_limit_n_unstable = %ld\n", label, w.limit_unstable);
  printf("bench_pathstudy: %s_ovalization = %.4g\n", label, r.max_ovalization);
  printf("bench_pathstudy: %s_ovalization_x_m = %.4g\n", label, r.max_ovalization_x);
  fflush(stdout);
  free(w.val), free(w.vec);
  csub_sparse_free(&w.K);
  csub_sparse_free(&w.M);
  csub_study_fe_free(&w.s);
  csub_model_free(&model);
  return rc ? 1 : 0;
}

void openblas_set_num_threads(int n);

int main(int argc, char **argv)
{
  /* one OpenBLAS thread, as `corosub path` runs (src/cli/verb_path.c) */
  openblas_set_num_threads(1);
  const char *file = argc > 1 ? argv[1] : "models/tube.yaml";
  static const char *const defaults[] = {"20x40", "40x80"};
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  const char *verbose = getenv("BENCH_PATHSTUDY_VERBOSE"); /* 1, or the level */
  csub_context_set_verbosity(ctx, verbose ? (atoi(verbose) > 1 ? atoi(verbose) : 1) : 0);
  int sign = getenv("BENCH_PATHSTUDY_SIGN") ? atoi(getenv("BENCH_PATHSTUDY_SIGN")) : -1;
  int fails = 0;
  if (argc > 2)
    for (int i = 2; i < argc; i++) fails += run(ctx, file, argv[i], sign);
  else
    for (int i = 0; i < 2; i++) fails += run(ctx, file, defaults[i], sign);
  csub_context_free(&ctx);
  return fails ? 1 : 0;
}
