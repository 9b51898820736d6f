/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Newton on the mixed cubic equations A_lin z + ½A1(z) z = F (seed Eqs. 13–15) with
 * beam_mixed: (a) cantilever under tip shear — moderate-rotation theory gives the
 * linear deflection PL³/(3EI) (N = 0) and the second-order shortening
 * u = −½∫v'² = −P²L⁵/(15EI²); (b) pinned–pinned beam with immovable ends under a
 * central load (von Kármán / "beam with tension"): the exact solution of
 * EI w'''' − N w'' = P δ(x − L/2) with N L/EA = ½∫w'² (Timoshenko & Woinowsky-Krieger,
 * Theory of Plates and Shells, §1–3, the cylindrical-bending analogue), solved here
 * for N by bisection; one-term Galerkin as a sanity range; mesh convergence. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "beam_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Newton with n_steps load increments. z (ndof) out. Returns iterations of the
 * last step or -1. */
static int newton(bt_model *m, const int *fixed, const double *F, int n_steps, double *z)
{
  const int n = m->ndof;
  int *idx = malloc(sizeof(int) * (size_t)n), iters = -1;
  double *A = malloc(sizeof(double) * ((size_t)n * n * 3 + (size_t)n * 3));
  if (!idx || !A) {
    free(idx);
    free(A);
    return -1;
  }
  double *A1 = A + (size_t)n * n, *K = A1 + (size_t)n * n, *f3 = K + (size_t)n * n;
  double *r = f3 + n, *rr = r + n;
  const int nf = bt_free_list(fixed, n, idx);
  double fnorm = 0.0;
  for (int i = 0; i < n; i++) fnorm = fmax(fnorm, fabs(F[i]));
  memset(z, 0, sizeof(double) * (size_t)n);
  CHECK_OK(bt_assemble_linear(m, A));
  for (int s = 1; s <= n_steps; s++) {
    const double lf = (double)s / n_steps;
    int it;
    for (it = 0; it < 30; it++) {
      CHECK_OK(bt_assemble_cubic(m, z, A1, f3));
      /* residual r = F − (A_lin z + ½A1 z) on the free unknowns */
      double res_f = 0.0, res_n = 0.0;
      for (int a = 0; a < nf; a++) {
        const int i = idx[a];
        double s_ = f3[i];
        for (int j = 0; j < n; j++) s_ += A[i + (size_t)n * j] * z[j];
        rr[a] = lf * F[i] - s_;
        if (i < 6 * m->n_nodes)
          res_f = fmax(res_f, fabs(rr[a]));
        else
          res_n = fmax(res_n, fabs(rr[a])); /* compatibility, metres */
      }
      if (res_f <= 1e-10 * fnorm && res_n <= 1e-14) break;
      for (size_t k = 0; k < (size_t)n * n; k++) A1[k] += A[k]; /* tangent A_lin + A1(z) */
      bt_extract(A1, n, idx, nf, K);
      for (int a = 0; a < nf; a++) r[a] = rr[a];
      if (bt_solve(K, r, nf) != 0) goto done;
      for (int a = 0; a < nf; a++) z[idx[a]] += r[a];
    }
    if (it == 30) goto done;
    iters = it;
  }
done:
  free(idx);
  free(A);
  return iters;
}

/* (a) cantilever along x, 4 elements, tip shear P along y */
static void test_cantilever(void)
{
  bt_model *m = malloc(sizeof *m);
  if (!m) return;
  const double E = 2.1e11, Lb = 1.5;
  csub_element_section sec = bt_rect_section(E, 0.3, 7850.0, 0.02, 0.04);
  const double P0[3] = {0, 0, 0}, P1[3] = {Lb, 0, 0}, EI = E * sec.iz;
  bt_line(m, P0, P1, 4, &sec);
  int fixed[6 * 5 + 4] = {0};
  for (int i = 0; i < 6; i++) fixed[i] = 1;
  const double dl[2] = {1e-4, 5e-2}; /* δ/L: small, and moderate rotations */
  for (int c = 0; c < 2; c++) {
    const double P = dl[c] * 3.0 * EI / (Lb * Lb);
    double F[6 * 5 + 4] = {0}, z[6 * 5 + 4];
    F[6 * 4 + 1] = P;
    const int it = newton(m, fixed, F, 1, z);
    CHECK(it >= 0);
    const double v = P * Lb * Lb * Lb / (3.0 * EI);
    printf("cantilever delta/L = %g: v/v_lin = %.12f, u/u_theory = %.12f (%d Newton its)\n", dl[c],
           z[6 * 4 + 1] / v, z[6 * 4] / (-0.6 * v * v / Lb), it);
    CHECK_CLOSE(z[6 * 4 + 1], v, 1e-9, 0.0);
    CHECK_CLOSE(z[6 * 4 + 5], P * Lb * Lb / (2.0 * EI), 1e-9, 0.0);
    CHECK_CLOSE(z[6 * 4], -P * P * pow(Lb, 5) / (15.0 * EI * EI), 1e-8, 0.0);
    for (int e = 0; e < 4; e++) CHECK_CLOSE(z[bt_dof(m, e, 12)], 0.0, 0.0, 1e-9 * P);
  }
  free(m);
}

/* Exact axially restrained pinned–pinned beam under central load P.
 * For tension N (k² = N/EI), 0 ≤ x ≤ a = L/2: w = P/(2N)[x − sinh kx/(k cosh ka)],
 * δ = P/(2N)(a − tanh(ka)/k), and ½∫₀ᴸ w'² = (P/2N)² [a(1 + 1/(2c²)) − 3 tanh(ka)/(2k)]. */
static double restrained_residual(double N, double P, double L, double EI, double EA)
{
  const double k = sqrt(N / EI), a = 0.5 * L, c = cosh(k * a), t = tanh(k * a);
  const double q = P / (2.0 * N);
  return N * L / EA - q * q * (a * (1.0 + 0.5 / (c * c)) - 1.5 * t / k);
}

static void restrained_exact(double P, double L, double EI, double EA, double *N, double *delta)
{
  double lo = 1e-6 * EI / (L * L), hi = EI / (L * L);
  while (restrained_residual(hi, P, L, EI, EA) < 0.0) hi *= 2.0;
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    if (restrained_residual(mid, P, L, EI, EA) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  *N = 0.5 * (lo + hi);
  const double k = sqrt(*N / EI);
  *delta = P / (2.0 * *N) * (0.5 * L - tanh(0.5 * k * L) / k);
}

/* One-term Galerkin w = A sin(πx/L): P = π⁴EI A/(2L³) + π⁴EA A³/(8L³) (Newton on A). */
static double galerkin(double P, double L, double EI, double EA)
{
  const double c1 = pow(M_PI, 4) * EI / (2.0 * L * L * L),
               c3 = pow(M_PI, 4) * EA / (8.0 * L * L * L);
  double A = P / c1;
  for (int i = 0; i < 100; i++) A -= (c1 * A + c3 * A * A * A - P) / (c1 + 3.0 * c3 * A * A);
  return A;
}

static void test_restrained(void)
{
  bt_model *m = malloc(sizeof *m);
  if (!m) return;
  const double E = 2.0e11, Lb = 1.0, h = 0.01;
  csub_element_section sec = bt_rect_section(E, 0.3, 7850.0, h, h);
  const double EI = E * sec.iz, EA = E * sec.area;
  const double P0[3] = {0, 0, 0}, P1[3] = {Lb, 0, 0};
  const double loads[2] = {100.0, 2000.0}; /* δ ≈ 0.5 h and ≈ 2 h */
  for (int c = 0; c < 2; c++) {
    const double P = loads[c];
    double Nex, dex;
    restrained_exact(P, Lb, EI, EA, &Nex, &dex);
    const double dlin = P * Lb * Lb * Lb / (48.0 * EI), dg = galerkin(P, Lb, EI, EA);
    double err_prev = INFINITY;
    for (int ne = 4; ne <= 32; ne *= 2) {
      bt_line(m, P0, P1, ne, &sec);
      const int nd = m->ndof, mid = ne / 2;
      int *fixed = calloc((size_t)nd, sizeof(int));
      double *F = calloc((size_t)nd, sizeof(double)), *z = malloc(sizeof(double) * (size_t)nd);
      if (!fixed || !F || !z) {
        free(fixed);
        free(F);
        free(z);
        break;
      }
      fixed[0] = fixed[1] = fixed[2] = fixed[3] = 1;
      fixed[6 * ne] = fixed[6 * ne + 1] = fixed[6 * ne + 2] = 1;
      F[6 * mid + 1] = P;
      const int it = newton(m, fixed, F, 5, z);
      CHECK(it >= 0);
      const double d = z[6 * mid + 1], N = z[bt_dof(m, 0, 12)];
      const double err = fabs(d - dex) / dex;
      printf("restrained P = %g, %2d elements: delta/h = %.6f (exact %.6f, Galerkin %.6f, "
             "linear %.4f), N/N_exact = %.6f, rel. error %.2e\n",
             P, ne, d / h, dex / h, dg / h, dlin / h, N / Nex, err);
      /* N is the same in every element (axial equilibrium with immovable ends) */
      for (int e = 1; e < ne; e++) CHECK_CLOSE(z[bt_dof(m, e, 12)], N, 1e-9, 0.0);
      CHECK(err < err_prev || err < 1e-6); /* converges under refinement */
      err_prev = err;
      if (ne >= 8) {
        CHECK_CLOSE(d, dex, 2e-3, 0.0);
        CHECK_CLOSE(N, Nex, 4e-3, 0.0);
      }
      if (ne == 32) {
        CHECK_CLOSE(d, dex, 2e-4, 0.0);
        /* one-term Galerkin: a sanity range only (2.5 % low at δ ≈ h/2, 7 % low at
         * δ ≈ 2h, where the deflected shape moves from a sine towards a triangle) */
        CHECK_CLOSE(d, dg, 0.1, 0.0);
        CHECK(d > dg);
        CHECK(d < 0.8 * dlin); /* membrane stiffening */
      }
      free(fixed);
      free(F);
      free(z);
    }
  }
  free(m);
}

int main(void)
{
  test_cantilever();
  test_restrained();
  return csub_test_summary("test_beam_newton");
}
