/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU wrapper: analyze once, factor / refactor with fallback, solve, det sign. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "corosub/sparse.h"

_Static_assert(sizeof(SuiteSparse_long) == sizeof(csub_index),
               "klu_l_* needs a 64-bit index equal to csub_index");

/* A refactorization keeps the pivot order of the last fresh factorization; if
 * its pivot-growth estimate falls this far below that of the fresh one, the
 * old order has gone bad for the new values and we factor afresh. */
#define KLU_REFACTOR_RCOND_DROP 1e-12

struct csub_klu {
  csub_context *ctx;
  csub_index n, nnz;
  csub_index *colptr, *rowind; /* copy of the analyzed pattern (to reject others) */
  klu_l_common common;
  klu_l_symbolic *sym;
  klu_l_numeric *num;
  double rcond_fresh;
  unsigned char *seen; /* workspace of the permutation parity */
  csub_klu_stats stats;
};

static const char *klu_status_text(int status)
{
  switch (status) {
  case KLU_OK: return "ok";
  case KLU_SINGULAR: return "singular";
  case KLU_OUT_OF_MEMORY: return "out of memory";
  case KLU_INVALID: return "invalid input";
  case KLU_TOO_LARGE: return "integer overflow";
  default: return "unknown KLU status";
  }
}

static int klu_translate(csub_klu *k, const char *where)
{
  int s = k->common.status;
  int code = s == KLU_OUT_OF_MEMORY ? CSUB_ENOMEM
             : s == KLU_INVALID     ? CSUB_EINPUT
             : s == KLU_SINGULAR    ? CSUB_ESINGULAR
                                    : CSUB_ESOLVER;
  return CSUB_ERROR(k->ctx, code, "klu: %s failed: %s (KLU status %d)", where,
                    klu_status_text(s), s);
}

void csub_klu_free(csub_klu **kp)
{
  if (kp == NULL || *kp == NULL) return;
  csub_klu *k = *kp;
  if (k->num) klu_l_free_numeric(&k->num, &k->common);
  if (k->sym) klu_l_free_symbolic(&k->sym, &k->common);
  free(k->colptr);
  free(k->rowind);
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
  int status = CSUB_ENOMEM;
  csub_klu *k = calloc(1, sizeof *k);
  if (k == NULL) goto fail;
  k->ctx = ctx;
  k->n = A->ncols;
  k->nnz = A->nnz;
  k->colptr = malloc(((size_t)k->n + 1) * sizeof *k->colptr);
  k->rowind = malloc(((size_t)k->nnz + 1) * sizeof *k->rowind);
  k->seen = malloc((size_t)k->n);
  if (k->colptr == NULL || k->rowind == NULL || k->seen == NULL) goto fail;
  memcpy(k->colptr, A->colptr, ((size_t)k->n + 1) * sizeof *k->colptr);
  memcpy(k->rowind, A->rowind, (size_t)k->nnz * sizeof *k->rowind);
  klu_l_defaults(&k->common);
  /* COLAMD by default: on the bordered static systems of the mixed shells (29x29
   * element blocks, stress unknowns with zero diagonal) the factorization was
   * twice as fast with the same fill (20x40 half tube: 0.31 s vs 0.67 s, 2.60M vs
   * 2.67M nonzeros in L+U). On structurally symmetric matrices such as the
   * condensed dynamic iteration matrix AMD is far better (docs/la.md). */
  k->common.ordering = ordering == CSUB_KLU_ORDERING_AMD ? 0 : 1;
  k->sym = klu_l_analyze(k->n, (SuiteSparse_long *)k->colptr, (SuiteSparse_long *)k->rowind,
                         &k->common);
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
  if (k->num) klu_l_free_numeric(&k->num, &k->common);
  k->num = klu_l_factor((SuiteSparse_long *)A->colptr, (SuiteSparse_long *)A->rowind,
                        A->values, k->sym, &k->common);
  k->stats.n_factor++;
  if (k->num == NULL || k->common.status == KLU_SINGULAR) {
    if (k->num) klu_l_free_numeric(&k->num, &k->common);
    if (k->common.status == KLU_SINGULAR)
      return CSUB_ERROR(k->ctx, CSUB_ESINGULAR,
                        "klu: matrix is singular: zero pivot in column %lld (0-based) of %lld",
                        (long long)k->common.singular_col, (long long)k->n);
    return klu_translate(k, "factor");
  }
  if (!klu_l_rcond(k->sym, k->num, &k->common)) {
    klu_l_free_numeric(&k->num, &k->common);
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
    int ok = klu_l_refactor((SuiteSparse_long *)A->colptr, (SuiteSparse_long *)A->rowind,
                            A->values, k->sym, k->num, &k->common);
    k->stats.n_refactor++;
    if (ok && k->common.status == KLU_OK && klu_l_rcond(k->sym, k->num, &k->common) &&
        k->common.rcond >= KLU_REFACTOR_RCOND_DROP * k->rcond_fresh)
      return CSUB_OK;
    k->stats.n_refactor_fallback++;
  }
  return klu_fresh_factor(k, A);
}

static int klu_solve_common(csub_klu *k, csub_real *b, int nrhs, int transpose)
{
  if (k == NULL || b == NULL || nrhs < 1) return CSUB_EINVAL;
  if (k->num == NULL)
    return CSUB_ERROR(k->ctx, CSUB_EINVAL, "klu_solve: no valid factorization");
  int ok = transpose ? klu_l_tsolve(k->sym, k->num, k->n, nrhs, b, &k->common)
                     : klu_l_solve(k->sym, k->num, k->n, nrhs, b, &k->common);
  k->stats.n_solve++;
  return ok ? CSUB_OK : klu_translate(k, "solve");
}

int csub_klu_solve(csub_klu *k, csub_real *b, int nrhs)
{
  return klu_solve_common(k, b, nrhs, 0);
}

int csub_klu_solve_transpose(csub_klu *k, csub_real *b, int nrhs)
{
  return klu_solve_common(k, b, nrhs, 1);
}

/* Parity of a permutation: (−1)^(n − number of cycles). */
static int perm_sign(const SuiteSparse_long *p, csub_index n, unsigned char *seen)
{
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

int csub_klu_det_sign(const csub_klu *k, int *sign, double *log_abs_det)
{
  if (k == NULL || sign == NULL || k->num == NULL) return CSUB_EINVAL;
  /* KLU factors P (R⁻¹ A) Q = L U with unit-diagonal L and R = diag(Rs) > 0. */
  int s = perm_sign(k->num->Pnum, k->n, k->seen) * perm_sign(k->sym->Q, k->n, k->seen);
  const double *ud = (const double *)k->num->Udiag;
  double lad = 0.0;
  for (csub_index i = 0; i < k->n; ++i) {
    if (ud[i] < 0.0) s = -s;
    lad += log(fabs(ud[i]));
    if (k->num->Rs) lad += log(k->num->Rs[i]);
  }
  *sign = s;
  if (log_abs_det) *log_abs_det = lad;
  return CSUB_OK;
}

int csub_klu_rcond(csub_klu *k, double *rcond)
{
  if (k == NULL || rcond == NULL || k->num == NULL) return CSUB_EINVAL;
  if (!klu_l_rcond(k->sym, k->num, &k->common)) return klu_translate(k, "rcond");
  *rcond = k->common.rcond;
  return CSUB_OK;
}

void csub_klu_get_stats(const csub_klu *k, csub_klu_stats *stats)
{
  if (k && stats) *stats = k->stats;
}
