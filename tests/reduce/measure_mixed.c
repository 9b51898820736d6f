/* SPDX-License-Identifier: GPL-3.0-or-later */
/* measure_mixed: limit loads and stability at rest of the reduced tube in every stress
 * formulation, from the cached bases of csub_study_reduce (docs/reduction.md, "The mixed
 * reduced model"): model 2 + critical modes (its TIED basis, cached; the other
 * formulations and the model 2 without critical columns derived from it) and model 1.
 * Each reduced path is traced from 0 with a coarse step (0.05 × the Brazier scale, load
 * steps up to 10 ×, as the path study) and a fine one (0.01 × Brazier, |Δλ| ≤ the step, so
 * no fold is jumped over). A measurement tool, not a test (no checks).
 * Usage (repository root): measure_mixed [--set NAME=VALUE ...] (models/tube.yaml).
 * `measure_mixed softer FULL_PATH_CSV [model1|model2|both] [--set ...]`: the −P path P(v) of
 * model 1 and model 2 (split without and with the pair stresses, docs/reduction.md "Never
 * softer than the full model") against the full model's path.csv of `corosub path` with the
 * same --set, with the at-rest stiffness, the lowest frequencies and the evaluation cost. */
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
    fprintf(stderr, "measure_mixed: %s\n", csub_context_last_error(ctx));
    return NULL;
  }
  return m;
}

typedef struct first_limit {
  int have;
  csub_real lambda;
} first_limit;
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
  csub_path_options o = {.step0 = step0,
                         .dlambda_max = dlmax,
                         .max_points = 4000,
                         .lambda_max = lmax,
                         .no_bifurcation_detection = 1,
                         .point_cb = on_point,
                         .point_user = &t};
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

/* ---- softer: P(v) of the −P path against the full model's path.csv (issue 21) ---- */

enum { MAXP = 20000 };
typedef struct curve {
  int n;
  double v[MAXP], P[MAXP];
  double lim, vlim;
} curve;

/* Load at deflection v on the rising part of a curve (before its first maximum), quadratic
 * through the three points around v; NAN outside. */
static double at(const curve *c, double v)
{
  for (int i = 1; i < c->n; i++) {
    if (c->v[i] < v) continue;
    if (c->v[i - 1] > v) return NAN;
    int k = i + 1 < c->n ? i - 1 : i - 2;
    if (k < 0) k = 0;
    const double *x = c->v + k, *y = c->P + k;
    double l0 = (v - x[1]) * (v - x[2]) / ((x[0] - x[1]) * (x[0] - x[2]));
    double l1 = (v - x[0]) * (v - x[2]) / ((x[1] - x[0]) * (x[1] - x[2]));
    double l2 = (v - x[0]) * (v - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
    return l0 * y[0] + l1 * y[1] + l2 * y[2];
  }
  return NAN;
}

static int read_full(const char *file, curve *c)
{
  FILE *f = fopen(file, "r");
  if (!f) return 1;
  char line[8192];
  int iP = -1, iv = -1;
  if (!fgets(line, sizeof line, f)) return fclose(f), 1;
  int col = 0;
  for (char *t = strtok(line, ",\n"); t; t = strtok(NULL, ",\n"), col++) {
    if (strcmp(t, "load_N") == 0) iP = col;
    if (strcmp(t, "deflection_m") == 0) iv = col;
  }
  c->n = 0;
  c->lim = 0;
  while (fgets(line, sizeof line, f) && c->n < MAXP) {
    double P = NAN, v = NAN;
    col = 0;
    for (char *t = strtok(line, ",\n"); t; t = strtok(NULL, ",\n"), col++) {
      if (col == iP) P = atof(t);
      if (col == iv) v = atof(t);
    }
    if (c->n > 0 && P < c->P[c->n - 1]) break; /* past the first maximum */
    c->v[c->n] = v, c->P[c->n++] = P;
    if (P > c->lim) c->lim = P, c->vlim = v;
  }
  fclose(f);
  return iP < 0 || iv < 0 || c->n < 3;
}

typedef struct trace {
  curve *c;
  int iv, nf;
  double sign;
} trace;
static int on_curve_point(void *u, const csub_path_point *pt)
{
  trace *t = u;
  curve *c = t->c;
  double v = t->sign * pt->z[t->iv - t->nf];
  if (c->n > 0 && pt->lambda < c->P[c->n - 1]) return 1; /* past the first maximum */
  if (c->n < MAXP) c->v[c->n] = v, c->P[c->n++] = pt->lambda;
  if (pt->lambda > c->lim) c->lim = pt->lambda, c->vlim = v;
  return pt->type == CSUB_PATH_LIMIT_MAX;
}

/* The reduced path under −p (the full path's load_sign −1 is in p already: both follow the
 * model's load case), v the tip's constraint coordinate along the load. */
static int reduced_curve(const csub_reduced *red, double dl, double lmax, curve *c)
{
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  int iv = -1;
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (mi->kind == CSUB_MODE_CONSTRAINT && mi->dof == 1) iv = i;
  }
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  if (iv < 0 || csub_reduced_path_create(ctx, red, &rp, &pb)) return 1;
  trace t = {c, iv, nf, csub_reduced_load_vector(red)[iv] < 0 ? -1.0 : 1.0};
  c->n = 0;
  c->lim = 0;
  csub_path_options o = {.step0 = dl,
                         .dlambda_max = dl,
                         .max_points = MAXP - 1,
                         .lambda_max = lmax,
                         .no_bifurcation_detection = 1,
                         .inertia_max_n = -1,
                         .point_cb = on_curve_point,
                         .point_user = &t};
  csub_path *P = NULL;
  csub_real *x0 = calloc((size_t)pb.n, sizeof *x0);
  csub_path_result r;
  int rc = csub_path_create(ctx, &pb, &o, &P);
  if (!rc) rc = csub_path_start(P, x0, 0.0);
  if (!rc) rc = csub_path_run(P, &r);
  csub_path_free(&P);
  csub_reduced_path_free(&rp);
  free(x0);
  return rc;
}

