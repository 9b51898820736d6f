/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Structured generators against geometry: counts, sets, surfaces, exact facet areas, grading, normals. */
#include <math.h>
#include <string.h>

#include "corosub/mesh.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

static csub_mesh *make(csub_mesh_spec spec)
{
  csub_mesh *m = NULL;
  int status = csub_mesh_generate(ctx, &spec, &m);
  if (status != CSUB_OK) printf("generate failed: %s\n", csub_context_last_error(ctx));
  CHECK(status == CSUB_OK && m != NULL);
  return m;
}

static csub_index set_size(const csub_mesh *m, const char *name)
{
  csub_index n = -1;
  const csub_index *idx;
  if (csub_mesh_node_set(m, name, &n, &idx) != CSUB_OK) return -1;
  return n;
}

static const csub_real *node(const csub_mesh *m, csub_index v)
{
  return csub_mesh_coordinates(m) + 3 * v;
}

/* Every node of set `name` satisfies |f(x) - want| <= tol. */
static void check_set_coord(const csub_mesh *m, const char *name, int axis, csub_real want,
                            csub_real tol)
{
  csub_index n;
  const csub_index *idx;
  CHECK(csub_mesh_node_set(m, name, &n, &idx) == CSUB_OK && n > 0);
  csub_real worst = 0;
  for (csub_index i = 0; i < n; i++) worst = fmax(worst, fabs(node(m, idx[i])[axis] - want));
  CHECK_CLOSE(worst, 0, 0, tol);
}

/* Smallest cosine between each quad's normal and the outward direction at its centroid,
 * outward = centroid minus its projection on the axis (axis < 0: from the origin). */
static csub_real min_outward_cosine(const csub_mesh *m, int axis)
{
  csub_real worst = 2;
  for (csub_index e = 0; e < csub_mesh_n_elements(m); e++) {
    csub_real n[3], c[3];
    CHECK_OK(csub_mesh_element_normal(m, e, n));
    csub_mesh_element_centroid(m, e, c);
    if (axis >= 0) c[axis] = 0;
    csub_real len = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    worst = fmin(worst, (n[0] * c[0] + n[1] * c[1] + n[2] * c[2]) / len);
  }
  return worst;
}

static void check_passes(const csub_mesh *m)
{
  csub_mesh_check_report rep;
  int status = csub_mesh_check(ctx, m, NULL, &rep);
  if (status) printf("check: %s\n", csub_context_last_error(ctx));
  CHECK(status == CSUB_OK);
  CHECK(rep.first_bad_element == -1 && rep.n_unused_nodes == 0 && rep.n_flipped == 0);
}

static void test_half_tube(void)
{
  const csub_real R = 0.05, L = 2.0;
  csub_mesh *m = make((csub_mesh_spec){.kind = CSUB_MESH_TUBE,
                                       .radius = R,
                                       .length = L,
                                       .grading = 1,
                                       .n_circ = 20,
                                       .n_axial = 40,
                                       .half = 1});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 861);
  CHECK(csub_mesh_n_elements(m) == 800);
  CHECK(csub_mesh_element_type(m) == CSUB_ELEMENT_QUAD4 && csub_mesh_nodes_per_element(m) == 4);
  CHECK(set_size(m, "root") == 21 && set_size(m, "tip") == 21);
  CHECK(set_size(m, "symmetry") == 82);
  CHECK(set_size(m, "symmetry_a0") == 41 && set_size(m, "symmetry_api") == 41);
  check_set_coord(m, "root", 0, 0, 0);
  check_set_coord(m, "tip", 0, L, 1e-15);
  check_set_coord(m, "symmetry", 2, 0, 0); /* exactly on the plane z = 0 */
  check_set_coord(m, "symmetry_a0", 1, R, 1e-17);
  check_set_coord(m, "symmetry_api", 1, -R, 1e-17);
  csub_real worst = 0, zmin = 1;
  for (csub_index v = 0; v < csub_mesh_n_nodes(m); v++) {
    const csub_real *p = node(m, v);
    worst = fmax(worst, fabs(hypot(p[1], p[2]) - R));
    zmin = fmin(zmin, p[2]);
  }
  CHECK_CLOSE(worst, 0, 0, 1e-15);
  CHECK(zmin >= 0);
  /* Facets are flat rectangles L/n_axial by the chord 2 R sin(pi / (2 n_circ)). */
  CHECK_CLOSE(csub_mesh_total_area(m), 20 * 2 * R * sin(M_PI / 40) * L, 1e-13, 0);
  CHECK(min_outward_cosine(m, 0) > 1 - 1e-12);
  csub_real lo[3], hi[3];
  csub_mesh_bounding_box(m, lo, hi);
  CHECK_CLOSE(lo[0], 0, 0, 0);
  CHECK_CLOSE(hi[0], L, 1e-15, 0);
  CHECK_CLOSE(lo[1], -R, 1e-15, 0);
  CHECK_CLOSE(hi[2], R, 1e-15, 0);
  check_passes(m);
  csub_index n = 7;
  const csub_index *idx = (const csub_index *)m;
  CHECK(csub_mesh_node_set(m, "no such set", &n, &idx) == CSUB_ENOTFOUND && n == 0 && !idx);
  CHECK(csub_mesh_element_set(m, "all", &n, &idx) == CSUB_OK && n == 800);
  csub_mesh_free(&m);
  CHECK(m == NULL);
  csub_mesh_free(&m); /* accepts a cleared pointer */
  csub_mesh_free(NULL);
}

