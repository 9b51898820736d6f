/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The VTU stress resultants (csub_study_cells_fill) against two closed forms, solved
 * linearly:
 *  1. membrane theory of a thin cylinder under internal pressure p (radius R, clamped at
 *     x = 0; tests/study/cylinder-pressure.yaml): the hoop force N_hoop = p R, and the
 *     axial force N_xx = 0 with an open (free) end or p R / 2 with the end cap's
 *     resultant p pi R^2 on it, both within 1 % away from the clamp's bending boundary
 *     layer (decay length sqrt(R t) / (3 (1 - nu^2))^(1/4) = 3.9 mm; checked for
 *     x >= 0.1 m, 26 decay lengths). The pressure acts along x_xi x x_eta, outward for
 *     the tube generator, so both forces are tensile. The mesh is a polygon of n flat
 *     facets on the circle: their equilibrium gives N_hoop = p R cos(pi/n) (the
 *     apothem), 0.48 % below p R for n = 32; that closed form is met within 0.01 %.
 *  2. the cantilever strip of Sze, Liu & Lo's problem 3.1 (models/benchmarks/
 *     sze-strip.yaml: L = 10, b = 1, nu = 0) under the end shear P = 1 along +z:
 *     statics give the bending moment per width M_xx = P (L - x) / b, within 1 % for
 *     x <= 0.75 L and within 1 % of P L / b everywhere; the e3-side surface is the
 *     compressed one (the load bends the strip towards e3), so M_xx e3_z < 0; with
 *     nu = 0 M_yy vanishes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/model.h"
#include "corosub/study.h"
#include "study/study_impl.h"
#include "testlib.h"

/* a 2x2 symmetric tensor T (T11 T22 T12 in the element axes) in the axes (a, b) where
 * a = (c, s) in (e1, e2) and b is a turned by +90 degrees */
static void turn(const csub_real *T, double c, double s, double *taa, double *tbb)
{
  *taa = c * c * T[0] + s * s * T[1] + 2 * c * s * T[2];
  *tbb = s * s * T[0] + c * c * T[1] - 2 * c * s * T[2];
}

static void solve(csub_context *ctx, const char *file, const char *load, csub_study_fe **s,
                  csub_model **model, csub_real **z, csub_study_cells *c)
{
  CHECK_OK(csub_model_load(ctx, file, 0, NULL, model));
  CHECK_OK(csub_study_fe_build(ctx, *model, 0, load, CSUB_SUPPORT_JOINTS_FIXED, s));
  *z = calloc((size_t)csub_fe_n_unknowns((*s)->fe), sizeof **z);
  CHECK(*z != NULL);
  CHECK_OK(csub_fe_solve_linear((*s)->fe, 1.0, *z));
  CHECK_OK(csub_study_cells_fill(ctx, *s, *z, c));
  CHECK(c->n_cell >= 10);
}

static void done(csub_study_fe **s, csub_model **model, csub_real **z, csub_study_cells *c)
{
  csub_study_cells_free(c);
  free(*z);
  *z = NULL;
  csub_study_fe_free(s);
  csub_model_free(model);
}

