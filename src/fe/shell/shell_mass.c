/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Consistent and lumped mass of the shell_mixed element. */
#include <string.h>

#include "fe/shell/shell_internal.h"

int shell_mass(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
               csub_real *work);

/* Kinetic energy (seed Eqs. 8, 19) with the bilinear interpolation:
 *   translations rho t ∫ N_i N_j dA, rotations (rx, ry and the small rz alike)
 *   rho t³/12 ∫ N_i N_j dA; stress unknowns carry no inertia (zero rows).
 * Each 3x3 node block is a multiple of the identity, hence the same in every
 * frame: no rotation to global axes is needed. Lumped: row sums (N_i >= 0 on
 * a convex quad, so every entry is positive). */
int shell_mass(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
               csub_real *work)
{
  (void)work;
  if (!X || !M) return CSUB_EINVAL;
  int rc = shell_section_check(sec);
  if (rc) return rc;
  shell_geom g;
  rc = shell_geometry(X, &g);
  if (rc) return rc;
  const int ld = SHELL_NE;
  const csub_real t = sec->thickness, mt = sec->density * t, mr = mt * t * t / 12.0;
  csub_real m[4][4] = {{0}};
  for (int q = 0; q < SHELL_NGP; q++)
    for (int a = 0; a < 4; a++)
      for (int b = 0; b < 4; b++) m[a][b] += g.N[q][a] * g.N[q][b] * g.dA[q];
  if (lumped)
    for (int a = 0; a < 4; a++) {
      csub_real s = 0.0;
      for (int b = 0; b < 4; b++) {
        s += m[a][b];
        m[a][b] = 0.0;
      }
      m[a][a] = s;
    }
  memset(M, 0, sizeof(csub_real) * SHELL_NE * SHELL_NE);
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++)
      for (int d = 0; d < 3; d++) {
        M[(6 * a + d) + (6 * b + d) * ld] = mt * m[a][b];
        M[(6 * a + 3 + d) + (6 * b + 3 + d) * ld] = mr * m[a][b];
      }
  return CSUB_OK;
}
