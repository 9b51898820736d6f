/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sign of det of a kind's tangent relative to rest, by KLU (dyn/det_sign.h). */
#include <stdlib.h>
#include <string.h>

#include "corosub/sparse.h"
#include "dyn/det_sign.h"
#include "dyn/dyn_impl.h"
#include "la/klu_dd_worker.h"

struct csub_dyn_det {
  const csub_dyn_sub_kind *kind;
  void *self;
  csub_index n, nnz;
  csub_sparse *K;        /* K_q at c_j = 0 in the kind's pattern */
  csub_real *D;          /* [nnz] scratch for the jacobian's Dv */
  csub_real *zero;       /* [2n] the state at rest */
  csub_klu *klu;         /* without element stress blocks */
  csub_klu_schur *schur; /* instead of klu when the stresses form element blocks */
  int det0;              /* sign of det at rest, 0 = not yet */
};

int csub_dyn_det_create(csub_context *ctx, const csub_dyn_sub_kind *kind, void *self,
                        const csub_dyn_tangent_env *env, csub_dyn_det **out)
{
  *out = NULL;
  csub_dyn_det *t = calloc(1, sizeof *t);
  if (t == NULL) return CSUB_ENOMEM;
  t->kind = kind;
  t->self = self;
  t->n = kind->n_coords(self);
  const csub_index *colptr, *rowind;
  kind->pattern(self, &t->nnz, &colptr, &rowind);
  unsigned char *alg = malloc((size_t)t->n + 1);
  int rc = csub_sparse_create_csc(ctx, t->n, t->n, colptr, rowind, NULL, &t->K);
  t->D = malloc(((size_t)t->nnz + 1) * sizeof *t->D);
  t->zero = calloc(2 * (size_t)t->n + 1, sizeof *t->zero);
  if (rc == CSUB_OK && (!alg || !t->D || !t->zero)) rc = CSUB_ENOMEM;
  for (csub_index i = 0; rc == CSUB_OK && i < t->n; i++)
    alg[i] = (unsigned char)kind->algebraic(self, i);
  csub_index largest = 0, blocks = 0;
  if (rc == CSUB_OK) rc = csub_klu_schur_largest_block(t->K, alg, &largest, &blocks);
  if (rc == CSUB_OK && blocks >= 2 && largest <= 32) {
    rc = csub_klu_schur_create(ctx, t->K, alg, 32, &t->schur);
    /* the condensed displacement stiffness as two KLU substructures on the run's worker
     * (its diagonal pivots hold while the tangent is definite; else one KLU again) */
    if (rc == CSUB_OK && env->threads >= 2 && env->split)
      rc =
          csub_klu_schur_split(t->schur, env->worker ? 1 : env->threads, CSUB_DYN_THREADS_MIN_SIZE);
    if (rc == CSUB_OK && env->worker) csub_klu_schur_set_worker(t->schur, env->worker);
  } else if (rc == CSUB_OK)
    rc = csub_klu_create(ctx, t->K, &t->klu);
  free(alg);
  if (rc) {
    csub_dyn_det_free(&t);
    return rc;
  }
  *out = t;
  return CSUB_OK;
}

/* Factor K_q at (fr, q, v) and take its determinant's sign. */
static int factor_sign(csub_dyn_det *t, const csub_dyn_frame_state *fr, const csub_real *q,
                       const csub_real *v, int *sign)
{
  double lad = 0;
  int rc = t->kind->jacobian(t->self, fr, q, v, 0, t->K->values, t->D);
  if (rc) return rc;
  if (t->schur) {
    rc = csub_klu_schur_factor(t->schur, t->K);
    return rc ? rc : csub_klu_schur_det_sign(t->schur, sign, &lad);
  }
  rc = csub_klu_factor(t->klu, t->K);
  return rc ? rc : csub_klu_det_sign(t->klu, sign, &lad);
}

int csub_dyn_det_eval(csub_dyn_det *t, const csub_dyn_frame_state *fr, const csub_real *q,
                      const csub_real *v, int *sign)
{
  *sign = 0;
  int rc;
  if (t->det0 == 0) { /* the sign at rest (q = 0, no rotation) */
    csub_dyn_frame_state f0;
    memset(&f0, 0, sizeof f0);
    if ((rc = factor_sign(t, &f0, t->zero, t->zero + t->n, &t->det0))) return rc;
  }
  int sg = 0;
  rc = factor_sign(t, fr, q, v, &sg);
  if (rc == CSUB_ESINGULAR) sg = 0, rc = CSUB_OK;
  if (rc) return rc;
  *sign = sg * t->det0;
  return CSUB_OK;
}

long csub_dyn_det_separator(const csub_dyn_det *t)
{
  return t ? (long)csub_klu_schur_separator_size(t->schur) : 0;
}

void csub_dyn_det_free(csub_dyn_det **tp)
{
  if (tp == NULL || *tp == NULL) return;
  csub_dyn_det *t = *tp;
  csub_sparse_free(&t->K);
  free(t->D);
  free(t->zero);
  csub_klu_free(&t->klu);
  csub_klu_schur_free(&t->schur);
  free(t);
  *tp = NULL;
}
