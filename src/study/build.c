/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A model file's substructure turned into a finalized finite-element model. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/study.h"
#include "study/study_impl.h"
#include "study/validate.h"

static int node_set(csub_context *ctx, const csub_study_fe *s, const char *name,
                    const csub_model_location *loc, const char *field, csub_index *n,
                    const csub_index **idx)
{
  if (csub_mesh_node_set(s->mesh, name, n, idx) == CSUB_OK && *n > 0) return CSUB_OK;
  char known[512] = "";
  for (int i = 0; i < csub_mesh_n_node_sets(s->mesh); i++) {
    size_t len = strlen(known);
    if (len + 70 > sizeof known) break;
    snprintf(known + len, sizeof known - len, "%s'%s'", i ? ", " : "",
             csub_mesh_node_set_name(s->mesh, i));
  }
  return csub_model_report(ctx, CSUB_EINPUT, loc, field,
                           "node set '%s' is not in the mesh of substructure '%s' "
                           "(expected one of %s)",
                           name, s->model->substructures[s->substructure].name, known);
}

/* Re-report the error just recorded in ctx against a place in the model file. */
static int rereport(csub_context *ctx, int rc, const csub_model_location *loc, const char *field)
{
  char message[1024];
  snprintf(message, sizeof message, "%s", csub_context_last_error(ctx));
  return csub_model_report(ctx, rc, loc, field, "%s", message);
}

/* Is system node j on the symmetry plane with normal `axis` (through the origin)? */
static int on_plane(const csub_model *model, int j, int axis)
{
  const csub_real *x = model->nodes[j].position;
  return fabs(x[axis]) <= 1e-9 * (1 + fabs(x[0]) + fabs(x[1]) + fabs(x[2]));
}

/* A mass or load at a node on a symmetry plane belongs half to the modelled
 * part (model values describe the whole structure): 1/2 per plane. */
static csub_real symmetry_share(const csub_model *model, const csub_model_substructure *sub, int j)
{
  csub_real share = 1;
  for (int i = 0; i < sub->n_bcs; i++)
    if (sub->bcs[i].kind == CSUB_BC_SYMMETRY && on_plane(model, j, sub->bcs[i].normal_axis))
      share *= 0.5;
  return share;
}

static void fill_section(const csub_model *model, const csub_model_substructure *sub,
                         csub_fe_section *sec)
{
  const csub_model_material *mat = &model->materials[sub->material_index];
  memset(sec, 0, sizeof *sec);
  sec->young = mat->young;
  sec->poisson = mat->poisson;
  sec->density = mat->density;
  sec->thickness = sub->thickness;
  sec->area = sub->section.area;
  sec->iy = sub->section.iy;
  sec->iz = sub->section.iz;
  sec->torsion_j = sub->section.torsion_j;
  sec->shear_area_y = sub->section.shear_area_y;
  sec->shear_area_z = sub->section.shear_area_z;
  memcpy(sec->orientation, sub->section.orientation, sizeof sec->orientation);
}

/* Dofs a joint holds still in a static or eigen study. */
static int joint_fixed_dofs(csub_context *ctx, const csub_model_joint *j, unsigned *dofs)
{
  switch (j->kind) {
  case CSUB_JOINT_CLAMP:
  case CSUB_JOINT_PRESCRIBED_ROTATION: /* the hub at rest */
    *dofs = CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX | CSUB_FE_RY | CSUB_FE_RZ;
    return CSUB_OK;
  case CSUB_JOINT_SPHERICAL:
    *dofs = CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ;
    return CSUB_OK;
  case CSUB_JOINT_REVOLUTE:
    for (int a = 0; a < 3; a++) {
      int b = (a + 1) % 3, c = (a + 2) % 3;
      if (fabs(fabs(j->axis[a]) - 1) < 1e-12 && j->axis[b] == 0 && j->axis[c] == 0) {
        *dofs = (CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX | CSUB_FE_RY | CSUB_FE_RZ) &
                ~(unsigned)(CSUB_FE_RX << a);
        return CSUB_OK;
      }
    }
    return csub_model_report(ctx, CSUB_EINPUT, &j->loc, "joints.axis",
                             "a revolute joint in a static or eigen study needs its axis along "
                             "a global axis (expected [1,0,0], [0,1,0] or [0,0,1])");
  }
  return CSUB_EINTERNAL;
}

/* Add load case lc to s; with apply = 0 only check it (the node sets it names exist in
 * this substructure's mesh; a nodal load's node is checked by csub_study_check_loads). */
