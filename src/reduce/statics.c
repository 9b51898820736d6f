/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Static equilibrium states C and D for ±P (seed Figs. 2, 5, 6) on the substructure
 * with its frame clamped. Default source: the arc-length path (csub_path) on the
 * lowest path, C = its first limit point (λ maximal), D = the post-limit state at
 * d_factor times C's deflection w = pᵀz/‖p‖ (interpolated between the two path
 * points around it). PROVISIONAL fallback (CSUB_STATIC_STEPPING): load stepping with
 * Newton and step halving up to the limit load (C = the last converged state,
 * within 1 % of the limit in λ), and D = C moved along the path tangent K(C)⁻¹p,
 * which near the limit point is the critical (null) direction. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/eigen.h"
#include "corosub/path.h"
#include "reduce/reduce_internal.h"

typedef struct stepper {
  csub_context *ctx;
  csub_fe_model *fe;
  red_sub *sub;
  csub_sparse *K;
  csub_real *p, *f, *r;
  csub_index N;
} stepper;

/* Newton on f_int(z) = λ p over the restricted unknowns, from the guess in z. */
static int newton(stepper *s, csub_real lambda, csub_real *z)
{
  const csub_index n = s->sub->n;
  for (int it = 0; it < 25; it++) {
    int rc = csub_fe_internal_force(s->fe, z, s->f);
    if (rc) return CSUB_ECONV;
    for (csub_index i = 0; i < n; i++) {
      csub_index k = s->sub->from_sub[i];
      s->r[i] = lambda * s->p[k] - s->f[k];
    }
    if ((rc = csub_fe_tangent(s->fe, z, s->K))) return CSUB_ECONV;
    if ((rc = red_sub_factor(s->sub, s->K))) return CSUB_ECONV;
    if ((rc = csub_factor_solve(s->sub->fac, s->r, 1))) return rc;
    csub_real dmax = 0, zmax = 0;
    for (csub_index i = 0; i < n; i++) {
      csub_index k = s->sub->from_sub[i];
      if (!isfinite(s->r[i])) return CSUB_ECONV;
      z[k] += s->r[i];
      dmax = fmax(dmax, fabs(s->r[i]));
      zmax = fmax(zmax, fabs(z[k]));
    }
    if (dmax <= 1e-10 * zmax) return CSUB_OK;
  }
  return CSUB_ECONV;
}

static csub_real deflection(const stepper *s, const csub_real *z, csub_real pnorm)
{
  csub_real w = 0;
  for (csub_index i = 0; i < s->N; i++) w += s->p[i] * z[i];
  return w / pnorm;
}

/* Trace λ from 0 in direction `sign` up to the limit; z receives C, lambda_c its λ. */
static int trace_to_limit(stepper *s, csub_real lam_est, csub_real sign, csub_real *z,
                          csub_real *zprev, csub_real *trial, csub_real *lambda_c)
{
  const csub_index N = s->N;
  memset(z, 0, (size_t)N * sizeof *z);
  memset(zprev, 0, (size_t)N * sizeof *zprev);
  csub_real lam = 0, h = 0.1 * lam_est, hprev = 0;
  int accepted = 0;
  while (h > 0.005 * lam_est && fabs(lam) < 1.5 * lam_est) {
    for (csub_index i = 0; i < N; i++)
      trial[i] = z[i] + (hprev > 0 ? (z[i] - zprev[i]) * h / hprev : 0);
    if (newton(s, lam + sign * h, trial) == CSUB_OK) {
      memcpy(zprev, z, (size_t)N * sizeof *z);
      memcpy(z, trial, (size_t)N * sizeof *z);
      lam += sign * h;
      hprev = h;
      accepted++;
    } else {
      h *= 0.5;
    }
  }
  *lambda_c = lam;
  if (accepted == 0)
    return CSUB_ERROR(s->ctx, CSUB_ECONV, "reduce: no static state converged for %cP",
                      sign > 0 ? '+' : '-');
  return CSUB_OK;
}

/* ---- arc-length source ---- */
typedef struct path_user {
  stepper *s;
  csub_real *zfull, *ffull, *zc, *zd, *zlast;
  csub_real pnorm, d_factor, sign, wc, lc, wlast, ld;
  int have_c, have_d, want_d, have_valley, after_c;
} path_user;

static void to_full(const red_sub *sub, const csub_real *zs, csub_real *z)
{
  memset(z, 0, (size_t)sub->N * sizeof *z);
  for (csub_index i = 0; i < sub->n; i++) z[sub->from_sub[i]] = zs[i];
}

