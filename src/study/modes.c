/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub modes`: natural frequencies, classification, VTU shapes, summary. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/study.h"
#include "study/study_impl.h"

/* Mode shape (fe unknowns) as mesh-node displacements, n_nodes x 3. */
int csub_study_shape_to_nodes(const csub_study_fe *s, const csub_real *shape, csub_real *work6,
                              csub_real *u3)
{
  int rc = csub_fe_expand(s->fe, shape, work6);
  if (rc) return rc;
  csub_index n = csub_mesh_n_nodes(s->mesh);
  for (csub_index i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) u3[3 * i + k] = work6[6 * i + k];
  return CSUB_OK;
}

/* Write shapes (n_unknowns x n) as <prefix>_<k>.vtu, scaled so the largest nodal
 * displacement is 10 % of the structure's smallest dimension (a picture, not a result:
 * the scale is in the file's FieldData), and their collection <prefix>.pvd. */
int csub_study_write_shapes(csub_context *ctx, const csub_study_fe *s, const char *dir,
                            const char *prefix, int n, const csub_real *shapes,
                            const char *value_name, const csub_real *values)
{
  csub_index nu = csub_fe_n_unknowns(s->fe), nn = csub_mesh_n_nodes(s->mesh);
  csub_real *work6 = malloc((size_t)csub_fe_n_points(s->fe) * 6 * sizeof *work6);
  csub_real *u3 = malloc((size_t)nn * 3 * sizeof *u3);
  int rc = (work6 && u3) ? CSUB_OK : CSUB_ENOMEM;
  csub_real lo[3], hi[3];
  csub_mesh_bounding_box(s->mesh, lo, hi);
  /* the smallest extent that is not zero (a flat plate has none across it) */
  csub_real size = 0, big = 0;
  for (int k = 0; k < 3; k++) big = hi[k] - lo[k] > big ? hi[k] - lo[k] : big;
  for (int k = 0; k < 3; k++)
    if (hi[k] - lo[k] > 1e-9 * big && (size == 0 || hi[k] - lo[k] < size)) size = hi[k] - lo[k];
  for (int m = 0; m < n && rc == CSUB_OK; m++) {
    rc = csub_study_shape_to_nodes(s, shapes + (size_t)m * nu, work6, u3);
    if (rc) break;
    csub_real amax = 0;
    for (csub_index i = 0; i < 3 * nn; i++) amax = fabs(u3[i]) > amax ? fabs(u3[i]) : amax;
    csub_real scale = amax > 0 ? 0.1 * size / amax : 1;
    for (csub_index i = 0; i < 3 * nn; i++) u3[i] *= scale;
    char path[4200];
    snprintf(path, sizeof path, "%s/%s_%02d.vtu", dir, prefix, m + 1);
    csub_vtu_value fd[4] = {{"mode", m + 1},
                            {value_name, values[m]},
                            {"shape_scale", scale},
                            {"max_displacement_m", amax * scale}};
    /* the resultants of the scaled shape (linear: those of the mode times shape_scale) */
    csub_real *zs = malloc((size_t)nu * sizeof *zs);
    csub_study_cells c = {0};
    rc = zs ? CSUB_OK : CSUB_ENOMEM;
    for (csub_index i = 0; rc == CSUB_OK && i < nu; i++) zs[i] = scale * shapes[(size_t)m * nu + i];
    if (rc == CSUB_OK) rc = csub_study_cells_fill(ctx, s, zs, &c);
    if (rc == CSUB_OK)
      rc = csub_vtu_write_ex(ctx, path, s->mesh, u3, c.n_point, c.point, c.n_cell, c.cell, 4, fd);
    csub_study_cells_free(&c);
    free(zs);
  }
  if (rc == CSUB_OK) {
    char pvd[CSUB_MODEL_NAME_MAX + 16];
    snprintf(pvd, sizeof pvd, "%s.pvd", prefix);
    rc = csub_study_vtu_series(ctx, dir, prefix, pvd);
  }
  free(work6);
  free(u3);
  return rc;
}

int csub_study_modes(csub_context *ctx, const csub_model *model, const char *dir)
{
  static const char *const cols[] = {"substructure",    "mode",  "frequency_hz",
                                     "omega_rad_per_s", "class", "wave_number",
                                     "class_share"};
  int n_req = model->solver.eigen.n_modes;
  csub_real shift_hz = model->solver.eigen.shift >= 0
                           ? sqrt(model->solver.eigen.shift) / (2 * M_PI)
                           : -sqrt(-model->solver.eigen.shift) / (2 * M_PI);
  csub_real *all = NULL;
  int n_all = 0;
  csub_table *table = NULL;
  csub_study_fe *s = NULL;
  csub_real *freq = NULL, *shapes = NULL;
  char path[4200];
  snprintf(path, sizeof path, "%s/modes.csv", dir);
  int rc = csub_table_open(ctx, path, 7, cols, &table);
  if (rc) return rc;
  /* several full substructures: mode_<name>_NN.vtu and mode_<name>.pvd each (one name
   * for all would let the second overwrite the first's shapes) */
  int n_full = 0;
  for (int isub = 0; isub < model->n_substructures; isub++)
    n_full += model->substructures[isub].reduction.kind == CSUB_REDUCTION_FULL;
  for (int isub = 0; isub < model->n_substructures && rc == CSUB_OK; isub++) {
    if (model->substructures[isub].reduction.kind != CSUB_REDUCTION_FULL) {
      /* reduced substructure: Ā_lin x = ω² M̄ x, frame clamped (docs/reduction.md) */
      csub_real fr[64];
      int n = n_req < 64 ? n_req : 64;
      csub_reduced *red = NULL;
      rc = csub_study_reduce(ctx, model, isub, NULL, 0, &red, NULL, NULL);
      if (rc) break;
      /* the reduced model has n − n_frame coordinates: ask for no more (say so) */
      const int have = csub_reduced_size(red) - csub_reduced_n_frame(red);
      if (n > have) {
        fprintf(stderr,
                "modes: substructure %s: solver.eigen.n_modes = %d, but the reduced "
                "model has %d coordinates besides its frame: computing %d modes\n",
                model->substructures[isub].name, n_req, have, have);
        n = have;
      }
      csub_real *grown = realloc(all, (size_t)(n_all + (n > 0 ? n : 1)) * sizeof *all);
      if (!grown) {
        csub_reduced_free(&red);
        rc = CSUB_ENOMEM;
        break;
      }
      all = grown;
      rc = csub_reduced_modes(ctx, red, n, fr, NULL);
      csub_reduced_free(&red);
      for (int m = 0; m < n && rc == CSUB_OK; m++) {
        csub_table_put_text(table, model->substructures[isub].name);
        csub_table_put_int(table, m + 1);
        csub_table_put_real(table, fr[m]);
        csub_table_put_real(table, 2 * M_PI * fr[m]);
        csub_table_put_text(table, "reduced");
        csub_table_put_int(table, -1);
        csub_table_put_real(table, 0.0 / 0.0);
        rc = csub_table_end_row(table);
        all[n_all++] = fr[m];
      }
      continue;
    }
    rc = csub_study_fe_build(ctx, model, isub, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
    if (rc) break;
    csub_index nu = csub_fe_n_unknowns(s->fe);
    int n = n_req;
    if (2 * (csub_index)n + 2 > nu) n = (int)(nu / 2 - 1);
    freq = malloc((size_t)n * sizeof *freq);
    shapes = malloc((size_t)n * (size_t)nu * sizeof *shapes);
    csub_real *grown = realloc(all, (size_t)(n_all + n) * sizeof *all);
    if (grown) all = grown;
    if (freq == NULL || shapes == NULL || grown == NULL) {
      rc = CSUB_ENOMEM;
      break;
    }
    csub_log(ctx, 1, "modes: substructure = %s, unknowns = %lld, requested = %d",
             model->substructures[isub].name, (long long)nu, n);
    rc = csub_fe_modes(s->fe, n, shift_hz, freq, shapes);
    if (rc) break;
    for (int m = 0; m < n && rc == CSUB_OK; m++) {
      csub_fe_mode_class cls;
      int crc = csub_fe_mode_classify(s->fe, shapes + (size_t)m * nu, &cls);
      csub_table_put_text(table, model->substructures[isub].name);
      csub_table_put_int(table, m + 1);
      csub_table_put_real(table, freq[m]);
      csub_table_put_real(table, 2 * M_PI * freq[m]);
      csub_table_put_text(table, crc == CSUB_OK ? cls.label : "unclassified");
      csub_table_put_int(table, crc == CSUB_OK ? cls.wave_number : -1);
      csub_table_put_real(table, crc == CSUB_OK ? cls.share : 0.0 / 0.0);
      rc = csub_table_end_row(table);
      all[n_all++] = freq[m];
    }
    char prefix[CSUB_MODEL_NAME_MAX + 8] = "mode";
    if (n_full > 1) snprintf(prefix, sizeof prefix, "mode_%s", model->substructures[isub].name);
    if (rc == CSUB_OK)
      rc =
          csub_study_write_shapes(ctx, s, dir, prefix, n < 6 ? n : 6, shapes, "frequency_hz", freq);
    free(freq);
    freq = NULL;
    free(shapes);
    shapes = NULL;
    csub_study_fe_free(&s);
  }
  free(freq);
  free(shapes);
  csub_study_fe_free(&s);
  int crc = csub_table_close(&table, rc == CSUB_OK);
  if (rc == CSUB_OK) rc = crc;
  if (rc == CSUB_OK) {
    /* ascending over all substructures */
    for (int i = 1; i < n_all; i++)
      for (int j = i; j > 0 && all[j - 1] > all[j]; j--) {
        csub_real t = all[j];
        all[j] = all[j - 1];
        all[j - 1] = t;
      }
    csub_json *js = NULL;
    rc = csub_json_create(&js);
    if (rc == CSUB_OK) {
      csub_json_string(js, "model", model->name);
      csub_json_string(js, "model_hash", model->hash);
      csub_json_string(js, "study", "modes");
      csub_json_real_array(js, "frequencies_hz", n_all, all);
      snprintf(path, sizeof path, "%s/summary.json", dir);
      rc = csub_json_write(ctx, js, path);
    }
    csub_json_free(&js);
  }
  free(all);
  return rc;
}
