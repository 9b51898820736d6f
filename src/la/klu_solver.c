/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU wrapper: analyze once, factor / refactor with fallback, solve, det sign. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "corosub/sparse.h"
#include "la/klu_border.h"

/* Why KLU's 32-bit interface (klu_*, not klu_l_*): its factors hold 4-byte row
 * indices next to the 8-byte values, so a triangular solve streams 12 instead of 16
 * bytes per entry. On the 20×40 half tube's dynamic iteration matrix (8 683 unknowns,
 * 1.12 M entries in L+U) a solve took 1.0 ms instead of 1.8 ms, a refactorization
 * about the same (docs/la.md). n and nnz(A) must fit an int; KLU itself reports a
 * factor too large for 32-bit indices (KLU_TOO_LARGE). */

/* A refactorization keeps the pivot order of the last fresh factorization; if
 * its pivot-growth estimate falls this far below that of the fresh one, the
 * old order has gone bad for the new values and we factor afresh. */
#define KLU_REFACTOR_RCOND_DROP 1e-12

struct csub_klu {
  csub_context *ctx;
  csub_index n, nnz;
  csub_index *colptr, *rowind; /* copy of the analyzed pattern (to reject others) */
  int *colptr32, *rowind32;    /* the same pattern in KLU's 32-bit index type */
  klu_common common;
  klu_symbolic *sym;
  klu_numeric *num;
  double rcond_fresh;
  int given;           /* CSUB_KLU_ORDERING_GIVEN: natural order, one block */
  unsigned char *seen; /* workspace of the permutation parity */
  csub_klu_stats stats;
};

static const char *klu_status_text(int status)
{
  switch (status) {
  case KLU_OK:
    return "ok";
  case KLU_SINGULAR:
    return "singular";
  case KLU_OUT_OF_MEMORY:
    return "out of memory";
  case KLU_INVALID:
    return "invalid input";
  case KLU_TOO_LARGE:
    return "integer overflow";
  default:
    return "unknown KLU status";
  }
}

static int klu_translate(csub_klu *k, const char *where)
{
  int s = k->common.status;
  int code = s == KLU_OUT_OF_MEMORY ? CSUB_ENOMEM
             : s == KLU_INVALID     ? CSUB_EINPUT
             : s == KLU_SINGULAR    ? CSUB_ESINGULAR
                                    : CSUB_ESOLVER;
  return CSUB_ERROR(k->ctx, code, "klu: %s failed: %s (KLU status %d)", where, klu_status_text(s),
                    s);
}

void csub_klu_free(csub_klu **kp)
{
  if (kp == NULL || *kp == NULL) return;
  csub_klu *k = *kp;
  if (k->num) klu_free_numeric(&k->num, &k->common);
  if (k->sym) klu_free_symbolic(&k->sym, &k->common);
  free(k->colptr);
  free(k->rowind);
  free(k->colptr32);
  free(k->rowind32);
  free(k->seen);
  free(k);
  *kp = NULL;
}

int csub_klu_create(csub_context *ctx, const csub_sparse *A, csub_klu **out)
{
  return csub_klu_create_ordered(ctx, A, CSUB_KLU_ORDERING_COLAMD, out);
}

int csub_klu_create_ordered(csub_context *ctx, const csub_sparse *A, csub_klu_ordering ordering,
                            csub_klu **out)
{
  if (out == NULL || A == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "klu_create: NULL argument");
  *out = NULL;
  if (A->nrows != A->ncols || A->nrows < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "klu_create: matrix is %lld x %lld, need square n >= 1",
                      (long long)A->nrows, (long long)A->ncols);
  if (A->ncols >= INT_MAX || A->nnz >= INT_MAX)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "klu_create: n = %lld, nnz = %lld: KLU's 32-bit indices need both < %d",
                      (long long)A->ncols, (long long)A->nnz, INT_MAX);
  int status = CSUB_ENOMEM;
  csub_klu *k = calloc(1, sizeof *k);
  if (k == NULL) goto fail;
  k->ctx = ctx;
  k->n = A->ncols;
  k->nnz = A->nnz;
  k->colptr = malloc(((size_t)k->n + 1) * sizeof *k->colptr);
  k->rowind = malloc(((size_t)k->nnz + 1) * sizeof *k->rowind);
  k->colptr32 = malloc(((size_t)k->n + 1) * sizeof *k->colptr32);
  k->rowind32 = malloc(((size_t)k->nnz + 1) * sizeof *k->rowind32);
  k->seen = malloc((size_t)k->n);
  if (k->colptr == NULL || k->rowind == NULL || k->colptr32 == NULL || k->rowind32 == NULL ||
      k->seen == NULL)
    goto fail;
  memcpy(k->colptr, A->colptr, ((size_t)k->n + 1) * sizeof *k->colptr);
  memcpy(k->rowind, A->rowind, (size_t)k->nnz * sizeof *k->rowind);
  for (csub_index j = 0; j <= k->n; ++j) k->colptr32[j] = (int)A->colptr[j];
  for (csub_index p = 0; p < k->nnz; ++p) k->rowind32[p] = (int)A->rowind[p];
  klu_defaults(&k->common);
  /* COLAMD by default: on the bordered static systems of the mixed shells (29x29
   * element blocks, stress unknowns with zero diagonal) the factorization was
   * twice as fast with the same fill (20x40 half tube: 0.31 s vs 0.67 s, 2.60M vs
   * 2.67M nonzeros in L+U). On structurally symmetric matrices such as the
   * condensed dynamic iteration matrix AMD is far better (docs/la.md). */
  k->common.ordering = ordering == CSUB_KLU_ORDERING_AMD ? 0 : 1;
  k->given = ordering == CSUB_KLU_ORDERING_GIVEN;
  if (k->given) {
    k->common.btf = 0; /* one block in A's own order */
    k->sym = klu_analyze_given((int)k->n, k->colptr32, k->rowind32, NULL, NULL, &k->common);
  } else {
    k->sym = klu_analyze((int)k->n, k->colptr32, k->rowind32, &k->common);
  }
  k->stats.n_analyze++;
  if (k->sym == NULL) {
    status = klu_translate(k, "analyze");
    goto fail_reported;
  }
  *out = k;
  return CSUB_OK;
