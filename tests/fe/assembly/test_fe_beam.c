/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Beam models through the fe assembly: cantilever frequencies (Thomson), Euler buckling,
 * free-free rigid modes, force/tangent vs finite differences with a rigid section. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "fe/straight_beam.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { NEL = 20 };
static const double L = 1.0, E = 2.1e11, NU = 0.3, RHO = 7850, A = 1e-3, IZ = 1e-9, IY = 4e-9,
                    J = 2e-9;

static csub_fe_model *make_beam(csub_context *ctx, int clamp_root)
{
  csub_fe_section s = {.young = E,
                       .poisson = NU,
                       .density = RHO,
                       .area = A,
                       .iy = IY,
                       .iz = IZ,
                       .torsion_j = J,
                       .orientation = {0, 1, 0}};
  csub_fe_model *m = NULL;
  if (fixture_straight_beam(ctx, NEL, L, &s, &m)) return NULL;
  if (clamp_root) {
    csub_index root = 0;
    csub_fe_clamp(m, &root, 1, CSUB_FE_ALL);
  }
  return m;
}

/* Thomson, Theory of Vibration, App. D.3: clamped-free beta_n L = 1.8751, 4.6941, 7.8548. */
static void cantilever_frequencies(csub_context *ctx)
{
  csub_fe_model *m = make_beam(ctx, 1);
  CHECK(m != NULL);
  CHECK_OK(csub_fe_model_finalize(m));
  csub_fe_counts c;
  CHECK_OK(csub_fe_counts_get(m, &c));
  CHECK(c.total == 6 * NEL + NEL);
  CHECK(c.eliminated == 6 && c.stress == NEL);
  double f[5];
  CHECK_OK(csub_fe_modes(m, 5, 0.0, f, NULL));
  const double bl[3] = {1.8751, 4.6941, 7.8548};
  double fz[3], fy[3];
  for (int i = 0; i < 3; i++) {
    fz[i] = bl[i] * bl[i] * sqrt(E * IZ / (RHO * A * pow(L, 4))) / (2 * M_PI); /* x-y plane */
    fy[i] = bl[i] * bl[i] * sqrt(E * IY / (RHO * A * pow(L, 4))) / (2 * M_PI); /* x-z plane */
  }
  /* sorted analytic: fz1, fy1 (= 2 fz1), fz2, fy2, fz3 */
  const double want[5] = {fz[0], fy[0], fz[1], fy[1], fz[2]};
  for (int i = 0; i < 5; i++) CHECK_CLOSE(f[i], want[i], 2e-3, 0);
  printf("test_fe_beam: cantilever f1 = %.6g Hz (Thomson %.6g)\n", f[0], want[0]);
  csub_fe_model_free(&m);
  CHECK(m == NULL);
}

/* Euler: cantilever under an axial tip force, P_cr = pi^2 E I / (4 L^2) (weak axis I_z). */
static void euler_buckling(csub_context *ctx)
{
  csub_fe_model *m = make_beam(ctx, 1);
  csub_real P[6] = {-1.0, 0, 0, 0, 0, 0};
  CHECK_OK(csub_fe_add_nodal_load(m, NEL, P));
  CHECK_OK(csub_fe_model_finalize(m));
  double lam[3];
  CHECK_OK(csub_fe_buckle(m, 3, lam, NULL));
  const double pcr = M_PI * M_PI * E * IZ / (4 * L * L);
  CHECK_CLOSE(lam[0], pcr, 2e-3, 0);
  CHECK_CLOSE(lam[1], 4 * pcr, 2e-3, 0); /* strong axis, I_y = 4 I_z */
  CHECK_CLOSE(lam[2], 9 * pcr, 5e-3, 0); /* second mode of the weak axis: (3 pi / 2L)^2 */
  printf("test_fe_beam: euler lambda1 = %.6g (analytic %.6g)\n", lam[0], pcr);
  csub_fe_model_free(&m);
}

/* A free body has exactly six zero-frequency modes; the seventh is the first bending mode
 * of the free-free beam (beta L = 4.7300, Thomson App. D.3). */
