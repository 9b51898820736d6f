/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Eigen tests: 1-D Laplacian (closed form), generalized problem vs LAPACK dsygv,
 * saddle-point problem with massless unknowns vs the condensed dense problem,
 * buckling of rigid-link columns (closed form) in plain and mixed form. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/eigen.h"
#include "la_testutil.h"
#include "testlib.h"

#define PI 3.14159265358979323846

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0;
}

static csub_sparse *from_dense(int n, const double *a) { return la_test_from_dense(n, a, NULL, 1); }

/* Second-difference matrix S = tridiag(−1, 2, −1) of order n, dense column-major. */
static double *second_difference(int n)
{
  double *a = calloc((size_t)n * n, sizeof *a);
  for (int i = 0; i < n; ++i) {
    a[i + n * i] = 2.0;
    if (i > 0) a[i + n * (i - 1)] = a[i - 1 + n * i] = -1.0;
  }
  return a;
}

static int cmp_dbl(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void test_laplacian_standard(void)
{
  const int n = 100, nev = 6;
  double *a = second_difference(n);
  csub_sparse *K = from_dense(n, a);
  double lam[6], *X = malloc(sizeof(double) * n * nev);
  csub_eigen_stats st;
  CHECK_OK(csub_eigen_shift_invert(NULL, K, NULL, 0.0, nev, NULL, lam, X, &st));
  for (int k = 0; k < nev; ++k) {
    CHECK_CLOSE(lam[k], 2 - 2 * cos((k + 1) * PI / (n + 1)), 1e-10, 1e-13);
    /* eigenvector ∝ sin(kπi/(n+1)), unit norm: |<x, s>| = 1 */
    double dotp = 0, ns = 0;
    for (int i = 0; i < n; ++i) {
      double s = sin((k + 1) * PI * (i + 1) / (n + 1));
      dotp += X[i + (size_t)n * k] * s;
      ns += s * s;
    }
    CHECK_CLOSE(fabs(dotp) / sqrt(ns), 1.0, 1e-9, 0);
  }
  CHECK(st.max_rel_residual < 1e-10);
  printf("  laplacian: restarts = %d, op = %d, residual = %.2e\n", st.n_restarts, st.n_op,
         st.max_rel_residual);
  /* interior shift: K − I is indefinite; the 4 values nearest 1.0 */
  double all[100];
  for (int k = 0; k < n; ++k) all[k] = 2 - 2 * cos((k + 1) * PI / (n + 1));
  double want[4];
  int used[100] = {0};
  for (int m = 0; m < 4; ++m) {
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (!used[k] && (best < 0 || fabs(all[k] - 1.0) < fabs(all[best] - 1.0))) best = k;
    used[best] = 1;
    want[m] = all[best];
  }
  qsort(want, 4, sizeof(double), cmp_dbl);
  CHECK_OK(csub_eigen_shift_invert(NULL, K, NULL, 1.0, 4, NULL, lam, NULL, &st));
  for (int m = 0; m < 4; ++m) CHECK_CLOSE(lam[m], want[m], 1e-10, 1e-12);
  /* bad nev */
  CHECK(csub_eigen_shift_invert(NULL, K, NULL, 0.0, n, NULL, lam, NULL, NULL) == CSUB_EINPUT);
  csub_sparse_free(&K);
  free(a);
  free(X);
}

/* Free-free bar (singular K) with both ends masked out: the fixed-fixed
 * spectrum, and a generalized problem with diagonal M against LAPACK dsygv. */
static void test_generalized_and_mask(void)
{
  unsigned s = 5u;
  const int n = 62, nev = 5; /* nodes 0..61, ends fixed → 60 free */
  double *a = calloc((size_t)n * n, sizeof *a);
  for (int e = 0; e + 1 < n; ++e) {
    a[e + n * e] += 1;
    a[e + 1 + n * (e + 1)] += 1;
    a[e + n * (e + 1)] -= 1;
    a[e + 1 + n * e] -= 1;
  }
  csub_sparse *K = from_dense(n, a);
  csub_index mask[62];
  for (int i = 0; i < n; ++i) mask[i] = (i != 0 && i != n - 1);
  double lam[5], X[62 * 5];
  CHECK_OK(csub_eigen_shift_invert(NULL, K, NULL, -0.01, nev, mask, lam, X, NULL));
  for (int k = 0; k < nev; ++k)
    CHECK_CLOSE(lam[k], 2 - 2 * cos((k + 1) * PI / (n - 1)), 1e-10, 1e-13);
  for (int k = 0; k < nev; ++k) CHECK(X[0 + n * k] == 0.0 && X[n - 1 + n * k] == 0.0);
  /* without mask K is singular at σ = 0: reported */
  csub_context *ctx = NULL;
  csub_context_create(&ctx);
  CHECK(csub_eigen_shift_invert(ctx, K, NULL, 0.0, nev, NULL, lam, NULL, NULL) == CSUB_ESINGULAR);
  csub_context_free(&ctx);

  /* generalized: fixed-fixed Laplacian of 60 with random diagonal M */
  const int m = 60;
  double *kd = second_difference(m), *md = calloc((size_t)m * m, sizeof *md);
  for (int i = 0; i < m; ++i) md[i + m * i] = 0.5 + urand(&s);
  csub_sparse *Ks = from_dense(m, kd), *Ms = from_dense(m, md);
  double *kk = malloc(sizeof(double) * m * m), *mm = malloc(sizeof(double) * m * m), w[60];
  memcpy(kk, kd, sizeof(double) * m * m);
  memcpy(mm, md, sizeof(double) * m * m);
  CHECK(LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'N', 'L', m, kk, m, mm, m, w) == 0);
  double *Xg = malloc(sizeof(double) * m * nev);
  csub_eigen_stats st;
  CHECK_OK(csub_eigen_shift_invert(NULL, Ks, Ms, 0.0, nev, NULL, lam, Xg, &st));
  for (int k = 0; k < nev; ++k) CHECK_CLOSE(lam[k], w[k], 1e-10, 1e-13);
  /* M-orthonormal vectors */
  for (int k = 0; k < nev; ++k)
    for (int l = 0; l < nev; ++l) {
      double g = 0;
      for (int i = 0; i < m; ++i) g += Xg[i + m * k] * md[i + m * i] * Xg[i + m * l];
      CHECK_CLOSE(g, k == l ? 1.0 : 0.0, 0, 1e-10);
    }
  CHECK(st.max_rel_residual < 1e-10);
  free(Xg);
  free(kk);
  free(mm);
  free(kd);
  free(md);
  csub_sparse_free(&Ks);
  csub_sparse_free(&Ms);
  csub_sparse_free(&K);
  free(a);
}

