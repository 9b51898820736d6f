/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals shared by the beam_mixed kernel files (frame, transforms, blocks). */
#ifndef CSUB_FE_BEAM_INTERNAL_H
#define CSUB_FE_BEAM_INTERNAL_H

#include "fe/beam/beam.h"

/** Element geometry and section constants in the element frame. */
typedef struct csub_beam_geom {
  csub_real length;           /**< L [m] */
  csub_real rot[9];           /**< rows e1, e2, e3 (row-major): local = rot * global */
  csub_real ea, eiy, eiz, gj; /**< EA [N], EI_y, EI_z [N m^2], GJ [N m^2] */
  csub_real phi_y, phi_z;     /**< shear parameters 12 EI_z/(G As_y L²), 12 EI_y/(G As_z L²) */
} csub_beam_geom;

/** Scratch layout (doubles) inside the kernels' `work`. */
enum {
  CSUB_BEAM_W_LOCAL = 0,                            /* 13x13 local matrix */
  CSUB_BEAM_W_TMP = CSUB_BEAM_NE * CSUB_BEAM_NE,    /* 13x13 product */
  CSUB_BEAM_W_VEC = 2 * CSUB_BEAM_NE * CSUB_BEAM_NE /* 2 x 13 vectors, up to CSUB_BEAM_WORK_SIZE */
};

/** Validate X and the section and compute frame and constants.
 *  need_mass: also require density >= 0. Returns CSUB_OK, CSUB_ERECOVERABLE, CSUB_EINPUT. */
int csub_beam_geometry(const csub_real *X, const csub_element_section *sec, int need_mass,
                       csub_beam_geom *g);

/** Kg = Tᵀ Kl T, T = blockdiag(rot, rot, rot, rot, 1); tmp holds 13x13. */
void csub_beam_matrix_to_global(const csub_real rot[9], const csub_real *Kl, csub_real *Kg,
                                csub_real *tmp);
/** zl = T zg (global element vector to element frame). */
void csub_beam_vector_to_local(const csub_real rot[9], const csub_real *zg, csub_real *zl);
/** fg = Tᵀ fl. */
void csub_beam_vector_to_global(const csub_real rot[9], const csub_real *fl, csub_real *fg);

/** Local dofs of bending in the x-y plane (v0, θz0, v1, θz1) and x-z plane (w0, θy0, w1, θy1). */
extern const int csub_beam_dofs_v[4];
extern const int csub_beam_dofs_w[4];
/** Sign of each dof of the x-z plane relative to (w, w'): θ_y = −w'. */
extern const csub_real csub_beam_sign_w[4];

/** Add s * B (4x4 row-major, symmetric) into the 13x13 column-major K on dofs d,
 *  with dof signs sg (NULL = all +1). */
void csub_beam_add_block4(csub_real *K, const int d[4], const csub_real *sg, csub_real s,
                          const csub_real B[16]);

/** Geometric matrix of Hermite cubics, G = ∫ H'ᵀ H' dx = 1/(30L)[36 3L -36 3L; ...]
 *  (4x4 row-major) for dofs (v0, v0', v1, v1'). */
void csub_beam_hermite_geometric(csub_real L, csub_real G[16]);

/* The four kernels of the kind table (contracts in element.h and beam.h). */
int csub_beam_linear(const csub_real *X, const csub_element_section *sec, csub_real *A_lin,
                     csub_real *work);
int csub_beam_cubic(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                    csub_real *A1, csub_real *f3, csub_real *work);
int csub_beam_mass(const csub_real *X, const csub_element_section *sec, int lumped, csub_real *M,
                   csub_real *work);
int csub_beam_output(const csub_real *X, const csub_element_section *sec, const csub_real *z_e,
                     csub_real *out, csub_real *work);
/** Number of output values: N, Mt, My and Mz at both ends, Qy, Qz. */
enum { CSUB_BEAM_N_OUTPUT = 8 };
/** Names (with units) of the output values. */
extern const char *const csub_beam_output_names[CSUB_BEAM_N_OUTPUT];

#endif
