/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sweep point of a model: `corosub run` with the overridden parameter, judged by the criterion. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/output.h"
#include "corosub/study.h"
#include "study/sweep_tangent.h"

#define M_PI_VALUE 3.14159265358979323846 /* -std=c11 hides M_PI */

typedef struct model_sweep {
  const char *model_path;
  int n_sets;
  const char **sets; /* the user's overrides minus the swept parameter, + 1 slot */
  const char *param;
  int criterion;
  csub_real bound; /* TIP: fraction; ENERGY: J; TANGENT: dwell time [s] */
  csub_context *ctx;
  int threads; /* csub_run_options.threads of each point (0: the model's) */
} model_sweep;

/* The lowest eigenvalue of the frozen-time linearization along the maneuver, one per
 * snapshot of the stiffness study (MANEUVER kind): mu = sign(f) (2 pi f)^2 [rad^2/s^2]
 * for its lowest frequency f (negative f = a real growth rate: divergence). */
typedef struct tangent_trace {
  int n, cap;
  csub_real *t, *mu;
} tangent_trace;

static int tangent_cb(void *user, const csub_study_stiffness_sample *s)
{
  tangent_trace *tr = user;
  if (tr->n == tr->cap) {
    int cap = 2 * tr->cap + 64;
    csub_real *t = realloc(tr->t, (size_t)cap * sizeof *t);
    if (!t) return 1;
    tr->t = t;
    csub_real *mu = realloc(tr->mu, (size_t)cap * sizeof *mu);
    if (!mu) return 1;
    tr->mu = mu;
    tr->cap = cap;
  }
  csub_real f = s->n > 0 ? s->freq_hz[0] : NAN, w = 2 * M_PI_VALUE * f;
  tr->t[tr->n] = s->parameter;
  tr->mu[tr->n] = f < 0 ? -w * w : w * w;
  tr->n++;
  return 0;
}

/* Time mu crosses 0 between samples k and k+1 (linear interpolation). */
static csub_real zero_time(const tangent_trace *tr, int k)
{
  csub_real a = tr->mu[k], b = tr->mu[k + 1];
  return a == b ? tr->t[k] : tr->t[k] + a / (a - b) * (tr->t[k + 1] - tr->t[k]);
}

/* Verdict of the tangent criterion: unstable when mu < 0 on an interval longer than the
 * dwell time (intervals from the linear interpolation of mu between snapshots; a dwell of
 * 0 needs one negative snapshot). t_inst = start of the first such interval + dwell is
 * when the criterion is met. The indicator 1 − mu_d / mu_0 (mu_0 = |mu| of the first
 * snapshot; mu_d = the lowest over snapshot windows of at least the dwell of the highest mu
 * in the window) is < 1 for a sustained-stable run, > 1 for an unstable one. */
static void tangent_verdict(tangent_trace *tr, csub_real dwell, csub_sweep_point *out)
{
  /* the stiffness study drops eigenvalues s ~ 0 (it takes them for the drive-work row),
   * so a snapshot taken right where the lowest eigenvalue passes through zero reports the
   * next mode instead: a value above both neighbours while they differ in sign is that
   * case, replaced by the interpolation of its neighbours */
  for (int k = 1; k + 1 < tr->n; k++) {
    csub_real a = tr->mu[k - 1], b = tr->mu[k + 1];
    if (a * b < 0 && tr->mu[k] > fmax(a, b))
      tr->mu[k] = a + (b - a) * (tr->t[k] - tr->t[k - 1]) / (tr->t[k + 1] - tr->t[k - 1]);
  }
  out->verdict = CSUB_SWEEP_STABLE;
  out->t_instability_s = NAN;
  csub_real mu0 = tr->n > 0 && tr->mu[0] != 0 ? fabs(tr->mu[0]) : 1;
  csub_real mud = INFINITY;
  for (int i = 0; i < tr->n; i++) {
    csub_real hi = tr->mu[i];
    int j = i;
    while (j + 1 < tr->n && tr->t[j] - tr->t[i] < dwell) hi = fmax(hi, tr->mu[++j]);
    if (tr->t[j] - tr->t[i] >= dwell) mud = fmin(mud, hi);
  }
  if (!isfinite(mud)) mud = tr->n > 0 ? tr->mu[tr->n - 1] : 0;
  for (int k = 0; k < tr->n; k++) {
    if (!(tr->mu[k] < 0)) continue;
    csub_real t0 = k > 0 ? zero_time(tr, k - 1) : tr->t[0];
    int e = k;
    while (e + 1 < tr->n && tr->mu[e + 1] < 0) e++;
    csub_real t1 = e + 1 < tr->n ? zero_time(tr, e) : tr->t[e];
    if (t1 - t0 >= dwell) {
      out->verdict = CSUB_SWEEP_UNSTABLE;
      out->t_instability_s = t0 + dwell;
      break;
    }
    k = e;
  }
  out->indicator = 1 - mud / mu0;
  if (out->verdict == CSUB_SWEEP_UNSTABLE)
    out->indicator = fmax(out->indicator, 1);
  else
    out->indicator = fmin(out->indicator, 1 - 1e-12);
}

