/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CSV reader (csub_csv): a hand-written file with CRLF ends, an empty line, quoted
 * cells ("" inside quotes, a comma) and a last row cut short as a crash leaves a .partial
 * file; a table written by csub_table read back cell by cell; a missing file named. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/output.h"
#include "testlib.h"

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  CHECK_OK(csub_mkdir_p(ctx, "results/test-csv"));
  const char *hand = "results/test-csv/hand.csv";
  FILE *f = fopen(hand, "wb");
  CHECK(f != NULL);
  if (f) {
    fputs("time_s,label,value\r\n"
          "0,\"a, b\",1.5\r\n"
          "\r\n"
          "0.5,\"say \"\"hi\"\"\",nan\n"
          "1,plain,2e-3  \n"
          "1.5,cut",
          f);
    fclose(f);
  }
  csub_csv *t = NULL;
  CHECK_OK(csub_csv_read(ctx, hand, &t));
  CHECK(csub_csv_n_cols(t) == 3 && csub_csv_n_rows(t) == 4);
  CHECK(strcmp(csub_csv_name(t, 2), "value") == 0 && csub_csv_name(t, 3) == NULL);
  CHECK(csub_csv_column(t, "label") == 1 && csub_csv_column(t, "nope") == -1);
  CHECK(strcmp(csub_csv_text(t, 0, 1), "a, b") == 0);
  CHECK(strcmp(csub_csv_text(t, 1, 1), "say \"hi\"") == 0);
  csub_real x = 0;
  CHECK(csub_csv_number(t, 0, 2, &x) && x == 1.5);
  CHECK(csub_csv_number(t, 1, 2, &x) && isnan(x));                       /* "nan" is a number */
  CHECK(csub_csv_number(t, 2, 2, &x) && x == 2e-3);                      /* trailing blanks */
  CHECK(!csub_csv_number(t, 2, 1, &x) && isnan(x));                      /* text */
  CHECK(csub_csv_row_cells(t, 2) == 3 && csub_csv_row_cells(t, 3) == 2); /* the cut row */
  CHECK(strcmp(csub_csv_text(t, 3, 2), "") == 0 && !csub_csv_number(t, 3, 2, &x));
  CHECK(csub_csv_row_cells(t, 4) == 0 && strcmp(csub_csv_text(t, 9, 0), "") == 0);
  csub_csv_free(&t);
  CHECK(t == NULL);
  /* what csub_table writes, read back */
  const char *cols[3] = {"k", "x", "name"};
  csub_table *w = NULL;
  CHECK_OK(csub_table_open(ctx, "results/test-csv/table.csv", 3, cols, &w));
  const double xs[3] = {1.0 / 3.0, -2.5e-300, 6.02214076e23};
  const char *names[3] = {"chordwise", "with, comma", "quote \" inside"};
  for (int k = 0; k < 3; k++) {
    CHECK_OK(csub_table_put_int(w, k));
    CHECK_OK(csub_table_put_real(w, xs[k]));
    CHECK_OK(csub_table_put_text(w, names[k]));
    CHECK_OK(csub_table_end_row(w));
  }
  CHECK_OK(csub_table_close(&w, 1));
  CHECK_OK(csub_csv_read(ctx, "results/test-csv/table.csv", &t));
  CHECK(csub_csv_n_cols(t) == 3 && csub_csv_n_rows(t) == 3);
  for (int k = 0; k < 3 && csub_csv_n_rows(t) == 3; k++) {
    CHECK(csub_csv_number(t, k, 0, &x) && x == k);
    char ten[32]; /* the table's 10 significant digits */
    snprintf(ten, sizeof ten, "%.10g", xs[k]);
    CHECK(csub_csv_number(t, k, 1, &x) && x == strtod(ten, NULL));
    CHECK(strcmp(csub_csv_text(t, k, 2), names[k]) == 0);
  }
  csub_csv_free(&t);
  /* a missing file: CSUB_ENOTFOUND with its name */
  CHECK(csub_csv_read(ctx, "results/test-csv/none.csv", &t) == CSUB_ENOTFOUND && t == NULL);
  CHECK(strstr(csub_context_last_error(ctx), "results/test-csv/none.csv") != NULL);
  csub_csv_free(&t); /* NULL accepted */
  csub_context_free(&ctx);
  return csub_test_summary("test_csv");
}
