/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The number of unstable directions of a system's tangent at the output state (dyn.h
 * csub_dyn_tangent_unstable): full systems by an LDLᵀ (MUMPS) of its symmetric part,
 * reduced ones by the negative eigenvalues λ of the reduced pencil. */
#include <stdlib.h>
#include <string.h>

#include "dyn/dyn_impl.h"

/* The LDLᵀ count of a system whose kind has no tangent eigenvalues (the full kind). */
struct csub_dyn_count {
  csub_sparse *Ks;  /* the kind's pattern; values (Kq + Kqᵀ)/2 */
  csub_real *Ds;    /* [nnzP] scratch for the jacobian's Dv */
  csub_index *tmap; /* [nnzP] position of the transposed entry */
  csub_factor *fac; /* MUMPS, symmetric-indefinite: its inertia */
  csub_index neg0;  /* negative pivots at rest (the stress unknowns') */
  int have_neg0;    /* neg0 computed */
};

void csub_dyn_count_free(struct csub_dyn_count **c)
{
  if (!c || !*c) return;
  csub_sparse_free(&(*c)->Ks);
  free((*c)->Ds);
  free((*c)->tmap);
  csub_factor_free(&(*c)->fac);
  free(*c);
  *c = NULL;
}

/* The symmetric part's pattern (the kind's, which must be structurally symmetric), the
 * transpose map and the factorization, once. CSUB_EUNAVAIL for an unsymmetric pattern. */
static int count_setup(csub_dyn *d)
{
  if (d->count && d->count->fac) return CSUB_OK;
  csub_dyn_count_free(&d->count);
  struct csub_dyn_count *c = calloc(1, sizeof *c);
  if (!c) return CSUB_ERROR(d->ctx, CSUB_ENOMEM, "dyn: tangent count");
  d->count = c;
  int rc = csub_sparse_create_csc(d->ctx, d->n, d->n, d->Pcol, d->Prow, NULL, &c->Ks);
  if (rc) return rc;
  c->Ds = malloc(((size_t)d->nnzP + 1) * sizeof *c->Ds);
  c->tmap = malloc(((size_t)d->nnzP + 1) * sizeof *c->tmap);
  if (!c->Ds || !c->tmap) return CSUB_ERROR(d->ctx, CSUB_ENOMEM, "dyn: tangent count");
  for (csub_index j = 0; j < d->n; j++)
    for (csub_index q = c->Ks->colptr[j]; q < c->Ks->colptr[j + 1]; q++) {
      c->tmap[q] = csub_sparse_find(c->Ks, j, c->Ks->rowind[q]);
      if (c->tmap[q] < 0) return CSUB_EUNAVAIL;
    }
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = CSUB_FACTOR_MUMPS; /* the backend that counts, at every size */
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  return csub_factor_create(d->ctx, c->Ks, &o, &c->fac);
}

/* Negative eigenvalues of sym K_q(q, v) in the frame state fr. */
static int count_at(csub_dyn *d, const csub_dyn_frame_state *fr, const csub_real *q,
                    const csub_real *v, csub_index *neg)
{
  struct csub_dyn_count *c = d->count;
  csub_real *K = c->Ks->values;
  int rc = d->kind->jacobian(d->sub, fr, q, v, 0, K, c->Ds);
  if (rc) return rc;
  for (csub_index k = 0; k < d->nnzP; k++) { /* (K + Kᵀ)/2, pairs visited once */
    const csub_index t = c->tmap[k];
    if (t <= k) continue;
    const csub_real s = 0.5 * (K[k] + K[t]);
    K[k] = K[t] = s;
  }
  rc = csub_factor_factor(c->fac, c->Ks);
  if (rc && rc != CSUB_ESINGULAR) return rc;
  return csub_factor_inertia(c->fac, neg, NULL, NULL);
}

int csub_dyn_tangent_unstable(csub_dyn *d, csub_index *n_unstable)
{
  if (n_unstable) *n_unstable = -1;
  if (d == NULL || n_unstable == NULL || !d->initialized) return CSUB_EINVAL;
  int rc;
  if (d->kind->tangent_eig) { /* the same dense dsygv as λ_1: M̄ > 0, so the
                                             negative λ are sym K̄'s (Sylvester) */
    if ((rc = csub_dyn_tangent_eig(d, NULL, NULL))) return rc;
    csub_index neg = 0;
    for (csub_index i = 0; i < d->n; i++) neg += d->lam[i] < 0;
    *n_unstable = neg;
    return CSUB_OK;
  }
  rc = count_setup(d);
  if (rc) return rc;
  if (!d->count->have_neg0) { /* at rest (q = 0, no motion): the stress unknowns' pivots */
    csub_dyn_frame_state f0;
    memset(&f0, 0, sizeof f0);
    memset(d->dq, 0, (size_t)d->ny * sizeof *d->dq);
    if ((rc = count_at(d, &f0, d->dq, d->dq + d->n, &d->count->neg0))) return rc;
    d->count->have_neg0 = 1;
  }
  csub_dyn_frame_state fr;
  csub_real m[3];
  if ((rc = csub_dyn_frame_at(d, d->t, &fr, m))) return rc;
  const csub_real *y = N_VGetArrayPointer(d->y);
  csub_index neg = 0;
  if ((rc = count_at(d, &fr, y, y + d->n, &neg))) return rc;
  *n_unstable = neg - d->count->neg0;
  return CSUB_OK;
}
