/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Modal coordinates of a reduced system and IDA's error test without the stiff modes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>

#include "dyn/dyn_impl.h"
#include "dyn/modal.h"

static const csub_real two_pi = 6.283185307179586;

int csub_dyn_modal_filter(csub_dyn *d, csub_real f_cut_hz, int *n_stiff, csub_real *f_max_hz)
{
  if (n_stiff) *n_stiff = 0;
  if (f_max_hz) *f_max_hz = 0;
  if (d == NULL || d->kind->modal == NULL) return CSUB_EINVAL;
  csub_index n = d->n;
  csub_real *w2 = malloc((size_t)n * sizeof *w2);
  N_Vector atol = N_VNew_Serial(d->ny, d->sun);
  int rc = CSUB_ENOMEM;
  if (w2 == NULL || atol == NULL) goto fail;
  csub_real *a = N_VGetArrayPointer(atol);
  for (csub_index i = 0; i < d->ny; i++) a[i] = d->opts.atol;
  int ns = 0;
  if ((rc = d->kind->modal(d->ctx, d->sub, w2))) goto fail;
  for (csub_index i = 0; i < n; i++) {
    csub_real f = sqrt(fmax(w2[i], 0)) / two_pi;
    if (f_max_hz && f > *f_max_hz) *f_max_hz = f;
    if (f_cut_hz > 0 && f > f_cut_hz) {
      a[i] = a[n + i] = 1e20; /* weight 1/(rtol|y| + atol) ≈ 0: out of the error test */
      ns++;
    }
    csub_log(d->ctx, 2, "dyn: modal = %lld, f_hz = %.6g, error_test = %s", (long long)i, f,
             f_cut_hz > 0 && f > f_cut_hz ? "off" : "on");
  }
  if (ns > 0 && IDASVtolerances(d->ida, d->opts.rtol, atol) != IDA_SUCCESS) {
    rc = CSUB_ERROR(d->ctx, CSUB_ESOLVER, "dyn: IDASVtolerances failed");
    goto fail;
  }
  if (n_stiff) *n_stiff = ns;
  rc = CSUB_OK;
fail:
  free(w2);
  if (atol) N_VDestroy(atol);
  return rc;
}

int csub_dyn_modal_condense(csub_dyn *d, csub_real f_cut_hz, int *n_stiff, csub_real *f_max_hz)
{
  if (n_stiff) *n_stiff = 0;
  if (f_max_hz) *f_max_hz = 0;
  if (d == NULL || d->kind->modal == NULL || d->kind->quasistatic == NULL || d->initialized)
    return CSUB_EINVAL;
  csub_index n = d->n;
  csub_real *w2 = malloc((size_t)n * sizeof *w2);
  if (w2 == NULL) return CSUB_ENOMEM;
  int rc = d->kind->modal(d->ctx, d->sub, w2), ns = 0;
  if (rc == CSUB_OK && w2[0] < -1e-9 * fabs(w2[n - 1])) {
    /* an indefinite linear pencil: the reduced model is unstable at rest (e.g. TIED static
     * modes, whose stress parts are not the linear stresses of their displacements) */
    rc = CSUB_ERROR(d->ctx, CSUB_EINPUT,
                    "dyn: the reduced model is unstable at rest: its "
                    "linear pencil has the negative eigenvalue (%.4g Hz)^2 (TIED stresses of "
                    "static modes? use the CONDENSED form for dynamics)",
                    sqrt(-w2[0]) / two_pi);
  }
  for (csub_index i = 0; rc == CSUB_OK && i < n; i++) {
    csub_real f = sqrt(fmax(w2[i], 0)) / two_pi;
    w2[i] = f; /* kept: the step controller after a crossing (csub_dyn_modal_error_cut) */
    if (f_max_hz && f > *f_max_hz) *f_max_hz = f;
    int qs = f_cut_hz > 0 && f > f_cut_hz;
    if (qs) {
      rc = d->kind->quasistatic(d->sub, i);
      ns++;
    }
    csub_log(d->ctx, 2, "dyn: modal = %lld, f_hz = %.6g, %s", (long long)i, f,
             qs ? "quasi-static" : "dynamic");
  }
  free(d->modal_f);
  d->modal_f = w2;
  if (rc == CSUB_OK && ns > 0) rc = csub_dyn_relayout(d);
  if (rc == CSUB_OK && n_stiff) *n_stiff = ns;
  return rc;
}

