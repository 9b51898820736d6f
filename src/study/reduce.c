/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub reduce`: a model file's substructure reduced by component mode synthesis,
 * cached in a reduced-substructure file keyed by the model hash. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/study.h"

int csub_study_reduced_path(const csub_model *model, int isub, char *buf, size_t size)
{
  if (!model || !buf || isub < 0 || isub >= model->n_substructures) return CSUB_EINVAL;
  int k = snprintf(buf, size, "results/%s-reduce/%s.csubred", model->name,
                   model->substructures[isub].name);
  return k < 0 || (size_t)k >= size ? CSUB_ERANGE : CSUB_OK;
}

static void options_of(const csub_model_reduction *r, csub_reduce_options *o)
{
  memset(o, 0, sizeof *o);
  o->natural_modes = r->natural_modes;
  o->static_modes = r->static_modes;
  o->modal_derivatives = r->modal_derivatives;
  o->d_factor = r->d_factor;
  if (r->kind == CSUB_REDUCTION_FULL) { /* `reduce` on a full model: build model 1 */
    o->natural_modes = 14;
    o->static_modes = 0;
  }
}

int csub_study_reduce(csub_context *ctx, const csub_model *model, int isub, const char *file,
                      int rebuild, csub_reduced **out, csub_reduce_stats *stats, int *cached)
{
  if (!model || !out) return CSUB_EINVAL;
  *out = NULL;
  if (stats) memset(stats, 0, sizeof *stats);
  if (cached) *cached = 0;
  char def[2048];
  if (file == NULL) {
    int rc = csub_study_reduced_path(model, isub, def, sizeof def);
    if (rc) return CSUB_ERROR(ctx, rc, "reduce: no cache path for substructure %d", isub);
    file = def;
  }
  if (isub < 0 || isub >= model->n_substructures)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "substructure %d does not exist", isub);
  const csub_model_substructure *sub = &model->substructures[isub];
  if (!rebuild) {
    FILE *f = fopen(file, "rb");
    if (f) {
      fclose(f);
      char hash[65] = "";
      csub_reduced *red = NULL;
      if (csub_reduced_load(ctx, file, &red, hash) == CSUB_OK && strcmp(hash, model->hash) == 0) {
        csub_log(ctx, 1, "reduce: cache = %s (model hash unchanged)", file);
        *out = red;
        if (cached) *cached = 1;
        return CSUB_OK;
      }
      csub_reduced_free(&red);
      csub_context_clear_error(ctx);
      csub_log(ctx, 1, "reduce: cache %s is stale or unreadable: rebuilding", file);
    }
  }
  if (sub->n_interfaces < 1)
    return csub_model_report(ctx, CSUB_EINPUT, &sub->loc, "interfaces",
                             "a reduced substructure needs at least one interface (its frame)");
  csub_reduce_options o;
  options_of(&sub->reduction, &o);
  /* the static states' load case; also loaded without static modes (if the model has
   * it) so that Ψᵀp is the reference load of a reduced path study */
  const char *lc = o.static_modes > 0 ? sub->reduction.load_case : NULL;
  for (int k = 0; lc == NULL && k < model->n_load_cases; k++)
    if (strcmp(model->load_cases[k].name, sub->reduction.load_case) == 0)
      lc = sub->reduction.load_case;
  csub_study_fe *s = NULL;
  int rc = csub_study_fe_build(ctx, model, isub, lc, CSUB_SUPPORT_FREE, &s);
  if (rc) return rc;
  csub_index pts[64];
  int ni = sub->n_interfaces < 64 ? sub->n_interfaces : 64;
  for (int i = 0; i < ni; i++) pts[i] = s->node_point[sub->interfaces[i].node_index];
  csub_reduced *red = NULL;
  rc = csub_reduce_build(ctx, s->fe, ni, pts, &o, &red, stats);
  csub_study_fe_free(&s);
  if (rc) return rc;
  char dir[2048];
  snprintf(dir, sizeof dir, "%s", file);
  char *slash = strrchr(dir, '/');
  if (slash) {
    *slash = 0;
    rc = csub_mkdir_p(ctx, dir);
  }
  if (rc == CSUB_OK) rc = csub_reduced_write(ctx, red, file, model->hash, sub->name);
  if (rc) {
    csub_reduced_free(&red);
    return rc;
  }
  *out = red;
  return CSUB_OK;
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
    const int n = csub_reduced_size(red);
    int count[7] = {0};
    for (int i = 0; i < n && rc == CSUB_OK; i++) {
      const csub_mode_info *mi = csub_reduced_mode(red, i);
      if ((int)mi->kind >= 0 && (int)mi->kind < 7) count[mi->kind]++;
      csub_table_put_text(table, name);
      csub_table_put_int(table, i);
      csub_table_put_text(table, csub_mode_kind_name(mi->kind));
      csub_table_put_real(table, mi->value);
      csub_table_put_text(table, mi->label);
      rc = csub_table_end_row(table);
    }
    printf("reduce: substructure = %s\nreduce: file = %s\nreduce: cached = %s\n"
           "reduce: modes = %d\nreduce: frame = %d\nreduce: constraint = %d\n"
           "reduce: natural = %d\nreduce: static = %d\nreduce: derivative = %d\n",
           name, path, cached ? "true" : "false", n, count[0], count[1], count[2], count[3],
           count[4]);
    if (!cached)
      printf("reduce: time_constraint_s = %.3f\nreduce: time_natural_s = %.3f\n"
             "reduce: time_static_s = %.3f\nreduce: time_operators_s = %.3f\n"
             "reduce: tensor_asymmetry = %.3g\n",
             st.time_constraint, st.time_natural, st.time_static, st.time_operators,
             st.tensor_asymmetry);
    if (!cached && count[3] > 0)
      printf("reduce: lambda_c = %.6g, %.6g\nreduce: deflection_c_m = %.6g, %.6g\n",
             st.lambda_c[0], st.lambda_c[1], st.deflection_c[0], st.deflection_c[1]);
    (void)t0;
    csub_json_begin_object(js, NULL);
    csub_json_string(js, "name", name);
    csub_json_string(js, "file", path);
    csub_json_bool(js, "cached", cached);
    csub_json_int(js, "modes", n);
    csub_json_int(js, "frame", count[0]);
    csub_json_int(js, "constraint", count[1]);
    csub_json_int(js, "natural", count[2]);
    csub_json_int(js, "static", count[3]);
    csub_json_int(js, "derivative", count[4]);
    if (!cached) {
      csub_json_real(js, "time_s", st.time_constraint + st.time_natural + st.time_static +
                                       st.time_operators);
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
done:
  {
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
  int rc = csub_study_reduce(ctx, model, isub, NULL, 0, red, NULL, NULL);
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
