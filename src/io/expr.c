/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Recursive-descent evaluator for ${...} expressions, with error positions. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/expr.h"

typedef struct eparser {
  const char *s;
  size_t len, pos;
  expr_lookup_fn lookup;
  void *user;
  int failed;
  size_t err_pos;
  char *err;
  size_t err_size;
  int depth;
} eparser;

static double efail(eparser *p, size_t at, const char *msg, const char *arg)
{
  if (!p->failed) {
    p->failed = 1;
    p->err_pos = at;
    snprintf(p->err, p->err_size, msg, arg);
  }
  return NAN;
}

static void skip_ws(eparser *p)
{
  while (p->pos < p->len && isspace((unsigned char)p->s[p->pos])) p->pos++;
}

static int peek(eparser *p)
{
  skip_ws(p);
  return p->pos < p->len ? (unsigned char)p->s[p->pos] : 0;
}

static double parse_sum(eparser *p);
static double parse_unary(eparser *p);

static double parse_number(eparser *p)
{
  size_t start = p->pos, i = p->pos;
  char buf[64];
  while (i < p->len && isdigit((unsigned char)p->s[i])) i++;
  if (i < p->len && p->s[i] == '.') {
    i++;
    while (i < p->len && isdigit((unsigned char)p->s[i])) i++;
  }
  if (i == start + 1 && p->s[start] == '.') return efail(p, start, "malformed number%s", "");
  if (i < p->len && (p->s[i] == 'e' || p->s[i] == 'E')) {
    size_t j = i + 1;
    if (j < p->len && (p->s[j] == '+' || p->s[j] == '-')) j++;
    if (j >= p->len || !isdigit((unsigned char)p->s[j]))
      return efail(p, i, "malformed exponent in number%s", "");
    while (j < p->len && isdigit((unsigned char)p->s[j])) j++;
    i = j;
  }
  if (i - start >= sizeof buf) return efail(p, start, "number too long%s", "");
  memcpy(buf, p->s + start, i - start);
  buf[i - start] = '\0';
  p->pos = i;
  return strtod(buf, NULL);
}

typedef double (*fn1)(double);
static const struct {
  const char *name;
  fn1 f;
} functions1[] = {{"sqrt", sqrt}, {"sin", sin}, {"cos", cos}, {"tan", tan},
                  {"exp", exp},   {"log", log}, {"abs", fabs}};

static double parse_call(eparser *p, const char *name, size_t nlen, size_t at)
{
  char fname[16];
  snprintf(fname, sizeof fname, "%.*s", (int)(nlen < 15 ? nlen : 15), name);
  p->pos++; /* '(' */
  double args[16];
  size_t arg_pos[16];
  int nargs = 0;
  if (peek(p) == ')') return efail(p, p->pos, "function '%s' needs an argument", fname);
  for (;;) {
    if (nargs == 16) return efail(p, p->pos, "too many arguments to '%s'", fname);
    arg_pos[nargs] = (skip_ws(p), p->pos);
    args[nargs++] = parse_sum(p);
    if (p->failed) return NAN;
    int c = peek(p);
    if (c == ',') {
      p->pos++;
      continue;
    }
    if (c == ')') {
      p->pos++;
      break;
    }
    return efail(p, p->pos, "expected ',' or ')' in the call of '%s'", fname);
  }
  if (strcmp(fname, "min") == 0 || strcmp(fname, "max") == 0) {
    if (nargs < 2) return efail(p, at, "'%s' needs at least two arguments", fname);
    double r = args[0];
    for (int i = 1; i < nargs; i++)
      r = fname[1] == 'i' ? (args[i] < r ? args[i] : r) : (args[i] > r ? args[i] : r);
    return r;
  }
  for (size_t k = 0; k < sizeof functions1 / sizeof functions1[0]; k++) {
    if (strcmp(fname, functions1[k].name) != 0 || strlen(functions1[k].name) != nlen) continue;
    if (nargs != 1) return efail(p, at, "'%s' takes exactly one argument", fname);
    if (functions1[k].f == sqrt && args[0] < 0)
      return efail(p, arg_pos[0], "square root of a negative number%s", "");
    if (functions1[k].f == log && args[0] <= 0)
      return efail(p, arg_pos[0], "logarithm of a number <= 0%s", "");
    return functions1[k].f(args[0]);
  }
  return efail(p, at,
               "unknown function '%s' (expected sqrt, sin, cos, tan, exp, log, abs, min, max)",
               fname);
}

