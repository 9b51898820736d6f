/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigid bodies over many turns: Euler's free body (closed form), conservation laws, a heavy top, a pendulum's reaction. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double mat_diff(const double A[9], const double B[9])
{
  double m = 0;
  for (int i = 0; i < 9; i++) m = fmax(m, fabs(A[i] - B[i]));
  return m;
}

static double norm3(const double a[3]) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/* 1. Torque-free axisymmetric body J = diag(J1, J1, J3): Ω(t) = exp(λt ẽ3) Ω0 and
 *    R(t) = exp(t L̃/J1) R0 exp(−λt ẽ3), λ = (J3 − J1) Ω3 / J1, L = R0 J Ω0
 *    (Euler's equations solved in closed form; e.g. Landau–Lifshitz, Mechanics §33). */
static void free_symmetric(csub_context *ctx)
{
  const double J1 = 1.0, J3 = 2.0, W0[3] = {1.0, 0.0, 10.0}, tend = 20.0;
  csub_rigid_options o = {.rtol = 1e-10, .atol = 1e-12};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  csub_rigid_body_desc b = {.mass = 2.0,
                            .inertia = {J1, 0, 0, 0, J1, 0, 0, 0, J3},
                            .position = {1, 2, 3},
                            .velocity = {0.1, -0.2, 0.3}};
  double th0[3] = {0.3, -0.5, 0.2};
  csub_so3_exp(th0, b.rotation);
  memcpy(b.omega, W0, sizeof W0);
  CHECK_OK(csub_rigid_add_body(s, &b, NULL));
  CHECK_OK(csub_rigid_init(s, 0));
  double JW0[3] = {J1 * W0[0], J1 * W0[1], J3 * W0[2]}, L[3];
  csub_so3_rotate(b.rotation, JW0, L);
  double lam = (J3 - J1) * W0[2] / J1, errR = 0, errW = 0, errx = 0;
  for (int i = 1; i <= 200; i++) {
    double t = tend * i / 200;
    CHECK_OK(csub_rigid_advance(s, t));
    double x[3], R[9], v[3], W[3], Rex[9], tmp[9],
        a[3] = {t * L[0] / J1, t * L[1] / J1, t * L[2] / J1};
    double c[3] = {0, 0, -lam * t}, E1[9], E2[9];
    csub_rigid_body_state(s, 0, x, R, v, W);
    csub_so3_exp(a, E1);
    csub_so3_exp(c, E2);
    csub_so3_compose(E1, b.rotation, tmp);
    csub_so3_compose(tmp, E2, Rex);
    errR = fmax(errR, mat_diff(R, Rex));
    double Wex[3] = {cos(lam * t) * W0[0] - sin(lam * t) * W0[1],
                     sin(lam * t) * W0[0] + cos(lam * t) * W0[1], W0[2]};
    for (int k = 0; k < 3; k++) {
      errW = fmax(errW, fabs(W[k] - Wex[k]) / norm3(W0));
      errx = fmax(errx, fabs(x[k] - (b.position[k] + b.velocity[k] * t)));
    }
  }
  csub_rigid_stats st;
  CHECK_OK(csub_rigid_get_stats(s, &st));
  printf("rigid_motion: free symmetric body, %.0f turns of the chart: |R - R_exact| = %.2e, "
         "|Ω - Ω_exact|/|Ω| = %.2e, |x - x_exact| = %.2e m; steps = %ld, rebases = %ld\n",
         tend * norm3(W0) / (2 * M_PI), errR, errW, errx, st.steps, st.rebases);
  CHECK(st.rebases > 100);
  CHECK(errR < 1e-6);
  CHECK(errW < 1e-6);
  CHECK(errx < 1e-9);
  csub_rigid_free(&s);
}

/* 2. Torque-free asymmetric body (full inertia tensor, spin near the stable major
 *    axis): kinetic energy and global angular momentum are invariants. */
