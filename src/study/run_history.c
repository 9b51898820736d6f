/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The history of an interrupted run on resume: moved aside, its rows up to the checkpoint copied. */
#include <stdio.h>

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
  csub_csv *t = NULL;
  int rc = csub_csv_read(NULL, old, &t); /* a missing file is no error here */
  if (rc == CSUB_ENOTFOUND || rc == CSUB_EIO) {
    csub_log(ctx, 1,
             "run: warning = no earlier history: the resumed history.csv starts at "
             "the checkpoint");
    return CSUB_OK;
  }
  if (rc) return CSUB_ERROR(ctx, rc, "run: %s: out of memory", old);
  long rows = 0;
  for (long r = 0; rc == CSUB_OK && r < csub_csv_n_rows(t); r++) {
    int c = 0;
    if (csub_csv_row_cells(t, r) >= ncol)
      while (c < ncol && csub_csv_number(t, r, c, &row[c])) c++;
    if (c < ncol || row[0] > t_stop * (1 + 1e-12) + 1e-15) break;
    rc = csub_table_row(table, row);
    rows++;
  }
  csub_csv_free(&t);
  csub_log(ctx, 1, "run: resumed_history_rows = %ld (from %s)", rows, old);
  return rc;
}
