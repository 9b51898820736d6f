/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_eigen_pencil against closed forms: a point mass on an isotropic spring seen from
 * a frame spinning at Ω (M q'' + G q' + (K − Ω² M) q = 0, G = 2mΩ J) has the rotating-frame
 * frequencies |ω_0 − Ω| and ω_0 + Ω, ω_0 = √(k/m), for every Ω ≠ ω_0 (gyroscopic
 * stabilization past ω_0); a mass on a negative spring diverges at σ = √(k/m) (f = −σ/2π);
 * an algebraic row (a massless constraint, infinite s) is dropped. */
#include <math.h>
#include <string.h>

#include "corosub/eigen.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { N = 7 }; /* q (2), v (2), the diverging mass's q, v, and an algebraic λ */

/* The two systems' first-order pencil at rate W (solving destroys it). */
static void fill(csub_eigen_pencil *p, double m, double k, double kneg, double W)
{
  double *A = csub_eigen_pencil_matrix(p, 0), *B = csub_eigen_pencil_matrix(p, 1);
  memset(A, 0, N * N * sizeof *A);
  memset(B, 0, N * N * sizeof *B);
#define AT(M, i, j) M[(i) + N * (j)]
  /* F(y, y') = [q' − v; m v' + G v + (K − Ω² m) q]; A = F_y, B = −F_y' */
  for (int i = 0; i < 2; i++) {
    AT(A, i, 2 + i) = -1;
    AT(B, i, i) = -1;
    AT(A, 2 + i, i) = k - W * W * m;
    AT(B, 2 + i, 2 + i) = -m;
  }
  AT(A, 2, 3) = -2 * m * W; /* G = 2mΩ [0 −1; 1 0] */
  AT(A, 3, 2) = 2 * m * W;
  /* the diverging mass: q' − v = 0, m v' − kneg q = 0 */
  AT(A, 4, 5) = -1;
  AT(B, 4, 4) = -1;
  AT(A, 5, 4) = -kneg;
  AT(B, 5, 5) = -m;
  AT(A, 6, 6) = 1; /* algebraic row: λ = 0, no y' (infinite eigenvalue) */
#undef AT
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_eigen_pencil *p = NULL;
  CHECK(csub_eigen_pencil_create(ctx, 0, &p) == CSUB_EINVAL && p == NULL);
  CHECK_OK(csub_eigen_pencil_create(ctx, N, &p));
  const double m = 2.0, k = 800.0, w0 = sqrt(k / m), kneg = 50.0;
  const double rates[3] = {0.3 * w0, 1.7 * w0, 2.5 * w0};
  for (int r = 0; r < 3 && p; r++) {
    const double W = rates[r];
    fill(p, m, k, kneg, W);
    double f[N];
    int n = -1;
    CHECK_OK(csub_eigen_pencil_frequencies(p, N, f, &n));
    const double want[3] = {-sqrt(kneg / m) / (2 * M_PI), fabs(w0 - W) / (2 * M_PI),
                            (w0 + W) / (2 * M_PI)};
    double lo[3] = {want[0], fmin(want[1], want[2]), fmax(want[1], want[2])};
    CHECK(n == 3);
    for (int i = 0; i < n && i < 3; i++) CHECK_CLOSE(f[i], lo[i], 1e-10, 0);
    /* the modes solve the pencil: A x = s B x, s = 2πi f (oscillation) or −2π f (divergence) */
    for (int i = 0; i < n && i < 3; i++) {
      const double *re = NULL, *im = NULL;
      CHECK_OK(csub_eigen_pencil_mode(p, i, &re, &im));
      CHECK((im != NULL) == (f[i] > 0));
      double x[N], y[N], res = 0, nrm = 0;
      memcpy(x, re, sizeof x);
      if (im)
        memcpy(y, im, sizeof y);
      else
        memset(y, 0, sizeof y);
      fill(p, m, k, kneg, W);
      const double *A = csub_eigen_pencil_matrix(p, 0), *B = csub_eigen_pencil_matrix(p, 1);
      const double sr = f[i] > 0 ? 0 : -2 * M_PI * f[i], si = f[i] > 0 ? 2 * M_PI * f[i] : 0;
      for (int r = 0; r < N; r++) {
        double axr = 0, axi = 0, bxr = 0, bxi = 0;
        for (int c = 0; c < N; c++) {
          axr += A[r + N * c] * x[c];
          axi += A[r + N * c] * y[c];
          bxr += B[r + N * c] * x[c];
          bxi += B[r + N * c] * y[c];
        }
        res = fmax(res, fabs(axr - (sr * bxr - si * bxi)) + fabs(axi - (sr * bxi + si * bxr)));
        nrm = fmax(nrm, fabs(x[r]) + fabs(y[r]));
      }
      CHECK(nrm > 0 && res <= 1e-9 * k * nrm);
    }
    const double *re, *im;
    CHECK(csub_eigen_pencil_mode(p, n, &re, &im) == CSUB_EINVAL);
    fill(p, m, k, kneg, W);
    printf("test_eigen_pencil: Omega/omega_0 = %.1f: f = %.6f, %.6f, %.6f Hz (want %.6f, "
           "%.6f, %.6f)\n",
           W / w0, f[0], f[1], f[2], lo[0], lo[1], lo[2]);
    /* asked for two: the lowest two */
    double f2[2] = {0, 0};
    CHECK_OK(csub_eigen_pencil_frequencies(p, 2, f2, &n));
    CHECK(n == 2 && f2[0] == f[0] && f2[1] == f[1]);
  }
  csub_eigen_pencil_free(&p);
  CHECK(p == NULL);
  csub_eigen_pencil_free(&p); /* NULL accepted */
  csub_context_free(&ctx);
  return csub_test_summary("test_eigen_pencil");
}
