/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_klu_dd (two-substructure KLU) and csub_klu_trailing_schur against dense LAPACK
 * on the same matrices: the solution of a strip-mesh saddle-point system with an
 * unsymmetric (gyroscopic-like) part, refactorization with new values, one thread vs
 * two (identical), the trailing Schur complement of a bordered matrix with row pivoting
 * and scaling, and the cases without a useful split. */
#include <math.h>
#include <stdio.h>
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

/* Dense n × n column-major → CSC of its structural pattern `pat`. */
static csub_sparse *to_sparse(int n, const double *a, const char *pat)
{
  csub_index *cp = malloc(((size_t)n + 1) * sizeof *cp), nz = 0;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) nz += pat[i + (size_t)n * j] != 0;
  csub_index *ri = malloc((size_t)nz * sizeof *ri);
  double *v = malloc((size_t)nz * sizeof *v);
  nz = 0;
  for (int j = 0; j < n; j++) {
    cp[j] = nz;
    for (int i = 0; i < n; i++)
      if (pat[i + (size_t)n * j]) ri[nz] = i, v[nz++] = a[i + (size_t)n * j];
  }
  cp[n] = nz;
  csub_sparse *A = NULL;
  csub_sparse_create_csc(NULL, n, n, cp, ri, v, &A);
  free(cp);
  free(ri);
  free(v);
  return A;
}

/*
 * A strip of nx × ny nodes with 3 unknowns each; every quad element has 2 "stress"
 * unknowns (negative diagonal) coupled to its 12 node unknowns, and its nodes are
 * coupled among themselves (a mass-like SPD part plus a skew, gyroscopic-like part).
 * Unknowns are numbered element-stresses first, then nodes in a scrambled order, so
 * the split cannot follow the numbering.
 */
typedef struct strip {
  int n;
  double *a;
  char *pat;
} strip;

static void strip_build(strip *s, int nx, int ny, unsigned seed)
{
  int nn = nx * ny, ne = (nx - 1) * (ny - 1);
  s->n = 3 * nn + 2 * ne;
  int n = s->n;
  s->a = calloc((size_t)n * n, sizeof *s->a);
  s->pat = calloc((size_t)n * n, 1);
  int *nodeperm = malloc((size_t)nn * sizeof *nodeperm);
  for (int i = 0; i < nn; i++) nodeperm[i] = (i * 7919) % nn; /* 7919 prime, nn not a multiple */
#define SET(r, c, v) (s->a[(r) + (size_t)n * (c)] += (v), s->pat[(r) + (size_t)n * (c)] = 1)
  for (int ex = 0; ex < nx - 1; ex++)
    for (int ey = 0; ey < ny - 1; ey++) {
      int e = ex * (ny - 1) + ey;
      int nodes[4] = {ex * ny + ey, (ex + 1) * ny + ey, (ex + 1) * ny + ey + 1, ex * ny + ey + 1};
      int d[12];
      for (int a = 0; a < 4; a++)
        for (int k = 0; k < 3; k++) d[3 * a + k] = 2 * ne + 3 * nodeperm[nodes[a]] + k;
      for (int i = 0; i < 12; i++)
        for (int j = 0; j < 12; j++) {
          double sym = i == j ? 3.0 : 0.2 * urand(&seed);
          SET(d[i], d[j], sym);
          SET(d[j], d[i], sym);
          double skew = 0.05 * urand(&seed);
          SET(d[i], d[j], skew);
          SET(d[j], d[i], -skew);
        }
      for (int k = 0; k < 2; k++) {
        int sg = 2 * e + k;
        SET(sg, sg, -1.5 + 0.2 * urand(&seed));
        for (int i = 0; i < 12; i++) {
          double c = 0.5 * urand(&seed);
          SET(sg, d[i], c);
          SET(d[i], sg, c);
        }
      }
    }
#undef SET
  free(nodeperm);
}