static void free_asymmetric(csub_context *ctx)
{
  csub_rigid_options o = {.rtol = 1e-10, .atol = 1e-12};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  csub_rigid_body_desc b = {.mass = 1.5,
                            .inertia = {1.0, 0.1, -0.05, 0.1, 2.0, 0.2, -0.05, 0.2, 3.0},
                            .omega = {0.5, 1.0, 8.0}};
  double th0[3] = {-1.0, 0.4, 2.0};
  csub_so3_exp(th0, b.rotation);
  CHECK_OK(csub_rigid_add_body(s, &b, NULL));
  CHECK_OK(csub_rigid_init(s, 0));
  double T0, L0[3], T, L[3], dT = 0, dL = 0;
  csub_rigid_energy(s, &T0, NULL);
  csub_rigid_momentum(s, NULL, L0);
  for (int i = 1; i <= 100; i++) {
    CHECK_OK(csub_rigid_advance(s, 0.3 * i));
    csub_rigid_energy(s, &T, NULL);
    csub_rigid_momentum(s, NULL, L);
    dT = fmax(dT, fabs(T - T0) / T0);
    double d[3] = {L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]};
    dL = fmax(dL, norm3(d) / norm3(L0));
  }
  csub_rigid_stats st;
  CHECK_OK(csub_rigid_get_stats(s, &st));
  printf("rigid_motion: free asymmetric body, 30 s (~40 turns): max |ΔT|/T = %.2e, "
         "max |ΔL|/|L| = %.2e; steps = %ld, rebases = %ld\n",
         dT, dL, st.steps, st.rebases);
  CHECK(dT < 1e-6);
  CHECK(dL < 1e-6);
  csub_rigid_free(&s);
}

/* 3. Heavy symmetric top on a spherical joint at the origin, gravity −z: energy,
 *    the vertical angular momentum about the pivot and the spin Ω3 are invariants
 *    (Lagrange top). */
static void heavy_top(csub_context *ctx)
{
  const double l = 0.1, m = 1.0, J1 = 0.004, J3 = 0.006;
  csub_rigid_options o = {.rtol = 1e-10, .atol = 1e-12, .gravity = {0, 0, -9.81}};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  double tilt[3] = {0.5, 0, 0}, R0[9];
  csub_so3_exp(tilt, R0);
  csub_rigid_body_desc b = {
      .mass = m, .inertia = {J1, 0, 0, 0, J1, 0, 0, 0, J3}, .omega = {0.0, 0.3, 60.0}};
  memcpy(b.rotation, R0, sizeof R0);
  double e3[3] = {0, 0, l};
  csub_so3_rotate(R0, e3, b.position); /* COM at distance l along the symmetry axis */
  /* the velocity must match the joint: v = ω × x (ω = R Ω); the projection would fix
   * it anyway, the exact value makes the invariants of the given data exact */
  double w[3];
  csub_so3_rotate(R0, b.omega, w);
  b.velocity[0] = w[1] * b.position[2] - w[2] * b.position[1];
  b.velocity[1] = w[2] * b.position[0] - w[0] * b.position[2];
  b.velocity[2] = w[0] * b.position[1] - w[1] * b.position[0];
  CHECK_OK(csub_rigid_add_body(s, &b, NULL));
  csub_rigid_joint_desc j = {CSUB_RIGID_SPHERICAL, 0, CSUB_RIGID_GROUND, {0, 0, 0}, {0, 0, 0}};
  CHECK_OK(csub_rigid_add_joint(s, &j, NULL));
  CHECK_OK(csub_rigid_init(s, 0));
  double T, V, E0, L[3], Lz0, W[3], dE = 0, dLz = 0, dW3 = 0, gmax = 0, g, gv;
  csub_rigid_energy(s, &T, &V);
  E0 = T + V;
  csub_rigid_momentum(s, NULL, L);
  Lz0 = L[2];
  for (int i = 1; i <= 100; i++) {
    CHECK_OK(csub_rigid_advance(s, 0.05 * i));
    csub_rigid_energy(s, &T, &V);
    csub_rigid_momentum(s, NULL, L);
    csub_rigid_body_state(s, 0, NULL, NULL, NULL, W);
    csub_rigid_constraint_error(s, &g, &gv);
    dE = fmax(dE, fabs(T + V - E0) / T);
    dLz = fmax(dLz, fabs(L[2] - Lz0) / fabs(Lz0));
    dW3 = fmax(dW3, fabs(W[2] - 60.0) / 60.0);
    gmax = fmax(gmax, g);
  }
  csub_rigid_stats st;
  CHECK_OK(csub_rigid_get_stats(s, &st));
  printf("rigid_motion: heavy top, 5 s (~48 spin turns): |ΔE|/T = %.2e, |ΔL_z|/L_z = %.2e, "
         "|ΔΩ3|/Ω3 = %.2e, |g| = %.2e m; steps = %ld, rebases = %ld\n",
         dE, dLz, dW3, gmax, st.steps, st.rebases);
  CHECK(dE < 1e-6);
  CHECK(dLz < 1e-6);
  CHECK(dW3 < 1e-6);
  CHECK(gmax < 1e-12);
  csub_rigid_free(&s);
}