fail:
  status = CSUB_ERROR(ctx, status, "klu_create: out of memory");
fail_reported:
  csub_klu_free(&k);
  return status;
}

static int klu_same_pattern(const csub_klu *k, const csub_sparse *A)
{
  return A->nrows == k->n && A->ncols == k->n && A->nnz == k->nnz &&
         memcmp(A->colptr, k->colptr, ((size_t)k->n + 1) * sizeof *k->colptr) == 0 &&
         memcmp(A->rowind, k->rowind, (size_t)k->nnz * sizeof *k->rowind) == 0;
}

static int klu_fresh_factor(csub_klu *k, const csub_sparse *A)
{
  if (k->num) klu_free_numeric(&k->num, &k->common);
  k->num = klu_factor(k->colptr32, k->rowind32, A->values, k->sym, &k->common);
  k->stats.n_factor++;
  if (k->num == NULL || k->common.status == KLU_SINGULAR) {
    if (k->num) klu_free_numeric(&k->num, &k->common);
    if (k->common.status == KLU_SINGULAR)
      return CSUB_ERROR(k->ctx, CSUB_ESINGULAR,
                        "klu: matrix is singular: zero pivot in column %lld (0-based) of %lld",
                        (long long)k->common.singular_col, (long long)k->n);
    return klu_translate(k, "factor");
  }
  if (!klu_rcond(k->sym, k->num, &k->common)) {
    klu_free_numeric(&k->num, &k->common);
    return klu_translate(k, "rcond");
  }
  k->rcond_fresh = k->common.rcond;
  return CSUB_OK;
}

int csub_klu_factor(csub_klu *k, const csub_sparse *A)
{
  if (k == NULL || A == NULL) return CSUB_EINVAL;
  if (!klu_same_pattern(k, A))
    return CSUB_ERROR(k->ctx, CSUB_EINPUT, "klu_factor: pattern differs from the analyzed one");
  if (k->num) {
    int ok = klu_refactor(k->colptr32, k->rowind32, A->values, k->sym, k->num, &k->common);
    k->stats.n_refactor++;
    if (ok && k->common.status == KLU_OK && klu_rcond(k->sym, k->num, &k->common) &&
        k->common.rcond >= KLU_REFACTOR_RCOND_DROP * k->rcond_fresh)
      return CSUB_OK;
    k->stats.n_refactor_fallback++;
  }
  return klu_fresh_factor(k, A);
}

static int klu_solve_common(csub_klu *k, csub_real *b, int nrhs, int transpose)
{
  if (k == NULL || b == NULL || nrhs < 1) return CSUB_EINVAL;
  if (k->num == NULL) return CSUB_ERROR(k->ctx, CSUB_EINVAL, "klu_solve: no valid factorization");
  int ok = transpose ? klu_tsolve(k->sym, k->num, (int)k->n, nrhs, b, &k->common)
                     : klu_solve(k->sym, k->num, (int)k->n, nrhs, b, &k->common);
  k->stats.n_solve++;
  return ok ? CSUB_OK : klu_translate(k, "solve");
}

int csub_klu_solve(csub_klu *k, csub_real *b, int nrhs) { return klu_solve_common(k, b, nrhs, 0); }

