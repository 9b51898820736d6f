/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Semantic validation of a built substructure: mesh quality, attachment, constraints. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <lapacke.h>

#include "study/validate.h"

static const char *const joint_kind_names[] = {"clamp", "revolute", "spherical",
                                               "prescribed_rotation"};

/* The shell sections of an .inp deck against the model: corosub takes one thickness
 * per substructure, from the model file; a deck that says otherwise is refused rather
 * than silently overridden. A different material name is only noted (the model file
 * defines the material's data). */
static int check_sections(csub_context *ctx, const csub_model_substructure *sub,
                          const csub_mesh *mesh)
{
  for (int i = 0; i < csub_mesh_n_shell_sections(mesh); i++) {
    const char *elset, *material;
    csub_real t;
    long line;
    csub_mesh_shell_section(mesh, i, &elset, &material, &t, &line);
    if (fabs(t - sub->thickness) > 1e-9 * t) {
      char field[CSUB_MODEL_NAME_MAX + 32];
      snprintf(field, sizeof field, "substructures.%s.thickness", sub->name);
      return csub_model_report(ctx, CSUB_EINPUT, &sub->loc, field,
                               "%s:%ld: *SHELL SECTION ELSET=%s has thickness %g m, the model "
                               "%g m (expected the same: one thickness per substructure)",
                               csub_mesh_source(mesh), line, elset, t, sub->thickness);
    }
    if (strcasecmp(material, sub->material) != 0)
      csub_log(ctx, 1,
               "mesh: %s:%ld: *SHELL SECTION MATERIAL=%s; substructure '%s' uses the model's "
               "material '%s'",
               csub_mesh_source(mesh), line, material, sub->name, sub->material);
  }
  return CSUB_OK;
}

int csub_study_validate_mesh(csub_context *ctx, const csub_model_substructure *sub,
                             const csub_mesh *mesh)
{
  csub_mesh_check_report report;
  if (csub_mesh_check(ctx, mesh, NULL, &report) == CSUB_OK) return check_sections(ctx, sub, mesh);
  char message[512], field[CSUB_MODEL_NAME_MAX + 32];
  const char *text = csub_context_last_error(ctx);
  if (strncmp(text, "mesh check: ", 12) == 0) text += 12;
  snprintf(message, sizeof message, "%s", text);
  snprintf(field, sizeof field, "substructures.%s.mesh", sub->name);
  char where[CSUB_MODEL_PATH_MAX + 32] = "";
  if (sub->mesh.kind == CSUB_MESH_GMSH) snprintf(where, sizeof where, " in '%s'", sub->mesh.path);
  return csub_model_report(ctx, CSUB_EINPUT, &sub->mesh_loc, field,
                           "bad %s mesh%s: %s; %s (expected non-degenerate, non-inverted, "
                           "consistently oriented elements and no unused nodes)",
                           csub_mesh_kind_name(sub->mesh.kind), where, message,
                           csub_mesh_source(mesh) ? "element and node numbers are the file's"
                                                  : "elements and nodes count from 0 in the "
                                                    "generator's order");
}

/* ---- system nodes: joints and point masses that reach a substructure ---- */

/* relevant[j] = 1 if system node j is attached by an interface of some
 * substructure, directly or through joints between nodes (fixed point). */
static void relevant_nodes(const csub_model *m, unsigned char *relevant)
{
  memset(relevant, 0, (size_t)(m->n_nodes > 0 ? m->n_nodes : 1));
  for (int i = 0; i < m->n_substructures; i++)
    for (int k = 0; k < m->substructures[i].n_interfaces; k++)
      relevant[m->substructures[i].interfaces[k].node_index] = 1;
  for (int changed = 1; changed;) {
    changed = 0;
    for (int i = 0; i < m->n_joints; i++) {
      const csub_model_joint *j = &m->joints[i];
      if (j->other_index < 0 || relevant[j->node_index] == relevant[j->other_index]) continue;
      relevant[j->node_index] = relevant[j->other_index] = 1;
      changed = 1;
    }
  }
}

