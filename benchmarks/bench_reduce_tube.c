/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_reduce_tube: the full / model 1 / model 2 comparison of the tube's static path
 * (seed Fig. 7, issue #5): limit loads and path times of the full model and of the reduced
 * variants (model 1 condensed and tied; model 2 tied and condensed, each with and without
 * the critical modes of C±), the basis build times and the stability of each reduced model
 * at rest (negative eigenvalues of Ā on the non-frame coordinates).
 * Usage (repository root): bench_reduce_tube [--full] [--set NAME=VALUE ...]
 *   model models/tube.yaml with the given overrides; the model 1 and model 2 bases come
 *   from the cache of csub_study_reduce (built if missing: model 2 traces the two full
 *   paths ±P, about 18 min on the 20 x 40 tube); --full also traces the full model to its
 *   first limit point (csub_study_path). Prints `bench_reduce_tube: key = value` lines. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/model.h"
#include "corosub/path.h"
#include "corosub/reduce.h"
#include "corosub/study.h"

static csub_context *ctx;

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
    fprintf(stderr, "bench_reduce_tube: %s\n", csub_context_last_error(ctx));
    return NULL;
  }
  return m;
}

static int print_points; /* --points: every point of the reduced paths */
static int keep_going;   /* --continue: trace on after the first limit point */

typedef struct first_limit {
  int have;
  csub_real lambda;
} first_limit;
static int on_point(void *u, const csub_path_point *pt)
{
  first_limit *t = u;
  if (pt->type == CSUB_PATH_BIFURCATION)
    printf("bench_reduce_tube:   bifurcation at lambda %.7g\n", pt->lambda);
  if (print_points)
    printf("bench_reduce_tube:   point %ld lambda %.7g type %s det %d n_unstable %lld\n", pt->step,
           pt->lambda, csub_path_point_type_name(pt->type), pt->det_sign,
           (long long)pt->n_unstable);
  if (pt->type == CSUB_PATH_LIMIT_MAX) {
    if (!t->have) t->lambda = pt->lambda;
    t->have = 1;
    return !keep_going;
  }
  return 0;
}

/* First limit load [N] of a reduced model (frame clamped) and the tracing time. */
static double reduced_limit(const csub_reduced *red, double step0, double lmax, double *time_s)
{
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  *time_s = NAN;
  if (csub_reduced_path_create(ctx, red, &rp, &pb)) return NAN;
  first_limit t = {0};
  /* as the path study: bifurcations detected (the primary path is followed through them;
   * the tied models have spurious ones), load steps up to 10 step0 */
  csub_path_options o = {.step0 = step0,
                         .dlambda_max = 10 * step0,
                         .max_points = 2000,
                         .lambda_max = lmax,
                         .point_cb = on_point,
                         .point_user = &t};
  csub_path *P = NULL;
  csub_real *x0 = calloc((size_t)pb.n, sizeof *x0);
  csub_path_result r;
  double t0 = csub_wall_seconds();
  if (csub_path_create(ctx, &pb, &o, &P) == CSUB_OK && csub_path_start(P, x0, 0.0) == CSUB_OK)
    csub_path_run(P, &r);
  *time_s = csub_wall_seconds() - t0;
  csub_path_free(&P);
  csub_reduced_path_free(&rp);
  free(x0);
  return t.have ? t.lambda : NAN;
}

/* Negative eigenvalues of Ā = the tangent at rest on the non-frame coordinates. */
static int negative_at_rest(const csub_reduced *red, double *eig_min)
{
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red), m = n - nf;
  const csub_real *A = csub_reduced_linear(red);
  csub_real *K = malloc((size_t)m * m * sizeof *K), *ev = malloc((size_t)m * sizeof *ev);
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) K[i + (size_t)m * j] = A[nf + i + (size_t)n * (nf + j)];
  int neg = -1;
  if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', m, K, m, ev) == 0) {
    neg = 0;
    for (int i = 0; i < m; i++) neg += ev[i] < 0;
    *eig_min = ev[0];
  }
  free(K), free(ev);
  return neg;
}

/* The basis of `red` without its critical columns (drop = 1) as a new object of the given
 * stress formulation (the span of the paper's model 2 when the critical columns go: they
 * were orthonormalized after the static modes). */
static csub_reduced *variant(const csub_reduced *red, csub_fe_model *fe, int drop,
                             csub_reduce_stress stress)
{
  const int n = csub_reduced_size(red);
  const csub_index N = csub_reduced_n_full(red);
  const csub_real *psi = csub_reduced_basis(red);
  csub_real *cols = malloc((size_t)N * n * sizeof *cols);
  csub_mode_info *info = malloc((size_t)n * sizeof *info);
  int k = 0;
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (drop && mi->kind == CSUB_MODE_CRITICAL) continue;
    memcpy(cols + (size_t)N * k, psi + (size_t)N * i, (size_t)N * sizeof *cols);
    info[k++] = *mi;
  }
  csub_reduced *v = NULL;
  if (csub_reduced_create(ctx, fe, k, cols, info, csub_reduced_n_frame(red), stress, &v))
    fprintf(stderr, "bench_reduce_tube: variant: %s\n", csub_context_last_error(ctx));
  free(cols), free(info);
  return v;
}

typedef struct full_stop {
  int have;
  csub_real load;
} full_stop;
static int full_point(void *u, const csub_study_path_sample *s)
{
  full_stop *f = u;
  if (strcmp(s->type, "limit_max") == 0) {
    f->have = 1;
    f->load = s->load;
    return 1;
  }
  return 0;
}