static int path_force(void *user, const csub_real *zs, csub_real *f)
{
  path_user *u = user;
  to_full(u->s->sub, zs, u->zfull);
  int rc = csub_fe_internal_force(u->s->fe, u->zfull, u->ffull);
  if (rc) return CSUB_ERECOVERABLE;
  for (csub_index i = 0; i < u->s->sub->n; i++) f[i] = u->ffull[u->s->sub->from_sub[i]];
  return 0;
}

static int path_tangent(void *user, const csub_real *zs, csub_sparse *K)
{
  path_user *u = user;
  to_full(u->s->sub, zs, u->zfull);
  int rc = csub_fe_tangent(u->s->fe, u->zfull, u->s->K);
  if (rc) return CSUB_ERECOVERABLE;
  for (csub_index k = 0; k < K->nnz; k++) K->values[k] = u->s->K->values[u->s->sub->pos[k]];
  return 0;
}

/* Record C at the first limit point, then D where |w| first reaches d_factor |w_C|. */
static int path_point(void *user, const csub_path_point *pt)
{
  path_user *u = user;
  const csub_index N = u->s->N;
  to_full(u->s->sub, pt->z, u->zfull);
  csub_real w = deflection(u->s, u->zfull, u->pnorm) * u->sign;
  csub_log(u->s->ctx, 2, "reduce: path point %ld type %d lambda = %g w = %g", pt->step,
           (int)pt->type, pt->lambda, w);
  if (!u->have_c && pt->type == CSUB_PATH_LIMIT_MAX && pt->branch == 0) {
    memcpy(u->zc, u->zfull, (size_t)N * sizeof *u->zc);
    u->wc = w;
    u->lc = pt->lambda;
    u->have_c = 1;
    if (!u->want_d) return 1;
  } else if (u->have_c && !u->have_valley && pt->type == CSUB_PATH_LIMIT_MIN) {
    /* fallback for a snap-back path that does not reach d_factor w_C soon: the
     * first post-limit load minimum (the deepest state of the first buckle) */
    memcpy(u->zd, u->zfull, (size_t)N * sizeof *u->zd);
    u->ld = pt->lambda;
    u->have_valley = 1;
  }
  if (u->have_c && ++u->after_c > 60 && u->have_valley) {
    u->have_d = 2;
    return 1;
  }
  if (u->have_c && w >= u->d_factor * u->wc && pt->type != CSUB_PATH_LIMIT_MAX) {
    csub_real wt = u->d_factor * u->wc;
    csub_real a = w > u->wlast ? (wt - u->wlast) / (w - u->wlast) : 1;
    for (csub_index i = 0; i < N; i++) u->zd[i] = (1 - a) * u->zlast[i] + a * u->zfull[i];
    u->ld = pt->lambda;
    u->have_d = 1;
    return 1;
  }
  memcpy(u->zlast, u->zfull, (size_t)N * sizeof *u->zlast);
  u->wlast = w;
  return 0;
}

