/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Andrews' squeezing mechanism with generic 3-D rigid bodies and joints vs the Bari test set. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/rigid.h"
#include "corosub/so3.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Problem data: E. Hairer, G. Wanner, Solving Ordinary Differential Equations II,
 * 2nd ed., Springer 1996, Sect. VII.7 ("Andrews' squeezing mechanism"), and the
 * "Test Set for IVP Solvers" of the University of Bari (F. Mazzia, F. Iavernaro,
 * C. Magherini), problem ANDREWS (file andrews.f: masses, inertias, geometry,
 * spring, drive torque, the consistent initial values and the reference solution
 * SOLN at t = 0.03 s computed with PSIDE at tolerance 1e-14). The same data are
 * in the R package deTestSet (ex_andrews.R).
 *
 * The reference uses 7 relative angles (β, Θ, γ, Φ, δ, Ω, ε) and the index-3
 * form. Here each link is a 3-D rigid body (COM position + rotation, moving in
 * the plane z = 0 with axes along z) with revolute joints about z to the ground
 * and between links; the three links meeting at point E are closed by
 * planar-revolute joints (in-plane coincidence only: the out-of-plane motion is
 * already held by the revolute chains, so a full revolute there would be
 * redundant). The angles are read back from the body rotations. */
static const double m1 = .04325, m2 = .00365, m3 = .02373, m4 = .00706, m5 = .07050, m6 = .00706,
                    m7 = .05498;
static const double i1 = 2.194e-6, i2 = 4.410e-7, i3 = 5.255e-6, i4 = 5.667e-7, i5 = 1.169e-5,
                    i6 = 5.667e-7, i7 = 1.912e-5;
static const double xa = -.06934, ya = -.00227, xb = -.03635, yb = .03273, xc = .014, yc = .072;
static const double d = 28e-3, da = 115e-4, e = 2e-2, ea = 1421e-5, rr = 7e-3, ra = 92e-5;
static const double ss = 35e-3, sa = 1874e-5, sb = 1043e-5, sc = 18e-3, sd = 2e-2;
static const double ta = 2308e-5, tb = 916e-5, u = 4e-2, ua = 1228e-5, ub = 449e-5;
static const double zf = 2e-2, zt = 4e-2, fa = 1421e-5, mom = 33e-3, c0 = 4530, l0 = 7785e-5;

/* initial relative angles (consistent, from andrews.f INIT) */
static const double q0[7] = {-0.0617138900142764496358948458001, 0.0,
                             0.455279819163070380255912382449,   0.222668390165885884674473185609,
                             0.487364979543842550225598953530,   -0.222668390165885884674473185609,
                             1.23054744454982119249735015568};
/* reference at t = 0.03 s (andrews.f SOLN): angles, then multipliers λ1..λ6 */
static const double qref[7] = {
    0.1581077119629904e+2, -0.1575637105984298e+2, 0.4082224013073101e-1, -0.5347301163226948e+0,
    0.5244099658805304e+0, 0.5347301163226948e+0,  0.1048080741042263e+1};
static const double lamref[6] = {0.1991753333731910e+3, -0.2975531228015052e+2,
                                 0.2306654119098399e+2, 0.3145271365475927e+2,
                                 0.2264249232082739e+2, 0.1161740700019673e+2};

/* A planar link: COM c, absolute angle a, polar inertia jz. */
static csub_index link(csub_rigid *s, double m, double jz, const double c[2], double a,
                       double torque)
{
  csub_rigid_body_desc b = {0};
  b.mass = m;
  /* only J_zz acts in plane motion (Ω ∥ z: Ω × JΩ = 0); J_xx = J_yy = J_zz keeps J definite */
  b.inertia[0] = b.inertia[4] = b.inertia[8] = jz;
  double th[3] = {0, 0, a};
  csub_so3_exp(th, b.rotation);
  b.position[0] = c[0], b.position[1] = c[1];
  b.torque_global[2] = torque;
  csub_index id = -1;
  CHECK_OK(csub_rigid_add_body(s, &b, &id));
  return id;
}

static void joint(csub_rigid *s, csub_rigid_joint_kind k, csub_index a, csub_index b,
                  const double p[2])
{
  csub_rigid_joint_desc j = {k, a, b, {p[0], p[1], 0}, {0, 0, 1}};
  CHECK_OK(csub_rigid_add_joint(s, &j, NULL));
}

/* point p + l·(cos a, sin a) and p + l·(sin a, −cos a) */
static void along(const double p[2], double l, double a, double o[2])
{
  o[0] = p[0] + l * cos(a), o[1] = p[1] + l * sin(a);
}
static void across(const double p[2], double l, double a, double o[2])
{
  o[0] = p[0] + l * sin(a), o[1] = p[1] - l * cos(a);
}

