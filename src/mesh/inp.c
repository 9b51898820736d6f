/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reader of Abaqus / CalculiX input decks (.inp): nodes, S4/S4R shells or B31 beams,
 * node and element sets, shell sections. Materials, supports, loads and steps are the
 * model file's business: those keywords are skipped with a notice. */
#define _POSIX_C_SOURCE 200809L /* strdup, strncasecmp */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "mesh/mesh_impl.h"

enum { MAX_FIELDS = 32, MAX_SKIPPED = 24 };

typedef struct id_line {
  long long id;
  long line;
} id_line;

typedef struct inp_set {
  char *name;
  int elem; /* 1 element set, 0 node set */
  id_line *ids;
  size_t n, cap;
} inp_set;

typedef struct deck {
  csub_context *ctx;
  const char *path;
  char *buf;
  size_t len, pos;
  long line, next_line; /* line of the current text, of the next one */
  char *text;           /* the current line, NUL-terminated in buf */
  int pending;          /* text is a keyword line a data loop stopped at, not yet taken */
  /* nodes, elements (their node numbers, stride 4), sets, sections */
  size_t n_nodes, cap_nodes, n_elem, cap_elem;
  long long *ntag, *etag, *econn;
  long *nline, *eline;
  csub_real *xyz;
  int npe;
  long npe_line;
  inp_set *sets;
  int n_sets, cap_sets;
  csub_mesh_section *sec;
  int n_sec, cap_sec;
  char skipped[MAX_SKIPPED][40];
  int n_skipped;
} deck;

static int fail(deck *d, long line, const char *what, const char *expected)
{
  return CSUB_ERROR(d->ctx, CSUB_EINPUT, "%s:%ld: %s (expected %s)", d->path, line, what, expected);
}

static int oom(deck *d) { return CSUB_ERROR(d->ctx, CSUB_ENOMEM, "%s: out of memory", d->path); }

/* Grow *p (elements of size sz) to hold at least n + 1 of them. */
static int grow(void **p, size_t *cap, size_t n, size_t sz)
{
  if (n < *cap) return 0;
  size_t c = *cap ? 2 * *cap : 64;
  void *q = realloc(*p, c * sz);
  if (q == NULL) return 1;
  *p = q;
  *cap = c;
  return 0;
}

/* The next line that is neither blank nor a ** comment into d->text (trailing blanks
 * and CR removed); 0 at the end of the file. */
static int next_line(deck *d)
{
  if (d->pending) {
    d->pending = 0;
    return 1;
  }
  while (d->pos < d->len) {
    char *s = d->buf + d->pos, *nl = memchr(s, '\n', d->len - d->pos);
    size_t n = nl ? (size_t)(nl - s) : d->len - d->pos;
    d->pos += n + (nl != NULL);
    d->line = d->next_line++;
    s[n] = '\0'; /* the buffer has one spare byte past the end */
    while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
    while (*s == ' ' || *s == '\t') s++;
    if (*s == '\0' || (s[0] == '*' && s[1] == '*')) continue;
    d->text = s;
    return 1;
  }
  return 0;
}

/* Split the current line at commas into trimmed fields (in place). */
static int split(char *s, char **f)
{
  int n = 0;
  for (;;) {
    while (*s == ' ' || *s == '\t') s++;
    char *c = strchr(s, ',');
    if (c) *c = '\0';
    char *e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t')) *--e = '\0';
    if (n < MAX_FIELDS) f[n++] = s;
    if (c == NULL) return n;
    s = c + 1;
  }
}

static int to_int(const char *s, long long *v)
{
  char *end = NULL;
  errno = 0;
  *v = strtoll(s, &end, 10);
  return end != s && *end == '\0' && errno != ERANGE;
}

static int to_real(const char *s, csub_real *v)
{
  char copy[64], *end = NULL;
  size_t n = strlen(s);
  if (n == 0 || n >= sizeof copy) return 0;
  for (size_t i = 0; i <= n; i++) /* Fortran exponents: 1.5D3 */
    copy[i] = (s[i] == 'd' || s[i] == 'D') ? 'e' : s[i];
  *v = strtod(copy, &end);
  return end != copy && *end == '\0' && isfinite(*v);
}

/* A keyword line: its name upper-cased (blanks kept: "SHELL SECTION") and its
 * NAME=value parameters (names upper-cased, values as written). */
typedef struct keyword {
  char name[40];
  int n;
  char *key[MAX_FIELDS], *value[MAX_FIELDS];
} keyword;

