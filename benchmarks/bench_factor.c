/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of csub_factor's backends on the mixed half tube's static tangent (clamped
 * root, symmetry plane, rigid tip section; at rest and shifted by −σM so that some modes
 * are negative, as past a limit point): KLU (COLAMD, AMD) and MUMPS LDLᵀ, each factored
 * three times after the analysis (minimum), and solved three times (minimum). Wall and
 * process CPU seconds.
 * Usage: bench_factor [--grading G] [--mumps-only] [n_circ n_axial]...   (default: 8 16,
 * 12 24, 20 40, 24 120; G, the tip/root element length ratio, applies to the meshes after
 * it; --mumps-only skips KLU)
 * Prints `bench_factor: key = value` lines (docs/la.md "Choosing the backend").
 * In a CSUB_MPI build under `mpirun -n N` (N > 1) only MUMPS is timed, on MPI_COMM_WORLD,
 * every rank assembling the same matrix (as `mpirun corosub path` does); cpu_s is then the
 * sum over the ranks, factor_cpu_rank_s the busiest rank's, the wall times the slowest
 * rank's, and rank 0 prints (docs/la.md "MUMPS on MPI"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/factor.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#ifdef CSUB_HAVE_MPI_MUMPS
#include <mpi.h>
#endif

static int n_ranks = 1, my_rank = 0; /* mpirun -n N with the parallel MUMPS */
static int mumps_only;

/* The sum (cpu) or the maximum (wall) over the ranks, on every rank. */
static double over_ranks(double x, int sum)
{
#ifdef CSUB_HAVE_MPI_MUMPS
  double y = x;
  if (n_ranks > 1) MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, sum ? MPI_SUM : MPI_MAX, MPI_COMM_WORLD);
  return y;
#else
  (void)sum;
  return x;
#endif
}

static void time_backend(csub_context *ctx, const char *name, csub_factor_backend b,
                         csub_factor_ordering ord, const csub_sparse *K, double *rhs)
{
  /* under mpirun KLU would only repeat itself on every rank */
  if ((n_ranks > 1 || mumps_only) && b != CSUB_FACTOR_MUMPS) return;
  csub_factor_options o;
  csub_factor_options_default(&o);
  o.backend = b;
  o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
  o.ordering = ord;
  csub_factor *f = NULL;
  double t0 = csub_wall_seconds(), c0 = csub_cpu_seconds();
  int rc = csub_factor_create(ctx, K, &o, &f);
  if (!rc) rc = csub_factor_factor(f, K);
  double t_first = over_ranks(csub_wall_seconds() - t0, 0);
  double c_first = over_ranks(csub_cpu_seconds() - c0, 1);
  double t_min = 1e300, c_min = 1e300, c_rank = 1e300; /* c_rank: the busiest rank's CPU */
  for (int r = 0; r < 3 && !rc; ++r) {
    t0 = csub_wall_seconds();
    c0 = csub_cpu_seconds();
    rc = csub_factor_factor(f, K);
    double mine = csub_cpu_seconds() - c0, t = over_ranks(csub_wall_seconds() - t0, 0);
    double c = over_ranks(mine, 1), cr = over_ranks(mine, 0);
    if (cr < c_rank) c_rank = cr;
    if (t < t_min) t_min = t;
    if (c < c_min) c_min = c;
  }
  double t_solve = 1e300, c_solve = 1e300, c_solve_rank = 1e300; /* minimum of 3 */
  for (int r = 0; r < 3 && !rc; ++r) {
    t0 = csub_wall_seconds();
    c0 = csub_cpu_seconds();
    rc = csub_factor_solve(f, rhs, 1);
    double mine = csub_cpu_seconds() - c0, t = over_ranks(csub_wall_seconds() - t0, 0);
    double c = over_ranks(mine, 1), cr = over_ranks(mine, 0);
    if (t < t_solve) t_solve = t;
    if (c < c_solve) c_solve = c;
    if (cr < c_solve_rank) c_solve_rank = cr;
  }
  csub_index neg = -1;
  csub_factor_inertia(f, &neg, NULL, NULL);
  csub_factor_stats st;
  csub_factor_get_stats(f, &st);
  if (my_rank == 0)
    printf("bench_factor: n = %lld, backend = %s, ranks = %d, status = %d, first_s = %.4f, "
           "first_cpu_s = %.4f, factor_s = %.4f, factor_cpu_s = %.4f, factor_cpu_rank_s = %.4f, "
           "solve_s = %.4f, solve_cpu_s = %.4f, solve_cpu_rank_s = %.4f, n_neg = %lld, "
           "nnz_factors = %.0f, delayed = %ld\n",
           (long long)K->nrows, name, n_ranks, rc, t_first, c_first, t_min, c_min, c_rank, t_solve,
           c_solve, c_solve_rank, (long long)neg, st.nnz_factors, st.n_delayed);
  fflush(stdout);
  csub_factor_free(&f);
}

static int run(csub_context *ctx, int nc, int na, double grading)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 2.0,
                         .n_circ = nc,
                         .n_axial = na,
                         .half = 1,
                         .grading = grading};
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
    if (my_rank == 0)
      printf("bench_factor: mesh = %dx%d@%g, unknowns = %lld, shifted = %d\n", nc, na, grading,
             (long long)n, shifted);
    for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
    time_backend(ctx, "mumps_amd", CSUB_FACTOR_MUMPS, CSUB_FACTOR_ORDERING_AMD, K, rhs);
    for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
    time_backend(ctx, "klu_colamd", CSUB_FACTOR_KLU, CSUB_FACTOR_ORDERING_COLAMD, K, rhs);
    if (n < 40000) {
      for (csub_index i = 0; i < n; ++i) rhs[i] = 1.0;
      time_backend(ctx, "klu_amd", CSUB_FACTOR_KLU, CSUB_FACTOR_ORDERING_AMD, K, rhs);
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
#ifdef CSUB_HAVE_MPI_MUMPS
  if (getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK")) {
    int provided;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_MULTIPLE, &provided);
    MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
    MPI_Comm_rank(MPI_COMM_WORLD, &my_rank);
  }
#endif
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx)) return 1;
#ifdef CSUB_HAVE_MPI_MUMPS
  if (n_ranks > 1) csub_context_set_comm(ctx, (int)MPI_Comm_c2f(MPI_COMM_WORLD));
#endif
  int rc = 0, a = 1, meshes = 0;
  double grading = 1;
  while (a < argc && !rc) {
    if (strcmp(argv[a], "--mumps-only") == 0) {
      mumps_only = 1;
      a += 1;
      continue;
    }
    if (strcmp(argv[a], "--grading") == 0 && a + 1 < argc) {
      grading = atof(argv[a + 1]);
    } else if (a + 1 < argc) {
      rc = run(ctx, atoi(argv[a]), atoi(argv[a + 1]), grading);
      meshes++;
    } else {
      break;
    }
    a += 2;
  }
  const int sizes[][2] = {{4, 8}, {8, 16}, {12, 24}, {20, 40}, {24, 120}};
  for (int k = 0; meshes == 0 && k < 5 && !rc; ++k)
    rc = run(ctx, sizes[k][0], sizes[k][1], grading);
  if (rc) fprintf(stderr, "bench_factor: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
#ifdef CSUB_HAVE_MPI_MUMPS
  if (n_ranks > 1) MPI_Finalize();
#endif
  return rc ? 1 : 0;
}
