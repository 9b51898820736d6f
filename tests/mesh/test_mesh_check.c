/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mesh checks on hand-made bad meshes; warp angle against its closed form; set bookkeeping. */
#include <math.h>
#include <string.h>

#include "corosub/mesh.h"
#include "testlib.h"

static csub_context *ctx;

/* Two unit squares side by side: nodes 0..5, element 1 given by `second` (4 indices). */
static csub_real xyz[7 * 3] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0, 5, 5, 0};

static int check_pair(const csub_index second[4], csub_index n_nodes,
                      const csub_mesh_check_options *opts, csub_mesh_check_report *rep)
{
  csub_index conn[8] = {0, 1, 4, 3, second[0], second[1], second[2], second[3]};
  csub_mesh *m = NULL;
  CHECK_OK(csub_mesh_create(ctx, CSUB_ELEMENT_QUAD4, n_nodes, xyz, 2, conn, &m));
  int status = csub_mesh_check(ctx, m, opts, rep);
  csub_mesh_free(&m);
  return status;
}

static void expect_bad(const csub_index second[4], const char *word)
{
  csub_mesh_check_report rep;
  int status = check_pair(second, 6, NULL, &rep);
  const char *msg = csub_context_last_error(ctx);
  printf("  %s\n", msg);
  CHECK(status == CSUB_EINPUT);
  CHECK(rep.first_bad_element == 1);
  CHECK(strstr(msg, "element 1 (nodes") != NULL);
  char reason[96];
  snprintf(reason, sizeof reason, "): %s", word); /* the reason right after the node list */
  CHECK(strstr(msg, reason) != NULL);
}

static void test_quads(void)
{
  csub_mesh_check_report rep;
  CHECK_OK(check_pair((csub_index[]){1, 2, 5, 4}, 6, NULL, &rep));
  CHECK(rep.first_bad_element == -1 && rep.n_flipped == 0);
  CHECK_CLOSE(rep.min_area, 1, 1e-15, 0);
  CHECK_CLOSE(rep.max_warp_angle, 0, 0, 1e-15);
  expect_bad((csub_index[]){1, 2, 2, 4}, "repeated node 2");
  expect_bad((csub_index[]){1, 2, 5, 2}, "repeated node 2");
  expect_bad((csub_index[]){1, 2, 5, 1}, "repeated node 1");
  expect_bad((csub_index[]){1, 2, 4, 5}, "inverted or re-entrant corner"); /* bow tie */
  expect_bad((csub_index[]){1, 4, 5, 2},
             "normal flipped"); /* clockwise next to a counter-clockwise */
  CHECK(check_pair((csub_index[]){1, 4, 5, 2}, 6, NULL, &rep) == CSUB_EINPUT && rep.n_flipped == 1);
  /* Unused node 6. */
  CHECK(check_pair((csub_index[]){1, 2, 5, 4}, 7, NULL, &rep) == CSUB_EINPUT);
  CHECK(strstr(csub_context_last_error(ctx), "node 6 is used by no element") != NULL);
  CHECK(rep.n_unused_nodes == 1);
  csub_mesh_check_options o;
  csub_mesh_check_options_default(&o);
  o.allow_unused_nodes = 1;
  CHECK_OK(check_pair((csub_index[]){1, 2, 5, 4}, 7, &o, &rep));
}

/* A single quad from four points. */
static int check_one(const csub_real p[12], csub_mesh_check_report *rep)
{
  const csub_index conn[4] = {0, 1, 2, 3};
  csub_mesh *m = NULL;
  CHECK_OK(csub_mesh_create(ctx, CSUB_ELEMENT_QUAD4, 4, p, 1, conn, &m));
  int status = csub_mesh_check(ctx, m, NULL, rep);
  csub_mesh_free(&m);
  return status;
}