/* K = [[Kuu, Gᵀ], [G, −H]], M = [[Muu, 0], [0, 0]]: eigenvalues of the
 * condensed (Kuu + Gᵀ H⁻¹ G) x = λ Muu x (dense dsygv). */
static void test_saddle_point(void)
{
  unsigned s = 77u;
  const int nu = 40, ns = 15, n = nu + ns, nev = 5;
  double *a = calloc((size_t)n * n, sizeof *a), *mm = calloc((size_t)n * n, sizeof *mm);
  double *kc = calloc((size_t)nu * nu, sizeof *kc), *mc = calloc((size_t)nu * nu, sizeof *mc);
  double *G = calloc((size_t)ns * nu, sizeof *G), h[15];
  for (int i = 0; i < nu; ++i) {
    a[i + n * i] = 2.0 + 0.1 * urand(&s);
    if (i > 0) a[i + n * (i - 1)] = a[i - 1 + n * i] = -1.0;
    mm[i + n * i] = 0.5 + urand(&s);
  }
  for (int r = 0; r < ns; ++r) {
    h[r] = 0.2 + urand(&s);
    for (int c = 0; c < nu; ++c)
      if (urand(&s) < 0.15) G[r + ns * c] = 2 * urand(&s) - 1;
  }
  for (int r = 0; r < ns; ++r)
    for (int c = 0; c < nu; ++c) a[nu + r + n * c] = a[c + n * (nu + r)] = G[r + ns * c];
  for (int r = 0; r < ns; ++r) a[nu + r + n * (nu + r)] = -h[r];
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nu; ++j) {
      double v = a[i + n * j];
      for (int r = 0; r < ns; ++r) v += G[r + ns * i] * G[r + ns * j] / h[r];
      kc[i + nu * j] = v;
      mc[i + nu * j] = mm[i + n * j];
    }
  double w[40];
  CHECK(LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'N', 'L', nu, kc, nu, mc, nu, w) == 0);
  csub_sparse *K = from_dense(n, a), *M = from_dense(n, mm);
  CHECK(M->nnz == nu); /* zero mass rows for the stress unknowns */
  double lam[5], *X = malloc(sizeof(double) * n * nev);
  csub_eigen_stats st;
  CHECK_OK(csub_eigen_shift_invert(NULL, K, M, 0.0, nev, NULL, lam, X, &st));
  for (int k = 0; k < nev; ++k) CHECK_CLOSE(lam[k], w[k], 1e-10, 1e-12);
  for (int k = 0; k < nev; ++k) {
    /* M-normalized, and the stress part satisfies G u − H s = 0 */
    double g = 0, err = 0;
    const double *x = X + (size_t)n * k;
    for (int i = 0; i < nu; ++i) g += x[i] * mm[i + n * i] * x[i];
    CHECK_CLOSE(g, 1.0, 1e-12, 0);
    for (int r = 0; r < ns; ++r) {
      double v = -h[r] * x[nu + r];
      for (int c = 0; c < nu; ++c) v += G[r + ns * c] * x[c];
      err = fmax(err, fabs(v));
    }
    CHECK(err < 1e-10);
  }
  CHECK(st.max_rel_residual < 1e-10);
  /* a shift between λ3 and λ4: the 5 nearest, ascending */
  double sigma = 0.5 * (w[3] + w[4]);
  CHECK_OK(csub_eigen_shift_invert(NULL, K, M, sigma, 2, NULL, lam, NULL, NULL));
  CHECK_CLOSE(lam[0], w[3], 1e-10, 1e-12);
  CHECK_CLOSE(lam[1], w[4], 1e-10, 1e-12);
  free(X);
  csub_sparse_free(&K);
  csub_sparse_free(&M);
  free(a);
  free(mm);
  free(kc);
  free(mc);
  free(G);
}

