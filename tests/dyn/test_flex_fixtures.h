/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fixtures of the flexible-body tests: a FREE mixed beam and its reduced basis (frame = node 0). */
#ifndef CSUB_TEST_FLEX_FIXTURES_H
#define CSUB_TEST_FLEX_FIXTURES_H
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/reduce.h"

/* Beam of n elements along +x from the origin, length L, no support (every node free),
 * tip mass on node n (0 = none) with rotary inertia tip_J (diagonal, NULL = none).
 * Products EA, GA, EI, ρA as in the spin-up beam. */
static inline csub_fe_model *flex_free_beam_j(csub_context *ctx, int n, double L, double EA,
                                              double GA, double EI, double rhoA, double tip_mass,
                                              const double *tip_J)
{
  double *X = malloc(3 * (size_t)(n + 1) * sizeof *X);
  csub_index *conn = malloc(2 * (size_t)n * sizeof *conn);
  if (!X || !conn) {
    free(X);
    free(conn);
    return NULL;
  }
  for (int i = 0; i <= n; i++) {
    X[3 * i] = L * i / n;
    X[3 * i + 1] = X[3 * i + 2] = 0;
  }
  for (int e = 0; e < n; e++) conn[2 * e] = e, conn[2 * e + 1] = e + 1;
  const double E = 2.1e11, nu = 0.3, G = E / (2 * (1 + nu));
  csub_fe_section s = {0};
  s.young = E;
  s.poisson = nu;
  s.area = EA / E;
  s.density = rhoA / s.area;
  s.iy = s.iz = EI / E;
  s.torsion_j = 2 * EI / E;
  s.shear_area_y = s.shear_area_z = GA / G;
  s.orientation[1] = 1;
  csub_fe_model *m = NULL;
  int rc = csub_fe_model_create_arrays(ctx, n + 1, X, n, 2, conn, "beam_mixed", &s, &m);
  free(X);
  free(conn);
  if (rc) return NULL;
  if (tip_mass > 0 && csub_fe_add_point_mass(m, n, tip_mass, tip_J)) goto fail;
  if (csub_fe_model_finalize(m)) goto fail;
  return m;
fail:
  csub_fe_model_free(&m);
  return NULL;
}

static inline csub_fe_model *flex_free_beam(csub_context *ctx, int n, double L, double EA,
                                            double GA, double EI, double rhoA, double tip_mass)
{
  return flex_free_beam_j(ctx, n, L, EA, GA, EI, rhoA, tip_mass, NULL);
}

/* Basis on interfaces {node 0 (frame), node n}: 6 frame, 6 constraint, `natural` modes. */
static inline csub_reduced *flex_beam_basis(csub_context *ctx, csub_fe_model *fe, int n,
                                            int natural)
{
  csub_index pts[2] = {0, n};
  csub_reduce_options o = {.natural_modes = natural};
  csub_reduced *red = NULL;
  if (csub_reduce_build(ctx, fe, 2, pts, &o, &red, NULL)) return NULL;
  return red;
}

/* Short aluminium tube (full circumference, radius 0.05 m, length 0.4 m, 1 mm wall)
 * along +x from the origin with rigid end sections, NOT supported; tip mass on the tip
 * reference point. *rp, *tp: the reference points (interfaces). */
static inline csub_fe_model *flex_free_tube(csub_context *ctx, int n_circ, int n_axial,
                                            double tip_mass, csub_mesh **mesh, csub_index *rp,
                                            csub_index *tp)
{
  csub_mesh_spec spec = {0};
  spec.kind = CSUB_MESH_TUBE;
  spec.radius = 0.05;
  spec.length = 0.4;
  spec.n_circ = n_circ;
  spec.n_axial = n_axial;
  spec.grading = 1;
  if (csub_mesh_generate(ctx, &spec, mesh)) return NULL;
  csub_fe_section s = {0};
  s.young = 70e9;
  s.poisson = 0.3;
  s.density = 2700;
  s.thickness = 1e-3;
  csub_fe_model *m = NULL;
  if (csub_fe_model_create(ctx, *mesh, "shell_mixed", &s, &m)) return NULL;
  csub_index n;
  const csub_index *idx;
  double x0[3] = {0, 0, 0}, x1[3] = {spec.length, 0, 0};
  if (csub_mesh_node_set(*mesh, "root", &n, &idx) || csub_fe_add_rigid_section(m, idx, n, x0, rp))
    goto fail;
  if (csub_mesh_node_set(*mesh, "tip", &n, &idx) || csub_fe_add_rigid_section(m, idx, n, x1, tp))
    goto fail;
  if (tip_mass > 0 && csub_fe_add_point_mass(m, *tp, tip_mass, NULL)) goto fail;
  if (csub_fe_model_finalize(m)) goto fail;
  return m;
fail:
  csub_fe_model_free(&m);
  return NULL;
}
#endif
