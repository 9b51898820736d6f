/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A free-floating reduced beam on a free frame: conservation of linear and angular
 * momentum and of T + W (no damping, no load); a rigidly rotated and translated copy
 * gives the same elastic response; a strain-free rigid motion stays strain-free. */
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

enum { NEL = 6, NAT = 4 };
static const double L = 2.0, EA = 2.8e4, GA = 1e4, EI = 14.0, RHOA = 1.2;

/* Index among the elastic coordinates of the constraint mode of dof `dof` at the tip. */
static int coord_of(const csub_reduced *red, int dof)
{
  int nf = csub_reduced_n_frame(red);
  for (int i = nf; i < csub_reduced_size(red); i++) {
    const csub_mode_info *mi = csub_reduced_mode(red, i);
    if (mi->kind == CSUB_MODE_CONSTRAINT && mi->dof == dof) return i - nf;
  }
  return -1;
}

static csub_rigid *make(csub_reduced *red, csub_fe_model *fe, const double Q[9], const double *q0,
                        const double v[3], const double w[3], const double x0[3], double rtol)
{
  csub_rigid_options o = {.rtol = rtol, .atol = rtol * 1e-2, .max_order = 5};
  csub_rigid *s = NULL;
  if (csub_rigid_create(ctx, &o, &s)) return NULL;
  csub_rigid_flex_desc d = {.reduced = red, .fe = fe, .q0 = q0};
  memcpy(d.rotation, Q, sizeof d.rotation);
  csub_so3_rotate(Q, x0, d.position);
  csub_so3_rotate(Q, v, d.velocity);
  memcpy(d.omega, w, sizeof d.omega);
  csub_index id;
  if (csub_rigid_add_flex_body(s, &d, &id) || csub_rigid_init(s, 0.0)) csub_rigid_free(&s);
  return s;
}

static double norm3(const double a[3]) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static void conservation(csub_reduced *red, csub_fe_model *fe)
{
  const int n = csub_reduced_size(red) - csub_reduced_n_frame(red);
  double *q0 = calloc((size_t)n, sizeof *q0), *qa = calloc((size_t)n, sizeof *qa),
         *qb = calloc((size_t)n, sizeof *qb);
  int iy = coord_of(red, 1), iz = coord_of(red, 2);
  CHECK(iy >= 0 && iz >= 0);
  q0[iy] = 0.05; /* bent tip: strain energy, vibration */
  q0[iz] = -0.03;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, th[3] = {0.3, -0.5, 0.7};
  const double v[3] = {0.3, -0.2, 0.1}, w[3] = {0.5, 1.0, 2.0}, x0[3] = {1, 2, 3};
  double Q[9];
  csub_so3_exp(th, Q);
  csub_rigid *a = make(red, fe, I, q0, v, w, x0, 1e-9);
  csub_rigid *b = make(red, fe, Q, q0, v, w, x0, 1e-9);
  CHECK(a && b);
  if (!a || !b) goto done;
  double p0[3], L0[3], T0, V0;
  csub_rigid_momentum(a, p0, L0);
  csub_rigid_energy(a, &T0, &V0);
  printf("test_flex_free: n = %d, T0 = %.6g J, W0 = %.6g J, |p| = %.6g, |L| = %.6g\n", n, T0, V0,
         norm3(p0), norm3(L0));
  CHECK(V0 > 1e-3 * T0);
  double dp = 0, dL = 0, dE = 0, dq = 0, qmax = 0;
  for (int k = 1; k <= 10; k++) {
    double t = 0.1 * k;
    CHECK_OK(csub_rigid_advance(a, t));
    CHECK_OK(csub_rigid_advance(b, t));
    double p[3], Lm[3], T, V;
    csub_rigid_momentum(a, p, Lm);
    csub_rigid_energy(a, &T, &V);
    for (int i = 0; i < 3; i++) {
      dp = fmax(dp, fabs(p[i] - p0[i]) / norm3(p0));
      dL = fmax(dL, fabs(Lm[i] - L0[i]) / norm3(L0));
    }
    dE = fmax(dE, fabs(T + V - T0 - V0) / (T0 + V0));
    csub_rigid_flex_coords(a, 0, qa, NULL);
    csub_rigid_flex_coords(b, 0, qb, NULL);
    for (int i = 0; i < n; i++) {
      dq = fmax(dq, fabs(qa[i] - qb[i]));
      qmax = fmax(qmax, fabs(qa[i]));
    }
  }
  csub_rigid_stats st;
  csub_rigid_get_stats(a, &st);
  printf("test_flex_free: 0-1 s: max |dp|/|p| = %.3g, |dL|/|L| = %.3g, |d(T+W)|/(T+W) = %.3g; "
         "rotated copy: max |dq| = %.3g of %.3g; %ld steps, %ld rebases, %ld Jacobians\n",
         dp, dL, dE, dq, qmax, st.steps, st.rebases, st.jacobian_evals);
  /* a wrong coupling term (sign of v0 x pi, a missing Coriolis term) breaks these at 1e-2 */
  CHECK(dp < 1e-7);
  CHECK(dL < 1e-6);
  CHECK(dE < 1e-6);
  CHECK(dq < 1e-5 * qmax);
done:
  csub_rigid_free(&a);
  csub_rigid_free(&b);
  free(q0), free(qa), free(qb);
}

