/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output fields of beam_mixed: axial force, torsion, end bending moments, shear forces. */
#include <math.h>

#include "fe/beam/beam_internal.h"

const char *const csub_beam_output_names[CSUB_BEAM_N_OUTPUT] = {
    "N_N", "Mt_Nm", "My0_Nm", "Mz0_Nm", "My1_Nm", "Mz1_Nm", "Qy_N", "Qz_N"};

/* Second derivative of the Hermite cubic with nodal (v0, s0, v1, s1), s = v', at
 * x = 0 (end 0) or x = L (end 1). */
static csub_real hermite_curvature(const csub_real q[4], csub_real L, int end)
{
  if (end == 0) return (-6.0 * q[0] - 4.0 * L * q[1] + 6.0 * q[2] - 2.0 * L * q[3]) / (L * L);
  return (6.0 * q[0] + 2.0 * L * q[1] - 6.0 * q[2] + 4.0 * L * q[3]) / (L * L);
}

/* N is the element's own unknown (equal to EA ε at equilibrium); Mt = GJ φ';
 * Mz = EI_z v'', My = −EI_y w'' at each end (from the Hermite field, Euler–Bernoulli;
 * with shear flexibility these end values are those of the Hermite field only).
 * The shear forces on the face of outward normal +x are the moments' slopes,
 * Qy = -dMz/dx, Qz = dMy/dx (the resultants M = r x F of the part beyond the section:
 * a tip force F along y gives Mz = F (L - x) and Qy = F), constant in the element as
 * the Hermite field's moments are linear. */
int csub_beam_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                     csub_real *out, csub_real *work)
{
  if (!z_e || !out || !work) return CSUB_EINVAL;
  csub_beam_geom g;
  int rc = csub_beam_geometry(X, sec, 0, &g);
  if (rc != CSUB_OK) return rc;
  csub_real *zl = work + CSUB_BEAM_W_VEC;
  for (int i = 0; i < CSUB_BEAM_NE; i++)
    if (!isfinite(z_e[i])) return CSUB_ERECOVERABLE;
  csub_beam_vector_to_local(g.rot, z_e, zl);
  const csub_real L = g.length;
  const csub_real qv[4] = {zl[1], zl[5], zl[7], zl[11]};
  const csub_real qw[4] = {zl[2], -zl[4], zl[8], -zl[10]};
  out[0] = zl[CSUB_BEAM_N_INDEX];
  out[1] = g.gj * (zl[9] - zl[3]) / L;
  out[2] = -g.eiy * hermite_curvature(qw, L, 0);
  out[3] = g.eiz * hermite_curvature(qv, L, 0);
  out[4] = -g.eiy * hermite_curvature(qw, L, 1);
  out[5] = g.eiz * hermite_curvature(qv, L, 1);
  out[6] = -(out[5] - out[3]) / L;
  out[7] = (out[4] - out[2]) / L;
  return CSUB_OK;
}