static void cylinder(csub_context *ctx, const char *load, double axial)
{
  const double p = 1000, R = 0.05, hoop = p * R, facets = hoop * cos(M_PI / 32);
  csub_study_fe *s = NULL;
  csub_model *model = NULL;
  csub_real *z = NULL;
  csub_study_cells c;
  solve(ctx, "tests/study/cylinder-pressure.yaml", load, &s, &model, &z, &c);
  const csub_real *N = c.cell[0].data, *e1 = c.cell[8].data, *e2 = c.cell[9].data;
  double dh = 0, da = 0, df = 0;
  int used = 0;
  for (csub_index e = 0; e < csub_mesh_n_elements(s->mesh); e++) {
    csub_real x[3];
    csub_mesh_element_centroid(s->mesh, e, x);
    if (x[0] < 0.1) continue;
    double nxx, nhh; /* a = the tube axis x */
    turn(N + 3 * e, e1[3 * e], e2[3 * e], &nxx, &nhh);
    dh = fmax(dh, fabs(nhh / hoop - 1));
    df = fmax(df, fabs(nhh / facets - 1));
    da = fmax(da, fabs(nxx - axial * hoop) / hoop);
    used++;
  }
  /* the node averages in x, y, z (N_xyz_N_per_m): the trace N_hoop + N_xx and N_XX are
   * the same in every element's axes, so their averages keep the closed forms */
  CHECK(c.n_point >= 1 && strcmp(c.point[0].name, "N_xyz_N_per_m") == 0 &&
        c.point[0].n_components == 6);
  const csub_real *X = csub_mesh_coordinates(s->mesh), *Np = c.point[0].data;
  double dtr = 0, dxx = 0;
  int nodes = 0;
  for (csub_index i = 0; i < csub_mesh_n_nodes(s->mesh); i++) {
    if (X[3 * i] < 0.1) continue;
    const csub_real *T = Np + 6 * i;
    dtr = fmax(dtr, fabs(T[0] + T[1] + T[2] - (1 + axial) * hoop) / hoop);
    dxx = fmax(dxx, fabs(T[0] - axial * hoop) / hoop);
    nodes++;
  }
  printf("test_stress_analytic: cylinder (%s end), %d elements at x >= 0.1 m: N_hoop vs p R = "
         "%g N/m within %.4f %% (vs p R cos(pi/32) within %.4f %%), N_xx vs %g p R within %.4f "
         "%% of p R; %d nodes: trace of N_xyz within %.4f %%, N_XX within %.4f %% of p R\n",
         load, used, hoop, 100 * dh, 100 * df, axial, 100 * da, nodes, 100 * dtr, 100 * dxx);
  CHECK(used > 500);
  CHECK(dh < 0.01);
  CHECK(df < 1e-4);
  CHECK(da < 0.01);
  CHECK(nodes > 500);
  CHECK(dtr < 0.01);
  CHECK(dxx < 0.01);
  done(&s, &model, &z, &c);
}

static void strip(csub_context *ctx)
{
  const double P = 1, L = 10, b = 1;
  csub_study_fe *s = NULL;
  csub_model *model = NULL;
  csub_real *z = NULL;
  csub_study_cells c;
  solve(ctx, "models/benchmarks/sze-strip.yaml", "path", &s, &model, &z, &c);
  const csub_real *M = c.cell[1].data, *e1 = c.cell[8].data, *e2 = c.cell[9].data,
                  *e3 = c.cell[10].data;
  double dloc = 0, dall = 0, myy = 0;
  int used = 0;
  for (csub_index e = 0; e < csub_mesh_n_elements(s->mesh); e++) {
    csub_real x[3];
    csub_mesh_element_centroid(s->mesh, e, x);
    double mxx, m22, ref = P * (L - x[0]) / b;
    turn(M + 3 * e, e1[3 * e], e2[3 * e], &mxx, &m22);
    /* the compressed side is the one the load faces: M_xx e3_z < 0 (a wrong sign fails
     * the 1 % checks below) */
    mxx *= e3[3 * e + 2] > 0 ? -1 : 1;
    dall = fmax(dall, fabs(mxx - ref) / (P * L / b));
    if (x[0] <= 0.75 * L) dloc = fmax(dloc, fabs(mxx / ref - 1));
    myy = fmax(myy, fabs(m22) / (P * L / b));
    used++;
  }
  printf("test_stress_analytic: strip, %d elements: M_xx vs P (L - x) / b within %.4f %% "
         "(x <= 0.75 L), within %.4f %% of P L / b everywhere; |M_yy| <= %.2e P L / b\n",
         used, 100 * dloc, 100 * dall, myy);
  CHECK(used >= 16);
  CHECK(dloc < 0.01);
  CHECK(dall < 0.01);
  CHECK(myy < 0.01);
  done(&s, &model, &z, &c);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  cylinder(ctx, "open", 0.0);
  cylinder(ctx, "closed", 0.5);
  strip(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_stress_analytic");
}