int main(int argc, char **argv)
{
  const char *sets[60];
  int n_sets = 0, full = 0;
  double step_rel = 0.05; /* load step of the reduced paths, fraction of the Brazier load */
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--full") == 0)
      full = 1;
    else if (strcmp(argv[i], "--points") == 0)
      print_points = 1;
    else if (strcmp(argv[i], "--continue") == 0)
      keep_going = 1;
    else if (strcmp(argv[i], "--step") == 0 && i + 1 < argc)
      step_rel = atof(argv[++i]);
    else if (strcmp(argv[i], "--set") == 0 && i + 1 < argc && n_sets < 60)
      sets[n_sets++] = argv[++i];
  }
  csub_context_create(&ctx);
  csub_context_set_verbosity(ctx, 0);
  setvbuf(stdout, NULL, _IOLBF, 0);
  int rc = 1;
  csub_model *m1 = load(n_sets, sets, "model1"), *m2 = load(n_sets, sets, "model2");
  csub_reduced *r1 = NULL, *r2 = NULL;
  csub_study_fe *s = NULL;
  if (!m1 || !m2) goto done;
  /* bases (cache or build) */
  csub_reduce_stats st;
  int cached = 0;
  double t0 = csub_wall_seconds();
  if (csub_study_reduce(ctx, m1, 0, NULL, 0, &r1, &st, &cached)) goto fail;
  printf("bench_reduce_tube: model1_basis_s = %.3f\nbench_reduce_tube: model1_cached = %d\n",
         csub_wall_seconds() - t0, cached);
  t0 = csub_wall_seconds();
  if (csub_study_reduce_as(ctx, m2, 0, CSUB_STRESS_TIED, NULL, 0, &r2, &st, &cached)) goto fail;
  printf("bench_reduce_tube: model2_basis_s = %.3f\nbench_reduce_tube: model2_cached = %d\n",
         csub_wall_seconds() - t0, cached);
  if (!cached)
    printf("bench_reduce_tube: model2_time_static_s = %.3f\nbench_reduce_tube: lambda_c = %.9g, "
           "%.9g\n",
           st.time_static, st.lambda_c[0], st.lambda_c[1]);
  if (csub_study_fe_build(ctx, m2, 0, m2->substructures[0].reduction.load_case, CSUB_SUPPORT_FREE,
                          &s))
    goto fail;
  printf("bench_reduce_tube: unknowns = %lld\n", (long long)csub_fe_n_unknowns(s->fe));
  /* the Brazier collapse load 0.99 E R t² / (sqrt(1 − ν²) L) of the whole tube as the scale */
  const csub_model_substructure *sub = &m2->substructures[0];
  const csub_model_material *mat = &m2->materials[sub->material_index];
  const double Pb = 0.99 * mat->young * sub->mesh.radius * sub->thickness * sub->thickness /
                    sqrt(1 - mat->poisson * mat->poisson) / sub->mesh.length;
  printf("bench_reduce_tube: brazier_scale_N = %.6g\n", Pb);
  struct {
    const char *name;
    const csub_reduced *src;
    int drop;
    csub_reduce_stress stress;
  } v[] = {{"model1_condensed", NULL, 0, CSUB_STRESS_CONDENSED},
           {"model1_tied", NULL, 0, CSUB_STRESS_TIED},
           {"model2_tied_critical", NULL, 0, CSUB_STRESS_TIED},
           {"model2_tied", NULL, 1, CSUB_STRESS_TIED},
           {"model2_condensed_critical", NULL, 0, CSUB_STRESS_CONDENSED},
           {"model2_condensed", NULL, 1, CSUB_STRESS_CONDENSED}};
  const int nv = (int)(sizeof v / sizeof v[0]);
  for (int i = 0; i < nv; i++) {
    v[i].src = i < 2 ? r1 : r2;
    csub_reduced *red = variant(v[i].src, s->fe, v[i].drop, v[i].stress);
    if (!red) continue;
    double eig = NAN, tp;
    int neg = negative_at_rest(red, &eig);
    double lim = reduced_limit(red, step_rel * Pb, 4 * Pb, &tp);
    printf("bench_reduce_tube: %s: n = %d, limit_N = %.7g, path_s = %.3f, negative_at_rest = %d, "
           "eig_min = %.4g\n",
           v[i].name, csub_reduced_size(red), lim, tp, neg, eig);
    csub_reduced_free(&red);
  }
  /* the study's reduced path (reduction: model2 defaults, cached basis) */
  {
    full_stop f = {0};
    csub_study_path_options o = {.vtu_every = -1, .point_cb = full_point, .point_user = &f};
    csub_study_path_result res;
    if (csub_study_path(ctx, m2, NULL, &o, &res) == CSUB_OK || f.have)
      printf("bench_reduce_tube: study_model2_limit_N = %.7g\nbench_reduce_tube: "
             "study_model2_path_s = %.3f\n",
             f.load, res.time_s);
  }
  if (full) {
    csub_model *mf = load(n_sets, sets, "full");
    full_stop f = {0};
    csub_study_path_options o = {.vtu_every = -1, .point_cb = full_point, .point_user = &f};
    csub_study_path_result res;
    if (mf && (csub_study_path(ctx, mf, NULL, &o, &res) == CSUB_OK || f.have))
      printf("bench_reduce_tube: full_limit_N = %.7g\nbench_reduce_tube: full_path_s = %.3f\n"
             "bench_reduce_tube: full_unknowns = %lld\n",
             f.load, res.time_s, (long long)res.n_unknowns);
    csub_model_free(&mf);
  }
  rc = 0;
  goto done;
fail:
  fprintf(stderr, "bench_reduce_tube: %s\n", csub_context_last_error(ctx));
done:
  csub_study_fe_free(&s);
  csub_reduced_free(&r1), csub_reduced_free(&r2);
  csub_model_free(&m1), csub_model_free(&m2);
  csub_context_free(&ctx);
  return rc;
}
