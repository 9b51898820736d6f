/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The dynamic system: state layout, the one Jacobian pattern, residual and Jacobian. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"
#include "core/worker.h"
#include "dyn/dyn_impl.h"
#include "la/klu_dd_worker.h"
#include "fe/fe_worker.h"

void csub_dyn_options_default(csub_dyn_options *o)
{
  memset(o, 0, sizeof *o);
  o->rtol = 1e-6;
  o->atol = 1e-8;
  o->max_steps = 100000;
  o->tip_point = -1;
  o->share = 1;
  o->max_order = 2;
  o->nonlin_conv_coef = 0.05;
  o->threads = 2;
}

csub_index csub_dyn_n_coords(const csub_dyn *d) { return d ? d->n : 0; }
csub_index csub_dyn_n_state(const csub_dyn *d) { return d ? d->ny : 0; }

int csub_dyn_frame_at(const csub_dyn *d, csub_real t, csub_dyn_frame_state *fr, csub_real m[3])
{
  m[0] = m[1] = m[2] = 0;
  if (d->motion.eval) {
    int rc = d->motion.eval(d->motion.user, t, m);
    if (rc) return rc;
  }
  memset(fr, 0, sizeof *fr);
  /* Rotation about a fixed axis: Ω = ψ' a is left- and right-invariant alike
   * (a is an eigenvector of T_0), Ω̇ = ψ'' a; the origin is on the axis. */
  for (int k = 0; k < 3; k++) {
    fr->omega[k] = m[1] * d->motion.axis[k];
    fr->omega_dot[k] = m[2] * d->motion.axis[k];
  }
  return CSUB_OK;
}

/* Pattern of J: rows 0..n-1 hold q' − v (massive) or f_int,σ (algebraic);
 * rows n..2n-1 the equations of motion (massive) or v = 0 (algebraic); row 2n
 * the drive work. */
static int build_pattern(csub_dyn *d)
{
  csub_index n = d->n;
  csub_sparse_pattern *p = NULL;
  int rc = csub_sparse_pattern_create(d->ctx, d->ny, d->ny, &p);
  if (rc) return rc;
  for (csub_index c = 0; c < n && rc == CSUB_OK; c++)
    for (csub_index k = d->Pcol[c]; k < d->Pcol[c + 1] && rc == CSUB_OK; k++) {
      csub_index r = d->Prow[k];
      if (d->alg[r]) {
        rc = csub_sparse_pattern_add_entry(p, r, c);
      } else {
        rc = csub_sparse_pattern_add_entry(p, n + r, c);
        if (rc == CSUB_OK) rc = csub_sparse_pattern_add_entry(p, n + r, n + c);
      }
    }
  for (csub_index i = 0; i < n && rc == CSUB_OK; i++) {
    if (d->alg[i]) {
      rc = csub_sparse_pattern_add_entry(p, n + i, n + i);
    } else {
      rc = csub_sparse_pattern_add_entry(p, i, i);
      if (rc == CSUB_OK) rc = csub_sparse_pattern_add_entry(p, i, n + i);
    }
  }
  if (rc == CSUB_OK) rc = csub_sparse_pattern_add_entry(p, 2 * n, 2 * n);
  if (rc == CSUB_OK && d->idiss >= 0) rc = csub_sparse_pattern_add_entry(p, d->idiss, d->idiss);
  /* Kelvin–Voigt damping: algebraic (stress) rows depend on the velocities */
  const int kv = d->opts.damping_beta > 0 || d->opts.damping_beta_switch;
  for (csub_index c = 0; c < n && rc == CSUB_OK && kv; c++)
    for (csub_index k = d->Pcol[c]; k < d->Pcol[c + 1] && rc == CSUB_OK; k++)
      if (d->alg[d->Prow[k]] && !d->alg[c])
        rc = csub_sparse_pattern_add_entry(p, d->Prow[k], n + c);
  if (rc == CSUB_OK) rc = csub_sparse_pattern_finalize(p, &d->J);
  csub_sparse_pattern_free(&p);
  if (rc) return rc;
  size_t np = (size_t)d->nnzP;
  d->mapTL = malloc(np * sizeof *d->mapTL);
  d->mapBL = malloc(np * sizeof *d->mapBL);
  d->mapBR = malloc(np * sizeof *d->mapBR);
  d->mapTR = malloc(np * sizeof *d->mapTR);
  d->diagTL = malloc((size_t)n * sizeof *d->diagTL);
  d->diagTR = malloc((size_t)n * sizeof *d->diagTR);
  d->diagBR = malloc((size_t)n * sizeof *d->diagBR);
  if (!d->mapTL || !d->mapBL || !d->mapBR || !d->mapTR || !d->diagTL || !d->diagTR || !d->diagBR)
    return CSUB_ENOMEM;
  for (csub_index c = 0; c < n; c++)
    for (csub_index k = d->Pcol[c]; k < d->Pcol[c + 1]; k++) {
      csub_index r = d->Prow[k];
      d->mapTL[k] = d->alg[r] ? csub_sparse_find(d->J, r, c) : -1;
      d->mapBL[k] = d->alg[r] ? -1 : csub_sparse_find(d->J, n + r, c);
      d->mapBR[k] = d->alg[r] ? -1 : csub_sparse_find(d->J, n + r, n + c);
      d->mapTR[k] =
          d->alg[r] && !d->alg[c] && (d->opts.damping_beta > 0 || d->opts.damping_beta_switch)
              ? csub_sparse_find(d->J, r, n + c)
              : -1;
    }
  for (csub_index i = 0; i < n; i++) {
    d->diagTL[i] = d->alg[i] ? -1 : csub_sparse_find(d->J, i, i);
    d->diagTR[i] = d->alg[i] ? -1 : csub_sparse_find(d->J, i, n + i);
    d->diagBR[i] = d->alg[i] ? csub_sparse_find(d->J, n + i, n + i) : -1;
  }
  d->diagW = csub_sparse_find(d->J, 2 * n, 2 * n);
  d->diagD = d->idiss >= 0 ? csub_sparse_find(d->J, d->idiss, d->idiss) : -1;
  return CSUB_OK;
}