static int trace_path(stepper *s, csub_real lam_est, csub_real sign, csub_real d_factor, int want_d,
                      int corrector, csub_real pnorm, csub_real *zc, csub_real *zd, csub_real *lc,
                      csub_real *ld)
{
  csub_context *ctx = s->ctx;
  const csub_index n = s->sub->n, N = s->N;
  csub_index monitor = 0;
  csub_real *load = malloc((size_t)n * sizeof *load), *z0 = calloc((size_t)n, sizeof *z0);
  unsigned char *mask = calloc((size_t)n, 1);
  path_user u = {.s = s,
                 .pnorm = pnorm,
                 .d_factor = d_factor,
                 .sign = sign,
                 .want_d = want_d,
                 .zc = zc,
                 .zd = zd};
  u.zfull = malloc((size_t)N * sizeof *u.zfull);
  u.ffull = malloc((size_t)N * sizeof *u.ffull);
  u.zlast = calloc((size_t)N, sizeof *u.zlast);
  csub_path *P = NULL;
  int rc = CSUB_ENOMEM;
  if (!load || !z0 || !mask || !u.zfull || !u.ffull || !u.zlast) goto done;
  csub_index n_stress = 0;
  for (csub_index e = 0; e < csub_fe_n_elements(s->fe); e++)
    for (int k = 0; k < 64; k++) {
      csub_index i = csub_fe_stress_index(s->fe, e, k);
      if (i < 0) break;
      if (s->sub->to_sub[i] >= 0) {
        mask[s->sub->to_sub[i]] = 1;
        n_stress++;
      }
    }
  for (csub_index i = 0; i < n; i++) {
    load[i] = sign * s->p[s->sub->from_sub[i]];
    if (fabs(load[i]) > fabs(load[monitor])) monitor = i;
  }
  csub_path_problem pb = {.n = n,
                          .force = path_force,
                          .tangent = path_tangent,
                          .pattern = s->sub->A,
                          .load = load,
                          .n_stress = n_stress,
                          .stress_mask = mask,
                          .user = &u,
                          .symmetric = 1}; /* dead load: K is the energy's Hessian */
  csub_path_options o = {.step0 = 0.1 * lam_est,
                         .dlambda_max = 0.1 * lam_est,
                         .max_points = 300,
                         .lambda_max = 3 * lam_est,
                         .monitor_dof = monitor,
                         .no_bifurcation_detection = 1,
                         .inertia_max_n = -1,
                         .factorization = csub_fe_factorization(s->fe),
                         .corrector = (csub_path_corrector)corrector,
                         .point_cb = path_point,
                         .point_user = &u};
  if ((rc = csub_path_create(ctx, &pb, &o, &P))) goto done;
  if ((rc = csub_path_start(P, z0, 0.0))) goto done;
  csub_path_result r;
  if ((rc = csub_path_run(P, &r))) goto done;
  if (want_d && !u.have_d && u.have_valley) u.have_d = 2;
  if (!u.have_c || (want_d && !u.have_d)) {
    rc = CSUB_ERROR(ctx, CSUB_ECONV,
                    "reduce: the path for %cP ended (%s at lambda = %g) "
                    "before %s",
                    sign > 0 ? '+' : '-', csub_path_stop_name(r.stop), r.lambda,
                    u.have_c ? "state D" : "a limit point (state C)");
    goto done;
  }
  *lc = u.lc * sign;
  *ld = u.ld * sign;
  csub_log(ctx, 1,
           "reduce: path %cP: C at lambda = %g, w = %g m; D at lambda = %g (%s); "
           "points = %ld",
           sign > 0 ? '+' : '-', u.lc, u.wc, u.ld,
           u.have_d == 2 ? "first post-limit minimum: the path snaps back" : "d_factor w_C",
           r.n_points);
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: path workspace");
  csub_path_free(&P);
  free(load), free(z0), free(mask), free(u.zfull), free(u.ffull), free(u.zlast);
  return rc;
}

