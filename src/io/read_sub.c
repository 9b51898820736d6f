/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reads substructures: mesh spec, element family, section, BCs, interfaces, reduction. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/reader.h"

/* "file" is read as "gmsh": one kind for every mesh file, its reader chosen by the
 * extension (.msh Gmsh, .inp Abaqus/CalculiX) */
static const char *const generators[] = {"tube",       "plate", "strip", "panel",
                                         "hemisphere", "line",  "gmsh",  "file"};

/* Node sets every built-in generator is known to create (NULL: not checked here). */
static int known_sets(const csub_mesh_spec *s, const char **sets)
{
  int n = 0;
  switch (s->kind) {
  case CSUB_MESH_TUBE:
    sets[n++] = "root";
    sets[n++] = "tip";
    if (s->half) sets[n++] = "symmetry";
    return n;
  case CSUB_MESH_PLATE:
  case CSUB_MESH_STRIP:
    sets[n++] = "x0";
    sets[n++] = "x1";
    sets[n++] = "y0";
    sets[n++] = "y1";
    return n;
  case CSUB_MESH_LINE:
    sets[n++] = "root";
    sets[n++] = "tip";
    return n;
  default:
    return -1; /* panel, hemisphere, gmsh: checked by the mesh stage */
  }
}

int read_check_set(mreader *r, const ynode *map, const char *path, const char *key,
                   const csub_model_substructure *s)
{
  const char *sets[8];
  int n = known_sets(&s->mesh, sets);
  const ynode *v = ymap_get(map, key);
  if (n < 0 || v == NULL || v->kind != Y_SCALAR) return CSUB_OK;
  for (int i = 0; i < n; i++)
    if (strcmp(v->text, sets[i]) == 0) return CSUB_OK;
  char sugg[128], list[128] = "", field[512];
  size_t used = 0;
  for (int i = 0; i < n; i++)
    used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", sets[i]);
  io_suggestion(sugg, sizeof sugg, v->text, sets, n);
  return io_fail(r->ctx, &v->loc, sch_field(field, sizeof field, path, key),
                 "unknown node set '%s' of the %s mesh%s (expected one of: %s)", v->text,
                 generators[s->mesh.kind], sugg, list);
}

static int positive(mreader *r, const ynode *v, const char *path, const char *key, double x,
                    const char *what)
{
  return sch_require(r, v, path, key, x > 0 && isfinite(x), "must be > 0, got %g (expected %s)", x,
                     what);
}

static int count(mreader *r, const ynode *v, const char *path, const char *key, int *out)
{
  long n;
  int st = sch_int(r, v, path, key, 1, 0, &n);
  if (st) return st;
  st = sch_require(r, v, path, key, n >= 1 && n <= 1000000,
                   "must be >= 1, got %ld (expected a number of elements)", n);
  *out = (int)n;
  return st;
}

