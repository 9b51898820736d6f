/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "testlib.h"

int csub_test_failures = 0;
int csub_test_checks = 0;

int csub_test_check(int ok, const char *file, int line, const char *what)
{
  csub_test_checks++;
  if (!ok) {
    csub_test_failures++;
    fprintf(stderr, "%s:%d: check failed: %s\n", file, line, what);
  }
  return ok;
}

int csub_test_close(double got, double want, double tol_rel, double tol_abs, const char *file,
                    int line, const char *what)
{
  double err = fabs(got - want);
  int ok = isfinite(got) && err <= tol_abs + tol_rel * fabs(want);
  csub_test_checks++;
  if (!ok) {
    csub_test_failures++;
    fprintf(stderr, "%s:%d: %s = %.12g, expected %.12g (error %.3g, tol rel %.3g abs %.3g)\n", file,
            line, what, got, want, err, tol_rel, tol_abs);
  }
  return ok;
}

int csub_test_summary(const char *name)
{
  fprintf(stderr, "%s: checks = %d, failures = %d\n", name, csub_test_checks, csub_test_failures);
  return csub_test_failures == 0 && csub_test_checks > 0 ? 0 : 1;
}
