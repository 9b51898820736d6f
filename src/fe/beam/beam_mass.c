/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mass matrix of beam_mixed (consistent or lumped; the axial force N carries no inertia). */
#include <string.h>

#include "fe/beam/beam_internal.h"

/* Consistent mass: translations ρA with the same shape functions as the stiffness
 * (linear u, Hermite v and w: the ρAL/420 matrix), rotary inertia ρI_z ∫ v'² and
 * ρI_y ∫ w'² (= ρI·G with the Hermite geometric matrix), and polar inertia
 * ρ(I_y + I_z) for twist with linear φ (the polar moment of area, not the torsion
 * constant J: for a non-circular section J < I_y + I_z, but the inertia of spin
 * about the axis is ρ I_p).
 * Lumped: ρAL/2 on every translation; bending rotations by HRZ (diagonal scaling of
 * the Hermite mass: ρAL³/78) plus ρI L/2; twist ρ I_p L/2. The rotational 3x3
 * nodal block is diagonal in the element frame, so in global axes it is a full
 * 3x3 block unless the element is axis-aligned. */
static void mass_local(const csub_beam_geom *g, const csub_element_section *sec, int lumped,
                       csub_real *M)
{
  const int n = CSUB_BEAM_NE;
  const csub_real L = g->length, rho = sec->density;
  const csub_real m = rho * sec->area * L, ip = sec->iy + sec->iz;
  memset(M, 0, sizeof(csub_real) * (size_t)(n * n));
  if (lumped) {
    for (int a = 0; a < 2; a++) {
      const int o = 6 * a;
      M[(o + 0) * (n + 1)] = M[(o + 1) * (n + 1)] = M[(o + 2) * (n + 1)] = 0.5 * m;
      M[(o + 3) * (n + 1)] = 0.5 * rho * ip * L;
      M[(o + 4) * (n + 1)] = m * L * L / 78.0 + 0.5 * rho * sec->iy * L;
      M[(o + 5) * (n + 1)] = m * L * L / 78.0 + 0.5 * rho * sec->iz * L;
    }
    return;
  }
  const csub_real ca = m / 6.0, ct = rho * ip * L / 6.0;
  M[0 + n * 0] = M[6 + n * 6] = 2.0 * ca;
  M[0 + n * 6] = M[6 + n * 0] = ca;
  M[3 + n * 3] = M[9 + n * 9] = 2.0 * ct;
  M[3 + n * 9] = M[9 + n * 3] = ct;
  const csub_real L2 = L * L;
  const csub_real h[16] = {156.0,     22.0 * L,  54.0,      -13.0 * L, 22.0 * L, 4.0 * L2,
                           13.0 * L,  -3.0 * L2, 54.0,      13.0 * L,  156.0,    -22.0 * L,
                           -13.0 * L, -3.0 * L2, -22.0 * L, 4.0 * L2};
  csub_real G[16];
  csub_beam_hermite_geometric(L, G);
  csub_beam_add_block4(M, csub_beam_dofs_v, NULL, m / 420.0, h);
  csub_beam_add_block4(M, csub_beam_dofs_w, csub_beam_sign_w, m / 420.0, h);
  csub_beam_add_block4(M, csub_beam_dofs_v, NULL, rho * sec->iz, G);
  csub_beam_add_block4(M, csub_beam_dofs_w, csub_beam_sign_w, rho * sec->iy, G);
}

int csub_beam_mass(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
                   csub_real *work)
{
  if (!M || !work) return CSUB_EINVAL;
  csub_beam_geom g;
  int rc = csub_beam_geometry(X, sec, 1, &g);
  if (rc != CSUB_OK) return rc;
  csub_real *Ml = work + CSUB_BEAM_W_LOCAL;
  mass_local(&g, sec, lumped, Ml);
  csub_beam_matrix_to_global(g.rot, Ml, M, work + CSUB_BEAM_W_TMP);
  return CSUB_OK;
}
