/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`: the maneuver's dynamics with IDA; history.csv, VTU/PVD series, summary.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "corosub/dyn.h"
#include "corosub/output.h"
#include "corosub/so3.h"
#include "corosub/study.h"

static double wall_now(void)
{
  struct timespec ts; /* C11 wall clock */
  timespec_get(&ts, TIME_UTC);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int model_law(void *user, csub_real t, csub_real out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

/* What the run needs from the model: the drive joint, the frame, the tip output. */
typedef struct run_setup {
  const csub_model_joint *drive;
  const csub_model_motion *motion;
  int tip_node;      /* model node of the tip output */
  int component;     /* -1 magnitude, else 0..2 */
  csub_real share;   /* modelled fraction (symmetry) */
} run_setup;

static int check_model(csub_context *ctx, const csub_model *model, run_setup *rs)
{
  memset(rs, 0, sizeof *rs);
  rs->tip_node = -1;
  rs->component = -1;
  if (model->n_substructures != 1)
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL,
                      "%s: run: %d substructures; this version runs one substructure "
                      "(several coupled by joints: issue #6, free frames and joints)",
                      model->path, model->n_substructures);
  const csub_model_substructure *sub = &model->substructures[0];
  if (sub->reduction.kind != CSUB_REDUCTION_FULL)
    return csub_model_report(ctx, CSUB_EUNAVAIL, &sub->reduction.loc, "reduction",
                             "run needs `reduction: full` in this version (reduced "
                             "substructures plug into dyn's substructure interface once "
                             "issue #5 provides them)");
  if (sub->n_interfaces < 1)
    return csub_model_report(ctx, CSUB_EINPUT, &sub->loc, "interfaces",
                             "run needs an interface: the first one carries the frame");
  int frame_node = sub->interfaces[0].node_index;
  for (int i = 0; i < model->n_joints; i++) {
    const csub_model_joint *j = &model->joints[i];
    if (j->kind == CSUB_JOINT_PRESCRIBED_ROTATION && j->other_index < 0 &&
        j->node_index == frame_node && rs->drive == NULL) {
      rs->drive = j;
      continue;
    }
    return csub_model_report(ctx, CSUB_EUNAVAIL, &j->loc, "joints",
                             "run supports one prescribed_rotation joint to ground on the "
                             "first interface's node '%s' and no other joints in this version",
                             model->nodes[frame_node].name);
  }
  if (rs->drive == NULL || rs->drive->motion_index < 0)
    return csub_model_report(ctx, CSUB_EUNAVAIL, &sub->loc, "joints",
                             "run needs a prescribed_rotation joint on node '%s' (free "
                             "frames are not in this version)",
                             model->nodes[frame_node].name);
  rs->motion = &model->motions[rs->drive->motion_index];
  for (int i = 0; i < model->outputs.n_quantities && rs->tip_node < 0; i++) {
    const csub_model_output *o = &model->outputs.quantities[i];
    if (o->kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT) {
      rs->tip_node = o->node_index;
      rs->component = o->component;
    }
  }
  if (rs->tip_node < 0) rs->tip_node = sub->interfaces[sub->n_interfaces - 1].node_index;
  rs->share = 1;
  for (int i = 0; i < sub->n_bcs; i++) {
    if (sub->bcs[i].kind != CSUB_BC_SYMMETRY) continue;
    int a = sub->bcs[i].normal_axis;
    const csub_real *ax = rs->motion->axis;
    if (fabs(fabs(ax[a]) - 1) > 1e-9)
      return csub_model_report(ctx, CSUB_EINPUT, &sub->bcs[i].loc, "boundary",
                               "a symmetry plane needs the drive axis along its normal (the "
                               "motion stays symmetric): expected the motion's axis along %c",
                               "xyz"[a]);
    rs->share *= 0.5;
  }
  return CSUB_OK;
}

/* VTU of the deformed structure in the inertial frame: Y = O + T_0 (X − O + u). */
static int write_vtu(csub_context *ctx, const csub_study_fe *s, const csub_real *y,
                     const csub_dyn_frame_motion *fm, csub_real psi, const char *dir, int k,
                     csub_pvd *pvd, csub_real t, csub_real *work6, csub_real *disp, csub_real *def)
{
  int rc = csub_fe_expand(s->fe, y, work6);
  if (rc) return rc;
  csub_real th[3] = {psi * fm->axis[0], psi * fm->axis[1], psi * fm->axis[2]}, R[9];
  csub_so3_exp(th, R);
  const csub_real *X = csub_mesh_coordinates(s->mesh);
  csub_index nn = csub_mesh_n_nodes(s->mesh);
  for (csub_index i = 0; i < nn; i++) {
    csub_real r[3], g[3];
    for (int c = 0; c < 3; c++) {
      def[3 * i + c] = work6[6 * i + c];
      r[c] = X[3 * i + c] - fm->origin[c] + work6[6 * i + c];
    }
    csub_so3_rotate(R, r, g);
    for (int c = 0; c < 3; c++) disp[3 * i + c] = fm->origin[c] + g[c] - X[3 * i + c];
  }
  char rel[64], path[4200];
  snprintf(rel, sizeof rel, "vtu/state_%05d.vtu", k);
  snprintf(path, sizeof path, "%s/%s", dir, rel);
  csub_vtu_field f = {"deformation_in_frame_m", 3, def};
  rc = csub_vtu_write(ctx, path, s->mesh, disp, 1, &f, 0, NULL);
  if (rc == CSUB_OK) rc = csub_pvd_add(ctx, pvd, t, rel);
  return rc;
}

static csub_real tip_measure(const run_setup *rs, const csub_real u[3])
{
  if (rs->component >= 0 && rs->component < 3) return fabs(u[rs->component]);
  return sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

int csub_study_run(csub_context *ctx, const struct csub_model *model, const char *dir)
{
  static const char *const cols[] = {
      "time_s",         "tip_ux_m",           "tip_uy_m",      "tip_uz_m",
      "hub_angle_rad",  "hub_rate_rad_per_s", "hub_accel_rad_per_s2",
      "hub_torque_Nm",  "kinetic_J",          "strain_J",      "work_external_J",
      "step_s",         "order",              "newton_iters"};
  enum { NCOL = 14 };
  double wall0 = wall_now();
  run_setup rs;
  int rc = check_model(ctx, model, &rs);
  if (rc) return rc;
  if (model->damping_alpha != 0 || model->damping_beta != 0)
    csub_log(ctx, 1, "run: warning = Rayleigh damping is not implemented in this version; "
                     "the run is undamped");
  csub_study_fe *s = NULL;
  csub_dyn *d = NULL;
  csub_table *table = NULL;
  csub_pvd *pvd = NULL;
  csub_json *js = NULL;
  csub_real *work6 = NULL, *disp = NULL, *def = NULL;
  rc = csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
  if (rc) return rc;
  csub_dyn_frame_motion fm;
  memset(&fm, 0, sizeof fm);
  memcpy(fm.axis, rs.motion->axis, sizeof fm.axis);
  memcpy(fm.origin, model->nodes[rs.drive->node_index].position, sizeof fm.origin);
  fm.eval = model_law;
  fm.user = (void *)rs.motion;
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = model->solver.rtol;
  o.atol = model->solver.atol;
  o.max_step = model->solver.max_step;
  o.initial_step = model->solver.initial_step;
  o.max_steps = model->solver.max_steps;
  o.share = rs.share;
  o.tip_point = s->node_point[rs.tip_node];
  if (o.tip_point < 0) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s: run: output node '%s' is not attached to the "
                    "substructure", model->path, model->nodes[rs.tip_node].name);
    goto done;
  }
  csub_real Xt[3], dist = 0;
  csub_fe_point_coords(s->fe, o.tip_point, Xt);
  for (int c = 0; c < 3; c++) dist += (Xt[c] - fm.origin[c]) * (Xt[c] - fm.origin[c]);
  o.tip_bound = 0.25 * sqrt(dist);
  if (model->has_gravity) memcpy(o.gravity, model->gravity, sizeof o.gravity);
  rc = csub_dyn_create(ctx, s->fe, &fm, &o, &d);
  if (rc) goto done;
  csub_log(ctx, 1, "run: unknowns = %lld, state = %lld, t_end = %g s, tip_bound_m = %g",
           (long long)csub_dyn_n_coords(d), (long long)csub_dyn_n_state(d),
           model->solver.t_end, o.tip_bound);
  char path[4200];
  snprintf(path, sizeof path, "%s/history.csv", dir);
  rc = csub_table_open(ctx, path, NCOL, cols, &table);
  if (rc) goto done;
  csub_real vtu_dt = model->outputs.vtu_interval;
  csub_index nn = csub_mesh_n_nodes(s->mesh);
  if (vtu_dt > 0) {
    snprintf(path, sizeof path, "%s/vtu", dir);
    if ((rc = csub_mkdir_p(ctx, path))) goto done;
    snprintf(path, sizeof path, "%s/run.pvd", dir);
    if ((rc = csub_pvd_open(ctx, path, &pvd))) goto done;
    work6 = malloc((size_t)csub_fe_n_points(s->fe) * 6 * sizeof *work6);
    disp = malloc((size_t)nn * 3 * sizeof *disp);
    def = malloc((size_t)nn * 3 * sizeof *def);
    if (!work6 || !disp || !def) {
      rc = CSUB_ENOMEM;
      goto done;
    }
  }
  rc = csub_dyn_init(d, 0.0, NULL, NULL);
  if (rc) goto done;
  csub_real t_end = model->solver.t_end;
  csub_real dt = model->outputs.history_interval > 0 ? model->outputs.history_interval
                                                     : t_end / 1000;
  long n_out = (long)ceil(t_end / dt - 1e-9);
  csub_real tip_max = 0, tip_mag_max = 0, torque_max = 0, t_reached = 0;
  int event = CSUB_DYN_REACHED, n_vtu = 0;
  csub_real next_vtu = 0, next_log = 0.1 * t_end;
  double wall_log = wall_now();
  for (long k = 0; k <= n_out; k++) {
    csub_real t = k == n_out ? t_end : (csub_real)k * dt, tr = 0;
    if (k > 0) {
      rc = csub_dyn_advance(d, t, &tr, &event);
      if (rc) break;
      t = tr;
    }
    csub_dyn_quantities q;
    if ((rc = csub_dyn_get_quantities(d, &q))) break;
    csub_dyn_stats st;
    csub_dyn_get_stats(d, &st);
    csub_real row[NCOL] = {q.t, q.tip[0], q.tip[1], q.tip[2], q.psi, q.rate, q.accel,
                           q.torque, q.kinetic / rs.share, q.strain / rs.share,
                           q.work / rs.share, st.last_step, st.last_order,
                           (csub_real)st.newton_iters};
    if ((rc = csub_table_row(table, row))) break;
    t_reached = q.t;
    tip_max = fmax(tip_max, tip_measure(&rs, q.tip));
    tip_mag_max = fmax(tip_mag_max, sqrt(q.tip[0] * q.tip[0] + q.tip[1] * q.tip[1] +
                                         q.tip[2] * q.tip[2]));
    torque_max = fmax(torque_max, fabs(q.torque));
    if (pvd && q.t >= next_vtu - 1e-12 * t_end) {
      const csub_real *y;
      csub_dyn_state(d, &y, NULL);
      if ((rc = write_vtu(ctx, s, y, &fm, q.psi, dir, n_vtu++, pvd, q.t, work6, disp, def)))
        break;
      next_vtu += vtu_dt;
    }
    if (q.t >= next_log || wall_now() - wall_log > 10 || event != CSUB_DYN_REACHED) {
      csub_log(ctx, 1, "run: t = %.6g s, steps = %ld, h = %.3g s, order = %d, tip_m = %.6g",
               q.t, st.steps, st.last_step, st.last_order, tip_measure(&rs, q.tip));
      next_log = q.t + 0.1 * t_end;
      wall_log = wall_now();
    }
    if (event != CSUB_DYN_REACHED) break;
  }
  int reached = rc == CSUB_OK && event == CSUB_DYN_REACHED && t_reached >= t_end * (1 - 1e-12);
  int stable = reached && tip_mag_max < o.tip_bound;
  if (event == CSUB_DYN_TIP_BOUND)
    csub_log(ctx, 1, "run: event = tip displacement reached the bound %g m at t = %.6g s",
             o.tip_bound, t_reached);
  char errmsg[1024] = "";
  if (rc) snprintf(errmsg, sizeof errmsg, "%s", csub_context_last_error(ctx));
  int rc_close = csub_table_close(&table, rc == CSUB_OK);
  if (rc == CSUB_OK) rc = rc_close;
  /* summary, also after a failure */
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  if (csub_json_create(&js) == CSUB_OK) {
    csub_json_real(js, "tip_displacement_max_m", tip_max);
    csub_json_real(js, "tip_displacement_magnitude_max_m", tip_mag_max);
    csub_json_bool(js, "stable", stable);
    csub_json_string(js, "stable_criterion",
                     "reached t_end and |tip displacement| < 0.25 x distance frame origin-tip");
    csub_json_real(js, "tip_bound_m", o.tip_bound);
    csub_json_bool(js, "t_end_reached", reached);
    csub_json_real(js, "t_reached_s", t_reached);
    csub_json_real(js, "hub_torque_max_Nm", torque_max);
    csub_json_real(js, "wall_time_s", wall_now() - wall0);
    csub_json_int(js, "unknowns", (long long)csub_dyn_n_coords(d));
    csub_json_begin_object(js, "statistics");
    csub_json_int(js, "steps", st.steps);
    csub_json_int(js, "residual_evals", st.residual_evals);
    csub_json_int(js, "jacobian_evals", st.jacobian_evals);
    csub_json_int(js, "klu_factorizations", st.jacobian_evals);
    csub_json_int(js, "newton_iters", st.newton_iters);
    csub_json_int(js, "newton_fails", st.newton_fails);
    csub_json_int(js, "error_test_fails", st.error_test_fails);
    csub_json_int(js, "refused_states", st.bad_states);
    csub_json_end_object(js);
    if (errmsg[0]) csub_json_string(js, "error", errmsg);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rj = csub_json_write(ctx, js, path);
    if (rc == CSUB_OK) rc = rj;
  }
  csub_log(ctx, 1,
           "run: steps = %ld, residual_evals = %ld, jacobian_evals = %ld, newton_iters = %ld, "
           "wall_time_s = %.3f, tip_displacement_max_m = %.6g, stable = %s",
           st.steps, st.residual_evals, st.jacobian_evals, st.newton_iters, wall_now() - wall0,
           tip_max, stable ? "true" : "false");
done:
  if (table) csub_table_close(&table, 0);
  if (pvd) {
    int rp = csub_pvd_close(ctx, &pvd);
    if (rc == CSUB_OK) rc = rp;
  }
  csub_json_free(&js);
  free(work6);
  free(disp);
  free(def);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  return rc;
}
