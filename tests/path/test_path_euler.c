/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Euler strut with the fe model (beam_mixed): bifurcation, stability count, post-buckling. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_sf_ellint.h>

#include "corosub/fe.h"
#include "corosub/path.h"
#include "fe/straight_beam.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Cantilever strut, clamped at x = 0, axial compressive tip force λ·1 N.
 * Euler: P_cr = π² E I / (4 L²) (weak axis I_z). Elastica of the cantilever with tip
 * rotation α (Timoshenko & Gere, Theory of Elastic Stability, §2.7):
 *   P / P_cr = (2 K(k) / π)²,  k = sin(α/2),  K the complete elliptic integral of the
 * first kind. The beam_mixed element is of moderate rotations (docs/beam.md): with the
 * axial force constant along the free strut, its bending equation is linear, so its
 * secondary path is flat, λ = λ_cr, neutral equilibrium (K singular along it). It
 * agrees with the elastica while (2K/π)² − 1 ≈ α²/8 stays small: 1 % at α ≈ 16°. */
enum { NEL = 20 };
static const double L = 1.0, E = 2.1e11, NU = 0.3, RHO = 7850, A = 1e-3, IZ = 1e-9, IY = 4e-9,
                    J = 2e-9;

typedef struct fe_user {
  csub_fe_model *m;
  csub_index tip_rz, tip_uy;
} fe_user;

static int fe_force(void *u, const double *z, double *f)
{
  return csub_fe_internal_force(((fe_user *)u)->m, z, f);
}

static int fe_tangent(void *u, const double *z, csub_sparse *K)
{
  return csub_fe_tangent_values(((fe_user *)u)->m, z, K->values);
}

static int fe_outputs(void *u, const double *z, double lambda, double *v)
{
  (void)lambda;
  const fe_user *fu = u;
  v[0] = z[fu->tip_rz];
  v[1] = z[fu->tip_uy];
  return 0;
}

typedef struct track {
  int n_before, n_after, bad_count;
  double lam_bif;
  int n_secondary;
  double max_alpha, err_flat, err_elastica_15, dev_30;
  double pcr;
} track;

static double elastica_ratio(double alpha)
{
  const double K = gsl_sf_ellint_Kcomp(sin(0.5 * alpha), GSL_PREC_DOUBLE);
  return pow(2 * K / M_PI, 2);
}

