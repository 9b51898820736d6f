/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Point structure of an fe model's unknowns: the cross-product and rigid-body fields
 * that the corotational inertia operators of reduced substructures are built from. */
#ifndef CSUB_DYN_POINT_FIELDS_H
#define CSUB_DYN_POINT_FIELDS_H

#include "corosub/fe.h"

/* Kind of each unknown (0..5 = ux..rz, −1 stress), the x, y, z unknowns of the same
 * triplet of its point (tr3[3i + c]: the translation triplet for ux..uz, the rotation
 * triplet for rx..rz; negative if absent) and the reference coordinates relative to an
 * origin (Xr on the translation unknowns, 0 elsewhere). */
typedef struct csub_point_fields {
  csub_index N;
  signed char *dkind;
  csub_index *tr3;
  csub_real *Xr;
} csub_point_fields;

/* Fill f for the finalized fe model, coordinates relative to origin [m].
 * CSUB_OK or CSUB_ENOMEM (free f with csub_point_fields_free in both cases). */
int csub_point_fields_init(csub_fe_model *fe, const csub_real origin[3], csub_point_fields *f);
/* Free the arrays (not f itself). */
void csub_point_fields_free(csub_point_fields *f);
/* out = S(b) x: b × each point's translation triplet AND b × its rotation triplet,
 * zero on stress unknowns (seed Eq. 17's S(Ω) q acting point by point; the small
 * rotations are frame vectors like the displacements, docs/theory.md §2a).
 * x and out have f->N entries. */
void csub_point_fields_cross(const csub_point_fields *f, const csub_real b[3], const csub_real *x,
                             csub_real *out);
/* Rigid field k (0..2: translation along e_k; 3..5: rotation about e_{k−3} through the
 * origin) at the reference positions, g has f->N entries (the H of seed Eq. 17). */
void csub_point_fields_rigid(const csub_point_fields *f, int k, csub_real *g);

#endif
