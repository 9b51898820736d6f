/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The stress resultants the VTU files carry (csub_study_cells_fill), against beam theory:
 * the project's tube (R = 0.05 m, t = 0.5 mm, L = 2 m), whole, clamped at the hub, a
 * tip force F = -1 N along y (its `path` load case), solved linearly. Away from the
 * rigid end rings the wall carries the bending stress of a thin tube,
 *   N_xx = sigma_xx t = -M y t / I = -F (L - x) y / (pi R^3),   I = pi R^3 t,
 * (Euler-Bernoulli; the shear force adds no N_xx), which the elements' axial resultant
 * (their N in axes e1, e2 turned to the tube axis) must give within 1 % on a 48 x 100
 * mesh for 0.25 L <= x <= 0.5 L and |y| >= 0.7 R; the hoop resultant there is below
 * 1 % of the largest N_xx, and the shear resultant is the thin tube's shear flow
 * |q| = |F z| / (pi R^2) (Jourawski) within 2 % of its largest value |F| / (pi R). The von Mises value of the mid surface is |N_xx|/t
 * (uniaxial) to the same 1 %. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/fe.h"
#include "corosub/model.h"
#include "corosub/study.h"
#include "study/study_impl.h"
#include "testlib.h"

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  const char *sets[] = {"symmetry=full", "n_circ=48", "n_axial=100", "tip_mass=0"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/tube.yaml", 4, sets, &model));
  csub_study_fe *s = NULL;
  CHECK_OK(csub_study_fe_build(ctx, model, 0, "path", CSUB_SUPPORT_JOINTS_FIXED, &s));
  const csub_index n = csub_fe_n_unknowns(s->fe), ne = csub_mesh_n_elements(s->mesh);
  csub_real *z = calloc((size_t)n, sizeof *z);
  CHECK(z != NULL);
  CHECK_OK(csub_fe_solve_linear(s->fe, 1.0, z));
  csub_study_cells c;
  CHECK_OK(csub_study_cells_fill(ctx, s, z, &c));
  CHECK(c.n_cell == 11 && c.n_point == 7);
  const csub_real *N = c.cell[0].data, *vm_mid = c.cell[6].data, *e1 = c.cell[8].data,
                  *e2 = c.cell[9].data;
  const double R = 0.05, L = 2.0, t = 0.5e-3, F = -1.0;
  double worst = 0, worst_vm = 0, nmax = 0, side = 0, shear = 0;
  const double qmax = fabs(F) / (M_PI * R); /* largest shear flow, at z = +-R */
  int used = 0;
  for (csub_index e = 0; e < ne; e++) {
    csub_real x[3];
    csub_mesh_element_centroid(s->mesh, e, x);
    /* N in the axes of the tube: a = x-axis, b = hoop direction */
    double a1 = e1[3 * e], a2 = e2[3 * e];
    double nxx = a1 * a1 * N[3 * e] + a2 * a2 * N[3 * e + 1] + 2 * a1 * a2 * N[3 * e + 2];
    double nhh = a2 * a2 * N[3 * e] + a1 * a1 * N[3 * e + 1] - 2 * a1 * a2 * N[3 * e + 2];
    double nxh = -a1 * a2 * N[3 * e] + a1 * a2 * N[3 * e + 1] + (a1 * a1 - a2 * a2) * N[3 * e + 2];
    nmax = fmax(nmax, fabs(nxx));
    if (x[0] < 0.25 * L || x[0] > 0.5 * L || fabs(x[1]) < 0.7 * R) continue;
    double ref = -F * (L - x[0]) * x[1] / (M_PI * R * R * R);
    worst = fmax(worst, fabs(nxx / ref - 1));
    worst_vm = fmax(worst_vm, fabs(vm_mid[e] * t / fabs(ref) - 1));
    side = fmax(side, fabs(nhh));
    /* the shear flow of a thin tube, q = V Q / I = F z / (pi R^2) in magnitude */
    shear = fmax(shear, fabs(fabs(nxh) - fabs(F * x[2]) / (M_PI * R * R)));
    used++;
  }
  printf("test_stress_resultants: tube 48 x 100 under a tip force: %d elements in "
         "0.25-0.5 L, |y| >= 0.7 R: N_xx vs -F (L - x) y / (pi R^3) within %.3f %%, von Mises "
         "(mid) within %.3f %%, hoop resultant %.2e of max N_xx %.4g N/m, shear flow vs "
         "F z / (pi R^2) within %.2f %% of its largest %.4g N/m\n",
         used, 100 * worst, 100 * worst_vm, side / nmax, nmax, 100 * shear / qmax, qmax);
  CHECK(used > 100);
  CHECK(worst < 0.01);
  CHECK(worst_vm < 0.01);
  CHECK(side < 0.01 * nmax);
  CHECK(shear < 0.02 * qmax);
  csub_study_cells_free(&c);
  free(z);
  csub_study_fe_free(&s);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_stress_resultants");
}
