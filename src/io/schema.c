/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Typed getters on the located tree: each refusal names file:line:col and the field. */
#define _POSIX_C_SOURCE 200809L /* strdup, strndup, realpath */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/reader.h"

const char *sch_field(char *buf, size_t size, const char *path, const char *key)
{
  if (key == NULL)
    snprintf(buf, size, "%s", path);
  else if (path == NULL || path[0] == '\0')
    snprintf(buf, size, "%s", key);
  else
    snprintf(buf, size, "%s.%s", path, key);
  return buf;
}

csub_model_location sch_loc(const ynode *map, const char *key)
{
  const ynode *v = ymap_get(map, key);
  return v ? v->loc : map->kloc;
}

/* " (parameter 'x' from file:line:col)" when a value came from $x, else "". */
static const char *origin(const mreader *r, const ynode *v, char *buf, size_t size)
{
  buf[0] = '\0';
  if (v == NULL || v->param <= 0 || v->param > r->m->n_parameters) return buf;
  const csub_model_param *p = &r->m->parameters[v->param - 1];
  char where[600];
  csub_model_location_format(&p->loc, where, sizeof where);
  snprintf(buf, size, " (value of parameter '%s' set at %s)", p->name, where);
  return buf;
}

static void describe(char *buf, size_t size, const ynode *n)
{
  if (n->kind != Y_SCALAR)
    snprintf(buf, size, "%s", ynode_kind_name(n));
  else if (n->is_num)
    snprintf(buf, size, "the number %.15g", n->num);
  else if (n->text[0] == '\0')
    snprintf(buf, size, "an empty value");
  else
    snprintf(buf, size, "the string '%.60s'", n->text);
}

int sch_is_map(mreader *r, const ynode *n, const char *path)
{
  if (n->kind == Y_MAP) return CSUB_OK;
  char got[100];
  describe(got, sizeof got, n);
  return io_fail(r->ctx, &n->loc, path, "expected a mapping of key: value, got %s", got);
}

int sch_keys(mreader *r, const ynode *n, const char *path, const char *const *allowed, int count)
{
  int st = sch_is_map(r, n, path);
  if (st) return st;
  for (size_t i = 0; i < n->n; i++) {
    int ok = 0;
    for (int k = 0; k < count && !ok; k++) ok = strcmp(n->e[i].key, allowed[k]) == 0;
    if (ok) continue;
    char sugg[128], field[512], list[600];
    size_t used = 0;
    list[0] = '\0';
    for (int k = 0; k < count && used < sizeof list - 80; k++)
      used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", allowed[k]);
    io_suggestion(sugg, sizeof sugg, n->e[i].key, allowed, count);
    return io_fail(r->ctx, &n->e[i].key_loc, sch_field(field, sizeof field, path, n->e[i].key),
                   "unknown key '%s'%s (expected one of: %s)", n->e[i].key, sugg, list);
  }
  return CSUB_OK;
}

int sch_node(mreader *r, const ynode *map, const char *path, const char *key, int required,
             const char *expected, const ynode **out)
{
  *out = ymap_get(map, key);
  if (*out == NULL && required)
    return io_fail(r->ctx, &map->kloc, path, "missing required field '%s' (expected %s)", key,
                   expected);
  return CSUB_OK;
}

static int number_of(mreader *r, const ynode *v, const char *field, const char *expected,
                     double *out)
{
  if (v->kind == Y_SCALAR && v->is_num) {
    *out = v->num;
    return CSUB_OK;
  }
  char got[100], from[700];
  describe(got, sizeof got, v);
  return io_fail(r->ctx, &v->loc, field, "expected %s, got %s%s", expected, got,
                 origin(r, v, from, sizeof from));
}

int sch_real(mreader *r, const ynode *map, const char *path, const char *key, int required,
             double def, double *out)
{
  const ynode *v;
  char field[512];
  int st = sch_node(r, map, path, key, required, "a number", &v);
  if (st) return st;
  if (v == NULL) {
    *out = def;
    return CSUB_OK;
  }
  return number_of(r, v, sch_field(field, sizeof field, path, key), "a number", out);
}