static csub_real full_tube_area_error(int n_circ)
{
  const csub_real R = 0.05, L = 2.0;
  csub_mesh *m = make((csub_mesh_spec){
      .kind = CSUB_MESH_TUBE, .radius = R, .length = L, .n_circ = n_circ, .n_axial = 10});
  if (!m) return NAN;
  csub_real a = csub_mesh_total_area(m);
  CHECK_CLOSE(a, n_circ * 2 * R * sin(M_PI / n_circ) * L, 1e-13, 0);
  csub_mesh_free(&m);
  return 2 * M_PI * R * L - a;
}

static void test_full_tube(void)
{
  const csub_real R = 0.05;
  csub_mesh *m = make((csub_mesh_spec){
      .kind = CSUB_MESH_TUBE, .radius = R, .length = 2, .n_circ = 48, .n_axial = 10});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 48 * 11);
  CHECK(csub_mesh_n_elements(m) == 480);
  CHECK(set_size(m, "root") == 48 && set_size(m, "tip") == 48);
  CHECK(set_size(m, "symmetry") == -1);
  /* No duplicate node where the circumference closes: the closest pair in a ring is one chord. */
  csub_real dmin = 1;
  for (int a = 0; a < 48; a++)
    for (int b = a + 1; b < 48; b++) {
      const csub_real *p = node(m, a), *q = node(m, b);
      dmin = fmin(dmin, hypot(p[1] - q[1], p[2] - q[2]));
    }
  CHECK_CLOSE(dmin, 2 * R * sin(M_PI / 48), 1e-12, 0);
  const csub_index *c = csub_mesh_connectivity(m) + 4 * 47; /* last element of band 0 */
  CHECK(c[0] == 47 && c[1] == 0 && c[2] == 48 && c[3] == 95);
  CHECK(min_outward_cosine(m, 0) > 1 - 1e-12);
  check_passes(m);
  csub_mesh_free(&m);
  /* Area converges to 2 pi R L at second order: 1 - sin(x)/x ~ x^2/6. */
  csub_real e1 = full_tube_area_error(24), e2 = full_tube_area_error(48),
            e3 = full_tube_area_error(96);
  CHECK(e1 > e2 && e2 > e3 && e3 > 0);
  CHECK_CLOSE(e1 / e2, 4.0, 0.01, 0);
  CHECK_CLOSE(e2 / e3, 4.0, 0.003, 0);
  CHECK_CLOSE(e3 / (2 * M_PI * 0.05 * 2), pow(M_PI / 96, 2) / 6, 0.01, 0);
}

static void test_grading(void)
{
  const int na = 40;
  const csub_real L = 2;
  for (int pass = 0; pass < 2; pass++) {
    const csub_real g = pass ? 4.0 : 1.0;
    csub_mesh *m = make((csub_mesh_spec){.kind = CSUB_MESH_TUBE,
                                         .radius = 0.05,
                                         .length = L,
                                         .grading = g,
                                         .n_circ = 6,
                                         .n_axial = na,
                                         .half = 1});
    if (!m) return;
    const csub_index ring = 7;
    csub_real h_first = node(m, ring)[0] - node(m, 0)[0];
    csub_real h_last = node(m, na * ring)[0] - node(m, (na - 1) * ring)[0];
    CHECK_CLOSE(h_last / h_first, g, 1e-10, 0);
    /* A geometric series: every ratio of neighbours equals g^(1/(n-1)). */
    csub_real q = pow(g, 1.0 / (na - 1)), worst = 0;
    for (int j = 1; j < na; j++) {
      csub_real h0 = node(m, j * ring)[0] - node(m, (j - 1) * ring)[0];
      csub_real h1 = node(m, (j + 1) * ring)[0] - node(m, j * ring)[0];
      worst = fmax(worst, fabs(h1 / h0 - q));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-9);
    /* h_0 from the sum of the series. */
    csub_real h0 = g == 1 ? L / na : L * (q - 1) / (pow(q, na) - 1);
    CHECK_CLOSE(h_first, h0, 1e-10, 0);
    CHECK_CLOSE(node(m, na * ring)[0], L, 0, 0);
    csub_mesh_free(&m);
  }
}

