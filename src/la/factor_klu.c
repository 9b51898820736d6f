/* SPDX-License-Identifier: GPL-3.0-or-later */
/* KLU backend of csub_factor: csub_klu, or csub_klu_schur when the local blocks are
 * condensed first. LU with partial pivoting gives the determinant but not the inertia. */
#include <stdlib.h>

#include "la/factor_impl.h"

typedef struct klu_state {
  csub_klu *klu;         /* CONDENSE_NONE */
  csub_klu_schur *schur; /* CONDENSE_LOCAL */
  csub_index n;
  long n_solve;
} klu_state;

static void klu_state_free(void *state)
{
  klu_state *s = state;
  if (s == NULL) return;
  csub_klu_free(&s->klu);
  csub_klu_schur_free(&s->schur);
  free(s);
}

static int klu_state_create(csub_context *ctx, const csub_sparse *A, const csub_factor_options *o,
                            void **state)
{
  csub_klu_ordering ord;
  switch (o->ordering) {
  case CSUB_FACTOR_ORDERING_AUTO:
  case CSUB_FACTOR_ORDERING_COLAMD:
    ord = CSUB_KLU_ORDERING_COLAMD;
    break;
  case CSUB_FACTOR_ORDERING_AMD:
    ord = CSUB_KLU_ORDERING_AMD;
    break;
  default:
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL, "factor: KLU has no ordering %d (AMD or COLAMD)",
                      (int)o->ordering);
  }
  klu_state *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "factor: out of memory");
  s->n = A->nrows;
  int rc;
  if (o->condense == CSUB_FACTOR_CONDENSE_LOCAL) {
    /* csub_klu_schur orders S by COLAMD, as csub_klu_create */
    rc = csub_klu_schur_create(ctx, A, o->local, o->max_block, &s->schur);
  } else {
    rc = csub_klu_create_ordered(ctx, A, ord, &s->klu);
  }
  if (rc) {
    klu_state_free(s);
    return rc;
  }
  *state = s;
  return CSUB_OK;
}

static int klu_state_factor(void *state, const csub_sparse *A)
{
  klu_state *s = state;
  return s->schur ? csub_klu_schur_factor(s->schur, A) : csub_klu_factor(s->klu, A);
}

static int klu_state_solve(void *state, csub_real *b, int nrhs)
{
  klu_state *s = state;
  s->n_solve++;
  if (s->klu) return csub_klu_solve(s->klu, b, nrhs);
  for (int r = 0; r < nrhs; ++r) { /* csub_klu_schur solves one column at a time */
    int rc = csub_klu_schur_solve(s->schur, b + (size_t)r * (size_t)s->n);
    if (rc) return rc;
  }
  return CSUB_OK;
}

static int klu_state_det(const void *state, int *sign, double *log_abs_det)
{
  const klu_state *s = state;
  return s->schur ? csub_klu_schur_det_sign(s->schur, sign, log_abs_det)
                  : csub_klu_det_sign(s->klu, sign, log_abs_det);
}

static void klu_state_stats(const void *state, csub_factor_stats *st)
{
  const klu_state *s = state;
  csub_klu_stats ks;
  if (s->schur)
    csub_klu_schur_get_stats(s->schur, &ks);
  else
    csub_klu_get_stats(s->klu, &ks);
  st->n_analyze = ks.n_analyze;
  st->n_factor = ks.n_factor + ks.n_refactor;
  st->n_fresh = ks.n_factor;
  st->n_solve = s->n_solve;
}

const csub_factor_type csub_factor_klu_type = {
    .name = "klu",
    .create = klu_state_create,
    .factor = klu_state_factor,
    .solve = klu_state_solve,
    .det = klu_state_det,
    .inertia = NULL, /* LU with partial pivoting keeps no congruence: only the det sign */
    .stats = klu_state_stats,
    .free = klu_state_free,
};
