/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Lumped mass (csub_fe_set_mass_kind) vs rigid-body inertia, Euler–Bernoulli cantilever
 * frequencies (Thomson) and Kirchhoff plate frequencies (Leissa). */
#include <math.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

/* vᵀ M v for the state with every free dof set from v6(point) (6 values). */
static double quad_form(csub_fe_model *m, const csub_sparse *M, const csub_real *X, int rigid_kind)
{
  const csub_index n = csub_fe_n_unknowns(m), np = csub_fe_n_points(m);
  csub_real *v = calloc((size_t)n, sizeof *v), *y = calloc((size_t)n, sizeof *y);
  for (csub_index p = 0; p < np; p++) {
    const csub_real *x = &X[3 * p];
    csub_real u[6] = {0};
    if (rigid_kind == 0)
      u[0] = 1.0; /* translation along x */
    else if (rigid_kind == 1) {
      u[1] = -x[2];
      u[2] = x[1];
      u[3] = 1;
    } /* rotation about x */
    else {
      u[0] = x[2];
      u[2] = -(x[0] - 1.0);
      u[4] = 1;
    } /* rotation about y at x = 1 */
    for (int k = 0; k < 6; k++) {
      csub_index i = csub_fe_dof_index(m, p, k);
      if (i >= 0) v[i] = u[k];
    }
  }
  csub_sparse_matvec(M, v, y);
  double s = 0;
  for (csub_index i = 0; i < n; i++) s += v[i] * y[i];
  free(v);
  free(y);
  return s;
}

/* Free full tube (R, t, L = 2): total mass m = rho t (faceted area) for both kinds (row sums
 * keep 1ᵀM1 exactly); the axial moment of inertia of the lumped matrix is exactly m R² (all
 * nodes on the circle) plus the rotary term rho t³/12 * area; the consistent one sees the
 * chords (1.1 % less at 24 facets). Bending inertia about y at mid-length: m (R²/2 + L²/12). */
static void free_tube(void)
{
  const double R = 0.05, t = 0.5e-3, L = 2.0, rho = 2700;
  csub_mesh_spec spec = {
      .kind = CSUB_MESH_TUBE, .radius = R, .length = L, .n_circ = 24, .n_axial = 40, .grading = 1};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = rho, .thickness = t};
  const double area = 24 * 2 * R * sin(M_PI / 24) * L; /* faceted surface */
  const double mass = rho * t * area, Ir = rho * t * t * t / 12 * area;
  double res[2][3];
  for (int kind = 0; kind < 2; kind++) {
    csub_fe_model *m = NULL;
    csub_sparse *M = NULL;
    CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
    CHECK_OK(csub_fe_set_mass_kind(m, kind ? CSUB_FE_MASS_LUMPED : CSUB_FE_MASS_CONSISTENT));
    CHECK_OK(csub_fe_model_finalize(m));
    CHECK(csub_fe_set_mass_kind(m, CSUB_FE_MASS_LUMPED) == CSUB_EINVAL); /* after finalize */
    CHECK_OK(csub_fe_matrix_create(m, &M));
    CHECK_OK(csub_fe_mass(m, M));
    for (int r = 0; r < 3; r++) res[kind][r] = quad_form(m, M, csub_mesh_coordinates(mesh), r);
    if (kind) { /* lumped: no off-diagonal entries */
      double off = 0;
      for (csub_index c = 0; c < M->ncols; c++)
        for (csub_index q = M->colptr[c]; q < M->colptr[c + 1]; q++)
          if (M->rowind[q] != c) off += fabs(M->values[q]);
      CHECK(off == 0.0);
    }
    csub_sparse_free(&M);
    csub_fe_model_free(&m);
  }
  printf("test_fe_lumped: tube mass consistent %.9g lumped %.9g analytic %.9g kg\n", res[0][0],
         res[1][0], mass);
  printf("test_fe_lumped: tube Ixx consistent %.9g lumped %.9g analytic %.9g kg m^2\n", res[0][1],
         res[1][1], mass * R * R + Ir);
  printf("test_fe_lumped: tube Iyy consistent %.9g lumped %.9g analytic %.9g kg m^2\n", res[0][2],
         res[1][2], mass * (R * R / 2 + L * L / 12));
  CHECK_CLOSE(res[0][0], mass, 1e-12, 0);
  CHECK_CLOSE(res[1][0], res[0][0], 1e-12, 0);
  CHECK_CLOSE(res[1][1], mass * R * R + Ir, 1e-12, 0);
  /* consistent: the bilinear interpolation puts the wall on the chords, where the mean of
   * r² is R² (1 - (2/3) sin²(pi/n)) */
  const double sa = sin(M_PI / 24);
  CHECK_CLOSE(res[0][1], mass * R * R * (1 - 2.0 / 3.0 * sa * sa) + Ir, 1e-9, 0);
  CHECK(res[0][1] < res[1][1]);
  /* lumping along the axis loses m h²/12 of the L²/12 term: (1/40)² relative */
  CHECK_CLOSE(res[1][2], mass * (R * R / 2 + L * L / 12), 2e-3, 0);
  CHECK_CLOSE(res[0][2], mass * (R * R / 2 + L * L / 12), 5e-3, 0);
  csub_mesh_free(&mesh);
}

/* Cantilever beam_mixed, 20 elements, bending in x–y only: lumped (HRZ) frequencies below
 * the consistent ones and within 2 % of Euler–Bernoulli, beta_n L = 1.8751, 4.6941, 7.8548
 * (W. T. Thomson, Theory of Vibration with Applications, App. D.3 / Table 9.x). */
