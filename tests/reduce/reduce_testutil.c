/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small tube models for the reduce tests. */
#include <stdlib.h>

#include "reduce_testutil.h"

static int fe_force(void *u, const csub_real *z, csub_real *f)
{
  return csub_fe_internal_force(u, z, f) ? CSUB_ERECOVERABLE : 0;
}
static int fe_tangent(void *u, const csub_real *z, csub_sparse *K)
{
  return csub_fe_tangent(u, z, K) ? CSUB_ERECOVERABLE : 0;
}

int rt_fe_path_problem(csub_context *ctx, csub_fe_model *fe, csub_path_problem *pb,
                       csub_sparse **pat, csub_real **load, unsigned char **mask)
{
  const csub_index N = csub_fe_n_unknowns(fe);
  csub_index nnz;
  const csub_index *cp, *ri;
  csub_fe_pattern(fe, &nnz, &cp, &ri);
  *load = malloc((size_t)N * sizeof **load);
  *mask = calloc((size_t)N, 1);
  int rc = *load && *mask ? csub_sparse_create_csc(ctx, N, N, cp, ri, NULL, pat) : CSUB_ENOMEM;
  if (rc) return rc;
  csub_fe_load_vector(fe, *load);
  csub_fe_counts cnt;
  csub_fe_counts_get(fe, &cnt);
  for (csub_index e = 0; e < csub_fe_n_elements(fe); e++)
    for (int k = 0; k < 64 && csub_fe_stress_index(fe, e, k) >= 0; k++)
      (*mask)[csub_fe_stress_index(fe, e, k)] = 1;
  *pb = (csub_path_problem){.n = N,
                            .force = fe_force,
                            .tangent = fe_tangent,
                            .pattern = *pat,
                            .load = *load,
                            .n_stress = cnt.stress,
                            .stress_mask = *mask,
                            .user = fe};
  return CSUB_OK;
}

int rt_tube(csub_context *ctx, int n_circ, int n_axial, int half, double L, int clamp_root,
            double tip_force, double tip_mass, csub_fe_model **out, csub_index points[2])
{
  csub_mesh_spec spec = {.kind = CSUB_MESH_TUBE,
                         .radius = TUBE_R,
                         .length = L,
                         .n_circ = n_circ,
                         .n_axial = n_axial,
                         .half = half,
                         .grading = 1};
  csub_mesh *mesh = NULL;
  csub_fe_model *m = NULL;
  int rc = csub_mesh_generate(ctx, &spec, &mesh);
  if (rc) return rc;
  csub_fe_section s = {
      .young = TUBE_E, .poisson = TUBE_NU, .density = TUBE_RHO, .thickness = TUBE_T};
  rc = csub_fe_model_create(ctx, mesh, "shell_mixed", &s, &m);
  const char *names[2] = {"root", "tip"};
  for (int k = 0; k < 2 && rc == 0; k++) {
    csub_index n;
    const csub_index *idx;
    csub_real X[3] = {k ? L : 0, 0, 0};
    rc = csub_mesh_node_set(mesh, names[k], &n, &idx);
    if (rc == 0) rc = csub_fe_add_rigid_section(m, idx, n, X, &points[k]);
  }
  if (rc == 0 && half) {
    /* symmetry plane on the free nodes and on the reference nodes (on the plane) */
    csub_index n;
    const csub_index *idx;
    rc = csub_mesh_node_set(mesh, "symmetry", &n, &idx);
    csub_index sym[4096], m_ = 0;
    csub_index nn = csub_mesh_n_nodes(mesh);
    for (csub_index i = 0; i < n && rc == 0; i++) {
      const csub_real *X = csub_mesh_coordinates(mesh) + 3 * idx[i];
      if (X[0] > 1e-9 && X[0] < L - 1e-9 && m_ < 4096) sym[m_++] = idx[i];
    }
    (void)nn;
    if (rc == 0 && m_ > 0) rc = csub_fe_symmetry_plane(m, sym, m_, 2);
    if (rc == 0) rc = csub_fe_symmetry_plane(m, points, 2, 2);
  }
  if (rc == 0 && clamp_root) rc = csub_fe_clamp(m, &points[0], 1, CSUB_FE_ALL);
  if (rc == 0 && tip_force != 0) {
    csub_real load[6] = {0, tip_force, 0, 0, 0, 0};
    rc = csub_fe_add_nodal_load(m, points[1], load);
  }
  if (rc == 0 && tip_mass > 0) rc = csub_fe_add_point_mass(m, points[1], tip_mass, NULL);
  if (rc == 0) rc = csub_fe_model_finalize(m);
  csub_mesh_free(&mesh);
  if (rc) csub_fe_model_free(&m);
  *out = m;
  return rc;
}