static void parse_keyword(char *text, keyword *k)
{
  char *f[MAX_FIELDS];
  int n = split(text + 1, f);
  snprintf(k->name, sizeof k->name, "%s", f[0]);
  for (char *c = k->name; *c; c++) *c = (char)toupper((unsigned char)*c);
  k->n = 0;
  for (int i = 1; i < n; i++) {
    char *eq = strchr(f[i], '=');
    char *v = "";
    if (eq) {
      *eq = '\0';
      v = eq + 1;
      while (*v == ' ') v++;
      char *e = f[i] + strlen(f[i]);
      while (e > f[i] && e[-1] == ' ') *--e = '\0';
    }
    for (char *c = f[i]; *c; c++) *c = (char)toupper((unsigned char)*c);
    k->key[k->n] = f[i];
    k->value[k->n++] = v;
  }
}

static const char *param(const keyword *k, const char *name)
{
  for (int i = 0; i < k->n; i++)
    if (strcmp(k->key[i], name) == 0) return k->value[i];
  return NULL;
}

/* A required NAME=value parameter. */
static int need(deck *d, const keyword *k, const char *name, const char **v)
{
  *v = param(k, name);
  if (*v && **v) return CSUB_OK;
  char what[96], expected[96];
  snprintf(what, sizeof what, "*%s without %s=", k->name, name);
  snprintf(expected, sizeof expected, "*%s, %s=...", k->name, name);
  return fail(d, d->line, what, expected);
}

/* The set of this name and kind, created if absent (Abaqus names are case-insensitive;
 * the first spelling is kept). */
static int find_set(deck *d, const char *name, int elem, int create, inp_set **out)
{
  for (int i = 0; i < d->n_sets; i++)
    if (d->sets[i].elem == elem && strcasecmp(d->sets[i].name, name) == 0) {
      *out = &d->sets[i];
      return CSUB_OK;
    }
  *out = NULL;
  if (!create) return CSUB_OK;
  size_t cap = (size_t)d->cap_sets;
  if (grow((void **)&d->sets, &cap, (size_t)d->n_sets, sizeof *d->sets)) return oom(d);
  d->cap_sets = (int)cap;
  inp_set *s = &d->sets[d->n_sets];
  memset(s, 0, sizeof *s);
  s->elem = elem;
  if ((s->name = strdup(name)) == NULL) return oom(d);
  d->n_sets++;
  *out = s;
  return CSUB_OK;
}

static int set_add(deck *d, inp_set *s, long long id)
{
  if (grow((void **)&s->ids, &s->cap, s->n, sizeof *s->ids)) return oom(d);
  s->ids[s->n++] = (id_line){id, d->line};
  return CSUB_OK;
}

/* Is the next line a data line? Reads it if so; a keyword line is kept for the main
 * loop (d->pending). */
static int data_line(deck *d)
{
  if (!next_line(d)) return 0;
  if (d->text[0] != '*') return 1;
  d->pending = 1;
  return 0;
}

static int read_node(deck *d, const keyword *k)
{
  const char *nset = param(k, "NSET");
  inp_set *s = NULL;
  int rc = nset && *nset ? find_set(d, nset, 0, 1, &s) : CSUB_OK;
  const char *expected = "node number, x, y[, z]";
  while (rc == CSUB_OK && data_line(d)) {
    char *f[MAX_FIELDS];
    int n = split(d->text, f);
    long long id;
    csub_real x[3] = {0, 0, 0};
    if (n < 3 || n > 4) return fail(d, d->line, "a node needs 2 or 3 coordinates", expected);
    if (!to_int(f[0], &id) || id < 1) return fail(d, d->line, "bad node number", expected);
    for (int i = 1; i < n; i++)
      if (!to_real(f[i], &x[i - 1])) return fail(d, d->line, "non-numeric coordinate", expected);
    if (grow((void **)&d->ntag, &d->cap_nodes, d->n_nodes, sizeof *d->ntag)) return oom(d);
    long *t = realloc(d->nline, d->cap_nodes * sizeof *d->nline);
    if (t == NULL) return oom(d);
    d->nline = t;
    csub_real *p = realloc(d->xyz, d->cap_nodes * 3 * sizeof *d->xyz);
    if (p == NULL) return oom(d);
    d->xyz = p;
    d->ntag[d->n_nodes] = id;
    d->nline[d->n_nodes] = d->line;
    memcpy(d->xyz + 3 * d->n_nodes, x, sizeof x);
    d->n_nodes++;
    if (s) rc = set_add(d, s, id);
  }
  return rc;
}

