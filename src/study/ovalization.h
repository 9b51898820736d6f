/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the ovalization of a tube's cross-sections, a tube-specific output of the path
 * study, enabled by the model's outputs.ovalization (docs/model-format.md "Outputs"). */
#ifndef CSUB_STUDY_OVALIZATION_H
#define CSUB_STUDY_OVALIZATION_H
#include "corosub/mesh.h"
#include "corosub/model.h"

/** Diameter pairs of a tube's rings along one direction. */
typedef struct csub_ovalization {
  csub_index n_rings; /**< 0: no ovalization output */
  csub_index *a, *b;  /**< nodes at +R and −R along the direction */
  csub_real *x;       /**< axial position of ring j [m] */
  csub_real radius;   /**< the tube's mid-surface radius R [m] */
  int comp;           /**< the direction: 1 (y) or 2 (z) */
} csub_ovalization;

/**
 * Finds the diameter pairs of substructure `sub`'s mesh along global direction comp:
 * nodes whose comp coordinate is ±R and whose other transverse coordinate is 0, paired
 * ring by ring (the tube generator numbers the nodes so). None (n_rings = 0, CSUB_OK)
 * when outputs.ovalization is `off`, the mesh is not a generated tube, comp is the axis
 * (0), or the nodes do not pair up (a full tube with odd n_circ). Frees an earlier set-up.
 * @return CSUB_OK or CSUB_ENOMEM.
 */
int csub_ovalization_setup(const csub_model *model, const csub_model_substructure *sub,
                           const csub_mesh *mesh, int comp, csub_ovalization *ov);

/**
 * The largest ovalization ov_j = (D_j − 2R)/(2R) over the rings (by magnitude; negative:
 * flattened, as in Brazier's mode), D_j the deformed distance of ring j's pair along the
 * direction; rigid motions of the section leave D unchanged to first order.
 * @param X   undeformed node coordinates (3 per node)
 * @param u6  node displacements and rotations (6 per node)
 * @param value, x  receive the ovalization and its ring's axial position (NaN if no rings)
 */
void csub_ovalization_measure(const csub_ovalization *ov, const csub_real *X, const csub_real *u6,
                              csub_real *value, csub_real *x);

/** Releases the pairs (n_rings = 0); safe on a zeroed or freed struct. */
void csub_ovalization_free(csub_ovalization *ov);

#endif
