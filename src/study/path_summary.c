/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, summary.json: the model, the load, the reduced basis, how far the path
 * got, its critical points, the states C and D and the solver's statistics. */
#include <stdio.h>

#include "study/path_run.h"

/* One critical point's object: its type (limit points only), load factor, load [N], tip
 * deflection [m] and step. */
static void critical_point(csub_json *js, const char *type, csub_real load, csub_real load_ref,
                           csub_real deflection, long step)
{
  csub_json_begin_object(js, NULL);
  if (type) csub_json_string(js, "type", type);
  csub_json_real(js, "load_factor", load / load_ref);
  csub_json_real(js, "load_N", load);
  csub_json_real(js, "tip_deflection_m", deflection);
  csub_json_int(js, "step", step);
  csub_json_end_object(js);
}

int csub_study_path_summary(ps_run *r, int rc)
{
  if (r->dir == NULL) return rc;
  const csub_study_path_result *res = r->res;
  char file[4200];
  csub_json *js = NULL;
  int jrc = csub_json_create(&js);
  if (jrc == CSUB_OK) {
    csub_json_string(js, "model", r->model->name);
    csub_json_string(js, "model_hash", r->model->hash);
    csub_json_string(js, "study", "path");
    csub_json_string(js, "load_case", r->lc->name);
    csub_json_int(js, "load_sign", r->applied_sign);
    csub_json_string(js, "branch_requested", r->branch ? "secondary" : "primary");
    csub_json_real(js, "load_ref_N", r->load_ref);
    csub_json_real(js, "lambda_ref", r->lambda_ref);
    csub_json_int(js, "unknowns", r->reduced ? r->m : r->n);
    const csub_model_reduction *rd = &r->model->substructures[r->isub].reduction;
    const char *kind = r->reduced ? csub_reduction_kind_name(rd->kind) : NULL;
    csub_json_string(js, "reduction", kind ? kind : "full");
    if (r->reduced) {
      const int sk = (int)csub_reduced_stress_kind(r->red);
      int cnt_k[8] = {0};
      const int nb = csub_reduced_size(r->red);
      for (int i = 0; i < nb; i++) {
        const csub_mode_info *mi = csub_reduced_mode(r->red, i);
        if ((int)mi->kind >= 0 && (int)mi->kind < 8) cnt_k[mi->kind]++;
      }
      char key[65] = "";
      csub_study_reduce_key(r->ctx, r->model, r->isub, (int)csub_reduced_stress_kind(r->red), key);
      csub_json_int(js, "full_unknowns", r->n);
      csub_json_begin_object(js, "basis");
      csub_json_string(js, "stress", csub_reduce_stress_name(sk));
      csub_json_int(js, "modes", nb);
      csub_json_int(js, "frame", cnt_k[CSUB_MODE_FRAME]);
      csub_json_int(js, "constraint", cnt_k[CSUB_MODE_CONSTRAINT]);
      csub_json_int(js, "natural", cnt_k[CSUB_MODE_NATURAL]);
      csub_json_int(js, "static", cnt_k[CSUB_MODE_STATIC]);
      csub_json_int(js, "critical", cnt_k[CSUB_MODE_CRITICAL]);
      csub_json_int(js, "derivative", cnt_k[CSUB_MODE_DERIVATIVE]);
      /* the split model's stress space Σ (m columns; a caller's stress-only columns) */
      csub_json_int(js, "stress_columns",
                    csub_reduced_stress_dim(r->red) + cnt_k[CSUB_MODE_STRESS]);
      csub_json_string(js, "stress_pairs", csub_stress_pairs_name(rd->stress_pairs));
      csub_json_string(js, "key", key);
      csub_json_bool(js, "cached", r->bcached);
      csub_json_real(js, "time_s", r->btime);
      if (!r->bcached)
        csub_json_real(js, "build_time_s",
                       r->bstats.time_constraint + r->bstats.time_natural + r->bstats.time_static +
                           r->bstats.time_operators);
      csub_json_string(js, "state_files",
                       "expanded z of the fe model with all interfaces "
                       "free (the basis' fe model)");
      csub_json_end_object(js);
    }
    csub_json_string(js, "stop", res->stop);
    csub_json_bool(js, "complete", rc == CSUB_OK);
    if (rc != CSUB_OK) csub_json_string(js, "error", csub_context_last_error(r->ctx));
    csub_json_int(js, "points", res->n_points);
    csub_json_real(js, "max_load", res->max_load);
    csub_json_begin_array(js, "limit_points");
    for (int i = 0; i < res->n_limit; i++)
      critical_point(js, res->limit_is_max[i] ? "max" : "min", res->limit_load[i], r->load_ref,
                     res->limit_deflection[i], r->lim_step[i]);
    csub_json_end_array(js);
    csub_json_begin_array(js, "bifurcation_points");
    for (int i = 0; i < res->n_bifurcation; i++)
      critical_point(js, NULL, res->bifurcation_load[i], r->load_ref,
                     res->bifurcation_deflection[i], r->bif_step[i]);
    csub_json_end_array(js);
    int fbif = 0, fk = 0;
    if (csub_study_path_first_critical(res, &fbif, &fk)) { /* the load a user is given */
      csub_json_begin_object(js, "first_critical");
      csub_json_string(js, "type",
                       fbif                    ? "bifurcation"
                       : res->limit_is_max[fk] ? "limit_max"
                                               : "limit_min");
      csub_json_real(js, "load_N", fbif ? res->bifurcation_load[fk] : res->limit_load[fk]);
      csub_json_real(js, "tip_deflection_m",
                     fbif ? res->bifurcation_deflection[fk] : res->limit_deflection[fk]);
      csub_json_int(js, "step", fbif ? r->bif_step[fk] : r->lim_step[fk]);
      csub_json_end_object(js);
    }
    csub_json_real(js, "max_ovalization", res->max_ovalization);
    csub_json_real(js, "max_ovalization_x_m", res->max_ovalization_x);
    if (res->have_c) {
      csub_json_begin_object(js, "state_C");
      csub_json_string(js, "file", "state_C.bin");
      csub_json_real(js, "load_N", res->lambda_c * r->load_ref);
      csub_json_real(js, "tip_deflection_m", res->deflection_c);
      csub_json_end_object(js);
    }
    if (res->have_d) {
      csub_json_begin_object(js, "state_D");
      csub_json_string(js, "file", "state_D.bin");
      csub_json_real(js, "load_N", res->lambda_d * r->load_ref);
      csub_json_real(js, "tip_deflection_m", res->deflection_d);
      csub_json_real(js, "d_factor", r->d_factor);
      csub_json_end_object(js);
    }
    csub_json_int(js, "newton_iters", r->pr.newton_iters);
    csub_json_int(js, "failed_steps", r->pr.failed_steps);
    csub_json_int(js, "factorizations", r->pr.factorizations);
    csub_json_string(js, "factorization", csub_factor_backend_name(r->pr.backend));
    csub_json_bool(js, "unstable_count_exact", r->pr.inertia);
    csub_json_string(js, "corrector",
                     r->pr.corrector == CSUB_PATH_CORRECTOR_MODIFIED ? "modified" : "full");
    csub_json_real(js, "time_s", res->time_s);
    snprintf(file, sizeof file, "%s/summary.json", r->dir);
    jrc = csub_json_write(r->ctx, js, file);
  }
  csub_json_free(&js);
  return rc == CSUB_OK ? jrc : rc;
}
