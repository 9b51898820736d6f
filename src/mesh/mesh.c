/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The mesh object: construction, named sets, accessors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh/mesh_impl.h"

int csub_mesh_alloc(csub_context *ctx, csub_element_type type, csub_index n_nodes,
                    csub_index n_elements, csub_mesh **out)
{
  if (out == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: NULL output pointer");
  *out = NULL;
  if (type != CSUB_ELEMENT_QUAD4 && type != CSUB_ELEMENT_LINE2)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: unknown element type %d", (int)type);
  if (n_nodes < 1 || n_elements < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: bad counts (%lld nodes, %lld elements)",
                      (long long)n_nodes, (long long)n_elements);
  csub_mesh *m = calloc(1, sizeof *m);
  if (m == NULL) goto fail;
  m->type = type;
  m->npe = (int)type;
  m->n_nodes = n_nodes;
  m->n_elements = n_elements;
  m->xyz = malloc((size_t)n_nodes * 3 * sizeof *m->xyz);
  m->conn = malloc((size_t)(n_elements > 0 ? n_elements : 1) * (size_t)m->npe * sizeof *m->conn);
  if (m->xyz == NULL || m->conn == NULL) goto fail;
  *out = m;
  return CSUB_OK;
fail:
  csub_mesh_free(&m);
  return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh: out of memory for %lld nodes, %lld elements",
                    (long long)n_nodes, (long long)n_elements);
}

int csub_mesh_create(csub_context *ctx, csub_element_type type, csub_index n_nodes,
                     const csub_real *xyz, csub_index n_elements, const csub_index *conn,
                     csub_mesh **out)
{
  if (out != NULL) *out = NULL;
  if (xyz == NULL || (conn == NULL && n_elements > 0))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: NULL coordinate or connectivity array");
  for (csub_index i = 0; i < 3 * n_nodes; i++)
    if (!isfinite(xyz[i]))
      return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh: node %lld has a non-finite coordinate",
                        (long long)(i / 3));
  int npe = (int)type;
  for (csub_index e = 0; e < n_elements; e++)
    for (int k = 0; k < npe; k++) {
      csub_index v = conn[e * npe + k];
      if (v < 0 || v >= n_nodes)
        return CSUB_ERROR(ctx, CSUB_EINPUT,
                          "mesh: element %lld refers to node %lld (expected 0..%lld)", (long long)e,
                          (long long)v, (long long)(n_nodes - 1));
    }
  csub_mesh *m = NULL;
  int status = csub_mesh_alloc(ctx, type, n_nodes, n_elements, &m);
  if (status != CSUB_OK) return status;
  memcpy(m->xyz, xyz, (size_t)n_nodes * 3 * sizeof *xyz);
  if (n_elements > 0) memcpy(m->conn, conn, (size_t)n_elements * (size_t)npe * sizeof *conn);
  *out = m;
  return CSUB_OK;
}

static void set_list_free(csub_mesh_set_list *list)
{
  for (int i = 0; i < list->n; i++) {
    free(list->sets[i].name);
    free(list->sets[i].indices);
  }
  free(list->sets);
  list->sets = NULL;
  list->n = list->capacity = 0;
}

void csub_mesh_free(csub_mesh **mesh)
{
  if (mesh == NULL || *mesh == NULL) return;
  csub_mesh *m = *mesh;
  set_list_free(&m->node_sets);
  set_list_free(&m->element_sets);
  for (int i = 0; i < m->n_sections; i++) {
    free(m->sections[i].elset);
    free(m->sections[i].material);
  }
  free(m->sections);
  free(m->node_tag);
  free(m->elem_tag);
  free(m->source);
  free(m->xyz);
  free(m->conn);
  free(m);
  *mesh = NULL;
}

static const csub_mesh_set *set_find(const csub_mesh_set_list *list, const char *name)
{
  if (name == NULL) return NULL;
  for (int i = 0; i < list->n; i++)
    if (strcmp(list->sets[i].name, name) == 0) return &list->sets[i];
  return NULL;
}