int red_static_states(csub_context *ctx, csub_fe_model *fe, const csub_index *fixed, int want,
                      csub_real d_factor, csub_static_source source, int corrector,
                      csub_real *states, int *n_states, csub_real *lambda, csub_reduce_stats *stats)
{
  *n_states = 0;
  const csub_index N = csub_fe_n_unknowns(fe);
  stepper s = {ctx, fe, NULL, NULL, NULL, NULL, NULL, N};
  csub_sparse *A = NULL, *A1 = NULL;
  csub_index *keep = malloc((size_t)N * sizeof *keep);
  csub_real *zprev = malloc((size_t)N * sizeof *zprev);
  csub_real *trial = malloc((size_t)N * sizeof *trial);
  s.p = malloc((size_t)N * sizeof *s.p);
  s.f = malloc((size_t)N * sizeof *s.f);
  s.r = malloc((size_t)N * sizeof *s.r);
  int rc = CSUB_ENOMEM;
  if (!keep || !zprev || !trial || !s.p || !s.f || !s.r) goto done;
  for (csub_index i = 0; i < N; i++) keep[i] = !fixed[i];
  if ((rc = csub_fe_load_vector(fe, s.p))) goto done;
  csub_real pnorm = 0;
  for (csub_index i = 0; i < N; i++) pnorm += s.p[i] * s.p[i];
  pnorm = sqrt(pnorm);
  if (!(pnorm > 0)) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "reduce: static modes need a load (the load case of the "
                    "static states is empty)");
    goto done;
  }
  if ((rc = csub_fe_matrix_create(fe, &s.K)) || (rc = csub_fe_matrix_create(fe, &A)) ||
      (rc = csub_fe_matrix_create(fe, &A1)))
    goto done;
  if ((rc = csub_fe_linear_matrix(fe, A))) goto done;
  if ((rc = red_sub_create(ctx, A, keep, csub_fe_factorization(fe), &s.sub))) goto done;
  /* linear buckling estimate about the linear state z0 = A_lin⁻¹ p (frame clamped) */
  if ((rc = red_sub_factor(s.sub, A))) goto done;
  for (csub_index i = 0; i < s.sub->n; i++) s.r[i] = s.p[s.sub->from_sub[i]];
  if ((rc = csub_factor_solve(s.sub->fac, s.r, 1))) goto done;
  memset(zprev, 0, (size_t)N * sizeof *zprev);
  for (csub_index i = 0; i < s.sub->n; i++) zprev[s.sub->from_sub[i]] = s.r[i];
  if ((rc = csub_fe_cubic_matrix(fe, zprev, A1))) goto done;
  csub_real fac[2] = {0, 0};
  csub_eigen_stats es;
  rc = csub_eigen_buckling(ctx, A, A1, 2, keep, fac, NULL, &es);
  if (rc && es.n_found < 1) goto done;
  csub_real lam_pos = 0, lam_neg = 0;
  for (int k = 0; k < es.n_found && k < 2; k++) {
    if (fac[k] > 0 && lam_pos == 0) lam_pos = fac[k];
    if (fac[k] < 0 && lam_neg == 0) lam_neg = -fac[k];
  }
  if (lam_pos == 0) lam_pos = lam_neg;
  if (lam_neg == 0) lam_neg = lam_pos;
  csub_log(ctx, 2, "reduce: linear buckling estimate lambda = %g, %g", lam_pos, -lam_neg);

  int nsign = want >= 2 ? 2 : 1;
  for (int sg = 0; sg < nsign && source != CSUB_STATIC_STEPPING; sg++) {
    csub_real sign = sg == 0 ? 1 : -1, *zc = states + (size_t)N * sg;
    rc =
        trace_path(&s, sg == 0 ? lam_pos : lam_neg, sign, d_factor, want == 4, corrector, pnorm, zc,
                   want == 4 ? states + (size_t)N * (2 + sg) : NULL, &lambda[sg], &lambda[2 + sg]);
    if (rc) goto done;
    if (stats) {
      stats->lambda_c[sg] = lambda[sg];
      stats->deflection_c[sg] = deflection(&s, zc, pnorm);
    }
  }
  for (int sg = 0; sg < nsign && source == CSUB_STATIC_STEPPING; sg++) {
    csub_real sign = sg == 0 ? 1 : -1, lc;
    csub_real *zc = states + (size_t)N * sg;
    rc = trace_to_limit(&s, sg == 0 ? lam_pos : lam_neg, sign, zc, zprev, trial, &lc);
    if (rc) goto done;
    lambda[sg] = lc;
    if (stats) {
      stats->lambda_c[sg] = lc;
      stats->deflection_c[sg] = deflection(&s, zc, pnorm);
    }
    if (want == 4) { /* D = C + α K(C)⁻¹p with w(D) = d_factor w(C) */
      csub_real *zd = states + (size_t)N * (2 + sg);
      if ((rc = csub_fe_tangent(fe, zc, s.K)) || (rc = red_sub_factor(s.sub, s.K))) goto done;
      for (csub_index i = 0; i < s.sub->n; i++) s.r[i] = s.p[s.sub->from_sub[i]];
      if ((rc = csub_factor_solve(s.sub->fac, s.r, 1))) goto done;
      memset(trial, 0, (size_t)N * sizeof *trial);
      for (csub_index i = 0; i < s.sub->n; i++) trial[s.sub->from_sub[i]] = s.r[i];
      csub_real wc = deflection(&s, zc, pnorm), wt = deflection(&s, trial, pnorm);
      csub_real alpha = fabs(wt) > 0 ? (d_factor - 1) * wc / wt : 0;
      for (csub_index i = 0; i < N; i++) zd[i] = zc[i] + alpha * trial[i];
      lambda[2 + sg] = lc;
    }
  }
  *n_states = want == 4 ? 4 : nsign;
  if (stats) stats->static_provisional = source == CSUB_STATIC_STEPPING;
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: static-state workspace");
  red_sub_free(&s.sub);
  csub_sparse_free(&s.K);
  csub_sparse_free(&A);
  csub_sparse_free(&A1);
  free(keep);
  free(zprev);
  free(trial);
  free(s.p);
  free(s.f);
  free(s.r);
  return rc;
}
