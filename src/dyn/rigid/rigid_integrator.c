/* SPDX-License-Identifier: GPL-3.0-or-later */
/* IDA driver of the rigid system: callbacks, own KLU linear solver, stepping with chart re-basing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "corosub/so3.h"
#include "dyn/ida_history.h"
#include "dyn/rigid/rigid_impl.h"
#include "la/sunls_custom.h"

/* SUNDIALS contract: 0 ok, > 0 recoverable (IDA cuts the step), < 0 fatal. */
static int to_sundials(csub_rigid *s, int rc)
{
  if (rc == CSUB_OK) return 0;
  s->status = rc;
  return rc == CSUB_ERECOVERABLE ? 1 : -1;
}

static int res_fn(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void *user)
{
  csub_rigid *s = user;
  return to_sundials(s, csub_rigid_residual(s, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                            N_VGetArrayPointer(r)));
}

/* The values go to s->J only: our linear solver factors s->J, not the SUNMatrix. */
static int jac_fn(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix A,
                  void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)r, (void)A, (void)t1, (void)t2, (void)t3;
  csub_rigid *s = user;
  return to_sundials(
      s, csub_rigid_jacobian(s, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj, NULL));
}

static void err_fn(int code, const char *module, const char *function, char *msg, void *user)
{
  csub_rigid *s = user;
  snprintf(s->ida_message, sizeof s->ida_message, "%s/%s (%d): %s", module, function, code, msg);
  csub_log(s->ctx, 2, "rigid: ida = %s", s->ida_message);
}

/* ------------------------------------------------ linear solver over csub_klu
 * As src/dyn/linsol.c: KLU's symbolic analysis once, refactorization with the old
 * pivots and a fresh factorization only when the pivots degrade (csub_klu_factor);
 * SUNLinSol_KLU would re-factor from scratch whenever rcond < 4e-11, which the
 * mixed units of this DAE (masses 1e-6 kg m², multipliers, c_j) trigger often. */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
  (void)A;
  csub_rigid *s = S->content;
  int rc = csub_klu_factor(s->klu, s->J);
  if (rc == CSUB_ESINGULAR) return SUNLS_PACKAGE_FAIL_REC;
  return rc == CSUB_OK ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_UNREC;
}
static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
  (void)A, (void)tol;
  csub_rigid *s = S->content;
  N_VScale(1.0, b, x);
  return csub_klu_solve(s->klu, N_VGetArrayPointer(x), 1) ? SUNLS_PACKAGE_FAIL_UNREC
                                                          : SUNLS_SUCCESS;
}
static sunindextype ls_lastflag(SUNLinearSolver S)
{
  (void)S;
  return 0;
}
static SUNLinearSolver linsol_new(csub_rigid *s)
{
  return csub_sunls_new(s->sun, ls_setup, ls_solve, ls_lastflag, s);
}

int csub_rigid_ida_setup(csub_rigid *s, csub_real t0)
{
  (void)t0;
  if (SUNContext_Create(NULL, &s->sun))
    return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "rigid: SUNContext");
  s->ny_y = N_VNew_Serial(s->ny, s->sun);
  s->ny_yp = N_VNew_Serial(s->ny, s->sun);
  s->ny_id = N_VNew_Serial(s->ny, s->sun);
  if (!s->ny_y || !s->ny_yp || !s->ny_id) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: vectors");
  N_VConst(0, s->ny_y);
  N_VConst(0, s->ny_yp);
  s->y = N_VGetArrayPointer(s->ny_y);
  s->yp = N_VGetArrayPointer(s->ny_yp);
  csub_real *id = N_VGetArrayPointer(s->ny_id);
  for (csub_index i = 0; i < s->ny; i++) id[i] = i < s->off_lam ? 1.0 : 0.0; /* λ, μ algebraic */
  s->A = SUNSparseMatrix(s->ny, s->ny, s->J->nnz, CSC_MAT, s->sun);
  s->LS = s->A ? linsol_new(s) : NULL;
  if (!s->LS) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: linear solver");
  return csub_klu_create(s->ctx, s->J, &s->klu);
}

