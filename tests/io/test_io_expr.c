/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Expression evaluator against hand-computed values and error positions; SHA-256 vectors. */
#include <math.h>
#include <string.h>

#include "io/expr.h"
#include "io/sha256.h"
#include "testlib.h"

static int lookup(void *user, const char *name, size_t len, double *value)
{
  (void)user;
  if (len == 1 && name[0] == 'r') return *value = 0.05, EXPR_FOUND;
  if (len == 5 && memcmp(name, "n_one", 5) == 0) return *value = -1, EXPR_FOUND;
  if (len == 3 && memcmp(name, "sym", 3) == 0) return EXPR_NOT_NUMBER;
  if (len == 5 && memcmp(name, "later", 5) == 0) return EXPR_DEFINED_LATER;
  return EXPR_UNDEFINED;
}

static double eval(const char *s)
{
  double v = NAN;
  size_t pos;
  char err[200];
  if (expr_eval(s, strlen(s), lookup, NULL, &v, &pos, err, sizeof err) != 0) {
    fprintf(stderr, "unexpected error in '%s' at %zu: %s\n", s, pos, err);
    return NAN;
  }
  return v;
}

/* Expect an error at byte offset `pos` with `word` in the message. */
static void bad(const char *s, size_t want_pos, const char *word)
{
  double v;
  size_t pos = 9999;
  char err[200] = "";
  int rc = expr_eval(s, strlen(s), lookup, NULL, &v, &pos, err, sizeof err);
  CHECK(rc != 0);
  if (pos != want_pos || strstr(err, word) == NULL)
    fprintf(stderr, "'%s': got position %zu '%s', expected %zu '%s'\n", s, pos, err, want_pos,
            word);
  CHECK(pos == want_pos);
  CHECK(strstr(err, word) != NULL);
}

static void sha(const char *msg, size_t repeat, const char *want)
{
  sha256_ctx c;
  char hex[65];
  sha256_init(&c);
  for (size_t i = 0; i < repeat; i++) sha256_update(&c, msg, strlen(msg));
  sha256_hex(&c, hex);
  if (strcmp(hex, want) != 0) fprintf(stderr, "sha256: got %s, expected %s\n", hex, want);
  CHECK(strcmp(hex, want) == 0);
}

int main(void)
{
  const double pi = 3.14159265358979323846;
  /* precedence and associativity, by hand */
  CHECK_CLOSE(eval("1 + 2*3"), 7, 0, 0);
  CHECK_CLOSE(eval("(1 + 2) * 3"), 9, 0, 0);
  CHECK_CLOSE(eval("1 - 2 - 3"), -4, 0, 0);
  CHECK_CLOSE(eval("12 / 4 / 3"), 1, 0, 0);
  CHECK_CLOSE(eval("2^3^2"), 512, 0, 0);
  CHECK_CLOSE(eval("-2^2"), -4, 0, 0);
  CHECK_CLOSE(eval("2^-1"), 0.5, 0, 0);
  CHECK_CLOSE(eval("3 - -2"), 5, 0, 0);
  CHECK_CLOSE(eval("-(-3)"), 3, 0, 0);
  CHECK_CLOSE(eval("--3"), 3, 0, 0);
  CHECK_CLOSE(eval("+4"), 4, 0, 0);
  CHECK_CLOSE(eval(" 1.5e3 * 2 "), 3000, 0, 0);
  CHECK_CLOSE(eval(".5 + 2.E1"), 20.5, 0, 0);
  CHECK_CLOSE(eval("2.5e-3"), 0.0025, 1e-15, 0);
  /* constants, parameters, functions */
  CHECK_CLOSE(eval("pi"), pi, 1e-16, 0);
  CHECK_CLOSE(eval("2*pi*r"), 0.3141592653589793, 1e-15, 0);
  CHECK_CLOSE(eval("pi*r^2"), 0.007853981633974483, 1e-15, 0);
  CHECK_CLOSE(eval("n_one * -r"), 0.05, 1e-15, 0);
  CHECK_CLOSE(eval("sqrt(16) + abs(-3)"), 7, 0, 0);
  CHECK_CLOSE(eval("min(3, 1, 2) + 10*max(3, 1, 2)"), 31, 0, 0);
  CHECK_CLOSE(eval("exp(log(5))"), 5, 1e-15, 0);
  CHECK_CLOSE(eval("exp(1)"), 2.718281828459045, 1e-15, 0);
  CHECK_CLOSE(eval("sin(pi/6)"), 0.5, 1e-15, 0);
  CHECK_CLOSE(eval("cos(pi/3)"), 0.5, 1e-15, 0);
  CHECK_CLOSE(eval("tan(pi/4)"), 1, 1e-15, 0);
  CHECK_CLOSE(eval("1.72*sqrt(0.05*0.5e-3)"), 0.0086, 1e-12, 0);        /* DESIGN.md: 8.6 mm */
  CHECK_CLOSE(eval("(2*sqrt(2)/9)*pi/sqrt(1-0.3^2)"), 1.0349, 1e-4, 0); /* benchmarks.md */
  /* errors at the right offset */
  bad("2*(3+4", 6, "expected ')'");
  bad("2 + * 3", 4, "unexpected character '*'");
  bad("foo(1)", 0, "unknown function 'foo'");
  bad("sqrt(-1)", 5, "square root");
  bad("log(0)", 4, "logarithm");
  bad("1 / (r - r)", 2, "division by zero");
  bad("x + 1", 0, "undefined parameter 'x'");
  bad("2 * sym", 4, "is a string");
  bad("later + 1", 0, "defined later");
  bad("1 2", 2, "unexpected '2'");
  bad("", 0, "unexpected end");
  bad("1.2.3", 3, "unexpected '.'");
  bad("1e+", 1, "malformed exponent");
  bad("min(1)", 0, "at least two");
  bad("sin(1, 2)", 0, "exactly one");
  bad("10^400", 0, "not finite");
  /* FIPS 180-2 appendix B test vectors */
  sha("abc", 1, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", 1,
      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  sha("a", 1000000, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  return csub_test_summary("test_io_expr");
}
