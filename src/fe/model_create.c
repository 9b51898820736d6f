/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Public constructors: element family by name, geometry from a mesh or from arrays. */
#include "corosub/mesh.h"
#include "fe/model.h"

int csub_fe_model_create_arrays(csub_context *ctx, csub_index n_nodes, const csub_real *X,
                                csub_index n_elem, int nodes_per_elem, const csub_index *conn,
                                const char *kind, const csub_fe_section *section,
                                csub_fe_model **out)
{
  if (out) *out = NULL;
  if (!kind) return CSUB_ERROR(ctx, CSUB_EINVAL, "fe: NULL element kind");
  const csub_element_kind *k = csub_element_kind_find(kind);
  if (!k) return CSUB_ERROR(ctx, CSUB_ENOTFOUND, "fe: unknown element kind '%s'", kind);
  return csub_fe_model_create_kind(ctx, n_nodes, X, n_elem, nodes_per_elem, conn, k, section, out);
}

int csub_fe_model_create(csub_context *ctx, const csub_mesh *mesh, const char *kind,
                         const csub_fe_section *section, csub_fe_model **out)
{
  if (out) *out = NULL;
  if (!mesh) return CSUB_ERROR(ctx, CSUB_EINVAL, "fe: NULL mesh");
  return csub_fe_model_create_arrays(ctx, csub_mesh_n_nodes(mesh), csub_mesh_coordinates(mesh),
                                     csub_mesh_n_elements(mesh), csub_mesh_nodes_per_element(mesh),
                                     csub_mesh_connectivity(mesh), kind, section, out);
}
