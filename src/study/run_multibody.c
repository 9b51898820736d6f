/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run` for models whose frames are free: reduced substructures as flexible bodies of csub_rigid. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "corosub/study.h"
#include "study/run_mb_checkpoint.h"
#include "study/run_summary.h"
#include "study/study_impl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Each substructure (reduced: model1, model2 or custom) becomes a flexible body whose
 * frame is its first interface's node (docs/dynamics.md "Free frames"); a system node
 * is then either a body's frame or an interface of a body (an fe point). Joints of the
 * model (clamp, revolute, spherical; to ground or between nodes) become rigid joints
 * (frame to frame/ground) or flexible joints (through an interface); a node shared by
 * several substructures clamps them together. Gravity and Rayleigh damping (of the
 * elastic coordinates) apply. No prescribed motion:
 * models with a prescribed_rotation joint are run by run.c.
 */

enum { MB_MAX_SUBS = CSUB_MB_MAX_SUBS };

typedef struct attach {
  csub_index body;  /* −1: not attached */
  csub_index point; /* −1: the body's frame */
} attach;

int csub_study_run_multibody_applies(const struct csub_model *model)
{
  if (!model || model->n_substructures < 1) return 0;
  for (int i = 0; i < model->n_substructures; i++)
    if (model->substructures[i].reduction.kind == CSUB_REDUCTION_FULL ||
        model->substructures[i].n_interfaces < 1)
      return 0;
  for (int j = 0; j < model->n_joints; j++)
    if (model->joints[j].kind == CSUB_JOINT_PRESCRIBED_ROTATION) return 0;
  return 1;
}

/* Where system node nd sits: the first substructure that has it as its frame or an
 * interface (k-th attachment: the k-th such substructure). */
static attach node_attach(const csub_model *model, csub_study_fe *const *sfe,
                          const csub_index *body, int nd, int k)
{
  attach a = {-1, -1};
  for (int i = 0; i < model->n_substructures; i++) {
    const csub_model_substructure *sub = &model->substructures[i];
    for (int f = 0; f < sub->n_interfaces; f++) {
      if (sub->interfaces[f].node_index != nd) continue;
      if (k-- > 0) break;
      a.body = body[i];
      a.point = f == 0 ? -1 : sfe[i]->node_point[nd];
      return a;
    }
  }
  return a;
}

static int add_link(csub_context *ctx, csub_rigid *sys, csub_rigid_joint_kind kind, attach a,
                    attach b, const csub_real point[3], const csub_real axis[3])
{
  if (a.point < 0 && b.point < 0) {
    csub_rigid_joint_desc d = {.kind = kind, .body_a = a.body, .body_b = b.body};
    memcpy(d.point, point, sizeof d.point);
    memcpy(d.axis, axis, sizeof d.axis);
    return csub_rigid_add_joint(sys, &d, NULL);
  }
  if (a.point < 0 && b.body >= 0) { /* the interface side first (no effect on the rows) */
    attach t = a;
    a = b, b = t;
  }
  csub_rigid_flex_joint_desc d = {
      .kind = kind, .body_a = a.body, .point_a = a.point, .body_b = b.body, .point_b = b.point};
  memcpy(d.point, point, sizeof d.point);
  memcpy(d.axis, axis, sizeof d.axis);
  (void)ctx;
  return csub_rigid_add_flex_joint(sys, &d, NULL);
}

/* Unwrapped angle about axis a of a body starting at the identity. */
static csub_real axis_angle(const csub_real R[9], const csub_real a[3], csub_real prev)
{
  csub_real sn = 0.5 * ((R[7] - R[5]) * a[0] + (R[2] - R[6]) * a[1] + (R[3] - R[1]) * a[2]);
  csub_real c = 0.5 * (R[0] + R[4] + R[8] - 1), ang = atan2(sn, c);
  while (ang - prev > M_PI) ang -= 2 * M_PI;
  while (ang - prev < -M_PI) ang += 2 * M_PI;
  return ang;
}

/* VTU series of one substructure: the deformed mesh in inertial axes,
 * Y = x + R (X − O + u) with u from z = Ψ q (frame columns 0), and u itself. */
typedef struct vtu_series {
  csub_pvd *pvd;
  csub_real *qf, *z, *work6, *disp, *def;
  char stem[80];
} vtu_series;

static void vtu_free(csub_context *ctx, vtu_series *v)
{
  if (v->pvd) csub_pvd_close(ctx, &v->pvd);
  free(v->qf), free(v->z), free(v->work6), free(v->disp), free(v->def);
  memset(v, 0, sizeof *v);
}

static int vtu_open(csub_context *ctx, const char *dir, const csub_model *model, int isub,
                    const csub_study_fe *sf, const csub_reduced *red, vtu_series *v)
{
  char path[4200];
  const char *name = model->substructures[isub].name;
  snprintf(v->stem, sizeof v->stem, "%s", model->n_substructures == 1 ? "state" : name);
  if (model->n_substructures == 1)
    snprintf(path, sizeof path, "%s/run.pvd", dir);
  else
    snprintf(path, sizeof path, "%s/run_%s.pvd", dir, name);
  int rc = csub_pvd_open(ctx, path, &v->pvd);
  if (rc) return rc;
  csub_index nn = csub_mesh_n_nodes(sf->mesh);
  v->qf = calloc((size_t)csub_reduced_size(red), sizeof *v->qf);
  v->z = malloc((size_t)csub_reduced_n_full(red) * sizeof *v->z);
  v->work6 = malloc((size_t)csub_fe_n_points(sf->fe) * 6 * sizeof *v->work6);
  v->disp = malloc((size_t)nn * 3 * sizeof *v->disp);
  v->def = malloc((size_t)nn * 3 * sizeof *v->def);
  if (!v->qf || !v->z || !v->work6 || !v->disp || !v->def)
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "run: out of memory");
  return CSUB_OK;
}

static int vtu_snapshot(csub_context *ctx, const char *dir, const csub_rigid *sys, csub_index body,
                        const csub_study_fe *sf, const csub_reduced *red, const csub_real O[3],
                        int k, csub_real t, vtu_series *v)
{
  const int nf = csub_reduced_n_frame(red);
  int rc = csub_rigid_flex_coords(sys, body, v->qf + nf, NULL);
  if (rc == CSUB_OK) rc = csub_reduced_expand(red, v->qf, v->z);
  if (rc == CSUB_OK) rc = csub_fe_expand(sf->fe, v->z, v->work6);
  if (rc) return rc;
  csub_real x[3], R[9];
  csub_rigid_body_state(sys, body, x, R, NULL, NULL);
  const csub_real *X = csub_mesh_coordinates(sf->mesh);
  csub_index nn = csub_mesh_n_nodes(sf->mesh);
  for (csub_index i = 0; i < nn; i++) {
    csub_real r[3], g[3];
    for (int c = 0; c < 3; c++) {
      v->def[3 * i + c] = v->work6[6 * i + c];
      r[c] = X[3 * i + c] - O[c] + v->work6[6 * i + c];
    }
    csub_so3_rotate(R, r, g);
    for (int c = 0; c < 3; c++) v->disp[3 * i + c] = x[c] + g[c] - X[3 * i + c];
  }
  char rel[128], path[4400];
  snprintf(rel, sizeof rel, "vtu/%s_%05d.vtu", v->stem, k);
  snprintf(path, sizeof path, "%s/%s", dir, rel);
  csub_vtu_field f = {"deformation_in_frame_m", 3, v->def};
  csub_vtu_value fd[1] = {{"TimeValue", t}};
  rc = csub_vtu_write_ex(ctx, path, sf->mesh, v->disp, 1, &f, 0, NULL, 1, fd);
  if (rc == CSUB_OK) rc = csub_pvd_add(ctx, v->pvd, t, rel);
  return rc;
}

/* Axis of the first revolute joint on substructure i's frame or interfaces (else the first
 * revolute joint's, else z): the angle column of that body. */
static const csub_real *body_axis(const csub_model *model, int isub)
{
  static const csub_real z[3] = {0, 0, 1};
  const csub_real *first = NULL;
  const csub_model_substructure *sub = &model->substructures[isub];
  for (int j = 0; j < model->n_joints; j++) {
    const csub_model_joint *mj = &model->joints[j];
    if (mj->kind != CSUB_JOINT_REVOLUTE) continue;
    if (!first) first = mj->axis;
    for (int f = 0; f < sub->n_interfaces; f++)
      if (sub->interfaces[f].node_index == mj->node_index ||
          sub->interfaces[f].node_index == mj->other_index)
        return mj->axis;
  }
  return first ? first : z;
}

int csub_study_run_multibody(csub_context *ctx, const struct csub_model *model, const char *dir)
{
  return csub_study_run_multibody_ex(ctx, model, dir, NULL);
}

int csub_study_run_multibody_ex(csub_context *ctx, const struct csub_model *model, const char *dir,
                                const struct csub_run_options *ropt)
{
  static const char *const base_cols[] = {
      "time_s",    "tip_ux_m",       "tip_uy_m",  "tip_uz_m",  "frame_angle_rad",
      "frame_x_m", "frame_y_m",      "frame_z_m", "kinetic_J", "potential_J",
      "strain_J",  "energy_error_J", "steps"};
  enum { NBASE = 13, NCOL_MAX = NBASE + MB_MAX_SUBS };
  const double wall0 = csub_wall_seconds();
  if (!model || !dir) return CSUB_EINVAL;
  csub_run_options ro;
  if (ropt)
    ro = *ropt;
  else
    csub_run_options_default(&ro);
  const int ns = model->n_substructures;
  if (ns > MB_MAX_SUBS)
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL, "%s: run: more than %d substructures", model->path,
                      MB_MAX_SUBS);
  csub_reduced *red[MB_MAX_SUBS] = {0};
  csub_study_fe *sfe[MB_MAX_SUBS] = {0};
  csub_index body[MB_MAX_SUBS];
  const csub_real *axis_of[MB_MAX_SUBS];
  char col_names[MB_MAX_SUBS][96];
  const char *cols[NCOL_MAX];
  int ncol = NBASE;
  for (int c = 0; c < NBASE; c++) cols[c] = base_cols[c];
  for (int i = 0; i < ns; i++) {
    snprintf(col_names[i], sizeof col_names[i], "angle_%s_rad", model->substructures[i].name);
    cols[ncol++] = col_names[i];
    axis_of[i] = body_axis(model, i);
  }
  csub_rigid *sys = NULL;
  csub_table *table = NULL;
  vtu_series vs[MB_MAX_SUBS];
  memset(vs, 0, sizeof vs);
  csub_mb_progress pr = {.ns = ns}; /* what a checkpoint carries besides the state */
  int rc = CSUB_OK, reached = 0, stopped = 0, no_summary = 0;
  for (int i = 0; rc == CSUB_OK && i < ns; i++) {
    rc = csub_study_reduce(ctx, model, i, NULL, 0, &red[i], NULL, NULL);
    if (rc == CSUB_OK) rc = csub_study_fe_build(ctx, model, i, NULL, CSUB_SUPPORT_FREE, &sfe[i]);
  }
  csub_rigid_options o = {
      .rtol = model->solver.rtol, .atol = model->solver.atol, .max_step = model->solver.max_step};
  if (model->solver.max_steps > 0) o.max_steps = model->solver.max_steps;
  if (model->has_gravity) memcpy(o.gravity, model->gravity, sizeof o.gravity);
  if (rc == CSUB_OK) rc = csub_rigid_create(ctx, &o, &sys);
  for (int i = 0; rc == CSUB_OK && i < ns; i++) {
    const csub_model_substructure *sub = &model->substructures[i];
    csub_rigid_flex_desc d = {
        .reduced = red[i], .fe = sfe[i]->fe, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    csub_study_rayleigh(model, &d.damping_alpha, &d.damping_beta);
    /* the fe model is in placed (global) coordinates: the frame starts at the identity */
    const csub_real *O = model->nodes[sub->interfaces[0].node_index].position;
    memcpy(d.origin, O, sizeof d.origin);
    memcpy(d.position, O, sizeof d.position);
    rc = csub_rigid_add_flex_body(sys, &d, &body[i]);
  }
  /* nodes shared by several substructures: clamped together */
  for (int nd = 0; rc == CSUB_OK && nd < model->n_nodes; nd++) {
    attach a0 = node_attach(model, sfe, body, nd, 0);
    const csub_real z[3] = {0, 0, 1};
    for (int k = 1; rc == CSUB_OK && a0.body >= 0; k++) {
      attach ak = node_attach(model, sfe, body, nd, k);
      if (ak.body < 0) break;
      rc = add_link(ctx, sys, CSUB_RIGID_CLAMP, a0, ak, model->nodes[nd].position, z);
    }
  }
  const csub_real *angle_axis = NULL;
  csub_index angle_body = ns > 0 ? body[0] : 0;
  for (int j = 0; rc == CSUB_OK && j < model->n_joints; j++) {
    const csub_model_joint *mj = &model->joints[j];
    csub_rigid_joint_kind kind = mj->kind == CSUB_JOINT_CLAMP      ? CSUB_RIGID_CLAMP
                                 : mj->kind == CSUB_JOINT_REVOLUTE ? CSUB_RIGID_REVOLUTE
                                                                   : CSUB_RIGID_SPHERICAL;
    attach a = node_attach(model, sfe, body, mj->node_index, 0);
    attach b = {CSUB_RIGID_GROUND, -1};
    if (mj->other_index >= 0) b = node_attach(model, sfe, body, mj->other_index, 0);
    if (a.body < 0 || (mj->other_index >= 0 && b.body < 0)) {
      rc = csub_model_report(ctx, CSUB_EINPUT, &mj->loc, "joints",
                             "run: joint '%s' on a node that no substructure's interface uses",
                             mj->name);
      break;
    }
    rc = add_link(ctx, sys, kind, a, b, model->nodes[mj->node_index].position, mj->axis);
    if (rc == CSUB_OK && kind == CSUB_RIGID_REVOLUTE && !angle_axis) {
      angle_axis = mj->axis;
      angle_body = a.body;
    }
  }
  /* tip output: the first relative_displacement output, else the last interface of sub 0 */
  int tip_node = -1;
  for (int i = 0; i < model->outputs.n_quantities && tip_node < 0; i++)
    if (model->outputs.quantities[i].kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT)
      tip_node = model->outputs.quantities[i].node_index;
  if (tip_node < 0 && ns > 0) {
    const csub_model_substructure *s0 = &model->substructures[0];
    tip_node = s0->interfaces[s0->n_interfaces - 1].node_index;
  }
  attach tip = {-1, -1};
  if (rc == CSUB_OK) tip = node_attach(model, sfe, body, tip_node, 0); /* sfe all built */
  if (rc == CSUB_OK) rc = csub_rigid_init(sys, 0.0);
  const csub_real t_end = model->solver.t_end;
  const csub_real dt =
      model->outputs.history_interval > 0 ? model->outputs.history_interval : t_end / 1000;
  /* the energy reference of the consistent state at t = 0 (recomputed on resume: the same
   * set-up gives the same value) */
  csub_real T0 = 0, V0 = 0;
  if (rc == CSUB_OK) {
    csub_rigid_energy(sys, &T0, &V0);
    csub_log(ctx, 1, "run: multibody = %d flexible bodies, %lld joints, state = %lld, t_end = %g s",
             ns, (long long)(csub_rigid_num_joints(sys)), (long long)csub_rigid_state_size(sys),
             t_end);
  }
  char path[4200], ckpt[4200], moved[4200];
  snprintf(ckpt, sizeof ckpt, "%s/checkpoint.bin", dir);
  snprintf(moved, sizeof moved, "%s/history.resumed-from.csv", dir);
  const double setup_s = csub_wall_seconds() - wall0;
  long k_start = 0;
  if (rc == CSUB_OK && ro.resume) {
    rc = csub_mb_checkpoint_read(ctx, sys, ckpt, &pr);
    no_summary = rc != CSUB_OK; /* keep the folder of the earlier run as it is */
    if (rc == CSUB_OK) {
      k_start = pr.k + 1;
      csub_log(ctx, 1, "run: resume = %s, t = %.9g s", ckpt, pr.t);
      rc = csub_study_history_move_aside(ctx, dir, moved);
    }
  }
  csub_real row[NCOL_MAX];
  if (rc == CSUB_OK) {
    snprintf(path, sizeof path, "%s/history.csv", dir);
    rc = csub_table_open(ctx, path, ncol, cols, &table);
  }
  if (rc == CSUB_OK && ro.resume) rc = csub_study_history_copy(ctx, moved, ncol, pr.t, table, row);
  const csub_real vtu_dt = model->outputs.vtu_interval;
  if (rc == CSUB_OK && vtu_dt > 0) {
    snprintf(path, sizeof path, "%s/vtu", dir);
    rc = csub_mkdir_p(ctx, path);
    for (int i = 0; rc == CSUB_OK && i < ns; i++) {
      rc = vtu_open(ctx, dir, model, i, sfe[i], red[i], &vs[i]);
      for (int k = 0; rc == CSUB_OK && k < (int)pr.n_vtu; k++) { /* before a resume */
        char rel[128];
        snprintf(rel, sizeof rel, "vtu/%s_%05d.vtu", vs[i].stem, k);
        rc = csub_pvd_add(ctx, vs[i].pvd, k * vtu_dt, rel);
      }
    }
  }
  long nout = (long)ceil(t_end / dt - 1e-9), next_log = 1, rows_since_ckpt = 0;
  double wall_ckpt = csub_wall_seconds(), wall_int0 = csub_wall_seconds();
  csub_real t_reached = ro.resume ? pr.t : 0;
  for (long k = k_start; rc == CSUB_OK && k <= nout; k++) {
    csub_real t = k == nout ? t_end : k * dt;
    if (k > 0 && (rc = csub_rigid_advance(sys, t))) break;
    csub_real u[6] = {0}, xo[3], R[9], T, V;
    if (tip.body >= 0 && tip.point >= 0) csub_rigid_flex_point(sys, tip.body, tip.point, u);
    csub_rigid_body_state(sys, angle_body, xo, R, NULL, NULL);
    if (angle_axis) pr.frame_angle = axis_angle(R, angle_axis, pr.frame_angle);
    csub_rigid_energy(sys, &T, &V);
    csub_rigid_stats st;
    csub_rigid_get_stats(sys, &st);
    csub_real r0[NBASE] = {t,
                           u[0],
                           u[1],
                           u[2],
                           pr.frame_angle,
                           xo[0],
                           xo[1],
                           xo[2],
                           T,
                           V,
                           csub_rigid_flex_strain(sys),
                           T + V - T0 - V0,
                           (csub_real)st.steps};
    memcpy(row, r0, sizeof r0);
    for (int i = 0; i < ns; i++) {
      csub_real Ri[9];
      csub_rigid_body_state(sys, body[i], NULL, Ri, NULL, NULL);
      pr.angle[i] = axis_angle(Ri, axis_of[i], pr.angle[i]);
      row[NBASE + i] = pr.angle[i];
    }
    pr.tip_max = fmax(pr.tip_max, sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
    pr.energy_error_max = fmax(pr.energy_error_max, fabs(T + V - T0 - V0));
    rc = csub_table_row(table, row);
    if (rc == CSUB_OK && vtu_dt > 0 && t >= pr.next_vtu - 1e-12 * t_end) {
      for (int i = 0; rc == CSUB_OK && i < ns; i++)
        rc = vtu_snapshot(ctx, dir, sys, body[i], sfe[i], red[i],
                          model->nodes[model->substructures[i].interfaces[0].node_index].position,
                          (int)pr.n_vtu, t, &vs[i]);
      pr.n_vtu += 1;
      pr.next_vtu += vtu_dt;
    }
    if (rc) break;
    t_reached = t;
    pr.k = k;
    pr.t = t;
    if (k * 10 >= next_log * nout) {
      csub_log(ctx, 1, "run: t = %.6g s, steps = %ld", t, st.steps);
      next_log = k * 10 / (nout > 0 ? nout : 1) + 1;
    }
    if (k == nout) {
      reached = 1;
      break;
    }
    /* checkpoints and stops as run.c: at output rows, the state after this row */
    rows_since_ckpt++;
    int stop_now =
        (ro.stop_time > 0 && t >= ro.stop_time * (1 - 1e-12)) || (ro.interrupt && *ro.interrupt);
    int due = (ro.checkpoint_rows > 0 && rows_since_ckpt >= ro.checkpoint_rows) ||
              (ro.checkpoint_wall > 0 && csub_wall_seconds() - wall_ckpt > ro.checkpoint_wall);
    if (stop_now || due) {
      pr.wall += csub_wall_seconds() - wall_int0;
      wall_int0 = csub_wall_seconds();
      if ((rc = csub_mb_checkpoint_write(sys, ckpt, &pr))) break;
      csub_log(ctx, 2, "run: checkpoint = %s, t = %.9g s", ckpt, t);
      wall_ckpt = csub_wall_seconds();
      rows_since_ckpt = 0;
    }
    if (stop_now) {
      stopped = 1;
      csub_log(ctx, 1, "run: stopped = t %.9g s, checkpoint %s (continue with --resume)", t, ckpt);
      break;
    }
  }
  if (table) {
    int rcc = csub_table_close(&table, rc == CSUB_OK && reached);
    if (rc == CSUB_OK) rc = rcc;
  }
  if (sys && !no_summary && csub_rigid_state_size(sys) > 0) {
    csub_rigid_stats st;
    csub_rigid_get_stats(sys, &st);
    csub_run_summary_multibody mb = {.energy_error_max_J = pr.energy_error_max,
                                     .energy_initial_J = T0 + V0,
                                     .flexible_bodies = ns,
                                     .vtu_snapshots = pr.n_vtu};
    csub_run_summary sum = {.tip_displacement_max_m = pr.tip_max,
                            .stable = reached,
                            .t_end_reached = reached,
                            .stopped = stopped,
                            .resumed = ro.resume != 0,
                            .t_reached_s = t_reached,
                            .solver = "multibody (flexible bodies on free frames)",
                            .wall_time_s = csub_wall_seconds() - wall0,
                            .setup_s = setup_s,
                            .integration_wall_s = pr.wall + (csub_wall_seconds() - wall_int0),
                            .multibody = &mb,
                            .statistics = {.steps = st.steps,
                                           .residual_evals = st.residual_evals,
                                           .jacobian_evals = st.jacobian_evals,
                                           .factorizations = st.klu_factor,
                                           .refactorizations = st.klu_refactor,
                                           .newton_iters = st.newton_iters,
                                           .newton_fails = st.newton_fails,
                                           .error_test_fails = st.error_test_fails,
                                           .refused_states = CSUB_RUN_NOT_COUNTED,
                                           .rebases = st.rebases},
                            .error = rc ? csub_context_last_error(ctx) : NULL};
    int wrc = csub_run_summary_write(ctx, dir, &sum);
    if (rc == CSUB_OK) rc = wrc;
    csub_log(ctx, 1, "run: done, steps = %ld, tip_displacement_max_m = %.6g, energy_error_J = %.3g",
             st.steps, pr.tip_max, pr.energy_error_max);
  }
  csub_rigid_free(&sys);
  for (int i = 0; i < ns; i++) vtu_free(ctx, &vs[i]);
  for (int i = 0; i < ns; i++) {
    csub_study_fe_free(&sfe[i]);
    csub_reduced_free(&red[i]);
  }
  return rc;
}