static int read_mesh(mreader *r, const ynode *v, const char *path, csub_mesh_spec *s)
{
  static const char *const k_tube[] = {"generator", "radius",  "length",  "n_circ",
                                       "n_axial",   "grading", "symmetry"};
  static const char *const k_plate[] = {"generator", "length", "width", "n1", "n2"};
  static const char *const k_panel[] = {"generator", "radius", "length",
                                        "angle",     "n_circ", "n_axial"};
  static const char *const k_hemi[] = {"generator", "radius", "hole_angle", "n1", "n2"};
  static const char *const k_line[] = {"generator", "length", "n_axial"};
  static const char *const k_gmsh[] = {"generator", "file"};
  static const char *const sym[] = {"full", "half"};
  const double pi = 3.14159265358979323846;
  int st, kind;
  if ((st = sch_is_map(r, v, path))) return st;
  if ((st = sch_enum(r, v, path, "generator", 1, 0, generators, SCH_N(generators), &kind)))
    return st;
  memset(s, 0, sizeof *s);
  s->kind = kind == CSUB_MESH_GMSH + 1 ? CSUB_MESH_GMSH : (csub_mesh_kind)kind;
  s->grading = 1;
  switch (s->kind) {
  case CSUB_MESH_TUBE:
    if ((st = sch_keys(r, v, path, k_tube, SCH_N(k_tube)))) return st;
    if ((st = sch_real(r, v, path, "radius", 1, 0, &s->radius))) return st;
    if ((st = positive(r, v, path, "radius", s->radius, "a radius in m"))) return st;
    if ((st = sch_real(r, v, path, "length", 1, 0, &s->length))) return st;
    if ((st = positive(r, v, path, "length", s->length, "a length in m"))) return st;
    if ((st = count(r, v, path, "n_circ", &s->n_circ))) return st;
    if ((st = count(r, v, path, "n_axial", &s->n_axial))) return st;
    if ((st = sch_real(r, v, path, "grading", 0, 1, &s->grading))) return st;
    if ((st = positive(r, v, path, "grading", s->grading, "a tip/root element length ratio")))
      return st;
    if ((st = sch_enum(r, v, path, "symmetry", 0, 0, sym, 2, &s->half))) return st;
    return CSUB_OK;
  case CSUB_MESH_PLATE:
  case CSUB_MESH_STRIP:
    if ((st = sch_keys(r, v, path, k_plate, SCH_N(k_plate)))) return st;
    if ((st = sch_real(r, v, path, "length", 1, 0, &s->length))) return st;
    if ((st = positive(r, v, path, "length", s->length, "a length in m"))) return st;
    if ((st = sch_real(r, v, path, "width", 1, 0, &s->width))) return st;
    if ((st = positive(r, v, path, "width", s->width, "a width in m"))) return st;
    if ((st = count(r, v, path, "n1", &s->n1))) return st;
    return count(r, v, path, "n2", &s->n2);
  case CSUB_MESH_PANEL:
    if ((st = sch_keys(r, v, path, k_panel, SCH_N(k_panel)))) return st;
    if ((st = sch_real(r, v, path, "radius", 1, 0, &s->radius))) return st;
    if ((st = positive(r, v, path, "radius", s->radius, "a radius in m"))) return st;
    if ((st = sch_real(r, v, path, "length", 1, 0, &s->length))) return st;
    if ((st = positive(r, v, path, "length", s->length, "a length in m"))) return st;
    if ((st = sch_real(r, v, path, "angle", 1, 0, &s->angle))) return st;
    if ((st = sch_require(r, v, path, "angle", s->angle > 0 && s->angle <= 2 * pi,
                          "must lie in (0, 2 pi], got %g (expected an opening angle in rad)",
                          s->angle)))
      return st;
    if ((st = count(r, v, path, "n_circ", &s->n_circ))) return st;
    return count(r, v, path, "n_axial", &s->n_axial);
  case CSUB_MESH_HEMISPHERE:
    if ((st = sch_keys(r, v, path, k_hemi, SCH_N(k_hemi)))) return st;
    if ((st = sch_real(r, v, path, "radius", 1, 0, &s->radius))) return st;
    if ((st = positive(r, v, path, "radius", s->radius, "a radius in m"))) return st;
    if ((st = sch_real(r, v, path, "hole_angle", 0, 0, &s->hole_angle))) return st;
    if ((st = sch_require(r, v, path, "hole_angle", s->hole_angle >= 0 && s->hole_angle < pi / 2,
                          "must lie in [0, pi/2), got %g (expected a polar angle in rad)",
                          s->hole_angle)))
      return st;
    if ((st = count(r, v, path, "n1", &s->n1))) return st;
    return count(r, v, path, "n2", &s->n2);
  case CSUB_MESH_LINE:
    if ((st = sch_keys(r, v, path, k_line, SCH_N(k_line)))) return st;
    if ((st = sch_real(r, v, path, "length", 1, 0, &s->length))) return st;
    if ((st = positive(r, v, path, "length", s->length, "a length in m"))) return st;
    if ((st = count(r, v, path, "n_axial", &s->n_axial))) return st;
    s->n1 = s->n_axial; /* mesh.h documents n1 for lines as well */
    return CSUB_OK;
  case CSUB_MESH_GMSH: {
    if ((st = sch_keys(r, v, path, k_gmsh, SCH_N(k_gmsh)))) return st;
    char rel[CSUB_MODEL_PATH_MAX];
    if ((st = sch_str(r, v, path, "file", 1, NULL, rel, sizeof rel))) return st;
    const ynode *f = ymap_get(v, "file");
    char field[512];
    sch_field(field, sizeof field, path, "file");
    if (sch_resolve_path(f->loc.file, rel, s->path, sizeof s->path))
      return io_fail(r->ctx, &f->loc, field, "path too long");
    if (read_hash_file(r, s->path) != CSUB_OK)
      return io_fail(
          r->ctx, &f->loc, field,
          "cannot read the mesh file '%s' (expected a Gmsh .msh or an Abaqus/CalculiX .inp "
          "file)",
          s->path);
    return CSUB_OK;
  }
  }
  return CSUB_OK;
}

