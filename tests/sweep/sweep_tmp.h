/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Temporary result folders for the sweep tests: create under $TMPDIR, remove the whole tree. */
#ifndef CSUB_TEST_SWEEP_TMP_H
#define CSUB_TEST_SWEEP_TMP_H
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int sweep_tmp_rm_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb;
  (void)flag;
  (void)ftw;
  return remove(path);
}

/* Make a fresh folder named after `stem` into buf (size ≥ 512); 0 on success. */
static int sweep_tmp_make(char *buf, size_t size, const char *stem)
{
  const char *base = getenv("TMPDIR");
  snprintf(buf, size, "%s/csub_%s_XXXXXX", base && *base ? base : "/tmp", stem);
  return mkdtemp(buf) ? 0 : -1;
}

static void sweep_tmp_remove(const char *dir)
{
  if (!getenv("CSUB_TEST_KEEP")) nftw(dir, sweep_tmp_rm_one, 16, FTW_DEPTH | FTW_PHYS);
}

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
