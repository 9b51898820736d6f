/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Work-precision benchmark: IDA over tolerances and fixed-step generalized-α vs a tight IDA reference. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "dyn/modal.h"
#include "study/accuracy_impl.h"

static int model_law(void *user, csub_real t, csub_real out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

static int setup(csub_context *ctx, const csub_model *m, acc_setup *a)
{
  if (m->n_substructures != 1 || m->substructures[0].n_interfaces < 1)
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL,
                      "%s: accuracy: needs one substructure with an "
                      "interface (as `run` in this version)",
                      m->path);
  int reduced = m->substructures[0].reduction.kind != CSUB_REDUCTION_FULL;
  const csub_model_substructure *sub = &m->substructures[0];
  int frame = sub->interfaces[0].node_index;
  const csub_model_joint *drive = NULL;
  for (int i = 0; i < m->n_joints; i++)
    if (m->joints[i].kind == CSUB_JOINT_PRESCRIBED_ROTATION && m->joints[i].node_index == frame &&
        m->joints[i].motion_index >= 0)
      drive = &m->joints[i];
  if (!drive)
    return CSUB_ERROR(ctx, CSUB_EUNAVAIL,
                      "%s: accuracy: needs a prescribed_rotation joint on "
                      "the first interface's node",
                      m->path);
  const csub_model_motion *mo = &m->motions[drive->motion_index];
  int tip = -1;
  a->component = -1;
  for (int i = 0; i < m->outputs.n_quantities && tip < 0; i++)
    if (m->outputs.quantities[i].kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT) {
      tip = m->outputs.quantities[i].node_index;
      a->component = m->outputs.quantities[i].component;
    }
  if (tip < 0) tip = sub->interfaces[sub->n_interfaces - 1].node_index;
  int rc;
  if (reduced) {
    /* the same cache file as `run` (run.c): default path + the model hash, so the basis
     * that `run --set reduction=model2` built is reused */
    char cache[4200], def_path[4096];
    rc = csub_study_reduced_path(m, 0, def_path, sizeof def_path);
    if (rc) return CSUB_ERROR(ctx, rc, "accuracy: no cache path for the reduced basis");
    size_t L = strlen(def_path);
    if (L > 8 && strcmp(def_path + L - 8, ".csubred") == 0) def_path[L - 8] = 0;
    snprintf(cache, sizeof cache, "%s-%.12s.csubred", def_path, m->hash);
    if ((rc = csub_study_reduce(ctx, m, 0, cache, 0, &a->red, NULL, NULL))) return rc;
    rc = csub_study_fe_build(ctx, m, 0, NULL, CSUB_SUPPORT_FREE, &a->s);
  } else {
    rc = csub_study_fe_build(ctx, m, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &a->s);
  }
  if (rc) return rc;
  memset(&a->fm, 0, sizeof a->fm);
  memcpy(a->fm.axis, mo->axis, sizeof a->fm.axis);
  memcpy(a->fm.origin, m->nodes[frame].position, sizeof a->fm.origin);
  a->fm.eval = model_law;
  a->fm.user = (void *)mo;
  if (a->run_ctl)
    csub_acc_ctl_options(a); /* the run's equations (docs/accuracy.md) */
  else
    csub_dyn_options_default(&a->o);
  a->o.max_steps = m->solver.max_steps > 0 ? m->solver.max_steps : 100000;
  a->o.max_step = m->solver.max_step;
  a->o.tip_point = a->s->node_point[tip];
  a->o.share = 1;
  for (int i = 0; i < sub->n_bcs; i++)
    if (sub->bcs[i].kind == CSUB_BC_SYMMETRY) a->o.share *= 0.5;
  if (m->has_gravity) memcpy(a->o.gravity, m->gravity, sizeof a->o.gravity);
  if (a->o.tip_point < 0)
    return CSUB_ERROR(ctx, CSUB_EINPUT, "%s: accuracy: tip node not on the substructure", m->path);
  return CSUB_OK;
}

