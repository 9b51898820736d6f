/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_reduced_transform: a reduced substructure in new coordinates q = E Φ q' (leading
 * columns dropped, Φ applied) against two references it does not use: the fe model itself
 * (TIED: force, tangent, energy and mass of Ψ' = Ψ_e Φ), and the untransformed object
 * evaluated at E Φ q' and projected by hand (CONDENSED, SPLIT). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

static csub_context *ctx;

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

static double max_abs(const csub_real *x, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(x[i]));
  return m;
}

static double max_diff(const csub_real *x, const csub_real *y, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(x[i] - y[i]));
  return m;
}

/* Y (a × c) = Xᵀ B, X b × a, B b × c (column-major) */
static void mat_tn(int b, int a, int c, const csub_real *X, const csub_real *B, csub_real *Y)
{
  for (int j = 0; j < c; j++)
    for (int i = 0; i < a; i++) {
      double s = 0;
      for (int k = 0; k < b; k++) s += X[k + (size_t)b * i] * B[k + (size_t)b * j];
      Y[i + (size_t)a * j] = s;
    }
}

/* One formulation: n0 random columns, the first `first` dropped, Φ random (n × k). */
static void check_formulation(csub_fe_model *fe, csub_reduce_stress stress, const char *name)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  const int n0 = 14, first = 3, n = n0 - first, k = 8;
  unsigned seed = 17 + (unsigned)stress;
  csub_real *psi = malloc((size_t)N * n0 * sizeof *psi);
  csub_real *Phi = malloc((size_t)n * k * sizeof *Phi);
  for (csub_index e = 0; e < N * n0; e++) psi[e] = urand(&seed);
  for (int e = 0; e < n * k; e++) Phi[e] = urand(&seed);
  csub_reduced *red = NULL, *rt = NULL, *rid = NULL;
  CHECK_OK(csub_reduced_create(ctx, fe, n0, psi, NULL, first, stress, &red));
  if (red == NULL) goto out0;
  CHECK_OK(csub_reduced_transform(ctx, red, first, k, Phi, &rt));
  CHECK_OK(csub_reduced_transform(ctx, red, first, 0, NULL, &rid));
  if (!rt || !rid) goto out0;
  CHECK(csub_reduced_size(rt) == k && csub_reduced_n_frame(rt) == 0);
  CHECK(csub_reduced_size(rid) == n && csub_reduced_stress_kind(rt) == stress);
  CHECK(csub_reduced_mode(rid, 0)->kind == csub_reduced_mode(red, first)->kind);

  /* q' and q = E Φ q' */
  csub_real *qp = malloc((size_t)k * sizeof *qp), *q = calloc((size_t)n0, sizeof *q);
  for (int a = 0; a < k; a++) qp[a] = 0.01 * urand(&seed);
  for (int i = 0; i < n; i++)
    for (int a = 0; a < k; a++) q[first + i] += Phi[i + (size_t)n * a] * qp[a];
  size_t w0 = (size_t)csub_reduced_work_size(red), w1 = (size_t)csub_reduced_work_size(rt);
  csub_real *work = malloc((w0 > w1 ? w0 : w1) * sizeof *work);
  csub_real *f0 = malloc((size_t)n0 * sizeof *f0), *K0 = malloc((size_t)n0 * n0 * sizeof *K0);
  csub_real *ft = malloc((size_t)k * sizeof *ft), *Kt = malloc((size_t)k * k * sizeof *Kt);
  csub_real *fo = malloc((size_t)k * sizeof *fo), *ref = malloc((size_t)n * n * sizeof *ref);
  csub_real *fref = malloc((size_t)k * sizeof *fref), *Kref = malloc((size_t)k * k * sizeof *Kref);
  CHECK_OK(csub_reduced_force_tangent(red, q, f0, K0, work));
  CHECK_OK(csub_reduced_force_tangent(rt, qp, ft, Kt, work));
  CHECK_OK(csub_reduced_force(rt, qp, fo, work)); /* the force-only path (pair forms) */
  double W0 = 0, Wt = 0;
  CHECK_OK(csub_reduced_energy(red, q, &W0, work));
  CHECK_OK(csub_reduced_energy(rt, qp, &Wt, work));
  /* reference force Φᵀ f_e and tangent Φᵀ K_ee Φ of the untransformed object */
  mat_tn(n, k, 1, Phi, f0 + first, fref);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) ref[i + (size_t)n * j] = K0[first + i + (size_t)n0 * (first + j)];
  csub_real *tmp = malloc((size_t)n * k * sizeof *tmp);
  for (int a = 0; a < k; a++) /* tmp = K_ee Φ */
    for (int i = 0; i < n; i++) {
      double s = 0;
      for (int j = 0; j < n; j++) s += ref[i + (size_t)n * j] * Phi[j + (size_t)n * a];
      tmp[i + (size_t)n * a] = s;
    }
  mat_tn(n, k, k, Phi, tmp, Kref);
  double ef = max_diff(ft, fref, (size_t)k) / max_abs(fref, (size_t)k);
  double eo = max_diff(fo, fref, (size_t)k) / max_abs(fref, (size_t)k);
  double eK = max_diff(Kt, Kref, (size_t)k * k) / max_abs(Kref, (size_t)k * k);
  printf("test_reduce_transform: %s: energy %.12g vs %.12g, force %.2g, force-only %.2g, "
         "tangent %.2g (relative)\n",
         name, Wt, W0, ef, eo, eK);
  CHECK_CLOSE(Wt, W0, 1e-11, 0);
  CHECK(ef <= 1e-11 && eo <= 1e-11 && eK <= 1e-11);

  /* identity transform: the restricted block, to round-off */
  csub_real *fi = malloc((size_t)n * sizeof *fi), *qi = q + first;
  CHECK_OK(csub_reduced_force(rid, qi, fi, work));
  double ei = max_diff(fi, f0 + first, (size_t)n) / max_abs(f0 + first, (size_t)n);
  CHECK(ei <= 1e-12);

  /* mass, load, couplings and Ψ' = Ψ_e Φ (the stored columns: CONDENSED and SPLIT give
   * them the linear stresses) */
  const csub_real *psis = csub_reduced_basis(red);
  csub_real *psit = malloc((size_t)N * k * sizeof *psit);
  for (int a = 0; a < k; a++)
    for (csub_index r = 0; r < N; r++) {
      double s = 0;
      for (int i = 0; i < n; i++) s += psis[r + N * (first + i)] * Phi[i + (size_t)n * a];
      psit[r + N * a] = s;
    }
  double ep = max_diff(csub_reduced_basis(rt), psit, (size_t)N * k) / max_abs(psit, (size_t)N * k);
  const csub_real *C0 = NULL, *Ct = NULL;
  csub_reduced_rigid_coupling(red, &C0, NULL, NULL);
  csub_reduced_rigid_coupling(rt, &Ct, NULL, NULL);
  csub_real *Ce = malloc((size_t)n * 6 * sizeof *Ce), *Cref = malloc((size_t)k * 6 * sizeof *Cref);
  for (int c = 0; c < 6; c++)
    for (int i = 0; i < n; i++) Ce[i + (size_t)n * c] = C0[first + i + (size_t)n0 * c];
  mat_tn(n, k, 6, Phi, Ce, Cref);
  double eC = max_diff(Ct, Cref, (size_t)k * 6) / fmax(max_abs(Cref, (size_t)k * 6), 1e-300);
  mat_tn(n, k, 1, Phi, csub_reduced_load_vector(red) + first, fref);
  double eL = max_diff(csub_reduced_load_vector(rt), fref, (size_t)k) /
              fmax(max_abs(fref, (size_t)k), 1e-300);
  CHECK(ep <= 1e-13 && eC <= 1e-12 && eL <= 1e-12);

  /* against the fe model (independent of the reduced tensors): M̄' = Ψ'ᵀ M Ψ', and for TIED
   * the force Ψ'ᵀ f(Ψ'q'), the tangent Ψ'ᵀ K Ψ' and the energy W(Ψ'q') */
  csub_sparse *M = NULL;
  CHECK_OK(csub_fe_matrix_create(fe, &M));
  CHECK_OK(csub_fe_mass(fe, M));
  csub_real *MP = malloc((size_t)N * k * sizeof *MP);
  for (int a = 0; a < k; a++) csub_sparse_matvec(M, psit + N * a, MP + N * a);
  mat_tn((int)N, k, k, psit, MP, Kref);
  double eM = max_diff(csub_reduced_mass(rt), Kref, (size_t)k * k) / max_abs(Kref, (size_t)k * k);
  printf("test_reduce_transform: %s: basis %.2g, couplings %.2g (of %.3g), load %.2g (of %.3g), "
         "mass vs fe %.2g\n",
         name, ep, eC, max_abs(Cref, (size_t)k * 6), eL, max_abs(fref, (size_t)k), eM);
  CHECK(eM <= 1e-12);
  if (stress == CSUB_STRESS_TIED) {
    csub_real *z = malloc((size_t)N * sizeof *z), *f = malloc((size_t)N * sizeof *f);
    for (csub_index r = 0; r < N; r++) {
      double s = 0;
      for (int a = 0; a < k; a++) s += psit[r + N * a] * qp[a];
      z[r] = s;
    }
    CHECK_OK(csub_fe_internal_force(fe, z, f));
    mat_tn((int)N, k, 1, psit, f, fref);
    double Wfe = 0;
    CHECK_OK(csub_fe_energy(fe, z, &Wfe));
    csub_sparse *K = NULL;
    CHECK_OK(csub_fe_matrix_create(fe, &K));
    CHECK_OK(csub_fe_tangent(fe, z, K));
    for (int a = 0; a < k; a++) csub_sparse_matvec(K, psit + N * a, MP + N * a);
    mat_tn((int)N, k, k, psit, MP, Kref);
    double gf = max_diff(ft, fref, (size_t)k) / max_abs(fref, (size_t)k);
    double gK = max_diff(Kt, Kref, (size_t)k * k) / max_abs(Kref, (size_t)k * k);
    printf("test_reduce_transform: tied vs fe model: energy %.12g vs %.12g, force %.2g, "
           "tangent %.2g\n",
           Wt, Wfe, gf, gK);
    CHECK_CLOSE(Wt, Wfe, 1e-10, 0);
    CHECK(gf <= 1e-10 && gK <= 1e-10);
    csub_sparse_free(&K);
    free(z), free(f);
  }
  csub_sparse_free(&M);
  free(MP), free(psit), free(Ce), free(Cref), free(fi), free(tmp);
  free(qp), free(q), free(work), free(f0), free(K0), free(ft), free(Kt), free(fo), free(ref);
  free(fref), free(Kref);
