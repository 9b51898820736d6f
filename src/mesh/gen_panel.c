/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cylindrical panel generator (crown on +z; full or quarter model), e.g. the Scordelis–Lo roof. */
#include <math.h>

#include "mesh/generator.h"

int csub_mesh_generate_panel(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  const int quarter = spec->quarter;
  const char *kind = quarter ? "panel (quarter)" : "panel";
  int status;
  if ((status = csub_mesh_spec_positive(ctx, kind, "radius", spec->radius)) ||
      (status = csub_mesh_spec_positive(ctx, kind, "length", spec->length)) ||
      (status = csub_mesh_spec_positive(ctx, kind, "angle", spec->angle)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n_circ", spec->n_circ, 1)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n_axial", spec->n_axial, 1)))
    return status;
  if (spec->angle >= 2 * M_PI)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh %s: angle = %g rad (expected 0 < angle < 2 pi; "
                      "use the tube for a closed cylinder)",
                      kind, spec->angle);
  if (quarter != 0 && quarter != 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh panel: quarter = %d (expected 0 or 1)", quarter);
  const int nc = spec->n_circ, na = spec->n_axial;
  const csub_index row = nc + 1;
  const csub_real p0 = quarter ? 0 : -0.5 * spec->angle, p1 = 0.5 * spec->angle;
  const csub_real len = quarter ? 0.5 * spec->length : spec->length;
  const csub_real R = spec->radius;
  csub_mesh *m = NULL;
  status = csub_mesh_alloc(ctx, CSUB_ELEMENT_QUAD4, row * (na + 1), (csub_index)nc * na, &m);
  if (status != CSUB_OK) return status;
  for (int j = 0; j <= na; j++)
    for (int k = 0; k <= nc; k++) {
      csub_real p = k == nc ? p1 : p0 + (p1 - p0) * k / nc;
      csub_real *q = m->xyz + 3 * (j * row + k);
      q[0] = j == na ? len : len * j / na;
      q[1] = R * sin(p);
      q[2] = R * cos(p);
    }
  /* (j,k) (j+1,k) (j+1,k+1) (j,k+1): d/dx x d/dp points away from the axis. */
  for (int j = 0; j < na; j++)
    for (int k = 0; k < nc; k++) {
      csub_index *c = m->conn + 4 * ((csub_index)j * nc + k);
      c[0] = j * row + k;
      c[1] = (j + 1) * row + k;
      c[2] = (j + 1) * row + k + 1;
      c[3] = j * row + k + 1;
    }
  /* Index of the crown (p = 0) and midspan (x = length/2) node lines, -1 if absent. */
  const int k_crown = quarter ? 0 : (nc % 2 == 0 ? nc / 2 : -1);
  const int j_mid = quarter ? na : (na % 2 == 0 ? na / 2 : -1);
  if ((status = csub_mesh_add_node_range(ctx, m, "x0", row, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "edge1", na + 1, nc, row)) ||
      (status = csub_mesh_add_all_elements(ctx, m)))
    goto fail;
  if (!quarter && ((status = csub_mesh_add_node_range(ctx, m, "x1", row, na * row, 1)) ||
                   (status = csub_mesh_add_node_range(ctx, m, "edge0", na + 1, 0, row))))
    goto fail;
  if (k_crown >= 0 && (status = csub_mesh_add_node_range(ctx, m, "crown", na + 1, k_crown, row)))
    goto fail;
  if (j_mid >= 0) {
    if ((status = csub_mesh_add_node_range(ctx, m, "midspan", row, j_mid * row, 1)) ||
        (status = csub_mesh_add_node_range(ctx, m, "edge1_mid", 1, j_mid * row + nc, 1)))
      goto fail;
    if (!quarter && (status = csub_mesh_add_node_range(ctx, m, "edge0_mid", 1, j_mid * row, 1)))
      goto fail;
    if (k_crown >= 0 &&
        (status = csub_mesh_add_node_range(ctx, m, "crown_mid", 1, j_mid * row + k_crown, 1)))
      goto fail;
  }
  *out = m;
  return CSUB_OK;
fail:
  csub_mesh_free(&m);
  return status;
}
