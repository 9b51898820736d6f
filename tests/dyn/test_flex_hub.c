/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Second method: a reduced cantilever beam spun up by a hub, (1) as a flexible body on
 * a revolute joint to ground with a PRESCRIBED angle (driver) vs the prescribed-frame
 * system csub_dyn_create_reduced (src/dyn/sub_reduced.c, another formulation and code):
 * the same tip displacement history and drive torque; (2) the hub (with rotary inertia
 * J added) driven by the TORQUE history the prescribed run reported (+ J ψ''): the
 * angle history ψ(t) comes back; (3) the tip mass as a rigid body with inertia clamped
 * to the tip interface vs the same mass as an fe point mass. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/reduce.h"
#include "corosub/rigid.h"
#include "test_flex_fixtures.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static csub_context *ctx;
static double AX[3] = {0, 0, 1}; /* hub axis (global) */
enum { NEL = 8, NAT = 4, NOUT = 100 };
static const double L = 2.0, EA = 2.8e4, GA = 1e4, EI = 14.0, RHOA = 1.2, TEND = 2.0;
static const double MTIP = 0.5, JTIP = 2e-3, JHUB = 0.4, RTOL = 1e-9;
#define DT_TAB 2.5e-4
#define NTAB 8001 /* TEND / DT_TAB + 1 */

/* Spin-up law (Simo & Vu-Quoc form) with T_s = 1 s, ω_s = 3 rad/s. */
static int law(void *user, double t, double out[3])
{
  (void)user;
  const double ws = 3, Ts = 1, c = Ts / (2 * M_PI);
  if (t <= Ts) {
    out[0] = ws / Ts * (t * t / 2 + c * c * (cos(2 * M_PI * t / Ts) - 1));
    out[1] = ws / Ts * (t - c * sin(2 * M_PI * t / Ts));
    out[2] = ws / Ts * (1 - cos(2 * M_PI * t / Ts));
  } else {
    out[0] = ws * (t - Ts / 2);
    out[1] = ws;
    out[2] = 0;
  }
  return 0;
}

/* Torque table of the prescribed run, 4-point Lagrange interpolation, + J_hub ψ''. */
static double tab[NTAB];
static int torque_law(void *user, double t, double out[3])
{
  (void)user;
  double s = t / DT_TAB;
  int i = (int)floor(s) - 1;
  if (i < 0) i = 0;
  if (i > NTAB - 4) i = NTAB - 4;
  double x = s - i, v = 0;
  for (int a = 0; a < 4; a++) {
    double w = 1;
    for (int b = 0; b < 4; b++)
      if (b != a) w *= (x - b) / (double)(a - b);
    v += w * tab[i + a];
  }
  double p[3];
  law(NULL, t, p);
  out[0] = v + JHUB * p[2];
  out[1] = out[2] = 0;
  return 0;
}

typedef struct hist {
  double tip[NOUT][3], psi[NOUT], torque[NOUT];
} hist;

static double max_tip(const hist *h)
{
  double m = 0;
  for (int k = 0; k < NOUT; k++)
    for (int i = 0; i < 3; i++) m = fmax(m, fabs(h->tip[k][i]));
  return m;
}

static double diff_tip(const hist *a, const hist *b)
{
  double d = 0;
  for (int k = 0; k < NOUT; k++)
    for (int i = 0; i < 3; i++) d = fmax(d, fabs(a->tip[k][i] - b->tip[k][i]));
  return d;
}