static void dense_solve(int n, const double *a, const double *b, double *x)
{
  double *lu = malloc((size_t)n * n * sizeof *lu);
  lapack_int *piv = malloc((size_t)n * sizeof *piv);
  memcpy(lu, a, (size_t)n * n * sizeof *lu);
  memcpy(x, b, (size_t)n * sizeof *x);
  CHECK(LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, lu, n, piv, x, n) == 0);
  free(lu);
  free(piv);
}

/* sign and ln|det| of the dense matrix (LAPACK LU) */
static void dense_det(int n, const double *a, int *sign, double *lad)
{
  double *lu = malloc((size_t)n * n * sizeof *lu);
  lapack_int *piv = malloc((size_t)n * sizeof *piv);
  memcpy(lu, a, (size_t)n * n * sizeof *lu);
  CHECK(LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, lu, n, piv) == 0);
  int s = 1;
  double l = 0;
  for (int i = 0; i < n; i++) {
    if ((lu[i + (size_t)n * i] < 0) != (piv[i] != i + 1)) s = -s;
    l += log(fabs(lu[i + (size_t)n * i]));
  }
  *sign = s;
  *lad = l;
  free(lu);
  free(piv);
}

/* the factored dd's det sign and ln|det| against LAPACK's on the same values */
static int check_det(csub_klu_dd *dd, const strip *s)
{
  int sd = 0, sr = 0;
  double ld = 0, lr = 0;
  CHECK_OK(csub_klu_dd_det_sign(dd, &sd, &ld));
  dense_det(s->n, s->a, &sr, &lr);
  CHECK(sd == sr);
  CHECK_CLOSE(ld, lr, 1e-11, 1e-9);
  return sd;
}

/* row r of A (and of the dense copy) times −1: det changes sign, the pivots do not move */
static void negate_row(strip *s, csub_sparse *A, int r)
{
  for (int j = 0; j < s->n; j++) s->a[r + (size_t)s->n * j] = -s->a[r + (size_t)s->n * j];
  for (csub_index q = 0; q < A->nnz; q++)
    if (A->rowind[q] == r) A->values[q] = -A->values[q];
}

static double solve_error(csub_klu_dd *dd, const strip *s, const csub_sparse *A, unsigned seed,
                          double *x_out)
{
  int n = s->n;
  double *b = malloc((size_t)n * sizeof *b), *xr = malloc((size_t)n * sizeof *xr);
  for (int i = 0; i < n; i++) b[i] = urand(&seed);
  memcpy(x_out, b, (size_t)n * sizeof *b);
  int crossed = -1;
  CHECK_OK(csub_klu_dd_factor(dd, A, &crossed));
  CHECK(crossed == 0);
  CHECK_OK(csub_klu_dd_solve(dd, x_out));
  dense_solve(n, s->a, b, xr);
  double err = 0, nrm = 0;
  for (int i = 0; i < n; i++) err = fmax(err, fabs(x_out[i] - xr[i])), nrm = fmax(nrm, fabs(xr[i]));
  free(b);
  free(xr);
  return err / nrm;
}

