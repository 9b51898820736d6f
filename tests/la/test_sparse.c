/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sparse assembly tests: block assembly against dense assembly, the 1-D
 * Laplacian in closed form, duplicates, eliminated dofs, products, sums. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/sparse.h"
#include "testlib.h"

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0;
}

/* Bars between nodes 0..n+1 with both ends fixed: the FD matrix tridiag(−1, 2, −1). */
static void test_laplacian_1d(void)
{
  const int n = 50;
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  CHECK_OK(csub_sparse_pattern_create(NULL, n, n, &p));
  for (int e = 0; e <= n; ++e) {
    csub_index dofs[2] = {e - 1, e == n ? -1 : e}; /* node k has dof k-1; ends fixed */
    CHECK_OK(csub_sparse_pattern_add_block(p, 2, dofs));
  }
  CHECK_OK(csub_sparse_pattern_finalize(p, &A));
  CHECK(A->nnz == 3 * n - 2);
  const double ke[4] = {1, -1, -1, 1};
  for (int rep = 0; rep < 2; ++rep) { /* re-assembly after zeroing gives the same */
    csub_sparse_zero(A);
    for (int e = 0; e <= n; ++e) {
      csub_index dofs[2] = {e - 1, e == n ? -1 : e};
      CHECK_OK(csub_sparse_add_block(A, 2, dofs, ke, 1.0));
    }
  }
  int bad = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double want = i == j ? 2.0 : (abs(i - j) == 1 ? -1.0 : 0.0);
      if (csub_sparse_get(A, i, j) != want) bad++;
    }
  CHECK(bad == 0);
  /* CSC invariants: ascending rows */
  for (int j = 0; j < n; ++j)
    for (csub_index q = A->colptr[j] + 1; q < A->colptr[j + 1]; ++q)
      CHECK(A->rowind[q] > A->rowind[q - 1]);
  /* A x for x_i = sin(π k i/(n+1)) is λ_k x (discrete eigenvector, closed form) */
  double x[50], y[50];
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) x[i] = sin(3 * pi * (i + 1) / (n + 1));
  csub_sparse_matvec(A, x, y);
  double lam = 2 - 2 * cos(3 * pi / (n + 1));
  for (int i = 0; i < n; ++i) CHECK_CLOSE(y[i], lam * x[i], 0, 1e-13);
  csub_sparse_free(&A);
  csub_sparse_pattern_free(&p);
  CHECK(A == NULL && p == NULL);
  csub_sparse_free(&A); /* NULL-safe */
  csub_sparse_pattern_free(NULL);
}

/* A quad mesh with 3 dofs per node, some eliminated, random element blocks:
 * the sparse result must equal a dense assembly done entry by entry. */
