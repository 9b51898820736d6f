/* SPDX-License-Identifier: GPL-3.0-or-later */
/* shell_mixed element: symmetry, rigid-body modes, frame indifference, mass, bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shell_testutil.h"
#include "testlib.h"

static const csub_element_section sec = {
    .young = 70e9, .poisson = 0.3, .density = 2700.0, .thickness = 2e-3, .drill_factor = 0.0};

/* rotation matrix from axis-angle (Rodrigues) */
static void rotation(const double axis[3], double ang, double Q[3][3])
{
  double n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  double k[3] = {axis[0] / n, axis[1] / n, axis[2] / n}, c = cos(ang), s = sin(ang);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Q[i][j] = (i == j ? c : 0.0) + (1.0 - c) * k[i] * k[j];
  Q[0][1] -= s * k[2];
  Q[0][2] += s * k[1];
  Q[1][0] += s * k[2];
  Q[1][2] -= s * k[0];
  Q[2][0] -= s * k[1];
  Q[2][1] += s * k[0];
}

static void rot_apply(double Q[3][3], const double *a, double *b)
{
  for (int i = 0; i < 3; i++) b[i] = Q[i][0] * a[0] + Q[i][1] * a[1] + Q[i][2] * a[2];
}

/* distorted quad (size ~0.1 m) placed in 3D by Q and offset; warp = +-w on z */
static void element_coords(double Q[3][3], double warp, double *X)
{
  const double p[4][3] = {
      {0.0, 0.0, warp}, {0.10, 0.012, -warp}, {0.088, 0.075, warp}, {0.015, 0.06, -warp}};
  const double off[3] = {0.3, -0.2, 1.1};
  for (int a = 0; a < 4; a++) {
    rot_apply(Q, p[a], X + 3 * a);
    for (int d = 0; d < 3; d++) X[3 * a + d] += off[d];
  }
}

static double maxabs(int n, const double *a)
{
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

/* the 6 rigid-body modes of n nodes at X: translations, then infinitesimal rotations */
static void rigid_mode(int nn, const double *X, int k, double *z)
{
  for (int a = 0; a < nn; a++) {
    double *u = z + 6 * a, *t = z + 6 * a + 3;
    memset(u, 0, 6 * sizeof(double));
    if (k < 3) {
      u[k] = 1.0;
    } else {
      double w[3] = {0, 0, 0};
      w[k - 3] = 1.0;
      const double *x = X + 3 * a;
      u[0] = w[1] * x[2] - w[2] * x[1];
      u[1] = w[2] * x[0] - w[0] * x[2];
      u[2] = w[0] * x[1] - w[1] * x[0];
      t[k - 3] = 1.0;
    }
  }
}

static int count_zero(int n, const double *eig)
{
  double mx = fabs(eig[n - 1]);
  int c = 0;
  for (int i = 0; i < n; i++)
    c += fabs(eig[i]) < 1e-12 * mx; /* rigid modes ~1e-16, softest bending ~3e-8 */
  return c;
}

static void test_single(double warp)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  double Q[3][3], X[12], A[29 * 29], work[128], z[29], f[29], eig[24];
  const double axis[3] = {0.3, -1.0, 0.7};
  rotation(axis, 0.9, Q);
  element_coords(Q, warp, X);
  CHECK_OK(k->linear(X, &sec, A, work));
  double amax = maxabs(29 * 29, A), asym = 0.0;
  for (int r = 0; r < 29; r++)
    for (int c = 0; c < 29; c++) asym = fmax(asym, fabs(A[r + 29 * c] - A[c + 29 * r]));
  CHECK(asym <= 1e-14 * amax);
  /* rigid modes are exact null vectors of A_lin (with zero stress) */
  for (int m = 0; m < 6; m++) {
    memset(z, 0, sizeof z);
    rigid_mode(4, X, m, z);
    for (int r = 0; r < 29; r++) {
      f[r] = 0.0;
      for (int c = 0; c < 29; c++) f[r] += A[r + 29 * c] * z[c];
    }
    CHECK(maxabs(29, f) <= 1e-11 * amax * maxabs(29, z));
  }
  CHECK_OK(schur_eigen(29, 24, A, eig));
  CHECK(count_zero(24, eig) == 6);
  CHECK(eig[0] > -1e-12 * eig[23]);
  fprintf(stderr, "single element (warp %g): zero modes = %d, lambda_7/lambda_max = %.3g\n", warp,
          count_zero(24, eig), eig[6] / eig[23]);
}

