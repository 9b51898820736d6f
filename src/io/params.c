/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Evaluates the parameters block (with --set overrides) and substitutes references. */
#define _POSIX_C_SOURCE 200809L /* strdup, strndup, realpath */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/expr.h"
#include "io/params.h"

typedef struct plookup {
  const csub_model *m;
  int visible;       /* parameters [0, visible) may be referred to */
  const ynode *pmap; /* the parameters map, for "defined later" */
} plookup;

static int lookup(void *user, const char *name, size_t len, double *value)
{
  const plookup *L = user;
  for (int i = 0; i < L->visible; i++) {
    const csub_model_param *p = &L->m->parameters[i];
    if (strlen(p->name) == len && memcmp(p->name, name, len) == 0) {
      if (p->is_string) return EXPR_NOT_NUMBER;
      *value = p->number;
      return EXPR_FOUND;
    }
  }
  if (L->pmap)
    for (size_t i = 0; i < L->pmap->n; i++)
      if (strlen(L->pmap->e[i].key) == len && memcmp(L->pmap->e[i].key, name, len) == 0)
        return EXPR_DEFINED_LATER;
  return EXPR_UNDEFINED;
}

static int valid_name(const char *s, size_t len)
{
  if (len == 0 || !(isalpha((unsigned char)s[0]) || s[0] == '_')) return 0;
  for (size_t i = 1; i < len; i++)
    if (!(isalnum((unsigned char)s[i]) || s[i] == '_')) return 0;
  return 1;
}

/* Plain scalars that read entirely as a finite number are numbers. */
static void infer_number(ynode *n)
{
  if (n->quoted || n->text == NULL || n->text[0] == '\0') return;
  char *end;
  double v = strtod(n->text, &end);
  while (*end && isspace((unsigned char)*end)) end++;
  if (*end == '\0' && isfinite(v) && !isspace((unsigned char)n->text[0])) {
    n->is_num = 1;
    n->num = v;
  }
}

static int eval_at(csub_context *ctx, const ynode *n, const char *field, size_t offset,
                   const char *s, size_t len, plookup *L, double *out)
{
  size_t pos = 0;
  char err[256];
  if (expr_eval(s, len, lookup, L, out, &pos, err, sizeof err) == 0) return CSUB_OK;
  csub_model_location loc = n->loc;
  loc.col += (int)(offset + pos);
  return io_fail(ctx, &loc, field, "%s", err);
}

static int set_text(ynode *n, char *text)
{
  if (text == NULL) return CSUB_ENOMEM;
  free(n->text);
  n->text = text;
  return CSUB_OK;
}

