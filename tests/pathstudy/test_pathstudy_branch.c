/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Branch switching in the path study: the Euler strut's bifurcation and its secondary branch. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sf_ellint.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* models/benchmarks/euler-strut.yaml: cantilever, E = 2.1e11, I_z = 1e-9 (weak), I_y = 4e-9,
 * L = 1, axial tip force. Euler: P_cr = π² E I_z / (4 L²), buckling in the weak plane
 * (lateral deflection along y). Elastica of the cantilever (Timoshenko & Gere, §2.7):
 * P/P_cr = (2 K(k)/π)², k = sin(α/2), α the tip rotation. */
static const double PCR = M_PI * M_PI * 2.1e11 * 1e-9 / 4.0;

typedef struct watch {
  int switched, n_after, lateral_on_primary, out_of_plane;
  double max_dev_flat, max_dev_elastica, alpha_last, uy_last, uy_first;
  int monotone;
} watch;

static int on_point(void *user, const csub_study_path_sample *s)
{
  watch *w = user;
  if (strcmp(s->type, "switched") == 0) w->switched = 1;
  if (!w->switched) {
    if (fabs(s->tip[1]) > 1e-12) w->lateral_on_primary = 1;
    return 0;
  }
  /* on the secondary branch */
  double alpha = fabs(s->tip[5]);
  double K = gsl_sf_ellint_Kcomp(sin(alpha / 2), GSL_PREC_DOUBLE);
  double el = pow(2 * K / M_PI, 2);
  w->max_dev_flat = fmax(w->max_dev_flat, fabs(s->load / PCR - 1));
  w->max_dev_elastica = fmax(w->max_dev_elastica, fabs(s->load / PCR - el));
  if (fabs(s->tip[2]) > 1e-6 * fabs(s->tip[1])) w->out_of_plane = 1;
  if (w->n_after == 0)
    w->uy_first = s->tip[1];
  else if (fabs(s->tip[1]) < fabs(w->uy_last))
    w->monotone = 0;
  w->uy_last = s->tip[1];
  w->alpha_last = alpha;
  return ++w->n_after >= 40;
}

static int trace(csub_context *ctx, int n_sets, const char **sets, watch *w,
                 csub_study_path_result *r)
{
  csub_model *model = NULL;
  int rc = csub_model_load(ctx, "models/benchmarks/euler-strut.yaml", n_sets, sets, &model);
  if (rc) return rc;
  memset(w, 0, sizeof *w);
  w->monotone = 1;
  csub_study_path_options o = {.vtu_every = -1, .point_cb = on_point, .point_user = w};
  rc = csub_study_path(ctx, model, NULL, &o, r);
  if (rc) fprintf(stderr, "%s\n", csub_context_last_error(ctx));
  csub_model_free(&model);
  return rc;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  watch w;
  csub_study_path_result r;

  /* primary branch: straight, the bifurcation located at Euler's load */
  CHECK_OK(trace(ctx, 0, NULL, &w, &r));
  CHECK(r.n_bifurcation >= 1);
  CHECK(!w.switched);
  CHECK(!w.lateral_on_primary);
  if (r.n_bifurcation >= 1) {
    printf("test_pathstudy_branch: bifurcation P = %.4f N (Euler %.4f, %+.2e)\n",
           r.bifurcation_load[0], PCR, r.bifurcation_load[0] / PCR - 1);
    CHECK_CLOSE(r.bifurcation_load[0], PCR, 1e-3, 0);
    /* the first critical point a user is given: that bifurcation (the strut has no limit
     * point before it) */
    int fbif = 0, fk = -1;
    CHECK(csub_study_path_first_critical(&r, &fbif, &fk) == 1);
    CHECK(fbif == 1 && fk == 0);
  }

  /* secondary branch, both sides of the mode */
  double uy_side[2] = {0, 0};
  for (int side = 0; side < 2; side++) {
    const char *sets[2] = {"path_branch=secondary",
                           side ? "path_branch_side=-1" : "path_branch_side=1"};
    CHECK_OK(trace(ctx, 2, sets, &w, &r));
    CHECK(w.switched);
    CHECK(w.n_after >= 10);
    CHECK(!w.out_of_plane); /* the weak plane buckles first */
    CHECK(w.monotone);      /* the buckle grows along the branch */
    CHECK(fabs(w.uy_last) > 10 * fabs(w.uy_first));
    uy_side[side] = w.uy_last;
    printf("test_pathstudy_branch: side %+d: %d points on the secondary branch, tip uy = %.3e m, "
           "alpha = %.3e rad, max |P/Pcr - 1| = %.2e, max |P/Pcr - elastica| = %.2e\n",
           side ? -1 : 1, w.n_after, w.uy_last, w.alpha_last, w.max_dev_flat, w.max_dev_elastica);
    /* the moderate-rotation beam's secondary branch is flat at P_cr; the elastica rises
     * by α²/8, which is below 1e-3 over the range reached */
    CHECK(w.alpha_last < 0.08);
    CHECK_CLOSE(1 + w.max_dev_flat, 1, 1e-3, 0);
    CHECK(w.max_dev_elastica < 1e-3);
  }
  CHECK(uy_side[0] * uy_side[1] < 0); /* the other side of the null vector */

  /* a bad choice is refused */
  const char *bad[1] = {"path_branch=2"};
  CHECK(trace(ctx, 1, bad, &w, &r) == CSUB_EINPUT);
  csub_context_free(&ctx);
  return csub_test_summary("test_pathstudy_branch");
}
