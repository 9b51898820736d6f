/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private geometry and per-part kernels of the shell_mixed element (one .c per part). */
#ifndef CSUB_FE_SHELL_INTERNAL_H
#define CSUB_FE_SHELL_INTERNAL_H

#include "fe/element.h"

enum {
  SHELL_NODES = 4,
  SHELL_NSTRESS = 5,
  SHELL_NU = 24, /* node unknowns */
  SHELL_NE = 29, /* all unknowns */
  SHELL_NGP = 4  /* 2x2 Gauss points */
};

/** Element geometry in the element frame, with the 2x2 Gauss data of the
 *  bilinear map. Filled by shell_geometry(); lives on the caller's stack. */
typedef struct shell_geom {
  csub_real R[3][3];      /* rows e1 e2 e3 (global components): x_loc = R (X - c) */
  csub_real x[4], y[4];   /* projected local node coordinates [m] */
  csub_real h[4];         /* warp: node height over the mean plane [m] */
  csub_real area;         /* projected area [m^2] */
  csub_real g1[2], g2[2]; /* dx/dxi, dx/deta at the centre (Pian–Sumihara) */
  /* at Gauss point g: xi, eta, shape functions, Cartesian derivatives, detJ*weight */
  csub_real xi[4], eta[4];
  csub_real N[4][4], dNdx[4][4], dNdy[4][4];
  csub_real Jinv[4][2][2]; /* [dxi/dx dxi/dy; deta/dx deta/dy] */
  csub_real dA[4];
} shell_geom;

/** Frame, projection and Gauss data. CSUB_EINPUT for non-finite X,
 *  CSUB_ERECOVERABLE for coincident nodes or a non-positive Jacobian. */
int shell_geometry(const csub_real *X, shell_geom *g);

/** Check section data: E > 0, -1 < nu < 0.5, t > 0, rho >= 0, drill_factor >= 0. */
int shell_section_check(const csub_element_section *sec);

/** Pian–Sumihara stress modes at (xi, eta): P[3][5] rows Nxx Nyy Nxy. */
void shell_ps_modes(const shell_geom *g, csub_real xi, csub_real eta, csub_real P[3][5]);

/* Each adds its contribution to a local ne x ne column-major matrix A (ld SHELL_NE). */
void shell_membrane_add(const shell_geom *g, const csub_element_section *sec, csub_real *A);
void shell_bending_add(const shell_geom *g, const csub_element_section *sec, csub_real *A);
void shell_drill_add(const shell_geom *g, const csub_element_section *sec, csub_real *A);

/** DKQ curvature matrix Bb[3][12] at (xi, eta); bending dofs (w, rx, ry) per node. */
void shell_dkq_curvature(const shell_geom *g, csub_real xi, csub_real eta,
                         const csub_real Jinv[2][2], csub_real Bb[3][12]);
/** Bending rigidity matrix D_b [N m]. */
void shell_bending_rigidity(const csub_element_section *sec, csub_real D[3][3]);

/** Local A1(z_loc) (full ne x ne, overwritten) and optional f3 = ½ A1 z (local). */
void shell_cubic_local(const shell_geom *g, const csub_real *z_loc, csub_real *A1, csub_real *f3);

/* Frame transforms of node blocks: T_i = [[R, S_i R], [0, R]], S_i the rigid
 * link from the node to its projection on the mean plane (warping). */
void shell_to_local(const shell_geom *g, const csub_real *z_glob, csub_real *z_loc);
void shell_vec_to_global(const shell_geom *g, const csub_real *f_loc, csub_real *f_glob);
/** In place A <- T^T A T for an ne x ne column-major matrix. */
void shell_mat_to_global(const shell_geom *g, csub_real *A);

#endif
