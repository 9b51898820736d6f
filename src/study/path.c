/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`: the model's static equilibrium path (seed Figs. 2, 5-7) with path.csv,
 * VTU states, summary.json, the saved states C and D, checkpoints and resume; of the full
 * fe model or, with `reduction` other than full, of the reduced substructure. One tracing
 * in the order of its jobs (path_run.h names the files that do them). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study/path_run.h"

/* Trace the path. sign: 0 keeps the load case's sign, ±1 replaces it. reduced: trace
 * the reduced substructure (reduction != full). zc, zd receive the states (zd may stay
 * unset). */
static int trace(csub_context *ctx, const csub_model *model, int isub, int sign, int reduced,
                 const char *dir, const csub_study_path_options *opts_in,
                 csub_study_path_result *res, csub_real *zc_out, csub_real *zd_out)
{
  static const csub_study_path_options defaults = {0};
  memset(res, 0, sizeof *res);
  res->max_ovalization = res->max_ovalization_x = NAN;
  res->stop = "none";
  const int lci = model->solver.path.load_case_index;
  if (lci < 0 || lci >= model->n_load_cases)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: path: solver.path.load_case '%s' is not a load "
                      "case of the model (expected a key of `loads:`)",
                      model->path, model->solver.path.load_case);
  ps_run r = {.ctx = ctx,
              .model = model,
              .lc = &model->load_cases[lci],
              .isub = isub,
              .reduced = reduced,
              .dir = dir,
              .opts = opts_in ? opts_in : &defaults,
              .res = res,
              .wall0 = csub_wall_seconds()};
  int rc = csub_study_path_setup(&r, sign);
  if (rc == CSUB_OK) rc = csub_study_path_open(&r);
  if (rc == CSUB_OK) {
    rc = csub_study_path_march(&r);
    rc = csub_study_path_collect(&r, rc);
    if (r.table) {
      int crc = csub_table_close(&r.table, rc == CSUB_OK);
      if (rc == CSUB_OK) rc = crc;
    }
    rc = csub_study_path_summary(&r, rc);
    if (zc_out && res->have_c) memcpy(zc_out, r.zc, (size_t)r.n * sizeof *zc_out);
    if (zd_out && res->have_d) memcpy(zd_out, r.zd, (size_t)r.n * sizeof *zd_out);
  }
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "path: workspace");
  csub_study_path_release(&r);
  return rc;
}

int csub_study_path(csub_context *ctx, const csub_model *model, const char *dir,
                    const csub_study_path_options *opts, csub_study_path_result *result)
{
  if (model == NULL) return CSUB_EINVAL;
  if (model->n_substructures < 1)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "%s: path: the model has no substructure", model->path);
  csub_study_path_result local;
  const int reduced = model->substructures[0].reduction.kind != CSUB_REDUCTION_FULL;
  return trace(ctx, model, 0, 0, reduced, dir, opts, result ? result : &local, NULL, NULL);
}

int csub_study_path_states(csub_context *ctx, const csub_model *model, int isub, int sign,
                           csub_index n, csub_real *z_C, csub_real *z_D,
                           csub_study_path_result *result)
{
  if (model == NULL || z_C == NULL) return CSUB_EINVAL;
  if (sign != 1 && sign != -1)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "path states: sign must be +1 or -1, got %d", sign);
  if (isub < 0 || isub >= model->n_substructures)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "path states: substructure %d does not exist", isub);
  csub_study_path_result local, *res = result ? result : &local;
  csub_study_path_options o = {.vtu_every = -1};
  /* n is checked before the (costly) trace by a build of the same substructure */
  csub_study_fe *s = NULL;
  int rc = csub_study_fe_build(ctx, model, isub, model->solver.path.load_case,
                               CSUB_SUPPORT_JOINTS_FIXED, &s);
  if (rc) return rc;
  csub_index nu = csub_fe_n_unknowns(s->fe);
  csub_study_fe_free(&s);
  if (nu != n)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "path states: n = %lld, but the substructure has %lld "
                      "unknowns",
                      (long long)n, (long long)nu);
  rc = trace(ctx, model, isub, sign, 0, NULL, &o, res, z_C, z_D);
  if (rc) return rc;
  if (!res->have_c || (z_D && !res->have_d))
    return CSUB_ERROR(ctx, CSUB_ECONV, "path states: the %cP path ended (%s) before state %s%s",
                      sign > 0 ? '+' : '-', res->stop, res->have_c ? "D" : "C",
                      res->have_c ? " (the path snaps back: the deflection falls after the "
                                    "limit point, so it never reaches d_factor times C's)"
                                  : "");
  return CSUB_OK;
}

int csub_study_path_first_critical(const csub_study_path_result *r, int *is_bifurcation, int *index)
{
  if (!r) return 0;
  long best = -1;
  int bif = 0, at = -1;
  for (int k = 0; k < r->n_limit && k < 16; k++)
    if (best < 0 || r->limit_step[k] < best) best = r->limit_step[k], bif = 0, at = k;
  for (int k = 0; k < r->n_bifurcation && k < 16; k++)
    if (best < 0 || r->bifurcation_step[k] < best) best = r->bifurcation_step[k], bif = 1, at = k;
  if (at < 0) return 0;
  if (is_bifurcation) *is_bifurcation = bif;
  if (index) *index = at;
  return 1;
}
