/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Element frame of beam_mixed, section constants, and frame<->global transforms. */
#include <math.h>

#include "fe/beam/beam_internal.h"

const int csub_beam_dofs_v[4] = {1, 5, 7, 11};
const int csub_beam_dofs_w[4] = {2, 4, 8, 10};
const csub_real csub_beam_sign_w[4] = {1.0, -1.0, 1.0, -1.0};

static int all_finite(const csub_real *a, int n)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

/* Frame: e1 along X1 − X0, e2 = orientation with its e1 part removed (Gram–Schmidt),
 * e3 = e1 × e2 (right-handed), as in the usual 3D frame-element convention. */
int csub_beam_geometry(const csub_real *X, const csub_element_section *sec, int need_mass,
                       csub_beam_geom *g)
{
  if (!X || !sec || !g) return CSUB_EINVAL;
  if (!all_finite(X, 6)) return CSUB_ERECOVERABLE;
  const csub_real E = sec->young, nu = sec->poisson;
  if (!(E > 0.0) || !(nu > -1.0 && nu < 0.5) || !(sec->area > 0.0) || !(sec->iy > 0.0) ||
      !(sec->iz > 0.0) || !(sec->torsion_j > 0.0) || !(sec->shear_area_y >= 0.0) ||
      !(sec->shear_area_z >= 0.0) || !isfinite(E) || !isfinite(sec->area) || !isfinite(sec->iy) ||
      !isfinite(sec->iz) || !isfinite(sec->torsion_j) || !isfinite(sec->shear_area_y) ||
      !isfinite(sec->shear_area_z))
    return CSUB_EINPUT;
  if (need_mass && !(sec->density >= 0.0 && isfinite(sec->density))) return CSUB_EINPUT;

  csub_real d[3], scale = 0.0;
  for (int k = 0; k < 3; k++) {
    d[k] = X[3 + k] - X[k];
    scale = fmax(scale, fmax(fabs(X[k]), fabs(X[3 + k])));
  }
  const csub_real L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  /* A collapsed element is a bad state, not bad input: let the caller cut the step. */
  if (!(L > 1e-13 * scale) || L == 0.0) return CSUB_ERECOVERABLE;
  csub_real e1[3] = {d[0] / L, d[1] / L, d[2] / L};

  const csub_real *o = sec->orientation;
  if (!all_finite(o, 3)) return CSUB_EINPUT;
  const csub_real onorm = sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
  const csub_real oe = o[0] * e1[0] + o[1] * e1[1] + o[2] * e1[2];
  csub_real e2[3] = {o[0] - oe * e1[0], o[1] - oe * e1[1], o[2] - oe * e1[2]};
  const csub_real n2 = sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
  if (!(onorm > 0.0) || !(n2 > 1e-8 * onorm)) return CSUB_EINPUT;
  for (int k = 0; k < 3; k++) e2[k] /= n2;
  const csub_real e3[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
  for (int k = 0; k < 3; k++) {
    g->rot[k] = e1[k];
    g->rot[3 + k] = e2[k];
    g->rot[6 + k] = e3[k];
  }
  const csub_real G = E / (2.0 * (1.0 + nu));
  g->length = L;
  g->ea = E * sec->area;
  g->eiy = E * sec->iy;
  g->eiz = E * sec->iz;
  g->gj = G * sec->torsion_j;
  /* Shear parameter Φ = 12 EI/(G A_s L²) of the Timoshenko (Przemieniecki) matrix;
   * shear in local y bends in the x-y plane (EI_z), shear in z in the x-z plane (EI_y). */
  g->phi_y = sec->shear_area_y > 0.0 ? 12.0 * g->eiz / (G * sec->shear_area_y * L * L) : 0.0;
  g->phi_z = sec->shear_area_z > 0.0 ? 12.0 * g->eiy / (G * sec->shear_area_z * L * L) : 0.0;
  return CSUB_OK;
}

/* T maps global element vectors to the frame: each 3-vector block is multiplied by
 * rot, the axial force N (index 12) is frame-independent. */
static csub_real tmat(const csub_real rot[9], int i, int j)
{
  if (i == CSUB_BEAM_N_INDEX || j == CSUB_BEAM_N_INDEX) return (i == j) ? 1.0 : 0.0;
  if (i / 3 != j / 3) return 0.0;
  return rot[3 * (i % 3) + (j % 3)];
}

void csub_beam_matrix_to_global(const csub_real rot[9], const csub_real *Kl, csub_real *Kg,
                                csub_real *tmp)
{
  const int n = CSUB_BEAM_NE;
  /* tmp = Kl T: column j of T has nonzeros only in its own 3-block (or at N). */
  for (int j = 0; j < n; j++) {
    const int b = (j == CSUB_BEAM_N_INDEX) ? j : 3 * (j / 3);
    const int nb = (j == CSUB_BEAM_N_INDEX) ? 1 : 3;
    for (int i = 0; i < n; i++) {
      csub_real s = 0.0;
      for (int k = b; k < b + nb; k++) s += Kl[i + n * k] * tmat(rot, k, j);
      tmp[i + n * j] = s;
    }
  }
  /* Kg = Tᵀ tmp. */
  for (int j = 0; j < n; j++) {
    for (int i = 0; i < n; i++) {
      const int b = (i == CSUB_BEAM_N_INDEX) ? i : 3 * (i / 3);
      const int nb = (i == CSUB_BEAM_N_INDEX) ? 1 : 3;
      csub_real s = 0.0;
      for (int k = b; k < b + nb; k++) s += tmat(rot, k, i) * tmp[k + n * j];
      Kg[i + n * j] = s;
    }
  }
}

void csub_beam_vector_to_local(const csub_real rot[9], const csub_real *zg, csub_real *zl)
{
  for (int b = 0; b < 4; b++)
    for (int i = 0; i < 3; i++)
      zl[3 * b + i] =
          rot[3 * i] * zg[3 * b] + rot[3 * i + 1] * zg[3 * b + 1] + rot[3 * i + 2] * zg[3 * b + 2];
  zl[CSUB_BEAM_N_INDEX] = zg[CSUB_BEAM_N_INDEX];
}

void csub_beam_vector_to_global(const csub_real rot[9], const csub_real *fl, csub_real *fg)
{
  for (int b = 0; b < 4; b++)
    for (int i = 0; i < 3; i++)
      fg[3 * b + i] = rot[i] * fl[3 * b] + rot[3 + i] * fl[3 * b + 1] + rot[6 + i] * fl[3 * b + 2];
  fg[CSUB_BEAM_N_INDEX] = fl[CSUB_BEAM_N_INDEX];
}

void csub_beam_add_block4(csub_real *K, const int d[4], const csub_real *sg, csub_real s,
                          const csub_real B[16])
{
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++) {
      const csub_real sab = sg ? sg[a] * sg[b] : 1.0;
      K[d[a] + CSUB_BEAM_NE * d[b]] += s * sab * B[4 * a + b];
    }
}

void csub_beam_hermite_geometric(csub_real L, csub_real G[16])
{
  const csub_real c = 1.0 / (30.0 * L), L2 = L * L;
  const csub_real m[16] = {36.0,  3.0 * L,  -36.0, 3.0 * L,  3.0 * L, 4.0 * L2, -3.0 * L, -L2,
                           -36.0, -3.0 * L, 36.0,  -3.0 * L, 3.0 * L, -L2,      -3.0 * L, 4.0 * L2};
  for (int k = 0; k < 16; k++) G[k] = c * m[k];
}
