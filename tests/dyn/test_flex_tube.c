/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Second method on a SHELL substructure: a short mixed-shell tube with rigid end sections
 * (interfaces = their reference nodes) and a tip mass, reduced (constraint + natural
 * modes, condensed stresses), as a flexible body on a revolute hub with a driven angle
 * about a skew axis, vs the prescribed-frame reduced system csub_dyn_create_reduced:
 * the same tip displacement history and drive torque; then the torque drive. */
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
enum { NOUT = 100 };
static const double TEND = 0.1, RTOL = 1e-9;
static double AX[3];
static csub_index TIP;
#define DT_TAB 1e-5
#define NTAB 10001

static int law(void *user, double t, double out[3])
{
  (void)user;
  const double ws = 20, Ts = 0.1, c = Ts / (2 * M_PI);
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
  out[0] = v;
  out[1] = out[2] = 0;
  return 0;
}

typedef struct hist {
  double tip[NOUT][3], torque[NOUT];
} hist;

static int prescribed(csub_reduced *red, csub_fe_model *fe, hist *h)
{
  csub_dyn_frame_motion mo = {{AX[0], AX[1], AX[2]}, {0, 0, 0}, law, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.rtol = RTOL;
  opt.atol = 1e-13;
  opt.max_order = 5;
  opt.max_steps = 1000000;
  opt.tip_point = TIP;
  csub_dyn *d = NULL;
  int rc = csub_dyn_create_reduced(ctx, red, fe, &mo, &opt, &d);
  if (rc == CSUB_OK) rc = csub_dyn_init(d, 0, NULL, NULL);
  csub_dyn_quantities q;
  if (rc == CSUB_OK) rc = csub_dyn_get_quantities(d, &q);
  if (rc == CSUB_OK) tab[0] = q.torque;
  const int per = (NTAB - 1) / NOUT;
  for (int k = 1; rc == CSUB_OK && k < NTAB; k++) {
    double tr;
    rc = csub_dyn_advance(d, k * DT_TAB, &tr, NULL);
    if (rc == CSUB_OK) rc = csub_dyn_get_quantities(d, &q);
    if (rc) break;
    tab[k] = q.torque;
    if (k % per == 0) {
      memcpy(h->tip[k / per - 1], q.tip, sizeof q.tip);
      h->torque[k / per - 1] = q.torque;
    }
  }
  csub_dyn_stats st;
  if (d) {
    csub_dyn_get_stats(d, &st);
    printf("test_flex_tube: prescribed-frame reference: %ld steps\n", st.steps);
  }
  csub_dyn_free(&d);
  return rc;
}

static int multibody(csub_reduced *red, csub_fe_model *fe, int torque, hist *h, double *dpsi)
{
  csub_rigid_options o = {.rtol = RTOL, .atol = 1e-13, .max_order = 5};
  csub_rigid *s = NULL;
  int rc = csub_rigid_create(ctx, &o, &s);
  csub_rigid_flex_desc d = {.reduced = red, .fe = fe, .rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  csub_index fb = -1, drv = -1;
  if (rc == CSUB_OK) rc = csub_rigid_add_flex_body(s, &d, &fb);
  csub_rigid_joint_desc rj = {.kind = CSUB_RIGID_REVOLUTE,
                              .body_a = fb,
                              .body_b = CSUB_RIGID_GROUND,
                              .axis = {AX[0], AX[1], AX[2]}};
  if (rc == CSUB_OK) rc = csub_rigid_add_joint(s, &rj, NULL);
  if (rc == CSUB_OK && !torque) rc = csub_rigid_add_driver(s, fb, AX, law, NULL, &drv);
  if (rc == CSUB_OK && torque) rc = csub_rigid_add_torque_law(s, fb, AX, torque_law, NULL);
  if (rc == CSUB_OK) rc = csub_rigid_init(s, 0.0);
  *dpsi = 0;
  double prev = 0;
  for (int k = 0; rc == CSUB_OK && k < NOUT; k++) {
    double t = TEND * (k + 1) / NOUT, u[6], R[9], p[3];
    rc = csub_rigid_advance(s, t);
    if (rc) break;
    csub_rigid_flex_point(s, fb, TIP, u);
    memcpy(h->tip[k], u, 3 * sizeof *u);
    h->torque[k] = 0;
    if (drv >= 0) csub_rigid_driver_torque(s, drv, &h->torque[k]);
    csub_rigid_body_state(s, fb, NULL, R, NULL, NULL);
    double sn = 0.5 * ((R[7] - R[5]) * AX[0] + (R[2] - R[6]) * AX[1] + (R[3] - R[1]) * AX[2]);
    double a = atan2(sn, 0.5 * (R[0] + R[4] + R[8] - 1));
    while (a - prev > M_PI) a -= 2 * M_PI;
    while (a - prev < -M_PI) a += 2 * M_PI;
    prev = a;
    law(NULL, t, p);
    *dpsi = fmax(*dpsi, fabs(a - p[0]));
  }
  if (rc == CSUB_OK) {
    csub_rigid_stats st;
    csub_rigid_get_stats(s, &st);
    printf("test_flex_tube: multibody (%s): %ld steps, %ld Jacobians\n",
           torque ? "torque drive" : "driver", st.steps, st.jacobian_evals);
  }
  csub_rigid_free(&s);
  return rc;
}

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

int main(void)
{
  openblas_set_num_threads(1);
  CHECK_OK(csub_context_create(&ctx));
  double nrm = sqrt(0.3 * 0.3 + 0.2 * 0.2 + 1.0);
  AX[0] = 0.3 / nrm, AX[1] = 0.2 / nrm, AX[2] = 1.0 / nrm;
  csub_mesh *mesh = NULL;
  csub_index rp = -1;
  csub_fe_model *fe = flex_free_tube(ctx, 8, 6, 0.2, &mesh, &rp, &TIP);
  CHECK(fe != NULL);
  csub_reduced *red = NULL;
  if (fe) {
    csub_index pts[2] = {rp, TIP};
    csub_reduce_options ro = {.natural_modes = 6};
    CHECK_OK(csub_reduce_build(ctx, fe, 2, pts, &ro, &red, NULL));
  }
  if (red) {
    static hist ref, a, b;
    double dpsi_a, dpsi_b;
    CHECK_OK(prescribed(red, fe, &ref));
    CHECK_OK(multibody(red, fe, 0, &a, &dpsi_a));
    CHECK_OK(multibody(red, fe, 1, &b, &dpsi_b));
    double peak = 0, da = 0, db = 0, tpk = 0, dt = 0;
    for (int k = 0; k < NOUT; k++) {
      for (int i = 0; i < 3; i++) {
        peak = fmax(peak, fabs(ref.tip[k][i]));
        da = fmax(da, fabs(ref.tip[k][i] - a.tip[k][i]));
        db = fmax(db, fabs(ref.tip[k][i] - b.tip[k][i]));
      }
      tpk = fmax(tpk, fabs(ref.torque[k]));
      dt = fmax(dt, fabs(ref.torque[k] - a.torque[k]));
    }
    printf("test_flex_tube: n = %d coordinates, skew hub axis, 0-%.2g s: peak |u_tip| = %.4g m; "
           "driver: max |flex - prescribed| = %.2e of the peak, torque %.2e of its peak %.4g N m; "
           "torque drive: angle error %.2e rad, tip %.2e of the peak\n",
           csub_reduced_size(red) - csub_reduced_n_frame(red), TEND, peak, da / peak, dt / tpk, tpk,
           dpsi_b, db / peak);
    CHECK(peak > 1e-7);
    CHECK(da < 1e-5 * peak);
    CHECK(dt < 1e-5 * tpk);
    CHECK(dpsi_a < 1e-9);
    CHECK(dpsi_b < 1e-6);
    CHECK(db < 1e-3 * peak);
  }
  csub_reduced_free(&red);
  csub_fe_model_free(&fe);
  csub_mesh_free(&mesh);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_tube");
}
