/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shell models vs analytic solutions: simply supported plate frequencies (Kirchhoff plate),
 * cantilever strip deflection and Euler buckling (beam theory), cantilever half-tube
 * frequencies (Euler–Bernoulli, Thomson App. D.3) with mode classification. */
#include <math.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;

static const csub_index *set(const csub_mesh *mesh, const char *name, csub_index *n)
{
  const csub_index *idx = NULL;
  *n = 0;
  if (csub_mesh_node_set(mesh, name, n, &idx)) fprintf(stderr, "no node set %s\n", name);
  return idx;
}

/* omega_mn = pi^2 (m^2/a^2 + n^2/b^2) sqrt(D / (rho t)), D = E t^3 / (12 (1 - nu^2))
 * (Leissa, Vibration of Plates, NASA SP-160, 1969, Sec. 4.1). Hard simple supports. */
static void plate_frequencies(void)
{
  const double a = 1.0, b = 0.6, t = 0.01, E = 70e9, nu = 0.3, rho = 2700;
  csub_mesh_spec spec = {.kind = CSUB_MESH_PLATE, .length = a, .width = b, .n1 = 30, .n2 = 18};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  csub_fe_section s = {.young = E, .poisson = nu, .density = rho, .thickness = t};
  csub_fe_model *m = NULL;
  CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
  csub_index k;
  const csub_index *e = set(mesh, "x0", &k);
  csub_fe_clamp(m, e, k, CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX);
  e = set(mesh, "x1", &k);
  csub_fe_clamp(m, e, k, CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX);
  e = set(mesh, "y0", &k);
  csub_fe_clamp(m, e, k, CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RY);
  e = set(mesh, "y1", &k);
  csub_fe_clamp(m, e, k, CSUB_FE_UX | CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RY);
  CHECK_OK(csub_fe_model_finalize(m));
  double f[5];
  CHECK_OK(csub_fe_modes(m, 5, 0.0, f, NULL));
  const double D = E * t * t * t / (12 * (1 - nu * nu)), c = M_PI * M_PI * sqrt(D / (rho * t));
  const int mn[5][2] = {{1, 1}, {2, 1}, {3, 1}, {1, 2}, {2, 2}};
  for (int i = 0; i < 5; i++) {
    double w = c * (mn[i][0] * mn[i][0] / (a * a) + mn[i][1] * mn[i][1] / (b * b));
    CHECK_CLOSE(f[i], w / (2 * M_PI), 0.02, 0);
    printf("test_fe_shell_verify: plate mode (%d,%d) f = %.5g Hz, analytic %.5g Hz\n", mn[i][0],
           mn[i][1], f[i], w / (2 * M_PI));
  }
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

/* Cantilever strip (nu = 0): tip deflection P L^3 / (3 E I) and Euler load
 * pi^2 E I / (4 L^2), I = b t^3 / 12; the tip is a rigid cross-section loaded at its
 * reference node. */
static void strip(void)
{
  const double L = 1.0, b = 0.1, t = 0.01, E = 70e9, I = b * t * t * t / 12;
  csub_mesh_spec spec = {.kind = CSUB_MESH_STRIP, .length = L, .width = b, .n1 = 20, .n2 = 2};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  csub_fe_section s = {.young = E, .poisson = 0.0, .density = 2700, .thickness = t};
  for (int pass = 0; pass < 2; pass++) {
    csub_fe_model *m = NULL;
    CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
    csub_index k, ref;
    const csub_index *e = set(mesh, "x0", &k);
    csub_fe_clamp(m, e, k, CSUB_FE_ALL);
    e = set(mesh, "x1", &k);
    csub_real Xr[3] = {L, b / 2, 0};
    CHECK_OK(csub_fe_add_rigid_section(m, e, k, Xr, &ref));
    csub_real P[6] = {pass ? -1.0 : 0, 0, pass ? 0 : 1.0, 0, 0, 0};
    CHECK_OK(csub_fe_add_nodal_load(m, ref, P));
    CHECK_OK(csub_fe_model_finalize(m));
    if (pass == 0) {
      double *z = calloc(csub_fe_n_unknowns(m), sizeof *z);
      CHECK_OK(csub_fe_solve_linear(m, 1.0, z));
      double w = csub_fe_point_value(m, z, ref, 2), want = L * L * L / (3 * E * I);
      printf("test_fe_shell_verify: strip tip deflection %.6g, beam theory %.6g\n", w, want);
      CHECK_CLOSE(w, want, 0.01, 0);
      CHECK_CLOSE(csub_fe_point_value(m, z, ref, 4), -L * L / (2 * E * I), 0.01, 0);
      free(z);
    } else {
      double lam[2];
      CHECK_OK(csub_fe_buckle(m, 2, lam, NULL));
      double want = M_PI * M_PI * E * I / (4 * L * L);
      printf("test_fe_shell_verify: strip euler load %.6g, analytic %.6g\n", lam[0], want);
      CHECK_CLOSE(lam[0], want, 0.01, 0);
      CHECK_CLOSE(lam[1], 9 * want, 0.03, 0); /* second Euler mode (3 pi / 2L)^2 */
    }
    csub_fe_model_free(&m);
  }
  csub_mesh_free(&mesh);
}

/* Half tube of the project (R = 0.05, t = 0.5 mm, L = 2, aluminium), root ring clamped,
 * symmetry z = 0, no tip mass: the bending modes in the x–y plane against Euler–Bernoulli
 * (beta_n L = 1.8751, 4.6941; Thomson App. D.3) with I = pi R^3 t, A = 2 pi R t. */
static void tube(void)
{
  const double R = 0.05, t = 0.5e-3, L = 2.0, E = 70e9, rho = 2700;
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = R,
                         .length = L,
                         .n_circ = 20,
                         .n_axial = 40,
                         .half = 1,
                         .grading = 1};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  csub_fe_section s = {.young = E, .poisson = 0.3, .density = rho, .thickness = t};
  csub_fe_model *m = NULL;
  CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
  csub_index k;
  const csub_index *e = set(mesh, "symmetry", &k);
  csub_fe_symmetry_plane(m, e, k, 2);
  e = set(mesh, "root", &k);
  csub_fe_clamp(m, e, k, CSUB_FE_ALL);
  CHECK_OK(csub_fe_model_finalize(m));
  const int nm = 6;
  const csub_index n = csub_fe_n_unknowns(m);
  double f[6], *shapes = malloc((size_t)n * nm * sizeof *shapes);
  CHECK_OK(csub_fe_modes(m, nm, 0.0, f, shapes));
  const double c = sqrt(E * (M_PI * R * R * R * t) / (rho * 2 * M_PI * R * t * pow(L, 4)));
  const double fb[2] = {1.8751 * 1.8751 * c / (2 * M_PI), 4.6941 * 4.6941 * c / (2 * M_PI)};
  int nb = 0, noval = 0;
  for (int i = 0; i < nm; i++) {
    csub_fe_mode_class cl;
    CHECK_OK(csub_fe_mode_classify(m, &shapes[(size_t)i * n], &cl));
    printf("test_fe_shell_verify: tube mode %d f = %.5g Hz %s (share %.2f)\n", i + 1, f[i],
           cl.label, cl.share);
    if (cl.kind == CSUB_FE_MODE_BENDING_XY && nb < 2) {
      /* mode 2 sits near the n = 2 shell modes, which soften it by a few per cent
       * against Euler–Bernoulli: 3 % there */
      CHECK_CLOSE(f[i], fb[nb], nb == 0 ? 0.02 : 0.03, 0);
      printf("test_fe_shell_verify: tube bending %d: %.5g Hz, beam theory %.5g Hz\n", nb + 1, f[i],
             fb[nb]);
      nb++;
    }
    if (cl.kind == CSUB_FE_MODE_SECTION && cl.wave_number == 2) noval++;
    CHECK(cl.kind != CSUB_FE_MODE_BENDING_XZ &&
          cl.kind != CSUB_FE_MODE_TORSION); /* excluded by symmetry */
  }
  CHECK(nb == 2);
  CHECK(noval >= 1);
  /* the first mode is the first beam bending mode */
  csub_fe_mode_class c0;
  csub_fe_mode_classify(m, shapes, &c0);
  CHECK(c0.kind == CSUB_FE_MODE_BENDING_XY && c0.share > 0.9);
  free(shapes);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

int main(void)
{
  csub_context_create(&ctx);
  plate_frequencies();
  strip();
  tube();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_shell_verify");
}
