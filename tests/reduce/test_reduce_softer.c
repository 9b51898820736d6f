/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Never softer than the full model (docs/reduction.md, "Never softer than the full model"):
 * the static tip-deflection curve P(v) of a cantilever half tube (8 × 16, L = 2 m, the
 * paper's tube on a coarse mesh) traced under displacement control of the tip deflection,
 * full fe model (the reference) against the reduced models:
 *  - the mixed (split) model 1 with the pair stresses (the default) never below the full
 *    model by more than 0.2 % on the pre-limit path; without them (`stress_pairs: none`,
 *    the stress space of issue 5) softer than the full model by more than 0.5 % on the
 *    path (at v = 0.09 m): the restricted stress maximization is a lower bound;
 *  - the condensed model 1 (the full model's energy restricted to the reduced displacement
 *    span, a Rayleigh–Ritz model: an independent upper bound) never below the full model;
 *  - the pair stresses leave the stiffness at rest and the frequencies unchanged (both
 *    Ā = ΦᵀKΦ) and the model positive definite at rest; the reduced frequencies are upper
 *    bounds of the full model's (ARPACK on the fe model, root clamped, tip free).
 * Argument "heavy" (label slow): the model 1 checks on the paper-like half 20 × 40 mesh.
 * Argument "model2" (label slow): model 2 + critical modes, split with its default (no pair
 * stresses: the states' own stresses are in Σ), within 0.5 % of the full model up to and at
 * its limit load; the constraint pairs reported (they make model 2 worse: measured 0.54 %). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/eigen.h"
#include "corosub/path.h"
#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

enum { MAXP = 4000 };
typedef struct curve {
  int n;
  double v[MAXP], P[MAXP];
  csub_index dof;
  double lim, vlim;
} curve;

static int on_point(void *u, const csub_path_point *pt)
{
  curve *c = u;
  if (c->n < MAXP) c->v[c->n] = pt->z[c->dof], c->P[c->n++] = pt->lambda;
  if (pt->lambda > c->lim) c->lim = pt->lambda, c->vlim = pt->z[c->dof];
  return 0;
}

/* Load at deflection v, quadratic through the three recorded points around it. */
static double at(const curve *c, double v)
{
  for (int i = 1; i < c->n; i++) {
    if (c->v[i] < v) continue;
    int k = i + 1 < c->n ? i - 1 : i - 2;
    if (k < 0) k = 0;
    const double *x = c->v + k, *y = c->P + k;
    return y[0] * (v - x[1]) * (v - x[2]) / ((x[0] - x[1]) * (x[0] - x[2])) +
           y[1] * (v - x[0]) * (v - x[2]) / ((x[1] - x[0]) * (x[1] - x[2])) +
           y[2] * (v - x[0]) * (v - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
  }
  return NAN;
}

/* P(v) of a path problem under displacement control of unknown `dof` in steps dv to vmax
 * (points recorded from the start), or under arc length (dv = 0: load steps dl to the first
 * limit load, c->lim). */
static void trace(const csub_path_problem *pb, csub_index dof, double dv, double vmax, double dl,
                  curve *c)
{
  c->n = 0;
  c->dof = dof;
  c->lim = 0;
  csub_path_options o = {.control = dv > 0 ? CSUB_PATH_DISPLACEMENT : CSUB_PATH_ARCLENGTH,
                         .control_dof = dof,
                         .step0 = dv > 0 ? dv : dl,
                         .ds_max = dv > 0 ? dv : 0,
                         .dlambda_max = dv > 0 ? 0 : dl,
                         .max_points = dv > 0 ? (long)(vmax / dv + 0.5) : MAXP - 1,
                         .no_bifurcation_detection = 1,
                         .no_limit_detection = dv > 0,
                         .monitor_dof = dof,
                         .max_deflection = vmax,
                         .inertia_max_n = -1,
                         .point_cb = on_point,
                         .point_user = c};
  if (dv == 0) o.load_drop = 0.999;
  csub_path *P = NULL;
  csub_real *z0 = calloc((size_t)pb->n, sizeof *z0);
  csub_path_result r;
  CHECK_OK(csub_path_create(ctx, pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  CHECK_OK(csub_path_run(P, &r));
  csub_path_free(&P);
  free(z0);
}

/* The reduced model's P(v): v its tip uy constraint coordinate. */
static void reduced_trace(const csub_reduced *red, double dv, double vmax, double dl, curve *c)
{
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  int iv = -1;
  for (int i = 0; i < n; i++)
    if (csub_reduced_mode(red, i)->kind == CSUB_MODE_CONSTRAINT &&
        csub_reduced_mode(red, i)->dof == 1)
      iv = i;
  CHECK(iv >= nf);
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  CHECK_OK(csub_reduced_path_create(ctx, red, &rp, &pb));
  if (rp && iv >= nf) trace(&pb, iv - nf, dv, vmax, dl, c);
  csub_reduced_path_free(&rp);
}

/* A variant of the TIED basis: formulation and pair stresses. */
static csub_reduced *variant(const csub_reduced *tied, csub_fe_model *fe, csub_reduce_stress s,
                             csub_stress_pairs pairs)
{
  const int n = csub_reduced_size(tied);
  csub_mode_info *info = malloc((size_t)n * sizeof *info);
  for (int i = 0; i < n; i++) info[i] = *csub_reduced_mode(tied, i);
  csub_reduce_options o = {.stress = s, .stress_pairs = pairs};
  csub_reduced *r = NULL;
  CHECK_OK(csub_reduced_create_with(ctx, fe, n, csub_reduced_basis(tied), info,
                                    csub_reduced_n_frame(tied), &o, &r));
  free(info);
  return r;
}

/* Number of negative eigenvalues of Ā (no frame columns here) and the lowest. */
static int at_rest(const csub_reduced *red, double *emin)
{
  const int n = csub_reduced_size(red);
  csub_real *K = malloc((size_t)n * n * sizeof *K), *ev = malloc((size_t)n * sizeof *ev);
  memcpy(K, csub_reduced_linear(red), (size_t)n * n * sizeof *K);
  int neg = -1;
  if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', n, K, n, ev) == 0) {
    neg = 0;
    for (int i = 0; i < n; i++) neg += ev[i] < 0;
    *emin = ev[0];
  }
  free(K), free(ev);
  return neg;
}

int main(int argc, char **argv)
{
  csub_context_create(&ctx);
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  const int model2 = argc > 1 && strcmp(argv[1], "model2") == 0;
  const int heavy = argc > 1 && strcmp(argv[1], "heavy") == 0; /* the paper-like mesh */
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, heavy ? 20 : 8, heavy ? 40 : 16, 1, 2.0, 1, 1.0, 0, &fe, pts));
  if (!fe) return csub_test_summary("test_reduce_softer");
  const csub_index tip = csub_fe_dof_index(fe, pts[1], 1);
  csub_sparse *pat = NULL;
  csub_real *p = NULL;
  unsigned char *mask = NULL;
  csub_path_problem pb;
  CHECK_OK(rt_fe_path_problem(ctx, fe, &pb, &pat, &p, &mask));
  static curve full, red;
  static const double vs[] = {0.01, 0.03, 0.05, 0.07, 0.09};
  const int nv = (int)(sizeof vs / sizeof vs[0]);
  if (!model2) {
    trace(&pb, tip, 0.01, 0.1, 0, &full);
    printf("test_reduce_softer: full model (N = %lld): P(v) at v = 0.01 .. 0.09 m: %.6g %.6g "
           "%.6g %.6g %.6g N (half tube)\n",
           (long long)pb.n, at(&full, 0.01), at(&full, 0.03), at(&full, 0.05), at(&full, 0.07),
           at(&full, 0.09));
    CHECK(full.n >= 10);
    csub_reduce_options o = {.natural_modes = 14, .stress = CSUB_STRESS_TIED};
    csub_reduced *tied = NULL;
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o, &tied, NULL));
    if (!tied) goto out;
    const int n = csub_reduced_size(tied);
    struct {
      const char *name;
      csub_reduce_stress s;
      csub_stress_pairs pairs;
    } cfg[] = {{"split model 1 (pair stresses, default)", CSUB_STRESS_SPLIT, CSUB_PAIRS_AUTO},
               {"split model 1, stress_pairs none", CSUB_STRESS_SPLIT, CSUB_PAIRS_NONE},
               {"condensed model 1 (Ritz)", CSUB_STRESS_CONDENSED, CSUB_PAIRS_AUTO}};
    double f[3][4] = {{0}};
    for (int k = 0; k < 3; k++) {
      csub_reduced *r = variant(tied, fe, cfg[k].s, cfg[k].pairs);
      if (!r) continue;
      double emin = NAN;
      int neg = at_rest(r, &emin);
      CHECK_OK(csub_reduced_modes(ctx, r, 4, f[k], NULL));
      reduced_trace(r, 0.01, 0.1, 0, &red);
      double dmin = INFINITY;
      for (int j = 0; j < nv; j++) {
        double d = at(&red, vs[j]) / at(&full, vs[j]) - 1;
        dmin = fmin(dmin, d);
      }
      printf("test_reduce_softer: %s (n = %d, stress space %d): at rest negative %d, lowest "
             "%.6g; f1..f4 %.6g %.6g %.6g %.6g Hz; P vs full at 0.01 .. 0.09 m: %+.3f %+.3f "
             "%+.3f %+.3f %+.3f %%\n",
             cfg[k].name, n, csub_reduced_stress_dim(r), neg, emin, f[k][0], f[k][1], f[k][2],
             f[k][3], 100 * (at(&red, 0.01) / at(&full, 0.01) - 1),
             100 * (at(&red, 0.03) / at(&full, 0.03) - 1),
             100 * (at(&red, 0.05) / at(&full, 0.05) - 1),
             100 * (at(&red, 0.07) / at(&full, 0.07) - 1),
             100 * (at(&red, 0.09) / at(&full, 0.09) - 1));
      CHECK(neg == 0 && emin > 0);
      if (k == 0 || k == 2) CHECK(dmin >= -0.002); /* never softer than the full model */
      if (k == 1) CHECK(dmin < -0.005);            /* without the pairs: softer */
      if (k == 0) CHECK(csub_reduced_stress_dim(r) > 0);
      csub_reduced_free(&r);
    }
    /* the pair stresses do not touch the stiffness at rest: the same frequencies */
    for (int i = 0; i < 4; i++) {
      CHECK_CLOSE(f[0][i], f[1][i], 1e-9, 0);
      CHECK_CLOSE(f[0][i], f[2][i], 1e-9, 0);
    }
    /* ... which are Ritz upper bounds of the full model's (root clamped, tip free) */
    csub_sparse *A = NULL, *M = NULL;
    CHECK_OK(csub_fe_matrix_create(fe, &A));
    CHECK_OK(csub_fe_matrix_create(fe, &M));
    CHECK_OK(csub_fe_linear_matrix(fe, A));
    CHECK_OK(csub_fe_mass(fe, M));
    csub_real ev[4];
    csub_eigen_stats es;
    CHECK_OK(csub_eigen_shift_invert(ctx, A, M, 0.0, 4, NULL, ev, NULL, &es));
    for (int i = 0; i < 4; i++) {
      double ff = sqrt(fabs(ev[i])) / (2 * M_PI);
      printf("test_reduce_softer: frequency %d: full %.6g Hz, reduced %.6g Hz (%+.3f %%)\n", i + 1,
             ff, f[0][i], 100 * (f[0][i] / ff - 1));
      CHECK(f[0][i] >= ff * (1 - 1e-8));
      if (i == 0) CHECK_CLOSE(f[0][i], ff, 0.01, 0);
    }
    csub_sparse_free(&A);
    csub_sparse_free(&M);
    csub_reduced_free(&tied);
  } else {
    /* model 2 + critical modes: the full path to its limit (arc length, fine load steps) */
    trace(&pb, tip, 0, 0.3, 5.0, &full);
    printf("test_reduce_softer: full model: limit load %.7g N (half tube)\n", full.lim);
    CHECK(full.lim > 0);
    csub_reduce_options o = {
        .natural_modes = 10, .static_modes = 4, .critical_modes = 1, .stress = CSUB_STRESS_TIED};
    csub_reduced *tied = NULL;
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o, &tied, NULL));
    if (!tied) goto out;
    for (int k = 0; k < 2; k++) {
      csub_reduced *r =
          variant(tied, fe, CSUB_STRESS_SPLIT, k ? CSUB_PAIRS_CONSTRAINT : CSUB_PAIRS_AUTO);
      if (!r) continue;
      double emin = NAN;
      int neg = at_rest(r, &emin);
      reduced_trace(r, 0, 0.3, 1.0, &red);
      double dmax = 0, vmax = 0;
      for (int j = 0; j < 40; j++) { /* v up to 0.95 of the full limit's deflection */
        double v = 0.95 * full.vlim * (j + 1) / 40.0, d = fabs(at(&red, v) / at(&full, v) - 1);
        if (d > dmax) dmax = d, vmax = v;
      }
      printf("test_reduce_softer: P/P_full - 1 at v/v_lim = 0.25, 0.5, 0.75, 0.9, 0.95: %+.3f "
             "%+.3f %+.3f %+.3f %+.3f %% (largest at v = %.4g m, v_lim %.4g m)\n",
             100 * (at(&red, 0.25 * full.vlim) / at(&full, 0.25 * full.vlim) - 1),
             100 * (at(&red, 0.5 * full.vlim) / at(&full, 0.5 * full.vlim) - 1),
             100 * (at(&red, 0.75 * full.vlim) / at(&full, 0.75 * full.vlim) - 1),
             100 * (at(&red, 0.9 * full.vlim) / at(&full, 0.9 * full.vlim) - 1),
             100 * (at(&red, 0.95 * full.vlim) / at(&full, 0.95 * full.vlim) - 1), vmax, full.vlim);
      printf("test_reduce_softer: split model 2 + critical, pairs %s (stress space %d): at rest "
             "negative %d, lowest %.6g; max |P/P_full - 1| up to the limit %.3f %%; limit "
             "%.7g N (%+.3f %%)\n",
             k ? "constraint" : "auto (none)", csub_reduced_stress_dim(r), neg, emin, 100 * dmax,
             red.lim, 100 * (red.lim / full.lim - 1));
      CHECK(neg == 0);
      if (k == 0) {
        CHECK(dmax < 0.005);
        CHECK_CLOSE(red.lim, full.lim, 0.005, 0);
      }
      csub_reduced_free(&r);
    }
    csub_reduced_free(&tied);
  }
out:
  csub_sparse_free(&pat);
  free(p), free(mask);
  csub_fe_model_free(&fe);
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_softer");
}