static int element_nodes(deck *d, const keyword *k, int *npe)
{
  const char *type;
  int rc = need(d, k, "TYPE", &type);
  if (rc) return rc;
  char t[16];
  snprintf(t, sizeof t, "%s", type);
  for (char *c = t; *c; c++) *c = (char)toupper((unsigned char)*c);
  if (strcmp(t, "S4") == 0 || strcmp(t, "S4R") == 0)
    *npe = 4;
  else if (strcmp(t, "B31") == 0)
    *npe = 2;
  else if (t[0] == 'S' && (t[1] == '3' || strncmp(t, "STRI", 4) == 0))
    return fail(d, d->line,
                "triangular shells are not supported (the shell element is a 4-node "
                "quadrilateral)",
                "TYPE=S4 or S4R: mesh with quadrilaterals");
  else {
    char what[96];
    snprintf(what, sizeof what, "element type %s is not supported", type);
    return fail(d, d->line, what, "TYPE=S4, S4R (4-node shells) or B31 (2-node beams)");
  }
  if (d->npe && d->npe != *npe)
    return fail(d, d->line, "shells and beams in one deck",
                "one element family per mesh (one substructure each)");
  if (!d->npe) d->npe_line = d->line;
  d->npe = *npe;
  return CSUB_OK;
}

static int read_element(deck *d, const keyword *k)
{
  int npe = 0, rc = element_nodes(d, k, &npe);
  if (rc) return rc;
  const char *elset = param(k, "ELSET");
  inp_set *s = NULL;
  if (elset && *elset && (rc = find_set(d, elset, 1, 1, &s))) return rc;
  const char *expected =
      npe == 4 ? "element number and 4 node numbers" : "element number and 2 node numbers";
  while (rc == CSUB_OK && data_line(d)) {
    long long v[6];
    int got = 0;
    long first = d->line;
    for (;;) { /* a line ending in a comma continues on the next one */
      char *f[MAX_FIELDS];
      size_t len = strlen(d->text);
      int more = len > 0 && d->text[len - 1] == ',';
      if (more) d->text[len - 1] = '\0';
      int n = split(d->text, f);
      for (int i = 0; i < n; i++) {
        if (got == 1 + npe) return fail(d, d->line, "too many node numbers", expected);
        if (!to_int(f[i], &v[got]) || v[got] < 1)
          return fail(d, d->line, "bad element or node number", expected);
        got++;
      }
      if (!more) break;
      if (!data_line(d)) return fail(d, d->line, "continuation line missing", expected);
    }
    if (got != 1 + npe) return fail(d, first, "too few node numbers", expected);
    if (grow((void **)&d->etag, &d->cap_elem, d->n_elem, sizeof *d->etag)) return oom(d);
    long *l = realloc(d->eline, d->cap_elem * sizeof *d->eline);
    if (l == NULL) return oom(d);
    d->eline = l;
    long long *c = realloc(d->econn, d->cap_elem * 4 * sizeof *d->econn);
    if (c == NULL) return oom(d);
    d->econn = c;
    d->etag[d->n_elem] = v[0];
    d->eline[d->n_elem] = first;
    memcpy(d->econn + 4 * d->n_elem, v + 1, (size_t)npe * sizeof *v);
    d->n_elem++;
    if (s) rc = set_add(d, s, v[0]);
  }
  return rc;
}

