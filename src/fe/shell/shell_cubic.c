/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cubic (moderate-rotation) membrane term: A1(z) and f3 = ½ A1(z) z in the element frame. */
#include <string.h>

#include "fe/shell/shell_internal.h"

/* Seed Eqs. 7 and 12: the membrane strain of moderate rotations
 * e_ab = sym(u_a,b) + ½ phi_a phi_b makes the HR energy cubic through
 *   W3 = ∫ ½ N_ab phi_a phi_b dA,   phi = (w,x, w,y) = (-ry, rx)
 * with the nodal rotations interpolated bilinearly (N_i), N from the
 * Pian–Sumihara field. A1 is the Hessian of W3 (linear in z):
 *   uu: ∫ Phiᵀ N Phi dA (geometric stiffness), u-beta_k: ∫ Phiᵀ N_k phi dA,
 *   beta-beta: 0; so zᵀ A1 z = 6 W3 and ½ A1 z = grad W3.
 * 2x2 Gauss is exact (integrand cubic in each of xi, eta). */
void shell_cubic_local(const shell_geom *g, const csub_real *z, csub_real *A1, csub_real *f3)
{
  const int ld = SHELL_NE;
  memset(A1, 0, sizeof(csub_real) * SHELL_NE * SHELL_NE);
  if (f3) memset(f3, 0, sizeof(csub_real) * SHELL_NE);
  const csub_real *beta = z + SHELL_NU;
  for (int q = 0; q < SHELL_NGP; q++) {
    const csub_real *Nq = g->N[q], dA = g->dA[q];
    csub_real P[3][5];
    shell_ps_modes(g, g->xi[q], g->eta[q], P);
    csub_real n[3];
    for (int r = 0; r < 3; r++) {
      n[r] = 0.0;
      for (int k = 0; k < 5; k++) n[r] += P[r][k] * beta[k];
    }
    csub_real p1 = 0.0, p2 = 0.0;
    for (int i = 0; i < 4; i++) {
      p1 -= Nq[i] * z[6 * i + 4];
      p2 += Nq[i] * z[6 * i + 3];
    }
    /* geometric stiffness on (rx, ry): N_a N_b [[Nyy, -Nxy], [-Nxy, Nxx]] */
    for (int a = 0; a < 4; a++)
      for (int b = 0; b < 4; b++) {
        const csub_real w = Nq[a] * Nq[b] * dA;
        const int ra = 6 * a + 3, rb = 6 * b + 3;
        A1[ra + rb * ld] += w * n[1];
        A1[ra + (rb + 1) * ld] -= w * n[2];
        A1[(ra + 1) + rb * ld] -= w * n[2];
        A1[(ra + 1) + (rb + 1) * ld] += w * n[0];
      }
    for (int k = 0; k < 5; k++) {
      const csub_real m1 = (P[0][k] * p1 + P[2][k] * p2) * dA; /* (N_k phi)_1 dA */
      const csub_real m2 = (P[2][k] * p1 + P[1][k] * p2) * dA; /* (N_k phi)_2 dA */
      const int s = SHELL_NU + k;
      for (int a = 0; a < 4; a++) {
        const int ra = 6 * a + 3;
        A1[ra + s * ld] += Nq[a] * m2;
        A1[s + ra * ld] += Nq[a] * m2;
        A1[(ra + 1) + s * ld] -= Nq[a] * m1;
        A1[s + (ra + 1) * ld] -= Nq[a] * m1;
      }
      if (f3) f3[s] += 0.5 * (P[0][k] * p1 * p1 + P[1][k] * p2 * p2 + 2.0 * P[2][k] * p1 * p2) * dA;
    }
    if (f3) {
      const csub_real np1 = (n[0] * p1 + n[2] * p2) * dA, np2 = (n[2] * p1 + n[1] * p2) * dA;
      for (int a = 0; a < 4; a++) {
        f3[6 * a + 3] += Nq[a] * np2;
        f3[6 * a + 4] -= Nq[a] * np1;
      }
    }
  }
}
