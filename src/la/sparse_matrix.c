/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSC matrix with a fixed pattern: creation, block assembly, products, combinations. */
#include <stdlib.h>
#include <string.h>

#include "corosub/sparse.h"
#include "la/sparse_impl.h"

csub_sparse *csub_sparse_alloc_internal(csub_index nrows, csub_index ncols, csub_index nnz)
{
  csub_sparse *A = calloc(1, sizeof *A);
  if (A == NULL) return NULL;
  A->nrows = nrows;
  A->ncols = ncols;
  A->nnz = nnz;
  A->colptr = calloc((size_t)ncols + 1, sizeof *A->colptr);
  A->rowind = malloc(((size_t)nnz + 1) * sizeof *A->rowind);
  A->values = calloc((size_t)nnz + 1, sizeof *A->values);
  if (A->colptr == NULL || A->rowind == NULL || A->values == NULL) csub_sparse_free(&A);
  return A;
}

void csub_sparse_free(csub_sparse **A)
{
  if (A == NULL || *A == NULL) return;
  free((*A)->colptr);
  free((*A)->rowind);
  free((*A)->values);
  free(*A);
  *A = NULL;
}

int csub_sparse_create_csc(csub_context *ctx, csub_index nrows, csub_index ncols,
                           const csub_index *colptr, const csub_index *rowind,
                           const csub_real *values, csub_sparse **out)
{
  if (out == NULL || colptr == NULL || nrows < 0 || ncols < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_create_csc: invalid arguments");
  *out = NULL;
  if (colptr[0] != 0) return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_create_csc: colptr[0] != 0");
  for (csub_index j = 0; j < ncols; ++j) {
    if (colptr[j + 1] < colptr[j])
      return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_create_csc: colptr decreases at column %lld",
                        (long long)j);
    for (csub_index q = colptr[j]; q < colptr[j + 1]; ++q) {
      if (rowind == NULL || rowind[q] < 0 || rowind[q] >= nrows)
        return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_create_csc: bad row index in column %lld",
                          (long long)j);
      if (q > colptr[j] && rowind[q] <= rowind[q - 1])
        return CSUB_ERROR(ctx, CSUB_EINPUT,
                          "sparse_create_csc: rows not strictly ascending in column %lld",
                          (long long)j);
    }
  }
  csub_index nnz = colptr[ncols];
  csub_sparse *A = csub_sparse_alloc_internal(nrows, ncols, nnz);
  if (A == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_create_csc: out of memory");
  memcpy(A->colptr, colptr, ((size_t)ncols + 1) * sizeof *colptr);
  if (nnz) memcpy(A->rowind, rowind, (size_t)nnz * sizeof *rowind);
  if (values && nnz) memcpy(A->values, values, (size_t)nnz * sizeof *values);
  *out = A;
  return CSUB_OK;
}

