/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Context, status messages and error reporting. */
#include <string.h>

#include "corosub/core.h"
#include "testlib.h"

static int handler_calls = 0;
static void count_handler(int status, const char *file, int line, const char *func,
                          const char *message, void *data)
{
  (void)file; (void)line; (void)func; (void)message;
  *(int *)data = status;
  handler_calls++;
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  CHECK(ctx != NULL);
  CHECK(strcmp(csub_strerror(CSUB_OK), "success") == 0);
  CHECK(strcmp(csub_strerror(CSUB_ENOMEM), "out of memory") == 0);
  CHECK(strcmp(csub_strerror(-12345), "unknown status") == 0);
  CHECK(csub_context_last_status(ctx) == CSUB_OK);
  CHECK(strcmp(csub_context_last_error(ctx), "") == 0);

  int seen = 0;
  csub_context_set_error_handler(ctx, count_handler, &seen);
  int rc = CSUB_ERROR(ctx, CSUB_EINPUT, "thickness %g must be positive", -1.0);
  CHECK(rc == CSUB_EINPUT);
  CHECK(seen == CSUB_EINPUT && handler_calls == 1);
  CHECK(strcmp(csub_context_last_error(ctx), "thickness -1 must be positive") == 0);
  CHECK(csub_context_last_status(ctx) == CSUB_EINPUT);
  csub_context_clear_error(ctx);
  CHECK(csub_context_last_status(ctx) == CSUB_OK);
  CHECK(CSUB_ERROR(NULL, CSUB_ECONV, "no ctx") == CSUB_ECONV);

  csub_context_free(&ctx);
  CHECK(ctx == NULL);
  csub_context_free(&ctx); /* accepts NULL */
  return csub_test_summary("test_core");
}