int csub_dyn_external(csub_dyn *d, csub_real t, const csub_real m[3])
{
  (void)t;
  if (!d->have_gravity) {
    memset(d->fext, 0, (size_t)d->n * sizeof *d->fext);
    return CSUB_OK;
  }
  /* frame components of g: T_0ᵀ g with T_0 = exp(ψ ã) */
  csub_real th[3], R[9], g[3];
  for (int k = 0; k < 3; k++) th[k] = m[0] * d->motion.axis[k];
  csub_so3_exp(th, R);
  csub_so3_rotate_t(R, d->opts.gravity, g);
  return d->kind->body_force(d->sub, g, d->fext);
}

int csub_dyn_residual(csub_dyn *d, csub_real t, const csub_real *y, const csub_real *yp,
                      csub_real *F)
{
  if (d == NULL || y == NULL || yp == NULL || F == NULL) return CSUB_EINVAL;
  csub_index n = d->n;
  csub_dyn_frame_state fr;
  csub_real m[3], Ld[6];
  int rc = csub_dyn_frame_at(d, t, &fr, m);
  if (rc) return rc;
  if ((rc = csub_dyn_external(d, t, m))) return rc;
  rc = d->kind->forces(d->sub, &fr, y, y + n, yp + n, d->f, Ld);
  if (rc) return rc;
  for (csub_index i = 0; i < n; i++) {
    if (d->alg[i]) {
      F[i] = d->f[i] - d->fext[i];
      F[n + i] = y[n + i];
    } else {
      F[i] = yp[i] - y[n + i];
      F[n + i] = d->f[i] - d->fext[i];
    }
  }
  /* drive work of the modelled part: w' = τ ψ' with τ = a · dL/dt */
  const csub_real *a = d->motion.axis;
  csub_real tau = a[0] * Ld[3] + a[1] * Ld[4] + a[2] * Ld[5];
  F[2 * n] = yp[2 * n] - tau * m[1];
  if (d->idiss >= 0) F[d->idiss] = yp[d->idiss] - d->kind->dissipation(d->sub, y, y + n);
  for (csub_index i = 0; i < d->ny; i++)
    if (!isfinite(F[i])) return CSUB_ERECOVERABLE;
  return CSUB_OK;
}

int csub_dyn_eval_blocks(csub_dyn *d, csub_real t, const csub_real *y, csub_real c_j)
{
  csub_dyn_frame_state fr;
  csub_real m[3];
  int rc = csub_dyn_frame_at(d, t, &fr, m);
  if (rc) return rc;
  d->cj = c_j;
  return d->kind->jacobian(d->sub, &fr, y, y + d->n, c_j, d->Kq, d->Dv);
}

