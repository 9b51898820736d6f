/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Abaqus/CalculiX .inp reader: tests/mesh/data/plate6x4.inp (the plate of plate6x4.msh,
 * numbered and ordered differently) read as the same mesh, and the catalogue of decks
 * it refuses (tests/io/bad/inp/), each with its file:line. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/mesh.h"
#include "testlib.h"

static csub_context *ctx;

/* the node of m at (x, y, 0), -1 if none */
static csub_index node_at(const csub_mesh *m, double x, double y)
{
  const csub_real *X = csub_mesh_coordinates(m);
  for (csub_index i = 0; i < csub_mesh_n_nodes(m); i++)
    if (fabs(X[3 * i] - x) < 1e-12 && fabs(X[3 * i + 1] - y) < 1e-12 && X[3 * i + 2] == 0) return i;
  return -1;
}

static void test_plate(void)
{
  csub_mesh *a = NULL, *b = NULL;
  int rc = csub_mesh_read_inp(ctx, "tests/mesh/data/plate6x4.inp", &a);
  if (rc) printf("%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  CHECK_OK(csub_mesh_read_gmsh(ctx, "tests/mesh/data/plate6x4.msh", &b));
  if (!a || !b) return;
  CHECK(csub_mesh_element_type(a) == CSUB_ELEMENT_QUAD4);
  CHECK(csub_mesh_n_nodes(a) == 35 && csub_mesh_n_elements(a) == 24);
  CHECK_OK(csub_mesh_check(ctx, a, NULL, NULL));
  CHECK_CLOSE(csub_mesh_total_area(a), 0.24, 1e-14, 0);
  /* the deck's order (backwards) and numbers: its first node is 1245 at (0.6, 0.4), its
   * first element 548 = .msh element 24 */
  CHECK(csub_mesh_node_tag(a, 0) == 1245 && node_at(a, 0.6, 0.4) == 0);
  CHECK(csub_mesh_element_tag(a, 0) == 548 && csub_mesh_element_tag(a, 23) == 502);
  CHECK(csub_mesh_node_tag(b, 0) == 1 && csub_mesh_element_tag(b, 0) == 5); /* Gmsh's tags */
  CHECK(strcmp(csub_mesh_source(a), "tests/mesh/data/plate6x4.inp") == 0);
  /* every element of the .msh is an element of the deck with the same corners in the
   * same cyclic order (same normal) */
  const csub_index *ca = csub_mesh_connectivity(a), *cb = csub_mesh_connectivity(b);
  const csub_real *xb = csub_mesh_coordinates(b);
  int same = 0;
  for (csub_index e = 0; e < 24; e++) {
    csub_index want[4];
    for (int k = 0; k < 4; k++)
      want[k] = node_at(a, xb[3 * cb[4 * e + k]], xb[3 * cb[4 * e + k] + 1]);
    for (csub_index f = 0; f < 24; f++)
      for (int s = 0; s < 4; s++) {
        int ok = 1;
        for (int k = 0; k < 4; k++) ok &= ca[4 * f + (k + s) % 4] == want[k];
        same += ok;
      }
  }
  CHECK(same == 24);
  /* sets: GENERATE, a node list with a trailing comma, a set named in a set, the element
   * set's nodes as a node set; set names as the deck spells them */
  csub_index n;
  const csub_index *idx;
  CHECK(csub_mesh_node_set(a, "clamped", &n, &idx) == CSUB_OK && n == 5);
  for (csub_index i = 0; i < n; i++) CHECK(csub_mesh_coordinates(a)[3 * idx[i]] == 0);
  CHECK(csub_mesh_node_set(a, "corner", &n, &idx) == CSUB_OK && n == 1 && idx[0] == 0);
  CHECK(csub_mesh_element_set(a, "first_row", &n, &idx) == CSUB_OK && n == 6);
  CHECK(csub_mesh_element_set(a, "both", &n, &idx) == CSUB_OK && n == 7);
  CHECK(csub_mesh_element_set(a, "PLATE", &n, &idx) == CSUB_OK && n == 24);
  CHECK(csub_mesh_node_set(a, "PLATE", &n, &idx) == CSUB_OK && n == 35);
  CHECK(csub_mesh_node_set(a, "first_row", &n, &idx) == CSUB_OK && n == 14);
  CHECK(csub_mesh_node_set(a, "NALL", &n, &idx) == CSUB_OK && n == 35);
  /* the shell section */
  const char *elset, *material;
  csub_real t;
  long line;
  CHECK(csub_mesh_n_shell_sections(a) == 1);
  CHECK_OK(csub_mesh_shell_section(a, 0, &elset, &material, &t, &line));
  CHECK(strcmp(elset, "PLATE") == 0 && strcmp(material, "steel") == 0 && t == 0.01);
  CHECK(line == 81);
  CHECK(csub_mesh_n_shell_sections(b) == 0);
  csub_mesh_free(&a);
  csub_mesh_free(&b);
}

static void expect_error(const char *file, int line, const char *word)
{
  char path[256], prefix[300];
  snprintf(path, sizeof path, "tests/io/bad/inp/%s", file);
  csub_mesh *m = NULL;
  int rc = csub_mesh_read_inp(ctx, path, &m);
  const char *msg = csub_context_last_error(ctx);
  snprintf(prefix, sizeof prefix, "%s:%d: ", path, line);
  int ok = rc == CSUB_EINPUT && m == NULL && strncmp(msg, prefix, strlen(prefix)) == 0 &&
           strstr(msg, word) != NULL && strstr(msg, "expected") != NULL;
  if (!ok) printf("test_mesh_inp: %s: want '%s...%s', got %d '%s'\n", file, prefix, word, rc, msg);
  CHECK(ok);
  csub_mesh_free(&m);
}

int main(void)
{
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  test_plate();
  expect_error("s3.inp", 8, "triangular shells are not supported");
  expect_error("s8r.inp", 8, "element type S8R is not supported");
  expect_error("no_type.inp", 8, "*ELEMENT without TYPE=");
  expect_error("duplicate_node.inp", 8, "node 2 defined twice");
  expect_error("unknown_node.inp", 9, "element 1: node 9 is not defined");
  expect_error("few_nodes.inp", 9, "too few node numbers");
  expect_error("bad_generate.inp", 11, "bad GENERATE line");
  expect_error("unknown_set.inp", 11, "unknown node set 'edge'");
  expect_error("set_node.inp", 11, "node 7 of set 'fix' is not defined");
  expect_error("thickness.inp", 11, "bad shell thickness");
  expect_error("no_material.inp", 10, "*SHELL SECTION without MATERIAL=");
  expect_error("section_elset.inp", 10, "unknown element set 'SKIN'");
  expect_error("nonnumeric.inp", 5, "non-numeric coordinate");
  expect_error("include.inp", 3, "*INCLUDE is not supported");
  expect_error("data_first.inp", 3, "data line before any keyword");
  expect_error("no_elements.inp", 7, "no elements");
  csub_mesh *m = NULL;
  CHECK(csub_mesh_read_inp(ctx, "tests/io/bad/inp/no_such.inp", &m) == CSUB_EIO);
  csub_context_free(&ctx);
  return csub_test_summary("test_mesh_inp");
}
