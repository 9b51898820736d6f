/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hinged cylindrical roof, snap-through (Sze, Liu & Lo 2004, problem 3.8, h = 12.7). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Sze, Liu & Lo (2004), Finite Elements in Analysis and Design 40:1551-1569, Riks path
 * of the isotropic roof h = 12.7 (sze38_ref_a.dat, copies in MBDyn and Elmer tests):
 * P/Pmax against -W under the load, Pmax = 3000; limit point 0.742 Pmax ≈ 2226. */
static const double ref[][2] = {{0.0877, 0.693}, {0.1980, 1.638}, {0.3473, 3.087}, {0.4686, 4.477},
                                {0.5647, 5.802}, {0.6381, 7.057}, {0.6908, 8.237}, {0.7246, 9.339}};
enum { NREF = sizeof ref / sizeof ref[0], MAXP = 400 };
static const double PMAX = 3000;

typedef struct samples {
  int n, after_limit;
  double P[MAXP], W[MAXP];
} samples;

static int on_point(void *user, const csub_study_path_sample *s)
{
  samples *sm = user;
  if (sm->after_limit == 0 && sm->n < MAXP) { /* the rising part */
    sm->P[sm->n] = s->load;
    sm->W[sm->n] = s->deflection; /* -W: the load pushes along -z */
    sm->n++;
  }
  if (sm->after_limit > 0 || strcmp(s->type, "limit_max") == 0) sm->after_limit++;
  return sm->after_limit > 2; /* two points past the limit are enough */
}

/* load at deflection W on the rising part (linear interpolation) */
static int load_at(const samples *sm, double W, double *P)
{
  for (int i = 1; i < sm->n; i++)
    if (sm->W[i - 1] <= W && sm->W[i] >= W) {
      *P =
          sm->P[i - 1] + (W - sm->W[i - 1]) / (sm->W[i] - sm->W[i - 1]) * (sm->P[i] - sm->P[i - 1]);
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
  CHECK_OK(csub_model_load(ctx, "models/benchmarks/sze-roof.yaml", 0, NULL, &model));
  static samples sm;
  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = &sm};
  csub_study_path_result r;
  int rc = csub_study_path(ctx, model, NULL, &o, &r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  CHECK(r.n_limit >= 1);
  CHECK(r.have_c);
  if (r.n_limit >= 1) {
    printf("test_pathstudy_roof: limit P = %.1f (Sze 2226, %+.2f%%), -W = %.3f (Sze between "
           "10.358 and 11.293)\n",
           r.limit_load[0], 100 * (r.limit_load[0] / 2226 - 1), r.limit_deflection[0]);
    CHECK(r.limit_is_max[0]);
    CHECK_CLOSE(r.limit_load[0], 0.742 * PMAX, 0.03, 0);
    CHECK(r.limit_deflection[0] > 9.339 && r.limit_deflection[0] < 12.903);
  }
  /* the rising branch against the table within 3 % in load */
  for (int k = 0; k < NREF; k++) {
    double P = 0;
    CHECK(load_at(&sm, ref[k][1], &P));
    printf("test_pathstudy_roof: -W = %.3f, P/Pmax = %.4f (Sze %.4f, %+.2f%%)\n", ref[k][1],
           P / PMAX, ref[k][0], 100 * (P / PMAX / ref[k][0] - 1));
    CHECK_CLOSE(P / PMAX, ref[k][0], 0.03, 0);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_roof");
}
