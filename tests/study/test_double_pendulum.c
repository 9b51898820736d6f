/* SPDX-License-Identifier: GPL-3.0-or-later */
/* models/double-pendulum.yaml through `corosub run` (csub_study_run → the multibody run with
 * two reduced flexible bodies, the second one placed by the model's `placement` key):
 * (1) made very stiff, both absolute beam angles follow the classical rigid double pendulum
 *     of two compound (uniform-beam) pendulums, integrated here independently with GSL's
 *     odeiv2 (rk8pd, 1e-13), to 1e-3 rad over 0.5 s;
 * (2) undamped, T + V (kinetic + strain + gravity) is conserved to 1e-6 of the peak kinetic
 *     energy, for the stiff and for the shipped soft beams. */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/rigid.h"
#include "corosub/study.h"
#include "history_read.h"
#include "testlib.h"

/* OpenBLAS threads on these tiny dense operators cost ~10x on a loaded machine */
void openblas_set_num_threads(int n);

/* Two compound pendulums in the plane, absolute angles φ1, φ2 from +x about z, gravity −y.
 * Lagrangian (hinge of body 2 at the end of body 1, COM of body k at a_k along it):
 *   T = ½ A φ1'² + ½ B φ2'² + C cos(φ1 − φ2) φ1' φ2',  V = g (m1 a1 + m2 L1) sin φ1 + g m2 a2 sin φ2
 * with A = J1 + m2 L1² (J1 about the pivot), B = J2 about the hinge, C = m2 L1 a2. */
typedef struct dp {
  double A, B, C, P1, P2; /* P1 = g (m1 a1 + m2 L1), P2 = g m2 a2 */
} dp;

static int dp_rhs(double t, const double y[], double f[], void *par)
{
  (void)t;
  const dp *p = par;
  const double d = y[0] - y[1], c = cos(d), s = sin(d);
  /* [A  C c; C c  B] [φ1''; φ2''] = [−C s φ2'² − P1 cos φ1; C s φ1'² − P2 cos φ2] */
  const double r1 = -p->C * s * y[3] * y[3] - p->P1 * cos(y[0]);
  const double r2 = p->C * s * y[2] * y[2] - p->P2 * cos(y[1]);
  const double det = p->A * p->B - p->C * p->C * c * c;
  f[0] = y[2];
  f[1] = y[3];
  f[2] = (p->B * r1 - p->C * c * r2) / det;
  f[3] = (p->A * r2 - p->C * c * r1) / det;
  return GSL_SUCCESS;
}

static double dp_energy(const dp *p, const double y[4])
{
  return 0.5 * p->A * y[2] * y[2] + 0.5 * p->B * y[3] * y[3] +
         p->C * cos(y[0] - y[1]) * y[2] * y[3] + p->P1 * sin(y[0]) + p->P2 * sin(y[1]);
}

static double param(const csub_model *m, const char *name)
{
  for (int i = 0; i < m->n_parameters; i++)
    if (strcmp(m->parameters[i].name, name) == 0) return m->parameters[i].number;
  return NAN;
}

/* Run the model file with overrides to t_end; fills h. */
static int run_model(csub_context *ctx, int n_sets, const char *const *sets, double t_end,
                     const char *dir, csub_model **model, history *h)
{
  int rc = csub_model_load(ctx, "models/double-pendulum.yaml", n_sets, sets, model);
  if (rc) return rc;
  (*model)->solver.t_end = t_end;
  (*model)->solver.rtol = 1e-8;
  (*model)->solver.atol = 1e-10;
  (*model)->outputs.history_interval = 0.01;
  (*model)->outputs.vtu_interval = 0;
  if ((rc = csub_mkdir_p(ctx, dir))) return rc;
  if ((rc = csub_study_run(ctx, *model, dir))) return rc;
  char path[512];
  snprintf(path, sizeof path, "%s/history.csv", dir);
  return history_read(path, h) ? CSUB_EIO : CSUB_OK;
}

/* max |energy error| / max kinetic energy of a history */
static double energy_drift(const history *h, double *tmax)
{
  int ce = history_col(h, "energy_error_J"), ck = history_col(h, "kinetic_J");
  double emax = 0, kmax = 0;
  for (int r = 0; r < h->nrow; r++) {
    emax = fmax(emax, fabs(history_at(h, r, ce)));
    kmax = fmax(kmax, history_at(h, r, ck));
  }
  *tmax = kmax;
  return emax / kmax;
}

