/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Status messages and the single error-reporting function. */
#include <stdio.h>
#include <string.h>

#include "core/context_impl.h"

const char *csub_strerror(int status)
{
  switch (status) {
#define CSUB_STATUS_CASE(name, value, text)                                                        \
  case value:                                                                                      \
    return text;
    CSUB_STATUS_LIST(CSUB_STATUS_CASE)
#undef CSUB_STATUS_CASE
  default:
    return "unknown status";
  }
}

int csub_error_report(csub_context *ctx, int status, const char *file, int line, const char *func,
                      const char *fmt, ...)
{
  if (ctx == NULL) return status;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(ctx->message, sizeof ctx->message, fmt, ap);
  va_end(ap);
  ctx->status = status;
  if (ctx->handler) ctx->handler(status, file, line, func, ctx->message, ctx->handler_data);
  return status;
}
