/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test fixture: a straight beam of nel equal mixed beam elements from the origin along
 * x (nodes 0 .. nel), with the given section; nothing clamped or loaded. */
#ifndef CSUB_TEST_STRAIGHT_BEAM_H
#define CSUB_TEST_STRAIGHT_BEAM_H
#include <stdlib.h>

#include "corosub/fe.h"

/* Returns csub_fe_model_create_arrays' status (CSUB_ENOMEM if the arrays cannot be had). */
static inline int fixture_straight_beam(csub_context *ctx, int nel, double length,
                                        const csub_fe_section *sec, csub_fe_model **out)
{
  csub_real *X = malloc(3 * (size_t)(nel + 1) * sizeof *X);
  csub_index *conn = malloc(2 * (size_t)nel * sizeof *conn);
  int rc = CSUB_ENOMEM;
  if (X && conn) {
    for (int i = 0; i <= nel; i++) {
      X[3 * i] = length * i / nel;
      X[3 * i + 1] = X[3 * i + 2] = 0;
    }
    for (int e = 0; e < nel; e++) {
      conn[2 * e] = e;
      conn[2 * e + 1] = e + 1;
    }
    rc = csub_fe_model_create_arrays(ctx, nel + 1, X, nel, 2, conn, "beam_mixed", sec, out);
  }
  free(X);
  free(conn);
  return rc;
}
#endif
