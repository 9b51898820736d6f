/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Critical modes of a static state: the eigenvectors of smallest |μ| of the full
 * tangent, K(z_C) x = μ M x, with the frame clamped (subspace inverse iteration, KLU).
 * At a limit point C of the path the lowest one is the null vector of K(z_C), i.e. the
 * buckling direction (the path tangent at C), which states C and D alone need not span
 * (docs/reduction.md, "Critical modes"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* x_a ← x_a − Σ_{b<a} (x_bᵀMx_a) x_b and M-normalize, on the restricted unknowns;
 * mx (n) is scratch. Returns 0 if a column became dependent. */
static int sub_m_orthonormalize(const red_sub *sub, const csub_sparse *M, csub_real *X, int k,
                                csub_real *zf, csub_real *mf)
{
  const csub_index n = sub->n, N = sub->N;
  for (int a = 0; a < k; a++) {
    csub_real *x = X + (size_t)n * a;
    for (int pass = 0; pass < 2; pass++) {
      memset(zf, 0, (size_t)N * sizeof *zf);
      for (csub_index i = 0; i < n; i++) zf[sub->from_sub[i]] = x[i];
      csub_sparse_matvec(M, zf, mf);
      for (int b = 0; b < a; b++) {
        const csub_real *y = X + (size_t)n * b;
        csub_real s = 0;
        for (csub_index i = 0; i < n; i++) s += y[i] * mf[sub->from_sub[i]];
        for (csub_index i = 0; i < n; i++) x[i] -= s * y[i];
      }
    }
    memset(zf, 0, (size_t)N * sizeof *zf);
    for (csub_index i = 0; i < n; i++) zf[sub->from_sub[i]] = x[i];
    csub_sparse_matvec(M, zf, mf);
    csub_real s = 0;
    for (csub_index i = 0; i < n; i++) s += x[i] * mf[sub->from_sub[i]];
    if (!(s > 0) || !isfinite(s)) return 0;
    s = 1 / sqrt(s);
    for (csub_index i = 0; i < n; i++) x[i] *= s;
  }
  return 1;
}

int red_critical_modes(csub_context *ctx, csub_fe_model *fe, const csub_index *fixed,
                       const csub_real *zc, int k, csub_real *modes, csub_real *mu)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_sparse *K = NULL, *M = NULL;
  red_sub *sub = NULL;
  csub_index *keep = malloc((size_t)N * sizeof *keep);
  csub_real *zf = malloc((size_t)N * sizeof *zf), *mf = malloc((size_t)N * sizeof *mf);
  csub_real *X = NULL, *Xold = NULL;
  int rc = CSUB_ENOMEM;
  if (!keep || !zf || !mf) goto done;
  for (csub_index i = 0; i < N; i++) keep[i] = !fixed[i];
  if ((rc = csub_fe_matrix_create(fe, &K)) || (rc = csub_fe_matrix_create(fe, &M))) goto done;
  if ((rc = csub_fe_tangent(fe, zc, K)) || (rc = csub_fe_mass(fe, M))) goto done;
  if ((rc = red_sub_create(ctx, K, keep, csub_fe_factorization(fe), &sub))) goto done;
  const csub_index n = sub->n;
  rc = CSUB_ENOMEM;
  X = malloc((size_t)n * k * sizeof *X);
  Xold = malloc((size_t)n * k * sizeof *Xold);
  if (!X || !Xold) goto done;
  /* shift-invert about 0; C is located to the path's tolerance, so K(z_C) is nearly
   * but (generically) not exactly singular. If KLU finds it singular, shift slightly by
   * a multiple of M (same pattern: both come from csub_fe_matrix_create). */
  rc = red_sub_factor(sub, K);
  if (rc) {
    csub_real kmax = 0, mmax = 0;
    for (csub_index q = 0; q < K->nnz; q++)
      kmax = fmax(kmax, fabs(K->values[q])), mmax = fmax(mmax, fabs(M->values[q]));
    const csub_real shift = 1e-10 * kmax / (mmax > 0 ? mmax : 1);
    for (csub_index q = 0; q < K->nnz; q++) K->values[q] -= shift * M->values[q];
    csub_context_clear_error(ctx);
    if ((rc = red_sub_factor(sub, K))) {
      CSUB_ERROR(ctx, rc, "reduce: tangent at the critical state cannot be factorized");
      goto done;
    }
  }
  /* start: the displacement part of z_C and deterministic smooth variations of it */
  for (int a = 0; a < k; a++)
    for (csub_index i = 0; i < n; i++)
      X[(size_t)n * a + i] =
          zc[sub->from_sub[i]] + (a > 0 ? sin(0.37 * (a + 1) * (i + 1)) : 1e-3 * sin(0.1 * i));
  if (!sub_m_orthonormalize(sub, M, X, k, zf, mf)) {
    rc = CSUB_ERROR(ctx, CSUB_ECONV, "reduce: critical modes: degenerate start vectors");
    goto done;
  }
  /* subspace inverse iteration X ← K⁻¹ M X: converges to the k eigenvectors of smallest
   * |μ|; near a limit point |μ_1| ≈ 0, so one or two sweeps suffice for the first */
  int it;
  for (it = 0; it < 60; it++) {
    memcpy(Xold, X, (size_t)n * k * sizeof *X);
    for (int a = 0; a < k; a++) {
      csub_real *x = X + (size_t)n * a;
      memset(zf, 0, (size_t)N * sizeof *zf);
      for (csub_index i = 0; i < n; i++) zf[sub->from_sub[i]] = x[i];
      csub_sparse_matvec(M, zf, mf);
      for (csub_index i = 0; i < n; i++) x[i] = mf[sub->from_sub[i]];
    }
    if ((rc = csub_factor_solve(sub->fac, X, k))) goto done;
    if (!sub_m_orthonormalize(sub, M, X, k, zf, mf)) {
      rc = CSUB_ERROR(ctx, CSUB_ECONV, "reduce: critical modes: subspace collapsed");
      goto done;
    }
    /* convergence of the subspace: each new column's M-distance from span(Xold) */
    csub_real worst = 0;
    for (int a = 0; a < k; a++) {
      const csub_real *x = X + (size_t)n * a;
      memset(zf, 0, (size_t)N * sizeof *zf);
      for (csub_index i = 0; i < n; i++) zf[sub->from_sub[i]] = x[i];
      csub_sparse_matvec(M, zf, mf);
      csub_real proj = 0;
      for (int b = 0; b < k; b++) {
        const csub_real *y = Xold + (size_t)n * b;
        csub_real s = 0;
        for (csub_index i = 0; i < n; i++) s += y[i] * mf[sub->from_sub[i]];
        proj += s * s;
      }
      worst = fmax(worst, fabs(1 - proj));
    }
    if (worst < 1e-12) break;
  }
  /* Rayleigh quotients μ_a = x_aᵀ K x_a (x_a M-normalized), with the unshifted K */
  if ((rc = csub_fe_tangent(fe, zc, K))) goto done;
  for (int a = 0; a < k; a++) {
    const csub_real *x = X + (size_t)n * a;
    csub_real *z = modes + (size_t)N * a;
    memset(z, 0, (size_t)N * sizeof *z);
    for (csub_index i = 0; i < n; i++) z[sub->from_sub[i]] = x[i];
    csub_sparse_matvec(K, z, mf);
    csub_real s = 0;
    for (csub_index i = 0; i < N; i++) s += z[i] * mf[i];
    mu[a] = s;
  }
  csub_log(ctx, 2, "reduce: critical modes: %d inverse-iteration sweeps, mu_1 = %g", it + 1, mu[0]);
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: critical-mode workspace");
  csub_sparse_free(&K);
  csub_sparse_free(&M);
  red_sub_free(&sub);
  free(keep), free(zf), free(mf), free(X), free(Xold);
  return rc;
}
