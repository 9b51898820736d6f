/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the constant inertia operators of a reduced substructure in a moving frame,
 * shared by the prescribed-frame kind (sub_reduced.c) and the free-frame flexible body
 * (flex/flex_body.c). */
#ifndef CSUB_DYN_REDUCED_INERTIA_H
#define CSUB_DYN_REDUCED_INERTIA_H

#include "corosub/fe.h"

/* The caller's arrays the operators are written to (column-major; entries for the
 * axes m, l < n_axes only). With P the basis columns, Γ the six rigid fields through the
 * frame origin (point_fields.h), M the fe mass and S_m = S(axis m) (seed Eqs. 17–19):
 *   Mr = M̄ = PᵀMP (n × n),  G[m] = (MP)ᵀ S_m P (n × n),  E[3m + l] = P ᵀS_m M S_l P (n × n),
 *   C = PᵀMΓ (n × 6),  D[m] = PᵀS_m MΓ (n × 6),  RB = ΓᵀMΓ (6 × 6). */
typedef struct csub_reduced_inertia {
  csub_real *Mr;
  csub_real *G[3];
  csub_real *E[9];
  csub_real *C;
  csub_real *D[3];
  csub_real *RB;
} csub_reduced_inertia;

/* Build them from fe's mass for the n columns P (N × n, N = fe's unknowns) about `origin`
 * [m] and the n_axes (1..3) orthonormal directions `axes` (O(N n² n_axes²), once).
 * Returns CSUB_OK, CSUB_ENOMEM or fe's codes. */
int csub_reduced_inertia_build(csub_fe_model *fe, const csub_real *P, int n,
                               const csub_real origin[3], int n_axes, const csub_real axes[][3],
                               const csub_reduced_inertia *out);

#endif
