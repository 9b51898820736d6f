/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Follower pressure: load stiffness vs finite differences of the deformed-surface forces,
 * its symmetry on a closed ring (conservative load), and ring buckling under external
 * pressure, follower 3D/R³ vs dead 4D/R³ (Timoshenko & Gere, Theory of Elastic
 * Stability, 2nd ed., 1961, Sec. 7.5 and 7.6); nonlinear statics of the slightly
 * imperfect ring against the amplification factor 1/(1 − p/p_cr) (ibid., Sec. 1.11). */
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

/* Cantilever tube 8 x 4, rigid tip section (slave transform), random state: K_L v against
 * the central difference of f_p (exact for f_p quadratic in u up to round-off). */
static void finite_differences(void)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 0.3,
                         .n_circ = 8,
                         .n_axial = 4,
                         .grading = 1};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 1e-3};
  csub_fe_model *m = NULL;
  CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
  csub_index k, ref;
  const csub_index *e = set(mesh, "root", &k);
  CHECK_OK(csub_fe_clamp(m, e, k, CSUB_FE_ALL));
  e = set(mesh, "tip", &k);
  const csub_real Xr[3] = {0.3, 0, 0};
  CHECK_OK(csub_fe_add_rigid_section(m, e, k, Xr, &ref));
  CHECK_OK(csub_fe_add_follower_pressure(m, NULL, 0, 2.5e5));
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  csub_real *z = malloc((size_t)n * sizeof *z), *v = malloc((size_t)n * sizeof *v);
  csub_real *fp = malloc((size_t)n * sizeof *fp), *fm = malloc((size_t)n * sizeof *fm);
  csub_real *kv = malloc((size_t)n * sizeof *kv), *p = malloc((size_t)n * sizeof *p);
  srand(7);
  for (csub_index i = 0; i < n; i++) {
    z[i] = 0.01 * (2.0 * rand() / RAND_MAX - 1);
    v[i] = 2.0 * rand() / RAND_MAX - 1;
  }
  /* f_p(0) is the follower part of the reference load vector */
  csub_real *z0 = calloc((size_t)n, sizeof *z0);
  CHECK_OK(csub_fe_follower_force(m, z0, fp));
  CHECK_OK(csub_fe_load_vector(m, p));
  double dmax = 0, pmax = 0;
  for (csub_index i = 0; i < n; i++) {
    dmax = fmax(dmax, fabs(fp[i] - p[i]));
    pmax = fmax(pmax, fabs(p[i]));
  }
  CHECK(pmax > 0 && dmax <= 1e-12 * pmax);
  csub_sparse *KL = NULL;
  CHECK_OK(csub_fe_matrix_create(m, &KL));
  CHECK_OK(csub_fe_load_stiffness(m, z, KL));
  csub_sparse_matvec(KL, v, kv);
  const double h = 1e-4;
  for (csub_index i = 0; i < n; i++) z0[i] = z[i] + h * v[i];
  CHECK_OK(csub_fe_follower_force(m, z0, fp));
  for (csub_index i = 0; i < n; i++) z0[i] = z[i] - h * v[i];
  CHECK_OK(csub_fe_follower_force(m, z0, fm));
  double num = 0, den = 0;
  for (csub_index i = 0; i < n; i++) {
    double d = (fp[i] - fm[i]) / (2 * h);
    num = fmax(num, fabs(d - kv[i]));
    den = fmax(den, fabs(d));
  }
  printf("test_fe_follower: |K_L v - FD| / |FD| = %.3g\n", num / den);
  CHECK(den > 0 && num <= 1e-8 * den);
  csub_sparse_free(&KL);
  free(z);
  free(v);
  free(fp);
  free(fm);
  free(kv);
  free(p);
  free(z0);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

/* Ring slice (plane strain): tube of radius R, one element of length Ls along x, both end
 * rings on symmetry planes x = const (ux, ry, rz fixed); rigid-body motion in the y–z plane
 * removed by tangential supports at 0, 90, 180, 270 degrees, which the n = 2 mode
 * w ∝ cos 2θ does not move. External pressure p (per unit area). */