/* One point under the tangent criterion: the stiffness study of the maneuver (IDA as
 * `run`, frozen-time linearization at snapshots; the model's stiffness_points, or 41) into
 * the point's folder, judged by tangent_verdict. */
static int eval_tangent(model_sweep *ms, csub_model *m, const char *dir, csub_sweep_point *out)
{
  csub_context *ctx = ms->ctx;
  csub_study_stiffness_options so;
  memset(&so, 0, sizeof so);
  int rc = csub_study_stiffness_options_from_model(ctx, m, &so);
  if (rc) return rc;
  so.kind = CSUB_STIFFNESS_MANEUVER;
  if (so.n_points <= 0) so.n_points = 41;
  if (so.n_modes <= 0) so.n_modes = 2;
  tangent_trace tr = {0};
  so.point_cb = tangent_cb;
  so.point_user = &tr;
  rc = csub_study_stiffness(ctx, m, dir, &so);
  out->steps = -1;
  out->tip_max_m = NAN;
  if (rc == CSUB_ECONV || rc == CSUB_ESOLVER) {
    out->verdict = CSUB_SWEEP_FAILED;
    out->indicator = out->t_instability_s = NAN;
    snprintf(out->message, sizeof out->message, "%s", csub_context_last_error(ctx));
    rc = CSUB_OK;
  } else if (rc == CSUB_OK && tr.n < so.n_points) {
    rc = CSUB_ERROR(ctx, CSUB_ENOMEM, "sweep: tangent: %d of %d snapshots recorded", tr.n,
                    so.n_points);
  } else if (rc == CSUB_OK) {
    tangent_verdict(&tr, ms->bound, out);
  }
  free(tr.t);
  free(tr.mu);
  return rc;
}

/* The tip measure of the run study (run.c): the first relative_displacement output's
 * component (its magnitude if it names none), distance from the frame origin. */
static void tip_setup(const csub_model *m, int *component, csub_real *dist)
{
  const csub_model_substructure *sub = &m->substructures[0];
  int tip = -1;
  *component = -1;
  for (int i = 0; i < m->outputs.n_quantities && tip < 0; i++)
    if (m->outputs.quantities[i].kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT) {
      tip = m->outputs.quantities[i].node_index;
      *component = m->outputs.quantities[i].component;
    }
  if (tip < 0) tip = sub->interfaces[sub->n_interfaces - 1].node_index;
  const csub_real *a = m->nodes[sub->interfaces[0].node_index].position;
  const csub_real *b = m->nodes[tip].position;
  *dist = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
               (a[2] - b[2]) * (a[2] - b[2]));
}

/* dir/history.csv, else its .partial (NULL if neither is readable). */
static csub_csv *read_history(const char *dir)
{
  char path[4200];
  csub_csv *t = NULL;
  snprintf(path, sizeof path, "%s/history.csv", dir);
  if (csub_csv_read(NULL, path, &t) == CSUB_OK) return t;
  snprintf(path, sizeof path, "%s/history.csv.partial", dir);
  if (csub_csv_read(NULL, path, &t) == CSUB_OK) return t;
  return NULL;
}

