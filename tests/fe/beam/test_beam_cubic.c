/* SPDX-License-Identifier: GPL-3.0-or-later */
/* beam_mixed cubic identities (seed Eqs. 12–15) against an energy written out here
 * from its definition and integrated by Gauss quadrature: force = ∇W and tangent =
 * ∂force/∂z by finite differences; A1 symmetric and linear in z; rigid finite
 * rotations leave only O(θ⁴) axial and O(θ³) bending residuals (moderate rotations). */
#include <math.h>
#include <string.h>

#include "beam_testutil.h"
#include "testlib.h"

#define NE CSUB_BEAM_NE
static double work[CSUB_BEAM_WORK_SIZE];
static double X[6], L, R[9]; /* R rows e1, e2, e3 */
static csub_element_section sec;

static double dot(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void setup(void)
{
  const double X0[3] = {-0.4, 0.25, 1.0}, dir[3] = {0.6, -1.0, 0.8};
  const double n = sqrt(dot(dir, dir));
  L = 0.9;
  memset(&sec, 0, sizeof sec);
  sec.young = 7.0e10;
  sec.poisson = 0.3;
  sec.density = 2700.0;
  sec.area = 2.0e-4;
  sec.iy = 3.0e-9;
  sec.iz = 1.2e-9;
  sec.torsion_j = 2.0e-9;
  sec.orientation[0] = 0.0;
  sec.orientation[1] = 0.3;
  sec.orientation[2] = 1.0;
  double e1[3], e2[3];
  for (int k = 0; k < 3; k++) {
    e1[k] = dir[k] / n;
    X[k] = X0[k];
    X[3 + k] = X0[k] + L * e1[k];
  }
  const double oe = dot(sec.orientation, e1);
  for (int k = 0; k < 3; k++) e2[k] = sec.orientation[k] - oe * e1[k];
  const double m = sqrt(dot(e2, e2));
  for (int k = 0; k < 3; k++) {
    R[k] = e1[k];
    R[3 + k] = e2[k] / m;
  }
  R[6] = R[1] * R[5] - R[2] * R[4];
  R[7] = R[2] * R[3] - R[0] * R[5];
  R[8] = R[0] * R[4] - R[1] * R[3];
}

/* The mixed energy of the brief, evaluated from its definition:
 * W = ∫ [N (u' + ½(v'² + w'²)) − N²/(2EA)] dx + ½∫ (EI_z v''² + EI_y w''² + GJ φ'²) dx,
 * v slope = θ_z, w slope = −θ_y, Hermite cubics, 3-point Gauss (exact for quartics). */
static double energy(const double *z)
{
  double l[12];
  for (int b = 0; b < 4; b++)
    for (int i = 0; i < 3; i++) l[3 * b + i] = dot(R + 3 * i, z + 3 * b);
  const double N = z[12], E = sec.young, G = E / (2.0 * (1.0 + sec.poisson));
  const double qv[4] = {l[1], l[5], l[7], l[11]}, qw[4] = {l[2], -l[4], l[8], -l[10]};
  const double gx[3] = {0.5 - 0.5 * sqrt(0.6), 0.5, 0.5 + 0.5 * sqrt(0.6)};
  const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  double W = 0.0;
  for (int p = 0; p < 3; p++) {
    const double s = gx[p];
    const double d1[4] = {(-6.0 * s + 6.0 * s * s) / L, 1.0 - 4.0 * s + 3.0 * s * s,
                          (6.0 * s - 6.0 * s * s) / L, -2.0 * s + 3.0 * s * s};
    const double d2[4] = {(-6.0 + 12.0 * s) / (L * L), (-4.0 + 6.0 * s) / L,
                          (6.0 - 12.0 * s) / (L * L), (-2.0 + 6.0 * s) / L};
    double v1 = 0, w1 = 0, v2 = 0, w2 = 0;
    for (int a = 0; a < 4; a++) {
      v1 += d1[a] * qv[a];
      w1 += d1[a] * qw[a];
      v2 += d2[a] * qv[a];
      w2 += d2[a] * qw[a];
    }
    const double du = (l[6] - l[0]) / L, dphi = (l[9] - l[3]) / L;
    const double dens =
        N * (du + 0.5 * (v1 * v1 + w1 * w1)) - N * N / (2.0 * E * sec.area) +
        0.5 * (E * sec.iz * v2 * v2 + E * sec.iy * w2 * w2 + G * sec.torsion_j * dphi * dphi);
    W += gw[p] * L * dens;
  }
  return W;
}

static void force(const double *z, double *f, double *K)
{
  double A[NE * NE], A1[NE * NE], f3[NE];
  CHECK_OK(csub_element_beam_mixed.linear(X, &sec, A, work));
  CHECK_OK(csub_element_beam_mixed.cubic(X, &sec, z, A1, f3, work));
  for (int i = 0; i < NE; i++) {
    f[i] = f3[i];
    for (int j = 0; j < NE; j++) f[i] += A[i + NE * j] * z[j];
  }
  if (K)
    for (int i = 0; i < NE * NE; i++) K[i] = A[i] + A1[i];
}

/* A moderately deformed state: displacements ~ 1e-2 L, rotations ~ 1e-2, N ~ 1e-3 EA. */
static void state(double *z, unsigned seed)
{
  for (int i = 0; i < NE; i++) {
    seed = seed * 1103515245u + 12345u;
    const double r = ((seed >> 8) & 0xffff) / 65535.0 - 0.5;
    const int kind = (i == 12) ? 2 : ((i % 6) < 3 ? 0 : 1);
    z[i] = r * (kind == 0 ? 2e-2 * L : kind == 1 ? 2e-2 : 2e-3 * sec.young * sec.area);
  }
}

static double scale_of(int i)
{
  return i == 12 ? 1e-3 * sec.young * sec.area : ((i % 6) < 3 ? 1e-2 * L : 1e-2);
}

static void test_identities(void)
{
  double z[NE], f[NE], K[NE * NE], A[NE * NE], A1[NE * NE];
  for (unsigned trial = 1; trial <= 3; trial++) {
    state(z, trial);
    force(z, f, K);
    /* energy from matrices = energy from the definition */
    CHECK_OK(csub_element_beam_mixed.linear(X, &sec, A, work));
    CHECK_OK(csub_element_beam_mixed.cubic(X, &sec, z, A1, NULL, work));
    double w2 = 0, w3 = 0;
    for (int i = 0; i < NE; i++)
      for (int j = 0; j < NE; j++) {
        w2 += z[i] * A[i + NE * j] * z[j];
        w3 += z[i] * A1[i + NE * j] * z[j];
      }
    const double W = energy(z);
    CHECK_CLOSE(0.5 * w2 + w3 / 6.0, W, 1e-11, 1e-13 * fabs(0.5 * w2));

    /* force = ∇W (central differences on the definition; W is cubic, so the
     * O(h²) error is exactly h²/6 · W''' and tiny at h = 1e-5 scale). */
    double fmax_u = 0, fmax_r = 0;
    for (int i = 0; i < 12; i++) {
      if (i % 6 < 3)
        fmax_u = fmax(fmax_u, fabs(f[i]));
      else
        fmax_r = fmax(fmax_r, fabs(f[i]));
    }
    for (int i = 0; i < NE; i++) {
      const double h = 1e-5 * scale_of(i), zi = z[i];
      z[i] = zi + h;
      const double Wp = energy(z);
      z[i] = zi - h;
      const double Wm = energy(z);
      z[i] = zi;
      const double g = (Wp - Wm) / (2.0 * h);
      const double ref = (i == 12) ? fabs(f[i]) : (i % 6 < 3 ? fmax_u : fmax_r);
      CHECK_CLOSE(f[i], g, 0.0, 1e-7 * ref + 1e-9 * fabs(W) / scale_of(i));
    }

    /* tangent A_lin + A1(z) = ∂f/∂z (force is quadratic: central FD exact up to rounding) */
    double fp[NE], fm[NE], kmax = 0.0;
    for (int i = 0; i < NE * NE; i++) kmax = fmax(kmax, fabs(K[i]));
    double err = 0.0;
    for (int j = 0; j < NE; j++) {
      const double h = 1e-4 * scale_of(j), zj = z[j];
      z[j] = zj + h;
      force(z, fp, NULL);
      z[j] = zj - h;
      force(z, fm, NULL);
      z[j] = zj;
      for (int i = 0; i < NE; i++) {
        const double d = (fp[i] - fm[i]) / (2.0 * h);
        /* relative to the size of row i and column j (mixed units) */
        const double sij = scale_of(j) / scale_of(i);
        err = fmax(err, fabs(d - K[i + NE * j]) * sij);
      }
    }
    double kscaled = 0.0;
    for (int j = 0; j < NE; j++)
      for (int i = 0; i < NE; i++)
        kscaled = fmax(kscaled, fabs(K[i + NE * j]) * scale_of(j) / scale_of(i));
    CHECK(err <= 1e-8 * kscaled);
    (void)kmax;
  }
}

static void test_linearity_symmetry(void)
{
  double z1[NE], z2[NE], z3[NE], B1[NE * NE], B2[NE * NE], B3[NE * NE], f3[NE];
  state(z1, 11);
  state(z2, 12);
  const double a = 0.7, b = -1.9;
  for (int i = 0; i < NE; i++) z3[i] = a * z1[i] + b * z2[i];
  CHECK_OK(csub_element_beam_mixed.cubic(X, &sec, z1, B1, NULL, work));
  CHECK_OK(csub_element_beam_mixed.cubic(X, &sec, z2, B2, NULL, work));
  CHECK_OK(csub_element_beam_mixed.cubic(X, &sec, z3, B3, f3, work));
  double m = 0, elin = 0, esym = 0;
  for (int i = 0; i < NE * NE; i++) m = fmax(m, fabs(B3[i]));
  for (int i = 0; i < NE; i++)
    for (int j = 0; j < NE; j++) {
      elin = fmax(elin, fabs(B3[i + NE * j] - a * B1[i + NE * j] - b * B2[i + NE * j]));
      esym = fmax(esym, fabs(B3[i + NE * j] - B3[j + NE * i]));
    }
  CHECK(elin <= 1e-13 * m);
  CHECK(esym <= 1e-14 * m);
  /* f3 = ½ A1(z) z; NN block of A1 is zero */
  for (int i = 0; i < NE; i++) {
    double s = 0;
    for (int j = 0; j < NE; j++) s += 0.5 * B3[i + NE * j] * z3[j];
    CHECK_CLOSE(f3[i], s, 1e-12, 1e-300);
  }
  CHECK(B3[12 + NE * 12] == 0.0);
}

/* Finite rigid rotation by θ about an axis n through node 0: exact displacements
 * (Rodrigues), nodal rotation dofs θ n, N = 0. The moderate-rotation strain
 * u' + ½v'² is correct to second order, so the axial residual is O(θ⁴) (halving θ
 * divides it by 16). For an axis normal to the element the bending residual is
 * O(θ³) (÷ 8); an axis with a twist component leaves an O(θ²) bending residual
 * (÷ 4): the ½ θ_x θ_y,z torsion–bending coupling of moderate rotations, which
 * this element neglects (docs/beam.md). */
static void rigid_residual(double th, int with_twist, double *rN, double *rM)
{
  double n0[3] = {0.2, 0.9, -0.4};
  if (!with_twist) { /* axis normal to the element: no twist component */
    const double a = dot(n0, R);
    for (int k = 0; k < 3; k++) n0[k] -= a * R[k];
  }
  const double nn = sqrt(dot(n0, n0));
  const double n[3] = {n0[0] / nn, n0[1] / nn, n0[2] / nn};
  double z[NE] = {0}, f[NE];
  const double r[3] = {X[3] - X[0], X[4] - X[1], X[5] - X[2]};
  const double c = cos(th), s = sin(th), nr = dot(n, r);
  const double nxr[3] = {n[1] * r[2] - n[2] * r[1], n[2] * r[0] - n[0] * r[2],
                         n[0] * r[1] - n[1] * r[0]};
  for (int k = 0; k < 3; k++) {
    z[6 + k] = r[k] * c + nxr[k] * s + n[k] * nr * (1.0 - c) - r[k];
    z[3 + k] = z[9 + k] = th * n[k];
  }
  force(z, f, NULL);
  *rN = fabs(f[12]);
  double m = 0;
  for (int i = 0; i < 12; i++) m = fmax(m, fabs(f[i]) * (i % 6 < 3 ? L : 1.0));
  *rM = m;
}

static void test_rigid_rotation(void)
{
  double n1, m1, n2, m2;
  for (int twist = 0; twist < 2; twist++) {
    rigid_residual(0.02, twist, &n1, &m1);
    rigid_residual(0.01, twist, &n2, &m2);
    printf("rigid rotation (twist %d): axial residual ratio %.4f, bending ratio %.4f\n", twist,
           n1 / n2, m1 / m2);
    CHECK_CLOSE(n1 / n2, 16.0, 0.05, 0.0);
    CHECK_CLOSE(m1 / m2, twist ? 4.0 : 8.0, 0.05, 0.0);
    CHECK(n1 < 1e-6 * 0.02 * L); /* axial stretch residual, in metres */
  }
}

int main(void)
{
  setup();
  test_identities();
  test_linearity_symmetry();
  test_rigid_rotation();
  return csub_test_summary("test_beam_cubic");
}
