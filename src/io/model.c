/* SPDX-License-Identifier: GPL-3.0-or-later */
/* csub_model_load: includes, parameters, section readers, hash; csub_model_free. */
#define _XOPEN_SOURCE 700 /* strdup, realpath */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/diag.h"
#include "io/params.h"
#include "io/reader.h"

#define MAX_INCLUDE_DEPTH 32

typedef struct ichain {
  char *real[MAX_INCLUDE_DEPTH]; /* canonical paths of the files being loaded */
  const char *shown[MAX_INCLUDE_DEPTH];
  int depth;
} ichain;

static char *canonical(const char *path)
{
  char *r = realpath(path, NULL);
  return r ? r : strdup(path);
}

/* Load `path`, then its includes (in order, each merged over the previous), then the file itself over them. */
static int load_tree(csub_context *ctx, yfiles *files, const char *path,
                     const csub_model_location *from, const char *from_field, ichain *chain,
                     ynode **out)
{
  *out = NULL;
  char *real = canonical(path);
  if (real == NULL) return CSUB_ENOMEM;
  for (int i = 0; i < chain->depth; i++) {
    if (strcmp(chain->real[i], real) != 0) continue;
    char msg[900];
    size_t used = 0;
    for (int k = i; k < chain->depth; k++)
      used += (size_t)snprintf(msg + used, sizeof msg - used > 0 ? sizeof msg - used : 0, "%s -> ",
                               chain->shown[k]);
    free(real);
    return io_fail(ctx, from, from_field,
                   "include cycle: %s%s (expected no file to include itself)", msg, path);
  }
  if (chain->depth == MAX_INCLUDE_DEPTH) {
    free(real);
    return io_fail(ctx, from, from_field, "includes nested too deeply (at most %d levels)",
                   MAX_INCLUDE_DEPTH);
  }
  ynode *tree = NULL, *result = NULL, *inc = NULL;
  int st = ytree_load_file(ctx, files, path, from, from_field, &tree);
  if (st) {
    free(real);
    return st;
  }
  const char *file = yfiles_add(files, path);
  csub_model_location top = {file, 1, 1};
  if (tree == NULL && (tree = ynode_new(Y_MAP, &top)) == NULL) st = CSUB_ENOMEM;
  if (st == CSUB_OK && tree->kind != Y_MAP)
    st = io_fail(ctx, &tree->loc, NULL, "expected a mapping of key: value at the top level, got %s",
                 ynode_kind_name(tree));
  if (st == CSUB_OK && (result = ynode_new(Y_MAP, &top)) == NULL) st = CSUB_ENOMEM;
  if (st) goto fail;
  chain->real[chain->depth] = real;
  chain->shown[chain->depth] = file;
  chain->depth++;
  inc = ymap_take(tree, "include");
  if (inc && inc->kind == Y_MAP)
    st = io_fail(ctx, &inc->loc, "include", "expected a file name or a list of file names, got %s",
                 ynode_kind_name(inc));
  size_t n_inc = inc == NULL ? 0 : inc->kind == Y_SCALAR ? 1 : inc->n;
  for (size_t i = 0; i < n_inc && st == CSUB_OK; i++) {
    const ynode *item = inc->kind == Y_SCALAR ? inc : inc->e[i].val;
    char field[64], target[CSUB_MODEL_PATH_MAX];
    snprintf(field, sizeof field, inc->kind == Y_SCALAR ? "include" : "include[%zu]", i);
    if (item->kind != Y_SCALAR || item->text[0] == '\0') {
      st = io_fail(ctx, &item->loc, field, "expected a file name, got %s", ynode_kind_name(item));
      break;
    }
    if (sch_resolve_path(path, item->text, target, sizeof target)) {
      st = io_fail(ctx, &item->loc, field, "path too long");
      break;
    }
    ynode *sub = NULL;
    st = load_tree(ctx, files, target, &item->loc, field, chain, &sub);
    if (st == CSUB_OK) st = ytree_merge(result, sub);
  }
  chain->depth--;
  if (st == CSUB_OK) {
    st = ytree_merge(result, tree);
    tree = NULL;
  }
  if (st) goto fail;
  ynode_free(inc);
  free(real);
  *out = result;
  return CSUB_OK;
fail:
  ynode_free(inc);
  ynode_free(tree);
  ynode_free(result);
  free(real);
  return st;
}

/* ---- hash of the resolved tree ------------------------------------------- */

static int cmp_entry(const void *a, const void *b)
{
  const yentry *const *x = a, *const *y = b;
  return strcmp((*x)->key, (*y)->key);
}

static void hash_str(sha256_ctx *h, const char *tag, const char *s)
{
  char len[32];
  int k = snprintf(len, sizeof len, "%s%zu:", tag, strlen(s));
  sha256_update(h, len, (size_t)k);
  sha256_update(h, s, strlen(s));
}

static int hash_tree(sha256_ctx *h, const ynode *n)
{
  char buf[64];
  if (n->kind == Y_SCALAR) {
    if (n->is_num) {
      int k = snprintf(buf, sizeof buf, "n%.17g;", n->num);
      sha256_update(h, buf, (size_t)k);
    } else {
      hash_str(h, "s", n->text);
    }
    return CSUB_OK;
  }
  int k = snprintf(buf, sizeof buf, "%c%zu{", n->kind == Y_MAP ? 'm' : 'l', n->n);
  sha256_update(h, buf, (size_t)k);
  if (n->kind == Y_SEQ) {
    for (size_t i = 0; i < n->n; i++) hash_tree(h, n->e[i].val);
  } else if (n->n > 0) {
    const yentry **sorted = malloc(n->n * sizeof *sorted);
    if (sorted == NULL) return CSUB_ENOMEM;
    for (size_t i = 0; i < n->n; i++) sorted[i] = &n->e[i];
    qsort(sorted, n->n, sizeof *sorted, cmp_entry);
    int st = CSUB_OK;
    for (size_t i = 0; i < n->n && st == CSUB_OK; i++) {
      hash_str(h, "k", sorted[i]->key);
      st = hash_tree(h, sorted[i]->val);
    }
    free(sorted);
    if (st) return st;
  }
  sha256_update(h, "}", 1);
  return CSUB_OK;
}

