/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The csub_sparse layout is SUNDIALS' CSC_MAT: a memcpy into a SUNSparseMatrix
 * gives the same operator (SUNMatMatvec) and SUNLinSol_KLU solves it. */
#include <math.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "corosub/sparse.h"
#include "testlib.h"

int main(void)
{
  _Static_assert(sizeof(sunindextype) == sizeof(csub_index), "64-bit sunindextype expected");
  const int n = 30;
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  CHECK_OK(csub_sparse_pattern_create(NULL, n, n, &p));
  for (int e = 0; e + 2 < n; ++e) { /* 3-node elements: pentadiagonal-ish pattern */
    csub_index d[3] = {e, e + 1, e + 2};
    CHECK_OK(csub_sparse_pattern_add_block(p, 3, d));
  }
  CHECK_OK(csub_sparse_pattern_finalize(p, &A));
  const double ke[9] = {2, -1, 0.3, -1, 2, -1, 0.1, -1, 2}; /* nonsymmetric block */
  for (int e = 0; e + 2 < n; ++e) {
    csub_index d[3] = {e, e + 1, e + 2};
    CHECK_OK(csub_sparse_add_block(A, 3, d, ke, 1.0 + 0.01 * e));
  }
  SUNContext sctx = NULL;
  CHECK(SUNContext_Create(NULL, &sctx) == 0);
  SUNMatrix S = SUNSparseMatrix(n, n, A->nnz, CSC_MAT, sctx);
  memcpy(SUNSparseMatrix_IndexPointers(S), A->colptr, sizeof(csub_index) * (n + 1));
  memcpy(SUNSparseMatrix_IndexValues(S), A->rowind, sizeof(csub_index) * A->nnz);
  memcpy(SUNSparseMatrix_Data(S), A->values, sizeof(double) * A->nnz);
  N_Vector x = N_VNew_Serial(n, sctx), y = N_VNew_Serial(n, sctx), b = N_VNew_Serial(n, sctx);
  double *xd = N_VGetArrayPointer(x), yc[30];
  for (int i = 0; i < n; ++i) xd[i] = cos(0.3 * i);
  CHECK(SUNMatMatvec(S, x, y) == 0);
  csub_sparse_matvec(A, xd, yc);
  for (int i = 0; i < n; ++i) CHECK_CLOSE(N_VGetArrayPointer(y)[i], yc[i], 1e-15, 1e-15);
  /* SUNDIALS' own KLU solver recovers x from b = A x */
  SUNLinearSolver LS = SUNLinSol_KLU(b, S, sctx);
  CHECK(LS != NULL);
  CHECK(SUNLinSolSetup(LS, S) == 0);
  N_VScale(1.0, y, b);
  N_Vector sol = N_VClone(x);
  CHECK(SUNLinSolSolve(LS, S, sol, b, 0.0) == 0);
  for (int i = 0; i < n; ++i) CHECK_CLOSE(N_VGetArrayPointer(sol)[i], xd[i], 1e-12, 1e-12);
  SUNLinSolFree(LS);
  N_VDestroy(sol);
  N_VDestroy(x);
  N_VDestroy(y);
  N_VDestroy(b);
  SUNMatDestroy(S);
  SUNContext_Free(&sctx);
  csub_sparse_free(&A);
  csub_sparse_pattern_free(&p);
  return csub_test_summary("test_sundials_layout");
}
