/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of csub_factor's backends on the mixed half tube's static tangent (clamped
 * root, symmetry plane, rigid tip section; at rest and shifted by −σM so that some modes
 * are negative, as past a limit point): KLU (COLAMD, AMD) and MUMPS LDLᵀ, each factored
 * three times after the analysis (minimum), and one solve. Wall and process CPU seconds.
 * Usage: bench_factor [n_circ n_axial]...   (default: 8 16, 12 24, 20 40, 24 120)
 * Prints `bench_factor: key = value` lines (docs/la.md "Choosing the backend"). */
#include <stdio.h>
#include <stdlib.h>

#include "corosub/factor.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"

static void time_backend(const char *name, csub_factor_backend b, csub_factor_ordering ord,
                         const csub_sparse *K, double *rhs)
{
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = b;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  o.ordering = ord;
  csub_factor *f = NULL;
  double t0 = csub_wall_seconds(), c0 = csub_cpu_seconds();
  int rc = csub_factor_create(NULL, K, &o, &f);
  if (!rc) rc = csub_factor_factor(f, K);
  double t_first = csub_wall_seconds() - t0, c_first = csub_cpu_seconds() - c0, t_min = 1e300,
         c_min = 1e300;
  for (int r = 0; r < 3 && !rc; ++r) {
    t0 = csub_wall_seconds();
    c0 = csub_cpu_seconds();
    rc = csub_factor_factor(f, K);
    double t = csub_wall_seconds() - t0, c = csub_cpu_seconds() - c0;
    if (t < t_min) t_min = t;
    if (c < c_min) c_min = c;
  }
  t0 = csub_wall_seconds();
  if (!rc) rc = csub_factor_solve(f, rhs, 1);
  double t_solve = csub_wall_seconds() - t0;
  csub_index neg = -1;
  csub_factor_inertia(f, &neg, NULL, NULL);
  csub_factor_stats st;
  csub_factor_get_stats(f, &st);
  printf("bench_factor: n = %lld, backend = %s, status = %d, first_s = %.4f, first_cpu_s = %.4f, "
         "factor_s = %.4f, factor_cpu_s = %.4f, solve_s = %.4f, n_neg = %lld, nnz_factors = %.0f, "
         "delayed = %ld\n",
         (long long)K->nrows, name, rc, t_first, c_first, t_min, c_min, t_solve, (long long)neg,
         st.nnz_factors, st.n_delayed);
  fflush(stdout);
  csub_factor_free(&f);
}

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
  csub_sparse *K = NULL, *M = NULL;
  double *z = NULL, *rhs = NULL;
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
  csub_real Xr[3] = {2.0, 0, 0};
  csub_fe_add_rigid_section(m, set, k, Xr, &ref);
  if ((rc = csub_fe_model_finalize(m))) goto done;
  const csub_index n = csub_fe_n_unknowns(m);
  z = calloc(n, sizeof *z);
  rhs = malloc(n * sizeof *rhs);
  if ((rc = csub_fe_matrix_create(m, &K)) || (rc = csub_fe_matrix_create(m, &M))) goto done;
  if ((rc = csub_fe_tangent(m, z, K)) || (rc = csub_fe_mass(m, M))) goto done;
  for (int shifted = 0; shifted < 2; ++shifted) {
    if (shifted) { /* σ = (2π · 30 Hz)²: the lowest bending modes of the 2 m tube below it */
      const double w = 2 * 3.141592653589793 * 30.0;
      csub_sparse_lincomb(K, 1.0, K, -w * w, M);
    }
    printf("bench_factor: mesh = %dx%d, shifted = %d\n", nc, na, shifted);
    for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
    time_backend("mumps_amd", CSUB_FACTOR_MUMPS, CSUB_FACTOR_ORDERING_AMD, K, rhs);
    for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
    time_backend("klu_colamd", CSUB_FACTOR_KLU, CSUB_FACTOR_ORDERING_COLAMD, K, rhs);
    if (n < 40000) {
      for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
      time_backend("klu_amd", CSUB_FACTOR_KLU, CSUB_FACTOR_ORDERING_AMD, K, rhs);
    }
  }
done:
  free(z);
  free(rhs);
  csub_sparse_free(&K);
  csub_sparse_free(&M);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  return rc;
}

int main(int argc, char **argv)
{
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
  int rc = 0;
  if (argc >= 3) {
    for (int a = 1; a + 1 < argc && !rc; a += 2) rc = run(ctx, atoi(argv[a]), atoi(argv[a + 1]));
  } else {
    const int sizes[][2] = {{4, 8}, {8, 16}, {12, 24}, {20, 40}, {24, 120}};
    for (int s = 0; s < 5 && !rc; ++s) rc = run(ctx, sizes[s][0], sizes[s][1]);
  }
  if (rc) fprintf(stderr, "bench_factor: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return rc ? 1 : 0;
}
