/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_factor on every backend against dense LAPACK: solutions (dgesv residuals), det
 * sign and ln|det| (dgetrf), inertia (dsytrf through csub_sparse_inertia_dense, and the
 * exact inertia (n_pos, n_neg) = (n, m) of a saddle point [K B; Bᵀ 0] with K > 0 and B
 * of full rank m), null pivots of singular matrices (graph Laplacians: one zero
 * eigenvalue per connected component), refactorization with new values, bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "corosub/factor.h"
#include "la_testutil.h"
#include "testlib.h"

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0 - 0.5;
}

/* Random sparse symmetric matrix with diagonal of random sign: indefinite. */
static void random_symmetric(int n, double density, unsigned seed, double *a, char *pat)
{
  memset(a, 0, sizeof(double) * n * n);
  memset(pat, 0, (size_t)n * n);
  for (int j = 0; j < n; ++j) {
    a[j + n * j] = 4.0 * urand(&seed);
    pat[j + n * j] = 1;
    for (int i = j + 1; i < n; ++i)
      if (urand(&seed) + 0.5 < density || i == j + 1) {
        double v = urand(&seed);
        a[i + n * j] = a[j + n * i] = v;
        pat[i + n * j] = pat[j + n * i] = 1;
      }
  }
}

/* Dense reference: sign and ln|det| from dgetrf's U and row swaps. */
static void dense_det(int n, const double *a, int *sign, double *lad)
{
  double *lu = malloc(sizeof(double) * n * n);
  lapack_int *ipiv = malloc(sizeof *ipiv * n);
  memcpy(lu, a, sizeof(double) * n * n);
  LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, lu, n, ipiv);
  int s = 1;
  double l = 0;
  for (int k = 0; k < n; ++k) {
    double u = lu[k + n * k];
    if (u < 0) s = -s;
    if (ipiv[k] != k + 1) s = -s;
    l += log(fabs(u));
  }
  *sign = s;
  *lad = l;
  free(lu);
  free(ipiv);
}

/* Solve with nrhs = 3 and compare with dgesv; det against dgetrf; inertia against dsytrf
 * (symmetric kinds of backends that count) or CSUB_EUNAVAIL. */
static void check_backend(csub_factor_backend b, csub_factor_kind kind, int n, const double *a,
                          const char *pat, const char *what)
{
  csub_sparse *A = la_test_from_dense(n, a, pat, 0);
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = b;
  o.kind = kind;
  csub_factor *f = NULL;
  CHECK_OK(csub_factor_create(NULL, A, &o, &f));
  CHECK(csub_factor_get_backend(f) == b);
  CHECK(csub_factor_size(f) == n);
  CHECK_OK(csub_factor_factor(f, A));
  const int nrhs = 3;
  double *x = malloc(sizeof(double) * n * nrhs), *xr = malloc(sizeof(double) * n * nrhs);
  double *ad = malloc(sizeof(double) * n * n);
  lapack_int *ipiv = malloc(sizeof *ipiv * n);
  unsigned seed = 99;
  for (int i = 0; i < n * nrhs; ++i) x[i] = xr[i] = urand(&seed);
  memcpy(ad, a, sizeof(double) * n * n);
  LAPACKE_dgesv(LAPACK_COL_MAJOR, n, nrhs, ad, n, ipiv, xr, n);
  CHECK_OK(csub_factor_solve(f, x, nrhs));
  double err = 0, mx = 0;
  for (int i = 0; i < n * nrhs; ++i) {
    err = fmax(err, fabs(x[i] - xr[i]));
    mx = fmax(mx, fabs(xr[i]));
  }
  printf("test_factor: %-5s %-28s solve err %.2e of %.2e\n", csub_factor_backend_name(b), what, err,
         mx);
  CHECK(err <= 1e-9 * mx);
  int s = 0, sr = 0;
  double lad = 0, ladr = 0;
  CHECK_OK(csub_factor_det(f, &s, &lad));
  dense_det(n, a, &sr, &ladr);
  CHECK(s == sr);
  CHECK_CLOSE(lad, ladr, 1e-10, 1e-10);
  csub_index neg = -1, zero = -1, pos = -1;
  int rc = csub_factor_inertia(f, &neg, &zero, &pos);
  if (b == CSUB_FACTOR_MUMPS && kind == CSUB_FACTOR_SYMMETRIC_INDEFINITE) {
    csub_index nr = 0, zr = 0, pr = 0;
    CHECK_OK(rc);
    CHECK_OK(csub_sparse_inertia_dense(NULL, A, &nr, &zr, &pr));
    printf("test_factor: %-5s %-28s inertia (%lld, %lld, %lld), dense (%lld, %lld, %lld)\n",
           csub_factor_backend_name(b), what, (long long)neg, (long long)zero, (long long)pos,
           (long long)nr, (long long)zr, (long long)pr);
    CHECK(neg == nr && zero == zr && pos == pr);
    CHECK(s == ((neg % 2) ? -1 : 1)); /* det sign = (−1)^n_neg */
  } else {
    CHECK(rc == CSUB_EUNAVAIL);
    CHECK(neg == -1 && zero == -1 && pos == -1);
  }
  csub_factor_stats st;
  csub_factor_get_stats(f, &st);
  CHECK(st.n_analyze == 1 && st.n_factor == 1 && st.n_solve == 1);
  free(x);
  free(xr);
  free(ad);
  free(ipiv);
  csub_factor_free(&f);
  CHECK(f == NULL);
  csub_sparse_free(&A);
}