/* `placement: {origin: [x, y, z], rotation: {axis: [..], angle: rad}}`: the generated mesh
 * is moved rigidly, x -> origin + R x (R = exp(angle * axis~), Rodrigues), in
 * csub_mesh_generate, so interfaces, sets, loads and outputs all see placed coordinates. */
static int read_placement(mreader *r, const ynode *v, const char *path, csub_mesh_spec *s)
{
  static const char *const keys[] = {"origin", "rotation"};
  static const char *const rkeys[] = {"axis", "angle"};
  static const double zero[3] = {0, 0, 0};
  int st;
  if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
  if ((st = sch_vec3(r, v, path, "origin", 0, zero, s->place_origin))) return st;
  double *R = s->place_rotation;
  for (int i = 0; i < 9; i++) R[i] = i % 4 == 0;
  s->placed = 1;
  const ynode *rot = ymap_get(v, "rotation");
  if (rot == NULL) return CSUB_OK;
  char p[540];
  sch_field(p, sizeof p, path, "rotation");
  if ((st = sch_keys(r, rot, p, rkeys, SCH_N(rkeys)))) return st;
  double a[3], phi;
  if ((st = sch_vec3(r, rot, p, "axis", 1, NULL, a))) return st;
  if ((st = sch_unit(r, rot, p, "axis", a))) return st;
  if ((st = sch_real(r, rot, p, "angle", 1, 0, &phi))) return st;
  const double c = cos(phi), sn = sin(phi), k = 1 - c;
  R[0] = c + k * a[0] * a[0], R[1] = k * a[0] * a[1] - sn * a[2],
  R[2] = k * a[0] * a[2] + sn * a[1];
  R[3] = k * a[1] * a[0] + sn * a[2], R[4] = c + k * a[1] * a[1],
  R[5] = k * a[1] * a[2] - sn * a[0];
  R[6] = k * a[2] * a[0] - sn * a[1], R[7] = k * a[2] * a[1] + sn * a[0],
  R[8] = c + k * a[2] * a[2];
  return CSUB_OK;
}

/* A symmetry plane (normal along a global axis n, through the origin) survives a placement
 * only if the placement maps it onto itself: R e_n = ±e_n and origin_n = 0. */
static int check_placement_symmetry(mreader *r, const ynode *v, const char *path,
                                    const csub_model_substructure *s)
{
  static const char *const axes[] = {"x", "y", "z"};
  const csub_mesh_spec *m = &s->mesh;
  for (int i = 0; m->placed && i < s->n_bcs; i++) {
    const csub_model_bc *bc = &s->bcs[i];
    if (bc->kind != CSUB_BC_SYMMETRY) continue;
    const int n = bc->normal_axis;
    const double rn = m->place_rotation[3 * n + n];
    int ok = fabs(fabs(rn) - 1) < 1e-12 && fabs(m->place_origin[n]) == 0;
    int st = sch_require(r, v, path, "placement", ok,
                         "moves the symmetry plane of set '%s' (normal %s) (expected a "
                         "placement that keeps the plane %s = 0: rotation about the %s axis "
                         "or by pi, origin_%s = 0)",
                         bc->set, axes[n], axes[n], axes[n], axes[n]);
    if (st) return st;
  }
  return CSUB_OK;
}

