/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: IDA's step history (order, step sizes, divided differences) for checkpoints. */
#ifndef CSUB_DYN_IDA_HISTORY_H
#define CSUB_DYN_IDA_HISTORY_H
#include <stdint.h>
#include <stdio.h>

#include "corosub/core.h"

typedef struct csub_dyn_history csub_dyn_history;

/** Append IDA's history (ida: an IDA memory of ny unknowns after at least one step) to f.
 *  with cj_pivots (the c_j of the first KLU factorization, dyn_impl.h).
 *  Writes an empty history where it is not available (another SUNDIALS, no step yet).
 *  @return 0, -1 on a write error. */
int csub_dyn_history_write(void *ida, csub_index ny, double cj_pivots, FILE *f);

/** c_j of the interrupted run's first KLU factorization (d->cj_pivots), 0 if unknown. */
double csub_dyn_history_cj_pivots(const csub_dyn_history *h);

/** Read what csub_dyn_history_write wrote. @return 0 (*out allocated), -1 truncated or
 *  out of memory. */
int csub_dyn_history_read(FILE *f, csub_index ny, csub_dyn_history **out);

void csub_dyn_history_free(csub_dyn_history **h);

/** Zero the divided differences phi[2..] that IDAInit allocates but leaves unset (IDA
 *  writes each before it reads it, as the order grows), so that a checkpoint taken at a
 *  low order writes defined bytes. No effect on the integration; nothing without the
 *  history (another SUNDIALS). */
void csub_dyn_history_define(void *ida);

/**
 * Put the history into an IDA memory just re-initialized (IDAReInit) at the checkpoint's
 * output time with its y, y' (needed for the root functions' values there), so the next
 * IDASolve takes the step the uninterrupted run would have taken (same order, step size,
 * predictor). factored = 1: the caller has rebuilt the iteration matrix of the run's last
 * set-up (csub_dyn_linsol_replay), at csub_dyn_history_cj_setup, and IDA goes on with it;
 * 0: IDA sets up a new one at its first step. @return 1 restored; 0 nothing to restore
 * (empty history, other maximum order): IDA restarts at order 1; -1 IDA's set-up or a
 * root function failed.
 */
int csub_dyn_history_restore(void *ida, const csub_dyn_history *h, const double *y,
                             const double *yp, int factored);

/** c_j of the interrupted run's last linear-solver set-up (IDA's cjold), 0 if unknown. */
double csub_dyn_history_cj_setup(const csub_dyn_history *h);
#endif
