/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one CSV reader: a study's table read whole into cells (resume, sweep points, plots). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"

struct csub_csv {
  char *buf;    /* the file, cells cut in place */
  int ncols;    /* header cells */
  long nrows;   /* data rows */
  char **cell;  /* (nrows + 1) × ncols: the header, then the rows; NULL past a row's end */
  int *n_cells; /* cells of each row (header first) */
};

void csub_csv_free(csub_csv **tp)
{
  if (tp == NULL || *tp == NULL) return;
  csub_csv *t = *tp;
  free(t->buf);
  free(t->cell);
  free(t->n_cells);
  free(t);
  *tp = NULL;
}

/* Read the file into a NUL-terminated buffer. */
static int slurp(csub_context *ctx, const char *path, char **out, long *size)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) {
    int err = errno;
    return CSUB_ERROR(ctx, err == ENOENT ? CSUB_ENOTFOUND : CSUB_EIO, "%s: cannot open (%s)", path,
                      strerror(err));
  }
  long n = -1;
  if (fseek(f, 0, SEEK_END) == 0) n = ftell(f);
  char *buf = n >= 0 && fseek(f, 0, SEEK_SET) == 0 ? malloc((size_t)n + 1) : NULL;
  int ok = buf != NULL && fread(buf, 1, (size_t)n, f) == (size_t)n;
  fclose(f);
  if (!ok) {
    free(buf);
    return n < 0 ? CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot read", path)
           : buf ? CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot read", path)
                 : CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory", path);
  }
  buf[n] = '\0';
  *out = buf;
  *size = n;
  return CSUB_OK;
}

/* Cut the cell at *p in place: quotes removed ("" inside quotes is one "), NUL at its
 * end; *p moves past its separator, *eol = 1 when it ended a line (or the text). The
 * writer (csub_table_put_text) quotes cells holding a comma, a quote or a newline. */
static char *cut_cell(char **p, int *eol)
{
  char *s = *p, *w = s, *start = s;
  *eol = 0;
  if (*s == '"') {
    for (s++; *s;) {
      if (*s == '"' && s[1] == '"') {
        *w++ = '"';
        s += 2;
      } else if (*s == '"') {
        s++;
        break;
      } else {
        *w++ = *s++;
      }
    }
  }
  while (*s && *s != ',' && *s != '\n' && *s != '\r') *w++ = *s++;
  if (*s == '\r') s++;
  if (*s == '\n' || *s == '\0') *eol = 1;
  if (*s) s++;
  *w = '\0';
  *p = s;
  return start;
}

int csub_csv_read(csub_context *ctx, const char *path, csub_csv **out)
{
  if (out == NULL || path == NULL) return CSUB_EINVAL;
  *out = NULL;
  csub_csv *t = calloc(1, sizeof *t);
  if (t == NULL) return CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory", path);
  long size = 0;
  int rc = slurp(ctx, path, &t->buf, &size);
  if (rc) {
    csub_csv_free(&t);
    return rc;
  }
  long lines = 1;
  for (long i = 0; i < size; i++) lines += t->buf[i] == '\n';
  int nc = 1;
  for (const char *q = t->buf; *q && *q != '\n'; q++) nc += *q == ',';
  t->ncols = nc;
  t->cell = calloc((size_t)lines * (size_t)nc, sizeof *t->cell);
  t->n_cells = calloc((size_t)lines, sizeof *t->n_cells);
  if (t->cell == NULL || t->n_cells == NULL) {
    csub_csv_free(&t);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "%s: out of memory", path);
  }
  long row = 0; /* 0: the header */
  for (char *p = t->buf; *p && row < lines;) {
    if (row > 0 && (*p == '\n' || *p == '\r')) { /* an empty line */
      p++;
      continue;
    }
    int c = 0, eol = 0;
    while (!eol) {
      char *cell = cut_cell(&p, &eol);
      if (c < nc) t->cell[row * nc + c++] = cell;
    }
    t->n_cells[row++] = c;
  }
  t->nrows = row > 0 ? row - 1 : 0;
  *out = t;
  return CSUB_OK;
}

int csub_csv_n_cols(const csub_csv *t) { return t ? t->ncols : 0; }
long csub_csv_n_rows(const csub_csv *t) { return t ? t->nrows : 0; }

const char *csub_csv_name(const csub_csv *t, int c)
{
  return t && c >= 0 && c < t->n_cells[0] ? t->cell[c] : NULL;
}

int csub_csv_column(const csub_csv *t, const char *name)
{
  for (int c = 0; t && name && c < t->n_cells[0]; c++)
    if (strcmp(t->cell[c], name) == 0) return c;
  return -1;
}

int csub_csv_row_cells(const csub_csv *t, long r)
{
  return t && r >= 0 && r < t->nrows ? t->n_cells[r + 1] : 0;
}

const char *csub_csv_text(const csub_csv *t, long r, int c)
{
  if (t == NULL || r < 0 || r >= t->nrows || c < 0 || c >= t->n_cells[r + 1]) return "";
  return t->cell[(r + 1) * t->ncols + c];
}

int csub_csv_number(const csub_csv *t, long r, int c, csub_real *x)
{
  const char *s = csub_csv_text(t, r, c);
  char *end = NULL;
  double v = strtod(s, &end);
  while (end != s && (*end == ' ' || *end == '\t')) end++;
  int ok = end != s && *end == '\0';
  *x = ok ? v : NAN;
  return ok;
}
