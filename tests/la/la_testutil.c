/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "la_testutil.h"

csub_sparse *la_test_from_dense(int n, const double *a, const char *pat, int drop_zeros)
{
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  if (csub_sparse_pattern_create(NULL, n, n, &p)) return NULL;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if ((pat == NULL || pat[i + n * j]) && (!drop_zeros || a[i + n * j] != 0.0))
        csub_sparse_pattern_add_entry(p, i, j);
  csub_sparse_pattern_finalize(p, &A);
  csub_sparse_pattern_free(&p);
  if (A == NULL) return NULL;
  for (int j = 0; j < n; ++j)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q)
      A->values[q] = a[A->rowind[q] + n * j];
  return A;
}
