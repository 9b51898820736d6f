/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`, set-up: from the model to the dyn system (basis, frame motion, options). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "dyn/modal.h"
#include "study/run_impl.h"

static int model_law(void *user, csub_real t, csub_real out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

int csub_run_check_model(csub_run *r)
{
  csub_context *ctx = r->ctx;
  const csub_model *model = r->model;
  csub_run_model *rs = &r->rs;
  memset(rs, 0, sizeof *rs);
  rs->tip_node = -1;
  rs->component = -1;
  if (model->n_substructures != 1)
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL,
                      "%s: run: %d substructures in a prescribed-frame run; several "
                      "substructures run as a free multibody system, which needs every one "
                      "reduced (not `full`) and no prescribed_rotation joint "
                      "(docs/model-format.md \"Joints\")",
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

csub_real csub_run_tip_measure(const csub_run_model *rs, const csub_real u[3])
{
  if (rs->component >= 0 && rs->component < 3) return fabs(u[rs->component]);
  return sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

/* The basis from the cache (built on the fe model with every interface free); one cache
 * file per model variant (hash prefix), so meshes and strategies coexist. */
static int build_reduced(csub_run *r)
{
  char cache[4200], def_path[4096];
  int rc = csub_study_reduced_path(r->model, 0, def_path, sizeof def_path);
  if (rc) return CSUB_ERROR(r->ctx, rc, "run: no cache path for the reduced basis");
  size_t L = strlen(def_path);
  if (L > 8 && strcmp(def_path + L - 8, ".csubred") == 0) def_path[L - 8] = 0;
  snprintf(cache, sizeof cache, "%s-%.12s.csubred", def_path, r->model->hash);
  rc = csub_study_reduce(r->ctx, r->model, 0, cache, 0, &r->red, NULL, &r->cached);
  if (rc) return rc;
  return csub_study_fe_build(r->ctx, r->model, 0, NULL, CSUB_SUPPORT_FREE, &r->s);
}

/* The participation factors η of the internal modes as history columns (seed Fig. 9). */
static void eta_columns(csub_run *r)
{
  r->nf = csub_reduced_n_frame(r->red);
  for (csub_index i = 0; i < csub_dyn_n_coords(r->d) && r->n_eta < CSUB_RUN_MAXETA; i++) {
    const csub_mode_info *mi = csub_reduced_mode(r->red, r->nf + (int)i);
    if (mi == NULL || mi->kind == CSUB_MODE_CONSTRAINT || mi->kind == CSUB_MODE_STRESS ||
        mi->kind == CSUB_MODE_FRAME)
      continue;
    r->eta_coord[r->n_eta] = (int)i;
    snprintf(r->eta_names[r->n_eta], sizeof r->eta_names[r->n_eta], "eta_%d", r->n_eta + 1);
    snprintf(r->eta_modes[r->n_eta], sizeof r->eta_modes[r->n_eta], "%s", mi->label);
    r->cols[r->ncol++] = r->eta_names[r->n_eta];
    r->n_eta++;
  }
}

/* Modal coordinates; those above the cutoff quasi-static (docs/dynamics.md §4d), and the
 * step controller through the instability (§4h): once the quasi-static coordinates turn
 * dynamic at the first crossing they stay out of the error test, as they were while
 * quasi-static, and are damped. */
static int modal_setup(csub_run *r)
{
  csub_context *ctx = r->ctx;
  const csub_model *model = r->model;
  csub_real qs = model->solver.quasi_static_above_hz, f_max = 0;
  csub_real f_cut = qs > 0 ? qs : qs < 0 ? 0 : csub_dyn_modal_auto_quasistatic(r->red);
  int n_stiff = 0;
  int mrc = csub_dyn_modal_condense(r->d, f_cut, &n_stiff, &f_max);
  r->p.n_qs = n_stiff;
  if (mrc == CSUB_EINPUT)
    csub_log(ctx, 1, "run: warning = massless reduced coordinates: no modal filter");
  else if (mrc)
    return mrc;
  else
    csub_log(ctx, 1, "run: quasi_static_above_hz = %.6g, quasi_static = %d, f_max_hz = %.6g", f_cut,
             n_stiff, f_max);
  csub_real zeta = r->ro.post_critical_damping;
  if (mrc == CSUB_OK && n_stiff > 0 && !r->ro.keep_error_test) {
    int nd = 0, rc;
    int energy = r->ro.post_critical_error == CSUB_RUN_ERROR_ENERGY;
    if ((rc = csub_dyn_modal_error_cut(r->d, f_cut, energy))) return rc;
    r->post_error_norm = csub_run_error_norm_name(r->ro.post_critical_error);
    if (zeta > 0 && (rc = csub_dyn_modal_damp_above(r->d, f_cut, zeta, &nd))) return rc;
    csub_log(ctx, 1,
             "run: post_critical = error test off above %.6g Hz, damping ratio %g "
             "(%d coordinates, once dynamic), error norm %s below",
             f_cut, zeta, n_stiff, csub_run_error_norm_name(r->ro.post_critical_error));
  }
  return CSUB_OK;
}

int csub_run_setup(csub_run *r)
{
  csub_context *ctx = r->ctx;
  const csub_model *model = r->model;
  const csub_model_substructure *sub = &model->substructures[0];
  r->reduced = sub->reduction.kind != CSUB_REDUCTION_FULL;
  r->red_name = csub_reduction_kind_name(sub->reduction.kind);
  int rc = r->reduced ? build_reduced(r)
                      : csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &r->s);
  if (rc) return rc;
  csub_dyn_frame_motion *fm = &r->fm;
  memset(fm, 0, sizeof *fm);
  memcpy(fm->axis, r->rs.motion->axis, sizeof fm->axis);
  memcpy(fm->origin, model->nodes[r->rs.drive->node_index].position, sizeof fm->origin);
  fm->eval = model_law;
  fm->user = (void *)r->rs.motion;
  csub_dyn_options *o = &r->o;
  csub_study_dyn_options(model, o);
  o->share = r->rs.share;
  o->dcj_lsetup = r->ro.dcj_lsetup;
  if (model->solver.threads > 0) o->threads = model->solver.threads;
  if (r->ro.threads > 0) o->threads = r->ro.threads;
  o->tip_point = r->s->node_point[r->rs.tip_node];
  if (o->tip_point < 0)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "%s: run: output node '%s' is not attached to the "
                      "substructure",
                      model->path, model->nodes[r->rs.tip_node].name);
  csub_real Xt[3], dist = 0;
  csub_fe_point_coords(r->s->fe, o->tip_point, Xt);
  for (int c = 0; c < 3; c++) dist += (Xt[c] - fm->origin[c]) * (Xt[c] - fm->origin[c]);
  o->tip_bound = 0.25 * sqrt(dist);
  csub_study_rayleigh(model, &o->damping_alpha, &o->damping_beta);
  o->tangent_root = r->reduced; /* λ_1 of the reduced tangent as a root function */
  /* full models' step controller through the instability (§4h): stiffness-proportional
   * damping β K_lin switched on when the tangent first turns unstable, β such that the
   * modes above the reduced models' quasi-static cut-off are at least critically damped
   * (ζ = β ω / 2 ≥ post_critical_damping there); the damping's pattern and the
   * dissipated-energy state exist from the start, β is the model's until then, the
   * cut-off is computed at the switch (stable runs never pay for it) */
  r->beta_model = o->damping_beta;
  r->post_full = !r->reduced && !r->ro.keep_error_test && r->ro.post_critical_damping > 0 &&
                 o->linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU;
  o->damping_beta_switch = r->post_full;
  if (r->reduced)
    rc = csub_dyn_create_reduced(ctx, r->red, r->s->fe, fm, o, &r->d);
  else
    rc = csub_dyn_create(ctx, r->s->fe, fm, o, &r->d);
  if (rc) return rc;
  if (r->post_full)
    csub_log(ctx, 1,
             "run: post_critical = stiffness-proportional damping once the tangent is unstable "
             "(damping ratio %g at the quasi-static cut-off)",
             r->ro.post_critical_damping);
  csub_run_output_columns(r);
  if (r->reduced) {
    eta_columns(r);
    csub_log(ctx, 1, "run: reduction = %s, coordinates = %lld, internal_modes = %d, basis = %s",
             r->red_name, (long long)csub_dyn_n_coords(r->d), r->n_eta,
             r->cached ? "cached" : "built");
    if ((rc = modal_setup(r))) return rc;
  }
  csub_log(ctx, 1, "run: unknowns = %lld, state = %lld, t_end = %g s, tip_bound_m = %g",
           (long long)csub_dyn_n_coords(r->d), (long long)csub_dyn_n_state(r->d),
           model->solver.t_end, o->tip_bound);
  return CSUB_OK;
}

/* β of a full model's post-critical damping (§4h) at the cut-off csub_study_run_cutoff_hz
 * (csub_study_post_critical_beta), then on in the system. */
int csub_run_post_critical_on(csub_run *r)
{
  int rc = csub_study_run_cutoff_hz(r->ctx, r->model, &r->f_cut_full);
  if (rc) return rc;
  r->beta_post =
      csub_study_post_critical_beta(r->beta_model, r->ro.post_critical_damping, r->f_cut_full);
  return csub_dyn_damping_beta_set(r->d, r->beta_post);
}
