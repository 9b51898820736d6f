/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Structured rectangle generator (plate and strip) in the x-y plane. */
#include "mesh/generator.h"

int csub_mesh_generate_rectangle(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  const char *kind = spec->kind == CSUB_MESH_STRIP ? "strip" : "plate";
  int n2 = spec->n2;
  if (spec->kind == CSUB_MESH_STRIP && n2 == 0)
    n2 = 1; /* a strip is one element across by default */
  int status;
  if ((status = csub_mesh_spec_positive(ctx, kind, "length", spec->length)) ||
      (status = csub_mesh_spec_positive(ctx, kind, "width", spec->width)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n1", spec->n1, 1)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n2", n2, 1)))
    return status;
  const int n1 = spec->n1;
  const csub_index row = n1 + 1;
  csub_mesh *m = NULL;
  status = csub_mesh_alloc(ctx, CSUB_ELEMENT_QUAD4, row * (n2 + 1), (csub_index)n1 * n2, &m);
  if (status != CSUB_OK) return status;
  for (int j = 0; j <= n2; j++)
    for (int i = 0; i <= n1; i++) {
      csub_real *p = m->xyz + 3 * (j * row + i);
      p[0] = i == n1 ? spec->length : spec->length * i / n1;
      p[1] = j == n2 ? spec->width : spec->width * j / n2;
      p[2] = 0;
    }
  for (int j = 0; j < n2; j++)
    for (int i = 0; i < n1; i++) { /* counter-clockwise seen from +z */
      csub_index *c = m->conn + 4 * ((csub_index)j * n1 + i);
      c[0] = j * row + i;
      c[1] = j * row + i + 1;
      c[2] = (j + 1) * row + i + 1;
      c[3] = (j + 1) * row + i;
    }
  const csub_index last = (csub_index)n2 * row;
  if ((status = csub_mesh_add_node_range(ctx, m, "x0", n2 + 1, 0, row)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x1", n2 + 1, n1, row)) ||
      (status = csub_mesh_add_node_range(ctx, m, "y0", row, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "y1", row, last, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x0y0", 1, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x1y0", 1, n1, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x0y1", 1, last, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x1y1", 1, last + n1, 1)) ||
      (status = csub_mesh_add_all_elements(ctx, m))) {
    csub_mesh_free(&m);
    return status;
  }
  *out = m;
  return CSUB_OK;
}
