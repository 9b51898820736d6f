/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Builds a located YAML tree from libfyaml's event stream; tree utilities. */
#define _POSIX_C_SOURCE 200809L /* strdup, strndup, realpath */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "io/diag.h"
#include "io/ytree.h"

const char *yfiles_add(yfiles *f, const char *name)
{
  for (int i = 0; i < f->n; i++)
    if (strcmp(f->names[i], name) == 0) return f->names[i];
  if (f->n == f->cap) {
    int cap = f->cap ? 2 * f->cap : 8;
    char **p = realloc(f->names, (size_t)cap * sizeof *p);
    if (p == NULL) return NULL;
    f->names = p;
    f->cap = cap;
  }
  char *s = strdup(name);
  if (s == NULL) return NULL;
  f->names[f->n++] = s;
  return s;
}

void yfiles_free(yfiles *f)
{
  for (int i = 0; i < f->n; i++) free(f->names[i]);
  free(f->names);
  f->names = NULL;
  f->n = f->cap = 0;
}

ynode *ynode_new(ykind kind, const csub_model_location *loc)
{
  ynode *n = calloc(1, sizeof *n);
  if (n == NULL) return NULL;
  n->kind = kind;
  if (loc) n->loc = n->kloc = *loc;
  return n;
}

void ynode_free(ynode *n)
{
  if (n == NULL) return;
  for (size_t i = 0; i < n->n; i++) {
    free(n->e[i].key);
    ynode_free(n->e[i].val);
  }
  free(n->e);
  free(n->text);
  free(n);
}

ynode *ynode_copy(const ynode *n)
{
  ynode *c = ynode_new(n->kind, &n->loc);
  if (c == NULL) return NULL;
  c->kloc = n->kloc;
  c->quoted = n->quoted;
  c->is_num = n->is_num;
  c->num = n->num;
  c->param = n->param;
  if (n->text && (c->text = strdup(n->text)) == NULL) goto fail;
  for (size_t i = 0; i < n->n; i++) {
    ynode *v = ynode_copy(n->e[i].val);
    if (v == NULL) goto fail;
    if (ynode_append(c, n->e[i].key, &n->e[i].key_loc, v) != CSUB_OK) {
      ynode_free(v);
      goto fail;
    }
    c->e[c->n - 1].val->kloc = n->e[i].val->kloc;
  }
  return c;
fail:
  ynode_free(c);
  return NULL;
}

int ynode_append(ynode *p, const char *key, const csub_model_location *key_loc, ynode *val)
{
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 4;
    yentry *e = realloc(p->e, cap * sizeof *e);
    if (e == NULL) return CSUB_ENOMEM;
    p->e = e;
    p->cap = cap;
  }
  yentry *e = &p->e[p->n];
  e->key = NULL;
  if (key && (e->key = strdup(key)) == NULL) return CSUB_ENOMEM;
  e->key_loc = key_loc ? *key_loc : val->loc;
  e->val = val;
  /* Missing-field messages point at the key that opened a block. */
  val->kloc = e->key_loc;
  p->n++;
  return CSUB_OK;
}

yentry *ymap_entry(const ynode *m, const char *key)
{
  if (m == NULL || m->kind != Y_MAP) return NULL;
  for (size_t i = 0; i < m->n; i++)
    if (strcmp(m->e[i].key, key) == 0) return &m->e[i];
  return NULL;
}

ynode *ymap_get(const ynode *m, const char *key)
{
  yentry *e = ymap_entry(m, key);
  return e ? e->val : NULL;
}

ynode *ymap_take(ynode *m, const char *key)
{
  yentry *e = ymap_entry(m, key);
  if (e == NULL) return NULL;
  ynode *v = e->val;
  free(e->key);
  size_t i = (size_t)(e - m->e);
  memmove(&m->e[i], &m->e[i + 1], (m->n - i - 1) * sizeof *m->e);
  m->n--;
  return v;
}

int ytree_merge(ynode *base, ynode *over)
{
  int st = CSUB_OK;
  for (size_t i = 0; i < over->n && st == CSUB_OK; i++) {
    yentry *oe = &over->e[i];
    yentry *be = ymap_entry(base, oe->key);
    if (be && be->val->kind == Y_MAP && oe->val->kind == Y_MAP) {
      st = ytree_merge(be->val, oe->val);
      oe->val = NULL;
    } else if (be) {
      ynode_free(be->val);
      be->val = oe->val;
      be->key_loc = oe->key_loc;
      oe->val = NULL;
    } else {
      st = ynode_append(base, oe->key, &oe->key_loc, oe->val);
      if (st == CSUB_OK) oe->val = NULL;
    }
  }
  ynode_free(over);
  return st;
}

