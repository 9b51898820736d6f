/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small JSON builder for summary.json (objects, arrays, numbers, strings). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"

enum { JSON_MAX_DEPTH = 32 };

struct csub_json {
  char *text;
  size_t len, cap;
  int depth;
  int count[JSON_MAX_DEPTH];  /* members written at each nesting level */
  char close[JSON_MAX_DEPTH]; /* '}' or ']' */
  int failed;
};

static void append(csub_json *j, const char *s, size_t n)
{
  if (j->failed) return;
  if (j->len + n + 1 > j->cap) {
    size_t cap = j->cap ? j->cap : 256;
    while (j->len + n + 1 > cap) cap *= 2;
    char *p = realloc(j->text, cap);
    if (p == NULL) {
      j->failed = 1;
      return;
    }
    j->text = p;
    j->cap = cap;
  }
  memcpy(j->text + j->len, s, n);
  j->len += n;
  j->text[j->len] = '\0';
}

static void appendf(csub_json *j, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void appendf(csub_json *j, const char *fmt, ...)
{
  char buf[64];
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  append(j, buf, (size_t)n < sizeof buf ? (size_t)n : sizeof buf - 1);
}

static void append_string(csub_json *j, const char *s)
{
  append(j, "\"", 1);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\') {
      char e[2] = {'\\', (char)*p};
      append(j, e, 2);
    } else if (*p == '\n')
      append(j, "\\n", 2);
    else if (*p < 0x20)
      appendf(j, "\\u%04x", *p);
    else
      append(j, (const char *)p, 1);
  }
  append(j, "\"", 1);
}

static void append_real(csub_json *j, csub_real v)
{
  if (isfinite(v))
    appendf(j, "%.12g", v);
  else
    append(j, "null", 4);
}

/* Separator, indentation and the key of the next member. */
static void member(csub_json *j, const char *key)
{
  if (j->count[j->depth]++) append(j, ",", 1);
  append(j, "\n", 1);
  for (int i = 0; i <= j->depth; i++) append(j, "  ", 2);
  if (key) {
    append_string(j, key);
    append(j, ": ", 2);
  }
}

int csub_json_create(csub_json **out)
{
  csub_json *j = calloc(1, sizeof *j);
  if (j == NULL) return CSUB_ENOMEM;
  append(j, "{", 1);
  if (j->failed) {
    free(j);
    return CSUB_ENOMEM;
  }
  j->close[0] = '}';
  *out = j;
  return CSUB_OK;
}

void csub_json_free(csub_json **json)
{
  if (json == NULL || *json == NULL) return;
  free((*json)->text);
  free(*json);
  *json = NULL;
}

#define JSON_RESULT(j) ((j)->failed ? CSUB_ENOMEM : CSUB_OK)

int csub_json_real(csub_json *j, const char *key, csub_real value)
{
  member(j, key);
  append_real(j, value);
  return JSON_RESULT(j);
}

int csub_json_int(csub_json *j, const char *key, long long value)
{
  member(j, key);
  appendf(j, "%lld", value);
  return JSON_RESULT(j);
}

int csub_json_bool(csub_json *j, const char *key, int value)
{
  member(j, key);
  append(j, value ? "true" : "false", value ? 4 : 5);
  return JSON_RESULT(j);
}

int csub_json_string(csub_json *j, const char *key, const char *value)
{
  member(j, key);
  append_string(j, value);
  return JSON_RESULT(j);
}

int csub_json_real_array(csub_json *j, const char *key, int n, const csub_real *values)
{
  member(j, key);
  append(j, "[", 1);
  for (int i = 0; i < n; i++) {
    if (i) append(j, ", ", 2);
    append_real(j, values[i]);
  }
  append(j, "]", 1);
  return JSON_RESULT(j);
}

static int open_nested(csub_json *j, const char *key, char open, char close)
{
  if (j->depth + 1 >= JSON_MAX_DEPTH) return CSUB_EINVAL;
  member(j, key);
  append(j, &open, 1);
  j->depth++;
  j->count[j->depth] = 0;
  j->close[j->depth] = close;
  return JSON_RESULT(j);
}

static int close_nested(csub_json *j, char close)
{
  if (j->depth == 0 || j->close[j->depth] != close) return CSUB_EINVAL;
  int had_members = j->count[j->depth] > 0;
  j->depth--;
  if (had_members) {
    append(j, "\n", 1);
    for (int i = 0; i <= j->depth; i++) append(j, "  ", 2);
  }
  append(j, &close, 1);
  return JSON_RESULT(j);
}

int csub_json_begin_object(csub_json *j, const char *key) { return open_nested(j, key, '{', '}'); }
int csub_json_end_object(csub_json *j) { return close_nested(j, '}'); }
int csub_json_begin_array(csub_json *j, const char *key) { return open_nested(j, key, '[', ']'); }
int csub_json_end_array(csub_json *j) { return close_nested(j, ']'); }

const char *csub_json_text(const csub_json *j) { return j->text; }

int csub_json_write(csub_context *ctx, const csub_json *j, const char *path)
{
  if (j->failed) return CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory building JSON", path);
  if (j->depth != 0) return CSUB_ERROR(ctx, CSUB_EINVAL, "%s: unclosed JSON object or array", path);
  size_t n = j->len;
  char *doc = malloc(n + 4);
  if (doc == NULL) return CSUB_ENOMEM;
  memcpy(doc, j->text, n);
  memcpy(doc + n, "\n}\n", 3);
  int rc = csub_write_file_atomic(ctx, path, doc, n + 3);
  free(doc);
  return rc;
}
