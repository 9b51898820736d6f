/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The backend table behind csub_factor (include/corosub/factor.h): one `static const`
 * table per backend file (factor_klu.c, factor_mumps.c), chosen by pointer at creation;
 * the driver (factor.c) checks arguments and state and never asks which backend it
 * holds. Not installed. */
#ifndef CSUB_LA_FACTOR_IMPL_H
#define CSUB_LA_FACTOR_IMPL_H
#include "corosub/factor.h"

typedef struct csub_factor_type {
  const char *name;
  /* Analyse A's pattern; *state receives the backend's object. The options are checked
   * by the driver except those only the backend knows (orderings: CSUB_EUNAVAIL). */
  int (*create)(csub_context *ctx, const csub_sparse *A, const csub_factor_options *o,
                void **state);
  /* Numeric factorization; CSUB_ESINGULAR leaves the inertia readable if counted. */
  int (*factor)(void *state, const csub_sparse *A);
  /* In place, n × nrhs column-major; only called after a successful factor. */
  int (*solve)(void *state, csub_real *b, int nrhs);
  /* Only called after a successful factor. */
  int (*det)(const void *state, int *sign, double *log_abs_det);
  /* NULL: the backend cannot count. May itself return CSUB_EUNAVAIL (kind). Called after
   * a successful or a singular factor. */
  int (*inertia)(const void *state, csub_index *n_neg, csub_index *n_zero, csub_index *n_pos);
  /* Fill the backend's fields of *s (the driver set every field to −1 or 0 before). */
  void (*stats)(const void *state, csub_factor_stats *s);
  void (*free)(void *state);
} csub_factor_type;

extern const csub_factor_type csub_factor_klu_type;
extern const csub_factor_type csub_factor_mumps_type;

#endif