int csub_dyn_fill_jacobian(csub_dyn *d, csub_real t, const csub_real *y, const csub_real *yp,
                           csub_real c_j)
{
  (void)yp;
  csub_index n = d->n;
  int rc = csub_dyn_eval_blocks(d, t, y, c_j);
  if (rc) return rc;
  csub_real *J = d->J->values;
  memset(J, 0, (size_t)d->J->nnz * sizeof *J);
  for (csub_index k = 0; k < d->nnzP; k++) {
    if (d->mapTL[k] >= 0) J[d->mapTL[k]] += d->Kq[k];
    if (d->mapBL[k] >= 0) J[d->mapBL[k]] += d->Kq[k];
    if (d->mapBR[k] >= 0) J[d->mapBR[k]] += d->Dv[k];
    if (d->mapTR[k] >= 0) J[d->mapTR[k]] += d->Dv[k];
  }
  for (csub_index i = 0; i < n; i++) {
    if (d->alg[i]) {
      J[d->diagBR[i]] += 1;
    } else {
      J[d->diagTL[i]] += c_j;
      J[d->diagTR[i]] -= 1;
    }
  }
  J[d->diagW] = c_j;
  if (d->diagD >= 0) J[d->diagD] = c_j; /* D's coupling left out, as w_hub's */
  return CSUB_OK;
}

int csub_dyn_jacobian(csub_dyn *d, csub_real t, const csub_real *y, const csub_real *yp,
                      csub_real c_j, const csub_sparse **J)
{
  if (d == NULL || y == NULL || J == NULL) return CSUB_EINVAL;
  int rc = csub_dyn_fill_jacobian(d, t, y, yp, c_j);
  *J = d->J;
  return rc;
}

int csub_dyn_eval_quantities(csub_dyn *d, csub_real t, const csub_real *y, const csub_real *yp,
                             csub_dyn_quantities *q)
{
  if (d == NULL || y == NULL || yp == NULL || q == NULL) return CSUB_EINVAL;
  memset(q, 0, sizeof *q);
  csub_index n = d->n;
  csub_dyn_frame_state fr;
  csub_real m[3], Ld[6];
  int rc = csub_dyn_frame_at(d, t, &fr, m);
  if (rc) return rc;
  q->t = t;
  q->psi = m[0];
  q->rate = m[1];
  q->accel = m[2];
  rc = d->kind->forces(d->sub, &fr, y, y + n, yp + n, d->f, Ld);
  if (rc) return rc;
  const csub_real *a = d->motion.axis;
  q->torque = (a[0] * Ld[3] + a[1] * Ld[4] + a[2] * Ld[5]) / d->opts.share;
  rc = d->kind->energies(d->sub, &fr, y, y + n, &q->kinetic, &q->strain, NULL);
  if (rc) return rc;
  q->work = y[2 * n];
  q->dissipated = d->idiss >= 0 ? y[d->idiss] : 0;
  if (d->opts.tip_point >= 0) {
    csub_real u[6];
    rc = d->kind->point_value(d->sub, y, d->opts.tip_point, u);
    if (rc) return rc;
    memcpy(q->tip, u, sizeof q->tip);
  }
  return CSUB_OK;
}

int csub_dyn_get_quantities(csub_dyn *d, csub_dyn_quantities *q)
{
  if (d == NULL || !d->initialized) return CSUB_EINVAL;
  return csub_dyn_eval_quantities(d, d->t, N_VGetArrayPointer(d->y), N_VGetArrayPointer(d->yp), q);
}

int csub_dyn_state(const csub_dyn *d, const csub_real **y, const csub_real **yp)
{
  if (d == NULL || d->y == NULL) return CSUB_EINVAL;
  if (y) *y = N_VGetArrayPointer(d->y);
  if (yp) *yp = N_VGetArrayPointer(d->yp);
  return CSUB_OK;
}

/* the SUNDIALS objects live in integrator.c */
int csub_dyn_ida_setup(csub_dyn *d);
void csub_dyn_ida_free(csub_dyn *d);

/* The iteration matrix's options (linear_solver, ordering, condense), each refused with a
 * message when out of range or when the combination has no meaning. */
