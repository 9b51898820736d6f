/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A stiff flexible pendulum under gravity: a reduced beam on a revolute joint to ground
 * at its frame origin, a rigid tip body clamped to its tip interface, released horizontal.
 * Checks: T + V + W conserved; the time to the lowest point equals the rigid compound
 * pendulum's closed form K(1/√2) / √(m g d / I_p) (the beam's first bending frequency is
 * ~70 times the pendulum's, so the elastic correction is ~1e-4); pivot reaction. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "test_flex_fixtures.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { NEL = 6, NAT = 4 };
static const double L = 1.0, EA = 2.8e6, GA = 1e6, EI = 1400, RHOA = 1.2, G = 9.81;
static const double MT = 0.3, JT = 1e-3;

/* Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean. */
static double ellip_k(double k)
{
  double a = 1, b = sqrt(1 - k * k);
  for (int i = 0; i < 30; i++) {
    double an = 0.5 * (a + b);
    b = sqrt(a * b);
    a = an;
  }
  return M_PI / (2 * a);
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_fe_model *fe = flex_free_beam(ctx, NEL, L, EA, GA, EI, RHOA, 0.0);
  csub_reduced *red = fe ? flex_beam_basis(ctx, fe, NEL, NAT) : NULL;
  CHECK(red != NULL);
  csub_rigid_options o = {.rtol = 1e-9, .atol = 1e-11, .gravity = {0, -G, 0}};
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, &o, &s));
  if (!red || !s) goto done;
  csub_rigid_flex_desc d = {.reduced = red, .fe = fe, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  csub_index fb, tb;
  CHECK_OK(csub_rigid_add_flex_body(s, &d, &fb));
  csub_rigid_body_desc bd = {.mass = MT,
                             .inertia = {JT, 0, 0, 0, JT, 0, 0, 0, JT},
                             .position = {L, 0, 0},
                             .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  CHECK_OK(csub_rigid_add_body(s, &bd, &tb));
  csub_rigid_joint_desc rj = {
      .kind = CSUB_RIGID_REVOLUTE, .body_a = fb, .body_b = CSUB_RIGID_GROUND, .axis = {0, 0, 1}};
  CHECK_OK(csub_rigid_add_joint(s, &rj, NULL));
  csub_rigid_flex_joint_desc fj = {.kind = CSUB_RIGID_CLAMP,
                                   .body_a = fb,
                                   .point_a = NEL,
                                   .body_b = tb,
                                   .point_b = -1,
                                   .point = {L, 0, 0}};
  CHECK_OK(csub_rigid_add_flex_joint(s, &fj, NULL));
  CHECK_OK(csub_rigid_init(s, 0.0));
  /* rigid compound pendulum: pivot inertia (beam ρAL³/3 + its rotary inertia ρI_z L,
   * ρI_z = ρA·EI/EA for this section; tip m L² + J) and static moment */
  const double m = RHOA * L, Ip = m * L * L / 3 + RHOA * EI / EA * L + MT * L * L + JT;
  const double md = m * L / 2 + MT * L, tq = ellip_k(1 / sqrt(2.0)) / sqrt(md * G / Ip);
  double T0, V0;
  csub_rigid_energy(s, &T0, &V0);
  double dE = 0, Escale = md * G;
  const int nout = 40;
  for (int k = 1; k <= nout; k++) {
    CHECK_OK(csub_rigid_advance(s, tq * k / nout));
    double T, V;
    csub_rigid_energy(s, &T, &V);
    dE = fmax(dE, fabs(T + V - T0 - V0) / Escale);
  }
  double x[3], R[9], w[3];
  csub_rigid_body_state(s, fb, x, R, NULL, w);
  double phi = atan2(R[3], R[0]), F[3], M[3], P[3], Lm[3];
  csub_rigid_momentum(s, P, Lm); /* about the pivot (the origin): L_z = I_p φ' of the mean motion */
  CHECK_OK(csub_rigid_joint_reaction(s, 0, F, M));
  /* at the bottom: φ = −π/2, φ' = −√(2 m g d / I_p), pivot force m_tot g + m_tot·centripetal */
  const double wb = sqrt(2 * md * G / Ip), Fy = (m + MT) * G + md * wb * wb;
  csub_rigid_stats st;
  csub_rigid_get_stats(s, &st);
  printf("test_flex_pendulum: quarter period %.9g s (rigid closed form): phi = %.9g (want "
         "%.9g), L_z/I_p %.9g (rigid rate %.9g) rad/s (frame rate %.6g: root-slope vibration), "
         "pivot force on the beam %.6g N (rigid %.6g N); max |d(T+V+W)| = %.3g of m g d; "
         "W = %.3g J; %ld steps\n",
         tq, phi, -M_PI / 2, Lm[2] / Ip, -wb, w[2], F[1], Fy, dE, csub_rigid_flex_strain(s),
         st.steps);
  CHECK(dE < 1e-7);
  CHECK(fabs(phi + M_PI / 2) < 1e-3);
  CHECK_CLOSE(Lm[2] / Ip, -wb, 1e-3, 0);
  CHECK_CLOSE(F[1], Fy, 1e-2, 0);
done:
  csub_rigid_free(&s);
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_pendulum");
}
