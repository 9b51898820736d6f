/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The constant inertia operators of a reduced substructure in a moving frame (one builder). */
#include <stdlib.h>

#include "corosub/sparse.h"
#include "dyn/point_fields.h"
#include "dyn/reduced_inertia.h"

static csub_real dot(csub_index n, const csub_real *a, const csub_real *b)
{
  csub_real t = 0;
  for (csub_index i = 0; i < n; i++) t += a[i] * b[i];
  return t;
}

int csub_reduced_inertia_build(csub_fe_model *fe, const csub_real *P, int n,
                               const csub_real origin[3], int n_axes, const csub_real axes[][3],
                               const csub_reduced_inertia *o)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  const size_t Nn = (size_t)N * n;
  csub_point_fields fl = {0};
  csub_sparse *M = NULL;
  csub_real *MP = malloc(Nn * sizeof *MP);
  csub_real *SP = malloc(Nn * (size_t)n_axes * sizeof *SP);
  csub_real *MSP = malloc(Nn * (size_t)n_axes * sizeof *MSP);
  csub_real *Gm = malloc(6 * (size_t)N * sizeof *Gm);
  csub_real *MG = malloc(6 * (size_t)N * sizeof *MG);
  int rc = CSUB_ENOMEM;
  if (!MP || !SP || !MSP || !Gm || !MG) goto done;
  if ((rc = csub_point_fields_init(fe, origin, &fl))) goto done;
  if ((rc = csub_fe_matrix_create(fe, &M)) || (rc = csub_fe_mass(fe, M))) goto done;
  /* M P, S_m P, M S_m P, Γ, M Γ */
  for (int j = 0; j < n; j++) csub_sparse_matvec(M, P + (size_t)N * j, MP + (size_t)N * j);
  for (int m = 0; m < n_axes; m++)
    for (int j = 0; j < n; j++) {
      csub_real *sp = SP + Nn * m + (size_t)N * j;
      csub_point_fields_cross(&fl, axes[m], P + (size_t)N * j, sp);
      csub_sparse_matvec(M, sp, MSP + Nn * m + (size_t)N * j);
    }
  for (int k = 0; k < 6; k++) {
    csub_point_fields_rigid(&fl, k, Gm + (size_t)N * k);
    csub_sparse_matvec(M, Gm + (size_t)N * k, MG + (size_t)N * k);
  }
  for (int k = 0; k < 6; k++)
    for (int l = 0; l < 6; l++) o->RB[k + 6 * l] = dot(N, Gm + (size_t)N * k, MG + (size_t)N * l);
  for (int j = 0; j < n; j++) {
    const csub_real *mpj = MP + (size_t)N * j;
    for (int i = 0; i < n; i++) o->Mr[i + (size_t)n * j] = dot(N, P + (size_t)N * i, mpj);
    for (int k = 0; k < 6; k++) o->C[j + (size_t)n * k] = dot(N, mpj, Gm + (size_t)N * k);
  }
  for (int m = 0; m < n_axes; m++) {
    const csub_real *SPm = SP + Nn * m;
    for (int j = 0; j < n; j++) {
      for (int i = 0; i < n; i++) /* G_m[i,j] = (M P_i)ᵀ S_m P_j */
        o->G[m][i + (size_t)n * j] = dot(N, MP + (size_t)N * i, SPm + (size_t)N * j);
      for (int k = 0; k < 6; k++) /* D_m[j,k] = P_jᵀ S_m M Γ_k = −(S_m P_j)ᵀ M Γ_k */
        o->D[m][j + (size_t)n * k] = -dot(N, SPm + (size_t)N * j, MG + (size_t)N * k);
    }
    for (int l = 0; l < n_axes; l++) /* E_ml[i,j] = P_iᵀ S_m M S_l P_j (S_mᵀ = −S_m) */
      for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
          o->E[3 * m + l][i + (size_t)n * j] =
              -dot(N, SPm + (size_t)N * i, MSP + Nn * l + (size_t)N * j);
  }
  rc = CSUB_OK;
done:
  csub_sparse_free(&M);
  csub_point_fields_free(&fl);
  free(MP);
  free(SP);
  free(MSP);
  free(Gm);
  free(MG);
  return rc;
}
