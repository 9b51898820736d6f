/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_klu_schur: solution and determinant of mixed-element-like matrices vs dense
 * LAPACK dgesv/dgetrf on the same matrix; refactorization with new values; errors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/sparse.h"
#include "testlib.h"

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0 - 0.5;
}

/*
 * A chain of `ne` "elements" between nodes e and e+1 (2 kept unknowns per node): each
 * element has 3 local unknowns (a "stress" block, full 3×3, negative definite-ish)
 * coupled to its 4 node unknowns, except that element 1 couples its block to node
 * unknowns only in the rows (A_KL) for one of them and only in the columns (A_LK) for
 * another (U_g ≠ V_g); a lone 1×1 block (a beam's axial force) hangs on node 0.
 * Node-node blocks are random with a dominant diagonal. Unknown numbering interleaves
 * kept and local unknowns so the groups are not contiguous.
 */
typedef struct mixed {
  int n;
  double *a;          /* dense n × n column-major */
  char *pat;          /* structural pattern */
  unsigned char *loc; /* local flags */
} mixed;

static void mixed_build(mixed *m, int ne, unsigned seed)
{
  int nn = ne + 1, nk = 2 * nn, nl = 3 * ne + 1;
  m->n = nk + nl;
  int n = m->n;
  m->a = calloc((size_t)n * n, sizeof *m->a);
  m->pat = calloc((size_t)n * n, 1);
  m->loc = calloc((size_t)n, 1);
  /* numbering: node k's unknowns at 5k, 5k+1; element e's block at 5e+2..5e+4; the lone
   * block at the end */
  int *kept = malloc((size_t)nk * sizeof *kept), *lo = malloc((size_t)nl * sizeof *lo);
  for (int k = 0; k < nn; k++) kept[2 * k] = 5 * k, kept[2 * k + 1] = 5 * k + 1;
  for (int e = 0; e < ne; e++)
    for (int j = 0; j < 3; j++) lo[3 * e + j] = 5 * e + 2 + j;
  lo[3 * ne] = n - 1;
  for (int i = 0; i < nl; i++) m->loc[lo[i]] = 1;
#define SET(r, c, v) (m->a[(r) + (size_t)n * (c)] += (v), m->pat[(r) + (size_t)n * (c)] = 1)
  for (int i = 0; i < nk; i++) SET(kept[i], kept[i], 4.0 + urand(&seed));
  for (int e = 0; e < ne; e++) {
    int d[4] = {kept[2 * e], kept[2 * e + 1], kept[2 * e + 2], kept[2 * e + 3]};
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++)
        if (i != j) SET(d[i], d[j], 0.3 * urand(&seed));
    const int *L = lo + 3 * e;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) SET(L[i], L[j], (i == j ? -2.0 : 0.0) + 0.3 * urand(&seed));
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 4; j++) {
        if (e == 1 && j == 0) { /* row-only coupling: A_KL has it, A_LK not */
          SET(d[j], L[i], urand(&seed));
          continue;
        }
        if (e == 1 && j == 3) { /* column-only coupling */
          SET(L[i], d[j], urand(&seed));
          continue;
        }
        SET(d[j], L[i], urand(&seed));
        SET(L[i], d[j], urand(&seed));
      }
  }
  SET(n - 1, n - 1, -1.5);
  SET(kept[0], n - 1, 0.7);
  SET(n - 1, kept[0], 0.9);
#undef SET
  free(kept);
  free(lo);
}

static void mixed_free(mixed *m)
{
  free(m->a);
  free(m->pat);
  free(m->loc);
}

static csub_sparse *to_sparse(const mixed *m)
{
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  int n = m->n;
  csub_sparse_pattern_create(NULL, n, n, &p);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      if (m->pat[i + (size_t)n * j]) csub_sparse_pattern_add_entry(p, i, j);
  csub_sparse_pattern_finalize(p, &A);
  csub_sparse_pattern_free(&p);
  for (int j = 0; j < n; j++)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; q++)
      A->values[q] = m->a[A->rowind[q] + (size_t)n * j];
  return A;
}

