/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Element frame, projection of warped facets, Gauss data and frame transforms. */
#include <math.h>

#include "fe/shell/shell_internal.h"

static const csub_real node_xi[4] = {-1.0, 1.0, 1.0, -1.0};
static const csub_real node_eta[4] = {-1.0, -1.0, 1.0, 1.0};

int shell_section_check(const csub_element_section *sec)
{
  if (!sec || !(sec->young > 0.0) || !(sec->poisson > -1.0 && sec->poisson < 0.5) ||
      !(sec->thickness > 0.0) || !(sec->density >= 0.0) || !(sec->drill_factor >= 0.0) ||
      !isfinite(sec->young) || !isfinite(sec->thickness) || !isfinite(sec->density) ||
      !isfinite(sec->drill_factor))
    return CSUB_EINPUT;
  return CSUB_OK;
}

static void cross3(const csub_real a[3], const csub_real b[3], csub_real c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static csub_real norm3(const csub_real a[3])
{
  return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

/* Frame: e3 along d1 x d2 (diagonals d1 = X2-X0, d2 = X3-X1), so the mean plane
 * through the centroid has every node at height +-h (alternating); e1 along the
 * bisector d1/|d1| - d2/|d2|, which is intrinsic to the element (frame
 * indifference) and is the x axis of a rectangle. */
int shell_geometry(const csub_real *X, shell_geom *g)
{
  for (int k = 0; k < 12; k++)
    if (!isfinite(X[k])) return CSUB_EINPUT;
  csub_real c[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 4; i++)
    for (int k = 0; k < 3; k++) c[k] += 0.25 * X[3 * i + k];
  csub_real d1[3], d2[3], n[3], e1[3], e2[3];
  for (int k = 0; k < 3; k++) {
    d1[k] = X[6 + k] - X[k];
    d2[k] = X[9 + k] - X[3 + k];
  }
  csub_real l1 = norm3(d1), l2 = norm3(d2);
  if (!(l1 > 0.0) || !(l2 > 0.0)) return CSUB_ERECOVERABLE;
  cross3(d1, d2, n);
  csub_real ln = norm3(n);
  if (!(ln > 1e-12 * l1 * l2)) return CSUB_ERECOVERABLE;
  for (int k = 0; k < 3; k++) {
    n[k] /= ln;
    e1[k] = d1[k] / l1 - d2[k] / l2;
  }
  csub_real le = norm3(e1);
  for (int k = 0; k < 3; k++) e1[k] /= le;
  cross3(n, e1, e2);
  for (int k = 0; k < 3; k++) {
    g->R[0][k] = e1[k];
    g->R[1][k] = e2[k];
    g->R[2][k] = n[k];
  }
  for (int i = 0; i < 4; i++) {
    csub_real p[3];
    for (int k = 0; k < 3; k++) p[k] = X[3 * i + k] - c[k];
    g->x[i] = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    g->y[i] = e2[0] * p[0] + e2[1] * p[1] + e2[2] * p[2];
    g->h[i] = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
  }
  /* convexity: the corner Jacobians (cross products of adjacent edges) must be
   * positive; they bound the Jacobian everywhere inside the bilinear map */
  csub_real area =
      0.5 * ((g->x[2] - g->x[0]) * (g->y[3] - g->y[1]) - (g->y[2] - g->y[0]) * (g->x[3] - g->x[1]));
  g->area = area;
  for (int i = 0; i < 4; i++) {
    int ip = (i + 1) % 4, im = (i + 3) % 4;
    csub_real cr =
        (g->x[ip] - g->x[i]) * (g->y[im] - g->y[i]) - (g->y[ip] - g->y[i]) * (g->x[im] - g->x[i]);
    if (!(cr > 1e-10 * area)) return CSUB_ERECOVERABLE;
  }
  g->g1[0] = g->g1[1] = g->g2[0] = g->g2[1] = 0.0;
  for (int i = 0; i < 4; i++) {
    g->g1[0] += 0.25 * node_xi[i] * g->x[i];
    g->g1[1] += 0.25 * node_xi[i] * g->y[i];
    g->g2[0] += 0.25 * node_eta[i] * g->x[i];
    g->g2[1] += 0.25 * node_eta[i] * g->y[i];
  }
  const csub_real a = 1.0 / sqrt(3.0);
  for (int q = 0; q < SHELL_NGP; q++) {
    csub_real xi = node_xi[q] * a, eta = node_eta[q] * a;
    csub_real dxi[4], deta[4];
    g->xi[q] = xi;
    g->eta[q] = eta;
    for (int i = 0; i < 4; i++) {
      g->N[q][i] = 0.25 * (1.0 + xi * node_xi[i]) * (1.0 + eta * node_eta[i]);
      dxi[i] = 0.25 * node_xi[i] * (1.0 + eta * node_eta[i]);
      deta[i] = 0.25 * node_eta[i] * (1.0 + xi * node_xi[i]);
    }
    csub_real xx = 0, xe = 0, yx = 0, ye = 0;
    for (int i = 0; i < 4; i++) {
      xx += dxi[i] * g->x[i];
      xe += deta[i] * g->x[i];
      yx += dxi[i] * g->y[i];
      ye += deta[i] * g->y[i];
    }
    csub_real det = xx * ye - xe * yx;
    if (!(det > 0.0)) return CSUB_ERECOVERABLE;
    g->Jinv[q][0][0] = ye / det;  /* dxi/dx */
    g->Jinv[q][0][1] = -xe / det; /* dxi/dy */
    g->Jinv[q][1][0] = -yx / det; /* deta/dx */
    g->Jinv[q][1][1] = xx / det;  /* deta/dy */
    for (int i = 0; i < 4; i++) {
      g->dNdx[q][i] = dxi[i] * g->Jinv[q][0][0] + deta[i] * g->Jinv[q][1][0];
      g->dNdy[q][i] = dxi[i] * g->Jinv[q][0][1] + deta[i] * g->Jinv[q][1][1];
    }
    g->dA[q] = det; /* Gauss weights are 1 */
  }
  return CSUB_OK;
}

/* v (6 entries, stride s) <- T_i^T v, T_i = [[R, S R], [0, R]]:
 * (Rᵀ v_u, Rᵀ (Sᵀ v_u + v_th)), Sᵀ v = (h v1, -h v0, 0). */
static void apply_Tt(const shell_geom *g, int i, csub_real *v, int s)
{
  const csub_real(*R)[3] = g->R;
  csub_real u[3] = {v[0], v[s], v[2 * s]};
  csub_real t[3] = {v[3 * s] + g->h[i] * u[1], v[4 * s] - g->h[i] * u[0], v[5 * s]};
  for (int k = 0; k < 3; k++) {
    v[k * s] = R[0][k] * u[0] + R[1][k] * u[1] + R[2][k] * u[2];
    v[(k + 3) * s] = R[0][k] * t[0] + R[1][k] * t[1] + R[2][k] * t[2];
  }
}

/* Local node unknowns are those of the node's projection on the mean plane,
 * carried by a rigid link (u_p = u + theta x (-h e3)): rigid motions of warped
 * facets stay strain-free. */
void shell_to_local(const shell_geom *g, const csub_real *zg, csub_real *zl)
{
  const csub_real(*R)[3] = g->R;
  for (int i = 0; i < 4; i++) {
    const csub_real *u = zg + 6 * i, *t = zg + 6 * i + 3;
    csub_real ul[3], tl[3];
    for (int k = 0; k < 3; k++) {
      ul[k] = R[k][0] * u[0] + R[k][1] * u[1] + R[k][2] * u[2];
      tl[k] = R[k][0] * t[0] + R[k][1] * t[1] + R[k][2] * t[2];
    }
    zl[6 * i + 0] = ul[0] - g->h[i] * tl[1];
    zl[6 * i + 1] = ul[1] + g->h[i] * tl[0];
    zl[6 * i + 2] = ul[2];
    zl[6 * i + 3] = tl[0];
    zl[6 * i + 4] = tl[1];
    zl[6 * i + 5] = tl[2];
  }
  for (int k = SHELL_NU; k < SHELL_NE; k++) zl[k] = zg[k];
}

void shell_vec_to_global(const shell_geom *g, const csub_real *fl, csub_real *fg)
{
  for (int k = 0; k < SHELL_NE; k++) fg[k] = fl[k];
  for (int i = 0; i < 4; i++) apply_Tt(g, i, fg + 6 * i, 1);
}

void shell_mat_to_global(const shell_geom *g, csub_real *A)
{
  /* A <- A T: each row's node segments are row vectors a -> a T_J = (T_Jᵀ aᵀ)ᵀ */
  for (int r = 0; r < SHELL_NE; r++)
    for (int j = 0; j < 4; j++) apply_Tt(g, j, A + r + (csub_index)6 * j * SHELL_NE, SHELL_NE);
  /* A <- Tᵀ A: each column's node segments */
  for (int c = 0; c < SHELL_NE; c++)
    for (int i = 0; i < 4; i++) apply_Tt(g, i, A + (csub_index)c * SHELL_NE + 6 * i, 1);
}