static const csub_factor_backend backends[] = {CSUB_FACTOR_KLU, CSUB_FACTOR_MUMPS};

static void test_random_symmetric(void)
{
  const int n = 80;
  double *a = malloc(sizeof(double) * n * n);
  char *pat = malloc((size_t)n * n);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    random_symmetric(n, 0.06, seed, a, pat);
    for (int k = 0; k < 2; ++k) {
      check_backend(backends[k], CSUB_FACTOR_SYMMETRIC_INDEFINITE, n, a, pat,
                    "random symmetric indefinite");
      check_backend(backends[k], CSUB_FACTOR_UNSYMMETRIC, n, a, pat, "random symmetric as LU");
    }
  }
  /* unsymmetric values on a symmetric pattern: LU only */
  unsigned seed = 7;
  for (int q = 0; q < n * n; ++q)
    if (pat[q]) a[q] += 0.3 * urand(&seed);
  for (int k = 0; k < 2; ++k)
    check_backend(backends[k], CSUB_FACTOR_UNSYMMETRIC, n, a, pat, "random unsymmetric");
  free(a);
  free(pat);
}

/* [K B; Bᵀ 0]: K = tridiag(−1, 4, −1) > 0 of order nk, B nk × m sparse of full rank m
 * (a unit entry in row 2c of column c plus random ones): inertia (nk, 0, m) exactly. */
