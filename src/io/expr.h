/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: evaluator of the model file's ${...} arithmetic expressions. */
#ifndef CSUB_IO_EXPR_H
#define CSUB_IO_EXPR_H
#include <stddef.h>

/* Lookup results for names in expressions. */
enum { EXPR_FOUND = 0, EXPR_UNDEFINED, EXPR_NOT_NUMBER, EXPR_DEFINED_LATER };

/* Look up parameter `name` (len bytes, not NUL-terminated); write its value. */
typedef int (*expr_lookup_fn)(void *user, const char *name, size_t len, double *value);

/*
 * Evaluate s[0..len) (grammar: + - * / ^, parentheses, unary minus, numbers,
 * pi, sqrt sin cos tan exp log abs min max, parameter names; ^ binds tighter
 * than unary minus and is right-associative: -2^2 = -4, 2^3^2 = 512).
 * Returns 0 and *out on success; on error returns -1, *err_pos = offset of the
 * offending character in s and a message in err.
 */
int expr_eval(const char *s, size_t len, expr_lookup_fn lookup, void *user, double *out,
              size_t *err_pos, char *err, size_t err_size);
#endif