int main(void)
{
  openblas_set_num_threads(1);
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  /* ---- (1) stiff beams vs the rigid double pendulum */
  const char *stiff[] = {"EI=1e4", "EA=2e6", "GA=1e6", "natural_modes=2"};
  csub_model *model = NULL;
  history h = {0};
  const double t_end = 0.5;
  CHECK_OK(run_model(ctx, 4, stiff, t_end, "results/test-double-pendulum", &model, &h));
  if (!model || h.nrow == 0) {
    fprintf(stderr, "%s\n", csub_context_last_error(ctx));
    return csub_test_summary("test_double_pendulum");
  }
  CHECK(csub_study_run_multibody_applies(model) == 1);
  CHECK(model->n_substructures == 2 && model->substructures[1].mesh.placed);
  const double L1 = param(model, "L1"), L2 = param(model, "L2"), rhoA = param(model, "rhoA");
  const double EI = param(model, "EI"), EA = param(model, "EA"), a20 = param(model, "angle2");
  const double g = 9.81;
  /* uniform beams: mass ρA L, COM at L/2, J about the end ρA L³/3 plus the section's rotary
   * inertia ρ I_z L = ρA (EI/EA) L (the consistent beam mass carries it) */
  const double m1 = rhoA * L1, m2 = rhoA * L2, rI = rhoA * EI / EA;
  const double J1 = rhoA * L1 * L1 * L1 / 3 + rI * L1, J2 = rhoA * L2 * L2 * L2 / 3 + rI * L2;
  dp par = {J1 + m2 * L1 * L1, J2, m2 * L1 * L2 / 2, g * (m1 * L1 / 2 + m2 * L1), g * m2 * L2 / 2};
  gsl_odeiv2_system sys = {dp_rhs, NULL, 4, &par};
  gsl_odeiv2_driver *drv =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-13);
  double y[4] = {0, a20, 0, 0}, t = 0, worst1 = 0, worst2 = 0, e0 = dp_energy(&par, y);
  const int ct = history_col(&h, "time_s"), c1 = history_col(&h, "angle_upper_rad"),
            c2 = history_col(&h, "angle_lower_rad");
  CHECK(ct == 0 && c1 > 0 && c2 > 0);
  for (int r = 0; r < h.nrow && c1 > 0 && c2 > 0; r++) {
    double tr = history_at(&h, r, ct);
    if (tr > t) CHECK(gsl_odeiv2_driver_apply(drv, &t, tr, y) == GSL_SUCCESS);
    worst1 = fmax(worst1, fabs(history_at(&h, r, c1) - y[0]));
    worst2 = fmax(worst2, fabs(a20 + history_at(&h, r, c2) - y[1]));
  }
  double ref_drift = fabs(dp_energy(&par, y) - e0);
  gsl_odeiv2_driver_free(drv);
  double kmax = 0, drift = energy_drift(&h, &kmax);
  printf("test_double_pendulum: stiff (EI = %g N m^2), %d rows to t = %g s: phi1(t_end) = %.9f "
         "(rigid %.9f), phi2 = %.9f (rigid %.9f); max |dphi1| = %.3g rad, max |dphi2| = %.3g "
         "rad; energy error %.3g of T_max = %.4g J (reference ODE drift %.2g J)\n",
         EI, h.nrow, history_at(&h, h.nrow - 1, ct), history_at(&h, h.nrow - 1, c1), y[0],
         a20 + history_at(&h, h.nrow - 1, c2), y[1], worst1, worst2, drift, kmax, ref_drift);
  CHECK(h.nrow == 51);
  CHECK(fabs(y[0]) > 0.5 && fabs(y[1] - y[0] - a20) > 0.5); /* both hinges really swing */
  CHECK(worst1 < 1e-3);
  CHECK(worst2 < 1e-3);
  CHECK(drift < 1e-6);
  history_free(&h);
  csub_model_free(&model);
  /* ---- (2) the shipped soft beams: energy only (no rigid reference) */
  CHECK_OK(run_model(ctx, 0, NULL, 0.5, "results/test-double-pendulum-soft", &model, &h));
  if (model && h.nrow > 0) {
    drift = energy_drift(&h, &kmax);
    int cs = history_col(&h, "strain_J");
    double wmax = 0;
    for (int r = 0; r < h.nrow; r++) wmax = fmax(wmax, history_at(&h, r, cs));
    printf("test_double_pendulum: soft (EI = %g N m^2): energy error %.3g of T_max = %.4g J, "
           "peak strain energy %.3g J\n",
           param(model, "EI"), drift, kmax, wmax);
    CHECK(drift < 1e-6);
    CHECK(wmax > 1e-4); /* the soft beams do bend */
  }
  history_free(&h);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_double_pendulum");
}
