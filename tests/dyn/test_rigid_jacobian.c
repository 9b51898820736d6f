/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigid multibody Jacobian dF/dy + c_j dF/dy' against central differences of the residual. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "testlib.h"

/* A deterministic pseudo-random number in [-1, 1]. */
static double rnd(unsigned *s)
{
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffff) / 32767.5 - 1.0;
}

static void body(csub_rigid *sys, unsigned *seed, double x, double y, double z)
{
  csub_rigid_body_desc d = {0};
  d.mass = 1.0 + 0.5 * rnd(seed);
  double J[9] = {0.3, 0.02, -0.01, 0.02, 0.5, 0.03, -0.01, 0.03, 0.4};
  memcpy(d.inertia, J, sizeof J);
  double th[3] = {0.3 * rnd(seed), 0.3 * rnd(seed), 0.3 * rnd(seed)};
  csub_so3_exp(th, d.rotation);
  d.position[0] = x, d.position[1] = y, d.position[2] = z;
  for (int i = 0; i < 3; i++) {
    d.velocity[i] = rnd(seed);
    d.omega[i] = 2 * rnd(seed);
    d.force[i] = rnd(seed);
    d.torque_global[i] = rnd(seed);
    d.torque_body[i] = rnd(seed);
  }
  CHECK_OK(csub_rigid_add_body(sys, &d, NULL));
}

