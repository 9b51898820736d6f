/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cubic (moderate-rotation) membrane term: A1(z) and f3 = ½ A1(z) z in the element frame
 * (A1 may be NULL: f3 alone). */
#include <string.h>

#include "fe/shell/shell_internal.h"

/* Seed Eqs. 5, 7 and 12: the Green membrane strain of moderate rotations,
 *   e_ab = sym(u_a,b) + ½ u_k,a u_k,b   (k = 1..3, element frame),
 * keeps the quadratic terms of all three displacement components: the
 * out-of-plane slopes phi_a = w,a (Kirchhoff rotations) and the in-plane
 * rotation omega = ½(v,x − u,y), which gives ½ omega² δ_ab (the strain-squared
 * terms are negligible for small strains). The HR energy is cubic through
 *   W3 = ∫ ½ N_ab u_k,a u_k,b dA
 * with bilinear u_k and N from the Pian–Sumihara field. A1 is the Hessian of
 * W3 (linear in z): u_k–u_k blocks ∫ Gᵀ N G dA (geometric stiffness),
 * u_k–beta_j blocks ∫ Gᵀ N_j (∇u_k) dA, beta–beta 0; so zᵀA1z = 6 W3.
 * Why displacement gradients and not the nodal rotations: DKQ ties rotations
 * to slopes only at discrete points, so rotation fields with w = 0 cost only
 * bending energy ~ D/h²; a geometric stiffness on rotations gives spurious
 * buckling loads falling with h² (seen on the tube). Why the in-plane part:
 * on a faceted tube bending as a beam, the side facets rotate in their own
 * plane; without omega² the Euler load of the tube came out twice too high.
 * 2x2 Gauss is exact on parallelograms (integrand cubic in xi, eta). */
void shell_cubic_local(const shell_geom *g, const csub_real *z, csub_real *A1, csub_real *f3)
{
  const int ld = SHELL_NE;
  if (A1) memset(A1, 0, sizeof(csub_real) * SHELL_NE * SHELL_NE);
  if (f3) memset(f3, 0, sizeof(csub_real) * SHELL_NE);
  const csub_real *beta = z + SHELL_NU;
  for (int q = 0; q < SHELL_NGP; q++) {
    const csub_real *Gx = g->dNdx[q], *Gy = g->dNdy[q], dA = g->dA[q];
    csub_real P[3][5];
    shell_ps_modes(g, g->xi[q], g->eta[q], P);
    csub_real n[3];
    for (int r = 0; r < 3; r++) {
      n[r] = 0.0;
      for (int k = 0; k < 5; k++) n[r] += P[r][k] * beta[k];
    }
    for (int c = 0; c < 3; c++) {   /* displacement component u_c */
      csub_real p1 = 0.0, p2 = 0.0; /* u_c,x and u_c,y */
      for (int i = 0; i < 4; i++) {
        p1 += Gx[i] * z[6 * i + c];
        p2 += Gy[i] * z[6 * i + c];
      }
      for (int a = 0; A1 && a < 4; a++)
        for (int b = 0; b < 4; b++) {
          const csub_real kab =
              (Gx[a] * (n[0] * Gx[b] + n[2] * Gy[b]) + Gy[a] * (n[2] * Gx[b] + n[1] * Gy[b])) * dA;
          A1[(6 * a + c) + (6 * b + c) * ld] += kab;
        }
      for (int k = 0; k < 5; k++) {
        const csub_real m1 = (P[0][k] * p1 + P[2][k] * p2) * dA; /* (N_k ∇u_c)_1 dA */
        const csub_real m2 = (P[2][k] * p1 + P[1][k] * p2) * dA; /* (N_k ∇u_c)_2 dA */
        const int s = SHELL_NU + k;
        for (int a = 0; A1 && a < 4; a++) {
          const csub_real v = Gx[a] * m1 + Gy[a] * m2;
          A1[(6 * a + c) + s * ld] += v;
          A1[s + (6 * a + c) * ld] += v;
        }
        if (f3)
          f3[s] += 0.5 * (P[0][k] * p1 * p1 + P[1][k] * p2 * p2 + 2.0 * P[2][k] * p1 * p2) * dA;
      }
      if (f3) {
        const csub_real np1 = (n[0] * p1 + n[2] * p2) * dA, np2 = (n[2] * p1 + n[1] * p2) * dA;
        for (int a = 0; a < 4; a++) f3[6 * a + c] += Gx[a] * np1 + Gy[a] * np2;
      }
    }
  }
}
