/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep journal and resume on an analytic indicator: points taken, not re-run; bad journals refused. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw (sweep_tmp.h) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../sweep/sweep_tmp.h"
#include "corosub/study.h"
#include "testlib.h"

/* g(p) = p / p*: unstable iff p ≥ p*, the critical value is p* exactly (the indicator is
 * linear, so the interpolation inside the final bracket is exact). A fatal return at call
 * number `die_at` stands for a sweep killed while that point ran. */
typedef struct analytic {
  double pstar;
  int calls, die_at;
} analytic;

static int eval(void *user, csub_real v, const char *dir, csub_sweep_point *out)
{
  (void)dir;
  analytic *a = user;
  if (++a->calls == a->die_at) return CSUB_EIO;
  out->indicator = v / a->pstar;
  out->verdict = v >= a->pstar ? CSUB_SWEEP_UNSTABLE : CSUB_SWEEP_STABLE;
  out->tip_max_m = 0.1 * v;
  out->t_instability_s = out->verdict == CSUB_SWEEP_UNSTABLE ? 1 / v : NAN;
  out->steps = (long)(1000 * v);
  if (fabs(v - 1.25) < 1e-12) { /* one failed point with a message to round-trip */
    out->verdict = CSUB_SWEEP_FAILED;
    out->indicator = NAN;
    snprintf(out->message, sizeof out->message, "no convergence\n\tat t = 1 s \\ (test)");
  }
  return CSUB_OK;
}

static csub_sweep_options opts(void)
{
  csub_sweep_options o;
  memset(&o, 0, sizeof o);
  snprintf(o.param, sizeof o.param, "p");
  o.lo = 1;
  o.hi = 1.5;
  o.tol = 1e-3;
  o.workers = 1;
  o.per_round = 3;
  snprintf(o.inputs, sizeof o.inputs, "analytic p* = 1.2345678");
  return o;
}

static char *file(const char *dir, const char *name)
{
  char path[600];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return sweep_tmp_read(path);
}

