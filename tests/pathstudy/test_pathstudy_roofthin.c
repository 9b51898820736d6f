/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Thin hinged cylindrical roof, h = 6.35 (Sze, Liu & Lo 2004, 3.8): snap-through with snap-back. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Sze, Liu & Lo (2004), Finite Elements in Analysis and Design 40:1551-1569, Riks path of
 * the isotropic roof h = 6.35, P/Pmax against -W under the load, Pmax = 3000 (the
 * whole-roof P, as for h = 12.7): sze38_ref_d.dat of MBDyn's tests/plates/sze2004/sze38
 * (zanoni-mbdyn/MBDyn). Rising part: */
static const double rise[][2] = {
    {0.0517, 1.846}, {0.1182, 5.271}, {0.1583, 8.257}, {0.1837, 10.799}, {0.1914, 11.904}};
/* critical values of the same curve: load maximum 0.1953 at -W = 12.892 (samples 0.1950 at
 * 13.752 either side); largest -W on the snap-back 17.008 (P/Pmax 0.0083); load minimum
 * -0.1288 at -W = 15.778; smallest -W after the snap-back 14.451 (P/Pmax -0.1142). */
static const double PMAX = 3000;
enum { MAXP = 600 };

typedef struct samples {
  int n, n_rise, phase; /* phase 0 rising, 1 after the maximum, 2 after the minimum */
  double P[MAXP], W[MAXP];
  double w_back_max, w_back_min;
} samples;

static int on_point(void *user, const csub_study_path_sample *s)
{
  samples *sm = user;
  if (sm->n < MAXP) {
    sm->P[sm->n] = s->load;
    sm->W[sm->n] = s->deflection;
    sm->n++;
  }
  if (sm->phase == 0) sm->n_rise = sm->n;
  if (sm->phase == 0 && strcmp(s->type, "limit_max") == 0) {
    sm->phase = 1;
    sm->w_back_max = s->deflection;
    sm->w_back_min = INFINITY;
  }
  if (sm->phase == 1) { /* between the load maximum and the load minimum */
    sm->w_back_max = fmax(sm->w_back_max, s->deflection);
    if (s->load < 0) sm->w_back_min = fmin(sm->w_back_min, s->deflection);
  }
  if (sm->phase == 1 && strcmp(s->type, "limit_min") == 0) sm->phase = 2;
  /* stop once the path rises again clearly beyond the snap-back */
  return sm->phase == 2 && s->deflection > 20;
}

static int load_at(const samples *sm, double W, double *P)
{
  for (int i = 1; i < sm->n_rise; i++)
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
  const char *sets[] = {"thickness=6.35"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/benchmarks/sze-roof.yaml", 1, sets, &model));
  static samples sm;
  csub_study_path_options o = {
      .vtu_every = -1, .load_drop = -1, .point_cb = on_point, .point_user = &sm};
  csub_study_path_result r;
  int rc = csub_study_path(ctx, model, NULL, &o, &r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  CHECK(sm.phase == 2);
  CHECK(r.n_limit >= 2);
  if (r.n_limit >= 2) {
    printf("test_pathstudy_roofthin: load maximum P = %.1f = %.4f Pmax (Sze 0.1953, %+.2f%%), "
           "-W = %.3f (Sze 12.892)\n",
           r.limit_load[0], r.limit_load[0] / PMAX, 100 * (r.limit_load[0] / PMAX / 0.1953 - 1),
           r.limit_deflection[0]);
    printf("test_pathstudy_roofthin: load minimum P = %.1f = %.4f Pmax (Sze -0.1288, %+.2f%%), "
           "-W = %.3f (Sze 15.778)\n",
           r.limit_load[1], r.limit_load[1] / PMAX, 100 * (r.limit_load[1] / PMAX / -0.1288 - 1),
           r.limit_deflection[1]);
    CHECK(r.limit_is_max[0] && !r.limit_is_max[1]);
    CHECK_CLOSE(r.limit_load[0] / PMAX, 0.1953, 0.02, 0);
    CHECK(r.limit_deflection[0] > 11.904 && r.limit_deflection[0] < 14.472);
    CHECK_CLOSE(r.limit_load[1] / PMAX, -0.1288, 0.03, 0);
    CHECK(r.limit_deflection[1] > 14.862 && r.limit_deflection[1] < 16.961);
  }
  /* the snap-back: -W turns back after the load maximum, then grows again */
  printf("test_pathstudy_roofthin: snap-back: largest -W = %.3f (Sze 17.008), smallest -W "
         "at P < 0 = %.3f (Sze 14.451)\n",
         sm.w_back_max, sm.w_back_min);
  CHECK_CLOSE(sm.w_back_max, 17.008, 0.02, 0);
  CHECK_CLOSE(sm.w_back_min, 14.451, 0.03, 0);
  for (int k = 0; k < (int)(sizeof rise / sizeof rise[0]); k++) {
    double P = 0;
    CHECK(load_at(&sm, rise[k][1], &P));
    printf("test_pathstudy_roofthin: -W = %.3f, P/Pmax = %.4f (Sze %.4f, %+.2f%%)\n", rise[k][1],
           P / PMAX, rise[k][0], 100 * (P / PMAX / rise[k][0] - 1));
    CHECK_CLOSE(P / PMAX, rise[k][0], 0.03, 0);
  }
  /* the whole roof also bifurcates (unsymmetric modes a quarter model cannot show) */
  for (int i = 0; i < r.n_bifurcation; i++)
    printf("test_pathstudy_roofthin: bifurcation P = %.1f, -W = %.3f\n", r.bifurcation_load[i],
           r.bifurcation_deflection[i]);
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_roofthin");
}
