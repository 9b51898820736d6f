/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: a small YAML tree with source locations, built from libfyaml's events. */
#ifndef CSUB_IO_YTREE_H
#define CSUB_IO_YTREE_H
#include <stddef.h>

#include "corosub/model.h"

typedef enum ykind { Y_SCALAR = 0, Y_MAP, Y_SEQ } ykind;

typedef struct ynode ynode;
typedef struct yentry {
  char *key;                   /* NULL for sequence items */
  csub_model_location key_loc; /* the key (or the item itself for sequences) */
  ynode *val;
} yentry;

struct ynode {
  ykind kind;
  csub_model_location loc;  /* start of the node */
  csub_model_location kloc; /* key that introduced it (own loc for items and root) */
  /* scalars */
  char *text;
  int quoted; /* 1 for quoted/literal/folded scalars: never a number */
  int is_num; /* set by number inference and parameter substitution */
  double num;
  int param; /* 1 + index of the parameter a $name/${} value came from, 0 if none */
  /* maps and sequences */
  size_t n, cap;
  yentry *e;
};

/* Interned file names, owned by the model; locations point into them. */
typedef struct yfiles {
  int n, cap;
  char **names;
} yfiles;

/* Intern `name`; returns the stored copy or NULL on ENOMEM. */
const char *yfiles_add(yfiles *f, const char *name);
void yfiles_free(yfiles *f);

/*
 * Parse `path` into a tree. `shown` is the name used in messages (the path as
 * given). An empty file gives *out == NULL. Errors (unreadable file, YAML
 * syntax, duplicate keys) are recorded in ctx as "file:line:col: path: msg";
 * `from` (may be NULL) is where the file was named, for unreadable files.
 */
int ytree_load_file(csub_context *ctx, yfiles *files, const char *path,
                    const csub_model_location *from, const char *from_field, ynode **out);

ynode *ynode_new(ykind kind, const csub_model_location *loc);
void ynode_free(ynode *n);
ynode *ynode_copy(const ynode *n);
/* Append to a map (key != NULL) or sequence; takes ownership of val. */
int ynode_append(ynode *parent, const char *key, const csub_model_location *key_loc, ynode *val);
/* Value of `key` in a map, NULL if absent or if m is not a map. */
ynode *ymap_get(const ynode *m, const char *key);
yentry *ymap_entry(const ynode *m, const char *key);
/* Remove `key` from map m and return its value (caller owns), NULL if absent. */
ynode *ymap_take(ynode *m, const char *key);
/*
 * Deep merge `over` into `base` (both maps): maps merge recursively, anything
 * else in `over` replaces. Consumes `over`. Returns CSUB_OK or CSUB_ENOMEM.
 */
int ytree_merge(ynode *base, ynode *over);
/* Human name of a node kind for messages ("a mapping", "a list", ...). */
const char *ynode_kind_name(const ynode *n);
#endif
