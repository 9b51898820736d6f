/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the fe room: tangent + residual assembly rate, linear solve and modes time
 * for the half tube (20x40 paper mesh, 4x and 16x finer). Prints `bench_fe: key = value`. */
#include <stdio.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"

static int run(csub_context *ctx, int nc, int na)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 2.0,
                         .n_circ = nc,
                         .n_axial = na,
                         .half = 1,
                         .grading = 1};
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 0.5e-3};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = NULL;
  csub_sparse *K = NULL;
  double *z = NULL, *f = NULL, freq[6];
  int rc = csub_mesh_generate(ctx, &spec, &mesh);
  if (!rc) rc = csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m);
  if (rc) goto done;
  csub_index k, ref;
  const csub_index *set;
  csub_mesh_node_set(mesh, "symmetry", &k, &set);
  csub_fe_symmetry_plane(m, set, k, 2);
  csub_mesh_node_set(mesh, "root", &k, &set);
  csub_fe_clamp(m, set, k, CSUB_FE_ALL);
  csub_mesh_node_set(mesh, "tip", &k, &set);
  csub_real Xr[3] = {2.0, 0, 0}, P[6] = {0, 100, 0, 0, 0, 0};
  csub_fe_add_rigid_section(m, set, k, Xr, &ref);
  csub_fe_add_nodal_load(m, ref, P);
  double t0 = csub_wall_seconds();
  if ((rc = csub_fe_model_finalize(m))) goto done;
  double t_fin = csub_wall_seconds() - t0;
  const csub_index n = csub_fe_n_unknowns(m), ne = csub_fe_n_elements(m);
  z = calloc(n, sizeof *z);
  f = calloc(n, sizeof *f);
  if ((rc = csub_fe_matrix_create(m, &K))) goto done;
  t0 = csub_wall_seconds();
  if ((rc = csub_fe_solve_linear(m, 1.0, z))) goto done;
  double t_lin = csub_wall_seconds() - t0;
  int reps = (int)(2e5 / ne) + 1;
  t0 = csub_wall_seconds();
  for (int r = 0; r < reps; r++) {
    csub_fe_tangent(m, z, K);
    csub_fe_internal_force(m, z, f);
  }
  double t_asm = (csub_wall_seconds() - t0) / reps;
  t0 = csub_wall_seconds();
  if ((rc = csub_fe_modes(m, 6, 0.0, freq, NULL))) goto done;
  double t_modes = csub_wall_seconds() - t0;
  printf("bench_fe: mesh = %dx%d, elements = %lld, unknowns = %lld\n", nc, na, (long long)ne,
         (long long)n);
  printf("bench_fe: finalize_s = %.4g\n", t_fin);
  printf("bench_fe: tangent_residual_elements_per_s = %.4g\n", ne / t_asm);
  printf("bench_fe: linear_solve_s = %.4g\n", t_lin);
  printf("bench_fe: modes6_s = %.4g, f1_hz = %.6g\n", t_modes, freq[0]);
done:
  if (rc) fprintf(stderr, "bench_fe: error = %s\n", csub_context_last_error(ctx));
  free(z);
  free(f);
  csub_sparse_free(&K);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return rc;
}

int main(void)
{
  csub_context *ctx = NULL;
  csub_context_create(&ctx);
  int rc = run(ctx, 20, 40);
  if (!rc) rc = run(ctx, 40, 80);
  if (!rc) rc = run(ctx, 80, 160);
  csub_context_free(&ctx);
  return rc ? 1 : 0;
}