static double parse_primary(eparser *p)
{
  int c = peek(p);
  size_t at = p->pos;
  if (c == 0)
    return efail(p, at, "unexpected end of expression (expected a number, name or '(')%s", "");
  if (c == '(') {
    p->pos++;
    if (++p->depth > 64) return efail(p, at, "expression nested too deeply%s", "");
    double v = parse_sum(p);
    p->depth--;
    if (p->failed) return NAN;
    if (peek(p) != ')') return efail(p, p->pos, "expected ')'%s", "");
    p->pos++;
    return v;
  }
  if (isdigit(c) || c == '.') return parse_number(p);
  if (isalpha(c) || c == '_') {
    size_t i = p->pos;
    while (i < p->len && (isalnum((unsigned char)p->s[i]) || p->s[i] == '_')) i++;
    const char *name = p->s + p->pos;
    size_t nlen = i - p->pos;
    p->pos = i;
    if (peek(p) == '(') return parse_call(p, name, nlen, at);
    if (nlen == 2 && memcmp(name, "pi", 2) == 0) return 3.14159265358979323846;
    char nbuf[80];
    snprintf(nbuf, sizeof nbuf, "%.*s", (int)(nlen < 79 ? nlen : 79), name);
    double v = NAN;
    int r = p->lookup ? p->lookup(p->user, name, nlen, &v) : EXPR_UNDEFINED;
    if (r == EXPR_FOUND) return v;
    if (r == EXPR_NOT_NUMBER)
      return efail(p, at, "parameter '%s' is a string (expected a number)", nbuf);
    if (r == EXPR_DEFINED_LATER)
      return efail(p, at,
                   "parameter '%s' is defined later (parameters may only refer to earlier ones)",
                   nbuf);
    return efail(p, at, "undefined parameter '%s'", nbuf);
  }
  char ch[2] = {(char)c, 0};
  return efail(p, at, "unexpected character '%s' (expected a number, name or '(')", ch);
}

/* power := primary ['^' unary]  (right-associative; exponent may be signed) */
static double parse_power(eparser *p)
{
  double base = parse_primary(p);
  if (p->failed) return NAN;
  if (peek(p) == '^') {
    p->pos++;
    double e = parse_unary(p);
    if (p->failed) return NAN;
    return pow(base, e);
  }
  return base;
}

static double parse_unary(eparser *p)
{
  int c = peek(p);
  if (c == '-' || c == '+') {
    p->pos++;
    if (++p->depth > 64) return efail(p, p->pos, "expression nested too deeply%s", "");
    double v = parse_unary(p);
    p->depth--;
    return c == '-' ? -v : v;
  }
  return parse_power(p);
}

static double parse_product(eparser *p)
{
  double v = parse_unary(p);
  while (!p->failed) {
    int c = peek(p);
    if (c != '*' && c != '/') break;
    size_t at = p->pos++;
    double r = parse_unary(p);
    if (p->failed) return NAN;
    if (c == '/' && r == 0) return efail(p, at, "division by zero%s", "");
    v = c == '*' ? v * r : v / r;
  }
  return v;
}

static double parse_sum(eparser *p)
{
  double v = parse_product(p);
  while (!p->failed) {
    int c = peek(p);
    if (c != '+' && c != '-') break;
    p->pos++;
    double r = parse_product(p);
    v = c == '+' ? v + r : v - r;
  }
  return v;
}

int expr_eval(const char *s, size_t len, expr_lookup_fn lookup, void *user, double *out,
              size_t *err_pos, char *err, size_t err_size)
{
  eparser p = {s, len, 0, lookup, user, 0, 0, err, err_size, 0};
  if (err_size) err[0] = '\0';
  double v = parse_sum(&p);
  if (!p.failed && peek(&p) != 0) {
    char ch[2] = {p.s[p.pos], 0};
    efail(&p, p.pos, "unexpected '%s' (expected an operator or the end of the expression)", ch);
  }
  if (!p.failed && !isfinite(v)) efail(&p, 0, "the value is not finite%s", "");
  if (p.failed) {
    if (err_pos) *err_pos = p.err_pos;
    return -1;
  }
  *out = v;
  return 0;
}