/* The columns named want[0..n-1] (col[i]); the largest index, −1 if one is missing. */
static int history_columns(const csub_csv *t, int n, const char *const *want, int *col)
{
  int maxc = 0;
  for (int i = 0; i < n; i++) {
    col[i] = csub_csv_column(t, want[i]);
    if (col[i] < 0) return -1;
    maxc = col[i] > maxc ? col[i] : maxc;
  }
  return maxc;
}

/* Scan history.csv (or its .partial): peak measure and the first time the criterion
 * holds (linear interpolation between samples). */
static int scan_history(const char *dir, int criterion, int component, csub_real bound_abs,
                        csub_real *peak, csub_real *peak_tip, csub_real *t_cross, csub_real *t_last)
{
  csub_csv *text = read_history(dir);
  *peak = *peak_tip = 0;
  *t_cross = NAN;
  *t_last = 0;
  if (!text) return CSUB_EIO;
  /* columns of run.c's history.csv */
  static const char *const want[5] = {"time_s", "tip_ux_m", "tip_uy_m", "tip_uz_m", "strain_J"};
  int col[5];
  const int maxc = history_columns(text, 5, want, col);
  if (maxc < 0) {
    csub_csv_free(&text);
    return CSUB_EIO;
  }
  csub_real prev_t = 0, prev_v = 0;
  int first = 1;
  for (long k = 0; k < csub_csv_n_rows(text); k++) {
    if (csub_csv_row_cells(text, k) <= maxc) break; /* truncated last row of a partial file */
    csub_real v[5];
    for (int i = 0; i < 5; i++) csub_csv_number(text, k, col[i], &v[i]);
    csub_real t = v[0], u[3] = {v[1], v[2], v[3]};
    csub_real tip =
        component >= 0 ? fabs(u[component]) : sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    csub_real meas = criterion == CSUB_SWEEP_ENERGY ? v[4] : tip;
    *peak = fmax(*peak, meas);
    *peak_tip = fmax(*peak_tip, tip);
    if (isnan(*t_cross) && meas >= bound_abs)
      *t_cross = first ? t : prev_t + (bound_abs - prev_v) / (meas - prev_v) * (t - prev_t);
    prev_t = t;
    prev_v = meas;
    *t_last = t;
    first = 0;
  }
  csub_csv_free(&text);
  return CSUB_OK;
}

/* ---- the tangent criterion from the run's own stability monitor ---------------------- */

#define FAIL_AFTER_FMT "run failed %.6g s after the instability (at t = %.9g s): %s"

/* A point under the tangent criterion judged by the run's stability monitor: unstable when
 * the tangent stayed unstable for the dwell (also when the run failed later: the failure
 * is reported, not judged), failed when the run failed before, else stable.
 * t_instability_s = start of that interval + the dwell (when the criterion is met). */
void csub_sweep_point_from_run(const csub_run_result *res, csub_real dwell, int run_failed,
                               const char *fail_msg, csub_sweep_point *out)
{
  out->tip_max_m = res->tip_max_m;
  out->failure_after_s = NAN;
  out->message[0] = '\0';
  const char *msg = fail_msg && *fail_msg ? fail_msg : "integration failure";
  if (isfinite(res->t_instability_s)) {
    out->verdict = CSUB_SWEEP_UNSTABLE;
    out->t_instability_s = res->t_instability_s + dwell;
    out->indicator = res->indicator;
    if (run_failed) {
      out->failure_after_s = res->t_integrator_s - out->t_instability_s;
      snprintf(out->message, sizeof out->message, FAIL_AFTER_FMT, out->failure_after_s,
               res->t_integrator_s, msg);
    }
  } else if (run_failed) {
    out->verdict = CSUB_SWEEP_FAILED;
    out->t_instability_s = out->indicator = NAN;
    if (res->unstable_longest_s > 0)
      snprintf(out->message, sizeof out->message,
               "%s (tangent negative for %.3g s only, "
               "dwell %g s)",
               msg, res->unstable_longest_s, dwell);
    else
      snprintf(out->message, sizeof out->message, "%s", msg);
  } else {
    out->verdict = CSUB_SWEEP_STABLE;
    out->t_instability_s = NAN;
    out->indicator = res->indicator;
  }
}