static csub_fe_model *ring(const csub_mesh *mesh, double sign, int follower, double eps)
{
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 0.01};
  csub_fe_model *m = NULL;
  CHECK_OK(csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m));
  const char *ends[2] = {"root", "tip"};
  for (int j = 0; j < 2; j++) {
    csub_index k;
    const csub_index *e = set(mesh, ends[j], &k);
    CHECK_OK(csub_fe_symmetry_plane(m, e, k, 0));
    for (csub_index i = 0; i < k; i++) {
      const csub_real *X = &csub_mesh_coordinates(mesh)[3 * e[i]];
      if (fabs(X[2]) < 1e-9) CHECK_OK(csub_fe_clamp(m, &e[i], 1, CSUB_FE_UZ));
      if (fabs(X[1]) < 1e-9) CHECK_OK(csub_fe_clamp(m, &e[i], 1, CSUB_FE_UY));
    }
  }
  if (eps != 0) /* imperfection: radial nodal loads eps cos 2θ (n = 2 only) */
    for (csub_index i = 0; i < csub_mesh_n_nodes(mesh); i++) {
      const csub_real *X = &csub_mesh_coordinates(mesh)[3 * i];
      const double th = atan2(X[2], X[1]), c = eps * cos(2 * th);
      const csub_real F[6] = {0, c * cos(th), c * sin(th), 0, 0, 0};
      CHECK_OK(csub_fe_add_nodal_load(m, i, F));
    }
  if (follower)
    CHECK_OK(csub_fe_add_follower_pressure(m, NULL, 0, sign));
  else
    CHECK_OK(csub_fe_add_pressure(m, NULL, 0, sign));
  CHECK_OK(csub_fe_model_finalize(m));
  return m;
}

/* n = 2 amplitude (w(0) − w(90°))/2 of the radial displacement on the root ring. */
static double n2_amplitude(const csub_fe_model *m, const csub_mesh *mesh, const csub_real *z)
{
  csub_index k;
  const csub_index *e = set(mesh, "root", &k);
  double w0 = 0, w90 = 0;
  for (csub_index i = 0; i < k; i++) {
    const csub_real *X = &csub_mesh_coordinates(mesh)[3 * e[i]];
    if (fabs(X[2]) < 1e-9 && X[1] > 0) w0 = csub_fe_point_value(m, z, e[i], 1);
    if (fabs(X[1]) < 1e-9 && X[2] > 0) w90 = csub_fe_point_value(m, z, e[i], 2);
  }
  return 0.5 * (w0 - w90);
}

/* Nonlinear statics (KINSOL, with the follower terms in residual and tangent) of the ring
 * with a small n = 2 imperfection load at 60 % of the follower critical pressure: the n = 2
 * amplitude grows by 1/(1 − p/p_cr) over the linear one, with the p_cr of the load kind
 * (2.5 follower, 1.82 dead): a dead-load residual or a missing load stiffness fails. */
static void imperfect(const csub_mesh *mesh, double sign)
{
  double amp[2];
  for (int follower = 0; follower < 2; follower++) {
    csub_fe_model *m = ring(mesh, sign, follower, 1e-3 * 0.0049);
    const csub_index n = csub_fe_n_unknowns(m);
    double lam[1];
    CHECK_OK(csub_fe_buckle(m, 1, lam, NULL));
    csub_real *zl = malloc((size_t)n * sizeof *zl), *z = calloc((size_t)n, sizeof *z);
    const double load = 0.6 * 3 * 70e9 * 1e-6 / (12 * (1 - 0.09)); /* 0.6 × 3D/R³ */
    CHECK_OK(csub_fe_solve_linear(m, load, zl));
    csub_fe_static_stats st;
    csub_fe_static_options o = {.n_steps = 6};
    CHECK_OK(csub_fe_solve_static(m, load, &o, z, &st));
    amp[follower] = n2_amplitude(m, mesh, z) / n2_amplitude(m, mesh, zl);
    const double want = 1 / (1 - load / lam[0]);
    printf("test_fe_follower: imperfect ring, %s pressure at %.4g Pa: n = 2 amplification %.4f, "
           "1/(1 - p/p_cr) = %.4f (p_cr = %.6g Pa), %ld Newton iterations in %d steps\n",
           follower ? "follower" : "dead", load, amp[follower], want, lam[0], st.newton_iters,
           st.steps);
    CHECK_CLOSE(amp[follower], want, 0.005, 0);
    free(zl);
    free(z);
    csub_fe_model_free(&m);
  }
  CHECK(amp[1] > 1.2 * amp[0]);
}

