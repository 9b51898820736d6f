/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Centroid output of the shell_mixed element: membrane forces and bending moments. */
#include "fe/shell/shell_internal.h"

int shell_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                 csub_real *out, csub_real *work);

/* Element frame, at the centroid (xi = eta = 0, where the Pian–Sumihara field
 * is the constant part beta_1..3): N = (Nxx, Nyy, Nxy) [N/m] and
 * M = D_b kappa(0,0) [N m/m], kappa = (beta_x,x, beta_y,y, beta_x,y + beta_y,x)
 * of DKQ; in Kirchhoff terms Mxx = -D (w,xx + nu w,yy), Mxy = -D (1 - nu) w,xy. */
int shell_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                 csub_real *out, csub_real *work)
{
  if (!X || !z_e || !out || !work) return CSUB_EINVAL;
  int rc = shell_section_check(sec);
  if (rc) return rc;
  shell_geom g;
  rc = shell_geometry(X, &g);
  if (rc) return rc;
  csub_real *zl = work;
  shell_to_local(&g, z_e, zl);
  csub_real P[3][5];
  shell_ps_modes(&g, 0.0, 0.0, P);
  for (int r = 0; r < 3; r++) {
    out[r] = 0.0;
    for (int k = 0; k < 5; k++) out[r] += P[r][k] * zl[SHELL_NU + k];
  }
  /* centre Jacobian inverse of the bilinear map */
  const csub_real xx = g.g1[0], yx = g.g1[1], xe = g.g2[0], ye = g.g2[1];
  const csub_real det = xx * ye - xe * yx;
  const csub_real Ji[2][2] = {{ye / det, -xe / det}, {-yx / det, xx / det}};
  csub_real B[3][12], D[3][3], kap[3] = {0, 0, 0};
  shell_dkq_curvature(&g, 0.0, 0.0, Ji, B);
  shell_bending_rigidity(sec, D);
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 12; c++) kap[r] += B[r][c] * zl[6 * (c / 3) + 2 + c % 3];
  for (int r = 0; r < 3; r++) out[3 + r] = D[r][0] * kap[0] + D[r][1] * kap[1] + D[r][2] * kap[2];
  return CSUB_OK;
}