/* Resolve one scalar in place. */
static int resolve_scalar(csub_context *ctx, ynode *n, const char *field, plookup *L)
{
  const char *t = n->text;
  size_t len = strlen(t);
  const char *dollar = strchr(t, '$');
  if (dollar == NULL) {
    infer_number(n);
    return CSUB_OK;
  }
  /* whole-value reference: $name */
  if (t[0] == '$' && t[1] != '{') {
    if (!valid_name(t + 1, len - 1))
      return io_fail(ctx, &n->loc, field,
                     "malformed parameter reference '%s' (expected $name or ${expression})", t);
    for (int i = 0; i < L->visible; i++) {
      const csub_model_param *p = &L->m->parameters[i];
      if (strcmp(p->name, t + 1) != 0) continue;
      n->param = i + 1;
      if (p->is_string) {
        n->is_num = 0;
        n->quoted = 1;
        return set_text(n, strdup(p->string));
      }
      n->is_num = 1;
      n->num = p->number;
      return CSUB_OK;
    }
    double dummy;
    int r = lookup(L, t + 1, len - 1, &dummy);
    if (r == EXPR_DEFINED_LATER)
      return io_fail(ctx, &n->loc, field,
                     "parameter '%s' is defined later (parameters may only refer to earlier ones)",
                     t + 1);
    const char *cand[256];
    int nc = 0;
    for (int i = 0; i < L->visible && nc < 256; i++) cand[nc++] = L->m->parameters[i].name;
    char sugg[128];
    io_suggestion(sugg, sizeof sugg, t + 1, cand, nc);
    return io_fail(ctx, &n->loc, field, "undefined parameter '%s'%s", t + 1, sugg);
  }
  /* whole-value expression: ${...} */
  if (t[0] == '$' && t[1] == '{') {
    const char *close = strchr(t, '}');
    if (close == NULL)
      return io_fail(ctx, &n->loc, field,
                     "unterminated '${' (expected '}'; note that ' #' starts a YAML comment: "
                     "quote the value)");
    if (close == t + len - 1) {
      double v;
      int st = eval_at(ctx, n, field, 2, t + 2, (size_t)(close - t - 2), L, &v);
      if (st) return st;
      n->is_num = 1;
      n->num = v;
      return CSUB_OK;
    }
  }
  /* string interpolation: text with embedded ${...} */
  size_t cap = len + 64, used = 0;
  char *buf = malloc(cap);
  if (buf == NULL) return CSUB_ENOMEM;
  for (size_t i = 0; i < len;) {
    if (t[i] == '$' && t[i + 1] != '{') {
      free(buf);
      csub_model_location loc = n->loc;
      loc.col += (int)i;
      return io_fail(
          ctx, &loc, field,
          "'$' inside a text (expected ${expression} there; $name only as the whole value)");
    }
    if (t[i] == '$' && t[i + 1] == '{') {
      const char *close = strchr(t + i, '}');
      if (close == NULL) {
        free(buf);
        csub_model_location loc = n->loc;
        loc.col += (int)i;
        return io_fail(ctx, &loc, field, "unterminated '${' (expected '}')");
      }
      double v;
      int st = eval_at(ctx, n, field, i + 2, t + i + 2, (size_t)(close - t - i - 2), L, &v);
      if (st) {
        free(buf);
        return st;
      }
      char num[40];
      int k = snprintf(num, sizeof num, "%.15g", v);
      if (used + (size_t)k + 1 > cap) {
        cap = 2 * (used + (size_t)k + 1);
        char *nb = realloc(buf, cap);
        if (nb == NULL) {
          free(buf);
          return CSUB_ENOMEM;
        }
        buf = nb;
      }
      memcpy(buf + used, num, (size_t)k);
      used += (size_t)k;
      i = (size_t)(close - t) + 1;
    } else {
      if (used + 2 > cap) {
        cap *= 2;
        char *nb = realloc(buf, cap);
        if (nb == NULL) {
          free(buf);
          return CSUB_ENOMEM;
        }
        buf = nb;
      }
      buf[used++] = t[i++];
    }
  }
  buf[used] = '\0';
  n->quoted = 1;
  n->is_num = 0;
  return set_text(n, buf);
}

static int substitute(csub_context *ctx, ynode *n, char *path, size_t plen, size_t pcap, plookup *L)
{
  if (n->kind == Y_SCALAR) return resolve_scalar(ctx, n, path, L);
  for (size_t i = 0; i < n->n; i++) {
    if (n->e[i].key)
      snprintf(path + plen, pcap - plen, "%s%s", plen ? "." : "", n->e[i].key);
    else
      snprintf(path + plen, pcap - plen, "[%zu]", i);
    int st = substitute(ctx, n->e[i].val, path, strlen(path), pcap, L);
    path[plen] = '\0';
    if (st) return st;
  }
  return CSUB_OK;
}

static const char *const reserved[] = {"pi",  "sqrt", "sin", "cos", "tan",
                                       "exp", "log",  "abs", "min", "max"};

