/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The context object: replaces global state (error handler, verbosity). */
#include <stdlib.h>

#include "core/context_impl.h"

int csub_context_create(csub_context **ctx)
{
  if (ctx == NULL) return CSUB_EINVAL;
  *ctx = calloc(1, sizeof **ctx);
  if (*ctx == NULL) return CSUB_ENOMEM;
  (*ctx)->verbosity = 1;
  (*ctx)->comm = CSUB_COMM_SELF;
  return CSUB_OK;
}

void csub_context_free(csub_context **ctx)
{
  if (ctx == NULL || *ctx == NULL) return;
  free(*ctx);
  *ctx = NULL;
}

void csub_context_set_error_handler(csub_context *ctx, csub_error_handler handler, void *user_data)
{
  ctx->handler = handler;
  ctx->handler_data = user_data;
}

const char *csub_context_last_error(const csub_context *ctx) { return ctx->message; }
int csub_context_last_status(const csub_context *ctx) { return ctx->status; }

void csub_context_clear_error(csub_context *ctx)
{
  ctx->status = CSUB_OK;
  ctx->message[0] = '\0';
}

void csub_context_set_verbosity(csub_context *ctx, int level) { ctx->verbosity = level; }
int csub_context_verbosity(const csub_context *ctx) { return ctx->verbosity; }

void csub_context_set_comm(csub_context *ctx, int fortran_comm)
{
  if (ctx) ctx->comm = fortran_comm;
}
int csub_context_comm(const csub_context *ctx) { return ctx ? ctx->comm : CSUB_COMM_SELF; }

void csub_context_set_output(csub_context *ctx, int on)
{
  if (ctx) ctx->no_output = !on;
}
int csub_context_output(const csub_context *ctx) { return ctx ? !ctx->no_output : 1; }
