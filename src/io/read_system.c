/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reads prescribed motions (incl. CSV tables), joints and load cases. */
#define _POSIX_C_SOURCE 200809L /* strdup, strndup, realpath */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/reader.h"

static const double ez[3] = {0, 0, 1};

/* Two-column CSV (time, value); '#' comments and one header line allowed. */
static int read_csv(mreader *r, const ynode *fnode, const char *field, const char *path,
                    csub_model_motion *mo)
{
  FILE *fp = fopen(path, "r");
  if (fp == NULL)
    return io_fail(r->ctx, &fnode->loc, field, "cannot read the table file '%s': %s", path,
                   strerror(errno));
  const char *file = yfiles_add(r->files, path);
  int st = CSUB_OK, line = 0, cap = 0, seen_data = 0, seen_header = 0;
  char buf[512];
  while (st == CSUB_OK && fgets(buf, sizeof buf, fp)) {
    line++;
    char *s = buf;
    while (isspace((unsigned char)*s)) s++;
    if (*s == '\0' || *s == '#') continue;
    char *end;
    double t = strtod(s, &end);
    if (end == s) {
      if (!seen_data && !seen_header) { /* one header line before the data */
        seen_header = 1;
        continue;
      }
      csub_model_location loc = {file ? file : path, line, (int)(s - buf) + 1};
      st = io_fail(r->ctx, &loc, field, "expected two numbers 'time, value'");
      break;
    }
    char *q = end;
    while (isspace((unsigned char)*q)) q++;
    if (*q == ',' || *q == ';') q++;
    while (isspace((unsigned char)*q)) q++;
    double y = strtod(q, &end);
    char *rest = end;
    while (isspace((unsigned char)*rest)) rest++;
    if (end == q || (*rest != '\0' && *rest != '#')) {
      csub_model_location loc = {file ? file : path, line, (int)(q - buf) + 1};
      st = io_fail(r->ctx, &loc, field, "expected two numbers 'time, value'");
      break;
    }
    seen_data = 1;
    if (mo->n_table > 0 && !(t > mo->time[mo->n_table - 1])) {
      csub_model_location loc = {file ? file : path, line, (int)(s - buf) + 1};
      st = io_fail(r->ctx, &loc, field, "times must increase strictly (got %g after %g)", t,
                   mo->time[mo->n_table - 1]);
      break;
    }
    if (mo->n_table == cap) {
      cap = cap ? 2 * cap : 64;
      double *a = realloc(mo->time, (size_t)cap * sizeof *a);
      if (a) mo->time = a;
      double *b = a ? realloc(mo->value, (size_t)cap * sizeof *b) : NULL;
      if (b) mo->value = b;
      if (a == NULL || b == NULL) {
        st = CSUB_ENOMEM;
        break;
      }
    }
    mo->time[mo->n_table] = t;
    mo->value[mo->n_table] = y;
    mo->n_table++;
  }
  fclose(fp);
  if (st == CSUB_OK && mo->n_table < 2)
    st = io_fail(r->ctx, &fnode->loc, field, "the table '%s' has %d rows (expected at least 2)",
                 path, mo->n_table);
  if (st == CSUB_OK) st = read_hash_file(r, path);
  return st;
}