/* The value of an override as a scalar node at `loc` (quotes make it a string). */
static ynode *override_value(const char *value, const csub_model_location *loc)
{
  size_t vlen = strlen(value);
  ynode *v = ynode_new(Y_SCALAR, loc);
  if (v == NULL) return NULL;
  if (vlen >= 2 && (value[0] == '"' || value[0] == '\'') && value[vlen - 1] == value[0]) {
    v->quoted = 1;
    v->loc.col += 1;
    v->text = strndup(value + 1, vlen - 2);
  } else {
    v->text = strdup(value);
  }
  if (v->text == NULL) {
    ynode_free(v);
    return NULL;
  }
  return v;
}

/* `--set solver.rtol=1e-8`: a key of the model file itself (a dotted path of mapping
 * keys from the top, e.g. solver.path.max_points, outputs.vtu_interval), set before the
 * parameters are substituted, so the value may be `${expr}`. Missing mappings on the way
 * are created; the schema then checks the key and its value like any other, reported at
 * --set:N. */
static int apply_key_override(csub_context *ctx, ynode *root, const char *name, const char *value,
                              const csub_model_location *loc)
{
  ynode *m = root;
  char key[CSUB_MODEL_NAME_MAX];
  if (root == NULL || root->kind != Y_MAP)
    return io_fail(ctx, loc, name, "the model file has no mapping at its top to set a key in");
  for (const char *p = name;;) {
    const char *dot = strchr(p, '.');
    size_t len = dot ? (size_t)(dot - p) : strlen(p);
    if (len == 0 || len >= sizeof key)
      return io_fail(ctx, loc, name,
                     "malformed key path in --set (expected NAME=VALUE for a "
                     "parameter or SECTION.KEY=VALUE for a model-file key, e.g. "
                     "solver.rtol=1e-8)");
    memcpy(key, p, len);
    key[len] = '\0';
    yentry *e = ymap_entry(m, key);
    if (dot == NULL) {
      ynode *v = override_value(value, loc);
      if (v == NULL) return CSUB_ENOMEM;
      v->loc.col = (int)strlen(name) + 2;
      if (e) {
        if (e->val->kind != Y_SCALAR) {
          ynode_free(v);
          return io_fail(ctx, loc, name,
                         "--set gives a value to a key that holds %s in the "
                         "model file (expected a key with a single value)",
                         ynode_kind_name(e->val));
        }
        v->kloc = e->val->kloc;
        ynode_free(e->val);
        e->val = v;
        return CSUB_OK;
      }
      v->kloc = *loc;
      if (ynode_append(m, key, loc, v) != CSUB_OK) {
        ynode_free(v);
        return CSUB_ENOMEM;
      }
      return CSUB_OK;
    }
    if (e && e->val->kind != Y_MAP)
      return io_fail(ctx, loc, name,
                     "'%s' is %s in the model file, not a mapping (expected "
                     "SECTION.KEY=VALUE through mappings, e.g. solver.rtol=1e-8)",
                     key, ynode_kind_name(e->val));
    if (e == NULL) {
      ynode *sub = ynode_new(Y_MAP, loc);
      if (sub == NULL || ynode_append(m, key, loc, sub) != CSUB_OK) {
        ynode_free(sub);
        return CSUB_ENOMEM;
      }
      e = &m->e[m->n - 1];
    }
    m = e->val;
    p = dot + 1;
  }
}