/* Dense reference: x = A⁻¹ b (dgesv) and sign, ln|det| (dgetrf). */
static void dense_ref(const mixed *m, const double *b, double *x, int *sign, double *lad)
{
  int n = m->n;
  double *lu = malloc((size_t)n * n * sizeof *lu);
  lapack_int *piv = malloc((size_t)n * sizeof *piv);
  memcpy(lu, m->a, (size_t)n * n * sizeof *lu);
  memcpy(x, b, (size_t)n * sizeof *x);
  LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, lu, n, piv, x, n);
  int s = 1;
  double l = 0;
  for (int i = 0; i < n; i++) {
    if (lu[i + (size_t)n * i] < 0) s = -s;
    if (piv[i] != i + 1) s = -s;
    l += log(fabs(lu[i + (size_t)n * i]));
  }
  *sign = s;
  *lad = l;
  free(lu);
  free(piv);
}

static void check_against_dense(mixed *m, csub_klu_schur *ks, csub_sparse *A, unsigned seed)
{
  int n = m->n;
  double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  double *xr = malloc((size_t)n * sizeof *xr);
  for (int i = 0; i < n; i++) b[i] = urand(&seed);
  memcpy(x, b, (size_t)n * sizeof *x);
  CHECK_OK(csub_klu_schur_factor(ks, A));
  CHECK_OK(csub_klu_schur_solve(ks, x));
  int sr = 0, ss = 0;
  double lr = 0, ls = 0;
  dense_ref(m, b, xr, &sr, &lr);
  double err = 0, nrm = 0;
  for (int i = 0; i < n; i++) {
    err = fmax(err, fabs(x[i] - xr[i]));
    nrm = fmax(nrm, fabs(xr[i]));
  }
  CHECK(err <= 1e-12 * nrm);
  CHECK_OK(csub_klu_schur_det_sign(ks, &ss, &ls));
  CHECK(ss == sr);
  CHECK_CLOSE(ls, lr, 1e-12, 1e-12);
  free(b);
  free(x);
  free(xr);
}

static void test_solve_and_det(void)
{
  mixed m;
  mixed_build(&m, 12, 7u);
  csub_sparse *A = to_sparse(&m);
  csub_index largest = 0, blocks = 0;
  CHECK_OK(csub_klu_schur_largest_block(A, m.loc, &largest, &blocks));
  CHECK(largest == 3 && blocks == 13);
  csub_klu_schur *ks = NULL;
  CHECK_OK(csub_klu_schur_create(NULL, A, m.loc, 8, &ks));
  CHECK(csub_klu_schur_size(ks) == 26);
  check_against_dense(&m, ks, A, 11u);
  /* new values in the same pattern: refactorization */
  unsigned s = 99u;
  for (int j = 0; j < m.n * m.n; j++)
    if (m.pat[j]) m.a[j] *= 1.0 + 0.2 * urand(&s);
  for (int j = 0; j < m.n; j++)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; q++)
      A->values[q] = m.a[A->rowind[q] + (size_t)m.n * j];
  check_against_dense(&m, ks, A, 12u);
  csub_klu_stats st;
  csub_klu_schur_get_stats(ks, &st);
  CHECK(st.n_analyze == 1 && st.n_factor + st.n_refactor == 2 && st.n_solve == 2);
  /* a flipped sign of one local block flips the determinant */
  for (int i = 0; i < m.n * m.n; i++)
    if (i == (m.n - 1) + m.n * (m.n - 1)) m.a[i] = -m.a[i];
  A->values[csub_sparse_find(A, m.n - 1, m.n - 1)] *= -1;
  check_against_dense(&m, ks, A, 13u);
  csub_klu_schur_free(&ks);
  CHECK(ks == NULL);
  csub_klu_schur_free(&ks);
  csub_sparse_free(&A);
  mixed_free(&m);
}

/* S split into two KLU substructures (csub_klu_schur_split): a longer chain, the same
 * solutions and determinants as LAPACK, the sign flip of a local block included. */
