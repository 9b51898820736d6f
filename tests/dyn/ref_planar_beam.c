/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Independent reference for the spin-up beam: geometrically exact planar beam, explicit. */
#include "ref_planar_beam.h"

#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void ref_spinup_law(const ref_beam *b, double t, double out[3])
{
  double ws = b->omega_s, ts = b->t_s, c = ts / (2 * M_PI);
  if (t <= ts) {
    out[0] = ws / ts * (t * t / 2 + c * c * (cos(t / c) - 1));
    out[1] = ws / ts * (t - c * sin(t / c));
    out[2] = ws / ts * (1 - cos(t / c));
  } else {
    out[0] = ws * (t - ts / 2);
    out[1] = ws;
    out[2] = 0;
  }
}

/* Internal forces of the Simo–Reissner planar beam (strains in the material frame:
 * Γ1 = axial, Γ2 = shear, κ = curvature; energy ½h(EA Γ1² + GA Γ2² + EI κ²) at the
 * element midpoint) into f[3(n+1)]. */
static void forces(const ref_beam *b, int n, double h, const double *q, double *f)
{
  for (int i = 0; i < 3 * (n + 1); i++) f[i] = 0;
  for (int e = 0; e < n; e++) {
    const double *qa = q + 3 * e, *qb = q + 3 * e + 3;
    double rx = (qb[0] - qa[0]) / h, ry = (qb[1] - qa[1]) / h;
    double th = 0.5 * (qa[2] + qb[2]), c = cos(th), s = sin(th);
    double g1 = c * rx + s * ry - 1, g2 = -s * rx + c * ry, k = (qb[2] - qa[2]) / h;
    double N = b->EA * g1, Q = b->GA * g2, M = b->EI * k;
    /* d/d(xb, yb): (N c − Q s, N s + Q c)/h; d/dθa = d/dθb = ½(N g2 − Q (1 + g1)) */
    double fx = N * c - Q * s, fy = N * s + Q * c;
    double ft = 0.5 * h * (N * g2 - Q * (1 + g1));
    f[3 * e] -= fx;
    f[3 * e + 1] -= fy;
    f[3 * e + 3] += fx;
    f[3 * e + 4] += fy;
    f[3 * e + 2] += ft - M;
    f[3 * e + 5] += ft + M;
  }
}

int ref_spinup_tip(const ref_beam *b, int n, double dt, double sample_dt, int n_samples, double *v)
{
  int nd = 3 * (n + 1);
  double *q = calloc(nd, sizeof *q), *u = calloc(nd, sizeof *u), *f = calloc(nd, sizeof *f);
  double *minv = calloc(nd, sizeof *minv);
  if (!q || !u || !f || !minv) {
    free(q);
    free(u);
    free(f);
    free(minv);
    return -1;
  }
  double h = b->L / n;
  for (int i = 0; i <= n; i++) {
    double w = (i == 0 || i == n) ? 0.5 : 1.0;
    q[3 * i] = i * h;
    minv[3 * i] = minv[3 * i + 1] = 1 / (w * h * b->rhoA);
    minv[3 * i + 2] = 1 / (w * h * b->rhoI);
  }
  double t = 0, m[3];
  long steps_per_sample = lround(sample_dt / dt);
  dt = sample_dt / steps_per_sample;
  forces(b, n, h, q, f);
  int rc = 0;
  for (int k = 0; k < n_samples && rc == 0; k++) {
    ref_spinup_law(b, t, m);
    double c = cos(m[0]), s = sin(m[0]);
    v[k] = -s * q[3 * n] + c * q[3 * n + 1];
    if (!isfinite(v[k])) rc = -1;
    if (k == n_samples - 1) break;
    for (long st = 0; st < steps_per_sample; st++) {
      /* velocity Verlet: half kick, drift, force, half kick; root driven exactly */
      for (int i = 3; i < nd; i++) u[i] -= 0.5 * dt * minv[i] * f[i];
      for (int i = 3; i < nd; i++) q[i] += dt * u[i];
      t += dt;
      ref_spinup_law(b, t, m);
      q[0] = q[1] = 0;
      q[2] = m[0];
      forces(b, n, h, q, f);
      for (int i = 3; i < nd; i++) u[i] -= 0.5 * dt * minv[i] * f[i];
    }
    t = (k + 1) * sample_dt;
  }
  free(q);
  free(u);
  free(f);
  free(minv);
  return rc;
}
