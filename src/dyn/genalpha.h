/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fixed-step generalized-α integrator for implicit index-1 DAEs F(t, y, y') = 0: the dyn-level
 * peer of IDA (csub_dyn_residual, csub_dyn_jacobian), used by the accuracy study. */
#ifndef CSUB_DYN_GENALPHA_H
#define CSUB_DYN_GENALPHA_H

#include "corosub/core.h"
#include "corosub/sparse.h"

/*
 * The first-order form of the generalized-α method (Jansen, Whiting & Hulbert
 * 2000, the first-order counterpart of Chung & Hulbert 1993), applied to the
 * whole implicit system including its algebraic (stress) unknowns:
 *
 *   y_{n+1}    = y_n + h y'_n + h γ (y'_{n+1} − y'_n)
 *   y_{n+αf}   = y_n + αf (y_{n+1} − y_n),   y'_{n+αm} = y'_n + αm (y'_{n+1} − y'_n)
 *   F(t_n + αf h, y_{n+αf}, y'_{n+αm}) = 0
 *
 * with αm = (3 − ρ∞) / (2 (1 + ρ∞)), αf = 1 / (1 + ρ∞), γ = ½ + αm − αf:
 * second-order accurate, A-stable, high-frequency amplification ρ∞ ∈ [0, 1]
 * (ρ∞ = 1 is the implicit midpoint rule). Newton on y_{n+1}: the iteration
 * matrix is αf (∂F/∂y + c_j ∂F/∂y') with c_j = αm / (αf γ h), i.e. exactly the
 * matrix IDA's callbacks provide, so the integrator runs on csub_dyn's residual
 * and Jacobian. Algebraic unknowns satisfy their equation at t_{n+αf}; their
 * error at t_{n+1} is damped by the factor −ρ∞ per step.
 */

/** Residual F(t, y, y') (n values): 0 ok, CSUB_ERECOVERABLE bad state, else fatal. */
typedef int (*csub_ga_residual_fn)(void *user, csub_real t, const csub_real *y, const csub_real *yp,
                                   csub_real *F);
/** Iteration matrix ∂F/∂y + c_j ∂F/∂y' (fixed pattern, storage owned by the callee). */
typedef int (*csub_ga_jacobian_fn)(void *user, csub_real t, const csub_real *y, const csub_real *yp,
                                   csub_real c_j, const csub_sparse **J);

typedef struct csub_ga csub_ga;

/** Counters since csub_ga_init. */
typedef struct csub_ga_stats {
  long steps;          /* accepted steps */
  long residual_evals; /* residual evaluations */
  long jacobian_evals; /* Jacobian evaluations = KLU numeric factorizations */
  long newton_iters;   /* Newton iterations */
} csub_ga_stats;

/* Create for n unknowns with spectral radius rho_inf ∈ [0, 1]; newton_rtol is the
 * relative tolerance of the Newton increment (max norm per component, plus
 * newton_atol). CSUB_EINVAL, CSUB_ENOMEM; *out NULL on failure. */
int csub_ga_create(csub_context *ctx, csub_index n, csub_real rho_inf, csub_real newton_rtol,
                   csub_real newton_atol, csub_ga_residual_fn F, csub_ga_jacobian_fn J, void *user,
                   csub_ga **out);
void csub_ga_free(csub_ga **ga);
/* Start at t0 from a consistent (y0, y0') (copied); counters reset. */
int csub_ga_init(csub_ga *ga, csub_real t0, const csub_real *y0, const csub_real *yp0);
/* The iteration matrix's pattern has changed (a relayout of the system, e.g. quasi-static
 * coordinates made dynamic): the next step analyses the new one (KLU symbolic). */
void csub_ga_new_pattern(csub_ga *ga);
/* One step of size h [s]. CSUB_OK; CSUB_ECONV (Newton failed in 25 iterations or a
 * bad state; the state is unchanged); CSUB_ESINGULAR; callback codes. */
int csub_ga_step(csub_ga *ga, csub_real h);
/* Current time and state (read-only, valid until the next step). */
void csub_ga_state(const csub_ga *ga, csub_real *t, const csub_real **y, const csub_real **yp);
void csub_ga_get_stats(const csub_ga *ga, csub_ga_stats *st);

#endif
