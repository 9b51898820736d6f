/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Corrector: KINSOL Newton on [f(z) − λp ; aᵀy − c] = 0 with our bordered solver
 * (path_linear.c) as a custom SUNLinearSolver. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "path/path_internal.h"
#include "la/sunls_custom.h"

/* ---------------------------------------------- custom SUNLinearSolver
 * Why our own and not SUNLinSol_KLU: the path's solver is csub_factor (KLU on B, or
 * MUMPS' LDLᵀ of K with the border eliminated), and the tangent of the converged point
 * reuses the same symbolic analysis; SUNMatrix and csub_sparse share the CSC layout, so
 * setup only wraps the SUNMatrix arrays in a csub_sparse view. kin_jacobian has put K's
 * values into P->K just before. */

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
  csub_path *P = S->content;
  long nni = 0;
  KINGetNumNonlinSolvIters(P->kin, &nni);
  /* KINSOL's refresh after PATH_MSBSET iterations without one (see path_correct) */
  P->kin_forced = nni - P->kin_setup_nni >= PATH_MSBSET ? nni : -1;
  P->kin_setup_nni = nni;
  csub_sparse view = {.nrows = SUNSparseMatrix_Rows(A),
                      .ncols = SUNSparseMatrix_Columns(A),
                      .nnz = P->B->nnz,
                      .colptr = SUNSparseMatrix_IndexPointers(A),
                      .rowind = SUNSparseMatrix_IndexValues(A),
                      .values = SUNSparseMatrix_Data(A)};
  int rc = path_linear_factor(P, &view, P->a);
  if (rc == CSUB_ESINGULAR) return SUNLS_PACKAGE_FAIL_REC; /* KINSOL gives up: step is cut */
  return rc ? SUNLS_PACKAGE_FAIL_UNREC : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol)
{
  (void)A;
  (void)tol;
  csub_path *P = S->content;
  memcpy(N_VGetArrayPointer(x), N_VGetArrayPointer(b), (size_t)P->N * sizeof(csub_real));
  return path_linear_solve(P, N_VGetArrayPointer(x)) ? SUNLS_PACKAGE_FAIL_UNREC : SUNLS_SUCCESS;
}

static SUNLinearSolver ls_create(csub_path *P)
{
  return csub_sunls_new(P->sun, ls_setup, ls_solve, NULL, P);
}

/* ---------------------------------------------------------- callbacks */

static int cb_code(csub_path *P, int rc)
{
  P->last_cb_rc = rc;
  return rc == CSUB_ERECOVERABLE ? 1 : -1; /* SUNDIALS: > 0 recoverable, < 0 fatal */
}

/* F(y) = [f(z) − λp ; aᵀy − c] (seed Fig. 2 paths: R(z, λ) plus the step constraint). */
static int kin_residual(N_Vector u, N_Vector F, void *data)
{
  csub_path *P = data;
  const csub_real *y = N_VGetArrayPointer(u);
  csub_real *r = N_VGetArrayPointer(F);
  const csub_index n = P->n;
  int rc = P->force(P->user, y, r);
  if (rc) return cb_code(P, rc);
  const csub_real lam = y[n];
  csub_real c = -P->c;
  for (csub_index i = 0; i < n; i++) {
    r[i] -= lam * P->p[i];
    c += P->a[i] * y[i];
    if (!isfinite(r[i])) return cb_code(P, CSUB_ERECOVERABLE);
  }
  r[n] = c + P->a[n] * lam;
  return 0;
}

static int kin_jacobian(N_Vector u, N_Vector fu, SUNMatrix J, void *data, N_Vector t1, N_Vector t2)
{
  (void)fu;
  (void)t1;
  (void)t2;
  csub_path *P = data;
  P->reuse_ok = 0; /* a refresh at an iterate: the next corrector starts afresh */
  int rc = path_eval_tangent(P, N_VGetArrayPointer(u));
  if (rc) return cb_code(P, rc);
  /* KINSOL calls SUNMatZero(J) before this callback, and SUNMatZero_Sparse zeroes the
   * index arrays too (measured with SUNDIALS 6.4): restore the pattern every time */
  memcpy(SUNSparseMatrix_IndexPointers(J), P->B->colptr, ((size_t)P->N + 1) * sizeof *P->B->colptr);
  memcpy(SUNSparseMatrix_IndexValues(J), P->B->rowind, (size_t)P->B->nnz * sizeof *P->B->rowind);
  path_fill_bordered(P, SUNSparseMatrix_Data(J), P->a);
  return 0;
}

