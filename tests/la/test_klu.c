/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU wrapper tests: known solutions, det sign vs LAPACK dgetrf, refactor
 * bookkeeping and fallback, singular detection; inertia vs LAPACK dsyev and
 * the Schur-complement (Haynsworth) inertia of a saddle-point matrix. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/sparse.h"
#include "la_testutil.h"
#include "testlib.h"

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0;
}

static csub_sparse *from_dense(int n, const double *a, const char *pat)
{
  return la_test_from_dense(n, a, pat, 0);
}

static void test_known_solution(void)
{
  /* Tridiagonal (−1, 2, −1) with x_i = i²: b_i = −(i−1)² + 2i² − (i+1)² = −2 inside,
   * b_0 = 0 − 1 = −1 ... computed analytically per row. */
  const int n = 40;
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  csub_klu *k = NULL;
  CHECK_OK(csub_sparse_pattern_create(NULL, n, n, &p));
  for (int e = 0; e < n - 1; ++e) {
    csub_index d[2] = {e, e + 1};
    CHECK_OK(csub_sparse_pattern_add_block(p, 2, d));
  }
  CHECK_OK(csub_sparse_pattern_finalize(p, &A));
  for (int i = 0; i < n; ++i) {
    A->values[csub_sparse_find(A, i, i)] = 2.0;
    if (i > 0) A->values[csub_sparse_find(A, i, i - 1)] = -1.0;
    if (i + 1 < n) A->values[csub_sparse_find(A, i, i + 1)] = -1.0;
  }
  double b[80];
  for (int i = 0; i < n; ++i) {
    double xi = (double)i * i;
    double xm = i > 0 ? (double)(i - 1) * (i - 1) : 0.0;
    double xp = i + 1 < n ? (double)(i + 1) * (i + 1) : 0.0;
    b[i] = 2 * xi - xm - xp;
    b[n + i] = 2.0 * b[i]; /* second rhs: 2x */
  }
  CHECK_OK(csub_klu_create(NULL, A, &k));
  CHECK_OK(csub_klu_factor(k, A));
  CHECK_OK(csub_klu_solve(k, b, 2));
  for (int i = 0; i < n; ++i) {
    CHECK_CLOSE(b[i], (double)i * i, 1e-12, 1e-10);
    CHECK_CLOSE(b[n + i], 2.0 * i * i, 1e-12, 1e-10);
  }
  /* det of tridiag(−1,2,−1) of order n is n + 1 */
  int sign = 0;
  double lad = 0;
  CHECK_OK(csub_klu_det_sign(k, &sign, &lad));
  CHECK(sign == 1);
  CHECK_CLOSE(lad, log(n + 1.0), 1e-12, 0);
  double rc = 0;
  CHECK_OK(csub_klu_rcond(k, &rc));
  CHECK(rc > 0 && rc <= 1);
  csub_klu_free(&k);
  CHECK(k == NULL);
  csub_klu_free(&k);
  csub_sparse_free(&A);
  csub_sparse_pattern_free(&p);
}

static void test_det_vs_lapack_and_transpose(void)
{
  unsigned s = 2024u;
  int nneg = 0;
  for (int t = 0; t < 40; ++t) {
    int n = 1 + t % 13;
    double *a = malloc(sizeof(double) * n * n), *lu = malloc(sizeof(double) * n * n);
    char *pat = malloc((size_t)n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        pat[i + n * j] = (i == j) || urand(&s) < 0.35;
        a[i + n * j] = pat[i + n * j] ? 2.0 * urand(&s) - 1.0 : 0.0;
      }
    /* random sign flips of whole rows give many negative determinants */
    memcpy(lu, a, sizeof(double) * n * n);
    lapack_int *ipiv = malloc(sizeof(lapack_int) * n);
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, lu, n, ipiv);
    CHECK(info == 0);
    int sref = 1;
    double lref = 0;
    for (int i = 0; i < n; ++i) {
      if (ipiv[i] != i + 1) sref = -sref;
      if (lu[i + n * i] < 0) sref = -sref;
      lref += log(fabs(lu[i + n * i]));
    }
    if (sref < 0) nneg++;
    csub_sparse *A = from_dense(n, a, pat);
    csub_klu *k = NULL;
    CHECK_OK(csub_klu_create(NULL, A, &k));
    CHECK_OK(csub_klu_factor(k, A));
    int sg = 0;
    double lad = 0;
    CHECK_OK(csub_klu_det_sign(k, &sg, &lad));
    CHECK(sg == sref);
    CHECK_CLOSE(lad, lref, 1e-10, 1e-10);
    /* transpose solve: Aᵀ x = b with x random, b = Aᵀ x computed densely */
    double *x = malloc(sizeof(double) * n), *bt = malloc(sizeof(double) * n);
    for (int i = 0; i < n; ++i) x[i] = urand(&s);
    for (int j = 0; j < n; ++j) {
      bt[j] = 0;
      for (int i = 0; i < n; ++i) bt[j] += a[i + n * j] * x[i];
    }
    CHECK_OK(csub_klu_solve_transpose(k, bt, 1));
    double err = 0;
    for (int i = 0; i < n; ++i) err = fmax(err, fabs(bt[i] - x[i]));
    CHECK(err < 1e-8);
    csub_klu_free(&k);
    csub_sparse_free(&A);
    free(x);
    free(bt);
    free(ipiv);
    free(a);
    free(lu);
    free(pat);
  }
  CHECK(nneg >= 5);
  printf("  det tests with negative determinant: %d of 40\n", nneg);
}

