/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mesh quality checks: degenerate, inverted, warped and flipped elements, unused nodes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mesh/mesh_impl.h"
#include "mesh/vec3.h"

void csub_mesh_check_options_default(csub_mesh_check_options *opts)
{
  opts->min_area_ratio = 1e-10;
  opts->max_warp_angle = 30.0 * M_PI / 180.0;
  opts->allow_unused_nodes = 0;
}

/* The first problem found, kept for the one error message. */
typedef struct first_problem {
  csub_index element;
  char text[256];
} first_problem;

static void note(first_problem *first, const csub_mesh *m, csub_index e, const char *what)
{
  if (first->element >= 0) return;
  first->element = e;
  const csub_index *c = m->conn + (size_t)e * m->npe;
  /* the numbers of the mesh file (Gmsh tags, .inp numbers), 0-based for generated meshes */
  if (m->npe == 4)
    snprintf(first->text, sizeof first->text, "element %lld (nodes %lld %lld %lld %lld): %s",
             csub_mesh_element_tag(m, e), csub_mesh_node_tag(m, c[0]), csub_mesh_node_tag(m, c[1]),
             csub_mesh_node_tag(m, c[2]), csub_mesh_node_tag(m, c[3]), what);
  else
    snprintf(first->text, sizeof first->text, "element %lld (nodes %lld %lld): %s",
             csub_mesh_element_tag(m, e), csub_mesh_node_tag(m, c[0]), csub_mesh_node_tag(m, c[1]),
             what);
}

/* Angle between the normals of the two triangles of quad (p0..p3) split along p0-p2. */
static csub_real split_angle(const csub_real *p0, const csub_real *p1, const csub_real *p2,
                             const csub_real *p3)
{
  csub_real a[3], b[3], c[3], na[3], nb[3];
  csub_v3_sub(p1, p0, a);
  csub_v3_sub(p2, p0, b);
  csub_v3_sub(p3, p0, c);
  csub_v3_cross(a, b, na);
  csub_v3_cross(b, c, nb);
  csub_real la = csub_v3_norm(na), lb = csub_v3_norm(nb);
  if (!(la > 0 && lb > 0)) return 0;
  csub_real cosine = csub_v3_dot(na, nb) / (la * lb);
  return acos(fmax(-1.0, fmin(1.0, cosine)));
}

/* Returns 1 if the element is bad (reason noted). */
static int check_quad(const csub_mesh *m, csub_index e, const csub_mesh_check_options *o,
                      csub_mesh_check_report *r, first_problem *first)
{
  const csub_index *c = m->conn + 4 * e;
  const csub_real *p[4];
  for (int k = 0; k < 4; k++) p[k] = m->xyz + 3 * c[k];
  char what[96];
  for (int a = 0; a < 4; a++)
    for (int b = a + 1; b < 4; b++)
      if (c[a] == c[b]) {
        snprintf(what, sizeof what, "repeated node %lld", csub_mesh_node_tag(m, c[a]));
        note(first, m, e, what);
        r->n_degenerate++;
        return 1;
      }
  csub_real d1[3], d2[3], n[3], edge[3], h2 = 0;
  for (int k = 0; k < 4; k++) {
    csub_v3_sub(p[(k + 1) % 4], p[k], edge);
    h2 = fmax(h2, csub_v3_dot(edge, edge));
  }
  csub_v3_sub(p[2], p[0], d1);
  csub_v3_sub(p[3], p[1], d2);
  csub_v3_cross(d1, d2, n);
  csub_real area = 0.5 * csub_v3_norm(n);
  r->min_area = fmin(r->min_area, area);
  r->max_area = fmax(r->max_area, area);
  /* Corner cross products (twice the corner triangles' vector areas). A flat element
   * has all of them ~0; a bow tie has large corners but a zero mean normal n. */
  csub_real corner[4][3], corner_max = 0;
  for (int k = 0; k < 4; k++) {
    csub_real out[3], in[3];
    csub_v3_sub(p[(k + 1) % 4], p[k], out);
    csub_v3_sub(p[(k + 3) % 4], p[k], in);
    csub_v3_cross(out, in, corner[k]);
    corner_max = fmax(corner_max, csub_v3_norm(corner[k]));
  }
  if (!(0.5 * corner_max > o->min_area_ratio * h2)) {
    snprintf(what, sizeof what, "zero area (%g m^2 for a longest edge of %g m)", area, sqrt(h2));
    note(first, m, e, what);
    r->n_degenerate++;
    return 1;
  }
  for (int k = 0; k < 4; k++) { /* every corner must turn like the mean normal */
    const csub_real *ck = corner[k];
    if (!(csub_v3_dot(ck, n) > 0)) {
      snprintf(what, sizeof what,
               "inverted or re-entrant corner at node %lld (bow tie or "
               "non-convex quad)",
               csub_mesh_node_tag(m, c[k]));
      note(first, m, e, what);
      r->n_inverted++;
      return 1;
    }
  }
  csub_real warp = fmax(split_angle(p[0], p[1], p[2], p[3]), split_angle(p[1], p[2], p[3], p[0]));
  r->max_warp_angle = fmax(r->max_warp_angle, warp);
  if (warp > o->max_warp_angle) {
    snprintf(what, sizeof what, "warped by %.1f deg (limit %.1f deg)", warp * 180 / M_PI,
             o->max_warp_angle * 180 / M_PI);
    note(first, m, e, what);
    r->n_warped++;
    return 1;
  }
  return 0;
}