/* Rotation dofs (CSUB_FE_RX.. bits) that a joint to ground lets move. */
static unsigned joint_free_rotations(const csub_model_joint *j)
{
  const unsigned all = CSUB_FE_RX | CSUB_FE_RY | CSUB_FE_RZ;
  if (j->kind == CSUB_JOINT_CLAMP) return 0;
  if (j->kind == CSUB_JOINT_SPHERICAL) return all;
  const csub_real *a = j->axis;
  if (j->kind == CSUB_JOINT_PRESCRIBED_ROTATION && j->motion_index >= 0) a = NULL;
  for (int k = 0; k < 3 && a; k++)
    if (fabs(fabs(a[k]) - 1) < 1e-12 && a[(k + 1) % 3] == 0 && a[(k + 2) % 3] == 0)
      return (unsigned)CSUB_FE_RX << k;
  return all; /* an oblique axis moves every global rotation dof */
}

static int check_system(csub_context *ctx, const csub_study_fe *s, unsigned char *relevant,
                        unsigned char *mark)
{
  const csub_model *m = s->model;
  const csub_model_substructure *sub = &m->substructures[s->substructure];
  relevant_nodes(m, relevant);
  char field[2 * CSUB_MODEL_NAME_MAX + 32];
  for (int i = 0; i < m->n_joints; i++) {
    const csub_model_joint *j = &m->joints[i];
    snprintf(field, sizeof field, "joints.%s.node", j->name);
    if (!relevant[j->node_index])
      return csub_model_report(ctx, CSUB_EINPUT, &j->loc, field,
                               "joint '%s' acts on node '%s', which no substructure's interface "
                               "attaches, directly or through other joints (expected a node named "
                               "by an interface)",
                               j->name, j->node);
    if (j->other_index >= 0) continue;
    for (int k = 0; k < i; k++) {
      const csub_model_joint *o = &m->joints[k];
      if (o->other_index < 0 && o->node_index == j->node_index)
        return csub_model_report(ctx, CSUB_EINPUT, &j->loc, field,
                                 "node '%s' is over-constrained: joints '%s' (%s, line %d) and "
                                 "'%s' (%s) both tie it to ground (expected at most one joint to "
                                 "ground per node)",
                                 j->node, o->name, joint_kind_names[o->kind], o->loc.line, j->name,
                                 joint_kind_names[j->kind]);
    }
  }
  for (int i = 0; i < m->n_point_masses; i++) {
    const csub_model_point_mass *pm = &m->point_masses[i];
    snprintf(field, sizeof field, "point_masses.%s.node", pm->name);
    if (!relevant[pm->node_index])
      return csub_model_report(ctx, CSUB_EINPUT, &pm->loc, field,
                               "point mass '%s' sits on node '%s', which no substructure's "
                               "interface attaches: its mass would be lost (expected a node "
                               "named by an interface)",
                               pm->name, pm->node);
  }
  /* A clamp on the cross-section of an interface whose node a joint turns. */
  csub_index nn = csub_mesh_n_nodes(s->mesh);
  for (int b = 0; b < sub->n_bcs; b++) {
    const csub_model_bc *bc = &sub->bcs[b];
    if (bc->kind != CSUB_BC_CLAMP) continue;
    csub_index n;
    const csub_index *idx;
    if (csub_mesh_node_set(s->mesh, bc->set, &n, &idx) != CSUB_OK) continue;
    memset(mark, 0, (size_t)nn);
    for (csub_index k = 0; k < n; k++) mark[idx[k]] = 1;
    for (int f = 0; f < sub->n_interfaces; f++) {
      const csub_model_interface *itf = &sub->interfaces[f];
      csub_index ni;
      const csub_index *ii;
      if (csub_mesh_node_set(s->mesh, itf->set, &ni, &ii) != CSUB_OK) continue;
      int overlap = 0;
      for (csub_index k = 0; k < ni && !overlap; k++) overlap = mark[ii[k]];
      if (!overlap) continue;
      for (int i = 0; i < m->n_joints; i++) {
        const csub_model_joint *j = &m->joints[i];
        if (j->other_index >= 0 || j->node_index != itf->node_index) continue;
        if ((joint_free_rotations(j) & bc->dofs) == 0) continue;
        snprintf(field, sizeof field, "substructures.%s.boundary[%d].set", sub->name, b);
        return csub_model_report(ctx, CSUB_EINPUT, &bc->loc, field,
                                 "over-constrained: the clamp on node set '%s' holds the "
                                 "cross-section of interface '%s', whose node '%s' joint '%s' "
                                 "(%s, line %d) lets turn (expected the clamp elsewhere, or a "
                                 "clamp joint)",
                                 bc->set, itf->name, itf->node, j->name, joint_kind_names[j->kind],
                                 j->loc.line);
      }
    }
  }
  return CSUB_OK;
}

