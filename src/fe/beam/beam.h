/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file beam.h
 * @brief The mixed moderate-rotation 2-node beam element (`beam_mixed`).
 *
 * The kind table follows src/fe/element.h. Element unknowns (ne = 13):
 *   [node 0: ux uy uz rx ry rz | node 1: ux uy uz rx ry rz | N]
 * nodal values in global axes [m, rad], N the axial force [N] (constant over
 * the element, tension positive). Strain energy (docs/beam.md, seed Eqs. 7, 12):
 *   W = ∫ [N (u' + ½(v'² + w'²)) − N²/(2EA)] dx + ½∫ (EI_z v''² + EI_y w''² + GJ φ'²) dx
 * in the element frame (x from node 0 to node 1, y in the plane of x and
 * `section.orientation`, z = x × y); Euler–Bernoulli with cubic Hermite v, w
 * and linear u, φ; Timoshenko shear flexibility in A_lin if shear areas > 0.
 *
 * Kernel return codes: CSUB_OK; CSUB_ERECOVERABLE for a zero-length element
 * or a non-finite coordinate / state; CSUB_EINPUT for invalid section data
 * (E, A, I_y, I_z, J <= 0, nu outside (-1, 0.5), negative density or shear
 * area) or an orientation vector parallel to the axis. On failure the output
 * arrays are left untouched or partly written and must not be used.
 *
 * Outputs (n_output = 6): N [N], torsion moment Mt = GJ φ' [N m], bending
 * moments My = EI_y dθ_y/dx = −EI_y w'' and Mz = EI_z dθ_z/dx = EI_z v'' at
 * node 0 and node 1 [N m] (internal moments, positive-curvature convention).
 */
#ifndef CSUB_FE_BEAM_H
#define CSUB_FE_BEAM_H

#include "fe/element.h"

/** The kind table of the mixed beam (name "beam_mixed", 2 nodes, 1 stress unknown). */
extern const csub_element_kind csub_element_beam_mixed;

/** Number of element unknowns of beam_mixed (2 nodes x 6 + N). */
#define CSUB_BEAM_NE 13
/** Index of the axial-force unknown N inside the element vector. */
#define CSUB_BEAM_N_INDEX 12
/** Scratch doubles the kernels need (the kind's work_size). */
#define CSUB_BEAM_WORK_SIZE (2 * CSUB_BEAM_NE * CSUB_BEAM_NE + 2 * CSUB_BEAM_NE)

#endif