static int linsol_options_check(csub_context *ctx, const csub_dyn_options *o)
{
  const int ls = (int)o->linear_solver, ord = (int)o->ordering, cd = (int)o->condense;
  if (ls == 2 || ls == 3)
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: linear_solver = %d is no longer a solver: it was KLU with %s; use "
                      "linear_solver = CSUB_DYN_LINSOL_KLU and %s",
                      ls, ls == 2 ? "the local stress blocks condensed" : "COLAMD",
                      ls == 2 ? "condense = CSUB_FACTOR_CONDENSE_LOCAL"
                              : "ordering = CSUB_FACTOR_ORDERING_COLAMD");
  if (csub_dyn_linsol_name(o->linear_solver) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: linear_solver = %d out of range (expected klu = 0, sundials-klu = 1)",
                      ls);
  if (ord != CSUB_FACTOR_ORDERING_AUTO && ord != CSUB_FACTOR_ORDERING_AMD &&
      ord != CSUB_FACTOR_ORDERING_COLAMD)
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: ordering = %d: the iteration matrix's KLU orders by auto (= amd), "
                      "amd or colamd",
                      ord);
  if (cd != CSUB_FACTOR_CONDENSE_NONE && cd != CSUB_FACTOR_CONDENSE_LOCAL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: condense = %d out of range (expected none, local)",
                      cd);
  if (ls == CSUB_DYN_LINSOL_SUNDIALS_KLU && (ord != CSUB_FACTOR_ORDERING_AUTO || cd != 0))
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: linear_solver sundials-klu takes SUNDIALS' own ordering and no "
                      "condensation (ordering = %d, condense = %d: expected 0, 0)",
                      ord, cd);
  if (cd == CSUB_FACTOR_CONDENSE_LOCAL && ord == CSUB_FACTOR_ORDERING_COLAMD)
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: condense local orders the condensed matrix by AMD: ordering colamd "
                      "has no effect there (expected auto or amd)");
  return CSUB_OK;
}

/* Common part of the constructors: options, the kind `make` creates, pattern, IDA. */
typedef int (*make_fn)(csub_context *ctx, void *arg, const csub_real origin[3],
                       const csub_real axes[][3], void **sub);