/* Append a set; `indices` NULL means the range first + k*stride. Duplicates are
 * dropped (first occurrence kept) so a set can be given as a union of lines. */
static int set_add(csub_context *ctx, csub_mesh_set_list *list, const char *what, csub_index limit,
                   const char *name, csub_index n, const csub_index *indices, csub_index first,
                   csub_index stride)
{
  if (name == NULL || name[0] == '\0')
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: %s set without a name", what);
  if (n < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: %s set '%s' has n = %lld < 0", what, name,
                      (long long)n);
  if (set_find(list, name) != NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: %s set '%s' defined twice", what, name);
  for (csub_index k = 0; k < n; k++) {
    csub_index v = indices ? indices[k] : first + k * stride;
    if (v < 0 || v >= limit)
      return CSUB_ERROR(ctx, CSUB_EINPUT, "mesh: %s set '%s' entry %lld is %lld (expected 0..%lld)",
                        what, name, (long long)k, (long long)v, (long long)(limit - 1));
  }
  size_t len = strlen(name);
  char *copy = malloc(len + 1);
  csub_index *idx = malloc((size_t)(n > 0 ? n : 1) * sizeof *idx);
  unsigned char *seen = calloc((size_t)limit, 1);
  if (copy == NULL || idx == NULL || seen == NULL) goto fail;
  if (list->n == list->capacity) {
    int cap = list->capacity ? 2 * list->capacity : 8;
    csub_mesh_set *grown = realloc(list->sets, (size_t)cap * sizeof *grown);
    if (grown == NULL) goto fail;
    list->sets = grown;
    list->capacity = cap;
  }
  memcpy(copy, name, len + 1);
  csub_index m = 0;
  for (csub_index k = 0; k < n; k++) {
    csub_index v = indices ? indices[k] : first + k * stride;
    if (!seen[v]) idx[m++] = v;
    seen[v] = 1;
  }
  free(seen);
  list->sets[list->n].name = copy;
  list->sets[list->n].n = m;
  list->sets[list->n].indices = idx;
  list->n++;
  return CSUB_OK;
fail:
  free(copy);
  free(idx);
  free(seen);
  return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh: out of memory for %s set '%s'", what, name);
}

int csub_mesh_add_node_set(csub_context *ctx, csub_mesh *mesh, const char *name, csub_index n,
                           const csub_index *indices)
{
  if (mesh == NULL || (indices == NULL && n > 0))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: NULL mesh or indices");
  return set_add(ctx, &mesh->node_sets, "node", mesh->n_nodes, name, n, indices, 0, 0);
}

int csub_mesh_add_element_set(csub_context *ctx, csub_mesh *mesh, const char *name, csub_index n,
                              const csub_index *indices)
{
  if (mesh == NULL || (indices == NULL && n > 0))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh: NULL mesh or indices");
  return set_add(ctx, &mesh->element_sets, "element", mesh->n_elements, name, n, indices, 0, 0);
}

int csub_mesh_add_node_range(csub_context *ctx, csub_mesh *mesh, const char *name, csub_index n,
                             csub_index first, csub_index stride)
{
  return set_add(ctx, &mesh->node_sets, "node", mesh->n_nodes, name, n, NULL, first, stride);
}

int csub_mesh_add_all_elements(csub_context *ctx, csub_mesh *mesh)
{
  return set_add(ctx, &mesh->element_sets, "element", mesh->n_elements, "all", mesh->n_elements,
                 NULL, 0, 1);
}

static int set_lookup(const csub_mesh_set_list *list, const char *name, csub_index *n,
                      const csub_index **indices)
{
  const csub_mesh_set *s = set_find(list, name);
  if (n) *n = s ? s->n : 0;
  if (indices) *indices = s ? s->indices : NULL;
  return s ? CSUB_OK : CSUB_ENOTFOUND;
}

int csub_mesh_node_set(const csub_mesh *mesh, const char *name, csub_index *n,
                       const csub_index **indices)
{
  if (mesh == NULL) return set_lookup(&(csub_mesh_set_list){0, 0, NULL}, name, n, indices);
  return set_lookup(&mesh->node_sets, name, n, indices);
}

int csub_mesh_element_set(const csub_mesh *mesh, const char *name, csub_index *n,
                          const csub_index **indices)
{
  if (mesh == NULL) return set_lookup(&(csub_mesh_set_list){0, 0, NULL}, name, n, indices);
  return set_lookup(&mesh->element_sets, name, n, indices);
}

int csub_mesh_n_node_sets(const csub_mesh *mesh) { return mesh ? mesh->node_sets.n : 0; }
int csub_mesh_n_element_sets(const csub_mesh *mesh) { return mesh ? mesh->element_sets.n : 0; }

const char *csub_mesh_node_set_name(const csub_mesh *mesh, int i)
{
  if (mesh == NULL || i < 0 || i >= mesh->node_sets.n) return NULL;
  return mesh->node_sets.sets[i].name;
}

const char *csub_mesh_element_set_name(const csub_mesh *mesh, int i)
{
  if (mesh == NULL || i < 0 || i >= mesh->element_sets.n) return NULL;
  return mesh->element_sets.sets[i].name;
}

csub_element_type csub_mesh_element_type(const csub_mesh *mesh)
{
  return mesh ? mesh->type : CSUB_ELEMENT_QUAD4;
}
int csub_mesh_nodes_per_element(const csub_mesh *mesh) { return mesh ? mesh->npe : 0; }
csub_index csub_mesh_n_nodes(const csub_mesh *mesh) { return mesh ? mesh->n_nodes : 0; }
csub_index csub_mesh_n_elements(const csub_mesh *mesh) { return mesh ? mesh->n_elements : 0; }
const csub_real *csub_mesh_coordinates(const csub_mesh *mesh) { return mesh ? mesh->xyz : NULL; }
const csub_index *csub_mesh_connectivity(const csub_mesh *mesh) { return mesh ? mesh->conn : NULL; }

int csub_mesh_set_source(csub_context *ctx, csub_mesh *mesh, const char *path, long long *node_tag,
                         long long *elem_tag)
{
  free(mesh->node_tag);
  free(mesh->elem_tag);
  mesh->node_tag = node_tag;
  mesh->elem_tag = elem_tag;
  free(mesh->source);
  mesh->source = NULL;
  if (path && (mesh->source = malloc(strlen(path) + 1)) == NULL)
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh: out of memory");
  if (path) strcpy(mesh->source, path);
  return CSUB_OK;
}

long long csub_mesh_node_tag(const csub_mesh *mesh, csub_index i)
{
  if (mesh == NULL || i < 0 || i >= mesh->n_nodes) return -1;
  return mesh->node_tag ? mesh->node_tag[i] : (long long)i;
}

long long csub_mesh_element_tag(const csub_mesh *mesh, csub_index e)
{
  if (mesh == NULL || e < 0 || e >= mesh->n_elements) return -1;
  return mesh->elem_tag ? mesh->elem_tag[e] : (long long)e;
}

const char *csub_mesh_source(const csub_mesh *mesh) { return mesh ? mesh->source : NULL; }

int csub_mesh_n_shell_sections(const csub_mesh *mesh) { return mesh ? mesh->n_sections : 0; }

int csub_mesh_shell_section(const csub_mesh *mesh, int i, const char **elset, const char **material,
                            csub_real *thickness, long *line)
{
  if (mesh == NULL || i < 0 || i >= mesh->n_sections) return CSUB_ENOTFOUND;
  const csub_mesh_section *s = &mesh->sections[i];
  if (elset) *elset = s->elset;
  if (material) *material = s->material;
  if (thickness) *thickness = s->thickness;
  if (line) *line = s->line;
  return CSUB_OK;
}
