/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Statics: linear A_lin z = λp (KLU) and nonlinear f_int(z) = λp(z) (KINSOL + KLU) in load steps. */
#include <kinsol/kinsol.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "fe/lu.h"

int csub_fe_solve_linear(csub_fe_model *m, csub_real lambda, csub_real *z)
{
  if (!m || !z) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  fe_lu *lu = NULL;
  int rc = fe_lu_create(m, &lu);
  if (rc) return rc;
  if ((rc = fe_lu_factor(lu, m->Alin)) == CSUB_OK) {
    for (csub_index i = 0; i < m->n; i++) z[i] = lambda * m->p[i];
    rc = fe_lu_solve(lu, z, 1);
  }
  fe_lu_free(&lu);
  return rc;
}

/* ------------------------------------------------------------ KINSOL */

typedef struct fe_kin {
  csub_fe_model *m;
  csub_real lambda;
  int last_rc;   /* our status of the last callback failure */
  char msg[512]; /* KINSOL's last message */
} fe_kin;

/* SUNDIALS contract: 0 ok, > 0 recoverable (KINSOL backtracks), < 0 fatal. */
static int kin_residual(N_Vector u, N_Vector F, void *data)
{
  fe_kin *k = data;
  const csub_real *zu = N_VGetArrayPointer(u);
  csub_real *f = N_VGetArrayPointer(F);
  int rc = csub_fe_internal_force(k->m, zu, f);
  if (rc) {
    k->last_rc = rc;
    return rc == CSUB_ERECOVERABLE ? 1 : -1;
  }
  for (csub_index i = 0; i < k->m->n; i++) f[i] -= k->lambda * k->m->p[i];
  if (k->m->fpress) { /* follower pressure: − λ (f_p(z) − f_p(0)), f_p(0) being in p */
    fe_follower_force_add(k->m, zu, -k->lambda, f);
    fe_follower_force_add(k->m, NULL, k->lambda, f);
  }
  return 0;
}

static int kin_jacobian(N_Vector u, N_Vector fu, SUNMatrix J, void *data, N_Vector t1, N_Vector t2)
{
  (void)fu;
  (void)t1;
  (void)t2;
  fe_kin *k = data;
  /* KINSOL zeroes the whole matrix (SUNMatZero clears the index arrays as well), so
   * the pattern is copied back each time before the values */
  memcpy(SUNSparseMatrix_IndexPointers(J), k->m->colptr,
         ((size_t)k->m->n + 1) * sizeof *k->m->colptr);
  memcpy(SUNSparseMatrix_IndexValues(J), k->m->rowind, (size_t)k->m->nnz * sizeof *k->m->rowind);
  int rc = csub_fe_tangent_values(k->m, N_VGetArrayPointer(u), SUNSparseMatrix_Data(J));
  if (rc) {
    k->last_rc = rc;
    return rc == CSUB_ERECOVERABLE ? 1 : -1;
  }
  /* load stiffness of follower pressure (non-symmetric; KLU does not mind) */
  fe_load_stiffness_add(k->m, N_VGetArrayPointer(u), -k->lambda, SUNSparseMatrix_Data(J));
  return 0;
}

static void kin_error(int code, const char *module, const char *function, char *msg, void *data)
{
  fe_kin *k = data;
  snprintf(k->msg, sizeof k->msg, "%s %s (%d): %s", module, function, code, msg);
}

/* Energy-consistent scaling: row i scaled by 1/sqrt|A_ii| makes force rows and
 * compatibility (stress) rows both sqrt(J); normalised by the load's own size. */
static void make_scales(const csub_fe_model *m, csub_real lambda, csub_real *fs, csub_real *us)
{
  csub_real r0 = 0;
  for (csub_index c = 0; c < m->n; c++) {
    csub_real d = 0;
    for (csub_index q = m->colptr[c]; q < m->colptr[c + 1]; q++)
      if (m->rowind[q] == c) d = fabs(m->Alin[q]);
    if (!(d > 0)) d = 1;
    us[c] = sqrt(d);
    csub_real r = fabs(lambda * m->p[c]) / us[c];
    if (r > r0) r0 = r;
  }
  if (!(r0 > 0)) r0 = 1;
  for (csub_index c = 0; c < m->n; c++) {
    fs[c] = 1.0 / (us[c] * r0);
    us[c] = us[c] / r0;
  }
}