static void test_strip(void)
{
  strip s;
  strip_build(&s, 30, 6, 12345u);
  csub_sparse *A = to_sparse(s.n, s.a, s.pat);
  csub_klu_dd *d1 = NULL, *d2 = NULL;
  CHECK_OK(csub_klu_dd_create(NULL, A, 1, 100, &d1));
  CHECK_OK(csub_klu_dd_create(NULL, A, 2, 100, &d2));
  CHECK(d1 != NULL && d2 != NULL);
  if (d1 == NULL || d2 == NULL) return;
  /* a strip 30 nodes long and 6 wide: the separator is one cross-section of nodes
   * (6 × 3 unknowns), possibly with an element row's stresses */
  csub_index m = csub_klu_dd_separator_size(d1);
  CHECK(m >= 18 && m <= 18 + 2 * 5 * 2);
  double *x1 = malloc((size_t)s.n * sizeof *x1), *x2 = malloc((size_t)s.n * sizeof *x2);
  double e1 = solve_error(d1, &s, A, 7u, x1);
  double e2 = solve_error(d2, &s, A, 7u, x2);
  CHECK(e1 < 1e-11 && e2 < 1e-11);
  printf("test_klu_dd: strip n = %d, separator %lld, relative error %.1e\n", s.n, (long long)m, e1);
  CHECK(memcmp(x1, x2, (size_t)s.n * sizeof *x1) == 0); /* threads change nothing */
  /* new values, same pattern: refactorization */
  for (csub_index q = 0; q < A->nnz; q++) A->values[q] *= 1.0 + 0.1 * sin((double)q);
  for (int j = 0; j < s.n; j++)
    for (int i = 0; i < s.n; i++) s.a[i + (size_t)s.n * j] = 0;
  for (int j = 0; j < s.n; j++)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; q++)
      s.a[A->rowind[q] + (size_t)s.n * j] = A->values[q];
  CHECK(solve_error(d2, &s, A, 9u, x2) < 1e-11);
  /* the determinant: its sign follows one negated row (a stress, a node unknown), then
   * every row negated (Γ's included): (−1)^n */
  int s0 = check_det(d2, &s), sk = 0;
  negate_row(&s, A, 0);
  CHECK(solve_error(d2, &s, A, 10u, x2) < 1e-11);
  CHECK((sk = check_det(d2, &s)) == -s0);
  negate_row(&s, A, s.n - 1);
  CHECK(solve_error(d2, &s, A, 11u, x2) < 1e-11);
  CHECK((sk = check_det(d2, &s)) == s0);
  for (int r = 0; r < s.n; r++) negate_row(&s, A, r);
  CHECK(solve_error(d2, &s, A, 12u, x2) < 1e-11);
  CHECK((sk = check_det(d2, &s)) == (s.n % 2 ? -s0 : s0));
  printf("test_klu_dd: det sign %+d, after the negated rows %+d (n = %d)\n", s0, sk, s.n);
  int sd = 0;
  CHECK(csub_klu_dd_det_sign(NULL, &sd, NULL) == CSUB_EINVAL);
  /* a singular matrix: a zero column of a node unknown */
  csub_index v = A->ncols - 1;
  for (csub_index q = A->colptr[v]; q < A->colptr[v + 1]; q++) A->values[q] = 0;
  int crossed2 = -1;
  CHECK(csub_klu_dd_factor(d2, A, &crossed2) == CSUB_ESINGULAR);
  csub_klu_dd_free(&d1);
  csub_klu_dd_free(&d2);
  CHECK(d2 == NULL);
  csub_klu_dd_free(&d2); /* NULL accepted */
  free(x1);
  free(x2);
  csub_sparse_free(&A);
  free(s.a);
  free(s.pat);
}

static void test_no_split(void)
{
  strip s;
  strip_build(&s, 30, 6, 1u);
  csub_sparse *A = to_sparse(s.n, s.a, s.pat);
  csub_klu_dd *dd = (csub_klu_dd *)A;                    /* must be overwritten */
  CHECK_OK(csub_klu_dd_create(NULL, A, 2, 100000, &dd)); /* below min_size */
  CHECK(dd == NULL);
  csub_sparse_free(&A);
  free(s.a);
  free(s.pat);
  /* a dense matrix: no thin separator */
  int n = 40;
  double *a = malloc((size_t)n * n * sizeof *a);
  char *pat = malloc((size_t)n * n);
  unsigned seed = 3u;
  for (int i = 0; i < n * n; i++) a[i] = urand(&seed), pat[i] = 1;
  A = to_sparse(n, a, pat);
  CHECK_OK(csub_klu_dd_create(NULL, A, 2, 1, &dd));
  CHECK(dd == NULL);
  CHECK(csub_klu_dd_create(NULL, NULL, 2, 1, &dd) == CSUB_EINVAL);
  csub_sparse_free(&A);
  free(a);
  free(pat);
}

/* Largest |T − T_ref| and |T_ref| with the dense reference T_ref = A_tt − A_tl A_ll⁻¹ A_lt
 * (LAPACK dgesv) of the n × n column-major matrix a, border of size m. */