static void free_modes(csub_context *ctx)
{
  csub_fe_model *m = make_beam(ctx, 0);
  CHECK_OK(csub_fe_model_finalize(m));
  double f[7];
  CHECK_OK(csub_fe_modes(m, 7, -1.0, f, NULL));
  const double f1 = 4.73 * 4.73 * sqrt(E * IZ / (RHO * A * pow(L, 4))) / (2 * M_PI);
  for (int i = 0; i < 6; i++) CHECK(fabs(f[i]) < 1e-4 * f1);
  CHECK_CLOSE(f[6], f1, 2e-3, 0);
  csub_fe_model_free(&m);
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

/* Assembled force = gradient of the assembled energy, tangent = Jacobian of the force
 * (central differences), with a rigid section at an offset reference point and a clamp. */
static void finite_differences(csub_context *ctx)
{
  csub_fe_model *m = make_beam(ctx, 1);
  csub_index tip[2] = {NEL - 1, NEL}, ref = -1;
  csub_real Xr[3] = {L + 0.05, 0.02, -0.03};
  CHECK_OK(csub_fe_add_rigid_section(m, tip, 2, Xr, &ref));
  CHECK(ref == NEL + 1);
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  csub_index nnz;
  const csub_index *cp, *ri;
  CHECK_OK(csub_fe_pattern(m, &nnz, &cp, &ri));
  double *z = malloc(n * sizeof *z), *f = malloc(n * sizeof *f), *fp = malloc(n * sizeof *fp),
         *fm = malloc(n * sizeof *fm), *K = NULL, *scale = malloc(n * sizeof *scale);
  unsigned seed = 7;
  for (csub_index p = 0; p < csub_fe_n_points(m); p++)
    for (int k = 0; k < 6; k++) {
      csub_index i = csub_fe_dof_index(m, p, k);
      if (i >= 0) scale[i] = 1e-2;
    }
  for (csub_index e = 0; e < NEL; e++) scale[csub_fe_stress_index(m, e, 0)] = 1e5;
  for (csub_index i = 0; i < n; i++) z[i] = scale[i] * urand(&seed);
  CHECK_OK(csub_fe_internal_force(m, z, f));
  csub_sparse *Ks = NULL;
  CHECK_OK(csub_fe_matrix_create(m, &Ks));
  CHECK_OK(csub_fe_tangent(m, z, Ks));
  K = Ks->values;
  double errf = 0, maxf = 0, errk = 0, maxk = 0;
  for (csub_index j = 0; j < n; j++) {
    const double h = 1e-5 * scale[j], zj = z[j];
    double Wp, Wm;
    z[j] = zj + h;
    csub_fe_energy(m, z, &Wp);
    csub_fe_internal_force(m, z, fp);
    z[j] = zj - h;
    csub_fe_energy(m, z, &Wm);
    csub_fe_internal_force(m, z, fm);
    z[j] = zj;
    double g = (Wp - Wm) / (2 * h);
    errf = fmax(errf, fabs(g - f[j]) * scale[j]);
    maxf = fmax(maxf, fabs(f[j]) * scale[j]);
    for (csub_index i = 0; i < n; i++) {
      double kij = 0;
      for (csub_index q = cp[j]; q < cp[j + 1]; q++)
        if (ri[q] == i) kij = K[q];
      double d = (fp[i] - fm[i]) / (2 * h);
      errk = fmax(errk, fabs(d - kij) * scale[i] * scale[j]);
      maxk = fmax(maxk, fabs(kij) * scale[i] * scale[j]);
    }
  }
  printf("test_fe_beam: fd force err = %.3g of %.3g, tangent err = %.3g of %.3g\n", errf, maxf,
         errk, maxk);
  CHECK(errf < 1e-6 * maxf);
  CHECK(errk < 1e-6 * maxk);
  /* slave node values follow the reference node: u_i = u_r + θ_r × (X_i − X_r) */
  csub_real th[3], ur[3];
  for (int k = 0; k < 3; k++) {
    ur[k] = csub_fe_point_value(m, z, ref, k);
    th[k] = csub_fe_point_value(m, z, ref, 3 + k);
  }
  double d[3] = {L - Xr[0], 0 - Xr[1], 0 - Xr[2]};
  double want = ur[1] + (th[2] * d[0] - th[0] * d[2]);
  CHECK_CLOSE(csub_fe_point_value(m, z, NEL, 1), want, 1e-12, 1e-15);
  csub_sparse_free(&Ks);
  free(z);
  free(f);
  free(fp);
  free(fm);
  free(scale);
  csub_fe_model_free(&m);
}

int main(void)
{
  csub_context *ctx = NULL;
  csub_context_create(&ctx);
  cantilever_frequencies(ctx);
  euler_buckling(ctx);
  free_modes(ctx);
  finite_differences(ctx);
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_beam");
}
