/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal test harness: checks count failures, main returns non-zero on any. */
#ifndef CSUB_TESTLIB_H
#define CSUB_TESTLIB_H
#include <math.h>
#include <stddef.h>
#include <stdio.h>

extern int csub_test_failures;
extern int csub_test_checks;

/** Record one check; prints file:line and the expression on failure. */
int csub_test_check(int ok, const char *file, int line, const char *what);
/** |got - want| <= tol_abs + tol_rel*|want|; prints both values on failure. */
int csub_test_close(double got, double want, double tol_rel, double tol_abs, const char *file,
                    int line, const char *what);
/** Print a summary and return the process exit code (0 if all passed). */
int csub_test_summary(const char *name);
/** Make a fresh folder $TMPDIR/csub_<stem>_XXXXXX (/tmp without TMPDIR) into buf (size ≥ 512);
 *  0 on success, -1 if it cannot be made. */
int csub_test_tmpdir(char *buf, size_t size, const char *stem);
/** Remove a test's folder and everything below it (kept if CSUB_TEST_KEEP is set), so that
 *  repeated runs leave nothing behind whatever files the study wrote. */
void csub_test_rmtree(const char *dir);

#define CHECK(expr) csub_test_check(!!(expr), __FILE__, __LINE__, #expr)
#define CHECK_CLOSE(got, want, rel, abs_)                                                          \
  csub_test_close((got), (want), (rel), (abs_), __FILE__, __LINE__, #got)
#define CHECK_OK(expr) csub_test_check((expr) == 0, __FILE__, __LINE__, #expr " == CSUB_OK")
#endif
