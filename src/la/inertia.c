/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Inertia of a symmetric matrix by dense Bunch–Kaufman LDLᵀ (Sylvester's law). */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <lapacke.h>

#include "corosub/sparse.h"

static void count_eigenvalue(double lam, double tol, csub_index *neg, csub_index *zero,
                             csub_index *pos)
{
  if (fabs(lam) <= tol)
    (*zero)++;
  else if (lam < 0.0)
    (*neg)++;
  else
    (*pos)++;
}

/* A = L D Lᵀ with L unit lower triangular and D block diagonal (1×1 and 2×2
 * blocks) is a congruence, so A and D have the same inertia; the eigenvalues
 * of D are those of its blocks. */
int csub_sparse_inertia_dense(csub_context *ctx, const csub_sparse *A, csub_index *n_neg,
                              csub_index *n_zero, csub_index *n_pos)
{
  if (A == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_inertia_dense: A is NULL");
  if (A->nrows != A->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_inertia_dense: matrix is not square");
  csub_index n = A->nrows;
  if (n > 46000) /* n² must fit LAPACK's 32-bit sizes and memory */
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_inertia_dense: n = %lld too large for dense",
                      (long long)n);
  double amax = 0.0;
  for (csub_index q = 0; q < A->nnz; ++q) amax = fmax(amax, fabs(A->values[q]));
  /* symmetry: every stored (i, j) must match (j, i) */
  for (csub_index j = 0; j < n; ++j)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q) {
      csub_index i = A->rowind[q];
      if (fabs(A->values[q] - csub_sparse_get(A, j, i)) > 1e-12 * amax)
        return CSUB_ERROR(ctx, CSUB_EINPUT,
                          "sparse_inertia_dense: matrix not symmetric at (%lld, %lld)",
                          (long long)i, (long long)j);
    }
  csub_index neg = 0, zero = 0, pos = 0;
  if (n > 0) {
    double *a = malloc((size_t)n * (size_t)n * sizeof *a);
    lapack_int *ipiv = malloc((size_t)n * sizeof *ipiv);
    if (a == NULL || ipiv == NULL) {
      free(a);
      free(ipiv);
      return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_inertia_dense: out of memory (n = %lld)",
                        (long long)n);
    }
    csub_sparse_to_dense(A, a, n);
    lapack_int info = LAPACKE_dsytrf(LAPACK_COL_MAJOR, 'L', (lapack_int)n, a, (lapack_int)n, ipiv);
    if (info < 0) {
      free(a);
      free(ipiv);
      return CSUB_ERROR(ctx, CSUB_ESOLVER, "sparse_inertia_dense: dsytrf info = %d", (int)info);
    }
    /* info > 0: an exactly zero D(i,i); the factorization is still complete. */
    double tol = (double)n * DBL_EPSILON * amax;
    for (csub_index k = 0; k < n; ++k) {
      double d = a[k + (size_t)n * k];
      if (ipiv[k] > 0 || k + 1 == n) {
        count_eigenvalue(d, tol, &neg, &zero, &pos);
        continue;
      }
      /* 2×2 block in rows/cols k, k+1 ('L': ipiv[k] = ipiv[k+1] < 0) */
      double b = a[k + 1 + (size_t)n * k], c = a[k + 1 + (size_t)n * (k + 1)];
      double mean = 0.5 * (d + c), rad = hypot(0.5 * (d - c), b);
      count_eigenvalue(mean - rad, tol, &neg, &zero, &pos);
      count_eigenvalue(mean + rad, tol, &neg, &zero, &pos);
      k++;
    }
    free(a);
    free(ipiv);
  }
  if (n_neg) *n_neg = neg;
  if (n_zero) *n_zero = zero;
  if (n_pos) *n_pos = pos;
  return CSUB_OK;
}
