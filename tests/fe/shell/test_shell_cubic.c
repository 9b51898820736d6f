/* SPDX-License-Identifier: GPL-3.0-or-later */
/* shell_mixed cubic identities (seed Eqs. 12-15) against finite differences and an analytic W3. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shell_testutil.h"
#include "testlib.h"

#define NE 29
static const csub_element_section sec = {
    .young = 70e9, .poisson = 0.3, .density = 2700.0, .thickness = 1e-3, .drill_factor = 0.0};
/* a distorted, slightly warped facet in general position */
static const double X[12] = {0.01, 0.02, 0.00, 0.11, 0.03, 0.02,
                             0.09, 0.10, 0.05, 0.00, 0.08, 0.035};
static double A_lin[NE * NE];
static double work[128];

static double energy(const double *z)
{
  double A1[NE * NE], w = 0.0;
  csub_element_shell_mixed.cubic(X, &sec, z, A1, NULL, work);
  for (int r = 0; r < NE; r++)
    for (int c = 0; c < NE; c++)
      w += z[r] * (0.5 * A_lin[r + NE * c] + A1[r + NE * c] / 6.0) * z[c];
  return w;
}

/* f = A_lin z + ½ A1(z) z, with ½ A1 z taken from the kernel's own f3 */
static void force(const double *z, double *f)
{
  double A1[NE * NE], f3[NE];
  csub_element_shell_mixed.cubic(X, &sec, z, A1, f3, work);
  for (int r = 0; r < NE; r++) {
    f[r] = f3[r];
    for (int c = 0; c < NE; c++) f[r] += A_lin[r + NE * c] * z[c];
  }
}

static void random_state(double *z, unsigned seed)
{
  srand(seed);
  for (int i = 0; i < NE; i++) {
    double s = i >= 24 ? 2e4 : (i % 6 < 3 ? 1e-3 : 1e-1); /* N/m, m, rad */
    z[i] = s * (2.0 * rand() / RAND_MAX - 1.0);
  }
}

static double scale_of(int i) { return i >= 24 ? 2e4 : (i % 6 < 3 ? 1e-3 : 1e-1); }