static void kin_error(int code, const char *module, const char *function, char *msg, void *data)
{
  csub_path *P = data;
  snprintf(P->kin_msg, sizeof P->kin_msg, "%s %s (%d): %s", module, function, code, msg);
}

/* KINSOL's memory with the corrector's settings (vectors, J and LS are the path's). */
static int kin_create(csub_path *P)
{
  P->kin = KINCreate(P->sun);
  if (!P->kin) return CSUB_ENOMEM;
  if (KINInit(P->kin, kin_residual, P->u) || KINSetUserData(P->kin, P) ||
      KINSetErrHandlerFn(P->kin, kin_error, P) || KINSetLinearSolver(P->kin, P->LS, P->J) ||
      KINSetJacFn(P->kin, kin_jacobian) ||
      KINSetMaxSetupCalls(P->kin, P->modified ? PATH_MSBSET : 1) ||
      KINSetMaxSubSetupCalls(P->kin, P->modified ? 2 : 5) || KINSetScaledStepTol(P->kin, 1e-15))
    return CSUB_ERROR(P->ctx, CSUB_ESOLVER, "path: KINSOL set-up failed: %s", P->kin_msg);
  return CSUB_OK;
}

int path_kinsol_setup(csub_path *P)
{
  const sunindextype N = (sunindextype)P->N;
  if (SUNContext_Create(NULL, &P->sun)) return CSUB_ENOMEM;
  P->u = N_VNew_Serial(N, P->sun);
  P->us = N_VNew_Serial(N, P->sun);
  P->fs = N_VNew_Serial(N, P->sun);
  P->J = SUNSparseMatrix(N, N, (sunindextype)P->B->nnz, CSC_MAT, P->sun);
  if (!P->u || !P->us || !P->fs || !P->J) return CSUB_ENOMEM;
  memcpy(SUNSparseMatrix_IndexPointers(P->J), P->B->colptr,
         ((size_t)P->N + 1) * sizeof *P->B->colptr);
  memcpy(SUNSparseMatrix_IndexValues(P->J), P->B->rowind, (size_t)P->B->nnz * sizeof *P->B->rowind);
  P->LS = ls_create(P);
  if (!P->LS) return CSUB_ENOMEM;
  N_VConst(1.0, P->us);
  N_VConst(1.0, P->fs);
  return kin_create(P);
}

void path_kinsol_free(csub_path *P)
{
  if (P->kin) KINFree(&P->kin);
  if (P->LS) SUNLinSolFree(P->LS);
  if (P->J) SUNMatDestroy(P->J);
  if (P->u) N_VDestroy(P->u);
  if (P->us) N_VDestroy(P->us);
  if (P->fs) N_VDestroy(P->fs);
  if (P->sun) SUNContext_Free(&P->sun);
  P->kin = NULL;
  P->LS = NULL;
  P->J = NULL;
  P->u = P->us = P->fs = NULL;
}

/* Residual scaling: force rows by the energy-consistent 1/(d_i r0) of the start
 * tangent times 1/Λ (the load level), the constraint row by 1/|its increment|, so
 * ftol is a relative tolerance on both (docs/path.md).
 * The constraint's increment is floored at its round-off over ftol: aᵀy − c can only be
 * met to about eps·(Σ|a_i y_i| + |c|) (y is stored absolutely), so for a step h below
 * about eps |y| / ftol a tolerance ftol·h is unreachable and Newton wanders at the
 * round-off until max_iters. Measured on the tied 20 x 40 tube (test_reduce_path heavy):
 * near its sharp fold at 246.356 N the steps reach 1e-9 and the residual norm stalled at
 * 4e-18 / h (4e-10 ... 7e-9 for h = 8e-9 ... 6e-10 > ftol 1e-10): the path stopped
 * below ds_min just before the limit point. With the floor the step length is enforced as
 * well as it can be represented (a relative error eps |y| / h of a step, harmless). */
static void set_scales(csub_path *P, const csub_real *y, csub_real cref)
{
  const csub_index n = P->n;
  csub_real *fs = N_VGetArrayPointer(P->fs), *us = N_VGetArrayPointer(P->us);
  const csub_real Lam = fmax(fabs(y[n]), P->lam_scale);
  csub_real zmax = 0;
  for (csub_index i = 0; i < n; i++) zmax = fmax(zmax, fabs(y[i]));
  for (csub_index i = 0; i < n; i++) {
    fs[i] = P->fscale_base[i] / Lam;
    us[i] = 1.0 / (zmax > 0 ? zmax : 1.0);
  }
  csub_real ay = fabs(P->c);
  for (csub_index i = 0; i < P->N; i++) ay += fabs(P->a[i] * y[i]);
  cref = fmax(fabs(cref), 4 * DBL_EPSILON * ay / P->opt.ftol);
  fs[n] = 1.0 / (cref > 0 ? cref : 1.0);
  us[n] = 1.0 / Lam;
}