static int read_table(mreader *r, const ynode *v, const char *path, csub_model_motion *mo)
{
  static const char *const quantities[] = {"angle", "acceleration"};
  int st, q;
  if ((st = sch_enum(r, v, path, "quantity", 1, 0, quantities, 2, &q))) return st;
  mo->quantity = (csub_table_quantity)q;
  const ynode *f = ymap_get(v, "file");
  if (f) {
    char field[512], rel[CSUB_MODEL_PATH_MAX], full[CSUB_MODEL_PATH_MAX];
    sch_field(field, sizeof field, path, "file");
    if ((st = sch_require(r, v, path, "time",
                          ymap_get(v, "time") == NULL && ymap_get(v, "value") == NULL,
                          "both a table file and inline values (expected one of them)")))
      return st;
    if ((st = sch_str(r, v, path, "file", 1, NULL, rel, sizeof rel))) return st;
    if (sch_resolve_path(f->loc.file, rel, full, sizeof full))
      return io_fail(r->ctx, &f->loc, field, "path too long");
    return read_csv(r, f, field, full, mo);
  }
  int nv;
  if ((st = sch_reals(r, v, path, "time", 2, &mo->time, &mo->n_table))) return st;
  if ((st = sch_reals(r, v, path, "value", 2, &mo->value, &nv))) return st;
  if ((st = sch_require(r, v, path, "value", nv == mo->n_table,
                        "%d values for %d times (expected as many values as times)", nv,
                        mo->n_table)))
    return st;
  for (int i = 1; i < mo->n_table; i++)
    if (!(mo->time[i] > mo->time[i - 1])) {
      const ynode *tl = ymap_get(v, "time");
      char field[540];
      snprintf(field, sizeof field, "%s.time[%d]", path, i);
      return io_fail(r->ctx, &tl->e[i].val->loc, field,
                     "times must increase strictly (got %g after %g)", mo->time[i],
                     mo->time[i - 1]);
    }
  return CSUB_OK;
}

int read_motions(mreader *r, const ynode *root)
{
  static const char *const laws[] = {"hub_eq25", "spinup", "table"};
  static const char *const k_hub[] = {"law", "axis", "scale"};
  static const char *const k_spin[] = {"law", "axis", "omega_s", "t_s"};
  static const char *const k_tab[] = {"law", "axis", "quantity", "time", "value", "file"};
  const ynode *blk = ymap_get(root, "motions");
  int st;
  if (blk == NULL) return CSUB_OK;
  if ((st = sch_is_map(r, blk, "motions"))) return st;
  if (blk->n == 0) return CSUB_OK;
  csub_model *m = r->m;
  m->motions = calloc(blk->n, sizeof *m->motions);
  if (m->motions == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_motion *mo = &m->motions[i];
    const ynode *v = e->val;
    char path[512];
    sch_field(path, sizeof path, "motions", e->key);
    if ((st = sch_name(r, e, "motions", mo->name))) return st;
    mo->loc = e->key_loc;
    m->n_motions = (int)i + 1;
    int law;
    if ((st = sch_is_map(r, v, path))) return st;
    if ((st = sch_enum(r, v, path, "law", 1, 0, laws, 3, &law))) return st;
    mo->law = (csub_motion_law)law;
    mo->scale = 1;
    if ((st = sch_vec3(r, v, path, "axis", 0, ez, mo->axis))) return st;
    if ((st = sch_unit(r, v, path, "axis", mo->axis))) return st;
    switch (mo->law) {
    case CSUB_MOTION_HUB_EQ25:
      if ((st = sch_keys(r, v, path, k_hub, SCH_N(k_hub)))) return st;
      if ((st = sch_real(r, v, path, "scale", 0, 1, &mo->scale))) return st;
      break;
    case CSUB_MOTION_SPINUP:
      if ((st = sch_keys(r, v, path, k_spin, SCH_N(k_spin)))) return st;
      if ((st = sch_real(r, v, path, "omega_s", 1, 0, &mo->omega_s))) return st;
      if ((st = sch_real(r, v, path, "t_s", 1, 0, &mo->t_s))) return st;
      if ((st = sch_require(r, v, path, "t_s", mo->t_s > 0,
                            "must be > 0, got %g (expected a spin-up time in s)", mo->t_s)))
        return st;
      break;
    case CSUB_MOTION_TABLE:
      if ((st = sch_keys(r, v, path, k_tab, SCH_N(k_tab)))) return st;
      if ((st = read_table(r, v, path, mo))) return st;
      break;
    }
  }
  return CSUB_OK;
}