/* The dynamics object of the set-up: full or reduced substructure. */
static int make_dyn(csub_context *ctx, const acc_setup *a, const csub_dyn_options *o, csub_dyn **d)
{
  if (a->red) return csub_dyn_create_reduced(ctx, a->red, a->s->fe, &a->fm, o, d);
  /* a full run's checkpoint holds the dissipated energy of its post-critical damping
   * (run.c, docs/dynamics.md §4h): the same state layout, β stays the model's */
  csub_dyn_options of = *o;
  if (a->ckpt && of.linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU) of.damping_beta_switch = 1;
  return csub_dyn_create(ctx, a->s->fe, &a->fm, &of, d);
}

/* The initial state of every run: rest at t = 0 (csub_dyn_init), or the start checkpoint
 * of a `corosub run` (csub_dyn_checkpoint_read at its t0). A reduced run's checkpoint is in
 * the run's modal coordinates with its quasi-static layout (docs/dynamics.md §4b, §4d), so
 * the same modal condensation is applied first; then every coordinate is made dynamic
 * there (csub_dyn_modal_dynamic), as this study integrates all of them. */
static int start(csub_context *ctx, const acc_setup *a, csub_dyn *d)
{
  int rc = CSUB_OK;
  if (a->run_ctl) { /* the run's layout and controller; a checkpoint's layout is read */
    if ((rc = csub_acc_ctl_prepare(a, d))) return rc;
    if (!a->ckpt) return csub_dyn_init(d, 0, NULL, NULL);
    csub_real extra[1024];
    return csub_dyn_checkpoint_read(d, a->ckpt, extra, 1024, NULL);
  }
  if (!a->ckpt) return csub_dyn_init(d, 0, NULL, NULL);
  if (a->red) {
    rc = csub_dyn_modal_condense(d, a->f_qs, NULL, NULL);
    if (rc == CSUB_EINPUT) { /* massless coordinates: the run had no modal coordinates */
      csub_context_clear_error(ctx);
      rc = CSUB_OK;
    }
    if (rc) return rc;
  }
  csub_real extra[1024]; /* the run's own values (NX of run.c): not needed here */
  rc = csub_dyn_checkpoint_read(d, a->ckpt, extra, 1024, NULL);
  if (rc == CSUB_OK && a->red) rc = csub_dyn_modal_dynamic(d, NULL);
  return rc;
}

static csub_real tip_of(const acc_setup *a, const csub_dyn_quantities *q)
{
  if (a->component >= 0) return q->tip[a->component];
  return sqrt(q->tip[0] * q->tip[0] + q->tip[1] * q->tip[1] + q->tip[2] * q->tip[2]);
}

/* Per-sample bookkeeping of a row: the tip, the energy balance B = T + W − W_drive + D
 * against its start value, the dissipated energy, the tip's peak. */
typedef struct acc_track {
  csub_real b0, d0, eres, emax, diss, peak, t_peak;
} acc_track;

static void track(const acc_setup *a, acc_track *tr, int k, const csub_dyn_quantities *q,
                  csub_accuracy_row *row)
{
  csub_real b = q->kinetic + q->strain - q->work + q->dissipated;
  a->tip[k] = tip_of(a, q);
  if (k == 0) {
    tr->b0 = b;
    tr->d0 = q->dissipated;
    tr->eres = tr->peak = tr->emax = 0;
    tr->t_peak = q->t;
  }
  tr->eres = fmax(tr->eres, fabs(b - tr->b0));
  tr->emax = fmax(tr->emax, q->kinetic + q->strain);
  tr->diss = q->dissipated - tr->d0;
  if (fabs(a->tip[k]) > tr->peak) {
    tr->peak = fabs(a->tip[k]);
    tr->t_peak = q->t;
  }
  row->energy_residual_j = tr->eres;
  row->energy_max_j = tr->emax;
  row->dissipated_j = tr->diss;
  row->tip_peak_m = tr->peak;
  row->tip_peak_s = tr->t_peak;
}