static void test_patch_modes(void)
{
  tmesh m;
  CHECK_OK(tmesh_patch5(&m));
  /* lift the patch into 3D by a rotation */
  double Q[3][3];
  const double axis[3] = {1.0, 2.0, -0.5};
  rotation(axis, 1.3, Q);
  for (int n = 0; n < m.nn; n++) {
    double y[3];
    rot_apply(Q, m.X + 3 * n, y);
    memcpy(m.X + 3 * n, y, sizeof y);
  }
  int n = tmesh_ndof(&m), nu = 6 * m.nn;
  double *A = malloc(sizeof(double) * n * n), *eig = malloc(sizeof(double) * nu);
  CHECK_OK(tmesh_assemble(&m, &sec, 0, NULL, A));
  CHECK_OK(schur_eigen(n, nu, A, eig));
  CHECK(count_zero(nu, eig) == 6);
  CHECK(eig[0] > -1e-12 * eig[nu - 1]);
  fprintf(stderr, "free 5-element patch: zero modes = %d of %d\n", count_zero(nu, eig), nu);
  free(A);
  free(eig);
  tmesh_free(&m);
}

/* W(z) = ½ zᵀ A_lin z + ⅙ zᵀ A1(z) z */
static double energy(const double *X, const double *z)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  double A[29 * 29], A1[29 * 29], work[128], w = 0.0;
  if (k->linear(X, &sec, A, work) || k->cubic(X, &sec, z, A1, NULL, work)) return NAN;
  for (int r = 0; r < 29; r++)
    for (int c = 0; c < 29; c++) w += z[r] * (0.5 * A[r + 29 * c] + A1[r + 29 * c] / 6.0) * z[c];
  return w;
}

static void test_frame_indifference(void)
{
  double Q0[3][3], Q[3][3], X[12], Xr[12], z[29], zr[29];
  const double a0[3] = {0.2, 0.1, 1.0}, a1[3] = {-0.4, 0.8, 0.3};
  rotation(a0, 0.4, Q0);
  element_coords(Q0, 0.003, X);
  rotation(a1, 2.1, Q);
  srand(7);
  for (int i = 0; i < 29; i++) z[i] = (rand() / (double)RAND_MAX - 0.5) * (i < 24 ? 1e-3 : 1e4);
  memcpy(zr, z, sizeof z);
  for (int a = 0; a < 4; a++) {
    rot_apply(Q, X + 3 * a, Xr + 3 * a);
    Xr[3 * a] += 5.0;
    rot_apply(Q, z + 6 * a, zr + 6 * a);
    rot_apply(Q, z + 6 * a + 3, zr + 6 * a + 3);
  }
  double w = energy(X, z), wr = energy(Xr, zr);
  CHECK_CLOSE(wr, w, 1e-11, 0.0);
  /* relabelling the nodes cyclically is another description of the same element */
  double Xc[12], zc[29];
  for (int a = 0; a < 4; a++) {
    memcpy(Xc + 3 * a, X + 3 * ((a + 1) % 4), 3 * sizeof(double));
    memcpy(zc + 6 * a, z + 6 * ((a + 1) % 4), 6 * sizeof(double));
  }
  /* stress parameters are frame-dependent; compare the condensed (stress-free) energy part */
  double zu[29], zcu[29];
  memcpy(zu, z, sizeof z);
  memcpy(zcu, zc, sizeof zc);
  for (int i = 24; i < 29; i++) zu[i] = zcu[i] = 0.0;
  CHECK_CLOSE(energy(Xc, zcu), energy(X, zu), 1e-11, 0.0);
}

