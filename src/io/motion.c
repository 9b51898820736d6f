/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Evaluates prescribed rotation laws: seed Eq. (25), the spin-up law, tables. */
#include <math.h>

#include "corosub/model.h"

/*
 * Exact double integration of a continuous piecewise-linear acceleration
 * given at knots (t[i], a[i]); held constant after the last knot, zero before
 * the first, with psi = psi' = 0 at t[0].
 */
static void integrate_pwl(const csub_real *t, const csub_real *a, int n, csub_real s, csub_real x,
                          csub_real *psi, csub_real *rate, csub_real *acc)
{
  csub_real p = 0, w = 0;
  if (x < t[0]) {
    *psi = *rate = *acc = 0;
    return;
  }
  for (int i = 0; i + 1 < n; i++) {
    csub_real a0 = s * a[i], k = s * (a[i + 1] - a[i]) / (t[i + 1] - t[i]);
    csub_real tau = x < t[i + 1] ? x - t[i] : t[i + 1] - t[i];
    csub_real pn = p + w * tau + a0 * tau * tau / 2 + k * tau * tau * tau / 6;
    csub_real wn = w + a0 * tau + k * tau * tau / 2;
    if (x < t[i + 1]) {
      *psi = pn;
      *rate = wn;
      *acc = a0 + k * tau;
      return;
    }
    p = pn;
    w = wn;
  }
  csub_real tau = x - t[n - 1], al = s * a[n - 1];
  *psi = p + w * tau + al * tau * tau / 2;
  *rate = w + al * tau;
  *acc = al;
}

int csub_model_motion_eval(const csub_model_motion *mo, csub_real t, csub_real *psi,
                           csub_real *rate, csub_real *accel)
{
  if (mo == NULL) return CSUB_EINVAL;
  csub_real p = 0, w = 0, a = 0;
  const csub_real two_pi = 6.283185307179586476925;
  switch (mo->law) {
  case CSUB_MOTION_HUB_EQ25: {
    /* Eq. (25): -5.71 t, -5.71 + 5.71 t, 11.42 - 5.71 t, 0 on [0,.5), [.5,1.5), [1.5,2), t >= 2 */
    static const csub_real kt[4] = {0.0, 0.5, 1.5, 2.0};
    static const csub_real ka[4] = {0.0, -2.855, 2.855, 0.0};
    integrate_pwl(kt, ka, 4, mo->scale, t, &p, &w, &a);
    break;
  }
  case CSUB_MOTION_SPINUP: {
    csub_real ws = mo->omega_s, ts = mo->t_s;
    if (t <= 0) {
      p = w = a = 0;
    } else if (t <= ts) {
      csub_real c = ts / two_pi, ph = two_pi * t / ts;
      p = ws / ts * (t * t / 2 + c * c * (cos(ph) - 1));
      w = ws / ts * (t - c * sin(ph));
      a = ws / ts * (1 - cos(ph));
    } else {
      p = ws * (t - ts / 2);
      w = ws;
      a = 0;
    }
    break;
  }
  case CSUB_MOTION_TABLE:
    if (mo->n_table < 2) return CSUB_EINVAL;
    if (mo->quantity == CSUB_TABLE_ACCELERATION) {
      integrate_pwl(mo->time, mo->value, mo->n_table, 1.0, t, &p, &w, &a);
    } else {
      int n = mo->n_table;
      if (t <= mo->time[0]) {
        p = mo->value[0];
      } else if (t >= mo->time[n - 1]) {
        p = mo->value[n - 1];
      } else {
        int i = 0;
        while (t >= mo->time[i + 1]) i++;
        csub_real slope = (mo->value[i + 1] - mo->value[i]) / (mo->time[i + 1] - mo->time[i]);
        p = mo->value[i] + slope * (t - mo->time[i]);
        w = slope;
      }
    }
    break;
  }
  if (psi) *psi = p;
  if (rate) *rate = w;
  if (accel) *accel = a;
  return CSUB_OK;
}