static void test_refactor_and_singular(void)
{
  /* 3x3 full pattern; the first values make the (0,0) pivot natural. */
  double a1[9] = {4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2}; /* column-major, SPD */
  csub_sparse *A = from_dense(3, a1, NULL);
  csub_klu *k = NULL;
  CHECK_OK(csub_klu_create(NULL, A, &k));
  CHECK_OK(csub_klu_factor(k, A));
  /* new values, same pattern: refactor, analysis kept */
  double a2[9] = {5, 1, 0.3, 1, 4, 0.1, 0.3, 0.1, 3};
  memcpy(A->values, a2, sizeof a2);
  CHECK_OK(csub_klu_factor(k, A));
  double b[3] = {1, 2, 3}, x[3];
  /* reference by Cramer's rule */
  double det = a2[0] * (a2[4] * a2[8] - a2[7] * a2[5]) - a2[3] * (a2[1] * a2[8] - a2[7] * a2[2]) +
               a2[6] * (a2[1] * a2[5] - a2[4] * a2[2]);
  for (int c = 0; c < 3; ++c) {
    double m[9];
    memcpy(m, a2, sizeof m);
    for (int i = 0; i < 3; ++i) m[i + 3 * c] = b[i];
    x[c] = (m[0] * (m[4] * m[8] - m[7] * m[5]) - m[3] * (m[1] * m[8] - m[7] * m[2]) +
            m[6] * (m[1] * m[5] - m[4] * m[2])) /
           det;
  }
  CHECK_OK(csub_klu_solve(k, b, 1));
  for (int i = 0; i < 3; ++i) CHECK_CLOSE(b[i], x[i], 1e-13, 1e-14);
  csub_klu_stats st;
  csub_klu_get_stats(k, &st);
  CHECK(st.n_analyze == 1 && st.n_factor == 1 && st.n_refactor == 1 && st.n_refactor_fallback == 0);
  /* values whose old pivot is now zero: refactor fails → fresh factor */
  for (int i = 0; i < 9; ++i) A->values[i] = a2[i];
  A->values[csub_sparse_find(A, 0, 0)] = 0.0;
  A->values[csub_sparse_find(A, 1, 1)] = 0.0;
  A->values[csub_sparse_find(A, 2, 2)] = 0.0;
  CHECK_OK(csub_klu_factor(k, A));
  csub_klu_get_stats(k, &st);
  CHECK(st.n_analyze == 1 && st.n_factor == 2 && st.n_refactor == 2 && st.n_refactor_fallback == 1);
  double b2[3] = {1, 1, 1}, r[3];
  CHECK_OK(csub_klu_solve(k, b2, 1));
  csub_sparse_matvec(A, b2, r);
  for (int i = 0; i < 3; ++i) CHECK_CLOSE(r[i], 1.0, 1e-13, 1e-13);
  /* numerically singular: column 2 = column 0 + column 1 */
  double as[9] = {1, 2, 3, 4, 5, 6, 5, 7, 9};
  memcpy(A->values, as, sizeof as);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_klu *k2 = NULL;
  CHECK_OK(csub_klu_create(ctx, A, &k2));
  int st2 = csub_klu_factor(k2, A);
  /* exact cancellation may leave a rounding-size pivot; either singular or tiny rcond */
  if (st2 == CSUB_OK) {
    double rc;
    CHECK_OK(csub_klu_rcond(k2, &rc));
    CHECK(rc < 1e-14);
  } else {
    CHECK(st2 == CSUB_ESINGULAR);
    CHECK(strstr(csub_context_last_error(ctx), "column") != NULL);
  }
  csub_klu_free(&k2);
  /* structurally + numerically singular: column 1 entirely zero */
  double az[9] = {1, 2, 3, 0, 0, 0, 5, 7, 10};
  memcpy(A->values, az, sizeof az);
  CHECK_OK(csub_klu_create(ctx, A, &k2));
  CHECK(csub_klu_factor(k2, A) == CSUB_ESINGULAR);
  CHECK(strstr(csub_context_last_error(ctx), "column 1 ") != NULL);
  printf("  singular message: %s\n", csub_context_last_error(ctx));
  double bb[3] = {1, 1, 1};
  CHECK(csub_klu_solve(k2, bb, 1) == CSUB_EINVAL); /* no factorization held */
  /* a different pattern is refused */
  csub_sparse *Bd = NULL;
  double ad[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  char pd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Bd = from_dense(3, ad, pd);
  CHECK(csub_klu_factor(k2, Bd) == CSUB_EINPUT);
  csub_sparse_free(&Bd);
  csub_klu_free(&k2);
  csub_context_free(&ctx);
  csub_klu_free(&k);
  csub_sparse_free(&A);
}

static void test_inertia(void)
{
  unsigned s = 31u;
  /* random symmetric matrices: count of negative eigenvalues vs LAPACK dsyev */
  for (int t = 0; t < 20; ++t) {
    int n = 2 + t * 3;
    double *a = malloc(sizeof(double) * n * n), *w = malloc(sizeof(double) * n);
    double *e = malloc(sizeof(double) * n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= j; ++i) a[i + n * j] = a[j + n * i] = 2 * urand(&s) - 1;
    memcpy(e, a, sizeof(double) * n * n);
    CHECK(LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'L', n, e, n, w) == 0);
    csub_index ref = 0;
    for (int i = 0; i < n; ++i) ref += w[i] < 0;
    csub_sparse *A = from_dense(n, a, NULL);
    csub_index neg = -1, zero = -1, pos = -1;
    CHECK_OK(csub_sparse_inertia_dense(NULL, A, &neg, &zero, &pos));
    CHECK(neg == ref && zero == 0 && pos == n - ref);
    /* det sign parity agrees with the count of negative eigenvalues */
    csub_klu *k = NULL;
    int sg;
    CHECK_OK(csub_klu_create(NULL, A, &k));
    CHECK_OK(csub_klu_factor(k, A));
    CHECK_OK(csub_klu_det_sign(k, &sg, NULL));
    CHECK(sg == ((ref % 2) ? -1 : 1));
    csub_klu_free(&k);
    csub_sparse_free(&A);
    free(a);
    free(w);
    free(e);
  }
  /* saddle point [[Kuu, Gᵀ], [G, −H]] with Kuu, H SPD: inertia (n_s, 0, n_u) */
  const int nu = 30, ns = 12, n = nu + ns;
  double *a = calloc((size_t)n * n, sizeof(double));
  for (int i = 0; i < nu; ++i) {
    a[i + n * i] = 2.0 + urand(&s);
    if (i > 0) a[i + n * (i - 1)] = a[i - 1 + n * i] = -0.5;
  }
  for (int i = 0; i < ns; ++i) a[nu + i + n * (nu + i)] = -(0.01 + urand(&s));
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < nu; ++j)
      if (urand(&s) < 0.3) a[nu + i + n * j] = a[j + n * (nu + i)] = 10 * (urand(&s) - 0.5);
  csub_sparse *A = from_dense(n, a, NULL);
  csub_index neg, zero, pos;
  CHECK_OK(csub_sparse_inertia_dense(NULL, A, &neg, &zero, &pos));
  CHECK(neg == ns && zero == 0 && pos == nu);
  /* zero eigenvalues: diag(1, 0, −2, 0) */
  double d4[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, -2, 0, 0, 0, 0, 0};
  csub_sparse *Dm = from_dense(4, d4, NULL);
  CHECK_OK(csub_sparse_inertia_dense(NULL, Dm, &neg, &zero, &pos));
  CHECK(neg == 1 && zero == 2 && pos == 1);
  /* nonsymmetric input refused */
  Dm->values[1] = 0.5;
  CHECK(csub_sparse_inertia_dense(NULL, Dm, &neg, &zero, &pos) == CSUB_EINPUT);
  csub_sparse_free(&Dm);
  csub_sparse_free(&A);
  free(a);
}

int main(void)
{
  test_known_solution();
  test_det_vs_lapack_and_transpose();
  test_refactor_and_singular();
  test_inertia();
  return csub_test_summary("test_klu");
}
