/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reader of Gmsh .msh 4.1 ASCII files: nodes, quadrangles/lines/points, physical groups as sets. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh/mesh_impl.h"

/* ---- line-oriented tokenizer with file:line messages ---------------------- */

typedef struct reader {
  csub_context *ctx;
  const char *path;
  char *buf;
  size_t len, pos;
  long line; /* 1-based line of the current position */
} reader;

static int fail_at(reader *r, const char *what, const char *expected)
{
  return CSUB_ERROR(r->ctx, CSUB_EINPUT, "%s:%ld: %s (expected %s)", r->path, r->line, what,
                    expected);
}

static int fail_at_line(reader *r, long line, const char *what, const char *expected)
{
  return CSUB_ERROR(r->ctx, CSUB_EINPUT, "%s:%ld: %s (expected %s)", r->path, line, what, expected);
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Move to the first non-blank character of the next non-empty line. */
static int begin_line(reader *r, const char *expected)
{
  while (r->pos < r->len && (is_blank(r->buf[r->pos]) || r->buf[r->pos] == '\n')) {
    if (r->buf[r->pos] == '\n') r->line++;
    r->pos++;
  }
  if (r->pos >= r->len) {
    /* Name the last line of the file, not the empty one after its final newline. */
    long last = r->line - (r->len > 0 && r->buf[r->len - 1] == '\n' && r->line > 1);
    return fail_at_line(r, last, "unexpected end of file (truncated?)", expected);
  }
  return CSUB_OK;
}

/* Next whitespace-separated field on the current line. */
static int field(reader *r, const char **tok, size_t *n, const char *expected)
{
  while (r->pos < r->len && is_blank(r->buf[r->pos])) r->pos++;
  if (r->pos >= r->len) return fail_at(r, "unexpected end of file (truncated?)", expected);
  if (r->buf[r->pos] == '\n') return fail_at(r, "line ends too early", expected);
  size_t start = r->pos;
  while (r->pos < r->len && !is_blank(r->buf[r->pos]) && r->buf[r->pos] != '\n') r->pos++;
  *tok = r->buf + start;
  *n = r->pos - start;
  return CSUB_OK;
}

static int end_line(reader *r, const char *after)
{
  while (r->pos < r->len && is_blank(r->buf[r->pos])) r->pos++;
  if (r->pos >= r->len) return CSUB_OK;
  if (r->buf[r->pos] == '\n') {
    r->pos++;
    r->line++;
    return CSUB_OK;
  }
  size_t start = r->pos, n = 0;
  while (start + n < r->len && !is_blank(r->buf[start + n]) && r->buf[start + n] != '\n' && n < 40)
    n++;
  char what[96], expected[160];
  snprintf(what, sizeof what, "unexpected extra field '%.*s'", (int)n, r->buf + start);
  snprintf(expected, sizeof expected, "end of line after %s", after);
  return fail_at(r, what, expected);
}

static int token_is(const char *tok, size_t n, const char *word)
{
  return n == strlen(word) && memcmp(tok, word, n) == 0;
}

static int field_int(reader *r, long long *value, const char *expected)
{
  const char *tok = "";
  size_t n = 0;
  int status = field(r, &tok, &n, expected);
  if (status) return status;
  char copy[64], *end = NULL;
  if (n < sizeof copy) {
    memcpy(copy, tok, n);
    copy[n] = '\0';
    errno = 0;
    *value = strtoll(copy, &end, 10);
  }
  if (n >= sizeof copy || end == copy || *end != '\0' || errno == ERANGE) {
    char what[96];
    snprintf(what, sizeof what, "non-numeric field '%.*s'", (int)(n < 40 ? n : 40), tok);
    return fail_at(r, what, expected);
  }
  return CSUB_OK;
}

/* A count or tag: an integer in [minimum, maximum]. */
static int field_count(reader *r, long long minimum, long long maximum, long long *value,
                       const char *expected)
{
  int status = field_int(r, value, expected);
  if (status) return status;
  if (*value < minimum || *value > maximum) {
    char what[96];
    snprintf(what, sizeof what, "bad value %lld", *value);
    return fail_at(r, what, expected);
  }
  return CSUB_OK;
}

static int field_real(reader *r, csub_real *value, const char *expected)
{
  const char *tok = "";
  size_t n = 0;
  int status = field(r, &tok, &n, expected);
  if (status) return status;
  char copy[64], *end = NULL;
  if (n < sizeof copy) {
    memcpy(copy, tok, n);
    copy[n] = '\0';
    *value = strtod(copy, &end);
  }
  if (n >= sizeof copy || end == copy || *end != '\0' || !isfinite(*value)) {
    char what[96];
    snprintf(what, sizeof what, "non-numeric field '%.*s'", (int)(n < 40 ? n : 40), tok);
    return fail_at(r, what, expected);
  }
  return CSUB_OK;
}

/* A line holding exactly `word` (a section marker). */
static int expect_marker(reader *r, const char *word)
{
  const char *tok;
  size_t n;
  int status = begin_line(r, word);
  if (!status) status = field(r, &tok, &n, word);
  if (status) return status;
  if (!token_is(tok, n, word)) {
    char what[96];
    snprintf(what, sizeof what, "found '%.*s'", (int)(n < 40 ? n : 40), tok);
    return fail_at(r, what, word);
  }
  return end_line(r, word);
}

/* ---- what the file holds ---------------------------------------------------- */

typedef struct entity {
  int dim;
  long long tag;
  int n_phys;
  long long *phys;
} entity;

typedef struct physical_name {
  int dim;
  long long tag;
  char *name;
} physical_name;

typedef struct node_key {
  long long tag;
  csub_index index;
} node_key;

typedef struct gmsh_file {
  physical_name *names;
  long long n_names;
  entity *entities;
  long long n_entities;
  csub_index n_nodes;
  node_key *keys; /* sorted by tag */
  csub_real *xyz;
  csub_index n_elements;
  signed char *elem_nodes; /* 1, 2 or 4 */
  long long *elem_entity;  /* index into entities, -1 if the entity is unknown */
  signed char *elem_dim;
  long long *elem_tag;   /* Gmsh's element tags, for messages */
  csub_index *elem_conn; /* stride 4, node indices */
} gmsh_file;

static void gmsh_file_free(gmsh_file *g)
{
  for (long long i = 0; i < g->n_names; i++) free(g->names[i].name);
  free(g->names);
  for (long long i = 0; i < g->n_entities; i++) free(g->entities[i].phys);
  free(g->entities);
  free(g->keys);
  free(g->xyz);
  free(g->elem_nodes);
  free(g->elem_entity);
  free(g->elem_dim);
  free(g->elem_tag);
  free(g->elem_conn);
}

static int oom(reader *r) { return CSUB_ERROR(r->ctx, CSUB_ENOMEM, "%s: out of memory", r->path); }

/* A count of records that cannot exceed what the file's size allows. */
static int field_record_count(reader *r, long long *value, const char *expected)
{
  return field_count(r, 0, (long long)r->len, value, expected);
}

/* ---- sections ---------------------------------------------------------------- */

static int read_mesh_format(reader *r)
{
  const char *tok;
  size_t n;
  long long file_type, data_size;
  int status = begin_line(r, "version 4.1");
  if (!status) status = field(r, &tok, &n, "version 4.1");
  if (status) return status;
  if (n >= 1 && (tok[0] == '2' || tok[0] == '1' || tok[0] == '3')) {
    char what[96];
    snprintf(what, sizeof what, "Gmsh format %.*s is not supported", (int)(n < 40 ? n : 40), tok);
    return fail_at(r, what, "version 4.1: export with Mesh.MshFileVersion = 4.1");
  }
  if (!token_is(tok, n, "4.1") && !token_is(tok, n, "4.1.0")) {
    char what[96];
    snprintf(what, sizeof what, "unsupported version '%.*s'", (int)(n < 40 ? n : 40), tok);
    return fail_at(r, what, "version 4.1");
  }
  if ((status = field_int(r, &file_type, "file-type 0 (ASCII)"))) return status;
  if (file_type == 1)
    return fail_at(r, "binary .msh files are not supported",
                   "file-type 0 (ASCII): export with Mesh.Binary = 0");
  if (file_type != 0) return fail_at(r, "unknown file-type", "file-type 0 (ASCII)");
  if ((status = field_int(r, &data_size, "data-size (8)")) ||
      (status = end_line(r, "version, file-type and data-size")))
    return status;
  return expect_marker(r, "$EndMeshFormat");
}

static int read_physical_names(reader *r, gmsh_file *g)
{
  long long count;
  int status;
  if ((status = begin_line(r, "number of physical names")) ||
      (status = field_record_count(r, &count, "number of physical names")) ||
      (status = end_line(r, "the number of physical names")))
    return status;
  if (g->names) return fail_at(r, "second $PhysicalNames section", "one section");
  g->names = calloc((size_t)(count > 0 ? count : 1), sizeof *g->names);
  if (g->names == NULL) return oom(r);
  for (long long i = 0; i < count; i++) {
    long long dim, tag;
    const char *expected = "dimension, tag and \"name\" of a physical group";
    if ((status = begin_line(r, expected)) || (status = field_count(r, 0, 3, &dim, expected)) ||
        (status = field_count(r, 1, (long long)1 << 62, &tag, expected)))
      return status;
    while (r->pos < r->len && is_blank(r->buf[r->pos])) r->pos++;
    if (r->pos >= r->len || r->buf[r->pos] != '"')
      return fail_at(r, "physical name without opening quote", "\"name\"");
    size_t start = ++r->pos;
    while (r->pos < r->len && r->buf[r->pos] != '"' && r->buf[r->pos] != '\n') r->pos++;
    if (r->pos >= r->len || r->buf[r->pos] != '"')
      return fail_at(r, "physical name without closing quote", "\"name\"");
    size_t n = r->pos - start;
    r->pos++;
    if (n == 0) return fail_at(r, "empty physical name", "\"name\"");
    char *name = malloc(n + 1);
    if (name == NULL) return oom(r);
    memcpy(name, r->buf + start, n);
    name[n] = '\0';
    g->names[i] = (physical_name){(int)dim, tag, name};
    g->n_names = i + 1;
    if ((status = end_line(r, "the physical name"))) return status;
  }
  return expect_marker(r, "$EndPhysicalNames");
}

static int read_entities(reader *r, gmsh_file *g)
{
  long long counts[4], total = 0;
  int status;
  const char *head = "numbers of points, curves, surfaces and volumes";
  if ((status = begin_line(r, head))) return status;
  for (int d = 0; d < 4; d++) {
    if ((status = field_record_count(r, &counts[d], head))) return status;
    total += counts[d];
  }
  if ((status = end_line(r, head))) return status;
  if (g->entities) return fail_at(r, "second $Entities section", "one section");
  g->entities = calloc((size_t)(total > 0 ? total : 1), sizeof *g->entities);
  if (g->entities == NULL) return oom(r);
  static const char *const what[4] = {
      "point: tag x y z numPhysicalTags physicalTags",
      "curve: tag minX minY minZ maxX maxY maxZ numPhysicalTags physicalTags "
      "numBoundingPoints pointTags",
      "surface: tag minX minY minZ maxX maxY maxZ numPhysicalTags physicalTags "
      "numBoundingCurves curveTags",
      "volume: tag minX minY minZ maxX maxY maxZ numPhysicalTags physicalTags "
      "numBoundingSurfaces surfaceTags"};
  for (int d = 0; d < 4; d++)
    for (long long i = 0; i < counts[d]; i++) {
      long long tag, n_phys, value;
      csub_real x;
      if ((status = begin_line(r, what[d])) ||
          (status = field_count(r, 1, (long long)1 << 62, &tag, what[d])))
        return status;
      for (int k = 0; k < (d == 0 ? 3 : 6); k++)
        if ((status = field_real(r, &x, what[d]))) return status;
      if ((status = field_count(r, 0, 1 << 20, &n_phys, what[d]))) return status;
      entity *e = &g->entities[g->n_entities++];
      e->dim = d;
      e->tag = tag;
      e->phys = malloc((size_t)(n_phys > 0 ? n_phys : 1) * sizeof *e->phys);
      if (e->phys == NULL) return oom(r);
      for (long long k = 0; k < n_phys; k++) {
        if ((status = field_int(r, &value, what[d]))) return status;
        e->phys[e->n_phys++] = value < 0 ? -value : value; /* sign = orientation */
      }
      if (d > 0) {
        long long n_bound;
        if ((status = field_count(r, 0, (long long)r->len, &n_bound, what[d]))) return status;
        for (long long k = 0; k < n_bound; k++)
          if ((status = field_int(r, &value, what[d]))) return status;
      }
      if ((status = end_line(r, what[d]))) return status;
    }
  return expect_marker(r, "$EndEntities");
}

static int key_compare(const void *pa, const void *pb)
{
  const node_key *a = pa, *b = pb;
  return a->tag < b->tag ? -1 : (a->tag > b->tag);
}

static csub_index node_lookup(const gmsh_file *g, long long tag)
{
  node_key key = {tag, 0};
  const node_key *k = bsearch(&key, g->keys, (size_t)g->n_nodes, sizeof key, key_compare);
  return k ? k->index : -1;
}

static int read_nodes(reader *r, gmsh_file *g)
{
  long long n_blocks, n_nodes, min_tag, max_tag;
  const char *head = "numEntityBlocks numNodes minNodeTag maxNodeTag";
  int status;
  if ((status = begin_line(r, head))) return status;
  const long head_line = r->line;
  if ((status = field_record_count(r, &n_blocks, head)) ||
      (status = field_record_count(r, &n_nodes, head)) ||
      (status = field_count(r, 0, (long long)1 << 62, &min_tag, head)) ||
      (status = field_count(r, 0, (long long)1 << 62, &max_tag, head)) ||
      (status = end_line(r, head)))
    return status;
  if (g->keys) return fail_at(r, "second $Nodes section", "one section");
  g->keys = malloc((size_t)(n_nodes > 0 ? n_nodes : 1) * sizeof *g->keys);
  g->xyz = malloc((size_t)(n_nodes > 0 ? n_nodes : 1) * 3 * sizeof *g->xyz);
  if (g->keys == NULL || g->xyz == NULL) return oom(r);
  csub_index seen = 0;
  for (long long b = 0; b < n_blocks; b++) {
    long long dim, tag, parametric, count;
    const char *bh = "node block: entityDim entityTag parametric numNodesInBlock";
    if ((status = begin_line(r, bh)) || (status = field_count(r, 0, 3, &dim, bh)) ||
        (status = field_int(r, &tag, bh)) || (status = field_count(r, 0, 1, &parametric, bh)) ||
        (status = field_record_count(r, &count, bh)))
      return status;
    if (seen + count > n_nodes) {
      char what[128];
      snprintf(what, sizeof what, "node blocks hold more than the %lld nodes announced", n_nodes);
      return fail_at(r, what, "numNodes in the $Nodes header = sum of the block sizes");
    }
    if ((status = end_line(r, bh))) return status;
    for (long long i = 0; i < count; i++) {
      long long t;
      if ((status = begin_line(r, "node tag")) ||
          (status = field_count(r, 1, (long long)1 << 62, &t, "node tag")))
        return status;
      if (t < min_tag || t > max_tag) {
        char what[128];
        snprintf(what, sizeof what, "node tag %lld outside [%lld, %lld] of the header", t, min_tag,
                 max_tag);
        return fail_at(r, what, "minNodeTag <= tag <= maxNodeTag");
      }
      if ((status = end_line(r, "the node tag"))) return status;
      g->keys[seen + i] = (node_key){t, seen + i};
    }
    int extra = parametric ? (int)dim : 0;
    for (long long i = 0; i < count; i++) {
      const char *ch = extra ? "x y z and parametric coordinates" : "x y z";
      csub_real *p = g->xyz + 3 * (seen + i), u;
      if ((status = begin_line(r, ch)) || (status = field_real(r, &p[0], ch)) ||
          (status = field_real(r, &p[1], ch)) || (status = field_real(r, &p[2], ch)))
        return status;
      for (int k = 0; k < extra; k++)
        if ((status = field_real(r, &u, ch))) return status;
      if ((status = end_line(r, ch))) return status;
    }
    seen += count;
  }
  if (seen != n_nodes) {
    char what[128];
    snprintf(what, sizeof what, "%lld nodes in the blocks but %lld announced", (long long)seen,
             n_nodes);
    return fail_at_line(r, head_line, what,
                        "numNodes in the $Nodes header = sum of the block sizes");
  }
  g->n_nodes = seen;
  qsort(g->keys, (size_t)seen, sizeof *g->keys, key_compare);
  for (csub_index i = 0; i + 1 < seen; i++)
    if (g->keys[i].tag == g->keys[i + 1].tag) {
      char what[96];
      snprintf(what, sizeof what, "node tag %lld defined twice", g->keys[i].tag);
      return fail_at(r, what, "unique node tags");
    }
  return expect_marker(r, "$EndNodes");
}

static long long entity_find(const gmsh_file *g, int dim, long long tag)
{
  for (long long i = 0; i < g->n_entities; i++)
    if (g->entities[i].dim == dim && g->entities[i].tag == tag) return i;
  return -1;
}

static int read_elements(reader *r, gmsh_file *g)
{
  long long n_blocks, n_elements, min_tag, max_tag;
  const char *head = "numEntityBlocks numElements minElementTag maxElementTag";
  int status;
  if (g->keys == NULL) return fail_at(r, "$Elements before $Nodes", "$Nodes first");
  if ((status = begin_line(r, head))) return status;
  const long head_line = r->line;
  if ((status = field_record_count(r, &n_blocks, head)) ||
      (status = field_record_count(r, &n_elements, head)) ||
      (status = field_count(r, 0, (long long)1 << 62, &min_tag, head)) ||
      (status = field_count(r, 0, (long long)1 << 62, &max_tag, head)) ||
      (status = end_line(r, head)))
    return status;
  if (g->elem_nodes) return fail_at(r, "second $Elements section", "one section");
  size_t cap = (size_t)(n_elements > 0 ? n_elements : 1);
  g->elem_nodes = malloc(cap);
  g->elem_dim = malloc(cap);
  g->elem_entity = malloc(cap * sizeof *g->elem_entity);
  g->elem_conn = malloc(cap * 4 * sizeof *g->elem_conn);
  g->elem_tag = malloc(cap * sizeof *g->elem_tag);
  if (!g->elem_nodes || !g->elem_dim || !g->elem_entity || !g->elem_conn || !g->elem_tag)
    return oom(r);
  csub_index seen = 0;
  for (long long b = 0; b < n_blocks; b++) {
    long long dim, tag, type, count;
    const char *bh = "element block: entityDim entityTag elementType numElementsInBlock";
    if ((status = begin_line(r, bh)) || (status = field_count(r, 0, 3, &dim, bh)) ||
        (status = field_int(r, &tag, bh)) || (status = field_int(r, &type, bh)) ||
        (status = field_record_count(r, &count, bh)))
      return status;
    int npe;
    switch (type) {
    case 1:
      npe = 2;
      break;
    case 3:
      npe = 4;
      break;
    case 15:
      npe = 1;
      break;
    case 2:
      return fail_at(r, "triangles (element type 2) are not supported",
                     "4-node quadrangles (type 3): recombine the mesh, e.g. Mesh.RecombineAll = 1");
    default: {
      char what[96];
      snprintf(what, sizeof what, "element type %lld is not supported", type);
      return fail_at(r, what, "1 (2-node line), 3 (4-node quadrangle) or 15 (point)");
    }
    }
    int type_dim = npe == 4 ? 2 : npe == 2 ? 1 : 0;
    if (dim != type_dim) {
      char what[96];
      snprintf(what, sizeof what, "element type %lld in a block of dimension %lld", type, dim);
      return fail_at(r, what, "the element's own dimension");
    }
    if (seen + count > n_elements) {
      char what[128];
      snprintf(what, sizeof what, "element blocks hold more than the %lld elements announced",
               n_elements);
      return fail_at(r, what, "numElements in the $Elements header = sum of the block sizes");
    }
    if ((status = end_line(r, bh))) return status;
    long long ent = entity_find(g, (int)dim, tag);
    for (long long i = 0; i < count; i++) {
      const char *eh = npe == 4   ? "element tag and 4 node tags"
                       : npe == 2 ? "element tag and 2 node tags"
                                  : "element tag and 1 node tag";
      long long etag, ntag;
      if ((status = begin_line(r, eh)) ||
          (status = field_count(r, 1, (long long)1 << 62, &etag, eh)))
        return status;
      csub_index *c = g->elem_conn + 4 * seen;
      for (int k = 0; k < npe; k++) {
        if ((status = field_int(r, &ntag, eh))) return status;
        c[k] = node_lookup(g, ntag);
        if (c[k] < 0) {
          char what[96];
          snprintf(what, sizeof what, "unknown node tag %lld in element %lld", ntag, etag);
          return fail_at(r, what, "a tag listed in $Nodes");
        }
      }
      if ((status = end_line(r, eh))) return status;
      g->elem_nodes[seen] = (signed char)npe;
      g->elem_dim[seen] = (signed char)dim;
      g->elem_entity[seen] = ent;
      g->elem_tag[seen] = etag;
      seen++;
    }
  }
  if (seen != n_elements) {
    char what[128];
    snprintf(what, sizeof what, "%lld elements in the blocks but %lld announced", (long long)seen,
             n_elements);
    return fail_at_line(r, head_line, what,
                        "numElements in the $Elements header = sum of the block sizes");
  }
  g->n_elements = seen;
  return expect_marker(r, "$EndElements");
}

/* Skip an unknown section ($Comments, $Periodic, $NodeData, ...) up to its $End line. */
static int skip_section(reader *r, const char *tok, size_t n)
{
  char end[80];
  snprintf(end, sizeof end, "$End%.*s", (int)(n - 1 < 70 ? n - 1 : 70), tok + 1);
  for (;;) {
    const char *t;
    size_t m;
    int status = begin_line(r, end);
    if (!status) status = field(r, &t, &m, end);
    if (status) return status;
    while (r->pos < r->len && r->buf[r->pos] != '\n') r->pos++;
    if (token_is(t, m, end)) return CSUB_OK;
  }
}

/* ---- building the mesh ---------------------------------------------------------- */

static const char *group_name(const gmsh_file *g, int dim, long long tag, char *buf, size_t size)
{
  for (long long i = 0; i < g->n_names; i++)
    if (g->names[i].dim == dim && g->names[i].tag == tag) return g->names[i].name;
  snprintf(buf, size, "physical_%d_%lld", dim, tag);
  return buf;
}

static int entity_has(const entity *e, long long phys)
{
  for (int k = 0; k < e->n_phys; k++)
    if (e->phys[k] == phys) return 1;
  return 0;
}

static int build_sets(reader *r, const gmsh_file *g, csub_mesh *m, const csub_index *mesh_index)
{
  const int mesh_dim = m->type == CSUB_ELEMENT_QUAD4 ? 2 : 1;
  csub_index *nodes = malloc((size_t)m->n_nodes * sizeof *nodes);
  csub_index *elems = malloc((size_t)(g->n_elements > 0 ? g->n_elements : 1) * sizeof *elems);
  unsigned char *mark = malloc((size_t)m->n_nodes);
  int status = CSUB_OK;
  if (!nodes || !elems || !mark) {
    status = oom(r);
    goto done;
  }
  int any = 0;
  for (long long i = 0; i < g->n_entities; i++) any |= g->entities[i].n_phys > 0;
  if (!any)
    csub_log(r->ctx, 1,
             "mesh: %s: no physical groups, so the mesh has no node or element sets "
             "(supports, interfaces and set loads name them: add Physical Curve / Physical "
             "Surface groups in Gmsh)",
             r->path);
  /* One set per distinct (dim, physical tag), in the order of first appearance. */
  for (long long i = 0; i < g->n_entities && status == CSUB_OK; i++)
    for (int k = 0; k < g->entities[i].n_phys && status == CSUB_OK; k++) {
      const int dim = g->entities[i].dim;
      const long long phys = g->entities[i].phys[k];
      int earlier = 0;
      for (long long j = 0; j < i && !earlier; j++)
        earlier = g->entities[j].dim == dim && entity_has(&g->entities[j], phys);
      for (int kk = 0; kk < k && !earlier; kk++) earlier = g->entities[i].phys[kk] == phys;
      if (earlier) continue;
      memset(mark, 0, (size_t)m->n_nodes);
      csub_index n_elems = 0, n_nodes = 0;
      for (csub_index e = 0; e < g->n_elements; e++) {
        long long ent = g->elem_entity[e];
        if (ent < 0 || g->entities[ent].dim != dim || !entity_has(&g->entities[ent], phys))
          continue;
        for (int c = 0; c < g->elem_nodes[e]; c++) mark[g->elem_conn[4 * e + c]] = 1;
        if (dim == mesh_dim && mesh_index[e] >= 0) elems[n_elems++] = mesh_index[e];
      }
      for (csub_index v = 0; v < m->n_nodes; v++)
        if (mark[v]) nodes[n_nodes++] = v;
      char buf[64];
      const char *name = group_name(g, dim, phys, buf, sizeof buf);
      status = csub_mesh_add_node_set(r->ctx, m, name, n_nodes, nodes);
      if (status == CSUB_OK && dim == mesh_dim)
        status = csub_mesh_add_element_set(r->ctx, m, name, n_elems, elems);
      if (status == CSUB_EINVAL)
        status = CSUB_ERROR(r->ctx, CSUB_EINPUT,
                            "%s: physical name '%s' is used by two "
                            "groups (expected one name per group)",
                            r->path, name);
    }
done:
  free(nodes);
  free(elems);
  free(mark);
  return status;
}

static int build_mesh(reader *r, const gmsh_file *g, csub_mesh **out)
{
  csub_index n_quad = 0, n_line = 0;
  for (csub_index e = 0; e < g->n_elements; e++) {
    n_quad += g->elem_nodes[e] == 4;
    n_line += g->elem_nodes[e] == 2;
  }
  if (g->n_nodes == 0 || (n_quad == 0 && n_line == 0))
    return CSUB_ERROR(r->ctx, CSUB_EINPUT,
                      "%s:%ld: no quadrangles or lines in the file "
                      "(expected a $Nodes and an $Elements section with elements of type 3 or 1)",
                      r->path, r->line);
  const int npe = n_quad > 0 ? 4 : 2;
  csub_mesh *m = NULL;
  csub_index *mesh_index =
      malloc((size_t)(g->n_elements > 0 ? g->n_elements : 1) * sizeof *mesh_index);
  if (mesh_index == NULL) return oom(r);
  int status = csub_mesh_alloc(r->ctx, npe == 4 ? CSUB_ELEMENT_QUAD4 : CSUB_ELEMENT_LINE2,
                               g->n_nodes, n_quad > 0 ? n_quad : n_line, &m);
  if (status != CSUB_OK) goto fail;
  memcpy(m->xyz, g->xyz, (size_t)g->n_nodes * 3 * sizeof *g->xyz);
  csub_index k = 0;
  for (csub_index e = 0; e < g->n_elements; e++) {
    mesh_index[e] = -1;
    if (g->elem_nodes[e] != npe) continue;
    memcpy(m->conn + (size_t)npe * k, g->elem_conn + 4 * e, (size_t)npe * sizeof *m->conn);
    mesh_index[e] = k++;
  }
  if ((status = build_sets(r, g, m, mesh_index))) goto fail;
  /* Gmsh's own numbers, which messages quote */
  long long *ntag = malloc((size_t)g->n_nodes * sizeof *ntag);
  long long *etag = malloc((size_t)(k > 0 ? k : 1) * sizeof *etag);
  if (ntag == NULL || etag == NULL) {
    free(ntag);
    free(etag);
    status = oom(r);
    goto fail;
  }
  for (csub_index i = 0; i < g->n_nodes; i++) ntag[g->keys[i].index] = g->keys[i].tag;
  for (csub_index e = 0; e < g->n_elements; e++)
    if (mesh_index[e] >= 0) etag[mesh_index[e]] = g->elem_tag[e];
  if ((status = csub_mesh_set_source(r->ctx, m, r->path, ntag, etag))) goto fail;
  free(mesh_index);
  *out = m;
  return CSUB_OK;
fail:
  free(mesh_index);
  csub_mesh_free(&m);
  return status;
}

int csub_mesh_read_text(csub_context *ctx, const char *path, char **buf, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot open (%s)", path, strerror(errno));
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap);
  while (b != NULL) {
    n += fread(b + n, 1, cap - 1 - n, f); /* one byte kept for the terminating NUL */
    if (n < cap - 1) break;
    char *grown = realloc(b, 2 * cap);
    if (grown == NULL) {
      free(b);
      b = NULL;
      break;
    }
    b = grown;
    cap *= 2;
  }
  int bad = b == NULL ? CSUB_ENOMEM : ferror(f) ? CSUB_EIO : CSUB_OK;
  fclose(f);
  if (bad) {
    free(b);
    return CSUB_ERROR(ctx, bad, "%s: %s while reading", path,
                      bad == CSUB_ENOMEM ? "out of memory" : "read error");
  }
  b[n] = '\0';
  *buf = b;
  *len = n;
  return CSUB_OK;
}