static void test_mass(void)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  double Q[3][3], X[12], M[29 * 29], work[128], z[29];
  const double axis[3] = {0.0, 1.0, 1.0};
  rotation(axis, 0.7, Q);
  element_coords(Q, 0.0, X);
  /* area of the quad by the shoelace formula in its own plane */
  const double p[4][2] = {{0.0, 0.0}, {0.10, 0.012}, {0.088, 0.075}, {0.015, 0.06}};
  double area = 0.0;
  for (int a = 0; a < 4; a++)
    area += 0.5 * (p[a][0] * p[(a + 1) % 4][1] - p[(a + 1) % 4][0] * p[a][1]);
  const double mass = sec.density * sec.thickness * area;
  for (int lumped = 0; lumped < 2; lumped++) {
    CHECK_OK(k->mass(X, &sec, lumped, M, work));
    const double v[3] = {1.5, -0.3, 2.0};
    memset(z, 0, sizeof z);
    for (int a = 0; a < 4; a++) memcpy(z + 6 * a, v, sizeof v);
    double T = 0.0, v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    for (int r = 0; r < 29; r++)
      for (int c = 0; c < 29; c++) T += 0.5 * z[r] * M[r + 29 * c] * z[c];
    CHECK_CLOSE(T, 0.5 * mass * v2, 1e-13, 0.0);
    /* rigid spin about the normal-free axis: rotary part rho t^3/12 A |omega|^2 / 2 */
    memset(z, 0, sizeof z);
    for (int a = 0; a < 4; a++) z[6 * a + 3] = 1.0;
    T = 0.0;
    for (int r = 0; r < 29; r++)
      for (int c = 0; c < 29; c++) T += 0.5 * z[r] * M[r + 29 * c] * z[c];
    CHECK_CLOSE(T, 0.5 * mass * sec.thickness * sec.thickness / 12.0, 1e-13, 0.0);
    int pos = 1, zero_stress = 1;
    for (int r = 0; r < 24; r++) pos &= M[r + 29 * r] > 0.0;
    for (int r = 24; r < 29; r++)
      for (int c = 0; c < 29; c++) zero_stress &= M[r + 29 * c] == 0.0 && M[c + 29 * r] == 0.0;
    CHECK(pos && zero_stress);
    if (lumped) {
      int diag = 1;
      for (int r = 0; r < 29; r++)
        for (int c = 0; c < 29; c++) diag &= r == c || M[r + 29 * c] == 0.0;
      CHECK(diag);
    }
  }
  /* patch: total translational mass rho t A with A = 0.24 x 0.12 */
  tmesh m;
  CHECK_OK(tmesh_patch5(&m));
  int n = tmesh_ndof(&m);
  double *Mg = malloc(sizeof(double) * n * n), tot = 0.0;
  CHECK_OK(tmesh_assemble(&m, &sec, 2, NULL, Mg));
  for (int a = 0; a < m.nn; a++)
    for (int b = 0; b < m.nn; b++) tot += Mg[6 * a + 6 * (size_t)b * n];
  CHECK_CLOSE(tot, sec.density * sec.thickness * 0.24 * 0.12, 1e-13, 0.0);
  free(Mg);
  tmesh_free(&m);
}

static void test_bad_input(void)
{
  const csub_element_kind *k = &csub_element_shell_mixed;
  double A[29 * 29], work[128], z[29] = {0};
  const double concave[12] = {0, 0, 0, 1, 0, 0, 0.2, 0.2, 0, 0, 1, 0};
  const double coincident[12] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0};
  const double ok[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const double clockwise_twist[12] = {0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0};
  CHECK(k->linear(concave, &sec, A, work) == CSUB_ERECOVERABLE);
  CHECK(k->linear(coincident, &sec, A, work) == CSUB_ERECOVERABLE);
  CHECK(k->linear(clockwise_twist, &sec, A, work) == CSUB_ERECOVERABLE);
  CHECK(k->cubic(concave, &sec, z, A, NULL, work) == CSUB_ERECOVERABLE);
  CHECK(k->mass(concave, &sec, 0, A, work) == CSUB_ERECOVERABLE);
  csub_element_section bad = sec;
  bad.thickness = 0.0;
  CHECK(k->linear(ok, &bad, A, work) == CSUB_EINPUT);
  bad = sec;
  bad.poisson = 0.5;
  CHECK(k->linear(ok, &bad, A, work) == CSUB_EINPUT);
  z[3] = NAN;
  CHECK(k->cubic(ok, &sec, z, A, NULL, work) == CSUB_ERECOVERABLE);
  CHECK(strcmp(k->name, "shell_mixed") == 0 && k->n_nodes == 4 && k->n_stress == 5 &&
        k->work_size <= 128 && k->n_output == 6);
}

int main(void)
{
  test_single(0.0);
  test_single(0.004);
  test_patch_modes();
  test_frame_indifference();
  test_mass();
  test_bad_input();
  return csub_test_summary("test_shell_element");
}