/* Rigid-link column: n+1 links of length L, rotational springs k at the n
 * inner hinges, pinned ends, axial load P. Small deflections w (n dofs):
 *   U = ½ (k/L²) wᵀS²w,  load work ½ (P/L) wᵀSw,
 * so (A + P B) w = 0 with A = (k/L²) S², B = −S/L and the exact critical loads
 * P_j = (k/L) (2 − 2 cos(jπ/(n+1))) (n = 2: k/L and 3k/L, the classic
 * two-degree-of-freedom column). Mixed (Hellinger–Reissner) form with hinge
 * moments m = (k/L) S w: z = [w; m], A = [[0, S/L], [S/L, −I/k]], B = [[−S/L, 0], [0, 0]]. */
static void check_column(int n, int nev, int mixed)
{
  const double k = 3.0, L = 0.5;
  int N = mixed ? 2 * n : n;
  double *S = second_difference(n);
  double *a = calloc((size_t)N * N, sizeof *a), *b = calloc((size_t)N * N, sizeof *b);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      b[i + N * j] = -S[i + n * j] / L;
      if (mixed) {
        a[i + N * (n + j)] = a[n + j + N * i] = S[i + n * j] / L; /* S symmetric */
      } else {
        double v = 0;
        for (int l = 0; l < n; ++l) v += S[i + n * l] * S[l + n * j];
        a[i + N * j] = k / (L * L) * v;
      }
    }
  if (mixed)
    for (int i = 0; i < n; ++i) a[n + i + N * (n + i)] = -1.0 / k;
  csub_sparse *A = from_dense(N, a), *B = from_dense(N, b);
  double *lf = malloc(sizeof(double) * nev), *modes = malloc(sizeof(double) * N * nev);
  csub_eigen_stats st;
  CHECK_OK(csub_eigen_buckling(NULL, A, B, nev, NULL, lf, modes, &st));
  for (int j = 0; j < nev; ++j) {
    double want = k / L * (2 - 2 * cos((j + 1) * PI / (n + 1)));
    CHECK_CLOSE(lf[j], want, 1e-10, 0);
    /* buckled shape ∝ sin(jπi/(n+1)) in the deflections */
    double dp = 0, nw = 0, ns = 0;
    for (int i = 0; i < n; ++i) {
      double sv = sin((j + 1) * PI * (i + 1) / (n + 1));
      dp += modes[i + (size_t)N * j] * sv;
      nw += modes[i + (size_t)N * j] * modes[i + (size_t)N * j];
      ns += sv * sv;
    }
    CHECK_CLOSE(fabs(dp) / sqrt(nw * ns), 1.0, 1e-9, 0);
  }
  CHECK(st.max_rel_residual < 1e-10);
  printf("  column n = %d%s nev = %d: P1 L/k = %.15g (dense fallback %d, complex %d)\n", n,
         mixed ? " mixed" : "", nev, lf[0] * L / k, st.dense_fallback, st.n_complex);
  free(lf);
  free(modes);
  csub_sparse_free(&A);
  csub_sparse_free(&B);
  free(a);
  free(b);
  free(S);
}

