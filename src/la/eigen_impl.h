/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers shared by the ARPACK drivers of the la room (not installed). */
#ifndef CSUB_LA_EIGEN_IMPL_H
#define CSUB_LA_EIGEN_IMPL_H
#include "corosub/eigen.h"

/* Text of an ARPACK info code of the symmetric (nonsym = 0) or nonsymmetric
 * (nonsym = 1) drivers; `eupd` selects the *eupd stage. Never NULL. */
const char *csub_arpack_info_text(int info, int nonsym, int eupd);

/* Restrict A to the dofs with mask[i] != 0 (or copy when mask == NULL).
 * Returns a status; *out is NULL on failure. */
int csub_eigen_restrict(csub_context *ctx, const csub_sparse *A, const csub_index *mask,
                        csub_sparse **out);

/* Scatter the reduced vector xr (free dofs) into x of length n (0 elsewhere). */
void csub_eigen_scatter(csub_index n, const csub_index *mask, const double *xr, double *x);

/* Number of free dofs of a mask (n when mask == NULL). */
csub_index csub_eigen_count_free(csub_index n, const csub_index *mask);
#endif