static void test_shapes(void)
{
  csub_mesh_check_report rep;
  /* Re-entrant "dart": node 2 pulled inside the triangle of the others. */
  CHECK(check_one((csub_real[]){0, 0, 0, 2, 0, 0, 0.5, 0.5, 0, 0, 2, 0}, &rep) == CSUB_EINPUT);
  CHECK(rep.n_inverted == 1 && strstr(csub_context_last_error(ctx), "node 2") != NULL);
  /* Collinear nodes: zero area. */
  CHECK(check_one((csub_real[]){0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0}, &rep) == CSUB_EINPUT);
  CHECK(rep.n_degenerate == 1 && strstr(csub_context_last_error(ctx), "): zero area") != NULL);
  /* Unit square with node 2 lifted by h: the split along 0-2 has normals (0,-h,1) and
   * (-h,0,1), so the warp angle is acos(1/(1+h^2)); along 1-3 it is smaller. */
  const csub_real h = 0.1;
  CHECK_OK(check_one((csub_real[]){0, 0, 0, 1, 0, 0, 1, 1, h, 0, 1, 0}, &rep));
  CHECK_CLOSE(rep.max_warp_angle, acos(1 / (1 + h * h)), 1e-12, 0);
  CHECK(check_one((csub_real[]){0, 0, 0, 1, 0, 0, 1, 1, 1.0, 0, 1, 0}, &rep) == CSUB_EINPUT);
  CHECK(rep.n_warped == 1 && strstr(csub_context_last_error(ctx), "warped by 60.0 deg") != NULL);
}

static void test_lines_and_create(void)
{
  csub_mesh *m = NULL;
  const csub_real p[9] = {0, 0, 0, 1, 0, 0, 1, 0, 0};
  CHECK_OK(csub_mesh_create(ctx, CSUB_ELEMENT_LINE2, 3, p, 2, (csub_index[]){0, 1, 1, 2}, &m));
  csub_mesh_check_report rep;
  CHECK(csub_mesh_check(ctx, m, NULL, &rep) == CSUB_EINPUT);
  CHECK(rep.n_degenerate == 1 && rep.first_bad_element == 1);
  CHECK(strstr(csub_context_last_error(ctx), "element 1 (nodes 1 2): zero length") != NULL);
  csub_mesh_free(&m);

  m = (csub_mesh *)ctx;
  CHECK(csub_mesh_create(ctx, CSUB_ELEMENT_LINE2, 3, p, 1, (csub_index[]){0, 3}, &m) ==
        CSUB_EINPUT);
  CHECK(m == NULL && strstr(csub_context_last_error(ctx), "element 0 refers to node 3") != NULL);
  const csub_real bad[3] = {0, NAN, 0};
  CHECK(csub_mesh_create(ctx, CSUB_ELEMENT_LINE2, 1, bad, 0, NULL, &m) == CSUB_EINPUT);
  CHECK(csub_mesh_create(ctx, CSUB_ELEMENT_QUAD4, 0, p, 0, NULL, &m) == CSUB_EINVAL);

  /* Sets: duplicates dropped, names unique, bad index refused without changing the mesh. */
  CHECK_OK(csub_mesh_create(ctx, CSUB_ELEMENT_LINE2, 3, p, 1, (csub_index[]){0, 1}, &m));
  CHECK_OK(csub_mesh_add_node_set(ctx, m, "ends", 4, (csub_index[]){0, 2, 0, 2}));
  csub_index n;
  const csub_index *idx;
  CHECK(csub_mesh_node_set(m, "ends", &n, &idx) == CSUB_OK && n == 2 && idx[0] == 0 && idx[1] == 2);
  CHECK(csub_mesh_add_node_set(ctx, m, "ends", 1, (csub_index[]){1}) == CSUB_EINVAL);
  CHECK(csub_mesh_add_node_set(ctx, m, "far", 1, (csub_index[]){3}) == CSUB_EINPUT);
  CHECK(csub_mesh_add_element_set(ctx, m, "e", 1, (csub_index[]){1}) == CSUB_EINPUT);
  CHECK(csub_mesh_n_node_sets(m) == 1 && csub_mesh_n_element_sets(m) == 0);
  CHECK(strcmp(csub_mesh_node_set_name(m, 0), "ends") == 0 && !csub_mesh_node_set_name(m, 1));
  /* Unused node 2 (only in a set). */
  CHECK(csub_mesh_check(ctx, m, NULL, &rep) == CSUB_EINPUT && rep.n_unused_nodes == 1);
  csub_mesh_free(&m);
}

int main(void)
{
  CHECK_OK(csub_context_create(&ctx));
  test_quads();
  test_shapes();
  test_lines_and_create();
  csub_context_free(&ctx);
  return csub_test_summary("test_mesh_check");
}