static void test_buckling(void)
{
  check_column(2, 2, 0); /* dense path: P = k/L, 3k/L */
  check_column(2, 2, 1);
  check_column(5, 1, 0); /* ARPACK path */
  check_column(5, 3, 0);
  check_column(5, 2, 1);
  check_column(40, 4, 0);
  check_column(40, 4, 1);
  /* sign order: A = diag(1..8), B = diag(−1, +1, ...): λ = 1, −2, 3, −4, ... */
  const int n = 8;
  double a[64] = {0}, b[64] = {0};
  for (int i = 0; i < n; ++i) {
    a[i + n * i] = i + 1.0;
    b[i + n * i] = (i % 2) ? 1.0 : -1.0;
  }
  csub_sparse *A = from_dense(n, a), *B = from_dense(n, b);
  double lf[3];
  csub_eigen_stats st;
  CHECK_OK(csub_eigen_buckling(NULL, A, B, 3, NULL, lf, NULL, &st));
  CHECK_CLOSE(lf[0], 1.0, 1e-12, 0);
  CHECK_CLOSE(lf[1], 3.0, 1e-12, 0);
  CHECK_CLOSE(lf[2], 5.0, 1e-12, 0);
  /* all factors negative → negatives in ascending magnitude */
  for (int i = 0; i < n; ++i) b[i + n * i] = 1.0;
  csub_sparse_free(&B);
  B = from_dense(n, b);
  CHECK_OK(csub_eigen_buckling(NULL, A, B, 2, NULL, lf, NULL, &st));
  CHECK_CLOSE(lf[0], -1.0, 1e-12, 0);
  CHECK_CLOSE(lf[1], -2.0, 1e-12, 0);
  /* singular A is reported */
  A->values[0] = 0.0;
  CHECK(csub_eigen_buckling(NULL, A, B, 2, NULL, lf, NULL, &st) == CSUB_ESINGULAR);
  csub_sparse_free(&A);
  csub_sparse_free(&B);
}

int main(void)
{
  test_laplacian_standard();
  test_generalized_and_mask();
  test_saddle_point();
  test_buckling();
  return csub_test_summary("test_eigen");
}
