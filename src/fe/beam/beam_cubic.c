/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A1(z) and the cubic force of beam_mixed: Hessian of ½∫ N (v'² + w'²) dx (seed Eqs. 12–15). */
#include <math.h>
#include <string.h>

#include "fe/beam/beam_internal.h"

/* With q_v = (v0, θz0, v1, θz1), q_w = (w0, θy0, w1, θy1) and the geometric matrix G
 * of Hermite cubics, the cubic energy is C = ½ N (q_vᵀ G q_v + q_wᵀ G_w q_w)
 * (G_w = S G S, S = diag(1, −1, 1, −1) since θ_y = −w'). Its Hessian A1 is
 *   uu-block N·G (the classical geometric stiffness), uN-blocks G q, NN = 0,
 * linear in z, and ⅙ zᵀA1 z = C, ½ A1 z = ∇C. Torsion–bending (Wagner) terms of
 * moderate rotations are neglected (docs/beam.md). */
int csub_beam_cubic(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                    csub_real *A1, csub_real *f3, csub_real *work)
{
  if (!z_e || (!A1 && !f3) || !work) return CSUB_EINVAL;
  csub_beam_geom g;
  int rc = csub_beam_geometry(X, sec, 0, &g);
  if (rc != CSUB_OK) return rc;
  for (int i = 0; i < CSUB_BEAM_NE; i++)
    if (!isfinite(z_e[i])) return CSUB_ERECOVERABLE; /* bad state: cut the step */

  const int n = CSUB_BEAM_NE, iN = CSUB_BEAM_N_INDEX;
  csub_real *Al = work + CSUB_BEAM_W_LOCAL;
  csub_real *zl = work + CSUB_BEAM_W_VEC, *fl = zl + n;
  csub_beam_vector_to_local(g.rot, z_e, zl);
  const csub_real N = zl[iN];

  csub_real G[16], gq[2][4] = {{0}}, qgq = 0.0;
  csub_beam_hermite_geometric(g.length, G);
  const int *dofs[2] = {csub_beam_dofs_v, csub_beam_dofs_w};
  const csub_real *sgn[2] = {NULL, csub_beam_sign_w};

  memset(Al, 0, sizeof(csub_real) * (size_t)(n * n));
  memset(fl, 0, sizeof(csub_real) * (size_t)n);
  for (int p = 0; p < 2; p++) {
    const int *d = dofs[p];
    csub_beam_add_block4(Al, d, sgn[p], N, G);
    for (int a = 0; a < 4; a++) {
      const csub_real sa = sgn[p] ? sgn[p][a] : 1.0;
      csub_real s = 0.0;
      for (int b = 0; b < 4; b++) {
        const csub_real sb = sgn[p] ? sgn[p][b] : 1.0;
        s += sa * sb * G[4 * a + b] * zl[d[b]];
      }
      gq[p][a] = s; /* (G_p q_p)_a, the slope-weighted vector */
      qgq += zl[d[a]] * s;
    }
    for (int a = 0; a < 4; a++) {
      Al[d[a] + n * iN] = gq[p][a];
      Al[iN + n * d[a]] = gq[p][a];
      fl[d[a]] = N * gq[p][a];
    }
  }
  fl[iN] = 0.5 * qgq;

  if (A1) csub_beam_matrix_to_global(g.rot, Al, A1, work + CSUB_BEAM_W_TMP);
  if (f3) csub_beam_vector_to_global(g.rot, fl, f3);
  return CSUB_OK;
}
