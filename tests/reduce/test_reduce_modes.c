/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Verification of the basis against references we did not write:
 *  - constraint modes of a tube held at both ends against Timoshenko beam theory
 *    (end stiffness 12EI/L³, −6EI/L², (4+Φ)EI/L over 1+Φ; EA/L), and
 *  - reduced natural frequencies (frame clamped) converging to the full fe model's
 *    (csub_fe_modes on the root-clamped model): model 1's first six within 0.5 %. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/reduce.h"
#include "reduce_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

static void beam_theory(void)
{
  const double L = 2.0;
  csub_fe_model *fe = NULL;
  csub_index pts[2];
  CHECK_OK(rt_tube(ctx, 12, 40, 1, L, 0, 0, 0, &fe, pts));
  csub_reduced *red = NULL;
  csub_reduce_stats st;
  CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, NULL, &red, &st));
  if (!red) return;
  const int n = csub_reduced_size(red);
  CHECK(n == 6);
  const csub_real *A = csub_reduced_linear(red);
  int iu = -1, iv = -1, ir = -1;
  for (int i = 0; i < n; i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (mi->kind != CSUB_MODE_CONSTRAINT) continue;
    if (mi->dof == 0) iu = i;
    if (mi->dof == 1) iv = i;
    if (mi->dof == 5) ir = i;
  }
  CHECK(iu >= 0 && iv >= 0 && ir >= 0);
  if (iu < 0 || iv < 0 || ir < 0) return;
  /* half tube: half of A and I of the full thin-walled circle */
  const double Ah = M_PI * TUBE_R * TUBE_T, Ih = 0.5 * M_PI * pow(TUBE_R, 3) * TUBE_T;
  const double G = TUBE_E / (2 * (1 + TUBE_NU)), kappa = 0.5; /* thin circular tube */
  const double Phi = 12 * TUBE_E * Ih / (kappa * G * Ah * L * L);
  const double EI = TUBE_E * Ih;
  const double kvv = 12 * EI / (pow(L, 3) * (1 + Phi)), kvr = -6 * EI / (L * L * (1 + Phi));
  const double krr = (4 + Phi) * EI / (L * (1 + Phi)), kuu = TUBE_E * Ah / L;
  printf("test_reduce_modes: tip stiffness uy %.6g (beam %.6g), uy-rz %.6g (%.6g), rz %.6g "
         "(%.6g), ux %.6g (%.6g), Phi %.4f\n",
         A[iv + n * iv], kvv, A[iv + n * ir], kvr, A[ir + n * ir], krr, A[iu + n * iu], kuu, Phi);
  /* the shell model is about 1 % softer than beam theory on this mesh (12 elements on
   * the half circumference); a wrong sign or factor (e.g. 3EI/L for 4EI/L) fails */
  CHECK_CLOSE(A[iv + n * iv], kvv, 0.02, 0);
  CHECK_CLOSE(A[iv + n * ir], kvr, 0.02, 0);
  CHECK_CLOSE(A[ir + n * iv], kvr, 0.02, 0);
  CHECK_CLOSE(A[ir + n * ir], krr, 0.02, 0);
  CHECK_CLOSE(A[iu + n * iu], kuu, 0.01, 0);
  /* no coupling of axial and bending */
  CHECK(fabs(A[iu + n * iv]) < 1e-6 * kuu && fabs(A[iu + n * ir]) < 1e-6 * kuu * L);
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
}

/* Lowest nev generalized eigenvalues of the non-frame block of (Ā_lin, M̄) as Hz. */
static int reduced_frequencies(const csub_reduced *red, int nev, double *f)
{
  for (int k = 0; k < nev; k++) f[k] = NAN;
  const int n = csub_reduced_size(red), nf = csub_reduced_n_frame(red), m = n - nf;
  const csub_real *A = csub_reduced_linear(red), *M = csub_reduced_mass(red);
  double *K = malloc((size_t)m * m * sizeof *K), *B = malloc((size_t)m * m * sizeof *B);
  double *w = malloc((size_t)m * sizeof *w);
  for (int j = 0; j < m; j++)
    for (int i = 0; i < m; i++) {
      K[i + m * j] = A[(nf + i) + n * (nf + j)];
      B[i + m * j] = M[(nf + i) + n * (nf + j)];
    }
  int info = LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'N', 'U', m, K, m, B, m, w);
  for (int k = 0; k < nev && k < m; k++) f[k] = sqrt(fabs(w[k])) / (2 * M_PI);
  free(K), free(B), free(w);
  return info;
}

static void frequencies(void)
{
  const double L = 2.0, tip_mass = 5.0;
  csub_fe_model *full = NULL, *fe = NULL;
  csub_index pts[2], ptc[2];
  CHECK_OK(rt_tube(ctx, 12, 16, 1, L, 1, 0, tip_mass, &full, ptc));
  CHECK_OK(rt_tube(ctx, 12, 16, 1, L, 0, 0, tip_mass, &fe, pts));
  double fref[8];
  CHECK_OK(csub_fe_modes(full, 8, 0.0, fref, NULL));
  const int counts[3] = {2, 6, 14};
  double err_prev = 1e30;
  for (int c = 0; c < 3; c++) {
    csub_reduce_options o = {.natural_modes = counts[c]};
    csub_reduced *red = NULL;
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &o, &red, NULL));
    if (!red) continue;
    double f[8];
    for (int k = 0; k < 8; k++) f[k] = NAN;
    const int nev = csub_reduced_size(red) - csub_reduced_n_frame(red) < 8
                        ? csub_reduced_size(red) - csub_reduced_n_frame(red)
                        : 8;
    CHECK_OK(csub_reduced_modes(ctx, red, nev, f, NULL));
    double f2[8];
    CHECK_OK(reduced_frequencies(red, 8, f2)); /* the test's own dsygv of the same block */
    CHECK_CLOSE(f[0], f2[0], 1e-10, 0);
    double err6 = 0;
    const int m = csub_reduced_size(red) - csub_reduced_n_frame(red);
    for (int k = 0; k < 6 && k < m; k++) {
      double e = (f[k] - fref[k]) / fref[k];
      CHECK(e > -1e-8); /* Rayleigh–Ritz: reduced frequencies bound the full ones from above */
      err6 = fmax(err6, fabs(e));
    }
    printf("test_reduce_modes: %2d natural modes: f1..6 = %.5g %.5g %.5g %.5g %.5g %.5g Hz "
           "(full %.5g %.5g %.5g %.5g %.5g %.5g), max error %.3g %%\n",
           counts[c], f[0], f[1], f[2], f[3], f[4], f[5], fref[0], fref[1], fref[2], fref[3],
           fref[4], fref[5], 100 * err6);
    if (m >= 6) CHECK(err6 <= err_prev * 1.0000001);
    if (m >= 6) err_prev = err6;
    if (counts[c] == 14) CHECK(err6 < 0.005);
    csub_reduced_free(&red);
  }
  csub_fe_model_free(&full);
  csub_fe_model_free(&fe);
}

int main(void)
{
  csub_context_create(&ctx);
  beam_theory();
  frequencies();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_reduce_modes");
}
