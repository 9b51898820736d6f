/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fuzz helper: write one fuzz input to a per-process temporary file. */
#ifndef CSUB_FUZZ_FILE_H
#define CSUB_FUZZ_FILE_H
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The readers take a path, so each input is written to one temporary file,
 * created on the first call in $TMPDIR (or /tmp) with the given suffix and
 * rewritten for every input. Returns the path, or NULL if it cannot be written. */
static const char *fuzz_write_input(const uint8_t *data, size_t size, const char *suffix)
{
  static char path[512];
  if (path[0] == '\0') {
    const char *dir = getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/csub-fuzz-%ld%s", dir && dir[0] ? dir : "/tmp", (long)getpid(),
             suffix);
  }
  FILE *f = fopen(path, "wb");
  if (f == NULL) return NULL;
  size_t written = size ? fwrite(data, 1, size, f) : 0;
  if (fclose(f) != 0 || written != size) return NULL;
  return path;
}
#endif
