/* SPDX-License-Identifier: GPL-3.0-or-later */
/* beam_mixed linear part: symmetry, rigid modes, one-element cantilever against
 * beam theory (Hermite cubics are exact), axial, torsion, orientation, mass, errors. */
#include <math.h>
#include <string.h>

#include "beam_testutil.h"
#include "testlib.h"

#define NE CSUB_BEAM_NE
static double work[CSUB_BEAM_WORK_SIZE];

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The skewed test element and its frame, built here from the definition
 * (x along the element, y in the plane of x and orientation, z = x × y). */
static double X[6], L, e1[3], e2[3], e3[3];
static csub_element_section sec;

static void setup(void)
{
  const double X0[3] = {0.3, -0.2, 0.1}, dir[3] = {1.0, 2.0, -3.0};
  const double n = sqrt(dot(dir, dir));
  L = 1.7;
  for (int k = 0; k < 3; k++) {
    X[k] = X0[k];
    X[3 + k] = X0[k] + L * dir[k] / n;
    e1[k] = dir[k] / n;
  }
  memset(&sec, 0, sizeof sec);
  sec.young = 2.1e11;
  sec.poisson = 0.3;
  sec.density = 7850.0;
  sec.area = 3.0e-4;
  sec.iy = 4.0e-8; /* iy = 4 iz: bending about local y is four times stiffer */
  sec.iz = 1.0e-8;
  sec.torsion_j = 2.5e-8;
  sec.orientation[0] = 0.2;
  sec.orientation[1] = 0.0;
  sec.orientation[2] = 1.0;
  const double oe = dot(sec.orientation, e1);
  for (int k = 0; k < 3; k++) e2[k] = sec.orientation[k] - oe * e1[k];
  const double m = sqrt(dot(e2, e2));
  for (int k = 0; k < 3; k++) e2[k] /= m;
  cross(e1, e2, e3);
}

