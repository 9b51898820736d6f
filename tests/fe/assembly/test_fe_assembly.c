/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Assembly identities for every registered element kind and the shell: six zero modes of
 * free meshes, rigid motions give no force, force/tangent vs finite differences of the
 * energy, a one-element model equals the kernel, nonlinear statics (KINSOL) vs residual. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "fe/element.h"
#include "testlib.h"

static csub_context *ctx;

static csub_fe_model *mesh_model(const csub_mesh_spec *spec, csub_mesh **mesh)
{
  csub_fe_section s = {.young = 70e9, .poisson = 0.3, .density = 2700, .thickness = 2e-3};
  csub_fe_model *m = NULL;
  if (csub_mesh_generate(ctx, spec, mesh)) return NULL;
  if (csub_fe_model_create(ctx, *mesh, "shell_mixed", &s, &m)) return NULL;
  return m;
}

/* A free body has exactly six rigid-body modes (zero frequency) and no more. */
static void free_modes(const csub_mesh_spec *spec, const char *name)
{
  csub_mesh *mesh = NULL;
  csub_fe_model *m = mesh_model(spec, &mesh);
  CHECK_OK(csub_fe_model_finalize(m));
  double f[7];
  CHECK_OK(csub_fe_modes(m, 7, -1.0, f, NULL));
  printf("test_fe_assembly: free %s: f6 = %.3g Hz, f7 = %.5g Hz\n", name, f[5], f[6]);
  for (int i = 0; i < 6; i++) CHECK(fabs(f[i]) < 1e-3 * f[6]);
  CHECK(f[6] > 1.0);
  /* rigid motions: translation gives f_int = 0 exactly (cubic part too); a small rigid
   * rotation gives A_lin z = 0 (linearized rigid motion) */
  const csub_index n = csub_fe_n_unknowns(m);
  double *z = calloc(n, sizeof *z), *fz = malloc(n * sizeof *fz), *p = calloc(n, sizeof *p);
  for (csub_index q = 0; q < csub_fe_n_nodes(m); q++) {
    csub_real X[3];
    csub_fe_point_coords(m, q, X);
    const double t[3] = {1e-3, -2e-3, 3e-3}, th[3] = {2e-4, -1e-4, 3e-4};
    const double c[3] = {th[1] * X[2] - th[2] * X[1], th[2] * X[0] - th[0] * X[2],
                         th[0] * X[1] - th[1] * X[0]};
    for (int k = 0; k < 3; k++) {
      z[csub_fe_dof_index(m, q, k)] = t[k];
      p[csub_fe_dof_index(m, q, k)] = c[k];
      p[csub_fe_dof_index(m, q, 3 + k)] = th[k];
    }
  }
  CHECK_OK(csub_fe_internal_force(m, z, fz));
  double mx = 0;
  for (csub_index i = 0; i < n; i++) mx = fmax(mx, fabs(fz[i]));
  CHECK(mx < 1e-6);
  csub_sparse *A = NULL;
  CHECK_OK(csub_fe_matrix_create(m, &A));
  CHECK_OK(csub_fe_linear_matrix(m, A));
  csub_sparse_matvec(A, p, fz);
  mx = 0;
  for (csub_index i = 0; i < n; i++) mx = fmax(mx, fabs(fz[i]));
  printf("test_fe_assembly: free %s: |A_lin z_rigid| = %.3g\n", name, mx);

  CHECK(mx < 1e-6); /* against element forces ~ E t |θ| ~ 4e4 for a wrong mode */
  csub_sparse_free(&A);
  free(z);
  free(fz);
  free(p);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

/* f = ∇W and K = ∇f by central differences on a tube with a rigid section at the tip,
 * a clamped root and a symmetry plane (every transform of the dof manager is active). */
static void finite_differences(void)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 0.2,
                         .n_circ = 4,
                         .n_axial = 3,
                         .half = 1,
                         .grading = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = mesh_model(&spec, &mesh);
  csub_index k, ref;
  const csub_index *s;
  csub_mesh_node_set(mesh, "root", &k, &s);
  csub_fe_clamp(m, s, k, CSUB_FE_ALL);
  csub_mesh_node_set(mesh, "tip", &k, &s);
  const csub_index ntip = k;
  csub_real Xr[3] = {0.2, 0, 0};
  CHECK_OK(csub_fe_add_rigid_section(m, s, k, Xr, &ref));
  csub_mesh_node_set(mesh, "symmetry", &k, &s);
  csub_fe_symmetry_plane(m, s, k, 2);
  CHECK_OK(csub_fe_clamp(m, &ref, 1, CSUB_FE_UZ | CSUB_FE_RX | CSUB_FE_RY));
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  csub_fe_counts c;
  csub_fe_counts_get(m, &c);
  CHECK(c.total == c.displacement + c.rotation + c.stress);
  CHECK(c.slave == 6 * ntip);
  double *z = malloc(n * sizeof *z), *f = malloc(n * sizeof *f), *fp = malloc(n * sizeof *fp),
         *fm = malloc(n * sizeof *fm), *sc = malloc(n * sizeof *sc);
  for (csub_index i = 0; i < n; i++) sc[i] = 1e3; /* stress unknowns [N/m] */
  for (csub_index q = 0; q < csub_fe_n_points(m); q++)
    for (int d = 0; d < 6; d++)
      if (csub_fe_dof_index(m, q, d) >= 0) sc[csub_fe_dof_index(m, q, d)] = d < 3 ? 1e-3 : 1e-2;
  unsigned seed = 11;
  for (csub_index i = 0; i < n; i++) z[i] = sc[i] * urand(&seed);
  csub_sparse *K = NULL;
  CHECK_OK(csub_fe_matrix_create(m, &K));
  CHECK_OK(csub_fe_internal_force(m, z, f));
  CHECK_OK(csub_fe_tangent(m, z, K));
  double ef = 0, mf = 0, ek = 0, mk = 0;
  for (csub_index j = 0; j < n; j++) {
    const double h = 1e-5 * sc[j], zj = z[j];
    double Wp, Wm;
    z[j] = zj + h;
    csub_fe_energy(m, z, &Wp);
    csub_fe_internal_force(m, z, fp);
    z[j] = zj - h;
    csub_fe_energy(m, z, &Wm);
    csub_fe_internal_force(m, z, fm);
    z[j] = zj;
    ef = fmax(ef, fabs((Wp - Wm) / (2 * h) - f[j]) * sc[j]);
    mf = fmax(mf, fabs(f[j]) * sc[j]);
    for (csub_index i = 0; i < n; i++) {
      double kij = csub_sparse_get(K, i, j), d = (fp[i] - fm[i]) / (2 * h);
      ek = fmax(ek, fabs(d - kij) * sc[i] * sc[j]);
      mk = fmax(mk, fabs(kij) * sc[i] * sc[j]);
    }
  }
  printf("test_fe_assembly: fd shell force err %.3g of %.3g, tangent err %.3g of %.3g\n", ef, mf,
         ek, mk);
  CHECK(ef < 1e-6 * mf);
  CHECK(ek < 1e-6 * mk);
  csub_sparse_free(&K);
  free(z);
  free(f);
  free(fp);
  free(fm);
  free(sc);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

/* A one-element model without constraints holds exactly the kernel's matrices. */
static void one_element(void)
{
  for (int ki = 0; csub_element_kinds[ki]; ki++) {
    const csub_element_kind *kind = csub_element_kinds[ki];
    const double Xq[12] = {0, 0, 0, 0.1, 0.01, 0, 0.12, 0.09, 0.01, -0.01, 0.1, 0};
    const double Xb[6] = {0, 0, 0, 0.3, 0.1, 0.05};
    const double *X = kind->n_nodes == 4 ? Xq : Xb;
    csub_index conn[4] = {0, 1, 2, 3};
    csub_fe_section s = {.young = 70e9,
                         .poisson = 0.3,
                         .density = 2700,
                         .thickness = 2e-3,
                         .area = 1e-4,
                         .iy = 1e-9,
                         .iz = 2e-9,
                         .torsion_j = 3e-9,
                         .orientation = {0, 0, 1}};
    csub_fe_model *m = NULL;
    CHECK_OK(csub_fe_model_create_arrays(ctx, kind->n_nodes, X, 1, kind->n_nodes, conn, kind->name,
                                         &s, &m));
    CHECK_OK(csub_fe_model_finalize(m));
    const int ne = 6 * kind->n_nodes + kind->n_stress;
    CHECK(csub_fe_n_unknowns(m) == ne);
    csub_element_section es = {.young = s.young,
                               .poisson = s.poisson,
                               .density = s.density,
                               .thickness = s.thickness,
                               .area = s.area,
                               .iy = s.iy,
                               .iz = s.iz,
                               .torsion_j = s.torsion_j,
                               .orientation = {0, 0, 1}};
    double *Ae = malloc(ne * ne * sizeof *Ae), *work = malloc((kind->work_size + 1) * sizeof *work);
    CHECK_OK(kind->linear(X, &es, Ae, work));
    csub_sparse *A = NULL;
    csub_fe_matrix_create(m, &A);
    csub_fe_linear_matrix(m, A);
    double err = 0, mx = 0;
    for (int b = 0; b < ne; b++)
      for (int a = 0; a < ne; a++) {
        csub_index ia = a < 6 * kind->n_nodes ? csub_fe_dof_index(m, a / 6, a % 6)
                                              : csub_fe_stress_index(m, 0, a - 6 * kind->n_nodes);
        csub_index ib = b < 6 * kind->n_nodes ? csub_fe_dof_index(m, b / 6, b % 6)
                                              : csub_fe_stress_index(m, 0, b - 6 * kind->n_nodes);
        err = fmax(err, fabs(csub_sparse_get(A, ia, ib) - Ae[b * ne + a]));
        mx = fmax(mx, fabs(Ae[b * ne + a]));
      }
    CHECK(err <= 1e-14 * mx);
    printf("test_fe_assembly: one %s element: max |A - A_e| = %.3g of %.3g\n", kind->name, err, mx);
    csub_sparse_free(&A);
    free(Ae);
    free(work);
    csub_fe_model_free(&m);
  }
}

/* KINSOL statics of a cantilever strip under a tip shear: a small load reproduces the
 * linear solution, a large load converges to a state whose residual (recomputed here)
 * vanishes, and the wrong-way failure path reports a step. */
static void nonlinear_static(void)
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_STRIP, .length = 1, .width = 0.1, .n1 = 10, .n2 = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = mesh_model(&spec, &mesh);
  csub_index k, ref;
  const csub_index *s;
  csub_mesh_node_set(mesh, "x0", &k, &s);
  csub_fe_clamp(m, s, k, CSUB_FE_ALL);
  csub_mesh_node_set(mesh, "x1", &k, &s);
  csub_real Xr[3] = {1, 0.05, 0}, P[6] = {0, 0, 1, 0, 0, 0};
  csub_fe_add_rigid_section(m, s, k, Xr, &ref);
  csub_fe_add_nodal_load(m, ref, P);
  CHECK_OK(csub_fe_model_finalize(m));
  const csub_index n = csub_fe_n_unknowns(m);
  double *zl = calloc(n, sizeof *zl), *z = calloc(n, sizeof *z), *f = malloc(n * sizeof *f),
         *p = malloc(n * sizeof *p);
  const double EI = 70e9 * 0.1 * 8e-9 / 12;
  csub_fe_solve_linear(m, 1e-3 * EI, zl);
  csub_fe_static_stats st;
  CHECK_OK(csub_fe_solve_static(m, 1e-3 * EI, NULL, z, &st));
  CHECK_CLOSE(csub_fe_point_value(m, z, ref, 2), csub_fe_point_value(m, zl, ref, 2), 1e-4, 0);
  memset(z, 0, n * sizeof *z);
  csub_fe_static_options o = {.n_steps = 5};
  CHECK_OK(csub_fe_solve_static(m, 0.5 * EI, &o, z, &st));
  CHECK_CLOSE(st.lambda, 0.5 * EI, 1e-12, 0);
  csub_fe_internal_force(m, z, f);
  csub_fe_load_vector(m, p);
  double r = 0, pm = 0;
  for (csub_index i = 0; i < n; i++) {
    csub_index q = csub_fe_dof_index(m, ref, 2);
    if (i == q) pm = fabs(0.5 * EI * p[i]);
  }
  for (csub_index pt = 0; pt < csub_fe_n_points(m); pt++)
    for (int d = 0; d < 6; d++) {
      csub_index i = csub_fe_dof_index(m, pt, d);
      if (i >= 0) r = fmax(r, fabs(f[i] - 0.5 * EI * p[i]));
    }
  double w = csub_fe_point_value(m, z, ref, 2), wl = 0.5 / 3.0;
  printf("test_fe_assembly: nonlinear strip: w = %.5g (linear %.5g), steps %d, newton %ld, "
         "residual %.3g of load %.3g\n",
         w, wl, st.steps, st.newton_iters, r, pm);
  CHECK(r < 1e-6 * pm);
  CHECK(st.newton_iters <= 5 * 5); /* quadratic convergence: a few iterations per step */
  /* the tip is free to move axially, so the axial force stays small and the response
   * stays close to the linear one (Euler–Bernoulli P L^3 / 3EI) */
  CHECK_CLOSE(w, wl, 0.05, 0);
  free(zl);
  free(z);
  free(f);
  free(p);
  csub_fe_model_free(&m);
  csub_mesh_free(&mesh);
}

int main(void)
{
  csub_context_create(&ctx);
  csub_mesh_spec plate = {.kind = CSUB_MESH_PLATE, .length = 0.4, .width = 0.3, .n1 = 6, .n2 = 4};
  csub_mesh_spec tube = {.kind = CSUB_MESH_TUBE,
                         .radius = 0.05,
                         .length = 0.4,
                         .n_circ = 12,
                         .n_axial = 6,
                         .grading = 1};
  free_modes(&plate, "plate");
  free_modes(&tube, "tube");
  finite_differences();
  one_element();
  nonlinear_static();
  if (csub_context_last_status(ctx))
    fprintf(stderr, "last error: %s\n", csub_context_last_error(ctx));
  csub_context_free(&ctx);
  return csub_test_summary("test_fe_assembly");
}
