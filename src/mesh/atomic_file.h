/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: files written to a temporary name and renamed into place when complete. */
#ifndef CSUB_MESH_ATOMIC_FILE_H
#define CSUB_MESH_ATOMIC_FILE_H
#include <stdio.h>

#include "corosub/core.h"

typedef struct csub_atomic_file {
  FILE *f;    /* write here */
  char *path; /* final name */
  char *tmp;  /* "<path>.<pid>.tmp", in the same folder so rename() is atomic */
} csub_atomic_file;

/** Open "<path>.<pid>.tmp" for writing. CSUB_EIO (message names the file) or CSUB_ENOMEM. */
int csub_atomic_file_open(csub_context *ctx, const char *path, csub_atomic_file *af);
/** Close and rename onto path; on any write error remove the temporary (CSUB_EIO). */
int csub_atomic_file_commit(csub_context *ctx, csub_atomic_file *af);
/** Close and remove the temporary file, leaving path untouched. */
void csub_atomic_file_abort(csub_atomic_file *af);
#endif