out0:
  csub_reduced_free(&rt);
  csub_reduced_free(&rid);
  csub_reduced_free(&red);
  free(psi), free(Phi);
}

static void bad_arguments(csub_fe_model *fe)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  const int n0 = 5;
  unsigned seed = 3;
  csub_real *psi = malloc((size_t)N * n0 * sizeof *psi), Phi[16] = {0};
  for (csub_index e = 0; e < N * n0; e++) psi[e] = urand(&seed);
  csub_reduced *red = NULL, *out = (csub_reduced *)psi;
  CHECK_OK(csub_reduced_create(ctx, fe, n0, psi, NULL, 0, CSUB_STRESS_TIED, &red));
  CHECK(csub_reduced_transform(ctx, red, 5, 0, NULL, &out) == CSUB_EINVAL && out == NULL);
  CHECK(csub_reduced_transform(ctx, red, -1, 0, NULL, &out) == CSUB_EINVAL);
  CHECK(csub_reduced_transform(ctx, red, 2, 4, Phi, &out) == CSUB_EINVAL); /* k > n − first */
  CHECK(csub_reduced_transform(ctx, red, 2, 0, Phi, &out) == CSUB_EINVAL);
  CHECK(csub_reduced_transform(ctx, NULL, 0, 0, NULL, &out) == CSUB_EINVAL);
  CHECK(csub_reduced_transform(ctx, red, 0, 0, NULL, NULL) == CSUB_EINVAL);
  csub_reduced_free(&red);
  free(psi);
}

int main(void)
{
  csub_context_create(&ctx);
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, 4, 4, 1, 0.3, 0, 50.0, 0, &fe, pts));
  if (fe) {
    check_formulation(fe, CSUB_STRESS_TIED, "tied");
    check_formulation(fe, CSUB_STRESS_CONDENSED, "condensed");
    check_formulation(fe, CSUB_STRESS_SPLIT, "split");
    bad_arguments(fe);
  }
  csub_fe_model_free(&fe);
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_transform");
}