int read_joints(mreader *r, const ynode *root)
{
  static const char *const types[] = {"clamp", "revolute", "spherical", "prescribed_rotation"};
  static const char *const k_basic[] = {"type", "node", "other"};
  static const char *const k_rev[] = {"type", "node", "other", "axis"};
  static const char *const k_pre[] = {"type", "node", "other", "motion"};
  const ynode *blk = ymap_get(root, "joints");
  int st;
  if (blk == NULL) return CSUB_OK;
  if ((st = sch_is_map(r, blk, "joints"))) return st;
  if (blk->n == 0) return CSUB_OK;
  csub_model *m = r->m;
  m->joints = calloc(blk->n, sizeof *m->joints);
  if (m->joints == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_joint *j = &m->joints[i];
    const ynode *v = e->val;
    char path[512];
    sch_field(path, sizeof path, "joints", e->key);
    if ((st = sch_name(r, e, "joints", j->name))) return st;
    j->loc = e->key_loc;
    j->other_index = j->motion_index = -1;
    m->n_joints = (int)i + 1;
    int type;
    if ((st = sch_is_map(r, v, path))) return st;
    if ((st = sch_enum(r, v, path, "type", 1, 0, types, 4, &type))) return st;
    j->kind = (csub_joint_kind)type;
    if (j->kind == CSUB_JOINT_REVOLUTE)
      st = sch_keys(r, v, path, k_rev, SCH_N(k_rev));
    else if (j->kind == CSUB_JOINT_PRESCRIBED_ROTATION)
      st = sch_keys(r, v, path, k_pre, SCH_N(k_pre));
    else
      st = sch_keys(r, v, path, k_basic, SCH_N(k_basic));
    if (st) return st;
    if ((st = sch_str(r, v, path, "node", 1, NULL, j->node, sizeof j->node))) return st;
    if ((st = sch_ref(r, v, path, "node", "node", m->nodes, m->n_nodes, sizeof *m->nodes, j->node,
                      &j->node_index)))
      return st;
    if (ymap_get(v, "other")) {
      if ((st = sch_str(r, v, path, "other", 1, NULL, j->other, sizeof j->other))) return st;
      if ((st = sch_ref(r, v, path, "other", "node", m->nodes, m->n_nodes, sizeof *m->nodes,
                        j->other, &j->other_index)))
        return st;
      if ((st = sch_require(r, v, path, "other", j->other_index != j->node_index,
                            "the joint connects node '%s' to itself (expected another node)",
                            j->node)))
        return st;
    }
    if (j->kind == CSUB_JOINT_REVOLUTE) {
      if ((st = sch_vec3(r, v, path, "axis", 1, NULL, j->axis))) return st;
      if ((st = sch_unit(r, v, path, "axis", j->axis))) return st;
    }
    if (j->kind == CSUB_JOINT_PRESCRIBED_ROTATION) {
      if ((st = sch_str(r, v, path, "motion", 1, NULL, j->motion, sizeof j->motion))) return st;
      if ((st = sch_ref(r, v, path, "motion", "motion", m->motions, m->n_motions,
                        sizeof *m->motions, j->motion, &j->motion_index)))
        return st;
      memcpy(j->axis, m->motions[j->motion_index].axis, sizeof j->axis);
    }
  }
  return CSUB_OK;
}