int csub_rigid_ida_start(csub_rigid *s, csub_real t0)
{
  s->ida = IDACreate(s->sun);
  if (!s->ida) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: IDACreate");
  int f = IDAInit(s->ida, res_fn, t0, s->ny_y, s->ny_yp);
  if (f == IDA_SUCCESS) csub_dyn_history_define(s->ida); /* defined bytes in checkpoints */
  if (f == IDA_SUCCESS) f = IDASetUserData(s->ida, s);
  if (f == IDA_SUCCESS) f = IDASetErrHandlerFn(s->ida, err_fn, s);
  /* λ and μ are index-2 variables: their Newton corrections carry rounding noise
   * of order ε/h², so they are kept out of the Newton convergence test as well as
   * out of the error test (a huge absolute tolerance; they still converge through
   * the differential variables they drive). */
  N_Vector atol = N_VClone(s->ny_y);
  if (!atol) return CSUB_ERROR(s->ctx, CSUB_ENOMEM, "rigid: vectors");
  csub_real *at = N_VGetArrayPointer(atol);
  for (csub_index i = 0; i < s->ny; i++) at[i] = i < s->off_lam ? s->opts.atol : 1e20;
  if (f == IDA_SUCCESS) f = IDASVtolerances(s->ida, s->opts.rtol, atol);
  N_VDestroy(atol);
  if (f == IDA_SUCCESS) f = IDASetLinearSolver(s->ida, s->LS, s->A);
  if (f == IDA_SUCCESS) f = IDASetJacFn(s->ida, jac_fn);
  if (f == IDA_SUCCESS) f = IDASetId(s->ida, s->ny_id);
  if (f == IDA_SUCCESS) f = IDASetSuppressAlg(s->ida, SUNTRUE);
  if (f == IDA_SUCCESS) f = IDASetMaxNumSteps(s->ida, s->opts.max_steps);
  if (f == IDA_SUCCESS) f = IDASetMaxOrd(s->ida, s->opts.max_order);
  if (f == IDA_SUCCESS && s->opts.max_step > 0) f = IDASetMaxStep(s->ida, s->opts.max_step);
  if (f != IDA_SUCCESS)
    return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "rigid: IDA set-up failed (flag %d)", f);
  return CSUB_OK;
}

void csub_rigid_ida_free(csub_rigid *s)
{
  if (s->ida) IDAFree(&s->ida);
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->A) SUNMatDestroy(s->A);
  if (s->ny_y) N_VDestroy(s->ny_y);
  if (s->ny_yp) N_VDestroy(s->ny_yp);
  if (s->ny_id) N_VDestroy(s->ny_id);
  if (s->sun) SUNContext_Free(&s->sun);
  csub_klu_free(&s->klu);
  s->LS = NULL;
  s->A = NULL;
  s->ny_y = s->ny_yp = s->ny_id = NULL;
  s->y = s->yp = NULL;
}

/* Re-base the charts with |θ| > rebase_angle: R_ref ← R_ref exp(θ̃), θ ← 0 and
 * θ' ← T(θ_old) θ'_old (the kinematic angular velocity is unchanged; T(0) = I).
 * Returns 1 if any chart moved (IDA must then be re-initialised). */
static int rebase(csub_rigid *s)
{
  int any = 0;
  for (csub_index b = 0; b < s->nb; b++) {
    csub_real *th = s->y + RB_N * b + RB_TH, *thp = s->yp + RB_N * b + RB_TH;
    if (sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]) <= s->opts.rebase_angle) continue;
    csub_real R[9], w[3];
    csub_so3_compose_exp(s->body[b].Rref, th, R);
    memcpy(s->body[b].Rref, R, sizeof R);
    csub_so3_tangent_apply(th, thp, w);
    for (int i = 0; i < 3; i++) th[i] = 0, thp[i] = w[i];
    any = 1;
  }
  return any;
}

