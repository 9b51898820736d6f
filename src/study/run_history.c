/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The history of an interrupted run on resume: moved aside, its rows up to the checkpoint copied. */
#include <stdio.h>
#include <stdlib.h>

#include "corosub/output.h"
#include "study/study_impl.h"

int csub_study_history_move_aside(csub_context *ctx, const char *dir, const char *moved)
{
  char src[4200];
  remove(moved);
  snprintf(src, sizeof src, "%s/history.csv.partial", dir);
  FILE *f = fopen(src, "r");
  if (f == NULL) {
    snprintf(src, sizeof src, "%s/history.csv", dir);
    f = fopen(src, "r");
  }
  if (f == NULL) return CSUB_OK;
  fclose(f);
  if (rename(src, moved) != 0) return CSUB_ERROR(ctx, CSUB_EIO, "run: cannot rename %s", src);
  return CSUB_OK;
}

int csub_study_history_copy(csub_context *ctx, const char *old, int ncol, csub_real t_stop,
                            csub_table *table, csub_real *row)
{
  enum { LINE = 65536 };
  FILE *f = fopen(old, "r");
  if (f == NULL) {
    csub_log(ctx, 1,
             "run: warning = no earlier history: the resumed history.csv starts at "
             "the checkpoint");
    return CSUB_OK;
  }
  char *line = malloc(LINE);
  if (line == NULL) {
    fclose(f);
    return CSUB_ERROR(ctx, CSUB_ENOMEM, "run: out of memory");
  }
  int rc = CSUB_OK;
  long rows = 0;
  if (fgets(line, LINE, f) != NULL) /* header */
    while (rc == CSUB_OK && fgets(line, LINE, f) != NULL) {
      char *p = line, *e = NULL;
      int c = 0;
      for (; c < ncol; c++) {
        row[c] = strtod(p, &e);
        if (e == p) break;
        p = e;
        while (*p == ',' || *p == ' ') p++;
      }
      if (c < ncol || row[0] > t_stop * (1 + 1e-12) + 1e-15) break;
      rc = csub_table_row(table, row);
      rows++;
    }
  free(line);
  fclose(f);
  csub_log(ctx, 1, "run: resumed_history_rows = %ld (from %s)", rows, old);
  return rc;
}
