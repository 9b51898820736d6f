/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pian–Sumihara mixed membrane: the linear HR blocks G (coupling) and -H (flexibility). */
#include "fe/shell/shell_internal.h"

/* Pian & Sumihara (1984) 5-parameter field: constant N plus the two linear
 * natural-coordinate modes tau^xixi = b4 eta, tau^etaeta = b5 xi, pushed to
 * Cartesian components with the centre Jacobian (N = J0 tau J0ᵀ). The modes
 * are divided by |g1|^2, |g2|^2 so that all five parameters are in N/m. */
void shell_ps_modes(const shell_geom *g, csub_real xi, csub_real eta, csub_real P[3][5])
{
  const csub_real a1 = g->g1[0], b1 = g->g1[1], a2 = g->g2[0], b2 = g->g2[1];
  const csub_real s1 = eta / (a1 * a1 + b1 * b1), s2 = xi / (a2 * a2 + b2 * b2);
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) P[r][c] = r == c ? 1.0 : 0.0;
  P[0][3] = a1 * a1 * s1;
  P[1][3] = b1 * b1 * s1;
  P[2][3] = a1 * b1 * s1;
  P[0][4] = a2 * a2 * s2;
  P[1][4] = b2 * b2 * s2;
  P[2][4] = a2 * b2 * s2;
}

/* Seed Eq. 7 for the membrane, linear part:
 *   W_m,lin = ∫ Nᵀ e_lin dA - ½ ∫ Nᵀ C_m⁻¹ N dA = βᵀ G u - ½ βᵀ H β,
 * e_lin = [u,x, v,y, u,y + v,x], C_m⁻¹ = 1/(E t) [[1,-nu,0],[-nu,1,0],[0,0,2(1+nu)]].
 * 2x2 Gauss integrates both blocks exactly (bilinear map). */
void shell_membrane_add(const shell_geom *g, const csub_element_section *sec, csub_real *A)
{
  const int ld = SHELL_NE;
  const csub_real Et = sec->young * sec->thickness, nu = sec->poisson;
  const csub_real Ci[3][3] = {
      {1.0 / Et, -nu / Et, 0.0}, {-nu / Et, 1.0 / Et, 0.0}, {0.0, 0.0, 2.0 * (1.0 + nu) / Et}};
  csub_real G[5][8] = {{0}}, H[5][5] = {{0}};
  for (int q = 0; q < SHELL_NGP; q++) {
    csub_real P[3][5];
    shell_ps_modes(g, g->xi[q], g->eta[q], P);
    const csub_real dA = g->dA[q];
    for (int k = 0; k < 5; k++) {
      for (int i = 0; i < 4; i++) {
        const csub_real nx = g->dNdx[q][i], ny = g->dNdy[q][i];
        G[k][2 * i] += (P[0][k] * nx + P[2][k] * ny) * dA;
        G[k][2 * i + 1] += (P[1][k] * ny + P[2][k] * nx) * dA;
      }
      csub_real CP[3];
      for (int r = 0; r < 3; r++)
        CP[r] = Ci[r][0] * P[0][k] + Ci[r][1] * P[1][k] + Ci[r][2] * P[2][k];
      for (int l = 0; l < 5; l++)
        H[l][k] += (P[0][l] * CP[0] + P[1][l] * CP[1] + P[2][l] * CP[2]) * dA;
    }
  }
  for (int k = 0; k < 5; k++) {
    const int s = SHELL_NU + k;
    for (int i = 0; i < 4; i++)
      for (int d = 0; d < 2; d++) {
        const int u = 6 * i + d;
        A[s + u * ld] += G[k][2 * i + d];
        A[u + s * ld] += G[k][2 * i + d];
      }
    for (int l = 0; l < 5; l++) A[(SHELL_NU + l) + s * ld] -= H[l][k];
  }
}
