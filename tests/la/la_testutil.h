/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the la tests. */
#ifndef CSUB_LA_TESTUTIL_H
#define CSUB_LA_TESTUTIL_H
#include "corosub/sparse.h"

/** Dense column-major n×n → CSC holding entry (i, j) when pat[i + n*j] != 0 (pat NULL:
 *  every entry) and, with drop_zeros, a[i + n*j] != 0. NULL on allocation failure. */
csub_sparse *la_test_from_dense(int n, const double *a, const char *pat, int drop_zeros);
#endif
