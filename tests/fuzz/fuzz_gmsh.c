/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the Gmsh 4.1 reader (csub_mesh_read_gmsh), then the mesh checks. */
#include "corosub/mesh.h"
#include "fuzz_file.h"

/* A mesh that reads must be usable: the quality checks, the geometry helpers
 * and the set accessors run over it without touching memory out of bounds. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const char *path = fuzz_write_input(data, size, ".msh");
  if (path == NULL) return 0;
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx) != CSUB_OK) return 0;
  csub_mesh *mesh = NULL;
  int rc = csub_mesh_read_gmsh(ctx, path, &mesh);
  if (rc != CSUB_OK && mesh != NULL) abort();
  if (rc != CSUB_OK && csub_context_last_error(ctx)[0] == '\0') abort();
  if (rc == CSUB_OK) {
    csub_mesh_check_report report;
    (void)csub_mesh_check(ctx, mesh, NULL, &report);
    (void)csub_mesh_total_area(mesh);
    csub_real lo[3], hi[3], c[3], nrm[3];
    csub_mesh_bounding_box(mesh, lo, hi);
    for (csub_index e = 0; e < csub_mesh_n_elements(mesh) && e < 64; e++) {
      csub_mesh_element_centroid(mesh, e, c);
      (void)csub_mesh_element_normal(mesh, e, nrm);
    }
    for (int i = 0; i < csub_mesh_n_node_sets(mesh); i++) {
      csub_index n;
      const csub_index *idx;
      if (csub_mesh_node_set(mesh, csub_mesh_node_set_name(mesh, i), &n, &idx) != CSUB_OK) abort();
      for (csub_index k = 0; k < n; k++)
        if (idx[k] < 0 || idx[k] >= csub_mesh_n_nodes(mesh)) abort();
    }
  }
  csub_mesh_free(&mesh);
  csub_context_free(&ctx);
  return 0;
}