/* The prescribed-frame reference: tip history, and the torque table every DT_TAB. */
static int prescribed(csub_reduced *red, csub_fe_model *fe, hist *h)
{
  csub_dyn_frame_motion mo = {{AX[0], AX[1], AX[2]}, {0, 0, 0}, law, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.rtol = RTOL;
  opt.atol = RTOL * 1e-2;
  opt.max_order = 5;
  opt.max_steps = 1000000;
  opt.tip_point = NEL;
  csub_dyn *d = NULL;
  int rc = csub_dyn_create_reduced(ctx, red, fe, &mo, &opt, &d);
  if (rc == CSUB_OK) rc = csub_dyn_init(d, 0, NULL, NULL);
  csub_dyn_quantities q;
  if (rc == CSUB_OK) rc = csub_dyn_get_quantities(d, &q);
  if (rc == CSUB_OK) tab[0] = q.torque;
  int per = (NTAB - 1) / NOUT;
  for (int k = 1; rc == CSUB_OK && k < NTAB; k++) {
    double tr;
    rc = csub_dyn_advance(d, k * DT_TAB, &tr, NULL);
    if (rc == CSUB_OK) rc = csub_dyn_get_quantities(d, &q);
    if (rc) break;
    tab[k] = q.torque;
    if (k % per == 0) {
      int o = k / per - 1;
      memcpy(h->tip[o], q.tip, sizeof q.tip);
      h->psi[o] = q.psi;
      h->torque[o] = q.torque;
    }
  }
  csub_dyn_stats st;
  if (d) {
    csub_dyn_get_stats(d, &st);
    printf("test_flex_hub: prescribed-frame reference: %ld steps\n", st.steps);
  }
  csub_dyn_free(&d);
  return rc;
}

/* Unwrapped rotation angle about AX of body b (R = exp(φ ã) for a pure hub rotation). */
static double angle_about(const csub_rigid *s, csub_index b, double prev)
{
  double R[9];
  csub_rigid_body_state(s, b, NULL, R, NULL, NULL);
  double sn = 0.5 * ((R[7] - R[5]) * AX[0] + (R[2] - R[6]) * AX[1] + (R[3] - R[1]) * AX[2]);
  double a = atan2(sn, 0.5 * (R[0] + R[4] + R[8] - 1));
  while (a - prev > M_PI) a -= 2 * M_PI;
  while (a - prev < -M_PI) a += 2 * M_PI;
  return a;
}

/* The multibody model: mode 0 driver, mode 1 torque drive with hub inertia; tip_body:
 * a rigid tip mass clamped to the tip interface. */
static int multibody(csub_reduced *red, csub_fe_model *fe, int mode, int tip_body, hist *h)
{
  csub_rigid_options o = {.rtol = RTOL, .atol = RTOL * 1e-2, .max_order = 5};
  csub_rigid *s = NULL;
  int rc = csub_rigid_create(ctx, &o, &s);
  csub_rigid_flex_desc d = {.reduced = red, .fe = fe, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  if (mode == 1) d.hub_inertia[0] = d.hub_inertia[4] = d.hub_inertia[8] = JHUB;
  csub_index fb = -1, drv = -1;
  const double *z = AX;
  if (rc == CSUB_OK) rc = csub_rigid_add_flex_body(s, &d, &fb);
  csub_rigid_joint_desc rj = {.kind = CSUB_RIGID_REVOLUTE,
                              .body_a = fb,
                              .body_b = CSUB_RIGID_GROUND,
                              .axis = {AX[0], AX[1], AX[2]}};
  if (rc == CSUB_OK) rc = csub_rigid_add_joint(s, &rj, NULL);
  if (rc == CSUB_OK && mode == 0) rc = csub_rigid_add_driver(s, fb, z, law, NULL, &drv);
  if (rc == CSUB_OK && mode == 1) rc = csub_rigid_add_torque_law(s, fb, z, torque_law, NULL);
  if (rc == CSUB_OK && tip_body) {
    csub_rigid_body_desc bd = {.mass = MTIP,
                               .inertia = {JTIP, 0, 0, 0, JTIP, 0, 0, 0, JTIP},
                               .position = {L, 0, 0},
                               .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    csub_index tb;
    rc = csub_rigid_add_body(s, &bd, &tb);
    csub_rigid_flex_joint_desc fj = {.kind = CSUB_RIGID_CLAMP,
                                     .body_a = fb,
                                     .point_a = NEL,
                                     .body_b = tb,
                                     .point_b = -1,
                                     .point = {L, 0, 0}};
    if (rc == CSUB_OK) rc = csub_rigid_add_flex_joint(s, &fj, NULL);
  }
  if (rc == CSUB_OK) rc = csub_rigid_init(s, 0.0);
  double psi = 0;
  for (int k = 0; rc == CSUB_OK && k < NOUT; k++) {
    rc = csub_rigid_advance(s, TEND * (k + 1) / NOUT);
    if (rc) break;
    double u[6];
    csub_rigid_flex_point(s, fb, NEL, u);
    memcpy(h->tip[k], u, 3 * sizeof *u);
    psi = h->psi[k] = angle_about(s, fb, psi);
    h->torque[k] = 0;
    if (drv >= 0) csub_rigid_driver_torque(s, drv, &h->torque[k]);
  }
  if (s && rc == CSUB_OK) {
    csub_rigid_stats st;
    csub_rigid_get_stats(s, &st);
    double gm, gv;
    csub_rigid_constraint_error(s, &gm, &gv);
    printf("test_flex_hub: multibody (%s%s): %ld steps, %ld rebases, %ld Jacobians, |g| = %.2g\n",
           mode ? "torque drive" : "driver", tip_body ? ", rigid tip body" : "", st.steps,
           st.rebases, st.jacobian_evals, gm);
  }
  csub_rigid_free(&s);
  return rc;
}

/* The three comparisons for the current axis; planar = the axis is normal to the beam. */
static void scenario(csub_fe_model *fe, csub_reduced *red, int planar)
{
  static hist ref, a, b, c, refj;
  printf("test_flex_hub: hub axis (%.4f, %.4f, %.4f)\n", AX[0], AX[1], AX[2]);
  CHECK_OK(prescribed(red, fe, &ref));
  CHECK_OK(multibody(red, fe, 0, 0, &a));
  double peak = max_tip(&ref), d1 = diff_tip(&ref, &a), dtau = 0, tmax = 0;
  for (int k = 0; k < NOUT; k++) {
    dtau = fmax(dtau, fabs(ref.torque[k] - a.torque[k]));
    tmax = fmax(tmax, fabs(ref.torque[k]));
  }
  printf("test_flex_hub: (1) prescribed angle: peak |u_tip| = %.6g m, max |flex - prescribed| = "
         "%.3g m (%.2e of the peak); drive torque peak %.6g N m, max difference %.3g N m\n",
         peak, d1, d1 / peak, tmax, dtau);
  CHECK(peak > 1e-2);
  CHECK(d1 < 1e-5 * peak);
  CHECK(dtau < 1e-5 * tmax);
  /* (2) torque drive reproduces the angle */
  CHECK_OK(multibody(red, fe, 1, 0, &b));
  double dpsi = 0, d2 = diff_tip(&ref, &b);
  for (int k = 0; k < NOUT; k++) dpsi = fmax(dpsi, fabs(b.psi[k] - ref.psi[k]));
  printf("test_flex_hub: (2) torque drive (J_hub = %g kg m^2): max |psi - psi_prescribed| = %.3g "
         "rad (psi(T) = %.6g rad); tip difference %.2e of the peak\n",
         JHUB, dpsi, ref.psi[NOUT - 1], d2 / peak);
  CHECK(dpsi < 1e-5 * fabs(ref.psi[NOUT - 1]));
  CHECK(d2 < 1e-4 * peak);
  /* (3) rigid tip body with inertia, clamped at the tip interface, on the same basis
   * (its displacement parts) over the beam without the point mass, vs the point mass
   * with the same rotary inertia in the fe model */
  const double J3[3] = {JTIP, JTIP, JTIP};
  csub_fe_model *fe0 = flex_free_beam(ctx, NEL, L, EA, GA, EI, RHOA, 0.0);
  csub_fe_model *fej = flex_free_beam_j(ctx, NEL, L, EA, GA, EI, RHOA, MTIP, J3);
  CHECK(fe0 && fej);
  const int nt = csub_reduced_size(red), nf = csub_reduced_n_frame(red);
  csub_reduced *red0 = NULL, *redj = NULL;
  if (fe0 && fej) {
    CHECK_OK(csub_reduced_create(ctx, fe0, nt, csub_reduced_basis(red), NULL, nf,
                                 CSUB_STRESS_CONDENSED, &red0));
    CHECK_OK(csub_reduced_create(ctx, fej, nt, csub_reduced_basis(red), NULL, nf,
                                 CSUB_STRESS_CONDENSED, &redj));
  }
  if (red0 && redj) {
    CHECK_OK(prescribed(redj, fej, &refj));
    CHECK_OK(multibody(red0, fe0, 0, 1, &c));
    double pj = max_tip(&refj), d3 = diff_tip(&refj, &c);
    printf("test_flex_hub: (3) rigid tip body (m = %g kg, J = %g kg m^2) clamped to the tip "
           "interface vs fe point mass: peak %.6g m, max difference %.3g m (%.2e of the peak)\n",
           MTIP, JTIP, pj, d3, d3 / pj);
    /* the point mass's rotary inertia sees Ω + θ̇ (seed Eq. 18), the rigid body its exact
     * angular velocity Eᵀ Ω + T(θ)θ̇; in planar motion (rotations about one axis) the two
     * coincide, so the clamp and the tip body's Newton–Euler rows must give the point
     * mass's response to solver tolerance; out of plane they differ at O(θ_tip) J_tip Ω² */
    CHECK(d3 < (planar ? 1e-6 : 1e-3) * pj);
  }
  csub_reduced_free(&red0);
  csub_reduced_free(&redj);
  csub_fe_model_free(&fe0);
  csub_fe_model_free(&fej);
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  CHECK_OK(csub_context_create(&ctx));
  /* beam with the tip mass as an fe point mass, basis on it (frame: node 0) */
  csub_fe_model *fe = flex_free_beam(ctx, NEL, L, EA, GA, EI, RHOA, MTIP);
  csub_reduced *red = fe ? flex_beam_basis(ctx, fe, NEL, NAT) : NULL;
  CHECK(red != NULL);
  if (red) {
    scenario(fe, red, 1);
    /* skew axis: the beam is not normal to it, so it bends out of the plane of rotation
     * (3-D coupling terms, every component of Ω and of the tip displacement) */
    double nrm = sqrt(0.3 * 0.3 + 0.2 * 0.2 + 1.0);
    AX[0] = 0.3 / nrm, AX[1] = 0.2 / nrm, AX[2] = 1.0 / nrm;
    scenario(fe, red, 0);
  }
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_hub");
}
