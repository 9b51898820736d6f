/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Context, status messages, error reporting and the log handler. */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "corosub/core.h"
#include "testlib.h"

static int handler_calls = 0;
static void count_handler(int status, const char *file, int line, const char *func,
                          const char *message, void *data)
{
  (void)file;
  (void)line;
  (void)func;
  (void)message;
  *(int *)data = status;
  handler_calls++;
}

static char logged[64];
static int logged_level = -1, log_calls = 0;
static void log_handler(int level, const char *line, void *data)
{
  (void)data;
  snprintf(logged, sizeof logged, "%s", line);
  logged_level = level;
  log_calls++;
}

/* Lines go to the handler, filtered by verbosity; a forked child logs to stderr. */
static void test_log_handler(csub_context *ctx)
{
  csub_context_set_log_handler(ctx, log_handler, NULL);
  csub_log(ctx, 1, "run: t = %g, steps = %d", 0.5, 12);
  CHECK(log_calls == 1 && logged_level == 1 && strcmp(logged, "run: t = 0.5, steps = 12") == 0);
  csub_log(ctx, 2, "debug: hidden");
  CHECK(log_calls == 1); /* verbosity 1 */
  csub_context_set_verbosity(ctx, 2);
  csub_log(ctx, 2, "debug: shown");
  CHECK(log_calls == 2 && logged_level == 2 && strcmp(logged, "debug: shown") == 0);
  pid_t pid = fork();
  if (pid == 0) {
    csub_log(ctx, 1, "child: line = on stderr");
    _exit(log_calls == 2 ? 0 : 1);
  }
  int st = -1;
  CHECK(pid > 0 && waitpid(pid, &st, 0) == pid && WIFEXITED(st) && WEXITSTATUS(st) == 0);
  csub_context_set_log_handler(ctx, NULL, NULL);
  csub_log(ctx, 1, "core: handler = none");
  CHECK(log_calls == 2);
  csub_context_set_verbosity(ctx, 1);
}

/* The two timers: a busy loop of ≥ 20 ms wall on one thread costs CPU time, at most
 * its wall time (one thread) plus the clocks' resolution; a sleep costs none. */
static void test_timers(void)
{
  double w0 = csub_wall_seconds(), c0 = csub_cpu_seconds();
  volatile double x = 0;
  while (csub_wall_seconds() - w0 < 0.02) x += 1e-9;
  double w = csub_wall_seconds() - w0, c = csub_cpu_seconds() - c0;
  CHECK(w >= 0.02 && c > 0 && c <= w + 1e-3);
  c0 = csub_cpu_seconds();
  struct timespec nap = {0, 20000000};
  nanosleep(&nap, NULL);
  CHECK(csub_cpu_seconds() - c0 < 0.01);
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

  test_log_handler(ctx);
  test_timers();

  csub_context_free(&ctx);
  CHECK(ctx == NULL);
  csub_context_free(&ctx); /* accepts NULL */
  return csub_test_summary("test_core");
}
