/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file eigen.h
 * @brief Sparse eigenproblems with ARPACK and csub_factor: natural modes by
 *        shift-invert (K x = λ M x) and linear buckling ((A + λ B) x = 0).
 *
 * Both solvers factor one shifted matrix with csub_factor (factor.h; AUTO: MUMPS LDLᵀ
 * from 1 000 unknowns, KLU below) and let ARPACK (reverse communication,
 * `dsaupd`/`dseupd` for the symmetric problem, `dnaupd`/`dneupd` for buckling) iterate
 * on it. Matrices are csub_sparse (CSC,
 * square, same size). All workspace is allocated inside each call and freed
 * before it returns; nothing is kept between calls.
 *
 * ARPACK notes (for maintainers): ARPACK's `ipntr` entries are 1-based
 * Fortran positions in `workd` (x = workd + ipntr[0] − 1, y = workd + ipntr[1] − 1,
 * M x = workd + ipntr[2] − 1); its `info` codes are translated into messages
 * recorded in the context (e.g. −9999 "could not build a Lanczos/Arnoldi
 * factorization", 1 "maximum number of iterations reached" → CSUB_ECONV).
 * Defaults: ncv = min(n, max(2 nev + 1, 20)) Lanczos vectors, tolerance = machine
 * precision, at most 1000 restarts.
 */
#ifndef COROSUB_EIGEN_H
#define COROSUB_EIGEN_H

#include "corosub/core.h"
#include "corosub/sparse.h"
#include "corosub/factor.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Statistics of one eigen solve (all outputs). */
typedef struct csub_eigen_stats {
  int n_requested;    /**< eigenpairs asked from ARPACK */
  int n_converged;    /**< Ritz values converged (ARPACK iparam[4]) */
  int n_found;        /**< eigenpairs written to the outputs */
  int n_restarts;     /**< implicit restarts (ARPACK iparam[2]) */
  int n_op;           /**< applications of OP, i.e. KLU solves (iparam[8]) */
  int ncv;            /**< Lanczos/Arnoldi basis size used */
  int n_complex;      /**< buckling: complex pairs met and discarded */
  int dense_fallback; /**< buckling: 1 if the problem was too small for ARPACK */
  double max_rel_residual; /**< max over returned pairs of ‖K x − λ M x‖ / (‖K x‖ + |λ| ‖M x‖) */
} csub_eigen_stats;

/**
 * The nev eigenvalues nearest `sigma` of the symmetric pencil K x = λ M x,
 * by ARPACK mode 3 (shift-invert, OP = (K − σM)⁻¹ M, M-inner product,
 * bmat = 'G'); with M == NULL the standard problem K x = λ x (bmat = 'I').
 *
 * M may be positive SEMI-definite (massless unknowns, e.g. the stress
 * resultants of a mixed formulation, with zero rows in M): the infinite
 * eigenvalues they carry are never found, ARPACK starts in the range of OP and
 * purifies the Ritz vectors. K − σM may be indefinite (only needs to be
 * nonsingular). K and M must be symmetric (not checked).
 *
 * @param ctx          context for error messages (may be NULL)
 * @param K            n × n stiffness-like matrix
 * @param M            n × n mass-like matrix (symmetric positive semi-definite) or NULL
 * @param sigma        shift (units of λ, e.g. rad²/s² for K/M of a structure)
 * @param nev          number of eigenpairs, 1 ≤ nev < number of free dofs
 * @param free_mask    NULL (all dofs free) or n flags: nonzero = free; the
 *                     problem is restricted to free dofs and vectors are 0 on
 *                     the others (for clamped supports)
 * @param eigenvalues  [nev] out: ascending
 * @param eigenvectors [n × nev] out, column-major, or NULL: vector k belongs to
 *                     eigenvalue k and is M-normalized (xᵀ M x = 1; 2-norm if M == NULL)
 * @param stats        out, may be NULL
 * @return CSUB_OK; CSUB_EINVAL / CSUB_EINPUT (sizes, nev); CSUB_ESINGULAR
 *         (K − σM singular: σ is an eigenvalue, move it); CSUB_ECONV (fewer
 *         than nev converged; outputs untouched); CSUB_ESOLVER (ARPACK error,
 *         message recorded); CSUB_ENOMEM.
 */
CSUB_API int csub_eigen_shift_invert(csub_context *ctx, const csub_sparse *K, const csub_sparse *M,
                                     csub_real sigma, int nev, const csub_index *free_mask,
                                     csub_real *eigenvalues, csub_real *eigenvectors,
                                     csub_eigen_stats *stats);

/** As csub_eigen_shift_invert with K − σM factored on `backend` (symmetric-indefinite
 *  kind; csub_eigen_shift_invert uses CSUB_FACTOR_AUTO). */
CSUB_API int csub_eigen_shift_invert_on(csub_context *ctx, csub_factor_backend backend,
                                        const csub_sparse *K, const csub_sparse *M, csub_real sigma,
                                        int nev, const csub_index *free_mask,
                                        csub_real *eigenvalues, csub_real *eigenvectors,
                                        csub_eigen_stats *stats);

/**
 * Linear buckling: load factors λ with (A + λ B) x = 0, for A symmetric and
 * nonsingular but possibly INDEFINITE (mixed saddle-point tangent with
 * displacement and stress unknowns) and B symmetric indefinite (the load's
 * geometric part; zero rows for stress unknowns allowed).
 *
 * Method: ARPACK's nonsymmetric driver (dnaupd/dneupd, mode 1) on
 * OP = −A⁻¹ B (one factorization of A: csub_factor, MUMPS LDLᵀ above 1 000 unknowns), whose eigenvalues are ν = 1/λ;
 * the k = max(2 nev, nev + 2) eigenvalues of largest |ν| (smallest |λ|) are
 * computed. Complex ν (possible for an indefinite pencil) and ν = 0 (λ = ∞)
 * are discarded.
 *
 * Choice of output order (documented contract): among those k candidates,
 * the POSITIVE load factors come first in ascending order, then the negative
 * ones in ascending magnitude; the first nev of that list are returned. So a
 * load pattern whose critical factor is positive gets it in load_factors[0].
 * Problems too small for ARPACK (n < k + 2) are solved densely (LAPACK dgeev
 * on OP), with the same selection.
 *
 * @param A, B          n × n matrices
 * @param nev           number of load factors wanted, ≥ 1
 * @param free_mask     as in csub_eigen_shift_invert (NULL: all free)
 * @param load_factors  [nev] out (dimensionless multipliers of the load in B)
 * @param modes         [n × nev] out column-major or NULL: unit 2-norm, largest
 *                      component positive; 0 on non-free dofs
 * @param stats         out, may be NULL (n_found tells how many were written)
 * @return CSUB_OK; CSUB_ENOTFOUND if fewer than nev real finite factors exist
 *         among the candidates (the n_found first outputs are valid);
 *         CSUB_ESINGULAR (A singular); CSUB_ECONV; CSUB_ESOLVER; CSUB_EINPUT;
 *         CSUB_EINVAL; CSUB_ENOMEM.
 */
CSUB_API int csub_eigen_buckling(csub_context *ctx, const csub_sparse *A, const csub_sparse *B,
                                 int nev, const csub_index *free_mask, csub_real *load_factors,
                                 csub_real *modes, csub_eigen_stats *stats);

/** As csub_eigen_buckling with A factored on `backend` (symmetric-indefinite kind;
 *  csub_eigen_buckling uses CSUB_FACTOR_AUTO). */
CSUB_API int csub_eigen_buckling_on(csub_context *ctx, csub_factor_backend backend,
                                    const csub_sparse *A, const csub_sparse *B, int nev,
                                    const csub_index *free_mask, csub_real *load_factors,
                                    csub_real *modes, csub_eigen_stats *stats);

/**
 * Dense real pencil A x = s B x of order n (LAPACK QZ, dggev), for the linearized
 * first-order equations of a spinning structure: F_y x + s F_y' x = 0 with A = F_y and
 * B = −F_y' (gyroscopic and centrifugal terms in A, so its eigenvalues come in pairs
 * ±iω and ±σ). The workspace (A, B, eigenvectors, LAPACK's work array from one query) is
 * sized once by csub_eigen_pencil_create; solving allocates nothing.
 */
typedef struct csub_eigen_pencil csub_eigen_pencil;

/** Workspace for pencils of order n ≥ 1. @return CSUB_OK, CSUB_EINVAL, CSUB_ENOMEM,
 *  CSUB_ESOLVER (LAPACK's workspace query failed). */
CSUB_API int csub_eigen_pencil_create(csub_context *ctx, csub_index n, csub_eigen_pencil **out);
/** Free the workspace and set *p to NULL; accepts NULL. */
CSUB_API void csub_eigen_pencil_free(csub_eigen_pencil **p);
/** The pencil's matrices to fill, column-major n × n: which = 0 A, 1 B. Their contents
 *  are destroyed by csub_eigen_pencil_frequencies. */
CSUB_API csub_real *csub_eigen_pencil_matrix(csub_eigen_pencil *p, int which);
/**
 * The eigenvalues s = (α_r + iα_i)/β as frequencies, the n_max lowest ascending into
 * freq [Hz]: an oscillation s = ±iω gives f = ω/2π (the one with ω > 0), a divergence
 * s = ±σ gives f = −σ/2π < 0 (the one with σ > 0); infinite eigenvalues (|α| > 1e9 |β|:
 * massless rows) and |s| < 1e-7 (rigid motions, a drive-work row) are dropped.
 * @param found  receives the number written (≤ n_max)
 * @return CSUB_OK; CSUB_ESOLVER (dggev failed, message with its info); CSUB_EINVAL.
 */
CSUB_API int csub_eigen_pencil_frequencies(csub_eigen_pencil *p, int n_max, csub_real *freq,
                                           int *found);
/** Right eigenvector of the i-th frequency of the last csub_eigen_pencil_frequencies:
 *  *re its real part, *im its imaginary part (NULL for a real eigenvalue); both point
 *  into the workspace (n values), valid until the next solve. CSUB_EINVAL for i out of
 *  range. */
CSUB_API int csub_eigen_pencil_mode(const csub_eigen_pencil *p, int i, const csub_real **re,
                                    const csub_real **im);

#ifdef __cplusplus
}
#endif
#endif
