/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helper: read a history.csv (header + numeric rows) into memory. */
#ifndef CSUB_TEST_HISTORY_READ_H
#define CSUB_TEST_HISTORY_READ_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct history {
  int ncol, nrow;
  char names[64][64];
  double *v; /* nrow × ncol, row-major */
} history;

/* Column index of `name`, −1 if absent. */
static inline int history_col(const history *h, const char *name)
{
  for (int c = 0; c < h->ncol; c++)
    if (strcmp(h->names[c], name) == 0) return c;
  return -1;
}

static inline double history_at(const history *h, int r, int c) { return h->v[r * h->ncol + c]; }

static inline void history_free(history *h)
{
  free(h->v);
  memset(h, 0, sizeof *h);
}

/* 0 on success. */
static inline int history_read(const char *path, history *h)
{
  memset(h, 0, sizeof *h);
  FILE *f = fopen(path, "r");
  if (f == NULL) return -1;
  static char line[65536];
  if (fgets(line, sizeof line, f) == NULL) {
    fclose(f);
    return -1;
  }
  for (char *tok = strtok(line, ",\r\n"); tok && h->ncol < 64; tok = strtok(NULL, ",\r\n"))
    snprintf(h->names[h->ncol++], sizeof h->names[0], "%s", tok);
  int cap = 0;
  while (fgets(line, sizeof line, f)) {
    if (h->nrow == cap) {
      cap = cap ? 2 * cap : 256;
      double *nv = realloc(h->v, (size_t)cap * (size_t)h->ncol * sizeof *nv);
      if (nv == NULL) break;
      h->v = nv;
    }
    char *p = line, *e;
    for (int c = 0; c < h->ncol; c++) {
      h->v[h->nrow * h->ncol + c] = strtod(p, &e);
      p = e;
      while (*p == ',') p++;
    }
    h->nrow++;
  }
  fclose(f);
  return 0;
}
#endif
