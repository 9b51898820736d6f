/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Natural frequencies of a reduced substructure: the dense generalized eigenproblem
 * Ā_lin x = ω² M̄ x (seed Eqs. 21, 23 linearized about q = 0) with the frame
 * columns held (frame clamped), by LAPACK dsygv. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reduce/reduce_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int csub_reduced_modes(csub_context *ctx, const csub_reduced *red, int n_modes, csub_real *freq_hz,
                       csub_real *vectors)
{
  if (!red || !freq_hz) return CSUB_ERROR(ctx, CSUB_EINVAL, "reduce: NULL argument");
  const int n = red->n, nf = red->n_frame, m = n - nf;
  if (n_modes < 1 || n_modes > m)
    return CSUB_ERROR(ctx, CSUB_EINPUT,
                      "reduce: %d modes requested, the reduced model has %d "
                      "coordinates besides the frame",
                      n_modes, m);
  csub_real *K = malloc((size_t)m * m * sizeof *K), *M = malloc((size_t)m * m * sizeof *M);
  csub_real *w = malloc((size_t)m * sizeof *w);
  int rc = CSUB_ENOMEM;
  if (!K || !M || !w) goto done;
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) {
      K[i + (size_t)m * j] = red->alin[(nf + i) + (size_t)n * (nf + j)];
      M[i + (size_t)m * j] = red->mass[(nf + i) + (size_t)n * (nf + j)];
    }
  lapack_int info = LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, vectors ? 'V' : 'N', 'U', m, K, m, M, m, w);
  if (info != 0) {
    rc = CSUB_ERROR(ctx, CSUB_ESINGULAR,
                    "reduce: reduced eigenproblem failed (dsygv info %d: "
                    "%s)",
                    (int)info, info > m ? "reduced mass not positive definite" : "no convergence");
    goto done;
  }
  for (int k = 0; k < n_modes; k++)
    freq_hz[k] = (w[k] >= 0 ? 1 : -1) * sqrt(fabs(w[k])) / (2 * M_PI);
  if (vectors)
    for (int k = 0; k < n_modes; k++) {
      csub_real *v = vectors + (size_t)n * k;
      memset(v, 0, (size_t)nf * sizeof *v);
      memcpy(v + nf, K + (size_t)m * k, (size_t)m * sizeof *v);
    }
  rc = CSUB_OK;
done:
  if (rc == CSUB_ENOMEM) CSUB_ERROR(ctx, rc, "reduce: eigenproblem workspace");
  free(K), free(M), free(w);
  return rc;
}
