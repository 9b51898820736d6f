/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_la: times sparse pattern build, block assembly and KLU factor/refactor/solve
 * on 2-D FE-like matrices (bilinear quads, 6 dofs per node).
 * Usage: bench_la [assembly_mesh=200] [klu_mesh=60] (elements per side). KLU
 * runs on a smaller mesh by default: it is not supernodal, and on a 200×200
 * mesh with 6 dofs per node (2.4e5 dofs) one factorization takes minutes here. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/sparse.h"

#define NDPN 6
#define NB (4 * NDPN)

/* Build and assemble on an nx×nx mesh; with do_klu also factor and solve.
 * Returns 0 on success. */
static int run(int nx, int do_klu)
{
  const int ny = nx, nnode = (nx + 1) * (ny + 1), nel = nx * ny;
  /* dofs: 6 per node; nodes on the edge x = 0 clamped (eliminated, index −1) */
  csub_index *dofmap = malloc(sizeof *dofmap * (size_t)nnode * NDPN), ndof = 0;
  for (int node = 0; node < nnode; ++node)
    for (int d = 0; d < NDPN; ++d) dofmap[node * NDPN + d] = node % (nx + 1) == 0 ? -1 : ndof++;
  csub_index *edofs = malloc(sizeof *edofs * (size_t)nel * NB);
  for (int ey = 0; ey < ny; ++ey)
    for (int ex = 0; ex < nx; ++ex) {
      int e = ey * nx + ex, base = ey * (nx + 1) + ex;
      int nodes[4] = {base, base + 1, base + nx + 2, base + nx + 1};
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < NDPN; ++d)
          edofs[(size_t)e * NB + a * NDPN + d] = dofmap[nodes[a] * NDPN + d];
    }
  /* element matrix: bilinear-quad Laplacian (unit square) ⊗ C, C = I + 0.1·11ᵀ (SPD) */
  static const double k4[16] = {4, -1, -2, -1, -1, 4, -1, -2, -2, -1, 4, -1, -1, -2, -1, 4};
  double ke[NB * NB];
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < NDPN; ++i)
        for (int j = 0; j < NDPN; ++j)
          ke[(a * NDPN + i) + NB * (b * NDPN + j)] = k4[a + 4 * b] / 6.0 * ((i == j) + 0.1);

  double t0 = csub_wall_seconds();
  csub_sparse_pattern *p = NULL;
  csub_sparse *A = NULL;
  if (csub_sparse_pattern_create(NULL, ndof, ndof, &p) != CSUB_OK) return 1;
  for (int e = 0; e < nel; ++e) csub_sparse_pattern_add_block(p, NB, edofs + (size_t)e * NB);
  if (csub_sparse_pattern_finalize(p, &A) != CSUB_OK) return 1;
  double t_pattern = csub_wall_seconds() - t0;

  t0 = csub_wall_seconds();
  csub_sparse_zero(A);
  for (int e = 0; e < nel; ++e) csub_sparse_add_block(A, NB, edofs + (size_t)e * NB, ke, 1.0);
  double t_asm_search = csub_wall_seconds() - t0;

  csub_index *maps = malloc(sizeof *maps * (size_t)nel * NB * NB);
  t0 = csub_wall_seconds();
  for (int e = 0; e < nel; ++e)
    csub_sparse_block_map(A, NB, edofs + (size_t)e * NB, maps + (size_t)e * NB * NB);
  double t_maps = csub_wall_seconds() - t0;
  t0 = csub_wall_seconds();
  csub_sparse_zero(A);
  for (int e = 0; e < nel; ++e)
    csub_sparse_add_block_mapped(A, NB, maps + (size_t)e * NB * NB, ke, 1.0);
  double t_asm_mapped = csub_wall_seconds() - t0;

  const char *tag = do_klu ? "klu_" : "";
  printf("bench_la: %smesh = %dx%d quads\n", tag, nx, ny);
  printf("bench_la: %sndof = %lld\n", tag, (long long)ndof);
  printf("bench_la: %snnz = %lld\n", tag, (long long)A->nnz);
  if (!do_klu) {
    printf("bench_la: pattern_time = %.4f s\n", t_pattern);
    printf("bench_la: assembly_search_time = %.4f s\n", t_asm_search);
    printf("bench_la: block_map_setup_time = %.4f s\n", t_maps);
    printf("bench_la: assembly_mapped_time = %.4f s\n", t_asm_mapped);
    printf("bench_la: assembly_search_over_mapped = %.2f\n", t_asm_search / t_asm_mapped);
    printf("bench_la: assembly_mapped_ns_per_entry = %.2f ns\n",
           1e9 * t_asm_mapped / ((double)nel * NB * NB));
    free(maps);
    csub_sparse_free(&A);
    csub_sparse_pattern_free(&p);
    free(edofs);
    free(dofmap);
    return 0;
  }
  csub_klu *k = NULL;
  t0 = csub_wall_seconds();
  if (csub_klu_create(NULL, A, &k) != CSUB_OK) return 1;
  double t_analyze = csub_wall_seconds() - t0;
  t0 = csub_wall_seconds();
  if (csub_klu_factor(k, A) != CSUB_OK) return 1;
  double t_factor = csub_wall_seconds() - t0;
  for (csub_index q = 0; q < A->nnz; ++q)
    A->values[q] *= 1.0 + 1e-3 * (double)(q % 7); /* new values */
  t0 = csub_wall_seconds();
  if (csub_klu_factor(k, A) != CSUB_OK) return 1;
  double t_refactor = csub_wall_seconds() - t0;

  double *x = malloc(sizeof *x * (size_t)ndof), *b = malloc(sizeof *b * (size_t)ndof);
  for (csub_index i = 0; i < ndof; ++i) x[i] = sin(0.001 * (double)i);
  csub_sparse_matvec(A, x, b);
  t0 = csub_wall_seconds();
  csub_klu_solve(k, b, 1);
  double t_solve = csub_wall_seconds() - t0;
  double err = 0, xn = 0;
  for (csub_index i = 0; i < ndof; ++i) {
    err = fmax(err, fabs(b[i] - x[i]));
    xn = fmax(xn, fabs(x[i]));
  }
  csub_klu_stats st;
  csub_klu_get_stats(k, &st);

  printf("bench_la: klu_analyze_time = %.4f s\n", t_analyze);
  printf("bench_la: klu_factor_time = %.4f s\n", t_factor);
  printf("bench_la: klu_refactor_time = %.4f s\n", t_refactor);
  printf("bench_la: klu_factor_over_refactor = %.2f\n", t_factor / t_refactor);
  printf("bench_la: klu_refactor_fallbacks = %ld\n", st.n_refactor_fallback);
  printf("bench_la: klu_solve_time = %.4f s\n", t_solve);
  printf("bench_la: solve_rel_error = %.3e\n", err / xn);

  free(x);
  free(b);
  free(maps);
  csub_klu_free(&k);
  csub_sparse_free(&A);
  csub_sparse_pattern_free(&p);
  free(edofs);
  free(dofmap);
  return err / xn < 1e-6 ? 0 : 2;
}

int main(int argc, char **argv)
{
  int n_asm = argc > 1 ? atoi(argv[1]) : 200;
  int n_klu = argc > 2 ? atoi(argv[2]) : 60;
  if (n_asm < 1) n_asm = 200;
  if (n_klu < 1) n_klu = 60;
  int st = run(n_asm, 0);
  return st ? st : run(n_klu, 1);
}
