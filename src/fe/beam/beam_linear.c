/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A_lin of beam_mixed: the quadratic part of the mixed energy (seed Eqs. 7, 12). */
#include <string.h>

#include "fe/beam/beam_internal.h"

/* Bending stiffness of one plane, ∫ EI v''² with Hermite cubics; with shear
 * parameter Φ > 0 the exact Timoshenko matrix (Przemieniecki 1968), which
 * reduces to the Hermite one at Φ = 0. Row-major 4x4 for (v0, v0', v1, v1'). */
static void bending_block(csub_real ei, csub_real L, csub_real phi, csub_real B[16])
{
  const csub_real c = ei / ((1.0 + phi) * L * L * L), L2 = L * L;
  const csub_real m[16] = {
      12.0,  6.0 * L,  -12.0, 6.0 * L,  6.0 * L, (4.0 + phi) * L2, -6.0 * L, (2.0 - phi) * L2,
      -12.0, -6.0 * L, 12.0,  -6.0 * L, 6.0 * L, (2.0 - phi) * L2, -6.0 * L, (4.0 + phi) * L2};
  for (int k = 0; k < 16; k++) B[k] = c * m[k];
}

/* Local A_lin (13x13, column-major):
 *   N-part  ∫ N u' dx − N²L/(2EA) = N (u1 − u0) − N² L/(2EA)
 *           → A[N,u0] = −1, A[N,u1] = +1, A[N,N] = −L/EA;
 *   bending ½∫ EI_z v''² + EI_y w''², torsion ½∫ GJ φ'² (linear φ). */
static void linear_local(const csub_beam_geom *g, csub_real *A)
{
  const int n = CSUB_BEAM_NE, iN = CSUB_BEAM_N_INDEX;
  const csub_real L = g->length;
  csub_real B[16];
  memset(A, 0, sizeof(csub_real) * (size_t)(n * n));
  bending_block(g->eiz, L, g->phi_y, B);
  csub_beam_add_block4(A, csub_beam_dofs_v, NULL, 1.0, B);
  bending_block(g->eiy, L, g->phi_z, B);
  csub_beam_add_block4(A, csub_beam_dofs_w, csub_beam_sign_w, 1.0, B);
  const csub_real kt = g->gj / L;
  A[3 + n * 3] = kt;
  A[9 + n * 9] = kt;
  A[3 + n * 9] = -kt;
  A[9 + n * 3] = -kt;
  A[iN + n * 0] = A[0 + n * iN] = -1.0;
  A[iN + n * 6] = A[6 + n * iN] = 1.0;
  A[iN + n * iN] = -L / g->ea;
}

int csub_beam_linear(const csub_real *X, const csub_element_section *sec, csub_real *A_lin,
                     csub_real *work)
{
  if (!A_lin || !work) return CSUB_EINVAL;
  csub_beam_geom g;
  int rc = csub_beam_geometry(X, sec, 0, &g);
  if (rc != CSUB_OK) return rc;
  csub_real *Al = work + CSUB_BEAM_W_LOCAL;
  linear_local(&g, Al);
  csub_beam_matrix_to_global(g.rot, Al, A_lin, work + CSUB_BEAM_W_TMP);
  return CSUB_OK;
}
