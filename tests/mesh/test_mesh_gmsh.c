/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Gmsh 4.1 reader: a hand-written 2x2 quad plate with physical groups, and broken variants. */
#include <math.h>
#include <string.h>

#include "corosub/mesh.h"
#include "testlib.h"

static csub_context *ctx;

static void test_good_file(void)
{
  csub_mesh *m = NULL;
  int status = csub_mesh_read_gmsh(ctx, "tests/mesh/data/plate2x2.msh", &m);
  if (status) printf("read: %s\n", csub_context_last_error(ctx));
  CHECK(status == CSUB_OK && m != NULL);
  if (!m) return;
  CHECK(csub_mesh_element_type(m) == CSUB_ELEMENT_QUAD4);
  CHECK(csub_mesh_n_nodes(m) == 9 && csub_mesh_n_elements(m) == 4);
  /* The file's geometry: the square [0,2]^2 in 4 unit squares, all counter-clockwise. */
  CHECK_CLOSE(csub_mesh_total_area(m), 4.0, 1e-15, 0);
  for (csub_index e = 0; e < 4; e++) {
    csub_real n[3];
    CHECK_OK(csub_mesh_element_normal(m, e, n));
    CHECK_CLOSE(n[2], 1.0, 0, 1e-15);
    CHECK_CLOSE(csub_mesh_element_area(m, e), 1.0, 1e-15, 0);
  }
  /* Node index = position in $Nodes: node tag 6 (2, 1, 0) is the 6th node. */
  const csub_real *x = csub_mesh_coordinates(m);
  CHECK(x[3 * 5] == 2 && x[3 * 5 + 1] == 1 && x[3 * 5 + 2] == 0);
  /* Element tag 6 = nodes 1 5 9 8 -> indices 0 4 8 7. */
  const csub_index *c = csub_mesh_connectivity(m);
  CHECK(c[0] == 0 && c[1] == 4 && c[2] == 8 && c[3] == 7);
  CHECK_OK(csub_mesh_check(ctx, m, NULL, NULL));

  csub_index n;
  const csub_index *idx;
  CHECK(csub_mesh_node_set(m, "plate", &n, &idx) == CSUB_OK && n == 9);
  CHECK(csub_mesh_element_set(m, "plate", &n, &idx) == CSUB_OK && n == 4);
  CHECK(csub_mesh_node_set(m, "clamped", &n, &idx) == CSUB_OK && n == 3);
  for (csub_index i = 0; i < n; i++) CHECK(x[3 * idx[i]] == 0);
  CHECK(csub_mesh_element_set(m, "clamped", &n, &idx) == CSUB_ENOTFOUND); /* lines: nodes only */
  CHECK(csub_mesh_node_set(m, "loaded edge", &n, &idx) == CSUB_OK && n == 3);
  for (csub_index i = 0; i < n; i++) CHECK(x[3 * idx[i]] == 2);
  CHECK(csub_mesh_node_set(m, "corner", &n, &idx) == CSUB_OK && n == 1);
  if (n == 1) CHECK(x[3 * idx[0]] == 2 && x[3 * idx[0] + 1] == 2);
  CHECK(csub_mesh_n_node_sets(m) == 4 && csub_mesh_n_element_sets(m) == 1);
  csub_mesh_free(&m);
  /* The same through a model file's spec. */
  csub_mesh_spec spec = {.kind = CSUB_MESH_GMSH};
  snprintf(spec.path, sizeof spec.path, "%s", "tests/mesh/data/plate2x2.msh");
  CHECK_OK(csub_mesh_generate(ctx, &spec, &m));
  CHECK(csub_mesh_n_elements(m) == 4);
  csub_mesh_free(&m);
}

/* Lines become the elements when there are no quadrangles; sparse node tags are fine. */
static void test_line_file(void)
{
  csub_mesh *m = NULL;
  int status = csub_mesh_read_gmsh(ctx, "tests/mesh/data/beam3.msh", &m);
  if (status) printf("read: %s\n", csub_context_last_error(ctx));
  CHECK(status == CSUB_OK && m != NULL);
  if (!m) return;
  CHECK(csub_mesh_element_type(m) == CSUB_ELEMENT_LINE2);
  CHECK(csub_mesh_n_nodes(m) == 4 && csub_mesh_n_elements(m) == 3);
  CHECK_CLOSE(csub_mesh_total_area(m), 3.0, 1e-15, 0); /* total length */
  csub_index n;
  const csub_index *idx;
  CHECK(csub_mesh_element_set(m, "beam", &n, &idx) == CSUB_OK && n == 3);
  CHECK(csub_mesh_node_set(m, "beam", &n, &idx) == CSUB_OK && n == 4);
  CHECK(csub_mesh_node_set(m, "root", &n, &idx) == CSUB_OK && n == 1);
  if (n == 1) CHECK(csub_mesh_coordinates(m)[3 * idx[0]] == 0);
  CHECK_OK(csub_mesh_check(ctx, m, NULL, NULL));
  csub_mesh_free(&m);
}

/* A broken file is refused with CSUB_EINPUT and "file:line: ..." naming the problem. */
static void expect_error(const char *file, int status_want, int line, const char *word)
{
  char path[256], prefix[300];
  snprintf(path, sizeof path, "tests/mesh/data/%s", file);
  csub_mesh *m = (csub_mesh *)path;
  int status = csub_mesh_read_gmsh(ctx, path, &m);
  const char *msg = csub_context_last_error(ctx);
  printf("  %s -> %s\n", file, msg);
  CHECK(status == status_want);
  CHECK(m == NULL);
  if (line > 0) {
    snprintf(prefix, sizeof prefix, "%s:%d: ", path, line);
    CHECK(strncmp(msg, prefix, strlen(prefix)) == 0);
  }
  CHECK(strstr(msg, word) != NULL);
  CHECK(strstr(msg, "expected") != NULL || status_want == CSUB_EIO);
}

int main(void)
{
  CHECK_OK(csub_context_create(&ctx));
  test_good_file();
  test_line_file();
  expect_error("plate2x2_truncated.msh", CSUB_EINPUT, 62, "unexpected end of file");
  expect_error("plate2x2_v22.msh", CSUB_EINPUT, 2, "format 2.2 is not supported");
  expect_error("plate2x2_binary.msh", CSUB_EINPUT, 2, "binary");
  expect_error("plate2x2_badcount.msh", CSUB_EINPUT, 27, "9 nodes in the blocks but 10 announced");
  expect_error("plate2x2_unknown_node.msh", CSUB_EINPUT, 68, "unknown node tag 99");
  expect_error("plate2x2_nonnumeric.msh", CSUB_EINPUT, 45, "non-numeric field 'x'");
  expect_error("plate2x2_triangle.msh", CSUB_EINPUT, 66, "triangles");
  expect_error("no_such_file.msh", CSUB_EIO, 0, "cannot open");
  expect_error("../CMakeLists.txt", CSUB_EINPUT, 1, "not a Gmsh mesh file");
  csub_context_free(&ctx);
  return csub_test_summary("test_mesh_gmsh");
}
