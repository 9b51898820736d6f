/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tube along its static path: the lowest natural frequency falls to zero at the limit load. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/model.h"
#include "corosub/study.h"
#include "testlib.h"

/* Under load control a limit point is where the tangent K_t becomes singular
 * (stability of conservative systems, Thompson & Hunt 1973): the lowest ω² of
 * K_t x = ω² M x crosses zero there and is negative just past it, on the
 * descending branch. The path room locates the limit point independently (a
 * zero of dλ/ds), so the two must agree. */
typedef struct rec {
  int n, after, have_limit;
  double f0, f_prev, f_limit, f_after, load_limit;
  double f_min_before; /* smallest f1 on the rising branch before the limit */
} rec;

static int collect(void *user, const csub_study_stiffness_sample *s)
{
  rec *r = user;
  double f = s->n > 0 ? s->freq_hz[0] : NAN;
  if (r->n++ == 0) {
    r->f0 = f;
    r->f_min_before = f;
    return 0;
  }
  if (!r->have_limit) {
    if (s->point_type && strcmp(s->point_type, "limit_max") == 0) {
      r->have_limit = 1;
      r->f_limit = f;
      r->load_limit = s->parameter;
      return 0;
    }
    r->f_min_before = fmin(r->f_min_before, f);
    r->f_prev = f;
    return 0;
  }
  if (r->after++ == 0) r->f_after = f;
  return r->after >= 1; /* one point past the limit is enough */
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  const char *sets[] = {"n_circ=8", "n_axial=10"};
  csub_model *model = NULL;
  CHECK_OK(csub_model_load(ctx, "models/tube.yaml", 2, sets, &model));
  if (model == NULL) return csub_test_summary("test_stiffness_path");
  rec r;
  memset(&r, 0, sizeof r);
  csub_study_stiffness_options o;
  memset(&o, 0, sizeof o);
  o.kind = CSUB_STIFFNESS_PATH;
  o.n_modes = 3;
  o.point_cb = collect;
  o.point_user = &r;
  CHECK_OK(csub_study_stiffness(ctx, model, NULL, &o));
  printf("f1(0) = %.6g Hz, f1 before limit = %.6g Hz, f1(limit at %.6g N) = %.3g Hz, "
         "f1 after = %.6g Hz, samples = %d\n",
         r.f0, r.f_prev, r.load_limit, r.f_limit, r.f_after, r.n);
  CHECK(r.have_limit);
  CHECK(r.f0 > 0.5);                      /* the unloaded tube: ~1.5 Hz */
  CHECK(fabs(r.f_limit) < 1e-3 * r.f0);   /* singular tangent at the limit */
  CHECK(r.f_prev > 0 && r.f_prev < r.f0); /* falling towards it */
  CHECK(r.f_after < 0);                   /* unstable past the limit */
  csub_model_free(&model);
  csub_context_free(&ctx);
  return csub_test_summary("test_stiffness_path");
}
