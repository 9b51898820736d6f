/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Natural frequencies with beam_mixed: cantilever against Thomson, Theory of Vibration,
 * App. D (β_nL = 1.8751, 4.6941, 7.8548), and geometric stiffening of a pinned–pinned
 * beam under axial force N against ω² = (π/L)⁴ EI/ρA + (π/L)² N/ρA (exact for the
 * first mode of a prestressed Euler–Bernoulli beam, Clough & Penzien). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "beam_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ω² (ascending, n_want) of the tangent at the linear prestress state under F (or
 * of A_lin if F == NULL), N condensed out, with consistent or lumped mass. */
static int frequencies(bt_model *m, const int *fixed, const double *F, int lumped, int n_want,
                       double *w2)
{
  const int n = m->ndof;
  int *idx = malloc(sizeof(int) * (size_t)n * 3);
  double *A = malloc(sizeof(double) * ((size_t)n * n * 5 + (size_t)n * 3));
  if (!idx || !A) {
    free(idx);
    free(A);
    return -1;
  }
  int *keep = idx + n, *is_s = idx + 2 * n, ok = 0;
  double *A1 = A + (size_t)n * n, *M = A1 + (size_t)n * n, *Kf = M + (size_t)n * n;
  double *S = Kf + (size_t)n * n, *z = S + (size_t)n * n, *b = z + n, *w = b + n;
  CHECK_OK(bt_assemble_linear(m, A));
  CHECK_OK(bt_assemble_mass(m, lumped, M));
  const int nf = bt_free_list(fixed, n, idx);
  if (F) {
    bt_extract(A, n, idx, nf, Kf);
    for (int i = 0; i < nf; i++) b[i] = F[idx[i]];
    if (bt_solve(Kf, b, nf) != 0) goto done;
    memset(z, 0, sizeof(double) * (size_t)n);
    for (int i = 0; i < nf; i++) z[idx[i]] = b[i];
    CHECK_OK(bt_assemble_cubic(m, z, A1, NULL));
    for (size_t i = 0; i < (size_t)n * n; i++) A[i] += A1[i]; /* tangent A_lin + A1(z0) */
  }
  for (int i = 0; i < nf; i++) is_s[i] = idx[i] >= 6 * m->n_nodes;
  bt_extract(A, n, idx, nf, Kf);
  const int nk = bt_condense(Kf, nf, is_s, S, keep);
  if (nk <= 0) goto done;
  /* mass on the kept (displacement) unknowns */
  for (int j = 0; j < nk; j++)
    for (int i = 0; i < nk; i++)
      Kf[i + (size_t)nk * j] = M[idx[keep[i]] + (size_t)n * idx[keep[j]]];
  if (bt_sygv(S, Kf, nk, w, 0) != 0) goto done;
  for (int k = 0; k < n_want; k++) w2[k] = w[k];
  ok = 1;
done:
  free(idx);
  free(A);
  return ok ? 0 : -1;
}

/* nearest value of a[] to x */
static double nearest(const double *a, int n, double x)
{
  double best = a[0];
  for (int i = 1; i < n; i++)
    if (fabs(a[i] - x) < fabs(best - x)) best = a[i];
  return best;
}

int main(void)
{
  bt_model *m = malloc(sizeof *m);
  if (!m) return 1;
  const double E = 7.0e10, rho = 2700.0, Lb = 2.0;
  /* b = 10 mm along local y, h = 20 mm along z: I_y = 4 I_z; slenderness L/r ≈ 690,
   * so rotary inertia (included in the consistent mass) shifts mode 3 by < 0.01 %. */
  csub_element_section sec = bt_rect_section(E, 0.33, rho, 0.01, 0.02);
  const double beta[3] = {1.8751, 4.6941, 7.8548};

  /* cantilever, 10 elements along a skew axis, clamped at node 0 */
  {
    const double d[3] = {2.0, 3.0, 6.0}; /* |d| = 7 */
    const double P0[3] = {0.1, 0.2, 0.3};
    const double P1[3] = {P0[0] + Lb * d[0] / 7, P0[1] + Lb * d[1] / 7, P0[2] + Lb * d[2] / 7};
    sec.orientation[0] = 0.0;
    sec.orientation[1] = 0.0;
    sec.orientation[2] = 1.0;
    bt_line(m, P0, P1, 10, &sec);
    int fixed[6 * 11 + 10] = {0};
    for (int i = 0; i < 6; i++) fixed[i] = 1;
    double w2[12] = {0};
    for (int lumped = 0; lumped < 2; lumped++) {
      CHECK_OK(frequencies(m, fixed, NULL, lumped, 12, w2));
      for (int plane = 0; plane < 2; plane++) {
        const double I = plane ? sec.iy : sec.iz;
        for (int k = 0; k < 3; k++) {
          const double ref = pow(beta[k], 4) * E * I / (rho * sec.area * pow(Lb, 4));
          const double got = nearest(w2, 12, ref);
          printf("cantilever %s, plane %s, mode %d: omega/omega_Thomson = %.6f\n",
                 lumped ? "lumped" : "consistent", plane ? "x-z" : "x-y", k + 1, sqrt(got / ref));
          /* 0.5 % in ω for the consistent mass. The lumped (HRZ) mass is cruder: its
           * rotary masses ρAL³/78 lower the frequencies (≈ 0.5, 2, 3.5 % for modes
           * 1–3 at 10 elements), so we check it from below, within 1 % / 4 %. */
          if (!lumped)
            CHECK_CLOSE(sqrt(got), sqrt(ref), 5e-3, 0.0);
          else {
            CHECK(got < ref);
            CHECK_CLOSE(sqrt(got), sqrt(ref), k == 0 ? 1e-2 : 4e-2, 0.0);
          }
        }
      }
    }
  }

  /* pinned–pinned along x under axial force N (tension > 0, compression < 0) */
  {
    const double P0[3] = {0, 0, 0}, P1[3] = {Lb, 0, 0};
    sec.orientation[0] = 0.0;
    sec.orientation[1] = 1.0;
    sec.orientation[2] = 0.0;
    bt_line(m, P0, P1, 10, &sec);
    int fixed[6 * 11 + 10] = {0};
    fixed[0] = fixed[1] = fixed[2] = fixed[3] = 1;
    fixed[6 * 10 + 1] = fixed[6 * 10 + 2] = 1;
    const double k2 = (M_PI / Lb) * (M_PI / Lb), NE_ = k2 * E * sec.iz;
    const double ratios[5] = {-0.5, 0.0, 1.0, 10.0, 100.0};
    double prev = 0.0;
    for (int r = 0; r < 5; r++) {
      const double N = ratios[r] * NE_;
      double F[6 * 11 + 10] = {0}, w2[1] = {0};
      F[6 * 10] = N;
      CHECK_OK(frequencies(m, fixed, F, 0, 1, w2));
      const double ref = (k2 * k2 * E * sec.iz + k2 * N) / (rho * sec.area);
      printf("pinned-pinned, N/N_E = %g: omega1^2/analytic = %.6f\n", ratios[r], w2[0] / ref);
      CHECK_CLOSE(w2[0], ref, 5e-3, 0.0);
      CHECK(w2[0] > prev); /* stiffening with N */
      prev = w2[0];
    }
  }
  free(m);
  return csub_test_summary("test_beam_modes");
}