static int eval_model(void *user, csub_real value, const char *dir, csub_sweep_point *out)
{
  model_sweep *ms = user;
  csub_context *ctx = ms->ctx;
  double w0 = csub_wall_seconds();
  char kv[CSUB_MODEL_NAME_MAX + 40];
  snprintf(kv, sizeof kv, "%s=%.17g", ms->param, value);
  ms->sets[ms->n_sets] = kv;
  csub_model *m = NULL;
  int rc = csub_model_load(ctx, ms->model_path, ms->n_sets + 1, ms->sets, &m);
  if (rc) return rc;
  int level = csub_context_verbosity(ctx);
  csub_context_set_verbosity(ctx, level > 1 ? level : 0); /* the runs' progress only with -v */
  /* tangent: a full model that declares `stiffness_points` is judged by the stiffness
   * study's frozen-time linearization (gyroscopic pencil); every other model by its run's
   * own stability monitor (csub_run_result, csub_sweep_point_from_run) */
  const csub_model_param *sp = NULL;
  int stiffness_path = ms->criterion == CSUB_SWEEP_TANGENT && m->n_substructures > 0 &&
                       m->substructures[0].reduction.kind == CSUB_REDUCTION_FULL &&
                       csub_model_parameter(m, "stiffness_points", &sp) == CSUB_OK;
  if (stiffness_path) {
    rc = eval_tangent(ms, m, dir, out);
    csub_context_set_verbosity(ctx, level);
    csub_model_free(&m);
    out->wall_time_s = csub_wall_seconds() - w0;
    return rc;
  }
  /* tangent criterion: the run ends as soon as the verdict is decided (the tangent unstable
   * for the dwell), so an unstable point does not integrate the post-buckling motion
   * (docs/sweep.md); the run's stability monitor judges it (csub_run_result) */
  csub_run_options ro;
  csub_run_options_default(&ro);
  ro.threads = ms->threads;
  if (ms->criterion == CSUB_SWEEP_TANGENT) {
    ro.stop_on_instability = 1;
    ro.instability_dwell = ms->bound;
  }
  csub_run_result res;
  rc = csub_study_run_result(ctx, m, dir, &ro, &res);
  csub_context_set_verbosity(ctx, level);
  int run_failed = rc == CSUB_ECONV || rc == CSUB_ESOLVER;
  char fail_msg[sizeof out->message] = "";
  if (run_failed) {
    snprintf(fail_msg, sizeof fail_msg, "%s", csub_context_last_error(ctx));
    out->verdict = CSUB_SWEEP_FAILED;
    snprintf(out->message, sizeof out->message, "%s", fail_msg);
    rc = CSUB_OK;
  } else if (rc) {
    csub_model_free(&m);
    return rc;
  }
  out->steps = res.steps;
  if (ms->criterion == CSUB_SWEEP_TANGENT) {
    csub_model_free(&m);
    csub_sweep_point_from_run(&res, ms->bound, run_failed, fail_msg, out);
    out->wall_time_s = csub_wall_seconds() - w0;
    return CSUB_OK;
  }
  int component;
  csub_real dist, peak, peak_tip, t_cross, t_last;
  tip_setup(m, &component, &dist);
  csub_real bound_abs = ms->criterion == CSUB_SWEEP_TIP ? ms->bound * dist : ms->bound;
  csub_real t_end = m->solver.t_end;
  csub_model_free(&m);
  int rs =
      scan_history(dir, ms->criterion, component, bound_abs, &peak, &peak_tip, &t_cross, &t_last);
  out->tip_max_m = peak_tip;
  out->wall_time_s = csub_wall_seconds() - w0;
  if (out->verdict == CSUB_SWEEP_FAILED) {
    out->indicator = NAN;
    out->t_instability_s = NAN;
    return CSUB_OK;
  }
  if (rs) return CSUB_ERROR(ctx, CSUB_EIO, "sweep: %s: no readable history.csv after the run", dir);
  /* the run stops itself at |u_tip| = 0.25 × distance (its root function): an early
   * stop that was not a failure is an instability even if our measure is just below */
  int stopped_early = t_last < t_end * (1 - 1e-9);
  if (isnan(t_cross) && stopped_early) t_cross = t_last;
  /* indicator: the peak measure over the bound, continuous across the threshold as
   * long as the run goes on past the bound; a run cut short by its own stop has a
   * capped peak, so the missing time ranks earlier stops as more unstable */
  out->indicator = peak / bound_abs;
  if (stopped_early) out->indicator = fmax(out->indicator, 1) + (t_end - t_last) / t_end;
  if (isnan(t_cross)) {
    out->verdict = CSUB_SWEEP_STABLE;
    out->t_instability_s = NAN;
  } else {
    out->verdict = CSUB_SWEEP_UNSTABLE;
    out->t_instability_s = t_cross;
    out->indicator = fmax(out->indicator, 1);
  }
  return CSUB_OK;
}