const char *ynode_kind_name(const ynode *n)
{
  if (n == NULL) return "nothing";
  switch (n->kind) {
  case Y_MAP:
    return "a mapping";
  case Y_SEQ:
    return "a list";
  default:
    return n->is_num ? "a number" : "a string";
  }
}

/* ---- event-driven builder ---------------------------------------------- */

#define YT_MAX_DEPTH 64

typedef struct yanchor {
  char *name;
  ynode *node; /* borrowed: points into the tree */
} yanchor;

typedef struct ybuild {
  csub_context *ctx;
  const char *file; /* interned */
  ynode *root;
  ynode *stack[YT_MAX_DEPTH];
  size_t path_len[YT_MAX_DEPTH]; /* length of `path` when the level was opened */
  int depth;
  char *pending_key[YT_MAX_DEPTH]; /* map levels: key waiting for its value */
  csub_model_location pending_loc[YT_MAX_DEPTH];
  char path[512];
  yanchor *anchors;
  int n_anchors, cap_anchors;
} ybuild;

static csub_model_location yb_loc(const ybuild *b, const struct fy_mark *m)
{
  csub_model_location l = {b->file, 1, 1};
  if (m) {
    l.line = m->line + 1;
    l.col = m->column + 1;
  }
  return l;
}

static const char *yb_field(ybuild *b) { return b->path[0] ? b->path : "(top level)"; }

static void yb_path_push(ybuild *b, const char *key, size_t index)
{
  size_t len = strlen(b->path);
  if (key)
    snprintf(b->path + len, sizeof b->path - len, "%s%s", len ? "." : "", key);
  else
    snprintf(b->path + len, sizeof b->path - len, "[%zu]", index);
}

static int yb_add_anchor(ybuild *b, struct fy_token *anchor, ynode *n)
{
  if (anchor == NULL) return CSUB_OK;
  size_t len;
  const char *s = fy_token_get_text(anchor, &len);
  if (b->n_anchors == b->cap_anchors) {
    int cap = b->cap_anchors ? 2 * b->cap_anchors : 8;
    yanchor *a = realloc(b->anchors, (size_t)cap * sizeof *a);
    if (a == NULL) return CSUB_ENOMEM;
    b->anchors = a;
    b->cap_anchors = cap;
  }
  char *name = strndup(s, len);
  if (name == NULL) return CSUB_ENOMEM;
  b->anchors[b->n_anchors].name = name;
  b->anchors[b->n_anchors].node = n;
  b->n_anchors++;
  return CSUB_OK;
}

/* Attach a finished or opened node to the current container. A scalar in a mapping's key
 * position is taken as the pending key instead: its text moves into the builder and
 * *key_taken = 1 tells the caller that v itself is no longer needed. */
static int yb_attach(ybuild *b, ynode *v, int *key_taken)
{
  *key_taken = 0;
  if (b->depth == 0) {
    if (b->root != NULL)
      return io_fail(b->ctx, &v->loc, NULL,
                     "a second YAML document in one file (expected a single document)");
    b->root = v;
    return CSUB_OK;
  }
  int lvl = b->depth - 1;
  ynode *top = b->stack[lvl];
  if (top->kind == Y_SEQ) {
    int st = ynode_append(top, NULL, &v->loc, v);
    if (st) return st;
    b->path[b->path_len[lvl]] = '\0';
    yb_path_push(b, NULL, top->n - 1);
    return CSUB_OK;
  }
  if (b->pending_key[lvl] == NULL) {
    /* v is a key */
    if (v->kind != Y_SCALAR)
      return io_fail(b->ctx, &v->loc, yb_field(b), "complex mapping key (expected a plain name)");
    b->path[b->path_len[lvl]] = '\0';
    yb_path_push(b, v->text, 0);
    for (size_t i = 0; i < top->n; i++)
      if (strcmp(top->e[i].key, v->text) == 0)
        return io_fail(b->ctx, &v->loc, yb_field(b),
                       "duplicate key '%s' (first defined at line %d; expected unique names)",
                       v->text, top->e[i].key_loc.line);
    b->pending_key[lvl] = v->text;
    v->text = NULL;
    b->pending_loc[lvl] = v->loc;
    *key_taken = 1;
    return CSUB_OK;
  }
  int st = ynode_append(top, b->pending_key[lvl], &b->pending_loc[lvl], v);
  free(b->pending_key[lvl]);
  b->pending_key[lvl] = NULL;
  return st;
}

/* The text of a quoted scalar, read chunk by chunk with libfyaml's token iterator into our
 * own buffer (malloc'd, NUL-terminated; NULL if out of memory or the iterator fails).
 * fy_token_get_text would allocate the unescaped text inside the token, and libfyaml
 * 0.7.12 (Debian 12) leaks that buffer for some escaped scalars (consecutive '' escapes:
 * 512 B–4 KB per scalar, found by fuzz_model; docs/reliability.md). The text is the same:
 * checked on every scalar of the repository's model files. */
