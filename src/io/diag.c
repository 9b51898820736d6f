/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Formats the parser's located error messages and finds did-you-mean suggestions. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "io/diag.h"

int csub_model_location_format(const csub_model_location *loc, char *buf, size_t size)
{
  if (loc == NULL || loc->file == NULL) return snprintf(buf, size, "(unknown location)");
  return snprintf(buf, size, "%s:%d:%d", loc->file, loc->line, loc->col);
}

static int vreport(csub_context *ctx, int status, const csub_model_location *loc, const char *field,
                   const char *fmt, va_list ap)
{
  char where[1200], msg[900];
  csub_model_location_format(loc, where, sizeof where);
  vsnprintf(msg, sizeof msg, fmt, ap);
  if (field && field[0]) return CSUB_ERROR(ctx, status, "%s: %s: %s", where, field, msg);
  return CSUB_ERROR(ctx, status, "%s: %s", where, msg);
}

int csub_model_report(csub_context *ctx, int status, const csub_model_location *loc,
                      const char *field, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  int st = vreport(ctx, status, loc, field, fmt, ap);
  va_end(ap);
  return st;
}

int io_fail(csub_context *ctx, const csub_model_location *loc, const char *field, const char *fmt,
            ...)
{
  va_list ap;
  va_start(ap, fmt);
  int st = vreport(ctx, CSUB_EINPUT, loc, field, fmt, ap);
  va_end(ap);
  return st;
}

int io_edit_distance(const char *a, const char *b)
{
  enum { MAXL = 64 };
  size_t la = strlen(a), lb = strlen(b);
  if (la > MAXL) la = MAXL;
  if (lb > MAXL) lb = MAXL;
  int prev[MAXL + 1], cur[MAXL + 1];
  for (size_t j = 0; j <= lb; j++) prev[j] = (int)j;
  for (size_t i = 1; i <= la; i++) {
    cur[0] = (int)i;
    for (size_t j = 1; j <= lb; j++) {
      int sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
      int del = prev[j] + 1, ins = cur[j - 1] + 1;
      cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
    }
    memcpy(prev, cur, (lb + 1) * sizeof *prev);
  }
  return prev[lb];
}

const char *io_did_you_mean(const char *word, const char *const *cand, int n)
{
  int best = 1 << 30;
  const char *pick = NULL;
  for (int i = 0; i < n; i++) {
    int d = io_edit_distance(word, cand[i]);
    if (d < best) {
      best = d;
      pick = cand[i];
    }
  }
  int len = (int)strlen(word);
  int limit = len / 3 > 2 ? len / 3 : 2;
  return best <= limit ? pick : NULL;
}

void io_suggestion(char *buf, size_t size, const char *word, const char *const *cand, int n)
{
  const char *s = io_did_you_mean(word, cand, n);
  if (s)
    snprintf(buf, size, " (did you mean '%s'?)", s);
  else if (size)
    buf[0] = '\0';
}
