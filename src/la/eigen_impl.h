/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers shared by the ARPACK drivers of the la room (not installed). */
#ifndef CSUB_LA_EIGEN_IMPL_H
#define CSUB_LA_EIGEN_IMPL_H
#include "corosub/eigen.h"
#include "corosub/factor.h"

/* Text of an ARPACK info code of the symmetric (nonsym = 0) or nonsymmetric
 * (nonsym = 1) drivers; `eupd` selects the *eupd stage. Never NULL. */
const char *csub_arpack_info_text(int info, int nonsym, int eupd);

/* Restrict A to the dofs with mask[i] != 0 (or copy when mask == NULL).
 * Returns a status; *out is NULL on failure. */
int csub_eigen_restrict(csub_context *ctx, const csub_sparse *A, const csub_index *mask,
                        csub_sparse **out);

/* Scatter the reduced vector xr (free dofs) into x of length n (0 elsewhere). */
void csub_eigen_scatter(csub_index n, const csub_index *mask, const double *xr, double *x);

/* The factorization of the drivers' symmetric operator (K − σM, or A of the buckling
 * pencil) on `backend` (AUTO: csub_factor_choose). */
int csub_eigen_factor_create(csub_context *ctx, csub_factor_backend backend, const csub_sparse *A,
                             csub_factor **out);

/* Number of free dofs of a mask (n when mask == NULL). */
csub_index csub_eigen_count_free(csub_index n, const csub_index *mask);
#endif
