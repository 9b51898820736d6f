/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Projection-error report: how well Ψ represents a full state z*, in the mass norm
 * or the energy norm of the stiffness condensed on the displacements (the stress
 * part of each vector replaced by the one in linear equilibrium with it). */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

/* x ← [x_u; σ(x_u)] with A_σσ σ = −A_σu x_u (stress unknowns: sub->keep). */
static int condense(const red_sub *s, const csub_sparse *A, csub_real *x, csub_real *work,
                    csub_real *rs)
{
  for (csub_index i = 0; i < s->N; i++)
    if (s->keep[i]) x[i] = 0;
  csub_sparse_matvec(A, x, work);
  for (csub_index i = 0; i < s->n; i++) rs[i] = -work[s->from_sub[i]];
  int rc = csub_factor_solve(s->fac, rs, 1);
  for (csub_index i = 0; i < s->n; i++) x[s->from_sub[i]] = rs[i];
  return rc;
}

int csub_reduced_projection_error(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                                  const csub_real *zstar, csub_reduce_norm norm, csub_real *q,
                                  csub_real *rel)
{
  if (!red || !fe || !zstar || !rel) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  const csub_index N = red->N;
  const int n = red->n;
  if (csub_fe_n_unknowns(fe) != N)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: fe model has %lld unknowns, basis %lld",
                      (long long)csub_fe_n_unknowns(fe), (long long)N);
  csub_sparse *W = NULL;
  red_sub *sub = NULL;
  csub_real *V = malloc((size_t)N * (n + 1) * sizeof *V);   /* condensed copies */
  csub_real *WV = malloc((size_t)N * (n + 1) * sizeof *WV); /* W V */
  csub_real *G = malloc((size_t)(n + 1) * (n + 1) * sizeof *G);
  csub_real *ev = malloc((size_t)(n + 1) * sizeof *ev), *c = malloc((size_t)n * sizeof *c);
  csub_real *work = malloc((size_t)N * sizeof *work), *rs = malloc((size_t)N * sizeof *rs);
  csub_index *smask = calloc((size_t)N, sizeof *smask);
  int rc = CSUB_ENOMEM;
  if (!V || !WV || !G || !ev || !c || !work || !rs || !smask) goto done;
  memcpy(V, red->psi, (size_t)N * n * sizeof *V);
  memcpy(V + (size_t)N * n, zstar, (size_t)N * sizeof *V);
  if ((rc = csub_fe_matrix_create(fe, &W))) goto done;
  if (norm == CSUB_NORM_ENERGY) {
    if ((rc = csub_fe_linear_matrix(fe, W))) goto done;
    for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
      for (int k = 0; k < 64 && csub_fe_stress_index(fe, e, k) >= 0; k++)
        smask[csub_fe_stress_index(fe, e, k)] = 1;
    if ((rc = red_sub_create(ctx, W, smask, csub_fe_factorization(fe), &sub)) ||
        (rc = red_sub_factor(sub, W)))
      goto done;
    for (int k = 0; k <= n; k++)
      if ((rc = condense(sub, W, V + (size_t)N * k, work, rs))) goto done;
  } else if ((rc = csub_fe_mass(fe, W))) {
    goto done;
  }
  for (int k = 0; k <= n; k++) csub_sparse_matvec(W, V + (size_t)N * k, WV + (size_t)N * k);
  const int m = n + 1;
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, m, m, (int)N, 1.0, V, (int)N, WV, (int)N,
              0.0, G, m);
  const csub_real zz = G[n + (size_t)m * n], b0 = 0;
  (void)b0;
  if (!(zz > 0)) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "reduce: the state has zero %s norm",
                    norm == CSUB_NORM_ENERGY ? "energy" : "mass");
    goto done;
  }
  /* q = G_ΨΨ⁺ G_Ψz by the eigen-decomposition (pseudo-inverse: frame fields have no energy) */
  csub_real *b = c;
  for (int i = 0; i < n; i++) b[i] = G[i + (size_t)m * n];
  if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', n, G, m, ev) != 0) {
    rc = CSUB_ERROR(ctx, CSUB_ESOLVER, "reduce: dsyev failed in the projection");
    goto done;
  }
  csub_real emax = 0;
  for (int i = 0; i < n; i++) emax = fmax(emax, fabs(ev[i]));
  csub_real *y = rs; /* y = Vᵀ b / λ, q = V y */
  for (int k = 0; k < n; k++) {
    csub_real s = 0;
    for (int i = 0; i < n; i++) s += G[i + (size_t)m * k] * b[i];
    y[k] = ev[k] > 1e-12 * emax ? s / ev[k] : 0;
  }
  csub_real *qq = work;
  for (int i = 0; i < n; i++) {
    csub_real s = 0;
    for (int k = 0; k < n; k++) s += G[i + (size_t)m * k] * y[k];
    qq[i] = s;
  }
  /* ‖z − Ψq‖² = zz − 2 qᵀb + qᵀ G q = zz − qᵀb at the optimum */
  csub_real qb = 0;
  for (int i = 0; i < n; i++) qb += qq[i] * b[i];
  *rel = sqrt(fmax(zz - qb, 0) / zz);
  if (q) memcpy(q, qq, (size_t)n * sizeof *q);
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: projection workspace");
  csub_sparse_free(&W);
  red_sub_free(&sub);
  free(V), free(WV), free(G), free(ev), free(c), free(work), free(rs), free(smask);
  return rc;
}
