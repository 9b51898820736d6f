/* SPDX-License-Identifier: GPL-3.0-or-later */
/* measure_mixed: limit loads and stability at rest of the reduced tube in every stress
 * formulation, from the cached bases of csub_study_reduce (docs/reduction.md, "The mixed
 * reduced model"): model 2 + critical modes (its TIED basis, cached; the other
 * formulations and the model 2 without critical columns derived from it) and model 1.
 * Each reduced path is traced from 0 with a coarse step (0.05 × the Brazier scale, load
 * steps up to 10 ×, as the path study) and a fine one (0.01 × Brazier, |Δλ| ≤ the step, so
 * no fold is jumped over). A measurement tool, not a test (no checks).
 * Usage (repository root): measure_mixed [--set NAME=VALUE ...] (models/tube.yaml). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lapacke.h>

#include "corosub/model.h"
#include "corosub/path.h"
#include "corosub/reduce.h"
#include "corosub/study.h"

static csub_context *ctx;

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static csub_model *load(int n_sets, const char **sets, const char *reduction)
{
  const char *all[64];
  int n = 0;
  for (int i = 0; i < n_sets && n < 62; i++) all[n++] = sets[i];
  char red[64];
  snprintf(red, sizeof red, "reduction=%s", reduction);
  all[n++] = red;
  csub_model *m = NULL;
  if (csub_model_load(ctx, "models/tube.yaml", n, all, &m)) {
    fprintf(stderr, "measure_mixed: %s\n", csub_context_last_error(ctx));
    return NULL;
  }
  return m;
}

typedef struct first_limit { int have; csub_real lambda; } first_limit;
static int on_point(void *u, const csub_path_point *pt)
{
  first_limit *t = u;
  if (pt->type == CSUB_PATH_LIMIT_MAX) {
    t->have = 1;
    t->lambda = pt->lambda;
    return 1;
  }
  return 0;
}

/* First limit load of the reduced path from 0 (0: none below lmax). */
static double limit(const csub_reduced *red, double step0, double dlmax, double lmax)
{
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  if (csub_reduced_path_create(ctx, red, &rp, &pb)) return NAN;
  first_limit t = {0};
  csub_path_options o = {.step0 = step0, .dlambda_max = dlmax, .max_points = 4000,
                         .lambda_max = lmax, .no_bifurcation_detection = 1,
                         .point_cb = on_point, .point_user = &t};
  csub_path *P = NULL;
  csub_real *x0 = calloc((size_t)pb.n, sizeof *x0);
  csub_path_result r;
  if (csub_path_create(ctx, &pb, &o, &P) == CSUB_OK && csub_path_start(P, x0, 0.0) == CSUB_OK)
    csub_path_run(P, &r);
  csub_path_free(&P);
  csub_reduced_path_free(&rp);
  free(x0);
  return t.have ? t.lambda : 0;
}

/* Eigenvalues of Ā on the non-frame coordinates: count of negative ones and the lowest. */
static int at_rest(const csub_reduced *red, double *emin)
{
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red), m = n - nf;
  csub_real *K = malloc((size_t)m * m * sizeof *K), *ev = malloc((size_t)m * sizeof *ev);
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++)
      K[i + (size_t)m * j] = csub_reduced_linear(red)[nf + i + (size_t)n * (nf + j)];
  int neg = -1;
  if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', m, K, m, ev) == 0) {
    neg = 0;
    for (int i = 0; i < m; i++) neg += ev[i] < 0;
    *emin = ev[0];
  }
  free(K), free(ev);
  return neg;
}

static csub_reduced *variant(const csub_reduced *red, csub_fe_model *fe, int drop,
                             csub_reduce_stress stress)
{
  const int n = csub_reduced_size(red);
  const csub_index N = csub_reduced_n_full(red);
  csub_real *cols = malloc((size_t)N * n * sizeof *cols);
  csub_mode_info *info = malloc((size_t)n * sizeof *info);
  int k = 0;
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (drop && mi->kind == CSUB_MODE_CRITICAL) continue;
    memcpy(cols + (size_t)N * k, csub_reduced_basis(red) + (size_t)N * i, (size_t)N * sizeof *cols);
    info[k++] = *mi;
  }
  csub_reduced *v = NULL;
  if (csub_reduced_create(ctx, fe, k, cols, info, csub_reduced_n_frame(red), stress, &v))
    fprintf(stderr, "measure_mixed: %s\n", csub_context_last_error(ctx));
  free(cols), free(info);
  return v;
}