int csub_klu_solve_transpose(csub_klu *k, csub_real *b, int nrhs)
{
  return klu_solve_common(k, b, nrhs, 1);
}

/* Parity of a permutation: (−1)^(n − number of cycles). */
static int perm_sign(const int *p, csub_index n, unsigned char *seen)
{
  if (n <= 0) return 1;
  memset(seen, 0, (size_t)n);
  int sign = 1;
  for (csub_index i = 0; i < n; ++i) {
    if (seen[i]) continue;
    csub_index len = 0;
    for (csub_index j = i; !seen[j]; j = p[j]) {
      seen[j] = 1;
      len++;
    }
    if (len % 2 == 0) sign = -sign;
  }
  return sign;
}

/* Sign and ln|det| of the leading nl × nl block of KLU's P (R⁻¹ A) Q = L U (unit-diagonal
 * L, R = diag(Rs) > 0), for a factor whose P and Q keep that block to itself (nl = n:
 * the whole matrix). */
static void leading_det(const csub_klu *k, csub_index nl, int *sign, double *log_abs_det)
{
  const klu_numeric *num = k->num;
  const int *Q = k->sym->Q;
  int s = perm_sign(num->Pnum, nl, k->seen) * (Q ? perm_sign(Q, nl, k->seen) : 1);
  const double *ud = (const double *)num->Udiag;
  double lad = 0.0;
  for (csub_index i = 0; i < nl; ++i) {
    if (ud[i] < 0.0) s = -s;
    lad += log(fabs(ud[i]));
    if (num->Rs) lad += log(num->Rs[i]);
  }
  *sign = s;
  if (log_abs_det) *log_abs_det = lad;
}

int csub_klu_det_sign(const csub_klu *k, int *sign, double *log_abs_det)
{
  if (k == NULL || sign == NULL || k->num == NULL) return CSUB_EINVAL;
  leading_det(k, k->n, sign, log_abs_det);
  return CSUB_OK;
}

int csub_klu_rcond(csub_klu *k, double *rcond)
{
  if (k == NULL || rcond == NULL || k->num == NULL) return CSUB_EINVAL;
  if (!klu_rcond(k->sym, k->num, &k->common)) return klu_translate(k, "rcond");
  *rcond = k->common.rcond;
  return CSUB_OK;
}

void csub_klu_get_stats(const csub_klu *k, csub_klu_stats *stats)
{
  if (k && stats) *stats = k->stats;
}

/* KLU keeps each column of L and U in LUbx as its row indices (packed into doubles)
 * followed by its values; the row indices are pivot positions. This is KLU's storage
 * (GET_POINTER in its klu_internal.h), unchanged since KLU 1.0; test_klu_dd checks
 * T against a dense LAPACK Schur complement so a change would not pass unnoticed. */
static void klu_column(const klu_numeric *num, const int *Xip, const int *Xlen, int k,
                       const int **Xi, const double **Xx, int *len)
{
  const double *base = (const double *)num->LUbx[0] + Xip[k];
  *len = Xlen[k];
  *Xi = (const int *)base;
  *Xx = base + ((size_t)*len * sizeof(int) + sizeof(double) - 1) / sizeof(double);
}

/* What the border operations need (trailing Schur complement, sweeps): GIVEN order, one
 * block, and the pivot rows of the last m columns among the last m rows. Returns −2 if the
 * factor is not of that kind, −1 if it is, else the first column whose pivot row crossed. */
static csub_index border_check(const csub_klu *k, csub_index m)
{
  if (k == NULL || k->num == NULL || !k->given || m < 1 || m > k->n || k->num->nblocks != 1)
    return -2;
  for (csub_index a = k->n - m; a < k->n; a++)
    if (k->num->Pnum[a] < k->n - m) return a;
  return -1;
}

int csub_klu_border_crossed(const csub_klu *k, csub_index m)
{
  csub_index cross = border_check(k, m);
  return cross == -2 ? -1 : cross >= 0;
}

