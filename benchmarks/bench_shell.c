/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Throughput of the shell_mixed element kernels (A_lin, A1 + f3) on a tube facet. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fe/shell/shell_mixed.h"

int main(int argc, char **argv)
{
  const long n = argc > 1 ? atol(argv[1]) : 200000;
  const csub_element_kind *k = &csub_element_shell_mixed;
  /* the paper's tube (DESIGN.md): R = 0.05 m, t = 0.5 mm, aluminium; half model with
   * n_circ = 20, n_axial = 40: a facet spans 9 degrees and 50 mm */
  const csub_element_section sec = {
      .young = 70e9, .poisson = 0.3, .density = 2700.0, .thickness = 0.5e-3};
  const double R = 0.05, dphi = 3.14159265358979323846 / 20.0, dx = 0.05;
  const double X[12] = {0.0,           R,   0.0,           dx,           R, 0.0, dx, R * cos(dphi),
                        R * sin(dphi), 0.0, R * cos(dphi), R * sin(dphi)};
  double *A = malloc(sizeof(double) * 29 * 29), *A1 = malloc(sizeof(double) * 29 * 29);
  double *work = malloc(sizeof(double) * (size_t)k->work_size), z[29], f3[29];
  if (!A || !A1 || !work) return 1;
  srand(1);
  for (int i = 0; i < 29; i++) z[i] = (rand() / (double)RAND_MAX - 0.5) * (i < 24 ? 1e-4 : 1e3);
  double sink = 0.0;
  int rc = 0;
  double t0 = csub_wall_seconds();
  for (long e = 0; e < n; e++) {
    z[e % 24] += 1e-12; /* keep the compiler honest */
    rc |= k->linear(X, &sec, A, work);
    sink += A[e % (29 * 29)];
  }
  double t1 = csub_wall_seconds();
  for (long e = 0; e < n; e++) {
    z[e % 24] += 1e-12;
    rc |= k->cubic(X, &sec, z, A1, f3, work);
    sink += A1[e % (29 * 29)] + f3[e % 29];
  }
  double t2 = csub_wall_seconds();
  if (rc) {
    fprintf(stderr, "bench_shell: kernel failed\n");
    return 1;
  }
  const double tl = (t1 - t0) / n, tc = (t2 - t1) / n;
  printf("bench_shell: elements = %ld\n", n);
  printf("bench_shell: linear_per_s = %.4g\n", 1.0 / tl);
  printf("bench_shell: cubic_per_s = %.4g\n", 1.0 / tc);
  printf("bench_shell: linear_plus_cubic_per_s = %.4g\n", 1.0 / (tl + tc));
  printf("bench_shell: us_per_element = %.4g\n", 1e6 * (tl + tc));
  printf("bench_shell: target_met = %d\n", 1.0 / (tl + tc) >= 1e5);
  printf("bench_shell: checksum = %.6g\n", sink);
  free(A);
  free(A1);
  free(work);
  return 0;
}
