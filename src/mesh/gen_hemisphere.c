/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter hemisphere with a polar hole (the pinched hemisphere benchmark). */
#include <math.h>

#include "mesh/generator.h"

int csub_mesh_generate_hemisphere(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  const char *kind = "hemisphere";
  int status;
  if ((status = csub_mesh_spec_positive(ctx, kind, "radius", spec->radius)) ||
      (status = csub_mesh_spec_positive(ctx, kind, "hole_angle", spec->hole_angle)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n1 (meridian)", spec->n1, 1)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n2 (azimuth)", spec->n2, 1)))
    return status;
  if (spec->hole_angle >= 0.5 * M_PI)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh hemisphere: hole_angle = %g rad (expected 0 < "
                      "hole_angle < pi/2, e.g. 18 deg = 0.314159)",
                      spec->hole_angle);
  const int n1 = spec->n1, n2 = spec->n2;
  const csub_index row = n2 + 1;
  const csub_real R = spec->radius, t_eq = 0.5 * M_PI, t_hole = spec->hole_angle;
  csub_mesh *m = NULL;
  status = csub_mesh_alloc(ctx, CSUB_ELEMENT_QUAD4, row * (n1 + 1), (csub_index)n1 * n2, &m);
  if (status != CSUB_OK) return status;
  for (int j = 0; j <= n1; j++) { /* ring j: polar angle from the equator (j = 0) to the hole */
    csub_real t = j == n1 ? t_hole : t_eq + (t_hole - t_eq) * j / n1;
    for (int k = 0; k <= n2; k++) {
      csub_real f = 0.5 * M_PI * k / n2;
      csub_real *q = m->xyz + 3 * (j * row + k);
      q[0] = k == n2 ? 0 : R * sin(t) * cos(f);
      q[1] = k == 0 ? 0 : R * sin(t) * sin(f);
      q[2] = j == 0 ? 0 : R * cos(t);
    }
  }
  /* (j,k) (j,k+1) (j+1,k+1) (j+1,k): d/df x (-d/dt) = e_t x e_f points outward. */
  for (int j = 0; j < n1; j++)
    for (int k = 0; k < n2; k++) {
      csub_index *c = m->conn + 4 * ((csub_index)j * n2 + k);
      c[0] = j * row + k;
      c[1] = j * row + k + 1;
      c[2] = (j + 1) * row + k + 1;
      c[3] = (j + 1) * row + k;
    }
  if ((status = csub_mesh_add_node_range(ctx, m, "equator", row, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "hole", row, n1 * row, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "sym_xz", n1 + 1, 0, row)) ||
      (status = csub_mesh_add_node_range(ctx, m, "sym_yz", n1 + 1, n2, row)) ||
      (status = csub_mesh_add_node_range(ctx, m, "equator_x", 1, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "equator_y", 1, n2, 1)) ||
      (status = csub_mesh_add_all_elements(ctx, m))) {
    csub_mesh_free(&m);
    return status;
  }
  *out = m;
  return CSUB_OK;
}