static int read_set(deck *d, const keyword *k, int elem)
{
  const char *name;
  int rc = need(d, k, elem ? "ELSET" : "NSET", &name);
  if (rc) return rc;
  int generate = param(k, "GENERATE") != NULL;
  inp_set *s;
  if ((rc = find_set(d, name, elem, 1, &s))) return rc;
  int idx = (int)(s - d->sets); /* d->sets may move while other sets are looked up */
  while (rc == CSUB_OK && data_line(d)) {
    char *f[MAX_FIELDS];
    size_t len = strlen(d->text);
    if (len > 0 && d->text[len - 1] == ',') d->text[len - 1] = '\0';
    int n = split(d->text, f);
    if (generate) {
      long long a, b, c = 1;
      const char *expected = "first, last[, increment] with 1 <= first <= last, increment >= 1";
      if (n < 2 || n > 3 || !to_int(f[0], &a) || !to_int(f[1], &b) ||
          (n == 3 && !to_int(f[2], &c)) || a < 1 || b < a || c < 1)
        return fail(d, d->line, "bad GENERATE line", expected);
      if ((b - a) / c > (long long)d->len)
        return fail(d, d->line, "GENERATE range larger than the deck allows", expected);
      for (long long id = a; id <= b && rc == CSUB_OK; id += c) rc = set_add(d, &d->sets[idx], id);
      continue;
    }
    for (int i = 0; i < n && rc == CSUB_OK; i++) {
      long long id;
      if (f[i][0] == '\0') continue;
      if (to_int(f[i], &id)) {
        if (id < 1) return fail(d, d->line, "bad number", "numbers >= 1 or set names");
        rc = set_add(d, &d->sets[idx], id);
        continue;
      }
      inp_set *o; /* the name of an earlier set of the same kind */
      if ((rc = find_set(d, f[i], elem, 0, &o))) return rc;
      if (o == NULL || o == &d->sets[idx]) {
        char what[128];
        snprintf(what, sizeof what, "unknown %s set '%s'", elem ? "element" : "node", f[i]);
        return fail(d, d->line, what, "numbers or the name of a set defined above");
      }
      for (size_t j = 0; j < o->n && rc == CSUB_OK; j++)
        rc = set_add(d, &d->sets[idx], o->ids[j].id);
    }
  }
  return rc;
}

static int read_shell_section(deck *d, const keyword *k)
{
  const char *elset, *material, *offset = param(k, "OFFSET");
  int rc;
  if ((rc = need(d, k, "ELSET", &elset)) || (rc = need(d, k, "MATERIAL", &material))) return rc;
  csub_real off = 0;
  if (offset && (!to_real(offset, &off) || off != 0))
    return fail(d, d->line, "a shell offset is not supported", "OFFSET=0 (mid-surface nodes)");
  long line = d->line;
  csub_real t = 0;
  char *f[MAX_FIELDS];
  if (!data_line(d))
    return fail(d, line, "*SHELL SECTION without its thickness line",
                "the thickness on the next line");
  split(d->text, f);
  if (!to_real(f[0], &t) || t <= 0)
    return fail(d, d->line, "bad shell thickness", "a thickness > 0 as the line's first field");
  size_t cap = (size_t)d->cap_sec;
  if (grow((void **)&d->sec, &cap, (size_t)d->n_sec, sizeof *d->sec)) return oom(d);
  d->cap_sec = (int)cap;
  csub_mesh_section *s = &d->sec[d->n_sec++];
  s->elset = strdup(elset);
  s->material = strdup(material);
  s->thickness = t;
  s->line = line;
  if (!s->elset || !s->material) return oom(d);
  while (data_line(d)) { /* integration points and the like: not used */
  }
  return CSUB_OK;
}

/* A keyword this reader does not use: its data lines skipped, its name kept for the
 * one notice after the deck is read. */
static void skip_keyword(deck *d, const keyword *k)
{
  while (data_line(d)) {
  }
  if (strcmp(k->name, "HEADING") == 0) return;
  for (int i = 0; i < d->n_skipped; i++)
    if (strcmp(d->skipped[i], k->name) == 0) return;
  if (d->n_skipped < MAX_SKIPPED) snprintf(d->skipped[d->n_skipped++], 40, "%s", k->name);
}

static void note_skipped(const deck *d)
{
  if (d->n_skipped == 0) return;
  char list[MAX_SKIPPED * 42] = "";
  size_t used = 0;
  for (int i = 0; i < d->n_skipped; i++)
    used +=
        (size_t)snprintf(list + used, sizeof list - used, "%s*%s", i ? ", " : "", d->skipped[i]);
  csub_log(d->ctx, 1,
           "mesh: %s: skipped %s (the deck gives the mesh, its sets and shell sections; "
           "materials, supports and loads come from the model file)",
           d->path, list);
}