static char *quoted_text(struct fy_token *t)
{
  struct fy_token_iter *it = fy_token_iter_create(t);
  if (it == NULL) return NULL;
  size_t cap = 64, n = 0;
  char *buf = malloc(cap);
  const struct fy_iter_chunk *c = NULL;
  int err = 0;
  while (buf && (c = fy_token_iter_chunk_next(it, c, &err)) != NULL) {
    if (n + c->len + 1 > cap) {
      while (n + c->len + 1 > cap) cap *= 2;
      char *nb = realloc(buf, cap);
      if (nb == NULL) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = nb;
    }
    memcpy(buf + n, c->str, c->len);
    n += c->len;
  }
  fy_token_iter_destroy(it);
  if (buf == NULL || err) {
    free(buf);
    return NULL;
  }
  buf[n] = '\0';
  return buf;
}

static int yb_scalar_or_alias(ybuild *b, struct fy_event *ev)
{
  ynode *v = NULL;
  csub_model_location loc = yb_loc(b, fy_event_start_mark(ev));
  if (ev->type == FYET_ALIAS) {
    size_t len;
    const char *s = fy_token_get_text(ev->alias.anchor, &len);
    for (int i = b->n_anchors - 1; i >= 0 && v == NULL; i--)
      if (strlen(b->anchors[i].name) == len && memcmp(b->anchors[i].name, s, len) == 0) {
        v = ynode_copy(b->anchors[i].node);
        if (v == NULL) return CSUB_ENOMEM;
        v->loc = v->kloc = loc;
      }
    if (v == NULL) return io_fail(b->ctx, &loc, yb_field(b), "unknown alias '*%.*s'", (int)len, s);
  } else {
    struct fy_token *t = ev->scalar.value;
    v = ynode_new(Y_SCALAR, &loc);
    if (v == NULL) return CSUB_ENOMEM;
    v->quoted = fy_token_scalar_style(t) != FYSS_PLAIN;
    if (v->quoted) {
      v->text = quoted_text(t);
    } else { /* plain: a pointer into the input, nothing allocated by libfyaml */
      size_t len;
      const char *s = fy_token_get_text(t, &len);
      v->text = strndup(s ? s : "", s ? len : 0);
    }
    if (v->text == NULL) {
      ynode_free(v);
      return CSUB_ENOMEM;
    }
    if (v->quoted && (fy_token_scalar_style(t) == FYSS_SINGLE_QUOTED ||
                      fy_token_scalar_style(t) == FYSS_DOUBLE_QUOTED))
      v->loc.col += 1; /* columns inside the text start after the quote */
  }
  int key_taken = 0;
  int st = yb_attach(b, v, &key_taken);
  if (st == CSUB_OK && key_taken) {
    ynode_free(v);
    return CSUB_OK;
  }
  if (st) {
    if (b->root != v) ynode_free(v);
    return st;
  }
  if (ev->type == FYET_SCALAR) st = yb_add_anchor(b, ev->scalar.anchor, v);
  return st;
}

static int yb_open(ybuild *b, struct fy_event *ev)
{
  csub_model_location loc = yb_loc(b, fy_event_start_mark(ev));
  ynode *v = ynode_new(ev->type == FYET_MAPPING_START ? Y_MAP : Y_SEQ, &loc);
  if (v == NULL) return CSUB_ENOMEM;
  if (b->depth == YT_MAX_DEPTH) {
    ynode_free(v);
    return io_fail(b->ctx, &loc, yb_field(b), "nesting too deep (at most %d levels)", YT_MAX_DEPTH);
  }
  int key_taken = 0; /* never for a mapping or sequence: yb_attach refuses those as keys */
  int st = yb_attach(b, v, &key_taken);
  if (st) {
    if (b->root != v) ynode_free(v);
    return st;
  }
  b->stack[b->depth] = v;
  b->path_len[b->depth] = strlen(b->path);
  b->pending_key[b->depth] = NULL;
  b->depth++;
  struct fy_token *anchor =
      ev->type == FYET_MAPPING_START ? ev->mapping_start.anchor : ev->sequence_start.anchor;
  return yb_add_anchor(b, anchor, v);
}

static void yb_close(ybuild *b)
{
  b->depth--;
  free(b->pending_key[b->depth]);
  b->pending_key[b->depth] = NULL;
  b->path[b->path_len[b->depth]] = '\0';
}

static void yb_release(ybuild *b)
{
  while (b->depth > 0) yb_close(b);
  for (int i = 0; i < b->n_anchors; i++) free(b->anchors[i].name);
  free(b->anchors);
}

