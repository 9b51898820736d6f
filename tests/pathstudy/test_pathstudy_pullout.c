/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pull-out of an open-ended cylinder (Sze, Liu & Lo 2004, problem 3.5) up to the snap. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/fe.h"
#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Sze, Liu & Lo (2004), FEAD 40:1551-1569, table of problem 3.5 (sze35_ref.dat, copies in
 * MBDyn's tests/plates/sze2004/sze35): P/Pmax, w_A, -u_B, -u_C, Pmax = 40000, Sze's 24x36
 * mesh on 1/8 of the shell. The jump between 0.50 and 0.525 is the snap-through. */
static const double ref[][4] = {{0.025, 0.819, 0.864, 0.872}, {0.05, 1.260, 1.471, 1.493},
                                {0.10, 1.707, 2.217, 2.293},  {0.15, 1.936, 2.641, 2.792},
                                {0.20, 2.079, 2.904, 3.106},  {0.30, 2.257, 3.227, 3.452}};
enum { NREF = sizeof ref / sizeof ref[0], MAXP = 400 };
static const double PMAX = 40000, R = 4.953, L = 10.35;

typedef struct samples {
  csub_index dA, dB, dC; /* z indices of w_A (uz at A), u_B and u_C (uy at B, C) */
  int n, after_limit;
  double P[MAXP], v[MAXP][3];
} samples;

static int on_point(void *user, const csub_study_path_sample *s)
{
  samples *sm = user;
  if (sm->after_limit == 0 && sm->n < MAXP) {
    sm->P[sm->n] = s->load;
    sm->v[sm->n][0] = s->z[sm->dA];
    sm->v[sm->n][1] = -s->z[sm->dB];
    sm->v[sm->n][2] = -s->z[sm->dC];
    sm->n++;
  }
  if (sm->after_limit > 0 || strcmp(s->type, "limit_max") == 0) sm->after_limit++;
  return sm->after_limit > 1;
}

/* the fe point at X (within 1e-6 R), or -1 */
static csub_index point_at(const csub_fe_model *fe, double x, double y, double z)
{
  for (csub_index p = 0; p < csub_fe_n_points(fe); p++) {
    double X[3];
    if (csub_fe_point_coords(fe, p, X) == CSUB_OK && fabs(X[0] - x) < 1e-6 * R &&
        fabs(X[1] - y) < 1e-6 * R && fabs(X[2] - z) < 1e-6 * R)
      return p;
  }
  return -1;
}

/* values at load P on the rising part (linear interpolation) */
static int values_at(const samples *sm, double P, double out[3])
{
  for (int i = 1; i < sm->n; i++)
    if (sm->P[i - 1] <= P && sm->P[i] >= P) {
      double a = (P - sm->P[i - 1]) / (sm->P[i] - sm->P[i - 1]);
      for (int k = 0; k < 3; k++) out[k] = (1 - a) * sm->v[i - 1][k] + a * sm->v[i][k];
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
  CHECK_OK(csub_model_load(ctx, "models/benchmarks/sze-pullout.yaml", 0, NULL, &model));
  static samples sm;
  /* the study builds the same substructure: its unknowns are numbered alike */
  csub_study_fe *s = NULL;
  CHECK_OK(csub_study_fe_build(ctx, model, 0, "path", CSUB_SUPPORT_JOINTS_FIXED, &s));
  csub_index pA = point_at(s->fe, L / 2, 0, R), pB = point_at(s->fe, L / 2, R, 0),
             pC = point_at(s->fe, 0, R, 0);
  CHECK(pA >= 0 && pB >= 0 && pC >= 0);
  sm.dA = csub_fe_dof_index(s->fe, pA, 2);
  sm.dB = csub_fe_dof_index(s->fe, pB, 1);
  sm.dC = csub_fe_dof_index(s->fe, pC, 1);
  csub_study_fe_free(&s);
  CHECK(sm.dA >= 0 && sm.dB >= 0 && sm.dC >= 0);

  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = &sm};
  csub_study_path_result r;
  int rc = csub_study_path(ctx, model, NULL, &o, &r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  CHECK_OK(rc);
  static const char *const name[3] = {"w_A", "-u_B", "-u_C"};
  for (int k = 0; k < NREF; k++) {
    double v[3] = {0, 0, 0};
    CHECK(values_at(&sm, ref[k][0] * PMAX, v));
    for (int c = 0; c < 3; c++) {
      printf("test_pathstudy_pullout: P/Pmax = %.3f, %s = %.4f (Sze %.3f, %+.2f%%)\n", ref[k][0],
             name[c], v[c], ref[k][c + 1], 100 * (v[c] / ref[k][c + 1] - 1));
      /* measured deviations (docs/path-study.md), not agreement: the model is softer,
       * by 2-5 % up to P = 0.05 Pmax and by up to 6 % (w_A) and 12 % (-u_B, -u_C) to
       * 0.3 Pmax; a wrong load, geometry or point fails these bands */
      double tol = ref[k][0] <= 0.05 ? 0.05 : c == 0 ? 0.07 : 0.13;
      CHECK_CLOSE(v[c], ref[k][c + 1], tol, 0);
      CHECK(v[c] > ref[k][c + 1]);
    }
  }
  if (r.n_limit >= 1)
    printf("test_pathstudy_pullout: snap (limit) P/Pmax = %.4f, w_A = %.4f (Sze: jump between "
           "0.50 and 0.525, w_A 2.473 before it)\n",
           r.limit_load[0] / PMAX, r.limit_deflection[0]);
  CHECK(r.n_limit >= 1);
  if (r.n_limit >= 1) {
    /* the model snaps early (0.33 Pmax against Sze's 0.50-0.525), at nearly Sze's w_A */
    CHECK(r.limit_is_max[0]);
    CHECK(r.limit_load[0] / PMAX > 0.25 && r.limit_load[0] / PMAX < 0.40);
    CHECK_CLOSE(r.limit_deflection[0], 2.473, 0.03, 0);
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_pullout");
}