static int parse(deck *d)
{
  int rc = CSUB_OK, any = 0;
  while (rc == CSUB_OK && next_line(d)) {
    if (d->text[0] != '*')
      return fail(d, d->line,
                  any ? "data line after a keyword that takes none"
                      : "data line before any keyword",
                  "a keyword line starting with *");
    any = 1;
    keyword k;
    parse_keyword(d->text, &k);
    if (strcmp(k.name, "NODE") == 0)
      rc = read_node(d, &k);
    else if (strcmp(k.name, "ELEMENT") == 0)
      rc = read_element(d, &k);
    else if (strcmp(k.name, "NSET") == 0)
      rc = read_set(d, &k, 0);
    else if (strcmp(k.name, "ELSET") == 0)
      rc = read_set(d, &k, 1);
    else if (strcmp(k.name, "SHELL SECTION") == 0)
      rc = read_shell_section(d, &k);
    else if (strcmp(k.name, "INCLUDE") == 0)
      rc = fail(d, d->line, "*INCLUDE is not supported", "one deck holding the mesh");
    else
      skip_keyword(d, &k);
  }
  return rc;
}

/* ---- the mesh ---------------------------------------------------------------- */

typedef struct tag_index {
  long long tag;
  csub_index index;
} tag_index;

static int by_tag(const void *pa, const void *pb)
{
  const tag_index *a = pa, *b = pb;
  return a->tag < b->tag ? -1 : (a->tag > b->tag);
}

static csub_index lookup(const tag_index *t, size_t n, long long tag)
{
  tag_index key = {tag, 0};
  const tag_index *k = bsearch(&key, t, n, sizeof key, by_tag);
  return k ? k->index : -1;
}

/* Sorted (number, index) pairs; a number given twice is refused at its second line. */
static int sorted_tags(deck *d, const long long *tag, const long *line, size_t n, const char *what,
                       tag_index **out)
{
  tag_index *t = malloc((n ? n : 1) * sizeof *t);
  if (t == NULL) return oom(d);
  for (size_t i = 0; i < n; i++) t[i] = (tag_index){tag[i], (csub_index)i};
  qsort(t, n, sizeof *t, by_tag);
  for (size_t i = 0; i + 1 < n; i++)
    if (t[i].tag == t[i + 1].tag) {
      csub_index a = t[i].index, b = t[i + 1].index;
      char msg[128], exp[96];
      snprintf(msg, sizeof msg, "%s %lld defined twice", what, t[i].tag);
      snprintf(exp, sizeof exp, "one definition (the first is on line %ld)", line[a < b ? a : b]);
      free(t);
      return fail(d, line[a < b ? b : a], msg, exp);
    }
  *out = t;
  return CSUB_OK;
}

static int add_sets(deck *d, csub_mesh *m, const tag_index *nt, const tag_index *et)
{
  size_t most = d->n_nodes > d->n_elem ? d->n_nodes : d->n_elem;
  csub_index *idx = malloc((most ? most : 1) * sizeof *idx);
  unsigned char *mark = calloc(d->n_nodes ? d->n_nodes : 1, 1);
  int rc = idx && mark ? CSUB_OK : oom(d);
  for (int pass = 0; pass < 2 && rc == CSUB_OK; pass++) /* node sets, then element sets */
    for (int i = 0; i < d->n_sets && rc == CSUB_OK; i++) {
      const inp_set *s = &d->sets[i];
      if (s->elem != pass) continue;
      csub_index n = 0;
      for (size_t j = 0; j < s->n; j++) {
        csub_index k = lookup(s->elem ? et : nt, s->elem ? d->n_elem : d->n_nodes, s->ids[j].id);
        if (k < 0) {
          char what[160];
          snprintf(what, sizeof what, "%s %lld of set '%s' is not defined",
                   s->elem ? "element" : "node", s->ids[j].id, s->name);
          rc =
              fail(d, s->ids[j].line, what, s->elem ? "a number of *ELEMENT" : "a number of *NODE");
          break;
        }
        idx[n++] = k;
      }
      if (rc) break;
      rc = s->elem ? csub_mesh_add_element_set(d->ctx, m, s->name, n, idx)
                   : csub_mesh_add_node_set(d->ctx, m, s->name, n, idx);
      if (rc || !s->elem) continue;
      /* the element set's nodes as a node set of its name, unless one exists */
      csub_index nn;
      const csub_index *ignored;
      if (csub_mesh_node_set(m, s->name, &nn, &ignored) == CSUB_OK) continue;
      memset(mark, 0, d->n_nodes);
      for (csub_index j = 0; j < n; j++)
        for (int a = 0; a < m->npe; a++) mark[m->conn[(size_t)idx[j] * m->npe + a]] = 1;
      nn = 0;
      for (size_t v = 0; v < d->n_nodes; v++)
        if (mark[v]) idx[nn++] = (csub_index)v;
      rc = csub_mesh_add_node_set(d->ctx, m, s->name, nn, idx);
    }
  free(idx);
  free(mark);
  return rc;
}