/* Model files are UTF-8 text. libfyaml 0.7.12 (Debian 12) loops forever on
 * some invalid UTF-8 (e.g. "%m\xb9" in a directive, found by tests/fuzz), so
 * bytes are checked before it sees them: the first bad one is reported. */
static int check_utf8(csub_context *ctx, FILE *fp, const char *file)
{
  int line = 1, col = 1, c;
  while ((c = getc(fp)) != EOF) {
    int more = c < 0x80             ? 0
               : (c & 0xe0) == 0xc0 ? 1
               : (c & 0xf0) == 0xe0 ? 2
               : (c & 0xf8) == 0xf0 ? 3
                                    : -1;
    int bad = more < 0 || c == 0xc0 || c == 0xc1 || c > 0xf4;
    for (int k = 0; k < more && !bad; k++) {
      int d = getc(fp);
      bad = d == EOF || (d & 0xc0) != 0x80;
      if (k == 0 && !bad) /* overlong forms, surrogates, beyond U+10FFFF (RFC 3629) */
        bad = (c == 0xe0 && d < 0xa0) || (c == 0xed && d >= 0xa0) || (c == 0xf0 && d < 0x90) ||
              (c == 0xf4 && d >= 0x90);
    }
    if (bad || c == 0) {
      csub_model_location loc = {file, line, col};
      return io_fail(ctx, &loc, NULL, "byte 0x%02x is not UTF-8 text (expected a UTF-8 text file)",
                     c);
    }
    if (c == '\n')
      line++, col = 1;
    else
      col++;
  }
  return CSUB_OK;
}

int ytree_load_file(csub_context *ctx, yfiles *files, const char *path,
                    const csub_model_location *from, const char *from_field, ynode **out)
{
  *out = NULL;
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    int err = errno;
    if (from) return io_fail(ctx, from, from_field, "cannot read '%s': %s", path, strerror(err));
    return CSUB_ERROR(ctx, CSUB_EINPUT, "%s: cannot read the model file: %s", path, strerror(err));
  }
  ybuild b;
  memset(&b, 0, sizeof b);
  b.ctx = ctx;
  b.file = yfiles_add(files, path);
  int utf8 = b.file ? check_utf8(ctx, fp, b.file) : CSUB_ENOMEM;
  fclose(fp);
  if (utf8 != CSUB_OK) return utf8;

  int st = CSUB_OK;
  struct fy_diag *diag = NULL;
  struct fy_parser *fyp = NULL;
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = NULL; /* never print: errors are collected and reformatted */
  dcfg.output_fn = NULL;
  dcfg.colorize = false;
  diag = fy_diag_create(&dcfg);
  if (diag == NULL) return CSUB_ENOMEM;
  fy_diag_set_collect_errors(diag, true);
  struct fy_parse_cfg pcfg;
  memset(&pcfg, 0, sizeof pcfg);
  /* Duplicate keys are detected by us, to name the first definition. */
  pcfg.flags = FYPCF_QUIET | FYPCF_DEFAULT_VERSION_1_2 | FYPCF_ALLOW_DUPLICATE_KEYS;
  pcfg.diag = diag;
  fyp = fy_parser_create(&pcfg);
  if (fyp == NULL) {
    st = CSUB_ENOMEM;
    goto done;
  }
  if (fy_parser_set_input_file(fyp, path) != 0) {
    st = io_fail(ctx, from, from_field, "cannot read '%s'", path);
    goto done;
  }
  struct fy_event *ev;
  while (st == CSUB_OK && (ev = fy_parser_parse(fyp)) != NULL) {
    switch (ev->type) {
    case FYET_SCALAR:
    case FYET_ALIAS:
      st = yb_scalar_or_alias(&b, ev);
      break;
    case FYET_MAPPING_START:
    case FYET_SEQUENCE_START:
      st = yb_open(&b, ev);
      break;
    case FYET_MAPPING_END:
    case FYET_SEQUENCE_END:
      yb_close(&b);
      break;
    default:
      break;
    }
    fy_parser_event_free(fyp, ev);
  }
  if (st == CSUB_OK && fy_parser_get_stream_error(fyp)) {
    void *it = NULL;
    struct fy_diag_error *de = fy_diag_errors_iterate(diag, &it);
    csub_model_location loc = {b.file, de ? de->line : 1, de ? de->column : 1};
    st = io_fail(ctx, &loc, yb_field(&b), "YAML syntax error: %s (expected valid YAML)",
                 de && de->msg ? de->msg : "unknown error");
  }
done:
  yb_release(&b);
  if (fyp) fy_parser_destroy(fyp);
  fy_diag_destroy(diag);
  if (st != CSUB_OK) {
    ynode_free(b.root);
    return st;
  }
  *out = b.root;
  return CSUB_OK;
}
