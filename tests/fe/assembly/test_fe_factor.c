/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_factor on a small shell tangent (mixed half tube: clamped root, symmetry plane):
 * MUMPS' inertia against dense LAPACK (dsytrf), its solution against KLU's and dense
 * residuals, the det sign and ln|det| of both backends against each other; at rest the
 * negative count is exactly the number of stress unknowns (the stress block is negative
 * definite, the condensed stiffness positive definite: Haynsworth), and K − σM for a σ
 * between natural frequencies adds the modes below σ. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/factor.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "testlib.h"

static double urand(unsigned *s)
{
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / 16777216.0 - 0.5;
}

static csub_index factor_both(const csub_sparse *K, csub_index n_expect_neg, const char *what)
{
  const csub_index n = K->nrows;
  csub_factor *f[2] = {NULL, NULL};
  double *x[2], *b = malloc(n * sizeof *b), *r = malloc(n * sizeof *r);
  int sign[2] = {0, 0};
  double lad[2] = {0, 0};
  unsigned seed = 3;
  for (csub_index i = 0; i < n; ++i) b[i] = urand(&seed);
  for (int k = 0; k < 2; ++k) {
    csub_factor_options o;
    csub_factor_options_default(&o);
    o.backend = k == 0 ? CSUB_FACTOR_KLU : CSUB_FACTOR_MUMPS;
    o.kind = CSUB_FACTOR_SYMMETRIC_INDEFINITE;
    CHECK_OK(csub_factor_create(NULL, K, &o, &f[k]));
    CHECK_OK(csub_factor_factor(f[k], K));
    x[k] = malloc(n * sizeof *x[k]);
    memcpy(x[k], b, n * sizeof *b);
    CHECK_OK(csub_factor_solve(f[k], x[k], 1));
    CHECK_OK(csub_factor_det(f[k], &sign[k], &lad[k]));
    /* residual relative to |K||x| */
    csub_sparse_matvec(K, x[k], r);
    double res = 0, scale = 0;
    for (csub_index i = 0; i < n; ++i) res = fmax(res, fabs(r[i] - b[i]));
    for (csub_index j = 0; j < n; ++j)
      for (csub_index q = K->colptr[j]; q < K->colptr[j + 1]; ++q)
        scale = fmax(scale, fabs(K->values[q] * x[k][j]));
    printf("test_fe_factor: %s %-5s residual %.2e of %.2e, det sign %d, ln|det| %.10g\n", what,
           csub_factor_backend_name(o.backend), res, scale, sign[k], lad[k]);
    CHECK(res <= 1e-10 * scale);
  }
  double dx = 0, mx = 0;
  for (csub_index i = 0; i < n; ++i) {
    dx = fmax(dx, fabs(x[0][i] - x[1][i]));
    mx = fmax(mx, fabs(x[0][i]));
  }
  CHECK(dx <= 1e-8 * mx);
  CHECK(sign[0] == sign[1]);
  CHECK_CLOSE(lad[1], lad[0], 1e-10, 1e-8);
  csub_index neg = 0, zero = 0, pos = 0, nr = 0, zr = 0, pr = 0;
  CHECK(csub_factor_inertia(f[0], &neg, &zero, &pos) == CSUB_EUNAVAIL);
  CHECK_OK(csub_factor_inertia(f[1], &neg, &zero, &pos));
  /* the dense count's zero threshold is absolute (n·eps·max|A|), and the stress block is
   * 1e-18 of the stiffness block: count D K D instead, D = diag(|K_ii|^-1/2), the same
   * inertia by congruence */
  csub_sparse *Ks = NULL;
  CHECK_OK(csub_sparse_create_like(NULL, K, &Ks));
  double *d = malloc(n * sizeof *d);
  for (csub_index i = 0; i < n; ++i) {
    double kii = fabs(csub_sparse_get(K, i, i));
    d[i] = kii > 0 ? 1.0 / sqrt(kii) : 1.0;
  }
  for (csub_index j = 0; j < n; ++j)
    for (csub_index q = K->colptr[j]; q < K->colptr[j + 1]; ++q)
      Ks->values[q] = d[K->rowind[q]] * K->values[q] * d[j];
  CHECK_OK(csub_sparse_inertia_dense(NULL, Ks, &nr, &zr, &pr));
  csub_sparse_free(&Ks);
  free(d);
  printf("test_fe_factor: %s inertia (%lld, %lld, %lld), dense (%lld, %lld, %lld)\n", what,
         (long long)neg, (long long)zero, (long long)pos, (long long)nr, (long long)zr,
         (long long)pr);
  CHECK(neg == nr && zero == zr && pos == pr);
  CHECK(sign[1] == (neg % 2 ? -1 : 1));
  if (n_expect_neg >= 0) CHECK(neg == n_expect_neg);
  for (int k = 0; k < 2; ++k) {
    csub_factor_free(&f[k]);
    free(x[k]);
  }
  free(b);
  free(r);
  return neg;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 0.2,
                         .n_circ = 6,
                         .n_axial = 5,
                         .half = 1,
                         .grading = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = NULL;
  csub_fe_section sec = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 2e-3};
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &sec, &m));
  csub_index k;
  const csub_index *s;
  csub_mesh_node_set(mesh, "root", &k, &s);
  CHECK_OK(csub_fe_clamp(m, s, k, CSUB_FE_ALL));
  csub_mesh_node_set(mesh, "symmetry", &k, &s);
  CHECK_OK(csub_fe_symmetry_plane(m, s, k, 2));
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  csub_fe_counts c;
  csub_fe_counts_get(m, &c);
  csub_sparse *K = NULL, *M = NULL;
  CHECK_OK(csub_fe_matrix_create(m, &K));
  CHECK_OK(csub_fe_matrix_create(m, &M));
  double *z = calloc(n, sizeof *z);
  CHECK_OK(csub_fe_tangent(m, z, K));
  printf("test_fe_factor: %lld unknowns, %lld stresses\n", (long long)n, (long long)c.stress);
  factor_both(K, c.stress, "at rest ");
  /* a deformed state: the tangent stays symmetric (Hessian of the energy) */
  unsigned seed = 17;
  for (csub_index q = 0; q < csub_fe_n_points(m); q++)
    for (int d = 0; d < 6; d++) {
      csub_index i = csub_fe_dof_index(m, q, d);
      if (i >= 0) z[i] = (d < 3 ? 2e-3 : 2e-2) * urand(&seed);
    }
  CHECK_OK(csub_fe_tangent(m, z, K));
  factor_both(K, -1, "deformed");
  /* K − σ M at rest, σ above several natural frequencies squared */
  memset(z, 0, n * sizeof *z);
  CHECK_OK(csub_fe_tangent(m, z, K));
  CHECK_OK(csub_fe_mass(m, M));
  double kmax = 0, mmax = 0;
  for (csub_index q = 0; q < K->nnz; ++q) kmax = fmax(kmax, fabs(K->values[q]));
  for (csub_index q = 0; q < M->nnz; ++q) mmax = fmax(mmax, fabs(M->values[q]));
  CHECK_OK(csub_sparse_lincomb(K, 1.0, K, -0.3 * kmax / mmax, M));
  CHECK(factor_both(K, -1, "shifted ") >= c.stress + 2); /* modes below σ were counted */
  free(z);
  csub_sparse_free(&K);
  csub_sparse_free(&M);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_factor");
}
