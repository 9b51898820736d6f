/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small fe models for the dyn tests: a (rotatable) cantilever beam and a short tube. */
#ifndef CSUB_TEST_DYN_FIXTURES_H
#define CSUB_TEST_DYN_FIXTURES_H
#include <math.h>
#include <stdlib.h>

#include "corosub/dyn.h"
#include "corosub/fe.h"
#include "corosub/mesh.h"
#include "corosub/so3.h"

/* The spin-up beam's products (Simo & Vu-Quoc 1986): EA, GA, EI, rho A; E chosen. */
typedef struct beam_data {
  double L, EA, GA, EI, rhoA, E, nu;
  int shear; /* 1: shear areas from GA (Timoshenko), 0: Euler-Bernoulli */
} beam_data;

/* Cantilever of n elements from `origin` along R e_x (R row-major rotation, NULL =
 * identity), bending plane spanned by R e_x, R e_y; root node clamped; optional tip mass. */
static inline csub_fe_model *fixture_beam(csub_context *ctx, const beam_data *b, int n,
                                          const double origin[3], const double *R, double tip_mass,
                                          csub_index *tip)
{
  double I9[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (R == NULL) R = I9;
  double *X = malloc(3 * (size_t)(n + 1) * sizeof *X);
  csub_index *conn = malloc(2 * (size_t)n * sizeof *conn);
  for (int i = 0; i <= n; i++) {
    double loc[3] = {b->L * i / n, 0, 0}, g[3];
    csub_so3_rotate(R, loc, g);
    for (int k = 0; k < 3; k++) X[3 * i + k] = origin[k] + g[k];
  }
  for (int e = 0; e < n; e++) {
    conn[2 * e] = e;
    conn[2 * e + 1] = e + 1;
  }
  double G = b->E / (2 * (1 + b->nu)), ey[3] = {0, 1, 0}, gy[3];
  csub_so3_rotate(R, ey, gy);
  csub_fe_section s = {0};
  s.young = b->E;
  s.poisson = b->nu;
  s.area = b->EA / b->E;
  s.density = b->rhoA / s.area;
  s.iy = s.iz = b->EI / b->E;
  s.torsion_j = 2 * b->EI / b->E;
  if (b->shear) s.shear_area_y = s.shear_area_z = b->GA / G;
  for (int k = 0; k < 3; k++) s.orientation[k] = gy[k];
  csub_fe_model *m = NULL;
  int rc = csub_fe_model_create_arrays(ctx, n + 1, X, n, 2, conn, "beam_mixed", &s, &m);
  free(X);
  free(conn);
  if (rc) return NULL;
  csub_index root = 0;
  if (csub_fe_clamp(m, &root, 1, CSUB_FE_ALL)) goto fail;
  if (tip_mass > 0 && csub_fe_add_point_mass(m, n, tip_mass, NULL)) goto fail;
  if (csub_fe_model_finalize(m)) goto fail;
  if (tip) *tip = n;
  return m;
fail:
  csub_fe_model_free(&m);
  return NULL;
}

/* Short aluminium tube (full circumference) along +x from the origin, rigid end
 * sections, root reference point clamped, tip mass on the tip reference point. */
static inline csub_fe_model *fixture_tube(csub_context *ctx, int n_circ, int n_axial,
                                          double tip_mass, csub_mesh **mesh, csub_index *tip)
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
  csub_index n, rp, tp;
  const csub_index *idx;
  double x0[3] = {0, 0, 0}, x1[3] = {spec.length, 0, 0};
  if (csub_mesh_node_set(*mesh, "root", &n, &idx) || csub_fe_add_rigid_section(m, idx, n, x0, &rp))
    goto fail;
  if (csub_mesh_node_set(*mesh, "tip", &n, &idx) || csub_fe_add_rigid_section(m, idx, n, x1, &tp))
    goto fail;
  if (csub_fe_clamp(m, &rp, 1, CSUB_FE_ALL)) goto fail;
  if (tip_mass > 0 && csub_fe_add_point_mass(m, tp, tip_mass, NULL)) goto fail;
  if (csub_fe_model_finalize(m)) goto fail;
  if (tip) *tip = tp;
  return m;
fail:
  csub_fe_model_free(&m);
  return NULL;
}
/* The seed's spin-up law (Eq. 25 form) to ω_s = 20 rad/s in T_s = 0.1 s for a frame motion
 * (ψ, ψ', ψ''): ψ'' starts at 0, so a shell's membrane modes are not kicked (a jump in ψ''
 * made IDA follow them at 1e-7 s steps). */
static inline int fixture_spinup_law(void *user, double t, double out[3])
{
  (void)user;
  const double ws = 20, Ts = 0.1, pi = 3.14159265358979323846, c = Ts / (2 * pi);
  out[0] = ws / Ts * (t * t / 2 + c * c * (cos(2 * pi * t / Ts) - 1));
  out[1] = ws / Ts * (t - c * sin(2 * pi * t / Ts));
  out[2] = ws / Ts * (1 - cos(2 * pi * t / Ts));
  return 0;
}

/* Advance d to the output time t and read the quantities there. */
static inline int fixture_row(csub_dyn *d, double t, csub_dyn_quantities *q)
{
  double tr = 0;
  int rc = csub_dyn_advance(d, t, &tr, NULL);
  return rc ? rc : csub_dyn_get_quantities(d, q);
}

#endif
