/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The determinant of a LAPACK LU factor (dgetrf), for the la room's det signs (internal). */
#ifndef CSUB_LA_LU_DET_H
#define CSUB_LA_LU_DET_H

#include <math.h>

#include <lapacke.h>

/* det A = ∏ U_ii · (−1)^(row swaps) of the m × m factor lu (leading dimension m) and its
 * pivots: multiplies *sign by its sign and adds ln|det A| to *log_abs_det. */
static inline void csub_lu_det_update(lapack_int m, const double *lu, const lapack_int *piv,
                                      int *sign, double *log_abs_det)
{
  for (lapack_int i = 0; i < m; i++) {
    double u = lu[(size_t)i * (size_t)m + (size_t)i];
    if ((u < 0) != (piv[i] != i + 1)) *sign = -*sign;
    *log_abs_det += log(fabs(u));
  }
}

#endif
