/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: the rigid placement x -> origin + R x of a generated mesh (model key `placement`). */
#ifndef CSUB_MESH_PLACEMENT_H
#define CSUB_MESH_PLACEMENT_H
#include "corosub/mesh.h"

/**
 * Map every node of mesh: x <- origin + R x (R row-major). R must be a proper rotation
 * (|RᵀR − I| ≤ 1e-10, det R > 0) and everything finite.
 * @return CSUB_OK; CSUB_EINPUT (bad R or origin: the mesh is unchanged); CSUB_EINVAL (NULL).
 */
int csub_mesh_place(csub_context *ctx, csub_mesh *mesh, const csub_real origin[3],
                    const csub_real R[9]);
#endif