enum { NJ_E23 = 3, NJ_E42 = 6, NJ_E62 = 9 };

static csub_rigid *build(csub_context *ctx, const csub_rigid_options *o, csub_index body[7])
{
  csub_rigid *s = NULL;
  CHECK_OK(csub_rigid_create(ctx, o, &s));
  const double be = q0[0], Th = q0[1], ga = q0[2], ph = q0[3], de = q0[4], Om = q0[5], ep = q0[6];
  const double O[2] = {0, 0}, A[2] = {xa, ya}, B[2] = {xb, yb}, C[2] = {xc, yc};
  double P[2], E[2], D[2], F[2], G[2], c[2], t[2];
  along(O, rr, be, P);
  along(P, -d, be + Th, E);
  /* 1 crank (drive torque), 2 rod; 3 triangle about B with the spring at D;
   * 5 about A with 4 hinged at F; 7 about A with 6 hinged at G. COM offsets as in
   * the reference's mass matrix (their direction does not enter without gravity). */
  along(O, ra, be, c);
  body[0] = link(s, m1, i1, c, be, mom);
  along(P, -da, be + Th, c);
  body[1] = link(s, m2, i2, c, be + Th, 0);
  along(B, sa, ga, t);
  across(t, sb, ga, c);
  body[2] = link(s, m3, i3, c, ga, 0);
  along(A, zt, de, F);
  across(F, e - ea, ph + de, c);
  body[3] = link(s, m4, i4, c, ph + de, 0);
  along(A, ta, de, t);
  across(t, tb, de, c);
  body[4] = link(s, m5, i5, c, de, 0);
  across(A, u, ep, G);
  along(G, zf - fa, Om + ep, c);
  body[5] = link(s, m6, i6, c, Om + ep, 0);
  along(A, ua, ep, t);
  across(t, ub, ep, c);
  body[6] = link(s, m7, i7, c, ep, 0);
  joint(s, CSUB_RIGID_REVOLUTE, body[0], CSUB_RIGID_GROUND, O);
  joint(s, CSUB_RIGID_REVOLUTE, body[1], body[0], P);
  joint(s, CSUB_RIGID_REVOLUTE, body[2], CSUB_RIGID_GROUND, B);
  joint(s, CSUB_RIGID_PLANAR_REVOLUTE, body[1], body[2], E); /* NJ_E23 */
  joint(s, CSUB_RIGID_REVOLUTE, body[4], CSUB_RIGID_GROUND, A);
  joint(s, CSUB_RIGID_REVOLUTE, body[3], body[4], F);
  joint(s, CSUB_RIGID_PLANAR_REVOLUTE, body[3], body[1], E); /* NJ_E42 */
  joint(s, CSUB_RIGID_REVOLUTE, body[6], CSUB_RIGID_GROUND, A);
  joint(s, CSUB_RIGID_REVOLUTE, body[5], body[6], G);
  joint(s, CSUB_RIGID_PLANAR_REVOLUTE, body[5], body[1], E); /* NJ_E62 */
  along(B, sd, ga, t);
  across(t, sc, ga, D);
  csub_rigid_spring_desc sp = {body[2], CSUB_RIGID_GROUND, {D[0], D[1], 0}, {C[0], C[1], 0}, c0, l0,
                               0};
  CHECK_OK(csub_rigid_add_spring(s, &sp, NULL));
  /* closure check of the construction: the three chains meet at E */
  double E3[2], E4[2], E6[2];
  across(B, ss, ga, E3);
  across(F, e, ph + de, E4);
  along(G, zf, Om + ep, E6);
  CHECK(hypot(E3[0] - E[0], E3[1] - E[1]) < 1e-15);
  CHECK(hypot(E4[0] - E[0], E4[1] - E[1]) < 1e-15 && hypot(E6[0] - E[0], E6[1] - E[1]) < 1e-15);

  return s;
}

/* Unwrapped absolute angle of each body about z: the sampling keeps increments below π. */
static void angles(const csub_rigid *s, const csub_index body[7], double abs_[7])
{
  for (int k = 0; k < 7; k++) {
    double R[9];
    csub_rigid_body_state(s, body[k], NULL, R, NULL, NULL);
    double a = atan2(R[3], R[0]);
    abs_[k] += remainder(a - abs_[k], 2 * M_PI);
  }
}