static void dense_schur_error(int n, int m, const double *a, const double *T, double *err,
                              double *nrm)
{
  int nl = n - m;
  double *all = malloc((size_t)nl * nl * sizeof *all), *alt = malloc((size_t)nl * m * sizeof *alt);
  lapack_int *piv = malloc((size_t)nl * sizeof *piv);
  for (int j = 0; j < nl; j++)
    for (int i = 0; i < nl; i++) all[i + (size_t)nl * j] = a[i + (size_t)n * j];
  for (int j = 0; j < m; j++)
    for (int i = 0; i < nl; i++) alt[i + (size_t)nl * j] = a[i + (size_t)n * (nl + j)];
  CHECK(LAPACKE_dgesv(LAPACK_COL_MAJOR, nl, m, all, nl, piv, alt, nl) == 0);
  *err = *nrm = 0;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) {
      double t = a[(nl + i) + (size_t)n * (nl + j)];
      for (int q = 0; q < nl; q++) t -= a[(nl + i) + (size_t)n * q] * alt[q + (size_t)nl * j];
      *nrm = fmax(*nrm, fabs(t));
      *err = fmax(*err, fabs(T[i + m * j] - t));
    }
  free(all);
  free(alt);
  free(piv);
}

/* csub_klu_trailing_schur on a matrix whose rows need pivoting and scaling. */
static void test_trailing_schur(void)
{
  int n = 12, m = 4, nl = n - m;
  double *a = malloc((size_t)n * n * sizeof *a);
  char *pat = malloc((size_t)n * n);
  unsigned seed = 11u;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      double v = urand(&seed);
      /* leading block: small diagonal, so partial pivoting picks off-diagonal rows */
      if (i == j && i < nl) v *= 1e-6;
      a[i + (size_t)n * j] = v * (i == 3 || i == nl + 1 ? 1e4 : 1.0); /* rows with large scales */
      pat[i + (size_t)n * j] = 1;
    }
  csub_sparse *A = to_sparse(n, a, pat);
  csub_klu *k = NULL;
  CHECK_OK(csub_klu_create_ordered(NULL, A, CSUB_KLU_ORDERING_GIVEN, &k));
  CHECK_OK(csub_klu_factor(k, A));
  double T[16], work[4], err = 0, nrm = 1;
  int crossed = csub_klu_border_crossed(k, m);
  CHECK(crossed == 0 || crossed == 1);
  int rc = csub_klu_trailing_schur(k, m, T, work);
  /* the pivots may cross the border on such a matrix; then T is refused, not wrong */
  CHECK(crossed ? rc == CSUB_ESOLVER : rc == CSUB_OK);
  if (rc == CSUB_OK) {
    dense_schur_error(n, m, a, T, &err, &nrm);
    CHECK(err <= 1e-9 * nrm);
  }
  printf("test_klu_dd: pivoted bordered matrix: %s (error %.1e)\n",
         rc == CSUB_OK ? "complement read" : "pivots crossed the border", err / nrm);
  /* a diagonally dominant leading block keeps its pivots: T must be available */
  for (int i = 0; i < nl; i++) a[i + (size_t)n * i] = 50.0;
  csub_sparse_free(&A);
  A = to_sparse(n, a, pat);
  CHECK_OK(csub_klu_factor(k, A));
  CHECK_OK(csub_klu_trailing_schur(k, m, T, work));
  dense_schur_error(n, m, a, T, &err, &nrm);
  CHECK(err <= 1e-11 * nrm);
  /* refused for an ordering other than GIVEN */
  csub_klu *k2 = NULL;
  CHECK_OK(csub_klu_create_ordered(NULL, A, CSUB_KLU_ORDERING_AMD, &k2));
  CHECK_OK(csub_klu_factor(k2, A));
  CHECK(csub_klu_trailing_schur(k2, m, T, work) == CSUB_EINVAL);
  csub_klu_free(&k2);
  csub_klu_free(&k);
  csub_sparse_free(&A);
  free(a);
  free(pat);
}

int main(void)
{
  test_trailing_schur();
  test_strip();
  test_no_split();
  return csub_test_summary("test_klu_dd");
}