static void test_fe_like(void)
{
  unsigned s = 99u;
  const int nx = 6, ny = 5, ndpn = 3;
  const int nnode = (nx + 1) * (ny + 1);
  csub_index *dofmap = malloc(sizeof(csub_index) * nnode * ndpn);
  csub_index ndof = 0;
  for (int k = 0; k < nnode * ndpn; ++k) {
    int node = k / ndpn;
    int fixed = (node % (nx + 1) == 0) && (k % ndpn != 2); /* left edge, 2 of 3 fixed */
    dofmap[k] = fixed ? -1 : ndof++;
  }
  const int nel = nx * ny, nb = 4 * ndpn;
  csub_index *edofs = malloc(sizeof(csub_index) * nel * nb);
  double *ke = malloc(sizeof(double) * nel * nb * nb);
  for (int ey = 0; ey < ny; ++ey)
    for (int ex = 0; ex < nx; ++ex) {
      int e = ey * nx + ex;
      int nodes[4] = {ey * (nx + 1) + ex, ey * (nx + 1) + ex + 1, (ey + 1) * (nx + 1) + ex + 1,
                      (ey + 1) * (nx + 1) + ex};
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < ndpn; ++d) edofs[e * nb + a * ndpn + d] = dofmap[nodes[a] * ndpn + d];
      for (int k = 0; k < nb * nb; ++k) ke[e * nb * nb + k] = urand(&s) - 0.5;
    }
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL, *B = NULL;
  CHECK_OK(csub_sparse_pattern_create(NULL, ndof, ndof, &p));
  for (int e = 0; e < nel; ++e) CHECK_OK(csub_sparse_pattern_add_block(p, nb, edofs + e * nb));
  /* a block with a repeated index: merged, not duplicated */
  csub_index rep[3] = {0, 0, 5};
  CHECK_OK(csub_sparse_pattern_add_block(p, 3, rep));
  CHECK_OK(csub_sparse_pattern_finalize(p, &A));
  CHECK_OK(csub_sparse_create_like(NULL, A, &B));

  double *D = calloc((size_t)ndof * ndof, sizeof(double));
  char *S = calloc((size_t)ndof * ndof, 1);
  for (int e = 0; e < nel; ++e)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        csub_index r = edofs[e * nb + i], c = edofs[e * nb + j];
        if (r < 0 || c < 0) continue;
        D[r + ndof * c] += 0.5 * ke[e * nb * nb + i + nb * j];
        S[r + ndof * c] = 1;
      }
  double krep[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      D[rep[i] + ndof * rep[j]] += krep[i + 3 * j];
      S[rep[i] + ndof * rep[j]] = 1;
    }
  csub_index nnz_ref = 0;
  for (csub_index k = 0; k < ndof * ndof; ++k) nnz_ref += S[k];
  CHECK(A->nnz == nnz_ref);

  /* assemble A by binary search, B by position maps */
  csub_index *maps = malloc(sizeof(csub_index) * nel * nb * nb);
  for (int e = 0; e < nel; ++e) {
    CHECK_OK(csub_sparse_add_block(A, nb, edofs + e * nb, ke + e * nb * nb, 0.5));
    CHECK_OK(csub_sparse_block_map(B, nb, edofs + e * nb, maps + e * nb * nb));
    csub_sparse_add_block_mapped(B, nb, maps + e * nb * nb, ke + e * nb * nb, 0.5);
  }
  CHECK_OK(csub_sparse_add_block(A, 3, rep, krep, 1.0));
  CHECK_OK(csub_sparse_add_block(B, 3, rep, krep, 1.0));
  double maxerr = 0, maxerrB = 0;
  for (csub_index i = 0; i < ndof; ++i)
    for (csub_index j = 0; j < ndof; ++j) {
      maxerr = fmax(maxerr, fabs(csub_sparse_get(A, i, j) - D[i + ndof * j]));
      maxerrB = fmax(maxerrB, fabs(csub_sparse_get(B, i, j) - D[i + ndof * j]));
      if (!S[i + ndof * j]) CHECK(csub_sparse_find(A, i, j) < 0);
    }
  CHECK(maxerr < 1e-14);
  CHECK(maxerrB < 1e-14);

  /* matvec against dense */
  double *x = malloc(sizeof(double) * ndof), *y = malloc(sizeof(double) * ndof);
  for (csub_index i = 0; i < ndof; ++i) x[i] = urand(&s) - 0.5;
  csub_sparse_matvec(A, x, y);
  for (csub_index i = 0; i < ndof; ++i) {
    double r = 0;
    for (csub_index j = 0; j < ndof; ++j) r += D[i + ndof * j] * x[j];
    CHECK_CLOSE(y[i], r, 0, 1e-13);
  }
  /* lincomb: C = 2A - 3B = -A (since B == A) */
  CHECK_OK(csub_sparse_lincomb(B, 2.0, A, -3.0, B));
  CHECK_CLOSE(csub_sparse_get(B, 5, 5), -D[5 + ndof * 5], 1e-14, 1e-14);

  /* entry outside the pattern: reported, others added */
  csub_index far[2] = {0, ndof - 1};
  double kf[4] = {1, 1, 1, 1};
  double a00 = csub_sparse_get(A, 0, 0);
  if (!S[0 + ndof * (ndof - 1)]) {
    CHECK(csub_sparse_add_block(A, 2, far, kf, 1.0) == CSUB_ENOTFOUND);
    CHECK_CLOSE(csub_sparse_get(A, 0, 0), a00 + 1.0, 1e-15, 1e-15);
  }
  /* out of range index is an input error at pattern time */
  csub_index oob[2] = {0, ndof};
  CHECK(csub_sparse_pattern_add_block(p, 2, oob) == CSUB_EINPUT);

  /* union sum with a diagonal matrix, against dense */
  csub_sparse *M = NULL, *C = NULL, *Sub = NULL;
  csub_sparse_pattern *pd = NULL;
  CHECK_OK(csub_sparse_pattern_create(NULL, ndof, ndof, &pd));
  csub_sparse_pattern_add_diagonal(pd);
  CHECK_OK(csub_sparse_pattern_finalize(pd, &M));
  CHECK(M->nnz == ndof);
  for (csub_index i = 0; i < ndof; ++i) M->values[i] = 1.0 + i;
  CHECK_OK(csub_sparse_create_sum(NULL, 1.0, A, -2.0, M, &C));
  maxerr = 0;
  for (csub_index i = 0; i < ndof; ++i)
    for (csub_index j = 0; j < ndof; ++j) {
      double want = csub_sparse_get(A, i, j) - (i == j ? 2.0 * (1.0 + i) : 0.0);
      maxerr = fmax(maxerr, fabs(csub_sparse_get(C, i, j) - want));
    }
  CHECK(maxerr < 1e-14);
  CHECK_OK(csub_sparse_lincomb_into(C, 0.0, A, 1.0, M));
  CHECK_CLOSE(csub_sparse_get(C, 3, 3), 4.0, 1e-15, 0);
  CHECK(csub_sparse_get(C, 0, 1) == 0.0);
  /* submatrix of every other dof against dense */
  csub_index *keep = malloc(sizeof(csub_index) * ndof);
  for (csub_index i = 0; i < ndof; ++i) keep[i] = i % 2;
  CHECK_OK(csub_sparse_submatrix(NULL, A, keep, &Sub));
  CHECK(Sub->nrows == ndof / 2);
  maxerr = 0;
  for (csub_index i = 0; i < Sub->nrows; ++i)
    for (csub_index j = 0; j < Sub->ncols; ++j)
      maxerr =
          fmax(maxerr, fabs(csub_sparse_get(Sub, i, j) - csub_sparse_get(A, 2 * i + 1, 2 * j + 1)));
  CHECK(maxerr == 0.0);

  /* create_csc validation */
  csub_sparse *E = NULL;
  csub_index cp[3] = {0, 2, 3}, ri_bad[3] = {1, 0, 1}, ri_ok[3] = {0, 1, 1};
  CHECK(csub_sparse_create_csc(NULL, 2, 2, cp, ri_bad, NULL, &E) == CSUB_EINPUT && E == NULL);
  CHECK_OK(csub_sparse_create_csc(NULL, 2, 2, cp, ri_ok, NULL, &E));
  CHECK(E->nnz == 3 && csub_sparse_same_pattern(E, E) && !csub_sparse_same_pattern(E, A));
  csub_sparse_free(&E);

  free(keep);
  csub_sparse_free(&Sub);
  csub_sparse_free(&C);
  csub_sparse_free(&M);
  csub_sparse_pattern_free(&pd);
  free(x);
  free(y);
  free(maps);
  free(D);
  free(S);
  csub_sparse_free(&A);
  csub_sparse_free(&B);
  csub_sparse_pattern_free(&p);
  free(edofs);
  free(ke);
  free(dofmap);
}

int main(void)
{
  test_laplacian_1d();
  test_fe_like();
  return csub_test_summary("test_sparse");
}