static void test_saddle_point(void)
{
  const int nk = 60, m = 25, n = nk + m;
  double *a = calloc((size_t)n * n, sizeof *a);
  char *pat = calloc((size_t)n * n, 1);
  unsigned seed = 5;
  for (int i = 0; i < nk; ++i) {
    a[i + n * i] = 4;
    pat[i + n * i] = 1;
    if (i + 1 < nk) {
      a[i + 1 + n * i] = a[i + n * (i + 1)] = -1;
      pat[i + 1 + n * i] = pat[i + n * (i + 1)] = 1;
    }
  }
  for (int c = 0; c < m; ++c) {
    int j = nk + c;
    for (int i = 0; i < nk; ++i) {
      double v = i == 2 * c ? 1.0 : (urand(&seed) > 0.4 ? urand(&seed) : 0.0);
      if (v != 0.0) {
        a[i + n * j] = a[j + n * i] = v;
        pat[i + n * j] = pat[j + n * i] = 1;
      }
    }
    pat[j + n * j] = 1; /* stored zero: the pattern of a mixed element's stress block */
  }
  for (int k = 0; k < 2; ++k)
    check_backend(backends[k], CSUB_FACTOR_SYMMETRIC_INDEFINITE, n, a, pat, "saddle point");
  csub_sparse *A = la_test_from_dense(n, a, pat, 0);
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = CSUB_FACTOR_MUMPS;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  csub_factor *f = NULL;
  csub_index neg = 0, zero = 0, pos = 0;
  CHECK_OK(csub_factor_create(NULL, A, &o, &f));
  CHECK_OK(csub_factor_factor(f, A));
  CHECK_OK(csub_factor_inertia(f, &neg, &zero, &pos));
  CHECK(neg == m && zero == 0 && pos == nk); /* Haynsworth: In(K) + In(−Bᵀ K⁻¹ B) */
  /* refactor with K shifted by −σ: the shifted tridiagonal has eigenvalues
   * 4 − σ − 2 cos(kπ/(nk+1)); with σ = 4 exactly half of them are negative, and the
   * displacement block's count changes while m stays (checked against dense) */
  for (csub_index j = 0; j < nk; ++j) A->values[csub_sparse_find(A, j, j)] -= 4.0 + 1e-3;
  CHECK_OK(csub_factor_factor(f, A));
  csub_index nr = 0, zr = 0, pr = 0;
  CHECK_OK(csub_factor_inertia(f, &neg, &zero, &pos));
  CHECK_OK(csub_sparse_inertia_dense(NULL, A, &nr, &zr, &pr));
  printf("test_factor: shifted saddle point: inertia (%lld, %lld, %lld), dense (%lld, %lld, "
         "%lld)\n",
         (long long)neg, (long long)zero, (long long)pos, (long long)nr, (long long)zr,
         (long long)pr);
  CHECK(neg == nr && zero == zr && pos == pr);
  CHECK(neg > m);
  csub_factor_stats st;
  csub_factor_get_stats(f, &st);
  CHECK(st.n_analyze == 1 && st.n_factor == 2);
  CHECK(st.n_null_pivots == 0 && st.nnz_factors > 0);
  csub_factor_free(&f);
  csub_sparse_free(&A);
  free(a);
  free(pat);
}

/* Laplacians of `parts` disconnected paths of 20 nodes: singular with one zero
 * eigenvalue per component; MUMPS counts them as null pivots, KLU reports singular. */
static void test_singular(int parts)
{
  const int len = 20, n = parts * len;
  double *a = calloc((size_t)n * n, sizeof *a);
  char *pat = calloc((size_t)n * n, 1);
  for (int p = 0; p < parts; ++p)
    for (int e = 0; e + 1 < len; ++e) {
      int i = p * len + e, j = i + 1;
      a[i + n * i] += 1;
      a[j + n * j] += 1;
      a[i + n * j] -= 1;
      a[j + n * i] -= 1;
      pat[i + n * i] = pat[j + n * j] = pat[i + n * j] = pat[j + n * i] = 1;
    }
  csub_sparse *A = la_test_from_dense(n, a, pat, 0);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  for (int k = 0; k < 2; ++k) {
    csub_factor_options o;
    csub_factor_options_default(&o);
    o.backend = backends[k];
    o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
    csub_factor *f = NULL;
    CHECK_OK(csub_factor_create(ctx, A, &o, &f));
    CHECK(csub_factor_factor(f, A) == CSUB_ESINGULAR);
    printf("test_factor: %-5s singular (%d components): %s\n", csub_factor_backend_name(o.backend),
           parts, csub_context_last_error(ctx));
    double b[1] = {0};
    int s = 0;
    CHECK(csub_factor_solve(f, b, 1) == CSUB_EINVAL);
    CHECK(csub_factor_det(f, &s, NULL) == CSUB_EINVAL);
    csub_index neg = -1, zero = -1, pos = -1;
    int rc = csub_factor_inertia(f, &neg, &zero, &pos);
    if (o.backend == CSUB_FACTOR_MUMPS) {
      CHECK_OK(rc);
      CHECK(neg == 0 && zero == parts && pos == n - parts);
    } else {
      CHECK(rc == CSUB_EUNAVAIL);
    }
    csub_factor_free(&f);
  }
  csub_context_free(&ctx);
  csub_sparse_free(&A);
  free(a);
  free(pat);
}

