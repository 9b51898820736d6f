/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Structured tube generator (full or half model, graded towards the root). */
#include <math.h>
#include <stdlib.h>

#include "mesh/generator.h"

int csub_mesh_generate_tube(csub_context *ctx, const csub_mesh_spec *spec, csub_mesh **out)
{
  const char *kind = spec->half ? "tube (half)" : "tube";
  csub_real grading = 1;
  int status;
  if ((status = csub_mesh_spec_positive(ctx, kind, "radius", spec->radius)) ||
      (status = csub_mesh_spec_positive(ctx, kind, "length", spec->length)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n_circ", spec->n_circ, spec->half ? 2 : 3)) ||
      (status = csub_mesh_spec_count(ctx, kind, "n_axial", spec->n_axial, 1)) ||
      (status = csub_mesh_spec_grading(ctx, kind, spec->grading, &grading)))
    return status;
  if (spec->half != 0 && spec->half != 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh tube: half = %d (expected 0 or 1)", spec->half);

  const int nc = spec->n_circ, na = spec->n_axial;
  const csub_index ring = spec->half ? nc + 1 : nc; /* nodes per ring */
  const csub_real span = spec->half ? M_PI : 2 * M_PI;
  csub_mesh *m = NULL;
  csub_index *sym = NULL;
  csub_real *x = malloc((size_t)(na + 1) * sizeof *x);
  if (x == NULL) {
    status = CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh tube: out of memory");
    goto fail;
  }
  status = csub_mesh_alloc(ctx, CSUB_ELEMENT_QUAD4, ring * (na + 1), (csub_index)nc * na, &m);
  if (status != CSUB_OK) goto fail;
  csub_mesh_graded_positions(spec->length, na, grading, x);

  for (int j = 0; j <= na; j++)
    for (csub_index k = 0; k < ring; k++) {
      csub_real a = span * (csub_real)k / nc;
      csub_real *p = m->xyz + 3 * (j * ring + k);
      p[0] = x[j];
      p[1] = spec->radius * cos(a);
      p[2] = spec->radius * sin(a);
    }
  if (spec->half) /* exactly on the symmetry plane at a = pi (sin pi != 0 in floating point) */
    for (int j = 0; j <= na; j++) m->xyz[3 * (j * ring + nc) + 2] = 0;

  /* (j,k) (j,k+1) (j+1,k+1) (j+1,k): d/da x d/dx points outward. */
  for (int j = 0; j < na; j++)
    for (int k = 0; k < nc; k++) {
      csub_index *c = m->conn + 4 * ((csub_index)j * nc + k);
      csub_index k1 = (k + 1) % ring;
      c[0] = j * ring + k;
      c[1] = j * ring + k1;
      c[2] = (j + 1) * ring + k1;
      c[3] = (j + 1) * ring + k;
    }

  if ((status = csub_mesh_add_node_range(ctx, m, "root", ring, 0, 1)) ||
      (status = csub_mesh_add_node_range(ctx, m, "tip", ring, na * ring, 1)) ||
      (status = csub_mesh_add_all_elements(ctx, m)))
    goto fail;
  if (spec->half) {
    sym = malloc((size_t)2 * (na + 1) * sizeof *sym);
    if (sym == NULL) {
      status = CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh tube: out of memory");
      goto fail;
    }
    for (int j = 0; j <= na; j++) {
      sym[2 * j] = j * ring;
      sym[2 * j + 1] = j * ring + nc;
    }
    if ((status = csub_mesh_add_node_set(ctx, m, "symmetry", 2 * (na + 1), sym)) ||
        (status = csub_mesh_add_node_range(ctx, m, "symmetry_a0", na + 1, 0, ring)) ||
        (status = csub_mesh_add_node_range(ctx, m, "symmetry_api", na + 1, nc, ring)))
      goto fail;
  }
  free(sym);
  free(x);
  *out = m;
  return CSUB_OK;
fail:
  free(sym);
  free(x);
  csub_mesh_free(&m);
  return status;
}
