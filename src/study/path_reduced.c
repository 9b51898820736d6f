/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path` of a reduced substructure (reduction != full): the basis and its path
 * problem, the linear response and the monitor's coordinate. */
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "study/path_run.h"

/* Reduced model: the reduced problem's force and tangent (q_frame = 0). */
int csub_study_path_reduced_force(void *user, const csub_real *x, csub_real *f)
{
  ps_run *r = user;
  return r->inner.force(r->inner.user, x, f);
}

int csub_study_path_reduced_tangent(void *user, const csub_real *x, csub_sparse *K)
{
  ps_run *r = user;
  return r->inner.tangent(r->inner.user, x, K);
}

/* Reduced model: the basis (cached or built), its path problem and the expansion
 * buffers; checks that the fe build s is the one the basis was made on. */
int csub_study_path_reduced_setup(ps_run *r, int isub, const csub_model_load_case *lc,
                                  csub_reduce_stats *st, int *cached, double *time_s)
{
  const csub_model_substructure *sub = &r->model->substructures[isub];
  if (strcmp(sub->reduction.load_case, lc->name) != 0)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "%s: path: the reduced substructure '%s' carries the "
                      "load of load case '%s' (reduction.static_states.load_case), but "
                      "solver.path.load_case is '%s' (expected the same case)",
                      r->model->path, sub->name, sub->reduction.load_case, lc->name);
  double t0 = csub_study_wall();
  /* the model's formulation; `stress: auto` (the model2 default) is the mixed (split)
   * reduced model, as in every study (docs/reduction.md, "Defaults") */
  int rc = csub_study_reduce_as(r->ctx, r->model, isub, -1, NULL, 0, &r->red, st, cached);
  *time_s = csub_study_wall() - t0;
  if (rc) return rc;
  if (csub_reduced_n_full(r->red) != r->n)
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "path: the reduced basis has %lld fe unknowns, the "
                      "substructure %lld",
                      (long long)csub_reduced_n_full(r->red), (long long)r->n);
  if ((rc = csub_reduced_path_create(r->ctx, r->red, &r->rp, &r->inner))) return rc;
  r->m = r->inner.n;
  r->q = calloc((size_t)csub_reduced_size(r->red), sizeof *r->q);
  r->xlast = malloc((size_t)r->m * sizeof *r->xlast);
  r->zx = malloc((size_t)r->n * sizeof *r->zx);
  if (!r->q || !r->xlast || !r->zx) return CSUB_ENOMEM;
  return CSUB_OK;
}

/* Reduced model: linear response x = Ā⁻¹ Ψᵀp on the path unknowns (Ā restricted to the
 * non-frame coordinates: the tangent at q = 0), expanded into z. */
int csub_study_path_reduced_linear(ps_run *r, csub_real *z)
{
  const int n = csub_reduced_size(r->red), nf = csub_reduced_n_frame(r->red), m = (int)r->m;
  const csub_real *A = csub_reduced_linear(r->red);
  csub_real *K = malloc((size_t)m * m * sizeof *K), *x = malloc((size_t)m * sizeof *x);
  lapack_int *piv = malloc((size_t)m * sizeof *piv);
  int rc = CSUB_ENOMEM;
  if (K && x && piv) {
    for (int j = 0; j < m; j++)
      for (int i = 0; i < m; i++) K[i + (size_t)m * j] = A[nf + i + (size_t)n * (nf + j)];
    memcpy(x, r->inner.load, (size_t)m * sizeof *x);
    rc = LAPACKE_dgesv(LAPACK_COL_MAJOR, m, 1, K, m, piv, x, m) ? CSUB_ESINGULAR : CSUB_OK;
    const csub_real *zx = rc ? NULL : csub_study_path_full_state(r, x);
    if (rc == CSUB_OK && zx == NULL) rc = CSUB_ECONV;
    if (zx) memcpy(z, zx, (size_t)r->n * sizeof *z);
  }
  free(K), free(x), free(piv);
  if (rc == CSUB_ESINGULAR)
    CSUB_ERROR(r->ctx, rc, "path: the reduced stiffness with the frame held is singular");
  return rc;
}

/* Reduced model: index in x of the constraint column that is the monitor point's dof
 * (its coordinate is that displacement exactly: internal modes vanish on interfaces);
 * −1 if the monitor is not an interface dof. */
csub_index csub_study_path_reduced_monitor(const ps_run *r)
{
  const int n = csub_reduced_size(r->red), nf = csub_reduced_n_frame(r->red);
  for (int i = nf; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(r->red, i);
    if (mi->kind == CSUB_MODE_CONSTRAINT && mi->point == r->mon_point && mi->dof == r->mon_comp)
      return i - nf;
  }
  return -1;
}