static int count_records(const char *text)
{
  int n = 0;
  for (const char *c = text; c && (c = strstr(c, "\np ")); c++) n++;
  return n;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  csub_context_set_verbosity(ctx, getenv("CSUB_TEST_VERBOSE") ? 1 : 0);
  char ref[512], dir[512], path[600];
  CHECK(csub_test_tmpdir(ref, sizeof ref, "resume_ref") == 0);
  CHECK(csub_test_tmpdir(dir, sizeof dir, "resume_int") == 0);

  /* uninterrupted */
  analytic a = {.pstar = 1.2345678, .die_at = -1};
  csub_sweep_options o = opts();
  csub_sweep_result r0, r1;
  CHECK_OK(csub_sweep_search(ctx, &o, eval, &a, ref, &r0));
  const int total = a.calls;
  CHECK(r0.bracketed && r0.bracket_lo < a.pstar && a.pstar <= r0.bracket_hi);
  CHECK_CLOSE(r0.critical_value, a.pstar, 1e-12, 0);
  char *csv0 = file(ref, "sweep.csv"), *js0 = file(ref, "summary.json");
  CHECK(csv0 && js0 && strstr(js0, "\"resumed_points\": 0"));

  /* "killed" during its 10th point: 9 points in the journal, no complete table */
  a.calls = 0;
  a.die_at = 10;
  CHECK(csub_sweep_search(ctx, &o, eval, &a, dir, NULL) == CSUB_EIO);
  char *jr = file(dir, "sweep.journal");
  CHECK(jr && count_records(jr) == 9);
  char *csv_done = file(dir, "sweep.csv");
  CHECK(csv_done == NULL);
  free(csv_done);
  /* a torn last record (the kill hit the write) is dropped on resume */
  snprintf(path, sizeof path, "%s/sweep.journal", dir);
  FILE *f = fopen(path, "ab");
  CHECK(f != NULL);
  if (f) {
    fputs("p 9 3 1.23", f);
    fclose(f);
  }

  /* resume with other options or other inputs: refused (a fresh sweep may change them) */
  csub_sweep_options bad = o;
  bad.tol = 2e-3;
  a.calls = 0;
  a.die_at = -1;
  CHECK_OK(csub_sweep_search(ctx, &bad, eval, &a, dir, NULL)); /* afresh: other options fine */
  CHECK(a.calls > 0);
  /* (a fresh sweep rewrote the journal: make the interrupted one again) */
  a.calls = 0;
  a.die_at = 10;
  CHECK(csub_sweep_search(ctx, &o, eval, &a, dir, NULL) == CSUB_EIO);
  bad.resume = 1;
  a.calls = 0;
  a.die_at = -1;
  CHECK(csub_sweep_search(ctx, &bad, eval, &a, dir, NULL) == CSUB_EINPUT);
  CHECK(strstr(csub_context_last_error(ctx), "sweep.journal:2: --resume: the sweep was run "
                                             "with other options") != NULL);
  bad = o;
  bad.resume = 1;
  snprintf(bad.inputs, sizeof bad.inputs, "analytic p* = 1.3");
  CHECK(csub_sweep_search(ctx, &bad, eval, &a, dir, NULL) == CSUB_EINPUT);
  CHECK(strstr(csub_context_last_error(ctx), "sweep.journal:3:") != NULL);
  CHECK(a.calls == 0);

  /* resume: the 9 recorded points are taken, the others evaluated; same files */
  o.resume = 1;
  CHECK_OK(csub_sweep_search(ctx, &o, eval, &a, dir, &r1));
  printf("test_sweep_resume: %d points, %d evaluated after the resume, critical value "
         "%.12g (p* = %.12g)\n",
         total, a.calls, r1.critical_value, a.pstar);
  CHECK(a.calls == total - 9);
  CHECK(r1.n_points == r0.n_points && r1.critical_value == r0.critical_value &&
        r1.bracket_lo == r0.bracket_lo && r1.bracket_hi == r0.bracket_hi);
  char *csv1 = file(dir, "sweep.csv"), *js1 = file(dir, "summary.json");
  CHECK(csv1 && csv0 && strcmp(csv0, csv1) == 0); /* every column: wall times are ours */
  CHECK(js1 && strstr(js1, "\"resumed_points\": 9"));
  if (js1 && getenv("CSUB_TEST_VERBOSE")) printf("%s\n", js1);
  CHECK(js1 && strstr(js1, "no convergence\\n\\u0009at t = 1 s \\\\ (test)")); /* message kept */
  free(jr);
  jr = file(dir, "sweep.journal");
  CHECK(jr && count_records(jr) == total && !strstr(jr, "p 9 3 1.23\n"));

  /* a journal whose points belong to another search: refused at the first mismatch */
  a.calls = 0;
  csub_sweep_options other = o;
  other.resume = 0;
  other.hi = 1.6;
  CHECK_OK(csub_sweep_search(ctx, &other, eval, &a, dir, NULL));
  snprintf(path, sizeof path, "%s/sweep.journal", dir);
  char *j2 = sweep_tmp_read(path), *jref = file(ref, "sweep.journal");
  f = fopen(path, "wb");
  if (f && j2 && jref) { /* the header of the first search, the points of the second */
    char *h = strstr(jref, "\np "), *p2 = strstr(j2, "\np ");
    if (h && p2) {
      fwrite(jref, 1, (size_t)(h + 1 - jref), f);
      fputs(p2 + 1, f);
    }
  }
  if (f) fclose(f);
  free(j2);
  free(jref);
  a.calls = 0;
  CHECK(csub_sweep_search(ctx, &o, eval, &a, dir, NULL) == CSUB_EINPUT);
  CHECK(strstr(csub_context_last_error(ctx), "belongs to another search") != NULL);
  CHECK(a.calls == 0);

  /* resume without a journal */
  char none[512];
  CHECK(csub_test_tmpdir(none, sizeof none, "resume_none") == 0);
  CHECK(csub_sweep_search(ctx, &o, eval, &a, none, NULL) == CSUB_EIO);
  CHECK(strstr(csub_context_last_error(ctx), "no sweep journal") != NULL);

  free(csv0);
  free(js0);
  free(csv1);
  free(js1);
  free(jr);
  csub_test_rmtree(ref);
  csub_test_rmtree(dir);
  csub_test_rmtree(none);
  csub_context_free(&ctx);
  return csub_test_summary("test_sweep_resume");
}