int csub_dyn_modal_dynamic(csub_dyn *d, int *n_changed)
{
  if (n_changed) *n_changed = 0;
  if (d == NULL || d->kind->all_dynamic == NULL || !d->initialized) return CSUB_EINVAL;
  csub_index n = d->n, ny = d->ny;
  csub_real *buf = malloc(2 * (size_t)ny * sizeof *buf);
  if (buf == NULL) return CSUB_ENOMEM;
  csub_real *y = buf, *yp = buf + ny, t = d->t;
  memcpy(y, N_VGetArrayPointer(d->y), (size_t)ny * sizeof *y);
  memcpy(yp, N_VGetArrayPointer(d->yp), (size_t)ny * sizeof *yp);
  for (csub_index i = 0; i < n; i++) /* the rates of the quasi-static coordinates */
    if (d->alg[i]) y[n + i] = yp[i];
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  int k = d->kind->all_dynamic(d->sub), rc = CSUB_OK;
  if (k > 0) {
    d->initialized = 0;
    rc = csub_dyn_relayout(d);
    if (rc == CSUB_OK) rc = csub_dyn_init(d, t, y, y + n); /* IDACalcIC: the accelerations */
    if (rc == CSUB_OK) { /* keep the drive work, the dissipation and the counters */
      csub_real *yy = N_VGetArrayPointer(d->y);
      yy[2 * n] = y[2 * n];
      if (d->idiss >= 0) yy[d->idiss] = y[d->idiss];
      if (IDAReInit(d->ida, t, d->y, d->yp) != IDA_SUCCESS) rc = CSUB_ESOLVER;
      d->base = st; /* the new KLU object counts afresh on top of these */
    }
  }
  free(buf);
  if (rc == CSUB_OK && n_changed) *n_changed = k;
  return rc;
}

void csub_dyn_basis_coords(const csub_dyn *d, const csub_real *y, csub_real *q)
{
  if (d->kind->to_basis)
    d->kind->to_basis(d->sub, y, q);
  else
    memcpy(q, y, (size_t)d->n * sizeof *q);
}

csub_real csub_dyn_modal_auto_quasistatic(const csub_reduced *red)
{
  csub_real fmin = 0;
  for (int i = 0; i < csub_reduced_size(red); i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (mi && mi->kind == CSUB_MODE_NATURAL && mi->value > 0 && (fmin == 0 || mi->value < fmin))
      fmin = mi->value;
  }
  return 0.9 * fmin;
}

csub_real csub_dyn_modal_auto_cutoff(const csub_reduced *red)
{
  csub_real fmax_nat = 0;
  for (int i = 0; i < csub_reduced_size(red); i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (mi && mi->kind == CSUB_MODE_NATURAL && mi->value > fmax_nat) fmax_nat = mi->value;
  }
  return 1.5 * fmax_nat;
}

int csub_dyn_modal_error_cut(csub_dyn *d, csub_real f_cut_hz, int energy)
{
  /* before csub_dyn_init only: IDA's tolerances set after its initial set-up (IDACalcIC,
   * or a checkpoint's restored history) would lose the error weights' data pointer */
  if (d == NULL || d->modal_f == NULL || d->initialized || !(f_cut_hz >= 0)) return CSUB_EINVAL;
  d->error_cut_hz = f_cut_hz;
  d->energy_error = energy != 0;
  if (d->ida == NULL) return CSUB_OK; /* applied when IDA is set up */
  int n_out = 0;
  for (csub_index i = 0; i < d->n; i++) n_out += d->modal_f[i] > f_cut_hz;
  csub_log(d->ctx, 2,
           "dyn: error_test_cut_hz = %g, coordinates out of the error test = %d, norm = %s",
           f_cut_hz, n_out, energy ? "energy" : "coordinate");
  return csub_dyn_ida_tolerances(d);
}

int csub_dyn_tangent_root_hold(csub_dyn *d, int sign)
{
  if (d == NULL || (sign != 0 && sign != 1 && sign != -1)) return CSUB_EINVAL;
  d->root_tangent_hold = sign;
  return CSUB_OK;
}

int csub_dyn_modal_damp_above(csub_dyn *d, csub_real f_cut_hz, csub_real zeta, int *n_damped)
{
  if (n_damped) *n_damped = 0;
  if (d == NULL || d->kind->modal_damping == NULL || d->modal_f == NULL || d->initialized ||
      !(f_cut_hz > 0) || !(zeta > 0))
    return CSUB_EINVAL;
  int k = 0, rc = CSUB_OK;
  for (csub_index i = 0; i < d->n && rc == CSUB_OK; i++)
    if (d->modal_f[i] > f_cut_hz) {
      rc = d->kind->modal_damping(d->sub, i, 2 * zeta * two_pi * d->modal_f[i]);
      k++;
    }
  if (rc || k == 0) return rc;
  if (!d->damped) { /* the dissipated energy becomes a state: y[2n+1] */
    csub_index ny = 2 * d->n + 2;
    csub_real *dq = realloc(d->dq, (size_t)ny * sizeof *dq);
    if (dq) d->dq = dq;
    csub_real *F = dq ? realloc(d->F, (size_t)ny * sizeof *F) : NULL;
    if (F) d->F = F;
    if (!dq || !F) return CSUB_ENOMEM;
    d->damped = 1;
    d->idiss = 2 * d->n + 1;
    d->ny = ny;
  }
  rc = csub_dyn_relayout(d);
  if (rc == CSUB_OK && n_damped) *n_damped = k;
  return rc;
}