static int add_load_case(csub_context *ctx, csub_study_fe *s, const csub_model_load_case *lc,
                         int apply)
{
  const csub_model *model = s->model;
  csub_real scale = lc->sign * lc->factor;
  for (int i = 0; i < lc->n_items; i++) {
    const csub_model_load_item *it = &lc->items[i];
    int rc = CSUB_OK;
    if (it->kind == CSUB_LOAD_NODAL && !apply) {
      continue;
    } else if (it->kind == CSUB_LOAD_NODAL) {
      csub_index point = s->node_point[it->node_index];
      if (point < 0)
        return csub_model_report(ctx, CSUB_EINPUT, &it->loc, "loads.node",
                                 "node '%s' is not attached to substructure '%s' (expected a "
                                 "node named by one of its interfaces)",
                                 it->node, model->substructures[s->substructure].name);
      csub_real load[6],
          share = symmetry_share(model, &model->substructures[s->substructure], it->node_index);
      for (int k = 0; k < 3; k++) {
        load[k] = share * scale * it->force[k];
        load[3 + k] = share * scale * it->moment[k];
      }
      rc = csub_fe_add_nodal_load(s->fe, point, load);
    } else if (it->substructure_index != s->substructure) {
      continue;
    } else if (it->kind == CSUB_LOAD_SET_FORCE) {
      csub_index n;
      const csub_index *idx;
      rc = node_set(ctx, s, it->set, &it->loc, "loads.set", &n, &idx);
      if (rc) return rc;
      if (!apply) continue;
      csub_real per_node[6] = {0};
      for (int k = 0; k < 3; k++) per_node[k] = scale * it->force[k] / (csub_real)n;
      rc = csub_fe_add_node_set_load(s->fe, idx, n, per_node);
    } else if (it->kind == CSUB_LOAD_PRESSURE && apply) {
      csub_index ne = csub_mesh_n_elements(s->mesh);
      csub_index *all = malloc((size_t)ne * sizeof *all);
      if (all == NULL) return CSUB_ENOMEM;
      for (csub_index e = 0; e < ne; e++) all[e] = e;
      rc = it->follower ? csub_fe_add_follower_pressure(s->fe, all, ne, scale * it->pressure)
                        : csub_fe_add_pressure(s->fe, all, ne, scale * it->pressure);
      free(all);
    }
    if (rc) return rc;
  }
  return CSUB_OK;
}