static void ring_buckling(void)
{
  const double R = 1.0, t = 0.01, E = 70e9, nu = 0.3;
  const double D = E * t * t * t / (12 * (1 - nu * nu));
  csub_mesh_spec spec = {
      .kind = CSUB_MESH_TUBE, .radius = R, .length = 0.1, .n_circ = 64, .n_axial = 1, .grading = 1};
  csub_mesh *mesh = NULL;
  CHECK_OK(csub_mesh_generate(ctx, &spec, &mesh));
  /* which sign of p pushes inwards: look at the load on the node at (y, z) = (R, 0) */
  csub_fe_model *m = ring(mesh, 1.0, 1, 0);
  const csub_index n = csub_fe_n_unknowns(m);
  csub_real *p = malloc((size_t)n * sizeof *p);
  CHECK_OK(csub_fe_load_vector(m, p));
  double sign = 0;
  for (csub_index i = 0; i < csub_fe_n_nodes(m); i++) {
    csub_real X[3];
    csub_fe_point_coords(m, i, X);
    csub_index d = csub_fe_dof_index(m, i, 1);
    if (fabs(X[2]) < 1e-9 && X[1] > 0 && d >= 0) sign = p[d] > 0 ? -1.0 : 1.0;
  }
  CHECK(sign != 0);
  /* closed ring, edges held axially: the follower load is conservative, K_L symmetric */
  csub_sparse *KL = NULL;
  csub_real *z0 = calloc((size_t)n, sizeof *z0);
  CHECK_OK(csub_fe_matrix_create(m, &KL));
  CHECK_OK(csub_fe_load_stiffness(m, z0, KL));
  double asym = 0, kmax = 0;
  for (csub_index c = 0; c < KL->ncols; c++)
    for (csub_index q = KL->colptr[c]; q < KL->colptr[c + 1]; q++) {
      csub_index r = KL->rowind[q], q2 = KL->colptr[r];
      while (KL->rowind[q2] != c) q2++;
      asym = fmax(asym, fabs(KL->values[q] - KL->values[q2]));
      kmax = fmax(kmax, fabs(KL->values[q]));
    }
  printf("test_fe_follower: ring |K_L - K_Lᵀ|max / |K_L|max = %.3g\n", asym / kmax);
  CHECK(kmax > 0 && asym <= 1e-12 * kmax);
  csub_sparse_free(&KL);
  free(z0);
  free(p);
  csub_fe_model_free(&m);

  /* buckling: follower 3D/R³ (Sec. 7.5, pressure normal to the deformed ring; the long
   * tube's plane strain p_cr = E t³ / (4 (1 − ν²) R³)), dead 4D/R³ (Sec. 7.6: load keeping
   * its direction) */
  const double want[2] = {4 * D / (R * R * R), 3 * D / (R * R * R)};
  for (int follower = 0; follower < 2; follower++) {
    m = ring(mesh, sign, follower, 0);
    double lam[2];
    CHECK_OK(csub_fe_buckle(m, 2, lam, NULL));
    printf("test_fe_follower: ring %s pressure p_cr = %.6g Pa (%.4f D/R^3), classical %.6g Pa; "
           "second %.6g Pa\n",
           follower ? "follower" : "dead", lam[0], lam[0] * R * R * R / D, want[follower], lam[1]);
    CHECK_CLOSE(lam[0], want[follower], 0.01, 0); /* 64 facets: +0.5 % */
    csub_fe_model_free(&m);
  }
  imperfect(mesh, sign);
  csub_mesh_free(&mesh);
}

int main(void)
{
  csub_context_create(&ctx);
  finite_differences();
  ring_buckling();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_follower");
}
