/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Geometry of meshes: element areas and normals, centroids, bounding box. */
#include <math.h>

#include "mesh/mesh_impl.h"
#include "mesh/vec3.h"

/* Twice the vector area of quad e: (x2 - x0) x (x3 - x1), exact for planar quads. */
static void quad_area_vector(const csub_mesh *m, csub_index e, csub_real *n)
{
  const csub_index *c = m->conn + 4 * e;
  csub_real d1[3], d2[3];
  csub_v3_sub(m->xyz + 3 * c[2], m->xyz + 3 * c[0], d1);
  csub_v3_sub(m->xyz + 3 * c[3], m->xyz + 3 * c[1], d2);
  csub_v3_cross(d1, d2, n);
}

csub_real csub_mesh_element_area(const csub_mesh *mesh, csub_index e)
{
  if (mesh == NULL || e < 0 || e >= mesh->n_elements) return 0;
  if (mesh->type == CSUB_ELEMENT_LINE2) {
    csub_real d[3];
    csub_v3_sub(mesh->xyz + 3 * mesh->conn[2 * e + 1], mesh->xyz + 3 * mesh->conn[2 * e], d);
    return csub_v3_norm(d);
  }
  csub_real n[3];
  quad_area_vector(mesh, e, n);
  return 0.5 * csub_v3_norm(n);
}

csub_real csub_mesh_total_area(const csub_mesh *mesh)
{
  csub_real sum = 0;
  for (csub_index e = 0; e < csub_mesh_n_elements(mesh); e++)
    sum += csub_mesh_element_area(mesh, e);
  return sum;
}

int csub_mesh_element_normal(const csub_mesh *mesh, csub_index e, csub_real normal[3])
{
  normal[0] = normal[1] = normal[2] = 0;
  if (mesh == NULL || mesh->type != CSUB_ELEMENT_QUAD4 || e < 0 || e >= mesh->n_elements)
    return CSUB_EINVAL;
  csub_real n[3];
  quad_area_vector(mesh, e, n);
  csub_real len = csub_v3_norm(n);
  if (!(len > 0)) return CSUB_ESINGULAR;
  for (int i = 0; i < 3; i++) normal[i] = n[i] / len;
  return CSUB_OK;
}

void csub_mesh_element_centroid(const csub_mesh *mesh, csub_index e, csub_real c[3])
{
  c[0] = c[1] = c[2] = 0;
  if (mesh == NULL || e < 0 || e >= mesh->n_elements) return;
  for (int k = 0; k < mesh->npe; k++)
    for (int i = 0; i < 3; i++) c[i] += mesh->xyz[3 * mesh->conn[e * mesh->npe + k] + i];
  for (int i = 0; i < 3; i++) c[i] /= mesh->npe;
}

void csub_mesh_bounding_box(const csub_mesh *mesh, csub_real lo[3], csub_real hi[3])
{
  for (int i = 0; i < 3; i++) {
    lo[i] = HUGE_VAL;
    hi[i] = -HUGE_VAL;
  }
  for (csub_index v = 0; v < csub_mesh_n_nodes(mesh); v++)
    for (int i = 0; i < 3; i++) {
      csub_real x = mesh->xyz[3 * v + i];
      if (x < lo[i]) lo[i] = x;
      if (x > hi[i]) hi[i] = x;
    }
}