/* 4. Uniform rod (length a, mass m) on a revolute joint at one end, released
 *    horizontal: α = 3g/(2a) and the pivot reaction is m g/4 upwards at release
 *    (Newton–Euler by hand). At the lowest point (energy: ω² = 3g/a) the
 *    reaction is m g + m ω² a/2 = 5 m g/2. The period is checked against the
 *    elliptic-integral value of the physical pendulum, 4 K(sin(π/4)) sqrt(2a/(3g)). */
static void pendulum(csub_context *ctx)
{
  const double a = 0.8, m = 2.0, g = 9.81, Jc = m * a * a / 12;
  csub_rigid_options o = {.rtol = 1e-10, .atol = 1e-12, .gravity = {0, 0, -g}};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  csub_rigid_body_desc b = {.mass = m,
                            .inertia = {Jc / 50, 0, 0, 0, Jc, 0, 0, 0, Jc},
                            .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1},
                            .position = {a / 2, 0, 0}};
  CHECK_OK(csub_rigid_add_body(s, &b, NULL));
  csub_rigid_joint_desc j = {CSUB_RIGID_REVOLUTE, 0, CSUB_RIGID_GROUND, {0, 0, 0}, {0, 1, 0}};
  CHECK_OK(csub_rigid_add_joint(s, &j, NULL));
  CHECK_OK(csub_rigid_init(s, 0));
  double F[3], M[3];
  CHECK_OK(csub_rigid_joint_reaction(s, 0, F, M));
  CHECK_CLOSE(F[2], m * g / 4, 1e-10, 1e-12);
  CHECK(fabs(F[0]) < 1e-10 && fabs(F[1]) < 1e-10);
  CHECK(norm3(M) < 1e-10); /* a revolute about y carries no moment about y; none else here */
  /* quarter period: K(1/√2) = 1.8540746773013719 */
  double Tq = 1.8540746773013719 * sqrt(2 * a / (3 * g));
  CHECK_OK(csub_rigid_advance(s, Tq));
  double x[3], R[9];
  csub_rigid_body_state(s, 0, x, R, NULL, NULL);
  CHECK_CLOSE(x[2], -a / 2, 1e-7, 0); /* straight down */
  CHECK(fabs(x[0]) < 1e-7 * a);
  CHECK_OK(csub_rigid_joint_reaction(s, 0, F, M));
  printf("rigid_motion: pendulum: reaction at release m g/4, at the bottom %.9g N (exact "
         "5mg/2 = %.9g N), x = %.3g m\n",
         F[2], 2.5 * m * g, x[0]);
  CHECK_CLOSE(F[2], 2.5 * m * g, 1e-6, 0);
  csub_rigid_free(&s);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  free_symmetric(ctx);
  free_asymmetric(ctx);
  heavy_top(ctx);
  pendulum(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_rigid_motion");
}