int sch_int(mreader *r, const ynode *map, const char *path, const char *key, int required, long def,
            long *out)
{
  const ynode *v;
  char field[512];
  int st = sch_node(r, map, path, key, required, "an integer", &v);
  if (st) return st;
  if (v == NULL) {
    *out = def;
    return CSUB_OK;
  }
  double x;
  sch_field(field, sizeof field, path, key);
  st = number_of(r, v, field, "an integer", &x);
  if (st) return st;
  if (x != floor(x) || fabs(x) > 1e15) {
    char from[700];
    return io_fail(r->ctx, &v->loc, field, "expected an integer, got %.15g%s", x,
                   origin(r, v, from, sizeof from));
  }
  *out = (long)x;
  return CSUB_OK;
}

int sch_bool(mreader *r, const ynode *map, const char *path, const char *key, int def, int *out)
{
  const ynode *v = ymap_get(map, key);
  char field[512];
  if (v == NULL) {
    *out = def;
    return CSUB_OK;
  }
  if (v->kind == Y_SCALAR && !v->is_num) {
    if (strcmp(v->text, "true") == 0) return *out = 1, CSUB_OK;
    if (strcmp(v->text, "false") == 0) return *out = 0, CSUB_OK;
  }
  char got[100];
  describe(got, sizeof got, v);
  return io_fail(r->ctx, &v->loc, sch_field(field, sizeof field, path, key),
                 "expected true or false, got %s", got);
}

int sch_str(mreader *r, const ynode *map, const char *path, const char *key, int required,
            const char *def, char *out, size_t cap)
{
  const ynode *v;
  char field[512];
  int st = sch_node(r, map, path, key, required, "a string", &v);
  if (st) return st;
  if (v == NULL) {
    snprintf(out, cap, "%s", def ? def : "");
    return CSUB_OK;
  }
  sch_field(field, sizeof field, path, key);
  if (v->kind != Y_SCALAR || v->text[0] == '\0') {
    char got[100];
    describe(got, sizeof got, v);
    return io_fail(r->ctx, &v->loc, field, "expected a string, got %s", got);
  }
  if (strlen(v->text) >= cap)
    return io_fail(r->ctx, &v->loc, field, "too long (expected at most %zu characters)", cap - 1);
  snprintf(out, cap, "%s", v->text);
  return CSUB_OK;
}

int sch_vec3(mreader *r, const ynode *map, const char *path, const char *key, int required,
             const double def[3], double out[3])
{
  const ynode *v;
  char field[512];
  int st = sch_node(r, map, path, key, required, "a list of 3 numbers", &v);
  if (st) return st;
  if (v == NULL) {
    for (int i = 0; i < 3; i++) out[i] = def ? def[i] : 0.0;
    return CSUB_OK;
  }
  sch_field(field, sizeof field, path, key);
  if (v->kind != Y_SEQ || v->n != 3) {
    char got[100];
    if (v->kind == Y_SEQ)
      snprintf(got, sizeof got, "a list of %zu", v->n);
    else
      describe(got, sizeof got, v);
    return io_fail(r->ctx, &v->loc, field, "expected a list of 3 numbers [x, y, z], got %s", got);
  }
  for (int i = 0; i < 3; i++) {
    char f2[540];
    snprintf(f2, sizeof f2, "%s[%d]", field, i);
    st = number_of(r, v->e[i].val, f2, "a number", &out[i]);
    if (st) return st;
  }
  return CSUB_OK;
}

int sch_enum(mreader *r, const ynode *map, const char *path, const char *key, int required, int def,
             const char *const *names, int count, int *out)
{
  const ynode *v;
  char field[512], list[400];
  size_t used = 0;
  list[0] = '\0';
  for (int k = 0; k < count && used < sizeof list - 40; k++)
    used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", names[k]);
  char expected[440];
  snprintf(expected, sizeof expected, "one of: %s", list);
  int st = sch_node(r, map, path, key, required, expected, &v);
  if (st) return st;
  if (v == NULL) {
    *out = def;
    return CSUB_OK;
  }
  sch_field(field, sizeof field, path, key);
  if (v->kind == Y_SCALAR && !v->is_num)
    for (int k = 0; k < count; k++)
      if (strcmp(v->text, names[k]) == 0) return *out = k, CSUB_OK;
  char got[100], sugg[128] = "", from[700];
  describe(got, sizeof got, v);
  if (v->kind == Y_SCALAR) io_suggestion(sugg, sizeof sugg, v->text, names, count);
  return io_fail(r->ctx, &v->loc, field, "unknown value, got %s%s (expected %s)%s", got, sugg,
                 expected, origin(r, v, from, sizeof from));
}

