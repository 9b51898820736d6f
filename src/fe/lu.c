/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sparse factorization of symmetric matrices in the model's pattern (csub_factor on the
 * model's backend: MUMPS LDLᵀ or KLU). */
#include <stdlib.h>

#include "fe/lu.h"

struct fe_lu {
  csub_fe_model *m;
  csub_factor *fac;
  csub_sparse view; /* the model's pattern with caller-supplied values (not owned) */
};

int fe_lu_create(csub_fe_model *m, fe_lu **out)
{
  *out = NULL;
  fe_lu *lu = calloc(1, sizeof *lu);
  if (!lu) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: LU");
  lu->m = m;
  lu->view = *m->Alin_s;
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = m->factorization;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE; /* A_lin and the tangents: energy Hessians */
  int rc = csub_factor_create(m->ctx, &lu->view, &o, &lu->fac);
  if (rc) {
    free(lu);
    return rc;
  }
  *out = lu;
  return CSUB_OK;
}

int fe_lu_factor(fe_lu *lu, const csub_real *A)
{
  lu->view.values = (csub_real *)A; /* csub_factor_factor reads the values only */
  int rc = csub_factor_factor(lu->fac, &lu->view);
  if (rc == CSUB_ESINGULAR)
    return CSUB_ERROR(lu->m->ctx, rc, "fe: singular matrix (missing supports or a mechanism): %s",
                      csub_context_last_error(lu->m->ctx));
  return rc;
}

int fe_lu_solve(fe_lu *lu, csub_real *b, int nrhs) { return csub_factor_solve(lu->fac, b, nrhs); }

void fe_lu_free(fe_lu **plu)
{
  if (!plu || !*plu) return;
  csub_factor_free(&(*plu)->fac);
  free(*plu);
  *plu = NULL;
}