static int build(deck *d, csub_mesh **out)
{
  if (d->n_elem == 0 || d->n_nodes == 0)
    return fail(d, d->line, "no elements or no nodes in the deck",
                "*NODE and *ELEMENT, TYPE=S4, S4R or B31");
  tag_index *nt = NULL, *et = NULL;
  csub_mesh *m = NULL;
  long long *ntag = NULL, *etag = NULL;
  int rc = sorted_tags(d, d->ntag, d->nline, d->n_nodes, "node", &nt);
  if (rc == CSUB_OK) rc = sorted_tags(d, d->etag, d->eline, d->n_elem, "element", &et);
  if (rc == CSUB_OK)
    rc = csub_mesh_alloc(d->ctx, d->npe == 4 ? CSUB_ELEMENT_QUAD4 : CSUB_ELEMENT_LINE2,
                         (csub_index)d->n_nodes, (csub_index)d->n_elem, &m);
  if (rc) goto done;
  memcpy(m->xyz, d->xyz, d->n_nodes * 3 * sizeof *d->xyz);
  for (size_t e = 0; e < d->n_elem && rc == CSUB_OK; e++)
    for (int a = 0; a < d->npe; a++) {
      long long tag = d->econn[4 * e + a];
      csub_index k = lookup(nt, d->n_nodes, tag);
      if (k < 0) {
        char what[128];
        snprintf(what, sizeof what, "element %lld: node %lld is not defined", d->etag[e], tag);
        rc = fail(d, d->eline[e], what, "a number of *NODE");
        break;
      }
      m->conn[e * (size_t)d->npe + (size_t)a] = k;
    }
  if (rc == CSUB_OK) rc = add_sets(d, m, nt, et);
  for (int i = 0; i < d->n_sec && rc == CSUB_OK; i++) {
    csub_index n;
    const csub_index *ignored;
    if (csub_mesh_element_set(m, d->sec[i].elset, &n, &ignored) != CSUB_OK) {
      char what[128];
      snprintf(what, sizeof what, "*SHELL SECTION on unknown element set '%s'", d->sec[i].elset);
      rc = fail(d, d->sec[i].line, what, "ELSET= naming an *ELSET or *ELEMENT, ELSET=");
    }
  }
  if (rc == CSUB_OK && d->n_sec > 0 && d->npe != 4)
    rc = fail(d, d->sec[0].line, "*SHELL SECTION in a deck of beams", "S4 or S4R elements");
  if (rc) goto done;
  ntag = malloc(d->n_nodes * sizeof *ntag);
  etag = malloc(d->n_elem * sizeof *etag);
  if (!ntag || !etag) {
    free(ntag);
    free(etag);
    rc = oom(d);
    goto done;
  }
  memcpy(ntag, d->ntag, d->n_nodes * sizeof *ntag);
  memcpy(etag, d->etag, d->n_elem * sizeof *etag);
  if ((rc = csub_mesh_set_source(d->ctx, m, d->path, ntag, etag))) goto done;
  m->sections = d->sec; /* taken over */
  m->n_sections = d->n_sec;
  d->sec = NULL;
  d->n_sec = 0;
  *out = m;
  m = NULL;
done:
  csub_mesh_free(&m);
  free(nt);
  free(et);
  return rc;
}

int csub_mesh_read_inp(csub_context *ctx, const char *path, csub_mesh **out)
{
  if (out == NULL || path == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "inp: NULL path or output pointer");
  *out = NULL;
  deck d;
  memset(&d, 0, sizeof d);
  d.ctx = ctx;
  d.path = path;
  d.next_line = 1;
  int rc = csub_mesh_read_text(ctx, path, &d.buf, &d.len);
  if (rc == CSUB_OK) rc = parse(&d);
  if (rc == CSUB_OK) rc = build(&d, out);
  if (rc == CSUB_OK) note_skipped(&d);
  for (int i = 0; i < d.n_sets; i++) {
    free(d.sets[i].name);
    free(d.sets[i].ids);
  }
  for (int i = 0; i < d.n_sec; i++) {
    free(d.sec[i].elset);
    free(d.sec[i].material);
  }
  free(d.sets);
  free(d.sec);
  free(d.ntag);
  free(d.nline);
  free(d.xyz);
  free(d.etag);
  free(d.eline);
  free(d.econn);
  free(d.buf);
  return rc;
}
