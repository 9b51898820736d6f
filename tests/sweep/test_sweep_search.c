/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep engine on analytic indicators with known thresholds: bracketing, expansion,
 * k-section to the tolerance, failed points skipped, worker crashes, serial = parallel. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/study.h"
#include "sweep_tmp.h"
#include "testlib.h"

/* Indicator g(p) = p / p*: unstable from p* on, linear across the threshold, so the
 * engine's interpolated critical value must equal p* up to round-off. Values in
 * (fail_lo, fail_hi) "do not converge"; value crash_at kills the worker. */
typedef struct analytic {
  double p_star, fail_lo, fail_hi, crash_at;
  int calls;
} analytic;

static int eval_analytic(void *user, csub_real v, const char *dir, csub_sweep_point *out)
{
  analytic *a = user;
  (void)dir;
  a->calls++;
  if (v == a->crash_at) raise(SIGKILL); /* a worker dying must not kill the sweep */
  if (v > a->fail_lo && v < a->fail_hi) {
    out->verdict = CSUB_SWEEP_FAILED;
    snprintf(out->message, sizeof out->message, "IDA_CONV_FAIL (analytic stand-in)");
    return CSUB_OK;
  }
  double g = v / a->p_star;
  out->indicator = g;
  out->verdict = g >= 1 ? CSUB_SWEEP_UNSTABLE : CSUB_SWEEP_STABLE;
  out->tip_max_m = 0.1 * fmin(g, 1);
  out->t_instability_s = g >= 1 ? 3 * (2 - g) : NAN;
  out->steps = (long)(1000 * v);
  return CSUB_OK;
}

static csub_sweep_options opts(double lo, double hi, double tol, int workers)
{
  csub_sweep_options o;
  memset(&o, 0, sizeof o);
  o.lo = lo;
  o.hi = hi;
  o.tol = tol;
  o.workers = workers;
  return o;
}

static void run(csub_context *ctx, analytic *a, csub_sweep_options o, csub_sweep_result *r,
                char **csv)
{
  char dir[512], path[600];
  CHECK(csub_test_tmpdir(dir, sizeof dir, "sweep_search") == 0);
  CHECK_OK(csub_sweep_search(ctx, &o, eval_analytic, a, dir, r));
  snprintf(path, sizeof path, "%s/sweep.csv", dir);
  char *text = sweep_tmp_read(path);
  CHECK(text != NULL);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  char *js = sweep_tmp_read(path);
  CHECK(js && strstr(js, "\"critical_value\"") && strstr(js, "\"bracket_lo\"") &&
        strstr(js, "\"bracket_hi\"") && strstr(js, "\"criterion\": \"tip\"") &&
        strstr(js, "\"tolerance\""));
  free(js);
  snprintf(path, sizeof path, "%s/points/0", dir);
  FILE *f = fopen(path, "r"); /* the folder of point 0 exists */
  CHECK(f != NULL);
  if (f) fclose(f);
  if (csv)
    *csv = text;
  else
    free(text);
  csub_test_rmtree(dir);
}

/* Threshold inside the initial bracket: converges to the tolerance, bracket holds p*. */
static void test_inside(csub_context *ctx)
{
  analytic a = {.p_star = 1.2345, .fail_lo = 9, .fail_hi = 9, .crash_at = -1};
  csub_sweep_result r;
  run(ctx, &a, opts(1, 1.5, 1e-3, 1), &r, NULL);
  CHECK(r.bracketed);
  CHECK(strcmp(r.stop, "converged") == 0);
  CHECK(r.bracket_lo < a.p_star && a.p_star <= r.bracket_hi);
  CHECK(r.bracket_hi - r.bracket_lo <= 1e-3);
  CHECK_CLOSE(r.critical_value, a.p_star, 1e-12, 0);
  /* 4-section (3 points per round): width 0.5 → ≤ 1e-3 needs ⌈log4(500)⌉ = 5 rounds */
  CHECK(r.n_points == 2 + 3 * 5);
  CHECK(r.n_failed == 0);
}