int csub_fe_solve_static(csub_fe_model *m, csub_real lambda, const csub_fe_static_options *o,
                         csub_real *z, csub_fe_static_stats *stats)
{
  if (!m || !z) return CSUB_EINVAL;
  if (!m->finalized) return CSUB_ERROR(m->ctx, CSUB_EINVAL, "fe: model not finalized");
  csub_fe_static_options opt = {0};
  if (o) opt = *o;
  if (opt.n_steps <= 0) opt.n_steps = 10;
  if (opt.max_iters <= 0) opt.max_iters = 50;
  if (!(opt.ftol > 0)) opt.ftol = 1e-9;
  if (opt.max_halvings <= 0) opt.max_halvings = 6;
  csub_fe_static_stats st = {0};

  const sunindextype n = (sunindextype)m->n;
  int rc = CSUB_OK;
  SUNContext sun = NULL;
  N_Vector u = NULL, fs = NULL, us = NULL;
  SUNMatrix J = NULL;
  SUNLinearSolver LS = NULL;
  void *kin = NULL;
  csub_real *zsave = malloc((size_t)m->n * sizeof *zsave);
  fe_kin k = {.m = m};
  if (!zsave || SUNContext_Create(NULL, &sun)) goto nomem;
  u = N_VNew_Serial(n, sun);
  fs = N_VNew_Serial(n, sun);
  us = N_VNew_Serial(n, sun);
  J = SUNSparseMatrix(n, n, (sunindextype)m->nnz, CSC_MAT, sun);
  if (!u || !fs || !us || !J) goto nomem;
  memcpy(SUNSparseMatrix_IndexPointers(J), m->colptr, ((size_t)m->n + 1) * sizeof *m->colptr);
  memcpy(SUNSparseMatrix_IndexValues(J), m->rowind, (size_t)m->nnz * sizeof *m->rowind);
  memcpy(N_VGetArrayPointer(u), z, (size_t)m->n * sizeof *z);
  LS = SUNLinSol_KLU(u, J, sun);
  kin = KINCreate(sun);
  if (!LS || !kin) goto nomem;
  if (KINInit(kin, kin_residual, u) || KINSetUserData(kin, &k) || KINSetLinearSolver(kin, LS, J) ||
      KINSetJacFn(kin, kin_jacobian) || KINSetErrHandlerFn(kin, kin_error, &k) ||
      KINSetMaxSetupCalls(kin, 1) || KINSetNumMaxIters(kin, opt.max_iters) ||
      KINSetFuncNormTol(kin, opt.ftol) || KINSetScaledStepTol(kin, 1e-14) ||
      KINSetMaxNewtonStep(kin, 1e30)) {
    rc = CSUB_ERROR(m->ctx, CSUB_ESOLVER, "fe: KINSOL set-up failed: %s", k.msg);
    goto done;
  }
  make_scales(m, lambda, N_VGetArrayPointer(fs), N_VGetArrayPointer(us));

  const csub_real dl0 = lambda / opt.n_steps;
  csub_real lam = 0, dl = dl0;
  int halvings = 0, step = 0;
  while (fabs(lam) < fabs(lambda) * (1 - 1e-12)) {
    if (fabs(lam + dl) > fabs(lambda)) dl = lambda - lam;
    k.lambda = lam + dl;
    k.msg[0] = 0;
    k.last_rc = 0;
    memcpy(zsave, N_VGetArrayPointer(u), (size_t)m->n * sizeof *zsave);
    int flag = KINSol(kin, u, opt.line_search ? KIN_LINESEARCH : KIN_NONE, us, fs);
    long it = 0, nf = 0;
    csub_real fnorm = 0;
    KINGetNumNonlinSolvIters(kin, &it);
    KINGetNumFuncEvals(kin, &nf);
    KINGetFuncNorm(kin, &fnorm);
    st.newton_iters += it;
    st.residual_evals += nf;
    st.fnorm = fnorm;
    st.kinsol_flag = flag;
    step++;
    int ok = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK ||
             (flag == KIN_STEP_LT_STPTOL && fnorm <= 1e3 * opt.ftol);
    if (ok) {
      lam = k.lambda;
      st.steps = step;
      st.lambda = lam;
      halvings = 0;
      csub_log(m->ctx, 2, "fe_static: step = %d, lambda = %.6g, iters = %ld, fnorm = %.3e", step,
               lam, it, fnorm);
      if (fabs(dl) < fabs(dl0)) dl *= 2; /* grow back after a successful cut */
      continue;
    }
    memcpy(N_VGetArrayPointer(u), zsave, (size_t)m->n * sizeof *zsave);
    if (++halvings > opt.max_halvings) {
      char *name = KINGetReturnFlagName(flag); /* malloc'ed by KINSOL */
      rc = CSUB_ERROR(m->ctx, CSUB_ECONV,
                      "fe: static solve failed at load step %d (lambda %.6g -> %.6g of %.6g) "
                      "after %d halvings: scaled residual norm %.3e, callback status %d, "
                      "KINSOL %s%s%s",
                      step, lam, k.lambda, lambda, opt.max_halvings, fnorm, k.last_rc,
                      name ? name : "?", k.msg[0] ? ": " : "", k.msg);
      free(name);
      goto done;
    }
    dl *= 0.5;
  }
  goto done;
nomem:
  rc = CSUB_ERROR(m->ctx, CSUB_ENOMEM, "fe: KINSOL workspace for %lld unknowns", (long long)m->n);
done:
  if (u) memcpy(z, N_VGetArrayPointer(u), (size_t)m->n * sizeof *z);
  if (stats) *stats = st;
  if (kin) KINFree(&kin);
  if (LS) SUNLinSolFree(LS);
  if (J) SUNMatDestroy(J);
  if (u) N_VDestroy(u);
  if (fs) N_VDestroy(fs);
  if (us) N_VDestroy(us);
  if (sun) SUNContext_Free(&sun);
  free(zsave);
  return rc;
}