static int read_section(mreader *r, const ynode *v, const char *path, csub_model_beam_section *b)
{
  static const char *const keys[] = {"area",         "iy",           "iz",         "torsion_j",
                                     "shear_area_y", "shear_area_z", "orientation"};
  static const double ey[3] = {0, 1, 0};
  int st;
  if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
  struct {
    const char *key;
    double *dst;
    int req;
    const char *what;
  } f[] = {{"area", &b->area, 1, "an area in m^2"},
           {"iy", &b->iy, 1, "a second moment of area in m^4"},
           {"iz", &b->iz, 1, "a second moment of area in m^4"},
           {"torsion_j", &b->torsion_j, 1, "a torsion constant in m^4"},
           {"shear_area_y", &b->shear_area_y, 0, "a shear area in m^2"},
           {"shear_area_z", &b->shear_area_z, 0, "a shear area in m^2"}};
  for (int i = 0; i < SCH_N(f); i++) {
    double def = i >= 4 ? b->area : 0;
    if ((st = sch_real(r, v, path, f[i].key, f[i].req, def, f[i].dst))) return st;
    if ((st = positive(r, v, path, f[i].key, *f[i].dst, f[i].what))) return st;
  }
  if ((st = sch_vec3(r, v, path, "orientation", 0, ey, b->orientation))) return st;
  return sch_unit(r, v, path, "orientation", b->orientation);
}

static unsigned dof_bit(const char *s)
{
  static const char *const names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int i = 0; i < 6; i++)
    if (strcmp(s, names[i]) == 0) return 1u << i;
  return 0;
}

