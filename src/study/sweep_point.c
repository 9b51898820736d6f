/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sweep point of a model: `corosub run` with the overridden parameter, judged by the criterion. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "corosub/dyn.h"
#include "corosub/output.h"
#include "corosub/study.h"

#define M_PI_VALUE 3.14159265358979323846 /* -std=c11 hides M_PI */

typedef struct model_sweep {
  const char *model_path;
  int n_sets;
  const char **sets;     /* the user's overrides minus the swept parameter, + 1 slot */
  const char *param;
  int criterion;
  csub_real bound;       /* TIP: fraction; ENERGY: J; TANGENT: dwell time [s] */
  csub_context *ctx;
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
  if (out->verdict == CSUB_SWEEP_UNSTABLE) out->indicator = fmax(out->indicator, 1);
  else out->indicator = fmin(out->indicator, 1 - 1e-12);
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

static double wall_now(void)
{
  struct timespec ts;
  timespec_get(&ts, TIME_UTC);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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

/* An integer value "key": N from our own summary.json (-1 if absent). */
static long json_int(const char *text, const char *key)
{
  char pat[80];
  snprintf(pat, sizeof pat, "\"%s\": ", key);
  const char *p = text ? strstr(text, pat) : NULL;
  return p ? strtol(p + strlen(pat), NULL, 10) : -1;
}

static char *read_text(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  char *buf = NULL;
  size_t n = 0, cap = 0;
  for (;;) {
    if (n + 4096 + 1 > cap) {
      cap = 2 * cap + 8192;
      char *nb = realloc(buf, cap);
      if (!nb) break;
      buf = nb;
    }
    size_t r = fread(buf + n, 1, 4096, f);
    n += r;
    if (r < 4096) break;
  }
  fclose(f);
  if (buf) buf[n] = '\0';
  return buf;
}

/* Scan history.csv (or its .partial): peak measure and the first time the criterion
 * holds (linear interpolation between samples). */
static int scan_history(const char *dir, int criterion, int component, csub_real bound_abs,
                        csub_real *peak, csub_real *peak_tip, csub_real *t_cross,
                        csub_real *t_last)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/history.csv", dir);
  char *text = read_text(path);
  if (!text) {
    snprintf(path, sizeof path, "%s/history.csv.partial", dir);
    text = read_text(path);
  }
  *peak = *peak_tip = 0;
  *t_cross = NAN;
  *t_last = 0;
  if (!text) return CSUB_EIO;
  /* columns of run.c's history.csv */
  const char *want[5] = {"time_s", "tip_ux_m", "tip_uy_m", "tip_uz_m", "strain_J"};
  int col[5] = {-1, -1, -1, -1, -1};
  char *line = text, *eol = strchr(line, '\n');
  if (eol) *eol = '\0';
  int c = 0;
  for (char *tok = line; tok; c++) {
    char *comma = strchr(tok, ',');
    if (comma) *comma = '\0';
    for (int i = 0; i < 5; i++)
      if (strcmp(tok, want[i]) == 0) col[i] = c;
    tok = comma ? comma + 1 : NULL;
  }
  for (int i = 0; i < 5; i++)
    if (col[i] < 0) {
      free(text);
      return CSUB_EIO;
    }
  csub_real prev_t = 0, prev_v = 0;
  int first = 1;
  for (line = eol ? eol + 1 : NULL; line && *line; line = eol ? eol + 1 : NULL) {
    eol = strchr(line, '\n');
    if (eol) *eol = '\0';
    csub_real v[32];
    int nv = 0;
    for (char *p = line; nv < 32;) {
      char *end;
      v[nv++] = strtod(p, &end);
      if (*end != ',') break;
      p = end + 1;
    }
    int maxc = 0;
    for (int i = 0; i < 5; i++) maxc = col[i] > maxc ? col[i] : maxc;
    if (nv <= maxc) break; /* truncated last row of a partial file */
    csub_real t = v[col[0]], u[3] = {v[col[1]], v[col[2]], v[col[3]]};
    csub_real tip = component >= 0 ? fabs(u[component])
                                   : sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    csub_real meas = criterion == CSUB_SWEEP_ENERGY ? v[col[4]] : tip;
    *peak = fmax(*peak, meas);
    *peak_tip = fmax(*peak_tip, tip);
    if (isnan(*t_cross) && meas >= bound_abs)
      *t_cross = first ? t : prev_t + (bound_abs - prev_v) / (meas - prev_v) * (t - prev_t);
    prev_t = t;
    prev_v = meas;
    *t_last = t;
    first = 0;
  }
  free(text);
  return CSUB_OK;
}

static int eval_model(void *user, csub_real value, const char *dir, csub_sweep_point *out)
{
  model_sweep *ms = user;
  csub_context *ctx = ms->ctx;
  double w0 = wall_now();
  char kv[CSUB_MODEL_NAME_MAX + 40];
  snprintf(kv, sizeof kv, "%s=%.17g", ms->param, value);
  ms->sets[ms->n_sets] = kv;
  csub_model *m = NULL;
  int rc = csub_model_load(ctx, ms->model_path, ms->n_sets + 1, ms->sets, &m);
  if (rc) return rc;
  int level = csub_context_verbosity(ctx);
  csub_context_set_verbosity(ctx, level > 1 ? level : 0); /* the runs' progress only with -v */
  if (ms->criterion == CSUB_SWEEP_TANGENT) {
    rc = eval_tangent(ms, m, dir, out);
    csub_context_set_verbosity(ctx, level);
    csub_model_free(&m);
    out->wall_time_s = wall_now() - w0;
    return rc;
  }
  rc = csub_study_run(ctx, m, dir);
  csub_context_set_verbosity(ctx, level);
  if (rc == CSUB_ECONV || rc == CSUB_ESOLVER) {
    out->verdict = CSUB_SWEEP_FAILED;
    snprintf(out->message, sizeof out->message, "%s", csub_context_last_error(ctx));
    rc = CSUB_OK;
  } else if (rc) {
    csub_model_free(&m);
    return rc;
  }
  int component;
  csub_real dist, peak, peak_tip, t_cross, t_last;
  tip_setup(m, &component, &dist);
  csub_real bound_abs = ms->criterion == CSUB_SWEEP_TIP ? ms->bound * dist : ms->bound;
  csub_real t_end = m->solver.t_end;
  csub_model_free(&m);
  int rs = scan_history(dir, ms->criterion, component, bound_abs, &peak, &peak_tip, &t_cross,
                        &t_last);
  char spath[4200];
  snprintf(spath, sizeof spath, "%s/summary.json", dir);
  char *summary = read_text(spath);
  out->steps = json_int(summary, "steps");
  free(summary);
  out->tip_max_m = peak_tip;
  out->wall_time_s = wall_now() - w0;
  if (out->verdict == CSUB_SWEEP_FAILED) {
    out->indicator = NAN;
    out->t_instability_s = NAN;
    return CSUB_OK;
  }
  if (rs)
    return CSUB_ERROR(ctx, CSUB_EIO, "sweep: %s: no readable history.csv after the run", dir);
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

int csub_study_sweep(csub_context *ctx, const char *model_path, int n_sets,
                     const char *const *sets, const csub_sweep_options *opts, const char *dir,
                     csub_sweep_result *result)
{
  if (!model_path || !opts || !dir || n_sets < 0 || (n_sets > 0 && !sets))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: NULL argument");
  csub_sweep_options o = *opts;
  if (!o.param[0]) snprintf(o.param, sizeof o.param, "accel_scale");
  if (o.criterion == CSUB_SWEEP_TIP && o.bound == 0) o.bound = 0.25;
  if (o.criterion == CSUB_SWEEP_TIP && !(o.bound > 0 && o.bound <= 0.25))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: criterion tip: bound %g must be in (0, 0.25] "
                      "(a fraction of the tip distance; the run itself stops at 0.25)",
                      o.bound);
  if (o.criterion == CSUB_SWEEP_TANGENT && !(o.bound >= 0 && isfinite(o.bound)))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: criterion tangent: dwell %g s must be >= 0",
                      o.bound);
  if (o.criterion == CSUB_SWEEP_ENERGY && !(o.bound > 0))
    return CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: criterion energy needs a bound > 0 [J] "
                      "(--bound)");
  model_sweep ms = {.model_path = model_path, .param = o.param, .criterion = o.criterion,
                    .bound = o.bound, .ctx = ctx};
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
      rc = CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: %s has no parameter '%s' (see its "
                      "`parameters:` block)", model_path, o.param);
    else if (p->is_string)
      rc = CSUB_ERROR(ctx, CSUB_EINPUT, "sweep: parameter '%s' of %s is a string; a sweep "
                      "needs a number", o.param, model_path);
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
