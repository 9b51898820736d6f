/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reads materials, system nodes, point masses, gravity and damping. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/reader.h"

/* A named block: a mapping name -> entity, or absent. */
static int named_block(mreader *r, const ynode *root, const char *key, const ynode **out)
{
  *out = ymap_get(root, key);
  if (*out == NULL) return CSUB_OK;
  return sch_is_map(r, *out, key);
}

int read_materials(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"young", "poisson", "density"};
  const ynode *blk;
  int st = named_block(r, root, "materials", &blk);
  if (st || blk == NULL || blk->n == 0) return st;
  csub_model *m = r->m;
  m->materials = calloc(blk->n, sizeof *m->materials);
  if (m->materials == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_material *mat = &m->materials[i];
    char path[512];
    sch_field(path, sizeof path, "materials", e->key);
    if ((st = sch_name(r, e, "materials", mat->name))) return st;
    mat->loc = e->key_loc;
    m->n_materials = (int)i + 1;
    const ynode *v = e->val;
    if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
    if ((st = sch_real(r, v, path, "young", 1, 0, &mat->young))) return st;
    if ((st = sch_real(r, v, path, "poisson", 1, 0, &mat->poisson))) return st;
    if ((st = sch_real(r, v, path, "density", 1, 0, &mat->density))) return st;
    if ((st = sch_require(r, v, path, "young", mat->young > 0,
                          "must be > 0, got %g (expected Young's modulus in Pa)", mat->young)))
      return st;
    if ((st =
             sch_require(r, v, path, "poisson", mat->poisson > -1 && mat->poisson < 0.5,
                         "must lie in (-1, 0.5), got %g (expected Poisson's ratio)", mat->poisson)))
      return st;
    if ((st = sch_require(r, v, path, "density", mat->density >= 0,
                          "must be >= 0, got %g (expected a density in kg/m^3)", mat->density)))
      return st;
  }
  return CSUB_OK;
}

int read_nodes(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"position"};
  const ynode *blk;
  int st = named_block(r, root, "nodes", &blk);
  if (st || blk == NULL || blk->n == 0) return st;
  csub_model *m = r->m;
  m->nodes = calloc(blk->n, sizeof *m->nodes);
  if (m->nodes == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_node *nd = &m->nodes[i];
    char path[512];
    sch_field(path, sizeof path, "nodes", e->key);
    if ((st = sch_name(r, e, "nodes", nd->name))) return st;
    nd->loc = e->key_loc;
    m->n_nodes = (int)i + 1;
    if ((st = sch_keys(r, e->val, path, keys, SCH_N(keys)))) return st;
    if ((st = sch_vec3(r, e->val, path, "position", 1, NULL, nd->position))) return st;
  }
  return CSUB_OK;
}

int read_point_masses(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"node", "mass", "inertia"};
  const ynode *blk;
  int st = named_block(r, root, "point_masses", &blk);
  if (st || blk == NULL || blk->n == 0) return st;
  csub_model *m = r->m;
  m->point_masses = calloc(blk->n, sizeof *m->point_masses);
  if (m->point_masses == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_point_mass *pm = &m->point_masses[i];
    char path[512];
    sch_field(path, sizeof path, "point_masses", e->key);
    if ((st = sch_name(r, e, "point_masses", pm->name))) return st;
    pm->loc = e->key_loc;
    m->n_point_masses = (int)i + 1;
    const ynode *v = e->val;
    if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
    if ((st = sch_str(r, v, path, "node", 1, NULL, pm->node, sizeof pm->node))) return st;
    if ((st = sch_ref(r, v, path, "node", "node", m->nodes, m->n_nodes, sizeof *m->nodes, pm->node,
                      &pm->node_index)))
      return st;
    if ((st = sch_real(r, v, path, "mass", 1, 0, &pm->mass))) return st;
    if ((st = sch_require(r, v, path, "mass", pm->mass >= 0,
                          "must be >= 0, got %g (expected a mass in kg)", pm->mass)))
      return st;
    if ((st = sch_vec3(r, v, path, "inertia", 0, NULL, pm->inertia))) return st;
    for (int k = 0; k < 3; k++)
      if ((st = sch_require(r, v, path, "inertia", pm->inertia[k] >= 0,
                            "must be >= 0 (expected principal inertias in kg m^2)")))
        return st;
  }
  return CSUB_OK;
}

int read_environment(mreader *r, const ynode *root)
{
  static const char *const dkeys[] = {"alpha", "beta"};
  csub_model *m = r->m;
  int st;
  if (ymap_get(root, "gravity")) {
    m->has_gravity = 1;
    if ((st = sch_vec3(r, root, "", "gravity", 1, NULL, m->gravity))) return st;
  }
  const ynode *d = ymap_get(root, "damping");
  if (d) {
    if ((st = sch_keys(r, d, "damping", dkeys, SCH_N(dkeys)))) return st;
    if ((st = sch_real(r, d, "damping", "alpha", 0, 0, &m->damping_alpha))) return st;
    if ((st = sch_real(r, d, "damping", "beta", 0, 0, &m->damping_beta))) return st;
    if ((st = sch_require(r, d, "damping", "alpha", m->damping_alpha >= 0,
                          "must be >= 0 (expected a mass-proportional coefficient in 1/s)")))
      return st;
    if ((st = sch_require(r, d, "damping", "beta", m->damping_beta >= 0,
                          "must be >= 0 (expected a stiffness-proportional coefficient in s)")))
      return st;
  }
  return CSUB_OK;
}