/* Wall time of one force + tangent evaluation [µs] at a state of the path. */
static double eval_cost(const csub_reduced *red)
{
  const int n = csub_reduced_size(red);
  csub_real *q = calloc((size_t)n, sizeof *q), *f = malloc((size_t)n * sizeof *f);
  csub_real *K = malloc((size_t)n * n * sizeof *K);
  csub_real *w = malloc((size_t)csub_reduced_work_size(red) * sizeof *w);
  for (int i = csub_reduced_n_frame(red); i < n; i++) q[i] = 1e-3 * (1 + i % 3);
  const int reps = 4000;
  double t0 = csub_wall_seconds();
  for (int k = 0; k < reps; k++) csub_reduced_force_tangent(red, q, f, K, w);
  double t = (csub_wall_seconds() - t0) / reps * 1e6;
  free(q), free(f), free(K), free(w);
  return t;
}

static void one_model(const char *which, int n_sets, const char **sets, const curve *full)
{
  static const double vs[] = {0.01, 0.05, 0.10, 0.125};
  csub_model *m = load(n_sets, sets, which);
  csub_reduced *tied = NULL;
  csub_study_fe *s = NULL;
  int cached = 0;
  double t0 = csub_wall_seconds();
  if (!m || csub_study_reduce_as(ctx, m, 0, CSUB_STRESS_TIED, NULL, 0, &tied, NULL, &cached) ||
      csub_study_fe_build(ctx, m, 0, m->substructures[0].reduction.load_case, CSUB_SUPPORT_FREE,
                          &s)) {
    fprintf(stderr, "measure_softer: %s\n", csub_context_last_error(ctx));
    goto done;
  }
  printf("measure_softer: %s tied basis %.2f s (cached %d), n = %d\n", which,
         csub_wall_seconds() - t0, cached, csub_reduced_size(tied));
  const int n = csub_reduced_size(tied);
  csub_mode_info *info = malloc((size_t)n * sizeof *info);
  for (int i = 0; i < n; i++) info[i] = *csub_reduced_mode(tied, i);
  static const struct {
    csub_stress_pairs p;
    int nat;
  } pairs[] = {{CSUB_PAIRS_NONE, 0},
               {CSUB_PAIRS_AUTO, 0},
               {CSUB_PAIRS_CONSTRAINT, 0},
               {CSUB_PAIRS_CONSTRAINT, 2},
               {CSUB_PAIRS_CONSTRAINT, 6}};
  for (size_t k = 0; k < sizeof pairs / sizeof pairs[0]; k++) {
    csub_reduce_options o = {.stress = CSUB_STRESS_SPLIT,
                             .stress_pairs = pairs[k].p,
                             .stress_pair_natural = pairs[k].nat};
    csub_reduced *red = NULL;
    t0 = csub_wall_seconds();
    if (csub_reduced_create_with(ctx, s->fe, n, csub_reduced_basis(tied), info,
                                 csub_reduced_n_frame(tied), &o, &red)) {
      fprintf(stderr, "measure_softer: %s\n", csub_context_last_error(ctx));
      continue;
    }
    double tb = csub_wall_seconds() - t0, emin = NAN, fr[6] = {0};
    int neg = at_rest(red, &emin);
    csub_reduced_modes(ctx, red, 6, fr, NULL);
    static curve c;
    double tp = csub_wall_seconds();
    int prc = reduced_curve(red, 0.002 * full->lim, 3 * full->lim, &c);
    tp = csub_wall_seconds() - tp;
    printf("measure_softer: %s split pairs %s + %d natural: m = %d, derived %.2f s, "
           "force+tangent %.1f us, at rest negative %d, eig_min %.6g, f1..f6 %.6g %.6g %.6g "
           "%.6g %.6g %.6g Hz\n",
           which, csub_stress_pairs_name(pairs[k].p), pairs[k].nat, csub_reduced_stress_dim(red),
           tb, eval_cost(red), neg, emin, fr[0], fr[1], fr[2], fr[3], fr[4], fr[5]);
    for (size_t j = 0; j < sizeof vs / sizeof vs[0]; j++) {
      double pf = at(full, vs[j]), pr = at(&c, vs[j]);
      printf("measure_softer:   v = %.3f m: full %.6g N, reduced %.6g N (%+.3f %%)\n", vs[j], pf,
             pr, 100 * (pr / pf - 1));
    }
    printf("measure_softer:   limit: full %.7g N at %.5g m, reduced %.7g N at %.5g m (%+.3f %%)"
           "%s; path %.2f s, %d points\n",
           full->lim, full->vlim, c.lim, c.vlim, 100 * (c.lim / full->lim - 1),
           prc ? " (path failed)" : "", tp, c.n);
    csub_reduced_free(&red);
  }
  free(info);
done:
  csub_study_fe_free(&s);
  csub_reduced_free(&tied);
  csub_model_free(&m);
}