static void test_bad_input(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const csub_index cp[4] = {0, 2, 3, 4}, ri[4] = {0, 1, 1, 2}; /* (1,0) without (0,1) */
  const double v[4] = {2, 1, 3, 4};
  csub_sparse *A = NULL, *B = NULL;
  CHECK_OK(csub_sparse_create_csc(ctx, 3, 3, cp, ri, v, &A));
  csub_factor_options o;
  csub_factor_options_default(&o);
  csub_factor *f = NULL;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  o.backend = CSUB_FACTOR_MUMPS;
  CHECK(csub_factor_create(ctx, A, &o, &f) == CSUB_EINPUT && f == NULL);
  o.kind = CSUB_FACTOR_UNSYMMETRIC;
  o.ordering = CSUB_FACTOR_ORDERING_COLAMD; /* KLU's, not MUMPS' */
  CHECK(csub_factor_create(ctx, A, &o, &f) == CSUB_EUNAVAIL && f == NULL);
  o.backend = CSUB_FACTOR_KLU;
  o.ordering = CSUB_FACTOR_ORDERING_SCOTCH;
  CHECK(csub_factor_create(ctx, A, &o, &f) == CSUB_EUNAVAIL && f == NULL);
  o.ordering = CSUB_FACTOR_ORDERING_AUTO;
  o.condense = CSUB_FACTOR_CONDENSE_LOCAL;
  CHECK(csub_factor_create(ctx, A, &o, &f) == CSUB_EINPUT && f == NULL);
  o.condense = CSUB_FACTOR_CONDENSE_NONE;
  o.backend = (csub_factor_backend)7;
  CHECK(csub_factor_create(ctx, A, &o, &f) == CSUB_EINVAL && f == NULL);
  for (int k = 0; k < 2; ++k) {
    o.backend = backends[k];
    CHECK_OK(csub_factor_create(ctx, A, &o, &f));
    double b[3] = {1, 1, 1};
    CHECK(csub_factor_solve(f, b, 1) == CSUB_EINVAL); /* before any factorization */
    const csub_index cp2[4] = {0, 1, 3, 4}, ri2[4] = {0, 1, 2, 2};
    CHECK_OK(csub_sparse_create_csc(ctx, 3, 3, cp2, ri2, v, &B));
    CHECK(csub_factor_factor(f, B) == CSUB_EINPUT); /* another pattern */
    CHECK_OK(csub_factor_factor(f, A));
    CHECK(csub_factor_solve(f, b, 0) == CSUB_EINVAL);
    CHECK_OK(csub_factor_solve(f, b, 1));
    /* A x = 1: x0 = 1/2, x1 = (1 − x0)/3 = 1/6, x2 = 1/4 */
    CHECK_CLOSE(b[0], 0.5, 1e-14, 0);
    CHECK_CLOSE(b[1], 1.0 / 6.0, 1e-14, 0);
    CHECK_CLOSE(b[2], 0.25, 1e-14, 0);
    csub_sparse_free(&B);
    csub_factor_free(&f);
  }
  csub_factor_free(&f); /* NULL accepted */
  csub_factor_free(NULL);
  csub_factor_backend b = CSUB_FACTOR_KLU;
  CHECK_OK(csub_factor_backend_parse("mumps", &b));
  CHECK(b == CSUB_FACTOR_MUMPS);
  CHECK(csub_factor_backend_parse("MUMPS", &b) == CSUB_EINPUT && b == CSUB_FACTOR_MUMPS);
  CHECK(strcmp(csub_factor_backend_name(CSUB_FACTOR_AUTO), "auto") == 0);
  CHECK(csub_factor_backend_name((csub_factor_backend)3) == NULL);
  CHECK(csub_factor_choose(CSUB_FACTOR_UNSYMMETRIC, 100000) == CSUB_FACTOR_KLU);
  csub_sparse_free(&A);
  csub_context_free(&ctx);
}

int main(void)
{
  test_random_symmetric();
  test_saddle_point();
  test_singular(1);
  test_singular(3);
  test_bad_input();
  return csub_test_summary("test_factor");
}
