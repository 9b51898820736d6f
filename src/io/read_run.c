/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reads solver settings and outputs, with their defaults. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "io/diag.h"
#include "io/reader.h"

static const ynode empty_map = {.kind = Y_MAP};

int read_solver(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"t_end",
                                     "rtol",
                                     "atol",
                                     "atol_velocity",
                                     "max_step",
                                     "initial_step",
                                     "max_steps",
                                     "path",
                                     "eigen",
                                     "damping",
                                     "quasi_static_above_hz",
                                     "threads",
                                     "factorization",
                                     "dynamic_linear_solver",
                                     "dynamic_ordering",
                                     "dynamic_condense"};
  static const char *const dkeys[] = {"alpha", "beta"};
  static const char *const pkeys[] = {"load_case", "max_load", "max_deflection", "arc_initial",
                                      "arc_min",   "arc_max",  "max_points",     "corrector"};
  static const char *const ekeys[] = {"n_modes", "shift"};
  csub_model_solver *s = &r->m->solver;
  const ynode *v = ymap_get(root, "solver");
  int st;
  if (v == NULL) v = &empty_map;
  if ((st = sch_keys(r, v, "solver", keys, SCH_N(keys)))) return st;
  const char *P = "solver";
  long n;
  if ((st = sch_real(r, v, P, "t_end", 0, 1.0, &s->t_end))) return st;
  if ((st = sch_require(r, v, P, "t_end", s->t_end > 0,
                        "must be > 0, got %g (expected an end time in s)", s->t_end)))
    return st;
  if ((st = sch_real(r, v, P, "rtol", 0, 1e-6, &s->rtol))) return st;
  if ((st = sch_require(r, v, P, "rtol", s->rtol > 0 && s->rtol < 1,
                        "must lie in (0, 1), got %g (expected a relative tolerance)", s->rtol)))
    return st;
  if ((st = sch_real(r, v, P, "atol", 0, 1e-8, &s->atol))) return st;
  if ((st = sch_require(r, v, P, "atol", s->atol > 0,
                        "must be > 0, got %g (expected an absolute tolerance)", s->atol)))
    return st;
  if ((st = sch_real(r, v, P, "atol_velocity", 0, 0, &s->atol_velocity))) return st;
  if ((st = sch_require(r, v, P, "atol_velocity", s->atol_velocity >= 0,
                        "must be >= 0 (0 = atol), got %g (expected an absolute tolerance in m/s)",
                        s->atol_velocity)))
    return st;
  if ((st = sch_real(r, v, P, "max_step", 0, 0, &s->max_step))) return st;
  if ((st = sch_require(r, v, P, "max_step", s->max_step >= 0,
                        "must be >= 0 (0 = unlimited), got %g", s->max_step)))
    return st;
  if ((st = sch_real(r, v, P, "initial_step", 0, 0, &s->initial_step))) return st;
  if ((st = sch_require(r, v, P, "initial_step", s->initial_step >= 0,
                        "must be >= 0 (0 = automatic), got %g", s->initial_step)))
    return st;
  if ((st = sch_int(r, v, P, "max_steps", 0, 100000, &n))) return st;
  if ((st = sch_require(r, v, P, "max_steps", n >= 1, "must be >= 1, got %ld", n))) return st;
  s->max_steps = n;
  if ((st = sch_int(r, v, P, "threads", 0, 2, &n))) return st;
  if ((st = sch_require(r, v, P, "threads", n >= 1 && n <= 64,
                        "must be an int in [1, 64], got %ld (expected a thread count)", n)))
    return st;
  s->threads = (int)n;
  /* in the order of csub_factor_backend (the io room does not link la's name table) */
  static const char *const fnames[] = {"auto", "klu", "mumps"};
  int fb = CSUB_FACTOR_AUTO;
  if ((st = sch_enum(r, v, P, "factorization", 0, CSUB_FACTOR_AUTO, fnames, 3, &fb))) return st;
  s->factorization = (csub_factor_backend)fb;
  /* the dynamic iteration matrix (csub_dyn_options), in the order of csub_dyn_linsol,
   * csub_factor_ordering (KLU's three) and csub_factor_condense */
  static const char *const lnames[] = {"klu", "sundials-klu", "mumps"};
  static const int lvalues[] = {CSUB_DYN_LINSOL_KLU, CSUB_DYN_LINSOL_SUNDIALS_KLU,
                                CSUB_DYN_LINSOL_MUMPS}; /* csub_dyn_linsol of each name */
  static const char *const onames[] = {"auto", "amd", "colamd"};
  static const char *const cnames[] = {"none", "local"};
  {
    int de = 0;
    if ((st = sch_enum(r, v, P, "dynamic_linear_solver", 0, 0, lnames, 3, &de))) return st;
    s->dyn_linear_solver = lvalues[de];
    if ((st = sch_enum(r, v, P, "dynamic_ordering", 0, 0, onames, 3, &de))) return st;
    s->dyn_ordering = (csub_factor_ordering)de;
    if ((st = sch_enum(r, v, P, "dynamic_condense", 0, 0, cnames, 2, &de))) return st;
    s->dyn_condense = (csub_factor_condense)de;
    if ((st = sch_require(r, v, P, "dynamic_linear_solver",
                          s->dyn_linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU ||
                              (s->dyn_ordering == 0 && de == 0),
                          "sundials-klu takes SUNDIALS' own ordering and no condensation "
                          "(expected dynamic_ordering auto and dynamic_condense none)")))
      return st;
    if ((st = sch_require(r, v, P, "dynamic_linear_solver",
                          s->dyn_linear_solver != CSUB_DYN_LINSOL_MUMPS ||
                              (s->dyn_ordering != CSUB_FACTOR_ORDERING_COLAMD && de == 0),
                          "mumps orders by AMD and condenses nothing "
                          "(expected dynamic_ordering auto or amd and dynamic_condense none)")))
      return st;
    if ((st = sch_require(r, v, P, "dynamic_ordering",
                          de == 0 || s->dyn_ordering != CSUB_FACTOR_ORDERING_COLAMD,
                          "colamd has no effect with dynamic_condense local, which orders the "
                          "condensed matrix by AMD (expected auto or amd)")))
      return st;
  }

  const ynode *p = ymap_get(v, "path");
  if (p == NULL) p = &empty_map;
  P = "solver.path";
  if ((st = sch_keys(r, p, P, pkeys, SCH_N(pkeys)))) return st;
  if ((st = sch_str(r, p, P, "load_case", 0, "path", s->path.load_case, sizeof s->path.load_case)))
    return st;
  const csub_model *m = r->m;
  s->path.load_case_index = -1;
  if (ymap_get(p, "load_case")) {
    if ((st = sch_ref(r, p, P, "load_case", "load case", m->load_cases, m->n_load_cases,
                      sizeof *m->load_cases, s->path.load_case, &s->path.load_case_index)))
      return st;
  } else {
    s->path.load_case_index =
        sch_find(m->load_cases, m->n_load_cases, sizeof *m->load_cases, s->path.load_case);
  }
  if ((st = sch_real(r, p, P, "max_load", 0, 0, &s->path.max_load))) return st;
  if ((st = sch_require(r, p, P, "max_load", s->path.max_load >= 0,
                        "must be >= 0 (0 = none), got %g", s->path.max_load)))
    return st;
  if ((st = sch_real(r, p, P, "max_deflection", 0, 0, &s->path.max_deflection))) return st;
  if ((st = sch_require(r, p, P, "max_deflection", s->path.max_deflection >= 0,
                        "must be >= 0 (0 = none), got %g", s->path.max_deflection)))
    return st;
  if ((st = sch_real(r, p, P, "arc_initial", 0, 1e-2, &s->path.arc_initial))) return st;
  if ((st = sch_real(r, p, P, "arc_min", 0, 1e-6, &s->path.arc_min))) return st;
  if ((st = sch_real(r, p, P, "arc_max", 0, 1e-1, &s->path.arc_max))) return st;
  if ((st = sch_require(r, p, P, "arc_min", s->path.arc_min > 0, "must be > 0, got %g",
                        s->path.arc_min)))
    return st;
  if ((st = sch_require(r, p, P, "arc_initial",
                        s->path.arc_min <= s->path.arc_initial &&
                            s->path.arc_initial <= s->path.arc_max,
                        "must lie in [arc_min, arc_max] = [%g, %g], got %g", s->path.arc_min,
                        s->path.arc_max, s->path.arc_initial)))
    return st;
  if ((st = sch_int(r, p, P, "max_points", 0, 200, &n))) return st;
  if ((st =
           sch_require(r, p, P, "max_points", n >= 1 && n < 100000000, "must be >= 1, got %ld", n)))
    return st;
  s->path.max_points = (int)n;
  /* in the order of csub_path_corrector (the io room does not link the path room) */
  static const char *const cnames_path[] = {"auto", "full", "modified"};
  if ((st = sch_enum(r, p, P, "corrector", 0, 0, cnames_path, 3, &s->path.corrector))) return st;

  const ynode *e = ymap_get(v, "eigen");
  if (e == NULL) e = &empty_map;
  P = "solver.eigen";
  if ((st = sch_keys(r, e, P, ekeys, SCH_N(ekeys)))) return st;
  if ((st = sch_int(r, e, P, "n_modes", 0, 20, &n))) return st;
  if ((st = sch_require(r, e, P, "n_modes", n >= 1 && n <= 100000, "must be >= 1, got %ld", n)))
    return st;
  s->eigen.n_modes = (int)n;
  if ((st = sch_real(r, e, P, "shift", 0, 0, &s->eigen.shift))) return st;

  if ((st = sch_real(r, v, "solver", "quasi_static_above_hz", 0, 0, &s->quasi_static_above_hz)))
    return st;
  const ynode *d = ymap_get(v, "damping");
  s->damping.given = d != NULL;
  if (d == NULL) d = &empty_map;
  P = "solver.damping";
  if ((st = sch_keys(r, d, P, dkeys, SCH_N(dkeys)))) return st;
  if ((st = sch_real(r, d, P, "alpha", 0, 0, &s->damping.alpha))) return st;
  if ((st = sch_require(r, d, P, "alpha", s->damping.alpha >= 0,
                        "must be >= 0, got %g (expected a mass-proportional coefficient in 1/s)",
                        s->damping.alpha)))
    return st;
  if ((st = sch_real(r, d, P, "beta", 0, 0, &s->damping.beta))) return st;
  return sch_require(r, d, P, "beta", s->damping.beta >= 0,
                     "must be >= 0, got %g (expected a stiffness-proportional coefficient in s)",
                     s->damping.beta);
}