int csub_klu_trailing_schur(const csub_klu *k, csub_index m, csub_real *T, csub_real *work)
{
  csub_index cross = border_check(k, m);
  if (T == NULL || work == NULL || cross == -2) return CSUB_EINVAL;
  const klu_numeric *num = k->num;
  int n = (int)k->n, nl = (int)(n - m);
  if (cross >= 0)
    return CSUB_ERROR(k->ctx, CSUB_ESOLVER,
                      "klu: pivot row %d of column %lld lies before the border at %d",
                      num->Pnum[cross], (long long)cross, nl);
  /* T_pos = L_tt U_tt (positions), column by column: T(:,j) = Σ_i U(i,j) L(:,i) */
  const double *ud = (const double *)num->Udiag;
  size_t mm = (size_t)m;
  memset(T, 0, mm * mm * sizeof *T);
  for (int j = nl; j < n; j++) {
    double *tj = T + (size_t)(j - nl) * mm;
    const int *Ui, *Li;
    const double *Ux, *Lx;
    int ulen, llen;
    klu_column(num, num->Uip, num->Ulen, j, &Ui, &Ux, &ulen);
    for (int p = -1; p < ulen; p++) {
      int i = p < 0 ? j : Ui[p];
      double u = p < 0 ? ud[j] : Ux[p];
      if (i < nl) continue; /* U_lt: the border rows */
      tj[i - nl] += u;      /* unit diagonal of L */
      klu_column(num, num->Lip, num->Llen, i, &Li, &Lx, &llen);
      for (int q = 0; q < llen; q++) tj[Li[q] - nl] += Lx[q] * u;
    }
  }
  /* rows: position a holds A's row Pnum[a] divided by Rs[a] (KLU keeps Rs in pivot order
   * after a factorization): undo both, a column at a time */
  double *col = work;
  for (csub_index j = 0; j < m; j++) {
    double *tj = T + (size_t)j * mm;
    memcpy(col, tj, mm * sizeof *col);
    for (int a = 0; a < (int)m; a++) {
      int r = num->Pnum[nl + a];
      tj[r - nl] = col[a] * (num->Rs ? num->Rs[nl + a] : 1.0);
    }
  }
  return CSUB_OK;
}

static int border_ready(const csub_klu *k, csub_index m) { return border_check(k, m) == -1; }

int csub_klu_border_forward(const csub_klu *k, csub_index m, const csub_real *b, csub_real *w,
                            csub_real *g)
{
  if (!border_ready(k, m) || b == NULL || w == NULL || g == NULL) return CSUB_EINVAL;
  const klu_numeric *num = k->num;
  int n = (int)k->n, nl = (int)(n - m);
  /* w = P R⁻¹ [b_l; 0] in pivot order */
  for (int a = 0; a < n; a++) {
    int r = num->Pnum[a];
    w[a] = r < nl ? b[r] / (num->Rs ? num->Rs[a] : 1.0) : 0.0;
  }
  /* L's leading columns: w_l = L_ll⁻¹ w_l, w_t = −L_tl w_l */
  for (int c = 0; c < nl; c++) {
    double xc = w[c];
    if (xc == 0) continue;
    const int *Li;
    const double *Lx;
    int len;
    klu_column(num, num->Lip, num->Llen, c, &Li, &Lx, &len);
    for (int q = 0; q < len; q++) w[Li[q]] -= Lx[q] * xc;
  }
  /* g = A_tl A_ll⁻¹ b_l = R_t P_tᵀ (L_tl w_l) in A's border rows */
  for (int a = 0; a < (int)m; a++)
    g[num->Pnum[nl + a] - nl] = -(num->Rs ? num->Rs[nl + a] : 1.0) * w[nl + a];
  return CSUB_OK;
}

int csub_klu_border_det_sign(const csub_klu *k, csub_index m, int *sign, double *log_abs_det)
{
  if (!border_ready(k, m) || sign == NULL) return CSUB_EINVAL;
  const int *Q = k->sym->Q;
  csub_index nl = k->n - m;
  for (csub_index a = 0; a < nl; a++) /* GIVEN order: Q keeps the leading block (identity) */
    if (Q && Q[a] >= nl) return CSUB_EINVAL;
  leading_det(k, nl, sign, log_abs_det);
  return CSUB_OK;
}

int csub_klu_border_backward(const csub_klu *k, csub_index m, csub_real *w, const csub_real *xt,
                             csub_real *xl)
{
  if (!border_ready(k, m) || w == NULL || xt == NULL || xl == NULL) return CSUB_EINVAL;
  const klu_numeric *num = k->num;
  const double *ud = (const double *)num->Udiag;
  int n = (int)k->n, nl = (int)(n - m);
  const int *Ui;
  const double *Ux;
  int len;
  /* w_l −= U_lt x_t */
  for (int c = nl; c < n; c++) {
    double xc = xt[c - nl];
    klu_column(num, num->Uip, num->Ulen, c, &Ui, &Ux, &len);
    for (int q = 0; q < len; q++)
      if (Ui[q] < nl) w[Ui[q]] -= Ux[q] * xc;
  }
  /* U_ll x_l = w_l (no column permutation: x_l in A's column order) */
  for (int c = nl - 1; c >= 0; c--) {
    double xc = w[c] / ud[c];
    xl[c] = xc;
    klu_column(num, num->Uip, num->Ulen, c, &Ui, &Ux, &len);
    for (int q = 0; q < len; q++) w[Ui[q]] -= Ux[q] * xc;
  }
  return CSUB_OK;
}