static void test_plate_and_strip(void)
{
  csub_mesh *m =
      make((csub_mesh_spec){.kind = CSUB_MESH_PLATE, .length = 2, .width = 1, .n1 = 4, .n2 = 3});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 20 && csub_mesh_n_elements(m) == 12);
  CHECK(set_size(m, "x0") == 4 && set_size(m, "x1") == 4);
  CHECK(set_size(m, "y0") == 5 && set_size(m, "y1") == 5);
  check_set_coord(m, "x0", 0, 0, 0);
  check_set_coord(m, "x1", 0, 2, 0);
  check_set_coord(m, "y0", 1, 0, 0);
  check_set_coord(m, "y1", 1, 1, 0);
  const char *corner[4] = {"x0y0", "x1y0", "x0y1", "x1y1"};
  for (int k = 0; k < 4; k++) {
    CHECK(set_size(m, corner[k]) == 1);
    check_set_coord(m, corner[k], 0, (k & 1) ? 2 : 0, 0);
    check_set_coord(m, corner[k], 1, (k & 2) ? 1 : 0, 0);
  }
  CHECK_CLOSE(csub_mesh_total_area(m), 2.0, 1e-15, 0);
  CHECK_CLOSE(csub_mesh_element_area(m, 5), 2.0 / 12, 1e-14, 0);
  csub_real n[3];
  CHECK_OK(csub_mesh_element_normal(m, 0, n));
  CHECK_CLOSE(n[2], 1, 0, 1e-15);
  check_passes(m);
  csub_mesh_free(&m);

  m = make((csub_mesh_spec){.kind = CSUB_MESH_STRIP, .length = 10, .width = 1, .n1 = 16});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 34 && csub_mesh_n_elements(m) == 16);
  CHECK(set_size(m, "x0") == 2 && set_size(m, "x1") == 2);
  CHECK_CLOSE(csub_mesh_total_area(m), 10.0, 1e-14, 0);
  csub_mesh_free(&m);
}

