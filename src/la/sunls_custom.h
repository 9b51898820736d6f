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

/* The content is the owner's object (system, path): not the solver's to free. */
static inline int csub_sunls_free_empty(SUNLinearSolver S)
{
  if (S) SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

/* A custom direct solver with the given setup, solve and (optional) lastflag operations
 * over `content`; NULL if SUNDIALS cannot allocate it. */
static inline SUNLinearSolver csub_sunls_new(
    SUNContext sun, int (*setup)(SUNLinearSolver, SUNMatrix),
    int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype),
    sunindextype (*lastflag)(SUNLinearSolver), void *content)
{
  SUNLinearSolver S = SUNLinSolNewEmpty(sun);
  if (S == NULL) return NULL;
  S->ops->gettype = csub_sunls_type_direct;
  S->ops->getid = csub_sunls_id_custom;
  S->ops->initialize = csub_sunls_init_none;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = lastflag;
  S->ops->free = csub_sunls_free_empty;
  S->content = content;
  return S;
}
#endif
