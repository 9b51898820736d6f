/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Static paths of a cantilever half tube under ±P at the tip section (seed Fig. 7):
 * the full fe model's path (csub_path on csub_fe_*) is the reference; model 2
 * (natural + static equilibrium modes ±C, ±D) must find its limit load within 3 %,
 * model 1 (natural modes only) is reported (too stiff: ovalization is missing).
 * Argument "heavy": the paper-like 20 x 40 mesh (label slow). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/path.h"
#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

static csub_context *ctx;

typedef struct fe_user { csub_fe_model *fe; } fe_user;
static int fe_force(void *u, const csub_real *z, csub_real *f)
{
  return csub_fe_internal_force(((fe_user *)u)->fe, z, f) ? CSUB_ERECOVERABLE : 0;
}
static int fe_tangent(void *u, const csub_real *z, csub_sparse *K)
{
  return csub_fe_tangent(((fe_user *)u)->fe, z, K) ? CSUB_ERECOVERABLE : 0;
}

typedef struct track {
  int have;
  csub_real lambda;
  csub_index n;
  csub_real *zc;      /* state at the first limit point (if non-NULL) */
  csub_real *zhalf;   /* first state with λ >= half (if non-NULL) */
  csub_real half, lc; /* λ thresholds: half, and λ_C for the crossing */
  csub_real *zcross;  /* first state with λ >= lc (if non-NULL) */
  int have_half, have_cross;
} track;
static int on_point(void *u, const csub_path_point *pt)
{
  track *t = u;
  if (t->zhalf && !t->have_half && pt->lambda >= t->half) {
    memcpy(t->zhalf, pt->z, (size_t)t->n * sizeof *pt->z);
    t->have_half = 1;
  }
  if (t->zcross && !t->have_cross && t->lc > 0 && pt->lambda >= t->lc) {
    memcpy(t->zcross, pt->z, (size_t)t->n * sizeof *pt->z);
    t->have_cross = 1;
  }
  if (pt->type == CSUB_PATH_LIMIT_MAX && !t->have) {
    t->have = 1;
    t->lambda = pt->lambda;
    if (t->zc) memcpy(t->zc, pt->z, (size_t)t->n * sizeof *pt->z);
    return 1;
  }
  return 0;
}

/* First limit load of f(z) = λ p; 0 if none below lambda_max. */
static double limit_load(const csub_path_problem *pb, double step0, double lambda_max, track *t)
{
  t->n = pb->n;
  csub_path_options o = {.step0 = step0, .dlambda_max = step0, .max_points = 300,
                         .lambda_max = lambda_max, .no_bifurcation_detection = 1,
                         .inertia_max_n = -1, .point_cb = on_point, .point_user = t};
  csub_path *P = NULL;
  csub_real *z0 = calloc((size_t)pb->n, sizeof *z0);
  CHECK_OK(csub_path_create(ctx, pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  csub_path_free(&P);
  free(z0);
  return t->have ? t->lambda : 0;
}

/* Reduced path of red under sign·p̄; *cross_err: ‖q(λ_C) − q_C‖/‖q_C‖ of the first reduced
 * point with λ >= λ_C (NAN if none; qc NULL: not computed). */
static double reduced_limit(const csub_reduced *red, double sign, double step0, double lmax,
                            double lc, const csub_real *qc, double *cross_err)
{
  const int n = csub_reduced_size(red);
  csub_reduced_path *rp = NULL;
  csub_path_problem pb;
  CHECK_OK(csub_reduced_path_create(ctx, red, &rp, &pb));
  if (!rp) return 0;
  const int m = (int)pb.n, nf = n - m;
  csub_real *load = malloc((size_t)m * sizeof *load), *zx = malloc((size_t)m * sizeof *zx);
  for (int i = 0; i < m; i++) load[i] = sign * pb.load[i];
  pb.load = load;
  track t = {.zcross = zx, .lc = lc};
  double l = limit_load(&pb, step0, lmax, &t);
  if (cross_err) {
    *cross_err = NAN;
    if (qc && t.have_cross) {
      double d = 0, s = 0;
      for (int i = 0; i < m; i++)
        d += (zx[i] - qc[nf + i]) * (zx[i] - qc[nf + i]), s += qc[nf + i] * qc[nf + i];
      *cross_err = sqrt(d / s);
    }
  }
  csub_reduced_path_free(&rp);
  free(load), free(zx);
  return l;
}

/* Diagnostics of a reduced model at the full model's limit state C: projection errors,
 * reduced equilibrium residual and the extreme eigenvalues of the reduced tangent. */
static void at_state_c(const char *name, const csub_reduced *red, csub_fe_model *fe,
                       const csub_real *zc, const csub_real *zh, double lc, csub_real *qc,
                       double *resid)
{
  const int n = csub_reduced_size(red);
  double eh = NAN, ec = NAN, em = NAN;
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zh, CSUB_NORM_ENERGY, NULL, &eh));
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zc, CSUB_NORM_ENERGY, NULL, &ec));
  CHECK_OK(csub_reduced_projection_error(ctx, red, fe, zc, CSUB_NORM_MASS, qc, &em));
  csub_real *f = malloc((size_t)n * sizeof *f), *K = malloc((size_t)n * n * sizeof *K);
  csub_real *w = malloc((size_t)csub_reduced_work_size(red) * sizeof *w);
  csub_real *ev = malloc((size_t)n * sizeof *ev);
  CHECK_OK(csub_reduced_force_tangent(red, qc, f, K, w));
  const csub_real *pr = csub_reduced_load_vector(red);
  double r = 0, sc = 0;
  for (int i = 0; i < n; i++) r += pow(f[i] - lc * pr[i], 2), sc += pow(lc * pr[i], 2);
  *resid = sqrt(r / sc);
  /* eigenvalues of the tangent without the (strain-free, q_frame = 0) frame block */
  const int nf = csub_reduced_n_frame(red), m = n - nf;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) K[i + m * j] = K[(nf + i) + (size_t)n * (nf + j)];
  LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', m, K, m, ev);
  int nneg = 0;
  for (int i = 0; i < m; i++) nneg += ev[i] < 0;
  printf("test_reduce_path: %s at C: projection error (energy) %.3g at 0.5 lambda_C, %.3g at C "
         "(mass %.3g); residual |f(q_C) - lambda_C p|/|lambda_C p| = %.3g; tangent eig min "
         "%.4g, max %.4g, negative %d of %d\n", name, eh, ec, em, *resid, ev[0], ev[m - 1],
         nneg, m);
  free(f), free(K), free(w), free(ev);
}

