/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub path`, each point: the named outputs (monitor point, ovalization), its row of
 * path.csv, its VTU state, the states C and D and the caller's point callback. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study/path_run.h"

const char *const csub_study_path_out_names[PS_N_OUT] = {
    "tip_ux_m",   "tip_uy_m",   "tip_uz_m",    "tip_rx_rad",
    "tip_ry_rad", "tip_rz_rad", "ovalization", "ovalization_x_m"};

const char *const csub_study_path_csv_cols[PS_N_COLS] = {"step",
                                                         "branch",
                                                         "load_factor",
                                                         "load_N",
                                                         "arc_length",
                                                         "tip_ux_m",
                                                         "tip_uy_m",
                                                         "tip_uz_m",
                                                         "tip_rx_rad",
                                                         "tip_ry_rad",
                                                         "tip_rz_rad",
                                                         "ovalization",
                                                         "ovalization_x_m",
                                                         "deflection_m",
                                                         "det_sign",
                                                         "unstable_parity",
                                                         "n_unstable",
                                                         "eig_min",
                                                         "newton_iters",
                                                         "point_type"};

/* The fe state of path unknowns x: x itself (full model) or the expanded z = Ψq, with
 * the stresses condensed element by element for a CONDENSED basis (the state that model
 * represents) and for a SPLIT basis (stresses recovered from the displacements; the
 * model's own stresses are their projection on its stress space); the last expansion is kept (outputs and point callback share it). NULL
 * on failure. */
const csub_real *csub_study_path_full_state(ps_run *r, const csub_real *x)
{
  if (r->red == NULL) return x;
  if (r->have_xlast && memcmp(x, r->xlast, (size_t)r->m * sizeof *x) == 0) return r->zx;
  r->have_xlast = 0;
  if (csub_reduced_path_expand(r->rp, x, r->q)) return NULL;
  int rc = csub_reduced_stress_kind(r->red) != CSUB_STRESS_TIED
               ? csub_reduced_expand_condensed(r->ctx, r->red, r->s->fe, r->q, r->zx)
               : csub_reduced_expand(r->red, r->q, r->zx);
  if (rc) return NULL;
  memcpy(r->xlast, x, (size_t)r->m * sizeof *x);
  r->have_xlast = 1;
  return r->zx;
}

/* Named outputs: the monitor point's 6 values and the largest ovalization of the tube's
 * rings with its axial position (csub_ovalization_measure; NaN without rings). */
int csub_study_path_outputs(void *user, const csub_real *z, csub_real lambda, csub_real *v)
{
  (void)lambda;
  ps_run *r = user;
  if ((z = csub_study_path_full_state(r, z)) == NULL) return CSUB_ERECOVERABLE;
  int rc = csub_fe_expand(r->s->fe, z, r->u6);
  if (rc) return CSUB_ERECOVERABLE;
  for (int k = 0; k < 6; k++) v[k] = r->u6[6 * r->mon_point + k];
  csub_ovalization_measure(&r->oval, csub_mesh_coordinates(r->s->mesh), r->u6, &v[6], &v[7]);
  return 0;
}

/* state_<point>.vtu (FieldData: point, load factor, load, tip deflection) and path.pvd
 * of every state in the folder, the point number as its time. */
static int write_vtu(ps_run *r, long step, const csub_real *z, csub_real lambda, csub_real load,
                     csub_real deflection)
{
  if (r->dir == NULL || r->vtu_every < 0) return CSUB_OK;
  int rc = csub_study_shape_to_nodes(r->s, z, r->u6, r->u3);
  if (rc) return rc;
  char path[4200];
  snprintf(path, sizeof path, "%s/state_%04ld.vtu", r->dir, step);
  csub_vtu_value fd[4] = {{"point", (csub_real)step},
                          {"load_factor", lambda},
                          {"load_N", load},
                          {"tip_deflection_m", deflection}};
  csub_study_cells c;
  rc = csub_study_cells_fill(r->ctx, r->s, z, &c);
  if (rc == CSUB_OK)
    rc = csub_vtu_write_ex(r->ctx, path, r->s->mesh, r->u3, c.n_point, c.point, c.n_cell, c.cell, 4,
                           fd);
  csub_study_cells_free(&c);
  return rc ? rc : csub_study_vtu_series(r->ctx, r->dir, "state", "path.pvd");
}

int csub_study_path_point(void *user, const csub_path_point *pt_in)
{
  ps_run *r = user;
  if (pt_in->step == 1 && !(r->first_ds > 0)) r->first_ds = pt_in->ds;
  csub_path_point pt_full = *pt_in; /* reduced model: the expanded state */
  if ((pt_full.z = csub_study_path_full_state(r, pt_in->z)) == NULL)
    return CSUB_ERROR(r->ctx, CSUB_ECONV,
                      "path: expansion of the reduced state at point %ld "
                      "failed",
                      pt_in->step);
  const csub_path_point *pt = &pt_full;
  csub_study_path_result *res = r->res;
  const csub_real *v = pt->outputs;
  csub_study_path_sample smp = {.step = pt->step,
                                .type = csub_path_point_type_name(pt->type),
                                .lambda = pt->lambda,
                                .load = pt->lambda * r->load_ref,
                                .arc = pt->arc,
                                .newton_iters = pt->newton_iters,
                                .det_sign = pt->det_sign,
                                .n_unstable = pt->n_unstable,
                                .ovalization = v[6],
                                .ovalization_x = v[7],
                                .z = pt->z};
  memcpy(smp.tip, v, 6 * sizeof *v);
  smp.deflection = r->mon_sign * v[r->mon_comp];
  /* det_sign = (−1)^(n_unstable + n_stress) for the mixed saddle-point tangent; a reduced
   * tangent has no stress unknowns (CONDENSED, TIED) or the SPLIT stress columns */
  csub_fe_counts cnt;
  csub_fe_counts_get(r->s->fe, &cnt);
  csub_index nst = r->red ? r->inner.n_stress : cnt.stress;
  smp.unstable_parity = pt->det_sign == 0 ? -1 : (int)(((pt->det_sign < 0 ? 1 : 0) + nst) % 2);
  if (isfinite(v[6]) &&
      (!isfinite(res->max_ovalization) || fabs(v[6]) > fabs(res->max_ovalization))) {
    res->max_ovalization = v[6];
    res->max_ovalization_x = v[7];
  }
  res->n_points++;
  /* progress by deflection (the path stops at max_deflection) or by points */
  const double max_pts = r->model->solver.path.max_points,
               max_defl = r->model->solver.path.max_deflection;
  double frac = max_pts > 0 ? (double)pt->step / max_pts : 0;
  if (max_defl > 0 && fabs(smp.deflection) / max_defl > frac)
    frac = fabs(smp.deflection) / max_defl;
  char eta[96];
  csub_log(r->ctx, 1,
           "path: point = %ld, lambda = %.6g, load_N = %.6g, tip = %.6g, "
           "type = %s, iters = %d%s",
           pt->step, pt->lambda, smp.load, smp.deflection, smp.type, pt->newton_iters,
           csub_study_progress(eta, sizeof eta, r->wall0, frac));
  int rc = CSUB_OK;
  if (r->resume_csv && pt->type == CSUB_PATH_START) {
    rc = csub_study_path_resume_rows(r, r->resume_csv, pt->step - 1);
    remove(r->resume_csv);
    r->resume_csv = NULL;
    if (rc) return rc;
    csub_study_path_restore_states(r);
  }
  if (r->table) {
    csub_table_put_int(r->table, pt->step);
    csub_table_put_int(r->table, pt->branch);
    csub_table_put_real(r->table, pt->lambda);
    csub_table_put_real(r->table, smp.load);
    csub_table_put_real(r->table, pt->arc);
    for (int k = 0; k < PS_N_OUT; k++) csub_table_put_real(r->table, v[k]);
    csub_table_put_real(r->table, smp.deflection);
    csub_table_put_int(r->table, pt->det_sign);
    csub_table_put_int(r->table, smp.unstable_parity);
    csub_table_put_int(r->table, pt->n_unstable);
    csub_table_put_real(r->table, pt->eig_min);
    csub_table_put_int(r->table, pt->newton_iters);
    csub_table_put_text(r->table, smp.type);
    rc = csub_table_end_row(r->table);
  }
  int critical = pt->type == CSUB_PATH_LIMIT_MAX || pt->type == CSUB_PATH_LIMIT_MIN ||
                 pt->type == CSUB_PATH_BIFURCATION;
  if (rc == CSUB_OK && (critical || (r->vtu_every > 0 && pt->step % r->vtu_every == 0)))
    rc = write_vtu(r, pt->step, pt->z, pt->lambda, smp.load, smp.deflection);
  if (rc == CSUB_OK) rc = csub_study_path_capture(r, pt, smp.deflection);
  r->last_step = pt->step;
  r->last_lambda = pt->lambda;
  if (rc) return rc;
  if (r->opts->point_cb && r->opts->point_cb(r->opts->point_user, &smp)) return 1;
  return 0;
}
