/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_factor driver: argument and state checks, backend choice, dispatch through the
 * backend's table (la/factor_impl.h). */
#include <stdlib.h>
#include <string.h>

#include "la/factor_impl.h"

/* Below this order KLU factors a symmetric-indefinite shell matrix as fast as MUMPS
 * (docs/la.md "Choosing the backend"); above it MUMPS' LDLᵀ wins and counts the inertia. */
#define CSUB_FACTOR_MUMPS_MIN_N 1000

enum factor_state { FACTOR_NONE, FACTOR_OK, FACTOR_SINGULAR };

struct csub_factor {
  csub_context *ctx;
  const csub_factor_type *type;
  csub_factor_backend backend;
  csub_factor_kind kind;
  csub_index n;
  void *state;
  enum factor_state status;
};

static const char *const backend_names[] = {"auto", "klu", "mumps"};

void csub_factor_options_default(csub_factor_options *o)
{
  if (o == NULL) return;
  memset(o, 0, sizeof *o);
  o->backend = CSUB_FACTOR_AUTO;
  o->kind = CSUB_FACTOR_UNSYMMETRIC;
  o->ordering = CSUB_FACTOR_ORDERING_AUTO;
  o->condense = CSUB_FACTOR_CONDENSE_NONE;
  o->local = NULL;
  o->max_block = 32;
}

csub_factor_backend csub_factor_choose(csub_factor_kind kind, csub_index n)
{
  return kind == CSUB_FACTOR_SYMMETRIC_INDEFINITE && n >= CSUB_FACTOR_MUMPS_MIN_N
             ? CSUB_FACTOR_MUMPS
             : CSUB_FACTOR_KLU;
}

const char *csub_factor_backend_name(csub_factor_backend b)
{
  return (int)b >= 0 && (int)b < 3 ? backend_names[b] : NULL;
}

int csub_factor_backend_parse(const char *name, csub_factor_backend *b)
{
  for (int k = 0; name != NULL && k < 3; ++k)
    if (strcmp(name, backend_names[k]) == 0) {
      *b = (csub_factor_backend)k;
      return CSUB_OK;
    }
  return CSUB_EINPUT;
}

/* Every stored (i, j) needs a stored (j, i): the symmetric backends read one triangle. */
static int pattern_symmetric(const csub_sparse *A)
{
  for (csub_index j = 0; j < A->ncols; ++j)
    for (csub_index q = A->colptr[j]; q < A->colptr[j + 1]; ++q)
      if (csub_sparse_find(A, j, A->rowind[q]) < 0) return 0;
  return 1;
}

int csub_factor_create(csub_context *ctx, const csub_sparse *A, const csub_factor_options *opts,
                       csub_factor **out)
{
  if (out == NULL || A == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "factor: NULL argument");
  *out = NULL;
  csub_factor_options o;
  if (opts)
    o = *opts;
  else
    csub_factor_options_default(&o);
  if (A->nrows != A->ncols)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "factor: matrix is %lld × %lld, not square",
                      (long long)A->nrows, (long long)A->ncols);
  if ((int)o.kind < 0 || (int)o.kind > 1 || (int)o.backend < 0 || (int)o.backend > 2 ||
      (int)o.condense < 0 || (int)o.condense > 1)
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "factor: option out of range (kind %d, backend %d, "
                      "condense %d)",
                      (int)o.kind, (int)o.backend, (int)o.condense);
  if (o.condense == CSUB_FACTOR_CONDENSE_LOCAL && o.local == NULL)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "factor: local condensation needs the local flags");
  if (o.kind == CSUB_FACTOR_SYMMETRIC_INDEFINITE && !pattern_symmetric(A))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "factor: symmetric kind but the pattern is not "
                      "symmetric");
  csub_factor_backend b =
      o.backend == CSUB_FACTOR_AUTO ? csub_factor_choose(o.kind, A->nrows) : o.backend;
  csub_factor *f = calloc(1, sizeof *f);
  if (f == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "factor: out of memory");
  f->ctx = ctx;
  f->backend = b;
  f->kind = o.kind;
  f->n = A->nrows;
  f->type = b == CSUB_FACTOR_MUMPS ? &csub_factor_mumps_type : &csub_factor_klu_type;
  int rc = f->type->create(ctx, A, &o, &f->state);
  if (rc) {
    free(f);
    return rc;
  }
  *out = f;
  return CSUB_OK;
}

void csub_factor_free(csub_factor **fp)
{
  if (fp == NULL || *fp == NULL) return;
  (*fp)->type->free((*fp)->state);
  free(*fp);
  *fp = NULL;
}

csub_factor_backend csub_factor_get_backend(const csub_factor *f)
{
  return f ? f->backend : CSUB_FACTOR_AUTO;
}

csub_index csub_factor_size(const csub_factor *f) { return f ? f->n : 0; }

int csub_factor_factor(csub_factor *f, const csub_sparse *A)
{
  if (f == NULL || A == NULL) return CSUB_ERROR(NULL, CSUB_EINVAL, "factor: NULL argument");
  f->status = FACTOR_NONE;
  int rc = f->type->factor(f->state, A);
  if (rc == CSUB_OK) f->status = FACTOR_OK;
  if (rc == CSUB_ESINGULAR) f->status = FACTOR_SINGULAR;
  return rc;
}

int csub_factor_solve(csub_factor *f, csub_real *b, int nrhs)
{
  if (f == NULL || b == NULL || nrhs < 1)
    return CSUB_ERROR(f ? f->ctx : NULL, CSUB_EINVAL, "factor: solve: bad argument");
  if (f->status != FACTOR_OK)
    return CSUB_ERROR(f->ctx, CSUB_EINVAL, "factor: solve without a valid factorization");
  return f->type->solve(f->state, b, nrhs);
}

int csub_factor_det(const csub_factor *f, int *sign, double *log_abs_det)
{
  if (f == NULL || sign == NULL) return CSUB_ERROR(NULL, CSUB_EINVAL, "factor: det: NULL");
  if (f->status != FACTOR_OK)
    return CSUB_ERROR(f->ctx, CSUB_EINVAL, "factor: det without a valid factorization");
  return f->type->det(f->state, sign, log_abs_det);
}

int csub_factor_inertia(const csub_factor *f, csub_index *n_neg, csub_index *n_zero,
                        csub_index *n_pos)
{
  if (f == NULL) return CSUB_ERROR(NULL, CSUB_EINVAL, "factor: inertia: NULL");
  /* no message: callers ask to learn whether the count exists (KLU falls back to parity) */
  if (f->type->inertia == NULL || f->kind != CSUB_FACTOR_SYMMETRIC_INDEFINITE) return CSUB_EUNAVAIL;
  if (f->status == FACTOR_NONE)
    return CSUB_ERROR(f->ctx, CSUB_EINVAL, "factor: inertia without a factorization");
  return f->type->inertia(f->state, n_neg, n_zero, n_pos);
}

void csub_factor_get_stats(const csub_factor *f, csub_factor_stats *s)
{
  if (s == NULL) return;
  s->n_analyze = s->n_factor = s->n_fresh = s->n_solve = 0;
  s->nnz_factors = -1.0;
  s->n_delayed = -1;
  s->n_null_pivots = -1;
  s->mem_mb = -1.0;
  if (f) f->type->stats(f->state, s);
}
