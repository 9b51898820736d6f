/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The IDA driver: callbacks, consistent initial conditions, advancing, events, counters. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "dyn/dyn_impl.h"
#include "dyn/ida_history.h"

int csub_dyn_ida_setup(csub_dyn *d);
void csub_dyn_ida_free(csub_dyn *d);

/* SUNDIALS contract: 0 ok, > 0 recoverable (IDA cuts the step), < 0 fatal. */
static int to_sundials(csub_dyn *d, int rc)
{
  if (rc == CSUB_OK) return 0;
  d->status = rc;
  if (rc == CSUB_ERECOVERABLE) {
    d->bad_states++;
    return 1;
  }
  return -1;
}

static int res_fn(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void *user)
{
  csub_dyn *d = user;
  return to_sundials(d, csub_dyn_residual(d, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                          N_VGetArrayPointer(r)));
}

static int jac_fn(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix A,
                  void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)r;
  (void)t1;
  (void)t2;
  (void)t3;
  csub_dyn *d = user;
  if (d->opts.linear_solver != CSUB_DYN_LINSOL_SUNDIALS_KLU) { /* ours need only the blocks */
    const csub_real *yy = N_VGetArrayPointer(y);
    int rc = csub_dyn_eval_blocks(d, t, yy, cj);
    if (rc == CSUB_OK) { /* where the iteration matrix was evaluated: checkpointed */
      memcpy(d->y_setup, yy, (size_t)d->ny * sizeof *yy);
      d->t_setup = t;
    }
    return to_sundials(d, rc);
  }
  int rc = csub_dyn_fill_jacobian(d, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj);
  if (rc) return to_sundials(d, rc);
  /* IDA zeroes the matrix (indices included) before calling us: restore the
   * one fixed pattern, so KLU's symbolic analysis stays valid. */
  const csub_sparse *J = d->J;
  memcpy(SUNSparseMatrix_IndexPointers(A), J->colptr, (size_t)(J->ncols + 1) * sizeof *J->colptr);
  memcpy(SUNSparseMatrix_IndexValues(A), J->rowind, (size_t)J->nnz * sizeof *J->rowind);
  memcpy(SUNSparseMatrix_Data(A), J->values, (size_t)J->nnz * sizeof *J->values);
  return 0;
}

/* Events: bound² − |u_tip|² crosses zero when the tip displacement reaches the bound;
 * λ_1 of the kind's tangent (its tangent_eig slot: the reduced kind) crosses zero where the
 * state in the spinning frame loses (or regains) stability. */