static int read_bcs(mreader *r, const ynode *v, const char *path, csub_model_substructure *s)
{
  static const char *const keys[] = {"set", "type", "dofs", "normal"};
  static const char *const types[] = {"clamp", "symmetry"};
  static const char *const axes[] = {"x", "y", "z"};
  static const char *const dofs[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  int st;
  if (v->kind != Y_SEQ)
    return io_fail(r->ctx, &v->loc, path, "expected a list of boundary conditions, got %s",
                   ynode_kind_name(v));
  s->bcs = calloc(v->n + 1, sizeof *s->bcs); /* + 1 for an implied symmetry plane */
  if (s->bcs == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < v->n; i++) {
    const ynode *b = v->e[i].val;
    csub_model_bc *bc = &s->bcs[i];
    char p[540];
    snprintf(p, sizeof p, "%s[%zu]", path, i);
    s->n_bcs = (int)i + 1;
    bc->loc = b->loc;
    bc->normal_axis = -1;
    int type;
    if ((st = sch_keys(r, b, p, keys, SCH_N(keys)))) return st;
    if ((st = sch_str(r, b, p, "set", 1, NULL, bc->set, sizeof bc->set))) return st;
    if ((st = read_check_set(r, b, p, "set", s))) return st;
    if ((st = sch_enum(r, b, p, "type", 1, 0, types, 2, &type))) return st;
    bc->kind = (csub_bc_kind)type;
    if (bc->kind == CSUB_BC_SYMMETRY) {
      if ((st = sch_require(r, b, p, "dofs", ymap_get(b, "dofs") == NULL,
                            "not allowed for a symmetry plane (expected only set, type, normal)")))
        return st;
      if ((st = sch_enum(r, b, p, "normal", 1, 0, axes, 3, &bc->normal_axis))) return st;
      /* mirror plane with normal n: u_n = 0 and the two in-plane rotations vanish */
      unsigned rotations = CSUB_DOF_RX | CSUB_DOF_RY | CSUB_DOF_RZ;
      bc->dofs = (CSUB_DOF_UX << bc->normal_axis) | (rotations & ~(CSUB_DOF_RX << bc->normal_axis));
      continue;
    }
    if ((st = sch_require(r, b, p, "normal", ymap_get(b, "normal") == NULL,
                          "not allowed for a clamp (expected dofs)")))
      return st;
    const ynode *d = ymap_get(b, "dofs");
    if (d == NULL || (d->kind == Y_SCALAR && strcmp(d->text, "all") == 0)) {
      bc->dofs = CSUB_DOF_ALL;
      continue;
    }
    char f[560];
    sch_field(f, sizeof f, p, "dofs");
    if (d->kind != Y_SEQ || d->n == 0)
      return io_fail(r->ctx, &d->loc, f, "expected 'all' or a list of ux, uy, uz, rx, ry, rz");
    for (size_t k = 0; k < d->n; k++) {
      const ynode *x = d->e[k].val;
      unsigned bit = x->kind == Y_SCALAR ? dof_bit(x->text) : 0;
      if (bit == 0) {
        char sugg[128] = "";
        if (x->kind == Y_SCALAR) io_suggestion(sugg, sizeof sugg, x->text, dofs, 6);
        return io_fail(r->ctx, &x->loc, f,
                       "unknown degree of freedom '%s'%s (expected ux, uy, uz, rx, ry, rz)",
                       x->kind == Y_SCALAR ? x->text : "?", sugg);
      }
      bc->dofs |= bit;
    }
  }
  return CSUB_OK;
}

static int read_interfaces(mreader *r, const ynode *v, const char *path, csub_model_substructure *s)
{
  static const char *const keys[] = {"set", "node"};
  const csub_model *m = r->m;
  int st;
  if ((st = sch_is_map(r, v, path))) return st;
  if (v->n == 0) return CSUB_OK;
  s->interfaces = calloc(v->n, sizeof *s->interfaces);
  if (s->interfaces == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < v->n; i++) {
    const yentry *e = &v->e[i];
    csub_model_interface *it = &s->interfaces[i];
    char p[540];
    sch_field(p, sizeof p, path, e->key);
    if ((st = sch_name(r, e, path, it->name))) return st;
    it->loc = e->key_loc;
    s->n_interfaces = (int)i + 1;
    if ((st = sch_keys(r, e->val, p, keys, SCH_N(keys)))) return st;
    if ((st = sch_str(r, e->val, p, "set", 1, NULL, it->set, sizeof it->set))) return st;
    if ((st = read_check_set(r, e->val, p, "set", s))) return st;
    if ((st = sch_str(r, e->val, p, "node", 1, NULL, it->node, sizeof it->node))) return st;
    if ((st = sch_ref(r, e->val, p, "node", "node", m->nodes, m->n_nodes, sizeof *m->nodes,
                      it->node, &it->node_index)))
      return st;
  }
  return CSUB_OK;
}

static int read_reduction(mreader *r, const ynode *v, const char *path, csub_model_reduction *red)
{
  static const char *const keys[] = {"strategy",          "natural_modes", "static_modes",
                                     "modal_derivatives", "static_states", "stress",
                                     "critical_modes",    "stress_pairs"};
  static const char *const stresses[] = {"condensed", "tied", "split", "auto"};
  static const char *const pair_kinds[] = {"auto", "none", "constraint"}; /* csub_stress_pairs */
  static const char *const skeys[] = {"load_case", "d_factor"};
  static const char *const strategies[] = {"full", "model1", "model2", "custom"};
  int st, kind;
  red->loc = v->kloc;
  red->load_case_index = -1;
  red->d_factor = 1.5;
  snprintf(red->load_case, sizeof red->load_case, "path");
  if (v->kind == Y_SCALAR) { /* shorthand: reduction: model2 */
    ynode wrap = {0};
    wrap.kind = Y_MAP;
    wrap.kloc = v->kloc;
    yentry e = {(char *)"strategy", v->loc, (ynode *)v};
    wrap.n = 1;
    wrap.e = &e;
    st = sch_enum(r, &wrap, path, "strategy", 1, 0, strategies, 4, &kind);
    if (st) return st;
    v = NULL;
  } else {
    if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
    if ((st = sch_enum(r, v, path, "strategy", 1, 0, strategies, 4, &kind))) return st;
  }
  red->kind = (csub_reduction_kind)kind;
  long nat = 0, stat = 0, der = 0, crit = 0;
  int stress = 0, pairs = 0; /* condensed, auto */
  /* `auto` stresses = the mixed reduced model (split: linear stresses of every column plus
   * the states' own stresses), the one that is neither locked (condensed) nor indefinite
   * at rest (tied); model 2 also takes the critical mode of each state C by default.
   * Measurements in docs/reduction.md. */
  if (red->kind == CSUB_REDUCTION_MODEL1) nat = 14, stress = 3;
  if (red->kind == CSUB_REDUCTION_MODEL2) nat = 10, stat = 4, crit = 1, stress = 3;
  if (red->kind == CSUB_REDUCTION_CUSTOM) stress = 3;
  if (v) {
    if ((st = sch_int(r, v, path, "natural_modes", red->kind == CSUB_REDUCTION_CUSTOM, nat, &nat)))
      return st;
    if ((st = sch_int(r, v, path, "static_modes", 0, stat, &stat))) return st;
    if ((st = sch_int(r, v, path, "modal_derivatives", 0, 0, &der))) return st;
    if ((st = sch_require(r, v, path, "natural_modes", nat >= 0, "must be >= 0, got %ld", nat)))
      return st;
    if ((st = sch_require(r, v, path, "static_modes", stat >= 0, "must be >= 0, got %ld", stat)))
      return st;
    if ((st = sch_require(r, v, path, "modal_derivatives", der >= 0, "must be >= 0, got %ld", der)))
      return st;
    /* `critical_modes: auto` (the strategy's default) lets one model file carry the key
     * for every strategy, `full` included (models/tube.yaml) */
    const ynode *cm = ymap_get(v, "critical_modes");
    int crit_auto = cm && cm->kind == Y_SCALAR && !cm->is_num && !strcmp(cm->text, "auto");
    int crit_none = cm && cm->kind == Y_SCALAR && cm->is_num && cm->num == 0;
    if (red->kind == CSUB_REDUCTION_FULL &&
        (ymap_get(v, "natural_modes") || ymap_get(v, "static_modes") ||
         ymap_get(v, "modal_derivatives") || (cm && !crit_auto && !crit_none)))
      return sch_require(
          r, v, path, "strategy", 0,
          "mode counts given with strategy 'full' (expected model1, model2 or custom)");
    if ((st = sch_require(r, v, path, "static_modes", stat == 0 || stat == 2 || stat == 4,
                          "expected 0, 2 (+C, -C) or 4 (+C, -C, +D, -D), got %ld", stat)))
      return st;
    if ((st = sch_enum(r, v, path, "stress", 0, stress, stresses, 4, &stress))) return st;
    if (!crit_auto && (st = sch_int(r, v, path, "critical_modes", 0, crit, &crit))) return st;
    if ((st = sch_require(r, v, path, "critical_modes", crit >= 0 && crit <= 8,
                          "must lie in 0..8, got %ld", crit)))
      return st;
    if ((st = sch_require(r, v, path, "critical_modes", crit == 0 || stat >= 2,
                          "critical modes are taken at the states C of the static modes "
                          "(expected static_modes 2 or 4, or critical_modes 0)")))
      return st;
    /* `stress_pairs`: the split stress space's pair stresses (docs/reduction.md "Never
     * softer"): auto (constraint pairs without static modes), none, constraint */
    if ((st = sch_enum(r, v, path, "stress_pairs", 0, 0, pair_kinds, 3, &pairs))) return st;
    if ((st =
             sch_require(r, v, path, "stress_pairs", red->kind != CSUB_REDUCTION_FULL || pairs == 0,
                         "stress pairs given with strategy 'full' (expected auto)")))
      return st;
    const ynode *ss = ymap_get(v, "static_states");
    if (ss) {
      char p[540];
      sch_field(p, sizeof p, path, "static_states");
      if ((st = sch_keys(r, ss, p, skeys, SCH_N(skeys)))) return st;
      if ((st = sch_str(r, ss, p, "load_case", 0, "path", red->load_case, sizeof red->load_case)))
        return st;
      if ((st = sch_real(r, ss, p, "d_factor", 0, 1.5, &red->d_factor))) return st;
      if ((st = positive(r, ss, p, "d_factor", red->d_factor, "a deflection ratio D/C"))) return st;
    }
  }
  red->natural_modes = (int)nat;
  red->static_modes = (int)stat;
  red->modal_derivatives = (int)der;
  red->stress = stress == 3 ? -1 : stress; /* auto */
  red->critical_modes = (int)crit;
  red->stress_pairs = (int)pairs;
  return CSUB_OK;
}

static int read_one(mreader *r, const yentry *e, csub_model_substructure *s)
{
  static const char *const keys[] = {"mesh",    "element",  "material",   "thickness",
                                     "section", "boundary", "interfaces", "reduction",
                                     "mass",    "placement"};
  static const char *const families[] = {"shell_mixed", "beam_mixed"};
  static const char *const masses[] = {"consistent", "lumped"};
  csub_model *m = r->m;
  char path[512], p[540];
  int st;
  sch_field(path, sizeof path, "substructures", e->key);
  const ynode *v = e->val, *x;
  if ((st = sch_keys(r, v, path, keys, SCH_N(keys)))) return st;
  if ((st = sch_node(r, v, path, "mesh", 1, "a mesh block", &x))) return st;
  s->mesh_loc = x->kloc;
  if ((st = read_mesh(r, x, sch_field(p, sizeof p, path, "mesh"), &s->mesh))) return st;
  if ((x = ymap_get(v, "placement")) != NULL &&
      (st = read_placement(r, x, sch_field(p, sizeof p, path, "placement"), &s->mesh)))
    return st;
  int fam;
  int def = s->mesh.kind == CSUB_MESH_LINE ? CSUB_ELEMENT_BEAM_MIXED : CSUB_ELEMENT_SHELL_MIXED;
  if ((st = sch_enum(r, v, path, "element", 0, def, families, 2, &fam))) return st;
  s->element = (csub_element_family)fam;
  if ((st = sch_require(
           r, v, path, "element",
           !(s->element == CSUB_ELEMENT_SHELL_MIXED && s->mesh.kind == CSUB_MESH_LINE) &&
               !(s->element == CSUB_ELEMENT_BEAM_MIXED && s->mesh.kind != CSUB_MESH_LINE &&
                 s->mesh.kind != CSUB_MESH_GMSH),
           "element family '%s' does not fit the %s mesh (expected %s)", families[fam],
           generators[s->mesh.kind],
           s->mesh.kind == CSUB_MESH_LINE ? "beam_mixed" : "shell_mixed")))
    return st;
  if ((st = sch_enum(r, v, path, "mass", 0, 0, masses, 2, &s->mass_lumped))) return st;
  if ((st = sch_str(r, v, path, "material", 1, NULL, s->material, sizeof s->material))) return st;
  if ((st = sch_ref(r, v, path, "material", "material", m->materials, m->n_materials,
                    sizeof *m->materials, s->material, &s->material_index)))
    return st;
  if (s->element == CSUB_ELEMENT_SHELL_MIXED) {
    if ((st = sch_require(r, v, path, "section", ymap_get(v, "section") == NULL,
                          "a beam section on a shell substructure (expected thickness)")))
      return st;
    if ((st = sch_real(r, v, path, "thickness", 1, 0, &s->thickness))) return st;
    if ((st = positive(r, v, path, "thickness", s->thickness, "a wall thickness in m"))) return st;
  } else {
    if ((st = sch_require(r, v, path, "thickness", ymap_get(v, "thickness") == NULL,
                          "a thickness on a beam substructure (expected a section)")))
      return st;
    if ((st = sch_node(r, v, path, "section", 1, "a beam section", &x))) return st;
    if ((st = read_section(r, x, sch_field(p, sizeof p, path, "section"), &s->section))) return st;
    if (s->mesh.kind == CSUB_MESH_LINE && fabs(s->section.orientation[0]) > 1 - 1e-12)
      return sch_require(r, x, p, "orientation", 0,
                         "parallel to the beam axis x (expected a direction across the beam)");
    if (s->mesh.placed) { /* given in the mesh's own axes: it turns with the placement */
      const double *R = s->mesh.place_rotation, *o = s->section.orientation;
      double w[3];
      for (int i = 0; i < 3; i++)
        w[i] = R[3 * i] * o[0] + R[3 * i + 1] * o[1] + R[3 * i + 2] * o[2];
      for (int i = 0; i < 3; i++) s->section.orientation[i] = w[i];
    }
  }
  if ((x = ymap_get(v, "boundary")) != NULL)
    if ((st = read_bcs(r, x, sch_field(p, sizeof p, path, "boundary"), s))) return st;
  if (s->mesh.kind == CSUB_MESH_TUBE && s->mesh.half) {
    int listed = 0;
    for (int i = 0; i < s->n_bcs; i++)
      listed |= s->bcs[i].kind == CSUB_BC_SYMMETRY && strcmp(s->bcs[i].set, "symmetry") == 0;
    if (!listed) {
      if (s->bcs == NULL && (s->bcs = calloc(1, sizeof *s->bcs)) == NULL) return CSUB_ENOMEM;
      csub_model_bc *bc = &s->bcs[s->n_bcs++];
      memset(bc, 0, sizeof *bc);
      bc->kind = CSUB_BC_SYMMETRY;
      snprintf(bc->set, sizeof bc->set, "symmetry");
      bc->normal_axis = 2;
      bc->dofs = CSUB_DOF_UZ | CSUB_DOF_RX | CSUB_DOF_RY;
      bc->implied = 1;
      bc->loc = sch_loc(ymap_get(v, "mesh"), "symmetry");
    }
  }
  if ((st = check_placement_symmetry(r, v, path, s))) return st;
  if ((x = ymap_get(v, "interfaces")) != NULL)
    if ((st = read_interfaces(r, x, sch_field(p, sizeof p, path, "interfaces"), s))) return st;
  if ((x = ymap_get(v, "reduction")) != NULL) {
    if ((st = read_reduction(r, x, sch_field(p, sizeof p, path, "reduction"), &s->reduction)))
      return st;
  } else {
    s->reduction.kind = CSUB_REDUCTION_FULL;
    s->reduction.load_case_index = -1;
    s->reduction.d_factor = 1.5;
    snprintf(s->reduction.load_case, sizeof s->reduction.load_case, "path");
    s->reduction.loc = e->key_loc;
  }
  return CSUB_OK;
}

int read_substructures(mreader *r, const ynode *root)
{
  const ynode *blk = ymap_get(root, "substructures");
  int st;
  if (blk == NULL) return CSUB_OK;
  if ((st = sch_is_map(r, blk, "substructures"))) return st;
  if (blk->n == 0) return CSUB_OK;
  csub_model *m = r->m;
  m->substructures = calloc(blk->n, sizeof *m->substructures);
  if (m->substructures == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < blk->n; i++) {
    csub_model_substructure *s = &m->substructures[i];
    if ((st = sch_name(r, &blk->e[i], "substructures", s->name))) return st;
    s->loc = blk->e[i].key_loc;
    m->n_substructures = (int)i + 1;
    if ((st = read_one(r, &blk->e[i], s))) return st;
  }
  return CSUB_OK;
}

int read_reduction_refs(mreader *r, const ynode *root)
{
  csub_model *m = r->m;
  const ynode *blk = ymap_get(root, "substructures");
  for (int i = 0; i < m->n_substructures; i++) {
    csub_model_reduction *red = &m->substructures[i].reduction;
    red->load_case_index =
        sch_find(m->load_cases, m->n_load_cases, sizeof *m->load_cases, red->load_case);
    if (red->static_modes == 0 || red->load_case_index >= 0) continue;
    const ynode *v = ymap_get(ymap_get(blk, m->substructures[i].name), "reduction");
    const ynode *ss = ymap_get(v, "static_states");
    char path[512];
    snprintf(path, sizeof path, "substructures.%s.reduction%s", m->substructures[i].name,
             ss ? ".static_states" : "");
    const ynode *at = ss ? ss : v;
    if (at->kind != Y_MAP || ymap_get(at, "load_case") == NULL)
      return io_fail(r->ctx, &at->kloc, path,
                     "static modes need the load case '%s', which is not defined "
                     "(expected a load case under loads:)",
                     red->load_case);
    int idx;
    return sch_ref(r, at, path, "load_case", "load case", m->load_cases, m->n_load_cases,
                   sizeof *m->load_cases, red->load_case, &idx);
  }
  return CSUB_OK;
}
