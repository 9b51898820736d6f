/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Atomic file writes: temporary file in the target's folder, then rename(). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/output.h"

static void release(csub_atomic_file *af)
{
  free(af->path);
  free(af->tmp);
  af->path = af->tmp = NULL;
  af->f = NULL;
}

int csub_atomic_file_open(csub_context *ctx, const char *path, csub_atomic_file *af)
{
  af->f = NULL;
  af->path = af->tmp = NULL;
  if (!csub_context_output(ctx)) { /* an SPMD rank > 0: rank 0 writes this file */
    af->f = fopen("/dev/null", "wb");
    return af->f ? CSUB_OK : CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot open /dev/null", path);
  }
  size_t n = strlen(path);
  af->path = malloc(n + 1);
  af->tmp = malloc(n + 32);
  if (af->path == NULL || af->tmp == NULL) {
    release(af);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory", path);
  }
  memcpy(af->path, path, n + 1);
  /* The pid keeps two processes writing the same output from clobbering each other's temp. */
  snprintf(af->tmp, n + 32, "%s.%ld.tmp", path, (long)getpid());
  af->f = fopen(af->tmp, "wb");
  if (af->f == NULL) {
    int err = errno;
    release(af);
    return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot create (%s)", path, strerror(err));
  }
  return CSUB_OK;
}

int csub_atomic_file_commit(csub_context *ctx, csub_atomic_file *af)
{
  int bad = ferror(af->f);
  int err = bad ? EIO : 0;
  if (fclose(af->f) != 0 && !bad) {
    bad = 1;
    err = errno;
  }
  af->f = NULL;
  if (af->tmp == NULL) return CSUB_OK; /* output off (csub_context_set_output) */
  if (!bad && rename(af->tmp, af->path) != 0) {
    bad = 1;
    err = errno;
  }
  if (bad) {
    remove(af->tmp);
    int status = CSUB_ERROR(ctx, CSUB_EIO, "%s: write failed (%s)", af->path, strerror(err));
    release(af);
    return status;
  }
  release(af);
  return CSUB_OK;
}

void csub_atomic_file_abort(csub_atomic_file *af)
{
  if (af->f) fclose(af->f);
  if (af->tmp) remove(af->tmp);
  release(af);
}