static void test_split(void)
{
  mixed m;
  mixed_build(&m, 40, 5u);
  csub_sparse *A = to_sparse(&m);
  csub_klu_schur *ks = NULL;
  CHECK_OK(csub_klu_schur_create(NULL, A, m.loc, 8, &ks));
  if (ks == NULL) goto out;
  CHECK(csub_klu_schur_separator_size(ks) == 0);
  CHECK_OK(csub_klu_schur_split(ks, 2, 16));
  csub_index sep = csub_klu_schur_separator_size(ks);
  printf("test_klu_schur: split S of %lld unknowns, separator %lld\n",
         (long long)csub_klu_schur_size(ks), (long long)sep);
  CHECK(sep >= 1 && sep <= csub_klu_schur_size(ks) / 8);
  check_against_dense(&m, ks, A, 21u);
  unsigned s = 77u;
  for (int j = 0; j < m.n * m.n; j++)
    if (m.pat[j]) m.a[j] *= 1.0 + 0.2 * urand(&s);
  for (int j = 0; j < m.n; j++)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; q++)
      A->values[q] = m.a[A->rowind[q] + (size_t)m.n * j];
  check_against_dense(&m, ks, A, 22u);
  m.a[(m.n - 1) + (size_t)m.n * (m.n - 1)] *= -1; /* the lone local block */
  A->values[csub_sparse_find(A, m.n - 1, m.n - 1)] *= -1;
  check_against_dense(&m, ks, A, 23u);
  CHECK(csub_klu_schur_separator_size(ks) == sep); /* still split: no pivot crossed */
  csub_klu_stats st;
  csub_klu_schur_get_stats(ks, &st);
  CHECK(st.n_factor + st.n_refactor == 3);
  CHECK(csub_klu_schur_split(NULL, 2, 16) == CSUB_EINVAL);
  /* ill-scaled rows next to the separator (the chain's middle): tiny diagonals of A_KK on
   * six nodes, refactored with the old pivots or factored afresh, split or not: every
   * solution and det still equals LAPACK's */
  for (int off = 0; off < 3; off++)
    for (int side = -1; side <= 1; side += 2) {
      int node = 20 + side * off;
      for (int u = 0; u < 2; u++) {
        int v = 5 * node + u;
        m.a[v + (size_t)m.n * v] = 1e-9;
        A->values[csub_sparse_find(A, v, v)] = 1e-9;
      }
      check_against_dense(&m, ks, A, 30u + (unsigned)(off + 3 * (side + 1)));
    }
  printf("test_klu_schur: tiny diagonals near the separator: separator now %lld\n",
         (long long)csub_klu_schur_separator_size(ks));
out:
  csub_klu_schur_free(&ks);
  csub_sparse_free(&A);
  mixed_free(&m);
}

static void test_errors(void)
{
  mixed m;
  mixed_build(&m, 4, 3u);
  csub_sparse *A = to_sparse(&m);
  csub_klu_schur *ks = NULL;
  CHECK(csub_klu_schur_create(NULL, A, m.loc, 2, &ks) == CSUB_EINPUT && ks == NULL);
  CHECK_OK(csub_klu_schur_create(NULL, A, m.loc, 3, &ks));
  double b[64] = {0};
  CHECK(csub_klu_schur_solve(ks, b) == CSUB_EINVAL); /* not factored */
  /* a singular local block (zero the lone 1×1 block) */
  A->values[csub_sparse_find(A, m.n - 1, m.n - 1)] = 0;
  CHECK(csub_klu_schur_factor(ks, A) == CSUB_ESINGULAR);
  CHECK(csub_klu_schur_solve(ks, b) == CSUB_EINVAL);
  csub_klu_schur_free(&ks);
  unsigned char *all = malloc((size_t)m.n);
  memset(all, 1, (size_t)m.n);
  CHECK(csub_klu_schur_create(NULL, A, all, 100, &ks) == CSUB_EINPUT);
  free(all);
  csub_sparse_free(&A);
  mixed_free(&m);
}

int main(void)
{
  test_solve_and_det();
  test_split();
  test_errors();
  return csub_test_summary("test_klu_schur");
}