static int on_point(void *user, const csub_path_point *pt)
{
  track *tr = user;
  if (pt->branch == 0) {
    if (pt->type == CSUB_PATH_BIFURCATION) return 0;
    if (pt->n_unstable < 0) tr->bad_count++;
    if (pt->lambda < 0.999 * tr->pcr) {
      tr->n_before++;
      if (pt->n_unstable != 0) tr->bad_count++;
    } else if (pt->lambda > 1.001 * tr->pcr) {
      tr->n_after++;
      if (pt->n_unstable != 1) tr->bad_count++;
    }
    return 0;
  }
  const double alpha = fabs(pt->outputs[0]);
  tr->n_secondary++;
  tr->max_alpha = fmax(tr->max_alpha, alpha);
  if (tr->lam_bif > 0) tr->err_flat = fmax(tr->err_flat, fabs(pt->lambda / tr->lam_bif - 1));
  const double dev = pt->lambda / (tr->pcr * elastica_ratio(alpha)) - 1;
  if (alpha <= 15 * M_PI / 180) tr->err_elastica_15 = fmax(tr->err_elastica_15, fabs(dev));
  if (alpha <= 30 * M_PI / 180) tr->dev_30 = dev;
  return 0;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  if (getenv("CSUB_TEST_VERBOSE")) csub_context_set_verbosity(ctx, 2);
  csub_fe_section s = {.young = E,
                       .poisson = NU,
                       .density = RHO,
                       .area = A,
                       .iy = IY,
                       .iz = IZ,
                       .torsion_j = J,
                       .orientation = {0, 1, 0}};
  csub_fe_model *m = NULL;
  CHECK_OK(fixture_straight_beam(ctx, NEL, L, &s, &m));
  const csub_index root = 0;
  CHECK_OK(csub_fe_clamp(m, &root, 1, CSUB_FE_ALL));
  const csub_real P1[6] = {-1.0, 0, 0, 0, 0, 0};
  CHECK_OK(csub_fe_add_nodal_load(m, NEL, P1));
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  csub_fe_counts cnt;
  CHECK_OK(csub_fe_counts_get(m, &cnt));

  csub_index nnz;
  const csub_index *cp, *ri;
  CHECK_OK(csub_fe_pattern(m, &nnz, &cp, &ri));
  csub_sparse *pat = NULL;
  CHECK_OK(csub_sparse_create_csc(ctx, n, n, cp, ri, NULL, &pat));
  double *p = calloc((size_t)n, sizeof *p), *z0 = calloc((size_t)n, sizeof *z0);
  unsigned char *mask = calloc((size_t)n, 1);
  CHECK_OK(csub_fe_load_vector(m, p));
  for (csub_index e = 0; e < NEL; e++) mask[csub_fe_stress_index(m, e, 0)] = 1;
  fe_user fu = {
      .m = m, .tip_rz = csub_fe_dof_index(m, NEL, 5), .tip_uy = csub_fe_dof_index(m, NEL, 1)};
  const char *names[2] = {"tip_rz_rad", "tip_uy_m"};
  csub_path_problem pb = {.n = n,
                          .force = fe_force,
                          .tangent = fe_tangent,
                          .pattern = pat,
                          .load = p,
                          .n_stress = cnt.stress,
                          .stress_mask = mask,
                          .n_outputs = 2,
                          .output_names = names,
                          .outputs = fe_outputs,
                          .user = &fu};
  const double pcr = M_PI * M_PI * E * IZ / (4 * L * L);
  track tr = {.pcr = pcr};
  csub_path_options o = {.step0 = 40.0,
                         .dlambda_max = 60.0,
                         .ds_max = 0.05,
                         .ds_switch = 0.01,
                         .max_points = 400,
                         .lambda_max = 1.6 * pcr,
                         .point_cb = on_point,
                         .point_user = &tr};
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));

  /* 1. the trivial path through the bifurcation up to 1.6 P_cr: one unstable direction
   *    after it (n_neg(K) − n_stress, the saddle point of the mixed form removed) */
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_LAMBDA_BOUND);
  CHECK(r.n_bifurcation == 1);
  const double lam_bif = r.bifurcation_points[0].lambda;
  CHECK_CLOSE(lam_bif, pcr, 5e-3, 0);
  double buck[1];
  CHECK_OK(csub_fe_buckle(m, 1, buck, NULL));
  CHECK_CLOSE(lam_bif, buck[0], 1e-7, 0); /* same discrete problem, found as det K = 0 */
  CHECK(tr.n_before > 0 && tr.n_after > 0 && tr.bad_count == 0);
  printf("test_path_euler: lambda_bif = %.10g, fe_buckle = %.10g, pi^2EI/4L^2 = %.10g "
         "(rel %.2e), points = %ld, newton = %ld\n",
         lam_bif, buck[0], pcr, lam_bif / pcr - 1, r.n_points, r.newton_iters);

  /* 2. again, switching at the bifurcation onto the buckled branch; detection off there
   *    (the branch is neutral: det K and dλ/ds are zero up to round-off) */
  csub_path_options o2 = o;
  o2.lambda_max = 0;
  o2.max_points = 40;
  CHECK_OK(csub_path_set_options(P, &o2));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_stop st = CSUB_PATH_RUNNING;
  while (st == CSUB_PATH_RUNNING) {
    csub_path_get_result(P, &r);
    if (r.n_bifurcation > 0) break;
    CHECK_OK(csub_path_step(P, &st));
  }
  CHECK(r.n_bifurcation == 1);
  tr.lam_bif = r.bifurcation_points[0].lambda;
  CHECK_OK(csub_path_switch_branch(P, +1));
  o2.no_bifurcation_detection = o2.no_limit_detection = 1;
  o2.monitor_dof = fu.tip_rz;
  o2.max_deflection = 0.6;
  o2.max_points = 200;
  CHECK_OK(csub_path_set_options(P, &o2));
  CHECK_OK(csub_path_run(P, &r));
  CHECK(r.stop == CSUB_PATH_DEFLECTION);
  CHECK(tr.n_secondary > 5 && tr.max_alpha >= 0.6);
  CHECK(tr.err_flat < 1e-6);        /* moderate rotations: neutral branch */
  CHECK(tr.err_elastica_15 < 1e-2); /* elastica within 1 % up to 15° */
  printf("test_path_euler: secondary points = %d, max |lambda/lambda_bif - 1| = %.2e, "
         "elastica deviation <= 15 deg: %.2e, at 30 deg: %.3e (alpha^2/8 = %.3e)\n",
         tr.n_secondary, tr.err_flat, tr.err_elastica_15, tr.dev_30, pow(M_PI / 6, 2) / 8);
  csub_path_free(&P);
  csub_sparse_free(&pat);
  free(p);
  free(z0);
  free(mask);
  csub_fe_model_free(&m);
  csub_context_free(&ctx);
  return csub_test_summary("test_path_euler");
}