static void test_panel(void)
{
  const csub_real R = 25, L = 50, th = 80 * M_PI / 180;
  csub_mesh *m = make((csub_mesh_spec){
      .kind = CSUB_MESH_PANEL, .radius = R, .length = L, .angle = th, .n_circ = 8, .n_axial = 6});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 9 * 7 && csub_mesh_n_elements(m) == 48);
  csub_real worst = 0, pmax = 0;
  for (csub_index v = 0; v < csub_mesh_n_nodes(m); v++) {
    const csub_real *p = node(m, v);
    worst = fmax(worst, fabs(hypot(p[1], p[2]) - R));
    pmax = fmax(pmax, fabs(atan2(p[1], p[2])));
    CHECK(p[0] >= 0 && p[0] <= L && p[2] > 0);
  }
  CHECK_CLOSE(worst, 0, 0, 1e-13);
  CHECK_CLOSE(pmax, th / 2, 1e-14, 0);
  CHECK(set_size(m, "x0") == 9 && set_size(m, "x1") == 9);
  CHECK(set_size(m, "edge0") == 7 && set_size(m, "edge1") == 7);
  CHECK(set_size(m, "crown") == 7 && set_size(m, "midspan") == 9);
  check_set_coord(m, "x1", 0, L, 0);
  check_set_coord(m, "crown", 1, 0, 0);
  check_set_coord(m, "crown", 2, R, 0);
  check_set_coord(m, "edge0", 1, -R * sin(th / 2), 1e-13);
  check_set_coord(m, "edge1", 1, R * sin(th / 2), 1e-13);
  check_set_coord(m, "edge1", 2, R * cos(th / 2), 1e-13);
  check_set_coord(m, "midspan", 0, L / 2, 1e-14);
  check_set_coord(m, "edge1_mid", 0, L / 2, 1e-14);
  check_set_coord(m, "edge1_mid", 2, R * cos(th / 2), 1e-13);
  check_set_coord(m, "crown_mid", 2, R, 0);
  CHECK_CLOSE(csub_mesh_total_area(m), L * 8 * 2 * R * sin(th / 16), 1e-13, 0);
  CHECK(min_outward_cosine(m, 0) > 1 - 1e-12);
  check_passes(m);
  csub_mesh_free(&m);

  /* Quarter model: x in [0, L/2], p in [0, th/2]; the symmetry lines are edges. */
  m = make((csub_mesh_spec){.kind = CSUB_MESH_PANEL,
                            .radius = R,
                            .length = L,
                            .angle = th,
                            .n_circ = 5,
                            .n_axial = 3,
                            .quarter = 1});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 24 && csub_mesh_n_elements(m) == 15);
  CHECK(set_size(m, "x1") == -1 && set_size(m, "edge0") == -1);
  CHECK(set_size(m, "crown") == 4 && set_size(m, "midspan") == 6 && set_size(m, "x0") == 6);
  CHECK(set_size(m, "edge1_mid") == 1 && set_size(m, "crown_mid") == 1);
  check_set_coord(m, "midspan", 0, L / 2, 0);
  check_set_coord(m, "crown", 1, 0, 0);
  check_set_coord(m, "edge1_mid", 1, R * sin(th / 2), 1e-13);
  CHECK_CLOSE(csub_mesh_total_area(m), L / 2 * 5 * 2 * R * sin(th / 20), 1e-13, 0);
  CHECK(min_outward_cosine(m, 0) > 1 - 1e-12);
  check_passes(m);
  csub_mesh_free(&m);
}

static csub_real hemisphere_area_error(int n)
{
  const csub_real R = 10, hole = 18 * M_PI / 180;
  csub_mesh *m = make((csub_mesh_spec){
      .kind = CSUB_MESH_HEMISPHERE, .radius = R, .hole_angle = hole, .n1 = n, .n2 = n});
  if (!m) return NAN;
  csub_real exact = 0.5 * M_PI * R * R * cos(hole); /* quarter of the zone 2 pi R^2 cos(hole) */
  csub_real e = exact - csub_mesh_total_area(m);
  csub_mesh_free(&m);
  return e;
}

static void test_hemisphere(void)
{
  const csub_real R = 10, hole = 18 * M_PI / 180;
  csub_mesh *m = make((csub_mesh_spec){
      .kind = CSUB_MESH_HEMISPHERE, .radius = R, .hole_angle = hole, .n1 = 8, .n2 = 8});
  if (!m) return;
  CHECK(csub_mesh_n_nodes(m) == 81 && csub_mesh_n_elements(m) == 64);
  csub_real worst = 0;
  for (csub_index v = 0; v < csub_mesh_n_nodes(m); v++) {
    const csub_real *p = node(m, v);
    worst = fmax(worst, fabs(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - R));
    CHECK(p[0] >= 0 && p[1] >= 0 && p[2] >= 0 && p[2] <= R * cos(hole) * (1 + 1e-14));
  }
  CHECK_CLOSE(worst, 0, 0, 1e-13);
  CHECK(set_size(m, "equator") == 9 && set_size(m, "hole") == 9);
  CHECK(set_size(m, "sym_xz") == 9 && set_size(m, "sym_yz") == 9);
  check_set_coord(m, "equator", 2, 0, 0);
  check_set_coord(m, "hole", 2, R * cos(hole), 1e-13);
  check_set_coord(m, "sym_xz", 1, 0, 0);
  check_set_coord(m, "sym_yz", 0, 0, 0);
  check_set_coord(m, "equator_x", 0, R, 0);
  check_set_coord(m, "equator_y", 1, R, 1e-14);
  CHECK(min_outward_cosine(m, -1) > 0.99);
  check_passes(m);
  csub_mesh_free(&m);
  csub_real e1 = hemisphere_area_error(8), e2 = hemisphere_area_error(16),
            e3 = hemisphere_area_error(32);
  CHECK(e1 > e2 && e2 > e3 && e3 > 0);
  CHECK_CLOSE(e1 / e2, 4.0, 0.03, 0);
  CHECK_CLOSE(e2 / e3, 4.0, 0.01, 0);
}