int main(int argc, char **argv)
{
  csub_context_create(&ctx);
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  const int heavy = argc > 1 && strcmp(argv[1], "heavy") == 0;
  const int nc = heavy ? 20 : 8, na = heavy ? 40 : 12;
  const double L = heavy ? 2.0 : 0.6;
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, nc, na, 1, L, 1, 1.0, 0, &fe, pts));
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_index nnz;
  const csub_index *cp, *ri;
  csub_fe_pattern(fe, &nnz, &cp, &ri);
  csub_sparse *pat = NULL;
  CHECK_OK(csub_sparse_create_csc(ctx, N, N, cp, ri, NULL, &pat));
  csub_real *p = malloc((size_t)N * sizeof *p), *pm = malloc((size_t)N * sizeof *pm);
  unsigned char *mask = calloc((size_t)N, 1);
  csub_fe_load_vector(fe, p);
  csub_fe_counts cnt;
  csub_fe_counts_get(fe, &cnt);
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64 && csub_fe_stress_index(fe, e, k) >= 0; k++)
      mask[csub_fe_stress_index(fe, e, k)] = 1;
  for (csub_index i = 0; i < N; i++) pm[i] = -p[i];
  fe_user fu = {fe};
  csub_path_problem pb = {.n = N, .force = fe_force, .tangent = fe_tangent, .pattern = pat,
                          .load = p, .n_stress = cnt.stress, .stress_mask = mask, .user = &fu};
  /* Brazier's collapse moment of the whole tube, 0.99 E R t²/sqrt(1-ν²), as the scale */
  const double Pb = 0.5 * 0.99 * TUBE_E * TUBE_R * TUBE_T * TUBE_T / sqrt(1 - TUBE_NU * TUBE_NU) / L;
  double lf[2];
  csub_real *zc = malloc((size_t)N * sizeof *zc), *zh = malloc((size_t)N * sizeof *zh);
  track tf = {.zc = zc, .zhalf = zh, .half = 1e30};
  /* first pass for λ_C, second (−P, the mirror image) also records the half-load state */
  lf[0] = limit_load(&pb, 0.1 * Pb, 4 * Pb, &tf);
  pb.load = pm;
  track tm = {.zc = zc, .zhalf = zh, .half = 0.5 * lf[0]};
  lf[1] = limit_load(&pb, 0.1 * Pb, 4 * Pb, &tm);
  printf("test_reduce_path: full model (N = %lld): limit loads +P %.5g N, -P %.5g N "
         "(Brazier half-tube scale %.5g N)\n", (long long)N, lf[0], lf[1], Pb);
  CHECK(lf[0] > 0 && lf[1] > 0);
  CHECK_CLOSE(lf[1], lf[0], 1e-6, 0); /* mirror symmetry y -> -y of the half tube */

  static const char *const sname[3] = {"condensed", "tied", "split"};
  const csub_reduce_stress kinds[3] = {CSUB_STRESS_CONDENSED, CSUB_STRESS_TIED, CSUB_STRESS_SPLIT};
  for (int f = 0; f < 3; f++) {
    csub_reduce_options o1 = {.natural_modes = 14, .stress = kinds[f]};
    csub_reduce_options o2 = {.natural_modes = 10, .static_modes = 4, .stress = kinds[f]};
    csub_reduced *m1 = NULL, *m2 = NULL;
    csub_reduce_stats s2;
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o1, &m1, NULL));
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o2, &m2, &s2));
    if (m1 && m2) {
      if (f == 0) {
        printf("test_reduce_path: model 2 static states: lambda_C = %.5g, %.5g, w_C = %.4g, "
               "%.4g m\n", s2.lambda_c[0], s2.lambda_c[1], s2.deflection_c[0],
               s2.deflection_c[1]);
        CHECK_CLOSE(s2.lambda_c[0], lf[0], 1e-3, 0); /* same path, same limit point */
        CHECK_CLOSE(-s2.lambda_c[1], lf[1], 1e-3, 0);
      }
      const int n2 = csub_reduced_size(m2);
      csub_real *qc = malloc((size_t)n2 * sizeof *qc), *qc1 = malloc((size_t)csub_reduced_size(m1) * sizeof *qc1);
      double res2 = 1, res1 = 1, cross = NAN;
      char nm[64];
      snprintf(nm, sizeof nm, "%s model 2 (n = %d)", sname[f], n2);
      at_state_c(nm, m2, fe, zc, zh, -lf[1], qc, &res2);
      snprintf(nm, sizeof nm, "%s model 1 (n = %d)", sname[f], csub_reduced_size(m1));
      at_state_c(nm, m1, fe, zc, zh, -lf[1], qc1, &res1);
      /* C (of the -P path) is in model 2's span: an exact equilibrium there (TIED and
       * CONDENSED; SPLIT separates its stress part from the displacement amplitude) */
      if (kinds[f] != CSUB_STRESS_SPLIT) CHECK(res2 < 1e-6);
      double l2 = reduced_limit(m2, -1.0, 0.1 * Pb, 4 * Pb, lf[1], qc, &cross);
      double l1 = reduced_limit(m1, -1.0, 0.1 * Pb, 4 * Pb, 0, NULL, NULL);
      printf("test_reduce_path: %s: limit load full %.5g N, model 2 %s%.5g N (%+.2f %%; reduced "
             "state at lambda_C vs q_C %.3g), model 1 %s%.5g N (%+.1f %%)\n", sname[f], lf[1],
             l2 > 0 ? "" : "none below ", l2 > 0 ? l2 : 4 * Pb,
             100 * ((l2 > 0 ? l2 : 4 * Pb) / lf[1] - 1), cross, l1 > 0 ? "" : "none below ",
             l1 > 0 ? l1 : 4 * Pb, 100 * ((l1 > 0 ? l1 : 4 * Pb) / lf[1] - 1));
      if (kinds[f] == CSUB_STRESS_CONDENSED && heavy) {
        CHECK(l2 > 0);
        CHECK_CLOSE(l2, lf[1], 0.03, 0);
        CHECK(l1 == 0 || l1 > 1.03 * lf[1]); /* model 1 is too stiff */
      }
      if (kinds[f] == CSUB_STRESS_CONDENSED) { /* Rayleigh–Ritz: never softer than full */
        CHECK(l2 == 0 || l2 >= lf[1] * (1 - 1e-3));
        CHECK(l1 == 0 || l1 >= lf[1] * (1 - 1e-3));
      }
      if (kinds[f] == CSUB_STRESS_TIED) CHECK(l2 > 0 && l2 < lf[1]); /* tied: too soft */
      free(qc), free(qc1);
    }
    csub_reduced_free(&m1);
    csub_reduced_free(&m2);
  }
  free(zc), free(zh);
  csub_sparse_free(&pat);
  free(p), free(pm), free(mask);
  csub_fe_model_free(&fe);
  if (csub_context_last_status(ctx)) fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_path");
}
