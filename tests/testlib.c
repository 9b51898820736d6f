/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include "testlib.h"

#include <ftw.h>
#include <stdlib.h>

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

int csub_test_tmpdir(char *buf, size_t size, const char *stem)
{
  const char *base = getenv("TMPDIR");
  snprintf(buf, size, "%s/csub_%s_XXXXXX", base && *base ? base : "/tmp", stem);
  return mkdtemp(buf) ? 0 : -1;
}

static int rm_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb;
  (void)flag;
  (void)ftw;
  return remove(path);
}

void csub_test_rmtree(const char *dir)
{
  if (!getenv("CSUB_TEST_KEEP")) nftw(dir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
}