int sch_reals(mreader *r, const ynode *map, const char *path, const char *key, int min_n,
              double **out, int *n_out)
{
  const ynode *v;
  char field[512];
  *out = NULL;
  *n_out = 0;
  int st = sch_node(r, map, path, key, 1, "a list of numbers", &v);
  if (st) return st;
  sch_field(field, sizeof field, path, key);
  if (v->kind != Y_SEQ || (int)v->n < min_n) {
    char got[100];
    if (v->kind == Y_SEQ)
      snprintf(got, sizeof got, "a list of %zu", v->n);
    else
      describe(got, sizeof got, v);
    return io_fail(r->ctx, &v->loc, field, "expected a list of at least %d numbers, got %s", min_n,
                   got);
  }
  double *a = malloc(v->n * sizeof *a);
  if (a == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < v->n; i++) {
    char f2[540];
    snprintf(f2, sizeof f2, "%s[%zu]", field, i);
    st = number_of(r, v->e[i].val, f2, "a number", &a[i]);
    if (st) {
      free(a);
      return st;
    }
  }
  *out = a;
  *n_out = (int)v->n;
  return CSUB_OK;
}

int sch_require(mreader *r, const ynode *map, const char *path, const char *key, int ok,
                const char *fmt, ...)
{
  if (ok) return CSUB_OK;
  char field[512], msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  csub_model_location loc = key ? sch_loc(map, key) : map->kloc;
  char from[700];
  origin(r, key ? ymap_get(map, key) : NULL, from, sizeof from);
  return io_fail(r->ctx, &loc, sch_field(field, sizeof field, path, key), "%s%s", msg, from);
}

int sch_resolve_path(const char *from, const char *rel, char *out, size_t cap)
{
  const char *slash = strrchr(from, '/');
  int n;
  if (rel[0] == '/' || slash == NULL)
    n = snprintf(out, cap, "%s", rel);
  else
    n = snprintf(out, cap, "%.*s/%s", (int)(slash - from), from, rel);
  return n < 0 || (size_t)n >= cap ? CSUB_ERANGE : CSUB_OK;
}

int sch_name(mreader *r, const yentry *e, const char *path, char *out)
{
  char field[512];
  if (strlen(e->key) >= CSUB_MODEL_NAME_MAX || e->key[0] == '\0')
    return io_fail(r->ctx, &e->key_loc, sch_field(field, sizeof field, path, e->key),
                   "bad name (expected 1 to %d characters)", CSUB_MODEL_NAME_MAX - 1);
  snprintf(out, CSUB_MODEL_NAME_MAX, "%s", e->key);
  return CSUB_OK;
}

int sch_find(const void *array, int count, size_t stride, const char *name)
{
  const char *p = array;
  for (int i = 0; i < count; i++)
    if (strcmp(p + (size_t)i * stride, name) == 0) return i;
  return -1;
}

int sch_ref(mreader *r, const ynode *map, const char *path, const char *key, const char *what,
            const void *array, int count, size_t stride, const char *name, int *index)
{
  *index = sch_find(array, count, stride, name);
  if (*index >= 0) return CSUB_OK;
  const char *cand[256];
  int nc = 0;
  for (int i = 0; i < count && nc < 256; i++) cand[nc++] = (const char *)array + (size_t)i * stride;
  char sugg[128], field[512];
  io_suggestion(sugg, sizeof sugg, name, cand, nc);
  csub_model_location loc = sch_loc(map, key);
  return io_fail(r->ctx, &loc, sch_field(field, sizeof field, path, key), "undefined %s '%s'%s",
                 what, name, sugg);
}

int sch_unit(mreader *r, const ynode *map, const char *path, const char *key, double v[3])
{
  double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  int st = sch_require(r, map, path, key, n > 0 && isfinite(n),
                       "zero vector (expected a non-zero direction)");
  if (st) return st;
  for (int i = 0; i < 3; i++) v[i] /= n;
  return CSUB_OK;
}

int read_hash_file(mreader *r, const char *path)
{
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) return CSUB_EIO;
  unsigned char buf[8192];
  size_t k;
  while ((k = fread(buf, 1, sizeof buf, fp)) > 0) sha256_update(r->hash, buf, k);
  fclose(fp);
  return CSUB_OK;
}