int csub_study_sweep(csub_context *ctx, const char *model_path, int n_sets, const char *const *sets,
                     const csub_sweep_options *opts, const char *dir, csub_sweep_result *result)
{
  if (!model_path || !opts || !dir || n_sets < 0 || (n_sets > 0 && !sets))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: NULL argument");
  csub_sweep_options o = *opts;
  if (!o.param[0]) snprintf(o.param, sizeof o.param, "accel_scale");
  if (o.criterion == CSUB_SWEEP_TIP && o.bound == 0) o.bound = 0.25;
  if (o.criterion == CSUB_SWEEP_TIP && !(o.bound > 0 && o.bound <= 0.25))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "sweep: criterion tip: bound %g must be in (0, 0.25] "
                      "(a fraction of the tip distance; the run itself stops at 0.25)",
                      o.bound);
  if (o.criterion == CSUB_SWEEP_TANGENT && !(o.bound >= 0 && isfinite(o.bound)))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: criterion tangent: dwell %g s must be >= 0",
                      o.bound);
  if (o.criterion == CSUB_SWEEP_ENERGY && !(o.bound > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "sweep: criterion energy needs a bound > 0 [J] "
                      "(--bound)");
  /* one thread per point when several worker processes share the cores; with one worker
   * the model file's solver.threads (0 = leave it) */
  model_sweep ms = {.model_path = model_path,
                    .param = o.param,
                    .criterion = o.criterion,
                    .bound = o.bound,
                    .ctx = ctx,
                    .threads = o.workers == 1 ? 0 : 1};
  ms.sets = malloc((size_t)(n_sets + 1) * sizeof *ms.sets);
  if (!ms.sets) return CSUB_ENOMEM;
  size_t plen = strlen(o.param);
  for (int i = 0; i < n_sets; i++) /* the swept value replaces a --set of the same name */
    if (!(strncmp(sets[i], o.param, plen) == 0 && sets[i][plen] == '='))
      ms.sets[ms.n_sets++] = sets[i];
  /* check the parameter once here, so that a typo is an input error, not n failed points */
  csub_model *m = NULL;
  int rc = csub_model_load(ctx, model_path, ms.n_sets, ms.sets, &m);
  if (rc == CSUB_OK) {
    const csub_model_param *p = NULL;
    if (csub_model_parameter(m, o.param, &p) != CSUB_OK)
      rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                      "sweep: %s has no parameter '%s' (see its "
                      "`parameters:` block)",
                      model_path, o.param);
    else if (p->is_string)
      rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                      "sweep: parameter '%s' of %s is a string; a sweep "
                      "needs a number",
                      o.param, model_path);
    else if (m->n_substructures < 1 || m->substructures[0].n_interfaces < 1)
      rc = CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: %s: need a substructure with an interface",
                      model_path);
    /* what every point depends on besides the sweep options: the resolved model with
     * the other overrides (the swept parameter's own value is not in it: replaced) */
    char hash[65];
    csub_model_hash(m, hash);
    snprintf(o.inputs, sizeof o.inputs, "%s", hash);
  }
  csub_model_free(&m);
  if (rc == CSUB_OK) rc = csub_sweep_search(ctx, &o, eval_model, &ms, dir, result);
  free(ms.sets);
  return rc;
}