static int read_load(mreader *r, const ynode *v, const char *path, csub_model_load_item *ld)
{
  static const char *const kinds[] = {"nodal", "set_force", "pressure"};
  static const char *const k_nodal[] = {"type", "node", "force", "moment", "follower"};
  static const char *const k_set[] = {"type", "substructure", "set", "force", "follower"};
  static const char *const k_pres[] = {"type", "substructure", "pressure", "follower"};
  csub_model *m = r->m;
  int st, kind;
  ld->loc = v->loc;
  ld->node_index = ld->substructure_index = -1;
  if ((st = sch_is_map(r, v, path))) return st;
  if ((st = sch_enum(r, v, path, "type", 1, 0, kinds, 3, &kind))) return st;
  ld->kind = (csub_load_kind)kind;
  if (ld->kind == CSUB_LOAD_NODAL) {
    if ((st = sch_keys(r, v, path, k_nodal, SCH_N(k_nodal)))) return st;
    if ((st = sch_str(r, v, path, "node", 1, NULL, ld->node, sizeof ld->node))) return st;
    if ((st = sch_ref(r, v, path, "node", "node", m->nodes, m->n_nodes, sizeof *m->nodes, ld->node,
                      &ld->node_index)))
      return st;
    if ((st = sch_vec3(r, v, path, "force", 0, NULL, ld->force))) return st;
    if ((st = sch_vec3(r, v, path, "moment", 0, NULL, ld->moment))) return st;
    if ((st = sch_require(r, v, path, NULL, ymap_get(v, "force") || ymap_get(v, "moment"),
                          "a nodal load without force or moment (expected force: [x, y, z] in N "
                          "and/or moment: [x, y, z] in N m)")))
      return st;
  } else {
    if ((st = sch_keys(r, v, path, kind == CSUB_LOAD_SET_FORCE ? k_set : k_pres,
                       kind == CSUB_LOAD_SET_FORCE ? SCH_N(k_set) : SCH_N(k_pres))))
      return st;
    if ((st = sch_str(r, v, path, "substructure", 1, NULL, ld->substructure,
                      sizeof ld->substructure)))
      return st;
    if ((st = sch_ref(r, v, path, "substructure", "substructure", m->substructures,
                      m->n_substructures, sizeof *m->substructures, ld->substructure,
                      &ld->substructure_index)))
      return st;
    const csub_model_substructure *s = &m->substructures[ld->substructure_index];
    if (ld->kind == CSUB_LOAD_SET_FORCE) {
      if ((st = sch_str(r, v, path, "set", 1, NULL, ld->set, sizeof ld->set))) return st;
      if ((st = read_check_set(r, v, path, "set", s))) return st;
      if ((st = sch_vec3(r, v, path, "force", 1, NULL, ld->force))) return st;
    } else {
      if ((st = sch_real(r, v, path, "pressure", 1, 0, &ld->pressure))) return st;
      if ((st = sch_require(r, v, path, "substructure", s->element == CSUB_ELEMENT_SHELL_MIXED,
                            "pressure on the beam substructure '%s' (expected a shell)", s->name)))
        return st;
    }
  }
  return sch_bool(r, v, path, "follower", 0, &ld->follower);
}

int read_loads(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"sign", "factor", "items"};
  const ynode *blk = ymap_get(root, "loads");
  int st;
  if (blk == NULL) return CSUB_OK;
  if ((st = sch_is_map(r, blk, "loads"))) return st;
  if (blk->n == 0) return CSUB_OK;
  csub_model *m = r->m;
  m->load_cases = calloc(blk->n, sizeof *m->load_cases);
  if (m->load_cases == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    const yentry *e = &blk->e[i];
    csub_model_load_case *lc = &m->load_cases[i];
    const ynode *v = e->val, *items;
    char path[512];
    sch_field(path, sizeof path, "loads", e->key);
    if ((st = sch_name(r, e, "loads", lc->name))) return st;
    lc->loc = e->key_loc;
    m->n_load_cases = (int)i + 1;
    if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
    if ((st = sch_real(r, v, path, "sign", 0, 1, &lc->sign))) return st;
    if ((st = sch_require(r, v, path, "sign", lc->sign == 1 || lc->sign == -1,
                          "must be 1 or -1, got %g", lc->sign)))
      return st;
    if ((st = sch_real(r, v, path, "factor", 0, 1, &lc->factor))) return st;
    if ((st = sch_node(r, v, path, "items", 1, "a list of loads", &items))) return st;
    char p[540];
    sch_field(p, sizeof p, path, "items");
    if (items->kind != Y_SEQ || items->n == 0)
      return io_fail(r->ctx, &items->loc, p, "expected a non-empty list of loads, got %s",
                     ynode_kind_name(items));
    lc->items = calloc(items->n, sizeof *lc->items);
    if (lc->items == NULL) return CSUB_ENOMEM;
    for (size_t k = 0; k < items->n; k++) {
      char pk[600];
      snprintf(pk, sizeof pk, "%s[%zu]", p, k);
      lc->n_items = (int)k + 1;
      if ((st = read_load(r, items->e[k].val, pk, &lc->items[k]))) return st;
    }
  }
  return CSUB_OK;
}
