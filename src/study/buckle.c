/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub buckle`: linear buckling load factors of the static load case. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/output.h"
#include "corosub/study.h"
#include "study/study_impl.h"

int csub_study_buckle(csub_context *ctx, const csub_model *model, const char *dir)
{
  static const char *const cols[] = {"substructure", "mode", "load_factor"};
  const char *load_case = model->solver.path.load_case;
  int n_req = 6;
  csub_table *table = NULL;
  csub_study_fe *s = NULL;
  csub_real *factors = NULL, *shapes = NULL, *all = NULL;
  int n_all = 0;
  char path[4200];
  snprintf(path, sizeof path, "%s/buckling.csv", dir);
  int rc = csub_table_open(ctx, path, 3, cols, &table);
  if (rc) return rc;
  for (int isub = 0; isub < model->n_substructures && rc == CSUB_OK; isub++) {
    rc = csub_study_fe_build(ctx, model, isub, load_case, CSUB_SUPPORT_JOINTS_FIXED, &s);
    if (rc) break;
    csub_index nu = csub_fe_n_unknowns(s->fe);
    factors = malloc((size_t)n_req * sizeof *factors);
    shapes = malloc((size_t)n_req * (size_t)nu * sizeof *shapes);
    csub_real *grown = realloc(all, (size_t)(n_all + n_req) * sizeof *all);
    if (grown) all = grown;
    if (factors == NULL || shapes == NULL || grown == NULL) {
      rc = CSUB_ENOMEM;
      break;
    }
    csub_log(ctx, 1, "buckle: substructure = %s, load_case = %s, unknowns = %lld",
             model->substructures[isub].name, load_case, (long long)nu);
    rc = csub_fe_buckle(s->fe, n_req, factors, shapes);
    if (rc) break;
    for (int m = 0; m < n_req && rc == CSUB_OK; m++) {
      csub_table_put_text(table, model->substructures[isub].name);
      csub_table_put_int(table, m + 1);
      csub_table_put_real(table, factors[m]);
      rc = csub_table_end_row(table);
      all[n_all++] = factors[m];
    }
    if (rc == CSUB_OK)
      rc = csub_study_write_shapes(ctx, s, dir, "buckle", 3, shapes, "load_factor", factors);
    free(factors);
    factors = NULL;
    free(shapes);
    shapes = NULL;
    csub_study_fe_free(&s);
  }
  free(factors);
  free(shapes);
  csub_study_fe_free(&s);
  int crc = csub_table_close(&table, rc == CSUB_OK);
  if (rc == CSUB_OK) rc = crc;
  if (rc == CSUB_OK) {
    csub_json *js = NULL;
    rc = csub_json_create(&js);
    if (rc == CSUB_OK) {
      csub_json_string(js, "model", model->name);
      csub_json_string(js, "model_hash", model->hash);
      csub_json_string(js, "study", "buckle");
      csub_json_string(js, "load_case", load_case);
      csub_json_real_array(js, "load_factors", n_all, all);
      snprintf(path, sizeof path, "%s/summary.json", dir);
      rc = csub_json_write(ctx, js, path);
    }
    csub_json_free(&js);
  }
  free(all);
  return rc;
}
