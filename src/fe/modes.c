/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Natural modes A_lin x = ω² M x and linear buckling (A_lin + λ A1(z0)) x = 0,
 * through the la room's ARPACK drivers (eigen.h) on views of the model's
 * matrices in its one sparse pattern. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/eigen.h"
#include "fe/lu.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A csub_sparse view of a value array in the model's pattern (not owned). */
static csub_sparse pattern_view(const csub_fe_model *m, csub_real *values)
{
  csub_sparse v = {m->n, m->n, m->nnz, m->colptr, m->rowind, values};
  return v;
}

int csub_fe_modes(csub_fe_model *m, int n_modes, csub_real shift_hz, csub_real *freq_hz,
                  csub_real *shapes)
{
  if (!m || !freq_hz) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  const int n = (int)m->n;
  if (n_modes < 1 || 2 * n_modes + 1 >= n)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: %d modes requested of %d unknowns", n_modes, n);
  /* ARPACK works on the free unknowns only: eliminated dofs are not in z. */
  const csub_real sigma = (shift_hz < 0 ? -1 : 1) * pow(2 * M_PI * shift_hz, 2);
  csub_real *w2 = malloc((size_t)n_modes * sizeof *w2);
  if (!w2) return CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: modes workspace");
  csub_sparse K = pattern_view(m, m->Alin), M = pattern_view(m, m->M);
  csub_eigen_stats st;
  int rc = csub_eigen_shift_invert_on(m->ctx, m->factorization, &K, &M, sigma, n_modes, NULL, w2,
                                      shapes, &st);
  if (rc == CSUB_OK) {
    for (int i = 0; i < n_modes; i++)
      freq_hz[i] = (w2[i] < 0 ? -1 : 1) * sqrt(fabs(w2[i])) / (2 * M_PI);
    csub_log(m->ctx, 2, "fe_modes: n = %d, lowest_hz = %.6g, max_rel_residual = %.3g", n_modes,
             freq_hz[0], st.max_rel_residual);
  }
  free(w2);
  return rc;
}

/* ----------------------------------------------------------- buckling */

/* (A_lin + λ A1(z0)) x = 0 about the linear prestress state; load factors of
 * smallest magnitude, positive ones first (eigen.h's csub_eigen_buckling). */
int csub_fe_buckle(csub_fe_model *m, int n_req, csub_real *factors, csub_real *shapes)
{
  if (!m || !factors) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  const int n = (int)m->n;
  if (n_req < 1 || n_req + 4 >= n)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: %d buckling modes requested of %d unknowns", n_req,
                      n);
  int rc = CSUB_OK;
  fe_lu *lu = NULL;
  csub_real *A1 = malloc(((size_t)m->nnz + 1) * sizeof *A1);
  csub_real *z0 = malloc((size_t)n * sizeof *z0);
  csub_real *zs = calloc((size_t)n, sizeof *zs);
  if (!A1 || !z0 || !zs) {
    rc = CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: buckling workspace");
    goto done;
  }
  if ((rc = fe_lu_create(m, &lu)) || (rc = fe_lu_factor(lu, m->Alin))) goto done;
  for (int i = 0; i < n; i++) z0[i] = m->p[i];
  if ((rc = fe_lu_solve(lu, z0, 1))) goto done; /* linear solution at λ = 1 */
  /* Classical linear buckling about the linear PRESTRESS state: keep only the
   * stress resultants of z0. A1 of the full z0 would add the coupling of the
   * prestate rotations with the stress unknowns (uN blocks), which is not a
   * prestress effect and yields spurious ±λ pairs on bending-dominated
   * structures (the cantilever tube under a tip force). */
  for (csub_index e = 0; e < m->n_elem; e++)
    for (int k = 0; k < m->nst; k++) {
      csub_index j = m->sdof[(size_t)e * m->nst + k];
      if (j >= 0) zs[j] = z0[j];
    }
  if ((rc = fe_cubic_values(m, zs, A1))) goto done;
  /* follower pressure: tangent A_lin + λ(A1(z0) − K_L), K_L at the reference state
   * (the classical linear buckling of pressure-loaded shells, e.g. the ring's 3EI/R³) */
  fe_load_stiffness_add(m, NULL, -1.0, A1);
  csub_sparse A = pattern_view(m, m->Alin), B = pattern_view(m, A1);
  csub_eigen_stats st;
  rc = csub_eigen_buckling_on(m->ctx, m->factorization, &A, &B, n_req, NULL, factors, shapes, &st);
done:
  fe_lu_free(&lu);
  free(A1);
  free(z0);
  free(zs);
  return rc;
}
