/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared pieces of the ARPACK drivers: info-code texts, restriction to free dofs. */
#include <stdlib.h>
#include <string.h>

#include "la/eigen_impl.h"

const char *csub_arpack_info_text(int info, int nonsym, int eupd)
{
  switch (info) {
  case 0:
    return "normal exit";
  case 1:
    return eupd ? "the Schur form could not be reordered (LAPACK dtrsen)"
                : "maximum number of iterations reached (raise ncv or check the shift)";
  case 3:
    return "no shifts could be applied during an implicit restart (increase ncv)";
  case -1:
    return "n must be positive";
  case -2:
    return "nev must be positive";
  case -3:
    return nonsym ? "ncv must satisfy nev + 2 <= ncv <= n" : "ncv must satisfy nev < ncv <= n";
  case -4:
    return "the maximum number of iterations must be positive";
  case -5:
    return "invalid 'which'";
  case -6:
    return "bmat must be 'I' or 'G'";
  case -7:
    return "workl too small";
  case -8:
    return nonsym ? "error in the LAPACK Schur/eigenvalue computation (dlahqr)"
                  : "error in the tridiagonal eigenvalue computation (dsteqr)";
  case -9:
    return eupd ? "error in the LAPACK eigenvector computation (dtrevc)"
                : "starting vector is zero";
  case -10:
    return "invalid mode (iparam[6])";
  case -11:
    return "mode and bmat are incompatible";
  case -12:
    return "iparam[0] must be 0 or 1";
  case -13:
    return "nev and which = 'BE' are incompatible";
  case -14:
    return "no eigenvalue was computed to sufficient accuracy";
  case -15:
    return nonsym ? "dneupd found a different number of converged Ritz values than dnaupd"
                  : "howmny must be 'A' or 'S'";
  case -16:
    return "howmny = 'S' not implemented";
  case -17:
    return "dseupd found a different number of converged Ritz values than dsaupd";
  case -9999:
    return "could not build a Lanczos/Arnoldi factorization (invariant subspace "
           "smaller than ncv: too few dofs with mass, or nev too large)";
  default:
    return "unknown ARPACK info code";
  }
}

csub_index csub_eigen_count_free(csub_index n, const csub_index *mask)
{
  if (mask == NULL) return n;
  csub_index m = 0;
  for (csub_index i = 0; i < n; ++i) m += mask[i] != 0;
  return m;
}

int csub_eigen_restrict(csub_context *ctx, const csub_sparse *A, const csub_index *mask,
                        csub_sparse **out)
{
  if (mask) return csub_sparse_submatrix(ctx, A, mask, out);
  int st = csub_sparse_create_like(ctx, A, out);
  if (st == CSUB_OK && A->nnz)
    memcpy((*out)->values, A->values, (size_t)A->nnz * sizeof *A->values);
  return st;
}

void csub_eigen_scatter(csub_index n, const csub_index *mask, const double *xr, double *x)
{
  csub_index k = 0;
  for (csub_index i = 0; i < n; ++i) x[i] = (mask == NULL || mask[i]) ? xr[k++] : 0.0;
}

int csub_eigen_factor_create(csub_context *ctx, csub_factor_backend backend, const csub_sparse *A,
                             csub_factor **out)
{
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = backend;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  return csub_factor_create(ctx, A, &o, out);
}
