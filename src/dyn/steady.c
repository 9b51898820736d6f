/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Relative equilibrium on a frame spinning at constant rate (Newton with KLU on the DAE Jacobian). */
#include <math.h>
#include <string.h>

#include "dyn/dyn_impl.h"

/* A motion frozen at the rate of time t0: ψ = ψ(t0), ψ' = ψ'(t0), ψ'' = 0. */
typedef struct frozen {
  csub_dyn_frame_motion inner;
  csub_real t0;
} frozen;

static int frozen_eval(void *user, csub_real t, csub_real out[3])
{
  (void)t;
  frozen *f = user;
  int rc = f->inner.eval ? f->inner.eval(f->inner.user, f->t0, out) : CSUB_OK;
  if (f->inner.eval == NULL) out[0] = out[1] = 0;
  out[2] = 0;
  return rc;
}

int csub_dyn_steady_state(csub_dyn *d, csub_real t, csub_real *q)
{
  if (d == NULL || q == NULL) return CSUB_EINVAL;
  frozen fz = {d->motion, t};
  csub_dyn_frame_motion saved = d->motion;
  d->motion.eval = frozen_eval;
  d->motion.user = &fz;
  csub_index n = d->n;
  csub_real *y = d->dq, *yp = NULL;
  /* y = [q, v = 0, w = 0]; y' = 0: F(t, y, 0) = 0 is the relative equilibrium */
  csub_real *F = d->F;
  memset(y, 0, (size_t)d->ny * sizeof *y);
  memcpy(y, q, (size_t)n * sizeof *q);
  N_Vector ypv = d->yp; /* scratch: zeros */
  yp = N_VGetArrayPointer(ypv);
  csub_klu *klu = NULL;
  int rc = CSUB_OK, converged = 0;
  for (int it = 0; it < 30 && rc == CSUB_OK; it++) {
    memset(yp, 0, (size_t)d->ny * sizeof *yp);
    rc = csub_dyn_residual(d, t, y, yp, F);
    if (rc) break;
    rc = csub_dyn_fill_jacobian(d, t, y, yp, 0.0);
    if (rc) break;
    d->J->values[d->diagW] = 1; /* w row: w' = 0 holds trivially */
    if (klu == NULL && (rc = csub_klu_create(d->ctx, d->J, &klu))) break;
    if ((rc = csub_klu_factor(klu, d->J))) break;
    for (csub_index i = 0; i < d->ny; i++) F[i] = -F[i];
    if ((rc = csub_klu_solve(klu, F, 1))) break;
    csub_real dmax = 0, qmax = 0;
    for (csub_index i = 0; i < d->ny; i++) {
      y[i] += F[i];
      if (i < n) {
        dmax = fmax(dmax, fabs(F[i]));
        qmax = fmax(qmax, fabs(y[i]));
      }
    }
    csub_log(d->ctx, 2, "dyn: steady_iter = %d, dq_max = %.3e", it, dmax);
    if (dmax <= 1e-12 * (1 + qmax)) {
      converged = 1;
      break;
    }
  }
  csub_klu_free(&klu);
  memset(yp, 0, (size_t)d->ny * sizeof *yp);
  d->motion = saved;
  if (rc) return rc;
  if (!converged)
    return CSUB_ERROR(d->ctx, CSUB_ECONV, "dyn: steady state: no convergence in 30 iterations");
  memcpy(q, y, (size_t)n * sizeof *q);
  return CSUB_OK;
}
