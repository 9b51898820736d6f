/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hughes–Brezzi drilling penalty tying rz to the in-plane rotation of the membrane. */
#include "fe/shell/shell_internal.h"

/* W_d = ½ gamma ∫ (rz - ½(v,x - u,y))² dA, gamma = drill_factor G t
 * (drill_factor 1e-3 when the section gives 0). Integrated with 2x2 Gauss,
 * not one point: with one point the penalty has rank 1 and leaves three
 * zero-energy rz patterns per element (a free element would have 9 zero modes,
 * a flat plate mesh singular rz). 2x2 does not lock: for parallelograms the
 * bilinear rz space contains the in-plane rotation of the bilinear membrane
 * field (span{1, xi, eta}), so rz can follow it exactly; constant-strain
 * states (patch test) have zero drilling energy. */
void shell_drill_add(const shell_geom *g, const csub_element_section *sec, csub_real *A)
{
  const int ld = SHELL_NE;
  const csub_real f = sec->drill_factor > 0.0 ? sec->drill_factor : 1e-3;
  const csub_real gamma = f * sec->young / (2.0 * (1.0 + sec->poisson)) * sec->thickness;
  for (int q = 0; q < SHELL_NGP; q++) {
    csub_real b[12];
    int idx[12];
    for (int i = 0; i < 4; i++) {
      idx[3 * i] = 6 * i;
      idx[3 * i + 1] = 6 * i + 1;
      idx[3 * i + 2] = 6 * i + 5;
      b[3 * i] = 0.5 * g->dNdy[q][i];
      b[3 * i + 1] = -0.5 * g->dNdx[q][i];
      b[3 * i + 2] = g->N[q][i];
    }
    const csub_real w = gamma * g->dA[q];
    for (int a = 0; a < 12; a++)
      for (int c = 0; c < 12; c++) A[idx[a] + idx[c] * ld] += w * b[a] * b[c];
  }
}