/* One IDA run at rtol/atol: the tip at the sample times into a->tip, the final q into q.
 * With the run's controller the switch happens at IDA's own event (a reduced model's
 * located zero of λ_1) or sample (a full model's tangent count). */
static int run_ida(csub_context *ctx, acc_setup *a, csub_real rtol, csub_real atol,
                   csub_real *q_final, csub_accuracy_row *row)
{
  csub_dyn *d = NULL;
  csub_dyn_options o = a->o;
  o.rtol = rtol;
  o.atol = atol;
  acc_switch sw = {0, 0, NAN};
  acc_track tk;
  double w0 = csub_wall_seconds();
  int rc = make_dyn(ctx, a, &o, &d);
  if (rc == CSUB_OK) rc = start(ctx, a, d);
  csub_dyn_stats s0; /* a checkpoint carries the run's counters: count from here */
  memset(&s0, 0, sizeof s0);
  if (rc == CSUB_OK) csub_dyn_get_stats(d, &s0);
  csub_dyn_quantities q;
  if (rc == CSUB_OK && (rc = csub_dyn_get_quantities(d, &q)) == CSUB_OK) track(a, &tk, 0, &q, row);
  for (int k = 1; k <= a->ns && rc == CSUB_OK; k++) {
    csub_real tr, tk_out = a->t0 + (a->t_end - a->t0) * k / a->ns;
    int ev;
    rc = csub_dyn_advance(d, tk_out, &tr, &ev);
    while (rc == CSUB_OK && ev == CSUB_DYN_TANGENT_CROSSING) {
      if ((rc = csub_acc_ctl_crossing(a, d, tr, &sw))) break;
      rc = csub_dyn_advance(d, tk_out, &tr, &ev);
    }
    if (rc == CSUB_OK) rc = csub_dyn_get_quantities(d, &q);
    if (rc == CSUB_OK) track(a, &tk, k, &q, row);
    if (rc == CSUB_OK && a->run_ctl) rc = csub_acc_ctl_sample(a, d, tr, &sw);
  }
  row->switch_s = sw.t;
  if (rc == CSUB_OK) {
    const csub_real *y;
    csub_dyn_state(d, &y, NULL);
    memcpy(q_final, y, (size_t)a->n * sizeof *q_final);
  }
  row->wall_time_s = csub_wall_seconds() - w0;
  if (d) {
    csub_dyn_stats st;
    csub_dyn_get_stats(d, &st);
    row->steps = st.steps - s0.steps;
    row->residual_evals = st.residual_evals - s0.residual_evals;
    row->jacobian_evals = st.jacobian_evals - s0.jacobian_evals;
    row->newton_iters = st.newton_iters - s0.newton_iters;
  }
  csub_dyn_free(&d);
  return rc;
}

static int ga_res(void *u, csub_real t, const csub_real *y, const csub_real *yp, csub_real *F)
{
  return csub_dyn_residual(u, t, y, yp, F);
}

static int ga_jac(void *u, csub_real t, const csub_real *y, const csub_real *yp, csub_real cj,
                  const csub_sparse **J)
{
  return csub_dyn_jacobian(u, t, y, yp, cj, J);
}

/* One generalized-α run with nsteps fixed steps, from IDA's consistent initial state;
 * with the run's controller the switch at the reference's switch time. */
