/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The accuracy study with the run's post-critical controller through a crossing: the
 * switch where the physics puts it, the reference converged, errors falling with the
 * tolerance, generalized-α second order, the energy balance closed with the damping's D. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * tests/dyn/shaft-reduced.yaml: the asymmetric shaft (EI_2 = 2 EI_1, L = 10 m) spun up by the
 * spin-up law to ω_s = 6 rad/s in T_s = 3 s about an axis tilted by 1e-3 rad from its own
 * (gravity off: the tilt's centrifugal load is the perturbation, so every energy in the
 * balance is the drive's). In the rotating frame the soft bending mode diverges while the
 * rate is between ω_1 = 1.8751² √(EI_1/(ρA L⁴)) = 3.7977 rad/s and √2 ω_1 (Euler–Bernoulli,
 * centrifugal softening K − Ω² M: the classical asymmetric-shaft instability), so the
 * maneuver goes through a crossing. With the run's controller (CSUB_ACCURACY_RUN) every row
 * solves `corosub run`'s equations: model 1 with its internal modes quasi-static until λ_1's
 * zero, dynamic and damped (ζ = 1) after it; the full beam with the stiffness-proportional
 * damping switched on at the first sample whose tangent has a negative eigenvalue. Checks
 * against the physics and the conservation law, not against earlier numbers of this code:
 *  - the switch: the law's rate at the reference's switch time is ω_1 (model 1: 1 %,
 *    discretization and reduction); the full beam's switch is the first 25 ms sample at or
 *    after that rate (1 %);
 *  - the reference (IDA at 1e-10) converged: IDA at 1e-8 agrees with it to 1e-5 of the peak;
 *  - the errors fall with the tolerance (1e-4 > 1e-6 > 1e-8), every row switches with the
 *    reference (within a sample), D = 0 before the switch (model 1 over 0–1.6 s);
 *  - generalized-α (ρ∞ = 0.9) through the switch is second order: error ratio per halving
 *    2.8–5.6 (first order: 2);
 *  - full beam: the energy balance T + W − W_drive + D of the reference and of every IDA row
 *    stays below N · rtol · max(T + W) (N steps, each with a local error held to rtol: the
 *    bound of their sum), while D, the energy the switched damping took out, is more than
 *    twice that bound (without D the balance would not close). Model 1's balance is not
 *    checked: its quasi-static coordinates make it close only to ~6e-6 of max(T + W)
 *    whatever the tolerance (docs/accuracy.md).
 */
static double law_rate(double t)
{
  const double OMEGA_S = 6.0, T_S = 3.0;
  return OMEGA_S / T_S * (t - T_S / (2 * M_PI) * sin(2 * M_PI * t / T_S));
}

static const double OMEGA_1 = 3.7977, DT = 0.025;

static void print_rows(const char *label, const csub_accuracy_result *r)
{
  printf("test_accuracy_controller: %s reference: switch %.6f s (rate %.4f rad/s), peak %.4e m "
         "at %.3f s, balance %.3e J of max(T+W) %.4e J, D %.4e J, %ld steps\n",
         label, r->ref.switch_s, law_rate(r->ref.switch_s), r->tip_ref_max_m, r->ref.tip_peak_s,
         r->ref.energy_residual_j, r->ref.energy_max_j, r->ref.dissipated_j, r->ref_steps);
  for (int i = 0; i < r->n_rows; i++) {
    const csub_accuracy_row *w = &r->rows[i];
    printf("test_accuracy_controller: %s %s rtol %g h %.4g s: err_tip %.3e, balance %.3e J "
           "(%.2e of max(T+W)), D %.4e J, switch %.6f s, steps %ld%s\n",
           label, w->method, w->rtol, w->step, w->err_tip, w->energy_residual_j,
           w->energy_residual_j / w->energy_max_j, w->dissipated_j, w->switch_s, w->steps,
           w->failed ? " (failed)" : "");
  }
}

/* Rows: IDA 1e-4, 1e-6, 1e-8, generalized-α with 240 and 480 steps. */
static void check_rows(const csub_accuracy_result *r)
{
  CHECK(r->n_rows == 5);
  if (r->n_rows != 5) return;
  for (int i = 0; i < 5; i++) CHECK(!r->rows[i].failed);
  CHECK(r->tip_ref_max_m > 0.01);
  CHECK(r->rows[2].err_tip < 1e-5); /* two tolerances agree: the reference converged */
  CHECK(r->rows[0].err_tip > r->rows[1].err_tip && r->rows[1].err_tip > r->rows[2].err_tip);
  for (int i = 0; i < 5; i++) CHECK_CLOSE(r->rows[i].switch_s, r->ref.switch_s, 0, DT);
  double ratio = r->rows[3].err_tip / r->rows[4].err_tip;
  printf("test_accuracy_controller: generalized-alpha error ratio per halving %.3f\n", ratio);
  CHECK(ratio > 2.8 && ratio < 5.6);
}

/* Energy balance of a row against N · rtol · max(T + W); D above twice that. */
static void check_balance(const csub_accuracy_row *w, long steps)
{
  double bound = (double)steps * w->rtol * w->energy_max_j;
  printf("test_accuracy_controller: full rtol %g: balance %.3e J, bound N rtol max(T+W) "
         "%.3e J, D %.4e J\n",
         w->rtol, w->energy_residual_j, bound, w->dissipated_j);
  CHECK(w->energy_residual_j <= bound);
  CHECK(w->dissipated_j > 2 * bound);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "tests/dyn/shaft-reduced.yaml", 0, NULL, &model));
  if (!model) return csub_test_summary("test_accuracy_controller");
  model->has_gravity = 0;
  const double tilt = 1e-3;
  model->motions[0].axis[0] = 1 / sqrt(1 + tilt * tilt);
  model->motions[0].axis[1] = 0;
  model->motions[0].axis[2] = tilt / sqrt(1 + tilt * tilt);
  static const csub_real rtol[3] = {1e-4, 1e-6, 1e-8};
  static const long ga[2] = {240, 480}; /* h = 12.5, 6.25 ms */
  csub_accuracy_options o = {.n_rtol = 3,
                             .rtol = rtol,
                             .n_ga = 2,
                             .ga_steps = ga,
                             .ref_rtol = 1e-10,
                             .t_end = 3.0,
                             .n_samples = 120,
                             .controller = CSUB_ACCURACY_RUN};
  csub_accuracy_result r;
  CHECK_OK(csub_study_accuracy(ctx, model, &o, NULL, &r));
  print_rows("model1", &r);
  check_rows(&r);
  CHECK_CLOSE(law_rate(r.ref.switch_s), OMEGA_1, 0.01, 0);
  /* D = 0 before the switch: the damped coordinates were quasi-static (no velocity) */
  csub_accuracy_options op = o;
  op.t_end = 1.6;
  op.n_rtol = 1;
  op.n_ga = 0;
  op.n_samples = 64;
  csub_accuracy_result rp;
  CHECK_OK(csub_study_accuracy(ctx, model, &op, NULL, &rp));
  printf("test_accuracy_controller: model1 before the crossing (0-1.6 s): switch %g, D %.3e J\n",
         rp.ref.switch_s, rp.ref.dissipated_j);
  CHECK(isnan(rp.ref.switch_s) && rp.ref.dissipated_j == 0);

  /* the same shaft as a full beam */
  model->substructures[0].reduction.kind = CSUB_REDUCTION_FULL;
  csub_accuracy_result rf;
  CHECK_OK(csub_study_accuracy(ctx, model, &o, NULL, &rf));
  print_rows("full", &rf);
  check_rows(&rf);
  CHECK(law_rate(rf.ref.switch_s - DT) < OMEGA_1 * 1.01 &&
        law_rate(rf.ref.switch_s) > OMEGA_1 * 0.99);
  check_balance(&rf.ref, rf.ref_steps);
  for (int i = 0; i < 3 && rf.n_rows == 5; i++) check_balance(&rf.rows[i], rf.rows[i].steps);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_accuracy_controller");
}