int csub_study_fe_build(csub_context *ctx, const csub_model *model, int isub, const char *load_case,
                        csub_study_support support, csub_study_fe **out)
{
  if (out == NULL || model == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (isub < 0 || isub >= model->n_substructures)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "substructure %d does not exist", isub);
  const csub_model_substructure *sub = &model->substructures[isub];
  csub_study_fe *s = calloc(1, sizeof *s);
  if (s == NULL) return CSUB_ENOMEM;
  unsigned char *slave = NULL;
  csub_index *filtered = NULL;
  s->model = model;
  s->substructure = isub;
  int rc = CSUB_ENOMEM;
  s->node_point = malloc((size_t)(model->n_nodes > 0 ? model->n_nodes : 1) * sizeof *s->node_point);
  if (s->node_point == NULL) goto fail;
  for (int i = 0; i < model->n_nodes; i++) s->node_point[i] = -1;

  rc = csub_mesh_generate(ctx, &sub->mesh, &s->mesh);
  if (rc) {
    rereport(ctx, rc, &sub->mesh_loc, "mesh");
    goto fail;
  }
  if ((rc = csub_study_validate_mesh(ctx, sub, s->mesh)) != CSUB_OK) goto fail;
  csub_fe_section sec;
  fill_section(model, sub, &sec);
  const char *kind = sub->element == CSUB_ELEMENT_BEAM_MIXED ? "beam_mixed" : "shell_mixed";
  rc = csub_fe_model_create(ctx, s->mesh, kind, &sec, &s->fe);
  if (rc) {
    rereport(ctx, rc, &sub->loc, "element");
    goto fail;
  }
  if (sub->mass_lumped && (rc = csub_fe_set_mass_kind(s->fe, CSUB_FE_MASS_LUMPED))) goto fail;
  if ((rc = csub_fe_set_factorization(s->fe, model->solver.factorization))) goto fail;

  /* Interfaces first: their nodes become slaves of a reference node. */
  csub_index n_mesh = csub_mesh_n_nodes(s->mesh);
  slave = calloc((size_t)n_mesh, 1);
  filtered = malloc((size_t)n_mesh * sizeof *filtered);
  rc = CSUB_ENOMEM;
  if (slave == NULL || filtered == NULL) goto fail;
  for (int i = 0; i < sub->n_interfaces; i++) {
    const csub_model_interface *itf = &sub->interfaces[i];
    csub_index n, point;
    const csub_index *idx;
    rc = node_set(ctx, s, itf->set, &itf->loc, "interfaces.set", &n, &idx);
    if (rc) goto fail;
    rc = csub_fe_add_rigid_section(s->fe, idx, n, model->nodes[itf->node_index].position, &point);
    if (rc) {
      rereport(ctx, rc, &itf->loc, "interfaces");
      goto fail;
    }
    for (csub_index k = 0; k < n; k++) slave[idx[k]] = 1;
    s->node_point[itf->node_index] = point;
  }
  for (int i = 0; i < sub->n_bcs; i++) {
    const csub_model_bc *bc = &sub->bcs[i];
    csub_index n;
    const csub_index *idx;
    rc = node_set(ctx, s, bc->set, &bc->loc, "boundary.set", &n, &idx);
    if (rc) goto fail;
    if (bc->kind == CSUB_BC_SYMMETRY) {
      /* Slaves of a rigid section obey the plane through their reference node. */
      csub_index m = 0;
      for (csub_index k = 0; k < n; k++)
        if (!slave[idx[k]]) filtered[m++] = idx[k];
      rc = m > 0 ? csub_fe_symmetry_plane(s->fe, filtered, m, bc->normal_axis) : CSUB_OK;
      for (int j = 0; j < model->n_nodes && rc == CSUB_OK; j++)
        if (s->node_point[j] >= 0 && on_plane(model, j, bc->normal_axis))
          rc = csub_fe_symmetry_plane(s->fe, &s->node_point[j], 1, bc->normal_axis);
    } else {
      rc = csub_fe_clamp(s->fe, idx, n, bc->dofs);
    }
    if (rc) {
      rereport(ctx, rc, &bc->loc, "boundary");
      goto fail;
    }
  }
  if (support == CSUB_SUPPORT_JOINTS_FIXED) {
    for (int i = 0; i < model->n_joints; i++) {
      const csub_model_joint *j = &model->joints[i];
      if (j->other_index >= 0) {
        rc = csub_model_report(ctx, CSUB_EINPUT, &j->loc, "joints",
                               "joints between two nodes are not supported by the static and "
                               "eigen studies of this version (expected a joint to ground)");
        goto fail;
      }
      csub_index point = s->node_point[j->node_index];
      if (point < 0) continue; /* a node of another substructure */
      unsigned dofs = 0;
      rc = joint_fixed_dofs(ctx, j, &dofs);
      if (rc) goto fail;
      rc = csub_fe_clamp(s->fe, &point, 1, dofs);
      if (rc) goto fail;
    }
  }
  for (int i = 0; i < model->n_point_masses; i++) {
    const csub_model_point_mass *pm = &model->point_masses[i];
    csub_index point = s->node_point[pm->node_index];
    if (point < 0) continue;
    if (pm->mass == 0 && pm->inertia[0] == 0 && pm->inertia[1] == 0 && pm->inertia[2] == 0)
      continue; /* e.g. --set tip_mass=0 */
    csub_real share = symmetry_share(model, sub, pm->node_index), inertia[3];
    for (int k = 0; k < 3; k++) inertia[k] = share * pm->inertia[k];
    rc = csub_fe_add_point_mass(s->fe, point, share * pm->mass, inertia);
    if (rc) goto fail;
  }
  if (load_case && load_case[0]) {
    const csub_model_load_case *lc = NULL;
    for (int i = 0; i < model->n_load_cases; i++)
      if (strcmp(model->load_cases[i].name, load_case) == 0) lc = &model->load_cases[i];
    if (lc == NULL) {
      rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: load case '%s' is not defined (expected a key of "
                      "`loads:`)",
                      model->path, load_case);
      goto fail;
    }
    rc = add_load_case(ctx, s, lc, 1);
    if (rc) goto fail;
  }
  rc = csub_fe_model_finalize(s->fe);
  if (rc) {
    rereport(ctx, rc, &sub->loc, NULL);
    goto fail;
  }
  if ((rc = csub_study_validate_fe(ctx, s, support)) != CSUB_OK) goto fail;
  free(slave);
  free(filtered);
  *out = s;
  return CSUB_OK;
fail:
  free(slave);
  free(filtered);
  csub_study_fe_free(&s);
  return rc;
}

int csub_study_fe_check_loads(csub_context *ctx, csub_study_fe *s)
{
  const csub_model *model = s->model;
  for (int i = 0; i < model->n_load_cases; i++) {
    int rc = add_load_case(ctx, s, &model->load_cases[i], 0);
    if (rc) return rc;
  }
  return CSUB_OK;
}

void csub_study_fe_free(csub_study_fe **sub)
{
  if (sub == NULL || *sub == NULL) return;
  csub_fe_model_free(&(*sub)->fe);
  csub_mesh_free(&(*sub)->mesh);
  free((*sub)->node_point);
  free(*sub);
  *sub = NULL;
}

void csub_study_rayleigh(const csub_model *m, csub_real *alpha, csub_real *beta)
{
  *alpha = m->solver.damping.given ? m->solver.damping.alpha : m->damping_alpha;
  *beta = m->solver.damping.given ? m->solver.damping.beta : m->damping_beta;
}

void csub_study_dyn_options(const csub_model *m, csub_dyn_options *o)
{
  csub_dyn_options_default(o);
  o->rtol = m->solver.rtol;
  o->atol = m->solver.atol;
  o->atol_velocity = m->solver.atol_velocity;
  o->max_step = m->solver.max_step;
  o->initial_step = m->solver.initial_step;
  o->max_steps = m->solver.max_steps;
  o->linear_solver = (csub_dyn_linsol)m->solver.dyn_linear_solver;
  o->ordering = m->solver.dyn_ordering;
  o->condense = m->solver.dyn_condense;
  if (m->has_gravity) memcpy(o->gravity, m->gravity, sizeof o->gravity);
}
