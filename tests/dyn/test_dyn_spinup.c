/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The spin-up beam (Simo & Vu-Quoc 1986; Kane, Ryan & Banerjee 1987) of
 * models/spinup-beam.yaml: transverse tip deflection relative to the rotating axis
 * against an independent geometrically exact planar beam (ref_planar_beam.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/study.h"
#include "ref_planar_beam.h"
#include "testlib.h"

static int model_law(void *user, double t, double out[3])
{
  return csub_model_motion_eval(user, t, &out[0], &out[1], &out[2]);
}

/* One spin-up case: corosub's history (every 0.1 s over 0..30 s) vs the reference. */
static void spinup_case(csub_context *ctx, double omega_s, int ref_elements, double ref_dt)
{
  char set[64];
  snprintf(set, sizeof set, "omega_s=%g", omega_s);
  const char *sets[1] = {set};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/spinup-beam.yaml", 1, sets, &model));
  if (model == NULL) return;
  csub_study_fe *s = NULL;
  CHECK_OK(csub_study_fe_build(ctx, model, 0, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s));
  if (s == NULL) {
    csub_model_free(&model);
    return;
  }
  const csub_model_motion *mot = &model->motions[model->joints[0].motion_index];
  csub_dyn_frame_motion fm = {{0}, {0}, model_law, (void *)mot};
  memcpy(fm.axis, mot->axis, sizeof fm.axis);
  memcpy(fm.origin, model->nodes[model->joints[0].node_index].position, sizeof fm.origin);
  csub_dyn_options o;
  csub_dyn_options_default(&o);
  o.rtol = 1e-7;
  o.atol = 1e-9;
  int tip_node = -1;
  for (int i = 0; i < model->n_nodes; i++)
    if (strcmp(model->nodes[i].name, "tip") == 0) tip_node = i;
  o.tip_point = s->node_point[tip_node];
  csub_dyn *d = NULL;
  CHECK_OK(csub_dyn_create(ctx, s->fe, &fm, &o, &d));
  CHECK_OK(csub_dyn_init(d, 0, NULL, NULL));
  enum { NS = 301 };
  double v[NS], vref[NS], ebal = 0, emax = 0;
  csub_dyn_quantities q;
  CHECK_OK(csub_dyn_get_quantities(d, &q));
  v[0] = q.tip[1];
  for (int k = 1; k < NS; k++) {
    double tr;
    int rc = csub_dyn_advance(d, 0.1 * k, &tr, NULL);
    CHECK_OK(rc);
    if (rc) {
      printf("%s\n", csub_context_last_error(ctx));
      break;
    }
    csub_dyn_get_quantities(d, &q);
    v[k] = q.tip[1];
    emax = fmax(emax, q.kinetic + q.strain);
    ebal = fmax(ebal, fabs(q.kinetic + q.strain - q.work));
  }
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  ref_beam rb = {10, 2.8e7, 1e7, 1.4e4, 1.2, 6e-4, omega_s, 15};
  CHECK(ref_spinup_tip(&rb, ref_elements, ref_dt, 0.1, NS, vref) == 0);
  double dmax = 0, rmax = 0, cmin = 0, rmin = 0;
  int kmin = 0;
  for (int k = 0; k < NS; k++) {
    dmax = fmax(dmax, fabs(v[k] - vref[k]));
    rmax = fmax(rmax, fabs(vref[k]));
    if (vref[k] < rmin) {
      rmin = vref[k];
      kmin = k;
    }
    cmin = fmin(cmin, v[k]);
  }
  printf("test_dyn_spinup: omega_s = %g: steps = %ld, jac = %ld, tip min corosub = %.5f m, "
         "reference = %.5f m (t = %.1f s), max |diff| = %.5f m = %.2f %% of max |ref|, "
         "energy balance |T+W-W_drive| <= %.2e of %.3e J\n",
         omega_s, st.steps, st.jacobian_evals, cmin, rmin, 0.1 * kmin, dmax, 100 * dmax / rmax,
         ebal, emax);
  for (int k = 0; k < NS; k += 25)
    printf("test_dyn_spinup:   t = %4.1f  corosub %.5f  reference %.5f\n", 0.1 * k, v[k], vref[k]);
  CHECK(dmax <= 0.02 * rmax);
  CHECK(ebal <= 1e-4 * emax);
  csub_dyn_free(&d);
  csub_study_fe_free(&s);
  csub_model_free(&model);
}

int main(int argc, char **argv)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  /* reference mesh: 40 elements (20 and 80 differ from it by 0.1 % and less at the
   * peak, docs/dynamics.md); the explicit step is set by stability */
  if (argc > 1) {
    spinup_case(ctx, atof(argv[1]), argc > 2 ? atoi(argv[2]) : 40, 1e-5);
  } else {
    spinup_case(ctx, 4.0, 40, 1e-5);
    spinup_case(ctx, 10.0, 40, 1e-5); /* a linear floating frame diverges here */
  }
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_spinup");
}