static int run_ga(csub_context *ctx, acc_setup *a, long nsteps, csub_real rho, csub_real *q_final,
                  csub_accuracy_row *row)
{
  csub_dyn *d = NULL;
  csub_ga *g = NULL;
  acc_switch sw = {0, 0, NAN};
  acc_track tk;
  csub_ga_stats st = {0}; /* counters before a restart at the switch */
  double w0 = csub_wall_seconds();
  int rc = make_dyn(ctx, a, &a->o, &d);
  if (rc == CSUB_OK) rc = start(ctx, a, d);
  const csub_real *y0 = NULL, *yp0 = NULL;
  if (rc == CSUB_OK) rc = csub_dyn_state(d, &y0, &yp0);
  if (rc == CSUB_OK)
    rc = csub_ga_create(ctx, csub_dyn_n_state(d), rho, a->ga_newton_rtol, 1e-14, ga_res, ga_jac, d,
                        &g);
  if (rc == CSUB_OK) rc = csub_ga_init(g, a->t0, y0, yp0);
  csub_dyn_quantities q;
  const csub_real *y, *yp;
  csub_real t;
  if (rc == CSUB_OK && (rc = csub_dyn_get_quantities(d, &q)) == CSUB_OK) track(a, &tk, 0, &q, row);
  long per = nsteps / a->ns;
  csub_real h = (a->t_end - a->t0) / (csub_real)nsteps;
  for (long s = 1; s <= nsteps && rc == CSUB_OK; s++) {
    /* the step that contains the reference's switch is split there (one step more): the
     * switch at the same time as the reference, not up to h later, and the grid kept */
    csub_real hs = h, tn;
    csub_ga_state(g, &tn, NULL, NULL);
    if (a->run_ctl && !sw.on && a->t_switch_ref > tn + 1e-6 * h &&
        a->t_switch_ref < tn + h * (1 - 1e-6)) {
      rc = csub_ga_step(g, a->t_switch_ref - tn);
      if (rc == CSUB_OK) rc = csub_acc_ctl_ga(a, d, g, &sw, &st);
      hs = tn + h - a->t_switch_ref;
    }
    if (rc == CSUB_OK) rc = csub_ga_step(g, hs);
    if (rc == CSUB_OK && s % per == 0) {
      csub_ga_state(g, &t, &y, &yp);
      rc = csub_dyn_eval_quantities(d, t, y, yp, &q);
      if (rc == CSUB_OK) track(a, &tk, (int)(s / per), &q, row);
    }
    if (rc == CSUB_OK && a->run_ctl) rc = csub_acc_ctl_ga(a, d, g, &sw, &st);
  }
  row->switch_s = sw.t;
  if (rc == CSUB_OK) {
    csub_ga_state(g, &t, &y, &yp);
    memcpy(q_final, y, (size_t)a->n * sizeof *q_final);
  }
  row->wall_time_s = csub_wall_seconds() - w0;
  if (g) {
    csub_ga_stats s1;
    csub_ga_get_stats(g, &s1);
    row->steps = st.steps + s1.steps;
    row->residual_evals = st.residual_evals + s1.residual_evals;
    row->jacobian_evals = st.jacobian_evals + s1.jacobian_evals;
    row->newton_iters = st.newton_iters + s1.newton_iters;
  }
  row->step = h;
  csub_ga_free(&g);
  csub_dyn_free(&d);
  return rc;
}

/* Errors of the run just made against the reference. */
static void errors(const acc_setup *a, const csub_real *q, csub_accuracy_row *row,
                   csub_real tip_ref_max, csub_real *err_tip_end)
{
  csub_real et = 0, eq = 0, nq = 0;
  row->deviation_s = NAN; /* the end of this row's window of 1 % agreement */
  for (int k = 0; k <= a->ns; k++) {
    csub_real e = fabs(a->tip[k] - a->tip_ref[k]);
    et = fmax(et, e);
    if (isnan(row->deviation_s) && e > 0.01 * tip_ref_max)
      row->deviation_s = a->t0 + (a->t_end - a->t0) * k / a->ns;
  }
  for (csub_index i = 0; i < a->n; i++) {
    eq = fmax(eq, fabs(q[i] - a->q_ref[i]));
    nq = fmax(nq, fabs(a->q_ref[i]));
  }
  row->err_tip = et / tip_ref_max;
  *err_tip_end = fabs(a->tip[a->ns] - a->tip_ref[a->ns]) / tip_ref_max;
  row->err_final = eq / nq;
}