int csub_sparse_create_nonzeros(csub_context *ctx, const csub_sparse *A, csub_sparse **out)
{
  if (A == NULL || out == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse: NULL argument");
  csub_index n = A->ncols, nz = 0;
  csub_index *cp = malloc(((size_t)n + 1) * sizeof *cp);
  csub_index *ri = malloc(((size_t)A->nnz + 1) * sizeof *ri);
  csub_real *va = malloc(((size_t)A->nnz + 1) * sizeof *va);
  int rc = cp && ri && va ? CSUB_OK : CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse: nonzero copy");
  for (csub_index c = 0; rc == CSUB_OK && c < n; c++) {
    cp[c] = nz;
    for (csub_index k = A->colptr[c]; k < A->colptr[c + 1]; k++)
      if (A->values[k] != 0) {
        ri[nz] = A->rowind[k];
        va[nz++] = A->values[k];
      }
  }
  if (rc == CSUB_OK) {
    cp[n] = nz;
    rc = csub_sparse_create_csc(ctx, A->nrows, n, cp, ri, va, out);
  }
  free(cp);
  free(ri);
  free(va);
  return rc;
}

int csub_sparse_create_like(csub_context *ctx, const csub_sparse *A, csub_sparse **out)
{
  if (out == NULL || A == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_create_like: NULL argument");
  *out = NULL;
  csub_sparse *C = csub_sparse_alloc_internal(A->nrows, A->ncols, A->nnz);
  if (C == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_create_like: out of memory");
  memcpy(C->colptr, A->colptr, ((size_t)A->ncols + 1) * sizeof *A->colptr);
  if (A->nnz) memcpy(C->rowind, A->rowind, (size_t)A->nnz * sizeof *A->rowind);
  *out = C;
  return CSUB_OK;
}

/* Merge the sorted columns of A and B: pass 0 counts, pass 1 fills. */
int csub_sparse_create_sum(csub_context *ctx, csub_real a, const csub_sparse *A, csub_real b,
                           const csub_sparse *B, csub_sparse **out)
{
  if (out == NULL || A == NULL || B == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_create_sum: NULL argument");
  *out = NULL;
  if (A->nrows != B->nrows || A->ncols != B->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_create_sum: dimensions differ");
  csub_index nc = A->ncols, nnz = 0;
  for (csub_index j = 0; j < nc; ++j) {
    csub_index p = A->colptr[j], q = B->colptr[j], pe = A->colptr[j + 1], qe = B->colptr[j + 1];
    while (p < pe || q < qe) {
      if (q >= qe || (p < pe && A->rowind[p] < B->rowind[q]))
        p++;
      else if (p >= pe || B->rowind[q] < A->rowind[p])
        q++;
      else
        p++, q++;
      nnz++;
    }
  }
  csub_sparse *C = csub_sparse_alloc_internal(A->nrows, nc, nnz);
  if (C == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_create_sum: out of memory");
  csub_index k = 0;
  for (csub_index j = 0; j < nc; ++j) {
    csub_index p = A->colptr[j], q = B->colptr[j], pe = A->colptr[j + 1], qe = B->colptr[j + 1];
    while (p < pe || q < qe) {
      if (q >= qe || (p < pe && A->rowind[p] < B->rowind[q])) {
        C->rowind[k] = A->rowind[p];
        C->values[k] = a * A->values[p++];
      } else if (p >= pe || B->rowind[q] < A->rowind[p]) {
        C->rowind[k] = B->rowind[q];
        C->values[k] = b * B->values[q++];
      } else {
        C->rowind[k] = A->rowind[p];
        C->values[k] = a * A->values[p++] + b * B->values[q++];
      }
      k++;
    }
    C->colptr[j + 1] = k;
  }
  *out = C;
  return CSUB_OK;
}

int csub_sparse_submatrix(csub_context *ctx, const csub_sparse *A, const csub_index *keep,
                          csub_sparse **out)
{
  if (out == NULL || A == NULL || keep == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sparse_submatrix: NULL argument");
  *out = NULL;
  if (A->nrows != A->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sparse_submatrix: matrix is not square");
  csub_index n = A->ncols, m = 0, nnz = 0;
  csub_index *newid = malloc(((size_t)n + 1) * sizeof *newid);
  if (newid == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_submatrix: out of memory");
  for (csub_index i = 0; i < n; ++i) newid[i] = keep[i] ? m++ : -1;
  for (csub_index j = 0; j < n; ++j)
    if (newid[j] >= 0)
      for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q)
        if (newid[A->rowind[q]] >= 0) nnz++;
  csub_sparse *C = csub_sparse_alloc_internal(m, m, nnz);
  if (C == NULL) {
    free(newid);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "sparse_submatrix: out of memory");
  }
  csub_index k = 0;
  for (csub_index j = 0; j < n; ++j) {
    if (newid[j] < 0) continue;
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q) {
      csub_index r = newid[A->rowind[q]];
      if (r < 0) continue;
      C->rowind[k] = r; /* renumbering keeps the order: rows stay ascending */
      C->values[k++] = A->values[q];
    }
    C->colptr[newid[j] + 1] = k;
  }
  free(newid);
  *out = C;
  return CSUB_OK;
}

void csub_sparse_zero(csub_sparse *A)
{
  if (A && A->nnz) memset(A->values, 0, (size_t)A->nnz * sizeof *A->values);
}

int csub_sparse_same_pattern(const csub_sparse *A, const csub_sparse *B)
{
  if (A == NULL || B == NULL) return 0;
  if (A == B) return 1;
  if (A->nrows != B->nrows || A->ncols != B->ncols || A->nnz != B->nnz) return 0;
  if (A->colptr != B->colptr &&
      memcmp(A->colptr, B->colptr, ((size_t)A->ncols + 1) * sizeof *A->colptr) != 0)
    return 0;
  if (A->rowind != B->rowind && A->nnz &&
      memcmp(A->rowind, B->rowind, (size_t)A->nnz * sizeof *A->rowind) != 0)
    return 0;
  return 1;
}

/* Binary search of row r in column range [lo, hi). */
static csub_index find_in_column(const csub_index *rowind, csub_index lo, csub_index hi,
                                 csub_index r)
{
  while (lo < hi) {
    csub_index mid = lo + (hi - lo) / 2;
    if (rowind[mid] < r)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

csub_index csub_sparse_find(const csub_sparse *A, csub_index row, csub_index col)
{
  if (A == NULL || row < 0 || col < 0 || row >= A->nrows || col >= A->ncols) return -1;
  csub_index hi = A->colptr[col + 1];
  csub_index p = find_in_column(A->rowind, A->colptr[col], hi, row);
  return (p < hi && A->rowind[p] == row) ? p : -1;
}

csub_real csub_sparse_get(const csub_sparse *A, csub_index row, csub_index col)
{
  csub_index p = csub_sparse_find(A, row, col);
  return p >= 0 ? A->values[p] : 0.0;
}

int csub_sparse_add_block_rect(csub_sparse *A, int nr, const csub_index *rows, int nc,
                               const csub_index *cols, const csub_real *dense, csub_real scale)
{
  int status = CSUB_OK;
  for (int j = 0; j < nc; ++j) {
    csub_index c = cols[j];
    if (c < 0) continue;
    if (c >= A->ncols) {
      status = CSUB_EINPUT;
      continue;
    }
    csub_index lo = A->colptr[c], hi = A->colptr[c + 1];
    const csub_real *col = dense + (size_t)nr * (size_t)j;
    for (int i = 0; i < nr; ++i) {
      csub_index r = rows[i];
      if (r < 0) continue;
      if (r >= A->nrows) {
        status = CSUB_EINPUT;
        continue;
      }
      csub_index p = find_in_column(A->rowind, lo, hi, r);
      if (p < hi && A->rowind[p] == r)
        A->values[p] += scale * col[i];
      else if (status == CSUB_OK)
        status = CSUB_ENOTFOUND;
    }
  }
  return status;
}

int csub_sparse_add_block(csub_sparse *A, int n, const csub_index *dofs, const csub_real *dense,
                          csub_real scale)
{
  return csub_sparse_add_block_rect(A, n, dofs, n, dofs, dense, scale);
}

int csub_sparse_block_map(const csub_sparse *A, int n, const csub_index *dofs, csub_index *map)
{
  int status = CSUB_OK;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      csub_index p = -1;
      if (dofs[i] >= 0 && dofs[j] >= 0) {
        p = csub_sparse_find(A, dofs[i], dofs[j]);
        if (p < 0) status = CSUB_ENOTFOUND;
      }
      map[i + (size_t)n * j] = p;
    }
  return status;
}

void csub_sparse_add_block_mapped(csub_sparse *A, int n, const csub_index *map,
                                  const csub_real *dense, csub_real scale)
{
  size_t nn = (size_t)n * (size_t)n;
  csub_real *v = A->values;
  for (size_t k = 0; k < nn; ++k)
    if (map[k] >= 0) v[map[k]] += scale * dense[k];
}

void csub_sparse_matvec(const csub_sparse *A, const csub_real *x, csub_real *y)
{
  for (csub_index i = 0; i < A->nrows; ++i) y[i] = 0.0;
  csub_sparse_matvec_add(A, 1.0, x, y);
}

/* Skips a column only when both x entries are zero: adding v·0 leaves y unchanged, so the
 * results are those of two csub_sparse_matvec calls. */
void csub_sparse_matvec2(const csub_sparse *A, const csub_real *x1, const csub_real *x2,
                         csub_real *y1, csub_real *y2)
{
  for (csub_index i = 0; i < A->nrows; ++i) y1[i] = y2[i] = 0.0;
  for (csub_index j = 0; j < A->ncols; ++j) {
    csub_real a = x1[j], b = x2[j];
    if (a == 0.0 && b == 0.0) continue;
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q) {
      csub_index r = A->rowind[q];
      y1[r] += A->values[q] * a;
      y2[r] += A->values[q] * b;
    }
  }
}

void csub_sparse_matvec_add(const csub_sparse *A, csub_real alpha, const csub_real *x, csub_real *y)
{
  for (csub_index j = 0; j < A->ncols; ++j) {
    csub_real xj = alpha * x[j];
    if (xj == 0.0) continue;
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q)
      y[A->rowind[q]] += A->values[q] * xj;
  }
}

int csub_sparse_lincomb(csub_sparse *C, csub_real a, const csub_sparse *A, csub_real b,
                        const csub_sparse *B)
{
  if (!csub_sparse_same_pattern(C, A) || !csub_sparse_same_pattern(C, B)) return CSUB_EINPUT;
  for (csub_index k = 0; k < C->nnz; ++k) C->values[k] = a * A->values[k] + b * B->values[k];
  return CSUB_OK;
}

/* C += s X where X's pattern is a subset of C's (both columns sorted: one merge walk). */
static int add_subset(csub_sparse *C, csub_real s, const csub_sparse *X)
{
  for (csub_index j = 0; j < C->ncols; ++j) {
    csub_index p = C->colptr[j], pe = C->colptr[j + 1];
    for (csub_index q = X->colptr[j]; q < X->colptr[j + 1]; ++q) {
      while (p < pe && C->rowind[p] < X->rowind[q]) p++;
      if (p == pe || C->rowind[p] != X->rowind[q]) return CSUB_EINPUT;
      C->values[p] += s * X->values[q];
    }
  }
  return CSUB_OK;
}

int csub_sparse_lincomb_into(csub_sparse *C, csub_real a, const csub_sparse *A, csub_real b,
                             const csub_sparse *B)
{
  if (C == NULL || A == NULL || B == NULL || C == A || C == B) return CSUB_EINVAL;
  if (A->nrows != C->nrows || A->ncols != C->ncols || B->nrows != C->nrows || B->ncols != C->ncols)
    return CSUB_EINPUT;
  csub_sparse_zero(C);
  int st = add_subset(C, a, A);
  if (st == CSUB_OK) st = add_subset(C, b, B);
  return st;
}

void csub_sparse_to_dense(const csub_sparse *A, csub_real *dense, csub_index ld)
{
  for (csub_index j = 0; j < A->ncols; ++j) {
    csub_real *col = dense + (size_t)ld * (size_t)j;
    for (csub_index i = 0; i < A->nrows; ++i) col[i] = 0.0;
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q) col[A->rowind[q]] = A->values[q];
  }
}
