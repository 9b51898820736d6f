/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rotating cantilever: flapwise and chordwise frequencies vs Hamza-Cherif & Houmat (2004). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Hamza-Cherif & Houmat, "Natural frequencies of rotating cantilever flexible
 * beams by using the p-version of the FEM", ICAS 2004, Table 2 (Euler-Bernoulli,
 * no hub radius, slenderness 70), as read from octave-user/mboct-fem-pkg
 * inst/fem_tests.m TEST 60; mu = 0 is Thomson's (beta L)^2 = 3.5160.
 * Dimensionless speed mu = Omega sqrt(rho A L^4/EI), frequency omega sqrt(rho A L^4/EI). */
static const double mu_ref[6] = {0, 2, 4, 6, 8, 10};
static const double flap_ref[6] = {3.5160, 4.1373, 5.5850, 7.3603, 9.2568, 11.2023};
static const double chord_ref[6] = {NAN, 3.6195, 3.888, 4.2393, 4.6105, 4.97};

typedef struct got {
  int n;
  double rate[8], flap[8], chord[8];
} got;

static int collect(void *user, const csub_study_stiffness_sample *s)
{
  got *g = user;
  if (g->n >= 8) return 1;
  g->rate[g->n] = s->rate;
  g->flap[g->n] = g->chord[g->n] = NAN;
  for (int m = 0; m < s->n; m++) {
    if (isnan(g->flap[g->n]) && strcmp(s->label[m], "flapwise") == 0) g->flap[g->n] = s->freq_hz[m];
    if (isnan(g->chord[g->n]) && strcmp(s->label[m], "chordwise") == 0)
      g->chord[g->n] = s->freq_hz[m];
  }
  g->n++;
  return 0;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  const char *sets[] = {"mu=10", "stiffness_points=6"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/rotating-cantilever.yaml", 2, sets, &model));
  if (model == NULL) return csub_test_summary("test_stiffness_rotating");
  const csub_model_param *p;
  double E = 0, rho = 0, L = 0, lam = 0;
  if (csub_model_parameter(model, "young", &p) == CSUB_OK) E = p->number;
  if (csub_model_parameter(model, "density", &p) == CSUB_OK) rho = p->number;
  if (csub_model_parameter(model, "length", &p) == CSUB_OK) L = p->number;
  if (csub_model_parameter(model, "slenderness", &p) == CSUB_OK) lam = p->number;
  /* sqrt(rho A L^4 / EI) = L lambda sqrt(rho/E) */
  double tscale = L * lam * sqrt(rho / E);
  csub_study_stiffness_options o;
  memset(&o, 0, sizeof o);
  CHECK_OK(csub_study_stiffness_options_from_model(ctx, model, &o));
  CHECK(o.kind == CSUB_STIFFNESS_ROTATING && o.n_points == 6);
  got g = {0};
  double chord_gyro[6] = {0};
  o.point_cb = collect;
  o.point_user = &g;
  for (int method = CSUB_STIFFNESS_GYROSCOPIC; method <= CSUB_STIFFNESS_SYMMETRIC; method++) {
    g.n = 0;
    o.method = method;
    CHECK_OK(csub_study_stiffness(ctx, model, NULL, &o));
    CHECK(g.n == 6);
    for (int k = 0; k < g.n && k < 6; k++) {
      double mu = g.rate[k] * tscale;
      double wf = 2 * M_PI * g.flap[k] * tscale, wc = 2 * M_PI * g.chord[k] * tscale;
      printf("%s mu = %5.2f  flapwise %8.4f (ref %8.4f, %+.2f %%)  chordwise %8.4f (ref %8.4f, "
             "%+.2f %%)\n",
             method == CSUB_STIFFNESS_GYROSCOPIC ? "gyro" : "symm", mu, wf, flap_ref[k],
             100 * (wf / flap_ref[k] - 1), wc, chord_ref[k], 100 * (wc / chord_ref[k] - 1));
      CHECK_CLOSE(mu, mu_ref[k], 1e-9, 1e-9);
      CHECK_CLOSE(wf, flap_ref[k], 0.01, 0);
      if (k == 0)
        CHECK_CLOSE(wc, flap_ref[0], 0.01, 0); /* square section: same at rest */
      else if (method == CSUB_STIFFNESS_GYROSCOPIC) {
        CHECK_CLOSE(wc, chord_ref[k], 0.015, 0);
        chord_gyro[k] = wc;
      } else {
        /* without Coriolis the chordwise-axial coupling is lost: frequencies come out
         * higher, by under 3 % up to mu = 10 on this slenderness */
        CHECK_CLOSE(wc, chord_ref[k], 0.03, 0);
        CHECK(wc >= chord_gyro[k] * (1 - 1e-9));
      }
    }
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_stiffness_rotating");
}
