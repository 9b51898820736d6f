/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep tests' file reader (their folders: csub_test_tmpdir / csub_test_rmtree, testlib.h). */
#ifndef CSUB_TEST_SWEEP_TMP_H
#define CSUB_TEST_SWEEP_TMP_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Whole text of a file (malloc'ed, NULL if unreadable). */
static char *sweep_tmp_read(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
    free(s);
    s = NULL;
  }
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}
#endif
