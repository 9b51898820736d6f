/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private sparse LU (KLU) on the model's pattern: analyze once, factor/refactor, solve. */
#ifndef CSUB_FE_LU_H
#define CSUB_FE_LU_H

#include "fe/model.h"

typedef struct fe_lu fe_lu;

/** Symbolic analysis of the model's pattern. */
int fe_lu_create(csub_fe_model *m, fe_lu **out);
/** Numeric factorization of values A (pattern order); refactors after the first call.
 *  CSUB_ESINGULAR if KLU finds the matrix singular. */
int fe_lu_factor(fe_lu *lu, const csub_real *A);
/** Solve A x = b in place (nrhs right-hand sides, column-major, leading dimension n). */
int fe_lu_solve(fe_lu *lu, csub_real *b, int nrhs);
void fe_lu_free(fe_lu **lu);

#endif
