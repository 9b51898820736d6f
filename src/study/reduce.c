/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub reduce`: a model file's substructure reduced by component mode synthesis,
 * cached in a reduced-substructure file keyed by what the basis depends on. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "io/sha256.h"     /* the io room's SHA-256 (one copy in the code base) */
#include "reduce/placed.h" /* the basis build in the mesh's body axes */

/* The cache folder: outputs.basis_cache, or its default for a model not read from a file
 * (a caller-built csub_model leaves the field empty; an empty folder name would be "/"). */
static void cache_dir(const csub_model *model, char *dir, size_t size)
{
  if (model->outputs.basis_cache[0])
    snprintf(dir, size, "%s", model->outputs.basis_cache);
  else
    snprintf(dir, size, "results/%s-reduce", model->name);
}

int csub_study_reduced_path(const csub_model *model, int isub, char *buf, size_t size)
{
  if (!model || !buf || isub < 0 || isub >= model->n_substructures) return CSUB_EINVAL;
  char dir[CSUB_MODEL_PATH_MAX + 16];
  cache_dir(model, dir, sizeof dir);
  int k = snprintf(buf, size, "%s/%s.csubred", dir, model->substructures[isub].name);
  return k < 0 || (size_t)k >= size ? CSUB_ERANGE : CSUB_OK;
}

/* Build options of a model's reduction block; stress ≥ 0 replaces the model's formulation,
 * −1 keeps it (`auto` is split: the mixed reduced model, docs/reduction.md "Defaults"). */
static void options_of(const csub_model_reduction *r, int stress, csub_reduce_options *o)
{
  memset(o, 0, sizeof *o);
  o->natural_modes = r->natural_modes;
  o->static_modes = r->static_modes;
  o->modal_derivatives = r->modal_derivatives;
  o->d_factor = r->d_factor > 0 ? r->d_factor : 1.5;
  o->stress = (csub_reduce_stress)(stress >= 0      ? stress
                                   : r->stress >= 0 ? r->stress
                                                    : CSUB_STRESS_SPLIT);
  o->critical_modes = r->critical_modes;
  o->stress_pairs = (csub_stress_pairs)r->stress_pairs;
  if (r->kind == CSUB_REDUCTION_FULL) { /* `reduce` on a full model: build model 1 */
    o->natural_modes = 14;
    o->static_modes = 0;
    o->modal_derivatives = 0;
    o->stress = stress >= 0 ? (csub_reduce_stress)stress : CSUB_STRESS_SPLIT;
    o->critical_modes = 0;
    o->stress_pairs = CSUB_PAIRS_AUTO;
  }
}

/* The load case the basis is built with: the static states' one if there are static
 * modes (it must exist), otherwise that case if the model has it (so Ψᵀp is the path
 * load of a reduced path study), else none. */
static const char *basis_load_case(const csub_model *model, const csub_model_substructure *sub,
                                   const csub_reduce_options *o)
{
  if (o->static_modes > 0) return sub->reduction.load_case;
  for (int k = 0; k < model->n_load_cases; k++)
    if (strcmp(model->load_cases[k].name, sub->reduction.load_case) == 0)
      return sub->reduction.load_case;
  return NULL;
}

/* ------------------------------------------------------------ basis key */

/* Canonical text of the inputs, fed to SHA-256 piece by piece: numbers round-trip exact
 * (%.17g), every item tagged, so different inputs never give the same text. */
static void key_put(sha256_ctx *h, const char *fmt, ...)
{
  char buf[1200];
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (k < 0) return;
  sha256_update(h, buf, (size_t)k < sizeof buf ? (size_t)k : sizeof buf - 1);
  sha256_update(h, "\n", 1);
}

static int key_file(csub_context *ctx, sha256_ctx *h, const char *path)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot read the mesh file", path);
  char buf[8192];
  size_t n, total = 0;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
    sha256_update(h, buf, n);
    total += n;
  }
  fclose(f);
  key_put(h, "file-bytes %zu", total);
  return CSUB_OK;
}

int csub_study_reduce_key(csub_context *ctx, const csub_model *model, int isub, int stress,
                          char key[65])
{
  if (!model || !key || isub < 0 || isub >= model->n_substructures || stress < -1 ||
      stress > CSUB_STRESS_SPLIT)
    return CSUB_EINVAL;
  const csub_model_substructure *sub = &model->substructures[isub];
  csub_reduce_options o;
  options_of(&sub->reduction, stress, &o);
  sha256_ctx h;
  sha256_init(&h);
  /* version of the basis construction: bump when a change of the reduce room alters
   * the basis of the same inputs, so old cache files are rebuilt */
  key_put(&h, "corosub-basis-key 3");
  const csub_mesh_spec *m = &sub->mesh;
  key_put(&h, "mesh %d %.17g %.17g %.17g %.17g %.17g %.17g %d %d %d %d %d %d", (int)m->kind,
          m->radius, m->length, m->width, m->angle, m->hole_angle,
          m->grading == 0 ? 1.0 : m->grading, m->n_circ, m->n_axial, m->n1, m->n2, m->half,
          m->quarter);
  if (m->kind == CSUB_MESH_GMSH) {
    int rc = key_file(ctx, &h, m->path);
    if (rc) return rc;
  }
  /* the placement x -> o + R x: a rotation about an axis through every interface node
   * keeps the interfaces' positions below but turns the mesh, and R orients the
   * canonical natural modes (red_build_placed) */
  const csub_real *po = m->place_origin, *pr = m->place_rotation;
  if (m->placed)
    key_put(&h,
            "placement %.17g %.17g %.17g | %.17g %.17g %.17g %.17g %.17g %.17g %.17g "
            "%.17g %.17g",
            po[0], po[1], po[2], pr[0], pr[1], pr[2], pr[3], pr[4], pr[5], pr[6], pr[7], pr[8]);
  else
    key_put(&h, "placement none");
  key_put(&h, "element %d mass_lumped %d", (int)sub->element, sub->mass_lumped);
  const csub_model_material *mat = &model->materials[sub->material_index];
  key_put(&h, "material %.17g %.17g %.17g", mat->young, mat->poisson, mat->density);
  const csub_model_beam_section *sec = &sub->section;
  key_put(&h, "section %.17g | %.17g %.17g %.17g %.17g %.17g %.17g | %.17g %.17g %.17g",
          sub->thickness, sec->area, sec->iy, sec->iz, sec->torsion_j, sec->shear_area_y,
          sec->shear_area_z, sec->orientation[0], sec->orientation[1], sec->orientation[2]);
  for (int i = 0; i < sub->n_bcs; i++) {
    const csub_model_bc *bc = &sub->bcs[i];
    key_put(&h, "bc %d %s %u %d", (int)bc->kind, bc->set, bc->dofs, bc->normal_axis);
  }
  /* interfaces: node set and reference point (the system node's position), with the point
   * masses on that node (part of M: natural modes, M-orthonormalization, M̄) */
  for (int i = 0; i < sub->n_interfaces; i++) {
    const csub_model_interface *it = &sub->interfaces[i];
    const csub_real *x = model->nodes[it->node_index].position;
    key_put(&h, "interface %d %s %.17g %.17g %.17g", i, it->set, x[0], x[1], x[2]);
    for (int k = 0; k < model->n_point_masses; k++) {
      const csub_model_point_mass *pm = &model->point_masses[k];
      if (pm->node_index != it->node_index) continue;
      key_put(&h, "point_mass %.17g %.17g %.17g %.17g", pm->mass, pm->inertia[0], pm->inertia[1],
              pm->inertia[2]);
    }
  }
  key_put(&h, "reduction %d %d %d %.17g %d %d %d", o.natural_modes, o.static_modes,
          o.modal_derivatives, o.d_factor, (int)o.stress, o.critical_modes, (int)o.static_source);
  /* split 2: the mixed stress space with the linear stresses of every column (the
   * earlier split without them is a different model); tied and condensed keys unchanged */
  /* split 3: the stress space with the second-order stresses of pairs of columns (issue
   * 21); `split-stress 2` files (no pairs) are a different model */
  if (o.stress == CSUB_STRESS_SPLIT)
    key_put(&h, "split-stress 3 pairs %d %d", (int)o.stress_pairs, o.stress_pair_natural);
  /* the load case: static states (±p) and Ψᵀp */
  const char *lcname = basis_load_case(model, sub, &o);
  for (int k = 0; lcname && k < model->n_load_cases; k++) {
    const csub_model_load_case *lc = &model->load_cases[k];
    if (strcmp(lc->name, lcname) != 0) continue;
    key_put(&h, "load_case %.17g %.17g %d", lc->sign, lc->factor, lc->n_items);
    for (int i = 0; i < lc->n_items; i++) {
      const csub_model_load_item *it = &lc->items[i];
      int at = -1; /* nodal loads act through the interface of their node */
      for (int j = 0; j < sub->n_interfaces && it->kind == CSUB_LOAD_NODAL; j++)
        if (sub->interfaces[j].node_index == it->node_index) at = j;
      if (it->kind != CSUB_LOAD_NODAL && it->substructure_index != isub) continue;
      key_put(&h, "load %d %d %s %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d", (int)it->kind, at,
              it->kind == CSUB_LOAD_SET_FORCE ? it->set : "", it->force[0], it->force[1],
              it->force[2], it->moment[0], it->moment[1], it->moment[2], it->pressure,
              it->follower);
    }
  }
  sha256_hex(&h, key);
  return CSUB_OK;
}

/* The content-addressed copy of a basis: <outputs.basis_cache>/<sub>.basis-<key16>.csubred,
 * found by any caller whatever cache file it names (e.g. one file per model hash). */
static int store_path(const csub_model *model, int isub, const char *key, char *buf, size_t size)
{
  char dir[CSUB_MODEL_PATH_MAX + 16];
  cache_dir(model, dir, sizeof dir);
  int k =
      snprintf(buf, size, "%s/%s.basis-%.16s.csubred", dir, model->substructures[isub].name, key);
  return k < 0 || (size_t)k >= size ? CSUB_ERANGE : CSUB_OK;
}

/* Load `file` if it holds the basis of `key`; 1 if loaded. */
static int try_cache(csub_context *ctx, const char *file, const char *key, csub_reduced **out)
{
  FILE *f = fopen(file, "rb");
  if (f == NULL) return 0;
  fclose(f);
  char hash[65] = "";
  csub_reduced *red = NULL;
  if (csub_reduced_load(ctx, file, &red, hash) == CSUB_OK && strcmp(hash, key) == 0) {
    *out = red;
    return 1;
  }
  csub_reduced_free(&red);
  csub_context_clear_error(ctx);
  return 0;
}

static int write_basis(csub_context *ctx, const csub_reduced *red, const char *file,
                       const char *key, const char *name)
{
  char dir[2048];
  snprintf(dir, sizeof dir, "%s", file);
  char *slash = strrchr(dir, '/');
  int rc = CSUB_OK;
  if (slash) {
    *slash = 0;
    rc = csub_mkdir_p(ctx, dir);
  }
  return rc ? rc : csub_reduced_write(ctx, red, file, key, name);
}

/* A CONDENSED or SPLIT basis of the same columns as a TIED one (the same span, the same
 * M-orthonormal columns, so the same model as a build with that formulation: CONDENSED
 * uses the displacement parts only, SPLIT also the columns' own stress parts and the pair
 * stresses of o->stress_pairs). */
static int derived_of(csub_context *ctx, const csub_reduced *tied, csub_fe_model *fe,
                      const csub_reduce_options *o, csub_reduced **out)
{
  const int n = csub_reduced_size(tied);
  csub_mode_info *info = malloc((size_t)(n > 0 ? n : 1) * sizeof *info);
  if (info == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "reduce: mode list");
  for (int i = 0; i < n; i++) info[i] = *csub_reduced_mode(tied, i);
  int rc = csub_reduced_create_with(ctx, fe, n, csub_reduced_basis(tied), info,
                                    csub_reduced_n_frame(tied), o, out);
  free(info);
  return rc;
}

int csub_study_reduce_as(csub_context *ctx, const csub_model *model, int isub, int stress,
                         const char *file, int rebuild, csub_reduced **out,
                         csub_reduce_stats *stats, int *cached)
{
  if (!model || !out) return CSUB_EINVAL;
  *out = NULL;
  if (stats) memset(stats, 0, sizeof *stats);
  if (cached) *cached = 0;
  if (isub < 0 || isub >= model->n_substructures)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "substructure %d does not exist", isub);
  if (stress < -1 || stress > CSUB_STRESS_SPLIT)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: stress formulation %d", stress);
  char def[2048], store[2048], tstore[2048], key[65], tkey[65];
  if (file == NULL) {
    int rc = csub_study_reduced_path(model, isub, def, sizeof def);
    if (rc) return CSUB_ERROR(ctx, rc, "reduce: no cache path for substructure %d", isub);
    file = def;
  }
  const csub_model_substructure *sub = &model->substructures[isub];
  csub_reduce_options o;
  options_of(&sub->reduction, stress, &o);
  o.path_corrector = model->solver.path.corrector;
  int rc = csub_study_reduce_key(ctx, model, isub, (int)o.stress, key);
  if (rc) return rc;
  int have_store =
      store_path(model, isub, key, store, sizeof store) == CSUB_OK && strcmp(store, file) != 0;
  /* a CONDENSED or SPLIT basis with static modes is made from the TIED one of the same
   * columns: the static states (two full paths) are computed once for all formulations */
  const int via_tied = o.stress != CSUB_STRESS_TIED && o.static_modes > 0;
  csub_reduced *tied = NULL;
  if (via_tied) {
    if ((rc = csub_study_reduce_key(ctx, model, isub, CSUB_STRESS_TIED, tkey)) ||
        (rc = store_path(model, isub, tkey, tstore, sizeof tstore)))
      return rc;
  }
  if (!rebuild) {
    csub_reduced *red = NULL;
    if (try_cache(ctx, file, key, &red)) {
      csub_log(ctx, 1, "reduce: cache = %s (basis key %.16s unchanged)", file, key);
    } else if (have_store && try_cache(ctx, store, key, &red)) {
      csub_log(ctx, 1, "reduce: cache = %s (basis key %.16s, shared)", store, key);
    }
    if (red) {
      *out = red;
      if (cached) *cached = 1;
      return CSUB_OK;
    }
    if (via_tied && try_cache(ctx, tstore, tkey, &tied))
      csub_log(ctx, 1, "reduce: %s basis from the tied one in %s",
               o.stress == CSUB_STRESS_SPLIT ? "split" : "condensed", tstore);
    else
      csub_log(ctx, 1, "reduce: no cached basis with key %.16s: building", key);
  }
  if (sub->n_interfaces < 1) {
    csub_reduced_free(&tied);
    return csub_model_report(ctx, CSUB_EINPUT, &sub->loc, "interfaces",
                             "a reduced substructure needs at least one interface (its frame)");
  }
  csub_study_fe *s = NULL;
  rc =
      csub_study_fe_build(ctx, model, isub, basis_load_case(model, sub, &o), CSUB_SUPPORT_FREE, &s);
  if (rc) {
    csub_reduced_free(&tied);
    return rc;
  }
  csub_reduced *red = NULL;
  /* the mesh's body axes orient the computed eigenvectors (a placed copy: the same q) */
  const csub_real *body = sub->mesh.placed ? sub->mesh.place_rotation : NULL;
  if (via_tied && tied == NULL) { /* build the tied basis first and keep it */
    csub_index pts[64];
    int ni = sub->n_interfaces < 64 ? sub->n_interfaces : 64;
    for (int i = 0; i < ni; i++) pts[i] = s->node_point[sub->interfaces[i].node_index];
    csub_reduce_options ot = o;
    ot.stress = CSUB_STRESS_TIED;
    rc = red_build_placed(ctx, s->fe, ni, pts, &ot, body, &tied, stats);
    if (rc == CSUB_OK) rc = write_basis(ctx, tied, tstore, tkey, sub->name);
  }
  if (rc == CSUB_OK && via_tied) {
    rc = derived_of(ctx, tied, s->fe, &o, &red);
  } else if (rc == CSUB_OK) {
    csub_index pts[64];
    int ni = sub->n_interfaces < 64 ? sub->n_interfaces : 64;
    for (int i = 0; i < ni; i++) pts[i] = s->node_point[sub->interfaces[i].node_index];
    rc = red_build_placed(ctx, s->fe, ni, pts, &o, body, &red, stats);
  }
  csub_reduced_free(&tied);
  csub_study_fe_free(&s);
  if (rc == CSUB_OK) rc = write_basis(ctx, red, file, key, sub->name);
  if (rc == CSUB_OK && have_store) rc = write_basis(ctx, red, store, key, sub->name);
  if (rc) {
    csub_reduced_free(&red);
    return rc;
  }
  *out = red;
  return CSUB_OK;
}

int csub_study_reduce(csub_context *ctx, const csub_model *model, int isub, const char *file,
                      int rebuild, csub_reduced **out, csub_reduce_stats *stats, int *cached)
{
  return csub_study_reduce_as(ctx, model, isub, -1, file, rebuild, out, stats, cached);
}

int csub_study_reduce_run(csub_context *ctx, const csub_model *model, const char *dir)
{
  static const char *const cols[] = {"substructure", "column", "kind", "value", "label"};
  char path[4200];
  snprintf(path, sizeof path, "%s/reduce.csv", dir);
  csub_table *table = NULL;
  csub_json *js = NULL;
  int rc = csub_table_open(ctx, path, 5, cols, &table);
  if (rc) return rc;
  if ((rc = csub_json_create(&js))) goto done;
  csub_json_string(js, "model", model->name);
  csub_json_string(js, "model_hash", model->hash);
  csub_json_string(js, "study", "reduce");
  csub_json_begin_array(js, "substructures");
  for (int isub = 0; isub < model->n_substructures && rc == CSUB_OK; isub++) {
    const char *name = model->substructures[isub].name;
    snprintf(path, sizeof path, "%s/%s.csubred", dir, name);
    csub_reduced *red = NULL;
    csub_reduce_stats st;
    int cached = 0;
    double t0 = 0.0;
    rc = csub_study_reduce(ctx, model, isub, path, 0, &red, &st, &cached);
    if (rc) break;
    char key[65] = "";
    csub_study_reduce_key(ctx, model, isub, -1, key);
    const int n = csub_reduced_size(red);
    int count[8] = {0};
    for (int i = 0; i < n && rc == CSUB_OK; i++) {
      const csub_mode_info *mi = csub_reduced_mode(red, i);
      if ((int)mi->kind >= 0 && (int)mi->kind < 8) count[mi->kind]++;
      csub_table_put_text(table, name);
      csub_table_put_int(table, i);
      csub_table_put_text(table, csub_mode_kind_name(mi->kind));
      csub_table_put_real(table, mi->value);
      csub_table_put_text(table, mi->label);
      rc = csub_table_end_row(table);
    }
    const int sk = (int)csub_reduced_stress_kind(red);
    printf("reduce: substructure = %s\nreduce: file = %s\nreduce: basis_key = %s\n"
           "reduce: cached = %s\nreduce: stress = %s\n"
           "reduce: modes = %d\nreduce: frame = %d\nreduce: constraint = %d\n"
           "reduce: natural = %d\nreduce: static = %d\nreduce: critical = %d\n"
           "reduce: derivative = %d\nreduce: stress_columns = %d\n",
           name, path, key, cached ? "true" : "false", csub_reduce_stress_name(sk), n, count[0],
           count[1], count[2], count[3], count[CSUB_MODE_CRITICAL], count[4],
           csub_reduced_stress_dim(red));
    if (!cached)
      printf("reduce: time_constraint_s = %.3f\nreduce: time_natural_s = %.3f\n"
             "reduce: time_static_s = %.3f\nreduce: time_operators_s = %.3f\n"
             "reduce: tensor_asymmetry = %.3g\n",
             st.time_constraint, st.time_natural, st.time_static, st.time_operators,
             st.tensor_asymmetry);
    if (!cached && count[3] > 0)
      printf("reduce: lambda_c = %.6g, %.6g\nreduce: deflection_c_m = %.6g, %.6g\n", st.lambda_c[0],
             st.lambda_c[1], st.deflection_c[0], st.deflection_c[1]);
    (void)t0;
    csub_json_begin_object(js, NULL);
    csub_json_string(js, "name", name);
    csub_json_string(js, "file", path);
    csub_json_string(js, "basis_key", key);
    csub_json_string(js, "stress", csub_reduce_stress_name(sk));
    csub_json_bool(js, "cached", cached);
    csub_json_int(js, "modes", n);
    csub_json_int(js, "frame", count[0]);
    csub_json_int(js, "constraint", count[1]);
    csub_json_int(js, "natural", count[2]);
    csub_json_int(js, "static", count[3]);
    csub_json_int(js, "critical", count[CSUB_MODE_CRITICAL]);
    csub_json_int(js, "derivative", count[4]);
    csub_json_int(js, "stress_columns", csub_reduced_stress_dim(red));
    csub_json_string(js, "stress_pairs",
                     csub_stress_pairs_name(model->substructures[isub].reduction.stress_pairs));
    if (!cached) {
      csub_json_real(js, "time_s",
                     st.time_constraint + st.time_natural + st.time_static + st.time_operators);
      csub_json_real_array(js, "lambda_c", 2, st.lambda_c);
      csub_json_real(js, "tensor_asymmetry", st.tensor_asymmetry);
    }
    csub_json_end_object(js);
    csub_reduced_free(&red);
  }
  csub_json_end_array(js);
  if (rc == CSUB_OK) {
    snprintf(path, sizeof path, "%s/summary.json", dir);
    rc = csub_json_write(ctx, js, path);
  }
done : {
  int crc = csub_table_close(&table, rc == CSUB_OK);
  if (rc == CSUB_OK) rc = crc;
}
  csub_json_free(&js);
  return rc;
}

int csub_study_reduced_path_problem(csub_context *ctx, const csub_model *model, int isub,
                                    csub_reduced **red, csub_reduced_path **rp,
                                    csub_path_problem *pb)
{
  if (!red || !rp || !pb) return CSUB_EINVAL;
  *red = NULL;
  *rp = NULL;
  if (!model || isub < 0 || isub >= model->n_substructures) return CSUB_EINVAL;
  /* the model's formulation (`auto`: split, as in every study) */
  int rc = csub_study_reduce_as(ctx, model, isub, -1, NULL, 0, red, NULL, NULL);
  if (rc) return rc;
  rc = csub_reduced_path_create(ctx, *red, rp, pb);
  if (rc) csub_reduced_free(red);
  return rc;
}

int csub_study_reduced_modes(csub_context *ctx, const csub_model *model, int isub, int n_modes,
                             csub_real *freq_hz)
{
  csub_reduced *red = NULL;
  int rc = csub_study_reduce(ctx, model, isub, NULL, 0, &red, NULL, NULL);
  if (rc) return rc;
  rc = csub_reduced_modes(ctx, red, n_modes, freq_hz, NULL);
  csub_reduced_free(&red);
  return rc;
}
