/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Two threads in the dynamics: a full mixed-shell tube large enough for csub_klu_dd and
 * the split element loop (n ≥ 2000) on a frame turning about a skew axis, run with
 * threads = 2 and with one thread (one KLU, serial elements): each closes its energy balance T + W = ∫τψ'dt (no damping)
 * to the integration tolerance, the two give the same tip history within a few local
 * error tolerances, and only the first uses a separator. A third run holds the velocities
 * to atol_velocity = 1e-7 m/s only: balance closed, fewer steps, the same history. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/dyn.h"
#include "dyn_fixtures.h"
#include "testlib.h"

enum { NOUT = 20 };
static const double TEND = 0.03;

typedef struct run {
  double tip[NOUT + 1][3];
  double balance, work_max, peak;
  long separator, steps;
} run;

static int simulate(csub_context *ctx, csub_fe_model *fe, csub_index tip, int threads,
                    double atol_velocity, run *r)
{
  csub_dyn_frame_motion mo = {{0.3, -0.4, 0.866}, {0, 0, 0}, fixture_spinup_law, NULL};
  csub_dyn_options opt;
  csub_dyn_options_default(&opt);
  opt.threads = threads;
  opt.atol_velocity = atol_velocity;
  opt.tip_point = tip;
  csub_dyn *d = NULL;
  int rc = csub_dyn_create(ctx, fe, &mo, &opt, &d);
  if (rc == CSUB_OK) rc = csub_dyn_init(d, 0, NULL, NULL);
  r->balance = r->work_max = r->peak = 0;
  for (int k = 1; rc == CSUB_OK && k <= NOUT; k++) {
    csub_dyn_quantities q;
    if ((rc = fixture_row(d, TEND * k / NOUT, &q))) break;
    for (int c = 0; c < 3; c++) r->tip[k][c] = q.tip[c];
    r->balance = fmax(r->balance, fabs(q.kinetic + q.strain - q.work));
    r->work_max = fmax(r->work_max, fabs(q.work));
    r->peak = fmax(r->peak, sqrt(q.tip[0] * q.tip[0] + q.tip[1] * q.tip[1] + q.tip[2] * q.tip[2]));
  }
  csub_dyn_stats st;
  csub_dyn_get_stats(d, &st);
  r->separator = st.klu_separator;
  r->steps = st.steps;
  if (rc == CSUB_OK)
    printf("test_dyn_threads: threads = %d, atol_velocity = %g: n = %lld, separator %ld, "
           "steps %ld, peak tip %.6e m, |T + W - work| %.2e of work %.3e J\n",
           threads, atol_velocity, (long long)csub_dyn_n_coords(d), r->separator, r->steps, r->peak,
           r->balance, r->work_max);
  csub_dyn_free(&d);
  return rc;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  /* two copies of the model: threads = 2 also splits the fe model's element loop
   * (csub_fe_set_threads, kept by the model), so the one-thread run gets its own */
  csub_mesh *mesh = NULL, *mesh1 = NULL;
  csub_index tip = -1, tip1 = -1;
  csub_fe_model *fe = fixture_tube(ctx, 12, 24, 0.5, &mesh, &tip);
  csub_fe_model *fe1 = fixture_tube(ctx, 12, 24, 0.5, &mesh1, &tip1);
  CHECK(fe != NULL && fe1 != NULL);
  if (fe == NULL || fe1 == NULL) return csub_test_summary("test_dyn_threads");
  CHECK(csub_fe_n_unknowns(fe) >= 2000); /* csub_klu_dd's threshold in the dynamics */
  run *r2 = calloc(1, sizeof *r2), *r1 = calloc(1, sizeof *r1);
  CHECK_OK(simulate(ctx, fe, tip, 2, 0, r2));
  CHECK_OK(simulate(ctx, fe1, tip1, 1, 0, r1));
  CHECK(r2->separator > 0 && r2->separator < csub_fe_n_unknowns(fe) / 8);
  CHECK(r1->separator == 0);
  CHECK(r2->peak > 1e-5); /* the tube does deform */
  /* energy balance: a conservation law neither run is tuned to */
  CHECK(r2->balance <= 1e-4 * r2->work_max);
  CHECK(r1->balance <= 1e-4 * r1->work_max);
  double dev = 0;
  for (int k = 1; k <= NOUT; k++)
    for (int c = 0; c < 3; c++) dev = fmax(dev, fabs(r2->tip[k][c] - r1->tip[k][c]));
  printf("test_dyn_threads: tip histories differ by %.2e of the peak\n", dev / r1->peak);
  CHECK(dev <= 1e-4 * r1->peak);
  /* velocities held to 1e-7 m/s instead of atol = 1e-8 (csub_dyn_options.atol_velocity):
   * the error test takes fewer steps, the balance closes to 2e-4 (the kinetic energy
   * carries the looser velocity error: 2.7e-4 with 1e-6 m/s), and the tip history moves
   * by a few displacement tolerances (5 atol; 1e-6 m/s moved it by 5.4 atol) */
  run *rv = calloc(1, sizeof *rv);
  CHECK_OK(simulate(ctx, fe, tip, 2, 1e-7, rv));
  CHECK(rv->balance <= 2e-4 * rv->work_max);
  CHECK(rv->steps < r2->steps);
  double devv = 0;
  for (int k = 1; k <= NOUT; k++)
    for (int c = 0; c < 3; c++) devv = fmax(devv, fabs(rv->tip[k][c] - r2->tip[k][c]));
  printf("test_dyn_threads: atol_velocity 1e-7: tip history moves by %.2e m (%.2e of the "
         "peak)\n",
         devv, devv / r2->peak);
  CHECK(devv <= 5 * 1e-8); /* opt.atol's default */
  free(rv);
  free(r1);
  free(r2);
  csub_fe_model_free(&fe);
  csub_fe_model_free(&fe1);
  csub_mesh_free(&mesh);
  csub_mesh_free(&mesh1);
  csub_context_free(&ctx);
  return csub_test_summary("test_dyn_threads");
}
