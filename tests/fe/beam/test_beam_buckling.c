/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linear buckling with beam_mixed: det(A_lin + λ A1(z0)) = 0, z0 the linear state under
 * a unit axial compression, against Euler's loads π²EI/L² (pinned–pinned) and
 * π²EI/(4L²) (cantilever), Timoshenko & Gere, Theory of Elastic Stability, ch. 2. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "beam_testutil.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Buckling load factors (ascending, n_want of them) of model m with fixed dofs,
 * unit load vector F (ndof, zero on N rows). */
static int buckling(bt_model *m, const int *fixed, const double *F, int n_want, double *lam)
{
  const int n = m->ndof;
  int *idx = malloc(sizeof(int) * (size_t)n * 3);
  double *A = malloc(sizeof(double) * (size_t)n * n * 4 + sizeof(double) * (size_t)n * 4);
  if (!idx || !A) {
    free(idx);
    free(A);
    return -1;
  }
  int *keep = idx + n, *is_s = idx + 2 * n;
  double *A1 = A + (size_t)n * n, *Kf = A1 + (size_t)n * n, *S = Kf + (size_t)n * n;
  double *z = S + (size_t)n * n, *b = z + n, *w = b + n;
  int ok = 0;
  CHECK_OK(bt_assemble_linear(m, A));
  const int nf = bt_free_list(fixed, n, idx);
  /* pre-buckling state: A_lin z0 = F (the cubic part vanishes at first order) */
  bt_extract(A, n, idx, nf, Kf);
  for (int i = 0; i < nf; i++) b[i] = F[idx[i]];
  if (bt_solve(Kf, b, nf) != 0) goto done;
  memset(z, 0, sizeof(double) * (size_t)n);
  for (int i = 0; i < nf; i++) z[idx[i]] = b[i];
  for (int e = 0; e < m->n_elem; e++) CHECK_CLOSE(z[bt_dof(m, e, 12)], -1.0, 1e-10, 0.0);
  CHECK_OK(bt_assemble_cubic(m, z, A1, NULL));
  /* Condense the N unknowns of A_lin; A1(z0) has zero N rows here (no transverse
   * pre-buckling displacement), so A_lin + λA1 condenses to S + λ A1_uu. */
  for (int i = 0; i < nf; i++) is_s[i] = idx[i] >= 6 * m->n_nodes;
  bt_extract(A, n, idx, nf, Kf);
  const int nk = bt_condense(Kf, nf, is_s, S, keep);
  if (nk <= 0) goto done;
  double a1max = 0.0, a1n = 0.0;
  for (int i = 0; i < n * n; i++) a1max = fmax(a1max, fabs(A1[i]));
  for (int e = 0; e < m->n_elem; e++)
    for (int j = 0; j < n; j++) a1n = fmax(a1n, fabs(A1[bt_dof(m, e, 12) + (size_t)n * j]));
  CHECK(a1n <= 1e-12 * a1max);
  /* −A1_uu φ = μ S φ, S positive definite: λ = 1/μ for the largest μ. */
  bt_extract(A1, n, idx, nf, Kf);
  double *G = A; /* reuse */
  for (int j = 0; j < nk; j++)
    for (int i = 0; i < nk; i++) G[i + (size_t)nk * j] = -Kf[keep[i] + (size_t)nf * keep[j]];
  if (bt_sygv(G, S, nk, w, 0) != 0) goto done;
  for (int k = 0; k < n_want; k++) lam[k] = 1.0 / w[nk - 1 - k];
  ok = 1;
done:
  free(idx);
  free(A);
  return ok ? 0 : -1;
}

int main(void)
{
  const double E = 2.0e11, Lb = 3.0;
  csub_element_section sec = bt_rect_section(E, 0.3, 7800.0, 0.02, 0.02 * sqrt(2.5));
  /* iy = 2.5 iz: the weak plane buckles first */
  bt_model *m = malloc(sizeof *m);
  if (!m) return 1;
  const double PE = M_PI * M_PI * E * sec.iz / (Lb * Lb);

  /* pinned–pinned along x: node 0 fixed in x, y, z and twist; node n on a roller */
  {
    const double P0[3] = {0, 0, 0}, P1[3] = {Lb, 0, 0};
    bt_line(m, P0, P1, 8, &sec);
    int fixed[6 * 9 + 8] = {0};
    double F[6 * 9 + 8] = {0}, lam[3];
    fixed[0] = fixed[1] = fixed[2] = fixed[3] = 1;
    fixed[6 * 8 + 1] = fixed[6 * 8 + 2] = 1;
    F[6 * 8 + 0] = -1.0;
    CHECK_OK(buckling(m, fixed, F, 3, lam));
    printf("pinned-pinned: lambda1/PE = %.6f, lambda2/PE = %.6f, lambda3/PE = %.6f\n", lam[0] / PE,
           lam[1] / PE, lam[2] / PE);
    CHECK_CLOSE(lam[0], PE, 5e-3, 0.0);
    CHECK_CLOSE(lam[1], PE * sec.iy / sec.iz, 5e-3, 0.0);
    CHECK_CLOSE(lam[2], 4.0 * PE, 5e-3, 0.0);
  }
  /* cantilever along a skew axis, clamped at node 0, compressed at the tip: π²EI/(4L²) */
  {
    const double d[3] = {1.0, -2.0, 2.0}; /* |d| = 3 */
    const double P0[3] = {0.5, 0.1, -0.3};
    const double P1[3] = {P0[0] + Lb * d[0] / 3, P0[1] + Lb * d[1] / 3, P0[2] + Lb * d[2] / 3};
    sec.orientation[0] = 1.0;
    sec.orientation[1] = 1.0;
    sec.orientation[2] = 0.0;
    bt_line(m, P0, P1, 8, &sec);
    int fixed[6 * 9 + 8] = {0};
    double F[6 * 9 + 8] = {0}, lam[2];
    for (int i = 0; i < 6; i++) fixed[i] = 1;
    for (int k = 0; k < 3; k++) F[6 * 8 + k] = -d[k] / 3.0;
    CHECK_OK(buckling(m, fixed, F, 2, lam));
    printf("cantilever: lambda1/(PE/4) = %.6f, lambda2/(PE/4) = %.6f\n", lam[0] / (PE / 4),
           lam[1] / (PE / 4));
    CHECK_CLOSE(lam[0], PE / 4.0, 5e-3, 0.0);
    CHECK_CLOSE(lam[1], PE / 4.0 * sec.iy / sec.iz, 5e-3, 0.0);
  }
  free(m);
  return csub_test_summary("test_beam_buckling");
}
