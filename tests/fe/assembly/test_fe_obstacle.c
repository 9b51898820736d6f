/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linear shell obstacle course (MacNeal & Harder 1985, Finite Elem. Anal. Des. 1:3–20;
 * Belytschko et al. 1985, CMAME 51:221–258): Scordelis–Lo roof, pinched cylinder with end
 * diaphragms, pinched hemisphere with an 18° hole; two meshes each, error must decrease. */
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

static csub_fe_model *shell_model(const csub_mesh_spec *spec, csub_mesh **mesh, double E, double nu,
                                  double t)
{
  csub_fe_section s = {.young = E, .poisson = nu, .density = 1.0, .thickness = t};
  csub_fe_model *m = NULL;
  if (csub_mesh_generate(ctx, spec, mesh)) return NULL;
  if (csub_fe_model_create(ctx, *mesh, "shell_mixed", &s, &m)) return NULL;
  return m;
}

/* Scordelis–Lo roof: R = 25, L = 50, t = 0.25, E = 4.32e8, nu = 0, weight 90 per unit
 * area, 80° opening, rigid diaphragms at the curved ends. Quarter model; reference
 * vertical displacement at the midside of the free edge 0.3024 (MacNeal & Harder 1985). */
static double scordelis_lo(int n)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_PANEL,
                         .radius = 25,
                         .length = 50,
                         .angle = 80 * M_PI / 180,
                         .n_circ = n,
                         .n_axial = n,
                         .quarter = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = shell_model(&spec, &mesh, 4.32e8, 0.0, 0.25);
  csub_index k;
  const csub_index *s = set(mesh, "x0", &k);
  csub_fe_clamp(m, s, k, CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX); /* diaphragm */
  s = set(mesh, "midspan", &k);
  csub_fe_symmetry_plane(m, s, k, 0);
  s = set(mesh, "crown", &k);
  csub_fe_symmetry_plane(m, s, k, 1);
  csub_real q[3] = {0, 0, -90};
  CHECK_OK(csub_fe_add_surface_traction(m, NULL, 0, q));
  CHECK_OK(csub_fe_model_finalize(m));
  double *z = calloc(csub_fe_n_unknowns(m), sizeof *z);
  CHECK_OK(csub_fe_solve_linear(m, 1.0, z));
  s = set(mesh, "edge1_mid", &k);
  double w = -csub_fe_point_value(m, z, s[0], 2);
  free(z);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return w;
}

/* Pinched cylinder with end diaphragms: R = 300, L = 600, t = 3, E = 3e6, nu = 0.3, two
 * opposite unit loads at midspan; displacement under the load 1.8248e-5 (MacNeal & Harder
 * 1985). Octant model (panel of 180° opening, quarter), load P/4 at the crown. */
static double pinched_cylinder(int n)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_PANEL,
                         .radius = 300,
                         .length = 600,
                         .angle = M_PI,
                         .n_circ = n,
                         .n_axial = n,
                         .quarter = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = shell_model(&spec, &mesh, 3e6, 0.3, 3.0);
  csub_index k;
  const csub_index *s = set(mesh, "x0", &k);
  csub_fe_clamp(m, s, k, CSUB_FE_UY | CSUB_FE_UZ | CSUB_FE_RX);
  s = set(mesh, "midspan", &k);
  csub_fe_symmetry_plane(m, s, k, 0);
  s = set(mesh, "crown", &k);
  csub_fe_symmetry_plane(m, s, k, 1);
  s = set(mesh, "edge1", &k); /* p = 90°: the plane z = 0 */
  csub_fe_symmetry_plane(m, s, k, 2);
  s = set(mesh, "crown_mid", &k);
  csub_real P[6] = {0, 0, -0.25, 0, 0, 0};
  CHECK_OK(csub_fe_add_nodal_load(m, s[0], P));
  CHECK_OK(csub_fe_model_finalize(m));
  double *z = calloc(csub_fe_n_unknowns(m), sizeof *z);
  CHECK_OK(csub_fe_solve_linear(m, 1.0, z));
  double w = -csub_fe_point_value(m, z, s[0], 2);
  free(z);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return w;
}

/* Pinched hemisphere with an 18° hole: R = 10, t = 0.04, E = 6.825e7, nu = 0.3, radial
 * loads P = 2 alternating in sign at 90° on the equator. Quarter model: each load point
 * lies on a symmetry plane, so the quarter carries P/2 = 1 there. One uz fixed against
 * the rigid motion along the axis (the loads are horizontal). */
static double pinched_hemisphere(int n)
{
  csub_mesh_spec spec = {
      .kind = CSUB_MESH_HEMISPHERE, .radius = 10, .hole_angle = 18 * M_PI / 180, .n1 = n, .n2 = n};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = shell_model(&spec, &mesh, 6.825e7, 0.3, 0.04);
  csub_index k;
  const csub_index *s = set(mesh, "sym_xz", &k);
  csub_fe_symmetry_plane(m, s, k, 1);
  s = set(mesh, "sym_yz", &k);
  csub_fe_symmetry_plane(m, s, k, 0);
  s = set(mesh, "hole", &k);
  csub_fe_clamp(m, s, 1, CSUB_FE_UZ);
  const csub_index *ax = set(mesh, "equator_x", &k), *ay = set(mesh, "equator_y", &k);
  csub_real Px[6] = {1, 0, 0, 0, 0, 0}, Py[6] = {0, -1, 0, 0, 0, 0};
  CHECK_OK(csub_fe_add_nodal_load(m, ax[0], Px));
  CHECK_OK(csub_fe_add_nodal_load(m, ay[0], Py));
  CHECK_OK(csub_fe_model_finalize(m));
  double *z = calloc(csub_fe_n_unknowns(m), sizeof *z);
  CHECK_OK(csub_fe_solve_linear(m, 1.0, z));
  double ux = csub_fe_point_value(m, z, ax[0], 0), uy = csub_fe_point_value(m, z, ay[0], 1);
  /* symmetric problem: outward at x equals inward at y */
  CHECK_CLOSE(ux, -uy, 1e-6, 1e-12);
  free(z);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return ux;
}

static void study(const char *name, double (*fn)(int), int n1, int n2, double ref)
{
  double a = fn(n1), b = fn(n2);
  printf("test_fe_obstacle: %s: %dx%d = %.6g (%.2f%%), %dx%d = %.6g (%.2f%%), reference %.6g\n",
         name, n1, n1, a, 100 * (a / ref - 1), n2, n2, b, 100 * (b / ref - 1), ref);
  CHECK_CLOSE(b, ref, 0.02, 0);
  CHECK(fabs(b - ref) < fabs(a - ref));
}

int main(void)
{
  csub_context_create(&ctx);
  study("scordelis_lo", scordelis_lo, 8, 16, 0.3024);
  study("pinched_cylinder", pinched_cylinder, 16, 32, 1.8248e-5);
  /* 0.094 is MacNeal & Harder's reference; converged modern elements give about
   * 0.0924 (e.g. Simo, Fox & Rifai 1989), hence "0.093" in some sources: the 2 %
   * band about 0.094 contains both. */
  study("pinched_hemisphere", pinched_hemisphere, 8, 16, 0.094);
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_obstacle");
}