/* relative angles (β, Θ, γ, Φ, δ, Ω, ε) from the absolute ones */
static void relative(const double a[7], double q[7])
{
  q[0] = a[0], q[1] = a[1] - a[0], q[2] = a[2], q[3] = a[3] - a[4], q[4] = a[4];
  q[5] = a[5] - a[6], q[6] = a[6];
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_rigid_options o = {.rtol = 1e-10, .atol = 1e-12};
  csub_index body[7];
  csub_rigid *s = build(ctx, &o, body);
  CHECK_OK(csub_rigid_init(s, 0.0));
  csub_rigid_stats st;
  CHECK_OK(csub_rigid_get_stats(s, &st));
  CHECK(st.ic_projection_iters <= 1);
  /* t = 0: accelerations β'' and Θ'' of the reference's consistent initial values
   * (andrews.f INIT: 14222.44..., −10666.83...), reaction at E (λ1, λ2 = 98.5669,
   * −6.12269; the reference's force on link 2 is −λ) and no force from links 4, 6 */
  {
    csub_index n = csub_rigid_state_size(s);
    double y[512], yp[512];
    CHECK(n <= 512);
    CHECK_OK(csub_rigid_get_state(s, y, yp));
    double b1 = yp[12 * body[0] + 11], b2 = yp[12 * body[1] + 11];
    CHECK_CLOSE(b1, 14222.4439199541138705911625887, 1e-9, 0);
    CHECK_CLOSE(b2 - b1, -10666.8329399655854029433719415, 1e-9, 0);
    double F[3], M[3];
    CHECK_OK(csub_rigid_joint_reaction(s, NJ_E23, F, M));
    CHECK_CLOSE(-F[0], 98.5668703962410896057654982170, 1e-9, 0);
    CHECK_CLOSE(-F[1], -6.12268834425566265503114393122, 1e-9, 0);
    CHECK_OK(csub_rigid_joint_reaction(s, NJ_E42, F, M));
    CHECK(fabs(F[0]) + fabs(F[1]) < 1e-9);
  }
  double abs_[7];
  for (int k = 0; k < 7; k++) abs_[k] = 0;
  angles(s, body, abs_);
  const int nout = 300;
  for (int i = 1; i <= nout; i++) {
    int rc = csub_rigid_advance(s, 0.03 * i / nout);
    CHECK_OK(rc);
    if (rc) {
      fprintf(stderr, "%s\n", csub_context_last_error(ctx));
      break;
    }
    angles(s, body, abs_);
  }
  double q[7];
  relative(abs_, q);
  static const char *names[7] = {"beta", "Theta", "gamma", "Phi", "delta", "Omega", "epsilon"};
  double worst = 0;
  for (int k = 0; k < 7; k++) {
    double rel = fabs(q[k] - qref[k]) / fabs(qref[k]);
    worst = fmax(worst, rel);
    printf("andrews: %-7s = %.12f  ref = %.12f  rel.err = %.2e\n", names[k], q[k], qref[k], rel);
    CHECK_CLOSE(q[k], qref[k], 5e-7, 0); /* 6 significant digits */
  }
  /* reactions at E at t = 0.03 against the reference multipliers (algebraic, looser) */
  double F[3], M[3];
  CHECK_OK(csub_rigid_joint_reaction(s, NJ_E23, F, M));
  printf("andrews: E(2-3) force = (%.8g, %.8g), ref (%.8g, %.8g)\n", -F[0], -F[1], lamref[0],
         lamref[1]);
  CHECK_CLOSE(-F[0], lamref[0], 1e-5, 0);
  CHECK_CLOSE(-F[1], lamref[1], 1e-5, 0);
  CHECK_OK(csub_rigid_joint_reaction(s, NJ_E42, F, M));
  CHECK_CLOSE(F[0], lamref[2], 1e-5, 0);
  CHECK_CLOSE(F[1], lamref[3], 1e-5, 0);
  CHECK_OK(csub_rigid_joint_reaction(s, NJ_E62, F, M));
  CHECK_CLOSE(F[0], lamref[4], 1e-5, 0);
  CHECK_CLOSE(F[1], lamref[5], 1e-5, 0);
  double gm, gv;
  csub_rigid_constraint_error(s, &gm, &gv);
  CHECK_OK(csub_rigid_get_stats(s, &st));
  printf("andrews: max rel.err = %.2e, |g| = %.2e m, |Gw| = %.2e; steps = %ld, res = %ld, "
         "jac = %ld, newton = %ld, rebases = %ld, klu_factor = %ld, klu_refactor = %ld\n",
         worst, gm, gv, st.steps, st.residual_evals, st.jacobian_evals, st.newton_iters, st.rebases,
         st.klu_factor, st.klu_refactor);
  CHECK(gm < 1e-10);
  csub_rigid_free(&s);
  csub_context_free(&ctx);
  return csub_test_summary("test_andrews");
}
