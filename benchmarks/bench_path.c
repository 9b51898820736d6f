/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the path room: Newton iterations and wall time per converged path point on
 * an imperfect beam strut and on the 20x40 half tube. Prints `bench_path: key = value`. */
#include <stdio.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/path.h"

static int fe_force(void *u, const double *z, double *f) { return csub_fe_internal_force(u, z, f); }

static int fe_tangent(void *u, const double *z, csub_sparse *K)
{
  return csub_fe_tangent_values(u, z, K->values);
}

/* Trace max_points points of the finalized model's path and print the statistics. */
static int trace(csub_context *ctx, csub_fe_model *m, const char *label, double step0,
                 long max_points, csub_index monitor, double max_deflection)
{
  const csub_index n = csub_fe_n_unknowns(m);
  csub_fe_counts c;
  csub_index nnz;
  const csub_index *cp, *ri;
  csub_sparse *pat = NULL;
  csub_path *P = NULL;
  double *p = calloc((size_t)n, sizeof *p), *z0 = calloc((size_t)n, sizeof *z0);
  unsigned char *mask = calloc((size_t)n, 1);
  int rc = p && z0 && mask ? CSUB_OK : CSUB_ENOMEM;
  if (!rc) rc = csub_fe_counts_get(m, &c);
  if (!rc) rc = csub_fe_pattern(m, &nnz, &cp, &ri);
  if (!rc) rc = csub_sparse_create_csc(ctx, n, n, cp, ri, NULL, &pat);
  if (!rc) rc = csub_fe_load_vector(m, p);
  if (rc) goto done;
  for (csub_index e = 0; e < csub_fe_n_elements(m); e++)
    for (int k = 0; k < 8; k++) {
      csub_index i = csub_fe_stress_index(m, e, k);
      if (i >= 0) mask[i] = 1;
    }
  csub_path_problem pb = {.n = n,
                          .force = fe_force,
                          .tangent = fe_tangent,
                          .pattern = pat,
                          .load = p,
                          .n_stress = c.stress,
                          .stress_mask = mask,
                          .user = m};
  csub_path_options o = {.step0 = step0,
                         .max_points = max_points,
                         .inertia_max_n = -1,
                         .monitor_dof = monitor,
                         .max_deflection = max_deflection};
  rc = csub_path_create(ctx, &pb, &o, &P);
  if (rc) goto done;
  double t0 = csub_wall_seconds();
  rc = csub_path_start(P, z0, 0.0);
  csub_path_result r = {0};
  if (!rc) rc = csub_path_run(P, &r);
  const double t = csub_wall_seconds() - t0;
  if (rc) goto done;
  printf("bench_path: %s_unknowns = %lld\n", label, (long long)n);
  printf("bench_path: %s_points = %ld\n", label, r.n_points);
  printf("bench_path: %s_lambda_end = %.6g\n", label, r.lambda);
  printf("bench_path: %s_newton_per_point = %.3f\n", label,
         (double)r.newton_iters / (double)(r.n_points > 1 ? r.n_points - 1 : 1));
  printf("bench_path: %s_factorizations = %ld\n", label, r.factorizations);
  printf("bench_path: %s_failed_steps = %ld\n", label, r.failed_steps);
  printf("bench_path: %s_stop = %s\n", label, csub_path_stop_name(r.stop));
  printf("bench_path: %s_ms_per_point = %.3f\n", label,
         1e3 * t / (double)(r.n_points > 0 ? r.n_points : 1));
done:
  if (rc) fprintf(stderr, "bench_path: %s failed: %s\n", label, csub_context_last_error(ctx));
  csub_path_free(&P);
  csub_sparse_free(&pat);
  free(p);
  free(z0);
  free(mask);
  return rc;
}

/* Cantilever strut (20 beam_mixed elements) with a 1 % lateral tip force: a smooth,
 * nonlinear path through the buckling load. */
static int beam(csub_context *ctx)
{
  enum { NEL = 20 };
  csub_real X[3 * (NEL + 1)];
  csub_index conn[2 * NEL];
  for (int i = 0; i <= NEL; i++) {
    X[3 * i] = 1.0 * i / NEL;
    X[3 * i + 1] = X[3 * i + 2] = 0;
  }
  for (int e = 0; e < NEL; e++) {
    conn[2 * e] = e;
    conn[2 * e + 1] = e + 1;
  }
  csub_fe_section s = {.young = 2.1e11,
                       .poisson = 0.3,
                       .density = 7850,
                       .area = 1e-3,
                       .iy = 4e-9,
                       .iz = 1e-9,
                       .torsion_j = 2e-9,
                       .orientation = {0, 1, 0}};
  csub_fe_model *m = NULL;
  int rc = csub_fe_model_create_arrays(ctx, NEL + 1, X, NEL, 2, conn, "beam_mixed", &s, &m);
  const csub_index root = 0;
  const csub_real P[6] = {-1.0, 0.01, 0, 0, 0, 0};
  if (!rc) rc = csub_fe_clamp(m, &root, 1, CSUB_FE_ALL);
  if (!rc) rc = csub_fe_add_nodal_load(m, NEL, P);
  if (!rc) rc = csub_fe_model_finalize(m);
  /* up to a tip deflection of 0.3 L (moderate rotations) */
  if (!rc) rc = trace(ctx, m, "beam", 40.0, 200, csub_fe_dof_index(m, NEL, 1), 0.3);
  csub_fe_model_free(&m);
  return rc;
}

/* The paper-like half tube (n_circ 20, n_axial 40), clamped root, rigid tip section with
 * a transverse force along y (seed Fig. 5 load case). */
static int tube(csub_context *ctx)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 2.0,
                         .n_circ = 20,
                         .n_axial = 40,
                         .half = 1,
                         .grading = 1};
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 0.5e-3};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = NULL;
  int rc = csub_mesh_generate(ctx, &spec, &mesh);
  if (!rc) rc = csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m);
  csub_index k = 0, ref = -1;
  const csub_index *set = NULL;
  if (!rc) rc = csub_mesh_node_set(mesh, "symmetry", &k, &set);
  if (!rc) rc = csub_fe_symmetry_plane(m, set, k, 2);
  if (!rc) rc = csub_mesh_node_set(mesh, "root", &k, &set);
  if (!rc) rc = csub_fe_clamp(m, set, k, CSUB_FE_ALL);
  if (!rc) rc = csub_mesh_node_set(mesh, "tip", &k, &set);
  csub_real Xr[3] = {2.0, 0, 0}, P[6] = {0, 1.0, 0, 0, 0, 0};
  if (!rc) rc = csub_fe_add_rigid_section(m, set, k, Xr, &ref);
  if (!rc) rc = csub_fe_add_nodal_load(m, ref, P);
  if (!rc) rc = csub_fe_model_finalize(m);
  if (!rc) rc = trace(ctx, m, "tube20x40", 20.0, 6, -1, 0);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return rc;
}

int main(void)
{
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  csub_context_set_verbosity(ctx, getenv("BENCH_PATH_VERBOSE") ? 2 : 0);
  int rc = beam(ctx);
  int rc2 = getenv("BENCH_PATH_NO_TUBE") ? 0 : tube(ctx);
  csub_context_free(&ctx);
  return rc || rc2 ? 1 : 0;
}
