/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV tables (partial file until closed, quoting) and the JSON builder. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/output.h"
#include "testlib.h"

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  static char buf[8192];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  fclose(f);
  return buf;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  const char *dir = "build-test-output/a/b";
  CHECK_OK(csub_mkdir_p(ctx, dir));
  CHECK_OK(csub_mkdir_p(ctx, dir)); /* idempotent */

  const char *names[] = {"time_s", "tip_m", "kind"};
  csub_table *t = NULL;
  CHECK_OK(csub_table_open(ctx, "build-test-output/a/b/h.csv", 3, names, &t));
  CHECK(exists("build-test-output/a/b/h.csv.partial"));
  CHECK(csub_table_put_real(t, 0.5) == CSUB_OK);
  CHECK(csub_table_put_real(t, -1.25e-3) == CSUB_OK);
  CHECK(csub_table_put_text(t, "bend, \"y\"") == CSUB_OK);
  CHECK_OK(csub_table_end_row(t));
  CHECK(csub_table_put_real(t, 1.0) == CSUB_OK);
  CHECK(csub_table_end_row(t) == CSUB_EINVAL); /* incomplete row refused */
  CHECK(csub_table_put_int(t, 7) == CSUB_OK);
  CHECK(csub_table_put_text(t, "axial") == CSUB_OK);
  CHECK(csub_table_put_text(t, "x") == CSUB_EINVAL); /* too many cells */
  CHECK_OK(csub_table_end_row(t));
  CHECK(csub_table_rows(t) == 2);
  CHECK(!exists("build-test-output/a/b/h.csv")); /* not complete yet */
  CHECK_OK(csub_table_close(&t, 1));
  CHECK(t == NULL);
  CHECK(!exists("build-test-output/a/b/h.csv.partial"));
  char *s = slurp("build-test-output/a/b/h.csv");
  CHECK(s && strcmp(s, "time_s,tip_m,kind\n0.5,-0.00125,\"bend, \"\"y\"\"\"\n1,7,axial\n") == 0);

  /* a failed run keeps its rows in the .partial file only */
  CHECK_OK(csub_table_open(ctx, "build-test-output/a/b/f.csv", 1, names, &t));
  csub_real v = 3;
  CHECK_OK(csub_table_row(t, &v));
  CHECK_OK(csub_table_close(&t, 0));
  CHECK(!exists("build-test-output/a/b/f.csv"));
  s = slurp("build-test-output/a/b/f.csv.partial");
  CHECK(s && strcmp(s, "time_s\n3\n") == 0);
  CHECK(csub_table_open(ctx, "no-such-dir/x/y.csv", 1, names, &t) == CSUB_EIO);
  CHECK(t == NULL && strstr(csub_context_last_error(ctx), "no-such-dir/x/y.csv") != NULL);

  csub_json *j = NULL;
  CHECK_OK(csub_json_create(&j));
  CHECK_OK(csub_json_string(j, "model", "tu\"be"));
  csub_real f[3] = {1.5, 2, 0.0 / 0.0};
  CHECK_OK(csub_json_real_array(j, "frequencies_hz", 3, f));
  CHECK_OK(csub_json_bool(j, "stable", 1));
  CHECK_OK(csub_json_begin_array(j, "limit_points"));
  CHECK_OK(csub_json_begin_object(j, NULL));
  CHECK_OK(csub_json_real(j, "load_N", -12.5));
  CHECK_OK(csub_json_end_object(j));
  CHECK_OK(csub_json_end_array(j));
  CHECK(csub_json_end_array(j) == CSUB_EINVAL);
  CHECK_OK(csub_json_write(ctx, j, "build-test-output/s.json"));
  s = slurp("build-test-output/s.json");
  const char *want =
      "{\n  \"model\": \"tu\\\"be\",\n  \"frequencies_hz\": [1.5, 2, null],\n"
      "  \"stable\": true,\n  \"limit_points\": [\n    {\n      \"load_N\": -12.5\n    }\n  ]\n}\n";
  CHECK(s && strcmp(s, want) == 0);
  if (s && strcmp(s, want) != 0) fprintf(stderr, "got:\n%s", s);
  csub_json_free(&j);
  CHECK(j == NULL);
  csub_context_free(&ctx);
  return csub_test_summary("test_output");
}
