/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Directory creation and atomic whole-file writes (temporary file + rename). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "corosub/output.h"

int csub_mkdir_p(csub_context *ctx, const char *path)
{
  char buf[4096];
  if (!csub_context_output(ctx)) return CSUB_OK; /* an SPMD rank > 0: rank 0 creates it */
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "directory path too long or empty");
  memcpy(buf, path, n + 1);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot create directory: %s", buf, strerror(errno));
    *p = '/';
  }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot create directory: %s", buf, strerror(errno));
  return CSUB_OK;
}

int csub_write_file_atomic(csub_context *ctx, const char *path, const char *data, size_t size)
{
  csub_atomic_file af;
  int rc = csub_atomic_file_open(ctx, path, &af);
  if (rc) return rc;
  int ok = fwrite(data, 1, size, af.f) == size;
  ok = (fflush(af.f) == 0) && ok;
  ok = (fsync(fileno(af.f)) == 0 || errno == EINVAL) && ok; /* on disk before the rename */
  if (!ok) {
    int err = errno;
    csub_atomic_file_abort(&af);
    return CSUB_ERROR(ctx, CSUB_EIO, "%s: write failed: %s", path, strerror(err));
  }
  return csub_atomic_file_commit(ctx, &af);
}
