/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reduced operators of a basis Ψ: Ā_lin = ΨᵀA_linΨ and the constant cubic tensor
 * T_ijk = ψ_iᵀA1(ψ_j)ψ_k (seed Eq. 21), M̄ = ΨᵀMΨ (Eq. 23), Ψᵀp and the
 * rigid-body coupling integrals ΨᵀMΓ of the frame's rigid fields Γ. */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

int red_rigid_field(const csub_fe_model *fe, const csub_real X0[3], int k, csub_real *z)
{
  const csub_index N = csub_fe_n_unknowns(fe), np = csub_fe_n_points(fe);
  memset(z, 0, (size_t)N * sizeof *z);
  int ok = 1;
  for (csub_index p = 0; p < np; p++) {
    csub_real X[3], v[6] = {0};
    csub_fe_point_coords(fe, p, X);
    if (k < 3) {
      v[k] = 1;
    } else { /* u = e_a × (X − X0), θ = e_a (linearized rotation) */
      int a = k - 3, b = (a + 1) % 3, c = (a + 2) % 3;
      csub_real d[3] = {X[0] - X0[0], X[1] - X0[1], X[2] - X0[2]};
      v[c] = d[b];
      v[b] = -d[c];
      v[k] = 1;
    }
    for (int dof = 0; dof < 6; dof++) {
      csub_index i = csub_fe_dof_index(fe, p, dof);
      if (i >= 0)
        z[i] = v[dof];
      else if (i == CSUB_FE_ELIMINATED && fabs(v[dof]) > 1e-12)
        ok = 0;
    }
  }
  return ok;
}

/* Largest relative asymmetry of T under the index swaps (i,k) and (i,j). */
static double asymmetry(const csub_real *T, int n)
{
  double tmax = 0, dmax = 0;
  size_t nn = (size_t)n * n;
  for (size_t m = 0; m < nn * n; m++) tmax = fmax(tmax, fabs(T[m]));
  for (int j = 0; j < n; j++)
    for (int k = 0; k < n; k++)
      for (int i = 0; i < n; i++) {
        double t = T[i + (size_t)n * k + nn * j];
        dmax = fmax(dmax, fabs(t - T[k + (size_t)n * i + nn * j]));
        dmax = fmax(dmax, fabs(t - T[j + (size_t)n * k + nn * i]));
      }
  return tmax > 0 ? dmax / tmax : 0;
}