/* IDA's counters restart at IDAReInit: keep the running totals. */
static void ida_counters(const csub_rigid *s, long c[6])
{
  IDAGetNumSteps(s->ida, &c[0]);
  IDAGetNumResEvals(s->ida, &c[1]);
  IDAGetNumJacEvals(s->ida, &c[2]);
  IDAGetNumNonlinSolvIters(s->ida, &c[3]);
  IDAGetNumNonlinSolvConvFails(s->ida, &c[4]);
  IDAGetNumErrTestFails(s->ida, &c[5]);
}

static int flag_error(csub_rigid *s, int flag)
{
  sunrealtype tcur = 0, h = 0;
  IDAGetCurrentTime(s->ida, &tcur);
  IDAGetCurrentStep(s->ida, &h);
  char *name = IDAGetReturnFlagName(flag);
  int status = (flag == IDA_CONV_FAIL || flag == IDA_ERR_FAIL || flag == IDA_TOO_MUCH_WORK ||
                flag == IDA_REP_RES_ERR || flag == IDA_LSETUP_FAIL || flag == IDA_LSOLVE_FAIL ||
                flag == IDA_TOO_MUCH_ACC)
                   ? CSUB_ECONV
                   : CSUB_ESOLVER;
  int rc =
      CSUB_ERROR(s->ctx, status, "rigid: IDASolve failed at t = %.9g s (step %.3g s): %s%s%s", tcur,
                 h, name ? name : "IDA error", s->ida_message[0] ? "; IDA: " : "", s->ida_message);
  free(name);
  return rc;
}

int csub_rigid_advance(csub_rigid *s, csub_real tout)
{
  if (!s || !s->initialized) return CSUB_EINVAL;
  if (!(tout > s->t))
    return CSUB_ERROR(s->ctx, CSUB_EINVAL, "rigid: tout %g not after t %g", tout, s->t);
  int f = IDASetStopTime(s->ida, tout);
  if (f != IDA_SUCCESS) return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "rigid: IDASetStopTime %d", f);
  for (long n = 0;; n++) {
    sunrealtype tr = s->t;
    s->status = CSUB_OK;
    s->ida_message[0] = '\0';
    f = IDASolve(s->ida, tout, &tr, s->ny_y, s->ny_yp, IDA_ONE_STEP);
    if (f < 0) return flag_error(s, f);
    s->t = tr;
    if (rebase(s)) {
      sunrealtype h = 0;
      IDAGetLastStep(s->ida, &h);
      long c[6];
      ida_counters(s, c);
      for (int k = 0; k < 6; k++) s->acc[k] += c[k];
      s->rebases++;
      f = IDAReInit(s->ida, tr, s->ny_y, s->ny_yp);
      if (f == IDA_SUCCESS && h > 0) f = IDASetInitStep(s->ida, h);
      if (f == IDA_SUCCESS && tr < tout) f = IDASetStopTime(s->ida, tout);
      if (f != IDA_SUCCESS) return CSUB_ERROR(s->ctx, CSUB_ESOLVER, "rigid: IDAReInit %d", f);
    }
    if (f == IDA_TSTOP_RETURN || tr >= tout) break;
    if (n >= s->opts.max_steps)
      return CSUB_ERROR(s->ctx, CSUB_ECONV, "rigid: more than %ld steps to t = %g",
                        s->opts.max_steps, tout);
  }
  s->t = tout;
  return CSUB_OK;
}

int csub_rigid_get_stats(const csub_rigid *s, csub_rigid_stats *st)
{
  if (!s || !s->initialized || !st) return CSUB_EINVAL;
  memset(st, 0, sizeof *st);
  long c[6];
  ida_counters(s, c);
  st->steps = c[0] + s->acc[0];
  st->residual_evals = c[1] + s->acc[1];
  st->jacobian_evals = c[2] + s->acc[2];
  st->newton_iters = c[3] + s->acc[3];
  st->newton_fails = c[4] + s->acc[4];
  st->error_test_fails = c[5] + s->acc[5];
  csub_klu_stats ks;
  csub_klu_get_stats(s->klu, &ks);
  st->klu_factor = ks.n_factor;
  st->klu_refactor = ks.n_refactor;
  st->rebases = s->rebases;
  st->ic_projection_iters = s->ic_iters;
  return CSUB_OK;
}
