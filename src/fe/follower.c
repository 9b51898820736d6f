/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Follower pressure on shell elements: nodal forces on the deformed surface and their
 * load stiffness (the non-symmetric tangent of the external load). */
#include <math.h>
#include <string.h>

#include "fe/model.h"

/* Element e with pressure p on the deformed bilinear surface x = X + u (u from z_e):
 *   f_a = p ∫ N_a (x_ξ × x_η) dξ dη                         (2×2 Gauss, unit weights)
 *   ∂f_a/∂x_b = p ∫ N_a (N_b,ξ (−[x_η]×) + N_b,η [x_ξ]×) dξ dη,
 * [v]× the cross-product matrix ([v]× w = v × w). The pressure acts along
 * n = x_ξ × x_η as csub_fe_add_pressure's. Writes the element vector (ne) into
 * fe if non-NULL and the element matrix (ne × ne, column-major, translational
 * blocks only) into Ke if non-NULL. */
static void follower_element(const csub_fe_model *m, csub_index e, const csub_real *Xe,
                             const csub_real *ze, csub_real *fe, csub_real *Ke)
{
  static const csub_real xi[4] = {-1, 1, 1, -1}, eta[4] = {-1, -1, 1, 1};
  const csub_real g = 1.0 / sqrt(3.0), p = m->fpress[e];
  const int ne = m->ne;
  if (fe) memset(fe, 0, (size_t)ne * sizeof *fe);
  if (Ke) memset(Ke, 0, (size_t)ne * ne * sizeof *Ke);
  csub_real x[4][3];
  for (int i = 0; i < 4; i++)
    for (int k = 0; k < 3; k++) x[i][k] = Xe[3 * i + k] + (ze ? ze[6 * i + k] : 0.0);
  for (int gp = 0; gp < 4; gp++) {
    csub_real s = xi[gp] * g, t = eta[gp] * g, a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    csub_real N[4], Ns[4], Nt[4];
    for (int i = 0; i < 4; i++) {
      N[i] = 0.25 * (1 + xi[i] * s) * (1 + eta[i] * t);
      Ns[i] = 0.25 * xi[i] * (1 + eta[i] * t);
      Nt[i] = 0.25 * eta[i] * (1 + xi[i] * s);
      for (int k = 0; k < 3; k++) {
        a[k] += Ns[i] * x[i][k];
        b[k] += Nt[i] * x[i][k];
      }
    }
    if (fe) {
      const csub_real c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                              a[0] * b[1] - a[1] * b[0]};
      for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++) fe[6 * i + k] += p * N[i] * c[k];
    }
    if (Ke) {
      const csub_real A[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
      const csub_real B[3][3] = {{0, -b[2], b[1]}, {b[2], 0, -b[0]}, {-b[1], b[0], 0}};
      for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
          for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++)
              Ke[(size_t)(6 * j + c) * ne + 6 * i + r] +=
                  p * N[i] * (Nt[j] * A[r][c] - Ns[j] * B[r][c]);
    }
  }
}

void fe_follower_force_add(csub_fe_model *m, const csub_real *z, csub_real alpha, csub_real *f)
{
  if (!m->fpress) return;
  const int ne = m->ne;
  for (csub_index e = 0; e < m->n_elem; e++) {
    if (m->fpress[e] == 0.0) continue;
    fe_element_coords(m, e, m->wX);
    if (z) fe_gather(m, e, z, m->wz);
    follower_element(m, e, m->wX, z ? m->wz : NULL, m->wf, NULL);
    if (m->eslave[e]) fe_transform(m, e, 1, m->wf);
    const csub_index *ed = &m->edof[(size_t)ne * e];
    for (int a = 0; a < ne; a++)
      if (ed[a] >= 0) f[ed[a]] += alpha * m->wf[a];
  }
}

void fe_load_stiffness_add(csub_fe_model *m, const csub_real *z, csub_real alpha, csub_real *V)
{
  if (!m->fpress) return;
  const size_t ne2 = (size_t)m->ne * m->ne;
  for (csub_index e = 0; e < m->n_elem; e++) {
    if (m->fpress[e] == 0.0) continue;
    fe_element_coords(m, e, m->wX);
    if (z) fe_gather(m, e, z, m->wz);
    follower_element(m, e, m->wX, z ? m->wz : NULL, NULL, m->wA);
    if (alpha != 1.0)
      for (size_t k = 0; k < ne2; k++) m->wA[k] *= alpha;
    if (m->eslave[e]) fe_transform(m, e, 2, m->wA);
    fe_scatter_matrix(m, e, m->wA, V);
  }
}

static int check_state(const csub_fe_model *m, const csub_real *z)
{
  if (!m) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  if (!z) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL state");
  for (csub_index i = 0; i < m->n; i++)
    if (!isfinite(z[i])) return CSUB_ERROR(m->ctx, CSUB_ERECOVERABLE, "fe: non-finite state");
  return CSUB_OK;
}

int csub_fe_follower_force(csub_fe_model *m, const csub_real *z, csub_real *f)
{
  int rc = check_state(m, z);
  if (rc) return rc;
  if (!f) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: NULL force");
  memset(f, 0, (size_t)m->n * sizeof *f);
  fe_follower_force_add(m, z, 1.0, f);
  return CSUB_OK;
}

int csub_fe_load_stiffness(csub_fe_model *m, const csub_real *z, csub_sparse *KL)
{
  int rc = check_state(m, z);
  if (rc) return rc;
  if (!KL || KL->ncols != m->n || KL->nnz != m->nnz)
    return CSUB_ERROR(m->ctx, CSUB_EINVAL,
                      "fe: matrix does not have the model's pattern "
                      "(make it with csub_fe_matrix_create)");
  memset(KL->values, 0, (size_t)m->nnz * sizeof *KL->values);
  fe_load_stiffness_add(m, z, 1.0, KL->values);
  return CSUB_OK;
}