int main(void)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  CHECK_OK(k->linear(X, &sec, A_lin, work));
  double z[NE], f[NE], A1[NE * NE], f3[NE];
  random_state(z, 11);
  CHECK_OK(k->cubic(X, &sec, z, A1, f3, work));
  force(z, f);

  /* 1. force = gradient of W (central differences; W cubic so the error is h²/6 W''') */
  double fnorm = 0.0, err = 0.0;
  for (int i = 0; i < NE; i++)
    fnorm = fnorm > fabs(f[i]) * scale_of(i) ? fnorm : fabs(f[i]) * scale_of(i);
  for (int i = 0; i < NE; i++) {
    double zp[NE], zm[NE], h = 1e-4 * scale_of(i);
    memcpy(zp, z, sizeof z);
    memcpy(zm, z, sizeof z);
    zp[i] += h;
    zm[i] -= h;
    double g = (energy(zp) - energy(zm)) / (2.0 * h);
    err = fabs(g - f[i]) * scale_of(i) > err ? fabs(g - f[i]) * scale_of(i) : err;
  }
  fprintf(stderr, "gradient: max scaled |dW/dz - f| / max |f| = %.3g\n", err / fnorm);
  CHECK(err <= 1e-6 * fnorm);

  /* the cubic part matters at this state (otherwise the check above is only linear) */
  double w3 = 0.0, wl = 0.0;
  for (int r = 0; r < NE; r++)
    for (int c = 0; c < NE; c++) {
      w3 += z[r] * A1[r + NE * c] * z[c] / 6.0;
      wl += 0.5 * z[r] * A_lin[r + NE * c] * z[c];
    }
  fprintf(stderr, "W_lin = %.6g J, W3 = %.6g J\n", wl, w3);
  CHECK(fabs(w3) > 1e-3 * fabs(wl));

  /* 2. tangent A_lin + A1(z) = Jacobian of the force (f quadratic: central FD exact) */
  double jerr = 0.0, jmax = 0.0;
  for (int j = 0; j < NE; j++) {
    double zp[NE], zm[NE], fp[NE], fm[NE], h = 1e-3 * scale_of(j);
    memcpy(zp, z, sizeof z);
    memcpy(zm, z, sizeof z);
    zp[j] += h;
    zm[j] -= h;
    force(zp, fp);
    force(zm, fm);
    for (int i = 0; i < NE; i++) {
      double t = A_lin[i + NE * j] + A1[i + NE * j], d = (fp[i] - fm[i]) / (2.0 * h);
      double s = scale_of(i) * scale_of(j);
      jmax = fabs(t) * s > jmax ? fabs(t) * s : jmax;
      jerr = fabs(t - d) * s > jerr ? fabs(t - d) * s : jerr;
    }
  }
  fprintf(stderr, "tangent: max scaled |K_tan - dF/dz| / max |K_tan| = %.3g\n", jerr / jmax);
  CHECK(jerr <= 1e-8 * jmax);

  /* 3. A1 symmetric, zero stress-stress block */
  double amax = 0.0, asym = 0.0, ass = 0.0;
  for (int r = 0; r < NE; r++)
    for (int c = 0; c < NE; c++) {
      amax = fmax(amax, fabs(A1[r + NE * c]));
      asym = fmax(asym, fabs(A1[r + NE * c] - A1[c + NE * r]));
      if (r >= 24 && c >= 24) ass = fmax(ass, fabs(A1[r + NE * c]));
    }
  CHECK(asym <= 1e-14 * amax);
  CHECK(ass == 0.0);

  /* 4. A1 linear in z */
  double z2[NE], zc[NE], B1[NE * NE], B2[NE * NE], Bc[NE * NE], lerr = 0.0;
  random_state(z2, 23);
  const double a = 0.7, b = -1.9;
  for (int i = 0; i < NE; i++) zc[i] = a * z[i] + b * z2[i];
  CHECK_OK(k->cubic(X, &sec, z, B1, NULL, work));
  CHECK_OK(k->cubic(X, &sec, z2, B2, NULL, work));
  CHECK_OK(k->cubic(X, &sec, zc, Bc, NULL, work));
  for (int i = 0; i < NE * NE; i++) lerr = fmax(lerr, fabs(Bc[i] - a * B1[i] - b * B2[i]));
  CHECK(lerr <= 1e-13 * amax * 3.0);

  /* 5. f3 consistent with A1: zᵀ f3 = ½ zᵀ A1 z = 3 W3 (Euler, homogeneous of degree 3) */
  double zf = 0.0;
  for (int i = 0; i < NE; i++) zf += z[i] * f3[i];
  CHECK_CLOSE(zf, 3.0 * w3, 1e-12, 0.0);

  /* 6. analytic W3 for a rectangle in the xy plane (element frame = global axes):
   * uniform N and a linear displacement field u_c = a_c x + b_c y (reproduced
   * exactly by the bilinear interpolation) give
   *   W3 = ½ A Σ_c (Nxx a_c² + Nyy b_c² + 2 Nxy a_c b_c),
   * whatever the rotations (moderate-rotation Green strain, all three components). */
  const double Xr[12] = {0, 0, 0, 0.3, 0, 0, 0.3, 0.2, 0, 0, 0.2, 0};
  const double Nxx = 1.2e4, Nyy = -3.1e4, Nxy = 0.8e4;
  const double ga[3] = {0.004, -0.03, 0.02}, gb[3] = {0.025, -0.002, -0.035};
  double zr[NE];
  random_state(zr, 5);
  for (int n = 0; n < 4; n++)
    for (int c = 0; c < 3; c++) zr[6 * n + c] = ga[c] * Xr[3 * n] + gb[c] * Xr[3 * n + 1];
  zr[24] = Nxx;
  zr[25] = Nyy;
  zr[26] = Nxy;
  zr[27] = 0.0;
  zr[28] = 0.0;
  CHECK_OK(k->cubic(Xr, &sec, zr, A1, NULL, work));
  double w3r = 0.0, w3_exact = 0.0;
  for (int r = 0; r < NE; r++)
    for (int c = 0; c < NE; c++) w3r += zr[r] * A1[r + NE * c] * zr[c] / 6.0;
  for (int c = 0; c < 3; c++)
    w3_exact +=
        0.5 * 0.06 * (Nxx * ga[c] * ga[c] + Nyy * gb[c] * gb[c] + 2.0 * Nxy * ga[c] * gb[c]);
  CHECK_CLOSE(w3r, w3_exact, 1e-12, 0.0);
  /* and the membrane-force output returns the uniform N */
  double out[6];
  CHECK_OK(k->output(Xr, &sec, zr, out, work));
  CHECK_CLOSE(out[0], Nxx, 1e-14, 0.0);
  CHECK_CLOSE(out[1], Nyy, 1e-14, 0.0);
  CHECK_CLOSE(out[2], Nxy, 1e-14, 0.0);
  return csub_test_summary("test_shell_cubic");
}