static int write_files(csub_context *ctx, const csub_accuracy_result *r, const char *dir,
                       const csub_accuracy_options *o, const csub_model *m,
                       const csub_real *err_tip_end, const acc_setup *a)
{
  static const char *const cols[] = {
      "method",         "rtol",         "step_s",          "err_tip_rel",
      "err_final_rel",  "wall_time_s",  "steps",           "residual_evals",
      "jacobian_evals", "newton_iters", "err_tip_end_rel", "energy_residual_J",
      "energy_max_J",   "dissipated_J", "tip_peak_m",      "tip_peak_s",
      "switch_s",       "deviation_s"};
  char path[4200];
  snprintf(path, sizeof path, "%s/accuracy.csv", dir);
  csub_table *t = NULL;
  int rc = csub_table_open(ctx, path, (int)(sizeof cols / sizeof cols[0]), cols, &t);
  if (rc) return rc;
  for (int i = 0; i < r->n_rows && !rc; i++) {
    const csub_accuracy_row *w = &r->rows[i];
    csub_table_put_text(t, w->method);
    csub_table_put_real(t, w->rtol);
    csub_table_put_real(t, w->step);
    csub_table_put_real(t, w->err_tip);
    csub_table_put_real(t, w->err_final);
    csub_table_put_real(t, w->wall_time_s);
    csub_table_put_int(t, w->steps);
    csub_table_put_int(t, w->residual_evals);
    csub_table_put_int(t, w->jacobian_evals);
    csub_table_put_int(t, w->newton_iters);
    csub_table_put_real(t, err_tip_end[i]);
    csub_table_put_real(t, w->energy_residual_j);
    csub_table_put_real(t, w->energy_max_j);
    csub_table_put_real(t, w->dissipated_j);
    csub_table_put_real(t, w->tip_peak_m);
    csub_table_put_real(t, w->tip_peak_s);
    csub_table_put_real(t, w->switch_s);
    csub_table_put_real(t, w->deviation_s);
    rc = csub_table_end_row(t);
  }
  int rc2 = csub_table_close(&t, rc == CSUB_OK);
  if (rc) return rc;
  if (rc2) return rc2;
  static const char *const rcols[] = {"time_s", "tip_ref_m"};
  snprintf(path, sizeof path, "%s/reference.csv", dir);
  if ((rc = csub_table_open(ctx, path, 2, rcols, &t))) return rc;
  for (int k = 0; k <= a->ns && !rc; k++) {
    csub_real row[2] = {a->t0 + (a->t_end - a->t0) * k / a->ns, a->tip_ref[k]};
    rc = csub_table_row(t, row);
  }
  rc2 = csub_table_close(&t, rc == CSUB_OK);
  if (rc) return rc;
  if (rc2) return rc2;
  csub_json *js = NULL;
  if (csub_json_create(&js)) return CSUB_ENOMEM;
  csub_json_string(js, "model", m->name);
  csub_json_real(js, "t_start_s", a->t0);
  if (a->ckpt) csub_json_string(js, "start_checkpoint", a->ckpt);
  csub_json_real(js, "t_end_s", o->t_end);
  csub_json_int(js, "samples", o->n_samples);
  csub_json_real(js, "rho_inf", o->rho_inf);
  csub_json_real(js, "ga_newton_rtol", o->ga_newton_rtol);
  csub_json_real(js, "reference_rtol", o->ref_rtol);
  csub_json_real(js, "reference_wall_time_s", r->ref_wall_time_s);
  csub_json_int(js, "reference_steps", r->ref_steps);
  csub_json_real(js, "tip_ref_max_m", r->tip_ref_max_m);
  csub_json_string(js, "controller", a->run_ctl ? "run" : "undamped");
  csub_json_real(js, "reference_energy_residual_J", r->ref.energy_residual_j);
  csub_json_real(js, "reference_dissipated_J", r->ref.dissipated_j);
  csub_json_real(js, "reference_energy_max_J", r->ref.energy_max_j);
  csub_json_real(js, "reference_tip_peak_s", r->ref.tip_peak_s);
  csub_json_real(js, "reference_switch_s", r->ref.switch_s);
  csub_json_begin_array(js, "runs");
  for (int i = 0; i < r->n_rows; i++) {
    const csub_accuracy_row *w = &r->rows[i];
    csub_json_begin_object(js, NULL);
    csub_json_string(js, "method", w->method);
    csub_json_real(js, "rtol", w->rtol);
    csub_json_real(js, "step_s", w->step);
    csub_json_real(js, "err_tip_rel", w->err_tip);
    csub_json_real(js, "err_final_rel", w->err_final);
    csub_json_real(js, "wall_time_s", w->wall_time_s);
    csub_json_int(js, "steps", w->steps);
    csub_json_int(js, "residual_evals", w->residual_evals);
    csub_json_int(js, "jacobian_evals", w->jacobian_evals);
    csub_json_int(js, "newton_iters", w->newton_iters);
    csub_json_real(js, "err_tip_end_rel", err_tip_end[i]);
    csub_json_real(js, "energy_residual_J", w->energy_residual_j);
    csub_json_real(js, "energy_max_J", w->energy_max_j);
    csub_json_real(js, "dissipated_J", w->dissipated_j);
    csub_json_real(js, "tip_peak_m", w->tip_peak_m);
    csub_json_real(js, "tip_peak_s", w->tip_peak_s);
    csub_json_real(js, "switch_s", w->switch_s);
    csub_json_real(js, "deviation_s", w->deviation_s);
    csub_json_bool(js, "failed", w->failed);
    csub_json_end_object(js);
  }
  csub_json_end_array(js);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  rc = csub_json_write(ctx, js, path);
  csub_json_free(&js);
  return rc;
}

