/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Predictor–corrector stepping: start point, step control, detection, stops, run. */
#include <math.h>
#include <string.h>

#include "path/path_internal.h"

static csub_real sgn(csub_real v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

void path_state_copy(const csub_path *P, path_state *dst, const path_state *src)
{
  if (dst == src) return;
  memcpy(dst->y, src->y, (size_t)P->N * sizeof *dst->y);
  memcpy(dst->t, src->t, (size_t)P->N * sizeof *dst->t);
  dst->det_sign = src->det_sign;
  dst->log_abs_det = src->log_abs_det;
  dst->iters = src->iters;
  dst->n_unstable = src->n_unstable;
  dst->eig_min = src->eig_min;
}

void path_step_bounds(csub_path *P, csub_real ds0)
{
  P->ds0 = ds0;
  P->dsmax = P->opt.ds_max > 0 ? P->opt.ds_max : 100 * ds0;
  P->dsmin = P->opt.ds_min > 0 ? P->opt.ds_min : 1e-8 * ds0;
  if (P->dsmin > P->dsmax) P->dsmin = P->dsmax;
  if (P->ds > 0) P->ds = fmin(fmax(P->ds, P->dsmin), P->dsmax);
}

/* Border row of the tangent system: W t_prev for arc length (so that t_prevᵀW t > 0:
 * the direction is kept), e_dof for displacement control, e_λ for load control and
 * at the start. */
static void border_row(const csub_path *P, const csub_real *tprev, csub_real *a)
{
  memset(a, 0, (size_t)P->N * sizeof *a);
  if (tprev && P->opt.control == CSUB_PATH_ARCLENGTH) {
    for (csub_index i = 0; i < P->n; i++) a[i] = P->w[i] * tprev[i];
    a[P->n] = P->psi * P->psi * tprev[P->n];
  } else if (tprev && P->opt.control == CSUB_PATH_DISPLACEMENT) {
    a[P->opt.control_dof] = 1;
  } else {
    a[P->n] = 1;
  }
}

int path_tangent_at(csub_path *P, path_state *s, const csub_real *tprev)
{
  border_row(P, tprev, P->ab);
  int rc = path_tangent_solve(P, s->y, P->ab, s);
  if (rc) return rc;
  const csub_real nx = path_norm(P, P->x);
  if (!(nx > 0) || !isfinite(nx)) return CSUB_ECONV;
  csub_real orient = 1; /* arc length with a previous tangent: already oriented */
  const csub_real dir = sgn(P->opt.step0);
  if (!tprev || P->opt.control != CSUB_PATH_ARCLENGTH) {
    /* x_λ = 1 (border e_λ) or x_dof = 1 (border e_dof): the sign of step0 is the
     * direction of λ (resp. of the controlled unknown) */
    if (!tprev && P->opt.control == CSUB_PATH_DISPLACEMENT)
      orient = dir * sgn(P->x[P->opt.control_dof]);
    else
      orient = dir;
    if (orient == 0) orient = 1;
  }
  for (csub_index i = 0; i < P->N; i++) s->t[i] = orient * P->x[i] / nx;
  return CSUB_OK;
}

/* Predictor along from->t and the corrector's constraint row for a step h > 0. */
static int predict(csub_path *P, const path_state *from, csub_real h)
{
  const csub_index n = P->n, N = P->N;
  const csub_real dir = sgn(P->opt.step0) != 0 ? sgn(P->opt.step0) : 1;
  csub_real coef = h;
  memset(P->a, 0, (size_t)N * sizeof *P->a);
  if (P->opt.control == CSUB_PATH_ARCLENGTH) {
    for (csub_index i = 0; i < n; i++) P->a[i] = P->w[i] * from->t[i];
    P->a[n] = P->psi * P->psi * from->t[n];
  } else {
    const csub_index k = P->opt.control == CSUB_PATH_LOAD ? n : P->opt.control_dof;
    if (!(fabs(from->t[k]) > 1e-14)) return CSUB_ECONV; /* control turns here: cannot pass */
    coef = dir * h / from->t[k];
    P->a[k] = 1;
  }
  P->c = 0;
  for (csub_index i = 0; i < N; i++) {
    P->ypred[i] = from->y[i] + coef * from->t[i];
    P->c += P->a[i] * P->ypred[i];
  }
  return CSUB_OK;
}

int path_try(csub_path *P, const path_state *from, csub_real h, path_state *s)
{
  int rc = predict(P, from, h);
  if (rc) return rc;
  memcpy(s->y, P->ypred, (size_t)P->N * sizeof *s->y);
  P->cut_why = "corrector";
  P->corr_from = from->y;
  rc = path_correct(P, s->y, h, &s->iters);
  P->corr_from = NULL;
  if (rc) return rc;
  P->cut_why = "correction longer than the predictor";
  /* a correction longer than the predictor step means the corrector left the branch
   * (or jumped over a turn): cut the step rather than accept a point elsewhere */
  csub_real dc = 0, dp = 0;
  for (csub_index i = 0; i < P->N; i++) {
    const csub_real wi = i < P->n ? P->w[i] : P->psi * P->psi;
    dc += wi * (s->y[i] - P->ypred[i]) * (s->y[i] - P->ypred[i]);
    dp += wi * (P->ypred[i] - from->y[i]) * (P->ypred[i] - from->y[i]);
  }
  if (dc > dp) return CSUB_ECONV;
  P->cut_why = "singular tangent";
  return path_tangent_at(P, s, from->t); /* CSUB_ESINGULAR: B singular at s->y */
}

int path_deliver(csub_path *P, const path_state *s, csub_path_point_type type, csub_real arc,
                 csub_real ds)
{
  const csub_index n = P->n;
  if (type != CSUB_PATH_START || P->res.n_points > 0) P->step++;
  if (P->n_outputs > 0) {
    int rc = P->outputs(P->user, s->y, s->y[n], P->outv);
    if (rc) return CSUB_ERROR(P->ctx, rc, "path: output callback failed (status %d)", rc);
  }
  P->res.n_points++;
  P->res.lambda = s->y[n];
  if (P->res.n_points == 1 || s->y[n] > P->res.max_load) {
    P->res.max_load = s->y[n];
    P->res.max_load_arc = arc;
  }
  if (P->opt.point_cb) {
    csub_path_point pt = {.step = P->step,
                          .branch = P->branch,
                          .type = type,
                          .lambda = s->y[n],
                          .arc = arc,
                          .ds = ds,
                          .newton_iters = s->iters,
                          .det_sign = s->det_sign,
                          .log_abs_det = s->log_abs_det,
                          .n_unstable = s->n_unstable,
                          .eig_min = s->eig_min,
                          .z = s->y,
                          .tangent = s->t,
                          .outputs = P->n_outputs > 0 ? P->outv : NULL};
    if (P->opt.point_cb(P->opt.point_user, &pt)) P->user_stop = 1;
  }
  return CSUB_OK;
}

void path_after_point(csub_path *P, csub_path_stop *stop)
{
  const csub_path_options *o = &P->opt;
  const csub_real lam = P->cur.y[P->n];
  csub_path_stop st = CSUB_PATH_RUNNING;
  if (P->user_stop)
    st = CSUB_PATH_USER;
  else if (P->n_accepted >= o->max_points)
    st = CSUB_PATH_MAX_POINTS;
  else if (o->lambda_max > 0 && fabs(lam) >= o->lambda_max)
    st = CSUB_PATH_LAMBDA_BOUND;
  else if (o->max_deflection > 0 && o->monitor_dof >= 0 && o->monitor_dof < P->n &&
           fabs(P->cur.y[o->monitor_dof]) >= o->max_deflection)
    st = CSUB_PATH_DEFLECTION;
  else if (o->load_drop > 0 && P->after_max && lam < o->load_drop * P->res.max_load)
    st = CSUB_PATH_LOAD_DROP;
  P->res.stop = st;
  if (stop) *stop = st;
  if (o->checkpoint_file && P->n_accepted % o->checkpoint_every == 0)
    csub_path_checkpoint_write(P, o->checkpoint_file); /* failure is logged, not fatal */
}

/* Energy-consistent residual scaling from the start tangent: row i by 1/(d_i r0),
 * d_i = sqrt|K_ii| (force rows and compatibility rows of a mixed form both become
 * sqrt(J)); rows without a diagonal take the largest d (the strictest choice);
 * r0 = max_i |p_i| / d_i makes the scaled load 1. */
static int start_scales(csub_path *P, const csub_real *z)
{
  const csub_index n = P->n;
  int rc = path_eval_tangent(P, z);
  if (rc) return CSUB_ERROR(P->ctx, rc, "path: tangent callback failed at the start");
  csub_real dmax = 0;
  for (csub_index i = 0; i < n; i++) {
    P->fscale_base[i] = sqrt(fabs(csub_sparse_get(P->K, i, i)));
    if (!isfinite(P->fscale_base[i])) P->fscale_base[i] = 0;
    dmax = fmax(dmax, P->fscale_base[i]);
  }
  if (!(dmax > 0)) dmax = 1;
  csub_real r0 = 0;
  for (csub_index i = 0; i < n; i++) {
    if (!(P->fscale_base[i] > 0)) P->fscale_base[i] = dmax;
    r0 = fmax(r0, fabs(P->p[i]) / P->fscale_base[i]);
  }
  for (csub_index i = 0; i < n; i++) P->fscale_base[i] = 1.0 / (P->fscale_base[i] * r0);
  return CSUB_OK;
}

int csub_path_start(csub_path *P, const csub_real *z0, csub_real lambda0)
{
  if (!P || !z0 || !isfinite(lambda0)) return CSUB_EINVAL;
  if (!(P->opt.step0 != 0))
    return CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: options.step0 must be nonzero");
  const csub_index n = P->n;
  P->started = 0;
  int rc = start_scales(P, z0);
  if (rc) return rc;
  P->lam_scale =
      P->opt.control == CSUB_PATH_DISPLACEMENT ? fmax(fabs(lambda0), 1.0) : fabs(P->opt.step0);
  path_state *s = &P->trial;
  memcpy(s->y, z0, (size_t)n * sizeof *z0);
  s->y[n] = lambda0;
  memset(P->a, 0, (size_t)P->N * sizeof *P->a);
  P->a[n] = 1;
  P->c = lambda0;
  rc = path_correct(P, s->y, P->lam_scale, &s->iters);
  if (rc == CSUB_ECONV)
    return CSUB_ERROR(P->ctx, CSUB_ECONV,
                      "path: no equilibrium at the start lambda = %.6g "
                      "(%s)",
                      lambda0, P->kin_msg);
  if (rc) return rc;
  P->psi = 1; /* provisional, for the norm of x below */
  border_row(P, NULL, P->ab);
  rc = path_tangent_solve(P, s->y, P->ab, s);
  if (rc) return CSUB_ERROR(P->ctx, rc, "path: bordered matrix not factorable at the start");
  csub_real xz = 0;
  for (csub_index i = 0; i < n; i++) xz += P->w[i] * P->x[i] * P->x[i];
  xz = sqrt(xz);
  P->psi = P->opt.psi > 0 ? P->opt.psi : (xz > 0 ? xz : 1.0); /* x_λ = 1 here */
  rc = path_tangent_at(P, s, NULL);
  if (rc) return CSUB_ERROR(P->ctx, rc, "path: no tangent at the start");
  if (P->opt.control == CSUB_PATH_DISPLACEMENT) {
    const csub_real td = s->t[P->opt.control_dof];
    if (fabs(td) > 0) P->lam_scale = fmax(P->lam_scale, fabs(P->opt.step0 * s->t[n] / td));
  }
  rc = path_stability(P, s);
  if (rc) return rc;
  path_state_copy(P, &P->cur, s);
  memset(&P->res, 0, sizeof P->res);
  P->started = 1;
  P->step = 0;
  P->branch = 0;
  P->arc = 0;
  P->after_max = 0;
  P->have_bif = 0;
  P->bif_count = 0;
  P->pending_switch = 0;
  P->user_stop = 0;
  P->n_accepted = 0;
  P->ds = 0;
  rc = path_deliver(P, &P->cur, CSUB_PATH_START, 0, 0);
  if (rc) return rc;
  path_after_point(P, NULL);
  return CSUB_OK;
}

/* The first step in control units: for arc length the step0 load increment seen
 * through the tangent, |Δλ| / |t_λ|. */
static csub_real first_step(const csub_path *P)
{
  const csub_real s0 = fabs(P->opt.step0), tl = fabs(P->cur.t[P->n]);
  if (P->opt.control == CSUB_PATH_ARCLENGTH && tl > 1e-12) return s0 / tl;
  return s0;
}

/* Largest step whose predicted |Δλ| stays within dlambda_max. */
static csub_real clip_dlambda(const csub_path *P, csub_real h)
{
  if (!isfinite(P->opt.dlambda_max)) return h;
  const csub_index n = P->n;
  csub_real rate = fabs(P->cur.t[n]); /* |Δλ| per unit h */
  if (P->opt.control == CSUB_PATH_LOAD)
    rate = 1;
  else if (P->opt.control == CSUB_PATH_DISPLACEMENT) {
    const csub_real td = fabs(P->cur.t[P->opt.control_dof]);
    rate = td > 0 ? rate / td : 0;
  }
  return rate * h > P->opt.dlambda_max ? P->opt.dlambda_max / rate : h;
}

int csub_path_step(csub_path *P, csub_path_stop *stop)
{
  if (stop) *stop = CSUB_PATH_RUNNING;
  if (!P) return CSUB_EINVAL;
  if (!P->started) return CSUB_ERROR(P->ctx, CSUB_EINVAL, "path: call csub_path_start first");
  const csub_index n = P->n;
  if (!(P->ds > 0)) {
    P->ds = first_step(P);
    path_step_bounds(P, P->ds);
  }
  const csub_real cos_max = cos(P->opt.max_turn);
  csub_real h;
  int rc;
  for (;;) {
    h = clip_dlambda(P, fmin(P->ds, P->dsmax));
    rc = path_try(P, &P->cur, h, &P->trial);
    if (rc == CSUB_ESINGULAR) rc = CSUB_ECONV; /* landed on a singular point: cut */
    if (rc == CSUB_OK && path_dot(P, P->trial.t, P->cur.t) < cos_max) {
      rc = CSUB_ECONV;
      P->cut_why = "turn above max_turn";
    }
    if (rc == CSUB_OK) break;
    if (rc != CSUB_ECONV) return rc;
    P->res.failed_steps++;
    P->ds = 0.5 * h;
    csub_log(P->ctx, 2, "path: step = cut, ds = %.3e, lambda = %.6g, why = %s", P->ds, P->cur.y[n],
             P->cut_why);
    if (P->ds < P->dsmin) {
      P->ds = h;
      P->res.stop = CSUB_PATH_STEP_FAILED;
      if (stop) *stop = CSUB_PATH_STEP_FAILED;
      CSUB_ERROR(P->ctx, CSUB_ECONV,
                 "path: step below ds_min = %.3e at lambda = %.9g "
                 "(%s)",
                 P->dsmin, P->cur.y[n], P->kin_msg);
      return CSUB_OK;
    }
  }
  rc = path_stability(P, &P->trial);
  if (rc) return rc;

  /* critical points inside the step: a sign change of dλ/ds is a limit point, one of
   * det K alone a bifurcation (simple eigenvalue crossing zero), a change of the count of
   * unstable directions without either a bifurcation of even multiplicity */
  const csub_real tl0 = P->cur.t[n], tl1 = P->trial.t[n];
  /* a flat branch (|dλ/ds| at round-off on both sides, e.g. the neutral secondary path
   * of a moderate-rotation strut) changes sign by noise: no limit point there. ψ t_λ is
   * the λ share of the unit tangent (1 on a pure load path). */
  const int lim =
      !P->opt.no_limit_detection && tl0 * tl1 < 0 && P->psi * fmax(fabs(tl0), fabs(tl1)) > 1e-7;
  /* with exact counts, also where the number of unstable directions changes while det K
   * keeps its sign: an even number of eigenvalues crossing zero in the step (a double
   * root of a symmetric structure, or two crossings within one step), which the det
   * sign cannot see */
  const int count_change = P->cur.n_unstable >= 0 && P->trial.n_unstable >= 0 &&
                           P->cur.n_unstable != P->trial.n_unstable;
  const int bif = !P->opt.no_bifurcation_detection && !lim &&
                  (P->cur.det_sign * P->trial.det_sign < 0 || count_change);
  if (lim || bif) {
    rc = path_locate(P, h, bif);
    if (rc) return rc;
  }

  /* step control: grow when the corrector is fast, shrink when slow (the modified
   * corrector converges linearly: twice the target); and never grow past the step whose
   * turn would reach max_turn, the angle growing about linearly with the step (θ ≈ κh on
   * a branch of curvature κ), with the safety factor 0.8 of step controllers: without it
   * a fast corrector doubles the step into a turn cut, halves it back and repeats
   * (measured: every second step cut after the tube's limit point) */
  const int target = P->modified ? 2 * P->opt.opt_iters : P->opt.opt_iters;
  csub_real f = (double)target / (double)(P->trial.iters > 0 ? P->trial.iters : 1);
  f = fmin(2.0, fmax(0.5, f));
  const csub_real turn = acos(fmin(1.0, fmax(-1.0, path_dot(P, P->trial.t, P->cur.t))));
  if (turn > 0 && f > 1) f = fmax(1.0, fmin(f, 0.8 * P->opt.max_turn / turn));
  P->ds = fmin(P->dsmax, fmax(P->dsmin, h * f));
  if (P->opt.control == CSUB_PATH_ARCLENGTH) {
    P->arc += h;
  } else {
    for (csub_index i = 0; i < P->N; i++) P->x[i] = P->trial.y[i] - P->cur.y[i];
    P->arc += path_norm(P, P->x);
  }
  P->ds_last = h;
  path_state_copy(P, &P->cur, &P->trial);
  P->n_accepted++;
  if ((rc = path_hold_at(P, &P->cur))) return rc;
  rc = path_deliver(P, &P->cur, CSUB_PATH_REGULAR, P->arc, h);
  if (rc) return rc;
  path_after_point(P, stop);
  csub_log(P->ctx, 2, "path: step = %ld, lambda = %.9g, ds = %.3e, iters = %d, det = %+d", P->step,
           P->cur.y[n], h, P->cur.iters, P->cur.det_sign);
  return CSUB_OK;
}

int csub_path_run(csub_path *P, csub_path_result *result)
{
  if (!P) return CSUB_EINVAL;
  csub_path_stop st = CSUB_PATH_RUNNING;
  int rc = CSUB_OK;
  while (st == CSUB_PATH_RUNNING) {
    rc = csub_path_step(P, &st);
    if (rc) break;
    if (st == CSUB_PATH_RUNNING && P->pending_switch) {
      P->pending_switch = 0;
      rc = csub_path_switch_branch(P, P->opt.branch_choice);
      if (rc) break;
      st = P->res.stop;
    }
  }
  if (result) csub_path_get_result(P, result);
  return rc;
}

void csub_path_get_result(const csub_path *P, csub_path_result *r)
{
  if (!P || !r) return;
  *r = P->res;
  path_linear_stats(P, &r->factorizations, &r->n_analyze);
  r->backend = path_linear_backend(P);
  r->inertia = P->on_K;
  r->corrector = P->modified ? CSUB_PATH_CORRECTOR_MODIFIED : CSUB_PATH_CORRECTOR_FULL;
}

int csub_path_get_state(const csub_path *P, csub_real *z, csub_real *lambda)
{
  if (!P || !P->started) return CSUB_EINVAL;
  if (z) memcpy(z, P->cur.y, (size_t)P->n * sizeof *z);
  if (lambda) *lambda = P->cur.y[P->n];
  return CSUB_OK;
}

const char *csub_path_point_type_name(csub_path_point_type t)
{
  switch (t) {
  case CSUB_PATH_REGULAR:
    return "regular";
  case CSUB_PATH_START:
    return "start";
  case CSUB_PATH_LIMIT_MAX:
    return "limit_max";
  case CSUB_PATH_LIMIT_MIN:
    return "limit_min";
  case CSUB_PATH_BIFURCATION:
    return "bifurcation";
  case CSUB_PATH_SWITCHED:
    return "switched";
  }
  return "unknown";
}

const char *csub_path_stop_name(csub_path_stop s)
{
  switch (s) {
  case CSUB_PATH_RUNNING:
    return "running";
  case CSUB_PATH_MAX_POINTS:
    return "max_points";
  case CSUB_PATH_LAMBDA_BOUND:
    return "lambda_bound";
  case CSUB_PATH_DEFLECTION:
    return "deflection";
  case CSUB_PATH_LOAD_DROP:
    return "load_drop";
  case CSUB_PATH_STEP_FAILED:
    return "step_failed";
  case CSUB_PATH_USER:
    return "user";
  }
  return "unknown";
}