static double maxabs(const double *a, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

static void test_symmetry_and_rigid_modes(void)
{
  double A[NE * NE], S[12 * 12], w[12];
  int is_stress[NE] = {0}, keep[NE];
  CHECK_OK(csub_element_beam_mixed.linear(X, &sec, A, work));
  const double amax = maxabs(A, NE * NE);
  double asym = 0.0;
  for (int i = 0; i < NE; i++)
    for (int j = 0; j < NE; j++) asym = fmax(asym, fabs(A[i + NE * j] - A[j + NE * i]));
  CHECK(asym <= 1e-14 * amax);
  CHECK_CLOSE(A[12 + NE * 12], -L / (sec.young * sec.area), 1e-14, 0.0);

  /* Condense N: the Schur complement is the displacement stiffness; a free element
   * has exactly 6 zero-energy modes (3 translations, 3 rotations). */
  is_stress[CSUB_BEAM_N_INDEX] = 1;
  CHECK(bt_condense(A, NE, is_stress, S, keep) == 12);
  CHECK(bt_syev(S, 12, w) == 0);
  const double wmax = w[11];
  int nzero = 0, npos = 0;
  for (int i = 0; i < 12; i++) {
    if (fabs(w[i]) < 1e-10 * wmax) nzero++;
    if (w[i] > 1e-7 * wmax) npos++;
  }
  CHECK(nzero == 6);
  CHECK(npos == 6);

  /* Linearized rigid rotation ω about a skew axis through p, plus a translation:
   * u(X) = t + ω × (X − p), θ = ω, N = 0 → A_lin z = 0. */
  const double om[3] = {0.3, -0.7, 0.5}, p[3] = {1.0, 0.4, -2.0}, t[3] = {0.1, 0.2, -0.3};
  double z[NE] = {0}, f[NE];
  for (int a = 0; a < 2; a++) {
    double r[3] = {X[3 * a] - p[0], X[3 * a + 1] - p[1], X[3 * a + 2] - p[2]}, u[3];
    cross(om, r, u);
    for (int k = 0; k < 3; k++) {
      z[6 * a + k] = t[k] + u[k];
      z[6 * a + 3 + k] = om[k];
    }
  }
  for (int i = 0; i < NE; i++) {
    f[i] = 0.0;
    for (int j = 0; j < NE; j++) f[i] += A[i + NE * j] * z[j];
  }
  CHECK(maxabs(f, NE) <= 1e-12 * amax * maxabs(z, NE));
}

/* One element clamped at node 0, load vector F (12 entries at node 1: force, moment,
 * plus N slot) → node-1 displacement u1[6] and N. */
static void cantilever(const csub_element_section *s, const double F[6], double u1[6], double *N)
{
  double A[NE * NE], K[7 * 7], b[7];
  int idx[7] = {6, 7, 8, 9, 10, 11, 12};
  CHECK_OK(csub_element_beam_mixed.linear(X, s, A, work));
  bt_extract(A, NE, idx, 7, K);
  for (int i = 0; i < 6; i++) b[i] = F[i];
  b[6] = 0.0;
  CHECK(bt_solve(K, b, 7) == 0);
  for (int i = 0; i < 6; i++) u1[i] = b[i];
  *N = b[6];
}

static void test_cantilever(void)
{
  const double E = sec.young, G = E / (2.0 * (1.0 + sec.poisson));
  const double P = 150.0, T = 7.0;
  double F[6], u[6], N, out[8], z[NE] = {0};

  /* Tip force along local y: bending about local z uses I_z. Exact EB: δ = PL³/(3EI_z),
   * θ_z = PL²/(2EI_z), root moment Mz(0) = P L. */
  for (int k = 0; k < 3; k++) {
    F[k] = P * e2[k];
    F[3 + k] = 0.0;
  }
  cantilever(&sec, F, u, &N);
  CHECK_CLOSE(dot(u, e2), P * L * L * L / (3.0 * E * sec.iz), 1e-10, 0.0);
  CHECK_CLOSE(dot(u + 3, e3), P * L * L / (2.0 * E * sec.iz), 1e-10, 0.0);
  CHECK(fabs(dot(u, e3)) < 1e-10 * fabs(dot(u, e2)));
  CHECK(fabs(dot(u, e1)) < 1e-10 * fabs(dot(u, e2)));
  CHECK(fabs(N) < 1e-9 * P);
  for (int i = 0; i < 6; i++) z[6 + i] = u[i];
  z[12] = N;
  CHECK_OK(csub_element_beam_mixed.output(X, &sec, z, out, work));
  CHECK_CLOSE(out[3], P * L, 1e-10, 0.0);       /* Mz at root */
  CHECK_CLOSE(out[5], 0.0, 0.0, 1e-10 * P * L); /* Mz at the free tip */
  CHECK_CLOSE(out[6], P, 1e-10, 0.0);           /* Qy: the tip force (statics) */
  CHECK_CLOSE(out[7], 0.0, 0.0, 1e-10 * P);

  /* Tip force along local z: I_y = 4 I_z, so a quarter of the deflection;
   * θ_y = −w' = −PL²/(2EI_y), My(0) = −P L. */
  for (int k = 0; k < 3; k++) F[k] = P * e3[k];
  cantilever(&sec, F, u, &N);
  CHECK_CLOSE(dot(u, e3), P * L * L * L / (3.0 * E * sec.iy), 1e-10, 0.0);
  CHECK_CLOSE(dot(u + 3, e2), -P * L * L / (2.0 * E * sec.iy), 1e-10, 0.0);
  CHECK(fabs(dot(u, e2)) < 1e-10 * fabs(dot(u, e3)));
  for (int i = 0; i < 6; i++) z[6 + i] = u[i];
  z[12] = N;
  CHECK_OK(csub_element_beam_mixed.output(X, &sec, z, out, work));
  CHECK_CLOSE(out[2], -P * L, 1e-10, 0.0);
  CHECK_CLOSE(out[7], P, 1e-10, 0.0); /* Qz: the tip force */

  /* Axial force: EA/L and N = P. */
  for (int k = 0; k < 3; k++) F[k] = P * e1[k];
  cantilever(&sec, F, u, &N);
  CHECK_CLOSE(dot(u, e1), P * L / (E * sec.area), 1e-12, 0.0);
  CHECK_CLOSE(N, P, 1e-12, 0.0);

  /* Torsion moment about the axis: GJ/L. */
  for (int k = 0; k < 3; k++) {
    F[k] = 0.0;
    F[3 + k] = T * e1[k];
  }
  cantilever(&sec, F, u, &N);
  CHECK_CLOSE(dot(u + 3, e1), T * L / (G * sec.torsion_j), 1e-12, 0.0);
  for (int i = 0; i < 6; i++) z[6 + i] = u[i];
  CHECK_OK(csub_element_beam_mixed.output(X, &sec, z, out, work));
  CHECK_CLOSE(out[1], T, 1e-12, 0.0);

  /* Timoshenko: δ = PL³/(3EI_z) + PL/(G A_s) (exact for the shear-flexible cantilever). */
  csub_element_section st = sec;
  st.shear_area_y = 5.0 / 6.0 * sec.area;
  for (int k = 0; k < 3; k++) {
    F[k] = P * e2[k];
    F[3 + k] = 0.0;
  }
  cantilever(&st, F, u, &N);
  CHECK_CLOSE(dot(u, e2), P * L * L * L / (3.0 * E * sec.iz) + P * L / (G * st.shear_area_y), 1e-10,
              0.0);
  CHECK_CLOSE(dot(u + 3, e3), P * L * L / (2.0 * E * sec.iz), 1e-10, 0.0);
}

/* Kinetic energy ½ vᵀ M v of rigid motions against ∫ ρ|v|² (exact fields). */
static void test_mass(void)
{
  double M[NE * NE];
  const double rho = sec.density, m = rho * sec.area * L, ip = sec.iy + sec.iz;
  for (int lumped = 0; lumped < 2; lumped++) {
    CHECK_OK(csub_element_beam_mixed.mass(X, &sec, lumped, M, work));
    double asym = 0.0;
    for (int i = 0; i < NE; i++) {
      CHECK(M[i + NE * 12] == 0.0 && M[12 + NE * i] == 0.0);
      for (int j = 0; j < NE; j++) asym = fmax(asym, fabs(M[i + NE * j] - M[j + NE * i]));
    }
    CHECK(asym <= 1e-14 * maxabs(M, NE * NE));
    /* translation with a skew velocity t: vᵀMv = m |t|² */
    const double t[3] = {0.3, -1.1, 0.7};
    double v[NE] = {0}, s = 0.0;
    for (int a = 0; a < 2; a++)
      for (int k = 0; k < 3; k++) v[6 * a + k] = t[k];
    for (int i = 0; i < NE; i++)
      for (int j = 0; j < NE; j++) s += v[i] * M[i + NE * j] * v[j];
    CHECK_CLOSE(s, m * dot(t, t), 1e-12, 0.0);
    /* spin about the element axis: ρ I_p L ω² */
    memset(v, 0, sizeof v);
    for (int a = 0; a < 2; a++)
      for (int k = 0; k < 3; k++) v[6 * a + 3 + k] = 2.0 * e1[k];
    s = 0.0;
    for (int i = 0; i < NE; i++)
      for (int j = 0; j < NE; j++) s += v[i] * M[i + NE * j] * v[j];
    CHECK_CLOSE(s, rho * ip * L * 4.0, 1e-12, 0.0);
    if (!lumped) {
      /* rotation ω about e3 through the midpoint: ρA L³/12 ω² + ρ I_z L ω² */
      memset(v, 0, sizeof v);
      const double w = 1.3;
      for (int a = 0; a < 2; a++) {
        const double xa = (a ? 0.5 : -0.5) * L;
        for (int k = 0; k < 3; k++) {
          v[6 * a + k] = w * xa * e2[k];
          v[6 * a + 3 + k] = w * e3[k];
        }
      }
      s = 0.0;
      for (int i = 0; i < NE; i++)
        for (int j = 0; j < NE; j++) s += v[i] * M[i + NE * j] * v[j];
      CHECK_CLOSE(s, (m * L * L / 12.0 + rho * sec.iz * L) * w * w, 1e-12, 0.0);
    }
  }
  /* an axis-aligned element's lumped mass is diagonal */
  const double Xa[6] = {0, 0, 0, 0, 0, 2.0};
  csub_element_section sa = sec;
  sa.orientation[0] = 1.0;
  sa.orientation[2] = 0.0;
  CHECK_OK(csub_element_beam_mixed.mass(Xa, &sa, 1, M, work));
  double off = 0.0;
  for (int i = 0; i < NE; i++)
    for (int j = 0; j < NE; j++)
      if (i != j) off = fmax(off, fabs(M[i + NE * j]));
  CHECK(off == 0.0);
}

static void test_errors(void)
{
  double A[NE * NE], out[8], z[NE] = {0};
  const double X0[6] = {1.0, 2.0, 3.0, 1.0, 2.0, 3.0};
  CHECK(csub_element_beam_mixed.linear(X0, &sec, A, work) == CSUB_ERECOVERABLE);
  CHECK(csub_element_beam_mixed.cubic(X0, &sec, z, A, NULL, work) == CSUB_ERECOVERABLE);
  CHECK(csub_element_beam_mixed.mass(X0, &sec, 0, A, work) == CSUB_ERECOVERABLE);
  CHECK(csub_element_beam_mixed.output(X0, &sec, z, out, work) == CSUB_ERECOVERABLE);
  csub_element_section bad = sec;
  for (int k = 0; k < 3; k++) bad.orientation[k] = 2.0 * e1[k];
  CHECK(csub_element_beam_mixed.linear(X, &bad, A, work) == CSUB_EINPUT);
  bad = sec;
  bad.young = 0.0;
  CHECK(csub_element_beam_mixed.linear(X, &bad, A, work) == CSUB_EINPUT);
  bad = sec;
  bad.density = -1.0;
  CHECK(csub_element_beam_mixed.mass(X, &bad, 1, A, work) == CSUB_EINPUT);
  z[3] = NAN;
  CHECK(csub_element_beam_mixed.cubic(X, &sec, z, A, NULL, work) == CSUB_ERECOVERABLE);
  CHECK(csub_element_beam_mixed.linear(X, &sec, A, NULL) == CSUB_EINVAL);
}

int main(void)
{
  setup();
  const csub_element_kind *k = &csub_element_beam_mixed;
  CHECK(strcmp(k->name, "beam_mixed") == 0);
  CHECK(k->n_nodes == 2 && k->n_stress == 1 && k->n_output == 8);
  CHECK(k->work_size >= CSUB_BEAM_WORK_SIZE);
  CHECK(strcmp(k->output_names[0], "N_N") == 0);
  CHECK(strcmp(k->output_names[6], "Qy_N") == 0 && strcmp(k->output_names[7], "Qz_N") == 0);
  test_symmetry_and_rigid_modes();
  test_cantilever();
  test_mass();
  test_errors();
  return csub_test_summary("test_beam_linear");
}