/* ---- parts of the mesh and their rigid-body motions ------------------------ */

static csub_index find(csub_index *parent, csub_index i)
{
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

static void unite(csub_index *parent, csub_index a, csub_index b)
{
  a = find(parent, a);
  b = find(parent, b);
  if (a != b) parent[a < b ? b : a] = a < b ? a : b;
}

static csub_real clean(csub_real x) { return fabs(x) < 1e-9 ? 0.0 : x; }

/* Describe the rigid motion q = (t, w) (u = t + w x X', X' = (X - c)/L) in words. */
static void describe_motion(const csub_real q[6], const csub_real c[3], csub_real L, char *buf,
                            size_t size)
{
  const csub_real *t = q, *w = q + 3;
  csub_real nw = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  csub_real nt = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (nw < 1e-6 * (nw + nt)) {
    snprintf(buf, size, "translation along (%.3g, %.3g, %.3g)", clean(t[0] / nt), clean(t[1] / nt),
             clean(t[2] / nt));
    return;
  }
  csub_real p[3] = {(w[1] * t[2] - w[2] * t[1]) / (nw * nw),
                    (w[2] * t[0] - w[0] * t[2]) / (nw * nw),
                    (w[0] * t[1] - w[1] * t[0]) / (nw * nw)};
  snprintf(buf, size, "rotation about the axis (%.3g, %.3g, %.3g) through (%.4g, %.4g, %.4g) m",
           clean(w[0] / nw), clean(w[1] / nw), clean(w[2] / nw), clean(c[0] + L * p[0]),
           clean(c[1] + L * p[1]), clean(c[2] + L * p[2]));
}

/* Constraint row of eliminated dof d at scaled position x, for q = (t, w). */
static void constraint_row(int d, const csub_real x[3], csub_real r[6])
{
  memset(r, 0, 6 * sizeof *r);
  if (d >= 3) {
    r[d] = 1;
    return;
  }         /* theta = w */
  r[d] = 1; /* u_d = t_d + (w x x)_d */
  int a = (d + 1) % 3, b = (d + 2) % 3;
  r[3 + a] = x[b]; /* (w x x)_d = w_a x_b - w_b x_a */
  r[3 + b] = -x[a];
}

typedef struct parts {
  csub_index n_points, n_parts;
  csub_index *parent; /* union-find over points, then point -> part */
  unsigned char *attached;
  csub_real *lo, *hi; /* bounding box per part */
  csub_real *gram;    /* 36 per part */
} parts;

static int check_parts(csub_context *ctx, const csub_study_fe *s, csub_study_support support,
                       parts *P)
{
  const csub_model_substructure *sub = &s->model->substructures[s->substructure];
  const csub_mesh *mesh = s->mesh;
  csub_index nn = csub_mesh_n_nodes(mesh), ne = csub_mesh_n_elements(mesh);
  int npe = csub_mesh_nodes_per_element(mesh);
  const csub_index *conn = csub_mesh_connectivity(mesh);
  csub_index np = P->n_points;
  for (csub_index i = 0; i < np; i++) P->parent[i] = i;
  for (csub_index e = 0; e < ne; e++)
    for (int k = 1; k < npe; k++) unite(P->parent, conn[e * npe], conn[e * npe + k]);
  for (int f = 0; f < sub->n_interfaces && nn + f < np; f++) {
    csub_index n;
    const csub_index *idx;
    if (csub_mesh_node_set(mesh, sub->interfaces[f].set, &n, &idx) != CSUB_OK) continue;
    for (csub_index k = 0; k < n; k++) unite(P->parent, nn + f, idx[k]);
    csub_index shared = s->node_point[sub->interfaces[f].node_index];
    if (shared >= 0) unite(P->parent, nn + f, shared); /* two sections on one node */
  }
  /* Number the parts 0..n_parts-1 in order of their smallest point (the root
   * of each set is its smallest index): point every index at its root, then
   * relabel in place, -(part + 1) marking an index already done. */
  for (csub_index i = 0; i < np; i++) P->parent[i] = find(P->parent, i);
  csub_index *label = P->parent;
  P->n_parts = 0;
  for (csub_index i = 0; i < np; i++) label[i] = label[i] == i ? -(++P->n_parts) : label[label[i]];
  for (csub_index i = 0; i < np; i++) label[i] = -label[i] - 1;
  memset(P->attached, 0, (size_t)P->n_parts);
  for (int f = 0; f < sub->n_interfaces && nn + f < np; f++) P->attached[label[nn + f]] = 1;
  for (int b = 0; b < sub->n_bcs; b++) {
    csub_index n;
    const csub_index *idx;
    if (csub_mesh_node_set(mesh, sub->bcs[b].set, &n, &idx) != CSUB_OK) continue;
    for (csub_index k = 0; k < n; k++) P->attached[label[idx[k]]] = 1;
  }
  char field[CSUB_MODEL_NAME_MAX + 32];
  if (P->n_parts > 1) {
    for (csub_index e = 0; e < ne; e++) {
      csub_index part = label[conn[e * npe]];
      if (P->attached[part]) continue;
      csub_index count = 0;
      for (csub_index f = 0; f < ne; f++) count += label[conn[f * npe]] == part;
      snprintf(field, sizeof field, "substructures.%s.mesh", sub->name);
      return csub_model_report(ctx, CSUB_EINPUT, &sub->mesh_loc, field,
                               "the mesh of substructure '%s' falls apart into %lld unconnected "
                               "parts; the part of element %lld (%lld elements) is attached to "
                               "no interface and no boundary condition (expected every part "
                               "connected to the rest or held by an interface)",
                               sub->name, (long long)P->n_parts, csub_mesh_element_tag(mesh, e),
                               (long long)count);
    }
  }
  if (support != CSUB_SUPPORT_JOINTS_FIXED) return CSUB_OK;

  /* Rigid-body motions each part keeps once the eliminated dofs are removed. */
  for (csub_index q = 0; q < P->n_parts; q++)
    for (int k = 0; k < 3; k++) P->lo[3 * q + k] = INFINITY, P->hi[3 * q + k] = -INFINITY;
  csub_real X[3];
  for (csub_index i = 0; i < np; i++) {
    csub_fe_point_coords(s->fe, i, X);
    for (int k = 0; k < 3; k++) {
      P->lo[3 * label[i] + k] = fmin(P->lo[3 * label[i] + k], X[k]);
      P->hi[3 * label[i] + k] = fmax(P->hi[3 * label[i] + k], X[k]);
    }
  }
  P->gram = calloc((size_t)P->n_parts * 36, sizeof *P->gram);
  if (P->gram == NULL) return CSUB_ENOMEM;
  for (csub_index i = 0; i < np; i++) {
    csub_index q = label[i];
    csub_real *lo = P->lo + 3 * q, *hi = P->hi + 3 * q, L = 0, x[3], r[6];
    for (int k = 0; k < 3; k++) L = fmax(L, hi[k] - lo[k]);
    if (!(L > 0)) L = 1;
    csub_fe_point_coords(s->fe, i, X);
    for (int k = 0; k < 3; k++) x[k] = (X[k] - 0.5 * (lo[k] + hi[k])) / L;
    for (int d = 0; d < 6; d++) {
      if (csub_fe_dof_index(s->fe, i, d) != CSUB_FE_ELIMINATED) continue;
      constraint_row(d, x, r);
      for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++) P->gram[36 * q + 6 * a + b] += r[a] * r[b];
    }
  }
  for (csub_index q = 0; q < P->n_parts; q++) {
    csub_real g[36], w[6];
    memcpy(g, P->gram + 36 * q, sizeof g);
    if (LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', 6, g, 6, w) != 0) return CSUB_EINTERNAL;
    int n_free = 0;
    for (int k = 0; k < 6; k++) n_free += w[k] <= 1e-10 * fmax(1.0, w[5]);
    if (n_free == 0) continue;
    /* the eigenvector of the smallest eigenvalue, or a pure translation if one is free */
    csub_real motion[6], best = -1;
    for (int a = 0; a < 6; a++) motion[a] = g[6 * a];
    for (int d = 0; d < 3; d++) {
      csub_real share = 0; /* squared norm of e_d's projection on the free motions */
      for (int k = 0; k < n_free; k++) share += g[6 * d + k] * g[6 * d + k];
      if (share > 1 - 1e-9 && share > best) {
        best = share;
        memset(motion, 0, sizeof motion);
        motion[d] = 1;
      }
    }
    csub_real c[3], L = 0;
    for (int k = 0; k < 3; k++) {
      c[k] = 0.5 * (P->lo[3 * q + k] + P->hi[3 * q + k]);
      L = fmax(L, P->hi[3 * q + k] - P->lo[3 * q + k]);
    }
    char text[256];
    describe_motion(motion, c, L > 0 ? L : 1, text, sizeof text);
    snprintf(field, sizeof field, "substructures.%s", sub->name);
    return csub_model_report(ctx, CSUB_EINPUT, &sub->loc, field,
                             "under-constrained for a static or eigen study: %s%s keeps %d free "
                             "rigid-body motion%s, e.g. %s (expected a clamp under `boundary:` or "
                             "an interface on a node with a joint to ground)",
                             P->n_parts > 1 ? "a part of " : "", sub->name, n_free,
                             n_free > 1 ? "s" : "", text);
  }
  return CSUB_OK;
}

int csub_study_validate_fe(csub_context *ctx, const csub_study_fe *s, csub_study_support support)
{
  if (s == NULL || s->mesh == NULL || s->fe == NULL) return CSUB_EINVAL;
  const csub_model *m = s->model;
  int rc;
  csub_index nn = csub_mesh_n_nodes(s->mesh), np = csub_fe_n_points(s->fe);
  parts P = {.n_points = np};
  unsigned char *relevant = malloc((size_t)(m->n_nodes > 0 ? m->n_nodes : 1));
  unsigned char *mark = malloc((size_t)(nn > 0 ? nn : 1));
  P.parent = malloc((size_t)(np > 0 ? np : 1) * sizeof *P.parent);
  P.attached = malloc((size_t)(np > 0 ? np : 1));
  P.lo = malloc((size_t)(np > 0 ? np : 1) * 3 * sizeof *P.lo);
  P.hi = malloc((size_t)(np > 0 ? np : 1) * 3 * sizeof *P.hi);
  rc = CSUB_ENOMEM;
  if (relevant == NULL || mark == NULL || P.parent == NULL || P.attached == NULL || P.lo == NULL ||
      P.hi == NULL)
    goto done;
  rc = check_system(ctx, s, relevant, mark);
  if (rc) goto done;
  rc = check_parts(ctx, s, support, &P); /* allocates P.gram once the parts are counted */
done:
  free(relevant);
  free(mark);
  free(P.parent);
  free(P.attached);
  free(P.lo);
  free(P.hi);
  free(P.gram);
  return rc;
}