/* Constant translation v and spin about the beam axis (through every node, so the
 * lumped/consistent beam model has no centrifugal load and the axis is principal):
 * the exact motion is rigid, q ≡ 0, v and Ω constant. */
static void rigid_motion(csub_reduced *red, csub_fe_model *fe, const double v[3], const double w[3],
                         const char *name, double qtol)
{
  const int n = csub_reduced_size(red) - csub_reduced_n_frame(red);
  const double th[3] = {0.2, 0.4, -0.1}, x0[3] = {0, 0, 0};
  double Q[9];
  csub_so3_exp(th, Q);
  csub_rigid *s = make(red, fe, Q, NULL, v, w, x0, 1e-8);
  CHECK(s != NULL);
  if (!s) return;
  double *q = calloc((size_t)n, sizeof *q);
  double qmax = 0, dw = 0, dx = 0;
  for (int k = 1; k <= 10; k++) {
    double t = 0.2 * k, x[3], R[9], vv[3], ww[3], vg[3];
    CHECK_OK(csub_rigid_advance(s, t));
    csub_rigid_flex_coords(s, 0, q, NULL);
    for (int i = 0; i < n; i++) qmax = fmax(qmax, fabs(q[i]));
    csub_rigid_body_state(s, 0, x, R, vv, ww);
    csub_so3_rotate(Q, v, vg);
    for (int i = 0; i < 3; i++) {
      dw = fmax(dw, fabs(ww[i] - w[i]));
      dx = fmax(dx, fabs(x[i] - vg[i] * t));
    }
  }
  printf("test_flex_free: rigid motion %s, 0-2 s: max |q| = %.3g, |dOmega| = %.3g rad/s, "
         "|x - v t| = %.3g m\n",
         name, qmax, dw, dx);
  if (qtol > 0) {
    CHECK(qmax < qtol);
    CHECK(dw < 1e-9);
    CHECK(dx < 1e-9);
  }
  free(q);
  csub_rigid_free(&s);
}

/* Two flexible bodies: beam B's frame hinged (revolute about a skew axis) to beam A's tip
 * interface, and B's tip interface joined to A's frame by nothing: a free-floating
 * two-substructure chain with an elastic-to-elastic joint; momentum and energy again. */
