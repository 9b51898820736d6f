/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV result tables, written to <path>.partial and renamed when complete. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"

struct csub_table {
  csub_context *ctx;
  FILE *file;
  char *path;    /* final name */
  char *partial; /* name while being written */
  int n_columns;
  int cell; /* cells written in the current row */
  long rows;
  int quiet; /* output off (csub_context_set_output): written to /dev/null */
};

int csub_table_open(csub_context *ctx, const char *path, int n_columns,
                    const char *const *column_names, csub_table **out)
{
  *out = NULL;
  if (n_columns <= 0)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "%s: a table needs at least one column", path);
  csub_table *t = calloc(1, sizeof *t);
  if (t == NULL) return CSUB_ENOMEM;
  size_t n = strlen(path);
  t->path = malloc(n + 1);
  t->partial = malloc(n + 9);
  if (t->path == NULL || t->partial == NULL) goto fail_nomem;
  memcpy(t->path, path, n + 1);
  snprintf(t->partial, n + 9, "%s.partial", path);
  t->quiet = !csub_context_output(ctx); /* an SPMD rank > 0: rank 0 writes the table */
  t->file = fopen(t->quiet ? "/dev/null" : t->partial, "w");
  if (t->file == NULL) {
    int rc = CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot create table: %s", path, strerror(errno));
    free(t->path);
    free(t->partial);
    free(t);
    return rc;
  }
  t->ctx = ctx;
  t->n_columns = n_columns;
  for (int j = 0; j < n_columns; j++) fprintf(t->file, "%s%s", j ? "," : "", column_names[j]);
  fputc('\n', t->file);
  fflush(t->file);
  if (!t->quiet) remove(path); /* an older complete table of the same name would look current */
  *out = t;
  return CSUB_OK;
fail_nomem:
  free(t->path);
  free(t->partial);
  free(t);
  return CSUB_ENOMEM;
}

static int check_cell(csub_table *t)
{
  if (t->cell >= t->n_columns)
    return CSUB_ERROR(t->ctx, CSUB_EINVAL, "%s: more than %d cells in row %ld", t->path,
                      t->n_columns, t->rows + 1);
  return CSUB_OK;
}

int csub_table_put_real(csub_table *t, csub_real value)
{
  int rc = check_cell(t);
  if (rc) return rc;
  if (t->cell++) fputc(',', t->file);
  if (isfinite(value))
    fprintf(t->file, "%.10g", value);
  else
    fputs(isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf"), t->file);
  return CSUB_OK;
}

int csub_table_put_int(csub_table *t, long long value)
{
  int rc = check_cell(t);
  if (rc) return rc;
  if (t->cell++) fputc(',', t->file);
  fprintf(t->file, "%lld", value);
  return CSUB_OK;
}

int csub_table_put_text(csub_table *t, const char *text)
{
  int rc = check_cell(t);
  if (rc) return rc;
  if (t->cell++) fputc(',', t->file);
  if (strpbrk(text, ",\"\n")) {
    fputc('"', t->file);
    for (const char *p = text; *p; p++) {
      if (*p == '"') fputc('"', t->file);
      fputc(*p, t->file);
    }
    fputc('"', t->file);
  } else {
    fputs(text, t->file);
  }
  return CSUB_OK;
}

int csub_table_end_row(csub_table *t)
{
  if (t->cell != t->n_columns)
    return CSUB_ERROR(t->ctx, CSUB_EINVAL, "%s: row %ld has %d cells, expected %d", t->path,
                      t->rows + 1, t->cell, t->n_columns);
  fputc('\n', t->file);
  fflush(t->file); /* every finished row survives a crash */
  t->cell = 0;
  t->rows++;
  return ferror(t->file) ? CSUB_ERROR(t->ctx, CSUB_EIO, "%s: write error", t->path) : CSUB_OK;
}

int csub_table_row(csub_table *t, const csub_real *values)
{
  for (int j = 0; j < t->n_columns; j++) {
    int rc = csub_table_put_real(t, values[j]);
    if (rc) return rc;
  }
  return csub_table_end_row(t);
}

long csub_table_rows(const csub_table *t) { return t->rows; }

int csub_table_close(csub_table **table, int complete)
{
  if (table == NULL || *table == NULL) return CSUB_OK;
  csub_table *t = *table;
  int rc = CSUB_OK;
  if (fclose(t->file) != 0) rc = CSUB_ERROR(t->ctx, CSUB_EIO, "%s: close failed", t->path);
  if (rc == CSUB_OK && complete && !t->quiet && rename(t->partial, t->path) != 0)
    rc = CSUB_ERROR(t->ctx, CSUB_EIO, "%s: cannot rename: %s", t->path, strerror(errno));
  free(t->path);
  free(t->partial);
  free(t);
  *table = NULL;
  return rc;
}
