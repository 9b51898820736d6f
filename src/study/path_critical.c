/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, the critical points: the states C (first limit maximum) and D, the
 * path's limit and bifurcation points into the result, and the message of a failure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study/path_run.h"

/* C = the first limit maximum of branch 0; D = the first later point with
 * w ≥ d_factor w_C, interpolated linearly from the point before. Files written at once,
 * so an interrupted run keeps them. */
int csub_study_path_capture(ps_run *r, const csub_path_point *pt, csub_real w)
{
  csub_study_path_result *res = r->res;
  int rc = CSUB_OK;
  if (!res->have_c && pt->type == CSUB_PATH_LIMIT_MAX && pt->branch == 0) {
    memcpy(r->zc, pt->z, (size_t)r->n * sizeof *r->zc);
    res->have_c = 1;
    res->lambda_c = pt->lambda;
    res->deflection_c = w;
    rc = csub_study_path_state_write(r, "state_C.bin", pt->z, pt->lambda, w);
  } else if (res->have_c && !res->have_d && pt->type != CSUB_PATH_LIMIT_MAX &&
             w >= r->d_factor * res->deflection_c) {
    csub_real wt = r->d_factor * res->deflection_c;
    csub_real a = r->have_last && w > r->wlast ? (wt - r->wlast) / (w - r->wlast) : 1;
    for (csub_index i = 0; i < r->n; i++)
      r->zd[i] = r->have_last ? (1 - a) * r->zlast[i] + a * pt->z[i] : pt->z[i];
    res->have_d = 1;
    res->lambda_d = r->have_last ? (1 - a) * r->last_lambda + a * pt->lambda : pt->lambda;
    res->deflection_d = wt;
    rc = csub_study_path_state_write(r, "state_D.bin", r->zd, res->lambda_d, wt);
  }
  memcpy(r->zlast, pt->z, (size_t)r->n * sizeof *r->zlast);
  r->wlast = w;
  r->have_last = 1;
  return rc;
}

int csub_study_path_collect(ps_run *r, int rc)
{
  csub_study_path_result *res = r->res;
  const csub_path_result *pr = &r->pr;
  res->stop = csub_path_stop_name(pr->stop);
  res->max_load = fmax(fabs(pr->max_load), 0) * r->load_ref;
  res->newton_iters = pr->newton_iters;
  res->failed_steps = pr->failed_steps;
  /* after the rows recovered on resume */
  res->n_limit = r->n_lim_rows;
  for (int i = 0; i < pr->n_limit && i < CSUB_PATH_MAX_CRITICAL && res->n_limit < PS_MAX_ROWS;
       i++) {
    int k = res->n_limit++;
    res->limit_load[k] = pr->limit_points[i].lambda * r->load_ref;
    res->limit_deflection[k] = r->mon_sign * pr->limit_points[i].monitor;
    res->limit_is_max[k] = pr->limit_points[i].type == CSUB_PATH_LIMIT_MAX;
    r->lim_step[k] = pr->limit_points[i].step;
  }
  res->n_bifurcation = r->n_bif_rows;
  for (int i = 0;
       i < pr->n_bifurcation && i < CSUB_PATH_MAX_CRITICAL && res->n_bifurcation < PS_MAX_ROWS;
       i++) {
    int k = res->n_bifurcation++;
    res->bifurcation_load[k] = pr->bifurcation_points[i].lambda * r->load_ref;
    res->bifurcation_deflection[k] = r->mon_sign * pr->bifurcation_points[i].monitor;
    r->bif_step[k] = pr->bifurcation_points[i].step;
  }
  for (int k = 0; k < res->n_limit && k < 16; k++) res->limit_step[k] = r->lim_step[k];
  for (int k = 0; k < res->n_bifurcation && k < 16; k++) res->bifurcation_step[k] = r->bif_step[k];
  if (rc == CSUB_OK && pr->stop == CSUB_PATH_STEP_FAILED) {
    char why[600];
    snprintf(why, sizeof why, "%s", csub_context_last_error(r->ctx));
    rc = CSUB_ERROR(r->ctx, CSUB_ECONV,
                    "path: the step after point %ld (lambda = %.6g, load = "
                    "%.6g N) failed below the smallest arc length; last solver message: %s",
                    r->last_step, r->last_lambda, r->last_lambda * r->load_ref,
                    why[0] ? why : "none");
  } else if (rc != CSUB_OK && rc != CSUB_ENOMEM) {
    char why[600];
    snprintf(why, sizeof why, "%s", csub_context_last_error(r->ctx));
    rc = CSUB_ERROR(r->ctx, rc, "path: failed after point %ld (lambda = %.6g): %s", r->last_step,
                    r->last_lambda, why);
  }
  return rc;
}