static int apply_override(csub_context *ctx, ynode *root, ynode *pmap, int index, const char *text,
                          yfiles *files)
{
  const char *file = yfiles_add(files, "--set");
  if (file == NULL) return CSUB_ENOMEM;
  csub_model_location loc = {file, index + 1, 1};
  const char *eq = strchr(text, '=');
  if (eq == NULL || eq == text)
    return io_fail(ctx, &loc, "parameters", "malformed override '%s' (expected name=value)", text);
  size_t nlen = (size_t)(eq - text);
  char name[CSUB_MODEL_NAME_MAX];
  snprintf(name, sizeof name, "%.*s", (int)(nlen < sizeof name - 1 ? nlen : sizeof name - 1), text);
  if (memchr(text, '.', nlen)) {
    if (nlen >= sizeof name)
      return io_fail(ctx, &loc, "parameters", "override key '%.*s' too long", (int)nlen, text);
    return apply_key_override(ctx, root, name, eq + 1, &loc);
  }
  yentry *e = pmap ? ymap_entry(pmap, name) : NULL;
  if (e == NULL || nlen >= sizeof name) {
    const char *cand[256];
    int nc = 0;
    for (size_t i = 0; pmap && i < pmap->n && nc < 256; i++) cand[nc++] = pmap->e[i].key;
    char sugg[128];
    io_suggestion(sugg, sizeof sugg, name, cand, nc);
    return io_fail(ctx, &loc, "parameters",
                   "unknown parameter '%s' in --set%s (a key of "
                   "the model file is set as SECTION.KEY=VALUE, e.g. solver.rtol=1e-8)",
                   name, sugg);
  }
  csub_model_location vloc = loc;
  vloc.col = (int)nlen + 2;
  ynode *v = override_value(eq + 1, &vloc);
  if (v == NULL) return CSUB_ENOMEM;
  v->kloc = e->val->kloc;
  ynode_free(e->val);
  e->val = v;
  return CSUB_OK;
}

int params_apply(csub_context *ctx, ynode *root, int n_over, const char *const *over, yfiles *files,
                 csub_model *m)
{
  yentry *pe = ymap_entry(root, "parameters");
  ynode *pmap = pe ? pe->val : NULL;
  if (pmap && pmap->kind != Y_MAP)
    return io_fail(ctx, &pmap->loc, "parameters", "expected a mapping of name: value, got %s",
                   ynode_kind_name(pmap));
  for (int i = 0; i < n_over; i++) {
    int st = apply_override(ctx, root, pmap, i, over[i], files);
    if (st) return st;
  }
  plookup L = {m, 0, pmap};
  char field[512];
  if (pmap && pmap->n > 0) {
    m->parameters = calloc(pmap->n, sizeof *m->parameters);
    if (m->parameters == NULL) return CSUB_ENOMEM;
  }
  for (size_t i = 0; pmap && i < pmap->n; i++) {
    yentry *e = &pmap->e[i];
    snprintf(field, sizeof field, "parameters.%s", e->key);
    if (!valid_name(e->key, strlen(e->key)) || strlen(e->key) >= CSUB_MODEL_NAME_MAX)
      return io_fail(ctx, &e->key_loc, field,
                     "invalid parameter name '%s' (expected letters, digits and '_', "
                     "not starting with a digit, at most 63 characters)",
                     e->key);
    for (size_t k = 0; k < sizeof reserved / sizeof reserved[0]; k++)
      if (strcmp(e->key, reserved[k]) == 0)
        return io_fail(ctx, &e->key_loc, field,
                       "'%s' is a reserved name of the expression language (expected another name)",
                       e->key);
    if (e->val->kind != Y_SCALAR)
      return io_fail(ctx, &e->val->loc, field, "expected a number or a string, got %s",
                     ynode_kind_name(e->val));
    L.visible = (int)i;
    int st = resolve_scalar(ctx, e->val, field, &L);
    if (st) return st;
    csub_model_param *p = &m->parameters[i];
    snprintf(p->name, sizeof p->name, "%s", e->key);
    p->loc = e->val->loc; /* where the final value was written (file or --set) */
    if (e->val->is_num) {
      p->number = e->val->num;
    } else {
      p->is_string = 1;
      p->string = strdup(e->val->text);
      if (p->string == NULL) return CSUB_ENOMEM;
    }
    m->n_parameters = (int)i + 1;
  }
  L.visible = m->n_parameters;
  L.pmap = NULL;
  field[0] = '\0';
  for (size_t i = 0; i < root->n; i++) {
    if (strcmp(root->e[i].key, "parameters") == 0) continue;
    snprintf(field, sizeof field, "%s", root->e[i].key);
    int st = substitute(ctx, root->e[i].val, field, strlen(field), sizeof field, &L);
    if (st) return st;
  }
  return CSUB_OK;
}