int main(int argc, char **argv)
{
  const char *sets[60];
  int n_sets = 0;
  for (int i = 1; i < argc; i++)
    if (strcmp(argv[i], "--set") == 0 && i + 1 < argc && n_sets < 60) sets[n_sets++] = argv[++i];
  csub_context_create(&ctx);
  csub_context_set_verbosity(ctx, 0);
  setvbuf(stdout, NULL, _IOLBF, 0);
  int rc = 1, cached = 0;
  csub_model *m1 = load(n_sets, sets, "model1"), *m2 = load(n_sets, sets, "model2");
  csub_reduced *r1 = NULL, *r2 = NULL;
  csub_study_fe *s = NULL;
  if (!m1 || !m2) goto done;
  double t0 = now();
  if (csub_study_reduce_as(ctx, m1, 0, CSUB_STRESS_TIED, NULL, 0, &r1, NULL, &cached)) goto fail;
  printf("measure_mixed: model1 tied basis %.2f s (cached %d)\n", now() - t0, cached);
  t0 = now();
  if (csub_study_reduce_as(ctx, m2, 0, CSUB_STRESS_TIED, NULL, 0, &r2, NULL, &cached)) goto fail;
  printf("measure_mixed: model2 tied basis %.2f s (cached %d)\n", now() - t0, cached);
  if (csub_study_fe_build(ctx, m2, 0, m2->substructures[0].reduction.load_case,
                          CSUB_SUPPORT_FREE, &s))
    goto fail;
  const csub_model_substructure *sub = &m2->substructures[0];
  const csub_model_material *mat = &m2->materials[sub->material_index];
  const double Pb = 0.99 * mat->young * sub->mesh.radius * sub->thickness * sub->thickness /
                    sqrt(1 - mat->poisson * mat->poisson) / sub->mesh.length;
  printf("measure_mixed: unknowns %lld, Brazier scale %.6g N\n",
         (long long)csub_fe_n_unknowns(s->fe), Pb);
  static const char *const sname[] = {"condensed", "tied", "split"};
  struct { int model, drop; csub_reduce_stress stress; } v[] = {
      {2, 0, CSUB_STRESS_SPLIT}, {2, 1, CSUB_STRESS_SPLIT}, {1, 0, CSUB_STRESS_SPLIT},
      {2, 0, CSUB_STRESS_TIED},  {2, 0, CSUB_STRESS_CONDENSED}, {1, 0, CSUB_STRESS_CONDENSED}};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    t0 = now();
    csub_reduced *red = variant(v[i].model == 1 ? r1 : r2, s->fe, v[i].drop, v[i].stress);
    if (!red) continue;
    double tb = now() - t0, emin = NAN;
    int neg = at_rest(red, &emin);
    t0 = now();
    double lc = limit(red, 0.05 * Pb, 0.5 * Pb, 4 * Pb);
    double tc = now() - t0;
    t0 = now();
    double lf = limit(red, 0.01 * Pb, 0.01 * Pb, 4 * Pb);
    double tf = now() - t0;
    printf("measure_mixed: model %d %s%s (n = %d): derived %.2f s; at rest negative %d, eig_min "
           "%.4g; limit coarse %.7g N (%.2f s), fine %.7g N (%.2f s)\n", v[i].model,
           sname[v[i].stress], v[i].model == 2 && !v[i].drop ? " + critical" : "",
           csub_reduced_size(red), tb, neg, emin, lc, tc, lf, tf);
    csub_reduced_free(&red);
  }
  rc = 0;
  goto done;
fail:
  fprintf(stderr, "measure_mixed: %s\n", csub_context_last_error(ctx));
done:
  csub_study_fe_free(&s);
  csub_reduced_free(&r1), csub_reduced_free(&r2);
  csub_model_free(&m1), csub_model_free(&m2);
  csub_context_free(&ctx);
  return rc;
}
