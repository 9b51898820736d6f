/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the ${...} expression evaluator of the model parser (expr_eval). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io/expr.h"

/* Three names are known: a = 2, b = -0.5 and s, a string parameter; "late"
 * is defined later in the file. Everything else is undefined. */
static int lookup(void *user, const char *name, size_t len, double *value)
{
  (void)user;
  if (len == 1 && name[0] == 'a') {
    *value = 2;
    return EXPR_FOUND;
  }
  if (len == 1 && name[0] == 'b') {
    *value = -0.5;
    return EXPR_FOUND;
  }
  if (len == 1 && name[0] == 's') return EXPR_NOT_NUMBER;
  if (len == 4 && memcmp(name, "late", 4) == 0) return EXPR_DEFINED_LATER;
  return EXPR_UNDEFINED;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  /* exactly `size` bytes, not NUL-terminated, so over-reads are caught by ASan */
  char *s = malloc(size ? size : 1);
  if (s == NULL) return 0;
  if (size) memcpy(s, data, size);
  double out = 0;
  size_t err_pos = (size_t)-1;
  char err[256];
  err[0] = '\0';
  int rc = expr_eval(s, size, lookup, NULL, &out, &err_pos, err, sizeof err);
  if (rc != 0) {
    /* an error names a position inside (or just past) the text and says why */
    if (err_pos > size || err[0] == '\0' || memchr(err, '\0', sizeof err) == NULL) abort();
  }
  free(s);
  return 0;
}