static int check_line(const csub_mesh *m, csub_index e, csub_real min_length,
                      csub_mesh_check_report *r, first_problem *first)
{
  const csub_index *c = m->conn + 2 * e;
  char what[96];
  if (c[0] == c[1]) {
    snprintf(what, sizeof what, "repeated node %lld", csub_mesh_node_tag(m, c[0]));
    note(first, m, e, what);
    r->n_degenerate++;
    return 1;
  }
  csub_real length = csub_mesh_element_area(m, e);
  r->min_area = fmin(r->min_area, length);
  r->max_area = fmax(r->max_area, length);
  if (!(length > min_length)) {
    snprintf(what, sizeof what, "zero length (%g m)", length);
    note(first, m, e, what);
    r->n_degenerate++;
    return 1;
  }
  return 0;
}

/* A directed edge of a quad, for the orientation check. */
typedef struct directed_edge {
  csub_index lo, hi, element;
  int forward; /* 1 if the element runs lo -> hi */
} directed_edge;

static int edge_compare(const void *pa, const void *pb)
{
  const directed_edge *a = pa, *b = pb;
  if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
  return a->element < b->element ? -1 : (a->element > b->element);
}

/* Neighbours sharing an edge must run along it in opposite directions (consistent normals). */
static int check_orientation(csub_context *ctx, const csub_mesh *m, csub_mesh_check_report *r,
                             first_problem *first)
{
  const csub_index ne = 4 * m->n_elements;
  if (ne == 0) return CSUB_OK;
  directed_edge *edges = malloc((size_t)ne * sizeof *edges);
  if (edges == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh check: out of memory");
  for (csub_index e = 0; e < m->n_elements; e++)
    for (int k = 0; k < 4; k++) {
      csub_index a = m->conn[4 * e + k], b = m->conn[4 * e + (k + 1) % 4];
      directed_edge *d = &edges[4 * e + k];
      d->lo = a < b ? a : b;
      d->hi = a < b ? b : a;
      d->forward = a < b;
      d->element = e;
    }
  qsort(edges, (size_t)ne, sizeof *edges, edge_compare);
  for (csub_index i = 0; i + 1 < ne; i++) {
    const directed_edge *a = &edges[i], *b = &edges[i + 1];
    if (a->lo != b->lo || a->hi != b->hi || a->lo == a->hi || a->element == b->element) continue;
    if (a->forward == b->forward) {
      char what[160];
      snprintf(what, sizeof what,
               "normal flipped with respect to element %lld (both run "
               "along edge %lld-%lld in the same direction)",
               csub_mesh_element_tag(m, a->element), csub_mesh_node_tag(m, a->lo),
               csub_mesh_node_tag(m, a->hi));
      note(first, m, b->element, what);
      r->n_flipped++;
    }
  }
  free(edges);
  return CSUB_OK;
}

int csub_mesh_check(csub_context *ctx, const csub_mesh *mesh, const csub_mesh_check_options *opts,
                    csub_mesh_check_report *report)
{
  if (mesh == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "mesh check: NULL mesh");
  csub_mesh_check_options o;
  if (opts)
    o = *opts;
  else
    csub_mesh_check_options_default(&o);
  csub_mesh_check_report r = {.first_bad_element = -1, .min_area = HUGE_VAL};
  first_problem first = {-1, ""};
  unsigned char *used = calloc((size_t)mesh->n_nodes, 1);
  if (used == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "mesh check: out of memory");

  csub_real lo[3], hi[3], diag[3];
  csub_mesh_bounding_box(mesh, lo, hi);
  csub_v3_sub(hi, lo, diag);
  const csub_real min_length = o.min_area_ratio * csub_v3_norm(diag);
  for (csub_index e = 0; e < mesh->n_elements; e++) {
    for (int k = 0; k < mesh->npe; k++) used[mesh->conn[e * mesh->npe + k]] = 1;
    if (mesh->type == CSUB_ELEMENT_QUAD4)
      check_quad(mesh, e, &o, &r, &first);
    else
      check_line(mesh, e, min_length, &r, &first);
  }
  int status = CSUB_OK;
  if (mesh->type == CSUB_ELEMENT_QUAD4) status = check_orientation(ctx, mesh, &r, &first);
  csub_index first_unused = -1;
  for (csub_index v = 0; v < mesh->n_nodes; v++)
    if (!used[v]) {
      if (first_unused < 0) first_unused = v;
      r.n_unused_nodes++;
    }
  free(used);
  if (mesh->n_elements == 0) r.min_area = 0;
  r.first_bad_element = first.element;
  if (report) *report = r;
  if (status != CSUB_OK) return status;
  if (first.element >= 0)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh check: %s (%lld degenerate, %lld inverted, %lld "
                      "warped, %lld flipped elements)",
                      first.text, (long long)r.n_degenerate, (long long)r.n_inverted,
                      (long long)r.n_warped, (long long)r.n_flipped);
  if (r.n_unused_nodes > 0 && !o.allow_unused_nodes)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "mesh check: node %lld is used by no element (%lld "
                      "unused nodes; set allow_unused_nodes to accept them)",
                      csub_mesh_node_tag(mesh, first_unused), (long long)r.n_unused_nodes);
  return CSUB_OK;
}