int csub_mesh_read_gmsh(csub_context *ctx, const char *path, csub_mesh **out)
{
  if (out == NULL || path == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "gmsh: NULL path or output pointer");
  *out = NULL;
  reader r = {ctx, path, NULL, 0, 0, 1};
  gmsh_file g;
  memset(&g, 0, sizeof g);
  int status = csub_mesh_read_text(ctx, path, &r.buf, &r.len);
  if (status) return status;
  int have_format = 0;
  for (;;) {
    while (r.pos < r.len && (is_blank(r.buf[r.pos]) || r.buf[r.pos] == '\n')) {
      if (r.buf[r.pos] == '\n') r.line++;
      r.pos++;
    }
    if (r.pos >= r.len) break;
    const char *tok;
    size_t n;
    if ((status = field(&r, &tok, &n, "a section such as $Nodes"))) goto done;
    if (!have_format && !token_is(tok, n, "$MeshFormat")) {
      status = fail_at(&r, "not a Gmsh mesh file", "$MeshFormat on the first line");
      goto done;
    }
    if (n < 2 || tok[0] != '$') {
      char what[96];
      snprintf(what, sizeof what, "unexpected text '%.*s'", (int)(n < 40 ? n : 40), tok);
      status = fail_at(&r, what, "a section such as $Nodes");
      goto done;
    }
    if ((status = end_line(&r, "the section name"))) goto done;
    if (token_is(tok, n, "$MeshFormat")) {
      status = read_mesh_format(&r);
      have_format = 1;
    } else if (token_is(tok, n, "$PhysicalNames")) {
      status = read_physical_names(&r, &g);
    } else if (token_is(tok, n, "$Entities")) {
      status = read_entities(&r, &g);
    } else if (token_is(tok, n, "$Nodes")) {
      status = read_nodes(&r, &g);
    } else if (token_is(tok, n, "$Elements")) {
      status = read_elements(&r, &g);
    } else if (n > 4 && memcmp(tok, "$End", 4) == 0) {
      char what[96];
      snprintf(what, sizeof what, "'%.*s' without its section", (int)(n < 40 ? n : 40), tok);
      status = fail_at(&r, what, "a section such as $Nodes");
    } else {
      status = skip_section(&r, tok, n);
    }
    if (status) goto done;
  }
  if (!have_format) {
    status = fail_at(&r, "empty file", "a Gmsh 4.1 mesh starting with $MeshFormat");
    goto done;
  }
  status = build_mesh(&r, &g, out);
done:
  gmsh_file_free(&g);
  free(r.buf);
  return status;
}