static int create_kind(csub_context *ctx, const csub_dyn_sub_kind *kind, make_fn make, void *arg,
                       const csub_dyn_frame_motion *motion, const csub_dyn_options *opts,
                       csub_dyn **out)
{
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (arg == NULL || motion == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: NULL argument");
  csub_real an = sqrt(motion->axis[0] * motion->axis[0] + motion->axis[1] * motion->axis[1] +
                      motion->axis[2] * motion->axis[2]);
  if (!(an > 0)) return CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: zero rotation axis");
  csub_dyn *d = calloc(1, sizeof *d);
  if (d == NULL) return CSUB_ENOMEM;
  d->ctx = ctx;
  d->motion = *motion;
  for (int k = 0; k < 3; k++) d->motion.axis[k] /= an;
  if (opts)
    d->opts = *opts;
  else
    csub_dyn_options_default(&d->opts);
  /* 0 means "the default" (as in csub_rigid_options); anything else out of range is
   * refused rather than silently replaced */
  const csub_dyn_options *o = &d->opts;
  if (!(o->share >= 0 && o->share <= 1) || !(o->rtol >= 0) || !(o->atol >= 0) || o->max_steps < 0 ||
      o->max_order < 0 || o->max_order > 5) {
    int rc = CSUB_ERROR(ctx, CSUB_EINVAL,
                        "dyn: options out of range: share = %g (expected 0..1, 0 = 1), "
                        "rtol = %g, atol = %g (expected >= 0, 0 = default), max_steps = %ld "
                        "(>= 0), max_order = %d (expected 0..5, 0 = 2)",
                        o->share, o->rtol, o->atol, o->max_steps, o->max_order);
    free(d);
    return rc;
  }
  int rc = linsol_options_check(ctx, o);
  if (rc) {
    free(d);
    return rc;
  }
  if (d->opts.share == 0) d->opts.share = 1;
  if (d->opts.rtol == 0) d->opts.rtol = 1e-6;
  if (d->opts.atol == 0) d->opts.atol = 1e-8;
  if (d->opts.max_steps == 0) d->opts.max_steps = 100000;
  if (d->opts.max_order == 0) d->opts.max_order = 2;
  d->have_gravity = d->opts.gravity[0] != 0 || d->opts.gravity[1] != 0 || d->opts.gravity[2] != 0;
  const csub_real axes[1][3] = {{d->motion.axis[0], d->motion.axis[1], d->motion.axis[2]}};
  d->kind = kind;
  rc = make(ctx, arg, d->motion.origin, axes, &d->sub);
  if (rc) goto fail;
  d->n = d->kind->n_coords(d->sub);
  /* a β that csub_dyn_damping_beta_set may switch: its pattern and state from the start */
  const int beta_pattern = d->opts.damping_beta > 0 || d->opts.damping_beta_switch;
  d->damped = d->opts.damping_alpha > 0 || beta_pattern;
  d->idiss = d->damped ? 2 * d->n + 1 : -1;
  d->ny = 2 * d->n + 1 + (d->damped ? 1 : 0);
  if (d->damped) {
    rc = CSUB_EINVAL;
    if (!(d->opts.damping_alpha >= 0) || !(d->opts.damping_beta >= 0) ||
        d->kind->set_damping == NULL) {
      rc = CSUB_ERROR(ctx, CSUB_EINVAL,
                      "dyn: damping alpha = %g, beta = %g: must be >= 0 "
                      "(and the %s kind must support it)",
                      d->opts.damping_alpha, d->opts.damping_beta, d->kind->name);
      goto fail;
    }
    if (beta_pattern && d->opts.linear_solver == CSUB_DYN_LINSOL_SUNDIALS_KLU) {
      rc = CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: beta damping needs linear_solver klu");
      goto fail;
    }
    if (d->opts.damping_beta_switch && !(d->opts.damping_beta > 0) && /* A_lin computed */
        (rc = d->kind->set_damping(d->sub, d->opts.damping_alpha, 1)))
      goto fail;
    if ((rc = d->kind->set_damping(d->sub, d->opts.damping_alpha, d->opts.damping_beta))) goto fail;
  }
  rc = CSUB_ENOMEM;
  d->alg = malloc((size_t)d->n);
  if (d->alg == NULL) goto fail;
  for (csub_index i = 0; i < d->n; i++) d->alg[i] = (unsigned char)d->kind->algebraic(d->sub, i);
  d->kind->pattern(d->sub, &d->nnzP, &d->Pcol, &d->Prow);
  if ((rc = build_pattern(d))) goto fail;
  rc = CSUB_ENOMEM;
  d->f = malloc((size_t)d->n * sizeof *d->f);
  d->fext = calloc((size_t)d->n, sizeof *d->fext);
  d->Kq = malloc((size_t)d->nnzP * sizeof *d->Kq);
  d->Dv = malloc((size_t)d->nnzP * sizeof *d->Dv);
  d->dq = malloc((size_t)d->ny * sizeof *d->dq);
  d->F = malloc((size_t)d->ny * sizeof *d->F);
  if (!d->f || !d->fext || !d->Kq || !d->Dv || !d->dq || !d->F) goto fail;
  if ((rc = csub_dyn_ida_setup(d))) goto fail;
  *out = d;
  return CSUB_OK;
fail:
  csub_dyn_free(&d);
  return rc;
}

/* The kind's algebraic flags changed (quasi-static coordinates): re-read them, rebuild the
 * Jacobian pattern and the IDA objects. Before csub_dyn_init only. */
int csub_dyn_relayout(csub_dyn *d)
{
  if (d->initialized) return CSUB_EINVAL;
  for (csub_index i = 0; i < d->n; i++) d->alg[i] = (unsigned char)d->kind->algebraic(d->sub, i);
  csub_sparse_free(&d->J);
  free(d->mapTL);
  free(d->mapBL);
  free(d->mapBR);
  free(d->diagTL);
  free(d->diagTR);
  free(d->diagBR);
  free(d->mapTR);
  d->mapTL = d->mapBL = d->mapBR = d->mapTR = d->diagTL = d->diagTR = d->diagBR = NULL;
  csub_dyn_ida_free(d);
  int rc = build_pattern(d);
  if (rc == CSUB_OK) rc = csub_dyn_ida_setup(d);
  return rc;
}

static int make_full(csub_context *ctx, void *arg, const csub_real origin[3],
                     const csub_real axes[][3], void **sub)
{
  return csub_dyn_sub_full_create(ctx, arg, origin, 1, axes, sub);
}

int csub_dyn_create(csub_context *ctx, csub_fe_model *fe, const csub_dyn_frame_motion *motion,
                    const csub_dyn_options *opts, csub_dyn **out)
{
  csub_dyn_options o;
  if (opts)
    o = *opts;
  else
    csub_dyn_options_default(&o);
  /* the element loop on two threads too (the fe model keeps its worker) */
  if (fe && o.threads >= 2 && csub_fe_n_unknowns(fe) >= CSUB_DYN_THREADS_MIN_SIZE) {
    int rc = csub_fe_set_threads(fe, o.threads);
    if (rc) return rc;
  }
  int rc = create_kind(ctx, &csub_dyn_sub_full, make_full, fe, motion, opts, out);
  /* the two-substructure KLU takes the element loop's thread (linsol.c): one worker per
   * run, so that its idle polling never competes with a second one */
  if (rc == CSUB_OK) (*out)->worker = csub_worker_share(csub_fe_worker(fe));
  return rc;
}

typedef struct reduced_arg {
  const csub_reduced *red;
  csub_fe_model *fe;
} reduced_arg;

static int make_reduced(csub_context *ctx, void *arg, const csub_real origin[3],
                        const csub_real axes[][3], void **sub)
{
  reduced_arg *r = arg;
  return csub_dyn_sub_reduced_create(ctx, r->red, r->fe, origin, 1, axes, sub);
}

int csub_dyn_create_reduced(csub_context *ctx, const csub_reduced *red, csub_fe_model *fe,
                            const csub_dyn_frame_motion *motion, const csub_dyn_options *opts,
                            csub_dyn **out)
{
  if (out) *out = NULL;
  if (red == NULL || fe == NULL) return CSUB_ERROR(ctx, CSUB_EINVAL, "dyn: NULL argument");
  reduced_arg r = {red, fe};
  return create_kind(ctx, &csub_dyn_sub_reduced, make_reduced, &r, motion, opts, out);
}

void csub_dyn_free(csub_dyn **dp)
{
  if (dp == NULL || *dp == NULL) return;
  csub_dyn *d = *dp;
  csub_dyn_ida_free(d);
  csub_worker_free(&d->worker);
  if (d->kind && d->sub) d->kind->destroy(d->sub);
  free(d->alg);
  csub_sparse_free(&d->J);
  free(d->mapTL);
  free(d->mapBL);
  free(d->mapBR);
  free(d->mapTR);
  free(d->diagTL);
  free(d->diagTR);
  free(d->diagBR);
  free(d->lam);
  free(d->modal_f);
  csub_dyn_count_free(&d->count);
  free(d->f);
  free(d->fext);
  free(d->Kq);
  free(d->Dv);
  free(d->dq);
  free(d->F);
  free(d);
  *dp = NULL;
}

/* Tangent stability at the output state (dyn.h), by the kind's slot: eigenvalues (the
 * reduced kind's λ_1 by dsygv; the det sign their product's) or the det sign alone (the
 * full kind's KLU). */
int csub_dyn_tangent_eig(csub_dyn *d, csub_real *lowest, int *det_sign)
{
  if (lowest) *lowest = NAN;
  if (det_sign) *det_sign = 0;
  if (d == NULL || !d->initialized) return CSUB_EINVAL;
  const csub_real *y = N_VGetArrayPointer(d->y);
  csub_dyn_frame_state fr;
  csub_real m[3];
  int rc = csub_dyn_frame_at(d, d->t, &fr, m);
  if (rc) return rc;
  if (d->kind->tangent_eig) {
    if ((rc = csub_dyn_tangent_prepare(d))) return rc;
    if ((rc = d->kind->tangent_eig(d->sub, &fr, y, d->lam))) return rc;
    int sg = 1;
    for (csub_index i = 0; i < d->n; i++) sg *= d->lam[i] < 0 ? -1 : 1;
    if (lowest) *lowest = d->lam[0];
    if (det_sign) *det_sign = sg;
    return CSUB_OK;
  }
  if (d->kind->det_sign == NULL)
    return CSUB_ERROR(d->ctx, CSUB_EUNAVAIL, "dyn: the %s kind has no tangent stability",
                      d->kind->name);
  const csub_dyn_tangent_env env = {d->opts.threads, csub_dyn_linsol_splits(&d->opts), d->worker};
  int sg = 0;
  rc = d->kind->det_sign(d->sub, &env, &fr, y, y + d->n, &sg);
  if (rc) return rc;
  if (det_sign) *det_sign = sg;
  return CSUB_OK;
}

int csub_dyn_tangent_prepare(csub_dyn *d)
{
  if (d->lam) return CSUB_OK;
  if (d->kind->tangent_setup == NULL || d->kind->tangent_eig == NULL) return CSUB_EUNAVAIL;
  int rc = d->kind->tangent_setup(d->ctx, d->sub);
  if (rc) return rc;
  d->lam = malloc((size_t)d->n * sizeof *d->lam);
  return d->lam ? CSUB_OK : CSUB_ENOMEM;
}
