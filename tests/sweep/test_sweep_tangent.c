/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The tangent criterion of corosub sweep on an asymmetric cantilever spun up about its own
 * axis: the critical final rate is the lower bending frequency (analytic), shifted by the
 * dwell time through the spin-up law; times of instability from the same law. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/study.h"
#include "sweep_tmp.h"
#include "testlib.h"

static const char *model = "tests/sweep/axial-shaft.yaml";
static const double PI = 3.14159265358979323846;
static const double T_S = 6.0, T_END = 8.0;

/* hub rate of the spin-up law (models/spinup-beam.yaml) at t <= T_S, over omega_s */
static double rate_fraction(double t)
{
  return t >= T_S ? 1.0 : (t - T_S / (2 * PI) * sin(2 * PI * t / T_S)) / T_S;
}

/* the time the rate omega_s * rate_fraction(t) reaches w (bisection; T_S if never) */
static double crossing(double omega_s, double w)
{
  double a = 0, b = T_S;
  if (omega_s * rate_fraction(b) < w) return NAN;
  for (int i = 0; i < 80; i++) {
    double c = 0.5 * (a + b);
    if (omega_s * rate_fraction(c) < w)
      a = c;
    else
      b = c;
  }
  return 0.5 * (a + b);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  /* first bending frequency about the soft axis: EI = 1.4e4 N m^2, rho A = 1.2 kg/m,
   * L = 10 m (the stiff axis has 2 EI, so the band is [w1, 1.414 w1]) */
  const double w1 = 1.875104068711961 * 1.875104068711961 * sqrt(1.4e4 / (1.2 * 1e4));
  const double dwells[2] = {0.5, 3.0};
  for (int d = 0; d < 2; d++) {
    csub_sweep_options o;
    memset(&o, 0, sizeof o);
    snprintf(o.param, sizeof o.param, "omega_s");
    o.criterion = CSUB_SWEEP_TANGENT;
    o.bound = dwells[d]; /* the dwell time [s] */
    o.lo = 3.7;
    o.hi = 4.1;
    o.tol = 0.05;
    o.workers = 2;
    char dir[512], path[600];
    CHECK(csub_test_tmpdir(dir, sizeof dir, "sweep_tangent") == 0);
    csub_sweep_result r;
    CHECK_OK(csub_study_sweep(ctx, model, 0, NULL, &o, dir, &r));
    /* the rate must stay above w1 for longer than the dwell: the lowest final rate whose
     * spin-up passes w1 at T_END − dwell (dwell < hold time 2 s: w1 itself) */
    double tau = T_END - dwells[d], want = w1 / rate_fraction(tau);
    printf("tangent: dwell = %g s, critical = %.5f, bracket = [%.5f, %.5f], analytic = %.5f\n",
           dwells[d], r.critical_value, r.bracket_lo, r.bracket_hi, want);
    CHECK(r.bracketed);
    CHECK(strcmp(r.stop, "converged") == 0);
    /* 10 beam elements: the frequency is 0.17 % low (docs/stiffness.md); plus tol */
    CHECK(r.bracket_lo < want * 1.004 && r.bracket_hi > want * 0.99);
    CHECK_CLOSE(r.critical_value, want, 6e-3, 0);
    /* rows: verdict ⇔ indicator ≥ 1, instability time from the spin-up law */
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *csv = sweep_tmp_read(path);
    CHECK(csv != NULL);
    int n_unstable = 0;
    for (const char *line = csv ? strchr(csv, '\n') : NULL; line && line[1];) {
      line++;
      int k, round;
      double value, ind, tip, tinst;
      char verdict[16];
      if (sscanf(line, "%d,%d,%lf,%15[a-z],%lf,%lf,%lf", &k, &round, &value, verdict, &ind, &tip,
                 &tinst) != 7) {
        line = strchr(line, '\n');
        continue;
      }
      int unstable = strcmp(verdict, "unstable") == 0;
      CHECK(unstable == (ind >= 1));
      /* onset from the law, to 0.6 snapshot spacings (0.25 s): mu is interpolated linearly
       * between snapshots, but the growth rate squared below zero is not linear in time */
      if (unstable && value > want * 1.02) {
        double t_on = crossing(value, w1 * 0.9983);
        CHECK_CLOSE(tinst, t_on + dwells[d], 0, 0.15);
        n_unstable++;
      }
      line = strchr(line, '\n');
    }
    CHECK(n_unstable >= 1);
    free(csv);
    csub_test_rmtree(dir);
  }
  /* a negative dwell is refused */
  csub_sweep_options o;
  memset(&o, 0, sizeof o);
  o.criterion = CSUB_SWEEP_TANGENT;
  o.bound = -1;
  char dir[512];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "sweep_tangent_bad") == 0);
  CHECK(csub_study_sweep(ctx, model, 0, NULL, &o, dir, NULL) == CSUB_EINPUT);
  csub_test_rmtree(dir);
  csub_context_free(&ctx);
  return csub_test_summary("test_sweep_tangent");
}