static void chain(csub_reduced *red, csub_fe_model *fe)
{
  const int n = csub_reduced_size(red) - csub_reduced_n_frame(red);
  csub_rigid_options o = {.rtol = 1e-8, .atol = 1e-10};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  double *q0 = calloc((size_t)n, sizeof *q0);
  int iy = coord_of(red, 1);
  q0[iy] = 0.04;
  csub_rigid_flex_desc da = {.reduced = red,
                             .fe = fe,
                             .q0 = q0,
                             .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1},
                             .omega = {0.2, -0.3, 1.5},
                             .velocity = {0.1, 0.2, 0}};
  csub_index A, B;
  CHECK_OK(csub_rigid_add_flex_body(s, &da, &A));
  double ut[6];
  CHECK_OK(csub_rigid_flex_point(s, A, NEL, ut));
  csub_rigid_flex_desc db = {.reduced = red,
                             .fe = fe,
                             .rotation = {0, -1, 0, 1, 0, 0, 0, 0, 1},
                             .position = {L + ut[0], ut[1], ut[2]}};
  CHECK_OK(csub_rigid_add_flex_body(s, &db, &B));
  csub_rigid_flex_joint_desc j = {.kind = CSUB_RIGID_REVOLUTE,
                                  .body_a = A,
                                  .point_a = NEL,
                                  .body_b = B,
                                  .point_b = -1,
                                  .point = {L + ut[0], ut[1], ut[2]},
                                  .axis = {0.2, 0.1, 1}};
  CHECK_OK(csub_rigid_add_flex_joint(s, &j, NULL));
  CHECK_OK(csub_rigid_init(s, 0.0));
  double p0[3], L0[3], T0, V0, dp = 0, dL = 0, dE = 0;
  csub_rigid_momentum(s, p0, L0);
  csub_rigid_energy(s, &T0, &V0);
  for (int k = 1; k <= 5; k++) {
    CHECK_OK(csub_rigid_advance(s, 0.1 * k));
    double p[3], Lm[3], T, V;
    csub_rigid_momentum(s, p, Lm);
    csub_rigid_energy(s, &T, &V);
    for (int i = 0; i < 3; i++) {
      dp = fmax(dp, fabs(p[i] - p0[i]) / norm3(p0));
      dL = fmax(dL, fabs(Lm[i] - L0[i]) / norm3(L0));
    }
    dE = fmax(dE, fabs(T + V - T0 - V0) / (T0 + V0));
  }
  double gm, gv;
  csub_rigid_constraint_error(s, &gm, &gv);
  csub_rigid_stats st;
  csub_rigid_get_stats(s, &st);
  printf("test_flex_free: two flexible bodies, elastic-to-frame revolute, 0-0.5 s: |dp|/|p| = "
         "%.3g, |dL|/|L| = %.3g, |d(T+W)|/(T+W) = %.3g, |g| = %.2g, |Gw| = %.2g; %ld steps\n",
         dp, dL, dE, gm, gv, st.steps);
  CHECK(dp < 1e-6); /* rtol 1e-8 */
  CHECK(dL < 1e-6);
  CHECK(dE < 1e-6);
  CHECK(gm < 1e-10);
  free(q0);
  csub_rigid_free(&s);
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  CHECK_OK(csub_context_create(&ctx));
  csub_fe_model *fe = flex_free_beam(ctx, NEL, L, EA, GA, EI, RHOA, 0.0);
  CHECK(fe != NULL);
  csub_reduced *red = fe ? flex_beam_basis(ctx, fe, NEL, NAT) : NULL;
  CHECK(red != NULL);
  if (red) {
    CHECK(csub_reduced_n_frame(red) == 6);
    conservation(red, fe);
    const double z3[3] = {0, 0, 0}, vt[3] = {1.0, -0.5, 0.25}, vx[3] = {1.0, 0, 0};
    const double wx[3] = {5.0, 0, 0};
    rigid_motion(red, fe, vt, z3, "translation", 1e-10);
    rigid_motion(red, fe, z3, wx, "spin about the axis", 1e-10);
    rigid_motion(red, fe, vx, wx, "screw along the axis", 1e-10);
    rigid_motion(red, fe, vt, wx, "spin + transverse translation", 0);
    chain(red, fe);
  }
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_free");
}
