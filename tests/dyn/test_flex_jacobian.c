/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Jacobian dF/dy + c_j dF/dy' of a system with a flexible body (free frame, hub inertia,
 * revolute joint to ground, prescribed-angle driver, torque law, a clamp between its
 * tip interface and a rigid tip body, a revolute joint between the tip interface and a
 * second rigid body, gravity, Rayleigh damping) against central differences of the residual at a random state. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "test_flex_fixtures.h"
#include "testlib.h"

static csub_context *ctx;
enum { NEL = 6 };

static int angle_law(void *user, double t, double out[3])
{
  (void)user;
  out[0] = 0.3 * t * t + 0.1 * sin(3 * t);
  out[1] = 0.6 * t + 0.3 * cos(3 * t);
  out[2] = 0.6 - 0.9 * sin(3 * t);
  return 0;
}

static int torque_law(void *user, double t, double out[3])
{
  (void)user;
  out[0] = 2.0 + sin(t);
  out[1] = out[2] = 0;
  return 0;
}

static double urand(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 65535.0 - 0.5;
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  CHECK_OK(csub_context_create(&ctx));
  csub_fe_model *fe = flex_free_beam(ctx, NEL, 1.5, 2.8e4, 1e4, 14.0, 1.2, 0.0);
  csub_reduced *red = fe ? flex_beam_basis(ctx, fe, NEL, 2) : NULL;
  CHECK(red != NULL);
  if (!red) printf("test_flex_jacobian: %s\n", csub_context_last_error(ctx));
  csub_rigid *s = NULL;
  csub_rigid_options o = {.rtol = 1e-8, .gravity = {0.3, -9.81, 1.2}};
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  if (!red || !s) goto done;
  const int n = csub_reduced_size(red) - csub_reduced_n_frame(red);
  double *q0 = calloc((size_t)n, sizeof *q0);
  unsigned seed = 7;
  for (int i = 0; i < n; i++) q0[i] = 0.02 * urand(&seed);
  csub_rigid_flex_desc d = {.reduced = red,
                            .fe = fe,
                            .q0 = q0,
                            .hub_mass = 0.5,
                            .hub_inertia = {0.1, 0, 0, 0, 0.2, 0, 0, 0, 0.3},
                            .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1},
                            .omega = {0, 0, 0.7},
                            .damping_alpha = 0.3,
                            .damping_beta = 1e-3};
  csub_index fb, tip, b2;
  CHECK_OK(csub_rigid_add_flex_body(s, &d, &fb));
  double utip[6];
  CHECK_OK(csub_rigid_flex_point(s, fb, NEL, utip));
  csub_rigid_body_desc bd = {.mass = 0.3,
                             .inertia = {1e-3, 0, 0, 0, 2e-3, 0, 0, 0, 3e-3},
                             .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (int i = 0; i < 3; i++) bd.position[i] = (i == 0 ? 1.5 : 0) + utip[i];
  bd.position[0] += 0.05; /* COM off the interface point */
  CHECK_OK(csub_rigid_add_body(s, &bd, &tip));
  bd.position[1] += 0.2;
  CHECK_OK(csub_rigid_add_body(s, &bd, &b2));
  csub_rigid_joint_desc rj = {
      .kind = CSUB_RIGID_REVOLUTE, .body_a = fb, .body_b = CSUB_RIGID_GROUND, .axis = {0, 0, 1}};
  CHECK_OK(csub_rigid_add_joint(s, &rj, NULL));
  const double z[3] = {0, 0, 1};
  CHECK_OK(csub_rigid_add_driver(s, fb, z, angle_law, NULL, NULL));
  CHECK_OK(csub_rigid_add_torque_law(s, fb, z, torque_law, NULL));
  csub_rigid_flex_joint_desc fj = {
      .kind = CSUB_RIGID_CLAMP, .body_a = fb, .point_a = NEL, .body_b = tip, .point_b = -1};
  for (int i = 0; i < 3; i++) fj.point[i] = (i == 0 ? 1.5 : 0) + utip[i];
  CHECK_OK(csub_rigid_add_flex_joint(s, &fj, NULL));
  fj.kind = CSUB_RIGID_REVOLUTE;
  fj.body_b = b2;
  fj.axis[0] = 0.3, fj.axis[1] = 0.4, fj.axis[2] = 0.866;
  CHECK_OK(csub_rigid_add_flex_joint(s, &fj, NULL));
  /* contracts: interface on a rigid body, unknown kind, bad law */
  csub_rigid_flex_joint_desc bad = fj;
  bad.body_a = tip, bad.point_a = 0;
  CHECK(csub_rigid_add_flex_joint(s, &bad, NULL) == CSUB_EINPUT);
  bad = fj, bad.kind = CSUB_RIGID_PLANAR_REVOLUTE;
  CHECK(csub_rigid_add_flex_joint(s, &bad, NULL) == CSUB_EINPUT);
  CHECK(csub_rigid_add_driver(s, fb, z, NULL, NULL, NULL) == CSUB_EINPUT);
  { /* a basis without its frame columns cannot float: refused, nothing added */
    const int nt = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
    csub_reduced *r0 = NULL;
    CHECK_OK(csub_reduced_create(ctx, fe, nt - nf,
                                 csub_reduced_basis(red) + (size_t)csub_reduced_n_full(red) * nf,
                                 NULL, 0, CSUB_STRESS_CONDENSED, &r0));
    csub_rigid_flex_desc d0 = d;
    d0.reduced = r0;
    d0.q0 = NULL;
    csub_index nb0 = csub_rigid_num_bodies(s);
    CHECK(csub_rigid_add_flex_body(s, &d0, NULL) == CSUB_EINPUT);
    CHECK(csub_rigid_num_bodies(s) == nb0);
    csub_reduced_free(&r0);
  }
  csub_context_clear_error(ctx);
  CHECK_OK(csub_rigid_init(s, 0.0));
  const csub_index ny = csub_rigid_state_size(s);
  double *y = malloc(sizeof *y * (size_t)ny), *yp = malloc(sizeof *yp * (size_t)ny);
  double *Fp = malloc(sizeof *Fp * (size_t)ny), *Fm = malloc(sizeof *Fm * (size_t)ny);
  double *F0 = malloc(sizeof *F0 * (size_t)ny);
  CHECK_OK(csub_rigid_get_state(s, y, yp));
  CHECK_OK(csub_rigid_residual(s, 0.0, y, yp, F0));
  double r0 = 0;
  for (csub_index i = 0; i < ny; i++) r0 = fmax(r0, fabs(F0[i]));
  double gm, gv;
  csub_rigid_constraint_error(s, &gm, &gv);
  printf("test_flex_jacobian: ny = %lld, residual of the consistent initial state %.3g, "
         "|g| = %.3g, |Gw| = %.3g\n",
         (long long)ny, r0, gm, gv);
  CHECK(r0 < 1e-9);
  CHECK(gm < 1e-12 && gv < 1e-10);
  /* random state: charts 0.3 rad, rates, multipliers */
  for (csub_index i = 0; i < ny; i++) {
    y[i] += 0.3 * urand(&seed);
    yp[i] += 0.5 * urand(&seed);
  }
  const double t = 0.4, cj = 37.0;
  const csub_sparse *J = NULL;
  CHECK_OK(csub_rigid_jacobian(s, t, y, yp, cj, &J));
  double worst = 0;
  csub_index worst_col = -1;
  for (csub_index k = 0; k < ny && J; k++) {
    double h = 1e-6 * (1 + fabs(y[k])), yk = y[k], ypk = yp[k];
    y[k] = yk + h, yp[k] = ypk + cj * h;
    CHECK_OK(csub_rigid_residual(s, t, y, yp, Fp));
    y[k] = yk - h, yp[k] = ypk - cj * h;
    CHECK_OK(csub_rigid_residual(s, t, y, yp, Fm));
    y[k] = yk, yp[k] = ypk;
    double cmax = 0, emax = 0;
    for (csub_index i = 0; i < ny; i++) {
      double fd = (Fp[i] - Fm[i]) / (2 * h);
      cmax = fmax(cmax, fabs(fd));
      emax = fmax(emax, fabs(fd - csub_sparse_get(J, i, k)));
    }
    double rel = emax / (cmax > 1e-12 ? cmax : 1.0);
    if (rel > worst) worst = rel, worst_col = k;
  }
  printf("test_flex_jacobian: worst column error %.3g (column %lld) relative to the column\n",
         worst, (long long)worst_col);
  CHECK(worst < 1e-6);
  free(y), free(yp), free(Fp), free(Fm), free(F0), free(q0);
done:
  csub_rigid_free(&s);
  csub_rigid_free(&s); /* clears: a second free is a no-op */
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_jacobian");
}