/* ---- the model ---------------------------------------------------------- */

static int read_name(mreader *r, const ynode *root, const char *path)
{
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  char stem[CSUB_MODEL_NAME_MAX];
  const char *dot = strrchr(base, '.');
  size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
  snprintf(stem, sizeof stem, "%.*s", (int)(len < sizeof stem - 1 ? len : sizeof stem - 1), base);
  return sch_str(r, root, "", "name", 0, stem, r->m->name, sizeof r->m->name);
}

int csub_model_load(csub_context *ctx, const char *path, int n_overrides,
                    const char *const *overrides, csub_model **out)
{
  static const char *const top_keys[] = {
      "name",    "description",  "parameters", "materials", "substructures", "nodes",  "joints",
      "motions", "point_masses", "loads",      "gravity",   "damping",       "solver", "outputs"};
  if (out == NULL) return CSUB_EINVAL;
  *out = NULL;
  if (path == NULL || n_overrides < 0 || (n_overrides > 0 && overrides == NULL))
    return CSUB_ERROR(ctx, CSUB_EINVAL, "csub_model_load: NULL path or overrides");
  yfiles files = {0};
  ynode *root = NULL;
  ichain chain;
  chain.depth = 0;
  sha256_ctx hash;
  sha256_init(&hash);
  csub_model *m = calloc(1, sizeof *m);
  int st = m ? CSUB_OK : CSUB_ENOMEM;
  if (st == CSUB_OK && (m->path = strdup(path)) == NULL) st = CSUB_ENOMEM;
  if (st == CSUB_OK) st = load_tree(ctx, &files, path, NULL, NULL, &chain, &root);
  if (st == CSUB_OK) st = params_apply(ctx, root, n_overrides, overrides, &files, m);
  mreader r = {ctx, m, &files, &hash};
  if (st == CSUB_OK) st = sch_keys(&r, root, "", top_keys, SCH_N(top_keys));
  if (st == CSUB_OK) st = read_name(&r, root, path);
  if (st == CSUB_OK) st = read_materials(&r, root);
  if (st == CSUB_OK) st = read_nodes(&r, root);
  if (st == CSUB_OK) st = read_motions(&r, root);
  if (st == CSUB_OK) st = read_substructures(&r, root);
  if (st == CSUB_OK) st = read_joints(&r, root);
  if (st == CSUB_OK) st = read_point_masses(&r, root);
  if (st == CSUB_OK) st = read_loads(&r, root);
  if (st == CSUB_OK) st = read_reduction_refs(&r, root);
  if (st == CSUB_OK) st = read_environment(&r, root);
  if (st == CSUB_OK) st = read_solver(&r, root);
  if (st == CSUB_OK) st = read_outputs(&r, root);
  if (st == CSUB_OK) st = hash_tree(&hash, root);
  if (m) {
    m->n_files_ = files.n;
    m->files_ = files.names;
  } else {
    yfiles_free(&files);
  }
  ynode_free(root);
  if (st != CSUB_OK) {
    if (st == CSUB_ENOMEM) CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory while loading", path);
    csub_model_free(&m);
    return st;
  }
  sha256_hex(&hash, m->hash);
  csub_log(ctx, 2, "model: name = %s, hash = %s", m->name, m->hash);
  *out = m;
  return CSUB_OK;
}

void csub_model_free(csub_model **model)
{
  if (model == NULL || *model == NULL) return;
  csub_model *m = *model;
  for (int i = 0; i < m->n_parameters; i++) free(m->parameters[i].string);
  free(m->parameters);
  free(m->materials);
  for (int i = 0; i < m->n_substructures; i++) {
    free(m->substructures[i].bcs);
    free(m->substructures[i].interfaces);
  }
  free(m->substructures);
  free(m->nodes);
  free(m->joints);
  for (int i = 0; i < m->n_motions; i++) {
    free(m->motions[i].time);
    free(m->motions[i].value);
  }
  free(m->motions);
  free(m->point_masses);
  for (int i = 0; i < m->n_load_cases; i++) free(m->load_cases[i].items);
  free(m->load_cases);
  free(m->outputs.quantities);
  for (int i = 0; i < m->n_files_; i++) free(m->files_[i]);
  free(m->files_);
  free(m->path);
  free(m);
  *model = NULL;
}

int csub_model_parameter(const csub_model *model, const char *name, const csub_model_param **out)
{
  if (out) *out = NULL;
  if (model == NULL || name == NULL || out == NULL) return CSUB_EINVAL;
  for (int i = 0; i < model->n_parameters; i++)
    if (strcmp(model->parameters[i].name, name) == 0) {
      *out = &model->parameters[i];
      return CSUB_OK;
    }
  return CSUB_ENOTFOUND;
}

void csub_model_hash(const csub_model *model, char out[65])
{
  if (model == NULL) {
    memset(out, '0', 64);
    out[64] = '\0';
    return;
  }
  memcpy(out, model->hash, 65);
}
