/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private layout of csub_mesh and helpers shared by the generators (not installed). */
#ifndef CSUB_MESH_MESH_IMPL_H
#define CSUB_MESH_MESH_IMPL_H
#include "corosub/mesh.h"

/** A named list of node or element indices. */
typedef struct csub_mesh_set {
  char *name;
  csub_index n;
  csub_index *indices;
} csub_mesh_set;

/** A growable list of sets (only grown at set-up, never in element loops). */
typedef struct csub_mesh_set_list {
  int n, capacity;
  csub_mesh_set *sets;
} csub_mesh_set_list;

/** A *SHELL SECTION of an .inp deck: element set, material name, thickness, where. */
typedef struct csub_mesh_section {
  char *elset, *material;
  csub_real thickness;
  long line;
} csub_mesh_section;

struct csub_mesh {
  csub_element_type type;
  int npe; /* nodes per element */
  csub_index n_nodes, n_elements;
  csub_real *xyz;   /* n_nodes x 3 */
  csub_index *conn; /* n_elements x npe */
  csub_mesh_set_list node_sets, element_sets;
  /* a mesh read from a file: the file's own node and element numbers (messages name
   * them), its path and its shell sections; NULL / 0 for a generated mesh */
  long long *node_tag, *elem_tag;
  char *source;
  int n_sections;
  csub_mesh_section *sections;
};

/** The whole file at path into *buf (malloc'ed, NUL-terminated after len bytes).
 *  @return CSUB_OK, CSUB_EIO (path named) or CSUB_ENOMEM. */
int csub_mesh_read_text(csub_context *ctx, const char *path, char **buf, size_t *len);

/** Give a read mesh its file's numbers (arrays taken over: freed with the mesh) and the
 *  file's path (copied). */
int csub_mesh_set_source(csub_context *ctx, csub_mesh *mesh, const char *path, long long *node_tag,
                         long long *elem_tag);

/** Allocate a mesh with uninitialised coordinate and connectivity arrays. */
int csub_mesh_alloc(csub_context *ctx, csub_element_type type, csub_index n_nodes,
                    csub_index n_elements, csub_mesh **out);

/** Add the node set {first, first + stride, ..., first + (n-1) stride}. */
int csub_mesh_add_node_range(csub_context *ctx, csub_mesh *mesh, const char *name, csub_index n,
                             csub_index first, csub_index stride);

/** Add the element set "all" = 0..n_elements-1. */
int csub_mesh_add_all_elements(csub_context *ctx, csub_mesh *mesh);

/** Positions x_0 = 0 < ... < x_n = length of n graded segments (last/first = grading). */
void csub_mesh_graded_positions(csub_real length, int n, csub_real grading, csub_real *x);

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#endif
