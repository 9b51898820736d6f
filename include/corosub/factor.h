/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file factor.h
 * @brief One sparse factorization object with interchangeable backends: KLU (LU with
 *        partial pivoting, the design's solver for Jacobians and small systems) and MUMPS
 *        (multifrontal LDLᵀ with 2×2 pivots for symmetric-indefinite matrices, LU
 *        otherwise), giving solves, the determinant and, where the backend can count
 *        them, the inertia (numbers of negative, zero and positive eigenvalues).
 *
 * Workflow: csub_factor_create() once per sparsity pattern (the symbolic analysis is
 * kept), then csub_factor_factor() for every new set of values of that pattern, then
 * csub_factor_solve() any number of times; csub_factor_free() at the end. The caller
 * never needs to know which backend it holds: an operation a backend cannot do
 * (KLU counting the inertia) returns CSUB_EUNAVAIL.
 *
 * Backends are `static const` tables (src/la/factor_impl.h); a new backend is one file
 * (src/la/factor_<name>.c) and one line in the list of src/la/factor.c.
 *
 * Inertia of a symmetric A = L D Lᵀ (Sylvester's law of inertia): A and D are congruent,
 * so the number of negative eigenvalues of A equals that of D's 1×1 and 2×2 pivot blocks.
 * For the mixed shell tangent [K G; Gᵀ −H] with H > 0 of order m (the stress unknowns)
 * the negative count is m + the number of negative eigenvalues of the condensed
 * displacement stiffness K + G H⁻¹ Gᵀ (Haynsworth's inertia additivity).
 *
 * Thread safety: distinct objects may be used from distinct threads.
 */
#ifndef COROSUB_FACTOR_H
#define COROSUB_FACTOR_H

#include "corosub/sparse.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Which library factors the matrix. */
typedef enum csub_factor_backend {
  CSUB_FACTOR_AUTO = 0, /**< chosen from the kind and size (csub_factor_choose) */
  CSUB_FACTOR_KLU = 1,  /**< SuiteSparse KLU: LU, partial pivoting; no inertia */
  CSUB_FACTOR_MUMPS = 2 /**< MUMPS multifrontal (sequential): LDLᵀ or LU; inertia for LDLᵀ */
} csub_factor_backend;

/** What the caller promises about A's values. */
typedef enum csub_factor_kind {
  CSUB_FACTOR_UNSYMMETRIC = 0,         /**< general square A */
  CSUB_FACTOR_SYMMETRIC_INDEFINITE = 1 /**< A = Aᵀ (values), any inertia; backends may read
                                            only the lower triangle */
} csub_factor_kind;

/** Fill-reducing ordering. A backend refuses one it does not have (CSUB_EUNAVAIL). */
typedef enum csub_factor_ordering {
  CSUB_FACTOR_ORDERING_AUTO = 0,   /**< the backend's default: KLU COLAMD, MUMPS AMD */
  CSUB_FACTOR_ORDERING_AMD = 1,    /**< AMD on A + Aᵀ (KLU, MUMPS) */
  CSUB_FACTOR_ORDERING_COLAMD = 2, /**< COLAMD on A (KLU only) */
  CSUB_FACTOR_ORDERING_SCOTCH = 3, /**< SCOTCH nested dissection (MUMPS only) */
  CSUB_FACTOR_ORDERING_PORD = 4    /**< PORD (MUMPS only) */
} csub_factor_ordering;

/** Local-block condensation before the factorization (KLU backend only). */
typedef enum csub_factor_condense {
  CSUB_FACTOR_CONDENSE_NONE = 0, /**< factor A as it is */
  CSUB_FACTOR_CONDENSE_LOCAL = 1 /**< eliminate the `local` unknowns block by block and factor
                                      the Schur complement (csub_klu_schur); MUMPS ignores
                                      it: its LDLᵀ eliminates them with the rest */
} csub_factor_condense;

/** Options of csub_factor_create; start from csub_factor_options_default(). */
typedef struct csub_factor_options {
  csub_factor_backend backend;   /**< [AUTO] */
  csub_factor_kind kind;         /**< [UNSYMMETRIC] */
  csub_factor_ordering ordering; /**< [AUTO] */
  csub_factor_condense condense; /**< [NONE] */
  const unsigned char *local;    /**< [NULL] n flags (1 = local unknown) for CONDENSE_LOCAL;
                                      read at creation only */
  csub_index max_block;          /**< [32] largest local block allowed by CONDENSE_LOCAL */
} csub_factor_options;

/** Counters and sizes of a factorization (−1 where the backend does not report one). */
typedef struct csub_factor_stats {
  long n_analyze;     /**< symbolic analyses */
  long n_factor;      /**< numeric factorizations */
  long n_fresh;       /**< of those, the ones that chose new pivots (KLU: not a refactorization
                           with the pivots of the last fresh one; MUMPS: every one) */
  long n_solve;       /**< csub_factor_solve calls */
  double nnz_factors; /**< entries in the factors (L+U, or L for LDLᵀ) after the last factor */
  long n_delayed;     /**< pivots delayed by numerical pivoting in the last factor */
  long n_null_pivots; /**< null pivots found by the last factor (MUMPS ICNTL(24)) */
  double mem_mb;      /**< memory of the last factorization, MB */
} csub_factor_stats;

/** Opaque factorization. */
typedef struct csub_factor csub_factor;

/** Fill *o with the defaults shown in brackets above. */
CSUB_API void csub_factor_options_default(csub_factor_options *o);

/**
 * The backend AUTO resolves to for a matrix of order n and this kind (docs/la.md
 * "Choosing the backend" gives the measurements behind it): MUMPS for
 * symmetric-indefinite matrices of n ≥ 1 000, KLU otherwise.
 */
CSUB_API csub_factor_backend csub_factor_choose(csub_factor_kind kind, csub_index n);

/** "auto", "klu", "mumps" (NULL for a value out of range). */
CSUB_API const char *csub_factor_backend_name(csub_factor_backend b);

/**
 * Backend from its name ("auto", "klu", "mumps", case-sensitive).
 * @return CSUB_OK; CSUB_EINPUT (unknown name; *b untouched)
 */
CSUB_API int csub_factor_backend_parse(const char *name, csub_factor_backend *b);

/**
 * Analyse A's pattern once (values unused unless the backend orders by values on its
 * first csub_factor_factor). A must be square; for SYMMETRIC_INDEFINITE its pattern must
 * hold each entry's transpose (checked) and only the lower triangle is used.
 * @param ctx   context for errors (may be NULL); must outlive the object
 * @param opts  options (NULL: defaults)
 * @param out   receives the object (NULL on failure)
 * @return CSUB_OK; CSUB_EINPUT (A not square, pattern not symmetric for a symmetric kind,
 *         CONDENSE_LOCAL without `local`); CSUB_EUNAVAIL (an ordering the backend lacks);
 *         CSUB_EINVAL; CSUB_ENOMEM; CSUB_ESOLVER
 */
CSUB_API int csub_factor_create(csub_context *ctx, const csub_sparse *A,
                                const csub_factor_options *opts, csub_factor **out);

/** Free and set *f to NULL; accepts NULL and *f == NULL. */
CSUB_API void csub_factor_free(csub_factor **f);

/** The backend actually used (never AUTO); CSUB_FACTOR_AUTO for NULL. */
CSUB_API csub_factor_backend csub_factor_get_backend(const csub_factor *f);

/** Order n of the factored matrix (0 for NULL). */
CSUB_API csub_index csub_factor_size(const csub_factor *f);

/**
 * Numeric factorization of A (the pattern given at creation). No allocation after the
 * first call of a backend that sizes its workspace then (MUMPS: the analysis runs with
 * the first values).
 * @return CSUB_OK; CSUB_ESINGULAR (A is singular: the message says where; solve and det
 *         are then refused, the inertia stays available where the backend counts null
 *         pivots); CSUB_EINPUT (pattern differs); CSUB_ENOMEM; CSUB_ESOLVER (message with
 *         the backend's code and its meaning)
 */
CSUB_API int csub_factor_factor(csub_factor *f, const csub_sparse *A);

/**
 * Solve A X = B in place: b is n × nrhs, column-major, leading dimension n.
 * @return CSUB_OK; CSUB_EINVAL (no valid factorization, nrhs < 1); CSUB_ESOLVER
 */
CSUB_API int csub_factor_solve(csub_factor *f, csub_real *b, int nrhs);

/**
 * Determinant of the factored A: det A = sign · exp(log_abs_det).
 * @param sign         receives −1 or +1
 * @param log_abs_det  receives ln|det A| (may be NULL)
 * @return CSUB_OK; CSUB_EINVAL (no valid factorization)
 */
CSUB_API int csub_factor_det(const csub_factor *f, int *sign, double *log_abs_det);

/**
 * Inertia of the factored symmetric A: the numbers of negative, zero (null pivots) and
 * positive eigenvalues, n_neg + n_zero + n_pos = n. Available after CSUB_ESINGULAR too.
 * @param n_neg, n_zero, n_pos  outputs (any may be NULL; untouched on failure)
 * @return CSUB_OK; CSUB_EUNAVAIL (the backend cannot count: KLU, or an UNSYMMETRIC kind);
 *         CSUB_EINVAL (not factored)
 */
CSUB_API int csub_factor_inertia(const csub_factor *f, csub_index *n_neg, csub_index *n_zero,
                                 csub_index *n_pos);

/** Counters since creation and sizes of the last factorization. */
CSUB_API void csub_factor_get_stats(const csub_factor *f, csub_factor_stats *stats);

#ifdef __cplusplus
}
#endif
#endif
