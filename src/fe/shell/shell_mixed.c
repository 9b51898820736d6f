/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The shell_mixed element kind: linear and cubic kernels in global axes, and the kind table. */
#include <string.h>

#include "fe/shell/shell_internal.h"
#include "fe/shell/shell_mixed.h"

int shell_mass(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
               csub_real *work);
int shell_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                 csub_real *out, csub_real *work);

/* A_lin of seed Eq. 12: membrane HR blocks (G, -H), DKQ bending and drilling,
 * assembled in the element frame directly into A_lin and rotated in place. */
static int shell_linear(const csub_real *X, const csub_element_section *sec, csub_real *A_lin,
                        csub_real *work)
{
  (void)work;
  if (!X || !A_lin) return CSUB_EINVAL;
  int rc = shell_section_check(sec);
  if (rc) return rc;
  shell_geom g;
  rc = shell_geometry(X, &g);
  if (rc) return rc;
  memset(A_lin, 0, sizeof(csub_real) * SHELL_NE * SHELL_NE);
  shell_membrane_add(&g, sec, A_lin);
  shell_bending_add(&g, sec, A_lin);
  shell_drill_add(&g, sec, A_lin);
  shell_mat_to_global(&g, A_lin);
  return CSUB_OK;
}

/* A1(z) (seed Eqs. 12-15) in global axes: A1_glob(z) = Tᵀ A1_loc(T z) T, f3 = Tᵀ f3_loc. */
static int shell_cubic(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                       csub_real *A1, csub_real *f3, csub_real *work)
{
  if (!X || !z_e || (!A1 && !f3) || !work) return CSUB_EINVAL;
  int rc = shell_section_check(sec);
  if (rc) return rc;
  shell_geom g;
  rc = shell_geometry(X, &g);
  if (rc) return rc;
  for (int k = 0; k < SHELL_NE; k++)
    if (!(z_e[k] - z_e[k] == 0.0)) return CSUB_ERECOVERABLE; /* NaN/Inf state: cut the step */
  csub_real *zl = work, *fl = work + SHELL_NE;
  shell_to_local(&g, z_e, zl);
  shell_cubic_local(&g, zl, A1, f3 ? fl : NULL);
  if (A1) shell_mat_to_global(&g, A1);
  if (f3) shell_vec_to_global(&g, fl, f3);
  return CSUB_OK;
}

/* The element frame of shell_geometry: e1 along the bisector of the diagonals (for a
 * rectangle, the edge from node 0 to node 1), e3 the normal of the diagonals. */
static int shell_axes(const csub_real *X, csub_real R[9])
{
  shell_geom g;
  int rc = shell_geometry(X, &g);
  if (rc) return rc;
  for (int r = 0; r < 3; r++)
    for (int k = 0; k < 3; k++) R[3 * r + k] = g.R[r][k];
  return CSUB_OK;
}

static const char *const shell_output_names[] = {"Nxx_N_per_m", "Nyy_N_per_m", "Nxy_N_per_m",
                                                 "Mxx_N",       "Myy_N",       "Mxy_N"};

const csub_element_kind csub_element_shell_mixed = {
    .name = "shell_mixed",
    .n_nodes = SHELL_NODES,
    .n_stress = SHELL_NSTRESS,
    .work_size = 2 * SHELL_NE + 8,
    .linear = shell_linear,
    .cubic = shell_cubic,
    .mass = shell_mass,
    .n_output = 6,
    .output = shell_output,
    .output_names = shell_output_names,
    .axes = shell_axes,
};
