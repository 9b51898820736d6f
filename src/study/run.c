/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run`: the maneuver's dynamics with IDA. The entry points, the options and the
 * verdict; the parts are run_setup.c (model -> dyn system), run_loop.c (stepping),
 * stability.c (the monitor), run_checkpoint.c and run_output.c (history, VTU, summary). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "corosub/study.h"
#include "dyn/modal.h"
#include "study/run_impl.h"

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

/* The index of `name` in names[0..count-1] into *out: CSUB_OK, or CSUB_EINPUT. */
static int parse_name(const char *const *names, int count, const char *name, int *out)
{
  for (int c = 0; name && c < count; c++)
    if (strcmp(name, names[c]) == 0) {
      *out = c;
      return CSUB_OK;
    }
  return CSUB_EINPUT;
}

int csub_run_stability_parse(const char *name, int *out)
{
  return parse_name(stability_names, CSUB_RUN_STABILITY_ENERGY + 1, name, out);
}

static const char *const error_norm_names[] = {"energy", "coordinate"};

const char *csub_run_error_norm_name(int norm)
{
  return norm >= 0 && norm <= CSUB_RUN_ERROR_COORDINATE ? error_norm_names[norm] : NULL;
}

int csub_run_error_norm_parse(const char *name, int *out)
{
  return parse_name(error_norm_names, CSUB_RUN_ERROR_COORDINATE + 1, name, out);
}

static int check_options(csub_context *ctx, csub_run_options *ro)
{
  if (csub_run_stability_name(ro->stability) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "run: unknown stability criterion %d", ro->stability);
  if (csub_run_error_norm_name(ro->post_critical_error) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "run: unknown post-critical error norm %d",
                      ro->post_critical_error);
  if (!(ro->post_critical_damping >= 0 && isfinite(ro->post_critical_damping)))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: post_critical_damping %g: expected a damping "
                      "ratio >= 0",
                      ro->post_critical_damping);
  if (!(ro->instability_dwell >= 0 && isfinite(ro->instability_dwell)))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "run: instability_dwell %g s: expected a time >= 0",
                      ro->instability_dwell);
  if (ro->stability == CSUB_RUN_STABILITY_TIP && ro->stability_bound == 0)
    ro->stability_bound = 0.25;
  if (ro->stability == CSUB_RUN_STABILITY_TIP &&
      !(ro->stability_bound > 0 && ro->stability_bound <= 0.25))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "run: stability tip: bound %g must be in (0, 0.25] (a "
                      "fraction of the tip distance; the run itself stops at 0.25)",
                      ro->stability_bound);
  if (ro->stability == CSUB_RUN_STABILITY_ENERGY && !(ro->stability_bound > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "run: stability energy needs a bound > 0 [J]");
  return CSUB_OK;
}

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

/* Resume: the state, the progress and the monitor from the checkpoint. */
static int resume(csub_run *r)
{
  csub_run_checkpoint ck;
  int rc = csub_run_checkpoint_read(r->ctx, r->d, r->ckpt, &ck);
  if (rc) return rc;
  csub_run_checkpoint_apply(r, &ck);
  if (csub_stability_lost(&r->mon) && r->reduced &&
      (rc = csub_dyn_tangent_root_hold(r->d, r->mon.lam < 0 ? -1 : 1)))
    return rc;
  if (r->post_full && isfinite(r->p.t_switch) && (rc = csub_run_post_critical_on(r))) return rc;
  csub_log(r->ctx, 1, "run: resume = %s, t = %.9g s", r->ckpt, r->p.t);
  csub_log(r->ctx, 1, "run: resumed_quasi_static = %d, resumed_tangent_crossings = %d", r->p.n_qs,
           r->mon.n_cross);
  return CSUB_OK;
}

/* The verdict (docs/dynamics.md §4g): the tangent criterion decides without reaching
 * t_end (a failure after the loss of stability does not undo it); the tip and energy
 * criteria need the run to reach t_end below their bound. */
static void verdict(const csub_run *r, int rc, int *reached, int *stable, csub_real *t_inst)
{
  *reached = rc == CSUB_OK && r->event == CSUB_DYN_REACHED && !r->stopped &&
             r->t_reached >= r->t_end * (1 - 1e-12);
  int tangent = r->ro.stability == CSUB_RUN_STABILITY_TANGENT;
  *stable = tangent ? !csub_stability_lost(&r->mon) && *reached : *reached && isnan(r->t_over);
  *t_inst = *stable ? NAN : tangent ? r->mon.t_loss : r->t_over;
}

static void fill_result(const csub_run *r, int rc, int reached, int stable, csub_real t_inst,
                        csub_run_result *result)
{
  csub_dyn_stats st;
  csub_dyn_get_stats(r->d, &st);
  const csub_stability *mon = &r->mon;
  result->stable = stable;
  result->stability = r->ro.stability;
  result->t_end_reached = reached;
  result->failed = rc == CSUB_ECONV || rc == CSUB_ESOLVER;
  result->stopped_unstable = r->stopped_unstable;
  result->t_reached_s = r->t_reached;
  result->t_integrator_s = st.time > r->t_reached ? st.time : r->t_reached;
  result->t_instability_s = t_inst;
  result->t_first_crossing_s = mon->n_cross > 0 ? mon->cross[0] : NAN;
  result->tip_max_m = r->p.tip_max;
  result->tip_magnitude_max_m = r->p.tip_mag;
  result->tip_bound_m = r->o.tip_bound;
  result->strain_max_J = r->strain_max;
  result->unstable_longest_s = mon->longest;
  result->indicator = csub_stability_indicator(mon, r->t_reached, r->t_end);
  result->n_crossings = mon->n_cross_total;
  result->n_unstable_max = r->p.nu_max;
  result->steps = st.steps;
}

int csub_study_run_result(csub_context *ctx, const struct csub_model *model, const char *dir,
                          const csub_run_options *ropt, csub_run_result *result)
{
  csub_run r;
  memset(&r, 0, sizeof r);
  r.wall0 = csub_wall_seconds();
  r.ctx = ctx;
  r.model = model;
  r.dir = dir;
  if (ropt)
    r.ro = *ropt;
  else
    csub_run_options_default(&r.ro);
  if (result) {
    memset(result, 0, sizeof *result);
    result->t_instability_s = result->t_first_crossing_s = NAN;
  }
  int rc = check_options(ctx, &r.ro);
  if (rc) return rc;
  if (csub_study_run_multibody_applies(model))
    return csub_study_run_multibody_ex(ctx, model, dir, &r.ro);
  if ((rc = csub_run_check_model(&r))) return rc;
  r.p.t_switch = NAN;
  r.p.nu_last = r.p.nu_max = -1;
  r.beta_post = r.f_cut_full = NAN;
  r.t_over = NAN;
  r.t_end = model->solver.t_end;
  if ((rc = csub_run_setup(&r))) goto done;
  csub_stability_init(&r.mon, r.reduced, r.ro.instability_dwell);
  csub_stability_schedule_init(&r.sched, r.reduced, r.t_end);
  snprintf(r.ckpt, sizeof r.ckpt, "%s/checkpoint.bin", dir);
  r.setup_s = csub_wall_seconds() - r.wall0;
  if (r.ro.resume && (rc = resume(&r))) goto done;
  if ((rc = csub_run_output_open(&r))) goto done;
  if (!r.ro.resume && (rc = csub_dyn_init(r.d, 0.0, NULL, NULL))) goto done;
  rc = csub_run_loop(&r);
  int reached, stable;
  csub_real t_inst;
  verdict(&r, rc, &reached, &stable, &t_inst);
  if (r.event == CSUB_DYN_TIP_BOUND)
    csub_log(ctx, 1, "run: event = tip displacement reached the bound %g m at t = %.6g s",
             r.o.tip_bound, r.t_reached);
  rc = csub_run_output_summary(&r, rc, reached, stable, t_inst);
  if (result) fill_result(&r, rc, reached, stable, t_inst, result);
done:
  rc = csub_run_output_close(&r, rc, 0);
  csub_dyn_free(&r.d);
  csub_study_fe_free(&r.s);
  csub_reduced_free(&r.red);
  return rc;
}
