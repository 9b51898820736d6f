/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Frame identities: the steady spin of a beam is a relative equilibrium (analytic
 * centrifugal stretch, no spurious growth when started there), and a rigidly rotated
 * copy of a problem gives the same elastic response. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "dyn_fixtures.h"
#include "ref_planar_beam.h"
#include "testlib.h"

static const double W = 4.0; /* rad/s */

static int steady_law(void *user, double t, double out[3])
{
  (void)user;
  out[0] = W * t;
  out[1] = W;
  out[2] = 0;
  return 0;
}

static int spin_law(void *user, double t, double out[3])
{
  ref_spinup_law(user, t, out);
  return 0;
}

static void steady_spin(csub_context *ctx)
{
  beam_data b = {10, 2.8e7, 1e7, 1.4e4, 1.2, 70e9, 0.3, 0};
  csub_index tip;
  const double o[3] = {0, 0, 0};
  csub_fe_model *fe = fixture_beam(ctx, &b, 10, o, NULL, 0, &tip);
  csub_dyn_frame_motion mo = {{0, 0, 1}, {0, 0, 0}, steady_law, NULL};
  csub_dyn_options op;
  csub_dyn_options_default(&op);
  op.tip_point = tip;
  csub_dyn *d = NULL;
  /* options out of range are refused, not replaced (0 keeps meaning "the default") */
  const csub_dyn_options good = op;
  op.max_order = 7;
  CHECK(csub_dyn_create(ctx, fe, &mo, &op, &d) == CSUB_EINVAL && d == NULL);
  op = good;
  op.rtol = -1e-6;
  CHECK(csub_dyn_create(ctx, fe, &mo, &op, &d) == CSUB_EINVAL && d == NULL);
  CHECK(strstr(csub_context_last_error(ctx), "rtol = -1e-06") != NULL);
  op = good;
  CHECK_OK(csub_dyn_create(ctx, fe, &mo, &op, &d));
  csub_index n = csub_dyn_n_coords(d);
  double *q = calloc(n, sizeof *q);
  CHECK_OK(csub_dyn_steady_state(d, 0, q));
  /* linear bar under ρAω²x: u(L) = ρAω²L³/(3EA) */
  double ux = csub_fe_point_value(fe, q, tip, 0), want = b.rhoA * W * W * pow(b.L, 3) / (3 * b.EA);
  printf("test_dyn_frame: steady spin: u_tip = %.6e m, analytic %.6e m\n", ux, want);
  CHECK_CLOSE(ux, want, 2e-3, 0);
  CHECK_OK(csub_dyn_init(d, 0, q, NULL));
  double dev = 0, tr;
  for (int k = 1; k <= 20; k++) {
    CHECK_OK(csub_dyn_advance(d, 0.1 * k, &tr, NULL));
    csub_dyn_quantities qq;
    csub_dyn_get_quantities(d, &qq);
    dev = fmax(dev, fabs(qq.tip[0] - ux) + fabs(qq.tip[1]));
  }
  printf("test_dyn_frame: steady spin: max tip deviation over 2 s = %.3e m\n", dev);
  CHECK(dev < 1e-3 * ux);
  free(q);
  csub_dyn_free(&d);
  csub_fe_model_free(&fe);
}

/* Tip response in the frame for the beam rotated by R (R = NULL: identity). */
static void response(csub_context *ctx, const double *R, double out[31][3])
{
  beam_data b = {10, 2.8e7, 1e7, 1.4e4, 1.2, 70e9, 0.3, 1};
  ref_beam law = {10, 0, 0, 0, 0, 0, 1.0, 2.0}; /* ω_s = 1 rad/s in 2 s */
  double I9[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (R == NULL) R = I9;
  const double o[3] = {0.3, -1.0, 2.0}, ez[3] = {0, 0, 1};
  csub_index tip;
  csub_fe_model *fe = fixture_beam(ctx, &b, 6, o, R, 0.5, &tip);
  csub_dyn_frame_motion mo = {{0}, {0}, spin_law, &law};
  csub_so3_rotate(R, ez, mo.axis);
  memcpy(mo.origin, o, sizeof o);
  csub_dyn_options op;
  csub_dyn_options_default(&op);
  op.tip_point = tip;
  op.rtol = 1e-8;
  op.atol = 1e-10;
  csub_dyn *d = NULL;
  CHECK_OK(csub_dyn_create(ctx, fe, &mo, &op, &d));
  CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
  for (int k = 0; k <= 30; k++) {
    double tr;
    if (k) CHECK_OK(csub_dyn_advance(d, 0.1 * k, &tr, NULL));
    csub_dyn_quantities q;
    csub_dyn_get_quantities(d, &q);
    csub_so3_rotate_t(R, q.tip, out[k]); /* back to the unrotated axes */
  }
  csub_dyn_free(&d);
  csub_fe_model_free(&fe);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  steady_spin(ctx);
  double a[31][3], bb[31][3], R[9], th[3] = {0.7, -1.1, 0.4};
  csub_so3_exp(th, R);
  response(ctx, NULL, a);
  response(ctx, R, bb);
  double dmax = 0, amax = 0;
  for (int k = 0; k <= 30; k++)
    for (int c = 0; c < 3; c++) {
      dmax = fmax(dmax, fabs(a[k][c] - bb[k][c]));
      amax = fmax(amax, fabs(a[k][c]));
    }
  printf("test_dyn_frame: rotated copy: max |u - R^T u'| = %.3e m of max |u| = %.4f m\n", dmax,
         amax);
  CHECK(amax > 1e-2);
  CHECK(dmax < 1e-5 * amax);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_frame");
}