/* The controller: the option, else the model parameter accuracy_controller, else undamped. */
static int controller_of(csub_context *ctx, const csub_model *m, csub_accuracy_controller c,
                         int *run_ctl)
{
  *run_ctl = c == CSUB_ACCURACY_RUN;
  if (c == CSUB_ACCURACY_UNDAMPED || c == CSUB_ACCURACY_RUN) return CSUB_OK;
  if (c != CSUB_ACCURACY_CONTROLLER_MODEL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "accuracy: controller %d: expected 0, 1 or 2", (int)c);
  const csub_model_param *p = NULL;
  if (csub_model_parameter(m, "accuracy_controller", &p) != CSUB_OK || !p) return CSUB_OK;
  if (p->is_string && (strcmp(p->string, "run") == 0 || strcmp(p->string, "undamped") == 0)) {
    *run_ctl = strcmp(p->string, "run") == 0;
    return CSUB_OK;
  }
  return csub_model_report(ctx, CSUB_EINPUT, &p->loc, "parameters.accuracy_controller",
                           "expected undamped (every coordinate dynamic, no damping) or run "
                           "(the post-critical controller of `corosub run`)");
}

int csub_study_accuracy(csub_context *ctx, const csub_model *model,
                        const csub_accuracy_options *opts, const char *dir,
                        csub_accuracy_result *result)
{
  static const csub_real rtol_default[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  if (!model) return CSUB_ERROR(ctx, CSUB_EINVAL, "accuracy: NULL model");
  csub_accuracy_options o;
  memset(&o, 0, sizeof o);
  if (opts) o = *opts;
  if (!o.rtol) {
    o.rtol = rtol_default;
    o.n_rtol = 7;
  }
  if (o.ref_rtol <= 0) o.ref_rtol = 1e-10;
  if (o.rho_inf <= 0) o.rho_inf = 0.9;
  if (o.t_end <= 0) o.t_end = model->solver.t_end;
  if (o.n_samples <= 0) o.n_samples = 200;
  if (!(o.ga_newton_rtol > 0)) o.ga_newton_rtol = 1e-10;
  long ga_default[4];
  if (!o.ga_steps) {
    for (int i = 0; i < 4; i++) ga_default[i] = (long)o.n_samples << i;
    o.ga_steps = ga_default;
    o.n_ga = 4;
  }
  if (o.n_rtol + o.n_ga > 32 || o.n_rtol < 0 || o.n_ga < 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "accuracy: at most 32 runs");
  for (int i = 0; i < o.n_ga; i++)
    if (o.ga_steps[i] < o.n_samples || o.ga_steps[i] % o.n_samples)
      return CSUB_ERROR(ctx, CSUB_EINVAL,
                        "accuracy: generalized-alpha steps %ld: not a "
                        "multiple of the %d samples",
                        o.ga_steps[i], o.n_samples);
  acc_setup a;
  memset(&a, 0, sizeof a);
  a.t_end = o.t_end;
  a.ns = o.n_samples;
  a.ga_newton_rtol = o.ga_newton_rtol;
  csub_accuracy_result r;
  memset(&r, 0, sizeof r);
  csub_real *q = NULL;
  csub_real err_tip_end[32]; /* |u_tip − u_tip,ref| at t_end / max |u_tip,ref| per row */
  for (int i = 0; i < 32; i++) err_tip_end[i] = NAN;
  a.ctx = ctx;
  a.m = model;
  a.t_switch_ref = NAN;
  int rc = controller_of(ctx, model, o.controller, &a.run_ctl);
  if (rc) goto done;
  {
    csub_run_options ro; /* the run's defaults: ζ and the dwell */
    csub_run_options_default(&ro);
    a.zeta = ro.post_critical_damping;
    a.error_energy = ro.post_critical_error == CSUB_RUN_ERROR_ENERGY;
    a.dwell = ro.instability_dwell;
  }
  if ((rc = setup(ctx, model, &a))) goto done;
  /* the start checkpoint: the option, else the model's parameter accuracy_start_checkpoint */
  a.ckpt = o.start_checkpoint && o.start_checkpoint[0] ? o.start_checkpoint : NULL;
  const csub_model_param *pc = NULL;
  if (!a.ckpt && csub_model_parameter(model, "accuracy_start_checkpoint", &pc) == CSUB_OK && pc) {
    if (!pc->is_string) {
      rc = csub_model_report(ctx, CSUB_EINPUT, &pc->loc, "parameters.accuracy_start_checkpoint",
                             "expected the path of a checkpoint.bin of `corosub run`");
      goto done;
    }
    if (pc->string[0]) a.ckpt = pc->string;
  }
  {
    csub_real qs = model->solver.quasi_static_above_hz; /* the run's rule (run.c) */
    a.f_qs = !a.red ? 0 : qs > 0 ? qs : qs < 0 ? 0 : csub_dyn_modal_auto_quasistatic(a.red);
  }
  {
    csub_dyn *probe = NULL; /* the state size; the start time of a checkpoint */
    if ((rc = make_dyn(ctx, &a, &a.o, &probe))) goto done;
    a.n = csub_dyn_n_coords(probe);
    if (a.ckpt) {
      csub_dyn_quantities q0;
      rc = start(ctx, &a, probe);
      if (rc == CSUB_OK) rc = csub_dyn_get_quantities(probe, &q0);
      if (rc == CSUB_OK) a.t0 = q0.t;
      if (rc == CSUB_OK && !(a.t0 < a.t_end))
        rc = CSUB_ERROR(ctx, CSUB_EINVAL,
                        "accuracy: checkpoint %s is at t = %g s, not before "
                        "t_end = %g s",
                        a.ckpt, a.t0, a.t_end);
      if (rc == CSUB_OK)
        csub_log(ctx, 1, "accuracy: start_checkpoint = %s, t_start_s = %.9g", a.ckpt, a.t0);
    }
    csub_dyn_free(&probe);
    if (rc) goto done;
  }
  r.t_start_s = a.t0;
  r.controller = a.run_ctl ? CSUB_ACCURACY_RUN : CSUB_ACCURACY_UNDAMPED;
  a.tip_ref = malloc((size_t)(a.ns + 1) * sizeof *a.tip_ref);
  a.tip = malloc((size_t)(a.ns + 1) * sizeof *a.tip);
  a.q_ref = malloc((size_t)a.n * sizeof *a.q_ref);
  q = malloc((size_t)a.n * sizeof *q);
  if (!a.tip_ref || !a.tip || !a.q_ref || !q) {
    rc = CSUB_ENOMEM;
    goto done;
  }
  csub_accuracy_row ref = {0};
  rc = run_ida(ctx, &a, o.ref_rtol, 1e-2 * o.ref_rtol, a.q_ref, &ref);
  if (rc) {
    rc = CSUB_ERROR(ctx, CSUB_ECONV, "accuracy: the reference run (rtol %g) failed: %s", o.ref_rtol,
                    csub_context_last_error(ctx));
    goto done;
  }
  memcpy(a.tip_ref, a.tip, (size_t)(a.ns + 1) * sizeof *a.tip);
  a.t_switch_ref = ref.switch_s;
  ref.method = "ida";
  ref.rtol = o.ref_rtol;
  r.ref = ref;
  r.ref_wall_time_s = ref.wall_time_s;
  r.ref_steps = ref.steps;
  for (int k = 0; k <= a.ns; k++) r.tip_ref_max_m = fmax(r.tip_ref_max_m, fabs(a.tip_ref[k]));
  csub_log(ctx, 1,
           "accuracy: reference rtol = %g, steps = %ld, wall_time_s = %.3f, "
           "tip_ref_max_m = %.6g, controller = %s, switch_s = %.9g, energy_residual_J = %.3e, "
           "dissipated_J = %.6g",
           o.ref_rtol, ref.steps, ref.wall_time_s, r.tip_ref_max_m, a.run_ctl ? "run" : "undamped",
           ref.switch_s, ref.energy_residual_j, ref.dissipated_j);
  csub_real tip_scale = r.tip_ref_max_m > 0 ? r.tip_ref_max_m : 1;
  for (int i = 0; i < o.n_rtol + o.n_ga; i++) {
    csub_accuracy_row *w = &r.rows[r.n_rows++];
    int is_ida = i < o.n_rtol, rr;
    w->method = is_ida ? "ida" : "genalpha";
    w->rtol = is_ida ? o.rtol[i] : NAN;
    if (is_ida)
      rr = run_ida(ctx, &a, o.rtol[i], 1e-2 * o.rtol[i], q, w);
    else
      rr = run_ga(ctx, &a, o.ga_steps[i - o.n_rtol], o.rho_inf, q, w);
    if (is_ida && w->steps > 0) w->step = (a.t_end - a.t0) / (csub_real)w->steps;
    if (rr == CSUB_ECONV || rr == CSUB_ESOLVER || rr == CSUB_ESINGULAR) {
      w->failed = 1;
      w->err_tip = w->err_final = w->deviation_s = NAN;
      csub_log(ctx, 1, "accuracy: %s run failed: %s", w->method, csub_context_last_error(ctx));
      continue;
    }
    if (rr) {
      rc = rr;
      goto done;
    }
    errors(&a, q, w, tip_scale, &err_tip_end[r.n_rows - 1]);
    csub_log(ctx, 1,
             "accuracy: method = %s, rtol = %g, step_s = %.4g, err_tip_rel = %.3e, "
             "err_tip_end_rel = %.3e, err_final_rel = %.3e, wall_time_s = %.3f, steps = %ld, "
             "residual_evals = %ld, jacobian_evals = %ld, energy_residual_J = %.3e, "
             "dissipated_J = %.6g, tip_peak_m = %.6g at %.6g s, switch_s = %.9g, "
             "deviation_s = %.6g",
             w->method, w->rtol, w->step, w->err_tip, err_tip_end[r.n_rows - 1], w->err_final,
             w->wall_time_s, w->steps, w->residual_evals, w->jacobian_evals, w->energy_residual_j,
             w->dissipated_j, w->tip_peak_m, w->tip_peak_s, w->switch_s, w->deviation_s);
  }
  if (dir) rc = write_files(ctx, &r, dir, &o, model, err_tip_end, &a);
done:
  if (result) *result = r;
  free(q);
  free(a.tip_ref);
  free(a.tip);
  free(a.q_ref);
  csub_study_fe_free(&a.s);
  csub_reduced_free(&a.red);
  return rc;
}
