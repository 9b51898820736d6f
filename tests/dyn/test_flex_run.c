/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub run` on a model with a free frame (models/flexible-pendulum.yaml, made stiff
 * by parameter overrides): csub_study_run dispatches to the multibody run; at the rigid
 * compound pendulum's quarter period K(1/√2)/√(m g d/I_p) the frame angle is −π/2, the
 * energy error of the history is at the solver tolerance. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/dyn.h"
#include "corosub/model.h"
#include "corosub/output.h"
#include "corosub/rigid.h"
#include "corosub/study.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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
  const char *sets[] = {"EI=1400", "EA=2.8e6", "GA=1e6"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/flexible-pendulum.yaml", 3, sets, &model));
  if (!model) return csub_test_summary("test_flex_run");
  CHECK(csub_study_run_multibody_applies(model) == 1);
  /* the rigid compound pendulum of the same data: beam ρAL³/3 + rotary ρA·EI/EA·L, tip m L² */
  const double L = 1.0, rhoA = 1.2, mt = 0.3, g = 9.81, EI = 1400, EA = 2.8e6;
  const double Ip = rhoA * L * L * L / 3 + rhoA * EI / EA * L + mt * L * L;
  const double md = rhoA * L * L / 2 + mt * L, tq = ellip_k(1 / sqrt(2.0)) / sqrt(md * g / Ip);
  model->solver.t_end = tq;
  model->solver.rtol = 1e-9;
  model->solver.atol = 1e-11;
  model->outputs.history_interval = tq / 40;
  const char *dir = "results/test-flex-run";
  CHECK_OK(csub_mkdir_p(ctx, dir));
  CHECK_OK(csub_study_run(ctx, model, dir));
  FILE *f = fopen("results/test-flex-run/history.csv", "r");
  CHECK(f != NULL);
  double last[13] = {0}, emax = 0;
  int rows = 0;
  if (f) {
    char line[4096];
    if (fgets(line, sizeof line, f)) /* header */
      while (fgets(line, sizeof line, f)) {
        char *p = line, *e;
        for (int c = 0; c < 13; c++) {
          last[c] = strtod(p, &e);
          p = e;
          while (*p == ',') p++;
        }
        emax = fmax(emax, fabs(last[11]));
        rows++;
      }
    fclose(f);
  }
  printf("test_flex_run: %d rows, t = %.9g s (rigid quarter period %.9g), frame angle %.9g "
         "(want %.9g), max |energy error| = %.3g J of m g d = %.4g J\n",
         rows, last[0], tq, last[4], -M_PI / 2, emax, md * g);
  CHECK(rows == 41);
  CHECK_CLOSE(last[0], tq, 1e-9, 0); /* the table keeps 10 digits */
  CHECK(fabs(last[4] + M_PI / 2) < 1e-3);
  CHECK(emax < 1e-7 * md * g);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_flex_run");
}