static void beam_cantilever(void)
{
  enum { NEL = 20 };
  const double L = 1.0, E = 210e9, rho = 7850, A = 1e-4, I = 1e-9;
  csub_real X[3 * (NEL + 1)];
  csub_index conn[2 * NEL];
  for (int i = 0; i <= NEL; i++) {
    X[3 * i] = L * i / NEL;
    X[3 * i + 1] = X[3 * i + 2] = 0;
  }
  for (int e = 0; e < NEL; e++) {
    conn[2 * e] = e;
    conn[2 * e + 1] = e + 1;
  }
  csub_fe_section s = {.young = E,
                       .poisson = 0.3,
                       .density = rho,
                       .area = A,
                       .iy = I,
                       .iz = I,
                       .torsion_j = 2 * I,
                       .orientation = {0, 1, 0}};
  const double beta[3] = {1.8751, 4.6941, 7.8548};
  const double c = sqrt(E * I / (rho * A * pow(L, 4))) / (2 * M_PI);
  double f[2][3];
  for (int kind = 0; kind < 2; kind++) {
    csub_fe_model *m = NULL;
    CHECK_OK(csub_fe_model_create_arrays(ctx, NEL + 1, X, NEL, 2, conn, "beam_mixed", &s, &m));
    CHECK_OK(csub_fe_set_mass_kind(m, kind ? CSUB_FE_MASS_LUMPED : CSUB_FE_MASS_CONSISTENT));
    csub_index all[NEL + 1];
    for (int i = 0; i <= NEL; i++) all[i] = i;
    CHECK_OK(csub_fe_clamp(m, all, 1, CSUB_FE_ALL));
    CHECK_OK(csub_fe_clamp(m, all, NEL + 1, CSUB_FE_UX | CSUB_FE_UZ | CSUB_FE_RX | CSUB_FE_RY));
    CHECK_OK(csub_fe_model_finalize(m));
    CHECK_OK(csub_fe_modes(m, 3, 0.0, f[kind], NULL));
    csub_fe_model_free(&m);
  }
  for (int i = 0; i < 3; i++) {
    const double fa = beta[i] * beta[i] * c;
    printf("test_fe_lumped: beam mode %d consistent %.6g lumped %.6g Thomson %.6g Hz\n", i + 1,
           f[0][i], f[1][i], fa);
    CHECK(f[1][i] < f[0][i]);
    CHECK_CLOSE(f[1][i], fa, 0.02, 0);
    CHECK_CLOSE(f[0][i], fa, 0.005, 0);
  }
}

/* Simply supported plate a x b (hard supports) with lumped mass: omega_mn =
 * pi² (m²/a² + n²/b²) sqrt(D/(rho t)) (Leissa, NASA SP-160, 1969, Sec. 4.1). The (1,1)
 * and (2,1) errors shrink with refinement, by about 4x per halving (O(h²)). */
static void plate(void)
{
  const double a = 1.0, b = 0.6, t = 0.01, E = 70e9, nu = 0.3, rho = 2700;
  const double D = E * t * t * t / (12 * (1 - nu * nu)), c = M_PI * sqrt(D / (rho * t)) / 2;
  const double fa[2] = {c * (1 / (a * a) + 1 / (b * b)), c * (4 / (a * a) + 1 / (b * b))};
  const int n1[3] = {10, 20, 40};
  double err[3][2];
  for (int lev = 0; lev < 3; lev++) {
    csub_mesh_spec spec = {
        .kind = CSUB_MESH_PLATE, .length = a, .width = b, .n1 = n1[lev], .n2 = n1[lev] * 3 / 5};
    csub_mesh *mesh = NULL;
    CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
    csub_fe_section s = {.young = E, .poisson = nu, .density = rho, .thickness = t};
    csub_fe_model *m = NULL;
    CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
    CHECK_OK(csub_fe_set_mass_kind(m, CSUB_FE_MASS_LUMPED));
    const char *sets[4] = {"x0", "x1", "y0", "y1"};
    for (int k = 0; k < 4; k++) {
      csub_index nn;
      const csub_index *idx = NULL;
      CHECK_OK(csub_mesh_node_set(mesh, sets[k], &nn, &idx));
      CHECK_OK(csub_fe_clamp(
          m, idx, nn, CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | (k < 2 ? CSUB_FE_RX : CSUB_FE_RY)));
    }
    CHECK_OK(csub_fe_model_finalize(m));
    double f[2];
    CHECK_OK(csub_fe_modes(m, 2, 0.0, f, NULL));
    for (int i = 0; i < 2; i++) err[lev][i] = fabs(f[i] / fa[i] - 1);
    printf("test_fe_lumped: plate %dx%d lumped f11 = %.6g (analytic %.6g), f21 = %.6g "
           "(analytic %.6g) Hz\n",
           spec.n1, spec.n2, f[0], fa[0], f[1], fa[1]);
    csub_fe_model_free(&m);
    csub_mesh_free(&mesh);
  }
  for (int i = 0; i < 2; i++) {
    CHECK(err[1][i] < 0.6 * err[0][i]);
    CHECK(err[2][i] < 0.6 * err[1][i]);
    CHECK(err[2][i] < 0.01);
  }
}

int main(void)
{
  csub_context_create(&ctx);
  free_tube();
  beam_cantilever();
  plate();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_lumped");
}
