/* SPDX-License-Identifier: GPL-3.0-or-later */
/* summary.json of `corosub run`, prescribed-frame and multibody runs alike. */
#include <stdio.h>

#include "corosub/study_run.h"
#include "corosub/output.h"
#include "study/run_summary.h"

static void frame_verdict(csub_json *js, const csub_run_summary_frame *f)
{
  csub_json_string(js, "stable_criterion", csub_run_stability_name(f->criterion));
  csub_json_string(js, "stable_meaning", f->meaning);
  if (f->criterion == CSUB_RUN_STABILITY_TANGENT)
    csub_json_real(js, "instability_dwell_s", f->dwell_s);
  else
    csub_json_real(js, "stability_bound", f->bound);
  csub_json_real(js, "instability_s", f->instability_s);
  csub_json_real(js, "tangent_unstable_longest_s", f->unstable_longest_s);
  /* unstable directions of the tangent (negative eigenvalues; −1: not counted) */
  csub_json_int(js, "tangent_unstable_count", f->unstable_count);
  csub_json_int(js, "tangent_unstable_count_max", f->unstable_count_max);
  csub_json_bool(js, "tip_within_bound", f->tip_magnitude_max_m < f->tip_bound_m);
  csub_json_real(js, "tip_bound_m", f->tip_bound_m);
  csub_json_real(js, "strain_energy_max_J", f->strain_energy_max_J);
}

static void frame_tangent(csub_json *js, const csub_run_summary_frame *f)
{
  csub_json_real(js, "hub_torque_max_Nm", f->hub_torque_max_Nm);
  if (f->n_participation > 0) { /* which mode each participation column is (plot legends) */
    csub_json_begin_object(js, "participation_modes");
    for (int k = 0; k < f->n_participation; k++)
      csub_json_string(js, f->eta_names[k], f->eta_modes[k]);
    csub_json_end_object(js);
  }
  csub_json_real_array(js, "tangent_crossings", f->n_crossings_listed, f->crossings);
  if (f->reduced) csub_json_int(js, "tangent_crossings_total", f->crossings_total);
  if (!f->reduced) { /* det-sign evaluations inside row intervals at step collapses; the
                       post-critical damping (§4h) and when it was switched on */
    csub_json_int(js, "det_sign_collapse_checks", f->collapse_checks);
    csub_json_real(js, "post_critical_beta_s", f->post_beta_s);
    csub_json_real(js, "post_critical_cutoff_hz", f->post_cutoff_hz);
    csub_json_real(js, "post_critical_from_s", f->post_from_s);
  }
  if (f->reduced) { /* quasi-static coordinates left at the end, and when they turned dynamic */
    csub_json_int(js, "quasi_static_coordinates", f->quasi_static);
    csub_json_real(js, "dynamic_switch_s", f->dynamic_switch_s);
    csub_json_string(js, "post_critical_error_norm", f->post_error_norm);
  }
}

static void frame_system(csub_json *js, const csub_run_summary_frame *f)
{
  csub_json_string(js, "reduction", f->reduction);
  if (f->reduced) csub_json_bool(js, "basis_cached", f->basis_cached);
  csub_json_int(js, "unknowns", f->unknowns);
  csub_json_int(js, "internal_modes", f->internal_modes);
  if (f->reduced) { /* the split model's stress space Σ (0 for the other formulations) */
    csub_json_int(js, "stress_columns", f->stress_columns);
    csub_json_string(js, "stress_pairs", f->stress_pairs);
  }
}

static void statistics(csub_json *js, const csub_run_counters *c)
{
  const struct {
    const char *key;
    long value;
  } k[] = {{"steps", c->steps},
           {"residual_evals", c->residual_evals},
           {"jacobian_evals", c->jacobian_evals},
           {"factorizations", c->factorizations},
           {"refactorizations", c->refactorizations},
           {"newton_iters", c->newton_iters},
           {"newton_fails", c->newton_fails},
           {"error_test_fails", c->error_test_fails},
           {"refused_states", c->refused_states},
           {"rebases", c->rebases}};
  csub_json_begin_object(js, "statistics");
  for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
    if (k[i].value != CSUB_RUN_NOT_COUNTED) csub_json_int(js, k[i].key, k[i].value);
  csub_json_end_object(js);
}

int csub_run_summary_write(csub_context *ctx, const char *dir, const csub_run_summary *s)
{
  const csub_run_summary_frame *f = s->frame;
  const csub_run_summary_multibody *mb = s->multibody;
  csub_json *js = NULL;
  int rc = csub_json_create(&js);
  if (rc) return CSUB_ERROR(ctx, rc, "run: no memory for summary.json");
  csub_json_real(js, "tip_displacement_max_m", s->tip_displacement_max_m);
  if (f) csub_json_real(js, "tip_displacement_magnitude_max_m", f->tip_magnitude_max_m);
  csub_json_bool(js, "stable", s->stable);
  if (f) frame_verdict(js, f);
  csub_json_bool(js, "t_end_reached", s->t_end_reached);
  csub_json_real(js, "t_reached_s", s->t_reached_s);
  if (s->stopped) csub_json_real(js, "stopped_at_s", s->t_reached_s);
  if (f && f->stopped_unstable) {
    csub_json_real(js, "stopped_unstable_at_s", s->t_reached_s);
    csub_json_real(js, "unstable_since_s", f->unstable_since_s);
  }
  csub_json_bool(js, "resumed", s->resumed);
  if (f) frame_tangent(js, f);
  if (s->solver) csub_json_string(js, "solver", s->solver);
  if (s->linear_solver) csub_json_string(js, "linear_solver", s->linear_solver);
  csub_json_real(js, "wall_time_s", s->wall_time_s);
  csub_json_real(js, "setup_s", s->setup_s);
  csub_json_real(js, "integration_wall_s", s->integration_wall_s);
  if (f) frame_system(js, f);
  if (mb) {
    csub_json_real(js, "energy_error_max_J", mb->energy_error_max_J);
    csub_json_real(js, "energy_initial_J", mb->energy_initial_J);
    csub_json_int(js, "flexible_bodies", mb->flexible_bodies);
    csub_json_int(js, "vtu_snapshots", mb->vtu_snapshots);
  }
  statistics(js, &s->statistics);
  if (s->error && s->error[0]) csub_json_string(js, "error", s->error);
  char path[4200];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  rc = csub_json_write(ctx, js, path);
  csub_json_free(&js);
  return rc;
}
