/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Geometric stiffness A1(z) against Euler: the clamped-free strip under axial compression. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shell_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Linear pre-buckling state z0 under tip compression P, then the smallest lambda with
 * det(K + lambda K_sigma) = 0, K the stress-condensed A_lin, K_sigma = A1(z0) (whose
 * u-N blocks vanish since z0 has no rotations). Euler: P_cr = pi² E I/(4 L²). */
static double strip_buckling(int nx, double *ratio_out)
{
  const csub_element_section s = {.young = 2e11, .poisson = 0.0, .density = 1, .thickness = 0.01};
  const double L = 1.0, b = 0.1, P = 1.0;
  tmesh m;
  if (tmesh_grid(&m, nx, 1, L, b)) return NAN;
  const int n = tmesh_ndof(&m), nu = 6 * m.nn;
  double *A = malloc(sizeof(double) * n * n), *A1 = malloc(sizeof(double) * n * n);
  double *z = calloc(n, sizeof(double)), *f = calloc(n, sizeof(double));
  int *fixed = calloc(n, sizeof(int)), *fu = malloc(sizeof(int) * n);
  double res = NAN;
  if (!A || !A1 || !z || !f || !fixed || !fu || tmesh_assemble(&m, &s, 0, NULL, A)) goto done;
  for (int a = 0; a < m.nn; a++)
    if (m.X[3 * a] == 0.0)
      for (int d = 0; d < 6; d++) fixed[6 * a + d] = 1;
  f[6 * nx] = f[6 * (2 * nx + 1)] = -0.5 * P;
  if (dense_solve_constrained(n, A, f, fixed, z) || tmesh_assemble(&m, &s, 1, z, A1)) goto done;
  /* condensed K on the free node dofs: K = A_ff - A_fs A_ss^-1 A_sf */
  int nf = 0;
  for (int i = 0; i < nu; i++)
    if (!fixed[i]) fu[nf++] = i;
  const int ns = n - nu;
  double *K = malloc(sizeof(double) * nf * nf), *Ks = malloc(sizeof(double) * nf * nf);
  double *S = malloc(sizeof(double) * ns * ns), *B = malloc(sizeof(double) * ns * nf);
  double *ev = malloc(sizeof(double) * nf);
  lapack_int *piv = malloc(sizeof(lapack_int) * ns);
  if (K && Ks && S && B && ev && piv) {
    for (int c = 0; c < ns; c++)
      for (int r = 0; r < ns; r++) S[r + ns * c] = A[nu + r + (size_t)n * (nu + c)];
    for (int c = 0; c < nf; c++)
      for (int r = 0; r < ns; r++) B[r + ns * c] = A[nu + r + (size_t)n * fu[c]];
    if (!LAPACKE_dgesv(LAPACK_COL_MAJOR, ns, nf, S, ns, piv, B, ns)) {
      for (int c = 0; c < nf; c++)
        for (int r = 0; r < nf; r++) {
          double v = A[fu[r] + (size_t)n * fu[c]];
          for (int k = 0; k < ns; k++) v -= A[fu[r] + (size_t)n * (nu + k)] * B[k + ns * c];
          K[r + nf * c] = v;
          Ks[r + nf * c] = -A1[fu[r] + (size_t)n * fu[c]];
        }
      /* -K_sigma v = mu K v, mu = 1/lambda; K is positive definite once clamped */
      if (!LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'N', 'U', nf, Ks, nf, K, nf, ev)) {
        const double Iy = b * pow(s.thickness, 3) / 12.0;
        res = 1.0 / ev[nf - 1];
        *ratio_out = res / (M_PI * M_PI * s.young * Iy / (4.0 * L * L));
      }
    }
  }
  free(K);
  free(Ks);
  free(S);
  free(B);
  free(ev);
  free(piv);
done:
  free(A);
  free(A1);
  free(z);
  free(f);
  free(fixed);
  free(fu);
  tmesh_free(&m);
  return res;
}

int main(void)
{
  double r8 = NAN, r16 = NAN;
  const double p8 = strip_buckling(8, &r8), p16 = strip_buckling(16, &r16);
  fprintf(stderr, "strip buckling: P_cr 8x1 = %.6g N (ratio %.5f), 16x1 = %.6g N (ratio %.5f)\n",
          p8, r8, p16, r16);
  CHECK_CLOSE(r8, 1.0, 0.02, 0.0);
  CHECK_CLOSE(r16, 1.0, 0.01, 0.0);
  CHECK(fabs(r16 - 1.0) <= fabs(r8 - 1.0)); /* converging */
  return csub_test_summary("test_shell_buckling");
}
