/* SPDX-License-Identifier: GPL-3.0-or-later */
/* DKQ plate bending (Batoz & Ben Tahar 1982): Kirchhoff–Love without locking. */
#include "fe/shell/shell_internal.h"

static const csub_real cxi[4] = {-1.0, 1.0, 1.0, -1.0};
static const csub_real ceta[4] = {-1.0, -1.0, 1.0, 1.0};

void shell_bending_rigidity(const csub_element_section *sec, csub_real D[3][3])
{
  const csub_real t = sec->thickness, nu = sec->poisson;
  const csub_real Db = sec->young * t * t * t / (12.0 * (1.0 - nu * nu));
  D[0][0] = D[1][1] = Db;
  D[0][1] = D[1][0] = nu * Db;
  D[2][2] = 0.5 * (1.0 - nu) * Db;
  D[0][2] = D[2][0] = D[1][2] = D[2][1] = 0.0;
}

/* Rotations of the normal beta (u = z beta): beta_x = ry = -w,x, beta_y = -rx = -w,y
 * (right-handed nodal rotations). beta is serendipity-8 in (xi, eta); the midside
 * values are eliminated by the discrete Kirchhoff constraints of DKQ:
 *   beta_s(mid) = -w,s(mid) from the cubic Hermite w along the side,
 *   beta_n(mid) = ½ (beta_n,i + beta_n,j)  (linear normal rotation).
 * bx[k], by[k]: coefficients of the midside beta on U = (w, rx, ry) x 4 nodes. */
static void dkq_midside(const shell_geom *g, csub_real bx[4][12], csub_real by[4][12])
{
  for (int k = 0; k < 4; k++) {
    const int i = k, j = (k + 1) % 4;
    const csub_real dx = g->x[j] - g->x[i], dy = g->y[j] - g->y[i];
    const csub_real l2 = dx * dx + dy * dy;
    /* side direction s = (dx, dy)/l, normal n = (-dy, dx)/l; work with l*beta:
     *   l beta_s = 1.5 (w_i - w_j) + ¼ Σ_{n=i,j} (rx_n dy - ry_n dx)   (l w,s = rx dy - ry dx)
     *   l beta_n = ½ Σ_{n=i,j} (-rx_n dx - ry_n dy)                    (beta_n = -rx C - ry S) */
    csub_real bs[12] = {0}, bn[12] = {0};
    bs[3 * i] = 1.5;
    bs[3 * j] = -1.5;
    for (int m = 0; m < 2; m++) {
      const int n = m ? j : i;
      bs[3 * n + 1] += 0.25 * dy;
      bs[3 * n + 2] -= 0.25 * dx;
      bn[3 * n + 1] -= 0.5 * dx;
      bn[3 * n + 2] -= 0.5 * dy;
    }
    /* beta_x = beta_s C - beta_n S, beta_y = beta_s S + beta_n C */
    for (int c = 0; c < 12; c++) {
      bx[k][c] = (bs[c] * dx - bn[c] * dy) / l2;
      by[k][c] = (bs[c] * dy + bn[c] * dx) / l2;
    }
  }
}

void shell_dkq_curvature(const shell_geom *g, csub_real xi, csub_real eta,
                         const csub_real Jinv[2][2], csub_real Bb[3][12])
{
  csub_real bx[4][12], by[4][12];
  dkq_midside(g, bx, by);
  csub_real dNx[8], dNy[8];
  for (int a = 0; a < 8; a++) {
    csub_real dxi, deta;
    if (a < 4) {
      const csub_real xa = cxi[a], ea = ceta[a];
      dxi = 0.25 * xa * (1.0 + eta * ea) * (2.0 * xi * xa + eta * ea);
      deta = 0.25 * ea * (1.0 + xi * xa) * (xi * xa + 2.0 * eta * ea);
    } else if (a == 4 || a == 6) { /* (0, -1), (0, 1) */
      const csub_real ea = a == 4 ? -1.0 : 1.0;
      dxi = -xi * (1.0 + eta * ea);
      deta = 0.5 * (1.0 - xi * xi) * ea;
    } else { /* 5: (1, 0), 7: (-1, 0) */
      const csub_real xa = a == 5 ? 1.0 : -1.0;
      dxi = 0.5 * xa * (1.0 - eta * eta);
      deta = -eta * (1.0 + xi * xa);
    }
    dNx[a] = dxi * Jinv[0][0] + deta * Jinv[1][0];
    dNy[a] = dxi * Jinv[0][1] + deta * Jinv[1][1];
  }
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 12; c++) Bb[r][c] = 0.0;
  for (int i = 0; i < 4; i++) {
    /* corner beta_x = ry, beta_y = -rx */
    Bb[0][3 * i + 2] += dNx[i];
    Bb[1][3 * i + 1] -= dNy[i];
    Bb[2][3 * i + 2] += dNy[i];
    Bb[2][3 * i + 1] -= dNx[i];
  }
  for (int k = 0; k < 4; k++) {
    const csub_real nx = dNx[4 + k], ny = dNy[4 + k];
    for (int c = 0; c < 12; c++) {
      Bb[0][c] += nx * bx[k][c];
      Bb[1][c] += ny * by[k][c];
      Bb[2][c] += ny * bx[k][c] + nx * by[k][c];
    }
  }
}

/* K_b = ∫ Bbᵀ D_b Bb dA with 2x2 Gauss (as in DKQ), added on (w, rx, ry). */
void shell_bending_add(const shell_geom *g, const csub_element_section *sec, csub_real *A)
{
  const int ld = SHELL_NE;
  csub_real D[3][3], K[12][12] = {{0}};
  shell_bending_rigidity(sec, D);
  for (int q = 0; q < SHELL_NGP; q++) {
    csub_real B[3][12], DB[3][12];
    shell_dkq_curvature(g, g->xi[q], g->eta[q], (const csub_real(*)[2])g->Jinv[q], B);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 12; c++)
        DB[r][c] = (D[r][0] * B[0][c] + D[r][1] * B[1][c] + D[r][2] * B[2][c]) * g->dA[q];
    for (int a = 0; a < 12; a++)
      for (int b = a; b < 12; b++)
        K[a][b] += B[0][a] * DB[0][b] + B[1][a] * DB[1][b] + B[2][a] * DB[2][b];
  }
  for (int a = 0; a < 12; a++) {
    const int ia = 6 * (a / 3) + 2 + a % 3;
    for (int b = a; b < 12; b++) {
      const int ib = 6 * (b / 3) + 2 + b % 3;
      A[ia + ib * ld] += K[a][b];
      if (ia != ib) A[ib + ia * ld] += K[a][b];
    }
  }
}
