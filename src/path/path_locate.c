/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Location of limit and bifurcation points on the arc length, and branch switching. */
#include <math.h>
#include <string.h>

#include "path/path_internal.h"

/* Smooth test functions of a point: t_λ = dλ/ds (limit points), and det K relative to
 * the step's start, sign · exp(ln|det K| − ln|det K_0|), which crosses zero linearly at
 * a simple eigenvalue crossing and has no overflow (bifurcation points). */
static csub_real test_value(const csub_path *P, const path_state *s, int bifurcation)
{
  if (!bifurcation) return s->t[P->n];
  if (s->det_sign == 0) return 0;
  csub_real e = s->log_abs_det - P->cur.log_abs_det;
  e = fmin(700.0, fmax(-700.0, e));
  return s->det_sign * exp(e);
}

static void record(csub_path *P, const path_state *s, csub_path_point_type type, csub_real arc)
{
  csub_path_critical c = {.type = type,
                          .lambda = s->y[P->n],
                          .arc = arc,
                          .step = P->step,
                          .branch = P->branch,
                          .monitor = 0};
  if (P->opt.monitor_dof >= 0 && P->opt.monitor_dof < P->n) c.monitor = s->y[P->opt.monitor_dof];
  if (type == CSUB_PATH_BIFURCATION) {
    if (P->res.n_bifurcation < CSUB_PATH_MAX_CRITICAL)
      P->res.bifurcation_points[P->res.n_bifurcation] = c;
    P->res.n_bifurcation++;
  } else {
    if (P->res.n_limit < CSUB_PATH_MAX_CRITICAL) P->res.limit_points[P->res.n_limit] = c;
    P->res.n_limit++;
  }
}

/* Number of unstable directions at the point just reached by path_try (its tangent
 * factorization), −1 if not countable. */
static csub_index count_at(csub_path *P, path_state *s)
{
  csub_index neg = 0;
  if (path_linear_inertia(P, &neg) == CSUB_OK) return neg - P->n_stress;
  if (path_stability(P, s) != CSUB_OK) return -1;
  return s->n_unstable;
}

/* A bifurcation seen only by the count (det K keeps its sign: an even number of
 * eigenvalues crosses zero): bisection on "the count is still that of the step's start".
 * The crossing of the first eigenvalue is found; two distinct crossings within one step
 * give the first of them. */
static int locate_count(csub_path *P, csub_real h_step, csub_real *pa, csub_real *pb)
{
  csub_real a = 0, b = h_step;
  const csub_index n0 = P->cur.n_unstable;
  path_state_copy(P, &P->lo, &P->cur);
  path_state_copy(P, &P->hi, &P->trial);
  const csub_real tol = P->opt.locate_tol * h_step;
  for (int it = 0; it < 200 && b - a > tol; it++) {
    const csub_real m = 0.5 * (a + b);
    int rc = path_try(P, &P->cur, m, &P->loc);
    if (rc == CSUB_ECONV) break; /* keep the bracket we have */
    if (rc == CSUB_ESINGULAR) {  /* onto the singular point: the root itself */
      memcpy(P->loc.t, P->cur.t, (size_t)P->N * sizeof *P->loc.t);
      P->loc.det_sign = 0;
      P->loc.log_abs_det = -INFINITY;
      path_state_copy(P, &P->hi, &P->loc);
      b = m;
      break;
    }
    if (rc) return rc;
    const csub_index nm = count_at(P, &P->loc);
    if (nm < 0) break;
    if (nm == n0) {
      a = m;
      path_state_copy(P, &P->lo, &P->loc);
    } else {
      b = m;
      path_state_copy(P, &P->hi, &P->loc);
    }
  }
  *pa = a;
  *pb = b;
  return CSUB_OK;
}

/* Illinois regula falsi on the step parameter h ∈ [0, h_step], each evaluation a
 * corrector solve from the step's start on the same constraint family. Converges
 * superlinearly for the simple roots met here; bisection guards the iterate. */