/* Both ends stable: expand upwards (hi + w, hi + 2w, hi + 4w); both unstable: halve down. */
static void test_expand(csub_context *ctx)
{
  analytic up = {.p_star = 3.3, .fail_lo = 99, .fail_hi = 99, .crash_at = -1};
  csub_sweep_result r;
  run(ctx, &up, opts(1, 1.5, 0.01, 2), &r, NULL);
  CHECK(r.bracketed && r.bracket_lo < 3.3 && 3.3 <= r.bracket_hi);
  CHECK(r.bracket_hi - r.bracket_lo <= 0.01);
  CHECK_CLOSE(r.critical_value, 3.3, 1e-12, 0);
  analytic down = {.p_star = 0.3, .fail_lo = 99, .fail_hi = 99, .crash_at = -1};
  run(ctx, &down, opts(1, 1.5, 0.01, 2), &r, NULL);
  CHECK(r.bracketed && r.bracket_lo < 0.3 && 0.3 <= r.bracket_hi);
  CHECK_CLOSE(r.critical_value, 0.3, 1e-12, 0);
  /* never unstable within the expansions: reported, not invented */
  analytic never = {.p_star = 1e9, .fail_lo = 99, .fail_hi = 99, .crash_at = -1};
  run(ctx, &never, opts(1, 1.5, 0.01, 1), &r, NULL);
  CHECK(!r.bracketed && strcmp(r.stop, "not_bracketed") == 0);
  CHECK(isnan(r.critical_value) && isnan(r.bracket_hi));
}

/* Failed points are counted as failed, never as unstable, and do not bound the bracket. */
static void test_failed(csub_context *ctx)
{
  /* a band of failures just above the threshold */
  analytic a = {.p_star = 1.2345, .fail_lo = 1.24, .fail_hi = 1.30, .crash_at = -1};
  csub_sweep_result r;
  char *csv = NULL;
  run(ctx, &a, opts(1, 1.5, 1e-3, 2), &r, &csv);
  CHECK(r.n_failed > 0);
  CHECK(r.bracketed && r.bracket_lo < a.p_star && a.p_star <= r.bracket_hi);
  CHECK_CLOSE(r.critical_value, a.p_star, 1e-12, 0);
  CHECK(csv && strstr(csv, ",failed,"));
  free(csv);
  /* every point fails: no verdict at all */
  analytic all = {.p_star = 1.2, .fail_lo = -1e9, .fail_hi = 1e9, .crash_at = -1};
  run(ctx, &all, opts(1, 1.5, 1e-3, 1), &r, NULL);
  CHECK(!r.bracketed && r.n_failed == r.n_points && isnan(r.bracket_hi));
  /* a worker killed by a signal gives a failed point (point 2: first of round 1) */
  analytic crash = {.p_star = 1.2345, .fail_lo = 9, .fail_hi = 9, .crash_at = 1.125};
  run(ctx, &crash, opts(1, 1.5, 1e-2, 2), &r, &csv);
  CHECK(r.n_failed == 1);
  CHECK(r.bracketed && r.bracket_lo < a.p_star && a.p_star <= r.bracket_hi);
  CHECK(csv && strstr(csv, "\n2,1,1.125,failed,"));
  free(csv);
}

/* The same search with 1 (in-process), 2 and 3 workers writes the same sweep.csv. */
static void test_serial_parallel(csub_context *ctx)
{
  analytic a = {.p_star = 1.37, .fail_lo = 1.40, .fail_hi = 1.42, .crash_at = -1};
  char *csv[3] = {NULL, NULL, NULL};
  csub_sweep_result r[3];
  for (int w = 0; w < 3; w++) run(ctx, &a, opts(1, 1.5, 1e-4, w + 1), &r[w], &csv[w]);
  CHECK(csv[0] && csv[1] && csv[2]);
  if (csv[0] && csv[1] && csv[2]) {
    CHECK(strcmp(csv[0], csv[1]) == 0);
    CHECK(strcmp(csv[0], csv[2]) == 0);
  }
  CHECK(r[0].critical_value == r[1].critical_value && r[0].critical_value == r[2].critical_value);
  CHECK(r[0].n_points == r[2].n_points);
  for (int w = 0; w < 3; w++) free(csv[w]);
}

static void test_bad_options(csub_context *ctx)
{
  analytic a = {.p_star = 1.2, .fail_lo = 9, .fail_hi = 9, .crash_at = -1};
  csub_sweep_options o = opts(2, 1, 0.01, 1);
  CHECK(csub_sweep_search(ctx, &o, eval_analytic, &a, "/nonexistent", NULL) == CSUB_EINVAL);
  o = opts(1, 2, 0.01, 1);
  o.criterion = CSUB_SWEEP_TANGENT + 1; /* unknown */
  CHECK(csub_sweep_search(ctx, &o, eval_analytic, &a, "/nonexistent", NULL) == CSUB_EINVAL);
  CHECK(a.calls == 0);
  int c = -1;
  CHECK(csub_sweep_criterion_parse("energy", &c) == CSUB_OK && c == CSUB_SWEEP_ENERGY);
  CHECK(csub_sweep_criterion_parse("bogus", &c) == CSUB_EINPUT);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  test_inside(ctx);
  test_expand(ctx);
  test_failed(ctx);
  test_serial_parallel(ctx);
  test_bad_options(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_sweep_search");
}
