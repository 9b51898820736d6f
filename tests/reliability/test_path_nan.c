/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A path whose residual turns NaN past its end: recoverable cuts, then a located stop below ds_min. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/path.h"
#include "testlib.h"

/* One unknown, f(z) = z + 1 − √(1 − z²): a spring that stiffens without bound as z → 1
 * (f' = 1 + z/√(1 − z²)) and has no state beyond it (√ of a negative number is NaN, as an
 * element past its validity would give). The path λ = f(z) ends at (z, λ) = (1, 2) with
 * arc length finite; past it every corrector iterate is refused, the step is halved and
 * the run must stop below ds_min with STEP_FAILED, keeping the last equilibrium. */
typedef struct counts {
  long nan_force, calls;
} counts;

static int force(void *u, const double *z, double *f)
{
  counts *c = u;
  c->calls++;
  f[0] = z[0] + 1 - sqrt(1 - z[0] * z[0]);
  if (!isfinite(f[0])) c->nan_force++; /* the path room must catch it, not us */
  return 0;
}

static int tangent(void *u, const double *z, csub_sparse *K)
{
  (void)u;
  K->values[0] = 1 + z[0] / sqrt(1 - z[0] * z[0]);
  return 0;
}

static void run(csub_context *ctx, double ds_min, double *dist)
{
  const csub_index cp[2] = {0, 1}, ri[1] = {0};
  csub_sparse *S = NULL;
  CHECK_OK(csub_sparse_create_csc(NULL, 1, 1, cp, ri, NULL, &S));
  counts c = {0, 0};
  const double p[1] = {1}, z0[1] = {0};
  csub_path_problem pb = {
      .n = 1, .force = force, .tangent = tangent, .pattern = S, .load = p, .user = &c};
  csub_path_options o = {.step0 = 0.1, .ds_min = ds_min, .max_points = 10000};
  csub_path *P = NULL;
  CHECK_OK(csub_path_create(ctx, &pb, &o, &P));
  CHECK_OK(csub_path_start(P, z0, 0.0));
  csub_path_result r;
  memset(&r, 0, sizeof r);
  /* a step that cannot be completed is a stop, not an error of the driving function */
  CHECK_OK(csub_path_run(P, &r));
  double z[1], lam;
  CHECK_OK(csub_path_get_state(P, z, &lam));
  const char *msg = csub_context_last_error(ctx);
  CHECK(r.stop == CSUB_PATH_STEP_FAILED);
  CHECK(c.nan_force > 0);    /* the residual was NaN ... */
  CHECK(r.failed_steps > 0); /* ... and the steps were cut, not the run aborted */
  CHECK(strstr(msg, "step below ds_min") != NULL && strstr(msg, "at lambda = 1.99") != NULL);
  /* the state kept is an equilibrium (λ = f(z)) below the end point */
  CHECK(z[0] < 1 && lam < 2);
  CHECK_CLOSE(lam, z[0] + 1 - sqrt(1 - z[0] * z[0]), 1e-9, 1e-12);
  /* arc-length distance (ψ = 1: the first tangent is (1, 1)/√2) to the end of the path */
  *dist = hypot(1 - z[0], 2 - lam);
  printf("test_path_nan: ds_min = %.0e: stop at z = %.12f, lambda = %.12f, distance to the "
         "end %.3e, %ld steps cut, %ld NaN residuals of %ld\n  message: %s\n",
         ds_min, z[0], lam, *dist, r.failed_steps, c.nan_force, c.calls, msg);
  csub_path_free(&P);
  csub_sparse_free(&S);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, 0);
  double d3, d6;
  run(ctx, 1e-3, &d3);
  run(ctx, 1e-6, &d6);
  /* the run gives up only once a step below ds_min fails: the last point lies within a
   * few ds_min of the end (the step doubles after each easy success) */
  CHECK(d3 < 4e-3);
  CHECK(d6 < 4e-6);
  csub_context_free(&ctx);
  return csub_test_summary("test_path_nan");
}