int red_operators(csub_reduced *red, csub_fe_model *fe, const csub_real X0[3])
{
  csub_context *ctx = red->ctx;
  const csub_index N = red->N;
  const int n = red->n;
  csub_sparse *A = NULL, *M = NULL, *A1 = NULL;
  csub_real *Y = malloc((size_t)N * (size_t)(n > 6 ? n : 6) * sizeof *Y);
  csub_real *G = malloc((size_t)N * 6 * sizeof *G);
  csub_real *p = malloc((size_t)N * sizeof *p);
  int rc = CSUB_ENOMEM;
  if (!Y || !G || !p) goto done;
  if ((rc = csub_fe_matrix_create(fe, &A)) || (rc = csub_fe_matrix_create(fe, &M)) ||
      (rc = csub_fe_matrix_create(fe, &A1)))
    goto done;
  if ((rc = csub_fe_linear_matrix(fe, A)) || (rc = csub_fe_mass(fe, M))) goto done;
  const csub_real *psi = red->psi;
  red->n_points = csub_fe_n_points(fe);
  red->n_elements = csub_fe_n_elements(fe);
  /* Ā_lin, M̄ */
  for (int k = 0; k < n; k++) csub_sparse_matvec(A, psi + (size_t)N * k, Y + (size_t)N * k);
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, n, n, (int)N, 1.0, psi, (int)N, Y, (int)N,
              0.0, red->alin, n);
  for (int k = 0; k < n; k++) csub_sparse_matvec(M, psi + (size_t)N * k, Y + (size_t)N * k);
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, n, n, (int)N, 1.0, psi, (int)N, Y, (int)N,
              0.0, red->mass, n);
  /* T: slab j = Ψᵀ A1(ψ_j) Ψ */
  size_t nn = (size_t)n * n;
  for (int j = 0; j < n; j++) {
    rc = csub_fe_cubic_matrix(fe, psi + (size_t)N * j, A1);
    if (rc) {
      CSUB_ERROR(ctx, rc, "reduce: A1 of mode %d", j);
      goto done;
    }
    for (int k = 0; k < n; k++) csub_sparse_matvec(A1, psi + (size_t)N * k, Y + (size_t)N * k);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, n, n, (int)N, 1.0, psi, (int)N, Y, (int)N,
                0.0, red->T + nn * j, n);
  }
  red->tensor_asymmetry = asymmetry(red->T, n);
  /* load */
  if ((rc = csub_fe_load_vector(fe, p))) goto done;
  cblas_dgemv(CblasColMajor, CblasTrans, (int)N, n, 1.0, psi, (int)N, p, 1, 0.0, red->load, 1);
  /* rigid couplings C = Ψᵀ M Γ, Γᵀ M Γ */
  for (int k = 0; k < 6; k++) {
    red->rigid_mask[k] = red_rigid_field(fe, X0, k, G + (size_t)N * k);
    if (!red->rigid_mask[k]) memset(G + (size_t)N * k, 0, (size_t)N * sizeof *G);
    csub_sparse_matvec(M, G + (size_t)N * k, Y + (size_t)N * k);
  }
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, n, 6, (int)N, 1.0, psi, (int)N, Y, (int)N,
              0.0, red->coupling, n);
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, 6, 6, (int)N, 1.0, G, (int)N, Y, (int)N, 0.0,
              red->rigid_mass, 6);
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: operator workspace");
  csub_sparse_free(&A);
  csub_sparse_free(&M);
  csub_sparse_free(&A1);
  free(Y);
  free(G);
  free(p);
  return rc;
}

int csub_reduced_create(csub_context *ctx, csub_fe_model *fe, int n, const csub_real *psi,
                        const csub_mode_info *info, int n_frame, csub_reduce_stress stress,
                        csub_reduced **out)
{
  csub_reduce_options o = {0};
  o.stress = stress;
  return csub_reduced_create_with(ctx, fe, n, psi, info, n_frame, &o, out);
}

int csub_reduced_create_with(csub_context *ctx, csub_fe_model *fe, int n, const csub_real *psi,
                             const csub_mode_info *info, int n_frame,
                             const csub_reduce_options *opts, csub_reduced **out)
{
  const csub_reduce_stress stress = opts ? opts->stress : CSUB_STRESS_CONDENSED;
  const csub_stress_pairs pairs = opts ? opts->stress_pairs : CSUB_PAIRS_AUTO;
  const int natural = opts ? opts->stress_pair_natural : 0;
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (!fe || !psi) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  const csub_index N = csub_fe_n_unknowns(fe);
  if (N < 1) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: fe model not finalized");
  if (n < 1 || n_frame < 0 || n_frame > n)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: %d modes with %d frame modes", n, n_frame);
  if ((unsigned)stress > CSUB_STRESS_SPLIT)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: unknown stress formulation %d", (int)stress);
  csub_reduced *r = NULL;
  int rc = red_alloc(ctx, N, n, &r);
  if (rc) return rc;
  memcpy(r->psi, psi, (size_t)N * n * sizeof *psi);
  if (info) memcpy(r->info, info, (size_t)n * sizeof *info);
  r->n_frame = n_frame;
  csub_real X0[3] = {0, 0, 0};
  if (n_frame > 0 && info && info[0].point >= 0) csub_fe_point_coords(fe, info[0].point, X0);
  r->stress = stress;
  if (stress == CSUB_STRESS_CONDENSED)
    rc = red_condense_columns(r, fe);
  else if (stress == CSUB_STRESS_SPLIT)
    rc = red_split(r, fe, pairs, natural);
  if (!rc) rc = red_operators(r, fe, X0);
  if (!rc && stress == CSUB_STRESS_CONDENSED) rc = red_quartic(r, fe);
  if (rc) {
    csub_reduced_free(&r);
    return rc;
  }
  *out = r;
  return CSUB_OK;
}
