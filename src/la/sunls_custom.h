/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared pieces of the project's custom SUNDIALS linear solvers over the KLU
 * wrapper (dyn, rigid, path): the operations that are the same for all of them. */
#ifndef CSUB_LA_SUNLS_CUSTOM_H
#define CSUB_LA_SUNLS_CUSTOM_H

#include <sundials/sundials_linearsolver.h>

#include "corosub/core.h"

/* A direct solver with a custom id and nothing to initialize. */
static inline SUNLinearSolver_Type csub_sunls_type_direct(SUNLinearSolver S)
{
  (void)S;
  return SUNLINEARSOLVER_DIRECT;
}

static inline SUNLinearSolver_ID csub_sunls_id_custom(SUNLinearSolver S)
{
  (void)S;
  return SUNLINEARSOLVER_CUSTOM;
}

static inline int csub_sunls_init_none(SUNLinearSolver S)
{
  (void)S;
  return SUNLS_SUCCESS;
}
#endif
