/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A matrix restricted to a subset of the unknowns (interfaces held, frame clamped),
 * with a position map so its values are refreshed from the full pattern without
 * search or allocation; one symbolic analysis (csub_factor, symmetric-indefinite). */
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

void red_sub_free(red_sub **s)
{
  if (s == NULL || *s == NULL) return;
  free((*s)->keep);
  free((*s)->to_sub);
  free((*s)->from_sub);
  free((*s)->pos);
  csub_sparse_free(&(*s)->A);
  csub_factor_free(&(*s)->fac);
  free(*s);
  *s = NULL;
}

int red_sub_create(csub_context *ctx, const csub_sparse *full, const csub_index *keep,
                   csub_factor_backend backend, red_sub **out)
{
  *out = NULL;
  red_sub *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: restricted matrix");
  const csub_index N = full->ncols;
  int rc = CSUB_ENOMEM;
  s->N = N;
  s->keep = malloc((size_t)N * sizeof *s->keep);
  s->to_sub = malloc((size_t)N * sizeof *s->to_sub);
  s->from_sub = malloc((size_t)N * sizeof *s->from_sub);
  if (!s->keep || !s->to_sub || !s->from_sub) goto fail;
  for (csub_index i = 0; i < N; i++) {
    s->keep[i] = keep[i] != 0;
    s->to_sub[i] = s->keep[i] ? s->n : -1;
    if (s->keep[i]) s->from_sub[s->n++] = i;
  }
  if ((rc = csub_sparse_submatrix(ctx, full, s->keep, &s->A))) goto fail;
  rc = CSUB_ENOMEM;
  s->pos = malloc((size_t)(s->A->nnz > 0 ? s->A->nnz : 1) * sizeof *s->pos);
  if (!s->pos) goto fail;
  /* both matrices list rows in ascending order, so the kept entries of a kept
   * column appear in the same order in both */
  csub_index q = 0;
  for (csub_index j = 0; j < N; j++) {
    if (!s->keep[j]) continue;
    for (csub_index k = full->colptr[j]; k < full->colptr[j + 1]; k++)
      if (s->keep[full->rowind[k]]) s->pos[q++] = k;
  }
  if (q != s->A->nnz) {
    rc = CSUB_ERROR(ctx, CSUB_EINTERNAL, "reduce: restricted pattern mismatch");
    goto fail;
  }
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = backend;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  if ((rc = csub_factor_create(ctx, s->A, &o, &s->fac))) goto fail;
  *out = s;
  return CSUB_OK;
fail:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: restricted matrix");
  red_sub_free(&s);
  return rc;
}

int red_sub_factor(red_sub *s, const csub_sparse *full)
{
  for (csub_index k = 0; k < s->A->nnz; k++) s->A->values[k] = full->values[s->pos[k]];
  return csub_factor_factor(s->fac, s->A);
}
