/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers shared by the sparse files of the la room (not installed). */
#ifndef CSUB_LA_SPARSE_IMPL_H
#define CSUB_LA_SPARSE_IMPL_H
#include "corosub/sparse.h"

/* Allocate an nrows × ncols matrix with room for nnz entries; colptr zeroed,
 * rowind uninitialized, values zeroed. NULL on allocation failure. */
csub_sparse *csub_sparse_alloc_internal(csub_index nrows, csub_index ncols, csub_index nnz);

#endif
