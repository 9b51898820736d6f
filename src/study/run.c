/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`: the maneuver's dynamics with IDA; history.csv, VTU/PVD series, summary.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "corosub/dyn.h"
#include "corosub/output.h"
#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "study/study_impl.h"
#include "corosub/study.h"
#include "dyn/modal.h"
#include "study/stability.h"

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
  int tip_node;    /* model node of the tip output */
  int component;   /* -1 magnitude, else 0..2 */
  csub_real share; /* modelled fraction (symmetry) */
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
static int write_vtu(csub_context *ctx, const csub_study_fe *s, const csub_real *z,
                     const csub_dyn_frame_motion *fm, csub_real psi, const char *dir, int k,
                     csub_pvd *pvd, csub_real t, csub_real *work6, csub_real *disp, csub_real *def)
{
  int rc = csub_fe_expand(s->fe, z, work6);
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
  csub_vtu_value fd[2] = {{"TimeValue", t}, {"hub_angle_rad", psi}};
  csub_study_cells c;
  rc = csub_study_cells_fill(ctx, s, z, &c);
  csub_vtu_field pf[1 + CSUB_STUDY_POINTS_MAX] = {f};
  for (int i = 0; i < c.n_point; i++) pf[1 + i] = c.point[i];
  if (rc == CSUB_OK)
    rc = csub_vtu_write_ex(ctx, path, s->mesh, disp, 1 + c.n_point, pf, c.n_cell, c.cell, 2, fd);
  csub_study_cells_free(&c);
  if (rc == CSUB_OK) rc = csub_pvd_add(ctx, pvd, t, rel);
  return rc;
}

static csub_real tip_measure(const run_setup *rs, const csub_real u[3])
{
  if (rs->component >= 0 && rs->component < 3) return fabs(u[rs->component]);
  return sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

/* The tangent at the output state: λ_1 (reduced; NaN full), the det sign and the number of
 * unstable directions (csub_dyn_tangent_unstable: the negative λ of the reduced pencil, or
 * the negative eigenvalues of a full model's symmetric tangent by the inertia of a MUMPS
 * LDLᵀ; −1 when it failed). Returns the monitor's sign: −1 unstable, +1 stable, 0 unknown.
 * A full model is judged by the count, which the det sign's parity cannot replace (two
 * negative eigenvalues give det sign +1); the det sign only when the count failed. */
static int tangent_at(csub_context *ctx, csub_dyn *d, int reduced, csub_real *lam, int *dsign,
                      long *n_unstable)
{
  if (csub_dyn_tangent_eig(d, lam, dsign) != CSUB_OK) csub_context_clear_error(ctx);
  csub_index nu = -1;
  if (csub_dyn_tangent_unstable(d, &nu) != CSUB_OK) {
    csub_context_clear_error(ctx);
    nu = -1;
  }
  *n_unstable = (long)nu;
  if (reduced || nu < 0) return *dsign;
  return nu > 0 ? -1 : 1;
}

/* β of a full model's post-critical damping (§4h): ζ = β ω / 2 = zeta at the cut-off
 * (csub_study_run_cutoff_hz), never below the model's own β; the model's when there is no
 * cut-off (solver.quasi_static_above_hz < 0). */
static int post_critical_beta(csub_context *ctx, const csub_model *model, csub_real zeta,
                              csub_real beta_model, csub_real *f_cut, csub_real *beta)
{
  int rc = csub_study_run_cutoff_hz(ctx, model, f_cut);
  if (rc) return rc;
  *beta = *f_cut > 0 ? fmax(beta_model, 2 * zeta / (2 * M_PI * *f_cut)) : beta_model;
  return CSUB_OK;
}

void csub_run_options_default(csub_run_options *o)
{
  memset(o, 0, sizeof *o);
  o->checkpoint_wall = 60;
  o->instability_dwell = CSUB_RUN_DWELL_DEFAULT;
  o->post_critical_damping = 1;
}

static const char *const stability_names[] = {"tangent", "tip", "energy"};

const char *csub_run_stability_name(int c)
{
  return c >= 0 && c <= CSUB_RUN_STABILITY_ENERGY ? stability_names[c] : NULL;
}

int csub_run_stability_parse(const char *name, int *out)
{
  for (int c = 0; name && c <= CSUB_RUN_STABILITY_ENERGY; c++)
    if (strcmp(name, stability_names[c]) == 0) {
      *out = c;
      return CSUB_OK;
    }
  return CSUB_EINPUT;
}

/* Values a checkpoint carries for the run besides the IDA state: up to X_WALL the first
 * layout (NX_V1 values, still read); then the tangent bookkeeping a resumed run needs to
 * continue as the uninterrupted one: quasi-static coordinates left (0 after the switch at
 * the first crossing; the dyn checkpoint restores the layout itself), the crossings so far
 * (summary.json lists the whole run's), the last λ_1 and det sign, the next det-sign time
 * of a full model, the start of the current unstable interval, the last row's time, the
 * time of the dynamic switch (NaN: none) and the det-sign rows added at step collapses;
 * then the verdict (third layout); then the last and largest counts of unstable directions
 * and the last det sign (fourth layout; X_DSIGN holds the monitor's sign). */
enum {
  X_K,
  X_T,
  X_TIPMAX,
  X_TIPMAG,
  X_TORQUE,
  X_NVTU,
  X_NEXTVTU,
  X_SETUP,
  X_WALL,
  NX_V1,
  X_NQS = NX_V1,
  X_NCROSS,
  X_LAM,
  X_DSIGN,
  X_DETNEXT,
  X_UNSTABLE,
  X_TPREV,
  X_TSWITCH,
  X_NCOLLAPSE,
  X_CROSS,
  NX_V2 = X_CROSS + 64 /* MAXCROSS */,
  X_LOSS = NX_V2,
  X_LONGEST,
  X_NCROSS_ALL,
  NX_V3, /* the monitor's verdict (third layout) */
  X_NUNST = NX_V3,
  X_NUNST_MAX,
  X_DSIGN_ROW,
  NX /* the count of unstable directions (fourth layout) */
};

int csub_study_run(csub_context *ctx, const struct csub_model *model, const char *dir)
{
  csub_run_options ro;
  csub_run_options_default(&ro);
  return csub_study_run_ex(ctx, model, dir, &ro);
}

int csub_study_run_ex(csub_context *ctx, const struct csub_model *model, const char *dir,
                      const csub_run_options *ropt)
{
  return csub_study_run_result(ctx, model, dir, ropt, NULL);
}

int csub_study_run_result(csub_context *ctx, const struct csub_model *model, const char *dir,
                          const csub_run_options *ropt, csub_run_result *result)
{
  static const char *const base_cols[] = {"time_s",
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
  enum { NBASE = 18, MAXETA = 64 };
  int n_qs = 0;
  double wall0 = wall_now();
  csub_run_options ro;
  if (ropt)
    ro = *ropt;
  else
    csub_run_options_default(&ro);
  if (result) {
    memset(result, 0, sizeof *result);
    result->t_instability_s = result->t_first_crossing_s = NAN;
  }
  if (csub_run_stability_name(ro.stability) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "run: unknown stability criterion %d", ro.stability);
  if (!(ro.post_critical_damping >= 0 && isfinite(ro.post_critical_damping)))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: post_critical_damping %g: expected a damping "
                      "ratio >= 0",
                      ro.post_critical_damping);
  if (!(ro.instability_dwell >= 0 && isfinite(ro.instability_dwell)))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "run: instability_dwell %g s: expected a time >= 0",
                      ro.instability_dwell);
  if (ro.stability == CSUB_RUN_STABILITY_TIP && ro.stability_bound == 0) ro.stability_bound = 0.25;
  if (ro.stability == CSUB_RUN_STABILITY_TIP &&
      !(ro.stability_bound > 0 && ro.stability_bound <= 0.25))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: stability tip: bound %g must be in (0, 0.25] (a "
                      "fraction of the tip distance; the run itself stops at 0.25)",
                      ro.stability_bound);
  if (ro.stability == CSUB_RUN_STABILITY_ENERGY && !(ro.stability_bound > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "run: stability energy needs a bound > 0 [J]");
  if (csub_study_run_multibody_applies(model))
    return csub_study_run_multibody_ex(ctx, model, dir, &ro);
  run_setup rs;
  int rc = check_model(ctx, model, &rs);
  if (rc) return rc;
  const csub_model_substructure *sub = &model->substructures[0];
  int reduced = sub->reduction.kind != CSUB_REDUCTION_FULL;
  const char *red_name = sub->reduction.kind == CSUB_REDUCTION_MODEL1   ? "model1"
                         : sub->reduction.kind == CSUB_REDUCTION_MODEL2 ? "model2"
                         : reduced                                      ? "custom"
                                                                        : "full";
  csub_study_fe *s = NULL;
  csub_dyn *d = NULL;
  csub_table *table = NULL;
  csub_pvd *pvd = NULL;
  csub_json *js = NULL;
  csub_reduced *red = NULL;
  csub_real *work6 = NULL, *disp = NULL, *def = NULL, *zfull = NULL, *qf = NULL, *row = NULL;
  int eta_coord[MAXETA], n_eta = 0, cached = 0, nf = 0;
  char eta_names[MAXETA][16], eta_modes[MAXETA][CSUB_MODE_LABEL_MAX];
  const char *cols[NBASE + MAXETA];
  if (reduced) {
    /* the basis from the cache (built on the fe model with every interface free) */
    /* one cache file per model variant (hash prefix), so meshes and strategies coexist */
    char cache[4200], def_path[4096];
    rc = csub_study_reduced_path(model, 0, def_path, sizeof def_path);
    if (rc) return CSUB_ERROR(ctx, rc, "run: no cache path for the reduced basis");
    size_t L = strlen(def_path);
    if (L > 8 && strcmp(def_path + L - 8, ".csubred") == 0) def_path[L - 8] = 0;
    snprintf(cache, sizeof cache, "%s-%.12s.csubred", def_path, model->hash);
    rc = csub_study_reduce(ctx, model, 0, cache, 0, &red, NULL, &cached);
    if (rc) return rc;
    rc = csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_FREE, &s);
  } else {
    rc = csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
  }
  if (rc) {
    csub_reduced_free(&red);
    return rc;
  }
  csub_dyn_frame_motion fm;
  memset(&fm, 0, sizeof fm);
  memcpy(fm.axis, rs.motion->axis, sizeof fm.axis);
  memcpy(fm.origin, model->nodes[rs.drive->node_index].position, sizeof fm.origin);
  fm.eval = model_law;
  fm.user = (void *)rs.motion;
  csub_dyn_options o;
  csub_study_dyn_options(model, &o);
  o.share = rs.share;
  o.dcj_lsetup = ro.dcj_lsetup;
  if (model->solver.threads > 0) o.threads = model->solver.threads;
  if (ro.threads > 0) o.threads = ro.threads;
  o.tip_point = s->node_point[rs.tip_node];
  if (o.tip_point < 0) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "%s: run: output node '%s' is not attached to the "
                    "substructure",
                    model->path, model->nodes[rs.tip_node].name);
    goto done;
  }
  csub_real Xt[3], dist = 0;
  csub_fe_point_coords(s->fe, o.tip_point, Xt);
  for (int c = 0; c < 3; c++) dist += (Xt[c] - fm.origin[c]) * (Xt[c] - fm.origin[c]);
  o.tip_bound = 0.25 * sqrt(dist);
  /* Rayleigh damping: solver.damping, else the top-level damping key */
  o.damping_alpha =
      model->solver.damping.given ? model->solver.damping.alpha : model->damping_alpha;
  o.damping_beta = model->solver.damping.given ? model->solver.damping.beta : model->damping_beta;
  o.tangent_root = reduced; /* λ_1 of the reduced tangent as a root function */
  /* full models' step controller through the instability (§4h): stiffness-proportional
   * damping β K_lin switched on when the tangent first turns unstable, β such that the
   * modes above the reduced models' quasi-static cut-off are at least critically damped
   * (ζ = β ω / 2 ≥ post_critical_damping there); the damping's pattern and the
   * dissipated-energy state exist from the start, β is the model's (0) until then, the
   * cut-off is computed at the switch (stable runs never pay for it) */
  const csub_real beta_model = o.damping_beta;
  csub_real beta_post = NAN, f_cut_full = NAN;
  const int post_full = !reduced && !ro.keep_error_test && ro.post_critical_damping > 0 &&
                        o.linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU;
  o.damping_beta_switch = post_full;
  if (reduced)
    rc = csub_dyn_create_reduced(ctx, red, s->fe, &fm, &o, &d);
  else
    rc = csub_dyn_create(ctx, s->fe, &fm, &o, &d);
  if (rc) goto done;
  if (post_full)
    csub_log(ctx, 1,
             "run: post_critical = stiffness-proportional damping once the tangent is unstable "
             "(damping ratio %g at the quasi-static cut-off)",
             ro.post_critical_damping);
  int ncol = NBASE;
  for (int c = 0; c < NBASE; c++) cols[c] = base_cols[c];
  if (reduced) {
    /* participation factors η of the internal modes (seed Fig. 9) */
    nf = csub_reduced_n_frame(red);
    for (csub_index i = 0; i < csub_dyn_n_coords(d) && n_eta < MAXETA; i++) {
      const csub_mode_info *mi = csub_reduced_mode(red, nf + (int)i);
      if (mi == NULL || mi->kind == CSUB_MODE_CONSTRAINT || mi->kind == CSUB_MODE_STRESS ||
          mi->kind == CSUB_MODE_FRAME)
        continue;
      eta_coord[n_eta] = (int)i;
      snprintf(eta_names[n_eta], sizeof eta_names[n_eta], "eta_%d", n_eta + 1);
      snprintf(eta_modes[n_eta], sizeof eta_modes[n_eta], "%s", mi->label); /* for plots */
      cols[ncol++] = eta_names[n_eta];
      n_eta++;
    }
    csub_log(ctx, 1, "run: reduction = %s, coordinates = %lld, internal_modes = %d, basis = %s",
             red_name, (long long)csub_dyn_n_coords(d), n_eta, cached ? "cached" : "built");
    /* modal coordinates; those above the cutoff quasi-static (docs/dynamics.md §4d) */
    csub_real qs = model->solver.quasi_static_above_hz, f_max = 0;
    csub_real f_cut = qs > 0 ? qs : qs < 0 ? 0 : csub_dyn_modal_auto_quasistatic(red);
    int n_stiff = 0;
    int mrc = csub_dyn_modal_condense(d, f_cut, &n_stiff, &f_max);
    n_qs = n_stiff;
    if (mrc == CSUB_EINPUT)
      csub_log(ctx, 1, "run: warning = massless reduced coordinates: no modal filter");
    else if (mrc) {
      rc = mrc;
      goto done;
    } else
      csub_log(ctx, 1, "run: quasi_static_above_hz = %.6g, quasi_static = %d, f_max_hz = %.6g",
               f_cut, n_stiff, f_max);
    /* the step controller after a crossing (§4h): those coordinates damped once dynamic */
    /* the step controller through the instability (§4h): once the quasi-static coordinates
     * turn dynamic at the first crossing they stay out of the error test, as they were
     * while quasi-static, and are damped */
    csub_real zeta = ro.post_critical_damping;
    if (mrc == CSUB_OK && n_stiff > 0 && !ro.keep_error_test) {
      int nd = 0;
      if ((rc = csub_dyn_modal_error_cut(d, f_cut))) goto done;
      if (zeta > 0 && (rc = csub_dyn_modal_damp_above(d, f_cut, zeta, &nd))) goto done;
      csub_log(ctx, 1,
               "run: post_critical = error test off above %.6g Hz, damping ratio %g "
               "(%d coordinates, once dynamic)",
               f_cut, zeta, n_stiff);
    }
  }
  csub_log(ctx, 1, "run: unknowns = %lld, state = %lld, t_end = %g s, tip_bound_m = %g",
           (long long)csub_dyn_n_coords(d), (long long)csub_dyn_n_state(d), model->solver.t_end,
           o.tip_bound);
  row = calloc((size_t)ncol, sizeof *row);
  if (row == NULL) {
    rc = CSUB_ENOMEM;
    goto done;
  }
  csub_real x[NX] = {0};
  csub_stability mon; /* the tangent criterion's state (stop_on_instability, verdict) */
  csub_stability_init(&mon, reduced, ro.instability_dwell);
  csub_real strain_max = 0, t_over = NAN; /* energy / tip criteria */
  char path[4200], ckpt[4200];
  snprintf(ckpt, sizeof ckpt, "%s/checkpoint.bin", dir);
  double setup_s = wall_now() - wall0;
  long k_start = 0;
  /* det-sign schedule and the switch, carried by checkpoints with the monitor */
  csub_real det_next = 0, t_switch = NAN;
  int stopped_unstable = 0;
  long n_collapse_checks = 0;
  long nu_last = -1, nu_max = -1; /* unstable directions: the last count, the largest */
  int msign = 0, dsign = 0;       /* the monitor's sign (full: by the count), the det sign */
  if (ro.resume) {
    int nx = 0;
    rc = csub_dyn_checkpoint_read(d, ckpt, x, NX, &nx);
    if (rc == CSUB_OK && nx != NX && nx != NX_V3 && nx != NX_V2 && nx != NX_V1)
      rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: checkpoint %s is not a run checkpoint (%d "
                      "values, expected %d)",
                      ckpt, nx, (int)NX);
    if (rc) goto done;
    k_start = (long)x[X_K] + 1;
    mon.t_prev_row = x[X_T];
    if (nx == NX || nx == NX_V2) { /* continue the tangent bookkeeping where it stopped */
      /* the dyn checkpoint restored the coordinates' layout (dynamic after the switch) */
      n_qs = (int)x[X_NQS];
      int nc = (int)fmin(fmax(x[X_NCROSS], 0), CSUB_STABILITY_MAXCROSS);
      for (int i = 0; i < nc; i++) csub_stability_crossing(&mon, x[X_CROSS + i]);
      mon.lam = x[X_LAM];
      mon.det_sign = (int)x[X_DSIGN];
      det_next = x[X_DETNEXT];
      mon.t_since = x[X_UNSTABLE];
      mon.t_prev_row = x[X_TPREV];
      t_switch = x[X_TSWITCH];
      n_collapse_checks = (long)x[X_NCOLLAPSE];
      msign = dsign = mon.det_sign;
      if (nx >= NX_V3) { /* the verdict so far (second layout: found again from the state) */
        mon.t_loss = x[X_LOSS];
        mon.longest = x[X_LONGEST];
        mon.n_cross_total = (long)x[X_NCROSS_ALL];
      }
      if (nx == NX) { /* the counts (older layouts: counted afresh from the next row) */
        nu_last = (long)x[X_NUNST];
        nu_max = (long)x[X_NUNST_MAX];
        dsign = (int)x[X_DSIGN_ROW];
      }
    } else { /* first layout: no tangent bookkeeping (the dyn checkpoint refuses such a
                file for a run with quasi-static coordinates); a det sign at the next row */
      for (int i = NX_V1; i < NX; i++) x[i] = 0;
      det_next = x[X_T];
      csub_log(ctx, 1,
               "run: warning = checkpoint %s has no tangent fields (an older run): "
               "tangent_crossings start afresh",
               ckpt);
    }
    if (csub_stability_lost(&mon) && reduced &&
        (rc = csub_dyn_tangent_root_hold(d, mon.lam < 0 ? -1 : 1)))
      goto done;
    if (post_full && isfinite(t_switch) &&
        ((rc = post_critical_beta(ctx, model, ro.post_critical_damping, beta_model, &f_cut_full,
                                  &beta_post)) ||
         (rc = csub_dyn_damping_beta_set(d, beta_post))))
      goto done;
    csub_log(ctx, 1, "run: resume = %s, t = %.9g s", ckpt, x[X_T]);
    csub_log(ctx, 1, "run: resumed_quasi_static = %d, resumed_tangent_crossings = %d", n_qs,
             mon.n_cross);
  }
  char moved[4200];
  snprintf(moved, sizeof moved, "%s/history.resumed-from.csv", dir);
  if (ro.resume && (rc = csub_study_history_move_aside(ctx, dir, moved))) goto done;
  snprintf(path, sizeof path, "%s/history.csv", dir);
  rc = csub_table_open(ctx, path, ncol, cols, &table);
  if (rc) goto done;
  if (ro.resume && (rc = csub_study_history_copy(ctx, moved, ncol, x[X_T], table, row))) goto done;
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
    for (int i = 0; i < (int)x[X_NVTU]; i++) { /* entries of the run before a resume */
      char rel[64];
      snprintf(rel, sizeof rel, "vtu/state_%05d.vtu", i);
      if ((rc = csub_pvd_add(ctx, pvd, i * vtu_dt, rel))) goto done;
    }
  }
  if (reduced) {
    zfull = calloc((size_t)csub_fe_n_unknowns(s->fe), sizeof *zfull);
    qf = calloc((size_t)csub_reduced_size(red), sizeof *qf);
    if (!zfull || !qf) {
      rc = CSUB_ENOMEM;
      goto done;
    }
  }
  if (!ro.resume && (rc = csub_dyn_init(d, 0.0, NULL, NULL))) goto done;
  csub_real t_end = model->solver.t_end;
  csub_real dt =
      model->outputs.history_interval > 0 ? model->outputs.history_interval : t_end / 1000;
  long n_out = (long)ceil(t_end / dt - 1e-9);
  csub_real t_reached = 0;
  int event = CSUB_DYN_REACHED, stopped = 0;
  csub_real next_log = 0.1 * t_end;
  double wall_log = wall_now(), wall_ckpt = wall_now(), wall_int0 = wall_now();
  long log_steps = 0, log_fails = 0; /* counters at the last progress line */
  int warned_fails = 0;
  long rows_since_ckpt = 0;
  /* Full models: the det sign of the tangent also where the step collapses (docs/sweep.md,
   * "Det sign at step collapses"). The grid of t_end/200 is too coarse once the structure
   * has lost stability: the steps fall to ~1e-7 s and a stop_on_instability run would
   * spend minutes until the next grid row. While the last step is below COLLAPSE × the
   * median of the steps at the last HMED rows, the row interval is advanced in chunks of
   * CHUNK_STEPS steps (IDA interpolates at the chunk ends; its own steps are unchanged)
   * and the sign is evaluated at every chunk end; a change of sign there ends the interval
   * early with an extra history row at that time. */
  /* the median over ALL grid rows so far (a log-spaced histogram, 20 bins per decade from
   * 1e-12 s): a window of recent rows would follow a gradual collapse down (measured on the
   * 12 x 24 tube: the step falls from 4e-4 to 2e-7 s over ~30 rows and a 31-row median
   * never saw it) */
  enum { HBINS = 280, HMED_MIN = 8, CHUNK_STEPS = 100 };
  const csub_real COLLAPSE = 1e-3;
  long hbin[HBINS] = {0}, n_hrow = 0;
  csub_real hmed = 0, t_now = ro.resume ? x[X_T] : 0;
  const double wall_prog0 = csub_study_wall(); /* progress: by simulated time from here */
  const csub_real t_int0 = t_now;
  char eta[96];
  for (long k = k_start; k <= n_out; k++) {
    csub_real t = k == n_out ? t_end : (csub_real)k * dt, tr = 0;
    int early = 0; /* this row comes before the grid time: the det sign changed */
    if (k > 0) {
      for (;;) {
        csub_real tgo = t;
        csub_dyn_stats sc;
        csub_dyn_get_stats(d, &sc);
        int collapsed = !reduced && hmed > 0 && sc.last_step > 0 && sc.last_step < COLLAPSE * hmed;
        if (collapsed && t_now + CHUNK_STEPS * sc.last_step < t)
          tgo = t_now + CHUNK_STEPS * sc.last_step;
        rc = csub_dyn_advance(d, tgo, &tr, &event);
        while (rc == CSUB_OK && event == CSUB_DYN_TANGENT_CROSSING) { /* record, go on */
          csub_stability_crossing(&mon, tr);
          csub_log(ctx, 1, "run: event = tangent lowest eigenvalue crosses zero at t = %.6g s", tr);
          if (n_qs > 0) { /* the quasi-static equations turn singular there (§4d): go dynamic */
            int nd = 0;
            rc = csub_dyn_modal_dynamic(d, &nd);
            csub_log(ctx, 1, "run: quasi_static = 0 (%d coordinates dynamic from t = %.6g s)", nd,
                     tr);

            n_qs = 0;
            t_switch = tr;
            if (rc) break;
          }
          rc = csub_dyn_advance(d, tgo, &tr, &event);
        }
        if (rc) break;
        t_now = tr;
        if (tgo >= t || event != CSUB_DYN_REACHED) break;
        /* a chunk end inside the row interval: the tangent here */
        csub_real lm = NAN;
        int sg = 0;
        long nu = -1;
        int ms = tangent_at(ctx, d, reduced, &lm, &sg, &nu);
        if (ms == 0) continue;
        n_collapse_checks++;
        if (ms > 0) csub_stability_stable_seen(&mon, tr);
        if (ms != msign) {
          csub_log(ctx, 1,
                   "run: event = tangent %s (det sign %+d, %ld unstable directions) at "
                   "t = %.9g s (step %.3g s, collapsed below %g x the median %.3g s)",
                   ms < 0 ? "unstable" : "stable", sg, nu, tr, sc.last_step, COLLAPSE, hmed);
          mon.lam = lm;
          dsign = sg;
          msign = ms;
          nu_last = nu;
          early = 1;
          break;
        }
      }
      if (rc) break;
      t = tr;
    }
    csub_dyn_quantities q;
    if ((rc = csub_dyn_get_quantities(d, &q))) break;
    csub_dyn_stats st;
    csub_dyn_get_stats(d, &st);
    csub_real r0[NBASE] = {q.t,
                           q.tip[0],
                           q.tip[1],
                           q.tip[2],
                           q.psi,
                           q.rate,
                           q.accel,
                           q.torque,
                           q.kinetic / rs.share,
                           q.strain / rs.share,
                           q.work / rs.share,
                           st.last_step,
                           st.last_order,
                           (csub_real)st.newton_iters,
                           NAN,
                           0,
                           q.dissipated / rs.share,
                           -1};
    /* full systems: a KLU factorization per evaluation, so at most 200 per run (the sign
     * is repeated in between); reduced: every row (dense n × n) */
    int collapsed_row = !reduced && hmed > 0 && st.last_step < COLLAPSE * hmed;
    /* until the post-critical damping is on, the tangent at every row where the step has
     * fallen below SLOWED × the median: measured on the 20 × 40 tube at 1.5, the steps fall
     * from 2e-4 to 1e-6 s over the 1.545–1.55 s rows, above the collapse threshold and
     * between the t_end/200 grid rows, so the instability (and the switch) came late */
    const csub_real SLOWED = 0.1;
    if (post_full && isnan(t_switch) && hmed > 0 && st.last_step < SLOWED * hmed) collapsed_row = 1;
    csub_real lam_row = mon.lam;
    int dsign_row = dsign;
    if (!early && (reduced || collapsed_row || q.t >= det_next - 1e-12 * t_end)) {
      long nu = -1;
      int ms = tangent_at(ctx, d, reduced, &lam_row, &dsign_row, &nu);
      if (ms != 0) msign = ms;
      dsign = dsign_row;
      nu_last = nu;
      if (!collapsed_row) det_next = q.t + t_end / 200;
    }
    if (nu_last > nu_max) nu_max = nu_last;
    if (!early && !reduced && st.last_step > 0) { /* running median of the row steps */
      int b = (int)floor(20 * (log10(st.last_step) + 12));
      hbin[b < 0 ? 0 : b >= HBINS ? HBINS - 1 : b]++;
      if (++n_hrow >= HMED_MIN) {
        long c = 0;
        int m = 0;
        while (m < HBINS - 1 && (c += hbin[m]) * 2 < n_hrow) m++;
        hmed = pow(10, (m + 0.5) / 20 - 12); /* the bin's centre: ±6 % */
      }
    }
    r0[14] = lam_row;
    r0[15] = dsign_row;
    r0[17] = (csub_real)nu_last;
    /* full models: the tangent unstable for the first time: the post-critical damping on */
    if (post_full && isnan(t_switch) && msign < 0) {
      if ((rc = post_critical_beta(ctx, model, ro.post_critical_damping, beta_model, &f_cut_full,
                                   &beta_post)) ||
          (rc = csub_dyn_damping_beta_set(d, beta_post)))
        break;
      t_switch = q.t;
      csub_log(ctx, 1,
               "run: post_critical = beta %.6g s from t = %.9g s (cut-off %.6g Hz, %ld unstable "
               "directions)",
               beta_post, q.t, f_cut_full, nu_last);
    }
    /* full models: the monitor judges by the count (msign), the row records the det sign */
    if (csub_stability_row(&mon, q.t, lam_row, reduced ? dsign_row : msign)) {
      /* the verdict's moment */
      csub_log(ctx, 1,
               "run: event = loss of stability: the tangent unstable since t = %.6g s "
               "for the dwell %g s (at t = %.6g s)",
               mon.t_loss, mon.dwell, q.t);
      /* decided: λ_1's zeros are no longer located (the ringing buckle's tangent changes
       * sign at kHz rates); the rows still record λ_1 */
      if (reduced && (rc = csub_dyn_tangent_root_hold(d, lam_row < 0 ? -1 : 1))) break;
    }
    strain_max = fmax(strain_max, q.strain / rs.share);
    memcpy(row, r0, sizeof r0);
    const csub_real *y;
    csub_dyn_state(d, &y, NULL);
    if (reduced) /* Ψ's coordinates of the state (modal coordinates: q = V η) */
      csub_dyn_basis_coords(d, y, qf + nf);
    for (int e = 0; e < n_eta; e++) row[NBASE + e] = qf[nf + eta_coord[e]];
    if ((rc = csub_table_row(table, row))) break;
    t_reached = q.t;
    x[X_K] = (csub_real)(early ? k - 1 : k);
    x[X_T] = q.t;
    x[X_TIPMAX] = fmax(x[X_TIPMAX], tip_measure(&rs, q.tip));
    x[X_TIPMAG] =
        fmax(x[X_TIPMAG], sqrt(q.tip[0] * q.tip[0] + q.tip[1] * q.tip[1] + q.tip[2] * q.tip[2]));
    x[X_TORQUE] = fmax(x[X_TORQUE], fabs(q.torque));
    if (isnan(t_over) &&
        ((ro.stability == CSUB_RUN_STABILITY_TIP &&
          x[X_TIPMAG] >= ro.stability_bound / 0.25 * o.tip_bound) ||
         (ro.stability == CSUB_RUN_STABILITY_ENERGY && strain_max >= ro.stability_bound)))
      t_over = q.t;
    if (pvd && q.t >= x[X_NEXTVTU] - 1e-12 * t_end) {
      const csub_real *z = y;
      if (reduced) { /* expanded to the full field: z = Ψ [0; q], q set above */
        if ((rc = csub_reduced_expand(red, qf, zfull))) break;
        z = zfull;
      }
      if ((rc = write_vtu(ctx, s, z, &fm, q.psi, dir, (int)x[X_NVTU], pvd, q.t, work6, disp, def)))
        break;
      x[X_NVTU] += 1;
      x[X_NEXTVTU] += vtu_dt;
    }
    if (q.t >= next_log || wall_now() - wall_log > 10 || event != CSUB_DYN_REACHED) {
      csub_log(ctx, 1, "run: t = %.6g s, steps = %ld, h = %.3g s, order = %d, tip_m = %.6g%s", q.t,
               st.steps, st.last_step, st.last_order, tip_measure(&rs, q.tip),
               csub_study_progress(eta, sizeof eta, wall_prog0, (q.t - t_int0) / (t_end - t_int0)));
      /* IDA caught at small steps, failing its error test on every other one: on full
       * shell models the trap of docs/dynamics.md "Velocity tolerance" (once per run) */
      long ds = st.steps - log_steps, df = st.error_test_fails - log_fails;
      if (!warned_fails && ds >= 200 && df > ds / 4) {
        csub_log(ctx, 1,
                 "run: warning = %ld of the last %ld steps failed the error test (h = "
                 "%.3g s, order %d); fast vibrations held to atol in the velocities? "
                 "solver.atol_velocity sets their own tolerance (docs/dynamics.md, "
                 "\"Velocity tolerance\")",
                 df, ds, st.last_step, st.last_order);
        warned_fails = 1;
      }
      log_steps = st.steps;
      log_fails = st.error_test_fails;
      next_log = q.t + 0.1 * t_end;
      wall_log = wall_now();
    }
    if (event != CSUB_DYN_REACHED) break;
    if (ro.stop_on_instability && ro.stability == CSUB_RUN_STABILITY_TANGENT &&
        csub_stability_lost(&mon) && k < n_out) {
      stopped_unstable = 1;
      csub_log(ctx, 1,
               "run: stopped = unstable tangent since t = %.6g s (dwell %g s), at t = %.6g s",
               mon.t_loss, mon.dwell, q.t);
      break;
    }
    rows_since_ckpt++;
    int stop_now = (ro.stop_time > 0 && q.t >= ro.stop_time * (1 - 1e-12) && k < n_out) ||
                   (ro.interrupt && *ro.interrupt);
    int due = (ro.checkpoint_rows > 0 && rows_since_ckpt >= ro.checkpoint_rows) ||
              (ro.checkpoint_wall > 0 && wall_now() - wall_ckpt > ro.checkpoint_wall);
    if (stop_now || (due && k < n_out)) {
      x[X_SETUP] = setup_s;
      x[X_NQS] = n_qs;
      x[X_NCROSS] = mon.n_cross;
      for (int i = 0; i < mon.n_cross; i++) x[X_CROSS + i] = mon.cross[i];
      x[X_LAM] = mon.lam;
      x[X_DSIGN] = mon.det_sign;
      x[X_DETNEXT] = det_next;
      x[X_UNSTABLE] = mon.t_since;
      x[X_TPREV] = mon.t_prev_row;
      x[X_LOSS] = mon.t_loss;
      x[X_LONGEST] = mon.longest;
      x[X_NCROSS_ALL] = (csub_real)mon.n_cross_total;
      x[X_TSWITCH] = t_switch;
      x[X_NCOLLAPSE] = (csub_real)n_collapse_checks;
      x[X_NUNST] = (csub_real)nu_last;
      x[X_NUNST_MAX] = (csub_real)nu_max;
      x[X_DSIGN_ROW] = dsign;
      x[X_WALL] += wall_now() - wall_int0;
      wall_int0 = wall_now();
      if ((rc = csub_dyn_checkpoint_write(d, ckpt, x, NX))) break;
      csub_log(ctx, 2, "run: checkpoint = %s, t = %.9g s", ckpt, q.t);
      wall_ckpt = wall_now();
      rows_since_ckpt = 0;
    }
    if (stop_now) {
      stopped = 1;
      csub_log(ctx, 1, "run: stopped = t %.9g s, checkpoint %s (continue with --resume)", q.t,
               ckpt);
      break;
    }
    if (early) k--; /* the grid row k is still to come */
  }
  double integration_s = x[X_WALL] + (wall_now() - wall_int0);
  int reached =
      rc == CSUB_OK && event == CSUB_DYN_REACHED && !stopped && t_reached >= t_end * (1 - 1e-12);
  /* the verdict (docs/dynamics.md §4g): the tangent criterion decides without reaching
   * t_end (a failure after the loss of stability does not undo it); the tip and energy
   * criteria need the run to reach t_end below their bound */
  int stable = ro.stability == CSUB_RUN_STABILITY_TANGENT ? !csub_stability_lost(&mon) && reached
                                                          : reached && isnan(t_over);
  csub_real t_inst = ro.stability == CSUB_RUN_STABILITY_TANGENT ? mon.t_loss : t_over;
  if (stable) t_inst = NAN;
  if (event == CSUB_DYN_TIP_BOUND)
    csub_log(ctx, 1, "run: event = tip displacement reached the bound %g m at t = %.6g s",
             o.tip_bound, t_reached);
  char errmsg[1024] = "";
  if (rc) snprintf(errmsg, sizeof errmsg, "%s", csub_context_last_error(ctx));
  int rc_close = csub_table_close(&table, rc == CSUB_OK && !stopped);
  if (rc == CSUB_OK) rc = rc_close;
  /* summary, also after a failure */
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  if (csub_json_create(&js) == CSUB_OK) {
    csub_json_real(js, "tip_displacement_max_m", x[X_TIPMAX]);
    csub_json_real(js, "tip_displacement_magnitude_max_m", x[X_TIPMAG]);
    csub_json_bool(js, "stable", stable);
    csub_json_string(js, "stable_criterion", csub_run_stability_name(ro.stability));
    csub_json_string(
        js, "stable_meaning",
        ro.stability == CSUB_RUN_STABILITY_TANGENT ? csub_stability_wording
        : ro.stability == CSUB_RUN_STABILITY_TIP
            ? "reached t_end and |tip displacement| < bound x distance frame origin-tip"
            : "reached t_end and the strain energy < bound");
    if (ro.stability == CSUB_RUN_STABILITY_TANGENT)
      csub_json_real(js, "instability_dwell_s", mon.dwell);
    else
      csub_json_real(js, "stability_bound", ro.stability_bound);
    csub_json_real(js, "instability_s", t_inst);
    csub_json_real(js, "tangent_unstable_longest_s", mon.longest);
    /* unstable directions of the tangent (negative eigenvalues; −1: not counted) */
    csub_json_int(js, "tangent_unstable_count", nu_last);
    csub_json_int(js, "tangent_unstable_count_max", nu_max);
    csub_json_bool(js, "tip_within_bound", x[X_TIPMAG] < o.tip_bound);
    csub_json_real(js, "tip_bound_m", o.tip_bound);
    csub_json_real(js, "strain_energy_max_J", strain_max);
    csub_json_bool(js, "t_end_reached", reached);
    csub_json_real(js, "t_reached_s", t_reached);
    if (stopped) csub_json_real(js, "stopped_at_s", t_reached);
    if (stopped_unstable) {
      csub_json_real(js, "stopped_unstable_at_s", t_reached);
      csub_json_real(js, "unstable_since_s", mon.t_loss);
    }
    csub_json_bool(js, "resumed", ro.resume != 0);
    csub_json_real(js, "hub_torque_max_Nm", x[X_TORQUE]);
    if (n_eta > 0) { /* which mode each participation column is (corosub plot's legend) */
      csub_json_begin_object(js, "participation_modes");
      for (int k = 0; k < n_eta; k++) csub_json_string(js, eta_names[k], eta_modes[k]);
      csub_json_end_object(js);
    }
    csub_json_real_array(js, "tangent_crossings", mon.n_cross, mon.cross); /* the first 64 */
    if (reduced) csub_json_int(js, "tangent_crossings_total", mon.n_cross_total);
    if (!reduced) { /* det-sign evaluations inside row intervals at step collapses; the
                       post-critical damping (§4h) and when it was switched on */
      csub_json_int(js, "det_sign_collapse_checks", n_collapse_checks);
      csub_json_real(js, "post_critical_beta_s", beta_post);
      csub_json_real(js, "post_critical_cutoff_hz", f_cut_full);
      csub_json_real(js, "post_critical_from_s", t_switch);
    }
    if (reduced) { /* quasi-static coordinates left at the end, and when they turned dynamic */
      csub_json_int(js, "quasi_static_coordinates", n_qs);
      csub_json_real(js, "dynamic_switch_s", t_switch);
    }
    csub_json_real(js, "wall_time_s", wall_now() - wall0);
    csub_json_real(js, "setup_s", ro.resume ? x[X_SETUP] : setup_s);
    csub_json_real(js, "integration_wall_s", integration_s);
    csub_json_string(js, "reduction", red_name);
    if (reduced) csub_json_bool(js, "basis_cached", cached);
    csub_json_int(js, "unknowns", (long long)csub_dyn_n_coords(d));
    csub_json_int(js, "internal_modes", n_eta);
    if (reduced) { /* the split model's stress space Σ (0 for the other formulations) */
      csub_json_int(js, "stress_columns", csub_reduced_stress_dim(red));
      csub_json_string(js, "stress_pairs", csub_stress_pairs_name(sub->reduction.stress_pairs));
    }
    csub_json_begin_object(js, "statistics");
    csub_json_int(js, "steps", st.steps);
    csub_json_int(js, "residual_evals", st.residual_evals);
    csub_json_int(js, "jacobian_evals", st.jacobian_evals);
    csub_json_int(js, "klu_factorizations", st.klu_factor);
    csub_json_int(js, "klu_refactorizations", st.klu_refactor);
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
           "wall_time_s = %.3f, integration_wall_s = %.4f, tip_displacement_max_m = %.6g, "
           "stable = %s",
           st.steps, st.residual_evals, st.jacobian_evals, st.newton_iters, wall_now() - wall0,
           integration_s, x[X_TIPMAX], stable ? "true" : "false");
  if (!stable && isfinite(t_inst))
    csub_log(ctx, 1, "run: stable = false (%s criterion): instability at t = %.6g s",
             csub_run_stability_name(ro.stability), t_inst);
  if (result) {
    result->stable = stable;
    result->stability = ro.stability;
    result->t_end_reached = reached;
    result->failed = rc == CSUB_ECONV || rc == CSUB_ESOLVER;
    result->stopped_unstable = stopped_unstable;
    result->t_reached_s = t_reached;
    result->t_integrator_s = st.time > t_reached ? st.time : t_reached;
    result->t_instability_s = t_inst;
    result->t_first_crossing_s = mon.n_cross > 0 ? mon.cross[0] : NAN;
    result->tip_max_m = x[X_TIPMAX];
    result->tip_magnitude_max_m = x[X_TIPMAG];
    result->tip_bound_m = o.tip_bound;
    result->strain_max_J = strain_max;
    result->unstable_longest_s = mon.longest;
    result->indicator = csub_stability_indicator(&mon, t_reached, t_end);
    result->n_crossings = mon.n_cross_total;
    result->n_unstable_max = nu_max;
    result->steps = st.steps;
  }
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
  free(zfull);
  free(qf);
  free(row);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  csub_reduced_free(&red);
  return rc;
}