int main(int argc, char **argv)
{
  const char *sets[60], *which = "both", *csv = NULL;
  int n_sets = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--set") == 0 && i + 1 < argc && n_sets < 60)
      sets[n_sets++] = argv[++i];
    else if (strcmp(argv[i], "softer") == 0 && i + 1 < argc)
      csv = argv[++i];
    else if (csv)
      which = argv[i];
  }
  csub_context_create(&ctx);
  csub_context_set_verbosity(ctx, 0);
  setvbuf(stdout, NULL, _IOLBF, 0);
  if (csv) {
    static curve full;
    if (read_full(csv, &full)) {
      fprintf(stderr, "measure_softer: %s: no load_N / deflection_m path\n", csv);
      csub_context_free(&ctx);
      return 1;
    }
    printf("measure_softer: full path %d points to its first maximum %.7g N at %.5g m\n", full.n,
           full.lim, full.vlim);
    if (strcmp(which, "model2") != 0) one_model("model1", n_sets, sets, &full);
    if (strcmp(which, "model1") != 0) one_model("model2", n_sets, sets, &full);
    csub_context_free(&ctx);
    return 0;
  }
  int rc = 1, cached = 0;
  csub_model *m1 = load(n_sets, sets, "model1"), *m2 = load(n_sets, sets, "model2");
  csub_reduced *r1 = NULL, *r2 = NULL;
  csub_study_fe *s = NULL;
  if (!m1 || !m2) goto done;
  double t0 = csub_wall_seconds();
  if (csub_study_reduce_as(ctx, m1, 0, CSUB_STRESS_TIED, NULL, 0, &r1, NULL, &cached)) goto fail;
  printf("measure_mixed: model1 tied basis %.2f s (cached %d)\n", csub_wall_seconds() - t0, cached);
  t0 = csub_wall_seconds();
  if (csub_study_reduce_as(ctx, m2, 0, CSUB_STRESS_TIED, NULL, 0, &r2, NULL, &cached)) goto fail;
  printf("measure_mixed: model2 tied basis %.2f s (cached %d)\n", csub_wall_seconds() - t0, cached);
  if (csub_study_fe_build(ctx, m2, 0, m2->substructures[0].reduction.load_case, CSUB_SUPPORT_FREE,
                          &s))
    goto fail;
  const csub_model_substructure *sub = &m2->substructures[0];
  const csub_model_material *mat = &m2->materials[sub->material_index];
  const double Pb = 0.99 * mat->young * sub->mesh.radius * sub->thickness * sub->thickness /
                    sqrt(1 - mat->poisson * mat->poisson) / sub->mesh.length;
  printf("measure_mixed: unknowns %lld, Brazier scale %.6g N\n",
         (long long)csub_fe_n_unknowns(s->fe), Pb);
  static const char *const sname[] = {"condensed", "tied", "split"};
  struct {
    int model, drop;
    csub_reduce_stress stress;
  } v[] = {{2, 0, CSUB_STRESS_SPLIT}, {2, 1, CSUB_STRESS_SPLIT},     {1, 0, CSUB_STRESS_SPLIT},
           {2, 0, CSUB_STRESS_TIED},  {2, 0, CSUB_STRESS_CONDENSED}, {1, 0, CSUB_STRESS_CONDENSED}};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    t0 = csub_wall_seconds();
    csub_reduced *red = variant(v[i].model == 1 ? r1 : r2, s->fe, v[i].drop, v[i].stress);
    if (!red) continue;
    double tb = csub_wall_seconds() - t0, emin = NAN;
    int neg = at_rest(red, &emin);
    t0 = csub_wall_seconds();
    double lc = limit(red, 0.05 * Pb, 0.5 * Pb, 4 * Pb);
    double tc = csub_wall_seconds() - t0;
    t0 = csub_wall_seconds();
    double lf = limit(red, 0.01 * Pb, 0.01 * Pb, 4 * Pb);
    double tf = csub_wall_seconds() - t0;
    printf("measure_mixed: model %d %s%s (n = %d): derived %.2f s; at rest negative %d, eig_min "
           "%.4g; limit coarse %.7g N (%.2f s), fine %.7g N (%.2f s)\n",
           v[i].model, sname[v[i].stress], v[i].model == 2 && !v[i].drop ? " + critical" : "",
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