static int root_fn(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype *g, void *user)
{
  (void)yp;
  csub_dyn *d = user;
  const csub_real *yy = N_VGetArrayPointer(y);
  if (d->root_tip >= 0) {
    csub_real u[6];
    int rc = d->kind->point_value(d->sub, yy, d->opts.tip_point, u);
    if (rc) return -1;
    g[d->root_tip] =
        d->opts.tip_bound * d->opts.tip_bound - (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  if (d->root_tangent >= 0 && d->root_tangent_hold) /* no more zeros wanted: no chatter */
    g[d->root_tangent] = d->root_tangent_hold;
  else if (d->root_tangent >= 0) {
    csub_dyn_frame_state fr;
    csub_real m[3];
    if (csub_dyn_frame_at(d, t, &fr, m)) return -1;
    int rc = d->kind->tangent_eig(d->sub, &fr, yy, d->lam);
    if (rc == CSUB_ERECOVERABLE) return 1;
    if (rc) return -1;
    g[d->root_tangent] = d->lam[0];
  }
  return 0;
}

static void err_fn(int code, const char *module, const char *function, char *msg, void *user)
{
  csub_dyn *d = user;
  snprintf(d->ida_message, sizeof d->ida_message, "%s/%s (%d): %s", module, function, code, msg);
  csub_log(d->ctx, 2, "dyn: ida = %s", d->ida_message);
}

static int error_weights(N_Vector yv, N_Vector wv, void *user);

/* The absolute tolerance of y_i, y = [q, v, w]: atol, or atol_velocity on the velocity
 * block v; 1e20 (weight ≈ 0, out of the error test) on a dynamic modal coordinate above
 * error_cut_hz (csub_dyn_modal_error_cut). Dynamic coordinates only: an algebraic
 * (quasi-static) one is out of the error test anyway (IDASetSuppressAlg), but its weight
 * still scales Newton's convergence test. */
static csub_real atol_of(const csub_dyn *d, csub_index i)
{
  const csub_index n = d->n;
  const csub_index c = i < n ? i : i - n; /* the coordinate of a q or v entry */
  if (i < 2 * n && d->error_cut_hz > 0 && d->modal_f && !d->alg[c] &&
      d->modal_f[c] > d->error_cut_hz)
    return 1e20;
  const csub_real av = d->opts.atol_velocity;
  return i >= n && i < 2 * n && av > 0 ? av : d->opts.atol;
}

/* IDA's tolerances: one absolute tolerance when every atol_of is atol, else a vector of
 * them, or the weight function error_weights for the post-critical energy norm. */
static int set_tolerances(csub_dyn *d)
{
  const csub_real av = d->opts.atol_velocity;
  int cut = d->error_cut_hz > 0 && d->modal_f != NULL;
  if (cut && d->energy_error) return IDAWFtolerances(d->ida, error_weights);
  if (!cut && (!(av > 0) || av == d->opts.atol))
    return IDASStolerances(d->ida, d->opts.rtol, d->opts.atol);
  N_Vector a = N_VClone(d->y);
  if (a == NULL) return IDA_MEM_FAIL;
  csub_real *x = N_VGetArrayPointer(a);
  for (csub_index i = 0; i < d->ny; i++) x[i] = atol_of(d, i);
  int f = IDASVtolerances(d->ida, d->opts.rtol, a); /* IDA keeps its own copy */
  N_VDestroy(a);
  return f;
}

/* IDA's error weights w_i = 1/(rtol |y_i| + atol_of(i)) and,
 * once the coordinates above the cut-off are dynamic (after the crossing) and energy_error
 * is on, the weights of the dynamic modal coordinates below it from the energy norm of
 * their motion (docs/dynamics.md §4h): with unit modal masses the linear energy is
 * E = ½ Σ (v_i² + ω_i² η_i²) =: ½ V², and a local error δ costs (δv_i² + ω_i² δη_i²) in it,
 * so the tolerances are rtol V + atol_v on every velocity and (rtol V + atol_v)/ω_i on η_i:
 * a coordinate with a negligible share of the energy no longer sets the step by its own
 * size, while the coordinates that carry the motion keep rtol relative to themselves
 * (|v_i|, ω_i |η_i| ≤ V). */
static int error_weights(N_Vector yv, N_Vector wv, void *user)
{
  csub_dyn *d = user;
  const csub_index n = d->n, ny = d->ny;
  const csub_real rtol = d->opts.rtol, atol = d->opts.atol;
  const csub_real av = d->opts.atol_velocity > 0 ? d->opts.atol_velocity : atol;
  const csub_real *y = N_VGetArrayPointer(yv);
  csub_real *w = N_VGetArrayPointer(wv);
  const csub_real cut = d->error_cut_hz;
  for (csub_index i = 0; i < ny; i++) w[i] = 1 / (rtol * fabs(y[i]) + atol_of(d, i));
  int post = 0; /* the coordinates above the cut-off are dynamic: after the crossing */
  for (csub_index i = 0; i < n && !post; i++) post = d->modal_f[i] > cut && !d->alg[i];
  if (!post) return 0;
  csub_real V2 = 0;
  for (csub_index i = 0; i < n; i++)
    if (!d->alg[i] && d->modal_f[i] <= cut) {
      const csub_real om = 6.283185307179586 * d->modal_f[i];
      V2 += y[n + i] * y[n + i] + om * om * y[i] * y[i];
    }
  const csub_real tv = rtol * sqrt(V2) + av;
  for (csub_index i = 0; V2 > 0 && i < n; i++)
    if (!d->alg[i] && d->modal_f[i] <= cut) {
      const csub_real om = 6.283185307179586 * d->modal_f[i];
      w[n + i] = 1 / tv;
      if (om > 0) w[i] = 1 / (tv / om + atol);
    }
  return 0;
}

int csub_dyn_ida_tolerances(csub_dyn *d)
{
  int f = set_tolerances(d);
  return f == IDA_SUCCESS
             ? CSUB_OK
             : CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDA tolerances failed (flag %d)", f);
}

int csub_dyn_ida_setup(csub_dyn *d)
{
  if (SUNContext_Create(NULL, &d->sun)) return CSUB_ESOLVER;
  d->y = N_VNew_Serial(d->ny, d->sun);
  d->yp = N_VNew_Serial(d->ny, d->sun);
  d->id = N_VNew_Serial(d->ny, d->sun);
  if (!d->y || !d->yp || !d->id) return CSUB_ENOMEM;
  N_VConst(0, d->y);
  N_VConst(0, d->yp);
  d->y_setup = calloc((size_t)d->ny, sizeof *d->y_setup);
  d->y_fresh = calloc((size_t)d->ny, sizeof *d->y_fresh);
  if (!d->y_setup || !d->y_fresh) return CSUB_ENOMEM;
  csub_real *id = N_VGetArrayPointer(d->id);
  for (csub_index i = 0; i < d->n; i++) id[i] = id[d->n + i] = d->alg[i] ? 0.0 : 1.0;
  id[2 * d->n] = 1.0;
  if (d->idiss >= 0) id[d->idiss] = 1.0;
  d->nroots = 0;
  d->root_tip = d->root_tangent = -1;
  if (d->opts.tip_bound > 0 && d->opts.tip_point >= 0) d->root_tip = d->nroots++;
  if (d->opts.tangent_root) {
    if (d->kind->tangent_eig == NULL)
      return CSUB_ERROR(d->ctx, CSUB_EINVAL,
                        "dyn: tangent_root needs a reduced system "
                        "(full systems: csub_dyn_tangent_eig at output rows)");
    int rc = csub_dyn_tangent_prepare(d);
    if (rc) return rc;
    d->root_tangent = d->nroots++;
  }
  /* IDA zeroes its matrix before every Jacobian call; our solvers (CSUB_DYN_LINSOL_KLU) take
   * the blocks from d->Kq, d->Dv and never read it, so they get one with room for a
   * single entry (the full pattern cost 1.4 % of the 20×40 tube's run in SUNMatZero). */
  const int sun_klu = d->opts.linear_solver == CSUB_DYN_LINSOL_SUNDIALS_KLU;
  d->A = SUNSparseMatrix(d->ny, d->ny, sun_klu ? d->J->nnz : 1, CSC_MAT, d->sun);
  if (d->A == NULL) return CSUB_ENOMEM;
  d->LS = sun_klu ? SUNLinSol_KLU(d->y, d->A, d->sun) : csub_dyn_linsol_klu(d);
  if (d->LS == NULL) return CSUB_ESOLVER;
  d->ida = IDACreate(d->sun);
  if (d->ida == NULL) return CSUB_ENOMEM;
  int f = IDAInit(d->ida, res_fn, 0.0, d->y, d->yp);
  if (f == IDA_SUCCESS) csub_dyn_history_define(d->ida);
  if (f == IDA_SUCCESS) f = IDASetUserData(d->ida, d);
  if (f == IDA_SUCCESS) f = IDASetErrHandlerFn(d->ida, err_fn, d);
  if (f == IDA_SUCCESS) f = set_tolerances(d);
  if (f == IDA_SUCCESS) f = IDASetLinearSolver(d->ida, d->LS, d->A);
  if (f == IDA_SUCCESS) f = IDASetJacFn(d->ida, jac_fn);
  if (f == IDA_SUCCESS) f = IDASetId(d->ida, d->id);
  if (f == IDA_SUCCESS) f = IDASetSuppressAlg(d->ida, SUNTRUE);
  if (f == IDA_SUCCESS) f = IDASetMaxNumSteps(d->ida, d->opts.max_steps);
  if (f == IDA_SUCCESS) f = IDASetMaxOrd(d->ida, d->opts.max_order);
  if (f == IDA_SUCCESS && d->opts.nonlin_conv_coef > 0)
    f = IDASetNonlinConvCoef(d->ida, d->opts.nonlin_conv_coef);
  if (f == IDA_SUCCESS && d->opts.max_step > 0) f = IDASetMaxStep(d->ida, d->opts.max_step);
  if (f == IDA_SUCCESS && d->opts.min_step > 0) f = IDASetMinStep(d->ida, d->opts.min_step);
  if (f == IDA_SUCCESS && d->opts.dcj_lsetup > 0)
    f = IDASetDeltaCjLSetup(d->ida, d->opts.dcj_lsetup);
  if (f == IDA_SUCCESS && d->opts.initial_step > 0)
    f = IDASetInitStep(d->ida, d->opts.initial_step);
  if (f == IDA_SUCCESS && d->nroots > 0) f = IDARootInit(d->ida, d->nroots, root_fn);
  if (f != IDA_SUCCESS)
    return CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDA set-up failed (flag %d)", f);
  return CSUB_OK;
}

void csub_dyn_ida_free(csub_dyn *d)
{
  if (d->ida) IDAFree(&d->ida);
  if (d->LS) SUNLinSolFree(d->LS);
  if (d->A) SUNMatDestroy(d->A);
  if (d->y) N_VDestroy(d->y);
  if (d->yp) N_VDestroy(d->yp);
  if (d->id) N_VDestroy(d->id);
  if (d->sun) SUNContext_Free(&d->sun);
  csub_factor_free(&d->fac);
  csub_klu_dd_free(&d->dd);
  csub_sparse_free(&d->R);
  free(d->xr);
  free(d->y_setup);
  free(d->y_fresh);
  d->y_setup = d->y_fresh = NULL;
  free(d->ve_row);
  free(d->ve_col);
  free(d->ve_val);
  d->xr = NULL;
  d->ve_row = d->ve_col = NULL;
  d->ve_val = NULL;
  d->LS = NULL;
  d->A = NULL;
}

static int flag_error(csub_dyn *d, int status, const char *what, int flag)
{
  sunrealtype tcur = 0, h = 0;
  IDAGetCurrentTime(d->ida, &tcur);
  IDAGetCurrentStep(d->ida, &h);
  char *name = IDAGetReturnFlagName(flag);
  int rc = CSUB_ERROR(d->ctx, status, "dyn: %s failed at t = %.9g s (step size %.3g s): %s%s%s%s%s",
                      what, tcur, h, name ? name : "IDA error",
                      d->status ? " after a callback reported: " : "",
                      d->status ? csub_strerror(d->status) : "", d->ida_message[0] ? "; IDA: " : "",
                      d->ida_message);
  free(name);
  return rc;
}

int csub_dyn_init(csub_dyn *d, csub_real t0, const csub_real *q0, const csub_real *qdot0)
{
  if (d == NULL) return CSUB_EINVAL;
  csub_real *y = N_VGetArrayPointer(d->y), *yp = N_VGetArrayPointer(d->yp);
  memset(y, 0, (size_t)d->ny * sizeof *y);
  memset(yp, 0, (size_t)d->ny * sizeof *yp);
  for (csub_index i = 0; i < d->n; i++) {
    y[i] = q0 ? q0[i] : 0;
    if (!d->alg[i]) y[d->n + i] = qdot0 ? qdot0[i] : 0;
    if (!d->alg[i]) yp[i] = y[d->n + i];
  }
  d->ida_message[0] = 0;
  d->status = CSUB_OK;
  d->initialized = 0;
  int f = IDAReInit(d->ida, t0, d->y, d->yp);
  if (f != IDA_SUCCESS) return CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDAReInit flag %d", f);
  /* the first output time only fixes the direction and scale of IDACalcIC's test */
  f = IDACalcIC(d->ida, IDA_YA_YDP_INIT, t0 + 1e-3);
  if (f < 0) return flag_error(d, CSUB_ECONV, "IDACalcIC (consistent initial conditions)", f);
  f = IDAGetConsistentIC(d->ida, d->y, d->yp);
  if (f != IDA_SUCCESS) return CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDAGetConsistentIC %d", f);
  d->t = t0;
  d->initialized = 1;
  memset(&d->base, 0, sizeof d->base);
  return CSUB_OK;
}

int csub_dyn_advance(csub_dyn *d, csub_real tout, csub_real *tret, int *event)
{
  if (d == NULL || !d->initialized) return CSUB_EINVAL;
  if (event) *event = CSUB_DYN_REACHED;
  sunrealtype tr = d->t;
  d->status = CSUB_OK;
  int f = IDASolve(d->ida, tout, &tr, d->y, d->yp, IDA_NORMAL);
  if (f < 0) {
    int status = (f == IDA_CONV_FAIL || f == IDA_ERR_FAIL || f == IDA_TOO_MUCH_WORK ||
                  f == IDA_REP_RES_ERR || f == IDA_LSETUP_FAIL || f == IDA_LSOLVE_FAIL ||
                  f == IDA_TOO_MUCH_ACC)
                     ? CSUB_ECONV
                     : CSUB_ESOLVER;
    if (d->status && d->status != CSUB_ERECOVERABLE) status = d->status;
    return flag_error(d, status, "IDASolve", f);
  }
  d->t = tr;
  if (tret) *tret = tr;
  if (f == IDA_ROOT_RETURN && event) {
    int found[2] = {0, 0};
    IDAGetRootInfo(d->ida, found);
    *event =
        d->root_tip >= 0 && found[d->root_tip] ? CSUB_DYN_TIP_BOUND : CSUB_DYN_TANGENT_CROSSING;
  }
  return CSUB_OK;
}

void csub_dyn_klu_stats(const csub_dyn *d, csub_klu_stats *ks)
{
  memset(ks, 0, sizeof *ks);
  if (d->dd) {
    csub_klu_dd_get_stats(d->dd, ks);
  } else if (d->fac) { /* fresh factorizations and refactorizations with the old pivots */
    csub_factor_stats fs;
    csub_factor_get_stats(d->fac, &fs);
    ks->n_analyze = fs.n_analyze;
    ks->n_factor = fs.n_fresh;
    ks->n_refactor = fs.n_factor - fs.n_fresh;
    ks->n_solve = fs.n_solve;
  }
}

void csub_dyn_get_stats(const csub_dyn *d, csub_dyn_stats *s)
{
  memset(s, 0, sizeof *s);
  if (d == NULL || d->ida == NULL) return;
  IDAGetNumSteps(d->ida, &s->steps);
  IDAGetNumResEvals(d->ida, &s->residual_evals);
  IDAGetNumJacEvals(d->ida, &s->jacobian_evals);
  IDAGetNumLinSolvSetups(d->ida, &s->linsolv_setups);
  IDAGetNumNonlinSolvIters(d->ida, &s->newton_iters);
  IDAGetNumNonlinSolvConvFails(d->ida, &s->newton_fails);
  IDAGetNumErrTestFails(d->ida, &s->error_test_fails);
  IDAGetLastOrder(d->ida, &s->last_order);
  sunrealtype h = 0, t = 0;
  IDAGetLastStep(d->ida, &h);
  IDAGetCurrentTime(d->ida, &t);
  s->last_step = h;
  s->time = t;
  s->bad_states = d->bad_states;
  /* counters before a restart (IDAReInit sets IDA's to zero) */
  s->steps += d->base.steps;
  s->residual_evals += d->base.residual_evals;
  s->jacobian_evals += d->base.jacobian_evals;
  s->linsolv_setups += d->base.linsolv_setups;
  s->newton_iters += d->base.newton_iters;
  s->newton_fails += d->base.newton_fails;
  s->error_test_fails += d->base.error_test_fails;
  s->bad_states += d->base.bad_states;
  if (d->fac || d->dd) {
    csub_klu_stats ks;
    csub_dyn_klu_stats(d, &ks);
    s->klu_factor = ks.n_factor + (d->base.klu_factor > 0 ? d->base.klu_factor : 0);
    s->klu_refactor = ks.n_refactor + (d->base.klu_refactor > 0 ? d->base.klu_refactor : 0);
    s->klu_separator = (long)csub_klu_dd_separator_size(d->dd);
  } else {
    s->klu_factor = -1; /* SUNLinSol_KLU: not counted separately */
    s->klu_refactor = -1;
  }
  s->tangent_separator = d->kind->det_separator ? d->kind->det_separator(d->sub) : 0;
}
