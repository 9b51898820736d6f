/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`, output: history.csv, the VTU/PVD series and summary.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/so3.h"
#include "study/run_impl.h"
#include "study/run_summary.h"

static const char *const base_cols[CSUB_RUN_NBASE] = {"time_s",
                                                      "tip_ux_m",
                                                      "tip_uy_m",
                                                      "tip_uz_m",
                                                      "hub_angle_rad",
                                                      "hub_rate_rad_per_s",
                                                      "hub_accel_rad_per_s2",
                                                      "hub_torque_Nm",
                                                      "kinetic_J",
                                                      "strain_J",
                                                      "work_external_J",
                                                      "step_s",
                                                      "order",
                                                      "newton_iters",
                                                      "tangent_lowest_eig_per_s2",
                                                      "tangent_det_sign",
                                                      "dissipated_J",
                                                      "tangent_unstable_count"};

void csub_run_output_columns(csub_run *r)
{
  for (int c = 0; c < CSUB_RUN_NBASE; c++) r->cols[c] = base_cols[c];
  r->ncol = CSUB_RUN_NBASE;
}

int csub_run_output_open(csub_run *r)
{
  csub_context *ctx = r->ctx;
  const char *dir = r->dir;
  char path[4200], moved[4200];
  int rc;
  r->row = calloc((size_t)r->ncol, sizeof *r->row);
  if (r->row == NULL) return CSUB_ENOMEM;
  snprintf(moved, sizeof moved, "%s/history.resumed-from.csv", dir);
  if (r->ro.resume && (rc = csub_study_history_move_aside(ctx, dir, moved))) return rc;
  snprintf(path, sizeof path, "%s/history.csv", dir);
  if ((rc = csub_table_open(ctx, path, r->ncol, r->cols, &r->table))) return rc;
  if (r->ro.resume && (rc = csub_study_history_copy(ctx, moved, r->ncol, r->p.t, r->table, r->row)))
    return rc;
  r->vtu_dt = r->model->outputs.vtu_interval;
  csub_index nn = csub_mesh_n_nodes(r->s->mesh);
  if (r->vtu_dt > 0) {
    snprintf(path, sizeof path, "%s/vtu", dir);
    if ((rc = csub_mkdir_p(ctx, path))) return rc;
    snprintf(path, sizeof path, "%s/run.pvd", dir);
    if ((rc = csub_pvd_open(ctx, path, &r->pvd))) return rc;
    r->work6 = malloc((size_t)csub_fe_n_points(r->s->fe) * 6 * sizeof *r->work6);
    r->disp = malloc((size_t)nn * 3 * sizeof *r->disp);
    r->def = malloc((size_t)nn * 3 * sizeof *r->def);
    if (!r->work6 || !r->disp || !r->def) return CSUB_ENOMEM;
    for (long i = 0; i < r->p.n_vtu; i++) { /* entries of the run before a resume */
      char rel[64];
      snprintf(rel, sizeof rel, "vtu/state_%05d.vtu", (int)i);
      if ((rc = csub_pvd_add(ctx, r->pvd, (csub_real)i * r->vtu_dt, rel))) return rc;
    }
  }
  if (r->reduced) {
    r->zfull = calloc((size_t)csub_fe_n_unknowns(r->s->fe), sizeof *r->zfull);
    r->qf = calloc((size_t)csub_reduced_size(r->red), sizeof *r->qf);
    if (!r->zfull || !r->qf) return CSUB_ENOMEM;
  }
  return CSUB_OK;
}

/* VTU of the deformed structure in the inertial frame: Y = O + T_0 (X − O + u). */
int csub_run_output_vtu(csub_run *r, const csub_real *z, csub_real psi, csub_real t)
{
  csub_context *ctx = r->ctx;
  const csub_study_fe *s = r->s;
  const csub_dyn_frame_motion *fm = &r->fm;
  csub_real *work6 = r->work6, *disp = r->disp, *def = r->def;
  int k = (int)r->p.n_vtu;
  int rc = csub_fe_expand(s->fe, z, work6);
  if (rc) return rc;
  csub_real th[3] = {psi * fm->axis[0], psi * fm->axis[1], psi * fm->axis[2]}, R[9];
  csub_so3_exp(th, R);
  const csub_real *X = csub_mesh_coordinates(s->mesh);
  csub_index nn = csub_mesh_n_nodes(s->mesh);
  for (csub_index i = 0; i < nn; i++) {
    csub_real rr[3], g[3];
    for (int c = 0; c < 3; c++) {
      def[3 * i + c] = work6[6 * i + c];
      rr[c] = X[3 * i + c] - fm->origin[c] + work6[6 * i + c];
    }
    csub_so3_rotate(R, rr, g);
    for (int c = 0; c < 3; c++) disp[3 * i + c] = fm->origin[c] + g[c] - X[3 * i + c];
  }
  char rel[64], path[4200];
  snprintf(rel, sizeof rel, "vtu/state_%05d.vtu", k);
  snprintf(path, sizeof path, "%s/%s", r->dir, rel);
  csub_vtu_field f = {"deformation_in_frame_m", 3, def};
  csub_vtu_value fd[2] = {{"TimeValue", t}, {"hub_angle_rad", psi}};
  csub_study_cells c;
  rc = csub_study_cells_fill(ctx, s, z, &c);
  csub_vtu_field pf[1 + CSUB_STUDY_POINTS_MAX] = {f};
  for (int i = 0; i < c.n_point; i++) pf[1 + i] = c.point[i];
  if (rc == CSUB_OK)
    rc = csub_vtu_write_ex(ctx, path, s->mesh, disp, 1 + c.n_point, pf, c.n_cell, c.cell, 2, fd);
  csub_study_cells_free(&c);
  if (rc == CSUB_OK) rc = csub_pvd_add(ctx, r->pvd, t, rel);
  return rc;
}

int csub_run_output_summary(csub_run *r, int rc, int reached, int stable, csub_real t_inst)
{
  csub_context *ctx = r->ctx;
  const csub_run_options *ro = &r->ro;
  const csub_stability *mon = &r->mon;
  const csub_run_progress *p = &r->p;
  const csub_model_substructure *sub = &r->model->substructures[0];
  char errmsg[1024] = "";
  if (rc) snprintf(errmsg, sizeof errmsg, "%s", csub_context_last_error(ctx));
  int rc_close = csub_table_close(&r->table, rc == CSUB_OK && !r->stopped);
  if (rc == CSUB_OK) rc = rc_close;
  csub_dyn_stats st;
  csub_dyn_get_stats(r->d, &st);
  csub_run_summary_frame f = {
      .tip_magnitude_max_m = p->tip_mag,
      .criterion = ro->stability,
      .meaning = ro->stability == CSUB_RUN_STABILITY_TANGENT ? csub_stability_wording
                 : ro->stability == CSUB_RUN_STABILITY_TIP
                     ? "reached t_end and |tip displacement| < bound x distance frame origin-tip"
                     : "reached t_end and the strain energy < bound",
      .dwell_s = mon->dwell,
      .bound = ro->stability_bound,
      .instability_s = t_inst,
      .unstable_longest_s = mon->longest,
      .unstable_count = p->nu_last,
      .unstable_count_max = p->nu_max,
      .post_beta_s = r->beta_post,
      .post_cutoff_hz = r->f_cut_full,
      .post_from_s = r->reduced ? NAN : p->t_switch,
      .post_error_norm = r->post_error_norm ? r->post_error_norm : "none",
      .tip_bound_m = r->o.tip_bound,
      .strain_energy_max_J = r->strain_max,
      .stopped_unstable = r->stopped_unstable,
      .unstable_since_s = mon->t_loss,
      .hub_torque_max_Nm = p->torque_max,
      .n_participation = r->n_eta,
      .eta_names = (const char(*)[16])r->eta_names,
      .eta_modes = (const char(*)[CSUB_MODE_LABEL_MAX])r->eta_modes,
      .n_crossings_listed = mon->n_cross,
      .crossings = mon->cross,
      .reduced = r->reduced,
      .crossings_total = mon->n_cross_total,
      .collapse_checks = r->sched.n_collapse_checks,
      .quasi_static = p->n_qs,
      .dynamic_switch_s = p->t_switch,
      .reduction = r->red_name,
      .basis_cached = r->cached,
      .unknowns = (long long)csub_dyn_n_coords(r->d),
      .internal_modes = r->n_eta,
      .stress_columns = r->reduced ? (long long)csub_reduced_stress_dim(r->red) : 0,
      .stress_pairs = csub_stress_pairs_name(sub->reduction.stress_pairs)};
  csub_run_summary sum = {.tip_displacement_max_m = p->tip_max,
                          .stable = stable,
                          .t_end_reached = reached,
                          .stopped = r->stopped,
                          .resumed = ro->resume != 0,
                          .t_reached_s = r->t_reached,
                          .wall_time_s = csub_wall_seconds() - r->wall0,
                          .setup_s = ro->resume ? p->setup_s : r->setup_s,
                          .integration_wall_s = r->integration_s,
                          .linear_solver = csub_dyn_linsol_name(r->o.linear_solver),
                          .frame = &f,
                          .statistics = {.steps = st.steps,
                                         .residual_evals = st.residual_evals,
                                         .jacobian_evals = st.jacobian_evals,
                                         .factorizations = st.klu_factor,
                                         .refactorizations = st.klu_refactor,
                                         .newton_iters = st.newton_iters,
                                         .newton_fails = st.newton_fails,
                                         .error_test_fails = st.error_test_fails,
                                         .refused_states = st.bad_states,
                                         .rebases = CSUB_RUN_NOT_COUNTED},
                          .error = errmsg};
  int rj = csub_run_summary_write(ctx, r->dir, &sum);
  if (rc == CSUB_OK) rc = rj;
  csub_log(ctx, 1,
           "run: steps = %ld, residual_evals = %ld, jacobian_evals = %ld, newton_iters = %ld, "
           "wall_time_s = %.3f, integration_wall_s = %.4f, tip_displacement_max_m = %.6g, "
           "stable = %s",
           st.steps, st.residual_evals, st.jacobian_evals, st.newton_iters,
           csub_wall_seconds() - r->wall0, r->integration_s, p->tip_max, stable ? "true" : "false");
  if (!stable && isfinite(t_inst))
    csub_log(ctx, 1, "run: stable = false (%s criterion): instability at t = %.6g s",
             csub_run_stability_name(ro->stability), t_inst);
  return rc;
}

int csub_run_output_close(csub_run *r, int rc, int complete)
{
  if (r->table) csub_table_close(&r->table, complete);
  if (r->pvd) {
    int rp = csub_pvd_close(r->ctx, &r->pvd);
    if (rc == CSUB_OK) rc = rp;
  }
  free(r->work6);
  free(r->disp);
  free(r->def);
  free(r->zfull);
  free(r->qf);
  free(r->row);
  r->work6 = r->disp = r->def = r->zfull = r->qf = r->row = NULL;
  return rc;
}