int path_correct(csub_path *P, csub_real *y, csub_real cref, int *iters)
{
  *iters = 0;
  memcpy(N_VGetArrayPointer(P->u), y, (size_t)P->N * sizeof *y);
  set_scales(P, y, cref);
  /* modified Newton: start from the factorization of K held (the last point's tangent, or
   * the last refresh), bordered by this corrector's constraint row; KINSOL refreshes it at
   * the iterate when its residual monitoring says so */
  const int reuse = P->modified && P->corr_from && P->reuse_ok &&
                    memcmp(P->held_y, P->corr_from, (size_t)P->N * sizeof *y) == 0 &&
                    path_linear_reborder(P, P->a) == CSUB_OK;
  KINSetNoInitSetup(P->kin, reuse);
  if (P->modified)
    csub_log(P->ctx, 3, "path: corrector start = %s (held %d, same point %d, gen %ld/%ld)",
             reuse ? "held K" : "fresh", P->reuse_ok,
             P->corr_from ? memcmp(P->held_y, P->corr_from, (size_t)P->N * sizeof *y) == 0 : -1,
             P->lin_gen, P->K_gen);
  KINSetNumMaxIters(P->kin, P->modified ? 2 * P->opt.max_iters : P->opt.max_iters);
  KINSetFuncNormTol(P->kin, P->opt.ftol);
  P->last_cb_rc = 0;
  P->kin_msg[0] = 0;
  /* ω of the residual monitoring from this corrector's own residuals: KINSOL computes
   * it at the first monitoring of a KINSol call when its stored ω is 0, stores it, and
   * so keeps the first corrector's ω for the whole path (SUNDIALS 6.4 kinsol.c:
   * eval_omega = (omega == 0) at each KINSol). That value was state outside the
   * checkpoint: a path resumed after point 5 of the 8×10 tube refreshed K elsewhere and
   * took other steps from point 11 on. 0 restores the documented default at each call. */
  KINSetResMonConstValue(P->kin, 0.0);
  P->kin_setup_nni = 0;
  P->kin_forced = -1;
  int flag = KINSol(P->kin, P->u, P->opt.line_search ? KIN_LINESEARCH : KIN_NONE, P->us, P->fs);
  long it = 0;
  csub_real fnorm = 0;
  KINGetNumNonlinSolvIters(P->kin, &it);
  KINGetFuncNorm(P->kin, &fnorm);
  /* The second piece of state KINSOL carries from one KINSol call into the next: a
   * refresh forced by the PATH_MSBSET rule sets its flag update_fnorm_sub, which only the
   * residual monitoring of a later iteration clears; a call that ends in that very
   * iteration (it converged there) hands the flag to the next corrector, whose first
   * monitoring then compares with another residual than a fresh KINSOL's would (as on
   * resume). No option resets it, so the memory is made afresh in that case (rare: a
   * corrector of 10 or more iterations that converged right after the refresh). */
  if (P->modified && P->kin_forced == it) {
    KINFree(&P->kin);
    int rc = kin_create(P);
    if (rc) return rc;
  }
  *iters = (int)it;
  P->res.newton_iters += it;
  P->res.corrector_calls++;
  const int ok = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK ||
                 (flag == KIN_STEP_LT_STPTOL && fnorm <= 1e3 * P->opt.ftol);
  if (ok) {
    memcpy(y, N_VGetArrayPointer(P->u), (size_t)P->N * sizeof *y);
    return CSUB_OK;
  }
  if (P->last_cb_rc && P->last_cb_rc != CSUB_ERECOVERABLE)
    return CSUB_ERROR(P->ctx, P->last_cb_rc,
                      "path: model callback failed (status %d) at "
                      "lambda = %.6g",
                      P->last_cb_rc, y[P->n]);
  csub_log(P->ctx, 2,
           "path: corrector = failed, kinsol_flag = %d, iters = %ld, fnorm = %.3e, "
           "msg = %s; %s",
           flag, it, fnorm, P->kin_msg, csub_context_last_error(P->ctx));
  return CSUB_ECONV;
}