static void test_line(void)
{
  csub_mesh *m = make((csub_mesh_spec){.kind = CSUB_MESH_LINE, .length = 3, .n_axial = 10});
  if (!m) return;
  CHECK(csub_mesh_element_type(m) == CSUB_ELEMENT_LINE2 && csub_mesh_nodes_per_element(m) == 2);
  CHECK(csub_mesh_n_nodes(m) == 11 && csub_mesh_n_elements(m) == 10);
  CHECK(set_size(m, "x0") == 1 && set_size(m, "x1") == 1);
  check_set_coord(m, "x1", 0, 3, 0);
  CHECK_CLOSE(csub_mesh_total_area(m), 3, 1e-15, 0);
  check_passes(m);
  csub_mesh_free(&m);
  m = make((csub_mesh_spec){.kind = CSUB_MESH_LINE, .length = 1, .n1 = 4}); /* n1 alias */
  if (!m) return;
  CHECK(csub_mesh_n_elements(m) == 4);
  csub_mesh_free(&m);
}

static void expect_refused(csub_mesh_spec spec, const char *word)
{
  csub_mesh *m = (csub_mesh *)&spec; /* must be cleared */
  int status = csub_mesh_generate(ctx, &spec, &m);
  CHECK(status == CSUB_EINPUT);
  CHECK(m == NULL);
  const char *msg = csub_context_last_error(ctx);
  if (!strstr(msg, word)) printf("message '%s' lacks '%s'\n", msg, word);
  CHECK(strstr(msg, word) != NULL);
}

static void test_validation(void)
{
  const csub_mesh_spec tube = {
      .kind = CSUB_MESH_TUBE, .radius = 0.05, .length = 2, .n_circ = 20, .n_axial = 40, .half = 1};
  csub_mesh_spec s = tube;
  s.radius = 0;
  expect_refused(s, "radius = 0");
  s = tube;
  s.length = -1;
  expect_refused(s, "length = -1");
  s = tube;
  s.n_circ = 0;
  expect_refused(s, "n_circ = 0");
  s = tube;
  s.n_axial = -3;
  expect_refused(s, "n_axial = -3");
  s = tube;
  s.grading = -2;
  expect_refused(s, "grading");
  s = tube;
  s.radius = NAN;
  expect_refused(s, "radius");
  expect_refused(
      (csub_mesh_spec){.kind = CSUB_MESH_PLATE, .length = 1, .width = 1, .n1 = 0, .n2 = 2},
      "n1 = 0");
  expect_refused(
      (csub_mesh_spec){.kind = CSUB_MESH_PLATE, .length = 1, .width = 0, .n1 = 2, .n2 = 2},
      "width");
  expect_refused((csub_mesh_spec){.kind = CSUB_MESH_PANEL,
                                  .radius = 25,
                                  .length = 50,
                                  .angle = 7,
                                  .n_circ = 4,
                                  .n_axial = 4},
                 "angle");
  expect_refused((csub_mesh_spec){.kind = CSUB_MESH_PANEL,
                                  .radius = 25,
                                  .length = 50,
                                  .angle = 0,
                                  .n_circ = 4,
                                  .n_axial = 4},
                 "angle = 0");
  expect_refused(
      (csub_mesh_spec){
          .kind = CSUB_MESH_HEMISPHERE, .radius = 10, .hole_angle = 2.0, .n1 = 4, .n2 = 4},
      "hole_angle");
  expect_refused(
      (csub_mesh_spec){
          .kind = CSUB_MESH_HEMISPHERE, .radius = 10, .hole_angle = 0, .n1 = 4, .n2 = 4},
      "hole_angle = 0");
  expect_refused((csub_mesh_spec){.kind = CSUB_MESH_LINE, .length = 1}, "n_axial = 0");
  expect_refused((csub_mesh_spec){.kind = (csub_mesh_kind)99}, "unknown kind");
  expect_refused((csub_mesh_spec){.kind = CSUB_MESH_GMSH}, "path");
  CHECK(strcmp(csub_mesh_kind_name(CSUB_MESH_HEMISPHERE), "hemisphere") == 0);
}

int main(void)
{
  CHECK_OK(csub_context_create(&ctx));
  test_half_tube();
  test_full_tube();
  test_grading();
  test_plate_and_strip();
  test_panel();
  test_hemisphere();
  test_line();
  test_validation();
  csub_context_free(&ctx);
  return csub_test_summary("test_mesh_generate");
}