/* One system with every joint kind, a body–body spring–damper and a ground spring. */
static csub_rigid *build(csub_context *ctx)
{
  unsigned seed = 7;
  csub_rigid_options o = {.gravity = {0, 0, -9.81}};
  csub_rigid *sys = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &sys));
  body(sys, &seed, 0.5, 0, 0);   /* 0: revolute to ground */
  body(sys, &seed, 1.5, 0.1, 0); /* 1: spherical to 0 */
  body(sys, &seed, 2.5, 0, 0.2); /* 2: planar revolute to 1 */
  body(sys, &seed, 3.5, 0, 0);   /* 3: clamp to 2; free otherwise */
  body(sys, &seed, 0, 2, 1);     /* 4: clamp to ground */
  csub_rigid_joint_desc j = {CSUB_RIGID_REVOLUTE, 0, CSUB_RIGID_GROUND, {0, 0, 0}, {0.2, 0.3, 1}};
  CHECK_OK(csub_rigid_add_joint(sys, &j, NULL));
  j = (csub_rigid_joint_desc){CSUB_RIGID_SPHERICAL, 1, 0, {1, 0, 0}, {0, 0, 0}};
  CHECK_OK(csub_rigid_add_joint(sys, &j, NULL));
  j = (csub_rigid_joint_desc){CSUB_RIGID_PLANAR_REVOLUTE, 2, 1, {2, 0.1, 0.1}, {0.1, -0.2, 1}};
  CHECK_OK(csub_rigid_add_joint(sys, &j, NULL));
  j = (csub_rigid_joint_desc){CSUB_RIGID_CLAMP, 3, 2, {3, 0, 0.1}, {0, 0, 0}};
  CHECK_OK(csub_rigid_add_joint(sys, &j, NULL));
  j = (csub_rigid_joint_desc){CSUB_RIGID_CLAMP, 4, CSUB_RIGID_GROUND, {0, 2.2, 1}, {0, 0, 0}};
  CHECK_OK(csub_rigid_add_joint(sys, &j, NULL));
  csub_rigid_spring_desc s = {1, 3, {1.6, 0.3, 0.1}, {3.4, -0.2, 0.3}, 50, -1, 3};
  CHECK_OK(csub_rigid_add_spring(sys, &s, NULL));
  s = (csub_rigid_spring_desc){2, CSUB_RIGID_GROUND, {2.6, 0.2, 0.2}, {2.0, 1.0, 1.0}, 20, 0.5, 2};
  CHECK_OK(csub_rigid_add_spring(sys, &s, NULL));
  return sys;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_rigid *sys = build(ctx);
  CHECK_OK(csub_rigid_init(sys, 0.0));
  csub_index n = csub_rigid_state_size(sys);
  CHECK(n == 12 * 5 + 2 * (5 + 3 + 2 + 6 + 6));
  double *y = malloc(sizeof(double) * n), *yp = malloc(sizeof(double) * n);
  double *Fp = malloc(sizeof(double) * n), *Fm = malloc(sizeof(double) * n);
  double *col = malloc(sizeof(double) * n);
  CHECK_OK(csub_rigid_get_state(sys, y, yp));
  /* the consistent initial state has a zero residual */
  CHECK_OK(csub_rigid_residual(sys, 0, y, yp, Fp));
  double r0 = 0;
  for (csub_index i = 0; i < n; i++) r0 = fmax(r0, fabs(Fp[i]));
  CHECK(r0 < 1e-10);
  /* a random state away from the solution: charts θ of size ~0.8, multipliers ≠ 0 */
  unsigned seed = 99;
  for (csub_index i = 0; i < n; i++) {
    y[i] += 0.5 * rnd(&seed);
    yp[i] = 2 * rnd(&seed);
  }
  double cj = 37.0;
  const csub_sparse *J = NULL;
  CHECK_OK(csub_rigid_jacobian(sys, 0, y, yp, cj, &J));
  double worst = 0;
  for (csub_index c = 0; c < n; c++) {
    double h = 1e-6 * (1 + fabs(y[c])), y0 = y[c], yp0 = yp[c];
    y[c] = y0 + h, yp[c] = yp0 + cj * h;
    CHECK_OK(csub_rigid_residual(sys, 0, y, yp, Fp));
    y[c] = y0 - h, yp[c] = yp0 - cj * h;
    CHECK_OK(csub_rigid_residual(sys, 0, y, yp, Fm));
    y[c] = y0, yp[c] = yp0;
    double cmax = 0, emax = 0;
    for (csub_index r = 0; r < n; r++) col[r] = (Fp[r] - Fm[r]) / (2 * h);
    for (csub_index r = 0; r < n; r++) cmax = fmax(cmax, fabs(col[r]));
    for (csub_index k = J->colptr[c]; k < J->colptr[c + 1]; k++) col[J->rowind[k]] -= J->values[k];
    for (csub_index r = 0; r < n; r++) emax = fmax(emax, fabs(col[r]));
    double e = emax / (1 + cmax);
    if (getenv("RIGID_DEBUG") && e > 1e-7)
      for (csub_index r = 0; r < n; r++)
        if (fabs(col[r]) > 1e-7 * (1 + cmax))
          printf("  row %lld col %lld err %g\n", (long long)r, (long long)c, col[r]);
    if (e > worst) worst = e;
  }
  printf("rigid_jacobian: n = %lld, nnz = %lld, worst column error = %.3g\n", (long long)n,
         (long long)J->nnz, worst);
  CHECK(worst < 1e-7);
  /* contracts: no adds after init, time must advance, a failed call leaves the state */
  csub_rigid_body_desc late = {
      .mass = 1, .inertia = {1, 0, 0, 0, 1, 0, 0, 0, 1}, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  CHECK(csub_rigid_add_body(sys, &late, NULL) == CSUB_EINVAL);
  CHECK(csub_rigid_init(sys, 0) == CSUB_EINVAL);
  CHECK(csub_rigid_advance(sys, 0.0) == CSUB_EINVAL);
  CHECK(csub_rigid_time(sys) == 0.0);
  CHECK_OK(csub_rigid_advance(sys, 0.01));
  CHECK(csub_rigid_time(sys) == 0.01);
  csub_rigid_options bad = {.rebase_angle = 4};
  csub_rigid *s3 = NULL;
  CHECK(csub_rigid_create(ctx, &bad, &s3) == CSUB_EINVAL && s3 == NULL);
  CHECK(csub_rigid_body_state(sys, 99, NULL, NULL, NULL, NULL) == CSUB_EINVAL);
  /* input checks: bad mass, bad joint */
  csub_rigid *s2 = NULL;
  CHECK_OK(csub_rigid_create(ctx, NULL, &s2));
  csub_rigid_body_desc bd = {
      .mass = -1, .inertia = {1, 0, 0, 0, 1, 0, 0, 0, 1}, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  CHECK(csub_rigid_add_body(s2, &bd, NULL) == CSUB_EINPUT);
  bd.mass = 1;
  CHECK_OK(csub_rigid_add_body(s2, &bd, NULL));
  csub_rigid_joint_desc jd = {CSUB_RIGID_REVOLUTE, 0, CSUB_RIGID_GROUND, {0, 0, 0}, {0, 0, 0}};
  CHECK(csub_rigid_add_joint(s2, &jd, NULL) == CSUB_EINPUT);
  jd.body_a = 3;
  CHECK(csub_rigid_add_joint(s2, &jd, NULL) == CSUB_EINPUT);
  /* redundant constraints are refused at init */
  jd = (csub_rigid_joint_desc){CSUB_RIGID_CLAMP, 0, CSUB_RIGID_GROUND, {0, 0, 0}, {0, 0, 1}};
  CHECK_OK(csub_rigid_add_joint(s2, &jd, NULL));
  jd.kind = CSUB_RIGID_SPHERICAL;
  CHECK_OK(csub_rigid_add_joint(s2, &jd, NULL));
  CHECK(csub_rigid_init(s2, 0) == CSUB_ESINGULAR);
  csub_rigid_free(&s2);
  CHECK(s2 == NULL);
  csub_rigid_free(&s2);
  free(y), free(yp), free(Fp), free(Fm), free(col);
  csub_rigid_free(&sys);
  csub_context_free(&ctx);
  return csub_test_summary("test_rigid_jacobian");
}