int path_locate(csub_path *P, csub_real h_step, int bifurcation)
{
  csub_real a = 0, b = h_step;
  csub_real ga = test_value(P, &P->cur, bifurcation);
  csub_real gb = test_value(P, &P->trial, bifurcation);
  csub_real fa = ga, fb = gb; /* Illinois-weighted values */
  const int by_count = bifurcation && P->cur.det_sign * P->trial.det_sign > 0;
  path_state_copy(P, &P->lo, &P->cur);
  path_state_copy(P, &P->hi, &P->trial);
  const csub_real tol = P->opt.locate_tol * h_step;
  int side = 0;
  if (by_count) {
    int rc = locate_count(P, h_step, &a, &b);
    if (rc) return rc;
    ga = 1; /* deliver hi, the first point with the new count */
    gb = 0;
  }
  for (int it = 0; !by_count && it < 200 && b - a > tol && ga != 0 && gb != 0; it++) {
    csub_real m = b - fb * (b - a) / (fb - fa);
    if (!(m > a + 0.001 * (b - a) && m < b - 0.001 * (b - a))) m = 0.5 * (a + b);
    int rc = path_try(P, &P->cur, m, &P->loc);
    if (rc == CSUB_ECONV) break; /* keep the bracket we have */
    if (rc == CSUB_ESINGULAR) {
      /* converged exactly onto the singular point (regula falsi is exact when det K is
       * linear in s): the root itself; keep the old tangent as its direction */
      memcpy(P->loc.t, P->cur.t, (size_t)P->N * sizeof *P->loc.t);
      P->loc.det_sign = 0;
      P->loc.log_abs_det = -INFINITY;
      rc = CSUB_OK;
    }
    if (rc) return rc;
    const csub_real gm = test_value(P, &P->loc, bifurcation);
    if (gm == 0) {
      path_state_copy(P, &P->lo, &P->loc);
      a = m;
      ga = 0;
      break;
    }
    if ((gm > 0) == (gb > 0)) {
      b = m;
      gb = fb = gm;
      path_state_copy(P, &P->hi, &P->loc);
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = m;
      ga = fa = gm;
      path_state_copy(P, &P->lo, &P->loc);
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  /* the end nearer the root by linear interpolation of the unweighted values */
  const int take_lo = fabs(ga) <= fabs(gb);
  path_state *s = take_lo ? &P->lo : &P->hi;
  const csub_real hs = take_lo ? a : b;
  /* K and stability at the chosen point (the last evaluation may have been the other) */
  int rc = s->det_sign == 0 ? CSUB_ESINGULAR : path_tangent_at(P, s, P->cur.t);
  if (rc == CSUB_OK) {
    rc = path_stability(P, s);
    if (rc) return rc;
  } else if (rc == CSUB_ESINGULAR || rc == CSUB_ECONV) {
    s->n_unstable = -1; /* singular: the count is not defined at the point itself */
    s->eig_min = 0;
  } else {
    return rc;
  }
  csub_path_point_type type = CSUB_PATH_BIFURCATION;
  if (!bifurcation) type = P->cur.t[P->n] > 0 ? CSUB_PATH_LIMIT_MAX : CSUB_PATH_LIMIT_MIN;
  csub_real arc = P->arc + hs;
  if (P->opt.control != CSUB_PATH_ARCLENGTH) {
    for (csub_index i = 0; i < P->N; i++) P->x[i] = s->y[i] - P->cur.y[i];
    arc = P->arc + path_norm(P, P->x);
  }
  rc = path_deliver(P, s, type, arc, hs);
  if (rc) return rc;
  record(P, s, type, arc);
  csub_log(P->ctx, 1, "path: %s = located, lambda = %.12g, arc = %.6g, interval = %.3e",
           csub_path_point_type_name(type), s->y[P->n], arc, b - a);
  if (type == CSUB_PATH_LIMIT_MAX) P->after_max = 1;
  if (type == CSUB_PATH_BIFURCATION) {
    path_state_copy(P, &P->bif, s);
    P->bif_arc = arc;
    P->have_bif = 1;
    if (P->opt.switch_branch && P->bif_count == P->opt.switch_index) P->pending_switch = 1;
    P->bif_count++;
  }
  return CSUB_OK;
}

/* Null vector of K at the bifurcation point by inverse iteration (K nearly singular
 * there, so one or two iterations suffice); if K is exactly singular in floating
 * point, at a point a hair further along the old tangent. */
static int null_vector(csub_path *P, const path_state *b, csub_real *phi)
{
  const csub_index n = P->n;
  memset(P->eigvec, 0, (size_t)n * sizeof *P->eigvec);
  for (int attempt = 0; attempt < 3; attempt++) {
    const csub_real shift = attempt == 0 ? 0 : 1e-6 * (attempt == 1 ? 1 : 1e3) * P->ds_last;
    for (csub_index i = 0; i < P->N; i++) P->x[i] = b->y[i] + shift * b->t[i];
    int rc = path_eval_tangent(P, P->x);
    if (rc) return rc == CSUB_ERECOVERABLE ? CSUB_ECONV : rc;
    csub_real mu = 0;
    rc = path_inverse_iteration(P, 20, &mu);
    if (rc == CSUB_OK) {
      memcpy(phi, P->eigvec, (size_t)n * sizeof *phi);
      return CSUB_OK;
    }
    if (rc != CSUB_ESINGULAR) return rc;
  }
  return CSUB_ERROR(P->ctx, CSUB_ESINGULAR, "path: no null vector at the bifurcation point");
}

int csub_path_switch_branch(csub_path *P, int choice)
{
  if (!P || (choice != 1 && choice != -1)) return CSUB_EINVAL;
  if (!P->started || !P->have_bif)
    return CSUB_ERROR(P->ctx, CSUB_EINVAL, "path: no bifurcation located on this branch");
  const csub_index n = P->n, N = P->N;
  path_state *b = &P->bif, *s = &P->trial;
  csub_real *phi = P->lo.t; /* scratch: lo is free outside path_locate */
  memset(phi, 0, (size_t)N * sizeof *phi);
  int rc = null_vector(P, b, phi);
  if (rc) return rc;
  /* φ ⟂ old tangent in the weighted inner product, unit length, largest weighted
   * component positive, then the user's side */
  phi[n] = 0;
  const csub_real d = path_dot(P, phi, b->t);
  for (csub_index i = 0; i < N; i++) phi[i] -= d * b->t[i];
  const csub_real nphi = path_norm(P, phi);
  if (!(nphi > 0))
    return CSUB_ERROR(P->ctx, CSUB_EINPUT, "path: null vector has no weighted component");
  csub_index imax = 0;
  for (csub_index i = 0; i < n; i++)
    if (P->w[i] * phi[i] * phi[i] > P->w[imax] * phi[imax] * phi[imax]) imax = i;
  const csub_real sg = (phi[imax] < 0 ? -1.0 : 1.0) * choice;
  for (csub_index i = 0; i < N; i++) phi[i] *= sg / nphi;

  csub_real h = P->opt.ds_switch > 0 ? P->opt.ds_switch : (P->ds_last > 0 ? P->ds_last : P->ds);
  const csub_path_control control = P->opt.control;
  P->opt.control = CSUB_PATH_ARCLENGTH; /* the switch step is an arc-length step along φ */
  path_state from = {.y = b->y, .t = phi};
  for (int k = 0; k < 12; k++) {
    rc = path_try(P, &from, h, s);
    if (rc == CSUB_ESINGULAR) rc = CSUB_ECONV;
    if (rc != CSUB_ECONV) break;
    P->res.failed_steps++;
    h *= 0.5;
  }
  P->opt.control = control;
  if (rc == CSUB_ECONV)
    return CSUB_ERROR(P->ctx, CSUB_ECONV, "path: corrector failed on the new branch");
  if (rc) return rc;
  if (control != CSUB_PATH_ARCLENGTH) {
    rc = path_tangent_at(P, s, phi); /* re-orient for the control */
    if (rc) return rc;
  }
  rc = path_stability(P, s);
  if (rc) return rc;
  path_state_copy(P, &P->cur, s);
  P->branch++;
  P->have_bif = 0;
  P->after_max = 0;
  P->arc = P->bif_arc + h;
  P->ds_last = h;
  P->ds = h;
  P->n_accepted++;
  rc = path_deliver(P, &P->cur, CSUB_PATH_SWITCHED, P->arc, h);
  if (rc) return rc;
  path_after_point(P, NULL);
  csub_log(P->ctx, 1, "path: branch = %d, lambda = %.12g, ds = %.3e", P->branch, P->cur.y[n], h);
  return CSUB_OK;
}
