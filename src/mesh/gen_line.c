/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Straight line of 2-node beam elements along +x (optionally graded). */
#include <stdlib.h>

#include "mesh/generator.h"

int csub_mesh_generate_line(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  const char *kind = "line";
  const int n = spec->n_axial > 0 ? spec->n_axial : spec->n1;
  csub_real grading = 1;
  int status;
  if ((status = csub_mesh_spec_positive(ctx, kind, "length", spec->length)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n_axial", n, 1)) ||
      (status = csub_mesh_spec_grading(ctx, kind, spec->grading, &grading)))
    return status;
  csub_mesh *m = NULL;
  csub_real *x = malloc((size_t)(n + 1) * sizeof *x);
  if (x == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh line: out of memory");
  status = csub_mesh_alloc(ctx, CSUB_ELEMENT_LINE2, n + 1, n, &m);
  if (status != CSUB_OK) goto fail;
  csub_mesh_graded_positions(spec->length, n, grading, x);
  for (int i = 0; i <= n; i++) {
    m->xyz[3 * i] = x[i];
    m->xyz[3 * i + 1] = m->xyz[3 * i + 2] = 0;
  }
  for (int e = 0; e < n; e++) {
    m->conn[2 * e] = e;
    m->conn[2 * e + 1] = e + 1;
  }
  if ((status = csub_mesh_add_node_range(ctx, m, "x0", 1, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "x1", 1, n, 1)) ||
      /* "root"/"tip" as for the tube, so beam and shell models read alike */
      (status = csub_mesh_add_node_range(ctx, m, "root", 1, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "tip", 1, n, 1)) ||
      (status = csub_mesh_add_all_elements(ctx, m)))
    goto fail;
  free(x);
  *out = m;
  return CSUB_OK;
fail:
  free(x);
  csub_mesh_free(&m);
  return status;
}
