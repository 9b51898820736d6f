/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stiffness-proportional damping of a full system switched during a run (modal.h
 * csub_dyn_damping_beta_set): the post-critical step controller of full models
 * (docs/dynamics.md §4h); and the restart at a given state that it and a fixed-step
 * integrator switching the same controller (study/accuracy_controller.c) share. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "dyn/dyn_impl.h"
#include "dyn/modal.h"

int csub_dyn_restart(csub_dyn *d, csub_real t, const csub_real *y_in, const csub_real *yp_in)
{
  if (d == NULL || y_in == NULL) return CSUB_EINVAL;
  /* the velocities are continuous, the accelerations and stresses are not (a damping
   * force β K_lin u̇ appears at once): consistent ones at the same state (IDACalcIC), the
   * drive work, the dissipated energy and the counters kept */
  csub_index n = d->n, ny = d->ny;
  csub_real *y = malloc(2 * (size_t)ny * sizeof *y);
  if (y == NULL) return CSUB_ENOMEM;
  csub_real *yp = y + ny;
  memcpy(y, y_in, (size_t)ny * sizeof *y); /* y_in, yp_in may be IDA's own vectors */
  if (yp_in) memcpy(yp, yp_in, (size_t)ny * sizeof *yp);
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  int rc = csub_dyn_init(d, t, y, y + n);
  if (rc == CSUB_OK) {
    csub_real *yy = N_VGetArrayPointer(d->y);
    yy[2 * n] = y[2 * n];
    if (d->idiss >= 0) yy[d->idiss] = y[d->idiss];
    /* IDACalcIC leaves the rates of algebraic coordinates (quasi-static modal ones) as it
     * found them; csub_dyn_modal_dynamic turns them into velocities, so take the caller's */
    csub_real *yyp = N_VGetArrayPointer(d->yp);
    for (csub_index i = 0; yp_in && i < n; i++)
      if (d->alg[i]) yyp[i] = yp[i];
    if (IDAReInit(d->ida, t, d->y, d->yp) != IDA_SUCCESS) rc = CSUB_ESOLVER;
    d->base = st;
  }
  free(y);
  return rc;
}

int csub_dyn_damping_beta_set(csub_dyn *d, csub_real beta)
{
  if (d == NULL || !d->opts.damping_beta_switch || !(beta >= 0 && isfinite(beta)) ||
      d->kind->set_damping == NULL)
    return CSUB_EINVAL;
  int rc = d->kind->set_damping(d->sub, d->opts.damping_alpha, beta);
  if (rc || !d->initialized) return rc;
  return csub_dyn_restart(d, d->t, N_VGetArrayPointer(d->y), NULL);
}
