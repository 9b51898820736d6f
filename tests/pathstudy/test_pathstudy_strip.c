/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cantilever strip under end shear (Sze, Liu & Lo 2004, problem 3.1) with `corosub path`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Sze, Liu & Lo (2004), Finite Elements in Analysis and Design 40:1551-1569, Table of
 * problem 3.1 (16x1 mesh; read from the copies in MBDyn tests/plates/sze2004/sze31 and
 * Elmer fem/tests/Shell_Cantilever_High_Order): P/Pmax, -u_tip, w_tip. */
static const double ref[][3] = {{0.05, 0.026, 0.663}, {0.10, 0.103, 1.309}, {0.15, 0.224, 1.922},
                                {0.20, 0.381, 2.493}, {0.25, 0.563, 3.015}, {0.30, 0.763, 3.488},
                                {0.40, 1.184, 4.292}};
enum { NREF = sizeof ref / sizeof ref[0], MAXP = 1000 };
static const double L = 10, EI = 1.2e6 * 1.0 * 0.001 / 12, PMAX = 4;

typedef struct samples {
  int n;
  double P[MAXP], u[MAXP], w[MAXP];
} samples;

static int on_point(void *user, const csub_study_path_sample *s)
{
  samples *sm = user;
  if (sm->n < MAXP && s->lambda >= 0) {
    sm->P[sm->n] = s->load;
    sm->u[sm->n] = -s->tip[0];
    sm->w[sm->n] = s->tip[2];
    sm->n++;
  }
  return 0;
}

/* Shortening of the theory: the membrane Green strain u' + (u'^2 + w'^2)/2 vanishes
 * (no axial force at the free end), so u' = sqrt(1 - w'^2) - 1 with the linear bending
 * slope w' = P (2Lx - x^2)/(2EI); Simpson's rule on 2000 intervals. Real only while the
 * tip slope P L^2/(2EI) < 1: P = 2EI/L^2 is a limit point of the theory. */
static double shortening(double P)
{
  const int m = 2000;
  double sum = 0;
  for (int i = 0; i <= m; i++) {
    double x = L * i / m, wp = P * (2 * L * x - x * x) / (2 * EI);
    double g = 1 - sqrt(1 - wp * wp);
    sum += (i == 0 || i == m ? 1 : i % 2 ? 4 : 2) * g;
  }
  return sum * L / (3 * m);
}

/* Linear interpolation at load P on the rising part (steps of 0.0125 Pmax). */
static int at_load(const samples *sm, double P, double *u, double *w)
{
  for (int i = 1; i < sm->n; i++)
    if (sm->P[i - 1] <= P && sm->P[i] >= P && sm->P[i] > sm->P[i - 1]) {
      double a = (P - sm->P[i - 1]) / (sm->P[i] - sm->P[i - 1]);
      *u = sm->u[i - 1] + a * (sm->u[i] - sm->u[i - 1]);
      *w = sm->w[i - 1] + a * (sm->w[i] - sm->w[i - 1]);
      return 1;
    }
  return 0;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/benchmarks/sze-strip.yaml", 0, NULL, &model));
  static samples sm;
  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = &sm};
  csub_study_path_result r;
  int rc = csub_study_path(ctx, model, NULL, &o, &r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  CHECK(sm.n > 20);
  CHECK_CLOSE(r.load_ref, 1.0, 1e-12, 0);

  /* Range of validity. The element is of moderate rotations: for the cantilever, whose
   * free end lets the axis shorten without membrane force, its bending is linear,
   * w = P L^3/(3EI), and the shortening follows from zero membrane Green strain
   * (shortening() above). Both are checked as the closed form of the theory the element
   * implements; they depart from the large-rotation table as the tip rotation
   * θ = P L^2/(2EI) grows. */
  printf("test_pathstudy_strip: P/Pmax, -u, -u_ref, dev_u, w, w_ref, dev_w, tip_rotation\n");
  for (int k = 0; k < NREF; k++) {
    double P = ref[k][0] * PMAX, u = 0, w = 0;
    CHECK(at_load(&sm, P, &u, &w));
    double theta = P * L * L / (2 * EI);
    printf("test_pathstudy_strip: %.2f, %.4f, %.3f, %+.2f%%, %.4f, %.3f, %+.2f%%, %.3f\n",
           ref[k][0], u, ref[k][1], 100 * (u / ref[k][1] - 1), w, ref[k][2],
           100 * (w / ref[k][2] - 1), theta);
    CHECK_CLOSE(w, P * L * L * L / (3 * EI), 1e-3, 0); /* linear bending of the theory */
    CHECK_CLOSE(u, shortening(P), 0.01, 0);            /* its shortening */
    if (theta <= 0.2 + 1e-12) {
      /* valid range (θ ≤ 0.2 rad, P/Pmax ≤ 0.10): w within 2 % of the table; -u, a
       * second-order quantity tabulated to 3 decimals, within 2 % plus half a unit of
       * the last printed digit only at P/Pmax = 0.05 (4.3 % high at 0.10) */
      CHECK_CLOSE(w, ref[k][2], 0.02, 0);
      if (ref[k][0] <= 0.05 + 1e-12) CHECK_CLOSE(u, ref[k][1], 0.02, 5e-4);
    } else if (theta >= 0.5) {
      /* beyond it the model departs from the large-rotation solution: the deviation is real */
      CHECK(w / ref[k][2] - 1 > 0.10);
      CHECK(u / ref[k][1] - 1 > 0.2);
    }
  }
  /* the moderate-rotation kinematics give a spurious limit point at P = 2EI/L^2 =
   * 0.5 Pmax (tip slope 1) that the exact (elastica) solution does not have */
  CHECK(r.n_limit >= 1);
  if (r.n_limit >= 1) CHECK_CLOSE(r.limit_load[0], 2 * EI / (L * L), 0.01, 0);
  printf("test_pathstudy_strip: limit points = %d, first at P/Pmax = %.4f, w = %.4f\n", r.n_limit,
         r.n_limit ? r.limit_load[0] / PMAX : 0.0, r.n_limit ? r.limit_deflection[0] : 0.0);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_strip");
}
