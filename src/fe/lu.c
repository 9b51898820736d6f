/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sparse LU of the model's matrices through KLU (64-bit klu_l_*, as SUNDIALS on Debian). */
#include <klu.h>
#include <math.h>
#include <stdlib.h>

#include "fe/lu.h"

struct fe_lu {
  csub_fe_model *m;
  klu_l_common common;
  klu_l_symbolic *sym;
  klu_l_numeric *num;
  SuiteSparse_long *ap, *ai; /* KLU wants mutable arrays of its own index type */
};

int fe_lu_create(csub_fe_model *m, fe_lu **out)
{
  *out = NULL;
  fe_lu *lu = calloc(1, sizeof *lu);
  if (!lu) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: LU");
  lu->m = m;
  lu->ap = malloc(((size_t)m->n + 1) * sizeof *lu->ap);
  lu->ai = malloc(((size_t)m->nnz + 1) * sizeof *lu->ai);
  if (!lu->ap || !lu->ai) goto fail;
  for (csub_index i = 0; i <= m->n; i++) lu->ap[i] = (SuiteSparse_long)m->colptr[i];
  for (csub_index i = 0; i < m->nnz; i++) lu->ai[i] = (SuiteSparse_long)m->rowind[i];
  klu_l_defaults(&lu->common);
  lu->sym = klu_l_analyze((SuiteSparse_long)m->n, lu->ap, lu->ai, &lu->common);
  if (!lu->sym) goto fail;
  *out = lu;
  return CSUB_OK;
fail:
  fe_lu_free(&lu);
  return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: KLU analysis of %lld unknowns", (long long)m->n);
}

int fe_lu_factor(fe_lu *lu, const csub_real *A)
{
  /* KLU does not modify the values; the cast drops const for its prototype. */
  double *Ax = (double *)A;
  if (lu->num) {
    if (klu_l_refactor(lu->ap, lu->ai, Ax, lu->sym, lu->num, &lu->common)) {
      /* refactor reuses the old pivots; accept them only if still well conditioned */
      klu_l_rcond(lu->sym, lu->num, &lu->common);
      if (lu->common.rcond > 1e-13) return CSUB_OK;
    }
    klu_l_free_numeric(&lu->num, &lu->common);
  }
  lu->num = klu_l_factor(lu->ap, lu->ai, Ax, lu->sym, &lu->common);
  if (!lu->num || lu->common.status == KLU_SINGULAR)
    return CSUB_ERROR(lu->m->ctx, CSUB_ESINGULAR,
                      "fe: KLU factorization failed (status %ld): singular matrix, missing "
                      "supports or a mechanism", (long)lu->common.status);
  return CSUB_OK;
}

int fe_lu_solve(fe_lu *lu, csub_real *b, int nrhs)
{
  if (!lu->num) return CSUB_EINVAL;
  if (!klu_l_solve(lu->sym, lu->num, (SuiteSparse_long)lu->m->n, nrhs, b, &lu->common))
    return CSUB_ERROR(lu->m->ctx, CSUB_ESOLVER, "fe: KLU solve failed (status %ld)",
                      (long)lu->common.status);
  return CSUB_OK;
}

void fe_lu_free(fe_lu **plu)
{
  if (!plu || !*plu) return;
  fe_lu *lu = *plu;
  if (lu->num) klu_l_free_numeric(&lu->num, &lu->common);
  if (lu->sym) klu_l_free_symbolic(&lu->sym, &lu->common);
  free(lu->ap);
  free(lu->ai);
  free(lu);
  *plu = NULL;
}
