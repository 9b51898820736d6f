/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Log lines: on stderr, or handed to the context's log handler (a front end's progress
 * hook) in the process that installed it. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <unistd.h>

#include "core/context_impl.h"

void csub_context_set_log_handler(csub_context *ctx, csub_log_handler handler, void *user_data)
{
  ctx->log_handler = handler;
  ctx->log_data = user_data;
  ctx->log_pid = (long)getpid();
}

void csub_log(const csub_context *ctx, int level, const char *fmt, ...)
{
  int verbosity = ctx ? ctx->verbosity : 1;
  if (verbosity < level) return;
  va_list ap;
  va_start(ap, fmt);
  /* a forked worker (sweep points) must not call back into its parent's front end: the
   * handler's state (an interpreter, a pipe) belongs to the process that installed it */
  if (ctx && ctx->log_handler && ctx->log_pid == (long)getpid()) {
    char line[1024];
    vsnprintf(line, sizeof line, fmt, ap);
    ctx->log_handler(level, line, ctx->log_data);
  } else {
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
  }
  va_end(ap);
}
