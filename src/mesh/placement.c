/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigid placement of a mesh: every node x becomes origin + R x (model key `placement`). */
#include <math.h>

#include "mesh/mesh_impl.h"
#include "mesh/placement.h"

int csub_mesh_place(csub_context *ctx, csub_mesh *mesh, const csub_real origin[3],
                    const csub_real R[9])
{
  if (mesh == NULL || origin == NULL || R == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh placement: NULL argument");
  /* a rotation keeps lengths and handedness: R Rᵀ = I, det R = +1 (the reader builds R
   * from an axis and an angle, so this only guards API callers) */
  double worst = 0;
  for (int i = 0; i < 3; i++) {
    if (!isfinite(origin[i]))
      return CSUB_ERROR(ctx, CSUB_EINPUT,
                        "mesh placement: origin[%d] = %g (expected a finite "
                        "position in m)",
                        i, origin[i]);
    for (int j = 0; j < 3; j++) {
      double d = R[3 * i] * R[3 * j] + R[3 * i + 1] * R[3 * j + 1] + R[3 * i + 2] * R[3 * j + 2];
      worst = fmax(worst, fabs(d - (i == j)));
    }
  }
  double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
               R[2] * (R[3] * R[7] - R[4] * R[6]);
  if (!(worst <= 1e-10) || !(det > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh placement: rotation is not a proper rotation "
                      "(|R R^T - I| = %.3g, det = %.6g; expected an orthonormal matrix, det +1)",
                      worst, det);
  for (csub_index n = 0; n < mesh->n_nodes; n++) {
    csub_real *x = mesh->xyz + 3 * n, y[3];
    for (int i = 0; i < 3; i++)
      y[i] = origin[i] + R[3 * i] * x[0] + R[3 * i + 1] * x[1] + R[3 * i + 2] * x[2];
    x[0] = y[0], x[1] = y[1], x[2] = y[2];
  }
  return CSUB_OK;
}