int read_outputs(mreader *r, const ynode *root)
{
  static const char *const keys[] = {"directory",    "basis_cache", "history_interval",
                                     "vtu_interval", "ovalization", "quantities"};
  static const char *const ovalization[] = {"auto", "off"};
  static const char *const kinds[] = {"displacement", "relative_displacement", "rotation",
                                      "joint_reaction", "energy"};
  static const char *const comps[] = {"x", "y", "z", "all"};
  static const char *const qkeys[] = {"type", "node", "frame", "joint", "component"};
  csub_model *m = r->m;
  csub_model_outputs *o = &m->outputs;
  const ynode *v = ymap_get(root, "outputs");
  int st;
  if (v == NULL) v = &empty_map;
  const char *P = "outputs";
  if ((st = sch_keys(r, v, P, keys, SCH_N(keys)))) return st;
  char def[CSUB_MODEL_PATH_MAX];
  snprintf(def, sizeof def, "results/%s", m->name);
  if ((st = sch_str(r, v, P, "directory", 0, def, o->directory, sizeof o->directory))) return st;
  snprintf(def, sizeof def, "results/%s-reduce", m->name);
  if ((st = sch_str(r, v, P, "basis_cache", 0, def, o->basis_cache, sizeof o->basis_cache)))
    return st;
  int ov = CSUB_OVALIZATION_AUTO;
  if ((st = sch_enum(r, v, P, "ovalization", 0, CSUB_OVALIZATION_AUTO, ovalization, 2, &ov)))
    return st;
  o->ovalization = (csub_model_ovalization)ov;
  if ((st = sch_real(r, v, P, "history_interval", 0, 0, &o->history_interval))) return st;
  if ((st = sch_require(r, v, P, "history_interval", o->history_interval >= 0,
                        "must be >= 0 (0 = every step), got %g", o->history_interval)))
    return st;
  if ((st = sch_real(r, v, P, "vtu_interval", 0, 0, &o->vtu_interval))) return st;
  if ((st = sch_require(r, v, P, "vtu_interval", o->vtu_interval >= 0,
                        "must be >= 0 (0 = none), got %g", o->vtu_interval)))
    return st;
  const ynode *q = ymap_get(v, "quantities");
  if (q == NULL) return CSUB_OK;
  if ((st = sch_is_map(r, q, "outputs.quantities"))) return st;
  if (q->n == 0) return CSUB_OK;
  o->quantities = calloc(q->n, sizeof *o->quantities);
  if (o->quantities == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < q->n; i++) {
    const yentry *e = &q->e[i];
    csub_model_output *out = &o->quantities[i];
    const ynode *x = e->val;
    char path[512];
    sch_field(path, sizeof path, "outputs.quantities", e->key);
    if ((st = sch_name(r, e, "outputs.quantities", out->name))) return st;
    out->loc = e->key_loc;
    out->node_index = out->frame_index = out->joint_index = -1;
    o->n_quantities = (int)i + 1;
    int kind, comp;
    if ((st = sch_keys(r, x, path, qkeys, SCH_N(qkeys)))) return st;
    if ((st = sch_enum(r, x, path, "type", 1, 0, kinds, SCH_N(kinds), &kind))) return st;
    out->kind = (csub_output_kind)kind;
    if ((st = sch_enum(r, x, path, "component", 0, 3, comps, 4, &comp))) return st;
    out->component = comp == 3 ? -1 : comp;
    int need_node = kind == CSUB_OUTPUT_DISPLACEMENT || kind == CSUB_OUTPUT_ROTATION ||
                    kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT;
    int need_frame = kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT;
    int need_joint = kind == CSUB_OUTPUT_JOINT_REACTION;
    const char *what[] = {"node", "frame", "joint"};
    int need[] = {need_node, need_frame, need_joint};
    for (int k = 0; k < 3; k++)
      if (!need[k] && (st = sch_require(r, x, path, what[k], ymap_get(x, what[k]) == NULL,
                                        "not used by an output of type '%s'", kinds[kind])))
        return st;
    if (need_node) {
      if ((st = sch_str(r, x, path, "node", 1, NULL, out->node, sizeof out->node))) return st;
      if ((st = sch_ref(r, x, path, "node", "node", m->nodes, m->n_nodes, sizeof *m->nodes,
                        out->node, &out->node_index)))
        return st;
    }
    if (need_frame) {
      if ((st = sch_str(r, x, path, "frame", 1, NULL, out->frame, sizeof out->frame))) return st;
      if ((st = sch_ref(r, x, path, "frame", "node", m->nodes, m->n_nodes, sizeof *m->nodes,
                        out->frame, &out->frame_index)))
        return st;
    }
    if (need_joint) {
      if ((st = sch_str(r, x, path, "joint", 1, NULL, out->joint, sizeof out->joint))) return st;
      if ((st = sch_ref(r, x, path, "joint", "joint", m->joints, m->n_joints, sizeof *m->joints,
                        out->joint, &out->joint_index)))
        return st;
    }
  }
  return CSUB_OK;
}
